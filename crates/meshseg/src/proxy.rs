//! The global stages on a proxy: on a mesh of more than [`ProxyOptions::max_faces`] faces,
//! the feature points (§3.1: landmark fields, MDS embedding, candidates, filter) and the
//! choice of each feature point's marching target (§3.2: the straightest of the geodesic
//! paths to the other feature points, or the farthest vertex for a lone one) are computed on
//! a simplification of the mesh of about [`ProxyOptions::target_faces`] faces; the march,
//! the cut, the ring-like loop, the labels and the refinement then run on the full mesh
//! ([`crate::segment()`]).
//!
//! ## Why
//! The feature points and the targets describe the shape, not its triangles: which tips
//! there are and which part leads to which. Computed on the full mesh they cost 64 geodesic
//! fields of its size (most of the time and memory of a large mesh) and they follow the
//! tessellation: the edge-path metric of the landmark fields and the prominence test see a
//! finely subdivided mesh differently from the same surface coarsely meshed. On a proxy of
//! bounded size their cost is bounded, and meshes of the same shape at different
//! resolutions get proxies of the same size, whose feature points agree.
//!
//! ## The proxy
//! A simplification by edge collapse with meshoptimizer's simplifier (`meshopt::simplify`,
//! the Rust binding of Arseny Kapoulkine's meshoptimizer, quadric error metric): it keeps
//! the topology (no holes closed or opened, no components merged, so geodesic distances on
//! the proxy follow the same surface), it collapses onto existing vertices, so every proxy
//! vertex *is* a vertex of the full mesh and results map back exactly (no nearest-vertex
//! search, no position moved), it is deterministic, and it simplifies a million faces in
//! well under a second. Vertex clustering (the other usual choice) merges vertices closer
//! than the grid's cell, which joins nearby sheets and thin parts (fingers, a handle close
//! to its cup) and changes the geodesics the feature stage relies on. The collapses are
//! limited to a relative error of [`SIMPLIFY_ERROR`] of the mesh's extent first; when that
//! does not reach the bound the limit is lifted.
//!
//! ## Mapping back
//! A feature point is the full-mesh vertex the proxy vertex is (same position); its score is
//! the proxy's. A target is the full-mesh vertex of the target feature point (or of the lone
//! feature point's farthest proxy vertex). The path to it, the march along that path and
//! everything after are computed on the full mesh, in the full mesh's own distance field
//! from the feature point; the straightness `D` of each candidate path reported in
//! [`crate::segment::FeatureResult::candidates`] is the proxy's.
//!
//! ## The bound
//! [`ProxyOptions::DEFAULT`]: meshes of more than 100,000 faces use a proxy of 40,000. The
//! parameters of the feature stage were chosen on the Princeton benchmark's meshes (at most
//! 56,000 faces, most between 5,000 and 40,000), so no benchmark mesh uses the proxy and the
//! proxy sits within the sizes the parameters were chosen on.

use meshseg_mesh_core::{Submesh, Topology, TriMesh, VertexId, VertexOrder};
use rayon::prelude::*;

use crate::input::{SegmentError, topology};
use crate::params::Params;
pub use crate::params::ProxyOptions;
use crate::results::{Feature, GlobalStages};
use crate::targets::choose_target;

/// The proxy options that apply to `mesh` under `params`: [`Params::proxy`] when the mesh has
/// more faces than its bound, else `None` (the one test of [`crate::segment()`] and
/// [`crate::global_stages`]).
pub fn applicable(mesh: &TriMesh, params: &Params) -> Option<ProxyOptions> {
    params.proxy.filter(|p| p.applies(mesh.num_faces()))
}

/// The first error limit of the simplifier, relative to the mesh's extent (module docs).
pub const SIMPLIFY_ERROR: f32 = 0.01;

/// A simplification of a mesh whose vertices are vertices of the original.
#[derive(Clone, Debug)]
pub struct Proxy {
    /// The simplified mesh (its vertices compacted, in the order of their original ids).
    pub mesh: TriMesh,
    /// For each proxy vertex, the original vertex it is.
    pub to_full: Vec<VertexId>,
}

/// Simplifies `mesh` to about `target_faces` faces by edge collapse (module docs). A mesh of
/// at most `target_faces` faces comes back as it is (with the identity map).
pub fn simplify(mesh: &TriMesh, target_faces: usize) -> Proxy {
    if mesh.num_faces() <= target_faces {
        return Proxy {
            mesh: mesh.clone(),
            to_full: (0..mesh.num_vertices()).map(VertexId::new).collect(),
        };
    }
    // f32 positions relative to the bounding box's centre, for the precision of the quadrics.
    let centre = mesh.bounding_box().center();
    let positions: Vec<[f32; 3]> = mesh
        .positions()
        .iter()
        .map(|&p| (p - centre).as_vec3().to_array())
        .collect();
    let indices = mesh.faces().as_flattened();
    let run = |error: f32| {
        meshopt::simplify_decoder(
            indices,
            &positions,
            target_faces * 3,
            error,
            meshopt::SimplifyOptions::None,
            None,
        )
    };
    let mut out = run(SIMPLIFY_ERROR);
    if out.len() / 3 > target_faces + target_faces / 2 {
        tracing::debug!(
            faces = out.len() / 3,
            "proxy: the error limit stopped the simplifier early; lifting it"
        );
        out = run(f32::MAX);
    }
    drop(positions);
    // Compact the vertices in the order of their original ids.
    let Submesh { mesh, to_full } = mesh
        .submesh(
            out.chunks_exact(3).map(|t| [t[0], t[1], t[2]]),
            VertexOrder::Ascending,
        )
        .expect("the simplifier's triangles are over the mesh's vertices");
    Proxy { mesh, to_full }
}

