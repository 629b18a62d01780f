//! Python binding of rubbertrac-core, built as `rubbertrac_rs._core`.
//!
//! Each function validates, borrows its arrays without copying (C-contiguous float64, which the
//! Python layer guarantees), releases the GIL, calls the core and converts its error into one of
//! the exceptions of [`errors`]. No numerics live here.

use pyo3::prelude::*;

mod arrays;
mod contact;
mod errors;
mod material;
mod material_fit;
mod surface;
mod tire;

/// Sets the number of worker threads of every kernel; 0 restores the default.
#[pyfunction]
fn set_num_threads(py: Python<'_>, n: usize) -> PyResult<()> {
    py.detach(|| rubbertrac_core::parallel::set_num_threads(n)).map_err(errors::to_py)
}

/// The number of worker threads kernels run on.
#[pyfunction]
fn get_num_threads(py: Python<'_>) -> usize {
    py.detach(rubbertrac_core::parallel::num_threads)
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_function(wrap_pyfunction!(set_num_threads, m)?)?;
    m.add_function(wrap_pyfunction!(get_num_threads, m)?)?;
    surface::register(m)?;
    material::register(m)?;
    contact::register(m)?;
    material_fit::register(m)?;
    tire::register(m)?;
    Ok(())
}
