//! Fragments of the pixel rectangle operations (GL 2.1 §3.6.4–3.7: glBitmap, glDrawPixels,
//! glCopyPixels): each is one fragment at a window pixel with its own depth and colours,
//! run through the same [`Pipeline`] as a triangle's fragments after the pixel ownership
//! and scissor tests ([`crate::RasterState::draw_region`]).

use super::texenv::MAX_TEXTURE_UNITS;
use super::Pipeline;
use crate::framebuffer::{Framebuffer, Target};
use crate::state::{RasterState, WIDE_VARYINGS};

/// The window depth llvmpipe gives the fragments of a pixel rectangle drawn at raster depth
/// `z`: the quad's z is `z·2 − 1` and the viewport maps it back with a fused multiply-add
/// (docs/mesa-findings.md "Pixel path" §2: exact on 1920 random depths).
pub fn quad_depth(z: f32) -> f32 {
    crate::convert::fma_f32(z * 2.0 - 1.0, 0.5, 0.5)
}

/// Writes fragments of one pixel operation into a framebuffer through the fragment pipeline
/// of a raster state.
pub struct PixelWriter<'a> {
    target: Target<'a>,
    pipeline: Pipeline,
    region: Option<(i32, i32, i32, i32)>,
    /// Each unit's texel for the draw's fragment program (one for every fragment).
    texels: [[f32; 4]; MAX_TEXTURE_UNITS],
    fog: f32,
}

impl<'a> PixelWriter<'a> {
    /// A writer for `fb` under `st` (the scissor and the per-fragment state).
    pub fn new(fb: &'a mut Framebuffer, st: &RasterState) -> Self {
        let region = st.draw_region(fb.width, fb.height);
        let target = fb.target();
        let pipeline = Pipeline::for_target(st, &target);
        PixelWriter {
            target,
            pipeline,
            region,
            texels: [[0.0; 4]; MAX_TEXTURE_UNITS],
            fog: 0.0,
        }
    }

    /// The inputs of the draw's fragment program (texturing and fog), the same for every
    /// fragment: each unit's texture coordinates `tex` and the fog coordinate `fog`. The
    /// texels are sampled once, from a quad whose pixels all have those coordinates (no
    /// derivatives: the magnification filter).
    pub fn with_inputs(mut self, tex: &[[f32; 4]; MAX_TEXTURE_UNITS], fog: f32) -> Self {
        self.fog = fog;
        let Some(bound) = self.pipeline.bind_program().filter(|b| b.textures()) else {
            return self;
        };
        let mut var = [0.0f32; WIDE_VARYINGS];
        let prog = self.pipeline.program.as_deref().expect("bound above");
        for u in &prog.units {
            if let Some(v) = var.get_mut(u.coords..u.coords + 4) {
                v.copy_from_slice(&tex[u.unit]);
            }
        }
        let at = |_: i32, _: i32, out: &mut [f32]| out.copy_from_slice(&var[..out.len()]);
        self.texels = bound.quad((0, 0), 2, &at, WIDE_VARYINGS).texels[0];
        self
    }

    /// The pixel region fragments may be written to: (x0, y0, x1, y1), exclusive upper
    /// bounds; None when empty.
    pub fn region(&self) -> Option<(i32, i32, i32, i32)> {
        self.region
    }

    /// Whether window pixel (x, y) passes the ownership and scissor tests.
    #[inline]
    pub fn owns(&self, x: i32, y: i32) -> bool {
        matches!(self.region, Some((x0, y0, x1, y1)) if x >= x0 && x < x1 && y >= y0 && y < y1)
    }

    /// The stored depth of window depth `z` in this framebuffer.
    #[inline]
    pub fn depth_fixed(&self, z: f32) -> u32 {
        self.pipeline.depth_fixed(z)
    }

    /// One fragment at (x, y) with stored depth `z`, primary colour `color` and, when the
    /// colour sum adds one, secondary colour `secondary`. Pixels outside the region are
    /// dropped.
    #[inline]
    pub fn fragment(
        &mut self,
        x: i32,
        y: i32,
        z: u32,
        color: [f32; 4],
        secondary: Option<[f32; 3]>,
    ) {
        if !self.owns(x, y) {
            return;
        }
        let idx = self.target.index(x, y);
        let (p, texels, fog) = (&self.pipeline, &self.texels, self.fog);
        p.run(&mut self.target, idx, z, || {
            p.shade_via((color, secondary), || match &p.program {
                Some(prog) => prog.program.eval(color, secondary, texels, fog),
                None => color,
            })
        });
    }

    /// Writes stencil value `s` at (x, y) under `write_mask`, bypassing the stencil and depth
    /// tests and leaving colour and depth alone (glDrawPixels / glCopyPixels of stencil:
    /// Mesa draws them with the stencil test ALWAYS/REPLACE and colour writes off).
    #[inline]
    pub fn stencil(&mut self, x: i32, y: i32, s: u8, write_mask: u8) {
        if !self.owns(x, y) {
            return;
        }
        let idx = self.target.index(x, y);
        if let Some(sb) = self.target.stencil.as_deref_mut() {
            sb[idx] = (sb[idx] & !write_mask) | (s & write_mask);
        }
    }

    /// Writes stored depth `z` at (x, y) bypassing the depth test (depth-stencil images:
    /// Mesa draws them with the depth function ALWAYS).
    #[inline]
    pub fn depth(&mut self, x: i32, y: i32, z: u32) {
        if !self.owns(x, y) {
            return;
        }
        let idx = self.target.index(x, y);
        if let Some(db) = self.target.depth.as_deref_mut() {
            db[idx] = z;
        }
    }
}
