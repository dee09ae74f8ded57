//! Builds small glTF files for the tests (JSON + an external .bin buffer) in a fresh directory.
#![allow(dead_code)]

use serde_json::{json, Value};
use std::path::{Path, PathBuf};

/// A fresh empty directory under the target's test temp dir.
pub fn tmpdir(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The files in `dir`, sorted.
pub fn files(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// One primitive's data.
pub struct Prim {
    pub positions: Vec<[f32; 3]>,
    pub normals: Option<Vec<[f32; 3]>>,
    pub indices: Option<Vec<u16>>,
    pub mode: u32,
    /// COLOR_0 (RGBA float).
    pub colors: Option<Vec<[f32; 4]>>,
    /// baseColorFactor, metallic, roughness.
    pub material: Option<([f32; 4], f32, f32)>,
}

/// A unit quad in z = 0 from (−1,−1) to (1,1), facing +z, as a fan of 4 vertices.
pub fn quad() -> Prim {
    Prim {
        positions: vec![
            [-1.0, -1.0, 0.0],
            [1.0, -1.0, 0.0],
            [1.0, 1.0, 0.0],
            [-1.0, 1.0, 0.0],
        ],
        normals: Some(vec![[0.0, 0.0, 1.0]; 4]),
        indices: Some(vec![0, 1, 2, 0, 2, 3]),
        mode: 4,
        colors: None,
        material: Some(([0.9, 0.2, 0.1, 1.0], 0.0, 0.5)),
    }
}

/// A glTF document (JSON) with one mesh node per primitive (each child of a root node whose
/// `root` JSON is merged in), `extra_nodes` appended as root nodes, plus `extra` top-level keys.
/// Returns the JSON and the binary buffer.
pub fn document(
    prims: &[Prim],
    root: Value,
    extra_nodes: Vec<Value>,
    extra: Value,
) -> (Value, Vec<u8>) {
    let mut bin: Vec<u8> = Vec::new();
    let mut views = Vec::new();
    let mut accessors = Vec::new();
    let mut meshes = Vec::new();
    let mut materials = Vec::new();
    let mut push = |bytes: Vec<u8>, views: &mut Vec<Value>| {
        bin.resize(bin.len().next_multiple_of(4), 0);
        views.push(json!({"buffer": 0, "byteOffset": bin.len(), "byteLength": bytes.len()}));
        bin.extend(bytes);
        views.len() - 1
    };
    for p in prims {
        let vec3 = |v: &[[f32; 3]]| -> Vec<u8> {
            v.iter().flatten().flat_map(|x| x.to_le_bytes()).collect()
        };
        let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
        for q in &p.positions {
            for k in 0..3 {
                lo[k] = lo[k].min(q[k]);
                hi[k] = hi[k].max(q[k]);
            }
        }
        let v = push(vec3(&p.positions), &mut views);
        accessors.push(json!({"bufferView": v, "componentType": 5126, "count": p.positions.len(), "type": "VEC3", "min": lo, "max": hi}));
        let mut attrs = json!({"POSITION": accessors.len() - 1});
        if let Some(n) = &p.normals {
            let v = push(vec3(n), &mut views);
            accessors.push(
                json!({"bufferView": v, "componentType": 5126, "count": n.len(), "type": "VEC3"}),
            );
            attrs["NORMAL"] = json!(accessors.len() - 1);
        }
        if let Some(c) = &p.colors {
            let v = push(
                c.iter().flatten().flat_map(|x| x.to_le_bytes()).collect(),
                &mut views,
            );
            accessors.push(
                json!({"bufferView": v, "componentType": 5126, "count": c.len(), "type": "VEC4"}),
            );
            attrs["COLOR_0"] = json!(accessors.len() - 1);
        }
        let mut prim = json!({"attributes": attrs, "mode": p.mode});
        if let Some(i) = &p.indices {
            let v = push(i.iter().flat_map(|x| x.to_le_bytes()).collect(), &mut views);
            accessors.push(
                json!({"bufferView": v, "componentType": 5123, "count": i.len(), "type": "SCALAR"}),
            );
            prim["indices"] = json!(accessors.len() - 1);
        }
        if let Some((base, m, r)) = p.material {
            materials.push(json!({"pbrMetallicRoughness": {"baseColorFactor": base, "metallicFactor": m, "roughnessFactor": r}}));
            prim["material"] = json!(materials.len() - 1);
        }
        meshes.push(json!({"primitives": [prim]}));
    }
    bin.resize(bin.len().next_multiple_of(4), 0);
    let mut nodes = vec![root];
    nodes[0]["children"] = json!((1..=prims.len()).collect::<Vec<_>>());
    for i in 0..prims.len() {
        nodes.push(json!({"mesh": i}));
    }
    let first_extra = nodes.len();
    nodes.extend(extra_nodes);
    let mut scene_nodes = vec![0];
    scene_nodes.extend(first_extra..nodes.len());
    let mut doc = json!({
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": scene_nodes}],
        "nodes": nodes,
        "meshes": meshes,
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": bin.len(), "uri": "scene.bin"}],
    });
    if !materials.is_empty() {
        doc["materials"] = json!(materials);
    }
    if let Value::Object(m) = extra {
        for (k, v) in m {
            doc[k] = v;
        }
    }
    (doc, bin)
}

/// Writes `scene.gltf` and `scene.bin` into `dir`; returns the .gltf path.
pub fn write(dir: &Path, doc: &Value, bin: &[u8]) -> PathBuf {
    std::fs::write(dir.join("scene.bin"), bin).unwrap();
    let p = dir.join("scene.gltf");
    std::fs::write(&p, serde_json::to_vec_pretty(doc).unwrap()).unwrap();
    p
}

/// A scene of one quad under a root node, with nothing else.
pub fn quad_scene(dir: &Path) -> PathBuf {
    let (doc, bin) = document(&[quad()], json!({}), vec![], json!({}));
    write(dir, &doc, &bin)
}

/// Standard base64 with padding (for `data:` URIs).
pub fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::new();
    for c in bytes.chunks(3) {
        let n = (c[0] as u32) << 16
            | (*c.get(1).unwrap_or(&0) as u32) << 8
            | *c.get(2).unwrap_or(&0) as u32;
        for k in 0..4 {
            if k <= c.len() {
                s.push(A[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                s.push('=');
            }
        }
    }
    s
}
