"""The friction chain (Eqs. 10–17) against a SciPy reference, identities and residuals."""

from __future__ import annotations

import math

import numpy as np
import pytest
import rubbertrac_rs as rt
from friction_reference import Compound, TrackRef, reference_point
from hypothesis import given, settings
from hypothesis import strategies as st

TAU = np.logspace(-9, -1, 17)
G_I = 2e6 * TAU**-0.22 / np.sum(TAU**-0.22) * 17
COMPOUND = Compound(1.2e6, G_I, TAU, 8.86, 101.6, 20.0)
SBR = rt.MasterCurve.from_prony(1.2e6, G_I, TAU, t_ref=20.0, shift=rt.WLF(8.86, 101.6, 20.0))
FIELDS = ("mu", "mu_hys", "mu_adh", "gap", "summit_gap", "penetration", "lambda_min")
FIELDS += ("omega_min", "omega_max", "contact_area", "hysteresis_integral")


def _ref_track(tr: rt.Track) -> TrackRef:
    return TrackRef(
        tr.D, tr.xi_perp, tr.xi_par, tr.sigma, tr.summit_scale, tr.summit_shift, tr.heights
    )


def _compare(model: rt.FrictionModel, p: float, v: float, T: float, tau_s: float) -> None:
    got = model.evaluate(p, v, T)
    want = reference_point(
        _ref_track(model.track),
        COMPOUND,
        p,
        v,
        T,
        tau_s=tau_s,
        b=model.b,
        c_h=math.pi if model.hysteresis_prefactor == "pi" else 1 / (4 * math.pi),
        spectrum_length=model.spectrum_length,
    )
    floor = max(1e-12 * model.track.xi_par, rt.READINGS["min_coupling_length"])
    if want["contact_area"] >= 1.0 or want["lambda_min"] < floor:
        # full contact by Eq. 17 (outside the partial-contact model), or λ_min below the
        # documented floor, max(10⁻¹² ξ∥, 1 nm) (D near 2 at MPa pressures): unsolved
        assert not bool(got.solved) and math.isnan(float(got.mu))
        return
    assert bool(got.confined) == want["confined"]
    assert bool(got.solved)
    for f in FIELDS:
        g, w = float(getattr(got, f)), float(want[f])
        if f in ("gap", "summit_gap"):
            assert g == pytest.approx(w, rel=1e-6, abs=1e-9), f
        else:
            assert g == pytest.approx(w, rel=1e-6, abs=1e-300), f


@settings(max_examples=40)
@given(
    D=st.floats(2.1, 2.9),
    xi_perp=st.floats(2e-4, 3e-3),
    ratio=st.floats(2.0, 12.0),
    s=st.floats(0.6, 1.0),
    z0=st.floats(0.0, 0.8),
    log_p=st.floats(4.0, 6.8),
    log_v=st.floats(-4.0, 1.0),
    T=st.floats(-10.0, 80.0),
    prefactor=st.sampled_from(["pi", "printed"]),
    b=st.floats(0.5, 2.0),
    ell=st.sampled_from(["xi_perp", "xi_par", "sigma"]),
    model_name=st.sampled_from(["eq8", "eq9"]),
)
def test_chain_matches_the_scipy_reference_on_random_points(
    D: float, xi_perp: float, ratio: float, s: float, z0: float, log_p: float,
    log_v: float, T: float, prefactor: str, b: float, ell: str, model_name: str,
) -> None:  # fmt: skip
    tr = rt.Track(
        D,
        xi_perp,
        xi_perp * ratio,
        summit_scale=s,
        summit_shift=z0 * xi_perp / 1.414,
        model=model_name,  # type: ignore[arg-type]
    )
    model = rt.FrictionModel(
        tr,
        SBR,
        tau_s=2e6,
        b=b,
        hysteresis_prefactor=prefactor,
        spectrum_length=ell,  # type: ignore[arg-type]
    )
    _compare(model, 10**log_p, 10**log_v, T, 2e6)


