//! # plane-march
//!
//! The marching-plane stages of Hong & Kim's segmentation, sections 3.2–3.5 of
//! `marching-plane-segmentation.md`: choosing the marching path, building the marching planes,
//! tracing cross-sections, detecting the boundary of a salient part and cutting it off. The
//! feature points and the geodesic paths are inputs (from `mds-features` and `geodesic`); the
//! `meshseg` facade composes everything, and `ring-parts` repeats the cut for ring-like parts
//! (§3.6).
//!
//! ```
//! use mesh_core::{DVec3, FaceId, Topology, TriMesh};
//! use plane_march::{Plane, SectionTracer};
//!
//! // A unit square pyramid: the plane z = 0.5 meets it in a square of side 1.
//! let mesh = TriMesh::from_arrays(
//!     &[[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [1.0, 1.0, 0.0], [-1.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
//!     &[[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4], [0, 2, 1], [0, 3, 2]],
//! )?;
//! let topo = Topology::new(&mesh)?;
//! let plane = Plane::new(DVec3::new(0.0, 0.0, 0.5), DVec3::Z).unwrap();
//! let section = SectionTracer::new(&mesh, &topo).trace(&plane, FaceId(0)).unwrap();
//! assert!(section.closed);
//! assert!((section.area - 1.0).abs() < 1e-12);
//! # Ok::<(), mesh_core::MeshError>(())
//! ```
//!
//! ## Stages and the paper's equations
//! - [`path`]: eq. (1) straightness `D` ([`straightness`]), path sampling every
//!   `0.25 * sqrt(0.005 * area)` ([`resample`]), eq. (2) plane normals ([`marching_normals`],
//!   read as the normalised difference between the means of the next and previous `t = 3`
//!   points, one-sided at the ends).
//! - [`section`]: §3.4, the contour through the face holding `p_k`, traced edge to edge
//!   ([`SectionTracer`]), and its Shoelace area after projection onto the plane
//!   ([`polygon_area`]). No vertex is ever on the plane (symbolic perturbation: distance `>= 0`
//!   is the positive side), so planes through vertices, along edges and tangent planes need no
//!   special cases; only the loop through the start face is traced; a contour reaching a mesh
//!   boundary is traced both ways and closed by its chord.
//! - [`boundary`]: §3.5, eq. (3) with numerator and denominator swapped (the printed ratio
//!   exceeds 1 almost everywhere): `R_k = (a_{k+1} - a_k) / mean(a_{k-t..=k})`, boundary at
//!   the first `k` with `R_k > T_c = 1`. Beyond the paper, switchable
//!   ([`BoundaryOptions::growth`]): the [`Growth`] rule, which also finds parts that widen
//!   into the body over a few sections, ignores single stray sections and discounts a cone's
//!   growth from its tip.
//! - [`march`]: the whole march along one path ([`Marcher`]), with the §4 rule that skips a
//!   feature point whose first section exceeds 0.03 of the mesh area.
//! - [`refine`]: beyond the paper, switchable (off in the paper's preset): every boundary
//!   between two labels moved onto the concave crease next to it by a minimum cut in a band
//!   around the planar cut ([`refine_labels`]).
//! - [`axis`]: beyond the paper, switchable: the same planes marched along a segment's own
//!   principal axis and cut where its section steps, for bodies without a tip
//!   ([`axis_split`]).
//! - [`section::SectionTracer::trace_level`]: the same edge-to-edge walk on a level set of a
//!   per-vertex field (a geodesic circle), used by [`CircleNormals`].
//!
//! ## Beyond the paper: planes across the part's axis at blunt tips
//! Eq. (2) takes the plane normal from the marching path. At a flat or round tip (the end of a
//! cylinder, the top of a head, the face of a box) the geodesic path starts tangent to the
//! surface and runs across the tip, so the first planes contain the part's axis and cut the
//! whole part lengthwise; the first sections are huge and the first-area rule skips the
//! feature point although a part is there. [`MarchOptions::circle_normals`]
//! ([`CircleNormals`], off in [`MarchOptions::PAPER`]) takes the normal at the tip from the
//! geodesic circle through `p_k` instead (Newell's normal of the level set of the feature's
//! distance field: a ring around the part, perpendicular to its axis), and switches to the
//! path normals for good at the first sample where the path's section is no more than 1.5
//! times the circle's; the boundary is searched from two sections after the switch. By
//! default only marches that path normals would skip by the first-area rule are redone this
//! way ([`CircleNormals::only_if_skipped`]).
//!
//! Measured on the PSB development half (190 meshes, mean Rand Index error per category,
//! `cargo xtask bench-psb --preset default --out DIR`, meshseg's `Params::DEFAULT` of
//! 2026-12-13 04:45 UTC (growth rule with window 6) without the option, then with
//! `.with_circle_normals(Some(CircleNormals::DEFAULT))` added to its march options, then with
//! `CircleNormals::DEFAULT.with_only_if_skipped(false)`; on the two earlier `DEFAULT`s of that
//! day the option gave 0.242 to 0.239 (on every march) and 0.219 to 0.214):
//!
//! | category | DEFAULT | + circle normals | + circle normals on every march |
//! |---|---:|---:|---:|
//! | Human | 0.214 | 0.200 | 0.200 |
//! | Cup | 0.119 | 0.119 | 0.135 |
//! | Glasses | 0.203 | 0.203 | 0.203 |
//! | Airplane | 0.175 | 0.175 | 0.175 |
//! | Ant | 0.210 | 0.173 | 0.173 |
//! | Chair | 0.115 | 0.115 | 0.102 |
//! | Octopus | 0.094 | 0.094 | 0.094 |
//! | Table | 0.108 | 0.108 | 0.084 |
//! | Teddy | 0.196 | 0.196 | 0.202 |
//! | Hand | 0.145 | 0.147 | 0.147 |
//! | Plier | 0.044 | 0.044 | 0.044 |
//! | Fish | 0.289 | 0.289 | 0.297 |
//! | Bird | 0.073 | 0.073 | 0.088 |
//! | Armadillo | 0.239 | 0.239 | 0.242 |
//! | Bust | 0.601 | 0.559 | 0.562 |
//! | Mech | 0.312 | 0.269 | 0.269 |
//! | Bearing | 0.343 | 0.343 | 0.346 |
//! | Vase | 0.284 | 0.277 | 0.304 |
//! | Fourleg | 0.268 | 0.268 | 0.267 |
//! | **overall** | **0.212** | **0.205** | **0.207** |
//!
//! On the first 10 models of Bust, Mech, Bearing and Vase, the first marches skipped by the
//! first-area rule went from 48 of 94 to 4 (Mech boxes whose true section exceeds 0.03 of the
//! mesh area) and the separated ones from 38 to 58; most of the other freed marches find no
//! jump (`no-boundary`: a head widens into the neck and shoulders without one), so the RI gain
//! is modest. Used on every march the option helps at the corners of slabs (table tops, chair
//! backs: the sections grow smoothly from the corner instead of jumping where the plane
//! reaches a leg) but loses elsewhere (see [`CircleNormals`]). On the generated fixtures
//! (`cargo test -p meshseg --release --test fixtures -- --ignored`) the mean RI error went
//! from 0.082 to 0.058: the stick figure's round-ended parts are found on 4 of its 5 variants
//! (from 0.19 to 0.07 each). The switch ratio and guard hardly matter (on the 0.219
//! `DEFAULT`: ratio 1.3 to 2 and guard 0 to 3 give 0.2140 to 0.2144, measured with a
//! development harness that computes the same RI as `bench-psb`); the first-area rule over
//! one section instead of 8 gives 0.2149 there.
//!
//! ## Dependencies
//! `mesh-core` (mesh, ids, topology), `tracing` and `thiserror`: the stages are plain
//! geometry on the indexed face set, and geodesics come in as polylines so that this crate does
//! not depend on how they were computed. The maximum flow of [`refine`] is this crate's own
//! Boykov-Kolmogorov, with no dependency:
//! - petgraph's Dinic, used first, clears and reallocates arrays the size of the graph for
//!   every augmenting path, which took 2 s per boundary on a bust's 24,000-face band.
//! - This crate's own Dinic then brought the development half's segmentation time from
//!   37.7 s to 29.0 s, and PSB model 305 from 4.8 s to 1.1 s.
//! - Boykov-Kolmogorov brought it to about 24.5 s. It refines PSB 305 7.6 times faster than
//!   that Dinic.
//! - Every step kept the labels of all 190 models (`cargo xtask bench-psb`). The history is
//!   in the `maxflow` module's source.

