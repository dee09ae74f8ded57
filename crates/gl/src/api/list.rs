//! Display lists (GL 2.1 §5.4): glNewList/glEndList record commands, glCallList replays them.
//!
//! A recorded command is a closure over the call's arguments (values copied at compile time),
//! the SerenityOS LibGL approach: every recordable entry point starts with `record!`, which
//! stores the call while a list is being compiled. Vertex-array draws are dereferenced when
//! compiled, as GL requires. Mesa decomposes quads from display lists on the v1–v3 diagonal
//! (mesa-behaviour.md §4.1); [`Context::in_list_execution`] selects that path.

use std::collections::BTreeMap;
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};

use crate::context::Context;
use crate::enums::*;
use crate::types::*;

/// One recorded command.
pub(crate) type Command = Box<dyn Fn(&mut Context) + Send + Sync>;

/// GL_MAX_LIST_NESTING, as Mesa.
pub const MAX_LIST_NESTING: usize = 64;

/// The objects contexts can share (GLX/EGL share lists, OSMesaCreateContext's sharelist):
/// the display lists, the texture objects and the buffer objects by name. A context holds one;
/// [`Context::share_objects`] hands it to another context.
#[derive(Clone, Default)]
pub struct SharedObjects {
    lists: Arc<Mutex<BTreeMap<GLuint, Arc<Vec<Command>>>>>,
    textures: crate::texture::object::SharedTexturesRef,
    buffers: crate::buffer::SharedBuffersRef,
}

impl SharedObjects {
    /// A namespace of its own, shared with no other context.
    pub fn new() -> Self {
        Self::default()
    }

    /// True when both handles name the same objects.
    pub fn same(&self, other: &SharedObjects) -> bool {
        Arc::ptr_eq(&self.lists, &other.lists)
    }

    fn lists(&self) -> MutexGuard<'_, BTreeMap<GLuint, Arc<Vec<Command>>>> {
        // A panic while the lock was held leaves the map itself consistent.
        self.lists.lock().unwrap_or_else(PoisonError::into_inner)
    }

    fn textures(&self) -> MutexGuard<'_, crate::texture::SharedTextures> {
        self.textures.lock().unwrap_or_else(PoisonError::into_inner)
    }

    fn buffers(&self) -> MutexGuard<'_, crate::buffer::SharedBuffers> {
        self.buffers.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

/// Display-list state: the lists, the list being compiled and the call nesting.
#[derive(Default)]
pub(crate) struct DisplayLists {
    lists: SharedObjects,
    /// (name, mode, commands) of the list being compiled.
    compiling: Option<(GLuint, GLenum, Vec<Command>)>,
    /// glCallList nesting depth (commands run from a list are not recorded again).
    executing: usize,
    /// `compiling.is_some() && executing == 0`, kept with them (tested by every entry point).
    recording: bool,
    pub base: GLuint,
}

impl DisplayLists {
    /// The share group's texture objects, locked.
    pub(crate) fn texture_objects(&self) -> MutexGuard<'_, crate::texture::SharedTextures> {
        self.lists.textures()
    }

    /// The share group's buffer objects, locked.
    pub(crate) fn buffer_objects(&self) -> MutexGuard<'_, crate::buffer::SharedBuffers> {
        self.lists.buffers()
    }

    /// True when the current call must be recorded.
    #[inline]
    pub fn recording(&self) -> bool {
        debug_assert_eq!(
            self.recording,
            self.compiling.is_some() && self.executing == 0
        );
        self.recording
    }

    /// Takes the list being compiled out of the way (glXCopyContext applies state without
    /// recording it); [`DisplayLists::restore_compiling`] puts it back.
    pub(crate) fn compiling_for_copy(&mut self) -> Option<(GLuint, GLenum, Vec<Command>)> {
        let c = self.compiling.take();
        self.update_recording();
        c
    }

    pub(crate) fn restore_compiling(&mut self, c: Option<(GLuint, GLenum, Vec<Command>)>) {
        self.compiling = c;
        self.update_recording();
    }

    /// Stops recording while the context runs calls of its own (state restores that call
    /// entry points); [`DisplayLists::resume_recording`] undoes it.
    pub(crate) fn suspend_recording(&mut self) {
        self.executing += 1;
        self.update_recording();
    }

    /// Undoes [`DisplayLists::suspend_recording`].
    pub(crate) fn resume_recording(&mut self) {
        self.executing -= 1;
        self.update_recording();
    }

    /// Refreshes `recording` after `compiling` or `executing` changed.
    fn update_recording(&mut self) {
        self.recording = self.compiling.is_some() && self.executing == 0;
    }

    /// [`DisplayLists::record`] of `cmd`, boxed here, out of line: the entry points' common
    /// path (no list being compiled) keeps no room or spills for it.
    #[cold]
    #[inline(never)]
    pub fn record_cold(&mut self, cmd: impl Fn(&mut Context) + Send + Sync + 'static) -> bool {
        self.record(Box::new(cmd))
    }

    /// Stores `cmd`; returns true when the list is GL_COMPILE (the call must not execute now).
    pub fn record(&mut self, cmd: Command) -> bool {
        match &mut self.compiling {
            Some((_, mode, cmds)) => {
                cmds.push(cmd);
                *mode == GL_COMPILE
            }
            None => false,
        }
    }
}

/// Records the call as a display-list command while a list is being compiled; returns from
/// the entry point in GL_COMPILE mode.
macro_rules! record {
    ($self:ident, $cmd:expr) => {
        if $self.lists.recording() && $self.lists.record_cold($cmd) {
            return;
        }
    };
}
pub(crate) use record;

impl Context {
    /// The objects this context shares (its display lists), for a context created to share
    /// them ([`Context::use_shared_objects`]).
    pub fn share_objects(&self) -> SharedObjects {
        self.lists.lists.clone()
    }

