//! Vertex welding: exact copies ([`weld_exact`]), and near-coincident vertices within a
//! tolerance relative to the bounding box diagonal ([`weld_near`]).
//!
//! **The tolerance.** [`NEAR_TOLERANCE`] (`1e-6`) times the diagonal of the mesh's bounding
//! box. STL stores `float32` corners, and exporters compute the "same" corner once per
//! triangle: the copies can differ in the last bits of their coordinates. `float32` has a
//! 24-bit significand, so one unit in the last place is `2^-23 ≈ 1.2e-7` of a coordinate's
//! magnitude; on a part placed around its own origin (coordinates within the bounding box)
//! a few such units stay under `1e-6` of the diagonal. Relative to the diagonal, the weld does
//! the same on a part in metres and in millimetres (scale invariant) and wherever it is
//! placed (translation invariant), unlike an absolute tolerance (a rounding to 8 decimals
//! merges both sides of a micrometre-thin wall of a part modelled in metres, and nothing of
//! a part whose float32 noise is larger than 1e-8). Two sides of a wall thinner than
//! `1e-6` of the part's size are merged, but such a wall cannot be told from noise in
//! `float32` anyway.

use glam::DVec3;

use crate::mesh::TriMesh;

/// [`weld_near`]'s tolerance as a fraction of the bounding box diagonal (module docs).
pub const NEAR_TOLERANCE: f64 = 1e-6;

/// What [`weld_exact`] or [`weld_near`] did.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub struct WeldReport {
    /// Vertex count before welding.
    pub vertices_before: usize,
    /// Vertex count after welding.
    pub vertices_after: usize,
    /// Number of vertices merged into an earlier one (`vertices_before - vertices_after`).
    pub merged: usize,
    /// Of [`Self::merged`], how many were not exact copies of a vertex (only [`weld_near`]
    /// merges those; counted as the vertices that exact welding would have kept).
    pub merged_near: usize,
}

/// The distance within which [`weld_near`] merges on `mesh`: [`NEAR_TOLERANCE`] times its
/// bounding box diagonal (`0` without vertices).
pub fn near_tolerance(mesh: &TriMesh) -> f64 {
    let pos = mesh.positions();
    if pos.is_empty() {
        return 0.0;
    }
    let (lo, hi) = bounds(pos);
    NEAR_TOLERANCE * (hi - lo).length()
}

fn bounds(pos: &[DVec3]) -> (DVec3, DVec3) {
    pos.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), &p| (lo.min(p), hi.max(p)),
    )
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
    let canon = exact_canon(mesh.positions());
    apply(mesh, &canon, 0)
}

/// Per vertex, the smallest index with exactly the same position.
fn exact_canon(pos: &[DVec3]) -> Vec<u32> {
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
    canon
}

