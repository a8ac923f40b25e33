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
//!    march ([`plane_march::outer_parts`]). Beside them, with [`Params::handles`], the
//!    handles found from the topology ([`ring_parts::handles::find_handles`]), each cut at
//!    both ends by the §3.6 loop without a feature point. **New kinds of parts are found
//!    here.**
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
    /// The marches and the cut (absent when the component has no other feature point). Of
    /// the marches' cross-sections only the boundaries keep their contours (points, edges,
    /// faces); the others keep their area and whether they closed. The part keeps its faces
    /// and area; its per-face mask is emptied once it is cut.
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
    /// Everything on the feature point's side of the second boundary (its faces and area;
    /// its mask is emptied once it is cut, as for [`FeatureResult::extraction`]'s part).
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
    /// The face count of the proxy the feature points and their targets were found on
    /// ([`crate::proxy`]), when one was used.
    pub proxy_faces: Option<usize>,
    /// The handles found from the topology ([`Params::handles`]), by component, then by
    /// loop length.
    pub handles: Vec<HandleResult>,
}

/// A handle found from the topology ([`ring_parts::handles::find_handles`]), cut at both ends
/// without a feature point.
#[derive(Clone, Debug, PartialEq)]
pub struct HandleResult {
    /// The loop around it and its extraction.
    pub handle: ring_parts::handles::Handle,
    /// Why it is not in the labelling, if it is not.
    pub dropped: Option<Dropped>,
    /// Its label, if it has one.
    pub label: Option<u32>,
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
    let global = global_stages(mesh, &topo, params)?;
    segment_with_global(mesh, &topo, &global, params)
}

/// The results of the resolution-independent stages: the feature points (§3.1) and, when
/// they were computed on a proxy ([`crate::proxy`]), each one's marching target (§3.2).
#[derive(Clone, Debug, PartialEq)]
pub struct GlobalStages {
    /// The feature points, as vertices of the full mesh.
    pub features: Vec<Feature>,
    /// The target of each feature point (parallel to [`Self::features`]) when it was chosen
    /// on a proxy; `None` when [`march_feature`] chooses it on the full mesh. A feature point
    /// without an entry here has its target chosen on the full mesh.
    pub targets: Option<Vec<TargetChoice>>,
    /// The proxy's face count, when there was one.
    pub proxy_faces: Option<usize>,
}

/// The global stages of [`segment`]: on a mesh above [`Params::proxy`]'s bound, on a proxy
/// ([`crate::proxy::global_stages`]); otherwise the feature points of the full mesh (and
/// the targets are chosen by [`march_feature`]). The feature stage's intermediate results
/// (its landmark fields) are dropped here.
///
/// # Errors
/// As [`segment`].
pub fn global_stages(
    mesh: &TriMesh,
    topo: &Topology,
    params: &Params,
) -> Result<GlobalStages, SegmentError> {
    if let Some(proxy) = params.proxy.filter(|p| p.applies(mesh.num_faces()))
        && let Some(global) = crate::proxy::global_stages(mesh, params, &proxy)?
    {
        return Ok(global);
    }
    let found = mds_features::feature_points(mesh, topo, &params.features)?;
    let features: Vec<Feature> = found
        .points
        .iter()
        .map(|p| Feature {
            vertex: p.vertex,
            position: p.position,
            score: p.score,
        })
        .collect();
    Ok(GlobalStages {
        features,
        targets: None,
        proxy_faces: None,
    })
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
    let global = GlobalStages {
        features: features.to_vec(),
        targets: None,
        proxy_faces: None,
    };
    segment_with_global(mesh, topo, &global, params)
}

/// Segments a mesh from the results of its global stages ([`global_stages`]):
/// [`march_feature_with`] for each feature point, then [`assign_labels`].
///
/// # Errors
/// As [`segment_with_features`].
pub fn segment_with_global(
    mesh: &TriMesh,
    topo: &Topology,
    global: &GlobalStages,
    params: &Params,
) -> Result<Segmentation, SegmentError> {
    let features = global.features.as_slice();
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
        .map(|i| march_feature_with(mesh, topo, &solver, global, i, params))
        .collect();
    let mut handles = find_handles(mesh, topo, &solver, params);
    drop(solver);
    let (mut labels, num_labels) = assign_labels(mesh, topo, &mut results, &mut handles, params);
    // Duplicates take their twin's label, crumbs merge ([`crate::wild`]).
    let num_labels = crate::wild::tidy_labels(
        mesh,
        topo,
        &mut labels,
        num_labels,
        &mut results,
        &mut handles,
        params,
    );
    Ok(Segmentation {
        labels,
        num_labels,
        area: mesh.total_area(),
        features: features.to_vec(),
        results,
        handles,
        proxy_faces: global.proxy_faces,
    })
}

