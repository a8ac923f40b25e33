//! Adjacency derived once from a [`TriMesh`]: edges, face and vertex neighbourhoods, boundary
//! loops and connected components, all in flat arrays.

use crate::error::MeshError;
use crate::ids::{EdgeId, FaceId, VertexId};
use crate::mesh::TriMesh;

const NONE: u32 = u32::MAX;

/// Options for [`Topology::with_options`].
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub struct TopologyOptions {
    /// Accept edges shared by more than two faces. Such an edge keeps its first two faces (in
    /// face order) as its `edge_faces`; the others are recorded in
    /// [`Topology::non_manifold_edges`] and are not adjacent across it.
    ///
    /// Default value: `false` (a non-manifold edge is [`MeshError::NonManifoldEdge`]).
    pub allow_non_manifold: bool,
}

impl TopologyOptions {
    /// The default options.
    pub const DEFAULT: Self = Self {
        allow_non_manifold: false,
    };
    /// For meshes from the wild: the default options, accepting non-manifold edges
    /// ([`Self::allow_non_manifold`]).
    pub const LENIENT: Self = Self::DEFAULT.with_allow_non_manifold(true);

    /// Sets [`Self::allow_non_manifold`].
    pub const fn with_allow_non_manifold(mut self, allow: bool) -> Self {
        self.allow_non_manifold = allow;
        self
    }
}

impl Default for TopologyOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Connectivity of a [`TriMesh`].
///
/// Edges are the unique undirected vertex pairs `(a, b)` with `a < b`, sorted by `(a, b)`.
/// Corner `i` of face `f` spans edge [`Topology::face_edges`]`[f][i]` from corner `i` to corner
/// `i + 1 (mod 3)`. Vertex neighbourhoods are in compressed sparse row form, sorted by id.
#[derive(Clone, Debug)]
pub struct Topology {
    edges: Vec<[u32; 2]>,
    edge_faces: Vec<[u32; 2]>,
    face_edges: Vec<[u32; 3]>,
    face_faces: Vec<[u32; 3]>,
    vf_offsets: Vec<u32>,
    vf: Vec<u32>,
    vv_offsets: Vec<u32>,
    vv: Vec<u32>,
    ve: Vec<u32>,
    boundary_edges: Vec<EdgeId>,
    boundary_loops: Vec<Vec<VertexId>>,
    non_manifold_edges: Vec<EdgeId>,
    inconsistent_edges: Vec<EdgeId>,
    face_component: Vec<u32>,
    num_components: usize,
}

impl Topology {
    /// Builds the topology with default options: a non-manifold edge is an error. For meshes
    /// from the wild, `Topology::with_options(mesh, TopologyOptions::LENIENT)` accepts them (it
    /// is the topology `meshseg::segment` builds, `meshseg::segment::topology`).
    ///
    /// # Errors
    /// [`MeshError::NonManifoldEdge`] for the first edge (in edge order) shared by three or more
    /// faces.
    pub fn new(mesh: &TriMesh) -> Result<Self, MeshError> {
        Self::with_options(mesh, TopologyOptions::DEFAULT)
    }

