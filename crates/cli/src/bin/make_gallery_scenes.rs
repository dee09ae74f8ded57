//! Writes the gallery's sample scenes, `docs/gallery/scenes/*.glb`: one small scene per
//! `fixedgl render` feature (vertex colours and quantized attributes, alpha modes, double-sided
//! materials, sparse accessors, points and lines, several cameras, a roughness sweep, an
//! emissive lamp, a skinned and morphing animation, textured quads). The tests in
//! `crates/cli/tests/gallery.rs` probe pixels of these files at known places; most scenes use
//! orthographic cameras so that a world position maps to a known pixel.
//!
//! Run: `cargo run -p fixedgl --bin make_gallery_scenes [OUT_DIR]`.

use glam::{Mat4, Quat, Vec3};
use serde_json::{json, Value};
use std::collections::BTreeSet;

/// A glTF document under construction, written as one GLB.
#[derive(Default)]
struct Doc {
    bin: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
    meshes: Vec<Value>,
    materials: Vec<Value>,
    nodes: Vec<Value>,
    roots: Vec<usize>,
    cameras: Vec<Value>,
    lights: Vec<Value>,
    skins: Vec<Value>,
    animations: Vec<Value>,
    images: Vec<Value>,
    samplers: Vec<Value>,
    textures: Vec<Value>,
    used: BTreeSet<&'static str>,
    required: BTreeSet<&'static str>,
}

fn f32s(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_le_bytes()).collect()
}

impl Doc {
    fn view(&mut self, bytes: &[u8], target: Option<u32>) -> usize {
        self.bin.resize(self.bin.len().next_multiple_of(4), 0);
        let mut v = json!({"buffer": 0, "byteOffset": self.bin.len(), "byteLength": bytes.len()});
        if let Some(t) = target {
            v["target"] = json!(t);
        }
        self.views.push(v);
        self.bin.extend_from_slice(bytes);
        self.views.len() - 1
    }

    fn accessor(&mut self, a: Value) -> usize {
        self.accessors.push(a);
        self.accessors.len() - 1
    }

    /// A float accessor of `ty` ("SCALAR", "VEC2", …) over its own view.
    fn floats(&mut self, v: &[f32], ty: &str, n: usize, target: Option<u32>) -> usize {
        let view = self.view(&f32s(v), target);
        self.accessor(
            json!({"bufferView": view, "componentType": 5126, "count": v.len() / n, "type": ty}),
        )
    }

    /// POSITION (with min/max) or another VEC3 float attribute.
    fn vec3(&mut self, v: &[[f32; 3]], minmax: bool) -> usize {
        let flat: Vec<f32> = v.iter().flatten().copied().collect();
        let a = self.floats(&flat, "VEC3", 3, Some(34962));
        if minmax {
            let mut lo = [f32::INFINITY; 3];
            let mut hi = [f32::NEG_INFINITY; 3];
            for p in v {
                for k in 0..3 {
                    lo[k] = lo[k].min(p[k]);
                    hi[k] = hi[k].max(p[k]);
                }
            }
            self.accessors[a]["min"] = json!(lo);
            self.accessors[a]["max"] = json!(hi);
        }
        a
    }

    fn indices(&mut self, i: &[u16]) -> usize {
        let bytes: Vec<u8> = i.iter().flat_map(|x| x.to_le_bytes()).collect();
        let view = self.view(&bytes, Some(34963));
        self.accessor(
            json!({"bufferView": view, "componentType": 5123, "count": i.len(), "type": "SCALAR"}),
        )
    }

    fn material(&mut self, m: Value) -> usize {
        if m.pointer("/extensions/KHR_materials_unlit").is_some() {
            self.used.insert("KHR_materials_unlit");
        }
        if m.pointer("/extensions/KHR_materials_emissive_strength")
            .is_some()
        {
            self.used.insert("KHR_materials_emissive_strength");
        }
        self.materials.push(m);
        self.materials.len() - 1
    }

    /// A mesh of one primitive from positions, optional normals and indices.
    fn mesh(&mut self, name: &str, g: &Geometry, mode: u32, material: usize) -> usize {
        let p = self.vec3(&g.positions, true);
        let mut attrs = json!({"POSITION": p});
        if !g.normals.is_empty() {
            attrs["NORMAL"] = json!(self.vec3(&g.normals, false));
        }
        let mut prim = json!({"attributes": attrs, "mode": mode, "material": material});
        if !g.indices.is_empty() {
            prim["indices"] = json!(self.indices(&g.indices));
        }
        self.mesh_of(name, vec![prim])
    }

    fn mesh_of(&mut self, name: &str, prims: Vec<Value>) -> usize {
        self.meshes.push(json!({"name": name, "primitives": prims}));
        self.meshes.len() - 1
    }

    fn node(&mut self, n: Value) -> usize {
        self.nodes.push(n);
        self.nodes.len() - 1
    }

    fn root(&mut self, n: Value) -> usize {
        let i = self.node(n);
        self.roots.push(i);
        i
    }

    /// An orthographic camera on +z looking down −z at the z = 0 plane, half height `ymag`.
    fn ortho_front(&mut self, name: &str, center: [f32; 2], ymag: f32, aspect: f32) {
        self.cameras
            .push(json!({"name": name, "type": "orthographic",
            "orthographic": {"xmag": ymag * aspect, "ymag": ymag, "znear": 0.5, "zfar": 30.0}}));
        self.root(json!({"name": name, "camera": self.cameras.len() - 1,
            "translation": [center[0], center[1], 10.0]}));
    }

