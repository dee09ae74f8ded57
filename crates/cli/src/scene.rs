//! An [`Asset`] posed at a moment: local transforms (overridden by an animation at a time,
//! glTF 2.0 §3.11), world matrices in node order (§3.5.3), morph targets (§3.7.2.2) and skins
//! (§3.7.3) applied on the CPU, cameras and lights placed. Non-finite or overflowing transforms
//! are refused with the node's name.

use crate::asset::{Asset, CameraProjection, Local, Property};
use crate::camera::Bounds;
use crate::light::{self, GlLight};
use crate::load::UriPolicy;
use crate::material::{AlphaMode, Material};
use crate::{err, Result};
use glam::{Mat3, Mat4, Quat, Vec3};
use std::path::Path;

pub use crate::asset::Mode;

/// One glTF primitive placed in the world.
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    /// "node 2 'Body': mesh 0 'Body' primitive 1" for messages.
    pub name: String,
    /// Object → world (the node's world matrix; identity for skinned meshes, whose positions
    /// are already in world space).
    pub model: Mat4,
    pub mode: Mode,
    pub positions: Vec<[f32; 3]>,
    /// `None`: the file has no NORMAL attribute.
    pub normals: Option<Vec<[f32; 3]>>,
    /// `None`: not indexed.
    pub indices: Option<Vec<u32>>,
    pub material: Material,
    /// COLOR_0 times baseColorFactor (alpha 1 for OPAQUE materials).
    pub colors: Option<Vec<[f32; 4]>>,
    /// The model matrix mirrors (negative determinant): front faces are clockwise (§3.7.2.1).
    pub mirrored: bool,
    /// TEXCOORD_n sets the material's textures read (see [`crate::texture`]).
    pub texcoords: Vec<Vec<[f32; 2]>>,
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

/// A camera node of the scene.
#[derive(Clone, Debug, PartialEq)]
pub struct CameraInstance {
    /// "camera 0 'Main' on node 3 'Cam'".
    pub label: String,
    pub projection: CameraProjection,
    /// The node's world matrix (camera → world).
    pub world: Mat4,
}

/// A posed scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub meshes: Vec<Mesh>,
    /// Camera nodes in node order (`--camera-index` counts them).
    pub cameras: Vec<CameraInstance>,
    /// glTF lights, in node order.
    pub lights: Vec<GlLight>,
    /// World-space bounds of every mesh.
    pub bounds: Bounds,
    /// The asset's images (materials' [`crate::texture::TextureRef::image`] index them).
    pub images: Vec<crate::texture::ImageSlot>,
}

impl Scene {
    /// Camera node `index`'s width/height, if it gives one.
    pub fn camera_aspect(&self, index: usize) -> Option<f32> {
        match self.cameras.get(index)?.projection {
            CameraProjection::Perspective { aspect, .. } => aspect,
            CameraProjection::Orthographic { xmag, ymag, .. } => Some(xmag / ymag),
        }
    }
}

/// Loads a file and poses it at its bind pose (no animation); see [`crate::asset::load_path`].
pub fn load_path(path: &Path) -> Result<Scene> {
    pose(&crate::asset::load_path(path, UriPolicy::default())?, None)
}

/// [`load_path`] for bytes in memory (`base`: the folder relative URIs are read from).
pub fn load_bytes(bytes: &[u8], base: Option<&Path>) -> Result<Scene> {
    let name = base.map(|b| b.join("memory.gltf"));
    pose(
        &crate::asset::load_bytes(bytes, name.as_deref(), UriPolicy::default())?,
        None,
    )
}

/// Largest world coordinate a mesh may reach: beyond it, framing and the modelview-projection
/// product overflow f32 (squared distances pass 3.4e38) and the image would come out blank.
pub const MAX_COORDINATE: f32 = 1e18;

fn finite(m: &Mat4) -> bool {
    m.is_finite()
}

