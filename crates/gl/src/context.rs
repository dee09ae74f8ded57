//! The GL context: API-visible state, the sticky error flag (GL 2.1 §2.5), derived state kept
//! up to date through dirty flags, and the framebuffer it draws into.

use glam::{Mat3, Mat4, Vec4};
use raster::{ColorFormat, Framebuffer};

use crate::arrays::ClientArrays;
use crate::assembly::Primitive;
use crate::enums::*;
use crate::state::*;
use crate::tnl::lighting::LightingSetup;
use crate::types::*;

/// Dirty bits for derived state.
pub(crate) mod dirty {
    pub const MATRIX: u32 = 1;
    pub const LIGHTING: u32 = 2;
}

/// State derived from the API state, recomputed when its dirty bit is set.
#[derive(Clone, Debug)]
pub(crate) struct Derived {
    pub mvp: Mat4,
    pub modelview: Mat4,
    /// Inverse-transpose of the upper 3×3 of the modelview (§2.11.3).
    pub normal_matrix: Mat3,
    /// GL_RESCALE_NORMAL factor: 1 / |third row of MV⁻¹| (mesa-behaviour.md §1.1).
    pub rescale: f32,
    pub lighting: LightingSetup,
}

/// A glMaterial call outside Begin/End waiting for the next flush (mesa-behaviour.md §1.4.6).
#[derive(Clone, Copy, Debug)]
pub(crate) struct PendingMaterial {
    pub faces: u8,
    pub attrs: u8,
    pub value: Vec4,
}

/// Buffers of the draw paths, empty between draws.
#[derive(Default)]
pub(crate) struct Scratch {
    pub indices: Vec<u32>,
    pub table: Vec<u32>,
    pub unique: Vec<u32>,
    pub elements: Vec<u32>,
    pub verts: Vec<raster::Vertex>,
    pub prepared: Vec<raster::setup::PreparedVertex>,
    /// glDrawElements' vertices prepared as they are lit.
    pub array_prepared: Vec<raster::setup::PreparedVertex>,
    pub pieces: Vec<raster::schedule::IndexedTriangle>,
    /// A glBegin/glEnd primitive's attribute and edge-flag buffers, kept between primitives.
    pub attribs: Vec<crate::tnl::VertexAttribs>,
    pub edge_flags: Vec<bool>,
    /// A raster queue's look-up of its raw vertices, and a draw's vertex slots among them.
    pub raw_index: crate::assembly::RawIndex,
    pub slots: Vec<u32>,
    /// A raster queue's vertices still to be lit.
    pub raw: Vec<crate::tnl::VertexAttribs>,
    /// Buffers of raster queue vertices lit ahead.
    pub lit: Vec<crate::assembly::LitChunk>,
    pub wide_lit: Vec<crate::assembly::LitChunk<{ raster::WIDE_VARYINGS }>>,
}

impl Scratch {
    /// Keeps the larger vertex buffer for the next draw.
    pub(crate) fn keep_vertices(&mut self, mut verts: Vec<raster::Vertex>) {
        if verts.capacity() > self.verts.capacity() {
            verts.clear();
            self.verts = verts;
        }
    }
}

