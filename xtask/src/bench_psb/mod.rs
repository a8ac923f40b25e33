//! `cargo xtask bench-psb`: run a segmentation method (or a baseline) over the Princeton
//! Segmentation Benchmark and report its scores per model, per category and overall.
//!
//! ```text
//! cargo xtask bench-psb [--data DIR] [--preset paper|default [--without NAME,...] |
//!                       --baseline human|none | --segs SEGDIR] [--out DIR] [--models IDS]
//!                       [--name NAME] [--parts by-segmentation|by-model|by-category|by-dataset
//!                       | --salience T,...]
//! ```
//!
//! - `--preset paper|default` (the default mode, `default` when nothing else is given):
//!   segment every model with `meshseg::segment` and the preset's parameters; the None
//!   baseline is measured in the same run and printed beside the method's RI, with the
//!   segmentation time per mesh against its face count ([`method`]).
//! - `--without NAME,...`: the default preset with these extensions switched off
//!   (`meshseg::Extension`; `--without refine` measures what the boundary refinement brings).
//! - `--with NAME,...`: switch on extensions that neither preset uses
//!   (`meshseg::Extension::OPTIONAL`; the method is named `... with NAME`).
//! - `--data DIR`: the benchmark folder (`off/<id>.off`, `seg/<id>/<id>_<k>.seg`); default
//!   `../shared/psb` beside the workspace when it exists.
//! - `--data DIR` naming a COSEG folder (`SET/NAME.obj` with `SET/NAME.seg`, e.g.
//!   `../shared/coseg`; detected by its layout): the method (`--preset`, `--without`) or
//!   `--baseline none` is scored on COSEG alone, per set and overall ([`coseg`]); the
//!   benchmark-only options are refused.
//! - `--coseg DIR` (with `--preset`, not with `--parts` or `--salience`): the same method is
//!   also scored on that COSEG folder, and its table is printed below the benchmark's, with
//!   one line holding the benchmark's overall and halves beside COSEG's overall and sets (its
//!   files go to `coseg.json`, `coseg.txt` and `coseg_per_shape.csv` in `--out`).
//! - `--baseline human`: every human segmentation against every other one of its model;
//!   `--baseline none`: one segment per mesh.
//! - `--segs SEGDIR`: an existing folder of `<id>.seg` files (e.g. another program's output),
//!   evaluated on every model of DIR that has one.
//! - `--out DIR`: where `summary.json`, `summary.md`, `per_model.csv` and `categories.csv`
//!   go; default `target/bench-psb` in the workspace.
//! - `--models IDS`: only these models (`1,2,5-9`).
//! - `--salience T,...` (with `--preset`): each model is segmented once and scored at the
//!   automatic level and at the labelling cut from its part tree at each salience threshold T
//!   (`meshseg_part_labels::Cut::Salience`: every part of salience at least T whose parent is in),
//!   each as a run of its own. A table of the sweep (mean segments, RI error overall, against
//!   the automatic labelling and in both halves, the categories that lose and gain most) is
//!   printed and written to `salience.md`, every category's RI error of every run to
//!   `salience.csv`. With one T the run is that threshold's (its table, files and report as
//!   for the automatic labelling, the method named `..., salience T`); with several only the
//!   sweep is written. `--salience-of share|relative` thresholds each node's area share
//!   alone, or its salience over the model's largest (but the roots'), instead;
//!   `--salience-skip REASON,...` leaves out the candidates the label rules dropped for these
//!   reasons (`part-too-large`, `flat-section`, `merged`, `uncut-neck`).
//! - `--parts PROTOCOL` (with `--preset`): the method is told the number of segments, in one
//!   of Chen et al.'s four protocols ([`parts`]): each model is segmented once and, for each
//!   human segmentation, scored with the labelling cut from its part tree at that reference's
//!   count, its model's, its category's or the whole run's. The method's name ends in
//!   `, parts PROTOCOL`, `summary.json` has `"parts"` and the mean part counts, and the table
//!   a line of the counts asked for, cut and scored beside the automatic labelling's.
//!
//! The per-category and overall table is printed on stdout, progress on stderr. Below the
//! overall row come two halves of the run ([`runner::halves`]): the first half of every
//! category's models by id, and the rest. Whoever tunes a parameter on the run can check
//! that its gain holds on both, since the benchmark's other half is kept back to measure how
//! well the method generalises. Models run in
//! parallel with rayon; results are collected and aggregated in ascending id order, so the
//! scores do not depend on the thread count.
//!
//! # API (for adding methods and reports)
//! - [`runner::run_segmenter`]`(data, models, name, progress, |mesh: &TriMesh| ->
//!   anyhow::Result<Vec<u32>>)`: segment every model with a closure, time it, normalise and
//!   score against the human segmentations; [`runner::run_segmenter_with_id`] also passes
//!   the model id. [`runner::run_none_baseline`], [`runner::run_seg_dir`] and
//!   [`runner::run_human_baseline`] are the built-in methods.
//! - They return a [`runner::BenchResults`]: per model ([`runner::ModelResult`]: id,
//!   category, faces, references, segments, mean scores, per-reference scores, load /
//!   segment / eval seconds), per category, overall, the two halves, wall seconds,
//!   threads. Nothing is
//!   printed or written by the runner except the progress bar passed in.
//! - [`output`] turns it into text ([`output::table`]), CSV, Markdown and `summary.json`
//!   ([`output::summary_json`], [`output::write_outputs`]); [`output::PUBLISHED_RI`]
//!   holds the published 2009 Rand Index anchors printed beside results. The HTML report
//!   (`crate::report`) can be filled from a `BenchResults`: the method's labels are kept
//!   per model in [`runner::ModelResult::labels`], mesh and human paths come from
//!   [`meshseg_benchmark_eval::PsbDataset`].

