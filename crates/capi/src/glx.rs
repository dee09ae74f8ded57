//! GLX 1.4 rendered in the client (as Mesa's xlib driver does): fixedgl draws into its own
//! buffers and presents them to any X server with XPutImage, so no GLX protocol and no
//! server-side GLX are needed. Configurations are built from the server's TrueColor and
//! DirectColor visuals of depth 24 and 32; glXChooseVisual and glXChooseFBConfig select and
//! sort as Mesa's libGL does (src/glx/glxcmds.c: fbconfigs_compatible, fbconfig_compare).
//!
//! Not provided: direct rendering (glXIsDirect is False), color-index and multisample
//! configurations, stereo, accumulation and auxiliary buffers, GLX_EXT_texture_from_pixmap,
//! separate read drawables (reads come from the draw drawable), MIT-SHM.

use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_uint, c_ulong, c_void, CStr};
use std::sync::atomic::AtomicBool;
use std::sync::{Mutex, MutexGuard, PoisonError};

use gl::*;

use crate::entry;
use crate::osmesa::OsContext;
use crate::winsys::{self, Api, Config, Surface, Target, XTarget};
use crate::x11::{self, Display, Drawable, XVisualInfo};

pub type GLXContext = *mut c_void;
pub type GLXFBConfig = *const c_void;
pub type GLXDrawable = c_ulong;
pub type Bool = c_int;

const TRUE: Bool = 1;
const FALSE: Bool = 0;

const GLX_USE_GL: c_int = 1;
const GLX_BUFFER_SIZE: c_int = 2;
const GLX_LEVEL: c_int = 3;
const GLX_RGBA: c_int = 4;
const GLX_DOUBLEBUFFER: c_int = 5;
const GLX_STEREO: c_int = 6;
const GLX_AUX_BUFFERS: c_int = 7;
const GLX_RED_SIZE: c_int = 8;
const GLX_GREEN_SIZE: c_int = 9;
const GLX_BLUE_SIZE: c_int = 10;
const GLX_ALPHA_SIZE: c_int = 11;
const GLX_DEPTH_SIZE: c_int = 12;
const GLX_STENCIL_SIZE: c_int = 13;
const GLX_ACCUM_RED_SIZE: c_int = 14;
const GLX_ACCUM_GREEN_SIZE: c_int = 15;
const GLX_ACCUM_BLUE_SIZE: c_int = 16;
const GLX_ACCUM_ALPHA_SIZE: c_int = 17;
const GLX_CONFIG_CAVEAT: c_int = 0x20;
const GLX_X_VISUAL_TYPE: c_int = 0x22;
const GLX_TRANSPARENT_TYPE: c_int = 0x23;
const GLX_TRANSPARENT_INDEX_VALUE: c_int = 0x24;
const GLX_TRANSPARENT_RED_VALUE: c_int = 0x25;
const GLX_TRANSPARENT_GREEN_VALUE: c_int = 0x26;
const GLX_TRANSPARENT_BLUE_VALUE: c_int = 0x27;
const GLX_TRANSPARENT_ALPHA_VALUE: c_int = 0x28;
const GLX_DONT_CARE: c_int = -1;
const GLX_NONE: c_int = 0x8000;
const GLX_TRUE_COLOR: c_int = 0x8002;
const GLX_DIRECT_COLOR: c_int = 0x8003;
const GLX_VISUAL_ID: c_int = 0x800B;
const GLX_SCREEN: c_int = 0x800C;
const GLX_DRAWABLE_TYPE: c_int = 0x8010;
const GLX_RENDER_TYPE: c_int = 0x8011;
const GLX_X_RENDERABLE: c_int = 0x8012;
const GLX_FBCONFIG_ID: c_int = 0x8013;
const GLX_RGBA_TYPE: c_int = 0x8014;
const GLX_MAX_PBUFFER_WIDTH: c_int = 0x8016;
const GLX_MAX_PBUFFER_HEIGHT: c_int = 0x8017;
const GLX_MAX_PBUFFER_PIXELS: c_int = 0x8018;
const GLX_PRESERVED_CONTENTS: c_int = 0x801B;
const GLX_LARGEST_PBUFFER: c_int = 0x801C;
const GLX_WIDTH: c_int = 0x801D;
const GLX_HEIGHT: c_int = 0x801E;
const GLX_PBUFFER_HEIGHT: c_int = 0x8040;
const GLX_PBUFFER_WIDTH: c_int = 0x8041;
const GLX_SAMPLE_BUFFERS: c_int = 100000;
const GLX_SAMPLES: c_int = 100001;
const GLX_WINDOW_BIT: c_int = 1;
const GLX_PIXMAP_BIT: c_int = 2;
const GLX_PBUFFER_BIT: c_int = 4;
const GLX_RGBA_BIT: c_int = 1;
const GLX_VENDOR: c_int = 1;
const GLX_VERSION: c_int = 2;
const GLX_EXTENSIONS: c_int = 3;
const GLX_BAD_SCREEN: c_int = 1;
const GLX_BAD_ATTRIBUTE: c_int = 2;
const GLX_BAD_VISUAL: c_int = 4;
const GLX_BAD_CONTEXT: c_int = 5;

const GLX_CONTEXT_MAJOR_VERSION_ARB: c_int = 0x2091;
const GLX_CONTEXT_MINOR_VERSION_ARB: c_int = 0x2092;
const GLX_CONTEXT_FLAGS_ARB: c_int = 0x2094;
const GLX_CONTEXT_PROFILE_MASK_ARB: c_int = 0x9126;
const GLX_CONTEXT_CORE_PROFILE_BIT_ARB: c_int = 1;
const GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB: c_int = 2;
const GLX_CONTEXT_DEBUG_BIT_ARB: c_int = 1;
const GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB: c_int = 2;

/// X protocol error codes (X.h) and GLX's (glxproto.h, offsets from the GLX error base).
const BAD_VALUE: u8 = 2;
const BAD_MATCH: u8 = 8;
const BAD_ACCESS: u8 = 10;
const BAD_ALLOC: u8 = 11;
const GLX_BAD_CONTEXT_ERR: u8 = 0;
const GLX_BAD_DRAWABLE_ERR: u8 = 2;
const GLX_BAD_PIXMAP_ERR: u8 = 3;
const GLX_BAD_FBCONFIG_ERR: u8 = 9;
const GLX_BAD_PBUFFER_ERR: u8 = 10;

static EXTENSIONS: &CStr = c"GLX_ARB_create_context GLX_ARB_create_context_profile GLX_ARB_get_proc_address GLX_EXT_visual_info";

/// A configuration as GLX sees it: the shared [`Config`] plus its screen.
struct GlxConfig {
    config: Config,
    screen: c_int,
}

/// One X display's GLX state.
struct GlxDisplay {
    dpy: usize,
    /// Configurations of each screen (boxed: GLXFBConfig handles point at them).
    screens: Vec<Vec<GlxConfig>>,
    /// The configuration glXChooseVisual / glXGetVisualFromFBConfig last gave for a visual id,
    /// and for each XVisualInfo they returned (several configurations share one X visual:
    /// the structure the application passes back tells them apart).
    chosen: HashMap<c_ulong, *const GlxConfig>,
    handed_out: HashMap<usize, (c_ulong, *const GlxConfig)>,
    /// GLX drawables (windows, pixmaps, pbuffers, and windows first bound by glXMakeCurrent).
    drawables: HashMap<Drawable, *mut Surface>,
    /// GLX's error base and major opcode on this server (0 without the GLX extension).
    error_base: c_int,
    opcode: c_int,
}

/// Displays and contexts. Raw pointers are kept as addresses: they are used under the lock
/// or by the thread the objects are current on.
struct Registry {
    displays: Vec<GlxDisplay>,
    contexts: Vec<usize>,
}

// SAFETY: the pointers name objects that live until destroyed through this registry; they are
// dereferenced under its lock or by the thread the object is current on.
unsafe impl Send for Registry {}

static REGISTRY: Mutex<Registry> = Mutex::new(Registry {
    displays: Vec::new(),
    contexts: Vec::new(),
});

fn registry() -> MutexGuard<'static, Registry> {
    REGISTRY.lock().unwrap_or_else(PoisonError::into_inner)
}

fn xlib() -> Option<&'static x11::Xlib> {
    match x11::xlib() {
        Ok(x) => Some(x),
        Err(e) => {
            static NOTE: AtomicBool = AtomicBool::new(false);
            entry::note_once(&NOTE, &format!("GLX needs libX11: {e}"));
            None
        }
    }
}

