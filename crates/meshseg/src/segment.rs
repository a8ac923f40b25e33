//! The whole marching-plane segmentation, as a short sequence of stage calls:
//!
//! 1. [`topology`]: the mesh's connectivity (non-manifold edges accepted). A mesh with
//!    duplicate faces or non-manifold edges is segmented on its manifold sheets instead, the
//!    duplicates dropped (`crate::wild`, [`mesh_core::sheets`]).
//! 2. Feature points (§3.1): [`mds_features::feature_points`].
//! 3. Per feature point, in parallel ([`march_feature`]): a geodesic distance field from it
//!    ([`geodesic::FmmSolver`]) and paths to the other feature points of its component; the
//!    target among them by §3.2 ([`plane_march::path`]: [`plane_march::far_targets`],
//!    [`plane_march::select_path`], [`plane_march::farthest_vertex`] for a lone feature
//!    point); the march, the boundary and the cut, repeated for ring-like parts (§3.3–3.6,
//!    [`ring_parts::extract_part_in_field`]); and the outer parts further along the same
//!    march ([`plane_march::outer_parts`]). **New kinds of parts are found here.**
//! 4. Labels ([`assign_labels`], [`part_labels::assign_labels`]): the parts are merged into
//!    one label per face by the label rules, then refined onto creases; last, duplicate faces
//!    take their twin's label and crumbs join a neighbour ([`mesh_core::labels::tidy`]).
//!    **Parts become labels here.**
//!
//! [`segment`] runs everything; [`segment_with_features`] starts from given feature points
//! (so that the expensive feature stage can be kept while the marching parameters change),
//! and [`march_feature`] and [`assign_labels`] are the two steps after it, each with a result
//! a caller can keep ([`FeatureResult`], [`Segmentation`]). Feature points are processed
//! independently; the result does not depend on the thread count. The parameters are
//! [`Params`], one options struct per stage.

use mesh_core::{DVec3, Topology, TopologyOptions, TriMesh, VertexId};
use part_labels::{Candidate, Proposal, Rejection};
use plane_march::{far_targets, farthest_vertex, select_path};
use rayon::prelude::*;
use ring_parts::{Extraction, Outcome, extract_part_in_field};

use crate::params::Params;

/// Errors of [`segment`].
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SegmentError {
    /// The mesh's connectivity could not be built.
    #[error(transparent)]
    Mesh(#[from] mesh_core::MeshError),
    /// A feature point names no vertex of the mesh.
    #[error("feature point {index}: vertex {vertex} is out of range ({num_vertices} vertices)")]
    FeatureOutOfRange {
        /// Index in the feature list.
        index: usize,
        /// The bad vertex.
        vertex: VertexId,
        /// The mesh's vertex count.
        num_vertices: usize,
    },
    /// The feature stage failed.
    #[error(transparent)]
    Features(#[from] mds_features::FeatureError),
    /// The mesh has no face: there is nothing to segment.
    #[error("the mesh has no faces")]
    EmptyMesh,
}

/// A feature point given to [`segment_with_features`].
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Feature {
    /// The mesh vertex.
    pub vertex: VertexId,
    /// Its position.
    pub position: DVec3,
    /// Its prominence score (from the feature stage; only reported).
    pub score: f64,
}

/// What happened at one feature point.
#[derive(Clone, Debug, PartialEq)]
pub struct FeatureResult {
    /// Index of the feature point in [`Segmentation::features`].
    pub feature: usize,
    /// The other feature point the marching path leads to, if there was one.
    pub target: Option<usize>,
    /// The vertex the marching path leads to: the target feature point's, or the vertex
    /// farthest from a feature point alone on its component ([`plane_march::TargetOptions::lone_target`]).
    pub target_vertex: Option<VertexId>,
    /// Eq. (1) straightness `D` of the path to each other feature point of the component
    /// (`(feature index, D)`), in feature order.
    pub candidates: Vec<(usize, f64)>,
    /// The marches and the cut (absent when the component has no other feature point).
    pub extraction: Option<Extraction>,
    /// Why this feature point gave no label of its own, if it did not.
    pub dropped: Option<Dropped>,
    /// The label of the part in the final labelling (`None` if it has none).
    pub label: Option<u32>,
    /// The outer parts ([`plane_march::outer_parts`]), innermost first.
    pub outer: Vec<OuterPart>,
}

/// A part cut at a later boundary along the same march ([`plane_march::outer_parts`]); it
/// holds the first part, which keeps its own label.
#[derive(Clone, Debug, PartialEq)]
pub struct OuterPart {
    /// The section index of the second boundary on the first march.
    pub boundary: usize,
    /// Everything on the feature point's side of the second boundary.
    pub part: plane_march::Part,
    /// The area of the boundary's cross-section.
    pub section_area: f64,
    /// The isoperimetric quotient of the boundary's cross-section
    /// ([`plane_march::CrossSection::compactness`]).
    pub section_compactness: f64,
    /// Why it is not in the labelling, if it is not.
    pub dropped: Option<Dropped>,
    /// Its label (of the faces outside the first part), if it has one.
    pub label: Option<u32>,
}

/// Why a feature point's part is not in the final labelling.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Dropped {
    /// No other feature point on its component: no marching path.
    NoTarget,
    /// The march or cut gave no part (see the extraction's outcome).
    NoPart(Outcome),
    /// The part is larger than [`part_labels::LabelOptions::max_part_fraction`] of the component.
    TooLarge,
    /// Most of the part lies in smaller parts; it merged into one of them.
    Merged,
    /// It was cut along a long thin section ([`part_labels::LabelOptions::min_compactness`]).
    FlatSection,
}

impl Dropped {
    /// A short lowercase name for reports.
    pub fn name(self) -> &'static str {
        match self {
            Dropped::NoTarget => "no-target",
            Dropped::NoPart(o) => o.name(),
            Dropped::TooLarge => "part-too-large",
            Dropped::Merged => "merged",
            Dropped::FlatSection => "flat-section",
        }
    }
}

