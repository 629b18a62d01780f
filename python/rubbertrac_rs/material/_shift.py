"""Time–temperature shift factors a_T(T) (docs/model.md §7): G*(ω, T) = G*(ω a_T(T), T_ref).

Temperatures are in °C; temperature differences (C₂) in K. Every shift function has
``log_at(T)`` (log10 a_T, vectorised over arrays, evaluated in Rust) and
``with_reference(t_ref)`` (the same law referred to another reference temperature).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidParameterError
from rubbertrac_rs._immutable import Immutable
from rubbertrac_rs._validation import CORE_LIMITS, as_float_array, finite, real

__all__ = ["WLF", "Arrhenius", "ShiftTable", "ShiftFit", "GAS_CONSTANT"]

#: Molar gas constant R in J/(mol K) (exact in the 2019 SI), as used by :class:`Arrhenius`.
GAS_CONSTANT: float = CORE_LIMITS["gas_constant"]


def as_points(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """``value`` as a float64 array of its own shape (0-d for a scalar; ``as_float_array``
    returns at least 1-D)."""
    arr = as_float_array(name, value, allow_empty=True)
    return arr.reshape(()) if np.ndim(value) == 0 else arr


def _log_at(kernel: _core.ShiftFunction, T: ArrayLike) -> Any:
    t = as_points("T", T)
    if t.size == 0:
        return np.empty(t.shape)
    return kernel.log_at(t.ravel()).reshape(t.shape)[()]


@dataclass(frozen=True, eq=False)
class ShiftFit:
    """How a shift law was fitted (:meth:`WLF.fit`, :meth:`Arrhenius.fit`): least squares in
    log10 a_T with T_ref fixed.

    Attributes
    ----------
    parameters : dict of str to float
        The fitted parameters (``{"c1": …, "c2": …}`` or ``{"activation_energy": …}``).
    stderr : dict of str to float
        Their standard errors, from the Gauss–Newton covariance s² (JᵀJ)⁻¹ with
        s² = SSE/(n − p) (meaningful when the residuals are random, not systematic).
    temperature, log10_at : ndarray of float64
        The data fitted (°C, decades).
    residuals : ndarray of float64
        Data − law, decades.
    rms, max_abs : float
        RMS and largest |residual|, decades.
    """

    parameters: dict[str, float]
    stderr: dict[str, float]
    temperature: NDArray[np.float64]
    log10_at: NDArray[np.float64]
    residuals: NDArray[np.float64]
    rms: float
    max_abs: float


def _fit_data(
    temperature: ArrayLike, log_at: ArrayLike, t_ref: float | None
) -> tuple[NDArray[np.float64], NDArray[np.float64], float]:
    """Validated (T, log10 a_T, t_ref) for a law fit; without ``t_ref`` the temperature whose
    log10 a_T is exactly 0 (there must be exactly one)."""
    t = as_float_array("temperature", temperature, ndim=(1,))
    la = as_float_array("log_at", log_at, ndim=(1,))
    if t_ref is None:
        zero = np.flatnonzero(la == 0.0)
        if zero.size != 1:
            raise InvalidParameterError(
                f"t_ref must be given: log_at is exactly 0 at {zero.size} temperatures, so the "
                "reference temperature cannot be read from the data"
            )
        return t, la, float(t[zero[0]])
    return t, la, finite("t_ref", t_ref)


def _shift_fit(
    out: _core.LawFitResult, t: NDArray[np.float64], la: NDArray[np.float64]
) -> ShiftFit:
    res = out.residuals
    for a in (t, la, res):
        a.flags.writeable = False
    return ShiftFit(
        dict(zip(out.names, out.params, strict=True)),
        dict(zip(out.names, out.stderr, strict=True)),
        t,
        la,
        res,
        out.rms,
        float(np.max(np.abs(res))),
    )


class _ShiftBase(Immutable):
    """What every shift function has: ``log_at`` and ``with_reference``."""

    _kernel: _core.ShiftFunction

    def _reconstruct(self) -> tuple[Any, tuple[Any, ...], dict[str, Any], dict[str, Any]]:
        # A law is rebuilt from its parameters; how it was fitted travels as state.
        import dataclasses

        args = tuple(getattr(self, f.name) for f in dataclasses.fields(self) if f.init)  # type: ignore[arg-type]
        return (type(self), args, {}, {"fitted": getattr(self, "fitted", None)})

    def log_at(self, T: ArrayLike) -> Any:
        """log10 a_T at the temperatures ``T`` (°C), broadcasting like a NumPy ufunc.

        Parameters
        ----------
        T : array_like of float
            Temperatures in °C.

        Returns
        -------
        float or ndarray of float64
            log10 a_T, the shape of ``T`` (a NumPy scalar for a scalar).

        Raises
        ------
        InvalidDataError
            ``T`` not real numbers, not finite, at or below −273.15 °C, at or below the WLF
            singularity T_ref − C₂, or outside a shift table (the message names the index).
        """
        return _log_at(self._kernel, T)


@dataclass(unsafe_hash=True)  # immutable by _ShiftBase (Immutable), sealed in __post_init__
class WLF(_ShiftBase):
    r"""The Williams–Landel–Ferry shift function (docs/model.md §7).

    .. math:: \log_{10} a_T = -\frac{C_1 (T - T_\mathrm{ref})}{C_2 + T - T_\mathrm{ref}}

    defined for :math:`C_2 + T - T_\mathrm{ref} > 0`: it diverges at T = T_ref − C₂ (near the
    Vogel temperature), and temperatures at or below that are refused.

    Parameters
    ----------
    c1 : float
        C₁ in decades, > 0 (the "universal" value at T_ref = T_g is 17.44).
    c2 : float
        C₂ in K, > 0 (universal at T_g: 51.6 K).
    t_ref : float
        Reference temperature in °C, where a_T = 1.

    Raises
    ------
    InvalidParameterError
        ``c1`` or ``c2`` not finite and > 0, ``t_ref`` not finite or at or below −273.15 °C.

    References
    ----------
    M. L. Williams, R. F. Landel & J. D. Ferry, J. Am. Chem. Soc. 77 (1955) 3701–3707.

    Examples
    --------
    >>> import rubbertrac_rs as rt
    >>> round(float(rt.WLF(17.44, 51.6, -50.0).log_at(-40.0)), 6)
    -2.831169
    """

    c1: float
    c2: float
    t_ref: float
    #: How the law was fitted, if it came from :meth:`fit` (else None).
    fitted: ShiftFit | None = field(default=None, init=False, repr=False, compare=False)
    _kernel: _core.ShiftFunction = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        c1, c2, t_ref = (
            real("c1", self.c1),
            real("c2", self.c2),
            real("t_ref", self.t_ref),
        )
        for name, v in (("c1", c1), ("c2", c2), ("t_ref", t_ref)):
            object.__setattr__(self, name, v)
        object.__setattr__(self, "_kernel", _core.ShiftFunction.wlf(c1, c2, t_ref))
        self._seal()

    def with_reference(self, t_ref: float) -> WLF:
        """The same law referred to ``t_ref`` (°C): C₂' = C₂ + t_ref − T_ref, C₁' = C₁ C₂/C₂'.

        Then ``new.log_at(T) == old.log_at(T) - old.log_at(t_ref)``.

        Raises
        ------
        InvalidParameterError, InvalidDataError
            ``t_ref`` not finite, or at or below the singularity T_ref − C₂.
        """
        _, (c1, c2, tr) = self._kernel.with_reference(real("t_ref", t_ref)).parameters()
        return WLF(c1, c2, tr)

    @classmethod
    def fit(cls, temperature: ArrayLike, log_at: ArrayLike, *, t_ref: float | None = None) -> WLF:
        """The WLF law fitted to shift factors by nonlinear least squares in log10 a_T.

        T_ref is fixed (a_T(T_ref) = 1 exactly). For fixed C₂ the law is linear in C₁, which
        is eliminated in closed form (variable projection, Golub & Pereyra, SIAM J. Numer.
        Anal. 10 (1973) 413); C₂ is found by a log-spaced scan and Brent's method over
        C₂ > max(0, T_ref − min T) (every data temperature above the singularity). The
        result's ``.fitted`` (:class:`ShiftFit`) holds C₁, C₂, their standard errors and the
        residuals.

        Parameters
        ----------
        temperature : array_like, shape (n,)
            Temperatures in °C (at least 3 other than T_ref).
        log_at : array_like, shape (n,)
            log10 a_T at those temperatures.
        t_ref : float, optional
            Reference temperature in °C; default: the temperature where ``log_at`` is 0.

        Raises
        ------
        InvalidDataError, InsufficientDataError, InvalidParameterError
            Bad or too few data; no ``t_ref`` and not exactly one zero of ``log_at``.
        ConvergenceError
            The data do not follow a WLF law: the best C₂ runs to the end of its range
            (log10 a_T linear in T, or curving beyond the nearest singularity), or C₁ ≤ 0.
        """
        t, la, tr = _fit_data(temperature, log_at, t_ref)
        out = _core.fit_wlf(t, la, tr)
        c1, c2 = out.params
        law = cls(c1, c2, tr)
        object.__setattr__(law, "fitted", _shift_fit(out, t, la))
        return law


@dataclass(unsafe_hash=True)  # immutable by _ShiftBase (Immutable), sealed in __post_init__
class Arrhenius(_ShiftBase):
    r"""The Arrhenius shift function (docs/model.md §7), usually above T_g + 100 K.

    .. math::

        \log_{10} a_T = \frac{E_a}{R \ln 10}\left(\frac{1}{T} - \frac{1}{T_\mathrm{ref}}\right)

    with T and T_ref in kelvin (converted from the °C given here, 0 °C = 273.15 K) and R
    = :data:`GAS_CONSTANT`.

    Parameters
    ----------
    activation_energy : float
        E_a in J/mol, > 0.
    t_ref : float
        Reference temperature in °C.

    Raises
    ------
    InvalidParameterError
        ``activation_energy`` not finite and > 0; ``t_ref`` not finite or ≤ −273.15 °C.
    """

    activation_energy: float
    t_ref: float
    #: How the law was fitted, if it came from :meth:`fit` (else None).
    fitted: ShiftFit | None = field(default=None, init=False, repr=False, compare=False)
    _kernel: _core.ShiftFunction = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        ea, t_ref = (
            real("activation_energy", self.activation_energy),
            real("t_ref", self.t_ref),
        )
        object.__setattr__(self, "activation_energy", ea)
        object.__setattr__(self, "t_ref", t_ref)
        object.__setattr__(self, "_kernel", _core.ShiftFunction.arrhenius(ea, t_ref))
        self._seal()

    def with_reference(self, t_ref: float) -> Arrhenius:
        """The same E_a referred to ``t_ref`` (°C)."""
        self._kernel.with_reference(real("t_ref", t_ref))
        return Arrhenius(self.activation_energy, float(t_ref))

    @classmethod
    def fit(
        cls, temperature: ArrayLike, log_at: ArrayLike, *, t_ref: float | None = None
    ) -> Arrhenius:
        """The Arrhenius law fitted to shift factors by least squares in log10 a_T.

        With T_ref fixed the law is linear in E_a: E_a = Σ x y / Σ x², x = (1/T − 1/T_ref)
        /(R ln 10) in kelvin, standard error √(s²/Σx²), s² = SSE/(n − 1). The result's
        ``.fitted`` (:class:`ShiftFit`) holds E_a (J/mol), its standard error and the residuals.

        Parameters
        ----------
        temperature, log_at, t_ref
            As :meth:`WLF.fit` (at least 2 temperatures other than T_ref).

        Raises
        ------
        InvalidDataError, InsufficientDataError, InvalidParameterError
            As :meth:`WLF.fit`.
        ConvergenceError
            E_a ≤ 0 (log10 a_T not falling with T).
        """
        t, la, tr = _fit_data(temperature, log_at, t_ref)
        out = _core.fit_arrhenius(t, la, tr)
        (e_a,) = out.params
        law = cls(e_a, tr)
        object.__setattr__(law, "fitted", _shift_fit(out, t, la))
        return law


class ShiftTable(_ShiftBase):
    """Tabulated shift factors log10 a_T(T), interpolated by monotone PCHIP (docs/model.md §7).

    Between the nodes the Fritsch–Carlson interpolant (SciPy's ``PchipInterpolator``) cannot
    overshoot: it is monotone wherever the tabulated log10 a_T is. Outside the table's
    temperature range ``log_at`` refuses.

    Parameters
    ----------
    temperature : array_like, shape (n,)
        Temperatures in °C, n ≥ 2, strictly increasing or strictly decreasing.
    log_at : array_like, shape (n,)
        log10 a_T at those temperatures (finite).

    Attributes
    ----------
    temperature, log10_at : ndarray of float64
        The table, in increasing temperature.

    Raises
    ------
    InvalidDataError
        Non-numeric, non-finite, duplicate or non-monotone temperatures (≤ −273.15 °C too),
        non-finite ``log_at``, lengths that differ.
    InsufficientDataError
        Fewer than two rows.
    """

    temperature: NDArray[np.float64]
    log10_at: NDArray[np.float64]

    def __init__(self, temperature: ArrayLike, log_at: ArrayLike) -> None:
        t = as_float_array("temperature", temperature, ndim=(1,))
        la = as_float_array("log_at", log_at, ndim=(1,))
        self._init(_core.ShiftFunction.table(t, la))

    def _init(self, kernel: _core.ShiftFunction) -> None:
        self._kernel = kernel
        _, p = kernel.parameters()
        n = len(p) // 2
        self.temperature = np.array(p[:n])
        self.log10_at = np.array(p[n:])
        self.temperature.flags.writeable = False
        self.log10_at.flags.writeable = False
        self._seal()

    @classmethod
    def _from_kernel(cls, kernel: _core.ShiftFunction) -> ShiftTable:
        obj = cls.__new__(cls)
        obj._init(kernel)
        return obj

    def _reconstruct(self) -> tuple[Any, tuple[Any, ...], dict[str, Any], dict[str, Any]]:
        return (ShiftTable, (self.temperature.copy(), self.log10_at.copy()), {}, {})

    def with_reference(self, t_ref: float) -> ShiftTable:
        """The table less log10 a_T(t_ref), so that a_T(t_ref) = 1; ``t_ref`` inside the table."""
        return ShiftTable._from_kernel(self._kernel.with_reference(real("t_ref", t_ref)))

    def __repr__(self) -> str:
        return (
            f"ShiftTable({self.temperature.size} rows, "
            f"{self.temperature[0]:g} … {self.temperature[-1]:g} °C)"
        )


Shift = WLF | Arrhenius | ShiftTable


def _restore_law(cls: type, args: tuple[Any, ...], fitted: Any) -> Any:
    """A WLF or Arrhenius law from a pickle written before the one scheme of ``_immutable``."""
    law = cls(*args)
    object.__setattr__(law, "fitted", fitted)
    return law


def as_shift(shift: Any) -> Shift | None:
    """``shift=`` as a shift function: None, a WLF, Arrhenius or ShiftTable, or a table given
    as a pair ``(T, log10_aT)`` of arrays or an array of shape (n, 2)."""
    if shift is None or isinstance(shift, WLF | Arrhenius | ShiftTable):
        return shift
    if isinstance(shift, tuple | list) and len(shift) == 2:
        return ShiftTable(shift[0], shift[1])
    if isinstance(shift, np.ndarray) and shift.ndim == 2 and shift.shape[1] == 2:
        return ShiftTable(shift[:, 0], shift[:, 1])
    raise InvalidParameterError(
        "shift must be None, a WLF, Arrhenius or ShiftTable, or a table (T, log10_aT) of two "
        f"arrays or an (n, 2) array; got {type(shift).__name__}"
    )