    /// A perspective camera at `eye` looking at `target`; `planes` = (znear, zfar).
    fn perspective(
        &mut self,
        name: &str,
        eye: Vec3,
        target: Vec3,
        yfov: f32,
        aspect: f32,
        planes: (f32, f32),
    ) {
        self.cameras
            .push(json!({"name": name, "type": "perspective",
            "perspective": {"yfov": yfov, "aspectRatio": aspect, "znear": planes.0, "zfar": planes.1}}));
        let world = Mat4::look_at_rh(eye, target, Vec3::Y).inverse();
        let (_, r, t) = world.to_scale_rotation_translation();
        self.root(json!({"name": name, "camera": self.cameras.len() - 1,
            "translation": t.to_array(), "rotation": r.to_array()}));
    }

    fn glb(mut self, name: &str) -> Vec<u8> {
        self.bin.resize(self.bin.len().next_multiple_of(4), 0);
        let mut doc = json!({
            "asset": {"version": "2.0", "generator": "fixedgl make_gallery_scenes"},
            "scene": 0,
            "scenes": [{"name": name, "nodes": self.roots}],
            "nodes": self.nodes,
            "meshes": self.meshes,
            "accessors": self.accessors,
            "bufferViews": self.views,
            "buffers": [{"byteLength": self.bin.len()}],
        });
        let mut put = |k: &str, v: Vec<Value>| {
            if !v.is_empty() {
                doc[k] = json!(v);
            }
        };
        put("materials", self.materials);
        put("cameras", self.cameras);
        put("skins", self.skins);
        put("animations", self.animations);
        put("images", self.images);
        put("samplers", self.samplers);
        put("textures", self.textures);
        if !self.lights.is_empty() {
            self.used.insert("KHR_lights_punctual");
            doc["extensions"] = json!({"KHR_lights_punctual": {"lights": self.lights}});
        }
        if !self.used.is_empty() {
            doc["extensionsUsed"] = json!(self.used);
        }
        if !self.required.is_empty() {
            doc["extensionsRequired"] = json!(self.required);
        }
        let mut js = serde_json::to_vec(&doc).expect("serialize");
        js.resize(js.len().next_multiple_of(4), b' ');
        let total = 12 + 8 + js.len() + 8 + self.bin.len();
        let mut glb = Vec::with_capacity(total);
        glb.extend_from_slice(b"glTF");
        glb.extend_from_slice(&2u32.to_le_bytes());
        glb.extend_from_slice(&(total as u32).to_le_bytes());
        glb.extend_from_slice(&(js.len() as u32).to_le_bytes());
        glb.extend_from_slice(b"JSON");
        glb.extend_from_slice(&js);
        glb.extend_from_slice(&(self.bin.len() as u32).to_le_bytes());
        glb.extend_from_slice(b"BIN\0");
        glb.extend_from_slice(&self.bin);
        glb
    }
}

#[derive(Default)]
struct Geometry {
    positions: Vec<[f32; 3]>,
    normals: Vec<[f32; 3]>,
    indices: Vec<u16>,
}

/// A rectangle in the plane z, counter-clockwise seen from +z (`back`: from −z).
fn rect(x0: f32, y0: f32, x1: f32, y1: f32, z: f32, back: bool) -> Geometry {
    let n = if back { -1.0 } else { 1.0 };
    Geometry {
        positions: vec![[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]],
        normals: vec![[0.0, 0.0, n]; 4],
        indices: if back {
            vec![0, 2, 1, 0, 3, 2]
        } else {
            vec![0, 1, 2, 0, 2, 3]
        },
    }
}

fn sphere(r: f32, slices: u32, stacks: u32) -> Geometry {
    let mut g = Geometry::default();
    for i in 0..=stacks {
        let phi = std::f32::consts::PI * i as f32 / stacks as f32;
        for j in 0..=slices {
            let th = 2.0 * std::f32::consts::PI * j as f32 / slices as f32;
            let n = [phi.sin() * th.sin(), phi.cos(), phi.sin() * th.cos()];
            g.normals.push(n);
            g.positions.push([r * n[0], r * n[1], r * n[2]]);
        }
    }
    let w = slices + 1;
    for i in 0..stacks {
        for j in 0..slices {
            let (a, b, c, d) = (
                i * w + j,
                (i + 1) * w + j,
                (i + 1) * w + j + 1,
                i * w + j + 1,
            );
            g.indices.extend([a, b, c, a, c, d].map(|x| x as u16));
        }
    }
    g
}

fn cube(h: f32) -> Geometry {
    let mut g = Geometry::default();
    for n in [
        Vec3::X,
        Vec3::NEG_X,
        Vec3::Y,
        Vec3::NEG_Y,
        Vec3::Z,
        Vec3::NEG_Z,
    ] {
        let u = if n.y.abs() > 0.5 { Vec3::X } else { Vec3::Y };
        let v = n.cross(u);
        let base = g.positions.len() as u16;
        for (a, b) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            g.positions.push((h * (n + a * u + b * v)).to_array());
            g.normals.push(n.to_array());
        }
        g.indices
            .extend([base, base + 1, base + 2, base, base + 2, base + 3]);
    }
    g
}

fn pbr(name: &str, base: [f32; 4], metallic: f32, roughness: f32) -> Value {
    json!({"name": name, "pbrMetallicRoughness": {"baseColorFactor": base,
        "metallicFactor": metallic, "roughnessFactor": roughness}})
}

