//! `meshseg plot`: the cross-section area and the boundary ratio `R_k` along every marching
//! path of a `meshseg segment --explain` file, with the threshold and the chosen boundary
//! marked (the paper's Fig. 6 (b) and (d)).
//!
//! SVG output has titles, axis ticks and labels. PNG output is that SVG drawn by
//! `meshseg_mesh_render::svg_to_image` (resvg, with the DejaVu Sans bundled in mesh-render), so both
//! say the same.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use meshseg::explain::Explain;
use meshseg::mesh::io::write_atomic;
use meshseg::render::RgbImage;

/// Arguments of `meshseg plot`.
#[derive(clap::Args)]
pub struct Args {
    /// The JSON written by `meshseg segment --explain`.
    explain: PathBuf,
    /// Output file: .svg, or .png (the same picture as pixels).
    #[arg(short, long)]
    output: PathBuf,
}

/// Reads and parses an explain file (`meshseg::explain::Explain`); errors name the file (and
/// the line and column of a syntax error).
pub fn read_explain(path: &Path) -> Result<Explain> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("{}: cannot read", path.display()))?;
    serde_json::from_str(&text)
        .with_context(|| format!("{}: not a `meshseg segment --explain` file", path.display()))
}

pub fn run(args: Args) -> Result<()> {
    let explain = read_explain(&args.explain)?;
    let ext = args
        .output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("svg") => {
            let svg = plot_svg(&explain);
            write_atomic(&args.output, |w| w.write_all(svg.as_bytes()))?;
        }
        Some("png") => {
            let img = plot_png(&explain)?;
            write_atomic(&args.output, |w| {
                img.write_png(w).map_err(std::io::Error::other)
            })?;
        }
        _ => bail!("{}: output must end in .svg or .png", args.output.display()),
    }
    eprintln!(
        "wrote {} ({} paths)",
        args.output.display(),
        explain.paths.len()
    );
    Ok(())
}

type Rgb = [u8; 3];
const AREA: Rgb = [31, 119, 180];
const RATIO: Rgb = [255, 127, 14];
const THRESH: Rgb = [214, 39, 40];
const BOUND: Rgb = [44, 160, 44];
const AXIS: Rgb = [60, 60, 60];
const GRID: Rgb = [225, 225, 225];
const CLIPPED: Rgb = [140, 20, 20];

/// Drawing primitives of the SVG output.
trait Canvas {
    fn polyline(&mut self, pts: &[[f64; 2]], color: Rgb, width: f64, dashed: bool);
    fn dot(&mut self, c: [f64; 2], r: f64, color: Rgb);
    fn text(&mut self, at: [f64; 2], s: &str, size: f64, anchor: &str, color: Rgb);
}

struct Svg(String);

impl Canvas for Svg {
    fn polyline(&mut self, pts: &[[f64; 2]], c: Rgb, width: f64, dashed: bool) {
        let p: Vec<String> = pts
            .iter()
            .map(|q| format!("{:.1},{:.1}", q[0], q[1]))
            .collect();
        let _ = writeln!(
            self.0,
            r#"<polyline fill="none" stroke="rgb({},{},{})" stroke-width="{width}"{} points="{}"/>"#,
            c[0],
            c[1],
            c[2],
            if dashed {
                r#" stroke-dasharray="5,4""#
            } else {
                ""
            },
            p.join(" ")
        );
    }
    fn dot(&mut self, q: [f64; 2], r: f64, c: Rgb) {
        let _ = writeln!(
            self.0,
            r#"<circle cx="{:.1}" cy="{:.1}" r="{r}" fill="rgb({},{},{})"/>"#,
            q[0], q[1], c[0], c[1], c[2]
        );
    }
    fn text(&mut self, q: [f64; 2], s: &str, size: f64, anchor: &str, c: Rgb) {
        let _ = writeln!(
            self.0,
            r#"<text x="{:.1}" y="{:.1}" font-size="{size}" text-anchor="{anchor}" fill="rgb({},{},{})">{}</text>"#,
            q[0],
            q[1],
            c[0],
            c[1],
            c[2],
            xml_escape(s)
        );
    }
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

const WIDTH: f64 = 960.0;
const HEADER: f64 = 40.0;
const ROW: f64 = 230.0;

fn page_height(e: &Explain) -> f64 {
    HEADER + ROW * e.paths.len().max(1) as f64
}

/// The plot as an SVG document.
pub fn plot_svg(e: &Explain) -> String {
    let h = page_height(e);
    let mut svg = Svg(format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{h}" viewBox="0 0 {WIDTH} {h}" font-family="sans-serif">
<rect width="100%" height="100%" fill="white"/>
"#
    ));
    draw(&mut svg, e);
    svg.0.push_str("</svg>\n");
    svg.0
}

