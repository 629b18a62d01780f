"""Type stub of the compiled module ``rubbertrac_rs._core`` (hand-written; checked in tests)."""

from collections.abc import Callable
from typing import Literal

import numpy as np
from numpy.typing import NDArray

class RubbertracError(ValueError): ...
class InvalidParameterError(RubbertracError): ...
class InvalidDataError(RubbertracError): ...
class InsufficientDataError(RubbertracError): ...
class ConvergenceError(RubbertracError): ...

def set_num_threads(n: int) -> None: ...
def get_num_threads() -> int: ...

# (name, value) of the defaults and limits the core owns (max_abs_height, max_threads, the
# despike and PSD defaults)
def limits() -> list[tuple[str, float]]: ...

# (x, f(x)) at a minimum of f on [a, b], Brent's method (rubbertrac_core::numerics)
def minimize_scalar(
    f: Callable[[float], float], a: float, b: float, xtol: float
) -> tuple[float, float]: ...

# surface: height-difference correlation (Eq. 7); lags in samples
# returns (lags or None for every lag 1..=len(cz), cz, count)
def hdc_all(
    z: NDArray[np.float64], max_lag: int
) -> tuple[None, NDArray[np.float64], NDArray[np.int64]]: ...
def hdc_at(
    z: NDArray[np.float64], lags: NDArray[np.int64]
) -> tuple[NDArray[np.int64], NDArray[np.float64], NDArray[np.int64]]: ...

# surface: power spectral density (one-sided, Parseval-normalised)
class PsdResult:
    @property
    def f(self) -> NDArray[np.float64]: ...
    @property
    def psd(self) -> NDArray[np.float64]: ...
    @property
    def segments(self) -> int: ...
    @property
    def skipped(self) -> int: ...
    @property
    def bridged(self) -> int: ...

Window = Literal["boxcar", "hann", "hamming", "blackman"]
Detrend = Literal["none", "mean", "linear"]

def psd_periodogram(
    z: NDArray[np.float64],
    dx: float,
    window_name: Window,
    detrend_name: Detrend,
    max_gap: int,
    max_bridged_fraction: float,
) -> PsdResult: ...
def psd_welch(
    z: NDArray[np.float64],
    dx: float,
    nperseg: int,
    noverlap: int,
    window_name: Window,
    detrend_name: Detrend,
    max_gap: int,
    max_bridged_fraction: float,
) -> PsdResult: ...

# surface: self-affine fits (Eqs. 8–9) and synthesis (rubbertrac_core::surface::{fit, synth})
class SelfAffineFitResult:
    # a fit by name (lengths in m; lag_range: the lags, or 1/f of a PSD fit)
    @property
    def d(self) -> float: ...
    @property
    def xi_perp(self) -> float: ...
    @property
    def xi_par(self) -> float: ...
    @property
    def d_err(self) -> float: ...
    @property
    def xi_perp_err(self) -> float: ...
    @property
    def xi_par_err(self) -> float: ...
    @property
    def lag_range(self) -> tuple[float, float]: ...
    @property
    def n_points(self) -> int: ...
    @property
    def rms_log_residual(self) -> float: ...

def fit_hdc(
    lag: NDArray[np.float64],
    cz: NDArray[np.float64],
    count: NDArray[np.uint64],
    dx: float,
    lag_range: tuple[float, float] | None = None,
    model: Literal["eq8", "eq9"] = "eq8",
) -> SelfAffineFitResult: ...
def fit_psd(
    f: NDArray[np.float64],
    psd: NDArray[np.float64],
    f_range: tuple[float, float] | None = None,
) -> SelfAffineFitResult: ...

# (c, b, x_break, covariance of (c, b, x_break), n_flat, rms_residual, "interior"|"low"|"high")
def fit_broken_line(
    x: NDArray[np.float64], y: NDArray[np.float64], w: NDArray[np.float64], flat_above: bool
) -> tuple[float, float, float, list[list[float]], int, float, str]: ...
def synthesize(
    d: float, xi_perp: float, xi_par: float, n: int, dx: float, rows: int, seed: int, model: str
) -> NDArray[np.float64]: ...
def synth_psd(
    d: float, xi_perp: float, xi_par: float, n: int, dx: float, model: str
) -> NDArray[np.float64]: ...
def synth_corner(d: float, xi_perp: float, xi_par: float, model: str) -> tuple[float, float]: ...

# I_β(a) = ∫₁^∞ u^(−β)(1 − cos au) du; method: "auto" | "series" (a <= 20) | "contour"
def tail_integral(beta: float, a: float, method: str = "auto") -> float: ...

# C_z (m²) of the continuous synthesis spectrum at lags (m); "eq9": the C_z implied by Eq. 9
def spectrum_hdc(
    d: float, xi_perp: float, xi_par: float, lag: NDArray[np.float64], model: str
) -> NDArray[np.float64]: ...

