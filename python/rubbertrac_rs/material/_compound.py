"""The built-in representative compound: a carbon-black filled E-SBR tread compound.

It is **representative, not a measurement**: a Prony series and a WLF shift whose parameters
were chosen so that the curve has the magnitudes published for such compounds, for demos,
examples and defaults when no DMA data are at hand, and a Kraus (Payne-effect) model with
typical parameters of carbon-black filled rubber. Every parameter is in this file.
"""

from __future__ import annotations

import numpy as np

from rubbertrac_rs.material._master import MasterCurve
from rubbertrac_rs.material._payne import Kraus
from rubbertrac_rs.material._shift import WLF

__all__ = ["representative_compound", "representative_payne"]

# --- Temperature shift ------------------------------------------------------------------------

#: Glass-transition temperature (°C, by DSC) at which the WLF law holds with its universal
#: constants: −45 °C, in the −55…−40 °C of E-SBR grades (23.5–40 % styrene). A high T_g gives
#: a steep shift between 0 and 20 °C (1.6 decades), so that a 10 Hz test at 0 °C (≈ 20 °C at
#: 400 Hz) lies above the friction windows' lower ends at 20 °C; −40 °C would shift the
#: −40 °C isotherm of a 10 °C-step DMA sweep by 2.8 decades from its neighbour, −45 °C by 2.4.
TG = -45.0
#: Universal WLF constants at T_g (Williams, Landel & Ferry 1955): C1 (decades), C2 (K).
WLF_C1_TG, WLF_C2_TG = 17.44, 51.6
#: Reference temperature of the master curve, °C.
T_REF = 20.0
#: Declared valid temperatures, °C: from T_g − 25 K (below T_g the shift is no longer
#: WLF-like) to 300 °C. WLF with the universal constants is customarily used up to about
#: T_g + 200 K (150 °C); the range continues it to the contact temperatures that frictional
#: heating (docs/model.md §8) reaches at tire slip speeds — 150–250 °C for a locked wheel at
#: 20–30 m/s and 0.3–0.6 MPa on the bundled CAPTIF tracks, where real treads begin to
#: degrade. Above ~150 °C the curve is a representative extrapolation (the rubbery plateau).
VALID_RANGE = (-70.0, 300.0)

# --- Relaxation spectrum at T_REF ---------------------------------------------------------------

#: Relaxation times τ_i = 10^(k/2) s for k = 2·TAU_DECADES[0] … 2·TAU_DECADES[1]: two terms
#: per decade, wide enough that every 10 Hz point from −55 to 150 °C lies inside (colder, the
#: compound is glassy at 10 Hz: every term is stored, |G*| → G_GLASSY).
TAU_DECADES = (-16, 4)
#: Rubbery (equilibrium) shear modulus G∞, Pa: the crosslinked network with the
#: hydrodynamically reinforcing filler, what is left at ω → 0. With the filler band below,
#: |G*| at 20 °C / 10 Hz is 2.3 MPa, within the 1.5–5 MPa of filled treads at small strain.
G_RUBBERY = 0.75e6
#: Glassy shear modulus G∞ + Σ g_i, Pa (0.5–1 GPa for filled rubber below T_g).
G_GLASSY = 0.7e9
#: Shortest relaxation time of the polymer's power-law band at T_REF, s (the glassy edge):
#: puts the 10 Hz tan δ peak at −31 °C and the G″ peak at −40 °C, as DMA of E-SBR shows
#: them at 10 Hz (tan δ peak typically −35…−20 °C).
TAU_GLASS = 10.0**-10.25
#: Slope of the polymer band, g_i ∝ τ_i^(−m) above the glassy edge: a power-law spectrum
#: gives tan δ ≈ tan(mπ/2) (0.73 for m = 0.40), so m sets the height of the tan δ peak
#: (0.6–1.0 for carbon-black filled E-SBR at 10 Hz; 0.68 here).
SPECTRUM_SLOPE = 0.40
#: Spectrum below the glassy edge: g_i ∝ (τ_i/τ_g)^EDGE_SLOPE (a steep cut-off into the glass).
EDGE_SLOPE = 2.0
#: Strength of the filler band Σ g_i, Pa: the part of the rubbery modulus carried by the filler
#: network (filler–filler contacts that relax slowly, Heinrich & Klüppel 2002), of the order
#: of G∞ itself in a tread with 50–70 phr carbon black.
FILLER_MODULUS = 2.0e6
#: Centre of the filler band at T_REF, s: long times, so that its loss lies in the rubbery
#: region (a 10 Hz sweep at 40–100 °C) and not under the glass-transition peak.
FILLER_TAU = 0.1
#: Width of the filler band: standard deviation of log10 τ (decades) of its log-normal
#: distribution. A broad band raises tan δ at 60 °C (to 0.16) while tan δ still falls
#: monotonically from the peak (0.28 at 0 °C): a flat floor of terms cannot do both.
FILLER_WIDTH = 2.5

# --- Payne effect (Kraus model) -----------------------------------------------------------------

