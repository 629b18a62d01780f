//! Fits of the master-curve models (docs/model.md §7): non-negative least squares, the Prony series
//! fitted to G′ and G″, and the WLF and Arrhenius laws fitted to shift factors.
//!
//! * [`nnls`]: C. L. Lawson & R. J. Hanson, *Solving Least Squares Problems*, Prentice-Hall
//!   1974 (SIAM reprint 1995), ch. 23, Algorithm NNLS (the active-set method SciPy's
//!   `scipy.optimize.nnls` implements).
//! * [`fit_prony`]: a generalised Maxwell model with log-spaced relaxation times and g_i ≥ 0,
//!   G∞ ≥ 0, fitted jointly to G′ and G″ in relative error by [`nnls`] (the linear
//!   "fixed-τ" Prony fit, e.g. S. W. Park & R. A. Schapery, Int. J. Solids Struct. 36 (1999)
//!   1653; pyvisco does the same with SciPy's NNLS).
//! * [`fit_wlf`], [`fit_arrhenius`]: least squares in log10 a_T. WLF is nonlinear in C₂ only:
//!   for fixed C₂ it is linear in C₁, which is eliminated in closed form (variable projection,
//!   G. H. Golub & V. Pereyra, SIAM J. Numer. Anal. 10 (1973) 413), leaving a 1-D minimisation
//!   over C₂ (a log-spaced scan, then Brent). Arrhenius is linear in E_a: closed form.

use nalgebra::{DMatrix, DVector};

use super::prony::Prony;
use super::shift::{Shift, GAS_CONSTANT, ZERO_CELSIUS_IN_KELVIN};
use super::table::TableCurve;
use crate::error::{Error, Result};
use crate::tolerances::{
    NNLS_MAX_ITER_FACTOR, NNLS_MIN_MAX_ITER, NNLS_QR_RANK_FACTOR, PRONY_FIT_GRID_MARGIN_DECADES,
    PRONY_FIT_MAX_DECADES, PRONY_FIT_MAX_TERMS, PRONY_FIT_MAX_TERMS_PER_DECADE, PRONY_FIT_SAMPLES_PER_DECADE,
    WLF_FIT_C2_SCAN, WLF_FIT_C2_SPAN, WLF_FIT_XTOL,
};

/// The solution of [`nnls`].
#[derive(Debug, Clone, PartialEq)]
pub struct Nnls {
    /// x ≥ 0 minimising ‖A x − b‖₂.
    pub x: Vec<f64>,
    /// ‖A x − b‖₂ at the solution.
    pub residual_norm: f64,
    /// Passes of the outer loop (columns moved into the passive set).
    pub iterations: usize,
}

/// Least-squares solution of `A_P s = b` over the columns `cols` of `a` (SVD, singular values
/// below rounding of the largest discarded).
fn passive_solve(a: &DMatrix<f64>, b: &DVector<f64>, cols: &[usize]) -> Result<DVector<f64>> {
    let ap = a.select_columns(cols.iter());
    let k = cols.len();
    // Householder QR where the passive columns have full rank: accurate to ~cond·ε. (nalgebra's
    // SVD solve was measured 1e-4 relative off numpy.linalg.lstsq on a 7 × 4 problem of
    // condition 1.1e4 with column scales 1e-2 … 1e2.) The SVD handles rank-deficient sets.
    if ap.nrows() >= k {
        let qr = ap.clone().qr();
        let r = qr.r();
        let diag: Vec<f64> = (0..k).map(|i| r[(i, i)].abs()).collect();
        let dmax = diag.iter().copied().fold(0.0, f64::max);
        let floor = dmax * f64::EPSILON * (a.nrows().max(a.ncols()) as f64) * NNLS_QR_RANK_FACTOR;
        if diag.iter().all(|&d| d > floor) {
            let qtb = qr.q().tr_mul(b);
            if let Some(x) = r.solve_upper_triangular(&qtb.rows(0, k).into_owned()) {
                if x.iter().all(|v| v.is_finite()) {
                    return Ok(x);
                }
            }
        }
    }
    let svd = ap.svd(true, true);
    let smax = svd.singular_values.max();
    let eps = smax * f64::EPSILON * (a.nrows().max(a.ncols()) as f64);
    svd.solve(b, eps).map_err(|e| Error::NoConvergence { method: "NNLS", reason: e.to_string() })
}

