//! Ports of the primitive, provoking-vertex, quad-split, clipping, depth, culling, point and line cases
//! (`conformance/cases/{prim,provoking,quad_split,clip,depth,cull,points,lines}_*.c`; GL 2.1 §2.6, §2.12,
//! §2.14.7, §3.3–§3.5, §4.1.6).

use super::harness::{begin, g6, Case};
use gl::*;

// ---- prim.h ----
const PRIM_RING: [[f32; 2]; 8] = [
    [32.3, 3.2],
    [52.1, 11.7],
    [60.6, 31.4],
    [52.3, 51.9],
    [31.7, 60.8],
    [11.2, 52.4],
    [3.4, 32.2],
    [11.6, 11.3],
];
const PRIM_BAND: [[f32; 2]; 8] = [
    [4.3, 10.2],
    [6.1, 52.7],
    [21.7, 6.4],
    [23.2, 57.3],
    [40.2, 9.1],
    [42.6, 54.2],
    [59.4, 7.3],
    [58.3, 55.6],
];
const PRIM_QUADS: [[f32; 2]; 8] = [
    [4.2, 6.3],
    [29.6, 4.1],
    [27.3, 58.2],
    [6.7, 55.4],
    [35.3, 8.6],
    [60.2, 5.2],
    [58.7, 59.3],
    [36.1, 52.2],
];
const PRIM_COLOUR: [[f32; 3]; 8] = [
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [1.0, 1.0, 0.0],
    [0.0, 1.0, 1.0],
    [1.0, 0.0, 1.0],
    [1.0, 0.5, 0.0],
    [0.5, 0.0, 1.0],
];

/// prim_case.
fn prim_case(
    name: &'static str,
    mode: GLenum,
    shade: GLenum,
    geom: &[[f32; 2]; 8],
    count: usize,
    size: f32,
) {
    let mut c = begin(name, 64, 64);
    c.window_ortho();
    c.clear_color(0.0, 0.0, 0.0, 0.0);
    c.clear(GL_COLOR_BUFFER_BIT);
    c.shade_model(shade);
    c.point_size(size);
    c.line_width(size);
    c.begin(mode);
    for i in 0..count {
        c.color_3fv(&PRIM_COLOUR[i]);
        c.vertex_2fv(&geom[i]);
    }
    c.end();
    c.errors("draw");
    c.finish();
}

/// One test per prim_*.c case: `prim_case(argc, argv, mode, shade, geometry, count, size)`.
macro_rules! prim_cases {
    ($($name:ident: $mode:expr, $shade:expr, $geom:expr, $count:expr, $size:expr;)+) => {
        $(
            #[test]
            fn $name() {
                prim_case(stringify!($name), $mode, $shade, &$geom, $count, $size);
            }
        )+
    };
}

prim_cases! {
    prim_line_loop_flat: GL_LINE_LOOP, GL_FLAT, PRIM_RING, 8, 1.0;
    prim_line_loop_smooth: GL_LINE_LOOP, GL_SMOOTH, PRIM_RING, 8, 1.0;
    prim_line_strip_flat: GL_LINE_STRIP, GL_FLAT, PRIM_RING, 8, 1.0;
    prim_line_strip_smooth: GL_LINE_STRIP, GL_SMOOTH, PRIM_RING, 8, 1.0;
    prim_lines_flat: GL_LINES, GL_FLAT, PRIM_RING, 8, 1.0;
    prim_lines_smooth: GL_LINES, GL_SMOOTH, PRIM_RING, 8, 1.0;
    prim_points_flat: GL_POINTS, GL_FLAT, PRIM_RING, 8, 2.0;
    prim_points_smooth: GL_POINTS, GL_SMOOTH, PRIM_RING, 8, 2.0;
    prim_polygon_flat: GL_POLYGON, GL_FLAT, PRIM_RING, 8, 1.0;
    prim_polygon_smooth: GL_POLYGON, GL_SMOOTH, PRIM_RING, 8, 1.0;
    prim_quad_strip_flat: GL_QUAD_STRIP, GL_FLAT, PRIM_BAND, 8, 1.0;
    prim_quad_strip_smooth: GL_QUAD_STRIP, GL_SMOOTH, PRIM_BAND, 8, 1.0;
    prim_quads_flat: GL_QUADS, GL_FLAT, PRIM_QUADS, 8, 1.0;
    prim_quads_smooth: GL_QUADS, GL_SMOOTH, PRIM_QUADS, 8, 1.0;
    prim_triangle_fan_flat: GL_TRIANGLE_FAN, GL_FLAT, PRIM_RING, 8, 1.0;
    prim_triangle_fan_smooth: GL_TRIANGLE_FAN, GL_SMOOTH, PRIM_RING, 8, 1.0;
    prim_triangle_strip_flat: GL_TRIANGLE_STRIP, GL_FLAT, PRIM_BAND, 8, 1.0;
    prim_triangle_strip_smooth: GL_TRIANGLE_STRIP, GL_SMOOTH, PRIM_BAND, 8, 1.0;
    prim_triangles_flat: GL_TRIANGLES, GL_FLAT, PRIM_RING, 6, 1.0;
    prim_triangles_smooth: GL_TRIANGLES, GL_SMOOTH, PRIM_RING, 6, 1.0;
}

