//! `meshseg batch`: segment many meshes into one output folder, in parallel.
//!
//! The loop (folders, output names, `--skip-existing`, per-file errors, progress) is
//! [`meshseg::batch`]'s; this file adds the options and the files beside the labels.
//! Each mesh is segmented exactly as `meshseg segment` does (same labels, bit for bit, at any
//! thread count). A mesh that cannot be read or segmented is reported and skipped; the others
//! go on, and the exit status is non-zero when any failed. A failed mesh leaves no output
//! file, since every file is written atomically and only after its mesh was segmented.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Result, bail};
use meshseg::Params;
use meshseg::batch::{self, BatchOptions, Done, Job, Segmented};
use meshseg::mesh::io::write_mesh_with_labels;
use meshseg::mesh::write_seg;

use crate::segment::{Method, explain_of, write_explain, write_preview};

/// Arguments of `meshseg batch`.
#[derive(clap::Args)]
pub struct Args {
    /// Mesh files, or folders whose mesh files (off, obj, ply, stl, gltf, glb; not in
    /// subfolders) are all taken, in name order.
    #[arg(required = true, value_name = "MESH|DIR")]
    inputs: Vec<PathBuf>,
    /// The output folder (created if missing): `<stem>.seg` per mesh, and the files asked
    /// for below beside it.
    #[arg(long, value_name = "DIR")]
    out_dir: PathBuf,
    #[command(flatten)]
    method: Method,
    /// Also write `<stem>.ply`, the mesh coloured by segment.
    #[arg(long)]
    ply: bool,
    /// Also write `<stem>.glb`, one node per segment.
    #[arg(long)]
    glb: bool,
    /// Also write `<stem>.png`, the preview of `meshseg segment --png`.
    #[arg(long)]
    png: bool,
    /// Also write `<stem>.json`, the report of `meshseg segment --explain`.
    #[arg(long)]
    explain: bool,
    /// Leave out meshes whose `<stem>.seg` is already in the output folder (to resume an
    /// interrupted batch).
    #[arg(long)]
    skip_existing: bool,
    /// Number of worker threads (default: one per core). The labels do not depend on it.
    #[arg(short = 'j', long, value_name = "N")]
    jobs: Option<usize>,
    /// Write the labelling with N segments cut from the part tree instead of the automatic
    /// one (as `meshseg segment --parts`).
    #[arg(long, value_name = "N", value_parser = crate::segment::parts_parser, allow_negative_numbers = true)]
    parts: Option<usize>,
    /// Write the labelling cut at salience T from the part tree instead of the automatic one
    /// (as `meshseg segment --salience`).
    #[arg(long, value_name = "T", value_parser = crate::segment::salience_parser, allow_negative_numbers = true, conflicts_with = "parts")]
    salience: Option<f64>,
    /// Also write the part tree of each mesh as `OUT/<stem>.tree.json` (as `meshseg segment
    /// --tree`).
    #[arg(long)]
    tree: bool,
    /// Print a JSON list of the results on stdout (in input order) instead of text.
    #[arg(long)]
    json: bool,
    /// Refuse files with harmless deviations that are otherwise read with a warning (see
    /// `meshseg info`), and keep the vertices as written: OFF and PLY unwelded, STL, OBJ and
    /// glTF with exact copies merged only (no near-coincident vertices).
    #[arg(long)]
    strict: bool,
}

