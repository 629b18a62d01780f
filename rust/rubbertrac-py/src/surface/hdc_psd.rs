//! Binding of `rubbertrac_core::surface::{hdc, psd}`.

use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1, PyReadonlyArrayDyn};
use pyo3::prelude::*;
use rubbertrac_core::surface::hdc;
use rubbertrac_core::surface::psd::{self, Detrend, DropoutPolicy, Window};

use crate::arrays::{choice, profiles};
use crate::errors::{to_py, InvalidParameterError};

/// A one-sided PSD and its bookkeeping (`rubbertrac_core::surface::psd::Psd`).
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct PsdResult {
    /// Frequencies (cycles/m).
    f: Py<PyArray1<f64>>,
    /// One-sided PSD (m³).
    psd: Py<PyArray1<f64>>,
    /// Segments averaged.
    segments: usize,
    /// Segments skipped (an unbridged dropout).
    skipped: usize,
    /// Samples bridged by interpolation.
    bridged: usize,
}

/// A height-difference correlation (`rubbertrac_core::surface::hdc::Hdc`).
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct HdcResult {
    /// Lags in samples, or None for every lag 1..=len(cz).
    lags: Option<Py<PyArray1<i64>>>,
    /// C_z (m²) at each lag.
    cz: Py<PyArray1<f64>>,
    /// Pairs of finite heights at each lag.
    count: Py<PyArray1<i64>>,
}

fn hdc_result(py: Python<'_>, h: hdc::Hdc) -> HdcResult {
    let lags = match h.lags {
        hdc::Lags::Consecutive { .. } => None,
        hdc::Lags::Listed(v) => {
            Some(v.iter().map(|&k| k as i64).collect::<Vec<i64>>().into_pyarray(py).unbind())
        }
    };
    HdcResult { lags, cz: h.cz.into_pyarray(py).unbind(), count: h.count.into_pyarray(py).unbind() }
}

/// C_z at every lag 1..=max_lag (samples), Eq. 7 by FFT.
#[pyfunction]
fn hdc_all<'py>(py: Python<'py>, z: PyReadonlyArrayDyn<'py, f64>, max_lag: usize) -> PyResult<HdcResult> {
    let p = profiles("z", &z)?;
    let h = py.detach(|| hdc::height_difference_correlation(p, max_lag)).map_err(to_py)?;
    Ok(hdc_result(py, h))
}

/// C_z at the given lags (samples, strictly increasing).
#[pyfunction]
fn hdc_at<'py>(
    py: Python<'py>,
    z: PyReadonlyArrayDyn<'py, f64>,
    lags: PyReadonlyArray1<'py, i64>,
) -> PyResult<HdcResult> {
    let p = profiles("z", &z)?;
    let lags: Vec<usize> = lags
        .as_array()
        .iter()
        .map(|&k| {
            usize::try_from(k)
                .map_err(|_| InvalidParameterError::new_err(format!("lags must be >= 1, got {k}")))
        })
        .collect::<PyResult<_>>()?;
    let h = py.detach(|| hdc::height_difference_correlation_at(p, &lags)).map_err(to_py)?;
    Ok(hdc_result(py, h))
}

const WINDOWS: [(&str, Window); 4] = [
    ("boxcar", Window::Boxcar),
    ("hann", Window::Hann),
    ("hamming", Window::Hamming),
    ("blackman", Window::Blackman),
];
const DETRENDS: [(&str, Detrend); 3] =
    [("none", Detrend::None), ("mean", Detrend::Mean), ("linear", Detrend::Linear)];

fn psd_result(py: Python<'_>, s: psd::Psd) -> PsdResult {
    PsdResult {
        f: s.freq.into_pyarray(py).unbind(),
        psd: s.psd.into_pyarray(py).unbind(),
        segments: s.segments,
        skipped: s.skipped,
        bridged: s.bridged,
    }
}

/// The periodogram averaged over rows.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn psd_periodogram<'py>(
    py: Python<'py>,
    z: PyReadonlyArrayDyn<'py, f64>,
    dx: f64,
    window_name: &Bound<'py, PyAny>,
    detrend_name: &Bound<'py, PyAny>,
    max_gap: usize,
    max_bridged_fraction: f64,
) -> PyResult<PsdResult> {
    let p = profiles("z", &z)?;
    let (w, d) = (choice("window", window_name, &WINDOWS)?, choice("detrend", detrend_name, &DETRENDS)?);
    let policy = DropoutPolicy { max_gap, max_bridged_fraction };
    let s = py.detach(|| psd::periodogram(p, dx, w, d, policy)).map_err(to_py)?;
    Ok(psd_result(py, s))
}

/// Welch's average over segments of all rows.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn psd_welch<'py>(
    py: Python<'py>,
    z: PyReadonlyArrayDyn<'py, f64>,
    dx: f64,
    nperseg: usize,
    noverlap: usize,
    window_name: &Bound<'py, PyAny>,
    detrend_name: &Bound<'py, PyAny>,
    max_gap: usize,
    max_bridged_fraction: f64,
) -> PyResult<PsdResult> {
    let p = profiles("z", &z)?;
    let (w, d) = (choice("window", window_name, &WINDOWS)?, choice("detrend", detrend_name, &DETRENDS)?);
    let policy = DropoutPolicy { max_gap, max_bridged_fraction };
    let s = py.detach(|| psd::welch(p, dx, nperseg, noverlap, w, d, policy)).map_err(to_py)?;
    Ok(psd_result(py, s))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PsdResult>()?;
    m.add_class::<HdcResult>()?;
    m.add_function(wrap_pyfunction!(psd_periodogram, m)?)?;
    m.add_function(wrap_pyfunction!(psd_welch, m)?)?;
    m.add_function(wrap_pyfunction!(hdc_all, m)?)?;
    m.add_function(wrap_pyfunction!(hdc_at, m)?)?;
    Ok(())
}