@settings(max_examples=10)
@given(log_p=st.floats(4.5, 6.5), log_v=st.floats(-3.0, 1.0), T=st.floats(0.0, 60.0))
def test_chain_on_an_empirical_skewed_track_matches_the_reference(
    log_p: float, log_v: float, T: float
) -> None:
    z = -np.random.default_rng(3).gamma(2.0, size=3000)  # blunt: steep on the top side
    tr = rt.Track(2.35, 1.18e-3, 4.2e-3, heights=z, summit_scale=0.8, summit_shift=0.4e-3)
    _compare(rt.FrictionModel(tr, SBR, tau_s=1e6), 10**log_p, 10**log_v, T, 1e6)


def _map(model: rt.FrictionModel) -> tuple[rt.FrictionResult, np.ndarray, np.ndarray, np.ndarray]:
    p = np.logspace(4, 6.7, 12)[:, None, None]
    v = np.logspace(-4, 1.3, 9)[None, :, None]
    T = np.linspace(-10, 80, 7)[None, None, :]
    return model.evaluate(p, v, T), p, v, T


TRACKS = {
    "gaussian": rt.Track(2.35, 1.18e-3, 4.2e-3, summit_scale=0.85, summit_shift=0.35e-3),
    "blunt": rt.Track(
        2.35,
        1.18e-3,
        4.2e-3,
        heights=-np.random.default_rng(1).gamma(2.0, size=20000),
        summit_scale=0.8,
        summit_shift=0.4e-3,
    ),
}


@pytest.mark.parametrize("name", sorted(TRACKS))
def test_area_and_lambda_min_satisfy_the_identity_at_every_point_of_a_map(name: str) -> None:
    model = rt.FrictionModel(TRACKS[name], SBR, tau_s=1e6)
    r, *_ = _map(model)
    assert r.mu.shape == (12, 9, 7) and np.all(r.solved) and not np.any(r.confined)
    D, xl = model.track.D, model.track.xi_par
    f0 = rt.gw(0.0, r.gap, model.distribution)
    lhs = r.contact_area**3 * (r.lambda_min / xl) ** (3 * D - 6)
    rhs = 0.09 / 808 * f0**3 * ((D - 2) / (D - 1)) ** 3
    assert np.max(np.abs(lhs / rhs - 1)) < 1e-10


@pytest.mark.parametrize("name", sorted(TRACKS))
def test_gap_and_lambda_min_leave_residuals_below_1e_10_in_eqs_13_and_15(name: str) -> None:
    model = rt.FrictionModel(TRACKS[name], SBR, tau_s=1e6)
    r, p, v, T = _map(model)
    tr = model.track
    sig_s = tr.summit_sigma_s
    g1 = SBR.modulus(r.omega_min, np.broadcast_to(T, r.mu.shape))
    g2 = SBR.modulus(r.omega_max, np.broadcast_to(T, r.mu.shape))
    f32 = rt.gw(1.5, r.summit_gap, model.distribution)
    eq13 = 0.53 * tr.xi_perp / tr.xi_par * g1 * sig_s**1.5 * f32
    assert np.max(np.abs(eq13 / np.broadcast_to(p, r.mu.shape) - 1)) < 1e-10
    f0 = rt.gw(0.0, r.gap, model.distribution)
    D = tr.D
    rhs = (
        0.09 * sig_s**1.5 * (tr.xi_perp / tr.xi_par) * (2 * D - 4) / (2 * D - 2)
        * (g2 / g1) * f0 / f32
    )  # fmt: skip
    lhs = (r.lambda_min / tr.xi_par) ** (3 * D - 6)
    assert np.max(np.abs(lhs / rhs - 1)) < 1e-10
    # t = s t_s + z_0/σ
    np.testing.assert_allclose(
        r.gap, tr.summit_scale * r.summit_gap + tr.summit_shift / tr.sigma, rtol=1e-14, atol=1e-14
    )


def test_broadcasting_and_scalars_follow_numpy() -> None:
    model = rt.FrictionModel(TRACKS["gaussian"], SBR, tau_s=1e6)
    r = model.evaluate(3e5, 1.0, 20.0)
    assert np.ndim(r.mu) == 0 and isinstance(r.confined, np.bool_)
    r2 = model.evaluate([[2e5], [3e5]], [0.01, 0.1, 1.0], 20.0)
    assert r2.mu.shape == (2, 3)
    assert float(r2.mu[1, 2]) == pytest.approx(float(r.mu), rel=1e-15)
    assert model.evaluate(np.empty(0), 1.0, 20.0).mu.shape == (0,)


