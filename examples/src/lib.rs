//! Shared helpers for the gallery examples (`examples/examples/*.rs`): a gluSphere-style
//! tessellated sphere drawn with vertex arrays (OpenGL 2.1 §2.8), gluPerspective/gluLookAt
//! equivalents (§2.11), writing PNGs into `docs/gallery/`, and [`textbook`]: the scan-line
//! Gouraud and normal interpolation of the illumination lecture's worked example.

pub mod textbook;

use gl::*;
use glam::{Mat4, Vec3};
use std::path::PathBuf;

/// Gallery image size.
pub const SIZE: usize = 320;

/// A sphere tessellated like glutSolidSphere(radius, slices, stacks), with its poles on the y
/// axis: `slices` around y, `stacks` from +y to −y; normals are the unit radius vectors.
pub struct Sphere {
    pub positions: Vec<f32>,
    pub normals: Vec<f32>,
    pub indices: Vec<u32>,
}

impl Sphere {
    pub fn new(radius: f32, slices: u32, stacks: u32) -> Sphere {
        let mut positions = Vec::new();
        let mut normals = Vec::new();
        for i in 0..=stacks {
            let rho = std::f32::consts::PI * i as f32 / stacks as f32;
            for j in 0..=slices {
                let theta = 2.0 * std::f32::consts::PI * j as f32 / slices as f32;
                let n = [theta.sin() * rho.sin(), rho.cos(), theta.cos() * rho.sin()];
                normals.extend(n);
                positions.extend(n.map(|c| c * radius));
            }
        }
        let w = slices + 1;
        let mut indices = Vec::new();
        for i in 0..stacks {
            for j in 0..slices {
                let (a, b, c, d) = (
                    i * w + j,
                    (i + 1) * w + j,
                    (i + 1) * w + j + 1,
                    i * w + j + 1,
                );
                // Counter-clockwise seen from outside; the quad's last vertex (the flat-shading
                // provoking vertex) is shared by its two triangles.
                indices.extend([a, b, d, b, c, d]);
            }
        }
        Sphere {
            positions,
            normals,
            indices,
        }
    }

    /// Draws the sphere with glDrawElements(GL_TRIANGLES) under the current modelview.
    pub fn draw(&self, ctx: &mut gl::Context) {
        ctx.enable_client_state(GL_VERTEX_ARRAY);
        ctx.enable_client_state(GL_NORMAL_ARRAY);
        ctx.vertex_pointer(3, GL_FLOAT, 0, gl::ArraySource::from_f32(&self.positions));
        ctx.normal_pointer(GL_FLOAT, 0, gl::ArraySource::from_f32(&self.normals));
        let bytes: Vec<u8> = self.indices.iter().flat_map(|i| i.to_ne_bytes()).collect();
        ctx.draw_elements(
            GL_TRIANGLES,
            self.indices.len() as GLsizei,
            GL_UNSIGNED_INT,
            &bytes,
        );
    }
}

/// A `SIZE`×`SIZE` context with depth test and lighting on, a 40° perspective and the eye
/// at (0, 0, 2) looking at the origin (the modelview holds that view; lights set afterwards
/// are given in world coordinates).
pub fn setup() -> gl::Context {
    let mut ctx = gl::Context::new(SIZE, SIZE);
    ctx.clear_color(0.0, 0.0, 0.0, 1.0);
    ctx.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ctx.enable(GL_DEPTH_TEST);
    ctx.enable(GL_LIGHTING);
    ctx.matrix_mode(GL_PROJECTION);
    ctx.load_identity();
    perspective(&mut ctx, 40.0, 1.0, 0.5, 10.0);
    ctx.matrix_mode(GL_MODELVIEW);
    ctx.load_identity();
    look_at(&mut ctx, Vec3::new(0.0, 0.0, 2.0), Vec3::ZERO, Vec3::Y);
    ctx
}

/// gluPerspective: glFrustum with top = near·tan(fovy/2).
pub fn perspective(ctx: &mut gl::Context, fovy_deg: f64, aspect: f64, near: f64, far: f64) {
    let t = near * (fovy_deg.to_radians() / 2.0).tan();
    ctx.frustum(-t * aspect, t * aspect, -t, t, near, far);
}

/// gluLookAt: multiplies the current matrix by the view matrix.
pub fn look_at(ctx: &mut gl::Context, eye: Vec3, target: Vec3, up: Vec3) {
    ctx.mult_matrix_f(&Mat4::look_at_rh(eye, target, up).to_cols_array());
}

/// Sets LIGHT`i`'s position (world coordinates under the current modelview), diffuse and
/// specular, and enables it.
pub fn light(
    ctx: &mut gl::Context,
    i: u32,
    position: [f32; 4],
    diffuse: [f32; 4],
    specular: [f32; 4],
) {
    let l = GL_LIGHT0 + i;
    ctx.light_fv(l, GL_POSITION, &position);
    ctx.light_fv(l, GL_DIFFUSE, &diffuse);
    ctx.light_fv(l, GL_SPECULAR, &specular);
    ctx.enable(l);
}

/// Sets the front-and-back material.
pub fn material(
    ctx: &mut gl::Context,
    ambient: [f32; 4],
    diffuse: [f32; 4],
    specular: [f32; 4],
    shininess: f32,
) {
    ctx.material_fv(GL_FRONT_AND_BACK, GL_AMBIENT, &ambient);
    ctx.material_fv(GL_FRONT_AND_BACK, GL_DIFFUSE, &diffuse);
    ctx.material_fv(GL_FRONT_AND_BACK, GL_SPECULAR, &specular);
    ctx.material_f(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
}

/// `docs/gallery/NAME.png`.
pub fn gallery_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../docs/gallery")
        .join(format!("{name}.png"))
}

/// Checks for GL errors, then writes `docs/gallery/NAME.png`.
pub fn save(ctx: &mut gl::Context, name: &str) {
    let e = ctx.get_error();
    assert_eq!(e, GL_NO_ERROR, "{name}: GL error 0x{e:04X}");
    let p = gallery_path(name);
    std::fs::create_dir_all(p.parent().expect("gallery dir")).expect("create docs/gallery");
    ctx.save_png(&p).expect("write PNG");
    println!("wrote {}", p.display());
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_is_closed_outward_and_unit() {
        let s = Sphere::new(0.5, 10, 10);
        assert_eq!(s.positions.len(), 11 * 11 * 3);
        assert_eq!(s.indices.len(), 10 * 10 * 6);
        let p = |i: u32| Vec3::from_slice(&s.positions[3 * i as usize..3 * i as usize + 3]);
        for n in s.normals.chunks(3) {
            assert!((Vec3::from_slice(n).length() - 1.0).abs() < 1e-6);
        }
        let mut outward = 0;
        for t in s.indices.chunks(3) {
            let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
            let n = (b - a).cross(c - a);
            // Pole triangles are degenerate (two vertices coincide); all others face outward
            // when counter-clockwise.
            if n.length() > 1e-7 {
                assert!(n.dot(a + b + c) > 0.0, "inward triangle {t:?}");
                outward += 1;
            }
        }
        assert_eq!(outward, 10 * 10 * 2 - 2 * 10);
    }
}
