//! The crate's error type.

use std::path::PathBuf;

use crate::ids::{FaceId, VertexId};

/// Everything that can go wrong reading, building or writing meshes and labels.
///
/// Variants carry the indices needed to find the problem in the input. Errors that arise while
/// reading a file are wrapped in [`MeshError::InFile`] so the message names the file.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MeshError {
    /// An operating-system error opening, reading or writing `path`.
    #[error("{path}: {error}", path = path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error (its message is part of this error's message).
        error: std::io::Error,
    },

    /// A syntax error at `line` (1-based) of a text file.
    #[error("line {line}: {message}")]
    Parse {
        /// 1-based line number.
        line: usize,
        /// What was expected or found.
        message: String,
    },

    /// A structural error in a binary file, at byte `offset`.
    #[error("byte {offset}: {message}")]
    Binary {
        /// Byte offset in the file.
        offset: u64,
        /// What was wrong.
        message: String,
    },

    /// A glTF document is invalid or uses something this reader does not support; the message
    /// names the JSON path (`meshes[2].primitives[0]`, `accessors[5]`, ...).
    #[error("glTF: {message}")]
    Gltf {
        /// What was wrong, and where.
        message: String,
    },

    /// The OBJ loader (tobj) rejected the file for a reason the line scan did not catch.
    #[error("OBJ: {message}")]
    Obj {
        /// tobj's message.
        message: String,
    },

    /// The file's format could not be chosen from its extension.
    #[error("unknown mesh format {extension:?}: expected one of off, obj, ply, stl, gltf, glb")]
    UnknownFormat {
        /// The extension found (empty when there is none).
        extension: String,
    },

    /// A vertex coordinate is NaN or infinite. Fix the exporter; such a mesh has no geometry.
    #[error("vertex {vertex} has a non-finite coordinate")]
    NonFinite {
        /// The first such vertex.
        vertex: VertexId,
    },

    /// A face names a vertex that does not exist.
    #[error(
        "face {face}: vertex index {index} is out of range (the mesh has {num_vertices} vertices)"
    )]
    IndexOutOfRange {
        /// The face (in file order, after fan triangulation of polygons).
        face: FaceId,
        /// The offending index.
        index: u64,
        /// Number of vertices in the mesh.
        num_vertices: usize,
    },

    /// A face has fewer than three corners.
    #[error("face {face} has {corners} corners; a face needs at least 3")]
    TooFewCorners {
        /// The polygon's index in the file.
        face: usize,
        /// Its corner count.
        corners: usize,
    },

    /// More than two faces share an edge. Later stages need an edge-manifold mesh; repair the
    /// mesh or opt in with [`crate::TopologyOptions::allow_non_manifold`].
    #[error(
        "edge {a}-{b} is shared by {count} faces ({first}, {second}, {third}, ...); the mesh is not edge-manifold"
    )]
    NonManifoldEdge {
        /// One end vertex (the smaller id).
        a: VertexId,
        /// The other end vertex.
        b: VertexId,
        /// How many faces share it.
        count: usize,
        /// The first face.
        first: FaceId,
        /// The second face.
        second: FaceId,
        /// The third face.
        third: FaceId,
    },

    /// The mesh has too many elements for `u32` ids.
    #[error("mesh too large: {vertices} vertices, {faces} faces (at most 4294967294 of each)")]
    TooLarge {
        /// Vertex count.
        vertices: usize,
        /// Face count.
        faces: usize,
    },

    /// A segmentation file does not have one line per face.
    #[error("has {found} labels but the mesh has {expected} faces")]
    SegLineCount {
        /// Number of faces in the mesh.
        expected: usize,
        /// Number of labels in the file.
        found: usize,
    },

    /// A segmentation label array does not match the mesh (in-memory use).
    #[error("{found} labels given for a mesh of {expected} faces")]
    LabelCount {
        /// Number of faces in the mesh.
        expected: usize,
        /// Number of labels.
        found: usize,
    },

    /// An error inside a file: the message is prefixed with the file's path.
    #[error("{path}: {error}", path = path.display())]
    InFile {
        /// The file.
        path: PathBuf,
        /// What went wrong in it (its message is part of this error's message).
        error: Box<MeshError>,
    },
}

impl MeshError {
    /// Wraps `self` with the file it came from (idempotent for already-wrapped errors).
    pub fn in_file(self, path: impl Into<PathBuf>) -> Self {
        match self {
            e @ (MeshError::InFile { .. } | MeshError::Io { .. }) => e,
            e => MeshError::InFile {
                path: path.into(),
                error: Box::new(e),
            },
        }
    }

    /// The innermost error (looks through [`MeshError::InFile`]).
    pub fn kind(&self) -> &MeshError {
        match self {
            MeshError::InFile { error, .. } => error.kind(),
            e => e,
        }
    }
}
