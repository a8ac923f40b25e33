//! Geodesic fields and paths for the segmentation pipeline: fast marching
//! ([`meshseg_geodesic::FmmSolver`], Kimmel & Sethian, as the paper uses) and steepest-descent paths
//! ([`meshseg_geodesic::trace_path`]).

use meshseg_geodesic::{FmmOptions, FmmSolver, Source};
use meshseg_mesh_core::{DVec3, Topology, TriMesh, VertexId};

/// The geodesic distance from `source` to every vertex (`INFINITY` off its component).
pub(crate) fn field(solver: &FmmSolver<'_>, source: VertexId) -> Vec<f64> {
    solver.solve(&[Source::Vertex(source)], &FmmOptions::DEFAULT)
}

/// The path from the field's source to `to`, as positions from the source.
pub(crate) fn path_from(
    mesh: &TriMesh,
    topo: &Topology,
    dist: &[f64],
    to: VertexId,
) -> Option<Vec<DVec3>> {
    if !dist.get(to.to_usize())?.is_finite() {
        return None;
    }
    let path = meshseg_geodesic::trace_path(mesh, topo, dist, to).ok()?;
    let mut p = path.positions();
    p.reverse();
    Some(p)
}

/// The path from `from` to `to` on `mesh`, if `to` is reachable (marching stops once `to` is
/// reached).
pub(crate) fn path_between(
    mesh: &TriMesh,
    topo: &Topology,
    from: VertexId,
    to: VertexId,
) -> Option<Vec<DVec3>> {
    let d = meshseg_geodesic::fmm_with(
        mesh,
        topo,
        &[Source::Vertex(from)],
        &FmmOptions::DEFAULT.with_targets(vec![to]),
    );
    path_from(mesh, topo, &d, to)
}

/// [`path_between`] with `solver` (built for `mesh` and `topo`), the same path.
pub(crate) fn path_between_with(
    solver: &FmmSolver<'_>,
    mesh: &TriMesh,
    topo: &Topology,
    from: VertexId,
    to: VertexId,
) -> Option<Vec<DVec3>> {
    let d = solver.solve(
        &[Source::Vertex(from)],
        &FmmOptions::DEFAULT.with_targets(vec![to]),
    );
    path_from(mesh, topo, &d, to)
}
