//! Scheduling a window of queued triangles over the worker threads. The only module below
//! the `gl` crate that knows about threads (with `crate::threads`, the pool itself): the
//! rasterizer underneath draws one triangle into one band of rows and knows nothing of who
//! draws the other rows.
//!
//! Each thread owns rows, and every row sees its triangles in primitive order, so the image
//! does not depend on the thread count. Two layouts:
//! * [`bands`] (windows of fewer than [`BAND_MAJOR_MAX`] triangles: few and usually large):
//!   interleaved bands of [`BAND_ROWS`] rows, each thread drawing band after band all the
//!   triangles that reach it, so that a band's colour and depth rows stay in cache;
//! * [`walk`] (larger windows): one run of rows per thread ([`cuts`]: of about equal work),
//!   each thread walking all triangles in order and drawing those that reach its rows, set
//!   up as it goes; a thread done early takes rows from one still drawing ([`handoff`]).
//!
//! Which path draws a triangle (reference, span kernel, small path) is the rasterizer's
//! choice ([`crate::rast::Rasterizer::draw_prepared`]), the same in both layouts.

pub mod bands;
pub mod cuts;
pub mod handoff;
pub mod walk;

use crate::framebuffer::Framebuffer;
use crate::rast::Rasterizer;
use crate::setup::{set_up_prepared, PreparedVertex, Preparer, TriangleSetup};
use crate::state::{RasterState, Shader, Vertex, MAX_VARYINGS};
use crate::threads::{pool, raster_threads};

/// A queued triangle: its vertices' indices and its provoking vertex's.
pub type IndexedTriangle = ([u32; 3], u32);

/// The triangles [`draw_pieces`] draws, in order.
#[derive(Clone, Copy, Debug)]
pub enum Pieces<'a> {
    /// Each triangle's vertex indices and provoking vertex.
    Indexed(&'a [IndexedTriangle]),
    /// Independent triangles (GL_TRIANGLES) read straight from an index list: triangle `i`
    /// is `elements[3i..3i + 3]`, each index plus `base`, and its provoking vertex is the
    /// triple's `pv`-th (0 or 2). A trailing partial triple is not drawn.
    Triples {
        elements: &'a [u32],
        base: u32,
        pv: usize,
    },
}

impl Pieces<'_> {
    /// The number of triangles.
    pub fn len(&self) -> usize {
        match self {
            Pieces::Indexed(p) => p.len(),
            Pieces::Triples { elements, .. } => elements.len() / 3,
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Triangle `i`.
    #[inline(always)]
    pub fn get(&self, i: usize) -> IndexedTriangle {
        match *self {
            Pieces::Indexed(p) => p[i],
            Pieces::Triples { elements, base, pv } => {
                let v = elements.as_chunks::<3>().0[i].map(|k| k.wrapping_add(base));
                (v, if pv == 0 { v[0] } else { v[2] })
            }
        }
    }

    /// Triangles `i..i + 8` (all exist) where [`crate::setup::batch::reject8`] gathers their
    /// indices.
    #[inline(always)]
    fn words8(&self, i: usize) -> crate::setup::batch::TriangleWords<'_> {
        use crate::setup::batch::TriangleWords;
        match *self {
            Pieces::Indexed(p) => TriangleWords::indexed(p[i..i + 8].try_into().expect("8")),
            Pieces::Triples { elements, base, .. } => {
                let t: &[u32; 24] = elements[3 * i..3 * i + 24].try_into().expect("24");
                TriangleWords::triples(t, base)
            }
        }
    }
}

/// What the threads draw: the vertices (clip space with varyings; for flat shading only the
/// provoking vertex's varyings matter), their prepared forms, the triangles.
#[derive(Clone, Copy)]
pub struct Window<'a, const N: usize = MAX_VARYINGS> {
    pub verts: &'a [Vertex<N>],
    pub prepared: &'a [PreparedVertex],
    pub pieces: Pieces<'a>,
}

