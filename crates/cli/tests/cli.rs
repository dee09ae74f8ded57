//! Runs the `fixedgl` binary on bad inputs (one-line error, exit 1, no PNG left) and on small
//! generated scenes (a PNG of the right size, lit where the geometry is).

mod common;
use common::*;
use serde_json::json;
use std::path::Path;
use std::process::{Command, Output};

fn fixedgl(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fixedgl"))
        .args(args)
        .output()
        .expect("run fixedgl")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Exit code 1, exactly one stderr line starting "error:" and containing `needle`, and no
/// file left in `dir` but `inputs`.
fn assert_fails(o: &Output, needle: &str, dir: &Path, inputs: &[&str]) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(1), "stderr: {e}");
    assert_eq!(e.lines().count(), 1, "not one line: {e}");
    assert!(
        e.starts_with("error: ") && e.contains(needle),
        "{e:?} lacks {needle:?}"
    );
    assert!(!e.contains("panicked"), "{e}");
    let mut expect: Vec<String> = inputs.iter().map(|s| s.to_string()).collect();
    expect.sort();
    assert_eq!(files(dir), expect, "files left behind");
}

fn render(dir: &Path, scene: &Path, extra: &[&str]) -> (Output, std::path::PathBuf) {
    let out = dir.join("out.png");
    let mut args = vec![
        "render",
        scene.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    (fixedgl(&args), out)
}

#[test]
fn missing_file() {
    let dir = tmpdir("missing");
    let (o, _) = render(&dir, &dir.join("nope.gltf"), &[]);
    assert_fails(&o, "no such file", &dir, &[]);
}

#[test]
fn truncated_glb() {
    let dir = tmpdir("truncated");
    let p = dir.join("cut.glb");
    std::fs::write(&p, &fixedgl::DEFAULT_SCENE[..1000]).unwrap();
    let (o, _) = render(&dir, &p, &[]);
    assert_fails(&o, "cut.glb", &dir, &["cut.glb"]);
}

#[test]
fn invalid_json() {
    let dir = tmpdir("badjson");
    let p = dir.join("bad.gltf");
    std::fs::write(&p, b"{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [").unwrap();
    let (o, _) = render(&dir, &p, &[]);
    assert_fails(&o, "invalid glTF JSON", &dir, &["bad.gltf"]);
}

#[test]
fn invalid_primitive_mode() {
    let dir = tmpdir("mode");
    let mut q = quad();
    q.mode = 9;
    let (doc, bin) = document(&[q], json!({}), vec![], json!({}));
    let p = write(&dir, &doc, &bin);
    let (o, _) = render(&dir, &p, &[]);
    assert_fails(
        &o,
        "mode: Invalid value",
        &dir,
        &["scene.bin", "scene.gltf"],
    );
}

#[test]
fn missing_buffer_uri() {
    let dir = tmpdir("nobuf");
    let (mut doc, bin) = document(&[quad()], json!({}), vec![], json!({}));
    doc["buffers"][0]["uri"] = json!("elsewhere.bin");
    let p = write(&dir, &doc, &bin);
    let (o, _) = render(&dir, &p, &[]);
    assert_fails(
        &o,
        "'elsewhere.bin' does not exist",
        &dir,
        &["scene.bin", "scene.gltf"],
    );
}

#[test]
fn short_buffer_and_bad_indices() {
    let dir = tmpdir("shortbuf");
    let (doc, bin) = document(&[quad()], json!({}), vec![], json!({}));
    let p = write(&dir, &doc, &bin[..bin.len() - 8]);
    let (o, _) = render(&dir, &p, &[]);
    assert_fails(&o, "buffer 0", &dir, &["scene.bin", "scene.gltf"]);
    let mut q = quad();
    q.indices = Some(vec![0, 1, 7]);
    let (doc, bin) = document(&[q], json!({}), vec![], json!({}));
    let p = write(&dir, &doc, &bin);
    let (o, _) = render(&dir, &p, &[]);
    assert_fails(
        &o,
        "index 7 is out of range",
        &dir,
        &["scene.bin", "scene.gltf"],
    );
}

/// Exit code 2 with clap's usage line, the message containing `needle`, and no file left
/// in `dir` but `inputs`.
fn assert_usage_error(o: &Output, needle: &str, dir: &Path, inputs: &[&str]) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(2), "stderr: {e}");
    assert!(
        e.starts_with("error: ") && e.contains(needle) && e.contains("Usage: fixedgl render"),
        "{e:?} lacks {needle:?} or the usage line"
    );
    let mut expect: Vec<String> = inputs.iter().map(|s| s.to_string()).collect();
    expect.sort();
    assert_eq!(files(dir), expect, "files left behind");
}

