//! Bytes → a validated glTF 2.0 document and its buffers (glTF 2.0 §3.2 assets, §3.6.1
//! buffers, §4.4 GLB). fixedgl resolves buffers itself rather than through `gltf::import` so
//! that every failure names the buffer, a GLB header error says so, and a URI can only reach
//! files inside the glTF file's folder (unless the caller allows more).

use crate::{err, unsupported, Result};
use std::path::{Component, Path, PathBuf};

/// Extensions fixedgl implements (any of them may be in `extensionsRequired`).
pub const IMPLEMENTED_EXTENSIONS: &[&str] = &[
    "KHR_lights_punctual",
    "KHR_materials_emissive_strength",
    "KHR_materials_unlit",
    "KHR_mesh_quantization",
    "KHR_texture_transform",
];

/// Extensions fixedgl reads past: a file may use them (a warning names them); a file that
/// requires them cannot be rendered as meant and is refused.
const IGNORED_EXTENSIONS: &[&str] = &["KHR_materials_variants"];

/// How URIs may be resolved.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UriPolicy {
    /// `--allow-outside-paths`: absolute paths and `..` out of the folder are read too.
    pub allow_outside: bool,
}

/// A document with its buffers' bytes (index i = buffer i).
pub struct Loaded {
    pub document: gltf::Document,
    pub buffers: Vec<Vec<u8>>,
    /// One line each, "warning: …".
    pub warnings: Vec<String>,
    /// The folder relative URIs (images) resolve against, and how.
    pub base: PathBuf,
    pub policy: UriPolicy,
}

/// What the bytes look like.
enum Container<'a> {
    Glb(&'a [u8]),
    Json(&'a [u8]),
}

fn container<'a>(bytes: &'a [u8], name: Option<&Path>) -> Result<Container<'a>> {
    if bytes.starts_with(b"glTF") {
        if bytes.len() < 12 {
            return Err(err!(
                "truncated GLB header: {} bytes where the header needs 12",
                bytes.len()
            ));
        }
        let version = u32::from_le_bytes([bytes[4], bytes[5], bytes[6], bytes[7]]);
        if version != 2 {
            return Err(unsupported!(
                "GLB version {version}: fixedgl reads GLB version 2 (glTF 2.0)"
            ));
        }
        return Ok(Container::Glb(bytes));
    }
    let text = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let first = text.iter().find(|b| !b.is_ascii_whitespace());
    let is_glb_name = name
        .and_then(|p| p.extension())
        .is_some_and(|e| e.eq_ignore_ascii_case("glb"));
    if first == Some(&b'{') {
        return Ok(Container::Json(text));
    }
    if is_glb_name || first.is_some_and(|b| !b.is_ascii()) || first.is_none() {
        let magic: String = bytes
            .iter()
            .take(4)
            .map(|&b| {
                if b.is_ascii_graphic() {
                    (b as char).to_string()
                } else {
                    format!("\\x{b:02X}")
                }
            })
            .collect();
        return Err(err!(
            "not a GLB file: bad magic '{magic}' (a .glb starts with 'glTF', a .gltf with '{{')"
        ));
    }
    Ok(Container::Json(text))
}

/// Parses the JSON chunk, checking `asset.version` before the glTF 2.0 schema.
fn parse_json(json: &[u8]) -> Result<gltf::json::Root> {
    let value: serde_json::Value =
        serde_json::from_slice(json).map_err(|e| err!("invalid glTF JSON: {e}"))?;
    let version = value
        .get("asset")
        .and_then(|a| a.get("version"))
        .and_then(|v| v.as_str());
    match version {
        None => return Err(err!("invalid glTF: asset.version is missing")),
        Some(v) if v.split('.').next() != Some("2") => {
            return Err(unsupported!(
                "glTF version {v}: fixedgl reads glTF 2.0 files"
            ))
        }
        Some(_) => {}
    }
    if let Some(min) = value
        .get("asset")
        .and_then(|a| a.get("minVersion"))
        .and_then(|v| v.as_str())
    {
        if min != "2.0" {
            return Err(unsupported!(
                "the file needs glTF {min} (asset.minVersion); fixedgl reads glTF 2.0"
            ));
        }
    }
    serde_json::from_value(value).map_err(|e| err!("invalid glTF JSON: {e}"))
}

