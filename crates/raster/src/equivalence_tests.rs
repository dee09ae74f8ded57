//! Every fast path against the reference path, on random triangles, sizes and states:
//! coverage identical, colour and depth bit-identical. Each scene is drawn with
//! [`FastPaths::NONE`] on one thread (the reference), then with each fast path alone and all
//! of them, on one to three threads, in both scheduling layouts (band-major windows and runs
//! of rows), from queued triangles and from index triples.

use crate::framebuffer::ClearRequest;
use crate::prepare_vertices;
use crate::schedule::pieces_on;
use crate::schedule::{IndexedTriangle, Pieces, Window};
use crate::state::*;
use crate::{draw_triangle, ColorFormat, Framebuffer};
use std::sync::atomic::Ordering::Relaxed;

/// The fast-path configurations compared with the reference: each alone (the batch test and
/// the early depth test need the small path), and all of them.
const CONFIGS: [FastPaths; 6] = [
    FastPaths::SPANS,
    FastPaths::SMALL,
    FastPaths::SMALL.with(FastPaths::BATCH),
    FastPaths::SMALL.with(FastPaths::EARLY_DEPTH),
    FastPaths::MASKS,
    FastPaths::ALL,
];

/// xorshift32: the tests' reproducible random numbers, uniform in [0, 1) in steps of 10⁻⁵.
fn unit_random(mut seed: u32) -> impl FnMut() -> f32 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 17;
        seed ^= seed << 5;
        (seed % 100_000) as f32 / 100_000.0
    }
}

/// A colour source reading its colours from varyings: the primary RGBA at 0 (front) or 3
/// (back), and with `secondary` an RGB at 7 added; announced as varyings (the plain kernels
/// may draw) or not (`announce` false: always through `colors`). A primary red of exactly
/// 123 panics (for the panic test).
struct Varyings {
    secondary: bool,
    announce: bool,
}

impl Shader for Varyings {
    fn colors(&self, front: bool, v: &[f32]) -> ([f32; 4], Option<[f32; 3]>) {
        let p = if front { 0 } else { 3 };
        assert!(v[p] != 123.0, "the test's planted panic");
        (
            [v[p], v[p + 1], v[p + 2], v[p + 3]],
            self.secondary.then(|| [v[7], v[8], v[9]]),
        )
    }
    fn color_varyings(&self, front: bool) -> Option<ColorVaryings> {
        self.announce.then_some(ColorVaryings {
            primary: if front { 0 } else { 3 },
            secondary: self.secondary.then_some(7),
        })
    }
}

const PRIMARY: Varyings = Varyings {
    secondary: false,
    announce: true,
};

/// A `fw` × `fh` framebuffer with `bits` of depth cleared to `depth` and colour cleared to a
/// grey, with an 8-bit stencil buffer cleared to 3.
fn cleared(fw: usize, fh: usize, bits: u32, depth: f64) -> Framebuffer {
    let mut fb = Framebuffer::new(fw, fh, ColorFormat::Rgba8, bits, 8);
    fb.clear(
        &ClearRequest {
            color: Some([0.2, 0.3, 0.4, 0.5]),
            depth: Some(depth),
            stencil: Some(3),
        },
        None,
        [true; 4],
    );
    fb
}

/// The state of a `fw` × `fh` viewport, 10 varyings, the reference path.
fn state(fw: usize, fh: usize) -> RasterState {
    RasterState {
        viewport: Rect {
            x: 0,
            y: 0,
            width: fw as i32,
            height: fh as i32,
        },
        num_varyings: 10,
        fast: FastPaths::NONE,
        ..RasterState::default()
    }
}

/// Triangle i of `n` as vertices 3i, 3i + 1, 3i + 2, provoking vertex 3i + 2.
fn consecutive(n: usize) -> Vec<IndexedTriangle> {
    (0..n as u32)
        .map(|i| ([3 * i, 3 * i + 1, 3 * i + 2], 3 * i + 2))
        .collect()
}

