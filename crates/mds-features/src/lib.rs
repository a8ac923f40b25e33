//! # mds-features
//!
//! Prominent feature points of a triangle mesh, one at the tip of each salient part (arm, leg,
//! head, tail, handle end, finger): section 3.1 of Hong & Kim's marching-plane segmentation,
//! which follows Katz, Leifman & Tal (2005).
//!
//! ```
//! use meshseg_mesh_core::{TriMesh, Topology};
//! use meshseg_mds_features::{feature_points, FeatureOptions};
//!
//! // A tetrahedron: too small to have parts, but a valid input.
//! let mesh = TriMesh::from_arrays(
//!     &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
//!     &[[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
//! )?;
//! let topo = Topology::new(&mesh)?;
//! let features = feature_points(&mesh, &topo, &FeatureOptions::DEFAULT)?;
//! assert!(features.points.len() <= 1);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Stages
//! Each stage is a public function whose result can be kept and reused
//! ([`feature_points`] runs them all and returns every intermediate result in [`Features`]):
//! 1. [`landmark_fields`]: per connected component, `landmarks` farthest-point samples and the
//!    geodesic distance field of each ([`LandmarkFields`]); from them an approximation of every
//!    vertex's mean geodesic distance to the component.
//! 2. [`embed`]: landmark MDS of the geodesic distances into 3 dimensions ([`Embedding`]).
//! 3. [`coarse_points`]: the vertices whose embedded points are corners of the embedding's
//!    convex hull ([`CoarsePoints`]): the paper's *coarse feature points*. With
//!    [`Candidates::HullAndMaxima`] (the default) every local maximum of the mean geodesic
//!    distance joins them ([`score_maxima`]; both in [`candidates`]).
//! 4. [`filter`]: the paper keeps a coarse point when its sum of geodesic distances to all
//!    vertices is the maximum within the geodesic radius `radius_factor * sqrt(0.005 * area)`
//!    (the paper's `sqrt(0.005 × area(mesh)) × 4`; [`Selection::RadiusMaximum`]); the default
//!    uses the prominence of the maximum instead ([`Selection::Prominence`], below). The
//!    survivors are the [`FeaturePoint`]s, on vertices of the original mesh.
//!
//! [`feature_fields`] computes a full geodesic field from each feature point for later stages
//! (marching-path selection).
//!
//! ## Readings of the paper
//! - **Embedding.** The paper runs MDS "on an original simplified 3D mesh" and maps the
//!   filtered points back to the original mesh. We use *landmark MDS* (de Silva & Tenenbaum
//!   2004) on the full mesh instead: `landmarks` farthest-point landmarks, one geodesic field
//!   from each, classical MDS of the landmarks' distance matrix, and every vertex placed by the
//!   landmark triangulation formula. Why: it needs `L` geodesic fields instead of the `n²`
//!   distances (and `n × n` eigenproblem) of full MDS, needs no mesh simplification (no
//!   decimation crate would be needed, and no mapping back from the simplified mesh, which is
//!   where the paper's method loses precision), and the same fields give the
//!   sum-of-distances approximation the filter needs. Classical MDS on a simplified mesh of
//!   `m` vertices costs `m` fields on it plus a dense `m × m` eigenproblem: nalgebra's
//!   `SymmetricEigen` took 0.18 s for `m = 500` and 6.8 s for `m = 1500` on the development
//!   machine, against 0.3 ms for the 64 × 64 landmark matrix, so the cost of landmark MDS is
//!   its `L` geodesic fields (most of the stage's time; `cargo bench -p meshseg-mds-features`).
//! - **Landmark count.** With the default filter (and hull candidates only), on the 190 development meshes of the benchmark, 96, 64 and 48
//!   landmarks gave the same per-category feature counts to within 0.3; the count differed
//!   from the 96-landmark run on 11 models with 64 landmarks and on 17 with 48. 64 is the
//!   default: the fields are two thirds of the 96-landmark cost.
//! - **Sum of geodesic distances.** Computed as the *area-weighted mean* geodesic distance
//!   (the sum divided by the area, with each vertex weighted by its area), so that it does
//!   not depend on the tessellation; the filter only compares values within a component, so
//!   this changes nothing on a uniform mesh. It is approximated from the landmark fields:
//!   `s(v) = Σ_l w_l d(l, v)`, `w_l` the area share of landmark `l`'s geodesic Voronoi cell.
//!   `cargo xtask features --check-score 20` measures it against the exact value at 20
//!   vertices of each of the 190 development meshes: relative error mean 0.33 %, max 1.7 %;
//!   error relative to the filter radius mean 0.6 %, max 2.5 % (edge metric; with fast
//!   marching 0.35 % / 2.0 % and 0.6 % / 4.2 %), well below the `0.1 r` prominence threshold.
//! - **Local maximum.** "Whether the sum … is the local maxima within a radius of the
//!   geodesic neighbourhood" is read as: the coarse point's score is larger than that of
//!   *every vertex* within the radius (ties broken by the smaller vertex id).
//! - **Area.** The area of the point's connected component; meshes with several components
//!   get features per component.
//!
//! ## Beyond the paper (switchable, on in [`FeatureOptions::DEFAULT`], off in
//! [`FeatureOptions::PAPER`])
//! Measured on the benchmark's development half (`cargo xtask features`), the paper's filter
//! misses short parts next to long ones (a human's head next to the arms: the arm's vertices
//! within the radius score higher than the head's tip) and keeps noise maxima on round or
//! flat shapes (a sphere, a vase, a bust). The default therefore:
//! - [`Candidates::HullAndMaxima`]: the candidates are the hull's corners and every local
//!   maximum of the mean geodesic distance. In 3 dimensions the embedding of a shape with many
//!   parts need not hold all their tips on its hull: on the octopus PSB 121 the hull has 11
//!   corners, and 3 of the 8 arms' tips are more than 2 filter radii (geodesic) from any of
//!   them, so those arms were never cut. Every tip is a
//!   maximum of the score whatever the embedding, and the prominence test below removes the
//!   maxima of noise. The hull alone remains the paper's ([`Candidates::Hull`]); what the
//!   maxima bring is measured by `cargo xtask ablate` (`maxima-candidates`, in
//!   `docs/results.md`), its history in `docs/tuning-log.md`.
//! - [`FeatureOptions::snap_to_maximum`]: each coarse point first climbs the score along mesh
//!   edges, so a part whose hull corners sit a ring away from its score maximum is not lost;
//! - [`Selection::Prominence`] with [`FeatureOptions::min_protrusion`] `= 0.1`: a maximum
//!   survives when every path from it to a higher score dips by at least `0.1 r` (its
//!   topographic prominence; `r` the paper's radius). On the development meshes the
//!   prominence of real parts is above `0.1 r` and that of noise maxima below `0.03 r`, and
//!   the per-category counts barely move between `0.05 r` and `0.15 r` (except Armadillo and
//!   Mech, whose bumps sit near the threshold), so the threshold is not tuned to single
//!   meshes.
//!
//! ## Speed
//! The landmark fields are most of the stage's time (`cargo bench -p meshseg-mds-features
//! --bench features` times each stage on a benchmark mesh; its measured results, with dates
//! and revisions, are in `docs/tuning-log.md`). The paper's radius test runs one truncated
//! fast-marching search per uncovered candidate, each allocating a full-length field: on
//! round meshes with thousands of hull corners (busts, vases, mechanical parts) it takes
//! seconds to tens of seconds per mesh; the default's prominence floods do not.
//!
//! ## Geodesic distances
//! The fields come from the `geodesic` crate, in the metric of [`FeatureOptions::metric`]:
//! fast marching (surface distances; [`FeatureOptions::PAPER`]) or shortest edge paths
//! ([`FeatureOptions::DEFAULT`]). Edge paths overestimate surface distances by a few percent
//! depending on edge directions, which moves neither the hull's extreme points nor the
//! maxima of the mean distance much, and a field costs less than half as much (`cargo run
//! --release -p meshseg-mds-features --example fmm_vs_dijkstra -- MESH.off` times both; the
//! tuning log has the measurement). On the development meshes (hull candidates only) the per-category feature
//! counts of the two metrics agree to within 0.5 (all categories: 4.8 features per model with either; 29 of 190
//! models get a different count). [`feature_fields`] is always fast marching.
//!
//! ## Dependencies
//! - `nalgebra`: the symmetric eigendecomposition of the landmark matrix (`SymmetricEigen`),
//!   already the workspace's dense linear algebra crate.
//! - `parry3d-f64`: the 3D convex hull (quickhull in `f64`, maintained by dimforge, robust
//!   to coplanar and degenerate input, returns the input points so corners map back exactly).
//!
//! ## Determinism
//! Farthest-point ties go to the smallest index, hull corners are sorted, heap ties are broken
//! by vertex id, and the output is sorted by `(score desc, vertex)`: the same input gives the
//! same bits whatever the thread count.