/// Merges vertices closer than [`NEAR_TOLERANCE`] times the bounding box diagonal (module
/// docs), and exact copies.
///
/// Two vertices are merged when every coordinate differs by at most the tolerance and so do,
/// in a chain, the vertices between them (the groups are the connected components of the
/// "within tolerance" relation); each group becomes its vertex with the smallest index, at
/// that vertex's position. Otherwise as [`weld_exact`], which it equals on a mesh without
/// near-coincident vertices. Deterministic: the vertices are sorted into grid cells of the
/// tolerance's size and compared with those of the neighbouring cells; no hashing.
pub fn weld_near(mesh: &TriMesh) -> (TriMesh, WeldReport) {
    let pos = mesh.positions();
    let n = pos.len();
    let exact = exact_canon(pos);
    let exact_kept = (0..n).filter(|&v| exact[v] as usize == v).count();
    let tol = near_tolerance(mesh);
    if n == 0 || !(tol > 0.0 && tol.is_finite()) {
        return apply(mesh, &exact, 0);
    }
    let (lo, _) = bounds(pos);
    // Grid cells of side `tol` (at most about 1e6 per axis: coordinates are within the box).
    let cell = |p: DVec3| -> [i64; 3] {
        let c = (p - lo) / tol;
        [c.x.floor() as i64, c.y.floor() as i64, c.z.floor() as i64]
    };
    // Only one vertex per exact group takes part; the others follow it.
    let reps: Vec<u32> = (0..n as u32).filter(|&v| exact[v as usize] == v).collect();
    let mut sorted: Vec<([i64; 3], u32)> =
        reps.iter().map(|&v| (cell(pos[v as usize]), v)).collect();
    sorted.sort_unstable();
    // Union-find over the representatives, the smaller index as root.
    let mut parent: Vec<u32> = (0..n as u32).collect();
    fn find(parent: &mut [u32], mut v: u32) -> u32 {
        while parent[v as usize] != v {
            let p = parent[parent[v as usize] as usize];
            parent[v as usize] = p;
            v = p;
        }
        v
    }
    for &(c, v) in &sorted {
        let p = pos[v as usize];
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let k = [c[0] + dx, c[1] + dy, c[2] + dz];
                    let start = sorted.partition_point(|&(q, _)| q < k);
                    for &(q, w) in &sorted[start..] {
                        if q != k {
                            break;
                        }
                        if w <= v {
                            continue;
                        }
                        let d = (pos[w as usize] - p).abs();
                        if d.x <= tol && d.y <= tol && d.z <= tol {
                            let (a, b) = (find(&mut parent, v), find(&mut parent, w));
                            let (root, child) = (a.min(b), a.max(b));
                            parent[child as usize] = root;
                        }
                    }
                }
            }
        }
    }
    let canon: Vec<u32> = (0..n as u32)
        .map(|v| find(&mut parent, exact[v as usize]))
        .collect();
    let kept = (0..n).filter(|&v| canon[v] as usize == v).count();
    apply(mesh, &canon, exact_kept - kept)
}

/// The mesh with every vertex replaced by `canon[v]` (its group's smallest index, at most
/// `v`), the surviving vertices renumbered in order.
fn apply(mesh: &TriMesh, canon: &[u32], merged_near: usize) -> (TriMesh, WeldReport) {
    let pos = mesh.positions();
    let n = pos.len();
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
        merged_near,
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
        // The near weld does the same on exact copies.
        let (n, rn) = weld_near(&m);
        assert_eq!((n, rn.merged, rn.merged_near), (w, 2, 0));
    }

    /// Two unit squares side by side, the second's copy of the shared edge moved by `eps`.
    fn two_squares(eps: f64) -> TriMesh {
        TriMesh::from_arrays(
            &[
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 1.0, 0.0],
                [0.0, 1.0, 0.0],
                [1.0 + eps, 0.0, 0.0],
                [2.0, 0.0, 0.0],
                [2.0, 1.0, 0.0],
                [1.0, 1.0 - eps, eps],
            ],
            &[[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]],
        )
        .unwrap()
    }

    #[test]
    fn near_copies_merge_within_the_relative_tolerance_only() {
        // Diagonal sqrt(5): the tolerance is 2.24e-6.
        let (w, r) = weld_near(&two_squares(1e-6));
        assert_eq!((r.merged, r.merged_near), (2, 2));
        assert_eq!(w.faces(), &[[0, 1, 2], [0, 2, 3], [1, 4, 5], [1, 5, 2]]);
        assert_eq!(w.positions()[1], DVec3::new(1.0, 0.0, 0.0));
        assert!((near_tolerance(&w) - 1e-6 * 5f64.sqrt()).abs() < 1e-18);
        // Beyond it nothing merges; exact welding merges nothing here either.
        let (w, r) = weld_near(&two_squares(1e-5));
        assert_eq!((r.merged, w.num_vertices()), (0, 8));
        assert_eq!(weld_exact(&two_squares(1e-6)).1.merged, 0);
        // Scale invariant: the same mesh a million times smaller merges the same.
        let mut tiny = two_squares(1e-6);
        for p in tiny.positions_mut() {
            *p *= 1e-6;
        }
        assert_eq!(weld_near(&tiny).1.merged_near, 2);
    }
}
