//! # meshseg
//!
//! The facade of the meshseg workspace: it re-exports the stage crates so that a library user
//! needs one dependency, and composes them into the marching-plane segmentation
//! ([`segment()`], module [`segment`](mod@segment)).
//!
//! - [`mesh`] ([`mesh_core`]): the mesh type, topology, file formats and `.seg` labels.
//! - [`geodesic`]: distances along the surface.
//! - [`mds_features`]: prominent feature points (section 3.1).
//! - [`plane_march`]: marching paths and targets, planes, cross-sections, boundaries, cuts,
//!   outer parts (§3.2–3.5).
//! - [`ring_parts`]: ring-like parts (§3.6).
//! - [`part_labels`]: from parts to labels (label rules, boundary refinement).
//! - [`proxy`]: the global stages on a simplified proxy of large meshes.
//! - [`batch`]: many meshes into one folder (the loop of `meshseg batch` and Python's
//!   `meshseg.batch`).
//! - [`explain`]: the JSON report of why each cut is where it is.
//! - [`timing`]: the wall time of each stage of a segmentation.
//! - [`render`] ([`mesh_render`]): PNG previews of segmented meshes.
//!
//! ```
//! use meshseg::mesh::{TriMesh, Topology};
//!
//! let mesh = TriMesh::from_arrays(
//!     &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
//!     &[[0, 1, 2]],
//! )?;
//! let topo = Topology::new(&mesh)?;
//! assert_eq!(topo.boundary_loops().len(), 1);
//! # Ok::<(), meshseg::mesh::MeshError>(())
//! ```

pub use geodesic;
pub use mds_features;
pub use mesh_core as mesh;
pub use part_labels;
pub use plane_march;
pub use ring_parts;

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

pub use mesh_render as render;
pub use params::{Extension, Params, Preset, PresetError, UnknownExtension};
pub use part_labels::{Cut, NodeKind, PartNode, PartTree};
pub use segment::{
    Assigned, CreaseResult, GlobalStages, HandleResult, MAX_STEPS_PER_PIECE, SegmentError,
    Segmentation, TargetChoice, assign_labels, global_stages, march_feature, march_feature_with,
    segment, segment_with_features, segment_with_global, segment_with_topology,
};
pub use timing::StageTimes;
