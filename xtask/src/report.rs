//! The HTML report of a benchmark run: `report.html` beside `summary.json`, with thumbnails
//! in `report-files/` beside it.
//!
//! The page is static (relative links only, no network, no server): a per-category table of
//! the method's Rand Index error with the Human and None anchors, the published 2009 scores
//! (Chen et al., "A Benchmark for 3D Mesh Segmentation", all categories), an inline-SVG bar
//! chart of RI per category, and for every model a thumbnail of the result next to one human
//! segmentation, sorted worst first within each category so that failures are found quickly.
//!
//! A small inline script counts images that failed to load and writes the counts to
//! `<body data-images-total=… data-images-broken=…>` on `load`, so a headless browser's
//! `--dump-dom` can check the page (see the test below).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::{Context, Result};
use mesh_core::io::write_atomic;
use mesh_core::{TriMesh, read_mesh, read_seg};
use mesh_render::{Overlay, RenderOptions, View, render};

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
    let mut images = 0;
    let mut thumbs: Vec<(Option<String>, Option<String>)> = Vec::with_capacity(report.models.len());
    for (i, m) in report.models.iter().enumerate() {
        if i % 20 == 0 {
            eprintln!("report: thumbnails {}/{}", i, report.models.len());
        }
        let mesh = read_mesh(&m.mesh)?;
        let result = match &m.result {
            Some(labels) => {
                let name = format!("{}-result.png", m.id);
                thumbnail(&mesh, labels, &files.join(&name))
                    .with_context(|| format!("model {}: result thumbnail", m.id))?;
                images += 1;
                Some(format!("{FILES_DIR}/{name}"))
            }
            None => None,
        };
        let human = match &m.human {
            Some(seg) => {
                let labels = read_seg(seg, Some(mesh.num_faces()))?;
                let name = format!("{}-human.png", m.id);
                thumbnail(&mesh, &labels, &files.join(&name))?;
                images += 1;
                Some(format!("{FILES_DIR}/{name}"))
            }
            None => None,
        };
        thumbs.push((result, human));
    }
    let html = page(report, &thumbs);
    let path = dir.join("report.html");
    write_atomic(&path, |w| w.write_all(html.as_bytes()))?;
    Ok(ReportStats {
        html: path,
        images,
        elapsed: start.elapsed(),
    })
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
.note { color: #a00; max-width: 480px; }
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
                            "<figure><img src=\"{}\" width=\"{}\" height=\"{}\" alt=\"model {} {cap}\"><figcaption>{cap}</figcaption></figure>",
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
                let _ = write!(h, "<div class=\"note\">{}</div>", esc(n));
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
    let mut t = 0.0;
    while t <= max + 1e-9 {
        let _ = writeln!(
            s,
            "<line x1=\"{0:.1}\" y1=\"20\" x2=\"{0:.1}\" y2=\"{1:.1}\" stroke=\"#e4e4e4\"/><text x=\"{0:.1}\" y=\"14\" text-anchor=\"middle\" fill=\"#555\">{t:.2}</text>",
            x(t),
            height - 10.0
        );
        t += 0.05;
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

    fn chromium() -> Option<PathBuf> {
        let path = std::env::var_os("PATH")?;
        ["chromium", "chromium-browser", "google-chrome"]
            .iter()
            .find_map(|n| {
                std::env::split_paths(&path)
                    .map(|d| d.join(n))
                    .find(|p| p.is_file())
            })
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
        let Some(exe) = chromium() else {
            eprintln!(
                "skipping report_loads_in_headless_chromium: no chromium on PATH (apt-get install -y chromium)"
            );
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
