//! API-visible state, grouped as the GL attribute groups (GL 2.1 §6.2, tables 6.5–6.31), with
//! the defaults of mesa-behaviour.md §2. Derived state lives in `tnl` and is rebuilt on dirty flags.

use glam::{Mat4, Vec3, Vec4};

use crate::enums::*;
use crate::matrix::GlMatrix;
use crate::types::*;

/// One light source (table 6.10). `position` and `spot_direction` are in eye coordinates,
/// transformed by the modelview current at the glLight call (§2.14.1; mesa-behaviour.md §2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub enabled: bool,
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    pub position: Vec4,
    /// Stored unnormalized.
    pub spot_direction: Vec3,
    pub spot_exponent: f32,
    pub spot_cutoff: f32,
    pub constant_attenuation: f32,
    pub linear_attenuation: f32,
    pub quadratic_attenuation: f32,
}

impl Light {
    pub fn new(index: usize) -> Self {
        let on = if index == 0 {
            Vec4::ONE
        } else {
            Vec4::new(0.0, 0.0, 0.0, 1.0)
        };
        Light {
            enabled: false,
            ambient: Vec4::new(0.0, 0.0, 0.0, 1.0),
            diffuse: on,
            specular: on,
            position: Vec4::new(0.0, 0.0, 1.0, 0.0),
            spot_direction: Vec3::new(0.0, 0.0, -1.0),
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            constant_attenuation: 1.0,
            linear_attenuation: 0.0,
            quadratic_attenuation: 0.0,
        }
    }
}

/// One face's material (table 6.9).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    pub emission: Vec4,
    pub shininess: f32,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            diffuse: Vec4::new(0.8, 0.8, 0.8, 1.0),
            specular: Vec4::new(0.0, 0.0, 0.0, 1.0),
            emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
            shininess: 0.0,
        }
    }
}

/// Material attributes a glMaterial / glColorMaterial call can name (bit set).
pub mod mat_attr {
    pub const AMBIENT: u8 = 1;
    pub const DIFFUSE: u8 = 2;
    pub const SPECULAR: u8 = 4;
    pub const EMISSION: u8 = 8;
    pub const SHININESS: u8 = 16;
}

/// Face bits: 1 = front, 2 = back.
pub const FACE_FRONT: u8 = 1;
pub const FACE_BACK: u8 = 2;

/// GL_MAX_LIGHTS: lights GL_LIGHT0 … GL_LIGHT7.
pub const MAX_LIGHTS: usize = 8;

/// The lighting attribute group (table 6.9–6.11) minus the lights' enables.
#[derive(Clone, Debug, PartialEq)]
pub struct LightingState {
    pub lighting: bool,
    pub lights: [Light; MAX_LIGHTS],
    /// Front (0) and back (1) materials.
    pub material: [Material; 2],
    pub model_ambient: Vec4,
    pub local_viewer: bool,
    pub two_side: bool,
    /// GL_LIGHT_MODEL_COLOR_CONTROL == GL_SEPARATE_SPECULAR_COLOR.
    pub separate_specular: bool,
    pub color_material: bool,
    pub color_material_face: GLenum,
    pub color_material_mode: GLenum,
    pub shade_model: GLenum,
    pub normalize: bool,
    pub rescale_normal: bool,
    /// GL_CLAMP_VERTEX_COLOR.
    pub clamp_vertex_color: bool,
}

impl Default for LightingState {
    fn default() -> Self {
        LightingState {
            lighting: false,
            lights: std::array::from_fn(Light::new),
            material: [Material::default(); 2],
            model_ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            local_viewer: false,
            two_side: false,
            separate_specular: false,
            color_material: false,
            color_material_face: GL_FRONT_AND_BACK,
            color_material_mode: GL_AMBIENT_AND_DIFFUSE,
            shade_model: GL_SMOOTH,
            normalize: false,
            rescale_normal: false,
            clamp_vertex_color: true,
        }
    }
}

