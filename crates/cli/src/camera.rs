//! View and projection (OpenGL 2.1 §2.11, glFrustum / glOrtho): glTF cameras (checked, their
//! clip planes narrowed to the scene), `--camera`, `--camera-index`, and framing the scene's
//! bounds (`--auto-frame`, the default without a camera).

use crate::asset::CameraProjection;
use crate::scene::CameraInstance;
use crate::{err, Result};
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

/// Depth along the view axis of the bounds' centre, and the radius with a margin.
fn axial(view: &Mat4, b: &Bounds) -> (f32, f32) {
    (-view.transform_point3(b.center()).z, b.radius() * 1.05)
}

/// Near and far planes that hold the bounding sphere seen through `view` (far/near at most
/// 1000, so a 24-bit depth buffer keeps about 14 bits at the far plane).
pub fn clip_planes(view: &Mat4, b: &Bounds) -> (f32, f32) {
    let (zc, r) = axial(view, b);
    let far = (zc + r).max(1e-2 * r);
    let near = (zc - r).max(far * 1e-3);
    (near, far)
}

/// A file camera's planes narrowed to the bounding sphere where it lies inside them: nothing
/// is clipped that was not, and the depth buffer's range covers the scene only.
pub fn fit_planes(near: f32, far: f32, view: &Mat4, b: &Bounds) -> (f32, f32) {
    let (zc, r) = axial(view, b);
    let (n, f) = (near.max(zc - r), far.min(zc + r));
    if f > n && f.is_finite() {
        (n, f)
    } else if far.is_finite() {
        (near, far)
    } else {
        (near, near * 1e4)
    }
}

/// Default vertical field of view for `--camera` and framing: 40°.
pub const DEFAULT_YFOV: f32 = 40.0 * std::f32::consts::PI / 180.0;

/// A perspective camera looking at `target` from `eye` with vertical field of view `yfov`.
pub fn look_at(eye: Vec3, target: Vec3, up: Vec3, b: &Bounds, yfov: f32) -> Camera {
    let view = Mat4::look_at_rh(eye, target, up);
    let (znear, zfar) = clip_planes(&view, b);
    Camera {
        view,
        projection: Projection::Perspective { yfov, znear, zfar },
    }
}

/// A camera framing the bounds: looking at their centre from the front, a little above and to
/// the right (direction (0.3, 0.35, 1)), far enough for the bounding sphere to fit the image.
pub fn frame(b: &Bounds, aspect: f32, yfov: f32) -> Camera {
    let half = 0.5 * yfov;
    // The narrower of the two fields of view decides.
    let half_min = if aspect < 1.0 {
        (half.tan() * aspect).atan()
    } else {
        half
    };
    let dist = b.radius() / half_min.sin() * 1.05;
    let dir = Vec3::new(0.3, 0.35, 1.0).normalize();
    let c = b.center();
    look_at(c + dir * dist, c, Vec3::Y, b, yfov)
}

/// How the camera is chosen (`--camera`, `--camera-index`, `--auto-frame`, `--fov`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CameraRequest {
    pub look_at: Option<crate::options::LookAt>,
    pub index: Option<usize>,
    pub auto_frame: bool,
    /// Vertical field of view in radians (auto-framing, `--camera` and perspective file
    /// cameras).
    pub yfov: Option<f32>,
}

/// The camera a render uses and a line saying which (for `--verbose`).
#[derive(Clone, Debug, PartialEq)]
pub struct Chosen {
    pub camera: Camera,
    pub description: String,
}

/// The view and projection of a file camera, or an error naming it when the camera cannot
/// project (glTF 2.0 §5.12–5.14: yfov in (0, π), znear > 0, zfar > znear, xmag/ymag ≠ 0) or its
/// node's transform is not invertible.
pub fn from_instance(c: &CameraInstance, yfov_override: Option<f32>) -> Result<Camera> {
    let bad = |what: String| {
        err!(
            "{}: {what}; choose another with --camera-index or frame the scene with --auto-frame",
            c.label
        )
    };
    let projection = match c.projection {
        CameraProjection::Perspective {
            yfov,
            aspect,
            znear,
            zfar,
        } => {
            if !(yfov.is_finite() && yfov > 0.0 && yfov < std::f32::consts::PI) {
                return Err(bad(format!("yfov {yfov} is not in (0, π)")));
            }
            if !(znear.is_finite() && znear > 0.0) {
                return Err(bad(format!("znear {znear} is not > 0")));
            }
            if let Some(f) = zfar {
                if f.is_nan() || f <= znear {
                    return Err(bad(format!("zfar {f} is not > znear {znear}")));
                }
            }
            if let Some(a) = aspect {
                if !(a.is_finite() && a > 0.0) {
                    return Err(bad(format!("aspectRatio {a} is not > 0")));
                }
            }
            Projection::Perspective {
                yfov: yfov_override.unwrap_or(yfov),
                znear,
                zfar: zfar.unwrap_or(f32::INFINITY),
            }
        }
        CameraProjection::Orthographic {
            xmag,
            ymag,
            znear,
            zfar,
        } => {
            for (n, v) in [("xmag", xmag), ("ymag", ymag)] {
                if !(v.is_finite() && v != 0.0) {
                    return Err(bad(format!("{n} {v} is not a non-zero number")));
                }
            }
            if !(znear.is_finite() && znear >= 0.0) {
                return Err(bad(format!("znear {znear} is not >= 0")));
            }
            if !(zfar.is_finite() && zfar > znear) {
                return Err(bad(format!("zfar {zfar} is not > znear {znear}")));
            }
            Projection::Orthographic { ymag, znear, zfar }
        }
    };
    let det = c.world.determinant();
    let view = c.world.inverse();
    if !(c.world.is_finite() && det.is_finite() && det.abs() > 1e-30 && view.is_finite()) {
        return Err(bad(
            "its node's world transform is not invertible or not finite".to_string(),
        ));
    }
    Ok(Camera { view, projection })
}

