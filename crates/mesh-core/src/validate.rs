//! Mesh validation: a report of everything later stages may trip over, with typed issues that
//! carry the face and edge ids.
//!
//! The readers already reject what makes a mesh meaningless (non-finite coordinates, indices
//! out of range, faces with fewer than three corners: [`MeshError::NonFinite`],
//! [`MeshError::IndexOutOfRange`], [`MeshError::TooFewCorners`] or a reader's
//! [`MeshError::Parse`] naming the line). [`validate`] reports the rest:
//!
//! | issue | severity | policy |
//! | --- | --- | --- |
//! | zero-area (degenerate) faces | warning | `area <= ε · (longest edge)²`, ε = [`ValidationOptions::degenerate_epsilon`] |
//! | duplicate faces (same three vertices) | warning | |
//! | non-manifold edges (3+ faces) | **error** unless [`ValidationOptions::allow_non_manifold`] | [`ValidationReport::check`] |
//! | inconsistent orientation | warning | two faces traverse their shared edge the same way |
//! | boundary edges and loops | info | valid input for every stage |
//! | several components | info | valid input for every stage |
//! | isolated vertices | info | in no face |
//!
//! The degenerate test is relative to each face's own size, so it does not depend on the
//! mesh's units and a small but well-shaped face is not degenerate: it flags faces whose height
//! is below `2 ε` times their longest edge (collinear corners, repeated vertices).

use crate::error::MeshError;
use crate::ids::{EdgeId, FaceId, VertexId};
use crate::mesh::TriMesh;
use crate::topology::{Topology, TopologyOptions};

/// Options for [`validate_with`].
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct ValidationOptions {
    /// A face is degenerate when `area <= degenerate_epsilon * longest_edge²` (its height is
    /// below `2 * degenerate_epsilon` times its longest edge). Default value: `1e-10`.
    pub degenerate_epsilon: f64,
    /// Whether non-manifold edges are acceptable to [`ValidationReport::check`].
    /// Default value: `false`.
    pub allow_non_manifold: bool,
}

impl ValidationOptions {
    /// The default options.
    pub const DEFAULT: Self = Self {
        degenerate_epsilon: 1e-10,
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

impl Default for ValidationOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// How serious an [`Issue`] is.
#[derive(Copy, Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    /// Worth knowing; every stage accepts it.
    Info,
    /// Accepted, but results near it may be poor.
    Warning,
    /// Rejected by [`ValidationReport::check`] (unless opted in).
    Error,
}

/// One finding of [`validate`].
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Issue {
    /// A face with (relatively) zero area.
    DegenerateFace {
        /// The face.
        face: FaceId,
        /// Its area.
        area: f64,
    },
    /// A face with the same three vertices as an earlier one (in either orientation).
    DuplicateFace {
        /// The later face.
        face: FaceId,
        /// The first face with these vertices.
        first: FaceId,
    },
    /// An edge shared by more than two faces.
    NonManifoldEdge {
        /// The edge's end vertices (smaller id first).
        vertices: [VertexId; 2],
        /// Every face on it, ascending.
        faces: Vec<FaceId>,
    },
    /// Two faces that traverse their shared edge in the same direction.
    InconsistentOrientation {
        /// The edge.
        edge: EdgeId,
        /// The two faces.
        faces: [FaceId; 2],
    },
    /// The surface has a boundary.
    Boundary {
        /// Number of boundary edges.
        edges: usize,
        /// Number of boundary loops.
        loops: usize,
    },
    /// The faces form several edge-connected components.
    Components {
        /// How many.
        count: usize,
    },
    /// Vertices that belong to no face.
    IsolatedVertices {
        /// How many.
        count: usize,
    },
}

impl Issue {
    /// The issue's severity (non-manifold edges are errors; see [`ValidationReport::check`]).
    pub fn severity(&self) -> Severity {
        match self {
            Issue::NonManifoldEdge { .. } => Severity::Error,
            Issue::DegenerateFace { .. }
            | Issue::DuplicateFace { .. }
            | Issue::InconsistentOrientation { .. } => Severity::Warning,
            Issue::Boundary { .. } | Issue::Components { .. } | Issue::IsolatedVertices { .. } => {
                Severity::Info
            }
        }
    }
}

impl std::fmt::Display for Issue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Issue::DegenerateFace { face, area } => {
                write!(f, "face {face} is degenerate (area {area:e})")
            }
            Issue::DuplicateFace { face, first } => {
                write!(f, "face {face} duplicates face {first}")
            }
            Issue::NonManifoldEdge { vertices, faces } => {
                let list: Vec<String> = faces.iter().map(|x| x.to_string()).collect();
                write!(
                    f,
                    "edge {}-{} is shared by {} faces ({})",
                    vertices[0],
                    vertices[1],
                    faces.len(),
                    list.join(", ")
                )
            }
            Issue::InconsistentOrientation { edge, faces } => write!(
                f,
                "faces {} and {} disagree on orientation across edge {edge}",
                faces[0], faces[1]
            ),
            Issue::Boundary { edges, loops } => {
                write!(f, "{edges} boundary edges in {loops} loops")
            }
            Issue::Components { count } => write!(f, "{count} connected components"),
            Issue::IsolatedVertices { count } => write!(f, "{count} vertices in no face"),
        }
    }
}