/// `verts` (consecutive triples; flat shading reads the last vertex's varyings) drawn as one
/// window, as queued triangles or as index triples, on `threads` threads with `fast`.
fn render<const N: usize>(
    st: &RasterState,
    sh: &dyn Shader,
    verts: &[Vertex<N>],
    fresh: &dyn Fn() -> Framebuffer,
    (fast, threads, triples): (FastPaths, usize, bool),
) -> Framebuffer
where
    crate::Widths: crate::Width<N>,
{
    let mut fb = fresh();
    let st = RasterState { fast, ..st.clone() };
    let mut prepared = Vec::new();
    prepare_vertices(&st, fb.height, verts, &mut prepared);
    let n = verts.len() / 3;
    let pieces = consecutive(n);
    // Index triples stored 5 too high with a base that wraps them back, and a partial
    // triple at the end (not drawn).
    let elements: Vec<u32> = (0..3 * n as u32 + 2).map(|k| k + 5).collect();
    let pieces = if triples {
        Pieces::Triples {
            elements: &elements,
            base: 5u32.wrapping_neg(),
            pv: 2,
        }
    } else {
        Pieces::Indexed(&pieces)
    };
    let w = Window {
        verts,
        prepared: &prepared,
        pieces,
    };
    pieces_on(&mut fb, &st, sh, w, threads);
    fb
}

/// Checks that every configuration draws `verts` as the reference path does, and that the
/// reference path drawing triangle by triangle (no queue, no threads) does too.
fn check(
    what: &str,
    st: &RasterState,
    sh: &dyn Shader,
    verts: &[Vertex],
    fresh: &dyn Fn() -> Framebuffer,
) {
    let reference = render(st, sh, verts, fresh, (FastPaths::NONE, 1, false));
    let same = |fb: &Framebuffer, how: &str| {
        assert!(fb.color == reference.color, "{what}: colour differs, {how}");
        assert!(fb.depth == reference.depth, "{what}: depth differs, {how}");
        assert!(
            fb.stencil == reference.stencil,
            "{what}: stencil differs, {how}"
        );
    };
    let mut alone = fresh();
    let st_ref = RasterState {
        fast: FastPaths::NONE,
        ..st.clone()
    };
    for v in verts.chunks(3) {
        draw_triangle(&mut alone, &st_ref, sh, [&v[0], &v[1], &v[2]]);
    }
    same(&alone, "triangle by triangle");
    for fast in CONFIGS {
        for threads in [1, 2, 3] {
            let fb = render(st, sh, verts, fresh, (fast, threads, false));
            same(&fb, &format!("{fast:?}, {threads} threads"));
        }
    }
    let fb = render(st, sh, verts, fresh, (FastPaths::ALL, 2, true));
    same(&fb, "index triples");
    // The same vertices with WIDE_VARYINGS slots (those past MAX_VARYINGS hold a value that
    // must never be read) draw the same on every path.
    let wide: Vec<WideVertex> = verts
        .iter()
        .map(|v| {
            let mut w = WideVertex {
                clip: v.clip,
                var: [123.0; WIDE_VARYINGS],
            };
            w.var[..MAX_VARYINGS].copy_from_slice(&v.var);
            w
        })
        .collect();
    for fast in [FastPaths::NONE, FastPaths::ALL] {
        let fb = render(st, sh, &wide, fresh, (fast, 2, false));
        same(&fb, &format!("wide vertices, {fast:?}"));
    }
}

/// The vertices of `tris`, then again with the colours inverted (depth ties everywhere); for
/// flat shading the provoking (last) vertex's varyings copied into each vertex, as callers do.
fn twice(tris: &[[Vertex; 3]], flat: bool) -> Vec<Vertex> {
    tris.iter()
        .chain(tris)
        .enumerate()
        .flat_map(|(i, v)| {
            let mut v = *v;
            if i >= tris.len() {
                for x in v.iter_mut() {
                    x.var.iter_mut().for_each(|a| *a = 1.0 - *a);
                }
            }
            if flat {
                let pv = v[2].var;
                v.iter_mut().for_each(|x| x.var = pv);
            }
            v
        })
        .collect()
}

/// Random varyings in [−0.2, 1.2).
fn varyings(rnd: &mut dyn FnMut() -> f32) -> [f32; MAX_VARYINGS] {
    let mut var = [0.0; MAX_VARYINGS];
    for a in var.iter_mut().take(10) {
        *a = rnd() * 1.4 - 0.2;
    }
    var
}

