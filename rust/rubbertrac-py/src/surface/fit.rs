//! Binding of `rubbertrac_core::surface::{fit, synth}`: self-affine fits (Eqs. 8–9) and the
//! synthesis of self-affine tracks.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1};
use pyo3::prelude::*;
use rubbertrac_core::surface::descriptors;
use rubbertrac_core::surface::fit::{self, HdcModel, Plateau, SelfAffineFit};
use rubbertrac_core::surface::synth::{self, SelfAffineSpectrum, SpectrumModel, TailMethod};

use crate::arrays::slice1;
use crate::errors::{to_py, InvalidDataError, InvalidParameterError};

/// A self-affine fit (Eq. 8, Eq. 9 of C_z, or Eq. 9 of the PSD) by name: the descriptors and
/// their standard errors, the range fitted, the points and the rms log residual.
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct SelfAffineFitResult {
    /// D.
    d: f64,
    /// ξ⊥ (m).
    xi_perp: f64,
    /// ξ∥ (m).
    xi_par: f64,
    /// Standard error of D.
    d_err: f64,
    /// Standard error of ξ⊥ (m).
    xi_perp_err: f64,
    /// Standard error of ξ∥ (m).
    xi_par_err: f64,
    /// (first, last) lag fitted (m), or the wavelengths 1/f of a PSD fit.
    lag_range: (f64, f64),
    /// Points fitted.
    n_points: usize,
    /// rms of the log residuals.
    rms_log_residual: f64,
}

impl From<SelfAffineFit> for SelfAffineFitResult {
    fn from(f: SelfAffineFit) -> Self {
        SelfAffineFitResult {
            d: f.d,
            xi_perp: f.xi_perp,
            xi_par: f.xi_par,
            d_err: f.d_err,
            xi_perp_err: f.xi_perp_err,
            xi_par_err: f.xi_par_err,
            lag_range: f.range,
            n_points: f.n_points,
            rms_log_residual: f.rms_log_residual,
        }
    }
}

/// Fit of a C_z by Eq. 8 (`model="eq8"`) or the C_z implied by Eq. 9 (`"eq9"`): lag (m), cz (m²,
/// NaN allowed), count (pairs), dx (m), optional lag range.
#[pyfunction]
#[pyo3(signature = (lag, cz, count, dx, lag_range=None, model="eq8"))]
fn fit_hdc<'py>(
    py: Python<'py>,
    lag: PyReadonlyArray1<'py, f64>,
    cz: PyReadonlyArray1<'py, f64>,
    count: PyReadonlyArray1<'py, i64>,
    dx: f64,
    lag_range: Option<(f64, f64)>,
    model: &str,
) -> PyResult<SelfAffineFitResult> {
    let model = hdc_model(model)?;
    let (lag, cz) = (slice1("lag", &lag)?, slice1("cz", &cz)?);
    let count =
        count.as_slice().map_err(|_| InvalidDataError::new_err("count: array must be C-contiguous int64"))?;
    let fit = py.detach(|| fit::fit_hdc_model(lag, cz, count, dx, lag_range, model)).map_err(to_py)?;
    Ok(fit.into())
}

/// I_β(a) = ∫₁^∞ u^(−β)(1 − cos au) du by `method` "auto", "series" (a ≤ 20) or "contour".
#[pyfunction]
#[pyo3(signature = (beta, a, method="auto"))]
fn tail_integral(beta: f64, a: f64, method: &str) -> PyResult<f64> {
    let method = match method {
        "auto" => TailMethod::Auto,
        "series" => TailMethod::Series,
        "contour" => TailMethod::Contour,
        other => {
            return Err(InvalidParameterError::new_err(format!(
                "method must be 'auto', 'series' or 'contour', got {other:?}"
            )))
        }
    };
    synth::tail_integral(beta, a, method).map_err(to_py)
}

