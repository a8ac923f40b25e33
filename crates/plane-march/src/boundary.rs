//! Boundary detection (paper §3.5, eq. 3).
//!
//! ## Reading of eq. (3)
//! As printed, eq. (3) divides the mean of the previous areas by the jump `a_{k+1} - a_k`,
//! which exceeds 1 almost everywhere along a thin part and contradicts the text ("a large
//! increase of the area") and Fig. 6. The reading implemented here swaps numerator and
//! denominator:
//!
//! ```text
//! R_k = (a_{k+1} - a_k) / mean(a_{max(0, k-t)} ..= a_k)
//! ```
//!
//! so that for `k <= t` (1-based) the mean runs over all previous areas, and for `k > t` over
//! the `t + 1` areas ending at `a_k`, exactly as the two cases of eq. (3). `R_k` is not defined
//! at the first section (the paper's `1 < k`) nor at the last one (no `a_{k+1}`). The boundary
//! is the first `k` (0-based index of the section) with `R_k > T_c`; the part is cut at
//! section `k`, the last small one before the jump.

/// Options of [`detect_boundary`].
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct BoundaryOptions {
    /// `t`, the number of previous sections averaged in eq. (3) (besides `a_k` itself).
    ///
    /// Default value: `3` (paper §4).
    pub t: usize,
    /// `T_c`, the threshold on `R_k`.
    ///
    /// Default value: `1.0` (paper §4).
    pub threshold: f64,
    /// The first 0-based section index at which `R_k` is tested. The paper tests from its
    /// second section (`1 < k`, 1-based), i.e. index 1. A larger value ignores the fast relative
    /// growth of the sections right at a pointed tip, where `a_k` is tiny.
    ///
    /// Default value: `4` (paper: `1`).
    pub first_k: usize,
    /// The growth rule ([`Growth`]) instead of the first `R_k > T_c`, if set.
    ///
    /// Default value: `Some(Growth::DEFAULT)` (paper: `None`, eq. 3).
    pub growth: Option<Growth>,
    /// The neck rule ([`Neck`]) beside the others (the earliest boundary wins, or, with
    /// [`Neck::fallback`], only where they find none), if set.
    ///
    /// Default value: `Some(`[`Neck::FALLBACK`]`)`, window 12, as a fallback (paper: `None`).
    pub neck: Option<Neck>,
}

/// A boundary rule that goes beyond eq. (3): the part ends where the area grows by a large
/// factor within a few sections, after discounting the growth a cone would show from the
/// tip.
///
/// With `b_k` the mean of `a_{k-t} ..= a_k` (as in eq. 3), the growth at `k` is
///
/// ```text
/// g_k = max over 1 <= j <= window of  min(a_{k+j}, a_{k+j+1}) / b_k / c_{k,j}
/// ```
///
/// where `c_{k,j}` is the growth the part would show by itself, a taper: the radius
/// `r = sqrt(a)` grows linearly at the slope it has shown in the base window, from its
/// narrowest section to `k` (0 where it did not grow). The prediction for section `k + j` is
/// `(mean r + slope * (k + j - centre))^2`, `centre` the middle of the base window. It is exact
/// for cones and truncated cones (tapered limbs), gives no discount to a cylinder or a part that
/// narrows (a head before its neck), and only looks at the last `t + 1` sections, so oblique
/// sections at a rounded tip do not matter past them.
///
/// - **Several sections, not one.** Eq. (3) compares neighbours, so a part that widens
///   into the body over a few sections (an arm of a pair of glasses into the frame, a wing
///   into a bird's body) never shows one step above `T_c` although its area grows fivefold.
/// - **Persistence.** `min(a_{k+j}, a_{k+j+1})`: a single section that picks up a stray
///   loop (one large value between small ones) is not a jump.
/// - **Discount.** `c_{k,j}` keeps the growth a part shows by itself (a cone widening from
///   its apex, a tapered arm widening towards its root) from passing for a boundary, which
///   eq. (3) only avoids at the tip by skipping sections ([`BoundaryOptions::first_k`]).
///
/// The boundary is the first `k >= first_k` with `g_k > factor`; the cut is at the start of
/// the largest single-section increase (by ratio) from `k` up to the sections that showed
/// the growth (`a_{k+j+1}`), so the part keeps its full length.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Growth {
    /// How many sections ahead the growth is measured.
    pub window: usize,
    /// The growth factor that marks a boundary.
    pub factor: f64,
    /// Also cut where eq. (3) finds a boundary first (the earlier of the two).
    pub or_ratio: bool,
}

