//! Binding of `rubbertrac_core::contact` and `rubbertrac_core::friction` (docs/model.md §2–4):
//! height distributions, Greenwood–Williamson functions and the friction model.

use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rubbertrac_core::contact::{HeightDistribution, Shape, TrackParams};
use rubbertrac_core::friction::{FrictionModel, ModelOptions, ShearStrength};
use rubbertrac_core::readings::{
    named as named_readings_table, table as readings_table, HysteresisPrefactor, SpectrumLength,
};

use crate::arrays::slice1;
use crate::errors::to_py;
use crate::material::MasterCurveKernel;

type Array<'py, T> = Bound<'py, PyArray1<T>>;

/// A validated height distribution (Gaussian, empirical or histogram, under an affine map).
#[pyclass(frozen, module = "rubbertrac_rs._core")]
pub struct HeightDistributionKernel {
    inner: HeightDistribution,
}

#[pymethods]
impl HeightDistributionKernel {
    /// The standard normal density.
    #[staticmethod]
    fn gaussian() -> Self {
        HeightDistributionKernel { inner: HeightDistribution::gaussian() }
    }

    /// The empirical distribution of `samples` (sorted once), normalised if asked.
    #[staticmethod]
    fn empirical(py: Python<'_>, samples: PyReadonlyArray1<'_, f64>, normalize: bool) -> PyResult<Self> {
        let s = slice1("samples", &samples)?;
        let inner = py.detach(|| HeightDistribution::empirical(s, normalize)).map_err(to_py)?;
        Ok(HeightDistributionKernel { inner })
    }

    /// A piecewise-constant density over `edges` with `counts` per bin.
    #[staticmethod]
    fn histogram(
        edges: PyReadonlyArray1<'_, f64>,
        counts: PyReadonlyArray1<'_, f64>,
        normalize: bool,
    ) -> PyResult<Self> {
        let (e, c) = (slice1("edges", &edges)?, slice1("counts", &counts)?);
        HeightDistribution::histogram(e, c, normalize)
            .map(|inner| HeightDistributionKernel { inner })
            .map_err(to_py)
    }

    /// The distribution of scale·Z + shift.
    fn affine(&self, scale: f64, shift: f64) -> PyResult<Self> {
        self.inner.affine(scale, shift).map(|inner| HeightDistributionKernel { inner }).map_err(to_py)
    }

    /// "gaussian", "empirical" or "histogram".
    fn kind(&self) -> &'static str {
        match self.inner.shape() {
            Shape::Gaussian => "gaussian",
            Shape::Empirical(_) => "empirical",
            Shape::Histogram(_) => "histogram",
            _ => "unknown",
        }
    }

    /// (mean, std, scale, shift).
    fn moments(&self) -> (f64, f64, f64, f64) {
        let (m, s) = self.inner.moments();
        let (a, b) = self.inner.affine_map();
        (m, s, a, b)
    }
}

/// F_n(t) (Eq. 14) at every gap of `t`.
#[pyfunction]
fn gw<'py>(
    py: Python<'py>,
    n: f64,
    t: PyReadonlyArray1<'py, f64>,
    distribution: PyRef<'py, HeightDistributionKernel>,
) -> PyResult<Array<'py, f64>> {
    let ts = slice1("t", &t)?;
    let d = &distribution.inner;
    let out = py.detach(|| d.gw_many(n, ts)).map_err(to_py)?;
    Ok(out.into_pyarray(py))
}

/// Every numeric reading of docs/model.md as (name, value) pairs.
#[pyfunction]
fn readings() -> Vec<(&'static str, f64)> {
    readings_table()
}

/// The named readings (choices by name) and their defaults as (name, value) pairs.
#[pyfunction]
fn named_readings() -> Vec<(&'static str, &'static str)> {
    named_readings_table()
}

/// A compound on a track, ready to evaluate friction maps (Eqs. 10–17).
#[pyclass(frozen, module = "rubbertrac_rs._core")]
pub struct FrictionKernel {
    inner: FrictionModel,
}

