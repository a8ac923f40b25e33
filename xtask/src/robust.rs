//! `cargo xtask robust`: how much the labels of every benchmark model move when the mesh is
//! moved, made noisy or subdivided, and what that does to the benchmark score.
//!
//! ```text
//! cargo xtask robust [--data DIR] [--preset paper|default] [--without NAME,...] [--keep-meshes]
//!                    [--models IDS] [--every K] [--seed N] [--out DIR] [--write-results]
//! ```
//!
//! Every model is segmented as it is (the *unperturbed* labels) and after each of four
//! perturbations ([`Perturbation`]):
//! - `rigid`: a seeded uniformly random rotation (about the origin), a scale of
//!   [`RIGID_SCALE`] and a translation of [`RIGID_DIAGONALS`] diagonals of the scaled mesh's
//!   bounding box in a seeded random direction (the same faces);
//! - `noise-0.1`, `noise-0.3`: seeded Gaussian noise on every vertex coordinate, of standard
//!   deviation 0.1 and 0.3 mean edge lengths (`TriMesh::mean_edge_length`, over face
//!   corners). Both draw the same normal deviates, so the 0.3 displacement of a vertex is
//!   exactly three times its 0.1 displacement (the same faces);
//! - `subdivide`: one midpoint subdivision (every triangle into four, `crate::scale`); the
//!   label of an original face is the label most of its four children got, ties to the
//!   lowest label (the centre child has no special role).
//!
//! For each perturbation and model two numbers are measured, on the original faces:
//! - the Rand Index error between the unperturbed and the perturbed labels
//!   (`Contingency::rand_index` of benchmark-eval, with both labellings normalised as the
//!   benchmark normalises a method's output: it counts face pairs, as the benchmark's
//!   evaluator does, not areas); 0 means the same parts;
//! - the benchmark score of the perturbed labels: their RI error against the model's human
//!   segmentations (the benchmark protocol of `cargo xtask bench-psb`).
//!
//! Seeds: `--seed` (default [`DEFAULT_SEED`]) is printed; each model's perturbation draws
//! from a SplitMix64 stream seeded by the seed, the model id and the perturbation
//! ([`model_seed`]), so a model's numbers do not depend on which other models run nor on the
//! thread count (models run in parallel with rayon and are collected by id).
//!
//! Into `--out` (default `target/robust` in the workspace) go `robust.md` (the tables, also
//! on stdout), `per_model.csv`, `categories.csv`, `robust.json` and `robust.svg` (a bar
//! chart of the mean RI error per category and perturbation). `--write-results` puts the
//! tables into `docs/results.md` (or the file of `--results`) as its robustness section,
//! between two marker comments, replacing that section if it is there and leaving the rest of
//! the page as it is; with the date, the revision and the data folder, as `cargo xtask
//! ablate` writes its page.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use meshseg::Params;
use meshseg_benchmark_eval::{
    EvalMesh, PsbDataset, PsbModel, Segmentation, category, evaluate_model,
};
use meshseg_mesh_core::{DVec3, TriMesh};
use rayon::prelude::*;
use serde_json::{Value, json};

use crate::ablate::utc_date;
use crate::bench_psb::{self, method, output::RunInfo};

/// The default `--seed`.
pub const DEFAULT_SEED: u64 = 28;
/// The scale of the rigid motion.
pub const RIGID_SCALE: f64 = 37.0;
/// The length of the rigid motion's translation, in bounding-box diagonals of the scaled mesh.
pub const RIGID_DIAGONALS: f64 = 3.0;

/// The first line of the robustness section of the results page.
const BEGIN: &str = "<!-- robust: begin (written by `cargo xtask robust --write-results`) -->";
/// Its last line.
const END: &str = "<!-- robust: end -->";

