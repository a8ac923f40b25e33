//! `meshseg distance`.

use std::io::Write;
use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use meshseg::geodesic::{self, Source};
use meshseg::mesh::{Topology, TopologyOptions, VertexId, io::write_atomic, read_mesh};

/// The distance method.
#[derive(Copy, Clone, Debug, clap::ValueEnum)]
pub enum Method {
    /// Fast marching across faces (geodesic distance).
    Fmm,
    /// Shortest paths along mesh edges.
    Dijkstra,
}

/// Arguments of `meshseg distance`.
#[derive(clap::Args)]
pub struct Args {
    /// The mesh file (off, obj, ply, stl, gltf, glb).
    mesh: PathBuf,
    /// A source vertex id (0-based); repeat for several sources.
    #[arg(long = "source", required = true)]
    sources: Vec<u32>,
    /// How to measure distance along the surface.
    #[arg(long, value_enum, default_value = "fmm")]
    method: Method,
    /// Write the distances to this file (atomically) instead of standard output.
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// Prints the distance of every vertex to the nearest source, one value per line in vertex
/// order, `inf` where unreachable.
pub fn run(args: Args) -> Result<()> {
    let mesh = read_mesh(&args.mesh)?;
    let topo = Topology::with_options(&mesh, TopologyOptions::LENIENT)
        .with_context(|| format!("{}", args.mesh.display()))?;
    let sources: Vec<VertexId> = args.sources.iter().map(|&v| VertexId(v)).collect();
    for &v in &sources {
        if v.to_usize() >= mesh.num_vertices() {
            bail!(
                "source vertex {v} is out of range: {} has {} vertices (ids 0..{})",
                args.mesh.display(),
                mesh.num_vertices(),
                mesh.num_vertices()
            );
        }
    }
    let d = match args.method {
        Method::Fmm => {
            let s: Vec<Source> = sources.iter().map(|&v| Source::Vertex(v)).collect();
            geodesic::fmm_with(&mesh, &topo, &s, &geodesic::FmmOptions::DEFAULT)
        }
        Method::Dijkstra => geodesic::dijkstra(&mesh, &topo, &sources),
    };
    let write = |w: &mut dyn Write| -> std::io::Result<()> {
        for x in &d {
            if x.is_finite() {
                writeln!(w, "{x}")?;
            } else {
                writeln!(w, "inf")?;
            }
        }
        Ok(())
    };
    match &args.output {
        Some(path) => write_atomic(path, write)?,
        None => {
            let stdout = std::io::stdout();
            let mut w = std::io::BufWriter::new(stdout.lock());
            write(&mut w)?;
            w.flush()?;
        }
    }
    Ok(())
}
