//! The GL state the stages after assembly read, translated once per draw into the back
//! end's [`RasterState`] (validated enums become the `raster` crate's types).

use raster::RasterState;

use crate::context::Context;
use crate::enums::*;
use crate::types::*;

impl Context {
    /// Whether `mode` draws filled triangles that llvmpipe's set-up takes directly (they
    /// are rasterized from prepared vertices through the raster queue).
    pub(crate) fn fills_triangles(&self, mode: GLenum) -> bool {
        !self.triangles_through_draw()
            && !matches!(mode, GL_POINTS | GL_LINES | GL_LINE_STRIP | GL_LINE_LOOP)
    }

    /// [`raster::RasterState::triangles_through_draw`] for the current state.
    pub(crate) fn triangles_through_draw(&self) -> bool {
        let r = &self.raster;
        let pm = self.effective_polygon_mode();
        let st = RasterState {
            polygon_mode: pm.map(|m| match m {
                GL_POINT => raster::PolygonMode::Point,
                GL_LINE => raster::PolygonMode::Line,
                _ => raster::PolygonMode::Fill,
            }),
            point_smooth: r.point_smooth,
            line_smooth: r.line_smooth,
            line_stipple: r.line_stipple.then_some(raster::LineStipple {
                factor: 1,
                pattern: r.line_stipple_pattern,
            }),
            polygon_stipple: r.polygon_stipple.then_some([0; 32]),
            polygon_offset: raster::PolygonOffset {
                fill: r.polygon_offset_fill,
                line: r.polygon_offset_line,
                point: r.polygon_offset_point,
                ..Default::default()
            },
            two_side: self.lighting.lighting && self.lighting.two_side,
            ..RasterState::default()
        };
        st.triangles_through_draw()
    }

    /// GL_CLAMP_FRAGMENT_COLOR in effect: TRUE, FALSE, or FIXED_ONLY (clamped for a
    /// fixed-point colour buffer).
    pub(crate) fn fragment_clamped(&self) -> bool {
        match self.raster.clamp_fragment_color {
            GL_FALSE_ENUM => false,
            GL_TRUE_ENUM => true,
            _ => self.fb.info().format == raster::ColorFormat::Rgba8,
        }
    }

    /// glPolygonMode as the rasterizer sees it: with face culling, a culled face takes the
    /// other face's mode (st_atom_rasterizer.c), which decides whether the draw module's
    /// pipeline runs.
    pub(crate) fn effective_polygon_mode(&self) -> [GLenum; 2] {
        let r = &self.raster;
        let mut m = r.polygon_mode;
        if r.cull_face && matches!(r.cull_face_mode, GL_FRONT | GL_FRONT_AND_BACK) {
            m[0] = m[1];
        }
        if r.cull_face && matches!(r.cull_face_mode, GL_BACK | GL_FRONT_AND_BACK) {
            m[1] = m[0];
        }
        m
    }

    /// The blend colour blending uses: clamped while fragment colours are clamped
    /// (st_atom_blend.c, as glGet reports it).
    pub(crate) fn blend_color_used(&self) -> glam::Vec4 {
        let c = self.raster.blend_color;
        if self.fragment_clamped() {
            c.clamp(glam::Vec4::ZERO, glam::Vec4::ONE)
        } else {
            c
        }
    }

    /// glPolygonOffset's units in window depth: `units · mrd · 2` in double with
    /// mrd = 1 / (2^bits − 1) (lp_state_setup.c, draw_pipe_offset.c; u_format.c
    /// util_get_depth_format_mrd), 0 without a depth buffer.
    fn offset_units(&self) -> f32 {
        let bits = self.fb.info().depth_bits;
        if bits == 0 {
            return 0.0;
        }
        let mrd = 1.0 / ((1u64 << bits) - 1) as f64;
        (self.raster.polygon_offset_units as f64 * mrd * 2.0) as f32
    }

