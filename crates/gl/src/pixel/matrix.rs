//! Mesa's matrix classification and inverse (math/m_matrix.c, util/u_math.c), used by the
//! raster position: glRasterPos lights in object space when the modelview preserves
//! lengths (rastpos.c, light.c `_NeedEyeCoords`), and transforms the normal by Mesa's
//! inverse, whose rounding depends on the matrix type. Matrices are column-major `[f32; 16]`.

/// A matrix classified as Mesa's `analyse_from_scratch` does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    General,
    Identity,
    NoRot3d,
    Perspective,
    Kind2d,
    NoRot2d,
    Kind3d,
}

pub const FLAG_GENERAL: u32 = 0x1;
pub const FLAG_ROTATION: u32 = 0x2;
pub const FLAG_TRANSLATION: u32 = 0x4;
pub const FLAG_UNIFORM_SCALE: u32 = 0x8;
pub const FLAG_GENERAL_SCALE: u32 = 0x10;
pub const FLAG_GENERAL_3D: u32 = 0x20;

const fn zero(i: u32) -> u32 {
    1 << i
}
const fn one(i: u32) -> u32 {
    1 << (i + 16)
}
const MASK_NO_TRX: u32 = zero(12) | zero(13) | zero(14);
const MASK_NO_2D_SCALE: u32 = one(0) | one(5);
const MASK_IDENTITY: u32 = one(0)
    | zero(4)
    | zero(8)
    | zero(12)
    | zero(1)
    | one(5)
    | zero(9)
    | zero(13)
    | zero(2)
    | zero(6)
    | one(10)
    | zero(14)
    | zero(3)
    | zero(7)
    | zero(11)
    | one(15);
const MASK_2D_NO_ROT: u32 = zero(4)
    | zero(8)
    | zero(1)
    | zero(9)
    | zero(2)
    | zero(6)
    | one(10)
    | zero(14)
    | zero(3)
    | zero(7)
    | zero(11)
    | one(15);
const MASK_2D: u32 = zero(8)
    | zero(9)
    | zero(2)
    | zero(6)
    | one(10)
    | zero(14)
    | zero(3)
    | zero(7)
    | zero(11)
    | one(15);
const MASK_3D_NO_ROT: u32 = zero(4)
    | zero(8)
    | zero(1)
    | zero(9)
    | zero(2)
    | zero(6)
    | zero(3)
    | zero(7)
    | zero(11)
    | one(15);
const MASK_3D: u32 = zero(3) | zero(7) | zero(11) | one(15);
const MASK_PERSPECTIVE: u32 =
    zero(4) | zero(12) | zero(1) | zero(13) | zero(2) | zero(6) | zero(3) | zero(7) | zero(15);

fn sq(x: f32) -> f32 {
    x * x
}

