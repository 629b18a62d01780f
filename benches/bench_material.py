"""Master-curve evaluation timed beside NumPy in one run (issue 3's benchmark).

    python benches/bench_material.py           # 10⁷ (ω, T) points
    python benches/bench_material.py --quick   # 10⁵ points, a smoke run for CI

A generalised-Maxwell (Prony) curve of 20 terms (two per decade, g_i ~ 1/τ_i^0.3, G∞ = 1 MPa)
with a WLF shift (C1 = 8.86, C2 = 101.6 K, T_ref = 20 °C) is evaluated at random points
(ω log-uniform in 1e-2…1e8 rad/s, T uniform in −20…80 °C): |G*| and G″ by
``MasterCurve.evaluate(..., quantities=("modulus", "loss"))`` (one pass) and by a plain
NumPy implementation of the same formulas (loop over terms, vectorised over points). Prints
the best of ``--repeat`` times and the ratio.
"""

from __future__ import annotations

import argparse
import os
import platform

import numpy as np
import rubbertrac_rs as rt
from _timing import best

C1, C2, T_REF = 8.86, 101.6, 20.0
TAU = np.logspace(-10, -0.5, 20)
G_I = 1e6 * TAU**-0.3 / np.sum(TAU**-0.3) * 300.0
G_INF = 1e6


def numpy_modulus_and_loss(omega: np.ndarray, T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """|G*| and G″ of the Prony series at ω·a_T(T) (WLF), term by term."""
    w = omega * 10.0 ** (-C1 * (T - T_REF) / (C2 + T - T_REF))
    g1 = np.full_like(w, G_INF)
    g2 = np.zeros_like(w)
    for g, tau in zip(G_I, TAU, strict=True):
        x = w * tau
        d = 1.0 + x * x
        g1 += g * x * x / d
        g2 += g * x / d
    return np.hypot(g1, g2), g2


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="10⁵ points (CI smoke run)")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    n = 100_000 if args.quick else 10_000_000
    rng = np.random.default_rng(0)
    omega = 10.0 ** rng.uniform(-2, 8, n)
    T = rng.uniform(-20.0, 80.0, n)
    curve = rt.MasterCurve.from_prony(G_INF, G_I, TAU, t_ref=T_REF, shift=rt.WLF(C1, C2, T_REF))
    print(
        f"machine: {platform.machine()}, {os.cpu_count()} logical CPUs, "
        f"{rt.get_num_threads()} rubbertrac threads; numpy {np.__version__}"
    )
    print(f"command: python benches/bench_material.py{' --quick' if args.quick else ''}")
    # one pass for both quantities: the Prony sum once per point, two outputs written
    t_ours, v = best(lambda: curve.evaluate(omega, T, quantities=("modulus", "loss")), args.repeat)
    mod, loss = v.modulus, v.loss
    assert mod is not None and loss is not None
    t_all, _ = best(lambda: curve.evaluate(omega, T), args.repeat)
    t_ref, (mod_ref, loss_ref) = best(lambda: numpy_modulus_and_loss(omega, T), args.repeat)
    diff = max(float(np.max(np.abs(mod / mod_ref - 1))), float(np.max(np.abs(loss / loss_ref - 1))))
    print(
        f"|G*| and G'' at {n} (omega, T) points: ours {t_ours:.3f} s, NumPy {t_ref:.3f} s, "
        f"ratio {t_ref / t_ours:.1f}x, max rel diff {diff:.1e}"
    )
    print(f"all five quantities (evaluate without quantities=): {t_all:.3f} s")


if __name__ == "__main__":
    main()
