//! Mesa's GLmatrix (math/m_matrix.c, util/u_math.c): a matrix with its type, its geometry
//! flags and its inverse, changed by the same operations in the same float order as Mesa.
//!
//! The flags are sticky: every operation ORs in what it may have introduced, and only
//! glLoadIdentity keeps them (`_math_matrix_set_identity` clears just the dirty bits), so the
//! type an analysis finds, and with it the inverse algorithm (`invert_matrix_3d` vs the
//! general one), depends on the matrix's history (/work/probes/texenv-fog FINDINGS §4,
//! p_inverse.out). The one inverse feeds normals, eye planes, spot directions and the
//! rescale factor. Matrices are column-major `[f32; 16]`, element (r, c) at `c * 4 + r`.

use glam::Mat4;

/// The matrix type of an analysis (GLmatrixtype).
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
pub const FLAG_PERSPECTIVE: u32 = 0x40;
pub const FLAG_SINGULAR: u32 = 0x80;
const DIRTY_TYPE: u32 = 0x100;
const DIRTY_FLAGS: u32 = 0x200;
const DIRTY_INVERSE: u32 = 0x400;
const DIRTY: u32 = DIRTY_TYPE | DIRTY_FLAGS | DIRTY_INVERSE;

const FLAGS_ANGLE_PRESERVING: u32 = FLAG_ROTATION | FLAG_TRANSLATION | FLAG_UNIFORM_SCALE;
const FLAGS_GEOMETRY: u32 = FLAG_GENERAL
    | FLAG_ROTATION
    | FLAG_TRANSLATION
    | FLAG_UNIFORM_SCALE
    | FLAG_GENERAL_SCALE
    | FLAG_GENERAL_3D
    | FLAG_PERSPECTIVE
    | FLAG_SINGULAR;
const FLAGS_LENGTH_PRESERVING: u32 = FLAG_ROTATION | FLAG_TRANSLATION;
const FLAGS_3D: u32 =
    FLAG_ROTATION | FLAG_TRANSLATION | FLAG_UNIFORM_SCALE | FLAG_GENERAL_SCALE | FLAG_GENERAL_3D;

/// TEST_MAT_FLAGS: every geometry flag of `flags` is within `mask`.
#[inline]
fn test_flags(flags: u32, mask: u32) -> bool {
    FLAGS_GEOMETRY & !mask & flags == 0
}

pub const IDENTITY: [f32; 16] = [
    1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
];

#[inline]
fn at(m: &[f32; 16], r: usize, c: usize) -> f32 {
    m[c * 4 + r]
}

#[inline]
fn set(o: &mut [f32; 16], r: usize, c: usize, v: f32) {
    o[c * 4 + r] = v;
}

/// One matrix of a stack, as Mesa's GLmatrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlMatrix {
    m: Mat4,
    inv: [f32; 16],
    flags: u32,
    kind: Kind,
}

impl Default for GlMatrix {
    fn default() -> Self {
        Self::new()
    }
}

impl GlMatrix {
    /// `_math_matrix_ctr`: the identity, no flags.
    pub const fn new() -> Self {
        GlMatrix {
            m: Mat4::IDENTITY,
            inv: IDENTITY,
            flags: 0,
            kind: Kind::Identity,
        }
    }

    /// The matrix.
    #[inline]
    pub fn mat(&self) -> &Mat4 {
        &self.m
    }

    /// The matrix as a column-major array.
    pub fn array(&self) -> [f32; 16] {
        self.m.to_cols_array()
    }

    /// The geometry and dirty flags.
    pub fn flags(&self) -> u32 {
        self.flags
    }

    /// True when the type, flags or inverse are out of date (`_math_matrix_is_dirty`).
    pub fn is_dirty(&self) -> bool {
        self.flags & DIRTY != 0
    }

    /// The type found by the last analysis.
    pub fn kind(&self) -> Kind {
        self.kind
    }

