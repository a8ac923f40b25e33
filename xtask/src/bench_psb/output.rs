//! Printing and writing a [`BenchResults`]: the text table, CSV, Markdown and `summary.json`.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use meshseg_benchmark_eval::{Metric, Scores};
use serde_json::{Map, Value};

use super::runner::{BenchResults, PartCounts};

/// Published overall Rand Index errors of the 2009 benchmark paper (lower is better).
pub const PUBLISHED_RI: &[(&str, f64)] = &[
    ("Human", 0.103),
    ("RandCuts", 0.150),
    ("NormCuts", 0.167),
    ("ShapeDiam", 0.170),
    ("CoreExtra", 0.206),
    ("FitPrim", 0.209),
    ("RandWalks", 0.214),
    ("KMeans", 0.250),
];

/// Where a run happened: stored in `summary.json` so runs can be compared.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RunInfo {
    /// The machine's host name.
    pub host: String,
    /// `git rev-parse HEAD` of the workspace, with `-dirty` if tracked files were modified.
    pub git_revision: String,
}

impl RunInfo {
    /// Reads the host name and the git revision of the workspace at `root` (`"unknown"` when
    /// not available).
    pub fn detect(root: &Path) -> Self {
        let host = std::fs::read_to_string("/proc/sys/kernel/hostname")
            .ok()
            .or_else(|| std::env::var("HOSTNAME").ok())
            .map(|s| s.trim().to_string())
            .filter(|s| !s.is_empty())
            .unwrap_or_else(|| "unknown".into());
        let git = |args: &[&str]| {
            std::process::Command::new("git")
                .arg("-C")
                .arg(root)
                .args(args)
                .output()
                .ok()
                .filter(|o| o.status.success())
                .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        };
        let git_revision = match git(&["rev-parse", "HEAD"]) {
            Some(rev) => {
                let dirty = git(&["status", "--porcelain", "--untracked-files=no"])
                    .is_some_and(|s| !s.is_empty());
                if dirty { format!("{rev}-dirty") } else { rev }
            }
            None => "unknown".into(),
        };
        Self { host, git_revision }
    }
}

/// The mean over the models of their part counts ([`PartCounts`]), when the run was told them
/// (`--parts`).
pub fn mean_part_counts(r: &BenchResults) -> Option<PartCounts> {
    r.parts?;
    let counts: Vec<PartCounts> = r.models.iter().filter_map(|m| m.parts).collect();
    if counts.is_empty() {
        return None;
    }
    let n = counts.len() as f64;
    let mean = |f: fn(&PartCounts) -> f64| counts.iter().map(f).sum::<f64>() / n;
    Some(PartCounts {
        requested: mean(|c| c.requested),
        cut: mean(|c| c.cut),
        scored: mean(|c| c.scored),
        auto: mean(|c| c.auto),
        auto_scored: mean(|c| c.auto_scored),
    })
}

/// The line naming the protocol and the mean part counts, when the run was told them.
fn parts_line(r: &BenchResults) -> Option<String> {
    let p = r.parts?;
    let c = mean_part_counts(r)?;
    Some(format!(
        "parts {} (Chen et al. 2009; mode ties: the smaller count): mean part count asked {:.2}, \
         cut from the tree {:.2}, scored {:.2} after normalisation; automatic {:.2} ({:.2} after \
         normalisation)",
        p.name(),
        c.requested,
        c.cut,
        c.scored,
        c.auto,
        c.auto_scored
    ))
}

fn metric_map(s: &Scores) -> Map<String, Value> {
    s.iter()
        .map(|(m, v)| (m.key().to_string(), v.map_or(Value::Null, Value::from)))
        .collect()
}

/// Recursively orders object keys (whatever serde_json's map type), so the output has sorted
/// keys.
pub(crate) fn sorted(v: Value) -> Value {
    match v {
        Value::Object(m) => {
            let b: BTreeMap<String, Value> = m.into_iter().map(|(k, v)| (k, sorted(v))).collect();
            Value::Object(b.into_iter().collect())
        }
        Value::Array(a) => Value::Array(a.into_iter().map(sorted).collect()),
        v => v,
    }
}