/// The plot as an image: the SVG drawn by resvg with mesh-render's bundled font.
pub fn plot_png(e: &Explain) -> Result<RgbImage> {
    Ok(meshseg::render::svg_to_image(
        &plot_svg(e),
        1.0,
        [255, 255, 255],
    )?)
}

fn draw(c: &mut dyn Canvas, e: &Explain) {
    let title = format!(
        "{}: cross-section area a_k and R_k along {} marching path(s)",
        e.mesh,
        e.paths.len()
    );
    c.text([WIDTH / 2.0, 24.0], &title, 15.0, "middle", AXIS);
    if e.paths.is_empty() {
        c.text(
            [WIDTH / 2.0, HEADER + 40.0],
            "no marching paths in this file",
            13.0,
            "middle",
            AXIS,
        );
    }
    for (i, p) in e.paths.iter().enumerate() {
        let top = HEADER + ROW * i as f64;
        let mut head = format!("path {i}, feature {} (vertex {})", p.feature, p.vertex);
        if p.round > 0 {
            let _ = write!(head, ", round {}", p.round);
        }
        match (p.boundary, &p.skipped) {
            (_, Some(why)) => {
                let _ = write!(head, ": skipped, {why}");
            }
            (Some(k), None) => {
                let _ = write!(head, ": boundary at k = {k}");
            }
            (None, None) => head.push_str(": no boundary found"),
        }
        let _ = write!(head, "; {}", p.outcome);
        if let Some(d) = &p.dropped {
            let _ = write!(head, ", dropped: {d}");
        }
        if let Some(l) = p.label {
            let _ = write!(head, ", label {l}");
        }
        c.text([20.0, top + 18.0], &head, 13.0, "start", AXIS);
        let n = p.areas.len().max(p.ratios.len());
        let areas: Vec<Option<f64>> = p
            .areas
            .iter()
            .map(|a| a.filter(|v| v.is_finite()))
            .collect();
        let ratios: Vec<Option<f64>> = p
            .ratios
            .iter()
            .map(|r| r.filter(|v| v.is_finite()))
            .collect();
        let left = Frame::new([70.0, top + 50.0], [390.0, 140.0], n, &areas, None);
        left.draw(c, "cross-section area a_k", AREA, &areas, p.boundary, None);
        let mut right = Frame::new(
            [560.0, top + 50.0],
            [370.0, 140.0],
            n,
            &ratios,
            Some(p.threshold),
        );
        // The chosen boundary's R_k is always on the axis.
        if let Some(v) = p.boundary.and_then(|k| ratios.get(k).copied().flatten()) {
            right.hi = right.hi.max(v * 1.05);
            right.lo = right.lo.min(v);
        }
        right.draw(
            c,
            "R_k (eq. 3)",
            RATIO,
            &ratios,
            p.boundary,
            Some(p.threshold),
        );
    }
}

/// A chart's frame: pixel box and data ranges.
struct Frame {
    at: [f64; 2],
    size: [f64; 2],
    n: usize,
    lo: f64,
    hi: f64,
}

impl Frame {
    /// The y range covers the values (for ratios: between the 5th and 95th percentiles, so a
    /// few huge values near a zero area difference do not flatten the rest; those are drawn
    /// clipped at the frame's edge) and the threshold.
    fn new(
        at: [f64; 2],
        size: [f64; 2],
        n: usize,
        ys: &[Option<f64>],
        threshold: Option<f64>,
    ) -> Self {
        let mut v: Vec<f64> = ys.iter().flatten().copied().collect();
        v.sort_by(f64::total_cmp);
        let (mut lo, mut hi) = match (v.first(), v.last()) {
            (Some(_), Some(_)) if threshold.is_some() && v.len() >= 10 => {
                let q = |f: f64| v[((v.len() - 1) as f64 * f).round() as usize];
                (q(0.05), q(0.95))
            }
            (Some(&a), Some(&b)) => (a, b),
            _ => (0.0, 1.0),
        };
        lo = lo.min(0.0);
        if let Some(t) = threshold.filter(|t| t.is_finite()) {
            lo = lo.min(t);
            hi = hi.max(t * 1.5);
        }
        if hi <= lo {
            hi = lo + 1.0;
        }
        let pad = (hi - lo) * 0.05;
        Self {
            at,
            size,
            n,
            lo: if lo < 0.0 { lo - pad } else { lo },
            hi: hi + pad,
        }
    }

