//! Wavefront OBJ, loaded with `tobj` after a line scan of our own.
//!
//! tobj does the loading (objects, groups and material runs become separate models, which are
//! concatenated here in file order, so the face order of the file is kept; polygons are
//! fan-triangulated). Its errors carry no line number and it quietly turns two-corner faces
//! into lines, so a cheap scan runs first: it checks every `v`, `vt`, `vn` and `f` line
//! and reports the first problem with its 1-based line (non-numeric or non-finite coordinates,
//! faces with fewer than three corners, index 0, indices out of range). It also strips `#`
//! comments at the ends of lines, which tobj would misread as data.
//!
//! Unless strict, the scan also accepts what trimesh accepts, with one warning per kind
//! ([`WarningKind`]): a line ending in a backslash continues on the next (the OBJ format allows
//! it); a face's texture-coordinate or normal indices that the file does not have (out of range,
//! 0, or before the first) are dropped from that face, since only positions are read; a face
//! with fewer than three corners is skipped. Strict reading refuses all three with the errors
//! below.
//!
//! Materials are never read (only positions are): tobj is handed an empty library for every
//! `mtllib`, so a library that is missing or broken cannot stop the geometry from loading.
//! Unless strict, an `usemtl` naming no material (which tobj refuses as a "material parse
//! error") and, when the file is read from a folder, an `mtllib` naming a file that is not
//! there are dropped with one [`WarningKind::ObjMaterialSkipped`] warning; strict reading
//! refuses them, naming the line.
//!
//! tobj numbers each model's vertices by first use, so the mesh's vertex order is first-use
//! order, unused vertices are dropped, and vertices shared by two objects are duplicated until
//! the (default) weld merges them again. Faces and their corners keep the file's order.

use std::io::{self, Write};
use std::path::Path;

use glam::DVec3;

use crate::error::MeshError;
use crate::io::{Ctx, Parsed, WarningKind, parse_err};
use crate::mesh::TriMesh;

/// Parses an OBJ file's bytes (no materials are loaded; `mtllib` lines are ignored).
///
/// # Errors
/// [`MeshError::Parse`] naming the line for malformed content; [`MeshError::Obj`] when tobj
/// rejects a file the scan accepted.
///
/// Lenient as [`crate::io::ReadOptions::DEFAULT`] (without its weld); use
/// [`crate::io::parse_mesh`] for the options and the warnings.
pub fn parse_obj(bytes: &[u8]) -> Result<TriMesh, MeshError> {
    parse_obj_counted(bytes, &mut Ctx::new(false), None).map(|p| p.mesh)
}

struct Counts {
    v: usize,
    vt: usize,
    vn: usize,
}

fn numbers(words: &mut std::str::SplitWhitespace<'_>, n: usize) -> Option<Vec<f64>> {
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        out.push(words.next()?.parse::<f64>().ok()?);
    }
    Some(out)
}