    /// The inverse computed by the last analysis (identity when singular).
    pub fn inverse(&self) -> &[f32; 16] {
        &self.inv
    }

    /// `_math_matrix_is_length_preserving` (flag-based).
    pub fn is_length_preserving(&self) -> bool {
        test_flags(self.flags, FLAGS_LENGTH_PRESERVING)
    }

    /// `_math_matrix_set_identity` (glLoadIdentity): the geometry flags are kept.
    pub fn set_identity(&mut self) {
        self.m = Mat4::IDENTITY;
        self.inv = IDENTITY;
        self.kind = Kind::Identity;
        self.flags &= !DIRTY;
    }

    /// `_math_matrix_loadf` (glLoadMatrix).
    pub fn load(&mut self, m: &[f32; 16]) {
        self.m = Mat4::from_cols_array(m);
        self.flags = FLAG_GENERAL | DIRTY;
    }

    /// `_math_matrix_mul_floats` (glMultMatrix): always the full product.
    pub fn mul_floats(&mut self, m: &[f32; 16]) {
        self.flags |= FLAG_GENERAL | DIRTY_TYPE | DIRTY_INVERSE | DIRTY_FLAGS;
        let a = self.array();
        self.m = Mat4::from_cols_array(&matmul4(&a, m));
    }

    /// `matrix_multf`: multiplies by `m` whose flags are `flags`, by the 3×4 product when
    /// both are 3D.
    fn multf(&mut self, m: &[f32; 16], flags: u32) {
        self.flags |= flags | DIRTY_TYPE | DIRTY_INVERSE;
        let a = self.array();
        let p = if test_flags(self.flags, FLAGS_3D) {
            matmul34(&a, m)
        } else {
            matmul4(&a, m)
        };
        self.m = Mat4::from_cols_array(&p);
    }

    /// `_math_matrix_rotate`: `angle` degrees about (x, y, z); nothing for a near-zero axis.
    pub fn rotate(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        if let Some(r) = rotation(angle, x, y, z) {
            self.multf(&r, FLAG_ROTATION);
        }
    }

    /// `_math_matrix_translate`: the fourth column updated in place.
    pub fn translate(&mut self, x: f32, y: f32, z: f32) {
        let mut m = self.array();
        m[12] += m[0] * x + m[4] * y + m[8] * z;
        m[13] += m[1] * x + m[5] * y + m[9] * z;
        m[14] += m[2] * x + m[6] * y + m[10] * z;
        m[15] += m[3] * x + m[7] * y + m[11] * z;
        self.m = Mat4::from_cols_array(&m);
        self.flags |= FLAG_TRANSLATION | DIRTY_TYPE | DIRTY_INVERSE;
    }

    /// `_math_matrix_scale`: the first three columns scaled in place.
    pub fn scale(&mut self, x: f32, y: f32, z: f32) {
        let mut m = self.array();
        for i in 0..4 {
            m[i] *= x;
            m[4 + i] *= y;
            m[8 + i] *= z;
        }
        self.m = Mat4::from_cols_array(&m);
        if (x - y).abs() < 1e-8 && (x - z).abs() < 1e-8 {
            self.flags |= FLAG_UNIFORM_SCALE;
        } else {
            self.flags |= FLAG_GENERAL_SCALE;
        }
        self.flags |= DIRTY_TYPE | DIRTY_INVERSE;
    }

    /// `_math_matrix_frustum` (arguments already converted to float).
    pub fn frustum(&mut self, l: f32, r: f32, b: f32, t: f32, n: f32, f: f32) {
        let x = (2.0 * n) / (r - l);
        let y = (2.0 * n) / (t - b);
        let a = (r + l) / (r - l);
        let bb = (t + b) / (t - b);
        let c = -(f + n) / (f - n);
        let d = -(2.0 * f * n) / (f - n);
        let m = [
            x, 0.0, 0.0, 0.0, 0.0, y, 0.0, 0.0, a, bb, c, -1.0, 0.0, 0.0, d, 0.0,
        ];
        self.multf(&m, FLAG_PERSPECTIVE);
    }

