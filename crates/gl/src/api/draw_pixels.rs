//! glDrawPixels and glCopyPixels (GL 2.1 §3.6.4, §4.3.3) as Mesa 22.3.6 with llvmpipe
//! draws them (drawpix.c, st_cb_drawpixels.c; docs/mesa-findings.md "Pixel path" §3–5):
//! the image becomes a texture sampled by a quad at lroundf(raster position) with
//! glPixelZoom ([`raster::pixel_rect`]), colour fragments go through the fragment-shader
//! pixel transfer and every per-fragment operation; depth images write their own depth,
//! stencil images write stencil under the write mask only. glCopyPixels blits when nothing
//! can change the pixels, else draws its source through the same quad.
//!
//! Texturing of the fragments comes with the texturing work ([`Context::pixel_texture_hook`]).

use raster::fragment::pixels::{quad_depth, PixelWriter};
use raster::framebuffer::ColorBuffer;
use raster::pixel_rect::{lround, PixelRect};

use crate::api::list::record;
use crate::context::Context;
use crate::enums::*;
use crate::pixel::format::{self, PixelStore};
use crate::pixel::transfer;
use crate::pixel::unpack::{ClientImage, Raw};
use crate::types::*;

impl Context {
    /// glDrawPixels: `pixels` starts at the call's pointer and holds the image under the
    /// unpack state ([`crate::pixel::image_bytes`]). In a display list the image is copied
    /// with the unpack state of compile time (§5.4); errors are raised at execution. `None` is
    /// a NULL pointer (no pixel buffer objects exist): Mesa raises GL_OUT_OF_MEMORY when it
    /// would draw, also from a display list.
    pub fn draw_pixels(
        &mut self,
        width: GLsizei,
        height: GLsizei,
        format: GLenum,
        ty: GLenum,
        pixels: Option<&[u8]>,
    ) {
        if self.list_recording() {
            let data = pixels.map(|p| p.to_vec());
            let unpack = self.pixel.unpack;
            let cmd = move |c: &mut Context| {
                c.draw_pixels_with(width, height, format, ty, data.as_deref(), &unpack);
            };
            if self.lists.record_cold(cmd) {
                return;
            }
        }
        let unpack = self.pixel.unpack;
        self.draw_pixels_with(width, height, format, ty, pixels, &unpack);
    }

