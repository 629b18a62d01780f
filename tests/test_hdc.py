"""Height-difference correlation (Eq. 7) against brute force, NumPy FFT and invariants."""

from __future__ import annotations

import numpy as np
import pytest
import rubbertrac_rs as rt
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from reference import cz_bruteforce, cz_numpy_fft
from rubbertrac_rs.surface import _hdc


@st.composite
def profiles_with_dropouts(draw: st.DrawFn, max_rows: int = 3, max_n: int = 80) -> np.ndarray:
    rows = draw(st.integers(1, max_rows))
    n = draw(st.integers(2, max_n))
    heights = st.floats(-1e-2, 1e-2, allow_nan=False, width=64)
    z = draw(arrays(np.float64, (rows, n), elements=heights))
    drop = draw(
        arrays(
            np.bool_, (rows, n), elements=st.booleans() if draw(st.booleans()) else st.just(False)
        )
    )
    z[drop] = np.nan
    if not np.isfinite(z).any():
        z[0, 0] = 0.0
    return z[0] if rows == 1 and draw(st.booleans()) else z


def _tolerance(z: np.ndarray) -> float:
    # FFT correlations carry a rounding error of order ε·log2(L) times the energy Σ z⁰² of the
    # profile; divided by the pair count this is ≲ 1e-13 of the mean square. 1e-9 of the mean
    # square leaves a wide margin yet catches any wrong term. The second term covers a constant
    # profile, where the only error is the rounding of the subtracted mean (ε² z²).
    zf = z[np.isfinite(z)]
    return 1e-9 * float(np.mean((zf - zf.mean()) ** 2)) + 1e-20 * float(np.mean(zf**2)) + 1e-300


@given(profiles_with_dropouts())
def test_hdc_matches_bruteforce_with_dropouts(z: np.ndarray) -> None:
    n = z.shape[-1]
    try:
        h = rt.height_difference_correlation(z, 1e-4)
    except rt.InsufficientDataError:
        # legitimately no finite pair at any lag: the reference must agree
        assert all(cz_bruteforce(z, k)[1] == 0 for k in range(1, n))
        return
    assert np.array_equal(h.lag, np.arange(1, n) * 1e-4)
    tol = _tolerance(z)
    for j, k in enumerate(range(1, n)):
        s, c = cz_bruteforce(z, k)
        assert h.count[j] == c
        if c:
            assert h.cz[j] == pytest.approx(s / c, rel=1e-9, abs=tol)
        else:
            assert np.isnan(h.cz[j])


@given(profiles_with_dropouts(max_n=60), st.data())
def test_hdc_at_requested_lags_matches_all_lags(z: np.ndarray, data: st.DataObject) -> None:
    n = z.shape[-1]
    ks = sorted(data.draw(st.sets(st.integers(1, n - 1), min_size=1, max_size=n - 1)))
    try:
        full = rt.height_difference_correlation(z, 1.0)
    except rt.InsufficientDataError:
        return
    try:
        part = rt.height_difference_correlation(z, 1.0, lags=np.array(ks, float))
    except rt.InsufficientDataError:
        assert all(full.count[k - 1] == 0 for k in ks)
        return
    assert part.lag.tolist() == [float(k) for k in ks]
    assert np.array_equal(part.count, full.count[np.array(ks) - 1])
    np.testing.assert_allclose(part.cz, full.cz[np.array(ks) - 1], rtol=1e-9, atol=_tolerance(z))


def test_hdc_fft_path_matches_direct_path_on_long_profile() -> None:
    # 40 lags of a 20 000-point profile go through the direct sum; all lags through the FFT.
    rng = np.random.default_rng(1)
    z = np.cumsum(rng.normal(size=20_000)) * 1e-6
    z[rng.random(z.size) < 0.05] = np.nan
    ks = np.unique(np.geomspace(1, 19_999, 40).astype(int))
    direct = rt.height_difference_correlation(z, 1.0, lags=ks.astype(float))
    full = rt.height_difference_correlation(z, 1.0)
    np.testing.assert_array_equal(direct.count, full.count[ks - 1])
    np.testing.assert_allclose(direct.cz, full.cz[ks - 1], rtol=1e-9)


def test_hdc_matches_numpy_fft_reference_on_scan() -> None:
    rng = np.random.default_rng(2)
    z = rng.normal(size=(5, 3000)).cumsum(axis=1) * 1e-5
    z[rng.random(z.shape) < 0.08] = np.nan
    cz, count = cz_numpy_fft(z)
    h = rt.height_difference_correlation(z, 2e-5)
    np.testing.assert_array_equal(h.count, count)
    ok = count > 0
    np.testing.assert_allclose(h.cz[ok], cz[ok], rtol=1e-8)


@given(profiles_with_dropouts(), st.floats(-5, 5).filter(lambda a: abs(a) > 1e-3), st.floats(-1, 1))
def test_hdc_scales_with_square_of_gain_and_ignores_offset(
    z: np.ndarray, a: float, c: float
) -> None:
    try:
        h = rt.height_difference_correlation(z, 1.0)
    except rt.InsufficientDataError:
        return
    g = rt.height_difference_correlation(a * z + c, 1.0)
    assert np.array_equal(g.count, h.count)
    ok = h.count > 0
    tol = a * a * (_tolerance(z) + 1e-12 * c * c)
    np.testing.assert_allclose(g.cz[ok], a * a * h.cz[ok], rtol=1e-8, atol=tol)


