//! glBegin/glEnd and the immediate-mode vertex attributes (GL 2.1 §2.6–2.7).
//!
//! The typed variants (glVertex3f, glColor4ubv, glNormal3b, …) are generated from one table
//! per family by the macros below; each converts its arguments and calls one core method.

use glam::{Vec3, Vec4};

use crate::api::list::record;
use crate::assembly::{valid_mode, DrawPath, Primitive, Verts};
use crate::context::{dirty, Context};
use crate::convert::*;
use crate::enums::*;
use crate::tnl::VertexAttribs;
use crate::types::*;

impl Context {
    /// glBegin (§2.6.1).
    pub fn begin(&mut self, mode: GLenum) {
        record!(self, move |c: &mut Context| c.begin(mode));
        if !valid_mode(mode) {
            return self.set_error(GL_INVALID_ENUM);
        }
        // Not `inside_begin_end_else_flush`: glBegin does not flush, so that consecutive blocks can merge.
        if self.primitive.is_some() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        self.flush_current();
        let wide = self.wide_vertices();
        self.wide_program = None;
        self.primitive = Some(Primitive {
            mode,
            vertices: Verts::new(Vec::new(), wide),
            edge_flags: std::mem::take(&mut self.scratch.edge_flags),
            attribs: std::mem::take(&mut self.scratch.attribs),
            // Strips, fans and polygons are lit in batches at glEnd or later (the
            // independent primitives merge processed vertices: mesa-behaviour.md §4.1).
            defer: matches!(
                mode,
                GL_TRIANGLE_STRIP | GL_TRIANGLE_FAN | GL_QUAD_STRIP | GL_POLYGON
            ) && !self.in_list_execution()
                && !wide,
        });
    }

    /// glEnd: assembles and rasterizes the primitive.
    pub fn end(&mut self) {
        record!(self, move |c: &mut Context| c.end());
        if self.primitive.is_none() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if self.in_list_execution() {
            self.settle_vertices();
        }
        let Some(mut p) = self.primitive.take() else {
            return self.set_error(GL_INVALID_OPERATION);
        };
        if self.render.edge_flag_sticky && self.render.mode != GL_RENDER {
            // Mesa's feedback and selection draws lose the edge flags once glEdgeFlag was
            // given inside glBegin/glEnd: every edge of this and each later primitive is
            // hidden until the vertices are flushed (vbo's grown vertex layout lasts until
            // then; docs/mesa-findings.md "Pixel path" §10).
            p.edge_flags.iter_mut().for_each(|f| *f = false);
        }
        if p.defer {
            self.flush_pending_draw();
            let v = crate::assembly::DrawVertices::Deferred(p.attribs);
            self.draw_batch_elements(p.mode, v, None, &p.edge_flags, DrawPath::Sequential);
            let mut flags = p.edge_flags;
            flags.clear();
            self.scratch.edge_flags = flags;
            return;
        }
        if self.in_list_execution() {
            // Mesa draws compiled lists through its indexed path (mesa-behaviour.md §4.1).
            self.flush_pending_draw();
            return self.draw_batch(p.mode, p.vertices, &p.edge_flags, DrawPath::Indexed);
        }
        // Independent primitives of consecutive blocks merge into one draw until the next
        // flush (Mesa's vbo_merge_draws).
        let mergeable = matches!(p.mode, GL_POINTS | GL_LINES | GL_TRIANGLES | GL_QUADS);
        match &mut self.pending_draw {
            Some(q)
                if mergeable
                    && q.mode == p.mode
                    && q.vertices.is_wide() == p.vertices.is_wide() =>
            {
                q.vertices.append(p.vertices);
                q.edge_flags.extend(p.edge_flags);
            }
            _ => {
                self.flush_pending_draw();
                if mergeable {
                    self.pending_draw = Some(p);
                } else {
                    self.draw_batch(p.mode, p.vertices, &p.edge_flags, DrawPath::Sequential);
                }
            }
        }
    }

