//! PLY (Stanford polygon format): ASCII, binary little endian and binary big endian.
//!
//! Hand-written: the candidate crates either are unmaintained (`ply-rs` 0.1, 2018) or need a
//! newer compiler than the workspace's `rust-version` (`ply-rs-bw` 4 needs 1.87), and neither
//! reports where in the file an error is, which this reader must (the header line, the body
//! line for ASCII, the byte offset for binary). It reads the `vertex` element's `x`, `y`, `z`
//! (any numeric type) and the `face` element's `vertex_indices` (or `vertex_index`) list, keeps
//! the face order (polygons fan-triangulated), and skips every other element and property.
//!
//! In ASCII files each item is expected on its own line: unless strict, values left on an
//! item's line after the properties the header declares (colours some exporters append to
//! face lines without declaring them) are skipped with a [`WarningKind::PlyExtraValues`]
//! warning. Strict reading takes the values as a stream, as the format's grammar allows, so
//! such a file fails further on.

use std::io::{self, Write};

use glam::DVec3;

use crate::error::MeshError;
use crate::io::{Ctx, Parsed, SoupCheck, WarningKind, bin_err, fan, parse_err};
use crate::mesh::TriMesh;
use crate::palette::label_color;

/// Parses a PLY file's bytes.
///
/// # Errors
/// [`MeshError::Parse`] (header line, or body line for ASCII) or [`MeshError::Binary`] (byte
/// offset) for malformed or truncated content, non-finite coordinates, faces with fewer than 3
/// corners and out-of-range indices.
///
/// Lenient as [`crate::io::ReadOptions::DEFAULT`] (without its weld); use
/// [`crate::io::parse_mesh`] for the options and the warnings.
pub fn parse_ply(bytes: &[u8]) -> Result<TriMesh, MeshError> {
    parse_ply_counted(bytes, &mut Ctx::new(false)).map(|p| p.mesh)
}

#[derive(Copy, Clone, Debug, PartialEq, Eq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }

    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }

    fn is_float(self) -> bool {
        matches!(self, Scalar::F32 | Scalar::F64)
    }
}

#[derive(Clone, Debug)]
enum Prop {
    Scalar(Scalar),
    List(Scalar, Scalar),
}

#[derive(Clone, Debug)]
struct Element {
    name: String,
    count: usize,
    props: Vec<(String, Prop)>,
}

#[derive(Copy, Clone, PartialEq, Eq, Debug)]
enum Encoding {
    Ascii,
    Le,
    Be,
}

/// Where a body value came from, for error messages.
enum Body<'a> {
    Ascii {
        rest: &'a [u8],
        line: usize,
    },
    Bin {
        data: &'a [u8],
        pos: usize,
        be: bool,
    },
}

