"""The brush tire model (docs/model.md §5–6, Sect. 4): closed forms, references, invariants.

References are in ``tests/reference.py``: the breakaway point by ``scipy.optimize.brentq``
(in ln(α_a/α_s), independent of our Newton iteration in ln α) and the force by
``scipy.special.betainc``. Tolerances: μ and the shares to 1e-12 relative (both sides are
accurate to ~1e-15·|ln α|; the margin covers |ln α| up to ~100), closed forms of Eqs. 30–40
to 1e-13, the general-law path to 1e-10 (its quadrature and root refinement are at rounding
for a power law; measured 2e-15).
"""

from __future__ import annotations

import doctest
import math

import numpy as np
import pytest
import rubbertrac_rs as rt
import rubbertrac_rs.tire._brush
import rubbertrac_rs.tire._general
from hypothesis import given
from hypothesis import strategies as st
from reference import brush_breakaway_brentq, brush_curve_numpy, brush_mu_ratio
from scipy.optimize import minimize_scalar
from scipy.special import beta, betainc, hyp2f1

GEOM = (4000.0, 0.15, 0.2, 3e7)  # F_z = 4 kN, l = 15 cm, w = 20 cm, k_x = 3e7 N/m³


def tire(n: float, gamma: float = 1.2, mu0: float = 1.0) -> rt.BrushTire:
    return rt.BrushTire(*GEOM, mu0=mu0, mu_s=gamma * mu0, n=n)


def reference_curve(t: rt.BrushTire, slip: float) -> tuple[float, float, float]:
    """(μ, α_a, α_s) from brentq + betainc."""
    sac = t.critical_adhesional_slip
    if slip >= 1.0:
        ra, ln_ra = math.inf, math.inf
    elif slip <= 0.0:
        ra, ln_ra = 0.0, -math.inf
    else:
        ra = slip / (1.0 - slip) / sac
        ln_ra = math.log(ra)
    aa, as_ = brush_breakaway_brentq(t.n, ln_ra)
    return t.mu0 * brush_mu_ratio(t.n, t.gamma, ra, aa, as_), aa, as_


def close(a: float, b: float, rtol: float, atol: float = 0.0) -> bool:
    return abs(a - b) <= rtol * abs(b) + atol


# ------------------------------------------------------------------------------------------
# Derived quantities (Eqs. 25, 29, 31, 36)
# ------------------------------------------------------------------------------------------


def test_derived_quantities_are_eqs_25_29_31_36() -> None:
    t = tire(0.2, gamma=1.3)
    fz, length, w, kx = GEOM
    assert t.p_m == pytest.approx(3 * fz / (2 * w * length), rel=1e-15)
    assert t.C_s == pytest.approx(w * length**2 * kx / 2, rel=1e-15)
    assert t.critical_adhesional_slip == pytest.approx(3 * 1.3 * fz / t.C_s, rel=1e-15)
    assert t.critical_slip == pytest.approx(t.S_aC / (1 + t.S_aC), rel=1e-15)
    assert (t.peak_pressure, t.slip_stiffness, t.S_C) == (t.p_m, t.C_s, t.critical_slip)
    assert t.gamma == pytest.approx(1.3)


