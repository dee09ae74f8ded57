//! Timing statistics and the image check that precedes every timing.

/// Median of the samples (mean of the middle two for an even count); None when empty.
pub fn median(samples: &[f64]) -> Option<f64> {
    if samples.is_empty() {
        return None;
    }
    let mut v = samples.to_vec();
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    Some(if v.len() % 2 == 1 {
        v[m]
    } else {
        (v[m - 1] + v[m]) / 2.0
    })
}

/// Mesa ms / fixedgl ms (> 1: fixedgl is faster); None without both or for a zero time.
pub fn ratio(mesa_ms: Option<f64>, fixedgl_ms: f64) -> Option<f64> {
    match mesa_ms {
        Some(m) if fixedgl_ms > 0.0 && m.is_finite() => Some(m / fixedgl_ms),
        _ => None,
    }
}

/// How two RGBA8 read-backs of the same scene differ. A pixel is covered when its alpha is
/// not 0 (the scenes clear to alpha 0 and draw alpha 1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct ImageDiff {
    pub pixels: usize,
    pub covered_ref: usize,
    pub covered_test: usize,
    /// Pixels covered in exactly one of the two images.
    pub coverage_mismatch: usize,
    /// Largest channel difference over pixels covered in both.
    pub max_diff: u8,
    /// Pixels covered in both whose largest channel difference is exactly 1 LSB.
    pub off_by_1lsb: usize,
    /// Pixels covered in both with a channel more than 1 LSB apart.
    pub over_1lsb: usize,
}

impl ImageDiff {
    /// Identical by the benchmark's rule: same coverage and every channel within 1 LSB.
    pub fn identical(&self) -> bool {
        self.coverage_mismatch == 0 && self.max_diff <= 1
    }

    /// One-line summary for the table.
    pub fn summary(&self) -> String {
        if self.identical() {
            if self.max_diff == 0 {
                "identical (exact)".into()
            } else {
                format!(
                    "identical (coverage equal; {} px 1 LSB off)",
                    self.off_by_1lsb
                )
            }
        } else {
            format!(
                "**DIFFERS**: {} coverage mismatches, max channel diff {}, {} px > 1 LSB",
                self.coverage_mismatch, self.max_diff, self.over_1lsb
            )
        }
    }
}

/// Compares `test` against `reference` (both RGBA8, same size).
pub fn compare(reference: &[u8], test: &[u8]) -> ImageDiff {
    assert_eq!(reference.len(), test.len(), "images of different sizes");
    let mut d = ImageDiff {
        pixels: reference.len() / 4,
        ..Default::default()
    };
    for (a, b) in reference.chunks_exact(4).zip(test.chunks_exact(4)) {
        let (ca, cb) = (a[3] != 0, b[3] != 0);
        d.covered_ref += ca as usize;
        d.covered_test += cb as usize;
        if ca != cb {
            d.coverage_mismatch += 1;
        } else if ca {
            let m = a
                .iter()
                .zip(b)
                .map(|(x, y)| x.abs_diff(*y))
                .max()
                .unwrap_or(0);
            d.max_diff = d.max_diff.max(m);
            d.off_by_1lsb += (m == 1) as usize;
            d.over_1lsb += (m > 1) as usize;
        }
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_odd_even_empty() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), Some(2.5));
        assert_eq!(median(&[7.5]), Some(7.5));
        assert_eq!(median(&[]), None);
        assert_eq!(median(&[100.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]), Some(1.0));
    }

    #[test]
    fn ratio_is_mesa_over_fixedgl() {
        assert_eq!(ratio(Some(115.0), 250.0), Some(0.46));
        assert_eq!(ratio(Some(100.0), 50.0), Some(2.0));
        assert_eq!(ratio(None, 50.0), None);
        assert_eq!(ratio(Some(1.0), 0.0), None);
    }

    fn px(v: &[[u8; 4]]) -> Vec<u8> {
        v.iter().flatten().copied().collect()
    }

    #[test]
    fn compare_identical_and_one_lsb() {
        let a = px(&[[0, 0, 0, 0], [10, 20, 30, 255], [5, 5, 5, 255]]);
        let d = compare(&a, &a);
        assert!(d.identical());
        assert_eq!((d.covered_ref, d.max_diff), (2, 0));
        assert_eq!(d.summary(), "identical (exact)");
        let b = px(&[[0, 0, 0, 0], [11, 20, 29, 255], [5, 5, 5, 255]]);
        let d = compare(&a, &b);
        assert!(d.identical());
        assert_eq!((d.max_diff, d.off_by_1lsb), (1, 1));
        assert_eq!(d.summary(), "identical (coverage equal; 1 px 1 LSB off)");
    }

    #[test]
    fn compare_reports_coverage_and_colour() {
        let a = px(&[
            [0, 0, 0, 0],
            [10, 20, 30, 255],
            [5, 5, 5, 255],
            [1, 1, 1, 255],
        ]);
        let b = px(&[
            [9, 9, 9, 255],
            [10, 20, 33, 255],
            [5, 5, 5, 255],
            [0, 0, 0, 0],
        ]);
        let d = compare(&a, &b);
        assert!(!d.identical());
        assert_eq!(d.coverage_mismatch, 2);
        assert_eq!(d.max_diff, 3);
        assert_eq!(d.over_1lsb, 1);
        assert_eq!((d.covered_ref, d.covered_test), (3, 3));
        assert!(d
            .summary()
            .starts_with("**DIFFERS**: 2 coverage mismatches, max channel diff 3"));
        // Coverage alone also fails the check.
        let c = px(&[
            [0, 0, 0, 0],
            [10, 20, 30, 255],
            [5, 5, 5, 255],
            [0, 0, 0, 0],
        ]);
        let d = compare(&a, &c);
        assert_eq!((d.coverage_mismatch, d.max_diff), (1, 0));
        assert!(!d.identical());
    }
}
