//! The framebuffer (GL 2.1 §4.2): a colour buffer (RGBA8 or RGBA32F), an optional depth
//! buffer (16 or 24 bits) and an optional 8-bit stencil buffer. Rows are stored bottom row
//! first, in GL window coordinates.

use crate::Rect;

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
        let n = width * height;
        let color = match format {
            ColorFormat::Rgba8 => ColorBuffer::Rgba8(vec![[0; 4]; n]),
            ColorFormat::RgbaF32 => ColorBuffer::RgbaF32(vec![[0.0; 4]; n]),
        };
        let depth = (depth_bits > 0).then(|| DepthBuffer { bits: depth_bits, values: vec![0; n] });
        let stencil = (stencil_bits > 0).then(|| vec![0; n]);
        Framebuffer { width, height, color, depth, stencil }
    }

    /// Clears the buffers named in `req` inside `scissor` (or everywhere), honouring the
    /// colour mask for the colour buffer (GL 2.1 §4.2.3).
    pub fn clear(&mut self, _req: &ClearRequest, _scissor: Option<Rect>, _color_mask: [bool; 4]) {
        unimplemented!("raster: Framebuffer::clear")
    }

    /// The colour at window position (x, y) as floats (RGBA8 converted as c / 255).
    pub fn color_at(&self, x: usize, y: usize) -> [f32; 4] {
        let i = y * self.width + x;
        match &self.color {
            ColorBuffer::Rgba8(v) => v[i].map(|c| c as f32 / 255.0),
            ColorBuffer::RgbaF32(v) => v[i],
        }
    }
}
