//! glDrawPixels and glCopyPixels (GL 2.1 §3.6.4, §4.3.3) as Mesa 22.3.6 with llvmpipe
//! draws them (drawpix.c, st_cb_drawpixels.c; docs/mesa-findings.md "Pixel path" §3–5):
//! the image becomes a texture sampled by a quad at lroundf(raster position) with
//! glPixelZoom ([`raster::pixel_rect`]), colour fragments go through the fragment-shader
//! pixel transfer and every per-fragment operation; depth images write their own depth,
//! stencil images write stencil under the write mask only. glCopyPixels blits when nothing
//! can change the pixels, else draws its source through the same quad.
//!
//! The fragments are textured with each unit's current texture coordinates and fogged with
//! fog coordinate 0 (`raster::fragment::pixels::PixelWriter::with_inputs`), as Mesa's st
//! draws them.

use std::sync::Arc;

use raster::fragment::pixels::{quad_depth, PixelWriter};
use raster::framebuffer::ColorBuffer;
use raster::pixel_rect::{lround, PixelRect};

use crate::api::list::record;
use crate::context::Context;
use crate::enums::*;
use crate::pixel::drawpix_cache::{DepthStencilTexel, Key, Texels};
use crate::pixel::format::{self, PixelStore};
use crate::pixel::transfer;
use crate::pixel::unpack::{ClientImage, IndexUnpack, Raw};
use crate::types::*;

