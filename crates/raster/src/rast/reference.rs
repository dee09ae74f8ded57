//! The reference rasterizer: a set-up triangle's covered spans (§3.5.1) less those the
//! polygon stipple drops, each fragment's depth (with its polygon offset) and
//! perspective-correct varyings from its planes, its colours from the colour source, and
//! the whole fragment pipeline ([`Pipeline::run`]). Every other path must give its pixels
//! (tests/equivalence.rs).

use crate::fragment::program::BoundProgram;
use crate::fragment::texenv::MAX_TEXTURE_UNITS;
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
    if let Some(bound) = p.bind_program() {
        if bound.textures() {
            return walk_quads(t, p, &bound, s, sh, rect, masks);
        }
        // Fog alone: nothing from neighbouring pixels.
        walk(t, p, s, rect, masks, |x, y| {
            let mut v = [0.0f32; N];
            s.varyings_at(x, y, &mut v);
            let colors = sh.colors(front, &v[..nv]);
            p.shade_via(colors, || {
                bound.eval(colors, &[[0.0; 4]; MAX_TEXTURE_UNITS], &v[..nv])
            })
        });
    } else if s.flat {
        // Constant varyings: the colours are the same at every fragment.
        let flat = s.flat_values();
        let c = p.shade(sh.colors(front, &flat[..nv]));
        walk(t, p, s, rect, masks, |_, _| c);
    } else {
        walk(t, p, s, rect, masks, |x, y| {
            let mut v = [0.0f32; N];
            s.varyings_at(x, y, &mut v);
            p.shade(sh.colors(front, &v[..nv]))
        });
    }
}

/// Runs the pipeline on every covered fragment of `s` within `rect`, `shade(x, y)` giving
/// a fragment's shaded colour.
#[inline(always)]
fn walk<const N: usize>(
    t: &mut Target,
    p: &Pipeline,
    s: &TriangleSetup<N>,
    rect: (i32, i32, i32, i32),
    masks: bool,
    shade: impl Fn(i32, i32) -> [f32; 4],
) {
    s.coverage.for_each_span(rect, masks, |y, lo, hi| {
        let yd = s.row_down(y);
        let base = t.index(0, y);
        for x in lo..=hi {
            if !p.stippled(x, y) {
                continue;
            }
            let z = p.depth_fixed(s.offset_depth(plane_at(&s.zplane, x as f32, yd)));
            p.run(t, base + x as usize, z, || shade(x, y));
        }
    });
}

/// [`walk`] for a textured pipeline, 2×2 quad by 2×2 quad (quads aligned to even x and even
/// rows of gallium's y-down space, as llvmpipe shades them): each quad's varyings and texels
/// once, when one of its covered fragments first needs its colour, then every covered
/// fragment through the pipeline.
fn walk_quads<const N: usize>(
    t: &mut Target,
    p: &Pipeline,
    bound: &BoundProgram<'_>,
    s: &TriangleSetup<N>,
    sh: &dyn Shader,
    rect: (i32, i32, i32, i32),
    masks: bool,
) {
    let (front, nv, fbh) = (s.front_facing, s.nv, s.fb_height);
    let at = |x: i32, y: i32, out: &mut [f32]| s.varyings_at(x, y, out);
    let mut spans: Vec<(i32, i32, i32)> = Vec::new();
    s.coverage
        .for_each_span(rect, masks, |y, lo, hi| spans.push((y, lo, hi)));
    let quad_row = |y: i32| (fbh - 1 - y) & !1;
    let mut i = 0;
    while i < spans.len() {
        let qyd = quad_row(spans[i].0);
        let j = if spans.get(i + 1).is_some_and(|r| quad_row(r.0) == qyd) {
            i + 2
        } else {
            i + 1
        };
        let rows = &spans[i..j];
        let lo = rows.iter().map(|r| r.1).min().unwrap_or(0);
        let hi = rows.iter().map(|r| r.2).max().unwrap_or(-1);
        let mut qx = lo & !1;
        while qx <= hi {
            let quad = std::cell::OnceCell::new();
            for &(y, l, h) in rows {
                let yd = fbh - 1 - y;
                let base = t.index(0, y);
                for x in qx.max(l)..=(qx + 1).min(h) {
                    if !p.stippled(x, y) {
                        continue;
                    }
                    let lane = ((x & 1) + 2 * (yd & 1)) as usize;
                    let z = p.depth_fixed(s.offset_depth(plane_at(&s.zplane, x as f32, yd as f32)));
                    p.run(t, base + x as usize, z, || {
                        let q = quad.get_or_init(|| bound.quad((qx, qyd), fbh, &at, nv));
                        let v = &q.var[lane][..nv];
                        let colors = sh.colors(front, v);
                        p.shade_via(colors, || bound.eval(colors, &q.texels[lane], v))
                    });
                }
            }
            qx += 2;
        }
        i = j;
    }
}
