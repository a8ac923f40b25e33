//! The options of a march ([`MarchOptions`], with the circle normals at blunt tips,
//! [`CircleNormals`]) and the sampling step of §4 ([`marching_step`]).

use crate::boundary::BoundaryOptions;
use crate::path::NormalMode;
use crate::profile::ProfileOptions;

#[cfg(doc)]
use super::{Marcher, Skip};

/// Options of [`Marcher`].
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct MarchOptions {
    /// The path sampling step as a multiple of `sqrt(0.005 * area(mesh))` (§4).
    ///
    /// Default value: `0.25` (paper).
    pub step_factor: f64,
    /// `t` of eq. (2): the number of path points before and after `p_k` averaged for `n_k`.
    ///
    /// Default value: `3` (paper).
    pub normal_t: usize,
    /// How `n_k` is estimated.
    ///
    /// Default value: [`NormalMode::Backward`] (paper: [`NormalMode::Centered`], eq. 2).
    pub normal_mode: NormalMode,
    /// Boundary detection (eq. 3): `t`, `T_c` and the first tested section.
    ///
    /// Default value: [`BoundaryOptions::DEFAULT`] (paper: [`BoundaryOptions::PAPER`]).
    pub boundary: BoundaryOptions,
    /// A feature point whose first cross-section area exceeds this fraction of the mesh area
    /// is skipped (§4: it lies where there is no salient part).
    ///
    /// Default value: `0.05` (paper: `0.03`).
    pub max_first_area: f64,
    /// The first-area rule looks at the smallest of the first `first_area_samples` sections.
    /// The paper uses the first section only (`1`). At a round tip (a head) the first planes
    /// are perpendicular to the surface and cut the whole tip, so the first section is large
    /// even though a salient part is there; a few sections later it is not.
    ///
    /// Default value: `8` (paper: `1`).
    pub first_area_samples: usize,
    /// Plane normals from the geodesic circles around the feature point at the tip, where the
    /// path's own direction is wrong (see [`CircleNormals`] for what, why and where its effect
    /// is measured). Needs the feature's distance field
    /// ([`Marcher::march_points_in_field`]); without one the option does nothing.
    ///
    /// Default value: `Some(CircleNormals::DEFAULT)` (paper: `None`, normals from the path, eq. 2).
    pub circle_normals: Option<CircleNormals>,
    /// The boundary read from the march's whole profile ([`crate::profile`]): the width of
    /// the sections at several phases of the step, and its most persistent neck or jump above
    /// [`ProfileOptions::threshold`], past the tip and before the widest section. Where there
    /// is one, its section is the boundary (replacing the nearest of the march's samples),
    /// whatever the other rules found; where there is none, theirs stands.
    ///
    /// Default value: `None` in both presets (measured and not taken: `docs/tuning-log.md`,
    /// "The profile read as a whole").
    pub profile: Option<ProfileOptions>,
}

impl MarchOptions {
    /// The paper's values (§3.3–3.5, §4).
    pub const PAPER: Self = Self {
        step_factor: 0.25,
        normal_t: 3,
        normal_mode: NormalMode::Centered,
        boundary: BoundaryOptions::PAPER,
        max_first_area: 0.03,
        first_area_samples: 1,
        circle_normals: None,
        profile: None,
    };
    /// The recommended values: the paper's, with backward plane normals, the boundary
    /// options' [`BoundaryOptions::DEFAULT`], the first-area rule on the smallest of the
    /// first 8 sections with the limit 0.05, and circle normals at blunt tips.
    pub const DEFAULT: Self = Self {
        normal_mode: NormalMode::Backward,
        boundary: BoundaryOptions::DEFAULT,
        first_area_samples: 8,
        max_first_area: 0.05,
        circle_normals: Some(CircleNormals::DEFAULT),
        ..Self::PAPER
    };

    /// The path sampling step on a mesh of total area `mesh_area`:
    /// `step_factor * sqrt(0.005 * mesh_area)` (§4).
    pub fn step(&self, mesh_area: f64) -> f64 {
        marching_step(self.step_factor, mesh_area)
    }

