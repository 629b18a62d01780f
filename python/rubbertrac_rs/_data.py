"""The measurements bundled with the package, each beside its licence file.

=================== ===================================================================
name                file (under ``rubbertrac_rs/data/``)
=================== ===================================================================
``captif-0``        ``captif/20211011_aylesbury_dec_station_0.dat``: CAPTIF test track (NZ),
                    laser texture profile, ~51 000 points at 0.0375 mm, MIT licence
``captif-1``        ``captif/20211011_aylesbury_dec_station_1.dat``: the same track, station 1
``x3p-pyramid``     ``x3p/pyramid.x3p``: small ISO 25178-72 file (x3ptools, MIT)
``x3p-sample-land`` ``x3p/sample-land.x3p``: 918 × 256 confocal scan with a validity mask
=================== ===================================================================
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from rubbertrac_rs._core import InvalidParameterError

__all__ = ["example_path", "EXAMPLES"]

EXAMPLES: dict[str, str] = {
    "captif-0": "captif/20211011_aylesbury_dec_station_0.dat",
    "captif-1": "captif/20211011_aylesbury_dec_station_1.dat",
    "x3p-pyramid": "x3p/pyramid.x3p",
    "x3p-sample-land": "x3p/sample-land.x3p",
}


def example_path(name: str = "captif-0") -> Path:
    """Path of a bundled example measurement (see :data:`EXAMPLES`), for :func:`load_scan`.

    Raises
    ------
    InvalidParameterError
        ``name`` is not one of :data:`EXAMPLES`.
    """
    if not isinstance(name, str) or name not in EXAMPLES:
        raise InvalidParameterError(f"name must be one of {sorted(EXAMPLES)}, got {name!r}")
    path = Path(str(resources.files("rubbertrac_rs") / "data" / EXAMPLES[name]))
    return path
