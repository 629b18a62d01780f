"""The scan a reader returns, the error it raises, the options it reads, and the steps every
reader ends with (dropout sentinels, ±inf, flip, agreement with a given spacing)."""

from __future__ import annotations

import os
import sys
import warnings
from collections.abc import Collection, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidDataError, InvalidParameterError
from rubbertrac_rs._validation import as_profiles, positive

_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__)) + os.sep

#: The core's constants of the readers (dropout tokens, length units, tolerances), read once.
READER_CONSTANTS: dict[str, Any] = _core.reader_constants()


class ScanFormatError(InvalidDataError):
    """A file that cannot be read as a scan; the message names the file and the reason.

    Attributes
    ----------
    path : str
        The file, as given to :func:`load_scan`.
    reason : str
        Why it could not be read, e.g. ``"x column not uniform: step varies from ..."``.
    """

    def __init__(self, path: str | os.PathLike[str], reason: str) -> None:
        self.path = os.fspath(path)
        self.reason = reason
        super().__init__(f"{self.path}: {reason}")

    def __reduce__(self) -> tuple[Any, ...]:
        return (type(self), (self.path, self.reason))


def fail(path: str | os.PathLike[str], reason: str) -> ScanFormatError:
    """The :class:`ScanFormatError` of ``path`` for ``reason``, to raise."""
    return ScanFormatError(path, reason)


def warn(message: str) -> None:
    """A UserWarning attributed to the caller of :func:`load_scan` (the first frame outside
    this package)."""
    frame = sys._getframe()
    level = 1
    while frame is not None and frame.f_code.co_filename.startswith(_PACKAGE_DIR):
        frame = frame.f_back  # type: ignore[assignment]
        level += 1
    warnings.warn(message, UserWarning, stacklevel=level)


@dataclass(frozen=True, eq=False, repr=False)
class Scan:
    """Heights of a road profile or scan, in metres, with their spacing and provenance.

    Parameters
    ----------
    z : array_like, 1-D or 2-D
        Heights in metres (positive up). 1-D: one profile along the sliding direction x.
        2-D: rows are profiles along x (``z[j, i]`` at x = i·dx, row j). NaN marks a dropout
        or invalid point; ±inf is refused. Stored as a read-only C-contiguous float64 array
        (copied if it would share memory with a writeable input).
    dx : float
        Spacing along a row, metres.
    dy : float or None
        Spacing between rows, metres; None for a profile, or for a set of rows whose
        spacing is unknown (independent passes).
    metadata : dict
        What the file said: ``format`` (``"text"``, ``"npy"``, ``"npz"``, ``"x3p"``),
        ``header`` (fields as read), ``units`` found, columns used, checksums, ... The keys
        depend on the format; see :func:`load_scan`.
    source : pathlib.Path or None
        The file the scan came from.

    Examples
    --------
    >>> import numpy as np
    >>> s = Scan(np.array([0.0, 1e-4, np.nan, 2e-4]), dx=1e-4)
    >>> s.shape, s.n_dropouts, s.length
    ((4,), 1, 0.0004)
    """

    z: NDArray[np.float64]
    dx: float
    dy: float | None = None
    metadata: dict[str, Any] = field(default_factory=dict)
    source: Path | None = None

    def __post_init__(self) -> None:
        given = self.z
        z = as_profiles("z", given)
        if isinstance(given, np.ndarray) and given.flags.writeable and np.shares_memory(z, given):
            z = z.copy()
        z.flags.writeable = False
        object.__setattr__(self, "z", z)
        object.__setattr__(self, "dx", positive("dx", self.dx))
        if self.dy is not None:
            if z.ndim == 1:
                raise InvalidParameterError(
                    f"dy must be None for a 1-D profile, got {self.dy!r} (z has shape {z.shape})"
                )
            object.__setattr__(self, "dy", positive("dy", self.dy))
        object.__setattr__(self, "metadata", dict(self.metadata))
        if self.source is not None:
            object.__setattr__(self, "source", Path(self.source))

    @property
    def shape(self) -> tuple[int, ...]:
        """Shape of ``z``: ``(n,)`` for a profile, ``(n_rows, n)`` for a scan."""
        return tuple(int(s) for s in self.z.shape)

    @property
    def is_profile(self) -> bool:
        """True for a 1-D profile."""
        return self.z.ndim == 1

    @property
    def n_profiles(self) -> int:
        """Number of rows (1 for a profile)."""
        return 1 if self.z.ndim == 1 else int(self.z.shape[0])

    @property
    def valid(self) -> NDArray[np.bool_]:
        """Boolean array, True where ``z`` is a measured (finite) height."""
        return np.isfinite(self.z)

    @property
    def n_dropouts(self) -> int:
        """Number of NaN points (dropouts and invalid points)."""
        return int(np.count_nonzero(np.isnan(self.z)))

    @property
    def dropout_fraction(self) -> float:
        """Fraction of NaN points, 0 to 1."""
        return self.n_dropouts / self.z.size

    @property
    def length(self) -> float:
        """Extent along x in metres, n·dx (each point stands for one step, as the
        ``physical_sizes`` of SurfaceTopography); the first and last points are (n − 1)·dx
        apart."""
        return int(self.z.shape[-1]) * self.dx

    @property
    def width(self) -> float | None:
        """Extent across the rows in metres, n_rows·dy; None when ``dy`` is None."""
        if self.dy is None:
            return None
        return int(self.z.shape[0]) * self.dy

    @property
    def x(self) -> NDArray[np.float64]:
        """Positions along a row, metres, from 0 (the file's own origin is in
        ``metadata["x0"]`` where it has one)."""
        return np.arange(self.z.shape[-1], dtype=np.float64) * self.dx

    def __repr__(self) -> str:
        if self.z.ndim == 1:
            what = f"profile of {self.z.size} points"
        else:
            what = f"scan of {self.z.shape[0]} rows × {self.z.shape[1]} points"
        parts = [what, f"dx={_fmt_length(self.dx)}"]
        if self.dy is not None:
            parts.append(f"dy={_fmt_length(self.dy)}")
        parts.append(f"length={_fmt_length(self.length)}")
        parts.append(f"{100 * self.dropout_fraction:.2f} % dropouts")
        finite = self.z[np.isfinite(self.z)]
        parts.append(f"z rms {_fmt_length(float(np.std(finite)))}")
        fmt = self.metadata.get("format")
        if fmt and self.metadata.get("dialect"):
            fmt = f"{fmt}, {self.metadata['dialect']}"
        if self.source is not None:
            parts.append(f"from {self.source.name!r}" + (f" ({fmt})" if fmt else ""))
        elif fmt:
            parts.append(f"format {fmt!r}")
        return f"Scan({', '.join(parts)})"


