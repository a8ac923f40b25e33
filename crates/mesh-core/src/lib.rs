//! # mesh-core
//!
//! The bottom of the meshseg workspace: an indexed triangle mesh ([`TriMesh`]) with typed ids
//! ([`VertexId`], [`FaceId`], [`EdgeId`]), its derived connectivity ([`Topology`]), mesh file
//! reading and writing in OFF, OBJ, PLY, STL, glTF and GLB ([`io`]), and the Princeton Segmentation Benchmark's `.seg` label files
//! ([`seg`]), and validation ([`validate()`]: degenerate and duplicate faces, non-manifold
//! edges, orientation, boundaries, components), label post-processing ([`labels`]:
//! duplicate faces take their twin's label, crumbs join a neighbour), and the split of a mesh
//! into manifold sheets without duplicate faces ([`sheets`]), and the geometry of points and
//! triangles that the stages share ([`geometry`]: point-to-triangle distance, interpolation on
//! a triangle, signed volume), and Taubin smoothing at a given scale ([`smooth`]), which the stages
//! measure shapes on so that vertex noise does not count.
//!
//! **Files from the wild.** The readers accept what trimesh and MeshLab accept and say what
//! they skipped ([`io::ReadReport::warnings`]; [`io::ReadOptions::strict`] refuses instead),
//! and weld triangle soups ([`io`]). A mesh whose faces meet at non-manifold edges stays one
//! object: [`Topology::face_components`] joins faces across every shared edge, non-manifold
//! ones included, while the face adjacency ([`Topology::face_neighbors`]) stays manifold, so
//! the stages that walk across edges treat a non-manifold edge locally, as a boundary for the
//! faces beyond its first two. The segmentation itself runs on [`sheets::split`]'s mesh: the
//! duplicate faces dropped and the faces cut apart at every non-manifold edge.
//!
//! ```
//! use meshseg_mesh_core::{TriMesh, Topology};
//!
//! // A tetrahedron.
//! let mesh = TriMesh::from_arrays(
//!     &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
//!     &[[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
//! )?;
//! let topo = Topology::new(&mesh)?;
//! assert_eq!(topo.num_edges(), 6);
//! assert!(topo.is_closed());
//! assert_eq!(topo.euler_characteristic(), 2);
//! # Ok::<(), meshseg_mesh_core::MeshError>(())
//! ```
//!
//! ## Choices
//! - **Vector type: [`glam::DVec3`].** Positions are `f64` (the benchmark's coordinates and the
//!   geodesic and cross-section computations want the precision). glam is small, fast, has a
//!   plain `Copy` `f64` vector with the operations geometry code needs (`dot`, `cross`,
//!   `normalize_or_zero`, `try_normalize`), and compiles quickly. nalgebra stays an internal
//!   dependency of the crates that need dense linear algebra (the MDS eigendecomposition); it
//!   does not appear in public signatures of this crate.
//! - **`u32` ids** halve adjacency memory against `usize` and are what the file formats use.
//! - **Topology in flat arrays** (CSR for vertex neighbourhoods), built once in `O(F log d)` by
//!   bucketing half-edges by their smaller vertex.
//! - **tempfile** gives same-folder temporary files for atomic writes.
//!
//! ## Dependencies and why
//! - `glam`: the public vector type (above).
//! - `thiserror`: the [`MeshError`] enum; `tracing`: debug logs (welds, skipped primitives).
//! - `tempfile`: atomic writes ([`io::write_atomic`]).
//! - `tobj`: the OBJ loader the project asked for (objects, groups, relative indices, polygon
//!   fans), with its `use_f64` feature so coordinates are not rounded to `f32`. A short line scan
//!   of ours runs first because tobj's errors carry no line number (see [`io`]).
//! - `gltf` (without its `import` feature, which would pull image decoders): parses and
//!   validates glTF JSON and GLB containers and gives the scene graph; accessors are read here
//!   after bounds checks. `base64` decodes `data:` buffer URIs (and encodes them for `.gltf`
//!   output); `serde_json` writes the glTF document (a typed builder such as `gltf-json` would
//!   add nothing but field boilerplate for the handful of objects written).
//! - `rayon`: [`smooth`]'s passes update the vertices in parallel (the result is the same
//!   whatever the thread count).
//! - Hand-written: OFF (a single-pass byte cursor, the hot path for the benchmark; numbers use
//!   Clinger's correctly rounded fast path and fall back to `str::parse`, so values are
//!   bit-identical to the standard library's and no float-parsing crate is needed), PLY (the crates are
//!   unmaintained or need a newer compiler, and none reports byte offsets or lines) and STL
//!   (tiny, and `stl_io` reports no positions either).

mod bucket;
pub mod error;
pub mod geometry;
pub mod ids;
pub mod io;
pub mod labels;
pub mod mesh;
pub mod order;
pub mod palette;
pub mod seg;
pub mod sheets;
pub mod smooth;
pub mod topology;
pub mod validate;

pub use error::MeshError;
pub use glam::DVec3;
pub use ids::{EdgeId, FaceId, VertexId};
pub use io::{
    Format, ReadOptions, ReadReport, Weld, WeldReport, read_mesh, read_mesh_as, read_mesh_with,
    write_atomic, write_mesh, write_mesh_with_labels,
};
pub use mesh::{Aabb, Submesh, TriMesh, VertexOrder};
pub use seg::{read_seg, write_seg};
pub use topology::{Topology, TopologyOptions};
pub use validate::{Issue, Severity, ValidationOptions, ValidationReport, validate, validate_with};