/// The `summary.json` object: `method`, `data`, `models`, `seconds`, `overall` (metric →
/// mean), `categories` (name → `{"models": n, metric: mean}`), `per_model` (id → metric →
/// mean), `halves` (two `{"models": n, metric: mean}`, see [`super::runner::halves`]; left
/// out when a category has fewer than 2 models), plus `host`, `git_revision` and `threads`;
/// with `--parts`, `parts` (the protocol's name) and `part_counts` (the means over the models
/// of [`PartCounts`]: `requested`, `cut`, `scored`, `auto`, `auto_scored`); keys sorted, CD
/// `null` where undefined.
pub fn summary_json(r: &BenchResults, info: &RunInfo) -> Value {
    let mut categories = Map::new();
    for c in &r.categories {
        let mut o = metric_map(&c.mean);
        o.insert("models".into(), Value::from(c.models));
        categories.insert(c.name.to_string(), Value::Object(o));
    }
    let per_model: Map<String, Value> = r
        .models
        .iter()
        .map(|m| (m.id.to_string(), Value::Object(metric_map(&m.scores))))
        .collect();
    let mut top = Map::new();
    top.insert("method".into(), Value::from(r.method.clone()));
    top.insert("data".into(), Value::from(r.data.display().to_string()));
    top.insert("models".into(), Value::from(r.models.len()));
    top.insert("seconds".into(), Value::from(r.seconds));
    top.insert("overall".into(), Value::Object(metric_map(&r.overall)));
    if let Some(h) = &r.halves {
        top.insert(
            "halves".into(),
            Value::Array(
                h.iter()
                    .map(|(n, s)| {
                        let mut o = metric_map(s);
                        o.insert("models".into(), Value::from(*n));
                        Value::Object(o)
                    })
                    .collect(),
            ),
        );
    }
    top.insert("categories".into(), Value::Object(categories));
    top.insert("per_model".into(), Value::Object(per_model));
    top.insert("host".into(), Value::from(info.host.clone()));
    top.insert(
        "git_revision".into(),
        Value::from(info.git_revision.clone()),
    );
    top.insert("threads".into(), Value::from(r.threads));
    if let (Some(p), Some(c)) = (r.parts, mean_part_counts(r)) {
        top.insert("parts".into(), Value::from(p.name()));
        let counts: Map<String, Value> = [
            ("requested", c.requested),
            ("cut", c.cut),
            ("scored", c.scored),
            ("auto", c.auto),
            ("auto_scored", c.auto_scored),
        ]
        .into_iter()
        .map(|(k, v)| (k.to_string(), Value::from(v)))
        .collect();
        top.insert("part_counts".into(), Value::Object(counts));
    }
    sorted(Value::Object(top))
}

fn fixed(v: Option<f64>) -> String {
    v.map_or_else(|| "-".into(), |x| format!("{x:.4}"))
}

fn full(v: Option<f64>) -> String {
    v.map_or_else(String::new, |x| format!("{x}"))
}

/// The categories whose RI error changes most from `base` to `run` (each `(category, RI
/// error)`; categories `base` lacks are left out): the most worse and the most better, as
/// `Name +0.0123` (empty when none is worse, or better). Ties: the first name.
pub fn most_changed(base: &[(&str, f64)], run: &[(&str, f64)]) -> (String, String) {
    let mut changes: Vec<(&str, f64)> = run
        .iter()
        .filter_map(|&(c, v)| base.iter().find(|b| b.0 == c).map(|b| (c, v - b.1)))
        .collect();
    changes.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(b.0)));
    let worst = changes
        .first()
        .filter(|c| c.1 > 0.0)
        .map_or(String::new(), |c| format!("{} {:+.4}", c.0, c.1));
    let best = changes
        .last()
        .filter(|c| c.1 < 0.0)
        .map_or(String::new(), |c| format!("{} {:+.4}", c.0, c.1));
    (worst, best)
}

/// Each category's RI error, in category order.
pub fn category_ri(r: &BenchResults) -> Vec<(&'static str, f64)> {
    r.categories.iter().map(|c| (c.name, c.mean.ri)).collect()
}

/// The per-category and overall table as printed (4 decimals; the files keep full precision),
/// followed by the published Rand Index anchors.
pub fn table(r: &BenchResults) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "method {}, data {}, {} models, {:.2} s on {} threads",
        r.method,
        r.data.display(),
        r.models.len(),
        r.seconds,
        r.threads
    );
    let _ = write!(s, "{:<10} {:>6}", "category", "models");
    for m in Metric::ALL {
        let _ = write!(s, " {:>7}", m.label());
    }
    s.push('\n');
    let mut row = |name: &str, n: usize, sc: &Scores| {
        let _ = write!(s, "{name:<10} {n:>6}");
        for (_, v) in sc.iter() {
            let _ = write!(s, " {:>7}", fixed(v));
        }
        s.push('\n');
    };
    for c in &r.categories {
        row(c.name, c.models, &c.mean);
    }
    row("overall", r.models.len(), &r.overall);
    if let Some([(na, a), (nb, b)]) = &r.halves {
        row("half 1", *na, a);
        row("half 2", *nb, b);
        s.push_str("(half 1: the first half of each category's models by id; half 2: the rest)\n");
    }
    if let Some(line) = parts_line(r) {
        let _ = writeln!(s, "{line}");
    }
    let anchors: Vec<String> = PUBLISHED_RI
        .iter()
        .map(|(n, v)| format!("{n} {v:.3}"))
        .collect();
    let _ = writeln!(
        s,
        "published RI (all 380 meshes, Chen et al. 2009): {}",
        anchors.join(", ")
    );
    s
}

