//! fixedgl's back end: clipping (GL 2.1 §2.12), rasterization of points, lines and polygons
//! (§3.3–3.5) by llvmpipe's rules, per-fragment operations (§4.1) and the framebuffer (§4.2).
//!
//! This crate knows nothing about GL API state. The `gl` crate hands it clip-space vertices with
//! a flat array of varyings and a [`Shader`] that turns interpolated varyings into a colour; the
//! meaning of the varyings (colours, eye-space normals for per-pixel lighting, …) is the
//! shader's business. Flat shading is done by the caller: it copies the provoking vertex's
//! varyings into every vertex of the primitive before handing it over.
//!
//! The exactness target is `../shared/reference/mesa-behaviour.md` §4 (llvmpipe, Mesa 22.3.6).
//! The Mesa-rendered fixtures in `tests/fixtures/` (see its README) are reproduced with
//! identical coverage and stored depth and colour within 1 LSB.
//!
//! Entry points: [`draw_triangle`], [`draw_line`], [`draw_point`] (clip, rasterize, shade,
//! fragment operations) and [`Framebuffer::clear`]. For a binning rasterizer the triangle
//! path is split into [`triangle::setup_triangles`] (per triangle: clipping, viewport,
//! snapping, culling, interpolation set-up) and [`triangle::rasterize_triangle`] (per pixel,
//! within any rectangle), with [`fragment::FragmentOps`] derived once per draw;
//! [`triangle::rasterize_triangles`] runs a batch of set-ups on several threads
//! (`FIXEDGL_THREADS` overrides the thread count).

pub mod clip;
pub mod fragment;
pub mod framebuffer;
pub mod line;
pub mod point;
#[cfg(simd_kernel)]
mod simd;
#[cfg(simd_kernel)]
mod small;
pub mod triangle;

pub use framebuffer::{ColorFormat, Framebuffer, Target};
pub use line::draw_line;
pub use point::draw_point;
pub use triangle::draw_triangle;

/// Largest number of varyings a vertex carries.
pub const MAX_VARYINGS: usize = 16;

/// A vertex after transform and lighting: clip-space position plus varyings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex {
    /// Clip coordinates (x, y, z, w).
    pub clip: [f32; 4],
    /// Varyings; only the first [`RasterState::num_varyings`] are interpolated.
    pub var: [f32; MAX_VARYINGS],
}

impl Default for Vertex {
    fn default() -> Self {
        Vertex {
            clip: [0.0, 0.0, 0.0, 1.0],
            var: [0.0; MAX_VARYINGS],
        }
    }
}

/// Depth comparison (GL 2.1 §4.1.5, glDepthFunc; also glAlphaFunc).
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

/// Everything the back end needs besides the primitive itself.
#[derive(Clone, Copy, Debug, PartialEq)]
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
    /// GL_BLEND with glBlendFunc (src, dst), or None.
    pub blend: Option<(BlendFactor, BlendFactor)>,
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
        }
    }
}

/// Turns interpolated varyings into a fragment colour (the fixed-function "fragment program":
/// colour sum for Gouraud, the lighting equation for per-pixel Phong).
pub trait Shader: Send + Sync {
    /// `front_facing` is the window-space facing of the polygon (always true for points and
    /// lines); `var` holds the interpolated varyings, `num_varyings` long. Returns RGBA,
    /// unclamped.
    fn shade(&self, front_facing: bool, var: &[f32]) -> [f32; 4];

    /// Some when, for polygons of this facing, [`Shader::shade`] is exactly a colour sum of
    /// varyings (see [`ColorSum`]); the triangle rasterizer then interpolates only those
    /// varyings and does the sum itself. None (the default) always calls `shade`.
    fn color_sum(&self, front_facing: bool) -> Option<ColorSum> {
        let _ = front_facing;
        None
    }
}

/// A shader that is a plain colour sum (GL 2.1 §3.9): `shade` returns
/// `[v[p] + v[s], v[p+1] + v[s+1], v[p+2] + v[s+2], v[p+3]]` (f32 additions) with
/// `p = primary`, `s = secondary`, or `[v[p], v[p+1], v[p+2], v[p+3]]` without a secondary.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ColorSum {
    pub primary: usize,
    pub secondary: Option<usize>,
}

/// `a·b + c` with a single rounding (IEEE fused multiply-add) in f32, as llvmpipe's
/// `lp_build_fmuladd` computes it on an FMA CPU, without a libm call: the product is exact
/// in f64 and the f64 sum is rounded once more to f32, which is the correctly rounded result
/// unless the sum lands exactly on an f32 rounding midpoint; then the sum's exact error
/// (TwoSum) decides the direction.
///
/// Built with the `fma` target feature (e.g. `-C target-cpu=native` on an FMA CPU) this is
/// the hardware instruction, which gives the same correctly rounded result.
#[inline]
pub fn fma_f32(a: f32, b: f32, c: f32) -> f32 {
    #[cfg(target_feature = "fma")]
    {
        a.mul_add(b, c)
    }
    #[cfg(not(target_feature = "fma"))]
    {
        fma_f32_product(a as f64 * b as f64, c)
    }
}

