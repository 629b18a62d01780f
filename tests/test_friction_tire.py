"""The hand-over of the friction model to the brush tire (issue 5 → issue 4): μ–slip curves
from the compound and the track (FrictionModel.tire), against independent SciPy quadrature."""

from __future__ import annotations

import numpy as np
import pytest
import rubbertrac_rs as rt
from scipy.integrate import quad

GEOM = (4000.0, 0.15, 0.2, 3e7)  # F_z (N), l (m), w (m), k_x (N/m³)


@pytest.fixture(scope="module")
def model() -> rt.FrictionModel:
    return rt.FrictionModel(
        rt.Track(2.35, 1.18e-3, 4.2e-3), rt.representative_compound(), tau_s=1e6
    )


def test_locked_wheel_is_the_patch_average_of_the_kinetic_friction(model: rt.FrictionModel) -> None:
    # S = 1: the whole patch slides at v_x, so μ = (3/2) ∫ μ_k(p(x), v_x) 4x(1 − x) dx with
    # p(x) = 4 p_m x(1 − x) (Eqs. 18, 24–27), computed here by quad on the model itself. The
    # tire samples μ_k at 40 pressures per decade (PCHIP in log–log: ~1e-6) and continues it
    # below 1e-3 p_m, where the patch ends carry < 1e-6 of the load.
    vx, T = 20.0, 20.0
    tire = model.tire(*GEOM, mu_s=1.2, vehicle_speed=vx, temperature=T)
    pm = tire.p_m

    def integrand(x: float) -> float:
        p = 4 * pm * x * (1 - x)
        return float(model.evaluate(p, vx, T).mu) * 4 * x * (1 - x)

    lo = 2.6e-4  # p(lo) ≈ 1e-3 p_m
    ref = 1.5 * quad(integrand, lo, 1 - lo, epsabs=0, epsrel=1e-9, limit=200)[0]
    got = tire.curve([1.0])
    assert float(got.mu[0]) == pytest.approx(ref, rel=1e-4)
    assert float(got.adhesion_ratio[0]) < 1e-12


def test_initial_slope_is_the_slip_stiffness_and_adhesion_fills_the_patch_at_small_slip(
    model: rt.FrictionModel,
) -> None:
    tire = model.tire(*GEOM, mu_s=1.2, vehicle_speed=20.0, temperature=20.0)
    s = np.array([1e-7, 2e-7])
    c = tire.curve(s)
    slope = (c.force[1] - c.force[0]) / (s[1] - s[0])
    assert slope == pytest.approx(tire.C_s, rel=1e-5)  # Eq. 37
    assert np.all(c.adhesion_ratio > 1 - 1e-4)


def test_mu_slip_curves_depend_on_vehicle_speed_through_the_compound(
    model: rt.FrictionModel,
) -> None:
    slow = model.tire(*GEOM, mu_s=1.2, vehicle_speed=1.0, temperature=20.0).curve([1.0])
    fast = model.tire(*GEOM, mu_s=1.2, vehicle_speed=30.0, temperature=20.0).curve([1.0])
    ref_slow = model.evaluate(3e5, 1.0, 20.0).mu
    ref_fast = model.evaluate(3e5, 30.0, 20.0).mu
    # the locked-wheel μ moves with v_x the way μ_k(σ0, v) does at a typical pressure
    assert np.sign(fast.mu[0] - slow.mu[0]) == np.sign(ref_fast - ref_slow)


def test_tire_hand_over_refuses_bad_arguments(model: rt.FrictionModel) -> None:
    with pytest.raises(rt.InvalidParameterError, match="min_velocity"):
        model.tire(*GEOM, mu_s=1.2, vehicle_speed=20.0, temperature=20.0, min_velocity=0.0)
    with pytest.raises(rt.InvalidParameterError, match="pressure_decades"):
        model.tire(*GEOM, mu_s=1.2, vehicle_speed=20.0, temperature=20.0, pressure_decades=9)
    with pytest.raises(rt.InvalidParameterError, match="vehicle_speed"):
        model.tire(*GEOM, mu_s=1.2, vehicle_speed=-1.0, temperature=20.0)
    with pytest.raises(rt.InvalidDataError, match="valid range"):
        model.tire(*GEOM, mu_s=1.2, vehicle_speed=20.0, temperature=-150.0).curve([0.5])


# --- What every μ–slip curve must show, whatever law feeds it (docs/model.md §6, issue 9) ---
# On every bundled track the friction model accepts, synthetic Gaussian and skewed tracks, the
# built-in compound and a Prony compound, at three vehicle speeds: the initial slope is the
# tread stiffness C_s/F_z, a stick zone starts at the leading edge, μ(S) has no jumps (no
# branch switching of the breakaway point) and its peak is interior or at S = 1, never at
# S ≈ 0.

