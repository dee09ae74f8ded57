//! What the back end is given: vertices after transform and lighting, the raster state of a
//! draw (the GL state the stages after assembly read, already validated and translated by the
//! `gl` crate), the fragment colour source, and the fast-path switch.

/// Varyings a [`Vertex`] carries by default: the colours of every shading mode without
/// texture coordinates or fog. The back end is generic over the count `N`, so draws that need
/// more use [`WideVertex`] and the others do not carry (or copy) the unused slots.
pub const MAX_VARYINGS: usize = 16;

/// Varyings a [`WideVertex`] carries: the most any state needs (two-sided colours, the
/// texture coordinates of every unit, the fog coordinate).
pub const WIDE_VARYINGS: usize = 48;

/// A vertex after transform and lighting: clip-space position plus `N` varyings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex<const N: usize = MAX_VARYINGS> {
    /// Clip coordinates (x, y, z, w).
    pub clip: [f32; 4],
    /// Varyings; only the first [`RasterState::num_varyings`] are interpolated.
    pub var: [f32; N],
}

/// A vertex with [`WIDE_VARYINGS`] varyings.
pub type WideVertex = Vertex<WIDE_VARYINGS>;

impl<const N: usize> Default for Vertex<N> {
    fn default() -> Self {
        Vertex {
            clip: [0.0, 0.0, 0.0, 1.0],
            var: [0.0; N],
        }
    }
}

/// Depth comparison (GL 2.1 §4.1.5, glDepthFunc; also glAlphaFunc, glStencilFunc).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CompareFunc {
    Never,
    Less,
    Equal,
    Lequal,
    Greater,
    Notequal,
    Gequal,
    Always,
}

/// Which polygon faces are culled (glCullFace).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CullFace {
    Front,
    Back,
    FrontAndBack,
}

/// A stencil operation (glStencilOp, GL 2.1 §4.1.5 and GL 1.4's wrapping forms).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StencilOp {
    Keep,
    Zero,
    Replace,
    Incr,
    Decr,
    Invert,
    IncrWrap,
    DecrWrap,
}

/// The stencil test and its operations (GL 2.1 §4.1.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilState {
    pub func: CompareFunc,
    /// Reference value, already clamped to [0, 255].
    pub reference: u8,
    pub value_mask: u8,
    pub fail: StencilOp,
    pub depth_fail: StencilOp,
    pub depth_pass: StencilOp,
    pub write_mask: u8,
}

/// Blend factors (GL 2.1 §4.1.8, table 4.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlendFactor {
    Zero,
    One,
    SrcColor,
    OneMinusSrcColor,
    DstColor,
    OneMinusDstColor,
    SrcAlpha,
    OneMinusSrcAlpha,
    DstAlpha,
    OneMinusDstAlpha,
    SrcAlphaSaturate,
    ConstantColor,
    OneMinusConstantColor,
    ConstantAlpha,
    OneMinusConstantAlpha,
}

/// Blend equations (GL 1.4 glBlendEquation; GL 2.1 §4.1.8 table 4.1).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BlendEquation {
    #[default]
    Add,
    Subtract,
    ReverseSubtract,
    /// min(s, d) of the colours, unweighted.
    Min,
    /// max(s, d) of the colours, unweighted.
    Max,
}

/// Blending (GL 2.1 §4.1.8): factors and equations for RGB and alpha, and the constant
/// colour (glBlendColor).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Blend {
    pub src_rgb: BlendFactor,
    pub dst_rgb: BlendFactor,
    pub src_alpha: BlendFactor,
    pub dst_alpha: BlendFactor,
    pub eq_rgb: BlendEquation,
    pub eq_alpha: BlendEquation,
    /// The constant colour as the colour buffer uses it (an RGBA8 buffer converts it to
    /// unorm8 with clamping).
    pub color: [f32; 4],
}

impl Blend {
    /// glBlendFunc(src, dst) with GL_FUNC_ADD and a zero constant colour.
    pub fn func(src: BlendFactor, dst: BlendFactor) -> Blend {
        Blend {
            src_rgb: src,
            dst_rgb: dst,
            src_alpha: src,
            dst_alpha: dst,
            eq_rgb: BlendEquation::Add,
            eq_alpha: BlendEquation::Add,
            color: [0.0; 4],
        }
    }
}

