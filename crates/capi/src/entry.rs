//! The C-ABI boundary shared by every GL entry point: the calling thread's current context,
//! panic containment, pointer marshalling and the "missing" stub (GL 2.1 §2.5 errors).

use std::cell::Cell;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{fence, AtomicBool, AtomicPtr, AtomicUsize, Ordering};
use std::sync::Mutex;

use gl::{GLenum, GL_INVALID_OPERATION, GL_INVALID_VALUE};

use crate::osmesa::OsContext;

thread_local! {
    /// The calling thread's current context (OSMesaMakeCurrent), or null.
    static CURRENT: Cell<*mut OsContext> = const { Cell::new(std::ptr::null_mut()) };
}

/// The threads with a current context, as (thread, context), kept with `CURRENT`: while exactly
/// one thread has one (nearly every program) its entry points find it through `SOLE_*` without
/// the thread-local look-up (`__tls_get_addr` in a shared library, once per glVertex call).
static HOLDERS: Mutex<Vec<(usize, usize)>> = Mutex::new(Vec::new());
/// That one thread (0 when none or several have a context) and its context, published as a
/// sequence lock: `SOLE_SEQ` is odd while they change, and a reader that sees it change uses
/// the thread-local instead.
static SOLE_SEQ: AtomicUsize = AtomicUsize::new(0);
static SOLE_THREAD: AtomicUsize = AtomicUsize::new(0);
static SOLE_CTX: AtomicPtr<OsContext> = AtomicPtr::new(std::ptr::null_mut());

/// Removes a thread's entry from `HOLDERS` when it exits with a context current (its thread
/// identity may be reused by a later thread).
struct HolderExit;

impl Drop for HolderExit {
    fn drop(&mut self) {
        update_holders(|h| h.retain(|&(t, _)| t != thread_key()));
    }
}

thread_local! {
    static HOLDER_EXIT: HolderExit = const { HolderExit };
}

/// A non-zero identity of the calling thread, unique among live threads, read without a
/// thread-local look-up.
#[inline(always)]
fn thread_key() -> usize {
    #[cfg(all(target_arch = "x86_64", target_os = "linux"))]
    {
        let tp: usize;
        // SAFETY: on x86-64 Linux (glibc and musl alike, as the TLS ABI requires) the word at
        // %fs:0 is the thread pointer itself, the address of the thread's control block; the
        // read has no side effects.
        unsafe {
            std::arch::asm!(
                "mov {}, qword ptr fs:[0]",
                out(reg) tp,
                options(nostack, readonly, preserves_flags, pure)
            );
        }
        tp
    }
    #[cfg(not(all(target_arch = "x86_64", target_os = "linux")))]
    {
        extern "C" {
            fn pthread_self() -> usize;
        }
        // SAFETY: pthread_self has no preconditions and always succeeds.
        unsafe { pthread_self() }
    }
}

/// Set in a child process after fork(): the fast path is off for good there (other threads'
/// entries are stale and `HOLDERS` may have been locked by a thread that no longer exists).
static FORKED: AtomicBool = AtomicBool::new(false);

/// pthread_atfork's child handler: turns the fast path off (async-signal-safe: atomic stores).
extern "C" fn forked_child() {
    FORKED.store(true, Ordering::SeqCst);
    SOLE_THREAD.store(0, Ordering::SeqCst);
}

/// Changes `HOLDERS` with `f` and publishes the sole holder, if any.
fn update_holders(f: impl FnOnce(&mut Vec<(usize, usize)>)) {
    static AT_FORK: std::sync::Once = std::sync::Once::new();
    AT_FORK.call_once(|| {
        extern "C" {
            fn pthread_atfork(
                prepare: Option<extern "C" fn()>,
                parent: Option<extern "C" fn()>,
                child: Option<extern "C" fn()>,
            ) -> i32;
        }
        // SAFETY: registers a handler that only stores to atomics; the handlers stay valid for
        // the life of the process (the library is never unloaded while in use).
        unsafe { pthread_atfork(None, None, Some(forked_child)) };
    });
    if FORKED.load(Ordering::SeqCst) {
        return;
    }
    let mut h = HOLDERS.lock().unwrap_or_else(|e| e.into_inner());
    f(&mut h);
    let (t, c) = match h.as_slice() {
        [(t, c)] => (*t, *c as *mut OsContext),
        _ => (0, std::ptr::null_mut()),
    };
    // Writers are serialised by the lock.
    SOLE_SEQ.fetch_add(1, Ordering::Relaxed);
    fence(Ordering::Release);
    SOLE_THREAD.store(t, Ordering::Relaxed);
    SOLE_CTX.store(c, Ordering::Relaxed);
    SOLE_SEQ.fetch_add(1, Ordering::Release);
}