/// Non-negative least squares: x ≥ 0 minimising ‖A x − b‖₂ (Lawson & Hanson's active-set
/// algorithm NNLS, see the module docs), for a dense `a` (m × n, m and n ≥ 1) and `b` (m), all
/// finite.
///
/// Hand-written on nalgebra: the NNLS crate on crates.io (`nnls`) is built on ndarray and
/// ndarray-stats, a second array stack the core does not otherwise use, for a loop of some
/// 60 lines here; the problems it solves (a Prony fit: ≤ a few hundred columns) are small, and
/// the passive-set subproblem is solved by SVD, robust to the near-collinear columns of
/// closely spaced relaxation times. Checked against `scipy.optimize.nnls` in the tests.
///
/// Errors: shapes that do not match, empty or non-finite input; [`Error::NoConvergence`] if
/// the active set has not settled after max(3n, 30) passes (Lawson & Hanson prove termination
/// in exact arithmetic; SciPy uses the same cap).
pub fn nnls(a: &DMatrix<f64>, b: &DVector<f64>) -> Result<Nnls> {
    let (m, n) = a.shape();
    if m == 0 || n == 0 {
        return Err(Error::data("A", format!("empty matrix of shape ({m}, {n})")));
    }
    if b.len() != m {
        return Err(Error::data("b", format!("{} values for a matrix of {m} rows", b.len())));
    }
    if let Some(i) = a.iter().position(|v| !v.is_finite()) {
        return Err(Error::data("A", format!("value {} at flat index {i} is not finite", a[i])));
    }
    if let Some(i) = b.iter().position(|v| !v.is_finite()) {
        return Err(Error::data("b", format!("value {} at index {i} is not finite", b[i])));
    }
    let norm1 = (0..n).map(|j| a.column(j).iter().map(|v| v.abs()).sum::<f64>()).fold(0.0, f64::max);
    let tol = 10.0 * f64::EPSILON * norm1 * (m.max(n) as f64);
    let max_iter = (NNLS_MAX_ITER_FACTOR * n).max(NNLS_MIN_MAX_ITER);
    let mut x = DVector::<f64>::zeros(n);
    let mut passive = vec![false; n];
    // Columns whose least-squares coefficient came out ≤ 0 the moment they were added (rounding
    // at a degenerate step): barred until another column has entered, so that the loop cannot
    // re-add the same column for ever (Lawson & Hanson, ch. 23, step 6 remark).
    let mut barred = vec![false; n];
    let mut iterations = 0;
    loop {
        let w = a.tr_mul(&(b - a * &x));
        let next = (0..n)
            .filter(|&j| !passive[j] && !barred[j])
            .max_by(|&i, &j| w[i].total_cmp(&w[j]))
            .filter(|&j| w[j] > tol);
        let Some(j) = next else { break };
        iterations += 1;
        if iterations > max_iter {
            return Err(Error::NoConvergence {
                method: "NNLS (Lawson–Hanson)",
                reason: format!("active set not settled after {max_iter} passes"),
            });
        }
        passive[j] = true;
        let mut entered = true;
        loop {
            let cols: Vec<usize> = (0..n).filter(|&i| passive[i]).collect();
            let s = passive_solve(a, b, &cols)?;
            if s.iter().all(|&v| v > 0.0) {
                for (k, &i) in cols.iter().enumerate() {
                    x[i] = s[k];
                }
                if entered {
                    barred.iter_mut().for_each(|v| *v = false);
                }
                break;
            }
            // Step towards s as far as feasibility allows; the coefficient that limits the step
            // reaches 0 and leaves the passive set (with any that rounding took to ≤ 0).
            let (mut alpha, mut limiting) = (f64::INFINITY, j);
            for (k, &i) in cols.iter().enumerate() {
                if s[k] <= 0.0 {
                    let step = if x[i] - s[k] > 0.0 { x[i] / (x[i] - s[k]) } else { 0.0 };
                    if step < alpha {
                        (alpha, limiting) = (step, i);
                    }
                }
            }
            for (k, &i) in cols.iter().enumerate() {
                x[i] += alpha * (s[k] - x[i]);
            }
            x[limiting] = 0.0;
            for &i in &cols {
                if x[i] <= 0.0 {
                    x[i] = 0.0;
                    passive[i] = false;
                }
            }
            if entered && alpha == 0.0 && !passive[j] {
                barred[j] = true;
            }
            entered = false;
            if !passive.iter().any(|&p| p) {
                break;
            }
        }
    }
    let residual_norm = (b - a * &x).norm();
    Ok(Nnls { x: x.iter().copied().collect(), residual_norm, iterations })
}

