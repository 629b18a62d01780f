"""The paper's Sect. 3 statements beside what the model computes (issue 5, "what must be shown").

    python benches/friction_paper_checks.py

Prints, for the paper's blunt asphalt descriptors (D = 2.35, ξ⊥ = 1.18 mm, ξ∥ = 4.2 mm) at
σ0 = 0.3 MPa and 20 °C: the excitation window (decades of ω_max/ω_min) in the sliding
(1 m/s; paper: about four decades) and deformation region (0.01 m/s; paper: about five), the
ratio of μ_hys between them (paper: about 3), and how μ_hys, μ_adh and λ_min move with
pressure and velocity for a symmetric ("sharp", Gaussian φ) and a skewed ("blunt", steep on
its top side) height distribution. The compound is ``rubbertrac_rs.representative_compound()``
where this build has it, else the 17-term Prony SBR of the tests (stated in the output).
Nothing here is tuned to the paper's numbers.
"""

from __future__ import annotations

import numpy as np
import rubbertrac_rs as rt

TAU = np.logspace(-9, -1, 17)
G_I = 2e6 * TAU**-0.22 / np.sum(TAU**-0.22) * 17


def compound() -> tuple[rt.MasterCurve, str]:
    make = getattr(rt, "representative_compound", None)
    if make is not None:
        return make(), "rubbertrac_rs.representative_compound()"
    sbr = rt.MasterCurve.from_prony(1.2e6, G_I, TAU, t_ref=20.0, shift=rt.WLF(8.86, 101.6, 20.0))
    return sbr, "17-term Prony SBR of tests/test_friction.py (no built-in compound in this build)"


def main() -> None:
    mat, name = compound()
    print(f"compound: {name}")
    z_blunt = -np.random.default_rng(1).gamma(2.0, size=200_000)  # skewness −1.41
    tracks = {
        "sharp (Gaussian phi)": rt.Track(
            2.35, 1.18e-3, 4.2e-3, summit_scale=0.85, summit_shift=0.35e-3
        ),
        "blunt (skewed phi)": rt.Track(
            2.35, 1.18e-3, 4.2e-3, heights=z_blunt, summit_scale=0.85, summit_shift=0.35e-3
        ),
    }
    for label, tr in tracks.items():
        model = rt.FrictionModel(tr, mat, tau_s=1e6)
        fr = model.footprint_regions(20.0)
        print(
            f"\n{label}: skewness {tr.skewness:.2f}; at 0.3 MPa, 20 °C: window "
            f"{fr.sliding_decades:.2f} decades at 1 m/s (paper ~4), "
            f"{fr.deformation_decades:.2f} at 0.01 m/s (paper ~5); "
            f"mu_hys(1 m/s)/mu_hys(0.01 m/s) = {fr.hysteresis_ratio:.2f} (paper ~3)"
        )
        p = np.array([0.03e6, 0.1e6, 0.3e6, 0.6e6])
        r = model.evaluate(p[:, None], np.array([0.01, 1.0]), 20.0)
        for j, v in enumerate((0.01, 1.0)):
            print(f"  v = {v} m/s:  p (MPa)  t      mu_hys  mu_adh  lambda_min (um)  A_c/A_0")
            for i, pi in enumerate(p):
                print(
                    f"               {pi / 1e6:5.2f}  {r.gap[i, j]:6.3f}  {r.mu_hys[i, j]:.4f}  "
                    f"{r.mu_adh[i, j]:.4f}  {r.lambda_min[i, j] * 1e6:9.3f}        "
                    f"{r.contact_area[i, j]:.4f}"
                )
        le = model.load_exponent(np.logspace(5, np.log10(6e5), 9), 1.0, 20.0)
        print(f"  load exponent at 1 m/s over 0.1–0.6 MPa: mu_0 = {le.mu_0:.4f}, n = {le.n:.4f}")


if __name__ == "__main__":
    main()
