//! The contingency table of two segmentations and the metrics computed from it: Rand Index,
//! Hamming distance and the consistency errors.

use crate::error::EvalError;
use crate::normalize::compact_labels;

/// Above this many cells per face the table is built by sorting instead of in a dense array.
const DENSE_CELLS_PER_FACE: usize = 16;

/// One non-empty cell of a [`Contingency`] table.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Cell {
    /// Segment of the first segmentation (S1).
    pub i: u32,
    /// Segment of the second segmentation (S2).
    pub j: u32,
    /// Number of faces `n_ij` labelled `i` in S1 and `j` in S2.
    pub count: u64,
    /// Their area `α_ij`.
    pub area: f64,
}

/// The contingency table of two segmentations S1 and S2 of the same faces: face counts `n_ij`
/// and areas `α_ij` of the faces labelled `i` in S1 and `j` in S2, with the segment sizes
/// `r_i`, `c_j` and segment areas `R_i`, `C_j`.
///
/// Segments are label classes: labels are renumbered by first appearance
/// ([`compact_labels`]), so any `u32` labels work and no metric depends on the numbering.
/// Only non-empty cells are stored, in row-major order `(i, j)`; areas are accumulated in face
/// order, so the table (and every score) is bit-for-bit deterministic and the table of
/// `(S2, S1)` holds the same cell values as that of `(S1, S2)`.
#[derive(Clone, Debug)]
pub struct Contingency {
    n: usize,
    cells: Vec<Cell>,
    r: Vec<u64>,
    c: Vec<u64>,
    ra: Vec<f64>,
    ca: Vec<f64>,
    total_area: f64,
}

impl Contingency {
    /// Builds the table from two label arrays and the face areas (all in face order).
    ///
    /// # Errors
    /// [`EvalError::LengthMismatch`] if the three arrays differ in length.
    pub fn new(areas: &[f64], s1: &[u32], s2: &[u32]) -> Result<Self, EvalError> {
        check_len(s1, s2)?;
        check_len(areas, s1)?;
        let (a, k1) = compact_labels(s1);
        let (b, k2) = compact_labels(s2);
        let total: f64 = areas.iter().sum();
        Ok(Self::from_compact(areas, total, &a, k1, &b, k2))
    }

    /// Builds the table from labels already compacted to `0..k1` and `0..k2` (unchecked but
    /// panic-free for valid input; used by [`crate::EvalMesh`] with prepared segmentations).
    pub(crate) fn from_compact(
        areas: &[f64],
        total_area: f64,
        a: &[u32],
        k1: usize,
        b: &[u32],
        k2: usize,
    ) -> Self {
        let ma = Marginals::new(areas, a, k1);
        let mb = Marginals::new(areas, b, k2);
        Self::from_parts(areas, total_area, a, &ma, b, &mb)
    }

    /// As [`Contingency::from_compact`] with the segment sizes and areas precomputed.
    pub(crate) fn from_parts(
        areas: &[f64],
        total_area: f64,
        a: &[u32],
        ma: &Marginals,
        b: &[u32],
        mb: &Marginals,
    ) -> Self {
        Self::build(areas, total_area, a, ma, b, mb, false)
    }

