"""Friction maps and empirical GW functions timed beside the SciPy reference (issue 5).

    python benches/bench_friction.py           # 10⁶-point map; F_3/2 of 10⁷ samples at 10³ gaps
    python benches/bench_friction.py --quick   # 10⁴-point map, 10⁵ samples (CI smoke run)

1. ``FrictionModel.evaluate`` on a broadcast map of pressure × velocity × temperature (100 each:
   σ0 log-uniform 10⁴…5·10⁶ Pa, v log-uniform 10⁻³…10 m/s, T 0…60 °C) on the paper's blunt
   asphalt descriptors (D = 2.35, ξ⊥ = 1.18 mm, ξ∥ = 4.2 mm, s = 0.85, z_0 = 0.35 mm; Gaussian
   φ) with a 17-term Prony SBR and WLF shift; beside it the SciPy reference chain of
   tests/friction_reference.py (brentq, quad, per point) on random points of the same map, and
   the ratio of the times per point. The largest relative difference on those points is printed.
   Beside it the same map with frictional heating (``thermal=rt.FlashTemperature()``,
   docs/model.md §8: every point its own contact temperature, solved per point), with the
   largest residual |T_c − T_bulk − ΔT(μ_k(T_c))| on random points of the map, μ_k
   recomputed by the isothermal model at T_c.
2. F_{3/2} of an empirical distribution (skewed samples): construction (sort, suffix sums,
   tree) and evaluation at 10³ gaps, beside the NumPy brute-force sum at a few of the gaps.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import rubbertrac_rs as rt
from _timing import best

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from friction_reference import Compound, TrackRef, reference_point  # noqa: E402

TAU = np.logspace(-9, -1, 17)
G_I = 2e6 * TAU**-0.22 / np.sum(TAU**-0.22) * 17
SBR = rt.MasterCurve.from_prony(1.2e6, G_I, TAU, t_ref=20.0, shift=rt.WLF(8.86, 101.6, 20.0))
COMPOUND = Compound(1.2e6, G_I, TAU, 8.86, 101.6, 20.0)
# the timing inputs of issue 5 (Eq. 8 descriptors), kept so that times compare over issues
warnings.simplefilter("ignore", rt.DescriptorWarning)


def bench_map(m: int, n_ref: int, repeat: int) -> None:
    track = rt.Track(2.35, 1.18e-3, 4.2e-3, summit_scale=0.85, summit_shift=0.35e-3)
    model = rt.FrictionModel(track, SBR, tau_s=1e6)
    p = np.logspace(4, math.log10(5e6), m)[:, None, None]
    v = np.logspace(-3, 1, m)[None, :, None]
    T = np.linspace(0, 60, m)[None, None, :]
    n = m**3
    t_ours, r = best(lambda: model.evaluate(p, v, T), repeat)
    rng = np.random.default_rng(0)
    idx = [tuple(int(rng.integers(m)) for _ in range(3)) for _ in range(n_ref)]
    ref_track = TrackRef(2.35, 1.18e-3, 4.2e-3, track.sigma, 0.85, 0.35e-3)
    t0 = time.perf_counter()
    refs = [
        reference_point(
            ref_track, COMPOUND, float(p[i, 0, 0]), float(v[0, j, 0]), float(T[0, 0, k]), tau_s=1e6
        )
        for i, j, k in idx
    ]
    t_ref = (time.perf_counter() - t0) / n_ref
    diff = max(abs(float(r.mu[ijk]) / float(w["mu"]) - 1) for ijk, w in zip(idx, refs, strict=True))
    print(
        f"friction map {m}x{m}x{m} = {n} points: ours {t_ours:.3f} s "
        f"({t_ours / n * 1e6:.2f} us/point); "
        f"SciPy reference {t_ref * 1e3:.1f} ms/point on {n_ref} points; "
        f"per-point ratio {t_ref / (t_ours / n):.0f}x; max rel diff of mu {diff:.1e}; "
        f"confined {int(np.sum(r.confined))}, unsolved {int(np.sum(~r.solved))}"
    )
    th = rt.FlashTemperature()
    hot = rt.FrictionModel(track, SBR, tau_s=1e6, thermal=th)
    t_hot, h = best(lambda: hot.evaluate(p, v, T), repeat)
    res = 0.0
    for i, j, k in idx:
        pp, vv, tb = float(p[i, 0, 0]), float(v[0, j, 0]), float(T[0, 0, k])
        tc = float(h.contact_temperature[i, j, k])
        mu = float(model.evaluate(pp, vv, tc).mu)
        res = max(res, abs(tc - tb - float(th.temperature_rise(mu * pp * vv, vv, track.xi_par))))
    print(
        f"thermal friction map {m}x{m}x{m} = {n} points: {t_hot:.3f} s "
        f"({t_hot / n * 1e6:.2f} us/point, {t_hot / t_ours:.1f}x the isothermal map); "
        f"max temperature rise {float(np.nanmax(h.temperature_rise)):.1f} K; "
        f"max fixed-point residual {res:.1e} K on {n_ref} points"
    )


def bench_gw(n_samples: int, n_gaps: int, repeat: int) -> None:
    rng = np.random.default_rng(1)
    z = -rng.gamma(2.0, size=n_samples)
    t_build, d = best(lambda: rt.HeightDistribution.empirical(z), repeat)
    zn = (z - z.mean()) / z.std()
    gaps = np.linspace(-3.0, 4.0, n_gaps)
    t_eval, f = best(lambda: rt.gw(1.5, gaps, d), repeat)
    few = gaps[:: max(1, n_gaps // 5)]

    def brute() -> list[float]:
        out = []
        for t in few:
            x = zn[zn > t] - t
            out.append(float(np.sum(x * np.sqrt(x)) / zn.size))
        return out

    t_np, want = best(brute, 1)
    got = rt.gw(1.5, few, d)
    w = np.array(want)
    diff = float(np.max(np.abs(got[w > 0] / w[w > 0] - 1)))
    per_np = t_np / few.size
    print(
        f"empirical F_3/2, {n_samples} samples: build (sort, sums, tree) {t_build:.3f} s; "
        f"{n_gaps} gaps {t_eval * 1e3:.2f} ms ({t_eval / n_gaps * 1e6:.2f} us/gap); "
        f"build + gaps {t_build + t_eval:.3f} s; NumPy brute force {per_np * 1e3:.1f} ms/gap "
        f"(ratio {per_np / (t_eval / n_gaps):.0f}x per gap); max rel diff {diff:.1e}"
    )
    assert np.all(np.diff(f) <= 0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="small sizes (CI smoke run)")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    print(
        f"machine: {platform.machine()}, {os.cpu_count()} logical CPUs, "
        f"{rt.get_num_threads()} rubbertrac threads, load average {os.getloadavg()[0]:.2f}; "
        f"numpy {np.__version__}"
    )
    print(f"command: python benches/bench_friction.py{' --quick' if args.quick else ''}")
    if args.quick:
        bench_map(22, 3, 1)
        bench_gw(100_000, 1000, 1)
    else:
        bench_map(100, 20, args.repeat)
        bench_gw(10_000_000, 1000, args.repeat)


if __name__ == "__main__":
    main()
