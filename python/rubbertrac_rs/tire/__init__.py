"""The non-Amontons brush model of tire traction (docs/model.md §5–6, Sect. 4 of the paper).

:class:`BrushTire` — μ–slip curves for μ_k = μ_0 (p/p_m)^(−n) (Eqs. 18–40);
:class:`GeneralBrushTire` — any local law μ(p) or μ(p, v_s) integrated over the patch;
:func:`f1`, :func:`f2_published` — the paper's curves over the sliding ratio (Eqs. 35, 41);
:func:`slip_from_speeds`, :func:`adhesional_slip`, :func:`slip_shares` — slip kinematics (Eqs.
1, 20).
"""

from rubbertrac_rs.tire._brush import BrushCurve, BrushPeak, BrushTire
from rubbertrac_rs.tire._general import GeneralBrushTire
from rubbertrac_rs.tire._kinematics import (
    SlipShares,
    adhesional_slip,
    slip_from_speeds,
    slip_shares,
)
from rubbertrac_rs.tire._published import f1, f2_published

__all__ = [
    "BrushCurve",
    "BrushPeak",
    "BrushTire",
    "GeneralBrushTire",
    "SlipShares",
    "adhesional_slip",
    "f1",
    "f2_published",
    "slip_from_speeds",
    "slip_shares",
]
