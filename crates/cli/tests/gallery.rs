//! The gallery scenes (`docs/gallery/scenes/*.glb`, written by `make_gallery_scenes`) rendered
//! by the `fixedgl` binary, each feature checked by pixel probes at known places. Most scenes
//! use orthographic cameras, so a world position maps to a known pixel; expected colours come
//! from the GL lighting equation (OpenGL 2.1 §2.14.1) with GL's headlight (LIGHT0: white,
//! direction +z in eye space) and the 0.2 global ambient, or from unlit base colours:
//! lit, facing the light, rough (no specular): colour = 0.2·base + base = 1.2·base.

mod common;
use common::*;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn scene(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../docs/gallery/scenes")
        .join(format!("{name}.glb"))
}

fn fixedgl(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fixedgl"))
        .args(args)
        .output()
        .expect("run fixedgl")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Renders gallery scene `name` with `args` into `dir/out.png` and returns the image and stderr.
fn render(dir: &Path, name: &str, args: &[&str]) -> (image::RgbaImage, String) {
    let out = dir.join("out.png");
    let p = scene(name);
    let mut a = vec!["render", p.to_str().unwrap(), "-o", out.to_str().unwrap()];
    a.extend_from_slice(args);
    let o = fixedgl(&a);
    assert_eq!(o.status.code(), Some(0), "{name} {args:?}: {}", stderr(&o));
    (image::open(&out).unwrap().to_rgba8(), stderr(&o))
}

fn px(img: &image::RgbaImage, x: u32, y: u32) -> [u8; 3] {
    let p = img.get_pixel(x, y).0;
    [p[0], p[1], p[2]]
}

/// Every channel within `tol` of `want`.
#[track_caller]
fn near(img: &image::RgbaImage, x: u32, y: u32, want: [u8; 3], tol: u8) {
    let c = px(img, x, y);
    assert!(
        c.iter().zip(want).all(|(a, b)| a.abs_diff(b) <= tol),
        "pixel ({x}, {y}) = {c:?}, want {want:?} ± {tol}"
    );
}

/// fixedgl's default background, (0.06, 0.06, 0.08).
const BG: [u8; 3] = [15, 15, 20];

#[test]
fn generator_reproduces_the_committed_scenes() {
    let dir = tmpdir("gallery-gen");
    let o = Command::new(env!("CARGO_BIN_EXE_make_gallery_scenes"))
        .arg(&dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let names = files(&dir);
    assert_eq!(names.len(), 11, "{names:?}");
    for n in names {
        let committed = std::fs::read(scene(n.trim_end_matches(".glb"))).unwrap();
        assert!(
            std::fs::read(dir.join(&n)).unwrap() == committed,
            "docs/gallery/scenes/{n} is stale: rerun make_gallery_scenes"
        );
    }
}

#[test]
fn vertex_colors_and_quantized_attributes() {
    let dir = tmpdir("g-colors");
    // 400×200 over x ∈ [−2, 2], y ∈ [−1, 1]: 100 pixels a unit, pixel (x+2, 1−y)·100.
    let (img, _) = render(&dir, "vertex_colors", &["--size", "400x200"]);
    // Near each corner of the left quad its COLOR_0 (normalized bytes) dominates.
    let corner = |x: u32, y: u32, hi: [bool; 3]| {
        let c = px(&img, x, y);
        for k in 0..3 {
            assert!(
                if hi[k] { c[k] > 200 } else { c[k] < 70 },
                "({x}, {y}) = {c:?}, want {hi:?}"
            );
        }
    };
    corner(24, 175, [true, false, false]); // bottom left: red
    corner(175, 175, [false, true, false]); // bottom right: green
    corner(175, 24, [false, false, true]); // top right: blue
    corner(24, 24, [true, true, true]); // top left: white
                                        // Right quad: normalized-short positions in [−1, 1] scaled 0.8 about (1, 0), so it spans
                                        // x ∈ [0.2, 1.8]; COLOR_0 normalized shorts (0, 32768/65535, 1), lit: 1.2·colour.
    near(&img, 300, 100, [0, 153, 255], 1);
    near(&img, 225, 100, [0, 153, 255], 1);
    near(&img, 215, 100, BG, 0);
    near(&img, 385, 100, BG, 0);
}

#[test]
fn alpha_opaque_mask_blend_and_sorting() {
    let dir = tmpdir("g-alpha");
    // 500×200 over x ∈ [−3, 3], y ∈ [−1.2, 1.2]: 83.33 pixels a unit. All unlit, over an
    // unlit white backdrop.
    let (img, _) = render(&dir, "alpha_modes", &["--size", "500x200"]);
    let at = |x: f32, y: f32| {
        (
            ((x + 3.0) * 500.0 / 6.0) as u32,
            ((1.2 - y) * 200.0 / 2.4) as u32,
        )
    };
    let (x, y) = at(-2.25, 0.0);
    near(&img, x, y, [255, 0, 0], 0); // OPAQUE: alpha 0.25 ignored
    let (x, y) = at(-1.15, 0.0);
    near(&img, x, y, [255, 255, 255], 0); // MASK: alpha ≈ 0.17 < 0.5, discarded
    let (x, y) = at(-0.35, 0.0);
    near(&img, x, y, [0, 255, 0], 0); // MASK: alpha ≈ 0.83 kept, drawn opaque
    let (x, y) = at(0.75, 0.0);
    near(&img, x, y, [128, 128, 255], 1); // BLEND blue 0.5 over white
                                          // Overlap of red (z = 0.5, first in the file) and blue (z = 0): back to front is blue
                                          // then red: 0.5·red + 0.5·(0.5·blue + 0.5·white) = (0.75, 0.25, 0.5). File order would
                                          // give (0.5, 0.25, 0.75), or (1, 0.5, 0.5) with depth writes on.
    let (x, y) = at(2.25, 0.0);
    near(&img, x, y, [191, 64, 128], 2);
    let (x, y) = at(2.25, -0.75);
    near(&img, x, y, [255, 128, 128], 1);
    let (x, y) = at(2.25, 0.75);
    near(&img, x, y, [128, 128, 255], 1);
    // The image is opaque: blending did not leave partial alpha.
    assert!(img.pixels().all(|p| p.0[3] == 255));
}

#[test]
fn double_sided_culling_and_mirrored_winding() {
    let dir = tmpdir("g-double");
    // 600×200 over x ∈ [−3, 3]: 100 pixels a unit. Orange (1, 0.5, 0) lit: (255, 153, 0).
    let (img, _) = render(&dir, "double_sided", &["--size", "600x200"]);
    near(&img, 100, 100, [255, 153, 0], 1); // back face, doubleSided: two-sided lighting
    near(&img, 300, 100, BG, 0); // back face, single-sided: culled
    near(&img, 500, 100, [255, 153, 0], 1); // mirrored node: clockwise is its front
    let (img, _) = render(&dir, "double_sided", &["--size", "600x200", "--two-side"]);
    near(&img, 300, 100, [255, 153, 0], 1);
}

#[test]
fn sparse_accessors() {
    let dir = tmpdir("g-sparse");
    // 400×200 over x ∈ [−2.4, 2.4], y ∈ [−1.2, 1.2]: 83.33 pixels a unit; unlit.
    let (img, _) = render(&dir, "sparse", &["--size", "400x200"]);
    let at = |x: f32, y: f32| {
        (
            ((x + 2.4) * 400.0 / 4.8) as u32,
            ((1.2 - y) * 200.0 / 2.4) as u32,
        )
    };
    // The quad's top edge is at y = 1 only through the sparse substitution (dense data: y = 0).
    let (x, y) = at(-1.25, 0.6);
    near(&img, x, y, [0, 153, 153], 0);
    let (x, y) = at(-1.25, -0.6);
    near(&img, x, y, [0, 153, 153], 0);
    // The triangle has no buffer view: every vertex is sparse.
    let (x, y) = at(1.25, -0.4);
    near(&img, x, y, [153, 0, 204], 0);
    let (x, y) = at(0.6, 0.8);
    near(&img, x, y, BG, 0);
}

#[test]
fn every_primitive_mode() {
    let dir = tmpdir("g-lines");
    // Vertices sit on the centres of the pixels named in make_gallery_scenes.rs.
    let (img, _) = render(&dir, "lines_points", &["--size", "300x200"]);
    for x in [20, 40, 60] {
        near(&img, x, 20, [255, 0, 0], 0); // POINTS, unlit
    }
    near(&img, 30, 20, BG, 0);
    near(&img, 115, 20, [0, 255, 0], 0); // LINES
    near(&img, 115, 40, [0, 255, 0], 0);
    near(&img, 115, 30, BG, 0);
    // LINE_STRIP (blue) leaves the closing edge out; LINE_LOOP (yellow) draws it.
    near(&img, 40, 70, [51, 102, 255], 0);
    near(&img, 20, 90, BG, 0);
    near(&img, 110, 70, [255, 255, 0], 0);
    near(&img, 90, 90, [255, 255, 0], 0);
    // LINES with normals are lit: 1.2·(0.5, 0, 0.5).
    near(&img, 225, 20, [153, 0, 153], 0);
    // TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN: flat normals (+z), lit: 1.2·base.
    near(&img, 190, 100, [0, 153, 153], 0);
    near(&img, 250, 90, [153, 153, 0], 0);
    near(&img, 75, 155, [184, 92, 31], 0);
}

fn count(img: &image::RgbaImage, f: impl Fn([u8; 3]) -> bool) -> usize {
    img.pixels().filter(|p| f([p.0[0], p.0[1], p.0[2]])).count()
}

fn reddish(c: [u8; 3]) -> bool {
    c[0] > 80 && c[0] as u16 > 2 * c[2] as u16
}

fn bluish(c: [u8; 3]) -> bool {
    c[2] > 80 && c[2] as u16 > 2 * c[0] as u16
}

#[test]
fn camera_choice_and_fitted_planes() {
    let dir = tmpdir("g-cameras");
    let size = ["--size", "300x200"];
    // Camera 0 (the default): both objects, sphere left, cube right.
    let (img, err) = render(&dir, "cameras", &[&size[..], &["--verbose"]].concat());
    assert!(
        reddish(px(&img, 80, 100)) && bluish(px(&img, 220, 100)),
        "{:?} {:?}",
        px(&img, 80, 100),
        px(&img, 220, 100)
    );
    // Its clip planes 0.001 / 1e7 are narrowed to the scene, and --verbose says so.
    assert!(
        err.contains("camera 0 of 4: camera 0 'front, near 0.001 far 1e7'")
            && err.contains("znear 0.001 → ")
            && err.contains("zfar 10000000 → "),
        "{err}"
    );
    // Camera 1: orthographic close-up of the sphere; camera 2: the cube; camera 3: nothing.
    let (img, _) = render(
        &dir,
        "cameras",
        &[&size[..], &["--camera-index", "1"]].concat(),
    );
    assert!(reddish(px(&img, 150, 160)) && px(&img, 2, 2) == BG);
    assert_eq!(count(&img, bluish), 0);
    let (img, _) = render(
        &dir,
        "cameras",
        &[&size[..], &["--camera-index", "2"]].concat(),
    );
    assert!(bluish(px(&img, 150, 100)));
    assert_eq!(count(&img, reddish), 0);
    let (img, _) = render(
        &dir,
        "cameras",
        &[&size[..], &["--camera-index", "3"]].concat(),
    );
    assert_eq!(count(&img, |c| c != BG), 0);
    // --auto-frame ignores the cameras and frames both.
    let (img, err) = render(
        &dir,
        "cameras",
        &[&size[..], &["--auto-frame", "-v"]].concat(),
    );
    assert!(err.contains("auto-framed (--auto-frame)"), "{err}");
    assert!(count(&img, reddish) > 500 && count(&img, bluish) > 500);
    // --fov narrows --camera's view: 20° instead of 40° makes areas (tan 20° / tan 10°)² ≈ 4.3×.
    let eye = ["--camera", "-1.5,0,6,-1.5,0,0"];
    let (wide, _) = render(&dir, "cameras", &[&size[..], &eye[..]].concat());
    let (narrow, _) = render(
        &dir,
        "cameras",
        &[&size[..], &eye[..], &["--fov", "20"]].concat(),
    );
    let (r40, r20) = (count(&wide, reddish), count(&narrow, reddish));
    assert!(r20 > 3 * r40 && r40 > 200, "{r40} {r20}");
    // An index past the last camera.
    let p = scene("cameras");
    let o = fixedgl(&[
        "render",
        p.to_str().unwrap(),
        "-o",
        dir.join("x.png").to_str().unwrap(),
        "--camera-index",
        "4",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("--camera-index 4: the scene has 4 cameras (0-3)"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn roughness_sweep_keeps_every_highlight_distinct() {
    let dir = tmpdir("g-rough");
    // 800×200 over x ∈ [−3, 3]: 133.33 pixels a unit; sphere k (roughness k/5) centred at
    // pixel ((k + 0.5)·133.33, 100), radius 53.3 pixels. Per-pixel Phong, headlight: the
    // highlight is at the centre (N·H = n_z). The green channel is almost all specular
    // (base green 0.05): specular = (1 − r)·n_z^shininess.
    let (img, _) = render(
        &dir,
        "roughness_sweep",
        &["--size", "800x200", "--shade", "phong"],
    );
    let mut falloff = Vec::new();
    let mut peak = Vec::new();
    for k in 0..5 {
        let cx = ((k as f32 + 0.5) * 800.0 / 6.0).round() as u32;
        let g = |dx: u32| px(&img, cx + dx, 100)[1] as f32;
        // Green without specular at offset dx: 0.2·0.05 + 0.05·n_z.
        let diffuse = |dx: u32| {
            let rho = dx as f32 / (0.4 * 800.0 / 6.0);
            (0.01 + 0.05 * (1.0 - rho * rho).sqrt()) * 255.0
        };
        let at_centre = g(0) - diffuse(0);
        let at_16 = g(16) - diffuse(16);
        peak.push(at_centre);
        falloff.push(at_16 / at_centre);
    }
    // Rougher: a lower peak ((1 − r) of the highlight) and a wider lobe (more of it left 16
    // pixels out). The earlier mapping gave roughness 0 and 0.2 the same exponent, 128.
    for k in 1..5 {
        assert!(falloff[k] > falloff[k - 1] + 0.01, "falloff {falloff:?}");
        if k > 1 {
            assert!(peak[k] < peak[k - 1] - 10.0, "peaks {peak:?}");
        }
    }
}

#[test]
fn emissive_strength_lamp() {
    let dir = tmpdir("g-lamp");
    let (img, _) = render(&dir, "emissive_lamp", &["--size", "300x200"]);
    // emissiveFactor (0.25, 0.2, 0.05) × emissiveStrength 4 = (1, 0.8, 0.2); base black and
    // the point light inside the sphere add nothing to its outside.
    let lamp = count(&img, |c| {
        c[0] >= 254 && c[1].abs_diff(204) <= 1 && c[2].abs_diff(51) <= 1
    });
    assert!(lamp > 150, "{lamp} lamp pixels");
    // The point light brightens the floor under it (the pool) more than the far corner.
    let pool = px(&img, 150, 118);
    let corner = px(&img, 8, 192);
    assert!(
        pool[0] as i32 > corner[0] as i32 + 40,
        "{pool:?} vs {corner:?}"
    );
}

#[test]
fn skin_morph_and_animation() {
    let dir = tmpdir("g-anim");
    // 320×200 over x ∈ [−4, 4], y ∈ [−1.5, 3.5]: 40 pixels a unit, pixel (x+4, 3.5−y)·40.
    let size = ["--size", "320x200"];
    let green = |c: [u8; 3]| c[1] > 200 && c[0] < 60;
    let orange = |c: [u8; 3]| c[0] > 200 && c[1] > 100 && c[2] < 60;
    let bind = render(&dir, "animated", &size).0;
    let t0 = render(&dir, "animated", &[&size[..], &["--time", "0"]].concat()).0;
    assert!(
        bind == t0,
        "the bind pose equals the animation at t = 0 here"
    );
    // The upper arm stands up at (−1, 1.7); bent at t = 1 it reaches (−1.7, 1.0).
    assert!(green(px(&bind, 120, 72)) && px(&bind, 92, 100) == BG);
    let t1 = render(&dir, "animated", &[&size[..], &["--time", "1"]].concat()).0;
    assert!(green(px(&t1, 92, 100)) && px(&t1, 120, 72) == BG);
    // The morph target raises the quad's top from y = 1 to y = 1 + weight.
    assert!(px(&bind, 200, 88) == BG);
    assert!(orange(px(&t1, 200, 72)));
    let half = render(&dir, "animated", &[&size[..], &["--time", "0.5"]].concat()).0;
    assert!(orange(px(&half, 200, 88)) && px(&half, 200, 72) == BG);
    // Past the last keyframe the pose holds; --animation none is the bind pose.
    let late = render(&dir, "animated", &[&size[..], &["--time", "7"]].concat()).0;
    assert!(late == t1);
    let none = render(
        &dir,
        "animated",
        &[&size[..], &["--animation", "none"]].concat(),
    )
    .0;
    assert!(none == bind);
    // --turntable plays the animation over its frames: frame 0 is t = 0, unturned. (With
    // --two-side: half a turn shows the quads' back faces.)
    let out = dir.join("spin.png");
    let p = scene("animated");
    let o = fixedgl(&[
        "render",
        p.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--size",
        "320x200",
        "--turntable",
        "4",
        "--two-side",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let f0 = image::open(dir.join("spin_000.png")).unwrap().to_rgba8();
    assert!(f0 == t0);
    // Frame 2: t = 0.5 and half a turn, which mirrors the orthographic view: the morph quad
    // keeps the area it has at t = 0.5 (1.5 units², 2400 pixels), not its t = 0 area (1600).
    let f2 = image::open(dir.join("spin_002.png")).unwrap().to_rgba8();
    let (a2, ah) = (count(&f2, orange) as f32, count(&half, orange) as f32);
    assert!((a2 / ah - 1.0).abs() < 0.03 && ah > 2300.0, "{a2} vs {ah}");
}

#[test]
fn textures_are_applied() {
    let dir = tmpdir("g-tex");
    let (blue, red, cream) = ([40, 80, 230], [230, 60, 40], [250, 240, 220]);
    for shade in ["smooth", "flat", "phong"] {
        let (img, err) = render(&dir, "textured", &["--size", "800x200", "--shade", shade]);
        // Quad 0: the 4×4 checker, NEAREST, texel (i, j) 40 pixels square from (20, 20); the
        // lit colour is white (diffuse 1 + ambient 0.2, clamped), so pixels are the texels.
        near(&img, 40, 40, blue, 1);
        near(&img, 80, 40, cream, 1);
        near(&img, 80, 80, red, 1);
        near(&img, 40, 160, cream, 1);
        near(&img, 160, 160, red, 1);
        // Quad 1: KHR_texture_transform (offset 0.5, scale 0.5) shows texels (2..3, 2..3),
        // 80 pixels each: red, cream / cream, red (no blue corner).
        near(&img, 260, 60, red, 1);
        near(&img, 340, 60, cream, 1);
        near(&img, 260, 140, cream, 1);
        near(&img, 340, 140, red, 1);
        // Quad 2: the emissive texture (black base): at the centre, the four middle texels
        // of the glow, 1 − (√½)/4 = 0.823 of (255, 220, 120); dark at the corners.
        near(&img, 500, 100, [210, 181, 99], 2);
        near(&img, 422, 22, [0, 0, 0], 3);
        // Quad 3: its image does not decode: the white base colour, with a warning.
        near(&img, 700, 100, [255, 255, 255], 0);
        assert!(
            err.contains(
                "warning: material 3 'broken': baseColorTexture (texture 3 → image 2 \"broken\" (buffer view)) cannot be used: cannot decode it"
            ) && err.contains("drawn without it"),
            "{err}"
        );
        // KHR_texture_transform is implemented: no "ignoring extension" warning.
        assert!(!err.contains("ignoring extension"), "{err}");
        assert_eq!(err.matches("warning").count(), 1, "{err}");
    }
}

#[test]
fn accum_antialiases_edges() {
    let dir = tmpdir("g-accum");
    // At 801 pixels wide, quad 3's left edge falls on x = 620.5, the centre of pixel 620.
    let (plain, _) = render(&dir, "textured", &["--size", "801x200"]);
    let c = px(&plain, 620, 100);
    assert!(c == BG || c == [255, 255, 255], "{c:?}");
    let (aa, err) = render(&dir, "textured", &["--size", "801x200", "--accum", "8"]);
    // Eight frames shifted by the Halton (2, 3) offsets: some cover pixel 620, some do not.
    let c = px(&aa, 620, 100);
    assert!(
        c.iter().all(|&v| v > BG[2] + 40 && v < 255 - 40),
        "pixel (620, 100) = {c:?}: not between the background and white"
    );
    // Inside the quads nothing changes (a NEAREST texel is 40 pixels wide).
    near(&aa, 700, 100, [255, 255, 255], 1);
    near(&aa, 40, 40, [40, 80, 230], 1);
    near(&aa, 80, 80, [230, 60, 40], 1);
    assert_eq!(err.matches("warning").count(), 1, "{err}");
}

#[test]
fn textured_sphere_modulates_the_lit_colour() {
    let dir = tmpdir("g-tsphere");
    let (img, err) = render(&dir, "textured_sphere", &["--size", "240x240"]);
    assert!(!err.contains("warning"), "{err}");
    // (70, 70) is the normal (−0.5, 0.5, 0.707): headlight diffuse 0.707 + ambient 0.2 = 0.907
    // times the blue texel (40, 80, 230); (70, 170) the same below the equator, green.
    near(&img, 70, 70, [36, 73, 209], 4);
    near(&img, 70, 170, [36, 181, 54], 4);
    // The red column (u = 0.53) at the equator, 20 pixels right of the centre: lit past 1.
    near(&img, 140, 120, [230, 40, 40], 8);
    near(&img, 5, 5, BG, 0);
}
