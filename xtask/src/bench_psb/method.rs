//! The method mode of `cargo xtask bench-psb` (`--preset paper|default`, the default mode):
//! segments every model with `meshseg::segment`, then prints beside the method's table the
//! None baseline's RI per category (measured in the same run) and the time per mesh against
//! its face count.

use std::fmt::Write as _;

use anyhow::Result;
use indicatif::ProgressBar;
use meshseg_benchmark_eval::PsbDataset;

use super::output;
use super::parts::{self, Protocol};
use super::runner::{self, BenchResults};

/// A `meshseg::segment` parameter preset (the library's: `paper` or `default`).
pub use meshseg::Preset;

/// The parsers of `--preset` and `--without`, as `meshseg segment`'s.
pub use meshseg_cli::method::{extension_parser, preset_parser};

/// The method's name: `marching-plane-default`, with ` without a,b` for switched-off
/// extensions, ` at N faces` with `coarse` and `, parts P` with a protocol.
pub fn method_name(
    preset: Preset,
    without: &[meshseg::Extension],
    coarse: Option<usize>,
    parts: Option<Protocol>,
) -> String {
    let mut name = format!("marching-plane-{}", preset.label(without));
    if let Some(n) = coarse {
        let _ = write!(name, " at {n} faces");
    }
    if let Some(p) = parts {
        let _ = write!(name, ", parts {}", p.name());
    }
    name
}

/// Segments `mesh` with `params` as [`run_preset`] does, on its simplification to about
/// `coarse` faces when it is larger; returns the segmentation and, for a simplification, the coarse face nearest to
/// each of the mesh's faces (to carry labels back by).
fn segment(
    id: u32,
    mesh: &meshseg::mesh::TriMesh,
    params: &meshseg::Params,
    coarse: Option<usize>,
) -> Result<(meshseg::Segmentation, Option<Vec<usize>>)> {
    let run = |m: &meshseg::mesh::TriMesh| {
        meshseg::segment(m, params).map_err(|e| anyhow::anyhow!("model {id}: {e}"))
    };
    match coarse {
        // A mesh no larger than the bound is its own simplification.
        Some(n) if mesh.num_faces() > n => {
            let proxy = meshseg::proxy::simplify(mesh, n);
            let seg = run(&proxy.mesh)?;
            Ok((seg, Some(super::coarse::nearest_faces(mesh, &proxy.mesh))))
        }
        _ => Ok((run(mesh)?, None)),
    }
}

/// Labels of a (possibly coarse) segmentation on the mesh's own faces.
fn carried(labels: Vec<u32>, nearest: Option<&[usize]>) -> Vec<u32> {
    match nearest {
        None => labels,
        Some(near) => near.iter().map(|&j| labels[j]).collect(),
    }
}

/// Segments and scores every model with the preset, with the extensions of `without`
/// switched off (the method is then named `marching-plane-default without a,b`). With
/// `coarse`, each model is segmented on its simplification to about that many faces and the
/// labels are carried back to its faces ([`super::coarse`]; the name ends in `at N faces`).
pub fn run_preset(
    data: &PsbDataset,
    models: &[u32],
    preset: Preset,
    without: &[meshseg::Extension],
    coarse: Option<usize>,
    progress: &ProgressBar,
) -> Result<BenchResults> {
    let params = preset.params_without(without)?;
    let name = method_name(preset, without, coarse, None);
    run_params(data, models, &params, &name, coarse, progress)
}

/// The name of the preset with the extensions of `with` switched on (`..., with profile`).
pub fn with_name(name: String, with: &[meshseg::Extension]) -> String {
    if with.is_empty() {
        return name;
    }
    let names: Vec<&str> = with.iter().map(|e| e.name()).collect();
    format!("{name} with {}", names.join(","))
}

