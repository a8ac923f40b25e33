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

use std::collections::HashMap;
use std::hash::BuildHasherDefault;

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
    // Adding +0.0 maps -0.0 to +0.0 and leaves every other value unchanged (NaN stays NaN:
    // never met here, since meshes and readers refuse it, and harmless as a key).
    [
        (p.x + 0.0).to_bits(),
        (p.y + 0.0).to_bits(),
        (p.z + 0.0).to_bits(),
    ]
}

/// The hasher of the weld keys: each word folded in with splitmix64's finaliser, so that
/// coordinates on a lattice (whose low significand bits are all zero) still spread over the
/// table. Which vertex represents a group does not depend on the hash (module docs).
#[derive(Default)]
struct KeyHasher(u64);

impl std::hash::Hasher for KeyHasher {
    #[inline]
    fn write_u64(&mut self, x: u64) {
        let mut z = (self.0 ^ x).wrapping_add(0x9e37_79b9_7f4a_7c15);
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        self.0 = z ^ (z >> 31);
    }

    #[inline]
    fn write_usize(&mut self, x: usize) {
        self.write_u64(x as u64);
    }

    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut word = [0u8; 8];
            word[..chunk.len()].copy_from_slice(chunk);
            self.write_u64(u64::from_le_bytes(word));
        }
    }

    #[inline]
    fn finish(&self) -> u64 {
        self.0
    }
}

/// Merges vertices with exactly equal positions (bit for bit, `-0.0` equal to `0.0`), whatever
/// else the file said about them.
///
/// Face order and corner order are kept; each group of coincident vertices becomes the one with
/// the smallest index, and the surviving vertices keep their relative order (so a mesh without
/// coincident vertices comes back unchanged). Unused vertices are kept. Faces whose corners
/// collapse onto one vertex are kept too (they are degenerate and [`crate::validate()`] reports
/// them). Deterministic: one pass in vertex order over a hash table of the positions' bit
/// patterns, keeping each position's first vertex, so the result does not depend on the hash.
/// A mesh whose coordinates were made non-finite through [`TriMesh::positions_mut`] (which
/// [`TriMesh::new`] and every reader refuse) comes back unwelded rather than panicking.
pub fn weld_exact(mesh: &TriMesh) -> (TriMesh, WeldReport) {
    if let Some(unwelded) = non_finite(mesh) {
        return unwelded;
    }
    let canon = exact_canon(mesh.positions());
    apply(mesh, &canon, 0)
}

/// Per vertex, the smallest index with exactly the same position.
fn exact_canon(pos: &[DVec3]) -> Vec<u32> {
    let mut first: HashMap<[u64; 3], u32, BuildHasherDefault<KeyHasher>> =
        HashMap::with_capacity_and_hasher(pos.len(), BuildHasherDefault::default());
    pos.iter()
        .enumerate()
        .map(|(v, &p)| *first.entry(key(p)).or_insert(v as u32))
        .collect()
}

/// Merges vertices closer than [`NEAR_TOLERANCE`] times the bounding box diagonal (module
/// docs), and exact copies (a mesh with non-finite coordinates comes back unwelded, as in
/// [`weld_exact`]).
///
/// Two vertices are merged when every coordinate differs by at most the tolerance and so do,
/// in a chain, the vertices between them (the groups are the connected components of the
/// "within tolerance" relation); each group becomes its vertex with the smallest index, at
/// that vertex's position. Otherwise as [`weld_exact`], which it equals on a mesh without
/// near-coincident vertices. Exact copies are grouped first (as [`weld_exact`]); then one
/// vertex per group takes part in the near search. Deterministic: those vertices are sorted
/// into grid cells of the tolerance's size and compared with those of the neighbouring cells.
pub fn weld_near(mesh: &TriMesh) -> (TriMesh, WeldReport) {
    if let Some(unwelded) = non_finite(mesh) {
        return unwelded;
    }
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

/// `mesh` unwelded when a coordinate is not finite (only possible through
/// [`TriMesh::positions_mut`]).
fn non_finite(mesh: &TriMesh) -> Option<(TriMesh, WeldReport)> {
    let n = mesh.num_vertices();
    (!mesh.positions().iter().all(|p| p.is_finite())).then(|| {
        let report = WeldReport {
            vertices_before: n,
            vertices_after: n,
            merged: 0,
            merged_near: 0,
        };
        (mesh.clone(), report)
    })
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

    #[test]
    fn non_finite_coordinates_come_back_unwelded() {
        // Readers and `TriMesh::new` refuse them; `positions_mut` can still make them.
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut m = two_squares(1e-6);
            m.positions_mut()[7].z = bad;
            for (w, r) in [weld_exact(&m), weld_near(&m)] {
                assert_eq!((r.merged, r.vertices_after), (0, 8));
                assert_eq!(w.faces(), m.faces());
            }
        }
    }

    #[test]
    fn the_first_copy_represents_its_group_in_any_order() {
        // Positions on a lattice (zero low bits), each written three times, shuffled.
        let mut pts = Vec::new();
        for i in 0..20 {
            for j in 0..20 {
                pts.push([0.5 * i as f64, -0.25 * j as f64, 0.0]);
            }
        }
        let n = pts.len();
        let mut order: Vec<usize> = (0..3 * n).map(|k| k % n).collect();
        let mut s = 7u64;
        for k in (1..order.len()).rev() {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            order.swap(k, (s >> 33) as usize % (k + 1));
        }
        let positions: Vec<[f64; 3]> = order.iter().map(|&k| pts[k]).collect();
        let faces: Vec<[u32; 3]> = (0..positions.len() as u32 / 3)
            .map(|f| [3 * f, 3 * f + 1, 3 * f + 2])
            .collect();
        let m = TriMesh::from_arrays(&positions, &faces).unwrap();
        let (w, r) = weld_exact(&m);
        assert_eq!((r.merged, w.num_vertices()), (2 * n, n));
        // Survivors in order of first occurrence; every corner keeps its position.
        let mut seen = std::collections::HashSet::new();
        let firsts: Vec<DVec3> = m
            .positions()
            .iter()
            .copied()
            .filter(|p| seen.insert(p.to_array().map(f64::to_bits)))
            .collect();
        assert_eq!(w.positions(), &firsts[..]);
        for (a, b) in w.faces().iter().zip(m.faces()) {
            for k in 0..3 {
                assert_eq!(w.positions()[a[k] as usize], m.positions()[b[k] as usize]);
            }
        }
    }
}
