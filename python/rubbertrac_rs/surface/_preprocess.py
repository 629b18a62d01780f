"""Preprocessing of measured road profiles: detrending and spike removal (docs/model.md §1)."""

from __future__ import annotations

import numbers
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidParameterError
from rubbertrac_rs._validation import CORE_LIMITS, as_profiles, positive_int, real

__all__ = ["Despiked", "despike", "detrend"]

#: Defaults of :func:`despike`, read from the core (``rubbertrac_core::tolerances``).
DESPIKE_WINDOW = int(CORE_LIMITS["despike_window"])
DESPIKE_THRESHOLD = CORE_LIMITS["despike_threshold"]
DESPIKE_FLOOR = CORE_LIMITS["despike_floor"]
DESPIKE_MAX_PASSES = int(CORE_LIMITS["despike_max_passes"])


def detrend(
    z: ArrayLike,
    kind: Literal["mean", "linear", "polynomial", "plane"] = "linear",
    *,
    degree: int | None = None,
) -> NDArray[np.float64]:
    r"""Heights with a trend removed, row by row, on the finite points only.

    Each row (profile) has its least-squares mean, line or polynomial of degree p through its
    finite heights subtracted; NaN (dropouts) stay NaN and take no part in the fit. The fit
    maps the sample index onto t ∈ [−1, 1] and uses the Legendre basis P_0 … P_p, whose Gram
    matrix is well conditioned (solved by Cholesky), so degrees up to 32 are exact to rounding.
    ``kind="plane"`` subtracts one least-squares plane a + b·u + c·v from a whole 2-D scan
    instead (u along the rows, v across them).

    The trend is a preprocessing step, not physics: docs/model.md §1's statistics assume heights
    about a mean plane; a tilt or curvature of the scan would inflate σ and C_z at large lags.

    Parameters
    ----------
    z : array_like, shape (n,) or (rows, n)
        Heights in metres; NaN for dropouts; ±inf refused.
    kind : {"linear", "mean", "polynomial", "plane"}
        The trend: each row's mean, line (degree 1), polynomial of ``degree``, or one plane
        through a 2-D scan.
    degree : int, optional
        Polynomial degree for ``kind="polynomial"`` (required there, 0 ≤ degree < n and ≤ 32);
        not accepted with the other kinds.

    Returns
    -------
    ndarray of float64, same shape as ``z``
        The residual heights (each row of mean zero for the row-wise kinds).

    Raises
    ------
    InvalidDataError
        Empty, not 1-D/2-D, ±inf or all-NaN ``z``; ``kind="plane"`` on a 1-D profile or a scan of
        fewer than 2 rows or columns.
    InvalidParameterError
        Unknown ``kind``; ``degree`` missing, negative, ≥ n or > 32, or given with a kind other
        than "polynomial".
    InsufficientDataError
        A row with some, but no more than ``degree`` finite heights (for "linear": a row with
        a single finite height, or rows of a single point). A row of only dropouts stays NaN.

    Examples
    --------
    >>> import numpy as np, rubbertrac_rs as rt
    >>> x = np.arange(6.0)
    >>> z = 2.0 + 0.5 * x + np.array([0, 1, 0, -1, 0, 0]) * 1e-3
    >>> z[2] = np.nan
    >>> r = rt.detrend(z)
    >>> bool(np.isnan(r[2])), bool(np.abs(np.nanmean(r)) < 1e-15)
    (True, True)
    """
    arr = as_profiles("z", z)
    if kind not in ("mean", "linear", "polynomial", "plane"):
        raise InvalidParameterError(
            f"kind must be 'mean', 'linear', 'polynomial' or 'plane', got {kind!r}"
        )
    if kind == "polynomial":
        if degree is None:
            raise InvalidParameterError("degree is required with kind='polynomial'")
        p = positive_int("degree", degree, minimum=0)
        if p >= arr.shape[-1]:
            raise InvalidParameterError(
                f"degree must be less than the {arr.shape[-1]} points per profile, got {p}"
            )
    elif degree is not None:
        raise InvalidParameterError(
            f"degree is only used with kind='polynomial', got degree={degree!r} with kind={kind!r}"
        )
    else:
        p = 1 if kind == "linear" else 0
    if kind == "linear" and arr.shape[-1] < 2:
        raise _core.InsufficientDataError(
            f"z: kind='linear' needs at least 2 finite heights per row, got rows of "
            f"{arr.shape[-1]} point (shape {arr.shape}); use kind='mean'"
        )
    if kind == "plane" and arr.ndim != 2:
        raise _core.InvalidDataError(
            f"z: kind='plane' needs a 2-D scan, got an array of shape {arr.shape}"
        )
    core_kind = "polynomial" if kind == "linear" else kind
    out = _core.detrend(arr, core_kind, p)
    return out.reshape(arr.shape)


def _any_int(name: str, value: object) -> int:
    """A non-negative integer of any size (the core checks the domain): :func:`despike` clips
    its window and passes to the profile, so a huge value means "the whole profile"."""
    if isinstance(value, numbers.Integral) and not isinstance(value, bool) and int(value) > 2**62:
        return int(value)
    return positive_int(name, value, minimum=0)