/// The required extensions fixedgl does not implement → exit status 3; used-but-unknown
/// extensions → one warning.
fn check_extensions(root: &gltf::json::Root, warnings: &mut Vec<String>) -> Result<()> {
    let missing: Vec<&str> = root
        .extensions_required
        .iter()
        .map(String::as_str)
        .filter(|e| !IMPLEMENTED_EXTENSIONS.contains(e))
        .collect();
    if !missing.is_empty() {
        return Err(unsupported!(
            "the file requires {} {}, which fixedgl does not implement (exit status 3; implemented: {})",
            if missing.len() == 1 { "extension" } else { "extensions" },
            missing.join(", "),
            IMPLEMENTED_EXTENSIONS.join(", ")
        ));
    }
    let ignored: Vec<&str> = root
        .extensions_used
        .iter()
        .map(String::as_str)
        .filter(|e| !IMPLEMENTED_EXTENSIONS.contains(e))
        .collect();
    if !ignored.is_empty() {
        let known = ignored.iter().all(|e| IGNORED_EXTENSIONS.contains(e));
        warnings.push(format!(
            "warning: ignoring extension{} {}{}",
            if ignored.len() == 1 { "" } else { "s" },
            ignored.join(", "),
            if known {
                ""
            } else {
                " (not implemented by fixedgl)"
            }
        ));
    }
    Ok(())
}

/// Index checks the `gltf` crate's validation relies on before it looks an index up.
fn precheck(root: &gltf::json::Root) -> Result<()> {
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, prim) in mesh.primitives.iter().enumerate() {
            for (sem, acc) in &prim.attributes {
                if acc.value() >= root.accessors.len() {
                    let name = match sem {
                        gltf::json::validation::Checked::Valid(s) => s.to_string(),
                        _ => "an attribute".into(),
                    };
                    return Err(err!(
                        "invalid glTF: meshes[{m}].primitives[{p}].attributes.{name}: accessor {} does not exist ({} accessors)",
                        acc.value(),
                        root.accessors.len()
                    ));
                }
            }
        }
    }
    Ok(())
}

/// The `gltf` crate's validation, without the checks fixedgl handles itself: required
/// extensions (checked before) and POSITION's `min`/`max` (fixedgl computes bounds).
fn validate(root: &gltf::json::Root) -> Result<()> {
    use gltf::json::validation::Validate;
    let mut errors: Vec<(String, String)> = Vec::new();
    root.validate(root, gltf::json::Path::new, &mut |path, e| {
        let p = path().to_string();
        if p.starts_with("extensionsRequired")
            || (p.contains(".attributes[\"POSITION\"].m") || p.contains(".attributes.POSITION.m"))
        {
            return;
        }
        errors.push((p, e.to_string()));
    });
    if errors.is_empty() {
        return Ok(());
    }
    let mut s = "invalid glTF:".to_string();
    for (p, e) in errors.iter().take(3) {
        s += &format!(" {p}: {e};");
    }
    s.pop();
    if errors.len() > 3 {
        s += &format!(" (and {} more)", errors.len() - 3);
    }
    Err(err!("{s}"))
}

/// Loads a document from memory. `name` is the file's path (for the GLB check and as the
/// base for relative URIs); `None` resolves URIs against the current directory.
pub fn load(bytes: &[u8], name: Option<&Path>, policy: UriPolicy) -> Result<Loaded> {
    let mut warnings = Vec::new();
    let (root, blob) = match container(bytes, name)? {
        Container::Glb(b) => {
            let glb = gltf::binary::Glb::from_slice(b).map_err(|e| match e {
                gltf::Error::Binary(e) => err!("invalid or truncated GLB: {e}"),
                e => err!("invalid or truncated GLB: {e}"),
            })?;
            let root = parse_json(&glb.json)?;
            (root, glb.bin.map(|b| b.into_owned()))
        }
        Container::Json(j) => (parse_json(j)?, None),
    };
    check_extensions(&root, &mut warnings)?;
    precheck(&root)?;
    validate(&root)?;
    let document = gltf::Document::from_json_without_validation(root);
    let base = name
        .and_then(|p| p.parent())
        .map(|p| {
            if p.as_os_str().is_empty() {
                Path::new(".")
            } else {
                p
            }
        })
        .unwrap_or(Path::new("."));
    let mut buffers = Vec::new();
    let mut blob = blob;
    for b in document.buffers() {
        let what = match b.name() {
            Some(n) => format!("buffer {} '{n}'", b.index()),
            None => format!("buffer {}", b.index()),
        };
        let mut data = match b.source() {
            gltf::buffer::Source::Bin => blob.take().ok_or_else(|| {
                err!("{what}: refers to the GLB binary chunk, but the file has none")
            })?,
            gltf::buffer::Source::Uri(uri) => read_uri(uri, base, policy, &what)?,
        };
        if data.len() < b.length() {
            return Err(err!(
                "{what}: byteLength is {} but it holds {} bytes",
                b.length(),
                data.len()
            ));
        }
        data.truncate(b.length());
        buffers.push(data);
    }
    Ok(Loaded {
        document,
        buffers,
        warnings,
        base: base.to_path_buf(),
        policy,
    })
}

