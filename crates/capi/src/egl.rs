//! Headless EGL 1.5 (the EGL 1.5 specification, errors as its §3 says): one display, the
//! surfaceless platform (EGL_MESA_platform_surfaceless, also what eglGetDisplay returns),
//! pbuffer surfaces, OpenGL contexts up to 1.5 (EGL_KHR_create_context), surfaceless
//! make-current (EGL_KHR_surfaceless_context) and eglGetProcAddress for every entry point.
//!
//! `libEGL.so.1` (from `cargo xtask dropin`) is a replacement for the system's (glvnd's)
//! libEGL, selected by putting target/dropin first on LD_LIBRARY_PATH. Window and pixmap
//! surfaces, OpenGL ES and EGLImages are not provided; each fails with the EGL error the
//! specification gives for an unsupported request and a note on stderr.

use std::cell::Cell;
use std::ffi::{c_char, c_void, CStr};
use std::sync::atomic::AtomicBool;
use std::sync::{Mutex, MutexGuard, PoisonError};

use crate::entry;
use crate::osmesa::OsContext;
use crate::winsys::{self, Api, Config, Surface, Target};

pub type EGLint = i32;
pub type EGLBoolean = u32;
pub type EGLenum = u32;
pub type EGLAttrib = isize;
pub type EGLDisplay = *mut c_void;
pub type EGLConfig = *mut c_void;
pub type EGLSurface = *mut c_void;
pub type EGLContext = *mut c_void;
pub type EGLSync = *mut c_void;
pub type EGLImage = *mut c_void;

const TRUE: EGLBoolean = 1;
const FALSE: EGLBoolean = 0;

pub const EGL_SUCCESS: EGLint = 0x3000;
pub const EGL_NOT_INITIALIZED: EGLint = 0x3001;
pub const EGL_BAD_ACCESS: EGLint = 0x3002;
pub const EGL_BAD_ALLOC: EGLint = 0x3003;
pub const EGL_BAD_ATTRIBUTE: EGLint = 0x3004;
pub const EGL_BAD_CONFIG: EGLint = 0x3005;
pub const EGL_BAD_CONTEXT: EGLint = 0x3006;
pub const EGL_BAD_CURRENT_SURFACE: EGLint = 0x3007;
pub const EGL_BAD_DISPLAY: EGLint = 0x3008;
pub const EGL_BAD_MATCH: EGLint = 0x3009;
pub const EGL_BAD_NATIVE_PIXMAP: EGLint = 0x300A;
pub const EGL_BAD_NATIVE_WINDOW: EGLint = 0x300B;
pub const EGL_BAD_PARAMETER: EGLint = 0x300C;
pub const EGL_BAD_SURFACE: EGLint = 0x300D;

const EGL_BUFFER_SIZE: EGLint = 0x3020;
const EGL_ALPHA_SIZE: EGLint = 0x3021;
const EGL_BLUE_SIZE: EGLint = 0x3022;
const EGL_GREEN_SIZE: EGLint = 0x3023;
const EGL_RED_SIZE: EGLint = 0x3024;
const EGL_DEPTH_SIZE: EGLint = 0x3025;
const EGL_STENCIL_SIZE: EGLint = 0x3026;
const EGL_CONFIG_CAVEAT: EGLint = 0x3027;
const EGL_CONFIG_ID: EGLint = 0x3028;
const EGL_LEVEL: EGLint = 0x3029;
const EGL_MAX_PBUFFER_HEIGHT: EGLint = 0x302A;
const EGL_MAX_PBUFFER_PIXELS: EGLint = 0x302B;
const EGL_MAX_PBUFFER_WIDTH: EGLint = 0x302C;
const EGL_NATIVE_RENDERABLE: EGLint = 0x302D;
const EGL_NATIVE_VISUAL_ID: EGLint = 0x302E;
const EGL_NATIVE_VISUAL_TYPE: EGLint = 0x302F;
const EGL_SAMPLES: EGLint = 0x3031;
const EGL_SAMPLE_BUFFERS: EGLint = 0x3032;
const EGL_SURFACE_TYPE: EGLint = 0x3033;
const EGL_TRANSPARENT_TYPE: EGLint = 0x3034;
const EGL_TRANSPARENT_BLUE_VALUE: EGLint = 0x3035;
const EGL_TRANSPARENT_GREEN_VALUE: EGLint = 0x3036;
const EGL_TRANSPARENT_RED_VALUE: EGLint = 0x3037;
const EGL_NONE: EGLint = 0x3038;
const EGL_BIND_TO_TEXTURE_RGB: EGLint = 0x3039;
const EGL_BIND_TO_TEXTURE_RGBA: EGLint = 0x303A;
const EGL_MIN_SWAP_INTERVAL: EGLint = 0x303B;
const EGL_MAX_SWAP_INTERVAL: EGLint = 0x303C;
const EGL_LUMINANCE_SIZE: EGLint = 0x303D;
const EGL_ALPHA_MASK_SIZE: EGLint = 0x303E;
const EGL_COLOR_BUFFER_TYPE: EGLint = 0x303F;
const EGL_RENDERABLE_TYPE: EGLint = 0x3040;
const EGL_MATCH_NATIVE_PIXMAP: EGLint = 0x3041;
const EGL_CONFORMANT: EGLint = 0x3042;
const EGL_DONT_CARE: EGLint = -1;
const EGL_RGB_BUFFER: EGLint = 0x308E;
const EGL_PBUFFER_BIT: EGLint = 0x1;
const EGL_OPENGL_BIT: EGLint = 0x8;

const EGL_VENDOR: EGLint = 0x3053;
const EGL_VERSION: EGLint = 0x3054;
const EGL_EXTENSIONS: EGLint = 0x3055;
const EGL_CLIENT_APIS: EGLint = 0x308D;

const EGL_HEIGHT: EGLint = 0x3056;
const EGL_WIDTH: EGLint = 0x3057;
const EGL_LARGEST_PBUFFER: EGLint = 0x3058;
const EGL_DRAW: EGLint = 0x3059;
const EGL_READ: EGLint = 0x305A;
const EGL_NO_TEXTURE: EGLint = 0x305C;
const EGL_TEXTURE_FORMAT: EGLint = 0x3080;
const EGL_TEXTURE_TARGET: EGLint = 0x3081;
const EGL_MIPMAP_TEXTURE: EGLint = 0x3082;
const EGL_MIPMAP_LEVEL: EGLint = 0x3083;
const EGL_BACK_BUFFER: EGLint = 0x3084;
const EGL_RENDER_BUFFER: EGLint = 0x3086;
const EGL_VG_COLORSPACE: EGLint = 0x3087;
const EGL_VG_ALPHA_FORMAT: EGLint = 0x3088;
const EGL_VG_COLORSPACE_SRGB: EGLint = 0x3089;
const EGL_GL_COLORSPACE_LINEAR: EGLint = 0x308A;
const EGL_VG_ALPHA_FORMAT_NONPRE: EGLint = 0x308B;
const EGL_HORIZONTAL_RESOLUTION: EGLint = 0x3090;
const EGL_VERTICAL_RESOLUTION: EGLint = 0x3091;
const EGL_PIXEL_ASPECT_RATIO: EGLint = 0x3092;
const EGL_SWAP_BEHAVIOR: EGLint = 0x3093;
const EGL_BUFFER_DESTROYED: EGLint = 0x3095;
const EGL_MULTISAMPLE_RESOLVE: EGLint = 0x3099;
const EGL_MULTISAMPLE_RESOLVE_DEFAULT: EGLint = 0x309A;
const EGL_GL_COLORSPACE: EGLint = 0x309D;
const EGL_UNKNOWN: EGLint = -1;

