//! Parts become labels, in one place: the parts of the marches, the handles and the crease
//! loops merged into one label per face by the label rules ([`assign_labels`]: laid down by
//! [`meshseg_part_labels::lay_parts`], split by the axis marches, finished by
//! [`meshseg_part_labels::Laying::finish`]), tidied once on the given mesh (duplicate faces take their twin's label, crumbs merge:
//! [`meshseg_mesh_core::labels::tidy`]), and the part tree built from them ([`build_tree`],
//! [`meshseg_part_labels::tree`]), from which every labelling is cut.

use meshseg_mesh_core::labels::tidy;
use meshseg_mesh_core::{FaceId, Topology, TriMesh};
use meshseg_part_labels::{
    Candidate, DroppedPart, Laid, NodeKind, Origin, PartTree, Proposal, Verdict,
};

use crate::params::Params;
use crate::results::{
    CreaseResult, Dropped, FeatureResult, HandleResult, Segmentation, own_candidate, proposal,
};

/// What [`assign_labels`] returns.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct Assigned {
    /// One label per face (`0..num_labels`, 0 the body).
    pub labels: Vec<u32>,
    /// The number of labels.
    pub num_labels: u32,
    /// The labels as the rules laid them, the part tree's skeleton ([`meshseg_part_labels::Laid`]).
    pub laid: Laid,
}

/// The parts of `results`, `handles` and `creases` merged into one label per face by the label
/// rules: laid down ([`meshseg_part_labels::lay_parts`]), split along their own axes
/// ([`Params::axis`], [`meshseg_plane_march::axis_split`]), finished ([`meshseg_part_labels::Laying::finish`]).
/// Records each part's label, or why it has none, in `results`, `handles` and `creases`.
pub fn assign_labels(
    mesh: &TriMesh,
    topo: &Topology,
    results: &mut [FeatureResult],
    handles: &mut [HandleResult],
    creases: &mut [CreaseResult],
    params: &Params,
) -> Assigned {
    let proposals: Vec<Proposal<'_>> = results.iter().map(proposal).collect();
    // `extra` is aligned with `handles`: every handle kept by `find_handles` has a part.
    let extra: Vec<Candidate<'_>> = handles
        .iter()
        .filter_map(|h| own_candidate(&h.handle.extraction))
        .collect();
    let crease_parts: Vec<Candidate<'_>> = creases
        .iter()
        .map(|c| Candidate::without_section(&c.part.faces, c.part.area))
        .collect();
    let mut laying = meshseg_part_labels::lay_parts(
        mesh,
        topo,
        &proposals,
        &extra,
        &crease_parts,
        &params.labels,
    );
    drop((proposals, extra, crease_parts));
    if let Some(a) = &params.axis {
        laying.split(|labels, next| {
            meshseg_plane_march::axis_split(mesh, labels, &(0..next).collect::<Vec<_>>(), next, a)
        });
    }
    let labelling = laying.finish(mesh, topo, &params.labels);
    let dropped = |v: &Verdict| v.rejected.map(Dropped::Rule);
    for (res, v) in results.iter_mut().zip(&labelling.verdicts) {
        res.label = v.own.label;
        if let Some(d) = dropped(&v.own) {
            res.dropped = Some(d);
        }
        for (o, w) in res.outer.iter_mut().zip(&v.outer) {
            o.label = w.label;
            o.dropped = dropped(w);
        }
    }
    for (h, v) in handles.iter_mut().zip(&labelling.extra) {
        h.label = v.label;
        h.dropped = dropped(v);
    }
    for (c, v) in creases.iter_mut().zip(&labelling.creases) {
        c.label = v.label;
        c.dropped = dropped(v);
    }
    Assigned {
        labels: labelling.labels,
        num_labels: labelling.num_labels,
        laid: labelling.laid,
    }
}

