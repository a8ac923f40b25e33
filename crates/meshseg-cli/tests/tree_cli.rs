//! `--parts N` and `--tree FILE.json` end to end: the tree file's schema, exact nested counts
//! written by `segment` and `batch`, the automatic count equal to the plain run, bad counts
//! refused before anything is written.

mod common;

use std::collections::{BTreeMap, BTreeSet};

use common::{Arg, assert_fails_with, fixture, run, run_ok, stderr};

fn read_labels(path: &std::path::Path) -> Vec<u32> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| l.trim().parse().unwrap())
        .collect()
}

#[test]
fn the_tree_file_and_every_count_it_holds() {
    let dir = tempfile::tempdir().unwrap();
    let (auto, tree) = (dir.path().join("auto.seg"), dir.path().join("tree.json"));
    run_ok(
        "segment",
        &[&fixture("arm.off"), &"-o", &auto, &"--tree", &tree],
    );
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&tree).unwrap()).unwrap();
    let nodes = report["nodes"].as_array().unwrap();
    let (lo, auto_parts, hi) = (
        report["min_parts"].as_u64().unwrap() as usize,
        report["auto_parts"].as_u64().unwrap() as usize,
        report["max_parts"].as_u64().unwrap() as usize,
    );
    assert!(lo <= auto_parts && auto_parts <= hi && lo >= 1);
    assert_eq!(
        report["faces"].as_u64().unwrap() as usize,
        read_labels(&auto).len()
    );
    let kinds = [
        "body", "feature", "ring", "outer", "handle", "crease", "axis",
    ];
    for (i, n) in nodes.iter().enumerate() {
        assert_eq!(n["id"].as_u64().unwrap() as usize, i);
        assert!(kinds.contains(&n["kind"].as_str().unwrap()), "{n}");
        assert!(n["score"].is_f64() && n["faces"].is_u64() && n["area"].is_f64());
        let area = n["area"].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&area), "{n}");
        match n["parent"].as_u64() {
            None => assert_eq!(n["kind"], "body", "a root is a body: {n}"),
            Some(p) => assert!((p as usize) < nodes.len()),
        }
        // A node with a label is in the automatic labelling; one without says why not.
        assert_eq!(n["label"].is_null(), !n["reason"].is_null(), "{n}");
        assert!(n["level"].is_null() || n["level"].as_u64().unwrap() as usize <= hi);
        assert!(n["children"].is_array());
    }
    let mut previous: Option<Vec<u32>> = None;
    for n in lo..=hi {
        let out = dir.path().join(format!("{n}.seg"));
        run_ok(
            "segment",
            &[&fixture("arm.off"), &"-o", &out, &"--parts", &n.to_string()],
        );
        let labels = read_labels(&out);
        assert_eq!(labels.iter().collect::<BTreeSet<_>>().len(), n);
        if let Some(p) = &previous {
            let mut into = BTreeMap::new();
            for (&c, &f) in p.iter().zip(&labels) {
                assert_eq!(
                    *into.entry(f).or_insert(c),
                    c,
                    "{n} parts nest in {}",
                    n - 1
                );
            }
        }
        if n == auto_parts {
            assert_eq!(std::fs::read(&out).unwrap(), std::fs::read(&auto).unwrap());
        }
        previous = Some(labels);
    }
    // More than the tree holds: all it holds, with a warning that says how many.
    let over = dir.path().join("over.seg");
    let r = run_ok(
        "segment",
        &[
            &fixture("arm.off"),
            &"-o",
            &over,
            &"--parts",
            &(hi + 3).to_string(),
        ],
    );
    assert!(
        stderr(&r).contains(&format!("holds {lo} to {hi} segments")),
        "{}",
        stderr(&r)
    );
    assert_eq!(read_labels(&over).iter().collect::<BTreeSet<_>>().len(), hi);
}

#[test]
fn bad_part_counts_are_refused_and_write_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.seg");
    for bad in ["0", "two", "-3", "2.5", ""] {
        let r = run(
            "segment",
            &[&fixture("mug.off"), &"-o", &out, &"--parts", &bad],
        );
        assert_fails_with(&r, &["--parts"]);
        assert!(!out.exists(), "--parts {bad:?} wrote {}", out.display());
    }
    let r = run(
        "batch",
        &[
            &fixture("mug.off"),
            &"--out-dir",
            &dir.path().join("b"),
            &"--parts",
            &"0",
        ],
    );
    assert_fails_with(&r, &["at least 1"]);
    assert!(!dir.path().join("b").exists());
}