// ---- provoking_first_*.c ----
#[test]
fn provoking_first_triangles() {
    let mut c = begin("provoking_first_triangles", 64, 64);
    c.window_ortho();
    c.shade_model(GL_FLAT);
    c.provoking_vertex(GL_FIRST_VERTEX_CONVENTION);
    const V: [[[f32; 2]; 5]; 3] = [
        [
            [2.3, 4.2],
            [19.6, 6.1],
            [10.4, 30.2],
            [3.1, 34.3],
            [19.2, 36.6],
        ],
        [
            [23.2, 4.3],
            [40.7, 5.2],
            [22.6, 30.1],
            [41.3, 33.4],
            [24.1, 60.2],
        ],
        [
            [52.3, 4.2],
            [62.2, 20.3],
            [61.6, 40.1],
            [52.2, 60.4],
            [44.1, 40.6],
        ],
    ];
    const MODES: [GLenum; 3] = [GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN];
    for p in 0..3 {
        c.begin(MODES[p]);
        for i in 0..(if p == 0 { 3 } else { 5 }) {
            c.color_3fv(&PRIM_COLOUR[i + p]);
            c.vertex_2fv(&V[p][i]);
        }
        c.end();
    }
    let mut pv = [0i32; 1];
    c.get_integerv(GL_PROVOKING_VERTEX, &mut pv);
    c.print(format!("GL_PROVOKING_VERTEX: 0x{:04x}\n", pv[0]));
    c.finish();
}

#[test]
fn provoking_first_quads() {
    let mut c = begin("provoking_first_quads", 64, 64);
    c.window_ortho();
    c.shade_model(GL_FLAT);
    c.provoking_vertex(GL_FIRST_VERTEX_CONVENTION);
    c.begin(GL_QUADS);
    for i in 0..8 {
        c.color_3fv(&PRIM_COLOUR[i]);
        c.vertex_2fv(&PRIM_QUADS[i]);
    }
    c.end();
    let mut q = [0u8; 1];
    c.get_booleanv(GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION, &mut q);
    c.print(format!(
        "GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION: {}\n",
        q[0]
    ));
    c.finish();
}

// ---- quad_split.h ----
const QS_POS: [[f32; 2]; 4] = [[6.2, 5.3], [57.4, 7.1], [59.1, 58.3], [4.6, 56.2]];
const QS_COL: [[f32; 3]; 4] = [
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [1.0, 1.0, 1.0],
];

fn qs_setup(name: &'static str) -> Case {
    let mut c = begin(name, 64, 64);
    c.window_ortho();
    c.clear(GL_COLOR_BUFFER_BIT);
    c
}

fn qs_immediate(c: &mut Case, mode: GLenum, order: &[usize]) {
    c.begin(mode);
    for &o in order {
        c.color_3fv(&QS_COL[o]);
        c.vertex_2fv(&QS_POS[o]);
    }
    c.end();
}

#[test]
fn quad_split_immediate() {
    let mut c = qs_setup("quad_split_immediate");
    qs_immediate(&mut c, GL_QUADS, &[0, 1, 2, 3]);
    c.finish();
}

#[test]
fn quad_split_strip() {
    let mut c = qs_setup("quad_split_strip");
    qs_immediate(&mut c, GL_QUAD_STRIP, &[0, 1, 3, 2]);
    c.finish();
}

// ---- clip.h ----
fn clip_case(name: &'static str, v: &[[f32; 4]; 3], row: i32) {
    let mut c = begin(name, 64, 64);
    c.matrix_mode(GL_PROJECTION);
    c.load_identity();
    c.matrix_mode(GL_MODELVIEW);
    c.load_identity();
    c.begin(GL_TRIANGLES);
    c.color_3f(1.0, 0.0, 0.0);
    c.vertex_4fv(&v[0]);
    c.color_3f(0.0, 1.0, 0.0);
    c.vertex_4fv(&v[1]);
    c.color_3f(0.0, 0.0, 1.0);
    c.vertex_4fv(&v[2]);
    c.end();
    for x in (1..64).step_by(7) {
        c.print_pixel(x, row);
    }
    c.finish();
}

/// One test per clip_*.c case built on clip.h: `clip_case(argc, argv, v, row)`.
macro_rules! clip_cases {
    ($($name:ident: $v:expr, $row:expr;)+) => {
        $(
            #[test]
            fn $name() {
                clip_case(stringify!($name), &$v, $row);
            }
        )+
    };
}

clip_cases! {
    clip_bottom: [[-0.9, -2.9, 0.0, 1.0], [0.8, -0.3, 0.0, 1.0], [-0.2, 0.9, 0.0, 1.0]], 3;
    clip_corner: [[-0.9, -0.9, 0.0, 1.0], [2.4, 0.3, 0.0, 1.0], [0.2, 2.2, 0.0, 1.0]], 50;
    clip_far: [[-0.9, -0.9, 2.5, 1.0], [0.9, -0.7, -0.5, 1.0], [0.0, 0.9, 0.2, 1.0]], 20;
    clip_homogeneous_w: [[-5.4, -1.6, 0.0, 2.0], [1.8, -1.2, 0.0, 2.0], [0.6, 1.8, 0.0, 2.0]], 20;
    clip_left: [[-2.7, -0.8, 0.0, 1.0], [0.9, -0.6, 0.0, 1.0], [0.3, 0.9, 0.0, 1.0]], 20;
    clip_near: [[-0.9, -0.9, -3.0, 1.0], [0.9, -0.7, 0.5, 1.0], [0.0, 0.9, 0.2, 1.0]], 20;
    clip_right: [[-0.8, -0.7, 0.0, 1.0], [3.1, 0.1, 0.0, 1.0], [-0.5, 0.85, 0.0, 1.0]], 30;
    clip_top: [[-0.85, -0.9, 0.0, 1.0], [0.9, -0.8, 0.0, 1.0], [0.1, 2.6, 0.0, 1.0]], 60;
}

