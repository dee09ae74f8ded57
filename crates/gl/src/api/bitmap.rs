//! glBitmap (GL 2.1 §3.7) as Mesa 22.3.6 with llvmpipe draws it (drawpix.c, st_cb_bitmap.c;
//! docs/mesa-findings.md "Pixel path" §2): the lower-left pixel floor(rp + 1e-4 − origin),
//! GL_BITMAP unpacking, fragments of the raster colour at the raster depth through every
//! per-fragment operation, the raster position advanced in f32, and llvmpipe's bitmap
//! cache: bitmaps of at most 512×32 are gathered into one 512×32 batch of the first
//! bitmap's colour and depth and drawn at the next flush with the state of the last
//! glBitmap call.
//!
//! Bitmap fragments are textured with each unit's current texture coordinates (not the
//! raster position's, and without the texture matrix, as Mesa's st draws them) and fogged with
//! fog coordinate 0 ([`PixelDrawState::tex`]).

use std::sync::Arc;

use glam::Vec4;

use crate::context::Context;
use crate::enums::*;
use crate::pixel::format::Layout;
use crate::pixel::unpack::ClientImage;
use crate::types::*;

/// The batch size of llvmpipe's bitmap cache.
const CACHE_W: i32 = 512;
const CACHE_H: i32 = 32;
/// Bitmaps whose raster z is within this of the batch's share its z.
const Z_EPSILON: f32 = 1e-6;

/// The per-fragment state a pixel operation draws with, captured when Mesa validates it.
#[derive(Clone, Debug)]
pub(crate) struct PixelDrawState {
    pub st: raster::RasterState,
    /// The current secondary colour when the colour sum is enabled.
    pub secondary: Option<[f32; 3]>,
    /// The texture coordinates the fragments are textured with: each unit's current ones,
    /// without the texture matrix (Mesa's st draws pixel rectangles as quads carrying the
    /// current coordinates, not the raster position's; docs/mesa-findings.md "Pixel path").
    pub tex: [[f32; 4]; crate::texture::MAX_TEXTURE_COORD_UNITS],
}

/// Bitmaps gathered but not yet drawn (st_cb_bitmap.c's cache).
#[derive(Clone, Debug)]
pub(crate) struct BitmapBatch {
    x: i32,
    y: i32,
    z: f32,
    color: Vec4,
    /// CACHE_W × CACHE_H set bits, bottom row first.
    bits: Vec<bool>,
    /// The state validated at the last glBitmap call.
    state: PixelDrawState,
}

/// A bitmap image unpacked into bits, row 0 at the bottom.
#[derive(Clone, Debug)]
pub(crate) struct Bits {
    w: usize,
    h: usize,
    bits: Vec<bool>,
}

impl Bits {
    fn get(&self, c: usize, r: usize) -> bool {
        self.bits[r * self.w + c]
    }
}

impl Context {
    /// The per-fragment state of a pixel operation now.
    pub(crate) fn pixel_draw_state(&self) -> PixelDrawState {
        PixelDrawState {
            st: self.raster_state(0),
            secondary: self
                .raster
                .color_sum
                .then(|| self.current.secondary_color.truncate().to_array()),
            tex: self.current.tex_coord.map(|t| t.to_array()),
        }
    }

    /// glBitmap: `bitmap` holds the image under the unpack state (None: a NULL pointer,
    /// which only moves the raster position).
    #[allow(clippy::too_many_arguments)]
    pub fn bitmap(
        &mut self,
        width: GLsizei,
        height: GLsizei,
        xorig: GLfloat,
        yorig: GLfloat,
        xmove: GLfloat,
        ymove: GLfloat,
        bitmap: Option<&[u8]>,
    ) {
        if self.list_recording() && bitmap.is_none() {
            // Mesa's save_Bitmap fails to unpack a NULL image: GL_OUT_OF_MEMORY at compile time,
            // nothing recorded and, under GL_COMPILE_AND_EXECUTE, nothing executed either (the
            // raster position does not move). docs/mesa-findings.md "Pixel path".
            return self.set_error(GL_OUT_OF_MEMORY);
        }
        let bits = self.unpack_bits(width, height, bitmap);
        if self.list_recording() {
            // The image is unpacked with the unpack state at compile time (§5.4).
            let b = bits.clone().map(Arc::new);
            let cmd = move |c: &mut Context| {
                c.bitmap_bits(
                    width,
                    height,
                    xorig,
                    yorig,
                    xmove,
                    ymove,
                    b.as_deref(),
                    true,
                )
            };
            if self.lists.record_cold(cmd) {
                return;
            }
        }
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.bitmap_bits(
            width,
            height,
            xorig,
            yorig,
            xmove,
            ymove,
            bits.as_ref(),
            false,
        );
    }

    /// The bits of a glBitmap image (None for a NULL pointer or an empty image).
    fn unpack_bits(&self, w: GLsizei, h: GLsizei, data: Option<&[u8]>) -> Option<Bits> {
        let data = data?;
        if w <= 0 || h <= 0 {
            return None;
        }
        let img = ClientImage {
            data,
            layout: Layout::new(w, h, GL_COLOR_INDEX, GL_BITMAP, &self.pixel.unpack)?,
            format: GL_COLOR_INDEX,
            ty: GL_BITMAP,
            lsb_first: self.pixel.unpack.lsb_first,
        };
        let (w, h) = (w as usize, h as usize);
        let mut bits = Vec::with_capacity(w * h);
        for r in 0..h {
            for c in 0..w {
                bits.push(img.bit(r, c));
            }
        }
        Some(Bits { w, h, bits })
    }