/// The usable visuals of a screen, depth 24 before 32, TrueColor before DirectColor.
fn visuals(x: &x11::Xlib, dpy: *mut Display, screen: c_int) -> Vec<XVisualInfo> {
    // SAFETY: a zeroed template with the screen set; the list is XFree'd after copying.
    unsafe {
        let mut t: XVisualInfo = std::mem::zeroed();
        t.screen = screen;
        let mut n = 0;
        let list = (x.XGetVisualInfo)(dpy, x11::VISUAL_SCREEN_MASK, &mut t, &mut n);
        if list.is_null() {
            return Vec::new();
        }
        let mut v: Vec<XVisualInfo> = std::slice::from_raw_parts(list, n.max(0) as usize)
            .iter()
            .copied()
            .filter(usable)
            .collect();
        (x.XFree)(list as *mut c_void);
        v.sort_by_key(|v| (v.depth, v.class != x11::TRUE_COLOR));
        v
    }
}

/// A visual fixedgl can present to: TrueColor or DirectColor, 24 or 32 bits deep, 8-bit
/// channels at most.
fn usable(v: &XVisualInfo) -> bool {
    matches!(v.class, x11::TRUE_COLOR | x11::DIRECT_COLOR)
        && matches!(v.depth, 24 | 32)
        && [v.red_mask, v.green_mask, v.blue_mask]
            .iter()
            .all(|m| (1..=8).contains(&m.count_ones()))
}

/// The display's GLX state, created at its first use.
fn display_state(reg: &mut Registry, dpy: *mut Display) -> Option<&mut GlxDisplay> {
    if dpy.is_null() {
        return None;
    }
    if let Some(i) = reg.displays.iter().position(|d| d.dpy == dpy as usize) {
        return Some(&mut reg.displays[i]);
    }
    let x = xlib()?;
    // SAFETY: `dpy` is the application's open display.
    let nscreens = unsafe { (x.XScreenCount)(dpy) };
    let mut id = 1;
    let mut screens = Vec::new();
    for screen in 0..nscreens {
        let mut list = Vec::new();
        for v in visuals(x, dpy, screen) {
            for double in [false, true] {
                for &(depth, stencil) in &Config::DEPTH_STENCIL {
                    list.push(GlxConfig {
                        config: Config {
                            id,
                            depth,
                            stencil,
                            double,
                            visual: Some(v),
                        },
                        screen,
                    });
                    id += 1;
                }
            }
        }
        screens.push(list);
    }
    let (mut op, mut ev, mut err) = (0, 0, 0);
    // SAFETY: the application's open display; out pointers are locals.
    if unsafe { (x.XQueryExtension)(dpy, c"GLX".as_ptr(), &mut op, &mut ev, &mut err) } == 0 {
        (op, err) = (0, 0);
    }
    // The configurations' addresses (GLXFBConfig handles) stay fixed: each screen's list is
    // never changed after this.
    reg.displays.push(GlxDisplay {
        dpy: dpy as usize,
        screens,
        chosen: HashMap::new(),
        handed_out: HashMap::new(),
        drawables: HashMap::new(),
        error_base: err,
        opcode: op,
    });
    reg.displays.last_mut()
}

/// Reports an X error to the application's error handler, as a server would (Mesa's xlib
/// driver does the same). `glx` errors are offsets from GLX's error base.
fn x_error(dpy: *mut Display, code: u8, glx: bool, resource: c_ulong, minor: u8) {
    let Some(x) = xlib() else { return };
    let (base, opcode) = {
        let mut reg = registry();
        display_state(&mut reg, dpy).map_or((0, 0), |d| (d.error_base, d.opcode))
    };
    if glx && base == 0 {
        // No GLX extension on the server: there is no GLX error number to give.
        return;
    }
    // SAFETY: swapping the handler to read it; the event is a local.
    unsafe {
        let handler = (x.XSetErrorHandler)(None);
        (x.XSetErrorHandler)(handler);
        let mut e = x11::XErrorEvent {
            type_: 0,
            display: dpy,
            resourceid: resource,
            serial: 0,
            error_code: if glx {
                (base as u8).wrapping_add(code)
            } else {
                code
            },
            request_code: opcode as u8,
            minor_code: minor,
        };
        if let Some(h) = handler {
            h(dpy, &mut e);
        }
    }
}

/// Requests a configuration: attribute values with Mesa's chooser defaults.
#[derive(Clone, Copy)]
struct Request {
    double: c_int,
    visual_type: c_int,
    caveat: c_int,
    x_renderable: c_int,
    fbconfig_id: c_int,
    buffer_size: c_int,
    level: c_int,
    aux: c_int,
    rgba: [c_int; 4],
    depth: c_int,
    stencil: c_int,
    accum: [c_int; 4],
    sample_buffers: c_int,
    samples: c_int,
    stereo: c_int,
    drawable_type: c_int,
    render_type: c_int,
    transparent: c_int,
    max_pbuffer: [c_int; 3],
}

impl Request {
    /// The defaults of glXChooseFBConfig (`fbconfig`) or glXChooseVisual.
    fn new(fbconfig: bool) -> Request {
        Request {
            double: if fbconfig { GLX_DONT_CARE } else { 0 },
            visual_type: GLX_DONT_CARE,
            caveat: GLX_DONT_CARE,
            x_renderable: GLX_DONT_CARE,
            fbconfig_id: GLX_DONT_CARE,
            buffer_size: 0,
            level: 0,
            aux: 0,
            rgba: [0; 4],
            depth: 0,
            stencil: 0,
            accum: [0; 4],
            sample_buffers: 0,
            samples: 0,
            stereo: 0,
            drawable_type: GLX_WINDOW_BIT,
            render_type: if fbconfig { GLX_RGBA_BIT } else { 0 },
            transparent: GLX_NONE,
            max_pbuffer: [0; 3],
        }
    }
}

/// Parses a chooser attribute list. glXChooseVisual's boolean tags take no value.
///
/// # Safety
/// `list` is null or None-terminated.
unsafe fn parse_request(list: *const c_int, fbconfig: bool) -> Option<Request> {
    let mut r = Request::new(fbconfig);
    if list.is_null() {
        return Some(r);
    }
    let mut i = 0;
    loop {
        // SAFETY: the list is terminated by None (0); a valued tag is followed by its value.
        let tag = unsafe { *list.add(i) };
        if tag == 0 {
            return Some(r);
        }
        let boolean =
            !fbconfig && matches!(tag, GLX_USE_GL | GLX_RGBA | GLX_DOUBLEBUFFER | GLX_STEREO);
        let v = if boolean {
            i += 1;
            1
        } else {
            // SAFETY: as above.
            let v = unsafe { *list.add(i + 1) };
            i += 2;
            v
        };
        match tag {
            GLX_USE_GL => {}
            GLX_RGBA => r.render_type = GLX_RGBA_BIT,
            GLX_DOUBLEBUFFER => r.double = v,
            GLX_STEREO => r.stereo = v,
            GLX_BUFFER_SIZE => r.buffer_size = v,
            GLX_LEVEL => r.level = v,
            GLX_AUX_BUFFERS => r.aux = v,
            GLX_RED_SIZE => r.rgba[0] = v,
            GLX_GREEN_SIZE => r.rgba[1] = v,
            GLX_BLUE_SIZE => r.rgba[2] = v,
            GLX_ALPHA_SIZE => r.rgba[3] = v,
            GLX_DEPTH_SIZE => r.depth = v,
            GLX_STENCIL_SIZE => r.stencil = v,
            GLX_ACCUM_RED_SIZE => r.accum[0] = v,
            GLX_ACCUM_GREEN_SIZE => r.accum[1] = v,
            GLX_ACCUM_BLUE_SIZE => r.accum[2] = v,
            GLX_ACCUM_ALPHA_SIZE => r.accum[3] = v,
            GLX_SAMPLE_BUFFERS => r.sample_buffers = v,
            GLX_SAMPLES => r.samples = v,
            GLX_X_VISUAL_TYPE => r.visual_type = v,
            GLX_CONFIG_CAVEAT => r.caveat = v,
            GLX_X_RENDERABLE => r.x_renderable = v,
            GLX_FBCONFIG_ID => r.fbconfig_id = v,
            GLX_DRAWABLE_TYPE => r.drawable_type = v,
            GLX_RENDER_TYPE => r.render_type = v,
            GLX_TRANSPARENT_TYPE => r.transparent = v,
            GLX_MAX_PBUFFER_WIDTH => r.max_pbuffer[0] = v,
            GLX_MAX_PBUFFER_HEIGHT => r.max_pbuffer[1] = v,
            GLX_MAX_PBUFFER_PIXELS => r.max_pbuffer[2] = v,
            GLX_TRANSPARENT_INDEX_VALUE
            | GLX_TRANSPARENT_RED_VALUE
            | GLX_TRANSPARENT_GREEN_VALUE
            | GLX_TRANSPARENT_BLUE_VALUE
            | GLX_TRANSPARENT_ALPHA_VALUE
            | GLX_VISUAL_ID
            | GLX_SCREEN => {}
            _ => return None,
        }
    }
}

