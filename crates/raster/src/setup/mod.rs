//! Triangle set-up (GL 2.1 §3.5.1; mesa-behaviour.md §4.2): the viewport transform, snapping,
//! winding and facing, culling, the edge functions and the attribute planes — everything done
//! once per triangle before its pixels.
//!
//! * [`viewport`]: clip → window coordinates.
//! * [`edge`]: snapping, the tie rule, winding, edges, the covered-centre test, [`Coverage`].
//! * [`plane`]: llvmpipe's attribute planes and their evaluation.
//! * [`batch`]: eight queued triangles set up at once in lanes, far enough to tell those that
//!   draw nothing and the covered centres of the tiniest.
//!
//! [`TriangleSetup`] is a triangle ready to be rasterized in any rectangle; a
//! [`PreparedVertex`] is a vertex's share of it, computed once for all its triangles.

pub mod batch;
pub mod edge;
pub mod plane;
pub mod viewport;

pub use edge::{pixel_centres, snap, Coverage, Edge, FIXED_ONE, FIXED_ORDER, MAX_FIXED_COORD};
pub use plane::PlaneGeometry;
pub use viewport::{WindowPos, WindowVertex};

use crate::clip::clip_mask;
use crate::state::{CullFace, RasterState, Vertex, MAX_VARYINGS};
use plane::plane_at;
use viewport::{window_position, ViewportXform};

/// Whether a triangle of winding `ccw` (y up) is front facing under glFrontFace (GL 2.1
/// §3.5.1: the sign of the snapped area).
#[inline(always)]
pub fn front_facing(ccw: bool, front_ccw: bool) -> bool {
    ccw == front_ccw
}

/// Whether a triangle of the given facing is culled (glCullFace).
#[inline]
pub fn is_culled(cull: Option<CullFace>, front_facing: bool) -> bool {
    match cull {
        None => false,
        Some(CullFace::FrontAndBack) => true,
        Some(CullFace::Front) => front_facing,
        Some(CullFace::Back) => !front_facing,
    }
}

/// A triangle after set-up: coverage, facing and interpolation, ready to be rasterized
/// within any rectangle.
#[derive(Clone, Debug)]
pub struct TriangleSetup<const N: usize = MAX_VARYINGS> {
    pub coverage: Coverage,
    /// Flat shading: the first [`TriangleSetup::nflat`] varyings are constant (the first
    /// vertex's), the others interpolated.
    pub flat: bool,
    pub(crate) nflat: usize,
    /// Window-space facing from the snapped signed area and glFrontFace.
    pub front_facing: bool,
    /// llvmpipe's f32 depth plane in y-down space: (a0, dz/dx, dz/dy) about the pixel-centre
    /// origin.
    pub(crate) zplane: [f32; 3],
    /// The plane of 1/w (perspective_coef).
    pub(crate) wplane: [f32; 3],
    /// Planes of each varying premultiplied by 1/w; with `flat`, the first vertex's varyings
    /// as constant planes (v, 0, 0).
    pub(crate) vplanes: [[f32; 3]; N],
    pub(crate) fb_height: i32,
    pub(crate) nv: usize,
    /// llvmpipe's polygon offset of this triangle ([`fragment_offset`]), added to each
    /// fragment's depth; 0 without one.
    pub(crate) zoffset: f32,
}

/// llvmpipe's polygon offset of a filled triangle (lp_state_setup.c `lp_do_offset_tri`): from
/// its window positions in set-up order (y down), in f32 unfused,
/// `units + max(|dz/dx|, |dz/dy|) · factor` (a NaN slope picks dz/dx); `units` is already in
/// depth units ([`crate::PolygonOffset::units`]).
pub fn fragment_offset(o: [&WindowPos; 3], factor: f32, units: f32) -> f32 {
    let (dx01, dy01, dz01) = (o[0].x - o[1].x, o[0].y_down - o[1].y_down, o[0].z - o[1].z);
    let (dx20, dy20, dz20) = (o[2].x - o[0].x, o[2].y_down - o[0].y_down, o[2].z - o[0].z);
    let e = dx01 * dy20;
    let f = dy01 * dx20;
    let ooa = 1.0 / (e - f);
    let dzdx = ((dz20 * dy01 - dy20 * dz01) * ooa).abs();
    let dzdy = ((dx20 * dz01 - dz20 * dx01) * ooa).abs();
    let m = if dzdx > dzdy || dzdx.is_nan() || dzdy.is_nan() {
        dzdx
    } else {
        dzdy
    };
    units + m * factor
}

