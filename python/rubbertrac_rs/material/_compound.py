"""The built-in representative compound: a carbon-black filled E-SBR tread compound.

It is **representative, not a measurement**: a Prony series and a WLF shift whose parameters
were chosen so that the curve has the magnitudes published for such compounds, for demos,
examples and defaults when no DMA data are at hand. Every parameter is in this file.
"""

from __future__ import annotations

import numpy as np

from rubbertrac_rs.material._master import MasterCurve
from rubbertrac_rs.material._shift import WLF

__all__ = ["representative_compound"]

#: Glass-transition temperature (°C) at which the WLF law holds with its universal constants.
TG = -50.0
#: Universal WLF constants at T_g (Williams, Landel & Ferry 1955): C1 (decades), C2 (K).
WLF_C1_TG, WLF_C2_TG = 17.44, 51.6
#: Reference temperature of the master curve, °C.
T_REF = 20.0
#: Rubbery (equilibrium) shear modulus G∞, Pa.
G_RUBBERY = 1.0e6
#: Glassy shear modulus G∞ + Σ g_i, Pa.
G_GLASSY = 0.7e9
#: Shortest relaxation time of the power-law part at T_REF, s (the glassy edge).
TAU_GLASS = 1e-12
#: Slope of the relaxation spectrum, g_i ∝ τ_i^(−m), above the glassy edge.
SPECTRUM_SLOPE = 0.3
#: Spectrum below the glassy edge: g_i ∝ (τ_i/τ_g)^EDGE_SLOPE (a steep cut-off).
EDGE_SLOPE = 2.0
#: Floor of the per-term modulus above the glassy edge (Pa, before the final normalisation):
#: the slowly relaxing filler network that keeps tan δ near 0.1 in the rubbery plateau.
FILLER_FLOOR = 1.0e5
#: Declared valid temperatures, °C: T_g − 20 K to T_g + 200 K, where WLF with the universal
#: constants is customarily used (below T_g the shift is no longer WLF-like).
VALID_RANGE = (-70.0, 150.0)
#: Relaxation times τ_i = 10^(k/2) s for k = 2·TAU_DECADES[0] … 2·TAU_DECADES[1].
TAU_DECADES = (-16, 4)


def _spectrum() -> tuple[np.ndarray, np.ndarray]:
    """(τ_i, g_i) of the representative compound at T_REF (two terms per decade)."""
    k = np.arange(2 * TAU_DECADES[0], 2 * TAU_DECADES[1] + 1)
    tau = 10.0 ** (k / 2.0)
    r = tau / TAU_GLASS
    w = np.where(r >= 1.0, r**-SPECTRUM_SLOPE, r**EDGE_SLOPE)
    w *= (G_GLASSY - G_RUBBERY) / w.sum()
    w = np.where(r >= 1.0, np.maximum(w, FILLER_FLOOR), w)
    w *= (G_GLASSY - G_RUBBERY) / w.sum()
    return tau, w


def representative_compound() -> MasterCurve:
    """A representative carbon-black filled E-SBR tread compound (shear), for demos and defaults.

    **Representative, not a measurement.** A Prony series (generalised Maxwell model, 41
    terms, two per decade from 10⁻¹⁶ to 10⁴ s at T_ref = 20 °C) with a WLF shift, its
    parameters chosen to the magnitudes published for filled E-SBR tread compounds:

    * glass transition T_g = −50 °C; WLF with the universal constants C₁ = 17.44,
      C₂ = 51.6 K at T_g, referred to 20 °C (C₁ = 7.40, C₂ = 121.6 K); declared valid
      from −70 to 150 °C (``temperature_range``; other temperatures are refused);
    * |G*| of order 1 MPa in the rubbery plateau (G∞ = 1 MPa; about 2 MPa at 10 Hz and
      20 °C) and 0.7 GPa in the glassy limit;
    * a relaxation spectrum g_i ∝ τ_i^(−0.3) above a glassy edge at τ = 10⁻¹² s (at 20 °C)
      and a floor of slowly relaxing terms (a filler network), which put the maximum of G″
      in a 10 Hz temperature sweep near −50 °C and that of tan δ (0.50) about 8 K higher,
      with tan δ about 0.23 at 0 °C and 0.08 at 60 °C (10 Hz). These two are on the low
      side for a carbon-black E-SBR (typically 0.6–1.0 at the peak and 0.1–0.2 at 60 °C),
      closer to a low-rolling-resistance tread: a single power-law spectrum with a flat
      floor cannot raise the 60 °C value without lifting it above the 0 °C one.

    These properties are checked by the tests (tests/test_material.py). Every parameter is a
    named constant in ``rubbertrac_rs/material/_compound.py``. For friction numbers about a
    real compound, build its master curve from DMA data (:meth:`MasterCurve.from_table`,
    ``fit_prony``, ``from_isotherms``).

    Returns
    -------
    MasterCurve
        A Prony-series curve at ``t_ref = 20.0`` °C with a :class:`WLF` shift.

    Examples
    --------
    >>> import numpy as np, rubbertrac_rs as rt
    >>> c = rt.representative_compound()
    >>> bool(0.5e6 < c.modulus(2 * np.pi, 20.0) < 5e6)
    True
    """
    tau, g = _spectrum()
    shift = WLF(WLF_C1_TG, WLF_C2_TG, TG).with_reference(T_REF)
    curve = MasterCurve.from_prony(G_RUBBERY, g, tau, t_ref=T_REF, shift=shift)
    return curve.with_temperature_range(*VALID_RANGE)
