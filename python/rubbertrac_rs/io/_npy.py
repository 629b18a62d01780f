"""NumPy files: ``.npy`` (an array of heights, no spacing) and ``.npz`` (``z``, ``dx``,
optional ``dy``, ``unit`` and ``metadata``, as :func:`save_scan` writes them)."""

from __future__ import annotations

import json
import math
import zipfile
from io import BytesIO
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rubbertrac_rs.io._scan import (
    Options,
    Scan,
    ScanFormatError,
    agree,
    apply_dropout_values,
    fail,
    finish_z,
)
from rubbertrac_rs.io._units import scaled, unit_factor, warn_if_not_metres


def _as_height_array(path: str, arr: Any, what: str) -> NDArray[Any]:
    a = np.asarray(arr)
    if a.dtype.kind not in "fiu":
        raise fail(path, f"{what} holds {a.dtype} values, not real numbers")
    if a.ndim not in (1, 2):
        raise fail(path, f"{what} has shape {a.shape}; a profile is 1-D and a scan 2-D")
    if a.size == 0:
        raise fail(path, f"{what} is empty (shape {a.shape})")
    return a


def _heights(path: str, raw: NDArray[Any], factor: float, opts: Options) -> NDArray[np.float64]:
    """Stored values → metres, dropout sentinels → NaN."""
    z: NDArray[np.float64] = scaled(raw.astype(np.float64), factor)
    apply_dropout_values(z, raw, opts)
    return z


def read_npy(path: str, data: bytes, opts: Options) -> Scan:
    """An ``.npy`` array of heights in ``length_unit`` (default metres); ``dx=`` required."""
    try:
        arr = np.load(BytesIO(data), allow_pickle=False)
    except ValueError as e:
        raise fail(path, f"not a readable .npy array ({e})") from None
    raw = _as_height_array(path, arr, "the array")
    if opts.dx is None:
        raise fail(path, "an .npy file holds no spacing: pass dx= (metres)")
    meta: dict[str, Any] = {"format": "npy"}
    factor = opts.unit_factor if opts.unit_factor is not None else 1.0
    meta["units"] = {"z": opts.length_unit or "m (assumed)"}
    z = _heights(path, raw, factor, opts)
    if opts.length_unit is None:
        warn_if_not_metres(path, z, "heights")
    z = finish_z(path, z, opts, meta)
    dy = opts.dy if z.ndim == 2 else None
    if z.ndim == 1 and opts.dy is not None:
        raise fail(path, "dy= given for a 1-D profile")
    return Scan(z, opts.dx, dy, meta, Path(path))


def _npz_scalar(path: str, npz: Any, key: str) -> float:
    a = np.asarray(npz[key])
    if a.size != 1 or a.dtype.kind not in "fiu":
        raise fail(path, f"key {key!r} must be one number, got {a.dtype} of shape {a.shape}")
    v = float(a.reshape(()))
    if not (math.isfinite(v) and v > 0):
        raise fail(path, f"key {key!r} must be > 0, got {v}")
    return v


def _npz_contents(
    path: str, data: bytes
) -> tuple[NDArray[Any], dict[str, Any], str | None, float | None, float | None]:
    """(z as stored, saved metadata, unit, dx, dy) of an ``.npz`` archive."""
    try:
        npz = np.load(BytesIO(data), allow_pickle=False)
    except (ValueError, zipfile.BadZipFile, OSError) as e:
        raise fail(path, f"not a readable .npz archive ({e})") from None
    if not hasattr(npz, "files"):
        raise fail(path, "not an .npz archive")
    with npz:
        keys = set(npz.files)
        if "z" not in keys:
            raise fail(path, f"an .npz without a 'z' array (keys: {sorted(keys)})")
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
            raise fail(path, f"unreadable array in the archive ({e})") from None
    return raw, meta, file_unit, file_dx, file_dy


def _npz_unit(path: str, file_unit: str | None, opts: Options) -> tuple[float, str]:
    """(metres per stored unit, its name): the archive's ``unit``, else ``length_unit``."""
    if file_unit is not None:
        factor = unit_factor(file_unit, path)
        if opts.unit_factor is not None and opts.unit_factor != factor:
            raise fail(
                path, f"length_unit={opts.length_unit!r} but the file's 'unit' is {file_unit!r}"
            )
        return factor, file_unit
    if opts.unit_factor is not None:
        return opts.unit_factor, str(opts.length_unit)
    return 1.0, "m (assumed)"


def read_npz(path: str, data: bytes, opts: Options) -> Scan:
    """An ``.npz`` archive with ``z`` and ``dx`` (optional ``dy``, ``unit``, ``metadata``)."""
    raw, meta, file_unit, file_dx, file_dy = _npz_contents(path, data)
    factor, unit_name = _npz_unit(path, file_unit, opts)
    meta["units"] = {"z": unit_name, "dx": unit_name}
    if file_dx is None:
        if opts.dx is None:
            raise fail(path, "an .npz without 'dx' (and no dx= given, metres)")
        dx = opts.dx
    else:
        dx = agree("dx", opts.dx, float(scaled(file_dx, factor)), path, 1e-6)
    z = _heights(path, raw, factor, opts)
    if file_unit is None and opts.unit_factor is None:
        warn_if_not_metres(path, z, "heights")
    z = finish_z(path, z, opts, meta)
    if z.ndim == 1:
        if file_dy is not None or opts.dy is not None:
            raise fail(path, "'dy' given for a 1-D profile")
        dyv: float | None = None
    elif file_dy is None:
        dyv = opts.dy
    else:
        dyv = agree("dy", opts.dy, float(scaled(file_dy, factor)), path, 1e-6)
    return Scan(z, dx, dyv, meta, Path(path))
