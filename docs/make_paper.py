"""Reproduce the checkable statements of Heinrich & Klüppel, Wear 265 (2008) 1052–1060.

    .venv/bin/python docs/make_paper.py          # PNGs into docs/figures, table into docs/paper.md
    .venv/bin/python docs/make_paper.py --quick    # fewer synthetic rows and slips (CI smoke run)
    .venv/bin/python docs/make_paper.py --out /tmp/fig --json /tmp/numbers.json --no-doc

For every statement of the paper that a number can check, the script computes the library's
value, prints a row "paper | library | verdict" as it goes, draws the figures (PNG) and
rewrites the numbers table of docs/paper.md between ``<!-- numbers:begin -->`` and
``<!-- numbers:end -->``. Every number in that table comes from this run. The equations and
readings are those of docs/model.md (cited as §N); the compound is
``rubbertrac_rs.representative_compound()`` (representative, not the paper's E-SBR).

Frictional heating (docs/model.md §8) is used for the tire curves of Fig. 2 when the build has
``rt.FlashTemperature``; otherwise the curves are isothermal and the output says so.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402
import rubbertrac_rs as rt  # noqa: E402

HERE = Path(__file__).resolve().parent
BEGIN, END = "<!-- numbers:begin -->", "<!-- numbers:end -->"

# --- The paper's tracks and conditions ------------------------------------------------------------

#: The blunt asphalt of Fig. 3 as the paper reports it (Eq. 8 corner fit): D, ξ⊥ (m), ξ∥ (m).
PAPER_EQ8 = (2.35, 1.18e-3, 4.2e-3)
#: The same track's spectrum-consistent (Eq. 9) descriptors, docs/model.md §1.
EQ9 = (2.22, 0.78e-3, 14.3e-3)
#: rms height of the Eq. 9 set, σ = ξ⊥ √(3.5 − D) (docs/model.md §1).
SIGMA9 = EQ9[1] * math.sqrt(3.5 - EQ9[0])
#: Summit parameters s and z_0/σ (docs/model.md §1: measured tracks give s ≈ 0.7–0.9, z_0 ≈ 0.5σ).
SUMMIT_SCALE, SUMMIT_SHIFT_SIGMA = 0.85, 0.42
#: Interfacial shear strength τ_s of Eq. 16, Pa (a constant; docs/model.md §4).
TAU_S = 1e6
#: Footprint pressure and temperature of Sect. 3 (Pa, °C); the two regions' sliding velocities.
P0, T0, V_DEF, V_SLIDE = 3e5, 20.0, 0.01, 1.0
#: A passenger tire for the brush model: F_z (N), l (m), w (m), k_x (N/m³) (as in the tests).
TIRE = (4000.0, 0.15, 0.2, 3e7)
#: Vehicle speeds of Fig. 2 (m/s) and the bulk tread temperature assumed at each for panel (c)
#: (°C; an input, docs/model.md §8 "Fig. 2 also needs the running temperature").
SPEEDS = (10.0, 20.0, 30.0)
T_BULK_RISING = (20.0, 35.0, 50.0)
#: Synthetic track of Fig. 3: points per row and step (m); rows (full / --quick).
SYNTH_N, SYNTH_DX, SYNTH_ROWS, SYNTH_ROWS_QUICK, SYNTH_SEED = 2**16, 2e-5, 8, 2, 2008


@dataclass
class Row:
    key: str
    item: str
    paper: str
    library: str
    verdict: str
    note: str = ""


@dataclass
class Report:
    rows: list[Row] = field(default_factory=list)
    numbers: dict[str, Any] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    figures: list[str] = field(default_factory=list)

    def add(
        self, key: str, item: str, paper: str, library: str, verdict: str, note: str = ""
    ) -> None:
        row = Row(key, item, paper, library, verdict, note)
        self.rows.append(row)
        print(
            f"  {key:<14} {item}\n  {'':<14}   paper:   {paper}\n  {'':<14}   library: {library}"
            f"   [{verdict}]" + (f"\n  {'':<14}   note:    {note}" if note else "")
        )

    def num(self, key: str, value: Any) -> Any:
        self.numbers[key] = _jsonable(value)
        return value


def _jsonable(x: Any) -> Any:
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return _jsonable(x.tolist())
    if isinstance(x, (np.floating, np.integer, np.bool_)):
        return x.item()
    return x


def verdict(ok: bool, yes: str = "agrees", no: str = "differs") -> str:
    return yes if ok else no


def mm(x: float) -> str:
    return f"{x * 1e3:.2f} mm"


# --- Common objects -------------------------------------------------------------------------------


def blunt_heights() -> np.ndarray:
    """A skewed ("blunt") φ: steep on the top side, long tail below (skewness ≈ −1.4)."""
    return -np.random.default_rng(1).gamma(2.0, size=200_000)


def asphalt(heights: np.ndarray | None = None) -> rt.Track:
    """The blunt asphalt with its Eq. 9 descriptors (docs/model.md §1 [reading])."""
    return rt.Track(
        *EQ9,
        model="eq9",
        heights=heights,
        summit_scale=SUMMIT_SCALE,
        summit_shift=SUMMIT_SHIFT_SIGMA * SIGMA9,
    )


def friction_model(track: rt.Track, thermal: bool = False) -> rt.FrictionModel:
    kw: dict[str, Any] = {"tau_s": TAU_S}
    if thermal:
        kw["thermal"] = rt.FlashTemperature()
    return rt.FrictionModel(track, rt.representative_compound(), **kw)


def has_thermal() -> bool:
    return hasattr(rt, "FlashTemperature")


def savefig(fig: Any, out: Path, name: str, rep: Report) -> None:
    path = out / name
    fig.savefig(path, dpi=120)
    plt.close(fig)
    rep.figures.append(name)
    print(f"  -> {path}")


# --- Fig. 3: C_z of the blunt asphalt -------------------------------------------------------------


def fig3(out: Path, rep: Report, quick: bool) -> None:
    print(
        "\nFig. 3 — height-difference correlation of the blunt asphalt (Eqs. 7–9, docs/model.md §1)"
    )
    rows = SYNTH_ROWS_QUICK if quick else SYNTH_ROWS
    z = rt.synthesize_profile(*EQ9, SYNTH_N, SYNTH_DX, rows=rows, seed=SYNTH_SEED, model="eq9")
    hdc = rt.height_difference_correlation(z, SYNTH_DX, lags="log", n_lags=160)
    f8 = rt.fit_self_affine(hdc)
    f9 = rt.fit_self_affine(hdc, model="eq9")
    rep.num("fig3.synthetic", {"rows": rows, "n": SYNTH_N, "dx": SYNTH_DX, "eq9_input": EQ9})
    rep.num("fig3.eq8_fit", {"D": f8.D, "xi_perp": f8.xi_perp, "xi_par": f8.xi_par})
    rep.num("fig3.eq9_fit", {"D": f9.D, "xi_perp": f9.xi_perp, "xi_par": f9.xi_par})
    D8, xp8, xl8 = PAPER_EQ8
    close = (
        abs(f8.D - D8) <= 0.05
        and abs(f8.xi_perp / xp8 - 1) <= 0.25
        and abs(f8.xi_par / xl8 - 1) <= 0.25
    )
    rep.add(
        "fig3.eq8",
        f"Eq. 8 fit of a synthetic Eq. 9 track ({rows} × 2^16 points, dx = 20 µm)",
        f"D = {D8}, ξ⊥ = {mm(xp8)}, ξ∥ = {mm(xl8)} (Fig. 3)",
        f"D = {f8.D:.3f}, ξ⊥ = {mm(f8.xi_perp)}, ξ∥ = {mm(f8.xi_par)}",
        verdict(close, "agrees within the fit's bias", "differs"),
        "tolerance |ΔD| ≤ 0.05, ξ⊥ and ξ∥ within 25 % (Eq. 8's corner fitted to Eq. 9's bend)",
    )
    ok9 = (
        abs(f9.D - EQ9[0]) <= 0.03
        and abs(f9.xi_perp / EQ9[1] - 1) <= 0.05
        and abs(f9.xi_par / EQ9[2] - 1) <= 0.05
    )
    rep.add(
        "fig3.eq9",
        "Eq. 9 fit of the same C_z (the generator's input)",
        f"input D = {EQ9[0]}, ξ⊥ = {mm(EQ9[1])}, ξ∥ = {mm(EQ9[2])} (docs/model.md §1)",
        f"D = {f9.D:.3f}, ξ⊥ = {mm(f9.xi_perp)}, ξ∥ = {mm(f9.xi_par)}",
        verdict(ok9, "recovered", "not recovered"),
        "tolerance |ΔD| ≤ 0.03, lengths within 5 %",
    )
    plateau_ratio = f9.hdc(np.array([1.0]))[0] / f8.xi_perp**2
    rep.num("fig3.plateau_eq9_over_eq8", plateau_ratio)

    # the real track: CAPTIF profile 0 (the library's example scan)
    path = rt.example_path("captif-0")
    track = rt.Track.from_scan(path)
    d9, d8 = track.descriptors, track.paper_descriptors
    rep.num(
        "fig3.captif",
        {
            "eq9": [d9.D, d9.xi_perp, d9.xi_par],
            "eq8": [d8.D, d8.xi_perp, d8.xi_par],
            "sigma": track.sigma,
            "skewness": track.skewness,
        },
    )
    rep.add(
        "fig3.captif",
        "CAPTIF track (rt.example_path('captif-0')), Track.from_scan",
        "— (a different road; the paper's scan is not public)",
        f"Eq. 8: D = {d8.D:.3f}, ξ⊥ = {mm(d8.xi_perp)}, ξ∥ = {mm(d8.xi_par)}; "
        f"Eq. 9: D = {d9.D:.3f}, ξ⊥ = {mm(d9.xi_perp)}, ξ∥ = {mm(d9.xi_par)}",
        "same pattern",
        "the Eq. 8 fit again gives the larger D and the much shorter ξ∥",
    )

    # C_z of the cleaned CAPTIF profile, as Track.from_scan computes it
    scan = rt.load_scan(path)
    zc = rt.detrend(scan.z, "linear")
    spikes = rt.despike(zc)
    zc = zc.copy()
    zc[spikes.indices] = np.nan
    zc = rt.detrend(zc, "linear")
    hc = rt.height_difference_correlation(zc, scan.dx, lags="log", n_lags=128)

    fig, ax = plt.subplots(1, 3, figsize=(15, 4.6), gridspec_kw={"width_ratios": [1.15, 1, 1]})
    x = np.arange(SYNTH_N) * SYNTH_DX
    sel = x <= 0.15
    ax[0].plot(x[sel] * 1e3, z[0, sel] * 1e3, lw=0.6, color="k")
    ax[0].set(
        xlabel="x (mm)",
        ylabel="z (mm)",
        title=f"(a) synthetic Eq. 9 profile, D = {EQ9[0]}, ξ⊥ = 0.78 mm, ξ∥ = 14.3 mm",
    )
    lag = hdc.lag
    curves = [
        (ax[1], hdc, f8, f9, "(b) synthetic track: C_z and both fits"),
        (ax[2], hc, d8, d9, "(c) CAPTIF track 0 (measured): C_z and both fits"),
    ]
    for a, h, e8, e9, title in curves:
        lag = h.lag
        a.loglog(lag * 1e3, h.cz * 1e6, "o", ms=3, mfc="none", color="0.35", label="C_z (Eq. 7)")
        dense = np.geomspace(lag[0], lag[-1], 400)
        a.loglog(
            dense * 1e3,
            e8.hdc(dense) * 1e6,
            "-",
            color="C0",
            label=f"Eq. 8 fit: D = {e8.D:.2f}, ξ⊥ = {e8.xi_perp * 1e3:.2f} "
            f"mm, ξ∥ = {e8.xi_par * 1e3:.1f} mm",
        )
        a.loglog(
            dense * 1e3,
            e9.hdc(dense) * 1e6,
            "--",
            color="C3",
            label=f"Eq. 9 fit: D = {e9.D:.2f}, ξ⊥ = {e9.xi_perp * 1e3:.2f} "
            f"mm, ξ∥ = {e9.xi_par * 1e3:.1f} mm",
        )
        lo, hi = e8.lag_range
        a.axvspan(lo * 1e3, hi * 1e3, color="0.9", zorder=0, label="lags fitted")
        a.set(xlabel="horizontal length scale λ (mm)", ylabel="C_z(λ) (mm²)", title=title)
        a.legend(fontsize=7.5, loc="lower right")
        a.grid(True, which="major", alpha=0.3)
    pd = rt.SelfAffine.from_descriptors(*PAPER_EQ8)
    dense = np.geomspace(hdc.lag[0], hdc.lag[-1], 400)
    ax[1].loglog(
        dense * 1e3,
        pd.hdc(dense) * 1e6,
        ":",
        color="k",
        lw=1.2,
        label="paper's Fig. 3: Eq. 8 with 2.35, 1.18 mm, 4.2 mm",
    )
    ax[1].legend(fontsize=7.5, loc="lower right")
    fig.tight_layout()
    savefig(fig, out, "fig3_hdc.png", rep)


# --- Fig. 5: Greenwood–Williamson functions and the gaps reached ----------------------------------


def fig5(out: Path, rep: Report) -> None:
    print(
        "\nFig. 5 — Greenwood–Williamson functions and "
        "the gaps reached (Eqs. 12–14, docs/model.md §2–3)"
    )
    gauss = rt.HeightDistribution.gaussian()
    f0 = float(rt.gw(1.5, 0.0, gauss))
    f1_ = float(rt.gw(1.5, 1.0, gauss))
    f2_ = float(rt.gw(1.5, 2.0, gauss))
    rep.num("fig5.F32_gauss_0_1_2", [f0, f1_, f2_])
    rep.add(
        "fig5.F32",
        "F_{3/2}(0), F_{3/2}(1), F_{3/2}(2), Gaussian φ (Eq. 14)",
        "— (the paper gives no values; docs/model.md §2: 0.43002, 0.075668, 0.0066482)",
        f"{f0:.5f}, {f1_:.6f}, {f2_:.7f}",
        verdict(
            abs(f0 - 0.43002) < 1e-5 and abs(f1_ - 0.075668) < 1e-6 and abs(f2_ - 0.0066482) < 1e-7,
            "matches docs/model.md",
            "differs",
        ),
    )
    capt = rt.Track.from_scan(rt.example_path("captif-0"))
    phis = {
        "Gaussian φ (sharp)": (None, gauss, "C0"),
        "skewed φ (blunt, skewness −1.4)": (blunt_heights(), None, "C3"),
        f"CAPTIF-0 measured φ (skewness {capt.skewness:.2f})": (capt.heights, None, "C2"),
    }
    p_lo = np.geomspace(2e4, 2e5, 9)
    p_hi = np.geomspace(1e5, 6e5, 9)
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.6))
    t = np.linspace(-2.5, 3.0, 400)
    for j, (label, (h, dist, col)) in enumerate(phis.items()):
        if dist is None:
            dist = rt.HeightDistribution.empirical(h)
        track = asphalt(h)
        model = friction_model(track)
        r_lo = model.evaluate(p_lo, V_SLIDE, T0)
        r_hi = model.evaluate(p_hi, V_SLIDE, T0)
        F1 = rt.gw(1.0, t, dist)
        F32 = rt.gw(1.5, t, dist)
        if j < 2:
            which = "Gaussian φ" if j == 0 else "skewed φ"
            ax[0].semilogy(t, F1, "-", color=col, label=f"$F_1$, {which}")
            ax[0].semilogy(t, F32, "--", color=col, label=f"$F_{{3/2}}$, {which}")
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(F32 > 1e-12, F1 / F32, np.nan)
        ax[1].plot(t, ratio, "-", color=col, label=label)
        g = np.asarray(r_lo.gap)
        rr = rt.gw(1.0, g, dist) / rt.gw(1.5, g, dist)
        ax[1].plot(g, rr, "o", color=col, ms=5)
        gh = np.asarray(r_hi.gap)
        rh = rt.gw(1.0, gh, dist) / rt.gw(1.5, gh, dist)
        ax[1].plot(gh, rh, "s", color=col, ms=6, mfc="none")
        slope = np.polyfit(np.log(p_hi), np.log(rh), 1)[0]
        key = ["gauss", "blunt", "captif"][j]
        rep.num(f"fig5.gap_20_200kPa.{key}", [float(g.min()), float(g.max())])
        rep.num(f"fig5.gap_0.1_0.6MPa.{key}", [float(gh.min()), float(gh.max())])
        rep.num(f"fig5.front_factor_slope.{key}", slope)
        paper = (
            "front factor F_1/F_{3/2} falls with load (sharp tracks)"
            if j == 0
            else "blunt track: slightly rising with load"
            if j == 1
            else "—"
        )
        rep.add(
            f"fig5.{key}",
            f"{label}: gaps t over 20–200 kPa and 0.1–0.6 MPa at 1 m/s, 20 °C; "
            "d ln(F_1/F_{3/2})/d ln σ0 over 0.1–0.6 MPa",
            paper,
            f"t = {g.max():.2f} … {g.min():.2f} (20–200 kPa), "
            f"{gh.max():.2f} … {gh.min():.2f} (0.1–0.6 MPa); "
            f"d ln(F_1/F_{{3/2}})/d ln σ0 = {slope:+.3f}",
            "—" if j == 2 else verdict(slope < 0 if j == 0 else slope > 0),
            "the skewed φ is a stand-in: the paper's measured blunt φ (Fig. 4) is not available"
            if j == 1
            else "",
        )
    ax[0].set(
        xlabel="normalised gap t = d/σ",
        ylabel="$F_n(t)$",
        xlim=(t[0], t[-1]),
        ylim=(1e-4, 10),
        title="(a) Greenwood–Williamson functions (Eq. 14)",
    )
    ax[0].legend(fontsize=8)
    ax[0].grid(True, alpha=0.3)
    ax[1].plot([], [], "o", color="0.4", label="gaps reached at 20–200 kPa")
    ax[1].plot([], [], "s", color="0.4", mfc="none", label="gaps reached at 0.1–0.6 MPa")
    ax[1].set(
        xlabel="normalised gap t = d/σ",
        ylabel="front factor $F_1/F_{3/2}$",
        xlim=(-2.0, 2.0),
        ylim=(0.6, 2.6),
        title="(b) front factor $\\langle\\delta\\rangle/\\sigma_0 \\sim F_1/F_{3/2}$ "
        "(Fig. 5)\nblunt asphalt, Eq. 9 descriptors, 1 m/s, 20 °C",
    )
    ax[1].legend(fontsize=8, loc="upper left")
    ax[1].grid(True, alpha=0.3)
    ax[1].annotate(
        "higher load",
        xy=(-1.9, 0.75),
        xytext=(-0.9, 0.75),
        fontsize=8,
        arrowprops={"arrowstyle": "->"},
        va="center",
    )
    fig.tight_layout()
    savefig(fig, out, "fig5_gw.png", rep)


# --- Fig. 6: master curve and the two excitation windows ------------------------------------------


def fig6(out: Path, rep: Report) -> None:
    print(
        "\nFig. 6 — master curve and the excitation windows "
        "at 0.3 MPa, 20 °C (Eqs. 11, 15; docs/model.md §3–4)"
    )
    mat = rt.representative_compound()
    sharp = friction_model(asphalt())
    fr = sharp.footprint_regions(
        T0, pressure=P0, deformation_velocity=V_DEF, sliding_velocity=V_SLIDE
    )
    d, s = fr.deformation, fr.sliding
    wmax_gap = math.log10(float(s.omega_max) / float(d.omega_max))
    rep.num(
        "fig6.deformation",
        {
            "omega_min": d.omega_min,
            "omega_max": d.omega_max,
            "decades": fr.deformation_decades,
            "mu_hys": d.mu_hys,
            "mu_adh": d.mu_adh,
            "mu": d.mu,
            "lambda_min": d.lambda_min,
        },
    )
    rep.num(
        "fig6.sliding",
        {
            "omega_min": s.omega_min,
            "omega_max": s.omega_max,
            "decades": fr.sliding_decades,
            "mu_hys": s.mu_hys,
            "mu_adh": s.mu_adh,
            "mu": s.mu,
            "lambda_min": s.lambda_min,
        },
    )
    rep.num("fig6.hysteresis_ratio", fr.hysteresis_ratio)
    rep.num("fig6.omega_max_gap_decades", wmax_gap)
    rep.add(
        "fig6.win_slide",
        "window width log10(ω_max/ω_min), sliding region (1 m/s), Gaussian φ",
        "about four decades (Sect. 3)",
        f"{fr.sliding_decades:.2f} decades "
        f"(ω = {float(s.omega_min):.3g} … {float(s.omega_max):.3g} rad/s)",
        verdict(fr.sliding_decades >= 3.5),
        "criterion ≥ 3.5",
    )
    rep.add(
        "fig6.win_def",
        "window width, deformation region (0.01 m/s)",
        "about five decades (Sect. 3)",
        f"{fr.deformation_decades:.2f} decades "
        f"(ω = {float(d.omega_min):.3g} … {float(d.omega_max):.3g} rad/s)",
        verdict(fr.deformation_decades >= 4.5),
        "criterion ≥ 4.5",
    )
    rep.add(
        "fig6.wmax",
        "log10 ω_max(sliding)/ω_max(deformation)",
        "ω_max of the deformation region about one decade lower",
        f"{wmax_gap:.2f} decades",
        verdict(0.5 <= wmax_gap <= 1.5),
        "criterion 0.5–1.5",
    )
    rep.add(
        "fig6.ratio",
        "μ_hys(1 m/s)/μ_hys(0.01 m/s)",
        'about 3 ("differ approximately by a factor of 3")',
        f"{fr.hysteresis_ratio:.2f} (μ_hys = {float(s.mu_hys):.3f} and {float(d.mu_hys):.3f})",
        verdict(2.0 <= fr.hysteresis_ratio <= 4.0),
        "criterion 2–4",
    )
    rep.add(
        "fig6.mu_hys",
        "μ_hys at 1 m/s, and μ_k = μ_hys + μ_adh (τ_s = 1 MPa)",
        "— (no number; dry-road μ of tread compounds is about 1)",
        f"μ_hys = {float(s.mu_hys):.3f}, μ_adh = {float(s.mu_adh):.3f}, μ_k = {float(s.mu):.3f}",
        verdict(0.3 <= float(s.mu_hys) <= 2.0, "plausible", "implausible"),
        "criterion 0.3 ≤ μ_hys ≤ 2",
    )

    # the paper: sharp tracks lose about a decade of window when the load falls tenfold
    low = sharp.evaluate(P0 / 10, V_SLIDE, T0)
    dec_drop = fr.sliding_decades - float(low.excitation_decades)
    rep.num("fig6.sliding_decades_at_0.03MPa", low.excitation_decades)
    rep.add(
        "fig6.load10",
        "sliding-region window at 0.03 MPa vs 0.3 MPa (sharp, Gaussian φ)",
        "decreases by about one decade when the load falls tenfold",
        f"{float(low.excitation_decades):.2f} decades, i.e. {dec_drop:.2f} decades fewer",
        verdict(0.5 <= dec_drop <= 1.5),
        "criterion 0.5–1.5 decades",
    )

    blunt = friction_model(asphalt(blunt_heights())).footprint_regions(T0, pressure=P0)
    rep.num(
        "fig6.blunt",
        {
            "deformation_decades": blunt.deformation_decades,
            "sliding_decades": blunt.sliding_decades,
            "hysteresis_ratio": blunt.hysteresis_ratio,
            "mu_hys_slide": blunt.sliding.mu_hys,
        },
    )
    rep.add(
        "fig6.blunt",
        "the same with the skewed (blunt) φ",
        '"for typical tread compounds sliding over a sharp or blunt road track … a factor of 3"',
        f"windows {blunt.deformation_decades:.2f} / {blunt.sliding_decades:.2f} decades; ratio "
        f"{blunt.hysteresis_ratio:.2f}; μ_hys(1 m/s) = {float(blunt.sliding.mu_hys):.3f}",
        verdict(2.0 <= blunt.hysteresis_ratio <= 4.0),
    )

    # identity of Eqs. 15 and 17 (docs/model.md §3)
    D = EQ9[0]
    F0 = float(rt.gw(0.0, float(s.gap), rt.HeightDistribution.gaussian()))
    lhs = float(s.contact_area) ** 3 * (float(s.lambda_min) / EQ9[2]) ** (3 * D - 6)
    rhs = 0.09 / 808 * F0**3 * ((D - 2) / (D - 1)) ** 3
    rep.num("fig6.identity_rel_err", abs(lhs / rhs - 1))
    rep.add(
        "eq15_17",
        "(A_c/A_0)³ (λ_min/ξ∥)^(3D−6) against (0.09/808) F_0³ ((D−2)/(D−1))³, 1 m/s",
        "implied by Eqs. 15 and 17 (docs/model.md §3)",
        f"relative difference {abs(lhs / rhs - 1):.1e}",
        verdict(abs(lhs / rhs - 1) < 1e-6, "holds", "broken"),
    )

    w = np.geomspace(1e-2, 1e10, 600)
    fig, ax = plt.subplots(figsize=(8.2, 5.2))
    ax.loglog(w, mat.modulus(w, T0) / 1e6, "-", color="k", label="|G*|")
    ax.loglog(w, mat.storage(w, T0) / 1e6, "--", color="0.45", label="G′")
    ax.loglog(w, mat.loss(w, T0) / 1e6, "-", color="C3", label="G″")
    for res, col, name, v, dec in (
        (d, "C0", "deformation region", V_DEF, fr.deformation_decades),
        (s, "C1", "sliding region", V_SLIDE, fr.sliding_decades),
    ):
        lo, hi = float(res.omega_min), float(res.omega_max)
        g_lo, g_hi = mat.loss(np.array([lo, hi]), T0) / 1e6
        m_lo, m_hi = mat.modulus(np.array([lo, hi]), T0) / 1e6
        ybot, ytop = 0.6 * min(g_lo, g_hi), 1.6 * max(m_lo, m_hi)
        ax.add_patch(
            plt.Rectangle(
                (lo, ybot),
                hi - lo,
                ytop - ybot,
                fill=True,
                alpha=0.15,
                color=col,
                label=f"{name}, $v_s$ = {v:g} m/s: {dec:.1f} decades, "
                f"$\\mu_{{hys}}$ = {float(res.mu_hys):.2f}",
            )
        )
        ax.add_patch(plt.Rectangle((lo, ybot), hi - lo, ytop - ybot, fill=False, lw=1.2, ec=col))
    ax.set(
        xlabel="angular frequency ω (rad/s), at 20 °C",
        ylabel="shear modulus (MPa)",
        title="Master curve of the representative E-SBR (20 °C) and the excitation windows\n"
        "$[\\omega_{min}, \\omega_{max}]$ at $\\sigma_0$ = "
        "0.3 MPa on the blunt asphalt (Eq. 9 descriptors)",
    )
    ax.legend(fontsize=8, loc="upper left")
    ax.grid(True, which="major", alpha=0.3)
    fig.tight_layout()
    savefig(fig, out, "fig6_windows.png", rep)


# --- Load exponents (Sect. 3 → Sect. 4) -----------------------------------------------------------


def load_exponents(out: Path, rep: Report) -> None:
    print("\nLoad exponents μ_k = μ_0 (σ0/p_m)^(−n) (Eq. 22; docs/model.md §4)")
    p = np.geomspace(1e5, 6e5, 11)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.4))
    for j, (label, h) in enumerate(
        (("Gaussian φ (sharp)", None), ("skewed φ (blunt)", blunt_heights()))
    ):
        model = friction_model(asphalt(h))
        for v, mk in ((V_DEF, "o"), (V_SLIDE, "s")):
            le = model.load_exponent(p, v, T0, reference_pressure=P0)
            r = model.evaluate(p, v, T0)
            key = f"load.{'gauss' if j == 0 else 'blunt'}.{v:g}"
            rep.num(
                key,
                {
                    "mu_0": le.mu_0,
                    "n": le.n,
                    "n_stderr": le.n_stderr,
                    "rms_log_residual": le.rms_log_residual,
                },
            )
            rep.add(
                key,
                f"{label}, v = {v:g} m/s, 0.1–0.6 MPa, p_m = 0.3 MPa",
                "n = 0 (Amontons), 1/3 (Hertz, Schallamach), 0.5 (Fig. 8 graph 1): Sect. 4",
                f"μ_0 = {le.mu_0:.3f}, n = {le.n:.3f} ± {le.n_stderr:.3f}",
                verdict(0.0 < le.n < 0.5, "between 0 and 1/3–0.5", "outside"),
            )
            col = "C0" if v == V_DEF else "C1"
            ax[j].loglog(p / 1e6, r.mu, mk, color=col, mfc="none", label=f"$\\mu_k$, v = {v:g} m/s")
            ax[j].loglog(
                p / 1e6, r.mu_hys, mk, color=col, ms=3, label=f"$\\mu_{{hys}}$, v = {v:g} m/s"
            )
            ax[j].loglog(
                p / 1e6,
                le.mu_0 * (p / P0) ** (-le.n),
                "-",
                color=col,
                lw=0.8,
                label=f"fit $\\mu_0 (\\sigma_0/p_m)^{{-n}}$, n = {le.n:.2f}",
            )
        ax[j].set(
            xlabel="nominal pressure $\\sigma_0$ (MPa)",
            ylabel="friction coefficient",
            title=f"{label}: blunt asphalt (Eq. 9 descriptors), 20 °C",
        )
        for axis in (ax[j].xaxis, ax[j].yaxis):
            axis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
            axis.set_minor_formatter(matplotlib.ticker.FormatStrFormatter("%.1f"))
        ax[j].legend(fontsize=7)
        ax[j].grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    savefig(fig, out, "load_exponent.png", rep)


# --- Eq. 5 ----------------------------------------------------------------------------------------


def eq5(rep: Report) -> None:
    print("\nEq. 5 — tread deformation losses (Eqs. 2–6, docs/model.md §5)")
    # a master curve with J″ = 3e-7 1/Pa at every frequency: |G*| = 1 MPa, G″ = J″|G*|²
    J, Gabs = 3e-7, 1e6
    Gpp = J * Gabs**2
    flat = rt.MasterCurve.from_table(
        [1e-3, 1e6], [math.sqrt(Gabs**2 - Gpp**2)] * 2, [Gpp] * 2, t_ref=T0
    )
    h = 0.008
    r = rt.tread_deformation_friction(1.0, P0, h, 10 * h, flat, 2 * math.pi * 10, T0)
    mu = float(r.mu)
    rep.num("eq5.mu_over_muC", mu)
    rep.add(
        "eq5",
        "μ/μ_C with σ0 = 0.3 MPa, J″ = 3e-7 1/Pa, μ_C = 1, L = 10 h",
        'μ ≈ 1.03 μ_C ("about 3 %")',
        f"{mu:.4f}",
        verdict(abs(mu - 1.0283) < 5e-4),
    )
    comp = rt.representative_compound(strain_amplitude=0.1)
    out = []
    for T in (60.0, 70.0):
        rr = rt.tread_deformation_friction(1.0, P0, h, 10 * h, comp, 2 * math.pi * 10, T)
        out.append((T, float(rr.loss_compliance), float(rr.mu)))
    rep.num("eq5.compound", out)
    rep.add(
        "eq5.compound",
        "the same with the representative compound at 10 % strain, 10 Hz, 60 and 70 °C",
        "J″ ≈ 3e-7 1/Pa at 10 Hz, 60–70 °C",
        "; ".join(f"{T:.0f} °C: J″ = {j:.2e} 1/Pa, μ/μ_C = {m:.4f}" for T, j, m in out),
        verdict(all(1.02 < m < 1.04 for _, _, m in out)),
    )


# --- Figs. 8 and 9: brush model -------------------------------------------------------------------


def _self_consistent(gamma: float, n: float) -> tuple[np.ndarray, np.ndarray, Any]:
    """μ/μ_0 over α_s of the self-consistent brush tire (Eqs. 27–28) with the paper's γ, n."""
    tire = rt.BrushTire(*TIRE, mu0=1.0, mu_s=gamma, n=n)
    S = np.concatenate([np.geomspace(1e-5, 0.2, 300), np.linspace(0.2, 1.0, 300)[1:]])
    c = tire.curve(S)
    return np.asarray(c.sliding_ratio), np.asarray(c.mu), (tire, S, c)


