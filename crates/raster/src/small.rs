//! Small unclipped triangles drawn straight from their vertices' window positions, for the
//! plain RGBA8 state with the vector kernel (§3.5.1 coverage, §3.5.1–2 interpolation, §4.1
//! depth test): edge functions over the triangle's box of pixels (at most 64 × 64, in strips
//! of eight columns) tested eight lanes at a time, the attribute planes computed only
//! when a pixel is covered (eight attributes at once), and no `TriangleSetup` built or copied.
//!
//! Every value is computed with the operations of the general path
//! (`TriangleSetup::from_fixed` and `rasterize_triangle` → `simd_spans`): the same edges, the
//! same unfused plane arithmetic per lane, the same per-pixel operations (`simd::shade_box` as
//! `simd::shade_span_group`). Tested pixel for pixel against it in
//! `triangle::tests::small_path_matches_the_general_path`.

use crate::fragment::FragmentOps;
use crate::framebuffer::{ColorRows, Target};
use crate::simd::{self, BoxEdges, BoxLayout, Colors, Cover, DepthState, KNOWN_BOX};
use crate::triangle::{
    is_culled, pixel_centres, unorm_lane, BandSet, PlaneGeometry, FIXED_ONE, FIXED_ORDER,
};
use crate::{ColorSum, CompareFunc, CullFace, RasterState, Shader, WindowPos, MAX_VARYINGS};

/// What the small path needs of a batch's state, derived once per batch.
pub(crate) struct SmallPath {
    depth: DepthState,
    /// The colour sum for back- (0) and front-facing (1) triangles.
    color: [Option<ColorSum>; 2],
    flat: bool,
    nv: usize,
    front_ccw: bool,
    cull: Option<CullFace>,
    fb_height: i32,
    region: (i32, i32, i32, i32),
}

impl SmallPath {
    /// None when the batch's state is not the plain one the vector kernel handles.
    pub(crate) fn new(
        st: &RasterState,
        ops: &FragmentOps,
        sh: &dyn Shader,
        t: &Target,
        fb_height: usize,
        region: (i32, i32, i32, i32),
    ) -> Option<SmallPath> {
        let plain = ops.alpha_test.is_none()
            && ops.stencil.is_none()
            && ops.blend.is_none()
            && ops.color_mask == [true; 4]
            && ops.clamp
            && matches!(t.color, ColorRows::Rgba8(_));
        if !plain || ops.depth_bits > 24 || t.width < 8 {
            return None;
        }
        Some(SmallPath {
            depth: (
                ops.depth_func.unwrap_or(CompareFunc::Always),
                ((1u32 << ops.depth_bits) - 1) as f32,
                ops.depth_write,
            ),
            color: [sh.color_sum(false), sh.color_sum(true)],
            flat: st.flat_shading,
            nv: st.num_varyings.min(MAX_VARYINGS),
            front_ccw: st.front_ccw,
            cull: st.cull,
            fb_height: fb_height as i32,
            region,
        })
    }