# surface: height distribution, summits, preprocessing (rubbertrac_core::surface::{distribution,
# summits, preprocess}); arrays come back flattened row-major
# moments of the finite heights (Pearson kurtosis)
class HeightMoments:
    @property
    def count(self) -> int: ...
    @property
    def mean(self) -> float: ...
    @property
    def sigma(self) -> float: ...
    @property
    def skewness(self) -> float: ...
    @property
    def kurtosis(self) -> float: ...

def height_moments(z: NDArray[np.float64]) -> HeightMoments: ...

class HeightHistogram:
    @property
    def edges(self) -> NDArray[np.float64]: ...
    @property
    def counts(self) -> NDArray[np.uint64]: ...
    @property
    def density(self) -> NDArray[np.float64]: ...
    @property
    def outside(self) -> int: ...

def height_histogram(
    z: NDArray[np.float64], bins: int, range: tuple[float, float] | None = None
) -> HeightHistogram: ...

# summit heights from the mean plane; s = scale, z_0 = shift
class SummitsResult:
    @property
    def heights(self) -> NDArray[np.float64]: ...
    @property
    def mean_plane(self) -> float: ...
    @property
    def sigma(self) -> float: ...
    @property
    def scale(self) -> float: ...
    @property
    def shift(self) -> float: ...
    @property
    def window_samples(self) -> int: ...
    @property
    def windows(self) -> int: ...
    @property
    def skipped(self) -> int: ...

def summits(z: NDArray[np.float64], dx: float, window: float) -> SummitsResult: ...

# kind: "mean" | "polynomial" | "plane"
def detrend(z: NDArray[np.float64], kind: str, degree: int) -> NDArray[np.float64]: ...

class DespikeResult:
    # flattened row-major: heights with the spikes NaN, and their mask
    @property
    def z(self) -> NDArray[np.float64]: ...
    @property
    def mask(self) -> NDArray[np.bool_]: ...
    @property
    def removed(self) -> int: ...
    @property
    def passes(self) -> int: ...

def despike(
    z: NDArray[np.float64], window: int, threshold: float, floor: float, max_passes: int
) -> DespikeResult: ...

# material: shift functions and master curves (rubbertrac_core::material); T in °C, ω in rad/s
class ShiftFunction:
    @staticmethod
    def wlf(c1: float, c2: float, t_ref: float) -> ShiftFunction: ...
    @staticmethod
    def arrhenius(activation_energy: float, t_ref: float) -> ShiftFunction: ...
    @staticmethod
    def table(temperature: NDArray[np.float64], log_at: NDArray[np.float64]) -> ShiftFunction: ...
    def log_at(self, temperature: NDArray[np.float64]) -> NDArray[np.float64]: ...
    def with_reference(self, t_ref: float) -> ShiftFunction: ...
    # ("wlf", [c1, c2, t_ref]) | ("arrhenius", [E_a, t_ref]) | ("table", [T..., log_at...])
    def parameters(self) -> tuple[str, list[float]]: ...

class MasterCurveKernel:
    @staticmethod
    def prony(
        g_inf: float,
        g_i: NDArray[np.float64],
        tau_i: NDArray[np.float64],
        t_ref: float,
        shift: ShiftFunction | None = None,
    ) -> MasterCurveKernel: ...
    @staticmethod
    def table(
        omega: NDArray[np.float64],
        storage: NDArray[np.float64],
        loss: NDArray[np.float64],
        extrapolate: bool,
        t_ref: float,
        shift: ShiftFunction | None = None,
    ) -> MasterCurveKernel: ...
    # (one array per quantity of "storage" | "loss" | "modulus" | "tan_delta" |
    # "loss_compliance", extrapolated flags if flags else None); omega and temperature of the
    # common length or length 1
    def evaluate_into(
        self,
        omega: NDArray[np.float64],
        temperature: NDArray[np.float64],
        quantities: list[str],
        out: list[NDArray[np.float64]],
        outside: NDArray[np.bool_],
    ) -> None: ...
    def with_scale(self, storage_factor: float, loss_factor: float) -> MasterCurveKernel: ...
    def with_temperature_range(self, lo: float, hi: float) -> MasterCurveKernel: ...
    def temperature_range(self) -> tuple[float, float] | None: ...
    def with_vertical(
        self,
        kind: str,
        temperature: NDArray[np.float64] | None = None,
        log_bt: NDArray[np.float64] | None = None,
    ) -> MasterCurveKernel: ...
    def scale(self) -> tuple[float, float]: ...
    def omega_range(self) -> tuple[float, float] | None: ...