/// Reads a buffer or image URI: a `data:` URI, or a relative path resolved against `base`.
pub fn read_uri(uri: &str, base: &Path, policy: UriPolicy, what: &str) -> Result<Vec<u8>> {
    if let Some(rest) = uri.strip_prefix("data:") {
        return decode_data_uri(rest).map_err(|e| err!("{what}: malformed data URI: {e}"));
    }
    let path = resolve_path(uri, base, policy, what)?;
    std::fs::read(&path).map_err(|e| err!("{what}: cannot read '{uri}': {e}"))
}

/// The file a relative URI names, refused (unless `policy.allow_outside`) when it is absolute,
/// has a scheme, or leads out of `base` (through `..` or a symbolic link).
pub fn resolve_path(uri: &str, base: &Path, policy: UriPolicy, what: &str) -> Result<PathBuf> {
    let decoded = percent_decode(uri.as_bytes())
        .ok()
        .and_then(|b| String::from_utf8(b).ok())
        .ok_or_else(|| err!("{what}: URI '{uri}' is not valid percent-encoded UTF-8"))?;
    let scheme = decoded
        .split_once(':')
        .is_some_and(|(s, _)| s.len() > 1 && !s.contains(['/', '\\']));
    if scheme {
        return Err(err!(
            "{what}: URI '{uri}' has a scheme; fixedgl reads relative file paths and data: URIs only"
        ));
    }
    let rel = Path::new(&decoded);
    let outside = || {
        err!("{what}: URI '{uri}' leads outside the glTF file's folder (give --allow-outside-paths to read it)")
    };
    let mut depth = 0i64;
    let mut lexical_escape = false;
    for c in rel.components() {
        match c {
            Component::ParentDir => depth -= 1,
            Component::Normal(_) => depth += 1,
            _ => {}
        }
        lexical_escape |= depth < 0;
    }
    if (rel.is_absolute() || rel.has_root() || lexical_escape) && !policy.allow_outside {
        return Err(outside());
    }
    let path = base.join(rel);
    if !path.is_file() {
        return Err(err!("{what}: '{uri}' does not exist"));
    }
    if !policy.allow_outside {
        // A symbolic link inside the folder may still lead out of it.
        let canon_base = base.canonicalize().map_err(|e| err!("{what}: {e}"))?;
        let canon = path.canonicalize().map_err(|e| err!("{what}: {e}"))?;
        if !canon.starts_with(&canon_base) {
            return Err(outside());
        }
    }
    Ok(path)
}

