//! Crease-loop parts: pieces of a component cut off from the rest by closed loops of sharp
//! concave edges, found without feature points (a boss on a plate, a bearing's rings, a
//! frame round an insert).
//!
//! An edge is a crease when its two faces fold inwards (the centroid of each face lies on the
//! inner side of the other's plane, as in the boundary refinement, [`crate::refine`]) by more
//! than [`CreaseOptions::min_angle`] between their normals. The faces of each connected
//! component are flooded across every edge but the creases; where the creases close into
//! loops the flood stops there and the component falls into pieces. The largest piece of a
//! component is its body; the others of at least [`CreaseOptions::min_fraction`] of the
//! component's area are parts. A crease loop with a gap lets the flood through, so only
//! closed loops cut: on smooth organic shapes the rule finds nothing.
//!
//! The paper has no such rule (its parts start from feature points). [`crate::lay_parts`]
//! lays the crease parts beside the handles, on the faces the feature points' parts left in
//! a body, under the same size and overlap rules.

use meshseg_mesh_core::{EdgeId, FaceId, Topology, TriMesh, VertexId};

/// Options of [`crease_parts`].
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct CreaseOptions {
    /// An edge is a crease when it is concave and its faces' normals differ by more than this
    /// angle, in degrees. Smooth surfaces of the benchmark's tessellations turn by a few
    /// degrees an edge; the creases where machined parts meet turn by 60 to 90.
    ///
    /// Default value: `50`.
    pub min_angle: f64,
    /// A piece smaller than this fraction of its component's area is no part (a dent, the
    /// fan of one vertex).
    ///
    /// Default value: `0.01`.
    pub min_fraction: f64,
}

impl CreaseOptions {
    /// The recommended values.
    pub const DEFAULT: Self = Self {
        min_angle: 50.0,
        min_fraction: 0.01,
    };
}

impl Default for CreaseOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// A piece cut off by crease loops.
#[derive(Clone, Debug, PartialEq)]
pub struct CreasePart {
    /// Its faces, in increasing order.
    pub faces: Vec<FaceId>,
    /// Its area.
    pub area: f64,
    /// The crease edges between it and the rest of its component (the loops that cut it
    /// off), each as its two vertices, in edge order.
    pub boundary: Vec<[VertexId; 2]>,
}

