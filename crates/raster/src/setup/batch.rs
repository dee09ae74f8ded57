//! Eight queued triangles set up at once, one per lane ([`crate::FastPaths::BATCH`]): far
//! enough to tell those that certainly draw nothing (no pixel centre in the box, off the
//! walker's rows, zero area, culled, or no covered centre in a box of at most
//! [`KNOWN_BOX`]²), and the covered centres of the tiniest, which the small path then draws
//! without set-up. The rules are [`super::edge`]'s, evaluated on [`I32x8`] lanes, so every
//! value is the one the scalar set-up computes (the small path's i32 arithmetic about the
//! box's first centre).

use super::edge::{area2, covered_or, triangle_edges, EdgeLane};
use super::{PreparedVertex, PREPARED_FIXED_WORD, PREPARED_WORDS, UNSNAPPED};
use crate::state::CullFace;
use crate::wide::{map3, I32x8};

/// The largest box of pixel centres (in each direction) whose covered centres [`reject8`]
/// and the small path compute up front (then drawn pixel by pixel).
pub const KNOWN_BOX: usize = 4;

/// What [`reject8`] needs of a batch: the draw region (x0, y0, x1, y1; exclusive upper
/// bounds), the GL rows the walker draws (None: all), and the facing rule and culled face.
pub struct BatchState {
    pub region: (i32, i32, i32, i32),
    pub rows: Option<(i32, i32)>,
    pub front_ccw: bool,
    pub cull: Option<CullFace>,
}

/// Eight consecutive triangles' vertex indices where [`reject8`] gathers them: `stride`
/// words apart, each triangle's three indices from word `first`, every index plus `add`.
pub struct TriangleWords<'a> {
    ptr: *const i32,
    stride: i32,
    first: i32,
    add: u32,
    _borrow: std::marker::PhantomData<&'a [u32]>,
}

impl<'a> TriangleWords<'a> {
    /// Queued triangles (vertex indices and provoking vertex).
    pub fn indexed(t: &'a [([u32; 3], u32); 8]) -> Self {
        type T = ([u32; 3], u32);
        TriangleWords {
            ptr: t.as_ptr() as *const i32,
            stride: (std::mem::size_of::<T>() / 4) as i32,
            first: (std::mem::offset_of!(T, 0) / 4) as i32,
            add: 0,
            _borrow: std::marker::PhantomData,
        }
    }

    /// Independent triangles as index triples, each index plus `add`.
    pub fn triples(t: &'a [u32; 24], add: u32) -> Self {
        TriangleWords {
            ptr: t.as_ptr() as *const i32,
            stride: 3,
            first: 0,
            add,
            _borrow: std::marker::PhantomData,
        }
    }
}

/// [`reject8`]'s result: `skip`, the lanes that draw nothing; `known`, lanes with a box of at
/// most [`KNOWN_BOX`] × [`KNOWN_BOX`] centres (clipped to the region) from (`x0`, `y0`),
/// every vertex inside, whose covered centres are the bits of `cover[l]` for lane l (bit
/// dx + KNOWN_BOX·dy) and whose winding is `ccw` (bit per lane).
#[derive(Default)]
pub struct Reject8 {
    pub skip: u32,
    pub known: u32,
    pub ccw: u32,
    pub cover: [i32; 8],
    pub x0: [i32; 8],
    pub y0: [i32; 8],
}

