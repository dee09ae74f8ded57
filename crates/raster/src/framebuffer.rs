//! The framebuffer (GL 2.1 §4.2): a colour buffer (RGBA8 or RGBA32F), an optional depth
//! buffer (16 or 24 bits) and an optional 8-bit stencil buffer. Rows are stored bottom row
//! first, in GL window coordinates, [`Framebuffer::stride`] pixels apart ([`row_stride`]).

use crate::convert::{clear_depth_to_fixed, float_to_unorm8};
use crate::state::Rect;
use crate::threads::fill;

/// Storage format of the colour buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorFormat {
    /// 8 bits per channel, written as lrintf(clamp01(c) * 255).
    Rgba8,
    /// 32-bit float per channel, unclamped unless the fragment colour is clamped.
    RgbaF32,
}

/// Colour storage, bottom row first.
#[derive(Clone, Debug, PartialEq)]
pub enum ColorBuffer {
    Rgba8(Vec<[u8; 4]>),
    RgbaF32(Vec<[f32; 4]>),
}

/// Depth storage: unsigned normalized integers of `bits` bits (16 or 24), bottom row first.
#[derive(Clone, Debug, PartialEq)]
pub struct DepthBuffer {
    pub bits: u32,
    pub values: Vec<u32>,
}

/// What glClear clears, with the values to clear to.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ClearRequest {
    pub color: Option<[f32; 4]>,
    pub depth: Option<f64>,
    pub stencil: Option<u8>,
}

/// The drawing surface.
#[derive(Clone, Debug)]
pub struct Framebuffer {
    pub width: usize,
    pub height: usize,
    /// Pixels from one stored row to the next (every buffer): [`row_stride`]`(width)`.
    pub stride: usize,
    pub color: ColorBuffer,
    pub depth: Option<DepthBuffer>,
    pub stencil: Option<Vec<u8>>,
}

impl Framebuffer {
    /// A cleared framebuffer; `depth_bits` 0 means no depth buffer, `stencil_bits` 0 no stencil.
    pub fn new(
        width: usize,
        height: usize,
        format: ColorFormat,
        depth_bits: u32,
        stencil_bits: u32,
    ) -> Self {
        let stride = row_stride(width);
        let n = stride * height;
        let color = match format {
            ColorFormat::Rgba8 => ColorBuffer::Rgba8(vec![[0; 4]; n]),
            ColorFormat::RgbaF32 => ColorBuffer::RgbaF32(vec![[0.0; 4]; n]),
        };
        let depth = (depth_bits > 0).then(|| DepthBuffer {
            bits: depth_bits,
            values: vec![0; n],
        });
        let stencil = (stencil_bits > 0).then(|| vec![0; n]);
        Framebuffer {
            width,
            height,
            stride,
            color,
            depth,
            stencil,
        }
    }

    /// Clears the buffers named in `req` inside `scissor` (or everywhere), honouring the
    /// colour mask for the colour buffer (GL 2.1 §4.2.3). RGBA8 clears store
    /// lrintf(clamp01(c)·255) (mesa-behaviour.md §3); depth clears store
    /// round-half-even(d·(2^bits − 1)) computed in double, as llvmpipe does (probe_misc: 0.3 →
    /// 5033164, 0.65 → 10905190). The depth value is clamped to [0, 1].
    pub fn clear(&mut self, req: &ClearRequest, scissor: Option<Rect>, color_mask: [bool; 4]) {
        let (x0, y0, x1, y1) = match self.clip_rect(scissor) {
            Some(r) => r,
            None => return,
        };
        let (w, st) = (self.width, self.stride);
        if let Some(c) = req.color {
            match &mut self.color {
                ColorBuffer::Rgba8(v) if color_mask == [true; 4] && x0 == 0 && x1 == w => {
                    fill(&mut v[y0 * st..y1 * st], c.map(float_to_unorm8));
                }
                ColorBuffer::Rgba8(v) => {
                    let b = c.map(float_to_unorm8);
                    for y in y0..y1 {
                        for p in &mut v[y * st + x0..y * st + x1] {
                            for k in 0..4 {
                                if color_mask[k] {
                                    p[k] = b[k];
                                }
                            }
                        }
                    }
                }
                ColorBuffer::RgbaF32(v) => {
                    for y in y0..y1 {
                        for p in &mut v[y * st + x0..y * st + x1] {
                            for k in 0..4 {
                                if color_mask[k] {
                                    p[k] = c[k];
                                }
                            }
                        }
                    }
                }
            }
        }
        if let (Some(d), Some(db)) = (req.depth, self.depth.as_mut()) {
            let z = clear_depth_to_fixed(d, db.bits);
            if x0 == 0 && x1 == w {
                fill(&mut db.values[y0 * st..y1 * st], z);
            } else {
                for y in y0..y1 {
                    db.values[y * st + x0..y * st + x1].fill(z);
                }
            }
        }
        if let (Some(s), Some(sb)) = (req.stencil, self.stencil.as_mut()) {
            for y in y0..y1 {
                sb[y * st + x0..y * st + x1].fill(s);
            }
        }
    }

