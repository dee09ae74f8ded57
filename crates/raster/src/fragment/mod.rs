//! Per-fragment work (GL 2.1 §3.8–§4.2) as an ordered list of stages chosen once per state
//! change ([`Pipeline::new`]), as llvmpipe generates one fragment function per state:
//!
//! 1. pixel ownership and the scissor test (§4.1.1–4.1.2): not a stage at run time — the
//!    rasterizers generate fragments only inside the draw region
//!    ([`crate::RasterState::draw_region`]);
//! 2. [`Stage::Shade`]: the fragment colour (§3.8–3.10), itself a list of [`ShadeStep`]s —
//!    the colour source (the [`crate::Shader`]), the texture environments, the colour sum,
//!    fog — then clamped for a fixed-point buffer;
//! 3. [`Stage::AlphaTest`] (§4.1.4);
//! 4. [`Stage::StencilDepth`] (§4.1.5–4.1.6, one stage as in llvmpipe: the depth test's
//!    outcome picks the stencil operation);
//! 5. [`Stage::Output`]: the conversion to the buffer's format, blending (§4.1.8), the colour
//!    mask (§4.2.2) and the store ([`ops`]).
//!
//! Shading has no side effect, so without an alpha test it is placed after the depth and
//! stencil tests (llvmpipe's early depth test): a fragment that fails them is never shaded.
//! [`Pipeline::run`] is the reference per-fragment path every rasterizer can use; the fast
//! kernels (`crate::kernels`) are specialisations of it for the states [`Pipeline::plain`]
//! recognises, selected in one place (`crate::rast::Plan`).

pub mod fog;
pub mod ops;
pub mod pixels;
pub mod program;
pub mod texenv;

use crate::convert::float_to_unorm8;
use crate::framebuffer::{ColorFormat, ColorRows, Target};
use crate::state::{Blend, CompareFunc, LogicOp, PolygonStipple, RasterState, StencilState};

/// One stage of the fragment pipeline, in order (see the module).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stage {
    /// Compute the fragment colour ([`Pipeline::shading`]).
    Shade,
    /// §4.1.4: fragments whose alpha fails `func` against the reference are discarded.
    AlphaTest(CompareFunc, f32),
    /// [`Stage::AlphaTest`] on an RGBA8 buffer: llvmpipe (lp_bld_alpha.c) compares alpha and
    /// the reference in the buffer's precision, both converted to unorm8 first.
    AlphaTest8(CompareFunc, u8),
    /// §4.1.5–4.1.6: the stencil test when there is one, then the depth test (`func`, and
    /// whether passing fragments write depth) when there is one.
    StencilDepth {
        stencil: Option<StencilState>,
        depth: Option<(CompareFunc, bool)>,
    },
    /// Conversion, blending or the logic operation, the colour mask and the store.
    Output {
        blend: Option<Blend>,
        logic: Option<LogicOp>,
        mask: [bool; 4],
    },
}

/// One step of the fragment colour computation (§3.8–3.10), in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShadeStep {
    /// The primary and secondary colours from the colour source ([`crate::Shader::colors`]).
    Colors,
    /// §3.9: the secondary colour's RGB added to the primary's.
    ColorSum,
    /// The texture environments, colour sum and fog of the draw's [`program::FragmentProgram`]
    /// (instead of [`ShadeStep::ColorSum`]).
    Program,
    /// Clamp to [0, 1] (fixed-point buffers; GL_CLAMP_FRAGMENT_COLOR).
    Clamp,
}

/// A short list kept inline (a pipeline is built per draw, without an allocation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct List<T: Copy, const N: usize> {
    items: [T; N],
    len: usize,
}

impl<T: Copy, const N: usize> List<T, N> {
    /// An empty list (`fill` pads the unused entries).
    pub fn new(fill: T) -> Self {
        List {
            items: [fill; N],
            len: 0,
        }
    }

    pub fn push(&mut self, v: T) {
        self.items[self.len] = v;
        self.len += 1;
    }
}

impl<T: Copy, const N: usize> std::ops::Deref for List<T, N> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        &self.items[..self.len]
    }
}

/// The fragment pipeline of one draw: its stages, derived once from [`RasterState`] and the
/// framebuffer's formats.
#[derive(Clone, Debug, PartialEq)]
pub struct Pipeline {
    pub stages: List<Stage, 4>,
    pub shading: List<ShadeStep, 4>,
    /// Depth buffer bits (0: none).
    pub depth_bits: u32,
    pub format: ColorFormat,
    /// §3.5.6: the polygon stipple, a coverage test of filled polygons at their window
    /// position ([`Pipeline::stippled`]) that the triangle rasterizers apply.
    pub stipple: Option<PolygonStipple>,
    /// The fragment program of [`ShadeStep::Program`].
    pub program: Option<std::sync::Arc<program::FragmentProgram>>,
    /// The occlusion query counting the fragments that reach [`Stage::Output`].
    pub samples: Option<crate::state::SampleCounter>,
}

