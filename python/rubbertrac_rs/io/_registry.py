"""The formats :func:`load_scan` reads: a reader per format, the names ``format=`` accepts
for each, and the detection of a file's format from its first bytes, then its name."""

from __future__ import annotations

import zipfile
from collections.abc import Callable
from io import BytesIO
from pathlib import Path

from rubbertrac_rs.io._npy import read_npy, read_npz
from rubbertrac_rs.io._scan import Options, Scan, fail
from rubbertrac_rs.io._text import read_text
from rubbertrac_rs.io._x3p import read_x3p

#: A reader: (path as given, the file's bytes, the options) → Scan.
Reader = Callable[[str, bytes, Options], Scan]

#: Format name → its reader.
READERS: dict[str, Reader] = {
    "npy": read_npy,
    "npz": read_npz,
    "text": read_text,
    "x3p": read_x3p,
}

#: Names ``format=`` accepts → format.
FORMATS: dict[str, str] = {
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


def detect_format(data: bytes, name: str, path: str) -> str:
    """The format of a file from its first bytes (NumPy magic, a zip holding main.xml or
    .npy members), else text; a name ending in .npy/.npz/.x3p must match the content."""
    suffix = Path(name).suffix.lower()
    if data.startswith(b"\x93NUMPY"):
        return "npy"
    if data[:4] in (b"PK\x03\x04", b"PK\x05\x06"):
        try:
            with zipfile.ZipFile(BytesIO(data)) as zf:
                members = [n for n in zf.namelist() if not n.startswith("__MACOSX/")]
        except zipfile.BadZipFile as e:
            raise fail(path, f"not a valid zip archive ({e})") from None
        if any(n.rsplit("/", 1)[-1].lower() == "main.xml" for n in members):
            return "x3p"
        if members and all(n.endswith(".npy") for n in members if not n.endswith("/")):
            return "npz"
        if suffix == ".npz":
            return "npz"
        shown = ", ".join(members[:5]) + (" ..." if len(members) > 5 else "")
        raise fail(
            path,
            "a zip archive without main.xml: not an x3p file (and not an .npz of arrays); "
            f"it holds: {shown or 'nothing'}",
        )
    if suffix in (".npy", ".npz", ".x3p"):
        raise fail(path, f"not a scan: the name says {suffix} but the content is not one")
    return "text"
