//! The GLU functions the ported cases use, with the float/double arithmetic of Mesa GLU 9
//! (`src/libutil/project.c`: gluOrtho2D, gluPerspective, gluLookAt; `src/libutil/quad.c`: gluSphere with
//! the default quadric: GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, no texture coordinates). GLU is a client library
//! issuing ordinary GL calls, so a port issues the same calls through the Rust API.

use super::harness::Case;
use gl::*;

/// GLU's `__glPi`/`PI`, 3.14159265358979323846, which rounds to this double.
const GLU_PI: f64 = std::f64::consts::PI;

/// gluOrtho2D.
pub fn ortho_2d(c: &mut Case, left: f64, right: f64, bottom: f64, top: f64) {
    c.ortho(left, right, bottom, top, -1.0, 1.0);
}

/// gluPerspective: the matrix built in double and multiplied with glMultMatrixd.
pub fn perspective(c: &mut Case, fovy: f64, aspect: f64, z_near: f64, z_far: f64) {
    let radians = fovy / 2.0 * GLU_PI / 180.0;
    let delta_z = z_far - z_near;
    let sine = radians.sin();
    if delta_z == 0.0 || sine == 0.0 || aspect == 0.0 {
        return;
    }
    let cotangent = radians.cos() / sine;
    let mut m = [0f64; 16];
    for i in 0..4 {
        m[i * 5] = 1.0;
    }
    m[0] = cotangent / aspect;
    m[5] = cotangent;
    m[10] = -(z_far + z_near) / delta_z;
    m[11] = -1.0;
    m[14] = -2.0 * z_near * z_far / delta_z;
    m[15] = 0.0;
    c.mult_matrix_d(&m);
}

