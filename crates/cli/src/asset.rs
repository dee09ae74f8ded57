//! A glTF document → plain data, read and checked once: nodes with their local transforms,
//! the scene's node order (glTF 2.0 §3.5.2: every scene a set of disjoint trees, so a node
//! met twice is a cycle or a second parent), mesh primitives with every attribute fixedgl
//! draws (§3.7.2), skins (§3.7.3), morph targets (§3.7.2.2), animations (§3.11), cameras
//! (§3.10), KHR_lights_punctual lights and materials. [`crate::scene`] poses it.

use crate::accessor::{read_f32, read_u32, read_vec};
use crate::anim::{Interpolation, Sampler};
use crate::light::Punctual;
use crate::load::{self, Loaded, UriPolicy};
use crate::material::{self, Material};
use crate::{err, Result};
use glam::{Mat4, Quat, Vec3};
use std::path::Path;

/// Primitive topology (glTF `mode`, the same numbers as GL's).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Points,
    Lines,
    LineLoop,
    LineStrip,
    Triangles,
    TriangleStrip,
    TriangleFan,
}

impl Mode {
    /// Points or lines (glTF draws them unlit when they have no normals).
    pub fn is_points_or_lines(self) -> bool {
        matches!(
            self,
            Mode::Points | Mode::Lines | Mode::LineLoop | Mode::LineStrip
        )
    }
}

/// A node's own transform.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Local {
    Matrix(Mat4),
    Trs(Vec3, Quat, Vec3),
}

impl Local {
    pub fn matrix(&self) -> Mat4 {
        match *self {
            Local::Matrix(m) => m,
            Local::Trs(t, r, s) => Mat4::from_scale_rotation_translation(s, r, t),
        }
    }

