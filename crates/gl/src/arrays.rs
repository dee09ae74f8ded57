//! Vertex arrays (GL 2.1 §2.8): client-state enables, the array pointers, and glArrayElement /
//! glDrawArrays / glDrawElements.
//!
//! The safe Rust API copies array data into the context ([`ArraySource::owned`]); the C ABI
//! records the caller's pointer ([`ArraySource::Client`]) and hands the memory in at draw time
//! through [`ClientMemory`].

use std::sync::Arc;

use glam::{Vec3, Vec4};

use crate::assembly::{valid_mode, DrawPath};
use crate::context::Context;
use crate::convert;
use crate::enums::*;
use crate::tnl::VertexAttribs;
use crate::types::*;

/// Where an array's data lives.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum ArraySource {
    /// No pointer set (GL's NULL).
    #[default]
    None,
    /// Bytes owned by the context.
    Owned(Arc<[u8]>),
    /// A caller-owned address (the C ABI's pointer, kept for glGetPointerv); its bytes are
    /// passed in at draw time. Given to gl*Pointer while a buffer is bound to
    /// GL_ARRAY_BUFFER, it is an offset into that buffer and becomes [`ArraySource::Buffer`].
    Client(usize),
    /// Bytes of a buffer object from `offset` on (GL 1.5 §2.9.1), read at each draw.
    Buffer {
        bound: crate::buffer::Bound,
        offset: usize,
    },
}

impl ArraySource {
    /// Copies `bytes` into the context.
    pub fn owned(bytes: &[u8]) -> Self {
        ArraySource::Owned(bytes.into())
    }
    /// Copies native-endian f32 values into the context.
    pub fn from_f32(v: &[f32]) -> Self {
        let bytes: Vec<u8> = v.iter().flat_map(|f| f.to_ne_bytes()).collect();
        ArraySource::Owned(bytes.into())
    }
    /// The address glGetPointerv reports.
    pub fn address(&self) -> usize {
        match self {
            ArraySource::Client(a) => *a,
            ArraySource::Buffer { offset, .. } => *offset,
            _ => 0,
        }
    }
}

/// One array's pointer state (table 6.6–6.8).
#[derive(Clone, Debug, PartialEq)]
pub struct ArrayPointer {
    pub enabled: bool,
    pub size: GLint,
    pub ty: GLenum,
    pub stride: GLsizei,
    pub source: ArraySource,
}

impl ArrayPointer {
    fn new(size: GLint) -> Self {
        ArrayPointer {
            enabled: false,
            size,
            ty: GL_FLOAT,
            stride: 0,
            source: ArraySource::None,
        }
    }
    /// Bytes between consecutive elements.
    pub fn effective_stride(&self) -> usize {
        if self.stride > 0 {
            self.stride as usize
        } else {
            self.size as usize * type_size(self.ty)
        }
    }
    /// Bytes needed to read elements 0..=max_index.
    pub fn bytes_needed(&self, max_index: usize) -> usize {
        max_index * self.effective_stride() + self.size as usize * type_size(self.ty)
    }
}

/// The vertex-array client state.
#[derive(Clone, Debug, PartialEq)]
pub struct ClientArrays {
    pub vertex: ArrayPointer,
    pub normal: ArrayPointer,
    pub color: ArrayPointer,
    pub secondary_color: ArrayPointer,
    /// Per texture coordinate unit; glTexCoordPointer and GL_TEXTURE_COORD_ARRAY address the
    /// one `client_active_texture` selects.
    pub tex_coord: [ArrayPointer; crate::texture::MAX_TEXTURE_COORD_UNITS],
    /// glClientActiveTexture's unit.
    pub client_active_texture: usize,
    pub index: ArrayPointer,
    pub fog_coord: ArrayPointer,
    pub edge_flag: ArrayPointer,
    /// GL_ARRAY_BUFFER's binding (what gl*Pointer calls capture).
    pub array_buffer: Option<crate::buffer::Bound>,
    /// GL_ELEMENT_ARRAY_BUFFER's binding (where glDrawElements reads indices).
    pub element_buffer: Option<crate::buffer::Bound>,
}

impl Default for ClientArrays {
    fn default() -> Self {
        ClientArrays {
            vertex: ArrayPointer::new(4),
            normal: ArrayPointer::new(3),
            color: ArrayPointer::new(4),
            secondary_color: ArrayPointer::new(3),
            tex_coord: std::array::from_fn(|_| ArrayPointer::new(4)),
            client_active_texture: 0,
            index: ArrayPointer::new(1),
            fog_coord: ArrayPointer::new(1),
            edge_flag: ArrayPointer::new(1),
            array_buffer: None,
            element_buffer: None,
        }
    }
}

impl ClientArrays {
    /// The texture-coordinate array of the client-active unit.
    pub fn active_tex_coord(&self) -> &ArrayPointer {
        &self.tex_coord[self.client_active_texture]
    }

    /// Every array pointer.
    pub(crate) fn pointers_mut(&mut self) -> impl Iterator<Item = &mut ArrayPointer> {
        [
            &mut self.vertex,
            &mut self.normal,
            &mut self.color,
            &mut self.secondary_color,
            &mut self.index,
            &mut self.fog_coord,
            &mut self.edge_flag,
        ]
        .into_iter()
        .chain(self.tex_coord.iter_mut())
    }
}

