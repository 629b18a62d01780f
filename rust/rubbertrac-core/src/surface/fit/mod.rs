//! Self-affine descriptors D, ξ⊥, ξ∥ from the height-difference correlation (Eq. 8) or the
//! power spectrum (Eq. 9) of a road track.
//!
//! # The models
//!
//! Eq. 8 (height-difference correlation, lags λ in metres):
//!
//! ```text
//! C_z(λ) = ξ⊥² (λ/ξ∥)^(6−2D)   for λ < ξ∥,      C_z(λ) = ξ⊥² = 2σ²   for λ ≥ ξ∥
//! ```
//!
//! Eq. 9 (one-sided PSD, f in cycles per metre, f_min = 1/ξ∥, topothesy k = (3 − D) ξ⊥² ξ∥):
//!
//! ```text
//! S(f) = k (f/f_min)^(2D−7)   for f > f_min,    S(f) = k   for f ≤ f_min
//! ```
//!
//! In log–log coordinates both are a broken line of two segments, one of them flat:
//!
//! ```text
//! y = c + b·min(x − x_b, 0)   (flat above the break)  Eq. 8: x = ln λ, y = ln C_z,
//!                                                      b = 6 − 2D, c = 2 ln ξ⊥, x_b = ln ξ∥
//! y = c + b·max(x − x_b, 0)   (flat below the break)  Eq. 9: x = ln f, y = ln S,
//!                                                      b = 2D − 7, c = ln k, x_b = ln f_min
//! ```
//!
//! so both fits are one routine, [`fit_broken_line`]: weighted least squares in (c, b, x_b).
//! For a fixed break x_b the model is linear in (c, b) and solved in closed form (2 × 2 normal
//! equations). Within one interval between consecutive data abscissae the split of the points
//! between the two segments is fixed and the residual sum of squares smooth in x_b: each interval
//! is scanned (ends and midpoint) and refined by Brent's bracketed minimisation (tolerance
//! [`FIT_BREAK_XTOL`]), which finds the global optimum.
//!
//! The break may end up at either end of the data (a pure power law, or a pure plateau); then the
//! descriptor it would determine is *not determined*, and [`fit_hdc`] / [`fit_psd`] return an
//! [`Error::InsufficientData`] naming the range fitted, never a silent number.
//!
//! # Standard errors
//!
//! From the Gauss–Newton covariance s² (JᵀWJ)⁻¹ of (c, b, x_b) at the optimum, with
//! s² = Σ w r² / (n − 3), propagated linearly to D, ξ⊥ and ξ∥. The residuals of C_z at
//! neighbouring lags are strongly correlated (they share most of their pairs), so for the C_z
//! fit these are not the errors of independent points: against the scatter over independent
//! synthetic tracks ξ⊥'s error was 3–5× too small (D's and ξ∥'s of the right size, s² being
//! inflated by the misfit of Eq. 8's corner). The binned periodogram values of the PSD fit are
//! independent, and there the errors matched the scatter.

mod broken_line;
mod eq8;
mod eq9;
mod psd;

pub use broken_line::{fit_broken_line, BreakAt, BrokenLine, Plateau};
pub use eq8::{default_lag_range, fit_hdc, fit_hdc_model, HdcModel};
pub use eq9::fit_hdc_eq9;
pub use psd::{default_frequency_range, fit_psd};

use crate::error::{Error, Result};
#[cfg(doc)]
use crate::tolerances::FIT_BREAK_XTOL;
use crate::tolerances::{FIT_MIN_SLOPE_SIGNIFICANCE, FIT_POINTS_PER_DECADE, FIT_RANGE_SLACK};

/// D, ξ⊥, ξ∥ with standard errors, from [`fit_hdc`] or [`fit_psd`].
#[derive(Debug, Clone, PartialEq)]
pub struct SelfAffineFit {
    /// Fractal dimension D, in (2, 3).
    pub d: f64,
    /// Vertical cut-off length ξ⊥ (m): C_z's plateau is ξ⊥² = 2σ².
    pub xi_perp: f64,
    /// Horizontal cut-off length ξ∥ (m): the break of Eq. 8, 1/f_min of Eq. 9.
    pub xi_par: f64,
    /// Standard error of D (Gauss–Newton; see the module docs for how far to trust it).
    pub d_err: f64,
    /// Standard error of ξ⊥ (m).
    pub xi_perp_err: f64,
    /// Standard error of ξ∥ (m).
    pub xi_par_err: f64,
    /// Lags (m) of the first and last point fitted; for [`fit_psd`] the wavelengths 1/f (m) of
    /// the highest and lowest frequency fitted.
    pub range: (f64, f64),
    /// Number of points fitted (after log-spaced thinning or binning).
    pub n_points: usize,
    /// Weighted rms residual of ln C_z (or ln S) about the fitted broken line.
    pub rms_log_residual: f64,
}

