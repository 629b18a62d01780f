"""Contact mechanics on self-affine tracks (MODEL.md §2–3): GW functions, gap, λ_min, A_c/A_0."""

from types import MappingProxyType

from rubbertrac_rs import _core
from rubbertrac_rs._readings import PYTHON_READINGS
from rubbertrac_rs.contact._gw import (
    HeightDistribution,
    gw,
)

#: Every **[reading]** of MODEL.md that the contact and friction kernels use, by name, as the
#: Rust core holds them in one place (``rust/rubbertrac-core/src/readings.rs``): the Eq. 13
#: prefactor 0.53, Eq. 15's 0.09π (the lost symbol read as π), Eq. 17's 808 (both lost symbols
#: π, cancelled), the default penetration factor b and the two named hysteresis prefactors
#: c_H ("pi": π, "printed": 1/(4π)); σ_s = s σ/ξ⊥ and t = s t_s + z_0/σ are the other two;
#: plus the limits chosen in Python (``rubbertrac_rs/_readings.py``): the tire hand-over's
#: velocity floor and pressure range, and the full-contact limit of A_c/A_0.
READINGS = MappingProxyType(dict(_core.readings()) | PYTHON_READINGS)

__all__ = ["HeightDistribution", "READINGS", "gw"]