def _fmt_length(v: float) -> str:
    a = abs(v)
    for unit, f in (("m", 1.0), ("mm", 1e-3), ("µm", 1e-6), ("nm", 1e-9)):
        if a >= f or unit == "nm":
            return f"{v / f:.4g} {unit}"
    return f"{v:.4g} m"  # pragma: no cover


@dataclass(frozen=True)
class Options:
    """The arguments of :func:`load_scan`, checked, as every reader takes them."""

    dx: float | None
    dy: float | None
    length_unit: str | None
    unit_factor: float | None
    columns: int | str | Sequence[int | str | None] | None
    delimiter: str | None
    skip_rows: int
    nan_tokens: frozenset[str]
    dropout_values: tuple[float, ...]
    flip_z: bool
    mask: str | Collection[str]


def finish_z(
    path: str, z: NDArray[np.float64], opts: Options, meta: dict[str, Any]
) -> NDArray[np.float64]:
    """±inf → NaN (counted), flip, and refuse all-dropout data."""
    inf = np.isinf(z)
    if inf.any():
        meta["n_infinite_as_nan"] = int(inf.sum())
        z = np.where(inf, np.nan, z)
    if opts.flip_z:
        z = -z
        meta["z_flipped"] = True
    if z.size == 0:
        raise fail(path, "no heights in the file")
    if not np.isfinite(z).any():
        raise fail(path, f"all {z.size} heights are dropouts (NaN)")
    return np.ascontiguousarray(z, dtype=np.float64)


def apply_dropout_values(z: NDArray[np.float64], raw: NDArray[Any], opts: Options) -> None:
    """Sets ``z`` to NaN where the stored values ``raw`` are one of ``opts.dropout_values``."""
    if opts.dropout_values:
        z[np.isin(raw, np.asarray(opts.dropout_values, dtype=np.float64))] = np.nan


def agree(name: str, given: float | None, found: float, path: str, rtol: float) -> float:
    """The spacing ``given`` as an argument if it agrees with the file's (``found``) within
    ``rtol``, the file's if none was given; else ScanFormatError."""
    if given is None:
        return found
    if abs(given - found) > rtol * abs(found):
        raise fail(
            path,
            f"{name}={given!r} m given but the file says {name} = {found!r} m (omit {name}= "
            "to use the file's)",
        )
    return given