/// The sixteen logic operations of glLogicOp (GL 2.1 §4.1.10, table 4.3), numbered as GL's
/// enums (GL_CLEAR + n): bit k of the number is the result for (s, d) = table 4.3's order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogicOp {
    Clear,
    And,
    AndReverse,
    Copy,
    AndInverted,
    Noop,
    Xor,
    Or,
    Nor,
    Equiv,
    Invert,
    OrReverse,
    CopyInverted,
    OrInverted,
    Nand,
    Set,
}

/// Most user clip planes (GL_MAX_CLIP_PLANES, as llvmpipe).
pub const MAX_USER_CLIP_PLANES: usize = 8;

/// The enabled user clip planes (glClipPlane, GL 2.1 §2.12) in clip coordinates: plane i
/// (a, b, c, d) keeps the points with a·x + b·y + c·z + d·w ≥ 0. They are clipped against
/// after the six frustum planes, in index order.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct UserClipPlanes {
    pub planes: [[f32; 4]; MAX_USER_CLIP_PLANES],
    /// Bit i: plane i is enabled.
    pub enabled: u8,
}

impl UserClipPlanes {
    pub const NONE: UserClipPlanes = UserClipPlanes {
        planes: [[0.0; 4]; MAX_USER_CLIP_PLANES],
        enabled: 0,
    };
}

/// glPolygonOffset with the enables of GL_POLYGON_OFFSET_FILL / _LINE / _POINT (GL 2.1
/// §3.5.5). `units` is glPolygonOffset's value; one unit is two steps of the depth buffer,
/// as llvmpipe computes it (docs/mesa-findings.md "Polygon offset").
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PolygonOffset {
    pub factor: f32,
    pub units: f32,
    pub fill: bool,
    pub line: bool,
    pub point: bool,
}

impl PolygonOffset {
    /// Any of the three enables is on.
    pub fn any(&self) -> bool {
        self.fill || self.line || self.point
    }

    /// Whether polygons rasterized in `mode` are offset (the draw module's rule).
    pub fn applies(&self, mode: PolygonMode) -> bool {
        match mode {
            PolygonMode::Fill => self.fill,
            PolygonMode::Line => self.line,
            PolygonMode::Point => self.point,
        }
    }
}

/// glLineStipple with GL_LINE_STIPPLE enabled (GL 2.1 §3.4.2): `factor` in 1..=256,
/// `pattern` the 16-bit pattern, read from its least significant bit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LineStipple {
    pub factor: u32,
    pub pattern: u16,
}

/// glPolygonStipple with GL_POLYGON_STIPPLE enabled (GL 2.1 §3.5.6): row r (window y mod
/// 32) as a 32-bit word whose bit 31 − c is column c (window x mod 32).
pub type PolygonStipple = [u32; 32];

/// What the draw module's pipeline stages keep from one primitive to the next: the line
/// stipple counter (draw_pipe_stipple.c: it runs across the segments of a strip, a loop or
/// a polygon's edges, restarts where a primitive says so, and is kept across draws as the
/// stage keeps it), and the polygon offset stage's choice for the current draw, made at its
/// first triangle (draw_pipe_offset.c `offset_first_tri`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DrawPipelineState {
    pub stipple_counter: u32,
    /// Whether the offset stage offsets this draw's triangles (None: no triangle yet).
    pub offset: Option<bool>,
}

impl DrawPipelineState {
    /// The start of a new draw: the stages' per-draw choices are made again.
    pub fn begin_draw(&mut self) {
        self.offset = None;
    }
}

/// How polygons of one facing are rasterized (glPolygonMode, GL 2.1 §3.5.4).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PolygonMode {
    #[default]
    Fill,
    /// The polygon's flagged edges as lines (line width and rules apply).
    Line,
    /// The polygon's flagged vertices as points (point size and rules apply).
    Point,
}

/// Window rectangle in GL window coordinates (origin bottom-left).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rect {
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
}

/// Which fast paths may draw. Each is a specialisation of the reference path for the states
/// it covers and gives the same pixels (`tests/equivalence.rs` checks each against the
/// reference); [`FastPaths::NONE`] forces the reference path everywhere (llvmpipe's
/// `LP_DEBUG=no_fastpath`, tiny-skia's high-quality pipeline). The default is every fast
/// path, or none when the environment variable `FIXEDGL_NO_FASTPATH` is set to anything but
/// `0` ([`FastPaths::from_env`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FastPaths(u32);

