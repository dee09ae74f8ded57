//! The lighting equation (GL 2.1 §2.14.1) with Mesa 22.3.6 llvmpipe's quirks
//! (mesa-behaviour.md §1). This is the only implementation of lighting in fixedgl: the
//! per-vertex path (flat, Gouraud) and the per-pixel Phong path both call [`light`].
//!
//! [`LightingSetup`] is derived state: built from the API-visible [`LightingState`] when it
//! changes (Mesa's `_mesa_update_lighting`), so that the per-vertex work does no per-light
//! branching on state that cannot change between vertices.

use glam::{Vec3, Vec4};

use crate::state::{LightingState, Material};

#[cfg(all(
    target_arch = "x86_64",
    target_feature = "avx2",
    target_feature = "fma"
))]
mod lanes;

/// Vertices lit together by [`LightingSetup::light_front_batch`].
pub const BATCH: usize = 8;

/// One enabled light, pre-digested.
#[derive(Clone, Copy, Debug)]
struct LightSetup {
    positional: bool,
    /// Positional: P.xyz / P.w. Directional: normalize(P.xyz).
    pos: Vec3,
    /// Attenuation applies (positional and kc≠1 or kl≠0 or kq≠0).
    attenuated: bool,
    kc: f32,
    kl: f32,
    kq: f32,
    /// Spot: normalized direction, cos(cutoff) clamped to ≥ 0, exponent.
    spot: Option<(Vec3, f32, f32)>,
    /// Directional light with an infinite viewer: normalize(normalize(P.xyz) + (0,0,1)).
    half: Vec3,
    ambient: Vec3,
    diffuse: Vec3,
    specular: Vec3,
}

/// Lighting state specialised for evaluation (derived; rebuilt on change).
#[derive(Clone, Debug)]
pub struct LightingSetup {
    lights: Vec<LightSetup>,
    model_ambient: Vec3,
    pub two_side: bool,
    local_viewer: bool,
    pub separate_specular: bool,
    clamp: bool,
    /// Shininess 0 on every face that is lit (Mesa's degenerate LIT path, §1.4.1).
    shininess_zero: bool,
    /// Light batches of vertices in lanes ([`raster::FastPaths::LIGHTING`]).
    lanes: bool,
}

/// Result of lighting one point: primary and secondary colour for the front and back faces.
/// The back colours are only computed with two-sided lighting; otherwise they equal the front.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LitColors {
    pub front: Vec4,
    pub front_secondary: Vec3,
    pub back: Vec4,
    pub back_secondary: Vec3,
}

impl LitColors {
    /// Two-sided lighting's colours: (primary, secondary) of the front and of the back face.
    pub fn two_sided(
        (front, front_secondary): (Vec4, Vec3),
        (back, back_secondary): (Vec4, Vec3),
    ) -> Self {
        LitColors {
            front,
            front_secondary,
            back,
            back_secondary,
        }
    }

    /// One-sided lighting: the back colours are the front's.
    pub fn one_sided(front: (Vec4, Vec3)) -> Self {
        Self::two_sided(front, front)
    }
}

