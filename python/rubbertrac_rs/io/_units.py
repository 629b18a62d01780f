"""Length units: the names understood (the core's table), and the scaling of values in a
file's unit to metres (:func:`rubbertrac_rs._core.to_metres`)."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidParameterError
from rubbertrac_rs.io._scan import READER_CONSTANTS, fail, warn

#: Length units understood in column names, headers and ``length_unit=``, in metres.
LENGTH_UNITS: dict[str, float] = dict(READER_CONSTANTS["length_units"])

#: Warn when heights taken as metres (no unit found or given) have a standard deviation above
#: this: no road texture is 10 cm rms, so the file is probably in mm or µm.
ASSUMED_METRES_WARN_STD: float = READER_CONSTANTS["assumed_metres_warn_std"]


def unit_factor(unit: str, path: str) -> float:
    """Metres per ``unit``; ScanFormatError for an unknown one."""
    if not isinstance(unit, str):
        raise InvalidParameterError(f"length_unit must be a string such as 'mm', got {unit!r}")
    f = _core.length_unit(unit)
    if f is None:
        known = ", ".join(["m", "cm", "mm", "um (µm)", "nm", "in"])
        raise fail(path, f"unknown length unit {unit!r} (known: {known})")
    return f


def scaled(values: Any, factor: float) -> Any:
    """``values`` (file units) in metres: divided by 1/factor when that is an integer (mm →
    / 1000, µm → / 1e6), so that a printed 2.5 µm becomes the double nearest to 2.5e-6 m, as
    if typed in metres; multiplied otherwise (inches)."""
    return _core.to_metres(np.asarray(values, dtype=np.float64), factor)


def warn_if_not_metres(path: str, z: NDArray[np.float64], what: str) -> None:
    """Warns when heights taken as metres look too large for metres
    (:data:`ASSUMED_METRES_WARN_STD`)."""
    finite = z[np.isfinite(z)]
    if finite.size and float(np.std(finite)) > ASSUMED_METRES_WARN_STD:
        warn(
            f"{path}: no length unit found, {what} taken as metres, but their standard "
            f"deviation is {float(np.std(finite)):.4g} m; pass length_unit= (e.g. 'mm')"
        )