impl Body<'_> {
    fn here(&self, message: String) -> MeshError {
        match self {
            Body::Ascii { line, .. } => parse_err(*line, message),
            Body::Bin { pos, .. } => bin_err(*pos, message),
        }
    }

    /// ASCII only: skips what is left on the current line; returns how many values were there
    /// and the line (`None` when the line held nothing more, and for binary bodies).
    fn skip_rest_of_line(&mut self) -> Option<(usize, usize)> {
        let Body::Ascii { rest, line } = self else {
            return None;
        };
        let end = rest.iter().position(|&b| b == b'\n').unwrap_or(rest.len());
        let extra = rest[..end]
            .split(|b| b.is_ascii_whitespace())
            .filter(|t| !t.is_empty())
            .count();
        if extra == 0 {
            return None;
        }
        *rest = &rest[end..];
        Some((extra, *line))
    }

    fn remaining(&self) -> usize {
        match self {
            Body::Ascii { rest, .. } => rest.len(),
            Body::Bin { data, pos, .. } => data.len() - pos,
        }
    }

    /// Reads one value as `f64` (exact for every integer type).
    fn read(&mut self, s: Scalar, what: &dyn Fn() -> String) -> Result<f64, MeshError> {
        match self {
            Body::Ascii { rest, line } => {
                // Skip whitespace, counting lines.
                let mut i = 0;
                while i < rest.len() && rest[i].is_ascii_whitespace() {
                    if rest[i] == b'\n' {
                        *line += 1;
                    }
                    i += 1;
                }
                *rest = &rest[i..];
                let end = rest
                    .iter()
                    .position(|b| b.is_ascii_whitespace())
                    .unwrap_or(rest.len());
                if end == 0 {
                    return Err(parse_err(
                        *line,
                        format!("truncated: expected {} (end of file)", what()),
                    ));
                }
                let tok = &rest[..end];
                *rest = &rest[end..];
                let text = std::str::from_utf8(tok).ok();
                let v = if s.is_float() {
                    text.and_then(|t| t.parse::<f64>().ok())
                } else {
                    text.and_then(|t| t.parse::<i64>().ok()).map(|x| x as f64)
                };
                v.ok_or_else(|| {
                    parse_err(
                        *line,
                        format!(
                            "expected {} ({s:?}), found {:?}",
                            what(),
                            String::from_utf8_lossy(tok)
                        ),
                    )
                })
            }
            Body::Bin { data, pos, be } => {
                let n = s.size();
                let Some(b) = data.get(*pos..*pos + n) else {
                    return Err(bin_err(
                        *pos,
                        format!(
                            "truncated: expected {} ({n} bytes), the file has {} left",
                            what(),
                            data.len() - *pos
                        ),
                    ));
                };
                let mut a = [0u8; 8];
                a[..n].copy_from_slice(b);
                if *be {
                    a[..n].reverse();
                }
                *pos += n;
                Ok(match s {
                    Scalar::I8 => f64::from(a[0] as i8),
                    Scalar::U8 => f64::from(a[0]),
                    Scalar::I16 => f64::from(i16::from_le_bytes([a[0], a[1]])),
                    Scalar::U16 => f64::from(u16::from_le_bytes([a[0], a[1]])),
                    Scalar::I32 => f64::from(i32::from_le_bytes([a[0], a[1], a[2], a[3]])),
                    Scalar::U32 => f64::from(u32::from_le_bytes([a[0], a[1], a[2], a[3]])),
                    Scalar::F32 => f64::from(f32::from_le_bytes([a[0], a[1], a[2], a[3]])),
                    Scalar::F64 => f64::from_le_bytes(a),
                })
            }
        }
    }
}

struct Header {
    encoding: Encoding,
    elements: Vec<Element>,
    body_start: usize,
    body_line: usize,
}

fn parse_header(bytes: &[u8]) -> Result<Header, MeshError> {
    let mut pos = 0;
    let mut line = 0;
    let next_line = |pos: &mut usize, line: &mut usize| -> Option<(usize, String)> {
        if *pos >= bytes.len() {
            return None;
        }
        let end = bytes[*pos..]
            .iter()
            .position(|&b| b == b'\n')
            .map(|i| *pos + i)
            .unwrap_or(bytes.len());
        let l = String::from_utf8_lossy(&bytes[*pos..end])
            .trim_end_matches('\r')
            .to_string();
        *pos = (end + 1).min(bytes.len());
        *line += 1;
        Some((*line, l))
    };
    match next_line(&mut pos, &mut line) {
        Some((_, l)) if l.trim() == "ply" => {}
        _ => return Err(parse_err(1, "expected the PLY magic line 'ply'")),
    }
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    loop {
        let Some((ln, l)) = next_line(&mut pos, &mut line) else {
            return Err(parse_err(
                line + 1,
                "truncated header: missing 'end_header'",
            ));
        };
        let words: Vec<&str> = l.split_whitespace().collect();
        match words.first().copied() {
            None | Some("comment") | Some("obj_info") => {}
            Some("format") => {
                encoding = Some(match (words.get(1).copied(), words.get(2).copied()) {
                    (Some("ascii"), Some("1.0")) => Encoding::Ascii,
                    (Some("binary_little_endian"), Some("1.0")) => Encoding::Le,
                    (Some("binary_big_endian"), Some("1.0")) => Encoding::Be,
                    _ => {
                        return Err(parse_err(
                            ln,
                            format!(
                                "unknown PLY format line {l:?}; expected 'format ascii|binary_little_endian|binary_big_endian 1.0'"
                            ),
                        ));
                    }
                });
            }
            Some("element") => {
                let (Some(name), Some(count)) = (words.get(1), words.get(2)) else {
                    return Err(parse_err(ln, "expected 'element NAME COUNT'"));
                };
                let count: usize = count
                    .parse()
                    .map_err(|_| parse_err(ln, format!("bad element count {count:?}")))?;
                elements.push(Element {
                    name: name.to_string(),
                    count,
                    props: Vec::new(),
                });
            }
            Some("property") => {
                let Some(el) = elements.last_mut() else {
                    return Err(parse_err(ln, "'property' before any 'element'"));
                };
                let prop = match words.get(1).copied() {
                    Some("list") => {
                        let (Some(c), Some(i), Some(name)) =
                            (words.get(2), words.get(3), words.get(4))
                        else {
                            return Err(parse_err(
                                ln,
                                "expected 'property list COUNT_TYPE ITEM_TYPE NAME'",
                            ));
                        };
                        let c = Scalar::parse(c)
                            .filter(|c| !c.is_float())
                            .ok_or_else(|| parse_err(ln, format!("bad list count type {c:?}")))?;
                        let i = Scalar::parse(i)
                            .ok_or_else(|| parse_err(ln, format!("bad list item type {i:?}")))?;
                        (name.to_string(), Prop::List(c, i))
                    }
                    Some(t) => {
                        let s = Scalar::parse(t)
                            .ok_or_else(|| parse_err(ln, format!("bad property type {t:?}")))?;
                        let Some(name) = words.get(2) else {
                            return Err(parse_err(ln, "expected 'property TYPE NAME'"));
                        };
                        (name.to_string(), Prop::Scalar(s))
                    }
                    None => return Err(parse_err(ln, "expected 'property TYPE NAME'")),
                };
                el.props.push(prop);
            }
            Some("end_header") => break,
            Some(w) => {
                return Err(parse_err(ln, format!("unknown header keyword {w:?}")));
            }
        }
    }
    let encoding = encoding.ok_or_else(|| parse_err(line, "header has no 'format' line"))?;
    Ok(Header {
        encoding,
        elements,
        body_start: pos,
        body_line: line + 1,
    })
}