impl LightingState {
    /// Which face bits and attributes glColorMaterial names (§2.14.3).
    pub fn color_material_bits(&self) -> (u8, u8) {
        color_material_bits(self.color_material_face, self.color_material_mode)
    }

    /// The face bits and attributes tracked now: Some while GL_COLOR_MATERIAL is enabled.
    pub fn tracked_material(&self) -> Option<(u8, u8)> {
        self.color_material.then(|| self.color_material_bits())
    }
}

/// Which face bits and attributes glColorMaterial(face, mode) names (§2.14.3).
fn color_material_bits(face: GLenum, mode: GLenum) -> (u8, u8) {
    use mat_attr::*;
    let faces = match face {
        GL_FRONT => FACE_FRONT,
        GL_BACK => FACE_BACK,
        _ => FACE_FRONT | FACE_BACK,
    };
    let attrs = match mode {
        GL_AMBIENT => AMBIENT,
        GL_DIFFUSE => DIFFUSE,
        GL_SPECULAR => SPECULAR,
        GL_EMISSION => EMISSION,
        _ => AMBIENT | DIFFUSE,
    };
    (faces, attrs)
}

/// Sets the named attributes of the named faces to `v` (glMaterial's and glColorMaterial's write).
pub fn set_material(mats: &mut [Material; 2], faces: u8, attrs: u8, v: Vec4) {
    use mat_attr::*;
    for (i, m) in mats.iter_mut().enumerate() {
        if faces & (1 << i) == 0 {
            continue;
        }
        if attrs & AMBIENT != 0 {
            m.ambient = v;
        }
        if attrs & DIFFUSE != 0 {
            m.diffuse = v;
        }
        if attrs & SPECULAR != 0 {
            m.specular = v;
        }
        if attrs & EMISSION != 0 {
            m.emission = v;
        }
        if attrs & SHININESS != 0 {
            m.shininess = v.x;
        }
    }
}

/// A matrix stack (§2.11.2) of Mesa matrices (type, sticky flags and inverse: `crate::matrix`).
#[derive(Clone, Debug, PartialEq)]
pub struct MatrixStack {
    pub stack: Vec<GlMatrix>,
    pub max_depth: usize,
}

impl MatrixStack {
    pub fn new(max_depth: usize) -> Self {
        MatrixStack {
            stack: vec![GlMatrix::new()],
            max_depth,
        }
    }
    pub fn top(&self) -> &Mat4 {
        self.top_matrix().mat()
    }
    pub fn top_matrix(&self) -> &GlMatrix {
        self.stack.last().expect("matrix stack is never empty")
    }
    pub fn top_matrix_mut(&mut self) -> &mut GlMatrix {
        self.stack.last_mut().expect("matrix stack is never empty")
    }
}

/// Texture matrix stacks: one per texture unit Mesa keeps a stack for (MAX_TEXTURE_UNITS);
/// the first GL_MAX_TEXTURE_COORDS of them are used in rendering.
pub const TEXTURE_MATRIX_STACKS: usize = 32;

/// The transform attribute group and the stacks (tables 6.4–6.5).
#[derive(Clone, Debug, PartialEq)]
pub struct TransformState {
    pub matrix_mode: GLenum,
    pub modelview: MatrixStack,
    pub projection: MatrixStack,
    /// Per texture unit.
    pub texture: Vec<MatrixStack>,
    /// The unit whose texture stack GL_TEXTURE mode works on (Mesa's CurrentStack: set by
    /// glMatrixMode(GL_TEXTURE) and by glActiveTexture in that mode).
    pub texture_unit: usize,
    pub color: MatrixStack,
}

impl Default for TransformState {
    fn default() -> Self {
        TransformState {
            matrix_mode: GL_MODELVIEW,
            modelview: MatrixStack::new(32),
            projection: MatrixStack::new(32),
            texture: (0..TEXTURE_MATRIX_STACKS)
                .map(|_| MatrixStack::new(10))
                .collect(),
            texture_unit: 0,
            color: MatrixStack::new(10),
        }
    }
}

