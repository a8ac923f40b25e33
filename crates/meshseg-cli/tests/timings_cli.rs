//! The stage timings of `meshseg segment --json` and `--explain`: every stage reported, marked
//! as not deterministic, and kept out of the labels.

mod common;

use common::*;

const STAGES: [&str; 14] = [
    "read",
    "topology",
    "sheets",
    "features",
    "solver",
    "global",
    "handles",
    "creases",
    "marches",
    "marches_summed",
    "labels",
    "tidy",
    "tree",
    "total",
];

#[test]
fn json_and_explain_report_every_stage_s_time_apart_from_the_labels() {
    let dir = tempfile::tempdir().unwrap();
    let mug = fixture("mug.off");
    let (seg, explain) = (dir.path().join("mug.seg"), dir.path().join("mug.json"));
    let out = run_ok(
        "segment",
        &[&mug, &"-o", &seg, &"--explain", &explain, &"--json"],
    );
    let summary: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let t = &summary["timings"];
    assert_eq!(t["deterministic"], false, "{t}");
    for s in STAGES {
        let x = t[s].as_f64().unwrap_or_else(|| panic!("no {s} in {t}"));
        assert!(x.is_finite() && x >= 0.0, "{s}: {x}");
    }
    let total = t["total"].as_f64().unwrap();
    // The stages run one after the other (the global stages and the solver side by side).
    let serial: f64 = [
        "topology", "sheets", "global", "handles", "creases", "marches", "labels",
    ]
    .iter()
    .map(|s| t[*s].as_f64().unwrap())
    .sum();
    assert!(serial <= total * 1.0001 + 1e-6, "{serial} > {total}");
    assert!(t["marches"].as_f64().unwrap() > 0.0, "{t}");
    assert!(total <= summary["seconds"].as_f64().unwrap());
    // The explain report carries the same stages under its own key.
    let ex: serde_json::Value = serde_json::from_slice(&std::fs::read(&explain).unwrap()).unwrap();
    for s in &STAGES[1..] {
        assert!(ex["timings"][s].is_number(), "no {s} in the explain report");
    }
    // The labels are the library's (no time in them).
    let mesh = meshseg::mesh::read_mesh(&mug).unwrap();
    let expected = meshseg::segment(&mesh, &meshseg::Params::DEFAULT)
        .unwrap()
        .labels;
    assert_eq!(meshseg::mesh::read_seg(&seg, None).unwrap(), expected);
}