    fn build(
        areas: &[f64],
        total_area: f64,
        a: &[u32],
        ma: &Marginals,
        b: &[u32],
        mb: &Marginals,
        force_sparse: bool,
    ) -> Self {
        let n = a.len();
        let (k1, k2) = (ma.counts.len(), mb.counts.len());
        let (r, ra) = (ma.counts.clone(), ma.areas.clone());
        let (c, ca) = (mb.counts.clone(), mb.areas.clone());
        let mut cells = Vec::new();
        if !force_sparse && k1.saturating_mul(k2) <= DENSE_CELLS_PER_FACE * n + 1024 {
            let mut count = vec![0u64; k1 * k2];
            let mut area = vec![0f64; k1 * k2];
            for f in 0..n {
                let x = a[f] as usize * k2 + b[f] as usize;
                count[x] += 1;
                area[x] += areas[f];
            }
            for (x, (&count, &area)) in count.iter().zip(&area).enumerate() {
                if count > 0 {
                    cells.push(Cell {
                        i: (x / k2) as u32,
                        j: (x % k2) as u32,
                        count,
                        area,
                    });
                }
            }
        } else {
            // Sparse: sort (cell, face) keys; faces stay in order within a cell, so the area
            // sums are the same as the dense path's.
            let mut keys: Vec<(u64, u32)> = (0..n)
                .map(|f| ((a[f] as u64) * k2 as u64 + b[f] as u64, f as u32))
                .collect();
            keys.sort_unstable();
            let mut s = 0;
            while s < keys.len() {
                let key = keys[s].0;
                let mut e = s;
                let mut area = 0.0;
                while e < keys.len() && keys[e].0 == key {
                    area += areas[keys[e].1 as usize];
                    e += 1;
                }
                cells.push(Cell {
                    i: (key / k2 as u64) as u32,
                    j: (key % k2 as u64) as u32,
                    count: (e - s) as u64,
                    area,
                });
                s = e;
            }
        }
        Self {
            n,
            cells,
            r,
            c,
            ra,
            ca,
            total_area,
        }
    }

    /// Number of faces `N`.
    pub fn num_faces(&self) -> usize {
        self.n
    }

    /// The non-empty cells, row-major.
    pub fn cells(&self) -> &[Cell] {
        &self.cells
    }

    /// Number of segments of S1 and of S2.
    pub fn num_segments(&self) -> (usize, usize) {
        (self.r.len(), self.c.len())
    }

    /// Rand Index, reported as its complement: the fraction of face pairs on which S1 and S2
    /// disagree (same segment in one, different segments in the other), from face counts only:
    ///
    /// `[Σ_i P(r_i) + Σ_j P(c_j) − 2 Σ_ij P(n_ij)] / N / ((N − 1) div 2)`, `P(x) = x(x − 1)/2`.
    ///
    /// **The evaluator's quirk, reproduced:** the last divisor is an *integer* division. For odd
    /// `N` the denominator `N · ((N − 1) div 2)` is the textbook pair count `N(N − 1)/2`; for
    /// even `N` (every benchmark mesh) it is `N(N − 2)/2`, slightly smaller, so scores are
    /// slightly larger than the textbook Rand Index (by a factor `(N − 1)/(N − 2)`).
    ///
    /// With fewer than two faces there are no pairs and the score is 0. For `N = 2` the
    /// evaluator's divisor is 0; this crate then uses the textbook pair count (1).
    pub fn rand_index(&self) -> f64 {
        let n = self.n as u128;
        if n < 2 {
            return 0.0;
        }
        let p = |x: u64| -> u128 {
            let x = x as u128;
            x * x.saturating_sub(1) / 2
        };
        let sr: u128 = self.r.iter().map(|&x| p(x)).sum();
        let sc: u128 = self.c.iter().map(|&x| p(x)).sum();
        let sn: u128 = self.cells.iter().map(|c| p(c.count)).sum();
        let num = (sr + sc - 2 * sn) as f64;
        let half = (n - 1) / 2;
        if half == 0 {
            return num / (n * (n - 1) / 2) as f64;
        }
        num / n as f64 / half as f64
    }