/// The current vertex attributes (table 6.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Current {
    pub color: Vec4,
    pub secondary_color: Vec4,
    pub normal: Vec3,
    /// Per texture coordinate unit (glMultiTexCoord; glTexCoord sets unit 0).
    pub tex_coord: [Vec4; crate::texture::MAX_TEXTURE_COORD_UNITS],
    pub fog_coord: f32,
    pub index: f32,
    pub edge_flag: bool,
}

impl Default for Current {
    fn default() -> Self {
        Current {
            color: Vec4::ONE,
            secondary_color: Vec4::new(0.0, 0.0, 0.0, 1.0),
            normal: Vec3::Z,
            tex_coord: [Vec4::new(0.0, 0.0, 0.0, 1.0); crate::texture::MAX_TEXTURE_COORD_UNITS],
            fog_coord: 0.0,
            index: 1.0,
            edge_flag: true,
        }
    }
}

/// Rasterization, per-fragment and framebuffer-control state (tables 6.12–6.21).
#[derive(Clone, Debug, PartialEq)]
pub struct RasterControl {
    pub viewport: [GLint; 4],
    pub depth_range: [f64; 2],
    pub depth_test: bool,
    pub depth_func: GLenum,
    pub depth_mask: bool,
    pub clear_color: Vec4,
    pub clear_depth: f64,
    pub clear_stencil: GLint,
    pub color_mask: [bool; 4],
    pub cull_face: bool,
    pub cull_face_mode: GLenum,
    pub front_face: GLenum,
    pub point_size: f32,
    pub line_width: f32,
    pub scissor_test: bool,
    pub scissor: [GLint; 4],
    pub blend: bool,
    /// glBlendFuncSeparate's RGB factors (glBlendFunc sets both pairs).
    pub blend_src: GLenum,
    pub blend_dst: GLenum,
    pub blend_src_alpha: GLenum,
    pub blend_dst_alpha: GLenum,
    /// glBlendEquationSeparate (RGB, alpha).
    pub blend_equation: [GLenum; 2],
    /// glBlendColor, unclamped (glGet clamps it while fragment colours are clamped).
    pub blend_color: Vec4,
    pub color_logic_op: bool,
    /// GL_INDEX_LOGIC_OP (GL 1.0's GL_LOGIC_OP): stored, no effect in RGBA.
    pub index_logic_op: bool,
    pub logic_op: GLenum,
    /// glClipPlane's planes in eye coordinates (float, as Mesa stores them).
    pub clip_eye: [[f32; 4]; 8],
    /// The planes in clip coordinates (Mesa's _ClipUserPlane): eye plane · P⁻¹, recomputed
    /// where Mesa recomputes it ([`RasterControl::clip_projection_stale`]).
    pub clip_space: [[f32; 4]; 8],
    /// Bit i: GL_CLIP_PLANE0 + i enabled.
    pub clip_enabled: u8,
    /// The projection matrix changed since the clip-space planes were computed (Mesa's
    /// _NEW_PROJECTION, handled at the next state validation).
    pub clip_projection_stale: bool,
    pub polygon_offset_factor: f32,
    pub polygon_offset_units: f32,
    pub polygon_offset_line: bool,
    pub polygon_offset_point: bool,
    /// glLineStipple (factor clamped to [1, 256]).
    pub line_stipple_factor: GLint,
    pub line_stipple_pattern: u16,
    /// glPolygonStipple's pattern, 32 rows of 4 bytes (first row bottom, MSB leftmost); all
    /// ones by default (Mesa's context init).
    pub polygon_stipple_pattern: [u8; 128],
    /// GL 1.4 point parameters.
    pub point_size_min: f32,
    pub point_size_max: f32,
    pub point_fade_threshold: f32,
    pub point_distance_attenuation: [f32; 3],
    /// GL_POINT_SPRITE_COORD_ORIGIN (GL 2.0): stored; fixedgl has no point sprites.
    pub point_sprite_coord_origin: GLenum,
    pub alpha_test: bool,
    pub alpha_func: GLenum,
    pub alpha_ref: f32,
    pub dither: bool,
    pub polygon_mode: [GLenum; 2],
    pub color_sum: bool,
    pub clamp_fragment_color: GLenum,
    pub provoking_first: bool,
    pub point_smooth: bool,
    pub line_smooth: bool,
    pub polygon_smooth: bool,
    pub line_stipple: bool,
    pub polygon_stipple: bool,
    pub polygon_offset_fill: bool,
    pub stencil_test: bool,
    pub stencil_func: GLenum,
    pub stencil_ref: GLint,
    pub stencil_value_mask: GLuint,
    pub stencil_fail: GLenum,
    pub stencil_depth_fail: GLenum,
    pub stencil_depth_pass: GLenum,
    pub stencil_write_mask: GLuint,
    pub fog: bool,
    pub texture_2d: bool,
    pub texture_1d: bool,
    pub multisample: bool,
    pub phong_hint: GLenum,
    /// Perspective correction, point/line/polygon smooth, fog, generate mipmap, texture
    /// compression.
    pub hints: [GLenum; 7],
}

