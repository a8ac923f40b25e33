//! A mesh as the segmentation sees it: its duplicate faces dropped and its faces split at
//! non-manifold edges into manifold sheets.
//!
//! **Duplicates.** A face that repeats an earlier face's three vertices (in any order and
//! orientation, [`crate::labels::duplicate_faces`]) is dropped; its twin (the first face with
//! those vertices) stays.
//!
//! **Collapsed faces.** A face that repeats a vertex (`[a, a, c]`, what a collapsed edge leaves:
//! no area, and a third face on the edge `(a, c)` of the two faces that met across the
//! collapsed edge) is dropped when its edge `(a, c)` is an edge of a face that is kept and
//! repeats no vertex; it takes the label of the lowest such face. Without it, every collapsed
//! edge would make two non-manifold edges, the surface would be slit there, and each sliver
//! would be a sheet of its own. A face `[a, a, a]`, or one whose edge no kept face has, stays.
//!
//! **Sheets.** The remaining faces are joined across every edge with exactly two of them; an
//! edge with three faces or more (non-manifold) joins none. A sheet is a connected component of
//! that relation, so every edge of a sheet has one or two faces. Sheets are numbered in the
//! order of their lowest face. A vertex at an end of a non-manifold edge is shared by the fans
//! that meet there (a fan: the vertex's faces joined across its manifold edges; usually each
//! sheet meets it in one fan, but a sheet that comes back to the edge, such as a surface pinched
//! along it, meets it in several); each fan but the lowest gets a copy of it (appended after
//! the mesh's own vertices, in the order of the vertex, then of the fan's sheet and lowest
//! face), so no edge of the split mesh has more than two faces, the sheets touch nowhere there
//! and a walk on the surface (a geodesic, a cross-section) stays on its sheet. Vertices shared
//! only at a corner (not on a non-manifold edge) are left as they are, as in [`crate::Topology`].
//!
//! [`split`] returns `None` when there is nothing to do: no duplicate face, no collapsed face
//! dropped and no non-manifold edge. Otherwise [`Sheets::mesh`] keeps the mesh's vertices with
//! their ids (copies come after them) and its faces in their order (without the duplicates and
//! the collapsed faces), and [`Sheets::to_original`] maps per-face labels back, a duplicate
//! taking its twin's label, a collapsed face its neighbour's. Deterministic (sorts, does not
//! hash).
//!
//! ```
//! use meshseg_mesh_core::{TriMesh, sheets};
//!
//! // Three triangles on the edge (0, 1): a fan, one non-manifold edge.
//! let mesh = TriMesh::from_arrays(
//!     &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 1.0, 0.0], [0.5, -1.0, 0.0], [0.5, 0.0, 1.0]],
//!     &[[0, 1, 2], [1, 0, 3], [0, 1, 4]],
//! )?;
//! let s = sheets::split(&mesh).expect("a non-manifold edge");
//! assert_eq!((s.num_sheets, s.non_manifold_edges), (3, 1));
//! // Vertices 0 and 1 are copied for the second and third sheets.
//! assert_eq!(s.mesh.num_vertices(), 5 + 4);
//! assert_eq!(s.mesh.faces()[0], [0, 1, 2]);
//! assert_eq!(s.to_original(&[7, 8, 9]), [7, 8, 9]);
//! # Ok::<(), meshseg_mesh_core::MeshError>(())
//! ```

use crate::ids::FaceId;
use crate::labels::duplicate_faces;
use crate::mesh::TriMesh;
use crate::topology::Topology;

/// A mesh without its duplicate faces, split at its non-manifold edges (module docs).
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct Sheets {
    /// The split mesh: the given mesh's vertices (same ids), then the copies; its faces in
    /// their order without the duplicates, each on its sheet's vertices.
    pub mesh: TriMesh,
    /// For each face of [`Self::mesh`], the face of the given mesh it is.
    pub face_origin: Vec<u32>,
    /// For each vertex of [`Self::mesh`], the vertex of the given mesh it copies (itself for
    /// the given mesh's own vertices).
    pub vertex_origin: Vec<u32>,
    /// The dropped duplicate faces of the given mesh, each with its twin, in face order.
    pub duplicates: Vec<(FaceId, FaceId)>,
    /// The dropped collapsed faces of the given mesh (module docs), each with the face whose
    /// label it takes, in face order.
    pub collapsed: Vec<(FaceId, FaceId)>,
    /// Number of non-manifold edges (after dropping the duplicates).
    pub non_manifold_edges: usize,
    /// Number of sheets.
    pub num_sheets: usize,
    /// For each face of [`Self::mesh`], its sheet.
    pub sheet: Vec<u32>,
}