#[test]
fn clip_near_perspective() {
    let mut c = begin("clip_near_perspective", 64, 64);
    c.matrix_mode(GL_PROJECTION);
    c.load_identity();
    c.frustum(-0.5, 0.5, -0.5, 0.5, 1.0, 30.0);
    c.matrix_mode(GL_MODELVIEW);
    c.load_identity();
    c.begin(GL_TRIANGLES);
    c.color_3f(1.0, 0.0, 0.0);
    c.vertex_3f(-3.0, -1.5, -6.0);
    c.color_3f(0.0, 1.0, 0.0);
    c.vertex_3f(3.0, -1.2, -5.0);
    c.color_3f(0.0, 0.0, 1.0);
    c.vertex_3f(0.2, -0.6, 2.0);
    c.end();
    for y in (1..64).step_by(9) {
        c.print_pixel(32, y);
    }
    c.finish();
}

#[test]
fn clip_all_planes() {
    let mut c = begin("clip_all_planes", 64, 64);
    c.enable(GL_DEPTH_TEST);
    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    c.begin(GL_TRIANGLES);
    c.color_3f(1.0, 0.0, 0.0);
    c.vertex_3f(-6.0, -5.0, -3.0);
    c.color_3f(0.0, 1.0, 0.0);
    c.vertex_3f(7.0, -4.0, 1.0);
    c.color_3f(0.0, 0.0, 1.0);
    c.vertex_3f(0.5, 6.0, 3.0);
    c.end();
    c.shade_model(GL_FLAT);
    c.translate_f(0.0, 0.0, -0.5);
    c.begin(GL_TRIANGLES);
    c.color_3f(1.0, 1.0, 0.0);
    c.vertex_3f(-4.0, 0.2, 0.0);
    c.color_3f(0.0, 1.0, 1.0);
    c.vertex_3f(4.0, -0.3, 0.0);
    c.color_3f(1.0, 0.0, 1.0);
    c.vertex_3f(0.5, 0.5, 0.0);
    c.end();
    for y in (2..64).step_by(10) {
        c.print_pixel(y, y);
    }
    c.finish();
}

// ---- depth.h ----
fn depth_ramp(c: &mut Case, y0: f32, y1: f32) {
    c.begin(GL_TRIANGLE_STRIP);
    c.vertex_3f(-1.0, y0, -1.0);
    c.vertex_3f(1.0, y0, 1.0);
    c.vertex_3f(-1.0, y1, -1.0);
    c.vertex_3f(1.0, y1, 1.0);
    c.end();
}

fn read_depth_uint(c: &mut Case, x: i32, y: i32) -> u32 {
    let mut z = [0u8; 4];
    c.read_pixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &mut z);
    u32::from_ne_bytes(z)
}

fn read_depth_float(c: &mut Case, x: i32, y: i32) -> f32 {
    let mut z = [0u8; 4];
    c.read_pixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &mut z);
    f32::from_ne_bytes(z)
}

fn depth_case(name: &'static str, func: GLenum) {
    let mut c = begin(name, 64, 64);
    c.enable(GL_DEPTH_TEST);
    c.clear_depth(1.0);
    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    c.color_3f(1.0, 0.0, 0.0);
    depth_ramp(&mut c, -1.0, 1.0);
    c.depth_func(func);
    c.color_3f(0.0, 1.0, 0.0);
    c.begin(GL_TRIANGLE_STRIP);
    c.vertex_3f(-1.0, -0.5, 0.0);
    c.vertex_3f(1.0, -0.5, 0.0);
    c.vertex_3f(-1.0, 0.5, 0.0);
    c.vertex_3f(1.0, 0.5, 0.0);
    c.end();
    c.color_3f(0.0, 0.0, 1.0);
    depth_ramp(&mut c, 0.5, 1.0);
    c.color_3f(1.0, 1.0, 1.0);
    c.begin(GL_TRIANGLE_STRIP);
    c.vertex_3f(-1.0, -1.0, 1.0);
    c.vertex_3f(0.0, -1.0, 1.0);
    c.vertex_3f(-1.0, -0.75, 1.0);
    c.vertex_3f(0.0, -0.75, 1.0);
    c.end();
    let mut f = [0i32; 1];
    c.get_integerv(GL_DEPTH_FUNC, &mut f);
    c.print(format!("GL_DEPTH_FUNC: 0x{:04x}\n", f[0]));
    for x in (1..64).step_by(9) {
        let z = read_depth_uint(&mut c, x, 32);
        c.print(format!("depth at {x},32: 0x{z:08x}\n"));
    }
    c.finish();
}

