"""The mask image of an x3p file (``bindata/mask.png``): x3ptools annotations (coloured
regions named in main.xml's ``Record3/Mask``) or a plain validity mask, decoded by the core
(:func:`rubbertrac_rs._core.decode_png`)."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections.abc import Collection
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidDataError, InvalidParameterError
from rubbertrac_rs.io._scan import Options, fail, warn
from rubbertrac_rs.io._xml import child, child_path, text

#: Mask colour of unannotated pixels in x3ptools when main.xml names none.
X3PTOOLS_DEFAULT_BACKGROUND = "#cd7f32"

_COLOUR = re.compile(r"#[0-9a-f]{6}")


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


def _annotations(mask_el: ET.Element | None) -> dict[str, str]:
    """Colour → label of main.xml's ``Mask/Annotations`` (the first label of a colour)."""
    annotations: dict[str, str] = {}
    ann_el = child_path(mask_el, "Annotations")
    for a in list(ann_el) if ann_el is not None else []:
        colour = (a.get("color") or "").strip().lower()
        label = (a.text or "").strip()
        if colour and label and colour not in annotations:
            annotations[colour] = label
    return annotations


def _by_labels(path: str, mode: Collection[str], annotations: dict[str, str]) -> list[str]:
    """The colours of the labels or ``#rrggbb`` colours of ``mask=``."""
    by_label = {v.lower(): k for k, v in annotations.items()}
    colours: list[str] = []
    for item in mode:
        s = str(item).strip().lower()
        if _COLOUR.fullmatch(s):
            colours.append(s)
        elif s in by_label:
            colours.append(by_label[s])
        else:
            raise fail(
                path,
                f"mask: no annotation {item!r} in main.xml (annotations: "
                f"{sorted(set(annotations.values()))}); give labels or '#rrggbb' colours",
            )
    return colours


def mask_invalid(
    path: str,
    png: bytes,
    member: str,
    r3: ET.Element,
    shape: tuple[int, int],
    opts: Options,
    meta: dict[str, Any],
) -> NDArray[np.bool_] | None:
    """Decode the mask image, record it in ``meta["mask"]``, return the invalid points."""
    try:
        img = _decode_png(png)
    except _PNGError as e:
        raise fail(path, f"{member}: {e}") from None
    h, w, c = img.shape
    if (h, w) != shape:
        warn(
            f"{path}: mask {member} is {w}×{h} pixels, the grid is {shape[1]}×{shape[0]}; "
            "the mask is ignored"
        )
        meta["mask"] = {"file": member, "ignored": f"size {w}×{h} does not match the grid"}
        return None
    rgb = img[..., :3] if c >= 3 else np.repeat(img[..., :1], 3, axis=2)
    alpha = img[..., -1] if c in (2, 4) else None
    mask_el = child(r3, "Mask")
    background = (text(child(mask_el, "Background")) or "").lower() or None
    annotations = _annotations(mask_el)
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
    invalid: NDArray[np.bool_] | None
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
        if not _COLOUR.fullmatch(bg):
            raise fail(path, f"mask background {bg!r} is not a #rrggbb colour")
        invalid = ~colour_mask([bg]) & ~transparent
        invalid_colours = [k for k in fractions if k != bg]
    elif isinstance(mode, str):
        raise InvalidParameterError(
            f"mask must be 'auto', 'background', 'ignore' or a collection of annotation "
            f"labels or '#rrggbb' colours, got {mode!r}"
        )
    else:
        invalid_colours = _by_labels(path, mode, annotations)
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
