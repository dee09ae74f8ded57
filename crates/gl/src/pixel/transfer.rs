//! Pixel transfer (GL 2.1 §3.6.5): glPixelTransfer's scales, biases, index shift and offset,
//! the colour and stencil map switches, glPixelZoom, and the pixel maps, with the two ways
//! llvmpipe applies them (docs/mesa-findings.md "Pixel path" §4): the fragment-shader path of
//! glDrawPixels / glCopyPixels and the CPU path of glReadPixels.

use crate::convert::float_to_ubyte;
use crate::enums::*;
use crate::types::*;

/// GL_MAX_PIXEL_MAP_TABLE.
pub const MAX_PIXEL_MAP_TABLE: usize = 256;

/// glPixelTransfer and glPixelZoom state (the GL_PIXEL_MODE_BIT group minus the read buffer).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelTransfer {
    /// RED_SCALE … ALPHA_SCALE.
    pub scale: [f32; 4],
    /// RED_BIAS … ALPHA_BIAS.
    pub bias: [f32; 4],
    pub depth_scale: f32,
    pub depth_bias: f32,
    pub index_shift: GLint,
    pub index_offset: GLint,
    pub map_color: bool,
    pub map_stencil: bool,
    /// GL_ZOOM_X, GL_ZOOM_Y.
    pub zoom: [f32; 2],
}

impl Default for PixelTransfer {
    fn default() -> Self {
        PixelTransfer {
            scale: [1.0; 4],
            bias: [0.0; 4],
            depth_scale: 1.0,
            depth_bias: 0.0,
            index_shift: 0,
            index_offset: 0,
            map_color: false,
            map_stencil: false,
            zoom: [1.0, 1.0],
        }
    }
}

impl PixelTransfer {
    /// Any colour scale or bias in effect (Mesa's IMAGE_SCALE_BIAS_BIT).
    pub fn scale_bias(&self) -> bool {
        self.scale != [1.0; 4] || self.bias != [0.0; 4]
    }

    /// Any colour transfer in effect (scale/bias or the colour maps).
    pub fn color_ops(&self) -> bool {
        self.scale_bias() || self.map_color
    }

    /// Depth scale or bias in effect.
    pub fn depth_ops(&self) -> bool {
        self.depth_scale != 1.0 || self.depth_bias != 0.0
    }
}

/// The ten pixel maps (table 3.3); every map has at least one entry.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelMaps {
    /// Indexed by [`map_index`]: I_TO_I, S_TO_S, I_TO_R, I_TO_G, I_TO_B, I_TO_A, R_TO_R,
    /// G_TO_G, B_TO_B, A_TO_A. S_TO_S holds rounded values, I_TO_I unclamped floats, the
    /// colour maps values clamped to [0, 1].
    pub maps: [Vec<f32>; 10],
}

impl Default for PixelMaps {
    fn default() -> Self {
        PixelMaps {
            maps: std::array::from_fn(|_| vec![0.0]),
        }
    }
}

/// The slot of a GL_PIXEL_MAP_* name in [`PixelMaps::maps`] (the enums are consecutive).
pub fn map_index(map: GLenum) -> Option<usize> {
    (GL_PIXEL_MAP_I_TO_I..=GL_PIXEL_MAP_A_TO_A)
        .contains(&map)
        .then(|| (map - GL_PIXEL_MAP_I_TO_I) as usize)
}

/// The slot of a GL_PIXEL_MAP_*_SIZE query.
pub fn map_size_index(pname: GLenum) -> Option<usize> {
    (GL_PIXEL_MAP_I_TO_I_SIZE..=GL_PIXEL_MAP_A_TO_A_SIZE)
        .contains(&pname)
        .then(|| (pname - GL_PIXEL_MAP_I_TO_I_SIZE) as usize)
}

pub const I_TO_I: usize = 0;
pub const S_TO_S: usize = 1;
pub const I_TO_R: usize = 2;
pub const R_TO_R: usize = 6;

impl PixelMaps {
    /// Stores `values` as map `slot` (Mesa's store_pixelmap).
    pub fn store(&mut self, slot: usize, values: &[f32]) {
        self.maps[slot] = match slot {
            S_TO_S => values.iter().map(|v| v.round()).collect(),
            I_TO_I => values.to_vec(),
            _ => values.iter().map(|v| v.clamp(0.0, 1.0)).collect(),
        };
    }

    /// The colour of colour index `index` on an RGBA context: I_TO_R … I_TO_A at
    /// `index & (size − 1)` (the sizes are powers of two).
    pub fn index_to_rgba(&self, index: u32) -> [f32; 4] {
        std::array::from_fn(|c| {
            let m = &self.maps[I_TO_R + c];
            m[(index as usize) & (m.len() - 1)]
        })
    }

