//! glTF 2.0 → plain scene data: the default scene's nodes walked with their world matrices
//! (glTF 2.0 §3.5), triangle meshes with their GL materials, the first camera, and the
//! `KHR_lights_punctual` lights.

use crate::camera::{Bounds, Camera, Projection};
use crate::light::{self, GlLight, Punctual};
use crate::material::{self, GlMaterial};
use crate::{err, Result};
use glam::{Mat4, Vec3};
use std::path::Path;

/// The primitive modes fixedgl renders (GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Triangles,
    TriangleStrip,
    TriangleFan,
}

/// One glTF primitive placed in the world.
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    /// "mesh name/primitive i" for messages.
    pub name: String,
    /// Object → world (the node's world matrix).
    pub model: Mat4,
    pub mode: Mode,
    pub positions: Vec<[f32; 3]>,
    /// `None`: the file has no NORMAL attribute.
    pub normals: Option<Vec<[f32; 3]>>,
    /// `None`: not indexed.
    pub indices: Option<Vec<u32>>,
    pub material: GlMaterial,
    /// COLOR_0 times baseColorFactor (drawn with GL_COLOR_MATERIAL, GL_AMBIENT_AND_DIFFUSE).
    pub colors: Option<Vec<[f32; 4]>>,
}

impl Mesh {
    /// The element list: the indices, or 0..n.
    pub fn elements(&self) -> Vec<u32> {
        match &self.indices {
            Some(i) => i.clone(),
            None => (0..self.positions.len() as u32).collect(),
        }
    }
}

/// A loaded scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub meshes: Vec<Mesh>,
    /// The first camera met walking the scene (depth first, in node order).
    pub camera: Option<Camera>,
    /// That camera's width/height: perspective `aspectRatio`, orthographic `xmag / ymag`.
    pub camera_aspect: Option<f32>,
    /// glTF lights, in the order the walk meets them.
    pub lights: Vec<GlLight>,
    /// World-space bounds of every mesh.
    pub bounds: Bounds,
}

/// Loads a .gltf or .glb file (external buffers are resolved next to it; images are not read).
pub fn load_path(path: &Path) -> Result<Scene> {
    let shown = path.display();
    let bytes = std::fs::read(path).map_err(|e| err!("cannot read {shown}: {}", io_msg(&e)))?;
    load_bytes(&bytes, path.parent()).map_err(|e| err!("{shown}: {e}"))
}

fn io_msg(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file".to_string(),
        _ => e.to_string(),
    }
}

fn gltf_msg(e: gltf::Error) -> String {
    match e {
        gltf::Error::Validation(v) => {
            if let Some((path, _)) = v.iter().find(|(p, _)| p.as_str().ends_with(".mode")) {
                return format!(
                    "{path}: unsupported primitive mode (fixedgl renders TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN)"
                );
            }
            let mut s = "invalid glTF:".to_string();
            for (p, e) in v.iter().take(3) {
                s += &format!(" {p}: {e};");
            }
            s.pop();
            s
        }
        gltf::Error::Io(e) => format!("buffer: {}", io_msg(&e)),
        gltf::Error::Deserialize(e) => format!("invalid glTF JSON: {e}"),
        gltf::Error::Binary(e) => format!("invalid or truncated .glb: {e}"),
        other => other.to_string(),
    }
}

/// Loads a glTF document from memory; `base` resolves relative buffer URIs.
pub fn load_bytes(bytes: &[u8], base: Option<&Path>) -> Result<Scene> {
    let g = gltf::Gltf::from_slice(bytes).map_err(|e| err!("{}", gltf_msg(e)))?;
    let gltf::Gltf { document, blob } = g;
    // Check each buffer's URI first for a message that names it.
    for b in document.buffers() {
        if let gltf::buffer::Source::Uri(uri) = b.source() {
            if !uri.starts_with("data:") {
                let p = base.unwrap_or(Path::new(".")).join(uri);
                if !p.is_file() {
                    return Err(err!("buffer {}: '{uri}' does not exist", b.index()));
                }
            }
        }
    }
    let buffers = gltf::import_buffers(&document, Some(base.unwrap_or(Path::new("."))), blob)
        .map_err(|e| err!("{}", gltf_msg(e)))?;
    let gscene = document
        .default_scene()
        .or_else(|| document.scenes().next());
    let mut scene = Scene {
        meshes: Vec::new(),
        camera: None,
        camera_aspect: None,
        lights: Vec::new(),
        bounds: Bounds::empty(),
    };
    if let Some(s) = gscene {
        for node in s.nodes() {
            walk(&node, Mat4::IDENTITY, &buffers, &mut scene, 0)?;
        }
    }
    Ok(scene)
}

