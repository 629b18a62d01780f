"""Calibration of the friction model's constants b and τ_s to measured μ(v) (docs/model.md §3–4)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InsufficientDataError, InvalidDataError, InvalidParameterError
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


def _hat_basis(v: NDArray[np.float64], nodes: NDArray[np.float64]) -> NDArray[np.float64]:
    """B[i, k]: the piecewise-linear interpolant in ln v through the unit vector e_k, constant
    beyond the end nodes (so τ_s(v) = Σ_k τ_k B_k(v) is np.interp of the τ_k in ln v)."""
    lv, ln = np.log(v), np.log(nodes)
    eye = np.eye(nodes.size)
    return np.column_stack([np.interp(lv, ln, eye[k]) for k in range(nodes.size)])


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
    if not np.all(np.isfinite(y)):
        raise InvalidDataError("mu: values must be finite")
    if y.size < 3:
        raise InsufficientDataError(f"mu: {y.size} points; the fit of b and tau_s needs at least 3")
    if not np.all(np.broadcast_to(r.solved, shape)):
        raise InvalidDataError("pressure: the chain has no solution at some points")
    p = np.broadcast_to(np.asarray(pressure, dtype=float), shape).ravel()
    h = np.broadcast_to(r.mu_hys, shape).ravel()
    a = np.broadcast_to(r.contact_area, shape).ravel() / p
    if sigma is None:
        w = np.ones_like(y)
    else:
        try:
            s = np.broadcast_to(as_float_array("sigma", sigma), shape).ravel()
        except ValueError:
            raise InvalidDataError(
                f"sigma of shape {np.shape(sigma)} does not broadcast to the data's {shape}"
            ) from None
        if not np.all(np.isfinite(s) & (s > 0)):
            raise InvalidDataError("sigma: uncertainties must be finite and > 0")
        w = 1.0 / s
    if tau_s_velocities is not None:
        nodes = as_float_array("tau_s_velocities", tau_s_velocities, ndim=(1,))
        if (
            nodes.size < 2
            or not np.all(np.isfinite(nodes) & (nodes > 0))
            or np.any(np.diff(nodes) <= 0)
        ):
            raise InvalidDataError(
                "tau_s_velocities: at least 2 finite velocities > 0, strictly increasing"
            )
        v_pts = np.broadcast_to(np.asarray(velocity, dtype=float), shape).ravel()
        return _calibrate_law(
            track,
            material,
            hysteresis_prefactor,
            y,
            w,
            sigma is not None,
            h,
            a,
            _hat_basis(v_pts, nodes),
            nodes,
            shape,
            r,
        )
    x = np.column_stack([h, a])
    xs = x * w[:, None]
    ys = y * w
    # columns scaled to unit norm for the conditioning of the normal equations
    norms = np.linalg.norm(xs, axis=0)
    if not np.all(norms > 0):
        raise InsufficientDataError("mu: the points carry no hysteresis or no adhesion term")
    u = xs / norms
    if np.linalg.cond(u) > 1e8:
        raise InsufficientDataError(
            "mu: hysteresis and adhesion terms are proportional over these points; "
            "measure over a wider range of velocity or pressure to separate b and tau_s"
        )
    coef, *_ = np.linalg.lstsq(u, ys, rcond=None)
    b, tau = coef / norms
    at_bound = bool(tau < 0)
    cov: NDArray[np.float64] = np.zeros((2, 2))
    dof = max(y.size - 2, 1)
    if at_bound:
        tau = 0.0
        b = float(ys @ xs[:, 0] / (xs[:, 0] @ xs[:, 0]))
        res_w = ys - xs[:, 0] * b
        s2 = 1.0 if sigma is not None else float(res_w @ res_w) / max(y.size - 1, 1)
        cov[0, 0] = s2 / float(xs[:, 0] @ xs[:, 0])
    else:
        res_w = ys - xs @ np.array([b, tau])
        s2 = 1.0 if sigma is not None else float(res_w @ res_w) / dof
        cov = np.asarray(s2 * np.linalg.inv(xs.T @ xs), dtype=np.float64)
    if not b > 0:
        raise InvalidParameterError(
            f"b: the data give b = {b:.4g} <= 0; the hysteresis term cannot explain them"
        )
    model = FrictionModel(
        track, material, tau_s=float(tau), b=float(b), hysteresis_prefactor=hysteresis_prefactor
    )
    resid = y - (b * h + tau * a)
    return Calibration(
        b=float(b),
        tau_s=float(tau),
        b_stderr=math.sqrt(max(cov[0, 0], 0.0)),
        tau_s_stderr=math.sqrt(max(cov[1, 1], 0.0)),
        covariance=cov,
        tau_s_at_bound=at_bound,
        residuals=resid.reshape(shape),
        rms=float(np.sqrt(np.mean(resid**2))),
        model=model,
        extrapolated=int(np.count_nonzero(np.broadcast_to(r.extrapolated, shape))),
    )


def _calibrate_law(
    track: Track,
    material: MasterCurve,
    hysteresis_prefactor: str | float,
    y: NDArray[np.float64],
    w: NDArray[np.float64],
    absolute: bool,
    h: NDArray[np.float64],
    a: NDArray[np.float64],
    basis: NDArray[np.float64],
    nodes: NDArray[np.float64],
    shape: tuple[int, ...],
    r: Any,
) -> Calibration:
    """The τ_s(v) branch of :func:`calibrate`: NNLS over (b, τ_1 … τ_K)."""
    x = np.column_stack([h, a[:, None] * basis])
    xs = x * w[:, None]
    ys = y * w
    if y.size < x.shape[1] + 1:
        raise InsufficientDataError(
            f"mu: {y.size} points for {x.shape[1]} parameters (b and {nodes.size} node values)"
        )
    norms = np.linalg.norm(xs, axis=0)
    if not np.all(norms > 0):
        raise InsufficientDataError(
            "tau_s_velocities: some node has no measured velocity near it (its column is 0)"
        )
    u = np.ascontiguousarray(xs / norms)
    coef_u = _core.nnls(u, np.ascontiguousarray(ys)).x
    coef = coef_u / norms
    b, taus = float(coef[0]), coef[1:]
    if not b > 0:
        raise InvalidParameterError(
            f"b: the data give b = {b:.4g} <= 0; the hysteresis term cannot explain them"
        )
    free = coef > 0
    res_w = ys - xs @ coef
    dof = max(y.size - int(free.sum()), 1)
    s2 = 1.0 if absolute else float(res_w @ res_w) / dof
    cov = np.zeros((coef.size, coef.size))
    xa = xs[:, free]
    if np.linalg.cond(xa) > 1e12:
        raise InsufficientDataError(
            "mu: b and the node values of tau_s are not separated by these points"
        )
    cov[np.ix_(free, free)] = s2 * np.linalg.inv(xa.T @ xa)
    law = _TauLaw(nodes.copy(), taus.copy())
    model = FrictionModel(
        track, material, tau_s=law, b=b, hysteresis_prefactor=hysteresis_prefactor
    )
    resid = y - x @ coef
    return Calibration(
        b=b,
        tau_s=math.nan,
        b_stderr=math.sqrt(max(cov[0, 0], 0.0)),
        tau_s_stderr=math.nan,
        covariance=cov,
        tau_s_at_bound=bool(np.any(taus == 0)),
        residuals=resid.reshape(shape),
        rms=float(np.sqrt(np.mean(resid**2))),
        model=model,
        extrapolated=int(np.count_nonzero(np.broadcast_to(r.extrapolated, shape))),
        tau_s_velocities=nodes.copy(),
        tau_s_values=taus.copy(),
        tau_s_values_stderr=np.sqrt(np.maximum(np.diag(cov)[1:], 0.0)),
    )
