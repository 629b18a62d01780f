//! The linear fits of a friction model to friction coefficients: b (Eq. 12) and τ_s (Eq. 16)
//! to measured μ, and the load exponent of μ_k over the pressure (Eq. 22).
//!
//! μ_k = μ_hys + μ_adh is linear in both constants: μ_hys ∝ <δ> = b σ F_1(t) and
//! μ_adh = τ_s A_c/(A_0 σ0), while the gap, λ_min and A_c/A_0 do not depend on them. So
//! μ_i = b H_i + τ_s A_i with H_i = μ_hys(b = 1) and A_i = (A_c/A_0)_i/σ0_i from one
//! evaluation of the chain, and (b, τ_s) is a (weighted) linear least-squares solution
//! ([`calibrate`]). The load exponent is the straight line of ln μ_k over ln(σ0/p_m)
//! ([`load_exponent`]).

use nalgebra::{DMatrix, DVector};

use crate::error::{Error, Result};
use crate::material::fit::nnls;

/// Largest condition number of the unit-norm columns (H, A) for b and a constant τ_s to be
/// told apart: beyond it the two terms are proportional over the points.
pub const CALIBRATE_MAX_COND: f64 = 1e8;

/// Largest condition number of the columns of the free parameters of a τ_s(v) law.
pub const CALIBRATE_LAW_MAX_COND: f64 = 1e12;

/// b and τ_s (a constant, or node values of a law τ_s(v)) fitted to μ.
#[derive(Debug, Clone, PartialEq)]
pub struct Calibrated {
    /// b (Eq. 12), > 0.
    pub b: f64,
    /// τ_s in Pa: one value, or one per node of the law.
    pub tau_s: Vec<f64>,
    /// Covariance of (b, τ_s…), row-major, (1 + len(tau_s))².
    pub covariance: Vec<f64>,
    /// τ_s ≥ 0 was enforced: a constant fitted with b alone, or a node value at 0.
    pub at_bound: bool,
    /// μ − μ_fit at each point.
    pub residuals: Vec<f64>,
    /// Root mean square of the residuals.
    pub rms: f64,
}

/// The hat functions B_k(v) of a τ_s(v) law linear in ln v between `nodes` and constant beyond
/// them, at `v`: `v.len() × nodes.len()`, row-major.
fn hat_basis(v: &[f64], nodes: &[f64]) -> Vec<f64> {
    let ln: Vec<f64> = nodes.iter().map(|n| n.ln()).collect();
    let k = ln.len();
    let mut out = vec![0.0; v.len() * k];
    for (i, &vi) in v.iter().enumerate() {
        let x = vi.ln();
        let row = &mut out[i * k..(i + 1) * k];
        if x <= ln[0] {
            row[0] = 1.0;
        } else if x >= ln[k - 1] {
            row[k - 1] = 1.0;
        } else {
            let j = ln.partition_point(|&l| l <= x) - 1;
            let w = (x - ln[j]) / (ln[j + 1] - ln[j]);
            row[j] = 1.0 - w;
            row[j + 1] = w;
        }
    }
    out
}

fn condition(svd: &nalgebra::SVD<f64, nalgebra::Dyn, nalgebra::Dyn>) -> f64 {
    svd.singular_values.max() / svd.singular_values.min()
}

/// s² (1 for absolute uncertainties, else the residual variance) times (XᵀX)⁻¹.
fn covariance(xs: &DMatrix<f64>, resid: &DVector<f64>, absolute: bool, dof: usize) -> Result<DMatrix<f64>> {
    let s2 = if absolute { 1.0 } else { resid.norm_squared() / dof.max(1) as f64 };
    let normal = xs.transpose() * xs;
    let inv = normal
        .try_inverse()
        .ok_or_else(|| Error::insufficient("mu", "the normal equations of the fit are singular"))?;
    Ok(inv * s2)
}

