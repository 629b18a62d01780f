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