impl Default for RasterControl {
    fn default() -> Self {
        RasterControl {
            viewport: [0; 4],
            depth_range: [0.0, 1.0],
            depth_test: false,
            depth_func: GL_LESS,
            depth_mask: true,
            clear_color: Vec4::ZERO,
            clear_depth: 1.0,
            clear_stencil: 0,
            color_mask: [true; 4],
            cull_face: false,
            cull_face_mode: GL_BACK,
            front_face: GL_CCW,
            point_size: 1.0,
            line_width: 1.0,
            scissor_test: false,
            scissor: [0; 4],
            blend: false,
            blend_src: GL_ONE,
            blend_dst: GL_ZERO,
            blend_src_alpha: GL_ONE,
            blend_dst_alpha: GL_ZERO,
            blend_equation: [GL_FUNC_ADD; 2],
            blend_color: Vec4::ZERO,
            color_logic_op: false,
            index_logic_op: false,
            logic_op: GL_COPY,
            clip_eye: [[0.0; 4]; 8],
            clip_space: [[0.0; 4]; 8],
            clip_enabled: 0,
            clip_projection_stale: false,
            polygon_offset_factor: 0.0,
            polygon_offset_units: 0.0,
            polygon_offset_line: false,
            polygon_offset_point: false,
            line_stipple_factor: 1,
            line_stipple_pattern: 0xFFFF,
            polygon_stipple_pattern: [0xFF; 128],
            point_size_min: 0.0,
            point_size_max: 255.0,
            point_fade_threshold: 1.0,
            point_distance_attenuation: [1.0, 0.0, 0.0],
            point_sprite_coord_origin: 0x8CA2,
            alpha_test: false,
            alpha_func: GL_ALWAYS,
            alpha_ref: 0.0,
            dither: true,
            polygon_mode: [GL_FILL, GL_FILL],
            color_sum: false,
            clamp_fragment_color: GL_FIXED_ONLY,
            provoking_first: false,
            point_smooth: false,
            line_smooth: false,
            polygon_smooth: false,
            line_stipple: false,
            polygon_stipple: false,
            polygon_offset_fill: false,
            stencil_test: false,
            stencil_func: GL_ALWAYS,
            stencil_ref: 0,
            stencil_value_mask: 0xff,
            stencil_fail: GL_KEEP,
            stencil_depth_fail: GL_KEEP,
            stencil_depth_pass: GL_KEEP,
            stencil_write_mask: 0xff,
            fog: false,
            texture_2d: false,
            texture_1d: false,
            multisample: true,
            phong_hint: GL_DONT_CARE,
            hints: [GL_DONT_CARE; 7],
        }
    }
}