    fn draw_pixels_with(
        &mut self,
        width: GLsizei,
        height: GLsizei,
        format: GLenum,
        ty: GLenum,
        pixels: Option<&[u8]>,
        unpack: &PixelStore,
    ) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        if width < 0 || height < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if format::is_integer_format(format) {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let e = format::check_format_and_type(format, ty);
        if e != GL_NO_ERROR {
            return self.set_error(e);
        }
        let info = *self.fb.info();
        let missing = match format {
            GL_STENCIL_INDEX => !info.stencil,
            GL_DEPTH_COMPONENT => info.depth_bits == 0,
            GL_DEPTH_STENCIL => !info.stencil || info.depth_bits == 0,
            _ => false,
        };
        if missing {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if !self.raster_pos.valid {
            return;
        }
        match self.render.mode {
            GL_RENDER if width > 0 && height > 0 => {}
            GL_FEEDBACK => {
                self.flush_current();
                return self.feedback_raster(GL_DRAW_PIXEL_TOKEN);
            }
            _ => return,
        }
        let Some(pixels) = pixels else {
            return self.draw_pixels_null(width, height);
        };
        let Some(img) = ClientImage::new(pixels, width, height, format, ty, unpack) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        if pixels.len() < img.layout.span() {
            return self.set_error(GL_INVALID_VALUE);
        }
        if format == GL_STENCIL_INDEX && ty == GL_BITMAP {
            // Mesa 22.3.6 never returns from this call (an endless "Unsupported
            // format/type" loop, p_hang_bitmap_type); fixedgl draws nothing.
            return;
        }
        self.flush_current();
        self.flush_bitmaps();
        self.draw_image(&img);
    }

    /// glDrawPixels of a NULL image: st_DrawPixels skips a rectangle the window and scissor
    /// clip away entirely when the zoom is (1, 1) (_mesa_clip_drawpixels from the rounded
    /// raster position), otherwise it fails to map the image: GL_OUT_OF_MEMORY, nothing drawn.
    fn draw_pixels_null(&mut self, width: GLsizei, height: GLsizei) {
        let zoom = self.pixel.transfer.zoom;
        if zoom == [1.0, 1.0] {
            let info = *self.fb.info();
            let rp = self.raster_pos.position;
            let (x, y) = (lround(rp.x), lround(rp.y));
            let inside = self
                .pixel_draw_state()
                .st
                .draw_region(info.width, info.height)
                .is_some_and(|(x0, y0, x1, y1)| {
                    x < x1
                        && y < y1
                        && x.saturating_add(width) > x0
                        && y.saturating_add(height) > y0
                });
            if !inside {
                return;
            }
        }
        self.set_error(GL_OUT_OF_MEMORY)
    }

    /// Draws a validated client image at the raster position.
    fn draw_image(&mut self, img: &ClientImage) {
        self.fb_generation += 1;
        let (w, h) = (img.layout.width, img.layout.height);
        let rp = self.raster_pos.position;
        let t = self.pixel.transfer;
        let state = self.pixel_draw_state();
        let info = *self.fb.info();
        let rect = PixelRect::new(
            info.width as i32,
            info.height as i32,
            rp.x,
            rp.y,
            w as i32,
            h as i32,
            t.zoom[0],
            t.zoom[1],
        );
        let raster_color = self.pixel_texture_hook(self.raster_pos.color.to_array());
        let stencil_mask = self.raster.stencil_write_mask as u8;
        let depth_mask = self.raster.depth_mask;
        // Colour images: the sampled texels, then the fragment-shader transfer.
        let colors: Vec<[f32; 4]> = match img.format {
            GL_STENCIL_INDEX | GL_DEPTH_COMPONENT | GL_DEPTH_STENCIL => Vec::new(),
            GL_COLOR_INDEX => (0..h)
                .flat_map(|r| (0..w).map(move |c| (r, c)))
                .map(|(r, c)| self.pixel.maps.index_to_rgba(img.index(r, c)))
                .collect(),
            _ => {
                let tex: Vec<[f32; 4]> = (0..h)
                    .flat_map(|r| (0..w).map(move |c| (r, c)))
                    .map(|(r, c)| img.texel(r, c))
                    .collect();
                let maps = &self.pixel.maps;
                tex.iter()
                    .map(|&v| {
                        let c = transfer::shader_color(&t, maps, v, (w, h), |c, r| tex[r * w + c]);
                        self.pixel_texture_hook(c)
                    })
                    .collect()
            }
        };
        self.join_raster();
        let fb = self.fb.get_mut();
        let depth_bits = fb.depth_bits();
        let mut wr = PixelWriter::new(fb, &state.st);
        let Some((rx0, ry0, rx1, ry1)) = wr.region() else {
            return;
        };
        let (bx0, by0, bx1, by1) = rect.bounds();
        let zf = wr.depth_fixed(quad_depth(rp.z));
        for j in by0.max(ry0)..by1.min(ry1) {
            for i in bx0.max(rx0)..bx1.min(rx1) {
                let Some((c, r)) = rect.texel(i, j) else {
                    continue;
                };
                let (c, r) = (c as usize, r as usize);
                match img.format {
                    GL_STENCIL_INDEX => wr.stencil(i, j, img.index(r, c) as u8, stencil_mask),
                    GL_DEPTH_COMPONENT => {
                        let z = img.depth(r, c, t.depth_scale, t.depth_bias);
                        let z = wr.depth_fixed(z);
                        wr.fragment(i, j, z, raster_color, None);
                    }
                    GL_DEPTH_STENCIL => {
                        let raw = img.raw(r, c);
                        let f = match raw[0] {
                            Raw::U(z, _) => (z as f64 * (1.0 / 16777215.0)) as f32,
                            Raw::F(f) => f,
                            Raw::S(..) => 0.0,
                        };
                        let f = if t.depth_ops() {
                            (f * t.depth_scale + t.depth_bias).clamp(0.0, 1.0)
                        } else {
                            f.clamp(0.0, 1.0)
                        };
                        if depth_mask && depth_bits > 0 {
                            let z = match raw[0] {
                                Raw::U(z, _) if depth_bits == 24 && !t.depth_ops() => z,
                                _ => wr.depth_fixed(f),
                            };
                            wr.depth(i, j, z);
                        }
                        if let Raw::U(s, _) = raw[1] {
                            wr.stencil(i, j, s as u8, stencil_mask);
                        }
                    }
                    _ => wr.fragment(i, j, zf, colors[r * w + c], None),
                }
            }
        }
    }

    /// glCopyPixels (§4.3.3): `ty` is GL_COLOR, GL_DEPTH, GL_STENCIL or GL_DEPTH_STENCIL; the
    /// destination is lroundf of the raster position. The source is read first, so
    /// overlapping copies copy the source as it was.
    pub fn copy_pixels(&mut self, x: GLint, y: GLint, width: GLsizei, height: GLsizei, ty: GLenum) {
        record!(self, move |c: &mut Context| c
            .copy_pixels(x, y, width, height, ty));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if width < 0 || height < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if !matches!(ty, GL_COLOR | GL_DEPTH | GL_STENCIL | GL_DEPTH_STENCIL) {
            return self.set_error(GL_INVALID_ENUM);
        }
        if !self.source_exists(ty) {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if !self.raster_pos.valid || width == 0 || height == 0 {
            return;
        }
        match self.render.mode {
            GL_RENDER => {}
            GL_FEEDBACK => {
                self.flush_current();
                return self.feedback_raster(GL_COPY_PIXEL_TOKEN);
            }
            _ => return,
        }
        self.flush_current();
        self.flush_bitmaps();
        self.fb_generation += 1;
        let rp = self.raster_pos.position;
        let (dx, dy) = (lround(rp.x), lround(rp.y));
        if ty == GL_COLOR && self.copy_blits() && self.blit_copy(x, y, width, height, dx, dy) {
            return;
        }
        self.quad_copy(x, y, width, height, ty);
    }

    /// Whether a colour copy at zoom (1, 1) may be a plain blit (st_cb_drawpixels.c
    /// blit_copy_pixels: nothing in the pixel transfer or the fragment pipeline could change
    /// the pixels; the colour mask is not one of the conditions and a blit ignores it).
    fn copy_blits(&self) -> bool {
        let t = &self.pixel.transfer;
        let r = &self.raster;
        t.zoom == [1.0, 1.0]
            && !t.scale_bias()
            && t.index_shift == 0
            && t.index_offset == 0
            && !t.map_color
            && !r.blend
            && !r.alpha_test
            && (!r.depth_test || (r.depth_func == GL_ALWAYS && !r.depth_mask))
            && !self.other_caps.contains(&GL_FOG)
            && (!r.stencil_test
                || (r.stencil_fail == GL_KEEP
                    && r.stencil_depth_fail == GL_KEEP
                    && r.stencil_depth_pass == GL_KEEP))
            && self.draws_color()
    }

    /// The blit path: source and destination clipped to the buffer and the draw region;
    /// false (nothing done) when they overlap, as Mesa then draws the quad.
    fn blit_copy(
        &mut self,
        sx: GLint,
        sy: GLint,
        w: GLsizei,
        h: GLsizei,
        dx: GLint,
        dy: GLint,
    ) -> bool {
        let st = self.raster_state(0);
        self.join_raster();
        let fb = self.fb.get_mut();
        let (fw, fh) = (fb.width as i64, fb.height as i64);
        let Some((x0, y0, x1, y1)) = st.draw_region(fb.width, fb.height) else {
            return true;
        };
        // Read region clipped to the buffer.
        let (mut rx, mut ry, mut rw, mut rh) = (sx as i64, sy as i64, w as i64, h as i64);
        let (mut dxx, mut dyy) = (dx as i64, dy as i64);
        if rx < 0 {
            dxx -= rx;
            rw += rx;
            rx = 0;
        }
        if ry < 0 {
            dyy -= ry;
            rh += ry;
            ry = 0;
        }
        rw = rw.min(fw - rx);
        rh = rh.min(fh - ry);
        if rw <= 0 || rh <= 0 {
            return true;
        }
        // Destination clipped to the draw region.
        let (x0, y0, x1, y1) = (x0 as i64, y0 as i64, x1 as i64, y1 as i64);
        if dxx < x0 {
            rx += x0 - dxx;
            rw -= x0 - dxx;
            dxx = x0;
        }
        if dyy < y0 {
            ry += y0 - dyy;
            rh -= y0 - dyy;
            dyy = y0;
        }
        rw = rw.min(x1 - dxx);
        rh = rh.min(y1 - dyy);
        if rw <= 0 || rh <= 0 {
            return true;
        }
        let overlap = rx < dxx + rw && dxx < rx + rw && ry < dyy + rh && dyy < ry + rh;
        if overlap {
            return false;
        }
        let stride = fb.stride;
        let (rx, ry, dxx, dyy) = (rx as usize, ry as usize, dxx as usize, dyy as usize);
        for j in 0..rh as usize {
            let s = (ry + j) * stride + rx;
            let d = (dyy + j) * stride + dxx;
            match &mut fb.color {
                ColorBuffer::Rgba8(v) => v.copy_within(s..s + rw as usize, d),
                ColorBuffer::RgbaF32(v) => v.copy_within(s..s + rw as usize, d),
            }
        }
        true
    }

    /// The quad path of glCopyPixels: the source (inside the read buffer) copied to a
    /// temporary image, then drawn like glDrawPixels with t inverted.
    fn quad_copy(&mut self, sx: GLint, sy: GLint, w: GLsizei, h: GLsizei, ty: GLenum) {
        let rp = self.raster_pos.position;
        let t = self.pixel.transfer;
        let state = self.pixel_draw_state();
        let current = self.pixel_texture_hook(self.current.color.to_array());
        let stencil_mask = self.raster.stencil_write_mask as u8;
        let depth_mask = self.raster.depth_mask;
        let (wu, hu) = (w as usize, h as usize);
        self.join_raster();
        let fb = self.fb.get();
        let (fw, fh) = (fb.width as i64, fb.height as i64);
        let src_at = |c: usize, r: usize| -> Option<usize> {
            let (x, y) = (sx as i64 + c as i64, sy as i64 + r as i64);
            (x >= 0 && y >= 0 && x < fw && y < fh).then(|| fb.index(x as usize, y as usize))
        };
        // The temporary image, row 0 = the bottom source row (zero outside the buffer).
        let mut colors = Vec::new();
        let mut depth = Vec::new();
        let mut stencil = Vec::new();
        for r in 0..hu {
            for c in 0..wu {
                let i = src_at(c, r);
                if ty == GL_COLOR {
                    colors.push(i.map_or([0.0; 4], |i| match &fb.color {
                        ColorBuffer::Rgba8(v) => v[i].map(|x| x as f32 * (1.0 / 255.0)),
                        ColorBuffer::RgbaF32(v) => v[i],
                    }));
                } else {
                    depth.push(
                        i.and_then(|i| fb.depth.as_ref().map(|d| d.values[i]))
                            .unwrap_or(0),
                    );
                    stencil.push(
                        i.and_then(|i| fb.stencil.as_ref().map(|s| s[i]))
                            .unwrap_or(0),
                    );
                }
            }
        }
        if ty == GL_COLOR {
            // Texture row 0 is the top source row.
            let tex = colors.clone();
            let maps = &self.pixel.maps;
            for v in colors.iter_mut() {
                let c = transfer::shader_color(&t, maps, *v, (wu, hu), |c, r| {
                    tex[(hu - 1 - r) * wu + c]
                });
                *v = self.pixel_texture_hook(c);
            }
        }
        let fb = self.fb.get_mut();
        let rect =
            PixelRect::new_copy(fw as i32, fh as i32, rp.x, rp.y, w, h, t.zoom[0], t.zoom[1]);
        let zoom1 = t.zoom == [1.0, 1.0];
        let mut wr = PixelWriter::new(fb, &state.st);
        let Some((rx0, ry0, rx1, ry1)) = wr.region() else {
            return;
        };
        let (bx0, by0, bx1, by1) = rect.bounds();
        let zf = wr.depth_fixed(quad_depth(rp.z));
        for j in by0.max(ry0)..by1.min(ry1) {
            for i in bx0.max(rx0)..bx1.min(rx1) {
                let Some((c, r)) = rect.texel(i, j) else {
                    continue;
                };
                let c = c as usize;
                let r = if zoom1 {
                    r as usize
                } else {
                    hu - 1 - r as usize
                };
                let k = r * wu + c;
                match ty {
                    GL_COLOR => wr.fragment(i, j, zf, colors[k], None),
                    GL_DEPTH => wr.fragment(i, j, depth[k], current, None),
                    GL_STENCIL => wr.stencil(i, j, stencil[k], stencil_mask),
                    _ => {
                        if depth_mask {
                            wr.depth(i, j, depth[k]);
                        }
                        wr.stencil(i, j, stencil[k], stencil_mask);
                    }
                }
            }
        }
    }
}
