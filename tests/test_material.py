"""Viscoelastic master curves and shift factors (docs/model.md §7), against NumPy references.

The references below are written for clarity: the Prony sums in their textbook form
ω²τ²/(1 + ω²τ²), the WLF and Arrhenius laws in °C → K as printed, and SciPy's
``PchipInterpolator`` for the log–log table interpolation.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import rubbertrac_rs as rt
from hypothesis import given
from hypothesis import strategies as st
from numpy.typing import NDArray
from rubbertrac_rs import _core
from scipy.interpolate import PchipInterpolator

R = 8.31446261815324  # J/(mol K)
P, D, I = rt.InvalidParameterError, rt.InvalidDataError, rt.InsufficientDataError  # noqa: E741

# ------------------------------------------------------------------------------------------
# NumPy references
# ------------------------------------------------------------------------------------------


def prony_numpy(
    g_inf: float, g: NDArray[np.float64], tau: NDArray[np.float64], w: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """G′, G″ of a generalised Maxwell model at angular frequencies ``w`` (textbook form)."""
    wt = np.multiply.outer(w, tau)
    gp = g_inf + np.sum(g * wt**2 / (1.0 + wt**2), axis=-1)
    gpp = np.sum(g * wt / (1.0 + wt**2), axis=-1)
    return gp, gpp


def wlf_numpy(c1: float, c2: float, t_ref: float, T: Any) -> Any:
    return -c1 * (np.asarray(T) - t_ref) / (c2 + np.asarray(T) - t_ref)


def arrhenius_numpy(ea: float, t_ref: float, T: Any) -> Any:
    return ea / (R * np.log(10.0)) * (1.0 / (np.asarray(T) + 273.15) - 1.0 / (t_ref + 273.15))


terms = st.integers(1, 6).flatmap(
    lambda m: st.tuples(
        st.lists(st.floats(1e3, 1e9), min_size=m, max_size=m),
        st.lists(st.floats(-8.0, 4.0), min_size=m, max_size=m),
    )
)

# ------------------------------------------------------------------------------------------
# Prony series
# ------------------------------------------------------------------------------------------


@given(
    terms,
    st.floats(0.0, 1e7),
    st.lists(st.floats(-6.0, 6.0), min_size=1, max_size=20),
    st.floats(-30.0, 120.0),
)
def test_prony_matches_the_numpy_formula_at_the_reduced_frequency(
    spectrum: Any, g_inf: float, log_w: list[float], T: float
) -> None:
    g, log_tau = np.array(spectrum[0]), np.array(spectrum[1])
    tau = 10.0**log_tau
    wlf = rt.WLF(8.86, 101.6, 20.0)
    c = rt.MasterCurve.from_prony(g_inf, g, tau, t_ref=20.0, shift=wlf)
    w = 10.0 ** np.array(log_w)
    gp, gpp = prony_numpy(g_inf, g, tau, w * 10.0 ** wlf_numpy(8.86, 101.6, 20.0, T))
    np.testing.assert_allclose(c.storage(w, T), gp, rtol=1e-11)
    np.testing.assert_allclose(c.loss(w, T), gpp, rtol=1e-11)
    np.testing.assert_allclose(c.modulus(w, T), np.hypot(gp, gpp), rtol=1e-11)
    np.testing.assert_allclose(c.tan_delta(w, T), gpp / gp, rtol=1e-11)
    np.testing.assert_allclose(c.loss_compliance(w, T), gpp / (gp**2 + gpp**2), rtol=1e-11)


@given(terms, st.floats(0.0, 1e7), st.floats(-5.0, 5.0))
def test_prony_storage_and_loss_satisfy_kramers_kronig(
    spectrum: Any, g_inf: float, log_w: float
) -> None:
    r"""G′ predicted from G″ by the Kramers–Kronig relation equals the G′ the code returns.

    Why this holds: with G* = G′ + iG″, f(ω) = G*(ω) − G′(∞) of a Prony series is a sum of
    g_i iωτ_i/(1 + iωτ_i) − g_i = −g_i/(1 + iωτ_i): poles at ω = i/τ_i only, |f| → 0 as
    |ω| → ∞, G′ even and G″ odd in ω. Cauchy's theorem on the half plane without poles gives

    .. math:: G'(\omega) - G'(\infty)
              = -\frac{2}{\pi}\int_0^\infty \frac{x G''(x) - \omega G''(\omega)}{x^2 - \omega^2}\,dx

    (the principal value removed by subtracting ω G″(ω), whose own integral vanishes), and at
    ω → 0 the sum rule G′(∞) − G′(0) = (2/π) ∫ G″(x) d ln x. Both sides are computed from the
    library's output (G″ on a log grid, trapezoid in ln x); a storage and loss taken from
    different spectra (a τ for ωτ swapped, a 2π lost in one of them) fails.
    """
    g, tau = np.array(spectrum[0]), 10.0 ** np.array(spectrum[1])
    c = rt.MasterCurve.from_prony(g_inf, g, tau, t_ref=0.0)
    w = 10.0**log_w
    # ln x on a fine grid, 12 decades beyond ω and every 1/τ on both sides; no node at x = ω
    lo = math.log(min(w, 1.0 / tau.max())) - 12 * math.log(10)
    hi = math.log(max(w, 1.0 / tau.min())) + 12 * math.log(10)
    s = np.arange(lo, hi, 0.005) + 0.0012345
    x = np.exp(s)
    gpp_x, gpp_w = c.loss(x, 0.0), c.loss(w, 0.0)
    integrand = (x * gpp_x - w * gpp_w) / (x**2 - w**2) * x  # dx = x ds
    predicted = g_inf + g.sum() - 2.0 / np.pi * np.trapezoid(integrand, s)
    assert c.storage(w, 0.0) == pytest.approx(predicted, rel=1e-6, abs=1e-7 * g.sum())
    sum_rule = 2.0 / np.pi * np.trapezoid(gpp_x, s)
    assert sum_rule == pytest.approx(g.sum(), rel=1e-6)


def test_prony_limits_are_the_relaxed_and_glassy_moduli() -> None:
    c = rt.MasterCurve.from_prony(1e6, [1e8, 1e7], [1e-6, 1e-2], t_ref=0.0)
    assert c.storage(1e-12, 0.0) == pytest.approx(1e6, rel=1e-9)
    assert c.storage(1e14, 0.0) == pytest.approx(1e6 + 1.1e8, rel=1e-9)
    assert c.loss(1e-300, 0.0) < 1e-280 and c.loss(1e300, 0.0) < 1e-280


# ------------------------------------------------------------------------------------------
# Shift functions
# ------------------------------------------------------------------------------------------


@given(
    st.floats(1.0, 40.0),
    st.floats(10.0, 300.0),
    st.floats(-80.0, 100.0),
    st.lists(st.floats(-0.99, 5.0), min_size=1, max_size=10),
)
def test_wlf_matches_its_closed_form(c1: float, c2: float, t_ref: float, frac: list[float]) -> None:
    T = t_ref + c2 * np.array(frac)  # above the singularity T_ref − C2
    T = T[T > -273.15]  # and above absolute zero, which the library refuses
    got = rt.WLF(c1, c2, t_ref).log_at(T)
    np.testing.assert_allclose(got, wlf_numpy(c1, c2, t_ref, T), rtol=1e-12, atol=1e-12)
    assert rt.WLF(c1, c2, t_ref).log_at(t_ref) == 0.0


@given(st.floats(1e3, 5e5), st.floats(-100.0, 200.0), st.lists(st.floats(-200.0, 500.0)))
def test_arrhenius_matches_its_closed_form(ea: float, t_ref: float, T: list[float]) -> None:
    got = rt.Arrhenius(ea, t_ref).log_at(np.array(T))
    want = arrhenius_numpy(ea, t_ref, np.array(T))
    np.testing.assert_allclose(got, want, rtol=1e-11, atol=1e-11)


def test_log_at_broadcasts_and_returns_scalars_for_scalars() -> None:
    w = rt.WLF(17.44, 51.6, -50.0)
    assert isinstance(w.log_at(-40.0), np.floating)
    assert w.log_at(np.zeros((3, 2))).shape == (3, 2)
    assert w.log_at([]).shape == (0,)


@pytest.mark.parametrize(
    "shift",
    [
        rt.WLF(8.86, 101.6, 20.0),
        rt.Arrhenius(80e3, 20.0),
        rt.ShiftTable([60.0, 20.0, 0.0, -20.0], [-3.0, 0.0, 2.0, 5.0]),
    ],
    ids=["WLF", "Arrhenius", "table"],
)
def test_change_of_reference_temperature_is_consistent(shift: Any) -> None:
    T1 = 5.0
    new = shift.with_reference(T1)
    T = np.linspace(-15.0, 55.0, 29)
    np.testing.assert_allclose(new.log_at(T), shift.log_at(T) - shift.log_at(T1), atol=1e-12)
    assert abs(new.log_at(T1)) < 1e-15
    # the same material described at T1: τ' = τ a_T(T1), a'_T = a_T / a_T(T1)
    g, tau = np.array([1e8, 3e7, 1e6]), np.array([1e-7, 1e-4, 1e-1])
    old = rt.MasterCurve.from_prony(2e6, g, tau, t_ref=20.0, shift=shift)
    moved = rt.MasterCurve.from_prony(2e6, g, tau * 10.0 ** shift.log_at(T1), t_ref=T1, shift=new)
    w = np.logspace(-4, 6, 21)[:, None]
    np.testing.assert_allclose(moved.storage(w, T), old.storage(w, T), rtol=1e-11)
    np.testing.assert_allclose(moved.loss(w, T), old.loss(w, T), rtol=1e-11)


@given(st.floats(-40.0, 90.0), st.floats(-40.0, 90.0), st.floats(-4.0, 4.0))
def test_time_temperature_superposition_shift_then_unshift(
    T1: float, T2: float, log_w: float
) -> None:
    wlf = rt.WLF(8.86, 101.6, 20.0)
    c = rt.MasterCurve.from_prony(1e6, [1e8, 1e7, 1e6], [1e-7, 1e-4, 1e-1], t_ref=20.0, shift=wlf)
    w = 10.0**log_w
    # G*(ω, T1) = G*(ω a_T(T1) / a_T(T2), T2): both are the curve at ω a_T(T1)
    w2 = w * 10.0 ** (wlf.log_at(T1) - wlf.log_at(T2))
    assert c.storage(w, T1) == pytest.approx(c.storage(w2, T2), rel=1e-10)
    assert c.loss(w, T1) == pytest.approx(c.loss(w2, T2), rel=1e-10)


# ------------------------------------------------------------------------------------------
# Tables
# ------------------------------------------------------------------------------------------

positive_table = st.integers(2, 25).flatmap(
    lambda n: st.tuples(
        st.lists(st.floats(0.01, 2.0), min_size=n, max_size=n),  # log10 ω steps
        st.lists(st.floats(-3.0, 3.0), min_size=n, max_size=n),  # log10 G′ steps
        st.lists(st.floats(-3.0, 3.0), min_size=n, max_size=n),  # log10 G″ steps
    )
)


def _table(data: Any, monotone: bool = False) -> tuple[NDArray[np.float64], ...]:
    lw = np.cumsum(data[0]) - 3.0
    sp = np.abs(data[1]) if monotone else np.array(data[1])
    return 10.0**lw, 10.0 ** (6.0 + np.cumsum(sp)), 10.0 ** (5.0 + np.cumsum(data[2]))


@given(positive_table)
def test_table_reproduces_its_nodes_exactly(data: Any) -> None:
    w, gp, gpp = _table(data)
    c = rt.MasterCurve.from_table(w, gp, gpp, t_ref=25.0, unit="rad/s")
    np.testing.assert_array_equal(c.storage(w, 25.0), gp)
    np.testing.assert_array_equal(c.loss(w, 25.0), gpp)
    f = w / (2 * np.pi)
    h = rt.MasterCurve.from_table(f, 3 * gp, 3 * gpp, t_ref=25.0, modulus="tensile")
    np.testing.assert_array_equal(h.storage(2 * np.pi * f, 25.0), 3 * gp / 3.0)


@given(positive_table)
def test_table_matches_scipy_pchip_in_log_log(data: Any) -> None:
    w, gp, gpp = _table(data)
    c = rt.MasterCurve.from_table(w, gp, gpp, t_ref=25.0, unit="rad/s")
    x = np.linspace(np.log10(w[0]), np.log10(w[-1]), 157)
    for got, y in ((c.storage(10.0**x, 25.0), gp), (c.loss(10.0**x, 25.0), gpp)):
        want = 10.0 ** PchipInterpolator(np.log10(w), np.log10(y))(x)
        np.testing.assert_allclose(got, want, rtol=1e-12)


@given(positive_table)
def test_table_never_overshoots_and_is_monotone_between_monotone_nodes(data: Any) -> None:
    w, gp, gpp = _table(data, monotone=True)
    c = rt.MasterCurve.from_table(w, gp, gpp, t_ref=25.0, unit="rad/s")
    t = np.linspace(0.0, 1.0, 41)
    lw = np.log10(w)
    x = 10.0 ** (lw[:-1, None] + t * np.diff(lw)[:, None])  # 41 points per interval
    # the interval ends are the nodes themselves: 10**log10(w) can round one ulp past the
    # last node, which the table refuses as outside its range
    x[:, 0], x[:, -1] = w[:-1], w[1:]
    s, loss = c.storage(x, 25.0), c.loss(x, 25.0)
    assert np.all(np.diff(s, axis=1) >= -1e-12 * s[:, 1:])  # G′ nodes are non-decreasing
    for v, y in ((s, gp), (loss, gpp)):  # within every interval: between its end values
        lo, hi = np.minimum(y[:-1], y[1:]), np.maximum(y[:-1], y[1:])
        assert np.all(v >= lo[:, None] * (1 - 1e-12)) and np.all(v <= hi[:, None] * (1 + 1e-12))


def test_table_refuses_outside_its_range_and_flags_extrapolation() -> None:
    w = np.logspace(0, 4, 9)
    gp, gpp = 1e6 * w**0.3, 1e5 * w**0.1
    c = rt.MasterCurve.from_table(w, gp, gpp, t_ref=20.0, unit="rad/s")
    with pytest.raises(D, match=r"omega.*outside the measured master curve.*extrapolate=True"):
        c.storage([10.0, 1e5], 20.0)
    e = rt.MasterCurve.from_table(w, gp, gpp, t_ref=20.0, unit="rad/s", extrapolate=True)
    v = e.evaluate([0.1, 10.0, 1e6], 20.0)
    np.testing.assert_array_equal(v.extrapolated, [True, False, True])
    # continued with the end slopes in log–log (here the exact power laws)
    np.testing.assert_allclose(v.storage, 1e6 * np.array([0.1, 10.0, 1e6]) ** 0.3, rtol=1e-12)
    np.testing.assert_allclose(v.loss, 1e5 * np.array([0.1, 10.0, 1e6]) ** 0.1, rtol=1e-12)
    assert not c.evaluate(10.0, 20.0).extrapolated


# ------------------------------------------------------------------------------------------
# The shared pyvisco master curve (EMS-CA, tensile, Hz, MPa, °C; T_ref = −5 °C)
# ------------------------------------------------------------------------------------------


def _pyvisco(data_dir: Path) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    d = data_dir / "pyvisco"
    master = np.loadtxt(d / "freq_user_master.csv", delimiter=",", skiprows=2)
    shifts = np.loadtxt(
        d / "freq_user_master__shift_factors.csv", delimiter=",", skiprows=2, encoding="utf-8-sig"
    )
    return master, shifts


def test_pyvisco_master_curve_repeats_a_frequency_and_is_refused_as_is(data_dir: Path) -> None:
    # rows 162 and 163: f = 10^3.2 Hz twice (4e-15 apart) with E′ 5 % apart, two overlapping
    # isotherm segments of the merge; interpolating them would be a step, so it is refused
    master, _ = _pyvisco(data_dir)
    with pytest.raises(D, match=r"frequency: duplicate .* at indices 162 and 163"):
        rt.MasterCurve.from_table(
            master[:, 0], master[:, 1], master[:, 2], t_ref=-5.0, modulus="tensile"
        )


def test_pyvisco_master_curve_loads_and_evaluates(data_dir: Path) -> None:
    master, shifts = _pyvisco(data_dir)
    # the repeated frequency merged into one row, the log–log midpoint of the two
    dup = 162
    merged = np.sqrt(master[dup] * master[dup + 1])
    master = np.vstack([master[:dup], merged, master[dup + 2 :]])
    f, e1, e2 = master[:, 0], master[:, 1] * 1e6, master[:, 2] * 1e6  # Hz, Pa
    shift = rt.ShiftTable(shifts[:, 0], shifts[:, 1])
    c = rt.MasterCurve.from_table(
        f, e1, e2, t_ref=-5.0, unit="Hz", modulus="tensile", shift=(shifts[:, 0], shifts[:, 1])
    )
    w = 2 * np.pi * f
    np.testing.assert_array_equal(c.storage(w, -5.0), e1 / 3.0)
    np.testing.assert_array_equal(c.loss(w, -5.0), e2 / 3.0)
    np.testing.assert_array_equal(shift.log_at(shifts[:, 0]), shifts[:, 1])
    # at each tabulated temperature, ω / a_T(T) lands on the nodes again
    for T, la in shifts[::4]:
        inside = (np.log10(f) - la > -12) & (np.log10(f) - la < 14)
        got = c.storage(w[inside] / 10.0**la, T)
        np.testing.assert_allclose(got, e1[inside] / 3.0, rtol=1e-9)
    # 1–10 Hz over the table's −50 … 100 °C stays inside 1e-12 … 1e14 Hz reduced (log a_T from
    # +12.75 to −11.7): in range, finite, positive
    v = c.evaluate(2 * np.pi * np.logspace(0, 1, 7)[:, None], np.linspace(-50, 100, 16))
    assert v.storage.shape == (7, 16) and not v.extrapolated.any()
    assert np.all(np.isfinite(v.loss_compliance)) and np.all(v.modulus > 0)
    # glassy at −50 °C, rubbery at 100 °C (the measured rubbery plateau is noisy, ±5 %, so
    # |G*| is not strictly monotone in T there): ~1 GPa against ~10 MPa at every frequency
    assert np.all(v.modulus[:, 0] > 5e8) and np.all(v.modulus[:, -1] < 5e7)
    # 100 Hz at −50 °C is 5.6e14 Hz reduced: refused, or flagged with extrapolate=True
    with pytest.raises(D, match="extrapolate=True"):
        c.storage(2 * np.pi * 100.0, -50.0)
    x = rt.MasterCurve.from_table(
        f, e1, e2, t_ref=-5.0, modulus="tensile", shift=shift, extrapolate=True
    )
    assert x.evaluate(2 * np.pi * np.array([10.0, 100.0]), -50.0).extrapolated.tolist() == [
        False,
        True,
    ]


# ------------------------------------------------------------------------------------------
# Bad input
# ------------------------------------------------------------------------------------------

_W = np.logspace(0, 3, 4)
_G1, _G2 = np.array([1e6, 2e6, 4e6, 8e6]), np.array([1e5, 2e5, 3e5, 4e5])


def _from_table(**kw: Any) -> Any:
    args = {"frequency": _W, "storage": _G1, "loss": _G2, "t_ref": 20.0} | kw
    return rt.MasterCurve.from_table(
        args.pop("frequency"), args.pop("storage"), args.pop("loss"), **args
    )


BAD: list[Any] = [
    ("freq-non-monotone", lambda: _from_table(frequency=[1.0, 10.0, 5.0, 100.0]), D, "frequency"),
    ("freq-duplicate", lambda: _from_table(frequency=[1.0, 10.0, 10.0, 100.0]), D, "duplicate"),
    (
        "freq-near-duplicate",
        lambda: _from_table(frequency=[1, 10, 10 + 1e-12, 100]),
        D,
        "duplicate",
    ),
    ("freq-zero", lambda: _from_table(frequency=[0.0, 1.0, 2.0, 3.0]), D, "frequency"),
    ("storage-negative", lambda: _from_table(storage=-_G1), D, "storage"),
    ("loss-nan", lambda: _from_table(loss=[1e5, np.nan, 1e5, 1e5]), D, "loss"),
    ("loss-short", lambda: _from_table(loss=_G2[:3]), D, "loss"),
    ("one-point", lambda: _from_table(frequency=[1.0], storage=[1e6], loss=[1e5]), I, "frequency"),
    ("unit-unknown", lambda: _from_table(unit="kHz"), P, "unit"),
    ("modulus-unknown", lambda: _from_table(modulus="bulk"), P, "modulus"),
    ("extrapolate-str", lambda: _from_table(extrapolate="yes"), P, "extrapolate"),
    ("t_ref-nan", lambda: _from_table(t_ref=np.nan), P, "t_ref"),
    ("shift-other-t_ref", lambda: _from_table(shift=rt.WLF(8.86, 101.6, 0.0)), D, "shift"),
    ("shift-table-not-zero", lambda: _from_table(shift=([0.0, 40.0], [1.0, -0.5])), D, "shift"),
    ("shift-unknown", lambda: _from_table(shift="WLF"), P, "shift"),
    ("wlf-c2-zero", lambda: rt.WLF(8.86, 0.0, 20.0), P, "c2"),
    ("wlf-c1-nan", lambda: rt.WLF(np.nan, 101.6, 20.0), P, "c1"),
    ("arrhenius-negative", lambda: rt.Arrhenius(-1.0, 20.0), P, "activation_energy"),
    ("arrhenius-t_ref-absolute-zero", lambda: rt.Arrhenius(8e4, -273.15), P, "t_ref"),
    ("table-one-row", lambda: rt.ShiftTable([20.0], [0.0]), I, "temperature"),
    ("table-duplicate", lambda: rt.ShiftTable([0.0, 0.0, 1.0], [1, 0, 0]), D, "temperature"),
    ("prony-g-negative", lambda: rt.MasterCurve.from_prony(0, [-1.0], [1.0], t_ref=0), D, "g_i"),
    ("prony-tau-zero", lambda: rt.MasterCurve.from_prony(0, [1.0], [0.0], t_ref=0), D, "tau_i"),
    ("prony-g_inf-neg", lambda: rt.MasterCurve.from_prony(-1, [1.0], [1.0], t_ref=0), P, "g_inf"),
    ("prony-lengths", lambda: rt.MasterCurve.from_prony(0, [1, 2], [1.0], t_ref=0), D, "tau_i"),
]


@pytest.mark.parametrize(("call", "kind", "match"), [b[1:] for b in BAD], ids=[b[0] for b in BAD])
def test_bad_construction_is_refused_naming_the_argument(call: Any, kind: Any, match: str) -> None:
    with pytest.raises(kind, match=match):
        call()


_CURVE = rt.MasterCurve.from_prony(
    1e6, [1e8, 1e7], [1e-6, 1e-3], t_ref=20.0, shift=rt.WLF(17.44, 51.6, 20.0)
)


@pytest.mark.parametrize(
    ("omega", "T", "match"),
    [
        (-1.0, 20.0, "omega"),
        (0.0, 20.0, "omega"),
        ([1.0, np.nan], 20.0, "omega"),
        (1.0, [20.0, np.inf], r"\bT\b"),
        (1.0, 20.0 - 51.6, "singularity"),
        (1.0, -40.0, "singularity"),
        (np.ones(3), np.ones(2), "broadcast"),
        ("fast", 20.0, "omega"),
    ],
)
def test_bad_points_are_refused_naming_the_argument(omega: Any, T: Any, match: str) -> None:
    for method in ("storage", "loss", "modulus", "tan_delta", "loss_compliance", "evaluate"):
        with pytest.raises(D, match=match):
            getattr(_CURVE, method)(omega, T)


def test_wlf_log_at_refuses_at_and_below_the_singularity() -> None:
    w = rt.WLF(17.44, 51.5, -50.0)  # exact binary fractions: C2 + T − T_ref is exactly 0
    with pytest.raises(D, match=r"T = -101.5 °C is at or below the WLF singularity.*index 1"):
        w.log_at([0.0, -101.5])
    with pytest.raises(D, match=r"singularity"):
        w.log_at(-120.0)
    assert np.isfinite(w.log_at(-101.25))


def test_without_a_shift_only_t_ref_is_known() -> None:
    c = rt.MasterCurve.from_prony(1e6, [1e7], [1e-3], t_ref=20.0)
    assert np.isfinite(c.storage(1.0, 20.0))
    with pytest.raises(D, match="no shift function"):
        c.storage(1.0, 21.0)


@pytest.mark.parametrize(
    "bad",
    [
        np.ones(4, np.float32),
        np.ones(8)[::2],
        [1.0, 2.0],
        None,
        np.ones((2, 2)),
    ],
    ids=["float32", "strided", "list", "none", "2d"],
)
def test_core_classes_refuse_arrays_they_cannot_borrow(bad: Any) -> None:
    k = _core.MasterCurveKernel.prony(1e6, np.ones(2), np.ones(2), 0.0)
    with pytest.raises((ValueError, TypeError)):
        k.evaluate_into(bad, np.zeros(1), ["storage"], [np.empty(1)], np.empty(1, bool))
    with pytest.raises((ValueError, TypeError)):
        _core.ShiftFunction.table(bad, np.zeros(4))
    with pytest.raises((ValueError, TypeError)):
        k.evaluate_into(np.ones(1), np.zeros(1), ["stiffness"], [np.empty(1)], np.empty(1, bool))
    with pytest.raises(ValueError, match="out"):
        k.evaluate_into(np.ones(3), np.zeros(1), ["storage"], [np.empty(2)], np.empty(3, bool))
    with pytest.raises(ValueError, match="out"):
        k.evaluate_into(np.ones(3), np.zeros(1), ["storage"], [], np.empty(3, bool))


# ------------------------------------------------------------------------------------------
# The block kernel at awkward frequencies, subsets of quantities
# ------------------------------------------------------------------------------------------


def test_prony_block_kernel_agrees_with_the_reference_across_block_edges_and_extremes() -> None:
    # 16-point blocks: lengths around multiples of 16, frequencies from 1e-300 to 1e300 rad/s
    # (blocks with ωτ beyond 1e150 take the exact scalar path), one shift per point.
    tau = np.logspace(-12, 3, 31)
    g = 1e6 * tau**-0.25
    c = rt.MasterCurve.from_prony(1e5, g, tau, t_ref=20.0, shift=rt.WLF(8.86, 101.6, 20.0))
    rng = np.random.default_rng(7)
    for n in (1, 15, 16, 17, 33, 4096 + 5):
        w = 10.0 ** rng.uniform(-250, 250, n)
        T = rng.uniform(-20.0, 80.0, n)
        wt = np.multiply.outer(w * 10.0 ** c.shift.log_at(T), tau)
        with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
            # the textbook terms, each written in the form that cannot overflow at its x
            s_term = np.where(wt < 1, wt**2 / (1 + wt**2), 1 / (1 + 1 / wt**2))
            l_term = np.where(wt < 1, wt / (1 + wt**2), 1 / (wt + 1 / wt))
        ref_gp, ref_gpp = 1e5 + s_term @ g, l_term @ g
        v = c.evaluate(w, T)
        assert v.storage is not None and v.loss is not None
        np.testing.assert_allclose(v.storage, ref_gp, rtol=1e-13)
        np.testing.assert_allclose(v.loss, ref_gpp, rtol=1e-13, atol=0)


def test_evaluate_computes_only_the_requested_quantities_with_the_same_values() -> None:
    c = rt.representative_compound()
    w, T = np.logspace(-2, 10, 50), np.linspace(-40.0, 90.0, 50)
    full = c.evaluate(w, T)
    part = c.evaluate(w, T, quantities=("modulus", "loss"))
    assert part.storage is None and part.tan_delta is None and part.loss_compliance is None
    assert part.modulus is not None and part.loss is not None
    np.testing.assert_array_equal(part.modulus, full.modulus)
    np.testing.assert_array_equal(part.loss, full.loss)
    one = c.evaluate(w, T, quantities="tan_delta")
    np.testing.assert_array_equal(one.tan_delta, full.tan_delta)
    for bad in (("stiffness",), (), ("loss", "loss"), 3):
        with pytest.raises(P, match="quantities"):
            c.evaluate(w, T, quantities=bad)  # type: ignore[arg-type]


# ------------------------------------------------------------------------------------------
# The representative compound: the magnitudes its docstring promises
# ------------------------------------------------------------------------------------------

W10 = 2 * np.pi * 10.0  # the 10 Hz of a DMA temperature sweep, rad/s


def _compound_numpy(
    c: Any, w: Any, T: Any, storage_factor: float = 1.0, loss_factor: float = 1.0
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """G′, G″ of the representative compound from its Prony terms and the universal WLF law
    (C1 = 17.44, C2 = 51.6 K at T_g = −45 °C, referred here to 20 °C by hand), optionally
    scaled by Kraus factors."""
    terms = c.terms
    assert terms is not None
    g_inf, g, tau = terms
    c1, c2 = 17.44 * 51.6 / (51.6 + 20.0 + 45.0), 51.6 + 20.0 + 45.0
    wr = np.asarray(w, float) * 10.0 ** wlf_numpy(c1, c2, 20.0, T)
    gp, gpp = prony_numpy(g_inf, g, tau, wr)
    return storage_factor * gp, loss_factor * gpp


def test_representative_compound_has_the_published_magnitudes_it_claims() -> None:
    c = rt.representative_compound()
    assert c.kind == "prony" and c.t_ref == 20.0 and isinstance(c.shift, rt.WLF)
    assert c.payne is None and c.strain_amplitude is None  # the small-strain curve
    # WLF: the universal constants at T_g = −45 °C, referred to 20 °C.
    np.testing.assert_allclose(
        c.shift.log_at([-50.0, 0.0]),
        rt.WLF(17.44, 51.6, -45.0).log_at([-50.0, 0.0]) - rt.WLF(17.44, 51.6, -45.0).log_at(20.0),
        rtol=1e-12,
    )
    assert c.temperature_range == (-70.0, 300.0)
    g_inf, g, tau = c.terms  # type: ignore[misc]
    assert g.size == 41 and tau[0] == pytest.approx(1e-16) and tau[-1] == pytest.approx(1e4)
    assert g.min() > 0
    # A 10 Hz temperature sweep, computed here from the terms and the WLF law in NumPy.
    T = np.arange(-70.0, 150.25, 0.25)
    gp, gpp = _compound_numpy(c, W10, T)
    td = gpp / gp
    v = c.evaluate(W10, T)
    np.testing.assert_allclose(v.storage, gp, rtol=1e-12)
    np.testing.assert_allclose(v.loss, gpp, rtol=1e-12)
    i = int(np.argmax(td))
    t_loss, t_tand, peak = T[np.argmax(gpp)], T[i], td[i]
    print(
        f"\nrepresentative compound, 10 Hz sweep: G'' max at {t_loss} °C, "
        f"tan δ max {peak:.3f} at {t_tand} °C"
    )
    # "tan δ peaks at −31 °C at 0.68 (G″ at −40 °C)": carbon-black E-SBR, −35…−20 °C, 0.6–1.0
    assert -34.0 <= t_tand <= -28.0 and 0.63 <= peak <= 0.75
    assert -44.0 <= t_loss <= -36.0 and 4.0 <= t_tand - t_loss <= 12.0
    # above the peak tan δ falls monotonically to 150 °C (no bump from the filler band)
    assert np.all(np.diff(td[i:]) < 0)
    td0, td20, td60 = np.interp([0.0, 20.0, 60.0], T, td)
    print(f"tan δ 10 Hz: 0 °C {td0:.3f}, 20 °C {td20:.3f}, 60 °C {td60:.3f}")
    assert 0.26 <= td0 <= 0.30  # "0.28 at 0 °C" (below the wet-grip indicator's 0.4–0.6)
    assert 0.16 <= td20 <= 0.20  # "0.18 at 20 °C"
    assert 0.15 <= td60 <= 0.18  # "0.16 at 60 °C" (rolling-resistance indicator 0.15–0.25)
    assert td0 > 1.5 * td60
    rubbery = float(np.hypot(*_compound_numpy(c, W10, 20.0)))
    hot = float(np.hypot(*_compound_numpy(c, W10, 60.0)))
    glassy = float(np.hypot(*_compound_numpy(c, 1e12, -70.0)))
    print(f"|G*| 10 Hz: 20 °C {rubbery / 1e6:.2f} MPa, 60 °C {hot / 1e6:.2f} MPa; ", end="")
    print(f"glassy {glassy / 1e9:.2f} GPa")
    assert 2.0e6 <= rubbery <= 2.6e6  # "2.3 MPa at 20 °C" (filled treads: 1.5–5 MPa)
    assert 1.2e6 <= hot <= 1.6e6  # "1.4 MPa at 60 °C"
    assert 0.6e9 <= glassy <= 0.8e9  # "glassy modulus 0.7 GPa"
    assert c.modulus(W10, 20.0) == pytest.approx(rubbery, rel=1e-12)
    # T outside the declared range is refused, and so is the WLF singularity of the law itself
    with pytest.raises(D, match="valid range -70"):
        c.modulus(1.0, -80.0)
    with pytest.raises(D, match="singularity"):
        c.shift.log_at(-96.6)


def test_representative_compound_spectrum_is_a_polymer_band_and_a_filler_band() -> None:
    # the documented construction: g_i ∝ τ^(−0.40) above the glassy edge 10^−10.25 s, ∝ τ²
    # below it, plus a log-normal band of 2.0 MPa at 0.1 s, 2.5 decades wide; G∞ 0.75 MPa, 0.7 GPa
    g_inf, g, tau = rt.representative_compound().terms  # type: ignore[misc]
    lt = np.log10(tau)
    filler = np.exp(-0.5 * ((lt + 1.0) / 2.5) ** 2)
    filler *= 2.0e6 / filler.sum()
    polymer = np.where(lt >= -10.25, 10.0 ** (-0.40 * (lt + 10.25)), 10.0 ** (2.0 * (lt + 10.25)))
    polymer *= (0.7e9 - 0.75e6 - 2.0e6) / polymer.sum()
    assert g_inf == 0.75e6
    np.testing.assert_allclose(g, polymer + filler, rtol=1e-12)
    # the filler band carries the slow terms: from 0.01 s on it is most of each term
    assert np.all(filler[tau >= 0.0099] > polymer[tau >= 0.0099])
    band = (lt >= -10.25) & (tau < 0.004)  # between the glassy edge and 3 ms, the polymer's
    assert np.all(filler[band] < polymer[band])


def test_representative_payne_has_typical_carbon_black_parameters() -> None:
    k = rt.representative_payne()
    assert isinstance(k, rt.Kraus)
    assert (k.gamma_c, k.storage_ratio, k.loss_peak_ratio, k.m, k.reference_amplitude) == (
        0.04,
        0.5,
        1.5,
        0.55,
        0.001,
    )
    # the ranges of the docstring (Kraus 1984, Payne 1962, Ulmer 1996)
    assert 0.5 <= k.m <= 0.6 and 0.01 <= k.gamma_c <= 0.05
    assert 0.3 <= k.storage_ratio <= 0.5 and 1.5 <= k.loss_peak_ratio <= 2.5
    # factors at 10 % on the 0.1 % curve, from the absolute form as Ulmer prints it
    sp, lo = kraus_numpy(np.array([0.001, 0.1]), 0.04, 0.55, 1.0, 0.5, 1.0, 1.5)
    assert float(k.storage_factor(0.1)) == pytest.approx(sp[1] / sp[0], rel=1e-13)
    assert float(k.loss_factor(0.1)) == pytest.approx(lo[1] / lo[0], rel=1e-13)
    assert float(k.storage_factor(0.1)) == pytest.approx(0.639, abs=5e-4)  # the docstring's
    assert float(k.loss_factor(0.1)) == pytest.approx(1.277, abs=5e-4)
    # G″ peaks at γ_c, G′ falls monotonically
    gam = np.logspace(-4, 0, 81)
    assert gam[np.argmax(k.loss_relative(gam))] == pytest.approx(0.04, rel=0.13)
    assert np.all(np.diff(k.storage_relative(gam)) < 0)


def test_payne_corrected_loss_compliance_is_the_papers_tire_value() -> None:
    # Heinrich & Klüppel 2008, Sect. 2: J″ ≈ 3e-7 1/Pa under tire conditions (60–70 °C, the
    # tread's strain amplitude of order 10 %); the docstring: 3.2e-7 at 60 °C, 3.4e-7 at 70 °C.
    c, k = rt.representative_compound(), rt.representative_payne()
    T = np.linspace(60.0, 70.0, 11)
    sp, lo = kraus_numpy(np.array([0.001, 0.1]), 0.04, 0.55, 1.0, 0.5, 1.0, 1.5)
    gp, gpp = _compound_numpy(c, W10, T, sp[1] / sp[0], lo[1] / lo[0])
    j_payne = gpp / (gp**2 + gpp**2)
    gp0, gpp0 = _compound_numpy(c, W10, T)
    j_small = gpp0 / (gp0**2 + gpp0**2)
    print(f"\nJ'' 10 Hz 60/70 °C: small strain {j_small[0]:.3g}/{j_small[-1]:.3g} 1/Pa, ", end="")
    print(f"10 % (Payne) {j_payne[0]:.3g}/{j_payne[-1]:.3g} 1/Pa")
    assert np.all((2.0e-7 <= j_payne) & (j_payne <= 4.5e-7))
    assert j_payne[0] == pytest.approx(3.2e-7, rel=0.05)
    assert j_payne[-1] == pytest.approx(3.4e-7, rel=0.05)
    assert np.all((1.0e-7 <= j_small) & (j_small <= 1.3e-7))  # "1.10e-7 and 1.17e-7"
    # the library: with_payne, and the convenience argument, give the same curve
    for strained in (c.with_payne(k, 0.1), rt.representative_compound(strain_amplitude=0.1)):
        assert strained.strain_amplitude == 0.1 and isinstance(strained.payne, rt.Kraus)
        assert strained.temperature_range == (-70.0, 300.0)
        np.testing.assert_allclose(strained.loss_compliance(W10, T), j_payne, rtol=1e-12)
    np.testing.assert_array_equal(rt.representative_compound(None).loss(W10, T), c.loss(W10, T))
    for bad in (-0.1, float("nan"), "x"):
        with pytest.raises(P, match="amplitude"):
            rt.representative_compound(strain_amplitude=bad)  # type: ignore[arg-type]


def test_docstring_examples_of_the_representative_compound_run() -> None:
    import doctest

    import rubbertrac_rs.material._compound as compound_module

    result = doctest.testmod(compound_module)
    assert result.attempted > 0 and result.failed == 0


# ------------------------------------------------------------------------------------------
# Payne effect: the Kraus model
# ------------------------------------------------------------------------------------------


def kraus_numpy(
    gamma: NDArray[np.float64],
    gc: float,
    m: float,
    g0: float,
    ginf: float,
    l_inf: float,
    l_max: float,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Kraus (1984) in its absolute form, as printed by Ulmer (1996)."""
    x = (gamma / gc) ** m
    return ginf + (g0 - ginf) / (1 + x**2), l_inf + 2 * (l_max - l_inf) * x / (1 + x**2)