/// Arguments of `cargo xtask robust`.
#[derive(clap::Args)]
pub struct Args {
    /// The benchmark folder (default: ../shared/psb beside the workspace, when it exists).
    #[arg(long, value_name = "DIR")]
    pub data: Option<PathBuf>,
    /// `--preset` and `--without`, as `meshseg segment`'s.
    #[command(flatten)]
    pub method: meshseg_cli::method::Method,
    /// Only these model ids, e.g. `1,2,21-30`.
    #[arg(long, visible_alias = "only", value_name = "IDS")]
    pub models: Option<String>,
    /// Only every K-th model of the selection, in id order (the first, the K+1-th, ...).
    #[arg(long, value_name = "K", value_parser = clap::value_parser!(u64).range(1..))]
    pub every: Option<u64>,
    /// The seed of the perturbations.
    #[arg(long, default_value_t = DEFAULT_SEED)]
    pub seed: u64,
    /// Output folder (default: target/robust in the workspace).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Put the tables into the results page (`docs/results.md`, or the file of --results) as
    /// its robustness section.
    #[arg(long)]
    pub write_results: bool,
    /// The results page for --write-results.
    #[arg(long, value_name = "FILE", requires = "write_results")]
    pub results: Option<PathBuf>,
    /// Also write every perturbed mesh, `<out>/meshes/<id>-<perturbation>.off` (to look at
    /// or segment a model that moves: `meshseg segment ... --explain`).
    #[arg(long)]
    pub keep_meshes: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// A perturbation of a mesh.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Perturbation {
    /// Random rotation, scale [`RIGID_SCALE`], translation of [`RIGID_DIAGONALS`] diagonals.
    Rigid,
    /// Gaussian vertex noise of 0.1 mean edge lengths per coordinate.
    Noise01,
    /// Gaussian vertex noise of 0.3 mean edge lengths per coordinate.
    Noise03,
    /// One midpoint subdivision, labels mapped back by majority.
    Subdivide,
}

impl Perturbation {
    /// All of them, in table order.
    pub const ALL: [Perturbation; 4] = [
        Perturbation::Rigid,
        Perturbation::Noise01,
        Perturbation::Noise03,
        Perturbation::Subdivide,
    ];

    /// Its name in CSV and JSON.
    pub fn key(self) -> &'static str {
        match self {
            Perturbation::Rigid => "rigid",
            Perturbation::Noise01 => "noise-0.1",
            Perturbation::Noise03 => "noise-0.3",
            Perturbation::Subdivide => "subdivide",
        }
    }

    /// Its name in tables.
    pub fn label(self) -> &'static str {
        match self {
            Perturbation::Rigid => "rigid",
            Perturbation::Noise01 => "noise 0.1",
            Perturbation::Noise03 => "noise 0.3",
            Perturbation::Subdivide => "subdivision",
        }
    }

    fn stream(self) -> u64 {
        match self {
            Perturbation::Rigid => 1,
            // Both noise levels draw the same deviates.
            Perturbation::Noise01 | Perturbation::Noise03 => 2,
            Perturbation::Subdivide => 3,
        }
    }
}

pub use test_meshes::shapes::Rng;

/// The seed of one model's perturbation: `seed`, the model id and the perturbation mixed by
/// SplitMix64.
pub fn model_seed(seed: u64, id: u32, p: Perturbation) -> u64 {
    let mut r = Rng::new(seed ^ (u64::from(id) << 8) ^ p.stream());
    r.next_u64()
}

/// A rigid motion with scale: `x -> scale * rotate(x) + translation`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion {
    /// The rotation, a unit quaternion `(w, x, y, z)`.
    pub rotation: [f64; 4],
    /// The scale.
    pub scale: f64,
    /// The translation.
    pub translation: DVec3,
}