impl Sheets {
    /// Labels of the given mesh's faces from labels of [`Self::mesh`]'s faces: each face its
    /// own, each collapsed face its neighbour's, each duplicate its twin's.
    ///
    /// # Panics
    /// When `labels` does not have one entry per face of [`Self::mesh`].
    pub fn to_original(&self, labels: &[u32]) -> Vec<u32> {
        assert_eq!(labels.len(), self.face_origin.len(), "one label per face");
        let n = self.face_origin.len() + self.duplicates.len() + self.collapsed.len();
        let mut out = vec![0; n];
        for (&f, &l) in self.face_origin.iter().zip(labels) {
            out[f as usize] = l;
        }
        // A collapsed face's neighbour is kept; a duplicate's twin may be a collapsed face.
        for &(c, by) in &self.collapsed {
            out[c.to_usize()] = out[by.to_usize()];
        }
        for &(dup, twin) in &self.duplicates {
            out[dup.to_usize()] = out[twin.to_usize()];
        }
        out
    }
}

/// A fan of faces around a vertex, by its sheet and its lowest face.
type Fan = (u32, u32);

fn find(parent: &mut [u32], mut x: u32) -> u32 {
    while parent[x as usize] != x {
        let p = parent[parent[x as usize] as usize];
        parent[x as usize] = p;
        x = p;
    }
    x
}

/// Every (edge, face) of `faces` (edges as `[low, high]` vertex pairs, degenerate edges
/// left out), sorted: bucketed by the edge's low vertex (a counting sort), each bucket
/// sorted.
fn edge_faces_sorted(faces: &[[u32; 3]], num_vertices: usize) -> Vec<([u32; 2], u32)> {
    let edges = |t: [u32; 3]| {
        (0..3).filter_map(move |k| {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            (a != b).then(|| [a.min(b), a.max(b)])
        })
    };
    let (mut half, start) = crate::bucket::bucket_by_key(num_vertices, |visit| {
        for (f, &t) in faces.iter().enumerate() {
            for e in edges(t) {
                visit(e[0] as usize, (e, f as u32));
            }
        }
    });
    for b in start.windows(2) {
        half[b[0] as usize..b[1] as usize].sort_unstable();
    }
    half
}

/// The mesh without duplicates, split into manifold sheets (module docs); `None` when it has
/// no duplicate face and no non-manifold edge.
pub fn split(mesh: &TriMesh) -> Option<Sheets> {
    split_given(mesh, duplicate_faces(mesh))
}

/// Whether a face repeats a vertex.
fn repeats_a_vertex(t: &[u32; 3]) -> bool {
    t[0] == t[1] || t[1] == t[2] || t[0] == t[2]
}

/// The collapsed faces to drop (module docs), each with the lowest face that is not
/// `dropped`, repeats no vertex and has its edge, in face order.
fn collapsed_faces(faces: &[[u32; 3]], dropped: &[bool]) -> Vec<(FaceId, FaceId)> {
    // (edge, face) of the candidates, sorted by edge.
    let mut wanted: Vec<([u32; 2], u32)> = faces
        .iter()
        .enumerate()
        .filter(|&(f, t)| !dropped[f] && repeats_a_vertex(t))
        .filter_map(|(f, t)| {
            let (lo, hi) = (t.iter().min()?, t.iter().max()?);
            (lo != hi).then_some(([*lo, *hi], f as u32))
        })
        .collect();
    if wanted.is_empty() {
        return Vec::new();
    }
    wanted.sort_unstable();
    // The lowest proper kept face on each wanted edge (faces are visited in ascending order).
    let mut by: Vec<Option<FaceId>> = vec![None; wanted.len()];
    for (f, t) in faces.iter().enumerate() {
        if dropped[f] || repeats_a_vertex(t) {
            continue;
        }
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let e = [a.min(b), a.max(b)];
            let lo = wanted.partition_point(|w| w.0 < e);
            for i in lo..wanted.len() {
                if wanted[i].0 != e {
                    break;
                }
                by[i].get_or_insert(FaceId(f as u32));
            }
        }
    }
    let mut out: Vec<(FaceId, FaceId)> = wanted
        .iter()
        .zip(&by)
        .filter_map(|(w, b)| b.map(|b| (FaceId(w.1), b)))
        .collect();
    out.sort_unstable();
    out
}

