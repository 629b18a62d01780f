"""The measurements bundled with the package, each beside its licence file.

=================== ===================================================================
name                file (under ``rubbertrac_rs/data/``)
=================== ===================================================================
``captif-0``        ``captif/20211011_aylesbury_dec_station_0.dat``: CAPTIF test track (NZ),
                    laser texture profile, ~51 000 points at 0.0375 mm, MIT licence
``captif-1``        ``captif/20211011_aylesbury_dec_station_1.dat``: the same track, station 1
``x3p-pyramid``     ``x3p/pyramid.x3p``: small ISO 25178-72 file (x3ptools, MIT)
``x3p-sample-land`` ``x3p/sample-land.x3p``: 918 × 256 confocal scan with a validity mask
``pyvisco-master``  ``pyvisco/freq_user_master.csv``: tensile master curve (E′, E″ in MPa
                    over f in Hz) of a polymer "EMS-CA" at T_ref = −5 °C (pyvisco, NREL,
                    BSD-3); its shift factors in ``freq_user_master__shift_factors.csv``
``pyvisco-raw``     ``pyvisco/freq_user_raw.csv``: the raw temperature–frequency sweep of
                    that polymer, 21 isotherms, −50…100 °C, 0.1–100 Hz
``pyvisco-raw-shifts`` ``pyvisco/freq_raw__shift_factors.csv``: the raw sweep's shift
                    factors at T_ref = −5 °C
``eplexor-raw``     ``pyvisco/freq_Eplexor_raw.xls``: the raw sweep as an EPLEXOR export
``eplexor-master``  ``pyvisco/freq_Eplexor_master.xls``: an EPLEXOR master curve with its
                    Shiftlist (T_ref 25 °C)
``eplexor-master-shear`` ``pyvisco/freq_Eplexor_master_shear.xls``: an EPLEXOR shear master
                    curve (G′, G″) of an EVA encapsulant, T_ref −30 °C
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
    "pyvisco-master": "pyvisco/freq_user_master.csv",
    "pyvisco-raw": "pyvisco/freq_user_raw.csv",
    "pyvisco-raw-shifts": "pyvisco/freq_raw__shift_factors.csv",
    "eplexor-raw": "pyvisco/freq_Eplexor_raw.xls",
    "eplexor-master": "pyvisco/freq_Eplexor_master.xls",
    "eplexor-master-shear": "pyvisco/freq_Eplexor_master_shear.xls",
}


def example_path(name: str = "captif-0") -> Path:
    """Path of a bundled example measurement (see :data:`EXAMPLES`), for :func:`load_scan`
    (scans) or :func:`load_dma` (DMA data).

    Raises
    ------
    InvalidParameterError
        ``name`` is not one of :data:`EXAMPLES`.
    """
    if not isinstance(name, str) or name not in EXAMPLES:
        raise InvalidParameterError(f"name must be one of {sorted(EXAMPLES)}, got {name!r}")
    path = Path(str(resources.files("rubbertrac_rs") / "data" / EXAMPLES[name]))
    return path
