//! Preprocessing of measured profiles: detrending and spike removal (docs/model.md §1).
//!
//! Both work row by row on the finite heights only: NaN (a dropout) stays NaN and is never
//! interpolated, and a spike becomes NaN — a new dropout — rather than an invented value.
//!
//! # Detrending
//! Per row, the least-squares polynomial of degree p through the finite points is subtracted.
//! The abscissa is the sample index mapped onto [−1, 1], t_i = 2i/(n − 1) − 1, and the basis is
//! Legendre's, P_0 … P_p, nearly orthogonal on uniform points: the (p+1)² Gram matrix
//! G_ab = Σ_i P_a(t_i) P_b(t_i) is then well conditioned (unlike the monomial Vandermonde
//! basis) and is solved by Cholesky. The row's mean is removed before the fit so that a large
//! offset does not cost digits. [`Trend::Plane`] fits a + b u + c v over a whole scan (u along the
//! rows, v across them, both mapped onto [−1, 1]).
//!
//! # Spike removal
//! Laser triangulation returns isolated outliers and short out-of-range plateaus tens of
//! millimetres high; a handful of them dominates C_z at small lags. [`despike`] is a Hampel
//! filter on the sequence of *finite* heights of each row (dropouts are skipped, so a spike next
//! to a dropout is judged against its finite neighbours beyond the dropout):
//!
//! ```text
//! m_i = median of the window,  ŝ_i = 1.4826 · MAD of the window       (w nearest finite samples)
//! S   = 1.4826 · median_j |z_j − median(z)|                            (the row's robust σ)
//! z_i is a spike  ⇔  |z_i − m_i| > k · max(min(ŝ_i, c S), f S)         (c = 2, f = 0.5, k = 6)
//! ```
//!
//! The window of the i-th finite sample is the `w` consecutive finite samples centred on it,
//! shifted inwards at the ends of a row (every point is judged against `w` points). The local
//! scale is clamped into [f S, c S] ([`DESPIKE_SCALE_CAP`] = c): the floor keeps flat stretches
//! (MAD ≈ 0) from flagging their noise, the cap keeps a cluster of spikes, which inflates the
//! MAD of its own windows, from hiding itself. The filter is repeated on the kept points (S
//! fixed from the first pass) until a pass flags nothing or `max_passes` is reached; a later
//! pass re-examines only the points within `w` of a removal (the other windows are unchanged).
//! A plateau of L spiky samples is found when `w > 2 L` (the median of its windows is then a
//! road height). If the MAD of the row is 0, S = 1.2533 · mean |z − median| instead; a row
//! whose heights are all equal has no spike.
//!
//! Cost: the window is kept sorted and slid one sample at a time (one binary search and one
//! `memmove` of at most w values), the MAD found by a binary search over the two sorted halves
//! of the deviations, so a pass costs O(N (w + log w)) with a small constant, in parallel over
//! chunks of each row and over rows.

use nalgebra::{DMatrix, DVector};
use rayon::prelude::*;

use super::Profiles;
use crate::error::{Error, Result};
use crate::parallel;
use crate::tolerances::{
    DESPIKE_FLOOR, DESPIKE_MAX_PASSES, DESPIKE_SCALE_CAP, DESPIKE_THRESHOLD, DESPIKE_WINDOW,
    DETREND_MAX_DEGREE, MAD_TO_SIGMA, MEAN_ABS_DEV_TO_SIGMA,
};

/// Rows, and chunks of one row, at least this long are processed in parallel.
const PAR_LEN: usize = 1 << 15;

/// The trend [`detrend`] removes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Trend {
    /// The mean of each row's finite heights.
    Mean,
    /// The least-squares polynomial of this degree of each row (1: a line).
    Polynomial(usize),
    /// One least-squares plane a + b u + c v through all finite heights of a 2-D scan.
    Plane,
}