#: Characteristic strain amplitude γ_c of the Kraus model (fraction): 1–5 % for carbon-black
#: filled rubbers (Kraus 1984; Ulmer 1996), where G′ has fallen half-way and G″ peaks.
PAYNE_GAMMA_C = 0.04
#: G′ at large amplitude over G′ at small amplitude, G′_∞/G′_0: 0.3–0.5 for 50–70 phr
#: reinforcing carbon black (Payne 1962; Heinrich & Klüppel 2002).
PAYNE_STORAGE_RATIO = 0.5
#: Maximum of G″ (at γ_c) over its small-amplitude value, G″_max/G″_∞: 1.5–2.5 in the strain
#: sweeps of carbon-black filled compounds fitted by the Kraus form (Ulmer 1996).
PAYNE_LOSS_PEAK_RATIO = 1.5
#: Kraus exponent m: 0.5–0.6, nearly independent of filler and temperature (Kraus 1984).
PAYNE_M = 0.55
#: Strain amplitude of the (small-strain) master curve that the model corrects: 0.1 %, a
#: usual amplitude of a DMA temperature sweep in the linear range of the instrument.
PAYNE_REFERENCE_AMPLITUDE = 0.001


def _spectrum() -> tuple[np.ndarray, np.ndarray]:
    """(τ_i, g_i) of the representative compound at T_REF (two terms per decade): a polymer
    power-law band with a glassy edge plus a log-normal filler band."""
    k = np.arange(2 * TAU_DECADES[0], 2 * TAU_DECADES[1] + 1)
    tau = 10.0 ** (k / 2.0)
    r = tau / TAU_GLASS
    with np.errstate(over="ignore"):  # r**-m of the shortest τ is huge in the unused branch
        polymer = np.where(r >= 1.0, r**-SPECTRUM_SLOPE, r**EDGE_SLOPE)
    polymer *= (G_GLASSY - G_RUBBERY - FILLER_MODULUS) / polymer.sum()
    filler = np.exp(-0.5 * ((np.log10(tau) - np.log10(FILLER_TAU)) / FILLER_WIDTH) ** 2)
    filler *= FILLER_MODULUS / filler.sum()
    return tau, polymer + filler


def representative_payne() -> Kraus:
    """A Kraus model of the Payne effect typical of a carbon-black filled tread compound.

    **Representative, not a measurement**, to go with :func:`representative_compound` (whose
    master curve it refers to: ``reference_amplitude`` = 0.1 %). The parameters lie within
    the ranges reported for carbon-black filled rubbers:

    * Kraus exponent m = 0.55: Kraus (1984) found m ≈ 0.5–0.6 for carbon-black filled
      vulcanizates, nearly independent of filler type, loading and temperature;
    * characteristic amplitude γ_c = 4 % (typically 1–5 %), where G′ has fallen half-way from
      its small- to its large-amplitude plateau and G″ has its maximum;
    * G′_∞/G′_0 = 0.5: the large-amplitude plateau over the small-amplitude one, 0.3–0.5 for
      50–70 phr of a reinforcing black (Payne 1962; Heinrich & Klüppel 2002);
    * G″_max/G″_∞ = 1.5 (typically 1.5–2.5 in Kraus fits of the loss modulus, Ulmer 1996).

    At 10 % strain amplitude (the order of the tread's γ₀ = μσ₀/|G*|, Heinrich & Klüppel
    2008, Sect. 2) the factors on the 0.1 % curve are 0.639 on G′ and 1.277 on G″.

    References: G. Kraus, J. Appl. Polym. Sci.: Appl. Polym. Symp. 39 (1984) 75;
    A. R. Payne, J. Appl. Polym. Sci. 6 (1962) 57; J. D. Ulmer, Rubber Chem. Technol. 69
    (1996) 15; G. Heinrich, M. Klüppel, Adv. Polym. Sci. 160 (2002) 1.

    Returns
    -------
    Kraus
        ``Kraus(0.04, storage_ratio=0.5, loss_peak_ratio=1.5, m=0.55,
        reference_amplitude=0.001)``; every value is a named constant in
        ``rubbertrac_rs/material/_compound.py``.

    Examples
    --------
    >>> import rubbertrac_rs as rt
    >>> k = rt.representative_payne()
    >>> round(float(k.storage_factor(0.1)), 3), round(float(k.loss_factor(0.1)), 3)
    (0.639, 1.277)
    """
    return Kraus(
        PAYNE_GAMMA_C,
        storage_ratio=PAYNE_STORAGE_RATIO,
        loss_peak_ratio=PAYNE_LOSS_PEAK_RATIO,
        m=PAYNE_M,
        reference_amplitude=PAYNE_REFERENCE_AMPLITUDE,
    )


