//! Scene + options → GL calls on a `gl::Context` → image. [`prepare`] does everything that is
//! not a GL call (camera choice, lights kept, normals) so it can be tested on its own; [`draw`]
//! issues the calls: projection and modelview (OpenGL 2.1 §2.11), lights and light model
//! (§2.14.1), materials, vertex arrays and glDrawElements (§2.8).

use crate::camera::{self, Camera, Projection};
use crate::light::{self, GlLight};
use crate::material::GlMaterial;
use crate::normals;
use crate::options::{RenderOptions, Shade};
use crate::scene::{Mode, Scene};
use crate::{err, Result};
use gl::*;
use glam::{Mat4, Vec3};

/// One vertex-array draw.
#[derive(Clone, Debug, PartialEq)]
pub struct Draw {
    pub model: Mat4,
    pub mode: Mode,
    pub positions: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    /// `None`: glDrawArrays over all vertices.
    pub indices: Option<Vec<u32>>,
    pub material: GlMaterial,
    /// Per-vertex ambient and diffuse (GL_COLOR_MATERIAL), if the mesh has COLOR_0.
    pub colors: Option<Vec<[f32; 4]>>,
}

/// What [`draw`] renders.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    pub camera: Camera,
    pub lights: Vec<GlLight>,
    /// Set when lights were dropped (GL has eight).
    pub warning: Option<String>,
    pub draws: Vec<Draw>,
    /// Centre of the scene's bounds (the turntable's axis goes through it, along world y).
    pub center: Vec3,
}

/// Chooses the camera and lights and gives every mesh normals.
pub fn prepare(scene: &Scene, opts: &RenderOptions) -> Result<Plan> {
    let aspect = opts.width as f32 / opts.height as f32;
    let b = &scene.bounds;
    let camera = match (&opts.camera, &scene.camera) {
        (Some(l), _) => camera::look_at(l.eye, l.target, l.up, b),
        (None, Some(c)) => {
            let mut c = *c;
            let eye = c.view.inverse().transform_point3(Vec3::ZERO);
            if let Projection::Perspective { zfar, .. } = &mut c.projection {
                if !zfar.is_finite() {
                    *zfar = camera::clip_planes(eye, b).1;
                }
            }
            c
        }
        (None, None) => camera::frame(b, aspect),
    };
    let (mut lights, warning) = light::combine(scene.lights.clone(), &opts.lights)?;
    if lights.is_empty() {
        lights.push(GlLight::gl_default_light0());
    }
    let mut draws = Vec::with_capacity(scene.meshes.len());
    for m in &scene.meshes {
        let d = match (&m.normals, opts.shade) {
            (Some(n), _) => Draw {
                model: m.model,
                mode: m.mode,
                positions: m.positions.clone(),
                normals: n.clone(),
                indices: m.indices.clone(),
                material: m.material,
                colors: m.colors.clone(),
            },
            (None, Shade::Flat) => {
                let tris = normals::triangles(m.mode, &m.elements());
                let (p, n) = normals::flat(&m.positions, &tris);
                Draw {
                    model: m.model,
                    mode: Mode::Triangles,
                    positions: p,
                    normals: n,
                    indices: None,
                    material: m.material,
                    colors: m
                        .colors
                        .as_ref()
                        .map(|c| tris.iter().flatten().map(|&v| c[v as usize]).collect()),
                }
            }
            (None, _) => {
                let tris = normals::triangles(m.mode, &m.elements());
                Draw {
                    model: m.model,
                    mode: m.mode,
                    positions: m.positions.clone(),
                    normals: normals::averaged(&m.positions, &tris),
                    indices: m.indices.clone(),
                    material: m.material,
                    colors: m.colors.clone(),
                }
            }
        };
        draws.push(d);
    }
    Ok(Plan {
        camera,
        lights,
        warning,
        draws,
        center: b.center(),
    })
}

fn gl_mode(m: Mode) -> GLenum {
    match m {
        Mode::Triangles => GL_TRIANGLES,
        Mode::TriangleStrip => GL_TRIANGLE_STRIP,
        Mode::TriangleFan => GL_TRIANGLE_FAN,
    }
}

fn flatten(v: &[[f32; 3]]) -> Vec<f32> {
    v.iter().flatten().copied().collect()
}