/// For eight triangles (`tris`: their vertex indices into `prepared`; None when one is not
/// below `prepared.len()`), the triangles that certainly draw nothing here and the covered
/// centres of the tiniest boxes (see the module). Vertices outside the view volume or
/// without a snapped position leave their lane to the caller.
#[inline(always)]
pub fn reject8(
    tris: TriangleWords<'_>,
    prepared: &[PreparedVertex],
    rs: &BatchState,
) -> Option<Reject8> {
    let s = I32x8::splat;
    // The triangles' vertex indices, lane by lane, gathered from where they are stored (no
    // array of lanes written and read back whole: a store-forwarding stall).
    let lane = I32x8::lanes() * s(tris.stride);
    let add = s(tris.add as i32);
    // SAFETY: lane l's offset addresses word `first + v` (v < 3) of triangle l, which
    // TriangleWords' constructors guarantee lies in the eight triangles they borrow.
    let idx: [I32x8; 3] = map3([0, 1, 2], |v| unsafe {
        I32x8::gather(tris.ptr, lane + s(tris.first + v)) + add
    });
    // Every index below prepared.len() (and i32::MAX / PREPARED_WORDS, the caller's check).
    let m = idx[0].max_u32(idx[1]).max_u32(idx[2]).hmax_u32();
    if m as usize >= prepared.len() || prepared.len() >= i32::MAX as usize / PREPARED_WORDS {
        return None;
    }
    let base = prepared.as_ptr() as *const i32;
    let xy = map3(idx, |i| {
        let w = i * s(PREPARED_WORDS as i32) + s(PREPARED_FIXED_WORD as i32);
        // SAFETY: every index is below prepared.len() (checked above), so each word offset
        // addresses a snapped coordinate of `prepared` (repr(C), i32-aligned).
        unsafe { (I32x8::gather(base, w), I32x8::gather(base, w + s(1))) }
    });
    let x = map3(xy, |v| v.0);
    let y = map3(xy, |v| v.1);
    // Every vertex snapped and inside (OUTSIDE and UNSNAPPED are the two least i32).
    let lim = s(UNSNAPPED);
    let ok = x[0].gt(lim) & x[1].gt(lim) & x[2].gt(lim);
    let min3 = |a: &[I32x8; 3]| a[0].min(a[1]).min(a[2]);
    let max3 = |a: &[I32x8; 3]| a[0].max(a[1]).max(a[2]);
    let (minx, maxx, miny, maxy) = (min3(&x), max3(&x), min3(&y), max3(&y));
    // pixel_centres: ⌈lo / 256⌉ to ⌊hi / 256⌋, clipped to the region.
    let r = rs.region;
    let x0 = (minx + s(255)).shr::<8>().max(s(r.0));
    let x1 = maxx.shr::<8>().min(s(r.2 - 1));
    let y0 = (miny + s(255)).shr::<8>().max(s(r.1));
    let y1 = maxy.shr::<8>().min(s(r.3 - 1));
    let empty = x0.gt(x1) | y0.gt(y1);
    let mut nothing = empty;
    if let Some((lo, hi)) = rs.rows {
        // Off the walker's rows.
        nothing = nothing | s(lo).gt(y1) | y0.gt(s(hi));
        // Every triangle of the batch off these rows or empty (about half the batches of
        // a mesh of small triangles): the rest of the tests are not needed.
        if nothing.has_bits_of(ok) {
            return Some(Reject8 {
                skip: ok.movemask(),
                ..Reject8::default()
            });
        }
    }
    // Spans under 64 pixels (differences wrap past 2^31 to negative values: excluded).
    let span = s(64 << 8);
    let neg = s(-1);
    let under = |lo: I32x8, hi: I32x8| {
        let d = hi - lo;
        span.gt(d) & d.gt(neg)
    };
    let small = empty.andnot(under(minx, maxx) & under(miny, maxy));
    let (ox, oy) = (x0.shl::<8>(), y0.shl::<8>());
    let rx = map3(x, |v| v - ox);
    let ry = map3(y, |v| v - oy);
    let a2 = area2(rx, ry);
    let ccw = a2.gt0();
    let flat = a2.eq0();
    let front = if rs.front_ccw { ccw } else { ccw ^ neg };
    let culled = match rs.cull {
        None => I32x8::zero(),
        Some(CullFace::Front) => front,
        Some(CullFace::Back) => front ^ neg,
        Some(CullFace::FrontAndBack) => neg,
    };
    let small_nothing = flat | culled;
    // Boxes of at most KNOWN_BOX × KNOWN_BOX centres: which are covered?
    let (bw, bh) = (x1 - x0, y1 - y0);
    let kb = s(KNOWN_BOX as i32);
    let tiny = kb.gt(bw) & kb.gt(bh);
    // Each edge's value at the box's first centre and its steps per pixel in x and y.
    let edges = map3(triangle_edges(rx, ry, ccw), |(c, a, b)| {
        (c, a.shl::<8>(), b.shl::<8>())
    });
    // Only 2 × 2 centres when no triangle that may be skipped or drawn here has a wider or
    // taller box (meshes of the tiniest triangles).
    let one = s(1);
    let wide = bw.gt(one) | bh.gt(one);
    let words = if (ok & small & wide).is_zero() {
        box_cover::<2>(&edges, bw, bh)
    } else {
        box_cover::<KNOWN_BOX>(&edges, bw, bh)
    };
    let uncovered = words.eq0() & tiny;
    let small_nothing = small_nothing | uncovered;
    nothing = nothing | (small & small_nothing);
    let skip = (nothing & ok).movemask();
    // The lanes drawn as a small box: their covered centres, facing and box origin.
    let known = (ok & small & tiny).movemask() & !skip;
    Some(Reject8 {
        skip,
        known,
        ccw: ccw.movemask(),
        cover: words.to_array(),
        x0: x0.to_array(),
        y0: y0.to_array(),
    })
}

/// Per lane, the covered centres of the box of `bw + 1` × `bh + 1` centres, those of its
/// first `N` × `N` (N ≤ [`KNOWN_BOX`]), as bits dx + KNOWN_BOX·dy of a word; `edges`: each
/// edge's value at the first centre and its steps per pixel in x and y.
#[inline(always)]
fn box_cover<const N: usize>(edges: &[(I32x8, I32x8, I32x8); 3], bw: I32x8, bh: I32x8) -> I32x8 {
    let zero = I32x8::zero();
    // The OR of the three edge values at each centre dx + N·dy.
    let mut or = [[zero; N]; N];
    for &(e, a, b) in edges {
        let mut row = e;
        for or_row in or.iter_mut() {
            let mut v = row;
            for o in or_row.iter_mut() {
                *o = *o | v;
                v = v + a;
            }
            row = row + b;
        }
    }
    // Centre (dx, dy) lies in the box when dx ≤ bw and dy ≤ bh.
    let inside = |v: I32x8, d: usize| v.gt(I32x8::splat(d as i32 - 1));
    let mut words = zero;
    for (dy, or_row) in or.iter().enumerate() {
        let in_row = inside(bh, dy);
        for (dx, &o) in or_row.iter().enumerate() {
            let valid = inside(bw, dx) & in_row;
            let bit = I32x8::splat(1 << (dx + KNOWN_BOX * dy));
            words = words | (covered_or(o) & valid & bit);
        }
    }
    words
}
