//! Scene + options → GL calls on a `gl::Context` → image. [`prepare`] does everything that is
//! not a GL call (camera choice, lights kept, normals, unlit colours) so it can be tested on its
//! own; [`draw`] issues the calls: projection and modelview (OpenGL 2.1 §2.11), lights and light
//! model (§2.14.1), per-material culling (§3.5.1), alpha test (§4.1.4) and blending (§4.1.8),
//! vertex arrays and glDrawElements (§2.8). Opaque and masked primitives are drawn first in
//! scene order, blended ones after them from the farthest to the nearest, without depth writes.
//! `--ssaa N` renders N×N times the pixels and averages each N×N block (a box filter).

use crate::camera::{self, Bounds, Camera, Projection};
use crate::light::{self, GlLight};
use crate::material::{AlphaMode, Material};
use crate::normals;
use crate::options::{RenderOptions, Shade};
use crate::scene::{Mode, Scene};
use crate::{err, Result};
use gl::*;
use glam::{Mat4, Vec3};

/// One vertex-array draw.
#[derive(Clone, Debug, PartialEq)]
pub struct Draw {
    pub name: String,
    pub model: Mat4,
    pub mode: Mode,
    pub positions: Vec<[f32; 3]>,
    /// `None` for unlit draws.
    pub normals: Option<Vec<[f32; 3]>>,
    /// `None`: glDrawArrays over all vertices.
    pub indices: Option<Vec<u32>>,
    pub material: Material,
    /// Lit: per-vertex ambient and diffuse (GL_COLOR_MATERIAL). Unlit: the vertex colours.
    pub colors: Option<Vec<[f32; 4]>>,
    /// GL_LIGHTING on. Off for KHR_materials_unlit, and for points and lines without normals
    /// (glTF 2.0 §3.7.2.1: base colour plus emissive).
    pub lit: bool,
    /// Unlit draws without colours: glColor.
    pub unlit_color: [f32; 4],
    /// glFrontFace(GL_CW): the model matrix mirrors.
    pub mirrored: bool,
    /// World-space centre of its bounds (blended draws are sorted by its depth).
    pub center: Vec3,
    /// TEXCOORD_n sets, for the material's textures (see [`crate::texture`]).
    pub texcoords: Vec<Vec<[f32; 2]>>,
    /// baseColorTexture on texture unit 0 (GL_MODULATE over the lit or unlit colour).
    pub base_texture: Option<BoundTexture>,
    /// Emission added on texture unit 1, after the base texture, instead of GL_EMISSION (which
    /// unit 0 would modulate): set when the draw has a base or emissive texture.
    pub emission_unit: Option<EmissionUnit>,
    /// occlusionTexture and its strength: drawn as a second, additive pass of the ambient
    /// terms alone, times the occlusion (the first pass has no ambient term).
    pub occlusion: Option<(BoundTexture, f32)>,
}

/// Which terms a drawing pass of a primitive carries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Pass {
    /// Everything (no occlusion texture).
    All,
    /// Everything but the ambient terms (GL_AMBIENT 0).
    Direct,
    /// The ambient terms only, times the base and occlusion textures, added with
    /// glBlendFunc(GL_ONE, GL_ONE) where the first pass left its depth (GL_EQUAL).
    Ambient,
}

/// A texture as one unit draws it.
#[derive(Clone, Debug, PartialEq)]
pub struct BoundTexture {
    /// Index into [`Plan::images`].
    pub image: usize,
    pub sampler: crate::texture::SamplerGl,
    /// The TEXCOORD_n set (index into [`Draw::texcoords`]).
    pub set: usize,
    /// KHR_texture_transform: the unit's texture matrix.
    pub transform: Option<[f32; 16]>,
}

/// Texture unit 1: `previous + emissiveFactor·emissiveStrength · emissiveTexture` (the factor
/// is multiplied into the texels at upload; without an emissive texture, a 1×1 texture of it).
#[derive(Clone, Debug, PartialEq)]
pub struct EmissionUnit {
    pub factor: [f32; 3],
    pub texture: Option<BoundTexture>,
}

