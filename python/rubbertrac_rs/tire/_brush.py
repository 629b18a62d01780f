"""The non-Amontons brush model of a tire's longitudinal μ–slip curve (docs/model.md §6, Sect. 4).

A tire of load F_z, contact length l, width w and tread stiffness k_x (per unit area) presses
on the road with the parabolic pressure p(x) = 4 p_m x(1 − x), x = ξ/l (Eq. 18). Braking at
slip S = (v_x − v_c)/v_x, a tread element sticks from the leading edge (stress k_x S_a ξ,
S_a = S/(1 − S), Eqs. 19–20) until it reaches the static limit, then slides under the kinetic
stress μ_k(p) p with the load-dependent coefficient μ_k = μ_0 (p/p_m)^(−n) (Eq. 22). With
n > 0 the patch never slides entirely before the wheel locks (the paper's main result).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._immutable import Immutable
from rubbertrac_rs._validation import as_float_array, real

__all__ = ["BrushCurve", "BrushPeak", "BrushTire"]


@dataclass(frozen=True, eq=False)
class BrushCurve:
    """A μ–slip curve of the brush model, one value per slip (the shape of ``slip``).

    Attributes
    ----------
    slip : ndarray of float64
        The slips S in [0, 1] (1: locked wheel).
    mu : ndarray of float64
        μ = F_x/F_z, the tire's longitudinal friction coefficient.
    force : ndarray of float64
        The braking force F_x in N.
    adhesion_ratio : ndarray of float64
        α_a = a/l, the share of the contact length that sticks (1 at S = 0).
    sliding_ratio : ndarray of float64
        α_s = 1 − α_a, the share that slides.
    adhesional_slip : ndarray of float64
        S_a = S/(1 − S) (Eq. 20); +inf at S = 1.
    """

    slip: NDArray[np.float64]
    mu: NDArray[np.float64]
    force: NDArray[np.float64]
    adhesion_ratio: NDArray[np.float64]
    sliding_ratio: NDArray[np.float64]
    adhesional_slip: NDArray[np.float64]


@dataclass(frozen=True)
class BrushPeak:
    """The maximum of a μ–slip curve.

    Attributes
    ----------
    slip : float
        The slip S of the maximum (the first slip where it is reached).
    mu : float
        μ_max = F_x/F_z there.
    force : float
        F_x there, N.
    adhesion_ratio, sliding_ratio : float
        α_a and α_s = 1 − α_a there.
    interior : bool
        True when the maximum lies inside (0, 1) and μ falls after it. False when μ rises up
        to full sliding: for n = 0 (γ ≤ 1) μ_0 is reached at S*_C and kept up to S = 1; for
        n > 0 (γ(2 − n) ≤ 2) the maximum is the locked wheel, S = 1.
    critical_slip : float or None
        The slip at which the whole patch slides (α_a = 0), if it is below 1: S*_C (Eq. 36)
        for n = 0; None for n > 0 (the patch never slides entirely before S = 1).
    """

    slip: float
    mu: float
    force: float
    adhesion_ratio: float
    sliding_ratio: float
    interior: bool
    critical_slip: float | None


def as_slips(slip: ArrayLike) -> tuple[NDArray[np.float64], tuple[int, ...]]:
    """``slip`` as a flat C-contiguous float64 array and its shape (a scalar: shape ())."""
    arr = as_float_array("slip", slip, ndim=None)
    # np.ascontiguousarray makes a 0-d array 1-d: keep the caller's shape
    return arr.reshape(-1), (() if np.ndim(slip) == 0 else arr.shape)


def curve_from_arrays(flat: NDArray[np.float64], shape: tuple[int, ...], out: Any) -> BrushCurve:
    """A BrushCurve of the shape of the slips from the kernel's ``CurveResult`` (or any object
    with its five arrays)."""
    fields = (out.mu, out.force, out.adhesion_ratio, out.sliding_ratio, out.adhesional_slip)
    mu, force, aa, as_, sa = (np.asarray(a).reshape(shape) for a in fields)
    return BrushCurve(flat.reshape(shape), mu, force, aa, as_, sa)


def peak_from_result(p: _core.PeakResult, load: float) -> BrushPeak:
    """A BrushPeak from the core's peak of a tire of load F_z (N)."""
    return BrushPeak(
        p.slip, p.mu, p.mu * load, p.adhesion_ratio, p.sliding_ratio, p.interior, p.critical_slip
    )


