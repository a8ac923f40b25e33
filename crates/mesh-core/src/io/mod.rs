//! Reading and writing mesh files.
//!
//! [`read_mesh`] picks the format from the file extension ([`Format::from_path`]);
//! [`read_mesh_as`] and [`read_mesh_with`] (with [`ReadOptions`]) override it and report what
//! the reader did ([`ReadReport`]). Every reader keeps the file's face order, because
//! segmentation files refer to faces by index; polygons are fan-triangulated in place (`n`
//! corners `i0 .. i(n-1)` become the triangles `(i0, ik, ik+1)`, in order).
//!
//! | format | read | write | notes |
//! | --- | --- | --- | --- |
//! | OFF | ASCII | ASCII, per-face colours with labels | hand-written byte parser |
//! | OBJ | via `tobj` | `v`/`f`, a `g segment_N` group per label run | objects merged in file order |
//! | PLY | ASCII, binary LE/BE | binary LE, `double` coordinates, per-face `uchar` RGB | hand-written |
//! | STL | ASCII, binary | binary (`f32`, no labels) | hand-written |
//! | glTF/GLB | via `gltf` | one node + mesh + material per label | default scene, node transforms applied |
//!
//! **Welding.** One weld runs after every reader, in two steps on the same union of vertex
//! groups ([`weld_near`]):
//!
//! 1. **Exact copies**: vertices at bit-identical positions (`-0.0` equal to `0.0`) are merged,
//!    in every format and whatever else the file gives them (normals, texture coordinates,
//!    colours), with a [`WarningKind::DuplicatePositionsWelded`] warning counting them. For
//!    the geometry we segment a vertex written twice at one position is one point: exporters
//!    write one vertex per corner wherever the normal or the texture coordinate changes
//!    (split normals, UV seams, CAD faces meshed one by one), and every such seam would
//!    otherwise cut the surface. STL stores every triangle with its own three corners, and OBJ
//!    (as tobj numbers it) and glTF split at seams too. A hash table of the positions' bit
//!    patterns, one pass in vertex order ([`weld_exact`]).
//! 2. **Near-coincident vertices**, within [`NEAR_TOLERANCE`] (`1e-6`) of the bounding box
//!    diagonal ([`weld_near`], whose docs say why: STL's `float32` corners of the same point
//!    can differ in their last bits), in the formats that store unconnected corners (OBJ,
//!    STL, glTF, GLB: [`Format::stores_unconnected_corners`]) and in OFF and PLY polygon
//!    soups (no vertex used by two of the file's polygons), with a
//!    [`WarningKind::NearCoincidentWelded`] warning counting them. An indexed OFF or PLY
//!    file whose polygons share vertices says which vertices are one: its other near
//!    vertices are kept apart.
//!
//! Face order and corner order are kept (labels stay one per face of the file), vertices are
//! numbered by their first occurrence, and [`ReadReport::weld`] says how many were merged.
//! [`ReadOptions::strict`] keeps the vertices of OFF and PLY files as written, and welds the
//! exact copies of the formats that store unconnected corners only (without them an STL file
//! is a heap of loose triangles). [`Weld::Always`] applies both steps to every format,
//! [`Weld::Never`] neither. The benchmark's OFF files share their vertices and hold no two
//! at one position, so they load exactly as written.
//!
//! **Leniency.** The readers accept the harmless deviations that trimesh and MeshLab accept,
//! and say what they did: one [`ReadWarning`] per kind of deviation ([`WarningKind`]) with its
//! count and the first line (or face) where it happened, returned in [`ReadReport::warnings`]
//! and logged as a `tracing` warning. The cases, each with a file in `fixtures/wild/`:
//!
//! | case | file | what the reader does |
//! | --- | --- | --- |
//! | OFF header run into its counts (`OFF8 6 12`) | `off_header_joined.off` | reads the counts ([`WarningKind::OffHeaderJoined`]) |
//! | OBJ line continued with a trailing backslash | `obj_continuation.obj` | joins the lines ([`WarningKind::ObjLineContinuation`]) |
//! | OBJ face naming `vt`/`vn` indices the file lacks | `obj_missing_vt_vn.obj` | ignores them, positions only ([`WarningKind::ObjMissingAttribute`]) |
//! | OBJ face with fewer than three corners | `obj_short_face.obj` | skips the face ([`WarningKind::ObjShortFace`]) |
//! | ASCII PLY line with more values than the header declares | `ply_extra_values.ply` | skips the extra values to the end of the line ([`WarningKind::PlyExtraValues`]) |
//! | OBJ `mtllib` naming a missing file, `usemtl` naming nothing | `obj_missing_material.obj` | skips the lines, reads the faces ([`WarningKind::ObjMaterialSkipped`]) |
//! | vertices written twice at one position (soups, split normals or UV seams, CAD faces meshed apart) | `soup.ply`, `soup.off`, `quad-soup.ply`, `split-normals.ply`, `cad-seams.ply` | merges them ([`WarningKind::DuplicatePositionsWelded`]) |
//! | corners of a welded file a few `float32` bits apart | `riser.stl`, `pocket.ply` | merges them within `1e-6` of the diagonal ([`WarningKind::NearCoincidentWelded`]) |
//!
//! Truly broken files are still errors: indices out of range, non-finite coordinates (refused
//! by every reader before the weld), truncated files, malformed numbers.
//! [`ReadOptions::strict`] turns the leniency off: every case above is then refused with the
//! error the reader gave before it was lenient (OFF and PLY vertices are kept as written, and
//! the other formats' welding merges exact copies only).
//!
//! **Errors** are [`MeshError`]s wrapped in [`MeshError::InFile`] naming the file, with the
//! 1-based line (text formats), the byte offset (binary formats), the face index or the glTF
//! JSON path inside. No reader panics on any input (checked by property tests and fuzzing).
//!
//! Writers never leave a half-written file behind: they write to a temporary file in the same
//! folder and rename it ([`write_atomic`]).

