//! glTF materials → GL materials (OpenGL 2.1 §2.14.1, glMaterial, table 2.11) and the
//! per-draw state glTF asks for: `doubleSided` (§3.9.5: culling and two-sided lighting),
//! `alphaMode` (§3.9.4: alpha test or blending), `KHR_materials_unlit` (lighting off) and
//! `KHR_materials_emissive_strength`. The formulas are in `docs/gltf-mapping.md` §Materials.

use crate::texture::{self, TextureRef};

/// One face's GL material, as glMaterialfv takes it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlMaterial {
    /// GL_AMBIENT.
    pub ambient: [f32; 4],
    /// GL_DIFFUSE (its alpha is the lit colour's alpha).
    pub diffuse: [f32; 4],
    /// GL_SPECULAR.
    pub specular: [f32; 4],
    /// GL_EMISSION.
    pub emission: [f32; 4],
    /// GL_SHININESS, in [0, 128].
    pub shininess: f32,
}

impl Default for GlMaterial {
    /// GL's initial material (spec table 6.11).
    fn default() -> Self {
        GlMaterial {
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
        }
    }
}

/// glTF `alphaMode`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AlphaMode {
    /// Alpha ignored (drawn as 1).
    Opaque,
    /// Kept where alpha ≥ the cutoff (glAlphaFunc(GL_GEQUAL, cutoff)).
    Mask(f32),
    /// glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), drawn after the opaque primitives,
    /// back to front, without depth writes.
    Blend,
}

/// A glTF material as fixedgl draws it.
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    /// "material 2 'Glass'", or "no material" for GL's default.
    pub label: String,
    pub gl: GlMaterial,
    /// `baseColorFactor` (the colour of unlit primitives and of unlit points and lines).
    pub base_color: [f32; 4],
    /// `emissiveFactor · emissiveStrength`.
    pub emissive: [f32; 3],
    pub alpha: AlphaMode,
    /// Drawn without culling and with two-sided lighting.
    pub double_sided: bool,
    /// KHR_materials_unlit: lighting off, the base colour as is.
    pub unlit: bool,
    pub textures: Vec<TextureRef>,
}

impl Material {
    /// What a primitive without a material gets: GL's initial material, single-sided and
    /// opaque as glTF's default material is.
    pub fn none() -> Material {
        let gl = GlMaterial::default();
        Material {
            label: "no material".into(),
            gl,
            base_color: gl.diffuse,
            emissive: [0.0; 3],
            alpha: AlphaMode::Opaque,
            double_sided: false,
            unlit: false,
            textures: Vec::new(),
        }
    }

    /// Drawn in the second, sorted pass.
    pub fn blends(&self) -> bool {
        self.alpha == AlphaMode::Blend
    }
}

/// GL's largest exponent.
pub const MAX_SHININESS: f32 = 128.0;

/// Blinn-Phong exponent for a glTF roughness r ∈ [0, 1]: `2/α² − 2` (the exponent whose lobe
/// matches a GGX/Beckmann lobe of width α) with `α = α₀ + (1 − α₀)·r²`, where
/// `α₀ = sqrt(2/130)` is the width GL's largest exponent, 128, stands for. r = 0 → 128, r = 1 → 0,
/// strictly decreasing in between, so every roughness keeps its own highlight.
pub fn shininess_from_roughness(roughness: f32) -> f32 {
    let r = if roughness.is_nan() {
        1.0
    } else {
        roughness.clamp(0.0, 1.0)
    };
    let a0 = (2.0f32 / (MAX_SHININESS + 2.0)).sqrt();
    let a = a0 + (1.0 - a0) * r * r;
    (2.0 / (a * a) - 2.0).clamp(0.0, MAX_SHININESS)
}

/// Maps glTF's metallic-roughness factors to a GL material:
/// ambient = diffuse = baseColor; emission = emissive;
/// specular = (1 − roughness) · lerp((1,1,1), baseColor.rgb, metallic);
/// shininess = [`shininess_from_roughness`].
pub fn from_pbr(base: [f32; 4], metallic: f32, roughness: f32, emissive: [f32; 3]) -> GlMaterial {
    let m = metallic.clamp(0.0, 1.0);
    let gloss = 1.0 - roughness.clamp(0.0, 1.0);
    let spec = |c: f32| gloss * ((1.0 - m) + m * c);
    GlMaterial {
        ambient: base,
        diffuse: base,
        specular: [spec(base[0]), spec(base[1]), spec(base[2]), 1.0],
        emission: [emissive[0], emissive[1], emissive[2], 1.0],
        shininess: shininess_from_roughness(roughness),
    }
}

