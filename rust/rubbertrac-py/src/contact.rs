//! Binding of `rubbertrac_core::contact` and `rubbertrac_core::friction` (docs/model.md §2–4):
//! height distributions, Greenwood–Williamson functions and the friction model.

use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rubbertrac_core::contact::{HeightDistribution, Shape, TrackParams};
use rubbertrac_core::friction::thermal::{check_rise_inputs, defaults as flash_defaults_table};
use rubbertrac_core::friction::{Body, FlashTemperature, FrictionModel, ModelOptions, ShearStrength};
use rubbertrac_core::readings::{
    named as named_readings_table, table as readings_table, ContactLength, HeatArea, HysteresisPrefactor,
    SpectrumLength,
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

    /// Mean of the distribution (units of σ).
    #[getter]
    fn mean(&self) -> f64 {
        self.inner.moments().0
    }

    /// Standard deviation (units of σ).
    #[getter]
    fn std(&self) -> f64 {
        self.inner.moments().1
    }

    /// The affine map's scale.
    #[getter]
    fn scale(&self) -> f64 {
        self.inner.affine_map().0
    }

    /// The affine map's shift.
    #[getter]
    fn shift(&self) -> f64 {
        self.inner.affine_map().1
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

/// The defaults of the flash-temperature model (docs/model.md §8) as (name, value) pairs.
#[pyfunction]
fn flash_defaults() -> Vec<(&'static str, f64)> {
    flash_defaults_table()
}

/// The flash-temperature model of frictional heating (docs/model.md §8), validated.
#[pyclass(frozen, module = "rubbertrac_rs._core")]
pub struct FlashKernel {
    inner: FlashTemperature,
}

#[pymethods]
impl FlashKernel {
    /// Rubber (k, ρc); the road by (k, ρc) or by (e, ρc) (one of `road_conductivity`,
    /// `road_effusivity`); ℓ_c by name or, with `contact_length` None, `contact_length_value` (m);
    /// the heated area by name; the tolerance of T_c (K).
    #[new]
    #[pyo3(signature = (rubber_conductivity, rubber_heat_capacity, road_conductivity, road_effusivity, road_heat_capacity, contact_length, contact_length_value, heat_area, tolerance))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        rubber_conductivity: f64,
        rubber_heat_capacity: f64,
        road_conductivity: Option<f64>,
        road_effusivity: Option<f64>,
        road_heat_capacity: f64,
        contact_length: Option<&str>,
        contact_length_value: f64,
        heat_area: &str,
        tolerance: f64,
    ) -> PyResult<Self> {
        let build = || -> rubbertrac_core::Result<FlashTemperature> {
            let rubber = Body::new(
                ("rubber_conductivity", "rubber_heat_capacity"),
                rubber_conductivity,
                rubber_heat_capacity,
            )?;
            let road = match (road_conductivity, road_effusivity) {
                (Some(_), Some(e)) => {
                    return Err(rubbertrac_core::Error::parameter(
                        "road_effusivity",
                        e,
                        "not given together with road_conductivity (the road is (k, ρc) or (e, ρc))",
                    ))
                }
                (Some(k), None) => {
                    Body::new(("road_conductivity", "road_heat_capacity"), k, road_heat_capacity)?
                }
                (None, Some(e)) => {
                    Body::from_effusivity(("road_effusivity", "road_heat_capacity"), e, road_heat_capacity)?
                }
                (None, None) => {
                    return Err(rubbertrac_core::Error::parameter(
                        "road_effusivity",
                        "None",
                        "given, or road_conductivity",
                    ))
                }
            };
            let l = match contact_length {
                Some(name) => ContactLength::parse(name)?,
                None => ContactLength::fixed(contact_length_value)?,
            };
            FlashTemperature::new(rubber, road, l, HeatArea::parse(heat_area)?, tolerance)
        };
        build().map(|inner| FlashKernel { inner }).map_err(to_py)
    }

    /// ΔT (K) for flux q (W/m²), velocity v (m/s) and contact length ℓ_c (m), arrays of one length.
    fn rise<'py>(
        &self,
        py: Python<'py>,
        flux: PyReadonlyArray1<'py, f64>,
        velocity: PyReadonlyArray1<'py, f64>,
        length: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Array<'py, f64>> {
        let (q, v, l) =
            (slice1("flux", &flux)?, slice1("velocity", &velocity)?, slice1("contact_length", &length)?);
        check_rise_inputs(q, v, l).map_err(to_py)?;
        let th = &self.inner;
        let out: Vec<f64> = (0..q.len()).map(|i| th.rise(q[i], v[i], l[i])).collect();
        Ok(out.into_pyarray(py))
    }

    /// The rubber's share of the heat at velocity v (m/s) and contact length ℓ_c (m).
    fn rubber_share<'py>(
        &self,
        py: Python<'py>,
        velocity: PyReadonlyArray1<'py, f64>,
        length: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Array<'py, f64>> {
        let (v, l) = (slice1("velocity", &velocity)?, slice1("contact_length", &length)?);
        check_rise_inputs(&[], v, l).map_err(to_py)?;
        let th = &self.inner;
        let out: Vec<f64> = v.iter().zip(l).map(|(&v, &l)| th.rubber_share(v, l)).collect();
        Ok(out.into_pyarray(py))
    }

    /// ((k, ρc) of the rubber, (k, ρc) of the road).
    fn bodies(&self) -> ((f64, f64), (f64, f64)) {
        let (r, s) = (self.inner.rubber, self.inner.road);
        ((r.conductivity, r.heat_capacity), (s.conductivity, s.heat_capacity))
    }

    /// (rubber, road) effusivities e = √(k ρc), W s^½/(m² K).
    fn effusivities(&self) -> (f64, f64) {
        (self.inner.rubber.effusivity(), self.inner.road.effusivity())
    }
}

