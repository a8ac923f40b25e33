//! The files of `fixtures/wild/`: deviations that trimesh and MeshLab accept. Each loads with
//! one warning of its kind (count and first line), gives the mesh its clean version gives, and
//! is refused by a strict read with the error the reader gave before it was lenient.

use std::path::PathBuf;

use meshseg_mesh_core::io::{ReadOptions, WarningKind, parse_mesh};
use meshseg_mesh_core::{Format, MeshError, TriMesh, read_mesh_with};

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/wild")
        .join(name)
}

/// The unit cube the fixtures describe, as OFF (quads fan-triangulated as the readers do).
const CUBE: &[u8] = b"OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

fn cube() -> TriMesh {
    parse_mesh(CUBE, Format::Off, &ReadOptions::STRICT)
        .unwrap()
        .0
}

/// The same triangles (corner positions, in face order); OBJ numbers vertices by first use.
fn assert_cube(m: &TriMesh, name: &str) {
    let c = cube();
    assert_eq!(m.num_faces(), c.num_faces(), "{name}");
    assert_eq!(m.num_vertices(), c.num_vertices(), "{name}");
    for f in 0..c.num_faces() {
        let f = meshseg_mesh_core::FaceId::new(f);
        assert_eq!(m.triangle(f), c.triangle(f), "{name}: face {f:?}");
    }
}

/// Loads `name` leniently: exactly one warning, of `kind`, with `count` and `line`.
fn lenient(name: &str, kind: WarningKind, count: usize, line: Option<usize>) -> TriMesh {
    let (mesh, report) = read_mesh_with(fixture(name), &ReadOptions::DEFAULT)
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    assert_eq!(report.warnings.len(), 1, "{name}: {:?}", report.warnings);
    let w = &report.warnings[0];
    assert_eq!(w.kind, kind, "{name}: {w}");
    assert_eq!(w.count, count, "{name}: {w}");
    assert_eq!(w.first_line, line, "{name}: {w}");
    assert!(!w.message.is_empty());
    mesh
}

/// Reads `name` strictly, expecting an error naming the file, `line` and every fragment.
fn strict_refuses(name: &str, line: usize, fragments: &[&str]) {
    let e = match read_mesh_with(fixture(name), &ReadOptions::STRICT) {
        Ok((m, _)) => panic!("{name}: strict read gave a mesh of {} faces", m.num_faces()),
        Err(e) => e,
    };
    let msg = e.to_string();
    assert!(msg.contains(name), "{msg}");
    assert!(
        matches!(e.kind(), MeshError::Parse { line: l, .. } if *l == line),
        "{name}: expected line {line}: {msg}"
    );
    for f in fragments {
        assert!(msg.contains(f), "{name}: message lacks {f:?}: {msg}");
    }
}

#[test]
fn off_header_run_into_its_counts() {
    let m = lenient(
        "off_header_joined.off",
        WarningKind::OffHeaderJoined,
        1,
        Some(1),
    );
    assert_eq!(m, cube());
    strict_refuses(
        "off_header_joined.off",
        1,
        &["expected an OFF header", "\"OFF8\""],
    );
}

#[test]
fn obj_backslash_continuation() {
    // Two faces continued: one over one line, one over two (three swallowed lines).
    let m = lenient(
        "obj_continuation.obj",
        WarningKind::ObjLineContinuation,
        3,
        Some(11),
    );
    assert_cube(&m, "obj_continuation.obj");
    strict_refuses(
        "obj_continuation.obj",
        11,
        &["face 1", "expected a vertex index", "\"\\\\\""],
    );
}

#[test]
fn obj_attribute_indices_the_file_lacks() {
    // Two faces with vt and vn, one with vn, one with vt, four corners each: 4*2*2 + 4 + 4.
    let m = lenient(
        "obj_missing_vt_vn.obj",
        WarningKind::ObjMissingAttribute,
        24,
        Some(10),
    );
    assert_cube(&m, "obj_missing_vt_vn.obj");
    strict_refuses(
        "obj_missing_vt_vn.obj",
        10,
        &["face 0", "texture coordinate index 1 is out of range"],
    );
}

#[test]
fn obj_two_corner_face_skipped() {
    let m = lenient("obj_short_face.obj", WarningKind::ObjShortFace, 1, Some(13));
    assert_cube(&m, "obj_short_face.obj");
    strict_refuses("obj_short_face.obj", 13, &["face 3 has 2 corners"]);
}

#[test]
fn obj_missing_material_library_skipped() {
    // The mtllib on line 2 names a file that is not there, the usemtl on line 11 names
    // nothing (tobj refuses it as a "material parse error"); the named usemtl stays.
    let m = lenient(
        "obj_missing_material.obj",
        WarningKind::ObjMaterialSkipped,
        2,
        Some(2),
    );
    assert_cube(&m, "obj_missing_material.obj");
    strict_refuses(
        "obj_missing_material.obj",
        2,
        &["material library \"no_such_library.mtl\" not found"],
    );
    // From memory there is no folder to look in: only the empty usemtl is skipped.
    let bytes = std::fs::read(fixture("obj_missing_material.obj")).unwrap();
    let (m, report) = parse_mesh(&bytes, Format::Obj, &ReadOptions::DEFAULT).unwrap();
    assert_cube(&m, "obj_missing_material.obj");
    assert_eq!(report.warnings.len(), 1);
    assert_eq!(report.warnings[0].first_line, Some(11));
    let e = parse_mesh(&bytes, Format::Obj, &ReadOptions::STRICT).unwrap_err();
    assert!(matches!(e, MeshError::Parse { line: 11, .. }), "{e}");
    assert!(e.to_string().contains("`usemtl` names no"), "{e}");
}

