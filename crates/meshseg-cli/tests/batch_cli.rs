//! `meshseg batch` end to end: the same labels as `meshseg segment`, a bad mesh reported
//! without stopping the others, resuming, clashing names.

mod common;

use common::{assert_fails_with, fixture, run, run_ok, write};

const MESHES: [&str; 2] = ["starfish-coarse.off", "mug-coarse.off"];

#[test]
fn a_folder_segments_as_segment_does_and_a_bad_mesh_stops_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("in");
    std::fs::create_dir(&input).unwrap();
    for m in MESHES {
        std::fs::copy(fixture(m), input.join(m)).unwrap();
    }
    // A truncated OFF file (two of three vertices), and a file that is not a mesh.
    write(&input, "broken.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n");
    write(&input, "notes.txt", "not a mesh\n");
    let out = dir.path().join("out");
    let r = run(
        "batch",
        &[&input, &"--out-dir", &out, &"--ply", &"-j", &"2"],
    );
    assert_fails_with(&r, &["broken.off", "line 5", "1 of 3 meshes failed"]);
    // The other two were segmented, with the labels `meshseg segment` gives.
    for m in MESHES {
        let stem = m.trim_end_matches(".off");
        let single = dir.path().join(format!("{stem}-single.seg"));
        run_ok("segment", &[&fixture(m), &"-o", &single]);
        let batch = std::fs::read(out.join(format!("{stem}.seg"))).unwrap();
        assert_eq!(batch, std::fs::read(&single).unwrap(), "{m}");
        assert!(out.join(format!("{stem}.ply")).is_file());
    }
    // Nothing for the broken mesh, nothing for the text file.
    let mut names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "mug-coarse.ply",
            "mug-coarse.seg",
            "starfish-coarse.ply",
            "starfish-coarse.seg"
        ]
    );

    // One thread gives the same bits.
    let out1 = dir.path().join("out1");
    let files: Vec<_> = MESHES.iter().map(|m| input.join(m)).collect();
    run_ok(
        "batch",
        &[&files[0], &files[1], &"--out-dir", &out1, &"-j", &"1"],
    );
    for m in MESHES {
        let seg = format!("{}.seg", m.trim_end_matches(".off"));
        assert_eq!(
            std::fs::read(out1.join(&seg)).unwrap(),
            std::fs::read(out.join(&seg)).unwrap()
        );
    }
}

#[test]
fn skip_existing_resumes_and_clashing_names_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    std::fs::create_dir(&out).unwrap();
    // A labelling left by an earlier run stays as it is; the other mesh is segmented.
    let earlier = write(&out, "starfish-coarse.seg", "0\n");
    let r = run_ok(
        "batch",
        &[
            &fixture(MESHES[0]),
            &fixture(MESHES[1]),
            &"--out-dir",
            &out,
            &"--skip-existing",
            &"--json",
        ],
    );
    assert_eq!(std::fs::read_to_string(&earlier).unwrap(), "0\n");
    assert!(out.join("mug-coarse.seg").is_file());
    let list: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    assert_eq!(list[0]["skipped"], true);
    assert_eq!(list[1]["skipped"], false);
    assert_eq!(list[1]["labels_count"], 2, "the mug's body and handle");

    // Two meshes with one stem would write one file: refused before anything is written.
    let other = dir.path().join("other");
    std::fs::create_dir(&other).unwrap();
    std::fs::copy(fixture(MESHES[1]), other.join(MESHES[1])).unwrap();
    let clash = dir.path().join("clash");
    let r = run(
        "batch",
        &[
            &fixture(MESHES[1]),
            &other.join(MESHES[1]),
            &"--out-dir",
            &clash,
        ],
    );
    assert_fails_with(&r, &["would both write mug-coarse.seg"]);
    assert!(!clash.exists());
    // `--ply` into the folder of a PLY mesh would overwrite it: refused, the mesh unchanged.
    let ply_dir = dir.path().join("ply");
    std::fs::create_dir(&ply_dir).unwrap();
    let ply = ply_dir.join("mug.ply");
    run_ok("convert", &[&fixture(MESHES[1]), &ply]);
    let before = std::fs::read(&ply).unwrap();
    let r = run("batch", &[&ply, &"--out-dir", &ply_dir, &"--ply"]);
    assert_fails_with(&r, &["would overwrite the input mesh", "mug.ply"]);
    assert_eq!(std::fs::read(&ply).unwrap(), before);
    assert!(!ply_dir.join("mug.seg").exists());
    // A folder without meshes is an error naming it.
    let empty = dir.path().join("empty");
    std::fs::create_dir(&empty).unwrap();
    let r = run("batch", &[&empty, &"--out-dir", &clash]);
    assert_fails_with(&r, &["holds no mesh file", "empty"]);
}