# contact and friction (rubbertrac_core::contact, ::friction); docs/model.md §2–4
class HeightDistributionKernel:
    @staticmethod
    def gaussian() -> HeightDistributionKernel: ...
    @staticmethod
    def empirical(samples: NDArray[np.float64], normalize: bool) -> HeightDistributionKernel: ...
    @staticmethod
    def histogram(
        edges: NDArray[np.float64], counts: NDArray[np.float64], normalize: bool
    ) -> HeightDistributionKernel: ...
    def affine(self, scale: float, shift: float) -> HeightDistributionKernel: ...
    # "gaussian" | "empirical" | "histogram"
    def kind(self) -> str: ...
    # (mean, std, scale, shift)
    def moments(self) -> tuple[float, float, float, float]: ...

# F_n(t) (Eq. 14) at every gap
def gw(
    n: float, t: NDArray[np.float64], distribution: HeightDistributionKernel
) -> NDArray[np.float64]: ...

# (name, value) of every reading of docs/model.md (rubbertrac_core::readings)
def readings() -> list[tuple[str, float]]: ...

# (name, default) of every named reading (rubbertrac_core::readings::named)
def named_readings() -> list[tuple[str, str]]: ...

# (name, default) of the flash-temperature model (rubbertrac_core::friction::thermal)
def flash_defaults() -> list[tuple[str, float]]: ...

class FlashKernel:
    # the road by road_conductivity or road_effusivity (one of them); contact_length a name or
    # None with contact_length_value (m)
    def __init__(
        self,
        rubber_conductivity: float,
        rubber_heat_capacity: float,
        road_conductivity: float | None,
        road_effusivity: float | None,
        road_heat_capacity: float,
        contact_length: Literal["xi_par", "lambda_min"] | None,
        contact_length_value: float,
        heat_area: Literal["nominal", "real"],
        tolerance: float,
    ) -> None: ...
    # ΔT (K) for flux (W/m²), velocity (m/s), length (m), arrays of one length
    def rise(
        self,
        flux: NDArray[np.float64],
        velocity: NDArray[np.float64],
        length: NDArray[np.float64],
    ) -> NDArray[np.float64]: ...
    def rubber_share(
        self, velocity: NDArray[np.float64], length: NDArray[np.float64]
    ) -> NDArray[np.float64]: ...
    # ((k, rho c) of the rubber, (k, rho c) of the road)
    def bodies(self) -> tuple[tuple[float, float], tuple[float, float]]: ...

# Eqs. 2–6 (rubbertrac_core::friction::tread): points = (mu_c, pressure, tread_height,
# footprint_length, omega, T), each of the common length or 1
def tread_deformation(
    material: MasterCurveKernel, points: list[NDArray[np.float64]]
) -> dict[str, NDArray[np.float64] | NDArray[np.bool_]]: ...

class FrictionKernel:
    # track = (D, xi_perp, xi_par, sigma, summit_scale, summit_shift); tau_kind "constant"
    # ([tau]) | "table" ([v..., tau...]) | "per_point" ([]); prefactor a name or None
    def __init__(
        self,
        track: tuple[float, float, float, float, float, float],
        distribution: HeightDistributionKernel,
        material: MasterCurveKernel,
        tau_kind: str,
        tau_values: NDArray[np.float64],
        b: float,
        prefactor: str | None,
        prefactor_value: float,
        spectrum_length: Literal["xi_perp", "xi_par", "sigma"] = "xi_perp",
        thermal: FlashKernel | None = None,
    ) -> None: ...
    # every field of the chain, arrays of the common length
    def evaluate(
        self,
        pressure: NDArray[np.float64],
        velocity: NDArray[np.float64],
        temperature: NDArray[np.float64],
        tau_points: NDArray[np.float64] | None = None,
    ) -> dict[str, NDArray[np.float64] | NDArray[np.bool_]]: ...

# material fits (rubbertrac_core::material::{fit, isotherms})
# (x >= 0 minimising |A x - b|, |A x - b|, passes); a C-contiguous (m, n)
def nnls(
    a: NDArray[np.float64], b: NDArray[np.float64]
) -> tuple[NDArray[np.float64], float, int]: ...

# a Prony series fitted to a table curve, by name (Pa, s)
class PronyFitResult:
    @property
    def g_inf(self) -> float: ...
    @property
    def g(self) -> NDArray[np.float64]: ...
    @property
    def tau(self) -> NDArray[np.float64]: ...
    @property
    def tau_grid(self) -> NDArray[np.float64]: ...
    @property
    def rms_storage(self) -> float: ...
    @property
    def max_storage(self) -> float: ...
    @property
    def rms_loss(self) -> float: ...
    @property
    def max_loss(self) -> float: ...
    @property
    def iterations(self) -> int: ...
    @property
    def n_points(self) -> int: ...

def fit_prony_table(
    curve: MasterCurveKernel, terms_per_decade: float | None = None, loss_weight: float = 1.0
) -> PronyFitResult: ...

