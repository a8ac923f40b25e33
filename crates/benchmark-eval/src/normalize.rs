//! The protocol's normalisation of an evaluated segmentation.

use std::collections::HashMap;

use mesh_core::Topology;

use crate::error::EvalError;

/// Renumbers labels `0..k` in order of first appearance in face order; returns the new labels
/// and `k`.
///
/// Label classes (which faces share a label) are unchanged, so no metric changes.
pub fn compact_labels(labels: &[u32]) -> (Vec<u32>, usize) {
    let mut map: HashMap<u32, u32> = HashMap::new();
    let out = labels
        .iter()
        .map(|&l| {
            let next = map.len() as u32;
            *map.entry(l).or_insert(next)
        })
        .collect();
    (out, map.len())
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
