//! The feature stage on a median-size benchmark mesh (PSB model 390, a four-legged animal,
//! 18,474 faces; the benchmark's median is 18,020), on one thread: the whole stage and its
//! split into geodesic fields, MDS, hull, candidates (the hull and, in the default, the
//! score's local maxima) and filtering; and the paper's filter on PSB 308, a bust where it
//! is dearest, beside that mesh's geodesic fields as the baseline.
//!
//! `cargo bench -p meshseg-mds-features --bench features`. Needs the benchmark data in
//! `$PSB_DIR` or `../shared/psb`; prints that it skipped otherwise.

use std::path::PathBuf;

use criterion::{Criterion, criterion_group, criterion_main};
use meshseg_mds_features::{
    FeatureOptions, candidates, coarse_points, embed, feature_points, filter, landmark_fields,
};
use meshseg_mesh_core::{Topology, read_mesh};

fn psb_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("PSB_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/psb"));
    dir.join("off/390.off").exists().then_some(dir)
}

fn bench(c: &mut Criterion) {
    let Some(dir) = psb_dir() else {
        eprintln!("skipped: no benchmark data (set PSB_DIR or provide ../shared/psb)");
        return;
    };
    let mesh = read_mesh(dir.join("off/390.off")).expect("mesh");
    let topo = Topology::new(&mesh).expect("topology");
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("pool");
    for (name, o) in [
        ("default", FeatureOptions::DEFAULT),
        ("paper", FeatureOptions::PAPER),
    ] {
        let fields = landmark_fields(&mesh, &topo, &o);
        let emb = embed(&fields, o.mds_dimension);
        let coarse = candidates(&topo, &fields, &emb, &o);
        let mut g = c.benchmark_group(format!("features-390/{name}"));
        g.sample_size(10);
        g.bench_function("whole", |b| {
            b.iter(|| pool.install(|| feature_points(&mesh, &topo, &o).expect("features")))
        });
        g.bench_function("fields", |b| {
            b.iter(|| pool.install(|| landmark_fields(&mesh, &topo, &o)))
        });
        g.bench_function("mds", |b| b.iter(|| embed(&fields, o.mds_dimension)));
        g.bench_function("hull", |b| b.iter(|| coarse_points(&fields, &emb)));
        g.bench_function("candidates", |b| {
            b.iter(|| candidates(&topo, &fields, &emb, &o))
        });
        g.bench_function("filter", |b| {
            b.iter(|| pool.install(|| filter(&mesh, &topo, &fields, &coarse, &o)))
        });
        g.finish();
    }
    // The paper's radius filter where it is dearest: a smooth bust (PSB 308, 47,948 faces)
    // whose MDS hull has about 10,000 corners, each a candidate for the radius test.
    let path = dir.join("off/308.off");
    if !path.exists() {
        eprintln!("skipped features-308: {} is missing", path.display());
        return;
    }
    let mesh = read_mesh(path).expect("mesh");
    let topo = Topology::new(&mesh).expect("topology");
    let o = FeatureOptions::PAPER;
    let fields = landmark_fields(&mesh, &topo, &o);
    let emb = embed(&fields, o.mds_dimension);
    let coarse = candidates(&topo, &fields, &emb, &o);
    let mut g = c.benchmark_group("features-308/paper");
    g.sample_size(10);
    g.bench_function("fields", |b| {
        b.iter(|| pool.install(|| landmark_fields(&mesh, &topo, &o)))
    });
    g.bench_function("filter", |b| {
        b.iter(|| pool.install(|| filter(&mesh, &topo, &fields, &coarse, &o)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