pub mod coarse;
pub mod coseg;
pub mod method;
pub mod output;
pub mod parts;
pub mod runner;

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use meshseg_benchmark_eval::{CosegDataset, PsbDataset};

use output::RunInfo;

/// The workspace root (the parent of the xtask crate).
pub fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("."))
}

/// A baseline method.
#[derive(Copy, Clone, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Baseline {
    /// Every human segmentation against every other one of the same model.
    Human,
    /// One segment for the whole mesh.
    None,
}

/// Arguments of `cargo xtask bench-psb`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The benchmark folder (default: ../shared/psb beside the workspace, when it exists).
    #[arg(long, value_name = "DIR")]
    pub data: Option<PathBuf>,
    /// Also score the method on this COSEG folder (`SET/NAME.obj` with `SET/NAME.seg`),
    /// printed below the benchmark's table.
    #[arg(long, value_name = "DIR", conflicts_with_all = ["segs", "baseline", "parts", "salience"])]
    pub coseg: Option<PathBuf>,
    /// Evaluate an existing folder of `<id>.seg` files.
    #[arg(long, value_name = "SEGDIR", conflicts_with = "baseline")]
    pub segs: Option<PathBuf>,
    /// Compute a baseline instead.
    #[arg(long, value_enum)]
    pub baseline: Option<Baseline>,
    /// Segment with `meshseg::segment` and this parameter preset (the default mode when
    /// neither --segs nor --baseline is given: `--preset default`).
    #[arg(long, value_parser = method::preset_parser(), conflicts_with_all = ["segs", "baseline"])]
    pub preset: Option<method::Preset>,
    /// Switch off these extensions of the default preset, comma-separated (an ablation;
    /// see `meshseg::Extension`).
    #[arg(
        long,
        value_name = "NAME,...",
        value_delimiter = ',',
        value_parser = method::extension_parser(),
        conflicts_with_all = ["segs", "baseline"]
    )]
    pub without: Vec<meshseg::Extension>,
    /// Switch on these extensions that neither preset uses, comma-separated
    /// (`meshseg::Extension::OPTIONAL`: `profile`); not with `--parts` or `--salience`.
    #[arg(
        long,
        value_name = "NAME,...",
        value_delimiter = ',',
        value_parser = method::optional_parser(),
        conflicts_with_all = ["segs", "baseline", "parts", "salience"]
    )]
    pub with: Vec<meshseg::Extension>,
    /// Segment each model's simplification to about this many faces (meshoptimizer's edge
    /// collapse, as the library's proxy) and carry the labels back to its faces by nearest
    /// face: how the method does on coarse meshes such as other benchmarks' (about 1,000
    /// faces), scored against the same references.
    #[arg(long, value_name = "FACES", conflicts_with_all = ["segs", "baseline"])]
    pub coarse: Option<usize>,
    /// Tell the method the number of segments, for each human segmentation compared
    /// against, by one of Chen et al. 2009's protocols: that segmentation's own count, or the
    /// mode (ties: the smaller) over its model's, its category's or all the run's human
    /// segmentations.
    #[arg(long, value_enum, value_name = "PROTOCOL", conflicts_with_all = ["segs", "baseline"])]
    pub parts: Option<parts::Protocol>,
    /// Score the labellings cut from each model's part tree at these salience thresholds
    /// (comma-separated, e.g. `0.005,0.01`): every part whose salience is at least T and
    /// whose parent is in. Prints a sweep table against the automatic labelling (scored in the
    /// same run); with one T, also its full table and report as for the automatic labelling.
    #[arg(
        long,
        value_name = "T,...",
        value_delimiter = ',',
        value_parser = salience_parser,
        conflicts_with_all = ["segs", "baseline", "parts"]
    )]
    pub salience: Vec<f64>,
    /// What `--salience` thresholds: each node's salience, its area share alone, or its
    /// salience over the model's largest (but the roots').
    #[arg(
        long,
        value_enum,
        value_name = "OF",
        default_value = "salience",
        requires = "salience"
    )]
    pub salience_of: method::SalienceOf,
    /// With `--salience`: leave out the candidates the label rules dropped for these reasons
    /// (comma-separated: part-too-large, flat-section, merged, uncut-neck), whatever their
    /// salience.
    #[arg(
        long,
        value_name = "REASON,...",
        value_delimiter = ',',
        value_parser = method::reason_parser,
        requires = "salience"
    )]
    pub salience_skip: Vec<meshseg::part_labels::Reason>,
    /// Output folder (default: target/bench-psb in the workspace).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Only these model ids, e.g. `1,2,21-30`.
    #[arg(long, value_name = "IDS")]
    pub models: Option<String>,
    /// The method's name in the reports (default: human, none, or the SEGDIR folder's name).
    #[arg(long)]
    pub name: Option<String>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Skip report.html (and the Human and None baselines it computes).
    #[arg(long)]
    pub no_report: bool,
}

