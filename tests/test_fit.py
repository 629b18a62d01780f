"""Self-affine fits of Eq. 8 (C_z) and Eq. 9 (PSD): exactness, recovery, cross-cases, errors.

Recovery is checked against tracks of ``synthesize_profile`` (8 seeds × 4 rows × 2¹⁶ points,
ξ∥ = 100 dx, so the track is 655 ξ∥ long) for D = 2.1 … 2.5 and the paper's blunt asphalt
(D = 2.35, ξ⊥ = 1.18 mm, ξ∥ = 4.2 mm). Every fit is compared with its matching generator and,
knowingly, with the other one; the systematic part of each result is separated from the
statistical part by fitting the *expected* C_z of the generator, computed exactly from its
discrete PSD.
"""

from __future__ import annotations

import functools
import math
import warnings
from dataclasses import dataclass

import numpy as np
import pytest
import rubbertrac_rs as rt
from hypothesis import given
from hypothesis import strategies as st
from numpy.typing import NDArray
from rubbertrac_rs import _core
from rubbertrac_rs._core import InsufficientDataError, InvalidDataError, InvalidParameterError
from scipy import integrate, optimize, special

N = 2**16
ROWS = 4
SEEDS = range(8)
BLUNT = (2.35, 1.18e-3, 4.2e-3)
CASES = [(2.1, 1e-3, 4.2e-3), (2.2, 1e-3, 4.2e-3), (2.3, 1e-3, 4.2e-3), BLUNT,
         (2.4, 1e-3, 4.2e-3), (2.5, 1e-3, 4.2e-3)]  # fmt: skip
CASE_IDS = ["D2.1", "D2.2", "D2.3", "blunt-asphalt", "D2.4", "D2.5"]


# --- NumPy / SciPy references -------------------------------------------------------------


@dataclass
class Spectrum:
    """The duck type fit_self_affine_psd accepts: .f (1/m) and .psd (m³)."""

    f: NDArray[np.float64]
    psd: NDArray[np.float64]


