"""Contact mechanics on self-affine tracks (docs/model.md §2–3): GW functions, gap, λ_min,
A_c/A_0."""

from types import MappingProxyType

from rubbertrac_rs import _core
from rubbertrac_rs._readings import PYTHON_READINGS
from rubbertrac_rs.contact._gw import (
    HeightDistribution,
    gw,
)

#: Every **[reading]** of docs/model.md that the contact and friction kernels use, by name, as
#: the Rust core holds them in one place (``rust/rubbertrac-core/src/readings.rs``): the Eq. 13
#: prefactor 0.53, Eq. 15's 0.09 (no lost constant: the lost glyph is the σ of σ_s), Eq. 17's
#: 808, the default penetration factor b, the two named hysteresis prefactors c_H ("pi": π,
#: "printed": 1/(4π)) and the named defaults ``hysteresis_prefactor`` ("pi") and
#: ``spectrum_length`` ("xi_perp": Eq. 11's spectrum is of the height in units of ξ⊥);
#: σ_s = s σ/ξ⊥ and t = s t_s + z_0/σ are the other two; plus the choices made in Python
#: (``rubbertrac_rs/_readings.py``): the descriptor set the friction chain takes, the tire
#: hand-over's velocity floor, pressure range and low-pressure rule, and the full-contact
#: limit of A_c/A_0.
READINGS = MappingProxyType(dict(_core.readings()) | dict(_core.named_readings()) | PYTHON_READINGS)

__all__ = ["HeightDistribution", "READINGS", "gw"]