    /// Builds the topology.
    ///
    /// # Errors
    /// As [`Topology::new`], unless `options.allow_non_manifold`.
    pub fn with_options(mesh: &TriMesh, options: TopologyOptions) -> Result<Self, MeshError> {
        let nv = mesh.num_vertices();
        let nf = mesh.num_faces();
        let faces = mesh.faces();

        // Half-edges bucketed by their smaller vertex (counting sort), then sorted by the larger
        // one: the edges come out in (a, b) order without a global sort.
        let mut off = vec![0u32; nv + 1];
        for tri in faces {
            for i in 0..3 {
                let (a, b) = (tri[i], tri[(i + 1) % 3]);
                off[a.min(b) as usize + 1] += 1;
            }
        }
        for i in 0..nv {
            off[i + 1] += off[i];
        }
        // (other vertex, face * 3 + corner)
        let mut he = vec![(0u32, 0u32); 3 * nf];
        let mut fill = off.clone();
        for (f, tri) in faces.iter().enumerate() {
            for i in 0..3 {
                let (a, b) = (tri[i], tri[(i + 1) % 3]);
                let lo = a.min(b) as usize;
                he[fill[lo] as usize] = (a.max(b), (3 * f + i) as u32);
                fill[lo] += 1;
            }
        }
        drop(fill);

        let mut edges = Vec::with_capacity(3 * nf / 2 + 8);
        let mut edge_faces: Vec<[u32; 2]> = Vec::with_capacity(3 * nf / 2 + 8);
        let mut face_edges = vec![[NONE; 3]; nf];
        let mut non_manifold_edges = Vec::new();
        let mut inconsistent_edges = Vec::new();
        // Faces beyond the first two of a non-manifold edge, joined to the first for the
        // components (both directions).
        let mut joined: Vec<(u32, u32)> = Vec::new();
        for a in 0..nv {
            let bucket = &mut he[off[a] as usize..off[a + 1] as usize];
            bucket.sort_unstable();
            let mut i = 0;
            while i < bucket.len() {
                let b = bucket[i].0;
                let mut j = i;
                while j < bucket.len() && bucket[j].0 == b {
                    j += 1;
                }
                let e = edges.len() as u32;
                edges.push([a as u32, b]);
                let group = &bucket[i..j];
                let f0 = group[0].1 / 3;
                let f1 = if group.len() > 1 {
                    group[1].1 / 3
                } else {
                    NONE
                };
                if group.len() > 2 {
                    if !options.allow_non_manifold {
                        return Err(MeshError::NonManifoldEdge {
                            a: VertexId(a as u32),
                            b: VertexId(b),
                            count: group.len(),
                            first: FaceId(f0),
                            second: FaceId(f1),
                            third: FaceId(group[2].1 / 3),
                        });
                    }
                    non_manifold_edges.push(EdgeId(e));
                    for &(_, code) in &group[2..] {
                        joined.push((f0, code / 3));
                        joined.push((code / 3, f0));
                    }
                }
                if group.len() == 2 {
                    // Consistently oriented neighbours traverse the shared edge in opposite
                    // directions.
                    let dir = |code: u32| {
                        let (f, c) = ((code / 3) as usize, (code % 3) as usize);
                        faces[f][c] == a as u32
                    };
                    if dir(group[0].1) == dir(group[1].1) {
                        inconsistent_edges.push(EdgeId(e));
                    }
                }
                for &(_, code) in group {
                    face_edges[(code / 3) as usize][(code % 3) as usize] = e;
                }
                edge_faces.push([f0, f1]);
                i = j;
            }
        }
        drop(he);

        // Face-face adjacency across each corner edge.
        let mut face_faces = vec![[NONE; 3]; nf];
        for f in 0..nf {
            for i in 0..3 {
                let [f0, f1] = edge_faces[face_edges[f][i] as usize];
                let g = if f0 == f as u32 { f1 } else { f0 };
                // Faces beyond the first two of a non-manifold edge get no neighbour there.
                face_faces[f][i] = if f0 == f as u32 || f1 == f as u32 {
                    g
                } else {
                    NONE
                };
            }
        }

        // Vertex -> faces (CSR, faces ascending).
        let mut vf_offsets = vec![0u32; nv + 1];
        for tri in faces {
            for &v in tri {
                vf_offsets[v as usize + 1] += 1;
            }
        }
        for i in 0..nv {
            vf_offsets[i + 1] += vf_offsets[i];
        }
        let mut vf = vec![0u32; 3 * nf];
        let mut fill = vf_offsets.clone();
        for (f, tri) in faces.iter().enumerate() {
            for &v in tri {
                // A face listing a vertex twice (degenerate) is recorded once per corner.
                vf[fill[v as usize] as usize] = f as u32;
                fill[v as usize] += 1;
            }
        }

        // Vertex -> vertices and the connecting edges (CSR, neighbours ascending).
        let mut vv_offsets = vec![0u32; nv + 1];
        for &[a, b] in &edges {
            if a != b {
                vv_offsets[a as usize + 1] += 1;
                vv_offsets[b as usize + 1] += 1;
            }
        }
        for i in 0..nv {
            vv_offsets[i + 1] += vv_offsets[i];
        }
        let mut vv = vec![0u32; vv_offsets[nv] as usize];
        let mut ve = vec![0u32; vv.len()];
        let mut fill = vv_offsets.clone();
        // Edges are sorted by (a, b): pushing b into a's list and a into b's list in edge order
        // leaves every list sorted (all smaller neighbours of b arrive before its larger ones).
        for (e, &[a, b]) in edges.iter().enumerate() {
            if a == b {
                continue;
            }
            vv[fill[b as usize] as usize] = a;
            ve[fill[b as usize] as usize] = e as u32;
            fill[b as usize] += 1;
        }
        for (e, &[a, b]) in edges.iter().enumerate() {
            if a == b {
                continue;
            }
            vv[fill[a as usize] as usize] = b;
            ve[fill[a as usize] as usize] = e as u32;
            fill[a as usize] += 1;
        }
        drop(fill);

        let boundary_edges: Vec<EdgeId> = edge_faces
            .iter()
            .enumerate()
            .filter(|(_, ef)| ef[1] == NONE)
            .map(|(e, _)| EdgeId(e as u32))
            .collect();
        let boundary_loops = trace_boundary_loops(faces, &edges, &edge_faces, &boundary_edges);

        joined.sort_unstable();
        joined.dedup();
        let (face_component, num_components) = face_components(&face_faces, &joined);

        Ok(Self {
            edges,
            edge_faces,
            face_edges,
            face_faces,
            vf_offsets,
            vf,
            vv_offsets,
            vv,
            ve,
            boundary_edges,
            boundary_loops,
            non_manifold_edges,
            inconsistent_edges,
            face_component,
            num_components,
        })
    }