mod gltf_io;
mod obj;
mod off;
mod ply;
mod stl;
mod warn;
mod weld;

use std::io::Write;
use std::path::Path;

pub use gltf_io::{parse_gltf, write_glb, write_gltf};
pub use obj::{parse_obj, write_obj};
pub use off::{parse_off, write_off, write_off_with_labels};
pub use ply::{parse_ply, write_ply};
pub use stl::{parse_stl, write_stl};
pub(crate) use warn::Ctx;
pub use warn::{ReadWarning, WarningKind};
pub use weld::{NEAR_TOLERANCE, WeldReport, near_tolerance, weld_exact, weld_near};

use crate::error::MeshError;
use crate::mesh::TriMesh;

/// A mesh file format.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Format {
    /// Object File Format (`.off`), ASCII.
    Off,
    /// Wavefront OBJ (`.obj`).
    Obj,
    /// Stanford polygon format (`.ply`), ASCII or binary.
    Ply,
    /// Stereolithography (`.stl`), ASCII or binary.
    Stl,
    /// glTF 2.0 JSON (`.gltf`), with embedded (data URI) or external buffers.
    Gltf,
    /// glTF 2.0 binary container (`.glb`).
    Glb,
}

impl Format {
    /// Every format, in a fixed order.
    pub const ALL: [Format; 6] = [
        Format::Off,
        Format::Obj,
        Format::Ply,
        Format::Stl,
        Format::Gltf,
        Format::Glb,
    ];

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
            "obj" => Some(Format::Obj),
            "ply" => Some(Format::Ply),
            "stl" => Some(Format::Stl),
            "gltf" => Some(Format::Gltf),
            "glb" => Some(Format::Glb),
            _ => None,
        }
    }

    /// The usual file extension (lower case, no dot).
    pub fn extension(self) -> &'static str {
        match self {
            Format::Off => "off",
            Format::Obj => "obj",
            Format::Ply => "ply",
            Format::Stl => "stl",
            Format::Gltf => "gltf",
            Format::Glb => "glb",
        }
    }

    /// Whether the format stores unconnected corners (OBJ, STL, glTF, GLB): [`Weld::Auto`]
    /// welds their near-coincident vertices as well as their exact copies, and welds their
    /// exact copies under [`ReadOptions::strict`] too (module docs).
    pub fn stores_unconnected_corners(self) -> bool {
        matches!(self, Format::Obj | Format::Stl | Format::Gltf | Format::Glb)
    }
}

impl std::fmt::Display for Format {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Format::Off => "OFF",
            Format::Obj => "OBJ",
            Format::Ply => "PLY",
            Format::Stl => "STL",
            Format::Gltf => "glTF",
            Format::Glb => "GLB",
        })
    }
}