    /// Issues a vertex with the current attributes (glVertex4f's core).
    #[inline]
    pub(crate) fn emit_vertex(&mut self, position: Vec4) {
        if self.primitive.is_none() {
            // Outside Begin/End a vertex has no effect (§2.6.3, "undefined"; Mesa ignores it).
            return;
        }
        let flag = self.current.edge_flag;
        if let Some(p) = self.primitive.as_mut().filter(|p| p.defer) {
            // Room first, so that the attributes are written in place (built on the stack
            // and copied, their 32-byte reads wait for the narrower stores: a forwarding stall).
            p.attribs.reserve(1);
            p.attribs
                .push(VertexAttribs::current(&self.current, position));
            if crate::assembly::takes_edge_flags(p.mode) {
                p.edge_flags.push(flag);
            }
            return;
        }
        let a = VertexAttribs::current(&self.current, position);
        let wide = self
            .primitive
            .as_ref()
            .is_some_and(|p| p.vertices.is_wide());
        let (narrow, wide) = if wide {
            (None, Some(self.process_vertex_wide(&a)))
        } else {
            (Some(self.process_vertex(&a)), None)
        };
        if let Some(p) = self.primitive.as_mut() {
            match &mut p.vertices {
                Verts::Narrow(v) => v.extend(narrow),
                Verts::Wide(v) => v.extend(wide),
            }
            if crate::assembly::takes_edge_flags(p.mode) {
                p.edge_flags.push(flag);
            }
        }
    }

    /// Sets the current colour; with colour material on, a changed colour updates the tracked
    /// material attributes (§2.14.3; Mesa only when the value changed, mesa-behaviour.md §1.4.6).
    pub(crate) fn set_current_color(&mut self, c: Vec4) {
        let changed = self.current.color != c;
        self.current.color = c;
        if changed && self.lighting.color_material {
            self.settle_vertices();
            let (faces, attrs) = self.lighting.color_material_bits();
            crate::state::set_material(&mut self.lighting.material, faces, attrs, c);
            if self.primitive.is_none() {
                self.pending_color_material = Some((faces, attrs, c));
            }
            self.dirty |= dirty::LIGHTING;
        }
    }

    /// glVertex4f; the other glVertex forms convert to it.
    #[inline]
    pub fn vertex_4f(&mut self, x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
        record!(self, move |c: &mut Context| c.vertex_4f(x, y, z, w));
        self.emit_vertex(Vec4::new(x, y, z, w));
    }

    /// glNormal3f; the other glNormal forms convert to it. Stored unnormalized.
    #[inline]
    pub fn normal_3f(&mut self, x: GLfloat, y: GLfloat, z: GLfloat) {
        record!(self, move |c: &mut Context| c.normal_3f(x, y, z));
        self.current.normal = Vec3::new(x, y, z);
    }

    /// glColor4f; the other glColor forms convert to it.
    #[inline]
    pub fn color_4f(&mut self, r: GLfloat, g: GLfloat, b: GLfloat, a: GLfloat) {
        record!(self, move |c: &mut Context| c.color_4f(r, g, b, a));
        self.set_current_color(Vec4::new(r, g, b, a));
    }

    /// glSecondaryColor3f (GL 1.4); alpha stays 1... the secondary alpha plays no part.
    pub fn secondary_color_3f(&mut self, r: GLfloat, g: GLfloat, b: GLfloat) {
        record!(self, move |c: &mut Context| c.secondary_color_3f(r, g, b));
        self.current.secondary_color = Vec4::new(r, g, b, 1.0);
    }

    /// glTexCoord4f: unit 0's current texture coordinates.
    pub fn tex_coord_4f(&mut self, s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) {
        record!(self, move |c: &mut Context| c.tex_coord_4f(s, t, r, q));
        self.current.tex_coord[0] = Vec4::new(s, t, r, q);
    }

    /// glFogCoordf (GL 1.4): the current fog coordinate (GL_FOG_COORD_SRC = GL_FOG_COORD).
    pub fn fog_coord_f(&mut self, c: GLfloat) {
        record!(self, move |ctx: &mut Context| ctx.fog_coord_f(c));
        self.current.fog_coord = c;
    }

    /// glEdgeFlag: stored for glGet; polygon modes other than GL_FILL are not implemented.
    pub fn edge_flag(&mut self, flag: GLboolean) {
        record!(self, move |c: &mut Context| c.edge_flag(flag));
        self.current.edge_flag = flag != 0;
        if self.primitive.is_some() {
            self.render.edge_flag_sticky = true;
        }
    }
}

