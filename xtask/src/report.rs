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
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use anyhow::{Context, Result};
use benchmark_eval::PsbDataset;
use mesh_core::io::write_atomic;
use mesh_core::{TriMesh, read_mesh, read_seg};
use mesh_render::{Overlay, RenderOptions, View, render};
use rayon::prelude::*;

use crate::bench_psb::output::{PUBLISHED_RI, RunInfo};
use crate::bench_psb::runner::{BenchResults, run_human_baseline, run_none_baseline};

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
    write_atomic(&dir.join(mesh_render::VIEWER_SCRIPT_NAME), |w| {
        w.write_all(mesh_render::VIEWER_SCRIPT.as_bytes())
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

fn thumbnail(mesh: &TriMesh, labels: &[u32], path: &Path) -> Result<()> {
    let opts = RenderOptions::DEFAULT.with_size(THUMB.0, THUMB.1);
    let img = render(
        mesh,
        Some(labels),
        &Overlay::default(),
        &View::standard(3),
        &opts,
    )?;
    write_atomic(path, |w| img.write_png(w).map_err(std::io::Error::other))?;
    Ok(())
}

/// File name of a model's 3D view page in [`FILES_DIR`].
fn view_name(id: u32) -> String {
    format!("{id}-view.html")
}

/// Writes a model's 3D view: the result and the human segmentation side by side, the shared
/// viewer script from beside `report.html`.
fn view_page(mesh: &TriMesh, m: &ModelEntry, path: &Path) -> Result<()> {
    use mesh_render::{ViewerPage, ViewerPane, ViewerScript, viewer_html};
    let human = match &m.human {
        Some(seg) => Some(read_seg(seg, Some(mesh.num_faces()))?),
        None => None,
    };
    let mut page = ViewerPage::new(format!("model {} ({})", m.id, m.category), mesh).with_script(
        ViewerScript::Beside(format!("../{}", mesh_render::VIEWER_SCRIPT_NAME)),
    );
    if let Some(r) = &m.result {
        page = page.with_pane(ViewerPane::new("result", Some(r)));
    }
    if let Some(h) = &human {
        page = page.with_pane(ViewerPane::new("human", Some(h)));
    }
    let html = viewer_html(&page)?;
    write_atomic(path, |w| w.write_all(html.as_bytes()))?;
    Ok(())
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn num(v: Option<f64>) -> String {
    v.map_or("&ndash;".into(), |v| format!("{v:.3}"))
}

const STYLE: &str = r#"
body { font-family: sans-serif; margin: 1.5em; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: right; }
th:first-child, td:first-child { text-align: left; }
tr.ours { font-weight: bold; background: #eef5ff; }
.models { display: flex; flex-wrap: wrap; gap: 0.6em; }
.model { border: 1px solid #ddd; padding: 0.3em; font-size: 0.85em; }
.model img { display: block; }
.pair { display: flex; gap: 0.3em; }
.pair figure { margin: 0; }
figcaption { font-size: 0.8em; color: #666; }
.note { color: #666; max-width: 480px; }
.error { color: #a00; max-width: 480px; }
.info { color: #555; font-size: 0.9em; }
"#;

const CHECK_SCRIPT: &str = r#"
window.addEventListener('load', function () {
  var imgs = document.images, broken = 0;
  for (var i = 0; i < imgs.length; i++) {
    if (!imgs[i].complete || imgs[i].naturalWidth === 0) { broken++; imgs[i].classList.add('broken'); }
  }
  document.body.setAttribute('data-images-total', String(imgs.length));
  document.body.setAttribute('data-images-broken', String(broken));
});
"#;

/// The page's HTML.
fn page(r: &Report, thumbs: &[(Option<String>, Option<String>)]) -> String {
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>{STYLE}</style>\n<script>{CHECK_SCRIPT}</script>\n</head>\n<body>\n<h1>{}</h1>\n",
        esc(&r.title),
        esc(&r.title)
    );
    for line in &r.info {
        let _ = writeln!(h, "<div class=\"info\">{}</div>", esc(line));
    }

    // Per-category table.
    h.push_str("<h2>Rand Index error per category</h2>\n<p>Lower is better. Human: one human segmentation against the others of the same model; None: the whole mesh as one segment.</p>\n");
    h.push_str("<table id=\"categories\">\n<tr><th>Category</th><th>Models</th>");
    let _ = writeln!(
        h,
        "<th>{}</th><th>Human</th><th>None</th></tr>",
        esc(&r.method)
    );
    for (i, c) in r.categories.iter().chain(&r.overall).enumerate() {
        let name = if i < r.categories.len() {
            format!("<a href=\"#cat-{}\">{}</a>", anchor(&c.name), esc(&c.name))
        } else {
            esc(&c.name)
        };
        let _ = writeln!(
            h,
            "<tr><td>{name}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            c.models,
            num(c.ri),
            num(c.human),
            num(c.none)
        );
    }
    h.push_str("</table>\n");

    // Published anchors with this run's overall score ranked among them.
    h.push_str("<h2>Against the published 2009 results</h2>\n<p>Overall Rand Index error over all categories (Chen et al. 2009, full benchmark; this run: the models listed below).</p>\n<table id=\"anchors\">\n<tr><th>Method</th><th>RI</th></tr>\n");
    let mut rows: Vec<(String, f64, bool)> = PUBLISHED_RI
        .iter()
        .map(|&(n, v)| (format!("{n} (2009)"), v, false))
        .collect();
    if let Some(o) = &r.overall {
        if let Some(v) = o.ri {
            rows.push((format!("{} (this run)", r.method), v, true));
        }
        if let Some(v) = o.none {
            rows.push(("None (this run)".into(), v, false));
        }
        if let Some(v) = o.human {
            rows.push(("Human (this run)".into(), v, false));
        }
    }
    rows.sort_by(|a, b| a.1.total_cmp(&b.1).then_with(|| a.0.cmp(&b.0)));
    for (name, v, ours) in &rows {
        let _ = writeln!(
            h,
            "<tr{}><td>{}</td><td>{v:.3}</td></tr>",
            if *ours { " class=\"ours\"" } else { "" },
            esc(name)
        );
    }
    h.push_str("</table>\n");

    h.push_str("<h2>RI per category</h2>\n");
    h.push_str(&bar_chart(r));

    // Models, per category, worst first.
    h.push_str("<h2>Models (worst first within each category)</h2>\n<p>Left: this run's segmentation; right: the first human segmentation. Colours are per label and do not correspond between the two.</p>\n");
    let mut cats: Vec<&str> = r.categories.iter().map(|c| c.name.as_str()).collect();
    for m in &r.models {
        if !cats.contains(&m.category.as_str()) {
            cats.push(&m.category);
        }
    }
    for cat in cats {
        let mut idx: Vec<usize> = (0..r.models.len())
            .filter(|&i| r.models[i].category == cat)
            .collect();
        if idx.is_empty() {
            continue;
        }
        // Worst (largest RI) first; failed models (no RI) before everything; ties by id.
        idx.sort_by(|&a, &b| {
            let (ma, mb) = (&r.models[a], &r.models[b]);
            let ka = ma.ri.unwrap_or(f64::INFINITY);
            let kb = mb.ri.unwrap_or(f64::INFINITY);
            kb.total_cmp(&ka).then(ma.id.cmp(&mb.id))
        });
        let _ = writeln!(
            h,
            "<h3 id=\"cat-{}\">{}</h3>\n<div class=\"models\">",
            anchor(cat),
            esc(cat)
        );
        for i in idx {
            let m = &r.models[i];
            let _ = write!(
                h,
                "<div class=\"model\" id=\"model-{}\"><div>model {} &middot; RI {}</div><div class=\"pair\">",
                m.id,
                m.id,
                num(m.ri)
            );
            let (res, hum) = &thumbs[i];
            for (src, cap) in [(res, "result"), (hum, "human")] {
                match src {
                    Some(s) => {
                        let _ = write!(
                            h,
                            "<figure><a href=\"{FILES_DIR}/{}\" title=\"3D view\"><img src=\"{}\" width=\"{}\" height=\"{}\" alt=\"model {} {cap}\"></a><figcaption>{cap}</figcaption></figure>",
                            view_name(m.id),
                            esc(s),
                            THUMB.0,
                            THUMB.1,
                            m.id
                        );
                    }
                    None => {
                        let _ = write!(
                            h,
                            "<figure><div style=\"width:{}px;height:{}px;background:#f4f4f4\"></div><figcaption>{cap}: none</figcaption></figure>",
                            THUMB.0, THUMB.1
                        );
                    }
                }
            }
            h.push_str("</div>");
            if let Some(n) = &m.note {
                let class = if res.is_none() { "error" } else { "note" };
                let _ = write!(h, "<div class=\"{class}\">{}</div>", esc(n));
            }
            h.push_str("</div>\n");
        }
        h.push_str("</div>\n");
    }
    h.push_str("</body>\n</html>\n");
    h
}

fn anchor(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '-'
            }
        })
        .collect()
}

/// Horizontal bars of the method's RI per category, with Human (black) and None (red) ticks.
fn bar_chart(r: &Report) -> String {
    let rows: Vec<&CategoryRow> = r.categories.iter().chain(&r.overall).collect();
    let max = rows
        .iter()
        .flat_map(|c| [c.ri, c.human, c.none])
        .flatten()
        .chain(PUBLISHED_RI.iter().map(|&(_, v)| v))
        .fold(0.0f64, f64::max)
        .max(0.05)
        * 1.05;
    let (left, width, bar, gap) = (110.0, 520.0, 16.0, 6.0);
    let height = 40.0 + rows.len() as f64 * (bar + gap);
    let x = |v: f64| left + width * v / max;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg id=\"ri-chart\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{height}\" font-family=\"sans-serif\" font-size=\"12\">",
        left + width + 150.0
    );
    let step = if max <= 0.5 { 0.05 } else { 0.1 };
    let mut t = 0.0;
    while t <= max + 1e-9 {
        let _ = writeln!(
            s,
            "<line x1=\"{0:.1}\" y1=\"20\" x2=\"{0:.1}\" y2=\"{1:.1}\" stroke=\"#e4e4e4\"/><text x=\"{0:.1}\" y=\"14\" text-anchor=\"middle\" fill=\"#555\">{t:.2}</text>",
            x(t),
            height - 10.0
        );
        t += step;
    }
    for (i, c) in rows.iter().enumerate() {
        let y = 24.0 + i as f64 * (bar + gap);
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>",
            left - 6.0,
            y + bar * 0.75,
            esc(&c.name)
        );
        if let Some(v) = c.ri {
            let _ = writeln!(
                s,
                "<rect class=\"bar\" x=\"{left}\" y=\"{y:.1}\" width=\"{:.1}\" height=\"{bar}\" fill=\"#1f77b4\"><title>{}: {v:.3}</title></rect><text x=\"{:.1}\" y=\"{:.1}\" fill=\"#1f77b4\">{v:.3}</text>",
                x(v) - left,
                esc(&c.name),
                left + width + 8.0,
                y + bar * 0.75
            );
        }
        for (v, colour) in [(c.human, "#000"), (c.none, "#d62728")] {
            if let Some(v) = v {
                let _ = writeln!(
                    s,
                    "<line x1=\"{0:.1}\" x2=\"{0:.1}\" y1=\"{1:.1}\" y2=\"{2:.1}\" stroke=\"{colour}\" stroke-width=\"3\"/>",
                    x(v),
                    y - 2.0,
                    y + bar + 2.0
                );
            }
        }
    }
    let _ = writeln!(
        s,
        "<text x=\"{:.1}\" y=\"{:.1}\" fill=\"#555\">bars: {}; black tick: Human; red tick: None</text>\n</svg>",
        left,
        height - 0.0,
        esc(&r.method)
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn root() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .parent()
            .unwrap()
            .to_path_buf()
    }

    /// A small report from the fixtures: "results" are the ground truth with one part merged
    /// into the body, "human" is the ground truth. `None` (with a message) without fixtures.
    fn fixture_report() -> Option<Report> {
        let fx = root().join("fixtures");
        if !fx.join("mug.off").is_file() {
            eprintln!("skipping: no fixtures/ folder (generated by `cargo xtask fixtures`)");
            return None;
        }
        let cases = [
            ("Starfish", "starfish", 1),
            ("Starfish", "starfish-pose", 2),
            ("Mug", "mug", 3),
            ("Plier", "plier", 4),
        ];
        let mut models = Vec::new();
        for (cat, name, id) in cases {
            let mesh = fx.join(format!("{name}.off"));
            let seg = fx.join(format!("{name}.seg"));
            let truth = read_seg(&seg, None).unwrap();
            let merged: Vec<u32> = truth.iter().map(|&l| if l == 1 { 0 } else { l }).collect();
            models.push(ModelEntry {
                id,
                category: cat.into(),
                ri: Some(0.01 * f64::from(id)),
                mesh,
                result: Some(merged),
                human: Some(seg),
                note: None,
            });
        }
        // A failed model: no result.
        models.push(ModelEntry {
            id: 5,
            category: "Mug".into(),
            ri: None,
            mesh: fx.join("mug-pose.off"),
            result: None,
            human: Some(fx.join("mug-pose.seg")),
            note: Some("segmentation failed: <example>".into()),
        });
        let row = |name: &str, n, ri| CategoryRow {
            name: name.into(),
            models: n,
            ri: Some(ri),
            human: Some(0.05),
            none: Some(0.3),
        };
        Some(Report {
            title: "meshseg fixtures report".into(),
            method: "marching-plane".into(),
            info: vec!["test run".into()],
            categories: vec![
                row("Starfish", 2, 0.015),
                row("Mug", 2, 0.03),
                row("Plier", 1, 0.04),
            ],
            overall: Some(row("All", 5, 0.025)),
            models,
        })
    }

    /// Every `src="…"` of the page.
    fn img_sources(html: &str) -> Vec<String> {
        html.split("<img ")
            .skip(1)
            .filter_map(|s| {
                s.split("src=\"")
                    .nth(1)?
                    .split('"')
                    .next()
                    .map(str::to_string)
            })
            .collect()
    }

    #[test]
    fn report_has_tables_chart_and_resolving_images_sorted_worst_first() {
        let Some(report) = fixture_report() else {
            return;
        };
        let dir = tempfile::tempdir().unwrap();
        let stats = write_report(dir.path(), &report).unwrap();
        assert_eq!(stats.images, 4 + 5);
        let html = std::fs::read_to_string(&stats.html).unwrap();
        assert!(html.contains("<table id=\"categories\">"));
        assert!(html.contains("<svg id=\"ri-chart\""));
        assert_eq!(html.matches("class=\"bar\"").count(), 4);
        for (name, v) in PUBLISHED_RI {
            assert!(
                html.contains(&format!("<td>{name} (2009)</td><td>{v:.3}</td>")),
                "{name}"
            );
        }
        assert!(html.contains("&lt;example&gt;"), "notes are escaped");
        // Worst first: in the Starfish section model 2 (RI 0.02) before model 1 (0.01); in Mug
        // the failed model 5 before model 3.
        let pos = |s: &str| html.find(s).unwrap();
        assert!(pos("id=\"model-2\"") < pos("id=\"model-1\""));
        assert!(pos("id=\"model-5\"") < pos("id=\"model-3\""));
        // Every image is a relative link to a PNG that exists and decodes to the thumb size.
        let srcs = img_sources(&html);
        assert_eq!(srcs.len(), 9);
        for s in &srcs {
            assert!(!s.contains(':') && !s.starts_with('/'), "relative: {s}");
            let img = mesh_render::RgbImage::from_png(&std::fs::read(dir.path().join(s)).unwrap())
                .unwrap();
            assert_eq!((img.width(), img.height()), THUMB);
        }
        // Every in-page link has its target.
        for href in html.split("href=\"#").skip(1) {
            let target = href.split('"').next().unwrap();
            assert!(
                html.contains(&format!("id=\"{target}\"")),
                "dangling link #{target}"
            );
        }
        assert!(html.matches("href=\"#").count() >= 3);
        // No network references anywhere.
        assert!(
            !html.contains("http://")
                || html.matches("http://").count()
                    == html.matches("http://www.w3.org/2000/svg").count()
        );
        assert!(!html.contains("https://"));
    }

    /// A fake benchmark folder from the fixtures (ids 1, 2: Human; 21: Cup), run through
    /// bench-psb's runner, then the report: tables filled, baselines cached and reused.
    #[test]
    fn bench_results_fill_the_report_and_baselines_are_cached() {
        let fx = root().join("fixtures");
        if !fx.join("mug.off").is_file() {
            eprintln!("skipping: no fixtures/ folder (generated by `cargo xtask fixtures`)");
            return;
        }
        let psb = tempfile::tempdir().unwrap();
        let cases = [
            (1u32, "stick", "stick-noise"),
            (2, "stick-pose", "stick-pose"),
            (21, "mug", "mug-noise"),
        ];
        std::fs::create_dir_all(psb.path().join("off")).unwrap();
        for (id, mesh, other) in cases {
            std::fs::copy(
                fx.join(format!("{mesh}.off")),
                psb.path().join(format!("off/{id}.off")),
            )
            .unwrap();
            let d = psb.path().join(format!("seg/{id}"));
            std::fs::create_dir_all(&d).unwrap();
            std::fs::copy(
                fx.join(format!("{mesh}.seg")),
                d.join(format!("{id}_0.seg")),
            )
            .unwrap();
            // A second "human": the other variant's labels when it has the same face count,
            // else everything in one segment.
            let truth = read_seg(fx.join(format!("{mesh}.seg")), None).unwrap();
            let alt = read_seg(fx.join(format!("{other}.seg")), None).unwrap();
            let alt = if alt.len() == truth.len() && other != mesh {
                alt
            } else {
                vec![0; truth.len()]
            };
            mesh_core::write_seg(d.join(format!("{id}_1.seg")), &alt).unwrap();
        }
        let data = PsbDataset::open(psb.path()).unwrap();
        let pb = indicatif::ProgressBar::hidden();
        // The "method": body only for the Human models, the ground truth for the mug.
        let results = crate::bench_psb::runner::run_segmenter_with_id(
            &data,
            &[1, 2, 21],
            "test-method",
            &pb,
            |id, mesh| {
                Ok(if id == 21 {
                    read_seg(fx.join("mug.seg"), None)?
                } else {
                    vec![0; mesh.num_faces()]
                })
            },
        )
        .unwrap();
        let out = tempfile::tempdir().unwrap();
        let info = RunInfo {
            host: "test".into(),
            git_revision: "abc".into(),
        };
        let stats = write_bench_report(&results, &data, &info, out.path()).unwrap();
        assert_eq!(stats.images, 6);
        let html = std::fs::read_to_string(&stats.html).unwrap();
        let human = run_human_baseline(&data, &[1, 2, 21], &pb).unwrap();
        let row = |c: &benchmark_eval::CategoryScores, h: f64| {
            format!(
                "<td>{}</td><td>{:.3}</td><td>{h:.3}</td>",
                c.models, c.mean.ri
            )
        };
        for (c, hc) in results.categories.iter().zip(&human.categories) {
            assert_eq!(c.name, hc.name);
            assert!(html.contains(&row(c, hc.mean.ri)), "{} row", c.name);
        }
        // The mug's "method" is its ground truth (and its second reference only moves vertices),
        // so it scores near 0; the body-only sticks score worse and come first in Human.
        let ri = |id: u32| {
            results
                .models
                .iter()
                .find(|m| m.id == id)
                .unwrap()
                .scores
                .ri
        };
        assert!(ri(21) < 0.02 && ri(1) > ri(21), "{} {}", ri(21), ri(1));
        assert!(html.contains("id=\"cat-human\"") && html.contains("id=\"cat-cup\""));
        let cache = out.path().join(FILES_DIR).join("baselines.json");
        let first = std::fs::read_to_string(&cache).unwrap();
        assert!(first.contains("\"revision\": \"abc\""));
        // Second run: same cache (a changed revision would recompute).
        write_bench_report(&results, &data, &info, out.path()).unwrap();
        assert_eq!(std::fs::read_to_string(&cache).unwrap(), first);
        assert_eq!(
            std::fs::read_to_string(&stats.html).unwrap(),
            html,
            "same input, same page"
        );
    }

    /// Runs headless Chromium with `args` + the page URL; returns stdout, or panics after 120 s.
    fn run_chromium(exe: &Path, args: &[String], url: &str) -> String {
        let profile = tempfile::tempdir().unwrap();
        let mut child = std::process::Command::new(exe)
            .args([
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-quic",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--virtual-time-budget=10000",
                // WebGL for the 3D views without a GPU.
                "--use-angle=swiftshader",
                "--enable-unsafe-swiftshader",
            ])
            .arg(format!("--user-data-dir={}", profile.path().display()))
            .args(args)
            .arg(url)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        let mut out = child.stdout.take().unwrap();
        let reader = std::thread::spawn(move || {
            let mut s = String::new();
            std::io::Read::read_to_string(&mut out, &mut s).ok();
            s
        });
        let deadline = Instant::now() + Duration::from_secs(120);
        loop {
            if child.try_wait().unwrap().is_some() {
                break;
            }
            if Instant::now() > deadline {
                child.kill().ok();
                panic!("chromium did not finish within 120 s");
            }
            std::thread::sleep(Duration::from_millis(100));
        }
        reader.join().unwrap()
    }

    #[test]
    fn report_loads_in_headless_chromium() {
        let Some(exe) = test_meshes::chromium_or_skip("report_loads_in_headless_chromium") else {
            return;
        };
        let Some(report) = fixture_report() else {
            return;
        };
        let dir = tempfile::tempdir().unwrap();
        write_report(dir.path(), &report).unwrap();
        let url = format!("file://{}", dir.path().join("report.html").display());
        let dom = run_chromium(&exe, &["--dump-dom".into()], &url);
        assert!(
            dom.contains("id=\"categories\""),
            "the table is in the DOM: {dom:.300}"
        );
        assert!(
            dom.contains("data-images-total=\"9\""),
            "the check script ran and saw 9 images"
        );
        assert!(dom.contains("data-images-broken=\"0\""), "no broken images");
        // Every thumbnail links to a 3D view page, and a view draws.
        let views: Vec<&str> = dom
            .split("<a href=\"")
            .skip(1)
            .filter_map(|s| s.split('"').next())
            .filter(|s| s.ends_with("-view.html"))
            .collect();
        assert_eq!(views.len(), 9, "one link per thumbnail");
        assert!(views.iter().all(|v| dir.path().join(v).is_file()));
        let view = format!("file://{}", dir.path().join(views[0]).display());
        let vdom = run_chromium(&exe, &["--dump-dom".into()], &view);
        assert!(
            vdom.contains("data-viewer-status=\"ok\""),
            "the 3D view drew: {vdom:.300}"
        );
        let shot = dir.path().join("shot.png");
        run_chromium(
            &exe,
            &[
                format!("--screenshot={}", shot.display()),
                "--window-size=1200,1600".into(),
            ],
            &url,
        );
        let img = mesh_render::RgbImage::from_png(&std::fs::read(&shot).unwrap()).unwrap();
        assert_eq!((img.width(), img.height()), (1200, 1600));
        let colours: std::collections::BTreeSet<&[u8]> = img.as_raw().chunks_exact(3).collect();
        assert!(
            colours.len() > 50,
            "the screenshot shows a page, not a blank"
        );
        if let Ok(keep) = std::env::var("MESHSEG_KEEP_SCREENSHOT") {
            std::fs::copy(&shot, keep).unwrap();
        }
    }
}
