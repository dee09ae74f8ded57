//! Point rasterization (GL 2.1 §3.3) by llvmpipe's rules (mesa-behaviour.md §4.4).

use crate::{Framebuffer, RasterState, Shader, Vertex};

/// Clips (by centre) and rasterizes one point given in clip coordinates.
pub fn draw_point(_fb: &mut Framebuffer, _st: &RasterState, _sh: &dyn Shader, _v: &Vertex) {
    unimplemented!("raster: draw_point")
}
