//! The benchmark's scenes (issue 7) and their meshes. Every vertex value is computed once here
//! and handed unchanged to each implementation, so all of them draw bit-identical input.
//! Lighting follows OpenGL 2.1 §2.14 (the exp_perf.c probe's 8-light set-up).

use crate::api::{Gl, Indices};
use gl::*;
use std::sync::Arc;

/// A triangle mesh: a (rows+1)×(cols+1) vertex grid, drawable as one triangle strip per row
/// (glBegin/glEnd) or as an indexed GL_TRIANGLES list with the same triangles, winding and
/// provoking vertices.
pub struct Mesh {
    pub rows: usize,
    pub cols: usize,
    pub positions: Arc<[f32]>,
    pub normals: Arc<[f32]>,
    /// (i / cols, j / rows) per vertex, as gluSphere's texture coordinates run.
    pub texcoords: Arc<[f32]>,
    pub indices: Indices,
}

impl Mesh {
    fn from_grid(
        rows: usize,
        cols: usize,
        f: impl Fn(usize, usize) -> ([f32; 3], [f32; 3]),
    ) -> Mesh {
        let mut p = Vec::with_capacity((rows + 1) * (cols + 1) * 3);
        let mut n = Vec::with_capacity(p.capacity());
        let mut t = Vec::with_capacity((rows + 1) * (cols + 1) * 2);
        for j in 0..=rows {
            for i in 0..=cols {
                let (v, nn) = f(j, i);
                p.extend_from_slice(&v);
                n.extend_from_slice(&nn);
                t.extend_from_slice(&[i as f32 / cols as f32, j as f32 / rows as f32]);
            }
        }
        let at = |j: usize, i: usize| (j * (cols + 1) + i) as u32;
        let mut idx = Vec::with_capacity(rows * cols * 6);
        for j in 0..rows {
            for i in 0..cols {
                // Strip order hi0, lo0, hi1, lo1: triangles (hi_i, lo_i, hi_i+1) and
                // (hi_i+1, lo_i, lo_i+1), as a strip emits them.
                let (h0, l0, h1, l1) = (at(j + 1, i), at(j, i), at(j + 1, i + 1), at(j, i + 1));
                idx.extend_from_slice(&[h0, l0, h1, h1, l0, l1]);
            }
        }
        Mesh {
            rows,
            cols,
            positions: p.into(),
            normals: n.into(),
            texcoords: t.into(),
            indices: Indices::new(idx),
        }
    }

    /// The sphere gluSphere(radius, slices, stacks) draws with GLU_SMOOTH normals, with its
    /// float caches: sin/cos in double stored to float, vertex = float products.
    pub fn sphere(radius: f64, slices: usize, stacks: usize) -> Mesh {
        use std::f64::consts::PI;
        let sin1a: Vec<f32> = (0..=slices)
            .map(|i| (2.0 * PI * (i % slices) as f64 / slices as f64).sin() as f32)
            .collect();
        let cos1a: Vec<f32> = (0..=slices)
            .map(|i| (2.0 * PI * (i % slices) as f64 / slices as f64).cos() as f32)
            .collect();
        let angle_b = |j: usize| PI * j as f64 / stacks as f64;
        let sin2b: Vec<f32> = (0..=stacks).map(|j| angle_b(j).sin() as f32).collect();
        let cos2b: Vec<f32> = (0..=stacks).map(|j| angle_b(j).cos() as f32).collect();
        let mut sin1b: Vec<f32> = (0..=stacks)
            .map(|j| (radius * angle_b(j).sin()) as f32)
            .collect();
        let cos1b: Vec<f32> = (0..=stacks)
            .map(|j| (radius * angle_b(j).cos()) as f32)
            .collect();
        sin1b[0] = 0.0;
        sin1b[stacks] = 0.0;
        Mesh::from_grid(stacks, slices, |j, i| {
            (
                [sin1b[j] * sin1a[i], sin1b[j] * cos1a[i], cos1b[j]],
                [sin1a[i] * sin2b[j], cos1a[i] * sin2b[j], cos2b[j]],
            )
        })
    }