@given(
    st.floats(1e-3, 0.3),
    st.floats(0.2, 2.0),
    st.floats(0.05, 1.0),
    st.floats(1.0, 5.0),
    st.floats(0.0, 1e-2),
    st.lists(st.floats(0.0, 2.0), min_size=1, max_size=20),
)
def test_kraus_factors_match_the_absolute_form(
    gc: float, m: float, r: float, q: float, ref: float, gam: list[float]
) -> None:
    k = rt.Kraus(gc, storage_ratio=r, loss_peak_ratio=q, m=m, reference_amplitude=ref)
    g = np.array(gam)
    sp, lo = kraus_numpy(g, gc, m, 1.0, r, 1.0, q)
    sp_ref, lo_ref = kraus_numpy(np.array([ref]), gc, m, 1.0, r, 1.0, q)
    np.testing.assert_allclose(k.storage_factor(g), sp / sp_ref, rtol=1e-13)
    np.testing.assert_allclose(k.loss_factor(g), lo / lo_ref, rtol=1e-13)
    assert float(k.storage_factor(ref)) == pytest.approx(1.0, rel=1e-15)
    assert float(k.loss_relative(gc)) == pytest.approx(q, rel=1e-13)
    assert float(k.storage_relative(0.0)) == 1.0 and float(k.loss_relative(0.0)) == 1.0


