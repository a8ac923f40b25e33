//! Running a method over the benchmark: per-model evaluation in parallel, then aggregation.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use indicatif::ProgressBar;
use meshseg_benchmark_eval::{
    CategoryScores, EvalMesh, PsbDataset, Scores, aggregate, category, evaluate_model,
    human_baseline,
};
use meshseg_mesh_core::TriMesh;
use rayon::prelude::*;

use super::parts::Protocol;

/// The result of one model.
#[derive(Clone, Debug)]
pub struct ModelResult {
    /// The model id.
    pub id: u32,
    /// Its category ([`meshseg_benchmark_eval::CATEGORIES`]), `"Other"` outside the benchmark's ids.
    pub category: &'static str,
    /// Number of faces of the mesh.
    pub faces: usize,
    /// Number of human segmentations it was scored against.
    pub references: usize,
    /// Number of segments of the evaluated segmentation after normalisation (for the Human
    /// baseline: the mean over the human segmentations).
    pub segments: f64,
    /// The model's score: the mean over its references (CD over those where it is defined).
    pub scores: Scores,
    /// One entry per reference, in reference order (for the Human baseline: entry `i` is human
    /// `i` against all the others).
    #[allow(dead_code)] // Read by the tests; no report shows per-reference scores yet.
    pub per_reference: Vec<Scores>,
    /// The evaluated labels as the method returned them (before normalisation), one per face;
    /// `None` for the Human baseline. Kept for reports that show the segmentation.
    pub labels: Option<Vec<u32>>,
    /// Seconds spent reading the mesh and its references.
    pub load_seconds: f64,
    /// Seconds spent in the segmenter (0 for the Human baseline).
    pub segment_seconds: f64,
    /// Seconds spent evaluating (preparing references and scoring).
    pub eval_seconds: f64,
    /// With `--parts`: the part counts asked for, cut and scored, against the automatic one.
    pub parts: Option<PartCounts>,
}

/// The part counts of one model told the number of segments ([`super::parts`]), each a mean
/// over the model's references (one labelling scored per reference).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct PartCounts {
    /// The count the protocol asked for.
    pub requested: f64,
    /// The segments of the labelling cut from the part tree (the count asked for, clamped to
    /// the tree's range).
    pub cut: f64,
    /// The segments the scoring saw, after the protocol's normalisation (also
    /// [`ModelResult::segments`]).
    pub scored: f64,
    /// The segments of the automatic labelling.
    pub auto: f64,
    /// The segments of the automatic labelling after normalisation.
    pub auto_scored: f64,
}

/// What a segmenter told the part counts returns for one model.
#[derive(Clone, Debug)]
pub struct Cuts {
    /// The automatic labelling, one label per face.
    pub auto: Vec<u32>,
    /// One labelling per count asked for, in the order asked.
    pub labellings: Vec<Vec<u32>>,
}

/// The result of a whole run.
#[derive(Clone, Debug)]
pub struct BenchResults {
    /// The method's name (`"human"`, `"none"`, the segmentation folder's name, a preset...).
    pub method: String,
    /// The benchmark folder.
    pub data: PathBuf,
    /// Per model, ascending id.
    pub models: Vec<ModelResult>,
    /// Per category, in category order (see [`meshseg_benchmark_eval::aggregate`]).
    pub categories: Vec<CategoryScores>,
    /// The mean over all models.
    pub overall: Scores,
    /// The number of models and the mean over each half of them (see [`halves`]), `None` when a category has
    /// fewer than 2 models.
    pub halves: Option<[(usize, Scores); 2]>,
    /// Wall-clock seconds of the whole run.
    pub seconds: f64,
    /// Number of rayon threads used.
    pub threads: usize,
    /// The protocol the method was told the part counts by (`--parts`), if it was.
    pub parts: Option<Protocol>,
}

/// Splits the models in two halves, the first half (rounded up) of every category's models
/// by id and the rest, and returns the number of models and the mean over each. A parameter tuned on one half of the
/// benchmark should hold on the other; a change that helps only one half of the run is
/// likely fitted to its models. `None` when a category (or the models outside them) has
/// fewer than 2 models.
pub fn halves(per_model: &[(u32, Scores)]) -> Option<[(usize, Scores); 2]> {
    let mut by_category: std::collections::BTreeMap<Option<&str>, Vec<(u32, Scores)>> =
        std::collections::BTreeMap::new();
    for &(id, s) in per_model {
        by_category.entry(category(id)).or_default().push((id, s));
    }
    let mut half: [Vec<Scores>; 2] = [Vec::new(), Vec::new()];
    for models in by_category.values_mut() {
        if models.len() < 2 {
            return None;
        }
        models.sort_by_key(|&(id, _)| id);
        let first = models.len().div_ceil(2);
        for (i, &(_, s)) in models.iter().enumerate() {
            half[usize::from(i >= first)].push(s);
        }
    }
    Some([
        (half[0].len(), Scores::mean(&half[0])?),
        (half[1].len(), Scores::mean(&half[1])?),
    ])
}

