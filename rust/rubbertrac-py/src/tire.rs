//! Binding of `rubbertrac_core::tire`: the brush model (docs/model.md §5–6, Sect. 4 of the paper).
//!
//! A frozen class holds a validated [`BrushTire`] (its beta-function expansion built once);
//! the published curves, the tabulated-law curve and the slip kinematics are functions. Every
//! kernel runs with the GIL released.

use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use rubbertrac_core::readings::StaticLaw;
use rubbertrac_core::tire::general::{curve_general, peak_numerical, CurveParts, Geometry};
use rubbertrac_core::tire::{kinematics, published, BrushTire, Curve, Peak};

use crate::arrays::{choice, slice1};
use crate::errors::to_py;

type Array<'py, T> = Bound<'py, PyArray1<T>>;

/// A μ–slip curve (`rubbertrac_core::tire::Curve`), one value per slip.
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct CurveResult {
    /// μ = F_x/F_z.
    mu: Py<PyArray1<f64>>,
    /// F_x (N).
    force: Py<PyArray1<f64>>,
    /// Adhesion (stick) share α_a of the patch.
    adhesion_ratio: Py<PyArray1<f64>>,
    /// Sliding share α_s.
    sliding_ratio: Py<PyArray1<f64>>,
    /// Adhesional slip S_a = S/(1 − S) (Eq. 20).
    adhesional_slip: Py<PyArray1<f64>>,
}

fn curve_result(py: Python<'_>, c: Curve) -> CurveResult {
    CurveResult {
        mu: c.mu.into_pyarray(py).unbind(),
        force: c.force.into_pyarray(py).unbind(),
        adhesion_ratio: c.adhesion_ratio.into_pyarray(py).unbind(),
        sliding_ratio: c.sliding_ratio.into_pyarray(py).unbind(),
        adhesional_slip: c.adhesional_slip.into_pyarray(py).unbind(),
    }
}

/// The maximum of μ(S) (`rubbertrac_core::tire::Peak`).
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct PeakResult {
    /// Slip of the maximum.
    slip: f64,
    /// μ there.
    mu: f64,
    /// Adhesion share there.
    adhesion_ratio: f64,
    /// Sliding share there.
    sliding_ratio: f64,
    /// Whether the maximum lies inside (0, 1).
    interior: bool,
    /// The critical slip, where it exists.
    critical_slip: Option<f64>,
}

impl From<Peak> for PeakResult {
    fn from(p: Peak) -> Self {
        PeakResult {
            slip: p.slip,
            mu: p.mu,
            adhesion_ratio: p.adhesion_ratio,
            sliding_ratio: p.sliding_ratio,
            interior: p.interior,
            critical_slip: p.critical_slip,
        }
    }
}

