//! The GL entry points, one module per group of the GL 2.1 spec.
pub mod accum;
pub mod attrib;
pub mod bitmap;
pub mod clip_plane;
pub mod draw_pixels;
pub mod enable;
pub mod lighting;
pub mod list;
pub mod matrix;
pub mod pixel_state;
pub mod pixels;
pub mod query;
pub mod query_state;
pub mod raster_pos;
pub mod raster_state;
pub mod select;
pub mod vertex;