    /// Makes this context use `objects` instead of its own (call before any object is
    /// created: the context's own objects are dropped).
    pub fn use_shared_objects(&mut self, objects: SharedObjects) {
        self.lists.lists = objects;
        self.rebind_default_textures();
    }

    /// True while commands of a display list are running.
    pub(crate) fn in_list_execution(&self) -> bool {
        self.lists.executing > 0
    }

    /// True while a list is being compiled (draws are then dereferenced and recorded).
    pub(crate) fn list_recording(&self) -> bool {
        self.lists.recording()
    }

    /// Stores a command built by the caller (used by the array draws).
    pub(crate) fn record_command(&mut self, cmd: Command) -> bool {
        self.lists.record(cmd)
    }

    /// glGenLists: `range` consecutive unused names, or 0.
    pub fn gen_lists(&mut self, range: GLsizei) -> GLuint {
        if self.inside_begin_end_else_flush() {
            return 0;
        }
        if range < 0 {
            self.set_error(GL_INVALID_VALUE);
            return 0;
        }
        if range == 0 {
            return 0;
        }
        let mut lists = self.lists.lists.lists();
        let mut first = 1u32;
        for (&name, _) in lists.iter() {
            if name >= first && name - first < range as u32 {
                first = name + 1;
            }
        }
        for k in 0..range as u32 {
            lists.insert(first + k, Arc::new(Vec::new()));
        }
        first
    }

    /// glDeleteLists.
    pub fn delete_lists(&mut self, list: GLuint, range: GLsizei) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        if range < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        let mut lists = self.lists.lists.lists();
        for k in 0..range as u32 {
            lists.remove(&list.wrapping_add(k));
        }
    }

    /// glIsList.
    pub fn is_list(&mut self, list: GLuint) -> GLboolean {
        if self.inside_begin_end_else_flush() {
            return GL_FALSE;
        }
        self.lists.lists.lists().contains_key(&list) as GLboolean
    }

    /// glNewList: GL_COMPILE or GL_COMPILE_AND_EXECUTE.
    pub fn new_list(&mut self, list: GLuint, mode: GLenum) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        if list == 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE {
            return self.set_error(GL_INVALID_ENUM);
        }
        if self.lists.compiling.is_some() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        self.flush_current();
        self.lists.compiling = Some((list, mode, Vec::new()));
        self.lists.update_recording();
    }

    /// glEndList. Inside glBegin/glEnd (a GL_COMPILE_AND_EXECUTE list's glBegin) it raises
    /// GL_INVALID_OPERATION and still ends the list being compiled, as Mesa's `_mesa_EndList`.
    pub fn end_list(&mut self) {
        if self.inside_begin_end_else_flush() && self.lists.compiling.is_none() {
            return;
        }
        let Some((name, _, cmds)) = self.lists.compiling.take() else {
            return self.set_error(GL_INVALID_OPERATION);
        };
        self.lists.update_recording();
        self.lists.lists.lists().insert(name, Arc::new(cmds));
    }

    /// glCallList: runs the list's commands (nesting limited to GL_MAX_LIST_NESTING).
    pub fn call_list(&mut self, list: GLuint) {
        record!(self, move |c: &mut Context| c.call_list(list));
        if self.lists.executing >= MAX_LIST_NESTING {
            return;
        }
        let Some(cmds) = self.lists.lists.lists().get(&list).cloned() else {
            return;
        };
        self.lists.executing += 1;
        self.lists.update_recording();
        for cmd in cmds.iter() {
            cmd(self);
        }
        self.lists.executing -= 1;
        self.lists.update_recording();
    }

    /// glCallLists: `ty` is one of the GL_BYTE … GL_4_BYTES name types; names are offset
    /// by glListBase.
    pub fn call_lists(&mut self, n: GLsizei, ty: GLenum, lists: &[u8]) {
        if n < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        let size = match ty {
            GL_BYTE | GL_UNSIGNED_BYTE => 1,
            GL_SHORT | GL_UNSIGNED_SHORT | GL_2_BYTES => 2,
            GL_3_BYTES => 3,
            GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_4_BYTES => 4,
            _ => return self.set_error(GL_INVALID_ENUM),
        };
        let n = n as usize;
        if lists.len() < n * size {
            return self.set_error(GL_INVALID_VALUE);
        }
        let names: Vec<GLuint> = lists[..n * size]
            .chunks_exact(size)
            .map(|b| match ty {
                GL_BYTE => b[0] as i8 as i32 as u32,
                GL_UNSIGNED_BYTE => b[0] as u32,
                GL_SHORT => i16::from_ne_bytes([b[0], b[1]]) as i32 as u32,
                GL_UNSIGNED_SHORT => u16::from_ne_bytes([b[0], b[1]]) as u32,
                GL_INT | GL_UNSIGNED_INT => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
                GL_FLOAT => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as u32,
                GL_2_BYTES => (b[0] as u32) << 8 | b[1] as u32,
                GL_3_BYTES => (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32,
                _ => u32::from_be_bytes([b[0], b[1], b[2], b[3]]),
            })
            .collect();
        let base = self.lists.base;
        for name in names {
            self.call_list(base.wrapping_add(name));
        }
    }

    /// glListBase.
    pub fn list_base(&mut self, base: GLuint) {
        record!(self, move |c: &mut Context| c.list_base(base));
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.lists.base = base;
    }

    /// (GL_LIST_INDEX, GL_LIST_MODE) for glGet.
    pub(crate) fn list_state(&self) -> (GLuint, GLenum) {
        match &self.lists.compiling {
            Some((name, mode, _)) => (*name, *mode),
            None => (0, 0),
        }
    }
}