def test_kraus_fit_recovers_a_noisy_strain_sweep() -> None:
    rng = np.random.default_rng(3)
    g = np.logspace(-4, -0.3, 30)
    sp, lo = kraus_numpy(g, 0.02, 0.55, 9e6, 2.5e6, 0.6e6, 1.8e6)
    noise = 0.005  # 0.5 % measurement scatter
    sp, lo = (
        sp * (1 + noise * rng.standard_normal(g.size)),
        lo * (1 + noise * rng.standard_normal(g.size)),
    )
    f = rt.Kraus.fit(g, sp, lo)
    # With 0.5 % scatter on 30 points the parameters are determined to a few per cent; the
    # residuals are the scatter itself.
    assert f.model.gamma_c == pytest.approx(0.02, rel=0.08)
    assert f.model.m == pytest.approx(0.55, rel=0.08)
    assert f.model.storage_ratio == pytest.approx(2.5 / 9.0, rel=0.05)
    assert f.model.loss_peak_ratio == pytest.approx(3.0, rel=0.05)
    assert f.storage_rms < 2 * noise and f.loss_rms < 2 * noise
    assert f.model.reference_amplitude == g.min() and f.n == 30


def test_with_payne_scales_every_value_by_the_kraus_factors() -> None:
    k = rt.Kraus(0.02, storage_ratio=0.4, loss_peak_ratio=2.0, reference_amplitude=0.001)
    f = np.logspace(-2, 3, 40)
    table = rt.MasterCurve.from_table(
        f, 1e6 * (1 + f**0.3), 2e5 * (1 + f**0.2), t_ref=20.0, shift=rt.WLF(8.86, 101.6, 20.0)
    )
    for c in (rt.representative_compound(), table):
        p = c.with_payne(k, 0.05)
        assert p.strain_amplitude == 0.05 and p.payne is k and c.payne is None
        w, T = 2 * np.pi * np.logspace(-1, 2, 20), np.full(20, 25.0)
        a, b = c.evaluate(w, T), p.evaluate(w, T)
        np.testing.assert_allclose(b.storage, a.storage * k.storage_factor(0.05), rtol=1e-15)
        np.testing.assert_allclose(b.loss, a.loss * k.loss_factor(0.05), rtol=1e-15)
        # A second correction replaces the first; at the reference amplitude it is none.
        np.testing.assert_allclose(
            p.with_payne(k, 0.001).evaluate(w, T).storage, a.storage, rtol=1e-15
        )
    with pytest.raises(P, match="payne"):
        table.with_payne("kraus", 0.05)  # type: ignore[arg-type]
    for bad in (-0.1, float("nan"), "x"):
        with pytest.raises(P, match="amplitude"):
            table.with_payne(k, bad)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"gamma_c": 0.0}, "gamma_c"),
        ({"gamma_c": float("inf")}, "gamma_c"),
        ({"storage_ratio": 0.0}, "storage_ratio"),
        ({"storage_ratio": 1.5}, "storage_ratio"),
        ({"loss_peak_ratio": 0.9}, "loss_peak_ratio"),
        ({"m": 0.0}, "m must"),
        ({"m": 6.0}, "m must"),
        ({"reference_amplitude": -1e-3}, "reference_amplitude"),
        ({"gamma_c": "a"}, "gamma_c"),
    ],
)
def test_kraus_refuses_parameters_outside_their_domain(kwargs: dict[str, Any], match: str) -> None:
    args: dict[str, Any] = {"gamma_c": 0.02, "storage_ratio": 0.4, "loss_peak_ratio": 2.0}
    args.update(kwargs)
    with pytest.raises(P, match=match):
        rt.Kraus(**args)


