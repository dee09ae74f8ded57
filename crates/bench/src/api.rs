//! The GL subset the scenes use, as one trait with two implementations: a dlopen'ed OSMesa
//! (crate::ffi, for Mesa and fixedgl's drop-in) and fixedgl's Rust API (`gl::Context`).
//! Scenes are generic over it, so each implementation runs the same calls with the same values.

use gl::{GLbitfield, GLenum, GLint, GLsizei};
use std::sync::Arc;

/// A u32 index list, also kept as native-endian bytes for the Rust API's draw_elements.
pub struct Indices {
    pub u32: Vec<u32>,
    pub bytes: Vec<u8>,
}

impl Indices {
    pub fn new(u32: Vec<u32>) -> Indices {
        let bytes = u32.iter().flat_map(|i| i.to_ne_bytes()).collect();
        Indices { u32, bytes }
    }
}

/// The calls a scene makes (GL names, see docs/api-conventions.md).
pub trait Gl {
    fn enable(&mut self, cap: GLenum);
    fn enable_client_state(&mut self, array: GLenum);
    fn matrix_mode(&mut self, mode: GLenum);
    fn load_identity(&mut self);
    fn push_matrix(&mut self);
    fn pop_matrix(&mut self);
    fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64);
    fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64);
    fn translate_f(&mut self, x: f32, y: f32, z: f32);
    fn rotate_f(&mut self, a: f32, x: f32, y: f32, z: f32);
    fn light_fv(&mut self, light: GLenum, pname: GLenum, v: &[f32; 4]);
    fn light_f(&mut self, light: GLenum, pname: GLenum, v: f32);
    fn light_model_i(&mut self, pname: GLenum, v: GLint);
    fn material_fv(&mut self, face: GLenum, pname: GLenum, v: &[f32; 4]);
    fn material_f(&mut self, face: GLenum, pname: GLenum, v: f32);
    fn shade_model(&mut self, mode: GLenum);
    fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32);
    fn clear(&mut self, mask: GLbitfield);
    fn begin(&mut self, mode: GLenum);
    fn end(&mut self);
    fn normal_3f(&mut self, x: f32, y: f32, z: f32);
    fn vertex_3f(&mut self, x: f32, y: f32, z: f32);
    /// glVertexPointer(size, GL_FLOAT, 0, data).
    fn vertex_pointer_f32(&mut self, size: GLint, data: Arc<[f32]>);
    /// glNormalPointer(GL_FLOAT, 0, data).
    fn normal_pointer_f32(&mut self, data: Arc<[f32]>);
    /// glDrawElements(mode, n, GL_UNSIGNED_INT, indices).
    fn draw_elements_u32(&mut self, mode: GLenum, idx: &Indices);
    fn finish(&mut self);
    /// glGenTextures(1) + glBindTexture(GL_TEXTURE_2D).
    fn new_texture_2d(&mut self);
    /// glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba).
    fn tex_image_2d_rgba8(&mut self, w: usize, h: usize, rgba: &[u8]);
    fn tex_parameter_i(&mut self, target: GLenum, pname: GLenum, v: GLint);
    /// glTexEnvi(GL_TEXTURE_ENV, pname, v).
    fn tex_env_i(&mut self, pname: GLenum, v: GLint);
    fn active_texture(&mut self, unit: GLenum);
    fn tex_coord_2f(&mut self, s: f32, t: f32);
    fn multi_tex_coord_2f(&mut self, unit: GLenum, s: f32, t: f32);
    fn fog_i(&mut self, pname: GLenum, v: GLint);
    fn fog_f(&mut self, pname: GLenum, v: f32);
    fn fog_fv(&mut self, pname: GLenum, v: &[f32; 4]);
    /// glGenBuffers(1) + glBindBuffer(target), then glBufferData(target, bytes, GL_STATIC_DRAW).
    fn new_buffer(&mut self, target: GLenum, bytes: &[u8]);
    /// glVertexPointer(size, GL_FLOAT, 0, offset) into the bound GL_ARRAY_BUFFER.
    fn vertex_pointer_offset(&mut self, size: GLint, offset: usize);
    /// glNormalPointer(GL_FLOAT, 0, offset) into the bound GL_ARRAY_BUFFER.
    fn normal_pointer_offset(&mut self, offset: usize);
    /// glDrawElements(mode, count, GL_UNSIGNED_INT, offset) from the bound element buffer.
    fn draw_elements_buffer(&mut self, mode: GLenum, count: usize, offset: usize);
    /// glReadPixels of the whole w×h framebuffer as RGBA8, bottom row first.
    fn read_rgba(&mut self, w: usize, h: usize) -> Vec<u8>;
    /// glGetError.
    fn error(&mut self) -> GLenum;
}

