//! STL, ASCII and binary (hand-written: the format is tiny, and errors must name the facet and
//! the line or byte, which `stl_io`'s errors do not).
//!
//! Every facet becomes a face with three fresh vertices, in file order; the reader's caller
//! welds them ([`crate::io::Weld::Auto`]). Facet normals are ignored (the corner order defines
//! the orientation). Binary is recognised by its size (`84 + 50 n` bytes for `n` facets, the
//! count stored at byte 80), which is what tells apart the many binary files whose 80-byte
//! header starts with `solid`; anything else that starts with `solid` is read as ASCII.

use glam::DVec3;

use crate::error::MeshError;
use crate::io::{Parsed, bin_err, parse_err};
use crate::mesh::TriMesh;

/// Parses an STL file's bytes (ASCII or binary).
///
/// # Errors
/// [`MeshError::Binary`] (byte offset) or [`MeshError::Parse`] (line) for malformed content,
/// including non-finite coordinates.
pub fn parse_stl(bytes: &[u8]) -> Result<TriMesh, MeshError> {
    parse_stl_counted(bytes).map(|p| p.mesh)
}

pub(crate) fn parse_stl_counted(bytes: &[u8]) -> Result<Parsed, MeshError> {
    if bytes.len() >= 84 {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
        if 84 + 50 * n == bytes.len() as u64 {
            return parse_binary(bytes, n as usize);
        }
    }
    let start = bytes.trim_ascii_start();
    if start.len() >= 5 && start[..5].eq_ignore_ascii_case(b"solid") {
        return parse_ascii(bytes);
    }
    if bytes.len() >= 84 {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
        return Err(bin_err(
            80,
            format!(
                "binary STL header says {n} facets, which needs {} bytes, but the file has {} bytes (truncated or not STL)",
                84 + 50 * n,
                bytes.len()
            ),
        ));
    }
    Err(bin_err(
        0,
        format!(
            "not an STL file: {} bytes, too short for binary STL (84 bytes minimum) and no ASCII 'solid' header",
            bytes.len()
        ),
    ))
}

fn parse_binary(bytes: &[u8], n: usize) -> Result<Parsed, MeshError> {
    if n >= (u32::MAX as usize) / 3 {
        return Err(MeshError::TooLarge {
            vertices: 3 * n,
            faces: n,
        });
    }
    let f32_at =
        |o: usize| f32::from_le_bytes([bytes[o], bytes[o + 1], bytes[o + 2], bytes[o + 3]]);
    let mut positions = Vec::with_capacity(3 * n);
    let mut faces = Vec::with_capacity(n);
    for f in 0..n {
        let rec = 84 + 50 * f;
        for c in 0..3 {
            let o = rec + 12 + 12 * c;
            let p = DVec3::new(
                f64::from(f32_at(o)),
                f64::from(f32_at(o + 4)),
                f64::from(f32_at(o + 8)),
            );
            if !p.is_finite() {
                return Err(bin_err(
                    o,
                    format!("facet {f}, corner {c} has a non-finite coordinate"),
                ));
            }
            positions.push(p);
        }
        let v = 3 * f as u32;
        faces.push([v, v + 1, v + 2]);
    }
    Ok(Parsed {
        mesh: TriMesh::new(positions, faces)?,
        polygons: n,
        soup: false,
    })
}

/// Whitespace tokens with their 1-based line numbers.
struct Tokens<'a> {
    rest: &'a [u8],
    line: usize,
}

impl<'a> Tokens<'a> {
    fn next(&mut self) -> Option<(usize, &'a [u8])> {
        loop {
            let b = *self.rest.first()?;
            if b == b'\n' {
                self.line += 1;
            }
            if b.is_ascii_whitespace() {
                self.rest = &self.rest[1..];
            } else {
                break;
            }
        }
        let end = self
            .rest
            .iter()
            .position(|b| b.is_ascii_whitespace())
            .unwrap_or(self.rest.len());
        let (t, r) = self.rest.split_at(end);
        self.rest = r;
        Some((self.line, t))
    }

    /// Skips the rest of the current line (solid names may contain spaces).
    fn skip_line(&mut self) {
        match self.rest.iter().position(|&b| b == b'\n') {
            Some(i) => self.rest = &self.rest[i..],
            None => self.rest = &[],
        }
    }

    fn expect(&mut self, word: &str, facet: usize) -> Result<usize, MeshError> {
        match self.next() {
            Some((l, t)) if t.eq_ignore_ascii_case(word.as_bytes()) => Ok(l),
            Some((l, t)) => Err(parse_err(
                l,
                format!(
                    "facet {facet}: expected '{word}', found {:?}",
                    String::from_utf8_lossy(t)
                ),
            )),
            None => Err(parse_err(
                self.line,
                format!("truncated: facet {facet} ends before '{word}'"),
            )),
        }
    }

    fn number(&mut self, facet: usize) -> Result<(usize, f64), MeshError> {
        match self.next() {
            Some((l, t)) => std::str::from_utf8(t)
                .ok()
                .and_then(|s| s.parse::<f64>().ok())
                .map(|x| (l, x))
                .ok_or_else(|| {
                    parse_err(
                        l,
                        format!(
                            "facet {facet}: expected a number, found {:?}",
                            String::from_utf8_lossy(t)
                        ),
                    )
                }),
            None => Err(parse_err(
                self.line,
                format!("truncated: facet {facet} ends inside a number list"),
            )),
        }
    }
}