impl FastPaths {
    pub const NONE: FastPaths = FastPaths(0);
    /// The plain-state kernel: covered spans eight lanes at a time for RGBA8 with no alpha
    /// test, stencil, blending or colour mask and a colour sum of varyings.
    pub const SPANS: FastPaths = FastPaths(1);
    /// Small unclipped triangles in the plain state drawn straight from their vertices
    /// (boxes up to 64 × 64 pixels, no set-up).
    pub const SMALL: FastPaths = FastPaths(2);
    /// Eight queued triangles tested at once for drawing nothing, with the covered centres of
    /// the tiniest boxes handed to the small path.
    pub const BATCH: FastPaths = FastPaths(4);
    /// The small path's early depth rejection of triangles hidden under GL_LESS / GL_LEQUAL.
    pub const EARLY_DEPTH: FastPaths = FastPaths(8);
    /// Coverage of narrow regions as eight-lane masks instead of per-pixel edge tests.
    pub const MASKS: FastPaths = FastPaths(16);
    /// The vertex stage's lanes: eight vertices lit at once (the `gl` crate's batch
    /// lighting and its vector `powf`).
    pub const LIGHTING: FastPaths = FastPaths(32);
    pub const ALL: FastPaths = FastPaths(63);

    /// Every fast path in `o` is enabled here.
    #[inline]
    pub const fn contains(self, o: FastPaths) -> bool {
        self.0 & o.0 == o.0
    }

    /// These fast paths and those of `o`.
    pub const fn with(self, o: FastPaths) -> FastPaths {
        FastPaths(self.0 | o.0)
    }

    /// These fast paths without those of `o`.
    pub const fn without(self, o: FastPaths) -> FastPaths {
        FastPaths(self.0 & !o.0)
    }

    /// [`FastPaths::ALL`], or [`FastPaths::NONE`] when `FIXEDGL_NO_FASTPATH` is set (and not
    /// `0`); read once per process.
    pub fn from_env() -> FastPaths {
        static F: std::sync::OnceLock<FastPaths> = std::sync::OnceLock::new();
        *F.get_or_init(|| match std::env::var("FIXEDGL_NO_FASTPATH") {
            Ok(v) if v != "0" => FastPaths::NONE,
            _ => FastPaths::ALL,
        })
    }
}

impl Default for FastPaths {
    fn default() -> Self {
        FastPaths::from_env()
    }
}

/// Everything the back end needs besides the primitive itself.
#[derive(Clone, Debug, PartialEq)]
pub struct RasterState {
    /// glViewport.
    pub viewport: Rect,
    /// glDepthRange (n, f), already clamped to [0, 1].
    pub depth_range: (f32, f32),
    /// glDepthRange as the doubles GL stores, when known (Mesa computes the viewport's depth
    /// scale and translate from them in double); None uses `depth_range`.
    pub depth_range_f64: Option<(f64, f64)>,
    /// GL_DEPTH_TEST enabled (and a depth buffer present).
    pub depth_test: bool,
    pub depth_func: CompareFunc,
    /// glDepthMask.
    pub depth_mask: bool,
    /// glColorMask (r, g, b, a).
    pub color_mask: [bool; 4],
    /// GL_SCISSOR_TEST with glScissor's rectangle, or None.
    pub scissor: Option<Rect>,
    /// GL_BLEND with its factors, equations and constant colour, or None.
    pub blend: Option<Blend>,
    /// GL_COLOR_LOGIC_OP with glLogicOp, or None; replaces blending (fixed-point buffers).
    pub logic_op: Option<LogicOp>,
    /// The enabled user clip planes.
    pub clip_planes: UserClipPlanes,
    /// glPolygonOffset and its enables.
    pub polygon_offset: PolygonOffset,
    /// GL_LINE_STIPPLE with glLineStipple, or None.
    pub line_stipple: Option<LineStipple>,
    /// GL_POLYGON_STIPPLE with glPolygonStipple's pattern, or None.
    pub polygon_stipple: Option<PolygonStipple>,
    /// GL_POINT_SMOOTH.
    pub point_smooth: bool,
    /// GL_LINE_SMOOTH.
    pub line_smooth: bool,
    /// Each vertex's point size is its varying at this index (GL 1.4 point parameters with
    /// distance attenuation), instead of [`RasterState::point_size`].
    pub point_size_varying: Option<usize>,
    /// GL_LIGHT_MODEL_TWO_SIDE with lighting: the shader picks colours by facing, which the
    /// draw module then decides for polygons it processes (see
    /// [`RasterState::triangles_through_draw`]).
    pub two_side: bool,
    /// glProvokingVertex(GL_FIRST_VERTEX_CONVENTION): the draw module's clipper emits a
    /// clipped polygon's triangles as (v0, v[i−1], v[i]) instead of (v[i−1], v[i], v0).
    pub provoking_first: bool,
    /// GL_STENCIL_TEST with its function and operations, or None.
    pub stencil: Option<StencilState>,
    /// GL_ALPHA_TEST with glAlphaFunc, or None.
    pub alpha_test: Option<(CompareFunc, f32)>,
    /// GL_CULL_FACE with glCullFace, or None.
    pub cull: Option<CullFace>,
    /// glPolygonMode for (front, back) faces.
    pub polygon_mode: [PolygonMode; 2],
    /// glFrontFace(GL_CCW).
    pub front_ccw: bool,
    /// glPointSize.
    pub point_size: f32,
    /// glLineWidth.
    pub line_width: f32,
    /// How many leading entries of [`Vertex::var`] are interpolated.
    pub num_varyings: usize,
    /// GL_FLAT: the caller has copied the provoking vertex's varyings into every vertex and
    /// they are used as they are, not interpolated (llvmpipe's LP_INTERP_CONSTANT). With
    /// smooth shading even equal vertex values go through the perspective planes, whose f32
    /// rounding Mesa shows (e.g. 0.5 → 127 or 128 in RGBA8).
    pub flat_shading: bool,
    /// Clamp the shaded colour to [0, 1] before the fragment operations
    /// (GL_CLAMP_FRAGMENT_COLOR; always on for fixed-point buffers).
    pub clamp_fragment: bool,
    /// With [`RasterState::flat_shading`], how many leading varyings are constant (the
    /// colours); the others (texture coordinates, fog) are interpolated.
    pub flat_varyings: usize,
    /// Texturing, texture environments and fog (the fixed-function fragment program), when
    /// the draw has any; None: the colour sum alone.
    pub program: Option<std::sync::Arc<crate::fragment::program::FragmentProgram>>,
    /// The fast paths that may draw.
    pub fast: FastPaths,
    /// The active occlusion query's counter (GL 1.5 §4.1.6.1): every fragment that passes
    /// the per-fragment tests adds one.
    pub samples: Option<SampleCounter>,
}

