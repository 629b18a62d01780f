//! The Python exceptions, one per kind of [`rubbertrac_core::Error`], all `ValueError`s.

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use rubbertrac_core::Error;

create_exception!(
    _core,
    RubbertracError,
    PyValueError,
    "Base of every error rubbertrac_rs raises for bad input or failed numerics; a ValueError."
);
create_exception!(
    _core,
    InvalidParameterError,
    RubbertracError,
    "A scalar argument lies outside its domain (dx <= 0, D outside (2, 3), ...)."
);
create_exception!(
    _core,
    InvalidDataError,
    RubbertracError,
    "Array data are unusable: empty, wrong shape or dtype, non-finite where finite values are needed."
);
create_exception!(
    _core,
    InsufficientDataError,
    RubbertracError,
    "The data are valid but too few or too smooth for the statistic asked for."
);
create_exception!(
    _core,
    ConvergenceError,
    RubbertracError,
    "An iterative method did not reach its tolerance."
);

/// Maps a core error to its Python exception; the message names the argument and the value.
pub fn to_py(e: Error) -> PyErr {
    let msg = e.to_string();
    match e {
        Error::InvalidParameter { .. } => InvalidParameterError::new_err(msg),
        Error::InvalidData { .. } => InvalidDataError::new_err(msg),
        Error::InsufficientData { .. } => InsufficientDataError::new_err(msg),
        Error::NoConvergence { .. } => ConvergenceError::new_err(msg),
        _ => RubbertracError::new_err(msg),
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("RubbertracError", py.get_type::<RubbertracError>())?;
    m.add("InvalidParameterError", py.get_type::<InvalidParameterError>())?;
    m.add("InvalidDataError", py.get_type::<InvalidDataError>())?;
    m.add("InsufficientDataError", py.get_type::<InsufficientDataError>())?;
    m.add("ConvergenceError", py.get_type::<ConvergenceError>())?;
    Ok(())
}