/// Parses one `--salience` threshold: a finite number.
pub fn salience_parser(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(t) if t.is_finite() => Ok(t),
        _ => Err(format!("{s:?} is not a finite number")),
    }
}

/// Parses `1,2,5-9`.
pub fn parse_ids(s: &str) -> Result<Vec<u32>> {
    let mut ids = Vec::new();
    for part in s.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let num = |t: &str| {
            t.trim()
                .parse::<u32>()
                .with_context(|| format!("bad model id {t:?} in {s:?}"))
        };
        match part.split_once('-') {
            Some((a, b)) => {
                let (a, b) = (num(a)?, num(b)?);
                if a > b {
                    bail!("bad model range {part:?}");
                }
                ids.extend(a..=b);
            }
            None => ids.push(num(part)?),
        }
    }
    ids.sort_unstable();
    ids.dedup();
    Ok(ids)
}

/// The models of `--models IDS` (all of the dataset's without it); an id the dataset does not
/// have is an error.
pub fn select_models(
    data: &PsbDataset,
    data_dir: &std::path::Path,
    ids: Option<&str>,
) -> Result<Vec<u32>> {
    let Some(s) = ids else {
        return Ok(data.models().to_vec());
    };
    let want = parse_ids(s)?;
    let missing: Vec<u32> = want
        .iter()
        .copied()
        .filter(|id| !data.models().contains(id))
        .collect();
    if !missing.is_empty() {
        bail!("models {missing:?} are not in {}", data_dir.display());
    }
    Ok(want)
}

