//! The crate's error type.

use meshseg_mesh_core::{FaceId, VertexId};

/// Everything that can go wrong computing distances or tracing paths.
///
/// The distance functions themselves ([`crate::fmm()`], [`crate::fmm_with`], [`crate::dijkstra`])
/// never fail: they ignore invalid sources (logging a warning). Call
/// [`crate::check_sources`] first to turn invalid sources into these errors.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GeodesicError {
    /// A source or start vertex does not exist. Use an id below `num_vertices`.
    #[error("vertex {vertex} is out of range (the mesh has {num_vertices} vertices)")]
    VertexOutOfRange {
        /// The offending id.
        vertex: VertexId,
        /// Number of vertices of the mesh.
        num_vertices: usize,
    },

    /// A point source names a face that does not exist.
    #[error("face {face} is out of range (the mesh has {num_faces} faces)")]
    FaceOutOfRange {
        /// The offending id.
        face: FaceId,
        /// Number of faces of the mesh.
        num_faces: usize,
    },

    /// A point source's barycentric coordinates are not finite, negative beyond rounding, or do
    /// not sum to 1 (within `1e-9`).
    #[error(
        "face {face}: barycentric coordinates {barycentric:?} do not describe a point of the face"
    )]
    BadBarycentric {
        /// The face of the point source.
        face: FaceId,
        /// The coordinates given.
        barycentric: [f64; 3],
    },

    /// The distance slice passed to [`crate::trace_path`] does not have one value per vertex.
    #[error("{len} distances given for a mesh of {num_vertices} vertices")]
    DistancesLength {
        /// Length of the slice.
        len: usize,
        /// Number of vertices of the mesh.
        num_vertices: usize,
    },

    /// The path's start vertex has an infinite or NaN distance: it is not connected to any
    /// source (another component, or beyond a stop rule).
    #[error("vertex {vertex} is not reached by the distance field (distance {distance})")]
    Unreachable {
        /// The start vertex.
        vertex: VertexId,
        /// Its distance value.
        distance: f64,
    },

    /// A broken invariant inside this crate. Please report it with the mesh.
    #[error("internal error: {0} (please report)")]
    Internal(String),
}
