//! Borrowing NumPy arrays as core views, without copying.

use numpy::{PyReadonlyArray1, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use rubbertrac_core::surface::Profiles;

use crate::errors::{to_py, InvalidDataError, InvalidParameterError};

/// A contiguous float64 array as a slice; the Python layer converts other layouts once.
pub fn slice1<'a>(name: &str, a: &'a PyReadonlyArray1<'_, f64>) -> PyResult<&'a [f64]> {
    a.as_slice().map_err(|_| InvalidDataError::new_err(format!("{name}: array must be C-contiguous float64")))
}

/// A 1-D (one profile) or 2-D (rows are profiles) C-contiguous float64 array as [`Profiles`].
pub fn profiles<'a>(name: &'static str, a: &'a PyReadonlyArrayDyn<'_, f64>) -> PyResult<Profiles<'a>> {
    let shape = a.shape().to_vec();
    // `as_slice` also accepts Fortran order, whose memory holds the columns one after another:
    // rows would silently become columns.
    if !a.is_c_contiguous() {
        return Err(InvalidDataError::new_err(format!("{name}: array must be C-contiguous float64")));
    }
    let data = a
        .as_slice()
        .map_err(|_| InvalidDataError::new_err(format!("{name}: array must be C-contiguous float64")))?;
    let (rows, cols) = match shape.as_slice() {
        [n] => (1, *n),
        [r, c] => (*r, *c),
        _ => {
            return Err(InvalidDataError::new_err(format!(
                "{name}: expected a 1-D profile or a 2-D scan, got an array of {} dimensions",
                shape.len()
            )))
        }
    };
    Profiles::new(name, data, rows, cols).map_err(to_py)
}

/// The value of `choices` named by the string `value`, or an InvalidParameterError naming the
/// argument `name`, the value and the choices (also for a value that is not a string).
pub fn choice<T: Copy>(name: &str, value: &Bound<'_, PyAny>, choices: &[(&str, T)]) -> PyResult<T> {
    let wanted = value.extract::<String>().ok();
    if let Some(v) = choices.iter().find(|(k, _)| Some(*k) == wanted.as_deref()).map(|(_, v)| *v) {
        return Ok(v);
    }
    let names: Vec<String> = choices.iter().map(|(k, _)| format!("'{k}'")).collect();
    let shown = value.repr().map(|r| r.to_string()).unwrap_or_else(|_| "?".into());
    Err(InvalidParameterError::new_err(format!("{name} must be one of {}, got {shown}", names.join(", "))))
}