def test_prefactor_choices_scale_mu_hys_only() -> None:
    tr = TRACKS["gaussian"]
    a = rt.FrictionModel(tr, SBR, tau_s=1e6).evaluate(3e5, 1.0, 20.0)
    b = rt.FrictionModel(tr, SBR, tau_s=1e6, hysteresis_prefactor="printed").evaluate(
        3e5, 1.0, 20.0
    )
    c = rt.FrictionModel(tr, SBR, tau_s=1e6, hysteresis_prefactor=2.0).evaluate(3e5, 1.0, 20.0)
    assert float(b.mu_hys / a.mu_hys) == pytest.approx(1 / (4 * math.pi**2), rel=1e-14)
    assert float(c.mu_hys / a.mu_hys) == pytest.approx(2 / math.pi, rel=1e-14)
    assert float(b.mu_adh) == float(a.mu_adh)
    assert rt.READINGS["hysteresis_prefactor_printed"] == pytest.approx(1 / (4 * math.pi))


def test_tau_s_constant_table_and_callable_agree() -> None:
    tr = TRACKS["gaussian"]
    v = np.logspace(-2, 0, 5)
    tau = lambda v: 1e6 * (v / 0.01) ** 0.1  # noqa: E731
    table = (np.logspace(-3, 1, 60), tau(np.logspace(-3, 1, 60)))
    r_call = rt.FrictionModel(tr, SBR, tau_s=tau).evaluate(3e5, v, 20.0)
    r_tab = rt.FrictionModel(tr, SBR, tau_s=table).evaluate(3e5, v, 20.0)
    np.testing.assert_allclose(r_call.tau_s, tau(v), rtol=1e-14)
    np.testing.assert_allclose(r_tab.tau_s, tau(v), rtol=1e-6)  # a power law: PCHIP in log–log
    r_c = rt.FrictionModel(tr, SBR, tau_s=1e6).evaluate(3e5, v, 20.0)
    np.testing.assert_allclose(r_c.mu_adh * tau(v) / 1e6, r_call.mu_adh, rtol=1e-14)


def test_confined_contact_is_flagged_with_an_empty_window() -> None:
    # ξ⊥/ξ∥ = 50 makes C of Eq. 15 exceed 1/Q: no root below ξ∥
    tr = rt.Track(2.9, 5e-3, 1e-4)
    r = rt.FrictionModel(tr, SBR, tau_s=1e6).evaluate(np.logspace(3, 6, 4), 1.0, 20.0)
    assert np.all(r.confined) and np.all(r.solved)
    np.testing.assert_array_equal(r.lambda_min, tr.xi_par)
    np.testing.assert_array_equal(r.omega_max, r.omega_min)
    np.testing.assert_array_equal(r.mu_hys, 0.0)
    assert np.all(r.mu_adh > 0)


def test_a_gap_above_every_height_has_no_solution_and_is_flagged() -> None:
    # summits shifted far above the heights: t = s t_s + z_0/σ lies above the top sample
    z = np.random.default_rng(0).uniform(-1, 1, 500)
    tr = rt.Track(2.3, 1e-3, 4e-3, heights=z, summit_scale=0.5, summit_shift=5e-3)
    r = rt.FrictionModel(tr, SBR, tau_s=1e6).evaluate(1e4, 1.0, 20.0)
    assert not bool(r.solved) and math.isnan(float(r.mu)) and math.isnan(float(r.lambda_min))


def test_shared_v_t_work_gives_the_same_numbers_as_point_by_point() -> None:
    model = rt.FrictionModel(TRACKS["blunt"], SBR, tau_s=1e6)
    p = np.logspace(4, 6.5, 40)
    shared = model.evaluate(p, 0.5, 30.0)
    single = [model.evaluate(x, 0.5, 30.0) for x in p[::7]]
    for i, s in zip(range(0, 40, 7), single, strict=True):
        for f in FIELDS:
            assert float(getattr(shared, f)[i]) == pytest.approx(float(getattr(s, f)), rel=1e-10)


