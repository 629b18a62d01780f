"""Reading road scans: :func:`load_scan` → :class:`Scan`, heights and spacings in metres.

Formats (detected from the file's first bytes, then its name; ``format=`` forces one):

- ``.npy``: a 1-D or 2-D array of heights; it holds no spacing, so ``dx=`` is required.
- ``.npz``: keys ``z`` and ``dx`` (optional ``dy``, ``unit``, ``metadata``), as written by
  :func:`save_scan`.
- delimited text (``.txt``, ``.csv``, ``.dat``, ...): one column of heights, or an x and a z
  column; delimiter, header lines, dropout tokens, decimal commas and length units found by
  reading the file. The CAPTIF stationary-laser-profilometer files (header block ending in
  ``*****DATA*****``, columns point no., distance, depth) are one case of it.
- ISO 25178-72 ``.x3p`` (ISO 5436-2 XML in a zip): gridded surfaces and profiles, with the
  validity bitmap and an x3ptools mask image.
- gzip-compressed versions of the above (``.csv.gz``, ...).

Conventions: a profile is a 1-D array of heights at uniform spacing ``dx`` along the sliding
direction; a scan is a 2-D array whose rows are profiles (docs/model.md §1). NaN marks a dropout or
an invalid point, never a number. ``dx`` and ``dy`` given as arguments are always metres;
``length_unit`` names the unit of the lengths *stored in the file*.

Errors: a file that exists but cannot be read as a scan raises :class:`ScanFormatError` (an
:class:`~rubbertrac_rs.InvalidDataError`, hence a ``ValueError``) whose message starts with
the path and states the reason. Problems of the file system itself (missing file, a directory,
no permission) keep Python's own ``OSError`` subclasses (``FileNotFoundError``, ...): they are
not format problems, and callers already know how to handle them.
"""

from __future__ import annotations

import gzip
import hashlib
import json
import math
import numbers
import os
import re
import struct
import warnings
import xml.etree.ElementTree as ET
import zipfile
import zlib
from collections.abc import Collection, Sequence
from dataclasses import dataclass, field
from io import BytesIO
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rubbertrac_rs._core import InvalidDataError, InvalidParameterError
from rubbertrac_rs._validation import as_profiles, positive

__all__ = ["Scan", "ScanFormatError", "load_scan", "save_scan"]

# ------------------------------------------------------------------------------------------
# Constants (one place for every choice the loader makes)
# ------------------------------------------------------------------------------------------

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

#: Tokens read as a dropout (NaN), compared case-insensitively after stripping blanks. The
#: CAPTIF profilometer files write ``NaN``; the others are what spreadsheets, loggers and
#: profilometer software write for a missing value.
NAN_TOKENS: frozenset[str] = frozenset(
    {
        "",
        "nan",
        "+nan",
        "-nan",
        "na",
        "n/a",
        "#n/a",
        "nd",
        "null",
        "none",
        "missing",
        "invalid",
        "dropout",
        "?",
        "-",
        "--",
        "---",
        "*",
        "**",
        "***",
        "****",
        "*****",
    }
)

#: Allowed deviation of an x column from a uniform grid, as a fraction of the step, on top of
#: half the print resolution of each printed value. Half the last printed digit is the largest
#: rounding error of a correctly printed uniform grid (CAPTIF: 3 decimals in mm at 0.0375 mm
#: steps, so deviations up to 0.0005 mm = 1.3 % of a step are rounding alone); 1 % of a step is
#: sampling jitter that shifts a lag k·dx by less than 1 %/k, below anything C_z or a PSD can
#: resolve. The least-squares fit adds about resolution/√N, far below both.
X_UNIFORM_RTOL = 0.01

#: Warn when heights taken as metres (no unit found or given) have a standard deviation above
#: this: no road texture is 10 cm rms, so the file is probably in mm or µm.
ASSUMED_METRES_WARN_STD = 0.1

#: Mask colour of unannotated pixels in x3ptools when main.xml names none.
X3PTOOLS_DEFAULT_BACKGROUND = "#cd7f32"

_X3P_DTYPES: dict[str, str] = {"I": "<i2", "L": "<i4", "F": "<f4", "D": "<f8"}
_FORMATS = {
    "npy": "npy",
    "npz": "npz",
    "x3p": "x3p",
    "text": "text",
    "txt": "text",
    "csv": "text",
    "tsv": "text",
    "dat": "text",
    "asc": "text",
    "captif": "text",
}
_TEXT_SUFFIXES = {".txt", ".csv", ".tsv", ".dat", ".asc", ".prn", ".xyz", ".prf"}


# ------------------------------------------------------------------------------------------
# Error and result types
# ------------------------------------------------------------------------------------------


class ScanFormatError(InvalidDataError):
    """A file that cannot be read as a scan; the message names the file and the reason.

    Attributes
    ----------
    path : str
        The file, as given to :func:`load_scan`.
    reason : str
        Why it could not be read, e.g. ``"x column not uniform: step varies from ..."``.
    """

    def __init__(self, path: str | os.PathLike[str], reason: str) -> None:
        self.path = os.fspath(path)
        self.reason = reason
        super().__init__(f"{self.path}: {reason}")

    def __reduce__(self) -> tuple[Any, ...]:
        return (type(self), (self.path, self.reason))


def _fail(path: str | os.PathLike[str], reason: str) -> ScanFormatError:
    return ScanFormatError(path, reason)


@dataclass(frozen=True, eq=False, repr=False)
class Scan:
    """Heights of a road profile or scan, in metres, with their spacing and provenance.

    Parameters
    ----------
    z : array_like, 1-D or 2-D
        Heights in metres (positive up). 1-D: one profile along the sliding direction x.
        2-D: rows are profiles along x (``z[j, i]`` at x = i·dx, row j). NaN marks a dropout
        or invalid point; ±inf is refused. Stored as a read-only C-contiguous float64 array
        (copied if it would share memory with a writeable input).
    dx : float
        Spacing along a row, metres.
    dy : float or None
        Spacing between rows, metres; None for a profile, or for a set of rows whose
        spacing is unknown (independent passes).
    metadata : dict
        What the file said: ``format`` (``"text"``, ``"npy"``, ``"npz"``, ``"x3p"``),
        ``header`` (fields as read), ``units`` found, columns used, checksums, ... The keys
        depend on the format; see :func:`load_scan`.
    source : pathlib.Path or None
        The file the scan came from.

    Examples
    --------
    >>> import numpy as np
    >>> s = Scan(np.array([0.0, 1e-4, np.nan, 2e-4]), dx=1e-4)
    >>> s.shape, s.n_dropouts, s.length
    ((4,), 1, 0.0004)
    """

    z: NDArray[np.float64]
    dx: float
    dy: float | None = None
    metadata: dict[str, Any] = field(default_factory=dict)
    source: Path | None = None

    def __post_init__(self) -> None:
        given = self.z
        z = as_profiles("z", given)
        if isinstance(given, np.ndarray) and given.flags.writeable and np.shares_memory(z, given):
            z = z.copy()
        z.flags.writeable = False
        object.__setattr__(self, "z", z)
        object.__setattr__(self, "dx", positive("dx", self.dx))
        if self.dy is not None:
            if z.ndim == 1:
                raise InvalidParameterError(
                    f"dy must be None for a 1-D profile, got {self.dy!r} (z has shape {z.shape})"
                )
            object.__setattr__(self, "dy", positive("dy", self.dy))
        object.__setattr__(self, "metadata", dict(self.metadata))
        if self.source is not None:
            object.__setattr__(self, "source", Path(self.source))

    @property
    def shape(self) -> tuple[int, ...]:
        """Shape of ``z``: ``(n,)`` for a profile, ``(n_rows, n)`` for a scan."""
        return tuple(int(s) for s in self.z.shape)

    @property
    def is_profile(self) -> bool:
        """True for a 1-D profile."""
        return self.z.ndim == 1

    @property
    def n_profiles(self) -> int:
        """Number of rows (1 for a profile)."""
        return 1 if self.z.ndim == 1 else int(self.z.shape[0])

    @property
    def valid(self) -> NDArray[np.bool_]:
        """Boolean array, True where ``z`` is a measured (finite) height."""
        return np.isfinite(self.z)

    @property
    def n_dropouts(self) -> int:
        """Number of NaN points (dropouts and invalid points)."""
        return int(np.count_nonzero(np.isnan(self.z)))

    @property
    def dropout_fraction(self) -> float:
        """Fraction of NaN points, 0 to 1."""
        return self.n_dropouts / self.z.size

    @property
    def length(self) -> float:
        """Extent along x in metres, n·dx (each point stands for one step, as the
        ``physical_sizes`` of SurfaceTopography); the first and last points are (n − 1)·dx
        apart."""
        return int(self.z.shape[-1]) * self.dx

    @property
    def width(self) -> float | None:
        """Extent across the rows in metres, n_rows·dy; None when ``dy`` is None."""
        if self.dy is None:
            return None
        return int(self.z.shape[0]) * self.dy

    @property
    def x(self) -> NDArray[np.float64]:
        """Positions along a row, metres, from 0 (the file's own origin is in
        ``metadata["x0"]`` where it has one)."""
        return np.arange(self.z.shape[-1], dtype=np.float64) * self.dx

    def __repr__(self) -> str:
        if self.z.ndim == 1:
            what = f"profile of {self.z.size} points"
        else:
            what = f"scan of {self.z.shape[0]} rows × {self.z.shape[1]} points"
        parts = [what, f"dx={_fmt_length(self.dx)}"]
        if self.dy is not None:
            parts.append(f"dy={_fmt_length(self.dy)}")
        parts.append(f"length={_fmt_length(self.length)}")
        parts.append(f"{100 * self.dropout_fraction:.2f} % dropouts")
        finite = self.z[np.isfinite(self.z)]
        parts.append(f"z rms {_fmt_length(float(np.std(finite)))}")
        fmt = self.metadata.get("format")
        if fmt and self.metadata.get("dialect"):
            fmt = f"{fmt}, {self.metadata['dialect']}"
        if self.source is not None:
            parts.append(f"from {self.source.name!r}" + (f" ({fmt})" if fmt else ""))
        elif fmt:
            parts.append(f"format {fmt!r}")
        return f"Scan({', '.join(parts)})"