TAU = np.logspace(-9, -1, 17)
PRONY = rt.MasterCurve.from_prony(
    1.2e6,
    2e6 * TAU**-0.22 / np.sum(TAU**-0.22) * 17,
    TAU,
    t_ref=20.0,
    shift=rt.WLF(8.86, 101.6, 20.0),
)
_SIGMA9 = 0.78e-3 * np.sqrt(3.5 - 2.22)  # σ of the blunt asphalt's Eq. 9 descriptors


def _track(name: str) -> rt.Track:
    if name.startswith("captif"):
        return rt.Track.from_scan(rt.example_path(name))
    if name == "x3p-sample-land":
        # a machined land, not a road: its C_z has no plateau for the Eq. 9 fit within the
        # scan, so it enters by its Eq. 8 descriptors
        return rt.Track.from_scan(rt.example_path(name), model="eq8")
    skewed = -np.random.default_rng(5).gamma(2.0, size=20_000) if name == "skewed" else None
    return rt.Track(
        2.22,
        0.78e-3,
        14.3e-3,
        model="eq9",
        heights=skewed,
        summit_scale=0.85,
        summit_shift=0.42 * _SIGMA9,
    )


TRACK_NAMES = ["captif-0", "captif-1", "x3p-sample-land", "gaussian", "skewed"]
COMPOUNDS = {"built-in": rt.representative_compound, "prony": lambda: PRONY}


@pytest.fixture(scope="module")
def tracks() -> dict[str, rt.Track]:
    return {n: _track(n) for n in TRACK_NAMES}


def _smooth_reference(tire: rt.GeneralBrushTire, mu_pm: float) -> rt.BrushTire:
    """The power-law brush tire at the same μ_s and μ_k(p_m): a curve without jumps."""
    return rt.BrushTire(*GEOM, mu0=mu_pm, mu_s=tire.mu_s, n=0.2)


@pytest.mark.parametrize("compound", sorted(COMPOUNDS))
@pytest.mark.parametrize("name", TRACK_NAMES)
def test_mu_slip_curve_starts_with_the_tread_stiffness_is_continuous_and_peaks_away_from_zero(
    tracks: dict[str, rt.Track], name: str, compound: str
) -> None:
    model = rt.FrictionModel(tracks[name], COMPOUNDS[compound](), tau_s=1e6)
    pm = 1.5 * GEOM[0] / (GEOM[1] * GEOM[2])
    small = np.geomspace(1e-4, 1e-3, 5)
    grid = np.linspace(0.0, 1.0, 801)
    for vx in (10.0, 20.0, 30.0):
        mu_pm = float(model.evaluate(pm, vx, 20.0).mu)
        tire = model.tire(*GEOM, mu_s=1.2 * mu_pm, vehicle_speed=vx, temperature=20.0)
        slope = tire.C_s / GEOM[0]
        c = tire.curve(small)
        # μ/S against C_s/F_z: the brush model's own deviation at S = 1e-3 is ~1.2 r_a with
        # r_a = S/S*_aC ≈ 0.003 here, so 1 % can fail only on a missing stick zone
        np.testing.assert_allclose(c.mu / small, slope, rtol=0.01, err_msg=f"{name} {vx}")
        assert np.all(c.adhesion_ratio > 0.99), (name, vx)  # stick from the leading edge
        mu = tire.curve(grid).mu
        ref = _smooth_reference(tire, mu_pm).curve(grid).mu
        assert np.max(np.abs(np.diff(mu))) <= 3 * np.max(np.abs(np.diff(ref))), (name, vx)
        peak = tire.peak()
        assert peak.slip >= 1e-3 and (peak.interior or peak.slip == 1.0), (name, vx, peak)


def test_mu_slip_curve_has_no_branch_switch_on_a_fine_slip_grid(
    tracks: dict[str, rt.Track],
) -> None:
    # the criterion on a 10⁴-point grid (CAPTIF, the built-in compound, 20 m/s): no
    # step between neighbouring slips larger than 3× the largest of a smooth reference
    model = rt.FrictionModel(tracks["captif-0"], rt.representative_compound(), tau_s=1e6)
    pm = 1.5 * GEOM[0] / (GEOM[1] * GEOM[2])
    mu_pm = float(model.evaluate(pm, 20.0, 20.0).mu)
    tire = model.tire(*GEOM, mu_s=1.2 * mu_pm, vehicle_speed=20.0, temperature=20.0)
    grid = np.linspace(0.0, 1.0, 10_001)
    mu = tire.curve(grid).mu
    ref = _smooth_reference(tire, mu_pm).curve(grid).mu
    assert np.all(np.isfinite(mu)) and mu[0] == 0.0
    assert np.max(np.abs(np.diff(mu))) <= 3 * np.max(np.abs(np.diff(ref)))