/// Every attribute of a configuration (glXGetFBConfigAttrib, glXGetConfig).
fn attrib(k: &GlxConfig, a: c_int) -> Option<c_int> {
    let c = &k.config;
    let v = c.visual.expect("GLX configs have visuals");
    let [r, g, b, al] = Config::RGBA_BITS.map(c_int::from);
    Some(match a {
        GLX_USE_GL | GLX_RGBA | GLX_X_RENDERABLE => TRUE,
        GLX_BUFFER_SIZE => r + g + b + al,
        GLX_LEVEL | GLX_STEREO | GLX_AUX_BUFFERS => 0,
        GLX_DOUBLEBUFFER => c.double as c_int,
        GLX_RED_SIZE => r,
        GLX_GREEN_SIZE => g,
        GLX_BLUE_SIZE => b,
        GLX_ALPHA_SIZE => al,
        GLX_DEPTH_SIZE => c.depth as c_int,
        GLX_STENCIL_SIZE => c.stencil as c_int,
        GLX_ACCUM_RED_SIZE | GLX_ACCUM_GREEN_SIZE | GLX_ACCUM_BLUE_SIZE | GLX_ACCUM_ALPHA_SIZE => 0,
        GLX_SAMPLE_BUFFERS | GLX_SAMPLES => 0,
        GLX_CONFIG_CAVEAT | GLX_TRANSPARENT_TYPE => GLX_NONE,
        GLX_TRANSPARENT_INDEX_VALUE
        | GLX_TRANSPARENT_RED_VALUE
        | GLX_TRANSPARENT_GREEN_VALUE
        | GLX_TRANSPARENT_BLUE_VALUE
        | GLX_TRANSPARENT_ALPHA_VALUE => 0,
        GLX_X_VISUAL_TYPE => {
            if v.class == x11::TRUE_COLOR {
                GLX_TRUE_COLOR
            } else {
                GLX_DIRECT_COLOR
            }
        }
        GLX_VISUAL_ID => v.visualid as c_int,
        GLX_SCREEN => k.screen,
        GLX_DRAWABLE_TYPE => GLX_WINDOW_BIT | GLX_PIXMAP_BIT | GLX_PBUFFER_BIT,
        GLX_RENDER_TYPE => GLX_RGBA_BIT,
        GLX_FBCONFIG_ID => c.id,
        GLX_MAX_PBUFFER_WIDTH | GLX_MAX_PBUFFER_HEIGHT => crate::osmesa::MAX_SIZE,
        GLX_MAX_PBUFFER_PIXELS => crate::osmesa::MAX_SIZE * crate::osmesa::MAX_SIZE,
        _ => return None,
    })
}

/// Mesa's fbconfigs_compatible.
fn compatible(r: &Request, k: &GlxConfig) -> bool {
    let get = |a| attrib(k, a).unwrap_or(0);
    let dont_care = |want: c_int, a| want == GLX_DONT_CARE || want == get(a);
    let minimum = |want: c_int, a| want == GLX_DONT_CARE || want <= get(a);
    let mask = |want: c_int, a| want == GLX_DONT_CARE || want & !get(a) == 0;
    dont_care(r.double, GLX_DOUBLEBUFFER)
        && dont_care(r.visual_type, GLX_X_VISUAL_TYPE)
        && dont_care(r.caveat, GLX_CONFIG_CAVEAT)
        && dont_care(r.x_renderable, GLX_X_RENDERABLE)
        && dont_care(r.fbconfig_id, GLX_FBCONFIG_ID)
        && minimum(r.buffer_size, GLX_BUFFER_SIZE)
        && minimum(r.aux, GLX_AUX_BUFFERS)
        && minimum(r.rgba[0], GLX_RED_SIZE)
        && minimum(r.rgba[1], GLX_GREEN_SIZE)
        && minimum(r.rgba[2], GLX_BLUE_SIZE)
        && minimum(r.rgba[3], GLX_ALPHA_SIZE)
        && minimum(r.depth, GLX_DEPTH_SIZE)
        && minimum(r.stencil, GLX_STENCIL_SIZE)
        && minimum(r.accum[0], GLX_ACCUM_RED_SIZE)
        && minimum(r.accum[1], GLX_ACCUM_GREEN_SIZE)
        && minimum(r.accum[2], GLX_ACCUM_BLUE_SIZE)
        && minimum(r.accum[3], GLX_ACCUM_ALPHA_SIZE)
        && minimum(r.sample_buffers, GLX_SAMPLE_BUFFERS)
        && minimum(r.samples, GLX_SAMPLES)
        && minimum(r.max_pbuffer[0], GLX_MAX_PBUFFER_WIDTH)
        && minimum(r.max_pbuffer[1], GLX_MAX_PBUFFER_HEIGHT)
        && minimum(r.max_pbuffer[2], GLX_MAX_PBUFFER_PIXELS)
        && dont_care(r.stereo, GLX_STEREO)
        && r.level == get(GLX_LEVEL)
        && mask(r.drawable_type, GLX_DRAWABLE_TYPE)
        && mask(r.render_type, GLX_RENDER_TYPE)
        && r.transparent == get(GLX_TRANSPARENT_TYPE)
}

/// Mesa's fbconfig_compare (GLX 1.4 §3.3.3 order): negative when `a` is better.
fn compare(a: &GlxConfig, b: &GlxConfig) -> std::cmp::Ordering {
    use std::cmp::Ordering;
    let ga = |x| attrib(a, x).unwrap_or(0);
    let gb = |x| attrib(b, x).unwrap_or(0);
    let larger_or_zero = |x| {
        let (p, q) = (ga(x), gb(x));
        if p == q {
            Ordering::Equal
        } else if p == 0 {
            Ordering::Less
        } else if q == 0 {
            Ordering::Greater
        } else {
            q.cmp(&p)
        }
    };
    let smaller = |x| ga(x).cmp(&gb(x));
    smaller(GLX_CONFIG_CAVEAT)
        .then_with(|| larger_or_zero(GLX_RED_SIZE))
        .then_with(|| larger_or_zero(GLX_GREEN_SIZE))
        .then_with(|| larger_or_zero(GLX_BLUE_SIZE))
        .then_with(|| larger_or_zero(GLX_ALPHA_SIZE))
        .then_with(|| smaller(GLX_BUFFER_SIZE))
        .then_with(|| smaller(GLX_DOUBLEBUFFER))
        .then_with(|| smaller(GLX_AUX_BUFFERS))
        .then_with(|| smaller(GLX_SAMPLE_BUFFERS))
        .then_with(|| smaller(GLX_SAMPLES))
        .then_with(|| larger_or_zero(GLX_DEPTH_SIZE))
        .then_with(|| smaller(GLX_STENCIL_SIZE))
        .then_with(|| smaller(GLX_X_VISUAL_TYPE))
}

/// The configurations of `screen` matching `r`, best first.
fn choose(d: &GlxDisplay, screen: c_int, r: &Request) -> Vec<*const GlxConfig> {
    let Some(list) = d.screens.get(screen.max(0) as usize) else {
        return Vec::new();
    };
    let mut v: Vec<&GlxConfig> = list.iter().filter(|k| compatible(r, k)).collect();
    v.sort_by(|a, b| compare(a, b));
    v.into_iter().map(|k| k as *const GlxConfig).collect()
}

/// A live configuration handle of the display.
fn config_of(d: &GlxDisplay, c: GLXFBConfig) -> Option<&GlxConfig> {
    d.screens
        .iter()
        .flatten()
        .find(|k| std::ptr::eq(*k, c as *const GlxConfig))
}

