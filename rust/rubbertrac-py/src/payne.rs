//! Binding of `rubbertrac_core::material::payne`: the Kraus model of the Payne effect and its
//! fit to a strain sweep (docs/model.md §3).

use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use rubbertrac_core::material::payne::{check_amplitudes, fit_kraus as core_fit_kraus, Kraus};

use crate::arrays::{choice, slice1};
use crate::errors::to_py;

/// A checked Kraus model (relative form).
#[pyclass(frozen, module = "rubbertrac_rs._core")]
pub struct KrausKernel {
    inner: Kraus,
}

/// The quantities of [`KrausKernel::evaluate`].
/// A quantity of the model at one amplitude.
type Quantity = fn(&Kraus, f64) -> f64;

const QUANTITIES: [(&str, Quantity); 4] = [
    ("storage_relative", Kraus::storage_relative),
    ("loss_relative", Kraus::loss_relative),
    ("storage_factor", Kraus::storage_factor),
    ("loss_factor", Kraus::loss_factor),
];

#[pymethods]
impl KrausKernel {
    /// γ_c (fraction), r = G′_∞/G′_0, q = G″_max/G″_∞, m, the reference amplitude.
    #[new]
    fn new(
        gamma_c: f64,
        storage_ratio: f64,
        loss_peak_ratio: f64,
        m: f64,
        reference_amplitude: f64,
    ) -> PyResult<Self> {
        Kraus::new(gamma_c, storage_ratio, loss_peak_ratio, m, reference_amplitude)
            .map(|inner| KrausKernel { inner })
            .map_err(to_py)
    }

    /// `quantity` — G′/G′_0 ("storage_relative"), G″/G″_∞ ("loss_relative"), G′(γ)/G′(γ_ref)
    /// ("storage_factor") or G″(γ)/G″(γ_ref) ("loss_factor") — at every amplitude (fractions,
    /// finite and ≥ 0).
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        quantity: &Bound<'py, PyAny>,
        amplitude: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let f = choice("quantity", quantity, &QUANTITIES)?;
        let a = slice1("amplitude", &amplitude)?;
        check_amplitudes("amplitude", a).map_err(to_py)?;
        let k = self.inner;
        Ok(a.iter().map(|&x| f(&k, x)).collect::<Vec<f64>>().into_pyarray(py))
    }
}

/// A Kraus fit by name: the model's parameters, the absolute moduli (unit of the data), the
/// rms relative residuals and the number of points.
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct KrausFitResult {
    /// γ_c (fraction).
    gamma_c: f64,
    /// r = G′_∞/G′_0.
    storage_ratio: f64,
    /// q = G″_max/G″_∞.
    loss_peak_ratio: f64,
    /// The exponent m.
    m: f64,
    /// The reference amplitude.
    reference_amplitude: f64,
    /// G′_0.
    storage_small: f64,
    /// G′_∞.
    storage_large: f64,
    /// G″_∞.
    loss_large: f64,
    /// G″_max.
    loss_max: f64,
    /// rms relative residual of G′.
    storage_rms: f64,
    /// rms relative residual of G″.
    loss_rms: f64,
    /// Points fitted.
    n: usize,
}

/// The Kraus model fitted to a strain sweep (amplitudes as fractions; moduli in any one unit).
#[pyfunction]
#[pyo3(signature = (amplitude, storage, loss, reference_amplitude=None))]
fn fit_kraus(
    py: Python<'_>,
    amplitude: PyReadonlyArray1<'_, f64>,
    storage: PyReadonlyArray1<'_, f64>,
    loss: PyReadonlyArray1<'_, f64>,
    reference_amplitude: Option<f64>,
) -> PyResult<KrausFitResult> {
    let (a, s, l) = (slice1("amplitude", &amplitude)?, slice1("storage", &storage)?, slice1("loss", &loss)?);
    let f = py.detach(|| core_fit_kraus(a, s, l, reference_amplitude)).map_err(to_py)?;
    let k = f.model;
    Ok(KrausFitResult {
        gamma_c: k.gamma_c,
        storage_ratio: k.storage_ratio,
        loss_peak_ratio: k.loss_peak_ratio,
        m: k.m,
        reference_amplitude: k.reference_amplitude,
        storage_small: f.storage_small,
        storage_large: f.storage_large,
        loss_large: f.loss_large,
        loss_max: f.loss_max,
        storage_rms: f.storage_rms,
        loss_rms: f.loss_rms,
        n: f.n,
    })
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<KrausKernel>()?;
    m.add_class::<KrausFitResult>()?;
    m.add_function(wrap_pyfunction!(fit_kraus, m)?)?;
    Ok(())
}
