//! `meshseg info`.

use std::path::PathBuf;

use anyhow::Result;
use meshseg::mesh::{FaceId, Topology, TopologyOptions, read_mesh};
use serde_json::json;

/// Arguments of `meshseg info`.
#[derive(clap::Args)]
pub struct Args {
    /// The mesh file (off, obj, ply, stl, gltf, glb).
    mesh: PathBuf,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
}

pub fn run(args: Args) -> Result<()> {
    let mesh = read_mesh(&args.mesh)?;
    let topo = Topology::with_options(
        &mesh,
        TopologyOptions::DEFAULT.with_allow_non_manifold(true),
    )?;
    let bb = mesh.bounding_box();
    let rel = 1e-12 * bb.diagonal().max(f64::MIN_POSITIVE);
    let degenerate = (0..mesh.num_faces())
        .filter(|&f| mesh.face_area(FaceId::new(f)) <= rel * rel)
        .count();
    let edge_manifold = topo.non_manifold_edges().is_empty();
    let v = json!({
        "mesh": args.mesh.display().to_string(),
        "vertices": mesh.num_vertices(),
        "faces": mesh.num_faces(),
        "edges": topo.num_edges(),
        "area": mesh.total_area(),
        "bbox": {"min": bb.min.to_array(), "max": bb.max.to_array()},
        "components": topo.num_components(),
        "boundary_edges": topo.boundary_edges().len(),
        "boundary_loops": topo.boundary_loops().len(),
        "closed": topo.is_closed(),
        "edge_manifold": edge_manifold,
        "non_manifold_edges": topo.non_manifold_edges().len(),
        "inconsistently_oriented_edges": topo.inconsistent_edges().len(),
        "degenerate_faces": degenerate,
        "euler_characteristic": topo.euler_characteristic(),
    });
    if args.json {
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        println!("mesh:          {}", args.mesh.display());
        println!("vertices:      {}", mesh.num_vertices());
        println!("faces:         {}", mesh.num_faces());
        println!("edges:         {}", topo.num_edges());
        println!("area:          {}", mesh.total_area());
        println!(
            "bbox:          [{}, {}, {}] .. [{}, {}, {}]",
            bb.min.x, bb.min.y, bb.min.z, bb.max.x, bb.max.y, bb.max.z
        );
        println!("components:    {}", topo.num_components());
        println!(
            "boundary:      {} edges in {} loops{}",
            topo.boundary_edges().len(),
            topo.boundary_loops().len(),
            if topo.is_closed() { " (closed)" } else { "" }
        );
        println!(
            "manifold:      {}",
            if edge_manifold {
                "edge-manifold".to_string()
            } else {
                format!("{} non-manifold edges", topo.non_manifold_edges().len())
            }
        );
        println!(
            "orientation:   {}",
            match topo.inconsistent_edges().len() {
                0 => "consistent".to_string(),
                n => format!("{n} inconsistently oriented edges"),
            }
        );
        println!("degenerate:    {degenerate} faces");
        println!("euler char.:   {}", topo.euler_characteristic());
    }
    Ok(())
}
