//! fixedgl's GL 1.x front end: API state, transform & lighting, primitive assembly.
//!
//! [`Context`] mirrors the GL C API one call to one method (docs/api-conventions.md); it
//! owns a [`raster::Framebuffer`] and drives the `raster` crate.
//!
//! Pipeline: API state ([`state`], [`api`]) → transform & lighting ([`tnl`]) → primitive
//! assembly ([`assembly`]) → `raster` (clipping, rasterization, fragment ops, framebuffer).

pub mod api;
pub mod arrays;
pub(crate) mod assembly;
pub mod buffer;
pub mod context;
pub mod convert;
pub mod enums;
pub mod matrix;
pub mod pixel;
pub(crate) mod raster_job;
pub mod state;
pub mod texture;
pub mod tnl;
pub mod types;

pub use api::enable::UNIMPLEMENTED_CAPS;
pub use api::lighting::{light_model_pname_count, light_pname_count, material_pname_count};
pub use api::list::SharedObjects;
pub use api::pixels::image_size;
pub use api::query::{get_pname_count, pname_count};
pub use arrays::{ArraySource, ClientMemory};
pub use context::Context;
pub use enums::*;
pub use pixel::{image_bytes, PixelStore};
pub use raster;
pub use raster::ColorFormat;
pub use types::*;
