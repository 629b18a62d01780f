"""Brush-tire μ–slip curve timed beside a vectorised NumPy/SciPy reference (issue 4).

    python benches/bench_tire.py           # 10⁷ slip points, n = 0.2
    python benches/bench_tire.py --quick   # 10⁵ points, a smoke run for CI

A tire of F_z = 4 kN, l = 15 cm, w = 20 cm, k_x = 3e7 N/m³, μ_0 = 1, μ_s = 1.2, n = 0.2 at
slips uniform in [0, 1]: ``BrushTire.curve`` (μ, F_x, α_a, α_s, S_a in one parallel pass)
against ``brush_curve_numpy`` of ``tests/reference.py`` (Newton's method on all points at
once in the log of the smaller share, then ``scipy.special.betainc``), which computes μ and
α_a only. Prints the best of ``--repeat`` times, the ratio and the largest relative
difference, with the machine's load average (other work on the machine slows both sides).
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
from pathlib import Path

import numpy as np
import rubbertrac_rs as rt
from _timing import best

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from reference import brush_curve_numpy  # noqa: E402

GEOM = (4000.0, 0.15, 0.2, 3e7)
MU0, MU_S, N = 1.0, 1.2, 0.2


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="10⁵ points (CI smoke run)")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    size = 100_000 if args.quick else 10_000_000
    slip = np.random.default_rng(0).uniform(0.0, 1.0, size)
    tire = rt.BrushTire(*GEOM, mu0=MU0, mu_s=MU_S, n=N)
    print(
        f"machine: {platform.machine()}, {os.cpu_count()} logical CPUs, "
        f"{rt.get_num_threads()} rubbertrac threads; numpy {np.__version__}; "
        f"load average before: {os.getloadavg()[0]:.2f}"
    )
    print(f"command: python benches/bench_tire.py{' --quick' if args.quick else ''}")
    t_ours, c = best(lambda: tire.curve(slip), args.repeat)
    sac = tire.critical_adhesional_slip
    t_ref, (mu_ref, aa_ref) = best(
        lambda: brush_curve_numpy(slip, sac, N, MU_S / MU0, MU0), args.repeat
    )
    diff = float(np.max(np.abs(c.mu / mu_ref - 1)))
    print(
        f"brush mu-slip curve, n = {N}, {size} slips: ours {t_ours:.3f} s, "
        f"NumPy/SciPy {t_ref:.3f} s, ratio {t_ref / t_ours:.1f}x, max rel diff {diff:.1e}; "
        f"load average after: {os.getloadavg()[0]:.2f}"
    )


if __name__ == "__main__":
    main()
