"""Track: a road for the friction model, from descriptors or measured from a scan."""

from __future__ import annotations

import math
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest
import rubbertrac_rs as rt
import scipy.stats
from hypothesis import given
from hypothesis import strategies as st
from rubbertrac_rs import InsufficientDataError, InvalidDataError, InvalidParameterError

CAPTIF = sorted(
    (Path(__file__).resolve().parents[1] / "python/rubbertrac_rs/data/captif").glob("*.dat")
)


@pytest.fixture
def fit_module() -> Any:
    """rubbertrac_rs.surface._fit, or a skip while fit_self_affine is being written."""
    fit = pytest.importorskip("rubbertrac_rs.surface._fit")
    if not hasattr(fit, "fit_self_affine") or not hasattr(fit, "SelfAffine"):
        pytest.skip("rubbertrac_rs.surface._fit.fit_self_affine is not available yet")
    return fit


def rough_profile(n: int = 2**15, dx: float = 1e-5, seed: int = 0, rows: int = 1) -> Any:
    """A Gaussian profile with a self-affine spectrum (H = 0.7) rolling off at 100 dx, in m."""
    rng = np.random.default_rng(seed)
    f = np.fft.rfftfreq(n, dx)
    f_min = 1.0 / (100 * dx)
    amp = np.where(f > 0, np.maximum(f, f_min) ** (-(1 + 2 * 0.7) / 2), 0.0)
    spec = amp * (rng.standard_normal((rows, f.size)) + 1j * rng.standard_normal((rows, f.size)))
    z = np.fft.irfft(spec, n, axis=1)
    z *= 1e-3 / z.std()
    return z[0] if rows == 1 else z


# ---------------------------------------------------------------- from descriptors


@given(
    st.floats(2.01, 2.99),
    st.floats(1e-5, 1e-2),
    st.floats(1e-4, 1e-1),
    st.floats(0.1, 2.0),
    st.floats(-5e-3, 5e-3),
)
def test_descriptor_track_has_gaussian_defaults(
    D: float, xi_perp: float, xi_par: float, s: float, z0: float
) -> None:
    t = rt.Track(D, xi_perp, xi_par)
    assert (t.D, t.xi_perp, t.xi_par) == (D, xi_perp, xi_par)
    assert t.sigma == pytest.approx(xi_perp / math.sqrt(2), rel=1e-15)  # ξ⊥² = 2σ²
    assert t.sigma == t.sigma_descriptors
    assert t.heights is None and t.is_gaussian
    assert (t.skewness, t.kurtosis) == (0.0, 3.0)
    assert (t.summit_scale, t.summit_shift) == (1.0, 0.0)  # φ_s = φ by default
    assert t.summit_sigma_s == pytest.approx(1 / math.sqrt(2), rel=1e-15)
    assert t.dx is None and t.height_statistics is None and t.despiked is None
    u = rt.Track(D, xi_perp, xi_par, summit_scale=s, summit_shift=z0)
    # σ_s = s σ/ξ⊥ (docs/model.md §3 [reading]).
    assert u.summit_sigma_s == pytest.approx(s * (xi_perp / math.sqrt(2)) / xi_perp, rel=1e-14)
    assert u.summit_shift == z0


def test_descriptor_track_exposes_self_affine(fit_module: Any) -> None:
    t = rt.Track(2.35, 1.18e-3, 4.2e-3)
    d = t.descriptors
    assert isinstance(d, fit_module.SelfAffine)
    assert (d.D, d.xi_perp, d.xi_par) == (2.35, 1.18e-3, 4.2e-3)
    assert d.sigma == pytest.approx(t.sigma, rel=1e-15)


