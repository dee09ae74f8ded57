//! Writes the embedded default scene, `crates/cli/assets/default_scene.glb`: a floor, five
//! objects of different materials, and seven KHR_lights_punctual lights (two directional,
//! three positional with attenuation, two spots), seen by a perspective camera.
//!
//! Run: `cargo run -p fixedgl --bin make_default_scene [OUT.glb]`.

use glam::{Mat4, Quat, Vec3};
use serde_json::{json, Value};

#[derive(Default)]
struct Geometry {
    positions: Vec<[f32; 3]>,
    normals: Vec<[f32; 3]>,
    indices: Vec<u32>,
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
            g.indices.extend([a, b, c, a, c, d]);
        }
    }
    g
}

fn torus(major: f32, minor: f32, rings: u32, sides: u32) -> Geometry {
    let mut g = Geometry::default();
    for i in 0..=rings {
        let u = 2.0 * std::f32::consts::PI * i as f32 / rings as f32;
        for j in 0..=sides {
            let v = 2.0 * std::f32::consts::PI * j as f32 / sides as f32;
            let n = [v.cos() * u.cos(), v.sin(), v.cos() * -u.sin()];
            let c = [major * u.cos(), 0.0, -major * u.sin()];
            g.normals.push(n);
            g.positions.push([
                c[0] + minor * n[0],
                c[1] + minor * n[1],
                c[2] + minor * n[2],
            ]);
        }
    }
    let w = sides + 1;
    for i in 0..rings {
        for j in 0..sides {
            let (a, b, c, d) = (
                i * w + j,
                (i + 1) * w + j,
                (i + 1) * w + j + 1,
                i * w + j + 1,
            );
            g.indices.extend([a, b, c, a, c, d]);
        }
    }
    g
}

fn cube(h: f32) -> Geometry {
    let mut g = Geometry::default();
    let faces = [
        Vec3::X,
        Vec3::NEG_X,
        Vec3::Y,
        Vec3::NEG_Y,
        Vec3::Z,
        Vec3::NEG_Z,
    ];
    for n in faces {
        let u = if n.y.abs() > 0.5 { Vec3::X } else { Vec3::Y };
        let v = n.cross(u);
        let base = g.positions.len() as u32;
        for (a, b) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            g.positions.push((h * (n + a * u + b * v)).to_array());
            g.normals.push(n.to_array());
        }
        // u × v = n, so (−u−v, u−v, u+v) runs counter-clockwise seen from outside.
        g.indices
            .extend([base, base + 1, base + 2, base, base + 2, base + 3]);
    }
    g
}

fn grid(half: f32, n: u32) -> Geometry {
    let mut g = Geometry::default();
    for i in 0..=n {
        for j in 0..=n {
            let x = -half + 2.0 * half * j as f32 / n as f32;
            let z = -half + 2.0 * half * i as f32 / n as f32;
            g.positions.push([x, 0.0, z]);
            g.normals.push([0.0, 1.0, 0.0]);
        }
    }
    let w = n + 1;
    for i in 0..n {
        for j in 0..n {
            let (a, b, c, d) = (
                i * w + j,
                (i + 1) * w + j,
                (i + 1) * w + j + 1,
                i * w + j + 1,
            );
            g.indices.extend([a, b, c, a, c, d]);
        }
    }
    g
}

struct Builder {
    bin: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
    meshes: Vec<Value>,
}

impl Builder {
    fn push_view(&mut self, bytes: &[u8], target: u32) -> usize {
        self.bin.resize(self.bin.len().next_multiple_of(4), 0);
        self.views.push(json!({"buffer": 0, "byteOffset": self.bin.len(), "byteLength": bytes.len(), "target": target}));
        self.bin.extend_from_slice(bytes);
        self.views.len() - 1
    }

