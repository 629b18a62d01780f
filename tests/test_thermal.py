"""Frictional heating (docs/model.md §8): the flash temperature against an independent NumPy
implementation, the contact-temperature fixed point against the isothermal chain, limits,
energy balance and bad input."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest
import rubbertrac_rs as rt
from hypothesis import given, settings
from hypothesis import strategies as st

TAU = np.logspace(-9, -1, 17)
G_I = 2e6 * TAU**-0.22 / np.sum(TAU**-0.22) * 17
SBR = rt.MasterCurve.from_prony(1.2e6, G_I, TAU, t_ref=20.0, shift=rt.WLF(8.86, 101.6, 20.0))
TRACK = rt.Track(2.35, 1.18e-3, 4.2e-3, summit_scale=0.85, summit_shift=0.35e-3)
TH = rt.FlashTemperature()
ISO = rt.FrictionModel(TRACK, SBR, tau_s=1e6)
HOT = rt.FrictionModel(TRACK, SBR, tau_s=1e6, thermal=TH)

# the defaults, written out (docs/model.md §8), not read from the package
K_RUBBER, RC_RUBBER = 0.25, 1.9e6
E_ROAD, RC_ROAD = 1800.0, 2.0e6
K_ROAD = E_ROAD**2 / RC_ROAD
E_RUBBER = math.sqrt(K_RUBBER * RC_RUBBER)

FLOATS = ("mu", "mu_hys", "mu_adh", "gap", "summit_gap", "penetration", "lambda_min")
FLOATS += ("omega_max", "contact_area", "hysteresis_integral")


def high_peclet_rise(q: np.ndarray, v: np.ndarray, ell: np.ndarray) -> np.ndarray:
    """Jaeger's moving source at high Péclet number: each surface heated as a half-space for
    t_c = ℓ_c/v, the heat split so that both reach the same temperature."""
    t_c = ell / v
    return 2 * q * np.sqrt(t_c) / (np.sqrt(np.pi) * (E_RUBBER + E_ROAD))


def tian_kennedy_rise(q: np.ndarray, v: np.ndarray, ell: np.ndarray) -> np.ndarray:
    """The maximum temperature of a uniform disc of radius a = ℓ_c/2 on each body, in Tian &
    Kennedy's (1994) form ΔT_i = 2 q_i a/(k_i √(π (4/π + Pe_i))), Pe_i = v a/(2 κ_i); the
    partition q_rubber + q_road = q with equal ΔT (Blok) solved for ΔT."""
    a = ell / 2
    # ΔT_i = q_i · r_i: each body's thermal resistance
    r = []
    for k, rc in ((K_RUBBER, RC_RUBBER), (K_ROAD, RC_ROAD)):
        pe = v * a / (2 * k / rc)
        r.append(2 * a / (k * np.sqrt(np.pi * (4 / np.pi + pe))))
    # q_1 + q_2 = q with q_1 r_1 = q_2 r_2 = ΔT  →  ΔT = q r_1 r_2/(r_1 + r_2)
    return q * r[0] * r[1] / (r[0] + r[1])


@settings(max_examples=60, deadline=None)
@given(
    q=st.floats(1.0, 1e8),
    v=st.floats(-12.0, 2.0).map(lambda x: 10.0**x),
    ell=st.floats(-6.0, -1.0).map(lambda x: 10.0**x),
)
def test_rise_matches_the_tian_kennedy_disc_at_every_peclet_number(
    q: float, v: float, ell: float
) -> None:
    got = TH.temperature_rise(q, v, ell)
    want = tian_kennedy_rise(np.array(q), np.array(v), np.array(ell))
    assert abs(got / want - 1) < 1e-12


def test_rise_is_the_moving_source_closed_form_at_high_peclet_number() -> None:
    v = np.array([0.1, 1.0, 10.0, 30.0])
    ell = np.array([4.2e-3, 14.3e-3, 1e-3, 14.3e-3])
    q = 0.9 * 3e5 * v
    got = TH.temperature_rise(q, v, ell)
    want = high_peclet_rise(q, v, ell)
    pe_road = v * ell / (4 * K_ROAD / RC_ROAD)  # the smaller Péclet number of the two
    # ΔT = ΔT_∞ (1 + O(1/Pe)): the first correction is −(2/π)/Pe of the road's share
    assert np.all(np.abs(got / want - 1) < 1 / pe_road)
    assert np.all(got < want)
    # the docs/model.md §8 scaling example: μ_k = 1, 0.3 MPa, ℓ_c = 4.2 mm, e_road = 1750
    th = rt.FlashTemperature(road_effusivity=1750.0)
    dt = th.temperature_rise(3e5 * np.array([0.01, 1.0, 10.0]), [0.01, 1.0, 10.0], 4.2e-3)
    np.testing.assert_allclose(dt, [0.9, 9.0, 28.0], rtol=0.06)


def test_rise_at_low_peclet_number_is_the_stationary_disc_not_the_half_space() -> None:
    v, ell, q = 1e-9, 14.3e-3, 1e-3
    got = TH.temperature_rise(q, v, ell)
    stationary = q * (ell / 2) / (K_RUBBER + K_ROAD)
    assert abs(got / stationary - 1) < 1e-5
    # the high-Péclet formula would overshoot by orders of magnitude here
    assert high_peclet_rise(np.array(q), np.array(v), np.array(ell)) > 100 * got


def test_heat_into_rubber_and_road_adds_up_at_one_interface_temperature() -> None:
    v = np.logspace(-8, 1.5, 30)
    ell = 14.3e-3
    q = 1.1 * 3e5 * v
    dt = TH.temperature_rise(q, v, ell)
    share = TH.rubber_share(v, ell)
    q_rubber, q_road = share * q, (1 - share) * q
    t_c = ell / v
    # energy per unit area over the contact time: what enters the two bodies is q t_c
    np.testing.assert_allclose(q_rubber * t_c + q_road * t_c, q * t_c, rtol=1e-14)
    # each body, given only its own flux, reaches the same surface temperature (Tian–Kennedy
    # disc of each body alone)
    a = ell / 2
    for flux, k, rc in ((q_rubber, K_RUBBER, RC_RUBBER), (q_road, K_ROAD, RC_ROAD)):
        pe = v * a / (2 * k / rc)
        own = 2 * flux * a / (k * np.sqrt(np.pi * (4 / np.pi + pe)))
        np.testing.assert_allclose(own, dt, rtol=1e-12)
    # the split: effusivities at high Péclet number, conductivities at low
    assert abs(share[-1] / (E_RUBBER / (E_RUBBER + E_ROAD)) - 1) < 1e-3
    assert abs(share[0] / (K_RUBBER / (K_RUBBER + K_ROAD)) - 1) < 1e-3


@settings(max_examples=25, deadline=None)
@given(
    p=st.floats(5e4, 1e6),
    v=st.floats(-3.0, math.log10(20.0)).map(lambda x: 10.0**x),
    t=st.floats(0.0, 60.0),
)
def test_contact_temperature_is_the_fixed_point_of_the_isothermal_chain(
    p: float, v: float, t: float
) -> None:
    r = HOT.evaluate(p, v, t)
    assert bool(r.solved)
    tc = float(r.contact_temperature)
    iso = ISO.evaluate(p, v, tc)
    want = float(tian_kennedy_rise(np.array(float(iso.mu) * p * v), np.array(v), np.array(4.2e-3)))
    assert abs(tc - t - want) < 1e-10
    assert abs(float(r.temperature_rise) - (tc - t)) < 1e-10
    for f in FLOATS:
        a, b = float(getattr(r, f)), float(getattr(iso, f))
        assert a == b or abs(a / b - 1) < 1e-12, f


def test_vanishing_speed_recovers_the_isothermal_model() -> None:
    # conduction-limited, ΔT = q ℓ_c/(2 Σk) ∝ v: 1.4e-6 K at 1e-8 m/s, 1.4e-10 K at 1e-12
    # m/s. μ_hys (1e-6 of μ_k here) is the most temperature-sensitive field: its relative
    # change is ΔT d ln μ_hys/dT ≈ 0.2 ΔT
    rises = []
    for v, fields, rtol in ((1e-12, FLOATS, 1e-9), (1e-8, ("mu", "mu_adh", "gap"), 1e-6)):
        hot, iso = HOT.evaluate(3e5, v, 20.0), ISO.evaluate(3e5, v, 20.0)
        rises.append(float(hot.temperature_rise) / v)
        for f in fields:
            assert abs(float(getattr(hot, f)) / float(getattr(iso, f)) - 1) < rtol, f
        assert abs(float(hot.mu) / float(iso.mu) - 1) < 1e-9
    assert 0 < rises[0] and abs(rises[1] / rises[0] - 1) < 1e-3  # ΔT ∝ v


def test_isothermal_results_report_the_input_temperature_and_no_rise() -> None:
    r = ISO.evaluate([3e5, 1e5], 1.0, [20.0, 35.0])
    np.testing.assert_array_equal(r.contact_temperature, [20.0, 35.0])
    np.testing.assert_array_equal(r.temperature_rise, [0.0, 0.0])


def test_thermal_map_equals_point_by_point_evaluation() -> None:
    p = np.array([1e5, 3e5, 6e5])[:, None, None]
    v = np.array([0.01, 0.5, 5.0])[None, :, None]
    t = np.array([10.0, 40.0])[None, None, :]
    m = HOT.evaluate(p, v, t)
    assert m.mu.shape == (3, 3, 2)
    for i, j, k in np.ndindex(3, 3, 2):
        one = HOT.evaluate(float(p[i, 0, 0]), float(v[0, j, 0]), float(t[0, 0, k]))
        for f in (*FLOATS, "contact_temperature", "temperature_rise"):
            assert float(getattr(one, f)) == float(getattr(m, f)[i, j, k]), f


def test_readings_contact_length_and_heat_area_are_the_closed_form_of_the_result() -> None:
    for th in (
        rt.FlashTemperature(contact_length="lambda_min"),
        rt.FlashTemperature(contact_length=2e-3, heat_area="real"),
        rt.FlashTemperature(road_conductivity=2.8, road_heat_capacity=2.2e6),
    ):
        model = rt.FrictionModel(TRACK, SBR, tau_s=1e6, thermal=th)
        v = np.array([0.1, 1.0, 8.0])
        r = model.evaluate(3e5, v, 25.0)
        named = {"xi_par": TRACK.xi_par, "lambda_min": r.lambda_min}
        cl = th.contact_length
        ell = named[cl] if isinstance(cl, str) else cl
        q = r.mu * 3e5 * v / (r.contact_area if th.heat_area == "real" else 1.0)
        np.testing.assert_allclose(r.temperature_rise, th.temperature_rise(q, v, ell), rtol=1e-12)
    assert rt.READINGS["thermal_contact_length"] == "xi_par"
    assert rt.READINGS["thermal_heat_area"] == "nominal"


def _blunt_asphalt_curve(compound: rt.MasterCurve) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    sigma = rt.Track(2.22, 0.78e-3, 14.3e-3, model="eq9").sigma
    track = rt.Track(
        2.22, 0.78e-3, 14.3e-3, model="eq9", summit_scale=0.85, summit_shift=0.42 * sigma
    )
    model = rt.FrictionModel(track, compound, tau_s=1e6, thermal=rt.FlashTemperature())
    v = np.logspace(-3, 1.5, 19)
    r = model.evaluate(3e5, v, 20.0)
    return v, np.asarray(r.mu), np.asarray(r.temperature_rise)


def test_heating_puts_the_maximum_of_mu_k_at_tire_slip_speeds() -> None:
    v, mu, dt = _blunt_asphalt_curve(rt.representative_compound())
    for vi, mi, di in zip(v, mu, dt, strict=True):
        print(f"v = {vi:9.4g} m/s  mu_k = {mi:.4f}  dT = {di:7.3f} K")
    peak = v[int(np.argmax(mu))]
    assert 0.1 <= peak <= 10.0
    assert mu[-1] < mu.max() and mu[0] < mu.max()


def test_flash_temperature_is_immutable_picklable_and_repr_round_trips() -> None:
    th = rt.FlashTemperature(0.3, 1.8e6, 1600.0, contact_length=5e-3, heat_area="real")
    with pytest.raises(AttributeError):
        th.rubber_conductivity = 1.0  # type: ignore[misc]
    back = pickle.loads(pickle.dumps(th))
    assert back == th and back.temperature_rise(1e5, 1.0, 1e-2) == th.temperature_rise(
        1e5, 1.0, 1e-2
    )
    assert eval(repr(th), {"FlashTemperature": rt.FlashTemperature}) == th
    model = rt.FrictionModel(TRACK, SBR, tau_s=1e6, thermal=th)
    assert "thermal=FlashTemperature(" in repr(model) and model.thermal is th
    assert "thermal=None" in repr(ISO)
    assert th.effusivities[1] == pytest.approx(1600.0)
    assert rt.FlashTemperature().road_properties == pytest.approx((K_ROAD, RC_ROAD))


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"rubber_conductivity": 0.0}, "rubber_conductivity"),
        ({"rubber_conductivity": math.nan}, "rubber_conductivity"),
        ({"rubber_heat_capacity": -1.0}, "rubber_heat_capacity"),
        ({"road_effusivity": math.inf}, "road_effusivity"),
        ({"road_conductivity": -2.0}, "road_conductivity"),
        ({"road_conductivity": 2.0, "road_effusivity": 1800.0}, "road_effusivity"),
        ({"road_heat_capacity": 0.0}, "road_heat_capacity"),
        ({"contact_length": "xi_perp"}, "contact_length"),
        ({"contact_length": -1e-3}, "contact_length"),
        ({"heat_area": "apparent"}, "heat_area"),
        ({"tolerance": 0.0}, "tolerance"),
        ({"rubber_conductivity": "0.25"}, "rubber_conductivity"),
    ],
)
def test_bad_flash_parameters_are_refused_naming_the_argument(kwargs: dict, name: str) -> None:
    with pytest.raises(rt.InvalidParameterError, match=name):
        rt.FlashTemperature(**kwargs)


def test_bad_rise_inputs_and_thermal_argument_are_refused() -> None:
    with pytest.raises(rt.InvalidDataError, match="velocity"):
        TH.temperature_rise(1e5, 0.0, 1e-2)
    with pytest.raises(rt.InvalidDataError, match="flux"):
        TH.temperature_rise(-1.0, 1.0, 1e-2)
    with pytest.raises(rt.InvalidDataError, match="contact_length"):
        TH.rubber_share(1.0, math.nan)
    with pytest.raises(rt.InvalidDataError, match="broadcast"):
        TH.temperature_rise([1.0, 2.0], [1.0, 2.0, 3.0], 1e-2)
    with pytest.raises(rt.InvalidParameterError, match="thermal"):
        rt.FrictionModel(TRACK, SBR, tau_s=1e6, thermal="flash")  # type: ignore[arg-type]


def test_a_contact_temperature_beyond_the_valid_range_is_refused_naming_the_point() -> None:
    hot = rt.FrictionModel(TRACK, SBR.with_temperature_range(-20.0, 40.0), tau_s=1e6, thermal=TH)
    with pytest.raises(rt.ConvergenceError, match=r"point 1 .*40"):
        hot.evaluate(3e5, [0.01, 20.0], 30.0)
    # beyond the 300 K cap: a temperature-independent adhesion of μ_adh ≈ 1.7 at 5 MPa, 30 m/s
    sticky = rt.FrictionModel(TRACK, SBR, tau_s=3e7, thermal=TH)
    with pytest.raises(rt.ConvergenceError, match="300 K"):
        sticky.evaluate(5e6, 30.0, 20.0)


def test_docstring_examples_of_the_flash_temperature_run() -> None:
    import doctest

    import rubbertrac_rs.friction._thermal as thermal_module

    result = doctest.testmod(thermal_module)
    assert result.attempted > 0 and result.failed == 0


def test_the_tire_hand_over_evaluates_the_heated_model() -> None:
    # FrictionModel.tire samples μ_k through evaluate: the locked wheel of the heated model is
    # the patch integral of the heated μ_k, below the isothermal one at 20 m/s
    geom = (4000.0, 0.15, 0.2, 3e7)
    locked = [
        float(m.tire(*geom, mu_s=1.2, vehicle_speed=20.0, temperature=20.0).curve([1.0]).mu[0])
        for m in (ISO, HOT)
    ]
    assert locked[1] < 0.9 * locked[0]