/// What [`draw`] renders.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    pub camera: Camera,
    /// Which camera, for `--verbose`.
    pub camera_description: String,
    pub lights: Vec<GlLight>,
    /// "warning: …" lines (lights dropped, textures not applied).
    pub warnings: Vec<String>,
    pub draws: Vec<Draw>,
    /// Centre of the framing bounds (the turntable's axis goes through it, along world y).
    pub center: Vec3,
    /// The scene's images (see [`BoundTexture::image`]).
    pub images: Vec<crate::texture::ImageSlot>,
}

fn add_rgb(c: [f32; 4], e: [f32; 3]) -> [f32; 4] {
    [c[0] + e[0], c[1] + e[1], c[2] + e[2], c[3]]
}

/// Chooses the camera and lights and gives every lit triangle mesh normals. `framing` is the
/// bounds the camera frames and fits its clip planes to (the scene's, or their union over
/// every frame of an animation).
pub fn prepare(scene: &Scene, opts: &RenderOptions, framing: &Bounds) -> Result<Plan> {
    let aspect = opts.width as f32 / opts.height as f32;
    let chosen = camera::choose(&scene.cameras, framing, &opts.camera, aspect)?;
    let (mut lights, warning) = light::combine(scene.lights.clone(), &opts.lights)?;
    if lights.is_empty() {
        lights.push(GlLight::gl_default_light0());
    }
    let mut warnings: Vec<String> = warning.into_iter().collect();
    let mut draws = Vec::with_capacity(scene.meshes.len());
    let mut unusable = std::collections::BTreeSet::new();
    for m in &scene.meshes {
        let mat = &m.material;
        let lit = !(mat.unlit || m.mode.is_points_or_lines() && m.normals.is_none());
        let mut bind = |slot| -> Option<BoundTexture> {
            let t = crate::texture::find(&mat.textures, slot)?;
            let set = t.tex_coord as usize;
            let why = match t.image.map(|i| scene.images.get(i)) {
                None | Some(None) => Some("its image has no source".to_string()),
                Some(Some(Err(e))) => Some(e.clone()),
                Some(Some(Ok(_))) if m.texcoords.get(set).is_none_or(|v| v.is_empty()) => {
                    Some(format!("{} has no TEXCOORD_{set}", m.name))
                }
                Some(Some(Ok(_))) => None,
            };
            if let Some(why) = why {
                unusable.insert(format!(
                    "warning: {}: {} ({}) cannot be used: {why}; drawn without it",
                    mat.label,
                    slot.name(),
                    t.label
                ));
                return None;
            }
            Some(BoundTexture {
                image: t.image?,
                sampler: t.sampler,
                set,
                transform: t.transform,
            })
        };
        let base_texture = bind(crate::texture::Slot::BaseColor);
        let emissive_texture = bind(crate::texture::Slot::Emissive);
        let has_occlusion = crate::texture::find(&mat.textures, crate::texture::Slot::Occlusion);
        let occlusion = match has_occlusion {
            Some(t) if lit && !mat.blends() => {
                let s = t.strength;
                bind(crate::texture::Slot::Occlusion).map(|b| (b, s))
            }
            Some(t) if lit => {
                unusable.insert(format!(
                    "warning: {}: occlusionTexture ({}) is not applied to BLEND materials (it needs a second, additive pass)",
                    mat.label, t.label
                ));
                None
            }
            _ => None,
        };
        let emits = mat.emissive.iter().any(|&e| e > 0.0) && !mat.unlit;
        let emission_unit = (emits && (base_texture.is_some() || emissive_texture.is_some()))
            .then_some(EmissionUnit {
                factor: mat.emissive,
                texture: emissive_texture,
            });
        let mut local = Bounds::empty();
        m.positions.iter().for_each(|p| local.add(Vec3::from(*p)));
        let mut d = Draw {
            name: m.name.clone(),
            model: m.model,
            mode: m.mode,
            positions: m.positions.clone(),
            normals: m.normals.clone(),
            indices: m.indices.clone(),
            material: mat.clone(),
            colors: m.colors.clone(),
            lit,
            unlit_color: mat.base_color,
            mirrored: m.mirrored,
            center: m.model.transform_point3(local.center()),
            texcoords: m.texcoords.clone(),
            base_texture,
            emission_unit,
            occlusion,
        };
        if !lit {
            d.normals = None;
            if !mat.unlit && d.emission_unit.is_none() {
                // Points and lines without normals: base colour (× COLOR_0) + emissive.
                d.unlit_color = add_rgb(d.unlit_color, mat.emissive);
                if let Some(c) = &mut d.colors {
                    c.iter_mut().for_each(|c| *c = add_rgb(*c, mat.emissive));
                }
            }
        } else if m.normals.is_none() {
            let tris = normals::triangles(m.mode, &m.elements());
            if opts.shade == Shade::Flat {
                let (p, n) = normals::flat(&m.positions, &tris);
                d.mode = Mode::Triangles;
                d.positions = p;
                d.normals = Some(n);
                d.indices = None;
                let deindex = |v: &Vec<[f32; 2]>| -> Vec<[f32; 2]> {
                    if v.is_empty() {
                        Vec::new()
                    } else {
                        tris.iter().flatten().map(|&i| v[i as usize]).collect()
                    }
                };
                d.colors = m
                    .colors
                    .as_ref()
                    .map(|c| tris.iter().flatten().map(|&v| c[v as usize]).collect());
                d.texcoords = m.texcoords.iter().map(deindex).collect();
            } else {
                d.normals = Some(normals::averaged(&m.positions, &tris));
            }
        }
        draws.push(d);
    }
    let used = draws
        .iter()
        .map(|d| (d.material.label.as_str(), d.material.textures.as_slice()));
    let mut seen = std::collections::BTreeSet::new();
    let used: Vec<_> = used.filter(|(l, _)| seen.insert(*l)).collect();
    warnings.extend(crate::texture::ignored_warning(
        used,
        opts.shade == Shade::Phong,
    ));
    warnings.extend(unusable);
    Ok(Plan {
        camera: chosen.camera,
        camera_description: chosen.description,
        lights,
        warnings,
        draws,
        center: framing.center(),
        images: scene.images.clone(),
    })
}