    /// `_math_matrix_ortho` (arguments already converted to float).
    pub fn ortho(&mut self, l: f32, r: f32, b: f32, t: f32, n: f32, f: f32) {
        let m = [
            2.0 / (r - l),
            0.0,
            0.0,
            0.0,
            0.0,
            2.0 / (t - b),
            0.0,
            0.0,
            0.0,
            0.0,
            -2.0 / (f - n),
            0.0,
            -(r + l) / (r - l),
            -(t + b) / (t - b),
            -(f + n) / (f - n),
            1.0,
        ];
        self.multf(&m, FLAG_GENERAL_SCALE | FLAG_TRANSLATION);
    }

    /// `_math_matrix_mul_matrix`: `a · b` with the union of their flags.
    pub fn product(a: &GlMatrix, b: &GlMatrix) -> GlMatrix {
        let flags = a.flags | b.flags | DIRTY_TYPE | DIRTY_INVERSE;
        let (x, y) = (a.array(), b.array());
        let p = if test_flags(flags, FLAGS_3D) {
            matmul34(&x, &y)
        } else {
            matmul4(&x, &y)
        };
        GlMatrix {
            m: Mat4::from_cols_array(&p),
            inv: IDENTITY,
            flags,
            kind: Kind::General,
        }
    }

    /// `_math_matrix_analyse`: brings the type, flags and inverse up to date.
    pub fn analyse(&mut self) {
        if self.flags & DIRTY_TYPE != 0 {
            if self.flags & DIRTY_FLAGS != 0 {
                let (kind, flags) = analyse_from_scratch(&self.array());
                self.kind = kind;
                self.flags = (self.flags & !FLAGS_GEOMETRY) | flags;
            } else {
                self.kind = analyse_from_flags(&self.array(), self.flags);
            }
        }
        if self.flags & DIRTY_INVERSE != 0 {
            match invert(&self.array(), self.kind, self.flags) {
                Some(inv) => {
                    self.inv = inv;
                    self.flags &= !FLAG_SINGULAR;
                }
                None => {
                    self.inv = IDENTITY;
                    self.flags |= FLAG_SINGULAR;
                }
            }
            self.flags &= !DIRTY_INVERSE;
        }
        self.flags &= !(DIRTY_FLAGS | DIRTY_TYPE);
    }

    /// The inverse, analysing first when dirty.
    pub fn analysed_inverse(&mut self) -> &[f32; 16] {
        if self.is_dirty() {
            self.analyse();
        }
        &self.inv
    }
}

/// `matmul4`: P(i, j) = a_i0·B(0, j) + a_i1·B(1, j) + a_i2·B(2, j) + a_i3·B(3, j).
pub fn matmul4(a: &[f32; 16], b: &[f32; 16]) -> [f32; 16] {
    let mut p = [0.0f32; 16];
    for i in 0..4 {
        let (ai0, ai1, ai2, ai3) = (at(a, i, 0), at(a, i, 1), at(a, i, 2), at(a, i, 3));
        for j in 0..4 {
            let v = ai0 * at(b, 0, j) + ai1 * at(b, 1, j) + ai2 * at(b, 2, j) + ai3 * at(b, 3, j);
            set(&mut p, i, j, v);
        }
    }
    p
}

/// `matmul34`: the product of two matrices whose last row is (0, 0, 0, 1).
fn matmul34(a: &[f32; 16], b: &[f32; 16]) -> [f32; 16] {
    let mut p = [0.0f32; 16];
    for i in 0..3 {
        let (ai0, ai1, ai2, ai3) = (at(a, i, 0), at(a, i, 1), at(a, i, 2), at(a, i, 3));
        for j in 0..3 {
            set(
                &mut p,
                i,
                j,
                ai0 * at(b, 0, j) + ai1 * at(b, 1, j) + ai2 * at(b, 2, j),
            );
        }
        set(
            &mut p,
            i,
            3,
            ai0 * at(b, 0, 3) + ai1 * at(b, 1, 3) + ai2 * at(b, 2, 3) + ai3,
        );
    }
    set(&mut p, 3, 3, 1.0);
    p
}