    /// Hamming distance by area (Huang & Dom's directional Hamming distance).
    ///
    /// With `i*(j) = argmax_i α_ij` and `j*(i) = argmax_j α_ij` (ties to the lowest segment; the
    /// sums do not depend on the choice): `D12 = A − Σ_j α_{i*(j) j}`,
    /// `D21 = A − Σ_i α_{i j*(i)}`; missing rate `Rm = D12 / A`, false-alarm rate
    /// `Rf = D21 / A`, `HD = (Rm + Rf) / 2`. `A` is the total area (summed in face order);
    /// `D12` is summed as `Σ_j (C_j − α_{i*(j) j})` (the same value, without the cancellation
    /// error of `A − Σ`, so one segment against anything has exactly `Rm = 0`).
    pub fn hamming(&self) -> Hamming {
        let mut best_col = vec![0f64; self.c.len()];
        let mut best_row = vec![0f64; self.r.len()];
        for cell in &self.cells {
            let (i, j) = (cell.i as usize, cell.j as usize);
            if cell.area > best_col[j] {
                best_col[j] = cell.area;
            }
            if cell.area > best_row[i] {
                best_row[i] = cell.area;
            }
        }
        let a = self.total_area;
        // Σ_j (C_j − max_i α_ij) = A − Σ_j max_i α_ij: each term is exactly 0 when the segment
        // lies in one segment of the other side (its area sums run over the same faces in the
        // same order), so nested segmentations score exactly 0, and no term is negative.
        let d12: f64 = best_col.iter().zip(&self.ca).map(|(m, c)| c - m).sum();
        let d21: f64 = best_row.iter().zip(&self.ra).map(|(m, r)| r - m).sum();
        let rm = d12 / a;
        let rf = d21 / a;
        Hamming {
            distance: (rm + rf) / 2.0,
            missing_rate: rm,
            false_alarm_rate: rf,
        }
    }

    /// Global and Local Consistency Errors (Martin et al.), by area and by face count.
    ///
    /// If either segmentation has one segment or `N` segments, all four are 0 (the
    /// evaluator's rule). Otherwise, for each non-empty cell, `E12 = 1 − n_ij/r_i`,
    /// `E21 = 1 − n_ij/c_j`, and by area `Ea12 = 1 − α_ij/R_i`, `Ea21 = 1 − α_ij/C_j`. Every
    /// cell is weighted by its **face count** `n_ij` (also in the area versions, as the
    /// evaluator does) and the sums are divided by `N`:
    /// `GCEf = min(Σ n_ij E12, Σ n_ij E21) / N`, `LCEf = Σ n_ij min(E12, E21) / N`, and `GCE`,
    /// `LCE` the same with the area versions. The benchmark publishes the area pair as GCE and
    /// LCE.
    ///
    /// A segment of zero area (only degenerate faces) has no area ratios; its cells use the
    /// face-count ratio instead.
    pub fn consistency(&self) -> Consistency {
        let (k1, k2) = self.num_segments();
        let n = self.n;
        if k1 <= 1 || k2 <= 1 || k1 == n || k2 == n {
            return Consistency::default();
        }
        let (mut s12, mut s21, mut l) = (0.0, 0.0, 0.0);
        let (mut sa12, mut sa21, mut la) = (0.0, 0.0, 0.0);
        for cell in &self.cells {
            let (i, j) = (cell.i as usize, cell.j as usize);
            let w = cell.count as f64;
            let e12 = 1.0 - w / self.r[i] as f64;
            let e21 = 1.0 - w / self.c[j] as f64;
            let ea12 = if self.ra[i] > 0.0 {
                1.0 - cell.area / self.ra[i]
            } else {
                e12
            };
            let ea21 = if self.ca[j] > 0.0 {
                1.0 - cell.area / self.ca[j]
            } else {
                e21
            };
            s12 += w * e12;
            s21 += w * e21;
            l += w * e12.min(e21);
            sa12 += w * ea12;
            sa21 += w * ea21;
            la += w * ea12.min(ea21);
        }
        let nf = n as f64;
        Consistency {
            gce: sa12.min(sa21) / nf,
            lce: la / nf,
            gcef: s12.min(s21) / nf,
            lcef: l / nf,
        }
    }
}

/// Face count and area of every segment of one segmentation (labels `0..k`), summed in face
/// order.
#[derive(Clone, Debug, Default)]
pub(crate) struct Marginals {
    pub(crate) counts: Vec<u64>,
    pub(crate) areas: Vec<f64>,
}

impl Marginals {
    pub(crate) fn new(areas: &[f64], labels: &[u32], k: usize) -> Self {
        let mut m = Marginals {
            counts: vec![0; k],
            areas: vec![0.0; k],
        };
        for (&l, &a) in labels.iter().zip(areas) {
            m.counts[l as usize] += 1;
            m.areas[l as usize] += a;
        }
        m
    }
}

