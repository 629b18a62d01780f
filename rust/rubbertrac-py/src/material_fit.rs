//! Binding of `rubbertrac_core::material::{fit, isotherms}`: NNLS, Prony fits, shift-law fits
//! and the shifting of raw isotherms (docs/model.md §7).

use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;
use rubbertrac_core::material::fit::{self, LawFit};
use rubbertrac_core::material::isotherms::{self, Criterion, IsothermOptions, Vertical};
use rubbertrac_core::material::{Shift, Source};
use rubbertrac_core::tolerances::{
    ISOTHERM_MERGE_DECADES, ISOTHERM_MIN_OVERLAP_DECADES, ISOTHERM_TEMPERATURE_TOLERANCE,
    PRONY_FIT_TERMS_PER_DECADE,
};

use crate::arrays::slice1;
use crate::errors::{to_py, InvalidDataError, InvalidParameterError};
use crate::material::{MasterCurveKernel, ShiftFunction};

/// A Prony series fitted by NNLS, by name: the series, the candidate relaxation times, the
/// relative errors of G′ and G″ over the fitted points, the NNLS passes and the points.
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct PronyFitResult {
    /// G∞, Pa.
    g_inf: f64,
    /// g_i > 0, Pa.
    g: Py<PyArray1<f64>>,
    /// τ_i, s.
    tau: Py<PyArray1<f64>>,
    /// The candidate relaxation times, s.
    tau_grid: Py<PyArray1<f64>>,
    /// rms relative error of G′.
    rms_storage: f64,
    /// Largest relative error of G′.
    max_storage: f64,
    /// rms relative error of G″.
    rms_loss: f64,
    /// Largest relative error of G″.
    max_loss: f64,
    /// NNLS passes.
    iterations: usize,
    /// Frequencies fitted.
    n_points: usize,
}
/// A shift law fitted to (T, log10 a_T): its parameters by name, their standard errors, the
/// residuals and their rms.
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct LawFitResult {
    /// Parameter names: ("c1", "c2") for WLF, ("activation_energy",) for Arrhenius.
    names: Vec<&'static str>,
    /// Parameter values (c1, c2 K; or E_a J/mol), in the order of `names`.
    params: Vec<f64>,
    /// Their standard errors.
    stderr: Vec<f64>,
    /// Residuals of log10 a_T.
    residuals: Py<PyArray1<f64>>,
    /// rms of the residuals.
    rms: f64,
}

/// The NNLS solution x ≥ 0 of min ‖A x − b‖.
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct NnlsResult {
    /// The solution.
    x: Py<PyArray1<f64>>,
    /// ‖A x − b‖.
    residual_norm: f64,
    /// Active-set passes.
    iterations: usize,
}
/// Raw isotherms shifted into a master curve, by name: per isotherm (sorted as the core groups
/// them) its temperature (°C), point count, log10 a_T, log10 b_T, mismatch and overlap; the
/// anchor isotherm's index; the merged master curve (ω rad/s at T_ref, G′, G″ Pa) and how
/// many points each merged point stands for.
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct IsothermShift {
    /// Isotherm temperatures, °C.
    temperature: Py<PyArray1<f64>>,
    /// Points per isotherm.
    counts: Vec<usize>,
    /// log10 a_T per isotherm.
    log_at: Py<PyArray1<f64>>,
    /// log10 b_T per isotherm.
    log_bt: Py<PyArray1<f64>>,
    /// rms log mismatch against the neighbour each was shifted onto.
    mismatch: Py<PyArray1<f64>>,
    /// Overlap with that neighbour, decades.
    overlap: Py<PyArray1<f64>>,
    /// Index of the anchor isotherm (nearest T_ref).
    anchor: usize,
    /// Merged reduced frequencies, rad/s.
    omega: Py<PyArray1<f64>>,
    /// Merged G′, Pa.
    storage: Py<PyArray1<f64>>,
    /// Merged G″, Pa.
    loss: Py<PyArray1<f64>>,
    /// Raw points per merged point.
    merged: Vec<usize>,
}

