"""Kinetic friction μ_k = μ_hys + μ_adh of a compound on a track (docs/model.md §3–4,
Eqs. 10–17)."""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidDataError, InvalidParameterError
from rubbertrac_rs._immutable import Immutable
from rubbertrac_rs._readings import (
    DEFAULT_HYSTERESIS_PREFACTOR,
    DEFAULT_SPECTRUM_LENGTH,
    TIRE_MIN_SLIDING_VELOCITY,
    TIRE_PRESSURE_DECADES,
)
from rubbertrac_rs._validation import as_float_array, broadcast, finite, positive, real
from rubbertrac_rs._warnings import DescriptorWarning
from rubbertrac_rs.contact._gw import HeightDistribution
from rubbertrac_rs.friction._thermal import FlashTemperature
from rubbertrac_rs.material._master import MasterCurve
from rubbertrac_rs.surface._track import Track

if TYPE_CHECKING:
    from rubbertrac_rs.tire._general import GeneralBrushTire

__all__ = [
    "FootprintRegions",
    "FrictionModel",
    "FrictionResult",
    "LoadExponent",
]

_FLOAT_FIELDS = (
    "mu",
    "mu_hys",
    "mu_adh",
    "gap",
    "summit_gap",
    "penetration",
    "lambda_min",
    "omega_min",
    "omega_max",
    "contact_area",
    "hysteresis_integral",
    "tau_s",
    "contact_temperature",
    "temperature_rise",
)
_BOOL_FIELDS = ("confined", "solved", "extrapolated")


@dataclass(frozen=True, eq=False)
class FrictionResult:
    """Every quantity of the friction chain at broadcast (σ0, v, T) points (Eqs. 10–17).

    All fields have the broadcast shape of the inputs (NumPy scalars for scalar inputs). With
    frictional heating (``FrictionModel(..., thermal=FlashTemperature())``, docs/model.md §8)
    every field is evaluated at the contact temperature ``contact_temperature``.

    Attributes
    ----------
    mu : ndarray
        μ_k = μ_hys + μ_adh (Eq. 10).
    mu_hys : ndarray
        Hysteresis friction (Eq. 11 as docs/model.md §4 reduces it): c_H <δ> K/(σ0 ℓ²), ℓ the
        spectrum length (default ξ⊥).
    mu_adh : ndarray
        Adhesion friction (Eq. 16): (τ_s/σ0)(A_c/A_0).
    gap : ndarray
        Normalised gap t = d/σ of the height distribution (t = s t_s + z_0/σ).
    summit_gap : ndarray
        t_s of the summit distribution in its own normalisation, from Eq. 13.
    penetration : ndarray
        <δ> = b σ F_1(t) in metres (Eq. 12).
    lambda_min : ndarray
        Minimum coupling length λ_min in metres (Eq. 15); ξ∥ where ``confined``.
    omega_min, omega_max : ndarray
        The excitation window 2π v/ξ∥ and 2π v/λ_min in rad/s.
    contact_area : ndarray
        A_c/A_0 (Eq. 17).
    hysteresis_integral : ndarray
        K = ∫ f S(f) G″(2π v f) df over [1/ξ∥, 1/λ_min] in Pa·m (Eq. 11).
    tau_s : ndarray
        The shear strength τ_s used, Pa.
    contact_temperature : ndarray
        T_c in °C, the temperature at which the chain is evaluated: the input temperature
        without heating, T_bulk + ΔT with it (docs/model.md §8). NaN where not ``solved``.
    temperature_rise : ndarray
        ΔT = T_c − T_bulk in K, the maximum (trailing-edge) flash temperature rise of the
        contact; 0 without heating. NaN where not ``solved``.
    confined : ndarray of bool
        Eq. 15 has no root below ξ∥: the contact is confined to the largest scale; λ_min = ξ∥,
        the excitation window is empty (μ_hys = 0) and A_c/A_0 is Eq. 17 at λ_min = ξ∥.
    solved : ndarray of bool
        False where the chain has no solution (no root of Eq. 15 down to 10⁻¹² ξ∥, or no
        height of φ above the gap: F_0(t) = 0); there λ_min, ω_max, A_c/A_0 and μ are NaN.
        Also False, with every number NaN, where Eq. 17 gives A_c/A_0 ≥ 1 (full contact, far
        below the heights: outside the partial-contact model; e.g. 10⁸ Pa on the paper's
        asphalt).
    extrapolated : ndarray of bool
        The excitation window [ω_min, ω_max], reduced to T_ref (ω a_T), leaves a tabulated
        master curve built with ``extrapolate=True`` (its moduli there are the end-slope
        continuation); always False for a Prony series.
    """

    mu: Any
    mu_hys: Any
    mu_adh: Any
    gap: Any
    summit_gap: Any
    penetration: Any
    lambda_min: Any
    omega_min: Any
    omega_max: Any
    contact_area: Any
    hysteresis_integral: Any
    tau_s: Any
    contact_temperature: Any
    temperature_rise: Any
    confined: Any
    solved: Any
    extrapolated: Any

    @property
    def excitation_decades(self) -> Any:
        """log10(ω_max/ω_min) = log10(ξ∥/λ_min): the width of the excitation window."""
        return np.log10(self.omega_max / self.omega_min)