/// [`split`] with the mesh's [`duplicate_faces`] already found.
fn split_given(mesh: &TriMesh, duplicates: Vec<(FaceId, FaceId)>) -> Option<Sheets> {
    let mut dropped = vec![false; mesh.num_faces()];
    for &(d, _) in &duplicates {
        dropped[d.to_usize()] = true;
    }
    let collapsed = collapsed_faces(mesh.faces(), &dropped);
    for &(c, _) in &collapsed {
        dropped[c.to_usize()] = true;
    }
    let face_origin: Vec<u32> = (0..mesh.num_faces() as u32)
        .filter(|&f| !dropped[f as usize])
        .collect();
    let faces: Vec<[u32; 3]> = face_origin
        .iter()
        .map(|&f| mesh.faces()[f as usize])
        .collect();
    let mut half = edge_faces_sorted(&faces, mesh.num_vertices());
    half.dedup();
    let mut parent: Vec<u32> = (0..faces.len() as u32).collect();
    let mut non_manifold: Vec<[u32; 2]> = Vec::new();
    let mut i = 0;
    while i < half.len() {
        let mut j = i + 1;
        while j < half.len() && half[j].0 == half[i].0 {
            j += 1;
        }
        match j - i {
            2 => {
                let (x, y) = (
                    find(&mut parent, half[i].1),
                    find(&mut parent, half[i + 1].1),
                );
                let (lo, hi) = (x.min(y), x.max(y));
                parent[hi as usize] = lo;
            }
            n if n > 2 => non_manifold.push(half[i].0),
            _ => {}
        }
        i = j;
    }
    if duplicates.is_empty() && collapsed.is_empty() && non_manifold.is_empty() {
        return None;
    }
    // Sheets numbered by their lowest face (roots are the lowest face of their set).
    let mut sheet = vec![u32::MAX; faces.len()];
    let mut num_sheets = 0u32;
    for f in 0..faces.len() {
        let r = find(&mut parent, f as u32) as usize;
        if sheet[r] == u32::MAX {
            sheet[r] = num_sheets;
            num_sheets += 1;
        }
        sheet[f] = sheet[r];
    }
    // Vertices at the ends of non-manifold edges: one copy per fan but the lowest (a fan: the
    // vertex's faces joined across its manifold edges; normally one per sheet there).
    let mut on_edge = vec![false; mesh.num_vertices()];
    for e in &non_manifold {
        on_edge[e[0] as usize] = true;
        on_edge[e[1] as usize] = true;
    }
    let mut uses: Vec<(u32, u32)> = Vec::new(); // (vertex, face)
    for (f, t) in faces.iter().enumerate() {
        for &v in t {
            if on_edge[v as usize] {
                uses.push((v, f as u32));
            }
        }
    }
    uses.sort_unstable();
    uses.dedup();
    // Whether the edge (v, w) has exactly two faces (`half` is sorted by edge, then face).
    let manifold = |v: u32, w: u32| {
        let e = [v.min(w), v.max(w)];
        let lo = half.partition_point(|h| h.0 < e);
        let hi = half.partition_point(|h| h.0 <= e);
        hi - lo == 2
    };
    // For each use, its fan's key (sheet, lowest face of the fan), then one copy per key of a
    // vertex but its first (in the order of the vertex, then of the key).
    let mut fan_of: Vec<Fan> = vec![(0, 0); uses.len()];
    let mut start = 0;
    while start < uses.len() {
        let v = uses[start].0;
        let end = start + uses[start..].partition_point(|u| u.0 == v);
        let local = &uses[start..end];
        // Union-find over the local indices, which follow the face order.
        let mut root: Vec<u32> = (0..local.len() as u32).collect();
        for i in 0..local.len() {
            for j in i + 1..local.len() {
                let (fi, fj) = (faces[local[i].1 as usize], faces[local[j].1 as usize]);
                let joined = fi
                    .iter()
                    .any(|&w| w != v && fj.contains(&w) && manifold(v, w));
                if joined {
                    let (x, y) = (find(&mut root, i as u32), find(&mut root, j as u32));
                    // The root stays the lower index: the fan's lowest face.
                    root[x.max(y) as usize] = x.min(y);
                }
            }
        }
        for i in 0..local.len() {
            let r = find(&mut root, i as u32) as usize;
            fan_of[start + i] = (sheet[local[r].1 as usize], local[r].1);
        }
        start = end;
    }
    let mut keys: Vec<(u32, Fan)> = uses
        .iter()
        .zip(&fan_of)
        .map(|(&(v, _), &k)| (v, k))
        .collect();
    keys.sort_unstable();
    keys.dedup();
    let mut positions = mesh.positions().to_vec();
    let mut vertex_origin: Vec<u32> = (0..mesh.num_vertices() as u32).collect();
    let mut copy: Vec<((u32, Fan), u32)> = Vec::new(); // ((vertex, fan), new vertex)
    for (k, &(v, fan)) in keys.iter().enumerate() {
        if k > 0 && keys[k - 1].0 == v {
            copy.push(((v, fan), positions.len() as u32));
            positions.push(mesh.positions()[v as usize]);
            vertex_origin.push(v);
        }
    }
    let mut faces = faces;
    for (&(v, f), &fan) in uses.iter().zip(&fan_of) {
        if let Ok(k) = copy.binary_search_by_key(&(v, fan), |c| c.0) {
            for x in faces[f as usize].iter_mut().filter(|x| **x == v) {
                *x = copy[k].1;
            }
        }
    }
    let mesh = TriMesh::new(positions, faces).expect("the positions are the mesh's own");
    tracing::debug!(
        duplicates = duplicates.len(),
        collapsed = collapsed.len(),
        non_manifold = non_manifold.len(),
        sheets = num_sheets,
        "split into sheets"
    );
    Some(Sheets {
        mesh,
        face_origin,
        vertex_origin,
        duplicates,
        collapsed,
        non_manifold_edges: non_manifold.len(),
        num_sheets: num_sheets as usize,
        sheet,
    })
}

