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
//! against Dijkstra by `cargo bench -p geodesic --bench fmm`.
//!
//! ## Speed
//! One run of that command (single-threaded, one core, best of at least 5 rounds of 5
//! sources; milliseconds per source to all vertices / mean error in % of the largest
//! distance; per-mesh set-up excluded: 7-40 ms for [`FmmSolver::new`], 6-33 ms for meshlib,
//! 0.1-1 s for the heat method's factorisation). The machine was shared with other jobs (load
//! average 8-12 on 2 cores), so absolute times are inflated and vary between runs by up to 2x
//! per method; ratios within a row are the measure, and even they vary.
//!
//! | mesh | faces | this FMM | planar FMM | Dijkstra | geometry-central FMM | heat method | meshlib |
//! |---|---|---|---|---|---|---|---|
//! | 1 | 9408 | 1.10 / 0.10 | 1.02 / 0.62 | 0.44 / 2.01 | 9.54 / 0.83 | 2.06 / 0.69 | 2.51 / 0.60 |
//! | 101 | 16998 | 2.75 / 0.08 | 2.89 / 0.54 | 0.73 / 3.46 | 26.2 / 0.55 | 3.81 / 0.50 | 3.92 / 0.55 |
//! | 281 | 50542 | 17.2 / 0.05 | 16.6 / 0.52 | 4.88 / 2.33 | 130 / 0.55 | 14.9 / 0.64 | 16.0 / 0.51 |
//! | 305 | 55644 | 16.8 / 0.05 | 15.9 / 0.43 | 8.11 / 2.52 | 115 / 0.45 | 21.3 / 0.39 | 20.8 / 0.43 |
//!
//! Fast marching here is 5-8x more accurate than the most accurate peer on every mesh. Its
//! speed against the fastest fast-marching peer (meshlib) was 2.3x, 1.4x, 0.9x and 1.2x in this
//! run, and 1.3-2.8x in other runs of the same code on the same meshes; it is 2-4x slower than
//! edge Dijkstra. The goal of twice meshlib's speed is therefore not reliably met.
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
mod order;
mod path;

pub use dijkstra::{DijkstraSolver, dijkstra};
pub use error::GeodesicError;
pub use fmm::{FmmOptions, FmmSolver, Source, Update, check_sources, fmm, fmm_many, fmm_with};
pub use path::{GeodesicPath, Location, SurfacePoint, resample, trace_path};
