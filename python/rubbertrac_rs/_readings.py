"""The readings and limits chosen in Python (the Rust core's are in readings.rs); both are
listed together in ``rubbertrac_rs.READINGS``."""

from typing import Literal, cast

from rubbertrac_rs import _core

#: The core's named readings (readings.rs ``named()``), the defaults of the Python signatures
#: that choose one: read here, declared nowhere in Python.
_CORE_NAMED = dict(_core.named_readings())

#: What DMA data are in (the core's material::units): ordinary or angular frequency, tensile
#: (E = 3G) or shear moduli.
FrequencyUnit = Literal["Hz", "rad/s"]
ModulusKind = Literal["shear", "tensile"]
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

#: [reading] FrictionModel.tire's hand-over (docs/model.md §6): the core's readings.rs
#: (TIRE_MIN_SLIDING_VELOCITY, TIRE_PRESSURE_DECADES, TIRE_LOW_PRESSURE_RULE with
#: TIRE_MIN_HOLDING_RATIO, TIRE_FLOOR_PRESSURE_RATIO, TIRE_VELOCITY_NODES_PER_DECADE).
_CORE_NUMBERS = dict(_core.readings())
TIRE_MIN_SLIDING_VELOCITY = _CORE_NUMBERS["tire_min_sliding_velocity"]
TIRE_PRESSURE_DECADES = _CORE_NUMBERS["tire_pressure_decades"]

PYTHON_READINGS: dict[str, float | str] = {
    "friction_descriptors": FRICTION_DESCRIPTORS,
    "summit_window_descriptors": SUMMIT_WINDOW_DESCRIPTORS,
}
