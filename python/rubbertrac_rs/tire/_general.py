"""The brush model with any local friction law μ(p) or μ(p, v_s), integrated over the patch.

docs/model.md §6, "beyond the paper": instead of the power law μ_0 (p/p_m)^(−n), the kinetic
coefficient of the sliding zone is any positive law of the pressure — a table, a callable,
or the full friction model of a later module as a vectorised callable of pressure and
sliding velocity with v_s = S v_x (μ–slip curves that depend on vehicle speed, Fig. 2).
"""

from __future__ import annotations

from collections.abc import Callable
from types import SimpleNamespace
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidDataError, InvalidParameterError
from rubbertrac_rs._immutable import Immutable
from rubbertrac_rs._readings import DEFAULT_TIRE_STATIC_LAW
from rubbertrac_rs._validation import as_float_array, integer, positive, real
from rubbertrac_rs.tire._brush import (
    BrushCurve,
    BrushPeak,
    as_slips,
    curve_from_arrays,
    peak_from_result,
)

__all__ = ["GeneralBrushTire"]

#: Slips per call of a velocity-dependent callable (its arrays are rows × pressure nodes).
SLIPS_PER_CALL = 2048


def _checked_values(name: str, values: Any, shape: tuple[int, ...], where: str) -> NDArray[Any]:
    """The values a law returned, broadcast to ``shape`` and checked by the core (finite
    friction coefficients > 0)."""
    try:
        arr = np.broadcast_to(np.asarray(values, dtype=np.float64), shape)
    except (ValueError, TypeError) as e:
        raise InvalidDataError(
            f"{name}: the law returned values that do not fit the {shape} {where} ({e})"
        ) from None
    _core.check_law_values(arr, where)
    return arr


