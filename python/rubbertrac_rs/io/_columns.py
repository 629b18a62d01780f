"""Fields, column names and the header of delimited text: splitting a line, telling which
column holds x and which z, and the key/value lines above the data (a spacing among them)."""

from __future__ import annotations

import math
import re
from typing import Any

from rubbertrac_rs._core import InvalidParameterError
from rubbertrac_rs.io._scan import Options, fail
from rubbertrac_rs.io._units import lookup_unit, name_unit, scaled

COMMENT_PREFIXES = ("#", "%", "//")
DATA_MARKER = re.compile(r"^[\W_]*(begin\s+|start\s+)?data[\W_]*$", re.IGNORECASE)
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
_HAS_LETTER = re.compile(r"[^\W\d_]")
_WIDE_GAP = re.compile(r"\t|\s{2,}")


def split(line: str, delimiter: str | None) -> list[str]:
    """The fields of a line, stripped; ``None`` splits at runs of whitespace."""
    if delimiter is None:
        return line.split()
    return [f.strip() for f in line.split(delimiter)]


def is_comment(line: str) -> bool:
    return line.startswith(COMMENT_PREFIXES)


def clean(line: str, delimiter: str | None) -> str:
    """Strip blanks around a line, but not a tab delimiter (a trailing empty field)."""
    return line.strip(" \r\n\f\v") if delimiter == "\t" else line.strip()


def column_names(
    header: list[str], delimiter: str | None, n_fields: int, keep: list[int]
) -> tuple[list[str] | None, list[str]]:
    """(names of the kept columns or None, the header lines above the names): the names are
    the header line just before the data, if it splits into as many fields and has letters."""
    nonblank = [ln for ln in header if ln.strip()]
    if not nonblank:
        return None, header
    cand = nonblank[-1].strip()
    if is_comment(cand):
        cand = cand.lstrip("#%/").strip()
    nf = split(cand, delimiter)
    if delimiter is None and len(nf) != n_fields:
        # whitespace-delimited names may hold spaces: "Depth (mm)", or "x (mm)  z (mm)"
        if n_fields == 1 and not re.search(r"[:=]", cand):
            nf = [cand]
        elif n_fields > 1 and len(_WIDE_GAP.split(cand)) == n_fields:
            nf = _WIDE_GAP.split(cand)
    while len(nf) > len(keep) and nf and nf[-1] == "":
        nf.pop()
    if len(nf) == n_fields:
        nf = [nf[c] for c in keep]
    has_letters = any(_HAS_LETTER.search(f) for f in nf)
    if len(nf) == len(keep) and has_letters and not DATA_MARKER.match(cand):
        idx = len(header) - 1 - header[::-1].index(nonblank[-1])
        return nf, header[:idx]
    return None, header


def _role(name: str) -> str | None:
    _, bare = name_unit(name)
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
            raise fail(path, f"columns: index {sel} out of range for {n} column(s)")
        return sel % n
    if isinstance(sel, str):
        if names is None:
            raise fail(path, f"columns: no column names in the file to match {sel!r}")
        want = sel.strip().lower()
        for i, nm in enumerate(names):
            if nm.strip().lower() == want or name_unit(nm)[1].lower() == want:
                return i
        raise fail(path, f"columns: no column named {sel!r} (columns: {names})")
    raise InvalidParameterError(f"columns: expected an index or a name, got {sel!r}")


def _given_columns(
    columns: Any, names: list[str] | None, n: int, path: str
) -> tuple[int | None, int]:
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


def pick_columns(
    columns: Any, names: list[str] | None, n: int, path: str
) -> tuple[int | None, int]:
    """(x column or None, z column) among ``n``: as given by ``columns=``, else by the
    number of columns and their names (see :func:`load_scan`)."""
    if columns is not None:
        return _given_columns(columns, names, n, path)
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
    raise fail(
        path,
        f"{n} columns{shown} and no way to tell which holds z (and x); pass columns=(x, z)",
    )


def header_pairs(header: list[str], delimiter: str | None) -> tuple[dict[str, str], list[str]]:
    """(key → value of the ``key: value`` or ``key<delimiter>value`` lines, the other lines)."""
    pairs: dict[str, str] = {}
    other: list[str] = []
    for line in header:
        s = line.strip()
        if is_comment(s):
            s = s.lstrip("#%/").strip()
        if not s or DATA_MARKER.match(s):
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


def spacing_from_header(
    pairs: dict[str, str], opts: Options, path: str
) -> tuple[float, str, str] | None:
    """(dx in metres, key, unit) from a header line such as ``sample_spacing_mm: 0.5``."""
    for key, value in pairs.items():
        if not _SPACING_KEY.match(key.strip()):
            continue
        m = _NUMBER_WITH_UNIT.match(value)
        if not m:
            continue
        unit = m.group(2) or name_unit(key)[0]
        if unit:
            f = lookup_unit(unit)
            if f is None:
                raise fail(path, f"unknown length unit {unit!r} in header line {key!r}")
        else:
            f = opts.unit_factor if opts.unit_factor is not None else 1.0
            unit = opts.length_unit or "m (assumed)"
        v = float(scaled(float(m.group(1)), f))
        if v > 0 and math.isfinite(v):
            return v, key, unit
    return None