/// The default benchmark folder, `../shared/psb` beside the workspace, if it exists.
pub fn default_data_dir() -> Option<PathBuf> {
    let d = workspace_root().join("../shared/psb");
    d.is_dir().then_some(d)
}

/// A progress bar on stderr (hidden with `quiet`).
pub fn progress_bar(quiet: bool) -> ProgressBar {
    let pb = ProgressBar::with_draw_target(Some(0), ProgressDrawTarget::stderr());
    if quiet {
        pb.set_draw_target(ProgressDrawTarget::hidden());
    }
    pb.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} models ({eta})")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    pb
}

/// A COSEG segmenter: one label per face of the mesh.
type CosegSegmenter = Box<dyn Fn(&meshseg_mesh_core::TriMesh) -> Result<Vec<u32>> + Sync>;

/// The COSEG segmenter of the method mode (`--preset`, `--without`) or of `--baseline none`.
fn coseg_segmenter(args: &Args) -> Result<(String, CosegSegmenter)> {
    if args.baseline == Some(Baseline::None) {
        return Ok((
            "none".into(),
            Box::new(|m: &meshseg_mesh_core::TriMesh| Ok(vec![0; m.num_faces()])),
        ));
    }
    let preset = args.preset.unwrap_or(method::Preset::Default);
    let params = args
        .with
        .iter()
        .fold(preset.params_without(&args.without)?, |p, &e| p.with(e));
    let name = method::with_name(
        method::method_name(preset, &args.without, None, None),
        &args.with,
    );
    Ok((
        name,
        Box::new(move |m: &meshseg_mesh_core::TriMesh| {
            Ok(meshseg::segment(m, &params)
                .map_err(|e| anyhow::anyhow!("{e}"))?
                .labels)
        }),
    ))
}

/// Scores the method (or `--baseline none`) on a COSEG folder.
fn run_coseg(args: &Args, dir: &std::path::Path, quiet: bool) -> Result<coseg::CosegResults> {
    let data = CosegDataset::open(dir)?;
    let (name, segmenter) = coseg_segmenter(args)?;
    let name = args.name.clone().unwrap_or(name);
    coseg::run(&data, &name, &progress_bar(quiet), segmenter)
}

/// `cargo xtask bench-psb --data COSEG`: the COSEG table alone.
fn run_coseg_alone(args: &Args, dir: &std::path::Path) -> Result<()> {
    let refused = [
        ("--segs", args.segs.is_some()),
        ("--baseline human", args.baseline == Some(Baseline::Human)),
        ("--coarse", args.coarse.is_some()),
        ("--parts", args.parts.is_some()),
        ("--salience", !args.salience.is_empty()),
        ("--models", args.models.is_some()),
        ("--coseg", args.coseg.is_some()),
    ];
    if let Some((flag, _)) = refused.iter().find(|(_, on)| *on) {
        bail!(
            "{}: a COSEG folder; {flag} is for the benchmark's folders only",
            dir.display()
        );
    }
    let results = run_coseg(args, dir, args.quiet)?;
    print!("{}", coseg::table(&results));
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| workspace_root().join("target/bench-psb"));
    for p in coseg::write_outputs(&results, &RunInfo::detect(&workspace_root()), &out)? {
        eprintln!("wrote {}", p.display());
    }
    Ok(())
}

