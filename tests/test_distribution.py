"""Height distribution (moments, histogram density) and summits, against plain NumPy/SciPy."""

from __future__ import annotations

import math

import numpy as np
import pytest
import rubbertrac_rs as rt
import scipy.integrate
import scipy.stats
from hypothesis import assume, given
from hypothesis import strategies as st
from numpy.typing import NDArray
from rubbertrac_rs import InsufficientDataError, InvalidDataError, InvalidParameterError


@st.composite
def profiles(draw: st.DrawFn, *, min_cols: int = 4, max_cols: int = 400) -> NDArray[np.float64]:
    """A 1-D profile or 2-D scan in metres: random heights with an offset, some dropouts."""
    rows = draw(st.integers(1, 3))
    cols = draw(st.integers(min_cols, max_cols))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    kind = draw(st.sampled_from(["normal", "exponential", "uniform", "walk"]))
    scale = draw(st.sampled_from([1e-6, 1e-3, 1.0]))
    offset = draw(st.sampled_from([0.0, 1e-2, -3.0, 1e3 * scale]))
    shape = (rows, cols)
    if kind == "normal":
        z = rng.standard_normal(shape)
    elif kind == "exponential":
        z = -rng.exponential(size=shape)  # negatively skewed, like a worn track
    elif kind == "uniform":
        z = rng.uniform(-1, 1, shape)
    else:
        z = np.cumsum(rng.standard_normal(shape), axis=1)
    z = offset + scale * z
    dropout = draw(st.sampled_from([0.0, 0.05, 0.3]))
    z[rng.random(shape) < dropout] = np.nan
    return z[0] if rows == 1 and draw(st.booleans()) else z


def finite_values(z: NDArray[np.float64]) -> NDArray[np.float64]:
    return z[np.isfinite(z)]


def well_spread(v: NDArray[np.float64]) -> bool:
    """Enough finite values with a spread far above rounding of their offset."""
    return v.size >= 4 and float(np.std(v)) > 1e-9 * float(np.max(np.abs(v)))


def conditioning(v: NDArray[np.float64]) -> float:
    """max |z| / σ: the heights carry ~1e-16 × this of relative rounding error after centring,
    which bounds the agreement of any two implementations of statistics normalised by σ."""
    return float(np.max(np.abs(v)) / np.std(v))


# ---------------------------------------------------------------- moments


@given(profiles())
def test_moments_match_scipy_with_dropouts(z: NDArray[np.float64]) -> None:
    v = finite_values(z)
    assume(well_spread(v))
    h = rt.height_distribution(z)
    assert h.count == v.size
    # Both are two-pass on the same values; they differ by summation order only, ~n·eps
    # relative to the offset-to-spread ratio (bounded by 1e9 above): 1e-6 covers it.
    ratio = float(np.max(np.abs(v)) / np.std(v))
    tol = 1e-12 * ratio * v.size + 1e-12
    assert h.mean == pytest.approx(np.mean(v), rel=1e-12, abs=1e-15 * ratio)
    assert h.sigma == pytest.approx(np.std(v), rel=tol)
    assert h.skewness == pytest.approx(scipy.stats.skew(v), rel=tol * 10, abs=tol * 10)
    assert h.kurtosis == pytest.approx(scipy.stats.kurtosis(v, fisher=False), rel=tol * 10)
    assert h.excess_kurtosis == pytest.approx(scipy.stats.kurtosis(v), abs=tol * 30)


@given(profiles(), st.sampled_from([-3.0, -0.5, 0.25, 7.0]), st.sampled_from([0.0, 1e-3, -2.0]))
def test_moments_transform_affinely(z: NDArray[np.float64], a: float, c: float) -> None:
    v = finite_values(z)
    assume(well_spread(v) and well_spread(a * v + c))
    h0 = rt.height_distribution(z)
    h1 = rt.height_distribution(a * z + c)
    # σ scales with |a|, skewness flips sign with a < 0, kurtosis is invariant; the rounding
    # of a·z + c perturbs each height by ~1e-16 of its magnitude, i.e. by 1e-16 × the
    # conditioning of the normalised heights (a few of them in the third and fourth powers).
    tol = 1e-13 * max(conditioning(v), conditioning(a * v + c)) + 1e-12
    assert h1.sigma == pytest.approx(abs(a) * h0.sigma, rel=tol)
    sign = math.copysign(1, a)
    assert h1.skewness == pytest.approx(sign * h0.skewness, rel=10 * tol, abs=10 * tol)
    assert h1.kurtosis == pytest.approx(h0.kurtosis, rel=10 * tol)