#[test]
fn bad_options() {
    let dir = tmpdir("badopts");
    let scene = quad_scene(&dir);
    let inputs = ["scene.bin", "scene.gltf"];
    for (args, needle) in [
        (&["--size", "0x10"][..], "--size"),
        (&["--light", "1,2"][..], "--light"),
        (&["--camera", "0,0,0,0,0,0"][..], "--camera"),
        (&["--shade", "toon"][..], "--shade"),
        (&["--background", "red"][..], "--background"),
        (&["--turntable", "0"][..], "--turntable"),
        (&["--turntable", "many"][..], "--turntable"),
        (&["--ssaa", "9"][..], "--ssaa"),
        (&["--fov", "180"][..], "--fov"),
        (&["--time", "1", "--turntable", "3"][..], "--time"),
        (&["--auto-frame", "--camera-index", "1"][..], "--auto-frame"),
        (&["--no-such-flag"][..], "--no-such-flag"),
    ] {
        let (o, _) = render(&dir, &scene, args);
        assert_usage_error(&o, needle, &dir, &inputs);
    }
    // clap's suggestion for a misspelt flag.
    let (o, _) = render(&dir, &scene, &["--two-sides"]);
    assert!(
        stderr(&o).contains("tip: a similar argument exists: '--two-side'"),
        "{}",
        stderr(&o)
    );
    // Output paths fixedgl cannot honour are usage errors too.
    for (out, needle) in [
        ("x.xyz", "cannot write '.xyz' images"),
        ("noext", "no extension"),
    ] {
        let o = fixedgl(&[
            "render",
            scene.to_str().unwrap(),
            "-o",
            dir.join(out).to_str().unwrap(),
        ]);
        assert_usage_error(&o, needle, &dir, &inputs);
    }
    let o = fixedgl(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        "-",
        "--turntable",
        "2",
    ]);
    assert_usage_error(&o, "-o - writes one PNG", &dir, &inputs);
    let s = scene.to_str().unwrap();
    let o = fixedgl(&["render", s, s, "-o", dir.join("one.png").to_str().unwrap()]);
    assert_usage_error(&o, "2 scenes need a folder for -o", &dir, &inputs);
    // Errors that depend on the scene: exit 1.
    let (o, _) = render(&dir, &scene, &["--light", "3@0,0,1"]);
    assert_fails(&o, "no light 3", &dir, &inputs);
    let (o, _) = render(&dir, &scene, &["--camera-index", "0"]);
    assert_fails(
        &o,
        "--camera-index 0: the scene has 0 cameras",
        &dir,
        &inputs,
    );
    let (o, _) = render(&dir, &scene, &["--animation", "2"]);
    assert_fails(
        &o,
        "--animation 2: the scene has 0 animations",
        &dir,
        &inputs,
    );
    // --accum takes 1 to 64 frames: 0 is a usage error.
    let (o, _) = render(&dir, &scene, &["--accum", "0"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    // Unwritable output: no PNG and no temporary file.
    let o = fixedgl(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        dir.join("no/such/dir/x.png").to_str().unwrap(),
    ]);
    assert_fails(&o, "cannot write", &dir, &inputs);
}

fn rgba(img: &image::RgbaImage, x: u32, y: u32) -> [u8; 4] {
    img.get_pixel(x, y).0
}