fn timed<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let t = Instant::now();
    let v = f();
    (v, t.elapsed().as_secs_f64())
}

/// Runs `per_model` over `models` in parallel (order-independent map, collected in input
/// order), then aggregates. `per_model` must be deterministic for the run to be.
fn run_models<F>(
    data: &PsbDataset,
    models: &[u32],
    method: &str,
    progress: &ProgressBar,
    per_model: F,
) -> Result<BenchResults>
where
    F: Fn(u32) -> Result<ModelResult> + Sync,
{
    let mut runs = run_models_multi(data, models, &[method.to_string()], progress, |id| {
        per_model(id).map(|r| vec![r])
    })?;
    runs.pop().context("one run")
}

/// As [`run_models`] for `per_model` returning one result per method of `methods` (in that
/// order): one [`BenchResults`] per method, each aggregated on its own.
fn run_models_multi<F>(
    data: &PsbDataset,
    models: &[u32],
    methods: &[String],
    progress: &ProgressBar,
    per_model: F,
) -> Result<Vec<BenchResults>>
where
    F: Fn(u32) -> Result<Vec<ModelResult>> + Sync,
{
    if models.is_empty() {
        bail!("no models to evaluate in {}", data.root().display());
    }
    let start = Instant::now();
    progress.set_length(models.len() as u64);
    let results = models
        .par_iter()
        .map(|&id| {
            let r = per_model(id)
                .and_then(|rs| {
                    if rs.len() == methods.len() {
                        Ok(rs)
                    } else {
                        bail!("{} results for {} methods", rs.len(), methods.len())
                    }
                })
                .with_context(|| format!("model {id}"));
            progress.inc(1);
            r
        })
        .collect::<Result<Vec<_>>>()?;
    progress.finish_and_clear();
    let seconds = start.elapsed().as_secs_f64();
    let mut by_method: Vec<Vec<ModelResult>> =
        vec![Vec::with_capacity(models.len()); methods.len()];
    for rs in results {
        for (k, r) in rs.into_iter().enumerate() {
            by_method[k].push(r);
        }
    }
    methods
        .iter()
        .zip(by_method)
        .map(|(method, mut results)| {
            results.sort_by_key(|r| r.id);
            let per: Vec<(u32, Scores)> = results.iter().map(|r| (r.id, r.scores)).collect();
            let agg = aggregate(&per);
            Ok(BenchResults {
                method: method.clone(),
                data: data.root().to_path_buf(),
                models: results,
                categories: agg.categories,
                overall: agg.overall.context("no models")?,
                halves: halves(&per),
                seconds,
                threads: rayon::current_num_threads(),
                parts: None,
            })
        })
        .collect()
}

/// Segments every model of `models` with `segmenter` (given the model id and its mesh) and
/// scores the result against the model's human segmentations with the benchmark's protocol
/// (normalisation, then the mean over references).
///
/// The segmenter must return one label per face; any error fails the run, naming the model.
pub fn run_segmenter_with_id<F>(
    data: &PsbDataset,
    models: &[u32],
    method: &str,
    progress: &ProgressBar,
    segmenter: F,
) -> Result<BenchResults>
where
    F: Fn(u32, &TriMesh) -> Result<Vec<u32>> + Sync,
{
    let mut runs = run_segmenter_multi(data, models, &[method.to_string()], progress, |id, m| {
        segmenter(id, m).map(|l| vec![l])
    })?;
    runs.pop().context("one run")
}

