"""Tread deformation friction μ_D (Eqs. 2–6): the hysteresis of the deformed tread blocks."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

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
    mc = as_points("mu_c", mu_c)
    p = as_points("pressure", pressure)
    h = as_points("tread_height", tread_height)
    length = as_points("footprint_length", footprint_length)
    for name, a, lo_ok in (
        ("mu_c", mc, True),
        ("pressure", p, False),
        ("tread_height", h, False),
        ("footprint_length", length, False),
    ):
        ok = np.isfinite(a) & ((a >= 0) if lo_ok else (a > 0))
        if not np.all(ok):
            i = np.unravel_index(int(np.argmax(~ok)), a.shape) if a.ndim else ()
            want = ">= 0" if lo_ok else "> 0"
            raise InvalidDataError(f"{name}: value {a[i]} must be finite and {want}")
    w, t = as_points("omega", omega), as_points("T", T)
    try:
        shape = np.broadcast_shapes(mc.shape, p.shape, h.shape, length.shape, w.shape, t.shape)
    except ValueError:
        raise InvalidDataError(
            "mu_c, pressure, tread_height, footprint_length, omega and T do not broadcast together"
        ) from None
    if math.prod(shape) == 0:
        e = np.empty(shape)
        return TreadDeformation(e, e.copy(), e.copy(), e.copy(), np.zeros(shape, bool))
    v = material.evaluate(w, t, quantities=("modulus", "loss_compliance"))
    assert v.modulus is not None and v.loss_compliance is not None
    j2 = np.broadcast_to(v.loss_compliance, shape)
    mu_d = np.pi * p * h * mc**2 * j2 / length
    gamma0 = mc * p / v.modulus
    return TreadDeformation(
        mu_d=np.asarray(np.broadcast_to(mu_d, shape))[()],
        mu=np.asarray(np.broadcast_to(mc + mu_d, shape))[()],
        strain_amplitude=np.asarray(np.broadcast_to(gamma0, shape))[()],
        loss_compliance=np.asarray(j2)[()],
        extrapolated=np.asarray(np.broadcast_to(v.extrapolated, shape))[()],
    )
