//! Each stage of the segmentation on its own, on one thread, so that a change to a stage is
//! measured against its own baseline: the topology, the sheets, the global stages (feature
//! points), the fast-marching solver's set-up, the handles, the per-feature marches (fields,
//! paths, targets, the §3.6 loop's marches and cuts, outer parts), the labels (rules, crease
//! parts, axis marches, refinement), and the whole `segment` beside them (its stages after the
//! labels, tidying and the part tree, are its remainder). The same stages as
//! `meshseg segment --json`'s `timings` ([`meshseg::timing`]).
//!
//! `cargo bench -p meshseg --bench stages`. Runs on the fixture `mug` (5,032 faces, with a
//! handle: the handles stage and the ring loop have work) and on the same mesh after two
//! levels of midpoint subdivision (80,512 faces: every edge split at its midpoint, the surface
//! unchanged), with `Params::DEFAULT`. Each stage's inputs are computed once outside the
//! timed loop; the labels stage is given fresh copies of the marches' results each run.

use std::collections::HashMap;
use std::path::PathBuf;

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use meshseg::geodesic::FmmSolver;
use meshseg::mesh::{DVec3, TriMesh, read_mesh};
use meshseg::{Params, assign_labels, global_stages, march_feature_with, segment};

/// One level of midpoint subdivision (each face into four).
fn subdivide(mesh: &TriMesh) -> TriMesh {
    let mut pos: Vec<DVec3> = mesh.positions().to_vec();
    let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
    let mut faces = Vec::with_capacity(mesh.num_faces() * 4);
    for &[a, b, c] in mesh.faces() {
        let mut m = |u: u32, v: u32| -> u32 {
            *mid.entry((u.min(v), u.max(v))).or_insert_with(|| {
                pos.push(0.5 * (pos[u as usize] + pos[v as usize]));
                (pos.len() - 1) as u32
            })
        };
        let (ab, bc, ca) = (m(a, b), m(b, c), m(c, a));
        faces.extend([[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]);
    }
    TriMesh::new(pos, faces).expect("midpoints are new vertices")
}

fn meshes() -> Vec<(String, TriMesh)> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mug = read_mesh(root.join("../../fixtures/mug.off")).expect("the mug fixture");
    let fine = subdivide(&subdivide(&mug));
    vec![("mug".into(), mug), ("mug-x16".into(), fine)]
}

fn bench(c: &mut Criterion) {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("pool");
    let params = Params::DEFAULT;
    for (name, mesh) in meshes() {
        let mut g = c.benchmark_group(format!("stages/{name}"));
        g.sample_size(10);
        let topo = meshseg::segment::topology(&mesh).expect("topology");
        g.bench_function("topology", |b| {
            b.iter(|| pool.install(|| meshseg::segment::topology(&mesh).expect("topology")))
        });
        g.bench_function("sheets", |b| {
            b.iter(|| meshseg::mesh::sheets::split_with_topology(&mesh, &topo))
        });
        let features = || global_stages(&mesh, &topo, &params).expect("global stages");
        let global = pool.install(features);
        g.bench_function("features", |b| b.iter(|| pool.install(features)));
        g.bench_function("solver", |b| {
            b.iter(|| pool.install(|| FmmSolver::new(&mesh, &topo)))
        });
        let solver = FmmSolver::new(&mesh, &topo);
        let handles = || meshseg::segment::find_handles(&mesh, &topo, &solver, &params);
        g.bench_function("handles", |b| b.iter(|| pool.install(handles)));
        let creases = || meshseg::segment::find_creases(&mesh, &topo, &params);
        g.bench_function("creases", |b| b.iter(|| pool.install(creases)));
        let marches = || -> Vec<_> {
            (0..global.features.len())
                .map(|i| march_feature_with(&mesh, &topo, &solver, &global, i, &params))
                .collect()
        };
        g.bench_function("marches", |b| b.iter(|| pool.install(marches)));
        let (results, found, loops) = (
            pool.install(marches),
            pool.install(handles),
            pool.install(creases),
        );
        g.bench_function("labels", |b| {
            b.iter_batched(
                || (results.clone(), found.clone(), loops.clone()),
                |(mut r, mut h, mut c)| {
                    pool.install(|| assign_labels(&mesh, &topo, &mut r, &mut h, &mut c, &params))
                },
                BatchSize::LargeInput,
            )
        });
        g.bench_function("segment", |b| {
            b.iter(|| pool.install(|| segment(&mesh, &params).expect("segment")))
        });
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
