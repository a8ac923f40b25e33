//! A march's profile read as a whole: the width of the cross-section as a function of the arc
//! length along the path, sampled at several phases of the step, and its persistent features
//! (issue 34, items 1 and 2).
//!
//! **The profile** ([`Profile`], [`Marcher::profile`]). The march's own planes stand every
//! step from the feature point; [`ProfileOptions::phases`] planes per step are cut instead,
//! at the march's points and at the fractions `1/phases, 2/phases, ...` of the way to the next
//! one (normals interpolated between the two), so that a feature between two of the march's
//! planes is seen wherever the first plane stands. The width of a section is `sqrt(area)`
//! for a closed contour and the contour's length for an open one (a mesh with a boundary, a
//! flat outline), where the area means nothing.
//!
//! **Where it has settled** ([`settled`]). Near the tip the width grows from zero whatever the
//! part; the profile is read from the first sample whose arc length is at least
//! [`ProfileOptions::settle`] times its width (past a round tip's dome), and up to its
//! widest sample (the body the part stands on: its cut is before it).
//!
//! **Necks** ([`necks`]): the interior local minima of the width, each paired as in 1-D
//! persistence with the lower of the two maxima around it (on each side, the widest sample
//! before the width drops below the minimum's again, or before the end); the persistence is
//! that maximum over the minimum's width. A small change of the widths moves a minimum's
//! persistence a little, so no highly persistent neck comes or goes with noise.
//!
//! **Jumps** ([`jumps`]): at sample `i` of width `w`, the width at a distance `window * w`
//! further along, over the width the part would have there by its own taper (extrapolated
//! linearly from the same distance behind, or from the tip when it is nearer; never below
//! `w`). A cone keeps a ratio of 1 by this discount; a limb meeting the body gives the ratio of their widths. The jumps are the
//! local maxima of that ratio; the distance is measured in the part's own width, not in
//! sections, so the ratio does not depend on the sampling step.
//!
//! [`features`] returns both kinds up to the first jump above the threshold (past it the
//! sections are the body's), [`best`] the most persistent one above
//! [`ProfileOptions::threshold`]: with [`crate::MarchOptions::profile`] the march's boundary is
//! that candidate's section ([`Marcher`] replaces the nearest of its samples by it).

use crate::march::{Marcher, Sample, locate};
use crate::section::{CrossSection, Plane};

/// Options of the profile and its features.
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct ProfileOptions {
    /// Planes per step of the march (the march's own and `phases - 1` between each two).
    ///
    /// Default value: `4`.
    pub phases: usize,
    /// The profile is read from the first sample whose arc length from the path's start is at
    /// least this many times its width.
    ///
    /// Default value: `0.5`.
    pub settle: f64,
    /// The distance of a jump, in the width at its start.
    ///
    /// Default value: `0.5`.
    pub window: f64,
    /// A feature is a boundary candidate when its persistence (a ratio of widths) is above
    /// this.
    ///
    /// Default value: `1.5`.
    pub threshold: f64,
}

impl ProfileOptions {
    /// The values above.
    pub const DEFAULT: Self = Self {
        phases: 4,
        settle: 0.5,
        window: 0.5,
        threshold: 1.5,
    };
}

impl Default for ProfileOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// What a feature of the profile is.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A local minimum of the width between two wider stretches.
    Neck,
    /// The width grows by a large factor over a distance measured in the part's width.
    Jump,
}

/// A persistent feature of a profile.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Feature {
    /// Neck or jump.
    pub kind: Kind,
    /// Its sample in the profile (the minimum of a neck, the narrow end of a jump).
    pub index: usize,
    /// Its arc length.
    pub s: f64,
    /// Its persistence: the ratio of the paired maximum's width to the neck's, or the jump's
    /// discounted growth factor.
    pub persistence: f64,
}

/// The dense profile of one march.
#[derive(Clone, Debug, PartialEq)]
pub struct Profile {
    /// The arc length of each sample from the first point of the march, ascending.
    pub s: Vec<f64>,
    /// The width of each sample's section (NaN without a section).
    pub width: Vec<f64>,
    /// The samples (planes and sections), parallel to [`Self::s`].
    pub samples: Vec<Sample>,
    /// For each sample, the index of the march's point it was cut at or after.
    pub of_point: Vec<usize>,
    /// The march's step (the arc length between its first two points; 0 with fewer).
    pub step: f64,
    /// For each sample, its phase: `0` at the march's own point, `j` at `j / phases` of the
    /// way to the next.
    pub phase: Vec<usize>,
}

