"""Self-affine descriptors D, ξ⊥, ξ∥ of a road track: fits of Eq. 8 (C_z) and Eq. 9 (PSD)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InsufficientDataError, InvalidDataError, InvalidParameterError
from rubbertrac_rs._validation import as_float_array, finite, positive

__all__ = ["SelfAffine", "fit_self_affine", "fit_self_affine_psd"]

_HDC_MODELS = ("eq8", "eq9")


def _hdc_model(model: Any) -> Literal["eq8", "eq9"]:
    if not isinstance(model, str) or model not in _HDC_MODELS:
        raise InvalidParameterError(f"model must be 'eq8' or 'eq9', got {model!r}")
    return "eq8" if model == "eq8" else "eq9"


@dataclass(frozen=True)
class SelfAffine:
    r"""The self-affine descriptors of a track: D, ξ⊥, ξ∥ (docs/model.md §1, Eqs. 8–9).

    A result of :func:`fit_self_affine` (``method="hdc"``) or :func:`fit_self_affine_psd`
    (``method="psd"``), or known descriptors from :meth:`from_descriptors` (zero errors,
    ``method="given"``). Constructing one checks 2 < D < 3, ξ⊥, ξ∥ > 0 (finite) and the
    ``model``.

    Attributes
    ----------
    D : float
        Fractal dimension, in (2, 3); Hurst exponent H = 3 − D.
    xi_perp : float
        Vertical cut-off length ξ⊥ (m): the plateau of C_z is ξ⊥² = 2σ².
    xi_par : float
        Horizontal cut-off length ξ∥ (m): the break of Eq. 8, f_min = 1/ξ∥ in Eq. 9.
    D_err, xi_perp_err, xi_par_err : float
        Standard errors (m for the lengths) from the Gauss–Newton covariance of the fit.
        The residuals of C_z at neighbouring lags are correlated, so for the C_z fit they are
        not those of independent points (``xi_perp_err`` measured 3–5× below the scatter over
        independent tracks; see Notes of :func:`fit_self_affine`).
    lag_range : tuple of float
        (first, last) lag fitted, m; for the PSD fit the wavelengths 1/f of the highest and
        lowest frequency fitted. NaN for given descriptors.
    n_points : int
        Number of points fitted (after log-spaced thinning or binning).
    rms_log_residual : float
        rms residual of ln C_z (or ln S) about the fitted broken line.
    method : str
        ``"hdc"``, ``"psd"`` or ``"given"``.
    model : str
        The C_z model the descriptors belong to, and the shape :meth:`hdc` returns:
        ``"eq8"`` (Eq. 8's broken line; the default, and that of PSD fits and given
        descriptors unless asked) or ``"eq9"`` (the C_z implied by Eq. 9's spectrum, from
        ``fit_self_affine(..., model="eq9")``). :meth:`psd` is Eq. 9 for both.

    Examples
    --------
    >>> import rubbertrac_rs as rt
    >>> s = rt.SelfAffine.from_descriptors(2.35, 1.18e-3, 4.2e-3)   # the paper's blunt asphalt
    >>> round(s.hurst, 2), float(s.hdc(4.2e-3)) == s.xi_perp**2
    (0.65, True)
    """

    D: float
    xi_perp: float
    xi_par: float
    D_err: float = 0.0
    xi_perp_err: float = 0.0
    xi_par_err: float = 0.0
    lag_range: tuple[float, float] = (math.nan, math.nan)
    n_points: int = 0
    rms_log_residual: float = math.nan
    method: str = "given"
    model: str = "eq8"

    def __post_init__(self) -> None:
        # the core checks the descriptors' domain (descriptors::check)
        _core.descriptor_values(
            finite("D", self.D),
            finite("xi_perp", self.xi_perp),
            finite("xi_par", self.xi_par),
            _hdc_model(self.model),
        )
        for name in ("D_err", "xi_perp_err", "xi_par_err"):
            if finite(name, getattr(self, name)) < 0:
                raise InvalidParameterError(f"{name} must be >= 0, got {getattr(self, name)}")

    @classmethod
    def from_descriptors(
        cls, D: float, xi_perp: float, xi_par: float, *, model: str = "eq8"
    ) -> SelfAffine:
        """Known descriptors (zero standard errors).

        Parameters
        ----------
        D : float
            Fractal dimension, 2 < D < 3.
        xi_perp, xi_par : float
            ξ⊥ and ξ∥ in metres, finite and > 0.
        model : {"eq8", "eq9"}
            The C_z shape of :meth:`hdc` (see the class docs).

        Raises
        ------
        InvalidParameterError
            A descriptor outside its domain, or not a real number; an unknown ``model``.
        """
        return cls(
            D=finite("D", D),
            xi_perp=finite("xi_perp", xi_perp),
            xi_par=finite("xi_par", xi_par),
            model=_hdc_model(model),
        )

    @property
    def hurst(self) -> float:
        """Hurst exponent H = 3 − D."""
        return 3.0 - self.D

    @property
    def sigma(self) -> float:
        """rms height σ (m) from the C_z plateau 2σ² of the model: ξ⊥/√2 for Eq. 8
        (plateau ξ⊥²); ξ⊥ √(½ + 3 − D) for the C_z implied by Eq. 9, whose plateau
        ξ⊥² (1 + 2(3 − D)) includes the variance of the spectrum's flat part below 1/ξ∥."""
        return self._values().sigma

    @property
    def topothesy(self) -> float:
        """Topothesy k = (3 − D) ξ⊥² ξ∥ (m³), the plateau of the PSD in Eq. 9."""
        return self._values().topothesy

    @property
    def f_min(self) -> float:
        """Lower cut-off frequency f_min = 1/ξ∥ of Eq. 9 (cycles per metre)."""
        return self._values().f_min

    def _values(self) -> _core.DescriptorValues:
        return _core.descriptor_values(self.D, self.xi_perp, self.xi_par, self.model)

    def hdc(self, lag: ArrayLike) -> NDArray[np.float64]:
        r"""C_z at lags λ ≥ 0 (m), in m², vectorised, of the ``model``.

        ``model="eq8"``, Eq. 8:

        .. math:: C_z(λ) = ξ_⊥^2 (λ/ξ_∥)^{6-2D} \ (λ < ξ_∥), \qquad ξ_⊥^2 \ (λ ≥ ξ_∥)

        ``model="eq9"``, the C_z implied by Eq. 9's spectrum :meth:`psd`
        (a = 2πλ/ξ∥, β = 7 − 2D; see :func:`fit_self_affine`):

        .. math:: C_z(λ) = 2 (3 - D)\,ξ_⊥^2 \left[1 - \frac{\sin a}{a} + I_β(a)\right],
                  \qquad I_β(a) = \int_1^∞ u^{-β} (1 - \cos a u)\,du

        NaN propagates; a negative lag raises :class:`InvalidParameterError`.
        """
        lam = _real_array("lag", lag)
        cz = _core.descriptor_hdc(
            self.D, self.xi_perp, self.xi_par, np.ascontiguousarray(lam.ravel()), self.model
        )
        return cz.reshape(lam.shape)

    def psd(self, f: ArrayLike) -> NDArray[np.float64]:
        r"""One-sided PSD of Eq. 9 at frequencies f ≥ 0 (cycles/m), in m³, vectorised.

        .. math:: S(f) = k\,(f/f_{min})^{2D-7} \ (f > f_{min}), \qquad k \ (f ≤ f_{min})

        with f_min = 1/ξ∥ and the topothesy k = (3 − D) ξ⊥² ξ∥. NaN propagates; a negative
        frequency raises :class:`InvalidParameterError`.
        """
        fr = _real_array("f", f)
        s = _core.descriptor_psd(
            self.D, self.xi_perp, self.xi_par, np.ascontiguousarray(fr.ravel())
        )
        return s.reshape(fr.shape)

    def __repr__(self) -> str:
        shape = "" if self.model == "eq8" else f", model={self.model!r}"
        if self.method == "given":
            return (
                f"SelfAffine(D={self.D:.4g}, xi_perp={self.xi_perp:.4g} m, "
                f"xi_par={self.xi_par:.4g} m{shape})"
            )
        lo, hi = self.lag_range
        return (
            f"SelfAffine(D={self.D:.4f} ± {self.D_err:.2g}, "
            f"xi_perp={self.xi_perp:.4g} ± {self.xi_perp_err:.2g} m, "
            f"xi_par={self.xi_par:.4g} ± {self.xi_par_err:.2g} m; {self.method} fit of "
            f"{self.n_points} points over {lo:.3g}..{hi:.3g} m{shape})"
        )