/// Checks one corner's `v[/vt[/vn]]` reference; returns the position index (0-based). With
/// `lenient`, a texture-coordinate or normal index that names nothing in the file is not an
/// error: its message is pushed onto `ignored` instead.
fn corner(
    tok: &str,
    line: usize,
    face: usize,
    so_far: &Counts,
    total: &Counts,
    lenient: bool,
    ignored: &mut Vec<String>,
) -> Result<usize, MeshError> {
    let mut parts = tok.split('/');
    let mut pos = 0;
    for (k, (part, name, now, all)) in [
        ("vertex", so_far.v, total.v),
        ("texture coordinate", so_far.vt, total.vt),
        ("normal", so_far.vn, total.vn),
    ]
    .into_iter()
    .map(|(n, a, b)| (parts.next(), n, a, b))
    .enumerate()
    {
        let Some(part) = part else { break };
        if part.is_empty() && k > 0 {
            continue;
        }
        let x: i64 = part.parse().map_err(|_| {
            parse_err(
                line,
                format!("face {face}: expected a {name} index, found {tok:?}"),
            )
        })?;
        if lenient && k > 0 {
            let missing = if x > 0 {
                x as u64 > all as u64
            } else {
                x == 0 || x.unsigned_abs() > now as u64
            };
            if missing {
                ignored.push(format!(
                    "face {face}: {name} index {x} names no {name} (the file has {all}); ignored"
                ));
                continue;
            }
        }
        let idx = if x > 0 {
            x as u64 - 1
        } else if x < 0 {
            // Relative to the elements defined so far.
            let back = x.unsigned_abs();
            if back > now as u64 {
                return Err(parse_err(
                    line,
                    format!(
                        "face {face}: relative {name} index {x} reaches before the first {name} ({now} defined so far)"
                    ),
                ));
            }
            now as u64 - back
        } else {
            return Err(parse_err(
                line,
                format!("face {face}: {name} index 0 (OBJ indices start at 1)"),
            ));
        };
        if idx >= all as u64 {
            return Err(parse_err(
                line,
                format!(
                    "face {face}: {name} index {x} is out of range (the file has {all} {name}s)"
                ),
            ));
        }
        if k == 0 {
            pos = idx as usize;
        }
    }
    if parts.next().is_some() {
        return Err(parse_err(
            line,
            format!("face {face}: corner {tok:?} has more than three '/' parts"),
        ));
    }
    Ok(pos)
}

