//! The plain-state fragment kernels, written once over eight lanes (`crate::wide`: AVX2 or
//! scalar by build): eight fragments at a time computing exactly what the reference path
//! ([`crate::fragment::Pipeline::run`]) computes for the plain state
//! ([`crate::fragment::PlainState`]) — the same fused plane evaluations, the same IEEE
//! division, the same round-half-even conversions, the same depth test — with the result
//! blended into the buffers under the pass mask instead of a branch per pixel.
//!
//! * this module: one group of fragments (depth stage, perspective colour, the masked
//!   stores of eight pixels of a row or four of two rows);
//! * [`span`]: a triangle's covered spans row by row (after a set-up);
//! * [`boxes`]: a small triangle's box of pixels in strips of eight columns, tested against
//!   its edges as it is drawn (the small path, no set-up).
//!
//! Hot loop: the `unsafe` here are raw-pointer row steps in [`boxes`], each with its bounds
//! checked once per box (`// SAFETY` at each).

pub mod boxes;
pub mod span;

use crate::convert::{pack_rgba8_x8, unorm_x8};
use crate::state::CompareFunc;
use crate::wide::{F32x8, I32x8};

/// Depth state of a group: the test function, the depth scale (2^bits − 1, bits ≤ 24)
/// and whether passing fragments write depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthState {
    pub func: CompareFunc,
    pub scale: f32,
    pub write: bool,
}

impl DepthState {
    /// The depth state of the plain state's depth test on a buffer of `bits` ≤ 24 bits.
    pub fn new(func: CompareFunc, write: bool, bits: u32) -> DepthState {
        DepthState {
            func,
            scale: crate::convert::depth_scale(bits),
            write,
        }
    }

    /// The kernels' depth mode of this state on a buffer (None: no depth buffer or test).
    #[inline]
    pub fn mode(depth: Option<DepthState>) -> u8 {
        match depth {
            None => NO_DEPTH,
            Some(DepthState {
                func: CompareFunc::Less,
                write: true,
                ..
            }) => LESS,
            Some(DepthState {
                func: CompareFunc::Lequal,
                write: true,
                ..
            }) => LEQUAL,
            Some(_) => ANY_DEPTH,
        }
    }
}

/// The depth modes the kernels are specialised on, chosen once per box or triangle: no depth
/// test, GL_LESS or GL_LEQUAL with depth writes (the common states, their test folded into
/// the loops), any other.
pub const NO_DEPTH: u8 = 0;
pub const LESS: u8 = 1;
pub const LEQUAL: u8 = 2;
pub const ANY_DEPTH: u8 = 3;

/// The depth test and write of one group for depth mode `MODE` with state `ds`: `z()` the
/// lanes' window depths, `live` the covered lanes, `stored` the depth values there (None: no
/// depth test). None when no lane passes; else the passing lanes and, with depth writes, the
/// depth values to store.
#[inline(always)]
pub fn depth_stage<const MODE: u8>(
    live: I32x8,
    stored: Option<I32x8>,
    ds: DepthState,
    z: impl FnOnce() -> F32x8,
) -> Option<(I32x8, Option<I32x8>)> {
    let d = match stored {
        Some(d) if MODE != NO_DEPTH => d,
        _ => return (!live.is_zero()).then_some((live, None)),
    };
    let z = unorm_x8(z(), ds.scale);
    let pass = match MODE {
        LESS => CompareFunc::Less.test_x8(z, d),
        LEQUAL => CompareFunc::Lequal.test_x8(z, d),
        _ => ds.func.test_x8(z, d),
    };
    let live = live & pass;
    if live.is_zero() {
        return None;
    }
    let write = MODE == LESS || MODE == LEQUAL || ds.write;
    Some((live, write.then(|| I32x8::select(live, z, d))))
}

/// A triangle's colour planes as a group's kernel reads them: a packed RGBA8 colour (flat
/// shading), or the planes of 1/w and of RGBA·(1/w), plus optionally a secondary RGB·(1/w)
/// added to the primary (the colour sum).
#[derive(Clone, Copy, Debug)]
pub enum Colors<'a> {
    Flat(u32),
    Persp {
        w: &'a [f32; 3],
        rgba: &'a [[f32; 3]; 4],
        secondary: Option<&'a [[f32; 3]; 3]>,
    },
}

/// A plane's coefficients (a0, da/dx, da/dy) in all lanes.
type Broadcast = [F32x8; 3];

#[inline(always)]
fn broadcast(p: &[f32; 3]) -> Broadcast {
    crate::wide::map3(*p, F32x8::splat)
}

/// `fma(da/dy, y, fma(da/dx, x, a0))` per lane: [`crate::setup::plane::plane_at`].
#[inline(always)]
fn plane_v(p: &Broadcast, xf: F32x8, yf: F32x8) -> F32x8 {
    p[2].mul_add(yf, p[1].mul_add(xf, p[0]))
}

