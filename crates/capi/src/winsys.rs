//! What GLX and EGL share: framebuffer configurations, surfaces (a drawable's colour, depth
//! and stencil buffers, held by the surface while no context is bound to it and by the
//! context while it is), binding a context to a surface, and presenting a surface's image to
//! an X drawable with XPutImage.
//!
//! A context made current on a surface takes the surface's buffers
//! ([`gl::Context::replace_framebuffer`]) and gives them back when it is released, so the
//! buffers belong to the drawable as GLX and EGL define it. The drawable's size is read at
//! make-current and at swap (as Mesa's xlib driver does); a new size gives new buffers.

use std::ffi::c_int;
use std::sync::{Mutex, MutexGuard, PoisonError};
use std::thread::ThreadId;

use gl::raster::{ColorFormat, Framebuffer};
use gl::*;

use crate::entry;
use crate::osmesa::OsContext;
use crate::x11;

/// A framebuffer configuration (GLXFBConfig, EGLConfig): RGBA8 colour (fixedgl's colour
/// buffer stores 8 bits per channel, alpha included), optional depth and stencil.
#[derive(Clone, Copy, Debug)]
pub struct Config {
    pub id: i32,
    pub depth: u8,
    pub stencil: u8,
    pub double: bool,
    /// GLX: the X visual whose windows the configuration draws to.
    pub visual: Option<x11::XVisualInfo>,
}

impl Config {
    pub const RGBA_BITS: [u8; 4] = [8, 8, 8, 8];

    /// The depth/stencil pairs offered, as Mesa's swrast offers them (less depth 32: fixedgl
    /// stores at most 24 depth bits).
    pub const DEPTH_STENCIL: [(u8, u8); 4] = [(0, 0), (16, 0), (24, 0), (24, 8)];

    fn framebuffer(&self, w: usize, h: usize) -> Framebuffer {
        Framebuffer::new(
            w,
            h,
            ColorFormat::Rgba8,
            self.depth as u32,
            self.stencil as u32,
        )
    }
}

/// Where a surface's image goes.
pub enum Target {
    /// A pbuffer (GLX or EGL): the image stays in the surface.
    Offscreen,
    /// An X window or pixmap, written with XPutImage.
    X(XTarget),
}

/// An X drawable and what presenting to it needs.
pub struct XTarget {
    pub dpy: *mut x11::Display,
    pub drawable: x11::Drawable,
    pub is_window: bool,
    pub visual: x11::XVisualInfo,
    gc: x11::Gc,
    image: *mut x11::XImage,
    pixels: Vec<u32>,
}

impl XTarget {
    pub fn new(
        dpy: *mut x11::Display,
        drawable: x11::Drawable,
        is_window: bool,
        visual: x11::XVisualInfo,
    ) -> XTarget {
        XTarget {
            dpy,
            drawable,
            is_window,
            visual,
            gc: std::ptr::null_mut(),
            image: std::ptr::null_mut(),
            pixels: Vec::new(),
        }
    }

    /// The drawable's size now, if the server knows the drawable.
    fn size(&self) -> Option<(usize, usize)> {
        let x = x11::xlib().ok()?;
        // SAFETY: the application keeps the display open while its GLX drawables exist.
        unsafe { x11::drawable_size(x, self.dpy, self.drawable) }.map(|(w, h, _)| (w, h))
    }

