//! The Xlib calls GLX needs, loaded from libX11.so.6 at run time (dlopen through
//! `libloading`): the workspace builds and tests without X headers or libraries, and a
//! program that never calls glX* never loads X. The structures are Xlib.h's x86-64/LP64
//! layouts.

use std::ffi::{c_char, c_int, c_long, c_uint, c_ulong, c_void};
use std::sync::OnceLock;

pub type Display = c_void;
pub type Xid = c_ulong;
pub type Window = Xid;
pub type Drawable = Xid;
pub type Pixmap = Xid;
pub type Font = Xid;
pub type Gc = *mut c_void;
pub type Bool = c_int;
pub type Status = c_int;

pub const TRUE_COLOR: c_int = 4;
pub const DIRECT_COLOR: c_int = 5;
pub const Z_PIXMAP: c_int = 2;
pub const XY_PIXMAP: c_int = 1;
pub const LSB_FIRST: c_int = 0;
pub const VISUAL_ID_MASK: c_long = 0x1;
pub const VISUAL_SCREEN_MASK: c_long = 0x2;
pub const ALL_PLANES: c_ulong = !0;
pub const GC_FOREGROUND: c_ulong = 1 << 2;
pub const GC_BACKGROUND: c_ulong = 1 << 3;
pub const GC_FONT: c_ulong = 1 << 14;

/// XVisualInfo.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct XVisualInfo {
    pub visual: *mut c_void,
    pub visualid: c_ulong,
    pub screen: c_int,
    pub depth: c_int,
    pub class: c_int,
    pub red_mask: c_ulong,
    pub green_mask: c_ulong,
    pub blue_mask: c_ulong,
    pub colormap_size: c_int,
    pub bits_per_rgb: c_int,
}

/// XImage's function table.
#[repr(C)]
pub struct XImageFuncs {
    pub create_image: *mut c_void,
    pub destroy_image: Option<unsafe extern "C" fn(*mut XImage) -> c_int>,
    pub get_pixel: Option<unsafe extern "C" fn(*mut XImage, c_int, c_int) -> c_ulong>,
    pub put_pixel: Option<unsafe extern "C" fn(*mut XImage, c_int, c_int, c_ulong) -> c_int>,
    pub sub_image: *mut c_void,
    pub add_pixel: *mut c_void,
}

/// XImage.
#[repr(C)]
pub struct XImage {
    pub width: c_int,
    pub height: c_int,
    pub xoffset: c_int,
    pub format: c_int,
    pub data: *mut c_char,
    pub byte_order: c_int,
    pub bitmap_unit: c_int,
    pub bitmap_bit_order: c_int,
    pub bitmap_pad: c_int,
    pub depth: c_int,
    pub bytes_per_line: c_int,
    pub bits_per_pixel: c_int,
    pub red_mask: c_ulong,
    pub green_mask: c_ulong,
    pub blue_mask: c_ulong,
    pub obdata: *mut c_char,
    pub f: XImageFuncs,
}

/// XCharStruct.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct XCharStruct {
    pub lbearing: i16,
    pub rbearing: i16,
    pub width: i16,
    pub ascent: i16,
    pub descent: i16,
    pub attributes: u16,
}

/// XFontStruct.
#[repr(C)]
pub struct XFontStruct {
    pub ext_data: *mut c_void,
    pub fid: Font,
    pub direction: c_uint,
    pub min_char_or_byte2: c_uint,
    pub max_char_or_byte2: c_uint,
    pub min_byte1: c_uint,
    pub max_byte1: c_uint,
    pub all_chars_exist: Bool,
    pub default_char: c_uint,
    pub n_properties: c_int,
    pub properties: *mut c_void,
    pub min_bounds: XCharStruct,
    pub max_bounds: XCharStruct,
    pub per_char: *mut XCharStruct,
    pub ascent: c_int,
    pub descent: c_int,
}

/// XErrorEvent.
#[repr(C)]
pub struct XErrorEvent {
    pub type_: c_int,
    pub display: *mut Display,
    pub resourceid: Xid,
    pub serial: c_ulong,
    pub error_code: u8,
    pub request_code: u8,
    pub minor_code: u8,
}

pub type ErrorHandler = Option<unsafe extern "C" fn(*mut Display, *mut XErrorEvent) -> c_int>;

macro_rules! xlib {
    ($($name:ident: fn($($arg:ty),*) $(-> $ret:ty)?;)*) => {
        /// The libX11 entry points, resolved once.
        #[allow(non_snake_case)]
        pub struct Xlib {
            _lib: libloading::Library,
            $(pub $name: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)*
        }

        impl Xlib {
            fn load() -> Result<Xlib, String> {
                // SAFETY: libX11's initialisers have no preconditions; every symbol is read
                // with its Xlib.h signature.
                unsafe {
                    let lib = libloading::Library::new("libX11.so.6")
                        .map_err(|e| format!("cannot load libX11.so.6: {e}"))?;
                    $(let $name = *lib
                        .get::<unsafe extern "C" fn($($arg),*) $(-> $ret)?>(
                            concat!(stringify!($name), "\0").as_bytes(),
                        )
                        .map_err(|e| format!("libX11.so.6 has no {}: {e}", stringify!($name)))?;)*
                    Ok(Xlib { _lib: lib, $($name,)* })
                }
            }
        }
    };
}