/// An f32 attribute plane (a0, da/dx, da/dy) at pixel (x, y) as llvmpipe's fragment shader
/// evaluates it: `fma(da/dy, y, fma(da/dx, x, a0))`. `row` must be `da/dy as f64 * y as f64`
/// (the exact product, computed once per row by the emulated path).
#[inline(always)]
pub fn eval_plane(p: &[f32; 3], x: f32, y: f32, row: f64) -> f32 {
    #[cfg(target_feature = "fma")]
    {
        let _ = row;
        p[2].mul_add(y, p[1].mul_add(x, p[0]))
    }
    #[cfg(not(target_feature = "fma"))]
    {
        let _ = y;
        fma_f32_product(row, fma_f32_product(p[1] as f64 * x as f64, p[0]))
    }
}

/// [`fma_f32`] given the exact f64 product `p = a·b` of two f32 values (so that a product
/// shared by many evaluations, e.g. a plane's y term along a row, is computed once).
#[inline]
pub fn fma_f32_product(p: f64, c: f32) -> f32 {
    let cd = c as f64;
    let s = p + cd;
    let bits = s.to_bits();
    if bits & 0x1FFF_FFFF == 0x1000_0000 {
        let bb = s - p;
        let e = (p - (s - bb)) + (cd - bb);
        if e != 0.0 {
            let t = if (e > 0.0) == (s > 0.0) {
                bits + 1
            } else {
                bits - 1
            };
            return f64::from_bits(t) as f32;
        }
    }
    s as f32
}

/// A vertex after the perspective divide and the viewport transform (GL 2.1 §2.11.1), in GL
/// window coordinates (y up). Computed in f32 as the gallium draw module does
/// (mesa-behaviour.md §4.1): `x_w = x_c·(1/w_c)·(w/2) + (x + w/2)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindowVertex {
    pub x: f32,
    pub y: f32,
    /// y in gallium's y-down window space (see [`RasterState::window_y_down`]).
    pub y_down: f32,
    /// Window depth z_w = z_ndc·(f−n)/2 + (f+n)/2.
    pub z: f32,
    /// 1 / w_clip.
    pub inv_w: f32,
    pub var: [f32; MAX_VARYINGS],
}

impl RasterState {
    /// The viewport transform of a clip-space vertex (mesa-behaviour.md §4.1) for a
    /// framebuffer of `fb_height` rows, as the draw module's JIT applies it to vertices
    /// straight from the vertex stage: `fma(x_c·(1/w), scale, translate)` (draw_llvm.c
    /// `generate_viewport` uses `lp_build_fmuladd`, fused on the reference FMA CPU).
    pub fn to_window(&self, v: &Vertex, fb_height: usize) -> WindowVertex {
        self.viewport_transform(v, fb_height, true)
    }

    /// The viewport transform of a vertex the clipper created: draw_pipe_clip.c's C code
    /// `pos·oow·scale + trans`, not fused.
    pub fn to_window_clipped(&self, v: &Vertex, fb_height: usize) -> WindowVertex {
        self.viewport_transform(v, fb_height, false)
    }

    /// Viewport scale and translate for (x, y_up, y_down, z), in f32 as st/mesa computes them
    /// (depth terms from doubles: `_mesa_get_viewport_xform`).
    pub(crate) fn viewport_xform(&self, fb_height: usize) -> ([f32; 4], [f32; 4]) {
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

    fn viewport_transform(&self, v: &Vertex, fb_height: usize, fused: bool) -> WindowVertex {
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
    pub fn window_y_down(&self, v: &Vertex, fb_height: usize) -> f32 {
        self.to_window(v, fb_height).y_down
    }

    /// The pixel rectangle fragments may be written to: the framebuffer intersected with the
    /// scissor box, as (x0, y0, x1, y1) with exclusive upper bounds; None when empty.
    pub fn draw_region(&self, fb: &Framebuffer) -> Option<(i32, i32, i32, i32)> {
        let (mut x0, mut y0) = (0i32, 0i32);
        let (mut x1, mut y1) = (fb.width as i32, fb.height as i32);
        if let Some(s) = self.scissor {
            x0 = x0.max(s.x);
            y0 = y0.max(s.y);
            x1 = x1.min(s.x.saturating_add(s.width.max(0)));
            y1 = y1.min(s.y.saturating_add(s.height.max(0)));
        }
        (x0 < x1 && y0 < y1).then_some((x0, y0, x1, y1))
    }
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

impl WindowVertex {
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

/// The viewport transform of [`RasterState::to_window`] (`fused`) or
/// [`RasterState::to_window_clipped`] with a precomputed (scale, translate).
#[inline]
pub(crate) fn window_position(v: &Vertex, xform: &([f32; 4], [f32; 4]), fused: bool) -> WindowPos {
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
