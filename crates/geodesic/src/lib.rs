//! # geodesic
//!
//! Distances along the surface of a triangle mesh, and the geodesic paths they define.
//!
//! - [`fmm`], [`fmm_with`], [`fmm_many`], [`FmmSolver`]: fast marching (R. Kimmel and
//!   J. A. Sethian, "Computing geodesic paths on manifolds", PNAS 95, 1998), the distance the
//!   paper (Hong & Kim, §3) measures everything with. Two-point updates with the causality
//!   condition, one-point fallback, obtuse triangles split by unfolding to a virtual vertex;
//!   vertex and in-face point sources; stop rules ([`FmmOptions`]). See the [`fmm`](mod@fmm)
//!   module docs for the equations.
//! - [`dijkstra`]: exact shortest paths along mesh edges, the baseline and what the benchmark
//!   defines on edges.
//! - [`trace_path`]: the geodesic from a vertex back to the sources, by steepest descent of a
//!   distance field across faces ([`GeodesicPath`] of [`SurfacePoint`]s).
//! - [`resample`]: uniform arc-length resampling of a polyline (the paper samples marching
//!   paths every `0.25 * sqrt(0.005 * area)`).
//!
//! Unreachable vertices (other components, or cut off by a stop rule) get `f64::INFINITY`.
//! Everything is deterministic: the same input gives the same bits, with any number of threads.
//!
//! ```
//! use mesh_core::{TriMesh, Topology, VertexId};
//!
//! // A unit square of two triangles.
//! let mesh = TriMesh::from_arrays(
//!     &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
//!     &[[0, 1, 2], [0, 2, 3]],
//! )?;
//! let topo = Topology::new(&mesh)?;
//! let d = geodesic::fmm(&mesh, &topo, &[VertexId(0)]);
//! assert_eq!(d[0], 0.0);
//! assert!((d[2] - 2f64.sqrt()).abs() < 1e-6);
//!
//! // Distances from the far corner, and the path from the origin back to it.
//! let d = geodesic::fmm(&mesh, &topo, &[VertexId(2)]);
//! let path = geodesic::trace_path(&mesh, &topo, &d, VertexId(0))?;
//! assert!((path.length() - 2f64.sqrt()).abs() < 1e-6);
//! assert_eq!(path.points.last().unwrap().location, geodesic::Location::Vertex(VertexId(2)));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Accuracy
//! Against analytic distances (the crate's tests, `tests/accuracy.rs`), the fast-marching
//! error is several times smaller than the edge-graph (Dijkstra) error on the same mesh and
//! falls with refinement; see the tests for the measured ratios.
//!
//! ## Dependencies
//! - `mesh-core`: the mesh, ids and topology.
//! - `rayon`: [`fmm_many`] runs independent sources in parallel (map/collect only, so the
//!   result does not depend on the thread count).
//! - `thiserror`, `tracing`: the error enum and logs, as in every library crate here.

mod dijkstra;
mod error;
pub mod fmm;
mod path;

pub use dijkstra::dijkstra;
pub use error::GeodesicError;
pub use fmm::{FmmOptions, FmmSolver, Source, Update, check_sources, fmm, fmm_many, fmm_with};
pub use path::{GeodesicPath, Location, SurfacePoint, resample, trace_path};
