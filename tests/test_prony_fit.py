"""Prony series fitted by non-negative least squares (docs/model.md §7), against SciPy and
closed forms.

References: ``scipy.optimize.nnls`` for the NNLS core (an independent Lawson–Hanson in
Fortran/C), the textbook Prony sums written out in NumPy, and a Kramers–Kronig estimate in
NumPy to explain the accuracy reached on the shared pyvisco master curve.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
import rubbertrac_rs as rt
from hypothesis import given
from hypothesis import strategies as st
from numpy.typing import NDArray
from rubbertrac_rs import _core
from scipy.optimize import nnls as scipy_nnls

P, D, I = rt.InvalidParameterError, rt.InvalidDataError, rt.InsufficientDataError  # noqa: E741


def prony_numpy(
    g_inf: float, g: NDArray[np.float64], tau: NDArray[np.float64], w: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """G′, G″ of a generalised Maxwell model at angular frequencies ``w`` (textbook form)."""
    wt = np.multiply.outer(w, tau)
    return g_inf + np.sum(g * wt**2 / (1 + wt**2), -1), np.sum(g * wt / (1 + wt**2), -1)


# ------------------------------------------------------------------------------------------
# NNLS against SciPy
# ------------------------------------------------------------------------------------------


@st.composite
def nnls_problems(draw: st.DrawFn) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    m = draw(st.integers(1, 25))
    n = draw(st.integers(1, 10))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    a = rng.normal(size=(m, n)) * 10.0 ** rng.uniform(-2, 2, size=n)  # columns of mixed scale
    b = rng.normal(size=m) * draw(st.sampled_from([1e-3, 1.0, 1e3]))
    return np.ascontiguousarray(a), b


@given(nnls_problems())
def test_nnls_matches_scipy_on_small_random_problems(problem: Any) -> None:
    a, b = problem
    r = _core.nnls(a, b)
    x, rnorm = r.x, r.residual_norm
    xs, rs = scipy_nnls(a, b)
    assert np.all(x >= 0.0)
    # the minimum of the residual is unique even where x is not (rank-deficient A)
    assert rnorm == pytest.approx(rs, rel=1e-8, abs=1e-10 * np.linalg.norm(b))
    assert rnorm == pytest.approx(
        np.linalg.norm(a @ x - b), rel=1e-9, abs=1e-13 * np.linalg.norm(b)
    )
    # KKT conditions: w = Aᵀ(b − Ax) ≤ 0 where x = 0, = 0 where x > 0
    w = a.T @ (b - a @ x)
    scale = np.abs(a).sum(0).max() * max(np.linalg.norm(b), 1e-300)
    assert np.all(w[x == 0] <= 1e-9 * scale)
    assert np.all(np.abs(w[x > 0]) <= 1e-9 * scale)
    m, n = a.shape
    if m >= n and np.linalg.cond(a) < 1e6:  # full column rank: x itself is unique
        np.testing.assert_allclose(x, xs, rtol=1e-7, atol=1e-9 * np.abs(xs).max(initial=1.0))


def test_nnls_refuses_bad_shapes_and_values() -> None:
    with pytest.raises(D, match=r"^b"):
        _core.nnls(np.ones((3, 2)), np.ones(2))
    with pytest.raises(D, match=r"^A"):
        _core.nnls(np.array([[1.0, np.nan]]), np.ones(1))
    with pytest.raises(D, match=r"^A"):
        _core.nnls(np.ones((0, 2)), np.ones(0))


# ------------------------------------------------------------------------------------------
# Recovery of known Prony series
# ------------------------------------------------------------------------------------------


def _dense_table(
    g_inf: float, g: NDArray[np.float64], tau: NDArray[np.float64], lo: float, hi: float
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    w = np.logspace(lo, hi, int(round((hi - lo) * 40)) + 1)  # 40/decade: PCHIP error ~1e-7
    gp, gpp = prony_numpy(g_inf, g, tau, w)
    return w, gp, gpp


def test_fit_recovers_a_series_whose_times_lie_on_the_grid() -> None:
    # ω over 1e-4 … 1e4 rad/s, 1 per decade: the candidate τ are 1e-5 … 1e5 s exactly (the
    # data's 1/ω range and one decade beyond each end)
    g_inf, g, tau = 2e6, np.array([3e8, 5e7, 1e7]), np.array([1e-3, 1e-1, 1e1])
    w, gp, gpp = _dense_table(g_inf, g, tau, -4.0, 4.0)
    c = rt.MasterCurve.fit_prony(w, gp, gpp, t_ref=20.0, unit="rad/s", terms_per_decade=1.0)
    f = c.fit
    assert isinstance(f, rt.PronyFit) and c.kind == "prony"
    np.testing.assert_allclose(f.tau_grid, np.logspace(-5, 5, 11), rtol=1e-12)
    # the only error left is the log–log PCHIP of the 40-per-decade table (≤ 1e-6 relative)
    assert f.rms_storage < 1e-6 and f.rms_loss < 1e-6, f
    assert f.g_inf == pytest.approx(g_inf, rel=1e-4)
    big = f.g_i > 1e-4 * g.max()
    np.testing.assert_allclose(f.tau_i[big], tau, rtol=1e-12)
    np.testing.assert_allclose(f.g_i[big], g, rtol=1e-4)
    # the result evaluates like the NumPy formula of its own terms
    x = np.logspace(-5, 5, 31)
    want = prony_numpy(f.g_inf, f.g_i, f.tau_i, x)
    np.testing.assert_allclose(c.storage(x, 20.0), want[0], rtol=1e-12)
    np.testing.assert_allclose(c.loss(x, 20.0), want[1], rtol=1e-12)


@given(
    st.floats(-2.0, 2.0),
    st.floats(0.7, 3.0),
    st.floats(0.0, 1.0),
    st.floats(1e-3, 1.0),
)
def test_fit_approximates_a_broad_spectrum_off_the_grid_to_a_fraction_of_a_percent(
    centre: float, width: float, offset: float, rubbery: float
) -> None:
    """A log-normal relaxation spectrum (centre, width in decades) sampled at 8 times per
    decade that are not on the grid, over a rubbery plateau G∞ = 1e-3 … 1 × Σg (crosslinked
    rubber), seen over ω = 1e-4 … 1e4 rad/s inside its support: two candidates per decade
    reproduce it to under 1 % rms (measured worst in 400 examples: 0.4 %) and 5 % at worst
    (measured 2.8 %: NNLS solutions are sparse, and the chosen terms leave a ripple).

    Not drawn: isolated Maxwell terms half-way between grid points (a lone term at 10^1.75 s
    over G∞: 7 % in G′, 24 % in G″ in the tails, where two neighbours cannot match g, gτ and
    g/τ at once) and no G∞ (the terminal G′ ∝ ω² spans many decades of relative error).
    """
    log_tau = np.arange(-6.0, 6.0, 0.125) + offset * 0.125
    tau = 10.0**log_tau
    g = 1e8 * np.exp(-0.5 * ((log_tau - centre) / width) ** 2)
    g_inf = rubbery * g.sum()
    w, gp, gpp = _dense_table(g_inf, g, tau, -4.0, 4.0)
    c = rt.MasterCurve.fit_prony(w, gp, gpp, t_ref=0.0, unit="rad/s")
    f = c.fit
    assert f is not None and f.terms_per_decade == 2.0
    assert f.rms_storage < 1e-2 and f.rms_loss < 1e-2, (f.rms_storage, f.rms_loss)
    assert f.max_storage < 5e-2 and f.max_loss < 5e-2, (f.max_storage, f.max_loss)
    # at the table's own 40-per-decade points the error is the one reported at the 20-per-
    # decade samples, to the sampling
    err = np.sqrt(np.mean((c.loss(w, 0.0) / gpp - 1.0) ** 2))
    assert err == pytest.approx(f.rms_loss, rel=0.2, abs=1e-4)


def test_fit_of_a_curve_equals_the_fit_of_its_arrays_and_keeps_its_shift() -> None:
    w, gp, gpp = _dense_table(1e6, np.array([1e8, 1e7]), np.array([1e-2, 1e1]), -3.0, 3.0)
    wlf = rt.WLF(8.86, 101.6, 20.0)
    table = rt.MasterCurve.from_table(
        w / (2 * np.pi), 3 * gp, 3 * gpp, t_ref=20.0, modulus="tensile", shift=wlf
    )
    a = rt.MasterCurve.fit_prony(table)
    b = rt.MasterCurve.fit_prony(
        w / (2 * np.pi), 3 * gp, 3 * gpp, t_ref=20.0, modulus="tensile", shift=wlf
    )
    assert a.shift is wlf and b.shift == wlf
    assert a.fit is not None and b.fit is not None
    np.testing.assert_array_equal(a.fit.g_i, b.fit.g_i)
    assert a.storage(1.0, 40.0) == b.storage(1.0, 40.0)


# ------------------------------------------------------------------------------------------
# The shared pyvisco master curve (EMS-CA, tensile, MPa, Hz, T_ref = −5 °C)
# ------------------------------------------------------------------------------------------


def _pyvisco_master(data_dir: Path) -> NDArray[np.float64]:
    """The master curve with its repeated frequency merged: rows 162 and 163 both have
    f = 10^3.2 Hz (4e-15 apart, two overlapping isotherm segments with E′ 5 % apart); they are
    replaced by their log–log midpoint (geometric mean of f, E′, E″)."""
    m = np.loadtxt(data_dir / "pyvisco" / "freq_user_master.csv", delimiter=",", skiprows=2)
    assert m[163, 0] == pytest.approx(m[162, 0], rel=1e-12)
    return np.vstack([m[:162], np.sqrt(m[162] * m[163]), m[164:]])


def test_prony_fit_of_the_pyvisco_master_curve(data_dir: Path) -> None:
    """Accuracy reached on real data, and why it is not better.

    Fitted jointly, G′ and G″ of this master curve agree with one Prony series to 18 % rms
    (G′) and 13 % rms (G″) at its 206 frequencies (measured: 0.176 / 0.132 at the samples,
    0.192 / 0.155 at the nodes, 2 candidates per decade; 1 per decade gives the same). Each
    alone is fitted to 1.4 % and 2.9 %. The limit is the data: by the first-order
    Kramers–Kronig relation G″ ≈ (π/2) G′ d ln G′/d ln ω, the table's own E′ implies an E″
    of about half the one it lists (implied/listed: median 0.55, quartiles 0.35 and 0.76;
    0.2–0.4 on the rubbery plateau, where E′ is flat to 1.5 % per decade but tan δ = 0.11),
    so no G′, G″ pair from one relaxation spectrum (any
    generalised Maxwell model) can match both. The bounds are the measured values + 15 %.
    """
    m = _pyvisco_master(data_dir)
    f, e1, e2 = m[:, 0], m[:, 1] * 1e6, m[:, 2] * 1e6
    c = rt.MasterCurve.fit_prony(f, e1, e2, t_ref=-5.0, modulus="tensile")
    fit = c.fit
    assert isinstance(fit, rt.PronyFit)
    w = 2 * np.pi * f
    es, el = c.storage(w, -5.0) / (e1 / 3) - 1, c.loss(w, -5.0) / (e2 / 3) - 1
    nodes = {
        "rms_storage": float(np.sqrt(np.mean(es**2))),
        "max_storage": float(np.abs(es).max()),
        "rms_loss": float(np.sqrt(np.mean(el**2))),
        "max_loss": float(np.abs(el).max()),
    }
    # the fit alone to G′ (G″ weighted 1e-6) and to G″, in NumPy/SciPy with the same grid
    x = np.multiply.outer(w, fit.tau_grid)
    gp_rows = np.hstack([np.ones((w.size, 1)), x**2 / (1 + x**2)]) / (e1[:, None] / 3)
    gpp_rows = np.hstack([np.zeros((w.size, 1)), x / (1 + x**2)]) / (e2[:, None] / 3)
    alone = {}
    for name, a in (
        ("storage", np.vstack([gp_rows, 1e-6 * gpp_rows])),
        ("loss", np.vstack([1e-6 * gp_rows, gpp_rows])),
    ):
        s = np.linalg.norm(a, axis=0)
        coef = scipy_nnls(a / s, np.ones(a.shape[0]))[0] / s
        rows = gp_rows if name == "storage" else gpp_rows
        alone[name] = float(np.sqrt(np.mean((rows @ coef - 1.0) ** 2)))
    # Kramers–Kronig, first order: G″ ≈ (π/2) G′ d ln G′/d ln ω, the slope by least squares
    # over ±0.5 decade (the data are too noisy for point-to-point differences)
    lf, le = np.log10(f), np.log10(e1)
    kk = []
    for i in range(f.size):
        near = np.abs(lf - lf[i]) <= 0.5
        if near.sum() >= 4 and -11 < lf[i] < 13:
            kk.append(np.pi / 2 * np.polyfit(lf[near], le[near], 1)[0] * e1[i] / e2[i])
    results = {
        "terms kept": int(fit.g_i.size),
        "candidates": int(fit.tau_grid.size),
        "samples": (fit.rms_storage, fit.max_storage, fit.rms_loss, fit.max_loss),
        "nodes": nodes,
        "alone rms": alone,
        "KK ratio quartiles": np.percentile(kk, [25, 50, 75]).round(2).tolist(),
    }
    print("\npyvisco master curve, Prony fit:", results)
    assert fit.rms_storage < 0.20 and fit.rms_loss < 0.16
    assert nodes["rms_storage"] < 0.22 and nodes["rms_loss"] < 0.18
    assert nodes["max_storage"] < 0.60 and nodes["max_loss"] < 0.34
    assert alone["storage"] < 0.02 and alone["loss"] < 0.04
    assert np.median(kk) < 0.75  # E″ above what E′ implies: the cause, shown independently
    # the same problem solved by SciPy: the table sampled log-uniformly at 20 per decade
    # (ends included), relative rows of G′ and G″, columns scaled, scipy.optimize.nnls
    table = rt.MasterCurve.from_table(f, e1, e2, t_ref=-5.0, modulus="tensile")
    lo, hi = np.log10(table.omega_range or (1.0, 1.0))
    n = int(np.ceil((hi - lo) * 20.0))
    ws = 10.0 ** (lo + (hi - lo) * np.arange(n + 1) / n)
    ws[-1] = 10.0**hi
    sp, sl = table.storage(ws, -5.0), table.loss(ws, -5.0)
    xs = np.multiply.outer(ws, fit.tau_grid)
    a = np.vstack(
        [
            np.hstack([np.ones((ws.size, 1)), xs**2 / (1 + xs**2)]) / sp[:, None],
            np.hstack([np.zeros((ws.size, 1)), xs / (1 + xs**2)]) / sl[:, None],
        ]
    )
    scale = np.linalg.norm(a, axis=0)
    coef = scipy_nnls(a / scale, np.ones(a.shape[0]))[0] / scale
    res = a @ coef - 1.0
    assert fit.n_points == ws.size
    assert fit.rms_storage == pytest.approx(np.sqrt(np.mean(res[: ws.size] ** 2)), rel=1e-6)
    assert fit.rms_loss == pytest.approx(np.sqrt(np.mean(res[ws.size :] ** 2)), rel=1e-6)
    # loss_weight = 0 fits G′ alone: the G′ rows of the same problem, in SciPy
    g_only = rt.MasterCurve.fit_prony(f, e1, e2, t_ref=-5.0, modulus="tensile", loss_weight=0.0)
    assert g_only.fit is not None and g_only.fit.loss_weight == 0.0
    top = a[: ws.size] / np.linalg.norm(a[: ws.size], axis=0)
    res0 = top @ scipy_nnls(top, np.ones(ws.size))[0] - 1.0
    assert g_only.fit.rms_storage == pytest.approx(np.sqrt(np.mean(res0**2)), rel=1e-6)
    assert g_only.fit.rms_storage < 0.02 < 0.3 < g_only.fit.rms_loss
    # and weighting G″ up trades G′ error for G″ error
    g2 = rt.MasterCurve.fit_prony(f, e1, e2, t_ref=-5.0, modulus="tensile", loss_weight=3.0).fit
    assert g2 is not None and g2.rms_loss < fit.rms_loss and g2.rms_storage > fit.rms_storage
    # every term non-negative, the series evaluates like the NumPy formula
    assert fit.g_inf >= 0 and np.all(fit.g_i > 0)
    want = prony_numpy(fit.g_inf, fit.g_i, fit.tau_i, w)
    np.testing.assert_allclose(c.storage(w, -5.0), want[0], rtol=1e-11)
    np.testing.assert_allclose(c.loss(w, -5.0), want[1], rtol=1e-11)


# ------------------------------------------------------------------------------------------
# Bad input
# ------------------------------------------------------------------------------------------

_W = np.logspace(0, 3, 7)
_G1, _G2 = 1e6 * _W**0.2, 1e5 * _W**0.1


@pytest.mark.parametrize(
    ("kwargs", "kind", "match"),
    [
        ({"terms_per_decade": 0.0}, P, "terms_per_decade"),
        ({"terms_per_decade": 11.0}, P, "terms_per_decade"),
        ({"terms_per_decade": np.nan}, P, "terms_per_decade"),
        ({"loss_weight": -1.0}, P, "loss_weight"),
        ({"loss_weight": np.inf}, P, "loss_weight"),
        ({"t_ref": None}, P, "t_ref"),
        ({"storage": None}, P, "storage"),
        ({"loss": -_G2}, D, "loss"),
        ({"frequency": _W[[0, 2, 1, 3, 4, 5, 6]]}, D, "frequency"),
        ({"unit": "kHz"}, P, "unit"),
    ],
)
def test_fit_prony_refuses_bad_input(kwargs: dict[str, Any], kind: Any, match: str) -> None:
    args: dict[str, Any] = {"frequency": _W, "storage": _G1, "loss": _G2, "t_ref": 0.0} | kwargs
    with pytest.raises(kind, match=match):
        rt.MasterCurve.fit_prony(
            args.pop("frequency"), args.pop("storage"), args.pop("loss"), **args
        )


def test_fit_prony_refuses_a_prony_curve_and_arrays_beside_a_curve() -> None:
    prony = rt.MasterCurve.from_prony(1e6, [1e7], [1.0], t_ref=0.0)
    with pytest.raises(P, match="table"):
        rt.MasterCurve.fit_prony(prony)
    table = rt.MasterCurve.from_table(_W, _G1, _G2, t_ref=0.0)
    with pytest.raises(P, match="storage"):
        rt.MasterCurve.fit_prony(table, _G1, _G2)
    with pytest.raises(P, match="t_ref"):
        rt.MasterCurve.fit_prony(table, t_ref=5.0)


def test_fit_represents_the_spectrum_just_beyond_the_data() -> None:
    """A broad Prony spectrum (the representative compound) seen over 11 decades only: the
    terms just outside the measured range shape its ends. With the grid reaching a decade
    beyond the data the refit matches to 0.2 % everywhere (measured 0.07 % in G′, 0.17 % in
    G″ by SciPy's NNLS on the same grid); without the margin the top frequency was 9 % off."""
    c0 = rt.representative_compound()
    f = np.logspace(-3, 8, 221)
    w = 2 * np.pi * f
    gp, gpp = c0.storage(w, 20.0), c0.loss(w, 20.0)
    c = rt.MasterCurve.fit_prony(f, gp, gpp, t_ref=20.0)
    assert c.fit is not None
    assert c.fit.max_storage < 2e-3 and c.fit.max_loss < 2e-3, c.fit
    np.testing.assert_allclose(c.storage(w, 20.0), gp, rtol=2e-3)
    np.testing.assert_allclose(c.loss(w, 20.0), gpp, rtol=2e-3)
