//! The committed references: `conformance/references/<case>.png` (llvmpipe's image), `<case>.txt`
//! (llvmpipe's stdout) and `manifest.json` (renderer string, GL version, Mesa version, date).

use image::RgbaImage;
use std::fs;
use std::path::{Path, PathBuf};

pub fn references_dir(root: &Path) -> PathBuf {
    root.join("conformance").join("references")
}

/// One committed reference.
#[derive(Clone, Debug)]
pub struct Reference {
    pub image: Option<RgbaImage>,
    pub text: String,
}

/// Loads the committed reference of `case`, or `None` when it has none (no `.txt`).
pub fn load(dir: &Path, case: &str) -> Result<Option<Reference>, String> {
    let txt = dir.join(format!("{case}.txt"));
    let Ok(text) = fs::read_to_string(&txt) else {
        return Ok(None);
    };
    let png = dir.join(format!("{case}.png"));
    let image = if png.exists() {
        Some(
            image::open(&png)
                .map_err(|e| format!("{}: {e}", png.display()))?
                .to_rgba8(),
        )
    } else {
        None
    };
    Ok(Some(Reference { image, text }))
}

/// Writes the reference of `case` (removing a stale PNG when the case no longer writes an image).
pub fn store(dir: &Path, case: &str, image: Option<&RgbaImage>, text: &str) -> Result<(), String> {
    fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let png = dir.join(format!("{case}.png"));
    match image {
        Some(img) => img
            .save(&png)
            .map_err(|e| format!("{}: {e}", png.display()))?,
        None => {
            let _ = fs::remove_file(&png);
        }
    }
    let txt = dir.join(format!("{case}.txt"));
    fs::write(&txt, text).map_err(|e| format!("{}: {e}", txt.display()))
}

/// Whether a live llvmpipe run reproduces the committed reference exactly.
pub fn matches(reference: &Reference, image: Option<&RgbaImage>, text: &str) -> bool {
    reference.text == text
        && match (&reference.image, image) {
            (None, None) => true,
            (Some(a), Some(b)) => a == b,
            _ => false,
        }
}

/// What manifest.json records.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Manifest {
    pub renderer: String,
    pub gl_version: String,
    pub mesa_version: String,
    pub generated_utc: String,
    pub cases: Vec<String>,
}

fn json_str(s: &str) -> String {
    let mut o = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            '\n' => o.push_str("\\n"),
            c if (c as u32) < 0x20 => o.push_str(&format!("\\u{:04x}", c as u32)),
            c => o.push(c),
        }
    }
    o.push('"');
    o
}

impl Manifest {
    pub fn to_json(&self) -> String {
        let cases: Vec<String> = self
            .cases
            .iter()
            .map(|c| format!("    {}", json_str(c)))
            .collect();
        format!(
            "{{\n  \"renderer\": {},\n  \"gl_version\": {},\n  \"mesa_version\": {},\n  \"generated_utc\": {},\n  \"driver_env\": \"GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=0\",\n  \"cases\": [\n{}\n  ]\n}}\n",
            json_str(&self.renderer),
            json_str(&self.gl_version),
            json_str(&self.mesa_version),
            json_str(&self.generated_utc),
            cases.join(",\n")
        )
    }

    /// Reads the fields this module writes (a minimal reader for our own format).
    pub fn parse(text: &str) -> Manifest {
        let field = |k: &str| -> String {
            let key = format!("\"{k}\": \"");
            text.find(&key)
                .and_then(|i| {
                    let rest = &text[i + key.len()..];
                    rest.find('"').map(|j| rest[..j].replace("\\\\", "\\"))
                })
                .unwrap_or_default()
        };
        let cases = text
            .find("\"cases\": [")
            .map(|i| {
                let rest = &text[i + 10..];
                let end = rest.find(']').unwrap_or(rest.len());
                rest[..end]
                    .split(',')
                    .map(|s| s.trim().trim_matches('"').to_owned())
                    .filter(|s| !s.is_empty())
                    .collect()
            })
            .unwrap_or_default();
        Manifest {
            renderer: field("renderer"),
            gl_version: field("gl_version"),
            mesa_version: field("mesa_version"),
            generated_utc: field("generated_utc"),
            cases,
        }
    }

    pub fn load(dir: &Path) -> Option<Manifest> {
        fs::read_to_string(dir.join("manifest.json"))
            .ok()
            .map(|t| Manifest::parse(&t))
    }

    pub fn store(&self, dir: &Path) -> Result<(), String> {
        fs::write(dir.join("manifest.json"), self.to_json())
            .map_err(|e| format!("manifest.json: {e}"))
    }
}

/// The Mesa version in a GL_VERSION string such as "4.5 (Compatibility Profile) Mesa 22.3.6".
pub fn mesa_version_of(gl_version: &str) -> Option<String> {
    let i = gl_version.find("Mesa ")?;
    gl_version[i + 5..]
        .split_whitespace()
        .next()
        .map(str::to_owned)
}

/// Current UTC time as `YYYY-MM-DDTHH:MM:SSZ`.
pub fn utc_now() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    let (days, rem) = (secs / 86400, secs % 86400);
    // Civil-from-days (Howard Hinnant's algorithm).
    let z = days as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn manifest_round_trips() {
        let m = Manifest {
            renderer: "llvmpipe (LLVM 15.0.6, 256 bits)".into(),
            gl_version: "4.5 (Compatibility Profile) Mesa 22.3.6".into(),
            mesa_version: "22.3.6".into(),
            generated_utc: "2026-12-14T01:00:00Z".into(),
            cases: vec!["a".into(), "b".into()],
        };
        assert_eq!(Manifest::parse(&m.to_json()), m);
        assert_eq!(mesa_version_of(&m.gl_version).as_deref(), Some("22.3.6"));
        assert_eq!(utc_now().len(), 20);
    }
}