    /// Sets [`Self::normal_mode`].
    pub const fn with_normal_mode(mut self, m: NormalMode) -> Self {
        self.normal_mode = m;
        self
    }
    /// Sets [`Self::boundary`].
    pub const fn with_boundary(mut self, b: BoundaryOptions) -> Self {
        self.boundary = b;
        self
    }
    /// Sets [`Self::circle_normals`].
    pub const fn with_circle_normals(mut self, c: Option<CircleNormals>) -> Self {
        self.circle_normals = c;
        self
    }
    /// Sets [`Self::profile`].
    pub const fn with_profile(mut self, p: Option<ProfileOptions>) -> Self {
        self.profile = p;
        self
    }
    /// Sets [`Self::max_first_area`].
    pub const fn with_max_first_area(mut self, f: f64) -> Self {
        self.max_first_area = f;
        self
    }
}

impl Default for MarchOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Plane normals perpendicular to the part's axis at a blunt tip ([`MarchOptions::circle_normals`]).
///
/// **Why.** Eq. (2) takes `n_k` from the marching path. At a flat or round tip (the end of a
/// cylinder, the top of a head, the face of a box) the geodesic path starts tangent to the
/// surface and runs across the tip, so the first planes contain the part's axis and slice the
/// whole part lengthwise: the first sections are huge although a salient part is there, and
/// the first-area rule (§4) skips the feature point.
///
/// **What.** Around a tip, the geodesic circles of the feature point (level sets of its
/// distance field) are rings around the part, so the normal of the ring through `p_k` is the
/// part's axis there: Newell's normal (the vector area `1/2 ∮ x × dx`) of the level-set loop
/// through `p_k`'s face, turned away from the feature point (by the orientation of the faces
/// and the sign of the mesh's volume). On a flat cap the loop lies in the cap and its normal is
/// the cap's; on a round tip the loops are the parallels of the dome; at a box corner it is
/// the corner's diagonal. From the first sample on, both planes through `p_k` are cut: the
/// circle's plane is used as long as the path's section is more than
/// [`Self::switch_ratio`] times larger (the path plane still cuts the tip lengthwise); at the
/// first sample where it is not, the march switches to path normals for good. The switch
/// happens where both sections are alike, so it does not create a jump in the areas.
/// Past the tip the path normals are kept on purpose: near the part's base the geodesic
/// circles spread onto the body and lean, and planes following them cut glancing, small
/// sections that hide the jump.
///
/// The boundary is searched from [`Self::guard`] sections after the tip region at the
/// earliest: inside it the sections are the growing sections of the tip itself, whose
/// relative growth exceeds `T_c` at a pointed or dome-shaped end.
///
/// **Where.** By default ([`Self::only_if_skipped`]) only a march that path normals would skip
/// by the first-area rule is redone with circle normals, so every march that already works is
/// left as it was. Used on every march, circle normals also change marches from pointed tips,
/// where the path planes were right: the smaller, correct tip sections grow faster relative
/// to their mean, and near a thin part's base (a bird's leg) the circle planes sometimes never
/// hand over to the path and hide the jump; the benchmark error is then a little worse than
/// with the fallback alone.
///
/// **Measured**: `circle-normals` in the leave-one-out table of `docs/results.md` (`cargo
/// xtask ablate`) gives what switching the option off costs now; how it was chosen is in
/// `docs/tuning-log.md` ("Marching planes: circle normals at blunt tips").
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct CircleNormals {
    /// The tip region ends at the first sample whose path-normal section is at most this many
    /// times the circle-normal section.
    ///
    /// Default value: `1.5`.
    pub switch_ratio: f64,
    /// The first boundary tested is at least this many sections after the tip region.
    ///
    /// Default value: `2`.
    pub guard: usize,
    /// Use circle normals only where the march with path normals is skipped by the first-area
    /// rule ([`Skip::FirstAreaTooLarge`]): the feature point is marched again with them. With
    /// `false`, every march with a distance field uses them from its first sample.
    ///
    /// Default value: `true` (measured better, see `docs/tuning-log.md`).
    pub only_if_skipped: bool,
}

impl CircleNormals {
    /// The recommended values (`switch_ratio = 1.5`, `guard = 2`, `only_if_skipped`).
    pub const DEFAULT: Self = Self {
        switch_ratio: 1.5,
        guard: 2,
        only_if_skipped: true,
    };
}

impl Default for CircleNormals {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// The marching step of the paper's §4 on a mesh of total area `mesh_area`:
/// `step_factor * sqrt(0.005 * mesh_area)` (`step_factor` 0.25 in the paper). Every march of the
/// workspace takes its step from here ([`MarchOptions::step`], the axis marches).
pub fn marching_step(step_factor: f64, mesh_area: f64) -> f64 {
    step_factor * (0.005 * mesh_area).sqrt()
}
