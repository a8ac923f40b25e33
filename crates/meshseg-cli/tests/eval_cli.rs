//! `meshseg eval` end to end: JSON shape, values, normalisation, errors.

mod common;

use common::{Arg, assert_fails_with, run, run_ok, write};
use serde_json::Value;

/// The raised octahedron of benchmark-eval's hand-computed tests: top faces f0..f3, bottom
/// faces f4..f7.
const OFF: &str = "OFF\n6 8 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n0 0 2\n0 0 -1\n\
3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n3 1 0 5\n3 2 1 5\n3 3 2 5\n3 0 3 5\n";

fn seg(labels: &[u32]) -> String {
    labels.iter().map(|l| format!("{l}\n")).collect()
}

fn json(args: &[Arg]) -> Value {
    let mut a: Vec<Arg> = args.to_vec();
    a.push(&"--json");
    let out = run_ok("eval", &a);
    serde_json::from_slice(&out.stdout).unwrap()
}

const KEYS: [&str; 9] = ["cd", "hd", "rm", "rf", "ri", "gce", "lce", "gcef", "lcef"];

#[test]
fn json_shape_and_values() {
    let d = tempfile::tempdir().unwrap();
    let mesh = write(d.path(), "m.off", OFF);
    let s1 = write(d.path(), "s1.seg", &seg(&[0, 0, 0, 0, 1, 1, 1, 1]));
    let s2 = write(d.path(), "s2.seg", &seg(&[0, 0, 1, 1, 0, 2, 2, 2]));
    let one = write(d.path(), "one.seg", &seg(&[4; 8]));
    let v = json(&[&mesh, &s1, &s2, &one]);
    assert_eq!(v["mesh"], mesh.display().to_string());
    assert_eq!(v["segmentation"], s1.display().to_string());
    let per = v["per_reference"].as_array().unwrap();
    assert_eq!(per.len(), 2);
    assert_eq!(per[0]["reference"], s2.display().to_string());
    for r in per {
        for k in KEYS {
            assert!(r.get(k).is_some(), "missing {k}");
        }
        assert_eq!(r.as_object().unwrap().len(), 10);
    }
    // Hand-computed (see benchmark-eval's tests): 9 of the pairs disagree, over 8 · 3.
    assert_eq!(per[0]["ri"].as_f64().unwrap(), 9.0 / 24.0);
    assert!((per[0]["hd"].as_f64().unwrap() - 0.25).abs() < 1e-12);
    assert!(per[0]["cd"].as_f64().unwrap() > 0.0);
    // Against one segment: no cut, CD is null; RI = (12 + 28 - 2·12) / 24 = 16 / 24.
    assert!(per[1]["cd"].is_null());
    assert_eq!(per[1]["ri"].as_f64().unwrap(), 16.0 / 24.0);
    // The mean: CD over the reference where it is defined.
    let mean = &v["mean"];
    assert_eq!(mean.as_object().unwrap().len(), 9);
    assert_eq!(mean["cd"], per[0]["cd"]);
    assert_eq!(
        mean["ri"].as_f64().unwrap(),
        (9.0 / 24.0 + 16.0 / 24.0) / 2.0
    );
}

#[test]
fn normalisation_unless_raw() {
    let d = tempfile::tempdir().unwrap();
    let mesh = write(d.path(), "m.off", OFF);
    // Alternating labels: each label is two edge-disconnected pairs of faces.
    let alt = write(d.path(), "alt.seg", &seg(&[0, 1, 0, 1, 0, 1, 0, 1]));
    let v = json(&[&mesh, &alt, &alt]);
    // Normalised (4 segments) against the raw reference (2 segments): 8 pairs of 24 differ.
    assert_eq!(v["mean"]["ri"].as_f64().unwrap(), 8.0 / 24.0);
    let raw = json(&[&mesh, &alt, &alt, &"--raw"]);
    assert_eq!(raw["mean"]["ri"].as_f64().unwrap(), 0.0);
    // Folders of references are expanded.
    std::fs::create_dir(d.path().join("refs")).unwrap();
    write(&d.path().join("refs"), "a.seg", &seg(&[0; 8]));
    write(&d.path().join("refs"), "b.seg", &seg(&[1; 8]));
    let f = json(&[&mesh, &alt, &d.path().join("refs")]);
    assert_eq!(f["per_reference"].as_array().unwrap().len(), 2);
}

#[test]
fn text_output_has_ten_digits() {
    let d = tempfile::tempdir().unwrap();
    let mesh = write(d.path(), "m.off", OFF);
    let s1 = write(d.path(), "s1.seg", &seg(&[0, 0, 0, 0, 1, 1, 1, 1]));
    let s2 = write(d.path(), "s2.seg", &seg(&[0, 0, 1, 1, 0, 2, 2, 2]));
    let out = run_ok("eval", &[&mesh, &s1, &s2]);
    let text = String::from_utf8(out.stdout).unwrap();
    // RI = 0.375 printed with 10 significant digits.
    assert!(text.contains("0.3750000000"), "{text}");
    assert!(text.lines().any(|l| l.starts_with("mean")), "{text}");
}

/// `meshseg eval` fails, prints nothing on stdout, and names every one of `needles`.
fn fails_with(args: &[Arg], needles: &[&str]) {
    let out = run("eval", args);
    assert_fails_with(&out, needles);
    assert!(out.stdout.is_empty());
}

#[test]
fn bad_input() {
    let d = tempfile::tempdir().unwrap();
    let mesh = write(d.path(), "m.off", OFF);
    let good = write(d.path(), "good.seg", &seg(&[0; 8]));
    let short = write(d.path(), "short.seg", &seg(&[0; 7]));
    fails_with(
        &[&mesh, &short, &good],
        &["short.seg", "7 labels", "8 faces"],
    );
    fails_with(
        &[&mesh, &good, &short],
        &["short.seg", "7 labels", "8 faces"],
    );
    let neg = write(d.path(), "neg.seg", "0\n0\n-3\n0\n0\n0\n0\n0\n");
    fails_with(&[&mesh, &neg, &good], &["neg.seg", "line 3", "-3"]);
    let word = write(d.path(), "word.seg", "0\n0\n0\n0\nfour\n0\n0\n0\n");
    fails_with(&[&mesh, &good, &word], &["word.seg", "line 5"]);
    fails_with(
        &[&mesh, &good, &d.path().join("nowhere")],
        &["nowhere", "no such"],
    );
    std::fs::create_dir(d.path().join("empty")).unwrap();
    fails_with(
        &[&mesh, &good, &d.path().join("empty")],
        &["empty", "no .seg"],
    );
    // No reference at all is a usage error.
    fails_with(&[&mesh, &good], &["REF"]);
}
