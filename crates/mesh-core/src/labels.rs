//! Post-processing of per-face segment labels on a [`Topology`]: duplicate faces take their
//! twin's label, and segments too small to be parts (crumbs) join a neighbour.
//!
//! **Objects.** An object is a connected component of [`Topology::face_components`]: faces
//! joined through any shared edge, including non-manifold ones (see [`crate::topology`]). A
//! segment here is the set of faces of one label within one object.
//!
//! **Crumbs** ([`merge_crumbs`]): a segment that is not the whole object, has fewer than
//! [`CrumbOptions::min_fraction`] of its object's faces, and does not stand out
//! of the surface is merged into the neighbouring segment (same object, across any edge) with
//! which it shares the longest boundary, each edge's length weighted by how flat the surface
//! is across it (`(1 + n_f . n_g) / 2` of the two faces' normals: 1 where they are coplanar,
//! 1/2 across a right angle), so that a crumb next to a crease joins the side it lies flat
//! with rather than crossing the crease (ties: the lower label). *Standing
//! out* is read from the segment's isoperimetric quotient `Q = 4 pi A / L^2`, with `A` its area
//! and `L` its perimeter (its boundary with the other segments and its edges on the mesh's own
//! boundary): no flat piece of surface has `Q` above 1 (the isoperimetric inequality; a flat
//! disk has 1), a hemispherical cap has 2, a finger or a handle far more (its surface is long,
//! its cut short), and a sliver along a boundary or a patch of a few faces less than 1. A
//! segment with `Q` at least [`CrumbOptions::max_quotient`] (1 by default: rounder than any
//! flat piece) is a small part, not a crumb, and stays, unless it has fewer than
//! [`CrumbOptions::always_fraction`] (0.1 %) of its object's faces: a handful of faces (a fan
//! round a spike of the surface) is a crumb whatever its shape. So is every segment of fewer
//! than [`CrumbOptions::min_faces`] (4) faces, whatever the object's size: on an object of
//! fewer than 4,000 faces 0.1 % is under 4 faces, and a segment of 1 to 3 faces inside an
//! object is never a part. The bound for every object is
//! therefore: no segment of fewer than `max(4, 0.001 n)` faces, nor one of fewer than
//! `0.01 n` faces flatter than `Q = 1`, on an object of `n` faces, unless it is the whole
//! object (so an object of fewer than 8 faces is one segment, unless a piece meets the rest only
//! at vertices). Segments are visited smallest
//! first (ties: the lower label, then the lower object), each once; a segment that has grown
//! by absorbing crumbs is measured at its grown size and shape. A segment with no neighbour
//! (it meets the rest of its object only at vertices) stays. The size counts faces, not area,
//! as the objects' shares do.
//!
//! ```
//! use meshseg_mesh_core::{TriMesh, Topology};
//! use meshseg_mesh_core::labels::{CrumbOptions, merge_crumbs};
//!
//! // A square of four triangles around its centre, one labelled 1 among faces labelled 0:
//! // with a threshold of 30 % of the object's faces, the lone face (25 %, flat) is a crumb.
//! let mesh = TriMesh::from_arrays(
//!     &[[0.5, 0.5, 0.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
//!     &[[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]],
//! )?;
//! let topo = Topology::new(&mesh)?;
//! let mut labels = vec![0, 0, 0, 1];
//! let merged = merge_crumbs(&mesh, &topo, &mut labels, &CrumbOptions::DEFAULT.with_min_fraction(0.3));
//! assert_eq!((merged, labels), (1, vec![0, 0, 0, 0]));
//! # Ok::<(), meshseg_mesh_core::MeshError>(())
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
    /// the whole object) when it is flatter than [`Self::max_quotient`]. Default value: see
    /// [`CrumbOptions::DEFAULT`].
    pub min_fraction: f64,
    /// A segment whose isoperimetric quotient `4 pi A / L^2` (module docs) is at least this
    /// stands out of the surface: a small part, not a crumb (above [`Self::always_fraction`]).
    /// Default value: see [`CrumbOptions::DEFAULT`].
    pub max_quotient: f64,
    /// A segment with fewer than this fraction of its object's faces is a crumb whatever its
    /// shape (unless it is the whole object). Default value: see [`CrumbOptions::DEFAULT`].
    pub always_fraction: f64,
    /// A segment with fewer than this many faces is a crumb whatever its shape and its
    /// object's size (unless it is the whole object): the bound on small objects, where
    /// [`Self::always_fraction`] is under one face. Default value: see
    /// [`CrumbOptions::DEFAULT`].
    pub min_faces: usize,
}

