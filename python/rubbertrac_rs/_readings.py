"""The readings and limits chosen in Python (the Rust core's are in readings.rs); both are
listed together in ``rubbertrac_rs.READINGS``."""

from typing import Literal, cast

from rubbertrac_rs import _core

#: The core's named readings (readings.rs ``named()``), the defaults of the Python signatures
#: that choose one: read here, declared nowhere in Python.
_CORE_NAMED = dict(_core.named_readings())
DEFAULT_SPECTRUM_LENGTH = cast(
    Literal["xi_perp", "xi_par", "sigma"], _CORE_NAMED["spectrum_length"]
)
DEFAULT_HYSTERESIS_PREFACTOR = _CORE_NAMED["hysteresis_prefactor"]
DEFAULT_THERMAL_CONTACT_LENGTH = cast(
    Literal["xi_par", "lambda_min"], _CORE_NAMED["thermal_contact_length"]
)
DEFAULT_THERMAL_HEAT_AREA = cast(Literal["nominal", "real"], _CORE_NAMED["thermal_heat_area"])
#: The static law of the general brush tire and its constants live in the core (readings.rs
#: StaticLaw, TIRE_STATIC_FIT_DECADES, TIRE_STATIC_MAX_EXPONENT; docs/model.md §6).
DEFAULT_TIRE_STATIC_LAW = cast(Literal["load_exponent", "scaled"], _CORE_NAMED["tire_static_law"])
TIRE_STATIC_FIT_DECADES = dict(_core.readings())["tire_static_fit_decades"]

#: [reading] The descriptor set Track.from_scan gives the friction chain (docs/model.md §1):
#: the spectrum-consistent one, the C_z fit implied by Eq. 9 (Eqs. 11–17 consume the track's
#: spectrum). The Eq. 8 corner fit is kept beside it for reporting (Track.paper_descriptors).
FRICTION_DESCRIPTORS = "eq9"

#: [reading] The summit window of Track.from_scan (docs/model.md §1, "summits on the largest
#: roughness scale") is the ξ∥ of this descriptor set: the Eq. 8 corner, where C_z reaches its
#: plateau (the paper's Fig. 3 ξ∥), whichever set the track carries. The Eq. 9 ξ∥ is the knee
#: of the spectrum, about 4× longer on road tracks; windows that long hold several
#: macro-asperities each (measured on CAPTIF: s = 0.41 instead of 0.76 on station 1).
SUMMIT_WINDOW_DESCRIPTORS = "eq8"

#: [reading] FrictionModel.tire: sliding velocities below this (m/s) are taken at it (at S → 0
#: the slip velocity vanishes, where Eq. 11 has no excitation).
TIRE_MIN_SLIDING_VELOCITY = 1e-4

#: [reading] FrictionModel.tire: decades of pressure below p_m at which μ_k is sampled; below,
#: the law is continued by TIRE_LOW_PRESSURE_RULE.
TIRE_PRESSURE_DECADES = 3.0

#: [reading] FrictionModel.tire, the low-pressure rule (docs/model.md §6): below the lowest
#: pressure node from which the contact holds up to p_m at a slip's sliding velocity (the chain
#: is solved and not confined to the largest scale), μ_k is continued at its value there
#: ("constant": Amontons at the patch edges, where p → 0 and the contact mechanics has no
#: useful answer). The tire is refused if that pressure lies above p_m·TIRE_MIN_HOLDING_RATIO.
TIRE_LOW_PRESSURE_RULE = "constant"
TIRE_MIN_HOLDING_RATIO = 0.1
#: The tire's lowest (flat) node, × p_m: below p_m·10^(−TIRE_PRESSURE_DECADES) μ_k is the
#: value of the lowest sampled node (the constant rule), down to here and, by the tire's own
#: end-slope continuation of a flat end, below.
TIRE_FLOOR_PRESSURE_RATIO = 1e-12

#: FrictionModel.tire: μ_k is sampled at this many sliding velocities per decade (log-spaced
#: between the slowest and the fastest slip of a call, both exact) and interpolated linearly
#: in (ln v, ln μ) for the slips between them, when that is fewer evaluations than one per
#: slip. μ_k(v) of a compound is smooth in ln v; measured on the demo (CAPTIF station 0,
#: built-in compound, 20 m/s, 1001 slips): μ(S) within 1e-5 (9e-6 relative) of sampling
#: every slip, isothermal and with flash heating, at 1/5–1/6 of the time.
TIRE_VELOCITY_NODES_PER_DECADE = 64

PYTHON_READINGS: dict[str, float | str] = {
    "friction_descriptors": FRICTION_DESCRIPTORS,
    "summit_window_descriptors": SUMMIT_WINDOW_DESCRIPTORS,
    "tire_min_sliding_velocity": TIRE_MIN_SLIDING_VELOCITY,
    "tire_pressure_decades": TIRE_PRESSURE_DECADES,
    "tire_low_pressure_rule": TIRE_LOW_PRESSURE_RULE,
    "tire_min_holding_ratio": TIRE_MIN_HOLDING_RATIO,
}