impl Growth {
    /// The recommended values (what the rule brings: `cargo xtask ablate`, row `growth` of
    /// `docs/results.md`; how its values were chosen: `docs/tuning-log.md`).
    pub const DEFAULT: Self = Self {
        window: 6,
        factor: 1.6,
        or_ratio: true,
    };
}

impl BoundaryOptions {
    /// The paper's values: `t = 3`, `T_c = 1`, tested from the second section.
    pub const PAPER: Self = Self {
        t: 3,
        threshold: 1.0,
        first_k: 1,
        growth: None,
        neck: None,
    };
    /// The recommended values: the paper's, tested from the 5th section (`first_k = 4`), with
    /// the [`Growth`] rule and a [`Neck`] (window 12) where no other rule finds a boundary.
    pub const DEFAULT: Self = Self {
        first_k: 4,
        growth: Some(Growth::DEFAULT),
        neck: Some(Neck::FALLBACK),
        ..Self::PAPER
    };

    /// Sets [`Self::threshold`].
    pub const fn with_threshold(mut self, threshold: f64) -> Self {
        self.threshold = threshold;
        self
    }
    /// Sets [`Self::growth`].
    pub const fn with_growth(mut self, growth: Option<Growth>) -> Self {
        self.growth = growth;
        self
    }
    /// Sets [`Self::neck`].
    pub const fn with_neck(mut self, neck: Option<Neck>) -> Self {
        self.neck = neck;
        self
    }
    /// Sets [`Self::first_k`].
    pub const fn with_first_k(mut self, first_k: usize) -> Self {
        self.first_k = first_k;
        self
    }
}

impl Default for BoundaryOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// `R_k` of eq. (3) (as read above) for every section:
/// `R_k = (a_{k+1} - a_k) / mean(a_{max(0, k-t)} ..= a_k)`; `None` at the first and last
/// sections, where any area involved is missing (NaN, no section traced) or where the mean area
/// is not positive.
pub fn ratios(areas: &[f64], t: usize) -> Vec<Option<f64>> {
    let n = areas.len();
    (0..n)
        .map(|k| {
            if k == 0 || k + 1 >= n {
                return None;
            }
            let window = &areas[k.saturating_sub(t)..=k];
            if window.iter().any(|a| !a.is_finite()) || !areas[k + 1].is_finite() {
                return None;
            }
            let mean = window.iter().sum::<f64>() / window.len() as f64;
            (mean > 0.0).then(|| (areas[k + 1] - areas[k]) / mean)
        })
        .collect()
}

/// The boundary section: the first index `k >= first_k` with `R_k > T_c` (or, with
/// [`BoundaryOptions::growth`], the [`Growth`] rule's cut), if any.
pub fn detect_boundary(areas: &[f64], options: &BoundaryOptions) -> Option<usize> {
    boundary_of(areas, &ratios(areas, options.t), options)
}

/// The boundary of a march from its areas and eq. (3) ratios (as given by [`ratios`] with the
/// options' `t`): eq. (3)'s first `R_k > T_c`, or with
/// [`BoundaryOptions::growth`] the [`Growth`] rule's cut (the earlier of the two with
/// [`Growth::or_ratio`]), or with [`BoundaryOptions::neck`] a [`Neck`] if it comes earlier.
pub fn boundary_of(
    areas: &[f64],
    ratios: &[Option<f64>],
    options: &BoundaryOptions,
) -> Option<usize> {
    let earliest = |a: Option<usize>, b: Option<usize>| match (a, b) {
        (Some(a), Some(b)) => Some(a.min(b)),
        (a, b) => a.or(b),
    };
    let main = match options.growth {
        Some(g) => {
            let a = growth_boundary(areas, options.t, options.first_k, &g);
            let b = if g.or_ratio {
                first_above(ratios, options)
            } else {
                None
            };
            earliest(a, b)
        }
        None => first_above(ratios, options),
    };
    match options.neck {
        Some(n) if n.fallback => main.or_else(|| neck_boundary(areas, options.first_k, &n)),
        Some(n) => earliest(main, neck_boundary(areas, options.first_k, &n)),
        None => main,
    }
}