/// Poses the asset: `at = Some((animation, time))` applies that animation at that time (in
/// seconds, clamped to its keyframes), `None` keeps the nodes' own transforms.
pub fn pose(asset: &Asset, at: Option<(usize, f32)>) -> Result<Scene> {
    let nn = asset.nodes.len();
    let mut locals: Vec<Local> = asset.nodes.iter().map(|n| n.local).collect();
    let mut weights: Vec<Option<Vec<f32>>> =
        asset.nodes.iter().map(|n| n.weights.clone()).collect();
    if let Some((ai, t)) = at {
        let anim = asset
            .animations
            .get(ai)
            .ok_or_else(|| err!("animation {ai} does not exist"))?;
        for ch in &anim.channels {
            let v = ch.sampler.sample(t, ch.property == Property::Rotation);
            let (mut tr, mut r, mut s) = locals[ch.node].trs();
            match ch.property {
                Property::Translation => tr = Vec3::from_slice(&v),
                Property::Rotation => r = Quat::from_slice(&v),
                Property::Scale => s = Vec3::from_slice(&v),
                Property::Weights => {
                    weights[ch.node] = Some(v);
                    continue;
                }
            }
            locals[ch.node] = Local::Trs(tr, r, s);
        }
    }
    let mut world = vec![Mat4::IDENTITY; nn];
    for &(n, p) in &asset.order {
        let parent = p.map_or(Mat4::IDENTITY, |p| world[p]);
        world[n] = parent * locals[n].matrix();
    }
    let overflow = |n: usize| {
        err!(
            "{}: its world transform is not finite (a translation, rotation or scale overflows f32)",
            asset.nodes[n].label
        )
    };

    let mut scene = Scene {
        meshes: Vec::new(),
        cameras: Vec::new(),
        lights: Vec::new(),
        bounds: Bounds::empty(),
        images: asset.images.clone(),
    };
    for &(n, _) in &asset.order {
        let node = &asset.nodes[n];
        let w = world[n];
        if let Some(mi) = node.mesh {
            if !finite(&w) {
                return Err(overflow(n));
            }
            let mesh = &asset.meshes[mi];
            let mw = weights[n].as_deref().unwrap_or(&mesh.weights);
            let skin = node.skin.map(|s| &asset.skins[s]);
            for prim in &mesh.primitives {
                let m = place(asset, prim, &node.label, w, mw, skin, &world)?;
                let mut b = Bounds::empty();
                for p in &m.positions {
                    b.add(m.model.transform_point3(Vec3::from(*p)));
                }
                let inside = |v: Vec3| v.abs().max_element() <= MAX_COORDINATE;
                if !(b.is_empty() || inside(b.min) && inside(b.max)) {
                    return Err(err!(
                        "{}: {} reaches {:e} once transformed, beyond the ±{MAX_COORDINATE:e} fixedgl can project in f32 (a transform is too large)",
                        node.label,
                        prim.label,
                        b.min.abs().max(b.max.abs()).max_element()
                    ));
                }
                if !b.is_empty() {
                    scene.bounds.add(b.min);
                    scene.bounds.add(b.max);
                }
                scene.meshes.push(m);
            }
        }
        if let Some(ci) = node.camera {
            let c = &asset.cameras[ci];
            scene.cameras.push(CameraInstance {
                label: format!("{} on {}", c.label, node.label),
                projection: c.projection,
                world: w,
            });
        }
        if let Some(li) = node.light {
            if !finite(&w) {
                return Err(overflow(n));
            }
            if let Some(l) = asset.lights.get(li) {
                scene.lights.push(light::from_punctual(
                    l.label.clone(),
                    l.kind,
                    l.color,
                    l.intensity,
                    &w,
                ));
            }
        }
    }
    Ok(scene)
}

