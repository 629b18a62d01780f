"""Readers of dynamic-mechanical (DMA) data: delimited text and EPLEXOR ``.xls`` exports.

Three layouts are read:

* **names row + units row** (the layout of the pyvisco examples and of many instrument
  exports): the first row names the columns (``f, E_stor, E_loss, T, Set``), the second
  gives their units (``Hz, MPa, MPa, C, -``);
* **plain delimited text** with the columns and units stated by the caller
  (``columns={"frequency": "freq", ...}, units={"frequency": "Hz", ...}``), with or without
  a header row;
* **NETZSCH/GABO EPLEXOR** ``.xls`` exports (sheet ``"Exported Data"``: names row, units
  row; sheet ``"Shiftlist"`` of a master curve: reference temperature, WLF constants and
  the shift factors), read with the ``xlrd`` package if it is installed
  (``pip install xlrd``; it is in the ``xls`` and ``test`` extras).

Everything is converted to SI on reading: frequencies to Hz, moduli to Pa, temperatures to
°C, strain amplitudes to fractions. Errors are :class:`DmaFormatError` (an
``InvalidDataError``) naming the file, the column and the problem.
"""

from __future__ import annotations

import csv
import io
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rubbertrac_rs._core import InvalidDataError, InvalidParameterError
from rubbertrac_rs._tokens import NAN_TOKENS, BadToken, classify, decode, to_floats
from rubbertrac_rs._validation import CORE_LIMITS
from rubbertrac_rs.material._master import MasterCurve
from rubbertrac_rs.material._shift import ShiftTable

__all__ = ["DmaData", "DmaFormatError", "load_dma", "load_shift_factors"]


class DmaFormatError(InvalidDataError):
    """A DMA file that cannot be read as asked: the message names the file, the column and
    the problem. A subclass of :class:`InvalidDataError` (hence of ``ValueError``)."""


#: Roles a column can play, and the header names (lower case, without spaces, primes as ')
#: recognised for each. The first letter of a modulus name (E or G) gives its kind.
_ROLE_NAMES: dict[str, tuple[str, ...]] = {
    "frequency": ("f", "freq", "frequency", "omega", "w", "ω", "angularfrequency"),
    "storage": (
        "e_stor",
        "estor",
        "e'",
        "e_storage",
        "storage",
        "g_stor",
        "gstor",
        "g'",
        "g_storage",
        "e1",
        "g1",
    ),
    "loss": ("e_loss", "eloss", "e''", 'e"', "loss", "g_loss", "gloss", "g''", 'g"', "e2", "g2"),
    "temperature": ("t", "temp", "temperature"),
    "isotherm": ("set", "isotherm", "segment"),
    "strain_amplitude": ("straindyn", "strain_dyn", "strainamplitude", "strain_amplitude"),
}
_REQUIRED = ("frequency", "storage", "loss")

#: Unit names (lower case, no spaces) → (quantity, factor to SI, offset), SI = factor·x + offset.
_UNITS: dict[str, tuple[str, float, float]] = {
    "hz": ("frequency", 1.0, 0.0),
    "1/s": ("frequency", 1.0, 0.0),
    "khz": ("frequency", 1e3, 0.0),
    "rad/s": ("angular", 1.0, 0.0),
    "pa": ("modulus", 1.0, 0.0),
    "kpa": ("modulus", 1e3, 0.0),
    "mpa": ("modulus", 1e6, 0.0),
    "gpa": ("modulus", 1e9, 0.0),
    "n/mm2": ("modulus", 1e6, 0.0),
    "n/mm^2": ("modulus", 1e6, 0.0),
    "c": ("temperature", 1.0, 0.0),
    "°c": ("temperature", 1.0, 0.0),
    "degc": ("temperature", 1.0, 0.0),
    "k": ("temperature", 1.0, -CORE_LIMITS["zero_celsius_kelvin"]),
    "%": ("fraction", 1e-2, 0.0),
    "-": ("dimensionless", 1.0, 0.0),
    "": ("dimensionless", 1.0, 0.0),
}
_ROLE_QUANTITY = {
    "frequency": ("frequency", "angular"),
    "storage": ("modulus",),
    "loss": ("modulus",),
    "temperature": ("temperature",),
    "isotherm": ("dimensionless",),
    "strain_amplitude": ("fraction", "dimensionless"),
}