/// The last label step on the given mesh: duplicates take their twin's label, crumbs (segments
/// too small to be parts, see [`meshseg_mesh_core::labels`]) join the neighbour they share the longest
/// boundary with, objects being the mesh's components joined across non-manifold edges. The
/// labels recorded in `seg`'s results, handles and crease parts follow. Crumbs are those of
/// [`Params::crumbs`].
pub(crate) fn tidy_labels(
    mesh: &TriMesh,
    topo: &Topology,
    seg: &mut Segmentation,
    params: &Params,
) {
    let report = tidy(mesh, topo, &mut seg.labels, seg.num_labels, &params.crumbs);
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

/// The kind of rule a laid label's origin names, given the results it indexes.
fn kind_of(seg: &Segmentation, origin: Origin) -> NodeKind {
    match origin {
        Origin::Body { .. } => NodeKind::Body,
        Origin::Proposal { outer: Some(_), .. } => NodeKind::Outer,
        Origin::Proposal { index, outer: None } => {
            let ring = seg.results.get(index).and_then(|r| r.extraction.as_ref());
            if ring.is_some_and(|e| e.marches.len() > 1) {
                NodeKind::Ring
            } else {
                NodeKind::Feature
            }
        }
        Origin::Extra(_) => NodeKind::Handle,
        Origin::Crease(_) => NodeKind::Crease,
        Origin::Axis { .. } => NodeKind::Axis,
        Origin::Neck { .. } => NodeKind::Neck,
        _ => NodeKind::Body,
    }
}

/// The part tree of `seg` on `mesh`'s faces ([`meshseg_part_labels::PartTree::build`]), from its
/// (tidied) labels, the laid labels `laid` and the candidates the rules dropped. `face_of`
/// maps a face of the mesh the parts were found on to `mesh`'s (the sheets' split,
/// [`meshseg_mesh_core::sheets::Sheets::face_origin`]), `None` when they are the same mesh.
pub(crate) fn build_tree(
    mesh: &TriMesh,
    topo: &Topology,
    seg: &Segmentation,
    laid: &Laid,
    face_of: Option<&[u32]>,
    min_share: f64,
) -> PartTree {
    let map = |faces: &[FaceId]| -> Vec<FaceId> {
        match face_of {
            Some(m) => faces.iter().map(|f| FaceId(m[f.to_usize()])).collect(),
            None => faces.to_vec(),
        }
    };
    let reason = |d: Option<Dropped>| d.and_then(Dropped::reason);
    // (kind, origin, faces, reason) of every dropped candidate, in result order.
    let mut dropped: Vec<(NodeKind, Origin, Vec<FaceId>, meshseg_part_labels::Reason)> = Vec::new();
    for (index, r) in seg.results.iter().enumerate() {
        if let (Some(why), Some(part)) = (
            reason(r.dropped),
            r.extraction.as_ref().and_then(|e| e.part.as_ref()),
        ) {
            let origin = Origin::Proposal { index, outer: None };
            dropped.push((kind_of(seg, origin), origin, map(&part.faces), why));
        }
        for (neck, n) in r.necks.iter().enumerate() {
            let origin = Origin::Neck { index, neck };
            let why = meshseg_part_labels::Reason::Neck;
            dropped.push((NodeKind::Neck, origin, map(&n.part.faces), why));
        }
        for (o, outer) in r.outer.iter().enumerate() {
            if let Some(why) = reason(outer.dropped) {
                let origin = Origin::Proposal {
                    index,
                    outer: Some(o),
                };
                dropped.push((NodeKind::Outer, origin, map(&outer.part.faces), why));
            }
        }
    }
    for (i, h) in seg.handles.iter().enumerate() {
        if let (Some(why), Some(part)) = (reason(h.dropped), h.handle.extraction.part.as_ref()) {
            dropped.push((NodeKind::Handle, Origin::Extra(i), map(&part.faces), why));
        }
    }
    for (i, c) in seg.creases.iter().enumerate() {
        if let Some(why) = reason(c.dropped) {
            dropped.push((NodeKind::Crease, Origin::Crease(i), map(&c.part.faces), why));
        }
    }
    let parts: Vec<DroppedPart<'_>> = dropped
        .iter()
        .map(|(kind, origin, faces, reason)| DroppedPart {
            kind: *kind,
            origin: *origin,
            faces,
            reason: *reason,
        })
        .collect();
    PartTree::build(
        &seg.labels,
        seg.num_labels,
        &mesh.face_areas(),
        topo.face_components(),
        laid,
        |o| kind_of(seg, o),
        &parts,
        min_share,
        Some(topo),
        Some(&topo.edge_lengths(mesh)),
    )
}
