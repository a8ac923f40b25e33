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

use meshseg_mesh_core::{Topology, TriMesh, VertexId};

use crate::boundary::{BoundaryOptions, Neck, growth_boundary, neck_boundary};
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
    let areas = march.areas();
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
        let Some(cut) = cut_at(mesh, topo, march, src, k) else {
            continue;
        };
        if holds(topo, target, &cut.part) {
            break;
        }
        if cut.part.area > prev_area {
            prev_area = cut.part.area;
            out.push(cut);
        }
    }
    tracing::trace!(parts = out.len(), "outer parts");
    out
}

/// Everything on `src`'s side of section `k` of `march` (`None` where it has no section).
fn cut_at(
    mesh: &TriMesh,
    topo: &Topology,
    march: &March,
    src: VertexId,
    k: usize,
) -> Option<OuterCut> {
    let s = &march.samples[k];
    let section = s.section.as_ref()?;
    let part = cut_part(
        mesh,
        topo,
        src,
        &[Cut {
            plane: s.plane(),
            section,
        }],
    );
    Some(OuterCut {
        boundary: k,
        section_area: section.area,
        section_compactness: section.compactness(),
        part,
    })
}

/// Whether `part` holds a face of vertex `target` (the cut has crossed the body).
fn holds(topo: &Topology, target: VertexId, part: &Part) -> bool {
    topo.vertex_faces(target)
        .iter()
        .any(|&f| part.mask[f as usize])
}

/// Options of [`neck_cuts`].
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct NeckCandidates {
    /// Up to this many neck candidates along one march.
    ///
    /// Default value: `0`, none, as in [`NeckCandidates::PAPER`] (why: `docs/tuning-log.md`);
    /// [`NeckCandidates::THREE`] has them.
    pub max_cuts: usize,
    /// A section is a neck candidate when the widest section on each side of it (between the
    /// march's last cut and it, and from it to the march's end) is at least this many times
    /// its area.
    ///
    /// Default value: `1.25`.
    pub min_ratio: f64,
}

impl NeckCandidates {
    /// The paper's: none.
    pub const PAPER: Self = Self {
        max_cuts: 0,
        min_ratio: 1.25,
    };
    /// The recommended values: none (see [`NeckCandidates::max_cuts`]).
    pub const DEFAULT: Self = Self {
        max_cuts: 0,
        min_ratio: 1.25,
    };
    /// Up to three necks a march, at least 1.25 times narrower than each side.
    pub const THREE: Self = Self {
        max_cuts: 3,
        min_ratio: 1.25,
    };
}