/// [`nnls`] for `a` given row-major (`rows` × `cols`) and `b`.
pub fn nnls_row_major(a: &[f64], rows: usize, cols: usize, b: &[f64]) -> Result<Nnls> {
    crate::error::check_shape("A", a.len(), rows, cols)?;
    nnls(&DMatrix::from_row_slice(rows, cols, a), &DVector::from_column_slice(b))
}

/// A Prony series fitted by [`fit_prony`], with its error over the fitted points.
#[derive(Debug, Clone, PartialEq)]
pub struct PronyFit {
    /// The fitted series (only the terms with g_i > 0).
    pub prony: Prony,
    /// The candidate relaxation times (s), log-spaced over the data (see [`prony_tau_grid`]).
    pub tau_grid: Vec<f64>,
    /// Root-mean-square relative error of G′, √mean((G′_fit/G′ − 1)²), over the points.
    pub rms_storage: f64,
    /// Largest |G′_fit/G′ − 1| over the points.
    pub max_storage: f64,
    /// Root-mean-square relative error of G″.
    pub rms_loss: f64,
    /// Largest |G″_fit/G″ − 1|.
    pub max_loss: f64,
    /// Passes of the NNLS active-set loop.
    pub iterations: usize,
    /// Frequencies fitted.
    pub n_points: usize,
}

/// Relaxation times log-spaced from 1/ω_max to 1/ω_min (s), extended by
/// [`PRONY_FIT_GRID_MARGIN_DECADES`] at both ends, `terms_per_decade` per decade and
/// both ends included: n = max(1, ⌈decades · terms_per_decade⌉) + 1 times.
pub fn prony_tau_grid(omega_min: f64, omega_max: f64, terms_per_decade: f64) -> Result<Vec<f64>> {
    if !(terms_per_decade.is_finite()
        && terms_per_decade > 0.0
        && terms_per_decade <= PRONY_FIT_MAX_TERMS_PER_DECADE)
    {
        return Err(Error::parameter("terms_per_decade", terms_per_decade, "finite, > 0 and <= 10"));
    }
    let (lo, hi) = ((1.0 / omega_max).log10(), (1.0 / omega_min).log10());
    if !(hi - lo).is_finite() || hi - lo <= 0.0 {
        return Err(Error::data("frequency", "the frequencies span no range; a fit needs at least two"));
    }
    // The spectrum just outside the data shapes the moduli at its ends (a Maxwell term acts
    // about a decade either side of 1/τ): the grid reaches PRONY_FIT_GRID_MARGIN_DECADES beyond.
    if hi - lo > PRONY_FIT_MAX_DECADES {
        return Err(Error::data(
            "frequency",
            format!(
                "the frequencies span {:.1} decades; a Prony fit takes at most {PRONY_FIT_MAX_DECADES} \
                 (master curves of rubber span 20–40)",
                hi - lo
            ),
        ));
    }
    let (lo, hi) = (lo - PRONY_FIT_GRID_MARGIN_DECADES, hi + PRONY_FIT_GRID_MARGIN_DECADES);
    let decades = hi - lo;
    let steps = ((decades * terms_per_decade - 1e-9).ceil() as usize).max(1);
    if steps + 1 > PRONY_FIT_MAX_TERMS {
        return Err(Error::parameter(
            "terms_per_decade",
            terms_per_decade,
            "small enough that the data's decades give at most 2000 relaxation times",
        ));
    }
    Ok((0..=steps).map(|k| 10f64.powf(lo + decades * k as f64 / steps as f64)).collect())
}

