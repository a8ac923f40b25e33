//! # meshseg
//!
//! The facade of the meshseg workspace: it re-exports the stage crates so that a library user
//! needs one dependency.
//!
//! - [`mesh`] ([`mesh_core`]): the mesh type, topology, file formats and `.seg` labels.
//! - [`geodesic`]: distances along the surface.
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
pub use mesh_core as mesh;
pub use mesh_render as render;