impl CrumbOptions {
    /// The recommended options: crumbs are the segments under 1 % of their object's faces that
    /// are no rounder than a flat piece (`Q < 1`), every segment under 0.1 % whatever its
    /// shape (the slivers the axis march and the refinement leave are such segments), and
    /// every segment of 1 to 3 faces on objects of any size.
    pub const DEFAULT: Self = Self {
        min_fraction: 0.01,
        max_quotient: 1.0,
        always_fraction: 0.001,
        min_faces: 4,
    };

    /// The paper has no crumb rule: nothing is merged.
    pub const PAPER: Self = Self {
        min_fraction: 0.0,
        max_quotient: 1.0,
        always_fraction: 0.0,
        min_faces: 0,
    };

    /// Sets [`Self::min_fraction`].
    pub const fn with_min_fraction(mut self, f: f64) -> Self {
        self.min_fraction = f;
        self
    }

    /// Sets [`Self::max_quotient`] (`f64::INFINITY`: any segment under
    /// [`Self::min_fraction`] is a crumb).
    pub const fn with_max_quotient(mut self, q: f64) -> Self {
        self.max_quotient = q;
        self
    }

    /// Sets [`Self::always_fraction`].
    pub const fn with_always_fraction(mut self, f: f64) -> Self {
        self.always_fraction = f;
        self
    }