/// The draw module's polygon offset of a triangle (draw_pipe_offset.c `do_offset_tri`), from
/// its window positions in primitive order (y down), in f32 unfused; it is added to each
/// vertex's depth, which is then clamped to [0, 1].
pub fn vertex_offset(v: [&WindowPos; 3], factor: f32, units: f32) -> f32 {
    let (ex, ey, ez) = (v[0].x - v[2].x, v[0].y_down - v[2].y_down, v[0].z - v[2].z);
    let (fx, fy, fz) = (v[1].x - v[2].x, v[1].y_down - v[2].y_down, v[1].z - v[2].z);
    let det = ex * fy - ey * fx;
    let inv_det = 1.0 / det;
    let a = ey * fz - ez * fy;
    let b = ez * fx - ex * fz;
    let dzdx = (a * inv_det).abs();
    let dzdy = (b * inv_det).abs();
    // MAX2(a, b): a > b ? a : b.
    let m = if dzdx > dzdy { dzdx } else { dzdy };
    units + m * factor
}

impl<const N: usize> TriangleSetup<N> {
    /// Sets up a triangle given in window coordinates on a framebuffer of `fb_height` rows.
    /// None when it snaps to zero area, covers no pixel centre, or its coordinates are not
    /// finite / out of range.
    pub fn new(
        w: [&WindowVertex<N>; 3],
        front_ccw: bool,
        nv: usize,
        fb_height: usize,
        nflat: usize,
    ) -> Option<TriangleSetup<N>> {
        Self::from_parts(
            [w[0].pos(), w[1].pos(), w[2].pos()],
            [&w[0].var, &w[1].var, &w[2].var],
            front_ccw,
            nv,
            fb_height,
            nflat,
        )
    }

    /// [`TriangleSetup::new`] in raster state `st`: with its flat shading, and with the
    /// polygon offset llvmpipe's set-up applies ([`RasterState::setup_offset`]).
    pub fn in_state(
        st: &RasterState,
        w: [&WindowVertex<N>; 3],
        nv: usize,
        fb_height: usize,
    ) -> Option<TriangleSetup<N>> {
        let s = Self::new(w, st.front_ccw, nv, fb_height, st.flat_count(nv))?;
        Some(s.offset_in(st, [w[0].pos(), w[1].pos(), w[2].pos()]))
    }

    /// This set-up with llvmpipe's polygon offset in `st`, from the triangle's window
    /// positions `w` (in the order the set-up was given them).
    #[inline]
    pub fn offset_in(mut self, st: &RasterState, w: [WindowPos; 3]) -> TriangleSetup<N> {
        if let Some((factor, units)) = st.setup_offset() {
            let ccw = self.front_facing == st.front_ccw;
            let o = plane::set_up_order(ccw, [&w[0], &w[1], &w[2]]);
            self.zoffset = fragment_offset(o, factor, units);
        }
        self
    }

    /// Perspective planes of `K` more attributes of the triangle this set-up was made from
    /// by [`TriangleSetup::new`] with `front_ccw` true (its window positions `w`, the values
    /// `vals` per vertex, in the order given): the planes of a·(1/w) that
    /// [`TriangleSetup::varyings_at`] evaluates, computed by the same arithmetic. Used for
    /// the coverage coordinates of smooth points and lines.
    pub(crate) fn extra_planes<const K: usize>(
        &self,
        w: [&WindowPos; 3],
        vals: [[f32; K]; 3],
    ) -> [[f32; 3]; K] {
        let ccw = self.front_facing;
        let o = plane::set_up_order(ccw, w);
        let ov = plane::set_up_order(ccw, vals);
        let g = PlaneGeometry::new(o);
        std::array::from_fn(|k| {
            g.plane([
                ov[0][k] * o[0].inv_w,
                ov[1][k] * o[1].inv_w,
                ov[2][k] * o[2].inv_w,
            ])
        })
    }