/// The result of [`validate`].
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct ValidationReport {
    /// Vertex count.
    pub num_vertices: usize,
    /// Face count.
    pub num_faces: usize,
    /// Unique undirected edge count.
    pub num_edges: usize,
    /// Every issue found, grouped by kind in the order of [`Issue`]'s variants, each group in
    /// face or edge order.
    pub issues: Vec<Issue>,
    /// Number of edge-connected components.
    pub components: usize,
    /// Number of boundary edges.
    pub boundary_edges: usize,
    /// Number of boundary loops.
    pub boundary_loops: usize,
    /// Euler characteristic `V - E + F` (vertices in no face not counted).
    pub euler_characteristic: i64,
    /// The options used.
    pub options: ValidationOptions,
}

impl ValidationReport {
    /// Issues of one severity.
    pub fn issues_of(&self, severity: Severity) -> impl Iterator<Item = &Issue> {
        self.issues.iter().filter(move |i| i.severity() == severity)
    }

    /// The degenerate faces.
    pub fn degenerate_faces(&self) -> Vec<FaceId> {
        self.issues
            .iter()
            .filter_map(|i| match i {
                Issue::DegenerateFace { face, .. } => Some(*face),
                _ => None,
            })
            .collect()
    }

    /// Number of duplicate faces.
    pub fn duplicate_faces(&self) -> usize {
        self.count(|i| matches!(i, Issue::DuplicateFace { .. }))
    }

    /// Number of non-manifold edges.
    pub fn non_manifold_edges(&self) -> usize {
        self.count(|i| matches!(i, Issue::NonManifoldEdge { .. }))
    }

    /// Number of inconsistently oriented edges.
    pub fn inconsistent_edges(&self) -> usize {
        self.count(|i| matches!(i, Issue::InconsistentOrientation { .. }))
    }

    fn count(&self, pred: impl Fn(&Issue) -> bool) -> usize {
        self.issues.iter().filter(|i| pred(i)).count()
    }

    /// Whether no edge has more than two faces.
    pub fn is_edge_manifold(&self) -> bool {
        self.non_manifold_edges() == 0
    }

    /// Whether the surface has no boundary.
    pub fn is_closed(&self) -> bool {
        self.boundary_edges == 0
    }

    /// Applies the policy: non-manifold edges are an error unless
    /// [`ValidationOptions::allow_non_manifold`]; everything else is accepted.
    ///
    /// # Errors
    /// [`MeshError::NonManifoldEdge`] for the first non-manifold edge.
    pub fn check(&self) -> Result<(), MeshError> {
        if self.options.allow_non_manifold {
            return Ok(());
        }
        for i in &self.issues {
            if let Issue::NonManifoldEdge { vertices, faces } = i {
                return Err(MeshError::NonManifoldEdge {
                    a: vertices[0],
                    b: vertices[1],
                    count: faces.len(),
                    first: faces[0],
                    second: faces[1],
                    third: faces[2],
                });
            }
        }
        Ok(())
    }
}

/// Validates a mesh with the default options.
pub fn validate(mesh: &TriMesh) -> ValidationReport {
    validate_with(mesh, &ValidationOptions::DEFAULT)
}

