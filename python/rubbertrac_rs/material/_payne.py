"""Strain-amplitude dependence of filled rubber (the Payne effect): the Kraus model.

A linear master curve is measured at one small strain amplitude γ_ref. In filled rubber G′
falls and G″ passes through a maximum as the amplitude grows (the filler network breaks and
reforms). docs/model.md §3 notes that G″ in Eq. 11 must be taken at the excitation amplitude; the
Kraus model (Kraus 1984; the form of Ulmer 1996) gives the correction as factors on G′ and G″,
taken here as independent of frequency and temperature:

    G′(γ) = G′_∞ + (G′_0 − G′_∞) / (1 + (γ/γ_c)^(2m))
    G″(γ) = G″_∞ + 2 (G″_max − G″_∞) (γ/γ_c)^m / (1 + (γ/γ_c)^(2m))

References: G. Kraus, J. Appl. Polym. Sci.: Appl. Polym. Symp. 39 (1984) 75;
J. D. Ulmer, Rubber Chem. Technol. 69 (1996) 15.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import partial
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InsufficientDataError, InvalidDataError, InvalidParameterError
from rubbertrac_rs._validation import as_float_array

__all__ = ["Kraus", "KrausFit"]


def _amplitudes(name: str, value: ArrayLike) -> NDArray[np.float64]:
    a = as_float_array(name, value)
    if np.ndim(value) == 0:
        a = a.reshape(())
    bad = ~(np.isfinite(a) & (a >= 0.0))
    if bad.any():
        i = int(np.flatnonzero(bad.ravel())[0])
        raise InvalidDataError(
            f"{name}: value {a.ravel()[i]!r} at index {i}; strain amplitudes must be finite "
            "and >= 0 (a fraction: 0.01 is 1 %)"
        )
    return a


def _scalar(name: str, value: Any, lo: float, hi: float, lo_open: bool, what: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InvalidParameterError(f"{name} must be a real number, got {value!r}") from None
    ok = np.isfinite(v) and (v > lo if lo_open else v >= lo) and v <= hi
    if not ok:
        raise InvalidParameterError(f"{name} must be {what}, got {value!r}")
    return v


class Kraus:
    r"""The Kraus model of the Payne effect, in relative form.

    With x = γ/γ_c, the storage and loss moduli relative to their small-amplitude values are

    .. math::

        \frac{G'(\gamma)}{G'_0} = r + \frac{1 - r}{1 + x^{2m}}, \qquad
        \frac{G''(\gamma)}{G''_\infty} = 1 + 2 (q - 1) \frac{x^m}{1 + x^{2m}}

    (``r`` = G′_∞/G′_0, ``q`` = G″_max/G″_∞; G″ peaks, at q G″_∞, where γ = γ_c).
    :meth:`storage_factor` and :meth:`loss_factor` give the factors that carry a master curve
    measured at ``reference_amplitude`` to another amplitude; :meth:`MasterCurve.with_payne`
    applies them. The correction is taken as independent of frequency and temperature (the
    model's usual use; the Payne effect does depend on both, which a single strain sweep
    cannot tell).

    Parameters
    ----------
    gamma_c : float
        Characteristic strain amplitude γ_c (a fraction, not %), > 0: typically 0.01–0.1.
    storage_ratio : float
        r = G′_∞/G′_0 in (0, 1]: the large-amplitude plateau over the small-amplitude one
        (1: no Payne effect in G′).
    loss_peak_ratio : float
        q = G″_max/G″_∞ ≥ 1 (1: no maximum of G″).
    m : float
        Kraus exponent in (0, 5]; about 0.5–0.6 for carbon-black filled rubbers.
    reference_amplitude : float
        Strain amplitude (fraction) at which the master curve was measured, ≥ 0.

    Examples
    --------
    >>> import rubbertrac_rs as rt
    >>> k = rt.Kraus(0.02, storage_ratio=0.4, loss_peak_ratio=2.0, reference_amplitude=0.001)
    >>> round(float(k.storage_factor(0.05)), 3), round(float(k.loss_factor(0.02)), 3)
    (0.588, 1.403)
    """

    def __init__(
        self,
        gamma_c: float,
        *,
        storage_ratio: float,
        loss_peak_ratio: float,
        m: float = 0.5,
        reference_amplitude: float = 0.0,
    ) -> None:
        self.gamma_c = _scalar("gamma_c", gamma_c, 0.0, np.inf, True, "finite and > 0")
        self.storage_ratio = _scalar("storage_ratio", storage_ratio, 0.0, 1.0, True, "in (0, 1]")
        self.loss_peak_ratio = _scalar(
            "loss_peak_ratio", loss_peak_ratio, 1.0, np.inf, False, "finite and >= 1"
        )
        self.m = _scalar("m", m, 0.0, 5.0, True, "in (0, 5]")
        self.reference_amplitude = _scalar(
            "reference_amplitude", reference_amplitude, 0.0, np.inf, False, "finite and >= 0"
        )

    def _x(self, gamma: NDArray[np.float64]) -> tuple[Any, Any]:
        x = gamma / self.gamma_c
        return x**self.m, x ** (2.0 * self.m)

    def storage_relative(self, amplitude: ArrayLike) -> Any:
        """G′(γ)/G′_0 at the strain amplitudes γ (fractions ≥ 0), between r and 1."""
        xm, x2m = self._x(_amplitudes("amplitude", amplitude))
        r = self.storage_ratio
        return (r + (1.0 - r) / (1.0 + x2m))[()]

    def loss_relative(self, amplitude: ArrayLike) -> Any:
        """G″(γ)/G″_∞ at the strain amplitudes γ, between 1 and q (at γ = γ_c)."""
        xm, x2m = self._x(_amplitudes("amplitude", amplitude))
        return (1.0 + 2.0 * (self.loss_peak_ratio - 1.0) * xm / (1.0 + x2m))[()]

    def storage_factor(self, amplitude: ArrayLike) -> Any:
        """G′(γ)/G′(γ_ref): the factor on a master curve measured at ``reference_amplitude``."""
        return self.storage_relative(amplitude) / self.storage_relative(self.reference_amplitude)

    def loss_factor(self, amplitude: ArrayLike) -> Any:
        """G″(γ)/G″(γ_ref): the factor on a master curve measured at ``reference_amplitude``."""
        return self.loss_relative(amplitude) / self.loss_relative(self.reference_amplitude)

    @classmethod
    def fit(
        cls,
        amplitude: ArrayLike,
        storage: ArrayLike,
        loss: ArrayLike,
        *,
        reference_amplitude: float | None = None,
    ) -> KrausFit:
        """Fits the Kraus model to a strain sweep (G′, G″ over the amplitude at one ω, T).

        For fixed (γ_c, m) both equations are linear in their moduli (G′_0, G′_∞ and
        G″_∞, G″_max), solved by least squares in relative residuals; (log γ_c, m) is found
        by a grid search refined by nested Brent minimisations. Moduli may be in any unit
        (only ratios are kept).

        Parameters
        ----------
        amplitude : array_like, shape (n,)
            Strain amplitudes (fractions), > 0, at least 5 distinct.
        storage, loss : array_like, shape (n,)
            G′ and G″ (or E′, E″) at those amplitudes, finite and > 0.
        reference_amplitude : float, optional
            Amplitude of the linear master curve the model will correct; default the
            smallest amplitude of the sweep.

        Returns
        -------
        KrausFit
            ``.model`` (a :class:`Kraus`), the absolute moduli, and the rms relative
            residuals of G′ and G″.

        Raises
        ------
        InvalidDataError
            Lengths differ; non-finite or non-positive values.
        InsufficientDataError
            Fewer than 5 distinct amplitudes.
        """
        g = _amplitudes("amplitude", amplitude).ravel()
        sp = as_float_array("storage", storage).ravel()
        lo = as_float_array("loss", loss).ravel()
        if not (g.size == sp.size == lo.size):
            raise InvalidDataError(
                f"amplitude, storage, loss: lengths {g.size}, {sp.size}, {lo.size} differ"
            )
        for name, v in (("amplitude", g), ("storage", sp), ("loss", lo)):
            bad = ~(np.isfinite(v) & (v > 0))
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                raise InvalidDataError(f"{name}: value {v[i]!r} at index {i}; must be > 0")
        if np.unique(g).size < 5:
            raise InsufficientDataError(
                f"amplitude: {np.unique(g).size} distinct amplitudes; the Kraus fit needs >= 5"
            )
        gref = float(g.min()) if reference_amplitude is None else reference_amplitude

        def solve(lgc: float, m: float) -> tuple[float, NDArray[np.float64]]:
            x = g / 10.0**lgc
            h = 1.0 / (1.0 + x ** (2 * m))
            k = 2.0 * x**m / (1.0 + x ** (2 * m))
            # G′ = a + b h (a = G′_∞, b = G′_0 − G′_∞); G″ = c + d k (c = G″_∞,
            # d = G″_max − G″_∞); relative residuals: divide each row by the measurement.
            A1 = np.stack([np.ones_like(h), h], axis=1) / sp[:, None]
            A2 = np.stack([np.ones_like(k), k], axis=1) / lo[:, None]
            p1 = np.linalg.lstsq(A1, np.ones_like(sp), rcond=None)[0]
            p2 = np.linalg.lstsq(A2, np.ones_like(lo), rcond=None)[0]
            r = np.concatenate([A1 @ p1 - 1.0, A2 @ p2 - 1.0])
            return float(r @ r), np.concatenate([p1, p2])

        lgs = np.linspace(np.log10(g.min()) - 1.0, np.log10(g.max()) + 1.0, 41)
        ms = np.linspace(0.2, 2.0, 37)
        cost = np.array([[solve(a, b)[0] for b in ms] for a in lgs])
        ij = np.unravel_index(np.argmin(cost), cost.shape)
        lgc, m = float(lgs[ij[0]]), float(ms[ij[1]])
        # Refine by coordinate-wise Brent minimisations (the core's) on shrinking intervals.
        da, dm = float(lgs[1] - lgs[0]), float(ms[1] - ms[0])

        def by_lgc(x: float, m: float) -> float:
            return solve(x, m)[0]

        def by_m(x: float, lgc: float) -> float:
            return solve(lgc, x)[0]

        for _ in range(4):
            lgc = _core.minimize_scalar(partial(by_lgc, m=m), lgc - da, lgc + da, 1e-10)[0]
            lo_m, hi_m = max(m - dm, 0.05), min(m + dm, 5.0)
            m = _core.minimize_scalar(partial(by_m, lgc=lgc), lo_m, hi_m, 1e-10)[0]
            da, dm = da / 3, dm / 3
        best = (lgc, m)
        c, p = solve(*best)
        a, b, cc, d = p
        g0, ginf, lmax = a + b, a, cc + d
        # A flat sweep is a valid "no Payne effect" (r = 1, q = 1 to rounding); a G′ that
        # rises or a G″ with a minimum is not the Kraus shape.
        tol = 1e-9
        if not (g0 > 0 and 0 < ginf <= g0 * (1 + tol) and cc > 0 and lmax >= cc * (1 - tol)):
            raise InvalidDataError(
                "storage, loss: the sweep does not have the Kraus shape (G′ falling to a "
                f"plateau, G″ with a maximum): fitted G′_0 = {g0:.4g}, G′_∞ = {ginf:.4g}, "
                f"G″_∞ = {cc:.4g}, G″_max = {lmax:.4g}"
            )
        model = cls(
            10.0 ** best[0],
            storage_ratio=min(ginf / g0, 1.0),
            loss_peak_ratio=max(lmax / cc, 1.0),
            m=best[1],
            reference_amplitude=gref,
        )
        n = g.size
        x = g / model.gamma_c
        fit_sp = ginf + (g0 - ginf) / (1 + x ** (2 * model.m))
        fit_lo = cc + 2 * (lmax - cc) * x**model.m / (1 + x ** (2 * model.m))
        return KrausFit(
            model,
            float(g0),
            float(ginf),
            float(cc),
            float(lmax),
            float(np.sqrt(np.mean((fit_sp / sp - 1) ** 2))),
            float(np.sqrt(np.mean((fit_lo / lo - 1) ** 2))),
            n,
        )

    def __repr__(self) -> str:
        return (
            f"Kraus(gamma_c={self.gamma_c:.4g}, storage_ratio={self.storage_ratio:.4g}, "
            f"loss_peak_ratio={self.loss_peak_ratio:.4g}, m={self.m:.4g}, "
            f"reference_amplitude={self.reference_amplitude:.4g})"
        )


@dataclass(frozen=True)
class KrausFit:
    """Result of :meth:`Kraus.fit`.

    Attributes
    ----------
    model : Kraus
        The fitted model (relative form, referred to the reference amplitude).
    storage_small, storage_large : float
        G′_0 and G′_∞ in the unit of the data.
    loss_large, loss_max : float
        G″_∞ and G″_max in the unit of the data.
    storage_rms, loss_rms : float
        Root-mean-square relative residuals of G′ and G″.
    n : int
        Number of points fitted.
    """

    model: Kraus
    storage_small: float
    storage_large: float
    loss_large: float
    loss_max: float
    storage_rms: float
    loss_rms: float
    n: int
