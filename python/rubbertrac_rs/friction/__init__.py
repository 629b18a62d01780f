"""Friction of a compound on a track (docs/model.md §4–5, §8): μ_hys, μ_adh, μ_k, tread
deformation and frictional heating."""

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
