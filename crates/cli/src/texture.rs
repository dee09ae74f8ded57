//! The texture slots of glTF materials (glTF 2.0 §3.8 textures, images and samplers, §3.9
//! materials) and their images. fixedgl applies baseColorTexture (texture unit 0, modulating
//! the lit colour), emissiveTexture (unit 1, added) and occlusionTexture (a second pass of the
//! ambient terms times it); the other slots are named in one
//! warning. A texture that cannot be used (an image that does not decode, a missing
//! TEXCOORD_n) is named in a warning and its slot is drawn with the material's factors.
//! The GL calls are in render.rs; the mapping is documented in docs/gltf-mapping.md §Textures.

use crate::load::{self, UriPolicy};
use gl::*;
use std::path::Path;
use std::sync::Arc;

/// Which material input a texture feeds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Slot {
    BaseColor,
    Emissive,
    Normal,
    Occlusion,
    MetallicRoughness,
}

impl Slot {
    /// The glTF property name.
    pub fn name(self) -> &'static str {
        match self {
            Slot::BaseColor => "baseColorTexture",
            Slot::Emissive => "emissiveTexture",
            Slot::Normal => "normalTexture",
            Slot::Occlusion => "occlusionTexture",
            Slot::MetallicRoughness => "metallicRoughnessTexture",
        }
    }
}

/// Slots the renderer applies.
pub const APPLIED: &[Slot] = &[Slot::BaseColor, Slot::Emissive, Slot::Occlusion];

/// A glTF sampler as GL texture parameters (§3.8.4: the enums are GL's own).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct SamplerGl {
    pub wrap_s: GLenum,
    pub wrap_t: GLenum,
    /// GL_TEXTURE_MAG_FILTER (glTF's default, undefined: GL_LINEAR).
    pub mag: GLenum,
    /// GL_TEXTURE_MIN_FILTER (glTF's default, undefined: GL_LINEAR_MIPMAP_LINEAR).
    pub min: GLenum,
}

impl Default for SamplerGl {
    fn default() -> Self {
        SamplerGl {
            wrap_s: GL_REPEAT,
            wrap_t: GL_REPEAT,
            mag: GL_LINEAR,
            min: GL_LINEAR_MIPMAP_LINEAR,
        }
    }
}

impl SamplerGl {
    /// The minification filter reads mipmaps (GL_GENERATE_MIPMAP is set for them).
    pub fn mipmapped(&self) -> bool {
        !matches!(self.min, GL_NEAREST | GL_LINEAR)
    }

    fn from_gltf(s: &gltf::texture::Sampler) -> SamplerGl {
        use gltf::texture::{MagFilter, MinFilter, WrappingMode};
        let wrap = |w| match w {
            WrappingMode::ClampToEdge => GL_CLAMP_TO_EDGE,
            WrappingMode::MirroredRepeat => GL_MIRRORED_REPEAT,
            WrappingMode::Repeat => GL_REPEAT,
        };
        let d = SamplerGl::default();
        SamplerGl {
            wrap_s: wrap(s.wrap_s()),
            wrap_t: wrap(s.wrap_t()),
            mag: match s.mag_filter() {
                Some(MagFilter::Nearest) => GL_NEAREST,
                Some(MagFilter::Linear) => GL_LINEAR,
                None => d.mag,
            },
            min: match s.min_filter() {
                Some(MinFilter::Nearest) => GL_NEAREST,
                Some(MinFilter::Linear) => GL_LINEAR,
                Some(MinFilter::NearestMipmapNearest) => GL_NEAREST_MIPMAP_NEAREST,
                Some(MinFilter::LinearMipmapNearest) => GL_LINEAR_MIPMAP_NEAREST,
                Some(MinFilter::NearestMipmapLinear) => GL_NEAREST_MIPMAP_LINEAR,
                Some(MinFilter::LinearMipmapLinear) => GL_LINEAR_MIPMAP_LINEAR,
                None => d.min,
            },
        }
    }
}

/// KHR_texture_transform's `translation · rotation · scale` on (u, v) as a GL texture matrix
/// (column-major 4×4). The rotation is `u' = cos·u + sin·v, v' = −sin·u + cos·v`, the reading
/// of the extension's GLSL under which its worked example holds (see the test).
pub fn transform_matrix(offset: [f32; 2], rotation: f32, scale: [f32; 2]) -> [f32; 16] {
    let (s, c) = rotation.sin_cos();
    let [sx, sy] = scale;
    // Rows of the 3×3: [c·sx, s·sy, ox], [−s·sx, c·sy, oy], [0, 0, 1].
    [
        c * sx,
        -s * sx,
        0.0,
        0.0,
        s * sy,
        c * sy,
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
        0.0,
        offset[0],
        offset[1],
        0.0,
        1.0,
    ]
}

