//! The Object File Format (OFF), ASCII.
//!
//! Accepted: an optional `OFF`/`COFF`/`NOFF`/`CNOFF` header line (counts may follow on the same
//! line), `#` comments anywhere, blank lines, vertex lines with extra columns (colours, normals)
//! ignored, polygon faces fan-triangulated (`n i0 i1 ... in-1` becomes the triangles
//! `(i0, ik, ik+1)`), and trailing colour columns on face lines ignored.

use std::io::{self, Write};

use glam::DVec3;

use crate::error::MeshError;
use crate::io::Parsed;
use crate::mesh::TriMesh;
use crate::palette::label_color;

/// Line-oriented tokenizer that skips comments and blank lines and counts lines.
struct Lines<'a> {
    rest: &'a [u8],
    line: usize,
}

impl<'a> Lines<'a> {
    /// The next non-empty line (without comment), with its 1-based number.
    fn next_line(&mut self) -> Option<(usize, &'a [u8])> {
        while !self.rest.is_empty() {
            let end = self
                .rest
                .iter()
                .position(|&b| b == b'\n')
                .unwrap_or(self.rest.len());
            let mut l = &self.rest[..end];
            self.rest = if end < self.rest.len() {
                &self.rest[end + 1..]
            } else {
                &[]
            };
            self.line += 1;
            if let Some(h) = l.iter().position(|&b| b == b'#') {
                l = &l[..h];
            }
            if l.iter().any(|b| !b.is_ascii_whitespace()) {
                return Some((self.line, l));
            }
        }
        None
    }
}

fn tokens(l: &[u8]) -> impl Iterator<Item = &[u8]> {
    l.split(|b| b.is_ascii_whitespace())
        .filter(|t| !t.is_empty())
}

fn parse_err(line: usize, message: impl Into<String>) -> MeshError {
    MeshError::Parse {
        line,
        message: message.into(),
    }
}

fn num<T: std::str::FromStr>(tok: Option<&[u8]>, line: usize, what: &str) -> Result<T, MeshError> {
    let tok = tok.ok_or_else(|| parse_err(line, format!("missing {what}")))?;
    std::str::from_utf8(tok)
        .ok()
        .and_then(|s| s.parse().ok())
        .ok_or_else(|| {
            parse_err(
                line,
                format!("expected {what}, found {:?}", String::from_utf8_lossy(tok)),
            )
        })
}

/// Parses an OFF file's bytes. Errors name the 1-based line.
///
/// # Errors
/// [`MeshError::Parse`] for malformed or truncated content, non-finite coordinates, faces with
/// fewer than 3 corners and out-of-range indices.
pub fn parse_off(bytes: &[u8]) -> Result<TriMesh, MeshError> {
    parse_off_counted(bytes).map(|p| p.mesh)
}

pub(crate) fn parse_off_counted(bytes: &[u8]) -> Result<Parsed, MeshError> {
    let mut lines = Lines {
        rest: bytes,
        line: 0,
    };
    let (mut ln, mut l) = lines
        .next_line()
        .ok_or_else(|| parse_err(1, "empty file: expected an OFF header"))?;
    let first = tokens(l).next().unwrap_or(&[]);
    let header = matches!(first, b"OFF" | b"COFF" | b"NOFF" | b"CNOFF" | b"NCOFF");
    let mut counts: Vec<&[u8]> = tokens(l).collect();
    if header {
        counts.remove(0);
        if counts.is_empty() {
            (ln, l) = lines
                .next_line()
                .ok_or_else(|| parse_err(ln + 1, "truncated: expected vertex and face counts"))?;
            counts = tokens(l).collect();
        }
    } else if first.first().is_some_and(|b| b.is_ascii_alphabetic()) {
        return Err(parse_err(
            ln,
            format!(
                "expected an OFF header, found {:?}",
                String::from_utf8_lossy(first)
            ),
        ));
    }
    let mut t = counts.into_iter();
    let nv: usize = num(t.next(), ln, "the vertex count")?;
    let nf: usize = num(t.next(), ln, "the face count")?;
    // Guard against absurd counts before allocating.
    let max_items = bytes.len() / 2 + 1;
    if nv > max_items || nf > max_items {
        return Err(parse_err(
            ln,
            format!("counts {nv} vertices, {nf} faces are larger than the file can hold"),
        ));
    }

    let mut positions = Vec::with_capacity(nv);
    for i in 0..nv {
        let (ln, l) = lines.next_line().ok_or_else(|| {
            parse_err(
                lines.line + 1,
                format!("truncated: expected {nv} vertices, found {i}"),
            )
        })?;
        let mut t = tokens(l);
        let x: f64 = num(t.next(), ln, "x coordinate")?;
        let y: f64 = num(t.next(), ln, "y coordinate")?;
        let z: f64 = num(t.next(), ln, "z coordinate")?;
        let p = DVec3::new(x, y, z);
        if !p.is_finite() {
            return Err(parse_err(
                ln,
                format!("vertex {i} has a non-finite coordinate"),
            ));
        }
        positions.push(p);
    }

    let mut faces = Vec::with_capacity(nf);
    let mut corners: Vec<u32> = Vec::with_capacity(8);
    for i in 0..nf {
        let (ln, l) = lines.next_line().ok_or_else(|| {
            parse_err(
                lines.line + 1,
                format!("truncated: expected {nf} faces, found {i}"),
            )
        })?;
        let mut t = tokens(l);
        let n: usize = num(t.next(), ln, "the face's corner count")?;
        if n < 3 {
            return Err(parse_err(
                ln,
                format!("face {i} has {n} corners; a face needs at least 3"),
            ));
        }
        corners.clear();
        for _ in 0..n {
            let v: u64 = num(t.next(), ln, "a vertex index")?;
            if v >= nv as u64 {
                return Err(parse_err(
                    ln,
                    format!(
                        "face {i}: vertex index {v} is out of range (the mesh has {nv} vertices)"
                    ),
                ));
            }
            corners.push(v as u32);
        }
        for k in 1..n - 1 {
            faces.push([corners[0], corners[k], corners[k + 1]]);
        }
    }
    Ok(Parsed {
        mesh: TriMesh::new(positions, faces)?,
        polygons: nf,
    })
}

