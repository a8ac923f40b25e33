//! The whole segmentation on one thread: `Params::DEFAULT`, the same without the boundary
//! refinement, with the MDS hull's corners as the only feature candidates and without tilted
//! cuts (the baselines that show what the refinement, the extra candidates and the tilts
//! cost), and `Params::PAPER`.
//!
//! `cargo bench -p meshseg --bench segment`. Runs on the generated fixture `starfish-pose`
//! and, when the benchmark data is in `$PSB_DIR` or `../shared/psb`, on PSB model 390 (a
//! four-legged animal, 18,474 faces, near the benchmark's median size); prints that it
//! skipped the latter otherwise.

use std::path::PathBuf;

use criterion::{Criterion, criterion_group, criterion_main};
use meshseg::mesh::read_mesh;
use meshseg::{Extension, Params, segment};

fn meshes() -> Vec<(String, PathBuf)> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut out = vec![(
        "starfish-pose".to_string(),
        root.join("../../fixtures/starfish-pose.off"),
    )];
    let psb = std::env::var_os("PSB_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("../../../shared/psb"));
    let m390 = psb.join("off/390.off");
    if m390.exists() {
        out.push(("psb-390".to_string(), m390));
    } else {
        eprintln!("skipped psb-390: no benchmark data (set PSB_DIR or provide ../shared/psb)");
    }
    out
}

fn bench(c: &mut Criterion) {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("pool");
    for (name, path) in meshes() {
        let mesh = read_mesh(&path).expect("mesh");
        let mut g = c.benchmark_group(format!("segment/{name}"));
        g.sample_size(10);
        for (label, params) in [
            ("default", Params::DEFAULT),
            (
                "default-without-refine",
                Params::DEFAULT.without(Extension::Refine),
            ),
            (
                "default-hull-candidates",
                Params::DEFAULT.without(Extension::MaximaCandidates),
            ),
            (
                "default-without-tilt",
                Params::DEFAULT.without(Extension::Tilt),
            ),
            ("paper", Params::PAPER),
        ] {
            g.bench_function(label, |b| {
                b.iter(|| pool.install(|| segment(&mesh, &params).expect("segment")))
            });
        }
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