@given(st.integers(0, 2**32 - 1), st.sampled_from([1e-6, 1e-3, 10.0]))
def test_track_heights_are_normalised_samples(seed: int, scale: float) -> None:
    rng = np.random.default_rng(seed)
    raw = scale * -rng.gamma(2.0, size=500) + 3.0
    raw[rng.random(500) < 0.1] = np.nan
    t = rt.Track(2.3, 1e-3, 5e-3, heights=raw)
    v = raw[np.isfinite(raw)]
    assert t.heights is not None
    # Only the shape of φ is kept: zero mean, unit variance, the skewness of the input. The
    # offset 3 on a spread of `scale` costs digits: rounding ~1e-16 × offset/spread (× a few).
    tol = 1e-14 * float(np.max(np.abs(v)) / v.std()) + 1e-12
    np.testing.assert_allclose(t.heights, (v - v.mean()) / v.std(), rtol=tol, atol=tol)
    assert t.skewness == pytest.approx(scipy.stats.skew(v), rel=tol)
    assert t.kurtosis == pytest.approx(scipy.stats.kurtosis(v, fisher=False), rel=tol)
    assert t.sigma == pytest.approx(1e-3 / math.sqrt(2))  # the scale is the descriptors'
    assert not t.heights.flags.writeable


@pytest.mark.parametrize(
    ("args", "kwargs", "name"),
    [
        ((2.0, 1e-3, 5e-3), {}, "D"),
        ((3.0, 1e-3, 5e-3), {}, "D"),
        ((math.nan, 1e-3, 5e-3), {}, "D"),
        ((2.5, 0.0, 5e-3), {}, "xi_perp"),
        ((2.5, -1e-3, 5e-3), {}, "xi_perp"),
        ((2.5, 1e-3, math.inf), {}, "xi_par"),
        ((2.5, 1e-3, 5e-3), {"summit_scale": 0.0}, "summit_scale"),
        ((2.5, 1e-3, 5e-3), {"summit_scale": -1.0}, "summit_scale"),
        ((2.5, 1e-3, 5e-3), {"summit_shift": math.inf}, "summit_shift"),
        ((2.5, 1e-3, 5e-3), {"summit_shift": "0"}, "summit_shift"),
        (("2.5", 1e-3, 5e-3), {}, "D"),
    ],
)
def test_track_rejects_bad_descriptors(
    args: tuple[Any, ...], kwargs: dict[str, Any], name: str
) -> None:
    with pytest.raises(InvalidParameterError, match=name):
        rt.Track(*args, **kwargs)


@pytest.mark.parametrize(
    ("heights", "error"),
    [
        (np.array([]), InvalidDataError),
        (np.full(10, np.nan), InvalidDataError),
        (np.array([1.0, np.inf, 2.0]), InvalidDataError),
        (np.full(10, 2.0), InsufficientDataError),
        (np.array([1.0]), InsufficientDataError),
    ],
)
def test_track_rejects_bad_heights(heights: Any, error: type) -> None:
    with pytest.raises(error):
        rt.Track(2.5, 1e-3, 5e-3, heights=heights)


def test_track_is_immutable() -> None:
    t = rt.Track(2.5, 1e-3, 5e-3)
    with pytest.raises(AttributeError):
        t.D = 2.6  # type: ignore[misc]
    assert "D=2.5" in repr(t)


# ---------------------------------------------------------------- from a scan


