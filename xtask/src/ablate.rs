//! `cargo xtask ablate`: the default preset with each of its extensions switched off in turn
//! (`meshseg::Params::without`), on the Princeton Segmentation Benchmark. It shows what each
//! extension brings: overall, in both halves of the run, and per category.
//!
//! ```text
//! cargo xtask ablate [--data DIR] [--models IDS] [--only NAME,...] [--out DIR]
//! ```
//!
//! One `bench-psb` run of the default preset, then one per extension (all of
//! `meshseg::Extension::ALL`, or those of `--only`), each on every model. Progress goes to
//! stderr, and the table (markdown) to stdout. Into `--out` (default `target/ablate` in the
//! workspace) go:
//! - `ablation.md`, the table;
//! - `ablation.csv`, one row per run and category (and `overall`) with its RI error;
//! - `ablation.svg`, a heat map of the change in RI error per category when an extension is
//!   switched off (red: worse without it, so the extension helps there; blue: better without
//!   it).
//!
//! A complete run (every model of the data, every extension) also runs the paper preset and
//! writes its section of `docs/results.md` in the workspace (or of the file of `--results`),
//! between two marker comments, leaving the rest of the page as it is: the date, the git
//! revision and the data folder it was measured on (as `--data` gave it), the leave-one-out
//! table and the paper and default presets per category. The rows come from
//! `meshseg::Extension::ALL`, so a new extension gets its row without editing this file.

use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::{Context, Result};
use meshseg::Extension;
use meshseg_benchmark_eval::PsbDataset;

use crate::bench_psb::{self, method, output::RunInfo, runner::BenchResults};

/// Arguments of `cargo xtask ablate`.
#[derive(clap::Args)]
pub struct Args {
    /// The benchmark folder (default: ../shared/psb beside the workspace, when it exists).
    #[arg(long, value_name = "DIR")]
    pub data: Option<PathBuf>,
    /// Only these model ids, e.g. `1,2,21-30`.
    #[arg(long, value_name = "IDS")]
    pub models: Option<String>,
    /// Only these extensions (comma-separated; default: all of them).
    #[arg(
        long,
        value_name = "NAME,...",
        value_delimiter = ',',
        value_parser = method::extension_parser()
    )]
    pub only: Vec<Extension>,
    /// Output folder (default: target/ablate in the workspace).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Where to write the results page (default: `docs/results.md` in the workspace, and only
    /// for a complete run: all models, all extensions).
    #[arg(long, value_name = "FILE")]
    pub results: Option<PathBuf>,
    /// No progress bars.
    #[arg(long)]
    pub quiet: bool,
}

/// One run's scores: the default (`without` empty) or the default without one extension.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// The extension switched off (`None`: the default itself).
    pub without: Option<Extension>,
    /// RI error overall.
    pub overall: f64,
    /// RI error of the two halves of the run, if there are two.
    pub halves: Option<(f64, f64)>,
    /// RI error per category, in the benchmark's order.
    pub categories: Vec<(&'static str, f64)>,
    /// Wall time of the run, in seconds.
    pub seconds: f64,
}

impl Run {
    fn of(without: Option<Extension>, r: &BenchResults) -> Self {
        Self {
            without,
            overall: r.overall.ri,
            halves: r.halves.map(|[(_, a), (_, b)]| (a.ri, b.ri)),
            categories: bench_psb::output::category_ri(r),
            seconds: r.seconds,
        }
    }

    fn name(&self) -> &'static str {
        self.without.map_or("(none: the default)", |e| e.name())
    }

    fn category(&self, name: &str) -> Option<f64> {
        self.categories
            .iter()
            .find(|(c, _)| *c == name)
            .map(|&(_, v)| v)
    }
}