impl Context {
    /// glDrawPixels: `pixels` starts at the call's pointer and holds the image under the
    /// unpack state ([`crate::pixel::image_bytes`]). In a display list the image is unpacked
    /// at compile time (§5.4); errors are raised at execution. `None` is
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
            // Mesa's lists keep a tight copy of the image (unpack_image), drawn with the
            // default unpack state; NULL for an empty image or a bad format/type.
            let data = pixels
                .filter(|_| width > 0 && height > 0)
                .and_then(|p| ClientImage::new(p, width, height, format, ty, &self.pixel.unpack))
                .map(|img| img.tight_copy());
            let unpack = PixelStore::list_default();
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
        self.draw_image(&img, unpack);
    }

    /// glDrawPixels of a NULL image: st_DrawPixels skips a rectangle the window and scissor
    /// clip away entirely when the zoom is (1, 1) (_mesa_clip_drawpixels from the rounded
    /// raster position), otherwise it fails to map the image: GL_OUT_OF_MEMORY, nothing drawn.
    fn draw_pixels_null(&mut self, width: GLsizei, height: GLsizei) {
        if self.drawpixels_clip(width, height).is_none() {
            return;
        }
        self.set_error(GL_OUT_OF_MEMORY)
    }

    /// st_DrawPixels' clipping (_mesa_clip_drawpixels, zoom (1, 1) only): the part of a
    /// w×h image at lroundf(raster position) inside the window and scissor, None when
    /// nothing is. With another zoom the whole image.
    fn drawpixels_clip(&mut self, w: GLsizei, h: GLsizei) -> Option<Clip> {
        let full = Clip {
            dx: 0,
            dy: 0,
            width: w,
            height: h,
            clipped: false,
        };
        if self.pixel.transfer.zoom != [1.0, 1.0] {
            return Some(full);
        }
        let info = *self.fb.info();
        let rp = self.raster_pos.position;
        let (x, y) = (lround(rp.x), lround(rp.y));
        let (x0, y0, x1, y1) = self
            .pixel_draw_state()
            .st
            .draw_region(info.width, info.height)?;
        let dx = (x0 - x).max(0);
        let dy = (y0 - y).max(0);
        let width = x.saturating_add(w).min(x1) - x.max(x0);
        let height = y.saturating_add(h).min(y1) - y.max(y0);
        (width > 0 && height > 0).then_some(Clip {
            dx,
            dy,
            width,
            height,
            clipped: true,
        })
    }

    /// The texture st_DrawPixels makes of an image (make_texture), through Mesa's image
    /// cache ([`DrawPixCache`]).
    fn drawpixels_texture(
        &mut self,
        img: &ClientImage,
        unpack: &PixelStore,
        clip: &Clip,
    ) -> Arc<Texels> {
        let (w, h) = (img.layout.width, img.layout.height);
        // The unpack state after clipping: ROW_LENGTH becomes the width, clipping adds skips.
        let row_length = match (unpack.row_length, clip.clipped) {
            (0, true) => w,
            (0, false) => 0,
            (rl, _) => rl as usize,
        };
        let skip_pixels = unpack.skip_pixels.max(0) as usize + clip.dx as usize;
        let skip_rows = unpack.skip_rows.max(0) as usize + clip.dy as usize;
        let (cw, ch) = (clip.width as usize, clip.height as usize);
        let cacheable = (row_length == 0 || row_length == cw) && skip_pixels == 0 && skip_rows == 0;
        let key = Key {
            width: cw,
            height: ch,
            format: img.format,
            ty: img.ty,
            pointer: img.data.as_ptr() as usize,
        };
        let bpp = if img.ty == GL_BITMAP {
            0
        } else {
            img.layout.pixel
        };
        let bytes = img.data.get(..cw * ch * bpp).unwrap_or(img.data);
        if cacheable && !unpack.swap_bytes {
            if let Some(t) = self.drawpix_cache.search(key, bytes) {
                return t;
            }
        }
        let t = self.pixel.transfer;
        let texels = (0..h).flat_map(|r| (0..w).map(move |c| (r, c)));
        let tex = match img.format {
            GL_COLOR_INDEX => {
                let u = IndexUnpack {
                    width: cw,
                    height: ch,
                    skip_pixels,
                    skip_rows,
                    row_length: if row_length == 0 { cw } else { row_length },
                    alignment: unpack.alignment.max(1) as usize,
                };
                let (dx, dy) = (clip.dx as usize, clip.dy as usize);
                let maps = &self.pixel.maps;
                Texels::Index(
                    texels
                        .map(|(r, c)| {
                            let i = (r >= dy && c >= dx)
                                .then(|| img.mesa_color_index(r - dy, c - dx, &u))
                                .flatten();
                            // Where Mesa reads heap memory it never wrote: transparent black.
                            i.map_or([0.0; 4], |i| index_texel(maps.index_to_rgba(i), img.ty))
                        })
                        .collect(),
                )
            }
            // Texstore copies GL_UNSIGNED_BYTE stencil images as they are; other types go
            // through _mesa_unpack_stencil_span, which applies GL_MAP_STENCIL (never the
            // index shift and offset).
            GL_STENCIL_INDEX => {
                let map = t.map_stencil && img.ty != GL_UNSIGNED_BYTE;
                let maps = &self.pixel.maps;
                Texels::Stencil(
                    texels
                        .map(|(r, c)| stencil_texel(maps, img.index(r, c), map))
                        .collect(),
                )
            }
            GL_DEPTH_COMPONENT => Texels::Depth(
                texels
                    .map(|(r, c)| img.depth(r, c, t.depth_scale, t.depth_bias))
                    .collect(),
            ),
            // GL_UNSIGNED_INT_24_8 without depth scale, bias or byte swapping is copied into
            // the Z24S8 texture; otherwise texstore unpacks depth (_mesa_unpack_depth_span:
            // scale and bias in f32, clamped, truncated to 24 bits; floats kept as floats) and
            // stencil (with GL_MAP_STENCIL).
            GL_DEPTH_STENCIL => {
                let copy = img.ty == GL_UNSIGNED_INT_24_8 && !t.depth_ops() && !unpack.swap_bytes;
                let maps = &self.pixel.maps;
                let inv = 1.0f32 / 16777215.0;
                Texels::DepthStencil(
                    texels
                        .map(|(r, c)| {
                            let raw = img.raw(r, c);
                            let ops = |f: f32| {
                                if t.depth_ops() {
                                    f * t.depth_scale + t.depth_bias
                                } else {
                                    f
                                }
                            };
                            let depth = match raw[0] {
                                Raw::U(z, _) if copy => z as f32 * inv,
                                Raw::U(z, _) => {
                                    let f = ops(z as f32 * inv);
                                    let f = if t.depth_ops() { f.clamp(0.0, 1.0) } else { f };
                                    (f * 16777215.0) as u32 as f32 * inv
                                }
                                Raw::F(f) => {
                                    let f = ops(f);
                                    if f.is_nan() {
                                        f
                                    } else {
                                        f.clamp(0.0, 1.0)
                                    }
                                }
                                Raw::S(..) => 0.0,
                            };
                            let stencil = match raw[1] {
                                Raw::U(s, _) => {
                                    Some(stencil_texel(maps, s, !copy && t.map_stencil))
                                }
                                _ => None,
                            };
                            DepthStencilTexel { depth, stencil }
                        })
                        .collect(),
                )
            }
            _ => Texels::Color(texels.map(|(r, c)| img.texel(r, c)).collect()),
        };
        let tex = Arc::new(tex);
        if cacheable {
            self.drawpix_cache.store(key, bytes, tex.clone());
        }
        tex
    }

    /// Draws a validated client image at the raster position.
    fn draw_image(&mut self, img: &ClientImage, unpack: &PixelStore) {
        let Some(clip) =
            self.drawpixels_clip(img.layout.width as GLsizei, img.layout.height as GLsizei)
        else {
            return;
        };
        let tex = self.drawpixels_texture(img, unpack, &clip);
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
        let raster_color = self.raster_pos.color.to_array();
        let stencil_mask = self.raster.stencil_write_mask as u8;
        let depth_mask = self.raster.depth_mask;
        // Colour images: the fragment-shader transfer of each sampled texel.
        let colors: Vec<[f32; 4]> = match &*tex {
            Texels::Index(v) => v.clone(),
            Texels::Color(v) => {
                let maps = &self.pixel.maps;
                v.iter()
                    .map(|&c| transfer::shader_color(&t, maps, c, (w, h), |c, r| v[r * w + c]))
                    .collect()
            }
            _ => Vec::new(),
        };
        self.join_raster();
        let fb = self.fb.get_mut();
        let depth_bits = fb.depth_bits();
        let mut wr = PixelWriter::new(fb, &state.st).with_inputs(&state.tex, 0.0);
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
                let k = r as usize * w + c as usize;
                match &*tex {
                    Texels::Stencil(v) => wr.stencil(i, j, v[k], stencil_mask),
                    Texels::Depth(v) => {
                        let z = wr.depth_fixed(v[k]);
                        wr.fragment(i, j, z, raster_color, None);
                    }
                    Texels::DepthStencil(v) => {
                        let d = v[k];
                        if depth_mask && depth_bits > 0 {
                            wr.depth(i, j, wr.depth_fixed(d.depth));
                        }
                        if let Some(s) = d.stencil {
                            wr.stencil(i, j, s, stencil_mask);
                        }
                    }
                    Texels::Color(_) | Texels::Index(_) => wr.fragment(i, j, zf, colors[k], None),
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
        // st_CopyPixels: a source entirely outside the read buffer draws nothing
        // (_mesa_clip_readpixels fails); a partly outside one draws the whole rectangle.
        let (fw, fh) = {
            let info = self.fb.info();
            (info.width as i64, info.height as i64)
        };
        let (sx64, sy64) = (sx as i64, sy as i64);
        if sx64 >= fw || sy64 >= fh || sx64 + w as i64 <= 0 || sy64 + h as i64 <= 0 {
            return;
        }
        let rp = self.raster_pos.position;
        let t = self.pixel.transfer;
        let state = self.pixel_draw_state();
        let current = self.current.color.to_array();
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
                *v = c;
            }
        }
        let depth_bits = self.fb.info().depth_bits;
        let fb = self.fb.get_mut();
        let rect =
            PixelRect::new_copy(fw as i32, fh as i32, rp.x, rp.y, w, h, t.zoom[0], t.zoom[1]);
        let zoom1 = t.zoom == [1.0, 1.0];
        let mut wr = PixelWriter::new(fb, &state.st).with_inputs(&state.tex, 0.0);
        let Some((rx0, ry0, rx1, ry1)) = wr.region() else {
            return;
        };
        let (bx0, by0, bx1, by1) = rect.bounds();
        let zf = wr.depth_fixed(quad_depth(rp.z));
        // Depth copies go through a texture of the depth buffer's format, twice: the blit of
        // the source into the temporary texture and the quad each sample the depth as a float
        // (z / (2^bits - 1) in f32) and store it again (values above about 0.8 grow by 2).
        let resample = |wr: &PixelWriter, z: u32| {
            let once = |z: u32| match depth_bits {
                16 => wr.depth_fixed(z as f32 * (1.0 / 65535.0)),
                24 => wr.depth_fixed(z as f32 * (1.0 / 16777215.0)),
                _ => z,
            };
            once(once(z))
        };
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
                    GL_DEPTH => {
                        let z = resample(&wr, depth[k]);
                        wr.fragment(i, j, z, current, None)
                    }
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

