//! One feature point's march (step 3 of [`crate::segment`](mod@crate::segment)'s module docs): its
//! distance field, its marching target (§3.2, [`meshseg_plane_march::choose_target`]), the marches and
//! cuts of the §3.6 loop ([`meshseg_ring_parts::extract_part_in_field`]) and the outer parts further
//! along the march ([`meshseg_plane_march::outer_parts`]); the result keeps only what the labels and
//! the reports need.

use meshseg_mesh_core::{Topology, TriMesh, VertexId};
use meshseg_plane_march::TargetChoice;
use meshseg_ring_parts::{Outcome, extract_part_in_field};

use crate::params::Params;
use crate::results::{
    Dropped, Feature, FeatureResult, GlobalStages, NeckPart, OuterPart, compact_part, drop_contours,
};
use crate::targets::choose_target;

/// Step 3 of the module docs for feature point `i` of `features`: its target, its marches
/// and cuts, its outer parts. The result has no label yet ([`crate::assign_labels`]).
pub fn march_feature(
    mesh: &TriMesh,
    topo: &Topology,
    solver: &meshseg_geodesic::FmmSolver<'_>,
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
    solver: &meshseg_geodesic::FmmSolver<'_>,
    global: &GlobalStages,
    i: usize,
    params: &Params,
) -> FeatureResult {
    let chosen = global.targets.as_ref().and_then(|t| t.get(i));
    march_feature_from(mesh, topo, solver, &global.features, i, chosen, params)
}

fn march_feature_from(
    mesh: &TriMesh,
    topo: &Topology,
    solver: &meshseg_geodesic::FmmSolver<'_>,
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
            necks: Vec::new(),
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
    let mut necks = Vec::new();
    if ex.outcome == Outcome::Separated
        && ex.marches.len() == 1
        && let Some(inner) = ex.part.as_ref()
    {
        let cuts = meshseg_plane_march::outer_parts(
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
        let after = outer
            .last()
            .map_or(ex.marches[0].march.boundary, |o| Some(o.boundary));
        if let Some(after) = after {
            necks = meshseg_plane_march::neck_cuts(
                mesh,
                topo,
                &ex.marches[0].march,
                src,
                target,
                after,
                params.labels.max_part_fraction * component_area(mesh, topo, src),
                &params.necks,
            )
            .into_iter()
            .map(|mut n| NeckPart {
                boundary: n.cut.boundary,
                part: {
                    compact_part(&mut n.cut.part);
                    n.cut.part
                },
                ratio: n.ratio,
            })
            .collect();
        }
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
        necks,
    }
}

/// The area of the connected component holding vertex `v`.
fn component_area(mesh: &TriMesh, topo: &Topology, v: VertexId) -> f64 {
    let comp = topo.face_components();
    let Some(&c) = topo.vertex_faces(v).first().map(|&f| &comp[f as usize]) else {
        return 0.0;
    };
    (0..mesh.num_faces())
        .filter(|&f| comp[f] == c)
        .map(|f| mesh.face_area(meshseg_mesh_core::FaceId(f as u32)))
        .sum()
}
