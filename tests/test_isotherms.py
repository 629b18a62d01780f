"""Raw isotherms shifted into master curves, and shift laws fitted (docs/model.md §7).

References: isotherms cut from a known material (a Prony series under a known WLF law), whose
shifts must come back; ``scipy.optimize.curve_fit`` for the WLF and Arrhenius fits; and the
shared pyvisco sweep (``freq_user_raw.csv``) beside the shift factors that came with it
(``freq_raw__shift_factors.csv``, T_ref = −5 °C).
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
from scipy.optimize import curve_fit

P, D, I = rt.InvalidParameterError, rt.InvalidDataError, rt.InsufficientDataError  # noqa: E741
R = 8.31446261815324

# A broad relaxation spectrum over a rubbery plateau (a compound-like G*: 1 MPa … 1 GPa).
_LOG_TAU = np.arange(-12.0, 4.0, 0.25)
_G = 3e7 * np.exp(-0.5 * ((_LOG_TAU + 4.0) / 2.5) ** 2)
_G_INF = 1e6
_WLF = rt.WLF(8.86, 101.6, 20.0)


def prony_numpy(w: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    wt = np.multiply.outer(w, 10.0**_LOG_TAU)
    return _G_INF + np.sum(_G * wt**2 / (1 + wt**2), -1), np.sum(_G * wt / (1 + wt**2), -1)


def sweep(
    temps: NDArray[np.float64],
    log_at: NDArray[np.float64],
    log_bt: NDArray[np.float64] | None = None,
    noise: float = 0.0,
    seed: int = 0,
) -> tuple[NDArray[np.float64], ...]:
    """A temperature–frequency sweep, 0.1–100 Hz, 10 points per isotherm (as the pyvisco one):
    G*(ω, T) = b_T G*(ω a_T, T_ref), with lognormal noise of relative size ``noise``."""
    f = np.logspace(-1, 2, 10)
    rng = np.random.default_rng(seed)
    out: list[list[float]] = [[], [], [], []]
    for k, (t, la) in enumerate(zip(temps, log_at, strict=True)):
        gp, gpp = prony_numpy(2 * np.pi * f * 10.0**la)
        b = 1.0 if log_bt is None else 10.0 ** log_bt[k]
        gp, gpp = b * gp, b * gpp
        if noise:
            gp = gp * np.exp(noise * rng.normal(size=f.size))
            gpp = gpp * np.exp(noise * rng.normal(size=f.size))
        for lst, v in zip(out, (f, gp, gpp, np.full(f.size, t)), strict=True):
            lst.extend(v)
    return tuple(np.array(v) for v in out)


TEMPS = np.arange(-10.0, 61.0, 10.0)


@pytest.mark.parametrize("shift_on", ["storage", "loss", "both"])
def test_shifts_of_a_thermorheologically_simple_material_are_recovered(shift_on: str) -> None:
    # exact data: the only error is the log–log PCHIP of 10 points over 3 decades
    f, gp, gpp, t = sweep(TEMPS, _WLF.log_at(TEMPS))
    c = rt.MasterCurve.from_isotherms(f, gp, gpp, t, t_ref=20.0, shift_on=shift_on)
    fit = c.fit
    assert isinstance(fit, rt.IsothermFit) and fit.fitted and fit.anchor_temperature == 20.0
    assert isinstance(c.shift_factors, rt.ShiftTable) and c.shift is c.shift_factors
    np.testing.assert_allclose(c.shift_factors.temperature, TEMPS)
    np.testing.assert_allclose(c.shift_factors.log10_at, _WLF.log_at(TEMPS), atol=0.01)
    assert np.all(fit.mismatch < 0.01) and fit.counts == (10,) * TEMPS.size
    # the merged curve is the material's at T_ref, and at every T through its shift
    w = 2 * np.pi * np.logspace(-1, 2, 7)
    for T in TEMPS:
        want = prony_numpy(w * 10.0 ** _WLF.log_at(T))
        np.testing.assert_allclose(c.storage(w, T), want[0], rtol=0.03)
        np.testing.assert_allclose(c.loss(w, T), want[1], rtol=0.03)


def test_a_reference_between_isotherms_is_interpolated() -> None:
    f, gp, gpp, t = sweep(TEMPS, _WLF.log_at(TEMPS))
    c = rt.MasterCurve.from_isotherms(f, gp, gpp, t, t_ref=25.0)
    assert c.shift_factors is not None
    assert abs(c.shift_factors.log_at(25.0)) < 1e-12
    # against the law referred to 25 °C; PCHIP of log a_T over 10 K steps costs ≤ 0.03 decade
    want = _WLF.with_reference(25.0).log_at(TEMPS)
    np.testing.assert_allclose(c.shift_factors.log10_at, want, atol=0.03)


def test_noisy_isotherms_recover_the_shifts_to_the_noise() -> None:
    """1 % lognormal noise on every modulus: each pairwise shift is a least-squares estimate
    from ~14 overlapping points on slopes of 0.1–0.5 decade per decade, uncertain by about
    0.01/0.2/√14 ≈ 0.015 decade; errors add along the chain (3 steps each way)."""
    f, gp, gpp, t = sweep(TEMPS, _WLF.log_at(TEMPS), noise=0.01, seed=7)
    c = rt.MasterCurve.from_isotherms(f, gp, gpp, t, t_ref=20.0, shift_on="both")
    assert c.fit is not None and c.shift_factors is not None
    err = c.shift_factors.log10_at - _WLF.log_at(TEMPS)
    assert np.all(np.abs(err) < 0.1), err
    assert np.all(c.fit.mismatch < 0.03)  # ≈ the 1 % noise (0.0043 decade) × √2 and more


def test_vertical_shifts_temperature_and_fitted() -> None:
    tk = TEMPS + 273.15
    rouse = np.log10(tk / (20.0 + 273.15))
    f, gp, gpp, t = sweep(TEMPS, _WLF.log_at(TEMPS), log_bt=rouse)
    c = rt.MasterCurve.from_isotherms(f, gp, gpp, t, t_ref=20.0, vertical="temperature")
    assert c.fit is not None
    np.testing.assert_allclose(c.fit.log10_bt, rouse, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(c.fit.log10_at, _WLF.log_at(TEMPS), atol=0.01)
    # arbitrary vertical factors, fitted (the horizontal shift then superposes tan δ)
    bt = np.array([0.05, -0.03, 0.02, 0.0, 0.04, -0.02, 0.03, 0.01])
    f, gp, gpp, t = sweep(TEMPS, _WLF.log_at(TEMPS), log_bt=bt)
    c = rt.MasterCurve.from_isotherms(f, gp, gpp, t, t_ref=20.0, vertical="fit")
    assert c.fit is not None and c.fit.vertical == "fit" and c.fit.shift_on == "tan_delta"
    np.testing.assert_allclose(c.fit.log10_bt, bt, atol=0.01)
    np.testing.assert_allclose(c.fit.log10_at, _WLF.log_at(TEMPS), atol=0.02)


def test_a_given_shift_is_applied_not_fitted() -> None:
    f, gp, gpp, t = sweep(TEMPS, _WLF.log_at(TEMPS))
    c = rt.MasterCurve.from_isotherms(f, gp, gpp, t, t_ref=20.0, shift=_WLF)
    assert c.shift is _WLF and c.fit is not None and not c.fit.fitted
    assert c.shift_factors is not None
    np.testing.assert_array_equal(c.shift_factors.log10_at, _WLF.log_at(TEMPS))
    assert np.all(c.fit.mismatch < 0.01)
    with pytest.raises(D, match="shift"):
        rt.MasterCurve.from_isotherms(f, gp, gpp, t, t_ref=20.0, shift=rt.WLF(8.86, 101.6, 0.0))


def test_points_in_any_order_of_temperature_and_descending_frequencies() -> None:
    f, gp, gpp, t = sweep(TEMPS, _WLF.log_at(TEMPS))
    a = rt.MasterCurve.from_isotherms(f, gp, gpp, t, t_ref=20.0)
    order = np.arange(f.size).reshape(TEMPS.size, 10)[::-1, ::-1].ravel()  # hot first, ω down
    b = rt.MasterCurve.from_isotherms(f[order], gp[order], gpp[order], t[order], t_ref=20.0)
    assert a.shift_factors is not None and b.shift_factors is not None
    np.testing.assert_allclose(b.shift_factors.log10_at, a.shift_factors.log10_at, atol=1e-9)
    # merged table: strictly increasing ω, no two points closer than the merge width
    assert a.omega_range is not None and a.fit is not None
    assert sum(a.fit.merged) == f.size


# ------------------------------------------------------------------------------------------
# WLF and Arrhenius fits against scipy.optimize.curve_fit
# ------------------------------------------------------------------------------------------


@given(
    st.floats(5.0, 20.0),
    st.floats(50.0, 200.0),
    st.floats(-30.0, 60.0),
    st.integers(0, 2**32 - 1),
)
def test_wlf_fit_matches_curve_fit(c1: float, c2: float, t_ref: float, seed: int) -> None:
    rng = np.random.default_rng(seed)
    T = np.sort(t_ref - 0.4 * c2 + rng.uniform(0.0, 1.6 * c2, 12))
    y = rt.WLF(c1, c2, t_ref).log_at(T) + 0.05 * rng.normal(size=T.size)
    law = rt.WLF.fit(T, y, t_ref=t_ref)

    def model(x: Any, a: float, b: float) -> Any:
        return -a * (x - t_ref) / (b + x - t_ref)

    popt, pcov = curve_fit(model, T, y, p0=[law.c1, law.c2])
    assert law.fitted is not None
    assert law.c1 == pytest.approx(popt[0], rel=1e-5) and law.c2 == pytest.approx(popt[1], rel=1e-5)
    err = np.sqrt(np.diag(pcov))
    assert law.fitted.stderr["c1"] == pytest.approx(err[0], rel=1e-3)
    assert law.fitted.stderr["c2"] == pytest.approx(err[1], rel=1e-3)
    np.testing.assert_allclose(law.fitted.residuals, y - law.log_at(T), atol=1e-12)
    assert law.fitted.rms == pytest.approx(np.sqrt(np.mean(law.fitted.residuals**2)))


@given(st.floats(2e4, 4e5), st.floats(-50.0, 100.0), st.integers(0, 2**32 - 1))
def test_arrhenius_fit_matches_curve_fit(ea: float, t_ref: float, seed: int) -> None:
    rng = np.random.default_rng(seed)
    T = t_ref + np.linspace(-40.0, 40.0, 9)
    y = rt.Arrhenius(ea, t_ref).log_at(T) + 0.05 * rng.normal(size=T.size)
    law = rt.Arrhenius.fit(T, y, t_ref=t_ref)

    def model(x: Any, e: float) -> Any:
        return e / (R * np.log(10)) * (1 / (x + 273.15) - 1 / (t_ref + 273.15))

    popt, pcov = curve_fit(model, T, y, p0=[ea])
    assert law.fitted is not None
    assert law.activation_energy == pytest.approx(popt[0], rel=1e-6)
    assert law.fitted.stderr["activation_energy"] == pytest.approx(np.sqrt(pcov[0, 0]), rel=1e-4)


def test_shift_fits_read_t_ref_from_the_zero_and_refuse_what_is_not_their_law() -> None:
    T = np.array([-20.0, 0.0, 20.0, 40.0, 60.0])
    law = rt.WLF.fit(T, _WLF.with_reference(0.0).log_at(T))
    assert law.t_ref == 0.0 and law.c1 == pytest.approx(_WLF.with_reference(0.0).c1, rel=1e-6)
    with pytest.raises(rt.ConvergenceError, match="C2"):
        rt.WLF.fit(T, -0.1 * T, t_ref=0.0)  # linear in T: C2 → ∞
    with pytest.raises(rt.ConvergenceError, match="not > 0"):
        rt.Arrhenius.fit(T, 0.1 * T, t_ref=0.0)  # rising with T
    with pytest.raises(P, match="t_ref"):
        rt.WLF.fit(T, -0.1 * T + 1.0)  # no zero to take T_ref from


# ------------------------------------------------------------------------------------------
# The shared pyvisco sweep (EMS-CA, tensile, MPa, Hz, °C; 21 isotherms −50 … 100 °C)
# ------------------------------------------------------------------------------------------


def _raw(data_dir: Path) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    d = data_dir / "pyvisco"
    raw = np.loadtxt(d / "freq_user_raw.csv", delimiter=",", skiprows=2, encoding="utf-8-sig")
    ref = np.loadtxt(
        d / "freq_raw__shift_factors.csv", delimiter=",", skiprows=2, encoding="utf-8-sig"
    )
    return raw, ref[np.argsort(ref[:, 0])]


def test_pyvisco_sweep_shift_factors_beside_the_reference(data_dir: Path) -> None:
    """Our shifts of ``freq_user_raw.csv`` beside ``freq_raw__shift_factors.csv`` (T_ref −5 °C).

    The reference came with the instrument's export; its method is not stated. Ours superpose
    E′ (``shift_on="storage"``, the default, as pyvisco and instrument software do: in this
    polymer's glassy region E″ has a secondary relaxation and an artefact at 100 Hz that do
    not superpose, see below). Bounds, from the measured differences:

    * Transition and rubbery side, T ≥ 10 °C (E′ falls by 3–20 % per decade: the shift is well
      determined): each step between neighbours within 0.25 decade of the reference's
      (measured: −0.23 … +0.18; ours are systematically ~0.15 decade per step smaller above
      40 °C, 10 % of the step), and the accumulated log a_T within 1 decade of the reference's
      26 (measured ≤ 0.81).
    * Glassy side, T < 10 °C: E′ changes by only ~2 % per decade (slope 0.005–0.02 decade per
      decade), so 0.3 % of scatter moves a pairwise shift by ~0.3 decade, and the coldest
      isotherm's first point is 6 % low (an equilibration outlier of the kind pyvisco drops):
      each step within 1.5 decades (measured ≤ 1.27, at −50 → −42 °C), the accumulated
      difference within 1.5 decades of the reference's 11 (measured ≤ 1.37).
    * Superposing E″ as well fails there by construction: the glassy E″ isotherms nearly
      coincide unshifted (measured: shifts ~0, 10 decades off the reference at −50 °C).
    """
    raw, ref = _raw(data_dir)
    f, e1, e2, T = raw[:, 0], raw[:, 1] * 1e6, raw[:, 2] * 1e6, raw[:, 3]
    c = rt.MasterCurve.from_isotherms(f, e1, e2, T, t_ref=-5.0, modulus="tensile")
    fit, sf = c.fit, c.shift_factors
    assert isinstance(fit, rt.IsothermFit) and sf is not None
    assert sf.temperature.size == 21 and fit.counts == (10,) * 21
    # the isotherm means are the reference's temperatures, rounded
    assert np.all(np.abs(sf.temperature - ref[:, 0]) < 0.6)
    diff = sf.log10_at - ref[:, 1]
    step = np.diff(sf.log10_at) - np.diff(ref[:, 1])
    print("\n   T (°C)  T_ref-table  log a_T ours  reference   difference  mismatch")
    for k in range(21):
        print(
            f"  {sf.temperature[k]:7.2f}  {ref[k, 0]:7.0f}  {sf.log10_at[k]:11.3f}  "
            f"{ref[k, 1]:10.2f}  {diff[k]:10.3f}  {fit.mismatch[k]:8.4f}"
        )
    hot = ref[:, 0] >= 10.0
    hot_steps = hot[1:] & hot[:-1]
    print("steps T >= 10 °C, ours − reference:", np.round(step[hot_steps], 3).tolist())
    assert np.all(np.abs(step[hot_steps]) < 0.25)
    assert np.all(np.abs(diff[hot]) < 1.0)
    assert np.all(np.abs(step[~hot_steps]) < 1.5)
    assert np.all(np.abs(diff[~hot]) < 1.5)
    assert np.all(fit.mismatch < 0.02)  # E′ superposes to 2 % rms pair by pair (measured ≤ 0.8 %)
    # the merged master curve: the 3 decades of the sweep plus the 28.3 decades of shift
    # (reference: 30.1), evaluable through its shift at the isotherm temperatures
    lo, hi = c.omega_range or (1.0, 1.0)
    assert np.log10(hi / lo) == pytest.approx(3.0 + sf.log10_at[0] - sf.log10_at[-1], abs=1e-6)
    assert c.storage(2 * np.pi * 1.0, 20.0) > 0
    # superposing G″ as well: the glassy side collapses (the failure named above)
    both = rt.MasterCurve.from_isotherms(
        f, e1, e2, T, t_ref=-5.0, modulus="tensile", shift_on="both"
    )
    assert both.shift_factors is not None
    assert abs(both.shift_factors.log10_at[0]) < 2.0 < ref[0, 1]


def test_wlf_and_arrhenius_fits_of_the_pyvisco_shifts(data_dir: Path) -> None:
    """WLF holds above T_g, not over the whole range; below, the shifts are Arrhenius-like.

    * Whole range (−50 … 100 °C, T_ref = −5 °C): WLF gives C₁ ≈ 114, C₂ ≈ 490 K (ours; the
      reference: 120, 524 K), physically meaningless constants with residuals of 0.8 decade
      (reference 0.45) that snake systematically: the glassy side (below T_g ≈ 50 °C, the E″
      peak of the sweep) is not a WLF region.
    * Above T_g, T ≥ 40 °C referred to 55 °C: C₁ = 13.9 ± 0.4, C₂ = 83 ± 3 K (reference
      shifts: 18.6, 99 K), rms 0.05 decade (0.08) — "universal"-like constants (17.4, 51.6 K
      at T_g) and residuals at the noise.
    * Glassy side, T ≤ 10 °C, Arrhenius: E_a = 285 ± 13 kJ/mol (reference 286 ± 2 kJ/mol),
      typical of a sub-T_g (β) process.
    """
    raw, ref = _raw(data_dir)
    f, e1, e2, T = raw[:, 0], raw[:, 1] * 1e6, raw[:, 2] * 1e6, raw[:, 3]
    sf = rt.MasterCurve.from_isotherms(f, e1, e2, T, t_ref=-5.0, modulus="tensile").shift_factors
    assert sf is not None
    results: dict[str, Any] = {}
    for name, (t, la) in {
        "ours": (sf.temperature, sf.log10_at),
        "ref": (ref[:, 0], ref[:, 1]),
    }.items():
        whole = rt.WLF.fit(t, la, t_ref=-5.0)
        above = rt.ShiftTable(t[t >= 39.0], la[t >= 39.0]).with_reference(55.0)
        hot = rt.WLF.fit(above.temperature, above.log10_at, t_ref=55.0)
        cold = rt.Arrhenius.fit(t[t <= 10.5], la[t <= 10.5], t_ref=-5.0)
        assert whole.fitted and hot.fitted and cold.fitted
        results[name] = {
            "whole WLF (c1, c2, rms)": (whole.c1, whole.c2, whole.fitted.rms),
            "T>=40 WLF@55 (c1, c2, stderr, rms)": (
                hot.c1,
                hot.c2,
                hot.fitted.stderr,
                hot.fitted.rms,
            ),
            "T<=10 Arrhenius (Ea kJ/mol, stderr, rms)": (
                cold.activation_energy / 1e3,
                cold.fitted.stderr["activation_energy"] / 1e3,
                cold.fitted.rms,
            ),
        }
        # the whole-range law: constants far from any WLF region, residuals ≫ the noise
        assert whole.c2 > 300 and whole.fitted.rms > 0.3
        # above T_g: WLF to the noise, constants of the usual size
        assert 8 < hot.c1 < 25 and 50 < hot.c2 < 150 and hot.fitted.rms < 0.1
        # glassy side: one activation energy
        assert 2.5e5 < cold.activation_energy < 3.2e5
    print("\nshift-law fits of the pyvisco sweep:", results)
    # ours and the reference agree on the glassy activation energy within 5 %
    ea = [results[k]["T<=10 Arrhenius (Ea kJ/mol, stderr, rms)"][0] for k in ("ours", "ref")]
    assert ea[0] == pytest.approx(ea[1], rel=0.05)


def test_the_bundled_sweep_is_an_example(data_dir: Path) -> None:
    # the installed package's own copy (a wheel install has no repository path)
    path = rt.example_path("pyvisco-raw")
    assert path.name == "freq_user_raw.csv" and path.parent.name == "pyvisco"
    assert path.read_bytes() == (data_dir / "pyvisco" / "freq_user_raw.csv").read_bytes()
    assert rt.example_path("pyvisco-master").is_file()
    assert (data_dir / "pyvisco" / "freq_raw__shift_factors.csv").is_file()
    assert (data_dir / "pyvisco" / "LICENSE").is_file()


def test_isotherms_that_do_not_fix_their_shift_are_refused() -> None:
    # moduli flat in frequency match equally at every shift: the best "shift" would be the
    # edge of the search range, which must not come back as a shift factor
    f = np.tile(np.logspace(-1, 2, 10), 5)
    T = np.repeat([0.0, 10.0, 20.0, 30.0, 40.0], 10)
    with pytest.raises(rt.ConvergenceError, match="edge of the admissible range"):
        rt.MasterCurve.from_isotherms(f, np.full(50, 1e6), np.full(50, 1e5), T, t_ref=20.0)


@pytest.mark.parametrize("vertical", ["temperature", "fit"])
def test_a_vertically_shifted_curve_returns_the_measured_moduli_at_every_isotherm(
    vertical: str,
) -> None:
    # isotherms of a known curve with the Rouse factor b_T = T/T_ref: the master curve carries
    # b_T, so G*(ω, T) = b_T G*(ω a_T, T_ref) reproduces every measured point (the residual is
    # the PCHIP of the merged table: measured 2e-4 in G′, 5e-4 in G″)
    c0 = rt.representative_compound()
    T = np.repeat(np.arange(-40.0, 81.0, 10.0), 13)
    f = np.tile(np.logspace(-1, 2, 13), 13)
    w = 2 * np.pi * f
    bt = (T + 273.15) / (20.0 + 273.15)
    gp, gpp = bt * c0.storage(w, T), bt * c0.loss(w, T)
    m = rt.MasterCurve.from_isotherms(f, gp, gpp, T, t_ref=20.0, vertical=vertical)
    np.testing.assert_allclose(m.storage(w, T), gp, rtol=2e-3)
    np.testing.assert_allclose(m.loss(w, T), gpp, rtol=5e-3)
    if vertical == "fit":  # a fitted b_T is known over the isotherms' range only
        with pytest.raises(rt.InvalidDataError, match="vertical shift"):
            m.storage(1.0, 90.0)
