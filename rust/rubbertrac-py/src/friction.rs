//! Binding of `rubbertrac_core::friction::calibrate`: the linear fits of b and τ_s to measured
//! μ, and the load exponent.

use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1};
use pyo3::prelude::*;
use rubbertrac_core::friction::calibrate;

use crate::arrays::slice1;
use crate::errors::to_py;

/// b and τ_s fitted to μ (`rubbertrac_core::friction::calibrate::Calibrated`).
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct CalibrateResult {
    /// b (Eq. 12).
    b: f64,
    /// τ_s (Pa): one value, or one per node of the law.
    tau_s: Py<PyArray1<f64>>,
    /// Covariance of (b, τ_s…).
    covariance: Py<PyArray2<f64>>,
    /// τ_s ≥ 0 was enforced.
    at_bound: bool,
    /// μ − μ_fit per point.
    residuals: Py<PyArray1<f64>>,
    /// Root mean square of the residuals.
    rms: f64,
}

/// Fits μ_i = b H_i + τ_s A_i (a law τ_s(v) with `nodes` and `velocity`), weights 1/σ².
#[pyfunction]
#[pyo3(signature = (h, a, mu, sigma=None, nodes=None, velocity=None))]
fn calibrate_fit(
    py: Python<'_>,
    h: PyReadonlyArray1<'_, f64>,
    a: PyReadonlyArray1<'_, f64>,
    mu: PyReadonlyArray1<'_, f64>,
    sigma: Option<PyReadonlyArray1<'_, f64>>,
    nodes: Option<PyReadonlyArray1<'_, f64>>,
    velocity: Option<PyReadonlyArray1<'_, f64>>,
) -> PyResult<CalibrateResult> {
    let (h, a, mu) = (slice1("h", &h)?, slice1("a", &a)?, slice1("mu", &mu)?);
    let sigma = sigma.as_ref().map(|s| slice1("sigma", s)).transpose()?;
    let nodes = nodes.as_ref().map(|s| slice1("nodes", s)).transpose()?;
    let velocity = velocity.as_ref().map(|s| slice1("velocity", s)).transpose()?;
    let law = nodes.zip(velocity);
    let c = py.detach(|| calibrate::calibrate(h, a, mu, sigma, law)).map_err(to_py)?;
    let k = c.tau_s.len() + 1;
    Ok(CalibrateResult {
        b: c.b,
        tau_s: c.tau_s.into_pyarray(py).unbind(),
        covariance: c.covariance.into_pyarray(py).reshape([k, k])?.unbind(),
        at_bound: c.at_bound,
        residuals: c.residuals.into_pyarray(py).unbind(),
        rms: c.rms,
    })
}

/// The load exponent fit (`rubbertrac_core::friction::calibrate::LoadExponentFit`).
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct LoadExponentResult {
    /// μ_0 at p_m.
    mu_0: f64,
    /// The exponent n.
    n: f64,
    /// Standard error of μ_0.
    mu_0_stderr: f64,
    /// Standard error of n.
    n_stderr: f64,
    /// rms of the residuals of ln μ.
    rms_log_residual: f64,
}

/// Fits μ_k = μ_0 (σ0/p_m)^(−n) (Eq. 22) to μ_k at `pressures` (Pa).
#[pyfunction]
fn load_exponent_fit(
    pressures: PyReadonlyArray1<'_, f64>,
    mu: PyReadonlyArray1<'_, f64>,
    p_m: f64,
) -> PyResult<LoadExponentResult> {
    let f =
        calibrate::load_exponent(slice1("pressures", &pressures)?, slice1("mu", &mu)?, p_m).map_err(to_py)?;
    Ok(LoadExponentResult {
        mu_0: f.mu_0,
        n: f.n,
        mu_0_stderr: f.mu_0_stderr,
        n_stderr: f.n_stderr,
        rms_log_residual: f.rms_log_residual,
    })
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<CalibrateResult>()?;
    m.add_class::<LoadExponentResult>()?;
    m.add_function(wrap_pyfunction!(calibrate_fit, m)?)?;
    m.add_function(wrap_pyfunction!(load_exponent_fit, m)?)?;
    Ok(())
}