/// The Hamming distance and its two directional rates (see [`Contingency::hamming`]).
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct Hamming {
    /// `HD = (Rm + Rf) / 2`.
    pub distance: f64,
    /// `Rm = D12 / A`.
    pub missing_rate: f64,
    /// `Rf = D21 / A`.
    pub false_alarm_rate: f64,
}

/// The four consistency errors (see [`Contingency::consistency`]).
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct Consistency {
    /// Global Consistency Error by area (the benchmark's GCE).
    pub gce: f64,
    /// Local Consistency Error by area (the benchmark's LCE).
    pub lce: f64,
    /// Global Consistency Error by face count.
    pub gcef: f64,
    /// Local Consistency Error by face count.
    pub lcef: f64,
}

fn check_len<T, U>(a: &[T], b: &[U]) -> Result<(), EvalError> {
    if a.len() != b.len() {
        return Err(EvalError::LengthMismatch {
            first: a.len(),
            second: b.len(),
        });
    }
    Ok(())
}

/// The Rand Index complement of two label arrays (see [`Contingency::rand_index`], including
/// the integer-division quirk). Face areas are not needed.
///
/// # Errors
/// [`EvalError::LengthMismatch`].
pub fn rand_index(s1: &[u32], s2: &[u32]) -> Result<f64, EvalError> {
    check_len(s1, s2)?;
    let ones = vec![1.0; s1.len()];
    Ok(Contingency::new(&ones, s1, s2)?.rand_index())
}

/// The Hamming distance, missing rate and false-alarm rate of S1 against S2, by area (see
/// [`Contingency::hamming`]).
///
/// # Errors
/// [`EvalError::LengthMismatch`].
pub fn hamming_distance(areas: &[f64], s1: &[u32], s2: &[u32]) -> Result<Hamming, EvalError> {
    Ok(Contingency::new(areas, s1, s2)?.hamming())
}

/// GCE, LCE (by area) and GCEf, LCEf (by face count) of S1 and S2 (see
/// [`Contingency::consistency`]).
///
/// # Errors
/// [`EvalError::LengthMismatch`].
pub fn consistency_errors(areas: &[f64], s1: &[u32], s2: &[u32]) -> Result<Consistency, EvalError> {
    Ok(Contingency::new(areas, s1, s2)?.consistency())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sparse_and_dense_tables_agree_bitwise() {
        // Pseudo-random labels and areas (a fixed LCG), many segments on both sides.
        let mut x = 12345u64;
        let mut next = || {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (x >> 33) as u32
        };
        let n = 500;
        let areas: Vec<f64> = (0..n).map(|_| 0.1 + (next() % 1000) as f64 / 7.0).collect();
        let a: Vec<u32> = (0..n).map(|_| next() % 37).collect();
        let b: Vec<u32> = (0..n).map(|_| next() % 11).collect();
        let (a, k1) = compact_labels(&a);
        let (b, k2) = compact_labels(&b);
        let (ma, mb) = (
            Marginals::new(&areas, &a, k1),
            Marginals::new(&areas, &b, k2),
        );
        let total: f64 = areas.iter().sum();
        let dense = Contingency::build(&areas, total, &a, &ma, &b, &mb, false);
        let sparse = Contingency::build(&areas, total, &a, &ma, &b, &mb, true);
        assert_eq!(dense.cells, sparse.cells);
        assert_eq!(dense.rand_index(), sparse.rand_index());
        assert_eq!(dense.hamming(), sparse.hamming());
        assert_eq!(dense.consistency(), sparse.consistency());
        assert_eq!(dense.cells.iter().map(|c| c.count).sum::<u64>(), n as u64);
        // All singletons on one side take the sparse path on their own.
        let each: Vec<u32> = (0..n as u32).collect();
        let me = Marginals::new(&areas, &each, n);
        let t = Contingency::build(&areas, total, &each, &me, &each, &me, false);
        assert_eq!(t.cells.len(), n);
        assert_eq!(t.rand_index(), 0.0);
    }
}