    /// Number of vertices the topology was built for.
    #[inline]
    pub fn num_vertices(&self) -> usize {
        self.vf_offsets.len() - 1
    }

    /// Number of faces the topology was built for.
    #[inline]
    pub fn num_faces(&self) -> usize {
        self.face_edges.len()
    }

    /// Number of unique undirected edges.
    #[inline]
    pub fn num_edges(&self) -> usize {
        self.edges.len()
    }

    /// All edges as `[a, b]` with `a < b`, sorted.
    #[inline]
    pub fn edges(&self) -> &[[u32; 2]] {
        &self.edges
    }

    /// The length of every edge of `mesh` (the mesh this topology was built from), in edge
    /// order.
    pub fn edge_lengths(&self, mesh: &TriMesh) -> Vec<f64> {
        let pos = mesh.positions();
        self.edges
            .iter()
            .map(|&[a, b]| pos[a as usize].distance(pos[b as usize]))
            .collect()
    }

    /// The two end vertices of edge `e` (smaller id first).
    #[inline]
    pub fn edge_vertices(&self, e: EdgeId) -> [VertexId; 2] {
        let [a, b] = self.edges[e.to_usize()];
        [VertexId(a), VertexId(b)]
    }

    /// The one or two faces of edge `e`; the second is [`FaceId::NONE`] on the boundary.
    #[inline]
    pub fn edge_faces(&self, e: EdgeId) -> [FaceId; 2] {
        let [a, b] = self.edge_faces[e.to_usize()];
        [FaceId(a), FaceId(b)]
    }

    /// Raw `[face, face or u32::MAX]` per edge.
    #[inline]
    pub fn edge_faces_raw(&self) -> &[[u32; 2]] {
        &self.edge_faces
    }

    /// Whether edge `e` has only one face.
    #[inline]
    pub fn is_boundary_edge(&self, e: EdgeId) -> bool {
        self.edge_faces[e.to_usize()][1] == NONE
    }

