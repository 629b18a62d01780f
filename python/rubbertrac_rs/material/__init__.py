"""Viscoelastic master curves and shift factors (MODEL.md §7): G′, G″, |G*|, tan δ, J″."""

from rubbertrac_rs.material._master import (
    MasterCurve,
    MasterCurveValues,
)
from rubbertrac_rs.material._shift import (
    WLF,
    Arrhenius,
    ShiftTable,
)

__all__ = [
    "Arrhenius",
    "MasterCurve",
    "MasterCurveValues",
    "ShiftTable",
    "WLF",
]