fn walk(
    node: &gltf::Node,
    parent: Mat4,
    buffers: &[gltf::buffer::Data],
    scene: &mut Scene,
    depth: usize,
) -> Result<()> {
    if depth > 256 {
        return Err(err!("node hierarchy deeper than 256 (a cycle?)"));
    }
    let world = parent * Mat4::from_cols_array_2d(&node.transform().matrix());
    if let Some(mesh) = node.mesh() {
        for prim in mesh.primitives() {
            let m = read_primitive(&mesh, &prim, world, buffers)?;
            for p in &m.positions {
                scene.bounds.add(world.transform_point3(Vec3::from(*p)));
            }
            scene.meshes.push(m);
        }
    }
    if let (None, Some(cam)) = (&scene.camera, node.camera()) {
        let projection = match cam.projection() {
            gltf::camera::Projection::Perspective(p) => {
                scene.camera_aspect = p.aspect_ratio();
                Projection::Perspective {
                    yfov: p.yfov(),
                    znear: p.znear(),
                    zfar: p.zfar().unwrap_or(f32::INFINITY),
                }
            }
            gltf::camera::Projection::Orthographic(o) => {
                scene.camera_aspect = Some(o.xmag() / o.ymag());
                Projection::Orthographic {
                    ymag: o.ymag(),
                    znear: o.znear(),
                    zfar: o.zfar(),
                }
            }
        };
        scene.camera = Some(Camera {
            view: world.inverse(),
            projection,
        });
    }
    if let Some(l) = node.light() {
        let kind = match l.kind() {
            gltf::khr_lights_punctual::Kind::Directional => Punctual::Directional,
            gltf::khr_lights_punctual::Kind::Point => Punctual::Point,
            gltf::khr_lights_punctual::Kind::Spot {
                inner_cone_angle,
                outer_cone_angle,
            } => Punctual::Spot {
                inner: inner_cone_angle,
                outer: outer_cone_angle,
            },
        };
        let name = match l.name() {
            Some(n) => format!("light {} '{n}'", l.index()),
            None => format!("light {}", l.index()),
        };
        scene.lights.push(light::from_punctual(
            name,
            kind,
            l.color(),
            l.intensity(),
            &world,
        ));
    }
    for c in node.children() {
        walk(&c, world, buffers, scene, depth + 1)?;
    }
    Ok(())
}

/// Checks that an accessor's bytes lie inside its buffer view and buffer.
fn check_accessor(a: &gltf::Accessor, buffers: &[gltf::buffer::Data], what: &str) -> Result<()> {
    if a.sparse().is_some() {
        return Err(err!("{what}: sparse accessors are not supported"));
    }
    let Some(view) = a.view() else {
        return Err(err!("{what}: accessor {} has no buffer view", a.index()));
    };
    let buf = &buffers[view.buffer().index()];
    let elem = a.size();
    let stride = view.stride().unwrap_or(elem);
    let view_end = view.offset() + view.length();
    if view_end > buf.len() {
        return Err(err!(
            "{what}: buffer view {} runs past the end of its buffer",
            view.index()
        ));
    }
    if a.count() > 0 {
        let end = a.offset() + stride * (a.count() - 1) + elem;
        if end > view.length() {
            return Err(err!(
                "{what}: accessor {} runs past the end of buffer view {}",
                a.index(),
                view.index()
            ));
        }
    }
    Ok(())
}

fn read_primitive(
    mesh: &gltf::Mesh,
    prim: &gltf::Primitive,
    model: Mat4,
    buffers: &[gltf::buffer::Data],
) -> Result<Mesh> {
    let name = format!(
        "mesh {} '{}' primitive {}",
        mesh.index(),
        mesh.name().unwrap_or(""),
        prim.index()
    );
    let mode = match prim.mode() {
        gltf::mesh::Mode::Triangles => Mode::Triangles,
        gltf::mesh::Mode::TriangleStrip => Mode::TriangleStrip,
        gltf::mesh::Mode::TriangleFan => Mode::TriangleFan,
        m => {
            return Err(err!(
                "{name}: unsupported primitive mode {m:?} (fixedgl renders TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN)"
            ))
        }
    };
    let pos_acc = prim
        .get(&gltf::Semantic::Positions)
        .ok_or_else(|| err!("{name}: no POSITION attribute"))?;
    check_accessor(&pos_acc, buffers, &format!("{name} POSITION"))?;
    if let Some(n) = prim.get(&gltf::Semantic::Normals) {
        check_accessor(&n, buffers, &format!("{name} NORMAL"))?;
    }
    if let Some(i) = prim.indices() {
        check_accessor(&i, buffers, &format!("{name} indices"))?;
    }
    if let Some(c) = prim.get(&gltf::Semantic::Colors(0)) {
        check_accessor(&c, buffers, &format!("{name} COLOR_0"))?;
    }
    let reader = prim.reader(|b| buffers.get(b.index()).map(|d| &d.0[..]));
    let positions: Vec<[f32; 3]> = reader
        .read_positions()
        .ok_or_else(|| err!("{name}: cannot read POSITION"))?
        .collect();
    if positions.iter().flatten().any(|x| !x.is_finite()) {
        return Err(err!("{name}: POSITION holds a non-finite value"));
    }
    let normals: Option<Vec<[f32; 3]>> = reader.read_normals().map(|n| n.collect());
    if let Some(n) = &normals {
        if n.len() != positions.len() {
            return Err(err!(
                "{name}: NORMAL has {} entries for {} positions",
                n.len(),
                positions.len()
            ));
        }
    }
    let indices: Option<Vec<u32>> = reader.read_indices().map(|i| i.into_u32().collect());
    if let Some(idx) = &indices {
        if let Some(bad) = idx.iter().find(|&&i| i as usize >= positions.len()) {
            return Err(err!(
                "{name}: index {bad} is out of range ({} vertices)",
                positions.len()
            ));
        }
    }
    let material = material::from_gltf(Some(prim.material()));
    let colors: Option<Vec<[f32; 4]>> = reader.read_colors(0).map(|c| {
        let b = material.diffuse;
        c.into_rgba_f32()
            .map(|c| [c[0] * b[0], c[1] * b[1], c[2] * b[2], c[3] * b[3]])
            .collect()
    });
    if let Some(c) = &colors {
        if c.len() != positions.len() {
            return Err(err!(
                "{name}: COLOR_0 has {} entries for {} positions",
                c.len(),
                positions.len()
            ));
        }
    }
    Ok(Mesh {
        name,
        model,
        mode,
        positions,
        normals,
        indices,
        material,
        colors,
    })
}
