"""Height-difference correlation C_z(λ), Eq. 7 of Heinrich & Klüppel (2008)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidParameterError
from rubbertrac_rs._validation import as_float_array, as_profiles, positive, positive_int

__all__ = ["HeightDifferenceCorrelation", "height_difference_correlation"]


@dataclass(frozen=True, eq=False)
class HeightDifferenceCorrelation:
    """C_z(λ) of a profile or a scan (Eq. 7).

    Attributes
    ----------
    lag : ndarray of float64
        Lags λ in metres (multiples of ``dx``), increasing.
    cz : ndarray of float64
        C_z(λ) = <(z(x + λ) − z(x))²> in m², averaged over the ``count`` pairs with both ends
        finite; NaN where ``count`` is 0.
    count : ndarray of int64
        Number of pairs N_k behind each value (pooled over the rows of a scan).
    dx : float
        Sampling step of the profile, metres.
    """

    lag: NDArray[np.float64]
    cz: NDArray[np.float64]
    count: NDArray[np.int64]
    dx: float

    def __len__(self) -> int:
        return int(self.lag.size)

    def __repr__(self) -> str:
        return (
            f"HeightDifferenceCorrelation({self.lag.size} lags, "
            f"{self.lag[0]:.4g}..{self.lag[-1]:.4g} m, dx={self.dx:.4g} m)"
        )


def height_difference_correlation(
    z: ArrayLike,
    dx: float,
    *,
    max_lag: float | None = None,
    lags: ArrayLike | Literal["log"] | None = None,
    n_lags: int = 64,
) -> HeightDifferenceCorrelation:
    r"""Height-difference correlation of a profile or scan, Eq. 7.

    .. math:: C_z(k\,dx) = \frac{1}{N_k} \sum_i (z_{i+k} - z_i)^2

    over the :math:`N_k` pairs whose two heights are finite. NaN marks a dropout and removes
    only the pairs it belongs to. For a 2-D scan the rows are profiles along the sliding
    direction, and the sums and pair counts of all rows are pooled before the division
    (docs/model.md §1), so ``count`` is the total number of pairs.

    All lags are computed exactly (to rounding) in O(N log N) by zero-padded FFT correlations
    (padded to a 7-smooth length); a few requested lags are summed directly when that is cheaper.

    Parameters
    ----------
    z : array_like, shape (n,) or (rows, n)
        Heights in metres; NaN for dropouts; ±inf is refused.
    dx : float
        Sampling step in metres, > 0.
    max_lag : float, optional
        Largest lag in metres (rounded down to a multiple of ``dx``); default: all lags up to
        (n − 1)·dx. With ``lags="log"`` the log-spaced lags end here.
    lags : array_like or "log", optional
        Lags in metres at which to evaluate C_z instead of every lag. Each is rounded to the
        nearest multiple of ``dx`` (duplicates after rounding are merged; ``.lag`` reports the
        lags used). ``"log"`` chooses ``n_lags`` log-spaced lags from ``dx`` to ``max_lag``.
    n_lags : int
        Number of log-spaced lags requested with ``lags="log"`` (fewer may result after
        rounding to whole samples at small lags; n_lags ≥ the number of lags gives them all).

    Returns
    -------
    HeightDifferenceCorrelation
        ``.lag`` (m), ``.cz`` (m²), ``.count`` (pairs).

    Raises
    ------
    InvalidDataError
        Empty, non-1-D/2-D, ±inf or all-NaN ``z``; non-numeric data.
    InvalidParameterError
        ``dx`` not finite and > 0; lags or ``max_lag`` outside [dx, (n − 1)·dx].
    InsufficientDataError
        Fewer than 2 points per profile, or no pair of finite heights at any lag.

    Examples
    --------
    >>> import numpy as np, rubbertrac_rs as rt
    >>> z = np.array([0.0, 1.0, np.nan, 3.0, 2.0]) * 1e-3
    >>> h = rt.height_difference_correlation(z, 1e-4)
    >>> h.count.tolist()
    [2, 1, 2, 1]
    """
    arr = as_profiles("z", z)
    dx = positive("dx", dx)
    n = arr.shape[-1]
    if n < 2:
        raise _core.InsufficientDataError(
            f"z: a profile needs at least 2 points for a height difference, got {n}"
        )
    k_max = n - 1
    if max_lag is not None:
        ml = positive("max_lag", max_lag)
        ratio = ml / dx * (1 + 1e-12)
        k_max = int(np.floor(ratio)) if ratio < n else n  # an overflowing ratio is out of range
        if k_max < 1 or k_max > n - 1:
            raise InvalidParameterError(
                f"max_lag must lie in [dx, (n - 1)·dx] = [{dx:.6g}, {(n - 1) * dx:.6g}] m, got {ml}"
            )

    if lags is None:
        h = _core.hdc_all(arr, k_max)
        lag = np.arange(1, k_max + 1, dtype=np.float64)
    else:
        ks = _lag_samples(lags, dx, k_max, n, positive_int("n_lags", n_lags))
        h = _core.hdc_at(arr, ks)
        assert h.lags is not None  # listed lags come back listed
        lag = h.lags.astype(np.float64)
    lag *= dx  # in place: a long profile's lag array is as large as the input
    return HeightDifferenceCorrelation(lag=lag, cz=h.cz, count=h.count, dx=dx)


def _lag_samples(lags: Any, dx: float, k_max: int, n: int, n_lags: int) -> NDArray[np.int64]:
    """Requested lags (metres, or "log") as unique increasing sample counts in [1, n − 1]."""
    if isinstance(lags, str):
        if lags != "log":
            raise InvalidParameterError(
                f"lags must be an array of lags in metres or 'log', got {lags!r}"
            )
        if n_lags >= k_max:  # only k_max distinct lags exist: asking for more means all of them
            return np.arange(1, k_max + 1, dtype=np.int64)
        return np.unique(np.rint(np.geomspace(1.0, float(k_max), n_lags)).astype(np.int64))
    lam = as_float_array("lags", lags, ndim=(0, 1)).ravel()
    if not np.all(np.isfinite(lam)):
        raise InvalidParameterError(f"lags must be finite, got {lam[~np.isfinite(lam)][0]}")
    ks = np.rint(lam / dx).astype(np.int64)
    bad = (ks < 1) | (ks > n - 1)
    if bad.any():
        raise InvalidParameterError(
            f"lags must lie in [dx, (n - 1)·dx] = [{dx:.6g}, {(n - 1) * dx:.6g}] m, "
            f"got {lam[bad][0]}"
        )
    return np.unique(ks)