# ([c1, c2], [stderr c1, stderr c2], residuals, rms)
def fit_wlf(
    temperature: NDArray[np.float64], log_at: NDArray[np.float64], t_ref: float
) -> tuple[list[float], list[float], NDArray[np.float64], float]: ...

# ([E_a], [stderr], residuals, rms)
def fit_arrhenius(
    temperature: NDArray[np.float64], log_at: NDArray[np.float64], t_ref: float
) -> tuple[list[float], list[float], NDArray[np.float64], float]: ...

# (T, counts, log_at, log_bt, mismatch, overlap, anchor, omega, storage, loss, merged)
class IsothermShift:
    # per isotherm: temperature (°C), counts, log_at, log_bt, mismatch, overlap; the anchor's
    # index; the merged curve (omega rad/s at T_ref, storage, loss Pa) and merged counts
    @property
    def temperature(self) -> NDArray[np.float64]: ...
    @property
    def counts(self) -> list[int]: ...
    @property
    def log_at(self) -> NDArray[np.float64]: ...
    @property
    def log_bt(self) -> NDArray[np.float64]: ...
    @property
    def mismatch(self) -> NDArray[np.float64]: ...
    @property
    def overlap(self) -> NDArray[np.float64]: ...
    @property
    def anchor(self) -> int: ...
    @property
    def omega(self) -> NDArray[np.float64]: ...
    @property
    def storage(self) -> NDArray[np.float64]: ...
    @property
    def loss(self) -> NDArray[np.float64]: ...
    @property
    def merged(self) -> list[int]: ...

def shift_isotherms(
    omega: NDArray[np.float64],
    storage: NDArray[np.float64],
    loss: NDArray[np.float64],
    temperature: NDArray[np.float64],
    t_ref: float,
    vertical: str = "none",
    shift_on: str = "storage",
    temperature_tolerance: float | None = None,
    min_overlap: float | None = None,
    merge_decades: float | None = None,
    shift: ShiftFunction | None = None,
) -> IsothermShift: ...

# tire: the brush model (rubbertrac_core::tire; docs/model.md §5–6, Sect. 4)
class TireGeometry:
    # load (N), contact_length, width (m), kx (N/m³): the one home of Eqs. 25, 29, 31, 36
    def __init__(self, load: float, contact_length: float, width: float, kx: float) -> None: ...
    def __getnewargs__(self) -> tuple[float, float, float, float]: ...
    @property
    def peak_pressure(self) -> float: ...
    @property
    def slip_stiffness(self) -> float: ...
    def critical_adhesional_slip(self, mu_s: float) -> float: ...
    def critical_slip(self, mu_s: float) -> float: ...

class BrushTireKernel:
    def __new__(
        cls,
        load: float,
        contact_length: float,
        width: float,
        kx: float,
        mu0: float,
        mu_s: float,
        n: float,
    ) -> BrushTireKernel: ...
    # (p_m in Pa, C_s in N, S*_aC, S*_C)
    def derived(self) -> tuple[float, float, float, float]: ...
    # (mu, force, adhesion_ratio, sliding_ratio, adhesional_slip)
    def curve(
        self, slip: NDArray[np.float64]
    ) -> tuple[
        NDArray[np.float64],
        NDArray[np.float64],
        NDArray[np.float64],
        NDArray[np.float64],
        NDArray[np.float64],
    ]: ...
    # (slip, mu, adhesion_ratio, sliding_ratio, interior, critical_slip or None)
    def peak(self) -> tuple[float, float, float, float, bool, float | None]: ...

def tire_f1(alpha_s: NDArray[np.float64], gamma: float) -> NDArray[np.float64]: ...
def tire_f2_published(
    alpha_s: NDArray[np.float64], gamma: float, n: float
) -> NDArray[np.float64]: ...

# ln p nodes, ln mu_kinetic and ln mu_static of `rows` rows (1 or one per slip), row-major
def brush_curve_tabulated(
    load: float,
    contact_length: float,
    width: float,
    kx: float,
    ln_pressure: NDArray[np.float64],
    ln_mu_kinetic: NDArray[np.float64],
    ln_mu_static: NDArray[np.float64],
    rows: int,
    slip: NDArray[np.float64],
) -> tuple[
    NDArray[np.float64],
    NDArray[np.float64],
    NDArray[np.float64],
    NDArray[np.float64],
    NDArray[np.float64],
]: ...
def slip_from_speeds(
    vehicle_speed: NDArray[np.float64], tread_base_speed: NDArray[np.float64]
) -> NDArray[np.float64]: ...

# (slip velocity, deformation velocity, sliding velocity, deformation_only)
def slip_shares(
    slip: NDArray[np.float64],
    vehicle_speed: NDArray[np.float64],
    deformation_ratio: NDArray[np.float64],
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_]]: ...
