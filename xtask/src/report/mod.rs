//! The HTML report of a benchmark run: `report.html` beside `summary.json`, with thumbnails
//! in `report-files/` beside it.
//!
//! The page is static (relative links only, no network, no server): a per-category table of
//! the method's Rand Index error with the Human and None anchors, the published 2009 scores
//! (Chen et al., "A Benchmark for 3D Mesh Segmentation", all categories), an inline-SVG bar
//! chart of RI per category, and for every model a thumbnail of the result next to one human
//! segmentation, sorted worst first within each category so that failures are found quickly.
//!
//! `bench-psb` calls [`write_bench_report`] after `summary.json` (skip with `--no-report`).
//! The Human and None columns come from those baselines run over the same models; they are
//! cached in `report-files/baselines.json` (keyed by data folder, models and git revision), so
//! only the first report of a revision pays for them. Thumbnails are rendered in parallel
//! (rayon map, one file per model, collected in model order).
//!
//! A small inline script counts images that failed to load and writes the counts to
//! `<body data-images-total=… data-images-broken=…>` on `load`, so a headless browser's
//! `--dump-dom` can check the page (see the test below).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use anyhow::{Context, Result};
use meshseg_benchmark_eval::PsbDataset;
use meshseg_mesh_core::io::write_atomic;
use meshseg_mesh_core::{read_mesh, read_seg};
use rayon::prelude::*;

use crate::bench_psb::output::{PUBLISHED_RI, RunInfo};
use crate::bench_psb::runner::{BenchResults, run_human_baseline, run_none_baseline};

mod html;
#[cfg(test)]
mod tests;
mod thumbs;

use html::page;
use thumbs::{thumbnail, view_name, view_page};

/// Thumbnail size (three views in a row).
pub const THUMB: (u32, u32) = (240, 80);

/// Folder of the thumbnails, beside `report.html`.
pub const FILES_DIR: &str = "report-files";

/// One row of the per-category table.
#[derive(Clone, Debug, PartialEq)]
pub struct CategoryRow {
    /// Category name.
    pub name: String,
    /// Models evaluated.
    pub models: usize,
    /// The method's mean RI error.
    pub ri: Option<f64>,
    /// Human against human (leave one out), if computed.
    pub human: Option<f64>,
    /// A single segment (no cut), if computed.
    pub none: Option<f64>,
}

/// What the report shows for one model.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelEntry {
    /// Benchmark model id.
    pub id: u32,
    /// Category name (as in [`CategoryRow::name`]).
    pub category: String,
    /// The method's mean RI error on this model.
    pub ri: Option<f64>,
    /// The mesh.
    pub mesh: PathBuf,
    /// The method's labels, one per face (`None` when the model failed).
    pub result: Option<Vec<u32>>,
    /// One human segmentation to show beside it.
    pub human: Option<PathBuf>,
    /// A note shown under the model (e.g. the error when it failed).
    pub note: Option<String>,
}

/// Everything on the page.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Report {
    /// Page title.
    pub title: String,
    /// Name of the evaluated method (shown in the tables).
    pub method: String,
    /// Lines of run information (host, revision, options), shown under the title.
    pub info: Vec<String>,
    /// Per category, in benchmark order.
    pub categories: Vec<CategoryRow>,
    /// All models together.
    pub overall: Option<CategoryRow>,
    /// Every model.
    pub models: Vec<ModelEntry>,
}

/// What writing the report did.
#[derive(Clone, Debug, PartialEq)]
pub struct ReportStats {
    /// The page.
    pub html: PathBuf,
    /// Thumbnails written.
    pub images: usize,
    /// Wall time.
    pub elapsed: Duration,
}