def _fmt_length(v: float) -> str:
    a = abs(v)
    for unit, f in (("m", 1.0), ("mm", 1e-3), ("µm", 1e-6), ("nm", 1e-9)):
        if a >= f or unit == "nm":
            return f"{v / f:.4g} {unit}"
    return f"{v:.4g} m"  # pragma: no cover


# ------------------------------------------------------------------------------------------
# Public functions
# ------------------------------------------------------------------------------------------


def load_scan(
    path: str | os.PathLike[str],
    *,
    dx: float | None = None,
    dy: float | None = None,
    length_unit: str | None = None,
    format: str | None = None,
    columns: int | str | Sequence[int | str | None] | None = None,
    delimiter: str | None = None,
    skip_rows: int = 0,
    nan_tokens: Collection[str] = (),
    dropout_values: Collection[float] = (),
    flip_z: bool = False,
    mask: str | Collection[str] = "auto",
) -> Scan:
    r"""Read a profile or scan from a file: heights and spacing in metres.

    Parameters
    ----------
    path : str or path-like
        The file: ``.npy``, ``.npz``, delimited text, ``.x3p``, or any of them gzipped.
    dx : float, optional
        Spacing along x, **metres**. Required where the file has none (``.npy``, one column
        of text without a spacing in its header); where the file has one, it must agree
        with it (within ``X_UNIFORM_RTOL`` of a step for an x column, 1e-6 otherwise) and
        then replaces the file's rounded value.
    dy : float, optional
        Row spacing of a 2-D ``.npy``/``.npz`` array, **metres**; same rules as ``dx``.
    length_unit : str, optional
        Unit of the lengths stored in the file (``"m"``, ``"mm"``, ``"um"``/``"µm"``,
        ``"nm"``, ``"cm"``, ``"in"``, ...): heights and x of text, ``z``/``dx``/``dy`` of
        an ``.npz`` without a ``unit`` key, heights of ``.npy``. Units stated by the file
        (column names like ``"Depth (mm)"``, ``"x [um]"``, ``"z/µm"``, ``"height_mm"``,
        the ``unit`` key of ``.npz``) are used without it; if both are present they must
        agree. With neither, metres are assumed, recorded in ``metadata["units"]``, and a
        warning is given when the heights look too large for metres.
    format : {"npy", "npz", "text", "x3p"}, optional
        Skip detection (``"csv"``, ``"txt"``, ``"dat"``, ``"captif"`` mean ``"text"``).
    columns : int, str or (x, z) pair, optional
        Text only. Which columns hold x and z: a single index or name selects z alone (the
        spacing then comes from ``dx=``); a pair ``(x, z)`` selects both (``x`` may be None).
        Names match the column name with or without its unit, case-insensitively.
        Default: one column is z; two are x, z (unless the first is named like a point
        number); with more, the names decide (``distance``/``position``/``x`` for x,
        ``depth``/``height``/``z`` for z, point numbers ignored), as for CAPTIF's
        "Data Point No:", "Distance (mm)", "Depth (mm)".
    delimiter : str, optional
        Text only. Field separator; default detected among tab, ``;``, ``,`` (the first that
        splits the sampled lines into rows of numbers), else whitespace. Pass ``" "`` for
        whitespace explicitly. With ``;``, tab or whitespace, decimal commas (``1,25``) are
        recognised.
    skip_rows : int, default 0
        Text only. Lines to pass over before looking for the header and data (for numeric
        header lines that would otherwise look like data).
    nan_tokens : collection of str, optional
        Text only. Extra dropout tokens, besides :data:`NAN_TOKENS` (empty field, ``NaN``,
        ``NA``, ``-``, ``***``, ...).
    dropout_values : collection of float, optional
        Sentinel values meaning "no measurement" (e.g. ``-9999``), compared with the values
        as stored in the file, before any scaling; they become NaN.
    flip_z : bool, default False
        Negate the heights (for a depth measured downward). No format is flipped by
        default: CAPTIF's "Depth" column is already a height, positive up (see Notes).
    mask : {"auto", "background", "ignore"} or collection of str, default "auto"
        x3p only: what a mask image (``bindata/mask.png``) does. The ISO validity bitmap
        (``ValidPointsLink``) and NaN values always mark invalid points.

        - ``"auto"``: an x3ptools annotation mask (main.xml has a ``Record3/Mask`` element,
          or the image has more than two colours) is only attached to the metadata: its
          regions (grooves, break-off, ...) are annotations, not failed measurements. Any
          other mask marks its black or fully transparent pixels invalid.
        - ``"background"``: every pixel not of the mask's background colour is invalid.
        - ``"ignore"``: the image is not read.
        - a collection of annotation labels (as in main.xml, case-insensitive) or ``#rrggbb``
          colours: those regions are invalid.

    Returns
    -------
    Scan
        ``z`` in metres, 1-D for a profile (text, 1-D arrays, x3p with one row) or 2-D with
        rows along x; ``dx`` (and ``dy``) in metres; ``metadata`` with at least
        ``format`` and ``units``. Text adds ``header`` (key/value lines as read),
        ``columns``, ``x_column``/``z_column``, ``delimiter``, ``nan_tokens_found`` (token →
        count), ``x0`` (m) and ``x_max_deviation`` (m) for an x column, ``z_sign`` and
        ``dialect`` (``"captif"``). x3p adds ``header`` (Record2), ``axes``, ``size``,
        ``checksums`` (``"ok"``/``"mismatch"``/``"absent"`` per file), ``n_invalid`` and
        ``mask`` (see Notes).

    Raises
    ------
    ScanFormatError
        The file cannot be read as a scan; the message starts with the path and says why:
        empty or binary file, no rows of numbers, a row with a non-numeric field (line
        number given), x column not uniform (``"x column not uniform: step varies from a
        to b"``), unknown length unit, conflicting units or spacings, a zip that is not an
        x3p, an x3p feature or data type that is not supported, an ``.npz`` without ``z``,
        an ``.npy`` without ``dx=``, every height a dropout.
    FileNotFoundError, IsADirectoryError, PermissionError
        From the file system, unchanged.
    InvalidParameterError
        An argument out of its domain or of the wrong type (``dx <= 0``, unknown ``format``,
        a ``path`` that is not a str or path-like, a ``delimiter`` that is not a string,
        ``nan_tokens`` that are not strings, ``dropout_values`` that are not numbers, ...).

    Notes
    -----
    *Uniform x.* An x column is fitted by least squares, x_i ≈ x_0 + i·dx, and every point
    must lie within half its own print resolution (one unit of its last printed digit, e.g.
    0.0005 mm for ``"0.037"``) plus ``X_UNIFORM_RTOL`` (1 %) of a step from the line. The
    fitted slope is the spacing: CAPTIF prints distances with 3 decimals in mm, and its
    fitted step is 0.037489 mm (the rounded steps are 0.037 and 0.038). A decreasing x is
    reversed (recorded as ``metadata["x_reversed"]``).

    *CAPTIF depth sign.* The "Depth (mm)" column is kept as it is, i.e. read as a height,
    positive up. The CAPTIF software that writes these files (captif-slp, which reads the
    column as ``relative_height_mm``) treats values above 30 mm as the raised reference
    plates at the start and end of a run, and indeed the files read > 30 mm exactly there;
    so up is positive. ``metadata["z_sign"]`` records this. The plates and spikes are
    kept: removing them is preprocessing, not reading. CAPTIF's point-number column is not
    used: in these files it jumps back by about 2000 at some 200 places while the distance
    column stays uniform (captif-slp drops it too).

    *x3p.* ``z`` has shape (SizeY, SizeX): points are stored x fastest, row j is the
    profile at y = j·dy (no flip for the ``Origin`` some writers add, recorded in
    ``metadata["axes"]``). Integer data (``I`` int16, ``L`` int32) is scaled by the CZ
    ``Increment`` and ``Offset``; float data (``F``, ``D``) is metres as stored plus the
    ``Offset`` (a float CZ ``Increment`` other than 1 states a resolution and is recorded as
    ``metadata["cz_increment_ignored"]``). MD5 sums of main.xml, data.bin and valid.bin are
    checked when present; a mismatch is a warning and ``"mismatch"`` in
    ``metadata["checksums"]``. ``metadata["mask"]``, when there is a mask image, holds its
    ``rgb`` pixels (SizeY, SizeX, 3, aligned with ``z``), ``alpha`` (or None),
    ``background``, ``annotations`` (colour → label), ``fractions`` (colour → share of the
    pixels), ``invalid_colours`` applied and ``n_masked``.

    Examples
    --------
    >>> import rubbertrac_rs as rt
    >>> from importlib.resources import files
    >>> data = files("rubbertrac_rs") / "data"
    >>> s = rt.load_scan(data / "captif" / "20211011_aylesbury_dec_station_0.dat")
    >>> s.shape, round(s.dx * 1e3, 4), s.metadata["units"]["z"]
    ((51067,), 0.0375, 'mm')
    >>> land = rt.load_scan(data / "x3p" / "sample-land.x3p")
    >>> land.shape, land.dx
    ((256, 918), 2.58e-06)
    """
    path_str = _path_argument("path", path)
    p = Path(path_str)
    if dx is not None:
        dx = positive("dx", dx)
    if dy is not None:
        dy = positive("dy", dy)
    if skip_rows < 0 or isinstance(skip_rows, bool) or not isinstance(skip_rows, int):
        raise InvalidParameterError(f"skip_rows must be an integer >= 0, got {skip_rows!r}")
    fmt: str | None = None
    if format is not None:
        key = str(format).lower().lstrip(".")
        if key not in _FORMATS:
            raise InvalidParameterError(
                f"format must be one of {sorted(set(_FORMATS.values()))} (or None to detect), "
                f"got {format!r}"
            )
        fmt = _FORMATS[key]
    if isinstance(mask, str):
        if mask not in ("auto", "background", "ignore"):
            raise InvalidParameterError(
                "mask must be 'auto', 'background', 'ignore' or a collection of annotation "
                f"labels or '#rrggbb' colours, got {mask!r}"
            )
    elif not all(isinstance(m, str) for m in mask):
        raise InvalidParameterError(f"mask: expected strings (labels or colours), got {mask!r}")
    if delimiter is not None and not isinstance(delimiter, str):
        raise InvalidParameterError(
            f"delimiter must be a string such as ',' or ' ' (or None to detect), got {delimiter!r}"
        )
    unit_factor = None if length_unit is None else _unit_factor(length_unit, path_str)
    opts = _Options(
        dx=dx,
        dy=dy,
        length_unit=None if length_unit is None else length_unit.strip(),
        unit_factor=unit_factor,
        columns=columns,
        delimiter=delimiter,
        skip_rows=skip_rows,
        nan_tokens=_nan_tokens(nan_tokens),
        dropout_values=_dropout_values(dropout_values),
        flip_z=bool(flip_z),
        mask=mask,
    )

    data = p.read_bytes()  # OSError subclasses propagate unchanged
    if not data:
        raise _fail(path_str, "empty file")
    if data[:2] == b"\x1f\x8b":
        try:
            data = gzip.decompress(data)
        except (OSError, EOFError, zlib.error) as e:
            raise _fail(path_str, f"gzip data could not be decompressed ({e})") from None
        if not data:
            raise _fail(path_str, "empty file (after gzip decompression)")
        name = p.name[:-3] if p.name.lower().endswith(".gz") else p.name
    else:
        name = p.name
    if fmt is None:
        fmt = _detect_format(data, name, path_str)

    if fmt == "npy":
        scan = _read_npy(path_str, data, opts)
    elif fmt == "npz":
        scan = _read_npz(path_str, data, opts)
    elif fmt == "x3p":
        scan = _read_x3p(path_str, data, opts)
    else:
        scan = _read_text(path_str, data, opts)
    return scan


