//! Display lists (GL 2.1 §5.4): glNewList/glEndList record commands, glCallList replays them.
//!
//! A recorded command is a closure over the call's arguments (values copied at compile time),
//! the SerenityOS LibGL approach: every recordable entry point starts with `record!`, which
//! stores the call while a list is being compiled. Vertex-array draws are dereferenced when
//! compiled, as GL requires. Mesa decomposes quads from display lists on the v1–v3 diagonal
//! (mesa-behaviour.md §4.1); [`Context::in_list_execution`] selects that path.
//!
//! Names, nesting and the edge cases follow Mesa's dlist.c and vbo_save (docs/mesa-findings.md
//! "Display lists"): glGenLists returns one above the highest name ever used; names reserved by
//! glGenLists are kept as ranges, so huge ranges cost nothing; a glBegin/glEnd block of a list
//! replayed while a primitive is open is skipped with GL_INVALID_OPERATION (vbo_save_draw.c).

use std::collections::BTreeMap;
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};

use crate::context::Context;
use crate::enums::*;
use crate::types::*;

/// One recorded command.
pub(crate) type Command = Box<dyn Fn(&mut Context) + Send + Sync>;

/// GL_MAX_LIST_NESTING, as Mesa.
pub const MAX_LIST_NESTING: usize = 64;

/// List executions one top-level glCallList/glCallLists may expand to. Mesa has no bound (a
/// list calling itself twice runs 2^63 lists there, i.e. never returns); past it fixedgl
/// skips the remaining calls and records GL_OUT_OF_MEMORY.
pub const MAX_LIST_EXPANSION: u64 = 1 << 22;

/// A compiled list: its commands, and for each glBegin compiled outside a block, the
/// command index just past its glEnd (the list's end for a block left open).
#[derive(Default)]
pub(crate) struct ListBody {
    cmds: Vec<Command>,
    blocks: Vec<(u32, u32)>,
}

/// The display-list names of a namespace.
#[derive(Default)]
pub(crate) struct ListTable {
    lists: BTreeMap<GLuint, Arc<ListBody>>,
    /// Names glGenLists reserved (empty lists) not yet replaced by glEndList: start → end
    /// (exclusive).
    reserved: BTreeMap<GLuint, u64>,
    /// The highest name ever inserted (Mesa's hash MaxKey: never lowered by deletion).
    max_key: GLuint,
}

/// Mesa's largest usable key (`~0 - 1`).
const MAX_KEY: GLuint = u32::MAX - 1;

impl ListTable {
    fn reserved_contains(&self, name: GLuint) -> bool {
        self.reserved
            .range(..=name)
            .next_back()
            .is_some_and(|(_, &end)| (name as u64) < end)
    }

    fn exists(&self, name: GLuint) -> bool {
        name != 0 && (self.lists.contains_key(&name) || self.reserved_contains(name))
    }

    /// Removes the names [start, end) from the reserved ranges.
    fn unreserve(&mut self, start: u64, end: u64) {
        let first = self
            .reserved
            .range(..=start.min(u32::MAX as u64) as GLuint)
            .next_back()
            .map_or(start, |(&s, _)| s as u64);
        let hit: Vec<(GLuint, u64)> = self
            .reserved
            .range(first as GLuint..)
            .take_while(|(&s, _)| (s as u64) < end)
            .map(|(&s, &e)| (s, e))
            .collect();
        for (s, e) in hit {
            if e <= start {
                continue;
            }
            self.reserved.remove(&s);
            if (s as u64) < start {
                self.reserved.insert(s, start);
            }
            if e > end {
                self.reserved.insert(end as GLuint, e);
            }
        }
    }

    fn insert(&mut self, name: GLuint, body: Arc<ListBody>) {
        self.unreserve(name as u64, name as u64 + 1);
        self.lists.insert(name, body);
        self.max_key = self.max_key.max(name);
    }

    /// _mesa_HashFindFreeKeyBlock: one above the highest key when there is room, else the
    /// first run of `n` free keys from 1; 0 when there is none.
    fn find_free_block(&self, n: GLuint) -> GLuint {
        if MAX_KEY - n > self.max_key {
            return self.max_key + 1;
        }
        // Occupied ranges in order: lists (one name each) and reserved ranges.
        let mut used: Vec<(u64, u64)> = self
            .lists
            .keys()
            .map(|&k| (k as u64, k as u64 + 1))
            .chain(self.reserved.iter().map(|(&s, &e)| (s as u64, e)))
            .collect();
        used.sort_unstable();
        let mut free_start = 1u64;
        for (s, e) in used {
            if s >= free_start + n as u64 {
                break;
            }
            free_start = free_start.max(e);
        }
        if free_start + n as u64 <= MAX_KEY as u64 {
            free_start as GLuint
        } else {
            0
        }
    }
}