/// A neck: a local minimum of the area with a wider section before it (a head, a tail fin,
/// a hand) and a much wider one within a few sections after it (the body), the minima rule of
/// part perception. The cut is at the minimum.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Neck {
    /// How many sections after the minimum the wider section may come.
    pub window: usize,
    /// The widest section between the tip and the minimum must be at least this many times
    /// the minimum.
    pub before: f64,
    /// The widest section within `window` sections after the minimum must be at least this
    /// many times the minimum (two sections in a row, as in [`Growth`]).
    pub after: f64,
    /// Use the neck only where the other rules find no boundary (instead of the earliest).
    pub fallback: bool,
    /// A minimum on a plateau is no neck of its own: the cut moves on along the sections
    /// within `1 + flat` times the minimum, to the last before the area rises. Without it
    /// every section of a cylinder (equal areas) is a local minimum, and the first one within
    /// `window` of the body is cut, leaving a sliver of the cylinder to the next part.
    pub flat: f64,
}

impl Neck {
    /// The neck of [`BoundaryOptions::DEFAULT`], the first boundary's: tried only where the
    /// other rules find none, with the body up to 12 sections past the minimum.
    pub const FALLBACK: Self = Self {
        window: 12,
        fallback: true,
        ..Self::OUTER
    };
    /// The neck of [`crate::OuterOptions::DEFAULT`], for the boundaries past a cut: the
    /// earliest of the rules, with a shorter window (the next widening past a cut is near).
    pub const OUTER: Self = Self {
        window: 8,
        before: 1.5,
        after: 2.5,
        fallback: false,
        flat: 0.01,
    };

    /// Sets [`Self::window`].
    pub const fn with_window(mut self, window: usize) -> Self {
        self.window = window;
        self
    }
    /// Sets [`Self::fallback`].
    pub const fn with_fallback(mut self, fallback: bool) -> Self {
        self.fallback = fallback;
        self
    }
    /// Sets [`Self::flat`].
    pub const fn with_flat(mut self, flat: f64) -> Self {
        self.flat = flat;
        self
    }
}

/// The first [`Neck`] at or after `first_k`, if any.
pub fn neck_boundary(areas: &[f64], first_k: usize, neck: &Neck) -> Option<usize> {
    let n = areas.len();
    let ok = |a: f64| a.is_finite() && a > 0.0;
    let mut widest_before = 0.0f64;
    for k in 0..n {
        let a = areas[k];
        if !ok(a) {
            continue;
        }
        if k >= first_k.max(1)
            && k + 1 < n
            && ok(areas[k - 1])
            && ok(areas[k + 1])
            && a <= areas[k - 1]
            && a <= areas[k + 1]
            && widest_before >= neck.before * a
        {
            let mut k = k;
            while k + 2 < n && ok(areas[k + 1]) && areas[k + 1] <= a * (1.0 + neck.flat) {
                k += 1;
            }
            let after = (k + 1..(k + neck.window).min(n - 1))
                .filter(|&j| ok(areas[j]) && ok(areas[j + 1]))
                .map(|j| areas[j].min(areas[j + 1]))
                .fold(0.0f64, f64::max);
            if after >= neck.after * a {
                return Some(k);
            }
        }
        widest_before = widest_before.max(a);
    }
    None
}

/// The growth a part shows by itself in [`growth_boundary`] (the taper of [`Growth`]), fitted
/// at one section: the radius `sqrt(a)` growing linearly from `r_mean` at the window's `centre`.
struct OwnGrowth {
    r_mean: f64,
    slope: f64,
    centre: f64,
}

impl OwnGrowth {
    /// The growth at section `i` relative to the base window's mean area `base`.
    fn at(&self, i: usize, base: f64) -> f64 {
        let r = self.r_mean + self.slope * (i as f64 - self.centre);
        r * r / base
    }
}