    /// Whether the point parameters' distance attenuation is on (params ≠ (1, 0, 0)):
    /// vertices then carry their own point size.
    pub(crate) fn point_attenuated(&self) -> bool {
        self.raster.point_distance_attenuation != [1.0, 0.0, 0.0]
    }

    /// Snapshot of the rasterizer's state for a colour source reading `colors` varyings.
    pub(crate) fn raster_state(&self, colors: usize) -> RasterState {
        let r = &self.raster;
        let rect = |v: [GLint; 4]| raster::Rect {
            x: v[0],
            y: v[1],
            width: v[2],
            height: v[3],
        };
        RasterState {
            viewport: rect(r.viewport),
            depth_range: (r.depth_range[0] as f32, r.depth_range[1] as f32),
            depth_range_f64: Some((r.depth_range[0], r.depth_range[1])),
            flat_shading: self.lighting.shade_model == GL_FLAT,
            depth_test: r.depth_test && self.fb.info().depth_bits > 0,
            depth_func: compare_func(r.depth_func),
            depth_mask: r.depth_mask,
            // glDrawBuffer(GL_NONE): nothing reaches the colour buffer.
            color_mask: if self.draws_color() {
                r.color_mask
            } else {
                [false; 4]
            },
            scissor: r.scissor_test.then(|| rect(r.scissor)),
            blend: r.blend.then(|| raster::Blend {
                src_rgb: blend_factor(r.blend_src),
                dst_rgb: blend_factor(r.blend_dst),
                src_alpha: blend_factor(r.blend_src_alpha),
                dst_alpha: blend_factor(r.blend_dst_alpha),
                eq_rgb: blend_equation(r.blend_equation[0]),
                eq_alpha: blend_equation(r.blend_equation[1]),
                color: self.blend_color_used().to_array(),
            }),
            logic_op: r.color_logic_op.then(|| logic_op(r.logic_op)),
            clip_planes: self.user_clip_planes(),
            polygon_offset: raster::PolygonOffset {
                factor: r.polygon_offset_factor,
                units: self.offset_units(),
                fill: r.polygon_offset_fill,
                line: r.polygon_offset_line,
                point: r.polygon_offset_point,
            },
            line_stipple: r.line_stipple.then_some(raster::LineStipple {
                factor: r.line_stipple_factor as u32,
                pattern: r.line_stipple_pattern,
            }),
            polygon_stipple: r.polygon_stipple.then(|| {
                let p = &r.polygon_stipple_pattern;
                std::array::from_fn(|i| {
                    u32::from_be_bytes([p[4 * i], p[4 * i + 1], p[4 * i + 2], p[4 * i + 3]])
                })
            }),
            point_smooth: r.point_smooth,
            line_smooth: r.line_smooth,
            point_size_varying: None,
            two_side: self.lighting.lighting && self.lighting.two_side,
            provoking_first: self.raster.provoking_first,
            alpha_test: r
                .alpha_test
                .then(|| (compare_func(r.alpha_func), r.alpha_ref)),
            stencil: (r.stencil_test && self.fb.info().stencil).then(|| raster::StencilState {
                func: compare_func(r.stencil_func),
                reference: r.stencil_ref.clamp(0, 255) as u8,
                value_mask: r.stencil_value_mask as u8,
                fail: stencil_op(r.stencil_fail),
                depth_fail: stencil_op(r.stencil_depth_fail),
                depth_pass: stencil_op(r.stencil_depth_pass),
                write_mask: r.stencil_write_mask as u8,
            }),
            cull: r.cull_face.then_some(match r.cull_face_mode {
                GL_FRONT => raster::CullFace::Front,
                GL_BACK => raster::CullFace::Back,
                _ => raster::CullFace::FrontAndBack,
            }),
            polygon_mode: self.effective_polygon_mode().map(|m| match m {
                GL_POINT => raster::PolygonMode::Point,
                GL_LINE => raster::PolygonMode::Line,
                _ => raster::PolygonMode::Fill,
            }),
            front_ccw: r.front_face == GL_CCW,
            // st_atom_rasterizer.c: without per-vertex sizes glPointSize clamped to the
            // point parameters' [min, max]; line widths to llvmpipe's [1, 255].
            point_size: clamp_c(r.point_size, r.point_size_min, r.point_size_max),
            line_width: clamp_c(r.line_width, 1.0, 255.0),
            num_varyings: self.varying_count(colors),
            clamp_fragment: self.fragment_clamped(),
            flat_varyings: self.extras_at(),
            program: self.fragment_program(),
            fast: self.fast_paths,
            samples: self.queries.counter(),
        }
    }
}