def _norm(name: str) -> str:
    s = str(name).strip().lower().replace("′", "'").replace("″", "''").replace("’", "'")
    s = re.sub(r"\s+", "", s)
    return s.replace("stat.", "stat").replace("dyn.", "dyn")


@dataclass(frozen=True, eq=False)
class DmaData:
    """DMA measurements read by :func:`load_dma`, in SI units.

    Attributes
    ----------
    frequency : ndarray of float64
        Frequency f in Hz (ordinary, not angular; for a master curve, the reduced frequency
        at its reference temperature).
    storage, loss : ndarray of float64
        Storage and loss moduli in Pa, as in the file: tensile (E′, E″) or shear (G′, G″),
        see ``modulus``.
    temperature : ndarray of float64 or None
        Temperature of each point in °C (raw isotherms), if the file has the column.
    isotherm : ndarray of int64 or None
        Isotherm (segment) number of each point, if the file has such a column.
    strain_amplitude : ndarray of float64 or None
        Dynamic strain amplitude of each point as a fraction (0.01 = 1 %), if recorded.
    modulus : str
        ``"tensile"`` or ``"shear"``: from the column names (E…: tensile, G…: shear) or the
        ``modulus=`` argument of :func:`load_dma`.
    path : pathlib.Path or None
        The file read.
    t_ref : float or None
        Reference temperature in °C of a master curve in the file (an EPLEXOR
        ``Shiftlist``): the measured temperature of the isotherm whose shift is 0 (e.g.
        24.97 °C), so that its shift factors give a_T(T_ref) = 1 exactly; else None.
    t_ref_nominal : float or None
        The reference temperature as the file states it (e.g. "25.0 °C"), else None.
    shift_factors : ShiftTable or None
        The shift factors stated in the file (EPLEXOR ``Shiftlist``), else None.
    wlf_constants : (float, float) or None
        (C1, C2 in K) of the WLF law stated in the file, for information.
    columns : dict
        The file's column name used for each role.
    """

    frequency: NDArray[np.float64]
    storage: NDArray[np.float64]
    loss: NDArray[np.float64]
    temperature: NDArray[np.float64] | None
    isotherm: NDArray[np.int64] | None
    strain_amplitude: NDArray[np.float64] | None
    modulus: str
    path: Path | None
    t_ref: float | None = None
    t_ref_nominal: float | None = None
    shift_factors: ShiftTable | None = None
    wlf_constants: tuple[float, float] | None = None
    columns: dict[str, str] = field(default_factory=dict)

    def __len__(self) -> int:
        return int(self.frequency.size)

    def master_curve(
        self,
        *,
        t_ref: float | None = None,
        shift: Any = None,
        extrapolate: bool = False,
        duplicates: str = "merge",
    ) -> MasterCurve:
        """The data as a tabulated master curve (:meth:`MasterCurve.from_table`).

        For data that are already a master curve (frequencies reduced to ``t_ref``). Rows
        are sorted by frequency; frequencies equal to within a relative 1e-9 (two
        overlapping isotherm segments of an exported master curve, as in the pyvisco
        example) are merged into one point with the geometric means of their moduli
        (``duplicates="merge"``), or refused (``"error"``).

        Parameters
        ----------
        t_ref : float, optional
            Reference temperature in °C; default the file's (EPLEXOR ``Shiftlist``). Required
            when the file states none.
        shift : optional
            As in :meth:`MasterCurve.from_table`; default the file's shift factors, if any.
        extrapolate : bool
            As in :meth:`MasterCurve.from_table`.
        duplicates : {"merge", "error"}

        Raises
        ------
        InvalidParameterError
            No ``t_ref`` given or in the file; unknown ``duplicates``.
        InvalidDataError
            As :meth:`MasterCurve.from_table` (e.g. moduli ≤ 0).
        """
        if duplicates not in ("merge", "error"):
            raise InvalidParameterError(
                f'duplicates must be "merge" or "error", got {duplicates!r}'
            )
        tr = self.t_ref if t_ref is None else t_ref
        if tr is None:
            raise InvalidParameterError(
                f"t_ref: {self.path or 'the data'} states no reference temperature; pass t_ref="
            )
        order = np.argsort(self.frequency, kind="stable")
        f, sp, lo = self.frequency[order], self.storage[order], self.loss[order]
        if duplicates == "merge" and f.size > 1:
            f, sp, lo = merge_duplicate_frequencies(f, sp, lo)
        if shift is None:
            shift = self.shift_factors
        return MasterCurve.from_table(
            f,
            sp,
            lo,
            t_ref=tr,
            unit="Hz",
            modulus=self.modulus,
            shift=shift,
            extrapolate=extrapolate,
        )