/// The line scan: checks the file and returns tobj-friendly text (comments and skipped
/// material lines removed, lines kept) and the number of polygons. `base` is the file's folder, where
/// `mtllib` files are looked for (not when reading from memory).
fn scan(bytes: &[u8], ctx: &mut Ctx, base: Option<&Path>) -> Result<(String, usize), MeshError> {
    let text = match std::str::from_utf8(bytes) {
        Ok(t) => t,
        Err(e) => {
            let line = bytes[..e.valid_up_to()]
                .iter()
                .filter(|&&b| b == b'\n')
                .count()
                + 1;
            return Err(parse_err(
                line,
                "not valid UTF-8 text (is this an OBJ file?)",
            ));
        }
    };
    let strip = |l: &'_ str| -> String {
        let l = l.strip_suffix('\r').unwrap_or(l);
        match l.find('#') {
            Some(h) => l[..h].to_string(),
            None => l.to_string(),
        }
    };
    // First pass: totals (positive indices may refer forward).
    let mut total = Counts { v: 0, vt: 0, vn: 0 };
    for l in text.split('\n') {
        match l.split_whitespace().next() {
            Some("v") => total.v += 1,
            Some("vt") => total.vt += 1,
            Some("vn") => total.vn += 1,
            _ => {}
        }
    }
    let mut so_far = Counts { v: 0, vt: 0, vn: 0 };
    let mut out = String::with_capacity(text.len());
    let mut faces = 0usize;
    let mut raw_lines = text.split('\n').enumerate();
    let mut ignored = Vec::new();
    while let Some((i, raw)) = raw_lines.next() {
        let line = i + 1;
        let mut l = strip(raw);
        // A trailing backslash continues the line (lenient only); the lines it swallows are
        // kept as blank lines so tobj's text has the file's line count.
        let mut swallowed = 0;
        while !ctx.strict && l.trim_end().ends_with('\\') {
            let Some((_, next)) = raw_lines.next() else {
                break;
            };
            let keep = l.trim_end().len() - 1;
            l.truncate(keep);
            l.push(' ');
            l.push_str(&strip(next));
            swallowed += 1;
        }
        if swallowed > 0 {
            ctx.note_n(
                WarningKind::ObjLineContinuation,
                swallowed,
                Some(line),
                None,
                || "a line ending in a backslash continues on the next; joined".to_string(),
            );
        }
        let mut words = l.split_whitespace();
        match words.next() {
            Some(kw @ ("mtllib" | "usemtl")) => {
                // The name may hold spaces: the rest of the line.
                let name = l.trim_start()[kw.len()..].trim();
                let problem = if name.is_empty() {
                    Some(format!("`{kw}` names no material file or material"))
                } else if kw == "mtllib"
                    && let Some(dir) = base
                    && !dir.join(name).is_file()
                {
                    Some(format!("material library {name:?} not found"))
                } else {
                    None
                };
                if let Some(problem) = problem {
                    if ctx.strict {
                        return Err(parse_err(line, problem));
                    }
                    ctx.note(WarningKind::ObjMaterialSkipped, Some(line), None, || {
                        format!("{problem}; skipped (materials are not read)")
                    });
                    l.clear();
                }
            }
            Some("v") => {
                let vid = so_far.v;
                let xyz = numbers(&mut words, 3).ok_or_else(|| {
                    parse_err(line, format!("vertex {vid}: expected three coordinates"))
                })?;
                let rest: Vec<&str> = words.collect();
                let mut p = DVec3::new(xyz[0], xyz[1], xyz[2]);
                match rest.len() {
                    0 => {}
                    1 => {
                        let w: f64 = rest[0].parse().map_err(|_| {
                            parse_err(line, format!("vertex {vid}: bad w value {:?}", rest[0]))
                        })?;
                        if w == 0.0 {
                            return Err(parse_err(line, format!("vertex {vid}: w is 0")));
                        }
                        p /= w;
                    }
                    3 => {
                        if rest.iter().any(|t| t.parse::<f64>().is_err()) {
                            return Err(parse_err(
                                line,
                                format!("vertex {vid}: bad colour values"),
                            ));
                        }
                    }
                    n => {
                        return Err(parse_err(
                            line,
                            format!(
                                "vertex {vid}: {} numbers; expected 3, 4 (with w) or 6 (with colour)",
                                n + 3
                            ),
                        ));
                    }
                }
                if !p.is_finite() {
                    return Err(parse_err(
                        line,
                        format!("vertex {vid} has a non-finite coordinate"),
                    ));
                }
                so_far.v += 1;
            }
            Some("vt") => {
                if numbers(&mut words, 2).is_none() {
                    return Err(parse_err(line, "expected two texture coordinates"));
                }
                so_far.vt += 1;
            }
            Some("vn") => {
                if numbers(&mut words, 3).is_none() {
                    return Err(parse_err(line, "expected three normal components"));
                }
                so_far.vn += 1;
            }
            Some("f") => {
                let corners: Vec<&str> = words.collect();
                if corners.len() < 3 && !ctx.strict {
                    let n = corners.len();
                    ctx.note(WarningKind::ObjShortFace, Some(line), Some(faces), || {
                        format!("face {faces} has {n} corners; skipped (a face needs at least 3)")
                    });
                    for _ in 0..=swallowed {
                        out.push('\n');
                    }
                    continue;
                }
                if corners.len() < 3 {
                    return Err(parse_err(
                        line,
                        format!(
                            "face {faces} has {} corners; a face needs at least 3",
                            corners.len()
                        ),
                    ));
                }
                ignored.clear();
                let mut positions_only = String::from("f");
                for c in &corners {
                    let v = corner(c, line, faces, &so_far, &total, !ctx.strict, &mut ignored)?;
                    positions_only.push_str(&format!(" {}", v + 1));
                }
                if !ignored.is_empty() {
                    let n = ignored.len();
                    ctx.note_n(
                        WarningKind::ObjMissingAttribute,
                        n,
                        Some(line),
                        Some(faces),
                        || ignored[0].clone(),
                    );
                    // Only positions are read: the face without its attribute indices (as
                    // absolute positions, the same vertices).
                    l = positions_only;
                }
                faces += 1;
            }
            _ => {}
        }
        out.push_str(&l);
        for _ in 0..=swallowed {
            out.push('\n');
        }
    }
    Ok((out, faces))
}

