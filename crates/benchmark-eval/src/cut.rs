//! Cut Discrepancy: how far the segment boundaries of two segmentations are from each other.

use meshseg_mesh_core::{Topology, TriMesh, VertexId};

use crate::error::EvalError;

/// The cut vertices of a segmentation, ascending: the end vertices of its cut edges, the
/// interior edges whose two faces have different labels.
///
/// Boundary edges are never cut edges. On a non-manifold edge (allowed by
/// [`meshseg_mesh_core::TopologyOptions::allow_non_manifold`]) only the first two faces count.
///
/// # Errors
/// [`EvalError::LabelCount`] if `labels` does not have one label per face of `topo`.
pub fn cut_vertices(topo: &Topology, labels: &[u32]) -> Result<Vec<VertexId>, EvalError> {
    if labels.len() != topo.num_faces() {
        return Err(EvalError::LabelCount {
            what: "segmentation",
            expected: topo.num_faces(),
            found: labels.len(),
        });
    }
    let mut is_cut = vec![false; topo.num_vertices()];
    for (e, &[f, g]) in topo.edge_faces_raw().iter().enumerate() {
        if g != u32::MAX && labels[f as usize] != labels[g as usize] {
            let [a, b] = topo.edges()[e];
            is_cut[a as usize] = true;
            is_cut[b as usize] = true;
        }
    }
    Ok(is_cut
        .iter()
        .enumerate()
        .filter(|&(_, &c)| c)
        .map(|(v, _)| VertexId::new(v))
        .collect())
}

/// The mesh's average radius `R̄`, the Cut Discrepancy's unit: with the area-weighted centroid
/// `g = Σ a_f c_f / A` of the face centroids `c_f`, `R̄ = Σ a_f |c_f − g| / A`.
///
/// `areas` are the face areas in face order. Returns 0 for a mesh of zero area.
pub fn average_radius(mesh: &TriMesh, areas: &[f64]) -> f64 {
    let total: f64 = areas.iter().sum();
    if total <= 0.0 || areas.len() != mesh.num_faces() {
        return 0.0;
    }
    let centroids = mesh.face_centroids();
    let g = centroids
        .iter()
        .zip(areas)
        .fold(meshseg_mesh_core::DVec3::ZERO, |s, (&c, &a)| s + a * c)
        / total;
    centroids
        .iter()
        .zip(areas)
        .map(|(&c, &a)| a * (c - g).length())
        .sum::<f64>()
        / total
}

/// The pooled Cut Discrepancy from precomputed cut vertices and distance fields:
/// `[Σ_{v∈C2} d1(v) + Σ_{v∈C1} d2(v)] / (|C1| + |C2|) / R̄`, or `None` when either set is
/// empty.
pub(crate) fn pooled(
    c1: &[VertexId],
    d1: &[f64],
    c2: &[VertexId],
    d2: &[f64],
    radius: f64,
) -> Option<f64> {
    if c1.is_empty() || c2.is_empty() {
        return None;
    }
    let s21: f64 = c2.iter().map(|v| d1[v.to_usize()]).sum();
    let s12: f64 = c1.iter().map(|v| d2[v.to_usize()]).sum();
    Some((s21 + s12) / (c1.len() + c2.len()) as f64 / radius)
}

/// Cut Discrepancy of two segmentations (Chen et al. 2009, §4.1, as computed by the
/// benchmark's evaluator).
///
/// `C1`, `C2` are the [`cut_vertices`] of S1 and S2; `d1`, `d2` are multi-source Dijkstra
/// distances along mesh edges (Euclidean edge lengths, [`meshseg_geodesic::dijkstra`], not geodesics)
/// to `C1` and `C2`. The score is **one pooled mean over both sets** (not the mean of the two
/// directional means), divided by the mesh's [`average_radius`]:
///
/// `CD = [Σ_{v∈C2} d1(v) + Σ_{v∈C1} d2(v)] / (|C1| + |C2|) / R̄`.
///
/// Returns `Ok(None)` (undefined, not 0) when either segmentation has no cut edge. A cut vertex
/// in a connected component of the mesh that holds no cut vertex of the other segmentation is
/// at infinite distance, so the score is `+∞` (never on the benchmark's connected meshes).
///
/// # Errors
/// [`EvalError::LabelCount`], [`EvalError::DegenerateMesh`] for a mesh of zero area.
pub fn cut_discrepancy(
    mesh: &TriMesh,
    topo: &Topology,
    s1: &[u32],
    s2: &[u32],
) -> Result<Option<f64>, EvalError> {
    let c1 = cut_vertices(topo, s1)?;
    let c2 = cut_vertices(topo, s2)?;
    if c1.is_empty() || c2.is_empty() {
        return Ok(None);
    }
    let areas = mesh.face_areas();
    let radius = average_radius(mesh, &areas);
    if !(radius > 0.0 && radius.is_finite()) {
        return Err(EvalError::DegenerateMesh {
            faces: mesh.num_faces(),
            area: areas.iter().sum(),
        });
    }
    let d1 = meshseg_geodesic::dijkstra(mesh, topo, &c1);
    let d2 = meshseg_geodesic::dijkstra(mesh, topo, &c2);
    Ok(pooled(&c1, &d1, &c2, &d2, radius))
}