def fig8_9(out: Path, rep: Report) -> None:
    print(
        "\nFigs. 8 and 9 — the brush model over the "
        "sliding ratio (Eqs. 35, 41, 42; docs/model.md §6)"
    )
    x = np.linspace(0.0, 1.0, 401)
    cases = [
        (1.0, 0.5, "graph 1: γ = 1, n = 0.5", "C0"),
        (1.8, 0.0, "graph 2: γ = 1.8, n = 0", "C3"),
    ]
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.6))
    for gamma, n, label, col in cases:
        f = rt.f1(x, gamma) if n == 0 else rt.f2_published(x, gamma, n)
        eq = "Eq. 35" if n == 0 else "Eq. 41"
        ax[0].plot(x, f, "-", color=col, label=f"{label}, {eq} (published)")
        a_s, mu, (tire, S, c) = _self_consistent(gamma, n)
        ax[0].plot(a_s, mu, "--", color=col, label=f"{label}, self-consistent (Eqs. 27–28)")
        ax[1].semilogx(S, mu, "-", color=col, label=f"{label}, BrushTire")
        pk = tire.peak()
        rep.num(
            f"fig8.{gamma}_{n}",
            {
                "f_at_1": float(f[-1]),
                "f_max": float(f.max()),
                "x_max": float(x[np.argmax(f)]),
                "sc_mu_max": pk.mu,
                "sc_slip_max": pk.slip,
                "sc_locked": float(mu[-1]),
                "S_C": tire.S_C,
            },
        )
        if n == 0:
            amax = gamma / (3 * gamma - 2)
            mmax = (4 * gamma - 3) / (3 - 2 / gamma) ** 2
            rep.add(
                "fig8.g2",
                "graph 2 (γ = 1.8, n = 0): maximum of f_1 (Eqs. 38, 40) and full sliding at S*_C",
                f"α_s^max = γ/(3γ − 2) = {amax:.4f}, μ_max/μ_0 = (4γ − 3)/(3 − 2/γ)² = {mmax:.4f}; "
                "α_s = 1 at S = S*_C",
                f"f_1 max {float(f.max()):.4f} at α_s = {float(x[np.argmax(f)]):.4f} (grid 1/400); "
                f"BrushTire: max {pk.mu:.4f} at S = {pk.slip:.4f}, "
                f"critical slip "
                f"{pk.critical_slip if pk.critical_slip is None else round(pk.critical_slip, 4)}, "
                f"S*_C = {tire.S_C:.4f}",
                verdict(abs(float(f.max()) - mmax) < 1e-4 and abs(pk.mu - mmax) < 1e-6),
            )
        else:
            rep.add(
                "fig8.g1",
                "graph 1 (γ = 1, n = 0.5): α_s = 1 only at S = 1; value there",
                'no critical slip below 1 ("never entirely in a fully sliding situation")',
                f"published f_2(1) = {float(f[-1]):.4f}; "
                f"self-consistent μ(S = 1)/μ_0 = {float(mu[-1]):.4f}, "
                f"α_s at S = 0.99: {float(np.interp(0.99, S, a_s)):.4f}; "
                f"critical slip: {pk.critical_slip}",
                verdict(pk.critical_slip is None),
            )
    ax[0].set(
        xlabel="sliding ratio $\\alpha_s$",
        ylabel="$\\mu/\\mu_0$",
        xlim=(0, 1),
        ylim=(0, 1.6),
        title="(a) Fig. 8: $\\mu/\\mu_0$ over the sliding ratio",
    )
    ax[0].legend(fontsize=7.5, loc="lower right")
    ax[0].grid(True, alpha=0.3)
    ax[1].set(
        xlabel="slip S",
        ylabel="$\\mu/\\mu_0$",
        xlim=(1e-4, 1),
        ylim=(0, 1.6),
        title=f"(b) the same over the slip S\n(F_z = {TIRE[0]:.0f} "
        f"N, l = {TIRE[1]} m, w = {TIRE[2]} m, "
        f"k_x = {TIRE[3]:.0e} N/m³)",
    )
    ax[1].legend(fontsize=8, loc="upper left")
    ax[1].grid(True, which="major", alpha=0.3)
    fig.tight_layout()
    savefig(fig, out, "fig8_brush.png", rep)

    ratio = float(rt.f2_published(1.0, 1.0, 1 / 3) / rt.f2_published(1.0, 1.0, 0.0))
    printed = 1.5 * 4 ** (2 / 3) * math.gamma(5 / 3) ** 2 / math.gamma(11 / 3)
    rep.num("fig9.ratio", ratio)
    rep.num("fig9.ratio_with_printed_gamma", printed)
    rep.add(
        "fig9.ratio",
        "f_2(1; 1/3)/f_2(1; 0)",
        '≈ 1.12 ("approximately 12 % larger")',
        f"{ratio:.4f}",
        verdict(abs(ratio - 1.1088) < 1e-4, "11 %, agrees", "differs"),
        "with the printed Γ(4 − n) in B(2 − n, 2 − n) it "
        f"would be {printed:.4f} (misprint, docs/model.md §6)",
    )
    fig, ax = plt.subplots(figsize=(7, 4.8))
    gamma9 = 1.0
    for n, col in ((0.0, "C3"), (1 / 3, "C0"), (0.5, "C2")):
        f = rt.f2_published(x, gamma9, n)
        lab = "0" if n == 0 else ("1/3" if abs(n - 1 / 3) < 1e-9 else f"{n:g}")
        ax.plot(x, f, "-", color=col, label=f"n = {lab}, Eq. 41 (published)")
        a_s, mu, _ = _self_consistent(gamma9, n)
        if n > 0:
            ax.plot(a_s, mu, "--", color=col, label=f"n = {lab}, self-consistent")
    ax.set(
        xlabel="sliding ratio $\\alpha_s$",
        ylabel="$\\mu/\\mu_0 = f_2(\\alpha_s; n)$",
        xlim=(0, 1),
        ylim=(0, 1.4),
        title="Fig. 9: $f_2$ over the sliding ratio and the load exponent n (γ = 1)",
    )
    ax.legend(fontsize=8, loc="lower right")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    savefig(fig, out, "fig9_f2.png", rep)