const EGL_OPENGL_ES_API: EGLenum = 0x30A0;
const EGL_OPENVG_API: EGLenum = 0x30A1;
const EGL_OPENGL_API: EGLenum = 0x30A2;
const EGL_CONTEXT_CLIENT_TYPE: EGLint = 0x3097;
const EGL_CONTEXT_MAJOR_VERSION: EGLint = 0x3098;
const EGL_CONTEXT_MINOR_VERSION: EGLint = 0x30FB;
const EGL_CONTEXT_FLAGS_KHR: EGLint = 0x30FC;
const EGL_CONTEXT_OPENGL_PROFILE_MASK: EGLint = 0x30FD;
const EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY: EGLint = 0x31BD;
const EGL_CONTEXT_OPENGL_DEBUG: EGLint = 0x31B0;
const EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE: EGLint = 0x31B1;
const EGL_CONTEXT_OPENGL_ROBUST_ACCESS: EGLint = 0x31B2;
const EGL_NO_RESET_NOTIFICATION: EGLint = 0x31BE;
const EGL_LOSE_CONTEXT_ON_RESET: EGLint = 0x31BF;
const EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT: EGLint = 0x1;
const EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT: EGLint = 0x2;
const EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR: EGLint = 0x1;
const EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR: EGLint = 0x2;
const EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR: EGLint = 0x4;

const EGL_PLATFORM_SURFACELESS_MESA: EGLenum = 0x31DD;

const EGL_SYNC_PRIOR_COMMANDS_COMPLETE: EGLint = 0x30F0;
const EGL_SYNC_STATUS: EGLint = 0x30F1;
const EGL_SIGNALED: EGLint = 0x30F2;
const EGL_CONDITION_SATISFIED: EGLint = 0x30F6;
const EGL_SYNC_TYPE: EGLint = 0x30F7;
const EGL_SYNC_CONDITION: EGLint = 0x30F8;
const EGL_SYNC_FENCE: EGLenum = 0x30F9;

/// The largest pbuffer side (SWRAST_MAX_WIDTH, as OSMesa).
const MAX_PBUFFER: EGLint = crate::osmesa::MAX_SIZE;

static CLIENT_EXTENSIONS: &CStr = c"EGL_EXT_client_extensions EGL_EXT_platform_base EGL_KHR_client_get_all_proc_addresses EGL_MESA_platform_surfaceless";
static DISPLAY_EXTENSIONS: &CStr = c"EGL_KHR_config_attribs EGL_KHR_create_context EGL_KHR_get_all_proc_addresses EGL_KHR_no_config_context EGL_KHR_surfaceless_context";

thread_local! {
    static ERROR: Cell<EGLint> = const { Cell::new(EGL_SUCCESS) };
    /// eglBindAPI's choice: EGL_NONE until bound, since OpenGL ES is not provided (EGL 1.5 §3.7).
    static API: Cell<EGLenum> = const { Cell::new(EGL_NONE as EGLenum) };
}

fn set_error(e: EGLint) {
    ERROR.with(|c| c.set(e));
}

/// Records `e` and returns `r` (the failure value of the call).
fn fail<R>(e: EGLint, r: R) -> R {
    set_error(e);
    r
}

fn ok<R>(r: R) -> R {
    set_error(EGL_SUCCESS);
    r
}

/// The one display's state.
struct Display {
    initialized: bool,
    contexts: Vec<usize>,
    surfaces: Vec<usize>,
    syncs: Vec<usize>,
}

static DISPLAY: Mutex<Display> = Mutex::new(Display {
    initialized: false,
    contexts: Vec::new(),
    surfaces: Vec::new(),
    syncs: Vec::new(),
});

fn display() -> MutexGuard<'static, Display> {
    DISPLAY.lock().unwrap_or_else(PoisonError::into_inner)
}

/// The display's handle: the address of its state.
fn display_handle() -> EGLDisplay {
    &DISPLAY as *const _ as EGLDisplay
}

/// Checks `dpy`: EGL_BAD_DISPLAY if it is not ours, EGL_NOT_INITIALIZED if not initialized.
fn check_display(dpy: EGLDisplay) -> Result<MutexGuard<'static, Display>, EGLint> {
    if dpy != display_handle() {
        return Err(EGL_BAD_DISPLAY);
    }
    let d = display();
    if !d.initialized {
        return Err(EGL_NOT_INITIALIZED);
    }
    Ok(d)
}

/// The configurations: RGBA8 with each depth/stencil pair, pbuffers only.
fn configs() -> Vec<Config> {
    Config::DEPTH_STENCIL
        .iter()
        .enumerate()
        .map(|(i, &(depth, stencil))| Config {
            id: i as i32 + 1,
            depth,
            stencil,
            double: false,
            visual: None,
        })
        .collect()
}

fn config_of(c: EGLConfig) -> Option<Config> {
    let i = c as usize;
    configs().into_iter().find(|k| k.id as usize == i)
}

fn config_handle(c: &Config) -> EGLConfig {
    c.id as usize as EGLConfig
}

fn config_attrib(c: &Config, attr: EGLint) -> Option<EGLint> {
    let [r, g, b, a] = Config::RGBA_BITS.map(EGLint::from);
    Some(match attr {
        EGL_BUFFER_SIZE => r + g + b + a,
        EGL_RED_SIZE => r,
        EGL_GREEN_SIZE => g,
        EGL_BLUE_SIZE => b,
        EGL_ALPHA_SIZE => a,
        EGL_LUMINANCE_SIZE | EGL_ALPHA_MASK_SIZE => 0,
        EGL_DEPTH_SIZE => c.depth as EGLint,
        EGL_STENCIL_SIZE => c.stencil as EGLint,
        EGL_CONFIG_CAVEAT | EGL_NATIVE_VISUAL_TYPE | EGL_TRANSPARENT_TYPE => EGL_NONE,
        EGL_CONFIG_ID => c.id,
        EGL_LEVEL | EGL_NATIVE_VISUAL_ID | EGL_SAMPLES | EGL_SAMPLE_BUFFERS => 0,
        EGL_TRANSPARENT_RED_VALUE | EGL_TRANSPARENT_GREEN_VALUE | EGL_TRANSPARENT_BLUE_VALUE => 0,
        EGL_MAX_PBUFFER_WIDTH | EGL_MAX_PBUFFER_HEIGHT => MAX_PBUFFER,
        EGL_MAX_PBUFFER_PIXELS => MAX_PBUFFER * MAX_PBUFFER,
        EGL_NATIVE_RENDERABLE | EGL_BIND_TO_TEXTURE_RGB | EGL_BIND_TO_TEXTURE_RGBA => 0,
        EGL_MIN_SWAP_INTERVAL => 0,
        EGL_MAX_SWAP_INTERVAL => 1,
        EGL_COLOR_BUFFER_TYPE => EGL_RGB_BUFFER,
        EGL_SURFACE_TYPE => EGL_PBUFFER_BIT,
        EGL_RENDERABLE_TYPE | EGL_CONFORMANT => EGL_OPENGL_BIT,
        _ => return None,
    })
}

/// How eglChooseConfig compares an attribute (EGL 1.5 Table 3.4).
#[derive(Clone, Copy, PartialEq)]
enum Match {
    AtLeast,
    Exact,
    Mask,
    Ignored,
}

