//! Binding of `rubbertrac_core::material`: shift functions and master curves (docs/model.md §7).
//!
//! Two frozen classes hold the validated core objects, so that a curve's PCHIP slopes are
//! computed once and every evaluation goes straight to the parallel kernel with the GIL released.

use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1, PyReadwriteArray1};
use pyo3::prelude::*;
use rubbertrac_core::material::{
    MasterCurve, Pchip, Prony, Quantity, Shift, Source, TableCurve, VerticalShift,
};

use crate::arrays::slice1;
use crate::errors::{to_py, InvalidDataError};

type Array<'py, T> = Bound<'py, PyArray1<T>>;

/// A validated shift function log10 a_T(T) (WLF, Arrhenius or a PCHIP table); T in °C.
#[pyclass(frozen, module = "rubbertrac_rs._core")]
pub struct ShiftFunction {
    pub(crate) inner: Shift,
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
    pub(crate) inner: MasterCurve,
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

    /// Fills `out[k]` with `quantities[k]` and `outside` with the extrapolation flags at
    /// broadcast (ω, T): each of `omega` (rad/s) and `temperature` (°C) has the common length
    /// or length 1; the outputs (C-contiguous, typically `numpy.empty`) have the common length.
    fn evaluate_into<'py>(
        &self,
        py: Python<'py>,
        omega: PyReadonlyArray1<'py, f64>,
        temperature: PyReadonlyArray1<'py, f64>,
        quantities: Vec<String>,
        mut out: Vec<PyReadwriteArray1<'py, f64>>,
        mut outside: PyReadwriteArray1<'py, bool>,
    ) -> PyResult<()> {
        let (w, t) = (slice1("omega", &omega)?, slice1("T", &temperature)?);
        let q =
            quantities.iter().map(|s| Quantity::parse(s)).collect::<Result<Vec<_>, _>>().map_err(to_py)?;
        let mut outs = out
            .iter_mut()
            .map(|a| {
                a.as_slice_mut()
                    .map_err(|_| InvalidDataError::new_err("out: arrays must be C-contiguous float64"))
            })
            .collect::<PyResult<Vec<&mut [f64]>>>()?;
        let flags = outside
            .as_slice_mut()
            .map_err(|_| InvalidDataError::new_err("outside: array must be C-contiguous bool"))?;
        let c = &self.inner;
        py.detach(|| c.evaluate_into(w, t, &q, &mut outs, flags)).map_err(to_py)
    }

    /// The same curve with G′ × `storage_factor` and G″ × `loss_factor` (both > 0).
    fn with_scale(&self, storage_factor: f64, loss_factor: f64) -> PyResult<Self> {
        self.inner
            .with_scale(storage_factor, loss_factor)
            .map(|inner| MasterCurveKernel { inner })
            .map_err(to_py)
    }

    /// The same curve with a vertical shift b_T: "rouse" (T/T_ref in kelvin) or "table"
    /// (log10 b_T over `temperature`, °C).
    #[pyo3(signature = (kind, temperature=None, log_bt=None))]
    fn with_vertical(
        &self,
        kind: &str,
        temperature: Option<PyReadonlyArray1<'_, f64>>,
        log_bt: Option<PyReadonlyArray1<'_, f64>>,
    ) -> PyResult<Self> {
        let v = match (kind, &temperature, &log_bt) {
            ("rouse", None, None) => VerticalShift::Rouse,
            ("table", Some(t), Some(l)) => {
                let (t, l) = (slice1("temperature", t)?, slice1("log_bt", l)?);
                let p = Pchip::new("temperature", t.to_vec(), "log_bt", l.to_vec()).map_err(to_py)?;
                VerticalShift::Table(p)
            }
            _ => {
                return Err(InvalidDataError::new_err(format!(
                    "vertical: kind {kind:?} takes {}",
                    if kind == "table" { "temperature and log_bt" } else { "no arrays" }
                )))
            }
        };
        self.inner.with_vertical(v).map(|inner| MasterCurveKernel { inner }).map_err(to_py)
    }

    /// The same curve valid for lo ≤ T ≤ hi (°C) only.
    fn with_temperature_range(&self, lo: f64, hi: f64) -> PyResult<Self> {
        self.inner.with_temperature_range(lo, hi).map(|inner| MasterCurveKernel { inner }).map_err(to_py)
    }

    /// The declared valid temperature range (°C), if any.
    fn temperature_range(&self) -> Option<(f64, f64)> {
        self.inner.temperature_range()
    }

    /// The factors (on G′, on G″) of `with_scale`; (1, 1) without.
    fn scale(&self) -> (f64, f64) {
        self.inner.scale()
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