/// As [`run_segmenter_with_id`] for a segmenter that returns several labellings of each
/// model, one per method of `methods` in that order (e.g. the cuts of one part tree at several
/// salience thresholds): each is scored against all the model's references, as a run of its
/// own, and one [`BenchResults`] comes back per method. The model is loaded and segmented once;
/// every run records the same load and segmentation seconds, and its own evaluation's.
pub fn run_segmenter_multi<F>(
    data: &PsbDataset,
    models: &[u32],
    methods: &[String],
    progress: &ProgressBar,
    segmenter: F,
) -> Result<Vec<BenchResults>>
where
    F: Fn(u32, &TriMesh) -> Result<Vec<Vec<u32>>> + Sync,
{
    run_models_multi(data, models, methods, progress, |id| {
        let (model, load_seconds) = timed(|| data.load_model(id));
        let model = model?;
        let (labellings, segment_seconds) = timed(|| segmenter(id, &model.mesh));
        let labellings = labellings.context("segmenting")?;
        let (prepared, refs_seconds) = timed(|| -> Result<_> {
            let em = EvalMesh::new(&model.mesh, &model.topology)?;
            let refs = model
                .references
                .iter()
                .map(|(_, l)| em.prepare(l))
                .collect::<Result<Vec<_>, _>>()?;
            Ok((em, refs))
        });
        let (em, refs) = prepared?;
        labellings
            .into_iter()
            .map(|labels| {
                let (evaluated, eval_seconds) = timed(|| -> Result<_> {
                    let seg = em.prepare_normalized(&labels)?;
                    Ok((seg.num_segments(), evaluate_model(&em, &seg, &refs)?))
                });
                let (segments, scores) = evaluated?;
                Ok(ModelResult {
                    id,
                    category: category(id).unwrap_or("Other"),
                    faces: model.mesh.num_faces(),
                    references: model.references.len(),
                    segments: segments as f64,
                    scores: scores.mean,
                    per_reference: scores.per_reference,
                    labels: Some(labels),
                    load_seconds,
                    segment_seconds,
                    eval_seconds: refs_seconds + eval_seconds,
                    parts: None,
                })
            })
            .collect()
    })
}

/// The number of distinct labels.
fn distinct(labels: &[u32]) -> usize {
    meshseg_benchmark_eval::compact_labels(labels).1
}

/// As [`run_segmenter_with_id`] for a method told the part count of each reference
/// (`--parts`, [`super::parts`]): `requested` holds, per model in reference order, the count
/// each human segmentation is compared at. The segmenter is called once a model with the
/// distinct counts needed (ascending) and returns one labelling per count; each reference is
/// scored against the labelling of its count (normalised as the protocol says), and the model's
/// score is the mean over its references, as without counts. [`ModelResult::labels`] keeps
/// the labelling scored against the first reference; [`BenchResults::parts`] is `protocol`.
pub fn run_segmenter_with_counts<F>(
    data: &PsbDataset,
    models: &[u32],
    method: &str,
    progress: &ProgressBar,
    protocol: Protocol,
    requested: &std::collections::BTreeMap<u32, Vec<usize>>,
    segmenter: F,
) -> Result<BenchResults>
where
    F: Fn(u32, &TriMesh, &[usize]) -> Result<Cuts> + Sync,
{
    let mut results = run_models(data, models, method, progress, |id| {
        let (model, load_seconds) = timed(|| data.load_model(id));
        let model = model?;
        let asked = requested
            .get(&id)
            .with_context(|| format!("no part counts for model {id}"))?;
        if asked.len() != model.references.len() {
            bail!(
                "{} part counts for the {} human segmentations of model {id} (did {} change?)",
                asked.len(),
                model.references.len(),
                data.reference_dir(id).display()
            );
        }
        let mut counts = asked.clone();
        counts.sort_unstable();
        counts.dedup();
        let (cuts, segment_seconds) = timed(|| segmenter(id, &model.mesh, &counts));
        let cuts = cuts.context("segmenting")?;
        if cuts.labellings.len() != counts.len() {
            bail!(
                "the segmenter returned {} labellings for {} part counts",
                cuts.labellings.len(),
                counts.len()
            );
        }
        let (evaluated, eval_seconds) = timed(|| -> Result<_> {
            let em = EvalMesh::new(&model.mesh, &model.topology)?;
            let segs = cuts
                .labellings
                .iter()
                .map(|l| em.prepare_normalized(l))
                .collect::<Result<Vec<_>, _>>()?;
            let auto_scored = em.prepare_normalized(&cuts.auto)?.num_segments();
            let of = |n: usize| counts.partition_point(|&c| c < n);
            let per_reference = model
                .references
                .iter()
                .zip(asked)
                .map(|((_, l), &n)| em.evaluate(&segs[of(n)], &em.prepare(l)?))
                .collect::<Result<Vec<_>, _>>()?;
            let mean = meshseg_benchmark_eval::Scores::mean(&per_reference)
                .context("a model without references")?;
            Ok((segs, auto_scored, per_reference, mean))
        });
        let (segs, auto_scored, per_reference, mean) = evaluated?;
        let refs = asked.len() as f64;
        let over = |f: &dyn Fn(usize) -> usize| {
            asked
                .iter()
                .map(|&n| f(counts.partition_point(|&c| c < n)) as f64)
                .sum::<f64>()
                / refs
        };
        let parts = PartCounts {
            requested: asked.iter().sum::<usize>() as f64 / refs,
            cut: over(&|k| distinct(&cuts.labellings[k])),
            scored: over(&|k| segs[k].num_segments()),
            auto: distinct(&cuts.auto) as f64,
            auto_scored: auto_scored as f64,
        };
        let first = counts.partition_point(|&c| c < asked[0]);
        Ok(ModelResult {
            id,
            category: category(id).unwrap_or("Other"),
            faces: model.mesh.num_faces(),
            references: model.references.len(),
            segments: parts.scored,
            scores: mean,
            per_reference,
            labels: cuts.labellings.into_iter().nth(first),
            load_seconds,
            segment_seconds,
            eval_seconds,
            parts: Some(parts),
        })
    })?;
    results.parts = Some(protocol);
    Ok(results)
}

