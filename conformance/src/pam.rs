//! Reader for the binary PAM (P7) images the cases write: RGB_ALPHA or RGB, MAXVAL 255, top row first.

use image::RgbaImage;

/// Decodes a P7 PAM with DEPTH 3 or 4 and MAXVAL 255 into an RGBA image (alpha 255 for DEPTH 3).
pub fn decode(bytes: &[u8]) -> Result<RgbaImage, String> {
    let end = find(bytes, b"ENDHDR\n").ok_or("PAM: no ENDHDR")?;
    let header = std::str::from_utf8(&bytes[..end]).map_err(|_| "PAM: header is not text")?;
    let mut lines = header.lines();
    if lines.next().map(str::trim) != Some("P7") {
        return Err("PAM: not a P7 file".into());
    }
    let (mut w, mut h, mut depth, mut maxval) = (None, None, None, None);
    for line in lines {
        let mut it = line.split_whitespace();
        let (Some(key), value) = (it.next(), it.next()) else {
            continue;
        };
        let num = || value.and_then(|v| v.parse::<u32>().ok());
        match key {
            "WIDTH" => w = num(),
            "HEIGHT" => h = num(),
            "DEPTH" => depth = num(),
            "MAXVAL" => maxval = num(),
            _ => {}
        }
    }
    let (w, h, depth) = match (w, h, depth) {
        (Some(w), Some(h), Some(d)) => (w, h, d),
        _ => return Err("PAM: WIDTH, HEIGHT or DEPTH missing".into()),
    };
    if maxval != Some(255) || !(depth == 3 || depth == 4) {
        return Err(format!(
            "PAM: unsupported DEPTH {depth} / MAXVAL {maxval:?}"
        ));
    }
    let data = &bytes[end + 7..];
    let need = w as usize * h as usize * depth as usize;
    if data.len() < need {
        return Err(format!(
            "PAM: {} bytes of pixel data, {need} expected",
            data.len()
        ));
    }
    let mut out = Vec::with_capacity(w as usize * h as usize * 4);
    for px in data[..need].chunks_exact(depth as usize) {
        out.extend_from_slice(&px[..3]);
        out.push(if depth == 4 { px[3] } else { 255 });
    }
    RgbaImage::from_raw(w, h, out).ok_or_else(|| "PAM: bad dimensions".into())
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

#[cfg(test)]
mod tests {
    #[test]
    fn decodes_rgba_and_rgb() {
        let mut f =
            b"P7\nWIDTH 2\nHEIGHT 1\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n".to_vec();
        f.extend_from_slice(&[1, 2, 3, 4, 5, 6, 7, 8]);
        let img = super::decode(&f).unwrap();
        assert_eq!(img.get_pixel(1, 0).0, [5, 6, 7, 8]);
        let mut g = b"P7\nWIDTH 1\nHEIGHT 1\nDEPTH 3\nMAXVAL 255\nTUPLTYPE RGB\nENDHDR\n".to_vec();
        g.extend_from_slice(&[9, 8, 7]);
        assert_eq!(super::decode(&g).unwrap().get_pixel(0, 0).0, [9, 8, 7, 255]);
        assert!(super::decode(b"P6\n1 1\n255\n").is_err());
    }
}