/// x ≥ 0 minimising ‖A x − b‖ for a C-contiguous float64 `a` (m × n).
#[pyfunction]
fn nnls<'py>(
    py: Python<'py>,
    a: PyReadonlyArray2<'py, f64>,
    b: PyReadonlyArray1<'py, f64>,
) -> PyResult<NnlsResult> {
    let (m, n) = (a.shape()[0], a.shape()[1]);
    if !a.is_c_contiguous() {
        return Err(InvalidDataError::new_err("A: array must be C-contiguous float64"));
    }
    let data =
        a.as_slice().map_err(|_| InvalidDataError::new_err("A: array must be C-contiguous float64"))?;
    let b = slice1("b", &b)?;
    let r = py.detach(|| fit::nnls_row_major(data, m, n, b)).map_err(to_py)?;
    Ok(NnlsResult {
        x: r.x.into_pyarray(py).unbind(),
        residual_norm: r.residual_norm,
        iterations: r.iterations,
    })
}

/// A Prony series fitted by NNLS to a table master curve (sampled log-uniformly).
#[pyfunction]
#[pyo3(signature = (curve, terms_per_decade=None, loss_weight=1.0))]
fn fit_prony_table<'py>(
    py: Python<'py>,
    curve: PyRef<'py, MasterCurveKernel>,
    terms_per_decade: Option<f64>,
    loss_weight: f64,
) -> PyResult<PronyFitResult> {
    let Source::Table(t) = curve.inner.source() else {
        return Err(InvalidParameterError::new_err("curve: a table master curve is required"));
    };
    let tpd = terms_per_decade.unwrap_or(PRONY_FIT_TERMS_PER_DECADE);
    let f = py.detach(|| fit::fit_prony_table(t, tpd, loss_weight)).map_err(to_py)?;
    Ok(PronyFitResult {
        g_inf: f.prony.g_inf(),
        g: f.prony.g().to_vec().into_pyarray(py).unbind(),
        tau: f.prony.tau().to_vec().into_pyarray(py).unbind(),
        tau_grid: f.tau_grid.into_pyarray(py).unbind(),
        rms_storage: f.rms_storage,
        max_storage: f.max_storage,
        rms_loss: f.rms_loss,
        max_loss: f.max_loss,
        iterations: f.iterations,
        n_points: f.n_points,
    })
}

/// A shift law fitted by `fit` (the core's fit_wlf or fit_arrhenius), GIL released.
fn fit_law<'py>(
    py: Python<'py>,
    temperature: &PyReadonlyArray1<'py, f64>,
    log_at: &PyReadonlyArray1<'py, f64>,
    t_ref: f64,
    fit: fn(&[f64], &[f64], f64) -> rubbertrac_core::error::Result<LawFit>,
) -> PyResult<LawFitResult> {
    let (t, l) = (slice1("temperature", temperature)?, slice1("log_at", log_at)?);
    let f = py.detach(|| fit(t, l, t_ref)).map_err(to_py)?;
    Ok(law_result(py, f))
}

fn law_result(py: Python<'_>, f: LawFit) -> LawFitResult {
    let (names, params) = match f.shift {
        Shift::Wlf { c1, c2, .. } => (vec!["c1", "c2"], vec![c1, c2]),
        Shift::Arrhenius { activation_energy, .. } => (vec!["activation_energy"], vec![activation_energy]),
        _ => (Vec::new(), Vec::new()),
    };
    LawFitResult {
        names,
        params,
        stderr: f.stderr,
        residuals: f.residuals.into_pyarray(py).unbind(),
        rms: f.rms,
    }
}

/// WLF (c1, c2) fitted to (T °C, log10 a_T) at fixed t_ref.
#[pyfunction]
fn fit_wlf<'py>(
    py: Python<'py>,
    temperature: PyReadonlyArray1<'py, f64>,
    log_at: PyReadonlyArray1<'py, f64>,
    t_ref: f64,
) -> PyResult<LawFitResult> {
    fit_law(py, &temperature, &log_at, t_ref, fit::fit_wlf)
}

