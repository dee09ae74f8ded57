//! raster::texture::completeness against Mesa 22.3.6: the scenarios of
//! docs/probes/texture-sampling/probe_complete.c, whose .out records for each minification
//! filter whether llvmpipe used the texture or disabled the unit. Also the resource sizes of
//! FINDINGS §8 (ResourceState), in the upload orders val_tex.c mode 11 validated.

use raster::texture::{completeness, AllocParams, Format, ImageDesc, ResourceState, Target};
use std::collections::HashMap;
use std::path::PathBuf;

const RGBA8: u32 = 0x8058;
const RGBA: u32 = 0x1908;
const MIN_FILTERS: [(&str, u32); 6] = [
    ("NEAREST", 0x2600),
    ("LINEAR", 0x2601),
    ("NEAREST_MIPMAP_NEAREST", 0x2700),
    ("LINEAR_MIPMAP_NEAREST", 0x2701),
    ("NEAREST_MIPMAP_LINEAR", 0x2702),
    ("LINEAR_MIPMAP_LINEAR", 0x2703),
];

struct Scenario {
    target: Target,
    base: i32,
    max: i32,
    images: HashMap<(u32, usize), ImageDesc>,
}

fn sc(target: Target) -> Scenario {
    Scenario {
        target,
        base: 0,
        max: 1000,
        images: HashMap::new(),
    }
}

impl Scenario {
    fn img(mut self, level: u32, size: [u32; 3], internal_format: u32) -> Self {
        for face in 0..self.target.faces() {
            self.images.insert(
                (level, face),
                ImageDesc {
                    size,
                    internal_format,
                },
            );
        }
        self
    }
    fn face(mut self, level: u32, face: usize, img: Option<ImageDesc>) -> Self {
        match img {
            Some(i) => self.images.insert((level, face), i),
            None => self.images.remove(&(level, face)),
        };
        self
    }
    fn levels(mut self, base: i32, max: i32) -> Self {
        self.base = base;
        self.max = max;
        self
    }
}

fn scenarios() -> Vec<(&'static str, Scenario)> {
    use Target::*;
    let d = |w, h, f| {
        Some(ImageDesc {
            size: [w, h, 1],
            internal_format: f,
        })
    };
    vec![
        ("2d-level0-only", sc(D2).img(0, [4, 4, 1], RGBA8)),
        (
            "2d-full-chain",
            sc(D2)
                .img(0, [4, 4, 1], RGBA8)
                .img(1, [2, 2, 1], RGBA8)
                .img(2, [1, 1, 1], RGBA8),
        ),
        (
            "2d-level1-wrong-size",
            sc(D2)
                .img(0, [4, 4, 1], RGBA8)
                .img(1, [3, 3, 1], RGBA8)
                .img(2, [1, 1, 1], RGBA8),
        ),
        (
            "2d-level1-other-internal-format",
            sc(D2)
                .img(0, [4, 4, 1], RGBA8)
                .img(1, [2, 2, 1], RGBA)
                .img(2, [1, 1, 1], RGBA8),
        ),
        (
            "2d-level1-missing",
            sc(D2).img(0, [4, 4, 1], RGBA8).img(2, [1, 1, 1], RGBA8),
        ),
        (
            "2d-base1-no-level0",
            sc(D2)
                .img(1, [2, 2, 1], RGBA8)
                .img(2, [1, 1, 1], RGBA8)
                .levels(1, 1000),
        ),
        (
            "2d-max1-two-levels",
            sc(D2)
                .img(0, [4, 4, 1], RGBA8)
                .img(1, [2, 2, 1], RGBA8)
                .levels(0, 1),
        ),
        (
            "2d-base2-max1",
            sc(D2)
                .img(0, [4, 4, 1], RGBA8)
                .img(1, [2, 2, 1], RGBA8)
                .img(2, [1, 1, 1], RGBA8)
                .levels(2, 1),
        ),
        (
            "2d-base1-missing",
            sc(D2).img(0, [4, 4, 1], RGBA8).levels(1, 1000),
        ),
        ("2d-1x1", sc(D2).img(0, [1, 1, 1], RGBA8)),
        (
            "2d-4x2-chain",
            sc(D2)
                .img(0, [4, 2, 1], RGBA8)
                .img(1, [2, 1, 1], RGBA8)
                .img(2, [1, 1, 1], RGBA8),
        ),
        (
            "2d-4x2-missing-1x1",
            sc(D2).img(0, [4, 2, 1], RGBA8).img(1, [2, 1, 1], RGBA8),
        ),
        (
            "1d-full-chain",
            sc(D1)
                .img(0, [4, 1, 1], RGBA8)
                .img(1, [2, 1, 1], RGBA8)
                .img(2, [1, 1, 1], RGBA8),
        ),
        (
            "3d-full-chain",
            sc(D3)
                .img(0, [4, 2, 2], RGBA8)
                .img(1, [2, 1, 1], RGBA8)
                .img(2, [1, 1, 1], RGBA8),
        ),
        (
            "3d-level1-wrong-depth",
            sc(D3)
                .img(0, [4, 2, 2], RGBA8)
                .img(1, [2, 1, 2], RGBA8)
                .img(2, [1, 1, 1], RGBA8),
        ),
        ("cube-level0-only", sc(Cube).img(0, [4, 4, 1], RGBA8)),
        (
            "cube-face3-missing",
            sc(Cube).img(0, [4, 4, 1], RGBA8).face(0, 3, None),
        ),
        (
            "cube-face2-other-size",
            sc(Cube).img(0, [4, 4, 1], RGBA8).face(0, 2, d(2, 2, RGBA8)),
        ),
        (
            "cube-face5-other-internal-format",
            sc(Cube).img(0, [4, 4, 1], RGBA8).face(0, 5, d(4, 4, RGBA)),
        ),
        (
            "cube-full-chain",
            sc(Cube)
                .img(0, [4, 4, 1], RGBA8)
                .img(1, [2, 2, 1], RGBA8)
                .img(2, [1, 1, 1], RGBA8),
        ),
        (
            "cube-level1-face4-missing",
            sc(Cube)
                .img(0, [4, 4, 1], RGBA8)
                .img(1, [2, 2, 1], RGBA8)
                .img(2, [1, 1, 1], RGBA8)
                .face(1, 4, None),
        ),
    ]
}

