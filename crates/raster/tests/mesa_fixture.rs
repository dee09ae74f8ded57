//! Replays the random triangles of tests/fixtures/mesa_triangles.c through the rasterizer
//! and compares with the images Mesa llvmpipe rendered (see tests/fixtures/README.md):
//! identical coverage, identical RGBA8 colour, identical stored 24-bit depth (the depth plane is
//! llvmpipe's f32 plane with fused multiply-adds, and clipped vertices come from the end
//! nearer the plane, as in Mesa 22.3; see triangle.rs and clip.rs).

mod common;
use common::ColorShader;
use raster::framebuffer::ClearRequest;
use raster::{draw_triangle, ColorFormat, CompareFunc, Framebuffer, Vertex};

struct Scene {
    w: usize,
    h: usize,
    depth_test: bool,
    flat: bool,
    verts: Vec<Vertex>,
}

fn parse(text: &str) -> Scene {
    let mut lines = text.lines();
    let hdr: Vec<usize> = lines
        .next()
        .unwrap()
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    let verts: Vec<Vertex> = lines
        .map(|l| {
            let n: Vec<f32> = l.split_whitespace().map(|t| t.parse().unwrap()).collect();
            let mut v: Vertex = Vertex {
                clip: [n[0], n[1], n[2], n[3]],
                ..Default::default()
            };
            v.var[..4].copy_from_slice(&n[4..8]);
            v
        })
        .collect();
    assert_eq!(verts.len(), hdr[2] * 3);
    Scene {
        w: hdr[0],
        h: hdr[1],
        depth_test: hdr[3] != 0,
        flat: hdr[4] != 0,
        verts,
    }
}

fn render(s: &Scene) -> Framebuffer {
    let mut fb = Framebuffer::new(s.w, s.h, ColorFormat::Rgba8, 24, 8);
    fb.clear(
        &ClearRequest {
            color: Some([0.0; 4]),
            depth: Some(1.0),
            stencil: Some(0),
        },
        None,
        [true; 4],
    );
    let mut st = common::state(s.w as i32, s.h as i32);
    st.depth_test = s.depth_test;
    st.depth_func = CompareFunc::Less;
    st.flat_shading = s.flat;
    for t in s.verts.chunks(3) {
        let mut t = [t[0], t[1], t[2]];
        if s.flat {
            // What the gl crate does for GL_FLAT: the provoking (last) vertex's varyings
            // everywhere.
            let pv = t[2].var;
            for v in &mut t {
                v.var = pv;
            }
        }
        draw_triangle(&mut fb, &st, &ColorShader, [&t[0], &t[1], &t[2]]);
    }
    fb
}

/// Compares with Mesa's image; returns a report of every mismatch.
/// Largest accepted difference between Mesa's and fixedgl's stored 24-bit depth.
const DEPTH_TOLERANCE: i64 = 0;
/// Largest accepted per-channel colour difference. mesa-behaviour.md §4.2 promises ≤ 1 LSB
/// for the double-precision model; the f32 plane model in triangle.rs is bit-exact here.
const COLOUR_TOLERANCE: i32 = 0;

fn compare(name: &str, fb: &Framebuffer, rgba: &[u8], depth: Option<&[u8]>) -> Vec<String> {
    let mut bad = Vec::new();
    let (mut lit, mut off1) = (0, 0);
    let (mut zdiff, mut zmax) = (0, 0);
    for y in 0..fb.height {
        for x in 0..fb.width {
            let i = (y * fb.width + x) * 4;
            let m = &rgba[i..i + 4];
            let g = fb.rgba8_at(x, y);
            if (m[3] != 0) != (g[3] != 0) {
                bad.push(format!(
                    "{name}: coverage differs at ({x},{y}): Mesa {m:?}, fixedgl {g:?}"
                ));
                continue;
            }
            lit += (m[3] != 0) as usize;
            let d = (0..4)
                .map(|k| (m[k] as i32 - g[k] as i32).abs())
                .max()
                .unwrap();
            if d > COLOUR_TOLERANCE {
                bad.push(format!(
                    "{name}: colour differs by {d} at ({x},{y}): Mesa {m:?}, fixedgl {g:?}"
                ));
            }
            off1 += (d == 1) as usize;
            if let Some(z) = depth {
                let mz = u32::from_le_bytes(z[i..i + 4].try_into().unwrap()) as i64;
                let gz = fb.depth_raw_at(x, y).unwrap() as i64;
                zdiff += (mz != gz) as usize;
                zmax = zmax.max((mz - gz).abs());
                if (mz - gz).abs() > DEPTH_TOLERANCE {
                    bad.push(format!(
                        "{name}: depth differs at ({x},{y}): Mesa {mz}, fixedgl {gz}"
                    ));
                }
            }
        }
    }
    eprintln!(
        "{name}: {lit} pixels lit, {off1} off by 1 LSB, {zdiff} depths differ (max {zmax}), {} mismatches",
        bad.len()
    );
    assert!(lit > 500, "{name}: scene too empty to mean anything");
    bad
}