/// A GL rendering context with its own framebuffer.
pub struct Context {
    pub(crate) error: GLenum,
    pub(crate) lighting: LightingState,
    pub(crate) transform: TransformState,
    pub(crate) current: Current,
    pub(crate) raster: RasterControl,
    pub(crate) fog: crate::api::fog::FogState,
    pub(crate) arrays: ClientArrays,
    /// The framebuffer, or the job rasterizing the glBegin/glEnd queue into it.
    pub(crate) fb: crate::raster_job::FramebufferSlot<Option<crate::assembly::RasterQueue>>,
    pub(crate) dirty: u32,
    pub(crate) derived: Option<std::sync::Arc<Derived>>,
    pub(crate) pending_materials: Vec<PendingMaterial>,
    /// A glColor with colour material enabled changed the tracked attributes; re-applied after
    /// pending glMaterial values at the next flush (mesa-behaviour.md §1.4.6).
    pub(crate) pending_color_material: Option<(u8, u8, Vec4)>,
    /// Inside glBegin/glEnd: the primitive being assembled.
    pub(crate) primitive: Option<Primitive>,
    /// Pixel store, transfer, maps and zoom (the pixel path, `crate::pixel`).
    pub(crate) pixel: crate::pixel::PixelState,
    /// glDrawBuffer / glReadBuffer.
    pub(crate) buffers: crate::pixel::Buffers,
    /// The current raster position (§2.13).
    pub(crate) raster_pos: crate::pixel::RasterPos,
    /// Bitmaps drawn but not yet written (llvmpipe's bitmap cache, `api::bitmap`).
    pub(crate) bitmap_cache: Option<crate::api::bitmap::BitmapBatch>,
    /// st_DrawPixels' image cache (survives resizes, as Mesa's).
    pub(crate) drawpix_cache: crate::pixel::drawpix_cache::DrawPixCache,
    /// The accumulation buffer and its clear value (§4.2.4).
    pub(crate) accum: crate::api::accum::AccumState,
    /// glRenderMode and the selection and feedback state (§5.2–5.3).
    pub(crate) render: crate::api::select::RenderState,
    pub(crate) other_caps: crate::api::enable::OtherCaps,
    /// The evaluator maps and grids (§5.1; their enables are in `other_caps`).
    pub(crate) eval: crate::api::eval::EvalState,
    pub(crate) lists: crate::api::list::DisplayLists,
    /// Texture units and the proxy objects (`crate::texture`); the texture objects live in
    /// the shared objects of `lists`.
    pub(crate) texture: crate::texture::TextureState,
    /// Independent primitives of consecutive glBegin/glEnd blocks, drawn at the next flush as
    /// one draw, as Mesa's vbo module merges them (mesa-behaviour.md §4.1 quad splits).
    pub(crate) pending_draw: Option<Primitive>,
    /// Filled triangles set up but not yet rasterized (drawn at the next flush).
    pub(crate) raster_queue: Option<crate::assembly::RasterQueue>,
    /// The same for draws with wide vertices (at most one of the two waits).
    pub(crate) wide_queue: Option<crate::assembly::RasterQueue<{ raster::WIDE_VARYINGS }>>,
    /// Per-draw buffers kept between draws (a fresh allocation of a large draw's buffers
    /// costs more in page faults than the draw's arithmetic).
    pub(crate) scratch: Scratch,
    /// GL_RED_BITS … GL_ALPHA_BITS as the window system reports them (OSMesa's user buffer
    /// format), when they differ from the colour buffer's storage.
    pub(crate) color_bits: Option<[u8; 4]>,
    /// Counts draws and clears, so a window-system layer can tell whether the framebuffer
    /// changed since it last copied it out (OSMesa writes the user buffer only then).
    pub(crate) fb_generation: u64,
    pub(crate) attrib_stack: Vec<crate::api::attrib::AttribSnapshot>,
    pub(crate) client_attrib_stack: Vec<crate::api::attrib::ClientAttribSnapshot>,
    /// The fast paths drawing may use ([`Context::set_fast_paths`]).
    pub(crate) fast_paths: raster::FastPaths,
    /// The draw module's pipeline state carried across primitives (the line stipple
    /// counter).
    pub(crate) draw_pipeline: raster::DrawPipelineState,
    /// Sampler views of recently sampled texture objects.
    pub(crate) sampler_views: std::cell::RefCell<Vec<crate::texture::sampling::CachedView>>,
    /// The wide vertex program of the open glBegin/glEnd primitive, built at its first
    /// vertex (dropped at glBegin and when glMaterial or colour material changes the
    /// material inside it: [`Context::settle_vertices`]).
    pub(crate) wide_program: Option<Box<crate::tnl::VertexProgram>>,
    /// Occlusion query objects and the active query.
    pub(crate) queries: crate::api::occlusion::Queries,
    /// The last fragment program built and the state it was built for.
    pub(crate) program_cache: std::cell::RefCell<
        Option<(
            raster::fragment::texenv::TexEnvState,
            std::sync::Arc<raster::fragment::texenv::TexEnvProgram>,
        )>,
    >,
}

impl Context {
    /// A context with an RGBA8 colour buffer, 24-bit depth and 8-bit stencil, whose viewport
    /// and scissor box cover the whole buffer.
    pub fn new(width: usize, height: usize) -> Self {
        Self::with_format(width, height, ColorFormat::Rgba8, 24, 8)
    }

    /// A context with the given colour format and depth/stencil sizes (0 = none).
    pub fn with_format(
        width: usize,
        height: usize,
        format: ColorFormat,
        depth_bits: u32,
        stencil_bits: u32,
    ) -> Self {
        let mut raster = RasterControl::default();
        raster.viewport = [0, 0, width as GLint, height as GLint];
        raster.scissor = raster.viewport;
        let lists = crate::api::list::DisplayLists::default();
        let texture = crate::texture::TextureState::new(&lists.texture_objects().defaults);
        Context {
            error: GL_NO_ERROR,
            lighting: LightingState::default(),
            transform: TransformState::default(),
            current: Current::default(),
            raster,
            fog: Default::default(),
            arrays: ClientArrays::default(),
            fb: crate::raster_job::FramebufferSlot::new(Framebuffer::new(
                width,
                height,
                format,
                depth_bits,
                stencil_bits,
            )),
            dirty: !0,
            derived: None,
            pending_materials: Vec::new(),
            pending_color_material: None,
            primitive: None,
            pixel: Default::default(),
            buffers: Default::default(),
            raster_pos: Default::default(),
            bitmap_cache: None,
            drawpix_cache: Default::default(),
            accum: Default::default(),
            render: Default::default(),
            other_caps: Default::default(),
            eval: Default::default(),
            lists,
            texture,
            pending_draw: None,
            raster_queue: None,
            wide_queue: None,
            scratch: Scratch::default(),
            color_bits: None,
            fb_generation: 0,
            attrib_stack: Vec::new(),
            client_attrib_stack: Vec::new(),
            fast_paths: raster::FastPaths::from_env(),
            draw_pipeline: Default::default(),
            program_cache: Default::default(),
            sampler_views: Default::default(),
            wide_program: None,
            queries: Default::default(),
        }
    }