fn finite_or(v: f32, d: f32) -> f32 {
    if v.is_finite() {
        v
    } else {
        d
    }
}

/// The fixedgl material of a glTF material (`None` or the default material: [`Material::none`]).
pub fn from_gltf(m: Option<gltf::Material>, doc: &gltf::json::Root) -> Material {
    let Some(m) = m.filter(|m| m.index().is_some()) else {
        return Material::none();
    };
    let pbr = m.pbr_metallic_roughness();
    let mut base = pbr.base_color_factor().map(|c| finite_or(c, 1.0));
    let alpha = match m.alpha_mode() {
        gltf::material::AlphaMode::Opaque => AlphaMode::Opaque,
        gltf::material::AlphaMode::Mask => {
            AlphaMode::Mask(finite_or(m.alpha_cutoff().unwrap_or(0.5), 0.5))
        }
        gltf::material::AlphaMode::Blend => AlphaMode::Blend,
    };
    if alpha == AlphaMode::Opaque {
        base[3] = 1.0;
    }
    let strength = finite_or(m.emissive_strength().unwrap_or(1.0), 1.0).max(0.0);
    let emissive = m.emissive_factor().map(|c| finite_or(c, 0.0) * strength);
    let gl = from_pbr(
        base,
        finite_or(pbr.metallic_factor(), 1.0),
        finite_or(pbr.roughness_factor(), 1.0),
        emissive,
    );
    let label = match (m.index(), m.name()) {
        (Some(i), Some(n)) => format!("material {i} '{n}'"),
        (Some(i), None) => format!("material {i}"),
        _ => "material".into(),
    };
    Material {
        label,
        gl,
        base_color: base,
        emissive,
        alpha,
        double_sided: m.double_sided(),
        unlit: m.unlit(),
        textures: texture::collect(&m, doc),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roughness_to_shininess_is_monotonic_and_distinct() {
        assert_eq!(shininess_from_roughness(0.0), 128.0);
        assert_eq!(shininess_from_roughness(1.0), 0.0);
        // r = 0.5: α = α₀ + (1 − α₀)/4.
        let a0 = (2.0f32 / 130.0).sqrt();
        let a = a0 + (1.0 - a0) * 0.25;
        assert!((shininess_from_roughness(0.5) - (2.0 / (a * a) - 2.0)).abs() < 1e-4);
        // Every step of 0.001 lowers the exponent (by at least 1e-4 past r = 0.01).
        let mut prev = shininess_from_roughness(0.0);
        for i in 1..=1000 {
            let s = shininess_from_roughness(i as f32 / 1000.0);
            assert!(s < prev, "r = {}: {s} !< {prev}", i as f32 / 1000.0);
            if i >= 10 {
                assert!(prev - s > 1e-4, "r = {}", i as f32 / 1000.0);
            }
            prev = s;
        }
        // The old mapping's flat stretch (everything below 0.35 was 128) is gone.
        assert!(shininess_from_roughness(0.3) < 60.0 && shininess_from_roughness(0.1) < 120.0);
        assert_eq!(shininess_from_roughness(f32::NAN), 0.0);
    }

    #[test]
    fn pbr_mapping() {
        let m = from_pbr([0.5, 0.25, 1.0, 0.5], 1.0, 0.5, [0.1, 0.2, 0.3]);
        assert_eq!(m.diffuse, [0.5, 0.25, 1.0, 0.5]);
        assert_eq!(m.ambient, [0.5, 0.25, 1.0, 0.5]);
        assert_eq!(m.emission, [0.1, 0.2, 0.3, 1.0]);
        // metallic: specular tinted by the base colour, times (1 − roughness).
        assert_eq!(m.specular, [0.25, 0.125, 0.5, 1.0]);
        // dielectric: white specular.
        let d = from_pbr([0.5, 0.25, 1.0, 1.0], 0.0, 0.0, [0.0; 3]);
        assert_eq!(d.specular, [1.0, 1.0, 1.0, 1.0]);
        assert_eq!(d.shininess, 128.0);
    }
}
