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

use nalgebra::{Matrix3, Vector3};

use crate::error::{check_positive, Error, Result};
use crate::numerics::brent_minimize;
use crate::surface::synth::{flat_power_law_hdc, TailIntegral};
#[cfg(doc)]
use crate::surface::synth::{SelfAffineSpectrum, SpectrumModel};
use crate::tolerances::{
    FIT_BREAK_XTOL, FIT_EQ9_D_MARGIN, FIT_EQ9_FD_STEP, FIT_EQ9_LM_MU0, FIT_EQ9_LM_MU_MAX, FIT_EQ9_LM_MU_MIN,
    FIT_EQ9_MAX_ITER, FIT_EQ9_START_D_SHIFT, FIT_EQ9_START_XI_PAR_FACTOR, FIT_EQ9_XTOL,
    FIT_HDC_FIRST_LAG_SAMPLES, FIT_HDC_MAX_LAG_FRACTION, FIT_HDC_MIN_CZ, FIT_MIN_SEGMENT_POINTS,
    FIT_MIN_SLOPE_SIGNIFICANCE, FIT_POINTS_PER_DECADE, FIT_PSD_MIN_BIN_VALUES, FIT_RANGE_SLACK,
};

/// Which side of the break the flat segment lies on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Plateau {
    /// `y = c + b·min(x − x_b, 0)`: sloped below the break, flat above (Eq. 8 in ln λ).
    AboveBreak,
    /// `y = c + b·max(x − x_b, 0)`: flat below the break, sloped above (Eq. 9 in ln f).
    BelowBreak,
}

/// Where the best break lies relative to the data.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BreakAt {
    /// Both segments hold at least [`FIT_MIN_SEGMENT_POINTS`] points: all three parameters are
    /// determined.
    Interior,
    /// Fewer than [`FIT_MIN_SEGMENT_POINTS`] points lie below the break.
    LowEnd,
    /// Fewer than [`FIT_MIN_SEGMENT_POINTS`] points lie above the break.
    HighEnd,
}

/// A least-squares broken line `y = c + b·min(x − x_b, 0)` or `y = c + b·max(x − x_b, 0)`.
#[derive(Debug, Clone, PartialEq)]
pub struct BrokenLine {
    /// Level of the flat segment.
    pub c: f64,
    /// Slope of the sloped segment.
    pub b: f64,
    /// Abscissa of the break.
    pub x_break: f64,
    /// Gauss–Newton covariance of (c, b, x_break), s² (JᵀWJ)⁻¹; NaN unless
    /// [`BreakAt::Interior`].
    pub covariance: [[f64; 3]; 3],
    /// Number of points fitted.
    pub n_points: usize,
    /// Points on the flat segment (abscissa on the flat side of the break).
    pub n_flat: usize,
    /// Weighted rms residual sqrt(Σ w r² / Σ w).
    pub rms_residual: f64,
    /// Where the break lies.
    pub break_at: BreakAt,
}

/// Sums of the linear least-squares problem y = c + b u at a fixed break.
struct LinearFit {
    sse: f64,
    c: f64,
    b: f64,
}

struct Problem<'a> {
    x: &'a [f64],
    y: &'a [f64],
    w: &'a [f64],
    plateau: Plateau,
}

impl Problem<'_> {
    /// u(x) = min(x − x_b, 0) or max(x − x_b, 0): the distance from the break on the sloped side.
    fn u(&self, x: f64, xb: f64) -> f64 {
        match self.plateau {
            Plateau::AboveBreak => (x - xb).min(0.0),
            Plateau::BelowBreak => (x - xb).max(0.0),
        }
    }

    /// Closed-form weighted least squares of y = c + b u at a fixed break (centred sums).
    fn linear(&self, xb: f64) -> LinearFit {
        let (mut sw, mut su, mut sy) = (0.0, 0.0, 0.0);
        for ((&x, &y), &w) in self.x.iter().zip(self.y).zip(self.w) {
            sw += w;
            su += w * self.u(x, xb);
            sy += w * y;
        }
        let (um, ym) = (su / sw, sy / sw);
        let (mut suu, mut suy) = (0.0, 0.0);
        for ((&x, &y), &w) in self.x.iter().zip(self.y).zip(self.w) {
            let du = self.u(x, xb) - um;
            suu += w * du * du;
            suy += w * du * (y - ym);
        }
        // All points on the flat side: the slope is not identified and the fit is a constant.
        let b = if suu > 0.0 { suy / suu } else { 0.0 };
        let c = ym - b * um;
        let sse = self
            .x
            .iter()
            .zip(self.y)
            .zip(self.w)
            .map(|((&x, &y), &w)| {
                let r = y - c - b * self.u(x, xb);
                w * r * r
            })
            .sum();
        LinearFit { sse, c, b }
    }

    fn n_flat(&self, xb: f64) -> usize {
        match self.plateau {
            Plateau::AboveBreak => self.x.iter().filter(|&&x| x >= xb).count(),
            Plateau::BelowBreak => self.x.iter().filter(|&&x| x <= xb).count(),
        }
    }
}

