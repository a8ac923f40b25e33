//! The whole marching-plane segmentation, as a short sequence of stage calls, in one place
//! ([`segment`]; [`segment_with_features`] and [`segment_with_global`] enter the same steps
//! with given feature points):
//!
//! 1. **Sheets.** [`input::topology`](crate::input::topology): the mesh's connectivity
//!    (non-manifold edges accepted). A mesh with duplicate faces or non-manifold edges is
//!    segmented as its manifold sheets ([`meshseg_mesh_core::sheets::split_with_topology`]): the
//!    duplicates dropped, the faces cut apart at every non-manifold edge into sheets that the
//!    stages see as separate components (two mugs sharing an edge are two mugs). Steps 2-4
//!    run on the split mesh; its vertices keep their ids, its faces their order. A mesh whose
//!    extent overflows, or with a piece more than
//!    [`MAX_STEPS_PER_PIECE`] marching steps across (a
//!    mesh without area, needles), is refused here.
//! 2. **Global stages** ([`global_stages`], module `global`): the feature points (§3.1,
//!    [`meshseg_mds_features::feature_points`]; on a proxy for a large mesh, [`crate::proxy`]). On
//!    the full mesh this stage is mostly serial, so the marches' fast-marching solver is built
//!    beside it.
//! 3. **Parts.** With [`Params::handles`], the handles found from the topology (module
//!    `handles`, [`meshseg_ring_parts::handles::find_handles`]), each cut at both ends by the §3.6 loop
//!    without a feature point (first, so that the search's scratch is freed before the
//!    marches' results are held); with [`Params::creases`], the pieces closed loops of concave
//!    creases cut off ([`find_creases`], [`meshseg_part_labels::crease_parts`]). Then per feature point, in parallel ([`march_feature`],
//!    module `march`): a geodesic distance field from it ([`meshseg_geodesic::FmmSolver`]) and paths
//!    to the other feature points of its component; the target among them by §3.2
//!    ([`meshseg_plane_march::choose_target`]); the march, the boundary and the cut, repeated for
//!    ring-like parts (§3.3–3.6, [`meshseg_ring_parts::extract_part_in_field`]); and the outer parts
//!    further along the same march ([`meshseg_plane_march::outer_parts`]). **New kinds of parts are
//!    found here.**
//! 4. **Labels** ([`assign_labels`], module `labels`): the parts laid down as one label per
//!    face by the label rules ([`meshseg_part_labels::lay_parts`]; the crease parts beside the
//!    handles), the segments split along their own axes ([`Params::axis`],
//!    [`meshseg_plane_march::axis_split`]), then fragments merged and boundaries refined onto creases
//!    ([`meshseg_part_labels::Laying::finish`]).
//! 5. **On the given mesh's faces**: the labels come back to the given mesh (a duplicate
//!    taking its twin's label), are tidied once (crumbs merge, [`meshseg_mesh_core::labels::tidy`]),
//!    and the part tree is built from them ([`Segmentation::tree`]). **Labels are made here
//!    and nowhere else**; every other labelling is cut from the tree
//!    ([`Segmentation::labels_with_parts`]).
//!
//! Each step's wall time is kept in [`Segmentation::times`] ([`crate::timing`]); no step
//! reads it, and it is no part of the result's identity.
//!
//! Feature points are processed independently; the result does not depend on the thread
//! count. The parameters are [`Params`], one options struct per stage.
//!
//! For a split mesh, [`Segmentation::labels`], the tree and the feature points' vertices are
//! the given mesh's; the per-feature results ([`Segmentation::results`]: faces, edges and
//! vertices of the marches and parts), like the handles' and the crease parts', are those of
//! the split mesh (`meshseg_mesh_core::sheets::split(mesh)`'s [`meshseg_mesh_core::sheets::Sheets::mesh`]).

use std::time::Instant;

use meshseg_mesh_core::sheets::Sheets;
use meshseg_mesh_core::{Topology, TriMesh, VertexId};
use rayon::prelude::*;

pub use crate::global::global_stages;
pub use crate::handles::{find_creases, find_handles};
pub use crate::input::{MAX_STEPS_PER_PIECE, SegmentError, topology};
pub use crate::labels::{Assigned, assign_labels};
pub use crate::march::{march_feature, march_feature_with};
use crate::params::Params;
pub use crate::results::{
    CreaseResult, Dropped, Feature, FeatureResult, GlobalStages, HandleResult, OuterPart,
    Segmentation, TargetChoice,
};
pub use crate::timing::StageTimes;
use crate::timing::timed;

/// Segments a mesh: feature points by `mds-features`, then the marches, the labels and the
/// part tree (module docs).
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
/// // The coarsest labelling of the part tree: the mug in one piece.
/// assert!(seg.labels_with_parts(1).iter().all(|&l| l == 0));
/// # Ok(())
/// # }
/// ```
///
/// # Errors
/// [`SegmentError::EmptyMesh`] for a mesh without faces, [`SegmentError::Mesh`] when the
/// topology cannot be built, [`SegmentError::ExtentOverflow`] and [`SegmentError::Degenerate`]
/// for a mesh too large to measure or too thin to march ([`MAX_STEPS_PER_PIECE`]),
/// [`SegmentError::Features`] when the feature stage fails.
pub fn segment(mesh: &TriMesh, params: &Params) -> Result<Segmentation, SegmentError> {
    let (topo, seconds) = timed(|| topology(mesh));
    let mut seg = pipeline(mesh, &topo?, None, params)?;
    seg.times.topology = seconds;
    seg.times.total += seconds;
    Ok(seg)
}

