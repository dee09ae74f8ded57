//! Comparison of one run against a reference: the rule that decides whether a case holds.
//!
//! A case holds when (1) the program ran and exited 0, (2) its stdout is identical to the reference's,
//! (3) both produced an image or neither did, of the same size, and (4) the number of *failing* pixels is
//! within the case's budget (0 unless declared). A pixel fails when any channel differs by more than 1 LSB
//! or its coverage differs. Coverage: a pixel is covered when it differs from the reference's background
//! (its most frequent RGBA value) by more than 1 LSB in some channel.

use image::{Rgba, RgbaImage};
use std::collections::HashMap;

/// Pixel statistics of one image against a reference image.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ImageDiff {
    pub width: u32,
    pub height: u32,
    /// Largest absolute channel difference.
    pub max_diff: u8,
    /// Pixels with any channel differing at all.
    pub differing: u64,
    /// Pixels with some channel differing by more than 1 LSB.
    pub over_one: u64,
    /// Pixels covered in one image and not in the other.
    pub coverage_mismatch: u64,
    /// Pixels that break the rule (over 1 LSB or coverage mismatch).
    pub failing: u64,
}

/// The outcome of comparing the images of a run and a reference.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ImageOutcome {
    /// Neither wrote an image.
    NoImage,
    /// The reference has an image and the run has none, or the reverse.
    Missing {
        reference: bool,
        run: bool,
    },
    /// Sizes differ.
    SizeMismatch {
        reference: (u32, u32),
        run: (u32, u32),
    },
    Compared(ImageDiff),
}

impl ImageOutcome {
    /// Failing pixels (all of them when the images cannot be compared).
    pub fn failing(&self) -> Option<u64> {
        match self {
            ImageOutcome::NoImage => Some(0),
            ImageOutcome::Compared(d) => Some(d.failing),
            _ => None,
        }
    }
}

/// The most frequent RGBA value of an image (ties broken by the smaller value, so it is deterministic).
pub fn background(img: &RgbaImage) -> [u8; 4] {
    let mut counts: HashMap<[u8; 4], u64> = HashMap::new();
    for p in img.pixels() {
        *counts.entry(p.0).or_insert(0) += 1;
    }
    counts
        .into_iter()
        .max_by(|a, b| a.1.cmp(&b.1).then(b.0.cmp(&a.0)))
        .map(|(v, _)| v)
        .unwrap_or([0; 4])
}

fn max_channel_diff(a: [u8; 4], b: [u8; 4]) -> u8 {
    (0..4).map(|i| a[i].abs_diff(b[i])).max().unwrap_or(0)
}

/// Compares `run` against `reference` pixel by pixel; also returns the diff heat-map (see [`heat_colour`]).
pub fn compare_images(
    reference: Option<&RgbaImage>,
    run: Option<&RgbaImage>,
) -> (ImageOutcome, Option<RgbaImage>) {
    let (r, x) = match (reference, run) {
        (None, None) => return (ImageOutcome::NoImage, None),
        (Some(r), Some(x)) => (r, x),
        (r, x) => {
            return (
                ImageOutcome::Missing {
                    reference: r.is_some(),
                    run: x.is_some(),
                },
                None,
            )
        }
    };
    if r.dimensions() != x.dimensions() {
        return (
            ImageOutcome::SizeMismatch {
                reference: r.dimensions(),
                run: x.dimensions(),
            },
            None,
        );
    }
    let bg = background(r);
    let (w, h) = r.dimensions();
    let mut d = ImageDiff {
        width: w,
        height: h,
        ..ImageDiff::default()
    };
    let mut heat = RgbaImage::new(w, h);
    for (px, (pr, pxr)) in heat.pixels_mut().zip(r.pixels().zip(x.pixels())) {
        let diff = max_channel_diff(pr.0, pxr.0);
        let covered_r = max_channel_diff(pr.0, bg) > 1;
        let covered_x = max_channel_diff(pxr.0, bg) > 1;
        let coverage = covered_r != covered_x;
        d.max_diff = d.max_diff.max(diff);
        d.differing += u64::from(diff > 0);
        d.over_one += u64::from(diff > 1);
        d.coverage_mismatch += u64::from(coverage);
        d.failing += u64::from(diff > 1 || coverage);
        *px = heat_colour(pr.0, diff, coverage);
    }
    (ImageOutcome::Compared(d), Some(heat))
}

/// Heat-map colour: magenta = coverage mismatch; yellow→red = over 1 LSB (redder is worse); blue = exactly
/// 1 LSB; otherwise the reference pixel dimmed to a quarter of its luminance.
pub fn heat_colour(reference: [u8; 4], diff: u8, coverage_mismatch: bool) -> Rgba<u8> {
    if coverage_mismatch {
        return Rgba([255, 0, 255, 255]);
    }
    match diff {
        0 => {
            let l = (u32::from(reference[0]) * 3
                + u32::from(reference[1]) * 6
                + u32::from(reference[2]))
                / 40;
            let l = l as u8;
            Rgba([l, l, l, 255])
        }
        1 => Rgba([40, 80, 255, 255]),
        d => Rgba([255, 255u8.saturating_sub(d.saturating_mul(2)), 0, 255]),
    }
}

/// Whether a run holds against its reference (see the module doc).
pub fn holds(ran_ok: bool, text_equal: bool, image: &ImageOutcome, budget: u64) -> bool {
    ran_ok && text_equal && image.failing().is_some_and(|f| f <= budget)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn img(px: &[[u8; 4]], w: u32) -> RgbaImage {
        RgbaImage::from_raw(w, px.len() as u32 / w, px.concat()).unwrap()
    }

    #[test]
    fn one_lsb_holds_two_does_not() {
        let r = img(&[[0, 0, 0, 0], [0, 0, 0, 0], [100, 100, 100, 255]], 3);
        let x = img(&[[0, 0, 0, 0], [0, 0, 0, 0], [101, 99, 100, 255]], 3);
        let (o, _) = compare_images(Some(&r), Some(&x));
        assert!(holds(true, true, &o, 0));
        let y = img(&[[0, 0, 0, 0], [0, 0, 0, 0], [102, 100, 100, 255]], 3);
        let (o, _) = compare_images(Some(&r), Some(&y));
        assert!(!holds(true, true, &o, 0));
        assert!(holds(true, true, &o, 1));
        assert!(!holds(true, false, &o, 1));
        assert!(!holds(false, true, &o, 1));
    }

    #[test]
    fn coverage_mismatch_counts() {
        let r = img(&[[0, 0, 0, 0], [0, 0, 0, 0], [9, 9, 9, 255]], 3);
        let x = img(&[[0, 0, 0, 0], [9, 9, 9, 255], [9, 9, 9, 255]], 3);
        let (o, _) = compare_images(Some(&r), Some(&x));
        match o {
            ImageOutcome::Compared(d) => {
                assert_eq!(d.coverage_mismatch, 1);
                assert_eq!(d.failing, 1);
            }
            other => panic!("{other:?}"),
        }
        let (o, _) = compare_images(Some(&r), None);
        assert!(!holds(true, true, &o, 100));
        let small = img(&[[0, 0, 0, 0]], 1);
        let (o, _) = compare_images(Some(&r), Some(&small));
        assert!(!holds(true, true, &o, 100));
    }
}
