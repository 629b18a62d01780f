"""The μ–slip curves of the paper as printed, over the sliding ratio α_s (Eqs. 35, 41, 42)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidParameterError
from rubbertrac_rs._validation import as_float_array, finite, positive

__all__ = ["f1", "f2_published"]


def _alpha(alpha_s: ArrayLike) -> tuple[NDArray[np.float64], tuple[int, ...]]:
    a = as_float_array("alpha_s", alpha_s, ndim=None)
    return a.reshape(-1), (() if np.ndim(alpha_s) == 0 else a.shape)


def f1(alpha_s: ArrayLike, gamma: float) -> NDArray[np.float64]:
    """μ/μ_0 of the Amontons brush tire (n = 0) over the sliding ratio (Eq. 35).

    f₁(α_s) = 3γ [α_s − (2 − 1/γ) α_s² + (1 − 2/(3γ)) α_s³], with α_s = S_a/S*_aC up to
    full sliding (Eq. 30). f₁(0) = 0, f₁(1) = 1; maximum (4γ − 3)/(3 − 2/γ)² at
    α_s = γ/(3γ − 2) when γ > 1 (Eqs. 38, 40).

    Parameters
    ----------
    alpha_s : array_like
        Sliding ratios in [0, 1], any shape.
    gamma : float
        γ = μ_s/μ_0 > 0.

    Returns
    -------
    ndarray of float64, the shape of ``alpha_s``

    Raises
    ------
    InvalidDataError
        A sliding ratio outside [0, 1] or NaN.
    InvalidParameterError
        γ not finite and > 0.
    """
    g = positive("gamma", gamma)
    flat, shape = _alpha(alpha_s)
    return np.asarray(_core.tire_f1(flat, g)).reshape(shape)


def f2_published(alpha_s: ArrayLike, gamma: float, n: float) -> NDArray[np.float64]:
    """μ/μ_0 over the sliding ratio as the paper prints it for n ≠ 0 (Eqs. 41, 42).

    f₂(α_s; n) = 3γ (α_s(1 − α_s)² + 4^(1−n)/(2γ) [B(2 − n, 2 − n) − (1 − α_s)^(2−n)/(2 − n)
    ₂F₁(n − 1, 2 − n; 3 − n; 1 − α_s)]): the bracket is B(α_s; 2 − n, 2 − n), evaluated as
    such. Its stick term α_s(1 − α_s)² is the n = 0 form (it takes r_a = α_s), so for n > 0
    it is *not* the self-consistent μ(α_s) of :class:`BrushTire`; use it to reproduce the
    paper's figures 8 and 9. f₂(·; 0) = f₁, f₂(0; n) = 0, f₂(1; 1/3)/f₂(1; 0) = 1.1088.

    Parameters
    ----------
    alpha_s : array_like
        Sliding ratios in [0, 1], any shape.
    gamma : float
        γ = μ_s/μ_0 > 0.
    n : float
        Load exponent, 0 ≤ n < 1.

    Returns
    -------
    ndarray of float64, the shape of ``alpha_s``

    Raises
    ------
    InvalidDataError
        A sliding ratio outside [0, 1] or NaN.
    InvalidParameterError
        γ not finite and > 0; n outside [0, 1).
    """
    g = positive("gamma", gamma)
    nn = finite("n", n)
    if not 0.0 <= nn < 1.0:
        raise InvalidParameterError(f"n must be in [0, 1), got {nn}")
    flat, shape = _alpha(alpha_s)
    return np.asarray(_core.tire_f2_published(flat, g, nn)).reshape(shape)
