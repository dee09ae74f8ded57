//! Render options (what the command line sets) and the parsers for their text forms.

use crate::camera::CameraRequest;
use crate::light::LightSpec;
use crate::{err, Result};
use glam::Vec3;

/// How polygons are shaded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shade {
    /// glShadeModel(GL_FLAT); meshes without normals get face normals.
    Flat,
    /// glShadeModel(GL_SMOOTH) (Gouraud); meshes without normals get averaged normals.
    Smooth,
    /// glShadeModel(GL_PHONG_WIN): per-pixel lighting.
    Phong,
}

/// `--camera eye,target,up`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LookAt {
    pub eye: Vec3,
    pub target: Vec3,
    pub up: Vec3,
}

/// Everything that shapes one render besides the scene.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderOptions {
    pub width: u32,
    pub height: u32,
    pub shade: Shade,
    pub lights: Vec<LightSpec>,
    /// GL_LIGHT_MODEL_AMBIENT; `None` keeps GL's (0.2, 0.2, 0.2, 1).
    pub ambient: Option<[f32; 4]>,
    /// `--camera`, `--camera-index`, `--auto-frame`, `--fov`.
    pub camera: CameraRequest,
    /// glClearColor.
    pub background: [f32; 4],
    /// `--two-side`: every material drawn as doubleSided (no culling, two-sided lighting).
    pub two_side: bool,
    /// GL_LIGHT_MODEL_LOCAL_VIEWER.
    pub local_viewer: bool,
    /// GL_LIGHT_MODEL_COLOR_CONTROL = GL_SEPARATE_SPECULAR_COLOR.
    pub separate_specular: bool,
    /// Supersampling factor: render at N×N times the pixels, then average each N×N block.
    pub ssaa: u32,
    /// Accumulation-buffer antialiasing: N jittered frames summed by glAccum (1: off).
    pub accum: u32,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            width: 800,
            height: 600,
            shade: Shade::Smooth,
            lights: Vec::new(),
            ambient: None,
            camera: CameraRequest::default(),
            background: [0.06, 0.06, 0.08, 1.0],
            two_side: false,
            local_viewer: false,
            separate_specular: false,
            ssaa: 1,
            accum: 1,
        }
    }
}

/// Largest width or height accepted.
pub const MAX_SIZE: u32 = 8192;

/// Parses `WxH`.
pub fn parse_size(s: &str) -> Result<(u32, u32)> {
    let bad = || err!("--size '{s}': expected WxH with 1 <= W, H <= {MAX_SIZE}, e.g. 800x600");
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    if w == 0 || h == 0 || w > MAX_SIZE || h > MAX_SIZE {
        return Err(bad());
    }
    Ok((w, h))
}

fn numbers(s: &str, what: &str, n: &[usize]) -> Result<Vec<f32>> {
    let v: std::result::Result<Vec<f32>, _> =
        s.split(',').map(|x| x.trim().parse::<f32>()).collect();
    match v {
        Ok(v) if n.contains(&v.len()) && v.iter().all(|x| x.is_finite()) => Ok(v),
        _ => Err(err!(
            "{what} '{s}': expected {} comma-separated numbers",
            n.iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(" or ")
        )),
    }
}

/// Parses `r,g,b` or `r,g,b,a` (components in [0, 1]; alpha defaults to 1), or a single grey `v`.
pub fn parse_color(s: &str, what: &str) -> Result<[f32; 4]> {
    let v = numbers(s, what, &[1, 3, 4])?;
    Ok(match v.len() {
        1 => [v[0], v[0], v[0], 1.0],
        3 => [v[0], v[1], v[2], 1.0],
        _ => [v[0], v[1], v[2], v[3]],
    })
}

/// Parses `ex,ey,ez,tx,ty,tz[,ux,uy,uz]` (up defaults to +y).
pub fn parse_camera(s: &str) -> Result<LookAt> {
    let v = numbers(s, "--camera", &[6, 9])?;
    let eye = Vec3::new(v[0], v[1], v[2]);
    let target = Vec3::new(v[3], v[4], v[5]);
    let up = if v.len() == 9 {
        Vec3::new(v[6], v[7], v[8])
    } else {
        Vec3::Y
    };
    if (target - eye).length() == 0.0 || up.cross(target - eye).length() < 1e-6 {
        return Err(err!(
            "--camera '{s}': eye equals target, or up is parallel to the view direction"
        ));
    }
    Ok(LookAt { eye, target, up })
}

/// Largest `--ssaa` factor.
pub const MAX_SSAA: u32 = 8;

/// Largest supersampled buffer, in pixels (512 MiB of colour and depth).
pub const MAX_SSAA_PIXELS: u64 = 1 << 26;

/// Checks that `--ssaa n` at `w`×`h` fits in [`MAX_SSAA_PIXELS`].
pub fn check_ssaa(n: u32, w: u32, h: u32) -> Result<()> {
    let px = (w as u64 * n as u64) * (h as u64 * n as u64);
    if n > 1 && px > MAX_SSAA_PIXELS {
        return Err(err!(
            "--ssaa {n} at {w}x{h} needs a {}x{} buffer ({} Mpixels); at most {} Mpixels fit",
            w * n,
            h * n,
            px >> 20,
            MAX_SSAA_PIXELS >> 20
        ));
    }
    Ok(())
}

/// Parses a vertical field of view in degrees, in (0, 180), into radians.
pub fn parse_fov(s: &str) -> Result<f32> {
    match s.trim().parse::<f32>() {
        Ok(v) if v > 0.0 && v < 180.0 => Ok(v.to_radians()),
        _ => Err(err!("--fov '{s}': expected degrees in (0, 180), e.g. 45")),
    }
}

/// Parses `flat`, `smooth` (or `gouraud`), `phong`.
pub fn parse_shade(s: &str) -> Result<Shade> {
    match s {
        "flat" => Ok(Shade::Flat),
        "smooth" | "gouraud" => Ok(Shade::Smooth),
        "phong" => Ok(Shade::Phong),
        _ => Err(err!("--shade '{s}': expected flat, smooth or phong")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parsers() {
        assert_eq!(parse_size("640x480").unwrap(), (640, 480));
        assert!(
            parse_size("0x10").is_err()
                && parse_size("640").is_err()
                && parse_size("9000x10").is_err()
        );
        assert_eq!(parse_color("0.5", "c").unwrap(), [0.5, 0.5, 0.5, 1.0]);
        assert_eq!(parse_color("1,0,0", "c").unwrap(), [1.0, 0.0, 0.0, 1.0]);
        assert!(parse_color("1,0", "c").is_err() && parse_color("a,b,c", "c").is_err());
        let c = parse_camera("0,0,5,0,0,0").unwrap();
        assert_eq!((c.eye, c.up), (Vec3::new(0.0, 0.0, 5.0), Vec3::Y));
        assert!(parse_camera("0,5,0,0,0,0,0,1,0").is_err());
        assert_eq!(parse_shade("gouraud").unwrap(), Shade::Smooth);
        assert!(parse_shade("toon").is_err());
    }
}