/// Legendre polynomials P_0(t) … P_p(t) into `out` (length p + 1), by Bonnet's recurrence
/// (k + 1) P_{k+1} = (2k + 1) t P_k − k P_{k−1}.
fn legendre(t: f64, out: &mut [f64]) {
    if out.is_empty() {
        return;
    }
    out[0] = 1.0;
    if out.len() > 1 {
        out[1] = t;
    }
    for k in 1..out.len().saturating_sub(1) {
        let kf = k as f64;
        out[k + 1] = ((2.0 * kf + 1.0) * t * out[k] - kf * out[k - 1]) / (kf + 1.0);
    }
}

/// The abscissa of sample `i` of `n` mapped onto [−1, 1].
fn unit(i: usize, n: usize) -> f64 {
    if n < 2 {
        0.0
    } else {
        2.0 * i as f64 / (n - 1) as f64 - 1.0
    }
}

/// Solves the symmetric positive definite system G c = b by Cholesky.
fn solve_gram(gram: Vec<f64>, rhs: Vec<f64>, what: impl FnOnce() -> String) -> Result<Vec<f64>> {
    let m = rhs.len();
    let g = DMatrix::from_row_slice(m, m, &gram);
    let chol = g.cholesky().ok_or_else(|| {
        Error::insufficient("z", format!("{}: the least-squares system is singular", what()))
    })?;
    Ok(chol.solve(&DVector::from_vec(rhs)).iter().copied().collect())
}

/// Subtracts the least-squares polynomial of degree `p` from one row (finite points only).
fn detrend_row(row: &[f64], p: usize, r: usize, out: &mut [f64]) -> Result<()> {
    let n = row.len();
    let (mut sum, mut nf) = (0.0, 0usize);
    for &v in row {
        if v.is_finite() {
            sum += v;
            nf += 1;
        }
    }
    if nf == 0 {
        // A row lost entirely (a scan line of dropouts) has no trend: it stays NaN.
        out.fill(f64::NAN);
        return Ok(());
    }
    if nf <= p {
        return Err(Error::insufficient(
            "z",
            format!("row {r} has {nf} finite heights; a polynomial of degree {p} needs at least {}", p + 1),
        ));
    }
    let mean = sum / nf as f64;
    if p == 0 {
        row.iter().zip(out.iter_mut()).for_each(|(&v, o)| *o = v - mean);
        return Ok(());
    }
    let m = p + 1;
    let accumulate = |start: usize, chunk: &[f64]| {
        let mut gram = vec![0.0; m * m];
        let mut rhs = vec![0.0; m];
        let mut basis = vec![0.0; m];
        for (j, &v) in chunk.iter().enumerate() {
            if !v.is_finite() {
                continue;
            }
            legendre(unit(start + j, n), &mut basis);
            let y = v - mean;
            for a in 0..m {
                rhs[a] += basis[a] * y;
                for b in a..m {
                    gram[a * m + b] += basis[a] * basis[b];
                }
            }
        }
        (gram, rhs)
    };
    let add = |(mut g1, mut r1): (Vec<f64>, Vec<f64>), (g2, r2): (Vec<f64>, Vec<f64>)| {
        g1.iter_mut().zip(&g2).for_each(|(a, b)| *a += b);
        r1.iter_mut().zip(&r2).for_each(|(a, b)| *a += b);
        (g1, r1)
    };
    let (mut gram, rhs) = if n >= PAR_LEN {
        row.par_chunks(PAR_LEN / 4)
            .enumerate()
            .map(|(c, chunk)| accumulate(c * (PAR_LEN / 4), chunk))
            .reduce(|| (vec![0.0; m * m], vec![0.0; m]), add)
    } else {
        accumulate(0, row)
    };
    for a in 0..m {
        for b in 0..a {
            gram[a * m + b] = gram[b * m + a];
        }
    }
    let coef = solve_gram(gram, rhs, || format!("row {r} (degree {p}, {nf} finite heights)"))?;
    let subtract = |start: usize, src: &[f64], dst: &mut [f64]| {
        let mut basis = vec![0.0; m];
        for (j, (&v, o)) in src.iter().zip(dst.iter_mut()).enumerate() {
            if v.is_finite() {
                legendre(unit(start + j, n), &mut basis);
                let trend: f64 = basis.iter().zip(&coef).map(|(b, c)| b * c).sum();
                *o = v - mean - trend;
            } else {
                *o = f64::NAN;
            }
        }
    };
    if n >= PAR_LEN {
        out.par_chunks_mut(PAR_LEN / 4)
            .zip(row.par_chunks(PAR_LEN / 4))
            .enumerate()
            .for_each(|(c, (dst, src))| subtract(c * (PAR_LEN / 4), src, dst));
    } else {
        subtract(0, row, out);
    }
    Ok(())
}

