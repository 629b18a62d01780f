"""Reading road scans: :func:`load_scan` → :class:`Scan`, heights and spacings in metres.

Formats (detected from the file's first bytes, then its name; ``format=`` forces one), one
reader module each, listed in :mod:`._registry`:

- ``.npy`` (:mod:`._npy`): a 1-D or 2-D array of heights; it holds no spacing, so ``dx=`` is
  required.
- ``.npz`` (:mod:`._npy`): keys ``z`` and ``dx`` (optional ``dy``, ``unit``, ``metadata``), as
  written by :func:`save_scan`.
- delimited text (:mod:`._text`; ``.txt``, ``.csv``, ``.dat``, ...): one column of heights, or
  an x and a z column; delimiter, header lines, dropout tokens, decimal commas and length
  units found by reading the file. The CAPTIF stationary-laser-profilometer files (header
  block ending in ``*****DATA*****``, columns point no., distance, depth) are one case of it.
- ISO 25178-72 ``.x3p`` (:mod:`._x3p`; ISO 5436-2 XML in a zip): gridded surfaces and
  profiles, with the validity bitmap and an x3ptools mask image.
- gzip-compressed versions of the above (``.csv.gz``, ...).

Conventions: a profile is a 1-D array of heights at uniform spacing ``dx`` along the sliding
direction; a scan is a 2-D array whose rows are profiles (docs/model.md §1). NaN marks a dropout or
an invalid point, never a number. ``dx`` and ``dy`` given as arguments are always metres;
``length_unit`` names the unit of the lengths *stored in the file* (:mod:`._units`).

Errors: a file that exists but cannot be read as a scan raises :class:`ScanFormatError` (an
:class:`~rubbertrac_rs.InvalidDataError`, hence a ``ValueError``) whose message starts with
the path and states the reason. Problems of the file system itself (missing file, a directory,
no permission) keep Python's own ``OSError`` subclasses (``FileNotFoundError``, ...): they are
not format problems, and callers already know how to handle them.
"""

from __future__ import annotations

from rubbertrac_rs.io._load import load_scan, save_scan
from rubbertrac_rs.io._scan import READER_CONSTANTS, Scan, ScanFormatError
from rubbertrac_rs.io._text import X_UNIFORM_RTOL as X_UNIFORM_RTOL
from rubbertrac_rs.io._units import ASSUMED_METRES_WARN_STD as ASSUMED_METRES_WARN_STD
from rubbertrac_rs.io._units import LENGTH_UNITS as LENGTH_UNITS
from rubbertrac_rs.io._x3p import X3PTOOLS_DEFAULT_BACKGROUND as X3PTOOLS_DEFAULT_BACKGROUND
from rubbertrac_rs.io._x3p import _decode_png as _decode_png
from rubbertrac_rs.io._x3p import _PNGError as _PNGError

#: Tokens read as a dropout (NaN) in text, compared case-insensitively after stripping blanks
#: (the core's list: ``NaN`` as CAPTIF writes it, and what spreadsheets, loggers and
#: profilometer software write for a missing value).
NAN_TOKENS: frozenset[str] = frozenset(READER_CONSTANTS["nan_tokens"])

# The constants are public (documented, used by tests) but, as before, not in __all__.
__all__ = ["Scan", "ScanFormatError", "load_scan", "save_scan"]
