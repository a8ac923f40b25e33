//! bench-psb on a tiny synthetic benchmark folder.

use std::path::Path;

use indicatif::ProgressBar;
use meshseg_benchmark_eval::PsbDataset;
use serde_json::Value;

use super::output::{self, RunInfo};
use super::parse_ids;
use super::runner::{self, BenchResults};

/// The raised octahedron (8 faces) of benchmark-eval's hand-computed tests.
const OFF: &str = "OFF\n6 8 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n0 0 2\n0 0 -1\n\
3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n3 1 0 5\n3 2 1 5\n3 3 2 5\n3 0 3 5\n";
const TOP_BOTTOM: [u32; 8] = [0, 0, 0, 0, 1, 1, 1, 1];
const THREE: [u32; 8] = [0, 0, 1, 1, 0, 2, 2, 2];

fn seg(labels: &[u32]) -> String {
    labels.iter().map(|l| format!("{l}\n")).collect()
}

/// Models 1 (Human) and 21 (Cup), each with the two labellings as human segmentations.
fn dataset(dir: &Path) -> PsbDataset {
    std::fs::create_dir_all(dir.join("off")).unwrap();
    for id in [1, 21] {
        std::fs::write(dir.join(format!("off/{id}.off")), OFF).unwrap();
        let s = dir.join(format!("seg/{id}"));
        std::fs::create_dir_all(&s).unwrap();
        std::fs::write(s.join(format!("{id}_0.seg")), seg(&TOP_BOTTOM)).unwrap();
        std::fs::write(s.join(format!("{id}_1.seg")), seg(&THREE)).unwrap();
    }
    PsbDataset::open(dir).unwrap()
}

fn info() -> RunInfo {
    RunInfo {
        host: "test".into(),
        git_revision: "abc".into(),
    }
}

fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

/// The summary without the fields that legitimately change between runs.
fn stable(r: &BenchResults) -> String {
    let mut v = output::summary_json(r, &info());
    let o = v.as_object_mut().unwrap();
    o.remove("seconds");
    o.remove("threads");
    serde_json::to_string(&v).unwrap()
}

#[test]
fn none_baseline_scores_and_summary() {
    let d = tempfile::tempdir().unwrap();
    let data = dataset(d.path());
    let pb = ProgressBar::hidden();
    let r = runner::run_none_baseline(&data, data.models(), &pb).unwrap();
    assert_eq!(r.method, "none");
    assert_eq!(r.models.len(), 2);
    // One segment against top/bottom: 16 of 24 (integer-division denominator 8 · 3); against
    // the three-part labelling ΣP(c) = 3 + 1 + 3 = 7 pairs are together, so 28 − 7 = 21 pairs
    // differ: 21 / 24. Mean over the two references: (16 + 21) / 48.
    assert_eq!(r.models[0].scores.ri, (16.0 / 24.0 + 21.0 / 24.0) / 2.0);
    assert_eq!(r.models[0].scores.cd, None);
    assert_eq!(r.models[0].segments, 1.0);
    assert_eq!(r.overall.ri, r.models[0].scores.ri);

    let v = output::summary_json(&r, &info());
    let o = v.as_object().unwrap();
    let keys: Vec<&str> = o.keys().map(String::as_str).collect();
    assert_eq!(
        keys,
        [
            "categories",
            "data",
            "git_revision",
            "host",
            "method",
            "models",
            "overall",
            "per_model",
            "seconds",
            "threads"
        ]
    );
    assert_eq!(o["models"], 2);
    assert_eq!(o["method"], "none");
    assert!(o["overall"]["cd"].is_null());
    assert_eq!(o["categories"]["Human"]["models"], 1);
    assert_eq!(o["categories"]["Cup"]["models"], 1);
    assert_eq!(o["per_model"]["21"]["ri"].as_f64().unwrap(), r.overall.ri);
    let per: Vec<&str> = o["per_model"]["1"]
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(
        per,
        ["cd", "gce", "gcef", "hd", "lce", "lcef", "rf", "ri", "rm"]
    );

    // The printed table: the overall row's RI column holds the mean computed above,
    // 37 / 48 = 0.7708, and each category's row its model's (the same mesh and references).
    let text = output::table(&r);
    let header: Vec<&str> = text.lines().nth(1).unwrap().split_whitespace().collect();
    let ri = header.iter().position(|&h| h == "RI").unwrap();
    let cell = |name: &str| {
        let line = text
            .lines()
            .find(|l| l.split_whitespace().next() == Some(name))
            .unwrap_or_else(|| panic!("no {name} row in\n{text}"));
        line.split_whitespace().nth(ri).unwrap().to_owned()
    };
    assert_eq!(cell("overall"), "0.7708", "{text}");
    assert_eq!(cell("Human"), "0.7708", "{text}");
    assert_eq!(cell("Cup"), "0.7708", "{text}");
    let out = d.path().join("out");
    let written = output::write_outputs(&r, &info(), &out).unwrap();
    assert_eq!(written.len(), 4);
    let text = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert_eq!(text, serde_json::to_string_pretty(&v).unwrap() + "\n");
    let back: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(back["overall"]["rm"], 0.0);
    let csv = std::fs::read_to_string(out.join("per_model.csv")).unwrap();
    assert_eq!(csv.lines().count(), 3);
    assert!(csv.lines().nth(1).unwrap().starts_with("1,Human,8,2,1,"));
}

