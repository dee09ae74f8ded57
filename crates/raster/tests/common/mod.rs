//! Helpers shared by the integration tests: a colour pass-through shader, window-space
//! drawing on a pixel-aligned orthographic mapping, and a parser for the coverage dumps that
//! the Mesa probes print.
#![allow(dead_code)]

use raster::{Framebuffer, RasterState, Rect, Shader, Vertex};

/// Varyings 0..4 are RGBA; with fewer varyings the missing channels are 1.
pub struct ColorShader;

impl Shader for ColorShader {
    fn colors(&self, _front: bool, var: &[f32]) -> ([f32; 4], Option<[f32; 3]>) {
        let mut c = [1.0; 4];
        for (k, v) in var.iter().take(4).enumerate() {
            c[k] = *v;
        }
        (c, None)
    }
}

pub fn state(w: i32, h: i32) -> RasterState {
    RasterState {
        viewport: Rect {
            x: 0,
            y: 0,
            width: w,
            height: h,
        },
        num_varyings: 4,
        ..Default::default()
    }
}

/// A vertex at window position (x, y) with NDC depth z for a full-framebuffer viewport of
/// w×h (what glOrtho(0, w, 0, h, −1, 1) gives), colour c.
pub fn wv(w: f32, h: f32, x: f32, y: f32, z: f32, c: [f32; 4]) -> Vertex {
    let mut v = Vertex {
        clip: [2.0 * x / w - 1.0, 2.0 * y / h - 1.0, z, 1.0],
        ..Default::default()
    };
    v.var[..4].copy_from_slice(&c);
    v
}

pub const WHITE: [f32; 4] = [1.0, 1.0, 1.0, 1.0];

/// Which pixels have a non-zero red channel, as rows of '#'/'.' from top row y1 down to y0.
pub fn dump(fb: &Framebuffer, x0: usize, y0: usize, x1: usize, y1: usize) -> Vec<String> {
    (y0..=y1)
        .rev()
        .map(|y| {
            (x0..=x1)
                .map(|x| if fb.rgba8_at(x, y)[0] != 0 { '#' } else { '.' })
                .collect()
        })
        .collect()
}

/// The rows of the coverage dump whose title starts with `prefix` in a probe's output.
pub fn mesa_dump(text: &str, prefix: &str) -> Vec<String> {
    let mut lines = text.lines();
    for l in lines.by_ref() {
        if l.trim_start().starts_with(prefix) {
            break;
        }
    }
    let mut rows = Vec::new();
    for l in lines {
        let t = l.trim_start();
        if !t.starts_with('y') {
            break;
        }
        // "y 7 ......." or "y10 ...."
        rows.push(t[4..].to_string());
    }
    assert!(!rows.is_empty(), "no dump titled {prefix}");
    rows
}

pub const EXP_RASTER: &str = include_str!("../fixtures/exp_raster_llvmpipe.txt");
