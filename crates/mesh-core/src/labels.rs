//! Post-processing of per-face segment labels on a [`Topology`]: duplicate faces take their
//! twin's label, and segments too small to be parts (crumbs) join a neighbour.
//!
//! **Objects.** An object is a connected component of [`Topology::face_components`]: faces
//! joined through any shared edge, including non-manifold ones (see [`crate::topology`]). A
//! segment here is the set of faces of one label within one object.
//!
//! **Crumbs** ([`merge_crumbs`]): a segment with fewer than
//! [`CrumbOptions::min_fraction`] (0.1 % by default) of its object's faces that is not the whole object is merged
//! into the neighbouring segment (same object, across any edge) with which it shares the
//! longest boundary (sum of edge lengths; ties: the lower label). Segments are visited
//! smallest first (ties: the lower label, then the lower object), each once; a segment that has
//! grown by absorbing crumbs is measured at its grown size. A segment with no neighbour (it
//! meets the rest of its object only at vertices) stays. The rule counts faces, not area,
//! because what it removes are segments of a handful of faces, whatever their size.
//!
//! ```
//! use mesh_core::{TriMesh, Topology};
//! use mesh_core::labels::{CrumbOptions, merge_crumbs};
//!
//! // A square of four triangles around its centre, one labelled 1 among faces labelled 0:
//! // with a threshold of 30 % of the object's faces, the lone face (25 %) is a crumb.
//! let mesh = TriMesh::from_arrays(
//!     &[[0.5, 0.5, 0.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
//!     &[[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]],
//! )?;
//! let topo = Topology::new(&mesh)?;
//! let mut labels = vec![0, 0, 0, 1];
//! let merged = merge_crumbs(&mesh, &topo, &mut labels, &CrumbOptions::DEFAULT.with_min_fraction(0.3));
//! assert_eq!((merged, labels), (1, vec![0, 0, 0, 0]));
//! # Ok::<(), mesh_core::MeshError>(())
//! ```

use std::collections::BTreeMap;

use crate::ids::FaceId;
use crate::mesh::TriMesh;
use crate::topology::Topology;

/// Options for [`merge_crumbs`].
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct CrumbOptions {
    /// A segment with fewer than this fraction of its object's faces is a crumb (unless it is
    /// the whole object). Default value: see [`CrumbOptions::DEFAULT`].
    pub min_fraction: f64,
}

impl CrumbOptions {
    /// The recommended options: crumbs are segments under 0.1 % of their object's faces.
    /// Measured on the benchmark's development half (`cargo xtask bench-psb`, default preset):
    /// 0.1 % merges segments of 1 to 34 faces on 5 of the 190 meshes and leaves the Rand
    /// Index error as it was (0.1169; halves 0.1192 / 0.1147 to 0.1192 / 0.1146); 1 % also
    /// merges small true parts (fingers, handles of 0.2 % to 0.9 % of the faces on 24 meshes)
    /// and costs 0.0003 (0.1172; halves 0.1193 / 0.1151).
    pub const DEFAULT: Self = Self {
        min_fraction: 0.001,
    };

    /// The paper has no crumb rule: nothing is merged.
    pub const PAPER: Self = Self { min_fraction: 0.0 };

    /// Sets [`Self::min_fraction`].
    pub const fn with_min_fraction(mut self, f: f64) -> Self {
        self.min_fraction = f;
        self
    }
}

impl Default for CrumbOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Faces that repeat an earlier face's three vertices (in any order and orientation), each
/// with its twin: the first face (lowest index) with those vertices. In face order.
/// Deterministic (sorts, does not hash).
pub fn duplicate_faces(mesh: &TriMesh) -> Vec<(FaceId, FaceId)> {
    let key = |f: &[u32; 3]| {
        let mut k = *f;
        k.sort_unstable();
        k
    };
    let faces = mesh.faces();
    let mut order: Vec<u32> = (0..faces.len() as u32).collect();
    order.sort_unstable_by_key(|&f| (key(&faces[f as usize]), f));
    let mut out = Vec::new();
    let mut i = 0;
    while i < order.len() {
        let twin = order[i];
        let k = key(&faces[twin as usize]);
        let mut j = i + 1;
        while j < order.len() && key(&faces[order[j] as usize]) == k {
            out.push((FaceId(order[j]), FaceId(twin)));
            j += 1;
        }
        i = j;
    }
    out.sort_unstable();
    out
}

/// Gives each duplicate face (from [`duplicate_faces`]) its twin's label; returns how many
/// labels changed.
pub fn copy_twin_labels(duplicates: &[(FaceId, FaceId)], labels: &mut [u32]) -> usize {
    let mut changed = 0;
    for &(dup, twin) in duplicates {
        let l = labels[twin.to_usize()];
        if labels[dup.to_usize()] != l {
            labels[dup.to_usize()] = l;
            changed += 1;
        }
    }
    changed
}

