//! glTF metallic-roughness materials → GL materials (OpenGL 2.1 §2.14.1, glMaterial, table 2.11).
//! The formulas are in `docs/gltf-mapping.md` §Materials.

/// One face's GL material, as glMaterialfv takes it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlMaterial {
    /// GL_AMBIENT.
    pub ambient: [f32; 4],
    /// GL_DIFFUSE (its alpha is the vertex alpha).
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

/// Blinn-Phong exponent for a glTF roughness: with α = roughness², `2/α² − 2`, clamped to
/// GL's [0, 128].
pub fn shininess_from_roughness(roughness: f32) -> f32 {
    let r = roughness.clamp(0.0, 1.0);
    let a = r * r;
    if a <= 0.0 {
        return 128.0;
    }
    (2.0 / (a * a) - 2.0).clamp(0.0, 128.0)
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
        ambient: [base[0], base[1], base[2], base[3]],
        diffuse: base,
        specular: [spec(base[0]), spec(base[1]), spec(base[2]), 1.0],
        emission: [emissive[0], emissive[1], emissive[2], 1.0],
        shininess: shininess_from_roughness(roughness),
    }
}

/// The GL material of a glTF material (`None`: the primitive has none → GL's default).
pub fn from_gltf(m: Option<gltf::Material>) -> GlMaterial {
    match m {
        None => GlMaterial::default(),
        Some(m) if m.index().is_none() => GlMaterial::default(),
        Some(m) => {
            let pbr = m.pbr_metallic_roughness();
            from_pbr(
                pbr.base_color_factor(),
                pbr.metallic_factor(),
                pbr.roughness_factor(),
                m.emissive_factor(),
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roughness_to_shininess() {
        assert_eq!(shininess_from_roughness(0.0), 128.0);
        assert_eq!(shininess_from_roughness(1.0), 0.0);
        // α = 0.25 → 2/0.0625 − 2 = 30.
        assert!((shininess_from_roughness(0.5) - 30.0).abs() < 1e-4);
        // α small enough → clamped.
        assert_eq!(shininess_from_roughness(0.2), 128.0);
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
