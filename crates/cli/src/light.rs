//! Lights: `KHR_lights_punctual` and the `--light` option → GL lights (OpenGL 2.1 §2.14.1,
//! glLight, table 2.10). The formulas are in `docs/gltf-mapping.md` §Lights.

use crate::{err, Result};
use glam::{Mat4, Vec3};

/// GL_MAX_LIGHTS.
pub const MAX_LIGHTS: usize = 8;

/// One GL light's parameters. `position` and `spot_direction` are in world coordinates
/// (given to glLight with the view matrix on the modelview stack) unless `eye_space`.
#[derive(Clone, Debug, PartialEq)]
pub struct GlLight {
    /// Where it came from (glTF light name, "--light 2", …), for messages.
    pub name: String,
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    /// GL_POSITION: w = 0 directional, w = 1 positional.
    pub position: [f32; 4],
    pub spot_direction: [f32; 3],
    pub spot_exponent: f32,
    /// GL_SPOT_CUTOFF: 180 (no spot) or [0, 90].
    pub spot_cutoff: f32,
    /// GL_CONSTANT/LINEAR/QUADRATIC_ATTENUATION.
    pub attenuation: [f32; 3],
    /// Position and direction are eye coordinates (set with an identity modelview).
    pub eye_space: bool,
}

impl GlLight {
    /// A white light with GL's defaults otherwise (LIGHT0's values, table 6.10).
    pub fn white(name: impl Into<String>, position: [f32; 4]) -> GlLight {
        GlLight {
            name: name.into(),
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: [1.0, 1.0, 1.0, 1.0],
            specular: [1.0, 1.0, 1.0, 1.0],
            position,
            spot_direction: [0.0, 0.0, -1.0],
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: [1.0, 0.0, 0.0],
            eye_space: false,
        }
    }

    /// GL's default LIGHT0: a white directional light along the eye's −z ("headlight").
    pub fn gl_default_light0() -> GlLight {
        GlLight {
            eye_space: true,
            ..GlLight::white("GL default LIGHT0 (headlight)", [0.0, 0.0, 1.0, 0.0])
        }
    }
}

/// Spot exponent for a glTF spot: the one that halves cosᵉ halfway between the inner and
/// outer cone angles, `e = ln(1/2) / ln(cos((inner + outer)/2))`, clamped to [0, 128].
pub fn spot_exponent(inner: f32, outer: f32) -> f32 {
    let mid = 0.5 * (inner.max(0.0) + outer.max(0.0));
    let c = mid.cos();
    if !(c > 0.0 && c < 1.0) {
        return if c >= 1.0 { 0.0 } else { 128.0 };
    }
    (0.5f32.ln() / c.ln()).clamp(0.0, 128.0)
}

/// What kind of punctual light (KHR_lights_punctual `type`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Punctual {
    Directional,
    Point,
    Spot { inner: f32, outer: f32 },
}

/// Maps one KHR_lights_punctual light placed by `world` (the node's world matrix) to GL.
/// The light shines along the node's −z.
pub fn from_punctual(
    name: String,
    kind: Punctual,
    color: [f32; 3],
    intensity: f32,
    world: &Mat4,
) -> GlLight {
    let pos = world.transform_point3(Vec3::ZERO);
    let dir = world.transform_vector3(Vec3::NEG_Z).normalize_or_zero();
    let mut l = GlLight::white(name, [pos.x, pos.y, pos.z, 1.0]);
    let i = intensity.max(0.0);
    match kind {
        Punctual::Directional => {
            let s = i.min(1.0);
            l.diffuse = [color[0] * s, color[1] * s, color[2] * s, 1.0];
            l.position = [-dir.x, -dir.y, -dir.z, 0.0];
        }
        Punctual::Point | Punctual::Spot { .. } => {
            l.diffuse = [color[0], color[1], color[2], 1.0];
            if i > 0.0 {
                l.attenuation = [1.0, 0.0, 1.0 / i];
            } else {
                l.diffuse = [0.0, 0.0, 0.0, 1.0];
            }
            if let Punctual::Spot { inner, outer } = kind {
                l.spot_direction = dir.to_array();
                l.spot_cutoff = outer.to_degrees().clamp(0.0, 90.0);
                l.spot_exponent = spot_exponent(inner, outer);
            }
        }
    }
    l.specular = l.diffuse;
    l
}

/// A `--light` option: an added light, or (with `N@`) a replacement for light N.
#[derive(Clone, Debug, PartialEq)]
pub struct LightSpec {
    /// `Some(n)`: override the scene's light n (0-based).
    pub replace: Option<usize>,
    pub light: GlLight,
}

fn floats(s: &str, n: &[usize], what: &str) -> Result<Vec<f32>> {
    let v: std::result::Result<Vec<f32>, _> =
        s.split(',').map(|x| x.trim().parse::<f32>()).collect();
    match v {
        Ok(v) if n.contains(&v.len()) && v.iter().all(|x| x.is_finite()) => Ok(v),
        _ => Err(err!(
            "{what}: expected {} comma-separated numbers, got '{s}'",
            n.iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(" or ")
        )),
    }
}

