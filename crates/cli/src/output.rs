//! Image files: the format follows the extension (through `image`; an extension it cannot
//! write is an error), `-` is PNG on stdout, and files are written to a temporary name and
//! renamed so that a failure leaves no partial image.

use crate::{err, Result};
use image::{DynamicImage, ImageFormat, RgbaImage};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Where one image goes.
#[derive(Clone, Debug, PartialEq)]
pub enum Target {
    Stdout,
    File(PathBuf, ImageFormat),
}

/// The formats fixedgl writes, by extension (for messages).
pub const EXTENSIONS: &str = "png, jpg/jpeg, bmp, tga, ppm/pnm";

/// The format for `path`'s extension, or an error naming the extensions accepted.
pub fn format_for(path: &Path) -> Result<ImageFormat> {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    let f = ext.as_deref().and_then(ImageFormat::from_extension);
    match f {
        Some(f) if f.writing_enabled() => Ok(f),
        _ => Err(err!(
            "{}: {} (fixedgl writes {EXTENSIONS})",
            path.display(),
            match ext {
                Some(e) => format!("cannot write '.{e}' images"),
                None => "no extension to choose the image format from".into(),
            }
        )),
    }
}

/// `-` → stdout; anything else → a file in the format of its extension.
pub fn target(path: &Path) -> Result<Target> {
    if path.as_os_str() == "-" {
        return Ok(Target::Stdout);
    }
    Ok(Target::File(path.to_path_buf(), format_for(path)?))
}

/// Encodes the image; formats without alpha (JPEG, PPM) get RGB.
pub fn encode(img: &RgbaImage, format: ImageFormat) -> Result<Vec<u8>> {
    let dynamic = DynamicImage::ImageRgba8(img.clone());
    let converted = match format {
        ImageFormat::Jpeg | ImageFormat::Pnm => DynamicImage::ImageRgb8(dynamic.to_rgb8()),
        _ => dynamic,
    };
    let mut out = std::io::Cursor::new(Vec::new());
    if format == ImageFormat::Pnm {
        // Binary PPM (P6) rather than the encoder's default, PAM.
        use image::codecs::pnm::{PnmEncoder, PnmSubtype, SampleEncoding};
        let rgb = converted.to_rgb8();
        PnmEncoder::new(&mut out)
            .with_subtype(PnmSubtype::Pixmap(SampleEncoding::Binary))
            .encode(
                &rgb.as_raw()[..],
                rgb.width(),
                rgb.height(),
                image::ExtendedColorType::Rgb8,
            )
            .map_err(|e| err!("cannot encode PPM: {e}"))?;
        return Ok(out.into_inner());
    }
    converted
        .write_to(&mut out, format)
        .map_err(|e| err!("cannot encode {format:?}: {e}"))?;
    Ok(out.into_inner())
}

/// Writes the image to the target (files atomically).
pub fn write(img: &RgbaImage, t: &Target) -> Result<()> {
    match t {
        Target::Stdout => {
            let bytes = encode(img, ImageFormat::Png)?;
            let mut o = std::io::stdout().lock();
            o.write_all(&bytes)
                .and_then(|_| o.flush())
                .map_err(|e| err!("cannot write to stdout: {e}"))
        }
        Target::File(path, format) => {
            let bytes = encode(img, *format)?;
            save_atomically(&bytes, path)
        }
    }
}

/// Writes `bytes` to a temporary file beside `path`, then renames it.
fn save_atomically(bytes: &[u8], path: &Path) -> Result<()> {
    let name = path
        .file_name()
        .ok_or_else(|| err!("{}: not a file name", path.display()))?;
    let tmp = path.with_file_name(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let res = std::fs::write(&tmp, bytes)
        .and_then(|_| std::fs::rename(&tmp, path))
        .map_err(|e| err!("cannot write {}: {e}", path.display()));
    if res.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    res
}

/// Frame `i` of `n`: `out_000.png`, `out_001.png`, … (the extension kept).
pub fn frame_path(out: &Path, i: u32, n: u32) -> PathBuf {
    let stem = out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "frame".into());
    let ext = out
        .extension()
        .map(|e| e.to_string_lossy().into_owned())
        .unwrap_or_else(|| "png".into());
    let digits = (n.max(2) - 1).to_string().len().max(3);
    out.with_file_name(format!("{stem}_{i:0digits$}.{ext}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_by_extension() {
        assert_eq!(format_for(Path::new("a.PNG")).unwrap(), ImageFormat::Png);
        assert_eq!(format_for(Path::new("a.jpeg")).unwrap(), ImageFormat::Jpeg);
        assert_eq!(format_for(Path::new("a.jpg")).unwrap(), ImageFormat::Jpeg);
        let e = format_for(Path::new("a.xyz")).unwrap_err();
        assert!(e.message.contains("cannot write '.xyz'"), "{e}");
        assert!(format_for(Path::new("noext")).is_err());
        assert_eq!(target(Path::new("-")).unwrap(), Target::Stdout);
        assert_eq!(
            frame_path(Path::new("d/spin.jpg"), 3, 24),
            PathBuf::from("d/spin_003.jpg")
        );
    }

    #[test]
    fn every_listed_format_encodes() {
        let img = RgbaImage::from_pixel(3, 2, image::Rgba([10, 200, 30, 255]));
        for ext in ["png", "jpg", "bmp", "tga", "ppm"] {
            let f = format_for(Path::new(&format!("x.{ext}"))).unwrap();
            let bytes = encode(&img, f).unwrap();
            let back = image::load_from_memory_with_format(&bytes, f)
                .unwrap()
                .to_rgba8();
            assert_eq!(back.dimensions(), (3, 2), "{ext}");
            let p = back.get_pixel(1, 1).0;
            // JPEG is lossy; the others are exact.
            let tol = if ext == "jpg" { 8 } else { 0 };
            for k in 0..3 {
                assert!(
                    (p[k] as i32 - [10, 200, 30][k]).abs() <= tol,
                    "{ext}: {p:?}"
                );
            }
        }
    }
}