impl LightingSetup {
    /// Derives the setup from API state (lights, light model; materials are read per call
    /// because colour material and glMaterial inside Begin/End change them per vertex).
    pub fn new(st: &LightingState, fast: raster::FastPaths) -> Self {
        let lights = st
            .lights
            .iter()
            .filter(|l| l.enabled)
            .map(|l| {
                let positional = l.position.w != 0.0;
                let pos = if positional {
                    l.position.truncate() / l.position.w
                } else {
                    normalize(l.position.truncate())
                };
                let attenuated = positional
                    && (l.constant_attenuation != 1.0
                        || l.linear_attenuation != 0.0
                        || l.quadratic_attenuation != 0.0);
                let spot = (l.spot_cutoff != 180.0).then(|| {
                    let cos_cutoff = ((l.spot_cutoff as f64 * std::f64::consts::PI / 180.0) as f32)
                        .cos()
                        .max(0.0);
                    (normalize(l.spot_direction), cos_cutoff, l.spot_exponent)
                });
                LightSetup {
                    positional,
                    pos,
                    attenuated,
                    kc: l.constant_attenuation,
                    kl: l.linear_attenuation,
                    kq: l.quadratic_attenuation,
                    spot,
                    half: normalize(pos + Vec3::Z),
                    ambient: l.ambient.truncate(),
                    diffuse: l.diffuse.truncate(),
                    specular: l.specular.truncate(),
                }
            })
            .collect();
        LightingSetup {
            lights,
            model_ambient: st.model_ambient.truncate(),
            two_side: st.two_side,
            local_viewer: st.local_viewer,
            separate_specular: st.separate_specular,
            clamp: st.clamp_vertex_color,
            shininess_zero: st.material[0].shininess == 0.0
                && (!st.two_side || st.material[1].shininess == 0.0),
            lanes: fast.contains(raster::FastPaths::LIGHTING),
        }
    }

    /// Evaluates the lighting equation at eye-space position `eye` (w ignored, §1.1) with the
    /// transformed normal `n` and the materials `mat` (front, back; colour material already
    /// applied). Colours are clamped to [0, 1] when GL_CLAMP_VERTEX_COLOR is on.
    pub fn light(&self, mat: &[Material; 2], eye: Vec3, n: Vec3) -> LitColors {
        if self.two_side {
            let [front, back] = self.light_faces::<2>(mat, eye, n);
            LitColors::two_sided(front, back)
        } else {
            LitColors::one_sided(self.light_face(&mat[0], eye, n, false))
        }
    }

    /// [`LightingSetup::light_face`] for the front faces of [`BATCH`] vertices at once
    /// (one-sided lighting): [`LightingSetup::light_batch`] with one face.
    #[inline(always)]
    pub fn light_front_batch(
        &self,
        m: &Material,
        eye: &[Vec3; BATCH],
        n: &[Vec3; BATCH],
    ) -> [(Vec4, Vec3); BATCH] {
        let [front] = self.light_batch::<1>(&[*m], eye, n);
        front
    }

