//! `fixedgl render` on bad or unusual files (issue 26 item 5) and the command-line conventions
//! (issue 25 item 5): each error names what is wrong and exits with its documented status, and
//! legitimate-but-unusual files render.

mod common;
use common::*;
use serde_json::{json, Value};
use std::path::Path;
use std::process::{Command, Output};

fn fixedgl_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fixedgl"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("run fixedgl")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Renders `scene` into `dir/out.png` (16×16 unless `extra` sets a size).
fn render(dir: &Path, scene: &Path, extra: &[&str]) -> Output {
    let out = dir.join("out.png");
    let mut args = vec![
        "render",
        scene.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ];
    if !extra.contains(&"--size") {
        args.extend(["--size", "16x16"]);
    }
    args.extend_from_slice(extra);
    fixedgl_in(dir, &args)
}

#[track_caller]
fn fails_with(o: &Output, code: i32, needles: &[&str]) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(code), "{e}");
    assert_eq!(e.lines().count(), 1, "not one line: {e}");
    for n in needles {
        assert!(e.contains(n), "{e:?} lacks {n:?}");
    }
}

#[track_caller]
fn ok(o: &Output) {
    assert_eq!(o.status.code(), Some(0), "{}", stderr(o));
}

fn quad_doc() -> (serde_json::Value, Vec<u8>) {
    document(&[quad()], json!({}), vec![], json!({}))
}