/// The configuration of a visual: the one chosen with this XVisualInfo, else the last chosen
/// for its id, else Mesa xlib's default for a visual the application found itself
/// (double-buffered, depth 24, stencil 8).
fn config_for_visual(d: &GlxDisplay, v: &XVisualInfo) -> Option<*const GlxConfig> {
    if let Some(&(id, k)) = d.handed_out.get(&(v as *const XVisualInfo as usize)) {
        if id == v.visualid {
            return Some(k);
        }
    }
    if let Some(&k) = d.chosen.get(&v.visualid) {
        return Some(k);
    }
    d.screens
        .iter()
        .flatten()
        .find(|k| {
            let c = &k.config;
            c.visual.is_some_and(|x| x.visualid == v.visualid)
                && c.double
                && c.depth == 24
                && c.stencil == 8
        })
        .map(|b| b as *const GlxConfig)
}

/// XGetVisualInfo's entry for a visual id (XFree'd by the application).
fn visual_info(x: &x11::Xlib, dpy: *mut Display, screen: c_int, id: c_ulong) -> *mut XVisualInfo {
    // SAFETY: a zeroed template with the id and screen set.
    unsafe {
        let mut t: XVisualInfo = std::mem::zeroed();
        t.visualid = id;
        t.screen = screen;
        let mut n = 0;
        (x.XGetVisualInfo)(
            dpy,
            x11::VISUAL_ID_MASK | x11::VISUAL_SCREEN_MASK,
            &mut t,
            &mut n,
        )
    }
}

extern "C" {
    fn malloc(size: usize) -> *mut c_void;
}

/// A malloc'ed array of handles (the application frees it with XFree).
fn handle_array(v: &[*const GlxConfig]) -> *mut GLXFBConfig {
    if v.is_empty() {
        return std::ptr::null_mut();
    }
    // SAFETY: malloc of the array's size; every element written before it is handed out.
    unsafe {
        let p = malloc(std::mem::size_of_val(v)) as *mut GLXFBConfig;
        if !p.is_null() {
            for (i, k) in v.iter().enumerate() {
                *p.add(i) = *k as GLXFBConfig;
            }
        }
        p
    }
}

// ---- queries ----

/// # Safety
/// The out pointers are null or writable.
#[no_mangle]
pub unsafe extern "C" fn glXQueryExtension(
    dpy: *mut Display,
    error_base: *mut c_int,
    event_base: *mut c_int,
) -> Bool {
    let base = {
        let mut reg = registry();
        display_state(&mut reg, dpy).map(|d| d.error_base)
    };
    let Some(base) = base else { return FALSE };
    // SAFETY: null or writable per the contract.
    unsafe {
        if !error_base.is_null() {
            *error_base = base;
        }
        if !event_base.is_null() {
            *event_base = 0;
        }
    }
    TRUE
}

/// # Safety
/// The out pointers are null or writable.
#[no_mangle]
pub unsafe extern "C" fn glXQueryVersion(
    dpy: *mut Display,
    major: *mut c_int,
    minor: *mut c_int,
) -> Bool {
    if dpy.is_null() {
        return FALSE;
    }
    // SAFETY: null or writable per the contract.
    unsafe {
        if !major.is_null() {
            *major = 1;
        }
        if !minor.is_null() {
            *minor = 4;
        }
    }
    TRUE
}

fn glx_string(name: c_int) -> *const c_char {
    match name {
        GLX_VENDOR => c"fixedgl".as_ptr(),
        GLX_VERSION => c"1.4".as_ptr(),
        GLX_EXTENSIONS => EXTENSIONS.as_ptr(),
        _ => std::ptr::null(),
    }
}

#[no_mangle]
pub extern "C" fn glXQueryExtensionsString(dpy: *mut Display, _screen: c_int) -> *const c_char {
    if dpy.is_null() {
        return std::ptr::null();
    }
    EXTENSIONS.as_ptr()
}

#[no_mangle]
pub extern "C" fn glXGetClientString(_dpy: *mut Display, name: c_int) -> *const c_char {
    glx_string(name)
}

#[no_mangle]
pub extern "C" fn glXQueryServerString(
    dpy: *mut Display,
    _screen: c_int,
    name: c_int,
) -> *const c_char {
    if dpy.is_null() {
        return std::ptr::null();
    }
    glx_string(name)
}

// ---- visuals and configurations ----

/// # Safety
/// `attribs` is null or None-terminated.
#[no_mangle]
pub unsafe extern "C" fn glXChooseVisual(
    dpy: *mut Display,
    screen: c_int,
    attribs: *mut c_int,
) -> *mut XVisualInfo {
    let Some(x) = xlib() else {
        return std::ptr::null_mut();
    };
    let mut reg = registry();
    let Some(d) = display_state(&mut reg, dpy) else {
        return std::ptr::null_mut();
    };
    // SAFETY: per the contract.
    let Some(r) = (unsafe { parse_request(attribs, false) }) else {
        return std::ptr::null_mut();
    };
    // Without GLX_RGBA the render type is not constrained: an RGBA visual is returned, as
    // Mesa's libGL does (fixedgl has no color-index visuals).
    let Some(&best) = choose(d, screen, &r).first() else {
        return std::ptr::null_mut();
    };
    // SAFETY: a config of this display (never moved or freed).
    let k = unsafe { &*best };
    let id = k.config.visual.expect("GLX configs have visuals").visualid;
    d.chosen.insert(id, best);
    let vi = visual_info(x, dpy, screen, id);
    d.handed_out.insert(vi as usize, (id, best));
    vi
}

/// # Safety
/// `vis` is a valid XVisualInfo; `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn glXGetConfig(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    attr: c_int,
    value: *mut c_int,
) -> c_int {
    let mut reg = registry();
    let Some(d) = display_state(&mut reg, dpy) else {
        return GLX_BAD_SCREEN;
    };
    if vis.is_null() || value.is_null() {
        return GLX_BAD_VISUAL;
    }
    // SAFETY: per the contract.
    let v = unsafe { &*vis };
    let Some(k) = config_for_visual(d, v) else {
        if attr == GLX_USE_GL {
            // SAFETY: checked non-null.
            unsafe { *value = FALSE };
            return 0;
        }
        return GLX_BAD_VISUAL;
    };
    // SAFETY: a config of this display.
    match attrib(unsafe { &*k }, attr) {
        Some(x) => {
            // SAFETY: checked non-null.
            unsafe { *value = x };
            0
        }
        None => GLX_BAD_ATTRIBUTE,
    }
}

/// # Safety
/// `n` is writable.
#[no_mangle]
pub unsafe extern "C" fn glXGetFBConfigs(
    dpy: *mut Display,
    screen: c_int,
    n: *mut c_int,
) -> *mut GLXFBConfig {
    let mut reg = registry();
    let list: Vec<*const GlxConfig> = display_state(&mut reg, dpy)
        .and_then(|d| d.screens.get(screen.max(0) as usize))
        .map(|l| l.iter().map(|b| b as *const GlxConfig).collect())
        .unwrap_or_default();
    if !n.is_null() {
        // SAFETY: writable per the contract.
        unsafe { *n = list.len() as c_int };
    }
    handle_array(&list)
}

/// # Safety
/// `attribs` is null or None-terminated; `n` is writable.
#[no_mangle]
pub unsafe extern "C" fn glXChooseFBConfig(
    dpy: *mut Display,
    screen: c_int,
    attribs: *const c_int,
    n: *mut c_int,
) -> *mut GLXFBConfig {
    let mut reg = registry();
    let Some(d) = display_state(&mut reg, dpy) else {
        return std::ptr::null_mut();
    };
    // SAFETY: per the contract.
    let list = match unsafe { parse_request(attribs, true) } {
        Some(r) => choose(d, screen, &r),
        None => Vec::new(),
    };
    if !n.is_null() {
        // SAFETY: writable per the contract.
        unsafe { *n = list.len() as c_int };
    }
    handle_array(&list)
}

/// # Safety
/// `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn glXGetFBConfigAttrib(
    dpy: *mut Display,
    config: GLXFBConfig,
    attr: c_int,
    value: *mut c_int,
) -> c_int {
    let mut reg = registry();
    let Some(d) = display_state(&mut reg, dpy) else {
        return GLX_BAD_SCREEN;
    };
    let Some(k) = config_of(d, config) else {
        return GLX_BAD_ATTRIBUTE;
    };
    match attrib(k, attr) {
        Some(v) if !value.is_null() => {
            // SAFETY: checked non-null.
            unsafe { *value = v };
            0
        }
        _ => GLX_BAD_ATTRIBUTE,
    }
}