/// Subtracts one least-squares plane from a whole scan.
fn detrend_plane(z: &Profiles, out: &mut [f64]) -> Result<()> {
    let (rows, cols) = (z.rows(), z.cols());
    if rows < 2 || cols < 2 {
        return Err(Error::data(
            "z",
            format!("a plane needs a 2-D scan of at least 2 × 2 heights, got shape ({rows}, {cols})"),
        ));
    }
    let (sum, nf) = z
        .as_slice()
        .par_chunks(PAR_LEN)
        .map(|c| c.iter().filter(|v| v.is_finite()).fold((0.0, 0usize), |(s, n), &v| (s + v, n + 1)))
        .reduce(|| (0.0, 0), |a, b| (a.0 + b.0, a.1 + b.1));
    if nf < 3 {
        return Err(Error::insufficient("z", format!("a plane needs at least 3 finite heights, got {nf}")));
    }
    let mean = sum / nf as f64;
    let (gram, rhs) = (0..rows)
        .into_par_iter()
        .map(|r| {
            let v = unit(r, rows);
            let (mut g, mut b) = ([0.0; 9], [0.0; 3]);
            for (i, &h) in z.row(r).iter().enumerate() {
                if h.is_finite() {
                    let basis = [1.0, unit(i, cols), v];
                    for a in 0..3 {
                        b[a] += basis[a] * (h - mean);
                        for c in 0..3 {
                            g[a * 3 + c] += basis[a] * basis[c];
                        }
                    }
                }
            }
            (g, b)
        })
        .reduce(
            || ([0.0; 9], [0.0; 3]),
            |(mut g1, mut b1), (g2, b2)| {
                g1.iter_mut().zip(&g2).for_each(|(a, b)| *a += b);
                b1.iter_mut().zip(&b2).for_each(|(a, b)| *a += b);
                (g1, b1)
            },
        );
    let coef = solve_gram(gram.to_vec(), rhs.to_vec(), || format!("plane through {nf} finite heights"))?;
    out.par_chunks_mut(cols).enumerate().for_each(|(r, dst)| {
        let v = unit(r, rows);
        for (i, (o, &h)) in dst.iter_mut().zip(z.row(r)).enumerate() {
            *o = if h.is_finite() {
                h - mean - coef[0] - coef[1] * unit(i, cols) - coef[2] * v
            } else {
                f64::NAN
            };
        }
    });
    Ok(())
}

/// The heights with `trend` removed (row by row, except [`Trend::Plane`]); NaN stays NaN.
///
/// # Errors
/// * [`Error::InvalidParameter`] — a [`Trend::Polynomial`] degree ≥ the points per profile or
///   > [`DETREND_MAX_DEGREE`].
/// * [`Error::InvalidData`] — every height NaN; [`Trend::Plane`] on fewer than 2 rows or columns.
/// * [`Error::InsufficientData`] — a row with some, but no more finite heights than the degree,
///   or a singular least-squares system. A row of only NaN stays NaN.
pub fn detrend(z: Profiles, trend: Trend) -> Result<Vec<f64>> {
    // Only a polynomial's degree is the caller's; a mean (degree 0) fits any row, and a plane
    // checks the scan's shape itself (`detrend_plane`).
    let degree = match trend {
        Trend::Mean | Trend::Plane => 0,
        Trend::Polynomial(p) => p,
    };
    if degree > DETREND_MAX_DEGREE {
        return Err(Error::parameter("degree", degree, "at most 32"));
    }
    if degree >= z.cols() {
        return Err(Error::InvalidParameter {
            name: "degree",
            value: degree.to_string(),
            expected: if degree == 1 {
                "less than the number of points per profile (a line needs rows of at least 2 points)"
            } else {
                "less than the number of points per profile"
            },
        });
    }
    if z.count_finite() == 0 {
        return Err(Error::data("z", format!("all {} heights are NaN (dropouts)", z.as_slice().len())));
    }
    let mut out = vec![0.0; z.as_slice().len()];
    parallel::install(|| {
        if trend == Trend::Plane {
            return detrend_plane(&z, &mut out);
        }
        out.par_chunks_mut(z.cols())
            .enumerate()
            .try_for_each(|(r, dst)| detrend_row(z.row(r), degree, r, dst))
    })?;
    Ok(out)
}