fn rgba(v: &[f32]) -> [f32; 4] {
    [v[0], v[1], v[2], if v.len() > 3 { v[3] } else { 1.0 }]
}

/// Parses `[N@]x,y,z,w[;key=values…]` (keys: color, diffuse, specular, ambient, att=kc,kl,kq,
/// spot=dx,dy,dz, exponent=e, cutoff=c, eye). `index` names the light in messages.
pub fn parse_light_spec(s: &str, index: usize) -> Result<LightSpec> {
    let ctx = format!("--light '{s}'");
    let mut parts = s.split(';');
    let mut head = parts.next().unwrap_or("").trim();
    let mut replace = None;
    if let Some((n, rest)) = head.split_once('@') {
        let n: usize = n
            .trim()
            .parse()
            .map_err(|_| err!("{ctx}: '{n}@' must be a light number"))?;
        if n >= MAX_LIGHTS {
            return Err(err!(
                "{ctx}: light number {n} is out of range (GL has {MAX_LIGHTS} lights, 0-7)"
            ));
        }
        replace = Some(n);
        head = rest.trim();
    }
    let p = floats(head, &[3, 4], &format!("{ctx}: position"))?;
    let w = if p.len() == 4 { p[3] } else { 1.0 };
    let mut l = GlLight::white(format!("--light {index}"), [p[0], p[1], p[2], w]);
    for kv in parts {
        let kv = kv.trim();
        if kv.is_empty() {
            continue;
        }
        if kv == "eye" {
            l.eye_space = true;
            continue;
        }
        let (k, v) = kv
            .split_once('=')
            .ok_or_else(|| err!("{ctx}: '{kv}' is not key=value"))?;
        let kctx = format!("{ctx}: {k}");
        match k.trim() {
            "color" => {
                let c = rgba(&floats(v, &[3, 4], &kctx)?);
                l.diffuse = c;
                l.specular = c;
            }
            "diffuse" => l.diffuse = rgba(&floats(v, &[3, 4], &kctx)?),
            "specular" => l.specular = rgba(&floats(v, &[3, 4], &kctx)?),
            "ambient" => l.ambient = rgba(&floats(v, &[3, 4], &kctx)?),
            "att" => {
                let a = floats(v, &[3], &kctx)?;
                if a.iter().any(|x| *x < 0.0) {
                    return Err(err!("{kctx}: attenuation factors must be >= 0"));
                }
                l.attenuation = [a[0], a[1], a[2]];
            }
            "spot" => {
                let d = floats(v, &[3], &kctx)?;
                l.spot_direction = [d[0], d[1], d[2]];
                if l.spot_cutoff == 180.0 {
                    l.spot_cutoff = 45.0;
                }
            }
            "exponent" => {
                let e = floats(v, &[1], &kctx)?[0];
                if !(0.0..=128.0).contains(&e) {
                    return Err(err!("{kctx}: spot exponent must be in [0, 128]"));
                }
                l.spot_exponent = e;
            }
            "cutoff" => {
                let c = floats(v, &[1], &kctx)?[0];
                if !((0.0..=90.0).contains(&c) || c == 180.0) {
                    return Err(err!("{kctx}: spot cutoff must be in [0, 90] or 180"));
                }
                l.spot_cutoff = c;
            }
            other => {
                return Err(err!(
                    "{ctx}: unknown key '{other}' (color, diffuse, specular, ambient, att, spot, exponent, cutoff, eye)"
                ))
            }
        }
    }
    Ok(LightSpec { replace, light: l })
}