pub fn run(args: Args) -> Result<()> {
    let t0 = Instant::now();
    // A bad `--without` is refused before any mesh is read.
    let params = args.method.params()?;
    let files = batch::mesh_files(&args.inputs)?;
    // One output name per mesh; no output may overwrite an input mesh. Refused before
    // anything is written.
    let jobs = batch::jobs(&files, &args.out_dir)?;
    let extras: Vec<&str> = [(args.ply, "ply"), (args.glb, "glb")]
        .into_iter()
        .filter_map(|(on, ext)| on.then_some(ext))
        .collect();
    batch::check_outputs(&jobs, &extras)?;
    batch::create_out_dir(&args.out_dir)?;
    let total = files.len();
    let options = BatchOptions::DEFAULT
        .with_skip_existing(args.skip_existing)
        .with_threads(args.jobs);
    let outcomes = batch::run(
        jobs,
        &options,
        |job| one(&args, &params, job).map_err(|e| format!("{e:#}")),
        |p| {
            let (n, at, mesh) = (p.finished, p.elapsed, p.outcome.mesh.display());
            match &p.outcome.result {
                Ok(Done::Skipped) => eprintln!(
                    "[{n:>5}/{total}] [{at:8.2}s] {mesh} skipped: {} exists",
                    p.outcome.seg.display()
                ),
                Ok(Done::Segmented {
                    faces,
                    labels,
                    seconds,
                }) => eprintln!(
                    "[{n:>5}/{total}] [{at:8.2}s] {mesh}: {labels} labels, {faces} faces, \
                     {seconds:.2} s",
                ),
                Err(e) => eprintln!("[{n:>5}/{total}] [{at:8.2}s] error: {e}"),
            }
        },
    )?;
    let failed = outcomes.iter().filter(|o| o.result.is_err()).count();
    let skipped = outcomes
        .iter()
        .filter(|o| matches!(o.result, Ok(Done::Skipped)))
        .count();
    if args.json {
        let list: Vec<serde_json::Value> = outcomes
            .iter()
            .map(|o| match &o.result {
                Ok(Done::Skipped) => serde_json::json!({
                    "mesh": o.mesh.display().to_string(),
                    "seg": o.seg.display().to_string(),
                    "skipped": true,
                }),
                Ok(Done::Segmented {
                    faces,
                    labels,
                    seconds,
                }) => serde_json::json!({
                    "mesh": o.mesh.display().to_string(),
                    "seg": o.seg.display().to_string(),
                    "skipped": false,
                    "faces": faces,
                    "labels_count": labels,
                    "seconds": seconds,
                }),
                Err(e) => serde_json::json!({
                    "mesh": o.mesh.display().to_string(),
                    "error": e,
                }),
            })
            .collect();
        println!("{}", serde_json::to_string_pretty(&list)?);
    } else {
        println!(
            "{total} mesh{}: {} segmented, {skipped} skipped, {failed} failed, in {:.2} s; \
             labels in {}",
            if total == 1 { "" } else { "es" },
            total - skipped - failed,
            t0.elapsed().as_secs_f64(),
            args.out_dir.display()
        );
        for o in &outcomes {
            if let Err(e) = &o.result {
                println!("failed: {e}");
            }
        }
    }
    if failed > 0 {
        bail!(
            "{failed} of {total} mesh{} failed (listed above)",
            if total == 1 { "" } else { "es" }
        );
    }
    Ok(())
}

/// Segments one mesh and writes its files.
fn one(args: &Args, params: &Params, job: &Job) -> Result<Done> {
    let Segmented {
        mesh,
        segmentation: seg,
        seconds,
    } = batch::read_and_segment(job, params, args.strict)?;
    let (mesh_path, seg_path) = (&job.mesh, &job.seg);
    let out = |ext: &str| job.output(ext);
    let name = mesh_path.display().to_string();
    let (labels, num_labels) = crate::segment::labels_of(
        &seg,
        crate::segment::cut_of(args.parts, args.salience),
        mesh_path,
    );
    if args.tree {
        crate::segment::write_tree(&out("tree.json"), &seg, &name)?;
    }
    if args.explain || args.png {
        let ex = explain_of(&seg, &name, &args.method, params);
        if args.explain {
            write_explain(&out("json"), &ex)?;
        }
        if args.png {
            write_preview(&mesh, &labels, &ex, &out("png"))?;
        }
    }
    if args.ply {
        write_mesh_with_labels(out("ply"), &mesh, Some(&labels))?;
    }
    if args.glb {
        write_mesh_with_labels(out("glb"), &mesh, Some(&labels))?;
    }
    // The labels last: with `--skip-existing`, a mesh whose `.seg` exists has all its files.
    write_seg(seg_path, &labels)?;
    Ok(Done::Segmented {
        faces: mesh.num_faces(),
        labels: num_labels,
        seconds,
    })
}
