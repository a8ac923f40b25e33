//! The benchmark in the layout its site distributes (`data/off/<id>.off`,
//! `data/seg/Benchmark/<id>/<id>_<k>.seg`), built in a temporary folder from two committed
//! fixtures with their ground truth as the "human" segmentations.

use std::path::Path;

use meshseg_benchmark_eval::{EvalError, PsbDataset};

/// `root/data/off/{1,21}.off` (the stick figure and the mug) and their `.seg` files as
/// `root/data/seg/Benchmark/<id>/<id>_0.seg`; a decoy algorithm folder beside `Benchmark`
/// that must not be read.
fn archive(root: &Path) {
    let data = root.join("data");
    std::fs::create_dir_all(data.join("off")).unwrap();
    for (id, name) in [(1, "stick"), (21, "mug")] {
        std::fs::copy(
            test_meshes::fixture(&format!("{name}.off")),
            data.join(format!("off/{id}.off")),
        )
        .unwrap();
        let seg = data.join(format!("seg/Benchmark/{id}"));
        std::fs::create_dir_all(&seg).unwrap();
        std::fs::copy(
            test_meshes::fixture(&format!("{name}.seg")),
            seg.join(format!("{id}_0.seg")),
        )
        .unwrap();
        let decoy = data.join(format!("seg/RandCuts/{id}"));
        std::fs::create_dir_all(&decoy).unwrap();
        std::fs::write(decoy.join(format!("{id}_0.seg")), "0\n").unwrap();
    }
}

#[test]
fn the_distributed_archive_opens_from_its_root_or_its_data_folder() {
    let dir = tempfile::tempdir().unwrap();
    archive(dir.path());
    for given in [dir.path().to_path_buf(), dir.path().join("data")] {
        let data = PsbDataset::open(&given).unwrap();
        assert_eq!(data.models(), [1, 21]);
        assert_eq!(data.mesh_dir(), dir.path().join("data/off"));
        assert_eq!(
            data.segmentation_dir(),
            dir.path().join("data/seg/Benchmark")
        );
        let mug = data.load_model(21).unwrap();
        let truth = meshseg_mesh_core::read_seg(test_meshes::fixture("mug.seg"), None).unwrap();
        assert_eq!(mug.mesh.num_faces(), truth.len());
        assert_eq!(mug.references.len(), 1);
        assert_eq!(mug.references[0].1, truth);
        assert_eq!(
            data.face_count(1).unwrap(),
            data.load_model(1).unwrap().mesh.num_faces()
        );
    }
}

#[test]
fn a_folder_of_neither_layout_names_both() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(dir.path().join("meshes")).unwrap();
    let err = PsbDataset::open(dir.path()).unwrap_err();
    assert!(matches!(err, EvalError::NotADataset { .. }), "{err:?}");
    let msg = err.to_string();
    for needle in [
        "off/<id>.off",
        "seg/<id>/<id>_<k>.seg",
        "data/off/<id>.off",
        "data/seg/Benchmark/<id>/<id>_<k>.seg",
    ] {
        assert!(msg.contains(needle), "{msg}");
    }
}