    /// The framebuffer rectangle (x0, y0, x1, y1), exclusive upper bounds, intersected with
    /// `scissor`; None when empty.
    pub fn clip_rect(&self, scissor: Option<Rect>) -> Option<(usize, usize, usize, usize)> {
        let (mut x0, mut y0, mut x1, mut y1) = (0i64, 0i64, self.width as i64, self.height as i64);
        if let Some(s) = scissor {
            x0 = x0.max(s.x as i64);
            y0 = y0.max(s.y as i64);
            x1 = x1.min(s.x as i64 + s.width.max(0) as i64);
            y1 = y1.min(s.y as i64 + s.height.max(0) as i64);
        }
        (x0 < x1 && y0 < y1).then_some((x0 as usize, y0 as usize, x1 as usize, y1 as usize))
    }

    /// The colour buffer's format.
    pub fn format(&self) -> ColorFormat {
        match self.color {
            ColorBuffer::Rgba8(_) => ColorFormat::Rgba8,
            ColorBuffer::RgbaF32(_) => ColorFormat::RgbaF32,
        }
    }

    /// Depth buffer bits (0 without a depth buffer).
    pub fn depth_bits(&self) -> u32 {
        self.depth.as_ref().map_or(0, |d| d.bits)
    }

    /// The index of pixel (x, y) (inside the framebuffer) in its buffers.
    #[inline]
    pub fn index(&self, x: usize, y: usize) -> usize {
        y * self.stride + x
    }

    /// The RGBA8 value at (x, y); float buffers convert as lrintf(clamp01(c)·255).
    pub fn rgba8_at(&self, x: usize, y: usize) -> [u8; 4] {
        let i = self.index(x, y);
        match &self.color {
            ColorBuffer::Rgba8(v) => v[i],
            ColorBuffer::RgbaF32(v) => v[i].map(float_to_unorm8),
        }
    }

    /// Reads the pixels of `rect` (clipped to the framebuffer; pixels outside read as zero)
    /// as RGBA8, bottom row first, as glReadPixels(GL_RGBA, GL_UNSIGNED_BYTE) does.
    pub fn read_rgba8(&self, rect: Rect) -> Vec<[u8; 4]> {
        self.read_rect(rect, [0; 4], |x, y| self.rgba8_at(x, y))
    }

    /// Reads `rect` as RGBA floats (RGBA8 converted as c / 255), bottom row first.
    pub fn read_rgba_f32(&self, rect: Rect) -> Vec<[f32; 4]> {
        self.read_rect(rect, [0.0; 4], |x, y| self.color_at(x, y))
    }

    /// The stored depth integer at (x, y), or None without a depth buffer.
    pub fn depth_raw_at(&self, x: usize, y: usize) -> Option<u32> {
        self.depth.as_ref().map(|d| d.values[self.index(x, y)])
    }

    /// The depth at (x, y) normalized to [0, 1] (value / (2^bits − 1)), or None.
    pub fn depth_at(&self, x: usize, y: usize) -> Option<f32> {
        self.depth
            .as_ref()
            .map(|d| (d.values[self.index(x, y)] as f64 / ((1u64 << d.bits) - 1) as f64) as f32)
    }

    /// Reads `rect` of the depth buffer as raw integers, bottom row first (None without one).
    pub fn read_depth_raw(&self, rect: Rect) -> Option<Vec<u32>> {
        self.depth.as_ref()?;
        Some(self.read_rect(rect, 0, |x, y| self.depth_raw_at(x, y).unwrap_or(0)))
    }

    /// Reads `rect` of the depth buffer normalized to [0, 1], bottom row first.
    pub fn read_depth_f32(&self, rect: Rect) -> Option<Vec<f32>> {
        self.depth.as_ref()?;
        Some(self.read_rect(rect, 0.0, |x, y| self.depth_at(x, y).unwrap_or(0.0)))
    }

