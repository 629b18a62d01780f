"""Finding and splitting the data block of delimited text: decoding, the delimiter and the
decimal mark, where the rows of numbers begin, and the split of the whole block into columns
of fields at once."""

from __future__ import annotations

import functools
import re
from collections.abc import Iterator
from dataclasses import dataclass
from itertools import chain, repeat

import numpy as np
from numpy.typing import NDArray

from rubbertrac_rs import _tokens
from rubbertrac_rs.io._columns import COMMENT_PREFIXES, clean, is_comment, split
from rubbertrac_rs.io._scan import fail

_BINARY = "not a scan: a binary file (not .npy, .npz, .x3p or text)"
_BLANK = re.compile(r"\s")  # what str.strip() and str.split() take for blank (str.isspace)
_OTHER_BLANK = re.compile(r"[^\S \n]| {2}")  # blanks other than single spaces


def decode(path: str, data: bytes) -> str:
    head = data[:65536]
    if b"\x00" in head:
        raise fail(path, _BINARY)
    control = sum(1 for b in head if b < 32 and b not in (9, 10, 12, 13))
    if control > 0.01 * len(head):
        raise fail(path, _BINARY)
    return _tokens.decode(data)


def _data_row(fields: list[str], nan_set: frozenset[str], decimal_comma: bool) -> bool:
    """Numbers or dropout tokens only (a row of dropouts continues a data block)."""
    return all(_tokens.classify(f, nan_set, decimal_comma) is not None for f in fields)


def _numeric_row(fields: list[str], nan_set: frozenset[str], decimal_comma: bool) -> bool:
    """Numbers and dropout tokens, at least one number."""
    kinds = [_tokens.classify(f, nan_set, decimal_comma) for f in fields]
    return None not in kinds and any(kinds)


def _can_start(fields: list[str], nan_set: frozenset[str], decimal_comma: bool) -> bool:
    """A row that can open a data block: numbers and dropout tokens, not all fields empty."""
    return _data_row(fields, nan_set, decimal_comma) and any(fields)


def _detect_delimiter(lines: list[str], nan_set: frozenset[str]) -> str | None:
    """Tab, ``;`` or ``,`` (in that order) if it splits some sampled lines into two or more
    numbers and dropout tokens, and at least half as many as whitespace splitting finds rows
    of numbers (so that a date "2021,10,11" in the header of a one-column file does not
    decide); else None (whitespace)."""
    sample = [ln for ln in lines[-200:] if ln.strip() and not is_comment(ln.strip())]
    if len(sample) > 50:
        mid = len(sample) // 2
        sample = sample[mid - 25 : mid + 25]
    n_any = sum(_data_row(ln.split(), nan_set, False) for ln in sample)
    for d in ("\t", ";", ","):
        n_data = 0
        for ln in sample:
            f = split(clean(ln, d), d)
            if len(f) >= 2 and (
                _data_row(f, nan_set, False) or (d != "," and _data_row(f, nan_set, True))
            ):
                n_data += 1
        if n_data and n_data >= 0.5 * n_any:
            return d
    return None


def delimiter(body: list[str], given: str | None, nan_set: frozenset[str]) -> str | None:
    """The delimiter given, detected if None; None for whitespace."""
    if given is None:
        return _detect_delimiter(body, nan_set)
    if given.strip() == "" or given.lower() == "whitespace":
        return None
    return given


def decimal_comma(body: list[str], delim: str | None, nan_set: frozenset[str]) -> bool:
    """Only when ',' is not the delimiter and more of the last lines are rows of numbers
    with commas as decimal marks than with points."""
    if delim == ",":
        return False
    sample = [ln.strip() for ln in body[-100:] if ln.strip() and not is_comment(ln.strip())]
    with_point = sum(_numeric_row(split(ln, delim), nan_set, False) for ln in sample)
    with_comma = sum("," in ln and _numeric_row(split(ln, delim), nan_set, True) for ln in sample)
    return with_comma > with_point


def _entries(body: list[str], delim: str | None) -> Iterator[tuple[int, str]]:
    """(index, cleaned line) of the lines that are neither blank nor comments."""
    for i, ln in enumerate(body):
        s = ln.strip()
        if s and not is_comment(s):
            yield i, clean(ln, delim)