impl Motion {
    /// A uniformly random rotation (Shoemake's method), scale [`RIGID_SCALE`], and a
    /// translation of [`RIGID_DIAGONALS`] diagonals of the scaled mesh in a uniformly random
    /// direction, drawn from `seed`.
    pub fn random(mesh: &TriMesh, seed: u64) -> Self {
        let mut r = Rng::new(seed);
        let (u1, u2, u3) = (r.f64(), r.f64(), r.f64());
        let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
        let (t2, t3) = (std::f64::consts::TAU * u2, std::f64::consts::TAU * u3);
        let rotation = [b * t3.cos(), a * t2.sin(), a * t2.cos(), b * t3.sin()];
        // A uniform direction: a normalised Gaussian vector (redrawn if it is tiny).
        let dir = loop {
            let (x, y) = r.normal_pair();
            let (z, _) = r.normal_pair();
            let d = DVec3::new(x, y, z);
            if d.length() > 1e-6 {
                break d.normalize();
            }
        };
        let scale = RIGID_SCALE;
        let translation = dir * (RIGID_DIAGONALS * scale * mesh.bounding_box().diagonal());
        Self {
            rotation,
            scale,
            translation,
        }
    }

    /// The image of `p`.
    pub fn apply(&self, p: DVec3) -> DVec3 {
        let [w, x, y, z] = self.rotation;
        let q = DVec3::new(x, y, z);
        let t = 2.0 * q.cross(p);
        let rotated = p + w * t + q.cross(t);
        self.scale * rotated + self.translation
    }

    /// The moved mesh (the same faces).
    pub fn mesh(&self, mesh: &TriMesh) -> Result<TriMesh> {
        let pos = mesh.positions().iter().map(|&p| self.apply(p)).collect();
        Ok(TriMesh::new(pos, mesh.faces().to_vec())?)
    }
}

/// The mesh with Gaussian noise of `sigma` mean edge lengths on every vertex coordinate,
/// drawn from `seed` (the same faces).
pub fn with_noise(mesh: &TriMesh, sigma: f64, seed: u64) -> Result<TriMesh> {
    let s = sigma * mesh.mean_edge_length();
    let mut r = Rng::new(seed);
    let pos = mesh
        .positions()
        .iter()
        .map(|&p| {
            let (x, y) = r.normal_pair();
            let (z, _) = r.normal_pair();
            p + s * DVec3::new(x, y, z)
        })
        .collect();
    Ok(TriMesh::new(pos, mesh.faces().to_vec())?)
}

/// Model `id`'s mesh under perturbation `p` with `seed`.
pub fn perturbed_mesh(mesh: &TriMesh, id: u32, p: Perturbation, seed: u64) -> Result<TriMesh> {
    let s = model_seed(seed, id, p);
    Ok(match p {
        Perturbation::Rigid => Motion::random(mesh, s).mesh(mesh)?,
        Perturbation::Noise01 => with_noise(mesh, 0.1, s)?,
        Perturbation::Noise03 => with_noise(mesh, 0.3, s)?,
        Perturbation::Subdivide => crate::scale::subdivide(mesh)?,
    })
}

/// The labels of `perturbed` (`mesh` under `p`), on `mesh`'s faces.
fn labels_of_perturbed(
    mesh: &TriMesh,
    perturbed: &TriMesh,
    p: Perturbation,
    params: &Params,
) -> Result<Vec<u32>> {
    let labels = segment(perturbed, params).with_context(|| format!("the {} mesh", p.key()))?;
    Ok(match p {
        Perturbation::Subdivide => crate::scale::map_back(&labels, 1, mesh.num_faces()),
        _ => labels,
    })
}

fn segment(mesh: &TriMesh, params: &Params) -> Result<Vec<u32>> {
    Ok(meshseg::segment(mesh, params)?.labels)
}

/// The Rand Index error between two labellings of `em`'s faces, both normalised as the
/// benchmark normalises a method's output.
pub fn labels_ri(em: &EvalMesh, a: &[u32], b: &[u32]) -> Result<f64> {
    let (a, b) = (em.prepare_normalized(a)?, em.prepare_normalized(b)?);
    Ok(em.contingency(&a, &b)?.rand_index())
}

/// One perturbation's numbers on one model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measure {
    /// RI error between the unperturbed and the perturbed labels.
    pub change: f64,
    /// RI error of the perturbed labels against the human segmentations.
    pub score: f64,
}