def _real_array(name: str, value: Any) -> NDArray[np.float64]:
    """Real numbers (any shape, NaN allowed) as float64 of the input's own shape (0-d for a
    scalar, like a NumPy ufunc), or InvalidParameterError naming it."""
    arr = as_float_array(name, value, allow_empty=True, error=InvalidParameterError)
    return arr.reshape(np.shape(value))


def _range(name: str, value: Any) -> tuple[float, float] | None:
    if value is None:
        return None
    try:
        lo, hi = value
    except (TypeError, ValueError):
        raise InvalidParameterError(f"{name} must be a pair (lo, hi), got {value!r}") from None
    lo, hi = positive(f"{name}[0]", lo), positive(f"{name}[1]", hi)
    if not lo < hi:
        raise InvalidParameterError(f"{name} must satisfy lo < hi, got ({lo}, {hi})")
    return lo, hi


def _result(r: _core.SelfAffineFitResult, method: str, model: str = "eq8") -> SelfAffine:
    lo, hi = r.lag_range
    return SelfAffine(
        D=r.d,
        xi_perp=r.xi_perp,
        xi_par=r.xi_par,
        D_err=r.d_err,
        xi_perp_err=r.xi_perp_err,
        xi_par_err=r.xi_par_err,
        lag_range=(float(lo), float(hi)),
        n_points=int(r.n_points),
        rms_log_residual=r.rms_log_residual,
        method=method,
        model=model,
    )


