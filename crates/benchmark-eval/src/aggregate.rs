//! The benchmark's aggregation: per model, per category, overall.

use crate::error::EvalError;
use crate::evaluate::{EvalMesh, Scores, Segmentation};
use meshseg_mesh_core::{Topology, TriMesh};

/// The benchmark's 19 categories, each 20 consecutive model ids starting at `first`
/// (`first..first + 20`). Ids 261–280 (Spring) are not part of the benchmark.
pub const CATEGORIES: [(&str, u32); 19] = [
    ("Human", 1),
    ("Cup", 21),
    ("Glasses", 41),
    ("Airplane", 61),
    ("Ant", 81),
    ("Chair", 101),
    ("Octopus", 121),
    ("Table", 141),
    ("Teddy", 161),
    ("Hand", 181),
    ("Plier", 201),
    ("Fish", 221),
    ("Bird", 241),
    ("Armadillo", 281),
    ("Bust", 301),
    ("Mech", 321),
    ("Bearing", 341),
    ("Vase", 361),
    ("Fourleg", 381),
];

/// Models per category.
pub const MODELS_PER_CATEGORY: u32 = 20;

/// The category of a model id, or `None` for ids outside the benchmark (0, 261–280, > 400).
pub fn category(id: u32) -> Option<&'static str> {
    CATEGORIES
        .iter()
        .find(|&&(_, first)| (first..first + MODELS_PER_CATEGORY).contains(&id))
        .map(|&(name, _)| name)
}

/// The scores of one category: the mean over its models of their per-model means.
#[derive(Clone, Debug, PartialEq)]
pub struct CategoryScores {
    /// The category name ([`CATEGORIES`]), or `"Other"` for ids outside the benchmark.
    pub name: &'static str,
    /// Number of models averaged.
    pub models: usize,
    /// The mean scores (CD over the models where it is defined).
    pub mean: Scores,
}

/// Benchmark-level aggregation of per-model scores.
#[derive(Clone, Debug, PartialEq)]
pub struct Aggregate {
    /// Per category that has at least one model, in category (id) order; models outside the
    /// benchmark's categories are gathered last under `"Other"`.
    pub categories: Vec<CategoryScores>,
    /// The mean over all models (not over categories), `None` without models.
    pub overall: Option<Scores>,
}

/// Aggregates per-model scores `(id, mean over the model's references)` as the benchmark
/// does: per category the mean over its models, overall the mean over all models (CD over
/// those where it is defined). Models are averaged in ascending id order whatever the input
/// order, so the result is deterministic.
pub fn aggregate(per_model: &[(u32, Scores)]) -> Aggregate {
    let mut sorted: Vec<(u32, Scores)> = per_model.to_vec();
    sorted.sort_by_key(|&(id, _)| id);
    let mut categories = Vec::new();
    let names = CATEGORIES.iter().map(|&(n, _)| Some(n)).chain([None]);
    for name in names {
        let of: Vec<Scores> = sorted
            .iter()
            .filter(|&&(id, _)| category(id) == name)
            .map(|&(_, s)| s)
            .collect();
        if let Some(mean) = Scores::mean(&of) {
            categories.push(CategoryScores {
                name: name.unwrap_or("Other"),
                models: of.len(),
                mean,
            });
        }
    }
    let all: Vec<Scores> = sorted.iter().map(|&(_, s)| s).collect();
    Aggregate {
        categories,
        overall: Scores::mean(&all),
    }
}

/// Scores of one evaluated segmentation against each reference of a model, and their mean
/// (the benchmark's per-model score).
#[derive(Clone, Debug, PartialEq)]
pub struct ModelScores {
    /// One entry per reference, in the references' order.
    pub per_reference: Vec<Scores>,
    /// Number of segments of the evaluated segmentation (for [`human_baseline`]: of each human
    /// segmentation after normalisation, in order).
    pub segments: Vec<usize>,
    /// Their mean (CD over the references where it is defined).
    pub mean: Scores,
}

/// Evaluates one (already prepared) segmentation against every reference of a model.
///
/// # Errors
/// [`EvalError::TooFewReferences`] for an empty reference list, [`EvalError::LengthMismatch`] for segmentations of another mesh.
pub fn evaluate_model(
    em: &EvalMesh<'_>,
    seg: &Segmentation,
    references: &[Segmentation],
) -> Result<ModelScores, EvalError> {
    let per_reference = references
        .iter()
        .map(|r| em.evaluate(seg, r))
        .collect::<Result<Vec<_>, _>>()?;
    let mean = Scores::mean(&per_reference).ok_or(EvalError::TooFewReferences { found: 0 })?;
    Ok(ModelScores {
        per_reference,
        segments: vec![seg.num_segments()],
        mean,
    })
}

/// Scores `labels` of `mesh` against `references` (label lists of the same mesh), as
/// `meshseg eval` and Python's `meshseg.evaluate` do: the labels normalised as the
/// benchmark does ([`EvalMesh::prepare_normalized`]), or with `raw` as given; the references
/// as given. [`ModelScores::segments`] holds the evaluated segmentation's segment count.
///
/// # Errors
/// As [`EvalMesh::new`], [`EvalMesh::prepare`] and [`evaluate_model`].
pub fn evaluate_labels<R: AsRef<[u32]>>(
    mesh: &TriMesh,
    topo: &Topology,
    labels: &[u32],
    references: &[R],
    raw: bool,
) -> Result<ModelScores, EvalError> {
    let em = EvalMesh::new(mesh, topo)?;
    let seg = if raw {
        em.prepare(labels)
    } else {
        em.prepare_normalized(labels)
    }?;
    let refs = references
        .iter()
        .map(|r| em.prepare(r.as_ref()))
        .collect::<Result<Vec<_>, _>>()?;
    evaluate_model(&em, &seg, &refs)
}

/// The Human baseline of one model: every human segmentation, normalised as an evaluated
/// segmentation, against every *other* human segmentation of the model (as given).
///
/// Reading chosen for the mean: each human segmentation is treated like an algorithm's output
/// (its mean over the other references, CD over those where it is defined), and the model's
/// score is the mean of these over the humans. For every metric but CD this equals the mean
/// over all ordered pairs.
///
/// Returns the per-human means in [`ModelScores::per_reference`] (entry `i`: human `i`
/// against all others) and the model's score in [`ModelScores::mean`].
///
/// # Errors
/// [`EvalError::TooFewReferences`] with fewer than two references.
pub fn human_baseline(
    em: &EvalMesh<'_>,
    references: &[Segmentation],
) -> Result<ModelScores, EvalError> {
    if references.len() < 2 {
        return Err(EvalError::TooFewReferences {
            found: references.len(),
        });
    }
    let mut means = Vec::with_capacity(references.len());
    let mut segments = Vec::with_capacity(references.len());
    for (i, r) in references.iter().enumerate() {
        let normalized = em.normalized(r);
        // Splitting only adds segments: the same count means the same partition.
        let seg = if normalized.num_segments() == r.num_segments() {
            r
        } else {
            tracing::debug!(
                reference = i,
                before = r.num_segments(),
                after = normalized.num_segments(),
                "a human segmentation has disconnected segments"
            );
            &normalized
        };
        segments.push(seg.num_segments());
        let scores = references
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != i)
            .map(|(_, other)| em.evaluate(seg, other))
            .collect::<Result<Vec<_>, _>>()?;
        means.extend(Scores::mean(&scores));
    }
    let mean = Scores::mean(&means).ok_or(EvalError::TooFewReferences { found: 0 })?;
    Ok(ModelScores {
        per_reference: means,
        segments,
        mean,
    })
}
