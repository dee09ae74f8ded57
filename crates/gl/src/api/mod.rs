//! The GL entry points, one module per group of the GL 2.1 spec.
pub mod attrib;
pub mod enable;
pub mod fog;
pub mod lighting;
pub mod list;
pub mod matrix;
pub mod pixels;
pub mod query;
pub mod raster_state;
pub mod vertex;