/// One test per depth_func_*.c case: `depth_case(argc, argv, func)`.
macro_rules! depth_cases {
    ($($name:ident: $func:expr;)+) => {
        $(
            #[test]
            fn $name() {
                depth_case(stringify!($name), $func);
            }
        )+
    };
}

depth_cases! {
    depth_func_always: GL_ALWAYS;
    depth_func_equal: GL_EQUAL;
    depth_func_gequal: GL_GEQUAL;
    depth_func_greater: GL_GREATER;
    depth_func_lequal: GL_LEQUAL;
    depth_func_less: GL_LESS;
    depth_func_never: GL_NEVER;
    depth_func_notequal: GL_NOTEQUAL;
}

#[test]
fn depth_range() {
    const RANGES: [[f64; 2]; 4] = [[0.0, 1.0], [0.25, 0.75], [1.0, 0.0], [0.5, 0.5]];
    let mut c = begin("depth_range", 32, 32);
    c.enable(GL_DEPTH_TEST);
    c.depth_func(GL_ALWAYS);
    for (r, range) in RANGES.iter().enumerate() {
        c.depth_range(range[0], range[1]);
        let mut dr = [0f32; 2];
        c.get_floatv(GL_DEPTH_RANGE, &mut dr);
        c.print(format!("GL_DEPTH_RANGE {} {}\n", g6(dr[0]), g6(dr[1])));
        c.clear(GL_DEPTH_BUFFER_BIT);
        c.begin(GL_TRIANGLE_STRIP);
        c.color_3f(r as f32 / 3.0, 1.0, 0.0);
        c.vertex_3f(-1.0, -1.0, -1.0);
        c.vertex_3f(1.0, -1.0, 1.0);
        c.vertex_3f(-1.0, 1.0, -1.0);
        c.vertex_3f(1.0, 1.0, 1.0);
        c.end();
        for x in (0..32).step_by(8) {
            let zi = read_depth_uint(&mut c, x, 16);
            let zf = read_depth_float(&mut c, x, 16);
            c.print(format!(
                "  x {x:2}: depth uint 0x{zi:08x} float {:.7}\n",
                f64::from(zf)
            ));
        }
    }
    c.finish();
}

// ---- cull.h ----
fn cull_scene(c: &mut Case) {
    c.begin(GL_TRIANGLES);
    c.color_3f(1.0, 0.0, 0.0);
    c.vertex_2f(-0.9, -0.8);
    c.color_3f(0.0, 1.0, 0.0);
    c.vertex_2f(-0.1, -0.7);
    c.color_3f(0.0, 0.0, 1.0);
    c.vertex_2f(-0.5, 0.6);
    c.color_3f(1.0, 1.0, 0.0);
    c.vertex_2f(0.1, -0.7);
    c.color_3f(0.0, 1.0, 1.0);
    c.vertex_2f(0.5, 0.6);
    c.color_3f(1.0, 0.0, 1.0);
    c.vertex_2f(0.9, -0.8);
    c.end();
    c.begin(GL_LINES);
    c.color_3f(1.0, 1.0, 1.0);
    c.vertex_2f(-0.9, 0.85);
    c.vertex_2f(0.9, 0.8);
    c.end();
    c.point_size(3.0);
    c.begin(GL_POINTS);
    c.color_3f(1.0, 0.5, 0.0);
    c.vertex_2f(0.02, 0.4);
    c.end();
    let (mut mode, mut face) = ([0i32; 1], [0i32; 1]);
    c.get_integerv(GL_CULL_FACE_MODE, &mut mode);
    c.get_integerv(GL_FRONT_FACE, &mut face);
    let enabled = c.is_enabled(GL_CULL_FACE);
    c.print(format!(
        "GL_CULL_FACE {enabled} GL_CULL_FACE_MODE 0x{:04x} GL_FRONT_FACE 0x{:04x}\n",
        mode[0], face[0]
    ));
}

#[test]
fn cull_back() {
    let mut c = begin("cull_back", 64, 64);
    c.enable(GL_CULL_FACE);
    cull_scene(&mut c);
    c.finish();
}

#[test]
fn cull_front_face_cw() {
    let mut c = begin("cull_front_face_cw", 64, 64);
    c.enable(GL_CULL_FACE);
    c.front_face(GL_CW);
    cull_scene(&mut c);
    c.finish();
}

#[test]
fn cull_front_and_back() {
    let mut c = begin("cull_front_and_back", 64, 64);
    c.enable(GL_CULL_FACE);
    c.cull_face(GL_FRONT_AND_BACK);
    cull_scene(&mut c);
    c.finish();
}

// ---- points and lines ----
#[test]
fn points_sizes_integer() {
    let mut c = begin("points_sizes_integer", 64, 32);
    c.window_ortho();
    for s in 1..=5i32 {
        c.point_size(s as f32);
        c.begin(GL_POINTS);
        c.color_3f(1.0, s as f32 / 5.0, 0.0);
        c.vertex_2f(6.0 + (11 * (s - 1)) as f32, 8.0);
        c.color_3f(0.0, s as f32 / 5.0, 1.0);
        c.vertex_2f(6.0 + (11 * (s - 1)) as f32, 22.0);
        c.end();
    }
    c.finish();
}

