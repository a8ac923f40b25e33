//! Crease-loop parts ([`meshseg_part_labels::creases`], `Extension::CreaseParts`) in the pipeline, on
//! two benchmark models whose parts meet the body along closed concave creases and have no
//! tip: a machined part (326, Mech) and a bearing (342, Bearing). Without the rule one comes
//! out as a single segment and the other with its rings merged.

use meshseg::mesh::{read_mesh, read_seg};
use meshseg::{Extension, Params, segment};

/// The mean Rand Index error of `labels` against the model's human segmentations.
fn mean_ri(psb: &meshseg_benchmark_eval::PsbDataset, id: u32, labels: &[u32]) -> f64 {
    let refs = psb.reference_paths(id).unwrap();
    assert!(!refs.is_empty(), "model {id} has no references");
    let sum: f64 = refs
        .iter()
        .map(|r| {
            let truth = read_seg(r, Some(labels.len())).unwrap();
            meshseg_benchmark_eval::rand_index(labels, &truth).unwrap()
        })
        .sum();
    sum / refs.len() as f64
}

#[test]
fn crease_loops_cut_the_parts_of_a_machined_part_and_a_bearing() {
    let Some(dir) =
        test_meshes::psb_or_skip("crease_loops_cut_the_parts_of_a_machined_part_and_a_bearing")
    else {
        return;
    };
    let psb = meshseg_benchmark_eval::PsbDataset::open(&dir).unwrap();
    let without = Params::DEFAULT.without(Extension::CreaseParts);
    for id in [326, 342] {
        let mesh = read_mesh(psb.mesh_path(id)).unwrap();
        let with = segment(&mesh, &Params::DEFAULT).unwrap();
        let plain = segment(&mesh, &without).unwrap();
        let (a, b) = (
            mean_ri(&psb, id, &with.labels),
            mean_ri(&psb, id, &plain.labels),
        );
        eprintln!(
            "{id}: RI error {a:.4} ({} labels) with crease parts, {b:.4} ({} labels) without",
            with.num_labels, plain.num_labels
        );
        assert!(with.num_labels > plain.num_labels, "{id}");
        assert!(with.creases.iter().any(|c| c.label.is_some()), "{id}");
        assert!(plain.creases.is_empty(), "{id}");
        assert!(a < 0.1 && b > 0.2, "{id}: {a:.4} with, {b:.4} without");
    }
}
