//! `meshseg features`.

use std::io::Write;
use std::path::PathBuf;

use anyhow::{Context, Result};
use meshseg::Preset;
use meshseg::mds_features::feature_points;
use meshseg::mesh::io::write_atomic;
use serde_json::json;

/// Arguments of `meshseg features`.
#[derive(clap::Args)]
pub struct Args {
    /// The mesh file.
    mesh: PathBuf,
    /// Print `{"features": [{"vertex", "position", "score"}, ...]}` instead of text.
    #[arg(long)]
    json: bool,
    /// Also write the feature points as a PLY point file (red points), to view beside the mesh.
    #[arg(long, value_name = "POINTS.ply")]
    ply: Option<PathBuf>,
    /// Options preset: `default` (with the measured filter improvements) or `paper`.
    #[arg(long, default_value = "default")]
    preset: String,
    /// Number of farthest-point landmarks (landmark MDS and the distance-sum approximation).
    #[arg(long)]
    landmarks: Option<usize>,
    /// The filter radius as a multiple of sqrt(0.005 * area) (the paper: 4).
    #[arg(long)]
    radius_factor: Option<f64>,
    /// Refuse files with harmless deviations that are otherwise read with a warning (see
    /// `meshseg info`), and keep the vertices as written: OFF and PLY unwelded, STL, OBJ and
    /// glTF with exact copies merged only (no near-coincident vertices).
    #[arg(long)]
    strict: bool,
}

pub fn run(args: Args) -> Result<()> {
    let mut options = args.preset.parse::<Preset>()?.params().features;
    if let Some(l) = args.landmarks {
        options = options.with_landmarks(l);
    }
    if let Some(r) = args.radius_factor {
        options = options.with_radius_factor(r);
    }
    let mesh = meshseg::mesh::read_mesh_with(
        &args.mesh,
        &meshseg::mesh::ReadOptions::DEFAULT.with_strict(args.strict),
    )?
    .0;
    // The topology `segment` uses (non-manifold edges and duplicate faces accepted), as
    // Python's `meshseg.features`.
    let topo =
        meshseg::segment::topology(&mesh).with_context(|| args.mesh.display().to_string())?;
    let features = feature_points(&mesh, &topo, &options)?;
    let points = &features.points;
    if let Some(ply) = &args.ply {
        write_atomic(ply, |w: &mut dyn Write| {
            writeln!(w, "ply\nformat ascii 1.0")?;
            writeln!(w, "comment feature points of {}", args.mesh.display())?;
            writeln!(w, "element vertex {}", points.len())?;
            writeln!(w, "property double x\nproperty double y\nproperty double z")?;
            writeln!(
                w,
                "property uchar red\nproperty uchar green\nproperty uchar blue"
            )?;
            writeln!(w, "property int vertex_index\nproperty double score")?;
            writeln!(w, "end_header")?;
            for p in points {
                let q = p.position;
                writeln!(
                    w,
                    "{} {} {} 230 30 30 {} {}",
                    q.x, q.y, q.z, p.vertex.0, p.score
                )?;
            }
            Ok(())
        })?;
    }
    if args.json {
        let v = json!({
            "features": points.iter().map(|p| json!({
                "vertex": p.vertex.0,
                "position": p.position.to_array(),
                "score": p.score,
            })).collect::<Vec<_>>(),
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        println!(
            "{}: {} feature points ({} coarse points on the MDS hull)",
            args.mesh.display(),
            points.len(),
            features.coarse.len()
        );
        for p in points {
            let q = p.position;
            println!(
                "  vertex {:>7}  position [{:.6}, {:.6}, {:.6}]  score {:.6}  protrusion {:.3}",
                p.vertex.0, q.x, q.y, q.z, p.score, p.protrusion
            );
        }
    }
    Ok(())
}
