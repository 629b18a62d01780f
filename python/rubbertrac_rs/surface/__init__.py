"""Road-surface statistics (docs/model.md §1): C_z, PSD, self-affine descriptors, distributions."""

from rubbertrac_rs.surface._distribution import (
    HeightStatistics,
    Summits,
    height_distribution,
    summits,
)
from rubbertrac_rs.surface._fit import (
    SelfAffine,
    fit_self_affine,
    fit_self_affine_psd,
)
from rubbertrac_rs.surface._hdc import (
    HeightDifferenceCorrelation,
    height_difference_correlation,
)
from rubbertrac_rs.surface._preprocess import (
    Despiked,
    despike,
    detrend,
)
from rubbertrac_rs.surface._psd import (
    PowerSpectrum,
    power_spectrum,
)
from rubbertrac_rs.surface._synth import (
    synthesize_profile,
)
from rubbertrac_rs.surface._track import (
    Track,
)

__all__ = [
    "Despiked",
    "HeightDifferenceCorrelation",
    "HeightStatistics",
    "PowerSpectrum",
    "SelfAffine",
    "Summits",
    "Track",
    "despike",
    "detrend",
    "fit_self_affine",
    "fit_self_affine_psd",
    "height_difference_correlation",
    "height_distribution",
    "power_spectrum",
    "summits",
    "synthesize_profile",
]
