"""The paper's Sect. 3 statements beside what the model computes (issue 5, "what must be shown").

    .venv/bin/python benches/friction_paper_checks.py            # print the checks
    .venv/bin/python benches/friction_paper_checks.py --check    # exit code 1 on FAIL

The track is the paper's blunt asphalt with its spectrum-consistent (Eq. 9) descriptors,
D = 2.22, ξ⊥ = 0.78 mm, ξ∥ = 14.3 mm (docs/model.md §1 [reading]; its Eq. 8 fit is the
paper's Fig. 3 set 2.35, 1.18 mm, 4.2 mm), σ = ξ⊥ √(3.5 − D), summits s = 0.85,
z_0 = 0.42 σ, τ_s = 1 MPa, with a symmetric ("sharp", Gaussian) and a skewed ("blunt",
steep on its top side) height distribution φ. At σ0 = 0.3 MPa and 20 °C it prints the
excitation windows [ω_min, ω_max] of the deformation (0.01 m/s) and sliding (1 m/s) regions
of the footprint, their ω_max, the ratio of μ_hys between them and μ_hys at 1 m/s, and
checks them against the paper (Sect. 3, Fig. 6):

* window ≥ 4.5 decades at 0.01 m/s (paper: about five) and ≥ 3.5 at 1 m/s (about four);
* ω_max of the deformation region 0.5–1.5 decades below the sliding region's (about one);
* μ_hys(1 m/s)/μ_hys(0.01 m/s) between 2 and 4 (about 3);
* μ_hys at 1 m/s between 0.3 and 2 (dry-road friction of tread compounds is of order 1).

Then, for each φ, how μ_hys, μ_adh and λ_min move with pressure and velocity, and the load
exponent n of μ_k = μ_0 (σ0/p_m)^(−n). The compound is ``rt.representative_compound()``
(representative, not the paper's E-SBR). Nothing here is tuned to the paper's numbers.
"""

from __future__ import annotations

import argparse
import math
import sys

import numpy as np
import rubbertrac_rs as rt

EQ9 = (2.22, 0.78e-3, 14.3e-3)
SIGMA = EQ9[1] * math.sqrt(3.5 - EQ9[0])
P0, T0, V_DEF, V_SLIDE = 3e5, 20.0, 0.01, 1.0

#: (label, test, text) of each criterion; the test takes the FootprintRegions.
CRITERIA = [
    ("window 0.01 m/s", lambda f: f.deformation_decades >= 4.5, ">= 4.5 decades (paper ~5)"),
    ("window 1 m/s", lambda f: f.sliding_decades >= 3.5, ">= 3.5 decades (paper ~4)"),
    ("omega_max gap", lambda f: 0.5 <= _wmax_gap(f) <= 1.5, "0.5-1.5 decades (paper ~1)"),
    ("mu_hys ratio", lambda f: 2.0 <= f.hysteresis_ratio <= 4.0, "2-4 (paper ~3)"),
    ("mu_hys at 1 m/s", lambda f: 0.3 <= float(f.sliding.mu_hys) <= 2.0, "0.3-2"),
]


def _wmax_gap(fr: rt.FootprintRegions) -> float:
    return math.log10(float(fr.sliding.omega_max) / float(fr.deformation.omega_max))


def tracks() -> dict[str, rt.Track]:
    z_blunt = -np.random.default_rng(1).gamma(2.0, size=200_000)  # skewness −1.41
    kw = {"model": "eq9", "summit_scale": 0.85, "summit_shift": 0.42 * SIGMA}
    return {
        "sharp (Gaussian phi)": rt.Track(*EQ9, **kw),
        "blunt (skewed phi)": rt.Track(*EQ9, heights=z_blunt, **kw),
    }


