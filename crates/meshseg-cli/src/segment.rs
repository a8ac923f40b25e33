//! `meshseg segment`.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use meshseg::explain::Explain;
use meshseg::mesh::io::write_mesh_with_labels;
use meshseg::mesh::{TriMesh, VertexOrder, read_seg, write_mesh, write_seg};
use meshseg::{Params, segment};

pub use meshseg_cli::method::Method;

/// Arguments of `meshseg segment`.
#[derive(clap::Args)]
pub struct Args {
    /// The mesh file (off, or any format `meshseg info` reads).
    mesh: PathBuf,
    /// Write the face labels here (`.seg`: one label per line, in face order; 0 is the body).
    #[arg(short = 'o', long = "output", value_name = "OUT.seg")]
    output: Option<PathBuf>,
    /// Write the mesh coloured by segment as binary PLY (per-face colours).
    #[arg(long, value_name = "COLOURED.ply")]
    ply: Option<PathBuf>,
    /// Write the mesh as glTF binary with one node (and material) per segment.
    #[arg(long, value_name = "PARTS.glb")]
    glb: Option<PathBuf>,
    /// Write one OFF file per segment into this folder (created if missing):
    /// `<mesh stem>_<label>.off`, vertices renumbered, faces in their original order.
    #[arg(long, value_name = "DIR")]
    split_dir: Option<PathBuf>,
    #[command(flatten)]
    method: Method,
    /// Write a JSON report of the feature points, marching paths, section areas, R_k and
    /// chosen boundaries (see `meshseg::explain` for the fields).
    #[arg(long, value_name = "FILE.json")]
    explain: Option<PathBuf>,
    /// Also write a PNG preview of the result (as `meshseg render --explain`: three views,
    /// 512x512, feature points and cut contours drawn).
    #[arg(long, value_name = "OUT.png")]
    png: Option<PathBuf>,
    /// Also write an interactive 3D view (one HTML file that works offline: orbit, zoom, one
    /// colour per segment, feature points and cut contours switched on and off).
    #[arg(long, value_name = "OUT.html")]
    html: Option<PathBuf>,
    /// A reference segmentation (.seg, e.g. a human one) shown beside ours in `--html`.
    #[arg(long, value_name = "SEG", requires = "html")]
    reference: Option<PathBuf>,
    /// Cut the labelling with N segments from the part tree (the body and N - 1 parts)
    /// instead of the automatic one; where the tree holds fewer (or needs more), the nearest
    /// count it holds, with a warning. Applies to every output.
    #[arg(long, value_name = "N", value_parser = parts_parser, allow_negative_numbers = true)]
    parts: Option<usize>,
    /// Cut the labelling at salience T from the part tree instead of the automatic one: every
    /// part whose salience (its area share weighted by how far it protrudes, as in `--tree`)
    /// is at least T and whose parent is in. Applies to every output.
    #[arg(long, value_name = "T", value_parser = salience_parser, allow_negative_numbers = true, conflicts_with = "parts")]
    salience: Option<f64>,
    /// Write the part tree as JSON: every candidate part with its parent, kind, score, size
    /// and the part count at which it appears (see `meshseg::explain` for the fields).
    #[arg(long, value_name = "FILE.json")]
    tree: Option<PathBuf>,
    /// Print a JSON summary on stdout instead of text.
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
    for out in [
        &args.output,
        &args.explain,
        &args.png,
        &args.html,
        &args.tree,
    ]
    .into_iter()
    .flatten()
    {
        if out == &args.mesh {
            bail!("output {} would overwrite the input mesh", out.display());
        }
    }
    // Every output's folder must exist before anything is written.
    for out in [
        &args.output,
        &args.explain,
        &args.png,
        &args.html,
        &args.tree,
        &args.ply,
        &args.glb,
    ]
    .into_iter()
    .flatten()
    {
        let dir = out.parent().filter(|d| !d.as_os_str().is_empty());
        if let Some(d) = dir.filter(|d| !d.is_dir()) {
            bail!(
                "{}: the folder {} does not exist (nothing was written)",
                out.display(),
                d.display()
            );
        }
    }
    for (p, ext) in [(&args.ply, "ply"), (&args.glb, "glb")] {
        if let Some(p) = p
            && p.extension()
                .and_then(|e| e.to_str())
                .map(str::to_ascii_lowercase)
                != Some(ext.to_string())
        {
            bail!("{} must end in .{ext}", p.display());
        }
    }
    let params = args.method.params()?;
    let mesh = meshseg::mesh::read_mesh_with(
        &args.mesh,
        &meshseg::mesh::ReadOptions::DEFAULT.with_strict(args.strict),
    )?
    .0;
    let read_seconds = t0.elapsed().as_secs_f64();
    let reference = match &args.reference {
        Some(p) => Some(read_seg(p, Some(mesh.num_faces()))?),
        None => None,
    };
    eprintln!(
        "[{:6.2}s] read {} ({} vertices, {} faces)",
        t0.elapsed().as_secs_f64(),
        args.mesh.display(),
        mesh.num_vertices(),
        mesh.num_faces()
    );
    let seg =
        segment(&mesh, &params).with_context(|| format!("segmenting {}", args.mesh.display()))?;
    eprintln!(
        "[{:6.2}s] segmented: {} feature points, {} labels",
        t0.elapsed().as_secs_f64(),
        seg.features.len(),
        seg.num_labels
    );
    let (labels, num_labels) = labels_of(&seg, cut_of(args.parts, args.salience), &args.mesh);
    if let Some(path) = &args.tree {
        write_tree(path, &seg, &args.mesh.display().to_string())?;
        eprintln!(
            "[{:6.2}s] wrote {}",
            t0.elapsed().as_secs_f64(),
            path.display()
        );
    }
    if let Some(out) = &args.output {
        write_seg(out, &labels)?;
        eprintln!(
            "[{:6.2}s] wrote {}",
            t0.elapsed().as_secs_f64(),
            out.display()
        );
    }
    for p in [&args.ply, &args.glb].into_iter().flatten() {
        write_mesh_with_labels(p, &mesh, Some(&labels))?;
        eprintln!(
            "[{:6.2}s] wrote {}",
            t0.elapsed().as_secs_f64(),
            p.display()
        );
    }
    if let Some(dir) = &args.split_dir {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        let stem = args
            .mesh
            .file_stem()
            .map_or("mesh".into(), |s| s.to_string_lossy().into_owned());
        for label in 0..num_labels {
            let faces = mesh.faces().iter().zip(&labels);
            let part = mesh
                .submesh(
                    faces.filter(|&(_, &l)| l == label).map(|(t, _)| *t),
                    VertexOrder::FirstUse,
                )?
                .mesh;
            if part.num_faces() == 0 {
                continue;
            }
            let p = dir.join(format!("{stem}_{label}.off"));
            write_mesh(&p, &part)?;
        }
        eprintln!(
            "[{:6.2}s] wrote {} parts into {}",
            t0.elapsed().as_secs_f64(),
            num_labels,
            dir.display()
        );
    }
    // The report, for `--explain` and for the preview's overlays.
    let ex = (args.explain.is_some() || args.png.is_some() || args.html.is_some()).then(|| {
        explain_of(
            &seg,
            &args.mesh.display().to_string(),
            &args.method,
            &params,
        )
    });
    if let (Some(path), Some(ex)) = (&args.explain, &ex) {
        write_explain(path, ex)?;
        eprintln!(
            "[{:6.2}s] wrote {}",
            t0.elapsed().as_secs_f64(),
            path.display()
        );
    }
    if let (Some(png), Some(ex)) = (&args.png, &ex) {
        write_preview(&mesh, &labels, ex, png)?;
        eprintln!(
            "[{:6.2}s] wrote {}",
            t0.elapsed().as_secs_f64(),
            png.display()
        );
    }
    if let Some(html) = &args.html {
        let reference = reference
            .as_deref()
            .zip(args.reference.as_ref())
            .map(|(r, p)| {
                (
                    p.file_name()
                        .map_or("reference".into(), |n| n.to_string_lossy()),
                    r,
                )
            });
        crate::render::write_html(
            &mesh,
            &labels,
            // A salience cut is no count of the slider: the page shows it alone.
            args.salience
                .is_none()
                .then(|| (seg.tree(), args.parts.unwrap_or(seg.tree().auto_parts()))),
            reference.as_ref().map(|(n, r)| (n.as_ref(), *r)),
            ex.as_ref(),
            &args.mesh.display().to_string(),
            html,
        )?;
        eprintln!(
            "[{:6.2}s] wrote {}",
            t0.elapsed().as_secs_f64(),
            html.display()
        );
    }
    let mut sizes = vec![0usize; num_labels as usize];
    for &l in &labels {
        sizes[l as usize] += 1;
    }
    if args.json {
        let v = serde_json::json!({
            "mesh": args.mesh.display().to_string(),
            "preset": args.method.name(),
            "faces": mesh.num_faces(),
            "features": seg.features.len(),
            "labels_count": num_labels,
            "faces_per_label": sizes,
            "seconds": t0.elapsed().as_secs_f64(),
            "timings": timings_json(read_seconds, &seg.times),
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        println!("mesh:      {}", args.mesh.display());
        println!("preset:    {}", args.method.name());
        println!("features:  {}", seg.features.len());
        let parts = num_labels.saturating_sub(1);
        println!(
            "labels:    {} (body + {parts} part{})",
            num_labels,
            if parts == 1 { "" } else { "s" }
        );
        for (l, n) in sizes.iter().enumerate() {
            println!("  label {l:3}: {n} faces");
        }
    }
    Ok(())
}

/// The `"timings"` object of `--json`: wall seconds of the read and of each stage
/// ([`meshseg::StageTimes`]), marked as not deterministic.
pub fn timings_json(read_seconds: f64, times: &meshseg::StageTimes) -> serde_json::Value {
    let mut m = serde_json::Map::new();
    m.insert("deterministic".into(), false.into());
    m.insert("unit".into(), "wall seconds".into());
    m.insert("read".into(), read_seconds.into());
    for (name, s) in times.stages() {
        m.insert(name.into(), s.into());
    }
    serde_json::Value::Object(m)
}

/// The `--explain` report of a segmentation made by `method` (with its `params`).
pub fn explain_of(
    seg: &meshseg::Segmentation,
    mesh_name: &str,
    method: &Method,
    params: &Params,
) -> Explain {
    let step = params.ring.march.step(seg.area);
    let threshold = params.ring.march.boundary.threshold;
    Explain::new(seg, mesh_name, &method.name(), threshold, step)
}

/// Writes the `--explain` report as JSON (atomically).
pub fn write_explain(path: &std::path::Path, ex: &Explain) -> Result<()> {
    let text = serde_json::to_string_pretty(ex)?;
    meshseg::mesh::io::write_atomic(path, |w| w.write_all(text.as_bytes()))?;
    Ok(())
}

/// Writes the `--png` preview: three views, 512x512, feature points and cut contours drawn.
pub fn write_preview(
    mesh: &TriMesh,
    labels: &[u32],
    ex: &Explain,
    path: &std::path::Path,
) -> Result<()> {
    crate::render::write_png(
        mesh,
        Some(labels),
        Some(ex),
        3,
        (512, 512),
        false,
        false,
        path,
    )
}

/// Parses `--parts`: a whole number of at least 1.
pub fn parts_parser(s: &str) -> Result<usize, String> {
    match s.trim().parse::<usize>() {
        Ok(0) => Err("the part count must be at least 1 (the body alone)".into()),
        Ok(n) => Ok(n),
        Err(_) => Err(format!(
            "'{s}' is not a part count: give a whole number of at least 1"
        )),
    }
}

/// Parses `--salience`: a finite number.
pub fn salience_parser(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(t) if t.is_finite() => Ok(t),
        _ => Err(format!(
            "'{s}' is not a salience: give a number such as 0.01"
        )),
    }
}

/// The cut of `--parts N` or `--salience T` (`None`: the automatic labelling).
pub fn cut_of(parts: Option<usize>, salience: Option<f64>) -> Option<meshseg::Cut> {
    parts
        .map(meshseg::Cut::Parts)
        .or(salience.map(meshseg::Cut::Salience))
}

/// The labels to write: the automatic ones, or the labelling `cut` from the part tree (with
/// `--parts N` the nearest count it holds, with a warning).
pub fn labels_of(
    seg: &meshseg::Segmentation,
    cut: Option<meshseg::Cut>,
    mesh: &std::path::Path,
) -> (Vec<u32>, u32) {
    let labels = match cut {
        None | Some(meshseg::Cut::Auto) => return (seg.labels.clone(), seg.num_labels),
        Some(meshseg::Cut::Parts(n)) => {
            let tree = seg.tree();
            let (lo, hi, got) = (tree.min_parts(), tree.max_parts(), tree.nearest_parts(n));
            if got != n {
                eprintln!(
                    "warning: {}: --parts {n}: the part tree holds {lo} to {hi} segments; writing {got}",
                    mesh.display()
                );
            }
            seg.labels_with_parts(n)
        }
        Some(meshseg::Cut::Salience(t)) => seg.labels_with_salience(t),
    };
    let count = labels.iter().copied().max().map_or(0, |m| m + 1);
    (labels, count)
}

/// Writes the `--tree` report as JSON (atomically).
pub fn write_tree(path: &std::path::Path, seg: &meshseg::Segmentation, mesh: &str) -> Result<()> {
    let report = meshseg::explain::TreeReport::new(seg, mesh);
    let text = serde_json::to_string_pretty(&report)?;
    meshseg::mesh::io::write_atomic(path, |w| w.write_all(text.as_bytes()))?;
    Ok(())
}
