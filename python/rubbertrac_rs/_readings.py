"""The readings and limits chosen in Python (the Rust core's are in readings.rs); both are
listed together in ``rubbertrac_rs.READINGS``."""

#: [reading] FrictionModel.tire: sliding velocities below this (m/s) are taken at it (at S → 0
#: the slip velocity vanishes, where Eq. 11 has no excitation).
TIRE_MIN_SLIDING_VELOCITY = 1e-4

#: [reading] FrictionModel.tire: decades of pressure below p_m at which μ_k is sampled; below,
#: the tire continues the law as the power law of its lowest nodes.
TIRE_PRESSURE_DECADES = 3.0

#: A_c/A_0 at or above this is full contact, where Eq. 17 (a partial-contact law) no longer
#: holds: such points are reported unsolved (NaN) by FrictionModel.evaluate.
CONTACT_AREA_MAX = 1.0

PYTHON_READINGS = {
    "tire_min_sliding_velocity": TIRE_MIN_SLIDING_VELOCITY,
    "tire_pressure_decades": TIRE_PRESSURE_DECADES,
    "contact_area_max": CONTACT_AREA_MAX,
}