fn gl_mode(m: Mode) -> GLenum {
    match m {
        Mode::Points => GL_POINTS,
        Mode::Lines => GL_LINES,
        Mode::LineLoop => GL_LINE_LOOP,
        Mode::LineStrip => GL_LINE_STRIP,
        Mode::Triangles => GL_TRIANGLES,
        Mode::TriangleStrip => GL_TRIANGLE_STRIP,
        Mode::TriangleFan => GL_TRIANGLE_FAN,
    }
}

fn flatten<const N: usize>(v: &[[f32; N]]) -> Vec<f32> {
    v.iter().flatten().copied().collect()
}

fn set_light(ctx: &mut Context, i: usize, l: &GlLight) {
    let id = GL_LIGHT0 + i as GLenum;
    ctx.enable(id);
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
}

/// GL texture objects of one frame, by (image, sampler, emissive factor multiplied in).
type TextureCache = std::collections::HashMap<(Option<usize>, [u32; 4], [u32; 3], u32), GLuint>;

/// Creates (or finds) the texture object for `t` (`None`: a 1×1 white texel) with `factor`
/// multiplied into its colour, and binds it to the active unit. `occlusion = Some(strength)`:
/// the texture holds `1 + strength·(R − 1)` in every colour channel instead (glTF §3.9.3).
fn bind_texture(
    ctx: &mut Context,
    cache: &mut TextureCache,
    images: &[crate::texture::ImageSlot],
    t: Option<&BoundTexture>,
    factor: [f32; 3],
    occlusion: Option<f32>,
) {
    let sampler = t.map(|t| t.sampler).unwrap_or(crate::texture::SamplerGl {
        wrap_s: GL_REPEAT,
        wrap_t: GL_REPEAT,
        mag: GL_NEAREST,
        min: GL_NEAREST,
    });
    let key = (
        t.map(|t| t.image),
        [sampler.wrap_s, sampler.wrap_t, sampler.mag, sampler.min],
        factor.map(f32::to_bits),
        occlusion.map_or(u32::MAX, f32::to_bits),
    );
    if let Some(&name) = cache.get(&key) {
        ctx.bind_texture(GL_TEXTURE_2D, name);
        return;
    }
    let mut name = [0];
    ctx.gen_textures(1, &mut name);
    ctx.bind_texture(GL_TEXTURE_2D, name[0]);
    ctx.tex_parameter_i(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, sampler.wrap_s as GLint);
    ctx.tex_parameter_i(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, sampler.wrap_t as GLint);
    ctx.tex_parameter_i(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, sampler.mag as GLint);
    ctx.tex_parameter_i(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, sampler.min as GLint);
    if sampler.mipmapped() {
        ctx.tex_parameter_i(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE as GLint);
    }
    let white = image::RgbaImage::from_pixel(1, 1, image::Rgba([255; 4]));
    let img = match t.map(|t| &images[t.image]) {
        Some(Ok(i)) => i.as_ref(),
        _ => &white,
    };
    let scaled;
    let img = if let Some(s) = occlusion {
        let mut i = img.clone();
        for p in i.pixels_mut() {
            let o = (1.0 + s * (p.0[0] as f32 / 255.0 - 1.0)).clamp(0.0, 1.0);
            let v = (o * 255.0).round() as u8;
            p.0 = [v, v, v, 255];
        }
        scaled = i;
        &scaled
    } else if factor == [1.0; 3] {
        img
    } else {
        let mut i = img.clone();
        for p in i.pixels_mut() {
            for (c, f) in p.0.iter_mut().zip(factor) {
                *c = (*c as f32 * f).round().clamp(0.0, 255.0) as u8;
            }
        }
        scaled = i;
        &scaled
    };
    // Rows top first: GL's t = 0 is the image's top row, as glTF's v = 0 is (§3.8.1).
    ctx.tex_image_2d(
        GL_TEXTURE_2D,
        0,
        GL_RGBA as GLint,
        img.width() as GLsizei,
        img.height() as GLsizei,
        0,
        GL_RGBA,
        GL_UNSIGNED_BYTE,
        Some(img.as_raw()),
    );
    cache.insert(key, name[0]);
}