# ------------------------------------------------------------------------------------------
# Closed forms
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("gamma", [0.8, 1.0, 1.8, 3.0])
def test_n0_is_eq35_up_to_the_critical_slip_and_mu0_beyond(gamma: float) -> None:
    t = tire(0.0, gamma, mu0=0.9)
    sac = t.critical_adhesional_slip
    alpha_s = np.linspace(0.0, 1.0, 501)
    slip = alpha_s * sac / (1 + alpha_s * sac)  # Eq. 30: α_s = S_a/S*_aC
    c = t.curve(slip)
    g = gamma
    f1 = 3 * g * (alpha_s - (2 - 1 / g) * alpha_s**2 + (1 - 2 / (3 * g)) * alpha_s**3)
    np.testing.assert_allclose(c.mu, 0.9 * f1, rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(c.sliding_ratio, alpha_s, rtol=1e-13, atol=1e-16)
    np.testing.assert_allclose(rt.f1(alpha_s, g), f1, rtol=1e-14, atol=1e-16)
    beyond = t.curve(np.linspace(t.critical_slip * (1 + 1e-12), 1.0, 50))
    np.testing.assert_allclose(beyond.mu, 0.9, rtol=1e-14)
    assert np.all(beyond.adhesion_ratio == 0.0) and np.all(beyond.sliding_ratio == 1.0)


def test_n0_slides_fully_exactly_at_the_critical_slip() -> None:
    t = tire(0.0, 1.5)
    sc = t.critical_slip
    below = t.curve([sc * (1 - 1e-9)])
    assert 0 < below.adhesion_ratio[0] < 1e-8
    assert t.curve([sc * (1 + 1e-13)]).adhesion_ratio[0] == 0.0
    assert t.peak().critical_slip == sc


@pytest.mark.parametrize("gamma", [1.05, 1.3, 1.8, 2.5])
def test_n0_peak_is_eqs_38_to_40(gamma: float) -> None:
    t = tire(0.0, gamma, mu0=0.8)
    p = t.peak()
    smax = gamma / (3 * gamma - 2)  # Eq. 38
    sac = t.critical_adhesional_slip
    assert p.interior
    assert p.sliding_ratio == pytest.approx(smax, rel=1e-14)
    assert p.slip == pytest.approx(sac * smax / (1 + sac * smax), rel=1e-14)  # Eq. 39
    assert p.mu == pytest.approx(0.8 * (4 * gamma - 3) / (3 - 2 / gamma) ** 2, rel=1e-14)  # Eq. 40
    assert p.force == pytest.approx(p.mu * GEOM[0], rel=1e-15)


@pytest.mark.parametrize("gamma", [0.6, 1.0])
def test_n0_without_a_maximum_rises_to_mu0_at_the_critical_slip(gamma: float) -> None:
    t = tire(0.0, gamma)
    p = t.peak()
    assert not p.interior and p.slip == t.critical_slip and p.mu == t.mu0
    mu = t.curve(np.linspace(0, t.critical_slip, 400)).mu
    assert np.all(np.diff(mu) >= -1e-15)


def test_n_third_is_eq34() -> None:
    t = tire(1 / 3, 1.1)
    slip = np.concatenate([np.geomspace(1e-6, 0.5, 200), np.linspace(0.5, 0.999, 200)])
    c = t.curve(slip)
    r3 = 4.0 * (slip / (1 - slip) / t.critical_adhesional_slip) ** 3  # r = 4^(1/3) S_a/S*_aC
    q = r3 + 2.0
    alpha_a = 0.5 * q * (1 - np.sqrt(1 - 4 / q**2))  # Eq. 34 as printed (cancels for r → ∞)
    # the printed form cancels for r → 0 (q² − 4 from q ≈ 2) and r → ∞ (1 − √(1 − ε)):
    # compare where it keeps 9 digits
    ok = (r3 > 1e-4) & (r3 < 1e3)
    np.testing.assert_allclose(c.adhesion_ratio[ok], alpha_a[ok], rtol=1e-9)
    # and the quadratic Eq. 33 itself, at every slip
    a = c.adhesion_ratio
    np.testing.assert_allclose(a**2 - q * a + 1, 0.0, atol=1e-12 * q.max())


def test_published_f2_closed_properties() -> None:
    x = np.linspace(0.0, 1.0, 201)
    for g in (0.8, 1.0, 1.8):
        np.testing.assert_allclose(rt.f2_published(x, g, 0.0), rt.f1(x, g), rtol=1e-14, atol=1e-16)
        for n in (0.1, 1 / 3, 0.5, 0.9):
            assert rt.f2_published(0.0, g, n) == 0.0
    ratio = rt.f2_published(1.0, 1.0, 1 / 3) / rt.f2_published(1.0, 1.0, 0.0)
    assert round(float(ratio), 4) == 1.1088
    # the self-consistent model has the same locked-wheel value
    locked = tire(1 / 3, 1.0).curve(1.0).mu / tire(0.0, 1.0).curve(1.0).mu
    assert float(locked) == pytest.approx(float(ratio), rel=1e-14)


@given(
    x=st.floats(0.0, 1.0),
    g=st.floats(0.2, 5.0),
    n=st.floats(0.0, 0.99),
)
def test_f2_published_is_eq41_with_the_hypergeometric_function(
    x: float, g: float, n: float
) -> None:
    bracket = beta(2 - n, 2 - n) - (1 - x) ** (2 - n) / (2 - n) * hyp2f1(n - 1, 2 - n, 3 - n, 1 - x)
    want = 3 * g * (x * (1 - x) ** 2 + 4 ** (1 - n) / (2 * g) * bracket)
    got = float(rt.f2_published(x, g, n))
    # Eq. 41's bracket subtracts two numbers of size B(2 − n, 2 − n) ≈ 0.17, and SciPy's
    # hyp2f1 near z = 1 − α_s → 1 is good to ~1e-13 there: absolute 1e-12 (measured 2e-13)
    assert close(got, want, 1e-11, 1e-12)


def test_sliding_force_is_scipy_betainc_to_1e13() -> None:
    # with γ → 0 the stick term of f₂ vanishes and f₂ = (3/2) 4^(1−n) B(α_s; 2 − n, 2 − n)
    x = np.concatenate([np.geomspace(1e-30, 0.5, 300), np.linspace(0.5, 1.0, 301)])
    for n in (0.0, 0.01, 0.2, 1 / 3, 0.5, 0.77, 0.99):
        a = 2 - n
        got = rt.f2_published(x, 1e-300, n) / (1.5 * 4 ** (1 - n) * beta(a, a))
        np.testing.assert_allclose(got, betainc(a, a, x), rtol=1e-13, atol=0)


def test_initial_slope_is_the_slip_stiffness_eq37() -> None:
    for n in (0.0, 0.2, 1 / 3, 0.7):
        t = tire(n)
        s = np.array([1e-9, 1e-8])
        f = t.curve(s).force
        np.testing.assert_allclose(f / s, t.C_s, rtol=1e-6)


@pytest.mark.parametrize("n", [0.05, 0.2, 1 / 3, 0.5, 0.9])
def test_patch_never_slides_fully_before_locking_for_n_positive(n: float) -> None:
    t = tire(n)
    s = np.concatenate([np.geomspace(1e-12, 0.5, 50), 1 - np.geomspace(1e-12, 0.5, 50)])
    c = t.curve(s)
    assert np.all(c.adhesion_ratio > 0.0)
    assert np.all(np.diff(c.adhesion_ratio[np.argsort(s)]) <= 0.0)  # α_a falls with S
    assert t.curve(1.0).adhesion_ratio == 0.0
    assert t.peak().critical_slip is None


def test_adhesion_ratio_tends_to_one_as_slip_tends_to_zero() -> None:
    for n in (0.0, 0.2, 1 / 3, 0.8):
        c = tire(n).curve([0.0, 1e-12, 1e-8, 1e-4])
        assert c.adhesion_ratio[0] == 1.0 and c.sliding_ratio[0] == 0.0 and c.mu[0] == 0.0
        assert 1 - c.adhesion_ratio[1] < 1e-10
        # α_a rounds to 1 at tiny slips (α_s ~ S^(1/(1−n))); α_s keeps its digits
        assert np.all(np.diff(c.adhesion_ratio) <= 0)
        assert np.all(np.diff(c.sliding_ratio) > 0)


# ------------------------------------------------------------------------------------------
# Against the SciPy reference (brentq + betainc), random n, γ, slips incl. near 0 and 1
# ------------------------------------------------------------------------------------------

slips = st.one_of(
    st.floats(0.0, 1.0),
    st.floats(-30, -1).map(lambda e: 10.0**e),  # near 0
    st.floats(-15, -1).map(lambda e: 1.0 - 10.0**e),  # near 1
    st.sampled_from([0.0, 1.0, 0.5]),
)


@given(
    # n below 1e-6 puts the reference's root at |ln(α_a/α_s)| up to 1e308, beyond brentq: the
    # limit n → 0 (down to subnormal n) is checked against Eq. 30 below and in the Rust tests
    n=st.one_of(st.floats(1e-6, 0.98), st.sampled_from([0.0, 1 / 3, 1e-3, 0.98])),
    gamma=st.floats(0.5, 3.0),
    s=st.lists(slips, min_size=1, max_size=8),
)
def test_curve_matches_brentq_betainc_reference(n: float, gamma: float, s: list[float]) -> None:
    t = tire(n, gamma)
    c = t.curve(s)
    for i, slip in enumerate(s):
        mu, aa, as_ = reference_curve(t, slip)
        assert close(c.mu[i], mu, 1e-12, 1e-300), (slip, c.mu[i], mu)
        # α near 0: both underflow together; a share below 1e-280 is compared absolutely
        assert close(c.adhesion_ratio[i], aa, 1e-12, 1e-280), (slip, c.adhesion_ratio[i], aa)
        assert close(c.sliding_ratio[i], as_, 1e-12, 1e-280), (slip, c.sliding_ratio[i], as_)
        assert c.adhesional_slip[i] == (math.inf if slip == 1.0 else slip / (1 - slip))
        assert c.force[i] == pytest.approx(c.mu[i] * GEOM[0], rel=1e-15)


@pytest.mark.parametrize("n", [5e-324, 1e-300, 1e-12])
def test_vanishing_exponent_tends_to_the_amontons_curve(n: float) -> None:
    s = np.linspace(0.0, 1.0, 101)
    a, b = tire(n, 1.4).curve(s), tire(0.0, 1.4).curve(s)
    np.testing.assert_allclose(a.mu, b.mu, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(a.adhesion_ratio, b.adhesion_ratio, atol=1e-9)


@given(n=st.floats(0.01, 0.95), gamma=st.floats(0.5, 3.0))
def test_peak_is_the_numerical_maximum(n: float, gamma: float) -> None:
    t = tire(n, gamma)
    p = t.peak()

    def neg(s: float) -> float:
        return -reference_curve(t, s)[0]

    grid = np.linspace(0, 1, 401)
    vals = -np.array([neg(s) for s in grid])
    i = int(np.argmax(vals))
    if i in (0, grid.size - 1):
        best_s, best_mu = grid[i], vals[i]
    else:
        r = minimize_scalar(
            neg, bounds=(grid[i - 1], grid[i + 1]), method="bounded", options={"xatol": 1e-12}
        )
        best_s, best_mu = r.x, -r.fun
    assert p.mu >= best_mu - 1e-12
    assert p.mu == pytest.approx(best_mu, rel=1e-9)
    assert p.interior == (gamma * (2 - n) > 2)
    if p.interior:
        assert p.slip == pytest.approx(best_s, abs=1e-4)
    else:
        assert p.slip == 1.0
    assert float(t.curve(p.slip).mu) == pytest.approx(p.mu, rel=1e-13)


def test_vectorised_numpy_reference_agrees_too() -> None:
    # the benchmark's reference (benches/bench_tire.py) must compute the same numbers
    t = tire(0.2, 1.2)
    s = np.concatenate([[0.0, 1.0], np.random.default_rng(3).uniform(0, 1, 5000)])
    mu, aa = brush_curve_numpy(s, t.critical_adhesional_slip, 0.2, 1.2, 1.0)
    c = t.curve(s)
    np.testing.assert_allclose(c.mu, mu, rtol=1e-12)
    np.testing.assert_allclose(c.adhesion_ratio, aa, rtol=1e-11, atol=1e-300)


def test_results_do_not_depend_on_the_thread_count() -> None:
    t = tire(0.3, 1.4)
    s = np.random.default_rng(1).uniform(0, 1, 100_000)
    n0 = rt.get_num_threads()
    try:
        rt.set_num_threads(1)
        one = t.curve(s).mu
        rt.set_num_threads(2)
        two = t.curve(s).mu
    finally:
        rt.set_num_threads(n0)
    assert np.array_equal(one, two)


def test_curve_keeps_the_shape_of_slip() -> None:
    t = tire(0.2)
    c = t.curve(np.full((3, 4), 0.1))
    assert c.mu.shape == c.force.shape == c.slip.shape == (3, 4)
    assert t.curve(0.1).mu.shape == ()


# ------------------------------------------------------------------------------------------
# General local law
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("n", [0.0, 0.2, 1 / 3, 0.6])
def test_general_law_agrees_with_the_power_law_path(n: float) -> None:
    t = tire(n, 1.3, mu0=0.9)
    s = np.concatenate([[0.0, 1.0], np.geomspace(1e-6, 1e-2, 20), np.linspace(0.01, 0.999, 60)])
    ref = t.curve(s)
    pm = t.p_m
    laws = {
        "callable": {"mu": lambda p: 0.9 * (p / pm) ** -n},
        "table": {"mu": (np.geomspace(1e-4 * pm, pm, 30), 0.9 * np.geomspace(1e-4, 1, 30) ** -n)},
        "callable-of-v": {"mu": lambda p, v: 0.9 * (p / pm) ** -n + 0 * v, "vehicle_speed": 25.0},
    }
    for name, kw in laws.items():
        g = rt.GeneralBrushTire(*GEOM, mu_s=1.3 * 0.9, **kw)  # type: ignore[arg-type]
        c = g.curve(s)
        np.testing.assert_allclose(c.mu, ref.mu, rtol=1e-10, atol=1e-300, err_msg=name)
        np.testing.assert_allclose(c.adhesion_ratio, ref.adhesion_ratio, rtol=1e-9, err_msg=name)
        np.testing.assert_allclose(c.sliding_ratio, ref.sliding_ratio, rtol=1e-9, err_msg=name)
    g = rt.GeneralBrushTire(*GEOM, mu_s=1.3 * 0.9, **laws["table"])  # type: ignore[arg-type]
    assert (g.p_m, g.C_s) == pytest.approx((t.p_m, t.C_s), rel=1e-15)
    assert g.critical_adhesional_slip == pytest.approx(t.critical_adhesional_slip, rel=1e-14)
    assert g.critical_slip == pytest.approx(t.critical_slip, rel=1e-14)
    gp, tp = rt.GeneralBrushTire(*GEOM, mu_s=1.17, **laws["callable"]).peak(), t.peak()  # type: ignore[arg-type]
    assert gp.mu == pytest.approx(tp.mu, rel=1e-9)
    assert gp.slip == pytest.approx(tp.slip, abs=1e-5)


def test_velocity_dependent_law_is_the_power_law_at_each_slips_speed() -> None:
    # μ(p, v) = μ_0(v) (p/p_m)^(−n): at slip S it is BrushTire with μ_0 = μ_0(S v_x) and, by
    # the static_law reading, the same μ_s
    vx, n, mu_s = 30.0, 0.25, 1.2
    pm = tire(n).p_m

    def mu0(v: np.ndarray) -> np.ndarray:
        return 0.8 + 0.1 * np.log10(1 + v)

    g = rt.GeneralBrushTire(
        *GEOM, mu=lambda p, v: mu0(v) * (p / pm) ** -n, mu_s=mu_s, vehicle_speed=vx
    )
    s = np.linspace(0.0, 1.0, 41)
    c = g.curve(s)
    for i, slip in enumerate(s):
        m0 = float(mu0(np.array(slip * vx)))
        want = rt.BrushTire(*GEOM, mu0=m0, mu_s=mu_s, n=n).curve(slip).mu
        assert c.mu[i] == pytest.approx(float(want), rel=1e-10, abs=1e-300)
    # and the curve depends on the vehicle speed (Fig. 2): faster, higher μ beyond the peak
    fast = rt.GeneralBrushTire(
        *GEOM, mu=lambda p, v: mu0(v) * (p / pm) ** -n, mu_s=mu_s, vehicle_speed=3 * vx
    ).curve(s)
    assert np.all(fast.mu[s > 0.3] > c.mu[s > 0.3])


def test_general_law_with_a_smooth_non_power_law_converges_with_the_grid() -> None:
    pm = tire(0.0).p_m

    def law(p: np.ndarray) -> np.ndarray:
        return 0.7 + 0.5 / (1 + (p / (0.3 * pm)) ** 0.8)

    s = np.linspace(0.01, 1.0, 30)
    coarse = rt.GeneralBrushTire(*GEOM, mu=law, mu_s=1.0).curve(s).mu
    fine_grid = pm * np.geomspace(1e-6, 1.0, 2001)
    fine = rt.GeneralBrushTire(*GEOM, mu=law, mu_s=1.0, pressure_grid=fine_grid).curve(s).mu
    np.testing.assert_allclose(coarse, fine, rtol=1e-6)
    # at the locked wheel μ = (3/2) ∫₀¹ μ(p(x)) 4x(1 − x) dx, by SciPy's quad
    from scipy.integrate import quad

    want = (
        1.5
        * quad(
            lambda x: law(np.array(4 * pm * x * (1 - x))) * 4 * x * (1 - x),
            0,
            1,
            epsabs=1e-14,
            epsrel=1e-13,
        )[0]
    )
    assert fine[-1] == pytest.approx(want, rel=1e-9)


# ------------------------------------------------------------------------------------------
# Kinematics (Eqs. 1, 20)
# ------------------------------------------------------------------------------------------


def test_slip_kinematics_eq1_and_eq20() -> None:
    s = rt.slip_from_speeds(20.0, np.array([20.0, 18.0, 0.0]))
    np.testing.assert_allclose(s, [0.0, 0.1, 1.0])
    np.testing.assert_allclose(rt.adhesional_slip([0.0, 0.5, 1.0]), [0.0, 1.0, np.inf])
    r = 0.06
    sl = np.linspace(0, 1, 11)
    k = rt.slip_shares(sl, 25.0, r)
    np.testing.assert_allclose(k.slip_velocity, sl * 25.0, rtol=1e-15)
    back = k.sliding_velocity / 25.0 + r / (1 + r) * (1 - k.slip_velocity / 25.0)
    np.testing.assert_allclose(back, sl, atol=1e-15)
    np.testing.assert_allclose(
        k.deformation_velocity + k.sliding_velocity, k.slip_velocity, atol=1e-14
    )
    assert np.array_equal(k.deformation_only, k.sliding_velocity < 0)
    assert k.deformation_only[0] and not k.deformation_only[-1]


def test_docstring_examples_run() -> None:
    for mod in (rubbertrac_rs.tire._brush, rubbertrac_rs.tire._general):
        r = doctest.testmod(mod, optionflags=doctest.NORMALIZE_WHITESPACE)
        assert r.failed == 0 and r.attempted > 0, mod.__name__


@pytest.mark.parametrize("beyond", [1.0, 2.0, 10.0])
def test_general_law_from_a_table_reaching_beyond_p_m_is_the_power_law(beyond: float) -> None:
    # the static law is scaled by μ(p_m): a table (or grid) that goes past p_m must not shift
    # it (a review found 3 % at 2 p_m and 16 % at 10 p_m before the nodes were cut at p_m)
    tire = rt.BrushTire(4000.0, 0.15, 0.2, 3e7, mu0=1.0, mu_s=1.2, n=0.2)
    p = tire.p_m * np.geomspace(1e-6, beyond, 400)
    law = (p, (p / tire.p_m) ** -0.2)
    gen = rt.GeneralBrushTire(4000.0, 0.15, 0.2, 3e7, mu=law, mu_s=1.2)
    s = np.array([1e-4, 0.02, 0.1, 0.5, 1.0])
    np.testing.assert_allclose(gen.curve(s).mu, tire.curve(s).mu, rtol=1e-9)
    grid = tire.p_m * np.geomspace(1e-6, beyond, 300)
    fn = rt.GeneralBrushTire(
        4000.0, 0.15, 0.2, 3e7, mu=lambda q: (q / tire.p_m) ** -0.2, mu_s=1.2, pressure_grid=grid
    )
    np.testing.assert_allclose(fn.curve(s).mu, tire.curve(s).mu, rtol=1e-9)


def test_general_law_whose_sliding_force_diverges_is_refused() -> None:
    pm = 1.5 * 4000.0 / (0.2 * 0.15)
    p = pm * np.geomspace(1e-3, 1.0, 100)
    gen = rt.GeneralBrushTire(4000.0, 0.15, 0.2, 3e7, mu=(p, (p / pm) ** -2.0), mu_s=1.2)
    with pytest.raises(rt.InvalidDataError, match="exponent"):
        gen.curve([0.5])


def test_brush_tire_is_immutable_and_pickles() -> None:
    import pickle

    t = rt.BrushTire(4000.0, 0.15, 0.2, 3e7, mu0=1.0, mu_s=1.2, n=0.2)
    with pytest.raises(AttributeError, match="immutable"):
        t.n = 0.5  # type: ignore[misc]
    back = pickle.loads(pickle.dumps(t))
    s = np.linspace(0.0, 1.0, 11)
    np.testing.assert_array_equal(back.curve(s).mu, t.curve(s).mu)
    with pytest.raises(rt.InvalidParameterError, match="gamma"):
        rt.BrushTire(4000.0, 0.15, 0.2, 3e7, mu0=1e-300, mu_s=1e300)


def test_general_brush_tire_is_immutable() -> None:
    pm = 1.5 * 4000.0 / (0.2 * 0.15)
    p = pm * np.geomspace(1e-3, 1.0, 50)
    g = rt.GeneralBrushTire(4000.0, 0.15, 0.2, 3e7, mu=(p, (p / pm) ** -0.2), mu_s=1.2)
    with pytest.raises(AttributeError, match="immutable"):
        g.load = 8000.0  # type: ignore[misc]


def test_general_tire_with_a_table_pickles_and_reads_its_geometry_from_the_core() -> None:
    import pickle

    p = np.geomspace(1e2, 4e5, 50)
    g = rt.GeneralBrushTire(*GEOM, mu=(p, 0.9 * (p / 2e5) ** -0.2), mu_s=1.1)
    back = pickle.loads(pickle.dumps(g))
    s = np.linspace(0.0, 1.0, 11)
    np.testing.assert_array_equal(back.curve(s).mu, g.curve(s).mu)
    # Eqs. 25, 29, 31, 36 from the one home (the core), the same as the power-law tire's
    t = rt.BrushTire(*GEOM, mu0=0.9, mu_s=1.1, n=0.2)
    assert (back.p_m, back.C_s) == (t.p_m, t.C_s)
    assert back.critical_adhesional_slip == t.critical_adhesional_slip
    assert back.critical_slip == t.critical_slip


def test_a_table_law_that_starts_above_p_m_over_10_takes_its_exponent_over_its_own_range() -> None:
    # the static law's load exponent is the secant over the top decade, or over the table's
    # own nodes where they start higher: a power-law table gives the power-law tire either way
    p = np.geomspace(1e5, 4e5, 10)  # p_m = 2e5 Pa: the table starts at p_m/2
    g = rt.GeneralBrushTire(*GEOM, mu=(p, 0.9 * (p / 2e5) ** -0.2), mu_s=1.1)
    t = rt.BrushTire(*GEOM, mu0=0.9, mu_s=1.1, n=0.2)
    s = np.linspace(0.0, 0.99, 23)
    np.testing.assert_allclose(g.curve(s).mu, t.curve(s).mu, rtol=1e-9, atol=1e-15)


def test_general_peak_accepts_any_tolerance_of_its_domain() -> None:
    pm = 1.5 * 4000.0 / (0.2 * 0.15)
    p = pm * np.geomspace(1e-3, 1.0, 50)
    g = rt.GeneralBrushTire(4000.0, 0.15, 0.2, 3e7, mu=(p, (p / pm) ** -0.2), mu_s=1.2)
    ref = g.peak()
    tight = g.peak(xtol=1e-300)  # below what a double resolves: taken as 4 ε
    assert tight.mu == pytest.approx(ref.mu, rel=1e-12)
    for bad in (-1, 7, 10**7, 10**20):
        with pytest.raises(rt.InvalidParameterError, match="points"):
            g.peak(points=bad)