    /// The 1/w plane's reciprocal at pixel (x, y), as [`TriangleSetup::varyings_at`] uses it.
    #[inline]
    pub(crate) fn one_over_inv_w(&self, x: i32, y: i32) -> f32 {
        1.0 / plane_at(&self.wplane, x as f32, self.row_down(y))
    }

    /// A fragment's window depth from its depth plane's value `z`: with the polygon offset.
    #[inline(always)]
    pub fn offset_depth(&self, z: f32) -> f32 {
        z + self.zoffset
    }

    /// [`TriangleSetup::new`] from window positions and the vertices' varyings; with `flat`
    /// the varying planes are not computed (the first vertex's varyings are used as they are).
    pub fn from_parts(
        w: [WindowPos; 3],
        var: [&[f32; N]; 3],
        front_ccw: bool,
        nv: usize,
        fb_height: usize,
        nflat: usize,
    ) -> Option<TriangleSetup<N>> {
        let f = [
            fixed_position(&w[0], fb_height)?,
            fixed_position(&w[1], fb_height)?,
            fixed_position(&w[2], fb_height)?,
        ];
        Self::from_fixed(f, w, var, front_ccw, nv, fb_height, nflat)
    }

    /// [`TriangleSetup::from_parts`] with the vertices' snapped positions
    /// ([`fixed_position`]) already computed.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub fn from_fixed(
        f: [[i64; 2]; 3],
        w: [WindowPos; 3],
        var: [&[f32; N]; 3],
        front_ccw: bool,
        nv: usize,
        fb_height: usize,
        nflat: usize,
    ) -> Option<TriangleSetup<N>> {
        let xs = [f[0][0], f[1][0], f[2][0]];
        let ys = [f[0][1], f[1][1], f[2][1]];
        let (coverage, ccw) = Coverage::of_polygon::<3>(&xs, &ys)?;
        let b = coverage.bbox;
        if b.0 > b.2 || b.1 > b.3 {
            // No pixel centre inside the bounding box: nothing to rasterize (most of the
            // triangles of a mesh finer than the pixel grid).
            return None;
        }
        if (b.2 - b.0 + 1) as i64 * (b.3 - b.1 + 1) as i64 <= 4 && !coverage.covers_any_of(b) {
            // A few candidate pixels, none covered: no planes needed.
            return None;
        }
        let nv = nv.min(N);
        let o = plane::set_up_order(ccw, [&w[0], &w[1], &w[2]]);
        let ov = plane::set_up_order(ccw, var);
        let g = PlaneGeometry::new(o);
        let zplane = g.plane([o[0].z, o[1].z, o[2].z]);
        let wplane = g.plane([o[0].inv_w, o[1].inv_w, o[2].inv_w]);
        let mut vplanes = [[0.0f32; 3]; N];
        // Flat varyings are the first vertex's (the caller passes the provoking vertex's in
        // every vertex), the others perspective planes.
        let nflat = nflat.min(nv);
        for (p, &v) in vplanes.iter_mut().zip(var[0].iter()).take(nflat) {
            *p = [v, 0.0, 0.0];
        }
        for (k, p) in vplanes.iter_mut().enumerate().take(nv).skip(nflat) {
            *p = g.plane([
                ov[0][k] * o[0].inv_w,
                ov[1][k] * o[1].inv_w,
                ov[2][k] * o[2].inv_w,
            ]);
        }
        Some(TriangleSetup {
            coverage,
            flat: nflat > 0,
            nflat,
            front_facing: front_facing(ccw, front_ccw),
            zplane,
            wplane,
            vplanes,
            fb_height: fb_height as i32,
            nv,
            zoffset: 0.0,
        })
    }

    /// The y-down row of GL row `y`.
    #[inline(always)]
    pub(crate) fn row_down(&self, y: i32) -> f32 {
        (self.fb_height - 1 - y) as f32
    }

    /// Window depth at the centre of pixel (x, y), linear in screen space, evaluated as
    /// llvmpipe's fragment shader does: [`plane_at`] on the y-down pixel coordinates. This
    /// reproduces Mesa's stored depth exactly (tests/mesa_fixture.rs), which matters for
    /// depth-test ties.
    #[inline]
    pub fn depth_at(&self, x: i32, y: i32) -> f32 {
        self.offset_depth(plane_at(&self.zplane, x as f32, self.row_down(y)))
    }

    /// Perspective-correct varyings at the centre of pixel (x, y) into `out[..nv]`, as
    /// llvmpipe's fragment shader computes them: each (a/w) plane and the 1/w plane
    /// evaluated with [`plane_at`], then `a = (a/w) · (1 / (1/w))`.
    #[inline]
    pub fn varyings_at(&self, x: i32, y: i32, out: &mut [f32]) {
        for (o, p) in out.iter_mut().zip(&self.vplanes).take(self.nflat) {
            *o = p[0];
        }
        if self.nflat >= self.nv {
            return;
        }
        let (xf, yf) = (x as f32, self.row_down(y));
        let oow = 1.0 / plane_at(&self.wplane, xf, yf);
        let interpolated = out.iter_mut().zip(&self.vplanes).take(self.nv);
        for (o, p) in interpolated.skip(self.nflat) {
            *o = plane_at(p, xf, yf) * oow;
        }
    }

    /// The constant varyings of a flat triangle (those from `nv` on are 0).
    pub(crate) fn flat_values(&self) -> [f32; N] {
        self.vplanes.map(|p| p[0])
    }

    /// Number of interpolated varyings.
    pub fn num_varyings(&self) -> usize {
        self.nv
    }
}

