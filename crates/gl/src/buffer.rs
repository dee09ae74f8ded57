//! Buffer objects (GL 1.5 §2.9, ARB_vertex_buffer_object): names shared by a share group,
//! the GL_ARRAY_BUFFER and GL_ELEMENT_ARRAY_BUFFER bindings, glBufferData/SubData,
//! glGetBufferSubData, glMapBuffer/glUnmapBuffer and the queries, with Mesa's errors
//! (main/bufferobj.c; docs/mesa-findings.md "Buffer objects"). Arrays sourced from a buffer
//! hold it ([`crate::arrays::ArraySource::Buffer`]) and read its current bytes at each draw.

use std::collections::BTreeMap;
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};

use crate::arrays::{ArraySource, ClientMemory};
use crate::context::Context;
use crate::enums::*;
use crate::types::*;

/// One buffer object's data store and state (table 6.29).
#[derive(Debug)]
pub struct BufferObject {
    /// The data store; shared only while a draw reads it.
    pub data: Arc<Vec<u8>>,
    pub usage: GLenum,
    pub access: GLenum,
    pub mapped: bool,
}

impl Default for BufferObject {
    fn default() -> Self {
        BufferObject {
            data: Arc::new(Vec::new()),
            usage: GL_STATIC_DRAW,
            access: GL_READ_WRITE,
            mapped: false,
        }
    }
}

/// A buffer object seen by the contexts of a share group.
pub type BufferRef = Arc<Mutex<BufferObject>>;

/// Locks a buffer object (a panic while it was locked leaves its fields consistent).
pub fn lock(b: &BufferRef) -> MutexGuard<'_, BufferObject> {
    b.lock().unwrap_or_else(PoisonError::into_inner)
}

/// A binding point's buffer: its name and object.
#[derive(Clone, Debug)]
pub struct Bound {
    pub name: GLuint,
    pub buffer: BufferRef,
}

impl PartialEq for Bound {
    fn eq(&self, o: &Bound) -> bool {
        self.name == o.name && Arc::ptr_eq(&self.buffer, &o.buffer)
    }
}

/// The buffer names of a share group: glGenBuffers reserves a name without an object (so
/// glIsBuffer is false until the first bind, as in Mesa); binding any name creates its
/// object.
#[derive(Debug, Default)]
pub struct SharedBuffers {
    names: BTreeMap<GLuint, Option<BufferRef>>,
    max_key: GLuint,
}

/// A shared namespace handle.
pub type SharedBuffersRef = Arc<Mutex<SharedBuffers>>;

impl SharedBuffers {
    /// `n` consecutive unused names, as texture names are found.
    fn free_names(&self, n: u32) -> Option<GLuint> {
        crate::texture::object::free_key_block(self.max_key, n, |k| self.names.contains_key(&k))
    }

    /// The object of `name`, created when it has none.
    fn object(&mut self, name: GLuint) -> BufferRef {
        self.max_key = self.max_key.max(name);
        self.names
            .entry(name)
            .or_insert(None)
            .get_or_insert_with(Default::default)
            .clone()
    }
}

/// The two binding points GL 1.5 has.
fn target_slot(target: GLenum) -> Option<bool> {
    match target {
        GL_ARRAY_BUFFER => Some(false),
        GL_ELEMENT_ARRAY_BUFFER => Some(true),
        _ => None,
    }
}

const USAGES: [GLenum; 9] = [
    GL_STREAM_DRAW,
    GL_STREAM_READ,
    GL_STREAM_COPY,
    GL_STATIC_DRAW,
    GL_STATIC_READ,
    GL_STATIC_COPY,
    GL_DYNAMIC_DRAW,
    GL_DYNAMIC_READ,
    GL_DYNAMIC_COPY,
];

