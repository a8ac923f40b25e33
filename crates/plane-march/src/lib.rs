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
//! use meshseg_mesh_core::{DVec3, FaceId, Topology, TriMesh};
//! use meshseg_plane_march::{Plane, SectionTracer};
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
//! # Ok::<(), meshseg_mesh_core::MeshError>(())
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
//! - [`outer`]: beyond the paper, switchable: the next boundaries along a march past its
//!   first cut, and the outer parts cut there ([`outer_parts`]).
//! - [`march`]: the whole march along one path ([`Marcher`]), with the §4 rule that skips a
//!   feature point whose first section exceeds 0.03 of the mesh area.
//! - [`axis`]: beyond the paper, switchable: the same planes marched along a segment's own
//!   principal axis and cut where its section steps, for bodies without a tip
//!   ([`axis_split`]).
//! - [`profile`]: beyond the paper, switchable and off in both presets: the width of a
//!   march's sections at several phases of the step, its persistent necks and jumps, and the
//!   boundary at the most persistent ([`MarchOptions::profile`]).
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
//! ## Dependencies
//! `mesh-core` (mesh, ids, topology) and `tracing`: the stages are plain geometry on the
//! indexed face set, and geodesics come in as polylines so that this crate does not depend on
//! how they were computed. The boundary refinement and the label rules that follow a cut
//! are in `part-labels`.

pub mod axis;
pub mod boundary;
pub mod cut;
pub mod march;
pub mod outer;
pub mod path;
pub mod profile;
pub mod section;

pub use axis::{AxisMarch, AxisTrace, axis_split, axis_trace};
pub use boundary::{
    BoundaryOptions, Growth, Neck, boundary_of, detect_boundary, growth_boundary, neck_boundary,
    ratios,
};
pub use cut::{Cut, Part, cut_part, flood};
pub use march::{CircleNormals, March, MarchOptions, Marcher, Sample, Skip, locate, marching_step};
pub use outer::{
    NeckCandidates, NeckCut, OuterCut, OuterOptions, neck_cuts, outer_parts, profile_necks,
};
pub use path::{
    NormalMode, TargetChoice, TargetOptions, choose_target, far_targets, farthest_vertex,
    marching_normals, normals_with, polyline_length, resample, straightness,
};
pub use profile::{Profile, ProfileOptions};
pub use section::{CrossSection, LevelLoop, Plane, SectionTracer, polygon_area, vector_area};

/// Chooses the straightest of candidate marching paths by eq. (1): the index of the smallest
/// [`straightness`] (ties to the lower index), after resampling each with `step` so that `D`
/// averages over evenly spaced points. `None` when there are no candidates with two or more
/// points.
pub fn select_path<P: AsRef<[meshseg_mesh_core::DVec3]>>(
    candidates: &[P],
    step: f64,
) -> Option<usize> {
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
    use meshseg_mesh_core::DVec3;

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
