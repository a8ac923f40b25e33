//! # geodesic
//!
//! Distances along the surface of a triangle mesh.
//!
//! ```
//! use mesh_core::{TriMesh, Topology, VertexId};
//!
//! let mesh = TriMesh::from_arrays(
//!     &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
//!     &[[0, 1, 2]],
//! )?;
//! let topo = Topology::new(&mesh)?;
//! let d = geodesic::dijkstra(&mesh, &topo, &[VertexId(0)]);
//! assert_eq!(d[1], 1.0);
//! # Ok::<(), mesh_core::MeshError>(())
//! ```

mod dijkstra;

pub use dijkstra::dijkstra;