    /// A torus around z with major radius `big`, minor radius `small`.
    pub fn torus(big: f64, small: f64, rings: usize, sides: usize) -> Mesh {
        use std::f64::consts::TAU;
        Mesh::from_grid(rings, sides, |j, i| {
            let u = TAU * (j % rings) as f64 / rings as f64;
            let v = TAU * (i % sides) as f64 / sides as f64;
            let (su, cu, sv, cv) = (u.sin(), u.cos(), v.sin(), v.cos());
            let r = big + small * cv;
            (
                [(r * cu) as f32, (r * su) as f32, (small * sv) as f32],
                [(cv * cu) as f32, (cv * su) as f32, sv as f32],
            )
        })
    }

    /// A gently waving height field over [-1,1]², `cells`×`cells` quads.
    pub fn wave_grid(cells: usize) -> Mesh {
        Mesh::from_grid(cells, cells, |j, i| {
            let x = -1.0 + 2.0 * i as f64 / cells as f64;
            let y = -1.0 + 2.0 * j as f64 / cells as f64;
            let (a, b) = (7.0, 5.0);
            let z = 0.05 * (a * x).sin() * (b * y).cos();
            let dzdx = 0.05 * a * (a * x).cos() * (b * y).cos();
            let dzdy = -0.05 * b * (a * x).sin() * (b * y).sin();
            let l = (dzdx * dzdx + dzdy * dzdy + 1.0).sqrt();
            (
                [x as f32, y as f32, z as f32],
                [(-dzdx / l) as f32, (-dzdy / l) as f32, (1.0 / l) as f32],
            )
        })
    }

    /// glBegin(GL_TRIANGLE_STRIP) … glEnd per row, glNormal3f + glVertex3f per vertex.
    #[inline(never)]
    pub fn draw_strips<G: Gl>(&self, g: &mut G) {
        let (p, n) = (&self.positions[..], &self.normals[..]);
        let row = 3 * (self.cols + 1);
        for j in 0..self.rows {
            g.begin(GL_TRIANGLE_STRIP);
            let (hi, lo) = ((j + 1) * row, j * row);
            for i in (0..row).step_by(3) {
                let (h, l) = (hi + i, lo + i);
                g.normal_3f(n[h], n[h + 1], n[h + 2]);
                g.vertex_3f(p[h], p[h + 1], p[h + 2]);
                g.normal_3f(n[l], n[l + 1], n[l + 2]);
                g.vertex_3f(p[l], p[l + 1], p[l + 2]);
            }
            g.end();
        }
    }

    /// [`Mesh::draw_strips`] with glTexCoord2f before each glNormal3f.
    #[inline(never)]
    pub fn draw_strips_textured<G: Gl>(&self, g: &mut G) {
        let (p, n, t) = (&self.positions[..], &self.normals[..], &self.texcoords[..]);
        let row = self.cols + 1;
        for j in 0..self.rows {
            g.begin(GL_TRIANGLE_STRIP);
            for i in 0..row {
                for v in [(j + 1) * row + i, j * row + i] {
                    g.tex_coord_2f(t[2 * v], t[2 * v + 1]);
                    g.normal_3f(n[3 * v], n[3 * v + 1], n[3 * v + 2]);
                    g.vertex_3f(p[3 * v], p[3 * v + 1], p[3 * v + 2]);
                }
            }
            g.end();
        }
    }
}

/// A w×h RGBA8 test image: a checkerboard of `cell`-texel squares over a colour gradient.
pub fn texture_image(w: usize, h: usize, cell: usize) -> Vec<u8> {
    let mut out = Vec::with_capacity(w * h * 4);
    for y in 0..h {
        for x in 0..w {
            let on = ((x / cell) ^ (y / cell)) & 1 == 1;
            let (r, g) = ((255 * x / w) as u8, (255 * y / h) as u8);
            out.extend_from_slice(&if on {
                [r, g, 200, 255]
            } else {
                [40, 255 - g, r, 255]
            });
        }
    }
    out
}