#[test]
fn human_baseline_is_symmetric_and_deterministic() {
    let d = tempfile::tempdir().unwrap();
    let data = dataset(d.path());
    let pb = ProgressBar::hidden();
    let one = in_pool(1, || {
        runner::run_human_baseline(&data, data.models(), &pb).unwrap()
    });
    let two = in_pool(2, || {
        runner::run_human_baseline(&data, data.models(), &pb).unwrap()
    });
    assert_eq!(stable(&one), stable(&two));
    // Two humans: each against the other, so the mean has Rm = Rf and RI = 9/24 (the
    // hand-computed value of benchmark-eval's tests).
    let s = one.models[0].scores;
    assert_eq!(s.ri, 9.0 / 24.0);
    assert!((s.rm - s.rf).abs() < 1e-15);
    assert!((s.hd - 0.25).abs() < 1e-12);
    assert_eq!(one.models[0].segments, 2.5);
}

#[test]
fn seg_dir_and_errors() {
    let d = tempfile::tempdir().unwrap();
    let data = dataset(d.path());
    let pb = ProgressBar::hidden();
    let segs = d.path().join("mine");
    std::fs::create_dir_all(&segs).unwrap();
    // Only model 21 has a segmentation: only it is evaluated. It equals human 1.
    std::fs::write(segs.join("21.seg"), seg(&THREE)).unwrap();
    let r = runner::run_seg_dir(&data, data.models(), &segs, "mine", &pb).unwrap();
    assert_eq!(r.models.len(), 1);
    assert_eq!(r.models[0].id, 21);
    assert_eq!(r.categories.len(), 1);
    assert_eq!(r.models[0].per_reference[1].ri, 0.0);
    assert_eq!(r.models[0].per_reference[0].ri, 9.0 / 24.0);

    std::fs::write(segs.join("1.seg"), seg(&[0; 5])).unwrap();
    let e = format!(
        "{:#}",
        runner::run_seg_dir(&data, data.models(), &segs, "mine", &pb).unwrap_err()
    );
    assert!(
        e.contains("model 1") && e.contains("1.seg") && e.contains("5 labels"),
        "{e}"
    );
    std::fs::write(segs.join("1.seg"), "0\n0\nx\n0\n0\n0\n0\n0\n").unwrap();
    let e = format!(
        "{:#}",
        runner::run_seg_dir(&data, data.models(), &segs, "mine", &pb).unwrap_err()
    );
    assert!(e.contains("line 3"), "{e}");

    let e = runner::run_seg_dir(&data, data.models(), &d.path().join("nope"), "x", &pb)
        .unwrap_err()
        .to_string();
    assert!(e.contains("nope"), "{e}");

    std::fs::remove_dir_all(d.path().join("seg/21")).unwrap();
    let e = format!(
        "{:#}",
        runner::run_human_baseline(&data, data.models(), &pb).unwrap_err()
    );
    assert!(
        e.contains("model 21") && e.contains("seg/21") && e.contains("does not exist"),
        "{e}"
    );
}

