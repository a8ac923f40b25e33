//! The crate's error type.

use std::path::PathBuf;

use meshseg_mesh_core::MeshError;

/// Everything that can go wrong evaluating segmentations.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum EvalError {
    /// Reading a mesh or a `.seg` file failed (the message names the file, and the line for a
    /// bad label or both counts for a wrong number of lines).
    #[error(transparent)]
    Mesh(#[from] MeshError),

    /// A label array does not have one label per face. Labels must be given in face order.
    #[error("{what} has {found} labels but the mesh has {expected} faces")]
    LabelCount {
        /// Which array ("segmentation", "reference", ...).
        what: &'static str,
        /// Number of faces of the mesh.
        expected: usize,
        /// Number of labels given.
        found: usize,
    },

    /// Two label arrays given to a metric have different lengths.
    #[error(
        "the two segmentations have {first} and {second} labels; they must label the same faces"
    )]
    LengthMismatch {
        /// Length of the first array.
        first: usize,
        /// Length of the second array.
        second: usize,
    },

    /// The topology was built for another mesh.
    #[error(
        "the topology has {topology_faces} faces and {topology_vertices} vertices but the mesh has {mesh_faces} and {mesh_vertices}"
    )]
    TopologyMismatch {
        /// Faces of the mesh.
        mesh_faces: usize,
        /// Vertices of the mesh.
        mesh_vertices: usize,
        /// Faces the topology was built for.
        topology_faces: usize,
        /// Vertices the topology was built for.
        topology_vertices: usize,
    },

    /// The mesh has no faces or zero (or non-finite) total area, so area-weighted scores and
    /// the average radius are undefined.
    #[error("the mesh has {faces} faces and total area {area}; nothing to evaluate")]
    DegenerateMesh {
        /// Number of faces.
        faces: usize,
        /// Total area.
        area: f64,
    },

    /// The benchmark folder has neither an `off/` nor a `data/off/` folder of meshes.
    #[error(
        "{path}: not a benchmark folder (looked for off/<id>.off with seg/<id>/<id>_<k>.seg, \
         and for the distributed archive's data/off/<id>.off with \
         data/seg/Benchmark/<id>/<id>_<k>.seg; found neither off/ nor data/off/)",
        path = path.display()
    )]
    NotADataset {
        /// The folder given.
        path: PathBuf,
    },

    /// A COSEG folder has no sub-folder holding a `NAME.obj` with its `NAME.seg`.
    #[error(
        "{path}: not a COSEG folder (looked for SET/NAME.obj with SET/NAME.seg beside it)",
        path = path.display()
    )]
    NotACoseg {
        /// The folder given.
        path: PathBuf,
    },

    /// A model has no folder of human segmentations.
    #[error("model {model}: reference folder {path} does not exist", path = path.display())]
    MissingReferences {
        /// The model id.
        model: u32,
        /// The folder looked for.
        path: PathBuf,
    },

    /// A model's reference folder holds no `.seg` file.
    #[error("model {model}: reference folder {path} holds no .seg file", path = path.display())]
    NoReferences {
        /// The model id.
        model: u32,
        /// The folder.
        path: PathBuf,
    },

    /// The Human baseline needs at least two human segmentations of a model.
    #[error("the human baseline needs at least 2 human segmentations, got {found}")]
    TooFewReferences {
        /// Number given.
        found: usize,
    },

    /// An I/O error listing a folder.
    #[error("{path}: {error}", path = path.display())]
    Io {
        /// The folder.
        path: PathBuf,
        /// The error.
        error: std::io::Error,
    },
}
