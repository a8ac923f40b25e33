use super::*;

fn fixture(name: &str) -> TriMesh {
    let path = bench_psb::workspace_root().join(format!("fixtures/{name}.off"));
    meshseg_mesh_core::io::read_mesh(&path).unwrap()
}

/// The labels of the perturbed mesh, on the original mesh's faces.
fn perturbed_labels(
    mesh: &TriMesh,
    id: u32,
    p: Perturbation,
    seed: u64,
    params: &Params,
) -> Result<Vec<u32>> {
    labels_of_perturbed(mesh, &perturbed_mesh(mesh, id, p, seed)?, p, params)
}

fn eval_mesh_ri(mesh: &TriMesh, a: &[u32], b: &[u32]) -> f64 {
    let topo = meshseg_mesh_core::Topology::new(mesh).unwrap();
    let em = EvalMesh::new(mesh, &topo).unwrap();
    labels_ri(&em, a, b).unwrap()
}

#[test]
fn the_generator_is_seeded_and_its_deviates_are_standard() {
    let draw = |seed| {
        let mut r = Rng::new(seed);
        (0..4).map(|_| r.next_u64()).collect::<Vec<_>>()
    };
    assert_eq!(draw(7), draw(7));
    assert_ne!(draw(7), draw(8));
    // SplitMix64's first output for seed 0 (the reference implementation's).
    assert_eq!(Rng::new(0).next_u64(), 0xE220_A839_7B1D_CDAF);
    let mut r = Rng::new(1);
    let n = 20_000;
    let xs: Vec<f64> = (0..n / 2)
        .flat_map(|_| {
            let (a, b) = r.normal_pair();
            [a, b]
        })
        .collect();
    let mean = xs.iter().sum::<f64>() / n as f64;
    let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
    assert!(mean.abs() < 0.03, "{mean}");
    assert!((var - 1.0).abs() < 0.05, "{var}");
    // Seeds differ per model and per perturbation, but both noise levels share theirs.
    let s = |id, p| model_seed(DEFAULT_SEED, id, p);
    assert_ne!(s(1, Perturbation::Rigid), s(2, Perturbation::Rigid));
    assert_ne!(s(1, Perturbation::Rigid), s(1, Perturbation::Noise01));
    assert_eq!(s(1, Perturbation::Noise01), s(1, Perturbation::Noise03));
}

#[test]
fn the_motion_is_a_scaled_rotation_and_a_far_translation() {
    let mesh = fixture("mug");
    let m = Motion::random(&mesh, model_seed(DEFAULT_SEED, 21, Perturbation::Rigid));
    let [w, x, y, z] = m.rotation;
    assert!((w * w + x * x + y * y + z * z - 1.0).abs() < 1e-12);
    assert_eq!(m.scale, RIGID_SCALE);
    let diag = mesh.bounding_box().diagonal();
    let t = m.translation.length();
    assert!(
        (t - RIGID_DIAGONALS * RIGID_SCALE * diag).abs() < 1e-9 * t,
        "{t}"
    );
    // Distances scale by 37, orientation is kept (a rotation, not a reflection).
    let (a, b, c) = (
        DVec3::new(0.3, -1.0, 2.0),
        DVec3::new(-0.5, 0.25, 1.0),
        DVec3::new(1.5, 0.5, -0.75),
    );
    let (ma, mb, mc) = (m.apply(a), m.apply(b), m.apply(c));
    assert!(((ma - mb).length() - RIGID_SCALE * (a - b).length()).abs() < 1e-9);
    let vol = (b - a).cross(c - a).dot(a);
    let mvol = (mb - ma).cross(mc - ma).dot(ma - m.translation);
    assert!(
        (mvol - RIGID_SCALE.powi(3) * vol).abs() < 1e-6 * mvol.abs(),
        "{vol} {mvol}"
    );
    // Another seed, another motion.
    let other = Motion::random(&mesh, model_seed(DEFAULT_SEED, 22, Perturbation::Rigid));
    assert_ne!(m, other);
}

