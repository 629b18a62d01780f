"""rubbertrac_rs: rubber friction on rough roads, with a Rust core.

From laser scans of road tracks and dynamic-mechanical data of rubber to friction, after
G. Heinrich & M. Klüppel, "Rubber friction, tread deformation and tire traction",
Wear 265 (2008) 1052–1060. Units are SI throughout (metres, pascals, seconds); user-facing
temperatures are °C.

Threads: kernels run on a pool of ``get_num_threads()`` threads, set by ``set_num_threads(n)``
(0 restores the default) or, before import, the environment variable
``RUBBERTRAC_NUM_THREADS`` (else ``RAYON_NUM_THREADS``, else all logical CPUs).
"""

from rubbertrac_rs._core import (
    ConvergenceError,
    InsufficientDataError,
    InvalidDataError,
    InvalidParameterError,
    RubbertracError,
)
from rubbertrac_rs._data import EXAMPLES, example_path
from rubbertrac_rs._threads import get_num_threads, set_num_threads
from rubbertrac_rs.contact import (
    READINGS,
    HeightDistribution,
    gw,
)
from rubbertrac_rs.friction import (
    Calibration,
    FootprintRegions,
    FrictionModel,
    FrictionResult,
    LoadExponent,
    TreadDeformation,
    calibrate,
    tread_deformation_friction,
)
from rubbertrac_rs.io import (
    Scan,
    ScanFormatError,
    load_scan,
    save_scan,
)
from rubbertrac_rs.material import (
    WLF,
    Arrhenius,
    MasterCurve,
    MasterCurveValues,
    ShiftTable,
)
from rubbertrac_rs.surface import (
    Despiked,
    HeightDifferenceCorrelation,
    HeightStatistics,
    PowerSpectrum,
    SelfAffine,
    Summits,
    Track,
    despike,
    detrend,
    fit_self_affine,
    fit_self_affine_psd,
    height_difference_correlation,
    height_distribution,
    power_spectrum,
    summits,
    synthesize_profile,
)

__all__ = [
    "Arrhenius",
    "Calibration",
    "ConvergenceError",
    "Despiked",
    "EXAMPLES",
    "FootprintRegions",
    "FrictionModel",
    "FrictionResult",
    "HeightDifferenceCorrelation",
    "HeightDistribution",
    "HeightStatistics",
    "InsufficientDataError",
    "InvalidDataError",
    "InvalidParameterError",
    "LoadExponent",
    "MasterCurve",
    "MasterCurveValues",
    "PowerSpectrum",
    "READINGS",
    "RubbertracError",
    "Scan",
    "ScanFormatError",
    "SelfAffine",
    "ShiftTable",
    "Summits",
    "Track",
    "TreadDeformation",
    "WLF",
    "calibrate",
    "despike",
    "detrend",
    "example_path",
    "fit_self_affine",
    "fit_self_affine_psd",
    "get_num_threads",
    "gw",
    "height_difference_correlation",
    "height_distribution",
    "load_scan",
    "power_spectrum",
    "save_scan",
    "set_num_threads",
    "summits",
    "synthesize_profile",
    "tread_deformation_friction",
]
