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
    /// Default value: `1` (paper).
    pub first_k: usize,
    /// How many sections ahead the jump is measured: `R_k = (a_{k+lag} - a_k) / mean(..)`.
    /// The paper compares neighbours (`lag = 1`); a larger lag also catches parts that widen
    /// into the body over a few sections rather than at once (a jaw, a neck), at the price of
    /// cutting up to `lag - 1` sections early where the body really starts suddenly.
    ///
    /// Default value: `1` (paper).
    pub lag: usize,
}

impl BoundaryOptions {
    /// The paper's values: `t = 3`, `T_c = 1`, tested from the second section.
    pub const PAPER: Self = Self {
        t: 3,
        threshold: 1.0,
        first_k: 1,
        lag: 1,
    };
    /// The default options (the paper's).
    pub const DEFAULT: Self = Self::PAPER;

    /// Sets [`Self::t`].
    pub const fn with_t(mut self, t: usize) -> Self {
        self.t = t;
        self
    }
    /// Sets [`Self::threshold`].
    pub const fn with_threshold(mut self, threshold: f64) -> Self {
        self.threshold = threshold;
        self
    }
    /// Sets [`Self::lag`].
    pub const fn with_lag(mut self, lag: usize) -> Self {
        self.lag = lag;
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

/// `R_k` of eq. (3) (as read above) for every section: `None` at the first and last sections,
/// where any area involved is missing (NaN, no section traced) or where the mean area is not
/// positive.
pub fn ratios(areas: &[f64], t: usize) -> Vec<Option<f64>> {
    ratios_lag(areas, t, 1)
}

/// [`ratios`] with the jump measured `lag` sections ahead (see [`BoundaryOptions::lag`]):
/// `R_k = (a_{k+lag} - a_k) / mean(a_{max(0, k-t)} ..= a_k)`, `None` where `k + lag` is past
/// the end.
pub fn ratios_lag(areas: &[f64], t: usize, lag: usize) -> Vec<Option<f64>> {
    let n = areas.len();
    let lag = lag.max(1);
    (0..n)
        .map(|k| {
            if k == 0 || k + lag >= n {
                return None;
            }
            let window = &areas[k.saturating_sub(t)..=k];
            if window.iter().any(|a| !a.is_finite()) || !areas[k + lag].is_finite() {
                return None;
            }
            let mean = window.iter().sum::<f64>() / window.len() as f64;
            (mean > 0.0).then(|| (areas[k + lag] - areas[k]) / mean)
        })
        .collect()
}

/// The boundary section: the first index `k >= first_k` with `R_k > T_c`, if any.
pub fn detect_boundary(areas: &[f64], options: &BoundaryOptions) -> Option<usize> {
    first_above(&ratios_lag(areas, options.t, options.lag), options)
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
    fn lag_catches_gradual_widening() {
        // The area doubles over three sections: no single step exceeds T_c, three do.
        let a = [1.0, 1.0, 1.0, 1.0, 1.5, 2.2, 3.0, 3.1, 3.1];
        assert_eq!(detect_boundary(&a, &BoundaryOptions::PAPER), None);
        let lag3 = BoundaryOptions::PAPER.with_lag(3);
        // R_2 = (a_5 - a_2) / mean(a_0..=a_2) = 1.2.
        assert_eq!(detect_boundary(&a, &lag3), Some(2));
        let r = ratios_lag(&a, 3, 3);
        assert!((r[2].unwrap() - 1.2).abs() < 1e-12);
        assert_eq!(r[3], Some(2.0));
        assert_eq!(r[6], None);
    }
}