#[test]
fn ply_lines_with_undeclared_values() {
    let m = lenient(
        "ply_extra_values.ply",
        WarningKind::PlyExtraValues,
        6,
        Some(19),
    );
    assert_eq!(m, cube());
    // Strict: the values are a stream, so face 1 starts with the first face's colour (255
    // corners) and meets an index out of range.
    strict_refuses(
        "ply_extra_values.ply",
        20,
        &["face 1", "vertex index 255 is out of range"],
    );
}

#[test]
fn soups_are_welded_unless_strict() {
    for name in ["soup.off", "soup.ply"] {
        // 36 corners of 8 positions: 28 exact copies.
        let m = lenient(name, WarningKind::DuplicatePositionsWelded, 28, None);
        assert_eq!(m.num_vertices(), 8, "{name}");
        assert_eq!(m.num_faces(), 12, "{name}");
        // The same triangles, corner by corner.
        assert_cube(&m, name);
        let topo = meshseg_mesh_core::Topology::new(&m).unwrap();
        assert!(topo.is_closed(), "{name}");
        let (raw, report) = read_mesh_with(fixture(name), &ReadOptions::STRICT).unwrap();
        assert_eq!(raw.num_vertices(), 36, "{name}");
        assert!(
            report.warnings.is_empty() && report.weld.is_none(),
            "{name}"
        );
    }
}

/// Two unit squares, written as `x y z nx ny nz`: the second shares the first's vertex 2 but
/// has its own copy (vertex 4, with another normal, `-0.0` for one zero) of vertex 1, as an
/// exporter splits a normal seam on part of a surface.
const SPLIT: &[u8] = b"OFF\n7 2 0\n0 0 0  0 0 1\n1 0 0  0 0 1\n1 1 0  0 0 1\n0 1 0  0 0 1\n\
1 0 -0  1 0 0\n2 0 0  1 0 0\n2 1 0  1 0 0\n4 0 1 2 3\n4 4 5 6 2\n";

#[test]
fn indexed_files_have_their_exact_copies_merged_unless_strict() {
    let (m, report) = parse_mesh(SPLIT, Format::Off, &ReadOptions::DEFAULT).unwrap();
    let kinds: Vec<(WarningKind, usize)> =
        report.warnings.iter().map(|w| (w.kind, w.count)).collect();
    assert_eq!(kinds, [(WarningKind::DuplicatePositionsWelded, 1)]);
    assert_eq!(report.weld.unwrap().merged, 1);
    assert_eq!(m.num_vertices(), 6);
    // The squares now share their whole edge, faces in the file's order.
    assert_eq!(m.faces(), &[[0, 1, 2], [0, 2, 3], [1, 4, 5], [1, 5, 2]]);
    assert_eq!(meshseg_mesh_core::Topology::new(&m).unwrap().num_edges(), 9);
    // Strict: as written, the edge twice.
    let (raw, report) = parse_mesh(SPLIT, Format::Off, &ReadOptions::STRICT).unwrap();
    assert!(report.weld.is_none() && report.warnings.is_empty());
    assert_eq!(raw.num_vertices(), 7);
    assert_eq!(
        meshseg_mesh_core::Topology::new(&raw).unwrap().num_edges(),
        10
    );
}

#[test]
fn indexed_files_keep_near_vertices_apart() {
    // The copy 1e-9 away (under the near tolerance): the file's polygons share a vertex, so
    // it is not a soup, and only exact copies merge.
    let near = String::from_utf8(SPLIT.to_vec())
        .unwrap()
        .replace("1 0 -0  1 0 0", "1.000000001 0 0  1 0 0");
    let (m, report) = parse_mesh(near.as_bytes(), Format::Off, &ReadOptions::DEFAULT).unwrap();
    assert!(report.warnings.is_empty(), "{:?}", report.warnings);
    assert_eq!(report.weld.unwrap().merged, 0);
    assert_eq!(m.num_vertices(), 7);
}

#[test]
fn broken_files_stay_errors() {
    // Leniency does not reach indices out of range or non-finite values.
    let cases: &[(&[u8], Format, &str)] = &[
        (b"OFF3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n", Format::Off, "out of range"),
        (b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 \\\n 9\n", Format::Obj, "out of range"),
        (b"v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1/1 2/1 3/1\n", Format::Obj, "non-finite"),
        (b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0 1\n1 0 0\n0 1 inf\n3 0 1 2 7\n", Format::Ply, "non-finite"),
    ];
    for (src, f, msg) in cases {
        let e = parse_mesh(src, *f, &ReadOptions::DEFAULT).unwrap_err();
        assert!(e.to_string().contains(msg), "{e}");
    }
}