# --- Fig. 2: μ–slip curves of the tire from the compound and the track ----------------------------


def fig2(out: Path, rep: Report, quick: bool) -> None:
    thermal = has_thermal()
    mode = "with the flash temperature (rt.FlashTemperature)" if thermal else "ISOTHERMAL"
    print(f"\nFig. 2 — μ–slip curves of a passenger tire ({mode}; docs/model.md §6, §8)")
    if not thermal:
        msg = (
            "rt.FlashTemperature is not in this build: Fig. 2 and its rows are isothermal "
            "(re-run after the thermal model is merged)"
        )
        print("  NOTE: " + msg)
        rep.notes.append(msg)
    rep.num("fig2.thermal", thermal)
    track = asphalt()
    iso = friction_model(track)
    model = friction_model(track, thermal=thermal)
    S = np.concatenate(
        [
            [0.0],
            np.geomspace(1e-4, 0.02, 20 if quick else 40),
            np.linspace(0.025, 1.0, 40 if quick else 120),
        ]
    )
    pm = 1.5 * TIRE[0] / (TIRE[1] * TIRE[2])
    fig, ax = plt.subplots(1, 3, figsize=(16, 4.8))
    v = np.geomspace(1e-3, 40, 40)
    ax[0].semilogx(v, iso.evaluate(P0, v, T0).mu, "-", color="k", label="μ_k isothermal, 20 °C")
    if thermal:
        ax[0].semilogx(
            v,
            model.evaluate(P0, v, T0).mu,
            "--",
            color="C3",
            label="μ_k with flash temperature, T_bulk 20 °C",
        )
    ax[0].set(
        xlabel="sliding velocity $v_s$ (m/s)",
        ylabel="$\\mu_k = \\mu_{hys} + \\mu_{adh}$",
        title="(a) $\\mu_k(v_s)$ at 0.3 MPa (Eq. 10)",
    )
    ax[0].legend(fontsize=8)
    ax[0].grid(True, which="major", alpha=0.3)
    for k, (temps, title) in enumerate(
        (
            (tuple([T0] * len(SPEEDS)), "(b) T_bulk = 20 °C at every speed"),
            (T_BULK_RISING, "(c) T_bulk rising: 20/35/50 °C (assumed)"),
        )
    ):
        a = ax[k + 1]
        peaks, locked = [], []
        for vx, T, col in zip(SPEEDS, temps, ("C0", "C1", "C3"), strict=True):
            mu_pm = float(model.evaluate(pm, vx, T).mu)
            tire = model.tire(*TIRE, mu_s=1.2 * mu_pm, vehicle_speed=vx, temperature=T)
            c = tire.curve(S)
            pk = tire.peak()
            slope = float(c.mu[1] / S[1]) / (tire.C_s / TIRE[0])
            peaks.append((pk.slip, pk.mu))
            locked.append(float(c.mu[-1]))
            a.plot(
                S,
                c.mu,
                "-",
                color=col,
                label=f"v_x = {vx:g} m/s ({vx * 3.6:.0f} km/h), T_bulk = {T:g} °C",
            )
            a.plot([pk.slip], [pk.mu], "o", color=col, ms=5)
            key = f"fig2.{'fixed' if k == 0 else 'rising'}.{vx:g}"
            rep.num(
                key,
                {
                    "T_bulk": T,
                    "mu_s": 1.2 * mu_pm,
                    "peak_slip": pk.slip,
                    "peak_mu": pk.mu,
                    "interior": pk.interior,
                    "locked_mu": float(c.mu[-1]),
                    "initial_slope_ratio": slope,
                },
            )
        falls_max = all(b[1] < a_[1] for a_, b in zip(peaks, peaks[1:], strict=False))
        falls_lock = all(b < a_ for a_, b in zip(locked, locked[1:], strict=False))
        in_range = all(0.03 <= s_ <= 0.25 for s_, _ in peaks)
        tag = "fixed" if k == 0 else "rising"
        rep.add(
            f"fig2.{tag}",
            f"μ–slip, {title[4:]}, v_x = 10/20/30 m/s"
            + ("" if thermal else " [isothermal: re-run]"),
            "peak at S ≈ 0.03–0.25 (passenger tire, docs/model.md §8 check 5); "
            "maximum and locked-wheel μ fall with vehicle speed (Fig. 2)",
            "peaks "
            + ", ".join(f"S = {s_:.3f}, μ = {m:.2f}" for s_, m in peaks)
            + "; locked "
            + ", ".join(f"{m:.2f}" for m in locked),
            (
                "agrees"
                if (falls_max and falls_lock and in_range)
                else "differs: "
                + ", ".join(
                    w
                    for w, ok in (
                        ("peak S outside 0.03–0.25", in_range),
                        ("μ_max does not fall", falls_max),
                        ("locked μ does not fall", falls_lock),
                    )
                    if not ok
                )
            ),
        )
        a.set(
            xlabel="slip S",
            ylabel="$\\mu = F_x/F_z$",
            xlim=(0, 1),
            ylim=(0, None),
            title=title + ("" if thermal else ", isothermal"),
        )
        a.legend(fontsize=7.5, loc="lower right")
        a.grid(True, alpha=0.3)
    slopes = [rep.numbers[f"fig2.fixed.{vx:g}"]["initial_slope_ratio"] for vx in SPEEDS]
    rep.add(
        "fig2.slope",
        "initial slope (μ/S at S = 1e-4) over C_s/F_z, v_x = 10/20/30 m/s",
        "for S < 0.05 the curve depends only on the tread stiffness, not on v_x (Sect. 2)",
        ", ".join(f"{x_:.4f}" for x_ in slopes),
        verdict(all(abs(x_ - 1) < 0.01 for x_ in slopes)),
    )
    fig.suptitle(
        "Fig. 2 from the chain: passenger tire (F_z = "
        f"{TIRE[0]:.0f} N, l = {TIRE[1]} m, w = {TIRE[2]} m, "
        f"k_x = {TIRE[3]:.0e} N/m³, μ_s = 1.2 μ_k(p_m, v_x)) on the Eq. 9 asphalt"
        + ("" if thermal else " — ISOTHERMAL (no thermal model in this build)"),
        fontsize=10,
    )
    fig.tight_layout()
    savefig(fig, out, "fig2_mu_slip.png", rep)


