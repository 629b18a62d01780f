//! Eq. 8: the broken-line fit of a height-difference correlation, and its lag range.

use super::{
    check_abscissa, check_ordinate, check_range, check_self_affine, check_slope_significant, fit_broken_line,
    fit_hdc_eq9, in_range, log_thin, BreakAt, Plateau, SelfAffineFit,
};
use crate::error::{check_positive, Error, Result};
#[cfg(doc)]
use crate::surface::synth::{SelfAffineSpectrum, SpectrumModel};
use crate::tolerances::{
    FIT_HDC_FIRST_LAG_SAMPLES, FIT_HDC_MAX_LAG_FRACTION, FIT_HDC_MIN_CZ, FIT_MIN_SEGMENT_POINTS,
};

/// Pair counts (the `count` of a [`crate::surface::hdc::Hdc`], i64 as there) must be ≥ 0.
fn check_counts(count: &[i64]) -> Result<()> {
    match count.iter().position(|&c| c < 0) {
        Some(i) => {
            Err(Error::data("count", format!("pair counts must be >= 0, got {} at index {i}", count[i])))
        }
        None => Ok(()),
    }
}

/// The default lag range of [`fit_hdc`]: λ from [`FIT_HDC_FIRST_LAG_SAMPLES`]·dx (the first
/// lags are dominated by sensor noise and by the low-pass filtering of scanners) to
/// [`FIT_HDC_MAX_LAG_FRACTION`]·L (C_z at larger lags rests on few independent pairs, docs/model.md).
///
/// The profile length L = (n − 1)·dx (of one row for a scan) is not stored with a C_z; it is
/// recovered from the pair counts, N_k ∝ (n − k) (exact without dropouts, and unchanged by a
/// uniform dropout rate), from the first and the last lag with pairs, and is at least the
/// largest lag.
///
/// # Errors
/// Mismatched or empty inputs; no lag with pairs; a range that is empty (profile shorter than
/// 10 × 3 samples).
pub fn default_lag_range(lag: &[f64], count: &[i64], dx: f64) -> Result<(f64, f64)> {
    check_positive("dx", dx)?;
    if lag.len() != count.len() || lag.is_empty() {
        return Err(Error::data("lag, count", format!("lengths {} and {}", lag.len(), count.len())));
    }
    check_counts(count)?;
    let valid: Vec<usize> = (0..lag.len()).filter(|&i| count[i] > 0 && lag[i].is_finite()).collect();
    let (Some(&i1), Some(&i2)) = (valid.first(), valid.last()) else {
        return Err(Error::insufficient("count", "no lag has a pair of finite heights"));
    };
    let mut length = lag[i2];
    let (c1, c2) = (count[i1] as f64, count[i2] as f64);
    if i2 > i1 && c1 > c2 {
        let (k1, k2) = (lag[i1] / dx, lag[i2] / dx);
        let n = k1 + c1 * (k2 - k1) / (c1 - c2);
        length = length.max((n - 1.0) * dx);
    }
    let lo = FIT_HDC_FIRST_LAG_SAMPLES * dx;
    let hi = FIT_HDC_MAX_LAG_FRACTION * length;
    if hi <= lo {
        return Err(Error::insufficient(
            "hdc",
            format!(
                "profile too short for the default lag range: L/10 = {hi:.4e} m is not above \
                 {FIT_HDC_FIRST_LAG_SAMPLES}·dx = {lo:.4e} m (L = {length:.4e} m); pass lag_range"
            ),
        ));
    }
    Ok((lo, hi))
}

/// Fit of Eq. 8 to a height-difference correlation: D, ξ⊥, ξ∥ with standard errors.
///
/// `lag` (m, increasing), `cz` (m², NaN where undefined) and `count` (pairs N_k) are the output
/// of [`crate::surface::hdc`] with lags multiplied by `dx`. Points with `count == 0` or NaN `cz`
/// are dropped, and so are values C_z ≤ [`FIT_HDC_MIN_CZ`] (rms height differences below a
/// picometre: the rounding noise of a constant profile, not roughness). The points inside
/// `lag_range` (default [`default_lag_range`]) are thinned to about [`FIT_POINTS_PER_DECADE`](crate::tolerances::FIT_POINTS_PER_DECADE)
/// log-spaced lags (so that the many large lags of an all-lag C_z do not dominate) and fitted
/// with uniform weights in log space by [`fit_broken_line`] with x = ln λ, y = ln C_z:
/// D = (6 − b)/2, ξ⊥ = exp(c/2), ξ∥ = exp(x_b).
///
/// # Errors
/// Bad inputs (mismatched lengths, lags not positive and increasing, negative or infinite C_z);
/// fewer than 2·[`FIT_MIN_SEGMENT_POINTS`] usable lags; C_z without roughness; no plateau in
/// the range (ξ∥, ξ⊥ not determined) or no power-law part (D not determined); a fitted exponent
/// that puts D outside (2, 3) — all as [`Error::InsufficientData`] naming the lag range.
pub fn fit_hdc(
    lag: &[f64],
    cz: &[f64],
    count: &[i64],
    dx: f64,
    lag_range: Option<(f64, f64)>,
) -> Result<SelfAffineFit> {
    let pts = hdc_points(lag, cz, count, dx, lag_range)?;
    fit_hdc_points(&pts)
}

/// The log-thinned points (ln λ, ln C_z) a C_z fit uses, and the lags of the first and last.
pub(super) struct HdcPoints {
    pub(super) lag: Vec<f64>,
    pub(super) x: Vec<f64>,
    pub(super) y: Vec<f64>,
    pub(super) used: (f64, f64),
}