/// Writes `dir/report.html` and its thumbnails in `dir/report-files/`.
///
/// # Errors
/// When a file cannot be written, a mesh cannot be read or its labels do not match it.
pub fn write_report(dir: &Path, report: &Report) -> Result<ReportStats> {
    let start = Instant::now();
    let files = dir.join(FILES_DIR);
    std::fs::create_dir_all(&files)
        .with_context(|| format!("{}: cannot create", files.display()))?;
    // One independent job per model (rayon map, collected in model order): the files do
    // not depend on the thread count.
    let done = AtomicUsize::new(0);
    let total = report.models.len();
    let thumbs = report
        .models
        .par_iter()
        .map(|m| -> Result<(Option<String>, Option<String>)> {
            let mesh = read_mesh(&m.mesh)?;
            let result = match &m.result {
                Some(labels) => {
                    let name = format!("{}-result.png", m.id);
                    thumbnail(&mesh, labels, &files.join(&name))
                        .with_context(|| format!("model {}: result thumbnail", m.id))?;
                    Some(format!("{FILES_DIR}/{name}"))
                }
                None => None,
            };
            let human = match &m.human {
                Some(seg) => {
                    let labels = read_seg(seg, Some(mesh.num_faces()))?;
                    let name = format!("{}-human.png", m.id);
                    thumbnail(&mesh, &labels, &files.join(&name))?;
                    Some(format!("{FILES_DIR}/{name}"))
                }
                None => None,
            };
            if m.result.is_some() || human.is_some() {
                view_page(&mesh, m, &files.join(view_name(m.id)))
                    .with_context(|| format!("model {}: 3D view", m.id))?;
            }
            let n = done.fetch_add(1, Ordering::Relaxed) + 1;
            if n % 20 == 0 || n == total {
                eprintln!("report: thumbnails of {n}/{total} models");
            }
            Ok((result, human))
        })
        .collect::<Result<Vec<_>>>()?;
    let images = thumbs
        .iter()
        .map(|(a, b)| usize::from(a.is_some()) + usize::from(b.is_some()))
        .sum();
    // One copy of the 3D viewer beside report.html for all the models' view pages.
    write_atomic(&dir.join(meshseg_mesh_render::VIEWER_SCRIPT_NAME), |w| {
        w.write_all(meshseg_mesh_render::VIEWER_SCRIPT.as_bytes())
    })?;
    let html = page(report, &thumbs);
    let path = dir.join("report.html");
    write_atomic(&path, |w| w.write_all(html.as_bytes()))?;
    Ok(ReportStats {
        html: path,
        images,
        elapsed: start.elapsed(),
    })
}

/// A baseline's Rand Index errors: per category name and overall.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RiTable {
    /// Per category name.
    pub categories: BTreeMap<String, f64>,
    /// Over all models.
    pub overall: f64,
}

impl RiTable {
    /// The RI column of a run.
    pub fn of(b: &BenchResults) -> Self {
        Self {
            categories: b
                .categories
                .iter()
                .map(|c| (c.name.to_string(), c.mean.ri))
                .collect(),
            overall: b.overall.ri,
        }
    }
}

/// The Human and None baselines of a set of models, cached in `report-files/baselines.json`
/// so that later runs over the same data, models and revision skip recomputing them.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
struct BaselineCache {
    data: String,
    models: Vec<u32>,
    revision: String,
    human: RiTable,
    none: RiTable,
}