/// The width of a section: `sqrt(area)` when closed, the contour's length when open.
pub fn width(section: &CrossSection) -> f64 {
    if section.closed {
        section.area.max(0.0).sqrt()
    } else {
        section
            .points
            .windows(2)
            .map(|w| (w[1] - w[0]).length())
            .sum()
    }
}

/// The first sample (of finite, positive width) whose arc length is at least `settle` times
/// its width and at least `min_arc` (one step of the march: nearer the tip the sections are
/// the tessellation's more than the part's).
pub fn settled(s: &[f64], width: &[f64], settle: f64, min_arc: f64) -> Option<usize> {
    (0..s.len()).find(|&i| {
        let arc = s[i] - s[0];
        width[i].is_finite() && width[i] > 0.0 && arc >= min_arc && arc >= settle * width[i]
    })
}

/// The widest sample at or after `from` (the first of equals); `None` if none is finite.
fn widest(width: &[f64], from: usize) -> Option<usize> {
    (from..width.len())
        .filter(|&i| width[i].is_finite())
        .fold(None, |best: Option<usize>, i| match best {
            Some(b) if width[b] >= width[i] => Some(b),
            _ => Some(i),
        })
}

/// The necks of `width[from..=to]` (non-finite widths skipped): every interior local minimum
/// (the first sample of a flat minimum) with its persistence, the lower of the two maxima
/// around it over its width (see the module docs). Ascending index.
pub fn necks(s: &[f64], width: &[f64], from: usize, to: usize) -> Vec<Feature> {
    let idx: Vec<usize> = (from..=to.min(width.len().saturating_sub(1)))
        .filter(|&i| width[i].is_finite())
        .collect();
    let w: Vec<f64> = idx.iter().map(|&i| width[i]).collect();
    let n = w.len();
    let mut out = Vec::new();
    let mut j = 1;
    while j + 1 < n {
        // A flat run of equal widths counts as one sample.
        let mut end = j;
        while end + 1 < n && w[end + 1] == w[j] {
            end += 1;
        }
        if end + 1 < n && w[j - 1] > w[j] && w[end + 1] > w[j] && w[j] > 0.0 {
            let side = |range: &mut dyn Iterator<Item = usize>| {
                let mut hi = w[j];
                for k in range {
                    if w[k] < w[j] {
                        break;
                    }
                    hi = hi.max(w[k]);
                }
                hi
            };
            let left = side(&mut (0..j).rev());
            let right = side(&mut (end + 1..n));
            out.push(Feature {
                kind: Kind::Neck,
                index: idx[j],
                s: s[idx[j]],
                persistence: left.min(right) / w[j],
            });
        }
        j = end + 1;
    }
    out
}

/// The width at arc length `at` by linear interpolation between the finite samples around it
/// (clamped to the first and last); NaN without finite samples.
fn width_at(s: &[f64], width: &[f64], at: f64) -> f64 {
    let mut prev: Option<usize> = None;
    for i in 0..s.len() {
        if !width[i].is_finite() {
            continue;
        }
        if s[i] >= at {
            return match prev {
                Some(p) if s[i] > s[p] => {
                    let t = (at - s[p]) / (s[i] - s[p]);
                    width[p] + t * (width[i] - width[p])
                }
                _ => width[i],
            };
        }
        prev = Some(i);
    }
    prev.map_or(f64::NAN, |p| width[p])
}

/// The jump ratio at each sample of `from..=to` (NaN where the width is not finite or zero):
/// the width `window * w` further along over the part's own extrapolated width there, the
/// taper measured over the same distance behind (or back to the profile's start, the tip,
/// when it is nearer: a cone's taper is the same there; see the module docs).
pub fn jump_ratios(s: &[f64], width: &[f64], from: usize, to: usize, window: f64) -> Vec<f64> {
    (from..=to.min(s.len().saturating_sub(1)))
        .map(|i| {
            let w = width[i];
            if !(w.is_finite() && w > 0.0) {
                return f64::NAN;
            }
            let d = window * w;
            let ahead = width_at(s, width, s[i] + d);
            let back = (s[i] - d).max(s[0]);
            let behind = width_at(s, width, back);
            let taper = if s[i] > back {
                (w - behind) / (s[i] - back) * d
            } else {
                0.0
            };
            ahead / (w + taper.max(0.0))
        })
        .collect()
}