pub(crate) fn parse_ply_counted(bytes: &[u8], ctx: &mut Ctx) -> Result<Parsed, MeshError> {
    let h = parse_header(bytes)?;
    let mut body = match h.encoding {
        Encoding::Ascii => Body::Ascii {
            rest: &bytes[h.body_start..],
            line: h.body_line,
        },
        e => Body::Bin {
            data: bytes,
            pos: h.body_start,
            be: e == Encoding::Be,
        },
    };
    let vertex_el = h.elements.iter().position(|e| e.name == "vertex");
    let face_el = h.elements.iter().position(|e| e.name == "face");
    let nv = vertex_el.map_or(0, |i| h.elements[i].count);
    let xyz: [Option<usize>; 3] = match vertex_el {
        Some(i) => ["x", "y", "z"].map(|n| {
            h.elements[i]
                .props
                .iter()
                .position(|(pn, p)| pn == n && matches!(p, Prop::Scalar(_)))
        }),
        None => [None; 3],
    };
    if vertex_el.is_some() && xyz.iter().any(Option::is_none) {
        return Err(parse_err(
            1,
            "the vertex element lacks one of the scalar properties x, y, z",
        ));
    }
    let index_prop = face_el.and_then(|i| {
        h.elements[i].props.iter().position(|(pn, p)| {
            (pn == "vertex_indices" || pn == "vertex_index") && matches!(p, Prop::List(..))
        })
    });
    if face_el.is_some() && index_prop.is_none() {
        return Err(parse_err(
            1,
            "the face element has no 'vertex_indices' list property",
        ));
    }

    let mut positions: Vec<DVec3> = Vec::new();
    let mut faces: Vec<[u32; 3]> = Vec::new();
    let mut polygons = 0;
    let mut corners: Vec<u32> = Vec::new();
    let mut soup = SoupCheck::new(nv);
    for (ei, el) in h.elements.iter().enumerate() {
        // Each item takes at least one byte per property in binary, two in ASCII ("0 "): an
        // element count the rest of the file cannot hold is an error before allocating.
        let min_item: usize = el
            .props
            .iter()
            .map(|(_, p)| match (p, h.encoding) {
                (_, Encoding::Ascii) => 2,
                (Prop::Scalar(s), _) => s.size(),
                (Prop::List(c, _), _) => c.size(),
            })
            .sum();
        if el.count > 0 && el.count.saturating_mul(min_item.max(1)) > body.remaining() + 1 {
            return Err(body.here(format!(
                "element '{}' claims {} items, more than the rest of the file can hold",
                el.name, el.count
            )));
        }
        let is_vertex = Some(ei) == vertex_el;
        let is_face = Some(ei) == face_el;
        if is_vertex {
            positions.reserve(el.count);
        }
        if is_face {
            faces.reserve(el.count);
        }
        for item in 0..el.count {
            let mut p = [0.0f64; 3];
            for (pi, (pname, prop)) in el.props.iter().enumerate() {
                match *prop {
                    Prop::Scalar(s) => {
                        let v = body.read(s, &|| format!("{} {item} property {pname}", el.name))?;
                        if is_vertex {
                            for k in 0..3 {
                                if xyz[k] == Some(pi) {
                                    p[k] = v;
                                }
                            }
                        }
                    }
                    Prop::List(cs, is) => {
                        let n = body.read(cs, &|| {
                            format!("the length of {} {item}'s {pname} list", el.name)
                        })?;
                        if n < 0.0 {
                            return Err(
                                body.here(format!("{} {item}: negative list length {n}", el.name))
                            );
                        }
                        let n = n as usize;
                        if let Body::Bin { .. } = body
                            && n.saturating_mul(is.size()) > body.remaining()
                        {
                            return Err(body.here(format!(
                                "truncated: {} {item}'s {pname} list has {n} entries, more than the file holds",
                                el.name
                            )));
                        }
                        let wanted = is_face && Some(pi) == index_prop;
                        if wanted {
                            if n < 3 {
                                return Err(body.here(format!(
                                    "face {item} has {n} corners; a face needs at least 3"
                                )));
                            }
                            corners.clear();
                        }
                        for k in 0..n {
                            let v = body.read(is, &|| {
                                format!("entry {k} of {} {item}'s {pname} list", el.name)
                            })?;
                            if wanted {
                                if !(v >= 0.0 && v < nv as f64 && v.fract() == 0.0) {
                                    return Err(body.here(format!(
                                        "face {item}: vertex index {v} is out of range (the mesh has {nv} vertices)"
                                    )));
                                }
                                corners.push(v as u32);
                            }
                        }
                        if wanted {
                            soup.polygon(polygons, &corners);
                            fan(&corners, &mut faces);
                            polygons += 1;
                        }
                    }
                }
            }
            if !ctx.strict
                && let Some((extra, line)) = body.skip_rest_of_line()
            {
                let declared = el.props.len();
                ctx.note_n(
                    WarningKind::PlyExtraValues,
                    1,
                    Some(line),
                    is_face.then_some(item),
                    || {
                        format!(
                            "{} {item} has {extra} more values than the {declared} properties the header declares; skipped",
                            el.name
                        )
                    },
                );
            }
            if is_vertex {
                let p = DVec3::from_array(p);
                if !p.is_finite() {
                    return Err(body.here(format!("vertex {item} has a non-finite coordinate")));
                }
                positions.push(p);
            }
        }
    }
    Ok(Parsed {
        mesh: TriMesh::new(positions, faces)?,
        polygons,
        soup: soup.is_soup(polygons),
    })
}

