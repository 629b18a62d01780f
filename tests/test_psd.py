"""Power spectral density: against numpy.fft and scipy.signal.welch, Parseval, dropout policy."""

from __future__ import annotations

import numpy as np
import pytest
import rubbertrac_rs as rt
import scipy.signal
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from reference import periodogram_numpy

WINDOWS = ["boxcar", "hann", "hamming", "blackman"]


def _atol(z: np.ndarray, dx: float, ref: np.ndarray) -> float:
    # Both sides are sums of n products of O(z²) terms: rounding ≲ 1e-13 of the largest value.
    # The second term covers a constant (or straight) input whose spectrum is pure rounding of
    # the removed trend, of order ε² z² n dx.
    return 1e-12 * float(ref.max()) + 1e-24 * dx * z.size * float(np.mean(z**2)) + 1e-300


heights = arrays(np.float64, st.integers(4, 300), elements=st.floats(-1e-2, 1e-2, width=64))


@given(heights, st.sampled_from(WINDOWS), st.sampled_from(["mean", "linear"]))
def test_periodogram_matches_numpy_fft(z: np.ndarray, win: str, detrend: str) -> None:
    s = rt.power_spectrum(z, 2e-5, window=win, detrend=detrend)  # type: ignore[arg-type]
    f, ref = periodogram_numpy(z, 2e-5, win, detrend)
    np.testing.assert_allclose(s.f, f, rtol=1e-12)
    np.testing.assert_allclose(s.psd, ref, rtol=1e-9, atol=_atol(z, 2e-5, ref))


@given(heights)
def test_boxcar_periodogram_obeys_parseval(z: np.ndarray) -> None:
    s = rt.power_spectrum(z, 1e-4)
    # abs: a constant profile's variance is the rounding of its removed mean, ~ε² z²
    assert s.variance == pytest.approx(float(np.var(z)), rel=1e-10, abs=1e-28 * np.mean(z**2))


@given(
    arrays(np.float64, st.integers(16, 400), elements=st.floats(-1, 1, width=64)),
    st.sampled_from(WINDOWS),
    st.sampled_from(["constant", "linear", "none"]),
    st.data(),
)
def test_welch_matches_scipy(z: np.ndarray, win: str, detrend: str, data: st.DataObject) -> None:
    nperseg = data.draw(st.integers(4, z.size))
    noverlap = data.draw(st.integers(0, nperseg - 1))
    dx = 3e-5
    s = rt.power_spectrum(
        z,
        dx,
        method="welch",
        window=win,
        detrend=detrend,  # type: ignore[arg-type]
        nperseg=nperseg,
        noverlap=noverlap,
    )
    f, p = scipy.signal.welch(
        z,
        fs=1 / dx,
        window=win,
        nperseg=nperseg,
        noverlap=noverlap,
        detrend=False if detrend == "none" else detrend,
    )
    np.testing.assert_allclose(s.f, f, rtol=1e-12)
    np.testing.assert_allclose(s.psd, p, rtol=1e-9, atol=_atol(z, dx, p))
    assert s.n_segments == (z.size - nperseg) // (nperseg - noverlap) + 1


def test_scan_spectrum_is_mean_of_row_spectra() -> None:
    z = np.random.default_rng(0).normal(size=(7, 512))
    s = rt.power_spectrum(z, 1e-4, window="hann")
    rows = [rt.power_spectrum(r, 1e-4, window="hann").psd for r in z]
    np.testing.assert_allclose(s.psd, np.mean(rows, axis=0), rtol=1e-12)
    w = rt.power_spectrum(z, 1e-4, method="welch", nperseg=128)
    _, p = scipy.signal.welch(z, fs=1e4, nperseg=128, axis=-1)
    np.testing.assert_allclose(w.psd, p.mean(axis=0), rtol=1e-10)


@given(heights, st.floats(-10, 10).filter(lambda a: abs(a) > 1e-3), st.floats(-1, 1))
def test_psd_scales_with_square_of_gain_and_ignores_offset(
    z: np.ndarray, a: float, c: float
) -> None:
    s = rt.power_spectrum(z, 1e-4)
    g = rt.power_spectrum(a * z + c, 1e-4)
    atol = a * a * _atol(z, 1e-4, s.psd) + 1e-24 * 1e-4 * z.size * c * c
    np.testing.assert_allclose(g.psd[1:], a * a * s.psd[1:], rtol=1e-7, atol=atol)