def test_from_scan_composes_the_documented_pipeline(fit_module: Any) -> None:
    dx = 1e-5
    z = rough_profile(dx=dx, rows=2)
    z[:, 1000] += 0.05  # one spike per row
    z[0, 5000:5100] = np.nan  # a dropout
    t = rt.Track.from_scan(z, dx)
    # The reference: the same steps by hand.
    d = rt.despike(rt.detrend(z))
    clean = rt.detrend(d.z)
    hdc = rt.height_difference_correlation(clean, dx, lags="log", n_lags=128)
    fit = fit_module.fit_self_affine(hdc, model="eq9")  # the friction chain's set ...
    paper = fit_module.fit_self_affine(hdc)  # ... and the Eq. 8 fit beside it
    stats = rt.height_distribution(clean)
    peaks = rt.summits(clean, dx, paper.xi_par)  # summits over the Eq. 8 ξ∥
    assert d.removed == 2 and t.despiked is not None and t.despiked.removed == 2
    assert (t.D, t.xi_perp, t.xi_par) == (fit.D, fit.xi_perp, fit.xi_par)
    assert t.descriptors == fit and t.descriptor_model == "eq9"
    assert t.paper_descriptors == paper and paper.model == "eq8"
    assert t.sigma == stats.sigma  # the measured rms height ...
    # ... and that of the Eq. 9 descriptors, σ² = ∫S df = ξ⊥²(3.5 − D)
    assert t.sigma_descriptors == pytest.approx(fit.xi_perp * math.sqrt(3.5 - fit.D))
    assert (t.skewness, t.kurtosis) == (stats.skewness, stats.kurtosis)
    assert t.heights is not None
    np.testing.assert_array_equal(t.heights, stats.samples)
    assert (t.summit_scale, t.summit_shift) == (peaks.scale, peaks.shift)
    assert t.summit_sigma_s == pytest.approx(peaks.scale * stats.sigma / fit.xi_perp)
    assert t.dx == dx and t.summit_statistics is not None
    assert t.summit_statistics.window == peaks.window


def test_from_scan_accepts_scan_objects_and_options(fit_module: Any) -> None:
    dx = 1e-5
    z = rough_profile(dx=dx, seed=3)
    scan = SimpleNamespace(z=z, dx=dx, metadata={})
    a = rt.Track.from_scan(scan)
    b = rt.Track.from_scan(z, dx)
    assert (a.D, a.xi_perp, a.summit_scale) == (b.D, b.xi_perp, b.summit_scale)
    raw = rt.Track.from_scan(z, dx, despike=False, detrend=None)
    assert raw.despiked is None
    assert raw.height_statistics is not None
    assert raw.height_statistics.mean == pytest.approx(np.mean(z), abs=1e-18)
    custom = rt.Track.from_scan(z, dx, despike={"window": 101}, summit_window=50 * dx)
    assert custom.despiked is not None and custom.despiked.window == 101
    assert custom.summit_statistics is not None
    assert custom.summit_statistics.window_samples == 50
    if hasattr(rt, "Scan"):
        c = rt.Track.from_scan(rt.Scan(z, dx=dx))
        assert c.D == b.D


def test_from_scan_rejects_bad_input(fit_module: Any) -> None:
    z = rough_profile(n=4096)
    with pytest.raises(InvalidParameterError, match="dx is required"):
        rt.Track.from_scan(z)
    with pytest.raises(InvalidParameterError, match="dx"):
        rt.Track.from_scan(z, 0.0)
    with pytest.raises(InvalidParameterError, match="dx must not be given"):
        rt.Track.from_scan(SimpleNamespace(z=z, dx=1e-5), 1e-5)
    with pytest.raises(InvalidDataError, match="scan"):
        rt.Track.from_scan(42)
    with pytest.raises(InvalidParameterError, match="despike"):
        rt.Track.from_scan(z, 1e-5, despike={"width": 3})
    with pytest.raises(InvalidParameterError, match="despike"):
        rt.Track.from_scan(z, 1e-5, despike="yes")  # type: ignore[arg-type]
    with pytest.raises(InsufficientDataError):
        rt.Track.from_scan(np.full(4096, 1e-3), 1e-5)  # constant: no roughness
    with pytest.raises(InvalidDataError):
        rt.Track.from_scan(np.full(100, np.nan), 1e-5)
    with pytest.raises(InvalidDataError):
        rt.Track.from_scan(np.array([0.0, np.inf, 1.0]), 1e-5)
    with pytest.raises(InvalidDataError):
        rt.Track.from_scan(np.zeros((2, 2, 2)), 1e-5)
    with pytest.raises(InsufficientDataError, match="summit window"):
        rt.Track.from_scan(z, 1e-5, summit_window=1.0)  # longer than the profile
    with pytest.raises(ValueError):  # a file that is not a scan
        rt.Track.from_scan(Path(__file__))


