//! The reference rasterizer: a set-up triangle's covered spans (§3.5.1) less those the
//! polygon stipple drops, each fragment's depth (with its polygon offset) and
//! perspective-correct varyings from its planes, its colours from the colour source, and
//! the whole fragment pipeline ([`Pipeline::run`]). Every other path must give its pixels
//! (tests/equivalence.rs).

use crate::fragment::Pipeline;
use crate::framebuffer::Target;
use crate::setup::plane::plane_at;
use crate::setup::TriangleSetup;
use crate::state::Shader;

/// Rasterizes `s` within `rect` (x0, y0, x1, y1; exclusive upper bounds, inside the draw
/// region and the band's rows) with pipeline `p` and colour source `sh`; `masks`: narrow
/// regions' coverage as lane masks ([`crate::FastPaths::MASKS`], the same spans).
pub fn draw<const N: usize>(
    t: &mut Target,
    p: &Pipeline,
    s: &TriangleSetup<N>,
    sh: &dyn Shader,
    rect: (i32, i32, i32, i32),
    masks: bool,
) {
    let (front, nv) = (s.front_facing, s.nv);
    if s.flat {
        // Constant varyings: the colours are the same at every fragment.
        let flat = s.flat_values();
        let colors = sh.colors(front, &flat[..nv]);
        walk(t, p, s, rect, masks, |_, _| colors);
    } else {
        walk(t, p, s, rect, masks, |x, y| {
            let mut v = [0.0f32; N];
            s.varyings_at(x, y, &mut v);
            sh.colors(front, &v[..nv])
        });
    }
}

/// Runs the pipeline on every covered fragment of `s` within `rect`, `colors(x, y)` giving
/// a fragment's colours.
#[inline(always)]
fn walk<const N: usize>(
    t: &mut Target,
    p: &Pipeline,
    s: &TriangleSetup<N>,
    rect: (i32, i32, i32, i32),
    masks: bool,
    colors: impl Fn(i32, i32) -> ([f32; 4], Option<[f32; 3]>),
) {
    s.coverage.for_each_span(rect, masks, |y, lo, hi| {
        let yd = s.row_down(y);
        let base = t.index(0, y);
        for x in lo..=hi {
            if !p.stippled(x, y) {
                continue;
            }
            let z = p.depth_fixed(s.offset_depth(plane_at(&s.zplane, x as f32, yd)));
            p.run(t, base + x as usize, z, || colors(x, y));
        }
    });
}