#[test]
fn batch_writes_the_counts_and_trees_segment_writes() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    run_ok(
        "batch",
        &[
            &fixture("arm.off"),
            &fixture("mug.off"),
            &"--out-dir",
            &out,
            &"--parts",
            &"3",
            &"--tree",
        ],
    );
    for stem in ["arm", "mug"] {
        let single = dir.path().join(format!("{stem}.seg"));
        let tree = dir.path().join(format!("{stem}.json"));
        run_ok(
            "segment",
            &[
                &fixture(&format!("{stem}.off")),
                &"-o",
                &single,
                &"--parts",
                &"3",
                &"--tree",
                &tree,
            ],
        );
        assert_eq!(
            std::fs::read(out.join(format!("{stem}.seg"))).unwrap(),
            std::fs::read(&single).unwrap()
        );
        let a: serde_json::Value =
            serde_json::from_slice(&std::fs::read(out.join(format!("{stem}.tree.json"))).unwrap())
                .unwrap();
        let b: serde_json::Value = serde_json::from_slice(&std::fs::read(&tree).unwrap()).unwrap();
        assert_eq!(a["nodes"], b["nodes"]);
    }
}

/// The segment count of the cut at salience `t` by the rule, from a `--tree` report: the
/// roots, then in level order every node of salience at least `t` whose parent is in.
fn salience_count(nodes: &[serde_json::Value], t: f64) -> usize {
    let mut by_level: Vec<&serde_json::Value> =
        nodes.iter().filter(|n| n["level"].is_u64()).collect();
    by_level.sort_by_key(|n| n["level"].as_u64().unwrap());
    let mut inside = vec![false; nodes.len()];
    for n in by_level {
        let id = n["id"].as_u64().unwrap() as usize;
        inside[id] = match n["parent"].as_u64() {
            None => true,
            Some(p) => inside[p as usize] && n["salience"].as_f64().unwrap() >= t,
        };
    }
    inside.iter().filter(|&&x| x).count()
}

#[test]
fn a_salience_cut_writes_the_parts_at_or_above_it_and_batch_the_same() {
    let dir = tempfile::tempdir().unwrap();
    let tree = dir.path().join("tree.json");
    run_ok("segment", &[&fixture("arm.off"), &"--tree", &tree]);
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&tree).unwrap()).unwrap();
    let nodes = report["nodes"].as_array().unwrap();
    let (lo, hi) = (
        report["min_parts"].as_u64().unwrap() as usize,
        report["max_parts"].as_u64().unwrap() as usize,
    );
    let mut ts: Vec<f64> = nodes
        .iter()
        .filter(|n| n["parent"].is_u64())
        .map(|n| n["salience"].as_f64().unwrap())
        .collect();
    assert!(ts.iter().all(|t| (0.0..1.0).contains(t)), "{ts:?}");
    assert!(ts.iter().any(|&t| t > 0.0), "{ts:?}");
    ts.extend([0.0, 1.0]);
    ts.sort_by(|a, b| b.total_cmp(a));
    ts.dedup();
    let mut previous: Option<Vec<u32>> = None;
    for t in ts {
        let out = dir.path().join("cut.seg");
        run_ok(
            "segment",
            &[
                &fixture("arm.off"),
                &"-o",
                &out,
                &"--salience",
                &t.to_string(),
            ],
        );
        let labels = read_labels(&out);
        let n = labels.iter().collect::<BTreeSet<_>>().len();
        assert_eq!(n, salience_count(nodes, t), "at {t}");
        if t == 0.0 {
            assert_eq!(n, hi);
        }
        if t == 1.0 {
            assert_eq!(n, lo);
        }
        // A lower threshold refines the labelling of a higher one.
        if let Some(p) = &previous {
            let mut into = BTreeMap::new();
            for (&c, &f) in p.iter().zip(&labels) {
                assert_eq!(*into.entry(f).or_insert(c), c, "{t} nests");
            }
        }
        previous = Some(labels);
    }
    // batch writes what segment writes.
    let t = "0.01";
    let single = dir.path().join("single.seg");
    run_ok(
        "segment",
        &[&fixture("arm.off"), &"-o", &single, &"--salience", &t],
    );
    let out = dir.path().join("b");
    run_ok(
        "batch",
        &[&fixture("arm.off"), &"--out-dir", &out, &"--salience", &t],
    );
    assert_eq!(
        std::fs::read(out.join("arm.seg")).unwrap(),
        std::fs::read(&single).unwrap()
    );
    // Not a number, or with --parts: refused, nothing written.
    let bad = dir.path().join("bad.seg");
    let arm = fixture("arm.off");
    for args in [
        vec!["--salience", "abc"],
        vec!["--salience", "inf"],
        vec!["--salience", "0.01", "--parts", "2"],
    ] {
        let mut all: Vec<Arg> = vec![&arm, &"-o", &bad];
        all.extend(args.iter().map(|a| a as Arg));
        let r = run("segment", &all);
        assert_fails_with(&r, &["--salience"]);
        assert!(!bad.exists(), "{args:?} wrote {}", bad.display());
    }
}