/// One model's numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelRow {
    /// The model id.
    pub id: u32,
    /// Its category (`"Other"` outside the benchmark's ids).
    pub category: &'static str,
    /// Its number of faces.
    pub faces: usize,
    /// RI error of the unperturbed labels against the human segmentations.
    pub score: f64,
    /// One per [`Perturbation::ALL`].
    pub perturbed: [Measure; 4],
}

/// Measures one model: its unperturbed labels and those of every perturbation; with `keep`,
/// each perturbed mesh is also written there as `<id>-<perturbation>.off`.
pub fn measure_model(
    model: &PsbModel,
    params: &Params,
    seed: u64,
    keep: Option<&Path>,
) -> Result<ModelRow> {
    let em = EvalMesh::new(&model.mesh, &model.topology)?;
    let refs = model
        .references
        .iter()
        .map(|(_, l)| em.prepare(l))
        .collect::<Result<Vec<_>, _>>()?;
    let score_of =
        |seg: &Segmentation| -> Result<f64> { Ok(evaluate_model(&em, seg, &refs)?.mean.ri) };
    let base = segment(&model.mesh, params).context("the unperturbed mesh")?;
    let base_seg = em.prepare_normalized(&base)?;
    let mut perturbed = [Measure {
        change: 0.0,
        score: 0.0,
    }; 4];
    for (slot, p) in perturbed.iter_mut().zip(Perturbation::ALL) {
        let m = perturbed_mesh(&model.mesh, model.id, p, seed)?;
        if let Some(dir) = keep {
            let path = dir.join(format!("{}-{}.off", model.id, p.key()));
            meshseg_mesh_core::io::write_mesh(&path, &m)
                .with_context(|| format!("writing {}", path.display()))?;
        }
        let labels = labels_of_perturbed(&model.mesh, &m, p, params)?;
        let seg = em.prepare_normalized(&labels)?;
        *slot = Measure {
            change: labels_ri(&em, &base, &labels)?,
            score: score_of(&seg)?,
        };
    }
    Ok(ModelRow {
        id: model.id,
        category: category(model.id).unwrap_or("Other"),
        faces: model.mesh.num_faces(),
        score: score_of(&base_seg)?,
        perturbed,
    })
}

/// Means and maxima over a group of models.
#[derive(Clone, Debug, PartialEq)]
pub struct Group {
    /// The category, or `overall`.
    pub name: String,
    /// Number of models.
    pub models: usize,
    /// Mean unperturbed score.
    pub score: f64,
    /// Per perturbation: mean change, largest change and the model with it, mean score.
    pub perturbed: [(f64, f64, u32, f64); 4],
}

fn group(name: &str, rows: &[&ModelRow]) -> Group {
    let n = rows.len().max(1) as f64;
    let mut perturbed = [(0.0, 0.0, 0u32, 0.0); 4];
    for (k, slot) in perturbed.iter_mut().enumerate() {
        let mean = rows.iter().map(|r| r.perturbed[k].change).sum::<f64>() / n;
        let (max, at) = rows
            .iter()
            .map(|r| (r.perturbed[k].change, r.id))
            .fold((f64::NEG_INFINITY, 0), |a, b| if b.0 > a.0 { b } else { a });
        let score = rows.iter().map(|r| r.perturbed[k].score).sum::<f64>() / n;
        *slot = (mean, max, at, score);
    }
    Group {
        name: name.to_owned(),
        models: rows.len(),
        score: rows.iter().map(|r| r.score).sum::<f64>() / n,
        perturbed,
    }
}

/// Per category in the benchmark's order (then `Other`), then `overall`.
pub fn groups(rows: &[ModelRow]) -> Vec<Group> {
    let mut names: Vec<&str> = meshseg_benchmark_eval::CATEGORIES
        .iter()
        .map(|c| c.0)
        .collect();
    names.push("Other");
    let mut out: Vec<Group> = names
        .iter()
        .filter_map(|&c| {
            let rs: Vec<&ModelRow> = rows.iter().filter(|r| r.category == c).collect();
            (!rs.is_empty()).then(|| group(c, &rs))
        })
        .collect();
    if !rows.is_empty() {
        out.push(group("overall", &rows.iter().collect::<Vec<_>>()));
    }
    out
}

