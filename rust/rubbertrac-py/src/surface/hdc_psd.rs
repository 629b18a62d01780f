//! Binding of `rubbertrac_core::surface::{hdc, psd}`.

use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1, PyReadonlyArrayDyn};
use pyo3::prelude::*;
use rubbertrac_core::surface::hdc;

use crate::arrays::profiles;
use crate::errors::{to_py, InvalidParameterError};

type Array<'py, T> = Bound<'py, PyArray1<T>>;
type HdcArrays<'py> = (Array<'py, u64>, Array<'py, f64>, Array<'py, u64>);

fn hdc_arrays<'py>(py: Python<'py>, h: hdc::Hdc) -> HdcArrays<'py> {
    let lags: Vec<u64> = h.lags.iter().map(|&k| k as u64).collect();
    (lags.into_pyarray(py), h.cz.into_pyarray(py), h.count.into_pyarray(py))
}

/// (lags, cz, count) at every lag 1..=max_lag (samples), Eq. 7 by FFT.
#[pyfunction]
fn hdc_all<'py>(py: Python<'py>, z: PyReadonlyArrayDyn<'py, f64>, max_lag: usize) -> PyResult<HdcArrays<'py>> {
    let p = profiles("z", &z)?;
    let h = py.detach(|| hdc::height_difference_correlation(p, max_lag)).map_err(to_py)?;
    Ok(hdc_arrays(py, h))
}

/// (lags, cz, count) at the given lags (samples, strictly increasing).
#[pyfunction]
fn hdc_at<'py>(
    py: Python<'py>,
    z: PyReadonlyArrayDyn<'py, f64>,
    lags: PyReadonlyArray1<'py, i64>,
) -> PyResult<HdcArrays<'py>> {
    let p = profiles("z", &z)?;
    let lags: Vec<usize> = lags
        .as_array()
        .iter()
        .map(|&k| usize::try_from(k).map_err(|_| InvalidParameterError::new_err(format!("lags must be >= 1, got {k}"))))
        .collect::<PyResult<_>>()?;
    let h = py.detach(|| hdc::height_difference_correlation_at(p, &lags)).map_err(to_py)?;
    Ok(hdc_arrays(py, h))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(hdc_all, m)?)?;
    m.add_function(wrap_pyfunction!(hdc_at, m)?)?;
    Ok(())
}