def test_short_gaps_are_bridged_linearly_for_the_spectrum_only() -> None:
    rng = np.random.default_rng(1)
    z = np.cumsum(rng.normal(size=2048)) * 1e-6
    holes = rng.choice(np.arange(5, 2040), size=60, replace=False)
    zz = z.copy()
    zz[holes] = np.nan
    zz[100:104] = np.nan  # a gap of 4 samples
    before = zz.copy()
    s = rt.power_spectrum(zz, 1e-4, max_gap=4)
    np.testing.assert_array_equal(np.isnan(zz), np.isnan(before))  # input untouched
    ok = np.isfinite(zz)
    bridged = np.interp(np.arange(zz.size), np.flatnonzero(ok), zz[ok])
    _, ref = periodogram_numpy(bridged, 1e-4)
    np.testing.assert_allclose(s.psd, ref, rtol=1e-9, atol=1e-12 * ref.max())
    assert s.n_bridged == int((~ok).sum())


def test_periodogram_refuses_gap_longer_than_max_gap_and_welch_skips_it() -> None:
    z = np.random.default_rng(2).normal(size=4096)
    z[1000:1020] = np.nan  # 20 samples, above max_gap
    with pytest.raises(rt.InsufficientDataError, match="max_gap"):
        rt.power_spectrum(z, 1e-4, max_gap=8)
    w = rt.power_spectrum(z, 1e-4, method="welch", nperseg=256, noverlap=128, max_gap=8)
    starts = np.arange(0, 4096 - 256 + 1, 128)
    hit = [(s < 1020) and (s + 256 > 1000) for s in starts]
    assert w.n_skipped == sum(hit) and w.n_segments == len(starts) - sum(hit)
    # the same segments without the gap region give the same estimate
    keep = [s for s, h in zip(starts, hit, strict=True) if not h]
    _, ref = scipy.signal.welch(np.stack([z[s : s + 256] for s in keep]), fs=1e4, nperseg=256)
    np.testing.assert_allclose(w.psd, ref.mean(axis=0), rtol=1e-10)
    # a gap at the end of a profile cannot be bridged either
    e = np.random.default_rng(3).normal(size=256)
    e[-1] = np.nan
    with pytest.raises(rt.InsufficientDataError):
        rt.power_spectrum(e, 1e-4)


def test_too_many_bridged_samples_are_refused() -> None:
    z = np.random.default_rng(4).normal(size=1000)
    z[1::3] = np.nan  # a third of the samples
    with pytest.raises(rt.InsufficientDataError, match="max_bridged_fraction"):
        rt.power_spectrum(z, 1e-4)
    s = rt.power_spectrum(z, 1e-4, max_bridged_fraction=0.5)
    assert s.n_bridged == 333


@pytest.mark.parametrize(
    ("kwargs", "exc", "match"),
    [
        ({"dx": 0.0}, rt.InvalidParameterError, "dx"),
        ({"method": "fft"}, rt.InvalidParameterError, "method"),
        ({"window": "kaiser"}, rt.InvalidParameterError, "window"),
        ({"detrend": "quadratic"}, rt.InvalidParameterError, "detrend"),
        ({"method": "welch", "nperseg": 1}, rt.InvalidParameterError, "nperseg"),
        ({"method": "welch", "nperseg": 1000}, rt.InvalidParameterError, "nperseg"),
        ({"method": "welch", "nperseg": 16, "noverlap": 16}, rt.InvalidParameterError, "noverlap"),
        ({"nperseg": 16}, rt.InvalidParameterError, "welch"),
        ({"max_gap": -1}, rt.InvalidParameterError, "max_gap"),
        ({"max_bridged_fraction": 1.5}, rt.InvalidParameterError, "max_bridged_fraction"),
    ],
)
def test_bad_parameters_raise_named_value_error(kwargs, exc, match) -> None:  # type: ignore[no-untyped-def]
    kwargs = dict(kwargs)
    dx = kwargs.pop("dx", 1e-4)
    with pytest.raises(exc, match=match):
        rt.power_spectrum(np.zeros(100), dx, **kwargs)


@pytest.mark.parametrize(
    ("z", "exc"),
    [
        (np.array([]), rt.InvalidDataError),
        (np.full(8, np.nan), rt.InvalidDataError),
        (np.array([1.0, -np.inf, 2.0]), rt.InvalidDataError),
        (np.zeros((2, 2, 2)), rt.InvalidDataError),
        (np.array([1.0]), rt.InsufficientDataError),
    ],
)
def test_bad_data_raise_named_value_error(z: np.ndarray, exc: type[Exception]) -> None:
    with pytest.raises(exc, match="z"):
        rt.power_spectrum(z, 1e-4)