/// `cargo xtask ablate`.
pub fn run(args: Args) -> Result<()> {
    let data_dir = match &args.data {
        Some(d) => d.clone(),
        None => bench_psb::default_data_dir()
            .context("no --data DIR given and ../shared/psb does not exist beside the workspace")?,
    };
    let data = PsbDataset::open(&data_dir)?;
    let models = bench_psb::select_models(&data, &data_dir, args.models.as_deref())?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| bench_psb::workspace_root().join("target/ablate"));
    let complete = args.models.is_none() && args.only.is_empty();
    let results_path = match (&args.results, complete) {
        (Some(p), _) => Some(p.clone()),
        (None, true) => Some(bench_psb::workspace_root().join("docs/results.md")),
        (None, false) => None,
    };
    // Taken before the runs: the revision and the day they measure.
    let info = RunInfo::detect(&bench_psb::workspace_root());
    let date = utc_date(std::time::SystemTime::now());
    let runs = ablate(&data, &models, &args.only, args.quiet)?;
    let table = markdown(&runs);
    print!("{table}");
    if let Some(path) = &results_path {
        if !args.quiet {
            eprintln!("ablate: the paper preset, for the results page");
        }
        let pb = bench_psb::progress_bar(args.quiet);
        let paper = method::run_preset(&data, &models, method::Preset::Paper, &[], None, &pb)?;
        pb.finish_and_clear();
        let section = results_page(&Measured {
            date,
            revision: info.git_revision,
            // As given on the command line, else the default relative to the workspace: no
            // absolute path of one machine in docs/results.md.
            data: args
                .data
                .clone()
                .unwrap_or_else(|| PathBuf::from("../shared/psb")),
            models: models.len(),
            runs: &runs,
            paper: &Run::of(None, &paper),
        });
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)
                .with_context(|| format!("creating {}", parent.display()))?;
        }
        let page = match std::fs::read_to_string(path) {
            Ok(p) => p,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
            Err(e) => return Err(e).with_context(|| format!("reading {}", path.display())),
        };
        let page = splice(&page, &section).with_context(|| format!("in {}", path.display()))?;
        meshseg_mesh_core::io::write_atomic(path, |w| w.write_all(page.as_bytes()))
            .with_context(|| format!("writing {}", path.display()))?;
        eprintln!("wrote {}", path.display());
    }
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    for (name, text) in [
        ("ablation.md", table),
        ("ablation.csv", csv(&runs)),
        ("ablation.svg", svg(&runs)),
    ] {
        let path = out.join(name);
        meshseg_mesh_core::io::write_atomic(&path, |w| w.write_all(text.as_bytes()))
            .with_context(|| format!("writing {}", path.display()))?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

/// The default's run, then one per extension of `only` (all when empty).
pub fn ablate(
    data: &PsbDataset,
    models: &[u32],
    only: &[Extension],
    quiet: bool,
) -> Result<Vec<Run>> {
    let extensions = if only.is_empty() {
        Extension::ALL
    } else {
        only
    };
    let plan: Vec<Option<Extension>> = std::iter::once(None)
        .chain(extensions.iter().copied().map(Some))
        .collect();
    let mut runs = Vec::with_capacity(plan.len());
    for (i, &without) in plan.iter().enumerate() {
        if !quiet {
            eprintln!(
                "ablate: run {}/{}: without {}",
                i + 1,
                plan.len(),
                without.map_or("nothing", |e| e.name())
            );
        }
        let pb = bench_psb::progress_bar(quiet);
        let off: Vec<Extension> = without.into_iter().collect();
        let r = method::run_preset(data, models, method::Preset::Default, &off, None, &pb)?;
        pb.finish_and_clear();
        runs.push(Run::of(without, &r));
    }
    Ok(runs)
}

/// The table: every run's RI error, its change against the default, its halves, and the
/// categories that change most.
pub fn markdown(runs: &[Run]) -> String {
    let mut s = String::new();
    let Some(base) = runs.iter().find(|r| r.without.is_none()) else {
        return s;
    };
    let _ = writeln!(
        s,
        "| without | RI error | against the default | halves | most worse without it | most better without it |"
    );
    let _ = writeln!(s, "|---|---:|---:|---|---|---|");
    for r in runs {
        let halves = r
            .halves
            .map_or("".into(), |(a, b)| format!("{a:.4} / {b:.4}"));
        let (worst, best) = bench_psb::output::most_changed(&base.categories, &r.categories);
        let _ = writeln!(
            s,
            "| {} | {:.4} | {:+.4} | {halves} | {worst} | {best} |",
            r.name(),
            r.overall,
            r.overall - base.overall,
        );
    }
    s
}

/// One row per run and category, then `overall`: `without,category,ri`.
pub fn csv(runs: &[Run]) -> String {
    let mut s = String::from("without,category,ri\n");
    for r in runs {
        let name = r.without.map_or("", |e| e.name());
        for (c, v) in &r.categories {
            let _ = writeln!(s, "{name},{c},{v}");
        }
        let _ = writeln!(s, "{name},overall,{}", r.overall);
    }
    s
}

/// A heat map of `RI(without) - RI(default)` per extension (rows) and category (columns, then
/// overall), in thousandths; red where switching the extension off is worse.
pub fn svg(runs: &[Run]) -> String {
    let Some(base) = runs.iter().find(|r| r.without.is_none()) else {
        return String::from("<svg xmlns=\"http://www.w3.org/2000/svg\"/>\n");
    };
    let rows: Vec<&Run> = runs.iter().filter(|r| r.without.is_some()).collect();
    let mut cols: Vec<&str> = base.categories.iter().map(|(c, _)| *c).collect();
    cols.push("overall");
    let value = |r: &Run, c: &str| {
        let (v, b) = if c == "overall" {
            (Some(r.overall), Some(base.overall))
        } else {
            (r.category(c), base.category(c))
        };
        v.zip(b).map(|(v, b)| v - b)
    };
    let (left, top, w, h) = (150.0, 90.0, 46.0, 20.0);
    let title = format!(
        "RI error without each extension minus the default's ({:.4}), in thousandths: red, \
         the extension helps; blue, it hurts",
        base.overall
    );
    // Wide enough for the cells and for the title (about 6.5 px a character at 13 px).
    let width = (left + w * cols.len() as f64 + 10.0).max(16.0 + 6.5 * title.len() as f64);
    let height = top + h * rows.len() as f64 + 40.0;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" \
         font-family=\"sans-serif\" font-size=\"11\">"
    );
    let _ = writeln!(
        s,
        "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"8\" y=\"18\" \
         font-size=\"13\">{}</text>",
        esc(&title)
    );
    for (j, c) in cols.iter().enumerate() {
        let x = left + w * j as f64 + w / 2.0;
        let _ = writeln!(
            s,
            "<text x=\"{x}\" y=\"{}\" transform=\"rotate(-45 {x} {})\">{}</text>",
            top - 6.0,
            top - 6.0,
            esc(c)
        );
    }
    for (i, r) in rows.iter().enumerate() {
        let y = top + h * i as f64;
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>",
            left - 6.0,
            y + h * 0.7,
            esc(r.name())
        );
        for (j, c) in cols.iter().enumerate() {
            let x = left + w * j as f64;
            let Some(d) = value(r, c) else {
                continue;
            };
            // Full colour at a change of 0.05.
            let t = (d.abs() / 0.05).min(1.0);
            let fade = (255.0 * (1.0 - t)).round() as u8;
            let fill = if d > 0.0 {
                format!("rgb(255,{fade},{fade})")
            } else {
                format!("rgb({fade},{fade},255)")
            };
            // Thousandths, `0` for less than half of one; white text on the darkest cells.
            let milli = (d * 1000.0).round();
            let label = if milli == 0.0 {
                "0".to_owned()
            } else {
                format!("{milli:+}")
            };
            let ink = if t > 0.6 { "white" } else { "black" };
            let _ = writeln!(
                s,
                "<rect x=\"{x}\" y=\"{y}\" width=\"{w}\" height=\"{h}\" fill=\"{fill}\" \
                 stroke=\"#ddd\"/><text x=\"{}\" y=\"{}\" text-anchor=\"middle\" \
                 fill=\"{ink}\">{label}</text>",
                x + w / 2.0,
                y + h * 0.7,
            );
        }
    }
    s.push_str("</svg>\n");
    s
}

