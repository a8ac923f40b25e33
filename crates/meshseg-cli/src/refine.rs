//! `meshseg refine`.

use std::path::PathBuf;

use anyhow::{Context, Result};
use meshseg::mesh::{read_mesh, read_seg, write_seg};
use meshseg::part_labels::{Refine, refine_labels};

/// Arguments of `meshseg refine`.
#[derive(clap::Args)]
pub struct Args {
    /// The mesh (off, obj, ply, stl, gltf, glb).
    mesh: PathBuf,
    /// The segmentation to refine (`.seg`, one label per face), from `meshseg segment` or any
    /// other tool.
    seg: PathBuf,
    /// Where to write the refined labels (`.seg`; written atomically).
    #[arg(short, long)]
    output: PathBuf,
    /// The band's half width on the smaller side of each boundary, in boundary radii.
    #[arg(long, default_value_t = Refine::DEFAULT.band)]
    band: f64,
    /// The band's half width on the larger side of each boundary, in boundary radii.
    #[arg(long, default_value_t = Refine::DEFAULT.body_band)]
    body_band: f64,
    /// The scale of the smoothing before edge angles are taken, as a fraction of the square
    /// root of the mesh's area (0: the mesh's own normals).
    #[arg(long, default_value_t = Refine::DEFAULT.smoothing)]
    smoothing: f64,
}

pub fn run(args: Args) -> Result<()> {
    let mesh = read_mesh(&args.mesh)?;
    let mut labels = read_seg(&args.seg, Some(mesh.num_faces())).with_context(|| {
        format!(
            "reading segmentation {} for mesh {}",
            args.seg.display(),
            args.mesh.display()
        )
    })?;
    let topo = meshseg::segment::topology(&mesh)
        .with_context(|| format!("building the topology of {}", args.mesh.display()))?;
    let options = Refine::DEFAULT
        .with_band(args.band)
        .with_body_band(args.body_band)
        .with_smoothing(args.smoothing);
    let before = labels.clone();
    let changed = refine_labels(&mesh, &topo, &mut labels, &options);
    let moved = before.iter().zip(&labels).filter(|(a, b)| a != b).count();
    write_seg(&args.output, &labels)?;
    eprintln!(
        "wrote {}: {changed} boundaries moved, {moved} of {} faces changed label",
        args.output.display(),
        labels.len()
    );
    Ok(())
}