    /// Draws the triangle with snapped positions `t`, window positions `pos` and varyings
    /// `var` (for flat shading the provoking vertex's, three times) on the bands of `bands`
    /// it reaches; true when done (drawn, or nothing to draw), false when the triangle is not
    /// small or its colours are not a plain colour sum (the caller sets it up the general way).
    pub(crate) fn draw(
        &self,
        t: &Snapped,
        pos: [&WindowPos; 3],
        var: [&[f32; MAX_VARYINGS]; 3],
        bands: &mut BandSet<'_>,
    ) -> bool {
        let (xs, ys) = (t.xs, t.ys);
        let (minx, maxx) = (xs[0].min(xs[1]).min(xs[2]), xs[0].max(xs[1]).max(xs[2]));
        let (miny, maxy) = (t.ylo, t.yhi);
        // Coverage::new's box of pixel centres, clipped to the region.
        let ((bx0, bx1), (by0, by1)) = (
            pixel_centres(minx as i64, maxx as i64),
            pixel_centres(miny as i64, maxy as i64),
        );
        let r = self.region;
        let (x0, x1) = (bx0.max(r.0), bx1.min(r.2 - 1));
        let (y0, y1) = (by0.max(r.1), by1.min(r.3 - 1));
        if x0 > x1 || y0 > y1 {
            // No pixel centre (zero-area triangles included).
            return true;
        }
        let (w, h) = (x1 - x0 + 1, y1 - y0 + 1);
        // Vertices under SPAN apart, which bounds the box to 64 × 64 centres. Others are not
        // small, or reach past the draw region (their box was clipped to it): the general
        // path sets them up.
        let span = |lo: i32, hi: i32| (hi as i64 - lo as i64) < SPAN;
        if !(span(minx, maxx) && span(miny, maxy)) {
            return false;
        }
        // The edges in i32 about the first centre (|coordinate| < SPAN there, as the
        // centre lies in minx..=maxx × miny..=maxy); boxes of at most KNOWN_BOX × KNOWN_BOX
        // centres tested before anything else.
        let (ox, oy) = (x0 << FIXED_ORDER, y0 << FIXED_ORDER);
        let rx = xs.map(|x| x - ox);
        let ry = ys.map(|y| y - oy);
        let Some(ccw) = winding(rx, ry) else {
            return true;
        };
        let front = ccw == self.front_ccw;
        if is_culled(self.cull, front) {
            return true;
        }
        if w <= KNOWN_BOX as i32 && h <= KNOWN_BOX as i32 {
            let e = small_edges(rx, ry, ccw);
            // The covered centres (bit dx + KNOWN_BOX·dy). Covered: every edge value ≥ 0,
            // i.e. the sign bit of their OR clear.
            let covers = |dx: i32, dy: i32| {
                let v = |k: usize| e.0[k] + dx * e.1[k] + dy * e.2[k];
                ((v(0) | v(1) | v(2)) >= 0) as u32
            };
            let mut bits = 0;
            for dy in 0..h {
                for dx in 0..w {
                    bits |= covers(dx, dy) << (dx + KNOWN_BOX as i32 * dy);
                }
            }
            if bits == 0 {
                return true;
            }
            return self.draw_known((x0, y0, bits, ccw), pos, var, bands);
        }
        let Some(cs) = self.plain_color_sum(front) else {
            return false;
        };
        let g = Self::geometry(ccw, pos);
        // The lines beside the box asked for unless those of a box in the same rows, at most
        // a few columns from it, were just asked for (the other triangle of a strip's quad).
        // A triangle the early depth test rejects asks for the depth lines only.
        let hidden = self.occluded((ccw, front), pos, &g, (x0, x1, y0, y1), bands);
        let p = bands.prefetched;
        let again = y0 >= p.2 && y1 <= p.3 && (x0 - p.0).abs() <= 4 && (x1 - p.1).abs() <= 4;
        if !again {
            prefetch_beside(bands.reached(y0, y1), (x0, x1, y0, y1), !hidden);
            bands.prefetched = (x0, x1, y0, y1);
        }
        if hidden {
            return true;
        }
        let (e0, sx, sy) = small_edges(rx, ry, ccw);
        let mut planes: Option<Planes> = None;
        for t in bands.reached(y0, y1) {
            let (lo, hi) = (
                y0.max(t.row0 as i32),
                (y1 + 1).min((t.row0 + t.rows) as i32),
            );
            if lo >= hi {
                continue;
            }
            // Columns in strips of at most eight.
            let mut sx0 = x0;
            while sx0 <= x1 {
                let dx = sx0 - x0;
                let be = BoxEdges {
                    x0: sx0,
                    y0,
                    w: (x1 - sx0 + 1).min(MAX_STRIP),
                    e0: [0, 1, 2].map(|k| e0[k] + dx * sx[k]),
                    sx,
                    sy,
                };
                sx0 += MAX_STRIP;
                let layout = BoxLayout::new(&be, hi - lo, t.width);
                // Pairs of rows through their masks (an empty strip skipped); rows through
                // the edges, tested as the strip is drawn.
                let cover = if layout.pairs {
                    // SAFETY: this module exists only when the build enables AVX2 and FMA.
                    let masks = unsafe { simd::box_masks(&be, layout, (lo, hi)) };
                    if masks == 0 {
                        continue;
                    }
                    Cover::Masks(masks)
                } else {
                    Cover::Edges(&be)
                };
                let p = planes
                    .get_or_insert_with(|| Self::planes(self.pixel_planes(ccw, pos, var, cs, &g)));
                let colors = match &p.color {
                    PlaneColor::Flat(c) => Colors::Flat(*c),
                    PlaneColor::Persp { w, rgba } => Colors::Persp { w, planes: rgba },
                };
                let geometry = (t.stride, t.row0, self.fb_height);
                let ColorRows::Rgba8(color) = &mut t.color else {
                    return false;
                };
                let depth = t.depth.as_deref_mut().map(|d| (d, self.depth));
                // SAFETY: as above.
                unsafe {
                    simd::draw_box(
                        color,
                        depth,
                        geometry,
                        layout,
                        (lo, hi),
                        cover,
                        &p.z,
                        &colors,
                    )
                };
            }
        }
        true
    }

