//! Vertex normals for meshes that have none (OpenGL 2.1 §2.14.1 needs one per vertex):
//! the Gouraud rule (each vertex gets the normalized sum of its adjacent faces' unit normals)
//! or, for flat shading, one face normal per triangle on de-indexed vertices.

use crate::scene::Mode;
use glam::Vec3;

/// The triangles (as vertex-index triples, counter-clockwise as GL assembles them, §2.6.1)
/// of `count` vertices drawn with `mode`; `index(i)` maps the i-th element to a vertex.
pub fn triangles(mode: Mode, elements: &[u32]) -> Vec<[u32; 3]> {
    let e = elements;
    let n = e.len();
    match mode {
        Mode::Triangles => e.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect(),
        Mode::TriangleStrip => (0..n.saturating_sub(2))
            .map(|i| {
                if i % 2 == 0 {
                    [e[i], e[i + 1], e[i + 2]]
                } else {
                    [e[i + 1], e[i], e[i + 2]]
                }
            })
            .collect(),
        Mode::TriangleFan => (1..n.saturating_sub(1))
            .map(|i| [e[0], e[i], e[i + 1]])
            .collect(),
        Mode::Points | Mode::Lines | Mode::LineLoop | Mode::LineStrip => Vec::new(),
    }
}

/// Unit normal of a triangle, or zero for a degenerate one.
pub fn face_normal(p: &[[f32; 3]], t: [u32; 3]) -> Vec3 {
    let a = Vec3::from(p[t[0] as usize]);
    let b = Vec3::from(p[t[1] as usize]);
    let c = Vec3::from(p[t[2] as usize]);
    (b - a).cross(c - a).normalize_or_zero()
}

/// Averaged vertex normals: every vertex gets the normalized sum of the unit normals of the
/// triangles that use it (vertices no triangle uses get (0, 0, 1), GL's initial normal).
pub fn averaged(positions: &[[f32; 3]], tris: &[[u32; 3]]) -> Vec<[f32; 3]> {
    let mut acc = vec![Vec3::ZERO; positions.len()];
    for t in tris {
        let n = face_normal(positions, *t);
        for &v in t {
            acc[v as usize] += n;
        }
    }
    acc.iter()
        .map(|n| n.try_normalize().unwrap_or(Vec3::Z).to_array())
        .collect()
}

/// De-indexes the triangles: three new vertices per triangle, each with the face normal.
pub fn flat(positions: &[[f32; 3]], tris: &[[u32; 3]]) -> (Vec<[f32; 3]>, Vec<[f32; 3]>) {
    let mut p = Vec::with_capacity(tris.len() * 3);
    let mut n = Vec::with_capacity(tris.len() * 3);
    for t in tris {
        let f = face_normal(positions, *t).to_array();
        for &v in t {
            p.push(positions[v as usize]);
            n.push(f);
        }
    }
    (p, n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strips_and_fans_keep_winding() {
        assert_eq!(
            triangles(Mode::TriangleStrip, &[0, 1, 2, 3]),
            vec![[0, 1, 2], [2, 1, 3]]
        );
        assert_eq!(
            triangles(Mode::TriangleFan, &[0, 1, 2, 3]),
            vec![[0, 1, 2], [0, 2, 3]]
        );
        assert_eq!(triangles(Mode::Triangles, &[0, 1, 2, 3]), vec![[0, 1, 2]]);
    }

    #[test]
    fn averaging_two_faces() {
        // A fold along the y axis: one face in z = 0 (normal +z), one in x = 0 (normal +x).
        let p = [
            [0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 0.0, -1.0],
        ];
        let tris = [[0, 2, 1], [0, 1, 3]];
        let n = averaged(&p, &tris);
        assert_eq!(n[2], [0.0, 0.0, 1.0]);
        assert_eq!(n[3], [-1.0, 0.0, 0.0]);
        let s = std::f32::consts::FRAC_1_SQRT_2;
        assert!((Vec3::from(n[0]) - Vec3::new(-s, 0.0, s)).length() < 1e-6);
        let (fp, fnrm) = flat(&p, &tris);
        assert_eq!(fp.len(), 6);
        assert_eq!(fnrm[0], [0.0, 0.0, 1.0]);
        assert_eq!(fnrm[5], [-1.0, 0.0, 0.0]);
    }
}