/// The current context of this thread, or null.
#[inline(always)]
pub fn current() -> *mut OsContext {
    let seq = SOLE_SEQ.load(Ordering::Acquire);
    if seq & 1 == 0 && SOLE_THREAD.load(Ordering::Relaxed) == thread_key() {
        let c = SOLE_CTX.load(Ordering::Relaxed);
        fence(Ordering::Acquire);
        if SOLE_SEQ.load(Ordering::Relaxed) == seq {
            return c;
        }
    }
    CURRENT.with(|c| c.get())
}

/// Makes `ctx` (or nothing) current on this thread.
pub fn set_current(ctx: *mut OsContext) {
    CURRENT.with(|c| c.set(ctx));
    // Registers the clean-up at thread exit; a thread already exiting (its thread-locals being
    // destroyed) is left to the thread-local alone.
    let listed = !ctx.is_null() && HOLDER_EXIT.try_with(|_| {}).is_ok();
    let me = thread_key();
    update_holders(|h| {
        h.retain(|&(t, _)| t != me);
        if listed {
            h.push((me, ctx as usize));
        }
    });
}

/// Forgets `ctx` as any thread's current context for the fast path (OSMesaDestroyContext).
pub fn forget_context(ctx: *mut OsContext) {
    update_holders(|h| h.retain(|&(_, c)| c != ctx as usize));
}

/// Runs `f` on the current context. With no current context the call is a no-op returning the
/// default value. An `Err(e)` from `f` records `e`; a panic records GL_INVALID_OPERATION and
/// never unwinds into C.
///
/// Inlined into each entry point (glVertex3f and the like are called hundreds of thousands of
/// times a frame); the panic report is out of line.
#[inline(always)]
pub fn call<R: Default, F: FnOnce(&mut OsContext) -> Result<R, GLenum>>(name: &str, f: F) -> R {
    let p = current();
    if p.is_null() {
        return R::default();
    }
    // SAFETY: `p` came from OSMesaCreateContext (a leaked Box) and is current on this thread
    // only; OSMesaDestroyContext clears it from the thread that destroys it. GL entry points
    // do not re-enter each other, so this is the only live reference.
    let ctx = unsafe { &mut *p };
    match catch_unwind(AssertUnwindSafe(|| f(ctx))) {
        Ok(Ok(r)) => r,
        Ok(Err(e)) => {
            record(p, e);
            R::default()
        }
        Err(panic) => {
            internal_error(p, name, panic);
            R::default()
        }
    }
}

/// True, with GL_INVALID_OPERATION recorded, when the current context is between glBegin and
/// glEnd outside list compilation: the calling entry point must do nothing (Mesa's BeginEnd
/// dispatch table of no-ops; gl::Context::begin_end_nop).
#[inline]
pub fn begin_end_nop() -> bool {
    let p = current();
    if p.is_null() {
        return false;
    }
    // SAFETY: as in `call`: the current context, referenced only here for this check.
    let ctx = unsafe { &mut *p };
    ctx.gl.as_mut().is_some_and(|g| g.begin_end_nop())
}

/// The value an entry point returns when it does nothing: 0, GL_FALSE or NULL.
pub trait Nop {
    fn nop() -> Self;
}
impl Nop for () {
    fn nop() {}
}
macro_rules! nop_zero {
    ($($t:ty),*) => { $(impl Nop for $t { fn nop() -> $t { 0 } })* };
}
nop_zero!(u8, u32, i32);
impl<T> Nop for *const T {
    fn nop() -> Self {
        std::ptr::null()
    }
}
impl<T> Nop for *mut T {
    fn nop() -> Self {
        std::ptr::null_mut()
    }
}