#[test]
fn degenerate_cameras_name_the_camera() {
    let dir = tmpdir("v-cams");
    for (cam, needle) in [
        (
            json!({"type": "perspective", "perspective": {"yfov": 0.0, "znear": 0.1}}),
            "yfov 0 is not in (0, π)",
        ),
        (
            json!({"type": "perspective", "perspective": {"yfov": 4.0, "znear": 0.1}}),
            "yfov 4 is not in (0, π)",
        ),
        (
            json!({"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.0}}),
            "znear 0 is not > 0",
        ),
        (
            json!({"type": "perspective", "perspective": {"yfov": 0.8, "znear": 1.0, "zfar": 0.5}}),
            "zfar 0.5 is not > znear 1",
        ),
        (
            json!({"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1, "aspectRatio": 0.0}}),
            "aspectRatio 0 is not > 0",
        ),
        (
            json!({"type": "orthographic", "orthographic": {"xmag": 0.0, "ymag": 1.0, "znear": 0.1, "zfar": 10.0}}),
            "xmag 0 is not a non-zero number",
        ),
        (
            json!({"type": "orthographic", "orthographic": {"xmag": 1.0, "ymag": 1.0, "znear": 5.0, "zfar": 5.0}}),
            "zfar 5 is not > znear 5",
        ),
    ] {
        let mut c = cam;
        c["name"] = json!("bad");
        let nodes = vec![json!({"name": "cam node", "camera": 0, "translation": [0.0, 0.0, 5.0]})];
        let (doc, bin) = document(&[quad()], json!({}), nodes, json!({"cameras": [c]}));
        let p = write(&dir, &doc, &bin);
        let o = render(&dir, &p, &[]);
        fails_with(
            &o,
            1,
            &[
                "camera 0 'bad' on node 2 'cam node'",
                needle,
                "--auto-frame",
            ],
        );
        ok(&render(&dir, &p, &["--auto-frame"]));
    }
    // A camera node whose transform cannot be inverted (scale 0).
    let nodes = vec![json!({"camera": 0, "scale": [0.0, 0.0, 0.0]})];
    let cams =
        json!({"cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}]});
    let (doc, bin) = document(&[quad()], json!({}), nodes, cams);
    let o = render(&dir, &write(&dir, &doc, &bin), &[]);
    fails_with(&o, 1, &["camera 0 on node 2", "not invertible"]);
}

#[test]
fn overflowing_transforms_name_the_node() {
    let dir = tmpdir("v-overflow");
    for (root, needle) in [
        (
            json!({"name": "huge", "scale": [1e38, 1e38, 1e38]}),
            "reaches 1e38",
        ),
        (
            json!({"name": "huge", "translation": [1e38, 0.0, 0.0], "scale": [1e38, 1.0, 1.0]}),
            "reaches",
        ),
        (
            json!({"name": "huge", "translation": [1e39, 0.0, 0.0]}),
            "world transform is not finite",
        ),
    ] {
        let (doc, bin) = document(&[quad()], root, vec![], json!({}));
        let o = render(&dir, &write(&dir, &doc, &bin), &[]);
        // The mesh node (node 1) under "huge" (node 0).
        fails_with(&o, 1, &["node 1", needle]);
    }
    // 1e17 is still drawn (framed like any scene).
    let (doc, bin) = document(
        &[quad()],
        json!({"scale": [1e17, 1e17, 1e17]}),
        vec![],
        json!({}),
    );
    let o = render(&dir, &write(&dir, &doc, &bin), &["--background", "0,0,1"]);
    ok(&o);
    let img = image::open(dir.join("out.png")).unwrap().to_rgba8();
    assert_ne!(
        img.get_pixel(8, 8).0,
        [0, 0, 255, 255],
        "the quad is not drawn"
    );
}

#[test]
fn uris_stay_inside_the_folder() {
    let dir = tmpdir("v-uri");
    let sub = dir.join("model");
    std::fs::create_dir_all(&sub).unwrap();
    let (mut doc, bin) = quad_doc();
    std::fs::write(dir.join("outside.bin"), &bin).unwrap();
    for (uri, needle) in [
        (
            "../outside.bin",
            "'../outside.bin' leads outside the glTF file's folder",
        ),
        ("/etc/passwd", "'/etc/passwd' leads outside"),
        ("%2Fetc%2Fpasswd", "leads outside"),
        (
            "file:///etc/passwd",
            "has a scheme; fixedgl reads relative file paths and data: URIs only",
        ),
    ] {
        doc["buffers"][0]["uri"] = json!(uri);
        let p = sub.join("scene.gltf");
        std::fs::write(&p, serde_json::to_vec(&doc).unwrap()).unwrap();
        fails_with(&render(&sub, &p, &[]), 1, &["buffer 0", needle]);
        if !uri.starts_with("file:") {
            assert!(stderr(&render(&sub, &p, &[])).contains("--allow-outside-paths"));
        }
    }
    // Allowed, the parent's file is read and the scene renders.
    doc["buffers"][0]["uri"] = json!("../outside.bin");
    let p = sub.join("scene.gltf");
    std::fs::write(&p, serde_json::to_vec(&doc).unwrap()).unwrap();
    ok(&render(&sub, &p, &["--allow-outside-paths"]));
}

#[test]
fn deep_hierarchies_render_and_cycles_are_refused() {
    let dir = tmpdir("v-deep");
    for depth in [1000usize, 20000] {
        // root → n1 → … → n(depth), each moving 1/depth along x; the quad on the last one.
        let (mut doc, bin) = quad_doc();
        let mut nodes = vec![json!({"children": [1]})];
        for i in 1..depth {
            nodes.push(json!({"translation": [1.0 / depth as f32, 0.0, 0.0], "children": [i + 1]}));
        }
        nodes.push(json!({"mesh": 0}));
        doc["nodes"] = json!(nodes);
        doc["scenes"][0]["nodes"] = json!([0]);
        let p = write(&dir, &doc, &bin);
        let o = render(
            &dir,
            &p,
            &["--camera", "1,0,4,1,0,0", "--background", "0,0,1"],
        );
        ok(&o);
        let img = image::open(dir.join("out.png")).unwrap().to_rgba8();
        // The quad moved by ≈ 1 along x is centred in the view.
        assert_eq!(img.get_pixel(8, 8).0[0], 255, "depth {depth}");
    }
    // 0 → 1 → 0.
    let (mut doc, bin) = quad_doc();
    doc["nodes"] =
        json!([{"name": "a", "children": [1]}, {"name": "b", "mesh": 0, "children": [0]}]);
    doc["scenes"][0]["nodes"] = json!([0]);
    let o = render(&dir, &write(&dir, &doc, &bin), &[]);
    fails_with(
        &o,
        1,
        &["cycle", "node 0 'a' is its own ancestor", "node 1 'b'"],
    );
    // Two parents.
    doc["nodes"] = json!([{"children": [2]}, {"children": [2]}, {"mesh": 0}]);
    doc["scenes"][0]["nodes"] = json!([0, 1]);
    let o = render(&dir, &write(&dir, &doc, &bin), &[]);
    fails_with(&o, 1, &["node 2 is reached twice"]);
}

#[test]
fn glb_headers_and_data_uris_say_what_is_wrong() {
    let dir = tmpdir("v-glb");
    let p = dir.join("bad.glb");
    let mut glb = fixedgl::DEFAULT_SCENE.to_vec();
    glb[..4].copy_from_slice(b"GLTF");
    std::fs::write(&p, &glb).unwrap();
    fails_with(
        &render(&dir, &p, &[]),
        1,
        &["bad.glb: not a GLB file: bad magic 'GLTF'"],
    );
    glb[..4].copy_from_slice(b"glTF");
    glb[4] = 1;
    std::fs::write(&p, &glb).unwrap();
    fails_with(&render(&dir, &p, &[]), 3, &["GLB version 1", "version 2"]);
    // A JSON file named .glb still loads; a .gltf holding binary says so.
    let (doc, bin) = quad_doc();
    write(&dir, &doc, &bin);
    let j = dir.join("json.glb");
    std::fs::copy(dir.join("scene.gltf"), &j).unwrap();
    ok(&render(&dir, &j, &[]));
    let (mut doc, _) = quad_doc();
    for (payload, needle) in [
        (
            "data:application/octet-stream;base64,AAAA@AAA",
            "invalid base64 character '@' at offset 4",
        ),
        (
            "data:application/octet-stream;base64",
            "no ',' after the media type",
        ),
    ] {
        doc["buffers"][0]["uri"] = json!(payload);
        doc["buffers"][0]["name"] = json!("vertices");
        let p = dir.join("d.gltf");
        std::fs::write(&p, serde_json::to_vec(&doc).unwrap()).unwrap();
        fails_with(
            &render(&dir, &p, &[]),
            1,
            &["buffer 0 'vertices': malformed data URI", needle],
        );
    }
    // glTF 1.0.
    let p = dir.join("old.gltf");
    std::fs::write(&p, br#"{"asset": {"version": "1.0"}, "meshes": {}}"#).unwrap();
    fails_with(&render(&dir, &p, &[]), 3, &["glTF version 1.0", "glTF 2.0"]);
}

#[test]
fn animation_targets_are_checked() {
    // The gltf crate's validation does not look at channel targets.
    let dir = tmpdir("v-anim");
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/gallery/scenes/animated.glb");
    let bytes = std::fs::read(p).unwrap();
    let jl = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let json: serde_json::Value = serde_json::from_slice(&bytes[20..20 + jl]).unwrap();
    for (field, value, needle) in [
        ("node", json!(99), "target.node: node 99 does not exist"),
        (
            "path",
            json!("potation"),
            "target.path: not translation, rotation, scale or weights",
        ),
    ] {
        let mut j = json.clone();
        j["animations"][0]["channels"][0]["target"][field] = value;
        let mut js = serde_json::to_vec(&j).unwrap();
        js.resize(js.len().next_multiple_of(4), b' ');
        let bin = &bytes[20 + jl..];
        let mut glb = b"glTF\x02\0\0\0".to_vec();
        glb.extend(((12 + 8 + js.len() + bin.len()) as u32).to_le_bytes());
        glb.extend((js.len() as u32).to_le_bytes());
        glb.extend(b"JSON");
        glb.extend(&js);
        glb.extend(bin);
        let p = dir.join("anim.glb");
        std::fs::write(&p, &glb).unwrap();
        fails_with(
            &render(&dir, &p, &[]),
            1,
            &["animations[0].channels[0]", needle],
        );
    }
}

#[test]
fn required_extensions_exit_3_and_used_ones_warn() {
    let dir = tmpdir("v-ext");
    let (mut doc, bin) = quad_doc();
    doc["extensionsUsed"] = json!(["KHR_draco_mesh_compression", "KHR_materials_clearcoat"]);
    doc["extensionsRequired"] = json!(["KHR_draco_mesh_compression"]);
    let p = write(&dir, &doc, &bin);
    fails_with(
        &render(&dir, &p, &[]),
        3,
        &[
            "requires extension KHR_draco_mesh_compression",
            "exit status 3",
        ],
    );
    doc["extensionsRequired"] = json!([]);
    let p = write(&dir, &doc, &bin);
    let o = render(&dir, &p, &[]);
    ok(&o);
    let e = stderr(&o);
    assert!(
        e.contains("warning: ignoring extensions KHR_draco_mesh_compression, KHR_materials_clearcoat (not implemented by fixedgl)")
            && e.lines().filter(|l| l.starts_with("warning")).count() == 1,
        "{e}"
    );
}

#[test]
fn output_to_stdout_and_by_extension() {
    let dir = tmpdir("v-out");
    let p = quad_scene(&dir);
    let o = fixedgl_in(
        &dir,
        &["render", p.to_str().unwrap(), "-o", "-", "--size", "20x10"],
    );
    ok(&o);
    let img = image::load_from_memory_with_format(&o.stdout, image::ImageFormat::Png).unwrap();
    assert_eq!((img.width(), img.height()), (20, 10));
    assert_eq!(
        files(&dir),
        ["scene.bin", "scene.gltf"],
        "-o - wrote a file"
    );
    for (name, magic) in [
        ("x.jpg", &b"\xFF\xD8\xFF"[..]),
        ("x.bmp", b"BM"),
        ("x.png", b"\x89PNG"),
        ("x.ppm", b"P6"),
    ] {
        let out = dir.join(name);
        ok(&fixedgl_in(
            &dir,
            &[
                "render",
                p.to_str().unwrap(),
                "-o",
                out.to_str().unwrap(),
                "--size",
                "20x10",
            ],
        ));
        let bytes = std::fs::read(&out).unwrap();
        assert!(bytes.starts_with(magic), "{name}: {:?}", &bytes[..4]);
        let back = image::open(&out).unwrap();
        assert_eq!((back.width(), back.height()), (20, 10), "{name}");
    }
    // Turntable frames keep the extension.
    ok(&fixedgl_in(
        &dir,
        &[
            "render",
            p.to_str().unwrap(),
            "-o",
            dir.join("t.jpg").to_str().unwrap(),
            "--size",
            "8x8",
            "--turntable",
            "2",
        ],
    ));
    assert!(dir.join("t_000.jpg").is_file() && dir.join("t_001.jpg").is_file());
}

#[test]
fn several_inputs_in_one_run() {
    let dir = tmpdir("v-batch");
    let a = dir.join("a");
    std::fs::create_dir_all(&a).unwrap();
    let p1 = quad_scene(&a);
    let p2 = dir.join("default.glb");
    std::fs::write(&p2, fixedgl::DEFAULT_SCENE).unwrap();
    let missing = dir.join("missing.gltf");
    let out = dir.join("out").to_str().unwrap().to_string() + "/";
    let o = fixedgl_in(
        &dir,
        &[
            "render",
            p1.to_str().unwrap(),
            p2.to_str().unwrap(),
            "-o",
            &out,
            "--size",
            "16x12",
        ],
    );
    ok(&o);
    assert_eq!(files(&dir.join("out")), ["default.png", "scene.png"]);
    let e = stderr(&o);
    assert!(
        e.contains("wrote") && e.contains("scene.png") && e.contains("default.png"),
        "{e}"
    );
    // One bad input: the others are still written, exit 1, the error names the file.
    std::fs::remove_dir_all(dir.join("out")).unwrap();
    let o = fixedgl_in(
        &dir,
        &[
            "render",
            missing.to_str().unwrap(),
            p2.to_str().unwrap(),
            "-o",
            &out,
            "-q",
            "--size",
            "16x12",
        ],
    );
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(
        stderr(&o).trim(),
        format!("error: cannot read {}: no such file", missing.display())
    );
    assert_eq!(files(&dir.join("out")), ["default.png"]);
    // Without -o, several inputs write SCENE.png in the current folder; the same stem twice
    // is a usage error.
    let o = fixedgl_in(
        &dir,
        &[
            "render",
            p1.to_str().unwrap(),
            p2.to_str().unwrap(),
            "--size",
            "8x8",
            "-q",
        ],
    );
    ok(&o);
    assert!(dir.join("scene.png").is_file() && dir.join("default.png").is_file());
    let o = fixedgl_in(
        &dir,
        &[
            "render",
            p1.to_str().unwrap(),
            p1.to_str().unwrap(),
            "-o",
            &out,
        ],
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("would both write scene.png"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn quiet_and_verbose() {
    let dir = tmpdir("v-quiet");
    let p = quad_scene(&dir);
    let o = render(&dir, &p, &["--quiet"]);
    ok(&o);
    assert_eq!(stderr(&o), "");
    let o = render(&dir, &p, &["--verbose"]);
    ok(&o);
    let e = stderr(&o);
    assert!(
        e.contains("auto-framed (the file has no camera): eye (")
            && e.contains("lights: GL default LIGHT0"),
        "{e}"
    );
    let o = render(&dir, &p, &["-q", "-v"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn supersampling_smooths_edges() {
    let dir = tmpdir("v-ssaa");
    let p = quad_scene(&dir);
    // The quad seen at an angle: its edges are slanted.
    let cam = [
        "--camera",
        "1.5,0.7,3,0,0,0",
        "--background",
        "0,0,0",
        "--size",
        "64x48",
    ];
    let levels = |extra: &[&str]| -> (usize, (u32, u32)) {
        ok(&render(&dir, &p, &[&cam[..], extra].concat()));
        let img = image::open(dir.join("out.png")).unwrap().to_rgba8();
        // Red levels strictly between the background and the quad's flat red.
        let mid: std::collections::BTreeSet<u8> = img
            .pixels()
            .map(|p| p.0[0])
            .filter(|&r| r > 5 && r < 200)
            .collect();
        (mid.len(), img.dimensions())
    };
    let (plain, d1) = levels(&[]);
    let (ss, d4) = levels(&["--ssaa", "4"]);
    assert_eq!((d1, d4), ((64, 48), (64, 48)));
    assert!(
        plain <= 1 && ss >= 8,
        "intermediate edge levels: {plain} without, {ss} with --ssaa 4"
    );
}

#[test]
fn texture_images_are_read_or_named_in_a_warning() {
    let dir = tmpdir("v-tex");
    let sub = dir.join("model");
    std::fs::create_dir_all(&sub).unwrap();
    let green = image::RgbImage::from_pixel(4, 4, image::Rgb([40, 200, 60]));
    let mut jpg = std::io::Cursor::new(Vec::new());
    green
        .write_to(&mut jpg, image::ImageFormat::Jpeg)
        .expect("encode jpeg");
    std::fs::write(sub.join("tex.jpg"), jpg.get_ref()).unwrap();
    std::fs::write(dir.join("tex.jpg"), jpg.get_ref()).unwrap();
    let mut png = std::io::Cursor::new(Vec::new());
    image::RgbaImage::from_pixel(2, 2, image::Rgba([40, 200, 60, 255]))
        .write_to(&mut png, image::ImageFormat::Png)
        .expect("encode png");
    let png_uri = format!("data:image/png;base64,{}", base64(png.get_ref()));
    let gif_uri = format!(
        "data:image/gif;base64,{}",
        base64(b"GIF89a\x01\x00\x01\x00\x00\x00\x00;")
    );

    let (doc, bin) = textured_quad_doc();
    let mut doc = doc;
    doc["textures"] = json!([{"source": 0}]);
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = json!({"index": 0});
    std::fs::write(sub.join("scene.bin"), &bin).unwrap();

    let centre = |o: &Output| {
        let p = image::open(sub.join("out.png")).unwrap().to_rgb8();
        (stderr(o), p.get_pixel(8, 8).0)
    };
    // A white base colour: green where the texture is applied, grey-white where it is not.
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = json!([1.0, 1.0, 1.0, 1.0]);
    let textured = |c: [u8; 3]| c[1] > c[0].max(c[2]) + 80;
    let untextured = |c: [u8; 3]| c.iter().all(|&v| v > 150) && c[0].abs_diff(c[1]) < 10;
    let cases: Vec<(Value, Option<&str>, Option<u32>)> = vec![
        (json!({"uri": "tex.jpg"}), None, None),
        (json!({"uri": png_uri}), None, None),
        (
            json!({"uri": "../tex.jpg"}),
            Some("'../tex.jpg' leads outside the glTF file's folder"),
            None,
        ),
        (
            json!({"uri": "missing.png"}),
            Some("'missing.png' does not exist"),
            None,
        ),
        (
            json!({"uri": gif_uri}),
            Some("Gif images are not supported (PNG and JPEG are)"),
            None,
        ),
        (
            json!({"uri": "tex.jpg"}),
            Some("mesh 0 primitive 0 has no TEXCOORD_1"),
            Some(1),
        ),
    ];
    for (image, warning, tex_coord) in cases {
        doc["images"] = json!([image]);
        doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] =
            json!({"index": 0, "texCoord": tex_coord.unwrap_or(0)});
        let p = sub.join("scene.gltf");
        std::fs::write(&p, serde_json::to_vec(&doc).unwrap()).unwrap();
        let o = render(&sub, &p, &[]);
        ok(&o);
        let (e, c) = centre(&o);
        match warning {
            None => {
                assert!(!e.contains("warning"), "{image}: {e}");
                assert!(textured(c), "{image}: centre {c:?}");
            }
            Some(w) => {
                assert!(
                    e.contains("warning: material 0: baseColorTexture (texture 0 → image 0")
                        && e.contains(w)
                        && e.contains("drawn without it"),
                    "{image}: {e}"
                );
                assert!(untextured(c), "{image}: centre {c:?}");
            }
        }
    }
    // KHR_texture_transform may be required: fixedgl implements it.
    doc["images"] = json!([{"uri": "tex.jpg"}]);
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = json!({"index": 0});
    doc["extensionsUsed"] = json!(["KHR_texture_transform"]);
    doc["extensionsRequired"] = json!(["KHR_texture_transform"]);
    let p = sub.join("scene.gltf");
    std::fs::write(&p, serde_json::to_vec(&doc).unwrap()).unwrap();
    let o = render(&sub, &p, &[]);
    ok(&o);
    assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));
}

/// [`quad_doc`] with TEXCOORD_0 (u 0 → 1 left to right, v 0 at the top).
fn textured_quad_doc() -> (Value, Vec<u8>) {
    let (mut doc, mut bin) = quad_doc();
    bin.resize(bin.len().next_multiple_of(4), 0);
    let offset = bin.len();
    for uv in [0.0f32, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0] {
        bin.extend(uv.to_le_bytes());
    }
    let views = doc["bufferViews"].as_array().unwrap().len();
    doc["bufferViews"]
        .as_array_mut()
        .unwrap()
        .push(json!({"buffer": 0, "byteOffset": offset, "byteLength": 32}));
    let accs = doc["accessors"].as_array().unwrap().len();
    doc["accessors"]
        .as_array_mut()
        .unwrap()
        .push(json!({"bufferView": views, "componentType": 5126, "count": 4, "type": "VEC2"}));
    doc["buffers"][0]["byteLength"] = json!(bin.len());
    doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = json!(accs);
    (doc, bin)
}

#[test]
fn occlusion_texture_scales_the_ambient_terms_only() {
    let dir = tmpdir("v-occl");
    let (mut doc, bin) = textured_quad_doc();
    std::fs::write(dir.join("scene.bin"), &bin).unwrap();
    let mut png = std::io::Cursor::new(Vec::new());
    image::RgbaImage::from_fn(2, 1, |x, _| {
        image::Rgba(if x == 0 {
            [0, 9, 9, 255]
        } else {
            [255, 0, 0, 255]
        })
    })
    .write_to(&mut png, image::ImageFormat::Png)
    .expect("encode png");
    let grey = json!([0.5, 0.5, 0.5, 1.0]);
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = grey;
    let at = |args: &[&str], doc: &Value| {
        let p = dir.join("scene.gltf");
        std::fs::write(&p, serde_json::to_vec(doc).unwrap()).unwrap();
        let mut a = vec!["--size", "64x64"];
        a.extend_from_slice(args);
        let o = render(&dir, &p, &a);
        ok(&o);
        assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));
        let img = image::open(dir.join("out.png")).unwrap().to_rgb8();
        (img.get_pixel(24, 32).0, img.get_pixel(40, 32).0)
    };
    // One-pass references: direct + ambient (GL_LIGHT_MODEL_AMBIENT 0.5) and direct alone.
    let both = at(&["--ambient", "0.5,0.5,0.5"], &doc);
    let direct = at(&["--ambient", "0,0,0"], &doc);
    assert!(both.0[0] > direct.0[0] + 40, "{both:?} {direct:?}");
    doc["images"] = json!([{"uri": format!("data:image/png;base64,{}", base64(png.get_ref()))}]);
    doc["samplers"] = json!([{"magFilter": 9728, "minFilter": 9728}]);
    doc["textures"] = json!([{"source": 0, "sampler": 0}]);
    let near = |a: [u8; 3], b: [u8; 3]| a.iter().zip(b).all(|(x, y)| x.abs_diff(y) <= 2);
    for (strength, left) in [(1.0f32, 0.0f32), (0.5, 0.5)] {
        doc["materials"][0]["occlusionTexture"] = json!({"index": 0, "strength": strength});
        let occ = at(&["--ambient", "0.5,0.5,0.5"], &doc);
        // Right half: occlusion 1, as without it. Left half: R = 0 keeps 1 − strength of the
        // ambient term (the G and B of the texel play no part).
        assert!(near(occ.1, both.1), "{occ:?} vs {both:?}");
        let want = |k: usize| {
            let (d, b) = (direct.0[k] as f32, both.0[k] as f32);
            (d + left * (b - d)).round() as u8
        };
        assert!(
            near(occ.0, [want(0), want(1), want(2)]),
            "strength {strength}: {occ:?}, direct {direct:?}, both {both:?}"
        );
    }
}

#[test]
fn the_texcoord_set_is_the_materials_or_the_transforms() {
    let dir = tmpdir("v-texcoord");
    let (mut doc, mut bin) = textured_quad_doc();
    // TEXCOORD_1: u mirrored (1 − u).
    let offset = bin.len();
    for uv in [1.0f32, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0] {
        bin.extend(uv.to_le_bytes());
    }
    let views = doc["bufferViews"].as_array().unwrap().len();
    doc["bufferViews"]
        .as_array_mut()
        .unwrap()
        .push(json!({"buffer": 0, "byteOffset": offset, "byteLength": 32}));
    let accs = doc["accessors"].as_array().unwrap().len();
    doc["accessors"]
        .as_array_mut()
        .unwrap()
        .push(json!({"bufferView": views, "componentType": 5126, "count": 4, "type": "VEC2"}));
    doc["buffers"][0]["byteLength"] = json!(bin.len());
    doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] = json!(accs);
    std::fs::write(dir.join("scene.bin"), &bin).unwrap();
    let mut png = std::io::Cursor::new(Vec::new());
    image::RgbaImage::from_fn(2, 1, |x, _| {
        image::Rgba(if x == 0 {
            [220, 30, 30, 255]
        } else {
            [30, 30, 220, 255]
        })
    })
    .write_to(&mut png, image::ImageFormat::Png)
    .expect("encode png");
    doc["images"] = json!([{"uri": format!("data:image/png;base64,{}", base64(png.get_ref()))}]);
    doc["samplers"] = json!([{"magFilter": 9728, "minFilter": 9728}]);
    doc["textures"] = json!([{"source": 0, "sampler": 0}]);
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = json!([1.0, 1.0, 1.0, 1.0]);
    doc["extensionsUsed"] = json!(["KHR_texture_transform"]);
    let mut left = |info: Value| {
        doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = info;
        let p = dir.join("scene.gltf");
        std::fs::write(&p, serde_json::to_vec(&doc).unwrap()).unwrap();
        let o = render(&dir, &p, &["--size", "64x64"]);
        ok(&o);
        assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));
        let c = image::open(dir.join("out.png"))
            .unwrap()
            .to_rgb8()
            .get_pixel(20, 32)
            .0
            .map(u16::from);
        if c[0] > 2 * c[2] {
            "red"
        } else if c[2] > 2 * c[0] {
            "blue"
        } else {
            panic!("{c:?}")
        }
    };
    assert_eq!(left(json!({"index": 0})), "red");
    assert_eq!(left(json!({"index": 0, "texCoord": 1})), "blue");
    // KHR_texture_transform's texCoord overrides the textureInfo's.
    assert_eq!(
        left(json!({"index": 0, "texCoord": 0,
            "extensions": {"KHR_texture_transform": {"texCoord": 1}}})),
        "blue"
    );
    assert_eq!(
        left(json!({"index": 0, "texCoord": 1,
            "extensions": {"KHR_texture_transform": {"texCoord": 0}}})),
        "red"
    );
}