    /// Writes `fb` (bottom row first) to the drawable, top row first.
    fn present(&mut self, fb: &Framebuffer) {
        let Ok(x) = x11::xlib() else { return };
        let (w, h) = (fb.width, fb.height);
        if w == 0 || h == 0 {
            return;
        }
        // SAFETY: `dpy` is the application's open display and `drawable` one of its drawables;
        // the image's data pointer is our own `pixels` buffer, detached before destruction.
        unsafe {
            if self.gc.is_null() {
                self.gc = (x.XCreateGC)(self.dpy, self.drawable, 0, std::ptr::null_mut());
            }
            if !self.image.is_null()
                && ((*self.image).width as usize != w || (*self.image).height as usize != h)
            {
                self.free_image();
            }
            if self.image.is_null() {
                self.pixels = vec![0; w * h];
                let img = (x.XCreateImage)(
                    self.dpy,
                    self.visual.visual,
                    self.visual.depth as u32,
                    x11::Z_PIXMAP,
                    0,
                    self.pixels.as_mut_ptr() as *mut std::ffi::c_char,
                    w as u32,
                    h as u32,
                    32,
                    (w * 4) as c_int,
                );
                if img.is_null() {
                    return;
                }
                if (*img).bits_per_pixel != 32 {
                    static BPP: std::sync::atomic::AtomicBool =
                        std::sync::atomic::AtomicBool::new(false);
                    entry::note_once(&BPP, "X visuals whose pixels are not 32 bits are not supported; nothing is presented");
                    (*img).data = std::ptr::null_mut();
                    if let Some(d) = (*img).f.destroy_image {
                        d(img);
                    }
                    return;
                }
                // The pixels below are packed in this machine's byte order; Xlib swaps them
                // for a server of the other order.
                (*img).byte_order = if cfg!(target_endian = "little") {
                    x11::LSB_FIRST
                } else {
                    1
                };
                self.image = img;
            }
            let shift = |m: u64| m.trailing_zeros();
            let v = &self.visual;
            let (rs, gs, bs) = (shift(v.red_mask), shift(v.green_mask), shift(v.blue_mask));
            let bits = |m: u64| m.count_ones();
            let (rb, gb, bb) = (bits(v.red_mask), bits(v.green_mask), bits(v.blue_mask));
            let q = |c: u8, b: u32| (c as u32) >> (8 - b.min(8));
            if let gl::raster::framebuffer::ColorBuffer::Rgba8(src) = &fb.color {
                for y in 0..h {
                    let row = &src[fb.index(0, h - 1 - y)..][..w];
                    let dst = &mut self.pixels[y * w..(y + 1) * w];
                    for (d, p) in dst.iter_mut().zip(row) {
                        *d = (q(p[0], rb) << rs) | (q(p[1], gb) << gs) | (q(p[2], bb) << bs);
                    }
                }
            }
            (x.XPutImage)(
                self.dpy,
                self.drawable,
                self.gc,
                self.image,
                0,
                0,
                0,
                0,
                w as u32,
                h as u32,
            );
            (x.XFlush)(self.dpy);
        }
    }

    /// # Safety
    /// `self.image` is an XImage from XCreateImage over `self.pixels`.
    unsafe fn free_image(&mut self) {
        // SAFETY: the data is ours (a Vec): detached so that Xlib frees only the structure.
        unsafe {
            (*self.image).data = std::ptr::null_mut();
            if let Some(d) = (*self.image).f.destroy_image {
                d(self.image);
            }
        }
        self.image = std::ptr::null_mut();
    }
}

impl Drop for XTarget {
    fn drop(&mut self) {
        let Ok(x) = x11::xlib() else { return };
        // SAFETY: the GC and image were created on `dpy`, which the application keeps open
        // while its GLX drawables exist.
        unsafe {
            if !self.image.is_null() {
                self.free_image();
            }
            if !self.gc.is_null() {
                (x.XFreeGC)(self.dpy, self.gc);
            }
        }
    }
}

/// A drawable's buffers.
pub struct Surface {
    pub config: Config,
    pub width: usize,
    pub height: usize,
    /// The buffers while no context holds them.
    fb: Option<Framebuffer>,
    /// The context whose framebuffer these buffers are, or null.
    pub holder: *mut OsContext,
    pub target: Target,
    /// Destroyed by the application while bound: freed when released.
    pub doomed: bool,
    /// The application's name for it (GLX XID, EGLSurface).
    pub handle: usize,
    /// The framebuffer generation last presented (single-buffered drawables).
    presented: u64,
}

impl Surface {
    pub fn new(config: Config, width: usize, height: usize, target: Target) -> Box<Surface> {
        Box::new(Surface {
            config,
            width,
            height,
            fb: None,
            holder: std::ptr::null_mut(),
            target,
            doomed: false,
            handle: 0,
            presented: u64::MAX,
        })
    }

    /// Reads the drawable's size (X drawables); true if it changed.
    fn refresh_size(&mut self) -> bool {
        if let Target::X(t) = &self.target {
            if let Some((w, h)) = t.size() {
                if (w, h) != (self.width, self.height) {
                    self.width = w;
                    self.height = h;
                    return true;
                }
            }
        }
        false
    }
}

/// The window-system state of a context.
pub struct Binding {
    pub draw: *mut Surface,
    pub read: *mut Surface,
    /// The thread it is current on.
    pub thread: Option<ThreadId>,
    /// The viewport has been set to a surface's size (the first bind with a non-empty one).
    pub viewport_set: bool,
    /// Destroyed by the application while current: freed when released.
    pub doomed: bool,
    /// The configuration it was created for (None: EGL_NO_CONFIG_KHR or OSMesa).
    pub config: Option<Config>,
    /// The display it belongs to (Display* for GLX, the EGL display for EGL).
    pub display: usize,
    /// GLX or EGL: who created it (a context is released by the API that bound it).
    pub api: Api,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Api {
    #[default]
    OsMesa,
    Glx,
    Egl,
}

impl Default for Binding {
    fn default() -> Self {
        Binding {
            draw: std::ptr::null_mut(),
            read: std::ptr::null_mut(),
            thread: None,
            viewport_set: false,
            doomed: false,
            config: None,
            display: 0,
            api: Api::OsMesa,
        }
    }
}

/// Serialises binding and releasing across threads.
static BIND: Mutex<()> = Mutex::new(());

fn lock() -> MutexGuard<'static, ()> {
    BIND.lock().unwrap_or_else(PoisonError::into_inner)
}