    /// The colour sum of `front`-facing triangles when it is one the small path draws: a plain
    /// RGBA primary within the interpolated varyings and no secondary colour (flat shading
    /// takes any, summed once per triangle).
    fn plain_color_sum(&self, front: bool) -> Option<ColorSum> {
        let cs = self.color[front as usize]?;
        (self.flat || (cs.secondary.is_none() && cs.primary + 4 <= self.nv)).then_some(cs)
    }

    /// [`SmallPath::draw`] for a triangle whose box of at most [`KNOWN_BOX`] × [`KNOWN_BOX`]
    /// centres from (x0, y0), covered centres `bits` (non-zero) and winding are known
    /// (`simd::reject8`, the same arithmetic), not culled: false when its colours are not a
    /// plain colour sum (the caller draws it the general way).
    pub(crate) fn draw_known(
        &self,
        (x0, y0, bits, ccw): (i32, i32, u32, bool),
        pos: [&WindowPos; 3],
        var: [&[f32; MAX_VARYINGS]; 3],
        bands: &mut BandSet<'_>,
    ) -> bool {
        let Some(cs) = self.plain_color_sum(ccw == self.front_ccw) else {
            return false;
        };
        // (No early depth test: such a box has too few pixels for it to pay.)
        let p = self.pixel_planes(ccw, pos, var, cs, &Self::geometry(ccw, pos));
        self.draw_pixels((x0, y0), bits, &p, bands);
        true
    }

    /// Whether every pixel of columns x0..=x1 and rows y0..=y1 of this thread's band that the
    /// triangle with window positions `pos`, winding and facing (`ccw`, `front`) and
    /// [`SmallPath::geometry`] `g` covers fails the depth test ([`EarlyDepth`]; false
    /// without one, or when the test is skipped).
    #[inline(always)]
    fn occluded(
        &self,
        (ccw, front): (bool, bool),
        pos: [&WindowPos; 3],
        g: &PlaneGeometry,
        b: (i32, i32, i32, i32),
        bands: &mut BandSet<'_>,
    ) -> bool {
        let (Some(early), [band]) = bands.early_depth_and_band() else {
            return false;
        };
        if !early.worth_testing(front) {
            return false;
        }
        // The depth plane as pixel_planes computes it.
        let o = if ccw { pos } else { [pos[1], pos[0], pos[2]] };
        let z = g.plane([o[0].z, o[1].z, o[2].z]);
        let hit = least_depth(&z, b, self.fb_height, self.depth.1)
            .is_some_and(|lo| early.fails(band, b, lo));
        early.record(front, hit);
        #[cfg(test)]
        if hit {
            EARLY_HITS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        }
        hit
    }