def save_scan(scan: Scan, path: str | os.PathLike[str], *, compressed: bool = True) -> Path:
    """Write a scan to an ``.npz`` file that :func:`load_scan` reads back.

    Parameters
    ----------
    scan : Scan
        The scan to write.
    path : str or path-like
        Target file; ``.npz`` is appended if the name does not end with it.
    compressed : bool, default True
        Use ``numpy.savez_compressed``.

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    InvalidParameterError
        ``scan`` not a :class:`Scan`, ``path`` not a str or path-like.
    OSError
        From the file system, unchanged.

    Notes
    -----
    Keys: ``z`` (metres, NaN kept), ``dx``, ``dy`` (if not None), ``unit`` = ``"m"`` and
    ``metadata``, the JSON of the scan's metadata (arrays, such as an x3p mask image, are
    left out; other values that JSON cannot hold are written as strings). Reading it back
    restores the metadata, with ``format`` set to ``"npz"`` and the original one in
    ``saved_format``.

    Examples
    --------
    >>> import numpy as np, tempfile, os
    >>> s = Scan(np.array([1e-4, np.nan, 3e-4]), dx=5e-5, metadata={"note": "demo"})
    >>> with tempfile.TemporaryDirectory() as d:
    ...     back = load_scan(save_scan(s, os.path.join(d, "demo")))
    >>> back.dx, back.n_dropouts, back.metadata["note"]
    (5e-05, 1, 'demo')
    """
    if not isinstance(scan, Scan):
        raise InvalidParameterError(f"scan must be a Scan, got {type(scan).__name__}")
    p = Path(_path_argument("path", path))
    if p.suffix.lower() != ".npz":
        p = p.with_name(p.name + ".npz")
    arrays: dict[str, Any] = {
        "z": np.asarray(scan.z),
        "dx": np.float64(scan.dx),
        "unit": np.str_("m"),
        "metadata": np.str_(json.dumps(_jsonable(scan.metadata), ensure_ascii=False)),
    }
    if scan.dy is not None:
        arrays["dy"] = np.float64(scan.dy)
    saver = np.savez_compressed if compressed else np.savez
    with open(p, "wb") as fh:
        saver(fh, **arrays)
    return p


# ------------------------------------------------------------------------------------------
# Shared helpers
# ------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Options:
    dx: float | None
    dy: float | None
    length_unit: str | None
    unit_factor: float | None
    columns: int | str | Sequence[int | str | None] | None
    delimiter: str | None
    skip_rows: int
    nan_tokens: frozenset[str]
    dropout_values: tuple[float, ...]
    flip_z: bool
    mask: str | Collection[str]


def _path_argument(name: str, path: Any) -> str:
    """``path`` as a str (os.fspath, bytes decoded), or InvalidParameterError naming ``name``."""
    try:
        return os.fsdecode(path)
    except TypeError:
        raise InvalidParameterError(
            f"{name} must be a str or path-like object, got {path!r} ({type(path).__name__})"
        ) from None


def _collection(name: str, values: Any, what: str) -> list[Any]:
    """The items of ``values``, a collection (not a single string) of ``what``."""
    if isinstance(values, str | bytes) or not isinstance(values, Collection):
        raise InvalidParameterError(f"{name} must be a collection of {what}, got {values!r}")
    return list(values)


def _nan_tokens(tokens: Any) -> frozenset[str]:
    items = _collection("nan_tokens", tokens, "strings (e.g. ['NULL'])")
    bad = [t for t in items if not isinstance(t, str)]
    if bad:
        raise InvalidParameterError(
            f"nan_tokens must be strings (dropout tokens as written in the file), got {bad[0]!r} "
            f"in {tokens!r}"
        )
    return frozenset(t.strip().lower() for t in items)


def _dropout_values(values: Any) -> tuple[float, ...]:
    items = _collection("dropout_values", values, "numbers (e.g. [-9999])")
    bad = [
        v
        for v in items
        if isinstance(v, bool | np.bool_) or not isinstance(v, numbers.Real | np.integer)
    ]
    if bad:
        raise InvalidParameterError(
            f"dropout_values must be numbers (sentinels as stored in the file), got {bad[0]!r} "
            f"in {values!r}"
        )
    return tuple(float(v) for v in items)


def _lookup_unit(unit: str) -> float | None:
    return LENGTH_UNITS.get(unit.strip().lower())


def _unit_factor(unit: str, path: str) -> float:
    if not isinstance(unit, str):
        raise InvalidParameterError(f"length_unit must be a string such as 'mm', got {unit!r}")
    f = _lookup_unit(unit)
    if f is None:
        known = ", ".join(["m", "cm", "mm", "um (µm)", "nm", "in"])
        raise _fail(path, f"unknown length unit {unit!r} (known: {known})")
    return f


def _detect_format(data: bytes, name: str, path: str) -> str:
    suffix = Path(name).suffix.lower()
    if data.startswith(b"\x93NUMPY"):
        return "npy"
    if data[:4] in (b"PK\x03\x04", b"PK\x05\x06"):
        try:
            with zipfile.ZipFile(BytesIO(data)) as zf:
                members = [n for n in zf.namelist() if not n.startswith("__MACOSX/")]
        except zipfile.BadZipFile as e:
            raise _fail(path, f"not a valid zip archive ({e})") from None
        if any(n.rsplit("/", 1)[-1].lower() == "main.xml" for n in members):
            return "x3p"
        if members and all(n.endswith(".npy") for n in members if not n.endswith("/")):
            return "npz"
        if suffix == ".npz":
            return "npz"
        shown = ", ".join(members[:5]) + (" ..." if len(members) > 5 else "")
        raise _fail(
            path,
            "a zip archive without main.xml: not an x3p file (and not an .npz of arrays); "
            f"it holds: {shown or 'nothing'}",
        )
    if suffix in (".npy", ".npz", ".x3p"):
        raise _fail(path, f"not a scan: the name says {suffix} but the content is not one")
    return "text"


def _finish_z(
    path: str, z: NDArray[np.float64], opts: _Options, meta: dict[str, Any]
) -> NDArray[np.float64]:
    """±inf → NaN (counted), flip, and refuse all-dropout data."""
    inf = np.isinf(z)
    if inf.any():
        meta["n_infinite_as_nan"] = int(inf.sum())
        z = np.where(inf, np.nan, z)
    if opts.flip_z:
        z = -z
        meta["z_flipped"] = True
    if z.size == 0:
        raise _fail(path, "no heights in the file")
    if not np.isfinite(z).any():
        raise _fail(path, f"all {z.size} heights are dropouts (NaN)")
    return np.ascontiguousarray(z, dtype=np.float64)


def _scaled(values: Any, factor: float) -> Any:
    """``values`` (file units) in metres. Divides by 1/factor when that is an integer
    (mm → / 1000, µm → / 1e6), so that a printed 2.5 µm becomes the double nearest to
    2.5e-6 m, as if typed in metres; multiplies otherwise (inches)."""
    inv = 1.0 / factor
    r = round(inv)
    if r >= 1 and abs(inv - r) <= 1e-12 * inv:
        return values / float(r)
    return values * factor


def _apply_dropout_values(raw: NDArray[Any], opts: _Options) -> NDArray[np.bool_] | None:
    if not opts.dropout_values:
        return None
    return np.isin(raw, np.asarray(opts.dropout_values, dtype=np.float64))


def _agree(name: str, given: float | None, found: float, path: str, rtol: float) -> float:
    if given is None:
        return found
    if abs(given - found) > rtol * abs(found):
        raise _fail(
            path,
            f"{name}={given!r} m given but the file says {name} = {found!r} m (omit {name}= "
            "to use the file's)",
        )
    return given


def _warn_if_not_metres(path: str, z: NDArray[np.float64], what: str) -> None:
    finite = z[np.isfinite(z)]
    if finite.size and float(np.std(finite)) > ASSUMED_METRES_WARN_STD:
        warnings.warn(
            f"{path}: no length unit found, {what} taken as metres, but their standard "
            f"deviation is {float(np.std(finite)):.4g} m; pass length_unit= (e.g. 'mm')",
            UserWarning,
            stacklevel=4,
        )


def _jsonable(value: Any) -> Any:
    if isinstance(value, dict):
        out = {}
        for k, v in value.items():
            if isinstance(v, np.ndarray):
                continue
            out[str(k)] = _jsonable(v)
        return out
    if isinstance(value, list | tuple):
        return [_jsonable(v) for v in value if not isinstance(v, np.ndarray)]
    if isinstance(value, bool | int | str) or value is None:
        return value
    if isinstance(value, float):
        return value if math.isfinite(value) else str(value)
    if isinstance(value, np.generic):
        return _jsonable(value.item())
    return str(value)