#[no_mangle]
pub extern "C" fn glXGetVisualFromFBConfig(
    dpy: *mut Display,
    config: GLXFBConfig,
) -> *mut XVisualInfo {
    let Some(x) = xlib() else {
        return std::ptr::null_mut();
    };
    let mut reg = registry();
    let Some(d) = display_state(&mut reg, dpy) else {
        return std::ptr::null_mut();
    };
    let Some(k) = config_of(d, config) else {
        return std::ptr::null_mut();
    };
    let (screen, id) = (
        k.screen,
        k.config.visual.expect("GLX configs have visuals").visualid,
    );
    d.chosen.insert(id, config as *const GlxConfig);
    let vi = visual_info(x, dpy, screen, id);
    d.handed_out
        .insert(vi as usize, (id, config as *const GlxConfig));
    vi
}

// ---- contexts ----

fn new_context(dpy: *mut Display, k: *const GlxConfig, share: GLXContext) -> GLXContext {
    let mut reg = registry();
    if !share.is_null() && !reg.contexts.contains(&(share as usize)) {
        drop(reg);
        x_error(dpy, GLX_BAD_CONTEXT_ERR, true, share as c_ulong, 3);
        return std::ptr::null_mut();
    }
    // SAFETY: a config of this display (never moved or freed).
    let config = unsafe { &*k }.config;
    // SAFETY: `share` is null or a live GLX context (checked above).
    let ctx = unsafe {
        winsys::new_context(
            Some(config),
            share as *mut OsContext,
            Api::Glx,
            dpy as usize,
        )
    };
    if ctx.is_null() {
        return std::ptr::null_mut();
    }
    reg.contexts.push(ctx as usize);
    ctx as GLXContext
}

/// # Safety
/// `vis` is a valid XVisualInfo.
#[no_mangle]
pub unsafe extern "C" fn glXCreateContext(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    share: GLXContext,
    _direct: Bool,
) -> GLXContext {
    let k = {
        let mut reg = registry();
        let Some(d) = display_state(&mut reg, dpy) else {
            return std::ptr::null_mut();
        };
        // SAFETY: per the contract.
        unsafe { vis.as_ref() }.and_then(|v| config_for_visual(d, v))
    };
    let Some(k) = k else {
        x_error(dpy, BAD_VALUE, false, 0, 3);
        return std::ptr::null_mut();
    };
    new_context(dpy, k, share)
}

fn fbconfig_ptr(dpy: *mut Display, config: GLXFBConfig) -> Option<*const GlxConfig> {
    let mut reg = registry();
    let d = display_state(&mut reg, dpy)?;
    config_of(d, config).map(|k| k as *const GlxConfig)
}

#[no_mangle]
pub extern "C" fn glXCreateNewContext(
    dpy: *mut Display,
    config: GLXFBConfig,
    render_type: c_int,
    share: GLXContext,
    _direct: Bool,
) -> GLXContext {
    let Some(k) = fbconfig_ptr(dpy, config) else {
        x_error(dpy, GLX_BAD_FBCONFIG_ERR, true, 0, 24);
        return std::ptr::null_mut();
    };
    if render_type != GLX_RGBA_TYPE {
        x_error(dpy, BAD_VALUE, false, render_type as c_ulong, 24);
        return std::ptr::null_mut();
    }
    new_context(dpy, k, share)
}

/// GLX_ARB_create_context: OpenGL 1.0–1.5 compatibility contexts.
///
/// # Safety
/// `attribs` is null or a None-terminated list of pairs.
#[no_mangle]
pub unsafe extern "C" fn glXCreateContextAttribsARB(
    dpy: *mut Display,
    config: GLXFBConfig,
    share: GLXContext,
    _direct: Bool,
    attribs: *const c_int,
) -> GLXContext {
    let Some(k) = fbconfig_ptr(dpy, config) else {
        x_error(dpy, GLX_BAD_FBCONFIG_ERR, true, 0, 34);
        return std::ptr::null_mut();
    };
    let (mut major, mut minor, mut flags, mut profile) =
        (1, 0, 0, GLX_CONTEXT_CORE_PROFILE_BIT_ARB);
    let mut i = 0;
    while !attribs.is_null() {
        // SAFETY: per the contract.
        let (name, value) = unsafe {
            (
                *attribs.add(i),
                if *attribs.add(i) == 0 {
                    0
                } else {
                    *attribs.add(i + 1)
                },
            )
        };
        if name == 0 {
            break;
        }
        match name {
            GLX_CONTEXT_MAJOR_VERSION_ARB => major = value,
            GLX_CONTEXT_MINOR_VERSION_ARB => minor = value,
            GLX_CONTEXT_FLAGS_ARB => flags = value,
            GLX_CONTEXT_PROFILE_MASK_ARB => profile = value,
            GLX_RENDER_TYPE if value == GLX_RGBA_TYPE => {}
            _ => {
                x_error(dpy, BAD_VALUE, false, name as c_ulong, 34);
                return std::ptr::null_mut();
            }
        }
        i += 2;
    }
    let all_flags = GLX_CONTEXT_DEBUG_BIT_ARB | GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB;
    let profiles = GLX_CONTEXT_CORE_PROFILE_BIT_ARB | GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB;
    if flags & !all_flags != 0
        || ((major, minor) >= (3, 2) && (profile & !profiles != 0 || profile == 0))
    {
        x_error(dpy, BAD_VALUE, false, 0, 34);
        return std::ptr::null_mut();
    }
    if (major, minor) > (1, 5) || major < 1 || minor < 0 || (major == 1 && minor > 5) {
        static NOTE: AtomicBool = AtomicBool::new(false);
        entry::note_once(
            &NOTE,
            &format!("OpenGL {major}.{minor} requested; fixedgl provides OpenGL 1.5 (BadMatch)"),
        );
        x_error(dpy, BAD_MATCH, false, 0, 34);
        return std::ptr::null_mut();
    }
    if flags & GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB != 0 {
        x_error(dpy, BAD_MATCH, false, 0, 34);
        return std::ptr::null_mut();
    }
    new_context(dpy, k, share)
}

#[no_mangle]
pub extern "C" fn glXDestroyContext(dpy: *mut Display, ctx: GLXContext) {
    let mut reg = registry();
    if !reg.contexts.contains(&(ctx as usize)) {
        drop(reg);
        x_error(dpy, GLX_BAD_CONTEXT_ERR, true, ctx as c_ulong, 4);
        return;
    }
    reg.contexts.retain(|&c| c != ctx as usize);
    // SAFETY: a live GLX context, now out of the list.
    unsafe { winsys::destroy_context(ctx as *mut OsContext) };
}

#[no_mangle]
pub extern "C" fn glXIsDirect(_dpy: *mut Display, _ctx: GLXContext) -> Bool {
    FALSE
}

/// # Safety
/// `query` … per glXQueryContext: `value` writable.
#[no_mangle]
pub unsafe extern "C" fn glXQueryContext(
    _dpy: *mut Display,
    ctx: GLXContext,
    attr: c_int,
    value: *mut c_int,
) -> c_int {
    if !registry().contexts.contains(&(ctx as usize)) {
        return GLX_BAD_CONTEXT;
    }
    // SAFETY: a live GLX context.
    let c = unsafe { &*(ctx as *mut OsContext) };
    let v = match attr {
        GLX_FBCONFIG_ID => c.ws.config.map_or(0, |k| k.id),
        GLX_RENDER_TYPE => GLX_RGBA_TYPE,
        GLX_SCREEN => c.ws.config.and_then(|k| k.visual).map_or(0, |v| v.screen),
        _ => return GLX_BAD_ATTRIBUTE,
    };
    if value.is_null() {
        return GLX_BAD_ATTRIBUTE;
    }
    // SAFETY: checked non-null.
    unsafe { *value = v };
    0
}

