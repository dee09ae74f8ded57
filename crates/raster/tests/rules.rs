//! llvmpipe's rasterization rules (mesa-behaviour.md §3, §4), checked against the output of
//! Mesa's own probes (tests/fixtures/exp_raster_llvmpipe.txt, probe_blend_depth_llvmpipe.txt,
//! produced by running tests/fixtures/*.c against OSMesa llvmpipe 22.3.6).

mod common;
use common::*;
use raster::framebuffer::ClearRequest;
use raster::{
    draw_line, draw_point, draw_triangle, Blend, BlendFactor, ColorFormat, CompareFunc, CullFace,
    Framebuffer, Rect,
};

const W: f32 = 16.0;
const H: f32 = 16.0;

fn fb16() -> Framebuffer {
    Framebuffer::new(16, 16, ColorFormat::Rgba8, 24, 8)
}

fn tri(fb: &mut Framebuffer, st: &raster::RasterState, p: [(f32, f32); 3]) {
    let v = p.map(|(x, y)| wv(W, H, x, y, 0.0, WHITE));
    draw_triangle(fb, st, &ColorShader, [&v[0], &v[1], &v[2]]);
}

/// GL_QUADS as llvmpipe splits it on the immediate-mode smooth path: (v0,v1,v2), (v0,v2,v3).
fn quad(fb: &mut Framebuffer, st: &raster::RasterState, p: [(f32, f32); 4]) {
    tri(fb, st, [p[0], p[1], p[2]]);
    tri(fb, st, [p[0], p[2], p[3]]);
}

fn line(fb: &mut Framebuffer, st: &raster::RasterState, a: (f32, f32), b: (f32, f32)) {
    let v = [
        wv(W, H, a.0, a.1, 0.0, WHITE),
        wv(W, H, b.0, b.1, 0.0, WHITE),
    ];
    draw_line(fb, st, &ColorShader, [&v[0], &v[1]]);
}

fn point(fb: &mut Framebuffer, st: &raster::RasterState, x: f32, y: f32) {
    draw_point(fb, st, &ColorShader, &wv(W, H, x, y, 0.0, WHITE));
}

#[test]
fn square_on_pixel_centres_fills_2_to_5() {
    let st = state(16, 16);
    let mut fb = fb16();
    quad(
        &mut fb,
        &st,
        [(2.5, 2.5), (6.5, 2.5), (6.5, 6.5), (2.5, 6.5)],
    );
    assert_eq!(dump(&fb, 1, 1, 7, 7), mesa_dump(EXP_RASTER, "1a."));
    for y in 0..16 {
        for x in 0..16 {
            let lit = fb.rgba8_at(x, y)[0] != 0;
            assert_eq!(
                lit,
                (2..=5).contains(&x) && (2..=5).contains(&y),
                "({x},{y})"
            );
        }
    }
}

#[test]
fn hypotenuse_through_centres() {
    let st = state(16, 16);
    let mut fb = fb16();
    tri(&mut fb, &st, [(2.5, 2.5), (6.5, 2.5), (2.5, 6.5)]);
    assert_eq!(dump(&fb, 1, 1, 7, 7), mesa_dump(EXP_RASTER, "1b."));
    let mut fb = fb16();
    tri(&mut fb, &st, [(6.5, 2.5), (6.5, 6.5), (2.5, 6.5)]);
    assert_eq!(dump(&fb, 1, 1, 7, 7), mesa_dump(EXP_RASTER, "1c."));
}

