//! Polygon rasterization (GL 2.1 §3.5) by llvmpipe's rules (mesa-behaviour.md §4.2).

use crate::{Framebuffer, RasterState, Shader, Vertex};

/// Clips, culls and rasterizes one triangle given in clip coordinates.
pub fn draw_triangle(
    _fb: &mut Framebuffer,
    _st: &RasterState,
    _sh: &dyn Shader,
    _v: [&Vertex; 3],
) {
    unimplemented!("raster: draw_triangle")
}
