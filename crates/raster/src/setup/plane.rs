//! Attribute planes (GL 2.1 §3.5.1 interpolation) as llvmpipe computes and evaluates them:
//! per triangle, lp_state_setup.c's `init_args` + `calc_coef4` in f32 in y-down space about
//! the pixel-centre origin (unfused); per pixel, `fma(da/dy, y, fma(da/dx, x, a0))`
//! (lp_bld_interp.c, fused on the reference FMA CPU). Depth is a plane of z; a perspective
//! varying is a plane of a/w divided by the plane of 1/w. The vector forms evaluate eight
//! attributes of one triangle at once.

use crate::convert::fma_f32;
use crate::setup::viewport::WindowPos;
use crate::wide::F32x8;

/// An attribute plane at pixel (x, y) (y-down row): `fma(da/dy, y, fma(da/dx, x, a0))`.
#[inline(always)]
pub fn plane_at(p: &[f32; 3], x: f32, y: f32) -> f32 {
    fma_f32(p[2], y, fma_f32(p[1], x, p[0]))
}

/// The per-triangle terms of llvmpipe's attribute planes in f32, y-down space, for the
/// vertices in the order the set-up code receives them (lp_setup_tri.c hands clockwise
/// triangles over as (v1, v0, v2): see [`PlaneGeometry::of_winding`]).
pub struct PlaneGeometry {
    x0c: f32,
    y0c: f32,
    dy20_ooa: f32,
    dy01_ooa: f32,
    dx20_ooa: f32,
    dx01_ooa: f32,
}

impl PlaneGeometry {
    pub fn new(v: [&WindowPos; 3]) -> Self {
        let (x0, y0) = (v[0].x, v[0].y_down);
        let (x1, y1) = (v[1].x, v[1].y_down);
        let (x2, y2) = (v[2].x, v[2].y_down);
        let (dx01, dy01) = (x0 - x1, y0 - y1);
        let (dx20, dy20) = (x2 - x0, y2 - y0);
        let e = dx01 * dy20;
        let f = dy01 * dx20;
        let ooa = 1.0 / (e - f);
        PlaneGeometry {
            x0c: x0 - 0.5,
            y0c: y0 - 0.5,
            dy20_ooa: dy20 * ooa,
            dy01_ooa: dy01 * ooa,
            dx20_ooa: dx20 * ooa,
            dx01_ooa: dx01 * ooa,
        }
    }

    /// The geometry of a triangle of winding `ccw` (y up), its vertices in llvmpipe's set-up
    /// order (clockwise triangles as (v1, v0, v2)).
    #[inline(always)]
    pub fn of_winding(ccw: bool, pos: [&WindowPos; 3]) -> Self {
        Self::new(set_up_order(ccw, pos))
    }

    /// The plane of attribute values `a` (in set-up order) about the pixel-centre origin:
    /// (a0, da/dx, da/dy).
    #[inline]
    pub fn plane(&self, a: [f32; 3]) -> [f32; 3] {
        let da01 = a[0] - a[1];
        let da20 = a[2] - a[0];
        let dadx = da01 * self.dy20_ooa - da20 * self.dy01_ooa;
        let dady = da20 * self.dx01_ooa - da01 * self.dx20_ooa;
        let attr_0 = a[0] - (dadx * self.x0c + dady * self.y0c);
        [attr_0, dadx, dady]
    }

    /// [`PlaneGeometry::plane`] for eight attributes at once (lane k: attribute k), the same
    /// operations in the same order per lane: `a[v]` holds vertex v's eight attributes (in
    /// set-up order); returns (a0, da/dx, da/dy) per lane.
    #[inline(always)]
    pub fn planes8(&self, a: [F32x8; 3]) -> [F32x8; 3] {
        let s = F32x8::splat;
        let [a0, a1, a2] = a;
        let da01 = a0 - a1;
        let da20 = a2 - a0;
        let dadx = da01 * s(self.dy20_ooa) - da20 * s(self.dy01_ooa);
        let dady = da20 * s(self.dx01_ooa) - da01 * s(self.dx20_ooa);
        let attr0 = a0 - (dadx * s(self.x0c) + dady * s(self.y0c));
        [attr0, dadx, dady]
    }
}

/// The vertices of a triangle of winding `ccw` in llvmpipe's set-up order.
#[inline(always)]
pub fn set_up_order<T: Copy>(ccw: bool, v: [T; 3]) -> [T; 3] {
    if ccw {
        v
    } else {
        [v[1], v[0], v[2]]
    }
}

/// A vertex's attributes in the lanes of [`PlaneGeometry::planes8`] for a perspective colour:
/// z, `iw` (1/w), RGBA·iw (each product rounded once, as the scalar path's), 0, 0.
#[inline(always)]
pub fn colour_attributes8(z: f32, iw: f32, rgba: &[f32; 4]) -> F32x8 {
    F32x8::new([
        z,
        iw,
        rgba[0] * iw,
        rgba[1] * iw,
        rgba[2] * iw,
        rgba[3] * iw,
        0.0,
        0.0,
    ])
}

/// Eight planes (lane k: plane k, as [`PlaneGeometry::planes8`] gives them) at one pixel:
/// [`plane_at`] per lane.
#[inline(always)]
pub fn planes8_at(p: &[F32x8; 3], x: f32, y: f32) -> F32x8 {
    p[2].mul_add(F32x8::splat(y), p[1].mul_add(F32x8::splat(x), p[0]))
}

/// Lane k of the eight planes `p` as one plane (a0, da/dx, da/dy).
#[inline(always)]
pub fn lane_plane(p: &[F32x8; 3], k: usize) -> [f32; 3] {
    [p[0].to_array()[k], p[1].to_array()[k], p[2].to_array()[k]]
}

/// The packed RGBA8 colour of the [`colour_attributes8`] planes evaluated at a pixel (`v`,
/// from [`planes8_at`]): lanes 2–5 times 1/(lane 1), each converted to unorm8, as the scalar
/// path's `(a/w plane) · (1 / (1/w plane))` and conversion.
#[inline(always)]
pub fn colour_of8(v: F32x8) -> u32 {
    let c = v * F32x8::splat(1.0 / v.lane1());
    let q = crate::convert::unorm_x8(c, 255.0);
    q.permute(crate::wide::I32x8::new([2, 3, 4, 5, 0, 0, 0, 0]))
        .pack_low4_u8()
}
