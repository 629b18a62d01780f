//! The C_z implied by Eq. 9's spectrum, fitted by Levenberg–Marquardt.
use nalgebra::{Matrix3, Vector3};

use super::eq8::{fit_hdc_points, hdc_points, HdcPoints};
#[cfg(doc)]
use super::fit_hdc;
use super::SelfAffineFit;
use crate::error::{Error, Result};
use crate::surface::synth::{flat_power_law_hdc, TailIntegral};
#[cfg(doc)]
use crate::surface::synth::{SelfAffineSpectrum, SpectrumModel};
use crate::tolerances::{
    FIT_EQ9_D_MARGIN, FIT_EQ9_FD_STEP, FIT_EQ9_LM_MU0, FIT_EQ9_LM_MU_MAX, FIT_EQ9_LM_MU_MIN,
    FIT_EQ9_MAX_ITER, FIT_EQ9_START_D_SHIFT, FIT_EQ9_START_XI_PAR_FACTOR, FIT_EQ9_XTOL,
    FIT_MIN_SEGMENT_POINTS,
};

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
    count: &[i64],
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
    let (level, corner) = (crate::surface::descriptors::topothesy(d, xi_perp, xi_par), 1.0 / xi_par);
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