/// The tables: headline numbers, the change per category (mean / max), the benchmark score
/// per category, the models that move most.
pub fn markdown(rows: &[ModelRow], seed: u64, method: &str) -> String {
    let gs = groups(rows);
    let mut s = String::new();
    let Some(all) = gs.last() else {
        return s;
    };
    let [rigid, n1, n3, sub] = all.perturbed;
    let _ = writeln!(
        s,
        "Method `{method}`, seed {seed}, {} models. RI error between the unperturbed and the \
         perturbed labels: rigid max {:.4} (model {}), mean {:.4}; noise 0.1 mean {:.4}; \
         noise 0.3 mean {:.4}; subdivision max {:.4} (model {}), mean {:.4}. Benchmark score \
         (RI error against the humans): unperturbed {:.4}, noise 0.3 {:.4} ({:+.4}).\n",
        all.models,
        rigid.1,
        rigid.2,
        rigid.0,
        n1.0,
        n3.0,
        sub.1,
        sub.2,
        sub.0,
        all.score,
        n3.3,
        n3.3 - all.score
    );
    let _ = writeln!(
        s,
        "RI error between the unperturbed and the perturbed labels, mean / max over the \
         models:\n"
    );
    let _ = write!(s, "| category | models |");
    for p in Perturbation::ALL {
        let _ = write!(s, " {} |", p.label());
    }
    let _ = writeln!(s, "\n|---|---:|---:|---:|---:|---:|");
    for g in &gs {
        let _ = write!(s, "| {} | {} |", g.name, g.models);
        for (mean, max, _, _) in g.perturbed {
            let _ = write!(s, " {mean:.4} / {max:.4} |");
        }
        s.push('\n');
    }
    let _ = writeln!(
        s,
        "\nBenchmark score (RI error against the human segmentations) of the unperturbed and \
         of each perturbed set:\n"
    );
    let _ = write!(s, "| category | unperturbed |");
    for p in Perturbation::ALL {
        let _ = write!(s, " {} |", p.label());
    }
    let _ = writeln!(s, "\n|---|---:|---:|---:|---:|---:|");
    for g in &gs {
        let _ = write!(s, "| {} | {:.4} |", g.name, g.score);
        for (_, _, _, score) in g.perturbed {
            let _ = write!(s, " {score:.4} ({:+.4}) |", score - g.score);
        }
        s.push('\n');
    }
    let _ = writeln!(
        s,
        "\nThe models whose labels move most (RI error against their unperturbed labels):\n"
    );
    let _ = writeln!(s, "| perturbation | models |");
    let _ = writeln!(s, "|---|---|");
    for (k, p) in Perturbation::ALL.iter().enumerate() {
        let mut by: Vec<&ModelRow> = rows.iter().collect();
        by.sort_by(|a, b| {
            b.perturbed[k]
                .change
                .total_cmp(&a.perturbed[k].change)
                .then(a.id.cmp(&b.id))
        });
        let top: Vec<String> = by
            .iter()
            .take(5)
            .map(|r| format!("{} ({}) {:.4}", r.id, r.category, r.perturbed[k].change))
            .collect();
        let _ = writeln!(s, "| {} | {} |", p.label(), top.join(", "));
    }
    s
}

/// One row per model.
pub fn per_model_csv(rows: &[ModelRow]) -> String {
    let mut s = String::from("id,category,faces,score");
    for p in Perturbation::ALL {
        let _ = write!(s, ",{0}_change,{0}_score", p.key());
    }
    s.push('\n');
    for r in rows {
        let _ = write!(s, "{},{},{},{}", r.id, r.category, r.faces, r.score);
        for m in r.perturbed {
            let _ = write!(s, ",{},{}", m.change, m.score);
        }
        s.push('\n');
    }
    s
}

