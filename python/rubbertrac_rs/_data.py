"""The measurements bundled with the package, each beside its licence file.

=================== ===================================================================
name                file (under ``rubbertrac_rs/data/``)
=================== ===================================================================
``captif-0``        ``captif/20211011_aylesbury_dec_station_0.dat``: CAPTIF test track (NZ),
                    laser texture profile, ~51 000 points at 0.0375 mm, MIT licence
``captif-1``        ``captif/20211011_aylesbury_dec_station_1.dat``: the same track, station 1
``pyvisco-master``  ``pyvisco/freq_user_master.csv``: DMA master curve (E′, E″ in MPa over Hz,
                    T_ref = −5 °C; names row, units row), pyvisco examples, BSD-3-Clause
``pyvisco-raw``     ``pyvisco/freq_user_raw.csv``: the raw sweep, 21 isotherms −50 … 100 °C,
                    0.1–100 Hz (f, E′, E″, T, set); its shift factors (T_ref = −5 °C) are
                    ``pyvisco/freq_raw__shift_factors.csv``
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
    "pyvisco-master": "pyvisco/freq_user_master.csv",
    "pyvisco-raw": "pyvisco/freq_user_raw.csv",
    "x3p-pyramid": "x3p/pyramid.x3p",
    "x3p-sample-land": "x3p/sample-land.x3p",
}


def example_path(name: str = "captif-0") -> Path:
    """Path of a bundled example measurement (see :data:`EXAMPLES`): a scan for
    :func:`load_scan`, or a DMA table (CSV).

    Raises
    ------
    InvalidParameterError
        ``name`` is not one of :data:`EXAMPLES`.
    """
    if not isinstance(name, str) or name not in EXAMPLES:
        raise InvalidParameterError(f"name must be one of {sorted(EXAMPLES)}, got {name!r}")
    path = Path(str(resources.files("rubbertrac_rs") / "data" / EXAMPLES[name]))
    return path