#[test]
fn segmenter_closure_is_timed_and_checked() {
    let d = tempfile::tempdir().unwrap();
    let data = dataset(d.path());
    let pb = ProgressBar::hidden();
    let r = runner::run_segmenter(&data, &[1], "top-bottom", &pb, |mesh| {
        assert_eq!(mesh.num_faces(), 8);
        Ok(TOP_BOTTOM.to_vec())
    })
    .unwrap();
    assert_eq!(r.method, "top-bottom");
    assert_eq!(r.models[0].per_reference[0].ri, 0.0);
    assert!(r.models[0].segment_seconds >= 0.0);
    let e = format!(
        "{:#}",
        runner::run_segmenter(&data, &[1], "bad", &pb, |_| Ok(vec![0; 3])).unwrap_err()
    );
    assert!(e.contains("model 1") && e.contains("3 labels"), "{e}");
}

#[test]
fn model_lists() {
    assert_eq!(parse_ids("3,1-2, 10").unwrap(), [1, 2, 3, 10]);
    assert!(parse_ids("5-2").is_err());
    assert!(parse_ids("a").is_err());
}

#[test]
fn halves_split_every_category_by_id() {
    let s = |ri: f64| meshseg_benchmark_eval::Scores {
        cd: None,
        hd: 0.0,
        rm: 0.0,
        rf: 0.0,
        ri,
        gce: 0.0,
        lce: 0.0,
        gcef: 0.0,
        lcef: 0.0,
    };
    // Human 1, 2, 3 and Cup 21, 22, in no particular order: half 1 holds 1, 2 and 21.
    let per = [
        (22, s(0.5)),
        (3, s(0.4)),
        (1, s(0.1)),
        (21, s(0.3)),
        (2, s(0.2)),
    ];
    let [(na, a), (nb, b)] = runner::halves(&per).unwrap();
    assert_eq!((na, nb), (3, 2));
    assert!((a.ri - 0.2).abs() < 1e-12, "{}", a.ri);
    assert!((b.ri - 0.45).abs() < 1e-12, "{}", b.ri);
    // A category with one model cannot be split.
    assert_eq!(
        runner::halves(&[(1, s(0.1)), (2, s(0.2)), (21, s(0.3))]),
        None
    );
}

#[test]
fn bench_psb_runs_on_the_distributed_archive_layout() {
    // `data/off/<id>.off` and `data/seg/Benchmark/<id>/<id>_<k>.seg`, from two committed
    // fixtures (the stick figure as a Human, the mug as a Cup) with their ground truth as the
    // one human segmentation.
    let d = tempfile::tempdir().unwrap();
    let data = d.path().join("data");
    for (id, name) in [(1, "stick"), (21, "mug")] {
        let seg = data.join(format!("seg/Benchmark/{id}"));
        std::fs::create_dir_all(&seg).unwrap();
        std::fs::create_dir_all(data.join("off")).unwrap();
        std::fs::copy(
            test_meshes::fixture(&format!("{name}.off")),
            data.join(format!("off/{id}.off")),
        )
        .unwrap();
        std::fs::copy(
            test_meshes::fixture(&format!("{name}.seg")),
            seg.join(format!("{id}_0.seg")),
        )
        .unwrap();
    }
    // The whole command, as `cargo xtask bench-psb --data DIR --baseline none` runs it.
    let out = d.path().join("out");
    super::run(super::Args {
        data: Some(d.path().to_path_buf()),
        segs: None,
        coseg: None,
        baseline: Some(super::Baseline::None),
        preset: None,
        without: Vec::new(),
        with: Vec::new(),
        coarse: None,
        out: Some(out.clone()),
        models: None,
        name: None,
        quiet: true,
        no_report: true,
        parts: None,
        salience: Vec::new(),
        salience_of: Default::default(),
        salience_skip: Vec::new(),
    })
    .unwrap();
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["models"], 2);
    assert_eq!(summary["categories"]["Human"]["models"], 1);
    assert_eq!(summary["categories"]["Cup"]["models"], 1);
    // Each model was scored against its ground truth: one segment is not the stick figure's
    // or the mug's parts, so both RI errors are above 0.
    for id in ["1", "21"] {
        let ri = summary["per_model"][id]["ri"].as_f64().unwrap();
        assert!(ri > 0.0 && ri < 1.0, "model {id}: {ri}");
    }
}

