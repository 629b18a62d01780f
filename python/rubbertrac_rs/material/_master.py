"""Viscoelastic master curves G′(ω, T), G″(ω, T) of a rubber compound (docs/model.md §7).

A master curve is known at a reference temperature T_ref (°C) over the angular frequency ω
(rad/s); a shift function a_T(T) carries it to other temperatures by time–temperature
superposition, G*(ω, T) = G*(ω a_T(T), T_ref). Moduli are **shear** moduli in Pa (tensile
data become shear by G = E/3, incompressible rubber). Evaluation runs in Rust, in parallel.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidDataError, InvalidParameterError
from rubbertrac_rs._immutable import Immutable
from rubbertrac_rs._readings import FrequencyUnit, ModulusKind
from rubbertrac_rs._validation import as_float_array, finite
from rubbertrac_rs.material import _fit
from rubbertrac_rs.material._fit import IsothermFit, PronyFit
from rubbertrac_rs.material._payne import Kraus
from rubbertrac_rs.material._shift import Shift, ShiftTable, as_points, as_shift

__all__ = ["MasterCurve", "MasterCurveValues"]

_QUANTITIES = ("storage", "loss", "modulus", "tan_delta", "loss_compliance")


@dataclass(frozen=True, eq=False)
class MasterCurveValues:
    """Everything :meth:`MasterCurve.evaluate` computes at broadcast (ω, T) points.

    Attributes
    ----------
    storage, loss : ndarray of float64
        G′ and G″ in Pa.
    modulus : ndarray of float64
        |G*| = √(G′² + G″²) in Pa.
    tan_delta : ndarray of float64
        tan δ = G″/G′.
    loss_compliance : ndarray of float64
        J″ = G″/|G*|² in 1/Pa (Eq. 6).

        Each of these is None when :meth:`MasterCurve.evaluate` was asked for other
        ``quantities`` only.
    extrapolated : ndarray of bool
        True where the reduced frequency ω a_T(T) lay outside a tabulated master curve and
        the value was extrapolated (only possible with ``extrapolate=True``); all False for a
        Prony series.
    """

    storage: NDArray[np.float64] | None
    loss: NDArray[np.float64] | None
    modulus: NDArray[np.float64] | None
    tan_delta: NDArray[np.float64] | None
    loss_compliance: NDArray[np.float64] | None
    extrapolated: NDArray[np.bool_]


def _quantity_names(quantities: Any) -> tuple[str, ...]:
    """``quantities`` as a tuple of known, distinct names, or an InvalidParameterError."""
    if isinstance(quantities, str):
        quantities = (quantities,)
    try:
        names = tuple(quantities)
    except TypeError:
        raise InvalidParameterError(
            f"quantities must be a sequence of names, got {quantities!r}"
        ) from None
    for q in names:
        if q not in _QUANTITIES:
            raise InvalidParameterError(
                f"quantities: unknown quantity {q!r}; expected some of {', '.join(_QUANTITIES)}"
            )
    if not names or len(set(names)) != len(names):
        raise InvalidParameterError(
            f"quantities must name at least one quantity, each once, got {quantities!r}"
        )
    return names


def _operand_index(
    e: InvalidDataError,
    shape: tuple[int, ...],
    w_shape: tuple[int, ...],
    t_shape: tuple[int, ...],
) -> InvalidDataError:
    """The kernel's error with its flat index into the broadcast points restated as the
    index of the offending operand (``omega`` or ``T``) and of the broadcast point."""
    msg = str(e)
    m = re.search(r"at index (\d+)", msg) or re.search(r"\(index (\d+)\)", msg)
    if m is None:
        return e
    point = np.unravel_index(int(m.group(1)), shape)
    operand = t_shape if msg.startswith("T") else w_shape
    lead = len(shape) - len(operand)
    own = tuple(0 if d == 1 else int(point[lead + k]) for k, d in enumerate(operand))
    where = (
        f"at index {own if len(own) != 1 else own[0]} of {'T' if msg.startswith('T') else 'omega'}"
    )
    pt = tuple(int(i) for i in point)
    text = f"{where} (point {pt} of the broadcast shape {shape})"
    if m.group(0).startswith("("):
        text = f"({text})"
    return type(e)(msg.replace(m.group(0), text))


def _flat(a: NDArray[np.float64], shape: tuple[int, ...]) -> NDArray[np.float64]:
    """``a`` as a 1-D contiguous operand of the kernel: as is, one value, or broadcast."""
    if a.shape == shape:
        return a.reshape(-1)
    if a.size == 1:
        return a.reshape(1)
    return np.ascontiguousarray(np.broadcast_to(a, shape)).reshape(-1)


class MasterCurve(Immutable):
    """A viscoelastic master curve G*(ω, T) = G*(ω a_T(T), T_ref) in shear (docs/model.md §7).

    Build it with :meth:`from_table` (measured G′, G″, interpolated in log–log) or
    :meth:`from_prony` (generalised Maxwell model), and evaluate it with :meth:`storage`,
    :meth:`loss`, :meth:`modulus`, :meth:`tan_delta`, :meth:`loss_compliance` or
    :meth:`evaluate` at ω in rad/s and T in °C, broadcasting like NumPy. Calling
    ``MasterCurve()`` directly raises ``TypeError`` (there is no curve without its data).

    Attributes
    ----------
    t_ref : float
        Reference temperature in °C.
    shift : WLF, Arrhenius, ShiftTable or None
        The shift function; None: the curve is known at T = t_ref only.
    kind : str
        ``"table"`` or ``"prony"``; :attr:`terms` gives a Prony curve's (G∞, g_i, τ_i) and
        :attr:`table` a tabulated curve's (ω, G′, G″).
    extrapolate : bool
        Whether a table curve continues beyond its measured range (always True for a Prony
        series, which is defined at every ω).
    omega_range : (float, float) or None
        The measured range of a table curve in rad/s at T_ref; None for a Prony series.
    payne : Kraus or None
        The strain-amplitude correction applied by :meth:`with_payne`, if any.
    strain_amplitude : float or None
        The amplitude (fraction) the curve is corrected to by :meth:`with_payne`; None for
        the curve as measured.
    fit : PronyFit, IsothermFit or None
        How the curve was fitted: :meth:`fit_prony` (the series and its error) or
        :meth:`from_isotherms` (the shifts and their mismatch); None otherwise.
    shift_factors : ShiftTable or None
        :meth:`from_isotherms` only: the isotherm temperatures and their log10 a_T
        (``.temperature``, ``.log10_at``); None otherwise.
    """

    t_ref: float
    shift: Shift | None
    kind: str
    extrapolate: bool
    omega_range: tuple[float, float] | None
    payne: Kraus | None
    strain_amplitude: float | None
    fit: PronyFit | IsothermFit | None
    shift_factors: ShiftTable | None
    _recipe: tuple[tuple[str, tuple[Any, ...]], ...]
    _kernel: _core.MasterCurveKernel

    def __init__(self) -> None:
        raise TypeError("use MasterCurve.from_table(...) or MasterCurve.from_prony(...)")

    @classmethod
    def _new(
        cls,
        kernel: _core.MasterCurveKernel,
        t_ref: float,
        shift: Shift | None,
        kind: str,
        ext: bool,
        recipe: tuple[tuple[str, tuple[Any, ...]], ...],
    ) -> MasterCurve:
        obj = cls.__new__(cls)
        obj._set(
            _kernel=kernel,
            _recipe=recipe,
            t_ref=t_ref,
            shift=shift,
            kind=kind,
            extrapolate=ext,
            omega_range=kernel.omega_range(),
            payne=None,
            strain_amplitude=None,
            fit=None,
            shift_factors=None,
        )
        obj._seal()
        return obj

    def _then(self, step: str, *args: Any) -> MasterCurve:
        """A copy of this curve with its kernel passed through ``with_<step>(*args)``; the
        step is recorded so that the curve can be rebuilt (pickled)."""
        kernel = getattr(self._kernel, f"with_{step}")(*args)
        out = MasterCurve._new(
            kernel,
            self.t_ref,
            self.shift,
            self.kind,
            self.extrapolate,
            (*self._recipe, (step, args)),
        )
        out._set(
            payne=self.payne,
            strain_amplitude=self.strain_amplitude,
            fit=self.fit,
            shift_factors=self.shift_factors,
        )
        return out

    @property
    def terms(self) -> tuple[float, NDArray[np.float64], NDArray[np.float64]] | None:
        """(G∞ in Pa, g_i in Pa, τ_i in s) of a Prony-series curve at T_ref; None for a table
        (read-only copies)."""
        base, args = self._recipe[0]
        if base != "prony":
            return None
        return float(args[0]), np.array(args[1]), np.array(args[2])

    @property
    def table(self) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]] | None:
        """(ω in rad/s, G′ in Pa, G″ in Pa) of a tabulated curve at T_ref, as interpolated
        (shear; for :meth:`from_isotherms` the merged, shifted points); None for a Prony
        series (copies)."""
        base, args = self._recipe[0]
        if base != "table":
            return None
        return np.array(args[0]), np.array(args[1]), np.array(args[2])

    def _reconstruct(self) -> tuple[Any, tuple[Any, ...], dict[str, Any], dict[str, Any]]:
        public = {
            k: getattr(self, k) for k in ("payne", "strain_amplitude", "fit", "shift_factors")
        }
        return (
            _rebuild,
            (self._recipe, self.t_ref, self.shift, self.kind, self.extrapolate),
            {},
            public,
        )

    @property
    def temperature_range(self) -> tuple[float, float] | None:
        """The temperatures (°C) at which the curve is declared valid (see
        :meth:`with_temperature_range`), or None: then only the shift's own domain limits T."""
        return self._kernel.temperature_range()

    def with_temperature_range(self, lo: float, hi: float) -> MasterCurve:
        """The same curve declared valid for ``lo`` ≤ T ≤ ``hi`` (°C) only.

        Every evaluation — and every friction or tread-deformation result built on the
        curve — then refuses a temperature outside the range (``InvalidDataError`` naming T
        and the range), as for a material's measured or trusted range; the shift's own domain
        (the WLF singularity, a table's ends) still applies inside it.

        Raises
        ------
        InvalidParameterError
            ``lo``, ``hi`` not finite.
        InvalidDataError
            ``lo`` ≥ ``hi``, or ``t_ref`` outside the range.
        """
        return self._then("temperature_range", finite("lo", lo), finite("hi", hi))

    def with_payne(self, payne: Kraus, amplitude: float) -> MasterCurve:
        """The same curve at the strain amplitude ``amplitude`` by a Payne-effect correction.

        G′ and G″ are multiplied at every (ω, T) by ``payne.storage_factor(amplitude)`` and
        ``payne.loss_factor(amplitude)`` (the model's amplitude dependence relative to its
        ``reference_amplitude``, taken as independent of frequency and temperature), inside
        the Rust kernel, so that everything built on the curve (friction, tread deformation)
        sees the corrected moduli. docs/model.md §3: G″ in Eq. 11 is to be taken at the excitation
        amplitude. Applying it again replaces the earlier correction.

        Parameters
        ----------
        payne : Kraus
            The amplitude model, e.g. from :meth:`Kraus.fit` of a strain sweep.
        amplitude : float
            Strain amplitude (fraction, 0.05 = 5 %), finite and ≥ 0.

        Returns
        -------
        MasterCurve
            A new curve; this one is unchanged.

        Raises
        ------
        InvalidParameterError
            ``payne`` not a :class:`Kraus`; ``amplitude`` not finite or < 0.
        """
        if not isinstance(payne, Kraus):
            raise InvalidParameterError(f"payne must be a Kraus model, got {payne!r}")
        try:
            a = float(amplitude)
        except (TypeError, ValueError):
            raise InvalidParameterError(
                f"amplitude must be a real number, got {amplitude!r}"
            ) from None
        if not (np.isfinite(a) and a >= 0.0):
            raise InvalidParameterError(f"amplitude must be finite and >= 0, got {amplitude!r}")
        out = self._then("scale", float(payne.storage_factor(a)), float(payne.loss_factor(a)))
        out._set(payne=payne, strain_amplitude=a)
        return out

    @classmethod
    def from_table(
        cls,
        frequency: ArrayLike,
        storage: ArrayLike,
        loss: ArrayLike,
        *,
        t_ref: float,
        unit: FrequencyUnit = "Hz",
        modulus: ModulusKind = "shear",
        shift: Any = None,
        extrapolate: bool = False,
    ) -> MasterCurve:
        """A master curve from a measured table of G′ and G″ (or E′ and E″) at ``t_ref``.

        Between the points, log G′ and log G″ are interpolated over log ω by monotone
        piecewise-cubic Hermite interpolation (PCHIP, Fritsch–Carlson; SciPy's
        ``PchipInterpolator`` in log–log): it passes through the points exactly and never
        overshoots between monotone neighbours. A reduced frequency ω a_T(T) outside the
        measured range is refused, unless ``extrapolate=True``: then each curve continues as
        the straight line in log–log with its end slope (a power law), and
        :meth:`evaluate` flags those points in ``.extrapolated``.

        Parameters
        ----------
        frequency : array_like, shape (n,)
            Frequencies, n ≥ 2, finite, > 0, strictly increasing or strictly decreasing; two
            frequencies equal to within a relative 1e-9 are a duplicate (refused: merge them).
        storage, loss : array_like, shape (n,)
            Storage and loss moduli in Pa, finite and > 0.
        t_ref : float
            Reference temperature of the table in °C.
        unit : {"Hz", "rad/s"}
            Unit of ``frequency``: ordinary frequency f (ω = 2π f) or angular frequency ω.
        modulus : {"shear", "tensile"}
            ``"tensile"``: the table holds E′, E″ and is converted to shear by G = E/3
            (incompressible rubber, ν = 1/2).
        shift : WLF, Arrhenius, ShiftTable, (T, log10_aT) or None
            The shift function, referred to ``t_ref`` (a law's own ``t_ref`` must equal it; a
            table must give log10 a_T(t_ref) = 0 within 1e-9). None: evaluation at
            T = t_ref only.
        extrapolate : bool
            Continue beyond the measured range (flagged) instead of refusing.

        Returns
        -------
        MasterCurve

        Raises
        ------
        InvalidDataError
            Empty, non-numeric, non-finite, ≤ 0, non-monotone or duplicate frequencies;
            moduli ≤ 0 or non-finite; lengths that differ; a shift not referred to ``t_ref``.
        InsufficientDataError
            Fewer than two points.
        InvalidParameterError
            Unknown ``unit`` or ``modulus``; ``t_ref`` not finite; ``extrapolate`` not a bool;
            ``shift`` of an unknown kind.
        """
        if not isinstance(extrapolate, bool | np.bool_):
            raise InvalidParameterError(f"extrapolate must be True or False, got {extrapolate!r}")
        tr = finite("t_ref", t_ref)
        s = as_shift(shift)
        g = _fit.shear_moduli(frequency, storage, loss, unit, modulus)  # ω in rad/s, E = 3G
        args = (g.frequency, g.storage, g.loss, bool(extrapolate), tr)
        kernel = _core.MasterCurveKernel.table(*args, None if s is None else s._kernel)
        return cls._new(kernel, tr, s, "table", bool(extrapolate), (("table", args),))

    @classmethod
    def from_prony(
        cls, g_inf: float, g_i: ArrayLike, tau_i: ArrayLike, *, t_ref: float, shift: Any = None
    ) -> MasterCurve:
        r"""A master curve from a Prony series (generalised Maxwell model, shear) at ``t_ref``.

        .. math::

            G'(\omega) = G_\infty + \sum_i g_i \frac{\omega^2\tau_i^2}{1 + \omega^2\tau_i^2},
            \qquad G''(\omega) = \sum_i g_i \frac{\omega\tau_i}{1 + \omega^2\tau_i^2}

        the Fourier transform of G(t) = G∞ + Σ g_i exp(−t/τ_i), evaluated at the reduced
        frequency ω a_T(T). G′ and G″ come from one relaxation spectrum, so they satisfy the
        Kramers–Kronig relations exactly.

        Parameters
        ----------
        g_inf : float
            Equilibrium (rubbery) modulus G∞ in Pa, ≥ 0.
        g_i : array_like, shape (m,)
            Moduli of the Maxwell terms in Pa, ≥ 0 (m may be 0: an elastic solid).
        tau_i : array_like, shape (m,)
            Relaxation times in s, > 0.
        t_ref : float
            Reference temperature in °C.
        shift : WLF, Arrhenius, ShiftTable, (T, log10_aT) or None
            As in :meth:`from_table`.

        Raises
        ------
        InvalidParameterError
            ``g_inf`` not finite or < 0; ``t_ref`` not finite; ``shift`` of an unknown kind.
        InvalidDataError
            ``g_i`` < 0 or ``tau_i`` ≤ 0 or non-finite, lengths that differ, all moduli 0;
            a shift not referred to ``t_ref``.
        """
        g0 = finite("g_inf", g_inf)
        tr = finite("t_ref", t_ref)
        s = as_shift(shift)
        g = as_float_array("g_i", g_i, ndim=(1,), allow_empty=True)
        tau = as_float_array("tau_i", tau_i, ndim=(1,), allow_empty=True)
        args = (g0, g, tau, tr)
        kernel = _core.MasterCurveKernel.prony(*args, None if s is None else s._kernel)
        return cls._new(kernel, tr, s, "prony", True, (("prony", args),))

    @classmethod
    def fit_prony(
        cls,
        frequency: Any,
        storage: ArrayLike | None = None,
        loss: ArrayLike | None = None,
        *,
        t_ref: float | None = None,
        unit: FrequencyUnit = "Hz",
        modulus: ModulusKind = "shear",
        shift: Any = None,
        terms_per_decade: float = 2.0,
        loss_weight: float = 1.0,
    ) -> MasterCurve:
        r"""A Prony series (generalised Maxwell model) fitted to a table by non-negative least
        squares; the fit and its error are in ``.fit`` (:class:`PronyFit`).

        The relaxation times are fixed, log-spaced from 1/ω_max to 1/ω_min of the data and
        one decade beyond each end (a Maxwell term shapes the moduli about a decade either
        side of ω = 1/τ), with ``terms_per_decade`` per decade (both ends included); G∞ ≥ 0
        and g_i ≥ 0 minimise

        .. math::

            \sum_k \left(\frac{G'_\mathrm{fit}(\omega_k)}{G'_k} - 1\right)^2
                  + w^2 \left(\frac{G''_\mathrm{fit}(\omega_k)}{G''_k} - 1\right)^2

        (relative errors, the first-order form of a fit in log G; w = ``loss_weight``, 1 by
        default: G′ and G″ weigh the same),
        solved by the Lawson–Hanson active-set NNLS in Rust. The points ω_k are the table's
        log–log interpolant (:meth:`from_table`) sampled log-uniformly at 20 per decade over
        its measured range, so every decade weighs the same however densely it was measured.
        Terms whose g_i comes out 0 are dropped (a sparse spectrum keeps few; a noisy one may
        keep all). G′ and G″ of the result are Kramers–Kronig consistent by construction; a
        table that is not (noise, a poor superposition) shows as the fit error (the shared
        pyvisco master curve: 18 % rms in G′, 13 % in G″, while each alone fits to 1–3 %;
        see ``loss_weight``).

        Parameters
        ----------
        frequency : array_like, shape (n,), or MasterCurve
            Frequencies as in :meth:`from_table`, or a table MasterCurve to fit (then
            ``storage``, ``loss``, ``unit``, ``modulus`` are not used, ``t_ref`` defaults to
            the curve's and ``shift`` to the curve's shift function).
        storage, loss : array_like, shape (n,)
            G′, G″ (or E′, E″ with ``modulus="tensile"``) in Pa, as in :meth:`from_table`
            (strictly monotone frequencies: merge duplicates first).
        t_ref : float
            Reference temperature in °C (required with arrays).
        unit : {"Hz", "rad/s"}
            Unit of ``frequency``.
        modulus : {"shear", "tensile"}
            ``"tensile"``: E = 3G (incompressible rubber).
        shift : WLF, Arrhenius, ShiftTable, (T, log10_aT) or None
            The shift function of the result, referred to ``t_ref``.
        terms_per_decade : float
            Candidate relaxation times per decade, in (0, 10]; default 2 (1 leaves a ripple of
            a few per cent in G″).
        loss_weight : float
            w ≥ 0, the weight of the G″ equations against the G′ ones. A measured table whose
            G′ and G″ are not Kramers–Kronig consistent (noise, a poor superposition) cannot
            be matched by any Prony series in both; w < 1 favours G′, w > 1 G″ (for friction,
            which rests on G″ and J″), w = 0 fits G′ alone.

        Returns
        -------
        MasterCurve
            A Prony curve (``kind == "prony"``) with ``.fit`` a :class:`PronyFit`.

        Raises
        ------
        InvalidDataError, InsufficientDataError, InvalidParameterError
            As :meth:`from_table` for the table; ``terms_per_decade`` not in (0, 10];
            ``loss_weight`` not finite and ≥ 0; a curve that is not a table; fewer than 3
            frequencies.
        """
        return _fit.fit_prony(
            cls,
            frequency,
            storage,
            loss,
            t_ref=t_ref,
            unit=unit,
            modulus=modulus,
            shift=shift,
            terms_per_decade=terms_per_decade,
            loss_weight=loss_weight,
        )

    @classmethod
    def from_isotherms(
        cls,
        frequency: ArrayLike,
        storage: ArrayLike,
        loss: ArrayLike,
        temperature: ArrayLike,
        *,
        t_ref: float,
        unit: FrequencyUnit = "Hz",
        modulus: ModulusKind = "shear",
        vertical: bool | str = False,
        shift_on: str = "storage",
        shift: Any = None,
        extrapolate: bool = False,
        temperature_tolerance: float | None = None,
        min_overlap: float | None = None,
        merge_decades: float | None = None,
    ) -> MasterCurve:
        """A master curve from raw isotherms (a temperature–frequency sweep), shifted by
        time–temperature superposition: G*(ω, T) = b_T G*(ω a_T, T_ref) (docs/model.md §7).

        Method (in Rust; ``rubbertrac_core::material::isotherms``):

        1. Points are grouped into isotherms by temperature (sorted temperatures closer than
           ``temperature_tolerance`` belong together); an isotherm's temperature is the mean
           of its points'.
        2. The isotherm nearest ``t_ref`` is the anchor; every other isotherm is shifted
           against its neighbour towards the anchor, outward: the shift δ (decades of ω)
           minimises the mean squared mismatch of log G′ (``shift_on="storage"``, default),
           log G″ or both over the overlap, each curve's points against the other's log–log
           PCHIP interpolant, both ways, with at least ``min_overlap`` decades of overlap (scan
           in 0.01-decade steps, then Brent). This is pairwise least-squares superposition
           (Ferry, *Viscoelastic Properties of Polymers*, 3rd ed. 1980, ch. 11; cf. the
           closed-form CFS criterion of Gergesova et al., J. Rheol. 55 (2011) 1). G′ is the
           usual choice: below T_g, G″ often carries a secondary relaxation that does not
           shift with the main one.
        3. ``vertical``: False/"none" (b_T = 1); "temperature": b_T = T/T_ref in kelvin
           (entropic elasticity at constant density, Ferry's Tρ/T_ref ρ_ref), applied before
           matching; "fit": δ then superposes log tan δ (which b_T does not change) and
           log b_T is the mean log mismatch of G′ and G″ at δ.
        4. The anchor-relative shifts are tabulated over the isotherm temperatures and
           referred to ``t_ref`` by PCHIP interpolation, so ``t_ref`` may lie between
           isotherms (never outside them).
        5. All points at their reduced frequencies (moduli divided by b_T) are sorted, and
           points of overlapping isotherms within ``merge_decades`` of a bin's first point are
           averaged (geometric means): the table is strictly increasing in ω and does not
           zigzag where isotherms overlap. It is then :meth:`from_table`.

        Parameters
        ----------
        frequency, storage, loss : array_like, shape (n,)
            The points of all isotherms, in any order of temperature; within an isotherm the
            frequencies strictly monotone (either direction) in the order given. Moduli in Pa
            (E′, E″ with ``modulus="tensile"``), finite and > 0.
        temperature : array_like, shape (n,)
            Temperature of each point in °C (as measured: a few tenths of a kelvin of drift
            within an isotherm are fine).
        t_ref : float
            Reference temperature in °C, within the isotherms' temperatures.
        unit : {"Hz", "rad/s"}
            Unit of ``frequency``.
        modulus : {"shear", "tensile"}
            ``"tensile"``: E = 3G (incompressible rubber).
        vertical : False, "none", "temperature" or "fit"
            Vertical shift, see 3.
        shift_on : {"storage", "loss", "both"}
            What the horizontal shift superposes, see 2 (ignored with ``vertical="fit"``).
        shift : WLF, Arrhenius, ShiftTable, (T, log10_aT) or None
            None: the horizontal shifts are fitted and the curve's shift function is the
            table of them (``.shift_factors``). Given (referred to ``t_ref``): the isotherms
            are shifted by it (no fit; the mismatch is still reported) and it is the curve's
            shift function.
        extrapolate : bool
            As :meth:`from_table`.
        temperature_tolerance : float, optional
            K, default 1.0.
        min_overlap : float, optional
            Decades, default 0.5.
        merge_decades : float, optional
            Decades ≥ 0, default 0.1 (below the 1/3-decade spacing of a standard sweep).

        Returns
        -------
        MasterCurve
            A table curve with ``.shift_factors`` (a :class:`ShiftTable` of the isotherm
            temperatures and log10 a_T) and ``.fit`` (an :class:`IsothermFit`).

        Raises
        ------
        InvalidDataError
            Lengths that differ, empty, non-finite or ≤ 0 frequencies or moduli, non-finite
            temperatures; non-monotone or duplicate frequencies within an isotherm; an
            isotherm spanning more than ``temperature_tolerance``; ``t_ref`` outside the
            isotherms; a ``shift`` not referred to ``t_ref``.
        InsufficientDataError
            A single isotherm; an isotherm of fewer than 3 points; isotherms too short for
            ``min_overlap``.
        InvalidParameterError
            Unknown ``unit``, ``modulus``, ``vertical`` or ``shift_on``; bad tolerances.
        """
        return _fit.from_isotherms(
            cls,
            frequency,
            storage,
            loss,
            temperature,
            t_ref=t_ref,
            unit=unit,
            modulus=modulus,
            vertical=vertical,
            shift_on=shift_on,
            shift=shift,
            extrapolate=extrapolate,
            temperature_tolerance=temperature_tolerance,
            min_overlap=min_overlap,
            merge_decades=merge_decades,
        )

    def _eval(
        self, omega: ArrayLike, T: ArrayLike, quantities: tuple[str, ...], flags: bool
    ) -> Any:
        w, t = as_points("omega", omega), as_points("T", T)
        try:
            shape = np.broadcast_shapes(w.shape, t.shape)
        except ValueError:
            raise InvalidDataError(
                f"omega of shape {w.shape} and T of shape {t.shape} do not broadcast together"
            ) from None
        if int(np.prod(shape)) == 0:
            return [np.empty(shape) for _ in quantities], np.zeros(shape, bool)
        # Outputs from numpy.empty: the kernel writes every element (no zeroing pass).
        n = int(np.prod(shape))
        out = [np.empty(n) for _ in quantities]
        ext = np.empty(n, dtype=bool)
        try:
            self._kernel.evaluate_into(_flat(w, shape), _flat(t, shape), list(quantities), out, ext)
        except InvalidDataError as e:
            if w.shape == shape and t.shape == shape:
                raise
            raise _operand_index(e, shape, w.shape, t.shape) from None
        return [v.reshape(shape) for v in out], ext.reshape(shape) if flags else None

    def _one(self, quantity: str, omega: ArrayLike, T: ArrayLike) -> Any:
        (v,), _ = self._eval(omega, T, (quantity,), False)
        return v[()]

    def storage(self, omega: ArrayLike, T: ArrayLike) -> Any:
        """Storage modulus G′(ω, T) = G′(ω a_T(T), T_ref) in Pa.

        Parameters
        ----------
        omega : array_like
            Angular frequency in rad/s, finite and > 0.
        T : array_like
            Temperature in °C; broadcast against ``omega`` like a NumPy ufunc.

        Returns
        -------
        float or ndarray of float64
            The broadcast shape of ``omega`` and ``T`` (a NumPy scalar for scalars).

        Raises
        ------
        InvalidDataError
            ``omega`` ≤ 0 or non-finite; ``T`` non-finite, at or below the WLF singularity,
            outside a shift table, or ≠ t_ref without a shift; shapes that do not broadcast;
            a reduced frequency outside a table curve without ``extrapolate=True``.
        """
        return self._one("storage", omega, T)

    def loss(self, omega: ArrayLike, T: ArrayLike) -> Any:
        """Loss modulus G″(ω, T) in Pa; arguments, domain and errors as :meth:`storage`."""
        return self._one("loss", omega, T)

    def modulus(self, omega: ArrayLike, T: ArrayLike) -> Any:
        """|G*(ω, T)| = √(G′² + G″²) in Pa; arguments, domain and errors as :meth:`storage`."""
        return self._one("modulus", omega, T)

    def tan_delta(self, omega: ArrayLike, T: ArrayLike) -> Any:
        """Loss factor tan δ = G″/G′ (dimensionless); as :meth:`storage`."""
        return self._one("tan_delta", omega, T)

    def loss_compliance(self, omega: ArrayLike, T: ArrayLike) -> Any:
        """Loss compliance J″ = G″/|G*|² in 1/Pa (Eq. 6), the quantity of the hysteresis
        friction; arguments, domain and errors as :meth:`storage`."""
        return self._one("loss_compliance", omega, T)

    def evaluate(
        self, omega: ArrayLike, T: ArrayLike, *, quantities: Sequence[str] | None = None
    ) -> MasterCurveValues:
        """G′, G″, |G*|, tan δ and J″ (Eq. 6) in one pass, with the extrapolation flags.

        Arguments and errors as :meth:`storage`; the fields are arrays of the broadcast shape.
        ``quantities`` names the fields to compute (any of ``"storage"``, ``"loss"``,
        ``"modulus"``, ``"tan_delta"``, ``"loss_compliance"``; default all five); the others
        are None. The moduli are computed once per point whatever is asked; asking for fewer
        saves the memory and the time of writing the rest (at 10⁷ points each field is 80 MB).
        """
        names = _QUANTITIES if quantities is None else _quantity_names(quantities)
        values, ext = self._eval(omega, T, names, True)
        got = dict(zip(names, values, strict=True))
        return MasterCurveValues(
            got.get("storage"),
            got.get("loss"),
            got.get("modulus"),
            got.get("tan_delta"),
            got.get("loss_compliance"),
            ext,
        )

    def __repr__(self) -> str:
        rng = ""
        if self.omega_range is not None:
            rng = f", omega {self.omega_range[0]:.3g} … {self.omega_range[1]:.3g} rad/s"
        return f"MasterCurve({self.kind}, t_ref={self.t_ref:g} °C{rng}, shift={self.shift!r})"


def _rebuild(
    recipe: tuple[tuple[str, tuple[Any, ...]], ...],
    t_ref: float,
    shift: Shift | None,
    kind: str,
    ext: bool,
    public: dict[str, Any] | None = None,
) -> MasterCurve:
    """A curve from its recipe (the constructor's arguments and the later steps): unpickling.
    ``public`` is the state of pickles written before the one scheme of ``_immutable``."""
    (base, args), *steps = recipe
    make: Any = _core.MasterCurveKernel.table if base == "table" else _core.MasterCurveKernel.prony
    kernel = make(*args, None if shift is None else shift._kernel)
    for step, a in steps:
        kernel = getattr(kernel, f"with_{step}")(*a)
    curve = MasterCurve._new(kernel, t_ref, shift, kind, ext, recipe)
    curve._set(**(public or {}))
    return curve
