"""Road-surface statistics (MODEL.md §1): C_z, PSD, self-affine descriptors, distributions."""

from rubbertrac_rs.surface._distribution import *  # noqa: F403
from rubbertrac_rs.surface._distribution import __all__ as _all_distribution
from rubbertrac_rs.surface._fit import *  # noqa: F403
from rubbertrac_rs.surface._fit import __all__ as _all_fit
from rubbertrac_rs.surface._hdc import HeightDifferenceCorrelation, height_difference_correlation
from rubbertrac_rs.surface._preprocess import *  # noqa: F403
from rubbertrac_rs.surface._preprocess import __all__ as _all_preprocess
from rubbertrac_rs.surface._psd import *  # noqa: F403
from rubbertrac_rs.surface._psd import __all__ as _all_psd
from rubbertrac_rs.surface._synth import *  # noqa: F403
from rubbertrac_rs.surface._synth import __all__ as _all_synth
from rubbertrac_rs.surface._track import *  # noqa: F403
from rubbertrac_rs.surface._track import __all__ as _all_track

__all__ = [
    "HeightDifferenceCorrelation",
    "height_difference_correlation",
    *_all_distribution,
    *_all_fit,
    *_all_preprocess,
    *_all_psd,
    *_all_synth,
    *_all_track,
]
