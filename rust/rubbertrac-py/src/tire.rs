//! Binding of `rubbertrac_core::tire`: the brush model (docs/model.md §5–6, Sect. 4 of the paper).
//!
//! A frozen class holds a validated [`BrushTire`] (its beta-function expansion built once);
//! the published curves, the tabulated-law curve and the slip kinematics are functions. Every
//! kernel runs with the GIL released.

use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use rubbertrac_core::tire::general::{curve_tabulated, Geometry};
use rubbertrac_core::tire::{kinematics, published, BrushTire, Curve};

use crate::arrays::slice1;
use crate::errors::to_py;

type Array<'py, T> = Bound<'py, PyArray1<T>>;
/// (mu, force, adhesion_ratio, sliding_ratio, adhesional_slip).
/// (slip velocity, deformation velocity, sliding velocity, deformation_only).
type SharesArrays<'py> = (Array<'py, f64>, Array<'py, f64>, Array<'py, f64>, Array<'py, bool>);
type CurveArrays<'py> = (Array<'py, f64>, Array<'py, f64>, Array<'py, f64>, Array<'py, f64>, Array<'py, f64>);

fn curve_arrays(py: Python<'_>, c: Curve) -> CurveArrays<'_> {
    (
        c.mu.into_pyarray(py),
        c.force.into_pyarray(py),
        c.adhesion_ratio.into_pyarray(py),
        c.sliding_ratio.into_pyarray(py),
        c.adhesional_slip.into_pyarray(py),
    )
}

/// A validated power-law brush tire (Eqs. 18–40).
#[pyclass(frozen, module = "rubbertrac_rs._core")]
pub struct BrushTireKernel {
    inner: BrushTire,
}

#[pymethods]
impl BrushTireKernel {
    /// load (N), contact_length, width (m), kx (N/m³), mu0, mu_s, n in [0, 1).
    #[new]
    fn new(
        load: f64,
        contact_length: f64,
        width: f64,
        kx: f64,
        mu0: f64,
        mu_s: f64,
        n: f64,
    ) -> PyResult<Self> {
        BrushTire::new(load, contact_length, width, kx, mu0, mu_s, n)
            .map(|inner| BrushTireKernel { inner })
            .map_err(to_py)
    }

    /// (p_m in Pa, C_s in N, S*_aC, S*_C) (Eqs. 25, 29, 31, 36).
    fn derived(&self) -> (f64, f64, f64, f64) {
        let t = &self.inner;
        (t.peak_pressure(), t.slip_stiffness(), t.critical_adhesional_slip(), t.critical_slip())
    }

    /// (mu, force, adhesion_ratio, sliding_ratio, adhesional_slip) at every slip in [0, 1].
    fn curve<'py>(&self, py: Python<'py>, slip: PyReadonlyArray1<'py, f64>) -> PyResult<CurveArrays<'py>> {
        let s = slice1("slip", &slip)?;
        let t = &self.inner;
        let c = py.detach(|| t.curve(s)).map_err(to_py)?;
        Ok(curve_arrays(py, c))
    }

    /// (slip, mu, adhesion_ratio, sliding_ratio, interior, critical_slip or None).
    fn peak(&self) -> (f64, f64, f64, f64, bool, Option<f64>) {
        let p = self.inner.peak();
        (p.slip, p.mu, p.adhesion_ratio, p.sliding_ratio, p.interior, p.critical_slip)
    }
}

/// The geometry and stiffness of a brush tire (F_z, l, w, k_x), checked, and what follows from
/// them alone (Eqs. 25, 29, 31, 36): the one home of those formulas for every tire.
#[pyclass(frozen, module = "rubbertrac_rs._core")]
pub struct TireGeometry {
    inner: Geometry,
}

#[pymethods]
impl TireGeometry {
    /// load (N), contact_length, width (m), kx (N/m³), each finite and > 0.
    #[new]
    fn new(load: f64, contact_length: f64, width: f64, kx: f64) -> PyResult<Self> {
        Geometry::new(load, contact_length, width, kx).map(|inner| TireGeometry { inner }).map_err(to_py)
    }

    /// Pickling: rebuilt from (load, contact_length, width, kx).
    fn __getnewargs__(&self) -> (f64, f64, f64, f64) {
        let g = &self.inner;
        (g.load, g.contact_length, g.width, g.kx)
    }

    /// p_m = 3F_z/(2wl) (Eq. 25), Pa.
    #[getter]
    fn peak_pressure(&self) -> f64 {
        self.inner.peak_pressure()
    }

    /// C_s = w l² k_x/2 (Eq. 29), N.
    #[getter]
    fn slip_stiffness(&self) -> f64 {
        self.inner.slip_stiffness()
    }

    /// S*_aC = 3μ_s F_z/C_s (Eq. 31) for the static coefficient μ_s at p_m.
    fn critical_adhesional_slip(&self, mu_s: f64) -> f64 {
        self.inner.critical_adhesional_slip(mu_s)
    }

    /// S*_C = S*_aC/(1 + S*_aC) (Eq. 36).
    fn critical_slip(&self, mu_s: f64) -> f64 {
        self.inner.critical_slip(mu_s)
    }
}

/// f₁(α_s; γ) (Eq. 35).
#[pyfunction]
fn tire_f1<'py>(
    py: Python<'py>,
    alpha_s: PyReadonlyArray1<'py, f64>,
    gamma: f64,
) -> PyResult<Array<'py, f64>> {
    let s = slice1("alpha_s", &alpha_s)?;
    let out = py.detach(|| published::f1(s, gamma)).map_err(to_py)?;
    Ok(out.into_pyarray(py))
}