#[test]
fn noise_has_the_asked_size_and_three_times_at_0_3() {
    let mesh = fixture("stick");
    let seed = model_seed(DEFAULT_SEED, 1, Perturbation::Noise01);
    let (a, b) = (
        with_noise(&mesh, 0.1, seed).unwrap(),
        with_noise(&mesh, 0.3, seed).unwrap(),
    );
    assert_eq!(a.faces(), mesh.faces());
    let e = mesh.mean_edge_length();
    let mut sq = 0.0;
    for ((p, q), r) in mesh
        .positions()
        .iter()
        .zip(a.positions())
        .zip(b.positions())
    {
        let (d1, d3) = (*q - *p, *r - *p);
        assert!((d3 - 3.0 * d1).length() < 1e-9 * e);
        sq += d1.length_squared();
    }
    // Per coordinate: sigma^2 = sq / (3 V).
    let sigma = (sq / (3.0 * mesh.num_vertices() as f64)).sqrt();
    assert!((sigma / e - 0.1).abs() < 0.01, "{}", sigma / e);
}

/// The issue's target for a rigid motion (issue 28): every model within 0.005 RI of its
/// unperturbed labels.
#[test]
fn labels_hold_still_under_a_rigid_motion_of_the_fixtures() {
    let params = meshseg::Preset::Default.params_without(&[]).unwrap();
    let mut failures = Vec::new();
    for (id, name) in [(21, "mug"), (1, "stick"), (381, "plier"), (141, "starfish")] {
        let mesh = fixture(name);
        let base = segment(&mesh, &params).unwrap();
        let moved =
            perturbed_labels(&mesh, id, Perturbation::Rigid, DEFAULT_SEED, &params).unwrap();
        let parts = |l: &[u32]| {
            let mut d = l.to_vec();
            d.sort_unstable();
            d.dedup();
            d.len()
        };
        // The fixture has parts to lose.
        assert!(parts(&base) > 1, "{name}: one part");
        let ri = eval_mesh_ri(&mesh, &base, &moved);
        eprintln!("{name}: {} parts, rigid RI error {ri:.6}", parts(&base));
        if ri > 0.005 {
            failures.push(format!("{name}: {ri:.4}"));
        }
    }
    assert!(
        failures.is_empty(),
        "rigid RI error above 0.005: {failures:?}"
    );
}

#[test]
fn labels_ri_is_zero_for_relabelled_parts_and_positive_otherwise() {
    let mesh = fixture("mug");
    let base = segment(
        &mesh,
        &meshseg::Preset::Default.params_without(&[]).unwrap(),
    )
    .unwrap();
    let relabelled: Vec<u32> = base.iter().map(|&l| 100 - l).collect();
    assert_eq!(eval_mesh_ri(&mesh, &base, &relabelled), 0.0);
    let one = vec![0; base.len()];
    assert!(eval_mesh_ri(&mesh, &base, &one) > 0.01);
}

fn row(id: u32, category: &'static str, score: f64, changes: [f64; 4]) -> ModelRow {
    ModelRow {
        id,
        category,
        faces: 10,
        score,
        perturbed: changes.map(|c| Measure {
            change: c,
            score: score + c,
        }),
    }
}