/// When to merge coincident vertex positions after reading (module docs).
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum Weld {
    /// Merge exact copies in every format; merge near-coincident vertices too in the formats
    /// that store unconnected corners ([`Format::stores_unconnected_corners`]) and in OFF and
    /// PLY polygon soups (no vertex used by two polygons). Under [`ReadOptions::strict`]: exact
    /// copies of the formats that store unconnected corners only; OFF and PLY as written. The
    /// default.
    #[default]
    Auto,
    /// Merge exact copies and near-coincident vertices in every format (exact copies only
    /// under [`ReadOptions::strict`]).
    Always,
    /// Never weld: vertices are exactly as the reader produced them.
    Never,
}

/// Options for [`read_mesh_with`] and [`parse_mesh`].
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub struct ReadOptions {
    /// The format to read. Default value: `None` (chosen by the file extension).
    pub format: Option<Format>,
    /// Whether to weld coincident positions. Default value: [`Weld::Auto`].
    pub weld: Weld,
    /// Refuse the harmless deviations the readers otherwise accept with a warning (see the
    /// module docs), with the errors they gave before they accepted them, and keep the
    /// vertices of OFF and PLY files as written under [`Weld::Auto`] (only the formats that
    /// store unconnected corners are welded, exact copies only). Default value: `false`.
    pub strict: bool,
}

impl ReadOptions {
    /// The default options.
    pub const DEFAULT: Self = Self {
        format: None,
        weld: Weld::Auto,
        strict: false,
    };

    /// The default options with [`Self::strict`] set.
    pub const STRICT: Self = Self::DEFAULT.with_strict(true);

    /// Sets [`Self::strict`].
    pub const fn with_strict(mut self, strict: bool) -> Self {
        self.strict = strict;
        self
    }

    /// Sets [`Self::format`].
    pub const fn with_format(mut self, format: Option<Format>) -> Self {
        self.format = format;
        self
    }

    /// Sets [`Self::weld`].
    pub const fn with_weld(mut self, weld: Weld) -> Self {
        self.weld = weld;
        self
    }
}

impl Default for ReadOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// What a reader did besides producing the mesh.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub struct ReadReport {
    /// The format that was read.
    pub format: Format,
    /// Number of faces (polygons) in the file, before fan triangulation.
    pub polygons: usize,
    /// The weld step's result, when it ran.
    pub weld: Option<WeldReport>,
    /// What the reader accepted with a warning, one entry per kind, in the order first met
    /// (empty for a clean file, and always empty with [`ReadOptions::strict`]).
    pub warnings: Vec<ReadWarning>,
}

/// A reader's raw result: the mesh and its polygon count before triangulation.
pub(crate) struct Parsed {
    pub mesh: TriMesh,
    pub polygons: usize,
    /// No vertex is used by two polygons (only computed by the OFF and PLY readers).
    pub soup: bool,
}

/// Finds whether any vertex is used by two polygons (cheap: one owner per vertex).
pub(crate) struct SoupCheck {
    owner: Vec<u32>,
    shared: bool,
}

impl SoupCheck {
    pub fn new(num_vertices: usize) -> Self {
        Self {
            owner: vec![u32::MAX; num_vertices],
            shared: false,
        }
    }

    /// Records polygon `p`'s corners (in range).
    #[inline]
    pub fn polygon(&mut self, p: usize, corners: &[u32]) {
        if self.shared {
            return;
        }
        let p = p as u32;
        for &v in corners {
            let o = &mut self.owner[v as usize];
            if *o == u32::MAX {
                *o = p;
            } else if *o != p {
                self.shared = true;
                return;
            }
        }
    }

    /// Whether the polygons recorded share no vertex (and there are at least two of them).
    pub fn is_soup(&self, polygons: usize) -> bool {
        !self.shared && polygons >= 2
    }
}

/// Reads a whole file, mapping the error to [`MeshError::Io`].
pub(crate) fn read_bytes(path: &Path) -> Result<Vec<u8>, MeshError> {
    std::fs::read(path).map_err(|error| MeshError::Io {
        path: path.to_path_buf(),
        error,
    })
}

/// Reads a mesh, choosing the format by extension (with the default [`ReadOptions`]).
///
/// # Errors
/// I/O errors, [`MeshError::UnknownFormat`], and any parse or validity error, wrapped in
/// [`MeshError::InFile`] with the file's path.
pub fn read_mesh(path: impl AsRef<Path>) -> Result<TriMesh, MeshError> {
    read_mesh_with(path, &ReadOptions::DEFAULT).map(|(m, _)| m)
}