/// The [`Growth`] rule's cut section (see there).
pub fn growth_boundary(areas: &[f64], t: usize, first_k: usize, g: &Growth) -> Option<usize> {
    let n = areas.len();
    let window = g.window.max(1);
    let ok = |a: f64| a.is_finite() && a > 0.0;
    for k in first_k.max(1)..n {
        let lo = k.saturating_sub(t);
        let w = &areas[lo..=k];
        if !w.iter().all(|&a| ok(a)) {
            continue;
        }
        let base = w.iter().sum::<f64>() / w.len() as f64;
        // The growth the part shows by itself, relative to `base`, at section `k + j`.
        // Mean radius, slope from the narrowest section of the base window, and the window's
        // centre.
        let r = |i: usize| areas[i].sqrt();
        let r_mean = (lo..=k).map(r).sum::<f64>() / (k + 1 - lo) as f64;
        let narrowest = (lo..=k).fold(k, |m, i| if r(i) < r(m) { i } else { m });
        let slope = if narrowest < k {
            ((r(k) - r(narrowest)) / (k - narrowest) as f64).max(0.0)
        } else {
            0.0
        };
        let own = OwnGrowth {
            r_mean,
            slope,
            centre: (lo + k) as f64 / 2.0,
        };
        for j in 1..=window {
            if k + j + 1 >= n {
                break;
            }
            let (a, b) = (areas[k + j], areas[k + j + 1]);
            if !ok(a) || !ok(b) {
                continue;
            }
            let cone = own.at(k + j, base);
            if a.min(b) / base / cone > g.factor {
                // The cut: the start of the largest single-section increase up to the
                // sections that showed the growth.
                let mut best = k;
                let mut best_r = f64::NEG_INFINITY;
                for m in k..=k + j {
                    if ok(areas[m]) && ok(areas[m + 1]) {
                        let r = areas[m + 1] / areas[m];
                        if r > best_r {
                            best_r = r;
                            best = m;
                        }
                    }
                }
                return Some(best);
            }
        }
    }
    None
}