    #[allow(clippy::too_many_arguments)]
    fn bitmap_bits(
        &mut self,
        width: GLsizei,
        height: GLsizei,
        xorig: GLfloat,
        yorig: GLfloat,
        xmove: GLfloat,
        ymove: GLfloat,
        bits: Option<&Bits>,
        from_list: bool,
    ) {
        if from_list && self.inside_begin_end_else_flush() {
            return;
        }
        if width < 0 || height < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if !self.raster_pos.valid {
            return;
        }
        self.flush_current();
        match self.render.mode {
            GL_RENDER => {
                if let (true, Some(bits)) = (width > 0 && height > 0, bits) {
                    let p = self.raster_pos.position;
                    let x = (p.x + 0.0001 - xorig).floor() as i32;
                    let y = (p.y + 0.0001 - yorig).floor() as i32;
                    self.draw_bitmap(x, y, bits, from_list);
                }
            }
            GL_FEEDBACK => self.feedback_raster(GL_BITMAP_TOKEN),
            _ => {}
        }
        self.raster_pos.position.x += xmove;
        self.raster_pos.position.y += ymove;
    }

    /// Draws or batches one bitmap whose lower-left pixel is (x, y).
    fn draw_bitmap(&mut self, x: i32, y: i32, bits: &Bits, from_list: bool) {
        let state = self.pixel_draw_state();
        let z = self.raster_pos.position.z;
        let color = self.raster_pos.color;
        let (w, h) = (bits.w as i32, bits.h as i32);
        if from_list {
            // A display list's bitmap is drawn at once, after the batch.
            self.flush_bitmaps();
            return self.write_bitmap(
                x,
                y,
                z,
                color,
                &state,
                |c, r| c < w && r < h && bits.get(c as usize, r as usize),
                (w, h),
            );
        }
        if w > CACHE_W || h > CACHE_H {
            // Too big for the cache: drawn at once, before the batch.
            return self.write_bitmap(
                x,
                y,
                z,
                color,
                &state,
                |c, r| c < w && r < h && bits.get(c as usize, r as usize),
                (w, h),
            );
        }
        if let Some(b) = &self.bitmap_cache {
            let (px, py) = (x - b.x, y - b.y);
            if px < 0
                || px + w > CACHE_W
                || py < 0
                || py + h > CACHE_H
                || b.color != color
                || (z - b.z).abs() > Z_EPSILON
            {
                // Flushed with the state just validated for this call.
                if let Some(b) = self.bitmap_cache.as_mut() {
                    b.state = state.clone();
                }
                self.flush_bitmaps();
            }
        }
        let b = self.bitmap_cache.get_or_insert_with(|| {
            let py = (CACHE_H - h) / 2;
            BitmapBatch {
                x,
                y: y - py,
                z,
                color,
                bits: vec![false; (CACHE_W * CACHE_H) as usize],
                state: state.clone(),
            }
        });
        let (px, py) = (x - b.x, y - b.y);
        for r in 0..bits.h {
            for c in 0..bits.w {
                if bits.get(c, r) {
                    b.bits
                        [(py + r as i32) as usize * CACHE_W as usize + (px + c as i32) as usize] =
                        true;
                }
            }
        }
        b.state = state;
    }

    /// Draws the batched bitmaps, if any (st_flush_bitmap_cache): before draws, clears,
    /// pixel reads and writes, scissor changes, glFlush and glFinish.
    pub(crate) fn flush_bitmaps(&mut self) {
        let Some(b) = self.bitmap_cache.take() else {
            return;
        };
        // The batch keeps the state of its last glBitmap call, but Mesa reads the texture
        // coordinates (constants of the fragment program) when the batch is drawn
        // (docs/mesa-findings.md "Textured pixel rectangles", case tex_bitmap_fog_units).
        let mut state = b.state.clone();
        state.tex = self.current.tex_coord.map(|t| t.to_array());
        let bits = &b.bits;
        self.write_bitmap(
            b.x,
            b.y,
            b.z,
            b.color,
            &state,
            |c, r| bits[(r * CACHE_W + c) as usize],
            (CACHE_W, CACHE_H),
        );
    }

    /// Writes the fragments of a `size` bitmap at (x, y): `bit(c, r)` for each set pixel.
    #[allow(clippy::too_many_arguments)]
    fn write_bitmap(
        &mut self,
        x: i32,
        y: i32,
        z: f32,
        color: Vec4,
        state: &PixelDrawState,
        bit: impl Fn(i32, i32) -> bool,
        size: (i32, i32),
    ) {
        self.fb_generation += 1;
        let color = color.to_array();
        self.join_raster();
        let fb = self.fb.get_mut();
        let mut wr =
            raster::fragment::pixels::PixelWriter::new(fb, &state.st).with_inputs(&state.tex, 0.0);
        let Some((x0, y0, x1, y1)) = wr.region() else {
            return;
        };
        let zf = wr.depth_fixed(raster::fragment::pixels::quad_depth(z));
        for r in (y0 - y).max(0)..(y1 - y).min(size.1) {
            for c in (x0 - x).max(0)..(x1 - x).min(size.0) {
                if bit(c, r) {
                    wr.fragment(x + c, y + r, zf, color, state.secondary);
                }
            }
        }
    }
}