# ------------------------------------------------------------------------------------------
# .npy / .npz
# ------------------------------------------------------------------------------------------


def _as_height_array(path: str, arr: Any, what: str) -> NDArray[Any]:
    a = np.asarray(arr)
    if a.dtype.kind not in "fiu":
        raise _fail(path, f"{what} holds {a.dtype} values, not real numbers")
    if a.ndim not in (1, 2):
        raise _fail(path, f"{what} has shape {a.shape}; a profile is 1-D and a scan 2-D")
    if a.size == 0:
        raise _fail(path, f"{what} is empty (shape {a.shape})")
    return a


def _read_npy(path: str, data: bytes, opts: _Options) -> Scan:
    try:
        arr = np.load(BytesIO(data), allow_pickle=False)
    except ValueError as e:
        raise _fail(path, f"not a readable .npy array ({e})") from None
    raw = _as_height_array(path, arr, "the array")
    if opts.dx is None:
        raise _fail(path, "an .npy file holds no spacing: pass dx= (metres)")
    meta: dict[str, Any] = {"format": "npy"}
    factor = opts.unit_factor if opts.unit_factor is not None else 1.0
    meta["units"] = {"z": opts.length_unit or "m (assumed)"}
    z = _scaled(raw.astype(np.float64), factor)
    bad = _apply_dropout_values(raw, opts)
    if bad is not None:
        z[bad] = np.nan
    if opts.length_unit is None:
        _warn_if_not_metres(path, z, "heights")
    z = _finish_z(path, z, opts, meta)
    dy = opts.dy if z.ndim == 2 else None
    if z.ndim == 1 and opts.dy is not None:
        raise _fail(path, "dy= given for a 1-D profile")
    return Scan(z, opts.dx, dy, meta, Path(path))


def _npz_scalar(path: str, npz: Any, key: str) -> float:
    a = np.asarray(npz[key])
    if a.size != 1 or a.dtype.kind not in "fiu":
        raise _fail(path, f"key {key!r} must be one number, got {a.dtype} of shape {a.shape}")
    v = float(a.reshape(()))
    if not (math.isfinite(v) and v > 0):
        raise _fail(path, f"key {key!r} must be > 0, got {v}")
    return v


def _read_npz(path: str, data: bytes, opts: _Options) -> Scan:
    try:
        npz = np.load(BytesIO(data), allow_pickle=False)
    except (ValueError, zipfile.BadZipFile, OSError) as e:
        raise _fail(path, f"not a readable .npz archive ({e})") from None
    if not hasattr(npz, "files"):
        raise _fail(path, "not an .npz archive")
    with npz:
        keys = set(npz.files)
        if "z" not in keys:
            raise _fail(path, f"an .npz without a 'z' array (keys: {sorted(keys)})")
        try:
            raw = _as_height_array(path, npz["z"], "'z'")
            meta: dict[str, Any] = {}
            if "metadata" in keys:
                try:
                    saved = json.loads(str(np.asarray(npz["metadata"]).reshape(())))
                except (ValueError, TypeError):
                    saved = None
                if isinstance(saved, dict):
                    meta.update(saved)
                    meta["saved_format"] = saved.get("format")
            meta["format"] = "npz"
            file_unit: str | None = None
            if "unit" in keys:
                file_unit = str(np.asarray(npz["unit"]).reshape(()))
            file_dx = _npz_scalar(path, npz, "dx") if "dx" in keys else None
            file_dy = _npz_scalar(path, npz, "dy") if "dy" in keys else None
        except ValueError as e:  # e.g. an object array refused by allow_pickle=False
            if isinstance(e, ScanFormatError):
                raise
            raise _fail(path, f"unreadable array in the archive ({e})") from None
    if file_unit is not None:
        factor = _unit_factor(file_unit, path)
        if opts.unit_factor is not None and opts.unit_factor != factor:
            raise _fail(
                path, f"length_unit={opts.length_unit!r} but the file's 'unit' is {file_unit!r}"
            )
        unit_name = file_unit
    elif opts.unit_factor is not None:
        factor, unit_name = opts.unit_factor, str(opts.length_unit)
    else:
        factor, unit_name = 1.0, "m (assumed)"
    meta["units"] = {"z": unit_name, "dx": unit_name}
    if file_dx is None:
        if opts.dx is None:
            raise _fail(path, "an .npz without 'dx' (and no dx= given, metres)")
        dx = opts.dx
    else:
        dx = _agree("dx", opts.dx, float(_scaled(file_dx, factor)), path, 1e-6)
    z = _scaled(raw.astype(np.float64), factor)
    bad = _apply_dropout_values(raw, opts)
    if bad is not None:
        z[bad] = np.nan
    if file_unit is None and opts.unit_factor is None:
        _warn_if_not_metres(path, z, "heights")
    z = _finish_z(path, z, opts, meta)
    if z.ndim == 1:
        if file_dy is not None or opts.dy is not None:
            raise _fail(path, "'dy' given for a 1-D profile")
        dyv: float | None = None
    elif file_dy is None:
        dyv = opts.dy
    else:
        dyv = _agree("dy", opts.dy, float(_scaled(file_dy, factor)), path, 1e-6)
    return Scan(z, dx, dyv, meta, Path(path))


# ------------------------------------------------------------------------------------------
# Delimited text
# ------------------------------------------------------------------------------------------

_COMMENT_PREFIXES = ("#", "%", "//")
_DATA_MARKER = re.compile(r"^[\W_]*(begin\s+|start\s+)?data[\W_]*$", re.IGNORECASE)
_UNIT_IN_BRACKETS = re.compile(r"[\(\[\{]\s*([^\)\]\}]*?)\s*[\)\]\}]")
_UNIT_AFTER_SLASH = re.compile(r"/\s*([^\s/]+)\s*$")
_ROLE_INDEX = re.compile(
    r"^(#|n|no|nr|num|number|index|idx|i|count|sample|point|pt)$"
    r"|\b(point|pt|sample|data point)\s*(no|nr|num|number|index|#)\b|\bindex\b",
    re.IGNORECASE,
)
_ROLE_X = re.compile(
    r"\b(x|distance|dist|position|pos|length|displacement|location|abscissa|s)\b",
    re.IGNORECASE,
)
_ROLE_Z = re.compile(
    r"\b(z|h|height|heights|depth|elevation|profile|texture|level|amplitude|relief"
    r"|topography|value|ordinate)\b",
    re.IGNORECASE,
)
_SPACING_KEY = re.compile(
    r"^(dx|x[ _-]?(step|spacing|increment|interval|resolution)"
    r"|sampl(e|ing)[ _-]?(spacing|interval|distance|step|period)"
    r"|(point|data|sample)[ _-]?spacing|spacing|step[ _-]?size)(?=$|[\s_\-(\[/:])",
    re.IGNORECASE,
)
_NUMBER_WITH_UNIT = re.compile(r"^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*(\S*)\s*$")


def _decode_text(path: str, data: bytes) -> str:
    head = data[:65536]
    if b"\x00" in head:
        raise _fail(path, "not a scan: a binary file (not .npy, .npz, .x3p or text)")
    control = sum(1 for b in head if b < 32 and b not in (9, 10, 12, 13))
    if control > 0.01 * len(head):
        raise _fail(path, "not a scan: a binary file (not .npy, .npz, .x3p or text)")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        return data.decode("latin-1")  # µ as 0xB5 in old Windows files


def _split(line: str, delimiter: str | None) -> list[str]:
    if delimiter is None:
        return line.split()
    return [f.strip() for f in line.split(delimiter)]


def _is_comment(line: str) -> bool:
    return line.startswith(_COMMENT_PREFIXES)


def _is_value(tok: str, nan_set: frozenset[str], decimal_comma: bool) -> bool | None:
    """True for a number, False for a dropout token, None for anything else."""
    if tok.lower() in nan_set:
        return False
    if decimal_comma:
        tok = tok.replace(",", ".")
    try:
        float(tok)
    except ValueError:
        return None
    return True


def _numeric_row(fields: list[str], nan_set: frozenset[str], decimal_comma: bool) -> bool:
    any_number = False
    for f in fields:
        kind = _is_value(f, nan_set, decimal_comma)
        if kind is None:
            return False
        any_number = any_number or kind
    return any_number


def _data_row(fields: list[str], nan_set: frozenset[str], decimal_comma: bool) -> bool:
    """Numbers or dropout tokens only (a row of dropouts continues a data block)."""
    return all(_is_value(f, nan_set, decimal_comma) is not None for f in fields)


def _can_start(fields: list[str], nan_set: frozenset[str], decimal_comma: bool) -> bool:
    """A row that can open a data block: numbers and dropout tokens, not all fields empty."""
    return _data_row(fields, nan_set, decimal_comma) and any(fields)


def _clean(line: str, delimiter: str | None) -> str:
    """Strip blanks around a line, but not a tab delimiter (a trailing empty field)."""
    return line.strip(" \r\n\f\v") if delimiter == "\t" else line.strip()


def _detect_delimiter(lines: list[str], nan_set: frozenset[str]) -> str | None:
    """Tab, ``;`` or ``,`` (in that order) if it splits some sampled lines into two or more
    numbers and dropout tokens, and at least half as many as whitespace splitting finds rows
    of numbers (so that a date "2021,10,11" in the header of a one-column file does not
    decide); else None (whitespace)."""
    sample = [ln for ln in lines[-200:] if ln.strip() and not _is_comment(ln.strip())]
    if len(sample) > 50:
        mid = len(sample) // 2
        sample = sample[mid - 25 : mid + 25]
    n_any = sum(_data_row(ln.split(), nan_set, False) for ln in sample)
    for d in ("\t", ";", ","):
        n_data = 0
        for ln in sample:
            f = _split(_clean(ln, d), d)
            if len(f) >= 2 and (
                _data_row(f, nan_set, False) or (d != "," and _data_row(f, nan_set, True))
            ):
                n_data += 1
        if n_data and n_data >= 0.5 * n_any:
            return d
    return None


