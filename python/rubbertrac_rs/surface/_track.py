"""A road track as the friction model sees it (docs/model.md §1 and §3): descriptors, φ, φ_s."""

from __future__ import annotations

import math
import os
import re
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InsufficientDataError, InvalidDataError, InvalidParameterError
from rubbertrac_rs._immutable import Immutable
from rubbertrac_rs._readings import FRICTION_DESCRIPTORS, SUMMIT_WINDOW_DESCRIPTORS
from rubbertrac_rs._validation import (
    as_float_array,
    as_profiles,
    finite,
    positive,
    positive_int,
    real,
)
from rubbertrac_rs.surface._distribution import (
    HeightStatistics,
    Summits,
    height_distribution,
    summits,
)
from rubbertrac_rs.surface._hdc import height_difference_correlation
from rubbertrac_rs.surface._preprocess import Despiked, despike, detrend

if TYPE_CHECKING:
    from rubbertrac_rs.surface._fit import SelfAffine

__all__ = ["Track"]

#: Summit scale s of a track known only by its descriptors: φ_s = φ (no summit correction).
DEFAULT_SUMMIT_SCALE = 1.0
#: Summit shift z_0 (m) of a track known only by its descriptors.
DEFAULT_SUMMIT_SHIFT = 0.0

_DETREND_KINDS = ("mean", "linear", "polynomial", "plane")


