//! What the pipeline takes in: the errors of [`crate::segment()`], the checks of its input and
//! the topology it segments on.

use meshseg_mesh_core::{DVec3, FaceId, Topology, TopologyOptions, TriMesh, VertexId};

use crate::params::Params;
use crate::results::Feature;

/// Errors of [`crate::segment()`].
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SegmentError {
    /// The mesh's connectivity could not be built.
    #[error(transparent)]
    Mesh(#[from] meshseg_mesh_core::MeshError),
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
    Features(#[from] meshseg_mds_features::FeatureError),
    /// The mesh has no face: there is nothing to segment.
    #[error("the mesh has no faces")]
    EmptyMesh,
    /// The mesh's size does not fit in a `f64`: its area or its bounding box diagonal is not
    /// a finite number (coordinates beyond about `1e154`).
    #[error(
        "the mesh's extent overflows: area {}, bounding box diagonal {} (coordinates too \
         large to measure)",
        number(.area),
        number(.diagonal)
    )]
    ExtentOverflow {
        /// The total area.
        area: f64,
        /// The bounding box diagonal.
        diagonal: f64,
    },
    /// A connected piece is longer than [`MAX_STEPS_PER_PIECE`] marching steps: the mesh's
    /// area is zero, or tiny for the extent of one of its pieces (needle-like or degenerate
    /// faces), so that its marches would sample millions of planes.
    #[error(
        "degenerate geometry: the piece of face {face} is {} across (bounding box diagonal), \
         {} marching steps of {} (from the mesh's area {}), above the bound of {}",
        number(.diagonal),
        count(.steps),
        number(.step),
        number(.area),
        count(&MAX_STEPS_PER_PIECE)
    )]
    Degenerate {
        /// The lowest face of the piece.
        face: FaceId,
        /// The piece's bounding box diagonal.
        diagonal: f64,
        /// The marching step.
        step: f64,
        /// `diagonal / step` (infinite for a mesh without area).
        steps: f64,
        /// The mesh's total area.
        area: f64,
    },
}

/// A measure as people write it: `3.0`, `0.0`, `1e-7`, `7e34`, `inf` (the shortest form that
/// reads back to the same `f64`).
fn number(x: &f64) -> String {
    format!("{x:?}")
}

/// A count of steps: `10000`, or `infinitely many` (a mesh without area).
fn count(x: &f64) -> String {
    if x.is_infinite() {
        "infinitely many".to_owned()
    } else {
        format!("{x:.0}")
    }
}

/// The most marching steps ([`meshseg_plane_march::marching_step`], from the mesh's total area) that
/// the bounding box diagonal of one connected piece may span; above it the mesh is refused
/// ([`SegmentError::Degenerate`]). On the benchmark's meshes the whole mesh's diagonal is at
/// most 167 steps (model 124); a cylinder of `r` by `L` spans about `23 sqrt(L / r)` steps, so
/// the bound refuses pieces over 10^5 times longer than they are thick, and keeps the march's
/// samples per path to about this many.
pub const MAX_STEPS_PER_PIECE: f64 = 10_000.0;

/// Checks that `mesh`'s marches have a finite number of samples of a bounded count: its area
/// and diagonal are finite, and no connected piece of `topo` is more than
/// [`MAX_STEPS_PER_PIECE`] of the smallest step of `params`' marches across.
///
/// # Errors
/// [`SegmentError::ExtentOverflow`], [`SegmentError::Degenerate`].
pub(crate) fn check_extent(
    mesh: &TriMesh,
    topo: &Topology,
    params: &Params,
) -> Result<(), SegmentError> {
    let area = mesh.total_area();
    let diagonal = mesh.bounding_box().diagonal();
    if !area.is_finite() || !diagonal.is_finite() {
        return Err(SegmentError::ExtentOverflow { area, diagonal });
    }
    let factor = params.axis.map_or(params.ring.march.step_factor, |a| {
        a.step_factor.min(params.ring.march.step_factor)
    });
    let step = meshseg_plane_march::marching_step(factor, area);
    // Per piece: the bounding box of its faces' corners, and its lowest face.
    let comps = topo.face_components();
    let mut boxes: Vec<Option<(DVec3, DVec3, usize)>> = vec![None; topo.num_components()];
    for (f, tri) in mesh.faces().iter().enumerate() {
        let b = &mut boxes[comps[f] as usize];
        for &v in tri {
            let p = mesh.positions()[v as usize];
            let (lo, hi, _) = b.get_or_insert((p, p, f));
            *lo = lo.min(p);
            *hi = hi.max(p);
        }
    }
    for &(lo, hi, f) in boxes.iter().flatten() {
        let d = (hi - lo).length();
        // Area and diagonal are finite, so is the step: a zero step (no area) refuses every
        // piece of some extent.
        if d > MAX_STEPS_PER_PIECE * step {
            return Err(SegmentError::Degenerate {
                face: FaceId::new(f),
                diagonal: d,
                step,
                steps: d / step,
                area,
            });
        }
    }
    Ok(())
}

/// The topology [`crate::segment()`] uses: non-manifold edges are accepted (their extra faces
/// are not adjacent across them).
///
/// # Errors
/// [`SegmentError::EmptyMesh`], [`SegmentError::Mesh`].
pub fn topology(mesh: &TriMesh) -> Result<Topology, SegmentError> {
    if mesh.num_faces() == 0 {
        return Err(SegmentError::EmptyMesh);
    }
    Ok(Topology::with_options(mesh, TopologyOptions::LENIENT)?)
}

/// Checks that `mesh` has faces and that every feature point is one of its vertices.
///
/// # Errors
/// [`SegmentError::EmptyMesh`], [`SegmentError::FeatureOutOfRange`].
pub(crate) fn check(mesh: &TriMesh, features: &[Feature]) -> Result<(), SegmentError> {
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
    Ok(())
}
