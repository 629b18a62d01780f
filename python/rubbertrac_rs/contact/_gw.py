"""Greenwood–Williamson functions F_n(t) (Eq. 14) of height distributions (docs/model.md §2)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidDataError, InvalidParameterError
from rubbertrac_rs._immutable import Immutable
from rubbertrac_rs._validation import as_float_array, real

if TYPE_CHECKING:
    from rubbertrac_rs.surface._track import Track

__all__ = ["HeightDistribution", "gw"]


class HeightDistribution(Immutable):
    r"""A height distribution φ for the Greenwood–Williamson functions (docs/model.md §1–2).

    Heights are in units of the rms height σ (the normalised gap is t = d/σ). Build one with
    :meth:`gaussian`, :meth:`empirical` (samples), :meth:`histogram` (bin edges and counts) or
    :meth:`from_track`; :meth:`affine` gives the density φ((z − shift)/scale)/scale, the
    summit distribution φ_s of docs/model.md §1 (:meth:`from_track` with ``summits=True``).
    Calling ``HeightDistribution()`` directly raises ``TypeError``.

    Attributes
    ----------
    kind : {"gaussian", "empirical", "histogram"}
        The shape.
    mean, std : float
        Mean and standard deviation (0 and 1 for a normalised shape without affine map).
    scale, shift : float
        The affine map Z ↦ scale·Z + shift applied to the shape (1 and 0 unless
        :meth:`affine` was used).
    """

    kind: str
    mean: float
    std: float
    scale: float
    shift: float
    _kernel: _core.HeightDistributionKernel
    _recipe: tuple[tuple[str, tuple[Any, ...]], ...]

    def __init__(self) -> None:
        raise TypeError(
            "use HeightDistribution.gaussian(), .empirical(samples), .histogram(edges, counts) "
            "or .from_track(track)"
        )

    @classmethod
    def _new(cls, recipe: tuple[tuple[str, tuple[Any, ...]], ...]) -> HeightDistribution:
        """The distribution built by ``recipe``: a shape (gaussian, empirical, histogram) and
        the affine maps after it, kept so that the distribution can be rebuilt (pickled)."""
        (base, args), *steps = recipe
        kernel = getattr(_core.HeightDistributionKernel, base)(*args)
        for _, a in steps:
            kernel = kernel.affine(*a)
        return cls._wrap(kernel, recipe)

    @classmethod
    def _wrap(
        cls, kernel: _core.HeightDistributionKernel, recipe: tuple[tuple[str, tuple[Any, ...]], ...]
    ) -> HeightDistribution:
        obj = cls.__new__(cls)
        obj._set(_kernel=kernel, _recipe=recipe, kind=kernel.kind())
        obj.mean, obj.std, obj.scale, obj.shift = (
            kernel.mean,
            kernel.std,
            kernel.scale,
            kernel.shift,
        )
        obj._seal()
        return obj

    def _reconstruct(self) -> tuple[Any, tuple[Any, ...], dict[str, Any], dict[str, Any]]:
        return (HeightDistribution._new, (self._recipe,), {}, {})

    @classmethod
    def gaussian(cls) -> HeightDistribution:
        """The standard normal density φ(z) = exp(−z²/2)/√(2π)."""
        return cls._new((("gaussian", ()),))

    @classmethod
    def empirical(cls, samples: ArrayLike, *, normalize: bool = True) -> HeightDistribution:
        """The empirical distribution of ``samples`` (sorted once; up to 10⁷ and more).

        Parameters
        ----------
        samples : array_like
            Heights (any shape, flattened), finite (NaN refused: drop dropouts first).
        normalize : bool
            Centre the samples and divide them by their rms (population, ddof = 0), so that φ
            has zero mean and unit variance as docs/model.md §2 requires (default). False: take
            them as given, already in units of σ.

        Raises
        ------
        InvalidDataError
            Empty, non-numeric or non-finite samples.
        InsufficientDataError
            ``normalize`` with fewer than 2 samples or all samples equal.
        """
        if not isinstance(normalize, bool | np.bool_):
            raise InvalidParameterError(f"normalize must be True or False, got {normalize!r}")
        s = as_float_array("samples", samples).reshape(-1)
        return cls._new((("empirical", (s, bool(normalize))),))

    @classmethod
    def histogram(
        cls, edges: ArrayLike, counts: ArrayLike, *, normalize: bool = True
    ) -> HeightDistribution:
        """A piecewise-constant density: ``counts[j]`` heights uniformly in [edges[j], edges[j+1]).

        Parameters
        ----------
        edges : array_like, shape (m + 1,)
            Bin edges, finite, strictly increasing.
        counts : array_like, shape (m,)
            Heights (or probabilities) per bin, finite, ≥ 0, not all 0.
        normalize : bool
            Map the histogram's density to zero mean and unit variance (default).

        Raises
        ------
        InvalidDataError
            Edges not finite or not strictly increasing, counts negative or all 0, lengths that
            do not match.
        """
        if not isinstance(normalize, bool | np.bool_):
            raise InvalidParameterError(f"normalize must be True or False, got {normalize!r}")
        e = as_float_array("edges", edges, ndim=(1,))
        c = as_float_array("counts", counts, ndim=(1,))
        return cls._new((("histogram", (e, c, bool(normalize))),))

    @classmethod
    def from_track(cls, track: Track, *, summits: bool = False) -> HeightDistribution:
        """φ of a :class:`~rubbertrac_rs.Track` in units of its σ, or its summit distribution.

        ``summits=False``: the track's normalised height samples (empirical), or the Gaussian
        for a track without samples. ``summits=True``: the affine image φ_s of docs/model.md §1
        **[reading]**, ``affine(s, z_0/σ)`` of φ; in its own normalisation ((z − z_0)/(sσ))
        it is φ again, so Eq. 13's F^s_{3/2}(t_s) is F_{3/2} of φ at t_s.
        """
        from rubbertrac_rs.surface._track import Track

        if not isinstance(track, Track):
            raise InvalidParameterError(f"track must be a Track, got {type(track).__name__}")
        base = (
            cls.gaussian()
            if track.heights is None
            else cls._new((("empirical", (track.heights, False)),))
        )
        if summits:
            return base.affine(track.summit_scale, track.summit_shift / track.sigma)
        return base

    def affine(self, scale: float, shift: float) -> HeightDistribution:
        """The distribution of scale·Z + shift: density φ((z − shift)/scale)/scale.

        Its GW functions are scale^n F_n((t − shift)/scale) of this distribution.

        Raises
        ------
        InvalidParameterError
            ``scale`` not finite and > 0, ``shift`` not finite.
        """
        a = (real("scale", scale), real("shift", shift))  # checked by the core
        # the shape's kernel is shared (an empirical one is not sorted again)
        return self._wrap(self._kernel.affine(*a), (*self._recipe, ("affine", a)))

    def gw(self, n: float, t: ArrayLike) -> Any:
        """F_n(t) of this distribution; see :func:`gw`."""
        return gw(n, t, self)

    def __repr__(self) -> str:
        extra = ""
        if self.scale != 1.0 or self.shift != 0.0:
            extra = f", scale={self.scale:.4g}, shift={self.shift:.4g}"
        return f"HeightDistribution({self.kind}, mean={self.mean:.4g}, std={self.std:.4g}{extra})"


def gw(n: float, t: ArrayLike, distribution: HeightDistribution) -> Any:
    r"""Greenwood–Williamson function F_n(t) = ∫_t^∞ (z − t)^n φ(z) dz (Eq. 14).

    Exact evaluators per shape (docs/model.md §2; details in
    ``rust/rubbertrac-core/src/contact/gw.rs``):

    * Gaussian: F_0 = ½ erfc(t/√2) and F_1 = φ(t) − t F_0 (t ≤ 1) in closed form; far below
      the heights (t < −30) the moment series u^n Σ C(n, 2j)(2j − 1)!! u^(−2j), u = −t (the
      tail of φ below t is then < 1e-190 relatively); every other case by adaptive
      Gauss–Kronrod quadrature of 2 ∫_0^∞ w^(2n+1) φ(t + w²) dw (z = t + w²,
      an entire integrand for half-integer n) in the log domain. Relative accuracy ≤ 1e-12
      where F_n > 1e-300 (tested against mpmath at 40 digits).
    * Empirical: F_n(t) = Σ max(z_i − t, 0)^n / N: n = 0 by binary search, n = 1 by
      compensated suffix sums, any other n by a multipole tree over the sorted samples
      (binomial series of blocks far above t, direct sums near it; ~1e-15 relative, O(log N)
      per gap).
    * Histogram: exact integrals of (z − t)^n over the uniform bins.

    Parameters
    ----------
    n : float
        Order, finite and ≥ 0 (0, 1 and 3/2 in the model).
    t : array_like
        Normalised gaps t = d/σ (finite), any shape.
    distribution : HeightDistribution
        φ (in units of σ).

    Returns
    -------
    float or ndarray of float64
        F_n at each t, the shape of ``t`` (a float for a scalar). Decreasing in t.

    Raises
    ------
    InvalidParameterError
        ``n`` not finite or < 0; ``distribution`` not a HeightDistribution.
    InvalidDataError
        Non-finite or non-numeric ``t``; a value of F_n beyond the range of float64.

    Examples
    --------
    >>> import rubbertrac_rs as rt
    >>> round(rt.gw(1.5, 1.0, rt.HeightDistribution.gaussian()), 6)
    0.075668
    """
    order = real("n", n)  # the core checks n >= 0, finite
    if not isinstance(distribution, HeightDistribution):
        raise InvalidParameterError(
            f"distribution must be a HeightDistribution, got {type(distribution).__name__}"
        )
    arr = as_float_array("t", t, allow_empty=True)
    shape = np.shape(t) if np.ndim(t) > 0 else ()
    out = _core.gw(order, arr.reshape(-1), distribution._kernel).reshape(shape)
    bad = ~np.isfinite(out)
    if bad.any():
        i = int(np.flatnonzero(bad.ravel())[0])
        raise InvalidDataError(
            f"t: F_{order:g}(t) at t = {arr.reshape(-1)[i]!r} (index {i}) is "
            f"{out.ravel()[i]!r}: beyond the range of float64"
        )
    return float(out) if shape == () else out
