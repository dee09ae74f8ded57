//! Fog (GL 2.1 §3.10) as Mesa 22.3.6 llvmpipe computes it: the parameters of the fixed-function
//! fragment program (`prog_statevars.c` STATE_FOG_PARAMS_OPTIMIZED), gallivm's `exp2`, and the
//! vertex stage's fog coordinate (`ffvertex_prog.c` build_fog). The fragment-side factor and
//! blend are part of the [`super::texenv::TexEnvProgram`]. Evidence: docs/mesa-findings.md,
//! "Fog".

/// GL_FOG_MODE.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FogMode {
    Linear,
    Exp,
    Exp2,
}

/// The fog state the fragment program reads (glFog; fog enabled).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fog {
    pub mode: FogMode,
    pub start: f32,
    pub end: f32,
    pub density: f32,
    /// GL_FOG_COLOR as given to glFog (the program clamps it to [0, 1]; alpha is unused).
    pub color: [f32; 4],
}

impl Default for Fog {
    /// The GL defaults (EXP, start 0, end 1, density 1, colour 0).
    fn default() -> Self {
        Fog {
            mode: FogMode::Exp,
            start: 0.0,
            end: 1.0,
            density: 1.0,
            color: [0.0; 4],
        }
    }
}

/// `gl_FogParamsOptimizedMESA` (`prog_statevars.c:588`): p0 = −1/(end − start) (1 when
/// end == start), p1 = end·−p0, p2 = density·log2(e) and p3 = density/√ln 2, the last two
/// multiplied in double precision.
#[allow(clippy::excessive_precision)]
pub fn fog_params(start: f32, end: f32, density: f32) -> [f32; 4] {
    let p0 = if end == start {
        1.0
    } else {
        -1.0f32 / (end - start)
    };
    [
        p0,
        end * -p0,
        (density as f64 * std::f64::consts::LOG2_E) as f32,
        (density as f64 * 1.201122408786449815) as f32,
    ]
}

/// gallivm `lp_build_exp2` (`lp_bld_arit.c:3231`): x clamped to [−126.99999, 128], split into
/// floor and fraction, 2^floor built from the exponent bits, the fraction through a degree-5
/// polynomial evaluated with fused multiply-adds (`lp_build_polynomial`).
#[allow(clippy::excessive_precision)]
pub fn exp2(x: f32) -> f32 {
    // lp_build_exp2's coefficients, rounded to f32 as gallivm does.
    const C: [f32; 6] = [
        1.0,
        0.693153073200168932794,
        0.240153617044375388211,
        0.0558263180532956664775,
        0.00898934009049466391101,
        0.00187757667519147912699,
    ];
    let x = x.clamp(-126.99999, 128.0);
    let ip = x.floor();
    let fp = x - ip;
    let e = ((ip as i32).wrapping_add(127)).wrapping_shl(23);
    let expip = f32::from_bits(e as u32);
    let x2 = fp * fp;
    let odd = x2.mul_add(C[5], C[3]);
    let even = x2.mul_add(C[4], C[2]);
    let odd = x2.mul_add(odd, C[1]);
    let even = x2.mul_add(even, C[0]);
    expip * odd.mul_add(fp, even)
}

/// GL_FOG_COORD_SRC with GL_FOG_DISTANCE_MODE_NV: where the vertex's fog coordinate comes
/// from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FogCoordSource {
    /// GL_FOG_COORD: |glFogCoord| (immediate or array).
    FogCoord,
    /// GL_FRAGMENT_DEPTH with GL_EYE_PLANE_ABSOLUTE_NV (the default): |z_eye|.
    DepthAbs,
    /// GL_FRAGMENT_DEPTH with GL_EYE_PLANE: z_eye, signed.
    DepthSigned,
    /// GL_FRAGMENT_DEPTH with GL_EYE_RADIAL_NV: the eye distance √(z² + y² + x²).
    DepthRadial,
}

/// Eye z as the vertex program's DP4 with modelview row 2 computes it, lowered w first:
/// `((w·m14 + z·m10) + y·m6) + x·m2`. `mv` is column-major (glGetFloatv order).
pub fn eye_z_dp4(mv: &[f32; 16], obj: [f32; 4]) -> f32 {
    let [x, y, z, w] = obj;
    ((w * mv[14] + z * mv[10]) + y * mv[6]) + x * mv[2]
}

/// Row `r` of the eye position in the MUL/MAD form the vertex program uses when it builds
/// the whole eye position: `((x·m[r] + y·m[4+r]) + z·m[8+r]) + w·m[12+r]`.
pub fn eye_mad(mv: &[f32; 16], obj: [f32; 4], r: usize) -> f32 {
    let [x, y, z, w] = obj;
    ((x * mv[r] + y * mv[4 + r]) + z * mv[8 + r]) + w * mv[12 + r]
}

/// The per-vertex fog coordinate (`ffvertex_prog.c:1388`). `attr` is the vertex's
/// glFogCoord; `eye_pos_computed` says the vertex program already builds the full eye
/// position (lighting in eye space, e.g. a positional light, or eye-space texgen), in which
/// case eye z is taken from it in MAD form instead of the DP4. Eye z is not divided by the
/// eye w. The radial distance is `sqrtf((z·z + y·y) + x·x)` of the MAD-form eye position
/// (RSQ then RCP, which NIR turns into one square root).
pub fn vertex_fog_coord(
    src: FogCoordSource,
    mv: &[f32; 16],
    obj: [f32; 4],
    eye_pos_computed: bool,
    attr: f32,
) -> f32 {
    match src {
        FogCoordSource::FogCoord => attr.abs(),
        FogCoordSource::DepthRadial => {
            let ex = eye_mad(mv, obj, 0);
            let ey = eye_mad(mv, obj, 1);
            let ez = eye_mad(mv, obj, 2);
            ((ez * ez + ey * ey) + ex * ex).sqrt()
        }
        FogCoordSource::DepthAbs | FogCoordSource::DepthSigned => {
            let ez = if eye_pos_computed {
                eye_mad(mv, obj, 2)
            } else {
                eye_z_dp4(mv, obj)
            };
            if src == FogCoordSource::DepthAbs {
                ez.abs()
            } else {
                ez
            }
        }
    }
}