    /// The edge of face `f` from corner `i` to corner `i + 1 (mod 3)`, for `i` in `0..3`.
    #[inline]
    pub fn face_edges(&self, f: FaceId) -> [EdgeId; 3] {
        let [a, b, c] = self.face_edges[f.to_usize()];
        [EdgeId(a), EdgeId(b), EdgeId(c)]
    }

    /// Raw edge indices per face.
    #[inline]
    pub fn face_edges_raw(&self) -> &[[u32; 3]] {
        &self.face_edges
    }

    /// The face across each corner edge of `f` ([`FaceId::NONE`] on the boundary).
    #[inline]
    pub fn face_neighbors(&self, f: FaceId) -> [FaceId; 3] {
        let [a, b, c] = self.face_faces[f.to_usize()];
        [FaceId(a), FaceId(b), FaceId(c)]
    }

    /// The faces across the edges of `f` that have one (up to three), in corner order.
    #[inline]
    pub fn adjacent_faces(&self, f: FaceId) -> impl Iterator<Item = FaceId> + '_ {
        self.face_neighbors(f).into_iter().filter(|g| g.is_some())
    }

    /// Raw face adjacency (`u32::MAX` for none).
    #[inline]
    pub fn face_neighbors_raw(&self) -> &[[u32; 3]] {
        &self.face_faces
    }

    /// The faces around vertex `v`, ascending.
    #[inline]
    pub fn vertex_faces(&self, v: VertexId) -> &[u32] {
        let i = v.to_usize();
        &self.vf[self.vf_offsets[i] as usize..self.vf_offsets[i + 1] as usize]
    }

    /// The neighbours of vertex `v`, ascending.
    #[inline]
    pub fn vertex_neighbors(&self, v: VertexId) -> &[u32] {
        let i = v.to_usize();
        &self.vv[self.vv_offsets[i] as usize..self.vv_offsets[i + 1] as usize]
    }

    /// The edges from vertex `v`, parallel to [`Topology::vertex_neighbors`].
    #[inline]
    pub fn vertex_edges(&self, v: VertexId) -> &[u32] {
        let i = v.to_usize();
        &self.ve[self.vv_offsets[i] as usize..self.vv_offsets[i + 1] as usize]
    }

    /// CSR arrays of the vertex graph: `(offsets, neighbours, edges)`.
    #[inline]
    pub fn vertex_graph(&self) -> (&[u32], &[u32], &[u32]) {
        (&self.vv_offsets, &self.vv, &self.ve)
    }

    /// The edge between `a` and `b`, if any.
    pub fn find_edge(&self, a: VertexId, b: VertexId) -> Option<EdgeId> {
        let nb = self.vertex_neighbors(a);
        nb.binary_search(&b.0)
            .ok()
            .map(|k| EdgeId(self.vertex_edges(a)[k]))
    }

    /// Edges with a single face.
    #[inline]
    pub fn boundary_edges(&self) -> &[EdgeId] {
        &self.boundary_edges
    }

    /// Closed boundary loops, each a vertex cycle in the direction its faces traverse it
    /// (first vertex not repeated), in order of their smallest edge.
    #[inline]
    pub fn boundary_loops(&self) -> &[Vec<VertexId>] {
        &self.boundary_loops
    }

    /// Whether the mesh has no boundary edge.
    #[inline]
    pub fn is_closed(&self) -> bool {
        self.boundary_edges.is_empty()
    }

    /// Edges shared by more than two faces (empty unless opted in).
    #[inline]
    pub fn non_manifold_edges(&self) -> &[EdgeId] {
        &self.non_manifold_edges
    }

    /// Interior edges whose two faces traverse them in the same direction (the faces disagree
    /// on orientation).
    #[inline]
    pub fn inconsistent_edges(&self) -> &[EdgeId] {
        &self.inconsistent_edges
    }

    /// The connected component (by shared edges) of each face, numbered in order of their
    /// lowest face. Faces are joined through every shared edge, non-manifold ones included (all
    /// the faces of such an edge are in one component, though only its first two are
    /// [`Topology::face_neighbors`]): a mesh whose sheets meet at a non-manifold edge is one
    /// object, and the stages that need a manifold neighbourhood see that edge as a boundary
    /// for the faces beyond its first two.
    #[inline]
    pub fn face_components(&self) -> &[u32] {
        &self.face_component
    }

    /// Number of edge-connected face components.
    #[inline]
    pub fn num_components(&self) -> usize {
        self.num_components
    }

    /// Euler characteristic `V - E + F` counting only vertices that belong to a face.
    pub fn euler_characteristic(&self) -> i64 {
        let used = (0..self.num_vertices())
            .filter(|&v| self.vf_offsets[v] != self.vf_offsets[v + 1])
            .count();
        used as i64 - self.edges.len() as i64 + self.face_edges.len() as i64
    }
}

