"""Surface kernels timed beside NumPy (and SurfaceTopography, when installed) in one run.

    python benches/bench_surface.py            # full sizes: 10⁷-point profile, 2048 × 2048 scan
    python benches/bench_surface.py --quick    # small sizes, a smoke run for CI

Prints, per case, the best of ``--repeat`` wall-clock times, the ratio reference/ours, the
largest relative difference between the results, and (full run) the peak extra memory of our
call measured in a fresh subprocess as a multiple of the input size. The NumPy references are
those of ``tests/reference.py``; the inputs carry 5 % NaN dropouts at random positions.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

import rubbertrac_rs as rt  # noqa: E402
from _timing import best  # noqa: E402
from reference import cz_numpy_fft, periodogram_numpy  # noqa: E402

DX = 2.0e-5


def profile(shape: tuple[int, ...], dropouts: float, seed: int = 0) -> np.ndarray:
    """A Brownian-like profile (or scan) in metres with a fraction of NaN dropouts."""
    rng = np.random.default_rng(seed)
    z = np.cumsum(rng.normal(size=shape), axis=-1) * 1e-6
    if dropouts:
        z[rng.random(shape) < dropouts] = np.nan
        z[..., 0] = z[..., -1] = 0.0  # a periodogram cannot bridge a gap at either end
    return z


def rel_diff(a: np.ndarray, b: np.ndarray) -> float:
    """max |a − b| / max |b| over the entries finite in both."""
    ok = np.isfinite(a) & np.isfinite(b)
    if not ok.any():
        return float("nan")
    return float(np.max(np.abs(a[ok] - b[ok])) / max(np.max(np.abs(b[ok])), 1e-300))


def np_periodogram_bridged(z: np.ndarray) -> np.ndarray:
    """NumPy periodogram of rows whose NaN samples are bridged linearly (as ours does)."""
    rows = []
    for row in np.atleast_2d(z):
        ok = np.isfinite(row)
        x = np.arange(row.size)
        rows.append(np.interp(x, x[ok], row[ok]))
    return periodogram_numpy(np.array(rows), DX)[1]


def peak_memory_ratio(case: str, shape: tuple[int, ...]) -> float:
    """Peak RSS growth of one call of ours, in a fresh interpreter, ÷ the input's bytes.

    The kernel's peak is read from VmHWM after resetting it (``/proc/self/clear_refs``), so the
    temporaries that built the input do not hide it; the baseline is VmRSS just before the call.
    """
    code = f"""
import numpy as np, rubbertrac_rs as rt, sys
sys.path.insert(0, {str(ROOT / "benches")!r})
from bench_surface import profile, DX
def status(key):
    for line in open("/proc/self/status"):
        if line.startswith(key):
            return int(line.split()[1]) * 1024