#[test]
fn shared_edges_no_gaps_no_double_hits() {
    let mut st = state(16, 16);
    st.blend = Some(Blend::func(BlendFactor::One, BlendFactor::One));
    let mut fb = fb16();
    let c = [0.25, 0.25, 0.25, 1.0];
    for p in [
        [(2.5, 2.5), (6.5, 2.5), (2.5, 6.5)],
        [(6.5, 2.5), (6.5, 6.5), (2.5, 6.5)],
    ] {
        let v = p.map(|(x, y)| wv(W, H, x, y, 0.0, c));
        draw_triangle(&mut fb, &st, &ColorShader, [&v[0], &v[1], &v[2]]);
    }
    let counts: Vec<String> = (1..=7)
        .rev()
        .map(|y| {
            (1..=7)
                .map(|x| char::from(b'0' + fb.rgba8_at(x, y)[0] / 64))
                .collect()
        })
        .collect();
    let mesa: Vec<String> = EXP_RASTER
        .lines()
        .skip_while(|l| !l.starts_with("1d."))
        .skip(1)
        .take(7)
        .map(|l| l.trim_start()[4..].to_string())
        .collect();
    assert_eq!(counts, mesa);
}

#[test]
fn shared_edges_of_a_fan_cover_each_pixel_once() {
    // A fan of 12 triangles around an off-grid centre, half-integer rim: every pixel of the
    // union is hit exactly once.
    let mut st = state(16, 16);
    st.blend = Some(Blend::func(BlendFactor::One, BlendFactor::One));
    let mut fb = fb16();
    let c = [1.0 / 255.0, 0.0, 0.0, 1.0];
    let centre = (7.3, 8.1);
    let rim: Vec<(f32, f32)> = (0..12)
        .map(|k| {
            let a = k as f32 * std::f32::consts::TAU / 12.0;
            (
                (7.5 + 6.0 * a.cos()).round() + 0.5,
                (7.5 + 6.0 * a.sin()).round() + 0.5,
            )
        })
        .collect();
    for k in 0..12 {
        let p = [centre, rim[k], rim[(k + 1) % 12]];
        let v = p.map(|(x, y)| wv(W, H, x, y, 0.0, c));
        draw_triangle(&mut fb, &st, &ColorShader, [&v[0], &v[1], &v[2]]);
    }
    let mut lit = 0;
    for y in 0..16 {
        for x in 0..16 {
            let r = fb.rgba8_at(x, y)[0];
            assert!(r <= 1, "pixel ({x},{y}) hit {r} times");
            lit += r as usize;
        }
    }
    assert!(lit > 60);
}

#[test]
fn sub_pixel_snapping() {
    // exp_raster 2: left edge at 2.5+d lights column 2 up to d = 1/512 inclusive.
    let st = state(16, 16);
    let ds: [f64; 14] = [
        -1.0 / 256.0,
        -1.0 / 512.0 - 1e-5,
        -1.0 / 512.0,
        -1.0 / 1024.0,
        -1e-6,
        0.0,
        1e-6,
        1.0 / 1024.0,
        1.0 / 512.0 - 1e-5,
        1.0 / 512.0,
        1.0 / 512.0 + 1e-5,
        1.0 / 256.0,
        1.0 / 32.0,
        1.0 / 16.0 + 1e-4,
    ];
    let mesa_line = |n: usize| -> Vec<bool> {
        let l = EXP_RASTER
            .lines()
            .skip_while(|l| !l.starts_with("2. left edge"))
            .nth(1 + 2 * n)
            .unwrap();
        l.split_whitespace().map(|t| t.ends_with(":1")).collect()
    };
    let mut got = [vec![], vec![], vec![], vec![]];
    for d in ds {
        let x = (2.5 + d) as f32;
        let mut fb = fb16();
        quad(&mut fb, &st, [(x, 1.0), (9.0, 1.0), (9.0, 9.0), (x, 9.0)]);
        got[0].push(fb.rgba8_at(2, 4)[0] != 0);
        let x = (6.5 + d) as f32;
        let mut fb = fb16();
        quad(&mut fb, &st, [(1.0, 1.0), (x, 1.0), (x, 9.0), (1.0, 9.0)]);
        got[1].push(fb.rgba8_at(6, 4)[0] != 0);
        let y = (2.5 + d) as f32;
        let mut fb = fb16();
        quad(&mut fb, &st, [(1.0, y), (9.0, y), (9.0, 9.0), (1.0, 9.0)]);
        got[2].push(fb.rgba8_at(4, 2)[0] != 0);
        let y = (6.5 + d) as f32;
        let mut fb = fb16();
        quad(&mut fb, &st, [(1.0, 1.0), (9.0, 1.0), (9.0, y), (1.0, y)]);
        got[3].push(fb.rgba8_at(4, 6)[0] != 0);
    }
    for (n, g) in got.iter().enumerate() {
        assert_eq!(*g, mesa_line(n), "edge case {n}");
    }
}

