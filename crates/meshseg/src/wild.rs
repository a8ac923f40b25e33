//! Meshes from the wild (issue 20): duplicate faces and faces meeting at non-manifold edges are
//! segmented on the mesh's manifold sheets, and the labels are tidied on the mesh itself.
//!
//! 1. **Sheets** ([`mesh_core::sheets::split`]): a mesh with duplicate faces or non-manifold
//!    edges is segmented as its split mesh: the duplicates dropped, the faces cut apart at every
//!    non-manifold edge into sheets that the stages see as separate components (two mugs
//!    sharing an edge are two mugs; three sheets on one edge are three sheets). Feature points,
//!    marches and labels are those of the split mesh; the labels come back to the mesh's own
//!    faces, a duplicate taking its twin's label.
//! 2. **Tidy** ([`mesh_core::labels::tidy`]), the last step on every mesh: duplicates take
//!    their twin's label, and crumbs (segments too small to be parts, see
//!    [`mesh_core::labels`]) join the neighbour they share the longest boundary with. Objects
//!    are the mesh's own components joined across non-manifold edges, so a sheet too small to
//!    be a part joins the sheet it hangs on.
//!
//! For a split mesh, [`Segmentation::labels`] and the feature points' vertices
//! ([`Segmentation::features`]) are the given mesh's; the per-feature results
//! ([`Segmentation::results`]: faces, edges and vertices of the marches and parts) are those
//! of the split mesh, `mesh_core::sheets::split(mesh)`'s [`mesh_core::sheets::Sheets::mesh`]
//! (its vertices keep their ids, its faces their order without the duplicates).

use mesh_core::labels::{CrumbOptions, tidy};
use mesh_core::sheets::Sheets;
use mesh_core::{Topology, TriMesh, VertexId};

use crate::params::Params;
use crate::segment::{
    Feature, FeatureResult, HandleResult, SegmentError, Segmentation, segment,
    segment_with_features, topology,
};

/// Step 1 of the module docs: `mesh` segmented on its sheets `sheets`, from `features` (in the
/// mesh's vertex ids, which the split mesh keeps) or from the split mesh's own feature points.
pub(crate) fn segment_sheets(
    mesh: &TriMesh,
    topo: &Topology,
    sheets: &Sheets,
    features: Option<&[Feature]>,
    params: &Params,
) -> Result<Segmentation, SegmentError> {
    let split_topo = topology(&sheets.mesh)?;
    let mut seg = match features {
        Some(f) => segment_with_features(&sheets.mesh, &split_topo, f, params)?,
        None => segment(&sheets.mesh, params)?,
    };
    let mut labels = sheets.to_original(&seg.labels);
    seg.num_labels = tidy_labels(
        mesh,
        topo,
        &mut labels,
        seg.num_labels,
        &mut seg.results,
        &mut seg.handles,
        params,
    );
    seg.labels = labels;
    for f in &mut seg.features {
        f.vertex = VertexId::new(sheets.vertex_origin[f.vertex.to_usize()] as usize);
    }
    Ok(seg)
}

/// Step 2 of the module docs on `labels` (with `num_labels` labels); the labels recorded in
/// `results` and `handles` follow. Returns the number of labels after. Crumbs merge only with
/// [`part_labels::LabelOptions::merge_fragments`] (the default preset's, not the paper's).
pub(crate) fn tidy_labels(
    mesh: &TriMesh,
    topo: &Topology,
    labels: &mut [u32],
    num_labels: u32,
    results: &mut [FeatureResult],
    handles: &mut [HandleResult],
    params: &Params,
) -> u32 {
    let crumbs = if params.labels.merge_fragments {
        CrumbOptions::DEFAULT
    } else {
        CrumbOptions::PAPER
    };
    let report = tidy(mesh, topo, labels, num_labels, &crumbs);
    for r in results.iter_mut() {
        r.label = r.label.and_then(|l| report.map(l));
        for o in &mut r.outer {
            o.label = o.label.and_then(|l| report.map(l));
        }
    }
    for h in handles.iter_mut() {
        h.label = h.label.and_then(|l| report.map(l));
    }
    report.num_labels
}