/// The SSE at a break inside one interval between consecutive abscissae, where the set of
/// sloped points is fixed, in O(1) per evaluation and without cancellation in the sums.
///
/// With y centred on its weighted mean (Σwy = 0) and the sloped points' offsets
/// e_i = x_i − x̄_s from their own weighted mean, u_i = e_i + δ with δ = x̄_s − x_b, so
/// Σwu = W_s δ, Σwu² = V_s + W_s δ², Σwuy = C_s + δ Y_s (V_s = Σwe², C_s = Σwey, Y_s = Σwy
/// over the sloped points). The 2 × 2 normal equations then give
/// SSE = Y₂ − W (Σwuy)² / det with det = W V_s + W_s δ² (W − W_s), a sum of non-negative terms.
struct IntervalSse {
    w: f64,
    y2: f64,
    ws: f64,
    x_mean: f64,
    vs: f64,
    ys: f64,
    cs: f64,
}

impl IntervalSse {
    /// The interval's sloped points are `sloped` (indices into the problem), y centred by `y0`.
    fn new(p: &Problem, sloped: std::ops::Range<usize>, y0: f64, w: f64, y2: f64) -> Self {
        let (xs, ys, wsl) = (&p.x[sloped.clone()], &p.y[sloped.clone()], &p.w[sloped]);
        let ws: f64 = wsl.iter().sum();
        if ws <= 0.0 {
            return IntervalSse { w, y2, ws: 0.0, x_mean: 0.0, vs: 0.0, ys: 0.0, cs: 0.0 };
        }
        let x_mean = xs.iter().zip(wsl).map(|(x, w)| w * x).sum::<f64>() / ws;
        let (mut vs, mut sy, mut cs) = (0.0, 0.0, 0.0);
        for ((&x, &y), &wi) in xs.iter().zip(ys).zip(wsl) {
            let (e, yc) = (x - x_mean, y - y0);
            vs += wi * e * e;
            sy += wi * yc;
            cs += wi * e * yc;
        }
        IntervalSse { w, y2, ws, x_mean, vs, ys: sy, cs }
    }

    fn sse(&self, xb: f64) -> f64 {
        if self.ws <= 0.0 {
            return self.y2;
        }
        let delta = self.x_mean - xb;
        let suy = self.cs + delta * self.ys;
        let det = self.w * self.vs + self.ws * delta * delta * (self.w - self.ws);
        if det <= 0.0 {
            return self.y2;
        }
        (self.y2 - self.w * suy * suy / det).max(0.0)
    }
}