/// As [`run_segmenter_with_id`] for a segmenter that needs only the mesh, e.g.
/// `|mesh| meshseg::segment(mesh, &options)`.
pub fn run_segmenter<F>(
    data: &PsbDataset,
    models: &[u32],
    method: &str,
    progress: &ProgressBar,
    segmenter: F,
) -> Result<BenchResults>
where
    F: Fn(&TriMesh) -> Result<Vec<u32>> + Sync,
{
    run_segmenter_with_id(data, models, method, progress, |_, mesh| segmenter(mesh))
}

/// The None baseline: one segment for the whole mesh.
pub fn run_none_baseline(
    data: &PsbDataset,
    models: &[u32],
    progress: &ProgressBar,
) -> Result<BenchResults> {
    run_segmenter(data, models, "none", progress, |mesh| {
        Ok(vec![0; mesh.num_faces()])
    })
}

/// The models of `models` that have a `<dir>/<id>.seg` file.
pub fn models_with_segs(dir: &Path, models: &[u32]) -> Vec<u32> {
    models
        .iter()
        .copied()
        .filter(|id| dir.join(format!("{id}.seg")).is_file())
        .collect()
}

/// Evaluates an existing folder of `<id>.seg` files (one label per face) on every model of
/// `models` that has one.
pub fn run_seg_dir(
    data: &PsbDataset,
    models: &[u32],
    dir: &Path,
    method: &str,
    progress: &ProgressBar,
) -> Result<BenchResults> {
    if !dir.is_dir() {
        bail!("{}: no such segmentation folder", dir.display());
    }
    let with = models_with_segs(dir, models);
    if with.is_empty() {
        bail!(
            "{}: no <id>.seg file for any of the {} models of {}",
            dir.display(),
            models.len(),
            data.root().display()
        );
    }
    run_segmenter_with_id(data, &with, method, progress, |id, mesh| {
        let path = dir.join(format!("{id}.seg"));
        Ok(meshseg_mesh_core::read_seg(&path, Some(mesh.num_faces()))?)
    })
}

/// The Human baseline: every human segmentation of each model against every other one
/// ([`meshseg_benchmark_eval::human_baseline`]).
pub fn run_human_baseline(
    data: &PsbDataset,
    models: &[u32],
    progress: &ProgressBar,
) -> Result<BenchResults> {
    run_models(data, models, "human", progress, |id| {
        let (model, load_seconds) = timed(|| data.load_model(id));
        let model = model?;
        let (result, eval_seconds) = timed(|| -> Result<_> {
            let em = EvalMesh::new(&model.mesh, &model.topology)?;
            let refs = model
                .references
                .iter()
                .map(|(_, l)| em.prepare(l))
                .collect::<Result<Vec<_>, _>>()?;
            Ok(human_baseline(&em, &refs)?)
        });
        let scores = result?;
        let segments =
            scores.segments.iter().sum::<usize>() as f64 / scores.segments.len().max(1) as f64;
        Ok(ModelResult {
            id,
            category: category(id).unwrap_or("Other"),
            faces: model.mesh.num_faces(),
            references: model.references.len(),
            segments,
            scores: scores.mean,
            per_reference: scores.per_reference,
            labels: None,
            load_seconds,
            segment_seconds: 0.0,
            eval_seconds,
            parts: None,
        })
    })
}