/// Checks the abscissa of a fit (lags or frequencies): finite, > 0 (≥ 0 with `allow_zero`)
/// and strictly increasing.
fn check_abscissa(name: &'static str, x: &[f64], allow_zero: bool) -> Result<()> {
    let ok = |v: f64| v.is_finite() && (v > 0.0 || (allow_zero && v == 0.0));
    if let Some((i, v)) = x.iter().enumerate().find(|(_, v)| !ok(**v)) {
        let bound = if allow_zero { ">= 0" } else { "> 0" };
        return Err(Error::data(name, format!("values must be finite and {bound}, got {v} at index {i}")));
    }
    if let Some(i) = x.windows(2).position(|p| p[1] <= p[0]) {
        return Err(Error::data(name, format!("must be increasing, got {} then {}", x[i], x[i + 1])));
    }
    Ok(())
}

/// Checks the ordinate of a fit (C_z or S): ≥ 0 or NaN (missing), never infinite.
fn check_ordinate(name: &'static str, y: &[f64]) -> Result<()> {
    match y.iter().enumerate().find(|(_, v)| v.is_infinite() || **v < 0.0) {
        Some((i, v)) => Err(Error::data(name, format!("values must be >= 0 or NaN, got {v} at index {i}"))),
        None => Ok(()),
    }
}

fn check_range(name: &'static str, r: (f64, f64)) -> Result<(f64, f64)> {
    let (lo, hi) = r;
    if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && hi > lo) {
        return Err(Error::parameter(name, format!("({lo}, {hi})"), "(lo, hi) with 0 < lo < hi, finite"));
    }
    Ok(r)
}

fn in_range(v: f64, (lo, hi): (f64, f64)) -> bool {
    v >= lo * (1.0 - FIT_RANGE_SLACK) && v <= hi * (1.0 + FIT_RANGE_SLACK)
}

/// Indices of `x` (increasing) nearest to a log-uniform grid of [`FIT_POINTS_PER_DECADE`]
/// points per decade from the first to the last value, without duplicates: all points where
/// they are sparser than the grid (small lags), one per grid step where they are denser.
fn log_thin(x: &[f64]) -> Vec<usize> {
    let (Some(&first), Some(&last)) = (x.first(), x.last()) else {
        return Vec::new();
    };
    let step = std::f64::consts::LN_10 / FIT_POINTS_PER_DECADE;
    let (l0, l1) = (first.ln(), last.ln());
    let n_grid = ((l1 - l0) / step).floor() as usize + 1;
    let mut out: Vec<usize> = Vec::with_capacity(n_grid + 1);
    let mut j = 0usize;
    for g in 0..=n_grid {
        let t = (l0 + g as f64 * step).min(l1);
        while j + 1 < x.len() && (x[j + 1].ln() - t).abs() <= (x[j].ln() - t).abs() {
            j += 1;
        }
        if out.last() != Some(&j) {
            out.push(j);
        }
    }
    if out.last() != Some(&(x.len() - 1)) {
        out.push(x.len() - 1);
    }
    out
}

/// A slope within [`FIT_MIN_SLOPE_SIGNIFICANCE`] standard errors of 0 is a plateau with noise,
/// not a power law: D is not determined.
fn check_slope_significant(line: &BrokenLine, name: &'static str, where_: &str) -> Result<()> {
    let sb = line.covariance[1][1].sqrt();
    if line.b.abs() > FIT_MIN_SLOPE_SIGNIFICANCE * sb {
        return Ok(());
    }
    Err(Error::insufficient(
        name,
        format!(
            "no significant power law within {where_}: the fitted slope {:.3e} ± {sb:.1e} is within \
             {FIT_MIN_SLOPE_SIGNIFICANCE} standard errors of 0 (a plateau with noise); D is not determined",
            line.b
        ),
    ))
}

fn check_self_affine(name: &'static str, d: f64, b: f64, slope_name: &str, where_: &str) -> Result<()> {
    if d > 2.0 && d < 3.0 {
        return Ok(());
    }
    Err(Error::insufficient(
        name,
        format!(
            "the fitted log-log slope {slope_name} = {b:.4} gives D = {d:.4}, outside (2, 3): the data are \
             not self-affine within {where_} ({}))",
            if d <= 2.0 { "too smooth" } else { "not increasing: noise?" }
        ),
    ))
}
#[cfg(test)]
#[path = "../tests/fit.rs"]
mod tests;