/// [`segment`] on a mesh whose topology ([`topology`]) is already built, so that a caller
/// segmenting the same mesh again (with other parameters) builds it once.
///
/// # Errors
/// As [`segment`].
pub fn segment_with_topology(
    mesh: &TriMesh,
    topo: &Topology,
    params: &Params,
) -> Result<Segmentation, SegmentError> {
    crate::input::check(mesh, &[])?;
    pipeline(mesh, topo, None, params)
}

/// Segments a mesh from given feature points (so that the expensive feature stage can be kept
/// while the marching parameters change): the steps of [`segment`] after the feature stage.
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

/// Segments a mesh from the results of its global stages ([`global_stages`]): the steps of
/// [`segment`] after them.
///
/// # Errors
/// As [`segment_with_features`].
pub fn segment_with_global(
    mesh: &TriMesh,
    topo: &Topology,
    global: &GlobalStages,
    params: &Params,
) -> Result<Segmentation, SegmentError> {
    crate::input::check(mesh, &global.features)?;
    pipeline(mesh, topo, Some(global), params)
}

/// The steps of the module docs on `mesh` (with its topology `topo`), from `given` global
/// stages or computing them.
fn pipeline(
    mesh: &TriMesh,
    topo: &Topology,
    given: Option<&GlobalStages>,
    params: &Params,
) -> Result<Segmentation, SegmentError> {
    let start = Instant::now();
    // The wall seconds of each stage (`crate::timing`): never read by the stages.
    let mut times = StageTimes::default();
    // 1. Sheets.
    let t = Instant::now();
    let sheets = meshseg_mesh_core::sheets::split_with_topology(mesh, topo);
    let split_topo = match &sheets {
        Some(s) => Some(topology(&s.mesh)?),
        None => None,
    };
    let (work, work_topo) = match (&sheets, &split_topo) {
        (Some(s), Some(t)) => (&s.mesh, t),
        _ => (mesh, topo),
    };
    crate::input::check_extent(work, work_topo, params)?;
    times.sheets = t.elapsed().as_secs_f64();
    // 2. Global stages.
    let t = Instant::now();
    let solver_of = |times: &mut f64| {
        let (s, seconds) = timed(|| meshseg_geodesic::FmmSolver::new(work, work_topo));
        *times = seconds;
        s
    };
    let (global, solver) = match given {
        // Targets chosen on a proxy of the given mesh are chosen again on the sheets.
        Some(g) if sheets.is_some() => (
            GlobalStages {
                features: g.features.clone(),
                targets: None,
                proxy_faces: None,
            },
            solver_of(&mut times.solver),
        ),
        Some(g) => (g.clone(), solver_of(&mut times.solver)),
        // Not beside a proxy's (a large mesh), where the two at once would raise the peak
        // memory by a quarter.
        None if crate::proxy::applicable(work, params).is_some() => {
            let (global, seconds) = timed(|| global_stages(work, work_topo, params));
            times.features = seconds;
            (global?, solver_of(&mut times.solver))
        }
        None => {
            let mut solver_seconds = 0.0;
            let ((global, seconds), solver) = rayon::join(
                || timed(|| global_stages(work, work_topo, params)),
                || solver_of(&mut solver_seconds),
            );
            (times.features, times.solver) = (seconds, solver_seconds);
            (global?, solver)
        }
    };
    times.global = t.elapsed().as_secs_f64();
    // 3. Parts: the handles and the crease loops, then the marches.
    let (mut handles, seconds) = timed(|| find_handles(work, work_topo, &solver, params));
    times.handles = seconds;
    let (mut creases, seconds) = timed(|| find_creases(work, work_topo, params));
    times.creases = seconds;
    let t = Instant::now();
    let (mut results, summed): (Vec<FeatureResult>, Vec<f64>) = (0..global.features.len())
        .into_par_iter()
        .map(|i| timed(|| march_feature_with(work, work_topo, &solver, &global, i, params)))
        .unzip();
    times.marches = t.elapsed().as_secs_f64();
    times.marches_summed = summed.iter().sum();
    drop(solver);
    // 4. Labels.
    let (
        Assigned {
            labels,
            num_labels,
            mut laid,
        },
        seconds,
    ) = timed(|| {
        assign_labels(
            work,
            work_topo,
            &mut results,
            &mut handles,
            &mut creases,
            params,
        )
    });
    times.labels = seconds;
    // 5. On the given mesh's faces: tidied once, the tree built.
    let t = Instant::now();
    let (labels, features) = match &sheets {
        Some(s) => {
            laid.labels = s.to_original(&laid.labels);
            (s.to_original(&labels), original_features(s, &global))
        }
        None => (labels, global.features.clone()),
    };
    let mut seg = Segmentation {
        labels,
        num_labels,
        // The area the marches' step was set from.
        area: work.total_area(),
        features,
        results,
        handles,
        creases,
        proxy_faces: global.proxy_faces,
        tree: meshseg_part_labels::PartTree::default(),
        times: StageTimes::default(),
    };
    crate::labels::tidy_labels(mesh, topo, &mut seg, params);
    times.tidy = t.elapsed().as_secs_f64();
    let t = Instant::now();
    seg.tree = crate::labels::build_tree(
        mesh,
        topo,
        &seg,
        &laid,
        sheets.as_ref().map(|s| s.face_origin.as_slice()),
        params.labels.min_own_fraction,
    );
    times.tree = t.elapsed().as_secs_f64();
    times.total = start.elapsed().as_secs_f64();
    seg.times = times;
    Ok(seg)
}

/// The feature points of `global` (on the sheets' split mesh) as vertices of the given mesh.
fn original_features(sheets: &Sheets, global: &GlobalStages) -> Vec<Feature> {
    global
        .features
        .iter()
        .map(|f| Feature {
            vertex: VertexId::new(sheets.vertex_origin[f.vertex.to_usize()] as usize),
            ..*f
        })
        .collect()
}