/// `--coarse`: the mug fixture segmented on a simplification to a third of its faces, the
/// labels carried back to its own faces, still matches its ground truth (the handle is found
/// on the coarse mesh too), and the run is named after the face count.
#[test]
fn the_coarse_mode_scores_on_the_original_faces() {
    let d = tempfile::tempdir().unwrap();
    let seg = d.path().join("seg/Benchmark/21");
    std::fs::create_dir_all(&seg).unwrap();
    std::fs::create_dir_all(d.path().join("off")).unwrap();
    std::fs::copy(test_meshes::fixture("mug.off"), d.path().join("off/21.off")).unwrap();
    std::fs::copy(test_meshes::fixture("mug.seg"), seg.join("21_0.seg")).unwrap();
    let data = PsbDataset::open(d.path()).unwrap();
    let faces = data.load_model(21).unwrap().mesh.num_faces();
    let pb = super::progress_bar(true);
    let r = super::method::run_preset(
        &data,
        &[21],
        super::method::Preset::Default,
        &[],
        Some(faces / 3),
        &pb,
    )
    .unwrap();
    assert_eq!(
        r.method,
        format!("marching-plane-default at {} faces", faces / 3)
    );
    let model = &r.models[0];
    assert_eq!(model.labels.as_ref().unwrap().len(), faces);
    assert!(model.segments >= 2.0, "{} segments", model.segments);
    assert!(model.scores.ri < 0.1, "RI error {:.4}", model.scores.ri);
}

/// The mode and its tie rule, and the count each protocol gives each reference, on hand-made
/// counts: models 1 and 2 (Human) and 21 (Cup).
#[test]
fn each_protocol_sets_the_counts_of_chen_et_al() {
    use super::parts::{Protocol, mode, requested_counts};
    assert_eq!(mode([3, 4, 4, 5]), Some(4));
    // 3 and 5 twice each: the smaller wins, whatever the order.
    assert_eq!(mode([5, 3, 5, 3, 4]), Some(3));
    assert_eq!(mode([7]), Some(7));
    assert_eq!(mode(std::iter::empty()), None);

    let counts: std::collections::BTreeMap<u32, Vec<usize>> = [
        (1, vec![3, 4, 4, 5]),
        (2, vec![5, 3, 3, 5]),
        (21, vec![2, 7, 2]),
    ]
    .into_iter()
    .collect();
    let asked = |p| requested_counts(p, &counts);
    assert_eq!(asked(Protocol::Segmentation), counts);
    let by_model = asked(Protocol::Model);
    assert_eq!(by_model[&1], [4; 4]);
    assert_eq!(by_model[&2], [3; 4], "a tie of 3 and 5 goes to 3");
    assert_eq!(by_model[&21], [2; 3]);
    // Human: 3 three times, 4 twice, 5 three times: 3. Cup: 2.
    let by_category = asked(Protocol::Category);
    assert_eq!(by_category[&1], [3; 4]);
    assert_eq!(by_category[&2], [3; 4]);
    assert_eq!(by_category[&21], [2; 3]);
    // All eleven: 3 three times, 5 three times, 2 and 4 twice, 7 once: 3 for the Cup too.
    let by_dataset = asked(Protocol::Dataset);
    assert_eq!(by_dataset[&21], [3; 3]);
    assert_eq!(by_dataset[&2], [3; 4]);
}