/// Labels faces by edge-connected component, numbering components by their lowest face.
/// `joined` (sorted `(face, face)` pairs) adds the links through non-manifold edges.
fn face_components(face_faces: &[[u32; 3]], joined: &[(u32, u32)]) -> (Vec<u32>, usize) {
    let nf = face_faces.len();
    let mut comp = vec![NONE; nf];
    let mut stack = Vec::new();
    let mut n = 0u32;
    for seed in 0..nf {
        if comp[seed] != NONE {
            continue;
        }
        comp[seed] = n;
        stack.push(seed as u32);
        while let Some(f) = stack.pop() {
            for &g in &face_faces[f as usize] {
                if g != NONE && comp[g as usize] == NONE {
                    comp[g as usize] = n;
                    stack.push(g);
                }
            }
            if !joined.is_empty() {
                let start = joined.partition_point(|&(a, _)| a < f);
                for &(a, g) in &joined[start..] {
                    if a != f {
                        break;
                    }
                    if comp[g as usize] == NONE {
                        comp[g as usize] = n;
                        stack.push(g);
                    }
                }
            }
        }
        n += 1;
    }
    (comp, n as usize)
}

/// Traces boundary edges into loops following the faces' orientation.
fn trace_boundary_loops(
    faces: &[[u32; 3]],
    edges: &[[u32; 2]],
    edge_faces: &[[u32; 2]],
    boundary: &[EdgeId],
) -> Vec<Vec<VertexId>> {
    use std::collections::BTreeMap;
    // Directed boundary half-edges start -> (end, edge), as their single face traverses them.
    let mut out: BTreeMap<u32, Vec<(u32, u32)>> = BTreeMap::new();
    for &e in boundary {
        let [a, b] = edges[e.to_usize()];
        let f = edge_faces[e.to_usize()][0] as usize;
        let tri = faces[f];
        let forward = (0..3).any(|i| tri[i] == a && tri[(i + 1) % 3] == b);
        let (s, t) = if forward { (a, b) } else { (b, a) };
        out.entry(s).or_default().push((t, e.0));
    }
    let mut used = vec![false; edges.len()];
    let mut loops = Vec::new();
    for &e in boundary {
        if used[e.to_usize()] {
            continue;
        }
        let [a, b] = edges[e.to_usize()];
        let f = edge_faces[e.to_usize()][0] as usize;
        let tri = faces[f];
        let forward = (0..3).any(|i| tri[i] == a && tri[(i + 1) % 3] == b);
        let (start, mut cur) = if forward { (a, b) } else { (b, a) };
        used[e.to_usize()] = true;
        let mut lp = vec![VertexId(start)];
        while cur != start {
            lp.push(VertexId(cur));
            let next = out
                .get(&cur)
                .and_then(|list| list.iter().find(|&&(_, ed)| !used[ed as usize]));
            match next {
                Some(&(t, ed)) => {
                    used[ed as usize] = true;
                    cur = t;
                }
                // An open chain (inconsistent orientation): stop rather than loop.
                None => break,
            }
        }
        loops.push(lp);
    }
    loops
}