fn unlit(name: &str, base: [f32; 4]) -> Value {
    let mut m = pbr(name, base, 0.0, 1.0);
    m["extensions"] = json!({"KHR_materials_unlit": {}});
    m
}

/// COLOR_0 corners as normalized bytes, a quantized quad (normalized shorts and bytes,
/// KHR_mesh_quantization).
fn vertex_colors() -> Doc {
    let mut d = Doc::default();
    d.ortho_front("front", [0.0, 0.0], 1.0, 2.0);
    let white = d.material(pbr("white", [1.0; 4], 0.0, 1.0));
    // Left: corners red, green, blue, white (counter-clockwise from bottom left).
    let g = rect(-1.8, -0.8, -0.2, 0.8, 0.0, false);
    let p = d.vec3(&g.positions, true);
    let n = d.vec3(&g.normals, false);
    let i = d.indices(&g.indices);
    let colors: [[u8; 4]; 4] = [
        [255, 0, 0, 255],
        [0, 255, 0, 255],
        [0, 0, 255, 255],
        [255, 255, 255, 255],
    ];
    let cv = d.view(&colors.concat(), Some(34962));
    let c = d.accessor(json!({"bufferView": cv, "componentType": 5121, "normalized": true, "count": 4, "type": "VEC4"}));
    let left = d.mesh_of("corner colours (COLOR_0 normalized UNSIGNED_BYTE)", vec![json!({
        "attributes": {"POSITION": p, "NORMAL": n, "COLOR_0": c}, "indices": i, "material": white})]);
    d.root(json!({"name": "colours", "mesh": left}));
    // Right: positions as normalized shorts in [−1, 1] scaled by the node, normals as
    // normalized bytes, COLOR_0 as normalized unsigned shorts (0, 0.5, 1).
    let q: [[i16; 3]; 4] = [
        [-32767, -32767, 0],
        [32767, -32767, 0],
        [32767, 32767, 0],
        [-32767, 32767, 0],
    ];
    let mut bytes = Vec::new();
    for v in q {
        for c in v {
            bytes.extend(c.to_le_bytes());
        }
        bytes.extend([0, 0]); // each element padded to 8 bytes (byteStride)
    }
    let pv = d.view(&bytes, Some(34962));
    d.views[pv]["byteStride"] = json!(8);
    let p = d.accessor(
        json!({"bufferView": pv, "componentType": 5122, "normalized": true, "count": 4,
        "type": "VEC3", "min": [-1.0, -1.0, 0.0], "max": [1.0, 1.0, 0.0]}),
    );
    let nv = d.view(&[0u8, 0, 127, 0].repeat(4), Some(34962));
    let n = d.accessor(
        json!({"bufferView": nv, "byteOffset": 0, "componentType": 5120, "normalized": true,
        "count": 4, "type": "VEC3"}),
    );
    d.views[nv]["byteStride"] = json!(4);
    let cb: Vec<u8> = (0..4)
        .flat_map(|_| [0u16, 32768, 65535, 0].map(u16::to_le_bytes).concat())
        .collect();
    let cv = d.view(&cb, Some(34962));
    d.views[cv]["byteStride"] = json!(8);
    let c = d.accessor(json!({"bufferView": cv, "componentType": 5123, "normalized": true, "count": 4, "type": "VEC3"}));
    let i = d.indices(&[0, 1, 2, 0, 2, 3]);
    let right = d.mesh_of("quantized quad (KHR_mesh_quantization)", vec![json!({
        "attributes": {"POSITION": p, "NORMAL": n, "COLOR_0": c}, "indices": i, "material": white})]);
    d.root(json!({"name": "quantized", "mesh": right, "translation": [1.0, 0.0, 0.0], "scale": [0.8, 0.8, 1.0]}));
    d.used.insert("KHR_mesh_quantization");
    d.required.insert("KHR_mesh_quantization");
    d
}

/// OPAQUE with alpha 0.25 (drawn opaque), MASK at 0.5 over an alpha ramp, BLEND over white,
/// and two overlapping BLEND quads listed nearest first (drawn back to front). All unlit.
fn alpha_modes() -> Doc {
    let mut d = Doc::default();
    d.ortho_front("front", [0.0, 0.0], 1.2, 2.5);
    let white = d.material(unlit("white backdrop", [1.0; 4]));
    let back = d.mesh(
        "backdrop",
        &rect(-3.2, -1.3, 3.2, 1.3, -2.0, false),
        4,
        white,
    );
    d.root(json!({"name": "backdrop", "mesh": back}));
    let mut opaque = unlit("OPAQUE red, alpha 0.25", [1.0, 0.0, 0.0, 0.25]);
    opaque["alphaMode"] = json!("OPAQUE");
    let opaque = d.material(opaque);
    let m = d.mesh(
        "opaque",
        &rect(-2.85, -1.0, -1.65, 1.0, 0.0, false),
        4,
        opaque,
    );
    d.root(json!({"name": "opaque", "mesh": m}));
    // MASK: COLOR_0 alpha 0 on the left edge, 1 on the right.
    let mut mask = unlit("MASK green, cutoff 0.5", [0.0, 1.0, 0.0, 1.0]);
    mask["alphaMode"] = json!("MASK");
    mask["alphaCutoff"] = json!(0.5);
    let mask = d.material(mask);
    let g = rect(-1.35, -1.0, -0.15, 1.0, 0.0, false);
    let p = d.vec3(&g.positions, true);
    let c = d.floats(
        &[
            1.0, 1.0, 1.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0,
        ],
        "VEC4",
        4,
        Some(34962),
    );
    let i = d.indices(&g.indices);
    let m = d.mesh_of(
        "mask",
        vec![json!({"attributes": {"POSITION": p, "COLOR_0": c}, "indices": i, "material": mask})],
    );
    d.root(json!({"name": "mask", "mesh": m}));
    let mut blue = unlit("BLEND blue, alpha 0.5", [0.0, 0.0, 1.0, 0.5]);
    blue["alphaMode"] = json!("BLEND");
    let blue = d.material(blue);
    let m = d.mesh("blend", &rect(0.15, -1.0, 1.35, 1.0, 0.0, false), 4, blue);
    d.root(json!({"name": "blend", "mesh": m}));
    let mut red = unlit("BLEND red, alpha 0.5", [1.0, 0.0, 0.0, 0.5]);
    red["alphaMode"] = json!("BLEND");
    let red = d.material(red);
    // Nearest first in the file: only back-to-front sorting draws the blue one first.
    let near = d.mesh(
        "blend near (red)",
        &rect(1.65, -1.0, 2.85, 0.5, 0.5, false),
        4,
        red,
    );
    d.root(json!({"name": "blend near", "mesh": near}));
    let far = d.mesh(
        "blend far (blue)",
        &rect(1.65, -0.5, 2.85, 1.0, 0.0, false),
        4,
        blue,
    );
    d.root(json!({"name": "blend far", "mesh": far}));
    d
}