    fn x(&self, k: f64) -> f64 {
        let span = (self.n.max(2) - 1) as f64;
        self.at[0] + self.size[0] * k / span
    }

    fn y(&self, v: f64) -> f64 {
        let t = ((v - self.lo) / (self.hi - self.lo)).clamp(0.0, 1.0);
        self.at[1] + self.size[1] * (1.0 - t)
    }

    fn draw(
        &self,
        c: &mut dyn Canvas,
        label: &str,
        color: Rgb,
        ys: &[Option<f64>],
        boundary: Option<usize>,
        threshold: Option<f64>,
    ) {
        let [x0, y0] = self.at;
        let [x1, y1] = [x0 + self.size[0], y0 + self.size[1]];
        for t in nice_ticks(self.lo, self.hi, 5) {
            let y = self.y(t);
            c.polyline(&[[x0, y], [x1, y]], GRID, 1.0, false);
            c.text([x0 - 6.0, y + 4.0], &fmt_num(t), 10.0, "end", AXIS);
        }
        let last = (self.n.max(2) - 1) as f64;
        for t in nice_ticks(0.0, last, 8.min(self.n.max(2) - 1)) {
            let x = self.x(t);
            c.polyline(&[[x, y1], [x, y1 + 4.0]], AXIS, 1.0, false);
            c.text([x, y1 + 16.0], &fmt_num(t), 10.0, "middle", AXIS);
        }
        c.polyline(&[[x0, y0], [x0, y1], [x1, y1]], AXIS, 1.0, false);
        c.text([(x0 + x1) / 2.0, y0 - 6.0], label, 12.0, "middle", color);
        c.text(
            [x1, y1 + 30.0],
            "k (cross section along the path)",
            10.0,
            "end",
            AXIS,
        );
        if let Some(t) = threshold.filter(|t| t.is_finite()) {
            let y = self.y(t);
            c.polyline(&[[x0, y], [x1, y]], THRESH, 1.5, true);
            c.text(
                [x1 - 2.0, y - 4.0],
                &format!("T_c = {}", fmt_num(t)),
                10.0,
                "end",
                THRESH,
            );
        }
        if let Some(k) = boundary.filter(|&k| k < self.n.max(1)) {
            let x = self.x(k as f64);
            c.polyline(&[[x, y0], [x, y1]], BOUND, 2.0, false);
            c.text(
                [x + 3.0, y0 + 10.0],
                &format!("boundary k = {k}"),
                10.0,
                "start",
                BOUND,
            );
        }
        // Runs of defined values as polylines, each value as a dot.
        let mut run: Vec<[f64; 2]> = Vec::new();
        let mut clipped = 0;
        for (k, v) in ys.iter().enumerate() {
            match v {
                Some(v) => {
                    let q = [self.x(k as f64), self.y(*v)];
                    if *v > self.hi || *v < self.lo {
                        clipped += 1;
                        c.dot(q, 3.5, CLIPPED);
                    } else {
                        c.dot(q, 2.5, color);
                    }
                    run.push(q);
                }
                None => {
                    if run.len() > 1 {
                        c.polyline(&run, color, 1.5, false);
                    }
                    run.clear();
                }
            }
        }
        if run.len() > 1 {
            c.polyline(&run, color, 1.5, false);
        }
        if clipped > 0 {
            c.text(
                [x0 + 4.0, y1 + 30.0],
                &format!("{clipped} value(s) beyond the axis, drawn at its edge"),
                10.0,
                "start",
                CLIPPED,
            );
        }
    }
}

/// About `count` round tick values covering `lo..=hi`.
fn nice_ticks(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo {
        return vec![lo];
    }
    let raw = (hi - lo) / count.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * mag)
        .find(|&s| s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|i| i as f64 * step).collect()
}

fn fmt_num(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        format!("{v:.1e}")
    } else {
        let s = format!("{v:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_cover() {
        assert_eq!(
            nice_ticks(0.0, 10.0, 5),
            vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]
        );
        assert_eq!(nice_ticks(0.013, 0.049, 4), vec![0.02, 0.03, 0.04]);
        assert_eq!(fmt_num(0.5), "0.5");
        assert_eq!(fmt_num(2.0), "2");
        assert_eq!(fmt_num(123456.0), "1.2e5");
    }
}
