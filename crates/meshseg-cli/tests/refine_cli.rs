//! `meshseg refine` end to end: a boundary moved off the crease comes back; bad input.

mod common;

use common::{assert_fails_with, fixture, run, run_ok};
use meshseg::mesh::{FaceId, read_mesh, read_seg, write_seg};

#[test]
fn a_boundary_moved_off_the_crease_comes_back() {
    let (mesh_path, seg_path) = (fixture("stick.off"), fixture("stick.seg"));
    let mesh = read_mesh(&mesh_path).unwrap();
    let topo = meshseg::segment::topology(&mesh).unwrap();
    let truth = read_seg(&seg_path, Some(mesh.num_faces())).unwrap();
    // Four layers of faces of every limb and the head next to the body given to the body.
    let mut moved = truth.clone();
    for _ in 0..4 {
        let before = moved.clone();
        for f in 0..moved.len() {
            if before[f] != 0
                && topo
                    .face_neighbors(FaceId::new(f))
                    .iter()
                    .any(|g| g.to_usize() < before.len() && before[g.to_usize()] == 0)
            {
                moved[f] = 0;
            }
        }
    }
    let d = tempfile::tempdir().unwrap();
    let refine = |labels: &[u32], name: &str| {
        let input = d.path().join(format!("{name}.seg"));
        let output = d.path().join(format!("{name}-refined.seg"));
        write_seg(&input, labels).unwrap();
        run_ok(
            "refine",
            &[
                &mesh_path,
                &input.display().to_string(),
                &"-o",
                &output.display().to_string(),
            ],
        );
        read_seg(&output, Some(mesh.num_faces())).unwrap()
    };
    let differ = |a: &[u32], b: &[u32]| a.iter().zip(b).filter(|(x, y)| x != y).count();
    // From the moved boundaries the refinement ends near where it ends from the ground
    // truth's (the creases).
    let (from_moved, from_truth) = (refine(&moved, "moved"), refine(&truth, "truth"));
    let before = differ(&moved, &from_truth);
    let after = differ(&from_moved, &from_truth);
    // The refinement keeps the ground truth's parts where they are, up to the creases: few
    // faces change from it (measured 205 of 4,176; a refinement that drops or merges parts
    // changes thousands).
    let kept = differ(&truth, &from_truth);
    let parts = truth.iter().filter(|&&l| l != 0).count();
    eprintln!(
        "{before} faces moved, {after} apart after, {kept} of {parts} part faces changed from the truth"
    );
    assert!(kept * 10 < parts, "{kept} of {parts} part faces changed");
    for label in 0..=*truth.iter().max().unwrap() {
        assert!(from_moved.contains(&label), "label {label} lost");
    }
    assert!(before > 200, "{before}");
    assert!(
        after * 3 < before,
        "{after} faces apart after, {before} before"
    );
}

#[test]
fn a_segmentation_of_another_mesh_is_an_error_and_writes_nothing() {
    let d = tempfile::tempdir().unwrap();
    let output = d.path().join("out.seg");
    let out = run(
        "refine",
        &[
            &fixture("starfish.off"),
            &fixture("mug.seg"),
            &"-o",
            &output.display().to_string(),
        ],
    );
    assert_fails_with(&out, &["mug.seg", "starfish.off"]);
    assert!(!output.exists());
}