/// Why a make-current failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BindError {
    /// The context is current on another thread.
    ContextBusy,
    /// The surface is bound to a context current on another thread.
    SurfaceBusy,
}

/// A window-system context: an OSMesa-style context with no user buffer.
///
/// # Safety
/// `share` is null or a live context.
pub unsafe fn new_context(
    config: Option<Config>,
    share: *mut OsContext,
    api: Api,
    display: usize,
) -> *mut OsContext {
    let (d, s) = config.map_or((24, 8), |c| (c.depth as i32, c.stencil as i32));
    // SAFETY: `share` is null or a live context (the callers check it against their lists).
    let ctx = unsafe { crate::osmesa::create(crate::osmesa::OSMESA_RGBA, d, s, 0, share) };
    // SAFETY: just created.
    if let Some(c) = unsafe { ctx.as_mut() } {
        c.ws.config = config;
        c.ws.api = api;
        c.ws.display = display;
    }
    ctx
}

/// Frees a context now (true), or when it is released if it is current somewhere (false: the
/// API's handle stays valid until then, as on Mesa, and [`crate::egl::freed`] is told).
///
/// # Safety
/// `ctx` is a live context from [`new_context`]. The caller holds no EGL or GLX lock.
pub unsafe fn destroy_context(ctx: *mut OsContext) -> bool {
    let _g = lock();
    // SAFETY: live per the contract.
    let c = unsafe { &mut *ctx };
    if c.ws.thread.is_some() {
        c.ws.doomed = true;
        return false;
    }
    entry::forget_context(ctx);
    // SAFETY: from Box::into_raw in osmesa::create; not current anywhere.
    drop(unsafe { Box::from_raw(ctx) });
    true
}

/// Frees a surface now (true), or when its context releases it (false, as for contexts).
///
/// # Safety
/// `s` is a live surface from [`Surface::new`] turned into a raw pointer. The caller holds no
/// EGL or GLX lock.
pub unsafe fn destroy_surface(s: *mut Surface) -> bool {
    let _g = lock();
    // SAFETY: live per the contract.
    let sf = unsafe { &mut *s };
    if !sf.holder.is_null() {
        sf.doomed = true;
        return false;
    }
    // SAFETY: from Box::into_raw; no context holds it.
    drop(unsafe { Box::from_raw(s) });
    true
}

/// True if `s` is bound to a context current on some thread.
///
/// # Safety
/// `s` is a live surface.
pub unsafe fn surface_bound(s: *mut Surface) -> bool {
    let _g = lock();
    // SAFETY: live per the contract.
    !unsafe { &*s }.holder.is_null()
}

/// Makes `ctx` current on this thread with `draw`/`read` (null surfaces: no default
/// framebuffer, EGL_KHR_surfaceless_context), releasing this thread's current context first.
/// A null `ctx` only releases.
///
/// # Safety
/// `ctx` and the surfaces are null or live.
pub unsafe fn make_current(
    ctx: *mut OsContext,
    draw: *mut Surface,
    read: *mut Surface,
) -> Result<(), BindError> {
    let _g = lock();
    let me = std::thread::current().id();
    let old = entry::current();
    // SAFETY: live per the contract (and the current context is live).
    unsafe {
        if let Some(c) = ctx.as_ref() {
            if c.ws.thread.is_some_and(|t| t != me) {
                return Err(BindError::ContextBusy);
            }
        }
        for s in [draw, read] {
            if let Some(s) = s.as_ref() {
                if !s.holder.is_null() && s.holder != old && s.holder != ctx {
                    return Err(BindError::SurfaceBusy);
                }
            }
        }
        if old == ctx && !ctx.is_null() && (*ctx).ws.draw == draw {
            (*ctx).ws.read = read;
            if let Some(s) = draw.as_mut() {
                follow_size(&mut *ctx, s);
            }
            return Ok(());
        }
        if !old.is_null() {
            release(old);
        }
        entry::set_current(std::ptr::null_mut());
        let Some(c) = ctx.as_mut() else { return Ok(()) };
        bind(c, draw.as_mut());
        c.ws.read = read;
        c.ws.thread = Some(me);
        entry::set_current(ctx);
    }
    Ok(())
}

