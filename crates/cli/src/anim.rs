//! Animation samplers (glTF 2.0 §3.11, Appendix C): STEP, LINEAR (spherical for rotations)
//! and CUBICSPLINE keyframes, evaluated at a time clamped to the keyframe range.

use glam::{Quat, Vec4};

/// How a sampler interpolates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolation {
    Step,
    Linear,
    CubicSpline,
}

/// One sampler's keyframes: `times` (strictly increasing) and `values`, `width` floats per
/// keyframe value (CUBICSPLINE: in-tangent, value, out-tangent per keyframe).
#[derive(Clone, Debug, PartialEq)]
pub struct Sampler {
    pub interpolation: Interpolation,
    pub times: Vec<f32>,
    pub values: Vec<f32>,
    pub width: usize,
}

impl Sampler {
    /// Value k (the keyframe value itself, without tangents).
    fn value(&self, k: usize) -> &[f32] {
        let w = self.width;
        match self.interpolation {
            Interpolation::CubicSpline => &self.values[(3 * k + 1) * w..(3 * k + 2) * w],
            _ => &self.values[k * w..(k + 1) * w],
        }
    }

    fn tangent(&self, k: usize, out: bool) -> &[f32] {
        let w = self.width;
        let j = if out { 3 * k + 2 } else { 3 * k };
        &self.values[j * w..(j + 1) * w]
    }

    /// The value at time `t`. `rotation`: the values are quaternions (x, y, z, w), blended
    /// by slerp for LINEAR and normalized.
    pub fn sample(&self, t: f32, rotation: bool) -> Vec<f32> {
        let n = self.times.len();
        if n == 0 {
            return vec![0.0; self.width];
        }
        let t = if t.is_nan() { self.times[0] } else { t };
        if n == 1 || t <= self.times[0] {
            return self.finish(self.value(0).to_vec(), rotation);
        }
        if t >= self.times[n - 1] {
            return self.finish(self.value(n - 1).to_vec(), rotation);
        }
        // Last keyframe at or before t.
        let k = self
            .times
            .partition_point(|&x| x <= t)
            .saturating_sub(1)
            .min(n - 2);
        let (t0, t1) = (self.times[k], self.times[k + 1]);
        let dt = t1 - t0;
        let u = if dt > 0.0 {
            ((t - t0) / dt).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let out = match self.interpolation {
            Interpolation::Step => self.value(k).to_vec(),
            Interpolation::Linear if rotation && self.width == 4 => {
                let q = |s: &[f32]| Quat::from_vec4(Vec4::from_slice(s)).normalize();
                q(self.value(k))
                    .slerp(q(self.value(k + 1)), u)
                    .to_array()
                    .to_vec()
            }
            Interpolation::Linear => self
                .value(k)
                .iter()
                .zip(self.value(k + 1))
                .map(|(a, b)| a + (b - a) * u)
                .collect(),
            Interpolation::CubicSpline => {
                let (u2, u3) = (u * u, u * u * u);
                let (h00, h10, h01, h11) = (
                    2.0 * u3 - 3.0 * u2 + 1.0,
                    u3 - 2.0 * u2 + u,
                    -2.0 * u3 + 3.0 * u2,
                    u3 - u2,
                );
                let (p0, m0) = (self.value(k), self.tangent(k, true));
                let (p1, m1) = (self.value(k + 1), self.tangent(k + 1, false));
                (0..self.width)
                    .map(|i| h00 * p0[i] + h10 * dt * m0[i] + h01 * p1[i] + h11 * dt * m1[i])
                    .collect()
            }
        };
        self.finish(out, rotation)
    }

    fn finish(&self, mut v: Vec<f32>, rotation: bool) -> Vec<f32> {
        if rotation && v.len() == 4 {
            let q = Quat::from_vec4(Vec4::from_slice(&v));
            let q = if q.length_squared() > 0.0 && q.is_finite() {
                q.normalize()
            } else {
                Quat::IDENTITY
            };
            v.copy_from_slice(&q.to_array());
        }
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(interpolation: Interpolation, times: &[f32], values: &[f32], width: usize) -> Sampler {
        Sampler {
            interpolation,
            times: times.to_vec(),
            values: values.to_vec(),
            width,
        }
    }

    #[test]
    fn linear_step_and_clamping() {
        let l = s(
            Interpolation::Linear,
            &[1.0, 3.0],
            &[0.0, 10.0, 4.0, 30.0],
            2,
        );
        assert_eq!(l.sample(2.0, false), vec![2.0, 20.0]);
        assert_eq!(l.sample(0.0, false), vec![0.0, 10.0]);
        assert_eq!(l.sample(9.0, false), vec![4.0, 30.0]);
        let st = s(Interpolation::Step, &[0.0, 1.0, 2.0], &[1.0, 2.0, 3.0], 1);
        assert_eq!(st.sample(1.5, false), vec![2.0]);
        assert_eq!(st.sample(1.0, false), vec![2.0]);
    }

    #[test]
    fn rotations_slerp() {
        let h = std::f32::consts::FRAC_1_SQRT_2;
        // Identity → 90° about y; halfway is 45°.
        let r = s(
            Interpolation::Linear,
            &[0.0, 1.0],
            &[0.0, 0.0, 0.0, 1.0, 0.0, h, 0.0, h],
            4,
        );
        let q = Quat::from_slice(&r.sample(0.5, true));
        assert!(q.abs_diff_eq(Quat::from_rotation_y(std::f32::consts::FRAC_PI_4), 1e-5));
    }

    #[test]
    fn cubic_spline_hits_keys_and_follows_tangents() {
        // Two keys 0 → 1 over [0, 2] with zero tangents: smoothstep, 0.5 at the middle.
        let c = s(
            Interpolation::CubicSpline,
            &[0.0, 2.0],
            &[9.0, 0.0, 0.0, 0.0, 1.0, 9.0],
            1,
        );
        assert_eq!(c.sample(0.0, false), vec![0.0]);
        assert_eq!(c.sample(2.0, false), vec![1.0]);
        assert!((c.sample(1.0, false)[0] - 0.5).abs() < 1e-6);
        assert!((c.sample(0.5, false)[0] - 0.15625).abs() < 1e-6);
    }
}