class GeneralBrushTire(Immutable):
    """A brush tire whose local kinetic friction is any law μ(p) or μ(p, v_s) (docs/model.md §6).

    The geometry, stiffness, pressure distribution and slip are those of :class:`BrushTire`
    (Eqs. 18–20, 24–26); the sliding stress is μ(p) p and the static limit μ_st(p) p with
    the reading of :func:`static_law` (by default μ_st = μ_s (p/p_m)^(−n_s), n_s ≥ 0 the load
    exponent of the kinetic law at the slip's speed). With μ = μ_0 (p/p_m)^(−n)
    this is exactly :class:`BrushTire` (tested: 1e-10 relative).

    Parameters
    ----------
    load, contact_length, width, kx : float
        F_z (N), l (m), w (m), k_x (N/m³), each finite and > 0.
    mu : callable or (pressure, mu) pair of arrays
        The local kinetic friction coefficient:

        * a table ``(pressure, mu)``: pressures in Pa, strictly increasing, finite, > 0,
          reaching at least p_m; μ finite and > 0. Used at its own nodes up to p_m (beyond it
          dropped, μ(p_m) interpolated linearly in log–log).
        * a callable ``mu(pressure)`` (``vehicle_speed`` None), or ``mu(pressure, velocity)``
          (``vehicle_speed`` given): called with float64 arrays of equal shape — pressure in Pa,
          velocity the sliding velocity v_s = S v_x in m/s, one row per slip — and returning an
          array of that shape (or broadcastable to it) of finite values > 0. It is called in
          Python, vectorised, once for the whole grid (a velocity-dependent law: once per
          ``SLIPS_PER_CALL`` slips), never from the parallel Rust kernel. This is the
          interface for a friction model such as μ_k(σ0, v) of docs/model.md §4: pass
          ``lambda p, v: model(p, v).mu`` with the temperature fixed inside.
    mu_s : float
        Static coefficient at p = p_m, > 0.
    vehicle_speed : float or None
        v_x in m/s, > 0, for a velocity-dependent callable; None for μ(p).
    pressure_grid : array_like or None
        The nodes at which a callable is sampled (Pa, strictly increasing, > 0, reaching p_m;
        nodes above p_m are dropped and p_m itself is added). Default: 40 log-spaced nodes per
        decade over 6 decades below p_m (the core's ``tire::law::PRESSURE_DECADES``; PCHIP in
        log–log between them is exact for a power law and within ~1e-7 for a law whose slope
        changes by 0.5 per decade).
    static_law : {"load_exponent", "scaled"}
        **[reading]** How the static limit follows from the kinetic law (see
        :func:`static_law`): the paper's power law with the kinetic law's load exponent
        (default; a stick zone at the leading edge and a continuous μ(S) for any law), or
        the kinetic law's own shape scaled to μ_s at p_m.

    Attributes
    ----------
    load, contact_length, width, kx, mu_s, vehicle_speed : float
        The parameters (vehicle_speed may be None).
    p_m : float
        Peak pressure 3F_z/(2wl) in Pa (Eq. 25).
    C_s, critical_adhesional_slip, critical_slip : float
        Eqs. 29, 31, 36 as for :class:`BrushTire`.

    Notes
    -----
    Numerics (rubbertrac_core::tire::general): between the nodes ln μ is interpolated over
    ln p by PCHIP (monotone, exact for a power law), below the lowest node continued as a power
    law with the end slope. Per slip, the breakaway point α_a is the first x where the stick
    stress k_x S_a x l reaches μ_st(p(x)) p(x): a scan of 641 points uniform in ln(x/(1 − x))
    over 4e-18 … 1 − 4e-18, refined by the Illinois method to rounding (a first crossing that
    enters and leaves within one scan cell is not seen). The sliding force
    (3/2) ∫_{α_a}^1 μ(p(x)) 4x(1 − x) dx (F_x/F_z, Eqs. 24–27) is integrated by tanh–sinh
    quadrature (225 nodes), exponentially convergent despite the (1 − x)^(1−n) end behaviour
    of a power law. Cost: ~15 µs per slip on 2 cores (measured, 10⁴ slips, loaded machine),
    plus the sampling of the law (~15 µs per slip more for a NumPy μ(p, v)).

    Examples
    --------
    >>> import numpy as np, rubbertrac_rs as rt
    >>> law = lambda p, v: 0.9 * (p / 2e5) ** -0.2 * (1 + 0.1 * np.log10(1 + v))
    >>> tire = rt.GeneralBrushTire(4000.0, 0.15, 0.2, 3e7, mu=law, mu_s=1.1, vehicle_speed=20.0)
    >>> c = tire.curve([0.05, 0.2, 1.0])
    >>> [round(float(m), 3) for m in c.mu]
    [0.666, 1.022, 1.081]
    """

    def __init__(
        self,
        load: float,
        contact_length: float,
        width: float,
        kx: float,
        *,
        mu: Callable[..., ArrayLike] | tuple[ArrayLike, ArrayLike],
        mu_s: float,
        vehicle_speed: float | None = None,
        pressure_grid: ArrayLike | None = None,
        static_law: Literal["load_exponent", "scaled"] = DEFAULT_TIRE_STATIC_LAW,
    ) -> None:
        self.static_law = static_law
        # the core checks the geometry (TireGeometry) and μ_s (brush_curve_general below)
        self.load, self.contact_length, self.width, self.kx, self.mu_s = (
            real(n, v)
            for n, v in (
                ("load", load),
                ("contact_length", contact_length),
                ("width", width),
                ("kx", kx),
                ("mu_s", mu_s),
            )
        )
        self.vehicle_speed = (
            None if vehicle_speed is None else positive("vehicle_speed", vehicle_speed)
        )
        # Eqs. 25, 29, 31, 36 have one home, the core's tire geometry (checked there)
        self._geometry = _core.TireGeometry(self.load, self.contact_length, self.width, self.kx)
        pm = self._geometry.peak_pressure
        self.p_m = pm
        if callable(mu):
            self._func: Callable[..., ArrayLike] | None = mu
            given = (
                None if pressure_grid is None else as_float_array("pressure_grid", pressure_grid)
            )
            # the default grid, or the nodes given; the static law's secant node added
            self._p = _core.general_law_grid(pm, given)
            self._table: NDArray[np.float64] | None = None
            if self.vehicle_speed is None:
                vals = _checked_values("mu", mu(self._p.copy()), self._p.shape, "pressure_grid")
                self._table = np.ascontiguousarray(vals, dtype=np.float64)
        else:
            if self.vehicle_speed is not None:
                raise InvalidParameterError(
                    "vehicle_speed: a (pressure, mu) table has no velocity dependence; "
                    "pass a callable mu(pressure, velocity) or vehicle_speed=None"
                )
            if pressure_grid is not None:
                raise InvalidParameterError("pressure_grid: only for a callable mu")
            try:
                p_raw, m_raw = mu
            except (TypeError, ValueError):
                raise InvalidParameterError(
                    "mu must be a callable or a (pressure, mu) pair of arrays, "
                    f"got {type(mu).__name__}"
                ) from None
            self._func = None
            self._p, self._table = _core.general_law_table(
                pm,
                as_float_array("pressure", p_raw, ndim=(1,)),
                as_float_array("mu", m_raw, ndim=(1,)),
            )
        self._ln_p = np.log(self._p)
        # the core checks the static-law name and μ_s now, on a flat law (no slips: no work);
        # the law itself is checked where it is used, by curve()
        self._curve_rows(np.zeros(self._p.size), 1, np.empty(0))
        self._seal()

    def _restore_kernel(self) -> None:
        if not hasattr(self, "_geometry"):
            self._geometry = _core.TireGeometry(self.load, self.contact_length, self.width, self.kx)

    def _curve_rows(self, ln_mu: NDArray[np.float64], rows: int, s: NDArray[np.float64]) -> Any:
        return _core.brush_curve_general(
            self._geometry, self._ln_p, ln_mu, rows, s, self.mu_s, self.static_law
        )

    @property
    def C_s(self) -> float:  # noqa: N802 - the paper's symbol
        """Slip stiffness C_s = w l² k_x/2 in N (Eq. 29)."""
        return self._geometry.slip_stiffness

    @property
    def critical_adhesional_slip(self) -> float:
        """S*_aC = 3μ_s F_z/C_s (Eq. 31), with μ_s the static coefficient at p_m."""
        return self._geometry.critical_adhesional_slip(self.mu_s)

    @property
    def critical_slip(self) -> float:
        """S*_C = S*_aC/(1 + S*_aC) (Eq. 36); full sliding there only for a law without
        pressure dependence."""
        return self._geometry.critical_slip(self.mu_s)

    def _run(self, flat: NDArray[np.float64]) -> Any:
        if self._table is not None:
            return self._curve_rows(np.log(self._table), 1, flat)
        assert self._func is not None and self.vehicle_speed is not None
        parts: list[_core.CurveResult] = []
        for start in range(0, flat.size, SLIPS_PER_CALL):
            s = flat[start : start + SLIPS_PER_CALL]
            # S = 0 has no sliding zone: its row is never used; sample it at the smallest
            # positive speed of the chunk (or v_x) so that the law needs no v = 0.
            v = s * self.vehicle_speed
            pos = v[v > 0]
            v = np.where(v > 0, v, pos.min() if pos.size else self.vehicle_speed)
            shape = (s.size, self._p.size)
            pp = np.ascontiguousarray(np.broadcast_to(self._p, shape))
            vv = np.ascontiguousarray(np.broadcast_to(v[:, None], shape))
            vals = _checked_values("mu", self._func(pp, vv), shape, "(slip, pressure)")
            lk = np.ascontiguousarray(np.log(vals)).reshape(-1)
            parts.append(self._curve_rows(lk, s.size, s))
        if len(parts) == 1:
            return parts[0]
        names = ("mu", "force", "adhesion_ratio", "sliding_ratio", "adhesional_slip")
        return SimpleNamespace(**{k: np.concatenate([getattr(p, k) for p in parts]) for k in names})

    def curve(self, slip: ArrayLike) -> BrushCurve:
        """μ(S) and the split of the patch at every slip (Eqs. 18–27 with the general law).

        Parameters
        ----------
        slip : array_like
            Slips S in [0, 1], any shape.

        Returns
        -------
        BrushCurve

        Raises
        ------
        InvalidDataError
            A slip outside [0, 1] or NaN; the law returning values that are not finite and
            > 0 or of the wrong shape.
        """
        flat, shape = as_slips(slip)
        bad = ~((flat >= 0.0) & (flat <= 1.0))
        if bad.any():
            i = int(np.argmax(bad))
            raise InvalidDataError(f"slip: value {flat[i]} at index {i} is not a slip in [0, 1]")
        return curve_from_arrays(flat, shape, self._run(flat))

    def peak(self, *, points: int = 401, xtol: float = 1e-10) -> BrushPeak:
        """The maximum of μ(S), found numerically.

        μ is evaluated on ``points`` slips (half uniform on [0, 1], half log-spaced from
        1e-4), and the best is refined by Brent's method (the core's minimiser) on its neighbours to
        ``xtol`` in S. ``interior`` is False when the maximum is at S = 1;
        ``critical_slip`` is the first grid slip with α_a = 0, if any (None otherwise).

        Raises
        ------
        InvalidParameterError
            ``points`` < 8 or ``xtol`` not in (0, 0.01].
        """
        p = _core.general_peak(self._run, integer("points", points), real("xtol", xtol))
        return peak_from_result(p, self.load)