/// Arrhenius (E_a) fitted to (T °C, log10 a_T) at fixed t_ref.
#[pyfunction]
fn fit_arrhenius<'py>(
    py: Python<'py>,
    temperature: PyReadonlyArray1<'py, f64>,
    log_at: PyReadonlyArray1<'py, f64>,
    t_ref: f64,
) -> PyResult<LawFitResult> {
    fit_law(py, &temperature, &log_at, t_ref, fit::fit_arrhenius)
}

/// Raw isotherms (ω rad/s, G′, G″ Pa, T °C) shifted into a master curve at t_ref; with `shift`
/// the horizontal shifts are taken from it instead of fitted.
#[pyfunction]
#[pyo3(signature = (
    omega, storage, loss, temperature, t_ref, vertical="none", shift_on="storage", temperature_tolerance=None,
    min_overlap=None, merge_decades=None, shift=None
))]
#[allow(clippy::too_many_arguments)]
fn shift_isotherms<'py>(
    py: Python<'py>,
    omega: PyReadonlyArray1<'py, f64>,
    storage: PyReadonlyArray1<'py, f64>,
    loss: PyReadonlyArray1<'py, f64>,
    temperature: PyReadonlyArray1<'py, f64>,
    t_ref: f64,
    vertical: &str,
    shift_on: &str,
    temperature_tolerance: Option<f64>,
    min_overlap: Option<f64>,
    merge_decades: Option<f64>,
    shift: Option<PyRef<'py, ShiftFunction>>,
) -> PyResult<IsothermShift> {
    let (w, a, b, t) = (
        slice1("frequency", &omega)?,
        slice1("storage", &storage)?,
        slice1("loss", &loss)?,
        slice1("temperature", &temperature)?,
    );
    let options = IsothermOptions {
        vertical: Vertical::parse(vertical).map_err(to_py)?,
        shift_on: Criterion::parse(shift_on).map_err(to_py)?,
        temperature_tolerance: temperature_tolerance.unwrap_or(ISOTHERM_TEMPERATURE_TOLERANCE),
        min_overlap: min_overlap.unwrap_or(ISOTHERM_MIN_OVERLAP_DECADES),
        merge_decades: merge_decades.unwrap_or(ISOTHERM_MERGE_DECADES),
    };
    let fixed: Option<Shift> = shift.map(|s| s.inner.clone());
    let r = py
        .detach(|| isotherms::shift_isotherms(w, a, b, t, t_ref, &options, fixed.as_ref()))
        .map_err(to_py)?;
    Ok(IsothermShift {
        temperature: r.temperature.into_pyarray(py).unbind(),
        counts: r.counts,
        log_at: r.log_at.into_pyarray(py).unbind(),
        log_bt: r.log_bt.into_pyarray(py).unbind(),
        mismatch: r.mismatch.into_pyarray(py).unbind(),
        overlap: r.overlap.into_pyarray(py).unbind(),
        anchor: r.anchor,
        omega: r.omega.into_pyarray(py).unbind(),
        storage: r.storage.into_pyarray(py).unbind(),
        loss: r.loss.into_pyarray(py).unbind(),
        merged: r.merged,
    })
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(nnls, m)?)?;
    m.add_class::<PronyFitResult>()?;
    m.add_class::<IsothermShift>()?;
    m.add_class::<LawFitResult>()?;
    m.add_class::<NnlsResult>()?;
    m.add_function(wrap_pyfunction!(fit_prony_table, m)?)?;
    m.add_function(wrap_pyfunction!(fit_wlf, m)?)?;
    m.add_function(wrap_pyfunction!(fit_arrhenius, m)?)?;
    m.add_function(wrap_pyfunction!(shift_isotherms, m)?)?;
    Ok(())
}