/// (attribute, default, criterion) for every attribute eglChooseConfig accepts.
const CHOOSE: &[(EGLint, EGLint, Match)] = &[
    (EGL_BUFFER_SIZE, 0, Match::AtLeast),
    (EGL_RED_SIZE, 0, Match::AtLeast),
    (EGL_GREEN_SIZE, 0, Match::AtLeast),
    (EGL_BLUE_SIZE, 0, Match::AtLeast),
    (EGL_LUMINANCE_SIZE, 0, Match::AtLeast),
    (EGL_ALPHA_SIZE, 0, Match::AtLeast),
    (EGL_ALPHA_MASK_SIZE, 0, Match::AtLeast),
    (EGL_BIND_TO_TEXTURE_RGB, EGL_DONT_CARE, Match::Exact),
    (EGL_BIND_TO_TEXTURE_RGBA, EGL_DONT_CARE, Match::Exact),
    (EGL_COLOR_BUFFER_TYPE, EGL_RGB_BUFFER, Match::Exact),
    (EGL_CONFIG_CAVEAT, EGL_DONT_CARE, Match::Exact),
    (EGL_CONFIG_ID, EGL_DONT_CARE, Match::Exact),
    (EGL_CONFORMANT, 0, Match::Mask),
    (EGL_DEPTH_SIZE, 0, Match::AtLeast),
    (EGL_LEVEL, 0, Match::Exact),
    (EGL_MATCH_NATIVE_PIXMAP, EGL_NONE, Match::Ignored),
    (EGL_MAX_SWAP_INTERVAL, EGL_DONT_CARE, Match::Exact),
    (EGL_MIN_SWAP_INTERVAL, EGL_DONT_CARE, Match::Exact),
    (EGL_NATIVE_RENDERABLE, EGL_DONT_CARE, Match::Exact),
    (EGL_NATIVE_VISUAL_TYPE, EGL_DONT_CARE, Match::Exact),
    (EGL_RENDERABLE_TYPE, 0x1, Match::Mask),
    (EGL_SAMPLE_BUFFERS, 0, Match::AtLeast),
    (EGL_SAMPLES, 0, Match::AtLeast),
    (EGL_STENCIL_SIZE, 0, Match::AtLeast),
    (EGL_SURFACE_TYPE, 0x4, Match::Mask),
    (EGL_TRANSPARENT_TYPE, EGL_NONE, Match::Exact),
    (EGL_TRANSPARENT_RED_VALUE, EGL_DONT_CARE, Match::Exact),
    (EGL_TRANSPARENT_GREEN_VALUE, EGL_DONT_CARE, Match::Exact),
    (EGL_TRANSPARENT_BLUE_VALUE, EGL_DONT_CARE, Match::Exact),
    (EGL_MAX_PBUFFER_WIDTH, 0, Match::Ignored),
    (EGL_MAX_PBUFFER_HEIGHT, 0, Match::Ignored),
    (EGL_MAX_PBUFFER_PIXELS, 0, Match::Ignored),
    (EGL_NATIVE_VISUAL_ID, 0, Match::Ignored),
];

/// The requested values (defaults filled in), or EGL_BAD_ATTRIBUTE.
///
/// # Safety
/// `list` is null or an EGL_NONE-terminated attribute list.
unsafe fn parse_choose(list: *const EGLint) -> Result<Vec<EGLint>, EGLint> {
    let mut want: Vec<EGLint> = CHOOSE.iter().map(|c| c.1).collect();
    // SAFETY: per the contract.
    for (name, value) in unsafe { pairs(list) } {
        let Some(i) = CHOOSE.iter().position(|c| c.0 == name) else {
            return Err(EGL_BAD_ATTRIBUTE);
        };
        want[i] = value;
    }
    Ok(want)
}

/// The (name, value) pairs of an EGL_NONE-terminated list.
///
/// # Safety
/// `list` is null or an EGL_NONE-terminated list of pairs.
unsafe fn pairs<T: Copy + Into<i64>>(list: *const T) -> Vec<(EGLint, EGLint)> {
    let mut v = Vec::new();
    if list.is_null() {
        return v;
    }
    let mut i = 0;
    loop {
        // SAFETY: the list is terminated by EGL_NONE; a name other than it has a value.
        let name: i64 = unsafe { *list.add(i) }.into();
        if name == EGL_NONE as i64 {
            return v;
        }
        // SAFETY: as above.
        let value: i64 = unsafe { *list.add(i + 1) }.into();
        v.push((name as EGLint, value as EGLint));
        i += 2;
    }
}

fn matches(c: &Config, want: &[EGLint]) -> bool {
    let id_i = CHOOSE
        .iter()
        .position(|x| x.0 == EGL_CONFIG_ID)
        .expect("listed");
    if want[id_i] != EGL_DONT_CARE {
        return c.id == want[id_i];
    }
    CHOOSE.iter().zip(want).all(|(&(attr, _, how), &w)| {
        if w == EGL_DONT_CARE || how == Match::Ignored {
            return true;
        }
        let have = config_attrib(c, attr).unwrap_or(0);
        match how {
            Match::AtLeast => have >= w,
            Match::Exact => have == w,
            Match::Mask => have & w == w,
            Match::Ignored => true,
        }
    })
}

/// The sort key of EGL 1.5 §3.4.1.2 for a config, given the request.
fn sort_key(c: &Config, want: &[EGLint]) -> (i64, i64, i64, i64, i64, i64) {
    let get = |a| config_attrib(c, a).unwrap_or(0) as i64;
    let wanted = |a: EGLint| {
        let i = CHOOSE.iter().position(|x| x.0 == a).expect("listed");
        want[i] != 0 && want[i] != EGL_DONT_CARE
    };
    let color: i64 = [EGL_RED_SIZE, EGL_GREEN_SIZE, EGL_BLUE_SIZE, EGL_ALPHA_SIZE]
        .iter()
        .filter(|&&a| wanted(a))
        .map(|&a| get(a))
        .sum();
    (
        -color,
        get(EGL_BUFFER_SIZE),
        get(EGL_DEPTH_SIZE),
        get(EGL_STENCIL_SIZE),
        get(EGL_ALPHA_MASK_SIZE),
        c.id as i64,
    )
}

static NO_WINDOWS: AtomicBool = AtomicBool::new(false);

fn note_no_windows() {
    entry::note_once(
        &NO_WINDOWS,
        "fixedgl's EGL is headless: window and pixmap surfaces are not provided (EGL_BAD_MATCH); use pbuffers, or GLX for X11 windows",
    );
}

// ---- entry points ----

#[no_mangle]
pub extern "C" fn eglGetError() -> EGLint {
    ERROR.with(|c| c.replace(EGL_SUCCESS))
}

#[no_mangle]
pub extern "C" fn eglGetDisplay(_native: *mut c_void) -> EGLDisplay {
    ok(display_handle())
}

fn platform_display(platform: EGLenum, native: *mut c_void) -> EGLDisplay {
    if platform != EGL_PLATFORM_SURFACELESS_MESA {
        static NOTE: AtomicBool = AtomicBool::new(false);
        entry::note_once(
            &NOTE,
            &format!("EGL platform 0x{platform:x} is not provided: fixedgl's EGL offers EGL_PLATFORM_SURFACELESS_MESA only"),
        );
        return fail(EGL_BAD_PARAMETER, std::ptr::null_mut());
    }
    if !native.is_null() {
        return fail(EGL_BAD_PARAMETER, std::ptr::null_mut());
    }
    ok(display_handle())
}