/// Three quads seen from +z: facing away and doubleSided (drawn, lit on its back), facing away
/// single-sided (culled), and facing the camera under a mirroring node (drawn: its winding is
/// clockwise, which a negative determinant makes the front).
fn double_sided() -> Doc {
    let mut d = Doc::default();
    d.ortho_front("front", [0.0, 0.0], 1.0, 3.0);
    let mut two = pbr("doubleSided orange", [1.0, 0.5, 0.0, 1.0], 0.0, 1.0);
    two["doubleSided"] = json!(true);
    let two = d.material(two);
    let one = d.material(pbr("single-sided orange", [1.0, 0.5, 0.0, 1.0], 0.0, 1.0));
    let m = d.mesh(
        "back face, doubleSided",
        &rect(-2.8, -0.8, -1.2, 0.8, 0.0, true),
        4,
        two,
    );
    d.root(json!({"name": "doubleSided", "mesh": m}));
    let m = d.mesh(
        "back face, single-sided",
        &rect(-0.8, -0.8, 0.8, 0.8, 0.0, true),
        4,
        one,
    );
    d.root(json!({"name": "single-sided", "mesh": m}));
    let m = d.mesh(
        "front face",
        &rect(-0.8, -0.8, 0.8, 0.8, 0.0, false),
        4,
        one,
    );
    d.root(json!({"name": "mirrored", "mesh": m, "translation": [2.0, 0.0, 0.0], "scale": [-1.0, 1.0, 1.0]}));
    d
}

/// A quad whose two top vertices come from a sparse substitution (u16 indices), and a
/// triangle whose accessor has no buffer view at all (every vertex sparse, u8 indices).
fn sparse() -> Doc {
    let mut d = Doc::default();
    d.ortho_front("front", [0.0, 0.0], 1.2, 2.0);
    let teal = d.material(unlit("teal", [0.0, 0.6, 0.6, 1.0]));
    let purple = d.material(unlit("purple", [0.6, 0.0, 0.8, 1.0]));
    // Dense data: a quad from y = −1 to y = 0; sparse moves vertices 2 and 3 to y = 1.
    let dense = [
        [-2.0f32, -1.0, 0.0],
        [-0.5, -1.0, 0.0],
        [-0.5, 0.0, 0.0],
        [-2.0, 0.0, 0.0],
    ];
    let pv = d.view(&f32s(&dense.concat()), Some(34962));
    let iv = d.view(&[2u16, 3].map(u16::to_le_bytes).concat(), None);
    let vv = d.view(&f32s(&[-0.5, 1.0, 0.0, -2.0, 1.0, 0.0]), None);
    let p = d.accessor(
        json!({"bufferView": pv, "componentType": 5126, "count": 4, "type": "VEC3",
        "min": [-2.0, -1.0, 0.0], "max": [-0.5, 1.0, 0.0],
        "sparse": {"count": 2, "indices": {"bufferView": iv, "componentType": 5123},
                   "values": {"bufferView": vv}}}),
    );
    let i = d.indices(&[0, 1, 2, 0, 2, 3]);
    let m = d.mesh_of(
        "sparse top edge",
        vec![json!({"attributes": {"POSITION": p}, "indices": i, "material": teal})],
    );
    d.root(json!({"name": "sparse quad", "mesh": m}));
    let iv = d.view(&[0u8, 1, 2], None);
    let vv = d.view(
        &f32s(&[0.5, -1.0, 0.0, 2.0, -1.0, 0.0, 1.25, 1.0, 0.0]),
        None,
    );
    let p = d.accessor(json!({"componentType": 5126, "count": 3, "type": "VEC3",
        "min": [0.5, -1.0, 0.0], "max": [2.0, 1.0, 0.0],
        "sparse": {"count": 3, "indices": {"bufferView": iv, "componentType": 5121},
                   "values": {"bufferView": vv}}}));
    let m = d.mesh_of(
        "sparse-only triangle",
        vec![json!({"attributes": {"POSITION": p}, "material": purple})],
    );
    d.root(json!({"name": "sparse triangle", "mesh": m}));
    d
}

