"""Spectral synthesis of self-affine tracks: spectra, statistics, streams and bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest
import rubbertrac_rs as rt
from hypothesis import given
from hypothesis import strategies as st
from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidParameterError
from scipy import integrate, special

BLUNT = (2.35, 1.18e-3, 4.2e-3)


# --- NumPy / SciPy references -------------------------------------------------------------


def c_beta_closed(beta: float) -> float:
    """c_β = π / (2 Γ(β) sin(π(β − 1)/2))."""
    return math.pi / (2 * special.gamma(beta) * math.sin(math.pi * (beta - 1) / 2))


def c_beta_quad(beta: float) -> float:
    """c_β = ∫₀^∞ u^(−β)(1 − cos u) du by quadrature: on [0, 1] as u^(2−β)·g(u) with the
    smooth g = (1 − cos u)/u² = 2 sin²(u/2)/u² (QAWS for the algebraic end point), the tail as
    ∫₁^∞ u^(−β) du − ∫₁^∞ u^(−β) cos u du (QAWF for the oscillatory part)."""

    def g(u: float) -> float:
        return 0.5 if u == 0 else 2 * math.sin(u / 2) ** 2 / u**2

    head = integrate.quad(g, 0, 1, weight="alg", wvar=(2 - beta, 0))[0]
    osc = integrate.quad(lambda u: u**-beta, 1, np.inf, weight="cos", wvar=1.0)[0]
    return head + 1 / (beta - 1) - osc


def model_psd(d, xp, xl, f, model):
    """The two synthesis spectra, written from their definitions (Eq. 9; Eq. 8 asymptotes)."""
    f = np.asarray(f, dtype=float)
    if model == "eq9":
        level, corner = (3 - d) * xp**2 * xl, 1 / xl
    else:
        h = 3 - d
        corner = ((2 * h + 1) / (2 * h * c_beta_closed(2 * h + 1))) ** (1 / (2 * h)) / (
            2 * math.pi * xl
        )
        level = xp**2 * h / ((2 * h + 1) * corner)
    with np.errstate(divide="ignore"):
        return np.where(f <= corner, level, level * (f / corner) ** (2 * d - 7))


def eq8_model_cz(d, xp, xl, lam):
    """C_z(λ) = 2∫S(f)(1 − cos 2πfλ) df of the continuous "eq8" spectrum, by quadrature.

    With v = f/f_c and ω = 2πλf_c:
    C_z = 2 A f_c [1 − sin ω/ω + 1/(β − 1) − ∫₁^∞ v^(−β) cos(ωv) dv].
    """
    a, fc = _core.synth_corner(d, xp, xl, "eq8")
    beta = 7 - 2 * d
    w = 2 * math.pi * lam * fc
    osc = integrate.quad(lambda v: v**-beta, 1, np.inf, weight="cos", wvar=w)[0]
    return 2 * a * fc * (1 - math.sin(w) / w + 1 / (beta - 1) - osc)


def expected_cz(s, n, dx, k):
    """E[C_z(k dx)] = 2 Σ_m S_m Δf (1 − cos 2πmk/n), summed directly."""
    m = np.arange(s.size)
    df = 1 / (n * dx)
    return np.array([2 * np.sum(s * df * (1 - np.cos(2 * np.pi * m * kk / n))) for kk in k])


def periodogram_rows(z, dx):
    """Per-row one-sided periodogram S_m = 2|Z_m|² dx/n (0 < m < n/2), |Z|² dx/n at n/2."""
    n = z.shape[-1]
    s = 2 * np.abs(np.fft.rfft(z, axis=-1)) ** 2 * dx / n
    s[..., 0] /= 2
    if n % 2 == 0:
        s[..., -1] /= 2
    return s


# --- shape, streams, mean ------------------------------------------------------------------


@pytest.mark.parametrize("n", [2, 3, 1000, 1001])
def test_shape_is_n_for_one_row_and_rows_by_n_for_a_scan(n):
    one = rt.synthesize_profile(*BLUNT, n, 4.2e-5, seed=1)
    scan = rt.synthesize_profile(*BLUNT, n, 4.2e-5, rows=3, seed=1)
    assert one.shape == (n,) and scan.shape == (3, n)
    assert one.dtype == np.float64 and scan.dtype == np.float64
    assert np.all(np.isfinite(scan))


def test_seed_reproducible_and_seeds_and_rows_differ():
    a = rt.synthesize_profile(*BLUNT, 4096, 4.2e-5, rows=4, seed=123)
    b = rt.synthesize_profile(*BLUNT, 4096, 4.2e-5, rows=4, seed=123)
    c = rt.synthesize_profile(*BLUNT, 4096, 4.2e-5, rows=4, seed=124)
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)
    assert all(not np.allclose(a[i], a[j]) for i in range(4) for j in range(i))
    # Row 0 of a scan is the single profile of the same seed (row r = stream advanced r jumps).
    np.testing.assert_array_equal(a[0], rt.synthesize_profile(*BLUNT, 4096, 4.2e-5, seed=123))
    # seed=None draws from the OS: two calls differ.
    assert not np.allclose(
        rt.synthesize_profile(*BLUNT, 256, 4.2e-5), rt.synthesize_profile(*BLUNT, 256, 4.2e-5)
    )
    # Seeds up to 2⁶⁴ − 1, NumPy integers accepted.
    rt.synthesize_profile(*BLUNT, 16, 4.2e-5, seed=2**64 - 1)
    rt.synthesize_profile(*BLUNT, 16, 4.2e-5, seed=np.uint64(7))


def test_result_does_not_depend_on_the_thread_count():
    try:
        rt.set_num_threads(1)
        one = rt.synthesize_profile(*BLUNT, 2048, 4.2e-5, rows=16, seed=5, model="eq9")
        rt.set_num_threads(3)
        three = rt.synthesize_profile(*BLUNT, 2048, 4.2e-5, rows=16, seed=5, model="eq9")
    finally:
        rt.set_num_threads(0)
    np.testing.assert_array_equal(one, three)


@pytest.mark.parametrize("model", ["eq8", "eq9"])
def test_every_row_has_zero_mean(model):
    z = rt.synthesize_profile(*BLUNT, 10_001, 4.2e-5, rows=5, seed=2, model=model)
    # X_0 = 0 exactly: the mean is rounding only (~1e-16 of the rms).
    assert np.all(np.abs(z.mean(axis=1)) < 1e-12 * z.std(axis=1))


# --- the spectra -----------------------------------------------------------------------------


@pytest.mark.parametrize("beta", [1.1, 1.5, 2.0, 2.3, 2.7, 2.9])
def test_c_beta_closed_form_matches_quadrature(beta):
    # quad's absolute accuracy is ~1e-10 here; the closed form is exact.
    assert c_beta_closed(beta) == pytest.approx(c_beta_quad(beta), rel=1e-7)


@pytest.mark.parametrize("model", ["eq8", "eq9"])
@pytest.mark.parametrize("n", [4096, 4097])
def test_discrete_psd_is_the_model_at_the_fft_frequencies(model, n):
    for d, xp, xl in [BLUNT, (2.05, 1e-3, 1e-2), (2.95, 2e-4, 3e-3)]:
        dx = xl / 60
        s = _core.synth_psd(d, xp, xl, n, dx, model)
        f = np.arange(n // 2 + 1) / (n * dx)
        assert s.size == n // 2 + 1 and s[0] == 0.0
        np.testing.assert_allclose(s[1:], model_psd(d, xp, xl, f[1:], model), rtol=1e-12)


def test_eq8_corner_is_near_0_18_over_xi_par_at_the_blunt_asphalt():
    a, fc = _core.synth_corner(*BLUNT, "eq8")
    assert fc * BLUNT[2] == pytest.approx(0.18, abs=0.005)
    h = 3 - BLUNT[0]
    # Variance A f_c β/(β − 1) = ξ⊥²/2.
    assert a * fc * (2 * h + 1) / (2 * h) == pytest.approx(BLUNT[1] ** 2 / 2, rel=1e-12)


@pytest.mark.parametrize("d", [2.1, 2.35, 2.6, 2.9])
def test_eq8_model_has_the_two_asymptotes_of_eq8(d):
    xp, xl = 1e-3, 4e-3
    a, fc = _core.synth_corner(d, xp, xl, "eq8")
    h, beta = 3 - d, 7 - 2 * d
    # Small λ: C_z = P(λ) − Δ₂(λ) + O(λ⁴) with the power law P = ξ⊥² (λ/ξ∥)^(2H) and the λ²
    # term of the flat part, Δ₂ = 4π²λ² A f_c³ (1/(3 − β) − 1/3). At λ f_c = 1e-4 the O(λ⁴)
    # remainder is ~1e-8 relative; quad is good to ~1e-9.
    for lam in (1e-5 / fc, 1e-4 / fc):
        power = xp**2 * (lam / xl) ** (2 * h)
        delta2 = 4 * math.pi**2 * lam**2 * a * fc**3 * (1 / (3 - beta) - 1 / 3)
        assert eq8_model_cz(d, xp, xl, lam) + delta2 == pytest.approx(power, rel=1e-6)
    # Large λ: the plateau ξ⊥²; the remainder decays like sin(ω)/ω, ≤ 1e-4 at ω ≥ 2π·1e4.
    for lam in (1e4 / fc, 3.3e4 / fc):
        assert eq8_model_cz(d, xp, xl, lam) == pytest.approx(xp**2, rel=2e-4)


@pytest.mark.parametrize("d", [2.1, 2.35, 2.5])
def test_eq9_variance_exceeds_eq8_by_the_plateau(d):
    xp, xl = 1e-3, 4.2e-3
    n, dx = 2**20, xl / 100  # L = 10⁴ ξ∥: the band below 1/L carries < 1e-4 of the variance
    df, f_nyq = 1 / (n * dx), 1 / (2 * dx)
    h = 3 - d
    var9 = _core.synth_psd(d, xp, xl, n, dx, "eq9").sum() * df
    var8 = _core.synth_psd(d, xp, xl, n, dx, "eq8").sum() * df
    a, fc = _core.synth_corner(d, xp, xl, "eq8")
    # On an infinite band: ξ⊥²/2 + (3 − D)ξ⊥² (eq9: power-law part + plateau k f_min) and ξ⊥²/2
    # (eq8). The band stops at the Nyquist frequency: the power-law part above it,
    # ∫_{f_N}^∞ level (f/corner)^(−β) df = level·corner/(β − 1)·(corner/f_N)^(2H), is missing.
    # What is left is a Riemann sum of a step and a power law at Δf ≪ corner: ≤ 1e-3 relative.
    tail9 = xp**2 / 2 * (1 / (xl * f_nyq)) ** (2 * h)
    tail8 = a * fc / (2 * h) * (fc / f_nyq) ** (2 * h)
    assert var9 == pytest.approx(xp**2 * (0.5 + 3 - d) - tail9, rel=1e-3)
    assert var8 == pytest.approx(xp**2 / 2 - tail8, rel=1e-3)


# --- statistics of synthesised tracks ---------------------------------------------------------


@pytest.mark.parametrize("model", ["eq8", "eq9"])
def test_periodogram_of_tracks_averages_to_the_discrete_psd(model):
    d, xp, xl = BLUNT
    n, dx, rows = 4096, xl / 50, 64
    z = rt.synthesize_profile(d, xp, xl, n, dx, rows=rows, seed=11, model=model)
    s = _core.synth_psd(d, xp, xl, n, dx, model)
    ratio = periodogram_rows(z, dx)[:, 1:] / s[1:]  # rows × 2048, each ~ Exp(1) (χ²₁ at n/2)
    # Means of 64 × ~680 unit-mean, unit-variance ratios per band: sd ≈ 0.005, tolerance 5 sd.
    for band in np.array_split(ratio, 3, axis=1):
        assert band.mean() == pytest.approx(1.0, abs=0.025)
    # Exponential scatter: variance 1 (a wrong amplitude split between Re and Im changes it).
    assert ratio[:, :-1].var() == pytest.approx(1.0, abs=0.05)
    assert ratio[:, -1].mean() == pytest.approx(1.0, abs=0.5)  # Nyquist: 64 χ²₁ values


@pytest.mark.parametrize("model", ["eq8", "eq9"])
def test_measured_cz_agrees_with_its_exact_expectation(model):
    d, xp, xl = BLUNT
    n, dx, rows, seeds = 2**14, xl / 50, 4, 16
    k = np.unique(np.rint(np.geomspace(1, n // 10, 30)).astype(np.int64))
    per_seed = np.array(
        [
            rt.height_difference_correlation(
                rt.synthesize_profile(d, xp, xl, n, dx, rows=rows, seed=s, model=model),
                dx,
                lags=k * dx,
            ).cz
            for s in range(seeds)
        ]
    )
    exp = expected_cz(_core.synth_psd(d, xp, xl, n, dx, model), n, dx, k)
    mean, sem = per_seed.mean(axis=0), per_seed.std(axis=0, ddof=1) / math.sqrt(seeds)
    # The 16 seeds are independent estimates: their mean lies within 5 standard errors of the
    # exact expectation at every lag (fixed seeds, so the test is deterministic); the standard
    # error itself is 0.3–3 % of C_z here, so a wrong variance or corner would stand out.
    assert np.all(np.abs(mean - exp) < 5 * sem), np.abs(mean - exp) / sem
    assert np.all(sem / exp < 0.05)


# --- bad input ---------------------------------------------------------------------------------


@given(d=st.one_of(st.floats(max_value=2.0), st.floats(min_value=3.0), st.just(math.nan)))
def test_fractal_dimension_outside_2_3_is_refused(d):
    with pytest.raises(InvalidParameterError):
        rt.synthesize_profile(d, 1e-3, 4e-3, 64, 4e-5)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"xi_perp": 0.0},
        {"xi_perp": -1e-3},
        {"xi_perp": math.nan},
        {"xi_par": 0.0},
        {"xi_par": math.inf},
        {"dx": 0.0},
        {"dx": -1e-5},
        {"dx": math.nan},
        {"n": 1},
        {"n": 0},
        {"n": 10.5},
        {"rows": 0},
        {"seed": -1},
        {"seed": 2**64},
        {"seed": 1.5},
        {"seed": "7"},
        {"model": "eq10"},
        {"D": "2.5"},
    ],
)
def test_bad_parameters_raise_invalid_parameter(kwargs):
    args = {"D": 2.35, "xi_perp": 1e-3, "xi_par": 4e-3, "n": 64, "dx": 4e-5, **kwargs}
    with pytest.raises(InvalidParameterError):
        rt.synthesize_profile(**args)
    assert issubclass(InvalidParameterError, ValueError)