/// The drawn part of a glDrawPixels image ([`Context::drawpixels_clip`]): `dx`, `dy` texels
/// clipped at the left and bottom, `width` × `height` left; `clipped` when Mesa clipped
/// (zoom (1, 1)), which also sets ROW_LENGTH.
#[derive(Clone, Copy, Debug)]
struct Clip {
    dx: GLsizei,
    dy: GLsizei,
    width: GLsizei,
    height: GLsizei,
    clipped: bool,
}

/// A stencil texel: the index in 8 bits, through S_TO_S first when `map`.
fn stencil_texel(maps: &crate::pixel::PixelMaps, s: u32, map: bool) -> u8 {
    if map {
        // (GLuint) of the float, then the low byte.
        crate::convert::c_to_u32(maps.stencil(s) as f64) as u8
    } else {
        s as u8
    }
}

/// The texel a mapped colour index becomes: _mesa_unpack_color_index_to_rgba_ubyte stores
/// each component with CLAMPED_FLOAT_TO_UBYTE (Mesa's release build: the low byte of
/// `f·255/256 + 32768`), which texstore converts into the texture internal_format() picks
/// for the index type: RGBA8_SNORM for GL_BYTE (`(x·127 + 127) / 255`), RGBA16_SNORM for
/// GL_SHORT and GL_INT (`x·128 + x/2`), exact 8-bit values otherwise.
fn index_texel(rgba: [f32; 4], ty: GLenum) -> [f32; 4] {
    rgba.map(|f| {
        let x = (f * (255.0 / 256.0) + 32768.0).to_bits() & 0xff;
        match ty {
            GL_BYTE => ((x * 127 + 127) / 255) as f32 * (1.0 / 127.0),
            GL_SHORT | GL_INT => (x * 128 + (x >> 1)) as f32 * (1.0 / 32767.0),
            _ => x as f32 * (1.0 / 255.0),
        }
    })
}