    /// Draws the covered centres `bits` (bit dx + KNOWN_BOX·dy: pixel (x0 + dx, y0 + dy)) of
    /// a box of at most [`KNOWN_BOX`] × [`KNOWN_BOX`] one by one, with [`simd::draw_box`]'s
    /// per-pixel operations in scalar form (the same fused multiply-adds, division, unorm
    /// conversions and depth test).
    fn draw_pixels(
        &self,
        (x0, y0): (i32, i32),
        mut bits: u32,
        p: &PixelPlanes,
        bands: &mut BandSet<'_>,
    ) {
        let (func, scale, write) = self.depth;
        let at = |q: &[f32; 3], xf: f32, yd: f32| q[2].mul_add(yd, q[1].mul_add(xf, q[0]));
        // unorm_lane: rne(clamp01(v)·scale), NaN → 0 (one rounding instruction here;
        // f32::max/min return the non-NaN operand, clamp would keep the NaN).
        #[allow(clippy::manual_clamp)]
        let unorm = |v: f32, scale: f32| (v.max(0.0).min(1.0) * scale).round_ties_even() as u32;
        // The bands of this thread the box's rows reach (bits is non-zero).
        let k = KNOWN_BOX as u32;
        let rows = (31 - bits.leading_zeros()) / k;
        let ts = bands.reached(y0, y0 + rows as i32);
        while bits != 0 {
            let b = bits.trailing_zeros();
            bits &= bits - 1;
            let (x, y) = (x0 + (b % k) as i32, y0 + (b / k) as i32);
            let Some(t) = ts
                .iter_mut()
                .find(|t| (t.row0..t.row0 + t.rows).contains(&(y as usize)))
            else {
                continue;
            };
            let o = t.index(x, y);
            let (xf, yd) = (x as f32, (self.fb_height - 1 - y) as f32);
            // The depth at the pixel and its colour source: Gouraud, the eight planes' values
            // there.
            enum Colour {
                Lanes(std::arch::x86_64::__m256),
                Packed(u32),
            }
            let (zv, colour) = match p {
                PixelPlanes::Lanes(r) => {
                    // SAFETY: this module exists only when the build enables AVX2 and FMA.
                    let v = unsafe { simd::planes8_at(r, xf, yd) };
                    // SAFETY: as above.
                    let z = unsafe { std::arch::x86_64::_mm256_cvtss_f32(v) };
                    (z, Colour::Lanes(v))
                }
                PixelPlanes::Flat { z, c } => (at(z, xf, yd), Colour::Packed(*c)),
            };
            if let Some(d) = t.depth.as_deref_mut() {
                let z = unorm(zv, scale);
                if !func.test(z, d[o]) {
                    continue;
                }
                if write {
                    d[o] = z;
                }
            }
            let px = match colour {
                // SAFETY: as above.
                Colour::Lanes(v) => unsafe { simd::planes8_color(v) },
                Colour::Packed(c) => c,
            };
            // (Always RGBA8: SmallPath::new requires it.)
            if let ColorRows::Rgba8(color) = &mut t.color {
                color[o] = px.to_le_bytes();
            }
        }
    }

    /// The depth plane and the colour source (TriangleSetup::from_fixed's planes for the
    /// varyings `rasterize_triangle` reads) of [`SmallPath::pixel_planes`]' planes.
    fn planes(p: PixelPlanes) -> Planes {
        match p {
            PixelPlanes::Flat { z, c } => Planes {
                z,
                color: PlaneColor::Flat(c),
            },
            PixelPlanes::Lanes(r) => {
                let plane = |k: usize| [r[0][k], r[1][k], r[2][k]];
                Planes {
                    z: plane(0),
                    color: PlaneColor::Persp {
                        w: plane(1),
                        rgba: [plane(2), plane(3), plane(4), plane(5)],
                    },
                }
            }
        }
    }

    /// The plane geometry of a triangle of winding `ccw` (lp_setup_tri.c hands clockwise
    /// triangles to the set-up code as (v1, v0, v2)).
    #[inline(always)]
    fn geometry(ccw: bool, pos: [&WindowPos; 3]) -> PlaneGeometry {
        PlaneGeometry::new(if ccw { pos } else { [pos[1], pos[0], pos[2]] })
    }