/// A vertex's snapped fixed-point position (x, y up) as triangle set-up uses it; None when a
/// coordinate is not finite or out of range (the vertex's triangles are not drawn).
#[inline]
pub fn fixed_position(w: &WindowPos, fb_height: usize) -> Option<[i64; 2]> {
    if !w.z.is_finite() || !w.inv_w.is_finite() {
        return None;
    }
    // llvmpipe snaps gallium's y-down coordinate; flip the fixed-point value so that sample
    // row j_d maps to GL row H−1−j_d (identical to snapping y up whenever both floats are
    // exact, which mesa-behaviour.md §4.2's model assumes).
    Some([
        snap(w.x)?,
        (fb_height as i64 - 1) * FIXED_ONE - snap(w.y_down)?,
    ])
}

/// A vertex prepared once for all the triangles that share it: its window position and,
/// when it is inside the view volume, its snapped position ([`fixed_position`]), packed in
/// 28 bytes (the rasterizing threads read three per triangle; `repr(C)` for the lane
/// gathers of [`batch`]).
#[derive(Clone, Copy, Debug)]
#[repr(C)]
pub struct PreparedVertex {
    pub pos: WindowPos,
    /// The snapped position (|value| < 2^30 + rows · 256), or [`OUTSIDE`] / [`UNSNAPPED`]
    /// in the first component.
    fixed: [i32; 2],
}

/// `PreparedVertex::fixed[0]` of a vertex outside the view volume.
const OUTSIDE: i32 = i32::MIN;
/// `PreparedVertex::fixed[0]` of a vertex inside the view volume without a snapped position
/// (a coordinate not finite or out of range: triangles using it are not drawn).
pub(crate) const UNSNAPPED: i32 = i32::MIN + 1;
/// [`PreparedVertex`]'s size and the offset of its snapped position, in i32 words.
pub(crate) const PREPARED_WORDS: usize = std::mem::size_of::<PreparedVertex>() / 4;
pub(crate) const PREPARED_FIXED_WORD: usize = std::mem::offset_of!(PreparedVertex, fixed) / 4;
const _: () = assert!(std::mem::size_of::<PreparedVertex>().is_multiple_of(4));

impl PreparedVertex {
    /// Prepares `pos` (the window position of a vertex inside the view volume when
    /// `inside`) on a framebuffer `fb_height` rows high.
    #[inline]
    pub fn new(inside: bool, pos: WindowPos, fb_height: usize) -> PreparedVertex {
        let fixed = if !inside {
            [OUTSIDE, 0]
        } else {
            fixed_position(&pos, fb_height)
                .and_then(|[x, y]| Some([i32::try_from(x).ok()?, i32::try_from(y).ok()?]))
                .unwrap_or([UNSNAPPED, 0])
        };
        PreparedVertex { pos, fixed }
    }

    /// Whether the vertex lies inside the view volume (no clip plane cuts it).
    #[inline(always)]
    pub fn inside(&self) -> bool {
        self.fixed[0] != OUTSIDE
    }

