//! The marching target of one feature point (§3.2), on the mesh it is segmented on or on a
//! proxy ([`crate::proxy`]).

use meshseg_mesh_core::{DVec3, Topology, TriMesh, VertexId};
use meshseg_plane_march::TargetChoice;

use crate::params::Params;
use crate::results::Feature;

/// [`meshseg_plane_march::choose_target`] for feature point `i` of `features` on `mesh`, from its
/// distance field `dist`, with paths traced down `dist`.
pub(crate) fn choose_target(
    mesh: &TriMesh,
    topo: &Topology,
    dist: &[f64],
    features: &[Feature],
    i: usize,
    params: &Params,
) -> (TargetChoice, Option<Vec<DVec3>>) {
    let vertices: Vec<VertexId> = features.iter().map(|f| f.vertex).collect();
    let path_to = |v| crate::paths::path_from(mesh, topo, dist, v);
    let step = params.ring.march.step(mesh.total_area());
    meshseg_plane_march::choose_target(dist, &vertices, i, path_to, step, &params.targets)
}
