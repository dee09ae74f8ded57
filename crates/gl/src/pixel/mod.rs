//! The pixel path's state and arithmetic (GL 2.1 §3.6, §4.3): client formats and types
//! ([`format`]), decoding client images ([`unpack`]) and encoding framebuffer values into
//! them ([`pack`]), pixel transfer ([`transfer`]) and the raster position
//! ([`RasterPos`]). The entry points live in `crate::api` (pixel_state, raster_pos, bitmap,
//! draw_pixels, pixels, accum, select).

pub mod drawpix_cache;
pub mod format;
pub mod pack;
pub mod transfer;
pub mod unpack;

pub use format::{image_bytes, PixelStore};
pub use transfer::{PixelMaps, PixelTransfer};

use glam::Vec4;

use crate::enums::*;
use crate::types::*;

/// The raster position and its associated data (GL 2.1 §2.13, table 6.3's current raster
/// state).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterPos {
    /// Window x, y, z and the clip w (Mesa stores clip w, not 1/w).
    pub position: Vec4,
    pub valid: bool,
    pub color: Vec4,
    pub secondary_color: Vec4,
    /// Per texture coordinate unit.
    pub tex_coord: [Vec4; crate::texture::MAX_TEXTURE_COORD_UNITS],
    pub distance: f32,
}

impl Default for RasterPos {
    fn default() -> Self {
        RasterPos {
            position: Vec4::new(0.0, 0.0, 0.0, 1.0),
            valid: true,
            color: Vec4::ONE,
            secondary_color: Vec4::new(0.0, 0.0, 0.0, 1.0),
            tex_coord: [Vec4::new(0.0, 0.0, 0.0, 1.0); crate::texture::MAX_TEXTURE_COORD_UNITS],
            distance: 0.0,
        }
    }
}

/// The draw and read buffer selections (glDrawBuffer / glReadBuffer) of a single-buffered
/// OSMesa framebuffer: every accepted name reaches the one colour buffer except GL_NONE.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Buffers {
    pub draw: GLenum,
    pub read: GLenum,
}

impl Default for Buffers {
    fn default() -> Self {
        Buffers {
            draw: GL_FRONT,
            read: GL_FRONT,
        }
    }
}

/// The pixel state of a context: pack and unpack stores, transfer modes, maps, zoom.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct PixelState {
    pub pack: PixelStore,
    pub unpack: PixelStore,
    pub transfer: PixelTransfer,
    pub maps: PixelMaps,
}
