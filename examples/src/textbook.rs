//! The illumination lecture's worked example: Gouraud intensity interpolation and Phong normal
//! interpolation along a scan line (the incremental form of OpenGL 2.1 §3.5.1's linear
//! interpolation of vertex attributes across a polygon), and the Phong reflection model with
//! R = 2(N·L)N − L evaluated at the interpolated normal.
//!
//! The raster crate exposes no interpolation helper, so this module implements the scan-line
//! scheme itself (along each edge by y, then along the span by x), and [`rasterized_gouraud`]
//! checks it against fixedgl's own rasterizer: the triangle drawn with GL_SMOOTH into a float
//! colour buffer and the pixel centred on p read back.

use glam::Vec3;

/// 2D point (x, y).
pub type P2 = [f32; 2];

/// The x of edge a→b at scan line y, and the weight t of b (value = (1 − t)·a + t·b).
pub fn edge_at(a: P2, b: P2, y: f32) -> (f32, f32) {
    let t = (y - a[1]) / (b[1] - a[1]);
    (a[0] + t * (b[0] - a[0]), t)
}

/// Linear interpolation of a scalar.
pub fn lerp(a: f32, b: f32, t: f32) -> f32 {
    (1.0 - t) * a + t * b
}

/// Linear interpolation of a vector, then renormalized (Phong normal interpolation).
pub fn nlerp(a: Vec3, b: Vec3, t: f32) -> Vec3 {
    ((1.0 - t) * a + t * b).normalize()
}

/// The span weight of a point at x between span ends x4 and x5.
pub fn span_t(x4: f32, x5: f32, x: f32) -> f32 {
    (x - x4) / (x5 - x4)
}

/// Lecture Phong model: I = Ka·Ia + IL·(Kd·max(N·L, 0) + Ks·max(R·V, 0)^ns), R = 2(N·L)N − L.
#[derive(Clone, Copy, Debug)]
pub struct PhongModel {
    pub l: Vec3,
    pub v: Vec3,
    pub ka: f32,
    pub ia: f32,
    pub kd: f32,
    pub ks: f32,
    pub ns: f32,
    pub il: f32,
}

impl PhongModel {
    /// The lecture's constants: L = (0, 0.7, 0.7), V = (0, 0, 1), Ka 0.1, Ia 0.5, Kd 0.5, Ks 0.2,
    /// ns 1, IL 0.6.
    pub fn lecture() -> PhongModel {
        PhongModel {
            l: Vec3::new(0.0, 0.7, 0.7),
            v: Vec3::Z,
            ka: 0.1,
            ia: 0.5,
            kd: 0.5,
            ks: 0.2,
            ns: 1.0,
            il: 0.6,
        }
    }

    pub fn intensity(&self, n: Vec3) -> f32 {
        let nl = n.dot(self.l);
        let r = 2.0 * nl * n - self.l;
        let rv = r.dot(self.v).max(0.0);
        self.ka * self.ia + self.il * (self.kd * nl.max(0.0) + self.ks * rv.powf(self.ns))
    }
}

/// Everything the worked example computes on scan line y = 1.
#[derive(Clone, Copy, Debug)]
pub struct Worked {
    /// Span ends on edges P1P2 and P2P3.
    pub x4: f32,
    pub x5: f32,
    pub i4: f32,
    pub i5: f32,
    pub ip: f32,
    pub n4: Vec3,
    pub n5: Vec3,
    pub np: Vec3,
    pub ip_phong: f32,
}

/// P1 = (1, 2), P2 = (5, 0), P3 = (3, 4); I1..I3 = 0.26, 0.34, 0.43; N1..N3 = (0,1,0), (0,0,1),
/// (0,0.7,0.7); the point p = (3.5, 1). `x5` overrides the span end on P2P3 (the lecture uses
/// x5 = 4; the edge really crosses y = 1 at x = 4.5).
pub fn worked_example(x5_override: Option<f32>) -> Worked {
    let (p1, p2, p3) = ([1.0, 2.0], [5.0, 0.0], [3.0, 4.0]);
    let (i1, i2, i3) = (0.26, 0.34, 0.43);
    let (n1, n2, n3) = (Vec3::Y, Vec3::Z, Vec3::new(0.0, 0.7, 0.7));
    let y = 1.0;
    let (x4, t4) = edge_at(p1, p2, y);
    let (x5_edge, t5) = edge_at(p2, p3, y);
    let x5 = x5_override.unwrap_or(x5_edge);
    let i4 = lerp(i1, i2, t4);
    let i5 = lerp(i2, i3, t5);
    let n4 = nlerp(n1, n2, t4);
    let n5 = nlerp(n2, n3, t5);
    let tp = span_t(x4, x5, 3.5);
    let np = nlerp(n4, n5, tp);
    Worked {
        x4,
        x5,
        i4,
        i5,
        ip: lerp(i4, i5, tp),
        n4,
        n5,
        np,
        ip_phong: PhongModel::lecture().intensity(np),
    }
}