def data_start(
    path: str, body: list[str], delim: str | None, nan_set: frozenset[str], dc: bool, skip: int
) -> tuple[int, int]:
    """(first line of the data block, its number of fields). The block starts at the first
    row of numbers (dropout tokens allowed) followed by such a row of the same width, or at a
    lone last row; everything before it is header."""
    before: list[tuple[int, str]] = []
    entries = _entries(body, delim)
    cur = next(entries, None)
    while cur is not None:
        nxt = next(entries, None)
        f = split(cur[1], delim)
        if _can_start(f, nan_set, dc):
            if nxt is None:
                break
            f2 = split(nxt[1], delim)
            if len(f2) == len(f) and _data_row(f2, nan_set, dc):
                break
        before.append(cur)
        cur = nxt
    if cur is None:
        raise fail(path, "no rows of numbers found (not a scan)")
    n_fields = len(split(cur[1], delim))
    # a header line that is a full-width row of numbers means the rows of numbers were
    # broken by a bad line, not that the header ended: refuse rather than drop rows
    for k, (i, ln) in enumerate(before):
        f = split(ln, delim)
        if len(f) == n_fields and _numeric_row(f, nan_set, dc):
            bad_i, bad_line = (before + [cur])[k + 1]
            raise fail(
                path,
                f"line {bad_i + 1 + skip}: {bad_line[:80]!r} breaks the rows of "
                f"numbers that begin at line {i + 1 + skip} (if the "
                "lines before it are a header, pass skip_rows=)",
            )
    return cur[0], n_fields


@dataclass(frozen=True)
class Block:
    """The data rows as columns of fields (``columns[c][row]``, stripped) and the file's line
    number of each row."""

    columns: list[list[str]]
    linenos: NDArray[np.int64]


def _data_lines(
    body: list[str], first: int, delim: str | None
) -> tuple[list[str], NDArray[np.int64]]:
    """(cleaned lines, their index from ``first``) of the data block, without blank lines
    and comments."""
    tail = body[first:]
    if delim == "\t":  # as clean(): a tab delimiter is kept (a trailing empty field)
        cleaned = list(map(str.strip, tail, repeat(" \r\n\f\v")))
        stripped = list(map(str.strip, cleaned))
    else:
        cleaned = stripped = list(map(str.strip, tail))
    text = "\n".join(stripped)
    if all(stripped) and not (
        text.startswith(COMMENT_PREFIXES) or any("\n" + p in text for p in COMMENT_PREFIXES)
    ):
        return cleaned, np.arange(len(cleaned), dtype=np.int64)
    kept = [k for k, t in enumerate(stripped) if t and not is_comment(t)]
    return [cleaned[k] for k in kept], np.asarray(kept, dtype=np.int64)


@functools.cache
def _whitespace_rows(n_fields: int) -> re.Pattern[str]:
    """Lines of ``n_fields`` whitespace-separated fields, one after another."""
    row = rf"\S+(?:[^\S\n]+\S+){{{n_fields - 1}}}"
    return re.compile(rf"(?:{row}\n)*{row}")


def _split_block(lines: list[str], delim: str | None, n_fields: int) -> list[str] | None:
    """Every field, row after row, stripped, if every line has ``n_fields``; else None. The
    block is checked and split at once where one string operation can (a one-character
    delimiter, whitespace), with no Python code per line."""
    widths = {n_fields - 1}
    if delim is None:
        text = "\n".join(lines)
        if _OTHER_BLANK.search(text) is None:  # single spaces between the fields
            ok = set(map(str.count, lines, repeat(" "))) <= widths
        else:
            ok = _whitespace_rows(n_fields).fullmatch(text) is not None
        return text.split() if ok else None
    if len(delim) == 1:
        if not set(map(str.count, lines, repeat(delim))) <= widths:
            return None
        text = delim.join(lines)
        flat = text.split(delim)
        return list(map(str.strip, flat)) if _BLANK.search(text) else flat
    rows = [split(s, delim) for s in lines]
    if any(len(r) != n_fields for r in rows):
        return None
    return list(chain.from_iterable(rows))


def data_block(
    path: str, body: list[str], first: int, delim: str | None, n_fields: int, skip: int
) -> Block:
    """The rows of the data block as columns, every row ``n_fields`` wide."""
    lines, kept = _data_lines(body, first, delim)
    linenos = kept + (first + 1 + skip)
    flat = _split_block(lines, delim, n_fields)
    if flat is None:
        k, f = next((k, f) for k, s in enumerate(lines) if len(f := split(s, delim)) != n_fields)
        raise fail(
            path,
            f"line {linenos[k]}: {len(f)} field(s) where the data rows have {n_fields}: "
            f"{lines[k][:80]!r}",
        )
    return Block([flat[c::n_fields] for c in range(n_fields)], linenos)
