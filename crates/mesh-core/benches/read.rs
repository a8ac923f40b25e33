//! Reading the benchmark's largest mesh (by face count) from `$PSB_DIR/off` (default
//! `../shared/psb/off`): the raw file read, OFF parsing from memory, parsing plus
//! [`Topology`], and the whole `read_mesh` + topology. The target is parse + topology within
//! 10x the raw read. Skips (with a message) when the data is absent.
//!
//! `cargo bench -p mesh-core --bench read`

use std::hint::black_box;
use std::path::{Path, PathBuf};

use criterion::{Criterion, criterion_group, criterion_main};
use mesh_core::io::parse_off;
use mesh_core::{Topology, read_mesh};

fn largest_psb_mesh() -> Option<(PathBuf, usize)> {
    let root = match std::env::var_os("PSB_DIR") {
        Some(d) => PathBuf::from(d),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/psb"),
    };
    let mut best: Option<(PathBuf, usize)> = None;
    for e in std::fs::read_dir(root.join("off")).ok()? {
        let p = e.ok()?.path();
        if p.extension().is_none_or(|x| x != "off") {
            continue;
        }
        // The header: "OFF" then "nv nf ne" (the first 200 bytes hold it).
        let head = std::fs::read(&p).ok()?;
        let text = String::from_utf8_lossy(&head[..head.len().min(200)]).into_owned();
        let nf: usize = text.split_whitespace().nth(2)?.parse().ok()?;
        if best.as_ref().is_none_or(|(_, n)| nf > *n) {
            best = Some((p, nf));
        }
    }
    best
}

fn bench(c: &mut Criterion) {
    let Some((path, nf)) = largest_psb_mesh() else {
        eprintln!("SKIPPED read bench: no benchmark meshes (set PSB_DIR or provide ../shared/psb)");
        return;
    };
    eprintln!("largest PSB mesh: {} ({nf} faces)", path.display());
    let bytes = std::fs::read(&path).unwrap();
    let mut g = c.benchmark_group("psb_largest");
    g.sample_size(30);
    g.bench_function("raw_read", |b| {
        b.iter(|| black_box(std::fs::read(black_box(&path)).unwrap()))
    });
    g.bench_function("parse", |b| {
        b.iter(|| black_box(parse_off(black_box(&bytes)).unwrap()))
    });
    g.bench_function("parse_topology", |b| {
        b.iter(|| {
            let m = parse_off(black_box(&bytes)).unwrap();
            black_box(Topology::new(&m).unwrap())
        })
    });
    g.bench_function("read_mesh_topology", |b| {
        b.iter(|| {
            let m = read_mesh(black_box(&path)).unwrap();
            black_box(Topology::new(&m).unwrap())
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
