//! Time of one geodesic field on a mesh, fast marching against edge Dijkstra, in one run:
//! `cargo run --release -p meshseg-mds-features --example fmm_vs_dijkstra -- MESH.off`.

use std::time::Instant;

use meshseg_mesh_core::{Topology, VertexId, read_mesh};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .ok_or("usage: fmm_vs_dijkstra MESH")?;
    let mesh = read_mesh(&path)?;
    let topo = Topology::new(&mesh)?;
    let n = 20;
    let t = Instant::now();
    let solver = meshseg_geodesic::FmmSolver::new(&mesh, &topo);
    let setup = t.elapsed();
    let t = Instant::now();
    for i in 0..n {
        let v = VertexId::new(i * mesh.num_vertices() / n);
        std::hint::black_box(solver.solve(&[v.into()], &meshseg_geodesic::FmmOptions::DEFAULT));
    }
    let fmm = t.elapsed() / n as u32;
    let t = Instant::now();
    for i in 0..n {
        let v = VertexId::new(i * mesh.num_vertices() / n);
        std::hint::black_box(meshseg_geodesic::dijkstra(&mesh, &topo, &[v]));
    }
    let dij = t.elapsed() / n as u32;
    println!(
        "{path}: {} vertices; FMM setup {setup:?}, per field {fmm:?}; Dijkstra per field {dij:?}; ratio {:.1}",
        mesh.num_vertices(),
        fmm.as_secs_f64() / dij.as_secs_f64()
    );
    Ok(())
}