/// The jumps of `width[from..=to]`: the local maxima (last of equals: the section nearest
/// the growth) of [`jump_ratios`]
/// above 1, each with its ratio as persistence. Ascending index.
pub fn jumps(s: &[f64], width: &[f64], from: usize, to: usize, window: f64) -> Vec<Feature> {
    let r = jump_ratios(s, width, from, to, window);
    let mut out = Vec::new();
    let n = r.len();
    for j in 0..n {
        let before = (0..j).rev().map(|k| r[k]).find(|v| v.is_finite());
        let after = (j + 1..n).map(|k| r[k]).find(|v| v.is_finite());
        if r[j] > 1.0 && before.is_none_or(|b| r[j] >= b) && after.is_none_or(|a| r[j] > a) {
            out.push(Feature {
                kind: Kind::Jump,
                index: from + j,
                s: s[from + j],
                persistence: r[j],
            });
        }
    }
    out
}

/// The necks and jumps of a profile between where it has settled ([`settled`], at least
/// `min_arc` from the start) and its widest sample, and not past the first jump above
/// [`ProfileOptions::threshold`] (the body), by ascending index (a neck before a jump at the
/// same sample). The necks' persistence is measured over the whole settled profile.
pub fn features(s: &[f64], width: &[f64], min_arc: f64, options: &ProfileOptions) -> Vec<Feature> {
    let Some(from) = settled(s, width, options.settle, min_arc) else {
        return Vec::new();
    };
    let Some(to) = widest(width, from) else {
        return Vec::new();
    };
    let jumps = jumps(s, width, from, to, options.window);
    // Past the first jump above the threshold the sections are the body's: nothing there is
    // a boundary of this part.
    let end = jumps
        .iter()
        .find(|f| f.persistence > options.threshold)
        .map_or(to, |f| f.index);
    let mut all = necks(s, width, from, to);
    all.extend(jumps);
    all.retain(|f| f.index <= end);
    all.sort_by_key(|f| (f.index, f.kind == Kind::Jump));
    all
}

/// The most persistent of `features` above `threshold` (the first of equals).
pub fn best(features: &[Feature], threshold: f64) -> Option<Feature> {
    features.iter().filter(|f| f.persistence > threshold).fold(
        None,
        |b: Option<Feature>, f| match b {
            Some(b) if b.persistence >= f.persistence => Some(b),
            _ => Some(*f),
        },
    )
}

impl Marcher<'_> {
    /// The dense profile of a march: the march's `samples` (its points and normals, in order)
    /// and `phases - 1` planes between each two, at equal fractions of the way, with the
    /// normal interpolated between theirs.
    pub fn profile(&mut self, samples: &[Sample], phases: usize) -> Profile {
        let phases = phases.max(1);
        let mut out = Profile {
            s: Vec::new(),
            width: Vec::new(),
            samples: Vec::new(),
            of_point: Vec::new(),
            phase: Vec::new(),
            step: 0.0,
        };
        let mut arc = 0.0;
        let mut hint = None;
        for (k, a) in samples.iter().enumerate() {
            let push = |out: &mut Profile, s: f64, phase: usize, sample: Sample| {
                out.s.push(s);
                out.width
                    .push(sample.section.as_ref().map_or(f64::NAN, width));
                out.samples.push(sample);
                out.of_point.push(k);
                out.phase.push(phase);
            };
            push(&mut out, arc, 0, a.clone());
            let Some(b) = samples.get(k + 1) else {
                break;
            };
            let step = (b.point - a.point).length();
            if !step.is_finite() {
                continue;
            }
            for j in 1..phases {
                let t = j as f64 / phases as f64;
                let point = a.point.lerp(b.point, t);
                let normal = a
                    .normal
                    .lerp(b.normal, t)
                    .try_normalize()
                    .unwrap_or(a.normal);
                let (face, v) = locate(self.mesh, self.topo, point, hint);
                hint = Some(v);
                let plane = Plane {
                    origin: point,
                    normal,
                };
                let section = self.section_near(&plane, face, v);
                push(
                    &mut out,
                    arc + t * step,
                    j,
                    Sample {
                        point,
                        normal,
                        face,
                        section,
                    },
                );
            }
            if k == 0 {
                out.step = step;
            }
            arc += step;
        }
        out
    }
}