/// Options of [`despike`]; see the module documentation for the criterion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DespikeOptions {
    /// Window length w in finite samples, odd, ≥ 3 (clipped to a row's finite count).
    pub window: usize,
    /// Threshold k in robust standard deviations, > 0.
    pub threshold: f64,
    /// Floor f of the local scale as a fraction of the row's robust σ, in [0, 1].
    pub floor: f64,
    /// Maximum number of passes, ≥ 1.
    pub max_passes: usize,
}

impl Default for DespikeOptions {
    fn default() -> Self {
        DespikeOptions {
            window: DESPIKE_WINDOW,
            threshold: DESPIKE_THRESHOLD,
            floor: DESPIKE_FLOOR,
            max_passes: DESPIKE_MAX_PASSES,
        }
    }
}

impl DespikeOptions {
    fn check(&self) -> Result<()> {
        if self.window < 3 || self.window % 2 == 0 {
            return Err(Error::parameter("window", self.window, "an odd number of samples >= 3"));
        }
        if !(self.threshold.is_finite() && self.threshold > 0.0) {
            return Err(Error::parameter("threshold", self.threshold, "finite and > 0"));
        }
        if !(0.0..=1.0).contains(&self.floor) {
            return Err(Error::parameter("floor", self.floor, "in [0, 1]"));
        }
        if self.max_passes == 0 {
            return Err(Error::parameter("max_passes", self.max_passes, ">= 1"));
        }
        Ok(())
    }
}

/// Heights after [`despike`], with what was removed.
#[derive(Debug, Clone, PartialEq)]
pub struct Despiked {
    /// The heights with every spike set to NaN (same shape as the input).
    pub z: Vec<f64>,
    /// `true` where a finite height was removed as a spike.
    pub mask: Vec<bool>,
    /// Number of heights removed.
    pub removed: usize,
    /// Largest number of passes any row needed (the last pass removed nothing, unless it was the
    /// `max_passes`-th).
    pub passes: usize,
}

/// Median of a non-empty slice (reordered): the middle value, or the mean of the two middle
/// values for an even length (NumPy's convention).
fn median_in_place(v: &mut [f64]) -> f64 {
    let n = v.len();
    let c = n / 2;
    let (lower, mid, _) = v.select_nth_unstable_by(c, f64::total_cmp);
    let hi = *mid;
    if n % 2 == 1 {
        hi
    } else {
        let lo = lower.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (lo + hi) / 2.0
    }
}

/// The row's robust σ: 1.4826 · MAD, or 1.2533 · mean absolute deviation from the median when
/// the MAD is 0 (0 only when all values are equal).
fn robust_scale(v: &[f64]) -> f64 {
    let mut w = v.to_vec();
    let med = median_in_place(&mut w);
    w.iter_mut().zip(v).for_each(|(d, &x)| *d = (x - med).abs());
    let mean_abs = w.iter().sum::<f64>() / w.len() as f64;
    let mad = median_in_place(&mut w);
    if mad > 0.0 {
        MAD_TO_SIGMA * mad
    } else {
        MEAN_ABS_DEV_TO_SIGMA * mean_abs
    }
}