def _name_unit(name: str) -> tuple[str | None, str]:
    """(unit or None, name without the unit). An unknown bracketed unit is returned as is;
    the caller refuses it if the column is used."""
    found = list(_UNIT_IN_BRACKETS.finditer(name))
    if found:
        m = found[-1]
        inner = m.group(1).strip()
        bare = (name[: m.start()] + name[m.end() :]).strip()
        if _lookup_unit(inner) is not None:
            return inner, bare
        first = re.split(r"[,;\s]+", inner)[0] if inner else ""
        if first and _lookup_unit(first) is not None:
            return first, bare
        return inner, bare
    m2 = _UNIT_AFTER_SLASH.search(name)
    if m2 and _lookup_unit(m2.group(1)) is not None:
        return m2.group(1), name[: m2.start()].strip()
    words = re.split(r"[\s_]+", name.strip())
    if len(words) >= 2 and words[-1].lower() not in ("in",) and _lookup_unit(words[-1]):
        return words[-1], " ".join(words[:-1])
    if len(words) >= 3 and words[-2].lower() == "in" and _lookup_unit(words[-1]):
        return words[-1], " ".join(words[:-2])
    return None, name.strip()


def _role(name: str) -> str | None:
    _, bare = _name_unit(name)
    norm = re.sub(r"[_\-.:]+", " ", bare).strip()
    if not norm:
        return None
    if _ROLE_INDEX.search(norm):
        return "index"
    if _ROLE_Z.search(norm):
        return "z"
    if _ROLE_X.search(norm):
        return "x"
    return None


def _column_index(sel: int | str, names: list[str] | None, n: int, path: str) -> int:
    if isinstance(sel, bool):
        raise InvalidParameterError(f"columns: expected an index or a name, got {sel!r}")
    if isinstance(sel, int):
        if not -n <= sel < n:
            raise _fail(path, f"columns: index {sel} out of range for {n} column(s)")
        return sel % n
    if isinstance(sel, str):
        if names is None:
            raise _fail(path, f"columns: no column names in the file to match {sel!r}")
        want = sel.strip().lower()
        for i, nm in enumerate(names):
            if nm.strip().lower() == want or _name_unit(nm)[1].lower() == want:
                return i
        raise _fail(path, f"columns: no column named {sel!r} (columns: {names})")
    raise InvalidParameterError(f"columns: expected an index or a name, got {sel!r}")


def _pick_columns(
    columns: Any, names: list[str] | None, n: int, path: str
) -> tuple[int | None, int]:
    if columns is not None:
        if isinstance(columns, int | str):
            return None, _column_index(columns, names, n, path)
        sel = list(columns)
        if len(sel) != 2:
            raise InvalidParameterError(
                f"columns must be a z column or an (x, z) pair, got {columns!r}"
            )
        xs, zs = sel
        if zs is None:
            raise InvalidParameterError("columns: the z column cannot be None")
        xi = None if xs is None else _column_index(xs, names, n, path)
        zi = _column_index(zs, names, n, path)
        if xi == zi:
            raise InvalidParameterError(f"columns: x and z are the same column ({zi})")
        return xi, zi
    if n == 1:
        return None, 0
    roles = [_role(nm) for nm in names] if names is not None else [None] * n
    if n == 2:
        if roles[0] == "index" and roles[1] != "index":
            return None, 1
        if roles == ["z", "x"]:
            return 1, 0
        return 0, 1
    zs_ = [i for i, r in enumerate(roles) if r == "z"]
    xs_ = [i for i, r in enumerate(roles) if r == "x"]
    if zs_:
        return (xs_[0] if xs_ else None), zs_[0]
    shown = f" named {names}" if names is not None else " without names"
    raise _fail(
        path,
        f"{n} columns{shown} and no way to tell which holds z (and x); pass columns=(x, z)",
    )


def _resolution(tok: str) -> float:
    """One unit of the last printed digit of a number token."""
    t = tok.strip().lower().replace(",", ".")
    exp = 0
    if "e" in t:
        t, e = t.split("e", 1)
        exp = int(e)
    decimals = len(t) - t.index(".") - 1 if "." in t else 0
    return 10.0 ** (exp - decimals)


def _header_pairs(header: list[str], delimiter: str | None) -> tuple[dict[str, str], list[str]]:
    pairs: dict[str, str] = {}
    other: list[str] = []
    for line in header:
        s = line.strip()
        if _is_comment(s):
            s = s.lstrip("#%/").strip()
        if not s or _DATA_MARKER.match(s):
            continue
        fields = [f.strip() for f in s.split(delimiter)] if delimiter else []
        while fields and not fields[-1]:
            fields.pop()
        if len(fields) >= 2 and fields[0]:
            pairs[fields[0].rstrip(":").strip()] = " ".join(fields[1:]).strip()
            continue
        m = re.match(r"^([^:=]+?)\s*[:=]\s*(.*)$", s)
        if m:
            pairs[m.group(1).strip()] = m.group(2).strip()
        else:
            other.append(s)
    return pairs, other


def _spacing_from_header(
    pairs: dict[str, str], opts: _Options, path: str
) -> tuple[float, str, str] | None:
    """(dx in metres, key, unit) from a header line such as ``sample_spacing_mm: 0.5``."""
    for key, value in pairs.items():
        if not _SPACING_KEY.match(key.strip()):
            continue
        m = _NUMBER_WITH_UNIT.match(value)
        if not m:
            continue
        unit = m.group(2) or _name_unit(key)[0]
        if unit:
            f = _lookup_unit(unit)
            if f is None:
                raise _fail(path, f"unknown length unit {unit!r} in header line {key!r}")
        else:
            f = opts.unit_factor if opts.unit_factor is not None else 1.0
            unit = opts.length_unit or "m (assumed)"
        v = float(_scaled(float(m.group(1)), f))
        if v > 0 and math.isfinite(v):
            return v, key, unit
    return None