def fit_self_affine(
    hdc: Any,
    *,
    lag_range: tuple[float, float] | None = None,
    model: Literal["eq8", "eq9"] = "eq8",
) -> SelfAffine:
    r"""Fit Eq. 8, or the C_z implied by Eq. 9, to a height-difference correlation: D, ξ⊥, ξ∥.

    ``model="eq8"`` (default), Eq. 8:

    .. math:: C_z(λ) = ξ_⊥^2 (λ/ξ_∥)^{6-2D} \ (λ < ξ_∥), \qquad ξ_⊥^2 = 2σ^2 \ (λ ≥ ξ_∥)

    In log–log coordinates Eq. 8 is a broken line y = c + b·min(x − x_b, 0) with x = ln λ,
    y = ln C_z, b = 6 − 2D, c = 2 ln ξ⊥, x_b = ln ξ∥. It is fitted by least squares in
    (c, b, x_b): for a fixed break (c, b) are linear and solved in closed form; the break is
    scanned over the data and refined by Brent's bracketed minimisation (Rust core,
    ``rubbertrac_core::surface::fit``).

    ``model="eq9"``, the C_z implied by Eq. 9's spectrum (S = k for f ≤ 1/ξ∥,
    k (fξ∥)^(−β) above, β = 7 − 2D, k = (3 − D) ξ⊥² ξ∥; see :meth:`SelfAffine.psd`):

    .. math:: C_z(λ) = 2\int_0^∞ S(f)\,(1 - \cos 2πfλ)\,df
              = 2 (3 - D)\,ξ_⊥^2 \left[1 - \frac{\sin a}{a} + I_β(a)\right],
              \quad a = \frac{2πλ}{ξ_∥}, \quad I_β(a) = \int_1^∞ u^{-β}(1 - \cos au)\,du

    which rises as ξ⊥² (λ/ξ∥)^(6−2D)·2(3 − D) c_β (2π)^(6−2D) at small λ and bends smoothly
    into the plateau ξ⊥² (1 + 2(3 − D)) (twice the variance of Eq. 9's spectrum). I_β is
    evaluated in Rust (power series for a ≤ 1, the rotated contour u = 1 + it with
    Gauss–Legendre panels above; relative error ≤ 4e-15 for 1.01 ≤ β ≤ 2.95, ≤ 4e-13 at
    β = 2.99, measured against SciPy quadrature). (D, ln ξ⊥, ln ξ∥) minimise the squared
    residuals of ln C_z by Levenberg–Marquardt, starting from the Eq. 8 fit corrected by its
    known bias on such tracks (D − 0.1, ξ∥ × 3.4, ξ⊥ from the plateau) and from the Eq. 8 fit
    itself, keeping the better; the points, weights and default lag range are those of the
    Eq. 8 fit (the Eq. 8 fit runs first, and its errors are raised).

    **Points.** Lags with no pair (``count == 0``) or NaN C_z are dropped, and so are values
    C_z ≤ 1e-24 m² (an rms height difference below 1 pm: the rounding noise of a constant
    profile). The lags inside ``lag_range`` are thinned to the lag nearest each point of a
    log-uniform grid of 20 per decade (all lags where they are sparser, at small λ), so the
    many large lags of an all-lag C_z do not dominate, and weighted uniformly in log space.

    **Default lag range.** From 3·dx (the first lags carry the sensor noise and the scanner's
    filtering) to L/10 (docs/model.md: C_z at larger lags rests on few independent pairs), where
    L = (n − 1)·dx is the length of one profile (a row of a scan), recovered from the pair
    counts (N_k ∝ n − k; exact without dropouts, unchanged by a uniform dropout rate).

    Parameters
    ----------
    hdc : HeightDifferenceCorrelation
        From :func:`height_difference_correlation` (``.lag`` m, ``.cz`` m², ``.count``,
        ``.dx`` m); all-lag or log-spaced.
    lag_range : (float, float), optional
        (lo, hi) in metres, 0 < lo < hi: fit only lags in [lo, hi] instead of the default.
    model : {"eq8", "eq9"}
        The C_z model: Eq. 8's broken line (default) or the C_z implied by Eq. 9. See
        *Which model* in the Notes.

    Returns
    -------
    SelfAffine
        D, ξ⊥ (m), ξ∥ (m), their standard errors, the lags fitted (``lag_range``, m),
        ``n_points``, ``rms_log_residual`` (of ln C_z about the model), ``method="hdc"`` and
        ``model``; its :meth:`~SelfAffine.hdc` is the fitted model's C_z.

    Raises
    ------
    InsufficientDataError
        Fewer than 6 usable lags; C_z without roughness (a constant profile); no plateau in
        the range (the best break leaves fewer than 3 points above it: ξ∥ and ξ⊥ are not
        determined), no power-law part (fewer than 3 below, or a slope within 3 standard
        errors of 0: D is not determined), or a slope giving D outside (2, 3). Each message
        names the lag range fitted. With ``model="eq9"`` also: fewer than 3 lags at or above
        the fitted ξ∥ (no plateau) or at or below ξ∥/(2π) (no power-law part), or D at the
        edge of (2, 3).
    ConvergenceError
        ``model="eq9"``: Levenberg–Marquardt did not converge in 200 iterations.
    InvalidDataError
        Lags not positive and increasing, negative or infinite C_z, mismatched arrays.
    InvalidParameterError
        ``lag_range`` not a pair 0 < lo < hi; ``model`` not ``"eq8"`` or ``"eq9"``.
    TypeError
        ``hdc`` lacks ``lag``, ``cz``, ``count`` or ``dx``.

    Notes
    -----
    *Standard errors* are those of the Gauss–Newton covariance s²(JᵀJ)⁻¹ of (c, b, x_b),
    s² = Σr²/(n − 3), propagated linearly: σ_D = σ_b/2, σ_ξ⊥ = ξ⊥σ_c/2, σ_ξ∥ = ξ∥σ_{x_b}.
    The C_z at neighbouring lags share most of their pairs, so their residuals are strongly
    correlated and the errors are not those of independent points; the misfit of the corner
    (below) inflates s² in turn. Measured against the scatter over 8 independent synthetic
    tracks (4 × 2¹⁶ points, ξ∥ = 100 dx, D = 2.1–2.5): ``D_err`` and ``xi_par_err`` were of
    the right size (scatter / error 0.4–1.5), ``xi_perp_err`` 2.6–5.5 times too small. For
    an honest error of a scan, fit its rows separately and take the spread.

    *Eq. 8's sharp corner.* A C_z of a real (stationary) track bends smoothly into its
    plateau; for D < 2.5 no stationary process has Eq. 8's corner exactly (the covariance
    σ²(1 − (λ/ξ∥)^(2H))₊ is not positive definite for H > 1/2). Fitting the corner to a smooth
    bend biases D upwards. On tracks of :func:`synthesize_profile` with ``model="eq8"``
    (a PSD whose C_z has Eq. 8's two asymptotes exactly) and ξ∥ = 100 dx the fit returned
    ξ⊥ within 1 %, but D too large by 0.04 (D = 2.5) to 0.14 (D = 2.1) and ξ∥ too large by
    30–130 %; on ``model="eq9"`` tracks D too large by 0.07–0.24, ξ⊥ × 1.4–1.7 and ξ∥ about
    3.4× too small (docs/model.md §1). :func:`fit_self_affine_psd` is the unbiased cross-check on
    Eq. 9-shaped spectra.

    *Which model* **[reading]**. The friction model consumes Eq. 9 with its topothesy
    k = (3 − D) ξ⊥² ξ∥ (docs/model.md §1: "use Eq. 9 with its k inside Eq. 11"), and Eqs. 8 and 9
    disagree on the small-λ prefactor and on the plateau, so descriptors meant for Eq. 11
    should come from ``model="eq9"``: it fits the C_z that Eq. 9's spectrum implies, with the
    same D, ξ⊥, ξ∥. ``model="eq8"`` stays the default (the paper fits Eq. 8 to C_z) and is
    the descriptors of Eq. 8 itself. Measured on :func:`synthesize_profile` tracks with
    ``model="eq9"`` (8 seeds × 4 rows × 2¹⁶ points, ξ∥ = 100 dx, D = 2.1–2.5 and the blunt
    asphalt): ``model="eq9"`` recovered D within 0.025, ξ⊥ within 2.2 % and ξ∥ within 3.5 %
    (sd over seeds 0.004–0.009, 0.6–0.8 %, 1.3–1.6 %). Most of the offset is systematic and
    comes from the generator, not the fit: a sampled synthetic track lacks the frequencies
    above its Nyquist frequency, lowering C_z at the smallest lags, so the fit of its exact
    expected C_z returns D low by 0.003 (D = 2.1) … 0.019 (D = 2.5) and ξ⊥, ξ∥ low by
    0.1–1.4 %. The model is the C_z of the continuous surface, which point samples of a real
    surface have at every lag. The standard errors are again lower bounds: the scatter over
    seeds was 1.7–2.0 × ``D_err``, 4–5 × ``xi_perp_err`` and 2.8–2.9 × ``xi_par_err``.

    References
    ----------
    G. Heinrich, M. Klüppel, "Rubber friction, tread deformation and tire traction",
    Wear 265 (2008) 1052–1060, Eqs. 8 and 9.

    Examples
    --------
    >>> import rubbertrac_rs as rt
    >>> z = rt.synthesize_profile(2.35, 1.18e-3, 4.2e-3, 2**16, 4.2e-5, rows=4, seed=1)
    >>> fit = rt.fit_self_affine(rt.height_difference_correlation(z, 4.2e-5, max_lag=0.03))
    >>> 2.35 < fit.D < 2.5 and abs(fit.xi_perp / 1.18e-3 - 1) < 0.05
    True
    >>> z9 = rt.synthesize_profile(2.35, 1.18e-3, 4.2e-3, 2**16, 4.2e-5, rows=4, seed=1,
    ...                            model="eq9")
    >>> h9 = rt.height_difference_correlation(z9, 4.2e-5, max_lag=0.66)
    >>> fit9 = rt.fit_self_affine(h9, model="eq9")
    >>> abs(fit9.D - 2.35) < 0.04, abs(fit9.xi_par / 4.2e-3 - 1) < 0.06, fit9.model
    (True, True, 'eq9')
    """
    shape = _hdc_model(model)
    try:
        lag_v, cz_v, count_v, dx_v = hdc.lag, hdc.cz, hdc.count, hdc.dx
    except AttributeError:
        raise TypeError(
            f"hdc must be a HeightDifferenceCorrelation (with lag, cz, count, dx), "
            f"got {type(hdc).__name__}"
        ) from None
    lag = as_float_array("hdc.lag", lag_v, ndim=(1,))
    cz = as_float_array("hdc.cz", cz_v, ndim=(1,))
    count_a = np.asarray(count_v)
    if count_a.dtype.kind not in "iu" or count_a.shape != lag.shape:
        raise InvalidDataError(
            f"hdc.count: expected integers of shape {lag.shape}, "
            f"got {count_a.dtype} {count_a.shape}"
        )
    count = np.ascontiguousarray(count_a, dtype=np.int64)  # the core checks the counts
    dx = positive("hdc.dx", dx_v)
    rng = _range("lag_range", lag_range)
    return _result(_core.fit_hdc(lag, cz, count, dx, rng, shape), "hdc", shape)


