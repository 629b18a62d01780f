"""Viscoelastic master curves and shift factors (docs/model.md §7): G′, G″, |G*|, tan δ, J″;
the Payne effect (Kraus) and a built-in representative compound."""

from rubbertrac_rs.material._compound import representative_compound, representative_payne
from rubbertrac_rs.material._fit import (
    IsothermFit,
    PronyFit,
)
from rubbertrac_rs.material._io import DmaData, DmaFormatError, load_dma, load_shift_factors
from rubbertrac_rs.material._master import (
    MasterCurve,
    MasterCurveValues,
)
from rubbertrac_rs.material._payne import Kraus, KrausFit
from rubbertrac_rs.material._shift import (
    WLF,
    Arrhenius,
    ShiftFit,
    ShiftTable,
)

__all__ = [
    "Arrhenius",
    "DmaData",
    "DmaFormatError",
    "Kraus",
    "KrausFit",
    "IsothermFit",
    "MasterCurve",
    "MasterCurveValues",
    "PronyFit",
    "ShiftFit",
    "ShiftTable",
    "WLF",
    "load_dma",
    "load_shift_factors",
    "representative_compound",
    "representative_payne",
]