/// A human segmentation's count is its number of distinct labels, as the scoring sees it
/// (references are not split into connected components).
#[test]
fn reference_counts_are_distinct_labels_of_the_seg_files() {
    let d = tempfile::tempdir().unwrap();
    let data = dataset(d.path());
    // Labels 0 and 1 alternate around the top: each is two faces meeting at the apex only,
    // so normalisation would make 5 segments of these 3 labels.
    std::fs::write(
        d.path().join("seg/21/21_2.seg"),
        seg(&[0, 1, 0, 1, 9, 9, 9, 9]),
    )
    .unwrap();
    let counts = super::parts::reference_counts(&data, data.models()).unwrap();
    assert_eq!(counts[&1], [2, 3]);
    assert_eq!(counts[&21], [2, 3, 3]);
    let e = format!(
        "{:#}",
        super::parts::reference_counts(&data, &[1, 5]).unwrap_err()
    );
    assert!(e.contains("model 5"), "{e}");
}

/// The runner scores each reference against the labelling of the count its protocol gives it:
/// a hand-made segmenter that returns the top/bottom split for 2 parts and the three-part
/// labelling for 3.
#[test]
fn each_reference_is_scored_at_its_count() {
    use super::parts::{self, Protocol};
    let d = tempfile::tempdir().unwrap();
    let data = dataset(d.path());
    let pb = ProgressBar::hidden();
    let counts = parts::reference_counts(&data, data.models()).unwrap();
    let asked_for = std::sync::Mutex::new(Vec::new());
    let run = |protocol| {
        let requested = parts::requested_counts(protocol, &counts);
        runner::run_segmenter_with_counts(
            &data,
            &[1],
            "told",
            &pb,
            protocol,
            &requested,
            |_, mesh, counts| {
                asked_for.lock().unwrap().push(counts.to_vec());
                assert_eq!(mesh.num_faces(), 8);
                Ok(runner::Cuts {
                    auto: vec![0; 8],
                    labellings: counts
                        .iter()
                        .map(|&n| if n == 2 { TOP_BOTTOM } else { THREE }.to_vec())
                        .collect(),
                })
            },
        )
        .unwrap()
    };
    // Each human's own count: each is scored against itself.
    let r = run(Protocol::Segmentation);
    assert_eq!(asked_for.lock().unwrap().pop().unwrap(), [2, 3]);
    assert_eq!(r.parts, Some(Protocol::Segmentation));
    let m = &r.models[0];
    assert_eq!(m.per_reference[0].ri, 0.0);
    assert_eq!(m.per_reference[1].ri, 0.0);
    let c = m.parts.unwrap();
    assert_eq!((c.requested, c.cut, c.scored), (2.5, 2.5, 2.5));
    assert_eq!((c.auto, c.auto_scored), (1.0, 1.0));
    assert_eq!(m.labels.as_deref(), Some(&TOP_BOTTOM[..]));
    // The model's mode (2 and 3 once each: 2): both against the top/bottom split.
    let r = run(Protocol::Model);
    assert_eq!(asked_for.lock().unwrap().pop().unwrap(), [2]);
    let m = &r.models[0];
    assert_eq!(m.per_reference[0].ri, 0.0);
    assert_eq!(m.per_reference[1].ri, 9.0 / 24.0);
    assert_eq!(m.scores.ri, 9.0 / 48.0);
    assert_eq!(r.overall.ri, 9.0 / 48.0);
    assert_eq!(m.segments, 2.0);

    let text = output::table(&r);
    assert!(text.contains("parts by-model"), "{text}");
    assert!(text.contains("mean part count asked 2.00"), "{text}");
    let v = output::summary_json(&r, &info());
    assert_eq!(v["parts"], "by-model");
    assert_eq!(v["part_counts"]["requested"], 2.0);
    assert_eq!(v["part_counts"]["auto"], 1.0);
    let csv = output::per_model_csv(&r);
    assert!(
        csv.lines()
            .next()
            .unwrap()
            .ends_with(",parts_requested,parts_cut,parts_auto")
    );
    assert!(csv.lines().nth(1).unwrap().ends_with(",2,2,1"), "{csv}");
}

/// The starfish fixture's ground truth (a body and five arms).
fn starfish_truth() -> Vec<u32> {
    meshseg_mesh_core::read_seg(test_meshes::fixture("starfish.seg"), None).unwrap()
}