/// Triangles of many sizes (under a pixel to 58 pixels across, some beyond the edges: clipped
/// or scissored), with vertices on pixel centres (edges through centres: the tie rule
/// decides) and larger ones with vertices on centres (strips whose edges reach 0 exactly at
/// centres in their first and last rows), for a `fw` × `fh` framebuffer.
fn small_scene(fw: usize, fh: usize, seed: u32) -> Vec<[Vertex; 3]> {
    let mut rnd = unit_random(seed);
    let sizes = [0.6, 1.5, 3.0, 4.5, 7.5, 9.0, 14.0, 40.0, 22.0, 58.0];
    let mut tris: Vec<[Vertex; 3]> = (0..600)
        .map(|t| {
            let px = sizes[t % sizes.len()];
            let (sx, sy) = match t % 3 {
                0 => (px, px),
                1 => (px * 0.5, px * 2.0),
                _ => (px * 2.0, px * 0.4),
            };
            let (cx, cy) = (rnd() * 2.3 - 1.15, rnd() * 2.3 - 1.15);
            std::array::from_fn(|_| {
                let w = 0.5 + 2.0 * rnd();
                let var = varyings(&mut rnd);
                let x = cx + (rnd() - 0.5) * 2.0 * sx / fw as f32;
                let y = cy + (rnd() - 0.5) * 2.0 * sy / fh as f32;
                Vertex {
                    clip: [x * w, y * w, (rnd() * 1.8 - 0.9) * w, w],
                    var,
                }
            })
        })
        .collect();
    let on_centre = |px: i32, py: i32, rnd: &mut dyn FnMut() -> f32| {
        let var = varyings(rnd);
        let wx = (px as f32 + 0.5) / fw as f32 * 2.0 - 1.0;
        let wy = (py as f32 + 0.5) / fh as f32 * 2.0 - 1.0;
        Vertex {
            clip: [wx, wy, rnd() * 1.8 - 0.9, 1.0],
            var,
        }
    };
    for (k, (gx, gy)) in (0..8).flat_map(|a| (0..6).map(move |b| (a, b))).enumerate() {
        let step = 1 + (k % 2) as i32;
        let mut corner =
            |dx: i32, dy: i32| on_centre(3 + gx * 2 + dx * step, 2 + gy * 2 + dy * step, &mut rnd);
        let (a, b, c, d) = (corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1));
        let pair = if k % 4 < 2 {
            [[a, b, c], [a, c, d]]
        } else {
            [[a, b, d], [b, c, d]]
        };
        for [p, q, r] in pair {
            tris.push(if k % 8 < 4 { [p, q, r] } else { [p, r, q] });
        }
    }
    for k in 0..120usize {
        let o: [i32; 4] = std::array::from_fn(|_| (rnd() * 49.0) as i32 - 24);
        let (x0, y0) = ((k * 7) as i32 % fw as i32, (k * 11) as i32 % fh as i32);
        tris.push([
            on_centre(x0, y0, &mut rnd),
            on_centre(x0 + o[0], y0 + o[1], &mut rnd),
            on_centre(x0 + o[2], y0 + o[3], &mut rnd),
        ]);
    }
    tris
}

#[test]
fn small_triangles_in_plain_states() {
    // The small path (boxes, pixels, the batch test) and the span kernel against the
    // reference, on framebuffers narrower than a lane group, odd-sized and large.
    let states = [
        (true, CompareFunc::Less, None, true, None),
        (true, CompareFunc::Lequal, Some(CullFace::Back), false, None),
        (true, CompareFunc::Greater, None, true, Some((3, 2, 60, 30))),
        (true, CompareFunc::Always, Some(CullFace::Front), true, None),
        (false, CompareFunc::Less, None, false, Some((1, 5, 7, 33))),
    ];
    for (fw, fh, bits) in [(83usize, 61usize, 24), (5, 40, 16), (150, 140, 24)] {
        let tris = small_scene(fw, fh, 0x5851_f42d ^ fw as u32);
        for (k, &(depth_test, func, cull, front_ccw, scissor)) in states.iter().enumerate() {
            for flat in [false, true] {
                let st = RasterState {
                    depth_test,
                    depth_func: func,
                    depth_mask: k != 3,
                    cull,
                    front_ccw,
                    scissor: scissor.map(|(x, y, width, height)| Rect {
                        x,
                        y,
                        width,
                        height,
                    }),
                    flat_shading: flat,
                    ..state(fw, fh)
                };
                let verts = twice(&tris, flat);
                let depth = if func == CompareFunc::Greater {
                    0.0
                } else {
                    1.0
                };
                let what = format!(
                    "{fw}×{fh} {func:?} {depth_test} {cull:?} {front_ccw} {scissor:?} flat {flat}"
                );
                check(&what, &st, &PRIMARY, &verts, &|| {
                    cleared(fw, fh, bits, depth)
                });
                // A band-major window (under 1024 triangles).
                check(
                    &format!("{what}, band-major"),
                    &st,
                    &PRIMARY,
                    &verts[..3 * 500],
                    &|| cleared(fw, fh, bits, depth),
                );
            }
        }
    }
}

