//! The C scalar types of the GL API (OpenGL 2.1 spec, table 2.2), as Rust aliases.
#![allow(non_camel_case_types, missing_docs)]

pub type GLenum = u32;
pub type GLboolean = u8;
pub type GLbitfield = u32;
pub type GLbyte = i8;
pub type GLshort = i16;
pub type GLint = i32;
pub type GLsizei = i32;
pub type GLubyte = u8;
pub type GLushort = u16;
pub type GLuint = u32;
pub type GLfloat = f32;
pub type GLclampf = f32;
pub type GLdouble = f64;
pub type GLclampd = f64;
/// GL 1.5's buffer offsets and sizes (pointer-sized, signed).
pub type GLintptr = isize;
pub type GLsizeiptr = isize;