/// # Safety
/// `attribs` is null or an EGL_NONE-terminated list.
#[no_mangle]
pub unsafe extern "C" fn eglGetPlatformDisplay(
    platform: EGLenum,
    native: *mut c_void,
    attribs: *const EGLAttrib,
) -> EGLDisplay {
    // SAFETY: per the contract.
    if !unsafe { pairs(attribs as *const i64) }.is_empty() {
        return fail(EGL_BAD_ATTRIBUTE, std::ptr::null_mut());
    }
    platform_display(platform, native)
}

/// # Safety
/// `attribs` is null or an EGL_NONE-terminated list.
#[no_mangle]
pub unsafe extern "C" fn eglGetPlatformDisplayEXT(
    platform: EGLenum,
    native: *mut c_void,
    attribs: *const EGLint,
) -> EGLDisplay {
    // SAFETY: per the contract.
    if !unsafe { pairs(attribs) }.is_empty() {
        return fail(EGL_BAD_ATTRIBUTE, std::ptr::null_mut());
    }
    platform_display(platform, native)
}

/// # Safety
/// `major`/`minor` are null or writable.
#[no_mangle]
pub unsafe extern "C" fn eglInitialize(
    dpy: EGLDisplay,
    major: *mut EGLint,
    minor: *mut EGLint,
) -> EGLBoolean {
    if dpy != display_handle() {
        return fail(EGL_BAD_DISPLAY, FALSE);
    }
    display().initialized = true;
    // SAFETY: null or writable per the contract.
    unsafe {
        if !major.is_null() {
            *major = 1;
        }
        if !minor.is_null() {
            *minor = 5;
        }
    }
    ok(TRUE)
}

/// A context or surface destroyed while bound is freed now: its handle is no longer valid.
pub(crate) fn freed(handle: usize) {
    let mut d = display();
    d.contexts.retain(|&c| c != handle);
    d.surfaces.retain(|&s| s != handle);
}

#[no_mangle]
pub extern "C" fn eglTerminate(dpy: EGLDisplay) -> EGLBoolean {
    if dpy != display_handle() {
        return fail(EGL_BAD_DISPLAY, FALSE);
    }
    let (contexts, surfaces) = {
        let mut d = display();
        d.initialized = false;
        for s in std::mem::take(&mut d.syncs) {
            // SAFETY: from Box::into_raw in eglCreateSync, removed from the list once.
            drop(unsafe { Box::from_raw(s as *mut u8) });
        }
        (
            std::mem::take(&mut d.contexts),
            std::mem::take(&mut d.surfaces),
        )
    };
    // Handles become invalid; objects current on a thread live until released (§3.2).
    for c in contexts {
        // SAFETY: a live context of this display, out of its list.
        unsafe { winsys::destroy_context(c as *mut OsContext) };
    }
    for s in surfaces {
        // SAFETY: a live surface of this display, out of its list.
        unsafe { winsys::destroy_surface(s as *mut Surface) };
    }
    ok(TRUE)
}

#[no_mangle]
pub extern "C" fn eglQueryString(dpy: EGLDisplay, name: EGLint) -> *const c_char {
    if dpy.is_null() {
        return match name {
            EGL_EXTENSIONS => ok(CLIENT_EXTENSIONS.as_ptr()),
            EGL_VERSION => ok(c"1.5 fixedgl".as_ptr()),
            _ => fail(EGL_BAD_DISPLAY, std::ptr::null()),
        };
    }
    if let Err(e) = check_display(dpy) {
        return fail(e, std::ptr::null());
    }
    match name {
        EGL_VENDOR => ok(c"fixedgl".as_ptr()),
        EGL_VERSION => ok(c"1.5 fixedgl".as_ptr()),
        EGL_EXTENSIONS => ok(DISPLAY_EXTENSIONS.as_ptr()),
        EGL_CLIENT_APIS => ok(c"OpenGL".as_ptr()),
        _ => fail(EGL_BAD_PARAMETER, std::ptr::null()),
    }
}

/// Writes up to `size` handles of `list` to `out` (when not null) and the count to `n`.
///
/// # Safety
/// `out` is null or has room for `size` handles; `n` is writable.
unsafe fn write_configs(list: &[Config], out: *mut EGLConfig, size: EGLint, n: *mut EGLint) {
    let count = if out.is_null() {
        list.len()
    } else {
        list.len().min(size.max(0) as usize)
    };
    // SAFETY: per the contract.
    unsafe {
        if !out.is_null() {
            for (i, c) in list.iter().take(count).enumerate() {
                *out.add(i) = config_handle(c);
            }
        }
        *n = count as EGLint;
    }
}

/// # Safety
/// `configs` is null or has room for `size` handles; `n` is null or writable.
#[no_mangle]
pub unsafe extern "C" fn eglGetConfigs(
    dpy: EGLDisplay,
    out: *mut EGLConfig,
    size: EGLint,
    n: *mut EGLint,
) -> EGLBoolean {
    if let Err(e) = check_display(dpy) {
        return fail(e, FALSE);
    }
    if n.is_null() {
        return fail(EGL_BAD_PARAMETER, FALSE);
    }
    // SAFETY: per the contract.
    unsafe { write_configs(&configs(), out, size, n) };
    ok(TRUE)
}

/// # Safety
/// `attribs` is null or EGL_NONE-terminated; `out` null or room for `size`; `n` null or writable.
#[no_mangle]
pub unsafe extern "C" fn eglChooseConfig(
    dpy: EGLDisplay,
    attribs: *const EGLint,
    out: *mut EGLConfig,
    size: EGLint,
    n: *mut EGLint,
) -> EGLBoolean {
    if let Err(e) = check_display(dpy) {
        return fail(e, FALSE);
    }
    if n.is_null() {
        return fail(EGL_BAD_PARAMETER, FALSE);
    }
    // SAFETY: per the contract.
    let want = match unsafe { parse_choose(attribs) } {
        Ok(w) => w,
        Err(e) => return fail(e, FALSE),
    };
    let mut list: Vec<Config> = configs()
        .into_iter()
        .filter(|c| matches(c, &want))
        .collect();
    list.sort_by_key(|c| sort_key(c, &want));
    // SAFETY: per the contract.
    unsafe { write_configs(&list, out, size, n) };
    ok(TRUE)
}

/// # Safety
/// `value` is null or writable.
#[no_mangle]
pub unsafe extern "C" fn eglGetConfigAttrib(
    dpy: EGLDisplay,
    config: EGLConfig,
    attr: EGLint,
    value: *mut EGLint,
) -> EGLBoolean {
    if let Err(e) = check_display(dpy) {
        return fail(e, FALSE);
    }
    let Some(c) = config_of(config) else {
        return fail(EGL_BAD_CONFIG, FALSE);
    };
    let Some(v) = config_attrib(&c, attr) else {
        return fail(EGL_BAD_ATTRIBUTE, FALSE);
    };
    if value.is_null() {
        return fail(EGL_BAD_PARAMETER, FALSE);
    }
    // SAFETY: checked non-null.
    unsafe { *value = v };
    ok(TRUE)
}

fn window_surface(dpy: EGLDisplay, config: EGLConfig) -> EGLSurface {
    if let Err(e) = check_display(dpy) {
        return fail(e, std::ptr::null_mut());
    }
    if config_of(config).is_none() {
        return fail(EGL_BAD_CONFIG, std::ptr::null_mut());
    }
    note_no_windows();
    // No config has EGL_WINDOW_BIT / EGL_PIXMAP_BIT (§3.5.1, §3.5.4).
    fail(EGL_BAD_MATCH, std::ptr::null_mut())
}

