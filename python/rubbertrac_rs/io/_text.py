"""Delimited text: one column of heights, or an x and a z column, with whatever header the
instrument wrote (the CAPTIF stationary-laser-profilometer files are one case).

The core reads the file (:func:`rubbertrac_rs._core.read_text`: the delimiter and decimal
mark, where the rows of numbers begin, the column names and units, the conversion, the
spacing from a uniform x column or from the header); this module adds what every reader
ends with (:mod:`._scan`).
"""

from __future__ import annotations

from pathlib import Path

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidDataError
from rubbertrac_rs.io._scan import READER_CONSTANTS, Options, Scan, agree, fail, finish_z
from rubbertrac_rs.io._units import warn_if_not_metres

#: Allowed deviation of an x column from a uniform grid, as a fraction of the step, on top of
#: half the print resolution of each printed value (the core's ``X_UNIFORM_RTOL``: half the
#: last printed digit is the largest rounding error of a correctly printed uniform grid, 1 %
#: of a step is jitter below anything C_z or a PSD can resolve).
X_UNIFORM_RTOL: float = READER_CONSTANTS["x_uniform_rtol"]


def read_text(path: str, data: bytes, opts: Options) -> Scan:
    """A profile from delimited text (see :func:`load_scan` for the rules)."""
    try:
        r = _core.read_text(data, opts)
    except InvalidDataError as e:
        raise fail(path, str(e)) from None
    meta = r.metadata
    if meta["units"]["z"].endswith("(assumed)"):
        warn_if_not_metres(path, r.z, "heights")
    dx = agree("dx", opts.dx, r.dx, path, X_UNIFORM_RTOL)  # a given dx= and the file's
    z = finish_z(path, r.z, opts, meta)
    if z.size < 2:
        raise fail(path, "a single row of numbers; a profile needs at least 2 points")
    if opts.dy is not None:
        raise fail(path, "dy= given, but a text file holds one profile")
    return Scan(z, dx, None, meta, Path(path))