    /// The colours of [`BATCH`] vertices at once, per face: the front (`F = 1`), or the
    /// front and the back (`F = 2`, two-sided lighting, the back with the negated normal and
    /// `mats[1]`), each bit-identical to [`LightingSetup::light_faces`] on the vertex alone
    /// (tested): in AVX2 lanes (`lanes::light_batch`) when the build has AVX2 and FMA, else
    /// vertex by vertex.
    #[inline]
    pub fn light_batch<const F: usize>(
        &self,
        mats: &[Material; F],
        eye: &[Vec3; BATCH],
        n: &[Vec3; BATCH],
    ) -> [[(Vec4, Vec3); BATCH]; F] {
        #[cfg(all(
            target_arch = "x86_64",
            target_feature = "avx2",
            target_feature = "fma"
        ))]
        #[cfg(all(
            target_arch = "x86_64",
            target_feature = "avx2",
            target_feature = "fma"
        ))]
        if self.lanes {
            // SAFETY: a `#[target_feature(enable = "avx2,fma")]` function, and this block is
            // compiled only when the build enables both.
            return unsafe { lanes::light_batch(self, mats, eye, n) };
        }
        let both = [mats[0], mats[F - 1]];
        let lit: [[(Vec4, Vec3); F]; BATCH] =
            std::array::from_fn(|k| self.light_faces::<F>(&both, eye[k], n[k]));
        std::array::from_fn(|f| std::array::from_fn(|k| lit[k][f]))
    }

    /// The primary and secondary colours of the front face and (with `F = 2`) the back face,
    /// lit with the negated normal and the back material, for two-sided lighting: the
    /// per-light terms that do not depend on the face (direction, attenuation, spot factor,
    /// half vector) are computed once for both. The same arithmetic per face as
    /// [`LightingSetup::light_face`] (tested equal).
    fn light_faces<const F: usize>(
        &self,
        mat: &[Material; 2],
        eye: Vec3,
        n: Vec3,
    ) -> [(Vec4, Vec3); F] {
        let mut pri: [Vec3; F] = std::array::from_fn(|f| self.scene_color(&mat[f]));
        let mut sec = [Vec3::ZERO; F];
        let eye_dir = self.eye_direction(eye);
        for l in &self.lights {
            let (vp, att) = l.direction_and_attenuation(eye);
            let mut h = None;
            for f in 0..F {
                let sign = if f == 1 { -1.0 } else { 1.0 };
                let half = || *h.get_or_insert_with(|| self.half_vector(l, vp, eye_dir));
                self.add_light(l, &mat[f], n, sign, vp, att, half, &mut pri[f], &mut sec[f]);
            }
        }
        std::array::from_fn(|f| self.face_colors(pri[f], sec[f], &mat[f]))
    }

    /// One face: the front, or the back (negated normal) with `back`.
    fn light_face(&self, m: &Material, eye: Vec3, n: Vec3, back: bool) -> (Vec4, Vec3) {
        let sign = if back { -1.0 } else { 1.0 };
        let mut pri = self.scene_color(m);
        let mut sec = Vec3::ZERO;
        let eye_dir = self.eye_direction(eye);
        for l in &self.lights {
            let (vp, att) = l.direction_and_attenuation(eye);
            let half = || self.half_vector(l, vp, eye_dir);
            self.add_light(l, m, n, sign, vp, att, half, &mut pri, &mut sec);
        }
        self.face_colors(pri, sec, m)
    }

    /// Scene colour: e_m + a_lm * a_m (STATE_LIGHTMODEL_SCENECOLOR).
    #[inline(always)]
    fn scene_color(&self, m: &Material) -> Vec3 {
        m.emission.truncate() + self.model_ambient * m.ambient.truncate()
    }

    /// The unit vector from the eye to the vertex with a local viewer (else unused).
    #[inline(always)]
    fn eye_direction(&self, eye: Vec3) -> Vec3 {
        if self.local_viewer {
            normalize(eye)
        } else {
            Vec3::ZERO
        }
    }

    /// The half vector of light `l` seen along `vp` (§2.14.1).
    #[inline(always)]
    fn half_vector(&self, l: &LightSetup, vp: Vec3, eye_dir: Vec3) -> Vec3 {
        if self.local_viewer {
            normalize(vp - eye_dir)
        } else if l.positional {
            normalize(vp + Vec3::Z)
        } else {
            l.half
        }
    }

    /// Adds light `l`'s ambient, diffuse and specular terms for one face (`sign` −1: the back
    /// face, negated normal) to its primary and secondary colours; `half()` gives the half
    /// vector when the specular term needs it.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn add_light(
        &self,
        l: &LightSetup,
        m: &Material,
        n: Vec3,
        sign: f32,
        vp: Vec3,
        att: f32,
        half: impl FnOnce() -> Vec3,
        pri: &mut Vec3,
        sec: &mut Vec3,
    ) {
        let nl = sign * n.dot(vp);
        let spec = if nl <= 0.0 {
            0.0
        } else if self.shininess_zero {
            // Mesa's degenerate LIT (§1.4.1): 1, or (N·L)^(N·L) for attenuated lights and spots.
            if l.attenuated || l.spot.is_some() {
                pow(nl, nl)
            } else {
                1.0
            }
        } else {
            let nh = (sign * n.dot(half())).max(0.0);
            pow(nh, m.shininess)
        };
        let diff = nl.max(0.0);
        *pri += l.ambient * m.ambient.truncate() * att;
        *pri += l.diffuse * m.diffuse.truncate() * (diff * att);
        let s = l.specular * m.specular.truncate() * (spec * att);
        if self.separate_specular {
            *sec += s;
        } else {
            *pri += s;
        }
    }

    /// A face's colours: alpha from the material's diffuse alpha, clamped with
    /// GL_CLAMP_VERTEX_COLOR.
    #[inline(always)]
    fn face_colors(&self, pri: Vec3, sec: Vec3, m: &Material) -> (Vec4, Vec3) {
        let out = pri.extend(m.diffuse.w);
        if self.clamp {
            (
                out.clamp(Vec4::ZERO, Vec4::ONE),
                sec.clamp(Vec3::ZERO, Vec3::ONE),
            )
        } else {
            (out, sec)
        }
    }
}