#[test]
fn slivers() {
    // mesa-behaviour.md §4.2: 1/512 px high draws nothing, 1/256 draws its bottom-edge centres.
    let st = state(16, 16);
    let mesa: Vec<usize> = EXP_RASTER
        .lines()
        .skip_while(|l| !l.starts_with("2e."))
        .nth(1)
        .unwrap()
        .split_whitespace()
        .map(|t| t.rsplit(':').next().unwrap().parse().unwrap())
        .collect();
    let es = [
        1.0 / 1024.0,
        1.0 / 512.0,
        1.0 / 256.0,
        1.0 / 128.0,
        1.0 / 64.0,
        1.0 / 16.0,
        0.25,
    ];
    let got: Vec<usize> = es
        .iter()
        .map(|e: &f64| {
            let mut fb = fb16();
            tri(
                &mut fb,
                &st,
                [(0.5, 0.5), (15.5, 0.5), (15.5, (0.5 + e) as f32)],
            );
            (0..16).filter(|&x| fb.rgba8_at(x, 0)[0] != 0).count()
        })
        .collect();
    assert_eq!(got, mesa);
    assert_eq!(&got[..3], &[0, 0, 15]);
}

#[test]
fn screen_linear_ramp() {
    let st = state(16, 16);
    let mut fb = fb16();
    let v = [
        wv(W, H, 0.0, 0.0, 0.0, [0.0, 0.0, 0.0, 1.0]),
        wv(W, H, 16.0, 0.0, 0.0, [1.0, 0.0, 0.0, 1.0]),
        wv(W, H, 0.0, 16.0, 0.0, [0.0, 0.0, 0.0, 1.0]),
    ];
    draw_triangle(&mut fb, &st, &ColorShader, [&v[0], &v[1], &v[2]]);
    let got: Vec<String> = (0..15).map(|x| fb.rgba8_at(x, 0)[0].to_string()).collect();
    let l = EXP_RASTER
        .lines()
        .skip_while(|l| !l.starts_with("5. screen-linear"))
        .nth(1)
        .unwrap();
    let mesa: Vec<&str> = l.split_whitespace().skip(1).collect();
    assert_eq!(got, mesa);
}

#[test]
fn perspective_correct_colour() {
    // exp_raster 5b: glFrustum(-1,1,-1,1,1,10), quad (-1,-1,-1) (4,-1,-5) (4,1,-5) (-1,1,-1).
    let st = state(16, 16);
    let mut fb = fb16();
    let proj = |x: f32, y: f32, z: f32, r: f32| {
        let mut v: raster::Vertex = raster::Vertex {
            clip: [x, y, -(11.0 / 9.0) * z - 20.0 / 9.0, -z],
            ..Default::default()
        };
        v.var[..4].copy_from_slice(&[r, 0.0, 0.0, 1.0]);
        v
    };
    let q = [
        proj(-1.0, -1.0, -1.0, 0.0),
        proj(4.0, -1.0, -5.0, 1.0),
        proj(4.0, 1.0, -5.0, 1.0),
        proj(-1.0, 1.0, -1.0, 0.0),
    ];
    draw_triangle(&mut fb, &st, &ColorShader, [&q[0], &q[1], &q[2]]);
    draw_triangle(&mut fb, &st, &ColorShader, [&q[0], &q[2], &q[3]]);
    let got: Vec<i32> = (0..16).map(|x| fb.rgba8_at(x, 8)[0] as i32).collect();
    let l = EXP_RASTER
        .lines()
        .skip_while(|l| !l.starts_with("5b."))
        .nth(1)
        .unwrap();
    let mesa: Vec<i32> = l
        .split_whitespace()
        .skip(1)
        .map(|t| t.parse().unwrap())
        .collect();
    for (x, (g, m)) in got.iter().zip(&mesa).enumerate() {
        assert!((g - m).abs() <= 1, "x={x}: {g} vs Mesa {m}");
    }
}