/// As [`run_preset`] with the parameters given, the method named `name`.
pub fn run_params(
    data: &PsbDataset,
    models: &[u32],
    params: &meshseg::Params,
    name: &str,
    coarse: Option<usize>,
    progress: &ProgressBar,
) -> Result<BenchResults> {
    runner::run_segmenter_with_id(data, models, name, progress, |id, mesh| {
        let run = |m: &meshseg::mesh::TriMesh| {
            meshseg::segment(m, params).map_err(|e| anyhow::anyhow!("model {id}: {e}"))
        };
        match coarse {
            None => Ok(run(mesh)?.labels),
            // A mesh no larger than the bound is its own simplification.
            Some(n) if mesh.num_faces() <= n => Ok(run(mesh)?.labels),
            Some(n) => {
                let proxy = meshseg::proxy::simplify(mesh, n);
                let seg = run(&proxy.mesh)?;
                Ok(super::coarse::carry_back(mesh, &proxy.mesh, &seg.labels))
            }
        }
    })
}

/// Parses an extension of `--with` by name: one that neither preset switches on
/// (`meshseg::Extension::OPTIONAL`).
pub fn optional_parser() -> impl clap::builder::TypedValueParser<Value = meshseg::Extension> {
    use clap::builder::TypedValueParser as _;
    clap::builder::PossibleValuesParser::new(meshseg::Extension::OPTIONAL.iter().map(|e| e.name()))
        .try_map(|s| s.parse::<meshseg::Extension>())
}

/// As [`run_preset`] for the method told the number of segments by `protocol`
/// ([`super::parts`]): each model is segmented once and every part count its references need
/// is cut from its part tree (on the coarse mesh with `coarse`, then carried back). The name
/// ends in `, parts PROTOCOL`.
pub fn run_preset_with_parts(
    data: &PsbDataset,
    models: &[u32],
    preset: Preset,
    without: &[meshseg::Extension],
    coarse: Option<usize>,
    protocol: Protocol,
    progress: &ProgressBar,
) -> Result<BenchResults> {
    let params = preset.params_without(without)?;
    let name = method_name(preset, without, coarse, Some(protocol));
    let requested = parts::requested_counts(protocol, &parts::reference_counts(data, models)?);
    runner::run_segmenter_with_counts(
        data,
        models,
        &name,
        progress,
        protocol,
        &requested,
        |id, mesh, counts| {
            let (seg, nearest) = segment(id, mesh, &params, coarse)?;
            let labellings = counts
                .iter()
                .map(|&n| carried(seg.labels_with_parts(n), nearest.as_deref()))
                .collect();
            Ok(runner::Cuts {
                auto: carried(seg.labels, nearest.as_deref()),
                labellings,
            })
        },
    )
}

/// What `--salience` thresholds, node by node of the part tree.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum SalienceOf {
    /// Its salience (`PartNode::salience`: the tree's `Cut::Salience`).
    #[default]
    Salience,
    /// Its area share alone (`PartNode::area`), without the protrusion weight.
    Share,
    /// Its salience over the largest salience of the model's nodes with a level but the
    /// roots.
    Relative,
}

/// How `--salience` cuts: what it thresholds, and the dropped candidates it leaves out
/// whatever their salience (by the label rule that dropped them).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SalienceCut {
    /// What is thresholded.
    pub of: SalienceOf,
    /// The candidates dropped for these reasons never enter.
    pub skip: Vec<meshseg::part_labels::Reason>,
}

impl SalienceCut {
    /// The labelling of `tree` cut at `t`: the roots and every node whose measure is at least
    /// `t`, whose reason is not skipped and whose parent is in.
    pub fn labels(&self, tree: &meshseg::PartTree, t: f64) -> Vec<u32> {
        let largest = tree
            .nodes()
            .iter()
            .filter(|n| n.level.is_some() && n.parent.is_some())
            .map(|n| n.salience)
            .fold(0.0, f64::max);
        tree.labels_where(|_, n| {
            let value = match self.of {
                SalienceOf::Salience => n.salience,
                SalienceOf::Share => n.area,
                SalienceOf::Relative if largest > 0.0 => n.salience / largest,
                SalienceOf::Relative => 0.0,
            };
            value >= t && n.reason.is_none_or(|r| !self.skip.contains(&r))
        })
    }