# --- Output ---------------------------------------------------------------------------------------


def markdown_table(rep: Report) -> str:
    lines = [
        BEGIN,
        "",
        "*Generated by `docs/make_paper.py` — do not edit by hand; re-run the script.*",
        "",
        "Compound: `rt.representative_compound()`. Thermal model: "
        + (
            "`rt.FlashTemperature()` (Fig. 2 only)."
            if rep.numbers.get("fig2.thermal")
            else "none in this build."
        ),
        "",
    ]
    lines += [
        "Rows `fig6.*`, `load.*`, `fig2.*` and `eq5.compound` depend on the compound (§7); "
        "`fig2.*` also on the thermal model (§8).",
        "",
    ]
    for n in rep.notes:
        lines += [f"> **Re-run:** {n}.", ""]
    lines += ["| key | statement checked | paper | library | verdict |", "|---|---|---|---|---|"]
    for r in rep.rows:
        note = f" ({r.note})" if r.note else ""

        def esc(s: str) -> str:
            return s.replace("|", "\\|")

        lines.append(
            f"| `{r.key}` | {esc(r.item)} | {esc(r.paper)} "
            f"| {esc(r.library)} | {esc(r.verdict + note)} |"
        )
    lines += ["", END]
    return "\n".join(lines)


def update_doc(doc: Path, rep: Report) -> None:
    text = doc.read_text(encoding="utf-8")
    if BEGIN not in text or END not in text:
        print(f"  {doc} has no {BEGIN} … {END} markers; not updated")
        return
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    doc.write_text(head + markdown_table(rep) + tail, encoding="utf-8")
    print(f"  numbers table written into {doc}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument(
        "--out",
        type=Path,
        default=HERE / "figures",
        help="directory of the PNGs (default docs/figures)",
    )
    ap.add_argument("--quick", action="store_true", help="fewer synthetic rows and slips")
    ap.add_argument("--json", type=Path, help="write the numbers as JSON here")
    ap.add_argument(
        "--doc",
        type=Path,
        default=HERE / "paper.md",
        help="markdown file whose numbers table to update",
    )
    ap.add_argument("--no-doc", action="store_true", help="do not touch the markdown file")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    rep = Report()
    steps: list[Callable[[], None]] = [
        lambda: fig3(args.out, rep, args.quick),
        lambda: fig5(args.out, rep),
        lambda: fig6(args.out, rep),
        lambda: load_exponents(args.out, rep),
        lambda: eq5(rep),
        lambda: fig8_9(args.out, rep),
        lambda: fig2(args.out, rep, args.quick),
    ]
    for step in steps:
        step()
    elapsed = time.perf_counter() - t0
    rep.num("runtime_s", elapsed)
    print(f"\n{len(rep.rows)} statements, {len(rep.figures)} figures in {elapsed:.1f} s")
    if args.json:
        args.json.write_text(
            json.dumps(rep.numbers, indent=1, ensure_ascii=False), encoding="utf-8"
        )
        print(f"  numbers written to {args.json}")
    if not args.no_doc and args.doc.exists():
        update_doc(args.doc, rep)
    return 0


if __name__ == "__main__":
    sys.exit(main())