impl Pipeline {
    /// The pipeline of `st` on a framebuffer with colour format `format`, `depth_bits` of
    /// depth (0: none) and a stencil buffer or not.
    pub fn new(st: &RasterState, format: ColorFormat, depth_bits: u32, stencil: bool) -> Self {
        let depth = (st.depth_test && depth_bits > 0).then_some((st.depth_func, st.depth_mask));
        let stencil = st.stencil.filter(|_| stencil);
        let mut stages = List::new(Stage::Shade);
        let tests = (stencil.is_some() || depth.is_some())
            .then_some(Stage::StencilDepth { stencil, depth });
        match st.alpha_test {
            Some((func, reference)) => {
                stages.push(Stage::Shade);
                stages.push(if format == ColorFormat::Rgba8 {
                    Stage::AlphaTest8(func, float_to_unorm8(reference))
                } else {
                    Stage::AlphaTest(func, reference)
                });
                tests.into_iter().for_each(|t| stages.push(t));
            }
            None => {
                // Early depth and stencil tests: shading has no side effect.
                tests.into_iter().for_each(|t| stages.push(t));
                stages.push(Stage::Shade);
            }
        }
        // A logic operation replaces blending; on a float buffer it does nothing
        // (lp_bld_blend_aos.c), blending included.
        let float = format == ColorFormat::RgbaF32;
        stages.push(Stage::Output {
            blend: st.blend.filter(|_| st.logic_op.is_none()),
            logic: st.logic_op.filter(|_| !float),
            mask: st.color_mask,
        });
        let mut shading = List::new(ShadeStep::Colors);
        shading.push(ShadeStep::Colors);
        shading.push(if st.program.is_some() {
            ShadeStep::Program
        } else {
            ShadeStep::ColorSum
        });
        // Fixed-point colour buffers always clamp (GL 2.1 §4.1.8 / §3.13).
        if st.clamp_fragment || format == ColorFormat::Rgba8 {
            shading.push(ShadeStep::Clamp);
        }
        Pipeline {
            stages,
            shading,
            depth_bits,
            format,
            stipple: st.polygon_stipple,
            program: st.program.clone(),
            samples: st.samples.clone(),
        }
    }

    /// The pipeline of `st` drawing into `t`.
    pub fn for_target(st: &RasterState, t: &Target) -> Self {
        let format = match t.color {
            ColorRows::Rgba8(_) => ColorFormat::Rgba8,
            ColorRows::RgbaF32(_) => ColorFormat::RgbaF32,
        };
        let bits = t.depth_bits;
        Self::new(st, format, bits, t.stencil.is_some())
    }

    /// The stored depth value of a fragment at window depth `z` (0 without a depth buffer).
    #[inline]
    pub fn depth_fixed(&self, z: f32) -> u32 {
        if self.depth_bits == 0 {
            0
        } else {
            crate::convert::depth_to_fixed(z, self.depth_bits)
        }
    }

    /// Whether the polygon stipple keeps pixel (x, y) of a filled polygon (always without
    /// one): bit 31 − (x mod 32) of row y mod 32, window-aligned (st_atom_stipple.c).
    #[inline(always)]
    pub fn stippled(&self, x: i32, y: i32) -> bool {
        match &self.stipple {
            None => true,
            Some(rows) => rows[(y & 31) as usize] >> (31 - (x & 31)) & 1 != 0,
        }
    }

    /// Runs the stages for one fragment at pixel index `idx` with stored depth `z`;
    /// `shade()` gives its shaded colour ([`Pipeline::shade`] of its colours, or
    /// [`Pipeline::shade_program`]) and is called at most once, when the colour can matter.
    #[inline]
    pub fn run(&self, t: &mut Target, idx: usize, z: u32, shade: impl FnOnce() -> [f32; 4]) {
        let mut shade = Some(shade);
        let mut c = [0.0f32; 4];
        for stage in self.stages.iter() {
            match *stage {
                Stage::Shade => {
                    let Some(f) = shade.take() else { return };
                    c = f();
                }
                Stage::AlphaTest(func, reference) => {
                    if !func.test(c[3], reference) {
                        return;
                    }
                }
                Stage::AlphaTest8(func, reference) => {
                    if !func.test(float_to_unorm8(c[3]), reference) {
                        return;
                    }
                }
                Stage::StencilDepth { stencil, depth } => {
                    if !ops::stencil_depth(t, idx, z, stencil, depth) {
                        return;
                    }
                }
                Stage::Output {
                    ref blend,
                    logic,
                    mask,
                } => {
                    if let Some(s) = &self.samples {
                        s.add(1);
                    }
                    ops::write_color(t, idx, c, blend.as_ref(), logic, mask)
                }
            }
        }
    }

