//! Bad geometry never panics and never draws outside the framebuffer: NaN, infinities,
//! enormous coordinates, w = 0 and negative w, zero-size viewports, scissor boxes outside
//! the framebuffer.

mod common;
use common::ColorShader;
use raster::{draw_line, draw_point, draw_triangle, ColorFormat, Framebuffer, Rect, Vertex};

fn v(x: f32, y: f32, z: f32, w: f32) -> Vertex {
    let mut v = Vertex {
        clip: [x, y, z, w],
        ..Default::default()
    };
    v.var[..4].copy_from_slice(&[1.0, 0.5, f32::NAN, 1.0]);
    v
}

#[test]
fn hostile_vertices_do_not_panic() {
    let vals = [
        0.0,
        1.0,
        -1.0,
        0.5,
        1e-30,
        1e30,
        -1e30,
        3.0e9,
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::NAN,
        f32::MAX,
        f32::MIN_POSITIVE,
    ];
    let mut fb = Framebuffer::new(17, 9, ColorFormat::Rgba8, 24, 8);
    let viewports = [
        Rect {
            x: 0,
            y: 0,
            width: 17,
            height: 9,
        },
        Rect {
            x: 0,
            y: 0,
            width: 0,
            height: 0,
        },
        Rect {
            x: -5,
            y: 3,
            width: 100000,
            height: 3,
        },
        Rect {
            x: i32::MAX / 2,
            y: i32::MIN / 2,
            width: 16384,
            height: 16384,
        },
    ];
    let mut n = 0u64;
    for vp in viewports {
        let mut st = common::state(17, 9);
        st.viewport = vp;
        st.depth_test = true;
        st.point_size = 7.0;
        st.line_width = 5.0;
        for (i, a) in vals.iter().enumerate() {
            for (j, b) in vals.iter().enumerate() {
                let p = v(*a, *b, 0.25, 1.0);
                let q = v(*b, -*a, *a, vals[(i + j) % vals.len()]);
                let r = v(0.3, 0.2, *b, *a);
                draw_triangle(&mut fb, &st, &ColorShader, [&p, &q, &r]);
                draw_triangle(&mut fb, &st, &ColorShader, [&r, &q, &p]);
                draw_line(&mut fb, &st, &ColorShader, [&p, &q]);
                draw_line(&mut fb, &st, &ColorShader, [&q, &r]);
                draw_point(&mut fb, &st, &ColorShader, &q);
                n += 1;
            }
        }
    }
    assert_eq!(n, 4 * 13 * 13);
}

#[test]
fn scissor_outside_framebuffer_draws_nothing() {
    let mut fb = Framebuffer::new(8, 8, ColorFormat::Rgba8, 0, 0);
    let mut st = common::state(8, 8);
    st.scissor = Some(Rect {
        x: 20,
        y: 0,
        width: 5,
        height: 5,
    });
    let a = v(-1.0, -1.0, 0.0, 1.0);
    let b = v(3.0, -1.0, 0.0, 1.0);
    let c = v(-1.0, 3.0, 0.0, 1.0);
    draw_triangle(&mut fb, &st, &ColorShader, [&a, &b, &c]);
    st.scissor = Some(Rect {
        x: 2,
        y: 3,
        width: 2,
        height: 1,
    });
    draw_triangle(&mut fb, &st, &ColorShader, [&a, &b, &c]);
    let lit: Vec<(usize, usize)> = (0..8)
        .flat_map(|y| (0..8).map(move |x| (x, y)))
        .filter(|&(x, y)| fb.rgba8_at(x, y)[0] != 0)
        .collect();
    assert_eq!(lit, vec![(2, 3), (3, 3)]);
}

#[test]
fn float_buffer_keeps_unclamped_colour() {
    let mut fb = Framebuffer::new(4, 4, ColorFormat::RgbaF32, 0, 0);
    let mut st = common::state(4, 4);
    st.clamp_fragment = false;
    let mk = |x: f32, y: f32| {
        let mut p: Vertex = Vertex {
            clip: [x, y, 0.0, 1.0],
            ..Default::default()
        };
        p.var[..4].copy_from_slice(&[1.7, -0.3, 0.5, 2.0]);
        p
    };
    let (a, b, c) = (mk(-1.0, -1.0), mk(3.0, -1.0), mk(-1.0, 3.0));
    draw_triangle(&mut fb, &st, &ColorShader, [&a, &b, &c]);
    assert_eq!(fb.color_at(1, 1), [1.7, -0.3, 0.5, 2.0]);
    st.clamp_fragment = true;
    draw_triangle(&mut fb, &st, &ColorShader, [&a, &b, &c]);
    assert_eq!(fb.color_at(1, 1), [1.0, 0.0, 0.5, 1.0]);
}

#[test]
fn colour_mask_and_depth_mask() {
    let mut fb = Framebuffer::new(4, 4, ColorFormat::Rgba8, 24, 0);
    let req = raster::framebuffer::ClearRequest {
        color: Some([0.0, 0.0, 0.0, 0.0]),
        depth: Some(1.0),
        stencil: None,
    };
    fb.clear(&req, None, [true; 4]);
    let mut st = common::state(4, 4);
    st.depth_test = true;
    st.depth_mask = false;
    st.color_mask = [false, true, false, true];
    let mk = |x: f32, y: f32| {
        let mut p: Vertex = Vertex {
            clip: [x, y, 0.0, 1.0],
            ..Default::default()
        };
        p.var[..4].copy_from_slice(&[1.0, 0.5, 0.25, 1.0]);
        p
    };
    let (a, b, c) = (mk(-1.0, -1.0), mk(3.0, -1.0), mk(-1.0, 3.0));
    draw_triangle(&mut fb, &st, &ColorShader, [&a, &b, &c]);
    assert_eq!(fb.rgba8_at(2, 2), [0, 128, 0, 255]);
    assert_eq!(
        fb.depth_raw_at(2, 2),
        Some(0xFFFFFF),
        "depth mask off: no depth write"
    );
    st.depth_mask = true;
    draw_triangle(&mut fb, &st, &ColorShader, [&a, &b, &c]);
    assert_eq!(fb.depth_raw_at(2, 2), Some(0x800000));
    // Depth test disabled: no depth writes at all (GL 2.1 §4.1.5).
    st.depth_test = false;
    let mut far = [a, b, c];
    for v in &mut far {
        v.clip[2] = 0.9;
    }
    draw_triangle(&mut fb, &st, &ColorShader, [&far[0], &far[1], &far[2]]);
    assert_eq!(fb.depth_raw_at(2, 2), Some(0x800000));
    // GL_LESS against the stored 0.5 rejects the far triangle.
    st.depth_test = true;
    st.color_mask = [true; 4];
    for v in &mut far {
        v.var[..4].copy_from_slice(&[0.0, 0.0, 1.0, 1.0]);
    }
    draw_triangle(&mut fb, &st, &ColorShader, [&far[0], &far[1], &far[2]]);
    assert_eq!(fb.rgba8_at(2, 2), [0, 128, 0, 255]);
}