/// A samples-passed counter shared by the threads drawing a query's primitives.
#[derive(Clone, Debug, Default)]
pub struct SampleCounter(pub std::sync::Arc<std::sync::atomic::AtomicU64>);

impl SampleCounter {
    #[inline]
    pub fn add(&self, n: u64) {
        self.0.fetch_add(n, std::sync::atomic::Ordering::Relaxed);
    }

    pub fn get(&self) -> u64 {
        self.0.load(std::sync::atomic::Ordering::Relaxed)
    }
}

impl PartialEq for SampleCounter {
    /// The same counter.
    fn eq(&self, o: &SampleCounter) -> bool {
        std::sync::Arc::ptr_eq(&self.0, &o.0)
    }
}

impl Default for RasterState {
    fn default() -> Self {
        RasterState {
            viewport: Rect {
                x: 0,
                y: 0,
                width: 0,
                height: 0,
            },
            depth_range: (0.0, 1.0),
            depth_range_f64: None,
            depth_test: false,
            depth_func: CompareFunc::Less,
            depth_mask: true,
            color_mask: [true; 4],
            scissor: None,
            blend: None,
            logic_op: None,
            clip_planes: UserClipPlanes::NONE,
            polygon_offset: PolygonOffset::default(),
            line_stipple: None,
            polygon_stipple: None,
            point_smooth: false,
            line_smooth: false,
            point_size_varying: None,
            two_side: false,
            provoking_first: false,
            alpha_test: None,
            stencil: None,
            cull: None,
            polygon_mode: [PolygonMode::Fill; 2],
            front_ccw: true,
            point_size: 1.0,
            line_width: 1.0,
            num_varyings: 0,
            flat_shading: false,
            clamp_fragment: true,
            flat_varyings: usize::MAX,
            program: None,
            fast: FastPaths::default(),
            samples: None,
        }
    }
}

impl RasterState {
    /// llvmpipe's `need_pipeline` (lp_state_rasterizer.c): with an unfilled polygon mode,
    /// smooth points or lines, a line stipple or a polygon stipple, the draw module's
    /// pipeline stages do polygon offset and two-sided colour selection (per vertex and by
    /// its determinant) instead of llvmpipe's set-up. A stipple pattern of 0xFFFF counts as
    /// no stipple (st_atom_rasterizer.c).
    pub fn uses_draw_pipeline(&self) -> bool {
        self.polygon_mode != [PolygonMode::Fill; 2]
            || self.point_smooth
            || self.line_smooth
            || self.line_stipple.is_some_and(|s| s.pattern != 0xFFFF)
            || self.polygon_stipple.is_some()
    }