def regions(label: str, tr: rt.Track, mat: rt.MasterCurve) -> tuple[rt.FrictionModel, bool]:
    model = rt.FrictionModel(tr, mat, tau_s=1e6)
    fr = model.footprint_regions(
        T0, pressure=P0, deformation_velocity=V_DEF, sliding_velocity=V_SLIDE
    )
    d, s = fr.deformation, fr.sliding
    print(
        f"\n{label}: skewness {tr.skewness:+.2f}, sigma = {tr.sigma * 1e3:.3f} mm; 0.3 MPa, 20 °C"
    )
    print("  region        v (m/s)  omega_min   omega_max   decades  mu_hys  mu_adh  mu_k   t")
    for name, r, v in (("deformation", d, V_DEF), ("sliding", s, V_SLIDE)):
        print(
            f"  {name:<12}  {v:<7g}  {float(r.omega_min):9.3g}   {float(r.omega_max):9.3g}   "
            f"{float(r.excitation_decades):5.2f}    "
            f"{float(r.mu_hys):.3f}   {float(r.mu_adh):.3f}   "
            f"{float(r.mu):.3f}  {float(r.gap):+.2f}"
        )
    print(
        f"  omega_max(1 m/s)/omega_max(0.01 m/s): {_wmax_gap(fr):.2f} decades; "
        f"mu_hys(1 m/s)/mu_hys(0.01 m/s) = {fr.hysteresis_ratio:.2f}"
    )
    values = [
        fr.deformation_decades,
        fr.sliding_decades,
        _wmax_gap(fr),
        fr.hysteresis_ratio,
        float(s.mu_hys),
    ]
    ok_all = True
    for (name, test, text), value in zip(CRITERIA, values, strict=True):
        ok = bool(test(fr))
        ok_all &= ok
        print(f"    {'PASS' if ok else 'FAIL'}  {name:<16} {value:7.3f}   criterion {text}")
    return model, ok_all


def trends(model: rt.FrictionModel) -> None:
    p = np.array([0.03e6, 0.1e6, 0.3e6, 0.6e6])
    r = model.evaluate(p[:, None], np.array([V_DEF, V_SLIDE]), T0)
    print("  v (m/s)  p (MPa)  t       mu_hys  mu_adh  lambda_min (um)  A_c/A_0")
    for j, v in enumerate((V_DEF, V_SLIDE)):
        for i, pi in enumerate(p):
            print(
                f"  {v:<7g}  {pi / 1e6:5.2f}   {r.gap[i, j]:+6.3f}  {r.mu_hys[i, j]:.4f}  "
                f"{r.mu_adh[i, j]:.4f}  {r.lambda_min[i, j] * 1e6:11.3f} "
                f"     {r.contact_area[i, j]:.4f}"
            )
    for v in (V_DEF, V_SLIDE):
        le = model.load_exponent(np.geomspace(1e5, 6e5, 9), v, T0, reference_pressure=P0)
        print(
            f"  load exponent at {v:g} m/s over 0.1–0.6 MPa: mu_0 = {le.mu_0:.4f}, n = {le.n:.4f}"
        )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="The paper's Sect. 3 checks (windows, mu_hys ratio).")
    ap.add_argument("--check", action="store_true", help="exit with code 1 if a criterion fails")
    args = ap.parse_args(argv)
    mat = rt.representative_compound()
    print("compound: rubbertrac_rs.representative_compound()")
    print(
        f"track: blunt asphalt, Eq. 9 descriptors D = {EQ9[0]}, xi_perp = {EQ9[1] * 1e3} mm, "
        f"xi_par = {EQ9[2] * 1e3} mm; s = 0.85, z_0 = 0.42 sigma; tau_s = 1 MPa"
    )
    results = {}
    for label, tr in tracks().items():
        model, ok = regions(label, tr, mat)
        results[label] = ok
        trends(model)
    overall = all(results.values())
    print(
        "\n"
        + ("PASS" if overall else "FAIL")
        + ": "
        + "; ".join(f"{label} {'passes' if ok else 'fails'}" for label, ok in results.items())
    )
    return 1 if (args.check and not overall) else 0


if __name__ == "__main__":
    sys.exit(main())