/// Fits G∞ + Σ g_i e^(−t/τ_i) to G′(ω), G″(ω) (Pa) at `omega` (rad/s): τ_i on
/// [`prony_tau_grid`], and G∞, g_i ≥ 0 minimising the relative squared errors
///
/// ```text
/// Σ_k (G′_fit(ω_k)/G′_k − 1)² + w² (G″_fit(ω_k)/G″_k − 1)²
/// ```
///
/// (w = `loss_weight`, 1: equal weight to G′ and G″; equal weight to every point; the
/// first-order form of a fit in log G),
/// a linear problem with non-negativity constraints solved by [`nnls`] (its columns scaled to
/// unit norm: NNLS is invariant to positive column scaling, the SVD better conditioned).
///
/// Errors: fewer than 3 points, lengths that differ, frequencies or moduli not finite and > 0,
/// `terms_per_decade` not in (0, 10], `loss_weight` not finite and ≥ 0, a fit in which every
/// modulus is 0.
pub fn fit_prony(
    omega: &[f64],
    storage: &[f64],
    loss: &[f64],
    terms_per_decade: f64,
    loss_weight: f64,
) -> Result<PronyFit> {
    if !(loss_weight.is_finite() && loss_weight >= 0.0) {
        return Err(Error::parameter("loss_weight", loss_weight, "finite and >= 0"));
    }
    let n = omega.len();
    for (name, v) in [("storage", storage), ("loss", loss)] {
        if v.len() != n {
            return Err(Error::data(name, format!("{} values for {n} frequencies", v.len())));
        }
    }
    if n < 3 {
        return Err(Error::insufficient("frequency", format!("{n} points; a Prony fit needs at least 3")));
    }
    for (name, v) in [("frequency", omega), ("storage", storage), ("loss", loss)] {
        if let Some(i) = v.iter().position(|x| !(x.is_finite() && *x > 0.0)) {
            return Err(Error::data(name, format!("value {} at index {i}; must be finite and > 0", v[i])));
        }
    }
    let wmin = omega.iter().copied().fold(f64::INFINITY, f64::min);
    let wmax = omega.iter().copied().fold(0.0, f64::max);
    let tau = prony_tau_grid(wmin, wmax, terms_per_decade)?;
    let cols = tau.len() + 1;
    // Rows 0..n: G′ relative; rows n..2n: G″ relative. Column 0 is G∞.
    let mut a = DMatrix::<f64>::zeros(2 * n, cols);
    for k in 0..n {
        a[(k, 0)] = 1.0 / storage[k];
        for (i, &t) in tau.iter().enumerate() {
            // The Maxwell term for one unit of modulus, in the form Prony::eval uses (no
            // overflow of x² at extreme ωτ).
            let (sp, lo) = Prony::unit_term(omega[k] * t);
            a[(k, i + 1)] = sp / storage[k];
            a[(n + k, i + 1)] = loss_weight * lo / loss[k];
        }
    }
    let scale: Vec<f64> = (0..cols).map(|j| a.column(j).norm()).collect();
    for (j, &s) in scale.iter().enumerate() {
        if s > 0.0 {
            a.column_mut(j).scale_mut(1.0 / s);
        }
    }
    let b = DVector::<f64>::from_fn(2 * n, |r, _| if r < n { 1.0 } else { loss_weight });
    let sol = nnls(&a, &b)?;
    let coef: Vec<f64> = sol.x.iter().zip(&scale).map(|(y, s)| if *s > 0.0 { y / s } else { 0.0 }).collect();
    let (g, t): (Vec<f64>, Vec<f64>) =
        coef[1..].iter().zip(&tau).filter(|(g, _)| **g > 0.0).map(|(g, t)| (*g, *t)).unzip();
    let prony = Prony::new(coef[0], &g, &t).map_err(|_| {
        Error::data("storage", "the fit gives every modulus 0: no Prony series fits these data")
    })?;
    let (mut ss, mut ms, mut sl, mut ml) = (0.0, 0.0f64, 0.0, 0.0f64);
    for k in 0..n {
        let (gp, gpp) = prony.eval(omega[k]);
        let (es, el) = (gp / storage[k] - 1.0, gpp / loss[k] - 1.0);
        ss += es * es;
        sl += el * el;
        ms = ms.max(es.abs());
        ml = ml.max(el.abs());
    }
    let nf = n as f64;
    Ok(PronyFit {
        prony,
        tau_grid: tau,
        rms_storage: (ss / nf).sqrt(),
        max_storage: ms,
        rms_loss: (sl / nf).sqrt(),
        max_loss: ml,
        iterations: sol.iterations,
        n_points: n,
    })
}

/// [`fit_prony`] to a tabulated master curve, sampled log-uniformly at
/// [`PRONY_FIT_SAMPLES_PER_DECADE`] points per decade over its measured range (ends included),
/// so that every decade weighs the same however densely it was measured.
pub fn fit_prony_table(curve: &TableCurve, terms_per_decade: f64, loss_weight: f64) -> Result<PronyFit> {
    let (lo, hi) = curve.log_omega_range();
    let n = (((hi - lo) * PRONY_FIT_SAMPLES_PER_DECADE).ceil() as usize).max(2);
    let (mut w, mut a, mut b) =
        (Vec::with_capacity(n + 1), Vec::with_capacity(n + 1), Vec::with_capacity(n + 1));
    for k in 0..=n {
        let x = if k == n { hi } else { lo + (hi - lo) * k as f64 / n as f64 };
        let (gp, gpp, _) = curve.eval_log(x);
        w.push(10f64.powf(x));
        a.push(gp);
        b.push(gpp);
    }
    fit_prony(&w, &a, &b, terms_per_decade, loss_weight)
}