#[no_mangle]
pub extern "C" fn eglCreateWindowSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    _win: usize,
    _attribs: *const EGLint,
) -> EGLSurface {
    window_surface(dpy, config)
}

#[no_mangle]
pub extern "C" fn eglCreatePlatformWindowSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    _win: *mut c_void,
    _attribs: *const EGLAttrib,
) -> EGLSurface {
    window_surface(dpy, config)
}

#[no_mangle]
pub extern "C" fn eglCreatePixmapSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    _pixmap: usize,
    _attribs: *const EGLint,
) -> EGLSurface {
    window_surface(dpy, config)
}

#[no_mangle]
pub extern "C" fn eglCreatePlatformPixmapSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    _pixmap: *mut c_void,
    _attribs: *const EGLAttrib,
) -> EGLSurface {
    window_surface(dpy, config)
}

/// # Safety
/// `attribs` is null or EGL_NONE-terminated.
#[no_mangle]
pub unsafe extern "C" fn eglCreatePbufferSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    attribs: *const EGLint,
) -> EGLSurface {
    let mut d = match check_display(dpy) {
        Ok(d) => d,
        Err(e) => return fail(e, std::ptr::null_mut()),
    };
    let Some(c) = config_of(config) else {
        return fail(EGL_BAD_CONFIG, std::ptr::null_mut());
    };
    let (mut w, mut h, mut largest) = (0, 0, false);
    // SAFETY: per the contract.
    for (name, value) in unsafe { pairs(attribs) } {
        match name {
            EGL_WIDTH => w = value,
            EGL_HEIGHT => h = value,
            EGL_LARGEST_PBUFFER => largest = value != 0,
            EGL_TEXTURE_FORMAT | EGL_TEXTURE_TARGET => {
                if value != EGL_NO_TEXTURE {
                    // The configs do not bind to textures (§3.5.2).
                    return fail(EGL_BAD_MATCH, std::ptr::null_mut());
                }
            }
            EGL_MIPMAP_TEXTURE => {}
            EGL_GL_COLORSPACE => {
                if value != EGL_GL_COLORSPACE_LINEAR {
                    return fail(EGL_BAD_MATCH, std::ptr::null_mut());
                }
            }
            EGL_VG_COLORSPACE | EGL_VG_ALPHA_FORMAT => {
                return fail(EGL_BAD_MATCH, std::ptr::null_mut())
            }
            _ => return fail(EGL_BAD_ATTRIBUTE, std::ptr::null_mut()),
        }
    }
    if w < 0 || h < 0 {
        return fail(EGL_BAD_PARAMETER, std::ptr::null_mut());
    }
    if w > MAX_PBUFFER || h > MAX_PBUFFER {
        if !largest {
            return fail(EGL_BAD_ALLOC, std::ptr::null_mut());
        }
        w = w.min(MAX_PBUFFER);
        h = h.min(MAX_PBUFFER);
    }
    let s = Box::into_raw(Surface::new(c, w as usize, h as usize, Target::Offscreen));
    d.surfaces.push(s as usize);
    ok(s as EGLSurface)
}

#[no_mangle]
pub extern "C" fn eglCreatePbufferFromClientBuffer(
    dpy: EGLDisplay,
    _buftype: EGLenum,
    _buffer: *mut c_void,
    _config: EGLConfig,
    _attribs: *const EGLint,
) -> EGLSurface {
    if let Err(e) = check_display(dpy) {
        return fail(e, std::ptr::null_mut());
    }
    // No client buffer type is supported (OpenVG images only, §3.5.3).
    fail(EGL_BAD_PARAMETER, std::ptr::null_mut())
}

/// A live surface of the display.
fn surface_of(d: &Display, s: EGLSurface) -> Option<*mut Surface> {
    d.surfaces
        .contains(&(s as usize))
        .then_some(s as *mut Surface)
}

fn context_of(d: &Display, c: EGLContext) -> Option<*mut OsContext> {
    d.contexts
        .contains(&(c as usize))
        .then_some(c as *mut OsContext)
}

#[no_mangle]
pub extern "C" fn eglDestroySurface(dpy: EGLDisplay, surface: EGLSurface) -> EGLBoolean {
    let mut d = match check_display(dpy) {
        Ok(d) => d,
        Err(e) => return fail(e, FALSE),
    };
    let Some(s) = surface_of(&d, surface) else {
        return fail(EGL_BAD_SURFACE, FALSE);
    };
    d.surfaces.retain(|&x| x != s as usize);
    drop(d);
    // SAFETY: a live surface of this display, out of its list; no EGL lock is held.
    if !unsafe { winsys::destroy_surface(s) } {
        // Bound: the handle stays valid until the surface is released.
        display().surfaces.push(s as usize);
    }
    ok(TRUE)
}

/// # Safety
/// `value` is null or writable.
#[no_mangle]
pub unsafe extern "C" fn eglQuerySurface(
    dpy: EGLDisplay,
    surface: EGLSurface,
    attr: EGLint,
    value: *mut EGLint,
) -> EGLBoolean {
    let d = match check_display(dpy) {
        Ok(d) => d,
        Err(e) => return fail(e, FALSE),
    };
    let Some(s) = surface_of(&d, surface) else {
        return fail(EGL_BAD_SURFACE, FALSE);
    };
    // SAFETY: live while listed.
    let s = unsafe { &*s };
    let v = match attr {
        EGL_WIDTH => s.width as EGLint,
        EGL_HEIGHT => s.height as EGLint,
        EGL_CONFIG_ID => s.config.id,
        EGL_LARGEST_PBUFFER | EGL_MIPMAP_TEXTURE | EGL_MIPMAP_LEVEL => 0,
        EGL_TEXTURE_FORMAT | EGL_TEXTURE_TARGET => EGL_NO_TEXTURE,
        EGL_RENDER_BUFFER => EGL_BACK_BUFFER,
        EGL_SWAP_BEHAVIOR => EGL_BUFFER_DESTROYED,
        EGL_MULTISAMPLE_RESOLVE => EGL_MULTISAMPLE_RESOLVE_DEFAULT,
        EGL_HORIZONTAL_RESOLUTION | EGL_VERTICAL_RESOLUTION | EGL_PIXEL_ASPECT_RATIO => EGL_UNKNOWN,
        EGL_GL_COLORSPACE => EGL_GL_COLORSPACE_LINEAR,
        EGL_VG_ALPHA_FORMAT => EGL_VG_ALPHA_FORMAT_NONPRE,
        EGL_VG_COLORSPACE => EGL_VG_COLORSPACE_SRGB,
        _ => return fail(EGL_BAD_ATTRIBUTE, FALSE),
    };
    if value.is_null() {
        return fail(EGL_BAD_PARAMETER, FALSE);
    }
    // SAFETY: checked non-null.
    unsafe { *value = v };
    ok(TRUE)
}

#[no_mangle]
pub extern "C" fn eglSurfaceAttrib(
    dpy: EGLDisplay,
    surface: EGLSurface,
    attr: EGLint,
    value: EGLint,
) -> EGLBoolean {
    let d = match check_display(dpy) {
        Ok(d) => d,
        Err(e) => return fail(e, FALSE),
    };
    if surface_of(&d, surface).is_none() {
        return fail(EGL_BAD_SURFACE, FALSE);
    }
    match attr {
        EGL_MIPMAP_LEVEL => ok(TRUE),
        EGL_SWAP_BEHAVIOR if value == EGL_BUFFER_DESTROYED => ok(TRUE),
        EGL_MULTISAMPLE_RESOLVE if value == EGL_MULTISAMPLE_RESOLVE_DEFAULT => ok(TRUE),
        // EGL_BUFFER_PRESERVED and box resolve need config bits no config has (§3.5.6).
        EGL_SWAP_BEHAVIOR | EGL_MULTISAMPLE_RESOLVE => fail(EGL_BAD_MATCH, FALSE),
        _ => fail(EGL_BAD_ATTRIBUTE, FALSE),
    }
}

