"""Plain-NumPy reference implementations, written for clarity, not speed.

Used by the tests (and timed beside the Rust kernels by the benchmarks in ``benches/``).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray


def cz_bruteforce(z: NDArray[np.float64], k: int) -> tuple[float, int]:
    """Pooled Σ (z_{i+k} − z_i)² over finite pairs and their count, by direct summation."""
    z2 = np.atleast_2d(z)
    d = z2[:, k:] - z2[:, :-k]
    ok = np.isfinite(d)
    return float(np.sum(d[ok] ** 2)), int(ok.sum())


def cz_numpy_fft(z: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """All-lag C_z (lags 1 … n−1) of a profile or scan with NaN dropouts, by NumPy FFTs.

    The expansion of Eq. 7: with mask m, z⁰ = m (z − mean) and q = (z⁰)², the pair sum is
    corr(m, q) + corr(q, m) − 2 corr(z⁰, z⁰) and the count corr(m, m). As in the Rust kernel the
    two mask terms are summed in the spectrum (2 Re(M̄ Q)), so three forward and two inverse
    FFTs of length 2n do the work: a fair, lean NumPy implementation of the same algorithm.
    Returns (cz, count).
    """
    z2 = np.atleast_2d(z)
    n = z2.shape[1]
    m = np.isfinite(z2).astype(float)
    mean = np.nanmean(z2, axis=1, keepdims=True)
    z0 = np.where(m > 0, z2 - mean, 0.0)
    L = 2 * n
    fm = np.fft.rfft(m, L, axis=1)
    fz = np.fft.rfft(z0, L, axis=1)
    fq = np.fft.rfft(z0**2, L, axis=1)
    sums = np.fft.irfft(2 * (np.conj(fm) * fq).real - 2 * np.abs(fz) ** 2, L, axis=1)
    count = np.rint(np.fft.irfft(np.abs(fm) ** 2, L, axis=1)[:, 1:n]).sum(axis=0)
    sums = sums[:, 1:n].sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(count > 0, np.maximum(sums, 0) / count, np.nan), count


def window(name: str, n: int) -> NDArray[np.float64]:
    """SciPy's periodic windows, written out."""
    t = 2 * np.pi * np.arange(n) / n
    if name == "boxcar":
        return np.ones(n)
    if name == "hann":
        return 0.5 - 0.5 * np.cos(t)
    if name == "hamming":
        return 0.54 - 0.46 * np.cos(t)
    if name == "blackman":
        return 0.42 - 0.5 * np.cos(t) + 0.08 * np.cos(2 * t)
    raise ValueError(name)


def periodogram_numpy(
    z: NDArray[np.float64], dx: float, win: str = "boxcar", detrend: str = "mean"
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """One-sided, Parseval-normalised periodogram averaged over rows (no dropouts)."""
    z2 = np.atleast_2d(np.asarray(z, dtype=float))
    n = z2.shape[1]
    x = np.arange(n)
    rows = []
    for row in z2:
        if detrend == "mean":
            row = row - row.mean()
        elif detrend == "linear":
            row = row - np.polyval(np.polyfit(x, row, 1), x)
        w = window(win, n)
        spec = np.abs(np.fft.rfft(w * row)) ** 2 * dx / np.sum(w**2)
        spec[1:] *= 2
        if n % 2 == 0:
            spec[-1] /= 2
        rows.append(spec)
    return np.fft.rfftfreq(n, dx), np.mean(rows, axis=0)
