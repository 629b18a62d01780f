//! Binding of `rubbertrac_core::surface::{distribution, summits}`: height moments, histogram
//! density and summits (docs/model.md §1).

use numpy::{IntoPyArray, PyArray1, PyReadonlyArrayDyn};
use pyo3::prelude::*;
use rubbertrac_core::surface::{distribution, summits as core_summits};

use crate::arrays::profiles;
use crate::errors::{to_py, InvalidParameterError};

type Array<'py, T> = Bound<'py, PyArray1<T>>;
type HistogramArrays<'py> = (Array<'py, f64>, Array<'py, u64>, Array<'py, f64>, usize);
type SummitTuple<'py> = (Array<'py, f64>, f64, f64, f64, f64, usize, usize, usize);

/// (count, mean, sigma, skewness, kurtosis) of the finite heights; Pearson kurtosis.
#[pyfunction]
fn height_moments(py: Python<'_>, z: PyReadonlyArrayDyn<'_, f64>) -> PyResult<(usize, f64, f64, f64, f64)> {
    let p = profiles("z", &z)?;
    let m = py.detach(|| distribution::moments(p)).map_err(to_py)?;
    Ok((m.count, m.mean, m.sigma, m.skewness, m.kurtosis))
}

/// (edges, counts, density, outside) of the finite heights, `bins` equal bins over `range`.
#[pyfunction]
#[pyo3(signature = (z, bins, range=None))]
fn height_histogram<'py>(
    py: Python<'py>,
    z: PyReadonlyArrayDyn<'py, f64>,
    bins: usize,
    range: Option<(f64, f64)>,
) -> PyResult<HistogramArrays<'py>> {
    let p = profiles("z", &z)?;
    let h = py.detach(|| distribution::histogram(p, bins, range)).map_err(to_py)?;
    Ok((h.edges.into_pyarray(py), h.counts.into_pyarray(py), h.density.into_pyarray(py), h.outside))
}

/// (heights, mean_plane, sigma, scale, shift, window_samples, windows, skipped): maxima over
/// windows of `window` (same unit as `dx`).
#[pyfunction]
fn summits<'py>(
    py: Python<'py>,
    z: PyReadonlyArrayDyn<'py, f64>,
    dx: f64,
    window: f64,
) -> PyResult<SummitTuple<'py>> {
    if !(dx.is_finite() && dx > 0.0) {
        return Err(InvalidParameterError::new_err(format!("dx must be finite and > 0, got {dx}")));
    }
    let p = profiles("z", &z)?;
    let s = py.detach(|| core_summits::summits(p, dx, window)).map_err(to_py)?;
    Ok((s.heights.into_pyarray(py), s.mean_plane, s.sigma, s.scale, s.shift, s.window, s.windows, s.skipped))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(height_moments, m)?)?;
    m.add_function(wrap_pyfunction!(height_histogram, m)?)?;
    m.add_function(wrap_pyfunction!(summits, m)?)?;
    Ok(())
}