/// Draws P1P2P3 with colours I1..I3 (lighting off, GL_SMOOTH) into a 24×24 float colour
/// buffer whose pixel (14, 4) is centred on p = (3.5, 1) (4 pixels per unit, ortho offset by
/// half a pixel), and returns the red channel there: the rasterizer's interpolated intensity.
pub fn rasterized_gouraud() -> f32 {
    use gl::*;
    let mut ctx = gl::Context::with_format(24, 24, gl::ColorFormat::RgbaF32, 24, 8);
    ctx.clear(GL_COLOR_BUFFER_BIT);
    ctx.matrix_mode(GL_PROJECTION);
    ctx.load_identity();
    let (lo, hi) = (-0.125, -0.125 + 24.0 * 0.25);
    ctx.ortho(lo, hi, lo, hi, -1.0, 1.0);
    ctx.matrix_mode(GL_MODELVIEW);
    ctx.load_identity();
    ctx.shade_model(GL_SMOOTH);
    ctx.begin(GL_TRIANGLES);
    for (p, i) in [([1.0, 2.0], 0.26), ([5.0, 0.0], 0.34), ([3.0, 4.0], 0.43)] {
        ctx.color_3f(i, i, i);
        ctx.vertex_2f(p[0], p[1]);
    }
    ctx.end();
    // glFlush: the triangle may still be waiting to merge with a following glBegin/glEnd.
    ctx.flush();
    ctx.framebuffer().color_at(14, 4)[0]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f32, b: f32, tol: f32) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn lecture_numbers() {
        let w = worked_example(Some(4.0));
        assert_eq!(w.x4, 3.0);
        assert!(close(w.i4, 0.30, 1e-6), "{}", w.i4);
        assert!(close(w.i5, 0.3625, 1e-6), "{}", w.i5);
        assert!(close(w.ip, 0.33, 0.0015), "{}", w.ip);
        assert!((w.n4 - Vec3::new(0.0, 0.707, 0.707)).length() < 1e-3);
        assert!(
            close(w.n5.y, 0.19, 0.005) && close(w.n5.z, 0.98, 0.005),
            "{:?}",
            w.n5
        );
        assert!(
            close(w.np.y, 0.47, 0.005) && close(w.np.z, 0.88, 0.005),
            "{:?}",
            w.np
        );
        assert!(close(w.ip_phong, 0.45, 0.005), "{}", w.ip_phong);
    }

    #[test]
    fn true_edge_crossing() {
        // The edge P2P3 meets y = 1 at x = 4.5, not 4.
        let w = worked_example(None);
        assert_eq!(w.x5, 4.5);
        assert!(close(w.i5, 0.3625, 1e-6));
        assert!(close(w.ip, 0.30 + 0.0625 / 3.0, 1e-6), "{}", w.ip);
        assert!(close(w.ip_phong, 0.45, 0.005), "{}", w.ip_phong);
    }

    #[test]
    fn rasterizer_agrees_with_the_true_span() {
        // The rasterizer interpolates linearly over the triangle: it matches the scan line
        // with the true edge crossing x5 = 4.5 (0.3208), not the lecture's x5 = 4 (0.3313).
        let r = rasterized_gouraud();
        let true_span = worked_example(None).ip;
        assert!(
            close(r, true_span, 1e-5),
            "rasterizer {r}, scan line {true_span}"
        );
    }

    #[test]
    fn vertex_intensities_follow_the_model() {
        // The lecture's I1..I3 come from the same model at N1..N3 (to two decimals, I3 = 0.4246).
        let m = PhongModel::lecture();
        assert!(close(m.intensity(Vec3::Y), 0.26, 1e-6));
        assert!(close(m.intensity(Vec3::Z), 0.344, 1e-6));
        assert!(close(m.intensity(Vec3::new(0.0, 0.7, 0.7)), 0.4246, 1e-4));
    }
}