/// A benchmark folder in `dir` holding the starfish fixture as model 21 (a Cup) with
/// `references` as its human segmentations.
fn starfish_as_cup(dir: &Path, references: &[&[u32]]) -> PsbDataset {
    let s = dir.join("seg/21");
    std::fs::create_dir_all(&s).unwrap();
    std::fs::create_dir_all(dir.join("off")).unwrap();
    std::fs::copy(test_meshes::fixture("starfish.off"), dir.join("off/21.off")).unwrap();
    for (k, r) in references.iter().enumerate() {
        std::fs::write(s.join(format!("21_{k}.seg")), seg(r)).unwrap();
    }
    PsbDataset::open(dir).unwrap()
}

/// `--parts` on the starfish fixture (a body and five arms) as a Cup, with its ground truth
/// (6 segments) and a coarser human segmentation (3: arms 2-5 merged into one label) as
/// references: the method is segmented once and scored at the counts asked for, cut from its
/// part tree.
#[test]
fn bench_psb_with_parts_scores_labellings_cut_to_the_count() {
    use super::method::{Preset, run_preset, run_preset_with_parts};
    use super::parts::Protocol;
    let d = tempfile::tempdir().unwrap();
    let truth = starfish_truth();
    assert_eq!(meshseg_benchmark_eval::compact_labels(&truth).1, 6);
    let coarse: Vec<u32> = truth.iter().map(|&l| l.min(2)).collect();
    let data = starfish_as_cup(d.path(), &[&truth, &coarse]);
    let pb = ProgressBar::hidden();

    // By segmentation: the ground truth at 6 parts, the automatic count here, so it is scored
    // against the automatic labelling; the other at 3.
    let auto = run_preset(&data, &[21], Preset::Default, &[], None, &pb).unwrap();
    assert_eq!(auto.models[0].segments, 6.0);
    let r = run_preset_with_parts(
        &data,
        &[21],
        Preset::Default,
        &[],
        None,
        Protocol::Segmentation,
        &pb,
    )
    .unwrap();
    let m = &r.models[0];
    let c = m.parts.unwrap();
    assert_eq!((c.requested, c.cut, c.auto), (4.5, 4.5, 6.0), "{c:?}");
    assert_eq!(m.per_reference[0], auto.models[0].per_reference[0]);
    assert_ne!(m.per_reference[1], auto.models[0].per_reference[1]);
    assert_eq!(m.labels, auto.models[0].labels);

    // The whole command, by model: 6 and 3 once each, so 3 for both.
    let out = d.path().join("out");
    super::run(super::Args {
        data: Some(d.path().to_path_buf()),
        segs: None,
        coseg: None,
        baseline: None,
        preset: None,
        without: Vec::new(),
        with: Vec::new(),
        coarse: None,
        out: Some(out.clone()),
        models: None,
        name: None,
        quiet: true,
        no_report: true,
        parts: Some(Protocol::Model),
        salience: Vec::new(),
        salience_of: Default::default(),
        salience_skip: Vec::new(),
    })
    .unwrap();
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["parts"], "by-model");
    assert_eq!(summary["method"], "marching-plane-default, parts by-model");
    assert_eq!(summary["part_counts"]["requested"], 3.0);
    assert_eq!(summary["part_counts"]["cut"], 3.0);
    assert_eq!(summary["part_counts"]["auto"], 6.0);
    let csv = std::fs::read_to_string(out.join("per_model.csv")).unwrap();
    assert!(csv.lines().nth(1).unwrap().ends_with(",3,3,6"), "{csv}");
    let md = std::fs::read_to_string(out.join("summary.md")).unwrap();
    assert!(md.contains("parts by-model"), "{md}");
    // Three parts against the three-part human segmentation score differently from six.
    let ri = summary["per_model"]["21"]["ri"].as_f64().unwrap();
    assert_ne!(ri, auto.models[0].scores.ri);
}

