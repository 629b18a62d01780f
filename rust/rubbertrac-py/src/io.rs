//! Binding of `rubbertrac_core::io`: the PNG decoder of x3p mask images.

use numpy::{IntoPyArray, PyArray3, PyArrayMethods};
use pyo3::prelude::*;
use rubbertrac_core::io::{decode_png as core_decode_png, MAX_PNG_PIXELS};
use rubbertrac_core::Error;

use crate::errors::{to_py, InvalidDataError};

/// The image in `data` as a (height, width, channels) uint8 array (see
/// `rubbertrac_core::io::decode_png`); a corrupt or oversized image raises InvalidDataError whose
/// message is the reason alone, for the reader to prefix with the file and member.
#[pyfunction]
fn decode_png<'py>(py: Python<'py>, data: &[u8]) -> PyResult<Bound<'py, PyArray3<u8>>> {
    let img = py.detach(|| core_decode_png(data, MAX_PNG_PIXELS)).map_err(|e| match e {
        Error::InvalidData { reason, .. } => InvalidDataError::new_err(reason),
        e => to_py(e),
    })?;
    img.samples.into_pyarray(py).reshape([img.height, img.width, img.channels])
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(decode_png, m)?)?;
    Ok(())
}