pub mod axis;
pub mod boundary;
pub mod cut;
pub mod march;
mod maxflow;
pub mod path;
pub mod refine;
pub mod section;

#[cfg(test)]
mod test_meshes;

pub use axis::{AxisMarch, AxisTrace, axis_split, axis_trace};
pub use boundary::{
    BoundaryOptions, Discount, Growth, Neck, boundary_of, detect_boundary, growth_boundary,
    neck_boundary, ratios, ratios_lag,
};
pub use cut::{Cut, Part, cut_part, flood};
pub use march::{CircleNormals, March, MarchOptions, Marcher, Sample, Skip, locate};
pub use path::{
    NormalMode, marching_normals, normals_with, polyline_length, resample, straightness,
};
pub use refine::{Refine, refine_labels};
pub use section::{CrossSection, LevelLoop, Plane, SectionTracer, polygon_area, vector_area};

/// Errors of the marching stages.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MarchError {
    /// The mesh has no faces (or zero area): there is nothing to march on.
    #[error("the mesh has no faces with positive area")]
    EmptyMesh,
    /// A vertex id names no vertex of the mesh.
    #[error("vertex {vertex} is out of range (the mesh has {num_vertices} vertices)")]
    VertexOutOfRange {
        /// The bad vertex.
        vertex: mesh_core::VertexId,
        /// The mesh's vertex count.
        num_vertices: usize,
    },
}

/// Chooses the straightest of candidate marching paths by eq. (1): the index of the smallest
/// [`straightness`] (ties to the lower index), after resampling each with `step` so that `D`
/// averages over evenly spaced points. `None` when there are no candidates with two or more
/// points.
pub fn select_path<P: AsRef<[mesh_core::DVec3]>>(candidates: &[P], step: f64) -> Option<usize> {
    candidates
        .iter()
        .enumerate()
        .filter(|(_, c)| c.as_ref().len() >= 2)
        .map(|(i, c)| (i, straightness(&resample(c.as_ref(), step))))
        .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)))
        .map(|(i, _)| i)
}

#[cfg(test)]
mod tests {
    use super::*;
    use mesh_core::DVec3;

    #[test]
    fn select_the_straightest() {
        let straight = vec![DVec3::ZERO, DVec3::new(4.0, 0.0, 0.0)];
        let bent = vec![
            DVec3::ZERO,
            DVec3::new(2.0, 2.0, 0.0),
            DVec3::new(4.0, 0.0, 0.0),
        ];
        assert_eq!(select_path(&[bent.clone(), straight.clone()], 0.1), Some(1));
        assert_eq!(select_path(&[straight, bent], 0.1), Some(0));
        assert_eq!(select_path::<Vec<DVec3>>(&[], 0.1), None);
        assert_eq!(select_path(&[vec![DVec3::ONE]], 0.1), None);
    }
}