#[test]
fn tables_give_means_maxima_and_scores() {
    let rows = [
        row(1, "Human", 0.1, [0.0, 0.02, 0.04, 0.01]),
        row(2, "Human", 0.2, [0.002, 0.04, 0.08, 0.03]),
        row(21, "Cup", 0.05, [0.0, 0.0, 0.0, 0.0]),
    ];
    let gs = groups(&rows);
    assert_eq!(
        gs.iter().map(|g| g.name.as_str()).collect::<Vec<_>>(),
        ["Human", "Cup", "overall"]
    );
    let h = &gs[0];
    assert_eq!(h.models, 2);
    assert!((h.perturbed[1].0 - 0.03).abs() < 1e-12);
    assert_eq!((h.perturbed[1].1, h.perturbed[1].2), (0.04, 2));
    assert!((h.perturbed[2].3 - 0.21).abs() < 1e-12);
    let t = markdown(&rows, 5, "m");
    assert!(t.contains("seed 5, 3 models"), "{t}");
    assert!(t.contains("rigid max 0.0020 (model 2)"), "{t}");
    assert!(
        t.contains(
            "| Human | 2 | 0.0010 / 0.0020 | 0.0300 / 0.0400 | 0.0600 / 0.0800 | 0.0200 / 0.0300 |"
        ),
        "{t}"
    );
    assert!(t.contains("| Cup | 0.0500 | 0.0500 (+0.0000) |"), "{t}");
    assert!(
        t.contains("| noise 0.3 | 2 (Human) 0.0800, 1 (Human) 0.0400, 21 (Cup) 0.0000 |"),
        "{t}"
    );
    let c = per_model_csv(&rows);
    assert_eq!(c.lines().count(), 4);
    assert!(
        c.starts_with("id,category,faces,score,rigid_change,rigid_score,"),
        "{c}"
    );
    let c = categories_csv(&rows);
    assert!(c.contains("\nCup,1,0.05,0,0,21,0.05,"), "{c}");
    let s = svg(&rows);
    // Three groups of four bars.
    assert_eq!(s.matches("<rect x=").count(), 4 + 12, "{s}");
    let j = json(
        &rows,
        5,
        "m",
        &RunInfo {
            host: "h".into(),
            git_revision: "r".into(),
        },
        Path::new("/d"),
    );
    assert_eq!(j["seed"], 5);
    assert_eq!(j["models"][1]["perturbed"]["noise-0.3"]["change"], 0.08);
    assert_eq!(j["groups"][2]["name"], "overall");
}

#[test]
fn the_section_is_appended_once_and_then_replaced() {
    let a = results_section("table A\n", "2026-12-21", "abc", Path::new("/d"), "cmd");
    let b = results_section("table B\n", "2026-12-22", "def", Path::new("/d"), "cmd");
    let page = "# Results\n\nthe ablation\n";
    let once = splice(page, &a).unwrap();
    assert!(once.starts_with(page) && once.ends_with(&a), "{once}");
    assert!(
        once.contains("- Measured: 2026-12-21\n- Revision: `abc`\n"),
        "{once}"
    );
    let twice = splice(&once, &b).unwrap();
    assert_eq!(twice, format!("{page}\n{b}"));
    // Text after the section stays.
    let with_tail = format!("{once}\n## Later\n");
    assert_eq!(
        splice(&with_tail, &b).unwrap(),
        format!("{page}\n{b}\n## Later\n")
    );
    assert!(splice(&format!("{page}{BEGIN}\n"), &b).is_err());
}

#[test]
fn the_perturbed_meshes_are_written_as_measured() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(dir.path().join("off")).unwrap();
    std::fs::create_dir_all(dir.path().join("seg/1")).unwrap();
    let stick = fixture("stick");
    meshseg_mesh_core::io::write_mesh(dir.path().join("off/1.off"), &stick).unwrap();
    let zeros: String = (0..stick.num_faces()).map(|_| "0\n").collect();
    std::fs::write(dir.path().join("seg/1/1_0.seg"), zeros).unwrap();
    let data = PsbDataset::open(dir.path()).unwrap();
    let out = dir.path().join("meshes");
    std::fs::create_dir_all(&out).unwrap();
    let model = data.load_model(1).unwrap();
    measure_model(&model, &Params::DEFAULT, 5, Some(&out)).unwrap();
    for p in Perturbation::ALL {
        let written =
            meshseg_mesh_core::io::read_mesh(out.join(format!("1-{}.off", p.key()))).unwrap();
        let made = perturbed_mesh(&stick, 1, p, 5).unwrap();
        assert_eq!(written.faces(), made.faces(), "{}", p.key());
        let far = written
            .positions()
            .iter()
            .zip(made.positions())
            .map(|(a, b)| (*a - *b).length())
            .fold(0.0, f64::max);
        assert!(
            far <= 1e-9 * made.bounding_box().diagonal().max(1.0),
            "{}: {far}",
            p.key()
        );
    }
    assert_ne!(
        perturbed_mesh(&stick, 1, Perturbation::Noise01, 5)
            .unwrap()
            .positions(),
        stick.positions()
    );
}