    /// Whether filled triangles go through the draw module's pipeline stages
    /// (draw_need_pipeline for triangles under [`RasterState::uses_draw_pipeline`]):
    /// polygon stipple, unfilled modes, polygon offset or two-sided colours. Such triangles
    /// are culled and given their facing by the f32 determinant and offset per vertex.
    pub fn triangles_through_draw(&self) -> bool {
        self.uses_draw_pipeline()
            && (self.polygon_stipple.is_some()
                || self.polygon_mode != [PolygonMode::Fill; 2]
                || self.polygon_offset.any()
                || self.two_side)
    }

    /// The polygon offset llvmpipe's set-up adds to the fragments of filled triangles
    /// (factor, units) when they do not go through the draw module: every enable of the
    /// three offsets filled polygons there (Mesa's set-up does not check which one is on).
    pub fn setup_offset(&self) -> Option<(f32, f32)> {
        let o = &self.polygon_offset;
        (o.any() && !self.uses_draw_pipeline()).then_some((o.factor, o.units))
    }

    /// How many leading varyings of `nv` a primitive uses as they are (flat shading), not
    /// interpolated: 0 for smooth shading.
    #[inline]
    pub fn flat_count(&self, nv: usize) -> usize {
        if self.flat_shading {
            self.flat_varyings.min(nv)
        } else {
            0
        }
    }

    /// The pixel rectangle fragments may be written to (pixel ownership and the scissor test,
    /// GL 2.1 §4.1.1–4.1.2): the framebuffer of `width` × `height` pixels intersected with the
    /// scissor box, as (x0, y0, x1, y1) with exclusive upper bounds; None when empty.
    pub fn draw_region(&self, width: usize, height: usize) -> Option<(i32, i32, i32, i32)> {
        let (mut x0, mut y0) = (0i32, 0i32);
        let (mut x1, mut y1) = (width as i32, height as i32);
        if let Some(s) = self.scissor {
            x0 = x0.max(s.x);
            y0 = y0.max(s.y);
            x1 = x1.min(s.x.saturating_add(s.width.max(0)));
            y1 = y1.min(s.y.saturating_add(s.height.max(0)));
        }
        (x0 < x1 && y0 < y1).then_some((x0, y0, x1, y1))
    }
}

/// Where a fragment's colours come from (the fixed-function "fragment program"'s inputs,
/// GL 2.1 §3.8): interpolated varyings for flat and Gouraud shading, the lighting equation
/// per pixel for per-pixel Phong. The fragment pipeline then applies the texture
/// environments, the colour sum (§3.9) and fog (§3.10) to them.
pub trait Shader: Send + Sync {
    /// The primary colour (RGBA) of a fragment and, when the colour sum adds one, its
    /// secondary colour (RGB), unclamped. `front_facing` is the window-space facing of the
    /// polygon (always true for points and lines); `var` holds the interpolated varyings,
    /// `num_varyings` long.
    fn colors(&self, front_facing: bool, var: &[f32]) -> ([f32; 4], Option<[f32; 3]>);

    /// Some when, for polygons of this facing, [`Shader::colors`] returns varyings as they
    /// are (see [`ColorVaryings`]): the rasterizer then interpolates only those, and the
    /// plain-state kernels take over. None (the default) always calls `colors`.
    fn color_varyings(&self, front_facing: bool) -> Option<ColorVaryings> {
        let _ = front_facing;
        None
    }
}

/// A [`Shader`] whose colours are varyings: `colors` returns
/// `([v[p], v[p+1], v[p+2], v[p+3]], Some([v[s], v[s+1], v[s+2]]))` with `p = primary`,
/// `s = secondary` (None without a secondary).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ColorVaryings {
    pub primary: usize,
    pub secondary: Option<usize>,
}

impl ColorVaryings {
    /// The colours these varyings hold in `v` (those from `nv` on read as 0, as a flat
    /// triangle's constant planes hold them).
    #[inline]
    pub fn colors_of(&self, v: &[f32], nv: usize) -> ([f32; 4], Option<[f32; 3]>) {
        let at = |k: usize| if k < nv { v[k] } else { 0.0 };
        let p = self.primary;
        (
            [at(p), at(p + 1), at(p + 2), at(p + 3)],
            self.secondary.map(|s| [at(s), at(s + 1), at(s + 2)]),
        )
    }
}
