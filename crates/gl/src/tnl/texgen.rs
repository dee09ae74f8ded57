//! Texture-coordinate generation and the texture matrix (GL 2.1 §2.11.4, §2.12) as Mesa
//! 22.3.6's generated vertex program computes them (ffvertex_prog.c `build_texture_transform`,
//! `build_sphere_texgen`, `build_reflect_texgen`, `get_transformed_normal` after prog_to_nir
//! and nir_opt_algebraic), one IEEE f32 operation at a time: a port of
//! /work/probes/texenv-fog/ref_texgen.c (FINDINGS §4, val_texgen: 96000/96000 vertices
//! bit-exact). Pure functions; the vertex stage calls [`texgen_vertex`] per vertex and unit.
//!
//! * dp3(a, b) = (a.z·b.z + a.y·b.y) + a.x·b.x; dp4 adds the w term first.
//! * rsq(x) = 1 / sqrtf(|x|).
//! * Matrix transforms in the MAD form ((x·c0 + y·c1) + z·c2) + w·c3 over the columns.

use crate::matrix::GlMatrix;

/// How a coordinate is generated (GL_TEXTURE_GEN_MODE, or none when not enabled).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GenMode {
    None,
    ObjectLinear,
    EyeLinear,
    SphereMap,
    ReflectionMap,
    NormalMap,
}

impl GenMode {
    /// The mode of a GL_TEXTURE_GEN_MODE enum for an enabled coordinate.
    pub fn from_gl(mode: u32) -> GenMode {
        use crate::enums::*;
        match mode {
            GL_OBJECT_LINEAR => GenMode::ObjectLinear,
            GL_EYE_LINEAR => GenMode::EyeLinear,
            GL_SPHERE_MAP => GenMode::SphereMap,
            GL_REFLECTION_MAP => GenMode::ReflectionMap,
            GL_NORMAL_MAP => GenMode::NormalMap,
            _ => GenMode::None,
        }
    }

    /// Whether the mode needs eye coordinates (TEXGEN_NEED_EYE_COORD).
    pub fn needs_eye(self) -> bool {
        matches!(
            self,
            GenMode::EyeLinear | GenMode::SphereMap | GenMode::ReflectionMap | GenMode::NormalMap
        )
    }
}

/// One unit's coordinate generation and texture matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGenUnit {
    /// s, t, r, q.
    pub mode: [GenMode; 4],
    pub object_plane: [[f32; 4]; 4],
    /// As stored (the given plane times the inverse modelview of the glTexGen call).
    pub eye_plane: [[f32; 4]; 4],
    /// The texture matrix (column-major) when its Mesa type is not the identity type.
    pub matrix: Option<[f32; 16]>,
}

impl TexGenUnit {
    /// Whether any coordinate is generated.
    pub fn generates(&self) -> bool {
        self.mode.iter().any(|&m| m != GenMode::None)
    }

    /// Whether the unit needs the eye position and the transformed normal.
    pub fn needs_eye(&self) -> bool {
        self.mode.iter().any(|m| m.needs_eye())
    }
}

/// What the normal transform depends on (ffvertex_prog.c `get_transformed_normal`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalState {
    /// Mesa's inverse modelview (column-major, `crate::matrix`).
    pub mv_inverse: [f32; 16],
    /// ctx->_ModelViewInvScale ([`normal_scale`]).
    pub normal_scale: f32,
    /// ctx->_NeedEyeCoords.
    pub need_eye_coords: bool,
    pub normalize: bool,
    pub rescale: bool,
}

#[inline]
fn dp3(a: [f32; 3], b: [f32; 3]) -> f32 {
    (a[2] * b[2] + a[1] * b[1]) + a[0] * b[0]
}

#[inline]
fn dp4(a: [f32; 4], b: [f32; 4]) -> f32 {
    ((a[3] * b[3] + a[2] * b[2]) + a[1] * b[1]) + a[0] * b[0]
}

#[inline]
fn rsq(x: f32) -> f32 {
    1.0 / x.abs().sqrt()
}

