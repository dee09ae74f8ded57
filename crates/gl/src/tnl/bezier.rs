//! Bézier curve and surface evaluation for the evaluators (GL 2.1 §5.1), ported from Mesa
//! 22.3.6's math/m_eval.c in its f32 operation order: Horner's scheme for points, de Casteljau
//! for points with the two partial-derivative directions (GL_AUTO_NORMAL).
//!
//! A surface's control points and its scratch space share one buffer laid out as Mesa's
//! (eval.c _mesa_copy_map_points2f): the points, then room for the Horner control polygon or the
//! de Casteljau net. Orders below 2 make m_eval.c read past the points into that scratch space;
//! the shared buffer reproduces it (reads past the buffer give 0).

// Index loops mirror m_eval.c's, which the evaluation order depends on.
#![allow(clippy::needless_range_loop)]

/// GL_MAX_EVAL_ORDER.
pub const MAX_EVAL_ORDER: usize = 30;

/// 1/i in f32 (m_eval.c's inv_tab).
fn inv(i: usize) -> f32 {
    1.0 / i as f32
}

/// A map's storage: control points then scratch.
pub struct Net<'a>(pub &'a mut [f32]);

impl Net<'_> {
    #[inline]
    fn get(&self, i: usize) -> f32 {
        self.0.get(i).copied().unwrap_or(0.0)
    }
    #[inline]
    fn set(&mut self, i: usize, v: f32) {
        if let Some(x) = self.0.get_mut(i) {
            *x = v;
        }
    }
}

/// The size Mesa allocates for a `uorder` × `vorder` surface of `dim` components.
pub fn surface_storage(dim: usize, uorder: usize, vorder: usize) -> usize {
    let dsize = if uorder == 2 && vorder == 2 {
        0
    } else {
        uorder * vorder
    };
    let hsize = uorder.max(vorder) * dim;
    uorder * vorder * dim + hsize.max(dsize)
}

/// _math_horner_bezier_curve over `net` from index `cp`: the point at `t` of the curve of
/// `order` control points of `dim` components.
fn horner_curve_at(
    get: impl Fn(usize) -> f32,
    cp: usize,
    t: f32,
    dim: usize,
    order: usize,
) -> [f32; 4] {
    let mut out = [0.0f32; 4];
    if order >= 2 {
        let mut bincoeff = (order - 1) as f32;
        let s = 1.0 - t;
        for k in 0..dim {
            out[k] = s * get(cp + k) + bincoeff * t * get(cp + dim + k);
        }
        let mut powert = t * t;
        let mut at = cp + 2 * dim;
        for i in 2..order {
            bincoeff *= (order - i) as f32;
            bincoeff *= inv(i);
            for k in 0..dim {
                out[k] = s * out[k] + bincoeff * powert * get(at + k);
            }
            powert *= t;
            at += dim;
        }
    } else {
        for k in 0..dim {
            out[k] = get(cp + k);
        }
    }
    out
}

/// _math_horner_bezier_curve: the point at `t` of the curve in `cp`, into `out[..dim]`.
pub fn horner_curve(cp: &[f32], out: &mut [f32], t: f32, dim: usize, order: usize) {
    let r = horner_curve_at(|i| cp.get(i).copied().unwrap_or(0.0), 0, t, dim, order);
    out[..dim].copy_from_slice(&r[..dim]);
}

/// _math_horner_bezier_surf: the point at (u, v) of the `uorder` × `vorder` surface whose
/// control point (i, j) is at `(i * vorder + j) * dim` in `net`.
pub fn horner_surface(
    net: &mut Net<'_>,
    out: &mut [f32],
    u: f32,
    v: f32,
    dim: usize,
    uorder: usize,
    vorder: usize,
) {
    let uinc = vorder * dim;
    let cp = uorder * vorder * dim;
    let r = if vorder > uorder {
        if uorder >= 2 {
            // The control polygon of the surface curve in u, then its point at v.
            for j in 0..vorder {
                let ucp = j * dim;
                let mut bincoeff = (uorder - 1) as f32;
                let s = 1.0 - u;
                for k in 0..dim {
                    let x = s * net.get(ucp + k) + bincoeff * u * net.get(ucp + uinc + k);
                    net.set(cp + j * dim + k, x);
                }
                let mut poweru = u * u;
                let mut at = ucp + 2 * uinc;
                for i in 2..uorder {
                    bincoeff *= (uorder - i) as f32;
                    bincoeff *= inv(i);
                    for k in 0..dim {
                        let x = s * net.get(cp + j * dim + k) + bincoeff * poweru * net.get(at + k);
                        net.set(cp + j * dim + k, x);
                    }
                    poweru *= u;
                    at += uinc;
                }
            }
            horner_curve_at(|x| net.get(x), cp, v, dim, vorder)
        } else {
            horner_curve_at(|x| net.get(x), 0, v, dim, vorder)
        }
    } else if vorder > 1 {
        for i in 0..uorder {
            let p = horner_curve_at(|x| net.get(x), i * uinc, v, dim, vorder);
            for k in 0..dim {
                net.set(cp + i * dim + k, p[k]);
            }
        }
        horner_curve_at(|x| net.get(x), cp, u, dim, uorder)
    } else {
        horner_curve_at(|x| net.get(x), 0, u, dim, uorder)
    };
    out[..dim].copy_from_slice(&r[..dim]);
}

