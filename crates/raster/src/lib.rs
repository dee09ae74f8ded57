//! fixedgl's back end: clipping (GL 2.1 §2.12), rasterization of points, lines and polygons
//! (§3.3–3.5) by llvmpipe's rules, the fragment pipeline (§3.8–4.1) and the framebuffer
//! (§4.2).
//!
//! This crate knows nothing about GL API state. The `gl` crate hands it clip-space vertices
//! with a flat array of varyings, a [`RasterState`] and a [`Shader`] (the fragment colour
//! source); the meaning of the varyings (colours, eye-space normals for per-pixel lighting,
//! …) is the shader's business. Flat shading is done by the caller: it copies the provoking
//! vertex's varyings into every vertex of the primitive before handing it over.
//!
//! The modules follow the pipeline:
//! [`state`] (what is handed over) → [`clip`] → [`setup`] (viewport, snapping, edges,
//! planes) → `rast` (a triangle's fragments: the reference path and its fast
//! specialisations, over `kernels`, written once over [`wide`] lanes) → [`fragment`] (the
//! per-fragment stages) → [`framebuffer`]; [`line`] and [`point`] rasterize the other
//! primitives; [`schedule`] spreads a window of triangles over the worker threads
//! ([`threads`]); [`convert`] holds the numeric rules every stage shares.
//!
//! Entry points used in production:
//! * [`draw_pieces`] with [`prepare_vertices`] (or a [`setup::Preparer`] per vertex): a
//!   window of queued filled triangles;
//! * [`draw_triangle_edges`]: one polygon in any polygon mode;
//! * [`draw_line`], [`draw_point`];
//! * [`Framebuffer::clear`] and its read-backs.
//!
//! The exactness target is `../shared/reference/mesa-behaviour.md` §4 (llvmpipe, Mesa
//! 22.3.6), with docs/mesa-findings.md. [`FastPaths`] (`FIXEDGL_NO_FASTPATH=1`) forces the
//! reference path.

pub mod clip;
pub mod convert;
mod entry;
pub mod fragment;
pub mod framebuffer;
pub(crate) mod kernels;
pub mod line;
pub mod pixel_rect;
pub mod point;
pub(crate) mod rast;
pub mod schedule;
pub mod setup;
pub mod state;
pub mod texture;
pub mod threads;
pub mod wide;

#[cfg(test)]
mod equivalence_tests;

pub use entry::{
    draw_line, draw_line_in, draw_pieces, draw_point, draw_point_in, draw_triangle,
    draw_triangle_edges, draw_triangle_in, prepare_vertices, Width, Widths,
};
pub use framebuffer::{ColorFormat, Framebuffer, Target};
pub use setup::{WindowPos, WindowVertex};
pub use state::*;