impl Gl for gl::Context {
    fn enable(&mut self, cap: GLenum) {
        gl::Context::enable(self, cap)
    }
    fn enable_client_state(&mut self, array: GLenum) {
        gl::Context::enable_client_state(self, array)
    }
    fn matrix_mode(&mut self, mode: GLenum) {
        gl::Context::matrix_mode(self, mode)
    }
    fn load_identity(&mut self) {
        gl::Context::load_identity(self)
    }
    fn push_matrix(&mut self) {
        gl::Context::push_matrix(self)
    }
    fn pop_matrix(&mut self) {
        gl::Context::pop_matrix(self)
    }
    fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        gl::Context::frustum(self, l, r, b, t, n, f)
    }
    fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        gl::Context::ortho(self, l, r, b, t, n, f)
    }
    fn translate_f(&mut self, x: f32, y: f32, z: f32) {
        gl::Context::translate_f(self, x, y, z)
    }
    fn rotate_f(&mut self, a: f32, x: f32, y: f32, z: f32) {
        gl::Context::rotate_f(self, a, x, y, z)
    }
    fn light_fv(&mut self, light: GLenum, pname: GLenum, v: &[f32; 4]) {
        gl::Context::light_fv(self, light, pname, v)
    }
    fn light_f(&mut self, light: GLenum, pname: GLenum, v: f32) {
        gl::Context::light_f(self, light, pname, v)
    }
    fn light_model_i(&mut self, pname: GLenum, v: GLint) {
        gl::Context::light_model_i(self, pname, v)
    }
    fn material_fv(&mut self, face: GLenum, pname: GLenum, v: &[f32; 4]) {
        gl::Context::material_fv(self, face, pname, v)
    }
    fn material_f(&mut self, face: GLenum, pname: GLenum, v: f32) {
        gl::Context::material_f(self, face, pname, v)
    }
    fn shade_model(&mut self, mode: GLenum) {
        gl::Context::shade_model(self, mode)
    }
    fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        gl::Context::clear_color(self, r, g, b, a)
    }
    fn clear(&mut self, mask: GLbitfield) {
        gl::Context::clear(self, mask)
    }
    fn begin(&mut self, mode: GLenum) {
        gl::Context::begin(self, mode)
    }
    fn end(&mut self) {
        gl::Context::end(self)
    }
    #[inline]
    fn normal_3f(&mut self, x: f32, y: f32, z: f32) {
        gl::Context::normal_3f(self, x, y, z)
    }
    #[inline]
    fn vertex_3f(&mut self, x: f32, y: f32, z: f32) {
        gl::Context::vertex_4f(self, x, y, z, 1.0)
    }
    fn vertex_pointer_f32(&mut self, size: GLint, data: Arc<[f32]>) {
        gl::Context::vertex_pointer(
            self,
            size,
            gl::GL_FLOAT,
            0,
            gl::ArraySource::from_f32(&data),
        )
    }
    fn normal_pointer_f32(&mut self, data: Arc<[f32]>) {
        gl::Context::normal_pointer(self, gl::GL_FLOAT, 0, gl::ArraySource::from_f32(&data))
    }
    fn draw_elements_u32(&mut self, mode: GLenum, idx: &Indices) {
        gl::Context::draw_elements(
            self,
            mode,
            idx.u32.len() as GLsizei,
            gl::GL_UNSIGNED_INT,
            &idx.bytes,
        )
    }
    fn finish(&mut self) {
        gl::Context::finish(self)
    }
    fn new_texture_2d(&mut self) {
        let mut t = [0];
        gl::Context::gen_textures(self, 1, &mut t);
        gl::Context::bind_texture(self, gl::GL_TEXTURE_2D, t[0]);
    }
    fn tex_image_2d_rgba8(&mut self, w: usize, h: usize, rgba: &[u8]) {
        gl::Context::tex_image_2d(
            self,
            gl::GL_TEXTURE_2D,
            0,
            gl::GL_RGBA as GLint,
            w as GLsizei,
            h as GLsizei,
            0,
            gl::GL_RGBA,
            gl::GL_UNSIGNED_BYTE,
            Some(rgba),
        )
    }
    fn tex_parameter_i(&mut self, target: GLenum, pname: GLenum, v: GLint) {
        gl::Context::tex_parameter_i(self, target, pname, v)
    }
    fn tex_env_i(&mut self, pname: GLenum, v: GLint) {
        gl::Context::tex_env_i(self, gl::GL_TEXTURE_ENV, pname, v)
    }
    fn active_texture(&mut self, unit: GLenum) {
        gl::Context::active_texture(self, unit)
    }
    #[inline]
    fn tex_coord_2f(&mut self, s: f32, t: f32) {
        gl::Context::tex_coord_4f(self, s, t, 0.0, 1.0)
    }
    #[inline]
    fn multi_tex_coord_2f(&mut self, unit: GLenum, s: f32, t: f32) {
        gl::Context::multi_tex_coord_4f(self, unit, s, t, 0.0, 1.0)
    }
    fn fog_i(&mut self, pname: GLenum, v: GLint) {
        gl::Context::fog_i(self, pname, v)
    }
    fn fog_f(&mut self, pname: GLenum, v: f32) {
        gl::Context::fog_f(self, pname, v)
    }
    fn fog_fv(&mut self, pname: GLenum, v: &[f32; 4]) {
        gl::Context::fog_fv(self, pname, v)
    }
    fn new_buffer(&mut self, target: GLenum, bytes: &[u8]) {
        let mut b = [0];
        gl::Context::gen_buffers(self, 1, &mut b);
        gl::Context::bind_buffer(self, target, b[0]);
        let n = bytes.len() as isize;
        gl::Context::buffer_data(self, target, n, Some(bytes), gl::GL_STATIC_DRAW)
    }
    fn vertex_pointer_offset(&mut self, size: GLint, offset: usize) {
        let src = gl::ArraySource::Client(offset);
        gl::Context::vertex_pointer(self, size, gl::GL_FLOAT, 0, src)
    }
    fn normal_pointer_offset(&mut self, offset: usize) {
        let src = gl::ArraySource::Client(offset);
        gl::Context::normal_pointer(self, gl::GL_FLOAT, 0, src)
    }
    fn draw_elements_buffer(&mut self, mode: GLenum, count: usize, offset: usize) {
        let n = count as GLsizei;
        gl::Context::draw_elements_offset(self, mode, n, gl::GL_UNSIGNED_INT, offset)
    }
    fn read_rgba(&mut self, w: usize, h: usize) -> Vec<u8> {
        let mut out = vec![0u8; w * h * 4];
        gl::Context::pixel_store_i(self, gl::GL_PACK_ALIGNMENT, 1);
        gl::Context::read_pixels(
            self,
            0,
            0,
            w as GLsizei,
            h as GLsizei,
            gl::GL_RGBA,
            gl::GL_UNSIGNED_BYTE,
            &mut out,
        );
        out
    }
    fn error(&mut self) -> GLenum {
        gl::Context::get_error(self)
    }
}
