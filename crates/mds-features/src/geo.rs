//! The geodesic distance functions this crate calls, in one place (see [`Metric`]).

use meshseg_geodesic::{DijkstraSolver, FmmOptions, FmmSolver, Source};
use meshseg_mesh_core::{Topology, TriMesh, VertexId};

use crate::Metric;

/// A distance solver for one mesh, built once and reused for every field.
pub(crate) enum Geo<'a> {
    /// Fast marching (surface distances).
    Fmm(FmmSolver<'a>),
    /// Shortest edge paths.
    Dijkstra(DijkstraSolver<'a>),
}

impl<'a> Geo<'a> {
    /// Prepares the solver. The caller has checked that `topo` belongs to `mesh`
    /// ([`crate::check_inputs`]).
    pub(crate) fn new(mesh: &'a TriMesh, topo: &'a Topology, metric: Metric) -> Self {
        match metric {
            Metric::FastMarching => Geo::Fmm(FmmSolver::new(mesh, topo)),
            Metric::EdgeDijkstra => Geo::Dijkstra(DijkstraSolver::new(mesh, topo)),
        }
    }

    /// Distances from `source` to every vertex (`f64::INFINITY` where unreachable).
    pub(crate) fn field(&self, source: VertexId) -> Vec<f64> {
        match self {
            Geo::Fmm(s) => s.solve(&[Source::Vertex(source)], &FmmOptions::DEFAULT),
            Geo::Dijkstra(s) => s.solve(&[source]),
        }
    }

    /// Visits the vertices of the geodesic ball of `radius` around `source` (the filter's
    /// neighbourhood) until `visit` returns `false`: with fast marching in order of distance,
    /// so a search that can stop early (a higher score nearby) costs only the vertices up to
    /// that one; with Dijkstra in vertex order, after the whole field.
    pub(crate) fn ball_visit(
        &self,
        source: VertexId,
        radius: f64,
        mut visit: impl FnMut(VertexId) -> bool,
    ) {
        match self {
            Geo::Fmm(s) => {
                s.solve_visit(
                    &[Source::Vertex(source)],
                    &FmmOptions::DEFAULT.with_max_distance(radius),
                    |v, _| visit(v),
                );
            }
            Geo::Dijkstra(s) => {
                let d = s.solve(&[source]);
                for (v, &x) in d.iter().enumerate() {
                    if x <= radius && !visit(VertexId::new(v)) {
                        break;
                    }
                }
            }
        }
    }
}