/// Fills a [`Report`] from a `bench-psb` run: the method's per-category and overall RI, the
/// Human and None baselines' (over the same models, when given), and per model the method's
/// labels beside the model's first human segmentation.
///
/// # Errors
/// When a model's human segmentations cannot be listed.
pub fn from_bench(
    results: &BenchResults,
    data: &PsbDataset,
    human: Option<&RiTable>,
    none: Option<&RiTable>,
    info: Vec<String>,
) -> Result<Report> {
    let cat_ri = |b: Option<&RiTable>, name: &str| b.and_then(|b| b.categories.get(name).copied());
    let categories = results
        .categories
        .iter()
        .map(|c| CategoryRow {
            name: c.name.to_string(),
            models: c.models,
            ri: Some(c.mean.ri),
            human: cat_ri(human, c.name),
            none: cat_ri(none, c.name),
        })
        .collect();
    let overall = Some(CategoryRow {
        name: "All".into(),
        models: results.models.len(),
        ri: Some(results.overall.ri),
        human: human.map(|b| b.overall),
        none: none.map(|b| b.overall),
    });
    let mut models = Vec::with_capacity(results.models.len());
    for m in &results.models {
        let refs = data.reference_paths(m.id)?;
        models.push(ModelEntry {
            id: m.id,
            category: m.category.to_string(),
            ri: Some(m.scores.ri),
            mesh: data.mesh_path(m.id),
            result: m.labels.clone(),
            human: refs.first().cloned(),
            note: Some(format!(
                "{} faces, {:.1} segments, {} human segmentations",
                m.faces, m.segments, m.references
            )),
        });
    }
    Ok(Report {
        title: format!("bench-psb: {}", results.method),
        method: results.method.clone(),
        info,
        categories,
        overall,
        models,
    })
}

/// What `bench-psb` calls after writing `summary.json`: the Human and None baselines over the
/// same models (from the cache `out/report-files/baselines.json` when it matches the data
/// folder, the models and the git revision; computed and cached otherwise; the run's own
/// numbers when it is one of them), then `out/report.html` and its thumbnails. Progress on
/// stderr.
///
/// # Errors
/// As [`from_bench`] and [`write_report`], and the baselines' errors.
pub fn write_bench_report(
    results: &BenchResults,
    data: &PsbDataset,
    info: &RunInfo,
    out: &Path,
) -> Result<ReportStats> {
    let start = Instant::now();
    let models: Vec<u32> = results.models.iter().map(|m| m.id).collect();
    let cache_path = out.join(FILES_DIR).join("baselines.json");
    let key = (
        results.data.display().to_string(),
        models.clone(),
        info.git_revision.clone(),
    );
    let cached: Option<BaselineCache> = std::fs::read_to_string(&cache_path)
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok())
        .filter(|c: &BaselineCache| (c.data.clone(), c.models.clone(), c.revision.clone()) == key);
    let (human, none) = match cached {
        Some(c) => {
            eprintln!(
                "report: Human and None baselines from {}",
                cache_path.display()
            );
            (c.human, c.none)
        }
        None => {
            let hidden = indicatif::ProgressBar::hidden();
            let timed = |name: &str, f: &dyn Fn() -> Result<BenchResults>| -> Result<RiTable> {
                if results.method == name {
                    return Ok(RiTable::of(results));
                }
                let t = Instant::now();
                let b = f()?;
                eprintln!(
                    "report: {name} baseline over {} models: {:.2} s",
                    models.len(),
                    t.elapsed().as_secs_f64()
                );
                Ok(RiTable::of(&b))
            };
            let human = timed("human", &|| run_human_baseline(data, &models, &hidden))?;
            let none = timed("none", &|| run_none_baseline(data, &models, &hidden))?;
            let c = BaselineCache {
                data: key.0.clone(),
                models: models.clone(),
                revision: key.2.clone(),
                human: human.clone(),
                none: none.clone(),
            };
            std::fs::create_dir_all(out.join(FILES_DIR))?;
            let text = serde_json::to_string_pretty(&c)?;
            write_atomic(&cache_path, |w| w.write_all(text.as_bytes()))?;
            (human, none)
        }
    };
    let lines = vec![
        format!("data: {}", results.data.display()),
        format!(
            "host: {}, revision: {}, {} threads, run {:.1} s",
            info.host, info.git_revision, results.threads, results.seconds
        ),
    ];
    let report = from_bench(results, data, Some(&human), Some(&none), lines)?;
    let mut stats = write_report(out, &report)?;
    stats.elapsed = start.elapsed();
    Ok(stats)
}
