//! Temporary timing driver: `fmm_time MESH fmm|planar|dijkstra|dsolver N`.
use geodesic::{FmmOptions, FmmSolver, Source, Update};
use mesh_core::{Topology, VertexId};
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let mesh = mesh_core::read_mesh(&a[1]).unwrap();
    let topo = Topology::new(&mesh).unwrap();
    let n: usize = a[3].parse().unwrap();
    let nv = mesh.num_vertices();
    let solver = FmmSolver::new(&mesh, &topo);
    let ds = geodesic::DijkstraSolver::new(&mesh, &topo);
    let mut s = 0.0;
    let mut best = f64::INFINITY;
    for _round in 0..5 {
        let t = std::time::Instant::now();
        for i in 0..n {
            let src = VertexId::new((i * 7919) % nv);
            let d = match a[2].as_str() {
                "fmm" => solver.solve(&[Source::Vertex(src)], &FmmOptions::DEFAULT),
                "planar" => solver.solve(
                    &[Source::Vertex(src)],
                    &FmmOptions::DEFAULT.with_update(Update::Planar),
                ),
                "dijkstra" => geodesic::dijkstra(&mesh, &topo, &[src]),
                _ => ds.solve(&[src]),
            };
            s += d[nv / 3];
        }
        best = best.min(t.elapsed().as_secs_f64() / n as f64);
    }
    eprintln!("{:.3} ms", best * 1e3);
    println!("{s}");
}