fn set_light(ctx: &mut gl::Context, i: usize, l: &GlLight) {
    let id = GL_LIGHT0 + i as GLenum;
    ctx.light_fv(id, GL_AMBIENT, &l.ambient);
    ctx.light_fv(id, GL_DIFFUSE, &l.diffuse);
    ctx.light_fv(id, GL_SPECULAR, &l.specular);
    ctx.light_fv(id, GL_POSITION, &l.position);
    ctx.light_fv(id, GL_SPOT_DIRECTION, &l.spot_direction);
    ctx.light_f(id, GL_SPOT_EXPONENT, l.spot_exponent);
    ctx.light_f(id, GL_SPOT_CUTOFF, l.spot_cutoff);
    ctx.light_f(id, GL_CONSTANT_ATTENUATION, l.attenuation[0]);
    ctx.light_f(id, GL_LINEAR_ATTENUATION, l.attenuation[1]);
    ctx.light_f(id, GL_QUADRATIC_ATTENUATION, l.attenuation[2]);
    ctx.enable(id);
}

/// Renders the plan, the world (geometry and lights) turned by `spin` radians about the
/// vertical axis through the centre of its bounds: the camera orbits the scene (the turntable).
/// Eye-space lights (the headlight) stay with the camera.
pub fn draw(plan: &Plan, opts: &RenderOptions, spin: f32) -> Result<image::RgbaImage> {
    let mut ctx = gl::Context::new(opts.width as usize, opts.height as usize);
    let bg = opts.background;
    ctx.clear_color(bg[0], bg[1], bg[2], bg[3]);
    ctx.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ctx.enable(GL_DEPTH_TEST);
    ctx.enable(GL_LIGHTING);
    ctx.enable(GL_NORMALIZE);
    match opts.shade {
        Shade::Flat => ctx.shade_model(GL_FLAT),
        Shade::Smooth => ctx.shade_model(GL_SMOOTH),
        Shade::Phong => {
            ctx.shade_model(GL_PHONG_WIN);
            if ctx.get_error() != GL_NO_ERROR {
                return Err(err!(
                    "--shade phong: this build's gl crate does not implement GL_PHONG_WIN yet"
                ));
            }
        }
    }
    if let Some(a) = opts.ambient {
        ctx.light_model_fv(GL_LIGHT_MODEL_AMBIENT, &a);
    }
    ctx.light_model_i(GL_LIGHT_MODEL_TWO_SIDE, opts.two_side as GLint);
    ctx.light_model_i(GL_LIGHT_MODEL_LOCAL_VIEWER, opts.local_viewer as GLint);
    if opts.separate_specular {
        ctx.light_model_i(
            GL_LIGHT_MODEL_COLOR_CONTROL,
            GL_SEPARATE_SPECULAR_COLOR as GLint,
        );
    }

    ctx.matrix_mode(GL_PROJECTION);
    ctx.load_identity();
    let [l, r, b, t, n, f] = plan
        .camera
        .projection
        .planes(opts.width as f32 / opts.height as f32);
    match plan.camera.projection {
        Projection::Perspective { .. } => ctx.frustum(l, r, b, t, n, f),
        Projection::Orthographic { .. } => ctx.ortho(l, r, b, t, n, f),
    }
    ctx.matrix_mode(GL_MODELVIEW);
    ctx.load_identity();
    // Eye-space lights with the identity modelview, world-space ones with the view matrix.
    for (i, li) in plan.lights.iter().enumerate().filter(|(_, l)| l.eye_space) {
        set_light(&mut ctx, i, li);
    }
    // The turntable turns the whole world (geometry and its lights) under the camera.
    let c = plan.center;
    let turn = Mat4::from_translation(c) * Mat4::from_rotation_y(spin) * Mat4::from_translation(-c);
    ctx.load_matrix_f(&(plan.camera.view * turn).to_cols_array());
    for (i, li) in plan.lights.iter().enumerate().filter(|(_, l)| !l.eye_space) {
        set_light(&mut ctx, i, li);
    }

    ctx.enable_client_state(GL_VERTEX_ARRAY);
    ctx.enable_client_state(GL_NORMAL_ARRAY);
    for d in &plan.draws {
        ctx.push_matrix();
        ctx.mult_matrix_f(&d.model.to_cols_array());
        let m = &d.material;
        ctx.material_fv(GL_FRONT_AND_BACK, GL_AMBIENT, &m.ambient);
        ctx.material_fv(GL_FRONT_AND_BACK, GL_DIFFUSE, &m.diffuse);
        ctx.material_fv(GL_FRONT_AND_BACK, GL_SPECULAR, &m.specular);
        ctx.material_fv(GL_FRONT_AND_BACK, GL_EMISSION, &m.emission);
        ctx.material_f(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
        ctx.vertex_pointer(
            3,
            GL_FLOAT,
            0,
            gl::ArraySource::from_f32(&flatten(&d.positions)),
        );
        ctx.normal_pointer(GL_FLOAT, 0, gl::ArraySource::from_f32(&flatten(&d.normals)));
        if let Some(c) = &d.colors {
            let flat: Vec<f32> = c.iter().flatten().copied().collect();
            ctx.color_material(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
            ctx.enable(GL_COLOR_MATERIAL);
            ctx.enable_client_state(GL_COLOR_ARRAY);
            ctx.color_pointer(4, GL_FLOAT, 0, gl::ArraySource::from_f32(&flat));
        }
        match &d.indices {
            Some(idx) => {
                let bytes: Vec<u8> = idx.iter().flat_map(|i| i.to_ne_bytes()).collect();
                ctx.draw_elements(
                    gl_mode(d.mode),
                    idx.len() as GLsizei,
                    GL_UNSIGNED_INT,
                    &bytes,
                );
            }
            None => ctx.draw_arrays(gl_mode(d.mode), 0, d.positions.len() as GLsizei),
        }
        if d.colors.is_some() {
            ctx.disable(GL_COLOR_MATERIAL);
            ctx.disable_client_state(GL_COLOR_ARRAY);
        }
        ctx.pop_matrix();
    }
    let e = ctx.get_error();
    if e != GL_NO_ERROR {
        return Err(err!(
            "GL error 0x{e:04X} while rendering (a fixedgl bug; please report it)"
        ));
    }
    Ok(ctx.to_image())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::Bounds;
    use crate::light::parse_light_spec;
    use crate::scene::Mesh;

    fn quad_scene(normals: bool) -> Scene {
        let positions = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ];
        let mut bounds = Bounds::empty();
        positions.iter().for_each(|p| bounds.add(Vec3::from(*p)));
        Scene {
            meshes: vec![Mesh {
                name: "q".into(),
                model: Mat4::IDENTITY,
                mode: Mode::TriangleFan,
                normals: normals.then(|| vec![[0.0, 0.0, 1.0]; 4]),
                positions,
                indices: None,
                material: GlMaterial::default(),
                colors: None,
            }],
            camera: None,
            camera_aspect: None,
            lights: vec![],
            bounds,
        }
    }

    #[test]
    fn no_lights_gives_the_gl_headlight() {
        let p = prepare(&quad_scene(true), &RenderOptions::default()).unwrap();
        assert_eq!(p.lights, vec![GlLight::gl_default_light0()]);
        let opts = RenderOptions {
            lights: vec![parse_light_spec("1,1,1", 0).unwrap()],
            ..Default::default()
        };
        let p = prepare(&quad_scene(true), &opts).unwrap();
        assert_eq!(p.lights.len(), 1);
        assert_eq!(p.lights[0].position, [1.0, 1.0, 1.0, 1.0]);
    }

    #[test]
    fn normals_follow_the_shade_mode() {
        let flat = RenderOptions {
            shade: Shade::Flat,
            ..Default::default()
        };
        let p = prepare(&quad_scene(false), &flat).unwrap();
        assert_eq!(
            (p.draws[0].mode, p.draws[0].positions.len()),
            (Mode::Triangles, 6)
        );
        assert!(p.draws[0].normals.iter().all(|n| *n == [0.0, 0.0, 1.0]));
        let p = prepare(&quad_scene(false), &RenderOptions::default()).unwrap();
        assert_eq!(
            (p.draws[0].mode, p.draws[0].positions.len()),
            (Mode::TriangleFan, 4)
        );
        assert!(p.draws[0].normals.iter().all(|n| *n == [0.0, 0.0, 1.0]));
    }
}