def test_kraus_fit_refuses_bad_sweeps() -> None:
    g = np.logspace(-4, -1, 10)
    with pytest.raises(D, match="amplitude"):
        rt.Kraus(0.02, storage_ratio=0.4, loss_peak_ratio=2.0).storage_factor([-1.0])
    with pytest.raises(D, match="lengths"):
        rt.Kraus.fit(g, np.ones(9), np.ones(10))
    with pytest.raises(D, match="storage"):
        rt.Kraus.fit(g, -np.ones(10), np.ones(10))
    with pytest.raises(D, match="loss"):
        rt.Kraus.fit(g, np.ones(10), np.full(10, np.nan))
    with pytest.raises(I, match="distinct"):
        rt.Kraus.fit(np.repeat(g[:4], 3)[:10], np.ones(10), np.ones(10))


def test_values_that_overflow_are_refused_not_returned() -> None:
    f = np.logspace(-2, 3, 20)
    far = rt.MasterCurve.from_table(
        f,
        1e6 * (1 + f**0.3),
        1e5 * (1 + f**0.2),
        t_ref=20.0,
        shift=rt.Arrhenius(1e7, 20.0),
        extrapolate=True,
    )
    with pytest.raises(D, match="Loss is inf"):
        far.loss(1.0, -273.0)  # a_T = 10^(~10⁶): the extrapolated power law is ∞
    with pytest.raises(D, match="TanDelta"):
        rt.MasterCurve.from_prony(0.0, [1.0], [1.0], t_ref=0.0).tan_delta(1e-170, 0.0)
    with pytest.raises(D, match="overflows"):
        rt.MasterCurve.from_prony(1e308, [1e308, 1e308], [1.0, 2.0], t_ref=0.0)
    with pytest.raises(D, match="log_at"):
        rt.ShiftTable([0.0, 1.0], [1e308, -1e308])
    assert rt.WLF(8.0, 50.0, 0.0).log_at(1e308) == pytest.approx(-8.0)  # C1 (dT/(C2 + dT))
    with pytest.raises(D, match="decades"):
        rt.MasterCurve.fit_prony([1e-150, 1.0, 1e150], [1.0, 2.0, 3.0], [1.0, 2.0, 3.0], t_ref=0.0)


