//! Rendering speed: the median-size development mesh of the Princeton Segmentation Benchmark
//! (by face count) at 512x512, three views, with and without labels.
//!
//! Skips (with a message) when the benchmark data is absent (`$PSB_DIR` or `../shared/psb`
//! beside the workspace). A synthetic mesh of similar size is always measured as a baseline so
//! that runs without the data still report something comparable.

use std::path::PathBuf;

use criterion::{Criterion, criterion_group, criterion_main};
use meshseg_mesh_core::{TriMesh, read_mesh};
use meshseg_mesh_render::{Overlay, RenderOptions, View, render};

fn psb_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("PSB_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/psb"));
    dir.join("off").is_dir().then_some(dir)
}

/// The mesh of median face count among the `.off` files (ties by file name).
fn median_mesh(dir: &std::path::Path) -> Option<(String, TriMesh)> {
    let mut sizes = Vec::new();
    for entry in std::fs::read_dir(dir.join("off")).ok()? {
        let path = entry.ok()?.path();
        if path.extension().is_some_and(|e| e == "off") {
            // The face count is on the second header line: "nv nf ne".
            let text = std::fs::read_to_string(&path).ok()?;
            let nf: usize = text
                .lines()
                .nth(1)?
                .split_whitespace()
                .nth(1)?
                .parse()
                .ok()?;
            sizes.push((nf, path));
        }
    }
    sizes.sort();
    let (_, path) = sizes.get(sizes.len() / 2)?.clone();
    let mesh = read_mesh(&path).ok()?;
    Some((path.display().to_string(), mesh))
}

/// A UV sphere with about `2 * n * n` faces.
fn sphere(n: usize) -> TriMesh {
    let mut pos = Vec::new();
    let mut faces = Vec::new();
    for i in 0..=n {
        let th = std::f64::consts::PI * i as f64 / n as f64;
        for j in 0..n {
            let ph = 2.0 * std::f64::consts::PI * j as f64 / n as f64;
            pos.push([th.sin() * ph.cos(), th.cos(), th.sin() * ph.sin()]);
        }
    }
    for i in 0..n {
        for j in 0..n {
            let a = (i * n + j) as u32;
            let b = (i * n + (j + 1) % n) as u32;
            let c = a + n as u32;
            let d = b + n as u32;
            faces.push([a, c, b]);
            faces.push([b, c, d]);
        }
    }
    TriMesh::from_arrays(&pos, &faces).expect("valid sphere")
}

fn bench(c: &mut Criterion) {
    let opts = RenderOptions::DEFAULT.with_size(512, 512);
    let views = View::standard(3);
    let overlay = Overlay::default();
    let s = sphere(95);
    let s_labels: Vec<u32> = (0..s.num_faces() as u32).map(|f| f % 5).collect();
    c.bench_function("sphere_18k_512x512_labels", |b| {
        b.iter(|| render(&s, Some(&s_labels), &overlay, &views, &opts).unwrap())
    });
    let Some(dir) = psb_dir() else {
        eprintln!(
            "skipping the PSB median-mesh bench: no benchmark data in $PSB_DIR or ../shared/psb"
        );
        return;
    };
    let Some((name, mesh)) = median_mesh(&dir) else {
        eprintln!(
            "skipping the PSB median-mesh bench: could not read the meshes in {}",
            dir.display()
        );
        return;
    };
    eprintln!("median PSB mesh: {name} ({} faces)", mesh.num_faces());
    let labels: Vec<u32> = (0..mesh.num_faces() as u32).map(|f| f % 7).collect();
    c.bench_function("psb_median_512x512", |b| {
        b.iter(|| render(&mesh, None, &overlay, &views, &opts).unwrap())
    });
    c.bench_function("psb_median_512x512_labels_png", |b| {
        b.iter(|| {
            render(&mesh, Some(&labels), &overlay, &views, &opts)
                .unwrap()
                .to_png()
                .unwrap()
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