    /// The snapped position of a vertex inside the view volume (None: not drawable, or
    /// outside).
    #[inline(always)]
    pub fn fixed(&self) -> Option<[i64; 2]> {
        self.fixed32().map(|[x, y]| [x as i64, y as i64])
    }

    /// [`PreparedVertex::fixed`] as stored.
    #[inline(always)]
    pub fn fixed32(&self) -> Option<[i32; 2]> {
        (self.fixed[0] > UNSNAPPED).then_some(self.fixed)
    }
}

/// The preparation of one vertex ([`PreparedVertex`]) for a raster state and framebuffer
/// height, for callers that prepare each vertex as they produce it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Preparer {
    xform: ViewportXform,
    fb_height: usize,
    planes: crate::state::UserClipPlanes,
}

impl Preparer {
    pub fn new(st: &RasterState, fb_height: usize) -> Preparer {
        Preparer {
            xform: st.viewport_xform(fb_height),
            fb_height,
            planes: st.clip_planes,
        }
    }

    /// The prepared form of `v`.
    #[inline]
    pub fn prepare<const N: usize>(&self, v: &Vertex<N>) -> PreparedVertex {
        PreparedVertex::new(
            clip_mask(&v.clip, &self.planes) == 0,
            window_position(v, &self.xform, true),
            self.fb_height,
        )
    }
}

/// A triangle's snapped vertex positions ([`fixed_position`], all within i32) and the least
/// and greatest of their y.
#[derive(Clone, Copy, Debug)]
pub struct Snapped {
    pub xs: [i32; 3],
    pub ys: [i32; 3],
    pub ylo: i32,
    pub yhi: i32,
}

impl Snapped {
    #[inline(always)]
    pub fn new(f: [[i32; 2]; 3]) -> Snapped {
        let ys = [f[0][1], f[1][1], f[2][1]];
        Snapped {
            xs: [f[0][0], f[1][0], f[2][0]],
            ys,
            ylo: ys[0].min(ys[1]).min(ys[2]),
            yhi: ys[0].max(ys[1]).max(ys[2]),
        }
    }

    /// The snapped positions of three prepared vertices inside the view volume (None: one
    /// is outside or not drawable).
    #[inline(always)]
    pub fn of(p: [&PreparedVertex; 3]) -> Option<Snapped> {
        Some(Snapped::new([
            p[0].fixed32()?,
            p[1].fixed32()?,
            p[2].fixed32()?,
        ]))
    }

    /// The GL rows of pixel centres the triangle may cover.
    #[inline(always)]
    pub fn rows(&self) -> (i32, i32) {
        pixel_centres(self.ylo as i64, self.yhi as i64)
    }

    /// As i64 pairs, for [`TriangleSetup::from_fixed`].
    #[inline(always)]
    pub fn wide(&self) -> [[i64; 2]; 3] {
        std::array::from_fn(|k| [self.xs[k] as i64, self.ys[k] as i64])
    }
}

/// Clips a triangle (clip coordinates, varyings already flat for flat shading) and sets up
/// the resulting fan, culled triangles removed, handing each set-up to `f` (mesa-behaviour.md
/// §4.1: unclipped triangles use the fused viewport transform, clipper-made vertices the
/// unfused one).
pub fn clip_and_set_up<const N: usize>(
    st: &RasterState,
    fb_height: usize,
    v: [&Vertex<N>; 3],
    mut f: impl FnMut(TriangleSetup<N>),
) {
    if st.cull == Some(CullFace::FrontAndBack) {
        return;
    }
    let nv = st.num_varyings.min(N);
    let mut emit = |s: Option<TriangleSetup<N>>| {
        if let Some(s) = s {
            if !is_culled(st.cull, s.front_facing) {
                f(s);
            }
        }
    };
    if v.iter().all(|v| clip_mask(&v.clip, &st.clip_planes) == 0) {
        // Inside the view volume: the clipper passes the triangle on unchanged.
        let xform = st.viewport_xform(fb_height);
        let pos = v.map(|v| window_position(v, &xform, true));
        let var = v.map(|v| &v.var);
        let s = TriangleSetup::from_parts(pos, var, st.front_ccw, nv, fb_height, st.flat_count(nv));
        emit(s.map(|s| s.offset_in(st, pos)));
        return;
    }
    let Some(poly) = crate::clip::clip_triangle(v, nv, &st.clip_planes) else {
        return;
    };
    let win = |i: usize| {
        if poly.generated[i] {
            st.to_window_clipped(&poly.verts[i], fb_height)
        } else {
            st.to_window(&poly.verts[i], fb_height)
        }
    };
    for [a, b, c] in poly.fan_indices() {
        let w = [win(a), win(b), win(c)];
        emit(TriangleSetup::in_state(
            st,
            [&w[0], &w[1], &w[2]],
            nv,
            fb_height,
        ));
    }
}