/// The velocities of Eq. 1 at broadcast points.
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct SlipSharesResult {
    /// Slip velocity v = S v_x (m/s).
    slip_velocity: Py<PyArray1<f64>>,
    /// Deformation share v_d (m/s).
    deformation_velocity: Py<PyArray1<f64>>,
    /// Sliding share v_s (m/s).
    sliding_velocity: Py<PyArray1<f64>>,
    /// True where the slip is taken up by deformation alone.
    deformation_only: Py<PyArray1<bool>>,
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

    /// S*_aC = 3μ_s F_z/C_s (Eq. 31).
    #[getter]
    fn critical_adhesional_slip(&self) -> f64 {
        self.inner.critical_adhesional_slip()
    }

    /// S*_C = S*_aC/(1 + S*_aC) (Eq. 36).
    #[getter]
    fn critical_slip(&self) -> f64 {
        self.inner.critical_slip()
    }

    /// The curve at every slip in [0, 1].
    fn curve(&self, py: Python<'_>, slip: PyReadonlyArray1<'_, f64>) -> PyResult<CurveResult> {
        let s = slice1("slip", &slip)?;
        let t = &self.inner;
        let c = py.detach(|| t.curve(s)).map_err(to_py)?;
        Ok(curve_result(py, c))
    }

    /// The maximum of μ(S) (Eqs. 38–40 for n = 0).
    fn peak(&self) -> PeakResult {
        self.inner.peak().into()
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

    /// Pickling (every protocol): rebuilt from (load, contact_length, width, kx).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> (Bound<'py, pyo3::types::PyType>, (f64, f64, f64, f64)) {
        let g = &slf.get().inner;
        (slf.get_type(), (g.load, g.contact_length, g.width, g.kx))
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

/// The brush curve of a general law on `geometry`: ln p nodes and ln μ_k as `rows` rows (1, or
/// one per slip), the static law derived by the reading `static_law` with μ_s at p_m.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn brush_curve_general<'py>(
    py: Python<'py>,
    geometry: &TireGeometry,
    ln_pressure: PyReadonlyArray1<'py, f64>,
    ln_mu_kinetic: PyReadonlyArray1<'py, f64>,
    rows: usize,
    slip: PyReadonlyArray1<'py, f64>,
    mu_s: f64,
    static_law: &Bound<'py, PyAny>,
) -> PyResult<CurveResult> {
    let rule = choice("static_law", static_law, &STATIC_LAWS)?;
    let g = geometry.inner;
    let (lp, lk, s) =
        (slice1("pressure", &ln_pressure)?, slice1("mu", &ln_mu_kinetic)?, slice1("slip", &slip)?);
    let c = py.detach(|| curve_general(&g, lp, lk, rows, mu_s, rule, s)).map_err(to_py)?;
    Ok(curve_result(py, c))
}

const STATIC_LAWS: [(&str, StaticLaw); 2] =
    [("load_exponent", StaticLaw::LoadExponent), ("scaled", StaticLaw::Scaled)];

/// The maximum of μ(S) of the curve `f` (a callable taking an array of slips and returning an
/// object with `mu`, `adhesion_ratio` and `sliding_ratio` arrays), found numerically by the
/// core (grid of `points` slips, Brent refinement to `xtol`). An exception raised by `f` is
/// re-raised.
#[pyfunction]
fn general_peak(py: Python<'_>, f: &Bound<'_, PyAny>, points: i64, xtol: f64) -> PyResult<PeakResult> {
    let mut failure: Option<PyErr> = None;
    let mut call = |s: &[f64]| -> rubbertrac_core::Result<CurveParts> {
        let parts = (|| -> PyResult<CurveParts> {
            let out = f.call1((s.to_vec().into_pyarray(py),))?;
            let get = |name: &str| -> PyResult<Vec<f64>> { out.getattr(name)?.extract::<Vec<f64>>() };
            Ok((get("mu")?, get("adhesion_ratio")?, get("sliding_ratio")?))
        })();
        match parts {
            Ok(p) => Ok(p), // the core checks the lengths
            Err(e) => {
                failure.get_or_insert(e);
                Err(rubbertrac_core::Error::data("f", "the curve raised an exception"))
            }
        }
    };
    let r = peak_numerical(&mut call, points, xtol);
    if let Some(e) = failure {
        return Err(e);
    }
    Ok(r.map_err(to_py)?.into())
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

/// The velocities of Eq. 1 at broadcast points.
#[pyfunction]
fn slip_shares<'py>(
    py: Python<'py>,
    slip: PyReadonlyArray1<'py, f64>,
    vehicle_speed: PyReadonlyArray1<'py, f64>,
    deformation_ratio: PyReadonlyArray1<'py, f64>,
) -> PyResult<SlipSharesResult> {
    let (s, v, r) = (
        slice1("slip", &slip)?,
        slice1("vehicle_speed", &vehicle_speed)?,
        slice1("deformation_ratio", &deformation_ratio)?,
    );
    let o = py.detach(|| kinematics::slip_shares(s, v, r)).map_err(to_py)?;
    Ok(SlipSharesResult {
        slip_velocity: o.slip_velocity.into_pyarray(py).unbind(),
        deformation_velocity: o.deformation_velocity.into_pyarray(py).unbind(),
        sliding_velocity: o.sliding_velocity.into_pyarray(py).unbind(),
        deformation_only: o.deformation_only.into_pyarray(py).unbind(),
    })
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<BrushTireKernel>()?;
    m.add_class::<TireGeometry>()?;
    m.add_class::<CurveResult>()?;
    m.add_class::<PeakResult>()?;
    m.add_class::<SlipSharesResult>()?;
    m.add_function(wrap_pyfunction!(tire_f1, m)?)?;
    m.add_function(wrap_pyfunction!(tire_f2_published, m)?)?;
    m.add_function(wrap_pyfunction!(brush_curve_general, m)?)?;
    m.add_function(wrap_pyfunction!(general_peak, m)?)?;
    m.add_function(wrap_pyfunction!(slip_from_speeds, m)?)?;
    m.add_function(wrap_pyfunction!(slip_shares, m)?)?;
    Ok(())
}