/// Caller memory for [`ArraySource::Client`] arrays: each slice starts at the array's pointer
/// and is at least [`ArrayPointer::bytes_needed`] long for the indices drawn.
#[derive(Clone, Copy, Debug, Default)]
pub struct ClientMemory<'a> {
    pub vertex: Option<&'a [u8]>,
    pub normal: Option<&'a [u8]>,
    pub color: Option<&'a [u8]>,
    pub secondary_color: Option<&'a [u8]>,
    /// Per texture coordinate unit.
    pub tex_coord: [Option<&'a [u8]>; crate::texture::MAX_TEXTURE_COORD_UNITS],
    pub fog_coord: Option<&'a [u8]>,
}

/// Size in bytes of a GL data type.
pub fn type_size(ty: GLenum) -> usize {
    match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT => 2,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT => 4,
        GL_DOUBLE => 8,
        _ => 0,
    }
}

/// Reads component `k` of element `i` as f32; `normalized` applies the colour/normal
/// integer conversions of §2.1.2 (mesa-behaviour.md §3).
fn read_component(bytes: &[u8], p: &ArrayPointer, i: usize, k: usize, normalized: bool) -> f32 {
    let sz = type_size(p.ty);
    let off = i * p.effective_stride() + k * sz;
    let b = &bytes[off..off + sz];
    match p.ty {
        GL_BYTE => {
            let v = b[0] as i8;
            if normalized {
                convert::byte_to_float(v)
            } else {
                v as f32
            }
        }
        GL_UNSIGNED_BYTE => {
            if normalized {
                convert::ubyte_to_float(b[0])
            } else {
                b[0] as f32
            }
        }
        GL_SHORT => {
            let v = i16::from_ne_bytes([b[0], b[1]]);
            if normalized {
                convert::short_to_float(v)
            } else {
                v as f32
            }
        }
        GL_UNSIGNED_SHORT => {
            let v = u16::from_ne_bytes([b[0], b[1]]);
            if normalized {
                convert::ushort_to_float(v)
            } else {
                v as f32
            }
        }
        GL_INT => {
            let v = i32::from_ne_bytes([b[0], b[1], b[2], b[3]]);
            if normalized {
                convert::int_to_float(v)
            } else {
                v as f32
            }
        }
        GL_UNSIGNED_INT => {
            let v = u32::from_ne_bytes([b[0], b[1], b[2], b[3]]);
            if normalized {
                convert::uint_to_float(v)
            } else {
                v as f32
            }
        }
        GL_FLOAT => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
        _ => f64::from_ne_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]) as f32,
    }
}

/// Components `0..n` of element `i` (n ≤ 4) into `out`, as [`read_component`] reads them;
/// GL_FLOAT arrays (the usual case) without the per-component type dispatch.
#[inline]
fn read_components(
    bytes: &[u8],
    p: &ArrayPointer,
    i: usize,
    n: usize,
    normalized: bool,
    out: &mut [f32],
) {
    if p.ty == GL_FLOAT {
        let off = i * p.effective_stride();
        let b = &bytes[off..off + 4 * n];
        for (o, c) in out.iter_mut().zip(b.chunks_exact(4)) {
            *o = f32::from_ne_bytes([c[0], c[1], c[2], c[3]]);
        }
        return;
    }
    for (k, o) in out.iter_mut().enumerate().take(n) {
        *o = read_component(bytes, p, i, k, normalized);
    }
}

/// The resolved bytes of the enabled arrays for one draw.
struct Fetch<'a> {
    vertex: &'a [u8],
    normal: Option<&'a [u8]>,
    color: Option<&'a [u8]>,
    secondary: Option<&'a [u8]>,
    /// Per texture coordinate unit.
    tex: [Option<&'a [u8]>; crate::texture::MAX_TEXTURE_COORD_UNITS],
    fog: Option<&'a [u8]>,
}

impl Fetch<'_> {
    fn any_tex(&self) -> bool {
        self.tex.iter().any(Option::is_some)
    }
}

/// Each unit's texture coordinates of one vertex.
pub(crate) type TexCoords = [Vec4; crate::texture::MAX_TEXTURE_COORD_UNITS];

/// The texture coordinates of element `i`: the enabled arrays' (missing components 0, 0, 1
/// as §2.8 says), the current ones elsewhere; None when an array is too short for it.
fn element_tex(
    a: &ClientArrays,
    current: &TexCoords,
    f: &Fetch<'_>,
    i: usize,
) -> Option<TexCoords> {
    let mut out = *current;
    for (u, b) in f.tex.iter().enumerate() {
        let Some(b) = b else { continue };
        let p = &a.tex_coord[u];
        if p.bytes_needed(i) > b.len() {
            return None;
        }
        let mut v = [0.0, 0.0, 0.0, 1.0];
        let n = p.size as usize;
        read_components(b, p, i, n, false, &mut v[..n]);
        out[u] = Vec4::from_array(v);
    }
    Some(out)
}