#[no_mangle]
pub extern "C" fn glXCopyContext(
    dpy: *mut Display,
    src: GLXContext,
    dst: GLXContext,
    mask: c_ulong,
) {
    {
        let reg = registry();
        if !reg.contexts.contains(&(src as usize))
            || !reg.contexts.contains(&(dst as usize))
            || src == dst
        {
            drop(reg);
            x_error(dpy, GLX_BAD_CONTEXT_ERR, true, dst as c_ulong, 10);
            return;
        }
    }
    // SAFETY: live, distinct GLX contexts.
    let (s, d) = unsafe { (&mut *(src as *mut OsContext), &mut *(dst as *mut OsContext)) };
    if d.ws.thread.is_some() {
        x_error(dpy, BAD_ACCESS, false, dst as c_ulong, 10);
        return;
    }
    let ensure = |c: &mut OsContext| {
        if c.gl.is_none() {
            let (dp, st) =
                c.ws.config
                    .map_or((0, 0), |k| (k.depth as u32, k.stencil as u32));
            let mut g = gl::Context::with_format(0, 0, ColorFormat::Rgba8, dp, st);
            g.use_shared_objects(c.objects.clone());
            c.gl = Some(g);
        }
    };
    ensure(s);
    ensure(d);
    if let (Some(sg), Some(dg)) = (s.gl.as_mut(), d.gl.as_mut()) {
        dg.copy_attribs_from(sg, mask as GLbitfield);
    }
}

// ---- drawables and make-current ----

/// The surface of a drawable; a window seen for the first time gets one for `k`.
fn surface_for(
    dpy: *mut Display,
    draw: Drawable,
    k: Option<winsys::Config>,
) -> Option<*mut Surface> {
    let mut reg = registry();
    let d = display_state(&mut reg, dpy)?;
    if let Some(&s) = d.drawables.get(&draw) {
        return Some(s);
    }
    let k = k?;
    let x = xlib()?;
    // SAFETY: the application's open display.
    let (w, h, _) = unsafe { x11::drawable_size(x, dpy, draw) }?;
    let target = Target::X(XTarget::new(dpy, draw, true, k.visual?));
    let s = Box::into_raw(Surface::new(k, w, h, target));
    // SAFETY: just created.
    unsafe { (*s).handle = draw as usize };
    d.drawables.insert(draw, s);
    Some(s)
}

fn make_current(
    dpy: *mut Display,
    draw: GLXDrawable,
    read: GLXDrawable,
    ctx: GLXContext,
    minor: u8,
) -> Bool {
    if ctx.is_null() {
        if draw != 0 || read != 0 {
            x_error(dpy, BAD_MATCH, false, draw, minor);
            return FALSE;
        }
        let cur = entry::current();
        // SAFETY: the current context is live.
        if unsafe { cur.as_ref() }.is_some_and(|c| c.ws.api == Api::Glx) {
            // SAFETY: null releases this thread's context.
            let _ = unsafe {
                winsys::make_current(
                    std::ptr::null_mut(),
                    std::ptr::null_mut(),
                    std::ptr::null_mut(),
                )
            };
        }
        return TRUE;
    }
    if !registry().contexts.contains(&(ctx as usize)) {
        x_error(dpy, GLX_BAD_CONTEXT_ERR, true, ctx as c_ulong, minor);
        return FALSE;
    }
    if draw == 0 || read == 0 {
        x_error(dpy, BAD_MATCH, false, 0, minor);
        return FALSE;
    }
    // SAFETY: a live GLX context.
    let config = unsafe { &*(ctx as *mut OsContext) }.ws.config;
    let Some(ds) = surface_for(dpy, draw, config) else {
        x_error(dpy, GLX_BAD_DRAWABLE_ERR, true, draw, minor);
        return FALSE;
    };
    let rs = if read == draw {
        ds
    } else {
        static NOTE: AtomicBool = AtomicBool::new(false);
        entry::note_once(&NOTE, "glXMakeContextCurrent: a read drawable other than the draw drawable is not supported; reads come from the draw drawable");
        match surface_for(dpy, read, config) {
            Some(s) => s,
            None => {
                x_error(dpy, GLX_BAD_DRAWABLE_ERR, true, read, minor);
                return FALSE;
            }
        }
    };
    // SAFETY: a surface of this display.
    let sc = unsafe { &*ds }.config;
    if let Some(k) = config {
        if (k.depth, k.stencil) != (sc.depth, sc.stencil) {
            x_error(dpy, BAD_MATCH, false, draw, minor);
            return FALSE;
        }
    }
    // SAFETY: live context and surfaces.
    match unsafe { winsys::make_current(ctx as *mut OsContext, ds, rs) } {
        Ok(()) => TRUE,
        Err(_) => {
            x_error(dpy, BAD_ACCESS, false, draw, minor);
            FALSE
        }
    }
}

#[no_mangle]
pub extern "C" fn glXMakeCurrent(dpy: *mut Display, draw: GLXDrawable, ctx: GLXContext) -> Bool {
    make_current(dpy, draw, draw, ctx, 5)
}

#[no_mangle]
pub extern "C" fn glXMakeContextCurrent(
    dpy: *mut Display,
    draw: GLXDrawable,
    read: GLXDrawable,
    ctx: GLXContext,
) -> Bool {
    make_current(dpy, draw, read, ctx, 26)
}

fn current_glx() -> Option<&'static mut OsContext> {
    let c = entry::current();
    // SAFETY: the current context is live and used by this thread only.
    unsafe { c.as_mut() }.filter(|c| c.ws.api == Api::Glx)
}

#[no_mangle]
pub extern "C" fn glXGetCurrentContext() -> GLXContext {
    current_glx().map_or(std::ptr::null_mut(), |c| c as *mut OsContext as GLXContext)
}

#[no_mangle]
pub extern "C" fn glXGetCurrentDrawable() -> GLXDrawable {
    // SAFETY: a bound surface lives while bound.
    current_glx()
        .and_then(|c| unsafe { c.ws.draw.as_ref() })
        .map_or(0, |s| s.handle as GLXDrawable)
}

#[no_mangle]
pub extern "C" fn glXGetCurrentReadDrawable() -> GLXDrawable {
    // SAFETY: a bound surface lives while bound.
    current_glx()
        .and_then(|c| unsafe { c.ws.read.as_ref() })
        .map_or(0, |s| s.handle as GLXDrawable)
}

#[no_mangle]
pub extern "C" fn glXGetCurrentDisplay() -> *mut Display {
    current_glx().map_or(std::ptr::null_mut(), |c| c.ws.display as *mut Display)
}

#[no_mangle]
pub extern "C" fn glXSwapBuffers(dpy: *mut Display, draw: GLXDrawable) {
    let s = {
        let mut reg = registry();
        display_state(&mut reg, dpy).and_then(|d| d.drawables.get(&draw).copied())
    };
    let Some(s) = s else {
        x_error(dpy, GLX_BAD_DRAWABLE_ERR, true, draw, 11);
        return;
    };
    match current_glx() {
        // SAFETY: the surface is bound to the current context.
        Some(c) if c.ws.draw == s => winsys::swap(c, unsafe { &mut *s }),
        _ => {
            // SAFETY: a surface of this display; not bound to this thread's context.
            if !unsafe { winsys::surface_bound(s) } {
                // SAFETY: as above; no context holds it.
                winsys::swap_unbound(unsafe { &mut *s });
            }
        }
    }
}

#[no_mangle]
pub extern "C" fn glXWaitGL() {
    if current_glx().is_some() {
        // SAFETY: glFinish on the current context (presents a single-buffered drawable).
        unsafe { crate::glFinish() };
    }
}

#[no_mangle]
pub extern "C" fn glXWaitX() {
    let (Some(c), Some(x)) = (current_glx(), x11::xlib().ok()) else {
        return;
    };
    // SAFETY: the display of the current context.
    unsafe { (x.XSync)(c.ws.display as *mut Display, 0) };
}

fn add_drawable(dpy: *mut Display, id: Drawable, s: Box<Surface>) -> bool {
    let mut reg = registry();
    let Some(d) = display_state(&mut reg, dpy) else {
        return false;
    };
    let s = Box::into_raw(s);
    // SAFETY: just created.
    unsafe { (*s).handle = id as usize };
    if let Some(old) = d.drawables.insert(id, s) {
        // SAFETY: the replaced surface was this display's.
        unsafe { winsys::destroy_surface(old) };
    }
    true
}

fn remove_drawable(dpy: *mut Display, id: Drawable) -> bool {
    let mut reg = registry();
    let Some(d) = display_state(&mut reg, dpy) else {
        return false;
    };
    match d.drawables.remove(&id) {
        Some(s) => {
            // SAFETY: a surface of this display, now out of its map.
            unsafe { winsys::destroy_surface(s) };
            true
        }
        None => false,
    }
}