def test_gaussian_moments_are_0_and_3() -> None:
    rng = np.random.default_rng(3)
    z = 1e-3 * rng.standard_normal(2_000_000) + 5.0
    h = rt.height_distribution(z)
    # Standard errors of skewness and kurtosis of N Gaussian samples: √(6/N), √(24/N) → 5σ.
    n = z.size
    assert abs(h.skewness) < 5 * math.sqrt(6 / n)
    assert abs(h.kurtosis - 3.0) < 5 * math.sqrt(24 / n)
    assert h.sigma == pytest.approx(1e-3, rel=5 / math.sqrt(2 * n))


def test_skewness_of_a_blunt_track_is_negative() -> None:
    # A worn track: flat tops, deep valleys → long tail below the mean plane.
    rng = np.random.default_rng(4)
    z = -rng.exponential(1e-3, 100_000)
    h = rt.height_distribution(z)
    assert h.skewness == pytest.approx(-2.0, abs=0.1)  # exponential: skewness 2, kurtosis 9
    assert h.kurtosis == pytest.approx(9.0, abs=1.0)


# ---------------------------------------------------------------- histogram


@given(profiles(), st.integers(1, 60))
def test_histogram_matches_numpy_density(z: NDArray[np.float64], bins: int) -> None:
    v = finite_values(z)
    assume(well_spread(v))
    h = rt.height_distribution(z, bins=bins)
    counts, edges = np.histogram(v, bins=bins)
    density, _ = np.histogram(v, bins=bins, density=True)
    # Same edge formula and bin rule as numpy.histogram: counts agree exactly.
    np.testing.assert_array_equal(h.counts, counts)
    # edges are returned from the mean plane (raw edges − mean): a few ulps of |mean| + |edge|.
    ulps = 4e-16 * (abs(h.mean) + float(np.max(np.abs(edges))))
    np.testing.assert_allclose(h.edges + h.mean, edges, rtol=0, atol=ulps)
    np.testing.assert_allclose(h.density, density, rtol=1e-12)
    assert np.sum(h.density * np.diff(h.edges)) == pytest.approx(1.0, rel=1e-12)
    assert h.outside == 0
    np.testing.assert_allclose(h.centers, 0.5 * (edges[1:] + edges[:-1]) - h.mean, atol=2 * ulps)


@given(profiles(), st.integers(1, 30), st.floats(-2, 0.5), st.floats(0.1, 3))
def test_histogram_range_is_from_the_mean_plane(
    z: NDArray[np.float64], bins: int, lo_sd: float, width_sd: float
) -> None:
    v = finite_values(z)
    assume(well_spread(v))
    mean, sd = float(np.mean(v)), float(np.std(v))
    lo, hi = lo_sd * sd, (lo_sd + width_sd) * sd
    inside = np.count_nonzero((v >= lo + mean) & (v <= hi + mean))
    assume(inside > 0)
    h = rt.height_distribution(z, bins=bins, range=(lo, hi))
    counts, _ = np.histogram(v, bins=bins, range=(lo + h.mean, hi + h.mean))
    # The reference range uses the kernel's mean; values within an ulp of an edge could
    # still fall on the other side, so allow one count per edge.
    assert np.abs(h.counts - counts).sum() <= 2
    assert h.outside + h.counts.sum() == v.size
    assert np.sum(h.density * np.diff(h.edges)) == pytest.approx(1.0, rel=1e-12)


