//! What a march returns: its samples (planes and sections), the ratios `R_k`, the boundary
//! or why there is none.

use meshseg_mesh_core::{DVec3, FaceId};

use crate::section::{CrossSection, Plane};

#[cfg(doc)]
use super::MarchOptions;

/// One marching plane and its cross-section.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// `p_k`, the path point.
    pub point: DVec3,
    /// `n_k`, the plane normal (unit, pointing along the path).
    pub normal: DVec3,
    /// The face `p_k` lies on (the nearest face); `None` when no face near `p_k` has a
    /// distance to it (a NaN point, or only degenerate faces around the nearest vertex).
    pub face: Option<FaceId>,
    /// The cross-section traced from that face (or a crossed face next to it); `None` when no
    /// face near `p_k` is crossed by the plane.
    pub section: Option<CrossSection>,
}

impl Sample {
    /// The marching plane of this sample.
    pub fn plane(&self) -> Plane {
        Plane {
            origin: self.point,
            normal: self.normal,
        }
    }

    /// The section's area, NaN when there is no section.
    pub fn area(&self) -> f64 {
        self.section.as_ref().map_or(f64::NAN, |s| s.area)
    }
}

/// Why a march found no boundary to cut at.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Skip {
    /// The first cross-section is larger than [`MarchOptions::max_first_area`] of the mesh area.
    FirstAreaTooLarge,
    /// No `R_k` exceeded the threshold along the whole path.
    NoBoundary,
    /// The path has fewer than three samples (too short to march).
    PathTooShort,
}

impl Skip {
    /// A short lowercase name (`"first-area-too-large"`, ...), used in reports.
    pub fn name(self) -> &'static str {
        match self {
            Skip::FirstAreaTooLarge => "first-area-too-large",
            Skip::NoBoundary => "no-boundary",
            Skip::PathTooShort => "path-too-short",
        }
    }
}

/// The result of marching one path.
#[derive(Clone, Debug, PartialEq)]
pub struct March {
    /// The planes and sections, from the feature point on.
    pub samples: Vec<Sample>,
    /// `R_k` for each sample (see [`crate::boundary::ratios`]).
    pub ratios: Vec<Option<f64>>,
    /// The boundary sample: the first `k` with `R_k > T_c` (and a section to cut along).
    pub boundary: Option<usize>,
    /// Why there is no boundary, if there is none.
    pub skipped: Option<Skip>,
}

impl March {
    /// The section areas (NaN where there is no section).
    pub fn areas(&self) -> Vec<f64> {
        self.samples.iter().map(Sample::area).collect()
    }

    /// The boundary's sample, if there is one.
    pub fn boundary_sample(&self) -> Option<&Sample> {
        self.boundary.map(|k| &self.samples[k])
    }
}