/// The per-model CSV: `id,category,faces,references,segments,load_seconds,segment_seconds,
/// eval_seconds` and the metric keys (CD empty where undefined), full precision; with
/// `--parts`, then `parts_requested,parts_cut,parts_auto` (means over the references).
pub fn per_model_csv(r: &BenchResults) -> String {
    let mut s = String::from(
        "id,category,faces,references,segments,load_seconds,segment_seconds,eval_seconds",
    );
    for m in Metric::ALL {
        let _ = write!(s, ",{}", m.key());
    }
    if r.parts.is_some() {
        s.push_str(",parts_requested,parts_cut,parts_auto");
    }
    s.push('\n');
    for m in &r.models {
        let _ = write!(
            s,
            "{},{},{},{},{},{},{},{}",
            m.id,
            m.category,
            m.faces,
            m.references,
            m.segments,
            m.load_seconds,
            m.segment_seconds,
            m.eval_seconds
        );
        for (_, v) in m.scores.iter() {
            let _ = write!(s, ",{}", full(v));
        }
        if r.parts.is_some() {
            let c = m.parts;
            let _ = write!(
                s,
                ",{},{},{}",
                full(c.map(|c| c.requested)),
                full(c.map(|c| c.cut)),
                full(c.map(|c| c.auto))
            );
        }
        s.push('\n');
    }
    s
}

/// The per-category CSV (`category,models` and the metric keys), with an `overall` row last.
pub fn categories_csv(r: &BenchResults) -> String {
    let mut s = String::from("category,models");
    for m in Metric::ALL {
        let _ = write!(s, ",{}", m.key());
    }
    s.push('\n');
    let mut row = |name: &str, n: usize, sc: &Scores| {
        let _ = write!(s, "{name},{n}");
        for (_, v) in sc.iter() {
            let _ = write!(s, ",{}", full(v));
        }
        s.push('\n');
    };
    for c in &r.categories {
        row(c.name, c.models, &c.mean);
    }
    row("overall", r.models.len(), &r.overall);
    s
}

/// A Markdown report: run details, the per-category table and the published RI anchors.
pub fn markdown(r: &BenchResults, info: &RunInfo) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# bench-psb: {}\n", r.method);
    let _ = writeln!(
        s,
        "Data `{}`, {} models, {:.2} s wall time on {} threads, host `{}`, revision `{}`.\n",
        r.data.display(),
        r.models.len(),
        r.seconds,
        r.threads,
        info.host,
        info.git_revision
    );
    if let Some(line) = parts_line(r) {
        let _ = writeln!(s, "Told the number of segments: {line}.\n");
    }
    let _ = write!(s, "| category | models |");
    for m in Metric::ALL {
        let _ = write!(s, " {} |", m.label());
    }
    s.push_str("\n|---|---:|");
    for _ in Metric::ALL {
        s.push_str("---:|");
    }
    s.push('\n');
    let mut row = |name: &str, n: usize, sc: &Scores| {
        let _ = write!(s, "| {name} | {n} |");
        for (_, v) in sc.iter() {
            let _ = write!(s, " {} |", fixed(v));
        }
        s.push('\n');
    };
    for c in &r.categories {
        row(c.name, c.models, &c.mean);
    }
    row("**overall**", r.models.len(), &r.overall);
    if let Some([(na, a), (nb, b)]) = &r.halves {
        row("half 1", *na, a);
        row("half 2", *nb, b);
        s.push_str(
            "\nHalf 1 is the first half of each category's models by id, half 2 the rest: a \
             change tuned on the run should help both.\n",
        );
    }
    s.push_str(
        "\nPublished Rand Index over all 380 meshes (Chen, Golovinskiy & Funkhouser 2009):\n\n",
    );
    s.push_str("| method | RI |\n|---|---:|\n");
    for &(n, v) in PUBLISHED_RI {
        let _ = writeln!(s, "| {n} | {v:.3} |");
    }
    s
}

/// Writes `summary.json`, `summary.md`, `per_model.csv` and `categories.csv` into `out`
/// (created if needed), each atomically; returns the paths written.
pub fn write_outputs(r: &BenchResults, info: &RunInfo, out: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let json = serde_json::to_string_pretty(&summary_json(r, info))? + "\n";
    let files = [
        ("summary.json", json),
        ("summary.md", markdown(r, info)),
        ("per_model.csv", per_model_csv(r)),
        ("categories.csv", categories_csv(r)),
    ];
    write_files(out, files)
}

/// Writes each `(name, text)` into `out` atomically; returns the paths written, in order.
pub fn write_files<const N: usize>(out: &Path, files: [(&str, String); N]) -> Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    for (name, text) in files {
        let path = out.join(name);
        meshseg_mesh_core::io::write_atomic(&path, |w| w.write_all(text.as_bytes()))?;
        written.push(path);
    }
    Ok(written)
}
