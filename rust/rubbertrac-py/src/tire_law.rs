//! Binding of `rubbertrac_core::tire::law`: the pressure nodes and checks of a general brush
//! tire's law, and the rules of a friction model's hand-over to the tire.

use numpy::{
    IntoPyArray, PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2, PyReadonlyArrayDyn,
    PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use rubbertrac_core::tire::law;

use crate::arrays::slice1;
use crate::errors::{to_py, InvalidDataError};

type Array<'py> = Bound<'py, PyArray1<f64>>;

/// The nodes at which a callable law is sampled (`rubbertrac_core::tire::law::law_grid`).
#[pyfunction]
#[pyo3(signature = (p_m, given=None))]
fn general_law_grid<'py>(
    py: Python<'py>,
    p_m: f64,
    given: Option<PyReadonlyArray1<'py, f64>>,
) -> PyResult<Array<'py>> {
    let given = given.as_ref().map(|g| slice1("pressure_grid", g)).transpose()?;
    Ok(law::law_grid(p_m, given).map_err(to_py)?.into_pyarray(py))
}

/// A (pressure, μ) table checked and ended at p_m (`rubbertrac_core::tire::law::law_table`).
#[pyfunction]
fn general_law_table<'py>(
    py: Python<'py>,
    p_m: f64,
    pressure: PyReadonlyArray1<'py, f64>,
    mu: PyReadonlyArray1<'py, f64>,
) -> PyResult<(Array<'py>, Array<'py>)> {
    let (p, m) = law::law_table(p_m, slice1("pressure", &pressure)?, slice1("mu", &mu)?).map_err(to_py)?;
    Ok((p.into_pyarray(py), m.into_pyarray(py)))
}

/// Checks that the values a law returned are finite friction coefficients > 0.
#[pyfunction]
fn check_law_values(values: PyReadonlyArrayDyn<'_, f64>, place: &str) -> PyResult<()> {
    let shape = values.shape().to_vec();
    let v = values.as_array();
    let flat: Vec<f64> = v.iter().copied().collect();
    law::check_values(&flat, &shape, place).map_err(to_py)
}

/// The pressure nodes of a friction model's hand-over to a tire.
#[pyfunction]
fn handover_pressures<'py>(py: Python<'py>, p_m: f64, decades: f64) -> PyResult<Array<'py>> {
    Ok(law::handover_pressures(p_m, decades).map_err(to_py)?.into_pyarray(py))
}

/// The velocity nodes of the hand-over for these slips' sliding velocities, or None.
#[pyfunction]
fn velocity_nodes<'py>(py: Python<'py>, v: PyReadonlyArray1<'py, f64>) -> PyResult<Option<Array<'py>>> {
    Ok(law::velocity_nodes(slice1("v", &v)?).map(|n| n.into_pyarray(py)))
}

fn table<'a>(name: &str, a: &'a PyReadonlyArray2<'_, f64>) -> PyResult<(&'a [f64], usize, usize)> {
    let (rows, cols) = (a.shape()[0], a.shape()[1]);
    let s = a
        .as_slice()
        .map_err(|_| InvalidDataError::new_err(format!("{name}: array must be C-contiguous float64")))?;
    Ok((s, rows, cols))
}

/// μ at velocities `v` from a table sampled at the velocity nodes, linear in (ln v, ln μ).
#[pyfunction]
fn interpolate_in_velocity<'py>(
    py: Python<'py>,
    nodes: PyReadonlyArray1<'py, f64>,
    sampled: PyReadonlyArray2<'py, f64>,
    v: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (t, rows, cols) = table("sampled", &sampled)?;
    let nodes = slice1("nodes", &nodes)?;
    if rows != nodes.len() || rows < 2 {
        return Err(InvalidDataError::new_err("sampled: one row per velocity node, at least 2"));
    }
    let v = slice1("v", &v)?;
    law::interpolate_in_velocity(nodes, t, cols, v).into_pyarray(py).reshape([v.len(), cols])
}

/// The low-pressure rule of the hand-over applied to `mu` (rows × pressures).
#[pyfunction]
fn continue_low_pressures<'py>(
    py: Python<'py>,
    mu: PyReadonlyArray2<'py, f64>,
    holds: PyReadonlyArray2<'py, bool>,
    pressure: PyReadonlyArray1<'py, f64>,
    velocity: PyReadonlyArray1<'py, f64>,
    temperature: f64,
    p_m: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (m, rows, cols) = table("mu", &mu)?;
    let holds =
        holds.as_slice().map_err(|_| InvalidDataError::new_err("holds: array must be C-contiguous bool"))?;
    let (p, v) = (slice1("pressure", &pressure)?, slice1("velocity", &velocity)?);
    if holds.len() != m.len() || p.len() != cols || v.len() != rows {
        return Err(InvalidDataError::new_err("mu, holds, pressure and velocity do not match in shape"));
    }
    let mut out = m.to_vec();
    law::continue_low_pressures(&mut out, holds, p, v, temperature, p_m).map_err(to_py)?;
    out.into_pyarray(py).reshape([rows, cols])
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(general_law_grid, m)?)?;
    m.add_function(wrap_pyfunction!(general_law_table, m)?)?;
    m.add_function(wrap_pyfunction!(check_law_values, m)?)?;
    m.add_function(wrap_pyfunction!(handover_pressures, m)?)?;
    m.add_function(wrap_pyfunction!(velocity_nodes, m)?)?;
    m.add_function(wrap_pyfunction!(interpolate_in_velocity, m)?)?;
    m.add_function(wrap_pyfunction!(continue_low_pressures, m)?)?;
    Ok(())
}
