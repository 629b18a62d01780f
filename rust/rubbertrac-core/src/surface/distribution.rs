//! Height distribution φ(z) of a profile or scan (docs/model.md §1): moments and histogram density.
//!
//! The statistics are those of the finite heights (NaN marks a dropout), pooled over all rows of
//! a scan. With N finite heights, mean z̄ and central moments m_k = Σ (z_i − z̄)^k / N:
//!
//! ```text
//! σ        = √m_2                (population rms of the mean-removed heights, ddof = 0)
//! skewness = m_3 / m_2^(3/2)     (the biased estimator g_1, scipy.stats.skew's default)
//! kurtosis = m_4 / m_2²          (Pearson's kurtosis, 3 for a Gaussian; excess = kurtosis − 3)
//! ```
//!
//! # Numerical stability
//! Two passes, both parallel over chunks: the mean, then the sums of d, d², d³, d⁴ with
//! d = z − z̄ ("corrected two-pass": the sum of d, zero in exact arithmetic, corrects the
//! rounding of z̄). Summing powers of already-centred values avoids the catastrophic cancellation
//! of the one-pass formulas Σz² − N z̄² on heights with a large offset. The heights are first
//! divided by a power of two s near max |z| (exact; the moments are homogeneous, m_k(z) =
//! s^k m_k(z/s)), so that neither the sums nor the fourth powers overflow or underflow for any
//! finite heights (σ of ±1e200 is 1e200, not ∞).

use rayon::prelude::*;

use super::Profiles;
use crate::error::{Error, Result};
use crate::parallel;
use crate::tolerances::{CONSTANT_PROFILE_RTOL, HISTOGRAM_MAX_BINS};

/// Chunk length of the parallel reductions.
const CHUNK: usize = 1 << 15;

/// Moments of the finite heights of a profile or scan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moments {
    /// Number of finite heights N.
    pub count: usize,
    /// Mean z̄ (the mean plane), in the unit of the heights.
    pub mean: f64,
    /// Population standard deviation σ = √m_2 (ddof = 0), the rms height.
    pub sigma: f64,
    /// Skewness m_3 / m_2^(3/2); positive for a track with a long tail of high peaks.
    pub skewness: f64,
    /// Pearson kurtosis m_4 / m_2² (3 for a Gaussian; subtract 3 for the excess kurtosis).
    pub kurtosis: f64,
}

/// Sum of the finite values divided by `scale`, and their count, in parallel.
fn finite_scaled_sum(z: &[f64], scale: f64) -> (f64, usize) {
    z.par_chunks(CHUNK)
        .map(|c| c.iter().filter(|v| v.is_finite()).fold((0.0, 0usize), |(s, n), &v| (s + v / scale, n + 1)))
        .reduce(|| (0.0, 0), |a, b| (a.0 + b.0, a.1 + b.1))
}

/// Largest |z| over the finite values.
fn finite_max_abs(z: &[f64]) -> f64 {
    z.par_chunks(CHUNK)
        .map(|c| c.iter().filter(|v| v.is_finite()).fold(0.0f64, |m, &v| m.max(v.abs())))
        .reduce(|| 0.0, f64::max)
}

/// The power of two 2^e with 2^e ≤ x < 2^(e+1) for a normal x > 0, 2^−1022 for a subnormal x,
/// 1 for x = 0: dividing finite heights by it is exact and maps max |z| into [2^−52, 2).
fn power_of_two_scale(x: f64) -> f64 {
    if x == 0.0 {
        1.0
    } else if x < f64::MIN_POSITIVE {
        f64::MIN_POSITIVE
    } else {
        f64::from_bits(x.to_bits() & 0x7ff0_0000_0000_0000)
    }
}

/// Moments (mean, σ, skewness, Pearson kurtosis) of the finite heights, pooled over all rows.
///
/// # Errors
/// * [`Error::InvalidData`] — every height is NaN.
/// * [`Error::InsufficientData`] — fewer than 2 finite heights, or a constant profile
///   (σ ≤ [`CONSTANT_PROFILE_RTOL`] · max |z|): skewness and kurtosis are then undefined.
pub fn moments(z: Profiles) -> Result<Moments> {
    parallel::install(|| moments_in_pool(z.as_slice()))
}

