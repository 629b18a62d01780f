"""Fitted master curves (docs/model.md §7): a Prony series fitted by NNLS, raw isotherms shifted.

The numerics run in Rust (``rubbertrac_core::material::{fit, isotherms}``); this module
validates, converts units, and builds the results. :meth:`MasterCurve.fit_prony` and
:meth:`MasterCurve.from_isotherms` call the functions here.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InsufficientDataError, InvalidParameterError
from rubbertrac_rs._readings import FrequencyUnit, ModulusKind
from rubbertrac_rs._validation import as_float_array, finite, positive
from rubbertrac_rs.material._shift import ShiftTable, as_shift

if TYPE_CHECKING:
    from rubbertrac_rs.material._master import MasterCurve

__all__ = ["PronyFit", "IsothermFit", "fit_prony", "from_isotherms"]


@dataclass(frozen=True, eq=False)
class PronyFit:
    """How a Prony series was fitted (:meth:`MasterCurve.fit_prony`) and how well it fits.

    The errors are relative, over the points fitted: the table sampled log-uniformly at 20
    points per decade over its measured range (at T_ref).

    Attributes
    ----------
    g_inf : float
        Fitted equilibrium modulus G∞ in Pa (shear).
    g_i, tau_i : ndarray of float64
        The fitted terms with g_i > 0: moduli in Pa, relaxation times in s (increasing τ).
    tau_grid : ndarray of float64
        The candidate relaxation times (s), log-spaced from 1/ω_max to 1/ω_min of the data,
        one decade beyond each end.
    terms_per_decade : float
        Candidates per decade.
    loss_weight : float
        Weight of the G″ equations against the G′ ones.
    rms_storage, max_storage : float
        RMS and largest |G′_fit/G′ − 1|.
    rms_loss, max_loss : float
        RMS and largest |G″_fit/G″ − 1|.
    n_points : int
        Frequencies fitted (each gives one G′ and one G″ equation).
    iterations : int
        Passes of the NNLS active-set loop.
    """

    g_inf: float
    g_i: NDArray[np.float64]
    tau_i: NDArray[np.float64]
    tau_grid: NDArray[np.float64]
    terms_per_decade: float
    loss_weight: float
    rms_storage: float
    max_storage: float
    rms_loss: float
    max_loss: float
    n_points: int
    iterations: int


@dataclass(frozen=True, eq=False)
class IsothermFit:
    """How raw isotherms were shifted into a master curve (:meth:`MasterCurve.from_isotherms`).

    Per isotherm, in increasing temperature.

    Attributes
    ----------
    temperature : ndarray of float64
        Mean temperature of each isotherm's points, °C.
    log10_at : ndarray of float64
        Horizontal shift log10 a_T, referred to T_ref (interpolated there: a_T(T_ref) = 1).
    log10_bt : ndarray of float64
        Vertical shift log10 b_T (0 for ``vertical="none"``): the moduli were divided by b_T.
    mismatch : ndarray of float64
        RMS mismatch, in decades of the superposed quantity (``shift_on``; tan δ with
        ``vertical="fit"``), of each isotherm against its neighbour towards the anchor at the
        shift found (0 for the anchor): below 0.01 (2 %) for good superposition; values well
        above flag noise or a thermorheologically complex region.
    overlap : ndarray of float64
        Overlap in decades of ω with that neighbour (0 for the anchor).
    counts : tuple of int
        Points in each isotherm.
    anchor_temperature : float
        Temperature of the isotherm nearest T_ref, from which the shifts were built outward.
    vertical : str
        ``"none"``, ``"temperature"`` or ``"fit"``.
    shift_on : str
        ``"storage"``, ``"loss"``, ``"both"`` or, with ``vertical="fit"``, ``"tan_delta"``.
    fitted : bool
        True if the horizontal shifts were fitted; False if taken from ``shift=``.
    merged : ndarray of int
        Raw points averaged into each point of the master curve.
    """

    temperature: NDArray[np.float64]
    log10_at: NDArray[np.float64]
    log10_bt: NDArray[np.float64]
    mismatch: NDArray[np.float64]
    overlap: NDArray[np.float64]
    counts: tuple[int, ...]
    anchor_temperature: float
    vertical: str
    shift_on: str
    fitted: bool
    merged: NDArray[np.int64]


def shear_moduli(
    frequency: Any, storage: Any, loss: Any, unit: FrequencyUnit, modulus: ModulusKind
) -> _core.ModuliTable:
    """Measured (frequency, storage, loss) as the master curves hold them: ω in rad/s and the
    shear moduli (E = 3G), by the core's material::units."""
    return _core.to_shear_angular(
        as_float_array("frequency", frequency, ndim=(1,)),
        as_float_array("storage", storage, ndim=(1,)),
        as_float_array("loss", loss, ndim=(1,)),
        unit,
        modulus,
    )