fn percent_decode(s: &[u8]) -> std::result::Result<Vec<u8>, String> {
    let mut out = Vec::with_capacity(s.len());
    let mut i = 0;
    while i < s.len() {
        if s[i] == b'%' {
            let hex = s
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("bad percent escape at byte {i}"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(s[i]);
            i += 1;
        }
    }
    Ok(out)
}

/// Decodes the part of a data URI after `data:`: `[mediatype][;base64],payload`.
pub fn decode_data_uri(rest: &str) -> std::result::Result<Vec<u8>, String> {
    let (header, payload) = rest
        .split_once(',')
        .ok_or_else(|| "no ',' after the media type".to_string())?;
    if header.ends_with(";base64") {
        base64_decode(payload)
    } else {
        percent_decode(payload.as_bytes())
    }
}

/// Standard base64 (RFC 4648 §4); padding optional, whitespace refused.
pub fn base64_decode(s: &str) -> std::result::Result<Vec<u8>, String> {
    let b = s.as_bytes();
    let body = b.strip_suffix(b"==").or(b.strip_suffix(b"=")).unwrap_or(b);
    if body.len() % 4 == 1 {
        return Err(format!(
            "base64 payload of {} characters is truncated",
            b.len()
        ));
    }
    let mut out = Vec::with_capacity(body.len() / 4 * 3 + 3);
    let mut acc: u32 = 0;
    let mut bits = 0;
    for (i, &c) in body.iter().enumerate() {
        let v = match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' => 62,
            b'/' => 63,
            _ => {
                return Err(format!(
                    "invalid base64 character {:?} at offset {i}",
                    c as char
                ))
            }
        };
        acc = (acc << 6) | v as u32;
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
            acc &= (1 << bits) - 1;
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_round_trips_and_names_bad_characters() {
        assert_eq!(base64_decode("TWFu").unwrap(), b"Man");
        assert_eq!(base64_decode("TWE=").unwrap(), b"Ma");
        assert_eq!(base64_decode("TQ==").unwrap(), b"M");
        assert_eq!(base64_decode("TQ").unwrap(), b"M");
        assert!(base64_decode("TW!u")
            .unwrap_err()
            .contains("'!' at offset 2"));
        assert!(base64_decode("TWFuT").unwrap_err().contains("truncated"));
        assert_eq!(decode_data_uri("text/plain,a%20b").unwrap(), b"a b");
        assert!(decode_data_uri("application/octet-stream;base64").is_err());
    }

    #[test]
    fn glb_headers() {
        let mut glb = b"glTF\x01\0\0\0\x0c\0\0\0".to_vec();
        let e = container(&glb, None).err().unwrap();
        assert!(e.message.contains("GLB version 1"), "{e}");
        assert_eq!(e.code, crate::EXIT_UNSUPPORTED);
        glb[4] = 2;
        assert!(matches!(container(&glb, None), Ok(Container::Glb(_))));
        assert!(container(b"glTF\x02", None)
            .err()
            .unwrap()
            .message
            .contains("truncated GLB header"));
        let e = container(b"GLTF\x02\0\0\0", Some(Path::new("x.glb")))
            .err()
            .unwrap();
        assert!(e.message.contains("bad magic 'GLTF'"), "{e}");
        let e = container(b"\x89PNG\r\n", None).err().unwrap();
        assert!(e.message.contains("bad magic '\\x89PNG'"), "{e}");
        assert!(matches!(
            container(b" \n{\"asset\":{}}", Some(Path::new("x.glb"))),
            Ok(Container::Json(_))
        ));
    }

    #[test]
    fn uris_stay_in_the_folder() {
        let dir = std::env::temp_dir().join(format!("fixedgl-uri-{}", std::process::id()));
        let sub = dir.join("model");
        std::fs::create_dir_all(sub.join("bin")).unwrap();
        std::fs::write(sub.join("bin/a b.bin"), b"x").unwrap();
        std::fs::write(dir.join("secret.bin"), b"s").unwrap();
        let p = UriPolicy::default();
        let all = UriPolicy {
            allow_outside: true,
        };
        assert!(resolve_path("bin/a%20b.bin", &sub, p, "buffer 0").is_ok());
        assert!(resolve_path("bin/../bin/a%20b.bin", &sub, p, "buffer 0").is_ok());
        for bad in ["../secret.bin", "/etc/passwd", "bin/../../secret.bin"] {
            let e = resolve_path(bad, &sub, p, "buffer 0").unwrap_err();
            assert!(
                e.message.contains("outside the glTF file's folder"),
                "{bad}: {e}"
            );
        }
        assert!(resolve_path("../secret.bin", &sub, all, "b").is_ok());
        assert!(resolve_path("/etc/passwd", &sub, all, "b").is_ok());
        let e = resolve_path("file:///etc/passwd", &sub, all, "buffer 0").unwrap_err();
        assert!(e.message.contains("has a scheme"), "{e}");
        #[cfg(unix)]
        {
            let link = sub.join("link.bin");
            let _ = std::fs::remove_file(&link);
            std::os::unix::fs::symlink(dir.join("secret.bin"), &link).unwrap();
            let e = resolve_path("link.bin", &sub, p, "buffer 0").unwrap_err();
            assert!(e.message.contains("outside"), "{e}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
