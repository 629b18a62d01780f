"""Detrending and spike removal, against plain-NumPy references; the CAPTIF laser profiles."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import rubbertrac_rs as rt
from hypothesis import assume, given
from hypothesis import strategies as st
from numpy.lib.stride_tricks import sliding_window_view
from numpy.polynomial import Polynomial
from numpy.typing import NDArray
from rubbertrac_rs import InsufficientDataError, InvalidDataError, InvalidParameterError

MAD_TO_SIGMA = 1.482602218505602  # 1/Φ⁻¹(3/4)
MEAN_ABS_TO_SIGMA = 1.2533141373155003  # √(π/2)
SCALE_CAP = 2.0  # rubbertrac_core::tolerances::DESPIKE_SCALE_CAP


@st.composite
def rough_profiles(draw: st.DrawFn, *, max_cols: int = 300) -> NDArray[np.float64]:
    """Rough heights (random walk or white noise, metres) with dropouts, 1-D or 2-D."""
    rows = draw(st.integers(1, 3))
    cols = draw(st.integers(8, max_cols))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    shape = (rows, cols)
    if draw(st.booleans()):
        z = np.cumsum(rng.standard_normal(shape), axis=1)
    else:
        z = rng.standard_normal(shape)
    z = draw(st.sampled_from([1e-6, 1e-3, 1.0])) * z + draw(st.sampled_from([0.0, 0.02, -5.0]))
    z[rng.random(shape) < draw(st.sampled_from([0.0, 0.1, 0.3]))] = np.nan
    return z[0] if rows == 1 else z


def spiky(z: NDArray[np.float64], seed: int, n_spikes: int) -> NDArray[np.float64]:
    """z with clusters of 1–3 samples raised (or lowered) by 20–50 robust σ."""
    rng = np.random.default_rng(seed)
    out = np.array(z, copy=True)
    flat = out.reshape(-1)
    spread = float(np.nanstd(flat)) or 1.0
    for _ in range(n_spikes):
        i = int(rng.integers(0, flat.size))
        width = int(rng.integers(1, 4))
        flat[i : i + width] += rng.choice([-1, 1]) * rng.uniform(20, 50) * spread
    return out


# ---------------------------------------------------------------- detrend


def detrend_reference(z: NDArray[np.float64], degree: int) -> NDArray[np.float64]:
    """Least-squares polynomial of each row through its finite points (numpy.polynomial)."""
    out = np.array(np.atleast_2d(z), dtype=np.float64, copy=True)
    for row in out:
        n = row.size
        ok = np.isfinite(row)
        x = np.arange(n, dtype=np.float64)
        fit = Polynomial.fit(x[ok], row[ok], degree)
        row[ok] -= fit(x[ok])
    return out.reshape(np.shape(z))


@given(rough_profiles(), st.integers(0, 6))
def test_detrend_matches_numpy_polynomial_fit(z: NDArray[np.float64], degree: int) -> None:
    z2 = np.atleast_2d(z)
    assume(all(np.count_nonzero(np.isfinite(r)) > degree + 1 for r in z2))
    got = rt.detrend(z, "polynomial", degree=degree)
    want = detrend_reference(z, degree)
    assert got.shape == z.shape
    np.testing.assert_array_equal(np.isnan(got), np.isnan(z))
    # Two least-squares solvers of a well-conditioned problem (both map x onto [−1, 1]):
    # they agree to ~1e-12 of the heights' magnitude (offset included).
    tol = 1e-10 * float(np.nanmax(np.abs(z)))
    np.testing.assert_allclose(got, want, rtol=0, atol=tol)


@given(rough_profiles(), st.integers(1, 5), st.integers(0, 2**32 - 1))
def test_detrend_removes_an_added_polynomial_exactly(
    z: NDArray[np.float64], degree: int, seed: int
) -> None:
    z2 = np.atleast_2d(z)
    assume(all(np.count_nonzero(np.isfinite(r)) > degree + 1 for r in z2))
    rng = np.random.default_rng(seed)
    n = z2.shape[1]
    t = np.linspace(-1, 1, n)
    scale = float(np.nanstd(z)) or 1.0
    added = np.array([Polynomial(rng.normal(0, 10 * scale, degree + 1))(t) for _ in z2])
    a = rt.detrend(z, "polynomial", degree=degree)
    b = rt.detrend((z2 + added).reshape(z.shape), "polynomial", degree=degree)
    # The fit is linear in z: the added polynomial (~10× the roughness) is removed exactly,
    # up to rounding of the sum (a few ulps of the added magnitude).
    tol = 1e-11 * (float(np.nanmax(np.abs(z))) + float(np.max(np.abs(added))))
    np.testing.assert_allclose(b, a, rtol=0, atol=tol)


@given(rough_profiles())
def test_detrend_mean_and_linear_leave_rows_of_mean_zero(z: NDArray[np.float64]) -> None:
    z2 = np.atleast_2d(z)
    assume(all(np.count_nonzero(np.isfinite(r)) > 2 for r in z2))
    scale = float(np.nanmax(np.abs(z)))
    for kind in ("mean", "linear"):
        out = np.atleast_2d(rt.detrend(z, kind))  # type: ignore[arg-type]
        np.testing.assert_allclose(np.nanmean(out, axis=1), 0.0, atol=1e-12 * scale)
    lin = np.atleast_2d(rt.detrend(z, "linear"))
    np.testing.assert_allclose(lin, np.atleast_2d(detrend_reference(z, 1)), atol=1e-10 * scale)
    mean = np.atleast_2d(rt.detrend(z, "mean"))
    np.testing.assert_allclose(mean, z2 - np.nanmean(z2, axis=1, keepdims=True), atol=1e-12 * scale)


@given(rough_profiles().filter(lambda z: z.ndim == 2), st.integers(0, 2**32 - 1))
def test_detrend_plane_matches_lstsq_and_removes_a_tilt(z: NDArray[np.float64], seed: int) -> None:
    rows, cols = z.shape
    ok = np.isfinite(z)
    assume(np.count_nonzero(ok) > 3)
    v, u = np.meshgrid(np.linspace(-1, 1, rows), np.linspace(-1, 1, cols), indexing="ij")
    design = np.column_stack([np.ones(ok.sum()), u[ok], v[ok]])
    coef, *_ = np.linalg.lstsq(design, z[ok], rcond=None)
    want = np.full_like(z, np.nan)
    want[ok] = z[ok] - design @ coef
    got = rt.detrend(z, "plane")
    scale = float(np.nanmax(np.abs(z)))
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-10 * scale)
    rng = np.random.default_rng(seed)
    tilt = rng.normal(0, 1, 3) * scale
    tilted = z + tilt[0] + tilt[1] * u + tilt[2] * v
    np.testing.assert_allclose(rt.detrend(tilted, "plane"), got, rtol=0, atol=1e-10 * 4 * scale)


def test_detrend_rejects_bad_input() -> None:
    z = np.sin(np.arange(20.0))
    with pytest.raises(InvalidParameterError, match="kind"):
        rt.detrend(z, "quadratic")  # type: ignore[arg-type]
    with pytest.raises(InvalidParameterError, match="degree is required"):
        rt.detrend(z, "polynomial")
    with pytest.raises(InvalidParameterError, match="degree"):
        rt.detrend(z, "polynomial", degree=-1)
    with pytest.raises(InvalidParameterError, match="degree"):
        rt.detrend(z, "polynomial", degree=20)  # as many as the points
    with pytest.raises(InvalidParameterError, match="degree"):
        rt.detrend(z, "polynomial", degree=2.0)  # type: ignore[arg-type]
    with pytest.raises(InvalidParameterError, match="degree"):
        rt.detrend(z, "linear", degree=1)
    with pytest.raises(InvalidDataError, match="plane"):
        rt.detrend(z, "plane")
    with pytest.raises(InvalidDataError, match="plane"):
        rt.detrend(z[None, :], "plane")  # one row
    lone = np.full(20, np.nan)
    lone[7] = 1.0
    with pytest.raises(InsufficientDataError, match="row 1"):
        rt.detrend(np.vstack([z, lone]), "linear")  # a line through one point
    lost = rt.detrend(np.vstack([z, np.full(20, np.nan)]), "linear")  # a scan line lost
    assert np.isnan(lost[1]).all() and np.isfinite(lost[0]).all()
    few = np.full(20, np.nan)
    few[[3, 9]] = 1.0, 2.0
    with pytest.raises(InsufficientDataError, match="degree 2"):
        rt.detrend(few, "polynomial", degree=2)
    for bad in (np.array([]), np.full(5, np.nan), np.array([1.0, np.inf]), np.zeros((2, 2, 2))):
        with pytest.raises(InvalidDataError):
            rt.detrend(bad)


# ---------------------------------------------------------------- despike


def despike_reference(
    z: NDArray[np.float64], window: int, k: float, floor: float, max_passes: int
) -> NDArray[np.bool_]:
    """The documented Hampel criterion, written out: every window recomputed on every pass."""
    z2 = np.atleast_2d(z)
    mask = np.zeros(z2.shape, dtype=bool)
    for r, row in enumerate(z2):
        idx = np.flatnonzero(np.isfinite(row))
        v = row[idx]
        if v.size < 3:
            continue
        med = np.median(v)
        mad = np.median(np.abs(v - med))
        big_s = MAD_TO_SIGMA * mad if mad > 0 else MEAN_ABS_TO_SIGMA * np.mean(np.abs(v - med))
        if big_s == 0:
            continue
        for _ in range(max_passes):
            n = v.size
            w = min(window, n)
            windows = sliding_window_view(v, w)
            start = np.clip(np.arange(n) - w // 2, 0, n - w)
            m = np.median(windows, axis=1)
            local = MAD_TO_SIGMA * np.median(np.abs(windows - m[:, None]), axis=1)
            scale = np.maximum(np.minimum(local, SCALE_CAP * big_s), floor * big_s)[start]
            flags = np.abs(v - m[start]) > k * scale
            if not flags.any():
                break
            mask[r, idx[flags]] = True
            idx, v = idx[~flags], v[~flags]
            if v.size < 3:
                break
    return mask.reshape(np.shape(z))


@given(
    rough_profiles(),
    st.integers(0, 2**32 - 1),
    st.integers(0, 8),
    st.integers(1, 20).map(lambda h: 2 * h + 1),
    st.floats(2.0, 8.0),
    st.floats(0.0, 1.0),
    st.integers(1, 5),
)
def test_despike_matches_hampel_reference(
    z: NDArray[np.float64],
    seed: int,
    n_spikes: int,
    window: int,
    k: float,
    floor: float,
    passes: int,
) -> None:
    zs = spiky(z, seed, n_spikes)
    d = rt.despike(zs, window=window, threshold=k, floor=floor, max_passes=passes)
    want = despike_reference(zs, window, k, floor, passes)
    # Same arithmetic (medians of the same values, NumPy's even-length rule): identical masks.
    np.testing.assert_array_equal(d.mask, want)
    assert d.removed == int(want.sum())
    assert 1 <= d.passes <= passes or d.passes == 0
    # Spikes become NaN; everything else is returned bit for bit.
    assert np.all(np.isnan(d.z[d.mask]))
    keep = ~d.mask
    np.testing.assert_array_equal(d.z[keep], zs[keep])


@given(rough_profiles(), st.integers(0, 2**32 - 1), st.sampled_from([-1.0, 2.0**-20, 2.0**30]))
def test_despike_is_scale_equivariant(z: NDArray[np.float64], seed: int, a: float) -> None:
    # Multiplying by a power of two or −1 is exact, so the criterion sees the same ratios.
    zs = spiky(z, seed, 3)
    d0 = rt.despike(zs, window=21)
    d1 = rt.despike(a * zs, window=21)
    np.testing.assert_array_equal(d0.mask, d1.mask)


def test_despike_finds_single_double_triple_spikes_and_spikes_beside_dropouts() -> None:
    rng = np.random.default_rng(11)
    n = 20_000
    z = 1e-3 * np.cumsum(rng.standard_normal(n)) * 0.05
    z -= np.convolve(z, np.ones(2001) / 2001, mode="same")
    z = z[2000:-2000]  # keep the stationary middle
    n = z.size
    spikes = [500, 1500, 1501, 4000, 4001, 4002, 8000, n - 1, 0]
    z[spikes] += 0.04
    z[9000] -= 0.03  # a negative spike
    z[12000:12020] = np.nan
    z[12020] += 0.05  # right after a dropout
    z[11990:11999] = np.nan
    z[11999] += 0.05  # right before it
    expected = sorted([*spikes, 9000, 12020, 11999])
    d = rt.despike(z)
    assert np.flatnonzero(d.mask).tolist() == expected
    assert d.removed == len(expected)
    assert np.isnan(d.z[12000:12020]).all()  # the dropout stays a dropout


@pytest.mark.parametrize("length", [5, 50, 150])
def test_despike_removes_plateaus_shorter_than_half_the_window(length: int) -> None:
    # Out-of-range plateaus (CAPTIF: tens of samples at the sensor's limit) are removed when
    # the window is more than twice as long, also when a dropout borders them.
    rng = np.random.default_rng(length)
    z = 1e-3 * rng.standard_normal(5000)
    z[2000 : 2000 + length] = 0.045 + 1e-5 * rng.standard_normal(length)
    z[2000 + length : 2000 + length + 300] = np.nan
    d = rt.despike(z, window=2 * length + 51)
    assert np.flatnonzero(d.mask).tolist() == list(range(2000, 2000 + length))
    # The documented limit: a window shorter than twice the plateau leaves it (it is "road").
    short = rt.despike(z, window=max(3, (2 * length - 1) // 2 * 2 - 1))
    assert short.removed < length


def test_despike_floor_keeps_flat_stretches_from_flagging_noise() -> None:
    rng = np.random.default_rng(5)
    rough = 1e-3 * rng.standard_normal(4000)
    flat = 1e-6 * rng.integers(-1, 2, 2000)  # a flat stretch quantised to 1 µm
    z = np.concatenate([rough[:2000], flat, rough[2000:]])
    assert not rt.despike(z).mask[2000:4000].any()
    # Without the floor the flat stretch's MAD (1 µm) makes its ±1 µm steps look like spikes.
    assert rt.despike(z, floor=0.0, threshold=0.5).mask[2000:4000].any()
    # The price of a local criterion: next to the flat stretch, the windows' median and MAD
    # are the flat stretch's, so the roughest points of the rough side (> 1.5σ here) are taken
    # for spikes. Documented; a real road's roughness does not jump 1000-fold.
    edge = rt.despike(z).mask
    assert edge.sum() < 0.01 * z.size
    assert np.all((np.flatnonzero(edge) > 1900) & (np.flatnonzero(edge) < 4100))


def test_despike_keeps_clean_gaussian_roughness() -> None:
    # Threshold 6 robust σ: a Gaussian profile loses ~2e-9 of its points.
    rng = np.random.default_rng(6)
    z = 1e-3 * rng.standard_normal(200_000)
    z[rng.random(z.size) < 0.1] = np.nan
    assert rt.despike(z).removed == 0


def test_despike_of_a_constant_row_removes_nothing_but_spikes() -> None:
    z = np.full(100, 2.0)
    assert rt.despike(z).removed == 0
    z[[10, 60]] = 7.0, -3.0
    d = rt.despike(z, window=21)  # MAD 0: the scale falls back to the mean absolute deviation
    assert np.flatnonzero(d.mask).tolist() == [10, 60]


def test_despike_rejects_bad_input() -> None:
    z = np.sin(np.arange(50.0))
    for kwargs in [
        {"window": 4},
        {"window": 1},
        {"window": 5.0},
        {"threshold": 0.0},
        {"threshold": -1.0},
        {"threshold": np.nan},
        {"floor": -0.1},
        {"floor": 1.5},
        {"floor": np.inf},
        {"max_passes": 0},
    ]:
        with pytest.raises(InvalidParameterError):
            rt.despike(z, **kwargs)  # type: ignore[arg-type]
    for bad in (np.array([]), np.full(5, np.nan), np.array([1.0, -np.inf]), np.zeros((1, 2, 2))):
        with pytest.raises(InvalidDataError):
            rt.despike(bad)
    # Any Python int is accepted where it is meaningful: a window longer than the profile is
    # the whole profile.
    np.testing.assert_array_equal(
        rt.despike(z, window=2**70 + 1, max_passes=2**70).mask, rt.despike(z, window=51).mask
    )


# ---------------------------------------------------------------- CAPTIF


def read_captif(path: Path) -> tuple[NDArray[np.float64], float]:
    """Heights (m) and step (m) of a CAPTIF .dat file, parsed with NumPy: a header block that
    ends in ``*****DATA*****``, a column-names row, then point no., distance (mm), depth (mm);
    dropouts are the token ``NaN``."""
    lines = path.read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("*****DATA*****"))
    table = np.genfromtxt(lines[start + 2 :], delimiter="\t")
    x_mm, z_mm = table[:, 1], table[:, 2]
    return z_mm * 1e-3, float(np.median(np.diff(x_mm))) * 1e-3


def cz(z: NDArray[np.float64], k: int) -> float:
    d = z[k:] - z[:-k]
    return float(np.nanmean(d * d))


CAPTIF = sorted(
    (Path(__file__).resolve().parents[1] / "python/rubbertrac_rs/data/captif").glob("*.dat")
)


@pytest.mark.parametrize("path", CAPTIF, ids=[p.stem for p in CAPTIF])
def test_despike_cleans_captif_profiles(path: Path) -> None:
    z, _ = read_captif(path)
    finite = np.isfinite(z)
    assert 0.08 < 1 - finite.mean() < 0.11  # the 8–11 % dropouts of the data set
    d = rt.despike(z)
    # Measured with the defaults: station 0 removes 131 points (0.28 %), station 1 330
    # (0.71 %); every point more than 10 mm above the road (out-of-range plateaus at
    # 41–47.5 mm, 20–170 samples long) is among them.
    assert d.removed / finite.sum() < 0.01
    assert np.all(d.mask[z > 0.01])
    assert np.all(np.isnan(d.z[~finite]))  # dropouts stay dropouts
    # The plateaus dominate C_z at small lags: removing them divides C_z(dx) by more than 5
    # (measured: 15× and 9×), and C_z at lags of a few dx by as much.
    for k in (1, 2, 5):
        assert cz(d.z, k) < cz(z, k) / 5
    # The cleaned road: σ ≈ 2.4–2.5 mm, negatively skewed (a chip seal with flat tops).
    h = rt.height_distribution(rt.detrend(d.z))
    assert 2.2e-3 < h.sigma < 2.7e-3
    assert -0.7 < h.skewness < 0.0