/// The rotation matrix of `_math_matrix_rotate`; None for a near-zero axis (no-op).
pub fn rotation(angle: f32, x: f32, y: f32, z: f32) -> Option<[f32; 16]> {
    // sinf/cosf of the angle converted through double, as `angle * M_PI / 180.0`.
    let rad = (angle as f64 * std::f64::consts::PI / 180.0) as f32;
    let (s, c) = (rad.sin(), rad.cos());
    let mut m = IDENTITY;
    let mut optimized = false;
    if x == 0.0 {
        if y == 0.0 {
            if z != 0.0 {
                optimized = true;
                set(&mut m, 0, 0, c);
                set(&mut m, 1, 1, c);
                if z < 0.0 {
                    set(&mut m, 0, 1, s);
                    set(&mut m, 1, 0, -s);
                } else {
                    set(&mut m, 0, 1, -s);
                    set(&mut m, 1, 0, s);
                }
            }
        } else if z == 0.0 {
            optimized = true;
            set(&mut m, 0, 0, c);
            set(&mut m, 2, 2, c);
            if y < 0.0 {
                set(&mut m, 0, 2, -s);
                set(&mut m, 2, 0, s);
            } else {
                set(&mut m, 0, 2, s);
                set(&mut m, 2, 0, -s);
            }
        }
    } else if y == 0.0 && z == 0.0 {
        optimized = true;
        set(&mut m, 1, 1, c);
        set(&mut m, 2, 2, c);
        if x < 0.0 {
            set(&mut m, 1, 2, s);
            set(&mut m, 2, 1, -s);
        } else {
            set(&mut m, 1, 2, -s);
            set(&mut m, 2, 1, s);
        }
    }
    if !optimized {
        let mag = (x * x + y * y + z * z).sqrt();
        if mag <= 1.0e-4 {
            return None;
        }
        let (x, y, z) = (x / mag, y / mag, z / mag);
        let (xx, yy, zz, xy, yz, zx) = (x * x, y * y, z * z, x * y, y * z, z * x);
        let (xs, ys, zs) = (x * s, y * s, z * s);
        let one_c = 1.0 - c;
        set(&mut m, 0, 0, (one_c * xx) + c);
        set(&mut m, 0, 1, (one_c * xy) - zs);
        set(&mut m, 0, 2, (one_c * zx) + ys);
        set(&mut m, 1, 0, (one_c * xy) + zs);
        set(&mut m, 1, 1, (one_c * yy) + c);
        set(&mut m, 1, 2, (one_c * yz) - xs);
        set(&mut m, 2, 0, (one_c * zx) - ys);
        set(&mut m, 2, 1, (one_c * yz) + xs);
        set(&mut m, 2, 2, (one_c * zz) + c);
    }
    Some(m)
}

/// `_mesa_transform_vector`: the row vector `v · m` (planes by the inverse modelview).
pub fn transform_row_vector(v: [f32; 4], m: &[f32; 16]) -> [f32; 4] {
    std::array::from_fn(|i| {
        v[0] * m[4 * i] + v[1] * m[4 * i + 1] + v[2] * m[4 * i + 2] + v[3] * m[4 * i + 3]
    })
}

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

