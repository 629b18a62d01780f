//! Python binding of rubbertrac-core, built as `rubbertrac_rs._core`.
//!
//! Each function validates, borrows its arrays without copying (C-contiguous float64, which the
//! Python layer guarantees), releases the GIL, calls the core and converts its error into one of
//! the exceptions of [`errors`]. No numerics live here, and no `unsafe` code.
#![forbid(unsafe_code)]

use pyo3::prelude::*;

mod arrays;
mod contact;
mod errors;
mod friction;
mod io;
mod material;
mod material_fit;
mod payne;
mod surface;
mod tire;
mod tire_law;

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

/// (x, f(x)) at a minimum of the Python callable `f` on [a, b] by Brent's method to within
/// `xtol·(1 + |x|)` (the core's one scalar minimiser). An exception raised by `f` is re-raised;
/// a value that is not a real number is refused.
#[pyfunction]
fn minimize_scalar(f: &Bound<'_, PyAny>, a: f64, b: f64, xtol: f64) -> PyResult<(f64, f64)> {
    for (name, v) in [("a", a), ("b", b)] {
        if !v.is_finite() {
            return Err(errors::to_py(rubbertrac_core::Error::parameter(name, v, "finite")));
        }
    }
    if !(xtol.is_finite() && xtol > 0.0) {
        return Err(errors::to_py(rubbertrac_core::Error::parameter("xtol", xtol, "finite and > 0")));
    }
    let mut failure: Option<PyErr> = None;
    let r = rubbertrac_core::brent_minimize(
        |x| {
            if failure.is_some() {
                return f64::NAN;
            }
            match f.call1((x,)).and_then(|v| v.extract::<f64>()) {
                Ok(v) => v,
                Err(e) => {
                    failure = Some(e);
                    f64::NAN
                }
            }
        },
        a,
        b,
        xtol,
    );
    if let Some(e) = failure {
        return Err(e);
    }
    r.map_err(errors::to_py)
}

/// The defaults and limits the core owns, by name, for the Python layer (which declares none
/// of its own): the largest |height|, the thread cap, the despike and PSD defaults.
#[pyfunction]
fn limits() -> Vec<(&'static str, f64)> {
    use rubbertrac_core::tolerances as t;
    vec![
        ("max_abs_height", rubbertrac_core::error::MAX_ABS_HEIGHT),
        ("max_threads", rubbertrac_core::parallel::MAX_THREADS as f64),
        ("despike_window", t::DESPIKE_WINDOW as f64),
        ("despike_threshold", t::DESPIKE_THRESHOLD),
        ("despike_floor", t::DESPIKE_FLOOR),
        ("despike_max_passes", t::DESPIKE_MAX_PASSES as f64),
        ("psd_max_gap", t::PSD_DEFAULT_MAX_GAP as f64),
        ("psd_max_bridged_fraction", t::PSD_DEFAULT_MAX_BRIDGED_FRACTION),
        ("zero_celsius_kelvin", rubbertrac_core::material::shift::ZERO_CELSIUS_IN_KELVIN),
        ("general_pm_cover_rtol", t::GENERAL_PM_COVER_RTOL),
        ("frequency_duplicate_rtol", t::FREQUENCY_DUPLICATE_RTOL),
        ("gas_constant", rubbertrac_core::material::shift::GAS_CONSTANT),
    ]
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_function(wrap_pyfunction!(set_num_threads, m)?)?;
    m.add_function(wrap_pyfunction!(get_num_threads, m)?)?;
    m.add_function(wrap_pyfunction!(minimize_scalar, m)?)?;
    m.add_function(wrap_pyfunction!(limits, m)?)?;
    surface::register(m)?;
    material::register(m)?;
    contact::register(m)?;
    material_fit::register(m)?;
    payne::register(m)?;
    tire::register(m)?;
    tire_law::register(m)?;
    io::register(m)?;
    friction::register(m)?;
    Ok(())
}