/// Merges crumbs (see the module docs) into their neighbours; returns how many segments were
/// merged. `labels` has one entry per face.
///
/// # Panics
/// When `labels` does not have one entry per face of `topo`.
pub fn merge_crumbs(
    mesh: &TriMesh,
    topo: &Topology,
    labels: &mut [u32],
    options: &CrumbOptions,
) -> usize {
    let nf = topo.num_faces();
    assert_eq!(labels.len(), nf, "one label per face");
    if options.min_fraction <= 0.0 || nf == 0 {
        return 0;
    }
    let comp = topo.face_components();
    let mut object_faces = vec![0usize; topo.num_components()];
    for &c in comp {
        object_faces[c as usize] += 1;
    }
    // Faces of every edge (all of them, also beyond two at a non-manifold edge).
    let mut edge_faces: Vec<Vec<u32>> = vec![Vec::new(); topo.num_edges()];
    for (f, es) in topo.face_edges_raw().iter().enumerate() {
        for &e in es {
            let list = &mut edge_faces[e as usize];
            if list.last() != Some(&(f as u32)) {
                list.push(f as u32);
            }
        }
    }
    let edge_len: Vec<f64> = topo
        .edges()
        .iter()
        .map(|&[a, b]| mesh.positions()[a as usize].distance(mesh.positions()[b as usize]))
        .collect();
    // Segments' faces, keyed (object, label).
    let mut segments: BTreeMap<(u32, u32), Vec<u32>> = BTreeMap::new();
    for (f, (&c, &l)) in comp.iter().zip(labels.iter()).enumerate() {
        segments.entry((c, l)).or_default().push(f as u32);
    }
    let is_crumb = |s: usize, c: u32| {
        s < object_faces[c as usize]
            && (s as f64) < options.min_fraction * object_faces[c as usize] as f64
    };
    let mut order: Vec<(usize, u32, u32)> = segments
        .iter()
        .filter(|&(&(c, _), s)| is_crumb(s.len(), c))
        .map(|(&(c, l), s)| (s.len(), l, c))
        .collect();
    order.sort_unstable();
    let mut merged = 0;
    for (_, l, c) in order {
        // Measured now: it may have grown by absorbing crumbs, or have been absorbed.
        let s = segments.get(&(c, l)).map_or(0, Vec::len);
        if s == 0 || !is_crumb(s, c) {
            continue;
        }
        let members = segments.remove(&(c, l)).unwrap_or_default();
        let mut boundary: BTreeMap<u32, f64> = BTreeMap::new();
        for &f in &members {
            for &e in &topo.face_edges_raw()[f as usize] {
                for &g in &edge_faces[e as usize] {
                    let lg = labels[g as usize];
                    if lg != l {
                        *boundary.entry(lg).or_default() += edge_len[e as usize];
                    }
                }
            }
        }
        // Longest shared boundary; ties to the lower label.
        let Some((&into, _)) = boundary
            .iter()
            .max_by(|a, b| a.1.total_cmp(b.1).then(b.0.cmp(a.0)))
        else {
            segments.insert((c, l), members);
            continue;
        };
        for &f in &members {
            labels[f as usize] = into;
        }
        segments.entry((c, into)).or_default().extend(members);
        merged += 1;
    }
    merged
}

/// Renumbers labels to `0..n` keeping their order (labels that no face has any more are
/// dropped); returns the map from old label to new (`None` for dropped ones) and `n`.
pub fn compact_labels(labels: &mut [u32]) -> (Vec<Option<u32>>, u32) {
    let max = labels.iter().copied().max().map_or(0, |m| m as usize + 1);
    let mut used = vec![false; max];
    for &l in labels.iter() {
        used[l as usize] = true;
    }
    let mut map = vec![None; max];
    let mut n = 0;
    for (l, u) in used.iter().enumerate() {
        if *u {
            map[l] = Some(n);
            n += 1;
        }
    }
    for l in labels.iter_mut() {
        *l = map[*l as usize].expect("used");
    }
    (map, n)
}

/// What [`tidy`] did.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
#[non_exhaustive]
pub struct TidyReport {
    /// Duplicate faces found (each with a twin).
    pub duplicate_faces: usize,
    /// Crumbs merged into a neighbour.
    pub crumbs_merged: usize,
    /// Old label to new (`None`: merged away); identity when nothing was merged.
    pub label_map: Vec<Option<u32>>,
    /// Number of labels after.
    pub num_labels: u32,
}

impl TidyReport {
    /// The new label of old label `l` (`None` when it was merged away or is not a label).
    pub fn map(&self, l: u32) -> Option<u32> {
        self.label_map.get(l as usize).copied().flatten()
    }
}