const GL_FALSE_ENUM: GLenum = GL_FALSE as GLenum;
const GL_TRUE_ENUM: GLenum = GL_TRUE as GLenum;

fn compare_func(f: GLenum) -> raster::CompareFunc {
    use raster::CompareFunc::*;
    match f {
        GL_NEVER => Never,
        GL_LESS => Less,
        GL_EQUAL => Equal,
        GL_LEQUAL => Lequal,
        GL_GREATER => Greater,
        GL_NOTEQUAL => Notequal,
        GL_GEQUAL => Gequal,
        _ => Always,
    }
}

fn stencil_op(op: GLenum) -> raster::StencilOp {
    use raster::StencilOp::*;
    match op {
        GL_ZERO => Zero,
        GL_REPLACE => Replace,
        GL_INCR => Incr,
        GL_DECR => Decr,
        GL_INVERT => Invert,
        GL_INCR_WRAP => IncrWrap,
        GL_DECR_WRAP => DecrWrap,
        _ => Keep,
    }
}

/// Mesa's CLAMP(x, lo, hi): `x < lo ? lo : x > hi ? hi : x`.
fn clamp_c(x: f32, lo: f32, hi: f32) -> f32 {
    if x < lo {
        lo
    } else if x > hi {
        hi
    } else {
        x
    }
}

fn blend_equation(e: GLenum) -> raster::BlendEquation {
    use raster::BlendEquation::*;
    match e {
        GL_FUNC_SUBTRACT => Subtract,
        GL_FUNC_REVERSE_SUBTRACT => ReverseSubtract,
        GL_MIN => Min,
        GL_MAX => Max,
        _ => Add,
    }
}

fn logic_op(op: GLenum) -> raster::LogicOp {
    use raster::LogicOp::*;
    const OPS: [raster::LogicOp; 16] = [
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
    ];
    OPS[(op.wrapping_sub(GL_CLEAR) & 15) as usize]
}

fn blend_factor(f: GLenum) -> raster::BlendFactor {
    use crate::api::raster_state::{
        GL_ONE_MINUS_SRC1_ALPHA, GL_ONE_MINUS_SRC1_COLOR, GL_SRC1_COLOR,
    };
    use raster::BlendFactor::*;
    match f {
        GL_CONSTANT_COLOR => ConstantColor,
        GL_ONE_MINUS_CONSTANT_COLOR => OneMinusConstantColor,
        GL_CONSTANT_ALPHA => ConstantAlpha,
        GL_ONE_MINUS_CONSTANT_ALPHA => OneMinusConstantAlpha,
        // No second fragment colour: the dual-source factors read zero (probed).
        GL_SRC1_COLOR | GL_SRC1_ALPHA => Zero,
        GL_ONE_MINUS_SRC1_COLOR | GL_ONE_MINUS_SRC1_ALPHA => One,
        GL_ZERO => Zero,
        GL_ONE => One,
        GL_SRC_COLOR => SrcColor,
        GL_ONE_MINUS_SRC_COLOR => OneMinusSrcColor,
        GL_DST_COLOR => DstColor,
        GL_ONE_MINUS_DST_COLOR => OneMinusDstColor,
        GL_SRC_ALPHA => SrcAlpha,
        GL_ONE_MINUS_SRC_ALPHA => OneMinusSrcAlpha,
        GL_DST_ALPHA => DstAlpha,
        GL_ONE_MINUS_DST_ALPHA => OneMinusDstAlpha,
        _ => SrcAlphaSaturate,
    }
}