@dataclass(frozen=True, eq=False)
class LoadExponent:
    """μ_k(σ0) ≈ μ_0 (σ0/p_m)^(−n) fitted over a pressure range (docs/model.md §4, Sect. 4).

    Attributes
    ----------
    mu_0 : float
        μ at σ0 = p_m.
    n : float
        Load exponent (> 0 when μ falls with pressure).
    reference_pressure : float
        p_m in Pa.
    mu_0_stderr, n_stderr : float
        Standard errors of the least-squares fit of ln μ over ln(σ0/p_m).
    pressures, mu : ndarray
        The pressures (Pa) and the μ_k the fit used.
    rms_log_residual : float
        rms of ln μ − ln(μ_0 (σ0/p_m)^(−n)): how well a power law describes μ_k(σ0).
    """

    mu_0: float
    n: float
    reference_pressure: float
    mu_0_stderr: float
    n_stderr: float
    pressures: NDArray[np.float64]
    mu: NDArray[np.float64]
    rms_log_residual: float


@dataclass(frozen=True, eq=False)
class FootprintRegions:
    """The deformation and sliding regions of a tire footprint (Sect. 3, Fig. 6).

    Attributes
    ----------
    deformation, sliding : FrictionResult
        The chain at the deformation-region (default 0.01 m/s) and sliding-region (1 m/s)
        velocities, same pressure and temperature.
    deformation_decades, sliding_decades : float
        Width of each excitation window, log10(ω_max/ω_min) (paper: about 5 and 4 at 0.3 MPa).
    hysteresis_ratio : float
        μ_hys(sliding)/μ_hys(deformation) (paper: about 3).
    """

    deformation: FrictionResult
    sliding: FrictionResult
    deformation_decades: float
    sliding_decades: float
    hysteresis_ratio: float


def _as_track(track: Any) -> Track:
    if not isinstance(track, Track):
        raise InvalidParameterError(f"track must be a Track, got {type(track).__name__}")
    for name in ("D", "xi_perp", "xi_par", "sigma"):
        v = getattr(track, name, None)
        if not isinstance(v, float) or not math.isfinite(v):
            raise InvalidParameterError(
                f"track.{name} must be a finite number (a track without descriptors?), got {v!r}"
            )
    return track


