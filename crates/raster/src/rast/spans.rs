//! The plain state's span paths — the reference path's pixels for the plain state: a set-up
//! triangle's covered spans, collected [`SPAN_CHUNK`] rows at a time, through the span kernel
//! ([`crate::kernels::span`]) when the colours are varyings ([`draw`]); with the depth test
//! eight fragments at a time and each passing fragment shaded by the colour source when they
//! are not (per-pixel lighting: [`draw_shaded`]).

use crate::convert::pack_rgba8;
use crate::fragment::{Pipeline, PlainState};
use crate::framebuffer::{ColorRows, Target};
use crate::kernels::span::draw_spans;
use crate::kernels::{Colors, DepthState, SpanPlanes, ANY_DEPTH, LEQUAL, LESS, NO_DEPTH};
use crate::setup::TriangleSetup;
use crate::state::{ColorVaryings, Shader};
use crate::wide::{F32x8, I32x8};

/// Rows collected before the kernel draws them (its broadcast coefficients are loaded once
/// per chunk rather than once per row).
const SPAN_CHUNK: usize = 64;

/// Draws `s` within `rect` in the plain state `plain`, its colours the varyings `cs`.
pub fn draw<const N: usize>(
    t: &mut Target,
    plain: PlainState,
    s: &TriangleSetup<N>,
    cs: ColorVaryings,
    rect: (i32, i32, i32, i32),
    masks: bool,
) {
    let flat_color;
    let rgba: &[[f32; 3]; 4];
    let colors = if s.flat {
        // The colour sum of the constant varyings, once per triangle, clamped by the
        // conversion.
        let (p, sec) = cs.colors_of(&s.flat_values(), N);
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
    let sp = SpanPlanes::new(&s.zplane, s.zoffset, &colors);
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

/// Draws `s` within `rect` in the plain state `plain` (its pipeline `p`) with colours from
/// `sh`: each span in groups of eight on the row's grid of eight, the depths computed and
/// tested for the group at once ([`crate::kernels::depth_stage`]), then the colours of the
/// passing fragments, one by one ([`Pipeline::shade`] of [`Shader::colors`] at the
/// perspective-correct varyings), converted and stored under the pass mask.
pub fn draw_shaded<const N: usize>(
    t: &mut Target,
    p: &Pipeline,
    plain: PlainState,
    s: &TriangleSetup<N>,
    sh: &dyn Shader,
    rect: (i32, i32, i32, i32),
) {
    let ds = super::Rasterizer::kernel_depth(plain);
    match DepthState::mode(ds) {
        NO_DEPTH => shaded_spans::<NO_DEPTH, N>(t, p, ds, s, sh, rect),
        LESS => shaded_spans::<LESS, N>(t, p, ds, s, sh, rect),
        LEQUAL => shaded_spans::<LEQUAL, N>(t, p, ds, s, sh, rect),
        _ => shaded_spans::<ANY_DEPTH, N>(t, p, ds, s, sh, rect),
    }
}

/// [`draw_shaded`] for depth mode `MODE`.
#[inline(never)]
fn shaded_spans<const MODE: u8, const N: usize>(
    t: &mut Target,
    p: &Pipeline,
    ds: Option<DepthState>,
    s: &TriangleSetup<N>,
    sh: &dyn Shader,
    rect: (i32, i32, i32, i32),
) {
    let (stride, row0) = (t.stride, t.row0);
    let ColorRows::Rgba8(color) = &mut t.color else {
        return;
    };
    let mut depth = t.depth.as_deref_mut().filter(|_| ds.is_some());
    let ds = ds.unwrap_or(DepthState::new(crate::CompareFunc::Always, false, 0));
    let zplane = s.zplane.map(F32x8::splat);
    let zoffset = F32x8::splat(s.zoffset);
    let (front, nv) = (s.front_facing, s.nv);
    let flat = s.flat.then(|| sh.colors(front, &s.flat_values()[..nv]));
    s.coverage.for_each_span(rect, false, |y, lo, hi| {
        let base = (y as usize - row0) * stride;
        let yd = s.row_down(y);
        let yf = F32x8::splat(yd);
        let mut x = lo & !7;
        while x <= hi {
            let xi = I32x8::splat(x) + I32x8::lanes();
            let live = crate::kernels::in_range(xi, I32x8::splat(lo), I32x8::splat(hi));
            let xf = F32x8::from_i32(xi);
            let at = base + x as usize;
            let stored = depth
                .as_deref()
                .map(|d| I32x8::load_u32(d[at..at + 8].try_into().expect("group")));
            let z = || zplane[2].mul_add(yf, zplane[1].mul_add(xf, zplane[0])) + zoffset;
            let Some((live, nd)) = crate::kernels::depth_stage::<MODE>(live, stored, ds, z) else {
                x += 8;
                continue;
            };
            if let (Some(d), Some(nd)) = (depth.as_deref_mut(), nd) {
                nd.store_u32((&mut d[at..at + 8]).try_into().expect("group"));
            }
            let c: &mut [[u8; 4]; 8] = (&mut color[at..at + 8]).try_into().expect("group");
            let m = live.movemask();
            for (l, px) in c.iter_mut().enumerate() {
                if m >> l & 1 != 0 {
                    let colors = flat.unwrap_or_else(|| {
                        let mut v = [0.0f32; N];
                        s.varyings_at(x + l as i32, y, &mut v);
                        sh.colors(front, &v[..nv])
                    });
                    *px = pack_rgba8(p.shade(colors)).to_le_bytes();
                }
            }
            x += 8;
        }
    });
}