fn resolve<'a>(p: &'a ArrayPointer, client: Option<&'a [u8]>) -> Option<&'a [u8]> {
    if !p.enabled {
        return None;
    }
    match &p.source {
        ArraySource::Owned(b) => Some(b),
        // (Context::with_buffer_arrays puts a buffer's bytes into the client memory.)
        ArraySource::Client(_) | ArraySource::Buffer { .. } => client,
        ArraySource::None => None,
    }
}

impl Context {
    /// glEnableClientState / glDisableClientState.
    pub(crate) fn client_state(&mut self, array: GLenum, on: bool) {
        if self.begin_end_nop() {
            return;
        }
        let a = &mut self.arrays;
        let p = match array {
            GL_VERTEX_ARRAY => &mut a.vertex,
            GL_NORMAL_ARRAY => &mut a.normal,
            GL_COLOR_ARRAY => &mut a.color,
            GL_SECONDARY_COLOR_ARRAY => &mut a.secondary_color,
            GL_TEXTURE_COORD_ARRAY => &mut a.tex_coord[a.client_active_texture],
            GL_INDEX_ARRAY => &mut a.index,
            GL_FOG_COORD_ARRAY => &mut a.fog_coord,
            GL_EDGE_FLAG_ARRAY => &mut a.edge_flag,
            _ => return self.set_error(GL_INVALID_ENUM),
        };
        p.enabled = on;
    }

    /// glEnableClientState.
    pub fn enable_client_state(&mut self, array: GLenum) {
        self.client_state(array, true)
    }

    /// glDisableClientState.
    pub fn disable_client_state(&mut self, array: GLenum) {
        self.client_state(array, false)
    }

    /// glVertexPointer (§2.8: size 2..4; SHORT, INT, FLOAT, DOUBLE).
    pub fn vertex_pointer(&mut self, size: GLint, ty: GLenum, stride: GLsizei, src: ArraySource) {
        if self.begin_end_nop() {
            return;
        }
        let ty_ok = matches!(ty, GL_SHORT | GL_INT | GL_FLOAT | GL_DOUBLE);
        if !self.pointer_checks(stride, ty_ok, (2..=4).contains(&size)) {
            return;
        }
        self.arrays.vertex = ArrayPointer {
            enabled: self.arrays.vertex.enabled,
            size,
            ty,
            stride,
            source: self.array_source(src),
        };
    }

    /// glNormalPointer (BYTE, SHORT, INT, FLOAT, DOUBLE).
    pub fn normal_pointer(&mut self, ty: GLenum, stride: GLsizei, src: ArraySource) {
        if self.begin_end_nop() {
            return;
        }
        let ty_ok = matches!(ty, GL_BYTE | GL_SHORT | GL_INT | GL_FLOAT | GL_DOUBLE);
        if !self.pointer_checks(stride, ty_ok, true) {
            return;
        }
        self.arrays.normal = ArrayPointer {
            enabled: self.arrays.normal.enabled,
            size: 3,
            ty,
            stride,
            source: self.array_source(src),
        };
    }

    /// glColorPointer (size 3 or 4; all integer types, FLOAT, DOUBLE).
    pub fn color_pointer(&mut self, size: GLint, ty: GLenum, stride: GLsizei, src: ArraySource) {
        if self.begin_end_nop() {
            return;
        }
        if !self.pointer_checks(stride, type_size(ty) != 0, (3..=4).contains(&size)) {
            return;
        }
        self.arrays.color = ArrayPointer {
            enabled: self.arrays.color.enabled,
            size,
            ty,
            stride,
            source: self.array_source(src),
        };
    }

    /// glSecondaryColorPointer (size 3 or 4, as Mesa's compatibility context accepts; the
    /// fourth component is not used).
    pub fn secondary_color_pointer(
        &mut self,
        size: GLint,
        ty: GLenum,
        stride: GLsizei,
        src: ArraySource,
    ) {
        if self.begin_end_nop() {
            return;
        }
        if !self.pointer_checks(stride, type_size(ty) != 0, (3..=4).contains(&size)) {
            return;
        }
        self.arrays.secondary_color = ArrayPointer {
            enabled: self.arrays.secondary_color.enabled,
            size,
            ty,
            stride,
            source: self.array_source(src),
        };
    }

    /// The checks of a gl*Pointer call in Mesa's order (varray.c update_array): a negative
    /// stride records GL_INVALID_VALUE and the pointer is still set, unless the type
    /// (GL_INVALID_ENUM) or then the size (GL_INVALID_VALUE) is wrong; the first error is
    /// the one kept. Whether to set the pointer.
    fn pointer_checks(&mut self, stride: GLsizei, ty_ok: bool, size_ok: bool) -> bool {
        if stride < 0 {
            self.set_error(GL_INVALID_VALUE);
        }
        if !ty_ok {
            self.set_error(GL_INVALID_ENUM);
            return false;
        }
        if !size_ok {
            self.set_error(GL_INVALID_VALUE);
            return false;
        }
        true
    }

