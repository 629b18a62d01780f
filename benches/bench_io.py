"""Scan loading timed beside NumPy (and Pillow) in the same run (issue 10).

    python benches/bench_io.py           # 10⁶-line profile, 1024 × 1024 mask
    python benches/bench_io.py --quick   # 10⁴ lines, 128 × 128: a smoke run for CI

* ``rt.load_scan`` of a two-column CSV (``Distance (mm),Depth (mm)``, 0.1 % of the depths
  ``NaN``; unit, x grid and dropouts found by reading the file) beside ``numpy.loadtxt`` of the
  same file (which only parses the numbers: no header detection, no uniformity check);
* the x3p mask path's PNG decoder (the core's ``png`` crate; a Python decoder before issue 10,
  so the script also runs in that build) on a Paeth-filtered RGB image beside Pillow's, when
  Pillow is installed.

Prints the best of ``--repeat`` times and the ratios, with the machine's load average.
"""

from __future__ import annotations

import argparse
import io
import os
import platform
import tempfile
import zlib
from pathlib import Path

import numpy as np
import rubbertrac_rs as rt
from _timing import best
from rubbertrac_rs.io import _decode_png  # the x3p mask path (before issue 10: Python)


def _csv(path: Path, n: int) -> None:
    rng = np.random.default_rng(0)
    x = np.arange(n) * 0.25
    z = np.cumsum(rng.normal(0.0, 0.01, n))
    lines = [f"{a:.3f},{b:.4f}" for a, b in zip(x, z, strict=True)]
    for i in rng.choice(n, n // 1000, replace=False):
        lines[i] = f"{x[i]:.3f},NaN"
    path.write_text("Distance (mm),Depth (mm)\n" + "\n".join(lines) + "\n")


def _png(side: int) -> bytes:
    """An RGB PNG whose every row uses the Paeth filter (type 4), as image tools write masks."""
    rng = np.random.default_rng(1)
    img = (rng.integers(0, 4, (side, side, 1)) * 60 * np.ones(3, int)).astype(np.uint8)
    raw = b"".join(b"\x04" + _paeth(img, r) for r in range(side))

    def chunk(kind: bytes, data: bytes) -> bytes:
        body = kind + data
        return len(data).to_bytes(4, "big") + body + zlib.crc32(body).to_bytes(4, "big")

    head = side.to_bytes(4, "big") * 2 + bytes([8, 2, 0, 0, 0])
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", head)
        + chunk(b"IDAT", zlib.compress(raw))
        + chunk(b"IEND", b"")
    )


def _paeth(img: np.ndarray, r: int) -> bytes:
    """Row r filtered by Paeth's predictor (PNG spec 9.4), vectorised over the row."""
    cur = img[r].reshape(-1).astype(np.int16)
    up = img[r - 1].reshape(-1).astype(np.int16) if r else np.zeros_like(cur)
    left = np.concatenate([np.zeros(3, np.int16), cur[:-3]])
    ul = np.concatenate([np.zeros(3, np.int16), up[:-3]])
    p = left + up - ul
    pa, pb, pc = np.abs(p - left), np.abs(p - up), np.abs(p - ul)
    pred = np.where((pa <= pb) & (pa <= pc), left, np.where(pb <= pc, up, ul))
    return ((cur - pred) % 256).astype(np.uint8).tobytes()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="small sizes (CI smoke run)")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    n, side = (10_000, 128) if args.quick else (1_000_000, 1024)
    print(
        f"machine: {platform.machine()}, {os.cpu_count()} logical CPUs, "
        f"{rt.get_num_threads()} rubbertrac threads; numpy {np.__version__}"
    )
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "profile.csv"
        _csv(path, n)
        t_ours, scan = best(lambda: rt.load_scan(path), args.repeat)
        t_np, ref = best(
            lambda: np.loadtxt(path, delimiter=",", skiprows=1, usecols=1), args.repeat
        )
        diff = float(np.nanmax(np.abs(scan.z - ref * 1e-3)))
        print(
            f"load_scan, {n}-line CSV (x, z in mm, 0.1 % NaN): ours {t_ours:.3f} s, "
            f"numpy.loadtxt {t_np:.3f} s, ratio {t_np / t_ours:.2f}x; max |dz| {diff:.1e} m"
        )
    data = _png(side)
    t_core, img = best(lambda: _decode_png(data), args.repeat)
    line = f"PNG mask {side}x{side} RGB, Paeth rows: ours {t_core * 1e3:.1f} ms"
    try:
        from PIL import Image
    except ImportError:
        print(line + " (Pillow not installed: no reference)")
    else:
        t_pil, ref_img = best(lambda: np.asarray(Image.open(io.BytesIO(data))), args.repeat)
        same = bool(np.array_equal(img, ref_img))
        print(
            line + f", Pillow {t_pil * 1e3:.1f} ms, ratio {t_pil / t_core:.2f}x; identical {same}"
        )
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