    /// The fragment colour from its source colours: [`Pipeline::shading`] in order (for a
    /// pipeline without a fragment program: the program step leaves the colour as it is).
    #[inline]
    pub fn shade(&self, colors: ([f32; 4], Option<[f32; 3]>)) -> [f32; 4] {
        self.shade_via(colors, || colors.0)
    }

    /// The fragment colour of a fragment at GL pixel (x, y) through the draw's fragment
    /// program `bound` (sampling each unit's texel from the fragment's quad: `at` gives the
    /// primitive's `nv` varyings at any pixel, `var` those at the fragment), then the clamp.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub fn shade_program(
        &self,
        bound: &program::BoundProgram<'_>,
        colors: ([f32; 4], Option<[f32; 3]>),
        var: &[f32],
        xy: (i32, i32),
        fb_height: i32,
        at: &dyn program::VaryingsAt,
        nv: usize,
    ) -> [f32; 4] {
        self.shade_via(colors, || bound.shade(colors, var, xy, fb_height, at, nv))
    }

    /// [`Pipeline::shading`] in order, with `program()` giving the
    /// [`ShadeStep::Program`] step's colour.
    #[inline(always)]
    pub fn shade_via(
        &self,
        colors: ([f32; 4], Option<[f32; 3]>),
        program: impl FnOnce() -> [f32; 4],
    ) -> [f32; 4] {
        self.shade_via_covered(colors, program, None)
    }

    /// [`Pipeline::shade_via`] for a fragment of a smooth point or line: the alpha is
    /// multiplied by `coverage` after the colour steps and before the clamp (as the draw
    /// module's antialiasing fragment-shader epilogue does).
    #[inline(always)]
    pub fn shade_via_covered(
        &self,
        (primary, secondary): ([f32; 4], Option<[f32; 3]>),
        program: impl FnOnce() -> [f32; 4],
        coverage: Option<f32>,
    ) -> [f32; 4] {
        let mut c = primary;
        let mut program = Some(program);
        let mut covered = coverage.is_none();
        for step in self.shading.iter() {
            match step {
                ShadeStep::Colors => {}
                ShadeStep::ColorSum => {
                    if let Some(s) = secondary {
                        c = [c[0] + s[0], c[1] + s[1], c[2] + s[2], c[3]];
                    }
                }
                ShadeStep::Program => {
                    if let Some(p) = program.take() {
                        c = p();
                    }
                }
                ShadeStep::Clamp => {
                    if let Some(a) = coverage {
                        c[3] *= a;
                        covered = true;
                    }
                    c = c.map(|v| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) });
                }
            }
        }
        if !covered {
            c[3] *= coverage.unwrap_or(1.0);
        }
        c
    }

    /// The draw's fragment program bound for drawing, when it has one.
    pub fn bind_program(&self) -> Option<program::BoundProgram<'_>> {
        self.program.as_deref().map(program::BoundProgram::new)
    }

    /// The depth test of the plain state when this pipeline is one (see
    /// [`Pipeline::plain`]): None without one, else (function, depth writes).
    pub fn plain(&self) -> Option<PlainState> {
        // The kernels do not count fragments for an occlusion query.
        if self.samples.is_some() {
            return None;
        }
        let rgba8 = self.format == ColorFormat::Rgba8;
        let shading =
            self.shading[..] == [ShadeStep::Colors, ShadeStep::ColorSum, ShadeStep::Clamp][..];
        let output = Stage::Output {
            blend: None,
            logic: None,
            mask: [true; 4],
        };
        let depth = match self.stages[..] {
            [Stage::Shade, o] if o == output => None,
            [Stage::StencilDepth {
                stencil: None,
                depth: Some(d),
            }, Stage::Shade, o]
                if o == output =>
            {
                Some(d)
            }
            _ => return None,
        };
        let plain = rgba8 && shading && self.depth_bits <= 24 && self.stipple.is_none();
        plain.then_some(PlainState {
            depth,
            depth_bits: self.depth_bits,
        })
    }
}

/// The plain state: an RGBA8 buffer, no alpha test, stencil test, blending, logic operation,
/// colour mask or polygon stipple, the colour the colour sum of the source colours
/// (clamped), depth of at most 24 bits — what the fast kernels draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlainState {
    /// The depth test (function, depth writes), when there is one and a depth buffer.
    pub depth: Option<(CompareFunc, bool)>,
    pub depth_bits: u32,
}