def fit_self_affine_psd(psd: Any, *, f_range: tuple[float, float] | None = None) -> SelfAffine:
    r"""Fit Eq. 9 to a one-sided power spectrum: D, ξ⊥, ξ∥ (the cross-check of Eq. 8).

    .. math:: S(f) = k\,(f/f_{min})^{2D-7} \ (f > f_{min} = 1/ξ_∥), \qquad k \ (f ≤ f_{min}),
              \qquad k = (3 - D)\,ξ_⊥^2 ξ_∥

    In log–log coordinates Eq. 9 is a broken line y = c + b·max(x − x_b, 0) with x = ln f,
    y = ln S, b = 2D − 7, c = ln k, x_b = ln f_min, fitted by the same routine as
    :func:`fit_self_affine`; then D = (b + 7)/2, ξ∥ = 1/f_min, ξ⊥ = sqrt(k/((3 − D) ξ∥)).

    **Points.** Values with f > 0 and finite S > 0 inside ``f_range`` are averaged (arithmetic
    mean of S, mean of ln f) in log-spaced bins of 20 per decade, bins with fewer than 4
    values merged with the next; each bin is weighted by its number of values (the inverse
    variance of the log of a mean of n independent spectral estimates is ∝ n). Averaging S
    over a bin raises a steep power law by ~β²w²/24 (w = ln 10/20 the bin width): ≈ 0.4 %,
    moving the break by ≈ 0.2 %.

    **Default range.** Every f > 0 up to 2/3 of the highest frequency: wavelengths ≥ 3·dx when
    the highest is the Nyquist frequency, the first-lag rule of :func:`fit_self_affine`.

    Parameters
    ----------
    psd : PowerSpectrum
        From :func:`power_spectrum`, or any object with ``.f`` (cycles/m, increasing, f ≥ 0)
        and ``.psd`` (m³, one-sided, Σ S Δf = variance).
    f_range : (float, float), optional
        (lo, hi) in cycles per metre, 0 < lo < hi.

    Returns
    -------
    SelfAffine
        ``method="psd"``; ``lag_range`` holds the wavelengths (1/f_hi, 1/f_lo) fitted, m.

    Raises
    ------
    InsufficientDataError
        Fewer than 6 bins; no plateau in the range (ξ∥, ξ⊥ not determined); no power-law
        part (D not determined); D outside (2, 3). Each message names the range fitted.
    InvalidDataError
        Frequencies not finite, ≥ 0 and increasing; negative or infinite S; mismatched arrays.
    InvalidParameterError
        ``f_range`` not a pair 0 < lo < hi.
    TypeError
        ``psd`` lacks ``f`` or ``psd``.

    Notes
    -----
    On :func:`synthesize_profile` tracks with ``model="eq9"`` (8 seeds × 4 rows × 2¹⁶ points,
    ξ∥ = 100 dx, periodogram averaged over the rows) the fit recovered D within 0.004, ξ⊥
    within 1.4 % and ξ∥ within 3.3 % for D = 2.1–2.5 and the blunt asphalt. The periodogram
    values at different frequencies are independent, so here the Gauss–Newton errors matched
    the scatter over seeds (ratio 0.9–1.4). On ``model="eq8"`` tracks it returns the corner
    of that spectrum: D exactly, ξ∥ = 1/f_c ≈ 5.5 ξ∥ and ξ⊥/sqrt(2H + 1).

    References
    ----------
    G. Heinrich, M. Klüppel, "Rubber friction, tread deformation and tire traction",
    Wear 265 (2008) 1052–1060, Eq. 9.

    Examples
    --------
    >>> import numpy as np, rubbertrac_rs as rt
    >>> s = rt.SelfAffine.from_descriptors(2.2, 2e-3, 1e-2)
    >>> class Spectrum:  # any object with .f and .psd
    ...     f = np.arange(5000) * 2.0
    ...     psd = s.psd(f)
    >>> fit = rt.fit_self_affine_psd(Spectrum())
    >>> round(fit.D, 2), round(fit.xi_par * 1e3, 1)
    (2.2, 10.0)
    """
    try:
        f_v, s_v = psd.f, psd.psd
    except AttributeError:
        raise TypeError(
            f"psd must be a PowerSpectrum (with f and psd), got {type(psd).__name__}"
        ) from None
    f = as_float_array("psd.f", f_v, ndim=(1,))
    s = as_float_array("psd.psd", s_v, ndim=(1,))
    try:
        return _result(_core.fit_psd(f, s, _range("f_range", f_range)), "psd")
    except InsufficientDataError as e:
        if "plateau" in str(e) and getattr(psd, "method", None) == "welch":
            raise InsufficientDataError(
                f"{e}; for a Welch spectrum the lowest frequency is 1/(nperseg·dx): a longer "
                f"segment than nperseg = {getattr(psd, 'nperseg', '?')} resolves the plateau"
            ) from None
        raise
