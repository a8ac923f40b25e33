//! `meshseg convert`.

use std::path::PathBuf;

use anyhow::{Context, Result};
use meshseg::mesh::io::{Format, ReadOptions, Weld, read_mesh_with, write_mesh_as};
use meshseg::mesh::read_seg;

/// Arguments of `meshseg convert`.
#[derive(clap::Args)]
pub struct Args {
    /// The input mesh (off, obj, ply, stl, gltf, glb; chosen by extension).
    input: PathBuf,
    /// The output mesh (off, obj, ply, stl, gltf, glb; chosen by extension). Written
    /// atomically: on any error no output file is left behind.
    output: PathBuf,
    /// A segmentation (`.seg`, one label per face of the input) to colour the output by:
    /// per-face colours in PLY and OFF, one node and material per label in glTF/GLB, a group
    /// per label run in OBJ (STL cannot hold colours).
    #[arg(long)]
    seg: Option<PathBuf>,
    /// Read the input as this format instead of guessing from its extension.
    #[arg(long, value_parser = parse_format)]
    from: Option<Format>,
    /// Do not merge coincident vertices of the input, in any format (welding keeps the face
    /// order, so a `.seg` file still matches).
    #[arg(long)]
    no_weld: bool,
    /// Refuse files with harmless deviations that are otherwise read with a warning (see
    /// `meshseg info`), and keep the vertices as written: OFF and PLY unwelded, STL, OBJ and
    /// glTF with exact copies merged only (no near-coincident vertices).
    #[arg(long)]
    strict: bool,
}

fn parse_format(s: &str) -> Result<Format, String> {
    Format::from_extension(s)
        .ok_or_else(|| format!("unknown format {s:?}: expected off, obj, ply, stl, gltf or glb"))
}

pub fn run(args: Args) -> Result<()> {
    let out_format = Format::from_path(&args.output).with_context(|| {
        format!(
            "cannot choose the output format of {}",
            args.output.display()
        )
    })?;
    let options = ReadOptions::DEFAULT
        .with_format(args.from)
        .with_weld(if args.no_weld {
            Weld::Never
        } else {
            Weld::Auto
        })
        .with_strict(args.strict);
    let (mesh, report) = read_mesh_with(&args.input, &options)?;
    if let Some(w) = report.weld
        && w.merged > 0
    {
        tracing::info!(merged = w.merged, "welded coincident vertices");
    }
    let labels = match &args.seg {
        Some(p) => Some(read_seg(p, Some(mesh.num_faces())).with_context(|| {
            format!(
                "reading segmentation {} for mesh {}",
                p.display(),
                args.input.display()
            )
        })?),
        None => None,
    };
    write_mesh_as(&args.output, &mesh, labels.as_deref(), out_format)?;
    eprintln!(
        "wrote {} ({} vertices, {} faces{})",
        args.output.display(),
        mesh.num_vertices(),
        mesh.num_faces(),
        match &labels {
            Some(l) => {
                let mut u = l.clone();
                u.sort_unstable();
                u.dedup();
                format!(", {} segments", u.len())
            }
            None => String::new(),
        }
    );
    Ok(())
}
