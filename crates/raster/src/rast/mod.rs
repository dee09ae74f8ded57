//! Triangle rasterization (GL 2.1 §3.5): a triangle's covered fragments through the fragment
//! pipeline, into one band of rows. The reference path ([`reference`]) walks a set-up
//! triangle's covered spans and runs [`Pipeline::run`] on each fragment; the fast paths are
//! its specialisations for the plain state ([`crate::fragment::PlainState`]):
//!
//! * [`spans`]: a set-up triangle's spans through the span kernel
//!   ([`crate::kernels::span`]);
//! * [`small`]: a small unclipped triangle drawn straight from its vertices, without a
//!   set-up, through the box kernel ([`crate::kernels::boxes`]), with an early depth
//!   rejection.
//!
//! Which path draws a triangle is decided in one place: the [`Plan`] of a batch (from its
//! state and [`crate::FastPaths`]) and, per triangle, [`Rasterizer::draw_prepared`] — never
//! by how the batch is scheduled. [`polygon`] draws one polygon alone, in any
//! polygon mode.

pub mod polygon;
pub mod reference;
pub mod small;
pub mod spans;

use crate::fragment::{Pipeline, PlainState};
use crate::framebuffer::Target;
use crate::kernels::DepthState;
use crate::setup::{is_culled, Snapped, TriangleSetup, WindowPos};
use crate::state::{ColorVaryings, CullFace, FastPaths, RasterState, Shader};

/// The fast paths a batch may use, chosen once from its state (the one place where fast
/// paths are selected).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plan {
    /// The span kernel for set-up triangles in the plain state.
    pub spans: Option<PlainState>,
    /// The small path for small unclipped triangles in the plain state.
    pub small: Option<PlainState>,
    /// Eight queued triangles tested at once ([`crate::setup::batch`]).
    pub batch: bool,
    /// The small path's early depth rejection.
    pub early_depth: bool,
    /// Coverage masks for narrow regions in the reference walk.
    pub masks: bool,
}

impl Plan {
    /// The plan of pipeline `p` for triangles in state `st`.
    pub fn select(p: &Pipeline, st: &RasterState) -> Plan {
        let (plain, fast) = (p.plain(), st.fast);
        let on = |f: FastPaths| fast.contains(f);
        // The small path sets up no planes, and so no polygon offset.
        let small = plain.filter(|_| on(FastPaths::SMALL) && st.setup_offset().is_none());
        Plan {
            spans: plain.filter(|_| on(FastPaths::SPANS)),
            small,
            batch: on(FastPaths::BATCH),
            early_depth: small.is_some_and(|s| {
                on(FastPaths::EARLY_DEPTH)
                    && matches!(
                        s.depth,
                        Some((crate::CompareFunc::Less | crate::CompareFunc::Lequal, true))
                    )
            }),
            masks: on(FastPaths::MASKS),
        }
    }
}

/// What every triangle of a batch is drawn with: its state, fragment pipeline, colour
/// source and plan, derived once.
pub struct Rasterizer<'a> {
    pub st: &'a RasterState,
    pub pipeline: Pipeline,
    pub shader: &'a dyn Shader,
    pub plan: Plan,
    /// The draw region (x0, y0, x1, y1; exclusive upper bounds).
    pub region: (i32, i32, i32, i32),
    pub fb_height: usize,
    /// The colour varyings for back- (0) and front-facing (1) polygons.
    colors: [Option<ColorVaryings>; 2],
    nv: usize,
}