/// The crease-loop parts of `mesh` (module docs): by component, then largest first (ties to
/// the lowest face).
pub fn crease_parts(mesh: &TriMesh, topo: &Topology, options: &CreaseOptions) -> Vec<CreasePart> {
    let nf = mesh.num_faces();
    let normals = mesh.face_normals();
    let areas = mesh.face_areas();
    let cos_max = options.min_angle.to_radians().cos();
    let crease: Vec<bool> = topo
        .edge_faces_raw()
        .iter()
        .map(|&[f, g]| {
            if g == u32::MAX {
                return false;
            }
            let (nf_, ng) = (normals[f as usize], normals[g as usize]);
            if nf_ == meshseg_mesh_core::DVec3::ZERO || ng == meshseg_mesh_core::DVec3::ZERO {
                return false;
            }
            let (cf, cg) = (mesh.face_centroid(FaceId(f)), mesh.face_centroid(FaceId(g)));
            let concave = (cg - cf).dot(nf_) > 0.0;
            concave && nf_.dot(ng) < cos_max
        })
        .collect();
    // Flood the faces across the edges that are no crease.
    const NONE: u32 = u32::MAX;
    let mut seen = vec![false; nf];
    let mut pieces: Vec<(u32, Vec<FaceId>, f64)> = Vec::new(); // (component, faces, area)
    let comp = topo.face_components();
    let mut stack = Vec::new();
    for seed in 0..nf {
        if seen[seed] {
            continue;
        }
        seen[seed] = true;
        stack.push(seed as u32);
        let (mut faces, mut area) = (Vec::new(), 0.0);
        while let Some(f) = stack.pop() {
            faces.push(FaceId(f));
            area += areas[f as usize];
            let fe = topo.face_edges_raw()[f as usize];
            for e in fe {
                if crease[e as usize] {
                    continue;
                }
                let [a, b] = topo.edge_faces_raw()[e as usize];
                let g = if a == f { b } else { a };
                if g != NONE && !seen[g as usize] {
                    seen[g as usize] = true;
                    stack.push(g);
                }
            }
        }
        faces.sort_unstable();
        pieces.push((comp[seed], faces, area));
    }
    let mut comp_area = vec![0.0; topo.num_components()];
    for f in 0..nf {
        comp_area[comp[f] as usize] += areas[f];
    }
    // By component, largest first (ties: the lowest face), so a component's body leads.
    pieces.sort_by(|a, b| {
        a.0.cmp(&b.0)
            .then(b.2.total_cmp(&a.2))
            .then(a.1[0].cmp(&b.1[0]))
    });
    let mut out = Vec::new();
    let mut last_comp = None;
    let mut inside = vec![false; nf];
    for (c, faces, area) in pieces {
        // The first (largest) piece of each component is its body.
        if last_comp != Some(c) {
            last_comp = Some(c);
            continue;
        }
        if area >= options.min_fraction * comp_area[c as usize] {
            for f in &faces {
                inside[f.to_usize()] = true;
            }
            let mut edges: Vec<u32> = Vec::new();
            for f in &faces {
                for e in topo.face_edges_raw()[f.to_usize()] {
                    let [a, b] = topo.edge_faces_raw()[e as usize];
                    let outside = |g: u32| g != NONE && !inside[g as usize];
                    if crease[e as usize] && (outside(a) || outside(b)) {
                        edges.push(e);
                    }
                }
            }
            for f in &faces {
                inside[f.to_usize()] = false;
            }
            edges.sort_unstable();
            edges.dedup();
            let boundary = edges
                .into_iter()
                .map(|e| topo.edge_vertices(EdgeId(e)))
                .collect();
            out.push(CreasePart {
                faces,
                area,
                boundary,
            });
        }
    }
    tracing::debug!(parts = out.len(), "crease-loop parts");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A square plate `[-3, 3]^2` at z = 0 (a height field on a grid of spacing 0.5) with the
    /// vertices in `[-1, 1]^2` raised by `h`: a boss whose walls slope over one cell, with a
    /// concave loop at their foot and a convex one at their top.
    fn plate_with_boss(h: f64) -> TriMesh {
        let mut p = Vec::new();
        let mut f = Vec::new();
        let n = 13; // vertices a side
        let idx = |i: usize, j: usize| (i * n + j) as u32;
        for i in 0..n {
            for j in 0..n {
                let (x, y) = (-3.0 + 0.5 * i as f64, -3.0 + 0.5 * j as f64);
                let z = if x.abs() <= 1.0 && y.abs() <= 1.0 {
                    h
                } else {
                    0.0
                };
                p.push([x, y, z]);
            }
        }
        for i in 0..n - 1 {
            for j in 0..n - 1 {
                f.push([idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)]);
                f.push([idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)]);
            }
        }
        TriMesh::from_arrays(&p, &f).unwrap()
    }

    #[test]
    fn a_boss_is_cut_off_along_its_concave_foot() {
        let mesh = plate_with_boss(1.0);
        let topo = Topology::new(&mesh).unwrap();
        let parts = crease_parts(&mesh, &topo, &CreaseOptions::DEFAULT);
        assert_eq!(parts.len(), 1, "{parts:?}");
        // The boss: its top and its walls, the faces with a raised corner.
        let raised: Vec<FaceId> = (0..mesh.num_faces())
            .map(FaceId::new)
            .filter(|f| {
                mesh.faces()[f.to_usize()]
                    .iter()
                    .any(|&v| mesh.positions()[v as usize].z > 0.0)
            })
            .collect();
        assert_eq!(parts[0].faces, raised);
        // Its boundary is the foot's loop round the square |x|, |y| <= 1.5 (24 cell sides,
        // two corners cut by the grid's diagonals), every vertex on two of its edges.
        let b = &parts[0].boundary;
        assert_eq!(b.len(), 22, "{b:?}");
        let mut degree = std::collections::BTreeMap::<u32, usize>::new();
        for [u, v] in b {
            for w in [u, v] {
                let q = mesh.position(*w);
                assert_eq!((q.x.abs().max(q.y.abs()), q.z), (1.5, 0.0), "{q:?}");
                *degree.entry(w.0).or_default() += 1;
            }
        }
        assert!(degree.values().all(|&d| d == 2), "{degree:?}");
        // A low step (a bevel of under 40 degrees) is no crease.
        let low = plate_with_boss(0.2);
        let topo = Topology::new(&low).unwrap();
        assert!(crease_parts(&low, &topo, &CreaseOptions::DEFAULT).is_empty());
        // Sunk into the plate, the boss is a pocket: its rim is convex, the foot of its walls
        // concave, so its floor alone is cut off.
        let pocket = plate_with_boss(-1.0);
        let topo = Topology::new(&pocket).unwrap();
        let p = crease_parts(&pocket, &topo, &CreaseOptions::DEFAULT);
        assert_eq!(p.len(), 1);
        let floor = (0..pocket.num_faces())
            .filter(|&f| {
                pocket.faces()[f]
                    .iter()
                    .all(|&v| pocket.positions()[v as usize].z < 0.0)
            })
            .count();
        assert_eq!((p[0].faces.len(), floor), (2 * 4 * 4, 2 * 4 * 4));
    }
}