impl LightSetup {
    /// The unit direction from the vertex at `eye` to the light, and the light's attenuation
    /// there: distance attenuation and the spot factor.
    #[inline(always)]
    fn direction_and_attenuation(&self, eye: Vec3) -> (Vec3, f32) {
        let (vp, dist) = if self.positional {
            let d = self.pos - eye;
            let len2 = d.dot(d);
            let rsq = 1.0 / len2.sqrt();
            (d * rsq, 1.0 / rsq)
        } else {
            (self.pos, 0.0)
        };
        let mut att = 1.0f32;
        if self.attenuated {
            att = 1.0 / (self.kc + self.kl * dist + self.kq * (dist * dist));
        }
        if let Some((dir, cos_cutoff, exponent)) = self.spot {
            // Strict cone test and |s|^e (mesa-behaviour.md §1.4.3; the spec says ≥).
            let s = -vp.dot(dir);
            att *= if s > cos_cutoff {
                pow(s.abs(), exponent)
            } else {
                0.0
            };
        }
        (vp, att)
    }
}

/// llvmpipe's pow: 0 for a zero base even with a zero exponent (gallivm `lp_build_pow`,
/// mesa-behaviour.md §1.4.2; softpipe and the spec give pow(0, 0) = 1).
fn pow(x: f32, y: f32) -> f32 {
    if x == 0.0 {
        0.0
    } else {
        x.powf(y)
    }
}