#[test]
fn points_size_rounding() {
    const SIZES: [f32; 8] = [0.3, 1.5, 1.51, 2.5, 2.6, 3.49, 3.5, 4.5];
    let mut c = begin("points_size_rounding", 96, 16);
    c.window_ortho();
    c.color_3f(1.0, 1.0, 1.0);
    for (i, &s) in SIZES.iter().enumerate() {
        c.point_size(s);
        let mut q = [0f32; 1];
        c.get_floatv(GL_POINT_SIZE, &mut q);
        c.print(format!("GL_POINT_SIZE {}\n", g6(q[0])));
        c.begin(GL_POINTS);
        c.vertex_2f(6.3 + (11 * i as i32) as f32, 8.2);
        c.end();
    }
    let (mut range, mut gran) = ([0f32; 2], [0f32; 1]);
    c.get_floatv(GL_POINT_SIZE_RANGE, &mut range);
    c.get_floatv(GL_POINT_SIZE_GRANULARITY, &mut gran);
    c.print(format!(
        "GL_POINT_SIZE_RANGE {} {} granularity {}\n",
        g6(range[0]),
        g6(range[1]),
        g6(gran[0])
    ));
    c.finish();
}

#[test]
fn lines_widths() {
    let mut c = begin("lines_widths", 64, 64);
    c.window_ortho();
    for w in 1..=4i32 {
        c.line_width(w as f32);
        c.begin(GL_LINES);
        c.color_3f(1.0, w as f32 / 4.0, 0.0);
        let k = (7 * (w - 1)) as f32;
        c.vertex_2f(3.3, 4.2 + k);
        c.vertex_2f(30.6, 7.7 + k);
        c.color_3f(0.0, w as f32 / 4.0, 1.0);
        c.vertex_2f(36.2 + k, 3.4);
        c.vertex_2f(39.1 + k, 29.6);
        c.end();
    }
    c.line_width(2.5);
    let mut q = [0f32; 1];
    c.get_floatv(GL_LINE_WIDTH, &mut q);
    c.print(format!("GL_LINE_WIDTH {}\n", g6(q[0])));
    c.begin(GL_LINES);
    c.color_3f(1.0, 1.0, 1.0);
    c.vertex_2f(4.1, 40.3);
    c.vertex_2f(58.3, 58.2);
    c.end();
    c.finish();
}

// ---- vertex arrays (quad_split_drawarrays.c, quad_split_drawelements.c) ----
fn qs_arrays(c: &mut Case) {
    c.enable_client_state(GL_VERTEX_ARRAY);
    c.enable_client_state(GL_COLOR_ARRAY);
    let pos: Vec<f32> = QS_POS.iter().flatten().copied().collect();
    let col: Vec<f32> = QS_COL.iter().flatten().copied().collect();
    c.vertex_pointer(2, GL_FLOAT, 0, ArraySource::from_f32(&pos));
    c.color_pointer(3, GL_FLOAT, 0, ArraySource::from_f32(&col));
}

#[test]
fn quad_split_drawarrays() {
    let mut c = qs_setup("quad_split_drawarrays");
    qs_arrays(&mut c);
    c.draw_arrays(GL_QUADS, 0, 4);
    c.finish();
}

#[test]
fn quad_split_drawelements() {
    const IDX: [u8; 4] = [0, 1, 2, 3];
    let mut c = qs_setup("quad_split_drawelements");
    qs_arrays(&mut c);
    c.draw_elements(GL_QUADS, 4, GL_UNSIGNED_BYTE, &IDX);
    c.finish();
}

// ---- perspective, scissor, line ends, fill rule ----
#[test]
fn persp_colour() {
    let mut c = begin("persp_colour", 64, 64);
    c.matrix_mode(GL_PROJECTION);
    c.load_identity();
    c.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
    c.matrix_mode(GL_MODELVIEW);
    c.load_identity();
    c.begin(GL_TRIANGLES);
    c.color_3f(1.0, 0.0, 0.0);
    c.vertex_3f(-0.9, -0.9, -1.1);
    c.color_3f(0.0, 1.0, 0.0);
    c.vertex_3f(8.0, -8.0, -9.5);
    c.color_3f(0.0, 0.0, 1.0);
    c.vertex_3f(-0.2, 0.9, -1.2);
    c.end();
    for x in (2..64).step_by(6) {
        c.print_pixel(x, 10);
    }
    c.finish();
}

#[test]
fn scissor_points_lines() {
    let mut c = begin("scissor_points_lines", 32, 32);
    c.viewport(4, 4, 24, 24);
    c.enable(GL_SCISSOR_TEST);
    c.scissor(2, 2, 20, 26);
    c.point_size(5.0);
    c.begin(GL_POINTS);
    c.color_3f(1.0, 0.0, 0.0);
    c.vertex_2f(-0.95, -0.95);
    c.color_3f(0.0, 1.0, 0.0);
    c.vertex_2f(0.95, 0.1);
    c.end();
    c.line_width(3.0);
    c.begin(GL_LINES);
    c.color_3f(0.0, 0.0, 1.0);
    c.vertex_2f(-1.2, 0.6);
    c.vertex_2f(1.2, 0.4);
    c.end();
    c.finish();
}

