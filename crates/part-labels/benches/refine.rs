//! The boundary refinement ([`meshseg_part_labels::refine_labels`]) on benchmark meshes, started from
//! a human segmentation (its first `.seg`): PSB 390 (a four-legged animal, 18,474 faces, the
//! benchmark's median size) and PSB 305 (a bust, 55,644 faces, with the widest bands). The
//! baseline is the same call with bands of width 0 (`boundary faces only`): the smoothed
//! normals, the label pairs and a minimum cut among the faces along each boundary, so the
//! difference is the cost of the bands' searches and cuts.
//!
//! `cargo bench -p meshseg-part-labels --bench refine`. Needs the benchmark data in `$PSB_DIR` or
//! `../shared/psb`; prints that it skipped otherwise.

use std::path::PathBuf;

use criterion::{Criterion, criterion_group, criterion_main};
use meshseg_mesh_core::{Topology, read_mesh, read_seg};
use meshseg_part_labels::{Refine, refine_labels};

fn psb_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("PSB_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/psb"));
    dir.join("off").is_dir().then_some(dir)
}

fn bench(c: &mut Criterion) {
    let Some(dir) = psb_dir() else {
        eprintln!("skipped: no benchmark data (set PSB_DIR or provide ../shared/psb)");
        return;
    };
    for id in [390, 305] {
        let mesh_path = dir.join(format!("off/{id}.off"));
        let seg_path = dir.join(format!("seg/{id}/{id}_0.seg"));
        if !mesh_path.exists() || !seg_path.exists() {
            eprintln!(
                "skipped PSB {id}: {} or {} is missing",
                mesh_path.display(),
                seg_path.display()
            );
            continue;
        }
        let mesh = read_mesh(&mesh_path).expect("mesh");
        let topo = Topology::new(&mesh).expect("topology");
        let labels = read_seg(&seg_path, Some(mesh.num_faces())).expect("labels");
        let mut g = c.benchmark_group(format!("refine/psb-{id}"));
        g.sample_size(10);
        for (name, options) in [
            ("default", Refine::DEFAULT),
            (
                "boundary faces only",
                Refine::DEFAULT.with_band(0.0).with_body_band(0.0),
            ),
        ] {
            g.bench_function(name, |b| {
                b.iter(|| {
                    let mut l = labels.clone();
                    refine_labels(&mesh, &topo, &mut l, &options)
                })
            });
        }
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