@given(profiles())
def test_samples_are_the_normalised_finite_heights(z: NDArray[np.float64]) -> None:
    v = finite_values(z)
    assume(well_spread(v))
    h = rt.height_distribution(z)
    tol = 1e-13 * conditioning(v) + 1e-12  # see conditioning()
    want = (v - np.mean(v)) / np.std(v)
    np.testing.assert_allclose(h.samples, want, rtol=tol, atol=tol)
    assert np.mean(h.samples) == pytest.approx(0.0, abs=tol)
    assert np.var(h.samples) == pytest.approx(1.0, rel=tol)
    assert not h.samples.flags.writeable


# ---------------------------------------------------------------- summits


def summits_reference(z: NDArray[np.float64], w: int) -> tuple[NDArray[np.float64], int, int]:
    """Maxima over consecutive windows of w samples per row; ≥ 50 % finite; partial end dropped."""
    z2 = np.atleast_2d(z)
    mean = np.nanmean(z2)
    heights, skipped, windows = [], 0, 0
    for row in z2:
        for j in range(row.size // w):
            win = row[j * w : (j + 1) * w]
            windows += 1
            if np.count_nonzero(np.isfinite(win)) >= 0.5 * w:
                heights.append(np.nanmax(win) - mean)
            else:
                skipped += 1
    return np.array(heights), windows, skipped


@given(profiles(min_cols=8), st.integers(2, 40), st.sampled_from([1e-5, 3.75e-5, 0.01]))
def test_summits_match_nanmax_over_windows(z: NDArray[np.float64], w: int, dx: float) -> None:
    v = finite_values(z)
    assume(well_spread(v) and w <= z.shape[-1])
    ref, windows, skipped = summits_reference(z, w)
    assume(ref.size >= 2 and np.std(ref) > 1e-9 * np.max(np.abs(ref)))
    s = rt.summits(z, dx, w * dx)
    assert (s.window_samples, s.windows, s.skipped, s.count) == (w, windows, skipped, ref.size)
    # Heights are the same maxima minus the same mean: agreement to rounding of the mean.
    atol = 1e-13 * float(np.max(np.abs(v)))
    np.testing.assert_allclose(s.heights, ref, rtol=1e-12, atol=atol)
    assert s.shift == pytest.approx(np.mean(ref), rel=1e-9, abs=10 * atol)
    # The summit heights carry the rounding of the mean plane, ~1e-16 × max |z|.
    assert s.scale == pytest.approx(
        np.std(ref) / np.std(v), rel=1e-14 * float(np.max(np.abs(v)) / np.std(ref)) + 1e-12
    )
    assert s.window == pytest.approx(w * dx, rel=1e-15)


@given(profiles(min_cols=8), st.integers(2, 20), st.sampled_from([0.5, 2.0, 1e3]))
def test_summit_scale_is_invariant_and_shift_scales(
    z: NDArray[np.float64], w: int, a: float
) -> None:
    v = finite_values(z)
    assume(well_spread(v) and w <= z.shape[-1])
    ref, _, _ = summits_reference(z, w)
    assume(ref.size >= 2 and np.std(ref) > 1e-6 * np.max(np.abs(ref)))
    s0 = rt.summits(z, 1e-4, w * 1e-4)
    s1 = rt.summits(a * z + 0.7, 1e-4, w * 1e-4)
    assert s1.scale == pytest.approx(s0.scale, rel=1e-6)
    assert s1.shift == pytest.approx(a * s0.shift, rel=1e-6, abs=1e-9 * a * np.max(np.abs(v)))


def expected_max_of_normals(m: int) -> tuple[float, float]:
    """Mean and standard deviation of the maximum of m independent standard normals."""

    def pdf(x: float) -> float:
        return float(m * scipy.stats.norm.pdf(x) * scipy.stats.norm.cdf(x) ** (m - 1))

    mean = scipy.integrate.quad(lambda x: x * pdf(x), -12, 12)[0]
    second = scipy.integrate.quad(lambda x: x * x * pdf(x), -12, 12)[0]
    return mean, math.sqrt(second - mean * mean)


@pytest.mark.parametrize("w", [2, 10, 50])
def test_summits_of_white_noise_follow_order_statistics(w: int) -> None:
    # For independent Gaussian heights, the summit of a window is the maximum of w normals:
    # z_0/σ and s are the mean and standard deviation of that order statistic.
    rng = np.random.default_rng(w)
    z = 2e-3 * rng.standard_normal((4, 250_000))
    s = rt.summits(z, 1e-4, w * 1e-4)
    mean, sd = expected_max_of_normals(w)
    n = s.count
    # Standard errors: sd/√n for the mean, ≈ sd/√(2n) for the sd (near-Gaussian maxima); 5σ.
    assert s.shift / s.sigma == pytest.approx(mean, abs=5 * sd / math.sqrt(n))
    assert s.scale == pytest.approx(sd, abs=5 * sd * math.sqrt(2.0 / n) + 5e-3)


def test_summit_windows_with_dropouts_are_skipped() -> None:
    z = np.sin(np.arange(100) * 0.3)
    z[10:16] = np.nan  # window [10, 20) keeps 4 of 10 finite: skipped
    z[30:35] = np.nan  # window [30, 40) keeps 5 of 10: kept (≥ 50 %)
    s = rt.summits(z, 1.0, 10.0)
    assert (s.windows, s.skipped, s.count) == (10, 1, 9)


# ---------------------------------------------------------------- bad input


@pytest.mark.parametrize(
    ("z", "error"),
    [
        (np.array([]), InvalidDataError),
        (np.full(10, np.nan), InvalidDataError),
        (np.array([0.0, 1.0, np.inf, 2.0]), InvalidDataError),
        (np.array([0.0, -np.inf, 1.0]), InvalidDataError),
        (np.zeros((2, 2, 2)), InvalidDataError),
        (np.array(["a", "b"]), InvalidDataError),
        (np.full(20, 0.25), InsufficientDataError),  # constant: skewness undefined
        (np.array([np.nan, 1.0, np.nan]), InsufficientDataError),  # one finite height
    ],
)
def test_height_distribution_rejects_bad_input(z: NDArray[np.float64], error: type) -> None:
    with pytest.raises(error):
        rt.height_distribution(z)


def test_height_distribution_rejects_bad_options() -> None:
    z = np.sin(np.arange(50.0))
    for kwargs in [
        {"bins": 0},
        {"bins": 2.5},
        {"bins": 2**40},  # refused before allocating
        {"range": (1.0, 1.0)},
        {"range": (0, np.inf)},
    ]:
        with pytest.raises(InvalidParameterError):
            rt.height_distribution(z, **kwargs)  # type: ignore[arg-type]
    with pytest.raises(InvalidParameterError, match="range"):
        rt.height_distribution(z, range=3.0)  # type: ignore[arg-type]
    with pytest.raises(InsufficientDataError, match="range"):
        rt.height_distribution(z, range=(10.0, 20.0))


def test_summits_reject_bad_input() -> None:
    z = np.sin(np.arange(100) * 0.3)
    with pytest.raises(InvalidParameterError, match="dx"):
        rt.summits(z, 0.0, 1.0)
    with pytest.raises(InvalidParameterError, match="dx"):
        rt.summits(z, -1e-4, 1.0)
    with pytest.raises(InvalidParameterError, match="window"):
        rt.summits(z, 1.0, 1.4)  # 1 sample
    with pytest.raises(InvalidParameterError, match="window"):
        rt.summits(z, 1.0, 101.0)  # longer than the profile
    with pytest.raises(InvalidParameterError, match="window"):
        rt.summits(z, 1.0, np.nan)
    with pytest.raises(InsufficientDataError):
        rt.summits(z, 1.0, 60.0)  # one summit only
    with pytest.raises(InsufficientDataError):
        rt.summits(np.full(100, 3.0), 1.0, 10.0)  # constant
    with pytest.raises(InvalidDataError):
        rt.summits(np.full(100, np.nan), 1.0, 10.0)
    with pytest.raises(InvalidDataError):
        rt.summits(np.zeros((2, 3, 4)), 1.0, 2.0)