    /// A triangle's planes as computed, with its [`SmallPath::geometry`] `g`: flat shading's
    /// planes, or the eight planes of `simd::planes8` (z, 1/w, RGBA/w).
    #[inline(always)]
    fn pixel_planes(
        &self,
        ccw: bool,
        pos: [&WindowPos; 3],
        var: [&[f32; MAX_VARYINGS]; 3],
        cs: ColorSum,
        g: &PlaneGeometry,
    ) -> PixelPlanes {
        let (o, ov) = if ccw {
            (pos, var)
        } else {
            ([pos[1], pos[0], pos[2]], [var[1], var[0], var[2]])
        };
        if self.flat {
            // color_sum_of on the first vertex's varyings, those from nv on read as 0 (as
            // TriangleSetup's flat planes hold them).
            let v = var[0];
            let at = |k: usize| if k < self.nv { v[k] } else { 0.0 };
            let p = cs.primary;
            let mut c = [at(p), at(p + 1), at(p + 2), at(p + 3)];
            if let Some(s) = cs.secondary {
                for (k, ck) in c.iter_mut().take(3).enumerate() {
                    *ck += at(s + k);
                }
            }
            let u = |v: f32| unorm_lane(v, 255.0);
            return PixelPlanes::Flat {
                z: g.plane([o[0].z, o[1].z, o[2].z]),
                c: u(c[0]) | u(c[1]) << 8 | u(c[2]) << 16 | u(c[3]) << 24,
            };
        }
        let p = cs.primary;
        // The vertices' z, 1/w and RGBA/w (plain_color_sum checked p + 4 ≤ nv), built in
        // registers (an array of scalar stores read back as a vector stalls the load).
        let a = [0, 1, 2].map(|k| {
            let rgba: &[f32; 4] = ov[k][p..p + 4].try_into().expect("four colour varyings");
            // SAFETY: as in `draw`.
            unsafe { simd::attributes8(o[k].z, o[k].inv_w, rgba) }
        });
        // SAFETY: as in `draw`.
        PixelPlanes::Lanes(unsafe { simd::planes8(a, g.terms()) })
    }
}

/// The small path takes triangles whose vertices span less than this (fixed point, 64 pixels)
/// in x and in y (a smaller span than any box it draws, unless the box was clipped to the
/// draw region), their edges computed in i32 ([`small_edges`]): coordinates about a pixel centre of
/// the box below 2^14, edge values there below 2^29, steps per pixel below 2^22, so that
/// every lane of a box (at most 71 columns and 65 rows from that centre, counting a window
/// moved left and the step past the last row) stays below 2^29 + 136·2^22 < 2^31.
const SPAN: i64 = 64 * FIXED_ONE;

/// Whether the triangle with vertices (`rx`, `ry`) relative to a pixel centre, |value| <
/// [`SPAN`], is counter-clockwise; None for zero area (exact in i32 for such values).
#[inline(always)]
fn winding(rx: [i32; 3], ry: [i32; 3]) -> Option<bool> {
    let area2 = (rx[1] - rx[0]) * (ry[2] - ry[0]) - (rx[2] - rx[0]) * (ry[1] - ry[0]);
    (area2 != 0).then_some(area2 > 0)
}

/// The edges of a triangle with vertices (`rx`, `ry`) relative to a pixel centre, |value| <
/// [`SPAN`], and winding `ccw` ([`winding`]): per edge (in Coverage::new's order) its value
/// at the origin and its steps per pixel in x and y. Edge::new's arithmetic translated to
/// the origin (E(X, Y) = dy·(xa − X) − dx·(ya − Y) − t), exact in i32 for such values.
#[inline(always)]
fn small_edges(rx: [i32; 3], ry: [i32; 3], ccw: bool) -> BoxEdgeValues {
    // of_polygon's vertex pairs: counter-clockwise (0,1) (1,2) (2,0), else (0,2) (2,1) (1,0).
    let pairs = if ccw {
        [(0, 1), (1, 2), (2, 0)]
    } else {
        [(0, 2), (2, 1), (1, 0)]
    };
    let mut e = ([0; 3], [0; 3], [0; 3]);
    for (k, (i, j)) in pairs.into_iter().enumerate() {
        let (dx, dy) = (rx[j] - rx[i], ry[j] - ry[i]);
        let tie_in = dy < 0 || (dy == 0 && dx > 0);
        e.0[k] = dy * rx[i] - dx * ry[i] - if tie_in { 0 } else { 1 };
        e.1[k] = -dy * FIXED_ONE as i32;
        e.2[k] = dx * FIXED_ONE as i32;
    }
    e
}

/// Three edges' values at a box's first pixel centre and their steps per pixel in x and y.
type BoxEdgeValues = ([i32; 3], [i32; 3], [i32; 3]);

/// A triangle's snapped vertex positions ([`crate::triangle::fixed_position`], all within
/// i32) and the least and greatest of their y.
pub(crate) struct Snapped {
    pub xs: [i32; 3],
    pub ys: [i32; 3],
    pub ylo: i32,
    pub yhi: i32,
}

impl Snapped {
    #[inline(always)]
    pub(crate) fn new(xs: [i32; 3], ys: [i32; 3]) -> Snapped {
        Snapped {
            xs,
            ys,
            ylo: ys[0].min(ys[1]).min(ys[2]),
            yhi: ys[0].max(ys[1]).max(ys[2]),
        }
    }
}