/// `cargo xtask bench-psb`.
pub fn run(args: Args) -> Result<()> {
    let data_dir = match &args.data {
        Some(d) => d.clone(),
        None => default_data_dir()
            .context("no --data DIR given and ../shared/psb does not exist beside the workspace")?,
    };
    if CosegDataset::detect(&data_dir) {
        return run_coseg_alone(&args, &data_dir);
    }
    // Open the COSEG folder before the long benchmark run, so that a wrong path fails first.
    if let Some(dir) = &args.coseg {
        CosegDataset::open(dir)?;
    }
    let data = PsbDataset::open(&data_dir)?;
    let models = select_models(&data, &data_dir, args.models.as_deref())?;
    let pb = progress_bar(args.quiet);
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| workspace_root().join("target/bench-psb"));
    let info = RunInfo::detect(&workspace_root());
    let mut sweep = None;
    let results = match (&args.segs, args.baseline) {
        (Some(dir), _) => {
            let name = args.name.clone().unwrap_or_else(|| {
                dir.file_name()
                    .map_or_else(|| dir.display().to_string(), |n| n.to_string_lossy().into())
            });
            runner::run_seg_dir(&data, &models, dir, &name, &pb)?
        }
        (None, Some(Baseline::Human)) => runner::run_human_baseline(&data, &models, &pb)?,
        (None, Some(Baseline::None)) => runner::run_none_baseline(&data, &models, &pb)?,
        (None, None) => {
            let preset = args.preset.unwrap_or(method::Preset::Default);
            match args.parts {
                None if !args.salience.is_empty() => {
                    let t = &args.salience;
                    let mut runs = method::run_preset_with_salience(
                        &data,
                        &models,
                        preset,
                        &args.without,
                        args.coarse,
                        t,
                        &method::SalienceCut {
                            of: args.salience_of,
                            skip: args.salience_skip.clone(),
                        },
                        &pb,
                    )?;
                    let table = method::salience_table(t, &runs);
                    std::fs::create_dir_all(&out)
                        .with_context(|| format!("creating {}", out.display()))?;
                    for (file, text) in [
                        ("salience.md", table.clone()),
                        ("salience.csv", method::salience_csv(t, &runs)),
                    ] {
                        let p = out.join(file);
                        std::fs::write(&p, text)
                            .with_context(|| format!("writing {}", p.display()))?;
                        eprintln!("wrote {}", p.display());
                    }
                    if t.len() > 1 {
                        print!("{table}");
                        return Ok(());
                    }
                    sweep = Some(table);
                    runs.pop().context("the threshold's run")?
                }
                None => {
                    let params = args
                        .with
                        .iter()
                        .fold(preset.params_without(&args.without)?, |p, &e| p.with(e));
                    let name = method::with_name(
                        method::method_name(preset, &args.without, args.coarse, None),
                        &args.with,
                    );
                    method::run_params(&data, &models, &params, &name, args.coarse, &pb)?
                }
                Some(p) => method::run_preset_with_parts(
                    &data,
                    &models,
                    preset,
                    &args.without,
                    args.coarse,
                    p,
                    &pb,
                )?,
            }
        }
    };
    // The method mode also measures the None baseline in the same run, for comparison.
    let versus = if args.segs.is_none() && args.baseline.is_none() {
        let none = runner::run_none_baseline(&data, &models, &progress_bar(true))?;
        Some(format!(
            "{}\n{}",
            method::versus_none(&results, &none),
            method::timing(&results)
        ))
    } else {
        None
    };
    let mut results = results;
    if let (Some(name), None) = (&args.name, &args.segs) {
        results.method = name.clone();
    }
    print!("{}", output::table(&results));
    if let Some(v) = &versus {
        print!("\n{v}");
    }
    if let Some(t) = &sweep {
        print!("\n{t}");
    }
    let coseg = match &args.coseg {
        Some(dir) => Some(run_coseg(&args, dir, args.quiet)?),
        None => None,
    };
    if let Some(c) = &coseg {
        print!(
            "\n{}\n{}",
            coseg::table(c),
            coseg::side_by_side(&results, c)
        );
    }
    let mut written = output::write_outputs(&results, &info, &out)?;
    if let Some(c) = &coseg {
        written.extend(coseg::write_outputs(c, &info, &out)?);
    }
    for p in written {
        eprintln!("wrote {}", p.display());
    }
    if !args.no_report {
        let stats = crate::report::write_bench_report(&results, &data, &info, &out)?;
        eprintln!(
            "wrote {} ({} thumbnails, {:.2} s)",
            stats.html.display(),
            stats.images,
            stats.elapsed.as_secs_f64()
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests;