/// The objects contexts can share (GLX/EGL share lists, OSMesaCreateContext's sharelist):
/// the display lists, the texture objects and the buffer objects by name. A context holds one;
/// [`Context::share_objects`] hands it to another context.
#[derive(Clone, Default)]
pub struct SharedObjects {
    lists: Arc<Mutex<ListTable>>,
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

    fn lists(&self) -> MutexGuard<'_, ListTable> {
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

/// Whether the list being compiled is inside a glBegin/glEnd block (Mesa's
/// CurrentSavePrimitive): unknown after a compiled glCallList.
#[derive(Clone, Copy, Debug, PartialEq)]
enum SavePrim {
    Outside,
    Inside,
    Unknown,
}

/// The list being compiled.
pub(crate) struct Compiling {
    name: GLuint,
    mode: GLenum,
    body: ListBody,
    save_prim: SavePrim,
    /// Command index of the open block's glBegin.
    open_block: Option<u32>,
}

/// Display-list state: the lists, the list being compiled and the call nesting.
#[derive(Default)]
pub(crate) struct DisplayLists {
    lists: SharedObjects,
    compiling: Option<Compiling>,
    /// glCallList nesting depth (commands run from a list are not recorded again).
    executing: usize,
    /// `compiling.is_some() && executing == 0`, kept with them (tested by every entry point).
    recording: bool,
    /// List executions left to the current top-level call ([`MAX_LIST_EXPANSION`]).
    expansion_left: u64,
    pub base: GLuint,
}

/// What a recorded command is, for the block bookkeeping.
#[derive(Clone, Copy, PartialEq)]
pub(crate) enum Mark {
    Begin,
    End,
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

    /// True while a list is being compiled (recorded or not).
    pub fn compiling(&self) -> bool {
        self.compiling.is_some()
    }

    /// Takes the list being compiled out of the way (glXCopyContext applies state without
    /// recording it); [`DisplayLists::restore_compiling`] puts it back.
    pub(crate) fn compiling_for_copy(&mut self) -> Option<Compiling> {
        let c = self.compiling.take();
        self.update_recording();
        c
    }

    pub(crate) fn restore_compiling(&mut self, c: Option<Compiling>) {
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
            Some(c) => {
                c.body.cmds.push(cmd);
                c.mode == GL_COMPILE
            }
            None => false,
        }
    }

    /// Records a glBegin (valid mode) or glEnd, keeping the compiled block structure.
    #[cold]
    #[inline(never)]
    pub(crate) fn record_marked(
        &mut self,
        mark: Mark,
        cmd: impl Fn(&mut Context) + Send + Sync + 'static,
    ) -> bool {
        let Some(c) = &mut self.compiling else {
            return false;
        };
        let at = c.body.cmds.len() as u32;
        match mark {
            Mark::Begin if c.save_prim != SavePrim::Inside => {
                c.save_prim = SavePrim::Inside;
                c.open_block = Some(at);
            }
            Mark::End => {
                c.save_prim = SavePrim::Outside;
                if let Some(b) = c.open_block.take() {
                    c.body.blocks.push((b, at + 1));
                }
            }
            _ => {}
        }
        self.record(Box::new(cmd))
    }

    /// True when the list being compiled is inside a compiled glBegin/glEnd block.
    pub(crate) fn compiling_inside_block(&self) -> bool {
        self.compiling
            .as_ref()
            .is_some_and(|c| c.save_prim == SavePrim::Inside)
    }

    /// A compiled glCallList: the list's state is unknown after it (Mesa's
    /// invalidate_saved_current_state).
    fn forget_save_state(&mut self) {
        if let Some(c) = &mut self.compiling {
            c.save_prim = SavePrim::Unknown;
        }
    }