#[test]
fn spans_in_every_depth_mode() {
    // Large triangles, narrow ones (a few pixels wide: the span kernel's row pairs) and
    // tiny ones, with every depth function, with and without a secondary colour, announced
    // as varyings or not, flat and smooth.
    let mut rnd = unit_random(0x3c6e_f372);
    let tris: Vec<[Vertex; 3]> = (0..700)
        .map(|t| {
            let (cx, cy) = (rnd() * 2.2 - 1.1, rnd() * 2.2 - 1.1);
            let (size, tall) = [(1.2, 1.0), (0.06, 4.0), (0.05, 1.0)][t % 3];
            std::array::from_fn(|_| {
                let w = 0.5 + 2.0 * rnd();
                let var = varyings(&mut rnd);
                let (x, y) = if size > 1.0 {
                    (rnd() * 2.4 - 1.2, rnd() * 2.4 - 1.2)
                } else {
                    (cx + (rnd() - 0.5) * size, cy + (rnd() - 0.5) * size * tall)
                };
                Vertex {
                    clip: [x * w, y * w, (rnd() * 2.0 - 1.0) * w, w],
                    var,
                }
            })
        })
        .collect();
    use CompareFunc::*;
    for (depth_test, func) in [
        (true, Less),
        (true, Lequal),
        (true, Greater),
        (true, Gequal),
        (true, Equal),
        (true, Notequal),
        (true, Always),
        (true, Never),
        (false, Less),
    ] {
        for (secondary, announce, flat) in [
            (false, true, false),
            (true, true, false),
            (true, false, false),
            (true, true, true),
            (false, false, true),
        ] {
            let (fw, fh) = (80, 61);
            let st = RasterState {
                depth_test,
                depth_func: func,
                depth_mask: func != Gequal,
                flat_shading: flat,
                ..state(fw, fh)
            };
            let sh = Varyings {
                secondary,
                announce,
            };
            let verts = twice(&tris, flat);
            let depth = if matches!(func, Greater | Gequal) {
                0.0
            } else {
                1.0
            };
            let what = format!(
                "{func:?} {depth_test} secondary {secondary} announced {announce} flat {flat}"
            );
            check(&what, &st, &sh, &verts, &|| cleared(fw, fh, 24, depth));
        }
    }
}