/// The global stages of [`crate::segment()`] on a proxy of `mesh` (module docs): the feature
/// points and each one's marching target, as vertices of `mesh`. `None` when the simplifier
/// left no face (the caller then uses the full mesh).
///
/// # Errors
/// As the feature stage ([`SegmentError::Features`], [`SegmentError::Mesh`]).
pub fn global_stages(
    mesh: &TriMesh,
    params: &Params,
    options: &ProxyOptions,
) -> Result<Option<GlobalStages>, SegmentError> {
    let proxy = simplify(mesh, options.target_faces);
    let pm = &proxy.mesh;
    if pm.num_faces() == 0 {
        tracing::warn!("the proxy has no face left; the global stages use the full mesh");
        return Ok(None);
    }
    let ptopo: Topology = topology(pm)?;
    tracing::debug!(
        faces = mesh.num_faces(),
        proxy_faces = pm.num_faces(),
        "global stages on a proxy"
    );
    let found = meshseg_mds_features::feature_points(pm, &ptopo, &params.features)?;
    let pfeatures: Vec<Feature> = found
        .points
        .iter()
        .map(|p| Feature {
            vertex: p.vertex,
            position: p.position,
            score: p.score,
        })
        .collect();
    drop(found);
    let solver = meshseg_geodesic::FmmSolver::new(pm, &ptopo);
    let targets: Vec<_> = (0..pfeatures.len())
        .into_par_iter()
        .map(|i| {
            let dist = crate::paths::field(&solver, pfeatures[i].vertex);
            let (mut choice, _) = choose_target(pm, &ptopo, &dist, &pfeatures, i, params);
            choice.target_vertex = choice.target_vertex.map(|v| proxy.to_full[v.to_usize()]);
            choice
        })
        .collect();
    let features = pfeatures
        .iter()
        .map(|f| {
            let v = proxy.to_full[f.vertex.to_usize()];
            Feature {
                vertex: v,
                position: mesh.position(v),
                score: f.score,
            }
        })
        .collect();
    Ok(Some(GlobalStages {
        features,
        targets: Some(targets),
        proxy_faces: Some(pm.num_faces()),
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A UV sphere of `n` rings and `2n` segments.
    fn sphere(n: usize) -> TriMesh {
        let mut pos = vec![meshseg_mesh_core::DVec3::Z, -meshseg_mesh_core::DVec3::Z];
        let seg = 2 * n;
        for i in 1..n {
            let th = std::f64::consts::PI * i as f64 / n as f64;
            for j in 0..seg {
                let ph = std::f64::consts::TAU * j as f64 / seg as f64;
                pos.push(meshseg_mesh_core::DVec3::new(
                    th.sin() * ph.cos(),
                    th.sin() * ph.sin(),
                    th.cos(),
                ));
            }
        }
        let ring = |i: usize, j: usize| (2 + (i - 1) * seg + j % seg) as u32;
        let mut faces = Vec::new();
        for j in 0..seg {
            faces.push([0, ring(1, j), ring(1, j + 1)]);
            faces.push([1, ring(n - 1, j + 1), ring(n - 1, j)]);
        }
        for i in 1..n - 1 {
            for j in 0..seg {
                faces.push([ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)]);
                faces.push([ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)]);
            }
        }
        TriMesh::new(pos, faces).unwrap()
    }

    #[test]
    fn the_proxy_is_smaller_closed_and_made_of_the_meshs_vertices() {
        let m = sphere(60);
        assert!(m.num_faces() > 14_000);
        let p = simplify(&m, 2_000);
        let nf = p.mesh.num_faces();
        assert!((1_500..=2_500).contains(&nf), "{nf} faces");
        assert_eq!(p.to_full.len(), p.mesh.num_vertices());
        for (k, &v) in p.to_full.iter().enumerate() {
            assert_eq!(p.mesh.position(VertexId::new(k)), m.position(v));
        }
        // Ascending ids, so the map is deterministic and injective.
        assert!(p.to_full.windows(2).all(|w| w[0] < w[1]));
        // Still a closed sphere: no boundary, one component, Euler characteristic 2.
        let t = Topology::new(&p.mesh).unwrap();
        assert!(t.boundary_loops().is_empty());
        assert_eq!(t.num_components(), 1);
        assert_eq!(p.mesh.num_vertices() + nf - t.num_edges(), 2);
        // The surface barely moves.
        assert!((p.mesh.total_area() / m.total_area() - 1.0).abs() < 0.02);
        // Small meshes are not touched.
        let same = simplify(&m, m.num_faces());
        assert_eq!(same.mesh, m);
    }

    #[test]
    fn only_meshes_above_the_bound_use_the_proxy() {
        let o = ProxyOptions::DEFAULT;
        assert!(!o.applies(o.max_faces));
        assert!(o.applies(o.max_faces + 1));
        assert!(o.target_faces < o.max_faces);
    }
}