    /// The open block of the list being compiled ends here without its glEnd (glRect
    /// compiled inside glBegin/glEnd starts a new primitive: vbo_save_NotifyBegin).
    fn abandon_block(&mut self) {
        if let Some(c) = &mut self.compiling {
            if let Some(b) = c.open_block.take() {
                c.body.blocks.push((b, c.body.cmds.len() as u32));
            }
            c.save_prim = SavePrim::Outside;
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

    /// Between glBegin and glEnd outside list compilation Mesa dispatches every command but
    /// the vertex commands (§2.6.3) to a no-op that records GL_INVALID_OPERATION (its
    /// BeginEnd table). True, with the error recorded, when the calling command must do
    /// nothing for that reason. While a list is compiled, commands Mesa does not compile run
    /// as outside glBegin/glEnd (dlist.c's Save table holds their plain functions).
    pub fn begin_end_nop(&mut self) -> bool {
        if self.primitive.is_some() && !self.lists.compiling() {
            self.set_error(GL_INVALID_OPERATION);
            true
        } else {
            false
        }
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
        let mut t = self.lists.lists.lists();
        let base = t.find_free_block(range as GLuint);
        if base != 0 {
            let end = base as u64 + range as u64;
            t.reserved.insert(base, end);
            t.max_key = t.max_key.max((end - 1) as GLuint);
        }
        base
    }

    /// glDeleteLists: the names [list, list + range) (none when the sum wraps, as Mesa's
    /// unsigned loop bound does).
    pub fn delete_lists(&mut self, list: GLuint, range: GLsizei) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        if range < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        let end = list as u64 + range as u64;
        if end > u32::MAX as u64 || range == 0 {
            return;
        }
        let mut t = self.lists.lists.lists();
        let names: Vec<GLuint> = t
            .lists
            .range(list..end as GLuint)
            .map(|(&k, _)| k)
            .collect();
        for k in names {
            t.lists.remove(&k);
        }
        t.unreserve(list as u64, end);
    }

    /// glIsList.
    pub fn is_list(&mut self, list: GLuint) -> GLboolean {
        if self.inside_begin_end_else_flush() {
            return GL_FALSE;
        }
        self.lists.lists.lists().exists(list) as GLboolean
    }

    /// glNewList: GL_COMPILE or GL_COMPILE_AND_EXECUTE. While a list is compiled any
    /// glNewList is GL_INVALID_OPERATION (dlist.c save_NewList), before its arguments.
    pub fn new_list(&mut self, list: GLuint, mode: GLenum) {
        if self.lists.compiling() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if self.inside_begin_end_else_flush() {
            return;
        }
        if list == 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.flush_current();
        self.lists.compiling = Some(Compiling {
            name: list,
            mode,
            body: ListBody::default(),
            save_prim: SavePrim::Outside,
            open_block: None,
        });
        self.lists.update_recording();
    }

    /// glEndList. Between glBegin and glEnd of a GL_COMPILE_AND_EXECUTE list it still ends
    /// the list (GL_INVALID_OPERATION recorded, the primitive stays open), as Mesa's
    /// _mesa_EndList; a block the list leaves open is replayed open.
    pub fn end_list(&mut self) {
        if !self.lists.compiling() {
            // Outside list compilation inside glBegin/glEnd: Mesa's BeginEnd no-op.
            self.inside_begin_end_else_flush();
            return self.set_error(GL_INVALID_OPERATION);
        }
        let inside = self.primitive.is_some();
        if inside {
            self.set_error(GL_INVALID_OPERATION);
        } else {
            self.flush_vertices();
        }
        let Some(mut c) = self.lists.compiling.take() else {
            return;
        };
        self.lists.update_recording();
        if let Some(b) = c.open_block.take() {
            c.body.blocks.push((b, c.body.cmds.len() as u32));
        }
        self.lists.lists.lists().insert(c.name, Arc::new(c.body));
    }

    /// glCallList: runs the list's commands (nesting limited to GL_MAX_LIST_NESTING); list 0
    /// is GL_INVALID_VALUE when called directly (not from a list, as Mesa's execute_list).
    pub fn call_list(&mut self, list: GLuint) {
        if self.lists.recording() {
            self.lists.forget_save_state();
            if self
                .lists
                .record_cold(move |c: &mut Context| c.execute_list(list))
            {
                return;
            }
        }
        if list == 0 && !self.in_list_execution() {
            return self.set_error(GL_INVALID_VALUE);
        }
        self.execute_list(list);
    }

    /// Runs list `list` one level deeper.
    fn execute_list(&mut self, list: GLuint) {
        if self.lists.executing >= MAX_LIST_NESTING {
            return;
        }
        if self.lists.executing == 0 {
            self.lists.expansion_left = MAX_LIST_EXPANSION;
        }
        if self.lists.expansion_left == 0 {
            return self.set_error(GL_OUT_OF_MEMORY);
        }
        self.lists.expansion_left -= 1;
        let Some(body) = self.lists.lists.lists().lists.get(&list).cloned() else {
            return;
        };
        self.lists.executing += 1;
        self.lists.update_recording();
        let mut i = 0;
        let mut blocks = body.blocks.iter().peekable();
        while i < body.cmds.len() {
            while blocks.peek().is_some_and(|b| (b.0 as usize) < i) {
                blocks.next();
            }
            if let Some(&&(start, end)) = blocks.peek().filter(|b| b.0 as usize == i) {
                if self.primitive.is_some() {
                    // A block replayed inside glBegin/glEnd: Mesa refuses the whole vertex
                    // list ("draw operation inside glBegin/End").
                    self.set_error(GL_INVALID_OPERATION);
                    i = (end as usize).max(start as usize + 1);
                    continue;
                }
            }
            (body.cmds[i])(self);
            i += 1;
        }
        self.lists.executing -= 1;
        self.lists.update_recording();
    }

    /// glCallLists: `ty` is one of the GL_BYTE … GL_4_BYTES name types; names are offset
    /// by glListBase at execution. An empty `lists` (C's NULL) calls nothing.
    pub fn call_lists(&mut self, n: GLsizei, ty: GLenum, lists: &[u8]) {
        if self.lists.recording() {
            self.lists.forget_save_state();
            let bytes = lists.to_vec();
            if self
                .lists
                .record_cold(move |c: &mut Context| c.run_call_lists(n, ty, &bytes))
            {
                return;
            }
        }
        self.run_call_lists(n, ty, lists);
    }

    fn run_call_lists(&mut self, n: GLsizei, ty: GLenum, lists: &[u8]) {
        let size = match ty {
            GL_BYTE | GL_UNSIGNED_BYTE => 1,
            GL_SHORT | GL_UNSIGNED_SHORT | GL_2_BYTES => 2,
            GL_3_BYTES => 3,
            GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_4_BYTES => 4,
            _ => return self.set_error(GL_INVALID_ENUM),
        };
        if n < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        let n = n as usize;
        if n == 0 || lists.len() < n * size {
            return;
        }
        let base = self.lists.base;
        // Mesa adds the name to the base as an int (signed names wrap).
        let names: Vec<GLuint> = lists[..n * size]
            .chunks_exact(size)
            .map(|b| match ty {
                GL_BYTE => b[0] as i8 as i32 as u32,
                GL_UNSIGNED_BYTE => b[0] as u32,
                GL_SHORT => i16::from_ne_bytes([b[0], b[1]]) as i32 as u32,
                GL_UNSIGNED_SHORT => u16::from_ne_bytes([b[0], b[1]]) as u32,
                GL_INT | GL_UNSIGNED_INT => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
                GL_FLOAT => {
                    let f = f32::from_ne_bytes([b[0], b[1], b[2], b[3]]);
                    crate::convert::c_to_i32(f as f64) as u32
                }
                GL_2_BYTES => (b[0] as u32) << 8 | b[1] as u32,
                GL_3_BYTES => (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32,
                _ => u32::from_be_bytes([b[0], b[1], b[2], b[3]]),
            })
            .collect();
        for name in names {
            self.execute_list(base.wrapping_add(name));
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
    /// dlist.c's _mesa_compile_error: while a list is compiled `e` is stored in it (raised
    /// each time the list is called) and raised now unless the list is GL_COMPILE; outside
    /// compilation it is raised now.
    pub fn compile_error(&mut self, e: GLenum) {
        if self.lists.recording()
            && self
                .lists
                .record_cold(move |c: &mut Context| c.set_error(e))
        {
            return;
        }
        self.set_error(e);
    }

    /// True while a display list is being compiled (GL_COMPILE or GL_COMPILE_AND_EXECUTE).
    pub fn list_compiling(&self) -> bool {
        self.lists.compiling()
    }

    pub(crate) fn list_state(&self) -> (GLuint, GLenum) {
        match &self.lists.compiling {
            Some(c) => (c.name, c.mode),
            None => (0, 0),
        }
    }

    /// glRect compiled into a list inside a compiled glBegin/glEnd: Mesa's save_Rectf starts
    /// its GL_QUADS primitive over the open one, whose vertices are then never drawn; the list
    /// records the dropping of the open primitive. In GL_COMPILE_AND_EXECUTE the executed
    /// primitive loses its vertices but keeps its mode, and the rectangle's four vertices join
    /// it (probed: GL_TRIANGLES draws the rectangle's first three).
    pub(crate) fn record_rect_over_open_block(&mut self) {
        if !self.lists.compiling_inside_block() {
            return;
        }
        self.lists.abandon_block();
        let drop_open = |c: &mut Context| {
            c.primitive = None;
        };
        if !self.lists.record_cold(drop_open) {
            if let Some(p) = &mut self.primitive {
                p.vertices = crate::assembly::Verts::new(Vec::new(), p.vertices.is_wide());
                p.attribs.clear();
                p.edge_flags.clear();
            }
        }
    }
}