/// How a scene draws.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// gluSphere-style strips (glBegin/glEnd), 8 lights, GL_NORMALIZE.
    SphereImmediate { flat: bool, two_side: bool },
    /// The same sphere through glDrawElements.
    SphereElements,
    /// A torus through glDrawElements, 2 lights.
    Torus,
    /// 20 full-screen lit, depth-tested quads.
    Fill,
    /// A fine height field through glDrawElements, triangles under 2 px.
    Tiny,
    /// Scene 2's mesh and indices from buffer objects.
    SphereBuffers,
    /// Scene 1 with GL_FOG (GL_LINEAR).
    FogSphere,
    /// Scene 1 with a mipmapped 256² texture (LINEAR_MIPMAP_LINEAR, GL_MODULATE).
    TexturedSphere,
    /// Scene 4's quads textured, minified (LINEAR_MIPMAP_LINEAR); `combine`: a second unit
    /// in GL_COMBINE.
    TexturedFill { combine: bool },
}

/// One benchmark scene.
#[derive(Clone, Debug)]
pub struct Scene {
    /// Table id ("1", "6a", "7t", …).
    pub id: String,
    pub name: String,
    pub width: usize,
    pub height: usize,
    pub kind: Kind,
    /// Mesh resolution: sphere slices = stacks, torus rings (sides = rings / 2), grid cells.
    pub tess: usize,
}

impl Scene {
    fn new(id: &str, name: &str, w: usize, h: usize, kind: Kind, tess: usize) -> Scene {
        Scene {
            id: id.into(),
            name: name.into(),
            width: w,
            height: h,
            kind,
            tess,
        }
    }

    pub fn mesh(&self) -> Option<Mesh> {
        match self.kind {
            Kind::SphereImmediate { .. }
            | Kind::SphereElements
            | Kind::SphereBuffers
            | Kind::FogSphere
            | Kind::TexturedSphere => Some(Mesh::sphere(1.8, self.tess, self.tess)),
            Kind::Torus => Some(Mesh::torus(1.2, 0.45, self.tess, self.tess / 2)),
            Kind::Tiny => Some(Mesh::wave_grid(self.tess)),
            Kind::Fill | Kind::TexturedFill { .. } => None,
        }
    }

    pub fn triangles(&self) -> usize {
        match self.kind {
            Kind::SphereImmediate { .. }
            | Kind::SphereElements
            | Kind::SphereBuffers
            | Kind::FogSphere
            | Kind::TexturedSphere => 2 * self.tess * self.tess,
            Kind::Torus => self.tess * self.tess,
            Kind::Tiny => 2 * self.tess * self.tess,
            Kind::Fill | Kind::TexturedFill { .. } => 40,
        }
    }
}

