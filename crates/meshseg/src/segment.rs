//! The whole marching-plane segmentation, as a short sequence of stage calls:
//!
//! 1. [`topology`]: the mesh's connectivity (non-manifold edges accepted). A mesh with
//!    duplicate faces or non-manifold edges is segmented on its manifold sheets instead, the
//!    duplicates dropped (`crate::wild`, [`mesh_core::sheets`]).
//! 2. Feature points (§3.1): [`mds_features::feature_points`] (on a proxy for a large mesh,
//!    [`crate::proxy`]). On the full mesh this stage is mostly serial, so the marches'
//!    fast-marching solver is built beside it.
//! 3. Per feature point, in parallel ([`march_feature`]): a geodesic distance field from it
//!    ([`geodesic::FmmSolver`]) and paths to the other feature points of its component; the
//!    target among them by §3.2 ([`plane_march::choose_target`]); the march, the boundary
//!    and the cut, repeated for ring-like parts (§3.3–3.6,
//!    [`ring_parts::extract_part_in_field`]); and the outer parts further along the same
//!    march ([`plane_march::outer_parts`]). Before them, with [`Params::handles`], the
//!    handles found from the topology ([`ring_parts::handles::find_handles`]), each cut at
//!    both ends by the §3.6 loop without a feature point (independent of the marches; first,
//!    so that the search's scratch is freed before the marches' results are held). **New
//!    kinds of parts are found here.**
//! 4. Labels ([`assign_labels`], [`part_labels::assign_labels`]): the parts are merged into
//!    one label per face by the label rules, with the pieces closed loops of concave creases
//!    cut off ([`part_labels::creases`], [`part_labels::LabelOptions::creases`]) laid beside
//!    the handles, then refined onto creases; last, duplicate faces
//!    take their twin's label and crumbs join a neighbour ([`mesh_core::labels::tidy`]).
//!    **Parts become labels here.**
//!
//! [`segment`] runs everything; [`segment_with_features`] starts from given feature points
//! (so that the expensive feature stage can be kept while the marching parameters change),
//! and [`march_feature`] and [`assign_labels`] are the two steps after it, each with a result
//! a caller can keep ([`FeatureResult`], [`Segmentation`]). Feature points are processed
//! independently; the result does not depend on the thread count. The parameters are
//! [`Params`], one options struct per stage. The result types and how they are handed to the
//! label rules are in `results.rs`, the steps of one feature point in `march.rs`.

use mesh_core::{Topology, TopologyOptions, TriMesh, VertexId};
use part_labels::{Candidate, Proposal, Rejection};
pub use plane_march::TargetChoice;
use rayon::prelude::*;

pub use crate::march::{march_feature, march_feature_with};
use crate::params::Params;
pub use crate::results::{
    CreaseResult, Dropped, Feature, FeatureResult, HandleResult, OuterPart, Segmentation,
};
use crate::results::{own_candidate, proposal};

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
    if let Some(sheets) = mesh_core::sheets::split_with_topology(mesh, &topo) {
        return crate::wild::segment_sheets(mesh, &topo, &sheets, None, params);
    }
    // The feature stage on the full mesh is mostly serial (farthest-point sampling): the
    // fast-marching solver of the marches is built beside it. Not beside a proxy's (a large
    // mesh), where the two at once would raise the peak memory by a quarter.
    let proxied = crate::proxy::applicable(mesh, params).is_some();
    let (global, solver) = if proxied {
        let global = global_stages(mesh, &topo, params)?;
        (global, geodesic::FmmSolver::new(mesh, &topo))
    } else {
        let (global, solver) = rayon::join(
            || global_stages(mesh, &topo, params),
            || geodesic::FmmSolver::new(mesh, &topo),
        );
        (global?, solver)
    };
    marches_and_labels(mesh, &topo, &global, solver, params)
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
    if let Some(proxy) = crate::proxy::applicable(mesh, params)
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
    if let Some(sheets) = mesh_core::sheets::split_with_topology(mesh, topo) {
        return crate::wild::segment_sheets(mesh, topo, &sheets, Some(features), params);
    }
    let solver = geodesic::FmmSolver::new(mesh, topo);
    marches_and_labels(mesh, topo, global, solver, params)
}

/// [`segment_with_global`]'s steps after its checks, on a mesh of manifold sheets, with the
/// fast-marching solver of `mesh` (dropped once the marches are done).
fn marches_and_labels(
    mesh: &TriMesh,
    topo: &Topology,
    global: &GlobalStages,
    solver: geodesic::FmmSolver<'_>,
    params: &Params,
) -> Result<Segmentation, SegmentError> {
    let features = global.features.as_slice();
    // The handles before the marches: the two are independent, and the handle search's
    // scratch then comes and goes before the marches' results are held (the lower peak).
    let mut handles = find_handles(mesh, topo, &solver, params);
    let mut results: Vec<FeatureResult> = (0..features.len())
        .into_par_iter()
        .map(|i| march_feature_with(mesh, topo, &solver, global, i, params))
        .collect();
    drop(solver);
    let (labels, num_labels, creases) =
        assign_labels(mesh, topo, &mut results, &mut handles, params);
    let mut seg = Segmentation {
        labels,
        num_labels,
        area: mesh.total_area(),
        features: features.to_vec(),
        results,
        handles,
        creases,
        proxy_faces: global.proxy_faces,
    };
    // Duplicates take their twin's label, crumbs merge ([`crate::wild`]).
    crate::wild::tidy_labels(mesh, topo, &mut seg, params);
    Ok(seg)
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

/// Step 4 of the module docs: the parts of `results` and `handles` merged into one label per
/// face by [`part_labels::assign_labels_with`]; records each part's label or why it has none
/// in `results` and `handles`. Returns the labels, their count, and the crease-loop parts
/// ([`part_labels::LabelOptions::creases`]) with their labels.
pub fn assign_labels(
    mesh: &TriMesh,
    topo: &Topology,
    results: &mut [FeatureResult],
    handles: &mut [HandleResult],
    params: &Params,
) -> (Vec<u32>, u32, Vec<CreaseResult>) {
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
    let creases = labelling
        .creases
        .into_iter()
        .map(|(part, v)| CreaseResult {
            part,
            label: v.label,
            dropped: v.rejected.map(dropped),
        })
        .collect();
    (labelling.labels, labelling.num_labels, creases)
}