/// `m · v` in the MAD form.
#[inline]
pub fn transform(m: &[f32; 16], v: [f32; 4]) -> [f32; 4] {
    std::array::from_fn(|r| ((v[0] * m[r] + v[1] * m[4 + r]) + v[2] * m[8 + r]) + v[3] * m[12 + r])
}

/// The eye-space position the texgen and lighting code sees: `MV · obj` in the MAD form.
pub fn eye_position(modelview: &[f32; 16], obj: [f32; 4]) -> [f32; 4] {
    transform(modelview, obj)
}

/// ctx->_ModelViewInvScale (light.c `update_modelview_scale`): 1 for a length-preserving
/// modelview, else from the third row of its inverse, `1/sqrtf(f)` with eye coordinates and
/// `sqrtf(f)` without.
pub fn normal_scale(mv: &GlMatrix, need_eye_coords: bool) -> f32 {
    if mv.is_length_preserving() {
        return 1.0;
    }
    let m = mv.inverse();
    let mut f = m[2] * m[2] + m[6] * m[6] + m[10] * m[10];
    if f < 1e-12 {
        f = 1.0;
    }
    if need_eye_coords {
        1.0 / f.sqrt()
    } else {
        f.sqrt()
    }
}

/// get_transformed_normal: the normal the texgen modes read. With eye coordinates the
/// rows of (M⁻¹)ᵀ (columns of Mesa's M⁻¹) by dp3; then GL_NORMALIZE (an rsq and a
/// multiply) or, when rescaling applies, the scale.
pub fn transformed_normal(s: &NormalState, n: [f32; 3]) -> [f32; 3] {
    let rescale_applies = s.need_eye_coords == s.rescale;
    if !s.need_eye_coords && !s.normalize && !rescale_applies {
        return n;
    }
    let mut o = n;
    if s.need_eye_coords {
        let m = &s.mv_inverse;
        o = std::array::from_fn(|r| dp3(n, [m[4 * r], m[4 * r + 1], m[4 * r + 2]]));
    }
    if s.normalize {
        let k = rsq(dp3(o, o));
        o = o.map(|c| c * k);
    } else if rescale_applies {
        o = o.map(|c| c * s.normal_scale);
    }
    o
}

/// The unit's (s, t, r, q) for one vertex: generated coordinates (the others from `tc`, the
/// vertex's texture coordinates), then the texture matrix. `eye` is [`eye_position`]'s, `n`
/// [`transformed_normal`]'s.
pub fn texgen_vertex(
    u: &TexGenUnit,
    obj: [f32; 4],
    eye: [f32; 4],
    n: [f32; 3],
    tc: [f32; 4],
) -> [f32; 4] {
    let mut t = tc;
    if u.generates() {
        let e3 = [eye[0], eye[1], eye[2]];
        let k = rsq(dp3(e3, e3));
        let uvec = e3.map(|c| c * k);
        let d = dp3(n, uvec);
        let dd = d + d;
        let r: [f32; 3] = std::array::from_fn(|c| -(dd * n[c]) + uvec[c]);
        let refl_r = u.mode[2] == GenMode::ReflectionMap;
        let mut sphere = [0.0f32; 2];
        if u.mode.contains(&GenMode::SphereMap) {
            // nir_opt_algebraic reassociates (-(2d·nz) + uz) + 1 unless r.z is used twice
            // (REFLECTION_MAP on R).
            let rz1 = if refl_r {
                r[2] + 1.0
            } else {
                (-(dd * n[2]) + 1.0) + uvec[2]
            };
            let v = [r[0], r[1], rz1];
            let inv_m = rsq(dp3(v, v)) * 0.5;
            sphere = [r[0] * inv_m + 0.5, r[1] * inv_m + 0.5];
        }
        for j in 0..4 {
            t[j] = match u.mode[j] {
                GenMode::ObjectLinear => dp4(obj, u.object_plane[j]),
                GenMode::EyeLinear => dp4(eye, u.eye_plane[j]),
                GenMode::SphereMap => sphere[j.min(1)],
                GenMode::ReflectionMap => r[j.min(2)],
                GenMode::NormalMap => n[j.min(2)],
                GenMode::None => tc[j],
            };
        }
    }
    match &u.matrix {
        Some(m) => transform(m, t),
        None => t,
    }
}