/// Used by the tests: a profile from widths at arc lengths, without a mesh.
#[cfg(test)]
fn arcs(n: usize, h: f64) -> Vec<f64> {
    (0..n).map(|i| i as f64 * h).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_neck_is_paired_with_the_lower_maximum_around_it() {
        // Widths 1, 3, 1.5, 2, 0.5, 4, 4: minima at 1.5 (between 3 and 2) and 0.5 (between the
        // 3 of the left, since nothing on the left is lower, and 4).
        let w = [1.0, 3.0, 1.5, 2.0, 0.5, 4.0, 4.0];
        let s = arcs(w.len(), 1.0);
        let n = necks(&s, &w, 0, w.len() - 1);
        assert_eq!(n.len(), 2, "{n:?}");
        assert_eq!(n[0].index, 2);
        assert!((n[0].persistence - 2.0 / 1.5).abs() < 1e-12);
        assert_eq!(n[1].index, 4);
        assert!((n[1].persistence - 3.0 / 0.5).abs() < 1e-12);
        // The ends are no necks: a profile that only grows or only shrinks has none.
        assert!(necks(&s, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0], 0, 6).is_empty());
        assert!(necks(&s, &[7.0, 6.0, 5.0, 4.0, 3.0, 2.0, 1.0], 0, 6).is_empty());
        // A flat minimum is one neck at its first sample; NaN widths are skipped.
        let flat = [3.0, 1.0, f64::NAN, 1.0, 1.0, 2.0, 2.5];
        let n = necks(&s, &flat, 0, 6);
        assert_eq!(n.len(), 1, "{n:?}");
        assert_eq!((n[0].index, n[0].persistence), (1, 2.5));
    }

    #[test]
    fn noise_moves_persistence_a_little_and_adds_no_persistent_neck() {
        // A neck of ratio 3 on a profile with a 2 % ripple: the neck keeps a persistence near
        // 3, and every other minimum's is below 1.05.
        let s = arcs(200, 0.05);
        let clean: Vec<f64> = s
            .iter()
            .map(|&x| 3.0 - 2.0 * (-(x - 5.0) * (x - 5.0)).exp())
            .collect();
        let noisy: Vec<f64> = clean
            .iter()
            .enumerate()
            .map(|(i, w)| w * (1.0 + 0.02 * ((i * 7919 % 13) as f64 / 6.0 - 1.0)))
            .collect();
        for w in [&clean, &noisy] {
            let n = necks(&s, w, 0, s.len() - 1);
            let b = best(&n, 1.5).unwrap();
            assert!((b.s - 5.0).abs() < 0.2, "{b:?}");
            assert!((b.persistence - 3.0).abs() < 0.15, "{b:?}");
            assert!(
                n.iter().filter(|f| f.persistence > 1.05).count() == 1,
                "{n:?}"
            );
        }
    }

    #[test]
    fn a_step_is_a_jump_and_a_cone_is_not() {
        let s = arcs(100, 0.1);
        // A limb of width 1 meeting a body of width 4 at s = 5.
        let step: Vec<f64> = s.iter().map(|&x| if x < 5.0 { 1.0 } else { 4.0 }).collect();
        let j = jumps(&s, &step, 5, 99, 0.5);
        let b = best(&j, 1.5).unwrap();
        assert!((b.s - 5.0).abs() <= 0.5, "{b:?}");
        assert!((b.persistence - 4.0).abs() < 1e-9, "{b:?}");
        // A cone (width proportional to s) has no jump above 1.01 once settled.
        let cone: Vec<f64> = s.iter().map(|&x| 0.3 * x).collect();
        let from = settled(&s, &cone, 0.5, 0.0).unwrap();
        let r = jump_ratios(&s, &cone, from, 99, 0.5);
        assert!(
            r.iter().filter(|v| v.is_finite()).all(|&v| v < 1.01),
            "{r:?}"
        );
        // Without the taper discount the cone would grow by 1.15 over half its width.
        assert!(best(&features(&s, &cone, 0.0, &ProfileOptions::DEFAULT), 1.05).is_none());
    }

    #[test]
    fn reading_starts_where_the_tip_has_settled_and_ends_at_the_widest() {
        // A dome of radius 1 (width sqrt(pi (2 r x - x^2))), then a cylinder, then a body.
        let s = arcs(80, 0.05);
        let w: Vec<f64> = s
            .iter()
            .map(|&x| {
                let r = 1.0f64;
                if x < r {
                    (std::f64::consts::PI * (2.0 * r * x - x * x)).sqrt()
                } else if x < 3.0 {
                    std::f64::consts::PI.sqrt()
                } else {
                    3.0 * std::f64::consts::PI.sqrt()
                }
            })
            .collect();
        let from = settled(&s, &w, 0.5, 0.0).unwrap();
        assert_eq!(settled(&s, &w, 0.5, 2.0).map(|i| s[i]), Some(2.0));
        assert!(s[from] > 0.5 && s[from] < 1.0, "settled at {}", s[from]);
        let f = features(&s, &w, 0.0, &ProfileOptions::DEFAULT);
        let b = best(&f, 1.5).unwrap();
        assert_eq!(b.kind, Kind::Jump);
        assert!((b.s - 3.0).abs() < 0.6, "{b:?}");
        // Nothing after the widest sample is read: a neck there is no candidate.
        let mut w2 = w.clone();
        w2.extend([2.0, 1.0, 2.0, 1.5]);
        let s2 = arcs(w2.len(), 0.05);
        let f2 = features(&s2, &w2, 0.0, &ProfileOptions::DEFAULT);
        assert!(f2.iter().all(|f| f.s <= s2[79]), "{f2:?}");
    }

    /// A closed surface of revolution about the z axis: radius `r(t)` at `z = len - t` for
    /// `t` in `0..=len` (`r` zero at both ends, closed there by a point), `rings` rings of
    /// `seg` vertices.
    fn revolution(r: &dyn Fn(f64) -> f64, len: f64, rings: usize, seg: usize) -> TriMesh {
        use std::f64::consts::TAU;
        let mut p = vec![DVec3::new(0.0, 0.0, len)];
        for k in 1..rings {
            let t = len * k as f64 / rings as f64;
            for i in 0..seg {
                let a = TAU * i as f64 / seg as f64;
                p.push(DVec3::new(r(t) * a.cos(), r(t) * a.sin(), len - t));
            }
        }
        let bottom = p.len() as u32;
        p.push(DVec3::ZERO);
        let id = |k: usize, i: usize| (1 + k * seg + i % seg) as u32;
        let mut f = Vec::new();
        for i in 0..seg {
            f.push([0, id(0, i), id(0, i + 1)]);
            f.push([bottom, id(rings - 2, i + 1), id(rings - 2, i)]);
        }
        for k in 0..rings - 2 {
            for i in 0..seg {
                f.push([id(k, i), id(k + 1, i), id(k + 1, i + 1)]);
                f.push([id(k, i), id(k + 1, i + 1), id(k, i + 1)]);
            }
        }
        TriMesh::new(p, f).unwrap()
    }

    /// A fish seen from its tail: a tail lobe of radius 1.2, a peduncle of radius 0.35 at
    /// `t = 2.5`, a body of radius 2 from `t = 4.5`, a round nose.
    fn fish(t: f64) -> f64 {
        let ease = |x: f64| (1.0 - (std::f64::consts::PI * x.clamp(0.0, 1.0)).cos()) / 2.0;
        match t {
            t if t <= 1.4 => 1.2 * (std::f64::consts::FRAC_PI_2 * t / 1.4).sin(),
            t if t <= 2.5 => 1.2 - 0.85 * ease((t - 1.4) / 1.1),
            t if t <= 4.5 => 0.35 + 1.65 * ease((t - 2.5) / 2.0),
            t if t <= 9.0 => 2.0,
            t => 2.0 * (1.0 - (t - 9.0).powi(2)).max(0.0).sqrt(),
        }
    }

    /// A limb with a cone tip (radius 0.5 t for the first unit), a cylinder of radius 0.5 to
    /// `t = 5`, flaring into a body of radius 2 by `t = 5.5`, a round end.
    fn limb(t: f64) -> f64 {
        let ease = |x: f64| (1.0 - (std::f64::consts::PI * x.clamp(0.0, 1.0)).cos()) / 2.0;
        match t {
            t if t <= 1.0 => 0.5 * t,
            t if t <= 5.0 => 0.5,
            t if t <= 9.0 => 0.5 + 1.5 * ease((t - 5.0) / 0.5),
            t => 2.0 * (1.0 - (t - 9.0).powi(2)).max(0.0).sqrt(),
        }
    }

    /// The march's points down the side of a [`revolution`] from its tip (`x = r(t)`,
    /// `y = 0`), every `step` of arc length from `offset` on.
    fn side_points(r: &dyn Fn(f64) -> f64, len: f64, offset: f64, step: f64) -> Vec<DVec3> {
        let n = 4000;
        let line: Vec<DVec3> = (0..=n)
            .map(|k| {
                let t = len * k as f64 / n as f64;
                DVec3::new(r(t), 0.0, len - t)
            })
            .collect();
        // Cut the polyline at arc length `offset`, then resample.
        let mut acc = 0.0;
        let mut start = vec![line[0]];
        for w in line.windows(2) {
            let l = (w[1] - w[0]).length();
            if acc + l >= offset {
                let t = if l > 0.0 { (offset - acc) / l } else { 0.0 };
                start = vec![w[0].lerp(w[1], t.max(0.0))];
                start.extend(line.iter().skip_while(|p| p.z >= w[1].z + 1e-12).copied());
                break;
            }
            acc += l;
        }
        crate::path::resample(&start, step)
    }

    /// The boundary's `t` (distance from the tip along the axis) and the step, marching
    /// `r`'s surface with the profile on, the first plane `phase` of a step from the tip.
    fn cut_at(mesh: &TriMesh, r: &dyn Fn(f64) -> f64, phase: f64) -> (Option<f64>, f64) {
        let topo = Topology::new(mesh).unwrap();
        let opts = crate::MarchOptions::DEFAULT.with_profile(Some(ProfileOptions::DEFAULT));
        let mut m = Marcher::new(mesh, &topo, opts);
        let step = m.step();
        let pts = side_points(r, 10.0, phase * step, step);
        let res = m.march_points(&pts, false);
        (res.boundary_sample().map(|s| 10.0 - s.point.z), step)
    }

    use meshseg_mesh_core::{DVec3, Topology, TriMesh};

    #[test]
    fn a_fish_is_cut_at_its_peduncle_wherever_the_first_plane_stands() {
        let mesh = revolution(&fish, 10.0, 200, 48);
        let (t0, step) = cut_at(&mesh, &fish, 0.0);
        let t0 = t0.expect("a cut");
        // In the peduncle: its radius is 0.35, the lobe's 1.2, the body's 2. Backward plane
        // normals lean on the way in, so the narrowest plane stands a little past t = 2.5.
        assert!(fish(t0) < 0.5 && t0 > 2.0, "cut at t = {t0}, step {step}");
        for phase in [0.25, 0.5, 0.75] {
            let t = cut_at(&mesh, &fish, phase).0.expect("a cut");
            assert!((t - t0).abs() < step, "phase {phase}: {t} against {t0}");
        }
    }

    #[test]
    fn a_cone_tipped_limb_is_cut_at_its_base_not_at_its_tip() {
        let mesh = revolution(&limb, 10.0, 200, 48);
        let (t0, step) = cut_at(&mesh, &limb, 0.0);
        let t0 = t0.expect("a cut");
        assert!(t0 > 4.0 && t0 < 5.0 + step, "cut at t = {t0}, step {step}");
        for phase in [0.25, 0.5, 0.75] {
            let t = cut_at(&mesh, &limb, phase).0.expect("a cut");
            assert!((t - t0).abs() < step, "phase {phase}: {t} against {t0}");
        }
        // The profile's features: none at the tip, whatever the phase.
        let topo = Topology::new(&mesh).unwrap();
        let mut m = Marcher::new(&mesh, &topo, crate::MarchOptions::DEFAULT);
        let pts = side_points(&limb, 10.0, 0.0, step);
        let march = m.march_points(&pts, false);
        let prof = m.profile(&march.samples, 4);
        let f = features(&prof.s, &prof.width, prof.step, &ProfileOptions::DEFAULT);
        let tip: Vec<&Feature> = f
            .iter()
            .filter(|f| f.persistence > 1.2 && 10.0 - prof.samples[f.index].point.z < 2.0)
            .collect();
        assert!(tip.is_empty(), "{tip:?}");
    }
}
