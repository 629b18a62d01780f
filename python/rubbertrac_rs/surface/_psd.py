"""One-sided power spectral density S(f) of profiles and scans (docs/model.md §1, Eq. 9)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidParameterError
from rubbertrac_rs._validation import CORE_LIMITS, as_profiles, positive_int, real

__all__ = ["PowerSpectrum", "power_spectrum"]

#: Defaults of :func:`power_spectrum`, read from the core (``rubbertrac_core::tolerances``):
#: the longest dropout run bridged (samples) and the largest bridged fraction.
PSD_MAX_GAP = int(CORE_LIMITS["psd_max_gap"])
PSD_MAX_BRIDGED_FRACTION = CORE_LIMITS["psd_max_bridged_fraction"]

_DETRENDS = {
    "none": "none",
    None: "none",
    False: "none",
    "mean": "mean",
    "constant": "mean",
    "linear": "linear",
}


@dataclass(frozen=True, eq=False)
class PowerSpectrum:
    """A one-sided PSD, Parseval-normalised: Σ S(f_m) Δf = variance.

    Attributes
    ----------
    f : ndarray of float64
        Frequencies in cycles per metre, 0 … 1/(2 dx), spacing ``df``.
    psd : ndarray of float64
        S(f) in m³ (heights in metres).
    method : str
        ``"periodogram"`` or ``"welch"``.
    window : str
        Taper of each segment.
    nperseg : int
        Samples per segment (the row length for a periodogram).
    n_segments : int
        Segments averaged (over all rows).
    n_skipped : int
        Welch segments skipped because they hold a dropout gap longer than ``max_gap``.
    n_bridged : int
        Dropout samples bridged by linear interpolation (spectrum only).
    dx : float
        Sampling step, metres.

    Notes
    -----
    SurfaceTopography's ``power_spectrum_from_profile`` returns C1D(q) over the angular
    wavenumber q = 2πf (rad/m); for the same data C1D(q) = S(f)/2.
    """

    f: NDArray[np.float64]
    psd: NDArray[np.float64]
    method: str
    window: str
    nperseg: int
    n_segments: int
    n_skipped: int
    n_bridged: int
    dx: float

    @property
    def df(self) -> float:
        """Frequency resolution Δf = 1/(nperseg·dx), cycles per metre."""
        return 1.0 / (self.nperseg * self.dx)

    @property
    def variance(self) -> float:
        """Σ S(f_m) Δf, m²: the variance of the detrended heights (exact for a boxcar
        periodogram, in expectation otherwise)."""
        return float(np.sum(self.psd) * self.df)

    def __repr__(self) -> str:
        return (
            f"PowerSpectrum({self.method}, {self.window}, {self.f.size} frequencies up to "
            f"{self.f[-1]:.4g} 1/m, {self.n_segments} segments)"
        )


def power_spectrum(
    z: ArrayLike,
    dx: float,
    *,
    method: Literal["periodogram", "welch"] = "periodogram",
    window: Literal["boxcar", "hann", "hamming", "blackman"] | None = None,
    detrend: Literal["none", "mean", "linear"] | None = "mean",
    nperseg: int | None = None,
    noverlap: int | None = None,
    max_gap: int = PSD_MAX_GAP,
    max_bridged_fraction: float = PSD_MAX_BRIDGED_FRACTION,
) -> PowerSpectrum:
    r"""One-sided PSD of a profile or of the rows of a scan, Parseval-normalised.

    For a segment of n heights with window w and DFT :math:`X_m`,

    .. math:: S(f_m) = c_m\,\frac{dx\,|X_m|^2}{\sum_i w_i^2}, \qquad f_m = \frac{m}{n\,dx},

    :math:`c_m = 2` except at f = 0 and the Nyquist frequency (1). With the boxcar window
    :math:`\sum_m S(f_m)\,\Delta f` is exactly the mean square of the detrended heights; other
    windows keep it in expectation. This is ``scipy.signal.welch(..., scaling="density")``
    with fs = 1/dx. The rows of a scan are profiles along the sliding direction; their
    segment spectra are averaged. The model that this spectrum is compared with is Eq. 9,
    S(f) = k (f/f_min)^(2D−7) above f_min = 1/ξ∥ (see :func:`fit_self_affine_psd`).

    **Dropouts.** An FFT needs every sample. Runs of at most ``max_gap`` NaN samples with finite
    heights on both sides are bridged by linear interpolation, for the spectrum only (the
    input is not modified); this removes power only at wavelengths shorter than about twice
    the gap. A periodogram refuses a profile — for a scan, the whole scan if any row — that
    still holds NaN (a longer gap, or a gap at
    either end); Welch skips the segments that hold one and reports how many. Either refuses
    when more than ``max_bridged_fraction`` of the samples would be interpolated.

    Parameters
    ----------
    z : array_like, shape (n,) or (rows, n)
        Heights in metres, NaN for dropouts.
    dx : float
        Sampling step in metres, > 0.
    method : {"periodogram", "welch"}
        One segment per row, or Welch's average over overlapping segments.
    window : {"boxcar", "hann", "hamming", "blackman"}, optional
        Segment taper (SciPy's periodic definitions). Default: boxcar for a periodogram, hann
        for Welch (SciPy's defaults).
    detrend : {"mean", "linear", "none"}
        Trend removed from each segment before windowing (``"constant"`` is accepted for
        ``"mean"``).
    nperseg : int, optional
        Welch segment length in samples, 2 … n; default min(256, n) (SciPy's).
    noverlap : int, optional
        Welch overlap in samples, < nperseg; default nperseg // 2.
    max_gap : int
        Longest run of NaN samples bridged, ≥ 0 (0 bridges nothing).
    max_bridged_fraction : float
        Largest fraction of bridged samples accepted, in [0, 1].

    Returns
    -------
    PowerSpectrum
        ``.f`` (cycles/m), ``.psd`` (m³) and the bookkeeping of segments and dropouts.

    Raises
    ------
    InvalidDataError
        Empty, ±inf, all-NaN or non-1-D/2-D ``z``.
    InvalidParameterError
        ``dx`` ≤ 0; unknown ``method``, ``window`` or ``detrend``; ``nperseg``/``noverlap`` out of
        range.
    InsufficientDataError
        A periodogram of a profile with an unbridgeable gap; no clean Welch segment; too many
        bridged samples.

    Examples
    --------
    >>> import numpy as np, rubbertrac_rs as rt
    >>> z = np.random.default_rng(0).normal(size=4096) * 1e-3
    >>> s = rt.power_spectrum(z, 1e-4, method="welch", nperseg=512)
    >>> bool(abs(s.variance / z.var() - 1) < 0.1)
    True
    """
    arr = as_profiles("z", z)
    dx = real("dx", dx)
    n = arr.shape[-1]
    if method not in ("periodogram", "welch"):
        raise InvalidParameterError(f"method must be 'periodogram' or 'welch', got {method!r}")
    if window is None:
        window = "boxcar" if method == "periodogram" else "hann"
    trend: Any = (
        _DETRENDS.get(detrend, detrend) if isinstance(detrend, str | bool | None) else detrend
    )
    gap = positive_int("max_gap", max_gap, minimum=0)
    frac = real("max_bridged_fraction", max_bridged_fraction)
    if method == "periodogram":
        if nperseg is not None or noverlap is not None:
            raise InvalidParameterError("nperseg and noverlap apply to method='welch' only")
        r = _core.psd_periodogram(arr, dx, window, trend, gap, frac)
        nps = n
    else:
        nps = min(256, n) if nperseg is None else positive_int("nperseg", nperseg, minimum=0)
        nov = nps // 2 if noverlap is None else positive_int("noverlap", noverlap, minimum=0)
        r = _core.psd_welch(arr, dx, nps, nov, window, trend, gap, frac)
    return PowerSpectrum(
        f=r.f,
        psd=r.psd,
        method=method,
        window=window,
        nperseg=nps,
        n_segments=r.segments,
        n_skipped=r.skipped,
        n_bridged=r.bridged,
        dx=dx,
    )