/// One row per category (and `overall`).
pub fn categories_csv(rows: &[ModelRow]) -> String {
    let mut s = String::from("category,models,score");
    for p in Perturbation::ALL {
        let _ = write!(
            s,
            ",{0}_change_mean,{0}_change_max,{0}_change_max_model,{0}_score",
            p.key()
        );
    }
    s.push('\n');
    for g in groups(rows) {
        let _ = write!(s, "{},{},{}", g.name, g.models, g.score);
        for (mean, max, at, score) in g.perturbed {
            let _ = write!(s, ",{mean},{max},{at},{score}");
        }
        s.push('\n');
    }
    s
}

/// Everything, as JSON.
pub fn json(rows: &[ModelRow], seed: u64, method: &str, info: &RunInfo, data: &Path) -> Value {
    let perturbations: Vec<Value> = Perturbation::ALL
        .iter()
        .map(|p| {
            json!({
                "key": p.key(),
                "seed_stream": p.stream(),
            })
        })
        .collect();
    let per = |ms: &[Measure; 4]| -> Value {
        Perturbation::ALL
            .iter()
            .zip(ms)
            .map(|(p, m)| {
                (
                    p.key().to_owned(),
                    json!({"change": m.change, "score": m.score}),
                )
            })
            .collect::<serde_json::Map<_, _>>()
            .into()
    };
    json!({
        "method": method,
        "seed": seed,
        "rigid_scale": RIGID_SCALE,
        "rigid_diagonals": RIGID_DIAGONALS,
        "perturbations": perturbations,
        "data": data.display().to_string(),
        "git_revision": info.git_revision,
        "host": info.host,
        "models": rows.iter().map(|r| json!({
            "id": r.id,
            "category": r.category,
            "faces": r.faces,
            "score": r.score,
            "perturbed": per(&r.perturbed),
        })).collect::<Vec<_>>(),
        "groups": groups(rows).iter().map(|g| json!({
            "name": g.name,
            "models": g.models,
            "score": g.score,
            "perturbed": Perturbation::ALL.iter().zip(g.perturbed).map(|(p, (mean, max, at, score))| {
                (p.key().to_owned(), json!({
                    "change_mean": mean, "change_max": max, "change_max_model": at, "score": score
                }))
            }).collect::<serde_json::Map<_, _>>(),
        })).collect::<Vec<_>>(),
    })
}

/// A bar chart: per category (and overall), one bar per perturbation, the mean RI error
/// between the unperturbed and the perturbed labels; a tick at each category's largest.
pub fn svg(rows: &[ModelRow]) -> String {
    let gs = groups(rows);
    let colours = ["#4477aa", "#66ccee", "#228833", "#ee6677"];
    let (left, top, bar, gap, plot_h) = (50.0, 50.0, 9.0, 14.0, 220.0);
    let group_w = bar * 4.0 + gap;
    let top_value = gs
        .iter()
        .flat_map(|g| g.perturbed.iter().map(|p| p.0))
        .fold(0.0f64, f64::max)
        .max(0.005);
    // At most eight grid lines, a step of 0.005, 0.01, 0.02, 0.05 or 0.1.
    let step = [0.005, 0.01, 0.02, 0.05, 0.1]
        .into_iter()
        .find(|&s| top_value / s <= 8.0)
        .unwrap_or(0.2);
    let axis = (top_value / step).ceil() * step;
    let width = left + group_w * gs.len() as f64 + 20.0;
    let height = top + plot_h + 90.0;
    let y = |v: f64| top + plot_h * (1.0 - (v / axis).min(1.0));
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" \
         font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" \
         fill=\"white\"/>"
    );
    let _ = writeln!(
        s,
        "<text x=\"8\" y=\"18\" font-size=\"13\">Mean RI error between the unperturbed and the \
         perturbed labels, per category (a tick: the largest)</text>"
    );
    for (i, p) in Perturbation::ALL.iter().enumerate() {
        let x = left + 130.0 * i as f64;
        let _ = writeln!(
            s,
            "<rect x=\"{x}\" y=\"28\" width=\"10\" height=\"10\" fill=\"{}\"/><text x=\"{}\" \
             y=\"37\">{}</text>",
            colours[i],
            x + 14.0,
            p.label()
        );
    }
    let mut v = 0.0;
    while v <= axis + 1e-12 {
        let _ = writeln!(
            s,
            "<line x1=\"{left}\" x2=\"{x2}\" y1=\"{yv:.1}\" y2=\"{yv:.1}\" stroke=\"#ddd\"/>\
             <text x=\"{tx}\" y=\"{ty:.1}\" text-anchor=\"end\">{v:.3}</text>",
            x2 = width - 10.0,
            yv = y(v),
            tx = left - 4.0,
            ty = y(v) + 4.0
        );
        v += step;
    }
    for (j, g) in gs.iter().enumerate() {
        let x0 = left + group_w * j as f64 + gap / 2.0;
        for (i, (mean, max, _, _)) in g.perturbed.iter().enumerate() {
            let x = x0 + bar * i as f64;
            let _ = writeln!(
                s,
                "<rect x=\"{x}\" y=\"{:.1}\" width=\"{bar}\" height=\"{:.1}\" fill=\"{}\"/>\
                 <line x1=\"{x}\" x2=\"{}\" y1=\"{:.1}\" y2=\"{:.1}\" stroke=\"black\"/>",
                y(*mean),
                top + plot_h - y(*mean),
                colours[i],
                x + bar,
                y(*max),
                y(*max),
            );
        }
        let cx = x0 + bar * 2.0;
        let ly = top + plot_h + 10.0;
        let _ = writeln!(
            s,
            "<text x=\"{cx}\" y=\"{ly}\" transform=\"rotate(45 {cx} {ly})\">{}</text>",
            g.name
        );
    }
    s.push_str("</svg>\n");
    s
}

