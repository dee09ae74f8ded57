//! The accumulation buffer (GL 2.1 §4.2.4) as Mesa's main/accum.c computes it on the
//! RGBA_SNORM16 buffer OSMesa attaches (docs/mesa-findings.md "Pixel path" §8): f32
//! arithmetic, C truncation and 16-bit wrap-around, over the scissored draw region.

use crate::api::list::record;
use crate::context::Context;
use crate::convert::c_to_i32;
use crate::enums::*;
use crate::types::*;
use raster::framebuffer::ColorBuffer;

/// The accumulation buffer and its clear value.
#[derive(Clone, Debug, Default)]
pub(crate) struct AccumState {
    /// glClearAccum, clamped to [−1, 1].
    pub clear_value: [f32; 4],
    /// width × height RGBA int16 values, bottom row first; None without a buffer.
    pub buffer: Option<Vec<[i16; 4]>>,
    pub width: usize,
}

/// C's (GLshort) of a float: the int conversion, then the low 16 bits.
fn to_short(v: f32) -> i16 {
    c_to_i32(v as f64) as i16
}

/// FLOAT_TO_SHORT: ((GLint)(65535·c) − 1) / 2.
fn float_to_short(c: f32) -> i16 {
    ((c_to_i32((65535.0f32 * c) as f64) - 1) / 2) as i16
}

impl Context {
    /// Gives the context an accumulation buffer (`bits` > 0: 16-bit signed components, as
    /// Mesa gives OSMesa for any requested size) or none. Not a GL call: the window-system
    /// layer's choice (OSMesaCreateContextExt's accumBits).
    pub fn set_accum_bits(&mut self, bits: u32) {
        let info = *self.fb.info();
        self.accum.width = info.width;
        self.accum.buffer = (bits > 0).then(|| vec![[0i16; 4]; info.width * info.height]);
    }

    /// GL_ACCUM_*_BITS.
    pub(crate) fn accum_bits(&self) -> u32 {
        if self.accum.buffer.is_some() {
            16
        } else {
            0
        }
    }

    /// Reallocates the accumulation buffer for a resized framebuffer (contents undefined).
    pub(crate) fn resize_accum(&mut self) {
        if self.accum.buffer.is_some() {
            self.set_accum_bits(16);
        }
    }

    /// glClearAccum.
    pub fn clear_accum(&mut self, r: GLfloat, g: GLfloat, b: GLfloat, a: GLfloat) {
        record!(self, move |c: &mut Context| c.clear_accum(r, g, b, a));
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.accum.clear_value = [r, g, b, a].map(|v| v.clamp(-1.0, 1.0));
    }

    /// The scissored draw region (x0, y0, x1, y1).
    fn accum_region(&self) -> Option<(usize, usize, usize, usize)> {
        let st = self.raster_state(0);
        let info = self.fb.info();
        st.draw_region(info.width, info.height)
            .map(|(x0, y0, x1, y1)| (x0 as usize, y0 as usize, x1 as usize, y1 as usize))
    }

    /// glClear(GL_ACCUM_BUFFER_BIT)'s part: without a buffer nothing happens.
    pub(crate) fn clear_accum_buffer(&mut self) {
        let Some((x0, y0, x1, y1)) = self.accum_region() else {
            return;
        };
        let v = self.accum.clear_value.map(float_to_short);
        let w = self.accum.width;
        if let Some(buf) = self.accum.buffer.as_mut() {
            for y in y0..y1 {
                buf[y * w + x0..y * w + x1].fill(v);
            }
        }
    }

    /// glAccum: GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD (§4.2.4). GL_RETURN honours
    /// the colour mask and scissor but no other fragment operation.
    pub fn accum(&mut self, op: GLenum, value: GLfloat) {
        record!(self, move |c: &mut Context| c.accum(op, value));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if !matches!(op, GL_ACCUM | GL_LOAD | GL_RETURN | GL_MULT | GL_ADD) {
            return self.set_error(GL_INVALID_ENUM);
        }
        if self.accum.buffer.is_none() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if self.render.mode != GL_RENDER {
            return;
        }
        self.flush_current();
        let Some((x0, y0, x1, y1)) = self.accum_region() else {
            return;
        };
        let w = self.accum.width;
        match op {
            GL_ADD | GL_MULT => {
                if (op == GL_ADD && value == 0.0) || (op == GL_MULT && value == 1.0) {
                    return;
                }
                let incr = to_short(value * 32767.0);
                let buf = self.accum.buffer.as_mut().expect("checked above");
                for y in y0..y1 {
                    for p in &mut buf[y * w + x0..y * w + x1] {
                        for c in p.iter_mut() {
                            *c = if op == GL_ADD {
                                c.wrapping_add(incr)
                            } else {
                                to_short(*c as f32 * value)
                            };
                        }
                    }
                }
            }
            GL_ACCUM | GL_LOAD => {
                if (op == GL_ACCUM && value == 0.0) || self.buffers.read == GL_NONE {
                    return;
                }
                let scale = value * 32767.0;
                self.join_raster();
                let fb = self.fb.get();
                let colors: Vec<[f32; 4]> = (y0..y1)
                    .flat_map(|y| (x0..x1).map(move |x| (x, y)))
                    .map(|(x, y)| {
                        let i = fb.index(x, y);
                        match &fb.color {
                            ColorBuffer::Rgba8(v) => v[i].map(|c| c as f32 * (1.0 / 255.0)),
                            ColorBuffer::RgbaF32(v) => v[i],
                        }
                    })
                    .collect();
                let buf = self.accum.buffer.as_mut().expect("checked above");
                let mut k = 0;
                for y in y0..y1 {
                    for p in &mut buf[y * w + x0..y * w + x1] {
                        for (c, &col) in p.iter_mut().zip(&colors[k]) {
                            let v = to_short(col * scale);
                            *c = if op == GL_LOAD { v } else { c.wrapping_add(v) };
                        }
                        k += 1;
                    }
                }
            }
            _ => {
                if !self.draws_color() {
                    return;
                }
                self.fb_generation += 1;
                let scale = value / 32767.0;
                let mask = self.raster.color_mask;
                let buf = self.accum.buffer.take().expect("checked above");
                self.join_raster();
                let fb = self.fb.get_mut();
                for y in y0..y1 {
                    for x in x0..x1 {
                        let a = buf[y * w + x];
                        let i = fb.index(x, y);
                        let v = a.map(|c| c as f32 * scale);
                        match &mut fb.color {
                            ColorBuffer::Rgba8(px) => {
                                for k in 0..4 {
                                    if mask[k] {
                                        px[i][k] = raster::convert::float_to_unorm8(v[k]);
                                    }
                                }
                            }
                            ColorBuffer::RgbaF32(px) => {
                                for k in 0..4 {
                                    if mask[k] {
                                        px[i][k] = v[k];
                                    }
                                }
                            }
                        }
                    }
                }
                self.accum.buffer = Some(buf);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_conversions_wrap_as_c() {
        // p_accum: FLOAT_TO_SHORT(0.5) = 16383; (GLshort) truncates and wraps.
        assert_eq!(float_to_short(0.5), 16383);
        assert_eq!(float_to_short(-1.0), -32768);
        assert_eq!(to_short(40000.0), (40000i32 as i16));
        assert_eq!(to_short(-1.5), -1);
    }
}