class Track(Immutable):
    r"""A road track for the friction model: (D, ξ⊥, ξ∥, φ, φ_s, s, z_0) of docs/model.md §3.

    Build one from measured heights with :meth:`from_scan` (everything measured), or from
    known descriptors with the constructor.

    **Which descriptors [reading]** (docs/model.md §1): Eqs. 11–17 consume the track's
    *spectrum*, so the friction chain should get the spectrum-consistent set — the
    descriptors whose Eq. 9 spectrum reproduces the measured one (``model="eq9"``).
    :meth:`from_scan` fits that set by default and keeps the Eq. 8 corner fit (the paper's
    way to report a track, Fig. 3) beside it as :attr:`paper_descriptors`. The constructor
    defaults to ``model="eq8"`` because published descriptors (e.g. the paper's blunt
    asphalt, 2.35, 1.18 mm, 4.2 mm) are Eq. 8 fits; fed to Eq. 11 they overstate the
    spectrum (about 19× at 1 mm on the blunt asphalt, whose Eq. 9 set is 2.22, 0.78 mm,
    14.3 mm) and narrow the excitation windows by about two decades.
    :attr:`descriptor_model` says which set a track carries.

    Parameters
    ----------
    D : float
        Fractal dimension, 2 < D < 3.
    xi_perp : float
        Vertical cut-off length ξ⊥ in metres, > 0 (the plateau of C_z is ξ⊥² = 2σ²).
    xi_par : float
        Horizontal cut-off length ξ∥ in metres, > 0.
    heights : array_like, optional
        Samples of the height distribution φ, in any unit (NaN ignored): they are centred and
        divided by their rms, so only their *shape* is kept; the scale is σ = ξ⊥/√2 (Eq. 8;
        see ``model``). Default None: a Gaussian φ.
    summit_scale : float
        s of the summit distribution φ_s(z) = φ((z − z_0)/s)/s, finite and > 0. Without a
        profile docs/model.md §1 makes s and z_0 inputs: the defaults s = 1, z_0 = 0 put the
        summits on the height distribution itself (measured tracks give s ≈ 0.7–0.9 and
        z_0 ≈ 0.5 σ); pass measured values where you have them.
    summit_shift : float
        z_0 in metres above the mean plane, finite.
    model : {"eq8", "eq9"}
        The C_z model the descriptors belong to (see :func:`~rubbertrac_rs.fit_self_affine`):
        ``"eq8"`` (default: published descriptors are Eq. 8 fits) or ``"eq9"`` (the
        spectrum-consistent set the friction chain should take). It sets σ from the plateau,
        ξ⊥/√2 for Eq. 8 and ξ⊥ √(3.5 − D) for Eq. 9 (σ² = ∫S df).

    Attributes
    ----------
    D, xi_perp, xi_par : float
        The self-affine descriptors (m for the lengths).
    descriptors : SelfAffine
        The same as a :class:`~rubbertrac_rs.SelfAffine` (the fit itself, with its errors and
        lag range, for a track from a scan).
    descriptor_model : str
        ``"eq8"`` or ``"eq9"``: which descriptor set the track carries (and the friction
        model uses).
    paper_descriptors : SelfAffine or None
        For a track from a scan, the Eq. 8 corner fit of the same C_z (the paper's Fig. 3
        descriptors, for reporting); None for a track built from descriptors.
    sigma : float
        rms height σ (m) used with φ: ξ⊥/√2 for a track built from descriptors; for a track
        from a scan, the **measured** rms of the heights (which also sets the normalised gap
        t = d/σ). The two differ when the fitted plateau is not exactly 2σ²: see
        :attr:`sigma_descriptors`.
    sigma_descriptors : float
        The rms height implied by the descriptors (m): ξ⊥/√2 for Eq. 8's plateau, ξ⊥ √(3.5 − D)
        for Eq. 9.
    heights : ndarray of float64 or None
        Samples of φ with zero mean and unit variance (read-only), or None for a Gaussian φ.
    skewness, kurtosis : float
        Of φ (Pearson kurtosis: 3 for a Gaussian, whose skewness is 0).
    summit_scale : float
        s (dimensionless).
    summit_shift : float
        z_0 (m above the mean plane).
    summit_sigma_s : float
        σ_s = s σ/ξ⊥ (dimensionless), the summit rms height over ξ⊥ (docs/model.md §3 [reading]).
    dx : float or None
        Sampling step of the scan (m), or None.
    height_statistics : HeightStatistics or None
        The measured φ (:func:`height_distribution` of the cleaned heights), or None.
    summit_statistics : Summits or None
        The measured summits (windows of ξ∥), or None.
    despiked : Despiked or None
        What spike removal did to the scan, or None.

    Notes
    -----
    **Default s and z_0.** Without a profile, s = 1 and z_0 = 0: φ_s = φ, no summit
    correction. The maximum of a self-affine profile over a window of ξ∥ is not a function of
    (D, ξ⊥, ξ∥) alone: it grows as the sampling step shrinks (more small-scale peaks per
    window) and depends on how C_z bends into its plateau, so any "Gaussian" s and z_0 would
    need an invented resolution. The identity is the neutral choice; pass measured values, or
    use :meth:`from_scan`. For scale: on the two CAPTIF profiles (0.037 mm steps, fitted
    ξ∥ ≈ 6 mm) the summits over windows of ξ∥ give s = 0.92 and 0.76, z_0 = 0.50σ and 0.56σ.

    Examples
    --------
    >>> import rubbertrac_rs as rt
    >>> t = rt.Track(2.35, 1.18e-3, 4.2e-3)          # the paper's blunt asphalt, Gaussian φ
    >>> round(t.sigma / 1.18e-3, 6), t.heights is None, t.summit_scale
    (0.707107, True, 1.0)
    """

    D: float
    xi_perp: float
    xi_par: float
    sigma: float
    sigma_descriptors: float
    heights: NDArray[np.float64] | None
    skewness: float
    kurtosis: float
    summit_scale: float
    summit_shift: float
    dx: float | None
    height_statistics: HeightStatistics | None
    summit_statistics: Summits | None
    despiked: Despiked | None
    paper_descriptors: SelfAffine | None
    _descriptors: SelfAffine | None

    def __init__(
        self,
        D: float,
        xi_perp: float,
        xi_par: float,
        *,
        heights: ArrayLike | None = None,
        summit_scale: float = DEFAULT_SUMMIT_SCALE,
        summit_shift: float = DEFAULT_SUMMIT_SHIFT,
        model: Literal["eq8", "eq9"] = "eq8",
    ) -> None:
        from rubbertrac_rs.surface._fit import SelfAffine

        # the core checks the descriptors' domain
        given = SelfAffine.from_descriptors(D, xi_perp, xi_par, model=model)
        if heights is None:
            samples, skew, kurt = None, 0.0, 3.0
        else:
            samples, skew, kurt = _normalised(heights)
        self._fill(
            D=given.D,
            xi_perp=given.xi_perp,
            xi_par=given.xi_par,
            sigma=given.sigma,
            heights=samples,
            skewness=skew,
            kurtosis=kurt,
            summit_scale=positive("summit_scale", summit_scale),
            summit_shift=finite("summit_shift", summit_shift),
            descriptors=given,
            dx=None,
            height_statistics=None,
            summit_statistics=None,
            despiked=None,
            paper_descriptors=None,
        )

    def _fill(self, *, descriptors: SelfAffine, **fields: Any) -> None:
        self._set(**fields, _descriptors=descriptors, sigma_descriptors=descriptors.sigma)
        self._seal()

    @property
    def descriptors(self) -> SelfAffine:
        """The descriptors as a :class:`~rubbertrac_rs.SelfAffine` (the fit, from a scan)."""
        if self._descriptors is None:
            from rubbertrac_rs.surface._fit import SelfAffine

            given = SelfAffine.from_descriptors(self.D, self.xi_perp, self.xi_par)
            self._set(_descriptors=given)
            return given
        return self._descriptors

    @property
    def descriptor_model(self) -> str:
        """``"eq8"`` or ``"eq9"``: the C_z model of the descriptors this track carries."""
        return self.descriptors.model

    @property
    def summit_sigma_s(self) -> float:
        """σ_s = s σ/ξ⊥ (dimensionless; docs/model.md §3 [reading])."""
        return self.summit_scale * self.sigma / self.xi_perp

    @property
    def is_gaussian(self) -> bool:
        """True when φ is Gaussian (no height samples)."""
        return self.heights is None

    @classmethod
    def from_scan(
        cls,
        scan: Any,
        dx: float | None = None,
        *,
        despike: bool | Mapping[str, Any] = True,
        detrend: Literal["mean", "linear", "polynomial", "plane"] | None = "linear",
        degree: int | None = None,
        lag_range: tuple[float, float] | None = None,
        model: Literal["eq8", "eq9"] = FRICTION_DESCRIPTORS,  # type: ignore[assignment]
        n_lags: int = 128,
        summit_window: float | None = None,
        bins: int = 100,
    ) -> Track:
        r"""A track measured from a laser scan: descriptors, φ and the summit parameters.

        The pipeline (docs/model.md §1):

        1. ``detrend`` (default: a line per row) — so that a tilt does not inflate the
           robust scale of the spike filter;
        2. :func:`despike` (default options, or those given as a mapping) — spikes become
           dropouts;
        3. ``detrend`` again on the cleaned heights (the spikes biased the first fit);
        4. :func:`height_difference_correlation` on ``n_lags`` log-spaced lags and
           :func:`~rubbertrac_rs.fit_self_affine` over ``lag_range``: the C_z implied by
           Eq. 9 (default ``model="eq9"``, the spectrum-consistent descriptors the friction
           chain takes, docs/model.md §1 [reading]) → D, ξ⊥, ξ∥; and the Eq. 8 corner fit of
           the same C_z → :attr:`paper_descriptors` (the paper's Fig. 3 way to report it);
        5. :func:`height_distribution` → σ, skewness, φ samples;
        6. :func:`summits` over windows of the Eq. 8 ξ∥ (``paper_descriptors.xi_par``, the
           lag where C_z reaches its plateau; or ``summit_window``) → s, z_0
           (docs/model.md §1 [reading], ``SUMMIT_WINDOW_DESCRIPTORS``).

        Parameters
        ----------
        scan : Scan, array_like or path
            A :class:`~rubbertrac_rs.Scan` (its ``.z`` in metres and ``.dx``), an array of
            heights in metres (1-D profile or 2-D scan, NaN for dropouts; then ``dx`` is
            required), or a file name read with :func:`~rubbertrac_rs.load_scan`.
        dx : float, optional
            Sampling step in metres for an array (or a file that holds none); not accepted
            with a ``Scan``, which carries its own.
        despike : bool or mapping
            Remove spikes (True: :func:`despike`'s defaults; a mapping: its keyword options;
            False: keep every point).
        detrend : {"linear", "mean", "polynomial", "plane"} or None
            Trend removed before and after spike removal; None to keep the heights as given.
        degree : int, optional
            Degree for ``detrend="polynomial"``.
        lag_range : (float, float), optional
            Lags (m) of the fit; default :func:`~rubbertrac_rs.fit_self_affine`'s.
        model : {"eq9", "eq8"}
            C_z model of the descriptors the track carries (see
            :func:`~rubbertrac_rs.fit_self_affine`): the C_z implied by Eq. 9's spectrum
            (default: its topothesy k describes the measured spectrum, as Eq. 11 needs) or
            the paper's Eq. 8 (comparable with published descriptors; also always available
            as :attr:`paper_descriptors`).
        n_lags : int
            Number of log-spaced lags of C_z given to the fit.
        summit_window : float, optional
            Summit window in metres; default the ξ∥ of the Eq. 8 fit (docs/model.md §1
            [reading]).
        bins : int
            Histogram bins of ``height_statistics``.

        Returns
        -------
        Track
            With ``sigma`` the measured rms height, ``heights`` the measured φ samples,
            ``summit_scale``/``summit_shift`` measured, ``descriptors`` the fit of ``model``,
            ``paper_descriptors`` the Eq. 8 fit.

        Raises
        ------
        InvalidDataError
            Not a scan (a file that cannot be read, an object without heights), empty,
            not 1-D/2-D, ±inf or all-NaN heights.
        InvalidParameterError
            ``dx`` missing for an array, given with a Scan, or not > 0; bad options.
        InsufficientDataError
            A constant or too short profile: no roughness to fit, ξ∥ longer than a profile
            (no summit window), fewer than 2 summits.
        """
        if detrend is not None and not (isinstance(detrend, str) and detrend in _DETREND_KINDS):
            raise InvalidParameterError(
                f"detrend must be 'mean', 'linear', 'polynomial', 'plane' or None, got {detrend!r}"
            )
        z, step = _heights_and_step(scan, dx)
        given_window = None if summit_window is None else real("summit_window", summit_window)
        if given_window is not None:  # the caller's window checked before any work
            _core.summit_window(step, given_window, z.shape[-1], True)
        if detrend is not None:
            z = _detrend(z, detrend, degree)
        spikes: Despiked | None = None
        if despike is not False:
            options: dict[str, Any] = {}
            if isinstance(despike, Mapping):
                options = dict(despike)
            elif despike is not True:
                raise InvalidParameterError(
                    f"despike must be True, False or a mapping of options, got {despike!r}"
                )
            spikes = _despike(z, options)
            z = spikes.z
            if detrend is not None:
                z = _detrend(z, detrend, degree)

        from rubbertrac_rs.surface._fit import fit_self_affine

        stats = height_distribution(z, bins=bins)
        n = z.shape[-1]
        if n < 3:
            raise InsufficientDataError(f"z: a profile of {n} points is too short for a track")
        hdc = height_difference_correlation(
            z, step, lags="log", n_lags=positive_int("n_lags", n_lags, minimum=8)
        )
        fit = fit_self_affine(hdc, lag_range=lag_range, model=model)
        paper = fit if model == "eq8" else fit_self_affine(hdc, lag_range=lag_range, model="eq8")
        window_fit = paper if SUMMIT_WINDOW_DESCRIPTORS == "eq8" else fit
        window = window_fit.xi_par if given_window is None else given_window
        _core.summit_window(step, window, n, given_window is not None)
        peaks = summits(z, step, window)
        track = cls.__new__(cls)
        track._fill(
            D=float(fit.D),
            xi_perp=float(fit.xi_perp),
            xi_par=float(fit.xi_par),
            sigma=stats.sigma,
            heights=stats.samples,
            skewness=stats.skewness,
            kurtosis=stats.kurtosis,
            summit_scale=peaks.scale,
            summit_shift=peaks.shift,
            descriptors=fit,
            dx=step,
            height_statistics=stats,
            summit_statistics=peaks,
            despiked=spikes,
            paper_descriptors=paper,
        )
        return track

    def __repr__(self) -> str:
        phi = "Gaussian" if self.heights is None else f"{self.heights.size} samples"
        extra = ""
        if not math.isclose(self.sigma, self.sigma_descriptors, rel_tol=1e-9):
            extra = f" (descriptors: {self.sigma_descriptors:.4g} m)"
        return (
            f"Track(D={self.D:.4g}, xi_perp={self.xi_perp:.4g} m, xi_par={self.xi_par:.4g} m, "
            f"model={self.descriptor_model!r}, sigma={self.sigma:.4g} m{extra}, phi={phi}, "
            f"skewness={self.skewness:.3g}, "
            f"s={self.summit_scale:.4g}, z0={self.summit_shift:.4g} m)"
        )