/// A panic inside an entry point: reported on stderr, GL_INVALID_OPERATION recorded.
#[cold]
#[inline(never)]
fn internal_error(p: *mut OsContext, name: &str, panic: Box<dyn std::any::Any + Send>) {
    let msg = panic
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_default();
    if !quiet() {
        eprintln!("fixedgl: internal error in {name}: {msg}; GL_INVALID_OPERATION recorded");
    }
    record(p, GL_INVALID_OPERATION);
}

fn record(p: *mut OsContext, e: GLenum) {
    // SAFETY: as in `call`; the closure's borrow has ended.
    unsafe { (*p).record_error(e) };
}

/// FIXEDGL_QUIET=1 silences fixedgl's stderr notes.
pub fn quiet() -> bool {
    static Q: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *Q.get_or_init(|| std::env::var("FIXEDGL_QUIET").is_ok_and(|v| v == "1"))
}

static WARNED: Mutex<Vec<&'static str>> = Mutex::new(Vec::new());

/// Entry points GL 2.1 §5.4 (and Mesa's dlist.c) execute at once even while a list is
/// compiled: the queries, name generation and deletion, and the client-side state.
fn executes_immediately(name: &str) -> bool {
    let n = name.strip_prefix("gl").unwrap_or(name);
    ["Get", "Is", "Gen", "Delete"]
        .iter()
        .any(|p| n.starts_with(p))
        || n.ends_with("Pointer")
        || matches!(
            n,
            "AreTexturesResident"
                | "ClientActiveTexture"
                | "BindBuffer"
                | "BufferData"
                | "BufferSubData"
                | "MapBuffer"
                | "UnmapBuffer"
        )
}

/// The body of an entry point the core does not implement: records GL_INVALID_OPERATION and
/// names the function on stderr the first time it is called. A command Mesa compiles into a
/// display list is compiled as that error (raised when the list runs, and at once under
/// GL_COMPILE_AND_EXECUTE), as Mesa raises nothing at compile time.
pub fn missing<R: Default>(name: &'static str) -> R {
    if current().is_null() {
        return R::default();
    }
    if !quiet() {
        let mut w = WARNED.lock().unwrap_or_else(|e| e.into_inner());
        if !w.contains(&name) {
            w.push(name);
            eprintln!("fixedgl: {name} is not implemented; GL_INVALID_OPERATION recorded");
        }
    }
    if !executes_immediately(name) && call(name, |c| Ok(c.core()?.list_compiling())) {
        call(name, |c| {
            c.core()?.compile_error(GL_INVALID_OPERATION);
            Ok(())
        });
        return R::default();
    }
    record(current(), GL_INVALID_OPERATION);
    R::default()
}

/// Printed once per process when a C program first calls into an unfinished piece of fixedgl.
pub fn note_once(flag: &AtomicBool, msg: &str) {
    if !quiet() && !flag.swap(true, Ordering::Relaxed) {
        eprintln!("fixedgl: {msg}");
    }
}

/// Reads the `N` values a fixed-size vector form (glVertex3fv, glLoadMatrixf, …) points at.
///
/// # Safety
/// `p` is null or points at `N` readable values of `T` (any alignment).
pub unsafe fn array<T: Copy, const N: usize>(p: *const T) -> Result<[T; N], GLenum> {
    if p.is_null() {
        return Err(GL_INVALID_VALUE);
    }
    // SAFETY: non-null and, by the GL signature, `N` values long.
    Ok(unsafe { std::ptr::read_unaligned(p as *const [T; N]) })
}

/// Copies the `n` values of a pname-sized (or count-sized) input array.
///
/// # Safety
/// `p` is null or points at `n` readable values of `T`.
pub unsafe fn slice_in<T: Copy>(p: *const T, n: usize) -> Result<Vec<T>, GLenum> {
    if p.is_null() {
        return Err(GL_INVALID_VALUE);
    }
    // SAFETY: non-null and `n` values long by the GL signature; read one by one, unaligned.
    Ok((0..n)
        .map(|i| unsafe { std::ptr::read_unaligned(p.add(i)) })
        .collect())
}