class BrushTire(Immutable):
    """A tire in the non-Amontons brush model with μ_k = μ_0 (p/p_m)^(−n) (Sect. 4).

    Parameters
    ----------
    load : float
        Normal load F_z in N, > 0.
    contact_length : float
        Contact length l in m, > 0.
    width : float
        Contact width w in m, > 0.
    kx : float
        Longitudinal tread stiffness per unit area k_x in N/m³ (Eq. 19), > 0.
    mu0 : float
        Kinetic friction coefficient μ_0 at the peak pressure p = p_m (Eq. 22), > 0.
    mu_s : float
        Static friction coefficient μ_s (at p = p_m), > 0; γ = μ_s/μ_0. γ < 1 is allowed
        but unusual: the kinetic stress behind the breakaway point then exceeds the static
        limit before it, and the peak of μ(S) is at S = 1.
    n : float
        Load exponent of μ_k = μ_0 (p/p_m)^(−n), 0 ≤ n < 1 (n = 0: Amontons; n = 1/3:
        Hertzian asperities).

    Notes
    -----
    Reading of the breakaway condition (docs/model.md §6): an element sticks while
    k_x S_a ξ < μ_s (p/p_m)^(−n) p, i.e. the static limit has the kinetic law's pressure
    dependence; with α_a = a/l and r_a = S_a/S*_aC this is ¼[4α_a(1 − α_a)]^(1−n) = r_a α_a
    (Eq. 28 as consistent with Eqs. 30–34). It is solved in closed form for n = 0 (Eq. 30) and
    n = 1/3 (Eq. 34), otherwise by Newton's method in the logarithm of the smaller share (one
    root in (0, 1) for every S < 1, bracketed by construction), to rounding. The force is Eq. 27
    with B(2 − n, 2 − n) = Γ(2 − n)²/Γ(4 − 2n):
    μ/μ_0 = 3γ r_a α_a² + (3/2) 4^(1−n) [B(2 − n, 2 − n) − B(α_a; 2 − n, 2 − n)].

    Attributes
    ----------
    load, contact_length, width, kx, mu0, mu_s, n : float
        The parameters.
    gamma : float
        γ = μ_s/μ_0.
    p_m : float
        Peak pressure p_m = 3F_z/(2wl) in Pa (Eq. 25); also ``peak_pressure``.
    C_s : float
        Slip stiffness C_s = w l² k_x/2 in N (Eq. 29), the initial slope dF_x/dS (Eq. 37);
        also ``slip_stiffness``.
    critical_adhesional_slip : float
        S*_aC = 3μ_s F_z/C_s (Eq. 31); also ``S_aC``.
    critical_slip : float
        S*_C = S*_aC/(1 + S*_aC) (Eq. 36), where the patch slides entirely when n = 0; also
        ``S_C``.

    Examples
    --------
    >>> import rubbertrac_rs as rt
    >>> tire = rt.BrushTire(4000.0, 0.15, 0.2, 3e7, mu0=1.0, mu_s=1.2, n=0.2)
    >>> c = tire.curve([0.0, 0.05, 0.2, 1.0])
    >>> [round(float(m), 4) for m in c.mu]
    [0.0, 0.6842, 1.0626, 1.0612]
    >>> round(tire.peak().mu, 4)
    1.0634
    """

    _kernel: _core.BrushTireKernel

    __slots__ = (
        "_sealed",
        "_kernel",
        "contact_length",
        "kx",
        "load",
        "mu0",
        "mu_s",
        "n",
        "width",
    )

    def __init__(
        self,
        load: float,
        contact_length: float,
        width: float,
        kx: float,
        *,
        mu0: float,
        mu_s: float,
        n: float = 0.0,
    ) -> None:
        # the core checks every value (and that p_m, C_s, S*_aC and γ are finite)
        args = [
            real(name, v)
            for name, v in (
                ("load", load),
                ("contact_length", contact_length),
                ("width", width),
                ("kx", kx),
                ("mu0", mu0),
                ("mu_s", mu_s),
                ("n", n),
            )
        ]
        self._kernel = _core.BrushTireKernel(*args)
        self.load, self.contact_length, self.width, self.kx, self.mu0, self.mu_s, self.n = args
        self._seal()

    def _reconstruct(self) -> tuple[Any, tuple[Any, ...], dict[str, Any], dict[str, Any]]:
        args = (self.load, self.contact_length, self.width, self.kx)
        return (BrushTire, args, {"mu0": self.mu0, "mu_s": self.mu_s, "n": self.n}, {})

    def __repr__(self) -> str:
        return (
            f"BrushTire(load={self.load!r}, contact_length={self.contact_length!r}, "
            f"width={self.width!r}, kx={self.kx!r}, mu0={self.mu0!r}, mu_s={self.mu_s!r}, "
            f"n={self.n!r})"
        )

    @property
    def gamma(self) -> float:
        """γ = μ_s/μ_0."""
        return self.mu_s / self.mu0

    @property
    def p_m(self) -> float:
        """Peak pressure p_m = 3F_z/(2wl) in Pa (Eq. 25)."""
        return self._kernel.peak_pressure

    peak_pressure = p_m

    @property
    def C_s(self) -> float:  # noqa: N802 - the paper's symbol
        """Slip stiffness C_s = w l² k_x/2 in N (Eq. 29) = dF_x/dS at S = 0 (Eq. 37)."""
        return self._kernel.slip_stiffness

    slip_stiffness = C_s

    @property
    def critical_adhesional_slip(self) -> float:
        """S*_aC = 3μ_s F_z/C_s (Eq. 31)."""
        return self._kernel.critical_adhesional_slip

    S_aC = critical_adhesional_slip

    @property
    def critical_slip(self) -> float:
        """S*_C = S*_aC/(1 + S*_aC) (Eq. 36): full sliding there when n = 0."""
        return self._kernel.critical_slip

    S_C = critical_slip

    def curve(self, slip: ArrayLike) -> BrushCurve:
        """μ(S) and the split of the patch at every slip, in parallel (Eqs. 18–34).

        Parameters
        ----------
        slip : array_like
            Slips S = (v_x − v_c)/v_x in [0, 1] (1: locked wheel), any shape.

        Returns
        -------
        BrushCurve
            Arrays of the shape of ``slip``: μ, F_x (N), α_a, α_s, S_a.

        Raises
        ------
        InvalidDataError
            A slip outside [0, 1] or NaN, an empty or non-numeric array.
        """
        flat, shape = as_slips(slip)
        return curve_from_arrays(flat, shape, self._kernel.curve(flat))

    def peak(self) -> BrushPeak:
        """The maximum of μ(S) and the critical slip where it exists.

        For n = 0 this is Eqs. 38–40: α_s* = γ/(3γ − 2), μ_max/μ_0 = (4γ − 3)/(3 − 2/γ)²,
        S_max by Eq. 39, when γ > 1. For any n the self-consistent model gives, from
        dμ/dα_a = 0, α_s* = γ(1 − n)/(γ(3 − 2n) − 2) whenever γ(2 − n) > 2 (derived here, not
        printed in the paper; checked against a numerical maximisation in the tests);
        otherwise μ rises to full sliding (see :class:`BrushPeak`).

        Returns
        -------
        BrushPeak
        """
        p = self._kernel.peak()
        return peak_from_result(p, self.load)


def _brush_tire(
    load: float, contact_length: float, width: float, kx: float, mu0: float, mu_s: float, n: float
) -> BrushTire:
    """A BrushTire from a pickle written before the one scheme of ``_immutable``."""
    return BrushTire(load, contact_length, width, kx, mu0=mu0, mu_s=mu_s, n=n)
