//! On the real benchmark (skipped with a message when the data is absent): one human
//! segmentation of a model against another, and the dataset reader.

use meshseg_benchmark_eval::{
    EvalError, EvalMesh, PsbDataset, human_baseline, normalize_segmentation,
};

/// The benchmark (see `test_meshes::psb_or_skip`: skipped without it, unless
/// `MESHSEG_REQUIRE_PSB=1`).
fn data(test: &str) -> Option<PsbDataset> {
    let dir = test_meshes::psb_or_skip(test)?;
    Some(PsbDataset::open(&dir).unwrap())
}

#[test]
fn two_humans_of_one_model() {
    let Some(data) = data("two_humans_of_one_model") else {
        return;
    };
    let id = data.models()[0];
    let model = data.load_model(id).unwrap();
    assert!(model.references.len() >= 2);
    let em = EvalMesh::new(&model.mesh, &model.topology).unwrap();
    let a = &model.references[0].1;
    let b = &model.references[1].1;
    let (pa, pb) = (em.prepare_normalized(a).unwrap(), em.prepare(b).unwrap());
    assert!(pa.num_segments() > 1 && pb.num_segments() > 1);
    let s = em.evaluate(&pa, &pb).unwrap();
    eprintln!("model {id}: {s:?}");
    // Two people segment the same model similarly but not identically.
    for v in [s.hd, s.rm, s.rf, s.ri, s.gce, s.lce, s.gcef, s.lcef] {
        assert!((0.0..0.6).contains(&v), "{s:?}");
    }
    assert!(s.ri > 0.0 && s.hd > 0.0);
    let cd = s.cd.expect("both have cuts");
    assert!(cd > 0.0 && cd < 1.0, "{cd}");
    // Against itself, zero; swapped, Rm and Rf trade places.
    let own = em.evaluate(&em.prepare(b).unwrap(), &pb).unwrap();
    assert_eq!((own.ri, own.cd), (0.0, Some(0.0)));
    assert!(own.hd.abs() < 1e-12);
    let back = em
        .evaluate(&em.prepare(b).unwrap(), &em.prepare(a).unwrap())
        .unwrap();
    assert!((back.rm - s.rf).abs() < 1e-12 && (back.rf - s.rm).abs() < 1e-12);
    // The human baseline of the model is in the same range.
    let refs: Vec<_> = model
        .references
        .iter()
        .map(|(_, l)| em.prepare(l).unwrap())
        .collect();
    let h = human_baseline(&em, &refs).unwrap().mean;
    assert!(h.ri > 0.0 && h.ri < 0.5, "{h:?}");
}

#[test]
fn human_files_are_normalised() {
    // The issue says the human files are already normalised; check the first model's.
    let Some(data) = data("human_files_are_normalised") else {
        return;
    };
    let model = data.load_model(data.models()[0]).unwrap();
    for (p, labels) in &model.references {
        let n = normalize_segmentation(&model.topology, labels).unwrap();
        let k = |l: &[u32]| meshseg_benchmark_eval::compact_labels(l).1;
        assert_eq!(
            k(&n),
            k(labels),
            "{} has disconnected segments",
            p.display()
        );
    }
}

#[test]
fn dataset_errors() {
    let dir = std::env::temp_dir().join(format!("benchmark-eval-test-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("off")).unwrap();
    std::fs::write(
        dir.join("off/7.off"),
        "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
    )
    .unwrap();
    let data = PsbDataset::open(&dir).unwrap();
    assert_eq!(data.models(), &[7]);
    assert_eq!(data.face_count(7).unwrap(), 1);
    let e = data.load_model(7).unwrap_err();
    assert!(
        matches!(e, EvalError::MissingReferences { model: 7, .. }),
        "{e}"
    );
    assert!(e.to_string().contains("seg/7"), "{e}");
    std::fs::create_dir_all(dir.join("seg/7")).unwrap();
    assert!(matches!(
        data.load_model(7).unwrap_err(),
        EvalError::NoReferences { .. }
    ));
    std::fs::write(dir.join("seg/7/7_0.seg"), "0\n1\n").unwrap();
    let e = data.load_model(7).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("7_0.seg") && msg.contains("2 labels") && msg.contains("1 faces"),
        "{msg}"
    );
    std::fs::write(dir.join("seg/7/7_0.seg"), "0\n").unwrap();
    std::fs::write(dir.join("seg/7/7_10.seg"), "3\n").unwrap();
    std::fs::write(dir.join("seg/7/7_2.seg"), "x\n").unwrap();
    let names: Vec<_> = data
        .reference_paths(7)
        .unwrap()
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, ["7_0.seg", "7_2.seg", "7_10.seg"]);
    let msg = data.load_model(7).unwrap_err().to_string();
    assert!(msg.contains("7_2.seg") && msg.contains("line 1"), "{msg}");
    assert!(matches!(
        PsbDataset::open(dir.join("seg")).unwrap_err(),
        EvalError::NotADataset { .. }
    ));
    std::fs::remove_dir_all(&dir).unwrap();
}
