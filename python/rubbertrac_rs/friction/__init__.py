"""Friction of a compound on a track (MODEL.md §4–5): μ_hys, μ_adh, μ_k and tread deformation."""

from rubbertrac_rs.friction._calibrate import (
    Calibration,
    calibrate,
)
from rubbertrac_rs.friction._model import (
    FootprintRegions,
    FrictionModel,
    FrictionResult,
    LoadExponent,
)
from rubbertrac_rs.friction._thermal import FlashTemperature
from rubbertrac_rs.friction._tread import (
    TreadDeformation,
    tread_deformation_friction,
)

__all__ = [
    "Calibration",
    "FlashTemperature",
    "FootprintRegions",
    "FrictionModel",
    "FrictionResult",
    "LoadExponent",
    "TreadDeformation",
    "calibrate",
    "tread_deformation_friction",
]