def test_table_material_with_extrapolation_flags_the_points() -> None:
    w = np.logspace(0, 4, 30)
    gp, gpp = np.array([SBR.storage(x, 20.0) for x in w]), np.array([SBR.loss(x, 20.0) for x in w])
    tab = rt.MasterCurve.from_table(w, gp, gpp, t_ref=20.0, unit="rad/s", extrapolate=True)
    r = rt.FrictionModel(TRACKS["gaussian"], tab, tau_s=1e6).evaluate(3e5, [1e-3, 1.0], 20.0)
    # the window at 1 mm/s lies inside 1 … 1e4 rad/s, the one at 1 m/s reaches beyond
    assert r.omega_max[0] < 1e4 < r.omega_max[1]
    assert r.extrapolated.tolist() == [False, True]
    r_prony = rt.FrictionModel(TRACKS["gaussian"], SBR, tau_s=1e6).evaluate(3e5, 1e-3, 20.0)
    # inside the table the log–log PCHIP of the same curve agrees to interpolation accuracy
    assert float(r.mu[0]) == pytest.approx(float(r_prony.mu), rel=2e-3)


def test_load_exponent_fits_a_power_law_to_mu_of_pressure() -> None:
    model = rt.FrictionModel(TRACKS["gaussian"], SBR, tau_s=1e6)
    p = np.logspace(5, 6, 9)
    fit = model.load_exponent(p, 1.0, 20.0)
    mu = model.evaluate(p, 1.0, 20.0).mu
    slope = -np.polyfit(np.log(p / p.max()), np.log(mu), 1)[0]
    assert fit.n == pytest.approx(slope, rel=1e-10)
    assert fit.reference_pressure == p.max()
    assert fit.mu_0 == pytest.approx(
        float(np.exp(np.polyfit(np.log(p / p.max()), np.log(mu), 1)[1]))
    )


def test_footprint_regions_report_windows_and_ratio() -> None:
    model = rt.FrictionModel(TRACKS["blunt"], SBR, tau_s=1e6)
    fr = model.footprint_regions(20.0)
    assert fr.sliding_decades == pytest.approx(
        float(np.log10(fr.sliding.omega_max / fr.sliding.omega_min))
    )
    assert fr.hysteresis_ratio == pytest.approx(float(fr.sliding.mu_hys / fr.deformation.mu_hys))
    assert float(fr.deformation.omega_min) == pytest.approx(2 * math.pi * 0.01 / 4.2e-3)


def test_tread_deformation_reproduces_the_paper_example() -> None:
    # J'' = 3e-7 1/Pa: G'' = 1e6 Pa, |G*|² = G''/J''
    gpp = 1e6
    gp = math.sqrt(gpp / 3e-7 - gpp**2)
    mat = rt.MasterCurve.from_table([1.0, 1e3], [gp, gp], [gpp, gpp], t_ref=60.0, unit="rad/s")
    h = 0.008
    r = rt.tread_deformation_friction(1.0, 0.3e6, h, 10 * h, mat, 62.8, 60.0)
    assert float(r.mu) == pytest.approx(1.0283, abs=5e-5)
    assert float(r.mu) == pytest.approx(1 + math.pi * 0.3e6 * 3e-7 / 10, rel=1e-12)
    assert float(r.loss_compliance) == pytest.approx(3e-7, rel=1e-12)
    r2 = rt.tread_deformation_friction([0.5, 1.0], 0.3e6, h, 10 * h, mat, 62.8, 60.0)
    np.testing.assert_allclose(r2.mu_d, np.array([0.25, 1.0]) * r2.mu_d[1], rtol=1e-14)


def test_a_moderate_map_runs_the_parallel_path() -> None:
    # a smoke check of the parallel path (timing lives in benches/bench_friction.py only)
    model = rt.FrictionModel(TRACKS["gaussian"], SBR, tau_s=1e6)
    r = model.evaluate(np.logspace(4, 6, 100)[:, None], np.logspace(-3, 1, 100), 20.0)
    assert r.mu.shape == (100, 100) and np.all(np.isfinite(r.mu))