impl crate::context::Context {
    /// Unit `unit`'s coordinate generation and texture matrix as the vertex stage uses them
    /// (the texture matrix analysed now, as Mesa does at validation; skipped when its type
    /// is the identity type).
    pub fn texgen_unit(&mut self, unit: usize) -> TexGenUnit {
        let f = self.texture.fixed[unit];
        let mode = std::array::from_fn(|j| {
            if f.gen_enabled & (1 << j) != 0 {
                GenMode::from_gl(f.gen[j].mode)
            } else {
                GenMode::None
            }
        });
        let m = self.analysed_texture_matrix(unit).unwrap_or_default();
        TexGenUnit {
            mode,
            object_plane: f.gen.map(|g| g.object_plane),
            eye_plane: f.gen.map(|g| g.eye_plane),
            matrix: (m.kind() != crate::matrix::Kind::Identity).then(|| m.array()),
        }
    }

    /// The normal transform's state for texgen, with `need_eye_coords` as the caller decides
    /// it (Mesa's _NeedEyeCoords: eye-space texgen on an enabled unit, a positional light or
    /// local viewer with lighting, a modelview that does not preserve lengths with lighting).
    pub fn texgen_normal_state(&mut self, need_eye_coords: bool) -> NormalState {
        let mv = self.transform.modelview.top_matrix_mut();
        mv.analyse();
        let mv = *mv;
        NormalState {
            mv_inverse: *mv.inverse(),
            normal_scale: normal_scale(&mv, need_eye_coords),
            need_eye_coords,
            normalize: self.lighting.normalize,
            rescale: self.lighting.rescale_normal,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit(mode: [GenMode; 4]) -> TexGenUnit {
        TexGenUnit {
            mode,
            object_plane: [
                [1.0, 0.0, 0.0, 0.0],
                [0.0, 1.0, 0.0, 0.0],
                [0.0; 4],
                [0.0; 4],
            ],
            eye_plane: [
                [1.0, 0.0, 0.0, 0.0],
                [0.0, 1.0, 0.0, 0.0],
                [0.0; 4],
                [0.0; 4],
            ],
            matrix: None,
        }
    }

    #[test]
    fn no_generation_passes_the_coordinates_through_the_matrix() {
        let mut u = unit([GenMode::None; 4]);
        let tc = [0.25, 0.5, 0.75, 1.0];
        assert_eq!(texgen_vertex(&u, [0.0; 4], [0.0; 4], [0.0; 3], tc), tc);
        let mut m = crate::matrix::IDENTITY;
        m[12] = 1.0; // translate s by 1 (times q)
        u.matrix = Some(m);
        assert_eq!(
            texgen_vertex(&u, [0.0; 4], [0.0; 4], [0.0; 3], tc),
            [1.25, 0.5, 0.75, 1.0]
        );
    }

    #[test]
    fn object_linear_is_dp4_highest_component_first() {
        // x·px = 1, y·py = z·pz = 2^-24: summed from w down the two small terms survive
        // (1 + 2^-23); from x up each would be lost to rounding (1).
        let mut u = unit([
            GenMode::ObjectLinear,
            GenMode::None,
            GenMode::None,
            GenMode::None,
        ]);
        let e = 2f32.powi(-24);
        u.object_plane[0] = [1.0, e, e, 0.0];
        let s = texgen_vertex(&u, [1.0; 4], [0.0; 4], [0.0; 3], [0.0, 0.0, 0.0, 1.0])[0];
        assert_eq!(s, 1.0 + 2f32.powi(-23));
    }

    #[test]
    fn sphere_map_of_a_normal_facing_the_viewer() {
        // Eye on the -z axis, normal toward the viewer: r = (0, 0, 1) - ... = reflection
        // straight back, s = t = 0.5.
        let u = unit([
            GenMode::SphereMap,
            GenMode::SphereMap,
            GenMode::None,
            GenMode::None,
        ]);
        let st = texgen_vertex(
            &u,
            [0.0; 4],
            [0.0, 0.0, -1.0, 1.0],
            [0.0, 0.0, 1.0],
            [0.0; 4],
        );
        assert_eq!((st[0], st[1]), (0.5, 0.5));
    }
}