@pytest.mark.parametrize("path", CAPTIF, ids=[p.stem for p in CAPTIF])
def test_track_of_captif_profile(path: Path, fit_module: Any) -> None:
    if not hasattr(rt, "load_scan"):
        pytest.skip("rubbertrac_rs.load_scan is not available yet")
    t = rt.Track.from_scan(path)
    # Measured (defaults, Eq. 9 set): D = 2.20 / 2.29, ξ⊥ = 1.9 / 2.1 mm, ξ∥ = 24.5 / 24.4 mm
    # (Eq. 8 beside: 2.30 / 2.37, 3.0 / 3.3 mm, 6.0 / 6.1 mm), σ = 2.53 / 2.37 mm,
    # skewness −0.22 / −0.51, s = 0.92 / 0.76, z_0 = 1.26 / 1.33 mm.
    assert 2.0 < t.D < 3.0 and t.descriptor_model == "eq9"
    p = t.paper_descriptors
    assert p is not None and p.model == "eq8"
    # Eq. 8's sharp corner fitted to a smooth bend: D larger, ξ∥ shorter (docs/model.md §1)
    assert p.D > t.D and 2.0 < t.xi_par / p.xi_par < 8.0
    assert 2.0e-3 < t.sigma < 3.0e-3
    assert -1.0 < t.skewness < 0.0  # a chip seal: flat tops, deep gaps
    assert 0.5 < t.summit_scale < 1.0  # summits vary less than heights ...
    assert 0.3 < t.summit_shift / t.sigma < 0.8  # ... and stand above the mean plane
    assert t.despiked is not None and t.despiked.fraction < 0.01
    assert t.heights is not None and abs(float(np.mean(t.heights))) < 1e-12


def test_track_from_scan_passes_the_fit_model_through() -> None:
    z = rt.synthesize_profile(2.3, 1e-3, 4e-3, 2**15, 4e-5, rows=2, seed=3, model="eq9")
    t8 = rt.Track.from_scan(z, 4e-5, despike=False, model="eq8")
    t9 = rt.Track.from_scan(z, 4e-5, despike=False)  # the default: Eq. 9
    hdc = rt.height_difference_correlation(
        rt.detrend(z, kind="linear"), 4e-5, lags="log", n_lags=128
    )
    want = rt.fit_self_affine(hdc, model="eq9")
    assert t9.descriptors.model == "eq9" and t8.descriptors.model == "eq8"
    assert t8.paper_descriptors == t8.descriptors and t9.paper_descriptors == t8.descriptors
    assert (t9.D, t9.xi_perp, t9.xi_par) == pytest.approx((want.D, want.xi_perp, want.xi_par))


def test_sigma_of_eq9_descriptors_follows_the_eq9_plateau() -> None:
    # The C_z implied by Eq. 9 levels at ξ⊥²(1 + 2(3 − D)), so σ = ξ⊥ √(½ + 3 − D), not ξ⊥/√2.
    d, xp, xl = 2.35, 1.18e-3, 4.2e-3
    assert rt.Track(d, xp, xl).sigma == pytest.approx(xp / math.sqrt(2))
    assert rt.Track(d, xp, xl, model="eq9").sigma == pytest.approx(xp * math.sqrt(3.5 - d))
    # measured on eq9 tracks: the descriptor σ agrees with the rms height (sampling and the
    # finite track length leave a few per cent)
    z = rt.synthesize_profile(2.3, 1e-3, 4e-3, 2**15, 4e-5, rows=2, seed=3, model="eq9")
    t = rt.Track.from_scan(z, 4e-5, despike=False, model="eq9")
    assert t.sigma_descriptors == pytest.approx(t.sigma, rel=0.05)