#[cfg(test)]
mod tests {
    use super::*;

    fn octahedron() -> TriMesh {
        TriMesh::from_arrays(
            &[
                [1.0, 0.0, 0.0],
                [-1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, -1.0, 0.0],
                [0.0, 0.0, 1.0],
                [0.0, 0.0, -1.0],
            ],
            &[
                [0, 2, 4],
                [2, 1, 4],
                [1, 3, 4],
                [3, 0, 4],
                [2, 0, 5],
                [1, 2, 5],
                [3, 1, 5],
                [0, 3, 5],
            ],
        )
        .unwrap()
    }

    #[test]
    fn closed_octahedron() {
        let m = octahedron();
        let t = Topology::new(&m).unwrap();
        assert_eq!(t.num_edges(), 12);
        assert!(t.is_closed());
        assert_eq!(t.euler_characteristic(), 2);
        assert_eq!(t.num_components(), 1);
        assert!(t.inconsistent_edges().is_empty());
        for e in 0..t.num_edges() {
            let [f0, f1] = t.edge_faces(EdgeId::new(e));
            assert!(f0.is_some() && f1.is_some() && f0 != f1);
        }
        assert_eq!(t.vertex_neighbors(VertexId(4)), &[0, 1, 2, 3]);
        assert_eq!(t.vertex_faces(VertexId(4)), &[0, 1, 2, 3]);
        let e = t.find_edge(VertexId(2), VertexId(0)).unwrap();
        assert_eq!(t.edge_vertices(e), [VertexId(0), VertexId(2)]);
        // Corner edges and neighbours agree.
        for f in 0..m.num_faces() {
            let f = FaceId::new(f);
            let [a, b, _] = m.face(f);
            let e0 = t.face_edges(f)[0];
            let mut ends = [a, b];
            ends.sort();
            assert_eq!(t.edge_vertices(e0), ends);
            let g = t.face_neighbors(f)[0];
            assert!(m.face(g).contains(&a) && m.face(g).contains(&b));
        }
    }

    #[test]
    fn open_fan_has_one_boundary_loop() {
        // Drop the four bottom faces: a square pyramid without its base.
        let m = octahedron();
        let (p, f) = m.into_parts();
        let m = TriMesh::new(p, f[..4].to_vec()).unwrap();
        let t = Topology::new(&m).unwrap();
        assert_eq!(t.boundary_edges().len(), 4);
        assert_eq!(t.boundary_loops().len(), 1);
        assert_eq!(t.boundary_loops()[0].len(), 4);
        assert_eq!(t.euler_characteristic(), 1);
    }

    #[test]
    fn non_manifold_is_an_error_unless_allowed() {
        let m = TriMesh::from_arrays(
            &[
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, -1.0, 0.0],
                [0.0, 0.0, 1.0],
            ],
            &[[0, 1, 2], [1, 0, 3], [0, 1, 4]],
        )
        .unwrap();
        let err = Topology::new(&m).unwrap_err();
        assert!(matches!(err, MeshError::NonManifoldEdge { count: 3, .. }));
        let t = Topology::with_options(&m, TopologyOptions::LENIENT).unwrap();
        assert_eq!(t.non_manifold_edges().len(), 1);
    }

    #[test]
    fn two_components() {
        let m = octahedron();
        let (mut p, mut f) = m.into_parts();
        let n = p.len() as u32;
        p.extend(p.clone().iter().map(|q| *q + glam::DVec3::X * 5.0));
        f.extend(f.clone().iter().map(|t| [t[0] + n, t[1] + n, t[2] + n]));
        let t = Topology::new(&TriMesh::new(p, f).unwrap()).unwrap();
        assert_eq!(t.num_components(), 2);
        assert_eq!(t.face_components()[0], 0);
        assert_eq!(t.face_components()[8], 1);
        assert_eq!(t.euler_characteristic(), 4);
    }
}