def test_low_pressure_rule_continues_the_law_at_its_lowest_holding_node() -> None:
    # An empirical φ ends at its highest sample: at the lowest pressures of the patch the
    # chain has no solution (F_0 = 0). The tire continues μ_k there at its value at the
    # lowest node from which the chain holds, and the stick limit stays positive.
    z = np.random.default_rng(2).normal(size=400)  # a short sample: a thin top tail ...
    tr = rt.Track(  # ... and summits standing high: F_0(t) = 0 below ~450 Pa at 20 m/s
        2.22, 0.78e-3, 14.3e-3, model="eq9", heights=z, summit_scale=0.7, summit_shift=1.5 * _SIGMA9
    )
    model = rt.FrictionModel(tr, PRONY, tau_s=1e6)
    pm = 1.5 * GEOM[0] / (GEOM[1] * GEOM[2])
    grid = pm * np.logspace(-3, 0, 121)
    r = model.evaluate(grid, 20.0, 20.0)
    assert not np.all(r.solved)  # the case the rule is for
    first = int(np.flatnonzero(~np.asarray(r.solved))[-1]) + 1
    tire = model.tire(*GEOM, mu_s=1.5, vehicle_speed=20.0, temperature=20.0)
    law = tire._func  # the sampled law the tire integrates (its column 0: the flat floor node)
    assert law is not None
    nodes = np.concatenate([[pm * 1e-12], grid])[None, :]
    got = np.asarray(law(nodes, np.full(nodes.shape, 20.0)))[0]
    np.testing.assert_array_equal(got[1 + first :], np.asarray(r.mu)[first:])
    np.testing.assert_array_equal(got[: 1 + first], np.asarray(r.mu)[first])
    c = tire.curve(np.geomspace(1e-4, 1e-3, 4))
    np.testing.assert_allclose(c.mu / np.geomspace(1e-4, 1e-3, 4), tire.C_s / GEOM[0], rtol=0.01)


def test_a_tire_that_needs_pressures_where_the_chain_fails_is_refused_with_advice() -> None:
    z = np.random.default_rng(2).normal(size=30)  # so few samples that φ ends low
    tr = rt.Track(  # no solution below ~1e4 Pa at 20 m/s; this tire needs p_m/10 = 2e3 Pa
        2.22, 0.78e-3, 14.3e-3, model="eq9", heights=z, summit_scale=0.5, summit_shift=2.0 * _SIGMA9
    )
    model = rt.FrictionModel(tr, PRONY, tau_s=1e6)
    with pytest.raises(rt.InvalidDataError, match="Gaussian height distribution"):
        model.tire(400.0, 0.15, 0.2, 3e7, mu_s=1.5, vehicle_speed=20.0, temperature=20.0)


def test_velocity_interpolation_of_the_law_agrees_with_sampling_every_slip(
    tracks: dict[str, rt.Track], monkeypatch: pytest.MonkeyPatch
) -> None:
    # The hand-over samples μ_k at 64 sliding velocities per decade and interpolates in
    # (ln v, ln μ) for the slips between; sampling each slip's own v_s is the reference. The
    # linear interpolation error is ~h² |d² ln μ/d(ln v)²|/8 with h = ln 10/64: ~1e-5 here.
    from rubbertrac_rs import _core

    model = rt.FrictionModel(
        tracks["captif-1"], rt.representative_compound(), tau_s=1e6, thermal=rt.FlashTemperature()
    )
    tire = model.tire(*GEOM, mu_s=1.5, vehicle_speed=30.0, temperature=20.0)
    s = np.linspace(0.0, 1.0, 2001)  # more slips than velocity nodes (353): interpolated
    vs = np.maximum(s * 30.0, 1e-4)[:, None] * np.ones((1, 3))
    assert _core.velocity_nodes(np.ascontiguousarray(vs[:, 0])) is not None
    fast = tire.curve(s).mu
    monkeypatch.setattr(_core, "velocity_nodes", lambda v: None)
    exact = tire.curve(s).mu
    np.testing.assert_allclose(fast, exact, rtol=5e-5, atol=1e-12)
    assert fast[-1] == exact[-1]  # the fastest slip is a node