fn covered(c: &mut Case, x: i32, y: i32) -> u8 {
    let mut p = [0u8; 4];
    c.read_pixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &mut p);
    u8::from(p[0] > 0)
}

#[test]
fn lines_endpoints() {
    let mut c = begin("lines_endpoints", 32, 32);
    c.window_ortho();
    c.begin(GL_LINES);
    let lines: [([f32; 3], [f32; 2], [f32; 2]); 7] = [
        ([1.0, 0.0, 0.0], [1.5, 1.5], [13.5, 1.5]),
        ([0.0, 1.0, 0.0], [20.5, 8.5], [20.5, 1.5]),
        ([0.0, 0.0, 1.0], [13.5, 4.5], [1.5, 4.5]),
        ([1.0, 1.0, 0.0], [24.5, 1.5], [24.5, 9.5]),
        ([1.0, 0.0, 1.0], [2.0, 12.0], [14.0, 18.0]),
        ([0.0, 1.0, 1.0], [3.5, 28.5], [15.5, 16.5]),
        ([1.0, 1.0, 1.0], [28.2, 12.3], [28.2, 12.3]),
    ];
    for (col, a, b) in lines {
        c.color_3f(col[0], col[1], col[2]);
        c.vertex_2f(a[0], a[1]);
        c.vertex_2f(b[0], b[1]);
    }
    c.end();
    for x in 0..15 {
        let v = covered(&mut c, x, 1);
        c.print(format!("{v}"));
    }
    c.print(" <- row 1\n");
    c.finish();
}

fn square(c: &mut Case, x0: f32, y0: f32, x1: f32, y1: f32) {
    c.begin(GL_TRIANGLES);
    c.vertex_2f(x0, y0);
    c.vertex_2f(x1, y0);
    c.vertex_2f(x1, y1);
    c.vertex_2f(x0, y0);
    c.vertex_2f(x1, y1);
    c.vertex_2f(x0, y1);
    c.end();
}

#[test]
fn fill_rule_half_integer_squares() {
    let mut c = begin("fill_rule_half_integer_squares", 32, 32);
    c.window_ortho();
    c.color_3f(1.0, 1.0, 1.0);
    square(&mut c, 2.5, 2.5, 6.5, 6.5);
    c.color_3f(1.0, 0.0, 0.0);
    square(&mut c, 9.5, 2.5, 10.5, 3.5);
    c.color_3f(0.0, 1.0, 0.0);
    square(&mut c, 13.5, 2.5, 20.5, 12.5);
    c.color_3f(0.0, 0.0, 1.0);
    square(&mut c, 2.0, 16.0, 9.0, 23.0);
    c.color_3f(1.0, 1.0, 0.0);
    square(&mut c, 12.25, 16.75, 19.75, 27.25);
    for y in 1..8 {
        c.print(format!("row {y}:"));
        for x in 1..8 {
            let v = covered(&mut c, x, y);
            c.print(format!(" {v}"));
        }
        c.print("\n");
    }
    c.finish();
}

#[test]
fn persp_depth_linear() {
    let mut c = begin("persp_depth_linear", 64, 64);
    c.matrix_mode(GL_PROJECTION);
    c.load_identity();
    super::glu::perspective(&mut c, 60.0, 1.0, 1.0, 20.0);
    c.matrix_mode(GL_MODELVIEW);
    c.load_identity();
    c.enable(GL_DEPTH_TEST);
    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    c.begin(GL_TRIANGLE_STRIP);
    c.color_3f(1.0, 1.0, 1.0);
    c.vertex_3f(-1.3, -1.0, -1.5);
    c.color_3f(1.0, 1.0, 1.0);
    c.vertex_3f(1.3, -1.0, -1.5);
    c.color_3f(0.0, 0.0, 0.0);
    c.vertex_3f(-1.3, -1.0, -15.0);
    c.color_3f(0.0, 0.0, 0.0);
    c.vertex_3f(1.3, -1.0, -15.0);
    c.end();
    for y in (1..32).step_by(3) {
        let z = read_depth_uint(&mut c, 32, y);
        let mut p = [0u8; 4];
        c.read_pixels(32, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &mut p);
        c.print(format!("y {y:2}: depth 0x{z:08x} colour {}\n", p[0]));
    }
    c.finish();
}

#[test]
fn cull_front() {
    let mut c = begin("cull_front", 64, 64);
    c.enable(GL_CULL_FACE);
    c.cull_face(GL_FRONT);
    cull_scene(&mut c);
    c.finish();
}

#[test]
fn cull_none() {
    let mut c = begin("cull_none", 64, 64);
    cull_scene(&mut c);
    c.finish();
}

#[test]
fn cull_mirrored_modelview_y() {
    let mut c = begin("cull_mirrored_modelview_y", 64, 64);
    c.scale_f(1.0, -1.0, 1.0);
    c.front_face(GL_CW);
    c.enable(GL_CULL_FACE);
    cull_scene(&mut c);
    c.finish();
}

#[test]
fn cull_mirrored_projection() {
    let mut c = begin("cull_mirrored_projection", 64, 64);
    c.matrix_mode(GL_PROJECTION);
    c.scale_f(-1.0, 1.0, 1.0);
    c.matrix_mode(GL_MODELVIEW);
    c.enable(GL_CULL_FACE);
    cull_scene(&mut c);
    c.finish();
}