/// A segmentation: one label per face and how it was found.
#[derive(Clone, Debug, PartialEq)]
pub struct Segmentation {
    /// One label per face: 0 for the body, `1..num_labels` for the parts.
    pub labels: Vec<u32>,
    /// Number of distinct labels (the body and the parts).
    pub num_labels: u32,
    /// The mesh's total area.
    pub area: f64,
    /// The feature points used.
    pub features: Vec<Feature>,
    /// One entry per feature point, in feature order.
    pub results: Vec<FeatureResult>,
}

/// Segments a mesh: feature points by `mds-features`, then [`segment_with_features`].
///
/// ```
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/mug.off");
/// let mesh = meshseg::mesh::read_mesh(path)?;
/// let seg = meshseg::segment(&mesh, &meshseg::Params::DEFAULT)?;
/// assert_eq!(seg.labels.len(), mesh.num_faces());
/// // The body is label 0; the mug's handle is a part of its own.
/// assert!(seg.num_labels >= 2);
/// assert!(seg.labels.iter().all(|&l| l < seg.num_labels));
/// # Ok(())
/// # }
/// ```
///
/// # Errors
/// [`SegmentError::EmptyMesh`] for a mesh without faces, [`SegmentError::Mesh`] when the
/// topology cannot be built, [`SegmentError::Features`] when the feature stage fails.
pub fn segment(mesh: &TriMesh, params: &Params) -> Result<Segmentation, SegmentError> {
    let topo = topology(mesh)?;
    // Duplicate faces, non-manifold edges: segmented on the manifold sheets ([`crate::wild`]).
    if let Some(sheets) = mesh_core::sheets::split(mesh) {
        return crate::wild::segment_sheets(mesh, &topo, &sheets, None, params);
    }
    let found = mds_features::feature_points(mesh, &topo, &params.features)?;
    let features: Vec<Feature> = found
        .points
        .iter()
        .map(|p| Feature {
            vertex: p.vertex,
            position: p.position,
            score: p.score,
        })
        .collect();
    segment_with_features(mesh, &topo, &features, params)
}