#[test]
fn depth_values() {
    // exp_raster 6: stored 24-bit depth for constant-z quads.
    let mut st = state(16, 16);
    st.depth_test = true;
    st.depth_func = CompareFunc::Always;
    let text: Vec<&str> = EXP_RASTER
        .lines()
        .skip_while(|l| !l.starts_with("6. depth"))
        .skip(1)
        .collect();
    let zs = [-1.0f32, -0.5, 0.0, 0.3, 1.0 / 3.0, 0.999, 1.0];
    for (i, z) in zs.iter().enumerate() {
        let mut fb = fb16();
        let v = [(0.0, 0.0), (16.0, 0.0), (16.0, 16.0), (0.0, 16.0)]
            .map(|(x, y)| wv(W, H, x, y, *z, WHITE));
        draw_triangle(&mut fb, &st, &ColorShader, [&v[0], &v[1], &v[2]]);
        draw_triangle(&mut fb, &st, &ColorShader, [&v[0], &v[2], &v[3]]);
        let mesa = text[i]
            .split("stored24=0x")
            .nth(1)
            .unwrap()
            .split_whitespace()
            .next()
            .unwrap();
        assert_eq!(
            format!("{:06x}", fb.depth_raw_at(5, 5).unwrap()),
            mesa,
            "z_ndc {z}"
        );
    }
    assert_eq!(raster::convert::depth_to_fixed(0.25, 24), 0x400000);
    assert_eq!(raster::convert::depth_to_fixed(0.5, 24), 0x800000);
    // glDepthRange(0.25, 0.75)
    st.depth_range = (0.25, 0.75);
    for (z, line) in [(0.0f32, 7), (-1.0, 8)] {
        let mut fb = fb16();
        let v = [(0.0, 0.0), (16.0, 0.0), (16.0, 16.0)].map(|(x, y)| wv(W, H, x, y, z, WHITE));
        draw_triangle(&mut fb, &st, &ColorShader, [&v[0], &v[1], &v[2]]);
        let mesa = text[line]
            .split("-> 0x")
            .nth(1)
            .unwrap()
            .split_whitespace()
            .next()
            .unwrap();
        assert_eq!(format!("{:06x}", fb.depth_raw_at(12, 5).unwrap()), mesa);
    }
    // Sloped depth z_w = x/16 along x.
    st.depth_range = (0.0, 1.0);
    let mut fb = fb16();
    let v = [
        (0.0, 0.0, -1.0),
        (16.0, 0.0, 1.0),
        (16.0, 16.0, 1.0),
        (0.0, 16.0, -1.0),
    ]
    .map(|(x, y, z)| wv(W, H, x, y, z, WHITE));
    draw_triangle(&mut fb, &st, &ColorShader, [&v[0], &v[1], &v[2]]);
    draw_triangle(&mut fb, &st, &ColorShader, [&v[0], &v[2], &v[3]]);
    for (k, x) in (0..16).step_by(3).enumerate() {
        let l = text[10 + k];
        let mesa: i64 = l
            .split("stored=")
            .nth(1)
            .unwrap()
            .split_whitespace()
            .next()
            .unwrap()
            .parse()
            .unwrap();
        let got = fb.depth_raw_at(x, 5).unwrap() as i64;
        assert!((got - mesa).abs() <= 1, "x={x}: {got} vs Mesa {mesa}");
    }
}

