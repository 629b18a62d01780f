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
from rubbertrac_rs.io import (
    Scan,
    ScanFormatError,
    load_scan,
    save_scan,
)
from rubbertrac_rs.material import (
    WLF,
    Arrhenius,
    DmaData,
    DmaFormatError,
    IsothermFit,
    Kraus,
    KrausFit,
    MasterCurve,
    MasterCurveValues,
    PronyFit,
    ShiftFit,
    ShiftTable,
    load_dma,
    load_shift_factors,
    representative_compound,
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
from rubbertrac_rs.tire import (
    BrushCurve,
    BrushPeak,
    BrushTire,
    GeneralBrushTire,
    SlipShares,
    adhesional_slip,
    f1,
    f2_published,
    slip_from_speeds,
    slip_shares,
)

__all__ = [
    "Arrhenius",
    "BrushCurve",
    "BrushPeak",
    "BrushTire",
    "ConvergenceError",
    "Despiked",
    "DmaData",
    "DmaFormatError",
    "EXAMPLES",
    "GeneralBrushTire",
    "HeightDifferenceCorrelation",
    "HeightStatistics",
    "InsufficientDataError",
    "IsothermFit",
    "InvalidDataError",
    "InvalidParameterError",
    "Kraus",
    "KrausFit",
    "MasterCurve",
    "MasterCurveValues",
    "PowerSpectrum",
    "PronyFit",
    "RubbertracError",
    "Scan",
    "ScanFormatError",
    "SelfAffine",
    "ShiftFit",
    "ShiftTable",
    "SlipShares",
    "Summits",
    "Track",
    "WLF",
    "adhesional_slip",
    "despike",
    "detrend",
    "example_path",
    "f1",
    "f2_published",
    "fit_self_affine",
    "fit_self_affine_psd",
    "get_num_threads",
    "height_difference_correlation",
    "height_distribution",
    "load_dma",
    "load_scan",
    "load_shift_factors",
    "power_spectrum",
    "representative_compound",
    "save_scan",
    "set_num_threads",
    "slip_from_speeds",
    "slip_shares",
    "summits",
    "synthesize_profile",
]