/// Writes a mesh as ASCII OFF with shortest round-trip coordinates.
///
/// # Errors
/// I/O errors from `w`.
pub fn write_off(w: &mut dyn Write, mesh: &TriMesh) -> io::Result<()> {
    writeln!(w, "OFF")?;
    writeln!(w, "{} {} 0", mesh.num_vertices(), mesh.num_faces())?;
    for p in mesh.positions() {
        writeln!(w, "{} {} {}", p.x, p.y, p.z)?;
    }
    for f in mesh.faces() {
        writeln!(w, "3 {} {} {}", f[0], f[1], f[2])?;
    }
    Ok(())
}

/// Writes a mesh as ASCII OFF, with each face's label colour (sRGB, `0..=255`) after its
/// indices when `labels` is given (the reader ignores those columns).
///
/// # Errors
/// I/O errors from `w`. `labels` must have one entry per face (checked by the caller).
pub fn write_off_with_labels(
    w: &mut dyn Write,
    mesh: &TriMesh,
    labels: Option<&[u32]>,
) -> io::Result<()> {
    let Some(labels) = labels else {
        return write_off(w, mesh);
    };
    writeln!(w, "OFF")?;
    writeln!(w, "{} {} 0", mesh.num_vertices(), mesh.num_faces())?;
    for p in mesh.positions() {
        writeln!(w, "{} {} {}", p.x, p.y, p.z)?;
    }
    for (f, &l) in mesh.faces().iter().zip(labels) {
        let [r, g, b] = label_color(l);
        writeln!(w, "3 {} {} {} {r} {g} {b}", f[0], f[1], f[2])?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_polygons_colours() {
        let src = b"# a comment\nOFF\n\n4 2 0\n0 0 0\n1 0 0 # trailing\n1 1 0 255 0 0\n0 1 0\n4 0 1 2 3 1 2 3\n3 0 2 1\n";
        let m = parse_off(src).unwrap();
        assert_eq!(m.num_vertices(), 4);
        assert_eq!(m.faces(), &[[0, 1, 2], [0, 2, 3], [0, 2, 1]]);
    }

    #[test]
    fn counts_on_header_line() {
        let m = parse_off(b"OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").unwrap();
        assert_eq!(m.num_faces(), 1);
    }

    #[test]
    fn errors_name_the_line() {
        let e = parse_off(b"OFF\n3 1 0\n0 0 0\n1 0 0\n").unwrap_err();
        assert!(matches!(e, MeshError::Parse { line: 5, .. }), "{e}");
        let e = parse_off(b"OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n").unwrap_err();
        assert!(matches!(e, MeshError::Parse { line: 4, .. }), "{e}");
        let e = parse_off(b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n").unwrap_err();
        assert!(
            e.to_string().contains("line 6") && e.to_string().contains("7"),
            "{e}"
        );
        let e = parse_off(b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n").unwrap_err();
        assert!(matches!(e, MeshError::Parse { line: 6, .. }), "{e}");
        let e = parse_off(b"PLY\n").unwrap_err();
        assert!(matches!(e, MeshError::Parse { line: 1, .. }), "{e}");
        let e = parse_off(b"OFF\n999999999999 1 0\n").unwrap_err();
        assert!(matches!(e, MeshError::Parse { line: 2, .. }), "{e}");
    }

    #[test]
    fn round_trip() {
        let m = parse_off(b"OFF\n3 1 0\n0.1 0.2 0.3\n1e-7 0 0\n0 1 0\n3 0 1 2\n").unwrap();
        let mut out = Vec::new();
        write_off(&mut out, &m).unwrap();
        assert_eq!(parse_off(&out).unwrap(), m);
    }
}