/// Weighted least-squares fit of a two-segment broken line with one flat segment:
/// `y = c + b·min(x − x_b, 0)` ([`Plateau::AboveBreak`]) or `y = c + b·max(x − x_b, 0)`
/// ([`Plateau::BelowBreak`]), minimising Σ w (y − model)² over (c, b, x_b) with x_b in
/// [min x, max x].
///
/// For a fixed break (c, b) are the closed-form solution of the 2 × 2 normal equations. Inside
/// each interval between consecutive distinct abscissae the split of the points between the
/// segments is fixed and the SSE smooth in x_b: every interval is scanned (ends and midpoint)
/// and refined by Brent's minimisation to the tolerance [`FIT_BREAK_XTOL`] (relative, in units
/// of x) with an O(1) SSE from the interval's sums, and the best one and its neighbours once more
/// with the two-pass SSE of the residuals. The result is the global least-squares optimum over
/// x_b in [min x, max x]; the cost is O(n²) for the sums plus O(1) per Brent iteration. The covariance is the
/// Gauss–Newton s² (JᵀWJ)⁻¹ with J = ∂model/∂(c, b, x_b) and s² = Σ w r²/(n − 3); it is
/// computed only when both segments hold at least [`FIT_MIN_SEGMENT_POINTS`] points
/// ([`BreakAt::Interior`]), else NaN.
///
/// # Errors
/// Lengths differ; fewer than 2·[`FIT_MIN_SEGMENT_POINTS`] points; non-finite x or y; weights
/// not finite and > 0; x not non-decreasing; all x equal; a singular Gauss–Newton matrix at an
/// interior break (collinear data).
pub fn fit_broken_line(x: &[f64], y: &[f64], w: &[f64], plateau: Plateau) -> Result<BrokenLine> {
    if y.len() != x.len() || w.len() != x.len() {
        return Err(Error::data(
            "x, y, w",
            format!("lengths differ: {}, {} and {}", x.len(), y.len(), w.len()),
        ));
    }
    let min_points = 2 * FIT_MIN_SEGMENT_POINTS;
    if x.len() < min_points {
        return Err(Error::insufficient(
            "x",
            format!("a broken-line fit needs at least {min_points} points, got {}", x.len()),
        ));
    }
    if let Some((i, v)) = x.iter().zip(y).enumerate().find(|(_, (a, b))| !a.is_finite() || !b.is_finite()) {
        return Err(Error::data("x, y", format!("non-finite point ({}, {}) at index {i}", v.0, v.1)));
    }
    if let Some((i, v)) = w.iter().enumerate().find(|(_, v)| !(v.is_finite() && **v > 0.0)) {
        return Err(Error::data("w", format!("weights must be finite and > 0, got {v} at index {i}")));
    }
    if let Some(i) = x.windows(2).position(|p| p[1] < p[0]) {
        return Err(Error::data("x", format!("must be non-decreasing, got {} then {}", x[i], x[i + 1])));
    }
    let mut xs: Vec<f64> = x.to_vec();
    xs.dedup();
    if xs.len() < 2 {
        return Err(Error::insufficient("x", "all abscissae are equal; a slope needs two distinct values"));
    }
    let p = Problem { x, y, w, plateau };

    // 1. Every interval between consecutive distinct abscissae: the split of the points is
    //    fixed inside it and the SSE smooth in x_b. Scan its end points and midpoint, and refine
    //    it by Brent, with the O(1) SSE of [`IntervalSse`].
    let sw: f64 = w.iter().sum();
    let y0 = y.iter().zip(w).map(|(y, w)| w * y).sum::<f64>() / sw;
    let y2: f64 = y.iter().zip(w).map(|(y, w)| w * (y - y0) * (y - y0)).sum();
    let n = x.len();
    let mut ranked: Vec<(f64, usize)> = Vec::with_capacity(xs.len() - 1);
    for (i, iv) in xs.windows(2).enumerate() {
        let (a, b) = (iv[0], iv[1]);
        // Sloped inside (a, b): x ≤ a (flat above the break) or x ≥ b (flat below).
        let sloped = match plateau {
            Plateau::AboveBreak => 0..x.partition_point(|&v| v <= a),
            Plateau::BelowBreak => x.partition_point(|&v| v < b)..n,
        };
        let part = IntervalSse::new(&p, sloped, y0, sw, y2);
        let scan = [a, 0.5 * (a + b), b].iter().map(|&t| part.sse(t)).fold(f64::INFINITY, f64::min);
        let (_, refined) = brent_minimize(|t| part.sse(t), a, b, FIT_BREAK_XTOL)?;
        ranked.push((scan.min(refined), i));
    }
    ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
    // 2. The best interval and its neighbours again with the two-pass SSE of the residuals
    //    (the O(1) form loses digits to cancellation when the residuals are tiny).
    let mut best = (f64::INFINITY, xs[0]);
    let i0 = ranked[0].1;
    for i in i0.saturating_sub(1)..=(i0 + 1).min(xs.len() - 2) {
        let (xb, sse) = brent_minimize(|t| p.linear(t).sse, xs[i], xs[i + 1], FIT_BREAK_XTOL)?;
        if sse < best.0 {
            best = (sse, xb);
        }
    }
    let xb = best.1;
    let lin = p.linear(xb);
    let n_flat = p.n_flat(xb);
    let rms_residual = (lin.sse / sw).sqrt();
    let (low, high) = match plateau {
        Plateau::AboveBreak => (n - n_flat, n_flat),
        Plateau::BelowBreak => (n_flat, n - n_flat),
    };
    let break_at = if low < FIT_MIN_SEGMENT_POINTS {
        BreakAt::LowEnd
    } else if high < FIT_MIN_SEGMENT_POINTS {
        BreakAt::HighEnd
    } else {
        BreakAt::Interior
    };
    let mut covariance = [[f64::NAN; 3]; 3];
    if break_at == BreakAt::Interior {
        // J rows: ∂/∂c = 1, ∂/∂b = u, ∂/∂x_b = −b on the sloped side (u ≠ 0 there), 0 on the flat.
        let mut jtj = Matrix3::<f64>::zeros();
        for (&xi, &wi) in x.iter().zip(w) {
            let u = p.u(xi, xb);
            let sloped = match plateau {
                Plateau::AboveBreak => xi < xb,
                Plateau::BelowBreak => xi > xb,
            };
            let row = [1.0, u, if sloped { -lin.b } else { 0.0 }];
            for r in 0..3 {
                for c in 0..3 {
                    jtj[(r, c)] += wi * row[r] * row[c];
                }
            }
        }
        let inv = jtj.try_inverse().ok_or_else(|| {
            Error::insufficient("x, y", "the Gauss–Newton matrix is singular: the break is not determined")
        })?;
        let s2 = lin.sse / (n as f64 - 3.0);
        for (r, row) in covariance.iter_mut().enumerate() {
            for (c, v) in row.iter_mut().enumerate() {
                *v = s2 * inv[(r, c)];
            }
        }
    }
    Ok(BrokenLine {
        c: lin.c,
        b: lin.b,
        x_break: xb,
        covariance,
        n_points: n,
        n_flat,
        rms_residual,
        break_at,
    })
}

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
pub fn default_lag_range(lag: &[f64], count: &[u64], dx: f64) -> Result<(f64, f64)> {
    check_positive("dx", dx)?;
    if lag.len() != count.len() || lag.is_empty() {
        return Err(Error::data("lag, count", format!("lengths {} and {}", lag.len(), count.len())));
    }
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

/// Fit of Eq. 8 to a height-difference correlation: D, ξ⊥, ξ∥ with standard errors.
///
/// `lag` (m, increasing), `cz` (m², NaN where undefined) and `count` (pairs N_k) are the output
/// of [`crate::surface::hdc`] with lags multiplied by `dx`. Points with `count == 0` or NaN `cz`
/// are dropped, and so are values C_z ≤ [`FIT_HDC_MIN_CZ`] (rms height differences below a
/// picometre: the rounding noise of a constant profile, not roughness). The points inside
/// `lag_range` (default [`default_lag_range`]) are thinned to about [`FIT_POINTS_PER_DECADE`]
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
    count: &[u64],
    dx: f64,
    lag_range: Option<(f64, f64)>,
) -> Result<SelfAffineFit> {
    let pts = hdc_points(lag, cz, count, dx, lag_range)?;
    fit_hdc_points(&pts)
}