@given(profiles_with_dropouts())
def test_hdc_is_invariant_under_reversal(z: np.ndarray) -> None:
    try:
        h = rt.height_difference_correlation(z, 1.0)
    except rt.InsufficientDataError:
        return
    r = rt.height_difference_correlation(z[..., ::-1], 1.0)
    assert np.array_equal(r.count, h.count)
    ok = h.count > 0
    np.testing.assert_allclose(r.cz[ok], h.cz[ok], rtol=1e-9, atol=_tolerance(z))


@given(profiles_with_dropouts(max_rows=4))
def test_hdc_pooling_of_rows_equals_summed_pairs(z: np.ndarray) -> None:
    z2 = np.atleast_2d(z)
    try:
        pooled = rt.height_difference_correlation(z2, 1.0)
    except rt.InsufficientDataError:
        return
    sums = np.zeros(z2.shape[1] - 1)
    counts = np.zeros(z2.shape[1] - 1)
    for row in z2:
        if np.isfinite(row).sum() == 0:
            continue
        try:
            h = rt.height_difference_correlation(row, 1.0)
        except rt.InsufficientDataError:
            continue
        sums += np.where(h.count > 0, h.cz * h.count, 0.0)
        counts += h.count
    assert np.array_equal(pooled.count, counts)
    ok = counts > 0
    np.testing.assert_allclose(pooled.cz[ok], sums[ok] / counts[ok], rtol=1e-9, atol=_tolerance(z))


def test_log_lags_are_unique_increasing_and_span_the_range() -> None:
    z = np.random.default_rng(3).normal(size=5000)
    h = rt.height_difference_correlation(z, 1e-5, lags="log", n_lags=50, max_lag=1e-2)
    k = np.rint(h.lag / 1e-5).astype(int)
    assert k[0] == 1 and k[-1] == 1000
    assert np.all(np.diff(k) > 0)
    assert 30 <= k.size <= 50
    ratios = k[1:] / k[:-1]
    assert ratios[-10:].max() < 1.25  # log-uniform where rounding does not bite


def test_max_lag_truncates() -> None:
    z = np.random.default_rng(4).normal(size=100)
    h = rt.height_difference_correlation(z, 0.5, max_lag=10.0)
    assert h.lag[-1] == 10.0 and h.lag.size == 20


def test_contiguous_float64_input_is_passed_without_copy(monkeypatch: pytest.MonkeyPatch) -> None:
    seen: list[np.ndarray] = []
    real = _hdc._core.hdc_all

    def spy(arr: np.ndarray, k: int):  # type: ignore[no-untyped-def]
        seen.append(arr)
        return real(arr, k)

    monkeypatch.setattr(_hdc._core, "hdc_all", spy)
    z = np.random.default_rng(5).normal(size=64)
    rt.height_difference_correlation(z, 1.0)
    assert seen[-1] is z
    rt.height_difference_correlation(z.astype(np.float32), 1.0)
    assert seen[-1].dtype == np.float64 and seen[-1].flags.c_contiguous
    rt.height_difference_correlation(np.stack([z, z])[:, ::2], 1.0)  # strided → converted once
    assert seen[-1].flags.c_contiguous


@pytest.mark.parametrize(
    ("z", "kwargs", "exc", "match"),
    [
        (np.array([]), {}, rt.InvalidDataError, "empty"),
        (np.full(10, np.nan), {}, rt.InvalidDataError, "NaN"),
        (np.array([0.0, np.inf, 1.0]), {}, rt.InvalidDataError, "inf"),
        (np.zeros((2, 2, 2)), {}, rt.InvalidDataError, "1-D or 2-D"),
        (np.array(["a", "b"]), {}, rt.InvalidDataError, "dtype"),
        (np.array([1.0]), {}, rt.InsufficientDataError, "at least 2"),
        (np.arange(10.0), {"dx": 0.0}, rt.InvalidParameterError, "dx"),
        (np.arange(10.0), {"dx": -1.0}, rt.InvalidParameterError, "dx"),
        (np.arange(10.0), {"dx": np.nan}, rt.InvalidParameterError, "dx"),
        (np.arange(10.0), {"max_lag": 20.0}, rt.InvalidParameterError, "max_lag"),
        (np.arange(10.0), {"max_lag": 0.1}, rt.InvalidParameterError, "max_lag"),
        (np.arange(10.0), {"lags": [0.0]}, rt.InvalidParameterError, "lags"),
        (np.arange(10.0), {"lags": [12.0]}, rt.InvalidParameterError, "lags"),
        (np.arange(10.0), {"lags": "linear"}, rt.InvalidParameterError, "lags"),
        (np.arange(10.0), {"lags": [np.nan]}, rt.InvalidParameterError, "lags"),
        (
            np.array([1.0, np.nan, 2.0, np.nan, 3.0]),
            {"lags": [1.0]},
            rt.InsufficientDataError,
            "pair",
        ),
    ],
)
def test_bad_input_raises_named_value_error(z, kwargs, exc, match) -> None:  # type: ignore[no-untyped-def]
    kwargs = dict(kwargs)
    dx = kwargs.pop("dx", 1.0)
    with pytest.raises(exc, match=match) as info:
        rt.height_difference_correlation(z, dx, **kwargs)
    assert isinstance(info.value, ValueError)
