"""Random self-affine tracks whose statistics follow Eqs. 8–9 (spectral synthesis)."""

from __future__ import annotations

import numbers
import secrets
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidParameterError
from rubbertrac_rs._validation import positive_int, real

__all__ = ["synthesize_profile"]

_MODELS = ("eq8", "eq9")


def _seed(seed: Any) -> int:
    if seed is None:
        return secrets.randbits(64)
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral):
        raise InvalidParameterError(f"seed must be None or an integer, got {seed!r}")
    s = int(seed)
    if not 0 <= s < 2**64:
        raise InvalidParameterError(f"seed must be in [0, 2**64), got {s}")
    return s


def synthesize_profile(
    D: float,
    xi_perp: float,
    xi_par: float,
    n: int,
    dx: float,
    *,
    rows: int = 1,
    seed: int | None = None,
    model: Literal["eq8", "eq9"] = "eq8",
) -> NDArray[np.float64]:
    r"""A random self-affine track (or scan) whose statistics follow Eqs. 8–9.

    Spectral synthesis: the inverse real FFT of independent Gaussian Fourier coefficients with
    the one-sided PSD S(f) of ``model`` at f_m = m/(n·dx), m = 1 … n/2,

    .. math:: X_m = \sqrt{S(f_m)\,Δf/4}\,(g_m + i g'_m), \quad X_{n/2} = \sqrt{S(f_{n/2})\,Δf}\,g,
              \quad X_0 = 0,

    so Σ S(f_m) Δf is the expected variance (the periodogram convention
    S_m = 2|Z_m|² dx/n) and every row has zero mean exactly. The track is periodic, hence
    stationary, and its expected C_z is exact:
    E[C_z(k·dx)] = 2 Σ_m S(f_m) Δf (1 − cos 2πmk/n).

    Models (both flat below a corner frequency and ∝ f^(2D−7) above):

    ``"eq8"`` (default)
        A for f ≤ f_c, A (f/f_c)^(−β) above, β = 7 − 2D = 2H + 1, with A and f_c chosen so that
        C_z has the two asymptotes of Eq. 8 exactly: C_z ≈ ξ⊥² (λ/ξ∥)^(2H) as λ → 0 and the
        plateau ξ⊥² (variance ξ⊥²/2). With c_β = ∫₀^∞ u^(−β)(1 − cos u) du
        = π/(2Γ(β) sin(π(β − 1)/2)): A f_c = ξ⊥² H/(2H + 1) and
        f_c = [(2H + 1)/(2H c_β)]^(1/(2H)) / (2π ξ∥) (≈ 0.18/ξ∥ at D = 2.35). Its C_z bends
        smoothly between the asymptotes (no stationary track has Eq. 8's sharp corner for
        D < 2.5), so an Eq. 8 fit returns D somewhat too large (see :func:`fit_self_affine`).
    ``"eq9"``
        Eq. 9 as printed: k for f ≤ f_min = 1/ξ∥, k (f/f_min)^(2D−7) above,
        k = (3 − D) ξ⊥² ξ∥. Its variance is not ξ⊥²/2: on an infinitely long track the plateau
        adds k·f_min = (3 − D) ξ⊥² to the ξ⊥²/2 of the power-law part (Eqs. 8 and 9 agree on
        the exponent and the variance of the power-law part, not on the small-λ prefactor).

    Frequencies below 1/(n·dx) are absent, so the track must be much longer than ξ∥ (and
    much longer than 1/f_c ≈ 5.5 ξ∥ for ``"eq8"``) for its variance to reach the model's.

    Parameters
    ----------
    D : float
        Fractal dimension, 2 < D < 3.
    xi_perp, xi_par : float
        ξ⊥ and ξ∥ in metres, > 0.
    n : int
        Points per profile, ≥ 2.
    dx : float
        Sampling step in metres, > 0.
    rows : int
        Number of independent profiles (a scan).
    seed : int, optional
        In [0, 2⁶⁴). Row r uses the xoshiro256++ stream of ``seed`` advanced by r jumps of
        2¹²⁸ steps, so the result does not depend on the thread count and row 0 of a scan is
        the single profile of the same seed. ``None`` draws a seed from the OS's entropy.
    model : {"eq8", "eq9"}
        The spectrum, see above.

    Returns
    -------
    ndarray of float64
        Heights in metres, shape (n,) for ``rows=1``, else (rows, n).

    Raises
    ------
    InvalidParameterError
        D outside (2, 3), non-positive or non-finite ξ⊥, ξ∥ or dx, n < 2, rows < 1, a seed
        outside [0, 2⁶⁴), an unknown model.

    References
    ----------
    G. Heinrich, M. Klüppel, Wear 265 (2008) 1052–1060, Eqs. 8–9. Random-phase (Fourier
    filtering) synthesis of rough surfaces: e.g. B. N. J. Persson et al., J. Phys.: Condens.
    Matter 17 (2005) R1.

    Examples
    --------
    >>> import rubbertrac_rs as rt
    >>> z = rt.synthesize_profile(2.35, 1.18e-3, 4.2e-3, 4096, 4.2e-5, rows=3, seed=7)
    >>> z.shape
    (3, 4096)
    """
    # type conversions only: the core checks every domain
    d, xp, xl, step = (
        real(k, v) for k, v in (("D", D), ("xi_perp", xi_perp), ("xi_par", xi_par), ("dx", dx))
    )
    # counts cross as unsigned integers: their lower bounds are checked here, before that
    npts, nrows = positive_int("n", n, minimum=2), positive_int("rows", rows)
    if model not in _MODELS:
        raise InvalidParameterError(f"model must be 'eq8' or 'eq9', got {model!r}")
    z = _core.synthesize(d, xp, xl, npts, step, nrows, _seed(seed), model)
    return z[0] if nrows == 1 else z