#[test]
fn states_the_fast_paths_do_not_take() {
    // Blending, colour masks, alpha and stencil tests, float buffers, 32-bit depth: every
    // configuration draws through the reference path there, in any layout.
    let (fw, fh) = (70, 50);
    let tris = small_scene(fw, fh, 0x7f4a_7c15);
    let verts = twice(&tris, false);
    let stencil = StencilState {
        func: CompareFunc::Gequal,
        reference: 4,
        value_mask: 0xff,
        fail: StencilOp::Incr,
        depth_fail: StencilOp::Invert,
        depth_pass: StencilOp::Replace,
        write_mask: 0x0f,
    };
    let base = RasterState {
        depth_test: true,
        ..state(fw, fh)
    };
    let mut stipple = [0u32; 32];
    for (r, row) in stipple.iter_mut().enumerate() {
        *row = 0x9e37_79b9u32.rotate_left(r as u32 * 5) ^ (r as u32 * 0x0101_0101);
    }
    let cases: [(&str, RasterState); 7] = [
        (
            "blend",
            RasterState {
                blend: Some(Blend::func(
                    BlendFactor::SrcAlpha,
                    BlendFactor::OneMinusSrcAlpha,
                )),
                ..base.clone()
            },
        ),
        (
            "blend equations and constant colour",
            RasterState {
                blend: Some(Blend {
                    src_rgb: BlendFactor::ConstantColor,
                    dst_rgb: BlendFactor::OneMinusConstantAlpha,
                    src_alpha: BlendFactor::One,
                    dst_alpha: BlendFactor::One,
                    eq_rgb: BlendEquation::ReverseSubtract,
                    eq_alpha: BlendEquation::Max,
                    color: [0.3, 0.6, 0.9, 0.25],
                }),
                ..base.clone()
            },
        ),
        (
            "logic op",
            RasterState {
                logic_op: Some(LogicOp::Xor),
                ..base.clone()
            },
        ),
        (
            "polygon stipple",
            RasterState {
                polygon_stipple: Some(stipple),
                ..base.clone()
            },
        ),
        (
            "mask",
            RasterState {
                color_mask: [true, false, true, true],
                ..base.clone()
            },
        ),
        (
            "alpha",
            RasterState {
                alpha_test: Some((CompareFunc::Greater, 0.5)),
                ..base.clone()
            },
        ),
        (
            "stencil",
            RasterState {
                stencil: Some(stencil),
                ..base.clone()
            },
        ),
    ];
    for (what, st) in cases {
        check(what, &st, &PRIMARY, &verts, &|| cleared(fw, fh, 24, 1.0));
    }
    // Polygon offset (llvmpipe's set-up path: per fragment, on the span kernels but not the
    // small path) and user clip planes (the prepared vertices' inside test includes them).
    let mut planes = UserClipPlanes::NONE;
    planes.planes[1] = [0.7, -0.4, 0.1, 0.3];
    planes.planes[5] = [-0.2, 0.9, 0.0, 0.5];
    planes.enabled = 0b10_0010;
    let offset = PolygonOffset {
        factor: 1.7,
        units: 3.0 * 2.0 / 16_777_215.0,
        fill: true,
        ..PolygonOffset::default()
    };
    for (what, st) in [
        (
            "polygon offset",
            RasterState {
                polygon_offset: offset,
                depth_func: CompareFunc::Lequal,
                ..base.clone()
            },
        ),
        (
            "polygon offset with only GL_POLYGON_OFFSET_POINT",
            RasterState {
                polygon_offset: PolygonOffset {
                    fill: false,
                    point: true,
                    factor: -2.5,
                    ..offset
                },
                ..base.clone()
            },
        ),
        (
            "user clip planes",
            RasterState {
                clip_planes: planes,
                ..base.clone()
            },
        ),
    ] {
        check(what, &st, &PRIMARY, &verts, &|| cleared(fw, fh, 24, 0.6));
    }
    let float = || {
        let mut fb = Framebuffer::new(fw, fh, ColorFormat::RgbaF32, 32, 0);
        fb.clear(
            &ClearRequest {
                depth: Some(1.0),
                ..Default::default()
            },
            None,
            [true; 4],
        );
        fb
    };
    let st = RasterState {
        clamp_fragment: false,
        ..base.clone()
    };
    check("float, 32-bit depth", &st, &PRIMARY, &verts, &float);
}

