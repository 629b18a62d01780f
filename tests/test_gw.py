"""Greenwood–Williamson functions (Eq. 14): closed forms, quadrature, brute force."""

from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest
import rubbertrac_rs as rt
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy import integrate, stats

G = rt.HeightDistribution.gaussian()
mp.mp.dps = 40


def gauss_mpmath(n: float, t: float) -> float:
    """F_n(t) = Γ(n+1)/√(2π) e^(−t²/4) D_(−n−1)(t), the parabolic-cylinder closed form."""
    v = mp.gamma(n + 1) / mp.sqrt(2 * mp.pi) * mp.exp(-(mp.mpf(t) ** 2) / 4) * mp.pcfd(-n - 1, t)
    return float(v)


@pytest.mark.parametrize(("t", "want"), [(0.0, 0.43002), (1.0, 0.075668), (2.0, 0.0066482)])
def test_gaussian_f32_reproduces_the_values_of_model_md(t: float, want: float) -> None:
    assert rt.gw(1.5, t, G) == pytest.approx(want, rel=1e-4)


@pytest.mark.parametrize("n", [0.0, 0.5, 1.0, 1.5, 2.0, 0.3, 2.7, 6.0])
def test_gaussian_matches_the_parabolic_cylinder_closed_form_to_1e_10(n: float) -> None:
    ts = np.concatenate([np.linspace(-15, 37, 105), [-11.97, 0.025, 39.9, 41.5]])
    got = rt.gw(n, ts, G)
    for t, g in zip(ts, got, strict=True):
        want = gauss_mpmath(n, t)
        if want > 1e-300:
            assert abs(g / want - 1) < 1e-10, f"n={n}, t={t}: {g} vs {want}"


@pytest.mark.parametrize("n", [0.0, 1.0, 1.5])
def test_gaussian_n_0_1_and_3_2_are_exact_to_1e_12_on_a_fine_grid(n: float) -> None:
    ts = np.linspace(-12, 37, 997)
    got = rt.gw(n, ts, G)
    want = np.array([gauss_mpmath(n, t) for t in ts])
    ok = want > 1e-300
    assert np.max(np.abs(got[ok] / want[ok] - 1)) < 1e-12


@pytest.mark.parametrize("n", [0.0, 1.0, 1.5, 0.5])
def test_gaussian_agrees_with_scipy_quad(n: float) -> None:
    for t in (-4.0, -1.0, 0.0, 0.5, 1.7, 3.0, 6.0):
        want, err = integrate.quad(
            lambda z, t=t: (z - t) ** n * stats.norm.pdf(z), t, np.inf, epsabs=0, epsrel=1e-13
        )
        assert rt.gw(n, t, G) == pytest.approx(want, rel=max(1e-11, 10 * err / want))


def test_gw_is_decreasing_and_keeps_the_shape_of_t() -> None:
    t = np.linspace(-3, 5, 24).reshape(4, 6)
    f = rt.gw(1.5, t, G)
    assert f.shape == (4, 6)
    assert np.all(np.diff(f.ravel()) < 0)
    assert isinstance(rt.gw(1.5, 0.3, G), float)
    assert rt.gw(1.5, np.empty((0, 3)), G).shape == (0, 3)


def brute(z: np.ndarray, n: float, t: float) -> float:
    d = z - t
    return float(np.sum(np.where(d > 0, np.abs(d) ** n, 0.0)) / z.size)


@given(
    z=arrays(np.float64, st.integers(1, 400), elements=st.floats(-5, 5, width=64)),
    n=st.sampled_from([0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 0.37, 4.2]),
    t=st.floats(-6, 6),
)
def test_empirical_matches_brute_force(z: np.ndarray, n: float, t: float) -> None:
    d = rt.HeightDistribution.empirical(z, normalize=False)
    want = brute(z, n, t)
    assert rt.gw(n, t, d) == pytest.approx(want, rel=1e-12, abs=1e-300)