/// project.c normalize(): float components, the length through double sqrt, stored as float.
fn normalize(v: &mut [f32; 3]) {
    let r = f64::from(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() as f32;
    if r == 0.0 {
        return;
    }
    v[0] /= r;
    v[1] /= r;
    v[2] /= r;
}

fn cross(v1: &[f32; 3], v2: &[f32; 3]) -> [f32; 3] {
    [
        v1[1] * v2[2] - v1[2] * v2[1],
        v1[2] * v2[0] - v1[0] * v2[2],
        v1[0] * v2[1] - v1[1] * v2[0],
    ]
}

/// gluLookAt: float basis, glMultMatrixf, then glTranslated(-eye).
#[allow(clippy::too_many_arguments)]
pub fn look_at(
    c: &mut Case,
    eyex: f64,
    eyey: f64,
    eyez: f64,
    centerx: f64,
    centery: f64,
    centerz: f64,
    upx: f64,
    upy: f64,
    upz: f64,
) {
    let mut forward = [
        (centerx - eyex) as f32,
        (centery - eyey) as f32,
        (centerz - eyez) as f32,
    ];
    let up = [upx as f32, upy as f32, upz as f32];
    normalize(&mut forward);
    let mut side = cross(&forward, &up);
    normalize(&mut side);
    let up = cross(&side, &forward);
    let mut m = [0f32; 16];
    for i in 0..4 {
        m[i * 5] = 1.0;
    }
    // m[col][row] in GLU's notation is m[col * 4 + row] here.
    m[0] = side[0];
    m[4] = side[1];
    m[8] = side[2];
    m[1] = up[0];
    m[5] = up[1];
    m[9] = up[2];
    m[2] = -forward[0];
    m[6] = -forward[1];
    m[10] = -forward[2];
    c.mult_matrix_f(&m);
    c.translate_d(-eyex, -eyey, -eyez);
}

/// gluSphere(quadric, radius, slices, stacks) with the default quadric state.
pub fn sphere(c: &mut Case, radius: f64, slices: i32, stacks: i32) {
    const CACHE_SIZE: i32 = 240;
    let slices = slices.min(CACHE_SIZE - 1);
    let stacks = stacks.min(CACHE_SIZE - 1);
    if slices < 2 || stacks < 1 || radius < 0.0 {
        return;
    }
    let (ns, nt) = (slices as usize, stacks as usize);
    let mut sin1a = vec![0f32; ns + 1];
    let mut cos1a = vec![0f32; ns + 1];
    let mut sin1b = vec![0f32; nt + 1];
    let mut cos1b = vec![0f32; nt + 1];
    let mut sin2b = vec![0f32; nt + 1];
    let mut cos2b = vec![0f32; nt + 1];
    for i in 0..ns {
        // `angle` is a GLfloat; SIN/COS are the double sin/cos.
        let angle = (2.0 * GLU_PI * i as f64 / f64::from(slices)) as f32;
        sin1a[i] = f64::from(angle).sin() as f32;
        cos1a[i] = f64::from(angle).cos() as f32;
    }
    for j in 0..=nt {
        let angle = (GLU_PI * j as f64 / f64::from(stacks)) as f32;
        sin2b[j] = f64::from(angle).sin() as f32;
        cos2b[j] = f64::from(angle).cos() as f32;
        sin1b[j] = (radius * f64::from(angle).sin()) as f32;
        cos1b[j] = (radius * f64::from(angle).cos()) as f32;
    }
    sin1b[0] = 0.0;
    sin1b[nt] = 0.0;
    sin1a[ns] = sin1a[0];
    cos1a[ns] = cos1a[0];
    // GLU_SMOOTH: cache 2a is cache 1a.
    let (sin2a, cos2a) = (sin1a.clone(), cos1a.clone());

    // Low end (j == 0) as a fan.
    let sintemp2 = sin1b[1];
    let z_high = cos1b[1];
    let (sintemp3, costemp3) = (sin2b[1], cos2b[1]);
    c.normal_3f(sin2a[0] * sin2b[0], cos2a[0] * sin2b[0], cos2b[0]);
    c.begin(GL_TRIANGLE_FAN);
    c.vertex_3f(0.0, 0.0, radius as f32);
    for i in (0..=ns).rev() {
        c.normal_3f(sin2a[i] * sintemp3, cos2a[i] * sintemp3, costemp3);
        c.vertex_3f(sintemp2 * sin1a[i], sintemp2 * cos1a[i], z_high);
    }
    c.end();

    // High end (j == stacks-1) as a fan; GLU indexes cache 2a with `stacks` here.
    let sintemp2 = sin1b[nt - 1];
    let z_high = cos1b[nt - 1];
    let (sintemp3, costemp3) = (sin2b[nt - 1], cos2b[nt - 1]);
    c.normal_3f(sin2a[nt] * sin2b[nt], cos2a[nt] * sin2b[nt], cos2b[nt]);
    c.begin(GL_TRIANGLE_FAN);
    c.vertex_3f(0.0, 0.0, -radius as f32);
    for i in 0..=ns {
        c.normal_3f(sin2a[i] * sintemp3, cos2a[i] * sintemp3, costemp3);
        c.vertex_3f(sintemp2 * sin1a[i], sintemp2 * cos1a[i], z_high);
    }
    c.end();

    for j in 1..nt - 1 {
        let z_low = cos1b[j];
        let z_high = cos1b[j + 1];
        let sintemp1 = sin1b[j];
        let sintemp2 = sin1b[j + 1];
        let (sintemp3, costemp3) = (sin2b[j + 1], cos2b[j + 1]);
        let (sintemp4, costemp4) = (sin2b[j], cos2b[j]);
        c.begin(GL_QUAD_STRIP);
        for i in 0..=ns {
            c.normal_3f(sin2a[i] * sintemp3, cos2a[i] * sintemp3, costemp3);
            c.vertex_3f(sintemp2 * sin1a[i], sintemp2 * cos1a[i], z_high);
            c.normal_3f(sin2a[i] * sintemp4, cos2a[i] * sintemp4, costemp4);
            c.vertex_3f(sintemp1 * sin1a[i], sintemp1 * cos1a[i], z_low);
        }
        c.end();
    }
}