    fn vec3(&mut self, v: &[[f32; 3]]) -> usize {
        let bytes: Vec<u8> = v.iter().flatten().flat_map(|x| x.to_le_bytes()).collect();
        let view = self.push_view(&bytes, 34962);
        let mut lo = [f32::INFINITY; 3];
        let mut hi = [f32::NEG_INFINITY; 3];
        for p in v {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        self.accessors.push(json!({"bufferView": view, "componentType": 5126, "count": v.len(), "type": "VEC3", "min": lo, "max": hi}));
        self.accessors.len() - 1
    }

    fn mesh(&mut self, name: &str, g: &Geometry, material: usize) -> usize {
        let p = self.vec3(&g.positions);
        let n = self.vec3(&g.normals);
        let bytes: Vec<u8> = g
            .indices
            .iter()
            .flat_map(|&i| (i as u16).to_le_bytes())
            .collect();
        let view = self.push_view(&bytes, 34963);
        self.accessors.push(json!({"bufferView": view, "componentType": 5123, "count": g.indices.len(), "type": "SCALAR"}));
        let i = self.accessors.len() - 1;
        self.meshes.push(json!({"name": name, "primitives": [{"attributes": {"POSITION": p, "NORMAL": n}, "indices": i, "material": material}]}));
        self.meshes.len() - 1
    }
}

fn material(
    name: &str,
    base: [f32; 3],
    metallic: f32,
    roughness: f32,
    emissive: [f32; 3],
) -> Value {
    json!({"name": name, "emissiveFactor": emissive, "pbrMetallicRoughness": {
        "baseColorFactor": [base[0], base[1], base[2], 1.0], "metallicFactor": metallic, "roughnessFactor": roughness}})
}

/// Rotation taking the node's −z (where glTF lights and cameras look) onto `dir`.
fn aim(dir: Vec3) -> Quat {
    Quat::from_rotation_arc(Vec3::NEG_Z, dir.normalize())
}

fn main() {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "crates/cli/assets/default_scene.glb".to_string());
    let materials = vec![
        material("floor", [0.55, 0.55, 0.58], 0.0, 0.8, [0.0; 3]),
        material("gold", [1.0, 0.77, 0.34], 1.0, 0.35, [0.0; 3]),
        material("red plastic", [0.8, 0.08, 0.06], 0.0, 0.3, [0.0; 3]),
        material("blue rubber", [0.1, 0.25, 0.8], 0.0, 0.9, [0.0; 3]),
        material("ivory", [0.92, 0.9, 0.82], 0.0, 0.45, [0.0; 3]),
        material("emerald", [0.05, 0.6, 0.25], 0.0, 0.15, [0.0; 3]),
        material("red glow", [0.0; 3], 0.0, 1.0, [1.0, 0.3, 0.2]),
        material("cyan glow", [0.0; 3], 0.0, 1.0, [0.3, 0.85, 1.0]),
        material("violet glow", [0.0; 3], 0.0, 1.0, [0.75, 0.4, 1.0]),
    ];
    let mut b = Builder {
        bin: Vec::new(),
        views: Vec::new(),
        accessors: Vec::new(),
        meshes: Vec::new(),
    };
    let floor = b.mesh("floor", &grid(4.0, 64), 0);
    let gold = b.mesh("gold sphere", &sphere(0.7, 48, 24), 1);
    let red = b.mesh("red sphere", &sphere(0.55, 40, 20), 2);
    let blue = b.mesh("blue cube", &cube(0.45), 3);
    let ivory = b.mesh("ivory torus", &torus(0.5, 0.18, 48, 20), 4);
    let green = b.mesh("emerald sphere", &sphere(0.35, 32, 16), 5);
    let glow: Vec<usize> = (6..9)
        .map(|m| b.mesh("lamp", &sphere(0.07, 12, 6), m))
        .collect();