#[test]
fn depth_equal_redraw_passes_everywhere() {
    let mut st = state(16, 16);
    st.depth_test = true;
    let mut fb = fb16();
    fb.clear(
        &ClearRequest {
            color: Some([0.0; 4]),
            depth: Some(1.0),
            stencil: None,
        },
        None,
        [true; 4],
    );
    let p = [(0.0, 0.0, -0.3), (16.0, 0.0, 0.7), (0.0, 16.0, -0.1)];
    let v = p.map(|(x, y, z)| wv(W, H, x, y, z, [1.0, 0.0, 0.0, 1.0]));
    draw_triangle(&mut fb, &st, &ColorShader, [&v[0], &v[1], &v[2]]);
    st.depth_func = CompareFunc::Equal;
    let v = p.map(|(x, y, z)| wv(W, H, x, y, z, [0.0, 1.0, 0.0, 1.0]));
    draw_triangle(&mut fb, &st, &ColorShader, [&v[0], &v[1], &v[2]]);
    let (mut n, mut g) = (0, 0);
    for y in 0..16 {
        for x in 0..16 {
            let c = fb.rgba8_at(x, y);
            n += (c[0] != 0 || c[1] != 0) as usize;
            g += (c[1] == 255) as usize;
        }
    }
    assert_eq!(format!("{g}/{n}"), "120/120");
}

#[test]
fn points() {
    let mut st = state(16, 16);
    let mut fb = fb16();
    for (x, y) in [(3.0, 3.0), (7.99, 3.01), (11.5, 3.5)] {
        point(&mut fb, &st, x, y);
    }
    assert_eq!(dump(&fb, 1, 1, 13, 5), mesa_dump(EXP_RASTER, "7a."));
    let mut fb = fb16();
    st.point_size = 2.0;
    point(&mut fb, &st, 3.5, 3.5);
    point(&mut fb, &st, 8.0, 3.0);
    st.point_size = 3.0;
    point(&mut fb, &st, 12.5, 3.5);
    assert_eq!(dump(&fb, 1, 1, 14, 6), mesa_dump(EXP_RASTER, "7b."));
}

#[test]
fn lines() {
    let mut st = state(16, 16);
    let mut fb = fb16();
    line(&mut fb, &st, (1.5, 1.5), (13.5, 1.5));
    line(&mut fb, &st, (1.0, 3.0), (13.0, 3.0));
    line(&mut fb, &st, (1.5, 5.5), (13.5, 9.5));
    assert_eq!(dump(&fb, 0, 0, 15, 10), mesa_dump(EXP_RASTER, "7c."));
    let mut fb = fb16();
    line(&mut fb, &st, (2.5, 1.5), (2.5, 8.5));
    line(&mut fb, &st, (5.5, 8.5), (5.5, 1.5));
    line(&mut fb, &st, (8.2, 1.2), (12.7, 9.9));
    assert_eq!(dump(&fb, 0, 0, 15, 10), mesa_dump(EXP_RASTER, "7d."));
    // Line strip: each segment drawn on its own; the corner pixel is drawn once.
    st.blend = Some(Blend::func(BlendFactor::One, BlendFactor::One));
    let mut fb = fb16();
    let c = [0.25, 0.25, 0.25, 1.0];
    let p = [(1.5, 1.5), (7.5, 1.5), (7.5, 7.5)].map(|(x, y)| wv(W, H, x, y, 0.0, c));
    draw_line(&mut fb, &st, &ColorShader, [&p[0], &p[1]]);
    draw_line(&mut fb, &st, &ColorShader, [&p[1], &p[2]]);
    assert_eq!(dump(&fb, 0, 0, 9, 8), mesa_dump(EXP_RASTER, "7e."));
    assert!((0..16).all(|x| (0..16).all(|y| fb.rgba8_at(x, y)[0] <= 64)));
    st.blend = None;
    st.line_width = 3.0;
    let mut fb = fb16();
    line(&mut fb, &st, (1.5, 4.5), (13.5, 4.5));
    line(&mut fb, &st, (3.5, 8.5), (11.5, 12.5));
    assert_eq!(dump(&fb, 0, 0, 15, 14), mesa_dump(EXP_RASTER, "7f."));
}

