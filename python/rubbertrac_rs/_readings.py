"""The readings and limits chosen in Python (the Rust core's are in readings.rs); both are
listed together in ``rubbertrac_rs.READINGS``."""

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
#: the tire continues the law as the power law of its lowest nodes.
TIRE_PRESSURE_DECADES = 3.0

#: A_c/A_0 at or above this is full contact, where Eq. 17 (a partial-contact law) no longer
#: holds: such points are reported unsolved (NaN) by FrictionModel.evaluate.
CONTACT_AREA_MAX = 1.0

PYTHON_READINGS: dict[str, float | str] = {
    "friction_descriptors": FRICTION_DESCRIPTORS,
    "summit_window_descriptors": SUMMIT_WINDOW_DESCRIPTORS,
    "tire_min_sliding_velocity": TIRE_MIN_SLIDING_VELOCITY,
    "tire_pressure_decades": TIRE_PRESSURE_DECADES,
    "contact_area_max": CONTACT_AREA_MAX,
}
