"""Command line: ``python -m rubbertrac_rs analyse [scan]`` (also installed as ``rubbertrac``).

Runs the surface pipeline of docs/model.md §1 on a scan — by default the bundled CAPTIF road
profile — and prints what the friction model needs of the road: the self-affine descriptors
D, ξ⊥, ξ∥ from C_z, both the spectrum-consistent set the friction chain takes (the C_z implied
by Eq. 9) and the paper's Eq. 8 corner fit (Fig. 3), with their standard errors, the
cross-check from the PSD (Eq. 9), the height distribution and the summit parameters s and
z_0; then the friction of the built-in compound on the track and the brush tire's μ–slip
curves at several vehicle speeds, with frictional heating (docs/model.md §8) unless
--isothermal. Writes plots of C_z and the fits and of friction and μ–slip.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

import rubbertrac_rs as rt


def _analyse(args: argparse.Namespace) -> dict[str, Any]:
    path = Path(args.scan) if args.scan else rt.example_path("captif-0")
    kwargs: dict[str, Any] = {}
    if args.dx is not None:
        kwargs["dx"] = args.dx
    scan = rt.load_scan(path, **kwargs)
    dx = scan.dx
    print(f"scan      {path.name}: {scan!r}")
    # The descriptors, φ and the summits come from Track.from_scan, so that the CLI prints what
    # the friction model will use; the same cleaned heights feed the plot and the PSD check.
    track = rt.Track.from_scan(scan, detrend=args.detrend)
    cleaned = track.despiked
    assert cleaned is not None and track.height_statistics is not None
    assert track.summit_statistics is not None
    z = rt.detrend(cleaned.z, kind=args.detrend)
    print(
        f"despike   removed {cleaned.removed} points "
        f"({100 * cleaned.fraction:.2f} % of the measured points); detrend: {args.detrend}"
    )

    hdc = rt.height_difference_correlation(z, dx, lags="log", n_lags=128)
    fit9 = track.descriptors  # what the friction chain takes (Eq. 9 set)
    fit = track.paper_descriptors  # the paper's Eq. 8 corner fit (Fig. 3)
    assert fit is not None
    nperseg = min(args.nperseg, z.shape[-1])
    psd, fit_psd, psd_error = _psd_cross_check(z, dx, nperseg, args.max_gap)
    stats = track.height_statistics
    summ = track.summit_statistics

    for label, f in (
        (f"Eq. {fit9.model[2:]}, the friction model's descriptors", fit9),
        ("Eq. 8, the paper's Fig. 3 way to report a track", fit),
    ):
        lo, hi = f.lag_range
        print(f"C_z fit   ({label}; lags {lo * 1e3:.3g}–{hi * 1e3:.3g} mm, {f.n_points} points)")
        print(f"          D      = {f.D:.3f} ± {f.D_err:.3f}")
        print(f"          ξ⊥     = {f.xi_perp * 1e3:.3f} ± {f.xi_perp_err * 1e3:.3f} mm")
        print(f"          ξ∥     = {f.xi_par * 1e3:.3f} ± {f.xi_par_err * 1e3:.3f} mm")
    if psd is not None:
        print(
            f"PSD fit   (Eq. 9, Welch {psd.n_segments} segments of {nperseg}, "
            f"{psd.n_skipped} skipped for dropout gaps > {args.max_gap} samples, "
            f"{psd.n_bridged} samples bridged)"
        )
    if fit_psd is not None:
        print(
            f"          D = {fit_psd.D:.3f} ± {fit_psd.D_err:.3f},  "
            f"ξ⊥ = {fit_psd.xi_perp * 1e3:.3f} mm,  ξ∥ = {fit_psd.xi_par * 1e3:.3f} mm"
        )
    elif psd is not None:
        print(f"          not determined: {psd_error}")
    else:
        print(f"PSD fit   not determined: {psd_error}")
    print(
        f"heights   σ = {stats.sigma * 1e3:.3f} mm, skewness = {stats.skewness:.3f}, "
        f"kurtosis = {stats.kurtosis:.3f}"
    )
    print(
        f"summits   window ξ∥ (Eq. 8) = {summ.window * 1e3:.3g} mm: {summ.count} summits, "
        f"s = {summ.scale:.3f}, "
        f"z_0 = {summ.shift * 1e3:.3f} mm"
    )

    result = {
        "scan": str(path),
        "dx": dx,
        "points": int(z.size),
        "dropouts": int(np.isnan(scan.z).sum()),
        "despiked": int(cleaned.removed),
        "hdc_fit": {
            "D": fit.D,
            "D_err": fit.D_err,
            "xi_perp": fit.xi_perp,
            "xi_perp_err": fit.xi_perp_err,
            "xi_par": fit.xi_par,
            "xi_par_err": fit.xi_par_err,
            "lag_range": list(fit.lag_range),
        },
        "hdc_fit_eq9": {
            "D": fit9.D,
            "D_err": fit9.D_err,
            "xi_perp": fit9.xi_perp,
            "xi_perp_err": fit9.xi_perp_err,
            "xi_par": fit9.xi_par,
            "xi_par_err": fit9.xi_par_err,
            "lag_range": list(fit9.lag_range),
            "model": fit9.model,
        },
        "psd_fit": None
        if fit_psd is None
        else {
            "D": fit_psd.D,
            "D_err": fit_psd.D_err,
            "xi_perp": fit_psd.xi_perp,
            "xi_par": fit_psd.xi_par,
            "nperseg": nperseg,
            "max_gap": args.max_gap,
        },
        "psd_fit_error": psd_error,
        "heights": {"sigma": stats.sigma, "skewness": stats.skewness, "kurtosis": stats.kurtosis},
        "summits": {"count": int(summ.count), "scale": summ.scale, "shift": summ.shift},
    }
    friction = None if args.no_friction else _friction(track, args)
    if friction is not None:
        result["friction"] = friction["json"]
    if not args.no_plot:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        png = out / f"{path.stem}.png"
        _plot(hdc, fit, fit9, psd, fit_psd, png, title=path.name)
        print(f"plot      {png}")
        result["plot"] = str(png)
        if friction is not None:
            png_f = out / f"{path.stem}-friction.png"
            _plot_friction(friction, png_f, title=path.name)
            print(f"plot      {png_f}")
            result["friction_plot"] = str(png_f)
    return result


#: The tire of the demo: F_z = 4 kN, l = 15 cm, w = 20 cm, k_x = 3e7 N/m³ (a passenger tire).
DEMO_TIRE = (4000.0, 0.15, 0.2, 3e7)
#: Static over kinetic friction at p_m for the demo tire (γ of Sect. 4).
DEMO_GAMMA = 1.2


def _friction(track: Any, args: argparse.Namespace) -> dict[str, Any]:
    """Friction of the built-in compound on the analysed track (Eqs. 10–17), with frictional
    heating unless ``--isothermal``, and the brush tire's μ–slip curves from it (Sect. 4)."""
    mat = rt.representative_compound()
    thermal = None if args.isothermal else rt.FlashTemperature()
    model = rt.FrictionModel(track, mat, tau_s=args.tau_s, thermal=thermal)
    T, p0 = args.temperature, args.pressure
    v = np.logspace(-4, 1.5, 34)
    r = model.evaluate(p0, v, T)
    heat = "isothermal" if thermal is None else "with flash heating (docs/model.md §8)"
    print(
        f"friction  representative E-SBR compound (built in, not a measurement) on this track, "
        f"{heat}: σ0 = {p0 / 1e6:g} MPa, T = {T:g} °C, τ_s = {args.tau_s / 1e6:g} MPa"
    )
    print("          v (m/s)   μ_k     μ_hys   μ_adh   λ_min (µm)  window (dec)  T_c (°C)")
    for i in range(0, v.size, 3):
        print(
            f"          {v[i]:8.4f}  {r.mu[i]:.4f}  {r.mu_hys[i]:.4f}  {r.mu_adh[i]:.4f}  "
            f"{r.lambda_min[i] * 1e6:10.2f}  {np.log10(r.omega_max[i] / r.omega_min[i]):8.2f}"
            f"  {r.contact_temperature[i]:8.1f}"
        )
    le = model.load_exponent(np.geomspace(0.05e6, 0.6e6, 8), 1.0, T)
    print(
        f"          load exponent at 1 m/s over 0.05–0.6 MPa: μ = μ_0 (σ0/p_0)^(−n), "
        f"μ_0 = {le.mu_0:.4f} at p_0 = {le.reference_pressure / 1e6:g} MPa, n = {le.n:.4f}"
    )
    pm = 1.5 * DEMO_TIRE[0] / (DEMO_TIRE[1] * DEMO_TIRE[2])
    slips = np.linspace(0.0, 1.0, 401)
    curves = []
    for vx in args.vehicle_speed:
        mu_pm = float(model.evaluate(pm, vx, T).mu)
        tire = model.tire(*DEMO_TIRE, mu_s=DEMO_GAMMA * mu_pm, vehicle_speed=vx, temperature=T)
        curve = tire.curve(slips)
        peak = tire.peak()
        start = float(tire.curve([1e-4]).mu[0]) / 1e-4
        print(
            f"tire      brush model, F_z = {DEMO_TIRE[0]:g} N, v_x = {vx:g} m/s, "
            f"μ_s = {DEMO_GAMMA:g} μ_k(p_m): μ_max = {peak.mu:.4f} at S = {peak.slip:.4f}, "
            f"locked wheel μ = {curve.mu[-1]:.4f}, μ/S at S = 1e-4: {start:.2f} "
            f"(C_s/F_z = {tire.C_s / DEMO_TIRE[0]:.2f})"
        )
        curves.append({"vehicle_speed": vx, "curve": curve, "peak": peak})
    js = {
        "temperature": T,
        "pressure": p0,
        "tau_s": args.tau_s,
        "thermal": thermal is not None,
        "velocity": v.tolist(),
        "mu": np.asarray(r.mu).tolist(),
        "mu_hys": np.asarray(r.mu_hys).tolist(),
        "mu_adh": np.asarray(r.mu_adh).tolist(),
        "contact_temperature": np.asarray(r.contact_temperature).tolist(),
        "load_exponent": {"mu_0": le.mu_0, "n": le.n, "reference_pressure": le.reference_pressure},
        "tire": [
            {
                "vehicle_speed": c["vehicle_speed"],
                "peak_mu": c["peak"].mu,
                "peak_slip": c["peak"].slip,
                "locked_mu": float(c["curve"].mu[-1]),
            }
            for c in curves
        ],
    }
    return {"json": js, "v": v, "r": r, "slips": slips, "curves": curves, "heat": heat}