@pytest.mark.parametrize("n", [0.0, 0.5, 1.0, 1.5, 3.3])
def test_empirical_tree_of_a_large_skewed_sample_matches_the_direct_sum(n: float) -> None:
    rng = np.random.default_rng(4)
    z = -rng.gamma(2.0, size=200_000)  # a worn ("blunt") track: steep on the top side
    zn = np.sort((z - z.mean()) / z.std())
    d = rt.HeightDistribution.empirical(zn, normalize=False)  # the same samples as the sums
    ts = np.concatenate([np.linspace(zn[0] - 1, zn[-1] + 0.1, 60), zn[-5:], zn[:3] + 1e-9])
    got = rt.gw(n, ts, d)
    for t, g in zip(ts, got, strict=True):
        assert g == pytest.approx(brute(zn, n, t), rel=1e-12, abs=1e-300)


def test_empirical_normalises_to_zero_mean_and_unit_variance() -> None:
    z = np.random.default_rng(1).normal(3.0, 2.0, 1000)
    d = rt.HeightDistribution.empirical(z)
    assert (d.mean, d.std, d.kind) == (
        pytest.approx(0.0, abs=1e-15),
        pytest.approx(1.0),
        "empirical",
    )
    # F_1(t) for t below every sample is the mean distance E[z − t] = −t
    assert rt.gw(1.0, -50.0, d) == pytest.approx(50.0, rel=1e-14)
    assert rt.gw(2.0, -50.0, d) == pytest.approx(2500.0 + 1.0, rel=1e-12)


def test_histogram_agrees_with_quad_and_exact_bin_integrals() -> None:
    edges = np.array([-2.0, -1.0, -0.2, 0.5, 1.5, 3.0])
    counts = np.array([1.0, 4.0, 6.0, 2.0, 0.5])
    d = rt.HeightDistribution.histogram(edges, counts, normalize=False)
    prob = counts / counts.sum()
    dens = prob / np.diff(edges)

    def phi(z: float) -> float:
        j = np.searchsorted(edges, z, side="right") - 1
        return float(dens[j]) if 0 <= j < dens.size else 0.0

    for n in (0.0, 1.0, 1.5, 2.2):
        for t in (-3.0, -1.0, 0.0, 0.7, 2.9):
            got = rt.gw(n, t, d)
            # the bin integrals in 30-digit arithmetic
            exact = mp.mpf(0)
            for j in range(counts.size):
                lo, hi = max(edges[j], t), edges[j + 1]
                if hi > t:
                    exact += (
                        mp.mpf(dens[j])
                        * ((mp.mpf(hi) - t) ** (n + 1) - (mp.mpf(lo) - t) ** (n + 1))
                        / (n + 1)
                    )
            assert got == pytest.approx(float(exact), rel=1e-13)
            pts = [e for e in edges if e > t]
            by_quad = sum(
                integrate.quad(lambda z, t=t, n=n: (z - t) ** n * phi(z), a, b, epsrel=1e-12)[0]
                for a, b in zip([t, *pts[:-1]], pts, strict=True)
                if b > a
            )
            assert got == pytest.approx(by_quad, rel=1e-9)


def test_histogram_normalised_has_unit_variance() -> None:
    d = rt.HeightDistribution.histogram([0.0, 1.0, 3.0], [1.0, 1.0])
    assert (d.mean, d.std) == (pytest.approx(0.0, abs=1e-15), pytest.approx(1.0))
    # F_2(t) at t below the support is E[(Z − t)²] = 1 + t²
    assert rt.gw(2.0, -10.0, d) == pytest.approx(101.0, rel=1e-13)


