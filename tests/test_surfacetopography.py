"""Conventions against SurfaceTopography (ContactEngineering), when it is installed.

Its height-difference autocorrelation is A(r) = ½ <(h(x + r) − h(x))²> = C_z/2, and its profile
PSD is C1D(q) over q = 2πf (rad/m) with C1D(q) = S(f)/2 for our one-sided S(f).
"""

from __future__ import annotations

import numpy as np
import pytest
import rubbertrac_rs as rt

st = pytest.importorskip("SurfaceTopography")


def _profile(n: int, seed: int, dropouts: float = 0.0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    z = np.cumsum(rng.normal(size=n)) * 1e-6
    if dropouts:
        z[rng.random(n) < dropouts] = np.nan
    return z


@pytest.mark.parametrize("dropouts", [0.0, 0.07])
def test_surfacetopography_acf_is_half_of_cz(dropouts: float) -> None:
    dx = 2e-5
    z = _profile(3000, 1, dropouts)
    r, a = st.UniformLineScan(
        np.ma.masked_invalid(z), z.size * dx, periodic=False
    ).autocorrelation_from_profile(reliable=False, resampling_method=None)
    h = rt.height_difference_correlation(z, dx)
    np.testing.assert_allclose(np.asarray(r)[1:], h.lag, rtol=1e-12)
    # two independent FFT implementations of the same sums: rounding-level agreement
    np.testing.assert_allclose(2 * np.ma.filled(a, np.nan)[1:], h.cz, rtol=1e-8)


def test_surfacetopography_scan_acf_pools_profiles_like_ours() -> None:
    dx = 2e-5
    z = np.stack([_profile(500, s, 0.05) for s in range(6)])  # rows are profiles along x
    topo = st.Topography(
        np.ma.masked_invalid(z.T), (z.shape[1] * dx, z.shape[0] * dx), periodic=False
    )
    _, a = topo.autocorrelation_from_profile(reliable=False, resampling_method=None)
    h = rt.height_difference_correlation(z, dx)
    np.testing.assert_allclose(2 * np.ma.filled(a, np.nan)[1:], h.cz, rtol=1e-8)


def test_surfacetopography_c1d_is_half_of_one_sided_psd() -> None:
    dx = 2e-5
    z = _profile(4096, 2)
    q, c1d = st.UniformLineScan(z, z.size * dx, periodic=False).power_spectrum_from_profile(
        window="None", reliable=False, resampling_method=None
    )
    s = rt.power_spectrum(z, dx, detrend="none")
    np.testing.assert_allclose(np.asarray(q), 2 * np.pi * s.f[: q.size], rtol=1e-12)
    np.testing.assert_allclose(np.asarray(c1d)[1:], s.psd[1 : q.size] / 2, rtol=1e-9)