    /// S_TO_S at `s & (size − 1)` (glReadPixels with GL_MAP_STENCIL).
    pub fn stencil(&self, s: u32) -> f32 {
        let m = &self.maps[S_TO_S];
        m[(s as usize) & (m.len() - 1)]
    }
}

/// An RGBA8 value of a map texture entry: llvmpipe samples the colour maps from a 256×256
/// RGBA8 texture.
fn q8(v: f32) -> f32 {
    float_to_ubyte(v) as f32 * (1.0 / 255.0)
}

/// The fragment-shader transfer of glDrawPixels and glCopyPixels colour images: scale and
/// bias (unfused f32), then with GL_MAP_COLOR the R and G maps through the 256-entry map
/// texture; B and A come from a second fetch of the image itself at (floor(b·w),
/// floor(a·h)), returning its R and G (llvmpipe's sampler-slot mix-up, p_mapcolor_gpu).
/// `texel(col, row)` is the image's sampled value at texture coordinates (col, row).
pub fn shader_color(
    t: &PixelTransfer,
    maps: &PixelMaps,
    v: [f32; 4],
    size: (usize, usize),
    texel: impl Fn(usize, usize) -> [f32; 4],
) -> [f32; 4] {
    let mut v = v;
    if t.scale_bias() {
        v = std::array::from_fn(|c| v[c] * t.scale[c] + t.bias[c]);
    }
    if !t.map_color {
        return v;
    }
    let lookup = |c: usize, x: f32| {
        let m = &maps.maps[R_TO_R + c];
        let j = ((x * 256.0).floor().clamp(0.0, 255.0)) as usize;
        q8(m[j * m.len() / 256])
    };
    let (w, h) = size;
    let idx = |x: f32, n: usize| ((x * n as f32).floor().max(0.0) as usize).min(n - 1);
    let other = texel(idx(v[2], w), idx(v[3], h));
    [lookup(0, v[0]), lookup(1, v[1]), other[0], other[1]]
}

/// The CPU transfer of glReadPixels colours: scale and bias (unfused), then each map at
/// lroundeven(clamp01(c)·(size − 1)); the result is not clamped.
pub fn cpu_color(t: &PixelTransfer, maps: &PixelMaps, v: [f32; 4]) -> [f32; 4] {
    let mut v = v;
    if t.scale_bias() {
        v = std::array::from_fn(|c| v[c] * t.scale[c] + t.bias[c]);
    }
    if t.map_color {
        for (c, x) in v.iter_mut().enumerate() {
            let m = &maps.maps[R_TO_R + c];
            let i = (x.clamp(0.0, 1.0) * (m.len() - 1) as f32).round_ties_even() as usize;
            *x = m[i];
        }
    }
    v
}

/// glReadPixels' stencil transfer (pixeltransfer.c): the index shift and offset in 8 bits,
/// then S_TO_S, its value truncated to 8 bits.
pub fn cpu_stencil(t: &PixelTransfer, maps: &PixelMaps, s: u8) -> u8 {
    let sh = t.index_shift;
    let v: u8 = match sh {
        0 => s,
        1..=7 => s << sh,
        -7..=-1 => s >> -sh,
        _ => 0,
    };
    let v = v.wrapping_add(t.index_offset as u8);
    if t.map_stencil {
        // _mesa_map_stencil's (GLubyte) of the float: x86-64's 32-bit truncating conversion.
        crate::convert::c_to_i32(maps.stencil(v as u32) as f64) as u8
    } else {
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stencil_shift_offset_wraps_in_8_bits() {
        // p_transfer §5: {1,2,3,200} with shift 2 offset 1 read 5 9 13 33.
        let t = PixelTransfer {
            index_shift: 2,
            index_offset: 1,
            ..Default::default()
        };
        let m = PixelMaps::default();
        let got: Vec<u8> = [1u8, 2, 3, 200]
            .iter()
            .map(|&s| cpu_stencil(&t, &m, s))
            .collect();
        assert_eq!(got, [5, 9, 13, 33]);
    }

    #[test]
    fn map_slots_follow_the_enum_order() {
        assert_eq!(map_index(GL_PIXEL_MAP_S_TO_S), Some(S_TO_S));
        assert_eq!(map_index(GL_PIXEL_MAP_R_TO_R), Some(R_TO_R));
        assert_eq!(map_index(GL_PIXEL_MAP_A_TO_A), Some(9));
        assert_eq!(map_size_index(GL_PIXEL_MAP_I_TO_R_SIZE), Some(I_TO_R));
    }
}