/// Sets texture unit `unit` (GL_TEXTURE0 + unit) up for `t`: enabled, bound, its texture
/// matrix and coordinate array; `combine` is the unit's GL_COMBINE setup.
#[allow(clippy::too_many_arguments)]
fn set_unit(
    ctx: &mut Context,
    cache: &mut TextureCache,
    d: &Draw,
    images: &[crate::texture::ImageSlot],
    unit: GLenum,
    t: Option<&BoundTexture>,
    factor: [f32; 3],
    occlusion: Option<f32>,
    combine: &[(GLenum, GLenum)],
) {
    ctx.active_texture(GL_TEXTURE0 + unit);
    ctx.enable(GL_TEXTURE_2D);
    bind_texture(ctx, cache, images, t, factor, occlusion);
    ctx.tex_env_i(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE as GLint);
    for &(p, v) in combine {
        ctx.tex_env_i(GL_TEXTURE_ENV, p, v as GLint);
    }
    ctx.matrix_mode(GL_TEXTURE);
    match t.and_then(|t| t.transform) {
        Some(m) => ctx.load_matrix_f(&m),
        None => ctx.load_identity(),
    }
    ctx.matrix_mode(GL_MODELVIEW);
    ctx.client_active_texture(GL_TEXTURE0 + unit);
    match t {
        Some(t) => {
            ctx.enable_client_state(GL_TEXTURE_COORD_ARRAY);
            ctx.tex_coord_pointer(
                2,
                GL_FLOAT,
                0,
                gl::ArraySource::from_f32(&flatten(&d.texcoords[t.set])),
            );
        }
        None => ctx.disable_client_state(GL_TEXTURE_COORD_ARRAY),
    }
}

fn clear_units(ctx: &mut Context) {
    for unit in [1, 0] {
        ctx.active_texture(GL_TEXTURE0 + unit);
        ctx.disable(GL_TEXTURE_2D);
        ctx.client_active_texture(GL_TEXTURE0 + unit);
        ctx.disable_client_state(GL_TEXTURE_COORD_ARRAY);
    }
}