    /// How the method's name says it: ` of share`, ` relative`, ` skipping a,b` (empty for
    /// the plain salience).
    pub fn label(&self) -> String {
        let mut s = match self.of {
            SalienceOf::Salience => String::new(),
            SalienceOf::Share => " of share".into(),
            SalienceOf::Relative => " relative".into(),
        };
        if !self.skip.is_empty() {
            let names: Vec<&str> = self.skip.iter().map(|r| r.name()).collect();
            let _ = write!(s, " skipping {}", names.join(","));
        }
        s
    }
}

/// Parses a reason of `--salience-skip` by its name (`part-too-large`, `flat-section`,
/// `merged`, `uncut-neck`).
pub fn reason_parser(s: &str) -> Result<meshseg::part_labels::Reason, String> {
    use meshseg::part_labels::Reason;
    Reason::ALL
        .into_iter()
        .find(|r| r.name() == s.trim())
        .ok_or_else(|| {
            let names: Vec<&str> = Reason::ALL.iter().map(|r| r.name()).collect();
            format!("{s:?} is not one of {}", names.join(", "))
        })
}

/// As [`run_preset`], scoring the automatic labelling and the labellings cut from each
/// model's part tree at each salience threshold of `thresholds` as `how` says
/// ([`SalienceCut::labels`]; on the coarse mesh with `coarse`, then carried back), each as a
/// run of its own: the automatic run first (named as [`run_preset`]'s), then one per
/// threshold, named `..., salience T` and [`SalienceCut::label`]. Each model is segmented
/// once.
#[allow(clippy::too_many_arguments)] // run_preset's, the thresholds and how to cut.
pub fn run_preset_with_salience(
    data: &PsbDataset,
    models: &[u32],
    preset: Preset,
    without: &[meshseg::Extension],
    coarse: Option<usize>,
    thresholds: &[f64],
    how: &SalienceCut,
    progress: &ProgressBar,
) -> Result<Vec<BenchResults>> {
    let params = preset.params_without(without)?;
    let auto = method_name(preset, without, coarse, None);
    let names: Vec<String> = std::iter::once(auto.clone())
        .chain(
            thresholds
                .iter()
                .map(|t| format!("{auto}, salience {t}{}", how.label())),
        )
        .collect();
    runner::run_segmenter_multi(data, models, &names, progress, |id, mesh| {
        let (seg, nearest) = segment(id, mesh, &params, coarse)?;
        let cuts = thresholds
            .iter()
            .map(|&t| carried(how.labels(seg.tree(), t), nearest.as_deref()));
        let mut all = vec![carried(seg.labels.clone(), nearest.as_deref())];
        all.extend(cuts);
        Ok(all)
    })
}

/// The salience sweep: for the automatic run (`runs[0]`) and each threshold's (the rest, as
/// [`run_preset_with_salience`] returns them), the mean segment count scored, the RI error
/// overall, against the automatic labelling's and in both halves, and the categories that lose
/// and gain most against the automatic labelling (Markdown).
pub fn salience_table(thresholds: &[f64], runs: &[BenchResults]) -> String {
    let mut s = String::new();
    let Some(auto) = runs.first() else {
        return s;
    };
    let _ = writeln!(
        s,
        "| salience | segments | RI error | against automatic | half 1 | half 2 | most worse | most better |"
    );
    let _ = writeln!(s, "|---|---:|---:|---:|---:|---:|---|---|");
    let name =
        std::iter::once("automatic".to_string()).chain(thresholds.iter().map(|t| format!("{t}")));
    for (label, r) in name.zip(runs) {
        let segments =
            r.models.iter().map(|m| m.segments).sum::<f64>() / r.models.len().max(1) as f64;
        let (h1, h2) = r
            .halves
            .map_or((f64::NAN, f64::NAN), |[(_, a), (_, b)]| (a.ri, b.ri));
        let (worst, best) =
            output::most_changed(&output::category_ri(auto), &output::category_ri(r));
        let _ = writeln!(
            s,
            "| {label} | {segments:.2} | {:.4} | {:+.4} | {h1:.4} | {h2:.4} | {worst} | {best} |",
            r.overall.ri,
            r.overall.ri - auto.overall.ri,
        );
    }
    s
}