#[no_mangle]
pub extern "C" fn eglBindTexImage(
    dpy: EGLDisplay,
    surface: EGLSurface,
    _buffer: EGLint,
) -> EGLBoolean {
    let d = match check_display(dpy) {
        Ok(d) => d,
        Err(e) => return fail(e, FALSE),
    };
    if surface_of(&d, surface).is_none() {
        return fail(EGL_BAD_SURFACE, FALSE);
    }
    // Every pbuffer's EGL_TEXTURE_FORMAT is EGL_NO_TEXTURE (§3.6.1).
    fail(EGL_BAD_MATCH, FALSE)
}

#[no_mangle]
pub extern "C" fn eglReleaseTexImage(
    dpy: EGLDisplay,
    surface: EGLSurface,
    buffer: EGLint,
) -> EGLBoolean {
    eglBindTexImage(dpy, surface, buffer)
}

#[no_mangle]
pub extern "C" fn eglSwapInterval(dpy: EGLDisplay, _interval: EGLint) -> EGLBoolean {
    if let Err(e) = check_display(dpy) {
        return fail(e, FALSE);
    }
    let c = entry::current();
    // SAFETY: the current context is live.
    match unsafe { c.as_ref() } {
        Some(c) if c.ws.api == Api::Egl && !c.ws.draw.is_null() => ok(TRUE),
        Some(c) if c.ws.api == Api::Egl => fail(EGL_BAD_SURFACE, FALSE),
        _ => fail(EGL_BAD_CONTEXT, FALSE),
    }
}

#[no_mangle]
pub extern "C" fn eglBindAPI(api: EGLenum) -> EGLBoolean {
    match api {
        EGL_OPENGL_API => {
            API.with(|a| a.set(api));
            ok(TRUE)
        }
        EGL_OPENGL_ES_API | EGL_OPENVG_API => {
            static NOTE: AtomicBool = AtomicBool::new(false);
            entry::note_once(&NOTE, "fixedgl's EGL provides OpenGL only (eglBindAPI: EGL_BAD_PARAMETER for OpenGL ES and OpenVG)");
            fail(EGL_BAD_PARAMETER, FALSE)
        }
        _ => fail(EGL_BAD_PARAMETER, FALSE),
    }
}

#[no_mangle]
pub extern "C" fn eglQueryAPI() -> EGLenum {
    ok(API.with(|a| a.get()))
}

#[no_mangle]
pub extern "C" fn eglWaitClient() -> EGLBoolean {
    let c = entry::current();
    if !c.is_null() {
        // SAFETY: glFinish's contract: the current context.
        unsafe { crate::glFinish() };
    }
    ok(TRUE)
}

#[no_mangle]
pub extern "C" fn eglWaitGL() -> EGLBoolean {
    eglWaitClient()
}

#[no_mangle]
pub extern "C" fn eglWaitNative(_engine: EGLint) -> EGLBoolean {
    ok(TRUE)
}

#[no_mangle]
pub extern "C" fn eglReleaseThread() -> EGLBoolean {
    let c = entry::current();
    // SAFETY: the current context is live.
    if unsafe { c.as_ref() }.is_some_and(|c| c.ws.api == Api::Egl) {
        // SAFETY: null releases.
        let _ = unsafe {
            winsys::make_current(
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
            )
        };
    }
    API.with(|a| a.set(EGL_NONE as EGLenum));
    ok(TRUE)
}

/// The OpenGL version a context attribute list asks for, or the EGL error.
///
/// # Safety
/// `attribs` is null or EGL_NONE-terminated.
unsafe fn parse_context_attribs(attribs: *const EGLint) -> Result<(EGLint, EGLint), EGLint> {
    let (mut major, mut minor, mut flags, mut profile) =
        (1, 0, 0, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT);
    let mut robust = false;
    // SAFETY: per the contract.
    for (name, value) in unsafe { pairs(attribs) } {
        match name {
            EGL_CONTEXT_MAJOR_VERSION => major = value,
            EGL_CONTEXT_MINOR_VERSION => minor = value,
            EGL_CONTEXT_FLAGS_KHR => {
                let all = EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR
                    | EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR
                    | EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR;
                if value & !all != 0 {
                    return Err(EGL_BAD_ATTRIBUTE);
                }
                flags = value;
            }
            EGL_CONTEXT_OPENGL_PROFILE_MASK => profile = value,
            EGL_CONTEXT_OPENGL_DEBUG => {
                if value != 0 {
                    flags |= EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR;
                }
            }
            EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE => {
                if value != 0 {
                    flags |= EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR;
                }
            }
            EGL_CONTEXT_OPENGL_ROBUST_ACCESS => robust = value != 0,
            EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY => {
                if value != EGL_NO_RESET_NOTIFICATION && value != EGL_LOSE_CONTEXT_ON_RESET {
                    return Err(EGL_BAD_ATTRIBUTE);
                }
            }
            _ => return Err(EGL_BAD_ATTRIBUTE),
        }
    }
    // Valid OpenGL versions (EGL_KHR_create_context: an invalid one is EGL_BAD_MATCH).
    let valid = match major {
        1 => (0..=5).contains(&minor),
        2 => (0..=1).contains(&minor),
        3 => (0..=3).contains(&minor),
        4 => (0..=6).contains(&minor),
        _ => false,
    };
    if !valid {
        return Err(EGL_BAD_MATCH);
    }
    let core_or_compat =
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT | EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT;
    if (major, minor) >= (3, 2) && (profile & core_or_compat == 0 || profile & !core_or_compat != 0)
    {
        return Err(EGL_BAD_MATCH);
    }
    if flags & EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR != 0 && major < 3 {
        return Err(EGL_BAD_MATCH);
    }
    if (major, minor) > (1, 5) {
        static NOTE: AtomicBool = AtomicBool::new(false);
        entry::note_once(
            &NOTE,
            &format!(
                "OpenGL {major}.{minor} requested; fixedgl provides OpenGL 1.5 (EGL_BAD_MATCH)"
            ),
        );
        return Err(EGL_BAD_MATCH);
    }
    if robust || flags & EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR != 0 {
        static NOTE: AtomicBool = AtomicBool::new(false);
        entry::note_once(
            &NOTE,
            "robust access contexts are not provided (EGL_BAD_MATCH)",
        );
        return Err(EGL_BAD_MATCH);
    }
    Ok((major, minor))
}