/// The draw order: opaque and masked draws in scene order, then blended ones from the
/// farthest to the nearest (by the eye-space depth of their centres under `view`).
pub fn draw_order(draws: &[Draw], view: &Mat4) -> Vec<usize> {
    let mut order: Vec<usize> = (0..draws.len())
        .filter(|&i| !draws[i].material.blends())
        .collect();
    let mut blended: Vec<(f32, usize)> = (0..draws.len())
        .filter(|&i| draws[i].material.blends())
        .map(|i| (view.transform_point3(draws[i].center).z, i))
        .collect();
    // Eye space looks down −z: the most negative z is the farthest.
    blended.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    order.extend(blended.into_iter().map(|(_, i)| i));
    order
}

/// Averages each `n`×`n` block of `img` (a box filter; each channel rounded to nearest).
pub fn downsample(img: &image::RgbaImage, n: u32) -> image::RgbaImage {
    if n <= 1 {
        return img.clone();
    }
    let (w, h) = (img.width() / n, img.height() / n);
    let area = n * n;
    image::RgbaImage::from_fn(w, h, |x, y| {
        let mut sum = [0u32; 4];
        for j in 0..n {
            for i in 0..n {
                let p = img.get_pixel(x * n + i, y * n + j).0;
                for k in 0..4 {
                    sum[k] += p[k] as u32;
                }
            }
        }
        image::Rgba(sum.map(|s| ((s + area / 2) / area) as u8))
    })
}

/// Sub-pixel offsets of `--accum`'s frames: the first `n` points of the Halton (2, 3)
/// sequence, centred on the pixel (in pixels, each in (−0.5, 0.5)).
pub fn jitter(n: u32) -> Vec<(f32, f32)> {
    let halton = |mut i: u32, b: u32| {
        let (mut f, mut r) = (1.0f32, 0.0f32);
        while i > 0 {
            f /= b as f32;
            r += f * (i % b) as f32;
            i /= b;
        }
        r
    };
    if n <= 1 {
        return vec![(0.0, 0.0)];
    }
    (1..=n)
        .map(|i| (halton(i, 2) - 0.5, halton(i, 3) - 0.5))
        .collect()
}