/// The handles of [`Params::handles`], none when it is off. Serial and in a fixed order;
/// `solver` is the pipeline's fast-marching solver on `mesh`.
pub fn find_handles(
    mesh: &TriMesh,
    topo: &Topology,
    solver: &geodesic::FmmSolver<'_>,
    params: &Params,
) -> Vec<HandleResult> {
    let Some(options) = &params.handles else {
        return Vec::new();
    };
    // On the whole mesh the pipeline's solver serves (its set-up is a tenth of a run); the
    // later marches of the §3.6 loop run on the mesh less the cut's faces.
    let mut find = |m: &TriMesh, t: &Topology, a: VertexId, b: VertexId| {
        if std::ptr::eq(m, mesh) {
            crate::paths::path_between_with(solver, m, t, a, b)
        } else {
            crate::paths::path_between(m, t, a, b)
        }
    };
    ring_parts::handles::find_handles(mesh, topo, &mut find, &params.ring, options)
        .into_iter()
        .filter(|h| h.extraction.part.is_some())
        .map(|handle| HandleResult {
            handle,
            dropped: None,
            label: None,
        })
        .collect()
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
    march_feature_from(mesh, topo, solver, features, i, None, params)
}

/// [`march_feature`] for feature point `i` of `global`, with its target as chosen there
/// ([`GlobalStages::targets`]) when it was chosen on a proxy.
pub fn march_feature_with(
    mesh: &TriMesh,
    topo: &Topology,
    solver: &geodesic::FmmSolver<'_>,
    global: &GlobalStages,
    i: usize,
    params: &Params,
) -> FeatureResult {
    let chosen = global.targets.as_ref().and_then(|t| t.get(i));
    march_feature_from(mesh, topo, solver, &global.features, i, chosen, params)
}

/// The marching target of a feature point (§3.2), chosen from its distance field.
#[derive(Clone, Debug, PartialEq)]
pub struct TargetChoice {
    /// The other feature point the marching path leads to, if there is one.
    pub target: Option<usize>,
    /// The vertex the path leads to: the target feature point's, or the farthest vertex for a
    /// lone feature point; `None` when there is no marching path.
    pub target_vertex: Option<VertexId>,
    /// Eq. (1) straightness `D` of the path to each other (far enough) feature point of the
    /// component, in feature order.
    pub candidates: Vec<(usize, f64)>,
}