#: Frequencies closer than this (relative) are one frequency (the core's duplicate test).
_DUPLICATE_RTOL = 1e-9


def merge_duplicate_frequencies(
    f: NDArray[np.float64], storage: NDArray[np.float64], loss: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Sorted (f, G′, G″) with runs of equal frequencies (relative 1e-9) merged: the run's
    first frequency and the geometric means of its moduli (the mean in log–log, where the
    master curve is interpolated). Non-positive moduli are left for the table to refuse."""
    new = np.empty(f.size, bool)
    new[0] = True
    new[1:] = np.abs(np.diff(f)) > _DUPLICATE_RTOL * np.abs(f[1:])
    if new.all():
        return f, storage, loss
    groups = np.cumsum(new) - 1
    counts = np.bincount(groups)

    def gmean(v: NDArray[np.float64]) -> NDArray[np.float64]:
        with np.errstate(invalid="ignore", divide="ignore"):
            out = np.exp(np.bincount(groups, np.log(v)) / counts)
        # keep a non-positive value visible to the table's check instead of a NaN
        bad = np.bincount(groups, (v <= 0).astype(float)) > 0
        return np.where(bad, -1.0, out)

    return f[new], gmean(storage), gmean(loss)


def _unit_of(path: Path | None, role: str, column: str, unit: str) -> tuple[str, float, float]:
    u = _norm(unit).strip("[]()")
    if u not in _UNITS:
        raise DmaFormatError(
            f"{path}: column {column!r} ({role}): unknown unit {unit!r}; known: "
            + ", ".join(sorted(k for k in _UNITS if k))
        )
    q = _UNITS[u]
    if q[0] not in _ROLE_QUANTITY[role]:
        raise DmaFormatError(
            f"{path}: column {column!r} ({role}): unit {unit!r} is a {q[0]} unit, not one of {role}"
        )
    return q


def _is_number(s: Any) -> bool:
    """A number (a comma read as a decimal mark), as a header row is told from a data row."""
    return isinstance(s, int | float) or classify(str(s).strip(), frozenset(), True) is True


def _to_float(path: Path | None, column: str, values: Sequence[Any], decimal_comma: bool) -> Any:
    """The cells of a column as float64: numbers as they are, text by the shared tokenizer
    (a dropout token of :data:`~rubbertrac_rs._tokens.NAN_TOKENS` is NaN, refused later by
    :func:`_check_column` with its row)."""
    tokens = [repr(float(v)) if isinstance(v, int | float) else str(v).strip() for v in values]
    try:
        return to_floats(tokens, NAN_TOKENS, decimal_comma)[0]
    except BadToken as e:
        raise DmaFormatError(
            f"{path}: column {column!r}, data row {e.index + 1}: {values[e.index]!r} is not a "
            "number"
        ) from None


def _check_column(path: Path, role: str, column: str, v: NDArray[np.float64]) -> None:
    """Refuses, naming the file, the column and the data row, a cell that is empty, not
    finite, or outside its role's domain (frequencies and moduli > 0, amplitudes >= 0)."""
    bad = ~np.isfinite(v)
    what = "empty or not finite"
    if not bad.any() and role in ("frequency", "storage", "loss"):
        bad, what = v <= 0, "not > 0"
    if not bad.any() and role == "strain_amplitude":
        bad, what = v < 0, "negative"
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise DmaFormatError(
            f"{path}: column {column!r} ({role}), data row {i + 1}: value {float(v[i])!r} is {what}"
        )


def _read_text(path: Path, delimiter: str | None) -> tuple[list[list[str]], bool]:
    text = decode(path.read_bytes())
    lines = [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        raise DmaFormatError(f"{path}: no data (empty file)")
    if delimiter is None:
        # ';' or tab on every line first (neither is a decimal separator), then ','.
        head = lines[:5]
        delimiter = next((d for d in (";", "\t", ",") if all(d in ln for ln in head)), None)
    if delimiter is None:
        rows = [ln.split() for ln in lines]
    else:
        rows = [list(r) for r in csv.reader(io.StringIO("\n".join(lines)), delimiter=delimiter)]
    decimal_comma = delimiter in (";", "\t") and any(
        re.fullmatch(r"\s*-?\d+,\d+([eE][-+]?\d+)?\s*", c) for r in rows[:50] for c in r
    )
    return [[c.strip() for c in r] for r in rows], decimal_comma


def _read_xls(path: Path, sheet: str | None) -> tuple[list[list[Any]], dict[str, Any]]:
    try:
        import xlrd
    except ImportError:
        raise DmaFormatError(
            f"{path}: reading .xls needs the xlrd package (pip install xlrd, or the "
            "rubbertrac_rs[xls] extra)"
        ) from None
    try:
        book = xlrd.open_workbook(str(path))
    except Exception as e:  # xlrd raises its own XLRDError and others on corrupt files
        raise DmaFormatError(f"{path}: not a readable .xls workbook ({e})") from None
    names = book.sheet_names()
    want = sheet or ("Exported Data" if "Exported Data" in names else names[0])
    if want not in names:
        raise DmaFormatError(f"{path}: no sheet {want!r}; the workbook has {names}")
    sh = book.sheet_by_name(want)
    rows = [[sh.cell_value(r, c) for c in range(sh.ncols)] for r in range(sh.nrows)]
    meta: dict[str, Any] = {}
    if "Shiftlist" in names:
        meta.update(_shiftlist(path, book.sheet_by_name("Shiftlist")))
    return rows, meta


def _shiftlist(path: Path, sh: Any) -> dict[str, Any]:
    """Reference temperature, WLF constants and (T, log10 a_T) of an EPLEXOR Shiftlist."""
    meta: dict[str, Any] = {}
    temps, shifts = [], []
    for r in range(sh.nrows):
        row = [sh.cell_value(r, c) for c in range(sh.ncols)]
        head = str(row[0]).strip().lower()
        if head.startswith("ref"):
            m = re.search(r"(-?\d+(?:\.\d+)?)\s*°?\s*([CK])?", str(row[1]))
            if m:
                t = float(m.group(1)) - (
                    CORE_LIMITS["zero_celsius_kelvin"] if m.group(2) == "K" else 0.0
                )
                meta["t_ref_nominal"] = t
        elif head == "wlf":
            c = [re.search(r":\s*(-?\d+(?:\.\d+)?)", str(v)) for v in row[1:3]]
            if all(c):
                meta["wlf_constants"] = (float(c[0].group(1)), float(c[1].group(1)))  # type: ignore[union-attr]
        elif _is_number(row[0]) and len(row) > 1 and _is_number(row[1]) and row[1] != "":
            temps.append(float(row[0]))
            shifts.append(float(row[1]))
    if temps:
        ta, sa = np.array(temps), np.array(shifts)
        o = np.argsort(ta)
        meta["shift_table"] = (ta[o], sa[o])
        # The reference is the isotherm whose shift is 0: its measured temperature (24.97 °C
        # for a nominal 25.0 °C), so that a_T(T_ref) = 1 holds exactly for the table.
        zero = np.flatnonzero(sa == 0.0)
        if zero.size == 1:
            meta["t_ref"] = float(ta[zero[0]])
    if "t_ref" not in meta and "t_ref_nominal" in meta:
        meta["t_ref"] = meta["t_ref_nominal"]
    return meta


def load_dma(
    path: str | Path,
    *,
    columns: Mapping[str, str | int] | None = None,
    units: Mapping[str, str] | None = None,
    modulus: str | None = None,
    delimiter: str | None = None,
    sheet: str | None = None,
) -> DmaData:
    """Reads DMA measurements (raw isotherms or a master curve) from a text or ``.xls`` file.

    Parameters
    ----------
    path : str or Path
        A delimited text file (``.csv``, ``.txt``, ``.dat``; comma, semicolon, tab or
        whitespace, a decimal comma with ``;``/tab), or an EPLEXOR ``.xls`` export.
    columns : mapping, optional
        The column for each role, by header name or 0-based index: ``"frequency"``,
        ``"storage"``, ``"loss"`` (required), ``"temperature"``, ``"isotherm"``,
        ``"strain_amplitude"`` (optional). Default: recognised from the header
        (``f``/``freq``/``omega``, ``E_stor``/``E'``/``G'``..., ``E_loss``/``E''``/``G''``...,
        ``T``/``Temp``, ``Set``, ``Strain dyn``). With integer columns and no header row,
        every row is data.
    units : mapping, optional
        The unit of each role (``"Hz"``, ``"rad/s"``; ``"Pa"``, ``"kPa"``, ``"MPa"``,
        ``"GPa"``; ``"C"``, ``"K"``; ``"%"``, ``"-"``), overriding the file's units row;
        required for a role whose column has no unit in the file.
    modulus : {"tensile", "shear"}, optional
        The kind of the moduli; default from the column names (E…: tensile, G…: shear).
    delimiter : str, optional
        Field delimiter of a text file; default detected.
    sheet : str, optional
        Sheet of an ``.xls`` workbook; default ``"Exported Data"`` (else the first).

    Returns
    -------
    DmaData
        Frequencies in Hz, moduli in Pa, temperatures in °C; ``.master_curve()`` makes a
        tabulated :class:`MasterCurve`.

    Raises
    ------
    DmaFormatError
        The file is missing or unreadable; a required column is absent or ambiguous; a unit
        is unknown, of the wrong kind or missing; a cell is not a number; the modulus kind
        cannot be told. The message names the file and the column.
    InvalidParameterError
        Unknown role in ``columns``/``units``; ``modulus`` not "tensile" or "shear".

    Examples
    --------
    >>> import rubbertrac_rs as rt
    >>> d = rt.load_dma(rt.example_path("pyvisco-master"))
    >>> d.modulus, len(d) > 100
    ('tensile', True)
    >>> curve = d.master_curve(t_ref=-5.0)
    """
    p = Path(path)
    if modulus is not None and modulus not in ("tensile", "shear"):
        raise InvalidParameterError(f'modulus must be "tensile" or "shear", got {modulus!r}')
    for arg, mapping in (("columns", columns), ("units", units)):
        for role in mapping or {}:
            if role not in _ROLE_NAMES:
                raise InvalidParameterError(
                    f"{arg}: unknown role {role!r}; expected some of {', '.join(_ROLE_NAMES)}"
                )
    if not p.is_file():
        raise DmaFormatError(f"{p}: no such file")
    meta: dict[str, Any] = {}
    if p.suffix.lower() in (".xls", ".xlsx"):
        if p.suffix.lower() == ".xlsx":
            raise DmaFormatError(f"{p}: .xlsx is not read; export as .csv or .xls")
        rows, meta = _read_xls(p, sheet)
        decimal_comma = False
    else:
        rows, decimal_comma = _read_text(p, delimiter)
    rows = [r for r in rows if any(str(c).strip() != "" for c in r)]
    if not rows:
        raise DmaFormatError(f"{p}: no data")

    cols = dict(columns or {})
    headerless = (
        bool(cols)
        and all(isinstance(v, int) for v in cols.values())
        and all(_is_number(c) for c in rows[0] if str(c).strip() != "")
    )
    if headerless:
        header: list[str] = [f"column {i}" for i in range(len(rows[0]))]
        unit_row: list[str] | None = None
        data = rows
    else:
        header = [str(c).strip() for c in rows[0]]
        second = rows[1] if len(rows) > 1 else []
        unit_row = (
            [str(c).strip() for c in second]
            if second and not all(_is_number(c) for c in second if str(c).strip() != "")
            else None
        )
        data = rows[2:] if unit_row is not None else rows[1:]
    if not data:
        raise DmaFormatError(f"{p}: a header but no data rows")

    normed = [_norm(h) for h in header]
    index: dict[str, int] = {}
    for role, names in _ROLE_NAMES.items():
        if role in cols:
            c = cols[role]
            if isinstance(c, int):
                if not 0 <= c < len(header):
                    raise DmaFormatError(
                        f"{p}: columns[{role!r}] = {c} is outside the {len(header)} columns"
                    )
                index[role] = c
            else:
                hits = [i for i, h in enumerate(header) if h == c or _norm(h) == _norm(c)]
                if not hits:
                    raise DmaFormatError(f"{p}: no column {c!r} ({role}); the columns are {header}")
                index[role] = hits[0]
            continue
        hits = [i for i, h in enumerate(normed) if h in names]
        if len(hits) > 1:
            raise DmaFormatError(
                f"{p}: columns {[header[i] for i in hits]} could each be the {role}; pass "
                f"columns={{{role!r}: ...}}"
            )
        if hits:
            index[role] = hits[0]
    for role in _REQUIRED:
        if role not in index:
            raise DmaFormatError(
                f"{p}: no {role} column among {header}; pass columns={{{role!r}: ...}}"
            )

    width = max(index.values()) + 1
    short = [i for i, r in enumerate(data) if len(r) < width]
    if short:
        raise DmaFormatError(
            f"{p}: data row {short[0] + 1} has {len(data[short[0]])} fields, fewer than the "
            f"{width} the columns need"
        )
    values: dict[str, NDArray[np.float64]] = {}
    for role, i in index.items():
        name = header[i]
        unit = (units or {}).get(role)
        if unit is None and unit_row is not None and i < len(unit_row):
            unit = unit_row[i]
        if unit is None or (unit == "" and role in ("frequency", "storage", "loss", "temperature")):
            raise DmaFormatError(
                f"{p}: column {name!r} ({role}) has no unit; pass units={{{role!r}: ...}}"
            )
        kind, factor, offset = _unit_of(p, role, name, unit)
        raw = _to_float(p, name, [r[i] for r in data], decimal_comma)
        _check_column(p, role, name, raw)
        v = raw * factor + offset
        if kind == "angular":
            v = v / (2.0 * np.pi)
        values[role] = v

    kind_of = modulus
    if kind_of is None:
        first = {_norm(header[index[r]])[:1] for r in ("storage", "loss")}
        if first == {"e"}:
            kind_of = "tensile"
        elif first == {"g"}:
            kind_of = "shear"
        else:
            raise DmaFormatError(
                f"{p}: columns {header[index['storage']]!r}, {header[index['loss']]!r} do not "
                'tell tensile (E) from shear (G); pass modulus="tensile" or "shear"'
            )
    iso = values.get("isotherm")
    if iso is not None:
        if not np.all(np.isfinite(iso)) or np.any(iso != np.round(iso)):
            raise DmaFormatError(
                f"{p}: column {header[index['isotherm']]!r} (isotherm) must hold whole numbers"
            )
    shift_table = None
    if "shift_table" in meta:
        t, s = meta["shift_table"]
        shift_table = ShiftTable(t, s)
    return DmaData(
        frequency=values["frequency"],
        storage=values["storage"],
        loss=values["loss"],
        temperature=values.get("temperature"),
        isotherm=None if iso is None else iso.astype(np.int64),
        strain_amplitude=values.get("strain_amplitude"),
        modulus=kind_of,
        path=p,
        t_ref=meta.get("t_ref"),
        t_ref_nominal=meta.get("t_ref_nominal"),
        shift_factors=shift_table,
        wlf_constants=meta.get("wlf_constants"),
        columns={role: header[i] for role, i in index.items()},
    )


def load_shift_factors(path: str | Path, *, delimiter: str | None = None) -> ShiftTable:
    """Reads a table of shift factors (columns ``T`` and ``log_aT``, a units row ``C, -``
    optional; K is converted to °C) as a :class:`ShiftTable`, sorted by temperature.

    Raises
    ------
    DmaFormatError
        Missing file or columns, non-numeric, empty (a dropout token) or non-finite cells, an
        unknown temperature unit; the message names the file, the column and the data row.
    InvalidDataError
        Repeated temperatures, temperatures below absolute zero (as :class:`ShiftTable`).
    """
    p = Path(path)
    if not p.is_file():
        raise DmaFormatError(f"{p}: no such file")
    rows, decimal_comma = _read_text(p, delimiter)
    header = [_norm(c) for c in rows[0]]
    try:
        it = next(i for i, h in enumerate(header) if h in ("t", "temp", "temperature"))
        il = next(i for i, h in enumerate(header) if h in ("log_at", "logat", "log10at", "shift"))
    except StopIteration:
        raise DmaFormatError(f"{p}: expected columns T and log_aT, found {rows[0]}") from None
    unit_row = rows[1] if len(rows) > 1 and not _is_number(rows[1][it]) else None
    data = rows[2:] if unit_row is not None else rows[1:]
    offset = 0.0
    if unit_row is not None:
        offset = _unit_of(p, "temperature", rows[0][it], unit_row[it])[2]
    t = _to_float(p, rows[0][it], [r[it] for r in data], decimal_comma)
    la = _to_float(p, rows[0][il], [r[il] for r in data], decimal_comma)
    _check_column(p, "temperature", rows[0][it], t)
    _check_column(p, "shift factor", rows[0][il], la)
    t = t + offset
    o = np.argsort(t)
    return ShiftTable(t[o], la[o])