/// A shift law fitted by [`fit_wlf`] or [`fit_arrhenius`].
#[derive(Debug, Clone, PartialEq)]
pub struct LawFit {
    /// The fitted law.
    pub shift: Shift,
    /// Standard errors of the fitted parameters (WLF: C₁, C₂; Arrhenius: E_a), from the
    /// Gauss–Newton covariance s² (JᵀJ)⁻¹ with s² = SSE/(n − p).
    pub stderr: Vec<f64>,
    /// Residuals log10 a_T(data) − log10 a_T(law) at each temperature (decades).
    pub residuals: Vec<f64>,
    /// Root-mean-square residual (decades).
    pub rms: f64,
}

fn check_shift_data(t: &[f64], log_at: &[f64], t_ref: f64, min: usize) -> Result<()> {
    if t.len() != log_at.len() {
        return Err(Error::data("log_at", format!("{} values for {} temperatures", log_at.len(), t.len())));
    }
    if !(t_ref.is_finite() && t_ref > -ZERO_CELSIUS_IN_KELVIN) {
        return Err(Error::parameter("t_ref", t_ref, "a finite temperature above −273.15 °C"));
    }
    if let Some(i) = t.iter().position(|v| !(v.is_finite() && *v > -ZERO_CELSIUS_IN_KELVIN)) {
        return Err(Error::data(
            "temperature",
            format!("value {} at index {i}; must be finite and above −273.15 °C", t[i]),
        ));
    }
    if let Some(i) = log_at.iter().position(|v| !v.is_finite()) {
        return Err(Error::data("log_at", format!("value {} at index {i} is not finite", log_at[i])));
    }
    let away = t.iter().filter(|&&v| v != t_ref).count();
    if away < min {
        return Err(Error::insufficient(
            "temperature",
            format!("{away} temperatures other than t_ref = {t_ref} °C; the fit needs at least {min}"),
        ));
    }
    Ok(())
}

/// SSE and C₁ of the WLF fit at fixed C₂ (C₁ eliminated in closed form).
fn wlf_projected(dt: &[f64], y: &[f64], c2: f64) -> (f64, f64) {
    let (mut suu, mut suy, mut syy) = (0.0, 0.0, 0.0);
    for (&d, &v) in dt.iter().zip(y) {
        let u = -d / (c2 + d);
        suu += u * u;
        suy += u * v;
        syy += v * v;
    }
    let c1 = suy / suu;
    ((syy - c1 * suy).max(0.0), c1)
}

