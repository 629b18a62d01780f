"""The whole surface pipeline on the two bundled CAPTIF laser profiles (real road data).

CAPTIF (Christchurch, NZ) stationary laser profilometer, 20211011 Aylesbury, stations 0 and 1
of the same track surface: ~51 000 heights at 0.0375 mm, ~9 % dropouts, a few out-of-range
spikes. Every step runs; the descriptors are printed (``pytest -s``) and checked against what a
road texture at this resolution can physically be. The bounds are deliberately wide: they do not
pin the current numbers (other tests do that on synthetic tracks with known descriptors) but
catch a wrong unit or spacing, a fit on the wrong branch, spikes left in, or dropouts mishandled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest
import rubbertrac_rs as rt

STATIONS = ("captif-0", "captif-1")

#: CAPTIF's sampling step: the file prints distances in mm with 3 decimals; the fitted step is
#: 0.037489 mm (io.load_scan Notes).
CAPTIF_DX = 0.0375e-3

#: Welch options for the PSD of these profiles. The Eq. 9 fit needs frequencies below the PSD's
#: corner, which for a C_z bending like Eq. 8 lies near 1/(5.5 ξ∥) (fit_self_affine_psd Notes),
#: i.e. wavelengths ~33 mm for ξ∥ ≈ 6 mm: segments of 16384 samples (0.61 m) leave about a
#: decade below it. The profiles hold a gap longer than 8 samples every ~450 samples (up to
#: 1100 samples long), so with the default max_gap = 8 no segment this long is clean; bridging
#: gaps up to 200 samples (7.5 mm) leaves 4 of 5 segments and interpolates < 6 % of the samples.
NPERSEG = 16384
MAX_GAP = 200

#: Highest frequency (1/m) of the noise-free PSD band: wavelengths ≥ 0.33 mm ≈ 9 dx. Above it the
#: spectrum flattens into a white noise floor (see test_psd_fit_d_agrees_with_the_hdc_fit_d).
F_NOISE = 3000.0


@dataclass
class Pipeline:
    name: str
    scan: rt.Scan
    despiked: rt.Despiked
    z_raw: np.ndarray  # detrended, spikes kept
    z: np.ndarray  # despiked, then detrended (the README's order)
    hdc_all: rt.HeightDifferenceCorrelation
    hdc_log: rt.HeightDifferenceCorrelation
    fit_all: rt.SelfAffine
    fit_log: rt.SelfAffine
    psd: rt.PowerSpectrum
    fit_psd: rt.SelfAffine
    fit_psd_band: rt.SelfAffine
    stats: rt.HeightStatistics
    summits: rt.Summits
    track: rt.Track


def _run(name: str) -> Pipeline:
    scan = rt.load_scan(rt.example_path(name))
    despiked = rt.despike(scan.z)
    z = rt.detrend(despiked.z, kind="linear")
    hdc_all = rt.height_difference_correlation(z, scan.dx)
    hdc_log = rt.height_difference_correlation(z, scan.dx, lags="log", n_lags=120)
    fit_all = rt.fit_self_affine(hdc_all)
    fit_log = rt.fit_self_affine(hdc_log)
    psd = rt.power_spectrum(z, scan.dx, method="welch", nperseg=NPERSEG, max_gap=MAX_GAP)
    fit_psd = rt.fit_self_affine_psd(psd)
    fit_psd_band = rt.fit_self_affine_psd(psd, f_range=(psd.f[1], F_NOISE))
    stats = rt.height_distribution(z)
    summ = rt.summits(z, scan.dx, fit_log.xi_par)
    track = rt.Track.from_scan(scan)
    p = Pipeline(
        name,
        scan,
        despiked,
        rt.detrend(scan.z, kind="linear"),
        z,
        hdc_all,
        hdc_log,
        fit_all,
        fit_log,
        psd,
        fit_psd,
        fit_psd_band,
        stats,
        summ,
        track,
    )
    print(
        f"\n{name}: {scan!r}\n  {despiked!r}\n"
        f"  C_z fit, all lags: {fit_all!r}\n  C_z fit, log lags: {fit_log!r}\n"
        f"  PSD: {psd!r}, {psd.n_skipped} skipped, {psd.n_bridged} bridged\n"
        f"  PSD fit: {fit_psd!r}\n  PSD fit, f <= {F_NOISE:g} 1/m: {fit_psd_band!r}\n"
        f"  {stats!r}\n  {summ!r}\n  {track!r}"
    )
    return p


@pytest.fixture(scope="module")
def pipelines() -> dict[str, Pipeline]:
    return {name: _run(name) for name in STATIONS}


@pytest.fixture(params=STATIONS)
def run(request: pytest.FixtureRequest, pipelines: dict[str, Pipeline]) -> Pipeline:
    return pipelines[request.param]


def _local_slope(x: np.ndarray, y: np.ndarray, lo: float, hi: float) -> float:
    m = (x >= lo) & (x <= hi) & np.isfinite(y) & (y > 0)
    return float(np.polyfit(np.log(x[m]), np.log(y[m]), 1)[0])


# ------------------------------------------------------------------------------------------
# Reading and cleaning
# ------------------------------------------------------------------------------------------


def test_scan_is_a_profile_at_the_captif_spacing_in_metres(run: Pipeline) -> None:
    s = run.scan
    assert s.is_profile and s.z.size > 50_000
    assert s.dx == pytest.approx(CAPTIF_DX, rel=2e-3)
    assert s.metadata["units"]["z"] == "mm"
    # heights are metres: a road texture is millimetres rms, not metres or micrometres
    assert 0.3e-3 < float(np.nanstd(run.z)) < 10e-3
    assert 0.0 < s.dropout_fraction < 0.2


def test_despike_removes_fewer_than_one_percent_of_points(run: Pipeline) -> None:
    d = run.despiked
    # the documented counts are 131 and 330 (0.28 % and 0.71 %): the out-of-range points exist
    assert 0 < d.removed < 0.01 * np.count_nonzero(np.isfinite(run.scan.z))
    assert d.fraction < 0.01
    assert np.array_equal(np.isnan(d.z), np.isnan(run.scan.z) | d.mask)


def test_despike_lowers_cz_at_the_first_lag(run: Pipeline) -> None:
    # A handful of spikes tens of mm high dominates C_z(dx) (documented: divided by 15 and 9).
    # A factor 3 already shows they were spikes and are gone; C_z(dx) ≤ C_z(2dx) afterwards
    # (a rough profile's C_z increases), which a residual spike (a jump up then down) breaks.
    dx = run.scan.dx
    raw = rt.height_difference_correlation(run.z_raw, dx, lags=[dx]).cz[0]
    clean = run.hdc_all.cz[0]
    print(f"\n{run.name}: C_z(dx) raw {raw:.4g} m², despiked {clean:.4g} m², ÷{raw / clean:.1f}")
    assert clean < raw / 3
    assert run.hdc_all.cz[0] < run.hdc_all.cz[1] < run.hdc_all.cz[2]


def test_heights_after_despiking_have_a_road_like_distribution(run: Pipeline) -> None:
    st = run.stats
    # Spikes left in would give a heavy tail (kurtosis ≫ 3); a road texture's height
    # distribution is moderately skewed (< 0 for a worn, "blunt" top) and platy- to mesokurtic.
    assert -1.5 < st.skewness < 1.5
    assert 1.5 < st.kurtosis < 6.0
    assert st.count == np.count_nonzero(np.isfinite(run.z))


# ------------------------------------------------------------------------------------------
# C_z and its fit (Eq. 7, Eq. 8)
# ------------------------------------------------------------------------------------------


def test_cz_at_log_lags_equals_cz_at_all_lags(run: Pipeline) -> None:
    k = np.rint(run.hdc_log.lag / run.scan.dx).astype(int)
    np.testing.assert_allclose(run.hdc_log.cz, run.hdc_all.cz[k - 1], rtol=1e-9)
    np.testing.assert_array_equal(run.hdc_log.count, run.hdc_all.count[k - 1])
    n = run.z.size
    assert np.all(run.hdc_all.count <= n - np.arange(1, n))
    assert np.all(np.diff(run.hdc_log.lag) > 0)


def test_hdc_fit_descriptors_are_those_of_a_road_texture(run: Pipeline) -> None:
    fit = run.fit_log
    # D: the fit refuses D outside (2, 3); a margin of 0.05 keeps a fit that only just fits
    # (D → 2: a smooth ramp; D → 3: noise) from passing. Road textures measure 2.1–2.6.
    assert 2.05 < fit.D < 2.95
    # ξ⊥ = √2 σ of the macrotexture: road texture depths are 0.3–3 mm; 0.1–10 mm.
    assert 0.1e-3 < fit.xi_perp < 10e-3
    # ξ∥: the largest aggregate/texture wavelength: chips are 3–20 mm; 0.3–50 mm, and at least
    # 8 samples (C_z must rise over several lags before its plateau).
    assert 0.3e-3 < fit.xi_par < 50e-3 and fit.xi_par > 8 * run.scan.dx
    assert 0 < fit.D_err < 0.05 and 0 < fit.xi_perp_err < 0.1 * fit.xi_perp
    assert 0 < fit.xi_par_err < 0.2 * fit.xi_par


def test_hdc_fit_of_all_lags_agrees_with_log_lags(run: Pipeline) -> None:
    # both are thinned to the same 20-per-decade grid; only the lags nearest the grid differ
    a, b = run.fit_all, run.fit_log
    assert abs(a.D - b.D) < 0.02
    assert a.xi_perp == pytest.approx(b.xi_perp, rel=0.03)
    assert a.xi_par == pytest.approx(b.xi_par, rel=0.05)


def test_sigma_is_consistent_with_the_plateau_xi_perp_over_sqrt2(run: Pipeline) -> None:
    # Eq. 8's plateau is ξ⊥² = 2σ² for a stationary track. The fit's plateau is C_z over lags
    # ξ∥ … L/10 (0.19 m); the variance σ² also holds wavelengths beyond L/10 (megatexture, the
    # unevenness a line does not remove), which C_z there has not reached yet. So σ ≥ ξ⊥/√2 up
    # to the scatter of the plateau, and by how much depends on how much the C_z still climbs
    # beyond the fitted range. A factor 1.3 allows the measured 1.19 (station 0, whose C_z still
    # rises with slope ~0.1 at 30–100 mm) and 1.01 (station 1, flat there).
    ratio = run.stats.sigma / run.fit_log.sigma
    print(
        f"\n{run.name}: σ = {run.stats.sigma * 1e3:.3f} mm, ξ⊥/√2 = "
        f"{run.fit_log.sigma * 1e3:.3f} mm, ratio {ratio:.3f}"
    )
    assert 1 / 1.3 < ratio < 1.3
    far = _local_slope(run.hdc_log.lag, run.hdc_log.cz, 0.03, 0.1)
    if ratio > 1.1:  # the excess variance must show as a C_z still rising beyond the plateau
        assert far > 0.03


# ------------------------------------------------------------------------------------------
# PSD and its fit (Eq. 9)
# ------------------------------------------------------------------------------------------


def test_periodogram_is_refused_because_of_long_dropout_gaps(run: Pipeline) -> None:
    for max_gap in (8, MAX_GAP):  # gaps reach ~1100 samples: no bridging setting rescues it
        with pytest.raises(rt.InsufficientDataError, match=r"dropout gap.*method='welch'"):
            rt.power_spectrum(run.z, run.scan.dx, max_gap=max_gap)


def test_welch_psd_uses_clean_segments_and_keeps_parseval(run: Pipeline) -> None:
    p = run.psd
    assert p.method == "welch" and p.window == "hann" and p.nperseg == NPERSEG
    assert p.n_segments >= 3 and p.n_skipped <= 2
    assert 0 < p.n_bridged < 0.1 * run.z.size
    assert p.f[0] == 0 and p.f[-1] == pytest.approx(0.5 / run.scan.dx)
    assert np.all(np.isfinite(p.psd)) and np.all(p.psd[1:] > 0)
    # Σ S Δf is the variance of the mean-removed segments (in expectation, Hann): segments of
    # 0.61 m lose the variance at longer wavelengths, so at most ~σ² (1.2 for the scatter of 4
    # segments) and not far below it (the macrotexture is much shorter than 0.6 m).
    ratio = p.variance / float(np.nanvar(run.z))
    assert 0.5 < ratio < 1.2


def test_psd_fit_descriptors_are_those_of_a_road_texture(run: Pipeline) -> None:
    for fit in (run.fit_psd, run.fit_psd_band):
        assert 2.05 < fit.D < 2.95
        assert 0.1e-3 < fit.xi_perp < 10e-3
        # the PSD corner is ~5.5 ξ∥ of the C_z fit for an Eq. 8-like bend (fit_self_affine_psd
        # Notes): 0.3 mm … 5.5 × 50 mm, and it must lie inside the segment's wavelengths
        assert 0.3e-3 < fit.xi_par < 0.25
        assert fit.xi_par < NPERSEG * run.scan.dx


def test_psd_fit_d_agrees_with_the_hdc_fit_d(run: Pipeline) -> None:
    d_hdc, d_psd, d_band = run.fit_log.D, run.fit_psd.D, run.fit_psd_band.D
    # Tolerance: Eqs. 8 and 9 are different models of one track. On synthetic tracks the Eq. 8
    # fit of C_z returns D too large by 0.04–0.24 and the Eq. 9 fit of the PSD recovers D
    # (fit_self_affine Notes), so the two D of a real track differ by up to ~0.25; 0.15 plus
    # twice the standard errors covers it here.
    tol = 0.15 + 2 * math.hypot(run.fit_log.D_err, run.fit_psd.D_err)
    assert abs(d_psd - d_hdc) < tol
    # Direction. The documented bias says D_hdc > D_psd. On the default range (all f up to 2/3
    # of Nyquist) these profiles give the opposite (D_psd − D_hdc ≈ +0.07…+0.09): the top
    # octave, wavelengths 0.11–0.33 mm (3–9 dx), flattens into a white noise floor, slope ≈ −1.6
    # instead of ≈ −2.4 below it (C_z extrapolated to lag 0 leaves ~2e-9 m², i.e. ~30 µm rms of
    # sensor noise, whose flat spectrum 2σ_n²dx ≈ 8e-14 m³ is a large part of S there; the
    # 1 µm print resolution is far below it). The PSD fit weights every octave alike, so the
    # floor pulls its slope, hence D, up; the C_z fit hardly sees it (C_z(λ) integrates all
    # wavelengths ≳ λ). Without the noise band, the documented direction holds.
    top = _local_slope(run.psd.f, run.psd.psd, F_NOISE, 0.67 * run.psd.f[-1])
    below = _local_slope(run.psd.f, run.psd.psd, 300.0, F_NOISE)
    print(
        f"\n{run.name}: D_hdc = {d_hdc:.3f}, D_psd = {d_psd:.3f} (all f), {d_band:.3f} "
        f"(f ≤ {F_NOISE:g} 1/m); PSD slope {below:.2f} below, {top:.2f} above"
    )
    assert top > below + 0.3  # the noise floor
    assert d_psd > d_band  # ... which raises the PSD-fit D
    assert 0.0 < d_hdc - d_band < 0.25  # the documented direction, on the noise-free band


# ------------------------------------------------------------------------------------------
# Summits, the two stations, and the Track
# ------------------------------------------------------------------------------------------


def test_summits_over_windows_of_xi_par_sit_above_the_mean_plane(run: Pipeline) -> None:
    s = run.summits
    assert s.window_samples == round(run.fit_log.xi_par / run.scan.dx)
    assert s.count > 100 and s.skipped < s.windows
    # the maximum over ~one correlation length sits above the mean plane, by less than the
    # maximum of ~160 independent Gaussian heights (~2.5 σ); maxima scatter less than heights
    assert 0 < s.shift < 2.5 * s.sigma
    assert 0.3 < s.scale < 1.2


def test_the_two_stations_of_one_track_agree(pipelines: dict[str, Pipeline]) -> None:
    a, b = (pipelines[n] for n in STATIONS)
    fa, fb = a.fit_log, b.fit_log
    # One surface (same aggregate and laying), two stations: the descriptors differ by the
    # texture's variation along the track (measured: D 2.31 / 2.37, ξ⊥ 3.0 / 3.3 mm, ξ∥ 6.0 /
    # 6.3 mm, σ 2.5 / 2.4 mm). The standard errors (±0.01 in D) do not cover that variation,
    # so the tolerances are physical: 0.15 in D and a factor 1.5 in lengths admit the usual
    # ±20 % spread of texture depth along one road, and catch anything systematic (a wrong
    # unit or spacing is a factor ≥ 25, a fit on the wrong branch a factor ≥ 2).
    assert abs(fa.D - fb.D) < 0.15
    for x, y in [(fa.xi_perp, fb.xi_perp), (fa.xi_par, fb.xi_par), (a.stats.sigma, b.stats.sigma)]:
        assert 1 / 1.5 < x / y < 1.5
    assert abs(a.fit_psd_band.D - b.fit_psd_band.D) < 0.15
    assert a.scan.dx == pytest.approx(b.scan.dx, rel=1e-6)


def test_track_from_scan_equals_the_explicit_pipeline(run: Pipeline) -> None:
    # Track.from_scan's documented steps: detrend, despike, detrend, C_z at 128 log lags, the
    # Eq. 9 fit (and the Eq. 8 fit beside it), φ with 100 bins, summits over the Eq. 8 ξ∥.
    # Parallel sums may differ in the last bits.
    s, t = run.scan, run.track
    d = rt.despike(rt.detrend(s.z, kind="linear"))
    z = rt.detrend(d.z, kind="linear")
    hdc = rt.height_difference_correlation(z, s.dx, lags="log", n_lags=128)
    fit = rt.fit_self_affine(hdc, model="eq9")
    paper = rt.fit_self_affine(hdc)
    stats = rt.height_distribution(z, bins=100)
    summ = rt.summits(z, s.dx, paper.xi_par)
    assert t.despiked is not None and t.despiked.removed == d.removed
    for got, want in [
        (t.D, fit.D),
        (t.xi_perp, fit.xi_perp),
        (t.xi_par, fit.xi_par),
        (t.sigma, stats.sigma),
        (t.skewness, stats.skewness),
        (t.kurtosis, stats.kurtosis),
        (t.summit_scale, summ.scale),
        (t.summit_shift, summ.shift),
    ]:
        assert got == pytest.approx(want, rel=1e-9)
    assert t.paper_descriptors is not None
    assert t.paper_descriptors.D == pytest.approx(paper.D, rel=1e-9)
    assert t.paper_descriptors.xi_par == pytest.approx(paper.xi_par, rel=1e-9)
    assert t.dx == s.dx
    assert t.sigma_descriptors == pytest.approx(fit.xi_perp * math.sqrt(3.5 - fit.D))
    assert t.heights is not None and t.heights.size == stats.count
    np.testing.assert_allclose(t.heights, stats.samples, rtol=1e-9, atol=1e-12)
    # the README's order (despike, then detrend) gives the same Eq. 8 fit within its errors
    assert abs(paper.D - run.fit_log.D) < 3 * run.fit_log.D_err + 0.01
    assert paper.xi_par == pytest.approx(run.fit_log.xi_par, rel=0.1)


def test_track_from_the_file_name_equals_track_from_the_scan(run: Pipeline) -> None:
    t = rt.Track.from_scan(rt.example_path(run.name))
    assert t.D == pytest.approx(run.track.D, rel=1e-9)
    assert t.xi_perp == pytest.approx(run.track.xi_perp, rel=1e-9)
    assert t.xi_par == pytest.approx(run.track.xi_par, rel=1e-9)