def fit_prony(
    cls: type[MasterCurve],
    frequency: Any,
    storage: ArrayLike | None,
    loss: ArrayLike | None,
    *,
    t_ref: float | None,
    unit: FrequencyUnit,
    modulus: ModulusKind,
    shift: Any,
    terms_per_decade: float,
    loss_weight: float,
) -> MasterCurve:
    """See :meth:`MasterCurve.fit_prony`."""
    tpd = positive("terms_per_decade", terms_per_decade)
    lw = finite("loss_weight", loss_weight)
    if isinstance(frequency, cls):
        curve = frequency
        if storage is not None or loss is not None:
            raise InvalidParameterError(
                "storage and loss must not be given with a MasterCurve (it holds them)"
            )
        if curve.kind != "table":
            raise InvalidParameterError(
                f"frequency: a table MasterCurve or a frequency array is required, got a "
                f"{curve.kind} curve"
            )
        if t_ref is not None and finite("t_ref", t_ref) != curve.t_ref:
            raise InvalidParameterError(
                f"t_ref = {t_ref} differs from the curve's t_ref = {curve.t_ref}; omit it"
            )
        tr = curve.t_ref
        s = curve.shift if shift is None else as_shift(shift)
    else:
        if storage is None or loss is None:
            raise InvalidParameterError(
                "storage and loss are required with a frequency array (or pass a MasterCurve)"
            )
        if t_ref is None:
            raise InvalidParameterError("t_ref is required with a frequency array")
        curve = cls.from_table(frequency, storage, loss, t_ref=t_ref, unit=unit, modulus=modulus)
        n = np.size(frequency)
        if n < 3:
            raise InsufficientDataError(f"frequency: {n} points; a Prony fit needs at least 3")
        tr, s = curve.t_ref, as_shift(shift)
    r = _core.fit_prony_table(curve._kernel, tpd, lw)
    g, tau, grid = r.g, r.tau, r.tau_grid
    out = cls.from_prony(r.g_inf, g, tau, t_ref=tr, shift=s)
    for a in (g, tau, grid):
        a.flags.writeable = False
    out._set(
        fit=PronyFit(
            r.g_inf,
            g,
            tau,
            grid,
            tpd,
            lw,
            r.rms_storage,
            r.max_storage,
            r.rms_loss,
            r.max_loss,
            r.n_points,
            r.iterations,
        )
    )
    return out


_VERTICAL = {False: "none", "none": "none", "temperature": "temperature", "fit": "fit"}


def from_isotherms(
    cls: type[MasterCurve],
    frequency: ArrayLike,
    storage: ArrayLike,
    loss: ArrayLike,
    temperature: ArrayLike,
    *,
    t_ref: float,
    unit: FrequencyUnit,
    modulus: ModulusKind,
    vertical: Any,
    shift_on: Any,
    shift: Any,
    extrapolate: bool,
    temperature_tolerance: float | None,
    min_overlap: float | None,
    merge_decades: float | None,
) -> MasterCurve:
    """See :meth:`MasterCurve.from_isotherms`."""
    if isinstance(vertical, bool | np.bool_) and vertical:
        raise InvalidParameterError(
            'vertical must be False, "none", "temperature" or "fit", got True (say which)'
        )
    key = bool(vertical) if isinstance(vertical, bool | np.bool_) else vertical
    if not isinstance(key, str | bool) or key not in _VERTICAL:
        raise InvalidParameterError(
            f'vertical must be False, "none", "temperature" or "fit", got {vertical!r}'
        )
    vert = _VERTICAL[key]
    if shift_on not in ("storage", "loss", "both"):
        raise InvalidParameterError(
            f'shift_on must be "storage", "loss" or "both", got {shift_on!r}'
        )
    if not isinstance(extrapolate, bool | np.bool_):
        raise InvalidParameterError(f"extrapolate must be True or False, got {extrapolate!r}")
    tr = finite("t_ref", t_ref)
    s = as_shift(shift)
    opts = [
        None if v is None else positive(name, v)
        for name, v in (
            ("temperature_tolerance", temperature_tolerance),
            ("min_overlap", min_overlap),
        )
    ]
    merge = None if merge_decades is None else finite("merge_decades", merge_decades)
    g = shear_moduli(frequency, storage, loss, unit, modulus)
    t = as_float_array("temperature", temperature, ndim=(1,))
    r = _core.shift_isotherms(
        g.frequency,
        g.storage,
        g.loss,
        t,
        tr,
        vert,
        shift_on,
        opts[0],
        opts[1],
        merge,
        None if s is None else s._kernel,
    )
    temps, counts, log_at, log_bt = r.temperature, r.counts, r.log_at, r.log_bt
    mis, ovl, anchor, merged = r.mismatch, r.overlap, r.anchor, r.merged
    w, a, b = r.omega, r.storage, r.loss
    factors = ShiftTable(temps, log_at)
    out = cls.from_table(
        w,
        a,
        b,
        t_ref=tr,
        unit="rad/s",
        shift=factors if s is None else s,
        extrapolate=bool(extrapolate),
    )
    # G*(ω, T) = b_T G*(ω a_T, T_ref): the curve carries b_T, so that it returns the measured
    # moduli at the isotherm temperatures (the Rouse factor everywhere; a fitted b_T within
    # the isotherms' temperature range, refused outside it).
    if vert == "temperature":
        out = out._then("vertical", "rouse")
    elif vert == "fit":
        o = np.argsort(temps)
        out = out._then(
            "vertical", "table", np.ascontiguousarray(temps[o]), np.ascontiguousarray(log_bt[o])
        )
    for arr in (temps, log_at, log_bt, mis, ovl):
        arr.flags.writeable = False
    m = np.asarray(merged, dtype=np.int64)
    m.flags.writeable = False
    out._set(shift_factors=factors)
    out._set(
        fit=IsothermFit(
            temps,
            log_at,
            log_bt,
            mis,
            ovl,
            tuple(counts),
            float(temps[anchor]),
            vert,
            "tan_delta" if vert == "fit" else shift_on,
            s is None,
            m,
        )
    )
    return out