def periodogram(z: NDArray[np.float64], dx: float) -> Spectrum:
    """One-sided periodogram averaged over rows: S_m = 2|Z_m|² dx/N (0 < m < N/2)."""
    z = np.atleast_2d(z)
    n = z.shape[-1]
    s = 2.0 * np.abs(np.fft.rfft(z, axis=-1)) ** 2 * dx / n
    s[:, 0] /= 2.0
    if n % 2 == 0:
        s[:, -1] /= 2.0
    return Spectrum(np.arange(n // 2 + 1) / (n * dx), s.mean(axis=0))


def expected_cz(s: NDArray[np.float64], n: int, dx: float, k: NDArray[np.int64]) -> NDArray:
    """E[C_z(k dx)] = 2 Σ_{m≥1} S_m Δf (1 − cos 2πmk/n) of a periodic synthesis, by FFT.

    With R_k = Σ_m S_m Δf cos(2πmk/n) (an inverse real FFT), E[C_z] = 2 (R_0 − R_k);
    test_expected_cz_fft_matches_the_cosine_sum checks this against the sum itself.
    """
    df = 1.0 / (n * dx)
    x = s * df * n / 2.0
    x[0] = 0.0
    if n % 2 == 0:
        x[-1] = s[-1] * df * n
    r = np.fft.irfft(x, n)
    return 2.0 * (r[0] - r[k])


def expected_hdc(d: float, xp: float, xl: float, n: int, dx: float, model: str, k_max: int):
    """The expected C_z of a generator as a HeightDifferenceCorrelation (no dropouts)."""
    k = np.arange(1, k_max + 1)
    cz = expected_cz(_core.synth_psd(d, xp, xl, n, dx, model), n, dx, k)
    return rt.HeightDifferenceCorrelation(lag=k * dx, cz=cz, count=(n - k).astype(np.int64), dx=dx)


def broken_line_reference(x, y, w, flat_above):
    """Exhaustive reference: for every interval between abscissae minimise the weighted SSE
    over the break with scipy's bounded scalar minimiser ((c, b) by np.linalg.lstsq)."""

    def lin(xb):
        u = np.minimum(x - xb, 0.0) if flat_above else np.maximum(x - xb, 0.0)
        a = np.stack([np.ones_like(x), u], axis=1) * np.sqrt(w)[:, None]
        coef = np.linalg.lstsq(a, y * np.sqrt(w), rcond=None)[0]
        r = y - coef[0] - coef[1] * u
        return float(np.sum(w * r * r)), coef

    xs = np.unique(x)
    best = min((lin(t)[0], t) for t in xs)
    for a, b in zip(xs[:-1], xs[1:], strict=True):
        res = optimize.minimize_scalar(
            lambda t: lin(t)[0], bounds=(a, b), method="bounded", options={"xatol": 1e-12}
        )
        best = min(best, (float(res.fun), float(res.x)))
    sse, xb = best
    return sse, xb, lin(xb)[1]


def eq8(d, xp, xl, lag):
    return np.where(lag < xl, xp**2 * (lag / xl) ** (6 - 2 * d), xp**2)


# --- the broken-line core ----------------------------------------------------------------


@given(
    c=st.floats(-3, 3),
    b=st.floats(0.3, 2.5),
    frac=st.floats(0.25, 0.75),
    noise=st.floats(0.0, 0.05),
    n=st.integers(12, 60),
    flat_above=st.booleans(),
    seed=st.integers(0, 2**32 - 1),
)
def test_broken_line_reaches_the_exhaustive_optimum(c, b, frac, noise, n, flat_above, seed):
    rng = np.random.default_rng(seed)
    x = np.sort(rng.uniform(0.0, 4.0, n))
    xb = 4.0 * frac
    slope = b if flat_above else -b
    u = np.minimum(x - xb, 0) if flat_above else np.maximum(x - xb, 0)
    y = c + slope * u + noise * rng.standard_normal(n)
    w = rng.uniform(0.5, 2.0, n)
    r = _core.fit_broken_line(x, y, w, flat_above)
    c_r, b_r, xb_r, rms = r.c, r.b, r.x_break, r.rms_residual
    sse = rms**2 * w.sum()
    sse_ref, xb_ref, coef = broken_line_reference(x, y, w, flat_above)
    # The Rust scan + Brent refinement must reach the global optimum of the exhaustive search
    # (same objective; 1e-9 relative slack for the two minimisers' tolerances).
    assert sse <= sse_ref * (1 + 1e-9) + 1e-15
    if noise == 0.0 and np.sum(x < xb) >= 3 and np.sum(x > xb) >= 3:
        assert c_r == pytest.approx(c, abs=1e-8)
        assert b_r == pytest.approx(slope, abs=1e-7)
        assert xb_r == pytest.approx(xb, abs=1e-6)


def test_broken_line_covariance_is_gauss_newton():
    rng = np.random.default_rng(3)
    x = np.linspace(0.0, 4.0, 40)
    y = 1.0 + 1.2 * np.minimum(x - 2.5, 0) + 0.05 * rng.standard_normal(40)
    w = np.ones_like(x)
    r = _core.fit_broken_line(x, y, w, True)
    c, b, xb, cov, at = r.c, r.b, r.x_break, r.covariance, r.break_at
    assert at == "interior"
    # Reference: J = ∂model/∂(c, b, x_b), cov = s² (JᵀJ)⁻¹, s² = SSE/(n − 3).
    u = np.minimum(x - xb, 0.0)
    jac = np.stack([np.ones_like(x), u, np.where(x < xb, -b, 0.0)], axis=1)
    s2 = np.sum((y - c - b * u) ** 2) / (x.size - 3)
    ref = s2 * np.linalg.inv(jac.T @ jac)
    np.testing.assert_allclose(np.array(cov), ref, rtol=1e-9, atol=1e-15)


# --- exact models --------------------------------------------------------------------------


@given(d=st.floats(2.05, 2.95), xp=st.floats(1e-5, 1e-2), ratio=st.floats(20.0, 200.0))
def test_eq8_fit_is_exact_on_exact_eq8(d, xp, ratio):
    dx = 1e-5
    xl = ratio * dx
    n = int(40 * ratio) + 10
    k = np.arange(1, n)
    h = rt.HeightDifferenceCorrelation(
        lag=k * dx, cz=eq8(d, xp, xl, k * dx), count=(n - k).astype(np.int64), dx=dx
    )
    fit = rt.fit_self_affine(h)
    # A broken line fitted to an exact broken line: exact to the Brent tolerance (the break
    # is located to ~sqrt(eps) relative, the SSE being quadratic about it).
    assert fit.D == pytest.approx(d, abs=1e-6)
    assert fit.xi_perp == pytest.approx(xp, rel=1e-6)
    assert fit.xi_par == pytest.approx(xl, rel=1e-5)
    assert fit.method == "hdc" and fit.rms_log_residual < 1e-6


@given(d=st.floats(2.05, 2.95), xp=st.floats(1e-5, 1e-2), xl=st.floats(1e-3, 1e-1))
def test_psd_fit_recovers_exact_eq9(d, xp, xl):
    s = rt.SelfAffine.from_descriptors(d, xp, xl)
    f = np.arange(0, 20000) * (1.0 / (500 * xl))  # f_min at m = 500
    fit = rt.fit_self_affine_psd(Spectrum(f, s.psd(f)))
    # Bin averaging of S raises a power law f^(−β) by ≈ β² w²/24 (w = ln 10/20, β ≤ 3):
    # ≤ 0.5 %, which moves the break by ≤ 0.3 % and leaves D within 1e-3.
    assert fit.D == pytest.approx(d, abs=2e-3)
    assert fit.xi_par == pytest.approx(xl, rel=5e-3)
    assert fit.xi_perp == pytest.approx(xp, rel=5e-3)
    assert fit.method == "psd"


def test_expected_cz_fft_matches_the_cosine_sum():
    n, dx = 1001, 1e-4  # odd n: no Nyquist term
    for n_ in (n, 1000):
        s = _core.synth_psd(2.3, 1e-3, 3e-3, n_, dx, "eq9")
        k = np.arange(1, 50)
        m = np.arange(s.size)
        direct = [2 * np.sum(s / (n_ * dx) * (1 - np.cos(2 * np.pi * m * kk / n_))) for kk in k]
        np.testing.assert_allclose(expected_cz(s, n_, dx, k), direct, rtol=1e-10)


# --- the C_z implied by Eq. 9 (model="eq9") ----------------------------------------------


def tail_integral_reference(beta: float, a: float) -> float:
    """I_β(a) = ∫₁^∞ u^(−β)(1 − cos au) du by SciPy, independently of the Rust methods.

    With t = a u, I_β(a) = a^(β−1) ∫_a^∞ t^(−β)(1 − cos t) dt, split at the finite point
    T = 2π·max(1, ⌈a/2π⌉): the head on [a, T] (for a < 1 as QAWS [0, T] − QAWS [0, a] of the
    smooth (1 − cos t)/t² with the algebraic weight t^(2−β)), the tail as
    ∫_T^∞ t^(−β) dt − ∫_T^∞ t^(−β) cos t dt (QAWF). Its own error, judged by the agreement of
    two variants and of the two Rust methods: ≤ 1e-14 relative for a ≤ 1e4, ~1e-11 at 1e5–1e6
    (QAWF's absolute tolerance; it warns that the cycle series converges slowly).
    """

    def g(t: float) -> float:
        return 0.5 if t == 0 else 2 * math.sin(t / 2) ** 2 / t**2

    t_split = 2 * math.pi * max(1, math.ceil(a / (2 * math.pi)))
    alg = {"weight": "alg", "wvar": (2 - beta, 0), "epsabs": 0, "epsrel": 2e-14, "limit": 200}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", integrate.IntegrationWarning)
        if a < 1:
            head = integrate.quad(g, 0, t_split, **alg)[0] - integrate.quad(g, 0, a, **alg)[0]
        else:
            head = integrate.quad(
                lambda t: t**-beta * (1 - math.cos(t)), a, t_split, epsabs=0, epsrel=2e-14,
                limit=200,
            )[0]  # fmt: skip
        osc = integrate.quad(
            lambda t: t**-beta, t_split, np.inf, weight="cos", wvar=1.0,
            epsabs=1e-13 * t_split**-beta, limlst=100,
        )[0]  # fmt: skip
    return float(a ** (beta - 1) * (head + t_split ** (1 - beta) / (beta - 1) - osc))


def c_beta(beta: float) -> float:
    return math.pi / (2 * special.gamma(beta) * math.sin(math.pi * (beta - 1) / 2))


@given(beta=st.floats(1.01, 2.99), log_a=st.floats(-5.0, 5.0))
def test_tail_integral_matches_scipy_quadrature(beta, log_a):
    a = 10.0**log_a
    ref = tail_integral_reference(beta, a)
    # Measured (switch at a = 1, series below, contour above): ≤ 4e-15 relative for β ≤ 2.95,
    # ≤ 4e-13 at β = 2.99; the reference itself is good to ~1e-11 at a ≥ 1e5.
    assert _core.tail_integral(beta, a) == pytest.approx(ref, rel=1e-10)
    # Each method on its side of the switch (and a little beyond it).
    if a <= 4.0:
        assert _core.tail_integral(beta, a, "series") == pytest.approx(ref, rel=1e-10)
    if a >= 0.75:
        assert _core.tail_integral(beta, a, "contour") == pytest.approx(ref, rel=1e-10)


@pytest.mark.parametrize("beta", [1.05, 1.7, 2.3, 2.9])
def test_tail_integral_limits(beta):
    # a → 0: I_β ~ c_β a^(β−1), next term −a²/(2(3 − β)).
    for a in (1e-6, 1e-4):
        i = _core.tail_integral(beta, a)
        assert i == pytest.approx(c_beta(beta) * a ** (beta - 1), rel=2 * a ** (3 - beta))
        assert i - c_beta(beta) * a ** (beta - 1) == pytest.approx(
            -(a**2) / (2 * (3 - beta)), rel=1e-3
        )
    # a → ∞: I_β → 1/(β − 1); after the (1 − sin a/a) term of C_z the rest is O(a⁻²).
    for a in (1e3, 1e5, 1e6):
        i = _core.tail_integral(beta, a)
        assert abs(i - 1 / (beta - 1) - math.sin(a) / a) < 4 / a**2
    assert _core.tail_integral(beta, math.inf) == 1 / (beta - 1)
    assert _core.tail_integral(beta, 0.0) == 0.0
    with pytest.raises(InvalidParameterError):
        _core.tail_integral(3.0, 1.0)
    with pytest.raises(InvalidParameterError):
        _core.tail_integral(2.0, -1.0)
    with pytest.raises(InvalidParameterError):
        _core.tail_integral(2.0, 1.0, "simpson")


def eq9_implied_cz(d: float, xp: float, xl: float, lag: NDArray[np.float64]) -> NDArray:
    """2 (3 − D) ξ⊥² [(1 − sin a/a) + I_β(a)], a = 2πλ/ξ∥, with I_β by the SciPy reference."""
    beta = 7 - 2 * d
    a = 2 * np.pi * np.asarray(lag) / xl
    i = np.array([tail_integral_reference(beta, v) for v in a])
    return 2 * (3 - d) * xp**2 * (1 - np.sin(a) / a + i)


@pytest.mark.parametrize("d", [2.1, 2.35, 2.5, 2.8])
def test_eq9_implied_cz_is_the_expected_cz_of_a_long_fine_track(d):
    """The continuous C_z against E[C_z(kΔx)] = 2 Σ S_m Δf (1 − cos 2πmk/N) of the "eq9"
    synthesis (N = 2²⁰, Δx = ξ∥/100, a track of 10⁴ ξ∥).

    The discrete sum differs from the integral by (i) the frequencies above Nyquist
    f_N = 1/(2Δx), absent from the track: 2∫_{f_N}^∞ S (1 − cos 2πfλ) df
    = 2 k f_min^β f_N^(1−β) I_β(πk), up to 55 % of C_z at k = 1 (D = 2.8) — subtracted here;
    (ii) the end-point term of the Riemann sum at f_N, Δf S(f_N)(1 − cos πk) (Euler–Maclaurin;
    the sum weights the Nyquist term fully) — added; (iii) the periodisation of the track,
    ~(ξ∥/2πL)² ≈ 2e-10 relative. What is left is asserted below 1e-8 + |term (ii)|/C_z
    (measured ≤ 3.2e-10)."""
    xp, xl = 1e-3, 4.2e-3
    n, dx = 2**20, xl / 100
    beta, k_topo = 7 - 2 * d, (3 - d) * xp**2 * xl
    ks = np.unique(np.geomspace(1, n // 10, 40).astype(np.int64))
    s = _core.synth_psd(d, xp, xl, n, dx, "eq9")
    disc = expected_cz(s, n, dx, ks)
    lag = ks * dx
    cont = _core.descriptor_hdc(d, xp, xl, lag, "eq9")
    np.testing.assert_allclose(cont, eq9_implied_cz(d, xp, xl, lag), rtol=1e-10)
    f_n, df = 1 / (2 * dx), 1 / (n * dx)
    nyq = np.array([_core.tail_integral(beta, math.pi * k) for k in ks])
    above = 2 * k_topo * (1 / xl) ** beta * f_n ** (1 - beta) * nyq
    s_n = k_topo * (f_n * xl) ** -beta
    end = df * s_n * (1 - np.cos(np.pi * ks))
    assert np.max(abs(disc / cont - 1)) > 0.05  # the Nyquist term matters …
    resid = disc / (cont - above + end) - 1
    print(f"\nD = {d}: max |residual| {np.max(abs(resid)):.1e}")
    assert np.all(abs(resid) < 1e-8 + abs(end) / cont)  # … and is all there is


def test_eq9_fit_is_exact_on_the_exact_eq9_implied_cz():
    for d, xp, xl in [(2.05, 1e-3, 4.2e-3), BLUNT, (2.9, 3e-4, 2e-3)]:
        dx, n = xl / 100, 30_000
        k = np.arange(1, n // 5)
        h = rt.HeightDifferenceCorrelation(
            lag=k * dx, cz=_core.descriptor_hdc(d, xp, xl, k * dx, "eq9"),
            count=(n - k).astype(np.int64), dx=dx,
        )  # fmt: skip
        fit = rt.fit_self_affine(h, model="eq9")
        assert fit.D == pytest.approx(d, abs=1e-8)
        assert fit.xi_perp == pytest.approx(xp, rel=1e-8)
        assert fit.xi_par == pytest.approx(xl, rel=1e-8)
        assert (fit.method, fit.model) == ("hdc", "eq9") and fit.rms_log_residual < 1e-9
        # Same points as the Eq. 8 fit.
        e8 = rt.fit_self_affine(h)
        assert (e8.lag_range, e8.n_points, e8.model) == (fit.lag_range, fit.n_points, "eq8")


@functools.cache
def eq9_fits(case: tuple[float, float, float]) -> dict[str, NDArray[np.float64]]:
    """Per seed the model="eq9" fit of the measured C_z of an "eq9" track (D, ξ⊥, ξ∥, D_err,
    ξ⊥_err, ξ∥_err), and the same fit of the generator's expected C_z."""
    d, xp, xl = case
    dx = xl / 100
    k_max = math.floor(0.1 * (N - 1))
    rows = []
    for seed in SEEDS:
        z = rt.synthesize_profile(d, xp, xl, N, dx, rows=ROWS, seed=seed, model="eq9")
        f = rt.fit_self_affine(rt.height_difference_correlation(z, dx, max_lag=k_max * dx),
                               model="eq9")  # fmt: skip
        rows.append((f.D, f.xi_perp, f.xi_par, f.D_err, f.xi_perp_err, f.xi_par_err))
    e = rt.fit_self_affine(expected_hdc(d, xp, xl, N, dx, "eq9", k_max), model="eq9")
    return {"hdc": np.array(rows), "expected": np.array([e.D, e.xi_perp, e.xi_par])}


@pytest.mark.parametrize("case", CASES, ids=CASE_IDS)
def test_eq9_fit_recovers_eq9_tracks(case):
    """fit_self_affine(model="eq9") on synthesize_profile(model="eq9") tracks, 8 seeds × 4 rows
    × 2¹⁶ points, ξ∥ = 100 dx (≈ 0.3 s per case)."""
    d, xp, xl = case
    r = eq9_fits(case)
    off = offsets(r["hdc"], np.array(case))
    sys_ = offsets(r["expected"][None, :], np.array(case))[0]
    print(f"\nEq. 9-implied fit on eq9 tracks {case}: mean {off.mean(0)}, max |.| "
          f"{abs(off).max(0)}, sd {off.std(0, ddof=1)}; expected-C_z fit {sys_}")  # fmt: skip
    # Systematic part (the fit of the generator's expected C_z), measured: D −0.003 (2.1) …
    # −0.019 (2.5), ξ⊥ −0.1 … −1.4 %, ξ∥ −0.1 … −1.3 %: the track lacks the frequencies above
    # Nyquist (test above), lowering C_z at the smallest lags. The model is the C_z of the
    # continuous surface, right for point samples of a real one.
    assert -0.03 < sys_[0] < 0.0
    assert np.all(abs(sys_[1:]) < 0.025)
    # Tracks, measured max over 8 seeds: |ΔD| ≤ 0.025, ξ⊥ ≤ 2.2 %, ξ∥ ≤ 3.5 % (sd 0.004–0.009,
    # 0.6–0.8 %, 1.3–1.6 %). Tolerances ≈ measured + 3 sd. (Eq. 8's fit of the same tracks:
    # D +0.07 … +0.24, ξ⊥ × 1.4–1.7, ξ∥ × 0.29.)
    assert np.all(abs(off[:, 0]) < 0.045)
    assert np.all(abs(off[:, 1]) < 0.045)
    assert np.all(abs(off[:, 2]) < 0.08)


def test_eq9_fit_standard_errors_are_lower_bounds():
    """Measured ratio (scatter over seeds)/(mean Gauss–Newton error): D 1.7–2.0, ξ⊥ 4–5,
    ξ∥ 2.8–2.9: the residuals at neighbouring lags are correlated (as for Eq. 8)."""
    for case in CASES:
        r = eq9_fits(case)["hdc"]
        rel = np.column_stack([r[:, 0], r[:, 1] / case[1], r[:, 2] / case[2]])
        err = np.column_stack([r[:, 3], r[:, 4] / case[1], r[:, 5] / case[2]])
        ratio = rel.std(0, ddof=1) / err.mean(0)
        # lower bounds: the scatter exceeds the error (measured ≥ 1.7); the seeds are fixed, so
        # the bounds only leave room for the ~27 % sampling error of an 8-seed std
        assert np.all(ratio > 1.2) and np.all(ratio < 8), (case, ratio)


def test_eq9_result_hdc_has_the_eq9_shape():
    d, xp, xl = BLUNT
    s = rt.SelfAffine.from_descriptors(d, xp, xl, model="eq9")
    lag = np.array([[0.0, xl / 50, xl / 3], [xl, 10 * xl, np.inf]])
    np.testing.assert_allclose(
        s.hdc(lag[:, :2].ravel()), np.r_[0.0, eq9_implied_cz(d, xp, xl, lag[0, 1:2]),
                                          eq9_implied_cz(d, xp, xl, lag[1, :2])], rtol=1e-10
    )  # fmt: skip
    out = s.hdc(lag)
    assert out.shape == (2, 3)
    assert out[1, 2] == pytest.approx(xp**2 * (1 + 2 * (3 - d)), rel=1e-14)  # the plateau
    assert np.isnan(s.hdc(np.nan))
    # psd() stays Eq. 9 and hdc() of an "eq8" result stays Eq. 8.
    e8 = rt.SelfAffine.from_descriptors(d, xp, xl)
    np.testing.assert_array_equal(s.psd([1.0, 1e3]), e8.psd([1.0, 1e3]))
    np.testing.assert_allclose(e8.hdc(lag[0]), eq8(d, xp, xl, lag[0]), rtol=1e-12)
    assert "model='eq9'" in repr(s) and "model" not in repr(e8)


@pytest.mark.parametrize("bad", ["eq10", "EQ9", "", None, 9])
def test_unknown_model_raises_invalid_parameter_naming_model(bad):
    z = rt.synthesize_profile(*BLUNT, 5000, 4.2e-5, seed=1)
    h = rt.height_difference_correlation(z, 4.2e-5)
    with pytest.raises(InvalidParameterError, match="model"):
        rt.fit_self_affine(h, model=bad)
    with pytest.raises(InvalidParameterError, match="model"):
        rt.SelfAffine.from_descriptors(*BLUNT, model=bad)
    with pytest.raises(InvalidParameterError, match="model"):
        _core.fit_hdc(h.lag, h.cz, h.count, h.dx, None, "eq10")


# --- default lag range ---------------------------------------------------------------------


def test_default_lag_range_is_3dx_to_a_tenth_of_the_profile():
    d, xp, xl = BLUNT
    dx, n = xl / 100, 20_000
    z = rt.synthesize_profile(d, xp, xl, n, dx, rows=2, seed=5)
    all_lags = rt.fit_self_affine(rt.height_difference_correlation(z, dx))
    k_hi = math.floor(0.1 * (n - 1))
    assert all_lags.lag_range == pytest.approx((3 * dx, k_hi * dx), rel=1e-12)
    # Log-spaced lags up to the full length: L comes from the pair counts N_k ∝ (n − k).
    logl = rt.fit_self_affine(rt.height_difference_correlation(z, dx, lags="log", n_lags=300))
    assert logl.lag_range[0] == pytest.approx(3 * dx)
    assert 0.1 * (n - 1) * dx / 10 ** (1 / 20) < logl.lag_range[1] <= 0.1 * (n - 1) * dx * 1.0001
    # Uniform dropouts leave N_k ∝ (n − k) and the range unchanged.
    zd = z.copy()
    zd[np.random.default_rng(0).random(z.shape) < 0.05] = np.nan
    drop = rt.fit_self_affine(rt.height_difference_correlation(zd, dx))
    assert drop.lag_range == pytest.approx(all_lags.lag_range, rel=1e-12)
    assert drop.n_points == all_lags.n_points <= 20 * math.log10(k_hi / 3) + 2


def test_lag_range_overrides_the_default():
    d, xp, xl = BLUNT
    dx = xl / 100
    z = rt.synthesize_profile(d, xp, xl, 2**15, dx, rows=2, seed=9)
    h = rt.height_difference_correlation(z, dx)
    fit = rt.fit_self_affine(h, lag_range=(10 * dx, 0.05))
    assert fit.lag_range[0] == pytest.approx(10 * dx)
    assert fit.lag_range[1] <= 0.05 + 1e-12
    assert fit.lag_range[1] > 0.05 - 2 * dx


# --- recovery on synthesised tracks ------------------------------------------------------


@functools.cache
def track_fits(case: tuple[float, float, float], model: str) -> dict[str, NDArray[np.float64]]:
    """Per seed: the Eq. 8 fit of the measured C_z and the Eq. 9 fit of the periodogram, as
    rows (D, ξ⊥, ξ∥, D_err); and the Eq. 8 fit of the generator's expected C_z."""
    d, xp, xl = case
    dx = xl / 100
    k_max = math.floor(0.1 * (N - 1))
    hdc, psd = [], []
    for seed in SEEDS:
        z = rt.synthesize_profile(d, xp, xl, N, dx, rows=ROWS, seed=seed, model=model)
        f = rt.fit_self_affine(rt.height_difference_correlation(z, dx, max_lag=k_max * dx))
        hdc.append((f.D, f.xi_perp, f.xi_par, f.D_err))
        g = rt.fit_self_affine_psd(periodogram(z, dx))
        psd.append((g.D, g.xi_perp, g.xi_par, g.D_err))
    e = rt.fit_self_affine(expected_hdc(d, xp, xl, N, dx, model, k_max))
    return {
        "hdc": np.array(hdc),
        "psd": np.array(psd),
        "expected": np.array([e.D, e.xi_perp, e.xi_par]),
    }


def offsets(fits: NDArray[np.float64], ref: NDArray[np.float64]) -> NDArray[np.float64]:
    """(D − D_ref, ξ⊥/ξ⊥_ref − 1, ξ∥/ξ∥_ref − 1) per row."""
    return np.column_stack([fits[:, 0] - ref[0], fits[:, 1] / ref[1] - 1, fits[:, 2] / ref[2] - 1])


@pytest.mark.parametrize("case", CASES, ids=CASE_IDS)
def test_psd_fit_recovers_eq9_tracks(case):
    r = track_fits(case, "eq9")
    off = offsets(r["psd"], np.array(case))
    print(f"\nEq. 9 fit on eq9 tracks {case}: max |ΔD|, |Δξ⊥|/ξ⊥, |Δξ∥|/ξ∥ =", abs(off).max(0))
    # Measured over 8 seeds × 4 rows × 2¹⁶ (ξ∥ = 100 dx): |ΔD| ≤ 0.004, ξ⊥ ≤ 1.4 %,
    # ξ∥ ≤ 3.3 % (sd 0.002, 0.6 %, 1.5 %; mean bias of ξ∥ −1 % from the low-frequency bins).
    # Tolerances ≈ 5 sd: a real error in the fit or the generator is far larger.
    assert np.all(abs(off[:, 0]) < 0.01)
    assert np.all(abs(off[:, 1]) < 0.04)
    assert np.all(abs(off[:, 2]) < 0.08)


@pytest.mark.parametrize("case", CASES, ids=CASE_IDS)
def test_eq8_fit_of_eq8_tracks_matches_the_fit_of_their_expected_cz(case):
    d, xp, xl = case
    r = track_fits(case, "eq8")
    e = r["expected"]
    stat = offsets(r["hdc"], e)
    print(f"\nEq. 8 fit on eq8 tracks {case}: expected-C_z fit bias D {e[0] - d:+.4f}, "
          f"ξ⊥ {e[1] / xp - 1:+.4f}, ξ∥ {e[2] / xl - 1:+.4f}; seeds vs expected: max",
          abs(stat).max(0))  # fmt: skip
    # Statistical part (tracks vs their expectation), measured max over 8 seeds: |ΔD| ≤ 0.009,
    # ξ⊥ ≤ 5 %, ξ∥ ≤ 6 % (sd 0.005, 2.5 %, 2.5 %): tolerances ≈ 4–5 sd.
    assert np.all(abs(stat[:, 0]) < 0.025)
    assert np.all(abs(stat[:, 1]) < 0.12)
    assert np.all(abs(stat[:, 2]) < 0.12)
    # Systematic part (the smooth bend of a stationary C_z fitted by Eq. 8's corner), measured:
    # ξ⊥ within 0.4 %; D too large by +0.037 (D = 2.5) … +0.144 (D = 2.1); ξ∥ too large by
    # 28 % … 130 %. The bound checks the direction and the size: a wrong generator constant
    # (e.g. f_c off by 2π) or a fit error would leave it.
    assert e[1] == pytest.approx(xp, rel=0.01)
    assert 0.0 < e[0] - d < 0.16
    assert 1.1 < e[2] / xl < 2.5
    # Bias grows as D → 2 (H → 1: C_z ∝ λ^(2H) − κλ² converges slowly to its power law).
    assert (e[0] - d) < 0.2 * (3 - d)


def test_eq8_bias_grows_towards_d_2():
    biases = [track_fits(c, "eq8")["expected"][0] - c[0] for c in CASES if c[1] == 1e-3]
    assert all(a > b for a, b in zip(biases[:-1], biases[1:], strict=True)), biases


@pytest.mark.parametrize("case", CASES, ids=CASE_IDS)
def test_eq8_fit_of_eq9_tracks_overestimates_d_and_underestimates_xi_par(case):
    """The cross-case of docs/model.md: the C_z of an Eq. 9 spectrum bends smoothly into a plateau
    that lies above ξ⊥² (the plateau k adds (3 − D) ξ⊥² to the variance)."""
    d, xp, xl = case
    r = track_fits(case, "eq9")
    e = r["expected"]
    off = offsets(r["hdc"], np.array(case))
    print(f"\nEq. 8 fit on eq9 tracks {case}: D {off[:, 0].mean():+.4f} (expected C_z "
          f"{e[0] - d:+.4f}), ξ⊥ ×{1 + off[:, 1].mean():.3f} (expected ×{e[1] / xp:.3f}), "
          f"ξ∥ ×{1 + off[:, 2].mean():.3f} (expected ×{e[2] / xl:.3f})")  # fmt: skip
    # Direction on every seed: D too large, ξ∥ too small (docs/model.md: "about 4×").
    assert np.all(off[:, 0] > 0.05)  # measured minimum +0.071 (D = 2.5)
    assert np.all(r["hdc"][:, 2] < xl / 2.5)
    # ξ⊥ too large: the C_z plateau is 2·variance = ξ⊥² (1 + 2(3 − D)) on a long track.
    plateau = xp * math.sqrt(1 + 2 * (3 - d))
    assert e[1] == pytest.approx(plateau, rel=0.02)
    # And every seed agrees with the fit of the expected C_z (statistical tolerance as in the
    # eq8 test: measured max |ΔD| 0.016, ξ⊥ 1.3 %, ξ∥ 4.8 %).
    stat = offsets(r["hdc"], e)
    assert np.all(abs(stat[:, 0]) < 0.03)
    assert np.all(abs(stat[:, 1]) < 0.05)
    assert np.all(abs(stat[:, 2]) < 0.12)


@pytest.mark.parametrize("case", [CASES[0], BLUNT, CASES[-1]], ids=["D2.1", "blunt", "D2.5"])
def test_psd_fit_of_eq8_tracks_reads_the_eq8_corner(case):
    """The Eq. 9 fit of an eq8 spectrum (same shape, corner f_c, level A) returns D exactly,
    f_min = f_c and k = A, hence ξ∥ = 1/f_c and ξ⊥ = sqrt(A f_c/(3 − D)) = ξ⊥/sqrt(2H + 1)."""
    d, xp, xl = case
    a, fc = _core.synth_corner(d, xp, xl, "eq8")
    r = track_fits(case, "eq8")["psd"]
    h = 3 - d
    # Tolerances as in the eq9 recovery (the corner here is at m = N dx f_c ≈ 118, fewer
    # plateau bins: ξ measured within 6 %).
    assert np.all(abs(r[:, 0] - d) < 0.01)
    assert np.all(abs(r[:, 2] * fc - 1) < 0.12)
    assert np.all(abs(r[:, 1] / (xp / math.sqrt(2 * h + 1)) - 1) < 0.08)
    assert a * fc == pytest.approx(xp**2 * h / (2 * h + 1), rel=1e-12)


def test_standard_errors_are_of_the_order_of_the_scatter_of_d():
    """D_err (Gauss–Newton) against the scatter over 8 independent tracks: the misfit of the
    corner inflates s², so D_err is not far below the scatter here (measured ratio sd/D_err
    0.3–1.3); ξ⊥_err is a strong lower bound (ratio 3–6 on eq8 tracks)."""
    for case in CASES:
        r = track_fits(case, "eq8")["hdc"]
        ratio = r[:, 0].std(ddof=1) / r[:, 3].mean()
        assert 0.2 < ratio < 2.0, (case, ratio)


# --- the SelfAffine result ------------------------------------------------------------------


def test_self_affine_properties_and_models():
    s = rt.SelfAffine.from_descriptors(*BLUNT)
    d, xp, xl = BLUNT
    assert s.hurst == pytest.approx(0.65)
    assert s.sigma == pytest.approx(xp / math.sqrt(2))
    assert s.topothesy == pytest.approx((3 - d) * xp**2 * xl)
    assert s.f_min == pytest.approx(1 / xl)
    assert (s.D_err, s.xi_perp_err, s.xi_par_err, s.method) == (0.0, 0.0, 0.0, "given")
    lag = np.array([0.0, xl / 10, xl * (1 - 1e-12), xl, 10 * xl])
    np.testing.assert_allclose(s.hdc(lag), eq8(d, xp, xl, lag), rtol=1e-12)
    assert np.isnan(s.hdc(np.nan)) and np.isnan(s.psd(np.nan))
    f = np.array([0.0, 0.5 / xl, 1 / xl, 10 / xl])
    k = s.topothesy
    np.testing.assert_allclose(s.psd(f), [k, k, k, k * 10 ** (2 * d - 7)], rtol=1e-12)
    assert s.hdc(np.ones((2, 3)) * xl).shape == (2, 3)
    # Eq. 9's power-law part carries Eq. 8's variance ξ⊥²/2: k f_min/(β − 1) = ξ⊥²/2.
    assert k * s.f_min / (7 - 2 * d - 1) == pytest.approx(xp**2 / 2)
    # The Python formula of Eq. 9 is the Rust generator's "eq9" spectrum.
    n, dx = 4096, xl / 50
    fm = np.arange(n // 2 + 1) / (n * dx)
    np.testing.assert_allclose(
        _core.synth_psd(d, xp, xl, n, dx, "eq9")[1:], s.psd(fm[1:]), rtol=1e-12
    )
    with pytest.raises(InvalidParameterError):
        s.hdc(-1.0)
    with pytest.raises(InvalidParameterError):
        s.psd([1.0, -1.0])


@pytest.mark.parametrize(
    "args",
    [(2.0, 1e-3, 1e-3), (3.0, 1e-3, 1e-3), (math.nan, 1e-3, 1e-3), (2.5, 0.0, 1e-3),
     (2.5, 1e-3, -1.0), (2.5, math.inf, 1e-3), (2.5, 1e-3, math.nan), ("2.5", 1e-3, 1e-3)],
)  # fmt: skip
def test_self_affine_rejects_descriptors_outside_their_domain(args):
    with pytest.raises(InvalidParameterError):
        rt.SelfAffine.from_descriptors(*args)
    with pytest.raises(InvalidParameterError):
        rt.SelfAffine(*args)


def test_self_affine_is_frozen():
    s = rt.SelfAffine.from_descriptors(*BLUNT)
    with pytest.raises(AttributeError):
        s.D = 2.4  # type: ignore[misc]


# --- bad input -----------------------------------------------------------------------------


def test_constant_profile_raises_insufficient_data():
    for c in (0.0, 0.1, 123.456):
        h = rt.height_difference_correlation(np.full(5000, c), 1e-4)
        with pytest.raises(InsufficientDataError, match="no roughness"):
            rt.fit_self_affine(h)


def test_all_nan_profile_raises_invalid_data():
    with pytest.raises(InvalidDataError):
        rt.fit_self_affine(rt.height_difference_correlation(np.full(100, np.nan), 1e-4))
    k = np.arange(1, 100)
    h = rt.HeightDifferenceCorrelation(
        lag=k * 1e-4, cz=np.full(99, np.nan), count=np.zeros(99, np.int64), dx=1e-4
    )
    with pytest.raises(InsufficientDataError):
        rt.fit_self_affine(h)


def test_pure_power_law_has_no_plateau_and_names_the_range():
    dx, n = 1e-4, 10_000
    k = np.arange(1, n)
    h = rt.HeightDifferenceCorrelation(
        lag=k * dx, cz=(k * dx) ** 1.3, count=(n - k).astype(np.int64), dx=dx
    )
    with pytest.raises(InsufficientDataError, match=r"no plateau.*3\.0000e-4\.\.9\.9900e-2 m"):
        rt.fit_self_affine(h)
    s = Spectrum(np.arange(1000) * 1.0, np.r_[1.0, np.arange(1, 1000) ** -2.5])
    with pytest.raises(InsufficientDataError, match="no plateau"):
        rt.fit_self_affine_psd(s)


def test_white_noise_has_no_power_law():
    z = np.random.default_rng(1).standard_normal((4, 20_000)) * 1e-3
    with pytest.raises(InsufficientDataError, match="D is not determined"):
        rt.fit_self_affine(rt.height_difference_correlation(z, 1e-4))
    with pytest.raises(InsufficientDataError, match="D is not determined"):
        rt.fit_self_affine_psd(periodogram(z, 1e-4))


def test_slopes_outside_the_self_affine_domain_are_refused():
    # C_z ∝ λ^2.4 below a plateau: 6 − 2D = 2.4 gives D = 1.8 (smoother than differentiable);
    # a decreasing C_z gives D > 3. Neither is a self-affine descriptor.
    dx, n = 1e-4, 10_000
    k = np.arange(1, n)
    lag = k * dx
    for cz in (np.minimum(lag / 0.01, 1.0) ** 2.4, np.maximum(lag / 0.01, 1.0) ** -0.5):
        h = rt.HeightDifferenceCorrelation(
            lag=lag, cz=1e-6 * cz, count=(n - k).astype(np.int64), dx=dx
        )
        with pytest.raises(InsufficientDataError, match=r"outside \(2, 3\)|no plateau"):
            rt.fit_self_affine(h)


def test_too_short_or_empty_ranges_are_insufficient():
    z = rt.synthesize_profile(*BLUNT, 20, 4.2e-5, seed=1)
    with pytest.raises(InsufficientDataError, match="too short"):
        rt.fit_self_affine(rt.height_difference_correlation(z, 4.2e-5))
    z = rt.synthesize_profile(*BLUNT, 5000, 4.2e-5, seed=1)
    h = rt.height_difference_correlation(z, 4.2e-5)
    with pytest.raises(InsufficientDataError, match="lag range"):
        rt.fit_self_affine(h, lag_range=(1.0, 2.0))
    with pytest.raises(InsufficientDataError, match="usable"):
        rt.fit_self_affine(h, lag_range=(3 * 4.2e-5, 5 * 4.2e-5))


@pytest.mark.parametrize(
    "bad", [(0.0, 1.0), (2.0, 1.0), (1.0, 1.0), (-1.0, 1.0), (1.0, math.inf), (1.0,), "ab", 3.0]
)
def test_bad_ranges_raise_invalid_parameter(bad):
    z = rt.synthesize_profile(*BLUNT, 5000, 4.2e-5, seed=1)
    with pytest.raises(InvalidParameterError):
        rt.fit_self_affine(rt.height_difference_correlation(z, 4.2e-5), lag_range=bad)
    with pytest.raises(InvalidParameterError):
        rt.fit_self_affine_psd(periodogram(z, 4.2e-5), f_range=bad)


def test_malformed_inputs_raise():
    with pytest.raises(TypeError):
        rt.fit_self_affine(np.zeros(10))
    with pytest.raises(TypeError):
        rt.fit_self_affine_psd(np.zeros(10))
    k = np.arange(1, 50)
    good = {"lag": k * 1e-4, "cz": (k * 1e-4) ** 1.2, "count": 100 - k, "dx": 1e-4}
    for field, value in [
        ("count", -np.ones(49, np.int64)),
        ("count", np.ones(49)),  # not integers
        ("lag", k[::-1] * 1e-4),  # not increasing
        ("cz", -np.ones(49)),
        ("cz", np.full(49, np.inf)),
    ]:
        h = rt.HeightDifferenceCorrelation(**{**good, field: value})
        with pytest.raises(InvalidDataError):
            rt.fit_self_affine(h)
    f = np.arange(100.0)
    with pytest.raises(InvalidDataError):
        rt.fit_self_affine_psd(Spectrum(f[::-1], np.ones(100)))
    with pytest.raises(InvalidDataError):
        rt.fit_self_affine_psd(Spectrum(f, -np.ones(100)))
    with pytest.raises(InvalidDataError):
        rt.fit_self_affine_psd(Spectrum(f, np.ones(99)))
    with pytest.raises(InvalidParameterError):
        rt.fit_self_affine(rt.HeightDifferenceCorrelation(**{**good, "dx": 0.0}))


def test_errors_are_value_errors():
    for cls in (InsufficientDataError, InvalidDataError, InvalidParameterError):
        assert issubclass(cls, ValueError)