fn x_drawable(dpy: *mut Display, k: Config, id: Drawable, window: bool) -> Option<Box<Surface>> {
    let x = xlib()?;
    // SAFETY: the application's open display.
    let (w, h, _) = unsafe { x11::drawable_size(x, dpy, id) }?;
    Some(Surface::new(
        k,
        w,
        h,
        Target::X(XTarget::new(dpy, id, window, k.visual?)),
    ))
}

/// # Safety
/// `vis` is a valid XVisualInfo.
#[no_mangle]
pub unsafe extern "C" fn glXCreateGLXPixmap(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    pixmap: x11::Pixmap,
) -> GLXDrawable {
    let k = {
        let mut reg = registry();
        let Some(d) = display_state(&mut reg, dpy) else {
            return 0;
        };
        // SAFETY: per the contract.
        unsafe { vis.as_ref() }
            .and_then(|v| config_for_visual(d, v))
            .map(|k| unsafe { &*k }.config)
    };
    let Some(k) = k else {
        x_error(dpy, BAD_VALUE, false, 0, 13);
        return 0;
    };
    match x_drawable(dpy, k, pixmap, false).map(|s| add_drawable(dpy, pixmap, s)) {
        Some(true) => pixmap,
        _ => {
            x_error(dpy, GLX_BAD_PIXMAP_ERR, true, pixmap, 13);
            0
        }
    }
}

#[no_mangle]
pub extern "C" fn glXDestroyGLXPixmap(dpy: *mut Display, pixmap: GLXDrawable) {
    if !remove_drawable(dpy, pixmap) {
        x_error(dpy, GLX_BAD_PIXMAP_ERR, true, pixmap, 15);
    }
}

fn create_x_drawable(
    dpy: *mut Display,
    config: GLXFBConfig,
    id: Drawable,
    window: bool,
    minor: u8,
) -> GLXDrawable {
    let Some(k) = fbconfig_ptr(dpy, config) else {
        x_error(dpy, GLX_BAD_FBCONFIG_ERR, true, 0, minor);
        return 0;
    };
    // SAFETY: a config of this display.
    let k = unsafe { &*k }.config;
    match x_drawable(dpy, k, id, window).map(|s| add_drawable(dpy, id, s)) {
        Some(true) => id,
        _ => {
            let e = if window {
                GLX_BAD_DRAWABLE_ERR
            } else {
                GLX_BAD_PIXMAP_ERR
            };
            x_error(dpy, e, true, id, minor);
            0
        }
    }
}

#[no_mangle]
pub extern "C" fn glXCreatePixmap(
    dpy: *mut Display,
    config: GLXFBConfig,
    pixmap: x11::Pixmap,
    _attribs: *const c_int,
) -> GLXDrawable {
    create_x_drawable(dpy, config, pixmap, false, 22)
}

#[no_mangle]
pub extern "C" fn glXDestroyPixmap(dpy: *mut Display, pixmap: GLXDrawable) {
    if !remove_drawable(dpy, pixmap) {
        x_error(dpy, GLX_BAD_PIXMAP_ERR, true, pixmap, 23);
    }
}

#[no_mangle]
pub extern "C" fn glXCreateWindow(
    dpy: *mut Display,
    config: GLXFBConfig,
    win: x11::Window,
    _attribs: *const c_int,
) -> GLXDrawable {
    create_x_drawable(dpy, config, win, true, 31)
}

#[no_mangle]
pub extern "C" fn glXDestroyWindow(dpy: *mut Display, win: GLXDrawable) {
    if !remove_drawable(dpy, win) {
        x_error(dpy, GLX_BAD_DRAWABLE_ERR, true, win, 32);
    }
}

/// # Safety
/// `attribs` is null or None-terminated.
#[no_mangle]
pub unsafe extern "C" fn glXCreatePbuffer(
    dpy: *mut Display,
    config: GLXFBConfig,
    attribs: *const c_int,
) -> GLXDrawable {
    let Some(x) = xlib() else { return 0 };
    let Some(k) = fbconfig_ptr(dpy, config) else {
        x_error(dpy, GLX_BAD_FBCONFIG_ERR, true, 0, 27);
        return 0;
    };
    // SAFETY: a config of this display.
    let (k, screen) = unsafe { ((*k).config, (*k).screen) };
    let (mut w, mut h, mut largest) = (0, 0, false);
    let mut i = 0;
    while !attribs.is_null() {
        // SAFETY: per the contract.
        let name = unsafe { *attribs.add(i) };
        if name == 0 {
            break;
        }
        // SAFETY: as above.
        let value = unsafe { *attribs.add(i + 1) };
        match name {
            GLX_PBUFFER_WIDTH => w = value,
            GLX_PBUFFER_HEIGHT => h = value,
            GLX_LARGEST_PBUFFER => largest = value != 0,
            GLX_PRESERVED_CONTENTS => {}
            _ => {
                x_error(dpy, BAD_VALUE, false, name as c_ulong, 27);
                return 0;
            }
        }
        i += 2;
    }
    let max = crate::osmesa::MAX_SIZE;
    if w < 0 || h < 0 || (!largest && (w > max || h > max)) {
        x_error(dpy, BAD_ALLOC, false, 0, 27);
        return 0;
    }
    // A real XID for the pbuffer: a 1×1 pixmap's (freed with the pbuffer).
    // SAFETY: the application's open display.
    let id = unsafe {
        let root = (x.XRootWindow)(dpy, screen);
        (x.XCreatePixmap)(dpy, root, 1, 1, k.visual.map_or(24, |v| v.depth) as c_uint)
    };
    let s = Surface::new(
        k,
        w.min(max) as usize,
        h.min(max) as usize,
        Target::Offscreen,
    );
    if id == 0 || !add_drawable(dpy, id, s) {
        return 0;
    }
    id
}

/// # Safety
/// `dpy` is the application's open display.
#[no_mangle]
pub unsafe extern "C" fn glXDestroyPbuffer(dpy: *mut Display, pbuf: GLXDrawable) {
    if !remove_drawable(dpy, pbuf) {
        x_error(dpy, GLX_BAD_PBUFFER_ERR, true, pbuf, 28);
        return;
    }
    if let Some(x) = xlib() {
        // SAFETY: the pixmap created for this pbuffer's id.
        unsafe { (x.XFreePixmap)(dpy, pbuf) };
    }
}

/// # Safety
/// `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn glXQueryDrawable(
    dpy: *mut Display,
    draw: GLXDrawable,
    attr: c_int,
    value: *mut c_uint,
) {
    let s = {
        let mut reg = registry();
        display_state(&mut reg, dpy).and_then(|d| d.drawables.get(&draw).copied())
    };
    let Some(s) = s else {
        x_error(dpy, GLX_BAD_DRAWABLE_ERR, true, draw, 29);
        return;
    };
    // SAFETY: a surface of this display.
    let s = unsafe { &*s };
    let v = match attr {
        GLX_WIDTH => s.width as c_uint,
        GLX_HEIGHT => s.height as c_uint,
        GLX_PRESERVED_CONTENTS => 1,
        GLX_LARGEST_PBUFFER => 0,
        GLX_FBCONFIG_ID => s.config.id as c_uint,
        _ => {
            x_error(dpy, BAD_VALUE, false, attr as c_ulong, 29);
            return;
        }
    };
    if !value.is_null() {
        // SAFETY: checked non-null.
        unsafe { *value = v };
    }
}

static EVENT_MASKS: Mutex<Vec<(usize, Drawable, c_ulong)>> = Mutex::new(Vec::new());

/// fixedgl sends no GLX events (pbuffer contents are never clobbered); the mask is kept.
#[no_mangle]
pub extern "C" fn glXSelectEvent(dpy: *mut Display, draw: GLXDrawable, mask: c_ulong) {
    let mut m = EVENT_MASKS.lock().unwrap_or_else(PoisonError::into_inner);
    m.retain(|&(d, w, _)| (d, w) != (dpy as usize, draw));
    m.push((dpy as usize, draw, mask));
}

/// # Safety
/// `mask` is writable.
#[no_mangle]
pub unsafe extern "C" fn glXGetSelectedEvent(
    dpy: *mut Display,
    draw: GLXDrawable,
    mask: *mut c_ulong,
) {
    let m = EVENT_MASKS.lock().unwrap_or_else(PoisonError::into_inner);
    let v = m
        .iter()
        .find(|&&(d, w, _)| (d, w) == (dpy as usize, draw))
        .map_or(0, |e| e.2);
    if !mask.is_null() {
        // SAFETY: checked non-null.
        unsafe { *mask = v };
    }
}