/// f₂(α_s; n) as published (Eq. 41).
#[pyfunction]
fn tire_f2_published<'py>(
    py: Python<'py>,
    alpha_s: PyReadonlyArray1<'py, f64>,
    gamma: f64,
    n: f64,
) -> PyResult<Array<'py, f64>> {
    let s = slice1("alpha_s", &alpha_s)?;
    let out = py.detach(|| published::f2_published(s, gamma, n)).map_err(to_py)?;
    Ok(out.into_pyarray(py))
}

/// The brush curve of a tabulated law: ln p nodes, ln μ_k and ln μ_st as `rows` rows.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn brush_curve_tabulated<'py>(
    py: Python<'py>,
    load: f64,
    contact_length: f64,
    width: f64,
    kx: f64,
    ln_pressure: PyReadonlyArray1<'py, f64>,
    ln_mu_kinetic: PyReadonlyArray1<'py, f64>,
    ln_mu_static: PyReadonlyArray1<'py, f64>,
    rows: usize,
    slip: PyReadonlyArray1<'py, f64>,
) -> PyResult<CurveArrays<'py>> {
    let g = Geometry::new(load, contact_length, width, kx).map_err(to_py)?;
    let (lp, lk, ls) = (
        slice1("pressure", &ln_pressure)?,
        slice1("mu", &ln_mu_kinetic)?,
        slice1("mu_static", &ln_mu_static)?,
    );
    let s = slice1("slip", &slip)?;
    let c = py.detach(|| curve_tabulated(&g, lp, lk, ls, rows, s)).map_err(to_py)?;
    Ok(curve_arrays(py, c))
}

/// S = (v_x − v_c)/v_x at broadcast points (each array of the common length or 1).
#[pyfunction]
fn slip_from_speeds<'py>(
    py: Python<'py>,
    vehicle_speed: PyReadonlyArray1<'py, f64>,
    tread_base_speed: PyReadonlyArray1<'py, f64>,
) -> PyResult<Array<'py, f64>> {
    let (a, b) = (slice1("vehicle_speed", &vehicle_speed)?, slice1("tread_base_speed", &tread_base_speed)?);
    let out = py.detach(|| kinematics::slip_from_speeds(a, b)).map_err(to_py)?;
    Ok(out.into_pyarray(py))
}

/// (v, v_d, v_s, deformation_only) of Eq. 1 at broadcast points.
#[pyfunction]
fn slip_shares<'py>(
    py: Python<'py>,
    slip: PyReadonlyArray1<'py, f64>,
    vehicle_speed: PyReadonlyArray1<'py, f64>,
    deformation_ratio: PyReadonlyArray1<'py, f64>,
) -> PyResult<SharesArrays<'py>> {
    let (s, v, r) = (
        slice1("slip", &slip)?,
        slice1("vehicle_speed", &vehicle_speed)?,
        slice1("deformation_ratio", &deformation_ratio)?,
    );
    let o = py.detach(|| kinematics::slip_shares(s, v, r)).map_err(to_py)?;
    Ok((
        o.slip_velocity.into_pyarray(py),
        o.deformation_velocity.into_pyarray(py),
        o.sliding_velocity.into_pyarray(py),
        o.deformation_only.into_pyarray(py),
    ))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<BrushTireKernel>()?;
    m.add_class::<TireGeometry>()?;
    m.add_function(wrap_pyfunction!(tire_f1, m)?)?;
    m.add_function(wrap_pyfunction!(tire_f2_published, m)?)?;
    m.add_function(wrap_pyfunction!(brush_curve_tabulated, m)?)?;
    m.add_function(wrap_pyfunction!(slip_from_speeds, m)?)?;
    m.add_function(wrap_pyfunction!(slip_shares, m)?)?;
    Ok(())
}