def _read_text(path: str, data: bytes, opts: _Options) -> Scan:
    text = _decode_text(path, data)
    lines = text.splitlines()
    body = lines[opts.skip_rows :]
    skipped = lines[: opts.skip_rows]
    if not any(ln.strip() for ln in body):
        raise _fail(path, "no rows of numbers found (the file is blank)")
    nan_set = NAN_TOKENS | opts.nan_tokens
    if opts.delimiter is None:
        delim = _detect_delimiter(body, nan_set)
    elif opts.delimiter.strip() == "" or opts.delimiter.lower() == "whitespace":
        delim = None
    else:
        delim = opts.delimiter

    # decimal comma: only when ',' is not the delimiter and the data tokens look like "1,5"
    decimal_comma = False
    if delim != ",":
        sample = [ln.strip() for ln in body[-100:] if ln.strip() and not _is_comment(ln.strip())]
        with_point = sum(_numeric_row(_split(ln, delim), nan_set, False) for ln in sample)
        with_comma = sum(
            "," in ln and _numeric_row(_split(ln, delim), nan_set, True) for ln in sample
        )
        decimal_comma = with_comma > with_point

    # the data block starts at the first row of numbers (dropout tokens allowed) followed by
    # such a row of the same width, or at a lone last row; everything before it is header
    entries = [
        (i, _clean(ln, delim))
        for i, ln in enumerate(body)
        if ln.strip() and not _is_comment(ln.strip())
    ]
    start = None
    for k, (_, ln) in enumerate(entries):
        f = _split(ln, delim)
        if not _can_start(f, nan_set, decimal_comma):
            continue
        if k + 1 == len(entries):
            start = k
            break
        f2 = _split(entries[k + 1][1], delim)
        if len(f2) == len(f) and _data_row(f2, nan_set, decimal_comma):
            start = k
            break
    if start is None:
        raise _fail(path, "no rows of numbers found (not a scan)")
    n_fields = len(_split(entries[start][1], delim))
    first_line = entries[start][0]
    # a header line that is a full-width row of numbers means the rows of numbers were
    # broken by a bad line, not that the header ended: refuse rather than drop rows
    for k in range(start):
        f = _split(entries[k][1], delim)
        if len(f) == n_fields and _numeric_row(f, nan_set, decimal_comma):
            bad_i, bad_line = entries[k + 1]
            raise _fail(
                path,
                f"line {bad_i + 1 + opts.skip_rows}: {bad_line[:80]!r} breaks the rows of "
                f"numbers that begin at line {entries[k][0] + 1 + opts.skip_rows} (if the "
                "lines before it are a header, pass skip_rows=)",
            )
    header = skipped + body[:first_line]

    rows: list[list[str]] = []
    linenos: list[int] = []
    for i in range(first_line, len(body)):
        s = _clean(body[i], delim)
        if not s.strip() or _is_comment(s.strip()):
            continue
        f = _split(s, delim)
        lineno = i + 1 + opts.skip_rows
        if len(f) != n_fields:
            raise _fail(
                path,
                f"line {lineno}: {len(f)} field(s) where the data rows have {n_fields}: {s[:80]!r}",
            )
        rows.append(f)
        linenos.append(lineno)

    # drop columns that are empty on every row (a trailing delimiter)
    keep = [c for c in range(n_fields) if any(r[c] != "" for r in rows)]
    if not keep:
        raise _fail(path, "no rows of numbers found (every field is empty)")

    # column names: the header line just before the data, if it splits into as many fields
    names: list[str] | None = None
    header_for_pairs = header
    nonblank = [ln for ln in header if ln.strip()]
    if nonblank:
        cand = nonblank[-1].strip()
        if _is_comment(cand):
            cand = cand.lstrip("#%/").strip()
        nf = _split(cand, delim)
        if delim is None and len(nf) != n_fields:
            # whitespace-delimited names may hold spaces: "Depth (mm)", or "x (mm)  z (mm)"
            if n_fields == 1 and not re.search(r"[:=]", cand):
                nf = [cand]
            elif n_fields > 1 and len(re.split(r"\t|\s{2,}", cand)) == n_fields:
                nf = re.split(r"\t|\s{2,}", cand)
        while len(nf) > len(keep) and nf and nf[-1] == "":
            nf.pop()
        if len(nf) == n_fields:
            nf = [nf[c] for c in keep]
        has_letters = any(re.search(r"[^\W\d_]", f) for f in nf)
        if len(nf) == len(keep) and has_letters and not _DATA_MARKER.match(cand):
            names = nf
            idx = len(header) - 1 - header[::-1].index(nonblank[-1])
            header_for_pairs = header[:idx]
    cols = [[r[c] for r in rows] for c in keep]
    pairs, other = _header_pairs(header_for_pairs, delim)

    xi, zi = _pick_columns(opts.columns, names, len(keep), path)
    meta: dict[str, Any] = {"format": "text", "header": pairs}
    if other:
        meta["header_lines"] = other
    if any(_DATA_MARKER.match(ln.strip()) and "*" in ln for ln in header):
        if names is not None and any("depth" in nm.lower() for nm in names):
            meta["dialect"] = "captif"
    meta["delimiter"] = "whitespace" if delim is None else delim
    if decimal_comma:
        meta["decimal"] = ","
    meta["columns"] = names
    meta["n_rows"] = len(rows)

    found: dict[str, int] = {}

    def convert(c: int) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
        toks = cols[c]
        vals = np.empty(len(toks), dtype=np.float64)
        isnan = np.zeros(len(toks), dtype=bool)
        for k, tok in enumerate(toks):
            if tok.lower() in nan_set:
                vals[k] = np.nan
                isnan[k] = True
                found[tok] = found.get(tok, 0) + 1
                continue
            try:
                vals[k] = float(tok.replace(",", ".") if decimal_comma else tok)
            except ValueError:
                label = names[c] if names else f"{c}"
                raise _fail(
                    path,
                    f"line {linenos[k]}: {tok!r} in column {label!r} is neither a number "
                    "nor a dropout token",
                ) from None
        return vals, isnan

    for c in range(len(keep)):
        if c not in (xi, zi):
            convert(c)  # every row must be a row of numbers
    found.clear()
    zraw, _ = convert(zi)
    meta["nan_tokens_found"] = dict(found)

    def unit_of(c: int) -> tuple[float, str]:
        name = names[c] if names is not None else None
        stated = _name_unit(name)[0] if name is not None else None
        if stated is not None:
            f = _lookup_unit(stated)
            if f is None:
                raise _fail(path, f"unknown length unit {stated!r} in column {name!r}")
            if opts.unit_factor is not None and opts.unit_factor != f:
                raise _fail(
                    path, f"length_unit={opts.length_unit!r} but column {name!r} states {stated!r}"
                )
            return f, stated
        if opts.unit_factor is not None:
            return opts.unit_factor, str(opts.length_unit)
        return 1.0, "m (assumed)"

    zf, zunit = unit_of(zi)
    units: dict[str, str] = {"z": zunit}
    z = _scaled(zraw, zf)
    bad = _apply_dropout_values(zraw, opts)
    if bad is not None:
        z[bad] = np.nan
    if names is not None:
        meta["z_column"] = names[zi]
        if "depth" in names[zi].lower():
            meta["z_sign"] = (
                "kept as in the file: the 'Depth' column is a height, positive up (CAPTIF's "
                "own reader, captif-slp, reads it as relative_height_mm; its reference plates "
                "read > 30 mm)"
                if meta.get("dialect") == "captif"
                else "kept as in the file ('depth' column); pass flip_z=True if it grows downward"
            )
    if zunit.endswith("(assumed)"):
        _warn_if_not_metres(path, z, "heights")

    if xi is not None:
        xraw, xnan = convert(xi)
        if xnan.any():
            k = int(np.argmax(xnan))
            raise _fail(
                path,
                f"x column has {int(xnan.sum())} missing value(s), the first at line "
                f"{linenos[k]}: every row needs its x",
            )
        if not np.isfinite(xraw).all():
            k = int(np.argmax(~np.isfinite(xraw)))
            raise _fail(path, f"line {linenos[k]}: x is {cols[xi][k]!r}, not a finite number")
        xf, xunit = unit_of(xi)
        units["x"] = xunit
        if names is not None:
            meta["x_column"] = names[xi]
        q = _scaled(np.array([_resolution(t) for t in cols[xi]]), xf)
        dx_fit, x0, dev, reversed_ = _uniform_x(path, _scaled(xraw, xf), q, linenos, xunit, xf)
        if reversed_:
            z = z[::-1].copy()
            meta["x_reversed"] = True
        meta["x0"] = x0
        meta["x_max_deviation"] = dev
        dx = _agree("dx", opts.dx, dx_fit, path, X_UNIFORM_RTOL)
    else:
        if opts.dx is not None:
            dx = opts.dx
        else:
            hdr = _spacing_from_header(pairs, opts, path)
            if hdr is None:
                what = f"column {names[zi]!r}" if names else "one column"
                raise _fail(
                    path,
                    f"heights only ({what}) and no spacing in the file: pass dx= (metres)",
                )
            dx, key, hunit = hdr
            meta["dx_from_header"] = key
            units["dx"] = hunit
    meta["units"] = units
    meta["z_points"] = int(z.size)
    z = _finish_z(path, z, opts, meta)
    if z.size < 2:
        raise _fail(path, "a single row of numbers; a profile needs at least 2 points")
    if opts.dy is not None:
        raise _fail(path, "dy= given, but a text file holds one profile")
    return Scan(z, dx, None, meta, Path(path))


def _uniform_x(
    path: str,
    x: NDArray[np.float64],
    q: NDArray[np.float64],
    linenos: list[int],
    unit: str,
    factor: float,
) -> tuple[float, float, float, bool]:
    """Least-squares step and origin of an x column, checked for uniformity.

    Returns (dx > 0, x0, largest deviation, reversed?) in metres."""
    n = x.size
    if n < 2:
        raise _fail(path, "a single row of numbers; a profile needs at least 2 points")
    i = np.arange(n, dtype=np.float64)
    im = (n - 1) / 2.0
    xm = float(np.mean(x))
    slope = float(np.sum((i - im) * (x - xm)) / np.sum((i - im) ** 2))
    resid = x - (xm + slope * (i - im))
    tol = 0.5 * q + X_UNIFORM_RTOL * abs(slope)
    over = np.abs(resid) > tol
    steps = np.diff(x)
    if slope == 0.0 or over.any():
        k = int(np.argmax(np.abs(resid) - tol))
        u = unit.replace(" (assumed)", "")
        s = 1.0 / factor
        raise _fail(
            path,
            f"x column not uniform: step varies from {float(steps.min()) * s:.6g} to "
            f"{float(steps.max()) * s:.6g} {u} (median {float(np.median(steps)) * s:.6g}); "
            f"line {linenos[k]} is {abs(float(resid[k])) * s:.3g} {u} off the fitted grid, "
            f"more than half its print resolution plus {100 * X_UNIFORM_RTOL:g} % of a step",
        )
    x0 = xm - slope * im
    if slope < 0:
        return -slope, float(x0 + slope * (n - 1)), float(np.max(np.abs(resid))), True
    return slope, float(x0), float(np.max(np.abs(resid))), False


# ------------------------------------------------------------------------------------------
# ISO 25178-72 x3p
# ------------------------------------------------------------------------------------------


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def _child(el: ET.Element | None, name: str) -> ET.Element | None:
    if el is None:
        return None
    for c in el:
        if _local(c.tag) == name:
            return c
    return None


def _path(el: ET.Element | None, *names: str) -> ET.Element | None:
    for n in names:
        el = _child(el, n)
    return el


def _text(el: ET.Element | None) -> str | None:
    if el is None or el.text is None:
        return None
    t = el.text.strip()
    return t or None


def _flatten(el: ET.Element, prefix: str = "") -> dict[str, str]:
    out: dict[str, str] = {}
    for c in el:
        key = prefix + _local(c.tag)
        if len(c):
            out.update(_flatten(c, key + "/"))
        else:
            out[key] = (c.text or "").strip()
    return out


def _float_field(path: str, el: ET.Element | None, what: str, default: float | None) -> float:
    t = _text(el)
    if t is None:
        if default is None:
            raise _fail(path, f"main.xml has no {what}")
        return default
    try:
        return float(t)
    except ValueError:
        raise _fail(path, f"main.xml: {what} is {t!r}, not a number") from None


def _int_field(path: str, el: ET.Element | None, what: str) -> int:
    t = _text(el)
    if t is None:
        raise _fail(path, f"main.xml has no {what}")
    try:
        v = int(t)
    except ValueError:
        raise _fail(path, f"main.xml: {what} is {t!r}, not an integer") from None
    if v < 1:
        raise _fail(path, f"main.xml: {what} is {v}")
    return v


def _member(names: list[str], prefix: str, link: str) -> str | None:
    link = link.replace("\\", "/").lstrip("/")
    for cand in (prefix + link, link):
        if cand in names:
            return cand
    low = {n.lower(): n for n in names}
    for cand in (prefix + link, link):
        if cand.lower() in low:
            return low[cand.lower()]
    return None


