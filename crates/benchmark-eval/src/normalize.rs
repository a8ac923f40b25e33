//! The protocol's normalisation of an evaluated segmentation.

use std::collections::HashMap;

use meshseg_mesh_core::Topology;

use crate::error::EvalError;

/// Renumbers labels `0..k` in order of first appearance in face order; returns the new labels
/// and `k`.
///
/// Label classes (which faces share a label) are unchanged, so no metric changes.
pub fn compact_labels(labels: &[u32]) -> (Vec<u32>, usize) {
    const UNSET: u32 = u32::MAX;
    let max = labels.iter().copied().max().unwrap_or(0) as usize;
    let mut k = 0u32;
    let out = if max <= 2 * labels.len() + 1024 {
        // Small labels (the usual case): a lookup table instead of hashing.
        let mut map = vec![UNSET; max + 1];
        labels
            .iter()
            .map(|&l| {
                let m = &mut map[l as usize];
                if *m == UNSET {
                    *m = k;
                    k += 1;
                }
                *m
            })
            .collect()
    } else {
        let mut map: HashMap<u32, u32> = HashMap::new();
        labels
            .iter()
            .map(|&l| {
                *map.entry(l).or_insert_with(|| {
                    k += 1;
                    k - 1
                })
            })
            .collect()
    };
    (out, k as usize)
}

/// The benchmark protocol's normalisation of an evaluated segmentation (Chen et al. 2009,
/// evaluator release 1.0).
///
/// 1. Labels are renumbered `0..k` by first appearance in face order ([`compact_labels`]).
/// 2. Every label is split into its edge-connected components (faces sharing an edge, as in
///    [`Topology::face_neighbors`]): the component holding the label's lowest-numbered face
///    keeps the label, every further component gets a new label `k, k + 1, ...`.
///
/// Reading chosen for the order of the new labels (the scores do not depend on it): faces are
/// scanned in order and a component is numbered when its lowest face is reached, so new labels
/// follow the components' lowest faces.
///
/// The benchmark's human segmentations are already normalised (up to renumbering); the
/// protocol applies this to the segmentation being evaluated, not to the references.
///
/// # Errors
/// [`EvalError::LabelCount`] if `labels` does not have one label per face of `topo`.
pub fn normalize_segmentation(topo: &Topology, labels: &[u32]) -> Result<Vec<u32>, EvalError> {
    let n = topo.num_faces();
    if labels.len() != n {
        return Err(EvalError::LabelCount {
            what: "segmentation",
            expected: n,
            found: labels.len(),
        });
    }
    let (compact, k) = compact_labels(labels);
    let adj = topo.face_neighbors_raw();
    const UNSET: u32 = u32::MAX;
    let mut out = vec![UNSET; n];
    let mut claimed = vec![false; k];
    let mut next = k as u32;
    let mut stack = Vec::new();
    for seed in 0..n {
        if out[seed] != UNSET {
            continue;
        }
        let l = compact[seed];
        let new = if claimed[l as usize] {
            next += 1;
            next - 1
        } else {
            claimed[l as usize] = true;
            l
        };
        out[seed] = new;
        stack.push(seed as u32);
        while let Some(f) = stack.pop() {
            for &g in &adj[f as usize] {
                if g != u32::MAX && out[g as usize] == UNSET && compact[g as usize] == l {
                    out[g as usize] = new;
                    stack.push(g);
                }
            }
        }
    }
    if next as usize > k {
        tracing::debug!(labels = k, segments = next, "normalisation split labels");
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::compact_labels;

    #[test]
    fn compact_small_and_large_labels() {
        assert_eq!(compact_labels(&[5, 5, 2, 9, 2]), (vec![0, 0, 1, 2, 1], 3));
        // Labels far above the face count take the hashing path, with the same result.
        let big = [4_000_000_000, 7, 4_000_000_000, 3_000_000_000];
        assert_eq!(compact_labels(&big), (vec![0, 1, 0, 2], 3));
        assert_eq!(compact_labels(&[]), (vec![], 0));
    }
}
