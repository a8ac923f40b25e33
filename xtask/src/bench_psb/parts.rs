//! `cargo xtask bench-psb --parts PROTOCOL`: the method told the number of segments, in the
//! four protocols of Chen, Golovinskiy & Funkhouser 2009 (the benchmark paper; Hong & Kim's
//! Table 2 uses them).
//!
//! For each human segmentation a model is compared against, the part count is set to
//! - `by-segmentation`: that human segmentation's own segment count;
//! - `by-model`: the mode of the counts over the model's human segmentations;
//! - `by-category`: the mode over the human segmentations of the category's models in the run;
//! - `by-dataset`: the mode over the human segmentations of all the run's models.
//!
//! **Counting.** A human segmentation's segment count is the number of distinct labels in its
//! `.seg` file: the benchmark scores references as given (labels compacted, never split into
//! connected components; [`meshseg_benchmark_eval::EvalMesh::prepare`]), so that is the count the
//! scoring sees. Only the evaluated segmentation is normalised.
//!
//! **Mode.** Every human segmentation is one vote (a model with more references weighs more in
//! its category and in the dataset); on a tie the smaller count wins.
//!
//! **Cutting.** Each model is segmented once, and every count it needs is cut from the part
//! tree (`meshseg::Segmentation::labels_with_parts`): a count outside the tree's range is
//! clamped to it, and the protocol's normalisation may still split a segment in two, so the
//! counts asked for, cut and scored are all reported ([`runner::PartCounts`]).
//!
//! [`runner::PartCounts`]: super::runner::PartCounts

use std::collections::BTreeMap;

use anyhow::{Context, Result};
use meshseg_benchmark_eval::{PsbDataset, category, compact_labels};
use rayon::prelude::*;

/// One of Chen et al.'s four protocols for a method told the number of segments.
#[derive(Copy, Clone, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Protocol {
    /// Each human segmentation's own segment count.
    #[value(name = "by-segmentation")]
    Segmentation,
    /// The mode of the counts over the model's human segmentations.
    #[value(name = "by-model")]
    Model,
    /// The mode over the human segmentations of the model's category (in the run).
    #[value(name = "by-category")]
    Category,
    /// The mode over the human segmentations of all the run's models.
    #[value(name = "by-dataset")]
    Dataset,
}

impl Protocol {
    /// The name on the command line and in the reports (`by-model`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Protocol::Segmentation => "by-segmentation",
            Protocol::Model => "by-model",
            Protocol::Category => "by-category",
            Protocol::Dataset => "by-dataset",
        }
    }
}

/// The most frequent value; on a tie the smallest. `None` when there is none.
pub fn mode(counts: impl IntoIterator<Item = usize>) -> Option<usize> {
    let mut votes: BTreeMap<usize, usize> = BTreeMap::new();
    for c in counts {
        *votes.entry(c).or_default() += 1;
    }
    // Ascending counts: `>` keeps the first (smallest) of equally frequent ones.
    let mut best: Option<(usize, usize)> = None;
    for (c, n) in votes {
        if best.is_none_or(|(_, m)| n > m) {
            best = Some((c, n));
        }
    }
    best.map(|(c, _)| c)
}

/// The segment count of every human segmentation of `models` (distinct labels of its `.seg`
/// file), per model in reference order ([`PsbDataset::reference_paths`], as
/// [`PsbDataset::load_model`] reads them).
///
/// # Errors
/// A model without references or a `.seg` file that cannot be read or does not have one label
/// per face, naming the model and the file.
pub fn reference_counts(data: &PsbDataset, models: &[u32]) -> Result<BTreeMap<u32, Vec<usize>>> {
    models
        .par_iter()
        .map(|&id| -> Result<(u32, Vec<usize>)> {
            let faces = data.face_count(id).with_context(|| format!("model {id}"))?;
            let counts = data
                .reference_paths(id)
                .with_context(|| format!("model {id}"))?
                .into_iter()
                .map(|p| -> Result<usize> {
                    let labels = meshseg_mesh_core::read_seg(&p, Some(faces))
                        .with_context(|| format!("model {id}"))?;
                    Ok(compact_labels(&labels).1)
                })
                .collect::<Result<Vec<_>>>()?;
            Ok((id, counts))
        })
        .collect()
}

/// The part count each human segmentation is compared at under `protocol`, per model in
/// reference order, from the human segmentations' own counts (`counts`, as
/// [`reference_counts`] gives them; its models are the run's).
pub fn requested_counts(
    protocol: Protocol,
    counts: &BTreeMap<u32, Vec<usize>>,
) -> BTreeMap<u32, Vec<usize>> {
    let all = || counts.values().flatten().copied();
    let of_category = |id: u32| {
        counts
            .iter()
            .filter(move |&(&other, _)| category(other) == category(id))
            .flat_map(|(_, c)| c.iter().copied())
    };
    let dataset = mode(all());
    let mut categories: BTreeMap<Option<&str>, Option<usize>> = BTreeMap::new();
    counts
        .iter()
        .map(|(&id, own)| {
            let one = match protocol {
                Protocol::Segmentation => return (id, own.clone()),
                Protocol::Model => mode(own.iter().copied()),
                Protocol::Category => *categories
                    .entry(category(id))
                    .or_insert_with(|| mode(of_category(id))),
                Protocol::Dataset => dataset,
            };
            // A model has at least one reference, so every mode above exists.
            (id, vec![one.unwrap_or(1); own.len()])
        })
        .collect()
}
