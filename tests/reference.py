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


# ------------------------------------------------------------------------------------------
# Brush tire model (docs/model.md §6): references written for clarity
# ------------------------------------------------------------------------------------------


def brush_breakaway_brentq(n: float, ln_ra: float) -> tuple[float, float]:
    """(α_a, α_s) of the breakaway condition r_a (4α_a)^n = (1 − α_a)^(1−n) by brentq.

    Solved in t = ln(α_a/α_s) (α_a = expit(t), α_s = expit(−t)) so that both shares keep
    their relative accuracy at either end; g(t) = ln r_a + n ln(4α_a) − (1 − n) ln α_s rises
    from −∞ to +∞. n = 0: α_s = min(r_a, 1) (Eq. 30).
    """
    from scipy.optimize import brentq
    from scipy.special import expit

    if ln_ra == -np.inf:
        return 1.0, 0.0
    if ln_ra == np.inf:
        return 0.0, 1.0
    if n == 0.0:
        s = min(float(np.exp(ln_ra)), 1.0)
        return 1.0 - s, s

    def g(t: float) -> float:
        ln_a = -np.logaddexp(0.0, -t)
        ln_s = -np.logaddexp(0.0, t)
        return float(ln_ra + n * (np.log(4.0) + ln_a) - (1.0 - n) * ln_s)

    # |t| ≤ (|ln r_a| + 50)/min(n, 1 − n) brackets the root (n → 0: ln α_a ≈ −ln r_a/n)
    span = min((abs(ln_ra) + 50.0) / min(n, 1.0 - n), 1.7e308)
    t = brentq(g, -span, span, xtol=1e-14, rtol=4 * np.finfo(float).eps, maxiter=5000)
    return float(expit(t)), float(expit(-t))


def brush_mu_ratio(n: float, gamma: float, ra: float, alpha_a: float, alpha_s: float) -> float:
    """μ/μ_0 = 3γ r_a α_a² + (3/2) 4^(1−n) B(2 − n, 2 − n) I_{α_s}(2 − n, 2 − n) (Eq. 27)."""
    from scipy.special import beta, betainc

    a = 2.0 - n
    stick = 0.0 if not np.isfinite(ra) else 3.0 * gamma * ra * alpha_a**2
    return float(stick + 1.5 * 4.0 ** (1.0 - n) * beta(a, a) * betainc(a, a, alpha_s))


def brush_curve_numpy(
    slip: NDArray[np.float64], sac: float, n: float, gamma: float, mu0: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Vectorised (μ, α_a) of the brush model for 0 < n < 1: the benchmark reference.

    Newton's method on all points at once, in u = ln of the smaller share (Φ(u) =
    c₁u − c₂ ln(1 − eᵘ) − K, convex and increasing, started at the asymptote K/c₁ where Φ ≥ 0,
    so the iterates descend onto the root), until every step is below 1e-15; the force by
    ``scipy.special.betainc``.
    """
    from scipy.special import beta, betainc

    with np.errstate(divide="ignore"):
        ra = slip / (1.0 - slip) / sac
        ln_ra = np.log(ra)
    side = ln_ra <= -np.log(2.0)  # unknown ln α_s, else ln α_a
    c = n * np.log(4.0) + ln_ra
    c1 = np.where(side, 1.0 - n, n)
    c2 = np.where(side, n, 1.0 - n)
    k = np.where(side, c, -c)
    finite = np.isfinite(k)  # S = 0 and S = 1 are set below
    k = np.where(finite, k, 0.0)
    u = np.minimum(k / c1, -np.log(2.0))
    for _ in range(100):
        e = np.exp(u)
        step = (c1 * u - c2 * np.log1p(-e) - k) / (c1 + c2 * e / (1.0 - e))
        u = u - step
        if np.max(np.abs(step[finite]), initial=0.0) < 1e-15:
            break
    small = np.exp(u)
    alpha_a = np.where(side, 1.0 - small, small)
    alpha_a = np.where(slip >= 1.0, 0.0, np.where(slip <= 0.0, 1.0, alpha_a))
    alpha_s = 1.0 - alpha_a
    alpha_s = np.where(side & finite, small, alpha_s)
    a = 2.0 - n
    with np.errstate(invalid="ignore"):
        stick = np.where(np.isfinite(ra), 3.0 * gamma * ra * alpha_a**2, 0.0)
    mu = mu0 * (stick + 1.5 * 4.0 ** (1.0 - n) * beta(a, a) * betainc(a, a, alpha_s))
    return mu, alpha_a
