//! Library-level tests of the glTF → scene mapping on small generated files.

mod common;
use common::*;
use fixedgl::asset::CameraProjection;
use fixedgl::camera::Projection;
use fixedgl::scene::{self, Mode};
use glam::{Mat4, Vec3};
use serde_json::json;

#[test]
fn node_hierarchy_multiplies_transforms() {
    let dir = tmpdir("hier");
    // Root: translate (1,0,0) then scale 2 → child quad spans x in [-1, 3], y in [-2, 2].
    let (mut doc, bin) = document(
        &[quad()],
        json!({"translation": [1.0, 0.0, 0.0], "scale": [2.0, 2.0, 2.0]}),
        vec![],
        json!({}),
    );
    doc["nodes"][1]["translation"] = json!([0.0, 0.0, -1.0]);
    let s = scene::load_path(&write(&dir, &doc, &bin)).unwrap();
    assert_eq!(s.meshes.len(), 1);
    let m = &s.meshes[0];
    let expect = Mat4::from_translation(Vec3::X)
        * Mat4::from_scale(Vec3::splat(2.0))
        * Mat4::from_translation(-Vec3::Z);
    assert!(m.model.abs_diff_eq(expect, 1e-6));
    assert_eq!(s.bounds.min, Vec3::new(-1.0, -2.0, -2.0));
    assert_eq!(s.bounds.max, Vec3::new(3.0, 2.0, -2.0));
    assert_eq!(m.mode, Mode::Triangles);
    assert_eq!(m.indices.as_deref(), Some(&[0u32, 1, 2, 0, 2, 3][..]));
    // Material: dielectric, roughness 0.5.
    assert_eq!(m.material.gl.diffuse, [0.9, 0.2, 0.1, 1.0]);
    assert_eq!(m.material.gl.specular, [0.5, 0.5, 0.5, 1.0]);
    assert_eq!(
        m.material.gl.shininess,
        fixedgl::material::shininess_from_roughness(0.5)
    );
    assert!(s.cameras.is_empty() && s.lights.is_empty());
}

#[test]
fn lights_and_camera_from_nodes() {
    let dir = tmpdir("lights");
    let q = glam::Quat::from_rotation_x(-std::f32::consts::FRAC_PI_2); // −z → −y
    let extra_nodes = vec![
        json!({"translation": [0.0, 3.0, 0.0], "extensions": {"KHR_lights_punctual": {"light": 0}}}),
        json!({"rotation": q.to_array(), "extensions": {"KHR_lights_punctual": {"light": 1}}}),
        json!({"translation": [0.0, 2.0, 0.0], "rotation": q.to_array(), "extensions": {"KHR_lights_punctual": {"light": 2}}}),
        json!({"translation": [0.0, 0.0, 5.0], "camera": 0}),
    ];
    let extra = json!({
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"type": "point", "color": [1.0, 0.5, 0.0], "intensity": 2.0, "name": "bulb"},
            {"type": "directional", "intensity": 0.5},
            {"type": "spot", "intensity": 10.0, "spot": {"innerConeAngle": 0.1, "outerConeAngle": 0.5}}
        ]}},
        "cameras": [{"type": "orthographic", "orthographic": {"xmag": 2.0, "ymag": 1.5, "znear": 0.1, "zfar": 20.0}}]
    });
    let (doc, bin) = document(&[quad()], json!({}), extra_nodes, extra);
    let s = scene::load_path(&write(&dir, &doc, &bin)).unwrap();
    assert_eq!(s.lights.len(), 3);
    let (p, d, sp) = (&s.lights[0], &s.lights[1], &s.lights[2]);
    assert_eq!(p.name, "light 0 'bulb'");
    assert_eq!(p.position, [0.0, 3.0, 0.0, 1.0]);
    assert_eq!(p.attenuation, [1.0, 0.0, 0.5]);
    assert_eq!(p.diffuse, [1.0, 0.5, 0.0, 1.0]);
    assert!(d.position[3] == 0.0 && (d.position[1] - 1.0).abs() < 1e-6);
    assert_eq!(d.diffuse, [0.5, 0.5, 0.5, 1.0]);
    assert_eq!(sp.position, [0.0, 2.0, 0.0, 1.0]);
    assert!((Vec3::from(sp.spot_direction) - Vec3::NEG_Y).length() < 1e-6);
    assert!((sp.spot_cutoff - 0.5f32.to_degrees()).abs() < 1e-4);
    assert!(((0.3f32).cos().powf(sp.spot_exponent) - 0.5).abs() < 1e-5);
    assert_eq!(s.cameras.len(), 1);
    let inst = &s.cameras[0];
    assert_eq!(inst.label, "camera 0 on node 5");
    assert_eq!(
        inst.projection,
        CameraProjection::Orthographic {
            xmag: 2.0,
            ymag: 1.5,
            znear: 0.1,
            zfar: 20.0
        }
    );
    let cam = fixedgl::camera::from_instance(inst, None).unwrap();
    assert!(cam
        .view
        .abs_diff_eq(Mat4::from_translation(Vec3::new(0.0, 0.0, -5.0)), 1e-6));
    assert_eq!(
        cam.projection,
        Projection::Orthographic {
            ymag: 1.5,
            znear: 0.1,
            zfar: 20.0
        }
    );
}

#[test]
fn default_scene_has_seven_lights_and_a_camera() {
    let s = scene::load_bytes(fixedgl::DEFAULT_SCENE, None).unwrap();
    assert_eq!(s.lights.len(), 7);
    let directional = s.lights.iter().filter(|l| l.position[3] == 0.0).count();
    let spots = s.lights.iter().filter(|l| l.spot_cutoff < 180.0).count();
    let attenuated = s
        .lights
        .iter()
        .filter(|l| l.position[3] == 1.0 && l.attenuation[2] > 0.0)
        .count();
    assert_eq!((directional, spots, attenuated), (2, 2, 5));
    assert_eq!(s.cameras.len(), 1);
    assert!(s.meshes.len() >= 6);
    let mut mats: Vec<[u32; 4]> = s
        .meshes
        .iter()
        .map(|m| m.material.gl.diffuse.map(f32::to_bits))
        .collect();
    mats.sort();
    mats.dedup();
    assert!(mats.len() >= 6, "{} distinct materials", mats.len());
}

#[test]
fn embedded_data_uri_buffer() {
    assert_eq!(base64(b"Man"), "TWFu");
    assert_eq!(base64(b"Ma"), "TWE=");
    assert_eq!(base64(b"M"), "TQ==");
    let dir = tmpdir("datauri");
    let (mut doc, bin) = document(&[quad()], json!({}), vec![], json!({}));
    doc["buffers"][0]["uri"] = json!(format!(
        "data:application/octet-stream;base64,{}",
        base64(&bin)
    ));
    let p = dir.join("embedded.gltf");
    std::fs::write(&p, serde_json::to_vec(&doc).unwrap()).unwrap();
    let s = scene::load_path(&p).unwrap();
    assert_eq!(s.meshes[0].positions.len(), 4);
    assert_eq!(s.meshes[0].normals.as_ref().unwrap()[3], [0.0, 0.0, 1.0]);
}