/// The robustness section of the results page, between its markers.
pub fn results_section(
    table: &str,
    date: &str,
    revision: &str,
    data: &Path,
    command: &str,
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{BEGIN}");
    let _ = writeln!(s, "## Robustness: rigid motion, noise, subdivision\n");
    let _ = writeln!(
        s,
        "Written by `cargo xtask robust --write-results` (xtask/src/robust.rs); run it again \
         rather than editing this section.\n"
    );
    let _ = writeln!(s, "- Measured: {date}");
    let _ = writeln!(s, "- Revision: `{revision}`");
    let _ = writeln!(s, "- Data: `{}`", data.display());
    let _ = writeln!(s, "- Command: `{command}`");
    let _ = writeln!(
        s,
        "- Perturbations: a seeded random rotation, scale {RIGID_SCALE} and translation of \
         {RIGID_DIAGONALS} diagonals (rigid); seeded Gaussian noise of 0.1 and 0.3 mean edge \
         lengths on every coordinate; one midpoint subdivision, each original face taking the \
         label most of its four children got (ties to the lowest label).\n"
    );
    s.push_str(table);
    let _ = writeln!(s, "{END}");
    s
}

/// `page` with its robustness section replaced by `section`, or with `section` appended
/// ([`crate::results_page::splice`]).
pub fn splice(page: &str, section: &str) -> Result<String> {
    crate::results_page::splice(page, section, BEGIN, END, crate::results_page::Place::End)
}

/// The selected models: `--models`, then every `--every`-th of them.
fn selection(data: &PsbDataset, data_dir: &Path, args: &Args) -> Result<Vec<u32>> {
    let models = bench_psb::select_models(data, data_dir, args.models.as_deref())?;
    let k = args.every.unwrap_or(1) as usize;
    Ok(models.into_iter().step_by(k).collect())
}

/// Measures every model of `models` (in parallel, collected by id), writing the perturbed
/// meshes into `keep` when given ([`measure_model`]).
pub fn measure(
    data: &PsbDataset,
    models: &[u32],
    params: &Params,
    seed: u64,
    keep: Option<&Path>,
    progress: &indicatif::ProgressBar,
) -> Result<Vec<ModelRow>> {
    if models.is_empty() {
        bail!("no models to measure in {}", data.root().display());
    }
    progress.set_length(models.len() as u64);
    let mut rows = models
        .par_iter()
        .map(|&id| {
            let r = data
                .load_model(id)
                .map_err(anyhow::Error::from)
                .and_then(|m| measure_model(&m, params, seed, keep))
                .with_context(|| format!("model {id}"));
            progress.inc(1);
            r
        })
        .collect::<Result<Vec<_>>>()?;
    progress.finish_and_clear();
    rows.sort_by_key(|r| r.id);
    Ok(rows)
}

