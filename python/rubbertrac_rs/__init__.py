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
    get_num_threads,
    set_num_threads,
)
from rubbertrac_rs._data import EXAMPLES, example_path
from rubbertrac_rs.io import *  # noqa: F403
from rubbertrac_rs.io import __all__ as _all_io
from rubbertrac_rs.surface import *  # noqa: F403
from rubbertrac_rs.surface import __all__ as _all_surface

__all__ = [
    "EXAMPLES",
    "ConvergenceError",
    "InsufficientDataError",
    "InvalidDataError",
    "InvalidParameterError",
    "RubbertracError",
    "example_path",
    "get_num_threads",
    "set_num_threads",
    *_all_io,
    *_all_surface,
]