/// World x of pixel column `px` (its centre) in a `w`-pixel image of half width `xmag`.
fn col(px: u32, w: u32, xmag: f32) -> f32 {
    ((px as f32 + 0.5) / w as f32 * 2.0 - 1.0) * xmag
}

fn row(py_from_top: u32, h: u32, ymag: f32) -> f32 {
    (1.0 - (py_from_top as f32 + 0.5) / h as f32 * 2.0) * ymag
}

/// Every primitive mode on a 300×200 grid (ymag 2, xmag 3: 50 pixels a unit), vertices on
/// pixel centres: POINTS, LINES, LINE_STRIP and LINE_LOOP (unlit: no normals), a lit LINES
/// with normals, TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN.
fn lines_points() -> Doc {
    let (w, h, ymag, xmag) = (300, 200, 2.0, 3.0);
    let mut d = Doc::default();
    d.ortho_front("front", [0.0, 0.0], ymag, xmag / ymag);
    let pt = |x: u32, y: u32| [col(x, w, xmag), row(y, h, ymag), 0.0];
    let prim = |d: &mut Doc,
                name: &str,
                mode: u32,
                verts: Vec<[f32; 3]>,
                normals: bool,
                base: [f32; 4]| {
        let mat = d.material(pbr(name, base, 0.0, 1.0));
        let p = d.vec3(&verts, true);
        let mut attrs = json!({"POSITION": p});
        if normals {
            attrs["NORMAL"] = json!(d.vec3(&vec![[0.0, 0.0, 1.0]; verts.len()], false));
        }
        let m = d.mesh_of(
            name,
            vec![json!({"attributes": attrs, "mode": mode, "material": mat})],
        );
        d.root(json!({"name": name, "mesh": m}));
    };
    prim(
        &mut d,
        "POINTS",
        0,
        vec![pt(20, 20), pt(40, 20), pt(60, 20)],
        false,
        [1.0, 0.0, 0.0, 1.0],
    );
    prim(
        &mut d,
        "LINES",
        1,
        vec![pt(90, 20), pt(140, 20), pt(90, 40), pt(140, 40)],
        false,
        [0.0, 1.0, 0.0, 1.0],
    );
    let square = |x0: u32, y0: u32| {
        vec![
            pt(x0, y0 + 40),
            pt(x0 + 40, y0 + 40),
            pt(x0 + 40, y0),
            pt(x0, y0),
        ]
    };
    prim(
        &mut d,
        "LINE_STRIP",
        3,
        square(20, 70),
        false,
        [0.2, 0.4, 1.0, 1.0],
    );
    prim(
        &mut d,
        "LINE_LOOP",
        2,
        square(90, 70),
        false,
        [1.0, 1.0, 0.0, 1.0],
    );
    prim(
        &mut d,
        "LINES lit (with normals)",
        1,
        vec![pt(170, 20), pt(280, 20)],
        true,
        [0.5, 0.0, 0.5, 1.0],
    );
    prim(
        &mut d,
        "TRIANGLES",
        4,
        vec![pt(170, 110), pt(210, 110), pt(190, 70)],
        false,
        [0.0, 0.5, 0.5, 1.0],
    );
    prim(
        &mut d,
        "TRIANGLE_STRIP",
        5,
        vec![pt(230, 110), pt(270, 110), pt(230, 70), pt(270, 70)],
        false,
        [0.5, 0.5, 0.0, 1.0],
    );
    let c = (70, 160);
    let mut fan = vec![pt(c.0, c.1)];
    for k in 0..=6 {
        let a = std::f32::consts::TAU * k as f32 / 6.0;
        fan.push([
            col(c.0, w, xmag) + 0.5 * a.cos(),
            row(c.1, h, ymag) + 0.5 * a.sin(),
            0.0,
        ]);
    }
    prim(&mut d, "TRIANGLE_FAN", 6, fan, false, [0.6, 0.3, 0.1, 1.0]);
    d
}

/// A red sphere and a blue cube with four cameras: a perspective front view with clip planes
/// 0.001-1e7 (the depth range a 24-bit buffer cannot hold), an orthographic close-up of the
/// sphere, a perspective close-up of the cube, and a camera looking away from everything.
fn cameras() -> Doc {
    let mut d = Doc::default();
    let red = d.material(pbr("red", [0.8, 0.1, 0.1, 1.0], 0.0, 0.5));
    let blue = d.material(pbr("blue", [0.1, 0.2, 0.9, 1.0], 0.0, 0.5));
    let s = d.mesh("sphere", &sphere(0.6, 32, 16), 4, red);
    d.root(json!({"name": "sphere", "mesh": s, "translation": [-1.5, 0.0, 0.0]}));
    let c = d.mesh("cube", &cube(0.5), 4, blue);
    d.root(
        json!({"name": "cube", "mesh": c, "translation": [1.5, 0.0, 0.0],
        "rotation": Quat::from_rotation_y(0.6).to_array()}),
    );
    d.perspective(
        "front, near 0.001 far 1e7",
        Vec3::new(0.0, 1.0, 6.0),
        Vec3::ZERO,
        0.7,
        1.5,
        (0.001, 1e7),
    );
    d.cameras.push(
        json!({"name": "sphere close-up (orthographic)", "type": "orthographic",
        "orthographic": {"xmag": 1.05, "ymag": 0.7, "znear": 0.1, "zfar": 20.0}}),
    );
    d.root(json!({"name": "sphere close-up", "camera": 1, "translation": [-1.5, 0.0, 5.0]}));
    d.perspective(
        "cube close-up",
        Vec3::new(1.5, 1.2, 2.4),
        Vec3::new(1.5, 0.0, 0.0),
        0.6,
        1.5,
        (0.1, 50.0),
    );
    d.perspective(
        "looking away",
        Vec3::new(0.0, 0.0, 6.0),
        Vec3::new(0.0, 0.0, 12.0),
        0.7,
        1.5,
        (0.1, 50.0),
    );
    d
}