@given(scale=st.floats(0.2, 3.0), shift=st.floats(-2, 2), n=st.sampled_from([0.0, 1.0, 1.5, 0.8]))
def test_affine_image_is_scale_to_the_n_times_f_at_the_mapped_gap(
    scale: float, shift: float, n: float
) -> None:
    for base in (G, rt.HeightDistribution.empirical(np.linspace(-1, 2, 50) ** 3)):
        d = base.affine(scale, shift)
        t = np.linspace(-2, 3, 7)
        want = scale**n * rt.gw(n, (t - shift) / scale, base)
        np.testing.assert_allclose(rt.gw(n, t, d), want, rtol=1e-13, atol=1e-300)


def test_summit_distribution_of_a_track_is_the_affine_image_of_model_md() -> None:
    tr = rt.Track(2.3, 1e-3, 4e-3, summit_scale=0.8, summit_shift=0.3e-3)
    ds = rt.HeightDistribution.from_track(tr, summits=True)
    assert (ds.scale, ds.shift) == (0.8, pytest.approx(0.3e-3 / tr.sigma))
    # in its own normalisation (z − z_0)/(sσ) it is φ: F^s_n(t_s) = F_n(t_s)
    t_s = 0.7
    t = 0.8 * t_s + 0.3e-3 / tr.sigma
    assert rt.gw(1.5, t, ds) == pytest.approx(0.8**1.5 * rt.gw(1.5, t_s, G), rel=1e-14)
    assert rt.HeightDistribution.from_track(tr).kind == "gaussian"
    z = np.random.default_rng(0).normal(size=500)
    te = rt.Track(2.3, 1e-3, 4e-3, heights=z)
    de = rt.HeightDistribution.from_track(te)
    assert de.kind == "empirical"
    assert rt.gw(1.0, 0.5, de) == pytest.approx(brute(te.heights, 1.0, 0.5), rel=1e-13)


def test_direct_construction_is_refused() -> None:
    with pytest.raises(TypeError, match="gaussian"):
        rt.HeightDistribution()


def test_f_is_exact_where_it_is_tiny_and_zero_above_an_empirical_top() -> None:
    z = np.array([0.0, 1.0, 2.0])
    d = rt.HeightDistribution.empirical(z, normalize=False)
    assert rt.gw(1.5, 2.0, d) == 0.0
    assert rt.gw(1.5, 2.0 - 1e-12, d) == pytest.approx((1e-12) ** 1.5 / 3, rel=1e-3)
    assert math.isfinite(rt.gw(1.5, 40.0, G)) and rt.gw(1.5, 40.0, G) >= 0.0


@pytest.mark.parametrize("n", [0.5, 1.0, 1.5, 2.3])
@pytest.mark.parametrize("t", [-31.0, -1e3, -1e8, -1e20, -1e100])
def test_gaussian_far_below_the_heights_is_the_moment_series(n: float, t: float) -> None:
    # F_n(t) = E[(z − t)^n] up to a tail below 1e-190: u^n (1 + C(n,2)/u² + 3 C(n,4)/u⁴ + …)
    # (the quadrature in w used to cancel there: 4e-13 at t = −1e4, 2.6e-9 at −1e8, a hang
    # below −1e160)
    u = -t
    if u < 100:  # the series' u^-6 term still counts at t = −31: mpmath quadrature instead
        mp.mp.dps = 30
        ref = float(
            mp.quad(lambda z: (z - t) ** n * mp.npdf(z), [t, t / 2, 0, mp.inf], maxdegree=10)
        )
    else:  # three terms: the next is below 1e-24 relatively
        w = (1 / u) / u
        ref = u**n * (1 + n * (n - 1) / 2 * w + n * (n - 1) * (n - 2) * (n - 3) / 8 * w * w)
    assert rt.gw(n, t, rt.HeightDistribution.gaussian()) == pytest.approx(ref, rel=1e-13)


def test_gw_beyond_float64_is_refused() -> None:
    with pytest.raises(rt.InvalidDataError, match="range of float64"):
        rt.gw(1.5, -1e300, rt.HeightDistribution.gaussian())
    assert rt.gw(1.0, -1e300, rt.HeightDistribution.gaussian()) == pytest.approx(1e300)