#[test]
fn renders_a_lit_quad() {
    let dir = tmpdir("quad");
    let scene = quad_scene(&dir);
    // Camera straight on from z = 4 (40° fov: the quad covers the middle ~70% of the height).
    let (o, out) = render(
        &dir,
        &scene,
        &[
            "--size",
            "64x48",
            "--camera",
            "0,0,4,0,0,0",
            "--background",
            "0,0,1",
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let img = image::open(&out).unwrap().to_rgba8();
    assert_eq!(img.dimensions(), (64, 48));
    // Corner: background blue. Centre: the quad (base (0.9, 0.2, 0.1), roughness 0.5 →
    // specular 0.5, shininess 30) lit by GL's headlight with N·L = N·H = 1:
    // 0.2·base (scene ambient) + base (diffuse) + 0.5 (specular) → (1.58, 0.74, 0.62).
    assert_eq!(rgba(&img, 0, 0), [0, 0, 255, 255]);
    let c = rgba(&img, 32, 24);
    assert_eq!(c[0], 255, "{c:?}");
    assert!(
        (188..=190).contains(&c[1]) && (157..=159).contains(&c[2]),
        "{c:?}"
    );
    assert_eq!(files(&dir), ["out.png", "scene.bin", "scene.gltf"]);
}

#[test]
fn missing_normals_flat_and_smooth() {
    let dir = tmpdir("nonormals");
    let mut q = quad();
    q.normals = None;
    q.mode = 6; // TRIANGLE_FAN, not indexed
    q.indices = None;
    let (doc, bin) = document(&[q], json!({}), vec![], json!({}));
    let scene = write(&dir, &doc, &bin);
    for shade in ["flat", "smooth"] {
        let (o, out) = render(
            &dir,
            &scene,
            &[
                "--size",
                "40x40",
                "--shade",
                shade,
                "--camera",
                "0,0,4,0,0,0",
            ],
        );
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let img = image::open(&out).unwrap().to_rgba8();
        // Computed normal +z faces the headlight: lit, not background.
        assert_eq!(rgba(&img, 20, 20)[0], 255, "{shade}");
    }
}

#[test]
fn light_option_and_too_many_lights() {
    let dir = tmpdir("lights");
    let scene = quad_scene(&dir);
    // A red light only: the quad's green channel keeps only the ambient 0.2·0.2 = 0.04 → 10.
    let (o, out) = render(
        &dir,
        &scene,
        &[
            "--size",
            "32x32",
            "--camera",
            "0,0,4,0,0,0",
            "--light",
            "0,0,5,0;color=1,0,0",
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let c = rgba(&image::open(&out).unwrap().to_rgba8(), 16, 16);
    assert_eq!(c[0], 255);
    assert!((9..=11).contains(&c[1]), "{c:?}");
    let lights: Vec<String> = (0..9).map(|i| format!("0,0,{},0", i + 1)).collect();
    let mut args = vec!["--size", "16x16"];
    for l in &lights {
        args.extend(["--light", l.as_str()]);
    }
    let (o, _) = render(&dir, &scene, &args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).contains("keeping --light 0, --light 1, --light 2, --light 3, --light 4, --light 5, --light 6, --light 7; dropping --light 8"), "{}", stderr(&o));
    // Nine scene lights: a warning, the first eight kept.
    let nodes: Vec<_> = (0..9)
        .map(|i| json!({"extensions": {"KHR_lights_punctual": {"light": i}}}))
        .collect();
    let ls: Vec<_> = (0..9)
        .map(|i| json!({"type": "directional", "name": format!("L{i}")}))
        .collect();
    let (doc, bin) = document(
        &[quad()],
        json!({}),
        nodes,
        json!({"extensionsUsed": ["KHR_lights_punctual"], "extensions": {"KHR_lights_punctual": {"lights": ls}}}),
    );
    let many = write(&dir, &doc, &bin);
    let (o, _) = render(&dir, &many, &["--size", "16x16"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("warning: 9 lights but GL has 8") && e.contains("dropping light 8 'L8'"),
        "{e}"
    );
}

#[test]
fn default_scene_and_turntable() {
    let dir = tmpdir("default");
    let out = dir.join("d.png");
    let o = fixedgl(&["render", "-o", out.to_str().unwrap(), "--size", "80x60"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let img = image::open(&out).unwrap().to_rgba8();
    assert_eq!(img.dimensions(), (80, 60));
    // Lit geometry covers much of the image: many pixels differ from the background.
    let bg = rgba(&img, 0, 0);
    let lit = img.pixels().filter(|p| p.0 != bg).count();
    assert!(lit > 80 * 60 / 3, "{lit} non-background pixels");
    let o = fixedgl(&[
        "render",
        "-o",
        dir.join("t.png").to_str().unwrap(),
        "--size",
        "20x15",
        "--turntable",
        "3",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(
        files(&dir),
        ["d.png", "t_000.png", "t_001.png", "t_002.png"]
    );
    let f0 = std::fs::read(dir.join("t_000.png")).unwrap();
    let f1 = std::fs::read(dir.join("t_001.png")).unwrap();
    assert_ne!(f0, f1, "turntable frames are identical");
    // Frame 0 is the unturned view.
    let single = dir.join("single.png");
    let o = fixedgl(&["render", "-o", single.to_str().unwrap(), "--size", "20x15"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let a = image::open(&single).unwrap().to_rgba8();
    let b = image::open(dir.join("t_000.png")).unwrap().to_rgba8();
    assert!(a == b, "turntable frame 0 differs from the plain render");
}

#[test]
fn light_model_flags_change_the_image() {
    let dir = tmpdir("flags");
    let run = |name: &str, extra: &[&str]| -> Vec<u8> {
        let out = dir.join(name);
        let mut args = vec!["render", "-o", out.to_str().unwrap(), "--size", "96x72"];
        args.extend_from_slice(extra);
        let o = fixedgl(&args);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        image::open(&out).unwrap().to_rgba8().into_raw()
    };
    let plain = run("plain.png", &[]);
    for (name, flag) in [
        ("lv.png", "--local-viewer"),
        ("flat.png", "--shade=flat"),
        ("phong.png", "--shade=phong"),
    ] {
        assert_ne!(run(name, &[flag]), plain, "{flag} changed nothing");
    }
    // Separate specular: vertex colours clamp before the sum, which changes saturated highlights.
    assert_ne!(
        run("sep.png", &["--separate-specular"]),
        plain,
        "--separate-specular changed nothing"
    );
    let amb = run("amb.png", &["--ambient", "0"]);
    assert_ne!(amb, plain, "--ambient changed nothing");
    let bg = run("bg.png", &["--background", "1,1,1"]);
    assert_eq!(&bg[..4], &[255, 255, 255, 255]);
}

#[test]
fn back_faces_are_culled_unless_double_sided() {
    let dir = tmpdir("twoside");
    let scene = quad_scene(&dir);
    // Seen from behind (eye at z = −4) the single-sided quad is culled: background. With
    // --two-side it is drawn with two-sided lighting: GL's headlight shines on the back, the
    // flipped normal faces it, and red saturates.
    for (flag, expect) in [(None, [15, 15, 20]), (Some("--two-side"), [255, 189, 158])] {
        let mut args = vec!["--size", "32x32", "--camera", "0,0,-4,0,0,0"];
        args.extend(flag);
        let (o, out) = render(&dir, &scene, &args);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let c = rgba(&image::open(&out).unwrap().to_rgba8(), 16, 16);
        for k in 0..3 {
            assert!((c[k] as i32 - expect[k]).abs() <= 1, "{flag:?}: {c:?}");
        }
    }
    // doubleSided in the material does the same without the flag.
    let (mut doc, bin) = document(&[quad()], json!({}), vec![], json!({}));
    doc["materials"][0]["doubleSided"] = json!(true);
    let scene = write(&dir, &doc, &bin);
    let (o, out) = render(
        &dir,
        &scene,
        &["--size", "32x32", "--camera", "0,0,-4,0,0,0"],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(rgba(&image::open(&out).unwrap().to_rgba8(), 16, 16)[0], 255);
}

#[test]
fn glb_file_and_orthographic_camera() {
    let dir = tmpdir("glb");
    let glb = dir.join("default.glb");
    std::fs::write(&glb, fixedgl::DEFAULT_SCENE).unwrap();
    let (o, out) = render(&dir, &glb, &["--size", "40x30"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(image::open(&out).unwrap().to_rgba8().dimensions(), (40, 30));
    // The quad (y in [−1, 1]) under an orthographic camera with ymag 2 fills the middle half of
    // the image height: rows 8..24 of 32 hold it, rows 0..8 are background.
    let cam = vec![json!({"translation": [0.0, 0.0, 5.0], "camera": 0})];
    let extra = json!({"cameras": [{"type": "orthographic",
        "orthographic": {"xmag": 2.0, "ymag": 2.0, "znear": 1.0, "zfar": 10.0}}]});
    let (doc, bin) = document(&[quad()], json!({}), cam, extra);
    let scene = write(&dir, &doc, &bin);
    // Without --size the image takes the camera's aspect (xmag / ymag = 1): 800×800.
    let (o, out) = render(&dir, &scene, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(
        image::open(&out).unwrap().to_rgba8().dimensions(),
        (800, 800)
    );
    let (o, out) = render(&dir, &scene, &["--size", "32x32", "--background", "0,0,1"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let img = image::open(&out).unwrap().to_rgba8();
    for y in [0, 7, 24, 31] {
        assert_eq!(rgba(&img, 16, y), [0, 0, 255, 255], "row {y}");
        assert_eq!(rgba(&img, y, 16), [0, 0, 255, 255], "column {y}");
    }
    for y in [8, 16, 23] {
        assert_eq!(rgba(&img, 16, y)[0], 255, "row {y}");
    }
}

#[test]
fn generator_reproduces_the_embedded_scene() {
    let dir = tmpdir("gen");
    let out = dir.join("scene.glb");
    let o = Command::new(env!("CARGO_BIN_EXE_make_default_scene"))
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        std::fs::read(&out).unwrap() == fixedgl::DEFAULT_SCENE,
        "assets/default_scene.glb is stale: rerun make_default_scene"
    );
}

#[test]
fn vertex_colors_drive_ambient_and_diffuse() {
    let dir = tmpdir("colors");
    let mut q = quad();
    q.colors = Some(vec![[0.0, 1.0, 0.0, 1.0]; 4]);
    // White, fully rough (no specular): COLOR_0 alone colours it. Headlight, N·L = 1:
    // 0.2·(0,1,0) + (0,1,0) → (0, 1, 0) after clamping.
    q.material = Some(([1.0, 1.0, 1.0, 1.0], 0.0, 1.0));
    let (doc, bin) = document(&[q], json!({}), vec![], json!({}));
    let scene = write(&dir, &doc, &bin);
    for shade in ["smooth", "flat"] {
        let (o, out) = render(
            &dir,
            &scene,
            &[
                "--size",
                "32x32",
                "--camera",
                "0,0,4,0,0,0",
                "--shade",
                shade,
            ],
        );
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        assert_eq!(
            rgba(&image::open(&out).unwrap().to_rgba8(), 16, 16),
            [0, 255, 0, 255],
            "{shade}"
        );
    }
}

#[test]
fn no_arguments_renders_the_default_scene() {
    let dir = tmpdir("noargs");
    let o = Command::new(env!("CARGO_BIN_EXE_fixedgl"))
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let img = image::open(dir.join("fixedgl.png")).unwrap().to_rgba8();
    assert_eq!(img.dimensions(), (800, 600));
    assert_eq!(files(&dir), ["fixedgl.png"]);
}
