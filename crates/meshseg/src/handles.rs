//! The parts found without a feature point: handles found from the topology
//! ([`Params::handles`]), each cut at both ends by the §3.6 loop, and the pieces closed loops
//! of concave creases cut off ([`Params::creases`]).

use meshseg_mesh_core::{Topology, TriMesh, VertexId};

use crate::params::Params;
use crate::results::{CreaseResult, HandleResult};

/// The crease-loop parts of [`Params::creases`] ([`meshseg_part_labels::crease_parts`]), none when it
/// is off; by component, then largest first.
pub fn find_creases(mesh: &TriMesh, topo: &Topology, params: &Params) -> Vec<CreaseResult> {
    let Some(options) = &params.creases else {
        return Vec::new();
    };
    meshseg_part_labels::crease_parts(mesh, topo, options)
        .into_iter()
        .map(|part| CreaseResult {
            part,
            dropped: None,
            label: None,
        })
        .collect()
}

/// The handles of [`Params::handles`], none when it is off. Serial and in a fixed order;
/// `solver` is the pipeline's fast-marching solver on `mesh`.
pub fn find_handles(
    mesh: &TriMesh,
    topo: &Topology,
    solver: &meshseg_geodesic::FmmSolver<'_>,
    params: &Params,
) -> Vec<HandleResult> {
    let Some(options) = &params.handles else {
        return Vec::new();
    };
    // On the whole mesh the pipeline's solver serves (its set-up is a tenth of a run); the
    // later marches of the §3.6 loop run on the mesh less the cut's faces.
    let mut find = |m: &TriMesh, t: &Topology, a: VertexId, b: VertexId| {
        if std::ptr::eq(m, mesh) {
            crate::paths::path_between_with(solver, m, t, a, b)
        } else {
            crate::paths::path_between(m, t, a, b)
        }
    };
    meshseg_ring_parts::handles::find_handles(mesh, topo, &mut find, &params.ring, options)
        .into_iter()
        .filter(|h| h.extraction.part.is_some())
        .map(|handle| HandleResult {
            handle,
            dropped: None,
            label: None,
        })
        .collect()
}
