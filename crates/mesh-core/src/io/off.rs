//! The Object File Format (OFF), ASCII.
//!
//! Accepted: an optional `OFF`/`COFF`/`NOFF`/`CNOFF` header line (counts may follow on the same
//! line), `#` comments anywhere, blank lines, vertex lines with extra columns (colours, normals)
//! ignored, polygon faces fan-triangulated (`n i0 i1 ... in-1` becomes the triangles
//! `(i0, ik, ik+1)`), and trailing colour columns on face lines ignored. Unless strict, a
//! header keyword run into the vertex count (`OFF8 6 12`, as some exporters write it) is read
//! as `OFF 8 6 12` with a [`WarningKind::OffHeaderJoined`] warning.

use std::io::{self, Write};

use glam::DVec3;

use crate::error::MeshError;
use crate::io::{Ctx, Parsed, SoupCheck, WarningKind, fan};
use crate::mesh::TriMesh;
use crate::palette::label_color;

fn parse_err(line: usize, message: impl Into<String>) -> MeshError {
    MeshError::Parse {
        line,
        message: message.into(),
    }
}

/// Number parsing with a fast path for the plain decimal tokens benchmark files are made of;
/// anything else goes to `str::parse`, so the accepted syntax and the values are exactly
/// `str::parse`'s.
pub(crate) trait FastParse: std::str::FromStr {
    fn fast(tok: &[u8]) -> Option<Self>;

    #[inline]
    fn parse_token(tok: &[u8]) -> Option<Self> {
        Self::fast(tok).or_else(|| std::str::from_utf8(tok).ok()?.parse().ok())
    }
}

/// Digits-only unsigned integer (no sign, at most 19 digits so it cannot overflow `u64`).
#[inline]
fn fast_u64(tok: &[u8]) -> Option<u64> {
    if tok.is_empty() || tok.len() > 19 {
        return None;
    }
    let mut v = 0u64;
    for &b in tok {
        let d = b.wrapping_sub(b'0');
        if d > 9 {
            return None;
        }
        v = v * 10 + u64::from(d);
    }
    Some(v)
}

impl FastParse for u64 {
    #[inline]
    fn fast(tok: &[u8]) -> Option<Self> {
        fast_u64(tok)
    }
}

impl FastParse for usize {
    #[inline]
    fn fast(tok: &[u8]) -> Option<Self> {
        fast_u64(tok).and_then(|v| usize::try_from(v).ok())
    }
}

/// Exact powers of ten (all representable in `f64`).
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

impl FastParse for f64 {
    /// Clinger's fast path: `[-+]digits[.digits][(e|E)[-+]digits]` with at most 19
    /// significant digits whose value `m` is below 2^53 and a decimal exponent `|e| <= 22`.
    /// Then `m` and `10^|e|` are exact and one IEEE multiplication or division rounds
    /// correctly, so the result is bit-identical to `str::parse`.
    #[inline]
    fn fast(tok: &[u8]) -> Option<Self> {
        let mut i = 0;
        let neg = match tok.first()? {
            b'-' => {
                i = 1;
                true
            }
            b'+' => {
                i = 1;
                false
            }
            _ => false,
        };
        let mut m = 0u64;
        let mut digits = 0u32;
        let mut exp = 0i32;
        let mut any = false;
        while let Some(&b) = tok.get(i) {
            let d = b.wrapping_sub(b'0');
            if d > 9 {
                break;
            }
            m = m.wrapping_mul(10).wrapping_add(u64::from(d));
            digits += u32::from(m != 0);
            any = true;
            i += 1;
        }
        if tok.get(i) == Some(&b'.') {
            i += 1;
            while let Some(&b) = tok.get(i) {
                let d = b.wrapping_sub(b'0');
                if d > 9 {
                    break;
                }
                m = m.wrapping_mul(10).wrapping_add(u64::from(d));
                digits += u32::from(m != 0);
                exp -= 1;
                any = true;
                i += 1;
            }
        }
        if !any || digits > 19 {
            return None;
        }
        if let Some(b'e' | b'E') = tok.get(i) {
            i += 1;
            let eneg = match tok.get(i) {
                Some(b'-') => {
                    i += 1;
                    true
                }
                Some(b'+') => {
                    i += 1;
                    false
                }
                _ => false,
            };
            let start = i;
            let mut e = 0i32;
            while let Some(&b) = tok.get(i) {
                let d = b.wrapping_sub(b'0');
                if d > 9 || e > 10_000 {
                    break;
                }
                e = e * 10 + i32::from(d);
                i += 1;
            }
            if i == start {
                return None;
            }
            exp += if eneg { -e } else { e };
        }
        if i != tok.len() || m >= 1 << 53 || !(-22..=22).contains(&exp) {
            return None;
        }
        let v = m as f64;
        let v = if exp < 0 {
            v / POW10[(-exp) as usize]
        } else {
            v * POW10[exp as usize]
        };
        Some(if neg { -v } else { v })
    }
}