/// Releases `ctx` (current on this thread): flushes it, presents a single-buffered drawable,
/// gives the surface its buffers back, and frees what was destroyed meanwhile.
///
/// # Safety
/// `ctx` is live and current on this thread; the BIND lock is held.
unsafe fn release(ctx: *mut OsContext) {
    // SAFETY: per the contract.
    let c = unsafe { &mut *ctx };
    if c.ws.api == Api::OsMesa {
        return;
    }
    let draw = c.ws.draw;
    if let Some(g) = c.gl.as_mut() {
        g.flush();
        // SAFETY: a bound surface lives until its holder releases it.
        if let Some(s) = unsafe { draw.as_mut() } {
            present_front(g, s);
            let fb = g.replace_framebuffer(Framebuffer::new(0, 0, ColorFormat::Rgba8, 0, 0));
            s.fb = Some(fb);
        }
    }
    // SAFETY: as above.
    if let Some(s) = unsafe { draw.as_mut() } {
        s.holder = std::ptr::null_mut();
        if s.doomed {
            crate::egl::freed(draw as usize);
            // SAFETY: from Box::into_raw, now held by no context.
            drop(unsafe { Box::from_raw(draw) });
        }
    }
    c.ws.draw = std::ptr::null_mut();
    c.ws.read = std::ptr::null_mut();
    c.ws.thread = None;
    if c.ws.doomed {
        crate::egl::freed(ctx as usize);
        entry::forget_context(ctx);
        // SAFETY: from Box::into_raw in osmesa::create; current nowhere now.
        drop(unsafe { Box::from_raw(ctx) });
    }
}

/// Gives `c` the buffers of `s` (or none).
fn bind(c: &mut OsContext, s: Option<&mut Surface>) {
    let me = c as *mut OsContext;
    let (w, h) = s.as_ref().map_or((0, 0), |s| (s.width, s.height));
    let config = s.as_ref().map(|s| s.config).or(c.ws.config);
    let created = c.gl.is_none();
    let g = c.gl.get_or_insert_with(|| {
        let (d, st) = config.map_or((0, 0), |k| (k.depth as u32, k.stencil as u32));
        let mut g = gl::Context::with_format(w, h, ColorFormat::Rgba8, d, st);
        g.use_shared_objects(c.objects.clone());
        g
    });
    match s {
        Some(s) => {
            s.refresh_size();
            let (w, h) = (s.width, s.height);
            let fb = match s.fb.take() {
                Some(fb) if (fb.width, fb.height) == (w, h) => fb,
                _ => s.config.framebuffer(w, h),
            };
            drop(g.replace_framebuffer(fb));
            s.holder = me;
            c.ws.draw = s as *mut Surface;
            if !c.ws.viewport_set && w > 0 && h > 0 {
                if !created {
                    g.viewport(0, 0, w as GLsizei, h as GLsizei);
                    g.scissor(0, 0, w as GLsizei, h as GLsizei);
                }
                c.ws.viewport_set = true;
            }
            g.set_reported_color_bits(None);
        }
        None => {
            if !created {
                drop(g.replace_framebuffer(Framebuffer::new(0, 0, ColorFormat::Rgba8, 0, 0)));
            }
            c.ws.draw = std::ptr::null_mut();
        }
    }
}

/// Follows a new drawable size (make-current of the bound surface again, swap).
fn follow_size(c: &mut OsContext, s: &mut Surface) {
    if s.refresh_size() {
        if let Some(g) = c.gl.as_mut() {
            g.resize(s.width, s.height);
        }
    }
}

/// Presents a single-buffered X drawable if something was drawn since it last was.
fn present_front(g: &mut gl::Context, s: &mut Surface) {
    if s.config.double {
        return;
    }
    let generation = g.framebuffer_generation();
    if generation == s.presented {
        return;
    }
    if let Target::X(t) = &mut s.target {
        t.present(g.framebuffer());
    }
    s.presented = generation;
}

/// After glFlush/glFinish: a single-buffered drawable shows what was drawn (Mesa's
/// flush_front).
pub fn flushed(c: &mut OsContext) {
    if c.ws.api == Api::OsMesa {
        return;
    }
    // SAFETY: a bound surface lives until its holder releases it.
    if let (Some(g), Some(s)) = (c.gl.as_mut(), unsafe { c.ws.draw.as_mut() }) {
        present_front(g, s);
    }
}

/// glXSwapBuffers/eglSwapBuffers on the surface bound to `c`: a double-buffered drawable
/// shows the back buffer (which keeps its contents, as on Mesa); the drawable's new size, if
/// any, takes effect afterwards.
pub fn swap(c: &mut OsContext, s: &mut Surface) {
    let Some(g) = c.gl.as_mut() else { return };
    g.flush();
    if s.config.double {
        if let Target::X(t) = &mut s.target {
            t.present(g.framebuffer());
        }
    } else {
        present_front(g, s);
    }
    follow_size(c, s);
}

/// Presents an unbound surface's buffers (glXSwapBuffers on a drawable no context holds).
pub fn swap_unbound(s: &mut Surface) {
    if let (Some(fb), Target::X(t)) = (s.fb.as_ref(), &mut s.target) {
        if s.config.double {
            t.present(fb);
        }
    }
}
