//! The back end's entry points, for the vertex widths it is built for ([`Widths`]: vertices
//! of [`MAX_VARYINGS`] and of [`WIDE_VARYINGS`] varyings).
//!
//! They are generic in the caller's view but compiled in this crate: a generic function is
//! compiled in the crate that calls it, where this crate's non-inline helpers could not be
//! inlined, so each entry point goes through [`Width`], implemented here for each width.

use crate::framebuffer::Framebuffer;
use crate::schedule::Window;
use crate::setup::PreparedVertex;
use crate::state::{DrawPipelineState, RasterState, Shader, Vertex, MAX_VARYINGS, WIDE_VARYINGS};

/// The entry points at one vertex width `N` (implemented by [`Widths`] for the widths the
/// crate is built for).
pub trait Width<const N: usize> {
    fn draw_pieces(fb: &mut Framebuffer, st: &RasterState, sh: &dyn Shader, w: Window<'_, N>);
    fn prepare_vertices(
        st: &RasterState,
        fb_height: usize,
        verts: &[Vertex<N>],
        out: &mut Vec<PreparedVertex>,
    );
    fn draw_triangle_edges(
        fb: &mut Framebuffer,
        st: &RasterState,
        sh: &dyn Shader,
        v: [&Vertex<N>; 3],
        edges: [bool; 3],
        ps: &mut DrawPipelineState,
        reset: bool,
    );
    fn draw_line(
        fb: &mut Framebuffer,
        st: &RasterState,
        sh: &dyn Shader,
        v: [&Vertex<N>; 2],
        ps: &mut DrawPipelineState,
        reset: bool,
    );
    fn draw_point(
        fb: &mut Framebuffer,
        st: &RasterState,
        sh: &dyn Shader,
        v: &Vertex<N>,
        ps: &mut DrawPipelineState,
    );
}

/// The vertex widths the back end is compiled for.
pub struct Widths;

macro_rules! width {
    ($n:expr) => {
        impl Width<{ $n }> for Widths {
            fn draw_pieces(
                fb: &mut Framebuffer,
                st: &RasterState,
                sh: &dyn Shader,
                w: Window<'_, { $n }>,
            ) {
                crate::schedule::pieces(fb, st, sh, w)
            }
            fn prepare_vertices(
                st: &RasterState,
                fb_height: usize,
                verts: &[Vertex<{ $n }>],
                out: &mut Vec<PreparedVertex>,
            ) {
                crate::schedule::prepare(st, fb_height, verts, out)
            }
            fn draw_triangle_edges(
                fb: &mut Framebuffer,
                st: &RasterState,
                sh: &dyn Shader,
                v: [&Vertex<{ $n }>; 3],
                edges: [bool; 3],
                ps: &mut DrawPipelineState,
                reset: bool,
            ) {
                crate::rast::polygon::triangle_edges(fb, st, sh, v, edges, ps, reset)
            }
            fn draw_line(
                fb: &mut Framebuffer,
                st: &RasterState,
                sh: &dyn Shader,
                v: [&Vertex<{ $n }>; 2],
                ps: &mut DrawPipelineState,
                reset: bool,
            ) {
                crate::line::line(fb, st, sh, v, ps, reset)
            }
            fn draw_point(
                fb: &mut Framebuffer,
                st: &RasterState,
                sh: &dyn Shader,
                v: &Vertex<{ $n }>,
                ps: &mut DrawPipelineState,
            ) {
                crate::point::point(fb, st, sh, v, ps)
            }
        }
    };
}
width!(MAX_VARYINGS);
width!(WIDE_VARYINGS);

/// Draws a window of queued filled triangles (`w`, its vertices prepared by
/// [`prepare_vertices`] or a [`crate::setup::Preparer`]) on the worker threads, in order.
pub fn draw_pieces<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    w: Window<'_, N>,
) where
    Widths: Width<N>,
{
    <Widths as Width<N>>::draw_pieces(fb, st, sh, w)
}

/// Appends the prepared form of each of `verts` to `out` (on the worker threads when there
/// are many).
pub fn prepare_vertices<const N: usize>(
    st: &RasterState,
    fb_height: usize,
    verts: &[Vertex<N>],
    out: &mut Vec<PreparedVertex>,
) where
    Widths: Width<N>,
{
    <Widths as Width<N>>::prepare_vertices(st, fb_height, verts, out)
}

/// One filled triangle, clipped, culled and drawn in its facing's polygon mode (a draw of
/// its own).
pub fn draw_triangle<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    v: [&Vertex<N>; 3],
) where
    Widths: Width<N>,
{
    draw_triangle_edges(fb, st, sh, v, [true; 3])
}

/// [`draw_triangle`] with edge flags for glPolygonMode GL_LINE/GL_POINT (`edges[i]`: the
/// edge from v[i] to v[i+1 mod 3] is a boundary edge).
pub fn draw_triangle_edges<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    v: [&Vertex<N>; 3],
    edges: [bool; 3],
) where
    Widths: Width<N>,
{
    let mut ps = DrawPipelineState::default();
    draw_triangle_in(fb, st, sh, v, edges, &mut ps, true)
}

/// [`draw_triangle_edges`] as one primitive of a draw whose pipeline state is `ps`; `reset`:
/// the primitive restarts the line stipple (see [`DrawPipelineState`]).
pub fn draw_triangle_in<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    v: [&Vertex<N>; 3],
    edges: [bool; 3],
    ps: &mut DrawPipelineState,
    reset: bool,
) where
    Widths: Width<N>,
{
    <Widths as Width<N>>::draw_triangle_edges(fb, st, sh, v, edges, ps, reset)
}

/// One line segment, clipped (a draw of its own).
pub fn draw_line<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    v: [&Vertex<N>; 2],
) where
    Widths: Width<N>,
{
    draw_line_in(fb, st, sh, v, &mut DrawPipelineState::default(), true)
}

/// [`draw_line`] as one segment of a draw whose pipeline state is `ps`; `reset`: the segment
/// restarts the line stipple.
pub fn draw_line_in<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    v: [&Vertex<N>; 2],
    ps: &mut DrawPipelineState,
    reset: bool,
) where
    Widths: Width<N>,
{
    <Widths as Width<N>>::draw_line(fb, st, sh, v, ps, reset)
}

/// One point, dropped when its centre is clipped.
pub fn draw_point<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    v: &Vertex<N>,
) where
    Widths: Width<N>,
{
    draw_point_in(fb, st, sh, v, &mut DrawPipelineState::default())
}

/// [`draw_point`] as one point of a draw whose pipeline state is `ps`.
pub fn draw_point_in<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    v: &Vertex<N>,
    ps: &mut DrawPipelineState,
) where
    Widths: Width<N>,
{
    <Widths as Width<N>>::draw_point(fb, st, sh, v, ps)
}
