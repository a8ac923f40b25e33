//! [`FeatureOptions`]: every parameter of the feature stage.

/// Parameters of the feature-point stage (section 3.1 of the paper).
///
/// Two presets: [`FeatureOptions::PAPER`] follows the paper's text literally;
/// [`FeatureOptions::DEFAULT`] adds two measured, switchable improvements to the filter
/// ([`Self::snap_to_maximum`] and [`Self::min_protrusion`]). Change single fields with the
/// `with_*` setters:
///
/// ```
/// use meshseg_mds_features::FeatureOptions;
/// let o = FeatureOptions::DEFAULT.with_landmarks(64).with_radius_factor(3.0);
/// assert_eq!(o.landmarks, 64);
/// assert_eq!(FeatureOptions::PAPER.min_protrusion, 0.0);
/// ```
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct FeatureOptions {
    /// Number of farthest-point landmarks per connected component for landmark MDS and for the
    /// approximation of the sum of geodesic distances. Clamped to the component's vertex count.
    /// Must be at least `mds_dimension + 1`.
    ///
    /// The paper runs full MDS on a simplified mesh and gives no size; this value is ours,
    /// chosen by measurement (see the crate docs).
    ///
    /// Default value: `64` (both presets).
    pub landmarks: usize,

    /// The geodesic neighbourhood radius of the local-maximum filter, as a multiple of
    /// `sqrt(0.005 * area)` (area of the point's connected component).
    ///
    /// Default value: `4.0` (the paper's `sqrt(0.005 * area) * 4`).
    pub radius_factor: f64,

    /// Dimension of the MDS embedding whose convex hull gives the coarse feature points:
    /// `3` (the paper) or `2`.
    ///
    /// Default value: `3`.
    pub mds_dimension: usize,

    /// Move each coarse point uphill on the sum-of-distances field (steepest ascent along
    /// mesh edges) before the local-maximum test. The paper tests the coarse point itself, so
    /// a hull vertex one ring away from the true tip of a part fails the test and the part is
    /// missed; snapping lets every hull vertex of a part vote for the part's tip.
    ///
    /// Default value: `true`; [`FeatureOptions::PAPER`]: `false`.
    pub snap_to_maximum: bool,

    /// The distance used for every geodesic field of the stage (see [`Metric`]).
    ///
    /// Default value: [`Metric::EdgeDijkstra`]; [`FeatureOptions::PAPER`]:
    /// [`Metric::FastMarching`].
    pub metric: Metric,

    /// Which candidates survive the filter (see [`Selection`]).
    ///
    /// Default value: [`Selection::Prominence`]; [`FeatureOptions::PAPER`]:
    /// [`Selection::RadiusMaximum`].
    pub selection: Selection,

    /// Minimum protrusion of a surviving point, as a multiple of the filter radius `r`; what is
    /// measured depends on [`Self::selection`] (see [`Selection`]). It removes maxima on round
    /// or flat regions (a sphere, a cheek). `0` disables the test (the paper has none).
    ///
    /// Default value: `0.025`; [`FeatureOptions::PAPER`]: `0.0`.
    pub min_protrusion: f64,

    /// Which vertices are candidates for the filter (see [`Candidates`]).
    ///
    /// Default value: [`Candidates::HullAndMaxima`]; [`FeatureOptions::PAPER`]:
    /// [`Candidates::Hull`].
    pub candidates: Candidates,
}

impl FeatureOptions {
    /// The paper's filter as written: the coarse point itself must be the local maximum of the
    /// sum of geodesic distances within the radius; no protrusion threshold.
    pub const PAPER: Self = Self {
        landmarks: 64,
        radius_factor: 4.0,
        mds_dimension: 3,
        snap_to_maximum: false,
        metric: Metric::FastMarching,
        selection: Selection::RadiusMaximum,
        min_protrusion: 0.0,
        candidates: Candidates::Hull,
    };

    /// The default: the paper's values plus snapping and a protrusion threshold.
    pub const DEFAULT: Self = Self {
        snap_to_maximum: true,
        metric: Metric::EdgeDijkstra,
        selection: Selection::Prominence,
        min_protrusion: 0.025,
        candidates: Candidates::HullAndMaxima,
        ..Self::PAPER
    };

    /// Sets [`Self::landmarks`].
    pub const fn with_landmarks(mut self, landmarks: usize) -> Self {
        self.landmarks = landmarks;
        self
    }

    /// Sets [`Self::radius_factor`].
    pub const fn with_radius_factor(mut self, factor: f64) -> Self {
        self.radius_factor = factor;
        self
    }