/// `--salience` on the starfish fixture as a Cup (its ground truth as the reference): the
/// automatic run is `run_preset`'s, a threshold of 0 cuts every node of the tree, one above
/// every salience the body alone (the None baseline's score), and the sweep table and CSV
/// have a row per run.
#[test]
fn bench_psb_with_salience_scores_each_threshold_as_a_run() {
    use super::method::{Preset, SalienceCut, SalienceOf, run_preset, run_preset_with_salience};
    let d = tempfile::tempdir().unwrap();
    let data = starfish_as_cup(d.path(), &[&starfish_truth()]);
    let pb = ProgressBar::hidden();
    let auto = run_preset(&data, &[21], Preset::Default, &[], None, &pb).unwrap();
    let none = runner::run_none_baseline(&data, &[21], &pb).unwrap();
    let ts = [0.0, 0.01, 1.0];
    let runs = run_preset_with_salience(
        &data,
        &[21],
        Preset::Default,
        &[],
        None,
        &ts,
        &SalienceCut::default(),
        &pb,
    )
    .unwrap();
    assert_eq!(runs.len(), 4);
    assert_eq!(runs[0].method, auto.method);
    assert_eq!(runs[0].models[0].labels, auto.models[0].labels);
    assert_eq!(runs[0].overall.ri, auto.overall.ri);
    assert_eq!(runs[1].method, "marching-plane-default, salience 0");
    // At 0: the tree's most parts, as the library cuts them.
    let mesh = data.load_model(21).unwrap().mesh;
    let seg = meshseg::segment(&mesh, &meshseg::Params::DEFAULT).unwrap();
    let most = seg.labels_with_parts(seg.tree().max_parts());
    assert_eq!(runs[1].models[0].labels.as_ref(), Some(&most));
    assert_eq!(runs[3].models[0].segments, 1.0);
    assert_eq!(runs[3].overall.ri, none.overall.ri);
    // The share of each node instead: at 1.0 still the body alone (no part is the whole mesh).
    let share = SalienceCut {
        of: SalienceOf::Share,
        skip: Vec::new(),
    };
    assert_eq!(share.labels(seg.tree(), 1.0), vec![0; mesh.num_faces()]);
    assert_eq!(share.labels(seg.tree(), 0.0), most);
    let table = super::method::salience_table(&ts, &runs);
    assert_eq!(table.lines().count(), 2 + 4, "{table}");
    assert!(
        table
            .lines()
            .nth(2)
            .unwrap()
            .starts_with("| automatic | 6.00 |"),
        "{table}"
    );
    let csv = super::method::salience_csv(&ts, &runs);
    assert!(
        csv.contains(&format!("1,overall,{}\n", none.overall.ri)),
        "{csv}"
    );
}

/// The octahedron of [`OFF`] as OBJ (1-based corners).
const OBJ: &str = "v 1 0 0\nv 0 1 0\nv -1 0 0\nv 0 -1 0\nv 0 0 2\nv 0 0 -1\n\
f 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\nf 2 1 6\nf 3 2 6\nf 4 3 6\nf 1 4 6\n";
/// A semantic labelling: faces 0 and 6 share label 1 but no edge (two parts once split); the
/// other six faces, label 0, are one edge-connected part.
const SEMANTIC: [u32; 8] = [1, 0, 0, 0, 0, 0, 1, 0];

/// A COSEG folder: `chairs/1`, `chairs/2` labelled [`SEMANTIC`], `vases/1` [`TOP_BOTTOM`].
fn coseg_dataset(dir: &Path) -> meshseg_benchmark_eval::CosegDataset {
    for (set, name, labels) in [
        ("chairs", "1", &SEMANTIC),
        ("chairs", "2", &SEMANTIC),
        ("vases", "1", &TOP_BOTTOM),
    ] {
        std::fs::create_dir_all(dir.join(set)).unwrap();
        std::fs::write(dir.join(format!("{set}/{name}.obj")), OBJ).unwrap();
        std::fs::write(dir.join(format!("{set}/{name}.seg")), seg(labels)).unwrap();
    }
    meshseg_benchmark_eval::CosegDataset::open(dir).unwrap()
}