/// `cargo xtask robust`.
pub fn run(args: Args) -> Result<()> {
    let data_dir = match &args.data {
        Some(d) => d.clone(),
        None => bench_psb::default_data_dir()
            .context("no --data DIR given and ../shared/psb does not exist beside the workspace")?,
    };
    let data = PsbDataset::open(&data_dir)?;
    let models = selection(&data, &data_dir, &args)?;
    let params = args.method.preset.params_without(&args.method.without)?;
    let method = format!(
        "marching-plane-{}",
        args.method.preset.label(&args.method.without)
    );
    let root = bench_psb::workspace_root();
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| root.join("target/robust"));
    // Taken before the run: the revision and the day it measures.
    let info = RunInfo::detect(&root);
    let date = utc_date(std::time::SystemTime::now());
    if !args.quiet {
        eprintln!(
            "robust: {} models, {method}, seed {}: 5 segmentations each",
            models.len(),
            args.seed
        );
    }
    let pb = bench_psb::progress_bar(args.quiet);
    let keep = args.keep_meshes.then(|| out.join("meshes"));
    if let Some(dir) = &keep {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let rows = measure(&data, &models, &params, args.seed, keep.as_deref(), &pb)?;
    if let Some(dir) = &keep {
        eprintln!("wrote the perturbed meshes into {}", dir.display());
    }
    let table = markdown(&rows, args.seed, &method);
    print!("{table}");
    let data_abs = std::fs::canonicalize(&data_dir).unwrap_or_else(|_| data_dir.clone());
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let json_text =
        serde_json::to_string_pretty(&json(&rows, args.seed, &method, &info, &data_abs))? + "\n";
    for (name, text) in [
        ("robust.md", table.clone()),
        ("per_model.csv", per_model_csv(&rows)),
        ("categories.csv", categories_csv(&rows)),
        ("robust.json", json_text),
        ("robust.svg", svg(&rows)),
    ] {
        let path = out.join(name);
        meshseg_mesh_core::io::write_atomic(&path, |w| w.write_all(text.as_bytes()))
            .with_context(|| format!("writing {}", path.display()))?;
        eprintln!("wrote {}", path.display());
    }
    if args.write_results {
        let path = args
            .results
            .clone()
            .unwrap_or_else(|| root.join("docs/results.md"));
        let mut command = String::from("cargo xtask robust");
        if let Some(d) = &args.data {
            let _ = write!(command, " --data {}", d.display());
        }
        if args.method.preset != method::Preset::Default {
            let _ = write!(command, " --preset {}", args.method.preset.name());
        }
        if !args.method.without.is_empty() {
            let names: Vec<&str> = args.method.without.iter().map(|e| e.name()).collect();
            let _ = write!(command, " --without {}", names.join(","));
        }
        if let Some(m) = &args.models {
            let _ = write!(command, " --models {m}");
        }
        if let Some(k) = args.every {
            let _ = write!(command, " --every {k}");
        }
        if args.seed != DEFAULT_SEED {
            let _ = write!(command, " --seed {}", args.seed);
        }
        command.push_str(" --write-results");
        // The data as given on the command line (docs name no machine's absolute paths).
        let section = results_section(&table, &date, &info.git_revision, &data_dir, &command);
        let page = match std::fs::read_to_string(&path) {
            Ok(p) => p,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
            Err(e) => return Err(e).with_context(|| format!("reading {}", path.display())),
        };
        let page = splice(&page, &section).with_context(|| format!("in {}", path.display()))?;
        meshseg_mesh_core::io::write_atomic(&path, |w| w.write_all(page.as_bytes()))
            .with_context(|| format!("writing {}", path.display()))?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

#[cfg(test)]
mod tests;
