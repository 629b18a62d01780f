"""Length units: the names understood, the unit stated in a column name, and the scaling of
values in a file's unit to metres."""

from __future__ import annotations

import re
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rubbertrac_rs._core import InvalidParameterError
from rubbertrac_rs.io._scan import fail, warn

#: Length units understood in column names, headers and ``length_unit=``, in metres.
LENGTH_UNITS: dict[str, float] = {
    "m": 1.0,
    "metre": 1.0,
    "meter": 1.0,
    "metres": 1.0,
    "meters": 1.0,
    "cm": 1e-2,
    "mm": 1e-3,
    "millimetre": 1e-3,
    "millimeter": 1e-3,
    "millimetres": 1e-3,
    "millimeters": 1e-3,
    "um": 1e-6,
    "\u00b5m": 1e-6,  # micro sign
    "\u03bcm": 1e-6,  # Greek small letter mu
    "micron": 1e-6,
    "microns": 1e-6,
    "micrometre": 1e-6,
    "micrometer": 1e-6,
    "micrometres": 1e-6,
    "micrometers": 1e-6,
    "nm": 1e-9,
    "nanometre": 1e-9,
    "nanometer": 1e-9,
    "in": 0.0254,
    "inch": 0.0254,
    "inches": 0.0254,
}

#: Warn when heights taken as metres (no unit found or given) have a standard deviation above
#: this: no road texture is 10 cm rms, so the file is probably in mm or µm.
ASSUMED_METRES_WARN_STD = 0.1

_UNIT_IN_BRACKETS = re.compile(r"[\(\[\{]\s*([^\)\]\}]*?)\s*[\)\]\}]")
_UNIT_AFTER_SLASH = re.compile(r"/\s*([^\s/]+)\s*$")


def lookup_unit(unit: str) -> float | None:
    """Metres per ``unit``, or None for a name not in :data:`LENGTH_UNITS`."""
    return LENGTH_UNITS.get(unit.strip().lower())


def unit_factor(unit: str, path: str) -> float:
    """Metres per ``unit``; ScanFormatError for an unknown one."""
    if not isinstance(unit, str):
        raise InvalidParameterError(f"length_unit must be a string such as 'mm', got {unit!r}")
    f = lookup_unit(unit)
    if f is None:
        known = ", ".join(["m", "cm", "mm", "um (µm)", "nm", "in"])
        raise fail(path, f"unknown length unit {unit!r} (known: {known})")
    return f


def scaled(values: Any, factor: float) -> Any:
    """``values`` (file units) in metres. Divides by 1/factor when that is an integer
    (mm → / 1000, µm → / 1e6), so that a printed 2.5 µm becomes the double nearest to
    2.5e-6 m, as if typed in metres; multiplies otherwise (inches)."""
    inv = 1.0 / factor
    r = round(inv)
    if r >= 1 and abs(inv - r) <= 1e-12 * inv:
        return values / float(r)
    return values * factor


def name_unit(name: str) -> tuple[str | None, str]:
    """(unit or None, name without the unit) of a column name such as ``"Depth (mm)"``,
    ``"x [um]"``, ``"z/µm"`` or ``"height_mm"``. An unknown bracketed unit is returned as is;
    the caller refuses it if the column is used."""
    found = list(_UNIT_IN_BRACKETS.finditer(name))
    if found:
        m = found[-1]
        inner = m.group(1).strip()
        bare = (name[: m.start()] + name[m.end() :]).strip()
        if lookup_unit(inner) is not None:
            return inner, bare
        first = re.split(r"[,;\s]+", inner)[0] if inner else ""
        if first and lookup_unit(first) is not None:
            return first, bare
        return inner, bare
    m2 = _UNIT_AFTER_SLASH.search(name)
    if m2 and lookup_unit(m2.group(1)) is not None:
        return m2.group(1), name[: m2.start()].strip()
    words = re.split(r"[\s_]+", name.strip())
    if len(words) >= 2 and words[-1].lower() not in ("in",) and lookup_unit(words[-1]):
        return words[-1], " ".join(words[:-1])
    if len(words) >= 3 and words[-2].lower() == "in" and lookup_unit(words[-1]):
        return words[-1], " ".join(words[:-2])
    return None, name.strip()


def warn_if_not_metres(path: str, z: NDArray[np.float64], what: str) -> None:
    """Warns when heights taken as metres look too large for metres
    (:data:`ASSUMED_METRES_WARN_STD`)."""
    finite = z[np.isfinite(z)]
    if finite.size and float(np.std(finite)) > ASSUMED_METRES_WARN_STD:
        warn(
            f"{path}: no length unit found, {what} taken as metres, but their standard "
            f"deviation is {float(np.std(finite)):.4g} m; pass length_unit= (e.g. 'mm')"
        )