/// The least depth value, as stored (`unorm` with `scale`), that the depth plane `z` (a0,
/// dz/dx, dz/dy, evaluated at pixel (x, y) as fma(dz/dy, H − 1 − y, fma(dz/dx, x, a0)) on a
/// framebuffer H = `fb_height` rows high) can give a pixel of columns x0..=x1 and rows
/// y0..=y1; None when the plane is not finite there. The affine plane is least at a corner
/// of the box; each pixel's two fused roundings are within 2^-23·S of the exact value (S: the
/// sum of the terms' magnitudes), so the least corner value as computed, less 2^-20·S (which
/// also covers this subtraction's and S's own roundings and an ulp in each coefficient), is
/// below every pixel's value, and
/// `unorm` never decreases.
#[inline(always)]
fn least_depth(
    z: &[f32; 3],
    (x0, x1, y0, y1): (i32, i32, i32, i32),
    fb_height: i32,
    scale: f32,
) -> Option<u32> {
    let [a0, dx, dy] = *z;
    let (xa, xb) = (x0 as f32, x1 as f32);
    let (ya, yb) = ((fb_height - 1 - y0) as f32, (fb_height - 1 - y1) as f32);
    let at = |x: f32, y: f32| dy.mul_add(y, dx.mul_add(x, a0));
    let lo = at(xa, ya).min(at(xb, ya)).min(at(xa, yb)).min(at(xb, yb));
    let size = a0.abs() + dx.abs() * xa.max(xb) + dy.abs() * ya.abs().max(yb.abs());
    let l = lo - size * (1.0 / (1u32 << 20) as f32);
    if !l.is_finite() {
        return None;
    }
    // As draw_pixel's unorm.
    #[allow(clippy::manual_clamp)]
    let u = (l.max(0.0).min(1.0) * scale).round_ties_even() as u32;
    Some(u)
}

/// The depth test of a batch under which a triangle can be found to draw nothing before
/// it is drawn: GL_LESS or GL_LEQUAL, where a fragment whose depth is at least (GL_LESS) or
/// above (GL_LEQUAL) every value stored under its triangle's box fails (an early depth
/// rejection: exact, as its fragments would all fail and have no other effect in the small
/// path's state).
pub(crate) struct EarlyDepth {
    /// GL_LESS, else GL_LEQUAL.
    strict: bool,
    /// Per facing (back, front), how well the test has paid lately: up by
    /// [`EARLY_HIT`] for a triangle found to draw nothing, down by one for one not.
    score: [i32; 2],
    /// Tests counted, to try one in [`EARLY_PROBE`] of a facing whose score is low.
    tick: u32,
}

/// Triangles the early depth test found to draw nothing (for tests).
#[cfg(test)]
pub(crate) static EARLY_HITS: std::sync::atomic::AtomicUsize =
    std::sync::atomic::AtomicUsize::new(0);

/// [`EarlyDepth`]'s score: a hit (saving a set-up and its box's pixels, about ten times the
/// test) counts this much, a miss one; below [`EARLY_LOW`] only one in [`EARLY_PROBE`]
/// triangles of that facing is tested.
const EARLY_HIT: i32 = 8;
const EARLY_LOW: i32 = -32;
const EARLY_PROBE: u32 = 16;
const EARLY_CAP: i32 = 64;

impl EarlyDepth {
    /// The test of the small path's batch `s` drawing in `band`, when it has one.
    pub(crate) fn new(s: &SmallPath, band: &Target<'_>) -> Option<EarlyDepth> {
        band.depth.as_ref()?;
        match s.depth.0 {
            CompareFunc::Less => Some(true),
            CompareFunc::Lequal => Some(false),
            _ => None,
        }
        .map(|strict| EarlyDepth {
            strict,
            score: [0; 2],
            tick: 0,
        })
    }

    /// Whether to test a triangle of this facing.
    #[inline]
    fn worth_testing(&mut self, front: bool) -> bool {
        self.tick = self.tick.wrapping_add(1);
        self.score[front as usize] >= EARLY_LOW || self.tick.is_multiple_of(EARLY_PROBE)
    }