fn dot3(a: &[f32], b: &[f32]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The type and flags of `m` (m_matrix.c `analyse_from_scratch`).
pub fn analyse(m: &[f32; 16]) -> (Kind, u32) {
    let mut mask = 0u32;
    for (i, &v) in m.iter().enumerate() {
        if v == 0.0 {
            mask |= 1 << i;
        }
    }
    if m[0] == 1.0 {
        mask |= 1 << 16;
    }
    if m[5] == 1.0 {
        mask |= 1 << 21;
    }
    if m[10] == 1.0 {
        mask |= 1 << 26;
    }
    if m[15] == 1.0 {
        mask |= 1 << 31;
    }
    let mut flags = 0;
    if mask & MASK_NO_TRX != MASK_NO_TRX {
        flags |= FLAG_TRANSLATION;
    }
    let eps = sq(1e-6);
    let kind = if mask == MASK_IDENTITY {
        Kind::Identity
    } else if mask & MASK_2D_NO_ROT == MASK_2D_NO_ROT {
        if mask & MASK_NO_2D_SCALE != MASK_NO_2D_SCALE {
            flags |= FLAG_GENERAL_SCALE;
        }
        Kind::NoRot2d
    } else if mask & MASK_2D == MASK_2D {
        let mm = m[0] * m[0] + m[1] * m[1];
        let m4m4 = m[4] * m[4] + m[5] * m[5];
        let mm4 = m[0] * m[4] + m[1] * m[5];
        if sq(mm - 1.0) > eps || sq(m4m4 - 1.0) > eps {
            flags |= FLAG_GENERAL_SCALE;
        }
        if sq(mm4) > eps {
            flags |= FLAG_GENERAL_3D;
        } else {
            flags |= FLAG_ROTATION;
        }
        Kind::Kind2d
    } else if mask & MASK_3D_NO_ROT == MASK_3D_NO_ROT {
        if sq(m[0] - m[5]) < eps && sq(m[0] - m[10]) < eps {
            if sq(m[0] - 1.0) > eps {
                flags |= FLAG_UNIFORM_SCALE;
            }
        } else {
            flags |= FLAG_GENERAL_SCALE;
        }
        Kind::NoRot3d
    } else if mask & MASK_3D == MASK_3D {
        let c1 = dot3(&m[0..3], &m[0..3]);
        let c2 = dot3(&m[4..7], &m[4..7]);
        let c3 = dot3(&m[8..11], &m[8..11]);
        let d1 = dot3(&m[0..3], &m[4..7]);
        if sq(c1 - c2) < eps && sq(c1 - c3) < eps {
            if sq(c1 - 1.0) > eps {
                flags |= FLAG_UNIFORM_SCALE;
            }
        } else {
            flags |= FLAG_GENERAL_SCALE;
        }
        if sq(d1) < eps {
            let cp = [
                m[1] * m[6] - m[2] * m[5] - m[8],
                m[2] * m[4] - m[0] * m[6] - m[9],
                m[0] * m[5] - m[1] * m[4] - m[10],
            ];
            if dot3(&cp, &cp) < eps {
                flags |= FLAG_ROTATION;
            } else {
                flags |= FLAG_GENERAL_3D;
            }
        } else {
            flags |= FLAG_GENERAL_3D;
        }
        Kind::Kind3d
    } else if mask & MASK_PERSPECTIVE == MASK_PERSPECTIVE && m[11] == -1.0 {
        flags |= FLAG_GENERAL;
        Kind::Perspective
    } else {
        flags |= FLAG_GENERAL;
        Kind::General
    };
    (kind, flags)
}

/// Whether the matrix preserves lengths (only rotation and translation flags).
pub fn length_preserving(flags: u32) -> bool {
    flags & !(FLAG_ROTATION | FLAG_TRANSLATION) == 0
}

const IDENTITY: [f32; 16] = [
    1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
];

#[inline]
fn at(m: &[f32; 16], r: usize, c: usize) -> f32 {
    m[c * 4 + r]
}

/// Mesa's inverse of `m` (identity when singular).
pub fn inverse(m: &[f32; 16]) -> [f32; 16] {
    let (kind, flags) = analyse(m);
    let r = match kind {
        Kind::General | Kind::Perspective => invert_general(m),
        Kind::Identity => Some(IDENTITY),
        Kind::NoRot3d => invert_3d_no_rot(m, flags),
        Kind::NoRot2d => invert_2d_no_rot(m, flags),
        Kind::Kind2d | Kind::Kind3d => invert_3d(m, flags),
    };
    r.unwrap_or(IDENTITY)
}

fn set(o: &mut [f32; 16], r: usize, c: usize, v: f32) {
    o[c * 4 + r] = v;
}

fn translation_part(m: &[f32; 16], o: &mut [f32; 16]) {
    for r in 0..3 {
        let v =
            -(at(m, 0, 3) * at(o, r, 0) + at(m, 1, 3) * at(o, r, 1) + at(m, 2, 3) * at(o, r, 2));
        set(o, r, 3, v);
    }
}

fn invert_3d_general(m: &[f32; 16]) -> Option<[f32; 16]> {
    let mut o = IDENTITY;
    let (mut pos, mut neg) = (0.0f32, 0.0f32);
    let mut acc = |t: f32| {
        if t >= 0.0 {
            pos += t
        } else {
            neg += t
        }
    };
    acc(at(m, 0, 0) * at(m, 1, 1) * at(m, 2, 2));
    acc(at(m, 1, 0) * at(m, 2, 1) * at(m, 0, 2));
    acc(at(m, 2, 0) * at(m, 0, 1) * at(m, 1, 2));
    acc(-at(m, 2, 0) * at(m, 1, 1) * at(m, 0, 2));
    acc(-at(m, 1, 0) * at(m, 0, 1) * at(m, 2, 2));
    acc(-at(m, 0, 0) * at(m, 2, 1) * at(m, 1, 2));
    let det = pos + neg;
    if det.abs() < 1e-25 {
        return None;
    }
    let det = 1.0 / det;
    let a = |r, c| at(m, r, c);
    set(&mut o, 0, 0, (a(1, 1) * a(2, 2) - a(2, 1) * a(1, 2)) * det);
    set(&mut o, 0, 1, -(a(0, 1) * a(2, 2) - a(2, 1) * a(0, 2)) * det);
    set(&mut o, 0, 2, (a(0, 1) * a(1, 2) - a(1, 1) * a(0, 2)) * det);
    set(&mut o, 1, 0, -(a(1, 0) * a(2, 2) - a(2, 0) * a(1, 2)) * det);
    set(&mut o, 1, 1, (a(0, 0) * a(2, 2) - a(2, 0) * a(0, 2)) * det);
    set(&mut o, 1, 2, -(a(0, 0) * a(1, 2) - a(1, 0) * a(0, 2)) * det);
    set(&mut o, 2, 0, (a(1, 0) * a(2, 1) - a(2, 0) * a(1, 1)) * det);
    set(&mut o, 2, 1, -(a(0, 0) * a(2, 1) - a(2, 0) * a(0, 1)) * det);
    set(&mut o, 2, 2, (a(0, 0) * a(1, 1) - a(1, 0) * a(0, 1)) * det);
    translation_part(m, &mut o);
    Some(o)
}

fn invert_3d(m: &[f32; 16], flags: u32) -> Option<[f32; 16]> {
    let angle_preserving = flags & !(FLAG_ROTATION | FLAG_TRANSLATION | FLAG_UNIFORM_SCALE) == 0;
    if !angle_preserving {
        return invert_3d_general(m);
    }
    let mut o = IDENTITY;
    if flags & FLAG_UNIFORM_SCALE != 0 {
        let s = at(m, 0, 0) * at(m, 0, 0) + at(m, 0, 1) * at(m, 0, 1) + at(m, 0, 2) * at(m, 0, 2);
        if s == 0.0 {
            return None;
        }
        let s = 1.0 / s;
        for r in 0..3 {
            for c in 0..3 {
                set(&mut o, c, r, s * at(m, r, c));
            }
        }
    } else if flags & FLAG_ROTATION != 0 {
        for r in 0..3 {
            for c in 0..3 {
                set(&mut o, c, r, at(m, r, c));
            }
        }
    } else {
        for r in 0..3 {
            set(&mut o, r, 3, -at(m, r, 3));
        }
        return Some(o);
    }
    if flags & FLAG_TRANSLATION != 0 {
        translation_part(m, &mut o);
    } else {
        for r in 0..3 {
            set(&mut o, r, 3, 0.0);
        }
    }
    Some(o)
}

fn invert_3d_no_rot(m: &[f32; 16], flags: u32) -> Option<[f32; 16]> {
    if at(m, 0, 0) == 0.0 || at(m, 1, 1) == 0.0 || at(m, 2, 2) == 0.0 {
        return None;
    }
    let mut o = IDENTITY;
    for i in 0..3 {
        set(&mut o, i, i, 1.0 / at(m, i, i));
    }
    if flags & FLAG_TRANSLATION != 0 {
        for i in 0..3 {
            let v = -(at(m, i, 3) * at(&o, i, i));
            set(&mut o, i, 3, v);
        }
    }
    Some(o)
}

fn invert_2d_no_rot(m: &[f32; 16], flags: u32) -> Option<[f32; 16]> {
    if at(m, 0, 0) == 0.0 || at(m, 1, 1) == 0.0 {
        return None;
    }
    let mut o = IDENTITY;
    for i in 0..2 {
        set(&mut o, i, i, 1.0 / at(m, i, i));
    }
    if flags & FLAG_TRANSLATION != 0 {
        for i in 0..2 {
            let v = -(at(m, i, 3) * at(&o, i, i));
            set(&mut o, i, 3, v);
        }
    }
    Some(o)
}

/// util_invert_mat4x4: Gaussian elimination with partial pivoting, unrolled as in Mesa.
// The row operations index several rows of `w` in one loop, in Mesa's order.
#[allow(clippy::needless_range_loop)]
fn invert_general(m: &[f32; 16]) -> Option<[f32; 16]> {
    let mut w = [[0.0f32; 8]; 4];
    for (r, row) in w.iter_mut().enumerate() {
        for c in 0..4 {
            row[c] = at(m, r, c);
        }
        row[4 + r] = 1.0;
    }
    let mut rows = [0usize, 1, 2, 3];
    // choose pivot 0
    if w[rows[3]][0].abs() > w[rows[2]][0].abs() {
        rows.swap(3, 2);
    }
    if w[rows[2]][0].abs() > w[rows[1]][0].abs() {
        rows.swap(2, 1);
    }
    if w[rows[1]][0].abs() > w[rows[0]][0].abs() {
        rows.swap(1, 0);
    }
    let [r0, r1, r2, r3] = rows;
    if w[r0][0] == 0.0 {
        return None;
    }
    let m1 = w[r1][0] / w[r0][0];
    let m2 = w[r2][0] / w[r0][0];
    let m3 = w[r3][0] / w[r0][0];
    for k in 1..8 {
        let s = w[r0][k];
        if k >= 4 && s == 0.0 {
            continue;
        }
        w[r1][k] -= m1 * s;
        w[r2][k] -= m2 * s;
        w[r3][k] -= m3 * s;
    }
    let mut rows = [r0, r1, r2, r3];
    if w[rows[3]][1].abs() > w[rows[2]][1].abs() {
        rows.swap(3, 2);
    }
    if w[rows[2]][1].abs() > w[rows[1]][1].abs() {
        rows.swap(2, 1);
    }
    let [r0, r1, r2, r3] = rows;
    if w[r1][1] == 0.0 {
        return None;
    }
    let m2 = w[r2][1] / w[r1][1];
    let m3 = w[r3][1] / w[r1][1];
    for k in 2..8 {
        let s = w[r1][k];
        if k >= 4 && s == 0.0 {
            continue;
        }
        w[r2][k] -= m2 * s;
        w[r3][k] -= m3 * s;
    }
    let mut rows = [r0, r1, r2, r3];
    if w[rows[3]][2].abs() > w[rows[2]][2].abs() {
        rows.swap(3, 2);
    }
    let [r0, r1, r2, r3] = rows;
    if w[r2][2] == 0.0 {
        return None;
    }
    let m3 = w[r3][2] / w[r2][2];
    for k in 3..8 {
        w[r3][k] -= m3 * w[r2][k];
    }
    if w[r3][3] == 0.0 {
        return None;
    }
    let s = 1.0 / w[r3][3];
    for k in 4..8 {
        w[r3][k] *= s;
    }
    let m2 = w[r2][3];
    let s = 1.0 / w[r2][2];
    for k in 4..8 {
        w[r2][k] = s * (w[r2][k] - w[r3][k] * m2);
    }
    let m1 = w[r1][3];
    for k in 4..8 {
        w[r1][k] -= w[r3][k] * m1;
    }
    let m0 = w[r0][3];
    for k in 4..8 {
        w[r0][k] -= w[r3][k] * m0;
    }
    let m1 = w[r1][2];
    let s = 1.0 / w[r1][1];
    for k in 4..8 {
        w[r1][k] = s * (w[r1][k] - w[r2][k] * m1);
    }
    let m0 = w[r0][2];
    for k in 4..8 {
        w[r0][k] -= w[r2][k] * m0;
    }
    let m0 = w[r0][1];
    let s = 1.0 / w[r0][0];
    for k in 4..8 {
        w[r0][k] = s * (w[r0][k] - w[r1][k] * m0);
    }
    let mut o = [0.0f32; 16];
    for (i, &r) in [r0, r1, r2, r3].iter().enumerate() {
        for c in 0..4 {
            set(&mut o, i, c, w[r][4 + c]);
        }
    }
    Some(o)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mul(a: &[f32; 16], b: &[f32; 16]) -> [f32; 16] {
        let mut o = [0.0; 16];
        for r in 0..4 {
            for c in 0..4 {
                o[c * 4 + r] = (0..4).map(|k| a[k * 4 + r] * b[c * 4 + k]).sum();
            }
        }
        o
    }

    #[test]
    fn inverses_of_each_kind_invert() {
        let t = |x: f32, y: f32, z: f32| {
            let mut m = IDENTITY;
            m[12] = x;
            m[13] = y;
            m[14] = z;
            m
        };
        let (c, s) = (0.6f32, 0.8f32);
        let rot = [
            c, s, 0.0, 0.0, -s, c, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 2.0, 3.0, 1.0,
        ];
        let scale = [
            2.0, 0.0, 0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0, 4.0, 0.0, 1.0, 0.0, 0.0, 1.0,
        ];
        let general = [
            1.0, 2.0, 0.5, 0.1, 0.3, 1.0, 0.2, 0.0, 0.0, 0.7, 1.0, 0.3, 1.0, 2.0, 3.0, 1.0,
        ];
        for m in [t(1.0, 2.0, 3.0), rot, scale, general] {
            let p = mul(&m, &inverse(&m));
            for (i, v) in p.iter().enumerate() {
                assert!((v - IDENTITY[i]).abs() < 1e-5, "{m:?}: {p:?}");
            }
        }
        assert!(length_preserving(analyse(&rot).1));
        assert!(!length_preserving(analyse(&scale).1));
        assert_eq!(analyse(&t(0.0, 0.0, -5.0)).0, Kind::NoRot3d);
    }
}
