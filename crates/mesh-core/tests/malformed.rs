//! Every file in `fixtures/malformed/` gives its own specific error, naming the file and the
//! place in it.

use std::path::PathBuf;

use meshseg_mesh_core::{MeshError, Topology, read_mesh, read_seg};

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/malformed")
        .join(name)
}

/// Reads `name`, expecting an error whose message contains the file name and every fragment.
fn expect_err(name: &str, fragments: &[&str]) -> MeshError {
    let e = match read_mesh(fixture(name)) {
        Ok(m) => panic!(
            "{name}: expected an error, got a mesh with {} faces",
            m.num_faces()
        ),
        Err(e) => e,
    };
    let msg = e.to_string();
    assert!(
        msg.contains(name),
        "{name}: message does not name the file: {msg}"
    );
    for f in fragments {
        assert!(msg.contains(f), "{name}: message lacks {f:?}: {msg}");
    }
    e
}

#[test]
fn off_files() {
    let e = expect_err("truncated.off", &["truncated", "expected 4 faces, found 2"]);
    assert!(matches!(e.kind(), MeshError::Parse { line: 9, .. }), "{e}");
    let e = expect_err("nan.off", &["vertex 1 has a non-finite coordinate"]);
    assert!(matches!(e.kind(), MeshError::Parse { line: 4, .. }), "{e}");
    let e = expect_err(
        "out_of_range.off",
        &["face 2", "vertex index 7 is out of range"],
    );
    assert!(matches!(e.kind(), MeshError::Parse { line: 9, .. }), "{e}");
    let e = expect_err("too_few_corners.off", &["face 1 has 2 corners"]);
    assert!(matches!(e.kind(), MeshError::Parse { line: 8, .. }), "{e}");
    let e = expect_err("bad_header.off", &["expected the vertex count", "\"four\""]);
    assert!(matches!(e.kind(), MeshError::Parse { line: 2, .. }), "{e}");
    let e = expect_err("garbage.off", &["line 1"]);
    assert!(matches!(e.kind(), MeshError::Parse { .. }), "{e}");
}

#[test]
fn non_manifold_edge_is_a_topology_error() {
    let m = read_mesh(fixture("non_manifold.off")).unwrap();
    let e = Topology::new(&m).unwrap_err();
    assert!(
        matches!(e, MeshError::NonManifoldEdge { count: 3, .. }),
        "{e}"
    );
    assert!(
        e.to_string().contains("edge 0-1 is shared by 3 faces"),
        "{e}"
    );
}

#[test]
fn seg_files() {
    let tetra = read_mesh(fixture("tetra.off")).unwrap();
    let e = read_seg(fixture("wrong_count.seg"), Some(tetra.num_faces())).unwrap_err();
    assert!(
        matches!(
            e.kind(),
            MeshError::SegLineCount {
                expected: 4,
                found: 3
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("wrong_count.seg"), "{e}");
    let e = read_seg(fixture("bad_label.seg"), Some(4)).unwrap_err();
    assert!(matches!(e.kind(), MeshError::Parse { line: 3, .. }), "{e}");
}

#[test]
fn obj_files() {
    // Skipped with a warning by default (fixtures/wild), refused when strict.
    let path = fixture("two_corner_face.obj");
    let (m, report) =
        meshseg_mesh_core::read_mesh_with(&path, &meshseg_mesh_core::ReadOptions::DEFAULT).unwrap();
    assert_eq!((m.num_faces(), report.warnings.len()), (1, 1));
    let e = meshseg_mesh_core::read_mesh_with(&path, &meshseg_mesh_core::ReadOptions::STRICT)
        .unwrap_err();
    assert!(e.to_string().contains("face 1 has 2 corners"), "{e}");
    assert!(matches!(e.kind(), MeshError::Parse { line: 6, .. }), "{e}");
    let e = expect_err(
        "out_of_range.obj",
        &["face 1", "vertex index 5 is out of range"],
    );
    assert!(matches!(e.kind(), MeshError::Parse { line: 6, .. }), "{e}");
    let e = expect_err("nan.obj", &["vertex 1 has a non-finite coordinate"]);
    assert!(matches!(e.kind(), MeshError::Parse { line: 2, .. }), "{e}");
    let e = expect_err("not_utf8.obj", &["UTF-8"]);
    assert!(matches!(e.kind(), MeshError::Parse { line: 3, .. }), "{e}");
}

#[test]
fn ply_files() {
    let e = expect_err(
        "out_of_range.ply",
        &["face 2", "vertex index 9 is out of range"],
    );
    assert!(matches!(e.kind(), MeshError::Parse { line: 16, .. }), "{e}");
    let e = expect_err("nan.ply", &["vertex 2 has a non-finite coordinate"]);
    assert!(matches!(e.kind(), MeshError::Parse { line: 12, .. }), "{e}");
    let e = expect_err("no_end_header.ply", &["end_header"]);
    assert!(matches!(e.kind(), MeshError::Parse { .. }), "{e}");
    let e = expect_err(
        "truncated_binary.ply",
        &["truncated", "face 3's vertex_indices list has 3 entries"],
    );
    // The header is 169 bytes, the vertices 48, faces 13 bytes each: the last face's index
    // list starts at 169 + 48 + 39 + 1 = 257, where 6 of its 12 bytes are left.
    assert!(
        matches!(e.kind(), MeshError::Binary { offset: 257, .. }),
        "{e}"
    );
}

#[test]
fn stl_files() {
    let e = expect_err(
        "truncated_binary.stl",
        &["5 facets", "334 bytes", "184 bytes"],
    );
    assert!(
        matches!(e.kind(), MeshError::Binary { offset: 80, .. }),
        "{e}"
    );
    let e = expect_err(
        "bad_ascii.stl",
        &["facet 0", "expected 'vertex'", "\"endloop\""],
    );
    assert!(matches!(e.kind(), MeshError::Parse { line: 6, .. }), "{e}");
    let e = expect_err(
        "nan_ascii.stl",
        &["facet 0, corner 1 has a non-finite coordinate"],
    );
    assert!(matches!(e.kind(), MeshError::Parse { line: 5, .. }), "{e}");
}

#[test]
fn gltf_files() {
    let e = expect_err(
        "index_out_of_range.gltf",
        &[
            "meshes[0].primitives[0]",
            "index 2 is 7, out of range (3 vertices)",
        ],
    );
    assert!(matches!(e.kind(), MeshError::Gltf { .. }), "{e}");
    let e = expect_err("accessor_overflow.gltf", &["accessors[0]", "runs past"]);
    assert!(matches!(e.kind(), MeshError::Gltf { .. }), "{e}");
    let e = expect_err("missing_buffer.gltf", &["buffers[0]", "no_such_file.bin"]);
    assert!(matches!(e.kind(), MeshError::Gltf { .. }), "{e}");
    let e = expect_err("bad_json.gltf", &["glTF"]);
    assert!(matches!(e.kind(), MeshError::Gltf { .. }), "{e}");
    let e = expect_err("garbage.glb", &["glTF"]);
    assert!(matches!(e.kind(), MeshError::Gltf { .. }), "{e}");
}

#[test]
fn fuzz_found_inputs() {
    // A POSITION attribute naming a missing accessor made gltf-json's validation panic.
    let e = expect_err(
        "fuzz_position_accessor.gltf",
        &["accessor 0, but there are 0 accessors"],
    );
    assert!(matches!(e.kind(), MeshError::Gltf { .. }), "{e}");
}
