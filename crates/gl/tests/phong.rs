//! GL_WIN_phong_shading: state plumbing, and the point of the method measured — a coarse
//! sphere lit per pixel is closer to a finely tessellated Gouraud sphere than the same coarse
//! sphere under Gouraud shading.

use gl::*;

fn sphere(c: &mut Context, r: f32, slices: i32, stacks: i32) {
    use std::f32::consts::PI;
    for i in 0..stacks {
        let t0 = PI * i as f32 / stacks as f32 - PI / 2.0;
        let t1 = PI * (i + 1) as f32 / stacks as f32 - PI / 2.0;
        c.begin(GL_TRIANGLE_STRIP);
        for j in 0..=slices {
            let p = 2.0 * PI * j as f32 / slices as f32;
            for t in [t1, t0] {
                let (x, y, z) = (t.cos() * p.cos(), t.sin(), t.cos() * p.sin());
                c.normal_3f(x, y, z);
                c.vertex_3f(r * x, r * y, r * z);
            }
        }
        c.end();
    }
}

fn render(shade: GLenum, tess: i32) -> Vec<u8> {
    let n = 128;
    let mut c = Context::new(n, n);
    c.matrix_mode(GL_PROJECTION);
    c.frustum(-1.0, 1.0, -1.0, 1.0, 2.0, 10.0);
    c.matrix_mode(GL_MODELVIEW);
    c.translate_f(0.0, 0.0, -4.0);
    c.enable(GL_DEPTH_TEST);
    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.light_fv(GL_LIGHT0, GL_POSITION, &[1.5, 1.0, 1.5, 1.0]);
    c.material_fv(GL_FRONT, GL_SPECULAR, &[1.0; 4]);
    c.material_f(GL_FRONT, GL_SHININESS, 40.0);
    c.shade_model(shade);
    sphere(&mut c, 1.3, tess, tess);
    assert_eq!(c.get_error(), GL_NO_ERROR);
    let mut px = vec![0u8; n * n * 4];
    c.read_pixels(0, 0, n as i32, n as i32, GL_RGB, GL_UNSIGNED_BYTE, &mut px);
    px.truncate(n * n * 3);
    px
}

/// Mean absolute per-channel error over pixels covered by both images.
fn error(a: &[u8], b: &[u8]) -> f64 {
    let (mut sum, mut n) = (0u64, 0u64);
    for (pa, pb) in a.chunks(3).zip(b.chunks(3)) {
        if pa.iter().all(|&c| c == 0) || pb.iter().all(|&c| c == 0) {
            continue;
        }
        for k in 0..3 {
            sum += (pa[k] as i64 - pb[k] as i64).unsigned_abs();
            n += 1;
        }
    }
    sum as f64 / n as f64
}

#[test]
fn phong_10x10_is_closer_to_a_fine_sphere_than_gouraud_10x10() {
    let truth = render(GL_SMOOTH, 200);
    let gouraud = error(&render(GL_SMOOTH, 10), &truth);
    let phong = error(&render(GL_PHONG_WIN, 10), &truth);
    eprintln!("mean error vs 200x200 Gouraud: Gouraud 10x10 {gouraud:.3}, Phong 10x10 {phong:.3}");
    assert!(phong < gouraud * 0.5, "phong {phong} gouraud {gouraud}");
}

#[test]
fn phong_state_is_queryable() {
    let mut c = Context::new(4, 4);
    c.shade_model(GL_PHONG_WIN);
    c.hint(GL_PHONG_HINT_WIN, GL_NICEST);
    assert_eq!(c.get_error(), GL_NO_ERROR);
    let mut v = [0i32];
    c.get_integerv(GL_SHADE_MODEL, &mut v);
    assert_eq!(v[0] as GLenum, GL_PHONG_WIN);
    c.get_integerv(GL_PHONG_HINT_WIN, &mut v);
    assert_eq!(v[0] as GLenum, GL_NICEST);
    assert!(c
        .get_string(GL_EXTENSIONS)
        .unwrap()
        .contains("GL_WIN_phong_shading"));
}

#[test]
fn phong_without_lighting_is_smooth_shading() {
    let draw = |shade| {
        let mut c = Context::new(32, 32);
        c.shade_model(shade);
        c.begin(GL_TRIANGLES);
        c.color_3f(1.0, 0.0, 0.0);
        c.vertex_2f(-0.9, -0.9);
        c.color_3f(0.0, 1.0, 0.0);
        c.vertex_2f(0.9, -0.9);
        c.color_3f(0.0, 0.0, 1.0);
        c.vertex_2f(0.0, 0.9);
        c.end();
        c.to_image()
    };
    assert_eq!(draw(GL_PHONG_WIN), draw(GL_SMOOTH));
}