/// What `docs/results.md` is made of.
pub struct Measured<'a> {
    /// The day of the run, `YYYY-MM-DD` (UTC).
    pub date: String,
    /// The workspace's git revision (`-dirty` when tracked files were modified).
    pub revision: String,
    /// The benchmark folder as given by `--data`, else `../shared/psb` (the default, beside the
    /// workspace).
    pub data: PathBuf,
    /// The number of models run.
    pub models: usize,
    /// The default's run, then one per extension (see [`ablate`]).
    pub runs: &'a [Run],
    /// The paper preset's run.
    pub paper: &'a Run,
}

/// `docs/results.md`: how and on what it was measured, the leave-one-out table, and the paper
/// and default presets per category.
pub fn results_page(m: &Measured) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{BEGIN}");
    let _ = writeln!(
        s,
        "Written by `cargo xtask ablate` (xtask/src/ablate.rs), down to the marker that ends its \
         section; do not edit by hand, run the command again.\n"
    );
    let _ = writeln!(s, "- Measured: {}", m.date);
    let _ = writeln!(s, "- Revision: `{}`", m.revision);
    let _ = writeln!(s, "- Data: `{}` ({} models)", m.data.display(), m.models);
    let _ = writeln!(
        s,
        "- Score: Rand Index error (lower is better), mean over the models; the halves are the \
         first half of every category's models by id and the rest (see `cargo xtask bench-psb`).\n"
    );
    let _ = writeln!(s, "## The default without each extension\n");
    s.push_str(&markdown(m.runs));
    let Some(base) = m.runs.iter().find(|r| r.without.is_none()) else {
        let _ = writeln!(s, "{END}");
        return s;
    };
    let _ = writeln!(s, "\n## The paper and default presets per category\n");
    let _ = writeln!(s, "| category | paper | default |");
    let _ = writeln!(s, "|---|---:|---:|");
    for &(c, v) in &base.categories {
        let p = m.paper.category(c).map_or("".into(), |p| format!("{p:.4}"));
        let _ = writeln!(s, "| {c} | {p} | {v:.4} |");
    }
    let _ = writeln!(
        s,
        "| overall | {:.4} | {:.4} |",
        m.paper.overall, base.overall
    );
    if let (Some((pa, pb)), Some((da, db))) = (m.paper.halves, base.halves) {
        let _ = writeln!(s, "| first half | {pa:.4} | {da:.4} |");
        let _ = writeln!(s, "| second half | {pb:.4} | {db:.4} |");
    }
    let _ = writeln!(s, "{END}");
    s
}