fn hdc_model(model: &str) -> PyResult<HdcModel> {
    match model {
        "eq8" => Ok(HdcModel::Eq8),
        "eq9" => Ok(HdcModel::Eq9),
        other => Err(InvalidParameterError::new_err(format!("model must be 'eq8' or 'eq9', got {other:?}"))),
    }
}

/// What the descriptors say by themselves (`rubbertrac_core::surface::descriptors`).
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct DescriptorValues {
    /// rms height σ (m) of the model's C_z plateau.
    sigma: f64,
    /// Topothesy k = (3 − D) ξ⊥² ξ∥ (m³) of Eq. 9.
    topothesy: f64,
    /// f_min = 1/ξ∥ (cycles/m).
    f_min: f64,
}

/// σ, k and f_min of the descriptors under `model` ("eq8" | "eq9").
#[pyfunction]
fn descriptor_values(d: f64, xi_perp: f64, xi_par: f64, model: &str) -> PyResult<DescriptorValues> {
    descriptors::check(d, xi_perp, xi_par).map_err(to_py)?;
    Ok(DescriptorValues {
        sigma: descriptors::sigma(d, xi_perp, hdc_model(model)?),
        topothesy: descriptors::topothesy(d, xi_perp, xi_par),
        f_min: 1.0 / xi_par,
    })
}

/// C_z (m²) at lags (m, ≥ 0) of `model`: Eq. 8, or the C_z implied by Eq. 9 ("eq9").
#[pyfunction]
fn descriptor_hdc<'py>(
    py: Python<'py>,
    d: f64,
    xi_perp: f64,
    xi_par: f64,
    lag: PyReadonlyArray1<'py, f64>,
    model: &str,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (model, lag) = (hdc_model(model)?, slice1("lag", &lag)?);
    let out = py.detach(|| descriptors::hdc(d, xi_perp, xi_par, model, lag)).map_err(to_py)?;
    Ok(out.into_pyarray(py))
}

/// Eq. 9's one-sided PSD (m³) at frequencies f ≥ 0 (cycles/m).
#[pyfunction]
fn descriptor_psd<'py>(
    py: Python<'py>,
    d: f64,
    xi_perp: f64,
    xi_par: f64,
    f: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let f = slice1("f", &f)?;
    let out = py.detach(|| descriptors::psd(d, xi_perp, xi_par, f)).map_err(to_py)?;
    Ok(out.into_pyarray(py))
}

/// Eq. 9 fit of a one-sided PSD: f (1/m, increasing), psd (m³), optional frequency range.
#[pyfunction]
#[pyo3(signature = (f, psd, f_range=None))]
fn fit_psd<'py>(
    py: Python<'py>,
    f: PyReadonlyArray1<'py, f64>,
    psd: PyReadonlyArray1<'py, f64>,
    f_range: Option<(f64, f64)>,
) -> PyResult<SelfAffineFitResult> {
    let (f, s) = (slice1("f", &f)?, slice1("psd", &psd)?);
    let fit = py.detach(|| fit::fit_psd(f, s, f_range)).map_err(to_py)?;
    Ok(fit.into())
}

/// The broken-line least squares behind both fits (`rubbertrac_core::surface::fit::BrokenLine`).
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct BrokenLineResult {
    /// Level of the flat segment.
    c: f64,
    /// Slope of the sloped segment.
    b: f64,
    /// Abscissa of the break.
    x_break: f64,
    /// Gauss–Newton covariance of (c, b, x_break).
    covariance: [[f64; 3]; 3],
    /// Points on the flat segment.
    n_flat: usize,
    /// Weighted rms residual.
    rms_residual: f64,
    /// Where the break lies: "interior", "low" or "high" (an end of the data).
    break_at: &'static str,
}