fn num<T: FastParse>(tok: Option<&[u8]>, line: usize, what: &str) -> Result<T, MeshError> {
    let tok = tok.ok_or_else(|| parse_err(line, format!("missing {what}")))?;
    T::parse_token(tok).ok_or_else(|| {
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
///
/// Lenient as [`crate::io::ReadOptions::DEFAULT`] (without its weld); use
/// [`crate::io::parse_mesh`] for the options and the warnings.
pub fn parse_off(bytes: &[u8]) -> Result<TriMesh, MeshError> {
    parse_off_counted(bytes, &mut Ctx::new(false)).map(|p| p.mesh)
}

/// Header keywords, longest first (so that `COFF8` is `COFF` + `8`).
const HEADERS: [&[u8]; 5] = [b"CNOFF", b"NCOFF", b"COFF", b"NOFF", b"OFF"];

/// The vertex count run into a header keyword (`OFF8` gives `8`), if `tok` is one.
fn joined_count(tok: &[u8]) -> Option<&[u8]> {
    HEADERS.iter().find_map(|h| {
        tok.strip_prefix(*h)
            .filter(|rest| !rest.is_empty() && rest.iter().all(u8::is_ascii_digit))
    })
}

pub(crate) fn parse_off_counted(bytes: &[u8], ctx: &mut Ctx) -> Result<Parsed, MeshError> {
    let mut c = Cursor {
        b: bytes,
        i: 0,
        line: 1,
    };
    if !c.next_line() {
        return Err(parse_err(1, "empty file: expected an OFF header"));
    }
    let first = c.peek_token().unwrap_or(&[]);
    let header = matches!(first, b"OFF" | b"COFF" | b"NOFF" | b"CNOFF" | b"NCOFF");
    let joined = if header || ctx.strict {
        None
    } else {
        joined_count(first)
    };
    let nv_token = if let Some(count) = joined {
        let ln = c.line;
        c.token();
        ctx.note(WarningKind::OffHeaderJoined, Some(ln), None, || {
            format!(
                "the header {:?} runs into the vertex count; read as {:?} and {:?}",
                String::from_utf8_lossy(first),
                String::from_utf8_lossy(&first[..first.len() - count.len()]),
                String::from_utf8_lossy(count)
            )
        });
        Some(count)
    } else if header {
        c.token();
        if c.peek_token().is_none() {
            let ln = c.line;
            c.end_line();
            if !c.next_line() {
                return Err(parse_err(
                    ln + 1,
                    "truncated: expected vertex and face counts",
                ));
            }
        }
        None
    } else if first.first().is_some_and(|b| b.is_ascii_alphabetic()) {
        return Err(parse_err(
            c.line,
            format!(
                "expected an OFF header, found {:?}",
                String::from_utf8_lossy(first)
            ),
        ));
    } else {
        None
    };
    let ln = c.line;
    let nv: usize = num(nv_token.or_else(|| c.token()), ln, "the vertex count")?;
    let nf: usize = num(c.token(), ln, "the face count")?;
    c.end_line();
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
        if !c.next_line() {
            return Err(parse_err(
                c.line,
                format!("truncated: expected {nv} vertices, found {i}"),
            ));
        }
        let ln = c.line;
        let x: f64 = num(c.token(), ln, "x coordinate")?;
        let y: f64 = num(c.token(), ln, "y coordinate")?;
        let z: f64 = num(c.token(), ln, "z coordinate")?;
        c.end_line();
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
    let mut soup = SoupCheck::new(nv);
    for i in 0..nf {
        if !c.next_line() {
            return Err(parse_err(
                c.line,
                format!("truncated: expected {nf} faces, found {i}"),
            ));
        }
        let ln = c.line;
        let n: usize = num(c.token(), ln, "the face's corner count")?;
        if n < 3 {
            return Err(parse_err(
                ln,
                format!("face {i} has {n} corners; a face needs at least 3"),
            ));
        }
        corners.clear();
        for _ in 0..n {
            let v: u64 = num(c.token(), ln, "a vertex index")?;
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
        c.end_line();
        soup.polygon(i, &corners);
        fan(&corners, &mut faces);
    }
    Ok(Parsed {
        mesh: TriMesh::new(positions, faces)?,
        polygons: nf,
        soup: soup.is_soup(nf),
    })
}

/// A single-pass byte cursor over lines and tokens: `#` starts a comment that runs to the end
/// of the line, blank lines are skipped, `line` is the 1-based line the cursor is on.
struct Cursor<'a> {
    b: &'a [u8],
    i: usize,
    line: usize,
}

impl<'a> Cursor<'a> {
    #[inline]
    fn skip_blanks(&mut self) {
        while let Some(&x) = self.b.get(self.i) {
            if x == b' ' || x == b'\t' || x == b'\r' || x == 0x0b || x == 0x0c {
                self.i += 1;
            } else {
                break;
            }
        }
    }

    /// Moves to the first token of the next line that has one; `false` at the end of the file.
    #[inline]
    fn next_line(&mut self) -> bool {
        loop {
            self.skip_blanks();
            match self.b.get(self.i) {
                None => return false,
                Some(b'\n') => {
                    self.i += 1;
                    self.line += 1;
                }
                Some(b'#') => self.end_line(),
                Some(_) => return true,
            }
        }
    }

    /// The next token on the current line (`None` at its end or at a comment).
    #[inline]
    fn token(&mut self) -> Option<&'a [u8]> {
        self.skip_blanks();
        let start = self.i;
        while let Some(&x) = self.b.get(self.i) {
            if x.is_ascii_whitespace() || x == b'#' {
                break;
            }
            self.i += 1;
        }
        (self.i > start).then(|| &self.b[start..self.i])
    }

    fn peek_token(&mut self) -> Option<&'a [u8]> {
        let (i, line) = (self.i, self.line);
        let t = self.token();
        (self.i, self.line) = (i, line);
        t
    }

    /// Skips the rest of the current line (extra columns, comments) up to its newline.
    #[inline]
    fn end_line(&mut self) {
        match self.b[self.i..].iter().position(|&x| x == b'\n') {
            Some(k) => self.i += k,
            None => self.i = self.b.len(),
        }
    }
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
    fn fast_float_matches_std() {
        for t in [
            "0",
            "-0",
            "1",
            "0.144529",
            "-0.014328",
            "1e-7",
            "3.5E+2",
            "+2.5",
            "123456789012345678",
            "1234567890123456789",
            "12345678901234567890",
            "9007199254740993",
            "0.1",
            "1e22",
            "1e23",
            "4.9e-324",
            "1.7976931348623157e308",
            ".5",
            "5.",
            "-.5e-3",
            "00000.000001",
        ] {
            let want: f64 = t.parse().unwrap();
            let got = <f64 as FastParse>::parse_token(t.as_bytes()).unwrap();
            assert_eq!(got.to_bits(), want.to_bits(), "{t}");
        }
        for t in ["", "-", ".", "e5", "1e", "1.2.3", "1e+", "--1", "nan"] {
            let want = t.parse::<f64>().ok();
            let got = <f64 as FastParse>::parse_token(t.as_bytes());
            assert_eq!(got.map(f64::to_bits), want.map(f64::to_bits), "{t:?}");
        }
        assert_eq!(<usize as FastParse>::parse_token(b"+7"), Some(7));
        assert_eq!(
            <u64 as FastParse>::parse_token(b"18446744073709551615"),
            Some(u64::MAX)
        );
        assert_eq!(
            <u64 as FastParse>::parse_token(b"18446744073709551616"),
            None
        );
    }

    proptest::proptest! {
        #[test]
        fn fast_float_matches_std_on_random_values(bits in proptest::prelude::any::<u64>(), prec in 0usize..20) {
            let x = f64::from_bits(bits);
            if x.is_finite() {
                for t in [format!("{x}"), format!("{x:.prec$}"), format!("{x:e}"), format!("{x:.prec$e}")] {
                    let want: f64 = t.parse().unwrap();
                    let got = <f64 as FastParse>::parse_token(t.as_bytes()).unwrap();
                    proptest::prop_assert_eq!(got.to_bits(), want.to_bits(), "{}", t);
                }
            }
        }
    }

    #[test]
    fn round_trip() {
        let m = parse_off(b"OFF\n3 1 0\n0.1 0.2 0.3\n1e-7 0 0\n0 1 0\n3 0 1 2\n").unwrap();
        let mut out = Vec::new();
        write_off(&mut out, &m).unwrap();
        assert_eq!(parse_off(&out).unwrap(), m);
    }
}
