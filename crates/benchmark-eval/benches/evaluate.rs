//! One full evaluation (all metrics) on the benchmark's largest mesh (by faces): the first
//! human segmentation against the second.
//!
//! - `dijkstra_baseline`: one multi-source Dijkstra from the reference's cut vertices, the
//!   unit the other timings are compared with (a full evaluation needs two).
//! - `evaluate_full`: [`meshseg_benchmark_eval::evaluate`] after the protocol's normalisation, from
//!   label arrays to scores (areas, average radius, both distance fields, the table).
//! - `evaluate_prepared`: [`EvalMesh::evaluate`] on prepared segmentations (what each extra
//!   reference costs once the per-mesh and per-segmentation work is done).
//!
//! Skips (with a message) when the benchmark data is absent: set `PSB_DIR` or provide
//! `../shared/psb` beside the workspace.

use std::path::PathBuf;

use criterion::{Criterion, criterion_group, criterion_main};
use meshseg_benchmark_eval::{EvalMesh, PsbDataset, evaluate, normalize_segmentation};

fn data_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("PSB_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/psb"));
    dir.join("off").is_dir().then_some(dir)
}

fn bench(c: &mut Criterion) {
    let Some(dir) = data_dir() else {
        eprintln!("benchmark data not found (set PSB_DIR or provide ../shared/psb): skipping");
        return;
    };
    let data = PsbDataset::open(&dir).expect("open benchmark");
    let (faces, id) = data
        .models()
        .iter()
        .map(|&id| (data.face_count(id).expect("OFF header"), id))
        .max_by_key(|&(f, id)| (f, std::cmp::Reverse(id)))
        .expect("no models");
    eprintln!("largest mesh: model {id}, {faces} faces");
    let model = data.load_model(id).expect("load model");
    let (mesh, topo) = (&model.mesh, &model.topology);
    let seg = &model.references[0].1;
    let reference = &model.references[1].1;

    let em = EvalMesh::new(mesh, topo).expect("mesh");
    let r = em.prepare(reference).expect("reference");
    let s = em.prepare_normalized(seg).expect("segmentation");

    let mut g = c.benchmark_group(format!("psb_{id}_{faces}_faces"));
    g.sample_size(20);
    g.bench_function("dijkstra_baseline", |b| {
        b.iter(|| meshseg_geodesic::dijkstra(mesh, topo, r.cut_vertices()))
    });
    g.bench_function("evaluate_full", |b| {
        b.iter(|| {
            let n = normalize_segmentation(topo, seg).expect("normalise");
            evaluate(mesh, topo, &n, reference).expect("evaluate")
        })
    });
    g.bench_function("evaluate_prepared", |b| {
        b.iter(|| em.evaluate(&s, &r).expect("evaluate"))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
