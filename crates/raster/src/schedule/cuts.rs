//! Where to cut a window's rows so that each thread gets about the same work.

use super::Pieces;
use crate::setup::{PreparedVertex, FIXED_ORDER};

/// Rows of a [`balanced_cuts`] bucket.
const CUT_ROWS: usize = 4;
/// Triangles [`balanced_cuts`] samples at most.
const CUT_SAMPLES: usize = 1024;
/// A triangle's cost in [`balanced_cuts`], in pixels, besides its pixels (set-up and walk).
const TRIANGLE_PIXELS: u64 = 64;

/// Where to cut a framebuffer `height` rows high (draw region rows `region`, GL rows
/// inclusive) so that each of `threads` threads gets about the same work of drawing the
/// triangles `range` of `pieces` of the vertices `prepared`: a sample of the triangles, each
/// costing [`TRIANGLE_PIXELS`] plus its bounding box's pixels spread evenly over its rows;
/// triangles without snapped positions (clipped or not drawable) are left out. `threads - 1`
/// cuts, increasing, each inside 1..height.
pub fn balanced_cuts(
    prepared: &[PreparedVertex],
    pieces: &Pieces<'_>,
    range: std::ops::Range<usize>,
    height: usize,
    region: (i32, i32),
    threads: usize,
) -> Vec<usize> {
    let buckets = height.div_ceil(CUT_ROWS);
    // Per bucket, the change of the cost per bucket from the one before (×256 for the shares).
    let mut diff = vec![0i64; buckets + 1];
    let step = range.len().div_ceil(CUT_SAMPLES).max(1);
    for i in range.step_by(step) {
        let (idx, _) = pieces.get(i);
        let [Some(a), Some(b), Some(c)] = idx.map(|k| prepared.get(k as usize)?.fixed32()) else {
            continue;
        };
        let f = [a, b, c];
        let (x0, x1) = (
            f[0][0].min(f[1][0]).min(f[2][0]),
            f[0][0].max(f[1][0]).max(f[2][0]),
        );
        let (y0, y1) = (
            f[0][1].min(f[1][1]).min(f[2][1]),
            f[0][1].max(f[1][1]).max(f[2][1]),
        );
        let (r0, r1) = (
            (y0 >> FIXED_ORDER).max(region.0),
            (y1 >> FIXED_ORDER).min(region.1),
        );
        if r0 > r1 {
            continue;
        }
        let (b0, b1) = (r0 as usize / CUT_ROWS, r1 as usize / CUT_ROWS);
        let cols = ((x1 as i64 - x0 as i64) >> FIXED_ORDER) as u64 + 1;
        let cost = TRIANGLE_PIXELS + cols * (r1 - r0 + 1) as u64 / 2;
        let share = (cost * 256 / (b1 - b0 + 1) as u64) as i64;
        diff[b0] += share;
        diff[b1 + 1] -= share;
    }
    let mut cost = Vec::with_capacity(buckets);
    let mut c = 0i64;
    for d in &diff[..buckets] {
        c += d;
        cost.push(c.max(0) as u64);
    }
    let total: u64 = cost.iter().sum();
    let mut cuts = Vec::with_capacity(threads - 1);
    let (mut sum, mut b) = (0u64, 0usize);
    for k in 1..threads {
        let goal = total * k as u64 / threads as u64;
        while b < buckets && sum + cost[b] / 2 < goal {
            sum += cost[b];
            b += 1;
        }
        // At least one row per thread.
        let lo = cuts.last().map_or(1, |&c: &usize| c + 1);
        let hi = height - (threads - k);
        cuts.push((b * CUT_ROWS).clamp(lo, hi));
    }
    cuts
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::prepare_vertices;
    use crate::state::{RasterState, Rect, Vertex, MAX_VARYINGS};

    #[test]
    fn balanced_cuts_split_the_work_into_runs_of_rows() {
        // 64 GL rows; equal small triangles, 36 a row in rows 0..16 and 4 a row above.
        let (w, h) = (40usize, 64usize);
        let st = RasterState {
            viewport: Rect {
                x: 0,
                y: 0,
                width: w as i32,
                height: h as i32,
            },
            ..RasterState::default()
        };
        let tri = |row: f32, col: f32| {
            let at = |dx: f32, dy: f32| Vertex {
                clip: [
                    (col + dx) / w as f32 * 2.0 - 1.0,
                    (row + dy) / h as f32 * 2.0 - 1.0,
                    0.0,
                    1.0,
                ],
                var: [0.0; MAX_VARYINGS],
            };
            [at(0.2, 0.2), at(1.8, 0.3), at(0.5, 1.7)]
        };
        let mut verts = Vec::new();
        for r in 0..16 {
            for c in 0..36 {
                verts.extend(tri(r as f32, c as f32));
            }
        }
        for r in 16..64 {
            for c in 0..4 {
                verts.extend(tri(r as f32, (9 * c) as f32));
            }
        }
        let mut prepared = Vec::new();
        prepare_vertices(&st, h, &verts, &mut prepared);
        let pieces: Vec<_> = (0..verts.len() as u32 / 3)
            .map(|i| ([3 * i, 3 * i + 1, 3 * i + 2], 3 * i))
            .collect();
        // The triangles below a cut.
        let rows_below = |r: usize| -> usize {
            if r <= 16 {
                36 * r
            } else {
                36 * 16 + 4 * (r - 16)
            }
        };
        let total = rows_below(64);
        for threads in [2usize, 3, 5] {
            let cuts = balanced_cuts(
                &prepared,
                &Pieces::Indexed(&pieces),
                0..pieces.len(),
                h,
                (0, 63),
                threads,
            );
            assert_eq!(cuts.len(), threads - 1);
            assert!(cuts.windows(2).all(|c| c[0] < c[1]), "{cuts:?}");
            assert!(cuts.iter().all(|&c| (1..h).contains(&c)), "{cuts:?}");
            // Each run within a bucket of rows (4 rows of 36 triangles) of its share.
            for (k, &c) in cuts.iter().enumerate() {
                let goal = total * (k + 1) / threads;
                let got = rows_below(c);
                assert!(
                    got.abs_diff(goal) <= 4 * 36,
                    "{threads} threads: cuts {cuts:?}"
                );
            }
        }
        // The framebuffer is cut the same way when nothing is drawable.
        let none = balanced_cuts(&[], &Pieces::Indexed(&[]), 0..0, h, (0, 63), 4);
        assert!(
            none.windows(2).all(|c| c[0] < c[1]) && none.len() == 3,
            "{none:?}"
        );
    }
}