/// The first line of ablate's section of the results page.
pub const BEGIN: &str = "<!-- ablate: begin (written by `cargo xtask ablate`) -->";
/// Its last line.
pub const END: &str = "<!-- ablate: end -->";

/// The results page `page` (empty when there is none yet) with ablate's section replaced by
/// `section` (from [`results_page`]), or put in after the page's title; the other sections
/// (the robustness tables, the tables written by hand) stay as they are.
pub fn splice(page: &str, section: &str) -> Result<String> {
    let page = if page.is_empty() { "# Results\n" } else { page };
    crate::results_page::splice(page, section, BEGIN, END, crate::results_page::Place::Top)
}

/// The UTC calendar day of `t`, `YYYY-MM-DD`.
pub fn utc_date(t: std::time::SystemTime) -> String {
    let secs = t
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    // Days since 1970-01-01 to a civil date (H. Hinnant's `civil_from_days`).
    let z = (secs / 86_400) as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!("{year:04}-{month:02}-{day:02}")
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(without: Option<Extension>, overall: f64, cup: f64) -> Run {
        Run {
            without,
            overall,
            halves: Some((overall, overall)),
            categories: vec![("Human", overall), ("Cup", cup)],
            seconds: 1.0,
        }
    }

    #[test]
    fn table_csv_and_heat_map_show_each_change() {
        let runs = [
            run(None, 0.10, 0.10),
            run(Some(Extension::Refine), 0.13, 0.05),
            run(Some(Extension::Tilt), 0.10, 0.10),
        ];
        let t = markdown(&runs);
        assert!(
            t.contains(
                "| refine | 0.1300 | +0.0300 | 0.1300 / 0.1300 | Human +0.0300 | Cup -0.0500 |"
            ),
            "{t}"
        );
        assert!(
            t.contains("| tilt | 0.1000 | +0.0000 | 0.1000 / 0.1000 |  |  |"),
            "{t}"
        );
        let c = csv(&runs);
        assert_eq!(c.lines().count(), 1 + 3 * 3);
        assert!(
            c.contains("refine,Cup,0.05\n") && c.contains(",overall,0.1\n"),
            "{c}"
        );
        let s = svg(&runs);
        // Two rows of three cells (two categories and overall).
        assert_eq!(s.matches("<rect x=").count(), 6);
        // Refine: Human and overall 30 thousandths worse (red), Cup 50 better (full blue).
        assert!(s.contains("fill=\"rgb(0,0,255)\""), "{s}");
        assert!(
            s.contains(">+30</text>") && s.contains(">-50</text>"),
            "{s}"
        );
        assert!(s.contains("rgb(255,102,102)"), "{s}");
        assert_eq!(markdown(&runs[1..]), "");
    }

    #[test]
    fn results_page_says_when_where_and_on_what() {
        let runs = [
            run(None, 0.10, 0.10),
            run(Some(Extension::Refine), 0.13, 0.05),
        ];
        let paper = run(None, 0.2, 0.3);
        let page = results_page(&Measured {
            date: "2026-12-17".into(),
            revision: "abc123".into(),
            data: PathBuf::from("/data/psb"),
            models: 2,
            runs: &runs,
            paper: &paper,
        });
        assert!(page.contains("- Measured: 2026-12-17\n"), "{page}");
        assert!(page.contains("- Revision: `abc123`\n"), "{page}");
        assert!(page.contains("- Data: `/data/psb` (2 models)\n"), "{page}");
        assert!(page.contains(&markdown(&runs)), "{page}");
        assert!(page.contains("| Cup | 0.3000 | 0.1000 |\n"), "{page}");
        assert!(page.contains("| overall | 0.2000 | 0.1000 |\n"), "{page}");
        assert!(
            page.contains("| second half | 0.2000 | 0.1000 |\n"),
            "{page}"
        );
    }

    #[test]
    fn ablate_replaces_only_its_own_section() {
        let runs = [run(None, 0.10, 0.10)];
        let paper = run(None, 0.2, 0.3);
        let measured = |date: &str| Measured {
            date: date.into(),
            revision: "abc123".into(),
            data: PathBuf::from("../shared/psb"),
            models: 2,
            runs: &runs,
            paper: &paper,
        };
        let first = results_page(&measured("2026-12-17"));
        assert!(first.starts_with(BEGIN) && first.ends_with(&format!("{END}\n")));
        // A new page: the title, then the section.
        let page = splice("", &first).unwrap();
        assert!(
            page.starts_with("# Results\n\n<!-- ablate: begin"),
            "{page}"
        );
        // Other sections after it stay, and a second run replaces only its own.
        let page = format!("{page}\n<!-- robust: begin -->\nrobust tables\n<!-- robust: end -->\n");
        let second = results_page(&measured("2026-12-22"));
        let again = splice(&page, &second).unwrap();
        assert!(again.contains("- Measured: 2026-12-22") && !again.contains("2026-12-17"));
        assert!(again.ends_with("<!-- robust: begin -->\nrobust tables\n<!-- robust: end -->\n"));
        assert_eq!(again.matches(BEGIN).count(), 1);
    }

    #[test]
    fn utc_dates() {
        use std::time::{Duration, UNIX_EPOCH};
        assert_eq!(utc_date(UNIX_EPOCH), "1970-01-01");
        // 2000-02-29 12:00 UTC and 2026-12-13 23:59:59 UTC.
        assert_eq!(
            utc_date(UNIX_EPOCH + Duration::from_secs(951_825_600)),
            "2000-02-29"
        );
        assert_eq!(
            utc_date(UNIX_EPOCH + Duration::from_secs(1_797_206_399)),
            "2026-12-13"
        );
    }

    #[test]
    fn ablating_the_refinement_on_two_fixtures() {
        // The stick figure as a Human (model 1) and the mug as a Cup (model 21), each with its
        // ground truth as the one human segmentation.
        let dir = tempfile::tempdir().unwrap();
        let fixtures = bench_psb::workspace_root().join("fixtures");
        for (id, name) in [(1, "stick"), (21, "mug")] {
            let seg = dir.path().join(format!("seg/{id}"));
            std::fs::create_dir_all(&seg).unwrap();
            std::fs::create_dir_all(dir.path().join("off")).unwrap();
            std::fs::copy(
                fixtures.join(format!("{name}.off")),
                dir.path().join(format!("off/{id}.off")),
            )
            .unwrap();
            std::fs::copy(
                fixtures.join(format!("{name}.seg")),
                seg.join(format!("{id}_0.seg")),
            )
            .unwrap();
        }
        let data = PsbDataset::open(dir.path()).unwrap();
        let runs = ablate(&data, &[1, 21], &[Extension::Refine], true).unwrap();
        assert_eq!(runs.len(), 2);
        assert_eq!(
            (runs[0].without, runs[1].without),
            (None, Some(Extension::Refine))
        );
        // The same scores as bench-psb's runs of the two parameter sets.
        for r in &runs {
            let off: Vec<Extension> = r.without.into_iter().collect();
            let pb = bench_psb::progress_bar(true);
            let b = method::run_preset(&data, &[1, 21], method::Preset::Default, &off, None, &pb)
                .unwrap();
            assert_eq!(r.overall, b.overall.ri);
        }
        // The refinement moves the mug's handle cuts onto its creases (see the fixture test).
        let (with, without) = (runs[0].category("Cup"), runs[1].category("Cup"));
        assert!(
            without.unwrap() > with.unwrap() + 0.01,
            "{with:?} {without:?}"
        );
    }
}
