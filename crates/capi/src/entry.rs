//! The C-ABI boundary shared by every GL entry point: the calling thread's current context,
//! panic containment, pointer marshalling and the "missing" stub (GL 2.1 §2.5 errors).

use std::cell::Cell;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

use gl::{GLenum, GL_INVALID_OPERATION, GL_INVALID_VALUE};

use crate::osmesa::OsContext;

thread_local! {
    /// The calling thread's current context (OSMesaMakeCurrent), or null.
    static CURRENT: Cell<*mut OsContext> = const { Cell::new(std::ptr::null_mut()) };
}

/// The current context of this thread, or null.
pub fn current() -> *mut OsContext {
    CURRENT.with(|c| c.get())
}

/// Makes `ctx` (or nothing) current on this thread.
pub fn set_current(ctx: *mut OsContext) {
    CURRENT.with(|c| c.set(ctx));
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

/// The body of an entry point the core does not implement: records GL_INVALID_OPERATION and
/// names the function on stderr the first time it is called.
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