/// Reads a mesh in the given format (welding as [`Weld::Auto`]).
///
/// # Errors
/// As [`read_mesh`].
pub fn read_mesh_as(path: impl AsRef<Path>, format: Format) -> Result<TriMesh, MeshError> {
    read_mesh_with(path, &ReadOptions::DEFAULT.with_format(Some(format))).map(|(m, _)| m)
}

/// Reads a mesh with options, returning what the reader did.
///
/// # Errors
/// As [`read_mesh`].
pub fn read_mesh_with(
    path: impl AsRef<Path>,
    options: &ReadOptions,
) -> Result<(TriMesh, ReadReport), MeshError> {
    let path = path.as_ref();
    let format = match options.format {
        Some(f) => f,
        // A path that cannot be opened says so (`No such file or directory`), rather than
        // that its (missing) extension names no format.
        None => Format::from_path(path).map_err(|e| match std::fs::metadata(path) {
            Err(error) => MeshError::Io {
                path: path.to_path_buf(),
                error,
            },
            Ok(_) => e.in_file(path),
        })?,
    };
    let bytes = read_bytes(path)?;
    let base = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let (mesh, report) =
        parse_impl(&bytes, format, options, Some(base)).map_err(|e| e.in_file(path))?;
    warn::log(Some(path), &report.warnings);
    Ok((mesh, report))
}

/// Parses a mesh from memory in the given format. glTF files with external buffers cannot be
/// read this way (there is no folder to find them in); use [`read_mesh_with`].
///
/// # Errors
/// Any parse or validity error (without a file name).
pub fn parse_mesh(
    bytes: &[u8],
    format: Format,
    options: &ReadOptions,
) -> Result<(TriMesh, ReadReport), MeshError> {
    let (mesh, report) = parse_impl(bytes, format, options, None)?;
    warn::log(None, &report.warnings);
    Ok((mesh, report))
}

/// Which weld [`parse_impl`] runs.
#[derive(Copy, Clone, PartialEq, Eq)]
enum WeldMode {
    None,
    Exact,
    Near,
}

fn parse_impl(
    bytes: &[u8],
    format: Format,
    options: &ReadOptions,
    base: Option<&Path>,
) -> Result<(TriMesh, ReadReport), MeshError> {
    let mut ctx = Ctx::new(options.strict);
    let parsed = match format {
        Format::Off => off::parse_off_counted(bytes, &mut ctx)?,
        Format::Obj => obj::parse_obj_counted(bytes, &mut ctx, base)?,
        Format::Ply => ply::parse_ply_counted(bytes, &mut ctx)?,
        Format::Stl => stl::parse_stl_counted(bytes)?,
        Format::Gltf | Format::Glb => gltf_io::parse_gltf_counted(bytes, base)?,
    };
    // One weld for every format: exact copies always (unless strict), near-coincident
    // vertices too where corners are stored unconnected (module docs).
    let corners = format.stores_unconnected_corners();
    let soup = parsed.soup && !corners;
    let mode = match (options.weld, options.strict) {
        (Weld::Never, _) => WeldMode::None,
        (Weld::Auto, true) if !corners => WeldMode::None,
        (Weld::Auto | Weld::Always, true) => WeldMode::Exact,
        (Weld::Auto, false) if !corners && !soup => WeldMode::Exact,
        (Weld::Auto | Weld::Always, false) => WeldMode::Near,
    };
    let (mesh, weld) = match mode {
        WeldMode::None => (parsed.mesh, None),
        WeldMode::Exact | WeldMode::Near => {
            let (m, r) = if mode == WeldMode::Exact {
                weld_exact(&parsed.mesh)
            } else {
                weld_near(&parsed.mesh)
            };
            let exact = r.merged - r.merged_near;
            if exact > 0 && !options.strict {
                ctx.note_n(
                    WarningKind::DuplicatePositionsWelded,
                    exact,
                    None,
                    None,
                    || {
                        format!(
                            "a vertex at exactly the position of an earlier one merged into it{}",
                            if soup {
                                " (the file is a polygon soup: no vertex is shared by two polygons)"
                            } else {
                                ""
                            }
                        )
                    },
                );
            }
            if r.merged_near > 0 {
                ctx.note_n(
                    WarningKind::NearCoincidentWelded,
                    r.merged_near,
                    None,
                    None,
                    || {
                        format!(
                            "a vertex within {:e} of another (1e-6 of the bounding box diagonal) merged into it",
                            near_tolerance(&parsed.mesh),
                        )
                    },
                );
            }
            if r.merged > 0 {
                tracing::debug!(
                    merged = r.merged,
                    before = r.vertices_before,
                    after = r.vertices_after,
                    "welded coincident vertices"
                );
            }
            (m, Some(r))
        }
    };
    let warnings = ctx.finish();
    Ok((
        mesh,
        ReadReport {
            format,
            polygons: parsed.polygons,
            weld,
            warnings,
        },
    ))
}

