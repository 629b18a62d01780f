"""Calibration of the friction model's constants b and τ_s to measured μ(v) (docs/model.md §3–4)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidDataError
from rubbertrac_rs._validation import as_float_array
from rubbertrac_rs.friction._model import FrictionModel
from rubbertrac_rs.material._master import MasterCurve
from rubbertrac_rs.surface._track import Track

__all__ = ["Calibration", "calibrate"]


@dataclass(frozen=True, eq=False)
class Calibration:
    """b and τ_s fitted to measured friction coefficients.

    Attributes
    ----------
    b : float
        Penetration factor of Eq. 12.
    tau_s : float
        Interfacial shear strength in Pa (Eq. 16).
    b_stderr, tau_s_stderr : float
        Standard errors (from ``sigma`` if given, else scaled by the residual variance, as
        ``scipy.optimize.curve_fit`` with ``absolute_sigma`` set accordingly).
    covariance : ndarray, shape (2, 2)
        Covariance of (b, τ_s); the τ_s row and column are 0 when τ_s sits at its bound 0.
    tau_s_at_bound : bool
        The unconstrained fit gave τ_s < 0; τ_s = 0 was imposed and b refitted alone.
    residuals : ndarray
        μ_measured − μ_model at the points.
    rms : float
        rms of the residuals.
    model : FrictionModel
        The model with the fitted b and τ_s.
    tau_s_velocities, tau_s_values, tau_s_values_stderr : ndarray or None
        With ``tau_s_velocities=`` given: the nodes v_k (m/s) and the fitted τ_s(v_k) (Pa)
        of the law τ_s(v), linear in ln v between the nodes and constant beyond them, with
        their standard errors (then ``tau_s`` and ``tau_s_stderr`` are NaN and
        ``covariance`` is that of (b, τ_1 … τ_K)). None for a constant τ_s.
    extrapolated : int
        Number of points whose excitation window left a tabulated master curve built with
        ``extrapolate=True`` (their moduli, and so the fit, rest on its end-slope
        continuation); 0 for a Prony series.
    """

    b: float
    tau_s: float
    b_stderr: float
    tau_s_stderr: float
    covariance: NDArray[np.float64]
    tau_s_at_bound: bool
    residuals: NDArray[np.float64]
    rms: float
    model: FrictionModel
    extrapolated: int = 0
    tau_s_velocities: NDArray[np.float64] | None = None
    tau_s_values: NDArray[np.float64] | None = None
    tau_s_values_stderr: NDArray[np.float64] | None = None


class _TauLaw:
    """τ_s(v) = the τ_k interpolated linearly in ln v, constant beyond the nodes (picklable,
    unlike a lambda)."""

    def __init__(self, nodes: NDArray[np.float64], values: NDArray[np.float64]) -> None:
        self.nodes, self.values = nodes, values

    def __call__(self, v: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.interp(np.log(v), np.log(self.nodes), self.values)


def calibrate(
    track: Track,
    material: MasterCurve,
    pressure: ArrayLike,
    velocity: ArrayLike,
    temperature: ArrayLike,
    mu: ArrayLike,
    *,
    sigma: ArrayLike | None = None,
    hysteresis_prefactor: str | float = "pi",
    tau_s_velocities: ArrayLike | None = None,
) -> Calibration:
    r"""Fit b (Eq. 12) and τ_s (Eq. 16) — a constant or a law τ_s(v) — to measured μ at
    (σ0, v, T) points.

    μ_k = μ_hys + μ_adh is linear in both constants: μ_hys ∝ <δ> = b σ F_1(t) and
    μ_adh = τ_s A_c/(A_0 σ0), while the gap, λ_min and A_c/A_0 do not depend on them. So
    μ_i = b H_i + τ_s A_i with H_i = μ_hys(b = 1) and A_i = (A_c/A_0)_i/σ0_i from one
    evaluation of the chain, and (b, τ_s) is the (weighted) linear least-squares solution,
    with the covariance of the normal equations. τ_s ≥ 0 is enforced (fit of b alone with
    τ_s = 0, flagged) and b > 0 is required.

    Parameters
    ----------
    track, material : Track, MasterCurve
        As for :class:`FrictionModel`.
    pressure, velocity, temperature : array_like
        The measurement conditions (Pa, m/s, °C), broadcast together.
    mu : array_like
        Measured friction coefficients, broadcast with the conditions; at least 3 points.
    sigma : array_like, optional
        Standard uncertainties of ``mu`` (> 0): weights 1/σ² and absolute errors. Default:
        equal weights, errors scaled by the residual variance.
    hysteresis_prefactor : {"pi", "printed"} or float
        c_H (see :class:`FrictionModel`); b absorbs any other choice.
    tau_s_velocities : array_like, optional
        Nodes v_1 < … < v_K (m/s, > 0, K ≥ 2) of a velocity-dependent τ_s(v), linear in ln v
        between them and constant beyond: μ_i = b H_i + A_i Σ_k τ_k B_k(v_i) stays linear,
        and (b, τ_1 … τ_K) ≥ 0 is the non-negative least-squares solution (the Rust NNLS of
        :meth:`MasterCurve.fit_prony`); ``.model`` then carries the fitted law.

    Returns
    -------
    Calibration

    Raises
    ------
    InvalidDataError
        Non-finite μ, σ ≤ 0, shapes that do not broadcast, points without a solution.
    InsufficientDataError
        Fewer than 3 points, or data that cannot separate b from τ_s (H and A proportional).
    InvalidParameterError
        The data give b ≤ 0 (hysteresis cannot explain them with a positive penetration).
    """
    probe = FrictionModel(
        track, material, tau_s=1.0, b=1.0, hysteresis_prefactor=hysteresis_prefactor
    )
    m = as_float_array("mu", mu, allow_empty=True)
    m = m.reshape(np.shape(mu))
    r = probe.evaluate(pressure, velocity, temperature)
    try:
        shape = np.broadcast_shapes(np.shape(r.mu), m.shape)
    except ValueError:
        raise InvalidDataError(
            f"mu of shape {m.shape} does not broadcast against the points of shape {np.shape(r.mu)}"
        ) from None
    y = np.broadcast_to(m, shape).ravel()
    if y.size and not np.all(np.broadcast_to(r.solved, shape)):
        raise InvalidDataError("pressure: the chain has no solution at some points")
    p = np.broadcast_to(np.asarray(pressure, dtype=float), shape).ravel()
    h = np.ascontiguousarray(np.broadcast_to(r.mu_hys, shape).ravel())
    a = np.ascontiguousarray(np.broadcast_to(r.contact_area, shape).ravel() / p)
    s = None
    if sigma is not None:
        try:
            s = np.broadcast_to(as_float_array("sigma", sigma), shape).ravel()
        except ValueError:
            raise InvalidDataError(
                f"sigma of shape {np.shape(sigma)} does not broadcast to the data's {shape}"
            ) from None
    nodes = v_pts = None
    if tau_s_velocities is not None:
        nodes = as_float_array("tau_s_velocities", tau_s_velocities, ndim=(1,))
        v_pts = np.broadcast_to(np.asarray(velocity, dtype=float), shape).ravel()
    c = _core.calibrate_fit(
        h,
        a,
        np.ascontiguousarray(y),
        None if s is None else np.ascontiguousarray(s),
        nodes,
        None if v_pts is None else np.ascontiguousarray(v_pts),
    )
    cov = c.covariance
    law = None if nodes is None else _TauLaw(nodes.copy(), c.tau_s.copy())
    tau = float(c.tau_s[0]) if law is None else law
    model = FrictionModel(
        track, material, tau_s=tau, b=c.b, hysteresis_prefactor=hysteresis_prefactor
    )
    return Calibration(
        b=c.b,
        tau_s=math.nan if law is not None else float(c.tau_s[0]),
        b_stderr=math.sqrt(max(cov[0, 0], 0.0)),
        tau_s_stderr=math.nan if law is not None else math.sqrt(max(cov[1, 1], 0.0)),
        covariance=cov,
        tau_s_at_bound=c.at_bound,
        residuals=c.residuals.reshape(shape),
        rms=c.rms,
        model=model,
        extrapolated=int(np.count_nonzero(np.broadcast_to(r.extrapolated, shape))),
        tau_s_velocities=None if nodes is None else nodes.copy(),
        tau_s_values=None if law is None else c.tau_s.copy(),
        tau_s_values_stderr=None if law is None else np.sqrt(np.maximum(np.diag(cov)[1:], 0.0)),
    )