impl Default for NeckCandidates {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// A neck candidate of a march ([`neck_cuts`]): a cut the labelling may take, with its
/// salience.
#[derive(Clone, Debug, PartialEq)]
pub struct NeckCut {
    /// The cut: its section index, the part on the feature point's side, its section.
    pub cut: OuterCut,
    /// How much the section narrows: the smaller of the widest sections on its two sides,
    /// over its area (at least [`NeckCandidates::min_ratio`]).
    pub ratio: f64,
}

/// The necks of `areas` past section `from`: each local minimum `k > from + 1` (on a plateau
/// of sections within 1 % of it, the last of them) whose area is at least `min_ratio` times
/// smaller than the widest section on each side (`from..k` and `k..`), as `(k, ratio)`, in
/// section order. Missing sections (not finite, or 0) are skipped.
pub fn profile_necks(areas: &[f64], from: usize, min_ratio: f64) -> Vec<(usize, f64)> {
    let n = areas.len();
    let ok = |a: f64| a.is_finite() && a > 0.0;
    let mut right_max = vec![0.0f64; n + 1];
    for k in (0..n).rev() {
        right_max[k] = right_max[k + 1].max(if ok(areas[k]) { areas[k] } else { 0.0 });
    }
    let mut out = Vec::new();
    let mut left = 0.0f64;
    let mut k = from;
    while k < n {
        let a = areas[k];
        if !ok(a) {
            k += 1;
            continue;
        }
        if k > from + 1
            && k + 1 < n
            && ok(areas[k - 1])
            && ok(areas[k + 1])
            && a <= areas[k - 1]
            && a <= areas[k + 1]
        {
            let mut end = k;
            while end + 2 < n && ok(areas[end + 1]) && areas[end + 1] <= a * 1.01 {
                end += 1;
            }
            let ratio = left.min(right_max[end + 1]) / a;
            if ratio >= min_ratio {
                out.push((end, ratio));
            }
            left = left.max(a);
            k = end + 1;
            continue;
        }
        left = left.max(a);
        k += 1;
    }
    out
}

/// The neck candidates of `march` past its last cut `after` (its boundary, or the last of its
/// outer parts): the cuts at [`profile_necks`] of its areas, nearest first, each cut like an
/// outer part (everything on the feature point's side, `src`), up to
/// [`NeckCandidates::max_cuts`]; a cut that holds `target` or is larger than `max_area` ends
/// the search (the march has crossed the body). They are not parts of the automatic labelling: the part tree offers
/// them above it.
#[allow(clippy::too_many_arguments)] // As outer_parts: the march, its ends, its last cut, the bound.
pub fn neck_cuts(
    mesh: &TriMesh,
    topo: &Topology,
    march: &March,
    src: VertexId,
    target: VertexId,
    after: usize,
    max_area: f64,
    options: &NeckCandidates,
) -> Vec<NeckCut> {
    let mut out = Vec::new();
    if options.max_cuts == 0 {
        return out;
    }
    for (k, ratio) in profile_necks(&march.areas(), after, options.min_ratio) {
        if out.len() >= options.max_cuts {
            break;
        }
        let Some(cut) = cut_at(mesh, topo, march, src, k) else {
            continue;
        };
        if cut.part.area > max_area || holds(topo, target, &cut.part) {
            break;
        }
        out.push(NeckCut { cut, ratio });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_neck_is_narrower_than_the_widest_section_on_each_side() {
        // A fish's tail from a lobe's tip: the lobes (up to 16.6), the peduncle (12.6), the
        // body (77). The cut at the lobes' join is section 1 (`from`).
        let a = [
            5.8, 14.1, 15.9, 16.5, 16.6, 12.6, 20.0, 40.0, 77.0, 60.0, 10.0,
        ];
        let necks = profile_necks(&a, 1, 1.25);
        assert_eq!(necks.len(), 1);
        assert_eq!(necks[0].0, 5);
        assert!((necks[0].1 - 16.6 / 12.6).abs() < 1e-12);
        // Not narrow enough for a larger ratio.
        assert!(profile_necks(&a, 1, 1.4).is_empty());
        // A profile that only widens has no neck; nor has an empty one.
        assert!(profile_necks(&[1.0, 2.0, 3.0, 4.0, 5.0], 0, 1.1).is_empty());
        assert!(profile_necks(&[], 0, 1.1).is_empty());
    }

    #[test]
    fn a_plateau_neck_is_cut_at_its_last_section_and_gaps_are_skipped() {
        let a = [1.0, 4.0, 2.0, 2.01, 2.0, 8.0, f64::NAN, 3.0, 9.0, 1.0];
        let necks: Vec<usize> = profile_necks(&a, 0, 1.25)
            .into_iter()
            .map(|n| n.0)
            .collect();
        // The plateau 2.0, 2.01, 2.0 (within 1 %) is one neck, cut at its last section; 3.0
        // lies between 8.0 and 9.0 across a missing section, which is skipped.
        assert_eq!(necks, vec![4]);
        let with_gap = [1.0, 4.0, 2.0, 8.0, 3.0, 9.0, 1.0];
        assert_eq!(profile_necks(&with_gap, 0, 1.25).len(), 2);
    }
}