#[pymethods]
impl FrictionKernel {
    /// The model. `track` = (D, ξ⊥, ξ∥, σ, s, z_0); `tau` = ("constant", [τ]) |
    /// ("table", [v..., τ...]) | ("per_point", []); `prefactor` = name or None with
    /// `prefactor_value`; `spectrum_length` the name of ℓ in Eq. 11.
    #[new]
    #[pyo3(signature = (track, distribution, material, tau_kind, tau_values, b, prefactor, prefactor_value, spectrum_length="xi_perp"))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        track: (f64, f64, f64, f64, f64, f64),
        distribution: PyRef<'_, HeightDistributionKernel>,
        material: PyRef<'_, MasterCurveKernel>,
        tau_kind: &str,
        tau_values: PyReadonlyArray1<'_, f64>,
        b: f64,
        prefactor: Option<&str>,
        prefactor_value: f64,
        spectrum_length: &str,
    ) -> PyResult<Self> {
        let tp = TrackParams::new(track.0, track.1, track.2, track.3, track.4, track.5).map_err(to_py)?;
        let tv = slice1("tau_s", &tau_values)?;
        let tau = match tau_kind {
            "constant" if tv.len() == 1 => ShearStrength::constant(tv[0]),
            "table" if tv.len() % 2 == 0 => {
                let h = tv.len() / 2;
                ShearStrength::table(&tv[..h], &tv[h..])
            }
            "per_point" => Ok(ShearStrength::PerPoint),
            _ => Err(rubbertrac_core::Error::parameter(
                "tau_s",
                format!("{tau_kind:?} with {} values", tv.len()),
                "a constant, a table or per-point values",
            )),
        }
        .map_err(to_py)?;
        let pf = match prefactor {
            Some(name) => HysteresisPrefactor::parse(name),
            None => HysteresisPrefactor::custom(prefactor_value),
        }
        .map_err(to_py)?;
        let ell = SpectrumLength::parse(spectrum_length).map_err(to_py)?;
        let options = ModelOptions { b, prefactor: pf, spectrum_length: ell };
        let dist = distribution.inner.clone();
        let curve = material.curve().clone();
        let inner = py.detach(|| FrictionModel::new(tp, &dist, curve, tau, options)).map_err(to_py)?;
        Ok(FrictionKernel { inner })
    }

    /// Every field of the chain at the points (each argument of the common length or 1), as a
    /// dict of arrays.
    #[pyo3(signature = (pressure, velocity, temperature, tau_points=None))]
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        pressure: PyReadonlyArray1<'py, f64>,
        velocity: PyReadonlyArray1<'py, f64>,
        temperature: PyReadonlyArray1<'py, f64>,
        tau_points: Option<PyReadonlyArray1<'py, f64>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let (p, v, t) = (
            slice1("pressure", &pressure)?,
            slice1("velocity", &velocity)?,
            slice1("temperature", &temperature)?,
        );
        let tp = match &tau_points {
            Some(a) => Some(slice1("tau_s", a)?),
            None => None,
        };
        let m = &self.inner;
        let r = py.detach(|| m.evaluate(p, v, t, tp)).map_err(to_py)?;
        let d = PyDict::new(py);
        for (name, col) in [
            ("mu", r.mu),
            ("mu_hys", r.mu_hys),
            ("mu_adh", r.mu_adh),
            ("gap", r.gap),
            ("summit_gap", r.summit_gap),
            ("penetration", r.penetration),
            ("lambda_min", r.lambda_min),
            ("omega_min", r.omega_min),
            ("omega_max", r.omega_max),
            ("contact_area", r.contact_area),
            ("hysteresis_integral", r.hysteresis_integral),
            ("tau_s", r.tau_s),
        ] {
            d.set_item(name, col.into_pyarray(py))?;
        }
        for (name, col) in [("confined", r.confined), ("solved", r.solved), ("extrapolated", r.extrapolated)]
        {
            d.set_item(name, col.into_pyarray(py))?;
        }
        Ok(d)
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<HeightDistributionKernel>()?;
    m.add_class::<FrictionKernel>()?;
    m.add_function(wrap_pyfunction!(gw, m)?)?;
    m.add_function(wrap_pyfunction!(readings, m)?)?;
    m.add_function(wrap_pyfunction!(named_readings, m)?)?;
    Ok(())
}