/// A compound on a track, ready to evaluate friction maps (Eqs. 10–17).
#[pyclass(frozen, module = "rubbertrac_rs._core")]
pub struct FrictionKernel {
    inner: FrictionModel,
}

/// The interfacial shear strength τ_s of Eq. 16, checked by the core: a constant, a table over
/// sliding velocity, or values given per point at evaluation.
#[pyclass(frozen, module = "rubbertrac_rs._core")]
pub struct ShearStrengthLaw {
    inner: ShearStrength,
}

#[pymethods]
impl ShearStrengthLaw {
    /// The same τ_s (Pa, finite, ≥ 0) at every velocity.
    #[staticmethod]
    fn constant(tau: f64) -> PyResult<Self> {
        ShearStrength::constant(tau).map(|inner| ShearStrengthLaw { inner }).map_err(to_py)
    }

    /// τ_s (Pa) at velocities v (m/s), log–log PCHIP between them.
    #[staticmethod]
    fn table(velocity: PyReadonlyArray1<'_, f64>, tau: PyReadonlyArray1<'_, f64>) -> PyResult<Self> {
        let (v, t) = (slice1("tau_s velocities", &velocity)?, slice1("tau_s values", &tau)?);
        ShearStrength::table(v, t).map(|inner| ShearStrengthLaw { inner }).map_err(to_py)
    }

    /// τ_s given per point (`tau_points` of `FrictionKernel.evaluate`).
    #[staticmethod]
    fn per_point() -> Self {
        ShearStrengthLaw { inner: ShearStrength::PerPoint }
    }
}

#[pymethods]
impl FrictionKernel {
    /// The model. `track` = (D, ξ⊥, ξ∥, σ, s, z_0); `prefactor` = a name ("pi", "printed") or
    /// a number c_H; `spectrum_length` the name of ℓ in Eq. 11.
    #[new]
    #[pyo3(signature = (track, distribution, material, tau_s, b, prefactor, spectrum_length="xi_perp", thermal=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        track: (f64, f64, f64, f64, f64, f64),
        distribution: PyRef<'_, HeightDistributionKernel>,
        material: PyRef<'_, MasterCurveKernel>,
        tau_s: PyRef<'_, ShearStrengthLaw>,
        b: f64,
        prefactor: &Bound<'_, PyAny>,
        spectrum_length: &str,
        thermal: Option<PyRef<'_, FlashKernel>>,
    ) -> PyResult<Self> {
        let tp = TrackParams::new(track.0, track.1, track.2, track.3, track.4, track.5).map_err(to_py)?;
        let tau = tau_s.inner.clone();
        let pf = match prefactor.extract::<String>() {
            Ok(name) => HysteresisPrefactor::parse(&name),
            Err(_) => HysteresisPrefactor::custom(prefactor.extract::<f64>()?),
        }
        .map_err(to_py)?;
        let ell = SpectrumLength::parse(spectrum_length).map_err(to_py)?;
        let options = ModelOptions { b, prefactor: pf, spectrum_length: ell };
        let dist = distribution.inner.clone();
        let curve = material.curve().clone();
        let th = thermal.map(|t| t.inner);
        let inner = py
            .detach(|| {
                FrictionModel::new(tp, &dist, curve, tau, options).map(|m| match th {
                    Some(t) => m.with_thermal(t),
                    None => m,
                })
            })
            .map_err(to_py)?;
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
            ("contact_temperature", r.contact_temperature),
            ("temperature_rise", r.temperature_rise),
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

/// Eqs. 2–6 at broadcast points: `points` = (mu_c, pressure, tread_height, footprint_length,
/// omega, T), each of the common length or 1; a dict of mu_d, mu, strain_amplitude,
/// loss_compliance and extrapolated.
#[pyfunction]
fn tread_deformation<'py>(
    py: Python<'py>,
    material: PyRef<'py, MasterCurveKernel>,
    points: [PyReadonlyArray1<'py, f64>; 6],
) -> PyResult<Bound<'py, PyDict>> {
    let [mu_c, pressure, tread_height, footprint_length, omega, temperature] = &points;
    let (mc, p, h, l) = (
        slice1("mu_c", mu_c)?,
        slice1("pressure", pressure)?,
        slice1("tread_height", tread_height)?,
        slice1("footprint_length", footprint_length)?,
    );
    let (w, t) = (slice1("omega", omega)?, slice1("T", temperature)?);
    let curve = material.curve();
    let r = py
        .detach(|| rubbertrac_core::friction::tread::tread_deformation(curve, mc, p, h, l, w, t))
        .map_err(to_py)?;
    let d = PyDict::new(py);
    for (name, col) in [
        ("mu_d", r.mu_d),
        ("mu", r.mu),
        ("strain_amplitude", r.strain_amplitude),
        ("loss_compliance", r.loss_compliance),
    ] {
        d.set_item(name, col.into_pyarray(py))?;
    }
    d.set_item("extrapolated", r.extrapolated.into_pyarray(py))?;
    Ok(d)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<HeightDistributionKernel>()?;
    m.add_class::<ShearStrengthLaw>()?;
    m.add_class::<FrictionKernel>()?;
    m.add_class::<FlashKernel>()?;
    m.add_function(wrap_pyfunction!(flash_defaults, m)?)?;
    m.add_function(wrap_pyfunction!(gw, m)?)?;
    m.add_function(wrap_pyfunction!(readings, m)?)?;
    m.add_function(wrap_pyfunction!(named_readings, m)?)?;
    m.add_function(wrap_pyfunction!(tread_deformation, m)?)?;
    Ok(())
}