/// Generates `name(args)` and `namev(&[T; N])` methods converting each component with `conv`
/// and calling `target` with the missing components filled from `fill`.
macro_rules! attrib_family {
    ($target:ident; $( $name:ident, $namev:ident, $t:ty, $conv:expr, [$($a:ident),+], [$($fill:expr),*] );+ $(;)?) => {
        impl Context {
            $(
                #[doc = concat!("The GL entry point `", stringify!($name), "` (converts to `", stringify!($target), "`).")]
                #[allow(clippy::redundant_closure_call)]
                #[inline]
                pub fn $name(&mut self, $($a: $t),+) {
                    self.$target($($conv($a)),+ $(, $fill)*);
                }
                #[doc = concat!("The vector form of `", stringify!($name), "`.")]
                #[inline]
                pub fn $namev(&mut self, v: &[$t; attrib_family!(@count $($a)+)]) {
                    let [$($a),+] = *v;
                    self.$name($($a),+);
                }
            )+
        }
    };
    (@count $($a:ident)+) => { <[()]>::len(&[$(attrib_family!(@unit $a)),+]) };
    (@unit $a:ident) => { () };
}

/// Generates vector forms that call `target` with the components unchanged.
macro_rules! vector_only {
    ($( $target:ident, $namev:ident, $t:ty, [$($a:ident),+] );+ $(;)?) => {
        impl Context {
            $(
                #[doc = concat!("The vector form of `", stringify!($target), "`.")]
                #[inline]
                pub fn $namev(&mut self, v: &[$t; attrib_family!(@count $($a)+)]) {
                    let [$($a),+] = *v;
                    self.$target($($a),+);
                }
            )+
        }
    };
}

fn f(v: f32) -> f32 {
    v
}
fn d(v: f64) -> f32 {
    v as f32
}
fn i(v: i32) -> f32 {
    v as f32
}
fn s(v: i16) -> f32 {
    v as f32
}

attrib_family! { vertex_4f;
    vertex_2f, vertex_2fv, GLfloat, f, [x, y], [0.0, 1.0];
    vertex_3f, vertex_3fv, GLfloat, f, [x, y, z], [1.0];
    vertex_2d, vertex_2dv, GLdouble, d, [x, y], [0.0, 1.0];
    vertex_3d, vertex_3dv, GLdouble, d, [x, y, z], [1.0];
    vertex_4d, vertex_4dv, GLdouble, d, [x, y, z, w], [];
    vertex_2i, vertex_2iv, GLint, i, [x, y], [0.0, 1.0];
    vertex_3i, vertex_3iv, GLint, i, [x, y, z], [1.0];
    vertex_4i, vertex_4iv, GLint, i, [x, y, z, w], [];
    vertex_2s, vertex_2sv, GLshort, s, [x, y], [0.0, 1.0];
    vertex_3s, vertex_3sv, GLshort, s, [x, y, z], [1.0];
    vertex_4s, vertex_4sv, GLshort, s, [x, y, z, w], [];
}

attrib_family! { normal_3f;
    normal_3d, normal_3dv, GLdouble, d, [x, y, z], [];
    normal_3b, normal_3bv, GLbyte, byte_to_float, [x, y, z], [];
    normal_3s, normal_3sv, GLshort, short_to_float, [x, y, z], [];
    normal_3i, normal_3iv, GLint, int_to_float, [x, y, z], [];
}

attrib_family! { color_4f;
    color_3f, color_3fv, GLfloat, f, [r, g, b], [1.0];
    color_3d, color_3dv, GLdouble, d, [r, g, b], [1.0];
    color_4d, color_4dv, GLdouble, d, [r, g, b, a], [];
    color_3b, color_3bv, GLbyte, byte_to_float, [r, g, b], [1.0];
    color_4b, color_4bv, GLbyte, byte_to_float, [r, g, b, a], [];
    color_3ub, color_3ubv, GLubyte, ubyte_to_float, [r, g, b], [1.0];
    color_4ub, color_4ubv, GLubyte, ubyte_to_float, [r, g, b, a], [];
    color_3s, color_3sv, GLshort, short_to_float, [r, g, b], [1.0];
    color_4s, color_4sv, GLshort, short_to_float, [r, g, b, a], [];
    color_3us, color_3usv, GLushort, ushort_to_float, [r, g, b], [1.0];
    color_4us, color_4usv, GLushort, ushort_to_float, [r, g, b, a], [];
    color_3i, color_3iv, GLint, int_to_float, [r, g, b], [1.0];
    color_4i, color_4iv, GLint, int_to_float, [r, g, b, a], [];
    color_3ui, color_3uiv, GLuint, uint_to_float, [r, g, b], [1.0];
    color_4ui, color_4uiv, GLuint, uint_to_float, [r, g, b, a], [];
}