xlib! {
    XGetVisualInfo: fn(*mut Display, c_long, *mut XVisualInfo, *mut c_int) -> *mut XVisualInfo;
    XFree: fn(*mut c_void) -> c_int;
    XDefaultScreen: fn(*mut Display) -> c_int;
    XScreenCount: fn(*mut Display) -> c_int;
    XRootWindow: fn(*mut Display, c_int) -> Window;
    XGetGeometry: fn(*mut Display, Drawable, *mut Window, *mut c_int, *mut c_int, *mut c_uint,
        *mut c_uint, *mut c_uint, *mut c_uint) -> Status;
    XCreateGC: fn(*mut Display, Drawable, c_ulong, *mut c_void) -> Gc;
    XFreeGC: fn(*mut Display, Gc) -> c_int;
    XCreateImage: fn(*mut Display, *mut c_void, c_uint, c_int, c_int, *mut c_char, c_uint,
        c_uint, c_int, c_int) -> *mut XImage;
    XPutImage: fn(*mut Display, Drawable, Gc, *mut XImage, c_int, c_int, c_int, c_int, c_uint,
        c_uint) -> c_int;
    XGetImage: fn(*mut Display, Drawable, c_int, c_int, c_uint, c_uint, c_ulong, c_int)
        -> *mut XImage;
    XFlush: fn(*mut Display) -> c_int;
    XSync: fn(*mut Display, Bool) -> c_int;
    XCreatePixmap: fn(*mut Display, Drawable, c_uint, c_uint, c_uint) -> Pixmap;
    XFreePixmap: fn(*mut Display, Pixmap) -> c_int;
    XSetErrorHandler: fn(ErrorHandler) -> ErrorHandler;
    XQueryExtension: fn(*mut Display, *const c_char, *mut c_int, *mut c_int, *mut c_int) -> Bool;
    XQueryFont: fn(*mut Display, Font) -> *mut XFontStruct;
    XFreeFontInfo: fn(*mut *mut c_char, *mut XFontStruct, c_int) -> c_int;
    XSetFont: fn(*mut Display, Gc, Font) -> c_int;
    XSetForeground: fn(*mut Display, Gc, c_ulong) -> c_int;
    XSetBackground: fn(*mut Display, Gc, c_ulong) -> c_int;
    XFillRectangle: fn(*mut Display, Drawable, Gc, c_int, c_int, c_uint, c_uint) -> c_int;
    XDrawString: fn(*mut Display, Drawable, Gc, c_int, c_int, *const c_char, c_int) -> c_int;
    XDrawString16: fn(*mut Display, Drawable, Gc, c_int, c_int, *const [u8; 2], c_int) -> c_int;
}

/// libX11, loaded at the first GLX call that needs it; the error names what failed.
pub fn xlib() -> Result<&'static Xlib, &'static str> {
    static X: OnceLock<Result<Xlib, String>> = OnceLock::new();
    X.get_or_init(Xlib::load).as_ref().map_err(|e| e.as_str())
}

/// Errors reported while [`trap_errors`] runs; the last one's code.
static TRAPPED: std::sync::atomic::AtomicI32 = std::sync::atomic::AtomicI32::new(0);

unsafe extern "C" fn trap(_: *mut Display, e: *mut XErrorEvent) -> c_int {
    // SAFETY: Xlib passes a valid event.
    let code = unsafe { (*e).error_code };
    TRAPPED.store(code as i32, std::sync::atomic::Ordering::Relaxed);
    0
}

/// Runs `f` with X errors caught instead of reaching the program's handler (the default one
/// exits), syncing before and after; returns f's result and the X error code, 0 for none.
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn trap_errors<R>(x: &Xlib, dpy: *mut Display, f: impl FnOnce() -> R) -> (R, i32) {
    // SAFETY: `dpy` is open (the contract); the handler is restored before return.
    unsafe {
        (x.XSync)(dpy, 0);
        TRAPPED.store(0, std::sync::atomic::Ordering::Relaxed);
        let old = (x.XSetErrorHandler)(Some(trap));
        let r = f();
        (x.XSync)(dpy, 0);
        (x.XSetErrorHandler)(old);
        (r, TRAPPED.load(std::sync::atomic::Ordering::Relaxed))
    }
}

/// The size of a drawable, None if the server does not know it.
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn drawable_size(
    x: &Xlib,
    dpy: *mut Display,
    d: Drawable,
) -> Option<(usize, usize, u32)> {
    let (mut root, mut px, mut py, mut w, mut h, mut bw, mut depth) = (0, 0, 0, 0, 0, 0, 0);
    // SAFETY: `dpy` is open (the contract); every out pointer is a local.
    let (ok, err) = unsafe {
        trap_errors(x, dpy, || {
            (x.XGetGeometry)(
                dpy, d, &mut root, &mut px, &mut py, &mut w, &mut h, &mut bw, &mut depth,
            )
        })
    };
    (ok != 0 && err == 0).then_some((w as usize, h as usize, depth))
}