/// _math_de_casteljau_surf: the point at (u, v) and the directions of the partial
/// derivatives in u and v (unscaled), component by component.
#[allow(clippy::too_many_arguments)]
pub fn de_casteljau_surface(
    net: &mut Net<'_>,
    out: &mut [f32],
    du: &mut [f32],
    dv: &mut [f32],
    u: f32,
    v: f32,
    dim: usize,
    uorder: usize,
    vorder: usize,
) {
    let us = 1.0 - u;
    let vs = 1.0 - v;
    let minorder = uorder.min(vorder);
    let uinc = vorder * dim;
    let dcuinc = vorder;
    // The de Casteljau net DCN(i, j) follows the control points CN(i, j, k) (m_eval.c's macros).
    let base = uorder * vorder * dim;
    macro_rules! cn {
        ($i:expr, $j:expr, $k:expr) => {
            net.get($i * uinc + $j * dim + $k)
        };
    }
    macro_rules! dcn {
        ($i:expr, $j:expr) => {
            net.get(base + $i * dcuinc + $j)
        };
    }
    macro_rules! set_dcn {
        ($i:expr, $j:expr, $v:expr) => {{
            let v = $v;
            net.set(base + $i * dcuinc + $j, v)
        }};
    }
    if minorder < 3 {
        if uorder == vorder {
            for k in 0..dim {
                du[k] = vs * (cn!(1, 0, k) - cn!(0, 0, k)) + v * (cn!(1, 1, k) - cn!(0, 1, k));
                dv[k] = us * (cn!(0, 1, k) - cn!(0, 0, k)) + u * (cn!(1, 1, k) - cn!(1, 0, k));
                out[k] = us * (vs * cn!(0, 0, k) + v * cn!(0, 1, k))
                    + u * (vs * cn!(1, 0, k) + v * cn!(1, 1, k));
            }
        } else if minorder == uorder {
            for k in 0..dim {
                set_dcn!(1, 0, cn!(1, 0, k) - cn!(0, 0, k));
                set_dcn!(0, 0, us * cn!(0, 0, k) + u * cn!(1, 0, k));
                for j in 0..vorder - 1 {
                    set_dcn!(1, j + 1, cn!(1, j + 1, k) - cn!(0, j + 1, k));
                    set_dcn!(1, j, vs * dcn!(1, j) + v * dcn!(1, j + 1));
                    set_dcn!(0, j + 1, us * cn!(0, j + 1, k) + u * cn!(1, j + 1, k));
                    set_dcn!(0, j, vs * dcn!(0, j) + v * dcn!(0, j + 1));
                }
                for h in minorder..vorder - 1 {
                    for j in 0..vorder - h {
                        set_dcn!(1, j, vs * dcn!(1, j) + v * dcn!(1, j + 1));
                        set_dcn!(0, j, vs * dcn!(0, j) + v * dcn!(0, j + 1));
                    }
                }
                dv[k] = dcn!(0, 1) - dcn!(0, 0);
                du[k] = vs * dcn!(1, 0) + v * dcn!(1, 1);
                out[k] = vs * dcn!(0, 0) + v * dcn!(0, 1);
            }
        } else {
            for k in 0..dim {
                set_dcn!(0, 1, cn!(0, 1, k) - cn!(0, 0, k));
                set_dcn!(0, 0, vs * cn!(0, 0, k) + v * cn!(0, 1, k));
                for i in 0..uorder - 1 {
                    set_dcn!(i + 1, 1, cn!(i + 1, 1, k) - cn!(i + 1, 0, k));
                    set_dcn!(i, 1, us * dcn!(i, 1) + u * dcn!(i + 1, 1));
                    set_dcn!(i + 1, 0, vs * cn!(i + 1, 0, k) + v * cn!(i + 1, 1, k));
                    set_dcn!(i, 0, us * dcn!(i, 0) + u * dcn!(i + 1, 0));
                }
                for h in minorder..uorder - 1 {
                    for i in 0..uorder - h {
                        set_dcn!(i, 1, us * dcn!(i, 1) + u * dcn!(i + 1, 1));
                        set_dcn!(i, 0, us * dcn!(i, 0) + u * dcn!(i + 1, 0));
                    }
                }
                du[k] = dcn!(1, 0) - dcn!(0, 0);
                dv[k] = us * dcn!(0, 1) + u * dcn!(1, 1);
                out[k] = us * dcn!(0, 0) + u * dcn!(1, 0);
            }
        }
        return;
    }
    for k in 0..dim {
        // First bilinear step, then the remaining ones up to the second last.
        for i in 0..uorder - 1 {
            set_dcn!(i, 0, us * cn!(i, 0, k) + u * cn!(i + 1, 0, k));
            for j in 0..vorder - 1 {
                set_dcn!(i, j + 1, us * cn!(i, j + 1, k) + u * cn!(i + 1, j + 1, k));
                set_dcn!(i, j, vs * dcn!(i, j) + v * dcn!(i, j + 1));
            }
        }
        for h in 2..minorder - 1 {
            for i in 0..uorder - h {
                set_dcn!(i, 0, us * dcn!(i, 0) + u * dcn!(i + 1, 0));
                for j in 0..vorder - h {
                    set_dcn!(i, j + 1, us * dcn!(i, j + 1) + u * dcn!(i + 1, j + 1));
                    set_dcn!(i, j, vs * dcn!(i, j) + v * dcn!(i, j + 1));
                }
            }
        }
        if uorder == vorder {
            du[k] = vs * (dcn!(1, 0) - dcn!(0, 0)) + v * (dcn!(1, 1) - dcn!(0, 1));
            dv[k] = us * (dcn!(0, 1) - dcn!(0, 0)) + u * (dcn!(1, 1) - dcn!(1, 0));
            out[k] =
                us * (vs * dcn!(0, 0) + v * dcn!(0, 1)) + u * (vs * dcn!(1, 0) + v * dcn!(1, 1));
        } else if minorder == uorder {
            set_dcn!(2, 0, dcn!(1, 0) - dcn!(0, 0));
            set_dcn!(0, 0, us * dcn!(0, 0) + u * dcn!(1, 0));
            for j in 0..vorder - 1 {
                set_dcn!(2, j + 1, dcn!(1, j + 1) - dcn!(0, j + 1));
                set_dcn!(2, j, vs * dcn!(2, j) + v * dcn!(2, j + 1));
                set_dcn!(0, j + 1, us * dcn!(0, j + 1) + u * dcn!(1, j + 1));
                set_dcn!(0, j, vs * dcn!(0, j) + v * dcn!(0, j + 1));
            }
            for h in minorder..vorder - 1 {
                for j in 0..vorder - h {
                    set_dcn!(2, j, vs * dcn!(2, j) + v * dcn!(2, j + 1));
                    set_dcn!(0, j, vs * dcn!(0, j) + v * dcn!(0, j + 1));
                }
            }
            dv[k] = dcn!(0, 1) - dcn!(0, 0);
            du[k] = vs * dcn!(2, 0) + v * dcn!(2, 1);
            out[k] = vs * dcn!(0, 0) + v * dcn!(0, 1);
        } else {
            set_dcn!(0, 2, dcn!(0, 1) - dcn!(0, 0));
            set_dcn!(0, 0, vs * dcn!(0, 0) + v * dcn!(0, 1));
            for i in 0..uorder - 1 {
                set_dcn!(i + 1, 2, dcn!(i + 1, 1) - dcn!(i + 1, 0));
                set_dcn!(i, 2, us * dcn!(i, 2) + u * dcn!(i + 1, 2));
                set_dcn!(i + 1, 0, vs * dcn!(i + 1, 0) + v * dcn!(i + 1, 1));
                set_dcn!(i, 0, us * dcn!(i, 0) + u * dcn!(i + 1, 0));
            }
            for h in minorder..uorder - 1 {
                for i in 0..uorder - h {
                    set_dcn!(i, 2, us * dcn!(i, 2) + u * dcn!(i + 1, 2));
                    set_dcn!(i, 0, us * dcn!(i, 0) + u * dcn!(i + 1, 0));
                }
            }
            du[k] = dcn!(1, 0) - dcn!(0, 0);
            dv[k] = us * dcn!(0, 2) + u * dcn!(1, 2);
            out[k] = us * dcn!(0, 0) + u * dcn!(1, 0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn horner_matches_the_bernstein_form_on_exact_inputs() {
        // A quadratic with t = 0.5: (p0 + 2 p1 + p2) / 4, exact in f32.
        let cp = [0.0, 4.0, 8.0];
        let mut out = [0.0];
        horner_curve(&cp, &mut out, 0.5, 1, 3);
        assert_eq!(out[0], 4.0);
        horner_curve(&cp, &mut out, 0.0, 1, 3);
        assert_eq!(out[0], 0.0);
    }

    #[test]
    fn de_casteljau_point_equals_horner_on_a_bilinear_patch() {
        let mut cn = vec![0.0, 0.0, 1.0, 0.0, 0.0, 2.0, 1.0, 2.0];
        cn.resize(surface_storage(2, 2, 2), 0.0);
        let (mut a, mut b, mut du, mut dv) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
        horner_surface(&mut Net(&mut cn), &mut a, 0.25, 0.75, 2, 2, 2);
        de_casteljau_surface(
            &mut Net(&mut cn),
            &mut b,
            &mut du,
            &mut dv,
            0.25,
            0.75,
            2,
            2,
            2,
        );
        assert_eq!(a, b);
        assert_eq!(du, [0.0, 2.0]);
        assert_eq!(dv, [1.0, 0.0]);
    }
}