#[test]
fn cull_polygon_mode_quads() {
    let mut c = begin("cull_polygon_mode_quads", 64, 64);
    c.enable(GL_CULL_FACE);
    c.begin(GL_QUADS);
    c.color_3f(1.0, 0.0, 0.0);
    c.vertex_2f(-0.9, -0.9);
    c.vertex_2f(-0.1, -0.9);
    c.vertex_2f(-0.1, -0.1);
    c.vertex_2f(-0.9, -0.1);
    c.color_3f(0.0, 1.0, 0.0);
    c.vertex_2f(0.1, -0.9);
    c.vertex_2f(0.1, -0.1);
    c.vertex_2f(0.9, -0.1);
    c.vertex_2f(0.9, -0.9);
    c.end();
    c.begin(GL_QUAD_STRIP);
    c.color_3f(0.0, 0.0, 1.0);
    c.vertex_2f(-0.9, 0.1);
    c.vertex_2f(-0.9, 0.5);
    c.vertex_2f(-0.4, 0.1);
    c.vertex_2f(-0.4, 0.5);
    c.vertex_2f(0.1, 0.1);
    c.vertex_2f(0.1, 0.5);
    c.end();
    c.begin(GL_POLYGON);
    c.color_3f(1.0, 1.0, 0.0);
    c.vertex_2f(0.3, 0.9);
    c.vertex_2f(0.9, 0.9);
    c.vertex_2f(0.9, 0.6);
    c.vertex_2f(0.3, 0.6);
    c.end();
    c.begin(GL_TRIANGLE_STRIP);
    c.color_3f(0.0, 1.0, 1.0);
    c.vertex_2f(-0.9, 0.6);
    c.vertex_2f(-0.9, 0.9);
    c.vertex_2f(-0.5, 0.6);
    c.vertex_2f(-0.5, 0.9);
    c.vertex_2f(-0.1, 0.6);
    c.end();
    c.finish();
}

#[test]
fn provoking_first_lines_polygon() {
    let mut c = begin("provoking_first_lines_polygon", 64, 64);
    c.window_ortho();
    c.shade_model(GL_FLAT);
    c.provoking_vertex(GL_FIRST_VERTEX_CONVENTION);
    c.begin(GL_LINE_STRIP);
    for (i, col) in PRIM_COLOUR.iter().enumerate().take(4) {
        c.color_3fv(col);
        c.vertex_2f(3.3 + 9.1 * i as f32, 5.2 + (i & 1) as f32 * 20.4);
    }
    c.end();
    c.begin(GL_POLYGON);
    for i in 0..5 {
        c.color_3fv(&PRIM_COLOUR[i + 3]);
        let a = i as f32 * 1.2566;
        c.vertex_2f(44.3 + 16.2 * a.cos(), 44.1 + 16.3 * a.sin());
    }
    c.end();
    c.finish();
}

#[test]
fn quad_split_flat() {
    let mut c = qs_setup("quad_split_flat");
    c.shade_model(GL_FLAT);
    qs_immediate(&mut c, GL_QUADS, &[0, 1, 2, 3]);
    c.finish();
}

#[test]
fn quad_split_polygon() {
    let mut c = qs_setup("quad_split_polygon");
    qs_immediate(&mut c, GL_POLYGON, &[1, 2, 3, 0]);
    c.finish();
}

#[test]
fn quad_split_drawarrays_polygon() {
    const POS: [[f32; 2]; 6] = [
        [3.2, 4.1],
        [28.6, 3.3],
        [30.1, 28.4],
        [16.2, 30.3],
        [2.6, 22.2],
        [1.0, 12.0],
    ];
    const COL: [[f32; 3]; 6] = [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [1.0, 1.0, 1.0],
        [1.0, 0.0, 1.0],
        [0.0, 1.0, 1.0],
    ];
    let idx: Vec<u8> = [0u16, 1, 2, 3, 4, 5]
        .iter()
        .flat_map(|i| i.to_ne_bytes())
        .collect();
    let mut c = begin("quad_split_drawarrays_polygon", 64, 64);
    c.window_ortho();
    c.enable_client_state(GL_VERTEX_ARRAY);
    c.enable_client_state(GL_COLOR_ARRAY);
    let pos: Vec<f32> = POS.iter().flatten().copied().collect();
    let col: Vec<f32> = COL.iter().flatten().copied().collect();
    c.vertex_pointer(2, GL_FLOAT, 0, ArraySource::from_f32(&pos));
    c.color_pointer(3, GL_FLOAT, 0, ArraySource::from_f32(&col));
    c.draw_arrays(GL_POLYGON, 0, 6);
    c.translate_f(32.0, 0.0, 0.0);
    c.draw_elements(GL_POLYGON, 6, GL_UNSIGNED_SHORT, &idx);
    c.translate_f(-32.0, 32.0, 0.0);
    c.draw_arrays(GL_QUAD_STRIP, 0, 4);
    c.translate_f(32.0, 0.0, 0.0);
    c.draw_elements(GL_QUAD_STRIP, 4, GL_UNSIGNED_SHORT, &idx);
    c.finish();
}

