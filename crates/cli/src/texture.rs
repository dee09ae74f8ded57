//! The texture slots of glTF materials (glTF 2.0 §3.9, §3.8). fixedgl's GL crate does not
//! texture yet, so no slot is applied: [`APPLIED`] is empty and every texture a drawn material
//! uses is named in one warning ([`ignored_warning`]). When texturing lands, render.rs binds
//! the slots listed in [`APPLIED`] (base colour: GL_MODULATE over the lit colour; emissive:
//! a second pass or unit), reading the primitive's `TEXCOORD_n` given by [`TextureRef::tex_coord`].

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

/// Slots the renderer applies (none until the gl crate textures).
pub const APPLIED: &[Slot] = &[];

/// One texture a material uses.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureRef {
    pub slot: Slot,
    /// glTF texture index.
    pub texture: usize,
    /// glTF image index (`None`: the texture has no source fixedgl can read).
    pub image: Option<usize>,
    /// The TEXCOORD_n set it reads.
    pub tex_coord: u32,
    /// "texture 0 → image 0 'Duck.png'" for messages.
    pub label: String,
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
    let mut push = |slot, t: gltf::Texture, tex_coord| {
        let (image, label) = texture_label(&t, doc);
        v.push(TextureRef {
            slot,
            texture: t.index(),
            image,
            tex_coord,
            label,
        });
    };
    let pbr = m.pbr_metallic_roughness();
    if let Some(i) = pbr.base_color_texture() {
        push(Slot::BaseColor, i.texture(), i.tex_coord());
    }
    if let Some(i) = m.emissive_texture() {
        push(Slot::Emissive, i.texture(), i.tex_coord());
    }
    if let Some(i) = m.normal_texture() {
        push(Slot::Normal, i.texture(), i.tex_coord());
    }
    if let Some(i) = m.occlusion_texture() {
        push(Slot::Occlusion, i.texture(), i.tex_coord());
    }
    if let Some(i) = pbr.metallic_roughness_texture() {
        push(Slot::MetallicRoughness, i.texture(), i.tex_coord());
    }
    v
}

/// One warning naming every texture of `materials` (label, textures) that is not applied,
/// or `None`. `phong`: the normal maps are mentioned as needing texturing too.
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
        "warning: textures are not applied yet (fixedgl's GL crate does not texture), so these render untextured: {shown}{}",
        if phong && normal_maps {
            " (normal maps under --shade phong need texturing too)"
        } else {
            ""
        }
    ))
}