#[test]
fn viewport_mapping() {
    // glViewport(3,2,9,7): the NDC square covers x 3..11, y 2..8; NDC (0,0) → pixel (7,5).
    let mut st = state(16, 16);
    st.viewport = Rect {
        x: 3,
        y: 2,
        width: 9,
        height: 7,
    };
    let mut fb = fb16();
    let v = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)].map(|(x, y)| {
        let mut v: raster::Vertex = raster::Vertex {
            clip: [x, y, 0.0, 1.0],
            ..Default::default()
        };
        v.var[..4].copy_from_slice(&WHITE);
        v
    });
    draw_triangle(&mut fb, &st, &ColorShader, [&v[0], &v[1], &v[2]]);
    draw_triangle(&mut fb, &st, &ColorShader, [&v[0], &v[2], &v[3]]);
    assert_eq!(dump(&fb, 0, 0, 15, 10), mesa_dump(EXP_RASTER, "8."));
    let mut fb = fb16();
    let mut p = <raster::Vertex>::default();
    p.var[..4].copy_from_slice(&WHITE);
    draw_point(&mut fb, &st, &ColorShader, &p);
    let lit: Vec<(usize, usize)> = (0..16)
        .flat_map(|y| (0..16).map(move |x| (x, y)))
        .filter(|&(x, y)| fb.rgba8_at(x, y)[0] != 0)
        .collect();
    assert_eq!(lit, vec![(7, 5)]);
}

#[test]
fn facing_and_culling() {
    let mut st = state(16, 16);
    st.cull = Some(CullFace::Back);
    let drawn = |st: &raster::RasterState, p: [(f32, f32); 3]| {
        let mut fb = fb16();
        tri(&mut fb, st, p);
        fb.rgba8_at(4, 4)[0] != 0
    };
    let ccw = [(2.0, 2.0), (12.0, 2.0), (2.0, 12.0)];
    let cw = [(2.0, 2.0), (2.0, 12.0), (12.0, 2.0)];
    assert!(drawn(&st, ccw));
    assert!(!drawn(&st, cw));
    st.front_ccw = false;
    assert!(drawn(&st, cw));
    st.front_ccw = true;
    st.cull = Some(CullFace::FrontAndBack);
    assert!(!drawn(&st, ccw));
    let mut fb = fb16();
    line(&mut fb, &st, (1.0, 14.5), (14.0, 14.5));
    point(&mut fb, &st, 7.5, 8.5);
    assert!(fb.rgba8_at(7, 14)[0] != 0 && fb.rgba8_at(7, 8)[0] != 0);
    st.cull = None;
    assert!(!drawn(&st, [(2.0, 2.0), (12.0, 2.0), (7.0, 2.0)]));
}

#[test]
fn blending_and_depth_clear_match_mesa() {
    let text = include_str!("fixtures/probe_blend_depth_llvmpipe.txt");
    let src = [
        [0.3f32, 0.6, 0.9, 0.5],
        [0.77, 0.11, 0.5, 0.3],
        [1.0, 1.0, 1.0, 0.25],
        [0.2, 0.4, 0.6, 0.8],
    ];
    let dst = [
        [0.7f32, 0.2, 0.1, 0.4],
        [0.5, 0.5, 0.5, 0.5],
        [0.1, 0.9, 0.33, 0.66],
    ];
    use BlendFactor::*;
    let f = [
        (SrcAlpha, OneMinusSrcAlpha),
        (One, One),
        (DstColor, Zero),
        (SrcAlphaSaturate, One),
        (OneMinusDstAlpha, SrcColor),
    ];
    let mut checked = 0;
    for l in text
        .lines()
        .filter(|l| l.starts_with("blend") || l.starts_with("clear"))
    {
        let n: Vec<f64> = l
            .split(|c: char| !(c.is_ascii_digit() || c == '.'))
            .filter(|t| !t.is_empty())
            .map(|t| t.parse().unwrap())
            .collect();
        if l.starts_with("blend") {
            let (a, s, d) = (n[0] as usize, n[1] as usize, n[2] as usize);
            let mut st = state(8, 8);
            st.blend = Some(Blend::func(f[a].0, f[a].1));
            let mut fb = Framebuffer::new(8, 8, ColorFormat::Rgba8, 24, 8);
            fb.clear(
                &ClearRequest {
                    color: Some(dst[d]),
                    ..Default::default()
                },
                None,
                [true; 4],
            );
            let v =
                [(0.0, 0.0), (8.0, 0.0), (8.0, 8.0)].map(|(x, y)| wv(8.0, 8.0, x, y, 0.0, src[s]));
            draw_triangle(&mut fb, &st, &ColorShader, [&v[0], &v[1], &v[2]]);
            let mesa = [n[3] as u8, n[4] as u8, n[5] as u8, n[6] as u8];
            assert_eq!(fb.rgba8_at(5, 3), mesa, "{l}");
            checked += 1;
        } else if l.starts_with("clear") {
            let mut fb = Framebuffer::new(2, 2, ColorFormat::Rgba8, 24, 8);
            fb.clear(
                &ClearRequest {
                    depth: Some(n[0]),
                    ..Default::default()
                },
                None,
                [true; 4],
            );
            assert_eq!(fb.depth_raw_at(1, 1).unwrap() as f64, n[1], "{l}");
            checked += 1;
        }
    }
    assert_eq!(checked, 67);
}

