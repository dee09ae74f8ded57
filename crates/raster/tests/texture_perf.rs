//! Timing of raster::texture::Unit::sample_quad in common configurations (ignored by default;
//! run with `cargo test --release -p raster --test texture_perf -- --ignored --nocapture`).

use raster::texture::{
    generate_level, GlSamplerParams, Image, Sampler, Source, Target, Texture, Unit,
};
use std::sync::Arc;
use std::time::Instant;

fn texture(size: u32, mips: bool) -> Texture {
    let n = (size * size) as usize;
    let texels: Vec<[u8; 4]> = (0..n)
        .map(|i| {
            let i = i as u32;
            [(i * 7) as u8, (i * 13) as u8, (i >> 3) as u8, 255]
        })
        .collect();
    let mut levels = vec![Arc::new(Image::new(
        raster::texture::Format::Rgba8,
        [size, size, 1],
        Source::Rgba8(&texels),
    ))];
    while mips && levels.last().unwrap().size()[0] > 1 {
        let next = generate_level(Target::D2, levels.last().unwrap());
        levels.push(Arc::new(next));
    }
    let last = levels.len() as u32 - 1;
    Texture::new(Target::D2, [size, size, 1], 0, last, |l, _| {
        levels.get(l as usize).cloned()
    })
    .unwrap()
}

fn time(name: &str, tex: &Texture, p: GlSamplerParams, scale: f32) {
    // TEXTURE_PERF_ONLY=text: only the configurations whose name contains text
    if std::env::var("TEXTURE_PERF_ONLY").is_ok_and(|o| !name.contains(o.as_str())) {
        return;
    }
    let s = Sampler::from_gl(&p, tex.format());
    let unit = Unit::new(tex, &s);
    let mut acc = 0f32;
    let t0 = Instant::now();
    let mut n = 0u64;
    // TEXTURE_PERF_QUADS=k: k×k quads (default 256×256; smaller under callgrind)
    let k: usize = std::env::var("TEXTURE_PERF_QUADS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(256);
    for qy in 0..k {
        for qx in 0..k {
            let mut tc = [[0f32; 4]; 4];
            for (p, c) in tc.iter_mut().enumerate() {
                let x = (qx * 2 + (p & 1)) as f32;
                let y = (qy * 2 + (p >> 1)) as f32;
                *c = [
                    x * scale * 0.9 + y * scale * 0.3,
                    y * scale * 0.8 - x * scale * 0.2,
                    0.0,
                    1.0,
                ];
            }
            let out = unit.sample_quad(&tc, None);
            acc += out[0][0] + out[3][2];
            n += 1;
        }
    }
    let dt = t0.elapsed();
    eprintln!(
        "{name:40} aos {} {:6.1} ns/quad ({acc})",
        unit.uses_aos(),
        dt.as_nanos() as f64 / n as f64
    );
}

#[test]
#[ignore]
fn sample_quad_timing() {
    let mipped = texture(256, true);
    let plain = texture(256, false);
    let base = GlSamplerParams::default();
    let lml = GlSamplerParams {
        min_filter: 0x2703,
        mag_filter: 0x2601,
        ..base
    };
    time(
        "2D RGBA8 REPEAT LINEAR_MIPMAP_LINEAR",
        &mipped,
        lml,
        1.3 / 256.0,
    );
    time(
        "2D RGBA8 REPEAT LINEAR_MIPMAP_LINEAR (mag)",
        &mipped,
        lml,
        0.5 / 256.0,
    );
    let lin = GlSamplerParams {
        min_filter: 0x2601,
        mag_filter: 0x2601,
        ..base
    };
    time("2D RGBA8 REPEAT LINEAR", &plain, lin, 1.0 / 256.0);
    let edge = GlSamplerParams {
        wrap_s: 0x812F,
        wrap_t: 0x812F,
        ..lin
    };
    time("2D RGBA8 CLAMP_TO_EDGE LINEAR", &plain, edge, 1.0 / 256.0);
    let near = GlSamplerParams {
        min_filter: 0x2600,
        mag_filter: 0x2600,
        ..base
    };
    time("2D RGBA8 REPEAT NEAREST", &plain, near, 1.0 / 256.0);
    let mirror = GlSamplerParams {
        wrap_s: 0x8370,
        wrap_t: 0x8370,
        ..lml
    };
    time(
        "2D RGBA8 MIRRORED_REPEAT LML (SoA)",
        &mipped,
        mirror,
        1.3 / 256.0,
    );
}