class FrictionModel(Immutable):
    r"""μ_hys, μ_adh and μ_k of a compound on a track over load, speed and temperature.

    The chain of docs/model.md §3–4 (Heinrich & Klüppel 2008, Eqs. 10–17), per point
    (σ0, v, T):

    1. ω_min = 2π v/ξ∥; Eq. 13, σ0 = 0.53 (ξ⊥/ξ∥) |G*(ω_min)| σ_s^(3/2) F^s_{3/2}(t_s), solved
       for the summit gap t_s by monotone root finding; t = s t_s + z_0/σ;
    2. <δ> = b σ F_1(t) (Eq. 12);
    3. λ_min from Eq. 15 by bracketed root finding in ln λ on (10⁻¹² ξ∥, ξ∥]; no root below
       ξ∥ → ``confined``;
    4. A_c/A_0 from Eq. 17;
    5. μ_hys = c_H <δ> K/(σ0 ℓ²), K = ∫_{1/ξ∥}^{1/λ_min} f S(f) G″(2π v f, T) df with the
       Eq. 9 spectrum S(f) = k (f/f_min)^(2D−7), k = (3 − D) ξ⊥² ξ∥, by adaptive quadrature in
       ln f to 1e-11 relative;
    6. μ_adh = (τ_s/σ0)(A_c/A_0) (Eq. 16), μ_k = μ_hys + μ_adh (Eq. 10).

    **Readings** (docs/model.md; all in ``rubbertrac_rs.READINGS`` /
    ``rust/rubbertrac-core/src/readings.rs``): σ_s = s σ/ξ⊥; φ_s is the affine image of φ
    (t = s t_s + z_0/σ); Eq. 15's constant is 0.09 and Eq. 17's is 808 (no lost constants:
    the lost glyphs are σ_s and ξ); S(ω) in Eq. 11 is the spectrum of the height in units of a
    length ℓ, ``spectrum_length`` = ``"xi_perp"`` (ℓ = ξ⊥, default), ``"xi_par"`` or
    ``"sigma"``; the prefactor c_H is ``"pi"`` (c_H = π, default) or ``"printed"`` (1/(4π),
    the printed 1/(2(2π)²) with S(ω) = S(f)/(2π v ℓ²)), or a number. The track should carry
    the spectrum-consistent (Eq. 9) descriptors, as :meth:`Track.from_scan` gives by
    default: Eq. 11 integrates the Eq. 9 spectrum of the descriptors, and Eq. 8 descriptors
    overstate it (about 19× at 1 mm on the paper's blunt asphalt).

    Parameters
    ----------
    track : Track
        D, ξ⊥, ξ∥, σ, φ (its height samples, or Gaussian), s and z_0.
    material : MasterCurve
        The compound: |G*| and G″ at (ω, T) (shear, Pa).
    tau_s : float, (velocities, values) or callable
        Interfacial shear strength τ_s in Pa (≥ 0): a constant; a table (velocities in m/s,
        > 0, strictly increasing; values > 0; interpolated by PCHIP in log–log and refused
        outside); or a callable of the velocity array (m/s) returning τ_s per velocity,
        sampled in Python at the distinct velocities of each call.
    b : float
        Penetration factor of Eq. 12, > 0 (a calibration constant).
    hysteresis_prefactor : {"pi", "printed"} or float
        c_H, by name or by value (> 0).
    spectrum_length : {"xi_perp", "xi_par", "sigma"}
        ℓ of Eq. 11 **[reading]**: ξ⊥ (default), ξ∥ or the track's rms height σ.
    thermal : FlashTemperature, optional
        Frictional heating (docs/model.md §8), off by default. With it, the ``temperature``
        of :meth:`evaluate` (and of :meth:`tire`) is the bulk temperature T_bulk and every
        field is evaluated at the contact temperature T_c = T_bulk + ΔT(μ_k(σ0, v, T_c)),
        solved per point.

    Examples
    --------
    >>> import numpy as np, rubbertrac_rs as rt
    >>> tau = np.logspace(-9, -2, 15)
    >>> g = 3e6 * tau ** -0.25 / np.sum(tau ** -0.25) * 15
    >>> sbr = rt.MasterCurve.from_prony(1e6, g, tau, t_ref=20.0, shift=rt.WLF(8.86, 101.6, 20.0))
    >>> asphalt = rt.Track(2.22, 0.78e-3, 14.3e-3, model="eq9")  # the blunt asphalt, Eq. 9 set
    >>> model = rt.FrictionModel(asphalt, sbr, tau_s=1e6)
    >>> r = model.evaluate(3e5, [0.01, 1.0], 20.0)
    >>> bool(np.all(r.mu > 0)), r.mu.shape
    (True, (2,))
    """

    track: Track
    material: MasterCurve
    tau_s: Any
    b: float
    hysteresis_prefactor: str | float
    spectrum_length: str
    thermal: FlashTemperature | None
    distribution: HeightDistribution
    _kernel: _core.FrictionKernel
    _tau_callable: Callable[[NDArray[np.float64]], Any] | None

    def __init__(
        self,
        track: Track,
        material: MasterCurve,
        *,
        tau_s: Any,
        b: float = 1.0,
        hysteresis_prefactor: str | float = DEFAULT_HYSTERESIS_PREFACTOR,
        spectrum_length: Literal["xi_perp", "xi_par", "sigma"] = DEFAULT_SPECTRUM_LENGTH,
        thermal: FlashTemperature | None = None,
    ) -> None:
        tr = _as_track(track)
        if thermal is not None and not isinstance(thermal, FlashTemperature):
            raise InvalidParameterError(
                f"thermal must be a FlashTemperature or None, got {type(thermal).__name__}"
            )
        if not isinstance(spectrum_length, str):
            raise InvalidParameterError(
                f"spectrum_length must be 'xi_perp', 'xi_par' or 'sigma', got {spectrum_length!r}"
            )
        if not isinstance(material, MasterCurve):
            raise InvalidParameterError(
                f"material must be a MasterCurve, got {type(material).__name__}"
            )
        bb = positive("b", b)
        name: str | None = hysteresis_prefactor if isinstance(hysteresis_prefactor, str) else None
        prefactor = name if name is not None else real("hysteresis_prefactor", hysteresis_prefactor)
        self._tau_callable = None
        if callable(tau_s):
            law = _core.ShearStrengthLaw.per_point()
            self._tau_callable = tau_s
        elif isinstance(tau_s, tuple | list) and len(tau_s) == 2:
            law = _core.ShearStrengthLaw.table(
                as_float_array("tau_s velocities", tau_s[0], ndim=(1,)),
                as_float_array("tau_s values", tau_s[1], ndim=(1,)),
            )
        else:
            law = _core.ShearStrengthLaw.constant(real("tau_s", tau_s))
        if tr.descriptor_model == "eq8":
            warnings.warn(
                "FrictionModel: the track carries Eq. 8 (corner-fit) descriptors "
                f"(D = {tr.D:.4g}, ξ⊥ = {tr.xi_perp:.4g} m, ξ∥ = {tr.xi_par:.4g} m); Eqs. 11–17 "
                "consume the spectrum, which Eq. 8 descriptors overstate (μ_hys several-fold, "
                "excitation windows ~2 decades narrow). Use Track.from_scan (Eq. 9 by default) "
                'or Track(..., model="eq9") with spectrum-consistent descriptors '
                "(docs/model.md §1)",
                DescriptorWarning,
                stacklevel=2,
            )
        dist = HeightDistribution.from_track(tr)
        params = (
            tr.D,
            tr.xi_perp,
            tr.xi_par,
            tr.sigma,
            tr.summit_scale,
            tr.summit_shift,
        )
        self._kernel = _core.FrictionKernel(
            params,
            dist._kernel,
            material._kernel,
            law,
            bb,
            prefactor,
            spectrum_length,
            None if thermal is None else thermal._kernel,
        )
        self.spectrum_length = spectrum_length
        self.thermal = thermal
        self.track, self.material, self.tau_s, self.b = tr, material, tau_s, bb
        self.hysteresis_prefactor = hysteresis_prefactor if name is None else name
        self.distribution = dist
        self._seal()

    def _reconstruct(self) -> tuple[Any, tuple[Any, ...], dict[str, Any], dict[str, Any]]:
        kwargs = {
            "tau_s": self.tau_s,
            "b": self.b,
            "hysteresis_prefactor": self.hysteresis_prefactor,
            "spectrum_length": self.spectrum_length,
            "thermal": self.thermal,
        }
        return (_rebuild_model, (self.track, self.material), kwargs, {})

    def evaluate(self, pressure: ArrayLike, velocity: ArrayLike, temperature: ArrayLike) -> Any:
        """The friction chain at broadcast points (NumPy broadcasting rules).

        Parameters
        ----------
        pressure : array_like
            Nominal pressure σ0 in Pa, finite and > 0.
        velocity : array_like
            Sliding velocity v in m/s, finite and > 0.
        temperature : array_like
            Temperature T in °C, inside the material's shift domain; with ``thermal`` the
            bulk temperature T_bulk, from which the contact temperature is solved.

        Returns
        -------
        FrictionResult
            Every field with the broadcast shape.

        Raises
        ------
        InvalidDataError
            Non-positive or non-finite pressure or velocity, a temperature outside the
            material's domain, shapes that do not broadcast, a velocity outside a τ_s table, a
            callable τ_s returning negative or non-finite values, an excitation window reaching
            outside a tabulated master curve built without ``extrapolate=True``.
        ConvergenceError
            With ``thermal``: the contact temperature of a point (named in the message) would
            leave the material's valid temperatures or rise more than 300 K, or its fixed point
            did not converge.
        """
        named = (("pressure", pressure), ("velocity", velocity), ("temperature", temperature))
        arrays, shape = broadcast(named)
        size = math.prod(shape)
        if size == 0:
            # nothing to compute, but the other operands are still checked
            for (name, _), a in zip(named[:2], arrays[:2], strict=True):
                if a.size and not np.all(np.isfinite(a) & (a > 0)):
                    raise InvalidDataError(f"{name}: values must be finite and > 0")
            if arrays[2].size and not np.all(np.isfinite(arrays[2])):
                raise InvalidDataError("temperature: values must be finite")
            empty = {f: np.empty(shape) for f in _FLOAT_FIELDS}
            empty |= {f: np.zeros(shape, bool) for f in _BOOL_FIELDS}
            return FrictionResult(**empty)
        flat = [
            a.reshape(1)
            if a.size == 1
            else np.ascontiguousarray(np.broadcast_to(a, shape)).reshape(-1)
            for a in arrays
        ]
        tau_points = None
        if self._tau_callable is not None:
            tau_points = self._sample_tau(flat[1])
        # full contact (A_c/A_0 >= 1, outside Eq. 17) comes back unsolved from the core
        out = self._kernel.evaluate(flat[0], flat[1], flat[2], tau_points)
        fields = {k: np.asarray(v).reshape(shape)[()] for k, v in out.items()}
        return FrictionResult(**fields)

    def _sample_tau(self, v: NDArray[np.float64]) -> NDArray[np.float64]:
        assert self._tau_callable is not None
        bad = ~(np.isfinite(v) & (v > 0))
        if bad.any():
            i = int(np.argmax(bad))
            raise InvalidDataError(f"velocity: value {v[i]} at index {i}; must be finite and > 0")
        unique, inverse = np.unique(v, return_inverse=True)
        try:
            raw = np.asarray(self._tau_callable(unique))
        except Exception as e:  # noqa: BLE001 - reported with the callable's own message
            raise InvalidDataError(f"tau_s: the callable failed on the velocities: {e}") from e
        if raw.dtype.kind not in "fiu":
            raise InvalidDataError(
                f"tau_s: the callable returned an array of dtype {raw.dtype}; expected real "
                "numbers (Pa)"
            )
        vals = raw.astype(np.float64)
        if vals.shape == ():
            vals = np.full(unique.shape, float(vals))
        if vals.shape != unique.shape:
            raise InvalidDataError(
                f"tau_s: the callable returned shape {vals.shape} for {unique.size} velocities"
            )
        if not np.all(np.isfinite(vals) & (vals >= 0)):
            i = int(np.argmax(~(np.isfinite(vals) & (vals >= 0))))
            raise InvalidDataError(
                f"tau_s: the callable returned {vals[i]} at v = {unique[i]} m/s; "
                "τ_s must be finite and >= 0 (Pa)"
            )
        return np.ascontiguousarray(vals[inverse])

    def load_exponent(
        self,
        pressures: ArrayLike,
        velocity: float,
        temperature: float,
        *,
        reference_pressure: float | None = None,
    ) -> LoadExponent:
        """Fit μ_k(σ0) = μ_0 (σ0/p_m)^(−n) over ``pressures`` (docs/model.md §4, for Sect. 4).

        A least-squares line of ln μ_k over ln(σ0/p_m) at one velocity and temperature.

        Parameters
        ----------
        pressures : array_like, shape (m,)
            At least 3 distinct pressures in Pa (> 0).
        velocity : float
            Sliding velocity, m/s.
        temperature : float
            °C.
        reference_pressure : float, optional
            p_m in Pa (the brush model's peak pressure); default the largest pressure.

        Returns
        -------
        LoadExponent

        Raises
        ------
        InvalidDataError
            Fewer than 3 distinct pressures, or pressures ≤ 0 / non-finite; points without a
            solution.
        """
        p = as_float_array("pressures", pressures, ndim=(1,))
        v = positive("velocity", velocity)
        t = finite("temperature", temperature)
        r = self.evaluate(p, v, t)
        if not np.all(r.solved):
            raise InvalidDataError("pressures: the chain has no solution at some pressures")
        pm = (
            float(np.max(p))
            if reference_pressure is None
            else positive("reference_pressure", reference_pressure)
        )
        f = _core.load_exponent_fit(p, np.ascontiguousarray(r.mu, dtype=np.float64), pm)
        return LoadExponent(
            mu_0=f.mu_0,
            n=f.n,
            reference_pressure=pm,
            mu_0_stderr=f.mu_0_stderr,
            n_stderr=f.n_stderr,
            pressures=p,
            mu=np.asarray(r.mu),
            rms_log_residual=f.rms_log_residual,
        )

    def tire(
        self,
        load: float,
        contact_length: float,
        width: float,
        kx: float,
        *,
        mu_s: float,
        vehicle_speed: float,
        temperature: float,
        min_velocity: float = TIRE_MIN_SLIDING_VELOCITY,
        pressure_decades: float = TIRE_PRESSURE_DECADES,
    ) -> GeneralBrushTire:
        """A brush tire (Sect. 4) whose local friction is this model's μ_k(σ0, v_s, T).

        The hand-over of docs/model.md §6 "beyond the paper": the tire's pressure p(x) and
        the sliding velocity v_s = S v_x of each slip go into :meth:`evaluate` at
        ``temperature`` (with this model's thermal model, if any: then ``temperature`` is
        the bulk tread temperature), so μ–slip curves come from the compound and the track
        and depend on the vehicle speed (the paper's Fig. 2). The law is sampled once per
        call of the tire, vectorised (:class:`GeneralBrushTire`).

        **[readings]** (``rubbertrac_rs/_readings.py`` and the core's ``readings.rs``, shown in
        ``rt.READINGS``):

        * *static law* (``tire_static_law``, the core's ``StaticLaw``): the stick limit is the
          paper's μ_s (p/p_m)^(−n_s), n_s ≥ 0 the load exponent of μ_k at the slip's sliding
          velocity over the top decade of pressure:
          a stick zone starts at the leading edge, so μ(S) starts with the slope C_s/F_z
          (the tread stiffness alone) and moves continuously with S;
        * *low-pressure rule* (``TIRE_LOW_PRESSURE_RULE = "constant"``): near the patch
          edges p → 0, where the contact mechanics has no useful answer (no height of φ
          above the gap, or a contact confined to the largest scale). Below the lowest
          pressure node from which the chain holds up to p_m (at each slip's sliding
          velocity) μ_k is continued at its value there, so the sliding stress μ_k p stays
          positive; the nodes start at p_m·10^(−pressure_decades), below which μ_k is
          continued at the value of the lowest node (a flat node at
          p_m·``TIRE_FLOOR_PRESSURE_RATIO``);
        * *velocity floor*: v_s below ``min_velocity`` (m/s; at S → 0 the slip velocity
          vanishes, where Eq. 11 has no excitation) is taken at ``min_velocity``.

        μ_k is sampled at ``TIRE_VELOCITY_NODES_PER_DECADE`` (64) sliding velocities per
        decade and interpolated linearly in (ln v, ln μ) between them when a call holds more
        slips than that (μ(S) within ~1e-5 of sampling every slip, measured).

        The continuation concerns only the patch ends; the tire is refused when the chain
        does not hold down to p_m·``TIRE_MIN_HOLDING_RATIO`` (p_m/10).

        Parameters
        ----------
        load, contact_length, width, kx : float
            F_z (N), l (m), w (m), k_x (N/m³), as :class:`BrushTire`.
        mu_s : float
            Static coefficient at p_m, > 0.
        vehicle_speed : float
            v_x in m/s, > 0.
        temperature : float
            °C, admissible for the compound (the bulk temperature with a thermal model).
        min_velocity : float
            Floor of the sliding velocity passed to the model, m/s, > 0.
        pressure_decades : float
            Decades below p_m sampled, in (0, 6].

        Returns
        -------
        GeneralBrushTire

        Raises
        ------
        InvalidParameterError
            A parameter outside its domain.
        InvalidDataError
            The friction model does not hold down to p_m/10 at the vehicle speed or the
            velocity floor (the message says what to change).
        """
        from rubbertrac_rs.tire._general import GeneralBrushTire

        vmin = positive("min_velocity", min_velocity)
        t = finite("temperature", temperature)
        vx = positive("vehicle_speed", vehicle_speed)
        pm = _core.TireGeometry(load, contact_length, width, kx).peak_pressure  # Eq. 25
        # the floor node, then p_m·10^(−decades..0) (the core's hand-over grid)
        grid = _core.handover_pressures(pm, real("pressure_decades", pressure_decades))

        def sample(pp: NDArray[np.float64], vv: NDArray[np.float64]) -> NDArray[np.float64]:
            r = self.evaluate(pp, vv, t)
            mu = np.array(r.mu, dtype=np.float64, ndmin=2)
            ok = np.array(np.asarray(r.solved) & ~np.asarray(r.confined) & (mu > 0), ndmin=2)
            # the low-pressure rule (readings.rs TIRE_LOW_PRESSURE_RULE)
            return _core.continue_low_pressures(
                mu, np.ascontiguousarray(ok), np.ascontiguousarray(pp[0]), vv[:, 0].copy(), t, pm
            )

        def law(p: NDArray[np.float64], v: NDArray[np.float64]) -> NDArray[np.float64]:
            # column 0 is the floor node: the rule's constant continuation below the grid
            pp = np.array(p, ndmin=2)[:, 1:]
            vv = np.maximum(np.array(v, ndmin=2)[:, 1:], vmin)
            rows = np.ascontiguousarray(vv[:, 0])
            uniform = np.all(vv == rows[:, None]) and np.all(pp == pp[0])
            nodes = _core.velocity_nodes(rows) if uniform else None
            if nodes is None:
                out = sample(pp, vv)
            else:
                # one row per velocity node, ln μ interpolated linearly in ln v in between
                shape = (nodes.size, pp.shape[1])
                table = sample(
                    np.broadcast_to(pp[0], shape), np.broadcast_to(nodes[:, None], shape)
                )
                out = _core.interpolate_in_velocity(nodes, table, rows)
            return np.concatenate([out[:, :1], out], axis=1)

        # fail early, at construction, at both ends of the velocity range
        vs = np.array([vmin, max(vx, vmin)])
        law(np.broadcast_to(grid, (2, grid.size)), np.broadcast_to(vs[:, None], (2, grid.size)))
        return GeneralBrushTire(
            load,
            contact_length,
            width,
            kx,
            mu=law,
            mu_s=mu_s,
            vehicle_speed=vehicle_speed,
            pressure_grid=grid,
        )

    def footprint_regions(
        self,
        temperature: float,
        *,
        pressure: float = 3e5,
        deformation_velocity: float = 0.01,
        sliding_velocity: float = 1.0,
    ) -> FootprintRegions:
        """The deformation and sliding regions of a tire footprint (Sect. 3, Fig. 6).

        The same compound and track at the deformation-region velocity (~0.01 m/s) and the
        sliding-region velocity (~1 m/s), with the excitation windows [ω_min, ω_max] of each.
        """
        p = positive("pressure", pressure)
        vd = positive("deformation_velocity", deformation_velocity)
        vs = positive("sliding_velocity", sliding_velocity)
        t = finite("temperature", temperature)
        d = self.evaluate(p, vd, t)
        s = self.evaluate(p, vs, t)
        return FootprintRegions(
            deformation=d,
            sliding=s,
            deformation_decades=float(d.excitation_decades),
            sliding_decades=float(s.excitation_decades),
            hysteresis_ratio=_ratio(float(s.mu_hys), float(d.mu_hys)),
        )

    def __repr__(self) -> str:
        return (
            f"FrictionModel({self.track!r}, {self.material!r}, tau_s={self.tau_s!r}, b={self.b}, "
            f"hysteresis_prefactor={self.hysteresis_prefactor!r}, "
            f"spectrum_length={self.spectrum_length!r}, thermal={self.thermal!r})"
        )


def _ratio(a: float, b: float) -> float:
    """a/b of two hysteresis coefficients; refused when b = 0 (a confined contact)."""
    if not b > 0:
        raise InvalidDataError(
            f"μ_hys = {b} in the deformation region (confined contact, empty window): the "
            "ratio of the regions is not defined"
        )
    return a / b


def _rebuild_model(track: Track, material: MasterCurve, **kwargs: Any) -> FrictionModel:
    """A FrictionModel from its arguments (unpickling): its DescriptorWarning was given when it
    was built, and is not repeated."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DescriptorWarning)
        return FrictionModel(track, material, **kwargs)
