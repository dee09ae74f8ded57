//! raster::texture's format choice and its upload / read-back conversions against values
//! recorded from Mesa 22.3.6 llvmpipe by the probes in docs/probes/texture-sampling/:
//! * probe_choose.out: the component sizes for every GL 1.5 internal format × upload
//!   format × type (3808 accepted combinations);
//! * probe_convert.out: stored values of 8-bit, 16-bit and float uploads into every sized
//!   format, glGetTexImage as GL_UNSIGNED_BYTE and GL_FLOAT, and depth uploads/read-backs;
//! * probe_formats.out, probe_unsized.out: the sizes tables of FINDINGS §4;
//! * probe_misc.out: float depth uploads read back as GL_UNSIGNED_INT.

use raster::texture::{choose_format, BaseFormat, Format, Image, Source};
use std::path::PathBuf;

fn probe(name: &str) -> String {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../docs/probes/texture-sampling")
        .join(name);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn hex(s: &str) -> u32 {
    u32::from_str_radix(s.trim_start_matches("0x"), 16).unwrap()
}

const GL_RGBA: u32 = 0x1908;
const GL_UNSIGNED_BYTE: u32 = 0x1401;
const GL_UNSIGNED_SHORT: u32 = 0x1403;
const GL_UNSIGNED_INT: u32 = 0x1405;
const GL_FLOAT: u32 = 0x1406;
const GL_DEPTH_COMPONENT: u32 = 0x1902;

fn sizes_of(f: Format) -> [u32; 7] {
    let s = f.sizes();
    [
        s.red,
        s.green,
        s.blue,
        s.alpha,
        s.luminance,
        s.intensity,
        s.depth,
    ]
}

#[test]
fn format_choice_matches_mesa_for_every_format_and_type() {
    let text = probe("probe_choose.out");
    let mut checked = 0;
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let p: Vec<&str> = line.split_whitespace().collect();
        if hex(p[12]) != 0 {
            continue; // a GL error: the gl crate's business
        }
        let (i, f, t) = (hex(p[0]), hex(p[1]), hex(p[2]));
        let want: Vec<u32> = p[4..11].iter().map(|v| v.parse().unwrap()).collect();
        let got = choose_format(i, f, t).unwrap_or_else(|| panic!("no format for {line}"));
        assert_eq!(sizes_of(got).to_vec(), want, "{line}: chose {got:?}");
        checked += 1;
    }
    assert_eq!(checked, 3808);
}

#[test]
fn sizes_match_probe_formats_and_probe_unsized() {
    // probe_formats.out: "<name> <ifmt> | R G B A L I D | ..." for 8-bit RGBA uploads
    let text = probe("probe_formats.out");
    let mut n = 0;
    for line in text.lines().skip(1) {
        let p: Vec<&str> = line.split_whitespace().collect();
        let want: Vec<u32> = p[3..10].iter().map(|v| v.parse().unwrap()).collect();
        let f = choose_format(hex(p[1]), GL_RGBA, GL_UNSIGNED_BYTE).unwrap();
        assert_eq!(sizes_of(f).to_vec(), want, "{line}");
        n += 1;
    }
    assert_eq!(n, 42);
    // probe_unsized.out: the type-dependent choices (internal format, format, type in words)
    let enums = |s: &str| -> u32 {
        match s {
            "RGB" => 0x1907,
            "RGBA" => 0x1908,
            "BGRA" => 0x80E1,
            "LUMINANCE" => 0x1909,
            "ALPHA" => 0x1906,
            "LUMINANCE_ALPHA" => 0x190A,
            "INTENSITY" => 0x8049,
            "RGBA8" => 0x8058,
            "DEPTH_COMPONENT" => 0x1902,
            "DEPTH_COMPONENT16" => 0x81A5,
            "DEPTH_COMPONENT24" => 0x81A6,
            "DEPTH_COMPONENT32" => 0x81A7,
            "UNSIGNED_BYTE" => 0x1401,
            "UNSIGNED_SHORT" => 0x1403,
            "UNSIGNED_INT" => 0x1405,
            "FLOAT" => 0x1406,
            "UNSIGNED_SHORT_5_6_5" => 0x8363,
            "UNSIGNED_BYTE_3_3_2" => 0x8032,
            "UNSIGNED_SHORT_4_4_4_4" => 0x8033,
            "UNSIGNED_SHORT_5_5_5_1" => 0x8034,
            "UNSIGNED_INT_2_10_10_10_REV" => 0x8368,
            _ => panic!("enum {s}"),
        }
    };
    let text = probe("probe_unsized.out");
    let mut n = 0;
    for line in text.lines().skip(1) {
        let (names, rest) = line.split_at(52);
        let w: Vec<&str> = names.split_whitespace().filter(|w| *w != "/").collect();
        let (i, f, t) = if w.len() == 1 {
            (enums(w[0]), GL_DEPTH_COMPONENT, GL_FLOAT)
        } else {
            (enums(w[0]), enums(w[1]), enums(w[2]))
        };
        let want: Vec<u32> = rest
            .split_whitespace()
            .take(7)
            .map(|v| v.parse().unwrap())
            .collect();
        assert_eq!(
            sizes_of(choose_format(i, f, t).unwrap()).to_vec(),
            want,
            "{line}"
        );
        n += 1;
    }
    assert_eq!(n, 23);
}

