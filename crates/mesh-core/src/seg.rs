//! The benchmark's segmentation label files (`.seg`): one non-negative integer per line, one
//! line per face, in face order. Labels need not be contiguous.

use std::io::Write;
use std::path::Path;

use crate::error::MeshError;
use crate::io::{read_bytes, write_atomic};

/// Parses `.seg` content. When `num_faces` is given, the number of labels must match it.
///
/// Blank lines are skipped (some files end with one); anything else that is not a non-negative
/// integer is an error naming its 1-based line.
///
/// # Errors
/// [`MeshError::Parse`] for a bad line, [`MeshError::SegLineCount`] for a count mismatch.
pub fn parse_seg(bytes: &[u8], num_faces: Option<usize>) -> Result<Vec<u32>, MeshError> {
    let mut labels = Vec::with_capacity(num_faces.unwrap_or(bytes.len() / 2));
    for (i, line) in bytes.split(|&b| b == b'\n').enumerate() {
        let t = line.trim_ascii();
        if t.is_empty() {
            continue;
        }
        let label = std::str::from_utf8(t)
            .ok()
            .and_then(|s| s.parse::<u32>().ok())
            .filter(|&l| l != u32::MAX)
            .ok_or_else(|| MeshError::Parse {
                line: i + 1,
                message: format!(
                    "expected a non-negative integer label, found {:?}",
                    String::from_utf8_lossy(t)
                ),
            })?;
        labels.push(label);
    }
    if let Some(n) = num_faces
        && labels.len() != n
    {
        return Err(MeshError::SegLineCount {
            expected: n,
            found: labels.len(),
        });
    }
    Ok(labels)
}

/// Reads a `.seg` file, checking it has `num_faces` labels when given.
///
/// # Errors
/// As [`parse_seg`], wrapped with the file's path.
pub fn read_seg(path: impl AsRef<Path>, num_faces: Option<usize>) -> Result<Vec<u32>, MeshError> {
    let path = path.as_ref();
    parse_seg(&read_bytes(path)?, num_faces).map_err(|e| e.in_file(path))
}

/// Writes labels as a `.seg` file atomically.
///
/// # Errors
/// [`MeshError::Io`].
pub fn write_seg(path: impl AsRef<Path>, labels: &[u32]) -> Result<(), MeshError> {
    write_atomic(path.as_ref(), |w| write_seg_to(w, labels))
}

/// Writes labels in `.seg` form to any writer.
///
/// # Errors
/// I/O errors from `w`.
pub fn write_seg_to(w: &mut dyn Write, labels: &[u32]) -> std::io::Result<()> {
    for l in labels {
        writeln!(w, "{l}")?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_and_errors() {
        assert_eq!(parse_seg(b"0\n3\n3\n\n", Some(3)).unwrap(), vec![0, 3, 3]);
        let e = parse_seg(b"0\n1\n", Some(3)).unwrap_err();
        assert!(matches!(
            e,
            MeshError::SegLineCount {
                expected: 3,
                found: 2
            }
        ));
        let e = parse_seg(b"0\n-1\n2\n", Some(3)).unwrap_err();
        assert!(matches!(e, MeshError::Parse { line: 2, .. }), "{e}");
        let e = parse_seg(b"0\nx\n", None).unwrap_err();
        assert!(e.to_string().contains("line 2"));
    }

    #[test]
    fn write_read() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.seg");
        write_seg(&p, &[4, 0, 2]).unwrap();
        assert_eq!(read_seg(&p, Some(3)).unwrap(), vec![4, 0, 2]);
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = std::fs::metadata(&p).unwrap().permissions().mode();
            assert_eq!(
                mode & 0o777,
                0o644,
                "output files are world-readable, not 0600"
            );
        }
        let e = read_seg(&p, Some(4)).unwrap_err();
        assert!(e.to_string().contains("a.seg"), "{e}");
    }
}