mod error;
mod fields;
mod filter;
mod geo;
mod hull;
mod mds;
mod options;

pub use error::FeatureError;
pub use fields::{ComponentFields, LandmarkFields, exact_mean_distance, landmark_fields};
pub use filter::{FeaturePoint, filter, filter_radius};
pub use hull::{CoarsePoints, coarse_points, hull_corners, score_maxima};
pub use mds::{ComponentEmbedding, Embedding, embed, embed_component};
pub use options::{Candidates, FeatureOptions, Metric, Selection};

use meshseg_mesh_core::{Topology, TriMesh, VertexId};

/// Every stage's result of [`feature_points`].
#[derive(Clone, Debug)]
pub struct Features {
    /// Stage 1: landmarks, their geodesic fields and the approximate mean distances.
    pub fields: LandmarkFields,
    /// Stage 2: the MDS embedding.
    pub embedding: Embedding,
    /// Stage 3: the coarse feature points (hull corners, and with
    /// [`Candidates::HullAndMaxima`] the score's local maxima).
    pub coarse: CoarsePoints,
    /// Stage 4: the prominent feature points, by descending score then vertex id.
    pub points: Vec<FeaturePoint>,
}

impl Features {
    /// The feature points' vertices, in the order of [`Self::points`].
    pub fn vertices(&self) -> Vec<VertexId> {
        self.points.iter().map(|p| p.vertex).collect()
    }
}

