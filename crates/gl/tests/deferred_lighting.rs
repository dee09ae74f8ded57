//! Strips, fans and polygons are lit in batches after glEnd (crates/gl/src/assembly.rs,
//! `Primitive::defer`), independent triangles as each vertex is issued. Both must light every
//! vertex with the material current when it was issued (GL 2.1 §2.14.3: glMaterial and
//! colour material between and inside glBegin/glEnd), so a strip and the same triangles
//! drawn as GL_TRIANGLES must give the same image in every scenario below.

use gl::*;

const N: usize = 12;

fn setup(c: &mut Context) {
    c.clear_color(0.0, 0.0, 0.0, 0.0);
    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.light_fv(GL_LIGHT0, GL_POSITION, &[0.3, 0.5, 1.0, 0.0]);
    c.light_fv(GL_LIGHT0, GL_SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    c.material_fv(GL_FRONT_AND_BACK, GL_SPECULAR, &[0.5, 0.5, 0.5, 1.0]);
    c.material_f(GL_FRONT_AND_BACK, GL_SHININESS, 20.0);
}

/// Strip triangle `t` as GL_TRIANGLES vertices: (t, t+1, t+2), odd ones as (t+1, t, t+2).
fn strip_triangle(t: usize) -> [usize; 3] {
    if t.is_multiple_of(2) {
        [t, t + 1, t + 2]
    } else {
        [t + 1, t, t + 2]
    }
}

/// Vertex `i` of a zig-zag strip across the viewport, with a varying normal and colour.
fn vertex(i: usize) -> ([f32; 3], [f32; 3], [f32; 4]) {
    let x = -0.9 + 1.8 * (i / 2) as f32 / (N / 2 - 1) as f32;
    let y = if i.is_multiple_of(2) { -0.6 } else { 0.6 };
    let t = i as f32 / N as f32;
    (
        [x, y, 0.0],
        [t - 0.5, 0.5 - t * 0.3, 1.0],
        [t, 1.0 - t, 0.5, 1.0],
    )
}

/// Issues vertex `i` of strip `s` (the second is offset); `between(c, i)` runs before it
/// (inside Begin/End).
fn issue(c: &mut Context, s: usize, i: usize, between: &dyn Fn(&mut Context, usize)) {
    between(c, i);
    let (p, n, _) = vertex(i);
    c.normal_3f(n[0], n[1], n[2]);
    c.vertex_3f(p[0], p[1] + 0.05 * s as f32, p[2] - 0.1 * s as f32);
}

/// Draws two strips of N vertices (`before_second` runs between them, outside Begin/End),
/// either as GL_TRIANGLE_STRIP or as the equivalent GL_TRIANGLES.
fn draw(
    as_strip: bool,
    color_material: bool,
    between: &dyn Fn(&mut Context, usize),
    before_second: &dyn Fn(&mut Context),
) -> Vec<u8> {
    let mut c = Context::new(48, 32);
    setup(&mut c);
    if color_material {
        c.color_material(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
        c.enable(GL_COLOR_MATERIAL);
    }
    for strip in 0..2 {
        if strip == 1 {
            // No state call in between: that would flush the first strip.
            before_second(&mut c);
        }
        if as_strip {
            c.begin(GL_TRIANGLE_STRIP);
            for i in 0..N {
                issue(&mut c, strip, i, between);
            }
        } else {
            c.begin(GL_TRIANGLES);
            for t in 0..N - 2 {
                for i in strip_triangle(t) {
                    issue(&mut c, strip, i, between);
                }
            }
        }
        c.end();
    }
    c.to_image().into_raw()
}

fn assert_same(
    color_material: bool,
    between: &dyn Fn(&mut Context, usize),
    before_second: &dyn Fn(&mut Context),
) {
    let strip = draw(true, color_material, between, before_second);
    let tris = draw(false, color_material, between, before_second);
    assert!(strip.iter().any(|&b| b != 0), "nothing drawn");
    assert_eq!(strip, tris);
}

#[test]
fn material_changes_inside_begin_end() {
    // The diffuse colour depends on the vertex: each vertex of the triangle list sets the
    // same value before it as the strip's.
    assert_same(
        false,
        &|c, i| {
            let (_, _, col) = vertex(i);
            c.material_fv(GL_FRONT_AND_BACK, GL_DIFFUSE, &col);
        },
        &|_| {},
    );
}

#[test]
fn color_material_inside_begin_end() {
    // glColor per vertex with colour material enabled (before the strips: glEnable is not
    // allowed inside Begin/End).
    assert_same(
        true,
        &|c, i| {
            let (_, _, col) = vertex(i);
            c.color_4f(col[0], col[1], col[2], col[3]);
        },
        &|_| {},
    );
}

#[test]
fn material_between_strips() {
    // glMaterial outside Begin/End is applied at the next glBegin (mesa-behaviour.md §1.4.6):
    // the first strip, still waiting to be lit, must keep the earlier material.
    assert_same(false, &|_, _| {}, &|c| {
        c.material_fv(GL_FRONT_AND_BACK, GL_DIFFUSE, &[0.9, 0.1, 0.2, 1.0]);
        c.material_fv(GL_FRONT_AND_BACK, GL_EMISSION, &[0.0, 0.2, 0.0, 1.0]);
    });
}

#[test]
fn color_material_between_strips() {
    assert_same(false, &|_, _| {}, &|c| {
        c.color_material(GL_FRONT, GL_DIFFUSE);
        c.enable(GL_COLOR_MATERIAL);
        c.color_4f(0.2, 0.3, 0.9, 1.0);
    });
}

#[test]
fn strips_differ_when_the_material_does() {
    // The comparison above can fail: a material change between the strips shows.
    let same = draw(true, false, &|_, _| {}, &|_| {});
    let changed = draw(true, false, &|_, _| {}, &|c| {
        c.material_fv(GL_FRONT_AND_BACK, GL_DIFFUSE, &[0.9, 0.1, 0.2, 1.0]);
    });
    assert_ne!(same, changed);
}

/// A grid of `rows` strips of `2 · cols` vertices reaching past the left and right clip planes,
/// drawn as strips (lit and prepared in one parallel batch when there are thousands of
/// vertices) or as the same GL_TRIANGLES (lit as issued, prepared separately).
fn draw_grid(as_strip: bool, rows: usize, cols: usize) -> Vec<u8> {
    let mut c = Context::new(96, 96);
    setup(&mut c);
    c.enable(GL_DEPTH_TEST);
    c.light_fv(GL_LIGHT0, GL_POSITION, &[0.2, 0.1, 1.0, 1.0]);
    let at = |r: usize, k: usize| {
        let x = -1.3 + 2.6 * k as f32 / (cols - 1) as f32;
        let y = -1.0 + 2.0 * r as f32 / rows as f32;
        let z = 0.4 * (x * 3.0).sin() * (y * 2.0).cos();
        ([x, y, z], [x * 0.5, y * 0.5, 1.0])
    };
    let issue = |c: &mut Context, (p, n): ([f32; 3], [f32; 3])| {
        c.normal_3f(n[0], n[1], n[2]);
        c.vertex_3f(p[0], p[1], p[2]);
    };
    for r in 0..rows {
        let strip: Vec<_> = (0..2 * cols).map(|i| at(r + i % 2, i / 2)).collect();
        if as_strip {
            c.begin(GL_TRIANGLE_STRIP);
            strip.iter().for_each(|&v| issue(&mut c, v));
        } else {
            c.begin(GL_TRIANGLES);
            for t in 0..strip.len() - 2 {
                strip_triangle(t)
                    .into_iter()
                    .for_each(|i| issue(&mut c, strip[i]));
            }
        }
        c.end();
    }
    c.to_image().into_raw()
}

#[test]
fn a_large_strip_batch_matches_the_same_triangles() {
    // 48 strips of 160 vertices: 7680 deferred vertices, lit when the image is read.
    let strip = draw_grid(true, 48, 80);
    let tris = draw_grid(false, 48, 80);
    assert!(strip.chunks(4).filter(|p| p[3] != 0).count() > 96 * 96 / 2);
    assert_eq!(strip, tris);
}

/// Two overlapping strips over the same positions and normals, unlit, the second one vertex
/// later (its vertex i at the first's vertex i + 1) and with other colours: as strips (a
/// vertex shares the slot of the previous strip's neighbouring one only when every attribute
/// matches) or as the same GL_TRIANGLES.
fn draw_recoloured(as_strip: bool) -> Vec<u8> {
    let mut c = Context::new(48, 32);
    c.clear_color(0.0, 0.0, 0.0, 0.0);
    c.clear(GL_COLOR_BUFFER_BIT);
    for strip in 0..2 {
        let issue = |c: &mut Context, i: usize| {
            let (p, n, col) = vertex(i + strip);
            if strip == 0 {
                c.color_4f(col[0], col[1], col[2], 1.0);
            } else {
                c.color_4f(col[2], col[0], col[1], 1.0);
            }
            c.normal_3f(n[0], n[1], n[2]);
            c.vertex_3f(p[0], p[1], p[2]);
        };
        let n = N - strip;
        if as_strip {
            c.begin(GL_TRIANGLE_STRIP);
            (0..n).for_each(|i| issue(&mut c, i));
        } else {
            c.begin(GL_TRIANGLES);
            for t in 0..n - 2 {
                strip_triangle(t).into_iter().for_each(|i| issue(&mut c, i));
            }
        }
        c.end();
    }
    c.to_image().into_raw()
}

#[test]
fn a_repeated_position_and_normal_with_another_colour_is_another_vertex() {
    let (strips, tris) = (draw_recoloured(true), draw_recoloured(false));
    assert!(strips.iter().any(|&b| b != 0), "nothing drawn");
    assert_eq!(strips, tris);
}
