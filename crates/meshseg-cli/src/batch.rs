//! `meshseg batch`: segment many meshes into one output folder, in parallel.
//!
//! Each mesh is segmented exactly as `meshseg segment` does (same labels, bit for bit, at any
//! thread count). A mesh that cannot be read or segmented is reported and skipped; the others
//! go on, and the exit status is non-zero when any failed. A failed mesh leaves no output
//! file, since every file is written atomically and only after its mesh was segmented.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use meshseg::mesh::io::{Format, write_mesh_with_labels};
use meshseg::mesh::write_seg;
use meshseg::{Params, segment};
use rayon::prelude::*;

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
    /// Also write the part tree of each mesh as `OUT/<stem>.tree.json` (as `meshseg segment
    /// --tree`).
    #[arg(long)]
    tree: bool,
    /// Print a JSON list of the results on stdout (in input order) instead of text.
    #[arg(long)]
    json: bool,
    /// Refuse files with harmless deviations that are otherwise read with a warning (see
    /// `meshseg info`), weld exact copies only (not near-coincident vertices), and do not weld
    /// OFF/PLY triangle soups.
    #[arg(long)]
    strict: bool,
}

/// What became of one mesh.
struct Outcome {
    mesh: PathBuf,
    seg: PathBuf,
    result: Result<Done, String>,
}

/// A mesh segmented, or skipped because its labels were already there.
enum Done {
    Skipped,
    Segmented {
        faces: usize,
        labels: u32,
        seconds: f64,
    },
}

/// The mesh files of `inputs`: files as given, folders expanded to their mesh files in name
/// order.
fn mesh_files(inputs: &[PathBuf]) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    for input in inputs {
        if input.is_dir() {
            let mut found: Vec<PathBuf> = std::fs::read_dir(input)
                .with_context(|| format!("reading folder {}", input.display()))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| {
                    p.is_file()
                        && p.extension()
                            .and_then(|e| e.to_str())
                            .and_then(Format::from_extension)
                            .is_some()
                })
                .collect();
            found.sort();
            if found.is_empty() {
                bail!("folder {} holds no mesh file", input.display());
            }
            files.extend(found);
        } else {
            files.push(input.clone());
        }
    }
    Ok(files)
}

pub fn run(args: Args) -> Result<()> {
    let t0 = Instant::now();
    // A bad `--without` is refused before any mesh is read.
    let params = args.method.params()?;
    let files = mesh_files(&args.inputs)?;
    // One output name per mesh: two meshes with one stem would overwrite each other.
    let mut stems: BTreeMap<String, &Path> = BTreeMap::new();
    let mut jobs: Vec<(&Path, PathBuf)> = Vec::with_capacity(files.len());
    for f in &files {
        let stem = f
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .with_context(|| format!("{} has no file name", f.display()))?;
        jobs.push((f, args.out_dir.join(format!("{stem}.seg"))));
        if let Some(other) = stems.insert(stem.clone(), f) {
            bail!(
                "{} and {} would both write {stem}.seg into {}",
                other.display(),
                f.display(),
                args.out_dir.display()
            );
        }
    }
    // A mesh file among the outputs (`--ply` or `--glb` into the meshes' own folder) would be
    // overwritten: refused before anything is written.
    let out_dir = std::fs::canonicalize(&args.out_dir).ok();
    for (stem, mesh) in &stems {
        let (Some(dir), Ok(mesh_abs)) = (&out_dir, std::fs::canonicalize(mesh)) else {
            continue;
        };
        for (on, ext) in [(args.ply, "ply"), (args.glb, "glb")] {
            if on && dir.join(format!("{stem}.{ext}")) == mesh_abs {
                bail!(
                    "--{ext} would overwrite the input mesh {}: choose another --out-dir",
                    mesh.display()
                );
            }
        }
    }
    std::fs::create_dir_all(&args.out_dir)
        .with_context(|| format!("creating {}", args.out_dir.display()))?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.unwrap_or(0))
        .build()
        .context("starting the worker threads")?;
    let total = files.len();
    let finished = AtomicUsize::new(0);
    let outcomes: Vec<Outcome> = pool.install(|| {
        jobs.into_par_iter()
            .map(|(mesh, seg)| {
                let result = one(&args, &params, mesh, &seg).map_err(|e| format!("{e:#}"));
                let n = finished.fetch_add(1, Ordering::Relaxed) + 1;
                let at = t0.elapsed().as_secs_f64();
                match &result {
                    Ok(Done::Skipped) => eprintln!(
                        "[{n:>5}/{total}] [{at:8.2}s] {} skipped: {} exists",
                        mesh.display(),
                        seg.display()
                    ),
                    Ok(Done::Segmented {
                        faces,
                        labels,
                        seconds,
                    }) => eprintln!(
                        "[{n:>5}/{total}] [{at:8.2}s] {}: {labels} labels, {faces} faces, \
                         {seconds:.2} s",
                        mesh.display(),
                    ),
                    Err(e) => eprintln!("[{n:>5}/{total}] [{at:8.2}s] error: {e}"),
                }
                Outcome {
                    mesh: mesh.to_path_buf(),
                    seg,
                    result,
                }
            })
            .collect()
    });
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
fn one(args: &Args, params: &Params, mesh_path: &Path, seg_path: &Path) -> Result<Done> {
    if args.skip_existing && seg_path.is_file() {
        return Ok(Done::Skipped);
    }
    let t = Instant::now();
    let mesh = meshseg::mesh::read_mesh_with(
        mesh_path,
        &meshseg::mesh::ReadOptions::DEFAULT.with_strict(args.strict),
    )?
    .0;
    let seg =
        segment(&mesh, params).with_context(|| format!("segmenting {}", mesh_path.display()))?;
    let seconds = t.elapsed().as_secs_f64();
    let out = |ext: &str| seg_path.with_extension(ext);
    let name = mesh_path.display().to_string();
    let (labels, num_labels) = crate::segment::labels_of(&seg, args.parts, mesh_path);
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