pub(crate) fn parse_obj_counted(
    bytes: &[u8],
    ctx: &mut Ctx,
    base: Option<&Path>,
) -> Result<Parsed, MeshError> {
    let (clean, polygons) = scan(bytes, ctx, base)?;
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ignore_points: true,
        ignore_lines: true,
    };
    let (models, _materials) = tobj::load_obj_buf(&mut clean.as_bytes(), &options, |_| {
        Ok((Vec::new(), Default::default()))
    })
    .map_err(|e| MeshError::Obj {
        message: e.to_string(),
    })?;
    let mut positions: Vec<DVec3> = Vec::new();
    let mut faces: Vec<[u32; 3]> = Vec::new();
    for model in &models {
        let m = &model.mesh;
        let base = positions.len();
        if base + m.positions.len() / 3 >= u32::MAX as usize {
            return Err(MeshError::TooLarge {
                vertices: base + m.positions.len() / 3,
                faces: faces.len(),
            });
        }
        positions.extend(
            m.positions
                .chunks_exact(3)
                .map(|c| DVec3::new(c[0], c[1], c[2])),
        );
        for t in m.indices.chunks_exact(3) {
            faces.push([t[0] + base as u32, t[1] + base as u32, t[2] + base as u32]);
        }
    }
    Ok(Parsed {
        mesh: TriMesh::new(positions, faces)?,
        polygons,
        soup: false,
    })
}

/// Writes a mesh as OBJ (`v` lines in vertex order, then `f` lines in face order, 1-based).
/// With labels, each run of faces with the same label is preceded by `g segment_<label>`.
///
/// # Errors
/// I/O errors from `w`. `labels` must have one entry per face (checked by the caller).
pub fn write_obj(w: &mut dyn Write, mesh: &TriMesh, labels: Option<&[u32]>) -> io::Result<()> {
    writeln!(w, "# written by meshseg")?;
    for p in mesh.positions() {
        writeln!(w, "v {} {} {}", p.x, p.y, p.z)?;
    }
    let mut current = None;
    for (i, f) in mesh.faces().iter().enumerate() {
        if let Some(l) = labels.and_then(|l| l.get(i)).copied()
            && current != Some(l)
        {
            writeln!(w, "g segment_{l}")?;
            current = Some(l);
        }
        writeln!(w, "f {} {} {}", f[0] + 1, f[1] + 1, f[2] + 1)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn objects_merged_polygons_fanned() {
        let src = b"# cube-ish\nv 0 0 0\nv 1 0 0\nv 1 1 0 # trailing comment\nv 0 1 0\nv 0 0 1\no a\nf 1 2 3 4\no b\nf 1/1 5/1 2/1\nvt 0 0\n";
        let m = parse_obj(src).unwrap();
        assert_eq!(m.num_faces(), 3);
        // Face order and corners: (0,1,2), (0,2,3), then (0,4,1), checked by position.
        let p = |i: usize| m.triangle(crate::FaceId::new(i));
        assert_eq!(p(0)[2], DVec3::new(1.0, 1.0, 0.0));
        assert_eq!(p(1)[2], DVec3::new(0.0, 1.0, 0.0));
        assert_eq!(p(2)[1], DVec3::new(0.0, 0.0, 1.0));
    }

    #[test]
    fn errors_name_the_line() {
        let cases: &[(&[u8], usize, &str)] = &[
            (b"v 0 0 0\nv 1 0 0\nf 1 2\n", 3, "2 corners"),
            (b"v 0 0 0\nv 1 nan 0\n", 2, "non-finite"),
            (b"v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 9\n", 5, "out of range"),
            (b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", 4, "index 0"),
            (b"v 0 0 0\nv 1 0 0\nf -3 1 2\n", 3, "before the first"),
            (b"v 0 0\n", 1, "three coordinates"),
            (b"v 0 0 0\nf a b c\n", 2, "expected a vertex index"),
            (b"v 0 0 0\n\xff\xfe\n", 2, "UTF-8"),
        ];
        for (src, line, msg) in cases {
            // Strict: the two-corner face is only skipped when lenient.
            let e = parse_obj_counted(src, &mut Ctx::new(true), None)
                .map(|p| p.mesh)
                .unwrap_err();
            assert!(
                matches!(e, MeshError::Parse { line: l, .. } if l == *line)
                    && e.to_string().contains(msg),
                "{e} (expected line {line}, {msg:?})"
            );
        }
    }
}
