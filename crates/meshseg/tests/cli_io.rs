//! `meshseg info` and `meshseg convert` end to end: exit status, messages that name the file,
//! and no output file left behind on error.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use meshseg::mesh::{FaceId, read_mesh};

fn meshseg(args: &[&Path]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_meshseg"))
        .args(args)
        .output()
        .unwrap()
}

fn malformed(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/malformed")
        .join(name)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn p(s: &str) -> &Path {
    Path::new(s)
}

#[test]
fn info_text_and_json() {
    let tetra = malformed("tetra.off");
    let o = meshseg(&[p("info"), &tetra]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("faces:         4"), "{text}");
    assert!(
        text.contains("(closed)") && text.contains("edge-manifold"),
        "{text}"
    );

    let o = meshseg(&[p("info"), &malformed("non_manifold.off"), p("--json")]);
    assert!(o.status.success(), "{}", stderr(&o));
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

#[test]
fn info_errors_name_the_file() {
    for (name, fragment) in [
        ("truncated.off", "line 9"),
        ("nan.obj", "line 2"),
        ("truncated_binary.stl", "byte 80"),
        ("index_out_of_range.gltf", "meshes[0].primitives[0]"),
    ] {
        let o = meshseg(&[p("info"), &malformed(name)]);
        assert!(!o.status.success(), "{name}");
        let e = stderr(&o);
        assert!(e.contains(name) && e.contains(fragment), "{name}: {e}");
    }
    let o = meshseg(&[p("info"), p("/no/such/file.off")]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("/no/such/file.off"));
}

#[test]
fn convert_with_seg_and_errors() {
    let dir = tempfile::tempdir().unwrap();
    let tetra = malformed("tetra.off");
    let seg = dir.path().join("t.seg");
    std::fs::write(&seg, "0\n1\n1\n2\n").unwrap();
    for ext in ["ply", "glb", "obj", "gltf", "off", "stl"] {
        let out = dir.path().join(format!("t.{ext}"));
        let o = meshseg(&[p("convert"), &tetra, &out, p("--seg"), &seg]);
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
    let o = meshseg(&[
        p("convert"),
        &tetra,
        &out,
        p("--seg"),
        &malformed("wrong_count.seg"),
    ]);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(
        e.contains("wrong_count.seg") && e.contains("3 labels") && e.contains("4 faces"),
        "{e}"
    );
    assert!(!out.exists());

    // A malformed input: named, no output file.
    let out = dir.path().join("bad2.glb");
    let o = meshseg(&[p("convert"), &malformed("out_of_range.ply"), &out]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("out_of_range.ply"), "{}", stderr(&o));
    assert!(!out.exists());

    // An unknown output extension.
    let out = dir.path().join("bad3.xyz");
    let o = meshseg(&[p("convert"), &tetra, &out]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("bad3.xyz"), "{}", stderr(&o));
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
    let o = meshseg(&[p("convert"), &misnamed, &out, p("--from"), p("ply")]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(read_mesh(&out).unwrap(), orig);
}