/// Six red plastic spheres, roughness 0, 0.2, …, 1, under the headlight (no lights).
fn roughness_sweep() -> Doc {
    let mut d = Doc::default();
    d.ortho_front("front", [0.0, 0.0], 0.75, 4.0);
    // One sphere's accessors, shared by six meshes.
    let g = sphere(0.4, 48, 24);
    let p = d.vec3(&g.positions, true);
    let n = d.vec3(&g.normals, false);
    let i = d.indices(&g.indices);
    for k in 0..6 {
        let r = k as f32 / 5.0;
        let m = d.material(pbr(
            &format!("roughness {r:.1}"),
            [0.6, 0.05, 0.05, 1.0],
            0.0,
            r,
        ));
        let s = d.mesh_of(
            &format!("sphere {r:.1}"),
            vec![json!({
            "attributes": {"POSITION": p, "NORMAL": n}, "indices": i, "material": m})],
        );
        d.root(json!({"name": format!("roughness {r:.1}"), "mesh": s, "translation": [-2.5 + k as f32, 0.0, 0.0]}));
    }
    d
}

/// A lamp: an emissive sphere (emissiveFactor (0.25, 0.2, 0.05) × KHR_materials_emissive_strength
/// 4) with a point light inside it, over a floor.
fn emissive_lamp() -> Doc {
    let mut d = Doc::default();
    let floor = d.material(pbr("floor", [0.7, 0.7, 0.7, 1.0], 0.0, 0.9));
    let mut lamp = pbr("lamp", [0.0, 0.0, 0.0, 1.0], 0.0, 1.0);
    lamp["emissiveFactor"] = json!([0.25, 0.2, 0.05]);
    lamp["extensions"] = json!({"KHR_materials_emissive_strength": {"emissiveStrength": 4.0}});
    let lamp = d.material(lamp);
    // A 16 × 16 grid in y = 0 facing +y (per-vertex lighting needs vertices near the lamp).
    let mut g = Geometry::default();
    let n = 16u16;
    for i in 0..=n {
        for j in 0..=n {
            let (x, z) = (
                -3.0 + 6.0 * j as f32 / n as f32,
                -3.0 + 6.0 * i as f32 / n as f32,
            );
            g.positions.push([x, 0.0, z]);
            g.normals.push([0.0, 1.0, 0.0]);
        }
    }
    for i in 0..n {
        for j in 0..n {
            let (a, b, c, e) = (
                i * (n + 1) + j,
                (i + 1) * (n + 1) + j,
                (i + 1) * (n + 1) + j + 1,
                i * (n + 1) + j + 1,
            );
            g.indices.extend([a, b, c, a, c, e]);
        }
    }
    let f = d.mesh("floor", &g, 4, floor);
    d.root(json!({"name": "floor", "mesh": f}));
    let s = d.mesh("lamp", &sphere(0.25, 24, 12), 4, lamp);
    d.lights.push(
        json!({"name": "lamp light", "type": "point", "color": [1.0, 0.85, 0.4], "intensity": 2.0}),
    );
    d.root(
        json!({"name": "lamp", "mesh": s, "translation": [0.0, 0.6, 0.0],
        "extensions": {"KHR_lights_punctual": {"light": 0}}}),
    );
    d.perspective(
        "view",
        Vec3::new(0.0, 2.2, 4.0),
        Vec3::new(0.0, 0.3, 0.0),
        0.8,
        1.5,
        (0.1, 30.0),
    );
    d
}

