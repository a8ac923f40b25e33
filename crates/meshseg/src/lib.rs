//! # meshseg
//!
//! Splits a triangle mesh into its meaningful parts (arms, legs, heads, handles) by Hong &
//! Kim's marching-plane segmentation: feature points at the tips of salient parts, planes
//! marching along a geodesic path from each, and a cut where the cross-section's area jumps.
//! This crate is the facade: [`segment()`] composes the stage crates, which it re-exports so
//! that a library user needs one dependency (`cargo add meshseg`).
//!
//! Read a mesh, segment it, look at the parts, ask for another part count, and measure
//! geodesic distances on the same topology:
//!
//! ```
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! # let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/arm.off");
//! use meshseg::{Params, segment};
//! use meshseg::mesh::{VertexId, read_mesh};
//!
//! let mesh = read_mesh(path)?; // OFF, OBJ, PLY, STL, glTF/GLB
//! let seg = segment(&mesh, &Params::DEFAULT)?;
//! // One label per face: 0 is the body, 1.. the parts.
//! assert_eq!(seg.labels.len(), mesh.num_faces());
//! let mut sizes = vec![0usize; seg.num_labels as usize];
//! for &l in &seg.labels {
//!     sizes[l as usize] += 1;
//! }
//! println!("{} segments, faces per segment: {sizes:?}", seg.num_labels);
//!
//! // Another part count, cut from the part tree without segmenting again.
//! let three = seg.labels_with_parts(3);
//! assert_eq!(three.iter().max(), Some(&2));
//!
//! // Geodesic distances from the first feature point. `segment::topology` is the lenient
//! // topology `segment` builds (non-manifold edges accepted); `Topology::new` is the strict one.
//! let topo = meshseg::segment::topology(&mesh)?;
//! let from = seg.features.first().map_or(VertexId(0), |f| f.vertex);
//! let d = meshseg::geodesic::fmm(&mesh, &topo, &[from]);
//! assert_eq!(d[from.to_usize()], 0.0);
//! # Ok(())
//! # }
//! ```
//!
//! `examples/segment_mug.rs` in the repository is a complete program (`cargo run -p meshseg
//! --example segment_mug`).
//!
//! ## The stage crates
//!
//! Each is its own package (published as `meshseg-<name>`), re-exported here as a module:
//!
//! - [`mesh`] (`mesh-core`): the mesh type, topology, file formats and `.seg` labels.
//! - [`geodesic`]: distances along the surface (fast marching, Dijkstra) and paths.
//! - [`mds_features`]: prominent feature points (§3.1).
//! - [`plane_march`]: marching paths and targets, planes, cross-sections, boundaries, cuts,
//!   outer parts (§3.2–3.5).
//! - [`ring_parts`]: ring-like parts (§3.6).
//! - [`part_labels`]: from parts to labels (label rules, boundary refinement, the part tree).
//! - `render` (`mesh-render`, with the `render` feature): PNG previews of segmented meshes.
//!
//! And this crate's own modules: [`segment`](mod@segment) (the pipeline, step by step),
//! [`params`] (every stage's options, the presets and the extensions beyond the paper),
//! [`proxy`] (the global stages on a simplified proxy of large meshes), [`batch`] (many meshes
//! into one folder: the loop of `meshseg batch` and Python's `meshseg.batch`) and [`explain`]
//! (the JSON report of why each cut is where it is), [`timing`] (the wall time of each stage of
//! a segmentation).

#[doc(inline)]
pub use meshseg_geodesic as geodesic;
#[doc(inline)]
pub use meshseg_mds_features as mds_features;
#[doc(inline)]
pub use meshseg_mesh_core as mesh;
#[doc(inline)]
pub use meshseg_part_labels as part_labels;
#[doc(inline)]
pub use meshseg_plane_march as plane_march;
#[doc(inline)]
pub use meshseg_ring_parts as ring_parts;

// Layers, each calling only those above it: leaves (`params`, `results`, `input`), the
// helpers of the stages (`paths`, `targets`), the global stages (`proxy`, `global`), the parts
// (`march`, `handles`), the labels and the tree (`labels`), and on top `segment`.
pub mod batch;
pub mod explain;
mod global;
mod handles;
mod input;
mod labels;
mod march;
pub mod params;
mod paths;
pub mod proxy;
mod results;
pub mod segment;
mod targets;
pub mod timing;

#[cfg(feature = "render")]
#[doc(inline)]
pub use meshseg_mesh_render as render;
pub use meshseg_part_labels::{Cut, NodeKind, PartNode, PartTree};
pub use params::{Extension, Params, Preset, PresetError, UnknownExtension};
pub use segment::{
    Assigned, CreaseResult, GlobalStages, HandleResult, MAX_STEPS_PER_PIECE, SegmentError,
    Segmentation, TargetChoice, assign_labels, global_stages, march_feature, march_feature_with,
    segment, segment_with_features, segment_with_global, segment_with_topology,
};
pub use timing::StageTimes;
