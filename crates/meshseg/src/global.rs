//! The resolution-independent stages: the feature points (§3.1) and, on a proxy of a large
//! mesh ([`crate::proxy`]), each one's marching target (§3.2).

use meshseg_mesh_core::{Topology, TriMesh};

use crate::input::SegmentError;
use crate::params::Params;
use crate::results::{Feature, GlobalStages};

/// The global stages of [`crate::segment()`]: on a mesh above [`Params::proxy`]'s bound, on a
/// proxy ([`crate::proxy::global_stages`]); otherwise the feature points of the full mesh (and
/// the targets are chosen by [`crate::march_feature`]). The feature stage's intermediate
/// results (its landmark fields) are dropped here.
///
/// # Errors
/// As [`crate::segment()`].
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
    let found = meshseg_mds_features::feature_points(mesh, topo, &params.features)?;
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