/// # Safety
/// `attribs` is null or EGL_NONE-terminated.
#[no_mangle]
pub unsafe extern "C" fn eglCreateContext(
    dpy: EGLDisplay,
    config: EGLConfig,
    share: EGLContext,
    attribs: *const EGLint,
) -> EGLContext {
    let mut d = match check_display(dpy) {
        Ok(d) => d,
        Err(e) => return fail(e, std::ptr::null_mut()),
    };
    let cfg = if config.is_null() {
        None // EGL_KHR_no_config_context
    } else {
        match config_of(config) {
            Some(c) => Some(c),
            None => return fail(EGL_BAD_CONFIG, std::ptr::null_mut()),
        }
    };
    if API.with(|a| a.get()) != EGL_OPENGL_API {
        return fail(EGL_BAD_MATCH, std::ptr::null_mut());
    }
    let share = if share.is_null() {
        std::ptr::null_mut()
    } else {
        match context_of(&d, share) {
            Some(s) => s,
            None => return fail(EGL_BAD_CONTEXT, std::ptr::null_mut()),
        }
    };
    // SAFETY: per the contract.
    if let Err(e) = unsafe { parse_context_attribs(attribs) } {
        return fail(e, std::ptr::null_mut());
    }
    // SAFETY: `share` is null or a live context of this display (checked above).
    let ctx = unsafe { winsys::new_context(cfg, share, Api::Egl, dpy as usize) };
    if ctx.is_null() {
        return fail(EGL_BAD_ALLOC, std::ptr::null_mut());
    }
    d.contexts.push(ctx as usize);
    ok(ctx as EGLContext)
}

#[no_mangle]
pub extern "C" fn eglDestroyContext(dpy: EGLDisplay, ctx: EGLContext) -> EGLBoolean {
    let mut d = match check_display(dpy) {
        Ok(d) => d,
        Err(e) => return fail(e, FALSE),
    };
    let Some(c) = context_of(&d, ctx) else {
        return fail(EGL_BAD_CONTEXT, FALSE);
    };
    d.contexts.retain(|&x| x != c as usize);
    drop(d);
    // SAFETY: a live context of this display, out of its list; no EGL lock is held.
    if !unsafe { winsys::destroy_context(c) } {
        // Current: the handle stays valid until the context is released (as on Mesa).
        display().contexts.push(c as usize);
    }
    ok(TRUE)
}

#[no_mangle]
pub extern "C" fn eglMakeCurrent(
    dpy: EGLDisplay,
    draw: EGLSurface,
    read: EGLSurface,
    ctx: EGLContext,
) -> EGLBoolean {
    // Releasing needs a valid display but not an initialized one (§3.7.3).
    let releasing = ctx.is_null() && draw.is_null() && read.is_null();
    if dpy != display_handle() {
        return fail(EGL_BAD_DISPLAY, FALSE);
    }
    let d = display();
    if !d.initialized && !releasing {
        return fail(EGL_NOT_INITIALIZED, FALSE);
    }
    if ctx.is_null() && (!draw.is_null() || !read.is_null()) {
        return fail(EGL_BAD_MATCH, FALSE);
    }
    let c = if ctx.is_null() {
        std::ptr::null_mut()
    } else {
        match context_of(&d, ctx) {
            Some(c) => c,
            None => return fail(EGL_BAD_CONTEXT, FALSE),
        }
    };
    if draw.is_null() != read.is_null() {
        return fail(EGL_BAD_MATCH, FALSE);
    }
    let mut surfaces = [std::ptr::null_mut(); 2];
    for (k, s) in [draw, read].into_iter().enumerate() {
        if !s.is_null() {
            match surface_of(&d, s) {
                Some(p) => surfaces[k] = p,
                None => return fail(EGL_BAD_SURFACE, FALSE),
            }
        }
    }
    // SAFETY: a live context of this display.
    if let Some(cfg) = unsafe { c.as_ref() }.and_then(|c| c.ws.config) {
        for s in surfaces {
            // SAFETY: live while listed.
            if let Some(s) = unsafe { s.as_ref() } {
                if (s.config.depth, s.config.stencil) != (cfg.depth, cfg.stencil) {
                    return fail(EGL_BAD_MATCH, FALSE);
                }
            }
        }
    }
    drop(d);
    // SAFETY: live objects of this display (or null).
    match unsafe { winsys::make_current(c, surfaces[0], surfaces[1]) } {
        Ok(()) => ok(TRUE),
        Err(_) => fail(EGL_BAD_ACCESS, FALSE),
    }
}

/// The calling thread's current EGL context, or null.
fn current_egl() -> *mut OsContext {
    let c = entry::current();
    // SAFETY: the current context is live.
    match unsafe { c.as_ref() } {
        Some(x) if x.ws.api == Api::Egl => c,
        _ => std::ptr::null_mut(),
    }
}

#[no_mangle]
pub extern "C" fn eglGetCurrentContext() -> EGLContext {
    ok(current_egl() as EGLContext)
}

#[no_mangle]
pub extern "C" fn eglGetCurrentDisplay() -> EGLDisplay {
    // SAFETY: the current context is live.
    ok(unsafe { current_egl().as_ref() }
        .map_or(std::ptr::null_mut(), |c| c.ws.display as EGLDisplay))
}

#[no_mangle]
pub extern "C" fn eglGetCurrentSurface(which: EGLint) -> EGLSurface {
    // SAFETY: the current context is live.
    let c = unsafe { current_egl().as_ref() };
    match which {
        EGL_DRAW => ok(c.map_or(std::ptr::null_mut(), |c| c.ws.draw as EGLSurface)),
        EGL_READ => ok(c.map_or(std::ptr::null_mut(), |c| c.ws.read as EGLSurface)),
        _ => fail(EGL_BAD_PARAMETER, std::ptr::null_mut()),
    }
}

/// # Safety
/// `value` is null or writable.
#[no_mangle]
pub unsafe extern "C" fn eglQueryContext(
    dpy: EGLDisplay,
    ctx: EGLContext,
    attr: EGLint,
    value: *mut EGLint,
) -> EGLBoolean {
    let d = match check_display(dpy) {
        Ok(d) => d,
        Err(e) => return fail(e, FALSE),
    };
    let Some(c) = context_of(&d, ctx) else {
        return fail(EGL_BAD_CONTEXT, FALSE);
    };
    // SAFETY: live while listed.
    let c = unsafe { &*c };
    let v = match attr {
        EGL_CONFIG_ID => c.ws.config.map_or(0, |k| k.id),
        EGL_CONTEXT_CLIENT_TYPE => EGL_OPENGL_API as EGLint,
        EGL_CONTEXT_MAJOR_VERSION => 1,
        EGL_RENDER_BUFFER => {
            if c.ws.draw.is_null() {
                EGL_NONE
            } else {
                EGL_BACK_BUFFER
            }
        }
        _ => return fail(EGL_BAD_ATTRIBUTE, FALSE),
    };
    if value.is_null() {
        return fail(EGL_BAD_PARAMETER, FALSE);
    }
    // SAFETY: checked non-null.
    unsafe { *value = v };
    ok(TRUE)
}

#[no_mangle]
pub extern "C" fn eglSwapBuffers(dpy: EGLDisplay, surface: EGLSurface) -> EGLBoolean {
    let d = match check_display(dpy) {
        Ok(d) => d,
        Err(e) => return fail(e, FALSE),
    };
    let Some(s) = surface_of(&d, surface) else {
        return fail(EGL_BAD_SURFACE, FALSE);
    };
    drop(d);
    let c = current_egl();
    // SAFETY: the current context is live; its draw surface lives while bound.
    match unsafe { c.as_mut() } {
        Some(cx) if cx.ws.draw == s => {
            // A pbuffer has no front buffer: the call flushes (§3.10.1).
            // SAFETY: `s` is bound to `cx`.
            winsys::swap(cx, unsafe { &mut *s });
            ok(TRUE)
        }
        _ => fail(EGL_BAD_SURFACE, FALSE),
    }
}

#[no_mangle]
pub extern "C" fn eglCopyBuffers(
    dpy: EGLDisplay,
    surface: EGLSurface,
    _target: usize,
) -> EGLBoolean {
    let d = match check_display(dpy) {
        Ok(d) => d,
        Err(e) => return fail(e, FALSE),
    };
    if surface_of(&d, surface).is_none() {
        return fail(EGL_BAD_SURFACE, FALSE);
    }
    note_no_windows();
    fail(EGL_BAD_NATIVE_PIXMAP, FALSE)
}