/// Scenes 1–6 of issue 7.
pub fn main_scenes() -> Vec<Scene> {
    let imm = |flat, two_side| Kind::SphereImmediate { flat, two_side };
    vec![
        Scene::new(
            "1",
            "lit sphere 256×256, 8 lights, GL_NORMALIZE, glBegin/glEnd strips",
            1024,
            1024,
            imm(false, false),
            256,
        ),
        Scene::new(
            "2",
            "scene 1 mesh through glDrawElements (GL_TRIANGLES, u32)",
            1024,
            1024,
            Kind::SphereElements,
            256,
        ),
        Scene::new(
            "3",
            "torus 1000×500 (1M triangles), 2 lights, glDrawElements",
            1920,
            1080,
            Kind::Torus,
            1000,
        ),
        Scene::new(
            "4",
            "fill: 20 full-screen lit depth-tested quads",
            2048,
            2048,
            Kind::Fill,
            0,
        ),
        Scene::new(
            "5",
            "tiny: 2M triangles under 2 px (1000×1000 grid), glDrawElements",
            1024,
            1024,
            Kind::Tiny,
            1000,
        ),
        Scene::new(
            "6a",
            "scene 1 with GL_FLAT",
            1024,
            1024,
            imm(true, false),
            256,
        ),
        Scene::new(
            "6b",
            "scene 1 with two-sided lighting",
            1024,
            1024,
            imm(false, true),
            256,
        ),
        Scene::new(
            "8v",
            "scene 2 from buffer objects (GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER)",
            1024,
            1024,
            Kind::SphereBuffers,
            256,
        ),
        Scene::new(
            "8f",
            "scene 1 with GL_FOG (GL_LINEAR)",
            1024,
            1024,
            Kind::FogSphere,
            256,
        ),
        Scene::new(
            "8t",
            "scene 1 textured: 256² RGBA8, GL_GENERATE_MIPMAP, LINEAR_MIPMAP_LINEAR, GL_MODULATE",
            1024,
            1024,
            Kind::TexturedSphere,
            256,
        ),
        Scene::new(
            "8q",
            "scene 4 textured: 20 full-screen quads, 256² minified ×2, LINEAR_MIPMAP_LINEAR",
            2048,
            2048,
            Kind::TexturedFill { combine: false },
            0,
        ),
        Scene::new(
            "8c",
            "scene 8q with a second unit in GL_COMBINE (ADD_SIGNED, 64² LINEAR)",
            2048,
            2048,
            Kind::TexturedFill { combine: true },
            0,
        ),
    ]
}

/// Scene 7: sphere tessellations at 1024² (slices = stacks = n, 2n² triangles).
pub fn triangle_sweep(quick: bool) -> Vec<Scene> {
    let ns: &[usize] = if quick {
        &[23, 64, 128, 256, 512]
    } else {
        &[23, 64, 128, 256, 512, 1024, 1448]
    };
    ns.iter()
        .map(|&n| {
            let name = format!("sphere {n}×{n} at 1024²");
            Scene::new(
                "7t",
                &name,
                1024,
                1024,
                Kind::SphereImmediate {
                    flat: false,
                    two_side: false,
                },
                n,
            )
        })
        .collect()
}

/// Scene 7: the scene-1 sphere at square resolutions.
pub fn resolution_sweep(quick: bool) -> Vec<Scene> {
    let sizes: &[usize] = if quick {
        &[256, 512, 1024, 2048]
    } else {
        &[256, 512, 1024, 2048, 4096]
    };
    sizes
        .iter()
        .map(|&s| {
            let name = format!("scene 1 sphere at {s}²");
            Scene::new(
                "7r",
                &name,
                s,
                s,
                Kind::SphereImmediate {
                    flat: false,
                    two_side: false,
                },
                256,
            )
        })
        .collect()
}

/// gluPerspective(fovy, aspect, near, far) as glFrustum.
fn perspective<G: Gl>(g: &mut G, fovy: f64, aspect: f64, near: f64, far: f64) {
    let fh = (fovy / 360.0 * std::f64::consts::PI).tan() * near;
    let fw = fh * aspect;
    g.frustum(-fw, fw, -fh, fh, near, far);
}

