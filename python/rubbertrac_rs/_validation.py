"""Argument checks shared by the Python API.

Everything here raises the exceptions of :mod:`rubbertrac_rs._core` (all ``ValueError``
subclasses) with a message that names the argument and its value, before any work is done.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidDataError, InvalidParameterError

__all__ = [
    "as_float_array",
    "as_profiles",
    "real",
    "positive",
    "finite",
    "positive_int",
    "MAX_ABS_HEIGHT",
]

#: The defaults and limits the core owns (``rubbertrac_core``: tolerances.rs, error.rs,
#: parallel.rs), read once: the Python layer declares none of its own.
CORE_LIMITS: dict[str, float] = dict(_core.limits())

#: Largest admissible |height| in metres (the core's ``MAX_ABS_HEIGHT``). Sums of squares of up
#: to 10⁸ heights must not overflow float64 (≈1.8e308), and no physical surface has heights near
#: 1e100 m: larger values are refused rather than turned into inf or a silently wrong C_z.
MAX_ABS_HEIGHT = CORE_LIMITS["max_abs_height"]


def as_float_array(
    name: str,
    value: Any,
    *,
    ndim: tuple[int, ...] | None = None,
    allow_empty: bool = False,
    error: type[InvalidDataError] | type[InvalidParameterError] = InvalidDataError,
) -> NDArray[np.float64]:
    """``value`` as a C-contiguous float64 array, converted at most once.

    A C-contiguous float64 array is returned as is (no copy), so the Rust core borrows the
    caller's memory. Other real dtypes and layouts are converted once; complex, object, string
    and boolean data are refused with ``error`` (for heights InvalidDataError; for an
    argument such as a lag, InvalidParameterError). The masked points of a masked array become
    NaN, i.e. dropouts (SurfaceTopography's convention for undefined data).
    """
    if isinstance(value, np.ma.MaskedArray):
        if value.dtype.kind in "fiu":
            value = np.ma.filled(value.astype(np.float64), np.nan)
    try:
        arr = np.asarray(value)
    except (ValueError, TypeError) as e:
        raise error(f"{name}: not a rectangular array of numbers ({e})") from None
    if arr.dtype.kind not in "fiu":
        raise error(f"{name}: expected real numbers, got an array of dtype {arr.dtype}")
    if ndim is not None and arr.ndim not in ndim:
        want = " or ".join(f"{d}-D" for d in ndim)
        raise error(f"{name}: expected a {want} array, got shape {arr.shape}")
    if arr.size == 0 and not allow_empty:
        raise error(f"{name}: empty array of shape {arr.shape}")
    return np.ascontiguousarray(arr, dtype=np.float64)


def as_profiles(name: str, z: Any) -> NDArray[np.float64]:
    """A profile (1-D) or a scan whose rows are profiles (2-D), NaN for dropouts.

    Refuses empty arrays, ±inf (dropouts must be NaN), heights beyond ``MAX_ABS_HEIGHT`` and
    all-NaN input. The common case costs two NaN-skipping reductions (``np.fmax``/``np.fmin``
    ignore NaN) and no temporary array; the index of an offending value is looked up only to
    word the error.
    """
    arr = as_float_array(name, z, ndim=(1, 2))
    flat = arr.reshape(-1)
    hi, lo = float(np.fmax.reduce(flat)), float(np.fmin.reduce(flat))
    if math.isnan(hi):
        raise InvalidDataError(f"{name}: all {arr.size} heights are NaN (dropouts)")
    if math.isinf(hi) or math.isinf(lo):
        i = np.unravel_index(int(np.argmax(np.isinf(arr))), arr.shape)
        raise InvalidDataError(
            f"{name}: value {arr[i]} at index {tuple(int(j) for j in i)}; "
            "dropouts must be NaN, not infinite"
        )
    if max(hi, -lo) > MAX_ABS_HEIGHT:
        i = np.unravel_index(int(np.argmax(np.abs(arr) > MAX_ABS_HEIGHT)), arr.shape)
        raise InvalidDataError(
            f"{name}: value {arr[i]} at index {tuple(int(j) for j in i)} exceeds "
            f"{MAX_ABS_HEIGHT:g} in magnitude; heights are in metres (NaN for dropouts)"
        )
    return arr


def real(name: str, value: Any) -> float:
    """``value`` as a float: a type conversion only, for arguments whose domain the core checks."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real | np.number):
        raise InvalidParameterError(f"{name} must be a real number, got {value!r}")
    return float(value)


def integer(name: str, value: Any) -> int:
    """``value`` as an int that crosses the binding (|v| ≤ 2⁶²): a type conversion only, for
    arguments whose domain the core checks."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise InvalidParameterError(f"{name} must be an integer, got {value!r}")
    v = int(value)
    if abs(v) > 2**62:
        raise InvalidParameterError(f"{name} must be an integer of magnitude <= 2**62, got {v}")
    return v


def finite(name: str, value: Any) -> float:
    """``value`` as a finite float."""
    v = real(name, value)
    if not math.isfinite(v):
        raise InvalidParameterError(f"{name} must be finite, got {v}")
    return v


def positive(name: str, value: Any) -> float:
    """``value`` as a finite float > 0."""
    v = finite(name, value)
    if v <= 0:
        raise InvalidParameterError(f"{name} must be > 0, got {v}")
    return v


def positive_int(name: str, value: Any, *, minimum: int = 1, maximum: int = 2**62) -> int:
    """``value`` as an int in [``minimum``, ``maximum``] (the default bound keeps it a valid
    size for the Rust core; kernels check memory limits themselves)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise InvalidParameterError(f"{name} must be an integer, got {value!r}")
    v = int(value)
    if v < minimum:
        raise InvalidParameterError(f"{name} must be >= {minimum}, got {v}")
    if v > maximum:
        raise InvalidParameterError(f"{name} must be <= {maximum}, got {v}")
    return v


def broadcast(
    named: Sequence[tuple[str, ArrayLike]],
) -> tuple[list[NDArray[np.float64]], tuple[int, ...]]:
    """The arrays of ``named`` as float64 (each its own shape) and their broadcast shape;
    InvalidDataError naming them all and their shapes when they do not broadcast."""
    arrays = [as_float_array(n, a, allow_empty=True).reshape(np.shape(a)) for n, a in named]
    try:
        shape = np.broadcast_shapes(*(a.shape for a in arrays))
    except ValueError:
        raise InvalidDataError(
            f"{', '.join(n for n, _ in named[:-1])} and {named[-1][0]} of shapes "
            f"{', '.join(str(a.shape) for a in arrays)} do not broadcast together"
        ) from None
    return arrays, shape
