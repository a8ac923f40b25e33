//! The geodesic distance functions this crate calls, in one place (see [`Metric`]).

use geodesic::{DijkstraSolver, FmmOptions, FmmSolver, Source};
use mesh_core::{Topology, TriMesh, VertexId};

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

    /// Distances from `source`, only up to `radius` (`f64::INFINITY` beyond it): the
    /// geodesic ball of the filter.
    pub(crate) fn ball(&self, source: VertexId, radius: f64) -> Vec<f64> {
        match self {
            Geo::Fmm(s) => s.solve(
                &[Source::Vertex(source)],
                &FmmOptions::DEFAULT.with_max_distance(radius),
            ),
            Geo::Dijkstra(s) => {
                let mut d = s.solve(&[source]);
                d.iter_mut()
                    .filter(|x| **x > radius)
                    .for_each(|x| *x = f64::INFINITY);
                d
            }
        }
    }
}