#[test]
fn completeness_matches_mesa() {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../docs/probes/texture-sampling/probe_complete.out");
    let text = std::fs::read_to_string(p).unwrap();
    let mesa: HashMap<(String, String), bool> = text
        .lines()
        .map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            ((w[0].to_string(), w[1].to_string()), w[2] == "used")
        })
        .collect();
    let mut n = 0;
    for (name, s) in scenarios() {
        let c = completeness(s.target, s.base, s.max, |l, f| {
            s.images.get(&(l, f)).copied()
        });
        for (fname, f) in MIN_FILTERS {
            let want = mesa[&(name.to_string(), fname.to_string())];
            assert_eq!(c.complete_for(f), want, "{name} {fname}: {c:?}");
            n += 1;
        }
    }
    assert_eq!(n, mesa.len());
}

fn params(target: Target, base: i32) -> AllocParams {
    AllocParams {
        target,
        base_level: base,
        max_level: 1000,
        generate_mipmap: false,
        min_filter: 0x2702,
    }
}

/// Uploads a full chain of a `w`×`h` 2D texture level by level with BASE_LEVEL `base_at_upload`
/// set before the uploads, then validates with BASE_LEVEL `base`: the resource's level-0 size.
fn size0_after(w: u32, h: u32, base_at_upload: i32, base: i32) -> [u32; 3] {
    let mut st = ResourceState::default();
    let p = params(Target::D2, base_at_upload);
    let levels = 32 - w.max(h).leading_zeros();
    let mut sizes = Vec::new();
    let mut res = Vec::new();
    for l in 0..levels {
        let s = [(w >> l).max(1), (h >> l).max(1), 1];
        sizes.push(s);
        let b = base_at_upload as u32;
        let base_image = (b <= l).then(|| (b, sizes[b as usize]));
        res.push(st.alloc_image(&p, base_image, l, s, Format::Rgba8));
    }
    let b = base as usize;
    let p = params(Target::D2, base);
    let c = completeness(Target::D2, base, 1000, |l, _| {
        sizes.get(l as usize).map(|&size| ImageDesc {
            size,
            internal_format: RGBA8,
        })
    });
    assert!(c.mipmap_complete);
    st.finalize(
        &p,
        (b as u32, sizes[b], Format::Rgba8, res[b]),
        c.last_level(base as u32),
    )
    .size0
}

#[test]
fn resource_size_follows_base_level_at_allocation() {
    // validation_results.txt, mode 11: BASE_LEVEL set before the uploads of an NPOT chain
    // makes width0 = w1 << 1 (17 → 16: exact only with that rule); a fresh object keeps w0.
    assert_eq!(size0_after(17, 9, 1, 1), [16, 8, 1]);
    assert_eq!(size0_after(33, 5, 1, 1), [32, 4, 1]);
    assert_eq!(size0_after(17, 9, 0, 1), [17, 9, 1]);
    assert_eq!(size0_after(17, 9, 0, 2), [17, 9, 1]);
    assert_eq!(size0_after(16, 16, 0, 0), [16, 16, 1]);
}