/// §3.2 for feature point `i` of `features` on `mesh`, from its distance field `dist`: the
/// geodesic paths to the other feature points of its component, the far ones kept
/// ([`far_targets`]), the straightest ([`select_path`]), or the farthest vertex for a lone
/// feature point. Returns the choice and the path to the target (from the feature point).
pub(crate) fn choose_target(
    mesh: &TriMesh,
    topo: &Topology,
    dist: &[f64],
    features: &[Feature],
    i: usize,
    params: &Params,
) -> (TargetChoice, Option<Vec<DVec3>>) {
    let step = params.ring.march.step(mesh.total_area());
    let src = features[i].vertex;
    let mut cands: Vec<(usize, Vec<DVec3>)> = Vec::new();
    for (j, g) in features.iter().enumerate() {
        if j == i || g.vertex == src || !dist[g.vertex.to_usize()].is_finite() {
            continue;
        }
        if let Some(p) = crate::paths::path_from(mesh, topo, dist, g.vertex) {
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
    let (target, target_vertex, path) = match select_path(&paths, step) {
        Some(best) => {
            let (j, path) = &cands[best];
            (Some(*j), Some(features[*j].vertex), Some(path.clone()))
        }
        None => {
            let lone = (params.targets.lone_target && cands.is_empty())
                .then(|| farthest_vertex(dist, src))
                .flatten()
                .and_then(|far| Some((far, crate::paths::path_from(mesh, topo, dist, far)?)))
                .filter(|(_, p)| p.len() >= 2);
            match lone {
                Some((far, p)) => (None, Some(far), Some(p)),
                None => (None, None, None),
            }
        }
    };
    let choice = TargetChoice {
        target,
        target_vertex,
        candidates,
    };
    (choice, path)
}

fn march_feature_from(
    mesh: &TriMesh,
    topo: &Topology,
    solver: &geodesic::FmmSolver<'_>,
    features: &[Feature],
    i: usize,
    chosen: Option<&TargetChoice>,
    params: &Params,
) -> FeatureResult {
    let src = features[i].vertex;
    let dist = crate::paths::field(solver, src);
    let (choice, path) = match chosen {
        None => choose_target(mesh, topo, &dist, features, i, params),
        // Chosen on a proxy: the path to the same target on the full mesh.
        Some(c) => {
            let path = c
                .target_vertex
                .and_then(|t| crate::paths::path_from(mesh, topo, &dist, t))
                .filter(|p| p.len() >= 2);
            (c.clone(), path)
        }
    };
    let TargetChoice {
        target: target_feature,
        target_vertex,
        candidates,
    } = choice;
    let (Some(target), Some(path)) = (target_vertex, path) else {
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
    let mut find = |m: &TriMesh, t: &Topology, from: VertexId, to: VertexId| {
        crate::paths::path_between(m, t, from, to)
    };
    let mut ex = extract_part_in_field(
        mesh,
        topo,
        src,
        target,
        &path,
        Some(&dist),
        &mut find,
        &params.ring,
    );
    drop(dist);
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
            .map(|mut c| OuterPart {
                boundary: c.boundary,
                part: {
                    compact_part(&mut c.part);
                    c.part
                },
                section_area: c.section_area,
                section_compactness: c.section_compactness,
                dropped: None,
                label: None,
            })
            .collect();
    }
    drop_contours(&mut ex);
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

/// Frees the contours (points, edges, faces) of every section of `ex`'s marches but their
/// boundaries', keeping each section's area and closedness: the contours of the other
/// sections are only needed while marching, and on a large mesh they are most of a
/// feature point's result (a few thousand crossings for each of a hundred planes).
fn drop_contours(ex: &mut Extraction) {
    if let Some(p) = ex.part.as_mut() {
        compact_part(p);
    }
    for m in &mut ex.marches {
        let boundary = m.march.boundary;
        for (k, s) in m.march.samples.iter_mut().enumerate() {
            if let Some(c) = s.section.as_mut().filter(|_| Some(k) != boundary) {
                c.points = Vec::new();
                c.edges = Vec::new();
                c.faces = Vec::new();
            }
        }
    }
}

/// Frees what a part holds beyond its face list and area once it is cut: its per-face mask
/// (a byte per face of the mesh, for every part) and the face list's spare capacity.
fn compact_part(part: &mut plane_march::Part) {
    part.mask = Vec::new();
    part.faces.shrink_to_fit();
}

/// Step 4 of the module docs: the parts of `results` and `handles` merged into one label per
/// face by [`part_labels::assign_labels_with`]; records each part's label or why it has none
/// in `results` and `handles`. Returns the labels and their count.
pub fn assign_labels(
    mesh: &TriMesh,
    topo: &Topology,
    results: &mut [FeatureResult],
    handles: &mut [HandleResult],
    params: &Params,
) -> (Vec<u32>, u32) {
    let proposals: Vec<Proposal<'_>> = results.iter().map(proposal).collect();
    let extra: Vec<Candidate<'_>> = handles
        .iter()
        .filter_map(|h| own_candidate(&h.handle.extraction))
        .collect();
    // Axis marches split the segments once the parts and bodies are labelled.
    let split = |labels: &mut Vec<u32>, next: u32| match &params.axis {
        Some(a) => plane_march::axis_split(mesh, labels, &(0..next).collect::<Vec<_>>(), next, a),
        None => next,
    };
    let labelling =
        part_labels::assign_labels_with(mesh, topo, &proposals, &extra, &params.labels, split);
    drop((proposals, extra));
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
    // `extra` is aligned with `handles`: every handle kept by `find_handles` has a part.
    for (h, v) in handles.iter_mut().zip(&labelling.extra) {
        h.label = v.label;
        h.dropped = v.rejected.map(dropped);
    }
    (labelling.labels, labelling.num_labels)
}

/// A feature point's parts as `part-labels` takes them: its own part with the sections it was
/// cut along (one per march of a ring-like part), and its outer parts.
fn proposal(res: &FeatureResult) -> Proposal<'_> {
    let Some(own) = res.extraction.as_ref().and_then(own_candidate) else {
        return Proposal::default();
    };
    Proposal {
        own: Some(own),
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

/// An extraction's part with the sections it was cut along (one per march of a ring-like
/// part), if it cut one.
fn own_candidate(ex: &Extraction) -> Option<Candidate<'_>> {
    let part = ex.part.as_ref()?;
    let sections: Vec<&plane_march::CrossSection> = ex
        .marches
        .iter()
        .filter_map(|m| m.march.boundary_sample()?.section.as_ref())
        .collect();
    Some(Candidate {
        faces: &part.faces,
        area: part.area,
        section_area: sections.iter().map(|s| s.area).fold(0.0, f64::max),
        section_compactness: sections
            .iter()
            .map(|s| s.compactness())
            .fold(f64::INFINITY, f64::min),
    })
}