/// One frame: projection (shifted by `jitter` pixels of a `w`×`h` buffer), view, lights and
/// every draw.
fn draw_scene(
    ctx: &mut Context,
    plan: &Plan,
    opts: &RenderOptions,
    spin: f32,
    jitter: (f32, f32),
    size: (u32, u32),
) {
    ctx.matrix_mode(GL_PROJECTION);
    ctx.load_identity();
    if jitter != (0.0, 0.0) {
        // The Red Book's accPerspective: move the image by a fraction of a pixel in NDC.
        ctx.translate_f(
            2.0 * jitter.0 / size.0 as f32,
            2.0 * jitter.1 / size.1 as f32,
            0.0,
        );
    }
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
        set_light(ctx, i, li);
    }
    // The turntable turns the whole world (geometry and its lights) under the camera.
    let c = plan.center;
    let turn = Mat4::from_translation(c) * Mat4::from_rotation_y(spin) * Mat4::from_translation(-c);
    let view = plan.camera.view * turn;
    ctx.load_matrix_f(&view.to_cols_array());
    for (i, li) in plan.lights.iter().enumerate().filter(|(_, l)| !l.eye_space) {
        set_light(ctx, i, li);
    }

    ctx.enable_client_state(GL_VERTEX_ARRAY);
    let mut cache = TextureCache::new();
    let color_control = if opts.separate_specular {
        GL_SEPARATE_SPECULAR_COLOR
    } else {
        GL_SINGLE_COLOR
    };
    for i in draw_order(&plan.draws, &view) {
        let d = &plan.draws[i];
        ctx.push_matrix();
        ctx.mult_matrix_f(&d.model.to_cols_array());
        let m = &d.material;
        // doubleSided: no culling, two-sided lighting; otherwise back faces are culled.
        if m.double_sided || opts.two_side {
            ctx.disable(GL_CULL_FACE);
            ctx.light_model_i(GL_LIGHT_MODEL_TWO_SIDE, 1);
        } else {
            ctx.enable(GL_CULL_FACE);
            ctx.light_model_i(GL_LIGHT_MODEL_TWO_SIDE, 0);
        }
        ctx.front_face(if d.mirrored { GL_CW } else { GL_CCW });
        match m.alpha {
            AlphaMode::Mask(cutoff) => {
                ctx.enable(GL_ALPHA_TEST);
                ctx.alpha_func(GL_GEQUAL, cutoff);
            }
            _ => ctx.disable(GL_ALPHA_TEST),
        }
        if m.blends() {
            ctx.enable(GL_BLEND);
            ctx.depth_mask(GL_FALSE);
        } else {
            ctx.disable(GL_BLEND);
            ctx.depth_mask(GL_TRUE);
        }
        let passes: &[Pass] = if d.occlusion.is_some() {
            &[Pass::Direct, Pass::Ambient]
        } else {
            &[Pass::All]
        };
        for &pass in passes {
            let textured =
                d.base_texture.is_some() || d.emission_unit.is_some() || pass == Pass::Ambient;
            if pass == Pass::Ambient {
                ctx.enable(GL_BLEND);
                ctx.blend_func(GL_ONE, GL_ONE);
                ctx.depth_func(GL_EQUAL);
                ctx.depth_mask(GL_FALSE);
                ctx.disable(GL_ALPHA_TEST);
            }
            if let Some(t) = &d.base_texture {
                // Unit 0: colour × texture; alpha × texture alpha unless the material is opaque.
                let alpha: &[(GLenum, GLenum)] = if m.alpha == AlphaMode::Opaque {
                    &[
                        (GL_COMBINE_ALPHA, GL_REPLACE),
                        (GL_SOURCE0_ALPHA, GL_PRIMARY_COLOR),
                    ]
                } else {
                    &[
                        (GL_COMBINE_ALPHA, GL_MODULATE),
                        (GL_SOURCE0_ALPHA, GL_TEXTURE),
                        (GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR),
                    ]
                };
                let rgb = [
                    (GL_COMBINE_RGB, GL_MODULATE),
                    (GL_SOURCE0_RGB, GL_TEXTURE),
                    (GL_SOURCE1_RGB, GL_PRIMARY_COLOR),
                ];
                let combine: Vec<_> = rgb.iter().chain(alpha).copied().collect();
                set_unit(
                    ctx,
                    &mut cache,
                    d,
                    &plan.images,
                    0,
                    Some(t),
                    [1.0; 3],
                    None,
                    &combine,
                );
            }
            if let (Pass::Ambient, Some((t, strength))) = (pass, &d.occlusion) {
                set_unit(
                    ctx,
                    &mut cache,
                    d,
                    &plan.images,
                    1,
                    Some(t),
                    [1.0; 3],
                    Some(*strength),
                    &[
                        (GL_COMBINE_RGB, GL_MODULATE),
                        (GL_SOURCE0_RGB, GL_PREVIOUS),
                        (GL_SOURCE1_RGB, GL_TEXTURE),
                        (GL_COMBINE_ALPHA, GL_REPLACE),
                        (GL_SOURCE0_ALPHA, GL_PREVIOUS),
                    ],
                );
            } else if let Some(e) = &d.emission_unit {
                set_unit(
                    ctx,
                    &mut cache,
                    d,
                    &plan.images,
                    1,
                    e.texture.as_ref(),
                    e.factor,
                    None,
                    &[
                        (GL_COMBINE_RGB, GL_ADD),
                        (GL_SOURCE0_RGB, GL_PREVIOUS),
                        (GL_SOURCE1_RGB, GL_TEXTURE),
                        (GL_COMBINE_ALPHA, GL_REPLACE),
                        (GL_SOURCE0_ALPHA, GL_PREVIOUS),
                    ],
                );
            }
            // The specular term is added after texturing (GL 2.1 §3.9), as glTF's highlights are
            // not tinted by the base colour texture.
            ctx.light_model_i(
                GL_LIGHT_MODEL_COLOR_CONTROL,
                if textured {
                    GL_SEPARATE_SPECULAR_COLOR
                } else {
                    color_control
                } as GLint,
            );
            ctx.vertex_pointer(
                3,
                GL_FLOAT,
                0,
                gl::ArraySource::from_f32(&flatten(&d.positions)),
            );
            match &d.normals {
                Some(nrm) if d.lit => {
                    ctx.enable(GL_LIGHTING);
                    ctx.enable_client_state(GL_NORMAL_ARRAY);
                    ctx.normal_pointer(GL_FLOAT, 0, gl::ArraySource::from_f32(&flatten(nrm)));
                    let mut g = m.gl;
                    if d.emission_unit.is_some() || pass == Pass::Ambient {
                        g.emission = [0.0, 0.0, 0.0, 1.0];
                    }
                    let tracked = match pass {
                        Pass::All => GL_AMBIENT_AND_DIFFUSE,
                        Pass::Direct => {
                            g.ambient = [0.0, 0.0, 0.0, g.ambient[3]];
                            GL_DIFFUSE
                        }
                        Pass::Ambient => {
                            g.diffuse = [0.0, 0.0, 0.0, g.diffuse[3]];
                            g.specular = [0.0, 0.0, 0.0, 1.0];
                            GL_AMBIENT
                        }
                    };
                    ctx.material_fv(GL_FRONT_AND_BACK, GL_AMBIENT, &g.ambient);
                    ctx.material_fv(GL_FRONT_AND_BACK, GL_DIFFUSE, &g.diffuse);
                    ctx.material_fv(GL_FRONT_AND_BACK, GL_SPECULAR, &g.specular);
                    ctx.material_fv(GL_FRONT_AND_BACK, GL_EMISSION, &g.emission);
                    ctx.material_f(GL_FRONT_AND_BACK, GL_SHININESS, g.shininess);
                    if d.colors.is_some() {
                        ctx.color_material(GL_FRONT_AND_BACK, tracked);
                        ctx.enable(GL_COLOR_MATERIAL);
                    }
                }
                _ => {
                    ctx.disable(GL_LIGHTING);
                    ctx.disable_client_state(GL_NORMAL_ARRAY);
                    let u = d.unlit_color;
                    ctx.color_4f(u[0], u[1], u[2], u[3]);
                }
            }
            if let Some(c) = &d.colors {
                ctx.enable_client_state(GL_COLOR_ARRAY);
                ctx.color_pointer(4, GL_FLOAT, 0, gl::ArraySource::from_f32(&flatten(c)));
            }
            match &d.indices {
                Some(idx) => ctx.draw_elements_u32(gl_mode(d.mode), idx),
                None => ctx.draw_arrays(gl_mode(d.mode), 0, d.positions.len() as GLsizei),
            }
            if d.colors.is_some() {
                ctx.disable(GL_COLOR_MATERIAL);
                ctx.disable_client_state(GL_COLOR_ARRAY);
            }
            if textured {
                clear_units(ctx);
            }
            if pass == Pass::Ambient {
                ctx.blend_func(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
                ctx.depth_func(GL_LESS);
            }
        }
        ctx.pop_matrix();
    }
}

