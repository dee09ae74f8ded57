//! Full glBegin/glEnd raster queues are lit and rasterized on the worker threads while the
//! caller goes on (crates/gl/src/raster_job.rs). Jobs must draw in issue order and every
//! read of the framebuffer must see all of them, whatever runs when.

mod common;

use gl::*;

const SIZE: usize = 64;
/// Strips per layer; each strip has 2 · (SIZE + 1) vertices, so a layer is 8192 triangles and
/// four layers take more than one raster queue window (16 K triangles).
const ROWS: usize = 64;

/// Layer `k`'s colour.
fn colour(k: usize) -> [f32; 3] {
    [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [1.0, 1.0, 0.0],
    ][k % 4]
}

/// Draws `layers` full-viewport grids of small triangles as strips, each in its own colour,
/// without depth test (the last layer covers the others), with a state change after the
/// second layer; `between(c)` runs after each strip's glEnd.
fn draw_layers(c: &mut Context, layers: usize, between: &dyn Fn(&mut Context)) {
    c.clear_color(0.0, 0.0, 0.0, 0.0);
    c.clear(GL_COLOR_BUFFER_BIT);
    for k in 0..layers {
        if k == 2 {
            // Flushes the queue (a new raster state): the job keeps the old one.
            c.shade_model(GL_FLAT);
        }
        let [r, g, b] = colour(k);
        c.color_3f(r, g, b);
        for row in 0..ROWS {
            grid_row(c, row);
            between(c);
        }
    }
}

/// Row `row` of the full-viewport grid as one strip (a pixel row high at SIZE = ROWS).
fn grid_row(c: &mut Context, row: usize) {
    let y = |j: usize| -1.0 + 2.0 * (row + j) as f32 / ROWS as f32;
    c.begin(GL_TRIANGLE_STRIP);
    for i in 0..=SIZE {
        let x = -1.0 + 2.0 * i as f32 / SIZE as f32;
        c.vertex_2f(x, y(0));
        c.vertex_2f(x, y(1));
    }
    c.end();
}

fn pixels(c: &mut Context) -> Vec<u8> {
    common::read_rgba(c, SIZE, SIZE)
}

#[test]
fn queued_windows_draw_in_order_and_reads_wait_for_them() {
    for layers in 1..=4 {
        let mut c = Context::new(SIZE, SIZE);
        draw_layers(&mut c, layers, &|_| {});
        // glReadPixels straight after the last glEnd, no glFinish.
        let img = pixels(&mut c);
        // Without depth test each pixel holds the last layer's colour (§4.1: fragments are
        // written in primitive order); the grid covers every pixel centre.
        let [r, g, b] = colour(layers - 1).map(|v| (v * 255.0) as u8);
        for (i, px) in img.chunks(4).enumerate() {
            assert_eq!(px, [r, g, b, 255], "layers {layers}, pixel {i}");
        }
        // The same draws waiting for the rasterizer after every strip.
        let mut d = Context::new(SIZE, SIZE);
        draw_layers(&mut d, layers, &|c| c.finish());
        assert_eq!(pixels(&mut d), img);
    }
}

#[test]
fn a_flushed_context_can_be_dropped_or_resized_while_it_rasterizes() {
    let mut c = Context::new(SIZE, SIZE);
    draw_layers(&mut c, 3, &|_| {});
    c.flush();
    drop(c);
    let mut c = Context::new(SIZE, SIZE);
    draw_layers(&mut c, 3, &|_| {});
    c.flush();
    c.resize(8, 4);
    let fb = c.framebuffer();
    assert_eq!((fb.width, fb.height), (8, 4));
    assert!(c.framebuffer_as_drawn().is_some());
}

#[test]
fn glfinish_leaves_the_framebuffer_drawn_and_idle() {
    let mut c = Context::new(SIZE, SIZE);
    draw_layers(&mut c, 4, &|_| {});
    c.finish();
    let fb = c
        .framebuffer_as_drawn()
        .expect("glFinish waits for the rasterizer");
    let all =
        (0..fb.height).all(|y| (0..fb.width).all(|x| fb.rgba8_at(x, y) == [255, 255, 0, 255]));
    assert!(all);
}

