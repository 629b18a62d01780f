"""A SciPy reference of the whole friction chain (docs/model.md §3–4), per point, for clarity.

brentq for the gap (Eq. 13) and for λ_min (Eq. 15), quad for F_{3/2} and for K (Eq. 11); the
compound is a Prony series with a WLF shift written out in NumPy. Independent of the Rust code
except for the equations themselves.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import integrate, optimize, stats


@dataclass(frozen=True)
class Compound:
    g_inf: float
    g: np.ndarray
    tau: np.ndarray
    c1: float
    c2: float
    t_ref: float

    def moduli(self, omega: float, T: float) -> tuple[float, float]:
        log_at = -self.c1 * (T - self.t_ref) / (self.c2 + T - self.t_ref)
        x = omega * 10.0**log_at * self.tau
        gp = self.g_inf + float(np.sum(self.g * x * x / (1 + x * x)))
        gpp = float(np.sum(self.g * x / (1 + x * x)))
        return gp, gpp

    def modulus(self, omega: float, T: float) -> float:
        return math.hypot(*self.moduli(omega, T))


@dataclass(frozen=True)
class TrackRef:
    D: float
    xi_perp: float
    xi_par: float
    sigma: float
    s: float
    z0: float
    samples: np.ndarray | None = None  # normalised heights; None: Gaussian

    def F(self, n: float, t: float) -> float:
        if self.samples is not None:
            d = self.samples - t
            return float(np.sum(np.where(d > 0, np.abs(d) ** n, 0.0)) / d.size)
        if n == 0:
            return float(stats.norm.sf(t))
        if n == 1:
            return float(stats.norm.pdf(t) - t * stats.norm.sf(t))
        lo = max(t, -40.0)
        v, _ = integrate.quad(
            lambda z: (z - t) ** n * stats.norm.pdf(z),
            lo,
            lo + 60,
            epsabs=0,
            epsrel=1e-13,
            limit=200,
        )
        return v


def reference_point(
    tr: TrackRef,
    m: Compound,
    pressure: float,
    velocity: float,
    T: float,
    *,
    tau_s: float,
    b: float = 1.0,
    c_h: float = math.pi,
    spectrum_length: str = "xi_perp",
) -> dict[str, float | bool]:
    D, xp, xl = tr.D, tr.xi_perp, tr.xi_par
    wmin = 2 * math.pi * velocity / xl
    g1 = m.modulus(wmin, T)
    sig_s = tr.s * tr.sigma / xp
    y = pressure / (0.53 * xp / xl * g1 * sig_s**1.5)
    # Eq. 13 for t_s: F_3/2 decreasing; bracket wide enough
    # F_3/2 falls from ~|t|^1.5 at t << 0 to 0: a bracket as wide as the tail of doubles
    lo, hi = -1e3, 40.0
    if tr.samples is not None:
        lo, hi = tr.samples.min() - 1e3, tr.samples.max()
    ts = optimize.brentq(
        lambda u: math.log(max(tr.F(1.5, u), 1e-320)) - math.log(y), lo, hi, xtol=1e-14, rtol=1e-15
    )
    t = tr.s * ts + tr.z0 / tr.sigma
    f0, f1, f32 = tr.F(0, t), tr.F(1, t), tr.F(1.5, ts)
    # Eq. 15 with its constant 0.09 (no lost π)
    c = 0.09 * sig_s**1.5 * (xp / xl) * (2 * D - 4) / (2 * D - 2)
    ln_cq = math.log(c * f0 / f32)
    out: dict[str, float | bool] = {"gap": t, "summit_gap": ts, "confined": ln_cq >= 0}
    if ln_cq >= 0:
        x = 0.0
    else:

        def h(x: float) -> float:
            return (3 * D - 6) * x - ln_cq - math.log(m.modulus(wmin * math.exp(-x), T) / g1)

        x = optimize.brentq(h, ln_cq / (3 * D - 6), 0.0, xtol=1e-15, rtol=1e-15)
    lam = xl * math.exp(x)
    g2 = m.modulus(wmin * math.exp(-x), T)
    kint, _ = integrate.quad(
        lambda u: math.exp((2 * D - 5) * u) * m.moduli(wmin * math.exp(u), T)[1],
        0.0,
        -x,
        epsabs=0,
        epsrel=1e-12,
        limit=400,
    )
    k = (3 - D) * xp**2 / xl * kint
    delta = b * tr.sigma * f1
    area = (
        (2 * D - 4) ** 2 * xl * f0**2 * f32 * g1 / (808 * sig_s**1.5 * (2 * D - 2) ** 2 * xp * g2)
    ) ** (1 / 3)
    # Eq. 11 with the spectrum of the height in units of ℓ (default ξ⊥)
    ell = {"xi_perp": xp, "xi_par": xl, "sigma": tr.sigma}[spectrum_length]
    mu_hys = c_h * delta * k / (pressure * ell**2)
    mu_adh = tau_s / pressure * area
    out |= {
        "penetration": delta,
        "lambda_min": lam,
        "omega_min": wmin,
        "omega_max": wmin * math.exp(-x),
        "contact_area": area,
        "hysteresis_integral": k,
        "mu_hys": mu_hys,
        "mu_adh": mu_adh,
        "mu": mu_hys + mu_adh,
    }
    return out
