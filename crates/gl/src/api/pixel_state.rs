//! Pixel-path state entry points (GL 2.1 §3.6.1–3.6.5, §4.2.1, §4.3.2): glPixelStore,
//! glPixelTransfer, glPixelMap and glGetPixelMap, glPixelZoom, glDrawBuffer, glReadBuffer,
//! with Mesa's errors, rounding and storage (docs/mesa-findings.md "Pixel path" §4, §6, §7).

use crate::api::list::record;
use crate::context::Context;
use crate::convert::{c_to_i32, c_to_u32};
use crate::enums::*;
use crate::pixel::transfer::{map_index, I_TO_I, MAX_PIXEL_MAP_TABLE, S_TO_S};
use crate::pixel::PixelStore;
use crate::types::*;

impl Context {
    /// glPixelStorei (executed at once even while a list is compiled, §5.4). Negative
    /// lengths and skips are GL_INVALID_VALUE; the alignment must be 1, 2, 4 or 8; the
    /// boolean pnames store `param != 0`.
    pub fn pixel_store_i(&mut self, pname: GLenum, param: GLint) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        let (pack, name) = match pname {
            GL_PACK_SWAP_BYTES..=GL_PACK_ALIGNMENT | GL_PACK_SKIP_IMAGES | GL_PACK_IMAGE_HEIGHT => {
                (true, pname)
            }
            GL_UNPACK_SWAP_BYTES..=GL_UNPACK_ALIGNMENT
            | GL_UNPACK_SKIP_IMAGES
            | GL_UNPACK_IMAGE_HEIGHT => (false, pname),
            _ => return self.set_error(GL_INVALID_ENUM),
        };
        let st: &mut PixelStore = if pack {
            &mut self.pixel.pack
        } else {
            &mut self.pixel.unpack
        };
        let nonneg = |v: GLint| v >= 0;
        let bad = match name {
            GL_PACK_SWAP_BYTES | GL_UNPACK_SWAP_BYTES => {
                st.swap_bytes = param != 0;
                false
            }
            GL_PACK_LSB_FIRST | GL_UNPACK_LSB_FIRST => {
                st.lsb_first = param != 0;
                false
            }
            GL_PACK_ALIGNMENT | GL_UNPACK_ALIGNMENT => {
                let ok = matches!(param, 1 | 2 | 4 | 8);
                if ok {
                    st.alignment = param;
                }
                !ok
            }
            _ => {
                let ok = nonneg(param);
                if ok {
                    let slot = match name {
                        GL_PACK_ROW_LENGTH | GL_UNPACK_ROW_LENGTH => &mut st.row_length,
                        GL_PACK_SKIP_ROWS | GL_UNPACK_SKIP_ROWS => &mut st.skip_rows,
                        GL_PACK_SKIP_PIXELS | GL_UNPACK_SKIP_PIXELS => &mut st.skip_pixels,
                        GL_PACK_SKIP_IMAGES | GL_UNPACK_SKIP_IMAGES => &mut st.skip_images,
                        _ => &mut st.image_height,
                    };
                    *slot = param;
                }
                !ok
            }
        };
        if bad {
            self.set_error(GL_INVALID_VALUE);
        }
    }

    /// glPixelStoref: Mesa rounds the value with lroundf and stores it as glPixelStorei.
    pub fn pixel_store_f(&mut self, pname: GLenum, param: GLfloat) {
        let v = param.round();
        let v = if v.is_nan() {
            0
        } else {
            v.clamp(i32::MIN as f32, i32::MAX as f32) as GLint
        };
        self.pixel_store_i(pname, v);
    }

    /// The unpack state (glDrawPixels, glBitmap, glPixelMap sources).
    pub fn unpack_state(&self) -> &PixelStore {
        &self.pixel.unpack
    }

    /// The pack state (glReadPixels destinations).
    pub fn pack_state(&self) -> &PixelStore {
        &self.pixel.pack
    }

    /// The pack alignment in force (GL_PACK_ALIGNMENT).
    pub fn pack_alignment(&self) -> GLint {
        self.pixel.pack.alignment
    }

    /// glPixelTransferf: scales and biases are stored unclamped, INDEX_SHIFT/OFFSET truncate,
    /// MAP_COLOR/MAP_STENCIL store `param != 0`.
    pub fn pixel_transfer_f(&mut self, pname: GLenum, param: GLfloat) {
        record!(self, move |c: &mut Context| c
            .pixel_transfer_f(pname, param));
        if self.inside_begin_end_else_flush() {
            return;
        }
        let t = &mut self.pixel.transfer;
        match pname {
            GL_MAP_COLOR => t.map_color = param != 0.0,
            GL_MAP_STENCIL => t.map_stencil = param != 0.0,
            // Mesa's (GLint) of the float: x86-64 gives INT_MIN beyond the int range.
            GL_INDEX_SHIFT => t.index_shift = c_to_i32(param as f64),
            GL_INDEX_OFFSET => t.index_offset = c_to_i32(param as f64),
            GL_RED_SCALE => t.scale[0] = param,
            GL_GREEN_SCALE => t.scale[1] = param,
            GL_BLUE_SCALE => t.scale[2] = param,
            GL_ALPHA_SCALE => t.scale[3] = param,
            GL_RED_BIAS => t.bias[0] = param,
            GL_GREEN_BIAS => t.bias[1] = param,
            GL_BLUE_BIAS => t.bias[2] = param,
            GL_ALPHA_BIAS => t.bias[3] = param,
            GL_DEPTH_SCALE => t.depth_scale = param,
            GL_DEPTH_BIAS => t.depth_bias = param,
            _ => self.set_error(GL_INVALID_ENUM),
        }
    }

    /// glPixelTransferi (as glPixelTransferf of the integer).
    pub fn pixel_transfer_i(&mut self, pname: GLenum, param: GLint) {
        self.pixel_transfer_f(pname, param as GLfloat);
    }

    /// glPixelZoom.
    pub fn pixel_zoom(&mut self, x: GLfloat, y: GLfloat) {
        record!(self, move |c: &mut Context| c.pixel_zoom(x, y));
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.pixel.transfer.zoom = [x, y];
    }

    /// The checks of glPixelMap*: the size (1–256, a power of two for S_TO_S and I_TO_R/G/B/A)
    /// before the map name. Returns the map slot.
    fn pixel_map_slot(&mut self, map: GLenum, size: GLsizei) -> Option<usize> {
        if self.inside_begin_end_else_flush() {
            return None;
        }
        if size < 1 || size as usize > MAX_PIXEL_MAP_TABLE {
            self.set_error(GL_INVALID_VALUE);
            return None;
        }
        if (GL_PIXEL_MAP_S_TO_S..=GL_PIXEL_MAP_I_TO_A).contains(&map)
            && !(size as u32).is_power_of_two()
        {
            self.set_error(GL_INVALID_VALUE);
            return None;
        }
        let Some(slot) = map_index(map) else {
            self.set_error(GL_INVALID_ENUM);
            return None;
        };
        Some(slot)
    }

    /// glPixelMapfv: `values` holds at least `size` floats.
    pub fn pixel_map_fv(&mut self, map: GLenum, size: GLsizei, values: &[GLfloat]) {
        let v: Vec<f32> = values.iter().take(size.max(0) as usize).copied().collect();
        record!(self, move |c: &mut Context| c.pixel_map_fv(
            map,
            v.len() as GLsizei,
            &v
        ));
        let Some(slot) = self.pixel_map_slot(map, size) else {
            return;
        };
        if values.len() < size as usize {
            return self.set_error(GL_INVALID_VALUE);
        }
        self.pixel.maps.store(slot, &values[..size as usize]);
    }

    /// glPixelMapuiv: colour maps convert u·(1/4294967295) (in double), index maps take the
    /// integer.
    pub fn pixel_map_uiv(&mut self, map: GLenum, size: GLsizei, values: &[GLuint]) {
        let f: Vec<f32> = values
            .iter()
            .take(size.max(0) as usize)
            .map(|&u| {
                if matches!(map, GL_PIXEL_MAP_I_TO_I | GL_PIXEL_MAP_S_TO_S) {
                    u as f32
                } else {
                    (u as f64 * (1.0f32 as f64 / 4294967295.0)) as f32
                }
            })
            .collect();
        self.pixel_map_converted(map, size, f, values.len());
    }

    /// glPixelMapusv: colour maps convert u·(1/65535), index maps take the integer.
    pub fn pixel_map_usv(&mut self, map: GLenum, size: GLsizei, values: &[GLushort]) {
        let f: Vec<f32> = values
            .iter()
            .take(size.max(0) as usize)
            .map(|&u| {
                if matches!(map, GL_PIXEL_MAP_I_TO_I | GL_PIXEL_MAP_S_TO_S) {
                    u as f32
                } else {
                    u as f32 * (1.0 / 65535.0)
                }
            })
            .collect();
        self.pixel_map_converted(map, size, f, values.len());
    }

    fn pixel_map_converted(&mut self, map: GLenum, size: GLsizei, f: Vec<f32>, given: usize) {
        if self.list_recording() {
            // Stored as the converted floats, as Mesa's display list does.
            let v = f.clone();
            let cmd = move |c: &mut Context| c.store_pixel_map(map, size, &v, usize::MAX);
            if self.lists.record_cold(cmd) {
                return;
            }
        }
        self.store_pixel_map(map, size, &f, given);
    }

    fn store_pixel_map(&mut self, map: GLenum, size: GLsizei, f: &[f32], given: usize) {
        let Some(slot) = self.pixel_map_slot(map, size) else {
            return;
        };
        if given < size as usize || f.len() < size as usize {
            return self.set_error(GL_INVALID_VALUE);
        }
        self.pixel.maps.store(slot, &f[..size as usize]);
    }

    /// The number of entries of a pixel map (what glGetPixelMap writes), None for a bad name.
    pub fn pixel_map_size(&self, map: GLenum) -> Option<usize> {
        map_index(map).map(|s| self.pixel.maps.maps[s].len())
    }

    fn pixel_map_for_get(&mut self, map: GLenum) -> Option<usize> {
        if self.inside_begin_end_else_flush() {
            return None;
        }
        let Some(slot) = map_index(map) else {
            self.set_error(GL_INVALID_ENUM);
            return None;
        };
        Some(slot)
    }

    /// glGetPixelMapfv.
    pub fn get_pixel_map_fv(&mut self, map: GLenum, out: &mut [GLfloat]) {
        let Some(slot) = self.pixel_map_for_get(map) else {
            return;
        };
        for (o, &v) in out.iter_mut().zip(&self.pixel.maps.maps[slot]) {
            *o = v;
        }
    }

    /// glGetPixelMapuiv: colour and I_TO_I maps as (GLuint)(v·4294967295.0); S_TO_S returns
    /// the stored floats' bits (Mesa copies the float array).
    pub fn get_pixel_map_uiv(&mut self, map: GLenum, out: &mut [GLuint]) {
        let Some(slot) = self.pixel_map_for_get(map) else {
            return;
        };
        for (o, &v) in out.iter_mut().zip(&self.pixel.maps.maps[slot]) {
            *o = if slot == S_TO_S {
                v.to_bits()
            } else {
                c_to_u32(v as f64 * 4294967295.0)
            };
        }
    }

    /// glGetPixelMapusv: I_TO_I and S_TO_S truncate clamp(v, 0, 65535); colour maps
    /// lroundeven(clamp01(v)·65535).
    pub fn get_pixel_map_usv(&mut self, map: GLenum, out: &mut [GLushort]) {
        let Some(slot) = self.pixel_map_for_get(map) else {
            return;
        };
        for (o, &v) in out.iter_mut().zip(&self.pixel.maps.maps[slot]) {
            *o = if slot == S_TO_S || slot == I_TO_I {
                v.clamp(0.0, 65535.0) as u16
            } else {
                (v.clamp(0.0, 1.0) * 65535.0).round_ties_even() as u16
            };
        }
    }

    /// glDrawBuffer on the single-buffered OSMesa framebuffer: FRONT, BACK, FRONT_AND_BACK,
    /// LEFT, FRONT_LEFT, BACK_LEFT and NONE are accepted (all but NONE reach the colour
    /// buffer); RIGHT, the *_RIGHT names, AUX0–3 and colour attachments are
    /// GL_INVALID_OPERATION; anything else GL_INVALID_ENUM.
    pub fn draw_buffer(&mut self, mode: GLenum) {
        record!(self, move |c: &mut Context| c.draw_buffer(mode));
        if self.inside_begin_end_else_flush() {
            return;
        }
        match buffer_error(mode) {
            GL_NO_ERROR => {
                self.flush_bitmaps();
                self.buffers.draw = mode;
            }
            e => self.set_error(e),
        }
    }

    /// glReadBuffer: the same names as glDrawBuffer.
    pub fn read_buffer(&mut self, mode: GLenum) {
        record!(self, move |c: &mut Context| c.read_buffer(mode));
        if self.inside_begin_end_else_flush() {
            return;
        }
        match buffer_error(mode) {
            GL_NO_ERROR => self.buffers.read = mode,
            e => self.set_error(e),
        }
    }

    /// Whether draws reach the colour buffer (glDrawBuffer is not GL_NONE).
    pub(crate) fn draws_color(&self) -> bool {
        self.buffers.draw != GL_NONE
    }
}

/// The error of glDrawBuffer / glReadBuffer(`mode`) on OSMesa (p_state 2).
fn buffer_error(mode: GLenum) -> GLenum {
    match mode {
        GL_NONE | GL_FRONT | GL_BACK | GL_FRONT_AND_BACK | GL_LEFT | GL_FRONT_LEFT
        | GL_BACK_LEFT => GL_NO_ERROR,
        GL_RIGHT | GL_FRONT_RIGHT | GL_BACK_RIGHT | GL_AUX0 | GL_AUX1 | GL_AUX2 | GL_AUX3 => {
            GL_INVALID_OPERATION
        }
        m if (GL_COLOR_ATTACHMENT0..GL_COLOR_ATTACHMENT0 + 32).contains(&m) => GL_INVALID_OPERATION,
        _ => GL_INVALID_ENUM,
    }
}
