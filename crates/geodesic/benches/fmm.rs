//! Fast marching against Dijkstra on benchmark meshes: single-source FMM (with and without
//! the per-mesh set-up), single-source Dijkstra (the baseline of the same run), and 200
//! sources in parallel (`fmm_many`).
//!
//! `cargo bench -p meshseg-geodesic --bench fmm`. Needs the Princeton Segmentation Benchmark
//! meshes in `$PSB_DIR` or `../shared/psb` beside the workspace; skips (with a message) without
//! them.
//! Uses `1.off` (about 9.4k faces) and the mesh with the most faces in `off/`.

use std::path::PathBuf;

use criterion::{Criterion, criterion_group, criterion_main};
use meshseg_geodesic::{FmmOptions, FmmSolver, Source};
use meshseg_mesh_core::{Topology, TriMesh, VertexId};

fn data_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("PSB_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/psb"));
    dir.join("off").is_dir().then_some(dir)
}

/// Face count from an OFF header (`OFF`, then `nv nf ne`).
fn off_faces(path: &std::path::Path) -> Option<usize> {
    let text = std::fs::read_to_string(path).ok()?;
    let mut tokens = text.split_whitespace();
    if tokens.next()? != "OFF" {
        return None;
    }
    tokens.next()?;
    tokens.next()?.parse().ok()
}

fn meshes(dir: &std::path::Path) -> Vec<(String, TriMesh)> {
    let off = dir.join("off");
    let mut files: Vec<(usize, PathBuf)> = std::fs::read_dir(&off)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "off"))
        .filter_map(|p| off_faces(&p).map(|f| (f, p)))
        .collect();
    files.sort();
    let mut chosen = Vec::new();
    if off.join("1.off").exists() {
        chosen.push(off.join("1.off"));
    }
    if let Some((_, p)) = files.last() {
        chosen.push(p.clone());
    }
    chosen
        .into_iter()
        .filter_map(|p| {
            let m = meshseg_mesh_core::read_mesh(&p).ok()?;
            let name = p.file_stem()?.to_string_lossy().into_owned();
            Some((format!("{name} ({} faces)", m.num_faces()), m))
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let Some(dir) = data_dir() else {
        eprintln!("geodesic bench: skipped, no PSB data in $PSB_DIR or ../shared/psb");
        return;
    };
    for (name, mesh) in meshes(&dir) {
        let topo = Topology::new(&mesh).expect("benchmark meshes are manifold");
        let solver = FmmSolver::new(&mesh, &topo);
        let n = mesh.num_vertices();
        let src = VertexId::new(n / 2);
        let mut g = c.benchmark_group(format!("geodesic/{name}"));
        g.sample_size(20);
        g.bench_function("dijkstra single source", |b| {
            b.iter(|| meshseg_geodesic::dijkstra(&mesh, &topo, &[src]))
        });
        let dijkstra = meshseg_geodesic::DijkstraSolver::new(&mesh, &topo);
        g.bench_function("dijkstra single source, solver built once", |b| {
            b.iter(|| dijkstra.solve(&[src]))
        });
        g.bench_function("fmm single source", |b| {
            b.iter(|| solver.solve(&[Source::Vertex(src)], &FmmOptions::DEFAULT))
        });
        g.bench_function("fmm single source with set-up", |b| {
            b.iter(|| meshseg_geodesic::fmm(&mesh, &topo, &[src]))
        });
        let many: Vec<VertexId> = (0..200).map(|i| VertexId::new(i * n / 200)).collect();
        g.sample_size(10);
        g.bench_function("fmm 200 sources in parallel", |b| {
            b.iter(|| meshseg_geodesic::fmm_many(&mesh, &topo, &many))
        });
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