/// A triangle's depth and colour planes broadcast once, for the kernels of [`span`].
pub struct SpanPlanes {
    z: Broadcast,
    /// The triangle's polygon offset, added to each depth.
    zoffset: F32x8,
    color: SpanColor,
}

// A temporary on the stack per triangle: boxing the large variant would cost an allocation.
#[allow(clippy::large_enum_variant)]
enum SpanColor {
    Flat(I32x8),
    Persp {
        w: Broadcast,
        rgba: [Broadcast; 4],
        secondary: Option<[Broadcast; 3]>,
    },
}

impl SpanPlanes {
    #[inline(always)]
    pub fn new(zplane: &[f32; 3], zoffset: f32, colors: &Colors<'_>) -> SpanPlanes {
        SpanPlanes {
            z: broadcast(zplane),
            zoffset: F32x8::splat(zoffset),
            color: match colors {
                Colors::Flat(v) => SpanColor::Flat(I32x8::splat(*v as i32)),
                Colors::Persp { w, rgba, secondary } => SpanColor::Persp {
                    w: broadcast(w),
                    rgba: crate::wide::map4(**rgba, |p| broadcast(&p)),
                    secondary: secondary.map(|s| crate::wide::map3(*s, |p| broadcast(&p))),
                },
            },
        }
    }

    /// The fragment work of one group: lanes at pixel columns `xf` of y-down rows `yf`,
    /// `live` the covered lanes, `stored` the depth values there (None: no depth test) with
    /// the depth state.
    /// None when no lane passes; else the passing lanes, the depth values to store and the
    /// packed colours.
    #[inline(always)]
    pub fn shade<const MODE: u8>(
        &self,
        xf: F32x8,
        yf: F32x8,
        live: I32x8,
        (stored, ds): (Option<I32x8>, DepthState),
    ) -> Option<(I32x8, Option<I32x8>, I32x8)> {
        let z = || plane_v(&self.z, xf, yf) + self.zoffset;
        let (live, new_depth) = depth_stage::<MODE>(live, stored, ds, z)?;
        let px = match &self.color {
            SpanColor::Flat(v) => *v,
            SpanColor::Persp { w, rgba, secondary } => {
                let oow = F32x8::splat(1.0) / plane_v(w, xf, yf);
                let ch = |p: &Broadcast| plane_v(p, xf, yf) * oow;
                let (mut r, mut g, mut b) = (ch(&rgba[0]), ch(&rgba[1]), ch(&rgba[2]));
                let a = ch(&rgba[3]);
                if let Some(s) = secondary {
                    r = r + ch(&s[0]);
                    g = g + ch(&s[1]);
                    b = b + ch(&s[2]);
                }
                pack_rgba8_x8(r, g, b, a)
            }
        };
        Some((live, new_depth, px))
    }
}

/// The result of a group's fragment work ([`SpanPlanes::shade`]): passing lanes, depth
/// values to store, packed colours.
type GroupResult = Option<(I32x8, Option<I32x8>, I32x8)>;

/// Eight pixels of a row (`c`, `depth`) with the fragment work given as `shade(stored
/// depth)`: depth and colour stored where it passed.
#[inline(always)]
pub fn masked_group(
    c: &mut [[u8; 4]; 8],
    depth: Option<&mut [u32; 8]>,
    shade: impl FnOnce(Option<I32x8>) -> GroupResult,
) {
    let stored = depth.as_deref().map(I32x8::load_u32);
    let Some((live, nd, px)) = shade(stored) else {
        return;
    };
    if let (Some(d), Some(nd)) = (depth, nd) {
        nd.store_u32(d);
    }
    let old = I32x8::load_pixels(c);
    I32x8::select(live, px, old).store_pixels(c);
}

/// Four pixels of two consecutive rows (lanes 0–3: `c[0]`/`depth[0]`; lanes 4–7: the row
/// below in GL terms) with the fragment work given as `shade(stored depth)`.
#[inline(always)]
pub fn masked_pair(
    c: [&mut [[u8; 4]; 4]; 2],
    depth: Option<[&mut [u32; 4]; 2]>,
    shade: impl FnOnce(Option<I32x8>) -> GroupResult,
) {
    let stored = depth
        .as_ref()
        .map(|[d0, d1]| I32x8::load_halves_u32(d0, d1));
    let Some((live, nd, px)) = shade(stored) else {
        return;
    };
    if let (Some([d0, d1]), Some(nd)) = (depth, nd) {
        nd.store_halves_u32(d0, d1);
    }
    let [c0, c1] = c;
    let old = I32x8::load_halves_pixels(c0, c1);
    I32x8::select(live, px, old).store_halves_pixels(c0, c1);
}

/// Lanes whose x (`xi`) lies in `lo..=hi` (per lane).
#[inline(always)]
pub fn in_range(xi: I32x8, lo: I32x8, hi: I32x8) -> I32x8 {
    let one = I32x8::splat(1);
    xi.gt(lo - one) & (hi + one).gt(xi)
}