attrib_family! { secondary_color_3f;
    secondary_color_3d, secondary_color_3dv, GLdouble, d, [r, g, b], [];
    secondary_color_3b, secondary_color_3bv, GLbyte, byte_to_float, [r, g, b], [];
    secondary_color_3ub, secondary_color_3ubv, GLubyte, ubyte_to_float, [r, g, b], [];
    secondary_color_3s, secondary_color_3sv, GLshort, short_to_float, [r, g, b], [];
    secondary_color_3us, secondary_color_3usv, GLushort, ushort_to_float, [r, g, b], [];
    secondary_color_3i, secondary_color_3iv, GLint, int_to_float, [r, g, b], [];
    secondary_color_3ui, secondary_color_3uiv, GLuint, uint_to_float, [r, g, b], [];
}

attrib_family! { tex_coord_4f;
    tex_coord_1f, tex_coord_1fv, GLfloat, f, [s0], [0.0, 0.0, 1.0];
    tex_coord_2f, tex_coord_2fv, GLfloat, f, [s0, t0], [0.0, 1.0];
    tex_coord_3f, tex_coord_3fv, GLfloat, f, [s0, t0, r0], [1.0];
    tex_coord_1d, tex_coord_1dv, GLdouble, d, [s0], [0.0, 0.0, 1.0];
    tex_coord_2d, tex_coord_2dv, GLdouble, d, [s0, t0], [0.0, 1.0];
    tex_coord_3d, tex_coord_3dv, GLdouble, d, [s0, t0, r0], [1.0];
    tex_coord_4d, tex_coord_4dv, GLdouble, d, [s0, t0, r0, q0], [];
    tex_coord_1i, tex_coord_1iv, GLint, i, [s0], [0.0, 0.0, 1.0];
    tex_coord_2i, tex_coord_2iv, GLint, i, [s0, t0], [0.0, 1.0];
    tex_coord_3i, tex_coord_3iv, GLint, i, [s0, t0, r0], [1.0];
    tex_coord_4i, tex_coord_4iv, GLint, i, [s0, t0, r0, q0], [];
    tex_coord_1s, tex_coord_1sv, GLshort, s, [s0], [0.0, 0.0, 1.0];
    tex_coord_2s, tex_coord_2sv, GLshort, s, [s0, t0], [0.0, 1.0];
    tex_coord_3s, tex_coord_3sv, GLshort, s, [s0, t0, r0], [1.0];
    tex_coord_4s, tex_coord_4sv, GLshort, s, [s0, t0, r0, q0], [];
}

attrib_family! { fog_coord_f;
    fog_coord_d, fog_coord_dv, GLdouble, d, [c], [];
}

vector_only! {
    fog_coord_f, fog_coord_fv, GLfloat, [c];
    vertex_4f, vertex_4fv, GLfloat, [x, y, z, w];
    normal_3f, normal_3fv, GLfloat, [x, y, z];
    color_4f, color_4fv, GLfloat, [r, g, b, a];
    secondary_color_3f, secondary_color_3fv, GLfloat, [r, g, b];
    tex_coord_4f, tex_coord_4fv, GLfloat, [s0, t0, r0, q0];
}

impl Context {
    /// glRectf (§2.10): the corners (x1,y1), (x2,y1), (x2,y2), (x1,y2) at z = 0. The spec
    /// says GL_POLYGON; Mesa issues GL_QUADS (as the C ABI's glRect does), which decides the
    /// split. Inside Begin/End: GL_INVALID_OPERATION.
    pub fn rect_f(&mut self, x1: GLfloat, y1: GLfloat, x2: GLfloat, y2: GLfloat) {
        if self.primitive.is_some() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        self.begin(GL_QUADS);
        self.vertex_2f(x1, y1);
        self.vertex_2f(x2, y1);
        self.vertex_2f(x2, y2);
        self.vertex_2f(x1, y2);
        self.end();
    }
    /// glRectd.
    pub fn rect_d(&mut self, x1: GLdouble, y1: GLdouble, x2: GLdouble, y2: GLdouble) {
        self.rect_f(x1 as f32, y1 as f32, x2 as f32, y2 as f32);
    }
    /// glRecti.
    pub fn rect_i(&mut self, x1: GLint, y1: GLint, x2: GLint, y2: GLint) {
        self.rect_f(x1 as f32, y1 as f32, x2 as f32, y2 as f32);
    }
    /// glRects.
    pub fn rect_s(&mut self, x1: GLshort, y1: GLshort, x2: GLshort, y2: GLshort) {
        self.rect_f(x1 as f32, y1 as f32, x2 as f32, y2 as f32);
    }
    /// glRectfv.
    pub fn rect_fv(&mut self, v1: &[GLfloat; 2], v2: &[GLfloat; 2]) {
        self.rect_f(v1[0], v1[1], v2[0], v2[1]);
    }
}
