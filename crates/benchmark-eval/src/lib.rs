//! # benchmark-eval
//!
//! The Princeton Segmentation Benchmark's metrics and evaluation protocol (X. Chen,
//! A. Golovinskiy, T. Funkhouser, "A Benchmark for 3D Mesh Segmentation", SIGGRAPH 2009, §4),
//! computed the way the benchmark's own evaluator (release 1.0) computes them, quirks
//! included, so that numbers can be compared with published ones.
//!
//! ```
//! use meshseg_benchmark_eval::{evaluate, normalize_segmentation};
//! use meshseg_mesh_core::{Topology, TriMesh};
//!
//! // An octahedron: four faces on top (z > 0), four below.
//! let mesh = TriMesh::from_arrays(
//!     &[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0],
//!       [0.0, 0.0, 1.0], [0.0, 0.0, -1.0]],
//!     &[[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4],
//!       [1, 0, 5], [2, 1, 5], [3, 2, 5], [0, 3, 5]],
//! )?;
//! let topo = Topology::new(&mesh)?;
//! let top_bottom = [0, 0, 0, 0, 1, 1, 1, 1];
//! let seg = normalize_segmentation(&topo, &[7, 7, 7, 7, 3, 3, 3, 3])?;
//! assert_eq!(seg, top_bottom);
//! let s = evaluate(&mesh, &topo, &seg, &top_bottom)?;
//! assert_eq!(s.ri, 0.0);
//! assert_eq!(s.cd, Some(0.0));
//! // A single segment has no cut: the Cut Discrepancy is undefined.
//! let none = evaluate(&mesh, &topo, &[0; 8], &top_bottom)?;
//! assert_eq!(none.cd, None);
//! // 16 of the 28 face pairs are split by top/bottom but not by `none`; the evaluator's
//! // integer division makes the denominator 8 · (7 div 2) = 24, not 28.
//! assert_eq!(none.ri, 16.0 / 24.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## What is computed
//! Segmentations are label arrays in face order; segments are label classes (labels need not
//! be contiguous). For a mesh of `N` faces with areas `a_f` (total `A`), S1 the segmentation
//! evaluated and S2 a reference (a human segmentation):
//!
//! - [`normalize_segmentation`]: the protocol first renumbers the evaluated segmentation by
//!   first appearance and splits every label into its edge-connected components.
//! - [`rand_index`]: Rand Index complement from face counts, with the evaluator's integer
//!   division `N · ((N − 1) div 2)` as denominator (not the textbook `N(N − 1)/2` for even `N`).
//! - [`hamming_distance`]: HD, missing rate Rm and false-alarm rate Rf, by area.
//! - [`consistency_errors`]: GCE and LCE by area (the published pair) and GCEf, LCEf by face
//!   count; all cells weighted by face count; 0 if either side has 1 or `N` segments.
//! - [`cut_discrepancy`]: pooled mean Dijkstra distance between the two sets of cut vertices,
//!   over the mesh's [`average_radius`]; `None` when either side has no cut.
//! - [`evaluate`] computes all of them into [`Scores`]; [`EvalMesh`] precomputes per-mesh data
//!   and [`Segmentation`] per-segmentation data (cut vertices and distance field) so that many
//!   segmentations against many references cost one pass over the faces per pair.
//!
//! ## Aggregation (the protocol)
//! Per model, the mean over all its human segmentations ([`evaluate_model`]; CD over the
//! references where it is defined); per category (20 consecutive ids, [`CATEGORIES`]) the mean
//! over its models, overall the mean over all models ([`aggregate`]). The Human baseline
//! ([`human_baseline`]) scores every human segmentation against every other one of the same
//! model; the None baseline is one segment for the whole mesh. [`PsbDataset`] reads the
//! benchmark's folder layout, [`CosegDataset`] a COSEG folder (one reference per shape, each
//! label split into its connected parts).
//!
//! ## Determinism
//! Every sum runs in a fixed order (face order, then row-major over the contingency table,
//! then ascending vertex id), so scores are bit-for-bit reproducible; RI is computed in exact
//! integer arithmetic before the final divisions.
//!
//! ## Dependencies
//! `mesh-core` (mesh, [`meshseg_mesh_core::Topology`], `.seg` files), `geodesic` (the multi-source
//! Dijkstra for CD, shared with the rest of the workspace rather than copied), `thiserror`
//! (the [`EvalError`] enum), `tracing` (debug logs, no printing).

mod aggregate;
mod contingency;
mod coseg;
mod cut;
mod error;
mod evaluate;
mod normalize;
mod psb;

pub use aggregate::{
    Aggregate, CATEGORIES, CategoryScores, MODELS_PER_CATEGORY, ModelScores, aggregate, category,
    evaluate_labels, evaluate_model, human_baseline,
};
pub use contingency::{
    Cell, Consistency, Contingency, Hamming, consistency_errors, hamming_distance, rand_index,
};
pub use coseg::{CosegDataset, CosegShape};
pub use cut::{average_radius, cut_discrepancy, cut_vertices};
pub use error::EvalError;
pub use evaluate::{EvalMesh, Metric, Scores, Segmentation, evaluate};
pub use normalize::{compact_labels, normalize_segmentation};
pub use psb::{PsbDataset, PsbModel, seg_files};