/// [`clip_and_set_up`] for a triangle whose vertices are prepared: one inside the view
/// volume is set up from the prepared window positions and `var` (for flat shading the
/// provoking vertex's, three times); others go through the clipper with `v`.
pub fn set_up_prepared<const N: usize>(
    st: &RasterState,
    fb_height: usize,
    v: [&Vertex<N>; 3],
    p: [&PreparedVertex; 3],
    var: [&[f32; N]; 3],
    mut f: impl FnMut(TriangleSetup<N>),
) {
    if st.cull == Some(CullFace::FrontAndBack) {
        return;
    }
    if p.iter().all(|p| p.inside()) {
        let Some(s) = Snapped::of(p) else {
            return;
        };
        let pos = [p[0].pos, p[1].pos, p[2].pos];
        let nv = st.num_varyings.min(N);
        let s = TriangleSetup::from_fixed(
            s.wide(),
            pos,
            var,
            st.front_ccw,
            nv,
            fb_height,
            st.flat_count(nv),
        );
        if let Some(s) = s.map(|s| s.offset_in(st, pos)) {
            if !is_culled(st.cull, s.front_facing) {
                f(s);
            }
        }
        return;
    }
    clip_and_set_up(st, fb_height, v, f);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wv(x: f32, y: f32, iw: f32, c: f32) -> WindowVertex {
        let mut var = [0.0; MAX_VARYINGS];
        var[0] = c;
        WindowVertex {
            x,
            y,
            y_down: 64.0 - y,
            z: 0.5,
            inv_w: iw,
            var,
        }
    }

    /// The double-precision model of probes/ref_raster.c (perspective-correct barycentrics
    /// from the unsnapped window positions at the pixel centre); within 1 LSB of llvmpipe.
    fn model_f64(w: [&WindowVertex; 3], x: i32, y: i32) -> f32 {
        let (wx, wy) = (w.map(|v| v.x as f64), w.map(|v| v.y as f64));
        let (dx10, dy10) = (wx[1] - wx[0], wy[1] - wy[0]);
        let (dx20, dy20) = (wx[2] - wx[0], wy[2] - wy[0]);
        let inv_den = 1.0 / (dx10 * dy20 - dx20 * dy10);
        let px = x as f64 + 0.5 - wx[0];
        let py = y as f64 + 0.5 - wy[0];
        let l1 = (px * dy20 - dx20 * py) * inv_den;
        let l2 = (dx10 * py - px * dy10) * inv_den;
        let l = [1.0 - l1 - l2, l1, l2];
        let q: [f64; 3] = std::array::from_fn(|k| l[k] * w[k].inv_w as f64);
        let r = 1.0 / (q[0] + q[1] + q[2]);
        ((0..3).map(|k| q[k] * r * w[k].var[0] as f64).sum::<f64>()) as f32
    }

    #[test]
    fn f32_planes_agree_with_the_f64_model() {
        let a = wv(3.25, 4.5, 1.0, 0.0);
        let b = wv(60.5, 10.0, 0.4, 1.0);
        let c = wv(20.0, 61.75, 1.7, 0.3);
        let s = TriangleSetup::new([&a, &b, &c], true, 1, 64, 0).unwrap();
        let mut p = [0.0; MAX_VARYINGS];
        let mut n = 0;
        s.coverage.for_each_pixel((0, 0, 64, 64), |x, y| {
            s.varyings_at(x, y, &mut p);
            let q = model_f64([&a, &b, &c], x, y);
            assert!((p[0] - q).abs() < 1e-5, "({x},{y}): {} vs {q}", p[0]);
            n += 1;
        });
        assert!(n > 1000);
    }
}