fn check(name: &str, verts: &str, rgba: &[u8], depth: Option<&[u8]>) {
    let s = parse(verts);
    let fb = render(&s);
    let bad = compare(name, &fb, rgba, depth);
    assert!(
        bad.is_empty(),
        "{} mismatches:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

#[test]
fn w1_triangles_match_mesa() {
    check(
        "w1",
        include_str!("fixtures/w1.verts"),
        include_bytes!("fixtures/w1.rgba"),
        None,
    );
}

#[test]
fn perspective_triangles_match_mesa() {
    check(
        "persp",
        include_str!("fixtures/persp.verts"),
        include_bytes!("fixtures/persp.rgba"),
        None,
    );
}

#[test]
fn depth_tested_triangles_match_mesa() {
    check(
        "depth",
        include_str!("fixtures/depth.verts"),
        include_bytes!("fixtures/depth.rgba"),
        Some(include_bytes!("fixtures/depth.depth")),
    );
}

#[test]
fn constant_smooth_colour_keeps_mesas_rounding() {
    // Every vertex (0.5, 0.25, 0.75) with GL_SMOOTH: Mesa's perspective planes give 127 or
    // 128 for red depending on the pixel.
    let rgba = include_bytes!("fixtures/const_smooth.rgba");
    let reds: std::collections::BTreeSet<u8> =
        rgba.chunks(4).filter(|p| p[3] != 0).map(|p| p[0]).collect();
    assert_eq!(reds.into_iter().collect::<Vec<_>>(), vec![127, 128]);
    check(
        "const_smooth",
        include_str!("fixtures/const_smooth.verts"),
        rgba,
        None,
    );
}

#[test]
fn flat_shaded_triangles_match_mesa() {
    check(
        "flat",
        include_str!("fixtures/flat.verts"),
        include_bytes!("fixtures/flat.rgba"),
        None,
    );
}

#[test]
fn unclipped_depth_tested_triangles_match_mesa() {
    check(
        "depth_inside",
        include_str!("fixtures/depth_inside.verts"),
        include_bytes!("fixtures/depth_inside.rgba"),
        Some(include_bytes!("fixtures/depth_inside.depth")),
    );
}

/// A scene of tests/fixtures/mesa_lines_points.c: (size, vertices) per primitive.
fn parse_prims(text: &str) -> (usize, usize, usize, Vec<(f32, Vec<Vertex>)>) {
    let mut lines = text.lines();
    let hdr: Vec<usize> = lines
        .next()
        .unwrap()
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    let prims: Vec<(f32, Vec<Vertex>)> = lines
        .map(|l| {
            let n: Vec<f32> = l.split_whitespace().map(|t| t.parse().unwrap()).collect();
            let verts = n[1..]
                .chunks(8)
                .map(|c| {
                    let mut v: Vertex = Vertex {
                        clip: [c[0], c[1], c[2], c[3]],
                        ..Default::default()
                    };
                    v.var[..4].copy_from_slice(&c[4..8]);
                    v
                })
                .collect::<Vec<_>>();
            assert_eq!(verts.len(), hdr[3]);
            (n[0], verts)
        })
        .collect();
    assert_eq!(prims.len(), hdr[2]);
    (hdr[0], hdr[1], hdr[3], prims)
}

fn check_prims(
    name: &str,
    text: &str,
    rgba: &[u8],
    setup: impl Fn(&mut raster::RasterState, &mut Framebuffer),
) {
    let (w, h, kind, prims) = parse_prims(text);
    let mut fb = Framebuffer::new(w, h, ColorFormat::Rgba8, 24, 8);
    fb.clear(
        &ClearRequest {
            color: Some([0.0; 4]),
            depth: Some(1.0),
            stencil: Some(0),
        },
        None,
        [true; 4],
    );
    let mut st = common::state(w as i32, h as i32);
    setup(&mut st, &mut fb);
    for (size, v) in &prims {
        match kind {
            1 => {
                st.point_size = *size;
                raster::draw_point(&mut fb, &st, &ColorShader, &v[0]);
            }
            2 => {
                st.line_width = *size;
                raster::draw_line(&mut fb, &st, &ColorShader, [&v[0], &v[1]]);
            }
            _ => draw_triangle(&mut fb, &st, &ColorShader, [&v[0], &v[1], &v[2]]),
        }
    }
    let bad = compare(name, &fb, rgba, None);
    assert!(
        bad.is_empty(),
        "{} mismatches:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

#[test]
fn lines_match_mesa() {
    check_prims(
        "lines_w1",
        include_str!("fixtures/lines_w1.prims"),
        include_bytes!("fixtures/lines_w1.rgba"),
        |_, _| {},
    );
}

#[test]
fn perspective_lines_match_mesa() {
    check_prims(
        "lines_persp",
        include_str!("fixtures/lines_persp.prims"),
        include_bytes!("fixtures/lines_persp.rgba"),
        |_, _| {},
    );
}

#[test]
fn points_match_mesa() {
    check_prims(
        "points",
        include_str!("fixtures/points.prims"),
        include_bytes!("fixtures/points.rgba"),
        |_, _| {},
    );
}

#[test]
fn blended_alpha_tested_triangles_match_mesa() {
    check_prims(
        "blend",
        include_str!("fixtures/blend.prims"),
        include_bytes!("fixtures/blend.rgba"),
        |st, fb| {
            fb.clear(
                &ClearRequest {
                    color: Some([0.2, 0.3, 0.4, 0.5]),
                    ..Default::default()
                },
                None,
                [true; 4],
            );
            st.blend = Some(raster::Blend::func(
                raster::BlendFactor::SrcAlpha,
                raster::BlendFactor::OneMinusSrcAlpha,
            ));
            st.alpha_test = Some((CompareFunc::Greater, 0.3));
        },
    );
}

#[test]
fn mixed_primitives_under_state_match_mesa() {
    // tests/fixtures/mesa_state.c: viewport/scissor offsets, depth range, GEQUAL, colour
    // mask, front-face culling with glFrontFace(GL_CW), on a non-square buffer.
    let text = include_str!("fixtures/state.prims");
    let mut lines = text.lines();
    let hdr: Vec<usize> = lines
        .next()
        .unwrap()
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    let (w, h) = (hdr[0], hdr[1]);
    let mut fb = Framebuffer::new(w, h, ColorFormat::Rgba8, 24, 8);
    fb.clear(
        &ClearRequest {
            color: Some([0.0; 4]),
            depth: Some(0.0),
            stencil: Some(0),
        },
        None,
        [true; 4],
    );
    let mut st = common::state(w as i32, h as i32);
    st.viewport = raster::Rect {
        x: 5,
        y: 9,
        width: 100,
        height: 90,
    };
    st.scissor = Some(raster::Rect {
        x: 10,
        y: 12,
        width: 90,
        height: 80,
    });
    st.depth_range = (0.2, 0.9);
    st.depth_test = true;
    st.depth_func = CompareFunc::Gequal;
    st.color_mask = [true, true, false, true];
    st.cull = Some(raster::CullFace::Front);
    st.front_ccw = false;
    let mut count = [0usize; 4];
    for l in lines {
        let n: Vec<f32> = l.split_whitespace().map(|t| t.parse().unwrap()).collect();
        let kind = n[0] as usize;
        let v: Vec<Vertex> = n[2..]
            .chunks(8)
            .map(|c| {
                let mut v: Vertex = Vertex {
                    clip: [c[0], c[1], c[2], c[3]],
                    ..Default::default()
                };
                v.var[..4].copy_from_slice(&c[4..8]);
                v
            })
            .collect();
        assert_eq!(v.len(), kind);
        count[kind] += 1;
        match kind {
            1 => {
                st.point_size = n[1];
                raster::draw_point(&mut fb, &st, &ColorShader, &v[0]);
            }
            2 => {
                st.line_width = n[1];
                raster::draw_line(&mut fb, &st, &ColorShader, [&v[0], &v[1]]);
            }
            _ => draw_triangle(&mut fb, &st, &ColorShader, [&v[0], &v[1], &v[2]]),
        }
    }
    assert_eq!(count[1] + count[2] + count[3], hdr[2]);
    assert!(count.iter().skip(1).all(|&c| c > 30), "{count:?}");
    let bad = compare(
        "state",
        &fb,
        include_bytes!("fixtures/state.rgba"),
        Some(include_bytes!("fixtures/state.depth")),
    );
    assert!(
        bad.is_empty(),
        "{} mismatches:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

#[test]
fn constant_colour_lines_and_points_keep_mesas_rounding() {
    // Every vertex (0.5, 0.25, 0.75), smooth, random w: Mesa gives 127 or 128 for red.
    for (name, text, rgba) in [
        (
            "lines_const",
            include_str!("fixtures/lines_const.prims"),
            &include_bytes!("fixtures/lines_const.rgba")[..],
        ),
        (
            "points_const",
            include_str!("fixtures/points_const.prims"),
            &include_bytes!("fixtures/points_const.rgba")[..],
        ),
    ] {
        let reds: std::collections::BTreeSet<u8> =
            rgba.chunks(4).filter(|p| p[3] != 0).map(|p| p[0]).collect();
        assert_eq!(
            reds.into_iter().collect::<Vec<_>>(),
            vec![127, 128],
            "{name}"
        );
        check_prims(name, text, rgba, |_, _| {});
    }
}

/// tests/fixtures/mesa_polygon_mode.c: GL_TRIANGLES with glPolygonMode and glEdgeFlag.
fn check_polygon_mode(
    name: &str,
    text: &str,
    rgba: &[u8],
    modes: [raster::PolygonMode; 2],
    lw: f32,
    ps: f32,
    known: &[(usize, usize)],
) {
    let mut lines = text.lines();
    let hdr: Vec<usize> = lines
        .next()
        .unwrap()
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    let (w, h) = (hdr[0], hdr[1]);
    let mut fb = Framebuffer::new(w, h, ColorFormat::Rgba8, 24, 8);
    fb.clear(
        &ClearRequest {
            color: Some([0.0; 4]),
            depth: Some(1.0),
            stencil: Some(0),
        },
        None,
        [true; 4],
    );
    let mut st = common::state(w as i32, h as i32);
    st.polygon_mode = modes;
    st.line_width = lw;
    st.point_size = ps;
    let mut n = 0;
    for l in lines {
        let f: Vec<f32> = l.split_whitespace().map(|t| t.parse().unwrap()).collect();
        let mask = f[0] as u32;
        let v: Vec<Vertex> = f[1..]
            .chunks(8)
            .map(|c| {
                let mut v: Vertex = Vertex {
                    clip: [c[0], c[1], c[2], c[3]],
                    ..Default::default()
                };
                v.var[..4].copy_from_slice(&c[4..8]);
                v
            })
            .collect();
        let edges = [mask & 1 != 0, mask & 2 != 0, mask & 4 != 0];
        raster::draw_triangle_edges(&mut fb, &st, &ColorShader, [&v[0], &v[1], &v[2]], edges);
        n += 1;
    }
    assert_eq!(n, hdr[2]);
    let bad = compare(name, &fb, rgba, None);
    // `known`: pixels of a documented, not yet reproduced difference (see the test).
    let unexpected: Vec<&String> = bad
        .iter()
        .filter(|m| {
            !known
                .iter()
                .any(|(x, y)| m.contains(&format!(" at ({x},{y}):")))
        })
        .collect();
    assert!(
        unexpected.is_empty(),
        "{} mismatches:\n{}",
        bad.len(),
        bad.join("\n")
    );
    assert_eq!(
        bad.len(),
        known.len(),
        "the known differences changed: {bad:?}"
    );
}

#[test]
fn polygon_mode_line_front_point_back_matches_mesa() {
    use raster::PolygonMode::*;
    check_polygon_mode(
        "pm_line_point",
        include_str!("fixtures/pm_line_point.prims"),
        include_bytes!("fixtures/pm_line_point.rgba"),
        [Line, Point],
        1.0,
        3.0,
        &[],
    );
}

#[test]
fn polygon_mode_with_edge_flags_matches_mesa() {
    use raster::PolygonMode::*;
    check_polygon_mode(
        "pm_edgeflags",
        include_str!("fixtures/pm_edgeflags.prims"),
        include_bytes!("fixtures/pm_edgeflags.rgba"),
        [Point, Line],
        2.0,
        1.0,
        &[],
    );
}

#[test]
fn lines_on_half_integer_grids_match_mesa() {
    // Every end point on an integer or half-integer: ties on the long sides of wide lines.
    check_prims(
        "lines_ties",
        include_str!("fixtures/lines_ties.prims"),
        include_bytes!("fixtures/lines_ties.rgba"),
        |_, _| {},
    );
}

#[test]
fn perspective_lines_on_half_integer_grids_match_mesa() {
    // A width-1.5 (drawn 2) line from about (9, 90) to (13.5, 88.5) ends on a pixel-centre
    // column: it depends on the x-major end rule's `x2diff == 0` (docs/mesa-findings.md).
    let (w, h, _, prims) = parse_prims(include_str!("fixtures/lines_ties_persp.prims"));
    let mut fb = Framebuffer::new(w, h, ColorFormat::Rgba8, 24, 8);
    fb.clear(
        &ClearRequest {
            color: Some([0.0; 4]),
            depth: Some(1.0),
            stencil: Some(0),
        },
        None,
        [true; 4],
    );
    let mut st = common::state(w as i32, h as i32);
    for (size, v) in &prims {
        st.line_width = *size;
        raster::draw_line(&mut fb, &st, &ColorShader, [&v[0], &v[1]]);
    }
    let bad = compare(
        "lines_ties_persp",
        &fb,
        include_bytes!("fixtures/lines_ties_persp.rgba"),
        None,
    );
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