/// exp_perf.c's 8 lights: positional and directional alternating, every third a spot.
fn eight_lights<G: Gl>(g: &mut G) {
    for i in 0..8u32 {
        let a = i as f32 * 0.785;
        let pos = [3.0 * a.cos(), 3.0 * a.sin(), 3.0, (i % 2) as f32];
        let l = GL_LIGHT0 + i;
        g.light_fv(l, GL_POSITION, &pos);
        g.light_fv(l, GL_DIFFUSE, &[0.15, 0.12, 0.1, 1.0]);
        g.light_fv(l, GL_SPECULAR, &[0.3, 0.3, 0.3, 1.0]);
        if i % 3 == 0 {
            g.light_fv(l, GL_SPOT_DIRECTION, &[-pos[0], -pos[1], -pos[2], 0.0]);
            g.light_f(l, GL_SPOT_CUTOFF, 40.0);
            g.light_f(l, GL_SPOT_EXPONENT, 4.0);
        }
        g.enable(l);
    }
    g.material_fv(GL_FRONT, GL_SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    g.material_f(GL_FRONT, GL_SHININESS, 30.0);
}

/// Two lights: a white directional key light and a warm positional fill light.
fn two_lights<G: Gl>(g: &mut G) {
    g.light_fv(GL_LIGHT0, GL_POSITION, &[0.4, 0.6, 1.0, 0.0]);
    g.light_fv(GL_LIGHT0, GL_DIFFUSE, &[0.8, 0.8, 0.8, 1.0]);
    g.light_fv(GL_LIGHT0, GL_SPECULAR, &[0.5, 0.5, 0.5, 1.0]);
    g.light_fv(GL_LIGHT1, GL_POSITION, &[-2.0, -1.0, 3.0, 1.0]);
    g.light_fv(GL_LIGHT1, GL_DIFFUSE, &[0.5, 0.3, 0.1, 1.0]);
    g.light_f(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1);
    g.enable(GL_LIGHT0);
    g.enable(GL_LIGHT1);
    g.material_fv(GL_FRONT, GL_DIFFUSE, &[0.3, 0.6, 0.9, 1.0]);
    g.material_fv(GL_FRONT, GL_SPECULAR, &[0.6, 0.6, 0.6, 1.0]);
    g.material_f(GL_FRONT, GL_SHININESS, 20.0);
}

/// State set once per context (not timed). The clear colour has alpha 0 and every drawn
/// fragment alpha 1, so coverage is alpha ≠ 0.
pub fn setup<G: Gl>(g: &mut G, s: &Scene, mesh: Option<&Mesh>) {
    let aspect = s.width as f64 / s.height as f64;
    g.clear_color(0.0, 0.0, 0.0, 0.0);
    g.enable(GL_DEPTH_TEST);
    g.enable(GL_LIGHTING);
    g.matrix_mode(GL_PROJECTION);
    g.load_identity();
    match s.kind {
        Kind::SphereImmediate { .. }
        | Kind::SphereElements
        | Kind::SphereBuffers
        | Kind::Torus
        | Kind::FogSphere
        | Kind::TexturedSphere => perspective(g, 40.0, aspect, 1.0, 20.0),
        Kind::Fill | Kind::Tiny | Kind::TexturedFill { .. } => {
            g.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
        }
    }
    g.matrix_mode(GL_MODELVIEW);
    g.load_identity();
    match s.kind {
        Kind::SphereImmediate { flat, two_side } => {
            g.translate_f(0.0, 0.0, -5.0);
            g.enable(GL_NORMALIZE);
            eight_lights(g);
            if flat {
                g.shade_model(GL_FLAT);
            }
            if two_side {
                g.light_model_i(GL_LIGHT_MODEL_TWO_SIDE, 1);
                g.material_fv(GL_BACK, GL_DIFFUSE, &[0.9, 0.2, 0.2, 1.0]);
            }
        }
        Kind::SphereElements | Kind::SphereBuffers => {
            g.translate_f(0.0, 0.0, -5.0);
            g.enable(GL_NORMALIZE);
            eight_lights(g);
        }
        Kind::FogSphere => {
            g.translate_f(0.0, 0.0, -5.0);
            g.enable(GL_NORMALIZE);
            eight_lights(g);
            g.enable(GL_FOG);
            g.fog_i(GL_FOG_MODE, GL_LINEAR as GLint);
            g.fog_f(GL_FOG_START, 3.5);
            g.fog_f(GL_FOG_END, 7.0);
            g.fog_fv(GL_FOG_COLOR, &[0.5, 0.6, 0.7, 1.0]);
        }
        Kind::TexturedSphere => {
            g.translate_f(0.0, 0.0, -5.0);
            g.enable(GL_NORMALIZE);
            eight_lights(g);
            mipmapped_texture(g, 256, 16);
            g.enable(GL_TEXTURE_2D);
        }
        Kind::TexturedFill { combine } => {
            two_lights(g);
            mipmapped_texture(g, 256, 16);
            g.enable(GL_TEXTURE_2D);
            if combine {
                g.active_texture(GL_TEXTURE1);
                g.new_texture_2d();
                g.tex_image_2d_rgba8(64, 64, &texture_image(64, 64, 4));
                for (p, v) in [
                    (GL_TEXTURE_MIN_FILTER, GL_LINEAR),
                    (GL_TEXTURE_MAG_FILTER, GL_LINEAR),
                ] {
                    g.tex_parameter_i(GL_TEXTURE_2D, p, v as GLint);
                }
                for (p, v) in [
                    (GL_TEXTURE_ENV_MODE, GL_COMBINE),
                    (GL_COMBINE_RGB, GL_ADD_SIGNED),
                    (GL_SOURCE0_RGB, GL_PREVIOUS),
                    (GL_SOURCE1_RGB, GL_TEXTURE),
                    (GL_COMBINE_ALPHA, GL_MODULATE),
                ] {
                    g.tex_env_i(p, v as GLint);
                }
                g.enable(GL_TEXTURE_2D);
                g.active_texture(GL_TEXTURE0);
            }
        }
        Kind::Torus => {
            g.translate_f(0.0, 0.0, -5.0);
            two_lights(g);
        }
        Kind::Fill => two_lights(g),
        Kind::Tiny => {
            g.light_fv(GL_LIGHT0, GL_POSITION, &[0.3, 0.5, 1.0, 0.0]);
            g.enable(GL_LIGHT0);
        }
    }
    if let (Some(m), Kind::SphereBuffers) = (mesh, s.kind) {
        let f = |v: &[f32]| v.iter().flat_map(|x| x.to_ne_bytes()).collect::<Vec<u8>>();
        let mut data = f(&m.positions);
        let normals = data.len();
        data.extend(f(&m.normals));
        g.new_buffer(GL_ARRAY_BUFFER, &data);
        g.new_buffer(GL_ELEMENT_ARRAY_BUFFER, &m.indices.bytes);
        g.enable_client_state(GL_VERTEX_ARRAY);
        g.enable_client_state(GL_NORMAL_ARRAY);
        g.vertex_pointer_offset(3, 0);
        g.normal_pointer_offset(normals);
    }
    if let Some(m) = mesh {
        if matches!(s.kind, Kind::SphereElements | Kind::Torus | Kind::Tiny) {
            g.enable_client_state(GL_VERTEX_ARRAY);
            g.enable_client_state(GL_NORMAL_ARRAY);
            g.vertex_pointer_f32(3, m.positions.clone());
            g.normal_pointer_f32(m.normals.clone());
        }
    }
}

/// A bound, mipmapped (GL_GENERATE_MIPMAP) w×w [`texture_image`] sampled LINEAR_MIPMAP_LINEAR.
fn mipmapped_texture<G: Gl>(g: &mut G, w: usize, cell: usize) {
    g.new_texture_2d();
    g.tex_parameter_i(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, 1);
    g.tex_image_2d_rgba8(w, w, &texture_image(w, w, cell));
    for (p, v) in [
        (GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR),
        (GL_TEXTURE_MAG_FILTER, GL_LINEAR),
    ] {
        g.tex_parameter_i(GL_TEXTURE_2D, p, v as GLint);
    }
}

/// One frame: clear, draw, glFinish.
pub fn frame<G: Gl>(g: &mut G, s: &Scene, mesh: Option<&Mesh>) {
    g.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    g.push_matrix();
    match (s.kind, mesh) {
        (Kind::SphereImmediate { .. } | Kind::FogSphere, Some(m)) => {
            g.rotate_f(25.0, 0.3, 1.0, 0.0);
            m.draw_strips(g);
        }
        (Kind::TexturedSphere, Some(m)) => {
            g.rotate_f(25.0, 0.3, 1.0, 0.0);
            m.draw_strips_textured(g);
        }
        (Kind::SphereElements, Some(m)) => {
            g.rotate_f(25.0, 0.3, 1.0, 0.0);
            g.draw_elements_u32(GL_TRIANGLES, &m.indices);
        }
        (Kind::SphereBuffers, Some(m)) => {
            g.rotate_f(25.0, 0.3, 1.0, 0.0);
            g.draw_elements_buffer(GL_TRIANGLES, m.indices.u32.len(), 0);
        }
        (Kind::Torus, Some(m)) => {
            g.rotate_f(55.0, 1.0, 0.2, 0.0);
            g.draw_elements_u32(GL_TRIANGLES, &m.indices);
        }
        (Kind::Tiny, Some(m)) => {
            g.rotate_f(7.0, 0.0, 0.0, 1.0);
            g.draw_elements_u32(GL_TRIANGLES, &m.indices);
        }
        (Kind::Fill | Kind::TexturedFill { .. }, _) => {
            let tex = matches!(s.kind, Kind::TexturedFill { .. });
            let two = s.kind == Kind::TexturedFill { combine: true };
            // Back to front, so every fragment of every quad passes the depth test.
            for k in 0..20 {
                let z = 0.9 - 0.09 * k as f32;
                let t = k as f32 / 20.0;
                g.begin(GL_QUADS);
                for (x, y, n) in [
                    (-1.0, -1.0, [-0.3, -0.3]),
                    (1.0, -1.0, [0.3 * t, -0.3]),
                    (1.0, 1.0, [0.3, 0.3]),
                    (-1.0, 1.0, [-0.3, 0.3 * t]),
                ] {
                    if tex {
                        // 16 repeats over 2048 pixels: two texels per pixel, LOD 1.
                        let (u, v) = (8.0 * (x + 1.0) + t, 8.0 * (y + 1.0));
                        g.tex_coord_2f(u, v);
                        if two {
                            g.multi_tex_coord_2f(GL_TEXTURE1, 0.3 * u, 0.3 * v);
                        }
                    }
                    g.normal_3f(n[0], n[1], 1.0);
                    g.vertex_3f(x, y, z);
                }
                g.end();
            }
        }
        _ => {}
    }
    g.pop_matrix();
    g.finish();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_counts_and_radius() {
        let m = Mesh::sphere(1.8, 256, 256);
        assert_eq!(2 * m.rows * m.cols, 131_072);
        assert_eq!(m.indices.u32.len(), 3 * 131_072);
        assert_eq!(m.positions.len(), 257 * 257 * 3);
        for v in m.positions.chunks(3) {
            let r = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            assert!((r - 1.8).abs() < 1e-5, "radius {r}");
        }
        let max = *m.indices.u32.iter().max().unwrap() as usize;
        assert_eq!(max, 257 * 257 - 1);
    }

    #[test]
    fn grid_triangles_match_strip_order() {
        // Row 0 of a 1×2 grid: strip hi0 lo0 hi1 lo1 hi2 lo2 = 3 0 4 1 5 2.
        let m = Mesh::from_grid(1, 2, |j, i| ([i as f32, j as f32, 0.0], [0.0, 0.0, 1.0]));
        assert_eq!(m.indices.u32, vec![3, 0, 4, 4, 0, 1, 4, 1, 5, 5, 1, 2]);
        assert_eq!(m.indices.bytes.len(), 12 * 4);
    }

    #[test]
    fn scene_triangle_counts() {
        let s = main_scenes();
        assert_eq!(s[0].triangles(), 131_072);
        assert_eq!(s[2].triangles(), 1_000_000);
        assert_eq!(s[4].triangles(), 2_000_000);
        let t = triangle_sweep(false);
        assert!(t.first().unwrap().triangles() >= 1000);
        assert!(t.last().unwrap().triangles() >= 4_000_000);
    }
}