/// Applies the `--light` specs to the scene's lights and keeps at most eight. Returns the
/// lights kept and, if any were dropped, a warning naming the kept and the dropped ones.
pub fn combine(scene: Vec<GlLight>, specs: &[LightSpec]) -> Result<(Vec<GlLight>, Option<String>)> {
    let mut lights = scene;
    let mut added = Vec::new();
    for s in specs {
        match s.replace {
            Some(n) if n < lights.len() => lights[n] = s.light.clone(),
            Some(n) => {
                return Err(err!(
                "--light {n}@…: the scene has {} light(s), so there is no light {n} to override",
                lights.len()
            ))
            }
            None => added.push(s.light.clone()),
        }
    }
    // Command-line lights are kept before scene lights; past eight, the last ones are dropped.
    let total = lights.len() + added.len();
    let mut warning = None;
    if total > MAX_LIGHTS {
        let keep_scene = MAX_LIGHTS.saturating_sub(added.len());
        let mut dropped: Vec<String> = lights[keep_scene..]
            .iter()
            .map(|l| l.name.clone())
            .collect();
        dropped.extend(added.iter().skip(MAX_LIGHTS).map(|l| l.name.clone()));
        lights.truncate(keep_scene);
        added.truncate(MAX_LIGHTS);
        let mut kept: Vec<String> = lights.iter().map(|l| l.name.clone()).collect();
        kept.extend(added.iter().map(|l| l.name.clone()));
        warning = Some(format!(
            "warning: {total} lights but GL has {MAX_LIGHTS}: keeping {}; dropping {}",
            kept.join(", "),
            dropped.join(", ")
        ));
    }
    lights.extend(added);
    Ok((lights, warning))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_light_gets_quadratic_attenuation() {
        let w = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0));
        let l = from_punctual("p".into(), Punctual::Point, [1.0, 0.5, 0.25], 4.0, &w);
        assert_eq!(l.position, [1.0, 2.0, 3.0, 1.0]);
        assert_eq!(l.attenuation, [1.0, 0.0, 0.25]);
        assert_eq!(l.diffuse, [1.0, 0.5, 0.25, 1.0]);
        assert_eq!(l.specular, l.diffuse);
        assert_eq!(l.spot_cutoff, 180.0);
    }

    #[test]
    fn directional_light_points_back_along_minus_z() {
        // Rotate −z onto −y: the light shines down, so GL's position is (0, 1, 0, 0).
        let w = Mat4::from_rotation_x(-std::f32::consts::FRAC_PI_2);
        let l = from_punctual("d".into(), Punctual::Directional, [1.0; 3], 3.0, &w);
        assert!((l.position[1] - 1.0).abs() < 1e-6 && l.position[3] == 0.0);
        assert!(l.position[0].abs() < 1e-6 && l.position[2].abs() < 1e-6);
        // Intensity above 1 is clamped for directional lights.
        assert_eq!(l.diffuse, [1.0, 1.0, 1.0, 1.0]);
        assert_eq!(l.attenuation, [1.0, 0.0, 0.0]);
    }

    #[test]
    fn spot_cutoff_and_exponent() {
        let outer = 30f32.to_radians();
        let inner = 10f32.to_radians();
        let l = from_punctual(
            "s".into(),
            Punctual::Spot { inner, outer },
            [1.0; 3],
            1.0,
            &Mat4::IDENTITY,
        );
        assert!((l.spot_cutoff - 30.0).abs() < 1e-4);
        assert_eq!(l.spot_direction, [0.0, 0.0, -1.0]);
        // cos(20°)^e = 1/2.
        let e = l.spot_exponent;
        assert!(
            (20f32.to_radians().cos().powf(e) - 0.5).abs() < 1e-5,
            "e = {e}"
        );
        assert!((e - 11.1).abs() < 0.1);
        // glTF defaults (inner 0, outer π/4): e for 22.5°.
        assert!((spot_exponent(0.0, std::f32::consts::FRAC_PI_4) - 8.7).abs() < 0.1);
        assert_eq!(spot_exponent(0.0, 0.0), 0.0);
    }

    #[test]
    fn light_spec_parsing() {
        let s = parse_light_spec(
            "2@1,2,3,0;color=1,0,0;att=1,0.5,0.25;spot=0,-1,0;exponent=10;cutoff=20",
            0,
        )
        .unwrap();
        assert_eq!(s.replace, Some(2));
        assert_eq!(s.light.position, [1.0, 2.0, 3.0, 0.0]);
        assert_eq!(s.light.diffuse, [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(s.light.attenuation, [1.0, 0.5, 0.25]);
        assert_eq!(s.light.spot_direction, [0.0, -1.0, 0.0]);
        assert_eq!((s.light.spot_exponent, s.light.spot_cutoff), (10.0, 20.0));
        let p = parse_light_spec("0,5,5", 1).unwrap();
        assert_eq!((p.replace, p.light.position), (None, [0.0, 5.0, 5.0, 1.0]));
        assert!(parse_light_spec("1,2", 0)
            .unwrap_err()
            .message
            .contains("position"));
        assert!(parse_light_spec("9@1,2,3", 0).is_err());
        assert!(parse_light_spec("1,2,3;cutoff=120", 0).is_err());
        assert!(parse_light_spec("1,2,3;bogus=1", 0)
            .unwrap_err()
            .message
            .contains("unknown key"));
    }

    #[test]
    fn at_most_eight_lights() {
        let scene: Vec<GlLight> = (0..9)
            .map(|i| GlLight::white(format!("s{i}"), [0.0, 0.0, 1.0, 0.0]))
            .collect();
        let extra = parse_light_spec("1,1,1", 0).unwrap();
        let (kept, warn) = combine(scene, &[extra]).unwrap();
        assert_eq!(kept.len(), 8);
        assert_eq!(kept[7].name, "--light 0");
        let w = warn.unwrap();
        assert!(
            w.contains("10 lights") && w.contains("dropping s7, s8"),
            "{w}"
        );
        let (kept, warn) = combine(
            vec![GlLight::white("a", [0.0; 4])],
            &[parse_light_spec("0@1,1,1", 0).unwrap()],
        )
        .unwrap();
        assert_eq!(
            (kept.len(), kept[0].name.as_str(), warn),
            (1, "--light 0", None)
        );
        assert!(combine(vec![], &[parse_light_spec("3@1,1,1", 0).unwrap()]).is_err());
    }
}