/// `analyse_from_scratch`: the type and geometry flags of `m` from its entries.
pub fn analyse_from_scratch(m: &[f32; 16]) -> (Kind, u32) {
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
            // CROSS3(cp, m, m+4); SUB_3V(cp, cp, m+8)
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

/// `analyse_from_flags`: the type of `m` given that its flags are accurate.
fn analyse_from_flags(m: &[f32; 16], flags: u32) -> Kind {
    if test_flags(flags, 0) {
        Kind::Identity
    } else if test_flags(
        flags,
        FLAG_TRANSLATION | FLAG_UNIFORM_SCALE | FLAG_GENERAL_SCALE,
    ) {
        if m[10] == 1.0 && m[14] == 0.0 {
            Kind::NoRot2d
        } else {
            Kind::NoRot3d
        }
    } else if test_flags(flags, FLAGS_3D) {
        if m[8] == 0.0 && m[9] == 0.0 && m[2] == 0.0 && m[6] == 0.0 && m[10] == 1.0 && m[14] == 0.0
        {
            Kind::Kind2d
        } else {
            Kind::Kind3d
        }
    } else if m[4] == 0.0
        && m[12] == 0.0
        && m[1] == 0.0
        && m[13] == 0.0
        && m[2] == 0.0
        && m[6] == 0.0
        && m[3] == 0.0
        && m[7] == 0.0
        && m[11] == -1.0
        && m[15] == 0.0
    {
        Kind::Perspective
    } else {
        Kind::General
    }
}

/// `inv_mat_tab[type]`: the inverse by the algorithm of the matrix type.
fn invert(m: &[f32; 16], kind: Kind, flags: u32) -> Option<[f32; 16]> {
    match kind {
        Kind::General | Kind::Perspective => invert_general(m),
        Kind::Identity => Some(IDENTITY),
        Kind::NoRot3d => invert_3d_no_rot(m, flags),
        Kind::NoRot2d => invert_2d_no_rot(m, flags),
        Kind::Kind2d | Kind::Kind3d => invert_3d(m, flags),
    }
}

/// The inverse of a matrix analysed from scratch (a matrix without history).
pub fn inverse_from_scratch(m: &[f32; 16]) -> [f32; 16] {
    let (kind, flags) = analyse_from_scratch(m);
    invert(m, kind, flags).unwrap_or(IDENTITY)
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
    if !test_flags(flags, FLAGS_ANGLE_PRESERVING) {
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
        // Pure translation.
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
            let p = mul(&m, &inverse_from_scratch(&m));
            for (i, v) in p.iter().enumerate() {
                assert!((v - IDENTITY[i]).abs() < 1e-5, "{m:?}: {p:?}");
            }
        }
        assert_eq!(analyse_from_scratch(&t(0.0, 0.0, -5.0)).0, Kind::NoRot3d);
    }

    /// p_inverse.out: scale(1.1, 1.7, 0.9) then translate after an earlier rotation on the
    /// same stack top is inverted by the 3D path, inv[0] = 0.909090817 (1/1.1 = 0.909090877).
    #[test]
    fn sticky_rotation_flag_selects_the_3d_inverse() {
        let mut m = GlMatrix::new();
        m.rotate(33.0, 0.2, 0.5, -0.7);
        m.analyse();
        m.set_identity();
        m.scale(1.1, 1.7, 0.9);
        m.translate(0.3, 0.4, 0.5);
        m.analyse();
        assert_eq!(m.kind(), Kind::Kind3d);
        assert_eq!(m.inverse()[0], f32::from_bits(0x3f68_ba2d));
        let mut fresh = GlMatrix::new();
        fresh.scale(1.1, 1.7, 0.9);
        fresh.translate(0.3, 0.4, 0.5);
        fresh.analyse();
        assert_eq!(fresh.kind(), Kind::NoRot3d);
        assert_eq!(fresh.inverse()[0], 1.0f32 / 1.1);
        assert!(!m.is_length_preserving());
    }

    #[test]
    fn load_resets_the_flags_and_analysis_finds_them() {
        let mut m = GlMatrix::new();
        m.rotate(10.0, 0.0, 0.0, 1.0);
        m.load(&IDENTITY);
        m.analyse();
        assert_eq!(m.kind(), Kind::Identity);
        assert!(m.is_length_preserving());
    }
}