/// The topology [`segment`] uses: non-manifold edges are accepted (their extra faces are not
/// adjacent across them).
///
/// # Errors
/// [`SegmentError::EmptyMesh`], [`SegmentError::Mesh`].
pub fn topology(mesh: &TriMesh) -> Result<Topology, SegmentError> {
    if mesh.num_faces() == 0 {
        return Err(SegmentError::EmptyMesh);
    }
    Ok(Topology::with_options(
        mesh,
        TopologyOptions::DEFAULT.with_allow_non_manifold(true),
    )?)
}

/// Segments a mesh from given feature points: [`march_feature`] for each, then
/// [`assign_labels`].
///
/// # Errors
/// [`SegmentError::FeatureOutOfRange`] for a feature vertex that is not in the mesh,
/// [`SegmentError::EmptyMesh`] for a mesh without faces.
pub fn segment_with_features(
    mesh: &TriMesh,
    topo: &Topology,
    features: &[Feature],
    params: &Params,
) -> Result<Segmentation, SegmentError> {
    if mesh.num_faces() == 0 {
        return Err(SegmentError::EmptyMesh);
    }
    for (index, f) in features.iter().enumerate() {
        if f.vertex.to_usize() >= mesh.num_vertices() {
            return Err(SegmentError::FeatureOutOfRange {
                index,
                vertex: f.vertex,
                num_vertices: mesh.num_vertices(),
            });
        }
    }
    // Duplicate faces, non-manifold edges: segmented on the manifold sheets ([`crate::wild`]).
    if let Some(sheets) = mesh_core::sheets::split(mesh) {
        return crate::wild::segment_sheets(mesh, topo, &sheets, Some(features), params);
    }
    let solver = geodesic::FmmSolver::new(mesh, topo);
    let mut results: Vec<FeatureResult> = (0..features.len())
        .into_par_iter()
        .map(|i| march_feature(mesh, topo, &solver, features, i, params))
        .collect();
    let (mut labels, num_labels) = assign_labels(mesh, topo, &mut results, params);
    // Duplicates take their twin's label, crumbs merge ([`crate::wild`]).
    let num_labels =
        crate::wild::tidy_labels(mesh, topo, &mut labels, num_labels, &mut results, params);
    Ok(Segmentation {
        labels,
        num_labels,
        area: mesh.total_area(),
        features: features.to_vec(),
        results,
    })
}

/// Step 3 of the module docs for feature point `i` of `features`: its target, its marches
/// and cuts, its outer parts. The result has no label yet ([`assign_labels`]).
pub fn march_feature(
    mesh: &TriMesh,
    topo: &Topology,
    solver: &geodesic::FmmSolver<'_>,
    features: &[Feature],
    i: usize,
    params: &Params,
) -> FeatureResult {
    let step = params.ring.march.step(mesh.total_area());
    let src = features[i].vertex;
    let dist = crate::paths::field(solver, src);
    let mut cands: Vec<(usize, Vec<DVec3>)> = Vec::new();
    for (j, g) in features.iter().enumerate() {
        if j == i || g.vertex == src || !dist[g.vertex.to_usize()].is_finite() {
            continue;
        }
        if let Some(p) = crate::paths::path_from(mesh, topo, &dist, g.vertex) {
            cands.push((j, p));
        }
    }
    let target_dist: Vec<f64> = cands
        .iter()
        .map(|(j, _)| dist[features[*j].vertex.to_usize()])
        .collect();
    let far = far_targets(&target_dist, params.targets.min_fraction);
    let mut far = far.into_iter();
    cands.retain(|_| far.next().unwrap_or(false));
    let paths: Vec<&[DVec3]> = cands.iter().map(|(_, p)| p.as_slice()).collect();
    let candidates: Vec<(usize, f64)> = cands
        .iter()
        .map(|(j, p)| {
            (
                *j,
                plane_march::straightness(&plane_march::resample(p, step)),
            )
        })
        .collect();
    let (target, target_feature, path) = match select_path(&paths, step) {
        Some(best) => {
            let (j, path) = &cands[best];
            (features[*j].vertex, Some(*j), path.clone())
        }
        None => {
            let lone = (params.targets.lone_target && cands.is_empty())
                .then(|| farthest_vertex(&dist, src))
                .flatten()
                .and_then(|far| Some((far, crate::paths::path_from(mesh, topo, &dist, far)?)))
                .filter(|(_, p)| p.len() >= 2);
            let Some((far, p)) = lone else {
                return FeatureResult {
                    feature: i,
                    target: None,
                    target_vertex: None,
                    candidates,
                    extraction: None,
                    dropped: Some(Dropped::NoTarget),
                    label: None,
                    outer: Vec::new(),
                };
            };
            (far, None, p)
        }
    };
    let mut find = |m: &TriMesh, t: &Topology, from: VertexId, to: VertexId| {
        crate::paths::path_between(m, t, from, to)
    };
    let ex = extract_part_in_field(
        mesh,
        topo,
        src,
        target,
        &path,
        Some(&dist),
        &mut find,
        &params.ring,
    );
    let dropped = ex.part.is_none().then_some(Dropped::NoPart(ex.outcome));
    let mut outer = Vec::new();
    if ex.outcome == Outcome::Separated
        && ex.marches.len() == 1
        && let Some(inner) = ex.part.as_ref()
    {
        let cuts = plane_march::outer_parts(
            mesh,
            topo,
            &ex.marches[0].march,
            src,
            target,
            inner.area,
            &params.ring.march.boundary,
            &params.outer,
        );
        outer = cuts
            .into_iter()
            .map(|c| OuterPart {
                boundary: c.boundary,
                part: c.part,
                section_area: c.section_area,
                section_compactness: c.section_compactness,
                dropped: None,
                label: None,
            })
            .collect();
    }
    FeatureResult {
        feature: i,
        target: target_feature,
        target_vertex: Some(target),
        candidates,
        extraction: Some(ex),
        dropped,
        label: None,
        outer,
    }
}

