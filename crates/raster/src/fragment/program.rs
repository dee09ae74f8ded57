//! The fixed-function fragment program of a draw that textures or fogs (GL 2.1 §3.8–3.10):
//! each enabled unit's texel sampled per 2×2 quad (`crate::texture`), then the texture
//! environments, the colour sum and fog evaluated by a [`TexEnvProgram`] — the
//! [`super::ShadeStep::Program`] step of the fragment pipeline.

use std::sync::Arc;

use super::texenv::{TexEnvProgram, MAX_TEXTURE_UNITS};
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
    pub program: TexEnvProgram,
    /// The varying holding the fog coordinate, when the program reads it.
    pub fog_coord: Option<usize>,
}

impl PartialEq for FragmentProgram {
    /// The same textures (the same objects' snapshots), samplers and program.
    fn eq(&self, o: &FragmentProgram) -> bool {
        self.program == o.program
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

    /// The colour of the fragment at GL pixel (x, y) with varyings `var` (interpolated at
    /// its centre) and primary/secondary colours from the colour source: every unit's texel
    /// from the 2×2 quad holding the pixel (quads aligned to even x and even rows of
    /// gallium's y-down space, `fb_height` rows; texture coordinates of the quad's pixels
    /// from `at`, helper pixels included), then the program.
    #[allow(clippy::too_many_arguments)]
    pub fn shade(
        &self,
        colors: ([f32; 4], Option<[f32; 3]>),
        var: &[f32],
        (x, y): (i32, i32),
        fb_height: i32,
        at: &dyn VaryingsAt,
        nv: usize,
    ) -> [f32; 4] {
        let mut texels = [[0.0f32; 4]; MAX_TEXTURE_UNITS];
        if !self.units.is_empty() {
            let yd = fb_height - 1 - y;
            let (qx, qyd) = (x & !1, yd & !1);
            let lane = ((x & 1) + 2 * (yd & 1)) as usize;
            let quad = |qx: i32| -> [[f32; crate::state::WIDE_VARYINGS]; 4] {
                let mut q = [[0.0f32; crate::state::WIDE_VARYINGS]; 4];
                for (k, v) in q.iter_mut().enumerate() {
                    let (px, pyd) = (qx + (k & 1) as i32, qyd + (k >> 1) as i32);
                    at.varyings_at(px, fb_height - 1 - pyd, &mut v[..nv]);
                }
                q
            };
            let own = quad(qx);
            let partner = self.units.iter().any(|u| u.3).then(|| quad(qx ^ 2));
            for (unit, coords, sampler, needs_partner) in &self.units {
                let tc = |q: &[[f32; crate::state::WIDE_VARYINGS]; 4]| -> [[f32; 4]; 4] {
                    std::array::from_fn(|k| {
                        std::array::from_fn(|c| q[k].get(coords + c).copied().unwrap_or(0.0))
                    })
                };
                let p = partner.as_ref().filter(|_| *needs_partner).map(tc);
                texels[*unit] = sampler.sample_quad(&tc(&own), p.as_ref())[lane];
            }
        }
        let fog = self
            .prog
            .fog_coord
            .map_or(0.0, |k| var.get(k).copied().unwrap_or(0.0));
        self.prog.program.eval(colors.0, colors.1, &texels, fog)
    }
}