impl Context {
    fn shared_buffers(&self) -> MutexGuard<'_, SharedBuffers> {
        self.lists.buffer_objects()
    }

    /// The binding of `target`: GL_INVALID_ENUM for another target.
    fn binding(&mut self, target: GLenum) -> Result<&mut Option<Bound>, GLenum> {
        match target_slot(target) {
            Some(false) => Ok(&mut self.arrays.array_buffer),
            Some(true) => Ok(&mut self.arrays.element_buffer),
            None => Err(GL_INVALID_ENUM),
        }
    }

    /// The buffer bound to `target`: GL_INVALID_ENUM for a bad target, GL_INVALID_OPERATION
    /// when buffer 0 is bound (bufferobj.c get_buffer).
    fn bound_buffer(&mut self, target: GLenum) -> Result<BufferRef, GLenum> {
        match self.binding(target)? {
            Some(b) => Ok(b.buffer.clone()),
            None => Err(GL_INVALID_OPERATION),
        }
    }

    /// glGenBuffers.
    pub fn gen_buffers(&mut self, n: GLsizei, buffers: &mut [GLuint]) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        if n < 0 || buffers.len() < n as usize {
            return self.set_error(GL_INVALID_VALUE);
        }
        if n == 0 {
            return;
        }
        let mut s = self.shared_buffers();
        let Some(first) = s.free_names(n as u32) else {
            drop(s);
            return self.set_error(GL_OUT_OF_MEMORY);
        };
        for (k, out) in buffers[..n as usize].iter_mut().enumerate() {
            let name = first + k as GLuint;
            s.names.insert(name, None);
            s.max_key = s.max_key.max(name);
            *out = name;
        }
    }

    /// glDeleteBuffers: names without objects and 0 are ignored. A deleted buffer is unbound
    /// from this context's binding points and arrays (an array keeps its offset as a client
    /// pointer, as Mesa's unbinding leaves it).
    pub fn delete_buffers(&mut self, n: GLsizei, buffers: &[GLuint]) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        if n < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        for &name in buffers.iter().take(n as usize) {
            if name == 0 {
                continue;
            }
            let Some(obj) = self.shared_buffers().names.remove(&name).flatten() else {
                continue;
            };
            let a = &mut self.arrays;
            for b in [&mut a.array_buffer, &mut a.element_buffer] {
                if b.as_ref().is_some_and(|b| Arc::ptr_eq(&b.buffer, &obj)) {
                    *b = None;
                }
            }
            for p in a.pointers_mut() {
                if let ArraySource::Buffer { bound, offset } = &p.source {
                    if Arc::ptr_eq(&bound.buffer, &obj) {
                        p.source = ArraySource::Client(*offset);
                    }
                }
            }
            let mut o = lock(&obj);
            o.mapped = false;
        }
    }

    /// glIsBuffer: a name with an object (bound at least once).
    pub fn is_buffer(&mut self, name: GLuint) -> bool {
        if self.inside_begin_end_else_flush() {
            return false;
        }
        name != 0
            && self
                .shared_buffers()
                .names
                .get(&name)
                .is_some_and(Option::is_some)
    }

    /// glBindBuffer: any name (generated or not) gets an object at its first bind.
    pub fn bind_buffer(&mut self, target: GLenum, name: GLuint) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        if target_slot(target).is_none() {
            return self.set_error(GL_INVALID_ENUM);
        }
        let b = (name != 0).then(|| Bound {
            name,
            buffer: self.shared_buffers().object(name),
        });
        if let Ok(slot) = self.binding(target) {
            *slot = b;
        }
    }

    /// glBufferData: a new data store of `size` bytes (`data`, or zeros), unmapping the
    /// buffer. Mesa's order: the target, size < 0, the usage.
    pub fn buffer_data(
        &mut self,
        target: GLenum,
        size: GLsizeiptr,
        data: Option<&[u8]>,
        usage: GLenum,
    ) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        let obj = match self.bound_buffer(target) {
            Ok(o) => o,
            Err(e) => return self.set_error(e),
        };
        if size < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if !USAGES.contains(&usage) {
            return self.set_error(GL_INVALID_ENUM);
        }
        let size = size as usize;
        let mut bytes = Vec::new();
        if bytes.try_reserve_exact(size).is_err() {
            return self.set_error(GL_OUT_OF_MEMORY);
        }
        match data {
            Some(d) => {
                bytes.extend_from_slice(&d[..size.min(d.len())]);
                bytes.resize(size, 0);
            }
            None => bytes.resize(size, 0),
        }
        let mut o = lock(&obj);
        o.data = Arc::new(bytes);
        o.usage = usage;
        o.access = GL_READ_WRITE;
        o.mapped = false;
    }

    /// The buffer bound to `target` and the checked range for glBufferSubData /
    /// glGetBufferSubData: GL_INVALID_VALUE for a negative or too long range,
    /// GL_INVALID_OPERATION while mapped.
    fn sub_range(
        &mut self,
        target: GLenum,
        offset: GLintptr,
        size: GLsizeiptr,
    ) -> Result<(BufferRef, std::ops::Range<usize>), GLenum> {
        let obj = self.bound_buffer(target)?;
        if offset < 0 || size < 0 {
            return Err(GL_INVALID_VALUE);
        }
        let o = lock(&obj);
        let end = (offset as u64).checked_add(size as u64);
        if end.is_none_or(|e| e > o.data.len() as u64) {
            return Err(GL_INVALID_VALUE);
        }
        if o.mapped {
            return Err(GL_INVALID_OPERATION);
        }
        drop(o);
        Ok((obj, offset as usize..(offset + size) as usize))
    }

    /// glBufferSubData.
    pub fn buffer_sub_data(
        &mut self,
        target: GLenum,
        offset: GLintptr,
        size: GLsizeiptr,
        data: &[u8],
    ) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        match self.sub_range(target, offset, size) {
            Ok((obj, r)) => {
                let n = r.len().min(data.len());
                let mut o = lock(&obj);
                Arc::make_mut(&mut o.data)[r.start..r.start + n].copy_from_slice(&data[..n]);
            }
            Err(e) => self.set_error(e),
        }
    }

    /// glGetBufferSubData into `out` (its first `size` bytes).
    pub fn get_buffer_sub_data(
        &mut self,
        target: GLenum,
        offset: GLintptr,
        size: GLsizeiptr,
        out: &mut [u8],
    ) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        match self.sub_range(target, offset, size) {
            Ok((obj, r)) => {
                let o = lock(&obj);
                let n = r.len().min(out.len());
                out[..n].copy_from_slice(&o.data[r.start..r.start + n]);
            }
            Err(e) => self.set_error(e),
        }
    }

    /// glMapBuffer: the address of the data store (0 with an error: a bad access is
    /// GL_INVALID_ENUM; already mapped or an empty store GL_INVALID_OPERATION, as Mesa).
    /// The address stays valid until glUnmapBuffer, glBufferData or glDeleteBuffers.
    pub fn map_buffer(&mut self, target: GLenum, access: GLenum) -> usize {
        if self.inside_begin_end_else_flush() {
            return 0;
        }
        let obj = match self.bound_buffer(target) {
            Ok(o) => o,
            Err(e) => {
                self.set_error(e);
                return 0;
            }
        };
        if !matches!(access, GL_READ_ONLY | GL_WRITE_ONLY | GL_READ_WRITE) {
            self.set_error(GL_INVALID_ENUM);
            return 0;
        }
        let mut o = lock(&obj);
        if o.mapped || o.data.is_empty() {
            drop(o);
            self.set_error(GL_INVALID_OPERATION);
            return 0;
        }
        o.mapped = true;
        o.access = access;
        Arc::make_mut(&mut o.data).as_mut_ptr() as usize
    }

    /// glUnmapBuffer: GL_TRUE, or GL_INVALID_OPERATION when not mapped.
    pub fn unmap_buffer(&mut self, target: GLenum) -> bool {
        if self.inside_begin_end_else_flush() {
            return false;
        }
        let obj = match self.bound_buffer(target) {
            Ok(o) => o,
            Err(e) => {
                self.set_error(e);
                return false;
            }
        };
        let mut o = lock(&obj);
        if !o.mapped {
            drop(o);
            self.set_error(GL_INVALID_OPERATION);
            return false;
        }
        o.mapped = false;
        o.access = GL_READ_WRITE;
        true
    }

    /// glGetBufferParameteriv: None (nothing written) with an error.
    pub fn get_buffer_parameter(&mut self, target: GLenum, pname: GLenum) -> Option<GLint> {
        if self.inside_begin_end_else_flush() {
            return None;
        }
        let obj = match self.bound_buffer(target) {
            Ok(o) => o,
            Err(e) => {
                self.set_error(e);
                return None;
            }
        };
        let o = lock(&obj);
        let v = match pname {
            GL_BUFFER_SIZE => o.data.len().min(i32::MAX as usize) as GLint,
            GL_BUFFER_USAGE => o.usage as GLint,
            GL_BUFFER_ACCESS => o.access as GLint,
            GL_BUFFER_MAPPED => o.mapped as GLint,
            _ => {
                drop(o);
                self.set_error(GL_INVALID_ENUM);
                return None;
            }
        };
        Some(v)
    }

    /// glGetBufferPointerv(GL_BUFFER_MAP_POINTER): the mapped address, or 0.
    pub fn get_buffer_pointer(&mut self, target: GLenum, pname: GLenum) -> Option<usize> {
        if self.inside_begin_end_else_flush() {
            return None;
        }
        // Mesa checks the pname before the buffer (bufferobj.c _mesa_GetBufferPointerv).
        if pname != GL_BUFFER_MAP_POINTER {
            self.set_error(GL_INVALID_ENUM);
            return None;
        }
        let obj = match self.bound_buffer(target) {
            Ok(o) => o,
            Err(e) => {
                self.set_error(e);
                return None;
            }
        };
        let o = lock(&obj);
        Some(if o.mapped {
            o.data.as_ptr() as usize
        } else {
            0
        })
    }

    /// The buffer bindings glGet answers (GL_*_BUFFER_BINDING), None for other pnames.
    pub(crate) fn buffer_binding_value(&self, pname: GLenum) -> Option<GLuint> {
        let a = &self.arrays;
        let name = |b: &Option<Bound>| b.as_ref().map_or(0, |b| b.name);
        let array = |p: &crate::arrays::ArrayPointer| match &p.source {
            ArraySource::Buffer { bound, .. } => bound.name,
            _ => 0,
        };
        Some(match pname {
            GL_ARRAY_BUFFER_BINDING => name(&a.array_buffer),
            GL_ELEMENT_ARRAY_BUFFER_BINDING => name(&a.element_buffer),
            GL_VERTEX_ARRAY_BUFFER_BINDING => array(&a.vertex),
            GL_NORMAL_ARRAY_BUFFER_BINDING => array(&a.normal),
            GL_COLOR_ARRAY_BUFFER_BINDING => array(&a.color),
            GL_INDEX_ARRAY_BUFFER_BINDING => array(&a.index),
            GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING => array(a.active_tex_coord()),
            GL_EDGE_FLAG_ARRAY_BUFFER_BINDING => array(&a.edge_flag),
            GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING => array(&a.secondary_color),
            GL_FOG_COORD_ARRAY_BUFFER_BINDING => array(&a.fog_coord),
            _ => return None,
        })
    }

    /// An array pointer's source as given to gl*Pointer: with a buffer bound to
    /// GL_ARRAY_BUFFER, a client "pointer" is an offset into it (§2.9.1).
    pub(crate) fn array_source(&self, src: ArraySource) -> ArraySource {
        match (&self.arrays.array_buffer, src) {
            (Some(b), ArraySource::Client(offset)) => ArraySource::Buffer {
                bound: b.clone(),
                offset,
            },
            (_, src) => src,
        }
    }

    /// Whether a buffer is bound to GL_ELEMENT_ARRAY_BUFFER (glDrawElements' `indices` is then
    /// an offset into it).
    pub fn element_buffer_bound(&self) -> bool {
        self.arrays.element_buffer.is_some()
    }

    /// The index bytes of a glDrawElements whose `indices` is an offset into the bound
    /// element array buffer (None when none is bound; an empty list when the range lies
    /// outside the store: nothing is drawn, as Mesa draws nothing from it).
    pub fn element_buffer_bytes(&self, offset: usize, len: usize) -> Option<Vec<u8>> {
        let b = self.arrays.element_buffer.as_ref()?;
        let o = lock(&b.buffer);
        Some(
            offset
                .checked_add(len)
                .and_then(|end| o.data.get(offset..end))
                .map_or_else(Vec::new, <[u8]>::to_vec),
        )
    }

    /// Runs `f` with `mem` extended by the current bytes of every array sourced from a
    /// buffer object (from its offset on).
    pub(crate) fn with_buffer_arrays<R>(
        &mut self,
        mem: &ClientMemory<'_>,
        f: impl FnOnce(&mut Context, &ClientMemory<'_>) -> R,
    ) -> R {
        let a = &self.arrays;
        let snap = |p: &crate::arrays::ArrayPointer| match &p.source {
            ArraySource::Buffer { bound, offset } if p.enabled => {
                Some((lock(&bound.buffer).data.clone(), *offset))
            }
            _ => None,
        };
        let main = [&a.vertex, &a.normal, &a.color, &a.secondary_color].map(snap);
        let tex: [_; crate::texture::MAX_TEXTURE_COORD_UNITS] =
            std::array::from_fn(|u| snap(&a.tex_coord[u]));
        let fog = snap(&a.fog_coord);
        if main.iter().chain(&tex).all(Option::is_none) && fog.is_none() {
            return f(self, mem);
        }
        fn bytes(s: &Option<(Arc<Vec<u8>>, usize)>) -> Option<&[u8]> {
            s.as_ref().map(|(d, off)| d.get(*off..).unwrap_or(&[]))
        }
        let mut m = *mem;
        let slots = [
            &mut m.vertex,
            &mut m.normal,
            &mut m.color,
            &mut m.secondary_color,
        ];
        for (slot, s) in slots.into_iter().zip(&main) {
            if let Some(b) = bytes(s) {
                *slot = Some(b);
            }
        }
        for (slot, s) in m.tex_coord.iter_mut().zip(&tex) {
            if let Some(b) = bytes(s) {
                *slot = Some(b);
            }
        }
        if let Some(b) = bytes(&fog) {
            m.fog_coord = Some(b);
        }
        f(self, &m)
    }
}