fn v3(v: Vec3) -> String {
    format!("({:.3}, {:.3}, {:.3})", v.x, v.y, v.z)
}

/// Chooses the camera: `--camera`, else `--auto-frame`, else `--camera-index N` or the first
/// camera node, else framing the bounds. `aspect` is the image's width/height.
pub fn choose(
    cameras: &[CameraInstance],
    b: &Bounds,
    req: &CameraRequest,
    aspect: f32,
) -> Result<Chosen> {
    let yfov = req.yfov.unwrap_or(DEFAULT_YFOV);
    if let Some(l) = &req.look_at {
        let camera = look_at(l.eye, l.target, l.up, b, yfov);
        let [.., n, f] = camera.projection.planes(aspect);
        return Ok(Chosen {
            camera,
            description: format!(
                "--camera: eye {} looking at {}, yfov {:.1}°, near {n:.4}, far {f:.4} (fitted to the bounds)",
                v3(l.eye),
                v3(l.target),
                yfov.to_degrees()
            ),
        });
    }
    let index = match (req.auto_frame, req.index) {
        (true, _) => None,
        (false, Some(i)) if i >= cameras.len() => {
            return Err(err!(
                "--camera-index {i}: the scene has {} camera{}{}",
                cameras.len(),
                if cameras.len() == 1 { "" } else { "s" },
                if cameras.is_empty() {
                    String::new()
                } else {
                    format!(" (0-{})", cameras.len() - 1)
                }
            ))
        }
        (false, Some(i)) => Some(i),
        (false, None) => (!cameras.is_empty()).then_some(0),
    };
    let Some(i) = index else {
        let camera = frame(b, aspect, yfov);
        let eye = camera.view.inverse().transform_point3(Vec3::ZERO);
        let [.., n, f] = camera.projection.planes(aspect);
        let why = if req.auto_frame {
            "--auto-frame"
        } else {
            "the file has no camera"
        };
        return Ok(Chosen {
            camera,
            description: format!(
                "auto-framed ({why}): eye {} looking at {}, yfov {:.1}°, near {n:.4}, far {f:.4} (fitted to the bounds)",
                v3(eye),
                v3(b.center()),
                yfov.to_degrees()
            ),
        });
    };
    let inst = &cameras[i];
    let mut camera = from_instance(inst, req.yfov)?;
    let (kind, n0, f0) = match camera.projection {
        Projection::Perspective { yfov, znear, zfar } => (
            format!("perspective, yfov {:.1}°", yfov.to_degrees()),
            znear,
            zfar,
        ),
        Projection::Orthographic { ymag, znear, zfar } => {
            (format!("orthographic, ymag {ymag}"), znear, zfar)
        }
    };
    let (n, f) = fit_planes(n0, f0, &camera.view, b);
    match &mut camera.projection {
        Projection::Perspective { znear, zfar, .. }
        | Projection::Orthographic { znear, zfar, .. } => {
            (*znear, *zfar) = (n, f);
        }
    }
    Ok(Chosen {
        camera,
        description: format!(
            "camera {i} of {}: {} ({kind}, znear {n0} → {n:.4}, zfar {f0} → {f:.4} fitted to the bounds)",
            cameras.len(),
            inst.label
        ),
    })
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
            let cam = frame(&b, aspect, DEFAULT_YFOV);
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

    #[test]
    fn file_planes_narrow_to_the_bounds_only() {
        let mut b = Bounds::empty();
        b.add(Vec3::new(-1.0, -1.0, -1.0));
        b.add(Vec3::new(1.0, 1.0, 1.0));
        // Looking down −z from z = 10, slightly off the centre.
        let view = Mat4::look_at_rh(Vec3::new(0.5, 0.0, 10.0), Vec3::new(0.5, 0.0, 0.0), Vec3::Y);
        let r = b.radius();
        let (n, f) = fit_planes(0.001, 1e7, &view, &b);
        // Every point of the sphere lies between the fitted planes.
        assert!(
            n <= 10.0 - r && f >= 10.0 + r && n > 8.0 && f < 12.0,
            "{n} {f}"
        );
        // Planes already inside the sphere's range are kept (nothing new is clipped or shown).
        assert_eq!(fit_planes(9.5, 10.5, &view, &b), (9.5, 10.5));
        // Scene behind the camera: the file's planes stay.
        let away = Mat4::look_at_rh(
            Vec3::new(0.0, 0.0, 10.0),
            Vec3::new(0.0, 0.0, 20.0),
            Vec3::Y,
        );
        assert_eq!(fit_planes(0.1, 50.0, &away, &b), (0.1, 50.0));
        assert_eq!(fit_planes(0.1, f32::INFINITY, &away, &b), (0.1, 1000.0));
    }
}
