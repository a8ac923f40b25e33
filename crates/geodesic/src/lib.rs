//! # geodesic
//!
//! Distances along the surface of a triangle mesh, and the geodesic paths they define.
//!
//! - [`fmm()`], [`fmm_with`], [`fmm_many`], [`FmmSolver`]: fast marching (R. Kimmel and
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
//! use meshseg_mesh_core::{TriMesh, Topology, VertexId};
//!
//! // A unit square of two triangles.
//! let mesh = TriMesh::from_arrays(
//!     &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
//!     &[[0, 1, 2], [0, 2, 3]],
//! )?;
//! let topo = Topology::new(&mesh)?;
//! let d = meshseg_geodesic::fmm(&mesh, &topo, &[VertexId(0)]);
//! assert_eq!(d[0], 0.0);
//! assert!((d[2] - 2f64.sqrt()).abs() < 1e-6);
//!
//! // Distances from the far corner, and the path from the origin back to it.
//! let d = meshseg_geodesic::fmm(&mesh, &topo, &[VertexId(2)]);
//! let path = meshseg_geodesic::trace_path(&mesh, &topo, &d, VertexId(0))?;
//! assert!((path.length() - 2f64.sqrt()).abs() < 1e-6);
//! assert_eq!(path.points.last().unwrap().location, meshseg_geodesic::Location::Vertex(VertexId(2)));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Accuracy
//! Against analytic distances (`tests/accuracy.rs`; error = mean absolute error over all
//! vertices divided by the largest distance), on the same meshes:
//!
//! | mesh | fast marching | planar (Kimmel & Sethian) | Dijkstra | Dijkstra / FMM |
//! |---|---|---|---|---|
//! | flat irregular, 2048 faces | 6.9e-6 | 1.6e-2 | 4.1e-2 | 6000 |
//! | sphere, 5120 faces | 1.8e-3 | 8.6e-3 | 3.3e-2 | 19 |
//! | cylinder, 4096 faces | 1.4e-4 | 5.3e-3 | 5.1e-2 | 360 |
//!
//! The tests assert that the errors fall with refinement and that fast marching is at least
//! 1000x (plane), 12x (sphere) and 150x (cylinder) more accurate than Dijkstra there.
//! Against exact geodesics (MMP, `tvb-gdist`) on Princeton benchmark meshes 1, 101, 281 and
//! 305, the mean error of [`fmm()`] is 0.05-0.10 % of the largest distance, against
//! 0.43-0.62 % for the planar rule, 0.39-0.83 % for geometry-central's fast marching, its heat
//! method and meshlib, and 2.0-3.5 % for Dijkstra. The comparison (also of speed) is
//! reproduced by `bash crates/geodesic/benches/peers/run.sh` (see that folder), the speed
//! against Dijkstra by `cargo bench -p meshseg-geodesic --bench fmm`.
//!
//! ## Speed
//! The per-mesh set-up ([`FmmSolver::new`]) is done once and reused for every source, and a
//! field costs one heap pop per reached vertex. `cargo bench -p meshseg-geodesic --bench fmm`
//! times fast marching with and without the set-up against Dijkstra on benchmark meshes;
//! `crates/geodesic/benches/peers/run.sh` times it against geometry-central's fast marching,
//! its heat method and meshlib. Their measured results, with dates and revisions, are in
//! `docs/tuning-log.md` ("Speed: fast marching, Dijkstra fields").
//!
//! ## Dependencies
//! - `mesh-core`: the mesh, ids and topology.
//! - `rayon`: [`fmm_many`] runs independent sources in parallel (map/collect only, so the
//!   result does not depend on the thread count).
//! - No heap crate: fast marching uses a small indexed binary heap with decrease-key
//!   (`heap.rs`), ordered by `(distance, vertex id)` like a lazy-deletion heap, so the
//!   marching order and every bit of the results are the same; it holds one entry per front
//!   vertex and pops each vertex once. [`dijkstra`] keeps `std`'s binary heap with lazy
//!   deletion (the indexed heap was slower there); [`DijkstraSolver`] uses a bucket queue.
//! - `thiserror`, `tracing`: the error enum and logs, as in every library crate here.

mod dijkstra;
mod error;
pub mod fmm;
mod heap;
mod path;
mod prefetch;

pub use dijkstra::{DijkstraSolver, dijkstra};
pub use error::GeodesicError;
pub use fmm::{FmmOptions, FmmSolver, Source, Update, check_sources, fmm, fmm_many, fmm_with};
pub use path::{GeodesicPath, Location, SurfacePoint, resample, trace_path};
