//! The crate's error type.

/// What can go wrong computing feature points.
///
/// A mesh that is too small or has no protrusions is not an error: it yields few or no
/// feature points.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FeatureError {
    /// A field of [`crate::FeatureOptions`] is out of range.
    #[error("invalid feature option {field}: {message}")]
    InvalidOptions {
        /// The field's name.
        field: &'static str,
        /// The value and what was expected.
        message: String,
    },

    /// The topology was built for another mesh (vertex or face counts differ).
    #[error(
        "topology does not match the mesh: {topology_vertices} vertices / {topology_faces} faces in the topology, {mesh_vertices} / {mesh_faces} in the mesh"
    )]
    TopologyMismatch {
        /// Vertices of the mesh.
        mesh_vertices: usize,
        /// Faces of the mesh.
        mesh_faces: usize,
        /// Vertices the topology was built for.
        topology_vertices: usize,
        /// Faces the topology was built for.
        topology_faces: usize,
    },

    /// Stage results passed together come from different meshes or components.
    #[error("stage results do not belong together: {message}")]
    StageMismatch {
        /// What differs.
        message: String,
    },

    /// A broken internal invariant; please report it with the mesh.
    #[error("internal error (please report): {0}")]
    Internal(String),
}