fn parse_ascii(bytes: &[u8]) -> Result<Parsed, MeshError> {
    let mut t = Tokens {
        rest: bytes,
        line: 1,
    };
    let mut positions = Vec::new();
    let mut faces = Vec::new();
    let mut in_solid = false;
    loop {
        let facet = faces.len();
        let Some((line, word)) = t.next() else {
            if in_solid {
                return Err(parse_err(t.line, "truncated: missing 'endsolid'"));
            }
            break;
        };
        let w = word.to_ascii_lowercase();
        match (&w[..], in_solid) {
            (b"solid", false) => {
                in_solid = true;
                t.skip_line();
            }
            (b"endsolid", true) => {
                in_solid = false;
                t.skip_line();
            }
            (b"facet", true) => {
                t.expect("normal", facet)?;
                for _ in 0..3 {
                    t.number(facet)?;
                }
                t.expect("outer", facet)?;
                t.expect("loop", facet)?;
                for c in 0..3 {
                    t.expect("vertex", facet)?;
                    let (l, x) = t.number(facet)?;
                    let (_, y) = t.number(facet)?;
                    let (_, z) = t.number(facet)?;
                    let p = DVec3::new(x, y, z);
                    if !p.is_finite() {
                        return Err(parse_err(
                            l,
                            format!("facet {facet}, corner {c} has a non-finite coordinate"),
                        ));
                    }
                    positions.push(p);
                }
                t.expect("endloop", facet)?;
                t.expect("endfacet", facet)?;
                if positions.len() >= u32::MAX as usize - 3 {
                    return Err(MeshError::TooLarge {
                        vertices: positions.len(),
                        faces: faces.len(),
                    });
                }
                let v = 3 * facet as u32;
                faces.push([v, v + 1, v + 2]);
            }
            _ => {
                return Err(parse_err(
                    line,
                    format!(
                        "expected {}, found {:?}",
                        if in_solid {
                            "'facet' or 'endsolid'"
                        } else {
                            "'solid'"
                        },
                        String::from_utf8_lossy(word)
                    ),
                ));
            }
        }
    }
    let n = faces.len();
    Ok(Parsed {
        mesh: TriMesh::new(positions, faces)?,
        polygons: n,
        soup: false,
    })
}

/// Writes a mesh as binary STL (`f32` coordinates, facet normals from the corners). STL has no
/// shared vertices and no colours: reading it back welds the corners again (exact for
/// coordinates that are `f32` values); labels are not stored.
///
/// # Errors
/// I/O errors from `w`, or a mesh with more than `u32::MAX` faces.
pub fn write_stl(w: &mut dyn std::io::Write, mesh: &TriMesh) -> std::io::Result<()> {
    let mut header = [0u8; 80];
    let tag = b"binary STL written by meshseg";
    header[..tag.len()].copy_from_slice(tag);
    w.write_all(&header)?;
    let n = u32::try_from(mesh.num_faces())
        .map_err(|_| std::io::Error::other("too many faces for STL"))?;
    w.write_all(&n.to_le_bytes())?;
    let mut rec = [0u8; 50];
    for f in 0..mesh.num_faces() {
        let f = crate::FaceId::new(f);
        let nrm = mesh.face_normal(f);
        let corners = mesh.triangle(f);
        for (k, p) in std::iter::once(nrm).chain(corners).enumerate() {
            for (j, x) in p.to_array().into_iter().enumerate() {
                let o = 12 * k + 4 * j;
                rec[o..o + 4].copy_from_slice(&(x as f32).to_le_bytes());
            }
        }
        w.write_all(&rec)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const ASCII: &[u8] = b"solid two triangles\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n endfacet\n facet normal 0 0 1\n  outer loop\n   vertex 1 0 0\n   vertex 1 1 0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid two triangles\n";

    #[test]
    fn ascii_and_binary_agree() {
        let a = parse_stl(ASCII).unwrap();
        assert_eq!(a.num_faces(), 2);
        assert_eq!(a.num_vertices(), 6);
        let mut b = vec![0u8; 80];
        b[..5].copy_from_slice(b"solid"); // a binary file whose header starts with "solid"
        b.extend_from_slice(&2u32.to_le_bytes());
        for f in 0..2 {
            b.extend_from_slice(&[0u8; 12]);
            for p in a.triangle(crate::FaceId::new(f)) {
                for x in p.to_array() {
                    b.extend_from_slice(&(x as f32).to_le_bytes());
                }
            }
            b.extend_from_slice(&[0u8; 2]);
        }
        assert_eq!(parse_stl(&b).unwrap(), a);
    }

    #[test]
    fn errors() {
        let e = parse_stl(&ASCII[..100]).unwrap_err();
        assert!(matches!(e, MeshError::Parse { .. }), "{e}");
        let bad = String::from_utf8_lossy(ASCII).replace("vertex 1 1 0", "vertex 1 nan 0");
        let e = parse_stl(bad.as_bytes()).unwrap_err();
        assert!(
            matches!(e, MeshError::Parse { line: 12, .. }) && e.to_string().contains("facet 1"),
            "{e}"
        );
        let mut b = vec![0u8; 84];
        b[80] = 3;
        b.extend_from_slice(&[0u8; 60]);
        let e = parse_stl(&b).unwrap_err();
        assert!(
            matches!(e, MeshError::Binary { offset: 80, .. }) && e.to_string().contains("3 facets"),
            "{e}"
        );
        let e = parse_stl(b"hello").unwrap_err();
        assert!(matches!(e, MeshError::Binary { offset: 0, .. }), "{e}");
    }
}