/// As [`detect_boundary`], from ratios already computed with [`ratios`].
pub fn first_above(ratios: &[Option<f64>], options: &BoundaryOptions) -> Option<usize> {
    ratios
        .iter()
        .enumerate()
        .skip(options.first_k.max(1))
        .find(|(_, r)| r.is_some_and(|r| r > options.threshold))
        .map(|(k, _)| k)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_curve() {
        // A thin part of constant section then the body: the jump is between 7 and 8.
        let mut a = vec![1.0; 8];
        a.extend([9.0, 10.0, 10.0]);
        let r = ratios(&a, 3);
        assert_eq!(r[0], None);
        assert_eq!(*r.last().unwrap(), None);
        assert_eq!(r[7], Some(8.0));
        assert_eq!(r[3], Some(0.0));
        assert_eq!(detect_boundary(&a, &BoundaryOptions::PAPER), Some(7));
    }

    #[test]
    fn slow_growth_has_no_boundary() {
        // A cone-like part: areas grow quadratically but the relative jump stays below 1 once
        // past the first sections; from the fourth section on, no boundary.
        let a: Vec<f64> = (1..40).map(|k| (k * k) as f64).collect();
        let r = ratios(&a, 3);
        // The tip: R_1 = (9 - 4) / mean(1, 4) = 2 > 1.
        assert_eq!(r[1], Some(2.0));
        assert_eq!(detect_boundary(&a, &BoundaryOptions::PAPER), Some(1));
        let late = BoundaryOptions::PAPER.with_first_k(4);
        assert_eq!(detect_boundary(&a, &late), None);
        assert!(r[10..38].iter().all(|r| r.unwrap() < 1.0));
    }

    #[test]
    fn mean_window_and_threshold() {
        // k = 2 (1-based 3 <= t): mean over a_0..=a_2.
        let a = [2.0, 2.0, 2.0, 5.0, 5.0];
        let r = ratios(&a, 3);
        assert_eq!(r[2], Some(1.5));
        assert_eq!(detect_boundary(&a, &BoundaryOptions::PAPER), Some(2));
        assert_eq!(
            detect_boundary(&a, &BoundaryOptions::PAPER.with_threshold(2.0)),
            None
        );
        // k = 5 > t: window of t + 1 = 4 values.
        let a = [1.0, 1.0, 1.0, 1.0, 2.0, 2.0, 8.0];
        let r = ratios(&a, 3);
        assert_eq!(r[5], Some(6.0 / 1.5));
        // A decrease never triggers; missing areas give no ratio.
        let a = [4.0, 3.0, 2.0, 1.0, f64::NAN, 1.0];
        let r = ratios(&a, 3);
        assert!(r[1].unwrap() < 0.0);
        assert_eq!(r[3], None);
        assert_eq!(r[4], None);
        assert_eq!(detect_boundary(&a, &BoundaryOptions::PAPER), None);
        assert_eq!(detect_boundary(&[], &BoundaryOptions::PAPER), None);
    }

    #[test]
    fn growth_catches_gradual_widening_and_cuts_at_its_start() {
        // A thin part (area 1) widening fivefold over five sections: no neighbour ratio
        // exceeds T_c = 1, the growth rule cuts at the start of the steepest step.
        let mut a = vec![1.0; 40];
        a.extend([1.3, 1.8, 2.6, 3.6, 5.0, 5.0, 5.0, 5.0]);
        assert_eq!(detect_boundary(&a, &BoundaryOptions::PAPER), None);
        let g4 = Growth {
            window: 4,
            factor: 2.5,
            or_ratio: false,
        };
        let g = BoundaryOptions::PAPER.with_growth(Some(g4));
        let k = detect_boundary(&a, &g).expect("a boundary");
        // The steepest step by ratio is 1.8 -> 2.6 (k = 41); the cut is the steepest step's
        // start inside the first window that exceeds the factor.
        assert_eq!(k, 41);
        // The default (a longer window, a smaller factor) fires earlier in the rise and cuts
        // at the steepest step it sees, at the rise's start.
        let d = BoundaryOptions::PAPER.with_growth(Some(Growth::DEFAULT));
        let k = detect_boundary(&a, &d).expect("a boundary");
        assert!((39..=41).contains(&k), "{k}");
    }

    #[test]
    fn growth_ignores_cones_and_single_spikes() {
        // A cone from its apex: a_k = k^2 never triggers, even from the first section.
        let cone: Vec<f64> = (0..60).map(|k| (k * k) as f64 + 1e-9).collect();
        let g = Growth::DEFAULT;
        assert_eq!(growth_boundary(&cone, 3, 1, &g), None);
        // One stray large section between small ones is not a jump...
        let mut a = vec![2.0; 30];
        a[15] = 40.0;
        assert_eq!(growth_boundary(&a, 3, 1, &g), None);
        // ... but eq. (3) takes it for one.
        assert_eq!(detect_boundary(&a, &BoundaryOptions::PAPER), Some(14));
        // Two large sections in a row are.
        a[16] = 40.0;
        assert_eq!(growth_boundary(&a, 3, 1, &g), Some(14));
        // Missing sections are skipped, never a panic.
        let b = [1.0, f64::NAN, 1.0, 1.0, 0.0, 9.0, 9.0, 9.0];
        assert_eq!(growth_boundary(&b, 3, 1, &g), None);
        assert_eq!(growth_boundary(&[], 3, 1, &g), None);
    }

    #[test]
    fn neck_is_the_minimum_between_a_head_and_the_body() {
        // A head (areas rising to 4), a neck (1), then the body (6).
        let a = [
            0.5, 2.0, 3.5, 4.0, 3.0, 2.0, 1.2, 1.0, 1.1, 2.0, 6.0, 6.0, 6.0,
        ];
        assert_eq!(neck_boundary(&a, 1, &Neck::OUTER), Some(7));
        let opts = BoundaryOptions::PAPER
            .with_first_k(4)
            .with_neck(Some(Neck::OUTER));
        // Eq. (3) fires later, at the body (k = 9); the neck comes first.
        assert_eq!(
            detect_boundary(&a, &BoundaryOptions::PAPER.with_first_k(4)),
            Some(9)
        );
        assert_eq!(detect_boundary(&a, &opts), Some(7));
        // No wider section before the minimum (a plain part widening into the body): no neck.
        let b = [1.0, 1.0, 1.0, 1.0, 1.0, 6.0, 6.0, 6.0];
        assert_eq!(neck_boundary(&b, 1, &Neck::OUTER), None);
        // A body too far past the minimum is not this neck's.
        let mut c = vec![4.0, 1.0];
        c.extend((1..12).map(|i| 1.0 + 0.02 * i as f64));
        c.extend([6.0; 3]);
        assert_eq!(neck_boundary(&c, 1, &Neck::OUTER), None);
        assert_eq!(neck_boundary(&[], 1, &Neck::OUTER), None);
        assert_eq!(neck_boundary(&[f64::NAN, 1.0], 1, &Neck::OUTER), None);
    }

    #[test]
    fn a_plateau_is_one_minimum_cut_at_its_end() {
        // A spike (a plane lying in a flat step), then a cylinder of equal sections (within
        // half a percent), then the body.
        let mut a = vec![1.0, 1.0, 5.0, 5.0];
        a.extend((0..10).map(|i| 1.0 + 0.005 * (i % 2) as f64));
        a.extend([6.0, 6.0, 6.0]);
        // Without `flat`, the first cylinder section within the window of the body, and the
        // next search cuts again two sections on: slivers of the cylinder.
        let plain = Neck::OUTER.with_flat(0.0);
        assert_eq!(neck_boundary(&a, 1, &plain), Some(8));
        assert_eq!(neck_boundary(&a, 10, &plain), Some(10));
        // With it, the plateau's last section before the body.
        assert_eq!(neck_boundary(&a, 1, &Neck::OUTER), Some(13));
        // A true neck is not moved past its minimum's neighbours outside the tolerance.
        let n = [
            0.5, 2.0, 3.5, 4.0, 3.0, 2.0, 1.2, 1.0, 1.1, 2.0, 6.0, 6.0, 6.0,
        ];
        assert_eq!(neck_boundary(&n, 1, &Neck::OUTER), Some(7));
        // A plateau running to the end of the march has no body after it.
        let mut e = vec![0.5, 4.0, 4.0];
        e.extend([1.0; 12]);
        assert_eq!(neck_boundary(&e, 1, &Neck::OUTER), None);
    }

    #[test]
    fn neck_fallback_only_where_nothing_else_cuts() {
        // A tail fin widening to 4, a peduncle (1.2), then a body that widens smoothly (never
        // more than 1.6 times over the growth window, no step above T_c = 1) to 5.
        let mut a = vec![0.5, 1.5, 2.5, 3.5, 4.0, 3.0, 2.0, 1.4, 1.2, 1.3];
        a.extend((1..=14).map(|i| 1.3 * 1.1f64.powi(i)));
        let growth = BoundaryOptions::PAPER
            .with_first_k(4)
            .with_growth(Some(Growth::DEFAULT));
        assert_eq!(detect_boundary(&a, &growth), None);
        let fallback = growth.with_neck(Some(Neck::OUTER.with_window(12).with_fallback(true)));
        assert_eq!(detect_boundary(&a, &fallback), Some(8));
        // Where the growth rule cuts, the fallback changes nothing, even with a neck before.
        let mut b = a[..10].to_vec();
        b.extend([1.3, 1.35, 1.4, 4.0, 4.2, 4.4, 4.6, 4.8, 5.0]);
        let g = detect_boundary(&b, &growth).expect("a growth boundary");
        assert!(g > 8, "{g}");
        assert_eq!(detect_boundary(&b, &fallback), Some(g));
    }

    #[test]
    fn the_taper_finds_a_doubling_after_a_blunt_tip_and_never_fires_on_a_cone() {
        // A blunt tip whose sections stop growing at 100 from section 10, then a doubling at
        // section 16: the taper sees the radius stop growing.
        let mut a: Vec<f64> = (0..10).map(|k| (k * k) as f64 + 1.0).collect();
        a.extend([100.0; 6]);
        a.extend([210.0; 6]);
        assert_eq!(growth_boundary(&a, 3, 4, &Growth::DEFAULT), Some(15));
        // A true cone never triggers, nor does a cylinder.
        let c: Vec<f64> = (0..60).map(|k| (k * k) as f64 + 1e-9).collect();
        assert_eq!(growth_boundary(&c, 3, 4, &Growth::DEFAULT), None);
        assert_eq!(growth_boundary(&[3.0; 40], 3, 4, &Growth::DEFAULT), None);
    }

    #[test]
    fn taper_discount_follows_a_tapered_arm_past_oblique_tip_sections() {
        // A rounded tip whose first planes cut obliquely (sections 1-3 too large), then a
        // tapered arm (radius 0.26 growing by 0.015 a section) and the body from section 25.
        let mut a = vec![0.03, 0.16, 0.11, 0.09];
        a.extend((4..25).map(|i| (0.26 + 0.015 * (i - 4) as f64).powi(2)));
        a.extend([0.85, 1.3, 1.9, 1.6, 1.6, 1.6]);
        // The taper follows the arm and cuts before the body's first section.
        assert_eq!(growth_boundary(&a, 3, 4, &Growth::DEFAULT), Some(24));
        // Truncated cones of any slope never trigger.
        for slope in [0.0, 0.01, 0.05, 0.2] {
            let t: Vec<f64> = (0..50).map(|i| (0.3 + slope * i as f64).powi(2)).collect();
            assert_eq!(growth_boundary(&t, 3, 4, &Growth::DEFAULT), None, "{slope}");
        }
    }
}