    /// glFogCoordPointer (GL 1.4): GL_FLOAT or GL_DOUBLE (GL_HALF_FLOAT, which Mesa also takes,
    /// is GL_INVALID_ENUM here), checked as [`Context::pointer_checks`] says.
    pub fn fog_coord_pointer(&mut self, ty: GLenum, stride: GLsizei, src: ArraySource) {
        if self.begin_end_nop() {
            return;
        }
        if !self.pointer_checks(stride, matches!(ty, GL_FLOAT | GL_DOUBLE), true) {
            return;
        }
        self.arrays.fog_coord = ArrayPointer {
            enabled: self.arrays.fog_coord.enabled,
            size: 1,
            ty,
            stride,
            source: self.array_source(src),
        };
    }

    fn fetch<'a>(&'a self, mem: &ClientMemory<'a>) -> Option<Fetch<'a>> {
        let a = &self.arrays;
        Some(Fetch {
            vertex: resolve(&a.vertex, mem.vertex)?,
            normal: resolve(&a.normal, mem.normal),
            color: resolve(&a.color, mem.color),
            secondary: resolve(&a.secondary_color, mem.secondary_color),
            tex: std::array::from_fn(|u| resolve(&a.tex_coord[u], mem.tex_coord[u])),
            fog: resolve(&a.fog_coord, mem.fog_coord),
        })
    }

    /// The attributes of element `i`; None when an array is too short for it.
    fn element_attribs(&self, f: &Fetch<'_>, i: usize) -> Option<VertexAttribs> {
        element_attribs(&self.arrays, &self.current, f, i)
    }
}

/// The attributes of element `i` of the enabled arrays (`current` for the others); None when
/// an array is too short for it.
fn element_attribs(
    a: &ClientArrays,
    current: &crate::state::Current,
    f: &Fetch<'_>,
    i: usize,
) -> Option<VertexAttribs> {
    let fits = |p: &ArrayPointer, b: Option<&[u8]>| b.is_none_or(|b| p.bytes_needed(i) <= b.len());
    let all = fits(&a.vertex, Some(f.vertex))
        && fits(&a.normal, f.normal)
        && fits(&a.color, f.color)
        && fits(&a.secondary_color, f.secondary)
        && fits(&a.fog_coord, f.fog);
    all.then(|| element_attribs_in_bounds(a, current, f, i))
}

/// [`element_attribs`] for an element every array holds (the caller has checked, e.g. a
/// larger element: [`ArrayPointer::bytes_needed`] grows with the index).
#[inline(always)]
fn element_attribs_in_bounds(
    a: &ClientArrays,
    current: &crate::state::Current,
    f: &Fetch<'_>,
    i: usize,
) -> VertexAttribs {
    let mut pos = [0.0, 0.0, 0.0, 1.0];
    let n = a.vertex.size as usize;
    read_components(f.vertex, &a.vertex, i, n, false, &mut pos[..n]);
    let mut attrs = VertexAttribs::current(current, Vec4::from_array(pos));
    if let Some(b) = f.normal {
        let mut n = [0.0; 3];
        read_components(b, &a.normal, i, 3, true, &mut n);
        attrs.normal = Vec3::from_array(n);
    }
    if let Some(b) = f.color {
        let mut c = Vec4::ONE;
        for k in 0..a.color.size as usize {
            c[k] = read_component(b, &a.color, i, k, true);
        }
        attrs.color = c;
        attrs.color_varies = true;
    }
    if let Some(b) = f.secondary {
        // (w holds the fog coordinate.)
        let mut c = attrs.secondary;
        for k in 0..3 {
            c[k] = read_component(b, &a.secondary_color, i, k, true);
        }
        attrs.secondary = c;
    }
    if let Some(b) = f.fog {
        attrs.secondary.w = read_component(b, &a.fog_coord, i, 0, false);
    }
    attrs
}

/// [`element_attribs_in_bounds`] for the common layout, checked once per draw: float vertex
/// and normal arrays, no colour arrays. The same reads without the per-element type, size and
/// array dispatch.
struct FloatFetch<'a> {
    vertex: &'a [u8],
    stride: usize,
    size: usize,
    normal: Option<(&'a [u8], usize)>,
    current: &'a crate::state::Current,
}

impl<'a> FloatFetch<'a> {
    fn new(a: &ClientArrays, current: &'a crate::state::Current, f: &Fetch<'a>) -> Option<Self> {
        let plain = a.vertex.ty == GL_FLOAT
            && (2..=4).contains(&a.vertex.size)
            && (f.normal.is_none() || a.normal.ty == GL_FLOAT)
            && f.color.is_none()
            && f.secondary.is_none()
            && f.fog.is_none();
        plain.then(|| FloatFetch {
            vertex: f.vertex,
            stride: a.vertex.effective_stride(),
            size: a.vertex.size as usize,
            normal: f.normal.map(|b| (b, a.normal.effective_stride())),
            current,
        })
    }

