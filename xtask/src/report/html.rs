//! The report's page: the tables, the bar chart and the model grid as one static HTML file.

use std::fmt::Write as _;

use super::thumbs::view_name;
use super::{CategoryRow, FILES_DIR, PUBLISHED_RI, Report, THUMB};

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
pub(super) fn page(r: &Report, thumbs: &[(Option<String>, Option<String>)]) -> String {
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