    let mut nodes = vec![
        json!({"name": "floor", "mesh": floor}),
        json!({"name": "gold", "mesh": gold, "translation": [-1.3, 0.7, 0.0]}),
        json!({"name": "red", "mesh": red, "translation": [1.35, 0.55, 0.3]}),
        json!({"name": "blue", "mesh": blue, "translation": [0.15, 0.45, -1.4],
               "rotation": Quat::from_rotation_y(0.5).to_array()}),
        json!({"name": "ivory", "mesh": ivory, "translation": [0.0, 0.3, 1.5],
               "rotation": Quat::from_rotation_x(0.35).to_array()}),
        json!({"name": "emerald", "mesh": green, "translation": [2.5, 0.35, -1.1]}),
    ];
    // Lights: (name, KHR light, node translation, aim direction).
    let lamps = [
        ([-2.3, 0.9, 1.4], [1.0, 0.3, 0.2], "red lamp", glow[0]),
        ([2.3, 0.8, 1.7], [0.3, 0.85, 1.0], "cyan lamp", glow[1]),
        ([0.9, 1.7, -2.6], [0.75, 0.4, 1.0], "violet lamp", glow[2]),
    ];
    let mut lights = vec![
        json!({"name": "sun", "type": "directional", "color": [1.0, 0.95, 0.85], "intensity": 0.55}),
        json!({"name": "sky fill", "type": "directional", "color": [0.35, 0.45, 0.7], "intensity": 0.4}),
    ];
    nodes.push(
        json!({"name": "sun", "extensions": {"KHR_lights_punctual": {"light": 0}},
        "rotation": aim(Vec3::new(-0.4, -1.0, -0.5)).to_array()}),
    );
    nodes.push(
        json!({"name": "sky fill", "extensions": {"KHR_lights_punctual": {"light": 1}},
        "rotation": aim(Vec3::new(0.7, -0.35, 0.8)).to_array()}),
    );
    for (pos, color, name, mesh) in lamps {
        lights.push(json!({"name": name, "type": "point", "color": color, "intensity": 3.0}));
        nodes.push(json!({"name": name, "translation": pos, "mesh": mesh,
            "extensions": {"KHR_lights_punctual": {"light": lights.len() - 1}}}));
    }
    let spots = [
        (
            "key spot",
            [0.0, 4.5, 2.6],
            [0.0, 0.2, 0.0],
            [1.0, 1.0, 1.0],
            0.2,
            0.38,
            40.0,
        ),
        (
            "amber spot",
            [-3.6, 3.0, -1.2],
            [-1.3, 0.7, 0.0],
            [1.0, 0.65, 0.25],
            0.12,
            0.26,
            25.0,
        ),
    ];
    for (name, pos, target, color, inner, outer, intensity) in spots {
        lights.push(
            json!({"name": name, "type": "spot", "color": color, "intensity": intensity,
            "spot": {"innerConeAngle": inner, "outerConeAngle": outer}}),
        );
        let dir = Vec3::from(target) - Vec3::from(pos);
        nodes.push(
            json!({"name": name, "translation": pos, "rotation": aim(dir).to_array(),
            "extensions": {"KHR_lights_punctual": {"light": lights.len() - 1}}}),
        );
    }
    // Camera.
    let eye = Vec3::new(0.6, 3.4, 7.6);
    let world = Mat4::look_at_rh(eye, Vec3::new(0.1, 0.45, 0.0), Vec3::Y).inverse();
    let (_, rot, tr) = world.to_scale_rotation_translation();
    nodes.push(json!({"name": "camera", "camera": 0, "translation": tr.to_array(), "rotation": rot.to_array()}));

    b.bin.resize(b.bin.len().next_multiple_of(4), 0);
    let doc = json!({
        "asset": {"version": "2.0", "generator": "fixedgl make_default_scene"},
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": lights}},
        "scene": 0,
        "scenes": [{"name": "fixedgl default scene", "nodes": (0..nodes.len()).collect::<Vec<_>>()}],
        "nodes": nodes,
        "meshes": b.meshes,
        "materials": materials,
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.62, "znear": 0.5, "zfar": 40.0}}],
        "accessors": b.accessors,
        "bufferViews": b.views,
        "buffers": [{"byteLength": b.bin.len()}],
    });
    let mut js = serde_json::to_vec(&doc).expect("serialize");
    js.resize(js.len().next_multiple_of(4), b' ');
    let total = 12 + 8 + js.len() + 8 + b.bin.len();
    let mut glb = Vec::with_capacity(total);
    glb.extend_from_slice(b"glTF");
    glb.extend_from_slice(&2u32.to_le_bytes());
    glb.extend_from_slice(&(total as u32).to_le_bytes());
    glb.extend_from_slice(&(js.len() as u32).to_le_bytes());
    glb.extend_from_slice(b"JSON");
    glb.extend_from_slice(&js);
    glb.extend_from_slice(&(b.bin.len() as u32).to_le_bytes());
    glb.extend_from_slice(b"BIN\0");
    glb.extend_from_slice(&b.bin);
    std::fs::write(&out, &glb).unwrap_or_else(|e| {
        eprintln!("error: cannot write {out}: {e}");
        std::process::exit(1)
    });
    println!("wrote {out} ({} bytes)", glb.len());
}
