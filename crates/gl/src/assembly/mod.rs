//! Primitive assembly (GL 2.1 §2.6): between the vertex stage and the back end.
//!
//! * [`decompose`]: the ten primitive types as points, lines and triangles (§2.6.1), with
//!   the provoking vertex and llvmpipe's splits;
//! * [`raster_state`]: the GL state the back end reads, translated once per draw;
//! * [`draw`]: a batch of vertices drawn as one mode — filled triangles queued, the rest
//!   drawn at once;
//! * [`queue`]: the raster queue of filled triangles shared by consecutive draws, lit (when
//!   deferred) and rasterized on the worker threads.

pub(crate) mod decompose;
pub(crate) mod draw;
pub(crate) mod queue;
pub(crate) mod raster_state;

pub(crate) use decompose::{
    takes_edge_flags, valid_mode, DrawPath, DrawVertices, Primitive, Verts,
};
pub(crate) use queue::{LitChunk, RasterQueue, RawIndex};