def _plot_friction(f: dict[str, Any], png: Path, *, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    r = f["r"]
    a.semilogx(f["v"], r.mu, "k-", label="μ_k (Eq. 10)")
    a.semilogx(f["v"], r.mu_hys, "C0--", label="μ_hys (Eq. 11)")
    a.semilogx(f["v"], r.mu_adh, "C1:", label="μ_adh (Eq. 16)")
    a.set_xlabel("sliding velocity v (m/s)")
    a.set_ylabel("friction coefficient")
    a.set_title(f"representative E-SBR on the track, {f['heat']}", fontsize=9)
    a.legend()
    for i, c in enumerate(f["curves"]):
        vx, curve, peak = c["vehicle_speed"], c["curve"], c["peak"]
        b.plot(f["slips"], curve.mu, f"C{i}-", label=f"μ = F_x/F_z, v_x = {vx:g} m/s")
        b.plot(f["slips"], curve.adhesion_ratio, f"C{i}:", lw=0.8)
        b.plot([peak.slip], [peak.mu], f"C{i}o")
    b.set_xlabel("slip S")
    b.set_ylabel("μ (solid), stick share α_a (dotted)")
    b.set_title("brush tire (Sect. 4) with μ_k(p, v_s)")
    b.legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


def _psd_cross_check(z: Any, dx: float, nperseg: int, max_gap: int) -> tuple[Any, Any, str | None]:
    """Welch PSD and its Eq. 9 fit, or what prevented them (the C_z results stand without).

    Returns (psd or None, fit or None, reason or None). Only a data problem
    (:class:`rubbertrac_rs.InsufficientDataError`: no clean segment, too many bridged samples,
    no plateau or power law in the spectrum) is turned into a reason; bad options still raise.
    """
    try:
        psd = rt.power_spectrum(z, dx, method="welch", nperseg=nperseg, max_gap=max_gap)
    except rt.InsufficientDataError as e:
        return None, None, str(e)
    try:
        return psd, rt.fit_self_affine_psd(psd), None
    except rt.InsufficientDataError as e:
        return psd, None, str(e)


def _plot(hdc: Any, fit: Any, fit9: Any, psd: Any, fit_psd: Any, png: Path, *, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    ok = hdc.count > 0
    a.loglog(hdc.lag[ok] * 1e3, hdc.cz[ok] * 1e6, ".", ms=4, label="measured $C_z$ (Eq. 7)")
    lam = np.geomspace(hdc.lag[ok][0], hdc.lag[ok][-1], 300)
    a.loglog(
        lam * 1e3,
        fit.hdc(lam) * 1e6,
        "-",
        label=(
            f"Eq. 8: D = {fit.D:.3f}, ξ⊥ = {fit.xi_perp * 1e3:.2f} mm, "
            f"ξ∥ = {fit.xi_par * 1e3:.2f} mm"
        ),
    )
    a.loglog(
        lam * 1e3,
        fit9.hdc(lam) * 1e6,
        "--",
        label=(
            f"Eq. 9 C_z: D = {fit9.D:.3f}, ξ⊥ = {fit9.xi_perp * 1e3:.2f} mm, "
            f"ξ∥ = {fit9.xi_par * 1e3:.2f} mm (friction)"
        ),
    )
    a.axvspan(
        fit.lag_range[0] * 1e3, fit.lag_range[1] * 1e3, color="0.9", zorder=0, label="fitted range"
    )
    a.set_xlabel("lag λ (mm)")
    a.set_ylabel("$C_z$ (mm²)")
    a.legend(fontsize=8)
    a.set_title(f"{title}: height-difference correlation")
    if psd is not None:
        f = psd.f[1:]
        b.loglog(f, psd.psd[1:], "-", lw=0.8, label=f"Welch PSD ({psd.n_segments} segments)")
        if fit_psd is not None:
            b.loglog(f, fit_psd.psd(f), "-", label=f"Eq. 9 fit of the PSD: D = {fit_psd.D:.3f}")
        b.loglog(f, fit9.psd(f), "--", label="Eq. 9 with the friction descriptors")
        b.loglog(f, fit.psd(f), ":", label="Eq. 9 with the Eq. 8 descriptors")
    b.set_xlabel("f (1/m)")
    b.set_ylabel("S(f) (m³)")
    b.legend(fontsize=8)
    b.set_title("power spectral density")
    fig.savefig(png, dpi=120)
    plt.close(fig)


def _speeds(text: str) -> list[float]:
    try:
        values = [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a list of speeds: {text!r}") from None
    if not values or not all(np.isfinite(x) and x > 0 for x in values):
        raise argparse.ArgumentTypeError(f"speeds must be finite and > 0 (m/s), got {text!r}")
    return values


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="rubbertrac", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = ap.add_subparsers(dest="command", required=True)
    an = sub.add_parser("analyse", help="surface statistics and descriptors of a scan")
    an.add_argument(
        "scan",
        nargs="?",
        help="scan file (.dat/.txt/.csv, .npy/.npz, .x3p); default: the bundled CAPTIF profile",
    )
    an.add_argument("--dx", type=float, help="spacing in metres, for files that do not carry it")
    an.add_argument(
        "--detrend",
        default="linear",
        choices=["mean", "linear"],
        help="trend removed per profile (default: linear)",
    )
    an.add_argument(
        "--nperseg",
        type=int,
        default=16384,
        help="Welch segment length in samples, clipped to the profile length "
        "(default: 16384, 0.6 m at CAPTIF's 0.0375 mm: the PSD of a road bends into "
        "its plateau near 1/(5.5 ξ∥), ~30 mm there, and the Eq. 9 fit needs several "
        "frequency bins below that)",
    )
    an.add_argument(
        "--max-gap",
        type=int,
        default=200,
        help="longest dropout gap (samples) bridged for the PSD; Welch skips segments "
        "with a longer one (default: 200, 7.5 mm at CAPTIF, whose profiles have a gap "
        "longer than 8 samples every ~450 samples, so that the library default leaves "
        "no clean segment of useful length)",
    )
    an.add_argument(
        "--temperature", type=float, default=20.0, help="friction: temperature, °C (default 20)"
    )
    an.add_argument(
        "--pressure",
        type=float,
        default=3e5,
        help="friction: nominal pressure, Pa (default 0.3 MPa)",
    )
    an.add_argument(
        "--tau-s", type=float, default=1e6, help="friction: interfacial shear strength τ_s, Pa"
    )
    an.add_argument(
        "--vehicle-speed",
        type=_speeds,
        default=[10.0, 20.0, 30.0],
        help="tire: vehicle speeds v_x, m/s, comma-separated (default: 10,20,30)",
    )
    an.add_argument(
        "--isothermal",
        action="store_true",
        help="friction without frictional heating (the paper's equations as printed); "
        "default: μ_k at the flash temperature of rt.FlashTemperature()",
    )
    an.add_argument(
        "--no-friction", action="store_true", help="surface statistics only (no friction, tire)"
    )
    an.add_argument("--out", default="out", help="folder for the plot (default: out/)")
    an.add_argument("--no-plot", action="store_true", help="do not write the plot")
    an.add_argument("--json", action="store_true", help="also print the results as JSON")
    args = ap.parse_args(argv)
    try:
        result = _analyse(args)
    except (rt.RubbertracError, OSError) as e:  # bad data or options; missing/unreadable file
        print(f"error: {e}", file=sys.stderr)
        return 2
    except ImportError as e:  # the plot needs matplotlib (pip install rubbertrac_rs[plot])
        print(f"error: {e}; install matplotlib or pass --no-plot", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