/// One texture a material uses.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureRef {
    pub slot: Slot,
    /// glTF texture index.
    pub texture: usize,
    /// glTF image index (`None`: the texture has no source fixedgl can read).
    pub image: Option<usize>,
    /// The TEXCOORD_n set it reads (KHR_texture_transform's `texCoord` when given).
    pub tex_coord: u32,
    /// "texture 0 → image 0 'Duck.png'" for messages.
    pub label: String,
    pub sampler: SamplerGl,
    /// KHR_texture_transform as a texture matrix.
    pub transform: Option<[f32; 16]>,
    /// occlusionTexture's `strength` (1 for the other slots).
    pub strength: f32,
}

fn texture_label(t: &gltf::Texture, doc: &gltf::json::Root) -> (Option<usize>, String) {
    let img = t.source();
    let j = &doc.images[img.index()];
    if j.uri.is_none() && (j.buffer_view.is_none() || j.mime_type.is_none()) {
        // `Image::source` would unwrap the missing URI or MIME type.
        return (
            None,
            format!("texture {} → image {} (no source)", t.index(), img.index()),
        );
    }
    let what = match img.source() {
        gltf::image::Source::Uri { uri, .. } if !uri.starts_with("data:") => {
            format!(" '{uri}'")
        }
        gltf::image::Source::Uri { .. } => " (data URI)".to_string(),
        gltf::image::Source::View { .. } => " (buffer view)".to_string(),
    };
    let name = img.name().map(|n| format!(" \"{n}\"")).unwrap_or_default();
    (
        Some(img.index()),
        format!("texture {} → image {}{name}{what}", t.index(), img.index()),
    )
}

/// The textures of a material, in slot order.
pub fn collect(m: &gltf::Material, doc: &gltf::json::Root) -> Vec<TextureRef> {
    let mut v = Vec::new();
    let mut push = |slot, t: gltf::Texture, tex_coord, transform: Option<_>, strength: f32| {
        let (image, label) = texture_label(&t, doc);
        let (tex_coord, transform) = match transform {
            Some((tc, m)) => (Option::unwrap_or(tc, tex_coord), Some(m)),
            None => (tex_coord, None),
        };
        v.push(TextureRef {
            slot,
            texture: t.index(),
            image,
            tex_coord,
            label,
            sampler: SamplerGl::from_gltf(&t.sampler()),
            transform,
            strength: if strength.is_finite() {
                strength.clamp(0.0, 1.0)
            } else {
                1.0
            },
        });
    };
    let tt = |i: &gltf::texture::Info| {
        i.texture_transform().map(|t| {
            (
                t.tex_coord(),
                transform_matrix(t.offset(), t.rotation(), t.scale()),
            )
        })
    };
    let pbr = m.pbr_metallic_roughness();
    if let Some(i) = pbr.base_color_texture() {
        push(Slot::BaseColor, i.texture(), i.tex_coord(), tt(&i), 1.0);
    }
    if let Some(i) = m.emissive_texture() {
        push(Slot::Emissive, i.texture(), i.tex_coord(), tt(&i), 1.0);
    }
    if let Some(i) = m.normal_texture() {
        push(Slot::Normal, i.texture(), i.tex_coord(), None, 1.0);
    }
    if let Some(i) = m.occlusion_texture() {
        push(
            Slot::Occlusion,
            i.texture(),
            i.tex_coord(),
            None,
            i.strength(),
        );
    }
    if let Some(i) = pbr.metallic_roughness_texture() {
        push(
            Slot::MetallicRoughness,
            i.texture(),
            i.tex_coord(),
            None,
            1.0,
        );
    }
    v
}

/// A decoded image (RGBA8, top row first, as glTF's UV origin is the image's top-left), or why
/// it cannot be used.
pub type ImageSlot = std::result::Result<Arc<image::RgbaImage>, String>;

/// The largest side GL takes (GL_MAX_TEXTURE_SIZE); larger images are scaled down to it.
pub const MAX_SIZE: u32 = 16384;

fn decode(bytes: &[u8], mime: Option<&str>) -> std::result::Result<image::RgbaImage, String> {
    let format = match mime {
        Some("image/png") => Some(image::ImageFormat::Png),
        Some("image/jpeg") => Some(image::ImageFormat::Jpeg),
        _ => None,
    };
    let format = match format.or_else(|| image::guess_format(bytes).ok()) {
        Some(f @ (image::ImageFormat::Png | image::ImageFormat::Jpeg)) => f,
        Some(f) => {
            return Err(format!(
                "{f:?} images are not supported (PNG and JPEG are){}",
                mime.map(|m| format!("; MIME type {m}")).unwrap_or_default()
            ))
        }
        None => {
            return Err(format!(
                "not a PNG or JPEG image{}",
                mime.map(|m| format!(" (MIME type {m})"))
                    .unwrap_or_default()
            ))
        }
    };
    let img = image::load_from_memory_with_format(bytes, format)
        .map_err(|e| format!("cannot decode it: {e}"))?;
    let img = if img.width() > MAX_SIZE || img.height() > MAX_SIZE {
        img.resize(MAX_SIZE, MAX_SIZE, image::imageops::FilterType::Triangle)
    } else {
        img
    };
    Ok(img.to_rgba8())
}

