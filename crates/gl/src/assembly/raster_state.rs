//! The GL state the stages after assembly read, translated once per draw into the back
//! end's [`RasterState`] (validated enums become the `raster` crate's types).

use raster::RasterState;

use crate::context::Context;
use crate::enums::*;
use crate::types::*;

impl Context {
    /// Whether `mode` draws filled triangles in the current polygon mode (they are
    /// rasterized from prepared vertices).
    pub(crate) fn fills_triangles(&self, mode: GLenum) -> bool {
        self.raster.polygon_mode == [GL_FILL; 2]
            && !matches!(mode, GL_POINTS | GL_LINES | GL_LINE_STRIP | GL_LINE_LOOP)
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
            blend: r
                .blend
                .then(|| (blend_factor(r.blend_src), blend_factor(r.blend_dst))),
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
            polygon_mode: r.polygon_mode.map(|m| match m {
                GL_POINT => raster::PolygonMode::Point,
                GL_LINE => raster::PolygonMode::Line,
                _ => raster::PolygonMode::Fill,
            }),
            front_ccw: r.front_face == GL_CCW,
            point_size: r.point_size,
            line_width: r.line_width,
            num_varyings: self.varying_count(colors),
            clamp_fragment: self.fragment_clamped(),
            flat_varyings: self.extras_at(),
            program: self.fragment_program(),
            fast: self.fast_paths,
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

fn blend_factor(f: GLenum) -> raster::BlendFactor {
    use raster::BlendFactor::*;
    match f {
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