/// The broken-line least squares behind both fits.
#[pyfunction]
fn fit_broken_line<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    y: PyReadonlyArray1<'py, f64>,
    w: PyReadonlyArray1<'py, f64>,
    flat_above: bool,
) -> PyResult<BrokenLineResult> {
    let (x, y, w) = (slice1("x", &x)?, slice1("y", &y)?, slice1("w", &w)?);
    let plateau = if flat_above { Plateau::AboveBreak } else { Plateau::BelowBreak };
    let l = py.detach(|| fit::fit_broken_line(x, y, w, plateau)).map_err(to_py)?;
    let at = match l.break_at {
        fit::BreakAt::Interior => "interior",
        fit::BreakAt::LowEnd => "low",
        fit::BreakAt::HighEnd => "high",
    };
    Ok(BrokenLineResult {
        c: l.c,
        b: l.b,
        x_break: l.x_break,
        covariance: l.covariance,
        n_flat: l.n_flat,
        rms_residual: l.rms_residual,
        break_at: at,
    })
}

fn spectrum(d: f64, xi_perp: f64, xi_par: f64, model: &str) -> PyResult<SelfAffineSpectrum> {
    let model = match model {
        "eq8" => SpectrumModel::Eq8,
        "eq9" => SpectrumModel::Eq9,
        other => {
            return Err(InvalidParameterError::new_err(format!(
                "model must be 'eq8' or 'eq9', got {other:?}"
            )))
        }
    };
    SelfAffineSpectrum::new(d, xi_perp, xi_par, model).map_err(to_py)
}

/// `rows × n` self-affine heights (m) by spectral synthesis, seeded.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn synthesize<'py>(
    py: Python<'py>,
    d: f64,
    xi_perp: f64,
    xi_par: f64,
    n: usize,
    dx: f64,
    rows: usize,
    seed: u64,
    model: &str,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let spec = spectrum(d, xi_perp, xi_par, model)?;
    let z = py.detach(|| synth::synthesize(&spec, n, dx, rows, seed)).map_err(to_py)?;
    let a = Array2::from_shape_vec((rows, n), z)
        .map_err(|e| InvalidParameterError::new_err(format!("rows, n: {e}")))?;
    Ok(a.into_pyarray(py))
}

/// The discrete one-sided PSD (m³) of the synthesis at f_m = m/(n dx), m = 0..=n/2 (S_0 = 0).
#[pyfunction]
fn synth_psd<'py>(
    py: Python<'py>,
    d: f64,
    xi_perp: f64,
    xi_par: f64,
    n: usize,
    dx: f64,
    model: &str,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let spec = spectrum(d, xi_perp, xi_par, model)?;
    Ok(spec.discrete_psd(n, dx).map_err(to_py)?.into_pyarray(py))
}

/// (level, corner) of the synthesis spectrum: (k, 1/ξ∥) for "eq9", (A, f_c) for "eq8".
#[pyfunction]
fn synth_corner(d: f64, xi_perp: f64, xi_par: f64, model: &str) -> PyResult<(f64, f64)> {
    let spec = spectrum(d, xi_perp, xi_par, model)?;
    Ok((spec.level(), spec.corner()))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<SelfAffineFitResult>()?;
    m.add_class::<BrokenLineResult>()?;
    m.add_function(wrap_pyfunction!(fit_hdc, m)?)?;
    m.add_function(wrap_pyfunction!(fit_psd, m)?)?;
    m.add_function(wrap_pyfunction!(fit_broken_line, m)?)?;
    m.add_function(wrap_pyfunction!(synthesize, m)?)?;
    m.add_function(wrap_pyfunction!(synth_psd, m)?)?;
    m.add_function(wrap_pyfunction!(synth_corner, m)?)?;
    m.add_function(wrap_pyfunction!(tail_integral, m)?)?;
    m.add_class::<DescriptorValues>()?;
    m.add_function(wrap_pyfunction!(descriptor_values, m)?)?;
    m.add_function(wrap_pyfunction!(descriptor_hdc, m)?)?;
    m.add_function(wrap_pyfunction!(descriptor_psd, m)?)?;
    Ok(())
}