// ---- arrays_modes.h ----
const AM_MODES: [GLenum; 10] = [
    GL_POINTS,
    GL_LINES,
    GL_LINE_STRIP,
    GL_LINE_LOOP,
    GL_TRIANGLES,
    GL_TRIANGLE_STRIP,
    GL_TRIANGLE_FAN,
    GL_QUADS,
    GL_QUAD_STRIP,
    GL_POLYGON,
];
const AM_RING: [[f32; 2]; 8] = [
    [16.2, 1.6],
    [26.1, 5.8],
    [30.3, 15.7],
    [26.2, 25.9],
    [15.8, 30.4],
    [5.6, 26.2],
    [1.7, 16.1],
    [5.8, 5.7],
];
const AM_BAND: [[f32; 2]; 8] = [
    [2.2, 5.1],
    [3.1, 26.3],
    [10.8, 3.2],
    [11.6, 28.7],
    [20.1, 4.6],
    [21.3, 27.1],
    [29.7, 3.6],
    [29.2, 27.8],
];
const AM_QUADS: [[f32; 2]; 8] = [
    [2.1, 3.2],
    [14.8, 2.1],
    [13.7, 29.1],
    [3.4, 27.7],
    [17.6, 4.3],
    [30.1, 2.6],
    [29.4, 29.6],
    [18.1, 26.1],
];

/// am_case: every mode from vertex arrays in a 4×3 grid of 32×32 cells.
fn am_case(name: &'static str, shade: GLenum, elements: bool) {
    let idx: Vec<u8> = (0u16..8).flat_map(|i| i.to_ne_bytes()).collect();
    let mut c = begin(name, 128, 96);
    c.window_ortho();
    c.shade_model(shade);
    c.point_size(2.0);
    c.enable_client_state(GL_VERTEX_ARRAY);
    c.enable_client_state(GL_COLOR_ARRAY);
    // am_colour holds the same values as prim_colour.
    let col: Vec<f32> = PRIM_COLOUR.iter().flatten().copied().collect();
    c.color_pointer(3, GL_FLOAT, 0, ArraySource::from_f32(&col));
    for (m, &mode) in AM_MODES.iter().enumerate() {
        let geom = if mode == GL_TRIANGLE_STRIP || mode == GL_QUAD_STRIP {
            &AM_BAND
        } else if mode == GL_QUADS {
            &AM_QUADS
        } else {
            &AM_RING
        };
        let count = if mode == GL_TRIANGLES { 6 } else { 8 };
        let pos: Vec<f32> = geom.iter().flatten().copied().collect();
        c.vertex_pointer(2, GL_FLOAT, 0, ArraySource::from_f32(&pos));
        c.load_identity();
        c.translate_f(32.0 * (m % 4) as f32, 32.0 * (m / 4) as f32, 0.0);
        if elements {
            c.draw_elements(mode, count, GL_UNSIGNED_SHORT, &idx);
        } else {
            c.draw_arrays(mode, 0, count);
        }
    }
    c.errors("arrays");
    c.finish();
}

#[test]
fn arrays_drawarrays_modes_flat() {
    am_case("arrays_drawarrays_modes_flat", GL_FLAT, false);
}

#[test]
fn arrays_drawarrays_modes_smooth() {
    am_case("arrays_drawarrays_modes_smooth", GL_SMOOTH, false);
}

#[test]
fn arrays_drawelements_modes_flat() {
    am_case("arrays_drawelements_modes_flat", GL_FLAT, true);
}

#[test]
fn arrays_drawelements_modes_smooth() {
    am_case("arrays_drawelements_modes_smooth", GL_SMOOTH, true);
}

#[test]
fn points_sizes_half_integer() {
    let mut c = begin("points_sizes_half_integer", 64, 32);
    c.window_ortho();
    for s in 1..=5i32 {
        c.point_size(s as f32);
        c.begin(GL_POINTS);
        c.color_3f(1.0, s as f32 / 5.0, 0.0);
        c.vertex_2f(6.5 + (11 * (s - 1)) as f32, 8.5);
        c.color_3f(0.0, s as f32 / 5.0, 1.0);
        c.vertex_2f(6.25 + (11 * (s - 1)) as f32, 22.75);
        c.end();
    }
    c.finish();
}

#[test]
fn clip_points_lines() {
    let mut c = begin("clip_points_lines", 64, 64);
    c.viewport(8, 8, 48, 48);
    c.point_size(5.0);
    c.begin(GL_POINTS);
    c.color_3f(1.0, 0.0, 0.0);
    c.vertex_2f(-1.05, 0.2);
    c.color_3f(0.0, 1.0, 0.0);
    c.vertex_2f(-0.97, -0.3);
    c.color_3f(0.0, 0.0, 1.0);
    c.vertex_2f(0.98, 0.98);
    c.end();
    c.begin(GL_LINES);
    c.color_3f(1.0, 1.0, 0.0);
    c.vertex_2f(-1.5, -0.8);
    c.color_3f(0.0, 1.0, 1.0);
    c.vertex_2f(1.7, -0.6);
    c.color_3f(1.0, 0.0, 1.0);
    c.vertex_3f(0.1, -1.2, 0.0);
    c.color_3f(1.0, 1.0, 1.0);
    c.vertex_3f(0.3, 1.4, 1.8);
    c.end();
    c.finish();
}