def _curves() -> list[Any]:
    f = np.logspace(-2, 3, 20)
    table = rt.MasterCurve.from_table(
        f, 1e6 * (1 + f**0.3), 1e5 * (1 + f**0.2), t_ref=20.0, shift=rt.WLF(8.86, 101.6, 20.0)
    )
    k = rt.Kraus(0.02, storage_ratio=0.4, loss_peak_ratio=2.0)
    c = rt.representative_compound()
    return [c, c.with_payne(k, 0.05), table, rt.MasterCurve.fit_prony(table)]


@pytest.mark.parametrize("i", range(4))
def test_curves_pickle_and_copy_to_the_same_values(i: int) -> None:
    import copy
    import pickle

    c = _curves()[i]
    w, T = np.logspace(-1, 3, 9), np.linspace(0.0, 40.0, 9)
    for c2 in (pickle.loads(pickle.dumps(c)), copy.deepcopy(c)):
        v, v2 = c.evaluate(w, T), c2.evaluate(w, T)
        np.testing.assert_array_equal(v2.storage, v.storage)
        np.testing.assert_array_equal(v2.loss, v.loss)
        assert (c2.t_ref, c2.kind, c2.strain_amplitude) == (c.t_ref, c.kind, c.strain_amplitude)
        assert (c2.fit is None) == (c.fit is None)