    /// Chooses the fast paths drawing may use: [`raster::FastPaths::NONE`] forces the
    /// reference path everywhere (the same images, slower), as `FIXEDGL_NO_FASTPATH=1` does
    /// for every context; [`raster::FastPaths::ALL`] is the default. Not a GL call: a fixedgl
    /// extension for testing.
    pub fn set_fast_paths(&mut self, fast: raster::FastPaths) {
        self.flush_vertices();
        self.fast_paths = fast;
        self.dirty |= dirty::LIGHTING;
    }

    /// The fast paths drawing may use.
    pub fn fast_paths(&self) -> raster::FastPaths {
        self.fast_paths
    }

    /// The framebuffer (colour, depth, stencil), bottom row first, with every primitive drawn
    /// so far rasterized (queued triangles and merged glBegin/glEnd blocks are flushed first;
    /// inside glBegin/glEnd the open primitive is not drawn yet).
    pub fn framebuffer(&mut self) -> &Framebuffer {
        if self.primitive.is_none() {
            self.flush_vertices();
            self.flush_bitmaps();
        }
        self.join_raster();
        self.fb.get()
    }

    /// The framebuffer as rasterized so far, without drawing queued primitives (call
    /// [`Context::framebuffer`] or [`Context::finish`] first to include them); None while
    /// queued triangles are being rasterized on the worker threads (after a flush).
    pub fn framebuffer_as_drawn(&self) -> Option<&Framebuffer> {
        self.fb.idle()
    }

    /// Draws the primitives waiting to be merged and rasterizes the queued triangles (Mesa's
    /// FLUSH_VERTICES; called before any state changes).
    pub(crate) fn flush_vertices(&mut self) {
        self.flush_pending_draw();
        self.flush_raster_queue();
        self.render.edge_flag_sticky = false;
    }

    /// Draws the primitives waiting to be merged; their triangles may stay queued.
    pub(crate) fn flush_pending_draw(&mut self) {
        if let Some(p) = self.pending_draw.take() {
            let path = crate::assembly::DrawPath::Sequential;
            self.draw_batch(p.mode, p.vertices, &p.edge_flags, path);
        }
    }

    /// Replaces the framebuffer by a new one of another size; state (viewport included) is
    /// kept, as OSMesaMakeCurrent does on a resize (mesa-behaviour.md §4.1).
    pub fn resize(&mut self, width: usize, height: usize) {
        self.flush_vertices();
        self.join_raster();
        let i = *self.fb.info();
        let stencil = if i.stencil { 8 } else { 0 };
        let fb = Framebuffer::new(width, height, i.format, i.depth_bits, stencil);
        self.fb.replace(fb);
        self.bitmap_cache = None;
        self.resize_accum();
    }

    /// Puts `fb` in place of the framebuffer and returns the one drawn so far (every queued
    /// primitive drawn into it); state is kept. A window system binds a drawable's buffers
    /// this way (GLX/EGL make-current).
    pub fn replace_framebuffer(&mut self, fb: Framebuffer) -> Framebuffer {
        self.flush_vertices();
        self.join_raster();
        self.fb_generation += 1;
        self.fb.swap(fb)
    }

    /// Changes whenever a draw or clear may have written the framebuffer.
    pub fn framebuffer_generation(&self) -> u64 {
        self.fb_generation
    }

    /// True between glBegin and glEnd.
    pub fn in_primitive(&self) -> bool {
        self.primitive.is_some()
    }

    /// Sets the colour-channel sizes glGet reports (GL_RED_BITS …), e.g. 0 alpha bits for an
    /// OSMesa RGB buffer or 16 for a GL_UNSIGNED_SHORT one; None reports the storage's.
    pub fn set_reported_color_bits(&mut self, bits: Option<[u8; 4]>) {
        self.color_bits = bits;
    }