    /// Sets [`Self::mds_dimension`].
    pub const fn with_mds_dimension(mut self, dimension: usize) -> Self {
        self.mds_dimension = dimension;
        self
    }

    /// Sets [`Self::snap_to_maximum`].
    pub const fn with_snap_to_maximum(mut self, snap: bool) -> Self {
        self.snap_to_maximum = snap;
        self
    }

    /// Sets [`Self::metric`].
    pub const fn with_metric(mut self, metric: Metric) -> Self {
        self.metric = metric;
        self
    }

    /// Sets [`Self::min_protrusion`].
    pub const fn with_min_protrusion(mut self, min: f64) -> Self {
        self.min_protrusion = min;
        self
    }

    /// Sets [`Self::candidates`].
    pub const fn with_candidates(mut self, candidates: Candidates) -> Self {
        self.candidates = candidates;
        self
    }

    /// Checks the options.
    ///
    /// # Errors
    /// [`crate::FeatureError::InvalidOptions`] naming the first bad field.
    pub fn validate(&self) -> Result<(), crate::FeatureError> {
        let bad = |field: &'static str, message: String| {
            Err(crate::FeatureError::InvalidOptions { field, message })
        };
        if !(2..=3).contains(&self.mds_dimension) {
            return bad(
                "mds_dimension",
                format!("{} (expected 2 or 3)", self.mds_dimension),
            );
        }
        if self.landmarks < self.mds_dimension + 1 {
            return bad(
                "landmarks",
                format!(
                    "{} (at least mds_dimension + 1 = {} are needed)",
                    self.landmarks,
                    self.mds_dimension + 1
                ),
            );
        }
        if !(self.radius_factor.is_finite() && self.radius_factor > 0.0) {
            return bad(
                "radius_factor",
                format!("{} (expected a finite positive number)", self.radius_factor),
            );
        }
        if !(self.min_protrusion.is_finite() && self.min_protrusion >= 0.0) {
            return bad(
                "min_protrusion",
                format!("{} (expected a finite number >= 0)", self.min_protrusion),
            );
        }
        Ok(())
    }
}

/// The geodesic distance of the feature stage.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Metric {
    /// Fast marching on the triangles (`meshseg_geodesic::FmmSolver`): surface distances.
    FastMarching,
    /// Shortest paths along mesh edges (`meshseg_geodesic::dijkstra`): a few percent longer than
    /// surface distances, depending on edge directions, and less than half the cost.
    EdgeDijkstra,
}

/// How the filter decides which candidates (coarse points, or the maxima they climb to) are
/// prominent feature points. `s` is the area-weighted mean geodesic distance, `r` the filter
/// radius.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Selection {
    /// The paper: a candidate survives when its score is the largest of every vertex within
    /// geodesic distance `r`. Its protrusion is `(s(p) - min s(q)) / r` over those vertices
    /// `q`, in `[0, 1]` by the triangle inequality. A short part next to a longer one (a head
    /// between two arms) is lost: the longer part's vertices within `r` score higher.
    ///
    /// Cost: the candidates are tested from the highest score down, each by fast marching
    /// that stops at the first vertex scoring higher
    /// (`meshseg_geodesic::FmmSolver::solve_visit`), which on a candidate that is no maximum is
    /// usually a neighbour; vertices a test reached are within `r` of a higher candidate and
    /// are not tested again. The survivors are those of marching each candidate's whole ball
    /// (no vertex in the ball scores higher), at a fraction of its cost on meshes with many
    /// hull corners (`cargo bench -p meshseg-mds-features --bench features`).
    RadiusMaximum,
    /// A candidate survives when it is a local maximum whose *topographic prominence* (the drop
    /// below `s(p)` that every path to a higher-scoring vertex must go through; for the
    /// component's maximum, `s(p) - min s`) is at least `min_protrusion * r`. One point per
    /// part, as with the radius, because two maxima on one part are separated by a shallow
    /// dip; but a short part keeps its point because the dip to the next part is deep.
    Prominence,
}

/// The candidates of the filter (stage 3's output, [`crate::CoarsePoints`]).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Candidates {
    /// The paper: the corners of the embedding's convex hull ([`crate::hull_corners`]).
    Hull,
    /// The hull's corners and every vertex whose score (the mean geodesic distance) is
    /// larger than each of its edge neighbours' ([`crate::score_maxima`]). An embedding in 3
    /// dimensions need not put the tips of many parts all on its hull (3 of an octopus' 8 arm
    /// tips lie far from every corner, see the crate docs), and a part without a candidate is
    /// never cut. Every tip is a maximum of the score whatever the embedding; the filter's
    /// prominence test removes the maxima of noise.
    HullAndMaxima,
}

impl Default for FeatureOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}
