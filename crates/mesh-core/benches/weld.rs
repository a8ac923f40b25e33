//! The weld of a triangle soup (an icosphere of 81,920 faces, every corner its own vertex:
//! 245,760 vertices at 40,962 positions, in the corners' order), against baselines measured in
//! the same run: the sort-based grouping of exact copies that [`weld_exact`] used before it
//! hashed (copied here, with the same renumbering), and parsing the soup as OFF.
//!
//! `cargo bench -p meshseg-mesh-core --bench weld`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use meshseg_mesh_core::io::{parse_off, weld_exact, weld_near, write_off};
use meshseg_mesh_core::{DVec3, TriMesh};

fn soup() -> TriMesh {
    let m = test_meshes::shapes::icosphere(6);
    let positions: Vec<DVec3> = m
        .faces()
        .iter()
        .flat_map(|t| t.map(|v| m.positions()[v as usize]))
        .collect();
    let faces = (0..m.num_faces() as u32)
        .map(|f| [3 * f, 3 * f + 1, 3 * f + 2])
        .collect();
    TriMesh::new(positions, faces).unwrap()
}

/// The previous exact weld: sort the vertices by their positions' bit patterns, each group
/// to its smallest index, then the same renumbering as `weld_exact`.
fn sorted_weld(mesh: &TriMesh) -> TriMesh {
    let pos = mesh.positions();
    let n = pos.len();
    let keys: Vec<[u64; 3]> = pos
        .iter()
        .map(|p| {
            [
                (p.x + 0.0).to_bits(),
                (p.y + 0.0).to_bits(),
                (p.z + 0.0).to_bits(),
            ]
        })
        .collect();
    let mut order: Vec<u32> = (0..n as u32).collect();
    order.sort_unstable_by_key(|&i| (keys[i as usize], i));
    let mut canon: Vec<u32> = (0..n as u32).collect();
    let mut i = 0;
    while i < n {
        let rep = order[i];
        let mut j = i + 1;
        while j < n && keys[order[j] as usize] == keys[rep as usize] {
            canon[order[j] as usize] = rep;
            j += 1;
        }
        i = j;
    }
    let mut remap = vec![0u32; n];
    let mut positions = Vec::with_capacity(n);
    for v in 0..n {
        let c = canon[v] as usize;
        if c == v {
            remap[v] = positions.len() as u32;
            positions.push(pos[v]);
        } else {
            remap[v] = remap[c];
        }
    }
    let faces = mesh
        .faces()
        .iter()
        .map(|t| t.map(|i| remap[i as usize]))
        .collect();
    TriMesh::new(positions, faces).unwrap()
}

fn bench(c: &mut Criterion) {
    let soup = soup();
    // Both welds give the same mesh.
    assert_eq!(weld_exact(&soup).0, sorted_weld(&soup));
    let mut off = Vec::new();
    write_off(&mut off, &soup).unwrap();
    let mut g = c.benchmark_group("weld_soup_81920");
    g.sample_size(20);
    g.bench_function("parse_off", |b| {
        b.iter(|| black_box(parse_off(black_box(&off)).unwrap()))
    });
    g.bench_function("sorted_weld_baseline", |b| {
        b.iter(|| black_box(sorted_weld(black_box(&soup))))
    });
    g.bench_function("weld_exact", |b| {
        b.iter(|| black_box(weld_exact(black_box(&soup))))
    });
    g.bench_function("weld_near", |b| {
        b.iter(|| black_box(weld_near(black_box(&soup))))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