/// Reads and decodes every image an applied slot of `materials` uses (index = glTF image;
/// images nothing applies stay `Err("not read")`).
pub fn read_images(
    doc: &gltf::Document,
    buffers: &[Vec<u8>],
    base: &Path,
    policy: UriPolicy,
    materials: &[crate::material::Material],
) -> Vec<ImageSlot> {
    let mut out: Vec<ImageSlot> = vec![Err("not read".into()); doc.images().len()];
    let wanted: std::collections::BTreeSet<usize> = materials
        .iter()
        .flat_map(|m| &m.textures)
        .filter(|t| APPLIED.contains(&t.slot))
        .filter_map(|t| t.image)
        .collect();
    for i in wanted {
        let Some(img) = doc.images().nth(i) else {
            continue;
        };
        let what = format!("image {i}");
        out[i] = (|| -> std::result::Result<image::RgbaImage, String> {
            let (bytes, mime): (Vec<u8>, Option<&str>) = match img.source() {
                gltf::image::Source::Uri { uri, mime_type } => (
                    load::read_uri(uri, base, policy, &what).map_err(|e| e.to_string())?,
                    mime_type,
                ),
                gltf::image::Source::View { view, mime_type } => {
                    let b = buffers
                        .get(view.buffer().index())
                        .ok_or("its buffer is missing")?;
                    let (o, n) = (view.offset(), view.length());
                    let s = o
                        .checked_add(n)
                        .and_then(|e| b.get(o..e))
                        .ok_or_else(|| {
                            format!(
                                "buffer view {} (offset {o}, length {n}) is outside its buffer ({} bytes)",
                                view.index(),
                                b.len()
                            )
                        })?;
                    (s.to_vec(), Some(mime_type))
                }
            };
            decode(&bytes, mime)
        })()
        .map(Arc::new);
    }
    out
}

/// The first texture of `slot` in `refs`.
pub fn find(refs: &[TextureRef], slot: Slot) -> Option<&TextureRef> {
    refs.iter().find(|r| r.slot == slot)
}

/// One warning naming every texture of `materials` (label, textures) that is not applied,
/// or `None`. `phong`: normal maps are said to be unsupported under --shade phong too.
pub fn ignored_warning<'a>(
    materials: impl IntoIterator<Item = (&'a str, &'a [TextureRef])>,
    phong: bool,
) -> Option<String> {
    let mut items = Vec::new();
    let mut normal_maps = false;
    for (label, refs) in materials {
        let ignored: Vec<String> = refs
            .iter()
            .filter(|r| !APPLIED.contains(&r.slot))
            .map(|r| {
                normal_maps |= r.slot == Slot::Normal;
                format!("{} ({})", r.slot.name(), r.label)
            })
            .collect();
        if !ignored.is_empty() {
            items.push(format!("{label}: {}", ignored.join(", ")));
        }
    }
    if items.is_empty() {
        return None;
    }
    let n = items.len();
    let shown = if n > 4 {
        format!("{}; and {} more materials", items[..4].join("; "), n - 4)
    } else {
        items.join("; ")
    };
    Some(format!(
        "warning: fixedgl applies baseColorTexture, emissiveTexture and occlusionTexture only; not applied: {shown}{}",
        if phong && normal_maps {
            " (normal maps are not implemented under --shade phong either)"
        } else {
            ""
        }
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn texture_transform_follows_the_extensions_example() {
        // KHR_texture_transform's first example: offset (0, 1), rotation π/2, scale 0.5 "utilizes
        // only the lower left quadrant of the source image, rotated clockwise 90°": the UV
        // square's corners land on the corners of u ∈ [0, 0.5], v ∈ [0.5, 1] (v down).
        let m = transform_matrix([0.0, 1.0], std::f32::consts::FRAC_PI_2, [0.5, 0.5]);
        let m = glam::Mat4::from_cols_array(&m);
        let at = |u: f32, v: f32| {
            let p = m * glam::Vec4::new(u, v, 0.0, 1.0);
            [(p.x * 1e4).round() / 1e4, (p.y * 1e4).round() / 1e4]
        };
        assert_eq!(at(0.0, 0.0), [0.0, 1.0]);
        assert_eq!(at(1.0, 0.0), [0.0, 0.5]);
        assert_eq!(at(0.0, 1.0), [0.5, 1.0]);
        assert_eq!(at(1.0, 1.0), [0.5, 0.5]);
    }

    #[test]
    fn unsupported_images_are_named() {
        let gif = b"GIF89a\x01\x00\x01\x00\x00\x00\x00;";
        let e = decode(gif, Some("image/gif")).unwrap_err();
        assert!(e.contains("Gif images are not supported"), "{e}");
        let e = decode(b"hello", None).unwrap_err();
        assert!(e.contains("not a PNG or JPEG"), "{e}");
        let e = decode(b"\x89PNG\r\n\x1a\nbroken", Some("image/png")).unwrap_err();
        assert!(e.contains("cannot decode it"), "{e}");
    }
}