/// The WLF law log10 a_T = −C₁ (T − T_ref)/(C₂ + T − T_ref) fitted to (T, log10 a_T) by least
/// squares in log10 a_T, with T_ref fixed (a_T(T_ref) = 1 imposed), see the module docs.
///
/// C₂ is searched over (max(0, max_i(T_ref − T_i)), that + 10⁵ K): every data temperature stays
/// above the singularity. Errors: lengths that differ, non-finite values, fewer than 3
/// temperatures other than T_ref; [`Error::NoConvergence`] when the best C₂ is at the end of
/// that range (the shifts are then linear in T, C₂ → ∞, or bend beyond the nearest
/// singularity) or C₁ ≤ 0 (log10 a_T increasing with T: not a WLF law).
pub fn fit_wlf(t: &[f64], log_at: &[f64], t_ref: f64) -> Result<LawFit> {
    check_shift_data(t, log_at, t_ref, 3)?;
    let dt: Vec<f64> = t.iter().map(|v| v - t_ref).collect();
    let c2_min = dt.iter().map(|d| -d).fold(0.0f64, f64::max);
    // Scan offsets δ = C₂ − c2_min log-spaced, then Brent in ln δ around the best.
    let (lo, hi) = ((WLF_FIT_C2_SPAN.0).ln(), (WLF_FIT_C2_SPAN.1).ln());
    let sse_at = |s: f64| wlf_projected(&dt, log_at, c2_min + s.exp()).0;
    let grid: Vec<f64> =
        (0..WLF_FIT_C2_SCAN).map(|k| lo + (hi - lo) * k as f64 / (WLF_FIT_C2_SCAN - 1) as f64).collect();
    let vals: Vec<f64> = grid.iter().map(|&s| sse_at(s)).collect();
    let kbest = (0..vals.len()).min_by(|&i, &j| vals[i].total_cmp(&vals[j])).unwrap_or(0);
    let (a, b) = (grid[kbest.saturating_sub(1)], grid[(kbest + 1).min(grid.len() - 1)]);
    let (s, _) = crate::numerics::brent_minimize(sse_at, a, b, WLF_FIT_XTOL)?;
    let c2 = c2_min + s.exp();
    let (sse, c1) = wlf_projected(&dt, log_at, c2);
    if kbest == 0 || kbest == grid.len() - 1 {
        let why = if kbest == 0 {
            "the nearest data temperature's singularity"
        } else {
            "C2 → ∞ (log10 a_T linear in T)"
        };
        return Err(Error::NoConvergence {
            method: "WLF fit",
            reason: format!(
                "the least-squares C2 runs to the end of its range at C2 = {c2:.4} K ({why}); \
                 these shift factors do not follow a WLF law over {} … {} °C",
                t.iter().copied().fold(f64::INFINITY, f64::min),
                t.iter().copied().fold(f64::NEG_INFINITY, f64::max)
            ),
        });
    }
    if c1.is_nan() || c1 <= 0.0 {
        return Err(Error::NoConvergence {
            method: "WLF fit",
            reason: format!("the least-squares C1 = {c1} is not > 0: log10 a_T does not fall with T"),
        });
    }
    let shift = Shift::wlf(c1, c2, t_ref)?;
    let residuals: Vec<f64> = dt.iter().zip(log_at).map(|(&d, &y)| y + c1 * d / (c2 + d)).collect();
    // Gauss–Newton covariance in (C₁, C₂).
    let (mut j11, mut j12, mut j22) = (0.0, 0.0, 0.0);
    for &d in &dt {
        let (g1, g2) = (-d / (c2 + d), c1 * d / ((c2 + d) * (c2 + d)));
        j11 += g1 * g1;
        j12 += g1 * g2;
        j22 += g2 * g2;
    }
    let dof = (t.len() - 2) as f64;
    let s2 = sse / dof;
    let det = j11 * j22 - j12 * j12;
    let stderr = vec![(s2 * j22 / det).sqrt(), (s2 * j11 / det).sqrt()];
    let rms = (sse / t.len() as f64).sqrt();
    Ok(LawFit { shift, stderr, residuals, rms })
}

/// The Arrhenius law log10 a_T = E_a/(R ln 10) (1/T − 1/T_ref) (kelvin) fitted to (T, log10
/// a_T) by least squares, T_ref fixed: linear in E_a, so E_a = Σ x y / Σ x² with
/// x = (1/T − 1/T_ref)/(R ln 10), standard error √(s²/Σx²), s² = SSE/(n − 1).
///
/// Errors: as [`fit_wlf`] with at least 2 temperatures other than T_ref;
/// [`Error::NoConvergence`] if E_a ≤ 0 (log10 a_T not falling with T).
pub fn fit_arrhenius(t: &[f64], log_at: &[f64], t_ref: f64) -> Result<LawFit> {
    check_shift_data(t, log_at, t_ref, 2)?;
    let rk = t_ref + ZERO_CELSIUS_IN_KELVIN;
    let x: Vec<f64> = t
        .iter()
        .map(|v| {
            let tk = v + ZERO_CELSIUS_IN_KELVIN;
            (rk - tk) / (tk * rk) / (GAS_CONSTANT * std::f64::consts::LN_10)
        })
        .collect();
    let sxx: f64 = x.iter().map(|v| v * v).sum();
    let sxy: f64 = x.iter().zip(log_at).map(|(a, b)| a * b).sum();
    let ea = sxy / sxx;
    if ea.is_nan() || ea <= 0.0 {
        return Err(Error::NoConvergence {
            method: "Arrhenius fit",
            reason: format!(
                "the least-squares activation energy {ea} J/mol is not > 0: log10 a_T does not fall with T"
            ),
        });
    }
    let residuals: Vec<f64> = x.iter().zip(log_at).map(|(a, y)| y - ea * a).collect();
    let sse: f64 = residuals.iter().map(|r| r * r).sum();
    let dof = (t.len() - 1) as f64;
    let stderr = vec![(sse / dof / sxx).sqrt()];
    let rms = (sse / t.len() as f64).sqrt();
    Ok(LawFit { shift: Shift::arrhenius(ea, t_ref)?, stderr, residuals, rms })
}

#[cfg(test)]
#[path = "tests/fit.rs"]
mod tests;