/// Fits μ_i = b H_i + τ_s A_i (or b H_i + A_i Σ_k τ_k B_k(v_i) for a law with `nodes`) by
/// weighted least squares, weights 1/σ_i² with `sigma` (errors then absolute), else equal
/// (errors scaled by the residual variance). τ_s ≥ 0 is enforced: a constant by the fit of b
/// alone with τ_s = 0 (flagged), a law by non-negative least squares; b > 0 is required.
///
/// `h`, `a`, `mu`, `velocity` (m/s, with `nodes`) and `sigma` have one value per point.
///
/// # Errors
/// [`Error::InvalidData`]: non-finite μ, σ not finite and > 0, nodes that are not at least 2
/// finite increasing velocities > 0; [`Error::InsufficientData`]: fewer points than
/// parameters + 1 (3 for a constant), a term absent from every point, H and A proportional
/// (condition above [`CALIBRATE_MAX_COND`], [`CALIBRATE_LAW_MAX_COND`] for a law);
/// [`Error::InvalidParameter`]: the data give b ≤ 0.
pub fn calibrate(
    h: &[f64],
    a: &[f64],
    mu: &[f64],
    sigma: Option<&[f64]>,
    law: Option<(&[f64], &[f64])>,
) -> Result<Calibrated> {
    let n = mu.len();
    if h.len() != n || a.len() != n || sigma.is_some_and(|s| s.len() != n) {
        return Err(Error::data("mu", "H, A, μ and σ need one value per point"));
    }
    if mu.iter().any(|v| !v.is_finite()) {
        return Err(Error::data("mu", "values must be finite"));
    }
    if n < 3 {
        return Err(Error::insufficient(
            "mu",
            format!("{n} points; the fit of b and tau_s needs at least 3"),
        ));
    }
    let w: Vec<f64> = match sigma {
        Some(s) if s.iter().any(|v| !(v.is_finite() && *v > 0.0)) => {
            return Err(Error::data("sigma", "uncertainties must be finite and > 0"))
        }
        Some(s) => s.iter().map(|v| 1.0 / v).collect(),
        None => vec![1.0; n],
    };
    let basis = match law {
        None => None,
        Some((nodes, v)) => {
            let increasing = nodes.windows(2).all(|p| p[1] > p[0]);
            if nodes.len() < 2 || !increasing || nodes.iter().any(|x| !(x.is_finite() && *x > 0.0)) {
                return Err(Error::data(
                    "tau_s_velocities",
                    "at least 2 finite velocities > 0, strictly increasing",
                ));
            }
            if v.len() != n {
                return Err(Error::data("velocity", "one velocity per point"));
            }
            Some((nodes.len(), hat_basis(v, nodes)))
        }
    };
    let k = basis.as_ref().map_or(1, |b| b.0);
    let x = DMatrix::from_fn(n, 1 + k, |i, j| match (j, &basis) {
        (0, _) => h[i],
        (_, None) => a[i],
        (j, Some((k, b))) => a[i] * b[i * k + j - 1],
    });
    let xs = DMatrix::from_fn(n, 1 + k, |i, j| x[(i, j)] * w[i]);
    let ys = DVector::from_fn(n, |i, _| mu[i] * w[i]);
    let norms: Vec<f64> = (0..=k).map(|j| xs.column(j).norm()).collect();
    if basis.is_some() && n < k + 2 {
        return Err(Error::insufficient(
            "mu",
            format!("{n} points for {} parameters (b and {k} node values)", k + 1),
        ));
    }
    if norms.iter().any(|v| v.is_nan() || *v <= 0.0) {
        return Err(if basis.is_some() {
            Error::insufficient(
                "tau_s_velocities",
                "some node has no measured velocity near it (its column is 0)",
            )
        } else {
            Error::insufficient("mu", "the points carry no hysteresis or no adhesion term")
        });
    }
    // columns scaled to unit norm for the conditioning
    let u = DMatrix::from_fn(n, 1 + k, |i, j| xs[(i, j)] / norms[j]);
    let absolute = sigma.is_some();
    let (coef, at_bound, cov) = if basis.is_none() {
        let svd = u.svd(true, true); // one decomposition: the condition, then the solution
        if condition(&svd) > CALIBRATE_MAX_COND {
            return Err(Error::insufficient(
                "mu",
                "hysteresis and adhesion terms are proportional over these points; measure over a \
                 wider range of velocity or pressure to separate b and tau_s",
            ));
        }
        let cu = svd.solve(&ys, 0.0).map_err(|e| Error::NoConvergence { method: "SVD", reason: e.into() })?;
        let (b, tau) = (cu[0] / norms[0], cu[1] / norms[1]);
        if tau < 0.0 {
            let x0 = xs.column(0);
            let b = ys.dot(&x0) / x0.norm_squared();
            let resid = &ys - x0 * b;
            let s2 = if absolute { 1.0 } else { resid.norm_squared() / (n - 1).max(1) as f64 };
            let mut cov = DMatrix::zeros(2, 2);
            cov[(0, 0)] = s2 / x0.norm_squared();
            (vec![b, 0.0], true, cov)
        } else {
            let c = DVector::from_vec(vec![b, tau]);
            let cov = covariance(&xs, &(&ys - &xs * &c), absolute, n - 2)?;
            (vec![b, tau], false, cov)
        }
    } else {
        let cu = nnls(&u, &ys)?.x;
        let coef: Vec<f64> = (0..=k).map(|j| cu[j] / norms[j]).collect();
        let free: Vec<usize> = (0..=k).filter(|&j| coef[j] > 0.0).collect();
        let c = DVector::from_vec(coef.clone());
        let resid = &ys - &xs * &c;
        let mut cov = DMatrix::zeros(k + 1, k + 1);
        if coef[0] > 0.0 {
            let xa = xs.select_columns(&free);
            if condition(&xa.clone().svd(false, false)) > CALIBRATE_LAW_MAX_COND {
                return Err(Error::insufficient(
                    "mu",
                    "b and the node values of tau_s are not separated by these points",
                ));
            }
            let ca = covariance(&xa, &resid, absolute, n - free.len())?;
            for (p, &i) in free.iter().enumerate() {
                for (q, &j) in free.iter().enumerate() {
                    cov[(i, j)] = ca[(p, q)];
                }
            }
        }
        let at_bound = coef[1..].contains(&0.0);
        (coef, at_bound, cov)
    };
    if coef[0].is_nan() || coef[0] <= 0.0 {
        return Err(Error::parameter(
            "b",
            format!("{} from the data", crate::io::tokens::format_g(coef[0], 4)),
            "> 0 (else the hysteresis term cannot explain the data)",
        ));
    }
    let fit = &x * DVector::from_column_slice(&coef);
    let residuals: Vec<f64> = (0..n).map(|i| mu[i] - fit[i]).collect();
    let rms = (residuals.iter().map(|r| r * r).sum::<f64>() / n as f64).sqrt();
    Ok(Calibrated {
        b: coef[0],
        tau_s: coef[1..].to_vec(),
        covariance: cov.transpose().as_slice().to_vec(),
        at_bound,
        residuals,
        rms,
    })
}