def test_full_contact_is_reported_unsolved_not_as_numbers() -> None:
    # Eq. 17 grows without bound far below the heights: A_c/A_0 >= 1 is outside the model
    model = rt.FrictionModel(rt.Track(2.35, 1.18e-3, 4.2e-3), SBR, tau_s=1e6)
    r = model.evaluate(np.array([3e5, 1e10, 1e15]), 1.0, 20.0)
    assert r.solved.tolist() == [True, False, False]
    assert np.all(np.isnan(r.mu[1:])) and np.all(np.isnan(r.contact_area[1:]))
    assert 0 < r.contact_area[0] < 1
    solved = r.solved
    flat = rt.FrictionModel(rt.Track(2.35, 1e-3, 1.0), SBR, tau_s=1e6).evaluate(3e5, 1.0, 20.0)
    assert not flat.solved and np.isnan(flat.mu)
    assert solved.dtype == bool


def test_calibrate_recovers_b_and_tau_s_from_synthetic_measurements() -> None:
    tr = TRACKS["blunt"]
    truth = rt.FrictionModel(tr, SBR, tau_s=0.7e6, b=1.6)
    p = np.array([1e5, 2e5, 3e5, 5e5])[:, None]
    v = np.logspace(-3, 0.5, 8)
    mu = truth.evaluate(p, v, 20.0).mu
    cal = rt.calibrate(tr, SBR, p, v, 20.0, mu)
    assert cal.b == pytest.approx(1.6, rel=1e-9)
    assert cal.tau_s == pytest.approx(0.7e6, rel=1e-9)
    assert cal.rms < 1e-10 and not cal.tau_s_at_bound
    # with noise of known σ, the errors are absolute and the truth lies within a few of them
    rng = np.random.default_rng(2)
    noisy = mu + rng.normal(0, 0.01, mu.shape)
    cal2 = rt.calibrate(tr, SBR, p, v, 20.0, noisy, sigma=0.01)
    assert abs(cal2.b - 1.6) < 5 * cal2.b_stderr
    assert abs(cal2.tau_s - 0.7e6) < 5 * cal2.tau_s_stderr
    assert float(cal2.model.evaluate(3e5, 1.0, 20.0).mu) == pytest.approx(
        float(rt.FrictionModel(tr, SBR, tau_s=cal2.tau_s, b=cal2.b).evaluate(3e5, 1.0, 20.0).mu)
    )


def test_calibrate_imposes_tau_s_at_least_zero() -> None:
    tr = TRACKS["gaussian"]
    hyst_only = rt.FrictionModel(tr, SBR, tau_s=0.0, b=1.3)
    p, v = np.array([1e5, 3e5])[:, None], np.logspace(-2, 0, 5)
    adh = rt.FrictionModel(tr, SBR, tau_s=0.3e6).evaluate(p, v, 20.0).mu_adh
    mu = hyst_only.evaluate(p, v, 20.0).mu - adh  # needs τ_s = −0.3 MPa unconstrained
    cal = rt.calibrate(tr, SBR, p, v, 20.0, mu)
    assert cal.tau_s_at_bound and cal.tau_s == 0.0 and cal.b > 0
    h = hyst_only.evaluate(p, v, 20.0).mu_hys / 1.3
    assert cal.b == pytest.approx(float(np.sum(h * mu) / np.sum(h * h)), rel=1e-9)


def test_docstring_examples_of_contact_and_friction_run() -> None:
    import doctest

    import rubbertrac_rs.contact._gw as gw_module
    import rubbertrac_rs.friction._model as model_module

    for mod in (gw_module, model_module):
        result = doctest.testmod(mod)
        assert result.attempted > 0 and result.failed == 0, mod.__name__


def test_tread_deformation_flags_an_extrapolated_master_curve() -> None:
    f = np.logspace(-1, 3, 30)
    table = rt.MasterCurve.from_table(
        f, 1e6 * (1 + f**0.3), 2e5 * (1 + f**0.2), t_ref=20.0, extrapolate=True
    )
    w = 2 * np.pi * np.array([1.0, 1e5])  # inside, outside the table
    r = rt.tread_deformation_friction(1.0, 3e5, 8e-3, 0.15, table, w, 20.0)
    assert r.extrapolated.tolist() == [False, True]