/// The k-th smallest (0-based) of the union of two sorted sequences given by accessors, by a
/// binary search on how many come from the first; requires `k < na + nb`.
fn kth_of_two(a: impl Fn(usize) -> f64, na: usize, b: impl Fn(usize) -> f64, nb: usize, k: usize) -> f64 {
    let (mut lo, mut hi) = ((k + 1).saturating_sub(nb), (k + 1).min(na));
    // The search halves [lo, hi] each step; the bound only guards against a logic error.
    for _ in 0..128 {
        let i = (lo + hi) / 2;
        let j = k + 1 - i;
        if i < na && j > 0 && b(j - 1) > a(i) {
            lo = i + 1;
        } else if i > 0 && j < nb && a(i - 1) > b(j) {
            hi = i - 1;
        } else {
            let x = if i > 0 { a(i - 1) } else { f64::NEG_INFINITY };
            let y = if j > 0 { b(j - 1) } else { f64::NEG_INFINITY };
            return x.max(y);
        }
    }
    f64::NAN
}

/// Median and MAD of a sorted window (NumPy's even-length convention for both).
fn median_mad(s: &[f64]) -> (f64, f64) {
    let n = s.len();
    let c = n / 2;
    let med = if n % 2 == 1 { s[c] } else { (s[c - 1] + s[c]) / 2.0 };
    // Deviations below the median, increasing: med − s[c−1−j]; above: s[c+j] − med.
    let a = |j: usize| med - s[c - 1 - j];
    let b = |j: usize| s[c + j] - med;
    let (na, nb) = (c, n - c);
    let mad = if n % 2 == 1 {
        kth_of_two(a, na, b, nb, c)
    } else {
        (kth_of_two(a, na, b, nb, c - 1) + kth_of_two(a, na, b, nb, c)) / 2.0
    };
    (med, mad)
}

/// A sorted window that slides by replacing one value with another.
struct SortedWindow {
    s: Vec<f64>,
}

impl SortedWindow {
    fn new(values: &[f64]) -> Self {
        let mut s = values.to_vec();
        s.sort_unstable_by(f64::total_cmp);
        SortedWindow { s }
    }

    /// Removes one copy of `old` (which must be present) and inserts `new`, shifting only the
    /// values between their two positions.
    fn replace(&mut self, old: f64, new: f64) {
        let s = &mut self.s;
        let i = s.partition_point(|&a| a < old).min(s.len() - 1);
        let j = s.partition_point(|&a| a < new);
        if j > i {
            s.copy_within(i + 1..j, i);
            s[j - 1] = new;
        } else {
            s.copy_within(j..i, j + 1);
            s[j] = new;
        }
    }
}

/// Positions flagged by the Hampel criterion among the positions in `ranges` (sorted, disjoint
/// half-open intervals) of a sequence of finite values: window `w` (≤ len), threshold `k`,
/// local scale clamped into [`lo`, `hi`]. Returns the flagged positions, increasing.
fn hampel_flags(v: &[f64], w: usize, k: f64, lo: f64, hi: f64, ranges: &[(usize, usize)]) -> Vec<usize> {
    let n = v.len();
    let h = w / 2;
    let start = |p: usize| p.saturating_sub(h).min(n - w);
    // Each piece sorts its first window (w log w), so pieces are many windows long.
    let chunk = (16 * w).max(4096);
    let pieces: Vec<(usize, usize)> = ranges
        .iter()
        .flat_map(|&(a, b)| (a..b).step_by(chunk).map(move |p| (p, (p + chunk).min(b))))
        .collect();
    let run = |&(p0, p1): &(usize, usize)| {
        let mut s0 = start(p0);
        let mut win = SortedWindow::new(&v[s0..s0 + w]);
        let mut flagged = Vec::new();
        for p in p0..p1 {
            let sp = start(p);
            if sp != s0 {
                win.replace(v[s0], v[s0 + w]);
                s0 = sp;
            }
            let (med, mad) = median_mad(&win.s);
            let scale = (MAD_TO_SIGMA * mad).min(hi).max(lo);
            if (v[p] - med).abs() > k * scale {
                flagged.push(p);
            }
        }
        flagged
    };
    let total: usize = ranges.iter().map(|(a, b)| b - a).sum();
    let per_piece: Vec<Vec<usize>> = if total >= PAR_LEN {
        pieces.par_iter().map(run).collect()
    } else {
        pieces.iter().map(run).collect()
    };
    per_piece.concat()
}

