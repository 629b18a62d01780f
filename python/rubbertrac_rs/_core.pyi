"""Type stub of the compiled module ``rubbertrac_rs._core`` (hand-written; checked in tests)."""

import numpy as np
from numpy.typing import NDArray

class RubbertracError(ValueError): ...
class InvalidParameterError(RubbertracError): ...
class InvalidDataError(RubbertracError): ...
class InsufficientDataError(RubbertracError): ...
class ConvergenceError(RubbertracError): ...

def set_num_threads(n: int) -> None: ...
def get_num_threads() -> int: ...

# surface: height-difference correlation (Eq. 7); lags in samples
def hdc_all(
    z: NDArray[np.float64], max_lag: int
) -> tuple[NDArray[np.uint64], NDArray[np.float64], NDArray[np.uint64]]: ...
def hdc_at(
    z: NDArray[np.float64], lags: NDArray[np.int64]
) -> tuple[NDArray[np.uint64], NDArray[np.float64], NDArray[np.uint64]]: ...

# surface: power spectral density (one-sided, Parseval-normalised);
# returns (f, psd, segments, skipped, bridged)
def psd_periodogram(
    z: NDArray[np.float64],
    dx: float,
    window_name: str,
    detrend_name: str,
    max_gap: int,
    max_bridged_fraction: float,
) -> tuple[NDArray[np.float64], NDArray[np.float64], int, int, int]: ...
def psd_welch(
    z: NDArray[np.float64],
    dx: float,
    nperseg: int,
    noverlap: int,
    window_name: str,
    detrend_name: str,
    max_gap: int,
    max_bridged_fraction: float,
) -> tuple[NDArray[np.float64], NDArray[np.float64], int, int, int]: ...
