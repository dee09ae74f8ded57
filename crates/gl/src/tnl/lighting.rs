//! The lighting equation (GL 2.1 §2.14.1) with Mesa 22.3.6 llvmpipe's quirks
//! (mesa-behaviour.md §1), written once ([`LightingSetup::light_lanes`]) over a lane type
//! ([`lane`]): one vertex (`f32`) for the per-vertex path of single vertices and the
//! per-pixel Phong path, eight (`F32x8`) for batches of vertices. Every colour is the same
//! whatever the lane type (tested).
//!
//! [`LightingSetup`] is derived state: built from the API-visible [`LightingState`] when it
//! changes (Mesa's `_mesa_update_lighting`), so that the per-vertex work does no per-light
//! branching on state that cannot change between vertices.

use glam::{Vec3, Vec4};
use raster::wide::F32x8;

use crate::state::{LightingState, Material, MAX_LIGHTS};
use lane::{Lane, Pows};

mod lane;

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
        let (e, nn) = (eye.to_array(), n.to_array());
        if self.two_side {
            let [f, b] = self.light_lanes::<f32, 2>(mat, e, nn);
            LitColors::two_sided(self.face_colors(f, &mat[0]), self.face_colors(b, &mat[1]))
        } else {
            let [f] = self.light_lanes::<f32, 1>(&[mat[0]], e, nn);
            LitColors::one_sided(self.face_colors(f, &mat[0]))
        }
    }

    /// The front faces of [`BATCH`] vertices at once (one-sided lighting):
    /// [`LightingSetup::light_batch`] with one face.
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
    /// `mats[1]`): in eight lanes ([`raster::FastPaths::LIGHTING`]), else vertex by vertex;
    /// the same colours either way.
    #[inline]
    pub fn light_batch<const F: usize>(
        &self,
        mats: &[Material; F],
        eye: &[Vec3; BATCH],
        n: &[Vec3; BATCH],
    ) -> [[(Vec4, Vec3); BATCH]; F] {
        if !self.lanes {
            let lit: [[([f32; 3], [f32; 3]); F]; BATCH] = std::array::from_fn(|k| {
                self.light_lanes::<f32, F>(mats, eye[k].to_array(), n[k].to_array())
            });
            return std::array::from_fn(|f| {
                std::array::from_fn(|k| self.face_colors(lit[k][f], &mats[f]))
            });
        }
        let lanes = |v: &[Vec3; BATCH]| -> [F32x8; 3] {
            [
                F32x8::new(v.map(|v| v.x)),
                F32x8::new(v.map(|v| v.y)),
                F32x8::new(v.map(|v| v.z)),
            ]
        };
        let lit = self.light_lanes::<F32x8, F>(mats, lanes(eye), lanes(n));
        std::array::from_fn(|f| {
            let (p, q) = lit[f];
            let (p, q) = (p.map(F32x8::to_array), q.map(F32x8::to_array));
            std::array::from_fn(|k| {
                let c = ([p[0][k], p[1][k], p[2][k]], [q[0][k], q[1][k], q[2][k]]);
                self.face_colors(c, &mats[f])
            })
        })
    }

    /// The lighting equation for the vertices in the lanes of `L` at eye-space positions
    /// `eye`, normals `n` (per component), for the front face (`F = 1`) or the front and
    /// back faces (`F = 2`, the back with the negated normal and `mats[1]`): each face's
    /// primary and secondary RGB before [`LightingSetup::face_colors`]. In three passes so
    /// that no call breaks the lane code:
    /// 1. per light the direction, the distance attenuation, N·L and N·H; the `pow`s the lit
    ///    lanes need (spot factor, specular) listed with their arguments ([`Pows`]);
    /// 2. the listed `pow`s;
    /// 3. per light and face the spot factor, then the ambient, diffuse and specular terms
    ///    summed in Mesa's order.
    ///
    /// The per-light terms that do not depend on the face are computed once for both.
    #[inline(always)]
    fn light_lanes<L: Lane, const F: usize>(
        &self,
        mats: &[Material; F],
        eye: [L; 3],
        n: [L; 3],
    ) -> [([L; 3], [L; 3]); F] {
        let zero = L::splat(0.0);
        let one = L::splat(1.0);
        let eye_dir = if self.local_viewer {
            normalize3(eye)
        } else {
            [zero; 3]
        };
        // Mesa's degenerate LIT without attenuation or spot: the specular factor is 1 or 0.
        let no_pow_spec =
            |l: &LightSetup| self.shininess_zero && !(l.attenuated || l.spot.is_some());
        let mut att = [one; MAX_LIGHTS];
        let mut n_vp = [zero; MAX_LIGHTS];
        L::Pows::with(|pows| {
            // Pass 1.
            for (i, l) in self.lights.iter().enumerate() {
                let mut vp: [L; 3] = splat3(l.pos);
                if l.positional {
                    vp = [vp[0] - eye[0], vp[1] - eye[1], vp[2] - eye[2]];
                    let len2 = dot(vp, vp);
                    let rsq = one / len2.sqrt();
                    vp = [vp[0] * rsq, vp[1] * rsq, vp[2] * rsq];
                    let d = one / rsq;
                    if l.attenuated {
                        let lin = L::splat(l.kc) + L::splat(l.kl) * d;
                        att[i] = one / (lin + L::splat(l.kq) * (d * d));
                    }
                }
                if let Some((dir, cos_cutoff, exponent)) = l.spot {
                    // Strict cone test and |s|^e (mesa-behaviour.md §1.4.3; the spec says ≥).
                    let s = dot(vp, splat3(dir)).neg();
                    let inside = s.gt(L::splat(cos_cutoff));
                    pows.push(inside, s.abs(), L::splat(exponent), group(i, 0));
                }
                n_vp[i] = dot(n, vp);
                if no_pow_spec(l) {
                    continue;
                }
                // The half vector's N·H, shared by the faces (unused with shininess 0).
                let n_h = if self.shininess_zero {
                    zero
                } else {
                    let h = if self.local_viewer {
                        normalize3([vp[0] - eye_dir[0], vp[1] - eye_dir[1], vp[2] - eye_dir[2]])
                    } else if l.positional {
                        // vp + (0, 0, 1), component by component (+0 turns −0 into +0).
                        normalize3([vp[0] + zero, vp[1] + zero, vp[2] + one])
                    } else {
                        splat3(l.half)
                    };
                    dot(n, h)
                };
                for (f, m) in mats.iter().enumerate() {
                    let nl = face(f, n_vp[i]);
                    if self.shininess_zero {
                        // Mesa's degenerate LIT (§1.4.1): (N·L)^(N·L).
                        pows.push(nl.not_le0(), nl, nl, group(i, 1 + f));
                    } else {
                        let nh = face(f, n_h).max0();
                        pows.push(nl.not_le0(), nh, L::splat(m.shininess), group(i, 1 + f));
                    }
                }
            }
            // Pass 2.
            pows.run();
            // Pass 3.
            let mut out = [([zero; 3], [zero; 3]); F];
            for (f, (pri, _)) in out.iter_mut().enumerate() {
                *pri = splat3(self.scene_color(&mats[f]));
            }
            for (i, l) in self.lights.iter().enumerate() {
                let mut att = att[i];
                if l.spot.is_some() {
                    // 0 outside the cone (no pow listed there).
                    att = att * pows.results(group(i, 0));
                }
                for (f, (pri, sec)) in out.iter_mut().enumerate() {
                    let m = &mats[f];
                    let nl = face(f, n_vp[i]);
                    let spec = if no_pow_spec(l) {
                        L::select(nl.not_le0(), one, zero)
                    } else {
                        // 0 in the unlit lanes (no pow listed there).
                        pows.results(group(i, 1 + f))
                    };
                    let la = l.ambient * m.ambient.truncate();
                    let ld = l.diffuse * m.diffuse.truncate();
                    let ls = l.specular * m.specular.truncate();
                    let diff_att = nl.max0() * att;
                    let spec_att = spec * att;
                    for c in 0..3 {
                        pri[c] = pri[c] + L::splat(la[c]) * att;
                        pri[c] = pri[c] + L::splat(ld[c]) * diff_att;
                        let term = L::splat(ls[c]) * spec_att;
                        if self.separate_specular {
                            sec[c] = sec[c] + term;
                        } else {
                            pri[c] = pri[c] + term;
                        }
                    }
                }
            }
            out
        })
    }

    /// Scene colour: e_m + a_lm * a_m (STATE_LIGHTMODEL_SCENECOLOR).
    #[inline(always)]
    fn scene_color(&self, m: &Material) -> Vec3 {
        m.emission.truncate() + self.model_ambient * m.ambient.truncate()
    }

    /// A face's colours from its primary and secondary RGB: alpha from the material's
    /// diffuse alpha, clamped with GL_CLAMP_VERTEX_COLOR.
    #[inline(always)]
    fn face_colors(&self, (pri, sec): ([f32; 3], [f32; 3]), m: &Material) -> (Vec4, Vec3) {
        let out = Vec3::from_array(pri).extend(m.diffuse.w);
        let sec = Vec3::from_array(sec);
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

/// The `pow` group of `term` of light `light` (0: its spot factor, 1 + f: face f's specular
/// factor).
#[inline(always)]
fn group(light: usize, term: usize) -> usize {
    light * 3 + term
}

/// `sign · x` of a face: `x` for the front, `−1 · x` for the back (`f = 1`, the negated
/// normal).
#[inline(always)]
fn face<L: Lane>(f: usize, x: L) -> L {
    if f == 1 {
        L::splat(-1.0) * x
    } else {
        x
    }
}

#[inline(always)]
fn splat3<L: Lane>(v: Vec3) -> [L; 3] {
    [L::splat(v.x), L::splat(v.y), L::splat(v.z)]
}

/// Vec3::dot per lane: x·x' + y·y' + z·z', left to right, unfused.
#[inline(always)]
fn dot<L: Lane>(a: [L; 3], b: [L; 3]) -> L {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// [`normalize`] per lane: v · (1 / sqrt(v·v)), a zero vector kept.
#[inline(always)]
fn normalize3<L: Lane>(v: [L; 3]) -> [L; 3] {
    let len2 = dot(v, v);
    let r = L::splat(1.0) / len2.sqrt();
    let keep = len2.eq0();
    [
        L::select(keep, v[0], v[0] * r),
        L::select(keep, v[1], v[1] * r),
        L::select(keep, v[2], v[2] * r),
    ]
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

    /// One face lit alone: the front with `m`, or the back with the negated normal.
    fn face_alone(s: &LightingSetup, m: &Material, eye: Vec3, n: Vec3) -> (Vec4, Vec3) {
        let [f] = s.light_lanes::<f32, 1>(&[*m], eye.to_array(), n.to_array());
        s.face_colors(f, m)
    }

    #[test]
    fn two_sided_lighting_matches_each_face_lit_alone() {
        // Both faces at once share the per-light terms; each face's colours must be
        // bit-identical to lighting it on its own (the back with the negated normal).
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
            let both = s.light(&m, d * 3.0, e);
            let front = face_alone(&s, &m[0], d * 3.0, e);
            let back = face_alone(&s, &m[1], d * 3.0, -e);
            assert_eq!(
                bits((both.front, both.front_secondary)),
                bits(front),
                "case {case}"
            );
            assert_eq!(
                bits((both.back, both.back_secondary)),
                bits(back),
                "case {case}"
            );
        }
    }

    #[test]
    fn batch_lighting_matches_each_vertex_lit_alone() {
        // light_front_batch lights eight vertices in lanes; every colour must be
        // bit-identical to the vertex lit alone, including degenerate inputs (zero normals, a
        // vertex at a positional light, NaN and infinite coordinates).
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
                let alone = face_alone(&s, &m[0], eye[k], n[k]);
                assert_eq!(bits(batch[k]), bits(alone), "case {case} lane {k}");
                // Two-sided: both faces as one vertex alone gives them.
                let [f, b] = s.light_lanes::<f32, 2>(&m, eye[k].to_array(), n[k].to_array());
                let (f, b) = (s.face_colors(f, &m[0]), s.face_colors(b, &m[1]));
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
