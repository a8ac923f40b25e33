//! `meshseg info` and `meshseg convert` end to end: exit status, messages that name the file,
//! and no output file left behind on error.

mod common;

use std::path::PathBuf;

use common::{assert_fails_with, run, run_ok, stderr, write};
use meshseg::mesh::{FaceId, read_mesh};

fn malformed(name: &str) -> PathBuf {
    common::fixture("malformed").join(name)
}

#[test]
fn info_text_and_json() {
    let tetra = malformed("tetra.off");
    let o = run_ok("info", &[&tetra]);
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("faces:         4"), "{text}");
    assert!(
        text.contains("(closed)") && text.contains("edge-manifold"),
        "{text}"
    );

    let o = run_ok("info", &[&malformed("non_manifold.off"), &"--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["faces"], 3);
    assert_eq!(v["edge_manifold"], false);
    assert_eq!(v["non_manifold_edges"], 1);
    let issue = v["issues"]
        .as_array()
        .unwrap()
        .iter()
        .find(|i| i["kind"] == "non_manifold_edge")
        .unwrap();
    assert_eq!(issue["vertices"], serde_json::json!([0, 1]));
    assert_eq!(issue["faces"], serde_json::json!([0, 1, 2]));
    assert_eq!(issue["severity"], "error");
}

/// `meshseg features` takes a mesh with a non-manifold edge, as `segment` and Python's
/// `meshseg.features` do (it refused it once).
#[test]
fn features_of_a_mesh_with_a_non_manifold_edge() {
    let mesh = malformed("non_manifold.off");
    let o = run_ok("features", &[&mesh, &"--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let points = v["features"].as_array().unwrap();
    assert!(!points.is_empty(), "{v}");
    assert!(points.iter().all(|p| p["vertex"].as_u64().unwrap() < 5));
}

#[test]
fn info_errors_name_the_file() {
    for (name, fragment) in [
        ("truncated.off", "line 9"),
        ("nan.obj", "line 2"),
        ("truncated_binary.stl", "byte 80"),
        ("index_out_of_range.gltf", "meshes[0].primitives[0]"),
    ] {
        assert_fails_with(&run("info", &[&malformed(name)]), &[name, fragment]);
    }
    assert_fails_with(
        &run("info", &[&"/no/such/file.off"]),
        &["/no/such/file.off"],
    );
}

#[test]
fn convert_with_seg_and_errors() {
    let dir = tempfile::tempdir().unwrap();
    let tetra = malformed("tetra.off");
    let seg = write(dir.path(), "t.seg", "0\n1\n1\n2\n");
    for ext in ["ply", "glb", "obj", "gltf", "off", "stl"] {
        let out = dir.path().join(format!("t.{ext}"));
        let o = run("convert", &[&tetra, &out, &"--seg", &seg]);
        assert!(o.status.success(), "{ext}: {}", stderr(&o));
        let m = read_mesh(&out).unwrap();
        assert_eq!(m.num_faces(), 4, "{ext}");
        assert_eq!(m.num_vertices(), 4, "{ext}");
    }
    // Face order survives a convert chain through STL (welded back on reading).
    let orig = read_mesh(&tetra).unwrap();
    let back = read_mesh(dir.path().join("t.stl")).unwrap();
    for f in 0..4 {
        assert_eq!(back.triangle(FaceId(f)), orig.triangle(FaceId(f)));
    }

    // A .seg with the wrong line count: both counts and the file named, no output file.
    let out = dir.path().join("bad.ply");
    let o = run(
        "convert",
        &[&tetra, &out, &"--seg", &malformed("wrong_count.seg")],
    );
    assert_fails_with(&o, &["wrong_count.seg", "3 labels", "4 faces"]);
    assert!(!out.exists());

    // A malformed input: named, no output file.
    let out = dir.path().join("bad2.glb");
    let o = run("convert", &[&malformed("out_of_range.ply"), &out]);
    assert_fails_with(&o, &["out_of_range.ply"]);
    assert!(!out.exists());

    // An unknown output extension.
    let out = dir.path().join("bad3.xyz");
    assert_fails_with(&run("convert", &[&tetra, &out]), &["bad3.xyz"]);
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("bad") || n.starts_with(".meshseg"))
        .collect();
    assert!(left.is_empty(), "{left:?}");

    // --from overrides the extension.
    let misnamed = dir.path().join("ply_really.dat");
    std::fs::copy(dir.path().join("t.ply"), &misnamed).unwrap();
    let out = dir.path().join("from.off");
    run_ok("convert", &[&misnamed, &out, &"--from", &"ply"]);
    assert_eq!(read_mesh(&out).unwrap(), orig);
}

/// An output in a folder that does not exist is refused before anything is written, so the
/// other outputs of the same command are not left behind.
#[test]
fn segment_refuses_an_output_folder_that_does_not_exist() {
    let dir = tempfile::tempdir().unwrap();
    let seg = dir.path().join("mug.seg");
    let html = dir.path().join("missing/mug.html");
    let out = run(
        "segment",
        &[&common::fixture("mug.off"), &"-o", &seg, &"--html", &html],
    );
    assert_fails_with(&out, &["missing", "does not exist"]);
    assert!(!seg.exists(), "the .seg was written before the error");
}