/// Despikes one row: the column indices removed and the passes run.
///
/// After the first pass only the positions whose window held a removed point can change, so
/// later passes re-examine just those (within `w` of a removal).
fn despike_row(row: &[f64], o: &DespikeOptions) -> (Vec<usize>, usize) {
    let mut idx: Vec<usize> = (0..row.len()).filter(|&i| row[i].is_finite()).collect();
    let mut vals: Vec<f64> = idx.iter().map(|&i| row[i]).collect();
    let mut removed = Vec::new();
    if vals.len() < 3 {
        return (removed, 0);
    }
    let scale = robust_scale(&vals);
    if scale == 0.0 {
        return (removed, 1);
    }
    let (lo, hi) = (o.floor * scale, DESPIKE_SCALE_CAP * scale);
    let mut ranges = vec![(0, vals.len())];
    let mut w = o.window.min(vals.len());
    for pass in 1..=o.max_passes {
        let flagged = hampel_flags(&vals, w, o.threshold, lo, hi, &ranges);
        if flagged.is_empty() {
            return (sorted(removed), pass);
        }
        // Remove the flagged positions; remember where each gap falls in the new sequence.
        let mut gaps = Vec::with_capacity(flagged.len());
        let (mut keep, mut next) = (0, 0);
        for j in 0..vals.len() {
            if next < flagged.len() && flagged[next] == j {
                removed.push(idx[j]);
                gaps.push(keep);
                next += 1;
            } else {
                idx[keep] = idx[j];
                vals[keep] = vals[j];
                keep += 1;
            }
        }
        idx.truncate(keep);
        vals.truncate(keep);
        if vals.len() < 3 {
            return (sorted(removed), pass);
        }
        let n = vals.len();
        let w_new = o.window.min(n);
        ranges = if w_new != w {
            vec![(0, n)]
        } else {
            let mut merged: Vec<(usize, usize)> = Vec::new();
            for g in gaps {
                let (a, b) = (g.saturating_sub(w), (g + w).min(n));
                match merged.last_mut() {
                    Some(last) if a <= last.1 => last.1 = last.1.max(b),
                    _ => merged.push((a, b)),
                }
            }
            merged
        };
        w = w_new;
    }
    (sorted(removed), o.max_passes)
}

fn sorted(mut v: Vec<usize>) -> Vec<usize> {
    v.sort_unstable();
    v
}

/// Removes spikes (sets them to NaN) by the Hampel criterion of the module documentation.
///
/// # Errors
/// * [`Error::InvalidParameter`] — an option outside its domain (see [`DespikeOptions`]).
/// * [`Error::InvalidData`] — every height NaN.
pub fn despike(z: Profiles, options: &DespikeOptions) -> Result<Despiked> {
    options.check()?;
    let cols = z.cols();
    if cols < 3 {
        return Err(Error::insufficient(
            "z",
            format!(
                "rows of {cols} point{} are too short to despike: the window (window={}, clipped to \
                 the row length) needs at least 3 points per row",
                if cols > 1 { "s" } else { "" },
                options.window
            ),
        ));
    }
    if z.count_finite() == 0 {
        return Err(Error::data("z", format!("all {} heights are NaN (dropouts)", z.as_slice().len())));
    }
    let rows: Vec<&[f64]> = z.iter_rows().collect();
    let per_row: Vec<(Vec<usize>, usize)> =
        parallel::install(|| rows.par_iter().map(|row| despike_row(row, options)).collect());
    let mut out = z.as_slice().to_vec();
    let mut mask = vec![false; out.len()];
    let mut removed = 0;
    let mut passes = 0;
    for (r, (cols_removed, p)) in per_row.iter().enumerate() {
        passes = passes.max(*p);
        removed += cols_removed.len();
        for &c in cols_removed {
            out[r * cols + c] = f64::NAN;
            mask[r * cols + c] = true;
        }
    }
    Ok(Despiked { z: out, mask, removed, passes })
}

#[cfg(test)]
#[path = "tests/preprocess.rs"]
mod tests;