    /// Sets [`Self::min_faces`].
    pub const fn with_min_faces(mut self, n: usize) -> Self {
        self.min_faces = n;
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
///
/// The faces are bucketed by their smallest vertex (a counting sort, faces ascending within
/// a bucket); only the faces of one bucket can repeat each other, and a bucket is sorted by
/// the two other vertices.
pub fn duplicate_faces(mesh: &TriMesh) -> Vec<(FaceId, FaceId)> {
    let key = |f: &[u32; 3]| {
        let mut k = *f;
        k.sort_unstable();
        k
    };
    let faces = mesh.faces();
    let (order, start) = faces_by_min_vertex(faces, mesh.num_vertices());
    let mut out = Vec::new();
    let mut bucket: Vec<([u32; 2], u32)> = Vec::new();
    for b in start.windows(2) {
        let (lo, hi) = (b[0] as usize, b[1] as usize);
        if hi - lo < 2 {
            continue;
        }
        bucket.clear();
        bucket.extend(order[lo..hi].iter().map(|&f| {
            let k = key(&faces[f as usize]);
            ([k[1], k[2]], f)
        }));
        bucket.sort_unstable();
        let mut i = 0;
        while i < bucket.len() {
            let (k, twin) = bucket[i];
            let mut j = i + 1;
            while j < bucket.len() && bucket[j].0 == k {
                out.push((FaceId(bucket[j].1), FaceId(twin)));
                j += 1;
            }
            i = j;
        }
    }
    out.sort_unstable();
    out
}

/// The faces in ascending order of their smallest vertex, faces ascending among equals (a
/// counting sort), and the start of each vertex's run (`num_vertices + 1` offsets).
fn faces_by_min_vertex(faces: &[[u32; 3]], num_vertices: usize) -> (Vec<u32>, Vec<u32>) {
    crate::bucket::bucket_by_key(num_vertices, |visit| {
        for (i, f) in faces.iter().enumerate() {
            visit(f[0].min(f[1]).min(f[2]) as usize, i as u32);
        }
    })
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
    if (options.min_fraction <= 0.0 && options.always_fraction <= 0.0 && options.min_faces == 0)
        || nf == 0
    {
        return 0;
    }
    let comp = topo.face_components();
    let mut object_faces = vec![0usize; topo.num_components()];
    for &c in comp {
        object_faces[c as usize] += 1;
    }
    // Segments' faces, keyed (object, label).
    let mut segments: BTreeMap<(u32, u32), Vec<u32>> = BTreeMap::new();
    for (f, (&c, &l)) in comp.iter().zip(labels.iter()).enumerate() {
        segments.entry((c, l)).or_default().push(f as u32);
    }
    // Small enough to be a crumb (if flat), and small enough to be one whatever its shape.
    let small = |s: usize, c: u32, fraction: f64| {
        s < object_faces[c as usize] && (s as f64) < fraction * object_faces[c as usize] as f64
    };
    let tiny = |s: usize, c: u32| s < object_faces[c as usize] && s < options.min_faces;
    let is_crumb = |s: usize, c: u32| {
        small(s, c, options.min_fraction.max(options.always_fraction)) || tiny(s, c)
    };
    let mut order: Vec<(usize, u32, u32)> = segments
        .iter()
        .filter(|&(&(c, _), s)| is_crumb(s.len(), c))
        .map(|(&(c, l), s)| (s.len(), l, c))
        .collect();
    order.sort_unstable();
    if order.is_empty() {
        return 0;
    }
    let (edge_off, edge_faces) = faces_of_edges(topo);
    let face_area = mesh.face_areas();
    let normals = mesh.face_normals();
    let edge_len = topo.edge_lengths(mesh);
    let mut merged = 0;
    for (_, l, c) in order {
        // Measured now: it may have grown by absorbing crumbs, or have been absorbed.
        let s = segments.get(&(c, l)).map_or(0, Vec::len);
        if s == 0 || !is_crumb(s, c) {
            continue;
        }
        let members = segments.remove(&(c, l)).unwrap_or_default();
        let mut boundary: BTreeMap<u32, f64> = BTreeMap::new();
        // The boundary with each neighbour, each edge weighted by how flat the surface is
        // across it: a crumb joins the neighbour it meets across the smoothest edges, not
        // across a crease.
        let mut joint: BTreeMap<u32, f64> = BTreeMap::new();
        let mut open = 0.0;
        for &f in &members {
            for &e in &topo.face_edges_raw()[f as usize] {
                let faces =
                    &edge_faces[edge_off[e as usize] as usize..edge_off[e as usize + 1] as usize];
                if faces.len() == 1 {
                    open += edge_len[e as usize];
                }
                for &g in faces {
                    let lg = labels[g as usize];
                    if lg != l {
                        *boundary.entry(lg).or_default() += edge_len[e as usize];
                        let flat = 0.5 * (1.0 + normals[f as usize].dot(normals[g as usize]));
                        *joint.entry(lg).or_default() += edge_len[e as usize] * flat;
                    }
                }
            }
        }
        // Standing out of the surface: a small part, not a crumb.
        let area: f64 = members.iter().map(|&f| face_area[f as usize]).sum();
        let length: f64 = boundary.values().sum::<f64>() + open;
        let quotient = 4.0 * std::f64::consts::PI * area / (length * length);
        // Longest shared boundary weighted by flatness; ties to the lower label.
        let into = joint
            .iter()
            .max_by(|a, b| a.1.total_cmp(b.1).then(b.0.cmp(a.0)))
            .map(|(&into, _)| into);
        let flat = quotient < options.max_quotient;
        let Some(into) =
            into.filter(|_| flat || small(s, c, options.always_fraction) || tiny(s, c))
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

/// The faces of every edge (all of them, also beyond two at a non-manifold edge), ascending,
/// as offsets (one more than there are edges) into one list.
fn faces_of_edges(topo: &Topology) -> (Vec<u32>, Vec<u32>) {
    let ne = topo.num_edges();
    // A face that lists an edge twice (a degenerate face) counts once.
    let (faces, off) = crate::bucket::bucket_by_key(ne, |visit| {
        let mut last = vec![u32::MAX; ne];
        for (f, es) in topo.face_edges_raw().iter().enumerate() {
            for &e in es {
                let e = e as usize;
                if last[e] != f as u32 {
                    last[e] = f as u32;
                    visit(e, f as u32);
                }
            }
        }
    });
    (off, faces)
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
    fn a_crumb_at_a_crease_joins_the_side_it_lies_flat_with() {
        // 150 squares (300 faces) folded by 90 degrees at x = 75: label 1 before the fold,
        // 2 after it, and the first square after the fold (2 faces, under 1 %) labelled 3. It
        // shares one unit edge with each side: a tie by length, but across the fold the
        // surface turns, so it joins label 2, which it lies flat with.
        let mut m = strip(150);
        for q in m.positions_mut() {
            if q.x > 75.0 {
                *q = crate::DVec3::new(75.0, q.y, q.x - 75.0);
            }
        }
        let topo = Topology::new(&m).unwrap();
        let mut labels: Vec<u32> = (0..300).map(|f| if f < 150 { 1 } else { 2 }).collect();
        labels[150] = 3;
        labels[151] = 3;
        assert_eq!(
            merge_crumbs(&m, &topo, &mut labels, &CrumbOptions::DEFAULT),
            1
        );
        assert_eq!((labels[150], labels[151]), (2, 2));
        assert!(labels[..150].iter().all(|&l| l == 1));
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
        // A 2-face segment on 200 faces is exactly 1 %: not a crumb by the fractions, only
        // by the bound on segments of 1 to 3 faces.
        let mut labels: Vec<u32> = (0..200).map(|f| u32::from(f >= 198)).collect();
        assert_eq!(
            merge_crumbs(&m, &topo, &mut labels, &one.with_min_faces(0)),
            0
        );
        assert_eq!(merge_crumbs(&m, &topo, &mut labels, &one), 1);
        // PAPER merges nothing.
        let mut labels = before.clone();
        assert_eq!(
            merge_crumbs(&m, &topo, &mut labels, &CrumbOptions::PAPER),
            0
        );
        assert_eq!(labels, before);
    }

    /// A closed box `[0, 1] x [0, 1] x [0, n]`, its sides cut every unit of z: 8 faces per
    /// unit (the unit from `z = k` is faces `8k..8k + 8`), then the two end caps.
    fn finger(n: u32) -> TriMesh {
        let mut p = Vec::new();
        for z in 0..=n {
            for (x, y) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                p.push([x, y, f64::from(z)]);
            }
        }
        let mut f = Vec::new();
        for z in 0..n {
            for i in 0..4 {
                let (a, b) = (4 * z + i, 4 * z + (i + 1) % 4);
                f.push([a, b, b + 4]);
                f.push([a, b + 4, a + 4]);
            }
        }
        let t = 4 * n;
        f.extend([[0, 2, 1], [0, 3, 2], [t, t + 1, t + 2], [t, t + 2, t + 3]]);
        TriMesh::from_arrays(&p, &f).unwrap()
    }

    #[test]
    fn a_small_part_that_stands_out_stays_and_a_flat_one_merges() {
        let m = finger(10);
        let topo = Topology::new(&m).unwrap();
        assert!(topo.is_closed());
        // The last unit and its cap (10 of 84 faces): area 5, cut 4, Q = 20 pi / 16 = 3.9.
        let mut labels = vec![0u32; 84];
        for f in (72..80).chain(82..84) {
            labels[f] = 1;
        }
        // One flat triangle on a side: Q = 4 pi 0.5 / (2 + sqrt 2)^2 = 0.54.
        labels[40] = 2;
        let before = labels.clone();
        let opts = CrumbOptions::DEFAULT.with_min_fraction(0.3);
        assert_eq!(merge_crumbs(&m, &topo, &mut labels, &opts), 1);
        assert_eq!(labels[40], 0);
        assert!((72..80).chain(82..84).all(|f| labels[f] == 1));
        // Without the shape test, or under the size a crumb has whatever its shape, the tip
        // is a crumb too.
        for any in [
            opts.with_max_quotient(f64::INFINITY),
            opts.with_always_fraction(0.3),
        ] {
            let mut labels = before.clone();
            assert_eq!(merge_crumbs(&m, &topo, &mut labels, &any), 2);
            assert!(labels.iter().all(|&l| l == 0));
        }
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
    fn segments_of_one_to_three_faces_merge_on_small_objects() {
        // 143 squares = 286 faces (issue 26's part): a 3-face segment is 1.05 % of them,
        // above both fractions, so only `min_faces` makes it a crumb.
        let m = strip(143);
        let topo = Topology::new(&m).unwrap();
        let mut labels = vec![0u32; 286];
        labels[100..103].fill(1);
        labels[200..204].fill(2);
        assert_eq!(
            merge_crumbs(&m, &topo, &mut labels, &CrumbOptions::DEFAULT),
            1
        );
        assert!(labels[100..103].iter().all(|&l| l == 0));
        // Four faces are at the bound and, at 1.4 %, above the fractions: they stay.
        assert!(labels[200..204].iter().all(|&l| l == 2));
        // Without the bound (the fractions alone), the 3 faces stay.
        let mut labels = vec![0u32; 286];
        labels[100..103].fill(1);
        let fractions = CrumbOptions::DEFAULT.with_min_faces(0);
        assert_eq!(merge_crumbs(&m, &topo, &mut labels, &fractions), 0);
    }

    #[test]
    fn a_quad_of_its_own_is_one_segment() {
        // Two separate quads (two triangles each), each triangle with its own label: every
        // quad ends as one segment, the two quads keep different labels.
        let mut p = Vec::new();
        let mut f = Vec::new();
        for k in 0..2u32 {
            let x = 3.0 * f64::from(k);
            p.extend([
                [x, 0.0, 0.0],
                [x + 1.0, 0.0, 0.0],
                [x + 1.0, 1.0, 0.0],
                [x, 1.0, 0.0],
            ]);
            f.extend([[4 * k, 4 * k + 1, 4 * k + 2], [4 * k, 4 * k + 2, 4 * k + 3]]);
        }
        let m = TriMesh::from_arrays(&p, &f).unwrap();
        let topo = Topology::new(&m).unwrap();
        let mut labels = vec![0, 1, 2, 3];
        assert_eq!(
            merge_crumbs(&m, &topo, &mut labels, &CrumbOptions::DEFAULT),
            2
        );
        assert_eq!(labels[0], labels[1]);
        assert_eq!(labels[2], labels[3]);
        assert_ne!(labels[0], labels[2]);
        // The paper's options leave them split.
        let mut labels = vec![0, 1, 2, 3];
        assert_eq!(
            merge_crumbs(&m, &topo, &mut labels, &CrumbOptions::PAPER),
            0
        );
    }

    #[test]
    fn compact_keeps_order() {
        let mut l = vec![0, 3, 3, 5, 0];
        let (map, n) = compact_labels(&mut l);
        assert_eq!((l, n), (vec![0, 1, 1, 2, 0], 3));
        assert_eq!(map, [Some(0), None, None, Some(1), None, Some(2)]);
    }
}