/// For each storage channel, the RGBA position its value shows in when sampled.
fn sampled_position(f: Format) -> Vec<usize> {
    match f.base() {
        BaseFormat::Alpha => vec![3],
        BaseFormat::Luminance | BaseFormat::Intensity | BaseFormat::Depth => vec![0],
        BaseFormat::LuminanceAlpha => vec![0, 3],
        BaseFormat::Rgb => vec![0, 1, 2],
        BaseFormat::Rgba => vec![0, 1, 2, 3],
    }
}

#[test]
fn uploads_store_what_mesa_stores() {
    let text = probe("probe_convert.out");
    let mut counts = [0usize; 3];
    for line in text.lines().filter(|l| l.starts_with("up ")) {
        let p: Vec<&str> = line.split_whitespace().collect();
        let (ifmt, ty) = (hex(p[1]), hex(p[2]));
        let format = choose_format(ifmt, GL_RGBA, ty).unwrap();
        let input = &p[4..8];
        let stored: Vec<i64> = p[9..13].iter().map(|v| v.parse().unwrap()).collect();
        let img = match ty {
            GL_UNSIGNED_BYTE => {
                let t = [[0u8; 4]].map(|_| std::array::from_fn(|c| input[c].parse().unwrap()));
                Image::new(format, [1, 1, 1], Source::Rgba8(&t))
            }
            GL_UNSIGNED_SHORT => {
                let t = [[0u16; 4]].map(|_| std::array::from_fn(|c| input[c].parse().unwrap()));
                Image::new(format, [1, 1, 1], Source::Rgba16(&t))
            }
            _ => {
                let t = [[0f32; 4]].map(|_| std::array::from_fn(|c| f32::from_bits(hex(input[c]))));
                Image::new(format, [1, 1, 1], Source::RgbaF32(&t))
            }
        };
        let raw = img.raw(0, 0, 0);
        for (i, &pos) in sampled_position(format).iter().enumerate() {
            assert_eq!(
                raw[i] as i64, stored[pos],
                "{line}: {format:?} storage channel {i}"
            );
            counts[match ty {
                GL_UNSIGNED_BYTE => 0,
                GL_UNSIGNED_SHORT => 1,
                _ => 2,
            }] += 1;
        }
    }
    assert_eq!(counts, [4672, 4672, 4672]);
}

#[test]
fn get_tex_image_returns_what_mesa_returns() {
    let text = probe("probe_convert.out");
    let mut n = 0;
    for line in text.lines().filter(|l| l.starts_with("rb ")) {
        let p: Vec<&str> = line.split_whitespace().collect();
        let format = choose_format(hex(p[1]), GL_RGBA, GL_UNSIGNED_BYTE).unwrap();
        let stored: Vec<i64> = p[3..7].iter().map(|v| v.parse().unwrap()).collect();
        let ub: Vec<u8> = p[9..13].iter().map(|v| v.parse().unwrap()).collect();
        let fl: Vec<u32> = p[15..19].iter().map(|v| hex(v)).collect();
        let mut raw = [0u32; 4];
        for (i, &pos) in sampled_position(format).iter().enumerate() {
            raw[i] = stored[pos] as u32;
        }
        let img = Image::new(format, [1, 1, 1], Source::Raw(&[raw]));
        assert_eq!(
            img.to_rgba8()[0].to_vec(),
            ub,
            "{line}: {format:?} as UNSIGNED_BYTE"
        );
        let got: Vec<u32> = img.to_rgba_f32()[0].iter().map(|v| v.to_bits()).collect();
        assert_eq!(got, fl, "{line}: {format:?} as FLOAT");
        n += 1;
    }
    assert_eq!(n, 32 * 64);
}

#[test]
fn depth_uploads_and_read_backs_match_mesa() {
    let text = probe("probe_convert.out");
    let mut n = 0;
    for line in text.lines().filter(|l| l.starts_with("dz ")) {
        let p: Vec<&str> = line.split_whitespace().collect();
        let format = choose_format(hex(p[1]), GL_DEPTH_COMPONENT, GL_FLOAT).unwrap();
        let input = hex(p[3]);
        let img = if hex(p[2]) == GL_UNSIGNED_INT {
            Image::new(format, [1, 1, 1], Source::DepthU32(&[input]))
        } else {
            Image::new(
                format,
                [1, 1, 1],
                Source::DepthF32(&[f32::from_bits(input)]),
            )
        };
        assert_eq!(
            img.to_depth_u32()[0],
            hex(p[6]),
            "{line}: {format:?} as UNSIGNED_INT"
        );
        assert_eq!(
            img.to_depth_f32()[0].to_bits(),
            hex(p[9]),
            "{line}: {format:?} as FLOAT"
        );
        n += 1;
    }
    assert_eq!(n, 3 * 2 * 64);
    // probe_misc.out: "d=0.5 -> 0x7fff7fff, d=1 -> 0xffffffff, d=0.99999994 -> 0xfffeffff" per format
    let text = probe("probe_misc.out");
    let mut m = 0;
    for line in text.lines().filter(|l| l.starts_with("depth ")) {
        let bits: u32 = line[6..8].parse().unwrap();
        let format = match bits {
            16 => Format::Z16,
            24 => Format::Z24x8,
            _ => Format::Z32,
        };
        for (d, key) in [
            (0.5f32, "d=0.5 -> "),
            (1.0, "d=1 -> "),
            (0.99999994, "d=0.99999994 -> "),
        ] {
            let at = line.find(key).unwrap() + key.len();
            let want = hex(line[at..].split([',', ' ']).next().unwrap());
            let img = Image::new(format, [1, 1, 1], Source::DepthF32(&[d]));
            assert_eq!(img.to_depth_u32()[0], want, "{line}: {d}");
            m += 1;
        }
    }
    assert_eq!(m, 9);
}
