//! Binding of `rubbertrac_core::material`: shift functions and master curves (MODEL.md §7).
//!
//! Two frozen classes hold the validated core objects, so that a curve's PCHIP slopes are
//! computed once and every evaluation goes straight to the parallel kernel with the GIL released.

use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use rubbertrac_core::material::{MasterCurve, Prony, Quantity, Shift, Source, TableCurve};

use crate::arrays::slice1;
use crate::errors::to_py;

type Array<'py, T> = Bound<'py, PyArray1<T>>;
/// (values per quantity, extrapolated flags if asked for).
type Evaluated<'py> = (Vec<Array<'py, f64>>, Option<Array<'py, bool>>);

/// A validated shift function log10 a_T(T) (WLF, Arrhenius or a PCHIP table); T in °C.
#[pyclass(frozen, module = "rubbertrac_rs._core")]
pub struct ShiftFunction {
    inner: Shift,
}

#[pymethods]
impl ShiftFunction {
    /// WLF: log10 a_T = −c1 (T − t_ref)/(c2 + T − t_ref); c1 > 0, c2 > 0 (K), t_ref in °C.
    #[staticmethod]
    fn wlf(c1: f64, c2: f64, t_ref: f64) -> PyResult<Self> {
        Shift::wlf(c1, c2, t_ref).map(|inner| ShiftFunction { inner }).map_err(to_py)
    }

    /// Arrhenius: log10 a_T = E_a/(R ln 10) (1/T − 1/T_ref) in kelvin; E_a in J/mol.
    #[staticmethod]
    fn arrhenius(activation_energy: f64, t_ref: f64) -> PyResult<Self> {
        Shift::arrhenius(activation_energy, t_ref).map(|inner| ShiftFunction { inner }).map_err(to_py)
    }

    /// A PCHIP table of log10 a_T over T (°C), strictly monotone T.
    #[staticmethod]
    fn table(temperature: PyReadonlyArray1<'_, f64>, log_at: PyReadonlyArray1<'_, f64>) -> PyResult<Self> {
        let (t, l) = (slice1("temperature", &temperature)?, slice1("log_at", &log_at)?);
        Shift::table(t, l).map(|inner| ShiftFunction { inner }).map_err(to_py)
    }

    /// log10 a_T at every temperature of `temperature` (°C).
    fn log_at<'py>(
        &self,
        py: Python<'py>,
        temperature: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Array<'py, f64>> {
        let t = slice1("T", &temperature)?;
        let s = &self.inner;
        let out = py.detach(|| s.log_at_many("T", t)).map_err(to_py)?;
        Ok(out.into_pyarray(py))
    }

    /// The same law referred to `t_ref` (°C).
    fn with_reference(&self, t_ref: f64) -> PyResult<Self> {
        self.inner.with_reference(t_ref).map(|inner| ShiftFunction { inner }).map_err(to_py)
    }

    /// ("wlf", [c1, c2, t_ref]) | ("arrhenius", [E_a, t_ref]) | ("table", [T..., log_at...]).
    fn parameters(&self) -> (String, Vec<f64>) {
        match &self.inner {
            Shift::Wlf { c1, c2, t_ref } => ("wlf".into(), vec![*c1, *c2, *t_ref]),
            Shift::Arrhenius { activation_energy, t_ref } => {
                ("arrhenius".into(), vec![*activation_energy, *t_ref])
            }
            Shift::Table(p) => ("table".into(), p.x().iter().chain(p.y()).copied().collect()),
            _ => ("unknown".into(), Vec::new()),
        }
    }
}

/// A validated master curve (Prony series or log–log table at t_ref) with its shift.
#[pyclass(frozen, module = "rubbertrac_rs._core")]
pub struct MasterCurveKernel {
    inner: MasterCurve,
}

impl MasterCurveKernel {
    /// The core master curve, for the other bindings' kernels.
    pub(crate) fn curve(&self) -> &MasterCurve {
        &self.inner
    }
}

fn curve(source: Source, t_ref: f64, shift: Option<PyRef<'_, ShiftFunction>>) -> PyResult<MasterCurveKernel> {
    let shift = shift.map(|s| s.inner.clone());
    MasterCurve::new(source, t_ref, shift).map(|inner| MasterCurveKernel { inner }).map_err(to_py)
}

#[pymethods]
impl MasterCurveKernel {
    /// A Prony series G∞ + Σ g_i e^(−t/τ_i) (Pa, s) at t_ref (°C).
    #[staticmethod]
    #[pyo3(signature = (g_inf, g_i, tau_i, t_ref, shift=None))]
    fn prony(
        g_inf: f64,
        g_i: PyReadonlyArray1<'_, f64>,
        tau_i: PyReadonlyArray1<'_, f64>,
        t_ref: f64,
        shift: Option<PyRef<'_, ShiftFunction>>,
    ) -> PyResult<Self> {
        let p = Prony::new(g_inf, slice1("g_i", &g_i)?, slice1("tau_i", &tau_i)?).map_err(to_py)?;
        curve(Source::Prony(p), t_ref, shift)
    }

    /// A table of G′, G″ (Pa) over ω (rad/s) at t_ref (°C), log–log PCHIP.
    #[staticmethod]
    #[pyo3(signature = (omega, storage, loss, extrapolate, t_ref, shift=None))]
    fn table(
        omega: PyReadonlyArray1<'_, f64>,
        storage: PyReadonlyArray1<'_, f64>,
        loss: PyReadonlyArray1<'_, f64>,
        extrapolate: bool,
        t_ref: f64,
        shift: Option<PyRef<'_, ShiftFunction>>,
    ) -> PyResult<Self> {
        let (w, a, b) = (slice1("frequency", &omega)?, slice1("storage", &storage)?, slice1("loss", &loss)?);
        let t = TableCurve::new(w, a, b, extrapolate).map_err(to_py)?;
        curve(Source::Table(t), t_ref, shift)
    }

    /// (values per quantity, extrapolated flags or None) at broadcast (ω, T): each of `omega`
    /// (rad/s) and `temperature` (°C) has the common length or length 1.
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        omega: PyReadonlyArray1<'py, f64>,
        temperature: PyReadonlyArray1<'py, f64>,
        quantities: Vec<String>,
        flags: bool,
    ) -> PyResult<Evaluated<'py>> {
        let (w, t) = (slice1("omega", &omega)?, slice1("T", &temperature)?);
        let q =
            quantities.iter().map(|s| Quantity::parse(s)).collect::<Result<Vec<_>, _>>().map_err(to_py)?;
        let c = &self.inner;
        let e = py.detach(|| c.evaluate(w, t, &q, flags)).map_err(to_py)?;
        let values = e.values.into_iter().map(|v| v.into_pyarray(py)).collect();
        Ok((values, flags.then(|| e.extrapolated.into_pyarray(py))))
    }

    /// The (ω_min, ω_max) of a table curve in rad/s, or None for a Prony series.
    fn omega_range(&self) -> Option<(f64, f64)> {
        match self.inner.source() {
            Source::Table(t) => Some(t.omega_range()),
            _ => None,
        }
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<ShiftFunction>()?;
    m.add_class::<MasterCurveKernel>()?;
    Ok(())
}
