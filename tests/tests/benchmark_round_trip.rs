//! The benchmark round trip: fixtures laid out as the Princeton Segmentation Benchmark's flat
//! folder (`off/<id>.off`, `seg/<id>/<id>_<k>.seg`), segmented by `meshseg batch`, the `.seg`
//! files it wrote read back and scored by the library (`benchmark_eval`, through the folder
//! as `PsbDataset` lists it) and by `meshseg eval --json`. Both give the same scores to the
//! bit, the labels are those of `meshseg::segment`, and each fixture's Rand Index error
//! against its ground truth is under 0.05.

use std::collections::BTreeMap;
use std::path::Path;

use meshseg::mesh::{read_mesh, read_seg};
use meshseg::{Params, segment};
use meshseg_benchmark_eval::{EvalMesh, Metric, PsbDataset, evaluate_model};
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
        std::fs::copy(
            fixture(&format!("{name}.off")),
            root.join(format!("off/{id}.off")),
        )
        .unwrap();
        std::fs::copy(
            fixture(&format!("{name}.seg")),
            refs.join(format!("{id}_0.seg")),
        )
        .unwrap();
    }
}

/// The `"mean"` object of `meshseg eval --json`'s pretty-printed output, each number parsed
/// from its text by the standard library's correctly rounded parser (serde_json's default
/// parser may be a unit in the last place off, so `Value::as_f64` cannot compare bits).
fn mean_numbers(stdout: &str) -> BTreeMap<String, Option<f64>> {
    let start = stdout.find("\"mean\": {").expect("a mean object");
    let body = &stdout[start..];
    let body = &body[..body.find('}').expect("the end of the mean object")];
    body.lines()
        .skip(1)
        .filter_map(|l| {
            let (k, v) = l.trim().trim_end_matches(',').split_once(": ")?;
            let v = (v != "null").then(|| v.parse::<f64>().unwrap());
            Some((k.trim_matches('"').to_string(), v))
        })
        .collect()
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
        let o = run_ok(
            "eval",
            &[&psb.mesh_path(id), &seg_path, ref_path, &"--json"],
        );
        let text = String::from_utf8(o.stdout).unwrap();
        let v: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(v["per_reference"].as_array().unwrap().len(), 1, "{name}");
        let cli = mean_numbers(&text);
        assert_eq!(cli.len(), Metric::ALL.len(), "{name}: {cli:?}");
        for m in Metric::ALL {
            assert_eq!(
                cli[m.key()].map(f64::to_bits),
                lib.get(m).map(f64::to_bits),
                "{name}: {} (command line {:?}, library {:?})",
                m.key(),
                cli[m.key()],
                lib.get(m)
            );
        }
        eprintln!("{name} (model {id}): RI error {:.4}", lib.ri);
    }
}