/// [`moments`] of a slice, already on the crate's pool (NaN are dropouts; ±inf must be excluded
/// by the caller).
pub(crate) fn moments_in_pool(data: &[f64]) -> Result<Moments> {
    // Moments are homogeneous: work on u = z/s (s a power of two near max |z|, exact) so that
    // Σu and Σ(u − ū)⁴ cannot overflow or underflow, and scale σ and the mean back.
    let max_abs = finite_max_abs(data);
    let s = power_of_two_scale(max_abs);
    let (sum, n) = finite_scaled_sum(data, s);
    if n == 0 {
        return Err(Error::data("z", format!("all {} heights are NaN (dropouts)", data.len())));
    }
    if n < 2 {
        return Err(Error::insufficient("z", format!("moments need at least 2 finite heights, got {n}")));
    }
    let mean0 = sum / n as f64;
    let (s1, s2, s3, s4) = data
        .par_chunks(CHUNK)
        .map(|c| {
            let mut acc = (0.0, 0.0, 0.0, 0.0);
            for &v in c {
                if v.is_finite() {
                    let d = v / s - mean0;
                    let d2 = d * d;
                    acc.0 += d;
                    acc.1 += d2;
                    acc.2 += d2 * d;
                    acc.3 += d2 * d2;
                }
            }
            acc
        })
        .reduce(|| (0.0, 0.0, 0.0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1, a.2 + b.2, a.3 + b.3));
    let nf = n as f64;
    // Raw moments about mean0, then central moments about the corrected mean mean0 + c.
    let c = s1 / nf;
    let (r2, r3, r4) = (s2 / nf, s3 / nf, s4 / nf);
    let m2 = (r2 - c * c).max(0.0);
    let m3 = r3 - 3.0 * c * r2 + 2.0 * c * c * c;
    let m4 = r4 - 4.0 * c * r3 + 6.0 * c * c * r2 - 3.0 * c * c * c * c;
    let sigma_u = m2.sqrt();
    if sigma_u <= CONSTANT_PROFILE_RTOL * (max_abs / s) || sigma_u == 0.0 {
        return Err(Error::insufficient(
            "z",
            format!(
                "the {n} finite heights are constant (σ = {:e}, max |z| = {max_abs:e}); \
                 skewness and kurtosis are undefined",
                sigma_u * s
            ),
        ));
    }
    Ok(Moments {
        count: n,
        mean: (mean0 + c) * s,
        sigma: sigma_u * s,
        skewness: m3 / (m2 * sigma_u),
        kurtosis: m4 / (m2 * m2),
    })
}

/// A histogram of the finite heights with `bins` equal bins.
#[derive(Debug, Clone, PartialEq)]
pub struct Histogram {
    /// Bin edges, `bins + 1` values, increasing: `edges[i] = lo + i (hi − lo)/bins`, the last
    /// exactly `hi` (NumPy's `linspace`).
    pub edges: Vec<f64>,
    /// Heights per bin; every bin is half-open `[e_i, e_{i+1})` except the last, closed.
    pub counts: Vec<u64>,
    /// Probability density per bin, `counts / (width · Σ counts)`: Σ density · width = 1.
    pub density: Vec<f64>,
    /// Finite heights outside `[lo, hi]` (only with an explicit range), not in `counts`.
    pub outside: usize,
}