/// # Safety
/// `attribs` is null or EGL_NONE-terminated.
#[no_mangle]
pub unsafe extern "C" fn eglCreateSync(
    dpy: EGLDisplay,
    ty: EGLenum,
    attribs: *const EGLAttrib,
) -> EGLSync {
    let mut d = match check_display(dpy) {
        Ok(d) => d,
        Err(e) => return fail(e, std::ptr::null_mut()),
    };
    // SAFETY: per the contract.
    if ty != EGL_SYNC_FENCE || !unsafe { pairs(attribs as *const i64) }.is_empty() {
        return fail(
            if ty != EGL_SYNC_FENCE {
                EGL_BAD_PARAMETER
            } else {
                EGL_BAD_ATTRIBUTE
            },
            std::ptr::null_mut(),
        );
    }
    let c = current_egl();
    // SAFETY: the current context is live.
    if unsafe { c.as_ref() }.is_none_or(|c| c.ws.display != dpy as usize) {
        return fail(EGL_BAD_MATCH, std::ptr::null_mut());
    }
    drop(d);
    // The fence is signalled once the commands before it are done: glFinish does them now.
    // SAFETY: glFinish on the current context.
    unsafe { crate::glFinish() };
    d = display();
    let id = Box::into_raw(Box::new(0u8)) as usize;
    d.syncs.push(id);
    ok(id as EGLSync)
}

#[no_mangle]
pub extern "C" fn eglDestroySync(dpy: EGLDisplay, sync: EGLSync) -> EGLBoolean {
    let mut d = match check_display(dpy) {
        Ok(d) => d,
        Err(e) => return fail(e, FALSE),
    };
    if !d.syncs.contains(&(sync as usize)) {
        return fail(EGL_BAD_PARAMETER, FALSE);
    }
    d.syncs.retain(|&s| s != sync as usize);
    // SAFETY: from Box::into_raw in eglCreateSync, removed from the list once.
    drop(unsafe { Box::from_raw(sync as *mut u8) });
    ok(TRUE)
}

#[no_mangle]
pub extern "C" fn eglClientWaitSync(
    dpy: EGLDisplay,
    sync: EGLSync,
    _flags: EGLint,
    _timeout: u64,
) -> EGLint {
    let d = match check_display(dpy) {
        Ok(d) => d,
        Err(e) => return fail(e, FALSE as EGLint),
    };
    if !d.syncs.contains(&(sync as usize)) {
        return fail(EGL_BAD_PARAMETER, FALSE as EGLint);
    }
    ok(EGL_CONDITION_SATISFIED)
}

#[no_mangle]
pub extern "C" fn eglWaitSync(dpy: EGLDisplay, sync: EGLSync, flags: EGLint) -> EGLBoolean {
    let d = match check_display(dpy) {
        Ok(d) => d,
        Err(e) => return fail(e, FALSE),
    };
    if !d.syncs.contains(&(sync as usize)) || flags != 0 {
        return fail(EGL_BAD_PARAMETER, FALSE);
    }
    ok(TRUE)
}

/// # Safety
/// `value` is null or writable.
#[no_mangle]
pub unsafe extern "C" fn eglGetSyncAttrib(
    dpy: EGLDisplay,
    sync: EGLSync,
    attr: EGLint,
    value: *mut EGLAttrib,
) -> EGLBoolean {
    let d = match check_display(dpy) {
        Ok(d) => d,
        Err(e) => return fail(e, FALSE),
    };
    if !d.syncs.contains(&(sync as usize)) {
        return fail(EGL_BAD_PARAMETER, FALSE);
    }
    let v = match attr {
        EGL_SYNC_TYPE => EGL_SYNC_FENCE as EGLint,
        EGL_SYNC_STATUS => EGL_SIGNALED,
        EGL_SYNC_CONDITION => EGL_SYNC_PRIOR_COMMANDS_COMPLETE,
        _ => return fail(EGL_BAD_ATTRIBUTE, FALSE),
    };
    if value.is_null() {
        return fail(EGL_BAD_PARAMETER, FALSE);
    }
    // SAFETY: checked non-null.
    unsafe { *value = v as EGLAttrib };
    ok(TRUE)
}

#[no_mangle]
pub extern "C" fn eglCreateImage(
    dpy: EGLDisplay,
    _ctx: EGLContext,
    _target: EGLenum,
    _buffer: *mut c_void,
    _attribs: *const EGLAttrib,
) -> EGLImage {
    if let Err(e) = check_display(dpy) {
        return fail(e, std::ptr::null_mut());
    }
    static NOTE: AtomicBool = AtomicBool::new(false);
    entry::note_once(
        &NOTE,
        "EGLImages are not provided (eglCreateImage: EGL_BAD_PARAMETER)",
    );
    fail(EGL_BAD_PARAMETER, std::ptr::null_mut())
}

#[no_mangle]
pub extern "C" fn eglDestroyImage(dpy: EGLDisplay, _image: EGLImage) -> EGLBoolean {
    if let Err(e) = check_display(dpy) {
        return fail(e, FALSE);
    }
    fail(EGL_BAD_PARAMETER, FALSE)
}

/// EGL's own entry points, by name.
fn egl_proc(name: &[u8]) -> Option<*const c_void> {
    macro_rules! procs {
        ($($f:ident),*) => {
            match name {
                $(n if n == stringify!($f).as_bytes() => Some($f as *const c_void),)*
                _ => None,
            }
        };
    }
    procs!(
        eglGetError,
        eglGetDisplay,
        eglGetPlatformDisplay,
        eglGetPlatformDisplayEXT,
        eglInitialize,
        eglTerminate,
        eglQueryString,
        eglGetConfigs,
        eglChooseConfig,
        eglGetConfigAttrib,
        eglCreateWindowSurface,
        eglCreatePlatformWindowSurface,
        eglCreatePixmapSurface,
        eglCreatePlatformPixmapSurface,
        eglCreatePbufferSurface,
        eglCreatePbufferFromClientBuffer,
        eglDestroySurface,
        eglQuerySurface,
        eglSurfaceAttrib,
        eglBindTexImage,
        eglReleaseTexImage,
        eglSwapInterval,
        eglBindAPI,
        eglQueryAPI,
        eglWaitClient,
        eglWaitGL,
        eglWaitNative,
        eglReleaseThread,
        eglCreateContext,
        eglDestroyContext,
        eglMakeCurrent,
        eglGetCurrentContext,
        eglGetCurrentDisplay,
        eglGetCurrentSurface,
        eglQueryContext,
        eglSwapBuffers,
        eglCopyBuffers,
        eglCreateSync,
        eglDestroySync,
        eglClientWaitSync,
        eglWaitSync,
        eglGetSyncAttrib,
        eglCreateImage,
        eglDestroyImage,
        eglGetProcAddress
    )
}

/// Every GL and EGL entry point by name (EGL_KHR_get_all_proc_addresses); null otherwise.
///
/// # Safety
/// `name` is null or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn eglGetProcAddress(name: *const c_char) -> *const c_void {
    if name.is_null() {
        return std::ptr::null();
    }
    // SAFETY: NUL-terminated per the contract.
    let n = unsafe { CStr::from_ptr(name) }.to_bytes();
    egl_proc(n)
        .or_else(|| crate::gl_proc_address(n))
        .unwrap_or(std::ptr::null())
}
