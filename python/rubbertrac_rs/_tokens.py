"""The tokenizer shared by the readers of delimited text (road scans and DMA data).

One home for what both readers decide about a field: how a file's bytes become text (UTF-8,
with or without a byte-order mark, else Latin-1 as old Windows instruments write µ), which
tokens mean "no value" (:data:`NAN_TOKENS`), what is a number (Python's :func:`float`, with a
decimal comma where the reader found one), and the conversion of a whole column of tokens to
float64 at once, going through it token by token only to name the first bad one.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

__all__ = ["NAN_TOKENS", "BadToken", "classify", "decode", "to_floats"]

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

# The spellings of NaN that float() reads: every other token of NAN_TOKENS is not a number.
_NAN_SPELLINGS = frozenset({"nan", "+nan", "-nan"})


class BadToken(ValueError):
    """A token that is neither a number nor a dropout token, at ``index`` of its column."""

    def __init__(self, index: int, token: str) -> None:
        self.index = index
        self.token = token
        super().__init__(f"token {index}: {token!r}")


def decode(data: bytes) -> str:
    """The text of a file: UTF-8 (a byte-order mark dropped), else Latin-1."""
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        return data.decode("latin-1")  # µ as 0xB5 in old Windows files


def classify(tok: str, nan_set: frozenset[str], decimal_comma: bool) -> bool | None:
    """True for a number, False for a dropout token, None for anything else."""
    if tok.lower() in nan_set:
        return False
    return _parses(tok.replace(",", ".") if decimal_comma else tok) or None


def _parses(tok: str) -> bool:
    try:
        float(tok)
    except ValueError:
        return False
    return True


def _only_nan_parses(nan_set: frozenset[str], decimal_comma: bool) -> bool:
    """True when the only tokens of ``nan_set`` that float() reads are spellings of NaN, so
    that a column float() reads whole holds no other dropout token."""
    return _NAN_SPELLINGS <= nan_set and all(
        t in _NAN_SPELLINGS or not (_parses(t) or (decimal_comma and _parses(t.replace(",", "."))))
        for t in nan_set
    )


def to_floats(
    tokens: Sequence[str], nan_set: frozenset[str], decimal_comma: bool
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """(values, is a dropout token) of a column of tokens; a dropout token is NaN.

    Tokens are stripped fields. A token is a dropout when ``token.lower()`` is in
    ``nan_set``; else it is converted by :func:`float`, after ``,`` → ``.`` with
    ``decimal_comma``. Raises :class:`BadToken` for the first token that is neither. The
    column is converted at once (``map(float, ...)`` into NumPy, no Python code per token);
    only a column with dropout tokens other than NaN is looked through token by token, and
    only one with a bad token parsed one by one, to name it.
    """
    toks = list(tokens)
    n = len(toks)
    work = toks
    if decimal_comma and n:
        work = "\n".join(toks).replace(",", ".").split("\n")
        if len(work) != n:  # a token holding a line break: replace one by one
            work = [t.replace(",", ".") for t in toks]
    if _only_nan_parses(nan_set, decimal_comma):
        try:
            vals = np.fromiter(map(float, work), np.float64, n)
        except ValueError:
            pass
        else:
            return vals, np.isnan(vals)
    isnan = np.fromiter((t.lower() in nan_set for t in toks), bool, n)
    if isnan.any():
        work = ["nan" if m else w for w, m in zip(work, isnan.tolist(), strict=True)]
    try:
        vals = np.fromiter(map(float, work), np.float64, n)
    except ValueError:
        k = next(k for k, w in enumerate(work) if not _parses(w))
        raise BadToken(k, toks[k]) from None
    vals[isnan] = np.nan
    return vals, isnan
