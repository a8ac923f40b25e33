//! Feature points for [`crate::segment`].
//!
//! Temporary stand-in until `mds-features` lands: the vertices whose approximate mean geodesic
//! distance (from 24 farthest-point landmark fields) is the largest within the geodesic radius
//! `4 * sqrt(0.005 * area)` (the filter of §3.1 without the MDS hull preselection).

use mesh_core::{DVec3, Topology, TriMesh, VertexId};

use crate::segment::Feature;

pub(crate) fn find_features(mesh: &TriMesh, topo: &Topology) -> Vec<Feature> {
    let nv = mesh.num_vertices();
    let solver = geodesic::FmmSolver::new(mesh, topo);
    let used: Vec<bool> = (0..nv)
        .map(|v| !topo.vertex_faces(VertexId::new(v)).is_empty())
        .collect();
    let mut score = vec![0.0f64; nv];
    let mut mind = vec![f64::INFINITY; nv];
    let Some(first) = (0..nv).find(|&v| used[v]) else {
        return Vec::new();
    };
    let mut next = first;
    for _ in 0..24 {
        let d = crate::paths::field(&solver, VertexId::new(next));
        for v in 0..nv {
            if d[v].is_finite() {
                score[v] += d[v];
                mind[v] = mind[v].min(d[v]);
            } else if mind[v].is_infinite() {
                mind[v] = f64::MAX;
            }
        }
        next = (0..nv)
            .filter(|&v| used[v])
            .max_by(|&a, &b| mind[a].total_cmp(&mind[b]).then(b.cmp(&a)))
            .unwrap_or(first);
    }
    let radius = 4.0 * (0.005 * mesh.total_area()).sqrt();
    // Local maxima within the radius: a vertex must beat every vertex within `radius`.
    let mut feats = Vec::new();
    // First the edge-graph local maxima, then the radius test on those only.
    for v in 0..nv {
        if !used[v] {
            continue;
        }
        let vid = VertexId::new(v);
        let beats = |w: usize| score[v] > score[w] || (score[v] == score[w] && v < w);
        if !topo
            .vertex_neighbors(vid)
            .iter()
            .all(|&w| beats(w as usize))
        {
            continue;
        }
        let d = solver.solve(
            &[geodesic::Source::Vertex(vid)],
            &geodesic::FmmOptions::DEFAULT.with_max_distance(radius),
        );
        if (0..nv).all(|w| w == v || !d[w].is_finite() || beats(w)) {
            feats.push(Feature {
                vertex: vid,
                position: mesh.position(vid),
                score: score[v],
            });
        }
    }
    feats.sort_by(|a, b| b.score.total_cmp(&a.score).then(a.vertex.cmp(&b.vertex)));
    let _ = DVec3::ZERO;
    feats
}
