//! `--without`: the default preset with some of its extensions switched off, in `meshseg
//! segment` and `meshseg batch`, against `Params::without` from Rust.

mod common;

use common::*;
use meshseg::{Extension, Params};

fn labels(path: &std::path::Path) -> Vec<u32> {
    meshseg::mesh::read_seg(path, None).unwrap()
}

#[test]
fn without_refine_is_the_library_s_params_without_it() {
    let dir = tempfile::tempdir().unwrap();
    let mug = fixture("mug.off");
    let (plain, without) = (dir.path().join("plain.seg"), dir.path().join("without.seg"));
    run_ok("segment", &[&mug, &"-o", &plain]);
    let out = run_ok(
        "segment",
        &[
            &mug,
            &"-o",
            &without,
            &"--without",
            &"refine,tilt",
            &"--json",
        ],
    );
    let summary: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(summary["preset"], "default without refine,tilt");
    let mesh = meshseg::mesh::read_mesh(&mug).unwrap();
    let params = Params::DEFAULT
        .without(Extension::Refine)
        .without(Extension::Tilt);
    let expected = meshseg::segment(&mesh, &params).unwrap().labels;
    assert_eq!(labels(&without), expected);
    // The refinement moves the handle's cuts onto its creases: without it the labels differ.
    assert_ne!(labels(&without), labels(&plain));
    // batch gives the same labels.
    let out_dir = dir.path().join("batch");
    run_ok(
        "batch",
        &[&mug, &"--out-dir", &out_dir, &"--without", &"tilt,refine"],
    );
    assert_eq!(labels(&out_dir.join("mug.seg")), expected);
}

#[test]
fn bad_without_names_and_the_paper_preset_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let mug = fixture("mug.off");
    let out_path = dir.path().join("out.seg");
    let out = run(
        "segment",
        &[&mug, &"-o", &out_path, &"--without", &"refine,bogus"],
    );
    assert_fails_with(&out, &["bogus", "refine", "flat-sections"]);
    let out = run(
        "segment",
        &[
            &mug,
            &"-o",
            &out_path,
            &"--preset",
            &"paper",
            &"--without",
            &"refine",
        ],
    );
    assert_fails_with(&out, &["paper preset has none"]);
    let out_dir = dir.path().join("batch");
    let out = run(
        "batch",
        &[
            &mug,
            &"--out-dir",
            &out_dir,
            &"--preset",
            &"paper",
            &"--without",
            &"tilt",
        ],
    );
    assert_fails_with(&out, &["paper preset has none"]);
    assert!(!out_path.exists());
    assert!(!out_dir.join("mug.seg").exists());
}
