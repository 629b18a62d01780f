//! Binding of `rubbertrac_core::surface`, one file per core module group.

use pyo3::prelude::*;

mod distribution;
mod fit;
mod hdc_psd;
mod preprocess;

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    hdc_psd::register(m)?;
    fit::register(m)?;
    distribution::register(m)?;
    preprocess::register(m)?;
    Ok(())
}