    /// Element `i` (in bounds: the caller has checked).
    #[inline(always)]
    fn attribs(&self, i: usize) -> VertexAttribs {
        #[inline(always)]
        fn floats<const N: usize>(b: &[u8], off: usize, out: &mut [f32]) {
            let b: &[u8] = &b[off..off + 4 * N];
            for k in 0..N {
                out[k] = f32::from_ne_bytes([b[4 * k], b[4 * k + 1], b[4 * k + 2], b[4 * k + 3]]);
            }
        }
        let mut pos = [0.0, 0.0, 0.0, 1.0];
        let off = i * self.stride;
        match self.size {
            2 => floats::<2>(self.vertex, off, &mut pos),
            3 => floats::<3>(self.vertex, off, &mut pos),
            _ => floats::<4>(self.vertex, off, &mut pos),
        }
        let mut attrs = VertexAttribs::current(self.current, Vec4::from_array(pos));
        if let Some((b, stride)) = self.normal {
            let mut n = [0.0; 3];
            floats::<3>(b, i * stride, &mut n);
            attrs.normal = Vec3::from_array(n);
        }
        attrs
    }
}

impl Context {
    /// Processes the elements `indices` and draws them as `mode`. An element outside an
    /// array's data records GL_INVALID_OPERATION and draws nothing.
    fn draw_indices(
        &mut self,
        mode: GLenum,
        indices: impl Iterator<Item = usize>,
        path: DrawPath,
        mem: &ClientMemory<'_>,
    ) {
        let mut attrs = Vec::new();
        let mut tcs = Vec::new();
        {
            let Some(f) = self.fetch(mem) else { return };
            // Texture coordinates are read where they can matter: a wide draw, or a list
            // (texturing may be on when it is called).
            let tex = f.any_tex() && (self.list_recording() || self.wide_vertices());
            for i in indices {
                match self.element_attribs(&f, i) {
                    Some(a) => attrs.push(a),
                    None => return self.set_error(GL_INVALID_OPERATION),
                }
                if tex {
                    match element_tex(&self.arrays, &self.current.tex_coord, &f, i) {
                        Some(t) => tcs.push(t),
                        None => return self.set_error(GL_INVALID_OPERATION),
                    }
                }
            }
        }
        if self.list_recording() {
            // Arrays are dereferenced when the list is compiled (§5.4).
            let (recorded, recorded_tcs) = (attrs.clone(), tcs.clone());
            let cmd = move |c: &mut Context| {
                c.draw_attribs(mode, &recorded, &recorded_tcs, DrawPath::Indexed)
            };
            if self.record_command(Box::new(cmd)) {
                return;
            }
        }
        self.draw_attribs(mode, &attrs, &tcs, path);
    }

    /// Transforms, lights and draws vertices given with their attributes; `tcs` holds each
    /// vertex's texture coordinates, or is empty for the current ones.
    pub(crate) fn draw_attribs(
        &mut self,
        mode: GLenum,
        attrs: &[VertexAttribs],
        tcs: &[TexCoords],
        path: DrawPath,
    ) {
        let verts = if self.wide_vertices() {
            let prog = self.wide_vertex_program();
            let current = self.current.tex_coord;
            let wide = attrs
                .iter()
                .enumerate()
                .map(|(k, a)| prog.run_wide(a, tcs.get(k).unwrap_or(&current)))
                .collect();
            crate::assembly::Verts::Wide(wide)
        } else {
            let mut verts = Vec::new();
            self.process_vertices(attrs, &mut verts, None);
            crate::assembly::Verts::Narrow(verts)
        };
        self.draw_batch(mode, verts, &[], path);
    }

    fn check_draw(&mut self, mode: GLenum, count: GLsizei) -> bool {
        if !valid_mode(mode) {
            self.set_error(GL_INVALID_ENUM);
            return false;
        }
        if count < 0 {
            self.set_error(GL_INVALID_VALUE);
            return false;
        }
        if self.inside_begin_end_else_flush() {
            return false;
        }
        self.flush_current();
        true
    }

    /// glDrawArrays with context-owned arrays.
    pub fn draw_arrays(&mut self, mode: GLenum, first: GLint, count: GLsizei) {
        self.draw_arrays_client(mode, first, count, &ClientMemory::default())
    }

    /// glDrawArrays, with caller memory for [`ArraySource::Client`] arrays.
    pub fn draw_arrays_client(
        &mut self,
        mode: GLenum,
        first: GLint,
        count: GLsizei,
        mem: &ClientMemory<'_>,
    ) {
        // draw.c validate_draw_arrays: the count, then the mode (also for count 0). Mesa
        // does not check `first` (a negative one reads before the arrays); fixedgl raises
        // GL_INVALID_VALUE for it after those when there is something to read.
        if count < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if !valid_mode(mode) {
            return self.set_error(GL_INVALID_ENUM);
        }
        if first < 0 && count > 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if !self.check_draw(mode, count) || count == 0 {
            return;
        }
        let first = first as usize;
        self.with_buffer_arrays(mem, |c, mem| {
            c.draw_indices(
                mode,
                first..first + count as usize,
                DrawPath::Sequential,
                mem,
            )
        });
    }

    /// glDrawElements with context-owned arrays; `indices` holds the native-endian index bytes.
    pub fn draw_elements(&mut self, mode: GLenum, count: GLsizei, ty: GLenum, indices: &[u8]) {
        self.draw_elements_client(mode, count, ty, indices, &ClientMemory::default())
    }

