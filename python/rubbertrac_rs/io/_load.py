"""The two public functions of :mod:`rubbertrac_rs.io`: :func:`load_scan` (checks its
arguments, reads the file, gunzips it, and hands it to the reader of its format, see
:mod:`._registry`) and :func:`save_scan`."""

from __future__ import annotations

import gzip
import json
import math
import numbers
import os
import zlib
from collections.abc import Collection, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from rubbertrac_rs._core import InvalidParameterError
from rubbertrac_rs._validation import positive
from rubbertrac_rs.io._registry import FORMATS, READERS, detect_format
from rubbertrac_rs.io._scan import Options, Scan, fail
from rubbertrac_rs.io._units import unit_factor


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
        if key not in FORMATS:
            raise InvalidParameterError(
                f"format must be one of {sorted(set(FORMATS.values()))} (or None to detect), "
                f"got {format!r}"
            )
        fmt = FORMATS[key]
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
    factor = None if length_unit is None else unit_factor(length_unit, path_str)
    opts = Options(
        dx=dx,
        dy=dy,
        length_unit=None if length_unit is None else length_unit.strip(),
        unit_factor=factor,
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
        raise fail(path_str, "empty file")
    if data[:2] == b"\x1f\x8b":
        try:
            data = gzip.decompress(data)
        except (OSError, EOFError, zlib.error) as e:
            raise fail(path_str, f"gzip data could not be decompressed ({e})") from None
        if not data:
            raise fail(path_str, "empty file (after gzip decompression)")
        name = p.name[:-3] if p.name.lower().endswith(".gz") else p.name
    else:
        name = p.name
    if fmt is None:
        fmt = detect_format(data, name, path_str)
    return READERS[fmt](path_str, data, opts)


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