    /// The colour buffer as RGBA8 bytes, top row first (for PNG output).
    pub fn rgba8_top_row_first(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.width * self.height * 4);
        for y in (0..self.height).rev() {
            for x in 0..self.width {
                out.extend_from_slice(&self.rgba8_at(x, y));
            }
        }
        out
    }

    fn read_rect<T: Copy>(&self, rect: Rect, zero: T, f: impl Fn(usize, usize) -> T) -> Vec<T> {
        let (w, h) = (rect.width.max(0) as usize, rect.height.max(0) as usize);
        let mut out = Vec::with_capacity(w * h);
        for j in 0..h as i64 {
            for i in 0..w as i64 {
                let (x, y) = (rect.x as i64 + i, rect.y as i64 + j);
                if x >= 0 && y >= 0 && (x as usize) < self.width && (y as usize) < self.height {
                    out.push(f(x as usize, y as usize));
                } else {
                    out.push(zero);
                }
            }
        }
        out
    }

    /// The colour at window position (x, y) as floats (RGBA8 converted as c / 255).
    pub fn color_at(&self, x: usize, y: usize) -> [f32; 4] {
        let i = self.index(x, y);
        match &self.color {
            ColorBuffer::Rgba8(v) => v[i].map(|c| c as f32 / 255.0),
            ColorBuffer::RgbaF32(v) => v[i],
        }
    }
}

/// Mutable colour rows of a [`Target`].
#[derive(Debug)]
pub enum ColorRows<'a> {
    Rgba8(&'a mut [[u8; 4]]),
    RgbaF32(&'a mut [[f32; 4]]),
}

/// A band of whole framebuffer rows `row0..row0 + rows` that fragments are written to:
/// the whole framebuffer ([`Framebuffer::target`]) or one of the disjoint bands that
/// threads rasterize in parallel ([`Target::split_rows`]).
#[derive(Debug)]
pub struct Target<'a> {
    pub width: usize,
    /// Pixels from one stored row to the next ([`Framebuffer::stride`]).
    pub stride: usize,
    /// First framebuffer row of the band.
    pub row0: usize,
    /// Number of rows in the band.
    pub rows: usize,
    pub color: ColorRows<'a>,
    pub depth: Option<&'a mut [u32]>,
    /// Bits of the depth buffer (0: none).
    pub depth_bits: u32,
    pub stencil: Option<&'a mut [u8]>,
}

impl Framebuffer {
    /// The whole colour and depth buffers as a fragment target.
    pub fn target(&mut self) -> Target<'_> {
        Target {
            width: self.width,
            stride: self.stride,
            row0: 0,
            rows: self.height,
            color: match &mut self.color {
                ColorBuffer::Rgba8(v) => ColorRows::Rgba8(v),
                ColorBuffer::RgbaF32(v) => ColorRows::RgbaF32(v),
            },
            depth_bits: self.depth.as_ref().map_or(0, |d| d.bits),
            depth: self.depth.as_mut().map(|d| d.values.as_mut_slice()),
            stencil: self.stencil.as_deref_mut(),
        }
    }
}