def _read_x3p(path: str, data: bytes, opts: _Options) -> Scan:
    try:
        zf = zipfile.ZipFile(BytesIO(data))
    except zipfile.BadZipFile as e:
        raise _fail(path, f"not a valid zip archive ({e})") from None
    if opts.unit_factor is not None and opts.unit_factor != 1.0:
        raise _fail(path, f"x3p stores metres; length_unit={opts.length_unit!r} does not apply")
    with zf:
        names = [n for n in zf.namelist() if not n.startswith("__MACOSX/") and not n.endswith("/")]
        mains = [n for n in names if n.rsplit("/", 1)[-1].lower() == "main.xml"]
        if not mains:
            raise _fail(path, "a zip archive without main.xml: not an x3p file")
        main = min(mains, key=lambda n: (n.count("/"), n))
        prefix = main[: -len("main.xml")]

        def read(member: str, expected: int | None = None) -> bytes:
            info = zf.getinfo(member)
            if expected is not None and info.file_size != expected:
                raise _fail(
                    path,
                    f"{member} holds {info.file_size} bytes where main.xml's dimensions and "
                    f"data type need {expected}",
                )
            try:
                return zf.read(member)
            except (zipfile.BadZipFile, zlib.error, OSError) as e:
                raise _fail(path, f"{member} cannot be extracted ({e})") from None

        xml_bytes = read(main)
        try:
            root = ET.fromstring(xml_bytes)
        except ET.ParseError as e:
            raise _fail(path, f"{main} is not valid XML ({e})") from None
        r1, r2, r3, r4 = (_child(root, f"Record{k}") for k in (1, 2, 3, 4))
        if r1 is None or r3 is None:
            raise _fail(path, f"{main} has no Record1/Record3: not an ISO 5436-2 x3p document")
        meta: dict[str, Any] = {"format": "x3p", "member": main}
        meta["revision"] = _text(_child(r1, "Revision"))
        feature = (_text(_child(r1, "FeatureType")) or "SUR").upper()
        meta["feature_type"] = feature
        meta["header"] = _flatten(r2) if r2 is not None else {}
        if feature not in ("SUR", "PRF"):
            raise _fail(
                path, f"FeatureType {feature!r}: only surfaces (SUR) and profiles (PRF) are read"
            )
        axes_el = _path(r1, "Axes")
        axes: dict[str, Any] = {}
        for ax in ("CX", "CY", "CZ"):
            a = _child(axes_el, ax)
            if a is None:
                if ax == "CY" and feature == "PRF":
                    continue
                raise _fail(path, f"main.xml has no Record1/Axes/{ax}")
            axes[ax] = {_local(c.tag): (c.text or "").strip() for c in a if not len(c) and c.text}
        origin = _text(_child(axes_el, "Origin"))
        if origin:
            axes["Origin"] = origin
        meta["axes"] = axes
        for ax in ("CX", "CY"):
            if (
                ax in axes
                and axes[ax].get("AxisType", "I").upper() != "I"
                and not (ax == "CY" and feature == "PRF")
            ):
                raise _fail(
                    path,
                    f"axis {ax} has AxisType {axes[ax].get('AxisType')!r}: only incremental "
                    "(I) axes, i.e. a regular grid, are read, not point lists",
                )
        dx = abs(_float_field(path, _path(axes_el, "CX", "Increment"), "CX Increment", None))
        if not dx > 0:
            raise _fail(path, "CX Increment is 0")
        cz = _child(axes_el, "CZ")
        dtype_code = (_text(_child(cz, "DataType")) or "").upper()
        cz_inc = _float_field(path, _child(cz, "Increment"), "CZ Increment", 1.0)
        cz_off = _float_field(path, _child(cz, "Offset"), "CZ Offset", 0.0)

        dims = _path(r3, "MatrixDimension")
        if dims is None:
            if _path(r3, "ListDimension") is not None:
                raise _fail(path, "the points are a list (ListDimension), not a grid")
            raise _fail(path, "main.xml has no Record3/MatrixDimension")
        nx = _int_field(path, _child(dims, "SizeX"), "SizeX")
        ny = _int_field(path, _child(dims, "SizeY"), "SizeY")
        nz = _int_field(path, _child(dims, "SizeZ"), "SizeZ")
        meta["size"] = {"SizeX": nx, "SizeY": ny, "SizeZ": nz}
        if nz != 1:
            raise _fail(path, f"SizeZ = {nz} layers; only single-layer grids are read")
        n = nx * ny
        checksums: dict[str, str] = {}

        def check_md5(label: str, blob: bytes, expected: str | None) -> None:
            if not expected:
                checksums[label] = "absent"
                return
            got = hashlib.md5(blob).hexdigest()
            if got.lower() == expected.strip().lower()[:32]:
                checksums[label] = "ok"
            else:
                checksums[label] = "mismatch"
                warnings.warn(
                    f"{path}: MD5 of {label} is {got}, main.xml says {expected}: the file may "
                    "be corrupt",
                    UserWarning,
                    stacklevel=4,
                )

        link = _path(r3, "DataLink")
        valid: NDArray[np.bool_] | None = None
        if link is not None:
            if dtype_code not in _X3P_DTYPES:
                raise _fail(path, f"CZ DataType {dtype_code or None!r}: expected I, L, F or D")
            dt = np.dtype(_X3P_DTYPES[dtype_code])
            pdl = _text(_child(link, "PointDataLink"))
            if pdl is None:
                raise _fail(path, "Record3/DataLink has no PointDataLink")
            member = _member(names, prefix, pdl)
            if member is None:
                raise _fail(path, f"main.xml links {pdl!r}, which is not in the archive")
            blob = read(member, n * dt.itemsize)
            check_md5(member, blob, _text(_child(link, "MD5ChecksumPointData")))
            raw: NDArray[Any] = np.frombuffer(blob, dtype=dt).reshape(ny, nx)
            vpl = _text(_child(link, "ValidPointsLink"))
            if vpl is not None:
                vmember = _member(names, prefix, vpl)
                if vmember is None:
                    raise _fail(path, f"main.xml links {vpl!r}, which is not in the archive")
                bits = read(vmember, (n + 7) // 8)
                check_md5(vmember, bits, _text(_child(link, "MD5ChecksumValidPoints")))
                # bit k of byte b is point 8b + k (least significant bit first), 1 = valid
                valid = (
                    np.unpackbits(np.frombuffer(bits, np.uint8), bitorder="little")[:n]
                    .astype(bool)
                    .reshape(ny, nx)
                )
        else:
            dl = _path(r3, "DataList")
            if dl is None:
                raise _fail(path, "Record3 has neither DataLink nor DataList: no heights")
            datums = [c for c in dl if _local(c.tag) == "Datum"]
            if len(datums) != n:
                raise _fail(path, f"DataList has {len(datums)} points, SizeX·SizeY = {n}")
            vals = np.full(n, np.nan)
            for k, d in enumerate(datums):
                t = _text(d)
                if t is not None:
                    try:
                        vals[k] = float(t.rsplit(";", 1)[-1])
                    except ValueError:
                        raise _fail(path, f"DataList point {k}: {t!r} is not a number") from None
            raw = vals.reshape(ny, nx)
            if dtype_code not in _X3P_DTYPES:
                dtype_code = "D"

        if dtype_code in ("I", "L"):
            z = raw.astype(np.float64) * cz_inc + cz_off
        else:
            z = raw.astype(np.float64) + cz_off
            if cz_inc != 1.0:
                meta["cz_increment_ignored"] = cz_inc
        bad = _apply_dropout_values(raw, opts)
        if bad is not None:
            z[bad] = np.nan
        if valid is not None:
            z[~valid] = np.nan
            meta["n_flagged_invalid"] = int((~valid).sum())
        meta["n_nan_in_data"] = int(np.isnan(raw).sum()) if raw.dtype.kind == "f" else 0

        # main.xml's own checksum file (Record4)
        cfile = _text(_child(r4, "ChecksumFile"))
        if cfile is not None:
            cmember = _member(names, prefix, cfile)
            if cmember is not None:
                txt = read(cmember).decode("ascii", "replace").split()
                check_md5(main, xml_bytes, txt[0] if txt else None)
            else:
                checksums[main] = "absent"
        meta["checksums"] = checksums

        # mask image
        if not (isinstance(opts.mask, str) and opts.mask == "ignore"):
            pngs = [
                m
                for m in names
                if m.lower().endswith(".png") and m.startswith(prefix) and "/." not in m
            ]
            chosen = [m for m in pngs if m.rsplit("/", 1)[-1].lower() == "mask.png"] or (
                pngs if len(pngs) == 1 else []
            )
            if chosen:
                invalid = _x3p_mask(path, read(chosen[0]), chosen[0], r3, (ny, nx), opts, meta)
                if invalid is not None:
                    z[invalid] = np.nan
            elif not isinstance(opts.mask, str) or opts.mask != "auto":
                raise _fail(path, f"mask={opts.mask!r} given but the file has no mask image")

    meta["units"] = {"x": "m", "y": "m", "z": "m"}
    z = _finish_z(path, z, opts, meta)
    meta["n_invalid"] = int(np.isnan(z).sum())
    dx = _agree("dx", opts.dx, dx, path, 1e-6)
    if ny == 1:
        return Scan(z.reshape(nx), dx, None, meta, Path(path))
    dy = abs(_float_field(path, _path(axes_el, "CY", "Increment"), "CY Increment", None))
    if not dy > 0:
        raise _fail(path, "CY Increment is 0")
    dy = _agree("dy", opts.dy, dy, path, 1e-6)
    return Scan(z, dx, dy, meta, Path(path))


def _x3p_mask(
    path: str,
    png: bytes,
    member: str,
    r3: ET.Element,
    shape: tuple[int, int],
    opts: _Options,
    meta: dict[str, Any],
) -> NDArray[np.bool_] | None:
    """Decode the mask image, record it in ``meta["mask"]``, return the invalid points."""
    try:
        img = _decode_png(png)
    except _PNGError as e:
        raise _fail(path, f"{member}: {e}") from None
    h, w, c = img.shape
    if (h, w) != shape:
        warnings.warn(
            f"{path}: mask {member} is {w}×{h} pixels, the grid is {shape[1]}×{shape[0]}; "
            "the mask is ignored",
            UserWarning,
            stacklevel=4,
        )
        meta["mask"] = {"file": member, "ignored": f"size {w}×{h} does not match the grid"}
        return None
    rgb = img[..., :3] if c >= 3 else np.repeat(img[..., :1], 3, axis=2)
    alpha = img[..., -1] if c in (2, 4) else None
    mask_el = _child(r3, "Mask")
    background = (_text(_child(mask_el, "Background")) or "").lower() or None
    annotations: dict[str, str] = {}
    ann_el = _path(mask_el, "Annotations")
    for a in list(ann_el) if ann_el is not None else []:
        colour = (a.get("color") or "").strip().lower()
        label = (a.text or "").strip()
        if colour and label and colour not in annotations:
            annotations[colour] = label
    packed = (
        (rgb[..., 0].astype(np.uint32) << 16) | (rgb[..., 1].astype(np.uint32) << 8) | rgb[..., 2]
    )
    codes, counts = np.unique(packed, return_counts=True)
    fractions = {
        f"#{int(k):06x}": float(v) / packed.size for k, v in zip(codes, counts, strict=True)
    }
    transparent = alpha == 0 if alpha is not None else np.zeros(shape, dtype=bool)

    def colour_mask(colours: Collection[str]) -> NDArray[np.bool_]:
        want = [int(col[1:], 16) for col in colours]
        return np.isin(packed, np.asarray(want, dtype=np.uint32))

    mode = opts.mask
    invalid_colours: list[str] = []
    if isinstance(mode, str) and mode == "auto":
        annotation_style = mask_el is not None or len(codes) > 2
        if annotation_style:
            invalid = None
        else:
            black = packed == 0
            invalid = black | transparent
            invalid_colours = ["#000000"] if black.any() else []
    elif isinstance(mode, str) and mode == "background":
        bg = background or X3PTOOLS_DEFAULT_BACKGROUND
        if not re.fullmatch(r"#[0-9a-f]{6}", bg):
            raise _fail(path, f"mask background {bg!r} is not a #rrggbb colour")
        invalid = ~colour_mask([bg]) & ~transparent
        invalid_colours = [k for k in fractions if k != bg]
    elif isinstance(mode, str):
        raise InvalidParameterError(
            f"mask must be 'auto', 'background', 'ignore' or a collection of annotation "
            f"labels or '#rrggbb' colours, got {mode!r}"
        )
    else:
        by_label = {v.lower(): k for k, v in annotations.items()}
        for item in mode:
            s = str(item).strip().lower()
            if re.fullmatch(r"#[0-9a-f]{6}", s):
                invalid_colours.append(s)
            elif s in by_label:
                invalid_colours.append(by_label[s])
            else:
                raise _fail(
                    path,
                    f"mask: no annotation {item!r} in main.xml (annotations: "
                    f"{sorted(set(annotations.values()))}); give labels or '#rrggbb' colours",
                )
        invalid = colour_mask(invalid_colours)
    meta["mask"] = {
        "file": member,
        "rgb": rgb,
        "alpha": alpha,
        "background": background,
        "annotations": annotations,
        "fractions": fractions,
        "invalid_colours": invalid_colours,
        "n_masked": 0 if invalid is None else int(invalid.sum()),
    }
    return invalid


# ------------------------------------------------------------------------------------------
# PNG decoding (for x3p masks)
# ------------------------------------------------------------------------------------------

_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_PNG_DEPTHS = {0: (1, 2, 4, 8, 16), 2: (8, 16), 3: (1, 2, 4, 8), 4: (8, 16), 6: (8, 16)}
_PNG_CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}
# Adam7 passes: (first column, first row, column step, row step)
_ADAM7 = (
    (0, 0, 8, 8),
    (4, 0, 8, 8),
    (0, 4, 4, 8),
    (2, 0, 4, 4),
    (0, 2, 2, 4),
    (1, 0, 2, 2),
    (0, 1, 1, 2),
)


