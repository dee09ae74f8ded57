//! The viewport transform (GL 2.1 §2.11.1) as the gallium draw module computes it in f32
//! (mesa-behaviour.md §4.1): `x_w = x_c·(1/w_c)·(w/2) + (x + w/2)`, fused for vertices from
//! the vertex stage, unfused for vertices the clipper creates. Window coordinates are kept
//! both y up (GL) and y down (gallium's space, in which llvmpipe sets up and evaluates
//! planes: OSMesa renders Y_0_TOP).

use crate::convert::fma_f32;
use crate::state::{RasterState, Vertex, MAX_VARYINGS};

/// A vertex after the perspective divide and the viewport transform, in GL window
/// coordinates (y up), with its varyings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindowVertex<const N: usize = MAX_VARYINGS> {
    pub x: f32,
    pub y: f32,
    /// y in gallium's y-down window space (see [`RasterState::window_y_down`]).
    pub y_down: f32,
    /// Window depth z_w = z_ndc·(f−n)/2 + (f+n)/2.
    pub z: f32,
    /// 1 / w_clip.
    pub inv_w: f32,
    pub var: [f32; N],
}

/// The window position of a vertex ([`WindowVertex`] without its varyings).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindowPos {
    pub x: f32,
    pub y: f32,
    pub y_down: f32,
    pub z: f32,
    pub inv_w: f32,
}

impl<const N: usize> WindowVertex<N> {
    /// The position part.
    #[inline]
    pub fn pos(&self) -> WindowPos {
        WindowPos {
            x: self.x,
            y: self.y,
            y_down: self.y_down,
            z: self.z,
            inv_w: self.inv_w,
        }
    }
}

/// The viewport's scale and translate for (x, y up, y down, z).
pub type ViewportXform = ([f32; 4], [f32; 4]);

impl RasterState {
    /// The viewport transform of a clip-space vertex from the vertex stage for a framebuffer
    /// of `fb_height` rows: `fma(x_c·(1/w), scale, translate)` (draw_llvm.c
    /// `generate_viewport` uses `lp_build_fmuladd`, fused on the reference FMA CPU).
    pub fn to_window<const N: usize>(&self, v: &Vertex<N>, fb_height: usize) -> WindowVertex<N> {
        self.viewport_transform(v, fb_height, true)
    }

    /// The viewport transform of a vertex the clipper created: draw_pipe_clip.c's C code
    /// `pos·oow·scale + trans`, not fused.
    pub fn to_window_clipped<const N: usize>(
        &self,
        v: &Vertex<N>,
        fb_height: usize,
    ) -> WindowVertex<N> {
        self.viewport_transform(v, fb_height, false)
    }

    /// Viewport scale and translate for (x, y_up, y_down, z), in f32 as st/mesa computes them
    /// (depth terms from doubles: `_mesa_get_viewport_xform`).
    pub(crate) fn viewport_xform(&self, fb_height: usize) -> ViewportXform {
        let vp = self.viewport;
        let (hw, hh) = (vp.width as f32 * 0.5, vp.height as f32 * 0.5);
        let (n, f) = self
            .depth_range_f64
            .unwrap_or((self.depth_range.0 as f64, self.depth_range.1 as f64));
        let half_depth = (f - n) / 2.0;
        (
            [hw, hh, -hh, half_depth as f32],
            [
                vp.x as f32 + hw,
                vp.y as f32 + hh,
                fb_height as f32 - (vp.y as f32 + hh),
                (n + half_depth) as f32,
            ],
        )
    }

    fn viewport_transform<const N: usize>(
        &self,
        v: &Vertex<N>,
        fb_height: usize,
        fused: bool,
    ) -> WindowVertex<N> {
        let xform = self.viewport_xform(fb_height);
        let p = window_position(v, &xform, fused);
        WindowVertex {
            x: p.x,
            y: p.y,
            y_down: p.y_down,
            z: p.z,
            inv_w: p.inv_w,
            var: v.var,
        }
    }

    /// The window y of a clip-space vertex in gallium's y-down space for a framebuffer of
    /// `fb_height` rows (OSMesa renders Y_0_TOP; mesa-behaviour.md §4.1). Points, lines and
    /// llvmpipe's triangle set-up work in this space.
    pub fn window_y_down<const N: usize>(&self, v: &Vertex<N>, fb_height: usize) -> f32 {
        self.to_window(v, fb_height).y_down
    }
}

/// The viewport transform of [`RasterState::to_window`] (`fused`) or
/// [`RasterState::to_window_clipped`] with a precomputed (scale, translate).
#[inline]
pub(crate) fn window_position<const N: usize>(
    v: &Vertex<N>,
    xform: &ViewportXform,
    fused: bool,
) -> WindowPos {
    let (scale, trans) = xform;
    let inv_w = 1.0 / v.clip[3];
    let p = [
        v.clip[0] * inv_w,
        v.clip[1] * inv_w,
        v.clip[1] * inv_w,
        v.clip[2] * inv_w,
    ];
    let mut o = [0.0f32; 4];
    for k in 0..4 {
        o[k] = if fused {
            fma_f32(p[k], scale[k], trans[k])
        } else {
            p[k] * scale[k] + trans[k]
        };
    }
    WindowPos {
        x: o[0],
        y: o[1],
        y_down: o[2],
        z: o[3],
        inv_w,
    }
}
