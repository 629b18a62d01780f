"""Warnings of rubbertrac_rs (a result is computed, but the inputs are probably not what the
model wants)."""

from __future__ import annotations

__all__ = ["DescriptorWarning"]


class DescriptorWarning(UserWarning):
    """The friction chain was given a track that carries the Eq. 8 (corner-fit) descriptors.

    Eqs. 11–17 consume the track's *spectrum*; the descriptors that reproduce it are the
    Eq. 9-consistent set (docs/model.md §1). Eq. 8 descriptors — the paper's way to report a
    track (Fig. 3), and what published descriptors usually are — overstate S(f) at small
    wavelengths (about 19× at 1 mm on the paper's blunt asphalt), narrow the excitation windows
    by about two decades and raise μ_hys several-fold. Use :meth:`Track.from_scan` (Eq. 9 by
    default) or ``Track(..., model="eq9")`` with Eq. 9 descriptors; silence the warning with
    ``warnings.simplefilter("ignore", rt.DescriptorWarning)`` where Eq. 8 input is meant.
    """
