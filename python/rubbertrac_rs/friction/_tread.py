"""Tread deformation friction μ_D (Eqs. 2–6): the hysteresis of the deformed tread blocks."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidDataError, InvalidParameterError
from rubbertrac_rs.material._master import MasterCurve
from rubbertrac_rs.material._shift import as_points

__all__ = ["TreadDeformation", "tread_deformation_friction"]


@dataclass(frozen=True, eq=False)
class TreadDeformation:
    """μ = μ_C + μ_D of a slipping tire (Eqs. 2–6); arrays of the broadcast shape.

    Attributes
    ----------
    mu_d : ndarray
        μ_D = π G″ γ_0² A_0 h/(F_N l) = π σ0 h μ_C² J″/L (Eqs. 3–6, l ≈ L, σ0 = F_N/A_0).
    mu : ndarray
        μ_C + μ_D (Eq. 2), = μ_C (1 + π σ0 h μ_C J″/L) (Eq. 5).
    strain_amplitude : ndarray
        γ_0 = μ_C σ0/|G*| (Eq. 4).
    loss_compliance : ndarray
        J″ = G″/|G*|² in 1/Pa (Eq. 6).
    extrapolated : ndarray of bool
        True where (ω, T) reduced to T_ref lies outside a tabulated master curve built with
        ``extrapolate=True`` (the moduli there are its end-slope continuation).
    """

    mu_d: Any
    mu: Any
    strain_amplitude: Any
    loss_compliance: Any
    extrapolated: Any


def tread_deformation_friction(
    mu_c: ArrayLike,
    pressure: ArrayLike,
    tread_height: ArrayLike,
    footprint_length: ArrayLike,
    material: MasterCurve,
    omega: ArrayLike,
    T: ArrayLike,
) -> TreadDeformation:
    r"""The tread-deformation term μ_D and μ = μ_C + μ_D (Heinrich & Klüppel, Eqs. 2–6).

    .. math:: \mu_D = \frac{\pi G'' \gamma_0^2 A_0 h}{F_N l},\quad
              \gamma_0 = \frac{\mu_C \sigma_0}{|G^*|},\quad
              \mu = \mu_C\Big(1 + \frac{\pi \sigma_0 h \mu_C J''}{L}\Big),\quad
              J'' = \frac{G''}{|G^*|^2}

    with σ0 = F_N/A_0 and l = L + d ≈ L (slip S ≪ 1). The paper's example, σ0 = 0.3 MPa,
    J″ = 3e-7 1/Pa, μ_C = 1, L = 10 h, gives μ = 1.0283 μ_C ("about 3 %"). The moduli are
    the linear ones of the master curve (the paper's stress dependence of G″ is not modelled).

    Parameters
    ----------
    mu_c : array_like
        Contact friction coefficient μ_C (≥ 0, finite).
    pressure : array_like
        Footprint pressure σ0 in Pa (> 0).
    tread_height : array_like
        Excited tread height h in m (> 0).
    footprint_length : array_like
        Footprint length L in m (> 0).
    material : MasterCurve
        The tread compound.
    omega : array_like
        Excitation frequency ω in rad/s (> 0).
    T : array_like
        Temperature in °C.

    Returns
    -------
    TreadDeformation
        ``.mu_d``, ``.mu``, ``.strain_amplitude``, ``.loss_compliance`` (broadcast shape).

    Raises
    ------
    InvalidDataError
        Non-finite or out-of-domain values (named), shapes that do not broadcast, ω or T
        outside the material's domain.
    InvalidParameterError
        ``material`` not a MasterCurve.
    """
    if not isinstance(material, MasterCurve):
        raise InvalidParameterError(
            f"material must be a MasterCurve, got {type(material).__name__}"
        )
    named = (
        ("mu_c", mu_c),
        ("pressure", pressure),
        ("tread_height", tread_height),
        ("footprint_length", footprint_length),
        ("omega", omega),
        ("T", T),
    )
    arrays = [as_points(name, a) for name, a in named]
    try:
        shape = np.broadcast_shapes(*(a.shape for a in arrays))
    except ValueError:
        raise InvalidDataError(
            "mu_c, pressure, tread_height, footprint_length, omega and T do not broadcast together"
        ) from None
    if math.prod(shape) == 0:
        e = np.empty(shape)
        return TreadDeformation(e, e.copy(), e.copy(), e.copy(), np.zeros(shape, bool))
    # Eqs. 2–6 and their checks live in the core (rubbertrac_core::friction::tread)
    flat = [
        a.reshape(1)
        if a.size == 1
        else np.ascontiguousarray(np.broadcast_to(a, shape), dtype=np.float64).reshape(-1)
        for a in arrays
    ]
    out = _core.tread_deformation(material._kernel, flat)
    fields = {k: np.asarray(v).reshape(shape)[()] for k, v in out.items()}
    return TreadDeformation(**fields)
