//! What a lenient reader accepted: [`ReadWarning`]s, one per [`WarningKind`].

use std::path::Path;

/// A kind of harmless deviation from a format that a reader accepted (see the [`crate::io`]
/// module docs for the table of cases).
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[non_exhaustive]
pub enum WarningKind {
    /// OFF: the header keyword runs into the vertex count (`OFF8 6 12`); the counts were read.
    OffHeaderJoined,
    /// OBJ: a line continued on the next with a trailing backslash; the lines were joined.
    ObjLineContinuation,
    /// OBJ: a face names texture-coordinate or normal indices that the file does not have;
    /// they were ignored (only positions are read).
    ObjMissingAttribute,
    /// OBJ: a face with fewer than three corners; it was skipped.
    ObjShortFace,
    /// OBJ: an `mtllib` names a file that is not there, or an `usemtl` names no material;
    /// the line was skipped (materials are never read).
    ObjMaterialSkipped,
    /// ASCII PLY: an element's line carries more values than the header declares; the extra
    /// values were skipped.
    PlyExtraValues,
    /// Vertices at exactly the position of an earlier vertex (bit for bit, `-0.0` equal to
    /// `0.0`) were merged into it, whatever the format and whatever else the file gives them
    /// (normals, texture coordinates, colours); the count is the number of vertices merged.
    DuplicatePositionsWelded,
    /// Welding merged vertices that were not exact copies of another but within the weld
    /// tolerance (`1e-6` of the bounding box diagonal, see [`crate::io::weld_near`]); the
    /// count is the number of vertices merged.
    NearCoincidentWelded,
}

impl WarningKind {
    /// A short stable name (`off-header-joined`, ...), for machine-readable output.
    pub fn name(self) -> &'static str {
        match self {
            WarningKind::OffHeaderJoined => "off-header-joined",
            WarningKind::ObjLineContinuation => "obj-line-continuation",
            WarningKind::ObjMissingAttribute => "obj-missing-attribute",
            WarningKind::ObjShortFace => "obj-short-face",
            WarningKind::ObjMaterialSkipped => "obj-material-skipped",
            WarningKind::PlyExtraValues => "ply-extra-values",
            WarningKind::DuplicatePositionsWelded => "duplicate-positions-welded",
            WarningKind::NearCoincidentWelded => "near-coincident-welded",
        }
    }
}

impl std::fmt::Display for WarningKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One kind of deviation a reader accepted: how often, and where it first happened.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub struct ReadWarning {
    /// What kind of deviation.
    pub kind: WarningKind,
    /// How many times it happened (lines, faces or values, as the message says).
    pub count: usize,
    /// The 1-based line of the first occurrence (text formats).
    pub first_line: Option<usize>,
    /// The face (polygon in file order) of the first occurrence, when it concerns a face.
    pub first_face: Option<usize>,
    /// What happened, and what the reader did, for the first occurrence.
    pub message: String,
}

impl std::fmt::Display for ReadWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if let Some(l) = self.first_line {
            write!(f, "line {l}: ")?;
        }
        write!(f, "{}", self.message)?;
        if self.count > 1 {
            write!(f, " ({} times in all)", self.count)?;
        }
        Ok(())
    }
}

/// The reader's context: strictness and the warnings noted so far.
pub(crate) struct Ctx {
    pub strict: bool,
    warnings: Vec<ReadWarning>,
}

impl Ctx {
    pub fn new(strict: bool) -> Self {
        Self {
            strict,
            warnings: Vec::new(),
        }
    }

    /// Counts one occurrence of `kind`; the first one's place and message are kept.
    pub fn note(
        &mut self,
        kind: WarningKind,
        line: Option<usize>,
        face: Option<usize>,
        message: impl FnOnce() -> String,
    ) {
        self.note_n(kind, 1, line, face, message);
    }

    /// Counts `n` occurrences of `kind`.
    pub fn note_n(
        &mut self,
        kind: WarningKind,
        n: usize,
        line: Option<usize>,
        face: Option<usize>,
        message: impl FnOnce() -> String,
    ) {
        match self.warnings.iter_mut().find(|w| w.kind == kind) {
            Some(w) => w.count += n,
            None => self.warnings.push(ReadWarning {
                kind,
                count: n,
                first_line: line,
                first_face: face,
                message: message(),
            }),
        }
    }

    pub fn finish(self) -> Vec<ReadWarning> {
        self.warnings
    }
}

/// Logs each warning as a `tracing` warning (with the file when known).
pub(crate) fn log(path: Option<&Path>, warnings: &[ReadWarning]) {
    for w in warnings {
        match path {
            Some(p) => tracing::warn!(
                file = %p.display(),
                kind = w.kind.name(),
                count = w.count,
                "{}: {w}",
                p.display()
            ),
            None => tracing::warn!(kind = w.kind.name(), count = w.count, "{w}"),
        }
    }
}