/// The log-thinned points (ln λ, ln C_z) a C_z fit uses, and the lags of the first and last.
struct HdcPoints {
    lag: Vec<f64>,
    x: Vec<f64>,
    y: Vec<f64>,
    used: (f64, f64),
}

/// Validation, lag range, dropping and log thinning of [`fit_hdc`] (shared by
/// [`fit_hdc_eq9`]).
fn hdc_points(
    lag: &[f64],
    cz: &[f64],
    count: &[u64],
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
fn fit_hdc_points(pts: &HdcPoints) -> Result<SelfAffineFit> {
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
    count: &[u64],
    dx: f64,
    lag_range: Option<(f64, f64)>,
    model: HdcModel,
) -> Result<SelfAffineFit> {
    match model {
        HdcModel::Eq8 => fit_hdc(lag, cz, count, dx, lag_range),
        HdcModel::Eq9 => fit_hdc_eq9(lag, cz, count, dx, lag_range),
    }
}

/// Fit of the C_z implied by Eq. 9's spectrum to a height-difference correlation: D, ξ⊥, ξ∥
/// with standard errors.
///
/// The model is [`SelfAffineSpectrum::hdc`] of the [`SpectrumModel::Eq9`] spectrum,
///
/// ```text
/// C_z(λ) = 2 ∫₀^∞ S(f) (1 − cos 2πfλ) df = 2 (3 − D) ξ⊥² [(1 − sin a/a) + I_β(a)],
/// a = 2πλ/ξ∥,  β = 7 − 2D,  I_β(a) = ∫₁^∞ u^(−β) (1 − cos au) du
/// ```
///
/// (the PSD k for f ≤ 1/ξ∥ and k (f ξ∥)^(−β) above, k = (3 − D) ξ⊥² ξ∥; I_β by
/// [`crate::surface::synth::tail_integral`]). It bends smoothly into its plateau
/// ξ⊥² (1 + 2(3 − D)), where Eq. 8 has a corner at ξ⊥².
///
/// The points are those of [`fit_hdc`] (same validation, default lag range, dropping and log
/// thinning, uniform weights in ln C_z). (D, ln ξ⊥, ln ξ∥) minimise Σ (ln C_z − ln model)² by
/// Levenberg–Marquardt (Marquardt's diagonal scaling; ∂/∂ ln ξ⊥ = 2 exactly, ∂/∂D and
/// ∂/∂ ln ξ∥ by central differences of step [`FIT_EQ9_FD_STEP`]; D kept in
/// (2 + [`FIT_EQ9_D_MARGIN`], 3 − [`FIT_EQ9_D_MARGIN`]); converged when every step component
/// is below [`FIT_EQ9_XTOL`]), from two starts, keeping the better: the Eq. 8 fit corrected by
/// its measured bias on Eq. 9-shaped tracks (D − [`FIT_EQ9_START_D_SHIFT`],
/// ξ∥ × [`FIT_EQ9_START_XI_PAR_FACTOR`], ξ⊥ from the plateau ξ⊥² (1 + 2(3 − D))), and the
/// Eq. 8 fit itself. Standard errors from s² (JᵀJ)⁻¹, s² = SSE/(n − 3): lower bounds, as for
/// Eq. 8 (the residuals at neighbouring lags are correlated).
///
/// # Errors
/// Those of [`fit_hdc`] (the Eq. 8 fit is the start); fewer than [`FIT_MIN_SEGMENT_POINTS`]
/// lags at or above ξ∥ (no plateau: ξ∥, ξ⊥ not determined) or at or below ξ∥/(2π) (no
/// power-law part: D not determined); D at the edge of (2, 3); a singular JᵀJ;
/// [`Error::NoConvergence`] after [`FIT_EQ9_MAX_ITER`] iterations.
pub fn fit_hdc_eq9(
    lag: &[f64],
    cz: &[f64],
    count: &[u64],
    dx: f64,
    lag_range: Option<(f64, f64)>,
) -> Result<SelfAffineFit> {
    let pts = hdc_points(lag, cz, count, dx, lag_range)?;
    let eq8 = fit_hdc_points(&pts)?;
    let lo = 2.0 + FIT_EQ9_D_MARGIN;
    let hi = 3.0 - FIT_EQ9_D_MARGIN;
    let d0 = (eq8.d - FIT_EQ9_START_D_SHIFT).clamp(lo + 0.05, hi - 0.05);
    let starts = [
        [
            d0,
            (eq8.xi_perp / (1.0 + 2.0 * (3.0 - d0)).sqrt()).ln(),
            (eq8.xi_par * FIT_EQ9_START_XI_PAR_FACTOR).ln(),
        ],
        [eq8.d.clamp(lo + 0.05, hi - 0.05), eq8.xi_perp.ln(), eq8.xi_par.ln()],
    ];
    let mut best: Option<Lm> = None;
    let mut last_err = None;
    for s in starts {
        match levenberg_marquardt(&pts, s) {
            Ok(r) => {
                if best.as_ref().is_none_or(|b| r.sse < b.sse) {
                    best = Some(r);
                }
            }
            Err(e) => last_err = Some(e),
        }
    }
    let fit = match (best, last_err) {
        (Some(b), _) => b,
        (None, Some(e)) => return Err(e),
        (None, None) => return Err(Error::insufficient("hdc", "no start for the Eq. 9 fit")),
    };
    let [d, ln_perp, ln_par] = fit.theta;
    let (xi_perp, xi_par) = (ln_perp.exp(), ln_par.exp());
    let where_ = format!("the fitted lags {:.4e}..{:.4e} m", pts.used.0, pts.used.1);
    // The iteration keeps D inside (lo, hi); a result within one more margin is at the edge.
    if d < lo + FIT_EQ9_D_MARGIN || d > hi - FIT_EQ9_D_MARGIN {
        return Err(Error::insufficient(
            "hdc",
            format!(
                "the Eq. 9 fit within {where_} ran to the edge of the self-affine domain (D = {d:.4}): the \
                 data are not self-affine there"
            ),
        ));
    }
    let n_above = pts.lag.iter().filter(|&&l| l >= xi_par).count();
    if n_above < FIT_MIN_SEGMENT_POINTS {
        return Err(Error::insufficient(
            "hdc",
            format!(
                "C_z reaches no plateau within {where_} (Eq. 9 fit: ξ∥ = {xi_par:.4e} m, fewer than \
                 {FIT_MIN_SEGMENT_POINTS} lags above it): ξ∥ and ξ⊥ are not determined; use larger lags \
                 (lag_range) or a longer profile"
            ),
        ));
    }
    let bend = xi_par / (2.0 * std::f64::consts::PI);
    let n_below = pts.lag.iter().filter(|&&l| l <= bend).count();
    if n_below < FIT_MIN_SEGMENT_POINTS {
        return Err(Error::insufficient(
            "hdc",
            format!(
                "C_z shows no power-law part within {where_} (Eq. 9 fit: ξ∥/(2π) = {bend:.4e} m, fewer \
                 than {FIT_MIN_SEGMENT_POINTS} lags below it): D is not determined; include smaller lags"
            ),
        ));
    }
    let n = pts.x.len();
    let inv = fit.jtj.try_inverse().ok_or_else(|| {
        Error::insufficient("hdc", format!("the Eq. 9 fit's JᵀJ is singular within {where_}"))
    })?;
    let s2 = fit.sse / (n as f64 - 3.0);
    let var = |i: usize| (s2 * inv[(i, i)]).max(0.0);
    Ok(SelfAffineFit {
        d,
        xi_perp,
        xi_par,
        d_err: var(0).sqrt(),
        xi_perp_err: xi_perp * var(1).sqrt(),
        xi_par_err: xi_par * var(2).sqrt(),
        range: pts.used,
        n_points: n,
        rms_log_residual: (fit.sse / n as f64).sqrt(),
    })
}

/// A converged Levenberg–Marquardt fit of [`fit_hdc_eq9`].
struct Lm {
    theta: [f64; 3],
    sse: f64,
    jtj: Matrix3<f64>,
}

/// ln C_z of the Eq. 9-implied model at θ = (D, ln ξ⊥, ln ξ∥) at the lags, into `out`.
fn eq9_log_model(theta: &[f64; 3], lag: &[f64], out: &mut [f64]) -> Result<()> {
    let [d, ln_perp, ln_par] = *theta;
    let tail = TailIntegral::new(7.0 - 2.0 * d)?;
    let (xi_perp, xi_par) = (ln_perp.exp(), ln_par.exp());
    let (level, corner) = ((3.0 - d) * xi_perp * xi_perp * xi_par, 1.0 / xi_par);
    for (o, &l) in out.iter_mut().zip(lag) {
        *o = flat_power_law_hdc(&tail, level, corner, l).ln();
    }
    Ok(())
}

fn sse_of(y: &[f64], m: &[f64]) -> f64 {
    y.iter().zip(m).map(|(y, m)| (y - m) * (y - m)).sum()
}

/// Levenberg–Marquardt in θ = (D, ln ξ⊥, ln ξ∥) for [`fit_hdc_eq9`] (see its docs).
fn levenberg_marquardt(pts: &HdcPoints, start: [f64; 3]) -> Result<Lm> {
    let (lag, y) = (&pts.lag, &pts.y);
    let n = lag.len();
    let (d_lo, d_hi) = (2.0 + FIT_EQ9_D_MARGIN, 3.0 - FIT_EQ9_D_MARGIN);
    let mut theta = start;
    let mut model = vec![0.0; n];
    eq9_log_model(&theta, lag, &mut model)?;
    let mut sse = sse_of(y, &model);
    let (mut jac, mut plus, mut minus, mut trial) =
        (vec![[0.0; 3]; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut mu = FIT_EQ9_LM_MU0;
    let jacobian =
        |theta: &[f64; 3], jac: &mut [[f64; 3]], plus: &mut [f64], minus: &mut [f64]| -> Result<()> {
            for row in jac.iter_mut() {
                row[1] = 2.0;
            }
            for p in [0usize, 2] {
                let (mut tp, mut tm) = (*theta, *theta);
                tp[p] += FIT_EQ9_FD_STEP;
                tm[p] -= FIT_EQ9_FD_STEP;
                eq9_log_model(&tp, lag, plus)?;
                eq9_log_model(&tm, lag, minus)?;
                for ((row, a), b) in jac.iter_mut().zip(plus.iter()).zip(minus.iter()) {
                    row[p] = (a - b) / (2.0 * FIT_EQ9_FD_STEP);
                }
            }
            Ok(())
        };
    let normal = |jac: &[[f64; 3]], model: &[f64]| {
        let mut a = Matrix3::<f64>::zeros();
        let mut g = Vector3::<f64>::zeros();
        for ((row, m), yi) in jac.iter().zip(model).zip(y.iter()) {
            let r = yi - m;
            for i in 0..3 {
                g[i] += row[i] * r;
                for j in 0..3 {
                    a[(i, j)] += row[i] * row[j];
                }
            }
        }
        (a, g)
    };
    for _ in 0..FIT_EQ9_MAX_ITER {
        jacobian(&theta, &mut jac, &mut plus, &mut minus)?;
        let (a, g) = normal(&jac, &model);
        let mut step = None;
        while mu <= FIT_EQ9_LM_MU_MAX {
            let mut m = a;
            for i in 0..3 {
                m[(i, i)] += mu * a[(i, i)].max(f64::MIN_POSITIVE);
            }
            let Some(delta) = m.try_inverse().map(|inv| inv * g) else {
                mu *= 10.0;
                continue;
            };
            let cand = [theta[0] + delta[0], theta[1] + delta[1], theta[2] + delta[2]];
            if !(cand[0] > d_lo && cand[0] < d_hi) || cand.iter().any(|v| !v.is_finite()) {
                mu *= 10.0;
                continue;
            }
            eq9_log_model(&cand, lag, &mut trial)?;
            let s = sse_of(y, &trial);
            if s < sse {
                step = Some((cand, s, delta));
                mu = (mu / 10.0).max(FIT_EQ9_LM_MU_MIN);
                break;
            }
            mu *= 10.0;
        }
        let Some((cand, s, delta)) = step else {
            // No step of any damping lowers the SSE: θ is a minimum to rounding.
            return Ok(Lm { theta, sse, jtj: a });
        };
        theta = cand;
        sse = s;
        std::mem::swap(&mut model, &mut trial);
        if delta.iter().all(|v| v.abs() < FIT_EQ9_XTOL) {
            jacobian(&theta, &mut jac, &mut plus, &mut minus)?;
            let (a, _) = normal(&jac, &model);
            return Ok(Lm { theta, sse, jtj: a });
        }
    }
    Err(Error::NoConvergence {
        method: "Levenberg–Marquardt fit of the Eq. 9-implied C_z",
        reason: format!(
            "{FIT_EQ9_MAX_ITER} iterations from D = {:.4}, ξ⊥ = {:.4e} m, ξ∥ = {:.4e} m, ending at D = {:.4}",
            start[0],
            start[1].exp(),
            start[2].exp(),
            theta[0]
        ),
    })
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

/// The default frequency range of [`fit_psd`]: every f > 0 up to 2/[`FIT_HDC_FIRST_LAG_SAMPLES`]
/// of the highest frequency, i.e. wavelengths ≥ 3·dx when the highest frequency is the Nyquist
/// frequency 1/(2 dx) — the same rule as the first lag of the C_z fit.
///
/// # Errors
/// No positive frequency.
pub fn default_frequency_range(f: &[f64]) -> Result<(f64, f64)> {
    let lo = f.iter().copied().filter(|v| v.is_finite() && *v > 0.0).fold(f64::INFINITY, f64::min);
    let hi = f.iter().copied().filter(|v| v.is_finite()).fold(0.0, f64::max);
    if !lo.is_finite() || hi <= 0.0 {
        return Err(Error::insufficient("f", "no positive frequency"));
    }
    Ok((lo, hi * 2.0 / FIT_HDC_FIRST_LAG_SAMPLES))
}

/// Fit of Eq. 9 to a one-sided power spectrum: D, ξ⊥, ξ∥ with standard errors (the cross-check
/// of [`fit_hdc`]).
///
/// `f` (cycles/m, increasing; f = 0 allowed and ignored) and `s` (m³, one-sided, Σ S Δf =
/// variance). The values with f in `f_range` (default [`default_frequency_range`]), f > 0 and
/// S > 0 finite are averaged in log-spaced bins of [`FIT_POINTS_PER_DECADE`] per decade (bins
/// with fewer than [`FIT_PSD_MIN_BIN_VALUES`] values are merged with the next), each bin giving
/// x = mean ln f, y = ln(mean S) and the weight w = number of values in the bin (the inverse
/// variance of the log of a mean of n independent spectral estimates is ∝ n). The broken line
/// with the plateau below the break gives b = 2D − 7, c = ln k, x_b = ln f_min:
/// D = (b + 7)/2, ξ∥ = 1/f_min, ξ⊥ = sqrt(k / ((3 − D) ξ∥)).
///
/// # Errors
/// As [`fit_hdc`], in terms of frequencies.
pub fn fit_psd(f: &[f64], s: &[f64], f_range: Option<(f64, f64)>) -> Result<SelfAffineFit> {
    if f.len() != s.len() || f.is_empty() {
        return Err(Error::data("psd", format!("f and psd have lengths {} and {}", f.len(), s.len())));
    }
    check_abscissa("f", f, true)?;
    check_ordinate("psd", s)?;
    let range = match f_range {
        Some(r) => check_range("f_range", r)?,
        None => default_frequency_range(f)?,
    };
    let (lo, hi) = range;
    let sel: Vec<usize> = (0..f.len())
        .filter(|&i| f[i] > 0.0 && s[i].is_finite() && s[i] > 0.0 && in_range(f[i], range))
        .collect();
    if sel.is_empty() {
        return Err(Error::insufficient(
            "psd",
            format!("no positive finite S in the frequency range {lo:.4e}..{hi:.4e} 1/m"),
        ));
    }
    // Log-spaced bins, merged up to FIT_PSD_MIN_BIN_VALUES values each.
    let step = std::f64::consts::LN_10 / FIT_POINTS_PER_DECADE;
    let l0 = f[sel[0]].ln();
    let bin_of = |i: usize| ((f[i].ln() - l0) / step).floor() as i64;
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut cur: Vec<usize> = Vec::new();
    for &i in &sel {
        if let Some(&prev) = cur.last() {
            if bin_of(i) != bin_of(prev) && cur.len() >= FIT_PSD_MIN_BIN_VALUES {
                groups.push(std::mem::take(&mut cur));
            }
        }
        cur.push(i);
    }
    if !cur.is_empty() {
        match groups.last_mut() {
            Some(last) if cur.len() < FIT_PSD_MIN_BIN_VALUES => last.extend(cur),
            _ => groups.push(cur),
        }
    }
    let min_points = 2 * FIT_MIN_SEGMENT_POINTS;
    if groups.len() < min_points {
        return Err(Error::insufficient(
            "psd",
            format!(
                "only {} frequency bins in {lo:.4e}..{hi:.4e} 1/m; the Eq. 9 fit needs at least {min_points}",
                groups.len()
            ),
        ));
    }
    let (mut x, mut y, mut w) = (Vec::new(), Vec::new(), Vec::new());
    for g in &groups {
        let m = g.len() as f64;
        x.push(g.iter().map(|&i| f[i].ln()).sum::<f64>() / m);
        y.push((g.iter().map(|&i| s[i]).sum::<f64>() / m).ln());
        w.push(m);
    }
    let line = fit_broken_line(&x, &y, &w, Plateau::BelowBreak)?;
    let (f_lo, f_hi) = (f[sel[0]], f[sel[sel.len() - 1]]);
    let where_ = format!(
        "the fitted frequencies {f_lo:.4e}..{f_hi:.4e} 1/m (wavelengths {:.4e}..{:.4e} m)",
        1.0 / f_hi,
        1.0 / f_lo
    );
    match line.break_at {
        BreakAt::LowEnd => {
            return Err(Error::insufficient(
                "psd",
                format!(
                    "the PSD shows no plateau within {where_} (best break at {:.4e} 1/m, fewer than \
                     {FIT_MIN_SEGMENT_POINTS} bins below it): ξ∥ and ξ⊥ are not determined; include lower \
                     frequencies (a longer profile)",
                    line.x_break.exp()
                ),
            ))
        }
        BreakAt::HighEnd => {
            return Err(Error::insufficient(
                "psd",
                format!(
                    "the PSD shows no power-law part within {where_} (best break at {:.4e} 1/m, fewer than \
                     {FIT_MIN_SEGMENT_POINTS} bins above it): D is not determined; include higher frequencies",
                    line.x_break.exp()
                ),
            ))
        }
        BreakAt::Interior => {}
    }
    check_slope_significant(&line, "psd", &where_)?;
    let d = (line.b + 7.0) / 2.0;
    check_self_affine("psd", d, line.b, "2D − 7", &where_)?;
    let cov = &line.covariance;
    let xi_par = (-line.x_break).exp();
    let k = line.c.exp();
    let xi_perp = (k / ((3.0 - d) * xi_par)).sqrt();
    // ln ξ⊥ = ½ [c − ln(3 − D) + x_b], 3 − D = −(1 + b)/2: gradient in (c, b, x_b).
    let g = [0.5, 1.0 / (4.0 * (3.0 - d)), 0.5];
    let var_ln_perp: f64 =
        (0..3).flat_map(|r| (0..3).map(move |c| (r, c))).map(|(r, c)| g[r] * cov[r][c] * g[c]).sum();
    Ok(SelfAffineFit {
        d,
        xi_perp,
        xi_par,
        d_err: cov[1][1].sqrt() / 2.0,
        xi_perp_err: xi_perp * var_ln_perp.max(0.0).sqrt(),
        xi_par_err: xi_par * cov[2][2].sqrt(),
        range: (1.0 / f_hi, 1.0 / f_lo),
        n_points: line.n_points,
        rms_log_residual: line.rms_residual,
    })
}

#[cfg(test)]
#[path = "tests/fit.rs"]
mod tests;