/// Step 4 of the module docs: the parts of `results` merged into one label per face by
/// [`part_labels::assign_labels`]; records each part's label or why it has none in
/// `results`. Returns the labels and their count.
pub fn assign_labels(
    mesh: &TriMesh,
    topo: &Topology,
    results: &mut [FeatureResult],
    params: &Params,
) -> (Vec<u32>, u32) {
    let proposals: Vec<Proposal<'_>> = results.iter().map(proposal).collect();
    // Axis marches split the segments once the parts and bodies are labelled.
    let split = |labels: &mut Vec<u32>, next: u32| match &params.axis {
        Some(a) => plane_march::axis_split(mesh, labels, &(0..next).collect::<Vec<_>>(), next, a),
        None => next,
    };
    let labelling = part_labels::assign_labels_with(mesh, topo, &proposals, &params.labels, split);
    drop(proposals);
    let dropped = |r: Rejection| match r {
        Rejection::TooLarge => Dropped::TooLarge,
        Rejection::FlatSection => Dropped::FlatSection,
        _ => Dropped::Merged,
    };
    for (res, v) in results.iter_mut().zip(&labelling.verdicts) {
        res.label = v.own.label;
        if let Some(r) = v.own.rejected {
            res.dropped = Some(dropped(r));
        }
        for (o, w) in res.outer.iter_mut().zip(&v.outer) {
            o.label = w.label;
            o.dropped = w.rejected.map(dropped);
        }
    }
    (labelling.labels, labelling.num_labels)
}

/// A feature point's parts as `part-labels` takes them: its own part with the sections it was
/// cut along (one per march of a ring-like part), and its outer parts.
fn proposal(res: &FeatureResult) -> Proposal<'_> {
    let Some(ex) = res.extraction.as_ref() else {
        return Proposal::default();
    };
    let Some(part) = ex.part.as_ref() else {
        return Proposal::default();
    };
    let sections: Vec<&plane_march::CrossSection> = ex
        .marches
        .iter()
        .filter_map(|m| m.march.boundary_sample()?.section.as_ref())
        .collect();
    Proposal {
        own: Some(Candidate {
            faces: &part.faces,
            area: part.area,
            section_area: sections.iter().map(|s| s.area).fold(0.0, f64::max),
            section_compactness: sections
                .iter()
                .map(|s| s.compactness())
                .fold(f64::INFINITY, f64::min),
        }),
        outer: res
            .outer
            .iter()
            .map(|o| Candidate {
                faces: &o.part.faces,
                area: o.part.area,
                section_area: o.section_area,
                section_compactness: o.section_compactness,
            })
            .collect(),
    }
}