/// Histogram density of the finite heights over `range` (default: their min and max), with the
/// bin assignment of `numpy.histogram` (so counts agree exactly, edges included).
///
/// # Errors
/// * [`Error::InvalidParameter`] — `bins` = 0 or > [`HISTOGRAM_MAX_BINS`]; `range` not finite or
///   `lo ≥ hi`.
/// * [`Error::InvalidData`] — every height NaN.
/// * [`Error::InsufficientData`] — all finite heights equal (no automatic range), or no height
///   inside an explicit range.
pub fn histogram(z: Profiles, bins: usize, range: Option<(f64, f64)>) -> Result<Histogram> {
    if bins == 0 || bins > HISTOGRAM_MAX_BINS {
        return Err(Error::parameter("bins", bins, "between 1 and 2^26"));
    }
    let data = z.as_slice();
    parallel::install(|| {
        let (lo, hi) = match range {
            Some((lo, hi)) => {
                if !(lo.is_finite() && hi.is_finite()) || lo >= hi {
                    return Err(Error::parameter(
                        "range",
                        format!("({lo}, {hi})"),
                        "finite (lo, hi) with lo < hi",
                    ));
                }
                (lo, hi)
            }
            None => {
                let (lo, hi) = data
                    .par_chunks(CHUNK)
                    .map(|c| {
                        c.iter()
                            .filter(|v| v.is_finite())
                            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)))
                    })
                    .reduce(|| (f64::INFINITY, f64::NEG_INFINITY), |a, b| (a.0.min(b.0), a.1.max(b.1)));
                if lo > hi {
                    return Err(Error::data("z", format!("all {} heights are NaN (dropouts)", data.len())));
                }
                if lo == hi {
                    return Err(Error::insufficient(
                        "z",
                        format!("all finite heights equal {lo}; a histogram needs a range"),
                    ));
                }
                (lo, hi)
            }
        };
        let step = (hi - lo) / bins as f64;
        // a bin narrower than the smallest normal double (heights of order 1e-308 m, or a
        // range that splits into subnormal bins) has no density a float can hold
        if !(step.is_normal() && (1.0 / step).is_finite()) {
            return Err(Error::insufficient(
                "z",
                format!(
                    "the heights span {:e} m over {bins} bins: bins of {step:e} m have no finite \
                     density (heights are in metres)",
                    hi - lo
                ),
            ));
        }
        let mut edges: Vec<f64> = (0..=bins).map(|i| i as f64 * step + lo).collect();
        edges[bins] = hi;
        let denom = hi - lo;
        let nb = bins as f64;
        let edges_ref = &edges;
        let (counts, outside) = data
            .par_chunks(CHUNK)
            .fold(
                || (vec![0u64; bins], 0usize),
                |(mut counts, mut outside), c| {
                    for &v in c {
                        if !v.is_finite() {
                            continue;
                        }
                        if v < lo || v > hi {
                            outside += 1;
                            continue;
                        }
                        // numpy.histogram's rule: a guess from the linear map, corrected by the
                        // edges themselves (the map can be off by one ulp at an edge).
                        let mut i = (((v - lo) / denom) * nb) as usize;
                        if i >= bins {
                            i = bins - 1;
                        }
                        if v < edges_ref[i] && i > 0 {
                            i -= 1;
                        }
                        if i + 1 < bins && v >= edges_ref[i + 1] {
                            i += 1;
                        }
                        counts[i] += 1;
                    }
                    (counts, outside)
                },
            )
            .reduce(
                || (vec![0u64; bins], 0usize),
                |(mut a, oa), (b, ob)| {
                    a.iter_mut().zip(&b).for_each(|(x, y)| *x += y);
                    (a, oa + ob)
                },
            );
        let total: u64 = counts.iter().sum();
        if total == 0 {
            let finite = data.iter().filter(|v| v.is_finite()).count();
            if finite == 0 {
                return Err(Error::data("z", format!("all {} heights are NaN (dropouts)", data.len())));
            }
            return Err(Error::insufficient(
                "range",
                format!("none of the {finite} finite heights lies in [{lo}, {hi}]"),
            ));
        }
        let density = counts
            .iter()
            .zip(edges.windows(2))
            .map(|(&c, e)| c as f64 / (e[1] - e[0]) / total as f64)
            .collect();
        Ok(Histogram { edges, counts, density, outside })
    })
}

#[cfg(test)]
#[path = "tests/distribution.rs"]
mod tests;
