//! `cargo xtask bench-psb --coarse FACES`: the method on coarse meshes.
//!
//! Other benchmarks' shapes are much coarser than the Princeton benchmark's (about 1,000
//! faces a mesh against 5,000-56,000), and the method's rules were chosen on the latter. To
//! see how it does at such a resolution on shapes whose human segmentations we have, each
//! model is simplified to about `FACES` faces by the simplifier of the library's proxy
//! ([`meshseg::proxy::simplify`]: meshoptimizer's edge collapse, which keeps the topology and
//! keeps every remaining vertex where it was), segmented there, and its labels are carried
//! back to the original faces: each original face takes the label of the coarse face nearest
//! to its centroid. The scores are then the benchmark's own, against the same references on
//! the same faces, so they compare directly with a run at full resolution. Carrying labels
//! back costs a little by itself (a coarse face's label covers every original face nearest
//! to it); [`carry_back`] is exact for the nearest face, so that floor is only the coarse
//! mesh's own.

use meshseg_mesh_core::{DVec3, FaceId, TriMesh};

/// The coarse face nearest to each face's centroid of `fine` (ties: the lower id).
///
/// Bounding spheres prune the exact point-triangle distances: a coarse face is measured
/// only when its sphere comes nearer than the smallest upper bound the spheres give.
pub fn nearest_faces(fine: &TriMesh, coarse: &TriMesh) -> Vec<usize> {
    let spheres: Vec<(DVec3, f64)> = (0..coarse.num_faces())
        .map(|f| {
            let t = coarse.triangle(FaceId::new(f));
            let c = (t[0] + t[1] + t[2]) / 3.0;
            let r = t.iter().map(|&p| (p - c).length()).fold(0.0, f64::max);
            (c, r)
        })
        .collect();
    (0..fine.num_faces())
        .map(|f| {
            let t = fine.triangle(FaceId::new(f));
            let p = (t[0] + t[1] + t[2]) / 3.0;
            // Every point of a face lies within its sphere: `|p - c| + r` bounds its distance.
            let upper = spheres
                .iter()
                .map(|&(c, r)| (p - c).length() + r)
                .fold(f64::INFINITY, f64::min);
            let mut best = (f64::INFINITY, usize::MAX);
            for (j, &(c, r)) in spheres.iter().enumerate() {
                if (p - c).length() - r > upper {
                    continue;
                }
                let d = meshseg_mesh_core::geometry::point_triangle_distance(
                    p,
                    coarse.triangle(FaceId::new(j)),
                );
                if d < best.0 {
                    best = (d, j);
                }
            }
            best.1
        })
        .collect()
}

/// The labels of a segmentation of `coarse` carried back to the faces of `fine` by
/// [`nearest_faces`].
pub fn carry_back(fine: &TriMesh, coarse: &TriMesh, coarse_labels: &[u32]) -> Vec<u32> {
    nearest_faces(fine, coarse)
        .into_iter()
        .map(|j| coarse_labels[j])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two squares side by side, the fine one split into four triangles a square, the coarse
    /// one into two: every fine face lies in one coarse face, and takes its label.
    #[test]
    fn each_fine_face_takes_the_label_of_the_coarse_face_it_lies_in() {
        let pos = |v: &[[f64; 3]]| v.iter().map(|p| DVec3::from_array(*p)).collect::<Vec<_>>();
        let coarse = TriMesh::new(
            pos(&[[0., 0., 0.], [1., 0., 0.], [1., 1., 0.], [0., 1., 0.]]),
            vec![[0, 1, 2], [0, 2, 3]],
        )
        .unwrap();
        // The same square with its centre as a fifth vertex: four fans, two in each half.
        let fine = TriMesh::new(
            pos(&[
                [0., 0., 0.],
                [1., 0., 0.],
                [1., 1., 0.],
                [0., 1., 0.],
                [0.5, 0.5, 0.],
            ]),
            vec![[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]],
        )
        .unwrap();
        // Fan 0 (bottom) and fan 1 (right) lie under the diagonal 0-2: coarse face 0.
        assert_eq!(nearest_faces(&fine, &coarse), vec![0, 0, 1, 1]);
        assert_eq!(carry_back(&fine, &coarse, &[7, 9]), vec![7, 7, 9, 9]);
    }
}