/// One row per run and category, then `overall` and the two halves: `salience,category,ri`
/// (`salience` empty for the automatic labelling).
pub fn salience_csv(thresholds: &[f64], runs: &[BenchResults]) -> String {
    let mut s = String::from("salience,category,ri\n");
    let name = std::iter::once(String::new()).chain(thresholds.iter().map(|t| format!("{t}")));
    for (t, r) in name.zip(runs) {
        for c in &r.categories {
            let _ = writeln!(s, "{t},{},{}", c.name, c.mean.ri);
        }
        let _ = writeln!(s, "{t},overall,{}", r.overall.ri);
        if let Some([(_, a), (_, b)]) = &r.halves {
            let _ = writeln!(s, "{t},half 1,{}\n{t},half 2,{}", a.ri, b.ri);
        }
    }
    s
}

/// The method's RI beside the None baseline's, per category and overall, with `worse` where
/// the method is worse than doing nothing.
pub fn versus_none(method: &BenchResults, none: &BenchResults) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:<10} {:>8} {:>8}  (RI error; None measured in this run)",
        "category", "RI", "None"
    );
    for c in &method.categories {
        let n = none.categories.iter().find(|d| d.name == c.name);
        let nv = n.map_or(f64::NAN, |d| d.mean.ri);
        let _ = writeln!(
            s,
            "{:<10} {:>8.4} {:>8.4}{}",
            c.name,
            c.mean.ri,
            nv,
            if c.mean.ri > nv {
                "  worse than None"
            } else {
                ""
            }
        );
    }
    let _ = writeln!(
        s,
        "{:<10} {:>8.4} {:>8.4}",
        "overall", method.overall.ri, none.overall.ri
    );
    s
}

/// Segmentation time per mesh against its face count: bins of faces with the mean and
/// largest time, and the seconds per thousand faces over all meshes.
pub fn timing(method: &BenchResults) -> String {
    let mut s = String::new();
    let bins = [0usize, 5_000, 10_000, 20_000, 30_000, 40_000, usize::MAX];
    let _ = writeln!(
        s,
        "{:>15} {:>6} {:>10} {:>10}",
        "faces", "meshes", "mean s", "max s"
    );
    for w in bins.windows(2) {
        let ms: Vec<_> = method
            .models
            .iter()
            .filter(|m| m.faces >= w[0] && m.faces < w[1])
            .collect();
        if ms.is_empty() {
            continue;
        }
        let mean = ms.iter().map(|m| m.segment_seconds).sum::<f64>() / ms.len() as f64;
        let max = ms.iter().map(|m| m.segment_seconds).fold(0.0, f64::max);
        let hi = if w[1] == usize::MAX {
            "+".to_string()
        } else {
            format!("-{}", w[1])
        };
        let _ = writeln!(
            s,
            "{:>15} {:>6} {:>10.3} {:>10.3}",
            format!("{}{}", w[0], hi),
            ms.len(),
            mean,
            max
        );
    }
    let faces: usize = method.models.iter().map(|m| m.faces).sum();
    let secs: f64 = method.models.iter().map(|m| m.segment_seconds).sum();
    let _ = writeln!(
        s,
        "segmentation: {:.2} s in total over {} meshes ({:.3} s per 1000 faces, one thread each); \
         whole run (load, segment, evaluate, {} threads): {:.2} s",
        secs,
        method.models.len(),
        1000.0 * secs / faces.max(1) as f64,
        method.threads,
        method.seconds
    );
    s
}