z = profile({shape!r}, 0.05)
open("/proc/self/clear_refs", "w").write("5")
base = status("VmRSS")
out = {case}
print((status("VmHWM") - base) / z.nbytes)
"""
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return float(res.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="small sizes (CI smoke run)")
    ap.add_argument("--repeat", type=int, default=None, help="repetitions, best is kept")
    ap.add_argument("--json", type=Path, help="also write the results as JSON here")
    args = ap.parse_args()
    repeat = args.repeat or (1 if args.quick else 3)
    n1 = 200_000 if args.quick else 10_000_000
    side = 256 if args.quick else 2048

    try:
        import SurfaceTopography as st  # type: ignore[import-untyped]
    except ImportError:
        st = None

    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} logical CPUs, "
        f"{rt.get_num_threads()} rubbertrac threads; numpy {np.__version__}; python "
        f"{platform.python_version()}"
    )
    print(f"command: python benches/bench_surface.py{' --quick' if args.quick else ''}\n")
    rows: list[dict[str, Any]] = []

    def report(case: str, ours: float, ref_name: str, ref: float, diff: float) -> None:
        rows.append(
            {
                "case": case,
                "ours_s": ours,
                "reference": ref_name,
                "reference_s": ref,
                "ratio": ref / ours,
                "max_rel_diff": diff,
            }
        )
        print(
            f"{case:<44} ours {ours:8.3f} s   {ref_name:<26} {ref:8.3f} s   "
            f"ratio {ref / ours:6.1f}x   max rel diff {diff:.1e}"
        )

    # C_z, all lags, with dropouts
    for label, shape in (("profile", (n1,)), ("scan", (side, side))):
        z = profile(shape, 0.05)
        t_ours, h = best(lambda z=z: rt.height_difference_correlation(z, DX), repeat)
        # the 10⁷-point NumPy reference takes seconds: one run; the scan gets the same repeats
        ref_repeat = 1 if (z.ndim == 1 and not args.quick) else repeat
        t_ref, (cz, _) = best(lambda z=z: cz_numpy_fft(z), ref_repeat)
        report(
            f"C_z all lags, {label} {'x'.join(map(str, shape))}, 5% NaN",
            t_ours,
            "NumPy FFT reference",
            t_ref,
            rel_diff(h.cz[:1000], cz[:1000]),
        )
        if st is not None:
            topo = (
                st.UniformLineScan(np.ma.masked_invalid(z), z.size * DX, periodic=False)
                if z.ndim == 1
                else st.Topography(
                    np.ma.masked_invalid(z.T), (z.shape[1] * DX, z.shape[0] * DX), periodic=False
                )
            )
            t_st, (_, acf) = best(
                lambda topo=topo: topo.autocorrelation_from_profile(
                    reliable=False, resampling_method=None
                ),
                1,
            )
            report(
                f"C_z all lags, {label}, 5% NaN",
                t_ours,
                "SurfaceTopography ACF",
                t_st,
                rel_diff(h.cz[:1000], 2 * np.ma.filled(acf, np.nan)[1:1001]),
            )

    # PSD: periodogram with bridged single-sample dropouts, and without dropouts
    for label, shape in (("profile", (n1,)), ("scan", (side, side))):
        z = profile(shape, 0.05)
        t_ours, s = best(lambda z=z: rt.power_spectrum(z, DX), repeat)
        t_ref, p = best(lambda z=z: np_periodogram_bridged(z), repeat)
        report(
            f"PSD periodogram, {label}, 5% NaN bridged",
            t_ours,
            "NumPy interp + rfft",
            t_ref,
            rel_diff(s.psd[1:], p[1:]),
        )
        z = profile(shape, 0.0)
        t_ours, s = best(lambda z=z: rt.power_spectrum(z, DX), repeat)
        t_ref, p = best(lambda z=z: periodogram_numpy(z, DX)[1], repeat)
        report(
            f"PSD periodogram, {label}, no dropouts",
            t_ours,
            "numpy.fft.rfft periodogram",
            t_ref,
            rel_diff(s.psd[1:], p[1:]),
        )
        if st is not None:
            topo = (
                st.UniformLineScan(z, z.size * DX, periodic=False)
                if z.ndim == 1
                else st.Topography(z.T, (z.shape[1] * DX, z.shape[0] * DX), periodic=False)
            )
            t_st, (_, c1d) = best(
                lambda topo=topo: topo.power_spectrum_from_profile(
                    window="None", reliable=False, resampling_method=None
                ),
                1,
            )
            report(
                f"PSD periodogram, {label}, no dropouts",
                t_ours,
                "SurfaceTopography PSD",
                t_st,
                rel_diff(s.psd[1 : c1d.size], 2 * np.asarray(c1d)[1:]),
            )

    if not args.quick:
        print()
        for label, shape in (("profile", (n1,)), ("scan", (side, side))):
            for name, call in (
                ("C_z all lags", "rt.height_difference_correlation(z, DX)"),
                ("PSD periodogram", "rt.power_spectrum(z, DX)"),
            ):
                ratio = peak_memory_ratio(call, shape)
                rows.append({"case": f"memory {name} {label}", "peak_extra_over_input": ratio})
                print(f"peak extra memory, {name}, {label}: {ratio:.1f}x the input")
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
