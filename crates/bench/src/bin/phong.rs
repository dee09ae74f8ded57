//! The cost of per-pixel Phong shading (GL_WIN_phong_shading) next to Gouraud on the same
//! scenes, through the Rust API (Mesa has no Phong mode, so this is fixedgl against itself).
//!
//! `cargo run --release -p bench --bin phong [-- --rounds N] [--no-write]` renders each scene
//! with GL_SMOOTH and with GL_PHONG_WIN, alternating, reports the median ms/frame of each and the
//! ratio, and writes docs/performance-phong.md.

use std::time::Instant;

use gl::*;

/// One scene: a lit sphere of `tess`×`tess` quads at `size`², `lights` lights, optionally
/// two-sided.
struct Scene {
    name: &'static str,
    size: usize,
    tess: usize,
    lights: usize,
    two_side: bool,
}

const SCENES: &[Scene] = &[
    Scene {
        name: "sphere 256×256, 8 lights, 1024² (bench scene 1)",
        size: 1024,
        tess: 256,
        lights: 8,
        two_side: false,
    },
    Scene {
        name: "sphere 256×256, 8 lights, two-sided, 1024² (bench scene 6b)",
        size: 1024,
        tess: 256,
        lights: 8,
        two_side: true,
    },
    Scene {
        name: "sphere 10×10, 1 light, 1024² (few large triangles)",
        size: 1024,
        tess: 10,
        lights: 1,
        two_side: false,
    },
    Scene {
        name: "sphere 64×64, 2 lights, 512²",
        size: 512,
        tess: 64,
        lights: 2,
        two_side: false,
    },
];

fn setup(c: &mut Context, s: &Scene, shade: GLenum) {
    c.viewport(0, 0, s.size as i32, s.size as i32);
    c.clear_color(0.0, 0.0, 0.0, 1.0);
    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    c.enable(GL_DEPTH_TEST);
    c.enable(GL_LIGHTING);
    c.enable(GL_NORMALIZE);
    c.matrix_mode(GL_PROJECTION);
    c.load_identity();
    c.frustum(-0.4, 0.4, -0.4, 0.4, 1.0, 20.0);
    c.matrix_mode(GL_MODELVIEW);
    c.load_identity();
    c.translate_f(0.0, 0.0, -5.0);
    for i in 0..s.lights {
        let a = i as f32 * 0.785;
        let l = GL_LIGHT0 + i as GLenum;
        c.light_fv(
            l,
            GL_POSITION,
            &[3.0 * a.cos(), 3.0 * a.sin(), 3.0, (i % 2) as f32],
        );
        c.light_fv(l, GL_DIFFUSE, &[0.3, 0.25, 0.2, 1.0]);
        c.light_fv(l, GL_SPECULAR, &[0.4, 0.4, 0.4, 1.0]);
        if i % 3 == 0 {
            c.light_fv(l, GL_SPOT_DIRECTION, &[-a.cos(), -a.sin(), -1.0]);
            c.light_f(l, GL_SPOT_CUTOFF, 40.0);
            c.light_f(l, GL_SPOT_EXPONENT, 4.0);
        }
        c.enable(l);
    }
    c.light_model_i(GL_LIGHT_MODEL_TWO_SIDE, s.two_side as i32);
    c.material_fv(GL_FRONT_AND_BACK, GL_SPECULAR, &[1.0; 4]);
    c.material_f(GL_FRONT_AND_BACK, GL_SHININESS, 30.0);
    c.shade_model(shade);
}

fn sphere(c: &mut Context, r: f32, n: usize) {
    use std::f32::consts::PI;
    for i in 0..n {
        let t0 = PI * i as f32 / n as f32 - PI / 2.0;
        let t1 = PI * (i + 1) as f32 / n as f32 - PI / 2.0;
        c.begin(GL_TRIANGLE_STRIP);
        for j in 0..=n {
            let p = 2.0 * PI * j as f32 / n as f32;
            for t in [t1, t0] {
                let (x, y, z) = (t.cos() * p.cos(), t.sin(), t.cos() * p.sin());
                c.normal_3f(x, y, z);
                c.vertex_3f(r * x, r * y, r * z);
            }
        }
        c.end();
    }
}

/// One frame in ms, with the frame's covered-pixel count as a sanity check.
fn frame(c: &mut Context, s: &Scene, shade: GLenum) -> (f64, usize) {
    let t = Instant::now();
    setup(c, s, shade);
    sphere(c, 1.8, s.tess);
    c.finish();
    let ms = t.elapsed().as_secs_f64() * 1000.0;
    let mut px = vec![0u8; s.size * s.size * 4];
    c.read_pixels(
        0,
        0,
        s.size as i32,
        s.size as i32,
        GL_RGBA,
        GL_UNSIGNED_BYTE,
        &mut px,
    );
    let covered = px.chunks(4).filter(|p| p[0] | p[1] | p[2] != 0).count();
    (ms, covered)
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let rounds = args
        .iter()
        .position(|a| a == "--rounds")
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(5usize);
    let write = !args.iter().any(|a| a == "--no-write");
    let mut rows = Vec::new();
    for s in SCENES {
        let mut c = Context::new(s.size, s.size);
        let (mut g, mut p) = (Vec::new(), Vec::new());
        let (_, cov_g) = frame(&mut c, s, GL_SMOOTH);
        let (_, cov_p) = frame(&mut c, s, GL_PHONG_WIN);
        for _ in 0..rounds {
            g.push(frame(&mut c, s, GL_SMOOTH).0);
            p.push(frame(&mut c, s, GL_PHONG_WIN).0);
        }
        let (mg, mp) = (median(&mut g), median(&mut p));
        println!(
            "{:<62} Gouraud {:>8.1} ms  Phong {:>8.1} ms  Phong/Gouraud {:>5.2}×  (covered px {cov_g} / {cov_p})",
            s.name, mg, mp, mp / mg
        );
        rows.push(format!(
            "| {} | {:.1} | {:.1} | {:.2}× | {} / {} |",
            s.name,
            mg,
            mp,
            mp / mg,
            cov_g,
            cov_p
        ));
    }
    if write {
        let nproc = std::thread::available_parallelism().map_or(1, |n| n.get());
        let doc = format!(
            "# Per-pixel Phong next to Gouraud\n\n\
             Generated by `cargo run --release -p bench --bin phong` ({rounds} alternating rounds, \
             median ms/frame, Rust API, {nproc} cores). Mesa has no Phong mode, so this compares \
             fixedgl with itself; Phong's images are checked against Mesa's GLSL rendering of the same \
             equation in the conformance suite (`phong_*` cases).\n\n\
             | scene | Gouraud ms | Phong ms | Phong / Gouraud | covered pixels (Gouraud / Phong) |\n\
             |---|---:|---:|---:|---|\n{}\n",
            rows.join("\n")
        );
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../docs/performance-phong.md");
        if let Err(e) = std::fs::write(&root, doc) {
            eprintln!("error: cannot write {}: {e}", root.display());
            std::process::exit(1);
        }
        println!("wrote {}", root.display());
    }
}
