//! Outer parts: the next boundaries along a march past its first cut.
//!
//! Not in the paper, which cuts once per feature point. Along a limb people cut several
//! times (a hand, then the forearm, then the upper arm): after the first boundary the same
//! march goes on into the body and meets the next widening. [`outer_parts`] searches the
//! march's areas past the last boundary for the next one, by the boundary options' growth
//! rule ([`crate::Growth`], the same one the first boundary uses; none when it is off) and by
//! [`OuterOptions::neck`], the earliest of the two, and cuts everything on the feature
//! point's side of it. Such a part holds the first part (the labelling keeps the first part's
//! faces for it, see `part-labels`); it is kept only if it is larger than the previous one,
//! and the search stops at the first cut that holds the march's target (the march has crossed
//! the body) or after [`OuterOptions::max_parts`] parts.

use mesh_core::{Topology, TriMesh, VertexId};

use crate::boundary::{BoundaryOptions, Neck, growth_boundary, median3, neck_boundary};
use crate::cut::{Cut, Part, cut_part};
use crate::march::March;

/// Options of [`outer_parts`].
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct OuterOptions {
    /// Up to this many outer parts along one march.
    ///
    /// Default value: `4` (in [`OuterOptions::PAPER`]: `0`, no outer parts).
    pub max_parts: usize,
    /// Outer parts are also cut at a neck when one comes before the next growth boundary: a
    /// fish's tail narrows to the peduncle before the body widens smoothly, without a jump.
    ///
    /// Default value: `Some(`[`Neck::OUTER`]`)`: `window` 8, `before` 1.5, `after` 2.5, `flat`
    /// 0.01 (a shorter window than the first boundary's neck: the next widening past a cut is
    /// near) (in [`OuterOptions::PAPER`]: `None`).
    pub neck: Option<Neck>,
}

impl OuterOptions {
    /// The paper's: no outer parts.
    pub const PAPER: Self = Self {
        max_parts: 0,
        neck: None,
    };
    /// The recommended values.
    pub const DEFAULT: Self = Self {
        max_parts: 4,
        neck: Some(Neck::OUTER),
    };
}

impl Default for OuterOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// A part cut at a later boundary of a march.
#[derive(Clone, Debug, PartialEq)]
pub struct OuterCut {
    /// The section index of its boundary on the march.
    pub boundary: usize,
    /// Everything on the feature point's side of that boundary.
    pub part: Part,
    /// The area of the boundary's cross-section.
    pub section_area: f64,
    /// The isoperimetric quotient of the boundary's cross-section.
    pub section_compactness: f64,
}

/// The outer parts of `march` (see the module docs): `src` is the feature point, `target`
/// the vertex the march leads to, `inner_area` the area of the part cut at the march's first
/// boundary, `boundary` the options the march was detected with.
#[allow(clippy::too_many_arguments)]
pub fn outer_parts(
    mesh: &TriMesh,
    topo: &Topology,
    march: &March,
    src: VertexId,
    target: VertexId,
    inner_area: f64,
    boundary: &BoundaryOptions,
    options: &OuterOptions,
) -> Vec<OuterCut> {
    let mut out: Vec<OuterCut> = Vec::new();
    let Some(mut b) = march.boundary else {
        return out;
    };
    let areas = if boundary.median {
        median3(&march.areas())
    } else {
        march.areas()
    };
    let mut prev_area = inner_area;
    while out.len() < options.max_parts {
        // The growth base (the `t + 1` sections before k) must lie past the last jump.
        let g = boundary
            .growth
            .as_ref()
            .and_then(|growth| growth_boundary(&areas, boundary.t, b + boundary.t + 2, growth));
        let n = options
            .neck
            .as_ref()
            .and_then(|neck| neck_boundary(&areas, b + 2, neck));
        let Some(k) = g.into_iter().chain(n).min() else {
            break;
        };
        b = k;
        let s = &march.samples[k];
        let Some(section) = s.section.as_ref() else {
            continue;
        };
        let part = cut_part(
            mesh,
            topo,
            src,
            &[Cut {
                plane: s.plane(),
                section,
            }],
        );
        let holds_target = topo
            .vertex_faces(target)
            .iter()
            .any(|&f| part.mask[f as usize]);
        if holds_target {
            break;
        }
        if part.area > prev_area {
            prev_area = part.area;
            out.push(OuterCut {
                boundary: k,
                section_area: section.area,
                section_compactness: section.compactness(),
                part,
            });
        }
    }
    tracing::trace!(parts = out.len(), "outer parts");
    out
}
