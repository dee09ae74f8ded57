//! GL_GENERATE_MIPMAP's downsampling (raster::texture::generate_level) against the levels
//! Mesa 22.3.6 llvmpipe generated, dumped by docs/probes/texture-sampling/probe_mipgen_dump.c
//! (1D, 2D incl. NPOT, 3D and cube maps; 8-bit, 4/5/1-bit, 10-bit and 16-bit formats).

use raster::texture::{
    choose_format, generate_level, generation_is_verified, Image, Source, Target,
};
use std::path::PathBuf;

fn parse_nums(s: &str) -> Vec<u32> {
    s.split_whitespace().map(|v| v.parse().unwrap()).collect()
}

#[test]
fn generated_levels_match_mesa() {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../docs/probes/texture-sampling/probe_mipgen_dump.out");
    let text = std::fs::read_to_string(p).unwrap();
    let mut lines = text.lines().peekable();
    let mut cases = 0;
    let mut texels = 0;
    let mut failures = Vec::new();
    // texels that differ in formats generation_is_verified() disclaims (R3_G3_B2, RGB10_A2)
    let mut unverified_off = 0;
    while let Some(line) = lines.next() {
        let w: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(w[0], "case", "{line}");
        let name = w[1].to_string();
        let target = match u32::from_str_radix(&w[2][2..], 16).unwrap() {
            0x0DE0 => Target::D1,
            0x0DE1 => Target::D2,
            0x806F => Target::D3,
            0x8513 => Target::Cube,
            t => panic!("target {t:#x}"),
        };
        let ifmt = u32::from_str_radix(&w[3][2..], 16).unwrap();
        let size: [u32; 3] = [
            w[4].parse().unwrap(),
            w[5].parse().unwrap(),
            w[6].parse().unwrap(),
        ];
        let format = choose_format(ifmt, 0x1908, 0x1401).unwrap();
        let nch = format.channel_count();
        let mut levels: Vec<Image> = Vec::new();
        for _ in 0..target.faces() {
            let l = lines.next().unwrap();
            let v = parse_nums(l.strip_prefix("in ").unwrap());
            let texels: Vec<[u8; 4]> = v[1..]
                .chunks(4)
                .map(|c| [c[0] as u8, c[1] as u8, c[2] as u8, c[3] as u8])
                .collect();
            levels.push(Image::new(format, size, Source::Rgba8(&texels)));
        }
        while lines.peek().is_some_and(|l| l.starts_with("lv ")) {
            let v = parse_nums(lines.next().unwrap().strip_prefix("lv ").unwrap());
            let (level, face) = (v[0], v[1] as usize);
            let next = generate_level(target, &levels[face]);
            let [nw, nh, nd] = next.size();
            // LUMINANCE4_ALPHA4 is read back as 8-bit (bit replication): its stored value is the top 4 bits.
            let want: Vec<u32> = if name == "2d-l4a4" {
                v[2..].iter().map(|x| x >> 4).collect()
            } else {
                v[2..].to_vec()
            };
            assert_eq!(
                want.len() as u32,
                nw * nh * nd * 4,
                "{name} level {level}: size"
            );
            let mut k = 0;
            for z in 0..nd {
                for y in 0..nh {
                    for x in 0..nw {
                        let raw = next.raw(x, y, z);
                        if raw[..nch] != want[k * 4..k * 4 + nch] && generation_is_verified(format)
                        {
                            failures.push(format!(
                                "{name} level {level} face {face} texel ({x},{y},{z}): mesa {:?} port {:?}",
                                &want[k * 4..k * 4 + nch],
                                &raw[..nch]
                            ));
                        }
                        if raw[..nch] != want[k * 4..k * 4 + nch] {
                            unverified_off += 1;
                        }
                        k += 1;
                        texels += 1;
                    }
                }
            }
            levels[face] = next;
        }
        cases += 1;
    }
    for f in failures.iter().take(20) {
        eprintln!("{f}");
    }
    eprintln!("{unverified_off} texels differ in the formats not claimed exact");
    assert!(
        unverified_off > 0,
        "R3_G3_B2 / RGB10_A2 now match: update generation_is_verified"
    );
    assert_eq!(cases, 22);
    assert!(
        failures.is_empty(),
        "{} of {texels} generated texels differ",
        failures.len()
    );
}