#[test]
fn early_depth_rejection() {
    // A layer of small triangles, then small triangles anywhere in depth (behind it, in
    // front, through it; some with steep depth slopes), then the layer again in other
    // colours (ties), after a quad in front with triangles across its edge (hidden at their
    // box's centre and in its first 16 columns but not in the rest).
    let (fw, fh) = (70usize, 50usize);
    let mut rnd = unit_random(0x2545_f491);
    let triangle = |(cz, dz): (f32, f32), r: &mut dyn FnMut() -> f32| -> [Vertex; 3] {
        let (cx, cy) = ((r() * 2.0 - 1.0) * 1.05, (r() * 2.0 - 1.0) * 1.05);
        std::array::from_fn(|_| {
            let var = varyings(r);
            Vertex {
                clip: [
                    cx + (r() - 0.5) * 24.0 / fw as f32,
                    cy + (r() - 0.5) * 24.0 / fh as f32,
                    cz + (r() - 0.5) * dz,
                    1.0,
                ],
                var,
            }
        })
    };
    let mut tris: Vec<[Vertex; 3]> = (0..3000).map(|_| triangle((0.0, 0.6), &mut rnd)).collect();
    for k in 0..3000 {
        let cz_dz = [(0.5, 0.2), (-0.5, 0.2), (0.0, 0.4), (0.3, 1.6)][k % 4];
        tris.push(triangle(cz_dz, &mut rnd));
    }
    let again: Vec<[Vertex; 3]> = tris[..3000]
        .iter()
        .map(|t| {
            t.map(|mut v| {
                v.var.iter_mut().for_each(|a| *a = 1.0 - *a);
                v
            })
        })
        .collect();
    tris.extend(again);
    let at = |x: f32, y: f32, z: f32| Vertex {
        clip: [x / fw as f32 * 2.0 - 1.0, y / fh as f32 * 2.0 - 1.0, z, 1.0],
        var: [0.25; MAX_VARYINGS],
    };
    let mut front = vec![
        [
            at(0.0, 0.0, -0.6),
            at(35.0, 0.0, -0.6),
            at(35.0, 50.0, -0.6),
        ],
        [
            at(0.0, 0.0, -0.6),
            at(35.0, 50.0, -0.6),
            at(0.0, 50.0, -0.6),
        ],
    ];
    for k in 0..40 {
        let y = 2.0 + k as f32;
        let mut v = [
            at(15.3, y, -0.45),
            at(45.6, y + 2.2, -0.4),
            at(28.1, y + 6.7, -0.5),
        ];
        v[k % 3].var = [0.9; MAX_VARYINGS];
        front.push(v);
    }
    tris.splice(0..0, front);
    let verts: Vec<Vertex> = tris.iter().flatten().copied().collect();
    for func in [CompareFunc::Less, CompareFunc::Lequal] {
        let st = RasterState {
            depth_test: true,
            depth_func: func,
            ..state(fw, fh)
        };
        let hits = crate::rast::small::EARLY_HITS.load(Relaxed);
        check(&format!("{func:?}"), &st, &PRIMARY, &verts, &|| {
            cleared(fw, fh, 24, 1.0)
        });
        // (Other tests may count too: at least this many were this test's.)
        let n = crate::rast::small::EARLY_HITS.load(Relaxed) - hits;
        assert!(n > 500, "{n} triangles rejected early");
    }
}

/// Small triangles in rows 90..250 of a 64 × 256 framebuffer: with the first run of rows cut
/// at row 8, its thread is done at once and asks for rows.
fn handoff_scene(seed: u32, n: usize) -> Vec<Vertex> {
    let (fw, fh) = (64.0, 256.0);
    let mut rnd = unit_random(seed);
    (0..n)
        .flat_map(|_| {
            let (cx, cy) = (rnd() * 1.8 - 0.9, rnd() * 1.2 - 0.3);
            let z = rnd() * 1.6 - 0.8;
            let tri: [Vertex; 3] = std::array::from_fn(|_| {
                let var = varyings(&mut rnd);
                Vertex {
                    clip: [
                        cx + (rnd() - 0.5) * 20.0 / fw,
                        cy + (rnd() - 0.5) * 20.0 / fh,
                        z + (rnd() - 0.5) * 0.2,
                        1.0,
                    ],
                    var,
                }
            });
            tri
        })
        .collect()
}

#[test]
fn handed_over_rows() {
    use crate::schedule::walk::tests::{FORCED_CUT, HANDOFFS};
    let (fw, fh) = (64usize, 256usize);
    let verts = handoff_scene(0x1b87_3593, 6000);
    for func in [CompareFunc::Less, CompareFunc::Always] {
        let st = RasterState {
            depth_test: true,
            depth_func: func,
            ..state(fw, fh)
        };
        let fresh = || cleared(fw, fh, 24, 1.0);
        let reference = render(&st, &PRIMARY, &verts, &fresh, (FastPaths::NONE, 1, false));
        for fast in [FastPaths::NONE, FastPaths::ALL] {
            for threads in [2, 3] {
                // A thread done with its rows asks for more as soon as it is: the others
                // nearly always have rows left then; tried a few times to be sure of one.
                let mut handed = 0;
                for _ in 0..5 {
                    let before = HANDOFFS.load(Relaxed);
                    FORCED_CUT.set(8);
                    let fb = render(&st, &PRIMARY, &verts, &fresh, (fast, threads, false));
                    FORCED_CUT.set(0);
                    assert!(
                        fb.color == reference.color,
                        "{func:?} {fast:?} {threads} threads"
                    );
                    assert!(
                        fb.depth == reference.depth,
                        "{func:?} {fast:?} {threads} threads"
                    );
                    handed += HANDOFFS.load(Relaxed) - before;
                    if handed > 0 {
                        break;
                    }
                }
                assert!(handed > 0, "no rows handed over, {threads} threads");
            }
        }
    }
}