def test_review_edge_cases_of_evaluate_and_calibrate_are_refused() -> None:
    model = rt.FrictionModel(TRACKS["gaussian"], SBR, tau_s=1e6)
    with pytest.raises(rt.InvalidDataError, match="velocity"):
        model.evaluate(np.empty(0), -1.0, 20.0)
    cplx = rt.FrictionModel(TRACKS["gaussian"], SBR, tau_s=lambda v: v * (1 + 1j))
    with pytest.raises(rt.InvalidDataError, match="dtype"):
        cplx.evaluate(3e5, 1.0, 20.0)
    p, v = np.array([1e5, 2e5, 3e5]), np.array([0.1, 1.0, 3.0])
    mu = model.evaluate(p, v, 20.0).mu
    with pytest.raises(rt.InvalidDataError, match="sigma"):
        rt.calibrate(TRACKS["gaussian"], SBR, p, v, 20.0, mu, sigma=[0.1, 0.1])


def test_calibrate_counts_the_points_that_rest_on_an_extrapolated_curve() -> None:
    w = np.logspace(-2, 12, 300)
    g1, g2 = SBR.storage(w, 20.0), SBR.loss(w, 20.0)
    keep = w < 1e5  # a table that ends well inside the excitation windows of fast sliding
    table = rt.MasterCurve.from_table(
        w[keep], g1[keep], g2[keep], t_ref=20.0, unit="rad/s", shift=SBR.shift, extrapolate=True
    )
    model = rt.FrictionModel(TRACKS["gaussian"], table, tau_s=1e6)
    p, v = np.array([1e5, 2e5, 3e5])[:, None], np.array([1e-3, 1e-2, 1.0, 10.0])
    r = model.evaluate(p, v, 20.0)
    cal = rt.calibrate(TRACKS["gaussian"], table, p, v, 20.0, r.mu)
    assert cal.extrapolated == int(np.count_nonzero(r.extrapolated)) > 0


def test_calibrate_recovers_a_velocity_dependent_tau_s_law() -> None:
    # τ_s(v) through three nodes, linear in ln v (the law calibrate fits): synthetic μ from it,
    # then b and the node values back to rounding, and the calibrated model reproduces μ
    tr = TRACKS["blunt"]
    nodes = np.array([1e-3, 3e-2, 1.0])
    values = np.array([1.2e6, 0.8e6, 0.3e6])

    def law(v: np.ndarray) -> np.ndarray:
        return np.interp(np.log(v), np.log(nodes), values)

    truth = rt.FrictionModel(tr, SBR, tau_s=law, b=1.4)
    p = np.array([1e5, 2e5, 4e5])[:, None]
    v = np.logspace(-3, 0, 9)
    mu = truth.evaluate(p, v, 20.0).mu
    cal = rt.calibrate(tr, SBR, p, v, 20.0, mu, tau_s_velocities=nodes)
    assert cal.b == pytest.approx(1.4, rel=1e-8)
    assert cal.tau_s_values is not None and cal.tau_s_values_stderr is not None
    np.testing.assert_allclose(cal.tau_s_values, values, rtol=1e-8)
    assert math.isnan(cal.tau_s) and cal.rms < 1e-10
    np.testing.assert_allclose(cal.model.evaluate(p, v, 20.0).mu, mu, rtol=1e-10)
    with pytest.raises(rt.InvalidDataError, match="tau_s_velocities"):
        rt.calibrate(tr, SBR, p, v, 20.0, mu, tau_s_velocities=[1.0])


def test_an_eq8_track_is_warned_about_and_an_eq9_track_is_not() -> None:
    import warnings

    with pytest.warns(rt.DescriptorWarning, match="Eq. 8"):
        rt.FrictionModel(rt.Track(2.35, 1.18e-3, 4.2e-3), SBR, tau_s=1e6)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rt.FrictionModel(rt.Track(2.22, 0.78e-3, 14.3e-3, model="eq9"), SBR, tau_s=1e6)