    /// glDrawElements, with caller memory for [`ArraySource::Client`] arrays.
    pub fn draw_elements_client(
        &mut self,
        mode: GLenum,
        count: GLsizei,
        ty: GLenum,
        indices: &[u8],
        mem: &ClientMemory<'_>,
    ) {
        if count < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if !valid_mode(mode)
            || !matches!(ty, GL_UNSIGNED_BYTE | GL_UNSIGNED_SHORT | GL_UNSIGNED_INT)
        {
            return self.set_error(GL_INVALID_ENUM);
        }
        if !self.check_draw(mode, count) {
            return;
        }
        let sz = type_size(ty);
        let count = count as usize;
        if indices.len() < count * sz {
            return self.set_error(GL_INVALID_VALUE);
        }
        let bytes = &indices[..count * sz];
        // GL_UNSIGNED_INT indices at an aligned address are read in place (a large index
        // list copied on the calling thread would be a serial part of every draw).
        if let (4, Ok(idx)) = (sz, bytemuck::try_cast_slice::<u8, u32>(bytes)) {
            return self.draw_u32_indices(mode, idx, mem);
        }
        let mut idx = std::mem::take(&mut self.scratch.indices);
        match sz {
            1 => idx.extend(bytes.iter().map(|&b| b as u32)),
            2 => idx.extend(
                bytes
                    .as_chunks::<2>()
                    .0
                    .iter()
                    .map(|&c| u16::from_ne_bytes(c) as u32),
            ),
            _ => idx.extend(
                bytes
                    .as_chunks::<4>()
                    .0
                    .iter()
                    .map(|&c| u32::from_ne_bytes(c)),
            ),
        }
        self.draw_u32_indices(mode, &idx, mem);
        idx.clear();
        self.scratch.indices = idx;
    }

    /// [`Context::draw_elements_client`] once the indices are u32 (mode, count and type
    /// checked).
    fn draw_u32_indices(&mut self, mode: GLenum, idx: &[u32], mem: &ClientMemory<'_>) {
        self.with_buffer_arrays(mem, |c, mem| {
            if c.list_recording() || c.wide_vertices() {
                let it = idx.iter().map(|&i| i as usize);
                return c.draw_indices(mode, it, DrawPath::Indexed, mem);
            }
            c.draw_indexed_cached(mode, idx, mem);
        })
    }

    /// glDrawElements whose `indices` is an offset into the buffer bound to
    /// GL_ELEMENT_ARRAY_BUFFER (the Rust API's form of a C call with a bound index buffer);
    /// without one, GL_INVALID_OPERATION.
    pub fn draw_elements_offset(
        &mut self,
        mode: GLenum,
        count: GLsizei,
        ty: GLenum,
        offset: usize,
    ) {
        let len = (count.max(0) as usize).saturating_mul(type_size(ty));
        match self.element_buffer_bytes(offset, len) {
            Some(bytes) if bytes.len() == len => self.draw_elements(mode, count, ty, &bytes),
            // A range outside the store draws nothing (after the usual checks).
            Some(_) => self.draw_elements(mode, count.min(0), ty, &[]),
            None => self.set_error(GL_INVALID_OPERATION),
        }
    }