/// Checks that `topo` belongs to `mesh` and that the options are valid.
///
/// # Errors
/// [`FeatureError::TopologyMismatch`] or [`FeatureError::InvalidOptions`].
pub fn check_inputs(
    mesh: &TriMesh,
    topo: &Topology,
    options: &FeatureOptions,
) -> Result<(), FeatureError> {
    if topo.num_vertices() != mesh.num_vertices() || topo.num_faces() != mesh.num_faces() {
        return Err(FeatureError::TopologyMismatch {
            mesh_vertices: mesh.num_vertices(),
            mesh_faces: mesh.num_faces(),
            topology_vertices: topo.num_vertices(),
            topology_faces: topo.num_faces(),
        });
    }
    options.validate()
}

/// Runs the four stages and returns all their results.
///
/// # Errors
/// As [`check_inputs`]. Small meshes and meshes without protrusions give few or no points.
pub fn feature_points(
    mesh: &TriMesh,
    topo: &Topology,
    options: &FeatureOptions,
) -> Result<Features, FeatureError> {
    check_inputs(mesh, topo, options)?;
    let fields = landmark_fields(mesh, topo, options);
    let embedding = embed(&fields, options.mds_dimension);
    let coarse = candidates(topo, &fields, &embedding, options);
    let points = filter(mesh, topo, &fields, &coarse, options);
    tracing::debug!(
        landmarks = fields
            .components
            .iter()
            .map(|c| c.landmarks.len())
            .sum::<usize>(),
        coarse = coarse.len(),
        features = points.len(),
        "feature points"
    );
    Ok(Features {
        fields,
        embedding,
        coarse,
        points,
    })
}

/// Stage 3 as [`FeatureOptions::candidates`] asks: the hull's corners ([`coarse_points`]),
/// and with [`Candidates::HullAndMaxima`] the score's local maxima ([`score_maxima`]), per
/// component, ascending and without repeats.
pub fn candidates(
    topo: &Topology,
    fields: &LandmarkFields,
    embedding: &Embedding,
    options: &FeatureOptions,
) -> CoarsePoints {
    let mut coarse = coarse_points(fields, embedding);
    if options.candidates == Candidates::HullAndMaxima {
        let maxima = score_maxima(topo, fields);
        for (pts, more) in coarse.components.iter_mut().zip(maxima.components) {
            pts.extend(more);
            pts.sort();
            pts.dedup();
        }
    }
    coarse
}

/// One full fast-marching distance field (length `mesh.num_vertices()`, `f64::INFINITY` off
/// the point's component) from each feature point, in the order given, computed in parallel
/// (`meshseg_geodesic::fmm_many`; bit-identical whatever the thread count).
pub fn feature_fields(mesh: &TriMesh, topo: &Topology, points: &[FeaturePoint]) -> Vec<Vec<f64>> {
    let sources: Vec<VertexId> = points.iter().map(|p| p.vertex).collect();
    meshseg_geodesic::fmm_many(mesh, topo, &sources)
}