impl<'a> Target<'a> {
    /// A band of no rows (a placeholder while a band is split).
    pub fn empty() -> Target<'a> {
        Target {
            width: 0,
            stride: 0,
            row0: 0,
            rows: 0,
            color: ColorRows::Rgba8(&mut []),
            depth: None,
            depth_bits: 0,
            stencil: None,
        }
    }

    /// The index of pixel (x, y) (framebuffer coordinates) in this band's slices.
    #[inline]
    pub fn index(&self, x: i32, y: i32) -> usize {
        (y as usize - self.row0) * self.stride + x as usize
    }

    /// Splits the band into consecutive bands of `rows` rows each (the last may be shorter).
    pub fn split_rows(self, rows: usize) -> Vec<Target<'a>> {
        let rows = rows.max(1);
        let total = self.rows;
        self.split_at_rows((1..total.div_ceil(rows)).map(|k| k * rows))
    }

    /// Splits the band before each of the rows `cuts` (counted from the band's first row,
    /// increasing, each inside the band): one band more than there are cuts.
    pub fn split_at_rows(self, cuts: impl IntoIterator<Item = usize>) -> Vec<Target<'a>> {
        let (w, stride, total, first) = (self.width, self.stride, self.rows, self.row0);
        let depth_bits = self.depth_bits;
        let mut out = Vec::new();
        let mut rest = self;
        for cut in cuts {
            let at = cut.wrapping_sub(rest.row0 - first);
            assert!(
                at > 0 && at < rest.rows,
                "split_at_rows: cuts increase inside the band"
            );
            let n = at * stride;
            let (color, color_rest) = match rest.color {
                ColorRows::Rgba8(v) => {
                    let (a, b) = v.split_at_mut(n);
                    (ColorRows::Rgba8(a), ColorRows::Rgba8(b))
                }
                ColorRows::RgbaF32(v) => {
                    let (a, b) = v.split_at_mut(n);
                    (ColorRows::RgbaF32(a), ColorRows::RgbaF32(b))
                }
            };
            let (depth, depth_rest) = match rest.depth {
                Some(d) => {
                    let (a, b) = d.split_at_mut(n);
                    (Some(a), Some(b))
                }
                None => (None, None),
            };
            let (stencil, stencil_rest) = match rest.stencil {
                Some(s) => {
                    let (a, b) = s.split_at_mut(n);
                    (Some(a), Some(b))
                }
                None => (None, None),
            };
            out.push(Target {
                width: w,
                stride,
                row0: rest.row0,
                rows: at,
                color,
                depth,
                depth_bits,
                stencil,
            });
            rest = Target {
                width: w,
                stride,
                row0: rest.row0 + at,
                rows: rest.rows - at,
                color: color_rest,
                depth: depth_rest,
                depth_bits,
                stencil: stencil_rest,
            };
        }
        debug_assert_eq!(out.iter().map(|t| t.rows).sum::<usize>() + rest.rows, total);
        out.push(rest);
        out
    }
}

/// Pixels from one stored row of a framebuffer `width` pixels wide to the next: a multiple of
/// 16 pixels (64-byte lines of RGBA8) with an odd number of lines, so that the same columns of
/// consecutive rows fall in different cache sets. With rows of a power of two of 4 KB or more
/// they all fell in the same sets, and the 16 to 64 rows of a small triangle's box evicted
/// each other: scene 1 at 4096² took 74–75 ms a frame against 63–66 ms at 4080² and 4112²
/// (2048²: 30 ms against 26 at 2064²). Every width is padded so that every test runs on
/// padded rows.
pub fn row_stride(width: usize) -> usize {
    let s = width.next_multiple_of(16).max(16);
    if (s / 16).is_multiple_of(2) {
        s + 16
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn split_at_rows_cuts_each_buffer_at_the_same_rows() {
        let mut fb = Framebuffer::new(3, 7, crate::ColorFormat::Rgba8, 16, 8);
        let bands = fb.target().split_at_rows([2, 3, 6]);
        let rows: Vec<(usize, usize)> = bands.iter().map(|b| (b.row0, b.rows)).collect();
        assert_eq!(rows, [(0, 2), (2, 1), (3, 3), (6, 1)]);
        for b in &bands {
            let ColorRows::Rgba8(c) = &b.color else {
                panic!("RGBA8 target");
            };
            assert_eq!((b.width, b.stride), (3, 16));
            assert_eq!(c.len(), 16 * b.rows);
            assert_eq!(b.depth.as_ref().map(|d| d.len()), Some(16 * b.rows));
            assert_eq!(b.stencil.as_ref().map(|s| s.len()), Some(16 * b.rows));
        }
        // split_rows is split_at_rows at every `rows` rows.
        let rows: Vec<(usize, usize)> = fb
            .target()
            .split_rows(3)
            .iter()
            .map(|b| (b.row0, b.rows))
            .collect();
        assert_eq!(rows, [(0, 3), (3, 3), (6, 1)]);
    }

    #[test]
    fn row_strides_are_odd_numbers_of_lines() {
        let strides: Vec<usize> = [1, 16, 17, 32, 83, 1000, 1008, 1024, 2048, 4096, 4112]
            .map(row_stride)
            .into();
        assert_eq!(
            strides,
            [16, 16, 48, 48, 112, 1008, 1008, 1040, 2064, 4112, 4112]
        );
        for w in 1..5000 {
            let s = row_stride(w);
            assert!(
                s >= w && s < w + 32 && s.is_multiple_of(16) && !(s / 16).is_multiple_of(2),
                "{w}: {s}"
            );
        }
    }
}