/// v · rsq(v·v), as Mesa's NRM3; a zero vector stays zero.
pub fn normalize(v: Vec3) -> Vec3 {
    let len2 = v.dot(v);
    if len2 == 0.0 {
        v
    } else {
        v * (1.0 / len2.sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::LightingState;

    fn setup(f: impl FnOnce(&mut LightingState)) -> (LightingSetup, [Material; 2]) {
        let mut st = LightingState::default();
        st.lights[0].enabled = true;
        f(&mut st);
        (LightingSetup::new(&st, raster::FastPaths::ALL), st.material)
    }

    #[test]
    fn default_light0_head_on_gives_ambient_plus_diffuse() {
        // 0.2*0.2 scene ambient + 0.8 diffuse (spec §2.14.1 with table 6.10 defaults).
        let (s, m) = setup(|_| {});
        let c = s.light(&m, Vec3::new(0.0, 0.0, -3.0), Vec3::Z);
        assert!((c.front.x - 0.84).abs() < 1e-6, "{:?}", c.front);
        assert_eq!(c.front.w, 1.0);
    }

    #[test]
    fn back_facing_normal_without_two_side_is_ambient_only() {
        // mesa-behaviour.md §1.3: N=(0,0,-1) facing away from the light gives 0.04.
        let (s, m) = setup(|_| {});
        let c = s.light(&m, Vec3::new(0.0, 0.0, -3.0), -Vec3::Z);
        assert!((c.front.x - 0.04).abs() < 1e-6);
    }

    #[test]
    fn shininess_zero_with_spot_uses_nl_to_the_nl() {
        // mesa-behaviour.md §1.4.1: positional spot, N·L = 0.8 → 0.8^0.8 specular factor.
        let (s, mut m) = setup(|st| {
            st.lights[0].position = Vec4::new(0.0, 0.0, 0.0, 1.0);
            st.lights[0].spot_cutoff = 60.0;
            st.lights[0].spot_direction = Vec3::new(0.0, 0.0, -1.0);
            st.lights[0].diffuse = Vec4::new(0.0, 0.0, 0.0, 1.0);
            st.model_ambient = Vec4::new(0.0, 0.0, 0.0, 1.0);
        });
        m[0].specular = Vec4::ONE;
        m[0].ambient = Vec4::new(0.0, 0.0, 0.0, 1.0);
        // Vertex straight below the light; normal tilted so that N·L = 0.8.
        let n = Vec3::new(0.6, 0.0, 0.8);
        let c = s.light(&m, Vec3::new(0.0, 0.0, -2.0), n);
        assert!((c.front.x - 0.8f32.powf(0.8)).abs() < 1e-5, "{:?}", c.front);
    }

    /// Xorshift values in [−1, 1), for the bit-identity tests.
    fn unit_random(mut seed: u32) -> impl FnMut() -> f32 {
        move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            (seed % 100_000) as f32 / 50_000.0 - 1.0
        }
    }

    /// Light `k` of bit-identity test case `case`: enabled, positional near `a` or directional
    /// along `b` (alternately), a spot along `c` with `spot_exponent` every third, attenuated
    /// when `attenuated`, a coloured specular.
    fn test_light(
        l: &mut crate::state::Light,
        (case, k): (usize, usize),
        (a, b, c): (Vec3, Vec3, Vec3),
        spot_exponent: f32,
        attenuated: bool,
    ) {
        l.enabled = true;
        l.position = if (case + k) % 2 == 0 {
            a.extend(1.0) + Vec4::new(k as f32, 0.0, 0.0, 0.0)
        } else {
            b.extend(0.0) + Vec4::new(0.0, k as f32 * 0.1, 0.3, 0.0)
        };
        if (case + k) % 3 == 0 {
            l.spot_cutoff = 40.0 + 10.0 * k as f32;
            l.spot_direction = c;
            l.spot_exponent = spot_exponent;
        }
        if attenuated {
            l.linear_attenuation = 0.3;
            l.quadratic_attenuation = 0.1;
        }
        l.specular = Vec4::new(0.9, 0.7, 0.5, 1.0);
    }

    /// A face's colours as bits (for exact comparison), every NaN as one: Rust leaves the sign
    /// and payload of a NaN result unspecified (which operand's NaN an addition keeps depends
    /// on the compiler's operand order, and differs between optimisation levels), and the
    /// rasterizer turns every NaN colour into 0.
    fn bits(c: (Vec4, Vec3)) -> ([u32; 4], [u32; 3]) {
        let b = |x: f32| {
            if x.is_nan() {
                f32::NAN.to_bits()
            } else {
                x.to_bits()
            }
        };
        (c.0.to_array().map(b), c.1.to_array().map(b))
    }

    #[test]
    fn two_sided_lighting_matches_each_face_lit_alone() {
        // light_faces::<2> shares the per-light terms between the faces; the colours must be
        // bit-identical to lighting each face on its own.
        let mut rnd = unit_random(0x1234_5678u32);
        for case in 0..400 {
            let mut v = || Vec3::new(rnd(), rnd(), rnd());
            let (a, b, c, d, e) = (v(), v(), v(), v(), v());
            let (s, mut m) = setup(|st| {
                st.two_side = true;
                st.local_viewer = case % 3 == 0;
                st.separate_specular = case % 2 == 0;
                for (k, l) in st.lights.iter_mut().enumerate().take(4) {
                    test_light(l, (case, k), (a, b, c), 3.0, (case + k) % 4 == 1);
                }
                if case % 7 == 0 {
                    st.material[0].shininess = 0.0;
                    st.material[1].shininess = 0.0;
                } else {
                    st.material[0].shininess = 12.0;
                    st.material[1].shininess = 40.0;
                }
            });
            m[0].specular = Vec4::new(0.6, 0.6, 0.6, 1.0);
            m[1].diffuse = Vec4::new(0.2, 0.9, 0.4, 0.5);
            let [f, k] = s.light_faces::<2>(&m, d * 3.0, e);
            let front = s.light_face(&m[0], d * 3.0, e, false);
            let back = s.light_face(&m[1], d * 3.0, e, true);
            assert_eq!(bits(f), bits(front), "case {case}");
            assert_eq!(bits(k), bits(back), "case {case}");
        }
    }

    #[test]
    fn batch_lighting_matches_each_vertex_lit_alone() {
        // light_front_batch lights eight vertices in lanes; every colour must be
        // bit-identical to light_face on the vertex alone, including degenerate inputs (zero
        // normals, a vertex at a positional light, NaN and infinite coordinates).
        let mut rnd = unit_random(0x0bad_5eedu32);
        for case in 0..300 {
            let (a, b, c) = (
                Vec3::new(rnd(), rnd(), rnd()),
                Vec3::new(rnd(), rnd(), rnd()),
                Vec3::new(rnd(), rnd(), rnd()),
            );
            let (s, mut m) = setup(|st| {
                st.local_viewer = case % 3 == 0;
                st.separate_specular = case % 2 == 0;
                st.clamp_vertex_color = case % 5 != 0;
                for (k, l) in st.lights.iter_mut().enumerate().take(1 + case % 8) {
                    let attenuated = (case + k) % 4 == 0 || k == 5;
                    test_light(l, (case, k), (a, b, c), [0.0, 3.0, 0.5][k % 3], attenuated);
                    l.ambient = Vec4::new(0.1, 0.2, 0.05 * k as f32, 1.0);
                }
                st.material[0].shininess = [0.0, 12.0, 1.0, 128.0][case % 4];
            });
            m[0].specular = Vec4::new(0.6, 0.6, 0.6, 1.0);
            m[0].emission = Vec4::new(0.05, 0.0, 0.1, 1.0);
            m[0].diffuse = Vec4::new(0.3, 0.9, 1.4, 0.5);
            m[1].diffuse = Vec4::new(0.8, 0.1, 0.4, 1.0);
            m[1].shininess = [0.0, 40.0, 5.0, 3.0][case % 4];
            let mut eye = [Vec3::ZERO; BATCH];
            let mut n = [Vec3::ZERO; BATCH];
            for k in 0..BATCH {
                eye[k] = Vec3::new(rnd(), rnd(), rnd()) * 3.0;
                n[k] = Vec3::new(rnd(), rnd(), rnd());
            }
            match case % 6 {
                0 => n[case % BATCH] = Vec3::ZERO,
                1 => eye[case % BATCH] = a,
                2 => eye[case % BATCH].y = f32::NAN,
                3 => n[case % BATCH].x = f32::INFINITY,
                _ => {}
            }
            let batch = s.light_front_batch(&m[0], &eye, &n);
            let [front2, back2] = s.light_batch::<2>(&m, &eye, &n);
            for k in 0..BATCH {
                let alone = s.light_face(&m[0], eye[k], n[k], false);
                assert_eq!(bits(batch[k]), bits(alone), "case {case} lane {k}");
                // Two-sided: both faces as light_faces::<2> gives them.
                let [f, b] = s.light_faces::<2>(&m, eye[k], n[k]);
                assert_eq!(bits(front2[k]), bits(f), "case {case} lane {k} front");
                assert_eq!(bits(back2[k]), bits(b), "case {case} lane {k} back");
            }
        }
    }

    #[test]
    fn pow_zero_zero_is_zero_like_llvmpipe() {
        assert_eq!(pow(0.0, 0.0), 0.0);
        assert_eq!(pow(0.5, 0.0), 1.0);
    }
}
