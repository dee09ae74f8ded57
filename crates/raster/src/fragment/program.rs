//! The fixed-function fragment program of a draw that textures or fogs (GL 2.1 §3.8–3.10):
//! each enabled unit's texel sampled per 2×2 quad (`crate::texture`), then the texture
//! environments, the colour sum and fog evaluated by a [`TexEnvProgram`] — the
//! [`super::ShadeStep::Program`] step of the fragment pipeline.

use std::sync::Arc;

use super::texenv::{TexEnvProgram, MAX_TEXTURE_UNITS};
use crate::state::WIDE_VARYINGS;
use crate::texture::{Sampler, Texture, Unit};

/// One enabled, complete texture unit of a draw.
#[derive(Clone, Debug)]
pub struct TexturedUnit {
    /// The unit's number (which of the program's texel inputs it fills).
    pub unit: usize,
    pub texture: Arc<Texture>,
    pub sampler: Sampler,
    /// The first of the four varyings holding the unit's (s, t, r, q).
    pub coords: usize,
}

/// A draw's texturing, texture environments, colour sum and fog.
#[derive(Clone, Debug)]
pub struct FragmentProgram {
    /// The units the program reads, in unit order.
    pub units: Vec<TexturedUnit>,
    pub program: Arc<TexEnvProgram>,
    /// The varying holding the fog coordinate, when the program reads it.
    pub fog_coord: Option<usize>,
}

impl PartialEq for FragmentProgram {
    /// The same textures (the same objects' snapshots), samplers and program.
    fn eq(&self, o: &FragmentProgram) -> bool {
        (Arc::ptr_eq(&self.program, &o.program) || self.program == o.program)
            && self.fog_coord == o.fog_coord
            && self.units.len() == o.units.len()
            && self.units.iter().zip(&o.units).all(|(a, b)| {
                a.unit == b.unit
                    && a.coords == b.coords
                    && a.sampler == b.sampler
                    && Arc::ptr_eq(&a.texture, &b.texture)
            })
    }
}

/// A [`FragmentProgram`] bound for one draw: each unit's sampler decisions made once.
pub struct BoundProgram<'a> {
    prog: &'a FragmentProgram,
    units: Vec<(usize, usize, Unit<'a>, bool)>,
}

/// The varyings of a primitive at any pixel (GL window coordinates), for the texel look-ups
/// of a fragment's quad.
pub trait VaryingsAt {
    fn varyings_at(&self, x: i32, y: i32, out: &mut [f32]);
}

impl<F: Fn(i32, i32, &mut [f32])> VaryingsAt for F {
    #[inline]
    fn varyings_at(&self, x: i32, y: i32, out: &mut [f32]) {
        self(x, y, out)
    }
}

/// The varyings of a 2×2 quad's pixels (TL, TR, BL, BR in gallium's y-down space) and each
/// enabled unit's texel at each of them.
pub struct Quad {
    pub var: [[f32; WIDE_VARYINGS]; 4],
    pub texels: [[[f32; 4]; MAX_TEXTURE_UNITS]; 4],
}

impl<'a> BoundProgram<'a> {
    pub fn new(prog: &'a FragmentProgram) -> BoundProgram<'a> {
        let units = prog
            .units
            .iter()
            .map(|u| {
                let unit = Unit::new(&u.texture, &u.sampler);
                let partner = unit.needs_partner();
                (u.unit, u.coords, unit, partner)
            })
            .collect();
        BoundProgram { prog, units }
    }

    /// The quad whose top-left pixel is (qx, qyd) in gallium's y-down space (`fb_height`
    /// rows): its pixels' `nv` varyings from `at` (GL window coordinates; helper pixels
    /// outside the primitive included) and every unit's texels, the partner quad's
    /// coordinates (the quad at qx ^ 2) read when a sampler pairs.
    pub fn quad(
        &self,
        (qx, qyd): (i32, i32),
        fb_height: i32,
        at: &dyn VaryingsAt,
        nv: usize,
    ) -> Quad {
        let pixels = |qx: i32| -> [[f32; WIDE_VARYINGS]; 4] {
            let mut q = [[0.0f32; WIDE_VARYINGS]; 4];
            for (k, v) in q.iter_mut().enumerate() {
                let (px, pyd) = (qx + (k & 1) as i32, qyd + (k >> 1) as i32);
                at.varyings_at(px, fb_height - 1 - pyd, &mut v[..nv]);
            }
            q
        };
        let var = pixels(qx);
        let mut texels = [[[0.0f32; 4]; MAX_TEXTURE_UNITS]; 4];
        let partner = self.units.iter().any(|u| u.3).then(|| pixels(qx ^ 2));
        for (unit, coords, sampler, needs_partner) in &self.units {
            let tc = |q: &[[f32; WIDE_VARYINGS]; 4]| -> [[f32; 4]; 4] {
                std::array::from_fn(|k| {
                    std::array::from_fn(|c| q[k].get(coords + c).copied().unwrap_or(0.0))
                })
            };
            let p = partner.as_ref().filter(|_| *needs_partner).map(tc);
            let t = sampler.sample_quad(&tc(&var), p.as_ref());
            for k in 0..4 {
                texels[k][*unit] = t[k];
            }
        }
        Quad { var, texels }
    }

    /// The program's colour for a fragment with colours `colors`, its units' texels and its
    /// varyings `var` (the fog coordinate).
    #[inline]
    pub fn eval(
        &self,
        colors: ([f32; 4], Option<[f32; 3]>),
        texels: &[[f32; 4]; MAX_TEXTURE_UNITS],
        var: &[f32],
    ) -> [f32; 4] {
        let fog = self
            .prog
            .fog_coord
            .map_or(0.0, |k| var.get(k).copied().unwrap_or(0.0));
        self.prog.program.eval(colors.0, colors.1, texels, fog)
    }

    /// The quad holding GL pixel (x, y) and the pixel's lane in it.
    #[inline]
    pub fn quad_of((x, y): (i32, i32), fb_height: i32) -> ((i32, i32), usize) {
        let yd = fb_height - 1 - y;
        ((x & !1, yd & !1), ((x & 1) + 2 * (yd & 1)) as usize)
    }

    /// The colour of the fragment at GL pixel (x, y) with colours `colors` and varyings
    /// `var`: [`BoundProgram::quad`] of its quad, then [`BoundProgram::eval`].
    pub fn shade(
        &self,
        colors: ([f32; 4], Option<[f32; 3]>),
        var: &[f32],
        xy: (i32, i32),
        fb_height: i32,
        at: &dyn VaryingsAt,
        nv: usize,
    ) -> [f32; 4] {
        if self.units.is_empty() {
            return self.eval(colors, &[[0.0; 4]; MAX_TEXTURE_UNITS], var);
        }
        let (q, lane) = Self::quad_of(xy, fb_height);
        let quad = self.quad(q, fb_height, at, nv);
        self.eval(colors, &quad.texels[lane], var)
    }

    /// Whether any unit samples a texture (else the program needs no quads).
    pub fn textures(&self) -> bool {
        !self.units.is_empty()
    }
}