    /// As translation, rotation, scale (a matrix is decomposed; animations override parts).
    pub fn trs(&self) -> (Vec3, Quat, Vec3) {
        match *self {
            Local::Matrix(m) => {
                let (s, r, t) = m.to_scale_rotation_translation();
                (t, r, s)
            }
            Local::Trs(t, r, s) => (t, r, s),
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    /// "node 3 'Arm'" for messages.
    pub label: String,
    pub local: Local,
    pub mesh: Option<usize>,
    pub skin: Option<usize>,
    pub camera: Option<usize>,
    pub light: Option<usize>,
    /// Morph weights of this instance (overrides the mesh's).
    pub weights: Option<Vec<f32>>,
}

/// One morph target's displacements.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct MorphTarget {
    pub positions: Option<Vec<[f32; 3]>>,
    pub normals: Option<Vec<[f32; 3]>>,
}

/// One JOINTS_n / WEIGHTS_n pair, per vertex.
pub type SkinSet = (Vec<[u32; 4]>, Vec<[f32; 4]>);

#[derive(Clone, Debug, PartialEq)]
pub struct Primitive {
    /// "mesh 0 'Body' primitive 1".
    pub label: String,
    pub mode: Mode,
    pub positions: Vec<[f32; 3]>,
    pub normals: Option<Vec<[f32; 3]>>,
    /// COLOR_0 as RGBA (RGB gets alpha 1).
    pub colors: Option<Vec<[f32; 4]>>,
    pub indices: Option<Vec<u32>>,
    /// Index into [`Asset::materials`].
    pub material: usize,
    /// JOINTS_n / WEIGHTS_n pairs.
    pub skin_sets: Vec<SkinSet>,
    pub targets: Vec<MorphTarget>,
    /// TEXCOORD_n, for every set the material's textures read (index = n; unread sets empty).
    pub texcoords: Vec<Vec<[f32; 2]>>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct MeshData {
    pub label: String,
    pub primitives: Vec<Primitive>,
    /// Default morph weights.
    pub weights: Vec<f32>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Skin {
    pub label: String,
    pub joints: Vec<usize>,
    /// One per joint.
    pub inverse_bind: Vec<Mat4>,
}

/// What a channel animates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Property {
    Translation,
    Rotation,
    Scale,
    Weights,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Channel {
    pub node: usize,
    pub property: Property,
    pub sampler: Sampler,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Animation {
    pub label: String,
    pub channels: Vec<Channel>,
    /// First and last keyframe times over all channels (0, 0 without keyframes).
    pub start: f32,
    pub end: f32,
}

/// A glTF camera's projection as the file gives it (checked when a camera is chosen).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CameraProjection {
    Perspective {
        yfov: f32,
        aspect: Option<f32>,
        znear: f32,
        zfar: Option<f32>,
    },
    Orthographic {
        xmag: f32,
        ymag: f32,
        znear: f32,
        zfar: f32,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub struct CameraDef {
    pub label: String,
    pub projection: CameraProjection,
}

#[derive(Clone, Debug, PartialEq)]
pub struct LightDef {
    pub label: String,
    pub kind: Punctual,
    pub color: [f32; 3],
    pub intensity: f32,
}

/// A loaded glTF file.
#[derive(Clone, Debug, PartialEq)]
pub struct Asset {
    pub nodes: Vec<Node>,
    /// The scene's nodes, parents before children: (node, parent).
    pub order: Vec<(usize, Option<usize>)>,
    pub meshes: Vec<MeshData>,
    /// glTF materials by index, then [`Material::none`] last (primitives without one).
    pub materials: Vec<Material>,
    pub skins: Vec<Skin>,
    pub animations: Vec<Animation>,
    pub cameras: Vec<CameraDef>,
    pub lights: Vec<LightDef>,
    /// "warning: …" lines.
    pub warnings: Vec<String>,
    /// Notes for `--verbose` (which scene, skins, animations).
    pub notes: Vec<String>,
    /// glTF images by index: decoded where an applied texture slot uses them.
    pub images: Vec<crate::texture::ImageSlot>,
}

fn label(kind: &str, index: usize, name: Option<&str>) -> String {
    match name {
        Some(n) => format!("{kind} {index} '{n}'"),
        None => format!("{kind} {index}"),
    }
}

/// Loads a .gltf or .glb file (buffers and the images of applied textures resolved next to it).
pub fn load_path(path: &Path, policy: UriPolicy) -> Result<Asset> {
    let bytes = std::fs::read(path).map_err(|e| {
        err!(
            "cannot read {}: {}",
            path.display(),
            match e.kind() {
                std::io::ErrorKind::NotFound => "no such file".to_string(),
                _ => e.to_string(),
            }
        )
    })?;
    load_bytes(&bytes, Some(path), policy).map_err(|e| e.context(path.display()))
}

/// Loads a document from memory; `name` as for [`load::load`].
pub fn load_bytes(bytes: &[u8], name: Option<&Path>, policy: UriPolicy) -> Result<Asset> {
    from_loaded(load::load(bytes, name, policy)?)
}

fn from_loaded(l: Loaded) -> Result<Asset> {
    let Loaded {
        document: doc,
        buffers,
        mut warnings,
        base,
        policy,
    } = l;
    let mut notes = Vec::new();
    let mut materials: Vec<Material> = doc
        .materials()
        .map(|m| material::from_gltf(Some(m), doc.as_json()))
        .collect();
    let none_material = materials.len();
    materials.push(Material::none());
    let images = crate::texture::read_images(&doc, &buffers, &base, policy, &materials);

    let nodes: Vec<Node> = doc
        .nodes()
        .map(|n| {
            let local = match n.transform() {
                gltf::scene::Transform::Matrix { matrix } => {
                    Local::Matrix(Mat4::from_cols_array_2d(&matrix))
                }
                gltf::scene::Transform::Decomposed {
                    translation,
                    rotation,
                    scale,
                } => Local::Trs(
                    Vec3::from(translation),
                    Quat::from_array(rotation),
                    Vec3::from(scale),
                ),
            };
            Node {
                label: label("node", n.index(), n.name()),
                local,
                mesh: n.mesh().map(|m| m.index()),
                skin: n.skin().map(|s| s.index()),
                camera: n.camera().map(|c| c.index()),
                light: n.light().map(|l| l.index()),
                weights: n.weights().map(|w| w.to_vec()),
            }
        })
        .collect();

    let order = node_order(&doc, &nodes, &mut notes)?;

    let mut meshes = Vec::new();
    for m in doc.meshes() {
        let mlabel = label("mesh", m.index(), m.name());
        let mut primitives = Vec::new();
        for p in m.primitives() {
            primitives.push(read_primitive(
                &mlabel,
                &p,
                &buffers,
                &materials,
                none_material,
            )?);
        }
        meshes.push(MeshData {
            label: mlabel,
            primitives,
            weights: m.weights().map(|w| w.to_vec()).unwrap_or_default(),
        });
    }

    let mut skins = Vec::new();
    for s in doc.skins() {
        let slabel = label("skin", s.index(), s.name());
        let joints: Vec<usize> = s.joints().map(|j| j.index()).collect();
        let inverse_bind = match s.inverse_bind_matrices() {
            Some(a) => {
                let v = read_vec::<16>(&a, &buffers, &format!("{slabel} inverseBindMatrices"))?;
                if v.len() < joints.len() {
                    return Err(err!(
                        "{slabel}: {} inverse bind matrices for {} joints",
                        v.len(),
                        joints.len()
                    ));
                }
                v.iter().map(Mat4::from_cols_array).collect()
            }
            None => vec![Mat4::IDENTITY; joints.len()],
        };
        skins.push(Skin {
            label: slabel,
            joints,
            inverse_bind,
        });
    }
    // Every joint index a skinned primitive uses exists in its skin.
    for n in &nodes {
        if let (Some(mi), Some(si)) = (n.mesh, n.skin) {
            let njoints = skins[si].joints.len() as u32;
            for p in &meshes[mi].primitives {
                for (joints, weights) in &p.skin_sets {
                    for (j, w) in joints.iter().zip(weights) {
                        if let Some(k) = (0..4).find(|&k| j[k] >= njoints && w[k] != 0.0) {
                            return Err(err!(
                                "{} ({}): {}: joint {} is out of range ({} has {} joints)",
                                n.label,
                                p.label,
                                "JOINTS",
                                j[k],
                                skins[si].label,
                                njoints
                            ));
                        }
                    }
                }
            }
        }
    }

    let mut animations = Vec::new();
    for a in doc.animations() {
        check_targets(&doc, a.index(), nodes.len())?;
        animations.push(read_animation(
            &a,
            &buffers,
            &nodes,
            &meshes,
            &mut warnings,
        )?);
    }

    let cameras = doc
        .cameras()
        .map(|c| CameraDef {
            label: label("camera", c.index(), c.name()),
            projection: match c.projection() {
                gltf::camera::Projection::Perspective(p) => CameraProjection::Perspective {
                    yfov: p.yfov(),
                    aspect: p.aspect_ratio(),
                    znear: p.znear(),
                    zfar: p.zfar(),
                },
                gltf::camera::Projection::Orthographic(o) => CameraProjection::Orthographic {
                    xmag: o.xmag(),
                    ymag: o.ymag(),
                    znear: o.znear(),
                    zfar: o.zfar(),
                },
            },
        })
        .collect();

    let lights = doc
        .lights()
        .map(|ls| {
            ls.map(|l| LightDef {
                label: label("light", l.index(), l.name()),
                kind: match l.kind() {
                    gltf::khr_lights_punctual::Kind::Directional => Punctual::Directional,
                    gltf::khr_lights_punctual::Kind::Point => Punctual::Point,
                    gltf::khr_lights_punctual::Kind::Spot {
                        inner_cone_angle,
                        outer_cone_angle,
                    } => Punctual::Spot {
                        inner: inner_cone_angle,
                        outer: outer_cone_angle,
                    },
                },
                color: l.color(),
                intensity: l.intensity(),
            })
            .collect()
        })
        .unwrap_or_default();

    if !skins.is_empty() {
        notes.push(format!("{} skin(s), posed on the CPU", skins.len()));
    }
    if !animations.is_empty() {
        let list: Vec<String> = animations
            .iter()
            .map(|a| format!("{} ({:.3}-{:.3} s)", a.label, a.start, a.end))
            .collect();
        notes.push(format!("animations: {}", list.join(", ")));
    }
    Ok(Asset {
        nodes,
        order,
        meshes,
        materials,
        skins,
        animations,
        cameras,
        lights,
        warnings,
        notes,
        images,
    })
}

/// The scene's nodes in depth-first order, each after its parent. Walks with an explicit
/// stack (any depth); a node met again is a cycle (it is its own ancestor) or has two parents.
fn node_order(
    doc: &gltf::Document,
    nodes: &[Node],
    notes: &mut Vec<String>,
) -> Result<Vec<(usize, Option<usize>)>> {
    let children: Vec<Vec<usize>> = doc
        .nodes()
        .map(|n| n.children().map(|c| c.index()).collect())
        .collect();
    let scene = doc.default_scene().or_else(|| doc.scenes().next());
    let roots: Vec<usize> = match &scene {
        Some(s) => {
            if doc.scenes().len() > 1 {
                notes.push(format!(
                    "rendering {} of {} scenes",
                    label("scene", s.index(), s.name()),
                    doc.scenes().len()
                ));
            }
            s.nodes().map(|n| n.index()).collect()
        }
        None => {
            // No scene: every node that is nobody's child.
            let mut is_child = vec![false; nodes.len()];
            children.iter().flatten().for_each(|&c| is_child[c] = true);
            (0..nodes.len()).filter(|&i| !is_child[i]).collect()
        }
    };
    // 0 unvisited, 1 on the current path, 2 done.
    let mut state = vec![0u8; nodes.len()];
    let mut order = Vec::new();
    enum Step {
        Enter(usize, Option<usize>),
        Leave(usize),
    }
    let mut stack: Vec<Step> = roots.iter().rev().map(|&r| Step::Enter(r, None)).collect();
    while let Some(step) = stack.pop() {
        match step {
            Step::Leave(n) => state[n] = 2,
            Step::Enter(n, p) => {
                match state[n] {
                    1 => {
                        return Err(err!(
                            "the node hierarchy has a cycle: {} is its own ancestor (listed as a child of {})",
                            nodes[n].label,
                            p.map_or("the scene".to_string(), |p| nodes[p].label.clone())
                        ))
                    }
                    2 => {
                        return Err(err!(
                            "{} is reached twice in the scene (glTF requires the node hierarchy to be disjoint trees: one parent per node, roots listed once)",
                            nodes[n].label
                        ))
                    }
                    _ => {}
                }
                state[n] = 1;
                order.push((n, p));
                stack.push(Step::Leave(n));
                for &c in children[n].iter().rev() {
                    stack.push(Step::Enter(c, Some(n)));
                }
            }
        }
    }
    Ok(order)
}

fn read_primitive(
    mlabel: &str,
    p: &gltf::Primitive,
    buffers: &[Vec<u8>],
    materials: &[Material],
    none_material: usize,
) -> Result<Primitive> {
    let name = format!("{mlabel} primitive {}", p.index());
    let mode = match p.mode() {
        gltf::mesh::Mode::Points => Mode::Points,
        gltf::mesh::Mode::Lines => Mode::Lines,
        gltf::mesh::Mode::LineLoop => Mode::LineLoop,
        gltf::mesh::Mode::LineStrip => Mode::LineStrip,
        gltf::mesh::Mode::Triangles => Mode::Triangles,
        gltf::mesh::Mode::TriangleStrip => Mode::TriangleStrip,
        gltf::mesh::Mode::TriangleFan => Mode::TriangleFan,
    };
    let pos_acc = p
        .get(&gltf::Semantic::Positions)
        .ok_or_else(|| err!("{name}: no POSITION attribute"))?;
    let positions = read_vec::<3>(&pos_acc, buffers, &format!("{name} POSITION"))?;
    if positions.iter().flatten().any(|x| !x.is_finite()) {
        return Err(err!("{name}: POSITION holds a non-finite value"));
    }
    let n = positions.len();
    let count = |what: &str, len: usize| -> Result<()> {
        if len != n {
            return Err(err!("{name}: {what} has {len} entries for {n} positions"));
        }
        Ok(())
    };
    let normals = match p.get(&gltf::Semantic::Normals) {
        Some(a) => {
            let v = read_vec::<3>(&a, buffers, &format!("{name} NORMAL"))?;
            count("NORMAL", v.len())?;
            Some(v)
        }
        None => None,
    };
    let colors = match p.get(&gltf::Semantic::Colors(0)) {
        Some(a) => {
            let what = format!("{name} COLOR_0");
            let v: Vec<[f32; 4]> = match a.dimensions().multiplicity() {
                3 => read_vec::<3>(&a, buffers, &what)?
                    .into_iter()
                    .map(|c| [c[0], c[1], c[2], 1.0])
                    .collect(),
                _ => read_vec::<4>(&a, buffers, &what)?,
            };
            count("COLOR_0", v.len())?;
            Some(v)
        }
        None => None,
    };
    let indices = match p.indices() {
        Some(a) => {
            let v = read_u32(&a, buffers, &format!("{name} indices"))?;
            if let Some(bad) = v.iter().find(|&&i| i as usize >= n) {
                return Err(err!("{name}: index {bad} is out of range ({n} vertices)"));
            }
            Some(v)
        }
        None => None,
    };
    let material = p.material().index().unwrap_or(none_material);
    let mut texcoords: Vec<Vec<[f32; 2]>> = Vec::new();
    for t in &materials[material].textures {
        let set = t.tex_coord as usize;
        if texcoords.get(set).is_some_and(|v| !v.is_empty()) {
            continue;
        }
        if let Some(a) = p.get(&gltf::Semantic::TexCoords(t.tex_coord)) {
            let v = read_vec::<2>(&a, buffers, &format!("{name} TEXCOORD_{set}"))?;
            count(&format!("TEXCOORD_{set}"), v.len())?;
            if texcoords.len() <= set {
                texcoords.resize(set + 1, Vec::new());
            }
            texcoords[set] = v;
        }
    }
    let mut skin_sets = Vec::new();
    for set in 0.. {
        let (Some(j), Some(w)) = (
            p.get(&gltf::Semantic::Joints(set)),
            p.get(&gltf::Semantic::Weights(set)),
        ) else {
            break;
        };
        let jw = format!("{name} JOINTS_{set}");
        let ww = format!("{name} WEIGHTS_{set}");
        if j.dimensions().multiplicity() != 4 {
            return Err(err!(
                "{jw}: type {:?} where VEC4 is required",
                j.dimensions()
            ));
        }
        let joints: Vec<[u32; 4]> = read_u32(&j, buffers, &jw)?
            .chunks_exact(4)
            .map(|c| [c[0], c[1], c[2], c[3]])
            .collect();
        let weights = read_vec::<4>(&w, buffers, &ww)?;
        count(&format!("JOINTS_{set}"), joints.len())?;
        count(&format!("WEIGHTS_{set}"), weights.len())?;
        skin_sets.push((joints, weights));
    }
    let mut targets = Vec::new();
    for (k, t) in p.morph_targets().enumerate() {
        let mut mt = MorphTarget::default();
        if let Some(a) = t.positions() {
            let v = read_vec::<3>(&a, buffers, &format!("{name} target {k} POSITION"))?;
            count(&format!("target {k} POSITION"), v.len())?;
            if v.iter().flatten().any(|x| !x.is_finite()) {
                return Err(err!("{name}: target {k} POSITION holds a non-finite value"));
            }
            mt.positions = Some(v);
        }
        if let Some(a) = t.normals() {
            let v = read_vec::<3>(&a, buffers, &format!("{name} target {k} NORMAL"))?;
            count(&format!("target {k} NORMAL"), v.len())?;
            mt.normals = Some(v);
        }
        targets.push(mt);
    }
    Ok(Primitive {
        label: name,
        mode,
        positions,
        normals,
        colors,
        indices,
        material,
        skin_sets,
        targets,
        texcoords,
    })
}

/// The `gltf` crate's validation skips channel targets; their node and path are checked here
/// before its accessors (which unwrap them) are used.
fn check_targets(doc: &gltf::Document, index: usize, nodes: usize) -> Result<()> {
    use gltf::json::validation::Checked;
    let a = &doc.as_json().animations[index];
    for (ci, ch) in a.channels.iter().enumerate() {
        let what = || format!("invalid glTF: animations[{index}].channels[{ci}].target");
        if ch.target.node.value() >= nodes {
            return Err(err!(
                "{}.node: node {} does not exist ({nodes} nodes)",
                what(),
                ch.target.node.value()
            ));
        }
        if let Checked::Invalid = ch.target.path {
            return Err(err!(
                "{}.path: not translation, rotation, scale or weights",
                what()
            ));
        }
    }
    Ok(())
}

fn read_animation(
    a: &gltf::Animation,
    buffers: &[Vec<u8>],
    nodes: &[Node],
    meshes: &[MeshData],
    warnings: &mut Vec<String>,
) -> Result<Animation> {
    let alabel = label("animation", a.index(), a.name());
    let mut channels = Vec::new();
    let (mut start, mut end) = (f32::INFINITY, f32::NEG_INFINITY);
    for (ci, ch) in a.channels().enumerate() {
        let what = format!("{alabel} channel {ci}");
        let node = ch.target().node().index();
        let property = match ch.target().property() {
            gltf::animation::Property::Translation => Property::Translation,
            gltf::animation::Property::Rotation => Property::Rotation,
            gltf::animation::Property::Scale => Property::Scale,
            gltf::animation::Property::MorphTargetWeights => Property::Weights,
        };
        let width = match property {
            Property::Translation | Property::Scale => 3,
            Property::Rotation => 4,
            Property::Weights => {
                let targets = nodes[node]
                    .mesh
                    .and_then(|m| meshes[m].primitives.first())
                    .map_or(0, |p| p.targets.len());
                if targets == 0 {
                    warnings.push(format!(
                        "warning: {what} animates the morph weights of {}, which has no morph targets; ignored",
                        nodes[node].label
                    ));
                    continue;
                }
                targets
            }
        };
        let s = ch.sampler();
        let interpolation = match s.interpolation() {
            gltf::animation::Interpolation::Step => Interpolation::Step,
            gltf::animation::Interpolation::Linear => Interpolation::Linear,
            gltf::animation::Interpolation::CubicSpline => Interpolation::CubicSpline,
        };
        let times = read_f32(&s.input(), buffers, &format!("{what} input"))?;
        if times.iter().any(|t| !t.is_finite()) || times.windows(2).any(|w| w[1] < w[0]) {
            return Err(err!("{what}: keyframe times must be finite and increasing"));
        }
        let values = read_f32(&s.output(), buffers, &format!("{what} output"))?;
        let per_key = width
            * if interpolation == Interpolation::CubicSpline {
                3
            } else {
                1
            };
        if values.len() != times.len() * per_key {
            return Err(err!(
                "{what}: {} output values for {} keyframes of {} values each",
                values.len(),
                times.len(),
                per_key
            ));
        }
        if let (Some(&a), Some(&b)) = (times.first(), times.last()) {
            start = start.min(a);
            end = end.max(b);
        }
        channels.push(Channel {
            node,
            property,
            sampler: Sampler {
                interpolation,
                times,
                values,
                width,
            },
        });
    }
    if start > end {
        (start, end) = (0.0, 0.0);
    }
    Ok(Animation {
        label: alabel,
        channels,
        start,
        end,
    })
}
