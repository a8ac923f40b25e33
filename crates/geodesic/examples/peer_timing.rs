//! Times this crate's fast marching and Dijkstra for the peer comparison
//! (`crates/geodesic/benches/peers/run.sh`), and writes their distance fields for the error
//! measurement.
//!
//! ```text
//! cargo run --release -p meshseg-geodesic --example peer_timing -- MESH SOURCES OUT_PREFIX [REPEATS]
//! ```
//! `SOURCES` is a comma-separated list of vertex ids. Writes `OUT_PREFIX.fmm.f64` and
//! `OUT_PREFIX.fmm_planar.f64` (Kimmel & Sethian's planar update), `OUT_PREFIX.dijkstra.f64` (little-endian `f64`, one field of `num_vertices` values per
//! source, in source order) and prints one JSON line with the timings: the solver set-up once,
//! then the best over at least `REPEATS` rounds (default 5; and at least 1 s, at most 50
//! rounds) of the mean time per source, single-threaded.

use std::io::Write;
use std::time::Instant;

use meshseg_geodesic::{FmmOptions, FmmSolver, Source, Update};
use meshseg_mesh_core::{Topology, VertexId};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 3 {
        return Err("usage: peer_timing MESH SOURCES OUT_PREFIX [REPEATS]".into());
    }
    let mesh = meshseg_mesh_core::read_mesh(&args[0])?;
    let topo = Topology::new(&mesh)?;
    let sources: Vec<VertexId> = args[1]
        .split(',')
        .map(|s| s.trim().parse::<u32>().map(VertexId))
        .collect::<Result<_, _>>()?;
    let repeats: usize = args.get(3).map(|s| s.parse()).transpose()?.unwrap_or(5);
    meshseg_geodesic::check_sources(
        &mesh,
        &sources
            .iter()
            .map(|&v| Source::Vertex(v))
            .collect::<Vec<_>>(),
    )?;

    let t = Instant::now();
    let solver = FmmSolver::new(&mesh, &topo);
    let setup = t.elapsed().as_secs_f64();

    let time_fmm = |options: &FmmOptions| {
        let mut best = f64::INFINITY;
        let mut fields = Vec::new();
        let start = Instant::now();
        let mut rounds = 0;
        while rounds < repeats || (start.elapsed().as_secs_f64() < 1.0 && rounds < 50) {
            rounds += 1;
            let t = Instant::now();
            fields = sources
                .iter()
                .map(|&s| solver.solve(&[Source::Vertex(s)], options))
                .collect::<Vec<_>>();
            best = best.min(t.elapsed().as_secs_f64() / sources.len() as f64);
        }
        (best, fields)
    };
    let (fmm_best, fmm_fields) = time_fmm(&FmmOptions::DEFAULT);
    let (planar_best, planar_fields) = time_fmm(&FmmOptions::DEFAULT.with_update(Update::Planar));
    let mut dij_fields = Vec::new();
    let mut dij_best = f64::INFINITY;
    let start = Instant::now();
    let mut rounds = 0;
    while rounds < repeats || (start.elapsed().as_secs_f64() < 1.0 && rounds < 50) {
        rounds += 1;
        let t = Instant::now();
        let fields: Vec<Vec<f64>> = sources
            .iter()
            .map(|&s| meshseg_geodesic::dijkstra(&mesh, &topo, &[s]))
            .collect();
        dij_best = dij_best.min(t.elapsed().as_secs_f64() / sources.len() as f64);
        dij_fields = fields;
    }
    for (name, fields) in [
        ("fmm", &fmm_fields),
        ("fmm_planar", &planar_fields),
        ("dijkstra", &dij_fields),
    ] {
        let mut w =
            std::io::BufWriter::new(std::fs::File::create(format!("{}.{name}.f64", args[2]))?);
        for f in fields {
            for x in f {
                w.write_all(&x.to_le_bytes())?;
            }
        }
        w.flush()?;
    }
    let (obtuse, unfolded) = solver.obtuse_corners();
    println!(
        "{{\"setup_s\": {setup:e}, \"fmm_s\": {fmm_best:e}, \"fmm_planar_s\": {planar_best:e}, \"dijkstra_s\": {dij_best:e}, \
         \"obtuse_corners\": {obtuse}, \"unfolded_corners\": {unfolded}}}"
    );
    Ok(())
}