/// The load exponent of μ_k over the pressure: μ_0 and n of μ_k = μ_0 (σ0/p_m)^(−n)
/// (Eq. 22), a straight line of ln μ_k over ln(σ0/p_m), with the standard errors of the fit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadExponentFit {
    /// μ_0, the friction coefficient at p_m.
    pub mu_0: f64,
    /// The exponent n.
    pub n: f64,
    /// Standard error of μ_0.
    pub mu_0_stderr: f64,
    /// Standard error of n.
    pub n_stderr: f64,
    /// Root mean square of the residuals of ln μ_k.
    pub rms_log_residual: f64,
}

/// Fits μ_k = μ_0 (σ0/p_m)^(−n) to μ_k at `pressures` (Pa), `p_m` the reference pressure
/// (Pa).
///
/// # Errors
/// [`Error::InvalidData`]: fewer than 3 distinct pressures, a μ_k ≤ 0 (a confined contact
/// without adhesion) or not finite, shapes that differ.
pub fn load_exponent(pressures: &[f64], mu: &[f64], p_m: f64) -> Result<LoadExponentFit> {
    let n = pressures.len();
    let mut distinct = pressures.to_vec();
    distinct.sort_by(f64::total_cmp);
    distinct.dedup();
    if distinct.len() < 3 {
        return Err(Error::data(
            "pressures",
            format!("need at least 3 distinct pressures, got {pressures:?}"),
        ));
    }
    if mu.len() != n {
        return Err(Error::data("mu", "one μ_k per pressure"));
    }
    if mu.iter().any(|m| !(m.is_finite() && *m > 0.0)) {
        return Err(Error::data(
            "pressures",
            "μ_k = 0 at some pressures (a confined contact without adhesion): no power law \
             μ_0 (σ0/p_m)^(−n) fits it",
        ));
    }
    let a = DMatrix::from_fn(n, 2, |i, j| if j == 0 { 1.0 } else { -(pressures[i] / p_m).ln() });
    let y = DVector::from_fn(n, |i, _| mu[i].ln());
    let coef = a
        .clone()
        .svd(true, true)
        .solve(&y, 0.0)
        .map_err(|e| Error::NoConvergence { method: "SVD", reason: e.into() })?;
    let resid = &y - &a * &coef;
    let cov = covariance(&a, &resid, false, n - 2)?;
    let mu_0 = coef[0].exp();
    Ok(LoadExponentFit {
        mu_0,
        n: coef[1],
        mu_0_stderr: mu_0 * cov[(0, 0)].max(0.0).sqrt(),
        n_stderr: cov[(1, 1)].max(0.0).sqrt(),
        rms_log_residual: (resid.norm_squared() / n as f64).sqrt(),
    })
}

#[cfg(test)]
#[path = "tests/calibrate.rs"]
mod tests;
