//! The benchmark round trip: fixtures laid out as the Princeton Segmentation Benchmark's flat
//! folder (`off/<id>.off`, `seg/<id>/<id>_<k>.seg`), segmented by `meshseg batch`, the `.seg`
//! files it wrote read back and scored by the library (`benchmark_eval`, through the folder
//! as `PsbDataset` lists it) and by `meshseg eval --json`. Both give the same scores to the
//! bit, the labels are those of `meshseg::segment`, and each fixture's Rand Index error
//! against its ground truth is under 0.05.

use std::path::Path;

use benchmark_eval::{EvalMesh, Metric, PsbDataset, evaluate_model};
use meshseg::mesh::{read_mesh, read_seg};
use meshseg::{Params, segment};
use meshseg_tests::{fixture, run_ok};
use serde_json::Value;

/// Benchmark ids given to the fixtures, and the fixtures.
const MODELS: [(u32, &str); 3] = [(7, "mug"), (21, "stick"), (385, "plier")];

/// A flat benchmark folder in `root`: each fixture's mesh as `off/<id>.off`, its ground truth
/// as the one human segmentation `seg/<id>/<id>_0.seg`.
fn lay_out(root: &Path) {
    std::fs::create_dir_all(root.join("off")).unwrap();
    for (id, name) in MODELS {
        let refs = root.join("seg").join(id.to_string());
        std::fs::create_dir_all(&refs).unwrap();
        std::fs::copy(fixture(&format!("{name}.off")), root.join(format!("off/{id}.off")))
            .unwrap();
        std::fs::copy(fixture(&format!("{name}.seg")), refs.join(format!("{id}_0.seg"))).unwrap();
    }
}

#[test]
fn batch_labels_scored_by_the_library_and_by_meshseg_eval_agree() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("psb");
    let out = dir.path().join("segs");
    lay_out(&data);
    run_ok("batch", &[&data.join("off"), &"--out-dir", &out]);

    let psb = PsbDataset::open(&data).unwrap();
    assert_eq!(psb.models(), MODELS.map(|(id, _)| id));
    for (id, name) in MODELS {
        let model = psb.load_model(id).unwrap();
        let nf = model.mesh.num_faces();
        let seg_path = out.join(format!("{id}.seg"));
        let labels = read_seg(&seg_path, Some(nf)).unwrap();
        // The command line's labels are the library's.
        let mesh = read_mesh(psb.mesh_path(id)).unwrap();
        assert_eq!(
            labels,
            segment(&mesh, &Params::DEFAULT).unwrap().labels,
            "{name}"
        );

        // The library's scores, by the benchmark's protocol.
        let em = EvalMesh::new(&model.mesh, &model.topology).unwrap();
        let seg = em.prepare_normalized(&labels).unwrap();
        let refs: Vec<_> = model
            .references
            .iter()
            .map(|(_, l)| em.prepare(l).unwrap())
            .collect();
        assert_eq!(refs.len(), 1, "{name}");
        let lib = evaluate_model(&em, &seg, &refs).unwrap().mean;
        assert!(lib.ri < 0.05, "{name}: RI error {}", lib.ri);

        // The command line's, on the files of the round trip.
        let ref_path = &model.references[0].0;
        let o = run_ok("eval", &[&psb.mesh_path(id), &seg_path, ref_path, &"--json"]);
        let v: Value = serde_json::from_slice(&o.stdout).unwrap();
        for m in Metric::ALL {
            let cli = &v["mean"][m.key()];
            match lib.get(m) {
                Some(x) => assert_eq!(cli.as_f64(), Some(x), "{name}: {}", m.key()),
                None => assert!(cli.is_null(), "{name}: {} is {cli}", m.key()),
            }
        }
        eprintln!("{name} (model {id}): RI error {:.4}", lib.ri);
    }
}