// ---- fonts ----

/// The glyph metrics of character `c`, None if the font has no such character (Mesa's
/// xfont.c isvalid).
///
/// # Safety
/// `fs` is a font structure from XQueryFont.
unsafe fn glyph(fs: &x11::XFontStruct, c: c_uint) -> Option<x11::XCharStruct> {
    let rows = fs.max_byte1 - fs.min_byte1 + 1;
    let pages = fs.max_char_or_byte2 - fs.min_char_or_byte2 + 1;
    let index = if rows == 1 {
        if c < fs.min_char_or_byte2 || c > fs.max_char_or_byte2 {
            return None;
        }
        c - fs.min_char_or_byte2
    } else {
        let (b1, b2) = (c >> 8, c & 0xff);
        if b2 < fs.min_char_or_byte2
            || b2 > fs.max_char_or_byte2
            || b1 < fs.min_byte1
            || b1 > fs.max_byte1
        {
            return None;
        }
        (b1 - fs.min_byte1) * pages + (b2 - fs.min_char_or_byte2)
    };
    if fs.per_char.is_null() {
        return Some(fs.min_bounds);
    }
    // SAFETY: per_char has an entry for every character of the font's range.
    Some(unsafe { *fs.per_char.add(index as usize) })
}

/// glXUseXFont: display lists `list_base + i` drawing glyph `first + i` with glBitmap, each
/// glyph rasterized by the X server into a 1-bit pixmap and read back (GLX 1.4 §3.3.10, the
/// algorithm of Mesa's xfont.c). The lists work once glBitmap is implemented in the core.
#[no_mangle]
pub extern "C" fn glXUseXFont(font: x11::Font, first: c_int, count: c_int, list_base: c_int) {
    let Some(c) = current_glx() else { return };
    let Some(x) = xlib() else { return };
    let dpy = c.ws.display as *mut Display;
    let screen = c.ws.config.and_then(|k| k.visual).map_or(0, |v| v.screen);
    // SAFETY: Xlib calls on the current context's open display; every image, pixmap, GC and
    // font structure created here is freed here; GL calls go to the current context.
    unsafe {
        let fs = (x.XQueryFont)(dpy, font);
        if fs.is_null() {
            c.record_error(GL_INVALID_VALUE);
            return;
        }
        let f = &*fs;
        let root = (x.XRootWindow)(dpy, screen);
        let tmp = (x.XCreatePixmap)(dpy, root, 10, 10, 1);
        let gc = (x.XCreateGC)(dpy, tmp, 0, std::ptr::null_mut());
        (x.XSetFont)(dpy, gc, f.fid);
        (x.XFreePixmap)(dpy, tmp);
        crate::glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
        crate::glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        for i in 0..count.max(0) {
            let code = (first + i) as c_uint;
            let (ch, valid) = match glyph(f, code) {
                Some(ch) => (ch, true),
                None => (f.max_bounds, false),
            };
            let width = (ch.rbearing - ch.lbearing) as i32;
            let height = (ch.ascent + ch.descent) as i32;
            let (x0, y0, dx) = (
                -ch.lbearing as f32,
                (ch.descent - 1) as f32,
                ch.width as f32,
            );
            let bm_width = (width + 7) / 8;
            crate::glNewList((list_base + i) as GLuint, GL_COMPILE);
            if valid && bm_width > 0 && height > 0 {
                let mut bm = vec![0u8; (bm_width * height) as usize];
                let pw = (8 * bm_width) as c_uint;
                let pixmap = (x.XCreatePixmap)(dpy, root, pw, height as c_uint, 1);
                (x.XSetForeground)(dpy, gc, 0);
                (x.XFillRectangle)(dpy, pixmap, gc, 0, 0, pw, height as c_uint);
                (x.XSetForeground)(dpy, gc, 1);
                let c2b = [((code >> 8) & 0xff) as u8, (code & 0xff) as u8];
                (x.XDrawString16)(
                    dpy,
                    pixmap,
                    gc,
                    -ch.lbearing as c_int,
                    ch.ascent as c_int,
                    &c2b,
                    1,
                );
                let img = (x.XGetImage)(dpy, pixmap, 0, 0, pw, height as c_uint, 1, x11::XY_PIXMAP);
                if !img.is_null() {
                    if let Some(get) = (*img).f.get_pixel {
                        for yy in 0..height {
                            for xx in 0..(8 * bm_width) {
                                if get(img, xx, yy) != 0 {
                                    bm[(bm_width * (height - yy - 1) + xx / 8) as usize] |=
                                        1 << (7 - xx % 8);
                                }
                            }
                        }
                    }
                    if let Some(d) = (*img).f.destroy_image {
                        d(img);
                    }
                }
                (x.XFreePixmap)(dpy, pixmap);
                crate::glBitmap(width, height, x0, y0, dx, 0.0, bm.as_ptr());
            } else {
                crate::glBitmap(0, 0, 0.0, 0.0, dx, 0.0, std::ptr::null());
            }
            crate::glEndList();
        }
        crate::glPopClientAttrib();
        (x.XFreeFontInfo)(std::ptr::null_mut(), fs, 1);
        (x.XFreeGC)(dpy, gc);
    }
}

// ---- extension not provided ----

/// GLX_EXT_texture_from_pixmap is not provided.
#[no_mangle]
pub extern "C" fn glXBindTexImageEXT(
    dpy: *mut Display,
    draw: GLXDrawable,
    _buffer: c_int,
    _attribs: *const c_int,
) {
    static NOTE: AtomicBool = AtomicBool::new(false);
    entry::note_once(
        &NOTE,
        "GLX_EXT_texture_from_pixmap is not provided (glXBindTexImageEXT: BadMatch)",
    );
    x_error(dpy, BAD_MATCH, false, draw, 16);
}

#[no_mangle]
pub extern "C" fn glXReleaseTexImageEXT(dpy: *mut Display, draw: GLXDrawable, buffer: c_int) {
    glXBindTexImageEXT(dpy, draw, buffer, std::ptr::null());
}

// ---- GetProcAddress ----

fn glx_proc(name: &[u8]) -> Option<*const c_void> {
    macro_rules! procs {
        ($($f:ident),*) => {
            match name {
                $(n if n == stringify!($f).as_bytes() => Some($f as *const c_void),)*
                _ => None,
            }
        };
    }
    procs!(
        glXQueryExtension,
        glXQueryVersion,
        glXQueryExtensionsString,
        glXGetClientString,
        glXQueryServerString,
        glXChooseVisual,
        glXGetConfig,
        glXGetFBConfigs,
        glXChooseFBConfig,
        glXGetFBConfigAttrib,
        glXGetVisualFromFBConfig,
        glXCreateContext,
        glXCreateNewContext,
        glXCreateContextAttribsARB,
        glXDestroyContext,
        glXIsDirect,
        glXQueryContext,
        glXCopyContext,
        glXMakeCurrent,
        glXMakeContextCurrent,
        glXGetCurrentContext,
        glXGetCurrentDrawable,
        glXGetCurrentReadDrawable,
        glXGetCurrentDisplay,
        glXSwapBuffers,
        glXWaitGL,
        glXWaitX,
        glXCreateGLXPixmap,
        glXDestroyGLXPixmap,
        glXCreatePixmap,
        glXDestroyPixmap,
        glXCreateWindow,
        glXDestroyWindow,
        glXCreatePbuffer,
        glXDestroyPbuffer,
        glXQueryDrawable,
        glXSelectEvent,
        glXGetSelectedEvent,
        glXUseXFont,
        glXGetProcAddress,
        glXGetProcAddressARB
    )
}

/// Every GL and GLX entry point by name; null for any other name.
///
/// # Safety
/// `name` is null or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddressARB(name: *const u8) -> *const c_void {
    if name.is_null() {
        return std::ptr::null();
    }
    // SAFETY: NUL-terminated per the contract.
    let n = unsafe { CStr::from_ptr(name as *const c_char) }.to_bytes();
    glx_proc(n)
        .or_else(|| crate::gl_proc_address(n))
        .unwrap_or(std::ptr::null())
}

/// # Safety
/// `name` is null or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddress(name: *const u8) -> *const c_void {
    // SAFETY: same contract.
    unsafe { glXGetProcAddressARB(name) }
}