/// A two-joint skinned arm and a morphing quad, both animated by animation 0 "bend" (t 0 → 1:
/// the upper joint turns 90° about z, the morph weight goes 0 → 1). Orthographic, ymag 2.5.
fn animated() -> Doc {
    let mut d = Doc::default();
    d.ortho_front("front", [0.0, 1.0], 2.5, 1.6);
    let green = d.material(pbr("green", [0.1, 0.8, 0.2, 1.0], 0.0, 1.0));
    let orange = d.material(pbr("orange", [0.9, 0.5, 0.1, 1.0], 0.0, 1.0));
    // The arm: x in [−0.25, 0.25], y in [0, 2], rows at y = 0, 1, 2; row 0 and 1 on joint 0,
    // row 2 on joint 1 (the elbow at y = 1).
    let mut pos = Vec::new();
    for y in [0.0, 1.0, 2.0] {
        pos.push([-0.25, y, 0.0]);
        pos.push([0.25, y, 0.0]);
    }
    let p = d.vec3(&pos, true);
    let n = d.vec3(&[[0.0, 0.0, 1.0]; 6], false);
    let joints: Vec<u8> = [0u8, 0, 0, 0, 1, 1]
        .iter()
        .flat_map(|&j| [j, 0, 0, 0])
        .collect();
    let jv = d.view(&joints, Some(34962));
    let ja =
        d.accessor(json!({"bufferView": jv, "componentType": 5121, "count": 6, "type": "VEC4"}));
    let wa = d.floats(&[1.0, 0.0, 0.0, 0.0].repeat(6), "VEC4", 4, Some(34962));
    let i = d.indices(&[0, 1, 3, 0, 3, 2, 2, 3, 5, 2, 5, 4]);
    let arm = d.mesh_of(
        "arm",
        vec![json!({"attributes": {"POSITION": p, "NORMAL": n,
        "JOINTS_0": ja, "WEIGHTS_0": wa}, "indices": i, "material": green})],
    );
    let ibm = d.floats(
        &[
            Mat4::IDENTITY.to_cols_array(),
            Mat4::from_translation(Vec3::new(0.0, -1.0, 0.0)).to_cols_array(),
        ]
        .concat(),
        "MAT4",
        16,
        None,
    );
    // Nodes: the skinned mesh, joint 0 (shoulder) and its child joint 1 (elbow).
    let elbow = d.node(json!({"name": "elbow", "translation": [0.0, 1.0, 0.0]}));
    let shoulder =
        d.root(json!({"name": "shoulder", "translation": [-1.0, 0.0, 0.0], "children": [elbow]}));
    d.skins
        .push(json!({"name": "arm skin", "joints": [shoulder, elbow], "inverseBindMatrices": ibm}));
    d.root(json!({"name": "arm", "mesh": arm, "skin": 0}));
    // The morphing quad: x in [0.5, 1.5], y in [0, 1]; target 0 raises the top edge by 1.
    let g = rect(0.5, 0.0, 1.5, 1.0, 0.0, false);
    let p = d.vec3(&g.positions, true);
    let n = d.vec3(&g.normals, false);
    let t = d.vec3(
        &[
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ],
        true,
    );
    let i = d.indices(&g.indices);
    let q = d.mesh_of(
        "morphing quad",
        vec![json!({"attributes": {"POSITION": p, "NORMAL": n},
        "targets": [{"POSITION": t}], "indices": i, "material": orange})],
    );
    d.meshes[q]["weights"] = json!([0.0]);
    let morph = d.root(json!({"name": "morph", "mesh": q}));
    // Animation 0: t = 0 → 1.
    let times = d.floats(&[0.0, 1.0], "SCALAR", 1, None);
    d.accessors[times]["min"] = json!([0.0]);
    d.accessors[times]["max"] = json!([1.0]);
    let q90 = Quat::from_rotation_z(std::f32::consts::FRAC_PI_2);
    let rot = d.floats(
        &[[0.0, 0.0, 0.0, 1.0], q90.to_array()].concat(),
        "VEC4",
        4,
        None,
    );
    let w = d.floats(&[0.0, 1.0], "SCALAR", 1, None);
    d.animations.push(json!({"name": "bend", "samplers": [
            {"input": times, "output": rot, "interpolation": "LINEAR"},
            {"input": times, "output": w, "interpolation": "LINEAR"}],
        "channels": [
            {"sampler": 0, "target": {"node": elbow, "path": "rotation"}},
            {"sampler": 1, "target": {"node": morph, "path": "weights"}}]}));
    d
}

fn png(img: &image::RgbaImage) -> Vec<u8> {
    let mut png = std::io::Cursor::new(Vec::new());
    img.write_to(&mut png, image::ImageFormat::Png)
        .expect("encode png");
    png.into_inner()
}

/// Four textured quads side by side (orthographic, xmag 4, ymag 1: 800×200 pixels puts each
/// quad at 160×160 pixels from x = 20 + 200·i, y = 20): 0, a 4×4 checker (red and cream, its
/// top-left texel blue) with NEAREST filters and CLAMP_TO_EDGE; 1, the same image through
/// KHR_texture_transform (offset 0.5, scale 0.5: its bottom-right 2×2 texels), REPEAT; 2, an
/// emissive "lamp" modelled by texture mapping (black base, an 8×8 radial glow as
/// emissiveTexture, default sampler: LINEAR, mipmapped); 3, a texture whose image does not
/// decode, drawn with its factors (white) and named in a warning.
fn textured() -> Doc {
    let mut d = Doc::default();
    d.ortho_front("front", [0.0, 0.0], 1.0, 4.0);
    let checker = image::RgbaImage::from_fn(4, 4, |x, y| {
        image::Rgba(if (x, y) == (0, 0) {
            [40, 80, 230, 255]
        } else if (x + y) % 2 == 0 {
            [230, 60, 40, 255]
        } else {
            [250, 240, 220, 255]
        })
    });
    let glow = image::RgbaImage::from_fn(8, 8, |x, y| {
        let r = (x as f32 + 0.5 - 4.0).hypot(y as f32 + 0.5 - 4.0);
        let v = (1.0 - r / 4.0).clamp(0.0, 1.0);
        image::Rgba([
            (255.0 * v).round() as u8,
            (220.0 * v).round() as u8,
            (120.0 * v).round() as u8,
            255,
        ])
    });
    for (name, bytes) in [
        ("checker", png(&checker)),
        ("glow", png(&glow)),
        ("broken", b"this is not a PNG file".to_vec()),
    ] {
        let v = d.view(&bytes, None);
        d.images
            .push(json!({"name": name, "bufferView": v, "mimeType": "image/png"}));
    }
    d.samplers
        .push(json!({"magFilter": 9728, "minFilter": 9728, "wrapS": 33071, "wrapT": 33071}));
    d.samplers
        .push(json!({"magFilter": 9728, "minFilter": 9728, "wrapS": 10497, "wrapT": 10497}));
    d.textures.push(json!({"source": 0, "sampler": 0}));
    d.textures.push(json!({"source": 0, "sampler": 1}));
    d.textures.push(json!({"source": 1}));
    d.textures.push(json!({"source": 2}));
    let mut m0 = pbr("checker", [1.0; 4], 0.0, 1.0);
    m0["pbrMetallicRoughness"]["baseColorTexture"] = json!({"index": 0});
    let mut m1 = pbr("checker, transformed", [1.0; 4], 0.0, 1.0);
    m1["pbrMetallicRoughness"]["baseColorTexture"] = json!({"index": 1, "extensions":
        {"KHR_texture_transform": {"offset": [0.5, 0.5], "scale": [0.5, 0.5]}}});
    d.used.insert("KHR_texture_transform");
    let mut m2 = pbr("lamp", [0.0, 0.0, 0.0, 1.0], 0.0, 1.0);
    m2["emissiveTexture"] = json!({"index": 2});
    m2["emissiveFactor"] = json!([1.0, 1.0, 1.0]);
    let mut m3 = pbr("broken", [1.0; 4], 0.0, 1.0);
    m3["pbrMetallicRoughness"]["baseColorTexture"] = json!({"index": 3});
    // UV (0, 0) at each quad's top-left corner (glTF's UV origin is the image's top-left).
    let uv = d.floats(
        &[0.0, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0],
        "VEC2",
        2,
        Some(34962),
    );
    for (k, m) in [m0, m1, m2, m3].into_iter().enumerate() {
        let m = d.material(m);
        let x = -3.0 + 2.0 * k as f32;
        let g = rect(x - 0.8, -0.8, x + 0.8, 0.8, 0.0, false);
        let p = d.vec3(&g.positions, true);
        let n = d.vec3(&g.normals, false);
        let i = d.indices(&g.indices);
        let q = d.mesh_of(
            &format!("textured quad {k}"),
            vec![json!({"attributes": {"POSITION": p, "NORMAL": n,
            "TEXCOORD_0": uv}, "indices": i, "material": m})],
        );
        d.root(json!({"name": format!("quad {k}"), "mesh": q}));
    }
    d
}