impl<const N: usize> Window<'_, N> {
    /// Sets up triangle `i` when a vertex of it lies outside the view volume (clipping it;
    /// for flat shading the provoking vertex's varyings are copied into every vertex first,
    /// so that the clipper keeps them), handing each set-up of the clipped fan to `f`.
    /// Vertices with a non-finite clip coordinate draw nothing.
    pub fn set_up_clipped(
        &self,
        st: &RasterState,
        fb_height: usize,
        i: usize,
        f: impl FnMut(TriangleSetup<N>),
    ) {
        let (idx, pv) = self.pieces.get(i);
        let (idx, pv) = (idx.map(|i| i as usize), pv as usize);
        let v = self.verts;
        let p = idx.map(|i| &self.prepared[i]);
        if !idx.iter().all(|&i| v[i].clip.iter().all(|c| c.is_finite())) {
            return;
        }
        let nv = st.num_varyings.min(N);
        let nflat = st.flat_count(nv);
        if nflat > 0 {
            // The provoking vertex's flat varyings in every vertex, the others their own.
            let var = compose(v, idx.map(|k| k as u32), pv, nflat);
            let c: [Vertex<N>; 3] = std::array::from_fn(|k| Vertex {
                clip: v[idx[k]].clip,
                var: var[k],
            });
            let var = [&c[0].var, &c[1].var, &c[2].var];
            set_up_prepared(st, fb_height, [&c[0], &c[1], &c[2]], p, var, f);
        } else {
            let tri = idx.map(|i| &v[i]);
            set_up_prepared(st, fb_height, tri, p, idx.map(|i| &v[i].var), f);
        }
    }

    /// The varyings of triangle `i`'s vertices (for flat shading of every varying the
    /// provoking vertex's, three times; [`Window::set_up_clipped`] handles flat shading of
    /// some).
    #[inline(always)]
    fn varyings(&self, flat: bool, (idx, pv): IndexedTriangle) -> [&[f32; N]; 3] {
        if flat {
            [&self.verts[pv as usize].var; 3]
        } else {
            crate::wide::map3(idx, |k| &self.verts[k as usize].var)
        }
    }
}

/// The varyings of vertices `idx` with the first `nflat` replaced by vertex `pv`'s (flat
/// shading of a draw whose other varyings are interpolated).
#[cold]
#[inline(never)]
fn compose<const N: usize>(
    v: &[Vertex<N>],
    idx: [u32; 3],
    pv: usize,
    nflat: usize,
) -> [[f32; N]; 3] {
    idx.map(|k| {
        let mut var = v[k as usize].var;
        var[..nflat].copy_from_slice(&v[pv].var[..nflat]);
        var
    })
}

/// Windows of fewer triangles than this are drawn band-major ([`bands`]), others by runs of
/// rows ([`walk`]).
pub const BAND_MAJOR_MAX: usize = 1024;
/// Rows per band of the band-major layout (bands are dealt to the threads round-robin).
pub const BAND_ROWS: usize = 32;
/// Below this many bounding-box pixels a band-major window is drawn on one thread.
pub const PARALLEL_MIN_PIXELS: i64 = 32 * 1024;

/// Rasterizes the triangles of `w` in order with state `st` and colour source `sh` into
/// `fb`, on the worker threads.
pub(crate) fn pieces<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    w: Window<'_, N>,
) {
    pieces_on(fb, st, sh, w, raster_threads());
}

/// [`draw_pieces`] on `threads` threads.
pub(crate) fn pieces_on<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    w: Window<'_, N>,
    threads: usize,
) {
    let height = fb.height;
    let Some(r) = Rasterizer::new(st, sh, &fb.target(), height) else {
        return;
    };
    if r.culls_everything() || w.pieces.is_empty() {
        return;
    }
    let threads = if threads < 2 || height <= BAND_ROWS {
        1
    } else {
        threads
    };
    if w.pieces.len() < BAND_MAJOR_MAX {
        bands::draw(fb, &r, w, threads);
    } else {
        walk::draw(fb, &r, w, threads);
    }
}

/// Rows (GL, inclusive) that a triangle needing clipping may cover, when every vertex has
/// w > 0: the clipped polygon lies inside the triangle, whose projection (w > 0 throughout)
/// is the triangle of the projected vertices, so their window y bound it (two rows of margin
/// for the clipped vertices' rounding). None when a w is not positive or a y is huge.
#[inline]
fn clipped_rows(p: [&PreparedVertex; 3]) -> Option<(i32, i32)> {
    if !p
        .iter()
        .all(|v| v.pos.inv_w > 0.0 && v.pos.inv_w.is_finite())
    {
        return None;
    }
    let y = p.map(|v| v.pos.y);
    let (lo, hi) = (y[0].min(y[1]).min(y[2]), y[0].max(y[1]).max(y[2]));
    (lo > -1.0e7 && hi < 1.0e7).then(|| (lo.floor() as i32 - 2, hi.ceil() as i32 + 2))
}

/// Prepares `verts` ([`Preparer`]) for a window of triangles (appends to `out`), on the
/// worker threads for large batches.
pub(crate) fn prepare<const N: usize>(
    st: &RasterState,
    fb_height: usize,
    verts: &[Vertex<N>],
    out: &mut Vec<PreparedVertex>,
) {
    let p = Preparer::new(st, fb_height);
    let prepare = |v: &Vertex<N>| p.prepare(v);
    if verts.len() < PREPARE_PARALLEL_MIN || raster_threads() < 2 {
        out.extend(verts.iter().map(prepare));
    } else {
        use rayon::prelude::*;
        pool().install(|| out.par_extend(verts.par_iter().with_min_len(4096).map(prepare)));
    }
}

/// Batches of at least this many vertices are prepared on the worker threads.
const PREPARE_PARALLEL_MIN: usize = 16 * 1024;