def test_curves_are_immutable_and_laws_pickle() -> None:
    import pickle

    c = rt.representative_compound()
    with pytest.raises(AttributeError, match="immutable"):
        c.t_ref = 99.0  # type: ignore[misc]
    for law in (rt.WLF(8.86, 101.6, 20.0), rt.Arrhenius(1e5, 0.0), rt.ShiftTable([0, 1], [1, 0])):
        back = pickle.loads(pickle.dumps(law))
        np.testing.assert_array_equal(back.log_at([0.0, 0.5]), law.log_at([0.0, 0.5]))
    fitted = rt.WLF.fit([40.0, 50.0, 60.0, 70.0], [0.0, -1.2, -2.2, -3.0], t_ref=40.0)
    assert pickle.loads(pickle.dumps(fitted)).fitted is not None


def test_a_curve_gives_back_its_terms_or_its_table() -> None:
    c = rt.representative_compound()
    terms = c.terms
    assert terms is not None and c.table is None
    g_inf, g, tau = terms
    w = np.logspace(-3, 12, 40)
    ref = prony_numpy(g_inf, g, tau, w)
    np.testing.assert_allclose(c.storage(w, 20.0), ref[0], rtol=1e-13)
    f = np.logspace(-2, 3, 20)
    t = rt.MasterCurve.from_table(
        f, 3e6 * (1 + f**0.3), 3e5 * (1 + f**0.2), t_ref=0.0, modulus="tensile"
    )
    tab = t.table
    assert tab is not None and t.terms is None
    np.testing.assert_allclose(tab[0], 2 * np.pi * f)
    np.testing.assert_allclose(tab[1], 1e6 * (1 + f**0.3))  # E/3