    /// Records `e` unless an error is already pending (GL 2.1 §2.5: the first error is kept).
    pub(crate) fn set_error(&mut self, e: GLenum) {
        if self.error == GL_NO_ERROR {
            self.error = e;
        }
    }

    /// glGetError: returns and clears the recorded error. Inside glBegin/glEnd it records
    /// GL_INVALID_OPERATION and returns 0, as Mesa does.
    pub fn get_error(&mut self) -> GLenum {
        if self.primitive.is_some() {
            self.set_error(GL_INVALID_OPERATION);
            return GL_NO_ERROR;
        }
        std::mem::replace(&mut self.error, GL_NO_ERROR)
    }

    /// True (and GL_INVALID_OPERATION recorded) when called between glBegin and glEnd; else
    /// the entry point is about to change or read state, so the queued primitives are flushed
    /// first and the answer is false (Mesa's ASSERT_OUTSIDE_BEGIN_END_AND_FLUSH).
    pub(crate) fn inside_begin_end_else_flush(&mut self) -> bool {
        if self.primitive.is_some() {
            self.set_error(GL_INVALID_OPERATION);
            true
        } else {
            self.flush_vertices();
            false
        }
    }

    /// Applies state that Mesa defers to the next flush: pending glMaterial values, then a
    /// colour-material update (vbo_exec_copy_to_current's order).
    pub(crate) fn flush_current(&mut self) {
        if self.pending_materials.is_empty() && self.pending_color_material.is_none() {
            return;
        }
        self.settle_vertices();
        for p in std::mem::take(&mut self.pending_materials) {
            set_material(&mut self.lighting.material, p.faces, p.attrs, p.value);
        }
        if let Some((faces, attrs, c)) = self.pending_color_material.take() {
            set_material(&mut self.lighting.material, faces, attrs, c);
        }
        self.dirty |= dirty::LIGHTING;
    }

    /// Derived state, recomputed where dirty.
    pub(crate) fn derived(&mut self) -> &Derived {
        if self.derived.is_none() || self.dirty != 0 {
            // Mesa analyses the modelview at validation (`_mesa_update_modelview_project`).
            self.transform.modelview.top_matrix_mut().analyse();
            let mvm = *self.transform.modelview.top_matrix();
            let mv = *mvm.mat();
            let recompute_matrix = self.derived.is_none() || self.dirty & dirty::MATRIX != 0;
            let recompute_lighting = self.derived.is_none() || self.dirty & dirty::LIGHTING != 0;
            let d = self.derived.get_or_insert_with(|| {
                std::sync::Arc::new(Derived {
                    mvp: Mat4::IDENTITY,
                    modelview: Mat4::IDENTITY,
                    normal_matrix: Mat3::IDENTITY,
                    rescale: 1.0,
                    lighting: LightingSetup::new(&self.lighting, self.fast_paths),
                })
            });
            // A rasterizing job may still hold the previous state (copied then).
            let d = std::sync::Arc::make_mut(d);
            if recompute_matrix {
                d.mvp =
                    *crate::matrix::GlMatrix::product(self.transform.projection.top_matrix(), &mvm)
                        .mat();
                d.modelview = mv;
                // Mesa's inverse (type-dependent, `crate::matrix`); identity when singular.
                let inv = Mat4::from_cols_array(mvm.inverse());
                d.normal_matrix = Mat3::from_mat4(inv).transpose();
                d.rescale = rescale_factor(&mvm);
            }
            if recompute_lighting {
                d.lighting = LightingSetup::new(&self.lighting, self.fast_paths);
            }
            self.dirty = 0;
        }
        self.derived.as_ref().expect("derived state computed above")
    }

    /// glFlush: draws what waits (Mesa's FLUSH_VERTICES); the glBegin/glEnd queue may still
    /// be rasterizing on the worker threads when this returns.
    pub fn flush(&mut self) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.flush_current();
        self.flush_vertices();
        self.flush_bitmaps();
    }

    /// glFinish: as glFlush, then waits until the queued triangles are rasterized.
    pub fn finish(&mut self) {
        self.flush();
        if !self.inside_begin_end_else_flush() {
            self.join_raster();
        }
    }
}

/// GL_RESCALE_NORMAL's factor in eye space (light.c `update_modelview_scale`): 1 for a
/// length-preserving modelview (by its flags), else `1/sqrtf(f)` with `f` the squared length
/// of the third row of Mesa's inverse (1 when below 1e-12).
pub(crate) fn rescale_factor(mv: &crate::matrix::GlMatrix) -> f32 {
    if mv.is_length_preserving() {
        return 1.0;
    }
    let m = mv.inverse();
    let mut f = m[2] * m[2] + m[6] * m[6] + m[10] * m[10];
    if f < 1e-12 {
        f = 1.0;
    }
    1.0 / f.sqrt()
}