#[test]
fn clear_with_mask_and_scissor() {
    let mut fb = Framebuffer::new(4, 4, ColorFormat::Rgba8, 16, 0);
    fb.clear(
        &ClearRequest {
            color: Some([1.0, 0.5, 0.25, 1.0]),
            depth: Some(0.5),
            stencil: None,
        },
        None,
        [true; 4],
    );
    assert_eq!(fb.rgba8_at(0, 0), [255, 128, 64, 255]);
    assert_eq!(fb.depth_raw_at(3, 3), Some(32768));
    fb.clear(
        &ClearRequest {
            color: Some([0.0; 4]),
            depth: Some(0.0),
            stencil: None,
        },
        Some(Rect {
            x: 1,
            y: 1,
            width: 2,
            height: 10,
        }),
        [true, false, true, false],
    );
    assert_eq!(fb.rgba8_at(0, 0), [255, 128, 64, 255]);
    assert_eq!(fb.rgba8_at(1, 3), [0, 128, 0, 255]);
    assert_eq!(fb.rgba8_at(3, 1), [255, 128, 64, 255]);
    assert_eq!(fb.depth_raw_at(2, 2), Some(0));
    assert_eq!(fb.depth_raw_at(0, 2), Some(32768));
    assert_eq!(
        fb.read_rgba8(Rect {
            x: 2,
            y: 3,
            width: 3,
            height: 1
        }),
        vec![[0, 128, 0, 255], [255, 128, 64, 255], [0; 4]]
    );
}

#[test]
fn points_clip_by_centre_and_overhang_the_viewport() {
    // exp_pointclip (mesa-behaviour.md §4.1): size-5 points centred outside draw nothing; one
    // centred inside near the viewport's edge is drawn whole, 10 of its 25 pixels outside.
    let mut st = state(16, 16);
    st.point_size = 5.0;
    let mut fb = fb16();
    point(&mut fb, &st, -1.0, 8.5);
    point(&mut fb, &st, 8.5, 16.5);
    assert!((0..16).all(|x| (0..16).all(|y| fb.rgba8_at(x, y)[0] == 0)));
    st.viewport = Rect {
        x: 4,
        y: 4,
        width: 8,
        height: 8,
    };
    // glOrtho(0,16,0,16) object (15, 8) → NDC (0.875, 0).
    let mut p: raster::Vertex = raster::Vertex {
        clip: [0.875, 0.0, 0.0, 1.0],
        ..Default::default()
    };
    p.var[..4].copy_from_slice(&WHITE);
    draw_point(&mut fb, &st, &ColorShader, &p);
    let lit: Vec<(usize, usize)> = (0..16)
        .flat_map(|y| (0..16).map(move |x| (x, y)))
        .filter(|&(x, y)| fb.rgba8_at(x, y)[0] != 0)
        .collect();
    assert_eq!(lit.len(), 25);
    assert_eq!(
        lit.iter()
            .filter(|&&(x, y)| !(4..12).contains(&x) || !(4..12).contains(&y))
            .count(),
        10
    );
}