def test_errors_of_broadcast_operands_name_the_operands_own_index() -> None:
    c = rt.representative_compound()
    with pytest.raises(D, match=r"at index \(1, 0\) of omega \(point \(1, 0\) of the broadcast"):
        c.storage([[1.0], [-1.0], [2.0]], [20.0, 30.0, 40.0, 50.0])
    with pytest.raises(D, match=r"index \(1, 0\) of T \(point \(1, 0\)"):
        c.loss([1.0, 2.0], [[20.0], [-75.0]])


def test_a_declared_temperature_range_is_enforced_everywhere() -> None:
    c = rt.MasterCurve.from_prony(1e6, [1e8], [1e-6], t_ref=20.0, shift=rt.WLF(8.86, 101.6, 20.0))
    r = c.with_temperature_range(0.0, 40.0)
    assert c.temperature_range is None and r.temperature_range == (0.0, 40.0)
    np.testing.assert_array_equal(r.storage(1.0, [0.0, 40.0]), c.storage(1.0, [0.0, 40.0]))
    with pytest.raises(D, match="valid range 0"):
        r.storage(1.0, [10.0, 41.0])
    with pytest.raises(D, match="temperature_range"):
        c.with_temperature_range(30.0, 40.0)  # t_ref outside
    with pytest.raises(D, match="temperature_range"):
        c.with_temperature_range(40.0, 0.0)
    import pickle

    assert pickle.loads(pickle.dumps(r)).temperature_range == (0.0, 40.0)
    model = rt.FrictionModel(rt.Track(2.35, 1.18e-3, 4.2e-3), r, tau_s=1e6)
    with pytest.raises(D, match="valid range"):
        model.evaluate(3e5, 1.0, 50.0)