/// Renders the plan with the world turned by `spin` radians about the vertical axis through
/// `plan.center`.
pub fn draw(plan: &Plan, opts: &RenderOptions, spin: f32) -> Result<image::RgbaImage> {
    let s = opts.ssaa.max(1);
    let (w, h) = (opts.width * s, opts.height * s);
    let mut ctx = Context::new(w as usize, h as usize);
    let bg = opts.background;
    ctx.clear_color(bg[0], bg[1], bg[2], bg[3]);
    ctx.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ctx.enable(GL_DEPTH_TEST);
    ctx.enable(GL_NORMALIZE);
    ctx.cull_face(GL_BACK);
    ctx.blend_func(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    // Points and lines keep their width in output pixels.
    ctx.point_size(s as f32);
    ctx.line_width(s as f32);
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
    ctx.light_model_i(GL_LIGHT_MODEL_LOCAL_VIEWER, opts.local_viewer as GLint);

    let frames = jitter(opts.accum.max(1));
    if frames.len() > 1 {
        ctx.set_accum_bits(16);
        ctx.clear_accum(0.0, 0.0, 0.0, 0.0);
        ctx.clear(GL_ACCUM_BUFFER_BIT);
    }
    for (k, &j) in frames.iter().enumerate() {
        if k > 0 {
            // Blended draws leave depth writes off, and glClear honours the depth mask.
            ctx.depth_mask(GL_TRUE);
            ctx.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        }
        draw_scene(&mut ctx, plan, opts, spin, j, (w, h));
        if frames.len() > 1 {
            ctx.accum(GL_ACCUM, 1.0 / frames.len() as f32);
        }
    }
    if frames.len() > 1 {
        ctx.accum(GL_RETURN, 1.0);
    }
    let e = ctx.get_error();
    if e != GL_NO_ERROR {
        return Err(err!(
            "GL error 0x{e:04X} while rendering (a fixedgl bug; please report it)"
        ));
    }
    let mut img = downsample(&ctx.to_image(), s);
    if bg[3] >= 1.0 {
        // An opaque background stays opaque under blending (GL's alpha would be as² + ad(1−as)).
        img.pixels_mut().for_each(|p| p.0[3] = 255);
    }
    Ok(img)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::light::parse_light_spec;
    use crate::material::Material;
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
                material: Material::none(),
                colors: None,
                mirrored: false,
                texcoords: Vec::new(),
            }],
            cameras: vec![],
            lights: vec![],
            bounds,
            images: vec![],
        }
    }

    #[test]
    fn no_lights_gives_the_gl_headlight() {
        let s = quad_scene(true);
        let p = prepare(&s, &RenderOptions::default(), &s.bounds).unwrap();
        assert_eq!(p.lights, vec![GlLight::gl_default_light0()]);
        let opts = RenderOptions {
            lights: vec![parse_light_spec("1,1,1", 0).unwrap()],
            ..Default::default()
        };
        let p = prepare(&s, &opts, &s.bounds).unwrap();
        assert_eq!(p.lights.len(), 1);
        assert_eq!(p.lights[0].position, [1.0, 1.0, 1.0, 1.0]);
    }

    #[test]
    fn normals_follow_the_shade_mode() {
        let flat = RenderOptions {
            shade: Shade::Flat,
            ..Default::default()
        };
        let s = quad_scene(false);
        let p = prepare(&s, &flat, &s.bounds).unwrap();
        assert_eq!(
            (p.draws[0].mode, p.draws[0].positions.len()),
            (Mode::Triangles, 6)
        );
        let n = p.draws[0].normals.as_ref().unwrap();
        assert!(n.iter().all(|n| *n == [0.0, 0.0, 1.0]));
        let p = prepare(&s, &RenderOptions::default(), &s.bounds).unwrap();
        assert_eq!(
            (p.draws[0].mode, p.draws[0].positions.len()),
            (Mode::TriangleFan, 4)
        );
        let n = p.draws[0].normals.as_ref().unwrap();
        assert!(n.iter().all(|n| *n == [0.0, 0.0, 1.0]));
    }

    #[test]
    fn blended_draws_go_last_far_to_near() {
        let mut s = quad_scene(true);
        let m = s.meshes[0].clone();
        let mut blend = Material::none();
        blend.alpha = AlphaMode::Blend;
        s.meshes.clear();
        for (z, b) in [
            (-1.0, true),
            (0.0, false),
            (-5.0, true),
            (-3.0, true),
            (1.0, false),
        ] {
            let mut q = m.clone();
            q.model = Mat4::from_translation(Vec3::new(0.0, 0.0, z));
            if b {
                q.material = blend.clone();
            }
            s.meshes.push(q);
        }
        let p = prepare(&s, &RenderOptions::default(), &s.bounds).unwrap();
        // Looking down −z from z = 10: opaque 1, 4 in order, then z = −5, −3, −1.
        let view = Mat4::look_at_rh(Vec3::new(0.0, 0.0, 10.0), Vec3::ZERO, Vec3::Y);
        assert_eq!(draw_order(&p.draws, &view), vec![1, 4, 2, 3, 0]);
    }

    #[test]
    fn box_filter_averages_blocks() {
        let img = image::RgbaImage::from_fn(4, 2, |x, _| {
            image::Rgba(if x % 2 == 0 {
                [255, 0, 10, 255]
            } else {
                [0, 0, 11, 255]
            })
        });
        let d = downsample(&img, 2);
        assert_eq!(d.dimensions(), (2, 1));
        // (255·2 + 0·2)/4 = 127.5 → 128; (10·2 + 11·2)/4 = 10.5 → 11.
        assert_eq!(d.get_pixel(0, 0).0, [128, 0, 11, 255]);
    }
}