/// Writes a mesh as binary little-endian PLY with `double` coordinates (exact round trip) and,
/// with labels, per-face `uchar` `red green blue` from [`crate::palette::label_color`].
///
/// # Errors
/// I/O errors from `w`. `labels` must have one entry per face (checked by the caller).
pub fn write_ply(w: &mut dyn Write, mesh: &TriMesh, labels: Option<&[u32]>) -> io::Result<()> {
    writeln!(w, "ply")?;
    writeln!(w, "format binary_little_endian 1.0")?;
    writeln!(w, "comment written by meshseg")?;
    writeln!(w, "element vertex {}", mesh.num_vertices())?;
    for c in ["x", "y", "z"] {
        writeln!(w, "property double {c}")?;
    }
    writeln!(w, "element face {}", mesh.num_faces())?;
    writeln!(w, "property list uchar int vertex_indices")?;
    if labels.is_some() {
        for c in ["red", "green", "blue"] {
            writeln!(w, "property uchar {c}")?;
        }
    }
    writeln!(w, "end_header")?;
    let mut buf = Vec::with_capacity(24 * mesh.num_vertices().min(1 << 16));
    for p in mesh.positions() {
        for x in p.to_array() {
            buf.extend_from_slice(&x.to_le_bytes());
        }
        if buf.len() >= 1 << 20 {
            w.write_all(&buf)?;
            buf.clear();
        }
    }
    for (i, f) in mesh.faces().iter().enumerate() {
        buf.push(3);
        for &v in f {
            buf.extend_from_slice(&(v as i32).to_le_bytes());
        }
        if let Some(l) = labels {
            buf.extend_from_slice(&label_color(l.get(i).copied().unwrap_or(0)));
        }
        if buf.len() >= 1 << 20 {
            w.write_all(&buf)?;
            buf.clear();
        }
    }
    w.write_all(&buf)
}