/// Writes a mesh, choosing the format by extension.
///
/// # Errors
/// [`MeshError::UnknownFormat`] or an I/O error; no partial file is left behind.
pub fn write_mesh(path: impl AsRef<Path>, mesh: &TriMesh) -> Result<(), MeshError> {
    write_mesh_with_labels(path, mesh, None)
}

/// Writes a mesh, choosing the format by extension, coloured by per-face segment labels when
/// given (colours from [`crate::palette`]).
///
/// - OFF: each face line carries its label's sRGB colour (`3 a b c r g b`).
/// - OBJ: consecutive faces with the same label form a group `g segment_<label>` (face order is
///   kept; OBJ has no standard per-face colour).
/// - PLY: per-face `red green blue` properties.
/// - STL: binary, labels are dropped (STL has no colours).
/// - glTF/GLB: one node, mesh and material per label (faces grouped by label, ascending; face
///   order is kept within a label). Without labels: one node and mesh in face order.
///
/// # Errors
/// [`MeshError::LabelCount`] when `labels` does not have one entry per face,
/// [`MeshError::UnknownFormat`] for an unknown extension, or an I/O error
/// naming the file. No partial file is left behind.
pub fn write_mesh_with_labels(
    path: impl AsRef<Path>,
    mesh: &TriMesh,
    labels: Option<&[u32]>,
) -> Result<(), MeshError> {
    let path = path.as_ref();
    let format = Format::from_path(path).map_err(|e| e.in_file(path))?;
    write_mesh_as(path, mesh, labels, format)
}

/// Writes a mesh in the given format; see [`write_mesh_with_labels`].
///
/// # Errors
/// As [`write_mesh_with_labels`].
pub fn write_mesh_as(
    path: impl AsRef<Path>,
    mesh: &TriMesh,
    labels: Option<&[u32]>,
    format: Format,
) -> Result<(), MeshError> {
    let path = path.as_ref();
    if let Some(l) = labels
        && l.len() != mesh.num_faces()
    {
        return Err(MeshError::LabelCount {
            expected: mesh.num_faces(),
            found: l.len(),
        }
        .in_file(path));
    }
    match format {
        Format::Off => write_atomic(path, |w| write_off_with_labels(w, mesh, labels)),
        Format::Obj => write_atomic(path, |w| write_obj(w, mesh, labels)),
        Format::Ply => write_atomic(path, |w| write_ply(w, mesh, labels)),
        Format::Glb => write_atomic(path, |w| write_glb(w, mesh, labels)),
        Format::Gltf => write_atomic(path, |w| write_gltf(w, mesh, labels)),
        Format::Stl => write_atomic(path, |w| write_stl(w, mesh)),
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
    // Temporary files are created owner-only (0600); the result is an ordinary output file.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        tmp.as_file()
            .set_permissions(std::fs::Permissions::from_mode(0o644))
            .map_err(io_err)?;
    }
    tmp.persist(path).map_err(|e| io_err(e.error))?;
    Ok(())
}

/// Shared helper: a [`MeshError::Parse`].
pub(crate) fn parse_err(line: usize, message: impl Into<String>) -> MeshError {
    MeshError::Parse {
        line,
        message: message.into(),
    }
}

/// Shared helper: a [`MeshError::Binary`].
pub(crate) fn bin_err(offset: usize, message: impl Into<String>) -> MeshError {
    MeshError::Binary {
        offset: offset as u64,
        message: message.into(),
    }
}

/// Fan-triangulates polygon `corners` onto `faces`.
#[inline]
pub(crate) fn fan(corners: &[u32], faces: &mut Vec<[u32; 3]>) {
    for k in 1..corners.len().saturating_sub(1) {
        faces.push([corners[0], corners[k], corners[k + 1]]);
    }
}