/// A buffer for the `n` values a glGet-style call writes to `p`, holding the caller's current
/// values, so that a call that fails (or writes fewer values) leaves the caller's array as it
/// was, as Mesa does.
///
/// # Safety
/// `p` is null or points at `n` readable and writable values of `T`.
pub unsafe fn out_buf<T: Copy + Default>(p: *mut T, n: usize) -> Result<Vec<T>, GLenum> {
    if p.is_null() {
        return Err(GL_INVALID_VALUE);
    }
    // SAFETY: non-null and `n` values long by the GL signature; read one by one, unaligned.
    Ok((0..n)
        .map(|i| unsafe { std::ptr::read_unaligned(p.add(i)) })
        .collect())
}

/// Copies `v` out to the caller's array.
///
/// # Safety
/// `p` points at `v.len()` writable values of `T`.
pub unsafe fn write_out<T: Copy>(p: *mut T, v: &[T]) {
    for (i, x) in v.iter().enumerate() {
        // SAFETY: `p` has room for `v.len()` values (the GL signature of the glGet call).
        unsafe { std::ptr::write_unaligned(p.add(i), *x) };
    }
}

/// Conversion of a core method's result to the C return type.
pub trait IntoC<T> {
    fn into_c(self) -> T;
}
impl IntoC<()> for () {
    fn into_c(self) {}
}
impl IntoC<u8> for bool {
    fn into_c(self) -> u8 {
        self as u8
    }
}
macro_rules! same {
    ($($t:ty),*) => { $(impl IntoC<$t> for $t { fn into_c(self) -> $t { self } })* };
}
same!(u8, u32, i32);

/// Integer colour/normal components to float (mesa-behaviour.md §3): unsigned c / (2^b − 1),
/// signed (2c + 1) / (2^b − 1).
pub trait Norm {
    fn unorm(self) -> f32;
    fn snorm(self) -> f32;
}
macro_rules! norm {
    ($($t:ty),*) => { $(impl Norm for $t {
        fn unorm(self) -> f32 { (self as f64 / <$t>::MAX as f64) as f32 }
        fn snorm(self) -> f32 {
            ((2.0 * self as f64 + 1.0) / ((<$t>::MAX as f64) * 2.0 + 1.0)) as f32
        }
    })* };
}
norm!(u8, u16, u32, i8, i16, i32);

/// Argument values for [`crate::call_every_entry_point`]: one number (converted to each
/// parameter's type) and one pointer for every pointer parameter.
#[doc(hidden)]
pub trait SmokeArg {
    fn num<T: FromSmoke>(&self) -> T;
    fn ptr<T: FromSmokePtr>(&self) -> T;
}

#[doc(hidden)]
pub trait FromSmoke {
    fn from_i64(v: i64) -> Self;
}
macro_rules! from_smoke {
    ($($t:ty),*) => { $(impl FromSmoke for $t { fn from_i64(v: i64) -> Self { v as $t } })* };
}
from_smoke!(i8, u8, i16, u16, i32, u32, isize, f32, f64);

#[doc(hidden)]
pub trait FromSmokePtr {
    fn from_addr(a: usize) -> Self;
}
impl<T> FromSmokePtr for *const T {
    fn from_addr(a: usize) -> Self {
        a as *const T
    }
}
impl<T> FromSmokePtr for *mut T {
    fn from_addr(a: usize) -> Self {
        a as *mut T
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A context pointer for the bookkeeping only (never dereferenced here).
    fn fake(n: usize) -> *mut OsContext {
        (n * 64) as *mut OsContext
    }

    #[test]
    fn each_thread_finds_only_its_own_current_context() {
        // One thread with a context (the fast path), a second thread with none, then with
        // its own (the thread-local path), then gone without releasing it.
        let a = fake(1);
        set_current(a);
        assert_eq!(current(), a);
        std::thread::spawn(|| assert!(current().is_null(), "another thread's context"))
            .join()
            .unwrap();
        std::thread::spawn(|| {
            let b = fake(2);
            set_current(b);
            assert_eq!(current(), b);
            // Exits with b current.
        })
        .join()
        .unwrap();
        assert_eq!(current(), a);
        // The exited thread's entry is gone: a new thread (perhaps with its identity) has none.
        std::thread::spawn(|| assert!(current().is_null(), "an exited thread's context"))
            .join()
            .unwrap();
        forget_context(a);
        assert_eq!(current(), a, "the thread-local still holds it");
        set_current(std::ptr::null_mut());
        assert!(current().is_null());
    }
}