/// Validation, lag range, dropping and log thinning of [`fit_hdc`] (shared by
/// [`fit_hdc_eq9`]).
pub(super) fn hdc_points(
    lag: &[f64],
    cz: &[f64],
    count: &[i64],
    dx: f64,
    lag_range: Option<(f64, f64)>,
) -> Result<HdcPoints> {
    check_positive("dx", dx)?;
    if lag.len() != cz.len() || lag.len() != count.len() {
        return Err(Error::data(
            "hdc",
            format!("lag, cz and count have lengths {}, {} and {}", lag.len(), cz.len(), count.len()),
        ));
    }
    if lag.is_empty() {
        return Err(Error::data("hdc", "no lags"));
    }
    check_abscissa("lag", lag, false)?;
    check_ordinate("cz", cz)?;
    check_counts(count)?;
    let range = match lag_range {
        Some(r) => check_range("lag_range", r)?,
        None => default_lag_range(lag, count, dx)?,
    };
    let (lo, hi) = range;
    let in_lags: Vec<usize> =
        (0..lag.len()).filter(|&i| count[i] > 0 && cz[i].is_finite() && in_range(lag[i], range)).collect();
    if in_lags.is_empty() {
        return Err(Error::insufficient(
            "hdc",
            format!("no lag with a finite C_z in the lag range {lo:.4e}..{hi:.4e} m"),
        ));
    }
    let rough: Vec<usize> = in_lags.iter().copied().filter(|&i| cz[i] > FIT_HDC_MIN_CZ).collect();
    if rough.is_empty() {
        return Err(Error::insufficient(
            "hdc",
            format!(
                "C_z <= {FIT_HDC_MIN_CZ:e} m² (rms height difference below 1 pm) at every lag in \
                 {lo:.4e}..{hi:.4e} m: the profile has no roughness (constant?)"
            ),
        ));
    }
    let lags_in: Vec<f64> = rough.iter().map(|&i| lag[i]).collect();
    let pick: Vec<usize> = log_thin(&lags_in).into_iter().map(|j| rough[j]).collect();
    let min_points = 2 * FIT_MIN_SEGMENT_POINTS;
    if pick.len() < min_points {
        return Err(Error::insufficient(
            "hdc",
            format!(
                "only {} usable log-spaced lags in {lo:.4e}..{hi:.4e} m; the Eq. 8 fit needs at least \
                 {min_points} (widen lag_range or compute C_z at more lags)",
                pick.len()
            ),
        ));
    }
    let x: Vec<f64> = pick.iter().map(|&i| lag[i].ln()).collect();
    let y: Vec<f64> = pick.iter().map(|&i| cz[i].ln()).collect();
    let used = (lag[pick[0]], lag[pick[pick.len() - 1]]);
    Ok(HdcPoints { lag: pick.iter().map(|&i| lag[i]).collect(), x, y, used })
}

/// The Eq. 8 broken-line fit of [`fit_hdc`] on prepared points.
pub(super) fn fit_hdc_points(pts: &HdcPoints) -> Result<SelfAffineFit> {
    let (x, y, used) = (&pts.x, &pts.y, pts.used);
    let w = vec![1.0; x.len()];
    let line = fit_broken_line(x, y, &w, Plateau::AboveBreak)?;
    let where_ = format!("the fitted lags {:.4e}..{:.4e} m", used.0, used.1);
    match line.break_at {
        BreakAt::HighEnd => {
            return Err(Error::insufficient(
                "hdc",
                format!(
                    "C_z reaches no plateau within {where_} (best break at {:.4e} m, fewer than \
                     {FIT_MIN_SEGMENT_POINTS} points above it): ξ∥ and ξ⊥ are not determined; use \
                     larger lags (lag_range) or a longer profile",
                    line.x_break.exp()
                ),
            ))
        }
        BreakAt::LowEnd => {
            return Err(Error::insufficient(
                "hdc",
                format!(
                    "C_z shows no power-law part within {where_} (best break at {:.4e} m, fewer than \
                     {FIT_MIN_SEGMENT_POINTS} points below it): D is not determined; include smaller lags",
                    line.x_break.exp()
                ),
            ))
        }
        BreakAt::Interior => {}
    }
    check_slope_significant(&line, "hdc", &where_)?;
    let d = (6.0 - line.b) / 2.0;
    check_self_affine("hdc", d, line.b, "6 − 2D", &where_)?;
    let cov = &line.covariance;
    let xi_perp = (line.c / 2.0).exp();
    let xi_par = line.x_break.exp();
    Ok(SelfAffineFit {
        d,
        xi_perp,
        xi_par,
        d_err: cov[1][1].sqrt() / 2.0,
        xi_perp_err: xi_perp * cov[0][0].sqrt() / 2.0,
        xi_par_err: xi_par * cov[2][2].sqrt(),
        range: used,
        n_points: line.n_points,
        rms_log_residual: line.rms_residual,
    })
}

/// The C_z model of a height-difference-correlation fit ([`fit_hdc_model`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HdcModel {
    /// Eq. 8's broken line: [`fit_hdc`].
    Eq8,
    /// The C_z implied by Eq. 9's spectrum: [`fit_hdc_eq9`].
    Eq9,
}

/// [`fit_hdc`] (Eq. 8) or [`fit_hdc_eq9`] (the C_z implied by Eq. 9), by `model`.
///
/// # Errors
/// Those of the chosen fit.
pub fn fit_hdc_model(
    lag: &[f64],
    cz: &[f64],
    count: &[i64],
    dx: f64,
    lag_range: Option<(f64, f64)>,
    model: HdcModel,
) -> Result<SelfAffineFit> {
    match model {
        HdcModel::Eq8 => fit_hdc(lag, cz, count, dx, lag_range),
        HdcModel::Eq9 => fit_hdc_eq9(lag, cz, count, dx, lag_range),
    }
}