#[test]
fn coseg_scores_split_references_per_set_and_over_all_shapes() {
    use super::coseg;
    let d = tempfile::tempdir().unwrap();
    let data = coseg_dataset(d.path());
    let pb = ProgressBar::hidden();
    let none = coseg::run(&data, "none", &pb, |m| Ok(vec![0; m.num_faces()])).unwrap();
    // Split, SEMANTIC is three parts of 6, 1 and 1 faces: 15 of the 28 pairs are together,
    // 13 differ from one segment (denominator 8 · 3 = 24). Unsplit it would be 12 / 24.
    assert_eq!(none.shapes[0].reference_segments, 3);
    assert_eq!(none.shapes[0].scores.ri, 13.0 / 24.0);
    assert_eq!(none.shapes[2].scores.ri, 16.0 / 24.0);
    assert_eq!(
        none.sets
            .iter()
            .map(|(n, k, s)| (n.as_str(), *k, s.ri))
            .collect::<Vec<_>>(),
        [("chairs", 2, 13.0 / 24.0), ("vases", 1, 16.0 / 24.0)]
    );
    // Overall: the mean over the shapes, not over the sets.
    assert_eq!(none.overall.ri, (13.0 + 13.0 + 16.0) / 3.0 / 24.0);

    // The method's labels are normalised: label 5 on faces 0 and 6 is two segments, so this
    // labelling is the split reference itself.
    let exact = coseg::run(&data, "exact", &pb, |m| {
        Ok(if m.num_faces() == 8 {
            vec![5, 0, 0, 0, 0, 0, 5, 0]
        } else {
            unreachable!()
        })
    })
    .unwrap();
    assert_eq!(exact.shapes[0].segments, 3);
    assert_eq!(exact.shapes[0].scores.ri, 0.0);
    assert_eq!(exact.shapes[1].scores.ri, 0.0);
    assert!(exact.shapes[2].scores.ri > 0.0);

    // The table's RI column and the side-by-side line.
    let text = coseg::table(&none);
    let header: Vec<&str> = text.lines().nth(1).unwrap().split_whitespace().collect();
    let ri = header.iter().position(|&h| h == "RI").unwrap();
    let overall = text.lines().find(|l| l.starts_with("overall")).unwrap();
    assert_eq!(overall.split_whitespace().nth(ri), Some("0.5833"), "{text}");

    // Errors name the shape's file; the run does not depend on the thread count.
    let e = coseg::run(&data, "bad", &pb, |_| Ok(vec![0; 3])).unwrap_err();
    assert!(format!("{e:#}").contains("1.obj"), "{e:#}");
    let json = |t| {
        let r = in_pool(t, || {
            coseg::run(&data, "none", &pb, |m| Ok(vec![0; m.num_faces()]))
        })
        .unwrap();
        let mut v = coseg::summary_json(&r, &info());
        let o = v.as_object_mut().unwrap();
        o.remove("seconds");
        o.remove("threads");
        serde_json::to_string(&v).unwrap()
    };
    assert_eq!(json(1), json(2));
    let out = d.path().join("out");
    let written = coseg::write_outputs(&none, &info(), &out).unwrap();
    assert_eq!(written.len(), 3);
    let csv = std::fs::read_to_string(out.join("coseg_per_shape.csv")).unwrap();
    assert_eq!(csv.lines().count(), 4);
    assert!(
        csv.lines().nth(3).unwrap().starts_with("vases,1,8,1,2,"),
        "{csv}"
    );

    // The whole command on a COSEG folder, and a benchmark-only option refused.
    let args = |parts| super::Args {
        data: Some(d.path().to_path_buf()),
        segs: None,
        coseg: None,
        baseline: Some(super::Baseline::None),
        preset: None,
        without: Vec::new(),
        with: Vec::new(),
        coarse: None,
        out: Some(d.path().join("cmd")),
        models: None,
        name: None,
        quiet: true,
        no_report: true,
        parts,
        salience: Vec::new(),
        salience_of: Default::default(),
        salience_skip: Vec::new(),
    };
    super::run(args(None)).unwrap();
    let v: Value =
        serde_json::from_str(&std::fs::read_to_string(d.path().join("cmd/coseg.json")).unwrap())
            .unwrap();
    assert_eq!(v["shapes"], 3);
    assert_eq!(v["sets"]["chairs"]["shapes"], 2);
    assert_eq!(v["overall"]["ri"].as_f64(), Some(none.overall.ri));
    let e = super::run(args(Some(super::parts::Protocol::Model))).unwrap_err();
    assert!(e.to_string().contains("--parts"), "{e}");
}