/// A lit, depth-tested dome of strips (normals and depth varying per vertex); `between(c)`
/// runs after each strip's glEnd.
fn draw_lit_dome(c: &mut Context, between: &dyn Fn(&mut Context)) {
    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    c.enable(GL_DEPTH_TEST);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.light_fv(GL_LIGHT0, GL_POSITION, &[0.4, 0.7, 1.0, 0.0]);
    c.material_fv(GL_FRONT_AND_BACK, GL_SPECULAR, &[0.8, 0.8, 0.8, 1.0]);
    c.material_f(GL_FRONT_AND_BACK, GL_SHININESS, 20.0);
    for row in 0..ROWS {
        c.begin(GL_TRIANGLE_STRIP);
        for i in 0..=SIZE {
            for j in 0..2 {
                let (x, y) = (
                    -1.0 + 2.0 * i as f32 / SIZE as f32,
                    -1.0 + 2.0 * (row + j) as f32 / ROWS as f32,
                );
                let z = (2.0 - x * x - y * y).max(0.0).sqrt();
                c.normal_3f(x, y, z);
                c.vertex_3f(x, y, -0.5 * z);
            }
        }
        c.end();
        between(c);
    }
}

#[test]
fn lit_queues_match_whether_lit_ahead_or_by_their_job() {
    // Two thousand or more vertices waiting to be lit are lit ahead in chunks on the worker
    // threads (with two or more); a queue flushed after every strip is lit by its job.
    let mut c = Context::new(SIZE, SIZE);
    draw_lit_dome(&mut c, &|_| {});
    let ahead = pixels(&mut c);
    let mut d = Context::new(SIZE, SIZE);
    draw_lit_dome(&mut d, &|c| c.finish());
    assert_eq!(pixels(&mut d), ahead);
    let colours: std::collections::HashSet<&[u8]> = ahead.chunks(4).collect();
    assert!(colours.len() > 200, "{} colours", colours.len());
}

/// Two layers of strips (queued, not waited for), a scissored glClear under a colour mask,
/// then a third layer over the rows below `rows`; `between(c)` runs after each step.
fn layers_clear_layer(c: &mut Context, rows: usize, between: &dyn Fn(&mut Context)) {
    draw_layers(c, 2, &|_| {});
    between(c);
    c.clear_color(1.0, 0.0, 1.0, 1.0);
    c.enable(GL_SCISSOR_TEST);
    c.scissor(8, 16, 20, 30);
    c.color_mask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    c.clear(GL_COLOR_BUFFER_BIT);
    c.disable(GL_SCISSOR_TEST);
    c.color_mask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    between(c);
    c.color_3f(0.0, 0.0, 1.0);
    for row in 0..rows {
        grid_row(c, row);
    }
    between(c);
}

#[test]
fn a_clear_is_drawn_after_the_queues_before_it_and_before_those_after() {
    // glClear is a job on the worker threads like a raster queue: it must come after the
    // queued layers and before the strips issued after it, whatever runs when.
    let rows = 20;
    let mut c = Context::new(SIZE, SIZE);
    layers_clear_layer(&mut c, rows, &|_| {});
    let img = pixels(&mut c);
    // §4.2.3: inside the scissor box the clear writes red, blue and alpha (green masked
    // off, kept from the second layer: green); outside it the second layer stays; the third
    // layer (blue) covers the rows below `rows` (a row of the grid is one pixel row).
    for y in 0..SIZE {
        for x in 0..SIZE {
            let inside = (8..28).contains(&x) && (16..46).contains(&y);
            let want = if y < rows {
                [0, 0, 255, 255]
            } else if inside {
                [255, 255, 255, 255]
            } else {
                [0, 255, 0, 255]
            };
            let i = 4 * (y * SIZE + x);
            assert_eq!(img[i..i + 4], want, "pixel ({x}, {y})");
        }
    }
    let mut d = Context::new(SIZE, SIZE);
    layers_clear_layer(&mut d, rows, &|c| c.finish());
    assert_eq!(pixels(&mut d), img);
}