/// Validates a mesh.
pub fn validate_with(mesh: &TriMesh, options: &ValidationOptions) -> ValidationReport {
    let topo = Topology::with_options(mesh, TopologyOptions::LENIENT)
        .expect("non-manifold edges are allowed, so building the topology cannot fail");
    let mut issues = Vec::new();

    for f in 0..mesh.num_faces() {
        let fid = FaceId::new(f);
        let [a, b, c] = mesh.triangle(fid);
        let longest = (b - a)
            .length_squared()
            .max((c - b).length_squared())
            .max((a - c).length_squared());
        let area = mesh.face_area(fid);
        let [i, j, k] = mesh.faces()[f];
        if i == j || j == k || k == i || area <= options.degenerate_epsilon * longest {
            issues.push(Issue::DegenerateFace { face: fid, area });
        }
    }

    // Duplicates: faces with the same sorted vertex triple, reported against the first.
    let mut keyed: Vec<([u32; 3], u32)> = mesh
        .faces()
        .iter()
        .enumerate()
        .map(|(f, t)| {
            let mut k = *t;
            k.sort_unstable();
            (k, f as u32)
        })
        .collect();
    keyed.sort_unstable();
    let mut dups = Vec::new();
    for w in keyed.chunk_by(|x, y| x.0 == y.0) {
        for &(_, f) in &w[1..] {
            dups.push((f, w[0].1));
        }
    }
    dups.sort_unstable();
    issues.extend(dups.into_iter().map(|(f, first)| Issue::DuplicateFace {
        face: FaceId(f),
        first: FaceId(first),
    }));

    for &e in topo.non_manifold_edges() {
        let [a, b] = topo.edge_vertices(e);
        let faces: Vec<FaceId> = topo
            .vertex_faces(a)
            .iter()
            .filter(|&&f| mesh.faces()[f as usize].contains(&b.0))
            .map(|&f| FaceId(f))
            .collect();
        issues.push(Issue::NonManifoldEdge {
            vertices: [a, b],
            faces,
        });
    }

    for &e in topo.inconsistent_edges() {
        let [f0, f1] = topo.edge_faces(e);
        issues.push(Issue::InconsistentOrientation {
            edge: e,
            faces: [f0, f1],
        });
    }

    let boundary_edges = topo.boundary_edges().len();
    let boundary_loops = topo.boundary_loops().len();
    if boundary_edges > 0 {
        issues.push(Issue::Boundary {
            edges: boundary_edges,
            loops: boundary_loops,
        });
    }
    if topo.num_components() > 1 {
        issues.push(Issue::Components {
            count: topo.num_components(),
        });
    }
    let isolated = (0..mesh.num_vertices())
        .filter(|&v| topo.vertex_faces(VertexId::new(v)).is_empty())
        .count();
    if isolated > 0 {
        issues.push(Issue::IsolatedVertices { count: isolated });
    }

    ValidationReport {
        num_vertices: mesh.num_vertices(),
        num_faces: mesh.num_faces(),
        num_edges: topo.num_edges(),
        issues,
        components: topo.num_components(),
        boundary_edges,
        boundary_loops,
        euler_characteristic: topo.euler_characteristic(),
        options: *options,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn octahedron_faces() -> Vec<[u32; 3]> {
        vec![
            [0, 2, 4],
            [2, 1, 4],
            [1, 3, 4],
            [3, 0, 4],
            [2, 0, 5],
            [1, 2, 5],
            [3, 1, 5],
            [0, 3, 5],
        ]
    }

    fn octahedron_positions() -> Vec<[f64; 3]> {
        vec![
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
        ]
    }

    #[test]
    fn clean_closed_mesh_has_no_issues() {
        let m = TriMesh::from_arrays(&octahedron_positions(), &octahedron_faces()).unwrap();
        let r = validate(&m);
        assert!(r.issues.is_empty(), "{:?}", r.issues);
        assert!(r.is_closed() && r.is_edge_manifold());
        assert_eq!(
            (r.num_edges, r.components, r.euler_characteristic),
            (12, 1, 2)
        );
        r.check().unwrap();
    }

    #[test]
    fn finds_each_issue_with_its_ids() {
        let mut p = octahedron_positions();
        // Vertex 6 is on the segment 0-2 (a degenerate face), vertex 7 is isolated.
        p.push([0.5, 0.5, 0.0]);
        p.push([9.0, 9.0, 9.0]);
        let mut f = octahedron_faces();
        f[3] = [0, 3, 4]; // flipped: disagrees with faces 0 and 7
        f.push([0, 6, 2]); // face 8: degenerate, and makes edge 0-2 non-manifold
        f.push([4, 2, 0]); // face 9: duplicates face 0, and edge 0-2 again
        let m = TriMesh::from_arrays(&p, &f).unwrap();
        let r = validate(&m);
        assert_eq!(r.degenerate_faces(), [FaceId(8)]);
        assert!(r.issues.contains(&Issue::DuplicateFace {
            face: FaceId(9),
            first: FaceId(0)
        }));
        let nm: Vec<_> = r
            .issues
            .iter()
            .filter_map(|i| match i {
                Issue::NonManifoldEdge { vertices, faces } => Some((*vertices, faces.clone())),
                _ => None,
            })
            .collect();
        assert_eq!(
            nm,
            [
                (
                    [VertexId(0), VertexId(2)],
                    vec![FaceId(0), FaceId(4), FaceId(8), FaceId(9)]
                ),
                (
                    [VertexId(0), VertexId(4)],
                    vec![FaceId(0), FaceId(3), FaceId(9)]
                ),
                (
                    [VertexId(2), VertexId(4)],
                    vec![FaceId(0), FaceId(1), FaceId(9)]
                ),
            ]
        );
        assert!(r.inconsistent_edges() >= 2);
        assert!(r.issues.contains(&Issue::IsolatedVertices { count: 1 }));
        let e = r.check().unwrap_err();
        assert!(
            matches!(e, MeshError::NonManifoldEdge { count: 4, .. }),
            "{e}"
        );
        let ok = validate_with(&m, &ValidationOptions::LENIENT);
        ok.check().unwrap();
    }

    #[test]
    fn degenerate_test_is_scale_free() {
        // A thin but honest sliver is not degenerate at any scale; a collinear one is.
        for s in [1e-6, 1.0, 1e6] {
            let m = TriMesh::from_arrays(
                &[
                    [0.0, 0.0, 0.0],
                    [s, 0.0, 0.0],
                    [0.5 * s, 1e-4 * s, 0.0],
                    [2.0 * s, 0.0, 0.0],
                ],
                &[[0, 1, 2], [0, 1, 3]],
            )
            .unwrap();
            let r = validate(&m);
            assert_eq!(r.degenerate_faces(), [FaceId(1)], "scale {s}");
            assert!(r.issues.iter().any(|i| matches!(i, Issue::Boundary { .. })));
        }
    }
}