impl<'a> Rasterizer<'a> {
    /// The rasterizer of a batch with state `st` and colour source `shader` drawing into
    /// `target` (a band of a framebuffer `fb_height` rows high; its formats decide the
    /// pipeline); None when the draw region is empty.
    pub fn new(
        st: &'a RasterState,
        shader: &'a dyn Shader,
        target: &Target,
        fb_height: usize,
    ) -> Option<Rasterizer<'a>> {
        let region = st.draw_region(target.width, fb_height)?;
        let pipeline = Pipeline::for_target(st, target);
        let plan = Plan::select(&pipeline, st);
        Some(Rasterizer {
            st,
            pipeline,
            shader,
            plan,
            region,
            fb_height,
            colors: [shader.color_varyings(false), shader.color_varyings(true)],
            nv: st.num_varyings.min(crate::state::WIDE_VARYINGS),
        })
    }

    /// The colour varyings of polygons of this facing when the plain kernels can read them:
    /// four primary (and three secondary) varyings inside the interpolated ones; any with
    /// flat shading (their colour sum is computed once per triangle).
    #[inline]
    fn plain_colors(
        &self,
        front: bool,
        flat: bool,
        secondary_allowed: bool,
    ) -> Option<ColorVaryings> {
        let cs = self.colors[front as usize]?;
        let nv = self.nv;
        let fits = cs.primary + 4 <= nv
            && match cs.secondary {
                None => true,
                Some(s) => secondary_allowed && s + 3 <= nv,
            };
        (flat || fits).then_some(cs)
    }

    /// Draws a set-up triangle into `band` within the draw region: the span kernel in the
    /// plain state, else the reference path.
    pub fn draw_setup<const N: usize>(&self, band: &mut Band<'_>, s: &TriangleSetup<N>) {
        let t = &mut band.target;
        let rows = (t.row0 as i32, (t.row0 + t.rows) as i32);
        let r = self.region;
        let rect = (r.0, r.1.max(rows.0), r.2, r.3.min(rows.1));
        if rect.1 >= rect.3 {
            return;
        }
        if let Some(plain) = self.plan.spans {
            return match self.plain_colors(s.front_facing, s.flat, true) {
                Some(cs) => spans::draw(t, plain, s, cs, rect, self.plan.masks),
                // Colours from the shader (per-pixel lighting): depth in lanes, each passing
                // fragment shaded alone.
                None => spans::draw_shaded(t, &self.pipeline, plain, s, self.shader, rect),
            };
        }
        reference::draw(t, &self.pipeline, s, self.shader, rect, self.plan.masks);
    }

    /// Draws a triangle whose vertices are inside the view volume, from their snapped
    /// positions `f`, window positions `pos` and varyings `var` (for flat shading the
    /// provoking vertex's, three times): the small path when it takes the triangle
    /// ([`Rasterizer::small_takes`]), else its set-up ([`Rasterizer::set_up`]) through
    /// [`Rasterizer::draw_setup`]. This is the one place where a triangle's path is chosen.
    #[inline]
    pub fn draw_prepared<const N: usize>(
        &self,
        band: &mut Band<'_>,
        f: &Snapped,
        pos: [&WindowPos; 3],
        var: [&[f32; N]; 3],
    ) {
        if self.small_takes(band, f, pos, var) {
            return;
        }
        if let Some(s) = self.set_up(f, pos, var) {
            self.draw_setup(band, &s);
        }
    }

    /// Draws the triangle through the small path when the plan has it and the triangle is
    /// one it draws (true: drawn, or nothing to draw).
    #[inline(always)]
    pub fn small_takes<const N: usize>(
        &self,
        band: &mut Band<'_>,
        f: &Snapped,
        pos: [&WindowPos; 3],
        var: [&[f32; N]; 3],
    ) -> bool {
        self.plan.small.is_some() && small::draw(self, band, f, pos, var)
    }

    /// The set-up of a triangle inside the view volume (None: nothing to draw, or culled).
    #[inline]
    pub fn set_up<const N: usize>(
        &self,
        f: &Snapped,
        pos: [&WindowPos; 3],
        var: [&[f32; N]; 3],
    ) -> Option<TriangleSetup<N>> {
        let st = self.st;
        let pos = [*pos[0], *pos[1], *pos[2]];
        let s = TriangleSetup::from_fixed(
            f.wide(),
            pos,
            var,
            st.front_ccw,
            self.nv,
            self.fb_height,
            st.flat_count(self.nv),
        )?;
        (!is_culled(st.cull, s.front_facing)).then(|| s.offset_in(st, pos))
    }

    /// Whether every triangle is culled (glCullFace(GL_FRONT_AND_BACK)).
    pub fn culls_everything(&self) -> bool {
        self.st.cull == Some(CullFace::FrontAndBack)
    }

    /// The depth state of the plain kernels.
    fn kernel_depth(plain: PlainState) -> Option<DepthState> {
        plain
            .depth
            .map(|(func, write)| DepthState::new(func, write, plain.depth_bits))
    }
}

/// One band of rows a walker draws into, with the small path's per-band state.
pub struct Band<'f> {
    pub target: Target<'f>,
    /// The small path's early depth rejection (with [`Plan::early_depth`]).
    early_depth: Option<small::EarlyDepth>,
    /// The last box whose neighbouring lines the small path asked for (x0, x1, y0, y1).
    prefetched: (i32, i32, i32, i32),
    /// Whether the band is the whole framebuffer (no row test needed).
    whole: bool,
}

impl<'f> Band<'f> {
    /// A band drawing into `target` for rasterizer `r`.
    pub fn new(target: Target<'f>, r: &Rasterizer<'_>) -> Band<'f> {
        let whole = target.row0 == 0 && target.rows >= r.fb_height;
        Band {
            early_depth: small::EarlyDepth::new(r, &target),
            target,
            prefetched: (0, -1, 0, -1),
            whole,
        }
    }

    /// The GL rows of the band (inclusive).
    #[inline(always)]
    pub fn rows(&self) -> (i32, i32) {
        (
            self.target.row0 as i32,
            (self.target.row0 + self.target.rows) as i32 - 1,
        )
    }

    /// The band's rows, None when it is the whole framebuffer.
    #[inline(always)]
    pub fn row_limit(&self) -> Option<(i32, i32)> {
        (!self.whole).then(|| self.rows())
    }

    /// Whether GL rows y0..=y1 (y0 ≤ y1) reach the band.
    #[inline(always)]
    pub fn reaches(&self, y0: i32, y1: i32) -> bool {
        let (lo, hi) = self.rows();
        self.whole || (y1 >= lo && y0 <= hi)
    }

    /// Splits off the rows from GL row `at` (inside the band, not its first) as a band of
    /// their own for `r`; this band keeps the rows below.
    pub fn split_off(&mut self, at: usize, r: &Rasterizer<'_>) -> Band<'f> {
        let row0 = self.target.row0;
        let t = std::mem::replace(&mut self.target, Target::empty());
        let mut parts = t.split_at_rows([at - row0]).into_iter();
        let (below, above) = (parts.next().expect("two"), parts.next().expect("two"));
        self.target = below;
        self.whole = false;
        Band::new(above, r)
    }
}