#[cfg(test)]
mod tests {
    use super::*;

    const ASCII: &[u8] = b"ply\nformat ascii 1.0\ncomment hi\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nelement face 2\nproperty list uchar int vertex_indices\nproperty int flags\nelement edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n0 0 0 1\n1 0 0 2\n1 1 0 3\n0 1 0 4\n4 0 1 2 3 7\n3 0 2 1 8\n0 1\n";

    #[test]
    fn ascii_polygons_and_extra_elements() {
        let m = parse_ply(ASCII).unwrap();
        assert_eq!(m.num_vertices(), 4);
        assert_eq!(m.faces(), &[[0, 1, 2], [0, 2, 3], [0, 2, 1]]);
    }

    fn to_binary(be: bool) -> Vec<u8> {
        let mut b = format!(
            "ply\nformat {} 1.0\nelement vertex 3\nproperty float x\nproperty double y\nproperty short z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n",
            if be { "binary_big_endian" } else { "binary_little_endian" }
        )
        .into_bytes();
        let put = |b: &mut Vec<u8>, le: &[u8]| {
            let mut v = le.to_vec();
            if be {
                v.reverse();
            }
            b.extend_from_slice(&v);
        };
        for (x, y, z) in [(0.5f32, 0.0f64, 0i16), (1.0, 2.0, -3), (0.0, 1.0, 7)] {
            put(&mut b, &x.to_le_bytes());
            put(&mut b, &y.to_le_bytes());
            put(&mut b, &z.to_le_bytes());
        }
        b.push(3);
        for i in [0u32, 1, 2] {
            put(&mut b, &i.to_le_bytes());
        }
        b
    }

    #[test]
    fn binary_both_endians() {
        for be in [false, true] {
            let m = parse_ply(&to_binary(be)).unwrap();
            assert_eq!(m.positions()[1], DVec3::new(1.0, 2.0, -3.0), "be={be}");
            assert_eq!(m.positions()[0], DVec3::new(0.5, 0.0, 0.0));
            assert_eq!(m.faces(), &[[0, 1, 2]]);
        }
    }

    #[test]
    fn errors_name_the_place() {
        let b = to_binary(false);
        let e = parse_ply(&b[..b.len() - 2]).unwrap_err();
        assert!(matches!(e, MeshError::Binary { .. }) && e.to_string().contains("truncated"));
        let s = String::from_utf8_lossy(ASCII).replace("3 0 2 1 8", "3 0 2 9 8");
        let e = parse_ply(s.as_bytes()).unwrap_err();
        assert!(
            matches!(e, MeshError::Parse { line: 21, .. }) && e.to_string().contains("face 1"),
            "{e}"
        );
        let s = String::from_utf8_lossy(ASCII).replace("1 1 0 3", "1 nan 0 3");
        let e = parse_ply(s.as_bytes()).unwrap_err();
        assert!(e.to_string().contains("vertex 2 has a non-finite"), "{e}");
        let s = String::from_utf8_lossy(ASCII).replace("3 0 2 1 8", "2 0 2 8");
        let e = parse_ply(s.as_bytes()).unwrap_err();
        assert!(e.to_string().contains("face 1 has 2 corners"), "{e}");
        let e = parse_ply(b"ply\nformat ascii 1.0\nelement vertex 3\n").unwrap_err();
        assert!(e.to_string().contains("end_header"), "{e}");
        let e = parse_ply(b"ply\nformat ascii 1.0\nelement vertex 99999999\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n").unwrap_err();
        assert!(e.to_string().contains("claims"), "{e}");
    }

    #[test]
    fn write_read_round_trip_with_colours() {
        let m = parse_ply(ASCII).unwrap();
        let mut out = Vec::new();
        write_ply(&mut out, &m, Some(&[0, 1, 2])).unwrap();
        assert_eq!(parse_ply(&out).unwrap(), m);
    }
}
