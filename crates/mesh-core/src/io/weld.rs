//! Exact-position vertex welding.

use glam::DVec3;

use crate::mesh::TriMesh;

/// What [`weld_exact`] did.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub struct WeldReport {
    /// Vertex count before welding.
    pub vertices_before: usize,
    /// Vertex count after welding.
    pub vertices_after: usize,
    /// Number of vertices merged into an earlier one (`vertices_before - vertices_after`).
    pub merged: usize,
}

/// The bit pattern used as the weld key: `-0.0` and `0.0` are the same position.
#[inline]
fn key(p: DVec3) -> [u64; 3] {
    // Adding +0.0 maps -0.0 to +0.0 and leaves every other finite value unchanged.
    [
        (p.x + 0.0).to_bits(),
        (p.y + 0.0).to_bits(),
        (p.z + 0.0).to_bits(),
    ]
}

/// Merges vertices with exactly equal positions.
///
/// Face order and corner order are kept; each group of coincident vertices becomes the one with
/// the smallest index, and the surviving vertices keep their relative order (so a mesh without
/// coincident vertices comes back unchanged). Unused vertices are kept. Faces whose corners
/// collapse onto one vertex are kept too (they are degenerate and [`crate::validate()`] reports
/// them). Deterministic: it sorts, it does not hash.
pub fn weld_exact(mesh: &TriMesh) -> (TriMesh, WeldReport) {
    let pos = mesh.positions();
    let n = pos.len();
    let keys: Vec<[u64; 3]> = pos.iter().map(|&p| key(p)).collect();
    let mut order: Vec<u32> = (0..n as u32).collect();
    order.sort_unstable_by_key(|&i| (keys[i as usize], i));
    // canon[i]: the smallest index with the same key.
    let mut canon: Vec<u32> = (0..n as u32).collect();
    let mut i = 0;
    while i < n {
        let rep = order[i];
        let mut j = i + 1;
        while j < n && keys[order[j] as usize] == keys[rep as usize] {
            canon[order[j] as usize] = rep;
            j += 1;
        }
        i = j;
    }
    let mut remap = vec![0u32; n];
    let mut positions = Vec::with_capacity(n);
    for v in 0..n {
        let c = canon[v] as usize;
        if c == v {
            remap[v] = positions.len() as u32;
            positions.push(pos[v]);
        } else {
            // c < v, so it has been numbered already.
            remap[v] = remap[c];
        }
    }
    let faces = mesh
        .faces()
        .iter()
        .map(|t| t.map(|i| remap[i as usize]))
        .collect();
    let after = positions.len();
    let report = WeldReport {
        vertices_before: n,
        vertices_after: after,
        merged: n - after,
    };
    let welded = TriMesh::new(positions, faces)
        .expect("welding keeps coordinates finite and indices in range");
    (welded, report)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn merges_coincident_keeps_order() {
        // Two triangles given per-face-vertex sharing the edge (1,0,0)-(0,1,0), with a -0.0.
        let m = TriMesh::from_arrays(
            &[
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [1.0, 0.0, -0.0],
                [1.0, 1.0, 0.0],
                [0.0, 1.0, 0.0],
            ],
            &[[0, 1, 2], [3, 4, 5]],
        )
        .unwrap();
        let (w, r) = weld_exact(&m);
        assert_eq!(r.merged, 2);
        assert_eq!(w.num_vertices(), 4);
        assert_eq!(w.faces(), &[[0, 1, 2], [1, 3, 2]]);
        for f in 0..2 {
            let f = crate::FaceId::new(f);
            assert_eq!(w.triangle(f), m.triangle(f));
        }
        // Idempotent.
        let (w2, r2) = weld_exact(&w);
        assert_eq!(r2.merged, 0);
        assert_eq!(w2, w);
    }
}