    #[inline]
    fn record(&mut self, front: bool, hit: bool) {
        let s = &mut self.score[front as usize];
        *s = if hit {
            (*s + EARLY_HIT).min(EARLY_CAP)
        } else {
            (*s - 1).max(-EARLY_CAP)
        };
    }

    /// Whether a fragment of depth `lo` or more fails against every value stored in columns
    /// x0..=x1 of `band`'s rows among y0..=y1.
    #[inline(always)]
    fn fails(&self, band: &Target<'_>, (x0, x1, y0, y1): (i32, i32, i32, i32), lo: u32) -> bool {
        let Some(d) = band.depth.as_deref() else {
            return false;
        };
        let (r0, r1) = (
            y0.max(band.row0 as i32),
            y1.min((band.row0 + band.rows) as i32 - 1),
        );
        if r0 > r1 {
            return false;
        }
        let fails = |stored: u32| {
            if self.strict {
                lo >= stored
            } else {
                lo > stored
            }
        };
        // The value at the box's centre first: most triangles that draw are found there.
        let (xc, yc) = ((x0 + x1) >> 1, (r0 + r1) >> 1);
        if !fails(d[band.index(xc, yc)]) {
            return false;
        }
        // In windows of at most 16 columns (box_depth_max's), each of which must fail.
        let mut c = x0;
        loop {
            let c1 = x1.min(c + 15);
            // SAFETY: this module exists only when the build enables AVX2 and FMA.
            let max = unsafe {
                simd::box_depth_max(d, (band.width, band.stride, band.row0), (c, c1, r0, r1))
            };
            if !fails(max) {
                return false;
            }
            if c1 == x1 {
                return true;
            }
            c = c1 + 1;
        }
    }
}

/// Columns per strip of a box (the lanes of one row group).
const MAX_STRIP: i32 = 8;

/// The planes `SmallPath::draw_pixels` evaluates: flat shading's, or `simd::planes8`'s eight
/// (z, 1/w, RGBA/w) as computed.
enum PixelPlanes {
    /// The depth plane and the packed RGBA8 colour.
    Flat {
        z: [f32; 3],
        c: u32,
    },
    Lanes([[f32; 8]; 3]),
}

/// A small triangle's planes: depth, then colour.
struct Planes {
    z: [f32; 3],
    color: PlaneColor,
}

enum PlaneColor {
    /// Packed RGBA8.
    Flat(u32),
    /// 1/w and the perspective RGBA planes.
    Persp { w: [f32; 3], rgba: [[f32; 3]; 4] },
}

/// Asks for the depth lines (and with `color` the colour lines) 16 pixels left and right of a
/// box's rows (x0..=x1, y0..=y1) in the bands `ts`, which the next triangles of a strip will
/// touch: drawn, or read by the early depth test (a triangle it rejected asks for depth only).
#[inline(always)]
fn prefetch_beside(ts: &[Target<'_>], (x0, x1, y0, y1): (i32, i32, i32, i32), color: bool) {
    use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
    for t in ts {
        let (lo, hi) = (y0.max(t.row0 as i32), y1.min((t.row0 + t.rows) as i32 - 1));
        if lo > hi {
            continue;
        }
        let ColorRows::Rgba8(c) = &t.color else {
            continue;
        };
        let (l, r) = (
            (x0 - 16).max(0) as usize,
            (x1 + 16).min(t.width as i32 - 1) as usize,
        );
        let first = (lo as usize - t.row0) * t.stride;
        let mut cp = c.as_ptr().wrapping_add(first);
        let mut dp = t.depth.as_deref().map(|d| d.as_ptr().wrapping_add(first));
        for _ in lo..=hi {
            // SAFETY: a prefetch has no effect but on the cache, whatever its address (these
            // lie in the band's rows: columns l and r of rows lo..=hi).
            unsafe {
                if color {
                    _mm_prefetch::<_MM_HINT_T0>(cp.wrapping_add(l).cast());
                    _mm_prefetch::<_MM_HINT_T0>(cp.wrapping_add(r).cast());
                }
                if let Some(d) = dp {
                    _mm_prefetch::<_MM_HINT_T0>(d.wrapping_add(l).cast());
                    _mm_prefetch::<_MM_HINT_T0>(d.wrapping_add(r).cast());
                }
            }
            cp = cp.wrapping_add(t.stride);
            dp = dp.map(|d| d.wrapping_add(t.stride));
        }
    }
}