    /// glDrawElements outside list compilation: each distinct element is transformed and lit
    /// once and shared by every index naming it, as Mesa's draw module shades an index range
    /// once. Per-vertex results do not depend on how often a vertex is used, so the image is
    /// the same as processing every index.
    fn draw_indexed_cached(&mut self, mode: GLenum, idx: &[u32], mem: &ClientMemory<'_>) {
        if idx.is_empty() {
            return self.draw_attribs(mode, &[], &[], DrawPath::Indexed);
        }
        let range = |idx: &[u32]| {
            idx.iter()
                .fold((u32::MAX, 0), |(lo, hi), &i| (lo.min(i), hi.max(i)))
        };
        // (A long index list is scanned on the worker threads: a serial part of the draw.)
        let (lo, hi) = if idx.len() >= 1 << 18 && raster::threads::raster_threads() > 1 {
            use rayon::prelude::*;
            raster::threads::pool().install(|| {
                idx.par_chunks(1 << 16)
                    .map(range)
                    .reduce(|| (u32::MAX, 0), |a, b| (a.0.min(b.0), a.1.max(b.1)))
            })
        } else {
            range(idx)
        };
        let (lo, hi) = (lo as usize, hi as usize);
        let mut unique = std::mem::take(&mut self.scratch.unique);
        let mut elements = std::mem::take(&mut self.scratch.elements);
        let whole_range = hi - lo < idx.len();
        // The slots are the indices themselves (no copy of the index list).
        let in_place = whole_range && lo == 0;
        if whole_range {
            // A range no longer than the index list (a mesh's usual case): every element of
            // lo..=hi gets the slot i − lo, used or not (as Mesa's draw module shades the
            // whole index range), with no first-use table.
            unique.extend(lo as u32..=hi as u32);
            if !in_place {
                elements.extend(idx.iter().map(|&i| i - lo as u32));
            }
        } else {
            // Each distinct element gets a slot in first-use order (`unique`); `elements`
            // holds the slot of every index. A dense table for compact index ranges; sparse
            // ones fall back to a map.
            let dense = hi - lo < 4 * idx.len() + 1024;
            let mut table = std::mem::take(&mut self.scratch.table);
            if dense {
                table.resize(hi - lo + 1, u32::MAX);
            }
            let mut map = std::collections::HashMap::new();
            for &i in idx {
                let slot = if dense {
                    let t = &mut table[i as usize - lo];
                    if *t == u32::MAX {
                        *t = unique.len() as u32;
                        unique.push(i);
                    }
                    *t
                } else {
                    *map.entry(i).or_insert_with(|| {
                        unique.push(i);
                        unique.len() as u32 - 1
                    })
                };
                elements.push(slot);
            }
            table.clear();
            self.scratch.table = table;
        }
        self.derived();
        let mut verts = std::mem::take(&mut self.scratch.verts);
        // Filled triangles are rasterized from prepared vertices: prepared as they are lit.
        let prep = self
            .fills_triangles(mode)
            .then(|| raster::setup::Preparer::new(&self.raster_state(0), self.fb.info().height));
        let mut prepared = std::mem::take(&mut self.scratch.array_prepared);
        let ok = {
            let Some(f) = self.fetch(mem) else { return };
            let (arrays, current) = (&self.arrays, &self.current);
            let all_fit = element_attribs(arrays, current, &f, hi).is_some();
            let prog = self.vertex_program_ref();
            // Every element fits when the largest does (`all_fit`); a short run repeats its
            // last element in the unused slots.
            #[inline(always)]
            fn run(
                prog: &crate::tnl::VertexProgram,
                idx: &[u32],
                out: &mut [raster::Vertex],
                at: impl Fn(usize) -> VertexAttribs,
            ) -> bool {
                let a: [VertexAttribs; crate::tnl::lighting::BATCH] =
                    std::array::from_fn(|k| at(idx[k.min(idx.len() - 1)] as usize));
                prog.run_batch(&a[..idx.len()], out);
                true
            }
            all_fit
                && match FloatFetch::new(arrays, current, &f) {
                    Some(ff) => {
                        let p = prep.as_ref().map(|p| (&mut prepared, p));
                        crate::tnl::map_vertices(&unique, &mut verts, p, |idx, out| {
                            run(&prog, idx, out, |i| ff.attribs(i))
                        })
                    }
                    None => {
                        let p = prep.as_ref().map(|p| (&mut prepared, p));
                        crate::tnl::map_vertices(&unique, &mut verts, p, |idx, out| {
                            run(&prog, idx, out, |i| {
                                element_attribs_in_bounds(arrays, current, &f, i)
                            })
                        })
                    }
                }
        };
        unique.clear();
        self.scratch.unique = unique;
        if ok {
            let verts = match prep {
                Some(p) => crate::assembly::DrawVertices::Prepared(verts, prepared, p),
                None => {
                    self.scratch.array_prepared = prepared;
                    crate::assembly::DrawVertices::Processed(verts)
                }
            };
            let slots = if in_place { idx } else { &elements[..] };
            self.draw_batch_elements(mode, verts, Some(slots), &[], DrawPath::Indexed);
        } else {
            prepared.clear();
            self.scratch.array_prepared = prepared;
            self.set_error(GL_INVALID_OPERATION);
        }
        elements.clear();
        self.scratch.elements = elements;
    }

    /// glDrawElements with u32 indices (convenience).
    pub fn draw_elements_u32(&mut self, mode: GLenum, indices: &[u32]) {
        let bytes: &[u8] = bytemuck::cast_slice(indices);
        self.draw_elements(mode, indices.len() as GLsizei, GL_UNSIGNED_INT, bytes)
    }

    /// glArrayElement with context-owned arrays.
    pub fn array_element(&mut self, i: GLint) {
        self.array_element_client(i, &ClientMemory::default())
    }

    /// glArrayElement: inside Begin/End, issues element `i` as glNormal/glColor/glVertex would.
    pub fn array_element_client(&mut self, i: GLint, mem: &ClientMemory<'_>) {
        if i < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        self.with_buffer_arrays(mem, |c, mem| c.array_element_in(i, mem))
    }

    fn array_element_in(&mut self, i: GLint, mem: &ClientMemory<'_>) {
        let (attrs, tc) = {
            let Some(f) = self.fetch(mem) else { return };
            let tc = f
                .any_tex()
                .then(|| element_tex(&self.arrays, &self.current.tex_coord, &f, i as usize));
            (self.element_attribs(&f, i as usize), tc)
        };
        let (Some(a), Some(tc)) = (attrs, tc.unwrap_or(Some(self.current.tex_coord))) else {
            return self.set_error(GL_INVALID_OPERATION);
        };
        for (u, t) in tc.iter().enumerate() {
            if self.arrays.tex_coord[u].enabled {
                self.multi_tex_coord_4f(GL_TEXTURE0 + u as GLenum, t.x, t.y, t.z, t.w);
            }
        }
        // Element values become current, as the equivalent immediate-mode calls would (and
        // those calls are what a display list records).
        if self.arrays.normal.enabled {
            self.normal_3f(a.normal.x, a.normal.y, a.normal.z);
        }
        if self.arrays.color.enabled {
            self.color_4f(a.color.x, a.color.y, a.color.z, a.color.w);
        }
        if self.arrays.secondary_color.enabled {
            let s = a.secondary;
            self.secondary_color_3f(s.x, s.y, s.z);
        }
        if self.arrays.fog_coord.enabled {
            self.fog_coord_f(a.secondary.w);
        }
        let p = a.position;
        self.vertex_4f(p.x, p.y, p.z, p.w);
    }
}

