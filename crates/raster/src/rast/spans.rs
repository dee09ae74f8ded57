//! The plain state's span path: a set-up triangle's covered spans, collected
//! [`SPAN_CHUNK`] rows at a time, through the span kernel ([`crate::kernels::span`]) — the
//! reference path's pixels for the plain state.

use crate::convert::pack_rgba8;
use crate::fragment::PlainState;
use crate::framebuffer::Target;
use crate::kernels::span::draw_spans;
use crate::kernels::{Colors, DepthState, SpanPlanes, ANY_DEPTH, LEQUAL, LESS, NO_DEPTH};
use crate::setup::TriangleSetup;
use crate::state::{ColorVaryings, MAX_VARYINGS};

/// Rows collected before the kernel draws them (its broadcast coefficients are loaded once
/// per chunk rather than once per row).
const SPAN_CHUNK: usize = 64;

/// Draws `s` within `rect` in the plain state `plain`, its colours the varyings `cs`.
pub fn draw(
    t: &mut Target,
    plain: PlainState,
    s: &TriangleSetup,
    cs: ColorVaryings,
    rect: (i32, i32, i32, i32),
    masks: bool,
) {
    let flat_color;
    let rgba: &[[f32; 3]; 4];
    let colors = if s.flat {
        // The colour sum of the constant varyings, once per triangle, clamped by the
        // conversion.
        let (p, sec) = cs.colors_of(&s.flat_values(), MAX_VARYINGS);
        let c = match sec {
            Some(q) => [p[0] + q[0], p[1] + q[1], p[2] + q[2], p[3]],
            None => p,
        };
        flat_color = pack_rgba8(c);
        Colors::Flat(flat_color)
    } else {
        let p = cs.primary;
        rgba = s.vplanes[p..p + 4].try_into().expect("four colour planes");
        Colors::Persp {
            w: &s.wplane,
            rgba,
            secondary: cs
                .secondary
                .map(|k| <&[[f32; 3]; 3]>::try_from(&s.vplanes[k..k + 3]).expect("three")),
        }
    };
    let ds = super::Rasterizer::kernel_depth(plain);
    let sp = SpanPlanes::new(&s.zplane, &colors);
    let h = s.fb_height;
    let draw = match DepthState::mode(ds) {
        NO_DEPTH => draw_spans::<NO_DEPTH>,
        LESS => draw_spans::<LESS>,
        LEQUAL => draw_spans::<LEQUAL>,
        _ => draw_spans::<ANY_DEPTH>,
    };
    let mut spans = [(0, 0, 0); SPAN_CHUNK];
    let mut n = 0;
    s.coverage.for_each_span(rect, masks, |y, lo, hi| {
        spans[n] = (y, lo, hi);
        n += 1;
        if n == SPAN_CHUNK {
            draw(t, ds, &sp, h, &spans);
            n = 0;
        }
    });
    draw(t, ds, &sp, h, &spans[..n]);
}
