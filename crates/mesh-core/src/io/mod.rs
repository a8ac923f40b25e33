//! Reading and writing mesh files.
//!
//! [`read_mesh`] picks the format from the file extension ([`Format::from_path`]); use
//! [`read_mesh_as`] to override it. Every reader keeps the file's face order, because
//! segmentation files refer to faces by index. Writers never leave a half-written file behind:
//! they write to a temporary file in the same folder and rename it ([`write_atomic`]).

mod off;

use std::io::Write;
use std::path::Path;

pub use off::{parse_off, write_off};

use crate::error::MeshError;
use crate::mesh::TriMesh;

/// A mesh file format.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Format {
    /// Object File Format (`.off`), ASCII.
    Off,
}

impl Format {
    /// Chooses a format from a path's extension (case-insensitive).
    ///
    /// # Errors
    /// [`MeshError::UnknownFormat`] when the extension is missing or not a known one.
    pub fn from_path(path: &Path) -> Result<Self, MeshError> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .unwrap_or("")
            .to_ascii_lowercase();
        Self::from_extension(&ext).ok_or(MeshError::UnknownFormat { extension: ext })
    }

    /// The format for an extension without the dot (`"off"`), if known.
    pub fn from_extension(ext: &str) -> Option<Self> {
        match ext.to_ascii_lowercase().as_str() {
            "off" => Some(Format::Off),
            _ => None,
        }
    }
}

/// Reads a whole file, mapping the error to [`MeshError::Io`].
pub(crate) fn read_bytes(path: &Path) -> Result<Vec<u8>, MeshError> {
    std::fs::read(path).map_err(|error| MeshError::Io {
        path: path.to_path_buf(),
        error,
    })
}

/// Reads a mesh, choosing the format by extension.
///
/// # Errors
/// I/O errors, [`MeshError::UnknownFormat`], and any parse or validity error, wrapped in
/// [`MeshError::InFile`] with the file's path.
pub fn read_mesh(path: impl AsRef<Path>) -> Result<TriMesh, MeshError> {
    let path = path.as_ref();
    let format = Format::from_path(path).map_err(|e| e.in_file(path))?;
    read_mesh_as(path, format)
}

/// Reads a mesh in the given format.
///
/// # Errors
/// As [`read_mesh`].
pub fn read_mesh_as(path: impl AsRef<Path>, format: Format) -> Result<TriMesh, MeshError> {
    let path = path.as_ref();
    let bytes = read_bytes(path)?;
    match format {
        Format::Off => parse_off(&bytes),
    }
    .map_err(|e| e.in_file(path))
}

/// Writes a mesh, choosing the format by extension.
///
/// # Errors
/// [`MeshError::UnknownFormat`] or an I/O error; no partial file is left behind.
pub fn write_mesh(path: impl AsRef<Path>, mesh: &TriMesh) -> Result<(), MeshError> {
    let path = path.as_ref();
    let format = Format::from_path(path).map_err(|e| e.in_file(path))?;
    match format {
        Format::Off => write_atomic(path, |w| write_off(w, mesh)),
    }
}

/// Writes a file atomically: `write` fills a temporary file in the destination's folder, which
/// is then renamed over `path`. On any error the temporary file is removed and `path` is left as
/// it was.
///
/// # Errors
/// [`MeshError::Io`] naming `path`.
pub fn write_atomic<F>(path: &Path, write: F) -> Result<(), MeshError>
where
    F: FnOnce(&mut dyn Write) -> std::io::Result<()>,
{
    let io_err = |error| MeshError::Io {
        path: path.to_path_buf(),
        error,
    };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let mut tmp = tempfile::Builder::new()
        .prefix(".meshseg-")
        .suffix(".tmp")
        .tempfile_in(dir)
        .map_err(io_err)?;
    {
        let mut w = std::io::BufWriter::new(tmp.as_file_mut());
        write(&mut w).map_err(io_err)?;
        w.flush().map_err(io_err)?;
    }
    tmp.persist(path).map_err(|e| io_err(e.error))?;
    Ok(())
}