@dataclass(frozen=True, eq=False)
class Despiked:
    """Heights after :func:`despike`.

    Attributes
    ----------
    z : ndarray of float64
        The heights with every spike set to NaN (same shape as the input; dropouts stay NaN).
    mask : ndarray of bool
        ``True`` where a finite height was removed as a spike.
    removed : int
        Number of heights removed.
    passes : int
        Passes of the filter run (the largest over the rows).
    window, threshold, floor : int, float, float
        The options used.
    """

    z: NDArray[np.float64]
    mask: NDArray[np.bool_]
    removed: int
    passes: int
    window: int
    threshold: float
    floor: float

    @property
    def fraction(self) -> float:
        """Fraction of the finite input heights that were removed."""
        kept = int(np.count_nonzero(np.isfinite(self.z)))
        total = kept + self.removed
        return self.removed / total if total else 0.0

    @property
    def indices(self) -> tuple[NDArray[np.intp], ...]:
        """Indices of the removed heights (as ``numpy.nonzero`` of :attr:`mask`)."""
        return tuple(np.nonzero(self.mask))

    def __repr__(self) -> str:
        return (
            f"Despiked(removed={self.removed} ({100 * self.fraction:.3g} %), "
            f"passes={self.passes}, window={self.window}, threshold={self.threshold})"
        )


def despike(
    z: ArrayLike,
    *,
    window: int = DESPIKE_WINDOW,
    threshold: float = DESPIKE_THRESHOLD,
    floor: float = DESPIKE_FLOOR,
    max_passes: int = DESPIKE_MAX_PASSES,
) -> Despiked:
    r"""Removes spikes (isolated outliers and short out-of-range plateaus) by a Hampel filter.

    Laser triangulation returns outliers tens of millimetres high, alone or as plateaus of
    tens of samples at the sensor's range limit; a handful of them dominates C_z (Eq. 7) at
    small lags. Per row, on the sequence of **finite** heights (dropouts are skipped, so a spike
    beside a dropout is judged against the finite points beyond it):

    .. math::

        |z_i - m_i| > k \cdot \max\big(\min(\hat s_i,\ c S),\ f S\big)

    marks z_i as a spike, where m_i and :math:`\hat s_i = 1.4826\,\mathrm{MAD}` are the median
    and robust scale of the ``window`` finite samples centred on i (shifted inwards at a row's
    ends), S = 1.4826·median|z − median(z)| is the row's robust σ (1.2533·mean|z − median| if
    that MAD is 0), k = ``threshold``, f = ``floor`` and c = 2. The floor keeps flat stretches
    from flagging their noise; the cap c S keeps a cluster of spikes, which inflates its own
    windows' MAD, from hiding itself. The filter is re-run on the kept points (S fixed; only the
    points within ``window`` of a removal are re-examined) until a pass removes nothing, at most
    ``max_passes`` times. A plateau of L spiky samples is found when ``window`` > 2L finite
    samples; a longer one is taken for road.

    Spikes become NaN — new dropouts — and are never interpolated.

    Defaults: ``window=401`` finite samples (15 mm at CAPTIF's 0.0375 mm; its out-of-range
    plateaus span up to ~170 finite samples), ``threshold=6``, ``floor=0.5``,
    ``max_passes=5``: a point is a spike when it stands more than 3 to 12 robust σ of the road
    from its local median (6 on a homogeneous road, where ŝ ≈ S), so an uncorrelated Gaussian
    profile loses ~2 points in 10⁹. On the CAPTIF profiles the defaults remove 131 (0.28 %)
    and 330 (0.71 %) points, every out-of-range point among them, and divide C_z(dx) by 15
    and 9. Limitation: beside a stretch far smoother than the rest (a roughness ratio of
    10 and more), the windows take the smooth stretch's median and MAD, and the roughest points
    next to it can be flagged. Apply before :func:`detrend` (spikes bias least squares), or
    after a first detrend when a strong tilt would inflate S (as :meth:`Track.from_scan` does).

    Parameters
    ----------
    z : array_like, shape (n,) or (rows, n)
        Heights in metres; NaN for dropouts; ±inf refused.
    window : int
        Window length in finite samples, odd, ≥ 3 (clipped to a row's finite count).
    threshold : float
        k, in robust standard deviations, > 0.
    floor : float
        f, the local scale's floor as a fraction of the row's robust σ, in [0, 1].
    max_passes : int
        Maximum number of passes, ≥ 1.

    Returns
    -------
    Despiked
        ``.z`` (spikes → NaN), ``.removed`` (count), ``.mask``, ``.passes``.

    Raises
    ------
    InvalidDataError
        Empty, not 1-D/2-D, ±inf or all-NaN ``z``.
    InvalidParameterError
        ``window`` even or < 3; ``threshold`` not finite and > 0; ``floor`` outside [0, 1];
        ``max_passes`` < 1.
    InsufficientDataError
        Rows of fewer than 3 points (no window fits). A row with fewer than 3 *finite*
        heights among more points is returned unchanged.

    Examples
    --------
    >>> import numpy as np, rubbertrac_rs as rt
    >>> z = np.sin(np.arange(2000) * 0.01) * 1e-3
    >>> z[700] = 0.045
    >>> d = rt.despike(z)
    >>> d.removed, int(np.flatnonzero(d.mask)[0])
    (1, 700)
    """
    arr = as_profiles("z", z)
    w = _any_int("window", window)
    k, f = real("threshold", threshold), real("floor", floor)
    # Any Python int is accepted: the core clips the window to a row's finite count and stops
    # after at most one pass per sample, so larger values are clipped to fit its integers.
    passes = min(_any_int("max_passes", max_passes), arr.size)
    r = _core.despike(arr, min(w, 2**62 + 1), k, f, passes)
    return Despiked(
        z=r.z.reshape(arr.shape),
        mask=r.mask.reshape(arr.shape),
        removed=r.removed,
        passes=r.passes,
        window=w,
        threshold=k,
        floor=f,
    )
