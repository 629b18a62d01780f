"""Height distribution φ(z) and summit distribution φ_s(z) of a road track (docs/model.md §1)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidParameterError
from rubbertrac_rs._validation import as_profiles, finite, positive_int, real

__all__ = ["HeightStatistics", "Summits", "height_distribution", "summits"]


@dataclass(frozen=True, eq=False)
class HeightStatistics:
    """Statistics of the finite heights of a profile or scan: moments and φ(z).

    Heights are measured from the mean plane (the mean of all finite heights). ``density`` is
    the histogram estimate of φ in 1/m over ``edges`` in metres; the same φ normalised to unit
    variance (as the Greenwood–Williamson functions of docs/model.md §2 use it) is
    ``density * sigma`` over ``edges / sigma``, and its samples are :attr:`samples`.

    Attributes
    ----------
    count : int
        Number of finite heights N.
    mean : float
        Mean plane z̄, metres (in the coordinates of the input).
    sigma : float
        rms height σ = √(Σ (z − z̄)² / N), metres (population, ddof = 0).
    skewness : float
        m₃ / σ³ (biased estimator, ``scipy.stats.skew``'s default); > 0 when high peaks form the
        long tail, < 0 for a worn ("blunt") track, steep on its top side.
    kurtosis : float
        **Pearson** kurtosis m₄ / σ⁴: 3 for a Gaussian (see :attr:`excess_kurtosis`).
    edges : ndarray of float64, shape (bins + 1,)
        Bin edges in metres from the mean plane.
    density : ndarray of float64, shape (bins,)
        Probability density per bin, 1/m: ``sum(density * diff(edges)) == 1``.
    counts : ndarray of int64, shape (bins,)
        Heights per bin (the last bin includes its right edge, as in ``numpy.histogram``).
    outside : int
        Finite heights outside an explicit ``range`` (not counted in the density).
    samples : ndarray of float64, shape (count,)
        The finite heights, mean removed and divided by σ: samples of φ with zero mean and unit
        variance, in the order of the input (row after row), as an empirical φ for docs/model.md §2.
    """

    count: int
    mean: float
    sigma: float
    skewness: float
    kurtosis: float
    edges: NDArray[np.float64]
    density: NDArray[np.float64]
    counts: NDArray[np.int64]
    outside: int
    samples: NDArray[np.float64]

    @property
    def excess_kurtosis(self) -> float:
        """Excess kurtosis, kurtosis − 3 (0 for a Gaussian; ``scipy.stats.kurtosis``'s default)."""
        return self.kurtosis - 3.0

    @property
    def centers(self) -> NDArray[np.float64]:
        """Bin centres in metres from the mean plane."""
        return 0.5 * (self.edges[1:] + self.edges[:-1])

    def __repr__(self) -> str:
        return (
            f"HeightStatistics(N={self.count}, sigma={self.sigma:.4g} m, "
            f"skewness={self.skewness:.4g}, kurtosis={self.kurtosis:.4g}, bins={self.density.size})"
        )


def height_distribution(
    z: ArrayLike, *, bins: int = 100, range: tuple[float, float] | None = None
) -> HeightStatistics:
    r"""Height distribution φ(z) of a profile or scan: σ, skewness, kurtosis and density.

    docs/model.md §1, *Height distribution*: the statistics of the mean-removed finite heights
    (NaN marks a dropout and is left out; the rows of a scan are pooled), with
    :math:`m_k = \frac{1}{N}\sum_i (z_i - \bar z)^k`,

    .. math:: \sigma = \sqrt{m_2}, \quad \gamma_1 = m_3/m_2^{3/2}, \quad \beta_2 = m_4/m_2^2

    (:math:`\beta_2` is Pearson's kurtosis, 3 for a Gaussian). The moments are computed in two
    parallel passes (mean, then the sums of centred powers), stable for heights with a large
    offset. The density is a histogram of ``bins`` equal bins, with NumPy's bin rule.

    Parameters
    ----------
    z : array_like, shape (n,) or (rows, n)
        Heights in metres; NaN for dropouts; ±inf refused.
    bins : int
        Number of equal histogram bins, 1 to 2²⁶.
    range : (float, float), optional
        Histogram range in metres **from the mean plane** (lo < hi, finite); heights outside
        are counted in ``.outside`` and left out of the density (which then integrates to 1
        over the range). Default: the smallest to the largest height.

    Returns
    -------
    HeightStatistics
        ``.sigma``, ``.skewness``, ``.kurtosis`` (Pearson), ``.density``, ``.edges``,
        ``.samples`` (normalised heights), ...

    Raises
    ------
    InvalidDataError
        Empty, not 1-D/2-D, non-numeric, ±inf or all-NaN ``z``.
    InvalidParameterError
        ``bins`` not an integer ≥ 1; ``range`` not a finite (lo, hi) with lo < hi.
    InsufficientDataError
        Fewer than 2 finite heights; a constant profile (σ = 0: skewness undefined); no height
        inside ``range``.

    Examples
    --------
    >>> import numpy as np, rubbertrac_rs as rt
    >>> h = rt.height_distribution(np.array([0.0, 1.0, 2.0, np.nan, 5.0]) * 1e-3, bins=5)
    >>> round(h.sigma * 1e3, 6), h.count
    (1.870829, 4)
    """
    arr = as_profiles("z", z)
    nbins = positive_int("bins", bins)
    m = _core.height_moments(arr)
    raw_range = None
    if range is not None:
        lo, hi = _range_pair(range)
        raw_range = (lo + m.mean, hi + m.mean)
    h = _core.height_histogram(arr, nbins, raw_range)
    flat = arr.ravel()
    samples = (flat[np.isfinite(flat)] - m.mean) / m.sigma
    edges = h.edges - m.mean
    for a in (edges, h.density, samples):
        a.flags.writeable = False
    return HeightStatistics(
        count=m.count,
        mean=m.mean,
        sigma=m.sigma,
        skewness=m.skewness,
        kurtosis=m.kurtosis,
        edges=edges,
        density=h.density,
        counts=h.counts.astype(np.int64),
        outside=h.outside,
        samples=samples,
    )


def _range_pair(value: Any) -> tuple[float, float]:
    try:
        lo, hi = value
    except (TypeError, ValueError):
        raise InvalidParameterError(f"range must be a pair (lo, hi), got {value!r}") from None
    lo, hi = finite("range[0]", lo), finite("range[1]", hi)
    if not lo < hi:
        raise InvalidParameterError(f"range must have lo < hi, got ({lo}, {hi})")
    return lo, hi


@dataclass(frozen=True, eq=False)
class Summits:
    """Summits on the largest roughness scale and the affine map φ → φ_s (docs/model.md §1).

    Attributes
    ----------
    heights : ndarray of float64
        Summit heights h_j in metres from the mean plane (one per window that had enough
        finite points), row after row.
    scale : float
        s = std(h) / σ (dimensionless, ddof = 0).
    shift : float
        z_0 = mean(h), metres above the mean plane.
    sigma : float
        rms height σ of all finite heights, metres.
    mean_plane : float
        The mean plane z̄ of the input, metres.
    window : float
        Window length actually used, ``window_samples * dx`` (metres).
    window_samples : int
        Window length w in samples, ``round(window / dx)``.
    windows : int
        Complete windows examined (all rows); the incomplete window at a row's end is dropped.
    skipped : int
        Windows with fewer than 50 % finite samples, which give no summit.
    """

    heights: NDArray[np.float64]
    scale: float
    shift: float
    sigma: float
    mean_plane: float
    window: float
    window_samples: int
    windows: int
    skipped: int

    @property
    def count(self) -> int:
        """Number of summits."""
        return int(self.heights.size)

    @property
    def sigma_s(self) -> float:
        """rms of the summit heights, s σ (metres); docs/model.md §3's σ_s is this divided by ξ⊥."""
        return self.scale * self.sigma

    def __repr__(self) -> str:
        return (
            f"Summits({self.count} of {self.windows} windows of {self.window:.4g} m, "
            f"s={self.scale:.4g}, z0={self.shift:.4g} m)"
        )


def summits(z: ArrayLike, dx: float, window: float) -> Summits:
    r"""Summits: maxima of z over consecutive windows, and the affine parameters s, z_0.

    docs/model.md §1, *Summit distribution* **[reading]**: the summits are the maxima of z over
    consecutive, non-overlapping windows of length ``window`` (ξ∥ in the model) along each row;
    the summit distribution is the affine image of φ,

    .. math:: \phi_s(z) = \phi\big((z - z_0)/s\big)/s, \qquad
              s = \mathrm{std}(h)/\sigma, \quad z_0 = \mathrm{mean}(h),

    with the summit heights h in metres from the mean plane (the mean of all finite heights)
    and σ the rms height.

    Rules: the window has w = round(window/dx) ≥ 2 samples; windows start at each row's first
    sample and the incomplete window at the row's end is dropped; NaN are ignored inside a
    window, but a window with fewer than 50 % finite samples gives no summit (counted in
    ``.skipped``). Detrend first: a tilt inflates σ and biases the summits.

    Parameters
    ----------
    z : array_like, shape (n,) or (rows, n)
        Heights in metres; NaN for dropouts; ±inf refused.
    dx : float
        Sampling step in metres, > 0.
    window : float
        Window length in metres (ξ∥), between 2·dx and the profile length n·dx (after rounding
        to whole samples).

    Returns
    -------
    Summits
        ``.heights`` (m), ``.scale`` (s), ``.shift`` (z_0, m), ``.count``, ``.window`` (m).

    Raises
    ------
    InvalidDataError
        Empty, not 1-D/2-D, ±inf or all-NaN ``z``.
    InvalidParameterError
        ``dx`` or ``window`` not finite and > 0; a window of fewer than 2 samples or longer than
        a profile.
    InsufficientDataError
        A constant profile (σ = 0); fewer than 2 summits; all summits equal (s = 0).

    Examples
    --------
    >>> import numpy as np, rubbertrac_rs as rt
    >>> z = np.sin(np.arange(1000) * 0.05) * 1e-3
    >>> s = rt.summits(z, 1e-4, 0.01)
    >>> s.count, s.window_samples
    (10, 100)
    """
    r = _core.summits(as_profiles("z", z), real("dx", dx), real("window", window))
    r.heights.flags.writeable = False
    return Summits(
        heights=r.heights,
        scale=r.scale,
        shift=r.shift,
        sigma=r.sigma,
        mean_plane=r.mean_plane,
        window=r.window_samples * float(dx),
        window_samples=r.window_samples,
        windows=r.windows,
        skipped=r.skipped,
    )
