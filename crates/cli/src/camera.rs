//! View and projection (OpenGL 2.1 §2.11, glFrustum / glOrtho): glTF cameras, `--camera`, and
//! framing the scene's bounds when there is no camera.

use glam::{Mat4, Vec3};

/// A projection, in the terms glFrustum/glOrtho take once the image aspect is known.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// Vertical field of view in radians.
    Perspective { yfov: f32, znear: f32, zfar: f32 },
    /// Half height of the view volume (glTF `ymag`); the half width follows the image aspect.
    Orthographic { ymag: f32, znear: f32, zfar: f32 },
}

impl Projection {
    /// glFrustum / glOrtho arguments (left, right, bottom, top, near, far) for `aspect` = w/h.
    pub fn planes(&self, aspect: f32) -> [f64; 6] {
        let (t, n, f) = match *self {
            Projection::Perspective { yfov, znear, zfar } => {
                ((znear * (0.5 * yfov).tan()), znear, zfar)
            }
            Projection::Orthographic { ymag, znear, zfar } => (ymag, znear, zfar),
        };
        let r = t * aspect;
        [-r as f64, r as f64, -t as f64, t as f64, n as f64, f as f64]
    }
}

/// A camera: world → eye matrix plus projection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub view: Mat4,
    pub projection: Projection,
}

/// Axis-aligned bounds in world coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    pub min: Vec3,
    pub max: Vec3,
}

impl Bounds {
    /// Empty bounds (min > max).
    pub fn empty() -> Bounds {
        Bounds {
            min: Vec3::splat(f32::INFINITY),
            max: Vec3::splat(f32::NEG_INFINITY),
        }
    }
    pub fn add(&mut self, p: Vec3) {
        self.min = self.min.min(p);
        self.max = self.max.max(p);
    }
    pub fn is_empty(&self) -> bool {
        self.min.x > self.max.x
    }
    pub fn center(&self) -> Vec3 {
        if self.is_empty() {
            Vec3::ZERO
        } else {
            0.5 * (self.min + self.max)
        }
    }
    /// Radius of the bounding sphere around [`Bounds::center`] (at least a tiny positive value).
    pub fn radius(&self) -> f32 {
        if self.is_empty() {
            1.0
        } else {
            (0.5 * (self.max - self.min).length()).max(1e-3)
        }
    }
}

/// Near and far planes that hold the bounding sphere seen from `eye`.
pub fn clip_planes(eye: Vec3, b: &Bounds) -> (f32, f32) {
    let d = (eye - b.center()).length();
    let r = b.radius();
    let far = d + 1.5 * r;
    let near = (d - 1.5 * r).max(far * 1e-3);
    (near, far)
}

/// Default vertical field of view for `--camera` and framing: 40°.
pub const DEFAULT_YFOV: f32 = 40.0 * std::f32::consts::PI / 180.0;

/// A perspective camera looking at `target` from `eye`.
pub fn look_at(eye: Vec3, target: Vec3, up: Vec3, b: &Bounds) -> Camera {
    let (znear, zfar) = clip_planes(eye, b);
    Camera {
        view: Mat4::look_at_rh(eye, target, up),
        projection: Projection::Perspective {
            yfov: DEFAULT_YFOV,
            znear,
            zfar,
        },
    }
}

/// A camera framing the bounds: looking at their centre from the front, a little above and to
/// the right (direction (0.3, 0.35, 1)), far enough for the bounding sphere to fit the image.
pub fn frame(b: &Bounds, aspect: f32) -> Camera {
    let half = 0.5 * DEFAULT_YFOV;
    // The narrower of the two fields of view decides.
    let half_min = if aspect < 1.0 {
        (half.tan() * aspect).atan()
    } else {
        half
    };
    let dist = b.radius() / half_min.sin() * 1.05;
    let dir = Vec3::new(0.3, 0.35, 1.0).normalize();
    let c = b.center();
    look_at(c + dir * dist, c, Vec3::Y, b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frustum_planes_follow_aspect() {
        let p = Projection::Perspective {
            yfov: std::f32::consts::FRAC_PI_2,
            znear: 1.0,
            zfar: 10.0,
        };
        let [l, r, b, t, n, f] = p.planes(2.0);
        assert!((t - 1.0).abs() < 1e-6 && (b + 1.0).abs() < 1e-6);
        assert!((r - 2.0).abs() < 1e-6 && (l + 2.0).abs() < 1e-6);
        assert_eq!((n, f), (1.0, 10.0));
        let o = Projection::Orthographic {
            ymag: 3.0,
            znear: 0.5,
            zfar: 9.0,
        };
        assert_eq!(o.planes(1.0), [-3.0, 3.0, -3.0, 3.0, 0.5, 9.0]);
    }

    #[test]
    fn framing_keeps_the_sphere_inside() {
        let mut b = Bounds::empty();
        b.add(Vec3::new(-1.0, -1.0, -1.0));
        b.add(Vec3::new(3.0, 1.0, 1.0));
        for aspect in [0.5, 1.0, 2.0] {
            let cam = frame(&b, aspect);
            let eye_c = cam.view.transform_point3(b.center());
            // The centre is straight ahead.
            assert!(eye_c.x.abs() < 1e-4 && eye_c.y.abs() < 1e-4 && eye_c.z < 0.0);
            let Projection::Perspective { yfov, znear, zfar } = cam.projection else {
                panic!()
            };
            let d = -eye_c.z;
            let r = b.radius();
            assert!(znear < d - r && zfar > d + r);
            // Sphere's angular radius fits both half-fovs.
            let ang = (r / d).asin();
            let hx = ((0.5 * yfov).tan() * aspect).atan();
            assert!(ang <= 0.5 * yfov + 1e-5 && ang <= hx + 1e-5);
        }
    }
}