/// One primitive with morph targets and skin applied.
fn place(
    asset: &Asset,
    prim: &crate::asset::Primitive,
    node_label: &str,
    world: Mat4,
    weights: &[f32],
    skin: Option<&crate::asset::Skin>,
    worlds: &[Mat4],
) -> Result<Mesh> {
    let material = asset.materials[prim.material].clone();
    let mut positions = prim.positions.clone();
    let mut normals = prim.normals.clone();
    // Morph targets: p + Σ wᵢ·tᵢ (§3.7.2.2).
    for (t, &wt) in prim.targets.iter().zip(weights) {
        if wt == 0.0 || !wt.is_finite() {
            continue;
        }
        if let Some(d) = &t.positions {
            for (p, d) in positions.iter_mut().zip(d) {
                for k in 0..3 {
                    p[k] += wt * d[k];
                }
            }
        }
        if let (Some(ns), Some(d)) = (&mut normals, &t.normals) {
            for (nv, d) in ns.iter_mut().zip(d) {
                for k in 0..3 {
                    nv[k] += wt * d[k];
                }
            }
        }
    }
    if let (Some(skin), false) = (skin, prim.skin_sets.is_empty()) {
        // Joint matrices in world space; the mesh node's own transform is not used (§3.7.3.3).
        let joints: Vec<Mat4> = skin
            .joints
            .iter()
            .zip(&skin.inverse_bind)
            .map(|(&j, ibm)| worlds[j] * *ibm)
            .collect();
        let mut first_det = None;
        for v in 0..positions.len() {
            let mut m = Mat4::ZERO;
            let mut total = 0.0;
            for (js, ws) in &prim.skin_sets {
                for k in 0..4 {
                    let wk = ws[v][k];
                    if wk != 0.0 {
                        if let Some(jm) = joints.get(js[v][k] as usize) {
                            m += *jm * wk;
                            total += wk;
                        }
                    }
                }
            }
            let m = if total > 0.0 && total.is_finite() {
                m * (1.0 / total)
            } else {
                world
            };
            first_det.get_or_insert(m.determinant());
            positions[v] = m.transform_point3(Vec3::from(positions[v])).to_array();
            if let Some(ns) = &mut normals {
                let nm = Mat3::from_mat4(m).inverse().transpose();
                let nv = nm * Vec3::from(ns[v]);
                ns[v] = if nv.is_finite() { nv } else { Vec3::Z }.to_array();
            }
        }
        if positions.iter().flatten().any(|x| !x.is_finite()) {
            return Err(err!(
                "{node_label}: {} is not finite once skinned (a joint transform overflows f32)",
                prim.label
            ));
        }
        // A mirroring skin flips the front faces as a mirroring node would.
        let mirrored = first_det.is_some_and(|d| d < 0.0);
        return Ok(finish(
            prim,
            node_label,
            Mat4::IDENTITY,
            positions,
            normals,
            material,
            mirrored,
        ));
    }
    let mirrored = world.determinant() < 0.0;
    Ok(finish(
        prim, node_label, world, positions, normals, material, mirrored,
    ))
}

fn finish(
    prim: &crate::asset::Primitive,
    node_label: &str,
    model: Mat4,
    positions: Vec<[f32; 3]>,
    normals: Option<Vec<[f32; 3]>>,
    material: Material,
    mirrored: bool,
) -> Mesh {
    let b = material.base_color;
    let opaque = material.alpha == AlphaMode::Opaque;
    let colors = prim.colors.as_ref().map(|c| {
        c.iter()
            .map(|c| {
                [
                    c[0] * b[0],
                    c[1] * b[1],
                    c[2] * b[2],
                    if opaque { 1.0 } else { c[3] * b[3] },
                ]
            })
            .collect()
    });
    Mesh {
        name: format!("{node_label}: {}", prim.label),
        model,
        mode: prim.mode,
        positions,
        normals,
        indices: prim.indices.clone(),
        material,
        colors,
        mirrored,
        texcoords: prim.texcoords.clone(),
    }
}
