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
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidParameterError
from rubbertrac_rs._immutable import Immutable
from rubbertrac_rs._validation import as_float_array

__all__ = ["Kraus", "KrausFit"]


def _scalar(name: str, value: Any) -> float:
    try:
        return float(value)
    except (TypeError, ValueError):
        raise InvalidParameterError(f"{name} must be a real number, got {value!r}") from None


class Kraus(Immutable):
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
        args = [
            _scalar(n, v)
            for n, v in (
                ("gamma_c", gamma_c),
                ("storage_ratio", storage_ratio),
                ("loss_peak_ratio", loss_peak_ratio),
                ("m", m),
                ("reference_amplitude", reference_amplitude),
            )
        ]
        self._kernel = _core.KrausKernel(*args)
        self.gamma_c, self.storage_ratio, self.loss_peak_ratio, self.m = args[:4]
        self.reference_amplitude = args[4]
        self._seal()

    def _reconstruct(self) -> tuple[Any, tuple[Any, ...], dict[str, Any], dict[str, Any]]:
        kwargs = {
            "storage_ratio": self.storage_ratio,
            "loss_peak_ratio": self.loss_peak_ratio,
            "m": self.m,
            "reference_amplitude": self.reference_amplitude,
        }
        return (Kraus, (self.gamma_c,), kwargs, {})

    def _restore_kernel(self) -> None:
        self._kernel = _core.KrausKernel(
            self.gamma_c, self.storage_ratio, self.loss_peak_ratio, self.m, self.reference_amplitude
        )

    def _map(self, method: Any, amplitude: ArrayLike) -> Any:
        a = as_float_array("amplitude", amplitude)
        return self._kernel.evaluate(method, a.reshape(-1)).reshape(np.shape(amplitude))[()]

    def storage_relative(self, amplitude: ArrayLike) -> Any:
        """G′(γ)/G′_0 at the strain amplitudes γ (fractions ≥ 0), between r and 1."""
        return self._map("storage_relative", amplitude)

    def loss_relative(self, amplitude: ArrayLike) -> Any:
        """G″(γ)/G″_∞ at the strain amplitudes γ, between 1 and q (at γ = γ_c)."""
        return self._map("loss_relative", amplitude)

    def storage_factor(self, amplitude: ArrayLike) -> Any:
        """G′(γ)/G′(γ_ref): the factor on a master curve measured at ``reference_amplitude``."""
        return self._map("storage_factor", amplitude)

    def loss_factor(self, amplitude: ArrayLike) -> Any:
        """G″(γ)/G″(γ_ref): the factor on a master curve measured at ``reference_amplitude``."""
        return self._map("loss_factor", amplitude)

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
        by a grid search refined by nested Brent minimisations (in the Rust core). Moduli may
        be in any unit (only ratios are kept). The search covers m in [0.2, 2.0] (the
        refinement reaches about 0.13–2.07), the range of filled rubbers (0.5–0.6 for carbon
        black), and γ_c from a decade below the smallest to a decade above the largest
        amplitude of the sweep.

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
        f = _core.fit_kraus(
            as_float_array("amplitude", amplitude).ravel(),
            as_float_array("storage", storage).ravel(),
            as_float_array("loss", loss).ravel(),
            None
            if reference_amplitude is None
            else _scalar("reference_amplitude", reference_amplitude),
        )
        model = cls(
            f.gamma_c,
            storage_ratio=f.storage_ratio,
            loss_peak_ratio=f.loss_peak_ratio,
            m=f.m,
            reference_amplitude=f.reference_amplitude,
        )
        return KrausFit(
            model,
            f.storage_small,
            f.storage_large,
            f.loss_large,
            f.loss_max,
            f.storage_rms,
            f.loss_rms,
            f.n,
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
