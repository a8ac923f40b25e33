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
//! ([`Segmentation::results`]: faces, edges and vertices of the marches and parts), like the
//! handles' and the crease parts', are those of the split mesh, `mesh_core::sheets::split(mesh)`'s [`mesh_core::sheets::Sheets::mesh`]
//! (its vertices keep their ids, its faces their order without the duplicates).

use mesh_core::labels::{CrumbOptions, tidy};
use mesh_core::sheets::Sheets;
use mesh_core::{Topology, TriMesh, VertexId};

use crate::params::Params;
use crate::segment::{
    Feature, SegmentError, Segmentation, segment, segment_with_features, topology,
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
    seg.labels = sheets.to_original(&seg.labels);
    tidy_labels(mesh, topo, &mut seg, params);
    for f in &mut seg.features {
        f.vertex = VertexId::new(sheets.vertex_origin[f.vertex.to_usize()] as usize);
    }
    Ok(seg)
}

/// Step 2 of the module docs on `seg`'s labels (of `mesh`'s faces); the labels recorded in
/// its results, handles and crease parts follow. Crumbs merge only with
/// [`part_labels::LabelOptions::merge_fragments`] (the default preset's, not the paper's).
pub(crate) fn tidy_labels(
    mesh: &TriMesh,
    topo: &Topology,
    seg: &mut Segmentation,
    params: &Params,
) {
    let crumbs = if params.labels.merge_fragments {
        CrumbOptions::DEFAULT
    } else {
        CrumbOptions::PAPER
    };
    let report = tidy(mesh, topo, &mut seg.labels, seg.num_labels, &crumbs);
    let map = |l: &mut Option<u32>| *l = l.and_then(|l| report.map(l));
    for r in &mut seg.results {
        map(&mut r.label);
        for o in &mut r.outer {
            map(&mut o.label);
        }
    }
    for h in &mut seg.handles {
        map(&mut h.label);
    }
    for c in &mut seg.creases {
        map(&mut c.label);
    }
    seg.num_labels = report.num_labels;
}