/// A lit, mipmapped textured sphere (radius 1, orthographic ymag 1.2: 240×240 pixels puts its
/// centre at (120, 120) and 100 pixels to the unit) under the GL headlight. Its 16×8 texture is
/// blue above the equator and green below, with a red column at u ∈ [0.5, 0.5625); the UVs
/// (u = 0.5 + θ/2π, v = φ/π, REPEAT) put u = 0.5 at the front, so the red band runs from the
/// front meridian 22.5° to the right. Default sampler (LINEAR, LINEAR_MIPMAP_LINEAR), rough
/// (no highlight).
fn textured_sphere() -> Doc {
    let mut d = Doc::default();
    d.ortho_front("front", [0.0, 0.0], 1.2, 1.0);
    let tex = image::RgbaImage::from_fn(16, 8, |x, y| {
        image::Rgba(if x == 8 {
            [230, 40, 40, 255]
        } else if y < 4 {
            [40, 80, 230, 255]
        } else {
            [40, 200, 60, 255]
        })
    });
    let v = d.view(&png(&tex), None);
    d.images
        .push(json!({"name": "bands", "bufferView": v, "mimeType": "image/png"}));
    d.textures.push(json!({"source": 0}));
    let mut m = pbr("bands", [1.0; 4], 0.0, 1.0);
    m["pbrMetallicRoughness"]["baseColorTexture"] = json!({"index": 0});
    let m = d.material(m);
    let (slices, stacks) = (48u32, 24u32);
    let g = sphere(1.0, slices, stacks);
    let mut uv = Vec::new();
    for i in 0..=stacks {
        for j in 0..=slices {
            uv.extend([0.5 + j as f32 / slices as f32, i as f32 / stacks as f32]);
        }
    }
    let p = d.vec3(&g.positions, true);
    let n = d.vec3(&g.normals, false);
    let t = d.floats(&uv, "VEC2", 2, Some(34962));
    let i = d.indices(&g.indices);
    let s = d.mesh_of(
        "sphere",
        vec![
            json!({"attributes": {"POSITION": p, "NORMAL": n, "TEXCOORD_0": t},
        "indices": i, "material": m}),
        ],
    );
    d.root(json!({"name": "sphere", "mesh": s}));
    d
}

/// The scenes, by file name.
fn scenes() -> Vec<(&'static str, Doc)> {
    vec![
        ("vertex_colors", vertex_colors()),
        ("alpha_modes", alpha_modes()),
        ("double_sided", double_sided()),
        ("sparse", sparse()),
        ("lines_points", lines_points()),
        ("cameras", cameras()),
        ("roughness_sweep", roughness_sweep()),
        ("emissive_lamp", emissive_lamp()),
        ("animated", animated()),
        ("textured", textured()),
        ("textured_sphere", textured_sphere()),
    ]
}

fn main() {
    let out = std::path::PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "docs/gallery/scenes".to_string()),
    );
    if let Err(e) = std::fs::create_dir_all(&out) {
        eprintln!("error: cannot create {}: {e}", out.display());
        std::process::exit(1);
    }
    for (name, doc) in scenes() {
        let path = out.join(format!("{name}.glb"));
        let glb = doc.glb(name);
        std::fs::write(&path, &glb).unwrap_or_else(|e| {
            eprintln!("error: cannot write {}: {e}", path.display());
            std::process::exit(1)
        });
        println!("wrote {} ({} bytes)", path.display(), glb.len());
    }
}