/// The label post-processing the segmentation pipeline runs: duplicate faces take their twin's
/// label ([`copy_twin_labels`]), crumbs merge ([`merge_crumbs`]), then, when anything changed,
/// labels are renumbered to `0..n` in their order ([`compact_labels`]). `num_labels` is the
/// caller's label count, returned unchanged (with an identity map) when nothing changed.
pub fn tidy(
    mesh: &TriMesh,
    topo: &Topology,
    labels: &mut [u32],
    num_labels: u32,
    options: &CrumbOptions,
) -> TidyReport {
    let dups = duplicate_faces(mesh);
    let mut changed = copy_twin_labels(&dups, labels);
    let crumbs = merge_crumbs(mesh, topo, labels, options);
    // Twins again: a crumb that held a twin moved it, its duplicate follows.
    changed += copy_twin_labels(&dups, labels);
    let (label_map, num_labels) = if changed > 0 || crumbs > 0 {
        tracing::debug!(duplicates = dups.len(), crumbs, "tidied labels");
        compact_labels(labels)
    } else {
        ((0..num_labels).map(Some).collect(), num_labels)
    };
    TidyReport {
        duplicate_faces: dups.len(),
        crumbs_merged: crumbs,
        label_map,
        num_labels,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A strip of `n` unit squares (2n triangles) along x.
    fn strip(n: usize) -> TriMesh {
        let mut p = Vec::new();
        for i in 0..=n {
            p.push([i as f64, 0.0, 0.0]);
            p.push([i as f64, 1.0, 0.0]);
        }
        let mut f = Vec::new();
        for i in 0..n as u32 {
            let (a, b, c, d) = (2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1);
            f.push([a, b, c]);
            f.push([a, c, d]);
        }
        TriMesh::from_arrays(&p, &f).unwrap()
    }

    #[test]
    fn duplicates_found_with_their_first_twin() {
        let m = TriMesh::from_arrays(
            &[[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0]],
            &[[0, 1, 2], [1, 3, 2], [2, 1, 0], [0, 1, 2], [3, 2, 1]],
        )
        .unwrap();
        let d = duplicate_faces(&m);
        assert_eq!(
            d,
            [
                (FaceId(2), FaceId(0)),
                (FaceId(3), FaceId(0)),
                (FaceId(4), FaceId(1))
            ]
        );
        let mut labels = vec![5, 6, 0, 1, 2];
        assert_eq!(copy_twin_labels(&d, &mut labels), 3);
        assert_eq!(labels, [5, 6, 5, 5, 6]);
    }

    #[test]
    fn crumbs_join_the_longest_boundary_and_parts_stay() {
        // 100 squares = 200 faces: label 1 on faces 0..100, 2 on 100..200; one face of
        // label 3 inside label 2's half and a crumb of label 4 at the joint.
        let m = strip(100);
        let topo = Topology::new(&m).unwrap();
        let mut labels: Vec<u32> = (0..200).map(|f| if f < 100 { 1 } else { 2 }).collect();
        labels[150] = 3;
        labels[100] = 4; // shares edge with 99 (label 1) and 101 (label 2)
        let before = labels.clone();
        let one = CrumbOptions::DEFAULT.with_min_fraction(0.01);
        let n = merge_crumbs(&m, &topo, &mut labels, &one);
        assert_eq!(n, 2);
        assert_eq!(labels[150], 2);
        assert!(labels[100] == 1 || labels[100] == 2);
        for f in (0..200).filter(|&f| f != 100 && f != 150) {
            assert_eq!(labels[f], before[f]);
        }
        // A 2-face segment on 200 faces is exactly 1 %: not a crumb.
        let mut labels: Vec<u32> = (0..200).map(|f| u32::from(f >= 198)).collect();
        assert_eq!(
            merge_crumbs(&m, &topo, &mut labels, &CrumbOptions::DEFAULT),
            0
        );
        // PAPER merges nothing.
        let mut labels = before.clone();
        assert_eq!(
            merge_crumbs(&m, &topo, &mut labels, &CrumbOptions::PAPER),
            0
        );
        assert_eq!(labels, before);
    }

    #[test]
    fn a_small_separate_object_keeps_its_label() {
        // A strip of 200 faces and a lone triangle far away: the triangle is its own object.
        let s = strip(100);
        let mut p: Vec<[f64; 3]> = s.positions().iter().map(|v| v.to_array()).collect();
        let mut f: Vec<[u32; 3]> = s.faces().to_vec();
        let k = p.len() as u32;
        p.extend([[50.0, 50.0, 0.0], [51.0, 50.0, 0.0], [50.0, 51.0, 0.0]]);
        f.push([k, k + 1, k + 2]);
        let m = TriMesh::from_arrays(&p, &f).unwrap();
        let topo = Topology::new(&m).unwrap();
        let mut labels = vec![0; 201];
        labels[200] = 1;
        assert_eq!(
            merge_crumbs(&m, &topo, &mut labels, &CrumbOptions::DEFAULT),
            0
        );
        assert_eq!(labels[200], 1);
    }

    #[test]
    fn compact_keeps_order() {
        let mut l = vec![0, 3, 3, 5, 0];
        let (map, n) = compact_labels(&mut l);
        assert_eq!((l, n), (vec![0, 1, 1, 2, 0], 3));
        assert_eq!(map, [Some(0), None, None, Some(1), None, Some(2)]);
    }
}
