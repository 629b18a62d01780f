"""ISO 25178-72 ``.x3p`` files: ISO 5436-2 XML (``main.xml``) and binary data in a zip.

The core reads the archive (:func:`rubbertrac_rs._core.read_x3p`: ``main.xml``'s records, the
heights of ``data.bin`` or of an XML point list and their validity bitmap, the scaling, the
MD5 sums, the mask image with its x3ptools annotations); this module gives its warnings and
adds what every reader ends with (:mod:`._scan`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidDataError
from rubbertrac_rs.io._scan import READER_CONSTANTS, Options, Scan, agree, fail, finish_z, warn

#: Mask colour of unannotated pixels in x3ptools when main.xml names none.
X3PTOOLS_DEFAULT_BACKGROUND: str = READER_CONSTANTS["x3ptools_default_background"]


class _PNGError(ValueError):
    pass


def _decode_png(data: bytes) -> NDArray[np.uint8]:
    """Decode a PNG image to a (height, width, channels) uint8 array, by the core's decoder
    (the ``png`` crate; no image library in Python).

    Every standard image: colour types 0 (grey), 2 (RGB), 3 (palette, with tRNS
    transparency), 4 (grey + alpha) and 6 (RGBA); bit depths 1, 2, 4, 8 and 16; Adam7
    interlacing; chunk CRCs checked. Channels returned: 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
    (palette images become RGB, or RGBA with tRNS; a tRNS key colour of grey or RGB images
    adds an alpha channel). 16-bit samples keep their high byte; grey below 8 bits is scaled
    to 0–255, as viewers show it. Raises :class:`_PNGError` with the reason.
    """
    try:
        return _core.decode_png(data)
    except InvalidDataError as e:
        raise _PNGError(str(e)) from None


def read_x3p(path: str, data: bytes, opts: Options) -> Scan:
    """A surface (SUR) or profile (PRF) on a regular grid (see :func:`load_scan`)."""
    if opts.unit_factor is not None and opts.unit_factor != 1.0:
        raise fail(path, f"x3p stores metres; length_unit={opts.length_unit!r} does not apply")
    try:
        g = _core.read_x3p(data, opts.mask, list(opts.dropout_values))
    except InvalidDataError as e:
        raise fail(path, str(e)) from None
    for w in g.warnings:
        warn(f"{path}: {w}")
    meta = g.metadata
    z = finish_z(path, g.z, opts, meta)
    meta["n_invalid"] = int(np.isnan(z).sum())
    dx = agree("dx", opts.dx, g.dx, path, 1e-6)
    if g.dy is None:
        return Scan(z.reshape(-1), dx, None, meta, Path(path))
    return Scan(z, dx, agree("dy", opts.dy, g.dy, path, 1e-6), meta, Path(path))