def representative_compound(strain_amplitude: float | None = None) -> MasterCurve:
    """A representative carbon-black filled E-SBR tread compound (shear), for demos and defaults.

    **Representative, not a measurement.** A Prony series (generalised Maxwell model, 41
    terms, two per decade from 10⁻¹⁶ to 10⁴ s at T_ref = 20 °C) with a WLF shift, its
    parameters chosen to the magnitudes published for carbon-black filled E-SBR treads:

    * glass transition T_g = −45 °C (by DSC; E-SBR grades −55…−40 °C); WLF with the
      universal constants C₁ = 17.44, C₂ = 51.6 K at T_g, referred to 20 °C (C₁ = 7.72,
      C₂ = 116.6 K); declared valid from −70 to 300 °C (``temperature_range``; other
      temperatures are refused; above ~150 °C, the WLF law continued to the contact
      temperatures of frictional heating);
    * the spectrum: a polymer band g_i ∝ τ_i^(−0.40) above a glassy edge at τ = 10^−10.25 s
      (at 20 °C) plus a broad log-normal filler band (2.0 MPa, centred at 0.1 s, 2.5 decades
      wide), G∞ = 0.75 MPa, glassy modulus 0.7 GPa;
    * in a 10 Hz temperature sweep (small strain, 0.1 %): tan δ peaks at −31 °C at 0.68
      (G″ at −40 °C); tan δ is 0.28 at 0 °C, 0.18 at 20 °C and 0.16 at 60 °C, falling
      monotonically above the peak. A carbon-black E-SBR passenger tread has tan δ(60 °C)
      ≈ 0.15–0.25 (a rolling-resistance indicator) and a peak of 0.6–1.0 at −35…−20 °C, as
      here, but tan δ(0 °C) ≈ 0.4–0.6 (a wet-grip indicator): 0.28 is below it, a
      compromise with the friction model. With the hysteresis friction of the Klüppel–
      Heinrich model (Eq. 11) μ_hys follows G″ from each window's lower end ω_min = 2πv/ξ∥
      upwards (at 20 °C, 1 m/s on the paper's track: from 70 Hz), and tan δ(0 °C, 10 Hz) is
      the 20 °C curve at 400 Hz: a compound with tan δ(0 °C) ≥ 0.4 gives μ_hys > 2 at 1 m/s
      and narrower windows than the paper's;
    * |G*| = 2.3 MPa at 20 °C and 10 Hz (G′ of filled treads at small strain: 1.5–5 MPa),
      1.4 MPa at 60 °C;
    * loss compliance J″ = G″/|G*|² at 10 Hz: 1.10·10⁻⁷ 1/Pa at 60 °C and 1.17·10⁻⁷ at 70 °C
      at small strain; with the Payne effect of :func:`representative_payne` at 10 % strain
      amplitude (the order of the tread's γ₀ = μσ₀/|G*|), 3.2·10⁻⁷ and 3.4·10⁻⁷ 1/Pa — the
      J″ ≈ 3·10⁻⁷ 1/Pa that Heinrich & Klüppel (Wear 265 (2008) 1052, Sect. 2) take for
      tire conditions (60–70 °C);
    * the footprint regions of the friction model at 20 °C (``FrictionModel(Track(2.22,
      0.78e-3, 14.3e-3, model="eq9", summit_scale=0.85, summit_shift=0.42σ), compound,
      tau_s=1e6).footprint_regions(20.0)``): excitation windows of 4.7 decades at 0.01 m/s
      and 4.0 at 1 m/s, ω_max 1.3 decades apart, μ_hys 0.87 and 1.85 (ratio 2.1).

    These properties are checked by the tests (tests/test_material.py). Every parameter is a
    named constant in ``rubbertrac_rs/material/_compound.py``. For friction numbers about a
    real compound, build its master curve from DMA data (:meth:`MasterCurve.from_table`,
    ``fit_prony``, ``from_isotherms``).

    Parameters
    ----------
    strain_amplitude : float, optional
        Strain amplitude (fraction, 0.1 = 10 %). None (default): the small-strain (0.1 %)
        curve. Otherwise the curve corrected to that amplitude by
        :func:`representative_payne` (:meth:`MasterCurve.with_payne`).

    Returns
    -------
    MasterCurve
        A Prony-series curve at ``t_ref = 20.0`` °C with a :class:`WLF` shift.

    Raises
    ------
    InvalidParameterError
        ``strain_amplitude`` not finite or < 0.

    Examples
    --------
    >>> import numpy as np, rubbertrac_rs as rt
    >>> c = rt.representative_compound()
    >>> bool(1.5e6 < c.modulus(2 * np.pi * 10, 20.0) < 5e6)
    True
    >>> tire = rt.representative_compound(strain_amplitude=0.1)
    >>> bool(2e-7 < tire.loss_compliance(2 * np.pi * 10, 60.0) < 4.5e-7)
    True
    """
    tau, g = _spectrum()
    shift = WLF(WLF_C1_TG, WLF_C2_TG, TG).with_reference(T_REF)
    curve = MasterCurve.from_prony(G_RUBBERY, g, tau, t_ref=T_REF, shift=shift)
    curve = curve.with_temperature_range(*VALID_RANGE)
    if strain_amplitude is None:
        return curve
    return curve.with_payne(representative_payne(), strain_amplitude)
