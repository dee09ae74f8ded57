//! Line rasterization (GL 2.1 §3.4) by llvmpipe's rules (mesa-behaviour.md §4.4).

use crate::{Framebuffer, RasterState, Shader, Vertex};

/// Clips and rasterizes one line segment given in clip coordinates.
pub fn draw_line(_fb: &mut Framebuffer, _st: &RasterState, _sh: &dyn Shader, _v: [&Vertex; 2]) {
    unimplemented!("raster: draw_line")
}
