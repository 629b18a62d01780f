//! Binding of `rubbertrac_core::surface::preprocess`: detrending and spike removal.

use numpy::{IntoPyArray, PyArray1, PyReadonlyArrayDyn};
use pyo3::prelude::*;
use rubbertrac_core::surface::preprocess::{self, DespikeOptions, Trend};

use crate::arrays::profiles;
use crate::errors::{to_py, InvalidParameterError};

type Array<'py, T> = Bound<'py, PyArray1<T>>;

/// The heights with a trend removed, flattened row-major: `kind` is "mean", "polynomial" (with
/// `degree`) or "plane".
#[pyfunction]
fn detrend<'py>(
    py: Python<'py>,
    z: PyReadonlyArrayDyn<'py, f64>,
    kind: &str,
    degree: usize,
) -> PyResult<Array<'py, f64>> {
    let trend = match kind {
        "mean" => Trend::Mean,
        "polynomial" => Trend::Polynomial(degree),
        "plane" => Trend::Plane,
        other => {
            return Err(InvalidParameterError::new_err(format!(
                "kind must be 'mean', 'polynomial' or 'plane', got {other:?}"
            )))
        }
    };
    let p = profiles("z", &z)?;
    let out = py.detach(|| preprocess::detrend(p, trend)).map_err(to_py)?;
    Ok(out.into_pyarray(py))
}

/// Heights with the spikes set to NaN and their mask, flattened row-major.
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct DespikeResult {
    /// Heights, spikes NaN.
    z: Py<PyArray1<f64>>,
    /// True where a spike was removed.
    mask: Py<PyArray1<bool>>,
    /// Spikes removed.
    removed: usize,
    /// Passes run.
    passes: usize,
}

/// Hampel spike removal on the finite heights.
#[pyfunction]
fn despike<'py>(
    py: Python<'py>,
    z: PyReadonlyArrayDyn<'py, f64>,
    window: usize,
    threshold: f64,
    floor: f64,
    max_passes: usize,
) -> PyResult<DespikeResult> {
    let p = profiles("z", &z)?;
    let options = DespikeOptions { window, threshold, floor, max_passes };
    let d = py.detach(|| preprocess::despike(p, &options)).map_err(to_py)?;
    Ok(DespikeResult {
        z: d.z.into_pyarray(py).unbind(),
        mask: d.mask.into_pyarray(py).unbind(),
        removed: d.removed,
        passes: d.passes,
    })
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<DespikeResult>()?;
    m.add_function(wrap_pyfunction!(detrend, m)?)?;
    m.add_function(wrap_pyfunction!(despike, m)?)?;
    Ok(())
}