class _PNGError(ValueError):
    pass


def _decode_png(data: bytes) -> NDArray[np.uint8]:
    """Decode a PNG image to a (height, width, channels) uint8 array.

    Hand-written with zlib and NumPy so that x3p mask images load without an image library:
    the package's only run-time dependency is NumPy (no Pillow). It follows the PNG
    specification (ISO/IEC 15948) for every standard image: colour types 0 (grey),
    2 (RGB), 3 (palette, with tRNS transparency), 4 (grey + alpha) and 6 (RGBA); bit depths
    1, 2, 4, 8 and 16; the five filter types; Adam7 interlacing; chunk CRCs checked.
    Channels returned: 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA (palette images become RGB, or
    RGBA with tRNS; a tRNS key colour of grey or RGB images adds an alpha channel). 16-bit
    samples keep their high byte; grey below 8 bits is scaled to 0–255, as viewers show it.
    """
    if not data.startswith(_PNG_SIGNATURE):
        raise _PNGError("not a PNG image (bad signature)")
    pos = len(_PNG_SIGNATURE)
    ihdr: tuple[int, ...] | None = None
    plte: NDArray[np.uint8] | None = None
    trns: bytes | None = None
    idat: list[bytes] = []
    while True:
        if pos + 8 > len(data):
            raise _PNGError("truncated PNG (no IEND chunk)")
        length, ctype = struct.unpack(">I4s", data[pos : pos + 8])
        body = data[pos + 8 : pos + 8 + length]
        crc = data[pos + 8 + length : pos + 12 + length]
        if len(body) != length or len(crc) != 4:
            raise _PNGError(f"truncated PNG (in a {ctype!r} chunk)")
        if zlib.crc32(ctype + body) != struct.unpack(">I", crc)[0]:
            raise _PNGError(f"corrupt PNG (CRC mismatch in a {ctype.decode('latin-1')} chunk)")
        pos += 12 + length
        if ihdr is None and ctype != b"IHDR":
            raise _PNGError("corrupt PNG (first chunk is not IHDR)")
        if ctype == b"IHDR":
            if length != 13:
                raise _PNGError("corrupt PNG (IHDR of wrong length)")
            ihdr = struct.unpack(">IIBBBBB", body)
        elif ctype == b"PLTE":
            if length % 3 or length == 0:
                raise _PNGError("corrupt PNG (PLTE length not a multiple of 3)")
            plte = np.frombuffer(body, dtype=np.uint8).reshape(-1, 3)
        elif ctype == b"tRNS":
            trns = body
        elif ctype == b"IDAT":
            idat.append(body)
        elif ctype == b"IEND":
            break
        elif not ctype[0] & 0x20:
            raise _PNGError(f"unsupported critical PNG chunk {ctype.decode('latin-1')}")
    assert ihdr is not None
    width, height, depth, colour, comp, filt, interlace = ihdr
    if width == 0 or height == 0:
        raise _PNGError("PNG of zero size")
    if colour not in _PNG_DEPTHS or depth not in _PNG_DEPTHS[colour]:
        raise _PNGError(f"invalid PNG colour type {colour} with bit depth {depth}")
    if comp != 0 or filt != 0 or interlace not in (0, 1):
        raise _PNGError("unsupported PNG compression, filter or interlace method")
    if colour == 3 and plte is None:
        raise _PNGError("palette PNG without a PLTE chunk")
    try:
        raw = zlib.decompress(b"".join(idat))
    except zlib.error as e:
        raise _PNGError(f"corrupt PNG image data ({e})") from None
    channels = _PNG_CHANNELS[colour]
    bits = channels * depth
    bpp = max(1, bits // 8)
    samples = np.zeros((height, width, channels), dtype=np.uint16 if depth == 16 else np.uint8)
    passes = _ADAM7 if interlace else ((0, 0, 1, 1),)
    pos = 0
    for x0, y0, sx, sy in passes:
        pw = (width - x0 + sx - 1) // sx if width > x0 else 0
        ph = (height - y0 + sy - 1) // sy if height > y0 else 0
        if pw == 0 or ph == 0:
            continue
        stride = (pw * bits + 7) // 8
        need = ph * (stride + 1)
        if len(raw) < pos + need:
            raise _PNGError("truncated PNG image data")
        block = np.frombuffer(raw, dtype=np.uint8, count=need, offset=pos).reshape(ph, stride + 1)
        pos += need
        rows = _png_unfilter(block, bpp)
        samples[y0::sy, x0::sx] = _png_samples(rows, pw, channels, depth)

    if colour == 3:
        assert plte is not None
        idx = samples[..., 0]
        if int(idx.max()) >= len(plte):
            raise _PNGError("palette index beyond the PLTE chunk")
        out = plte[idx]
        if trns is not None:
            alpha_table = np.full(len(plte), 255, dtype=np.uint8)
            t = np.frombuffer(trns, dtype=np.uint8)[: len(plte)]
            alpha_table[: t.size] = t
            out = np.concatenate([out, alpha_table[idx][..., None]], axis=2)
        return np.ascontiguousarray(out)
    key_alpha = None
    if trns is not None and colour in (0, 2):
        key = np.frombuffer(trns, dtype=">u2")[:channels].astype(np.uint16)
        if key.size == channels:
            key_alpha = np.where(np.all(samples == key, axis=2), 0, 255).astype(np.uint8)
    if depth == 16:
        out8 = (samples >> 8).astype(np.uint8)
    elif depth < 8:
        out8 = (samples * (255 // ((1 << depth) - 1))).astype(np.uint8)
    else:
        out8 = samples.astype(np.uint8)
    if key_alpha is not None:
        out8 = np.concatenate([out8, key_alpha[..., None]], axis=2)
    return np.ascontiguousarray(out8)


def _png_unfilter(block: NDArray[np.uint8], bpp: int) -> NDArray[np.uint8]:
    """Undo the per-row filters (None, Sub, Up, Average, Paeth) of one (sub-)image."""
    ph, width1 = block.shape
    stride = width1 - 1
    out = np.empty((ph, stride), dtype=np.uint8)
    prev = np.zeros(stride, dtype=np.uint8)
    for r in range(ph):
        ftype = int(block[r, 0])
        line = block[r, 1:]
        if ftype == 0:
            cur = line.copy()
        elif ftype == 1:  # Sub: running sum per byte position within a pixel, mod 256
            cur = np.cumsum(line.reshape(-1, bpp), axis=0, dtype=np.uint8).reshape(-1)
        elif ftype == 2:  # Up
            cur = line + prev
        elif ftype in (3, 4):  # Average, Paeth: sequential along the row
            c = line.tolist()
            p = prev.tolist()
            for i in range(stride):
                a = c[i - bpp] if i >= bpp else 0
                b = p[i]
                if ftype == 3:
                    c[i] = (c[i] + ((a + b) >> 1)) & 0xFF
                else:
                    ul = p[i - bpp] if i >= bpp else 0
                    est = a + b - ul
                    pa, pb, pc = abs(est - a), abs(est - b), abs(est - ul)
                    pred = a if (pa <= pb and pa <= pc) else (b if pb <= pc else ul)
                    c[i] = (c[i] + pred) & 0xFF
            cur = np.asarray(c, dtype=np.uint8)
        else:
            raise _PNGError(f"corrupt PNG (filter type {ftype} in row {r})")
        out[r] = cur
        prev = cur
    return out


def _png_samples(rows: NDArray[np.uint8], pw: int, channels: int, depth: int) -> NDArray[Any]:
    """Unfiltered rows → (ph, pw, channels) samples (uint8, or uint16 for 16-bit)."""
    ph = rows.shape[0]
    if depth == 8:
        return rows[:, : pw * channels].reshape(ph, pw, channels)
    if depth == 16:
        pairs = rows[:, : pw * channels * 2].reshape(ph, pw, channels, 2).astype(np.uint16)
        return (pairs[..., 0] << 8) | pairs[..., 1]
    bitarr = np.unpackbits(rows, axis=1)  # most significant bit first, as PNG packs them
    groups = bitarr[:, : pw * depth].reshape(ph, pw, depth)
    weights = (1 << np.arange(depth - 1, -1, -1)).astype(np.uint8)
    out: NDArray[Any] = (groups * weights).sum(axis=2).astype(np.uint8)[..., None]
    return out