#[test]
fn a_panic_while_rows_are_handed_over_reaches_the_caller() {
    // As above, with one triangle whose colour source panics (as a bug would): the draw ends
    // with the panic on the calling thread instead of hanging in threads waiting for rows;
    // tried from another thread with a time limit.
    let (fw, fh) = (64usize, 256usize);
    let mut verts = handoff_scene(0x68e3_1da4, 6000);
    for v in &mut verts[3 * 3000..3 * 3000 + 3] {
        v.var[0] = 123.0;
        v.var[3] = 123.0;
    }
    let st = RasterState {
        depth_test: true,
        depth_func: CompareFunc::Always,
        ..state(fw, fh)
    };
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let sh = Varyings {
            secondary: false,
            announce: false,
        };
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            crate::schedule::walk::tests::FORCED_CUT.set(8);
            render(
                &st,
                &sh,
                &verts,
                &|| cleared(fw, fh, 24, 1.0),
                (FastPaths::ALL, 2, false),
            );
        }));
        let _ = tx.send(r.is_err());
    });
    let panicked = rx
        .recv_timeout(std::time::Duration::from_secs(60))
        .expect("the draw hung after a panic");
    assert!(panicked, "the panic did not reach the caller");
}

#[test]
fn set_up_from_prepared_vertices_matches_clipping_and_set_up() {
    use crate::setup::{clip_and_set_up, set_up_prepared, TriangleSetup};
    let mut rnd = unit_random(0x7f4a_7c15);
    let verts: Vec<Vertex> = (0..600)
        .map(|_| {
            let w = 0.5 + 2.0 * rnd();
            let var = varyings(&mut rnd);
            let mut c = |h: f32| (rnd() * (2.0 * h) - h) * w;
            let (x, y, z) = (c(1.3), c(1.3), c(1.1));
            Vertex {
                clip: [x, y, z, w],
                var,
            }
        })
        .collect();
    for flat in [false, true] {
        let st = RasterState {
            viewport: Rect {
                x: 3,
                y: -2,
                width: 90,
                height: 70,
            },
            num_varyings: 7,
            flat_shading: flat,
            cull: Some(CullFace::Back),
            ..RasterState::default()
        };
        let mut prepared = Vec::new();
        prepare_vertices(&st, 64, &verts, &mut prepared);
        let (mut a, mut b): (Vec<TriangleSetup>, Vec<TriangleSetup>) = (Vec::new(), Vec::new());
        let mut clipped = 0;
        for (c, t) in verts.chunks(3).enumerate() {
            let v = [&t[0], &t[1], &t[2]];
            let p = [&prepared[3 * c], &prepared[3 * c + 1], &prepared[3 * c + 2]];
            clipped += !p.iter().all(|p| p.inside()) as usize;
            clip_and_set_up(&st, 64, v, |s| a.push(s));
            set_up_prepared(&st, 64, v, p, [&t[0].var, &t[1].var, &t[2].var], |s| {
                b.push(s)
            });
        }
        assert!(clipped > 20 && a.len() > 50, "{clipped} {}", a.len());
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(x.coverage.edges, y.coverage.edges);
            assert_eq!(x.coverage.bbox, y.coverage.bbox);
            assert_eq!(x.front_facing, y.front_facing);
            assert_eq!(x.flat, y.flat);
            assert_eq!(x.zplane.map(f32::to_bits), y.zplane.map(f32::to_bits));
            assert_eq!(x.wplane.map(f32::to_bits), y.wplane.map(f32::to_bits));
            assert_eq!(x.vplanes, y.vplanes);
        }
    }
}
