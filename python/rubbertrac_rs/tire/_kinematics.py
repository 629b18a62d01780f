"""Slip kinematics of a braking tire (Eqs. 1, 20): slip, slip velocity and its shares."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidDataError
from rubbertrac_rs._validation import as_float_array

__all__ = ["SlipShares", "adhesional_slip", "slip_from_speeds", "slip_shares"]


@dataclass(frozen=True, eq=False)
class SlipShares:
    """The velocities of Eq. 1 at broadcast points (m/s).

    Attributes
    ----------
    slip_velocity : ndarray of float64
        v = v_x − v_c = S v_x.
    deformation_velocity : ndarray of float64
        Mean tread deformation velocity v_d = (d/L)/(1 + d/L) (v_x − v).
    sliding_velocity : ndarray of float64
        Mean sliding velocity v_s = v − v_d; negative where ``deformation_only``.
    deformation_only : ndarray of bool
        True where S < (d/L)/(1 + d/L) (1 − S): the tread deformation alone exceeds the slip
        and Eq. 1 has no sliding solution (v_s < 0 is returned as computed).
    """

    slip_velocity: NDArray[np.float64]
    deformation_velocity: NDArray[np.float64]
    sliding_velocity: NDArray[np.float64]
    deformation_only: NDArray[np.bool_]


def _broadcast(
    **arrays: ArrayLike,
) -> tuple[list[NDArray[np.float64]], tuple[int, ...]]:
    arrs = {k: as_float_array(k, v, ndim=None) for k, v in arrays.items()}
    # np.ascontiguousarray makes a 0-d array 1-d: keep the caller's shapes
    arrs = {k: (a.reshape(()) if np.ndim(arrays[k]) == 0 else a) for k, a in arrs.items()}
    try:
        shape = np.broadcast_shapes(*(a.shape for a in arrs.values()))
    except ValueError:
        desc = ", ".join(f"{k} {a.shape}" for k, a in arrs.items())
        raise InvalidDataError(f"shapes do not broadcast: {desc}") from None
    out = []
    for a in arrs.values():
        if a.size == 1:
            out.append(a.reshape(1))
        else:
            out.append(np.ascontiguousarray(np.broadcast_to(a, shape)).reshape(-1))
    return out, shape


def slip_from_speeds(vehicle_speed: ArrayLike, tread_base_speed: ArrayLike) -> NDArray[np.float64]:
    """The braking slip S = (v_x − v_c)/v_x (Sect. 2, Eq. 1), broadcast like NumPy.

    Parameters
    ----------
    vehicle_speed : array_like
        v_x in m/s (the drum speed in a co-moving frame), finite and > 0.
    tread_base_speed : array_like
        v_c in m/s, the speed of the tread base, 0 ≤ v_c ≤ v_x (braking: S in [0, 1]).

    Returns
    -------
    ndarray of float64
        S in [0, 1], of the broadcast shape.

    Raises
    ------
    InvalidDataError
        A speed out of its domain or NaN, v_c > v_x (driving), shapes that do not broadcast.
    """
    (vx, vc), shape = _broadcast(vehicle_speed=vehicle_speed, tread_base_speed=tread_base_speed)
    return np.asarray(_core.slip_from_speeds(vx, vc)).reshape(shape)


def adhesional_slip(slip: ArrayLike) -> NDArray[np.float64]:
    """The adhesional slip factor S_a = S/(1 − S) = (v_x − v_c)/v_c (Eq. 20); +inf at S = 1.

    Raises
    ------
    InvalidDataError
        A slip outside [0, 1] or NaN.
    """
    s = as_float_array("slip", slip, ndim=None)
    if np.ndim(slip) == 0:
        s = s.reshape(())
    bad = ~((s >= 0.0) & (s <= 1.0))
    if bad.any():
        i = int(np.argmax(bad.reshape(-1)))
        raise InvalidDataError(f"slip: value {s.reshape(-1)[i]} at index {i} is not in [0, 1]")
    with np.errstate(divide="ignore"):
        return np.where(s < 1.0, s / np.where(s < 1.0, 1.0 - s, 1.0), np.inf)


def slip_shares(
    slip: ArrayLike, vehicle_speed: ArrayLike, deformation_ratio: ArrayLike
) -> SlipShares:
    """Slip velocity and its deformation and sliding shares (Eq. 1), broadcast like NumPy.

    With the contact length l = L + d (footprint L, horizontal tread deformation d) and the
    contact time t* = l/v_c, the mean deformation velocity is v_d = d/t*, so that
    S = v_s/v_x + (d/L)/(1 + d/L) (1 − v/v_x) with v = S v_x = v_d + v_s (Eq. 1).

    Parameters
    ----------
    slip : array_like
        S in [0, 1].
    vehicle_speed : array_like
        v_x in m/s, finite and > 0.
    deformation_ratio : array_like
        d/L ≥ 0 (the paper: d/L < 0.1).

    Returns
    -------
    SlipShares

    Raises
    ------
    InvalidDataError
        A value out of its domain or NaN, shapes that do not broadcast.
    """
    (s, v, r), shape = _broadcast(
        slip=slip, vehicle_speed=vehicle_speed, deformation_ratio=deformation_ratio
    )
    o = _core.slip_shares(s, v, r)
    return SlipShares(
        o.slip_velocity.reshape(shape),
        o.deformation_velocity.reshape(shape),
        o.sliding_velocity.reshape(shape),
        o.deformation_only.reshape(shape),
    )