/// Layout of one glInterleavedArrays format (table 2.5): (texcoord size, colour size and
/// type, normal, vertex size) with byte offsets and the element size.
struct Interleaved {
    tc: i32,
    color: Option<(i32, GLenum)>,
    normal: bool,
    vertex: i32,
    offsets: [usize; 4],
    size: usize,
}

fn interleaved_layout(format: GLenum) -> Option<Interleaved> {
    let f = 4usize;
    let c4ub = 4usize;
    let l = |tc: i32, color: Option<(i32, GLenum)>, normal: bool, vertex: i32| {
        let tc_b = tc as usize * f;
        let col_b = match color {
            Some((_, GL_UNSIGNED_BYTE)) => c4ub,
            Some((n, _)) => n as usize * f,
            None => 0,
        };
        let n_b = if normal { 3 * f } else { 0 };
        let offsets = [0, tc_b, tc_b + col_b, tc_b + col_b + n_b];
        Interleaved {
            tc,
            color,
            normal,
            vertex,
            offsets,
            size: offsets[3] + vertex as usize * f,
        }
    };
    Some(match format {
        GL_V2F => l(0, None, false, 2),
        GL_V3F => l(0, None, false, 3),
        GL_C4UB_V2F => l(0, Some((4, GL_UNSIGNED_BYTE)), false, 2),
        GL_C4UB_V3F => l(0, Some((4, GL_UNSIGNED_BYTE)), false, 3),
        GL_C3F_V3F => l(0, Some((3, GL_FLOAT)), false, 3),
        GL_N3F_V3F => l(0, None, true, 3),
        GL_C4F_N3F_V3F => l(0, Some((4, GL_FLOAT)), true, 3),
        GL_T2F_V3F => l(2, None, false, 3),
        GL_T4F_V4F => l(4, None, false, 4),
        GL_T2F_C4UB_V3F => l(2, Some((4, GL_UNSIGNED_BYTE)), false, 3),
        GL_T2F_C3F_V3F => l(2, Some((3, GL_FLOAT)), false, 3),
        GL_T2F_N3F_V3F => l(2, None, true, 3),
        GL_T2F_C4F_N3F_V3F => l(2, Some((4, GL_FLOAT)), true, 3),
        GL_T4F_C4F_N3F_V4F => l(4, Some((4, GL_FLOAT)), true, 4),
        _ => return None,
    })
}

impl Context {
    /// The vertex-array client state (pointers, types, strides, enables).
    pub fn client_arrays(&self) -> &ClientArrays {
        &self.arrays
    }

    /// glInterleavedArrays (§2.8): sets and enables the arrays of one of the 14 formats in
    /// one buffer, disabling the others.
    pub fn interleaved_arrays(&mut self, format: GLenum, stride: GLsizei, src: ArraySource) {
        if self.begin_end_nop() {
            return;
        }
        let src = self.array_source(src);
        if stride < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        let Some(l) = interleaved_layout(format) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        let stride = if stride == 0 {
            l.size as GLsizei
        } else {
            stride
        };
        let at = |off: usize| match &src {
            ArraySource::Client(a) => ArraySource::Client(a + off),
            ArraySource::Buffer { bound, offset } => ArraySource::Buffer {
                bound: bound.clone(),
                offset: offset + off,
            },
            ArraySource::Owned(b) => ArraySource::Owned(b.get(off..).unwrap_or(&[]).into()),
            ArraySource::None => ArraySource::None,
        };
        let mk = |size: i32, ty: GLenum, off: usize| ArrayPointer {
            enabled: true,
            size,
            ty,
            stride,
            source: at(off),
        };
        let a = &mut self.arrays;
        a.edge_flag.enabled = false;
        a.index.enabled = false;
        a.fog_coord.enabled = false;
        a.secondary_color.enabled = false;
        // The texture coordinates go to the client-active unit (Mesa's glInterleavedArrays
        // calls glTexCoordPointer / glDisableClientState(GL_TEXTURE_COORD_ARRAY)).
        let tc = &mut a.tex_coord[a.client_active_texture];
        if l.tc > 0 {
            *tc = mk(l.tc, GL_FLOAT, l.offsets[0]);
        } else {
            tc.enabled = false;
        }
        match l.color {
            Some((n, ty)) => a.color = mk(n, ty, l.offsets[1]),
            None => a.color.enabled = false,
        }
        if l.normal {
            a.normal = mk(3, GL_FLOAT, l.offsets[2]);
        } else {
            a.normal.enabled = false;
        }
        a.vertex = mk(l.vertex, GL_FLOAT, l.offsets[3]);
    }
}