/// [`split`] for a mesh whose [`Topology`] is at hand (built on `mesh` with non-manifold
/// edges allowed): the same result, found without [`split`]'s edge sort when the topology has
/// no non-manifold edge and the mesh no duplicate face and no face repeating a vertex. (An
/// edge of [`split`] is an edge of the topology, and its faces, counted once each, are at most
/// the topology's half-edges along it: with no edge of three half-edges there is no
/// non-manifold edge, and only a duplicate or a collapsed face could call for a split.)
///
/// # Panics
/// When `topo` is not of a mesh with `mesh`'s face count.
pub fn split_with_topology(mesh: &TriMesh, topo: &Topology) -> Option<Sheets> {
    assert_eq!(
        topo.num_faces(),
        mesh.num_faces(),
        "the mesh's own topology"
    );
    let duplicates = duplicate_faces(mesh);
    if topo.non_manifold_edges().is_empty()
        && duplicates.is_empty()
        && !mesh.faces().iter().any(repeats_a_vertex)
    {
        return None;
    }
    split_given(mesh, duplicates)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two unit squares (four triangles) meeting at the edge (0, 1), and a third square on the
    /// same edge.
    fn book(pages: usize) -> TriMesh {
        let mut p = vec![[0.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
        let mut f = Vec::new();
        for k in 0..pages {
            let a = k as f64 * std::f64::consts::TAU / pages as f64;
            let n = p.len() as u32;
            p.push([a.cos(), a.sin(), 0.0]);
            p.push([a.cos(), a.sin(), 1.0]);
            f.push([0, n, n + 1]);
            f.push([0, n + 1, 1]);
        }
        TriMesh::from_arrays(&p, &f).unwrap()
    }

    #[test]
    fn a_manifold_mesh_needs_nothing() {
        assert!(split(&book(2)).is_none());
    }

    #[test]
    fn the_topology_shortcut_splits_as_split_does() {
        let topo =
            |m: &TriMesh| Topology::with_options(m, crate::TopologyOptions::LENIENT).unwrap();
        let p = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [1.0, 1.0, 0.0],
        ];
        let meshes = [
            book(2),
            book(3),
            book(5),
            // A duplicate face (reversed), no non-manifold edge.
            TriMesh::from_arrays(&p, &[[0, 1, 2], [2, 1, 0]]).unwrap(),
            // A duplicate beside a neighbour: the edge (1, 2) has three faces in the topology.
            TriMesh::from_arrays(&p, &[[0, 1, 2], [1, 3, 2], [0, 2, 1]]).unwrap(),
            // A degenerate face along the edge (1, 2): three half-edges, two faces.
            TriMesh::from_arrays(&p, &[[0, 1, 2], [1, 3, 2], [1, 2, 2]]).unwrap(),
        ];
        for m in &meshes {
            assert_eq!(split_with_topology(m, &topo(m)), split(m));
        }
        assert!(split_with_topology(&meshes[0], &topo(&meshes[0])).is_none());
        assert!(split_with_topology(&meshes[3], &topo(&meshes[3])).is_some());
    }

    #[test]
    fn three_pages_on_one_edge_are_three_sheets() {
        let m = book(3);
        let s = split(&m).unwrap();
        assert_eq!((s.num_sheets, s.non_manifold_edges), (3, 1));
        assert_eq!(s.sheet, [0, 0, 1, 1, 2, 2]);
        // Each sheet has its own copy of vertices 0 and 1.
        assert_eq!(s.mesh.num_vertices(), m.num_vertices() + 4);
        assert_eq!(&s.vertex_origin[m.num_vertices()..], [0, 0, 1, 1]);
        for (f, t) in s.mesh.faces().iter().enumerate() {
            let o = m.faces()[s.face_origin[f] as usize];
            for k in 0..3 {
                assert_eq!(s.vertex_origin[t[k] as usize], o[k]);
            }
        }
        // No vertex is used by two sheets.
        let mut owner = vec![u32::MAX; s.mesh.num_vertices()];
        for (t, &sh) in s.mesh.faces().iter().zip(&s.sheet) {
            for &v in t {
                assert!(owner[v as usize] == u32::MAX || owner[v as usize] == sh);
                owner[v as usize] = sh;
            }
        }
        assert!(split(&s.mesh).is_none());
    }

    #[test]
    fn duplicates_are_dropped_and_take_their_twin_s_label() {
        let m = book(2);
        let mut f = m.faces().to_vec();
        f.insert(1, [f[0][1], f[0][2], f[0][0]]); // face 1 repeats face 0
        f.push([f[3][2], f[3][1], f[3][0]]); // face 5 repeats face 3, reversed
        let p: Vec<[f64; 3]> = m.positions().iter().map(|v| v.to_array()).collect();
        let d = TriMesh::from_arrays(&p, &f).unwrap();
        let s = split(&d).unwrap();
        assert_eq!(s.face_origin, [0, 2, 3, 4]);
        assert_eq!(s.non_manifold_edges, 0);
        assert_eq!(s.num_sheets, 1);
        assert_eq!(s.mesh.num_vertices(), d.num_vertices());
        assert_eq!(s.to_original(&[1, 2, 3, 4]), [1, 1, 2, 3, 4, 3]);
    }

    /// A flat grid of 3 x 8 vertices (two triangles a cell), with `rename` applied to every
    /// face's vertices.
    fn grid(rename: impl Fn(u32) -> u32) -> TriMesh {
        let mut p = Vec::new();
        for r in 0..3 {
            for c in 0..8 {
                p.push([c as f64, r as f64, 0.0]);
            }
        }
        let mut f = Vec::new();
        for r in 0..2 {
            for c in 0..7 {
                let id = |r: u32, c: u32| rename(r * 8 + c);
                let (a, b, cc, d) = (id(r, c), id(r, c + 1), id(r + 1, c + 1), id(r + 1, c));
                f.push([a, b, cc]);
                f.push([a, cc, d]);
            }
        }
        TriMesh::from_arrays(&p, &f).unwrap()
    }

    #[test]
    fn a_collapsed_edge_leaves_one_sheet_without_its_slivers() {
        // The inner edge (10, 11) collapsed: 11 renamed 10.
        let m = grid(|v| if v == 11 { 10 } else { v });
        let slivers: Vec<usize> = (0..m.num_faces())
            .filter(|&f| repeats_a_vertex(&m.faces()[f]))
            .collect();
        assert_eq!(slivers.len(), 2);
        let s = split(&m).expect("two collapsed faces to drop");
        assert_eq!((s.num_sheets, s.non_manifold_edges), (1, 0));
        assert!(s.duplicates.is_empty());
        assert_eq!(
            s.collapsed
                .iter()
                .map(|c| c.0.to_usize())
                .collect::<Vec<_>>(),
            slivers
        );
        assert_eq!(s.mesh.num_faces(), m.num_faces() - 2);
        assert_eq!(s.mesh.num_vertices(), m.num_vertices());
        // Each sliver takes the label of the lowest other face on its edge.
        for &(c, by) in &s.collapsed {
            let t = m.faces()[c.to_usize()];
            let u = m.faces()[by.to_usize()];
            assert!(!repeats_a_vertex(&u));
            assert_eq!(t.iter().filter(|v| u.contains(v)).count(), 3);
            let lower = (0..by.to_usize()).any(|g| {
                let w = m.faces()[g];
                !repeats_a_vertex(&w) && t.iter().all(|v| w.contains(v))
            });
            assert!(!lower, "{by:?} is not the lowest face on {c:?}'s edge");
        }
        let labels: Vec<u32> = (0..s.mesh.num_faces() as u32).collect();
        let back = s.to_original(&labels);
        for &(c, by) in &s.collapsed {
            assert_eq!(back[c.to_usize()], back[by.to_usize()]);
        }
        // The split mesh is manifold: nothing left to split.
        assert!(split(&s.mesh).is_none());
        let topo = Topology::with_options(&m, crate::TopologyOptions::LENIENT).unwrap();
        assert_eq!(split_with_topology(&m, &topo), Some(s));
    }

    #[test]
    fn a_face_on_one_vertex_or_alone_stays() {
        let p = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        // A point face and a face on one edge with no proper face beside it: nothing to drop.
        let m = TriMesh::from_arrays(&p, &[[0, 1, 2], [2, 2, 2]]).unwrap();
        assert!(split(&m).is_none());
        let m = TriMesh::from_arrays(&p, &[[0, 1, 1]]).unwrap();
        assert!(split(&m).is_none());
        let topo = Topology::with_options(&m, crate::TopologyOptions::LENIENT).unwrap();
        assert!(split_with_topology(&m, &topo).is_none());
    }

    /// A flat grid of 3 x 8 vertices (two triangles a cell) with its inner edge (13, 14)
    /// glued onto the inner edge (9, 10): four faces of one connected sheet meet on the edge
    /// (9, 10), as where a simplifier pinches a surface. Vertices 13 and 14 are left unused.
    fn pinched_grid() -> TriMesh {
        grid(|v| match v {
            13 => 9,
            14 => 10,
            v => v,
        })
    }

    #[test]
    fn a_sheet_pinched_along_an_edge_is_cut_apart_there() {
        let m = pinched_grid();
        let on_rung = |mesh: &TriMesh| {
            mesh.faces()
                .iter()
                .filter(|t| t.contains(&9) && t.contains(&10))
                .count()
        };
        assert_eq!(on_rung(&m), 4);
        let s = split(&m).expect("a non-manifold edge");
        assert_eq!((s.num_sheets, s.non_manifold_edges), (1, 1));
        // Each end of the rung gets one copy, for the second fan.
        assert_eq!(s.mesh.num_vertices(), m.num_vertices() + 2);
        assert_eq!(on_rung(&s.mesh), 2);
        // Nothing left to split: segmenting the split mesh does not split it again.
        assert!(split(&s.mesh).is_none());
        assert_eq!(
            s.to_original(&vec![3; s.mesh.num_faces()]).len(),
            m.num_faces()
        );
    }
}