def _normalised(heights: ArrayLike) -> tuple[NDArray[np.float64], float, float]:
    """Finite heights centred and scaled to unit variance, with their skewness and kurtosis."""
    arr = as_float_array("heights", heights)
    flat = arr.ravel()
    if np.isinf(flat).any():
        raise InvalidDataError("heights: ±inf is not a height (NaN marks a missing sample)")
    finite_vals = np.ascontiguousarray(flat[np.isfinite(flat)])
    if finite_vals.size == 0:
        raise InvalidDataError(f"heights: all {flat.size} values are NaN")
    try:
        m = _core.height_moments(finite_vals)
    except (InvalidDataError, InsufficientDataError) as e:
        # The core names its argument z; the caller's is heights.
        raise type(e)(re.sub(r"^z\b", "heights", str(e))) from None
    out = (finite_vals - m.mean) / m.sigma
    out.flags.writeable = False
    return out, m.skewness, m.kurtosis


def _heights_and_step(scan: Any, dx: float | None) -> tuple[NDArray[np.float64], float]:
    """The heights (m) and step (m) of a Scan, an array with dx, or a file."""
    if isinstance(scan, str | os.PathLike):
        from rubbertrac_rs.io import load_scan

        scan = load_scan(scan, dx=dx)
        dx = None
    if hasattr(scan, "z") and hasattr(scan, "dx"):
        if dx is not None:
            raise InvalidParameterError(
                f"dx must not be given with a Scan (it has dx = {scan.dx}), got dx={dx}"
            )
        return as_profiles("scan.z", scan.z), positive("scan.dx", scan.dx)
    if isinstance(scan, np.ndarray | list | tuple):
        if dx is None:
            raise InvalidParameterError("dx is required when the heights are an array")
        return as_profiles("z", scan), positive("dx", dx)
    raise InvalidDataError(
        f"scan must be a Scan, an array of heights or a file name, got {type(scan).__name__}"
    )


def _detrend(z: NDArray[np.float64], kind: str, degree: int | None) -> NDArray[np.float64]:
    return detrend(z, kind, degree=degree)  # type: ignore[arg-type]


def _despike(z: NDArray[np.float64], options: dict[str, Any]) -> Despiked:
    allowed = {"window", "threshold", "floor", "max_passes"}
    unknown = set(options) - allowed
    if unknown:
        raise InvalidParameterError(
            f"despike options must be among {sorted(allowed)}, got {sorted(unknown)}"
        )
    return despike(z, **options)
