"""Frictional heating: the flash temperature of a sliding contact (docs/model.md §8)."""

from __future__ import annotations

from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidParameterError
from rubbertrac_rs._immutable import Immutable
from rubbertrac_rs._readings import DEFAULT_THERMAL_CONTACT_LENGTH, DEFAULT_THERMAL_HEAT_AREA
from rubbertrac_rs._validation import broadcast

__all__ = ["FlashTemperature"]

_DEFAULTS = dict(_core.flash_defaults())


def _number(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float | np.floating | np.integer):
        raise InvalidParameterError(f"{name} must be a number, got {value!r}")
    return float(value)


class FlashTemperature(Immutable):
    r"""Frictional heating of the contact: the flash temperature (docs/model.md §8).

    Pass it to :class:`FrictionModel` (``thermal=``) to evaluate μ_k at the contact temperature
    T_c = T_bulk + ΔT(μ_k(σ0, v, T_c)), the ``temperature`` of :meth:`FrictionModel.evaluate`
    being the bulk temperature T_bulk. Friction dissipates q = μ_k σ0 v (W/m² of nominal area)
    on a contact of length ℓ_c that the rubber crosses in t_c = ℓ_c/v. Rubber and road share the
    interface temperature; each body i takes the heat in proportion to its conductance

    .. math::

        h_i = \frac{2 k_i}{\ell_c} \sqrt{1 + \frac{\pi}{4} \mathrm{Pe}_i},
        \qquad \mathrm{Pe}_i = \frac{v \ell_c}{4 \kappa_i},
        \qquad \Delta T = \frac{q}{h_\mathrm{rubber} + h_\mathrm{road}},

    κ_i = k_i/ρc_i. This is the maximum (trailing-edge) temperature of a uniform circular
    source of diameter ℓ_c in the all-Péclet form of Tian & Kennedy (1994), 1/ΔT² summed over
    the two exact limits: at high Péclet number (v ℓ_c ≫ κ, every tire slip speed)
    ΔT = 2 q √t_c/(√π (e_rubber + e_road)) with the effusivities e = √(k ρc) (Jaeger 1942); at
    low Péclet number the stationary disc, ΔT = q ℓ_c/(2 (k_rubber + k_road)). As v → 0,
    q ∝ v and ΔT → 0: the isothermal model is recovered.

    **[reading] The one scale** (in ``rubbertrac_rs.READINGS``: ``thermal_contact_length``,
    ``thermal_heat_area``): ℓ_c = ξ∥ by default, the macro-asperity scale of the track (the
    heat of hysteresis is generated in the rubber deformed at that scale), and q spread over
    the nominal area. ΔT scales as √ℓ_c at tire speeds, so this reading sets the level of the
    heating: ``contact_length="lambda_min"`` (micrometres instead of centimetres) gives a ΔT
    about 20× smaller at 30 m/s, and the Eq. 9 ξ∥ of a measured track (the knee of its
    spectrum) is about 4× its Eq. 8 corner length, i.e. 2× in ΔT. ``heat_area="real"`` needs
    the spot size (``"lambda_min"`` or a length), not ξ∥.

    **Valid domain.** One contact passage: the rubber enters the contact cold (at T_bulk) and
    crosses it once in t_c = ℓ_c/v, both surfaces seeing the source move at v. Heat that
    accumulates over many passages — a locked wheel, whose rubber stays in the patch, or the
    tread's running temperature — is not modelled: the caller gives T_bulk.

    Parameters
    ----------
    rubber_conductivity : float
        k of the tread rubber, W/(m K), finite and > 0. Default 0.25 (filled tread
        compounds: 0.2–0.3).
    rubber_heat_capacity : float
        ρc of the tread rubber, J/(m³ K), finite and > 0. Default 1.9e6 (ρ ≈ 1150 kg/m³,
        c ≈ 1650 J/(kg K)).
    road_effusivity : float, optional
        e = √(k ρc) of the road, W s^½/(m² K), finite and > 0. Default 1800 (asphalt and
        stone: 1500–2000) unless ``road_conductivity`` is given.
    road_conductivity : float, optional
        k of the road, W/(m K): the road by (k, ρc) instead of (e, ρc); not together with
        ``road_effusivity``.
    road_heat_capacity : float
        ρc of the road, J/(m³ K), finite and > 0. Default 2.0e6 (asphalt concrete). With an
        effusivity it fixes the road's conductivity e²/ρc, which only low Péclet numbers need.
    contact_length : {"xi_par", "lambda_min"} or float
        ℓ_c **[reading]**: ξ∥ of the track (default), λ_min of each point (ξ∥ where the
        contact is confined), or a length in metres (finite, > 0).
    heat_area : {"nominal", "real"}
        Where q flows **[reading]**: over the nominal area (default), or concentrated on the
        real contact, q/(A_c/A_0) on spots of size ℓ_c.
    tolerance : float
        Tolerance of T_c in K (finite, > 0; default 1e-12): the fixed point is solved by
        Brent's method until its bracket or its residual |T_c − T_bulk − ΔT| is this small.

    Raises
    ------
    InvalidParameterError
        A conductivity, heat capacity, effusivity, length or tolerance that is not finite and
        > 0; an unknown name; ``road_effusivity`` together with ``road_conductivity``.

    Notes
    -----
    Valid domain: one scale (Persson 2006 gives a multi-scale version); the heat is taken to
    stay near the surface of a half-space (t_c short beside the tread block's time in the
    footprint). The fixed point is refused (``ConvergenceError`` naming the point) where T_c
    would leave the compound's valid temperatures or rise more than 300 K.

    References
    ----------
    .. [1] J. C. Jaeger, Moving sources of heat and the temperature at sliding contacts,
       *J. Proc. R. Soc. N. S. W.* 76 (1942) 203–224.
    .. [2] X. Tian, F. E. Kennedy, Maximum and average flash temperatures in sliding contacts,
       *J. Tribol.* 116 (1994) 167–174.
    .. [3] J. A. Greenwood, An interpolation formula for flash temperatures, *Wear* 150
       (1991) 153–158.
    .. [4] H. Blok, Theoretical study of temperature rise at surfaces of actual contact under
       oiliness lubricating conditions, *Proc. Gen. Discuss. Lubrication*, IMechE 2 (1937)
       222–235. (The partition by equal surface temperatures.)

    Examples
    --------
    >>> import numpy as np, rubbertrac_rs as rt
    >>> th = rt.FlashTemperature()
    >>> q = 1.0 * 3e5 * 1.0                     # μ_k σ0 v at 1 m/s, W/m²
    >>> dt = th.temperature_rise(q, 1.0, 4.2e-3)
    >>> e = np.sqrt(0.25 * 1.9e6)
    >>> high_pe = 2 * q * np.sqrt(4.2e-3 / 1.0) / (np.sqrt(np.pi) * (e + 1800.0))
    >>> bool(abs(dt / high_pe - 1) < 1e-3), round(float(dt), 2)
    (True, 8.81)
    >>> sbr = rt.representative_compound()
    >>> track = rt.Track(2.22, 0.78e-3, 14.3e-3, model="eq9")
    >>> hot = rt.FrictionModel(track, sbr, tau_s=1e6, thermal=th).evaluate(3e5, 1.0, 20.0)
    >>> bool(hot.contact_temperature > 20.0), bool(hot.temperature_rise > 0)
    (True, True)
    """

    __slots__ = (
        "_kernel",
        "_sealed",
        "contact_length",
        "heat_area",
        "road_conductivity",
        "road_effusivity",
        "road_heat_capacity",
        "rubber_conductivity",
        "rubber_heat_capacity",
        "tolerance",
    )

    rubber_conductivity: float
    rubber_heat_capacity: float
    road_effusivity: float | None
    road_conductivity: float | None
    road_heat_capacity: float
    contact_length: str | float
    heat_area: str
    tolerance: float
    _kernel: _core.FlashKernel

    def __init__(
        self,
        rubber_conductivity: float = _DEFAULTS["rubber_conductivity"],
        rubber_heat_capacity: float = _DEFAULTS["rubber_heat_capacity"],
        road_effusivity: float | None = None,
        *,
        road_conductivity: float | None = None,
        road_heat_capacity: float = _DEFAULTS["road_heat_capacity"],
        contact_length: Literal["xi_par", "lambda_min"] | float = DEFAULT_THERMAL_CONTACT_LENGTH,
        heat_area: Literal["nominal", "real"] = DEFAULT_THERMAL_HEAT_AREA,
        tolerance: float = _DEFAULTS["tolerance"],
    ) -> None:
        kc = None if road_conductivity is None else _number("road_conductivity", road_conductivity)
        if road_effusivity is None and kc is None:
            road_effusivity = _DEFAULTS["road_effusivity"]
        eff = None if road_effusivity is None else _number("road_effusivity", road_effusivity)
        if isinstance(contact_length, str):
            name, length = contact_length, 0.0
            stored: str | float = contact_length
        else:
            name, length = None, _number("contact_length", contact_length)
            stored = length
        if not isinstance(heat_area, str):
            raise InvalidParameterError(f"heat_area must be 'nominal' or 'real', got {heat_area!r}")
        values = {
            "rubber_conductivity": _number("rubber_conductivity", rubber_conductivity),
            "rubber_heat_capacity": _number("rubber_heat_capacity", rubber_heat_capacity),
            "road_heat_capacity": _number("road_heat_capacity", road_heat_capacity),
            "tolerance": _number("tolerance", tolerance),
        }
        kernel = _core.FlashKernel(
            values["rubber_conductivity"],
            values["rubber_heat_capacity"],
            kc,
            eff,
            values["road_heat_capacity"],
            name,
            length,
            heat_area,
            values["tolerance"],
        )
        for k, v in values.items():
            object.__setattr__(self, k, v)
        object.__setattr__(self, "road_effusivity", eff)
        object.__setattr__(self, "road_conductivity", kc)
        object.__setattr__(self, "contact_length", stored)
        object.__setattr__(self, "heat_area", heat_area)
        object.__setattr__(self, "_kernel", kernel)
        self._seal()

    def _arguments(self) -> dict[str, Any]:
        return {
            "rubber_conductivity": self.rubber_conductivity,
            "rubber_heat_capacity": self.rubber_heat_capacity,
            "road_effusivity": self.road_effusivity,
            "road_conductivity": self.road_conductivity,
            "road_heat_capacity": self.road_heat_capacity,
            "contact_length": self.contact_length,
            "heat_area": self.heat_area,
            "tolerance": self.tolerance,
        }

    def _reconstruct(self) -> tuple[Any, tuple[Any, ...], dict[str, Any], dict[str, Any]]:
        return (FlashTemperature, (), self._arguments(), {})

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, FlashTemperature):
            return NotImplemented
        return self._arguments() == other._arguments()

    def __hash__(self) -> int:
        return hash(tuple(self._arguments().items()))

    def __repr__(self) -> str:
        road = (
            f"road_conductivity={self.road_conductivity}"
            if self.road_conductivity is not None
            else f"road_effusivity={self.road_effusivity}"
        )
        return (
            f"FlashTemperature(rubber_conductivity={self.rubber_conductivity}, "
            f"rubber_heat_capacity={self.rubber_heat_capacity}, {road}, "
            f"road_heat_capacity={self.road_heat_capacity}, "
            f"contact_length={self.contact_length!r}, heat_area={self.heat_area!r}, "
            f"tolerance={self.tolerance})"
        )

    @property
    def effusivities(self) -> tuple[float, float]:
        """(e_rubber, e_road) = √(k ρc) of each body, W s^½/(m² K)."""
        return self._kernel.effusivities()

    @property
    def road_properties(self) -> tuple[float, float]:
        """(k, ρc) of the road, W/(m K) and J/(m³ K) (k = e²/ρc when given by effusivity)."""
        return self._kernel.bodies()[1]

    def _broadcast(self, named: list[tuple[str, ArrayLike]]) -> tuple[list[Any], tuple[int, ...]]:
        arrays, shape = broadcast(named)
        flat = [np.ascontiguousarray(np.broadcast_to(a, shape)).reshape(-1) for a in arrays]
        return flat, shape

    def temperature_rise(
        self, flux: ArrayLike, velocity: ArrayLike, contact_length: ArrayLike
    ) -> Any:
        """The maximum surface temperature rise ΔT = q/(h_rubber + h_road), in K.

        The closed form of the class docstring, broadcast like a NumPy ufunc.

        Parameters
        ----------
        flux : array_like
            Heat flux q on the contact, W/m², finite and ≥ 0 (μ_k σ0 v for the nominal area).
        velocity : array_like
            Sliding velocity v, m/s, finite and > 0.
        contact_length : array_like
            ℓ_c, m, finite and > 0.

        Returns
        -------
        ndarray or float
            ΔT in K, with the broadcast shape (a NumPy scalar for scalar inputs).

        Raises
        ------
        InvalidDataError
            Values outside their domain or shapes that do not broadcast.
        """
        (q, v, ell), shape = self._broadcast(
            [("flux", flux), ("velocity", velocity), ("contact_length", contact_length)]
        )
        return self._kernel.rise(q, v, ell).reshape(shape)[()]

    def rubber_share(self, velocity: ArrayLike, contact_length: ArrayLike) -> Any:
        """The share of the friction heat that enters the rubber, h_rubber/(h_rubber + h_road).

        e_rubber/(e_rubber + e_road) at high Péclet number and k_rubber/(k_rubber + k_road) at
        low; the road takes the rest.

        Parameters
        ----------
        velocity : array_like
            Sliding velocity v, m/s, finite and > 0.
        contact_length : array_like
            ℓ_c, m, finite and > 0.

        Returns
        -------
        ndarray or float
            The share in (0, 1), with the broadcast shape.

        Raises
        ------
        InvalidDataError
            Values outside their domain or shapes that do not broadcast.
        """
        (v, ell), shape = self._broadcast(
            [("velocity", velocity), ("contact_length", contact_length)]
        )
        return self._kernel.rubber_share(v, ell).reshape(shape)[()]


def _rebuild(arguments: dict[str, Any]) -> FlashTemperature:
    """A FlashTemperature from a pickle written before the one scheme of ``_immutable``."""
    return FlashTemperature(**arguments)
