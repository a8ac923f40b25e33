//! What the pipeline takes in: the errors of [`crate::segment()`], the checks of its input and
//! the topology it segments on.

use mesh_core::{Topology, TopologyOptions, TriMesh, VertexId};

use crate::results::Feature;

/// Errors of [`crate::segment()`].
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SegmentError {
    /// The mesh's connectivity could not be built.
    #[error(transparent)]
    Mesh(#[from] mesh_core::MeshError),
    /// A feature point names no vertex of the mesh.
    #[error("feature point {index}: vertex {vertex} is out of range ({num_vertices} vertices)")]
    FeatureOutOfRange {
        /// Index in the feature list.
        index: usize,
        /// The bad vertex.
        vertex: VertexId,
        /// The mesh's vertex count.
        num_vertices: usize,
    },
    /// The feature stage failed.
    #[error(transparent)]
    Features(#[from] mds_features::FeatureError),
    /// The mesh has no face: there is nothing to segment.
    #[error("the mesh has no faces")]
    EmptyMesh,
}

/// The topology [`crate::segment()`] uses: non-manifold edges are accepted (their extra faces
/// are not adjacent across them).
///
/// # Errors
/// [`SegmentError::EmptyMesh`], [`SegmentError::Mesh`].
pub fn topology(mesh: &TriMesh) -> Result<Topology, SegmentError> {
    if mesh.num_faces() == 0 {
        return Err(SegmentError::EmptyMesh);
    }
    Ok(Topology::with_options(mesh, TopologyOptions::LENIENT)?)
}

/// Checks that `mesh` has faces and that every feature point is one of its vertices.
///
/// # Errors
/// [`SegmentError::EmptyMesh`], [`SegmentError::FeatureOutOfRange`].
pub(crate) fn check(mesh: &TriMesh, features: &[Feature]) -> Result<(), SegmentError> {
    if mesh.num_faces() == 0 {
        return Err(SegmentError::EmptyMesh);
    }
    for (index, f) in features.iter().enumerate() {
        if f.vertex.to_usize() >= mesh.num_vertices() {
            return Err(SegmentError::FeatureOutOfRange {
                index,
                vertex: f.vertex,
                num_vertices: mesh.num_vertices(),
            });
        }
    }
    Ok(())
}
