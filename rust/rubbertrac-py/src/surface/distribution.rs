//! Binding of `rubbertrac_core::surface::{distribution, summits}`: height moments, histogram
//! density and summits (docs/model.md §1).

use numpy::{IntoPyArray, PyArray1, PyReadonlyArrayDyn};
use pyo3::prelude::*;
use rubbertrac_core::surface::{distribution, summits as core_summits};

use crate::arrays::profiles;
use crate::errors::to_py;

/// Moments of the finite heights (`rubbertrac_core::surface::distribution::Moments`).
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct HeightMoments {
    /// Number of finite heights.
    count: usize,
    /// Mean (the mean plane), in the unit of the heights.
    mean: f64,
    /// Population standard deviation (ddof = 0).
    sigma: f64,
    /// Skewness.
    skewness: f64,
    /// Pearson kurtosis (3 for a Gaussian).
    kurtosis: f64,
}

/// Histogram density of the finite heights (`distribution::Histogram`).
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct HeightHistogram {
    /// Bin edges (bins + 1), in the unit of the heights.
    edges: Py<PyArray1<f64>>,
    /// Heights per bin.
    counts: Py<PyArray1<u64>>,
    /// Probability density per bin.
    density: Py<PyArray1<f64>>,
    /// Finite heights outside an explicit range.
    outside: usize,
}

/// Summits of windows of a profile or scan (`summits::Summits`).
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct SummitsResult {
    /// Summit heights from the mean plane.
    heights: Py<PyArray1<f64>>,
    /// The mean plane.
    mean_plane: f64,
    /// rms of the finite heights about the mean plane.
    sigma: f64,
    /// Affine scale s = std(h)/σ.
    scale: f64,
    /// Affine shift z_0 = mean(h).
    shift: f64,
    /// Window length in samples.
    window_samples: usize,
    /// Complete windows examined.
    windows: usize,
    /// Windows without a summit (too few finite samples).
    skipped: usize,
}

/// Moments of the finite heights; Pearson kurtosis.
#[pyfunction]
fn height_moments(py: Python<'_>, z: PyReadonlyArrayDyn<'_, f64>) -> PyResult<HeightMoments> {
    let p = profiles("z", &z)?;
    let m = py.detach(|| distribution::moments(p)).map_err(to_py)?;
    Ok(HeightMoments {
        count: m.count,
        mean: m.mean,
        sigma: m.sigma,
        skewness: m.skewness,
        kurtosis: m.kurtosis,
    })
}

/// Histogram of the finite heights, `bins` equal bins over `range`.
#[pyfunction]
#[pyo3(signature = (z, bins, range=None))]
fn height_histogram(
    py: Python<'_>,
    z: PyReadonlyArrayDyn<'_, f64>,
    bins: usize,
    range: Option<(f64, f64)>,
) -> PyResult<HeightHistogram> {
    let p = profiles("z", &z)?;
    let h = py.detach(|| distribution::histogram(p, bins, range)).map_err(to_py)?;
    Ok(HeightHistogram {
        edges: h.edges.into_pyarray(py).unbind(),
        counts: h.counts.into_pyarray(py).unbind(),
        density: h.density.into_pyarray(py).unbind(),
        outside: h.outside,
    })
}

/// Maxima over windows of `window` (same unit as `dx`).
#[pyfunction]
fn summits(py: Python<'_>, z: PyReadonlyArrayDyn<'_, f64>, dx: f64, window: f64) -> PyResult<SummitsResult> {
    let p = profiles("z", &z)?;
    let s = py.detach(|| core_summits::summits(p, dx, window)).map_err(to_py)?;
    Ok(SummitsResult {
        heights: s.heights.into_pyarray(py).unbind(),
        mean_plane: s.mean_plane,
        sigma: s.sigma,
        scale: s.scale,
        shift: s.shift,
        window_samples: s.window,
        windows: s.windows,
        skipped: s.skipped,
    })
}

/// The summit window of a track in samples (`summits::track_window`): `given` when the caller
/// chose it, else it is the data's ξ∥.
#[pyfunction]
fn summit_window(dx: f64, window: f64, cols: usize, given: bool) -> PyResult<usize> {
    core_summits::track_window(dx, window, cols, given).map_err(to_py)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(summit_window, m)?)?;
    m.add_class::<HeightMoments>()?;
    m.add_class::<HeightHistogram>()?;
    m.add_class::<SummitsResult>()?;
    m.add_function(wrap_pyfunction!(height_moments, m)?)?;
    m.add_function(wrap_pyfunction!(height_histogram, m)?)?;
    m.add_function(wrap_pyfunction!(summits, m)?)?;
    Ok(())
}
