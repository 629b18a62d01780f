"""Delimited text: one column of heights, or an x and a z column, with whatever header the
instrument wrote (the CAPTIF stationary-laser-profilometer files are one case).

Reading goes in steps: decode the bytes, choose the delimiter and the decimal mark, find
where the rows of numbers begin and split the data block into columns of fields at once
(:mod:`._text_block`), name the columns and pick x and z (:mod:`._columns`), convert them
in bulk (:meth:`_Table.convert`), and derive the spacing, from a uniform x column
(:func:`_x_spacing`, :func:`_uniform_x`) or from the header (:func:`_header_spacing`).
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import repeat
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rubbertrac_rs import _tokens
from rubbertrac_rs._tokens import NAN_TOKENS, BadToken
from rubbertrac_rs.io._columns import (
    DATA_MARKER,
    column_names,
    header_pairs,
    pick_columns,
    spacing_from_header,
)
from rubbertrac_rs.io._scan import Options, Scan, agree, apply_dropout_values, fail, finish_z
from rubbertrac_rs.io._text_block import data_block, data_start, decimal_comma, decode, delimiter
from rubbertrac_rs.io._units import lookup_unit, name_unit, scaled, warn_if_not_metres

#: Allowed deviation of an x column from a uniform grid, as a fraction of the step, on top of
#: half the print resolution of each printed value. Half the last printed digit is the largest
#: rounding error of a correctly printed uniform grid (CAPTIF: 3 decimals in mm at 0.0375 mm
#: steps, so deviations up to 0.0005 mm = 1.3 % of a step are rounding alone); 1 % of a step is
#: sampling jitter that shifts a lag k·dx by less than 1 %/k, below anything C_z or a PSD can
#: resolve. The least-squares fit adds about resolution/√N, far below both.
X_UNIFORM_RTOL = 0.01


def _resolutions(tokens: list[str]) -> NDArray[np.float64]:
    """One unit of the last printed digit of each number token (``"0.037"`` → 0.001)."""
    joined = "".join(tokens)
    toks = [t.replace(",", ".") for t in tokens] if "," in joined else tokens
    n = len(toks)
    point = np.fromiter(map(str.find, toks, repeat(".")), np.int64, n)
    length = np.fromiter(map(len, toks), np.int64, n)
    power = np.where(point >= 0, point + 1 - length, 0)  # −(digits after the point)
    if "e" in joined or "E" in joined:
        for k in [k for k, t in enumerate(toks) if "e" in t or "E" in t]:
            power[k] = _resolution_power(toks[k])
    lo, hi = int(power.min()), int(power.max())
    if hi - lo > 4096:  # far-apart exponents: look up only those that occur
        exps, index = np.unique(power, return_inverse=True)
    else:
        exps, index = np.arange(lo, hi + 1), power - lo
    table = np.array([10.0 ** int(p) for p in exps])  # Python's power, as printed values were
    out: NDArray[np.float64] = table[index.reshape(-1)]
    return out


def _resolution_power(tok: str) -> int:
    t = tok.strip().lower().replace(",", ".")
    exp = 0
    if "e" in t:
        t, e = t.split("e", 1)
        exp = int(e)
    decimals = len(t) - t.index(".") - 1 if "." in t else 0
    return exp - decimals


@dataclass(frozen=True)
class _Table:
    """The kept columns of the data block, their names, and what the conversion needs."""

    path: str
    columns: list[list[str]]
    linenos: NDArray[np.int64]
    names: list[str] | None
    nan_set: frozenset[str]
    decimal_comma: bool

    def convert(self, c: int) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
        """(values, is a dropout token) of column ``c``; ScanFormatError naming the line and
        the column for a field that is neither a number nor a dropout token."""
        try:
            return _tokens.to_floats(self.columns[c], self.nan_set, self.decimal_comma)
        except BadToken as e:
            label = self.names[c] if self.names else f"{c}"
            raise fail(
                self.path,
                f"line {self.linenos[e.index]}: {e.token!r} in column {label!r} is neither a "
                "number nor a dropout token",
            ) from None

    def unit(self, c: int, opts: Options) -> tuple[float, str]:
        """(metres per unit, unit name) of column ``c``: stated in its name, else
        ``length_unit``, else metres (assumed)."""
        name = self.names[c] if self.names is not None else None
        stated = name_unit(name)[0] if name is not None else None
        if stated is not None:
            f = lookup_unit(stated)
            if f is None:
                raise fail(self.path, f"unknown length unit {stated!r} in column {name!r}")
            if opts.unit_factor is not None and opts.unit_factor != f:
                raise fail(
                    self.path,
                    f"length_unit={opts.length_unit!r} but column {name!r} states {stated!r}",
                )
            return f, stated
        if opts.unit_factor is not None:
            return opts.unit_factor, str(opts.length_unit)
        return 1.0, "m (assumed)"


def _tokens_found(col: list[str], isnan: NDArray[np.bool_]) -> dict[str, int]:
    """Dropout token → count, in the order of first appearance."""
    found: dict[str, int] = {}
    for k in np.flatnonzero(isnan).tolist():
        found[col[k]] = found.get(col[k], 0) + 1
    return found


def _text_metadata(
    header: list[str],
    pairs: dict[str, str],
    other: list[str],
    names: list[str] | None,
    delim: str | None,
    decimal_comma: bool,
    n_rows: int,
) -> dict[str, Any]:
    meta: dict[str, Any] = {"format": "text", "header": pairs}
    if other:
        meta["header_lines"] = other
    if any(DATA_MARKER.match(ln.strip()) and "*" in ln for ln in header):
        if names is not None and any("depth" in nm.lower() for nm in names):
            meta["dialect"] = "captif"
    meta["delimiter"] = "whitespace" if delim is None else delim
    if decimal_comma:
        meta["decimal"] = ","
    meta["columns"] = names
    meta["n_rows"] = n_rows
    return meta


def _z_sign(meta: dict[str, Any], z_name: str) -> None:
    meta["z_column"] = z_name
    if "depth" in z_name.lower():
        meta["z_sign"] = (
            "kept as in the file: the 'Depth' column is a height, positive up (CAPTIF's "
            "own reader, captif-slp, reads it as relative_height_mm; its reference plates "
            "read > 30 mm)"
            if meta.get("dialect") == "captif"
            else "kept as in the file ('depth' column); pass flip_z=True if it grows downward"
        )


def _x_spacing(
    table: _Table, xi: int, opts: Options, meta: dict[str, Any], units: dict[str, str]
) -> tuple[float, bool]:
    """(dx in metres, reversed?) from the x column, checked for uniformity."""
    path, linenos = table.path, table.linenos
    xraw, xnan = table.convert(xi)
    if xnan.any():
        k = int(np.argmax(xnan))
        raise fail(
            path,
            f"x column has {int(xnan.sum())} missing value(s), the first at line "
            f"{linenos[k]}: every row needs its x",
        )
    if not np.isfinite(xraw).all():
        k = int(np.argmax(~np.isfinite(xraw)))
        raise fail(path, f"line {linenos[k]}: x is {table.columns[xi][k]!r}, not a finite number")
    xf, xunit = table.unit(xi, opts)
    units["x"] = xunit
    if table.names is not None:
        meta["x_column"] = table.names[xi]
    q = scaled(_resolutions(table.columns[xi]), xf)
    dx_fit, x0, dev, reversed_ = _uniform_x(path, scaled(xraw, xf), q, linenos, xunit, xf)
    if reversed_:
        meta["x_reversed"] = True
    meta["x0"] = x0
    meta["x_max_deviation"] = dev
    return agree("dx", opts.dx, dx_fit, path, X_UNIFORM_RTOL), reversed_


def _header_spacing(
    table: _Table, zi: int, pairs: dict[str, str], opts: Options, meta: dict[str, Any]
) -> tuple[float, str | None]:
    """(dx in metres, its unit if from the header) of a file without an x column."""
    if opts.dx is not None:
        return opts.dx, None
    hdr = spacing_from_header(pairs, opts, table.path)
    if hdr is None:
        what = f"column {table.names[zi]!r}" if table.names else "one column"
        raise fail(
            table.path, f"heights only ({what}) and no spacing in the file: pass dx= (metres)"
        )
    dx, key, hunit = hdr
    meta["dx_from_header"] = key
    return dx, hunit


def read_text(path: str, data: bytes, opts: Options) -> Scan:
    """A profile from delimited text (see :func:`load_scan` for the rules)."""
    lines = decode(path, data).splitlines()
    body, skipped = lines[opts.skip_rows :], lines[: opts.skip_rows]
    if not any(ln.strip() for ln in body):
        raise fail(path, "no rows of numbers found (the file is blank)")
    nan_set = NAN_TOKENS | opts.nan_tokens
    delim = delimiter(body, opts.delimiter, nan_set)
    dc = decimal_comma(body, delim, nan_set)
    first, n_fields = data_start(path, body, delim, nan_set, dc, opts.skip_rows)
    header = skipped + body[:first]
    block = data_block(path, body, first, delim, n_fields, opts.skip_rows)
    # drop columns that are empty on every row (a trailing delimiter)
    keep = [c for c in range(n_fields) if any(block.columns[c])]
    if not keep:
        raise fail(path, "no rows of numbers found (every field is empty)")
    names, header_for_pairs = column_names(header, delim, n_fields, keep)
    columns = [block.columns[c] for c in keep]
    table = _Table(path, columns, block.linenos, names, nan_set, dc)
    pairs, other = header_pairs(header_for_pairs, delim)
    xi, zi = pick_columns(opts.columns, names, len(keep), path)
    meta = _text_metadata(header, pairs, other, names, delim, dc, len(block.linenos))

    for c in range(len(keep)):
        if c not in (xi, zi):
            table.convert(c)  # every row must be a row of numbers
    zraw, znan = table.convert(zi)
    meta["nan_tokens_found"] = _tokens_found(columns[zi], znan)
    zf, zunit = table.unit(zi, opts)
    units: dict[str, str] = {"z": zunit}
    z = scaled(zraw, zf)
    apply_dropout_values(z, zraw, opts)
    if names is not None:
        _z_sign(meta, names[zi])
    if zunit.endswith("(assumed)"):
        warn_if_not_metres(path, z, "heights")

    if xi is not None:
        dx, reversed_ = _x_spacing(table, xi, opts, meta, units)
        if reversed_:
            z = z[::-1].copy()
    else:
        dx, hunit = _header_spacing(table, zi, pairs, opts, meta)
        if hunit is not None:
            units["dx"] = hunit
    meta["units"] = units
    meta["z_points"] = int(z.size)
    z = finish_z(path, z, opts, meta)
    if z.size < 2:
        raise fail(path, "a single row of numbers; a profile needs at least 2 points")
    if opts.dy is not None:
        raise fail(path, "dy= given, but a text file holds one profile")
    return Scan(z, dx, None, meta, Path(path))


def _uniform_x(
    path: str,
    x: NDArray[np.float64],
    q: NDArray[np.float64],
    linenos: NDArray[np.int64],
    unit: str,
    factor: float,
) -> tuple[float, float, float, bool]:
    """Least-squares step and origin of an x column, checked for uniformity.

    Returns (dx > 0, x0, largest deviation, reversed?) in metres."""
    n = x.size
    if n < 2:
        raise fail(path, "a single row of numbers; a profile needs at least 2 points")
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
        raise fail(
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
