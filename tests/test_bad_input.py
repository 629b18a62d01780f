"""Bad input to every public function is refused cleanly, before any work.

The rule (README, *Errors*): bad input raises :class:`rubbertrac_rs.RubbertracError` (a
``ValueError``) — ``InvalidParameterError`` for a scalar out of its domain, ``InvalidDataError``
for unusable arrays, ``InsufficientDataError`` for data too short or too smooth for the
statistic, ``ScanFormatError`` for a file that is not a scan — with a message naming the
argument. Never a Rust panic (pyo3 raises ``pyo3_runtime.PanicException``, a ``BaseException``
that ``pytest.raises(ValueError)`` would let through: :func:`_refused` catches
``BaseException`` and fails on it by name), never a crash (the cases that could exhaust memory
run in a subprocess with a capped address space), never a silently wrong number.

Documented exceptions to the rule: ``OSError`` for file-system problems of :func:`load_scan`
(io module docs) and ``TypeError`` for an object without the attributes of a result in the
fits (their Raises sections). The compiled ``_core`` is private; its functions must refuse
gracefully (an ``Exception``: ``ValueError``, ``TypeError`` or ``OverflowError`` from pyo3's
argument conversion) and never compute on memory they misread.

Cases that currently fail are ``xfail(strict=True)`` with the exact problem as the reason, so
they turn into failures (and must be unmarked) when fixed.
"""

from __future__ import annotations

import functools
import gzip
import inspect
import math
import re
import subprocess
import sys
import textwrap
import time
import zipfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import rubbertrac_rs as rt
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from rubbertrac_rs import _core

P = rt.InvalidParameterError
D = rt.InvalidDataError
I = rt.InsufficientDataError  # noqa: E741
F = rt.ScanFormatError
Bad = rt.RubbertracError
NAN, INF = math.nan, math.inf

#: What the private compiled functions may raise for arguments pyo3 cannot convert.
CORE_REFUSALS = (ValueError, TypeError, OverflowError)


# ------------------------------------------------------------------------------------------
# The check
# ------------------------------------------------------------------------------------------


def _refused(
    call: Callable[[], Any],
    kind: type[BaseException] | tuple[type[BaseException], ...] = Bad,
    match: str | None = None,
) -> BaseException:
    """Run ``call``; it must raise ``kind`` whose message matches ``match`` (re.search).

    Catches ``BaseException`` so that a pyo3 ``PanicException`` (not an ``Exception``) fails
    the test with its name instead of escaping a narrower ``except``.
    """
    try:
        result = call()
    except BaseException as e:  # noqa: BLE001 - on purpose: a Rust panic is a BaseException
        name = f"{type(e).__module__}.{type(e).__qualname__}"
        if not isinstance(e, Exception):
            pytest.fail(f"{name} (a Rust panic?) instead of a clean refusal: {e}")
        if not isinstance(e, kind):
            pytest.fail(f"raised {name}: {e!s:.300}; expected {kind}")
        if match is not None and not re.search(match, str(e)):
            pytest.fail(f"{name} message does not name {match!r}: {e!s:.300}")
        return e
    pytest.fail(f"returned {result!r:.300} instead of raising {kind}")


class _FakePanic(BaseException):
    """What pyo3 raises for a Rust panic: ``pyo3_runtime.PanicException(BaseException)``."""


def test_refusal_check_fails_on_a_panic_not_only_on_wrong_errors() -> None:
    def panics() -> None:
        raise _FakePanic("called `Option::unwrap()` on a `None` value")

    with pytest.raises(pytest.fail.Exception, match="panic"):
        _refused(panics)
    with pytest.raises(pytest.fail.Exception, match="returned"):
        _refused(lambda: 1.0)
    with pytest.raises(pytest.fail.Exception, match="expected"):
        _refused(lambda: int("x"))  # a plain ValueError is not a RubbertracError
    with pytest.raises(pytest.fail.Exception, match="does not name"):
        _refused(lambda: rt.detrend([1.0, 2.0], kind="cubic"), P, match="degree")


# ------------------------------------------------------------------------------------------
# Inputs
# ------------------------------------------------------------------------------------------


@functools.cache
def rough() -> np.ndarray:
    """A rough self-affine profile, 4096 points at 0.1 mm (fits succeed on it)."""
    z = rt.synthesize_profile(2.3, 1e-3, 4e-3, 4096, 1e-4, seed=1)
    z.flags.writeable = False
    return z


@functools.cache
def rough_hdc() -> rt.HeightDifferenceCorrelation:
    return rt.height_difference_correlation(rough(), 1e-4)


def _hdc(lag: Any, cz: Any, count: Any, dx: Any = 1e-4) -> Any:
    """Any object with the attributes of a HeightDifferenceCorrelation."""
    return type("Hdc", (), {"lag": lag, "cz": cz, "count": count, "dx": dx})()


def _psd(f: Any, s: Any) -> Any:
    return type("Psd", (), {"f": f, "psd": s})()


def _broken_hdc(slope: float) -> Any:
    """C_z of exactly ∝ λ^slope up to 50 lags, flat above (a noise-free broken line)."""
    k = np.arange(1, 2000)
    return _hdc(k * 1e-4, np.minimum(k, 50) ** slope * 1e-8, np.arange(2000, 1, -1))


def _broken_psd(slope: float) -> Any:
    m = np.arange(1, 5001)
    return _psd(m * 2.0, np.maximum(m, 50.0) ** slope)


def _gap(n: int, at: int, length: int) -> np.ndarray:
    z = np.sin(np.arange(n) * 0.3) * 1e-3
    z[at : at + length] = np.nan
    return z


EMPTY = np.array([], dtype=np.float64)
NANS = np.full(16, NAN)
WITH_INF = np.array([0.0, 1e-3, INF, 2e-3])
WITH_NEG_INF = np.array([0.0, 1e-3, -INF, 2e-3])
ZERO_D = np.array(1e-3)
THREE_D = np.zeros((2, 3, 4)) + np.arange(4) * 1e-3
CONSTANT = np.full(4096, 0.3)
RAMP = np.arange(4096) * 1e-6
SINE = np.sin(np.arange(100.0)) * 1e-3
BAD_DTYPES = {
    "complex": np.zeros(8, complex),
    "object": np.array([1e-3, "a", None, 2], dtype=object),
    "str": np.array(["1e-3", "2e-3"]),
    "bool": np.ones(8, bool),
}

# ------------------------------------------------------------------------------------------
# The table: (function, id, call, exception, message pattern, xfail reason)
# ------------------------------------------------------------------------------------------

CASES: list[Any] = []
COVERED: set[str] = set()


def case(
    fn: str,
    id: str,
    call: Callable[[], Any],
    kind: type[BaseException] | tuple[type[BaseException], ...] = Bad,
    match: str | None = None,
    *,
    xfail: str | None = None,
) -> None:
    COVERED.add(fn)
    marks = [pytest.mark.xfail(strict=True, reason=xfail)] if xfail else []
    CASES.append(pytest.param(call, kind, match, id=f"{fn}-{id}", marks=marks))


def profile_cases(
    fn: str, call: Callable[[Any], Any], name: str = "z", *, any_shape: bool = False
) -> None:
    """The array defects every function taking heights must refuse, naming ``name`` (a
    regular expression); ``any_shape`` for optional samples whose shape does not matter
    (``Track(heights=...)``: None means a Gaussian φ)."""
    arg = rf"\b{name}\b"
    case(fn, "empty", lambda: call(EMPTY), D, arg)
    case(fn, "empty-rows", lambda: call(np.zeros((0, 5))), D, arg)
    case(fn, "all-nan", lambda: call(NANS), D, arg)
    case(fn, "plus-inf", lambda: call(WITH_INF), D, arg)
    case(fn, "minus-inf", lambda: call(WITH_NEG_INF), D, arg)
    if not any_shape:
        case(fn, "0d", lambda: call(ZERO_D), D, arg)
        case(fn, "3d", lambda: call(THREE_D), D, arg)
    for dtype, bad in BAD_DTYPES.items():
        case(fn, f"dtype-{dtype}", functools.partial(call, bad), D, arg)
    if not any_shape:
        case(fn, "none", lambda: call(None), D, arg)
    case(
        fn,
        "ragged-list",
        lambda: call([[1e-3, 2e-3], [3e-3]]),
        D,
        arg,
    )


def dx_cases(fn: str, call: Callable[[Any], Any], name: str = "dx") -> None:
    arg = rf"\b{name}\b"
    for id_, v in [("zero", 0.0), ("negative", -1e-4), ("nan", NAN), ("inf", INF)]:
        case(fn, f"{name}-{id_}", functools.partial(call, v), P, arg)
    case(fn, f"{name}-str", lambda: call("1e-4"), P, arg)
    case(fn, f"{name}-bool", lambda: call(True), P, arg)


hdc = rt.height_difference_correlation
Z10 = np.linspace(0.0, 1e-3, 10)

# height_difference_correlation -----------------------------------------------------------
profile_cases("hdc", lambda z: hdc(z, 1e-4))
dx_cases("hdc", lambda dx: hdc(Z10, dx))
case("hdc", "one-point", lambda: hdc(np.zeros(1), 1e-4), I, r"\bz\b.*at least 2")
case("hdc", "one-point-rows", lambda: hdc(np.zeros((3, 1)), 1e-4), I, r"\bz\b")
case("hdc", "no-finite-pair", lambda: hdc(np.array([1.0, NAN, NAN, NAN]), 1e-4), I, r"\bz\b")
for _id, _ml in [("zero", 0.0), ("below-dx", 1e-5), ("beyond-profile", 1.0), ("nan", NAN)]:
    case("hdc", f"max_lag-{_id}", functools.partial(hdc, Z10, 1e-4, max_lag=_ml), P, "max_lag")
case(
    "hdc",
    "max_lag-overflows-lag-count",
    lambda: hdc(Z10, 1e-300, max_lag=1e300),
    P,
    "max_lag",
)
for _id, _lags in [("zero", [0.0]), ("negative", [-1e-4]), ("beyond", [1.0]), ("nan", [NAN])]:
    case("hdc", f"lags-{_id}", functools.partial(hdc, Z10, 1e-4, lags=_lags), P, r"\blags\b")
case("hdc", "lags-empty", lambda: hdc(Z10, 1e-4, lags=[]), D, r"\blags\b")
case("hdc", "lags-2d", lambda: hdc(Z10, 1e-4, lags=np.full((2, 2), 1e-4)), D, r"\blags\b")
case("hdc", "lags-complex", lambda: hdc(Z10, 1e-4, lags=[1e-4 + 0j]), D, r"\blags\b")
case("hdc", "lags-unknown-word", lambda: hdc(Z10, 1e-4, lags="lin"), P, r"\blags\b")
for _id, _nl in [("zero", 0), ("negative", -3), ("float", 2.5)]:
    case(
        "hdc",
        f"n_lags-{_id}",
        functools.partial(hdc, Z10, 1e-4, lags="log", n_lags=_nl),
        P,
        "n_lags",
    )

# power_spectrum ----------------------------------------------------------------------------
psd = rt.power_spectrum
profile_cases("power_spectrum", lambda z: psd(z, 1e-4))
dx_cases("power_spectrum", lambda dx: psd(Z10, dx))
case("power_spectrum", "one-point", lambda: psd(np.zeros(1), 1e-4), I, r"\bz\b")
for _kw, _v in [("method", "fft"), ("window", "kaiser"), ("detrend", "quadratic")]:
    case("power_spectrum", f"{_kw}-unknown", functools.partial(psd, Z10, 1e-4, **{_kw: _v}), P, _kw)
for _id, _nps in [
    ("one", 1),
    ("zero", 0),
    ("negative", -4),
    ("float", 4.0),
    ("above-n", 11),
    ("huge", 10**15),
]:
    case(
        "power_spectrum",
        f"nperseg-{_id}",
        functools.partial(psd, Z10, 1e-4, method="welch", nperseg=_nps),
        P,
        "nperseg",
    )
case("power_spectrum", "nperseg-with-periodogram", lambda: psd(Z10, 1e-4, nperseg=4), P, "nperseg")
for _id, _nov in [("equal-nperseg", 4), ("negative", -1), ("huge", 10**15)]:
    case(
        "power_spectrum",
        f"noverlap-{_id}",
        functools.partial(psd, Z10, 1e-4, method="welch", nperseg=4, noverlap=_nov),
        P,
        "noverlap",
    )
case("power_spectrum", "max_gap-negative", lambda: psd(Z10, 1e-4, max_gap=-1), P, "max_gap")
case("power_spectrum", "max_gap-float", lambda: psd(Z10, 1e-4, max_gap=1.5), P, "max_gap")
case(
    "power_spectrum",
    "max_gap-huge",
    lambda: psd(Z10, 1e-4, max_gap=10**30),
    P,
    "max_gap",
)
for _id, _fr in [("above-1", 1.5), ("negative", -0.1), ("nan", NAN)]:
    case(
        "power_spectrum",
        f"max_bridged_fraction-{_id}",
        functools.partial(psd, Z10, 1e-4, max_bridged_fraction=_fr),
        P,
        "max_bridged_fraction",
    )
case(
    "power_spectrum",
    "periodogram-long-gap",
    lambda: psd(_gap(64, 20, 12), 1e-4),
    I,
    r"\bz\b.*dropout gap.*welch",
)
case(
    "power_spectrum",
    "periodogram-gap-at-start",
    lambda: psd(_gap(64, 0, 1), 1e-4),
    I,
    r"dropout gap",
)
case(
    "power_spectrum",
    "welch-no-clean-segment",
    lambda: psd(np.tile(_gap(16, 4, 3), 4), 1e-4, method="welch", nperseg=16, max_gap=2),
    I,
    r"\bz\b.*segments",
)
case(
    "power_spectrum",
    "too-many-bridged",
    lambda: psd(_gap(64, 10, 1), 1e-4, max_bridged_fraction=0.0),
    I,
    "max_bridged_fraction",
)

# fit_self_affine -------------------------------------------------------------------------
fit = rt.fit_self_affine
case("fit_self_affine", "none", lambda: fit(None), TypeError, r"\bhdc\b")
case("fit_self_affine", "array", lambda: fit(Z10), TypeError, r"\bhdc\b")
case("fit_self_affine", "constant-profile", lambda: fit(hdc(CONSTANT, 1e-4)), I, "roughness")
case("fit_self_affine", "zero-profile", lambda: fit(hdc(np.zeros(4096), 1e-4)), I, "roughness")
case("fit_self_affine", "ramp-no-plateau", lambda: fit(hdc(RAMP, 1e-4)), I, "plateau")
case(
    "fit_self_affine",
    "white-noise-no-power-law",
    lambda: fit(hdc(np.random.default_rng(0).normal(size=1000) * 1e-3, 1e-4)),
    I,
    "power law",
)
case("fit_self_affine", "too-short", lambda: fit(hdc(np.arange(5.0) * 1e-3, 1e-4)), I, "short")
case(
    "fit_self_affine",
    "too-smooth-d-below-2",
    lambda: fit(_broken_hdc(2.5), lag_range=(3e-4, 0.1)),
    I,
    r"outside \(2, 3\)",
)
case(
    "fit_self_affine",
    "decreasing-d-above-3",
    lambda: fit(_broken_hdc(-0.5), lag_range=(3e-4, 0.1)),
    I,
    r"outside \(2, 3\)",
)
for _id, _lr in [
    ("reversed", (1e-3, 1e-4)),
    ("zero-lo", (0.0, 1e-2)),
    ("one-value", (1e-4,)),
    ("nan", (1e-4, NAN)),
    ("word", "all"),
    ("none-pair", (None, None)),
]:
    case(
        "fit_self_affine",
        f"lag_range-{_id}",
        functools.partial(lambda lr: fit(rough_hdc(), lag_range=lr), _lr),
        P,
        "lag_range",
    )
case(
    "fit_self_affine",
    "lag_range-beyond-data",
    lambda: fit(rough_hdc(), lag_range=(10.0, 20.0)),
    I,
    "lag range",
)
case(
    "fit_self_affine",
    "lag_range-too-narrow",
    lambda: fit(rough_hdc(), lag_range=(1e-4, 1.1e-4)),
    I,
    "at least 6",
)
_K = np.arange(1, 20)
for _id, _obj, _kind, _arg in [
    ("negative-cz", _hdc(_K * 1e-4, -_K * 1e-8, _K), D, r"\bcz\b"),
    ("infinite-cz", _hdc(_K * 1e-4, np.full(19, INF), _K), D, r"\bcz\b"),
    ("complex-cz", _hdc(_K * 1e-4, _K * 1e-8 + 0j, _K), D, r"\bcz\b"),
    ("decreasing-lags", _hdc(_K[::-1] * 1e-4, _K * 1e-8, _K), D, r"\blag\b"),
    ("repeated-lags", _hdc(np.full(19, 1e-4), _K * 1e-8, _K), D, r"\blag\b"),
    ("zero-lag", _hdc((_K - 1) * 1e-4, _K * 1e-8, _K), D, r"\blag\b"),
    ("negative-lags", _hdc(-_K * 1e-4, _K * 1e-8, _K), D, r"\blag\b"),
    ("lengths-differ", _hdc(_K * 1e-4, _K[:-1] * 1e-8, _K), D, "lengths"),
    ("float-counts", _hdc(_K * 1e-4, _K * 1e-8, _K * 1.0), D, r"\bcount\b"),
    ("negative-counts", _hdc(_K * 1e-4, _K * 1e-8, -_K), D, r"\bcount\b"),
    ("zero-counts", _hdc(_K * 1e-4, _K * 1e-8, np.zeros(19, int)), I, r"\bcount\b"),
    ("empty", _hdc(EMPTY, EMPTY, np.array([], int)), D, r"\blag\b"),
    ("2d-lags", _hdc(np.ones((2, 2)), np.ones(4), np.ones(4, int)), D, r"\blag\b"),
    ("dx-zero", _hdc(_K * 1e-4, _K * 1e-8, _K, 0.0), P, r"\bdx\b"),
    ("dx-nan", _hdc(_K * 1e-4, _K * 1e-8, _K, NAN), P, r"\bdx\b"),
]:
    case("fit_self_affine", f"hdc-{_id}", functools.partial(fit, _obj), _kind, _arg)
if "model" in inspect.signature(fit).parameters:
    case("fit_self_affine", "model-unknown", lambda: fit(rough_hdc(), model="eq10"), P, "model")

# fit_self_affine_psd -----------------------------------------------------------------------
fitp = rt.fit_self_affine_psd
_FR = np.arange(5000) * 2.0
case("fit_self_affine_psd", "none", lambda: fitp(None), TypeError, r"\bpsd\b")
case("fit_self_affine_psd", "constant-profile", lambda: fitp(psd(CONSTANT, 1e-4)), I, r"\bpsd\b")
for _id, _obj, _kind, _arg in [
    ("flat-no-plateau", _psd(_FR, np.ones(5000)), I, "plateau"),
    ("zero", _psd(_FR, np.zeros(5000)), I, r"\bpsd\b"),
    ("all-nan", _psd(_FR, np.full(5000, NAN)), I, r"\bpsd\b"),
    ("negative", _psd(_FR, -np.ones(5000)), D, r"\bpsd\b"),
    ("infinite", _psd(_FR, np.full(5000, INF)), D, r"\bpsd\b"),
    ("negative-f", _psd(-_FR, np.ones(5000)), D, r"\bf\b"),
    ("nan-f", _psd(_FR + NAN, np.ones(5000)), D, r"\bf\b"),
    ("decreasing-f", _psd(_FR[::-1], np.ones(5000)), D, r"\bf\b"),
    ("lengths-differ", _psd(_FR, np.ones(4999)), D, "lengths"),
    ("too-few", _psd(_FR[:5], np.ones(5)), I, "at least 6"),
    ("empty", _psd(EMPTY, EMPTY), D, r"\bpsd\.f\b"),
    ("2d", _psd(_FR, np.ones((2, 2500))), D, r"\bpsd\.psd\b"),
    ("complex", _psd(_FR, np.ones(5000) + 0j), D, r"\bpsd\.psd\b"),
    ("too-smooth-d-below-2", _broken_psd(-3.5), I, r"outside \(2, 3\)"),
    ("too-rough-d-above-3", _broken_psd(-0.5), I, r"outside \(2, 3\)"),
]:
    case("fit_self_affine_psd", _id, functools.partial(fitp, _obj), _kind, _arg)
for _id, _fr, _kind in [
    ("zero-lo", (0, 100), P),
    ("reversed", (100, 10), P),
    ("inf", (INF, 1e7), P),
    ("beyond-data", (1e6, 1e7), I),
]:
    case(
        "fit_self_affine_psd",
        f"f_range-{_id}",
        functools.partial(lambda fr: fitp(_broken_psd(-2.0), f_range=fr), _fr),
        _kind,
        "f_range" if _kind is P else "frequency range",
    )

# height_distribution ---------------------------------------------------------------------
hd = rt.height_distribution
profile_cases("height_distribution", hd)
case("height_distribution", "constant", lambda: hd(np.ones(5)), I, r"\bz\b.*constant")
case("height_distribution", "one-finite", lambda: hd(np.array([1.0, NAN, NAN])), I, r"\bz\b")
for _id, _b in [
    ("zero", 0),
    ("negative", -1),
    ("above-2-26", 2**27),
    ("huge", 10**20),
    ("float", 2.5),
    ("str", "10"),
]:
    case("height_distribution", f"bins-{_id}", functools.partial(hd, SINE, bins=_b), P, "bins")
for _id, _r, _kind in [
    ("reversed", (1, 0), P),
    ("nan", (NAN, 1), P),
    ("scalar", 5, P),
    ("beyond-data", (100, 200), I),
]:
    case(
        "height_distribution", f"range-{_id}", functools.partial(hd, SINE, range=_r), _kind, "range"
    )

# summits -----------------------------------------------------------------------------------
sm = rt.summits
profile_cases("summits", lambda z: sm(z, 1e-4, 4e-4))
dx_cases("summits", lambda dx: sm(SINE, dx, 1e-3))
dx_cases("summits", lambda w: sm(SINE, 1e-4, w), name="window")
case("summits", "window-one-sample", lambda: sm(SINE, 1e-4, 1e-4), P, "window")
case("summits", "window-1.5-samples", lambda: sm(SINE, 1e-4, 1.4e-4), P, "window")
case("summits", "window-beyond-profile", lambda: sm(SINE, 1e-4, 1.0), P, "window")
case("summits", "window-1e300", lambda: sm(SINE, 1e-4, 1e300), P, "window")
case(
    "summits",
    "window-over-dx-overflows",
    lambda: sm(SINE, 1e-300, 1e300),
    P,
    "window",
)
case("summits", "one-summit", lambda: sm(SINE, 1e-4, 1e-2), I, r"\bz\b.*summit")
case("summits", "constant", lambda: sm(np.ones(100), 1e-4, 1e-3), I, r"\bz\b")
case("summits", "equal-summits", lambda: sm(np.tile([0.0, 1.0], 50), 1e-4, 2e-4), I, "same")

# detrend -----------------------------------------------------------------------------------
dt = rt.detrend
profile_cases("detrend", dt)
case("detrend", "kind-unknown", lambda: dt(SINE, kind="cubic"), P, r"\bkind\b")
case("detrend", "polynomial-without-degree", lambda: dt(SINE, kind="polynomial"), P, "degree")
for _id, _d in [("negative", -1), ("not-below-n", 5), ("above-32", 33), ("float", 2.0)]:
    case(
        "detrend",
        f"degree-{_id}",
        functools.partial(
            dt, np.zeros(5) if _id == "not-below-n" else np.zeros(50), kind="polynomial", degree=_d
        ),
        P,
        "degree",
    )
case("detrend", "degree-with-linear", lambda: dt(SINE, kind="linear", degree=1), P, "degree")
case("detrend", "plane-of-a-profile", lambda: dt(SINE, kind="plane"), D, r"\bz\b.*plane")
case("detrend", "plane-of-one-row", lambda: dt(np.zeros((1, 5)), kind="plane"), D, r"\bz\b")
case(
    "detrend",
    "plane-through-2-points",
    lambda: dt(np.array([[1.0, NAN], [NAN, 2.0]]), kind="plane"),
    I,
    r"\bz\b",
)
case("detrend", "line-through-1-point", lambda: dt(np.array([1.0, NAN, NAN])), I, r"\bz\b")
case(
    "detrend",
    "parabola-through-2-points",
    lambda: dt(np.array([1.0, 2.0, NAN, NAN]), kind="polynomial", degree=2),
    I,
    r"\bz\b",
)
case(
    "detrend",
    "line-of-one-point",
    lambda: dt(np.array([1.0])),
    I,
    r"\bz\b",
)
case(
    "detrend",
    "plane-of-one-column",
    lambda: dt(np.zeros((5, 1)), kind="plane"),
    D,
    r"\bz\b",
)

# despike -----------------------------------------------------------------------------------
dsp = rt.despike
profile_cases("despike", dsp)
for _id, _w in [("two", 2), ("even", 4), ("negative", -3), ("float", 3.0)]:
    case("despike", f"window-{_id}", functools.partial(dsp, SINE, window=_w), P, "window")
for _id, _t in [("zero", 0.0), ("negative", -1.0), ("nan", NAN), ("inf", INF)]:
    case("despike", f"threshold-{_id}", functools.partial(dsp, SINE, threshold=_t), P, "threshold")
for _id, _f in [("negative", -0.1), ("above-1", 1.1), ("nan", NAN)]:
    case("despike", f"floor-{_id}", functools.partial(dsp, SINE, floor=_f), P, "floor")
for _id, _mp in [("zero", 0), ("float", 1.5)]:
    case(
        "despike",
        f"max_passes-{_id}",
        functools.partial(dsp, SINE, max_passes=_mp),
        P,
        "max_passes",
    )

# synthesize_profile ------------------------------------------------------------------------
syn = rt.synthesize_profile


def _syn(**kw: Any) -> Any:
    args = {"D": 2.3, "xi_perp": 1e-3, "xi_par": 4e-3, "n": 256, "dx": 1e-4} | kw
    return syn(**args)


for _id, _d in [("2", 2.0), ("3", 3.0), ("1.5", 1.5), ("nan", NAN), ("inf", INF), ("str", "2.3")]:
    case("synthesize_profile", f"D-{_id}", functools.partial(_syn, D=_d), P, r"\bD\b")
for _name in ("xi_perp", "xi_par", "dx"):
    for _id, _v in [("zero", 0.0), ("negative", -1e-3), ("nan", NAN), ("inf", INF)]:
        case(
            "synthesize_profile", f"{_name}-{_id}", functools.partial(_syn, **{_name: _v}), P, _name
        )
case("synthesize_profile", "xi_perp-underflows", lambda: _syn(xi_perp=1e-300), P, "xi_perp")
for _id, _n in [("one", 1), ("zero", 0), ("negative", -5), ("float", 100.0)]:
    case("synthesize_profile", f"n-{_id}", functools.partial(_syn, n=_n), P, r"\bn\b")
case(
    "synthesize_profile",
    "n-beyond-64-bit",
    lambda: _syn(n=10**30),
    P,
    r"\bn\b",
)
case("synthesize_profile", "rows-x-n-too-large", lambda: _syn(n=2**40, rows=2**30), P, "rows")
for _id, _r in [("zero", 0), ("negative", -1), ("float", 1.5)]:
    case("synthesize_profile", f"rows-{_id}", functools.partial(_syn, rows=_r), P, "rows")
for _id, _s in [("negative", -1), ("2**64", 2**64), ("float", 1.5)]:
    case("synthesize_profile", f"seed-{_id}", functools.partial(_syn, seed=_s), P, "seed")
case("synthesize_profile", "model-unknown", lambda: _syn(model="eq7"), P, "model")

# Scan, load_scan, save_scan ----------------------------------------------------------------
profile_cases("Scan", lambda z: rt.Scan(z, dx=1e-4))
dx_cases("Scan", lambda dx: rt.Scan(SINE, dx=dx))
case("Scan", "dy-for-a-profile", lambda: rt.Scan(SINE, dx=1e-4, dy=1e-4), P, r"\bdy\b")
case("Scan", "dy-negative", lambda: rt.Scan(np.zeros((2, 3)), dx=1e-4, dy=-1.0), P, r"\bdy\b")


@functools.cache
def npy_file() -> str:
    """A valid .npy profile and a one-column text file, for the argument checks of load_scan
    (a module-level table cannot take the tmp_path fixture; removed at exit)."""
    import atexit
    import shutil
    import tempfile

    d = Path(tempfile.mkdtemp(prefix="rubbertrac-bad-input-"))
    atexit.register(shutil.rmtree, d, True)
    np.save(d / "ok.npy", SINE)
    (d / "one.txt").write_text("1.0\n2.0\n3.0\n")
    return str(d / "ok.npy")


def _load(**kw: Any) -> Any:
    return rt.load_scan(npy_file(), **({"dx": 1e-4} | kw))


dx_cases("load_scan", lambda dx: _load(dx=dx))
case("load_scan", "dy-negative", lambda: _load(dy=-1.0), P, r"\bdy\b")
case("load_scan", "dy-for-a-profile", lambda: _load(dy=1e-4), F, r"\bdy\b")
case("load_scan", "format-unknown", lambda: _load(format="tiff"), P, r"\bformat\b")
case("load_scan", "format-wrong", lambda: _load(format="x3p"), F, "zip")
case("load_scan", "length_unit-unknown", lambda: _load(length_unit="furlong"), F, "unit")
case("load_scan", "length_unit-number", lambda: _load(length_unit=3), P, "length_unit")
case("load_scan", "skip_rows-negative", lambda: _load(skip_rows=-1), P, "skip_rows")
case("load_scan", "skip_rows-float", lambda: _load(skip_rows=1.5), P, "skip_rows")
case("load_scan", "mask-unknown", lambda: _load(mask="xyz"), P, r"\bmask\b")
case("load_scan", "mask-numbers", lambda: _load(mask=[1]), P, r"\bmask\b")
case(
    "load_scan",
    "columns-three",
    lambda: rt.load_scan(Path(npy_file()).with_name("one.txt"), dx=1e-4, columns=(0, 1, 2)),
    P,
    "columns",
)
case(
    "load_scan",
    "columns-out-of-range",
    lambda: rt.load_scan(Path(npy_file()).with_name("one.txt"), dx=1e-4, columns=5),
    F,
    "columns",
)
case(
    "load_scan",
    "dropout_values-words",
    lambda: _load(dropout_values=["a"]),
    P,
    "dropout_values",
)
case(
    "load_scan",
    "nan_tokens-numbers",
    lambda: _load(nan_tokens=[1]),
    P,
    "nan_tokens",
)
case(
    "load_scan",
    "delimiter-number",
    lambda: rt.load_scan(Path(npy_file()).with_name("one.txt"), dx=1e-4, delimiter=5),
    P,
    "delimiter",
)
case(
    "load_scan",
    "path-none",
    lambda: rt.load_scan(None),
    P,
    r"\bpath\b",
)
case("load_scan", "missing-file", lambda: rt.load_scan("/nonexistent/scan.dat"), FileNotFoundError)
case("load_scan", "a-directory", lambda: rt.load_scan(Path(npy_file()).parent), IsADirectoryError)
case(
    "save_scan",
    "scan-none",
    lambda: rt.save_scan(None, Path(npy_file()).with_name("x")),
    P,
    r"\bscan\b",
)
case(
    "save_scan",
    "scan-array",
    lambda: rt.save_scan(SINE, Path(npy_file()).with_name("x")),
    P,
    r"\bscan\b",
)
case(
    "save_scan",
    "path-none",
    lambda: rt.save_scan(rt.Scan(SINE, dx=1e-4), None),
    P,
    r"\bpath\b",
)
case(
    "save_scan",
    "missing-folder",
    lambda: rt.save_scan(rt.Scan(SINE, dx=1e-4), "/nonexistent/folder/x"),
    FileNotFoundError,
)

# Track, Track.from_scan ----------------------------------------------------------------------
for _id, _d in [("2", 2.0), ("3", 3.0), ("1.5", 1.5), ("nan", NAN), ("str", "2.3")]:
    case("Track", f"D-{_id}", functools.partial(rt.Track, _d, 1e-3, 4e-3), P, r"\bD\b")
case("Track", "xi_perp-zero", lambda: rt.Track(2.3, 0.0, 4e-3), P, "xi_perp")
case("Track", "xi_perp-negative", lambda: rt.Track(2.3, -1e-3, 4e-3), P, "xi_perp")
case("Track", "xi_par-inf", lambda: rt.Track(2.3, 1e-3, INF), P, "xi_par")
case("Track", "xi_par-nan", lambda: rt.Track(2.3, 1e-3, NAN), P, "xi_par")
profile_cases("Track", lambda h: rt.Track(2.3, 1e-3, 4e-3, heights=h), "heights", any_shape=True)
case(
    "Track",
    "heights-constant",
    lambda: rt.Track(2.3, 1e-3, 4e-3, heights=[1.0, 1.0, 1.0]),
    I,
    r"^heights\b",
)
case(
    "Track",
    "heights-one-value",
    lambda: rt.Track(2.3, 1e-3, 4e-3, heights=[1.0]),
    I,
    r"^heights\b",
)
for _id, _kw in [
    ("summit_scale-zero", {"summit_scale": 0.0}),
    ("summit_scale-negative", {"summit_scale": -1.0}),
    ("summit_shift-nan", {"summit_shift": NAN}),
    ("summit_shift-inf", {"summit_shift": INF}),
]:
    case("Track", _id, functools.partial(rt.Track, 2.3, 1e-3, 4e-3, **_kw), P, _id.split("-")[0])

fs = rt.Track.from_scan
profile_cases("Track.from_scan", lambda z: fs(z, 1e-4), name="(z|scan)")
dx_cases("Track.from_scan", lambda dx: fs(rough(), dx))
case("Track.from_scan", "array-without-dx", lambda: fs(rough()), P, r"\bdx\b")
case("Track.from_scan", "dx-with-a-scan", lambda: fs(rt.Scan(rough(), dx=1e-4), 1e-4), P, r"\bdx\b")
case(
    "Track.from_scan",
    "scan-dx-negative",
    lambda: fs(type("S", (), {"z": rough(), "dx": -1.0})()),
    P,
    r"scan\.dx",
)
case("Track.from_scan", "not-a-scan-int", lambda: fs(42, 1e-4), D, r"\bscan\b")
case("Track.from_scan", "constant", lambda: fs(CONSTANT, 1e-4), I, r"\bz\b")
case("Track.from_scan", "two-points", lambda: fs(np.arange(2.0), 1e-4), I, r"\bz\b")
case("Track.from_scan", "too-short-for-the-fit", lambda: fs(np.arange(10.0), 1e-4), I, "short")
case("Track.from_scan", "missing-file", lambda: fs("/nonexistent/scan.dat"), FileNotFoundError)
case("Track.from_scan", "npy-without-dx", lambda: fs(npy_file()), F, "dx")
case("Track.from_scan", "n_lags-below-8", lambda: fs(rough(), 1e-4, n_lags=3), P, "n_lags")
case("Track.from_scan", "despike-word", lambda: fs(rough(), 1e-4, despike="yes"), P, "despike")
case(
    "Track.from_scan",
    "despike-unknown-option",
    lambda: fs(rough(), 1e-4, despike={"windw": 3}),
    P,
    "despike",
)
case(
    "Track.from_scan",
    "despike-bad-option",
    lambda: fs(rough(), 1e-4, despike={"window": 4}),
    P,
    "window",
)
case(
    "Track.from_scan",
    "detrend-unknown",
    lambda: fs(rough(), 1e-4, detrend="cubic"),
    P,
    r"\bdetrend\b",
)
case(
    "Track.from_scan",
    "detrend-polynomial-without-degree",
    lambda: fs(rough(), 1e-4, detrend="polynomial"),
    P,
    "degree",
)
case(
    "Track.from_scan",
    "detrend-plane-of-a-profile",
    lambda: fs(rough(), 1e-4, detrend="plane"),
    D,
    "plane",
)
case("Track.from_scan", "degree-with-linear", lambda: fs(rough(), 1e-4, degree=2), P, "degree")
case(
    "Track.from_scan",
    "summit_window-zero",
    lambda: fs(rough(), 1e-4, summit_window=0.0),
    P,
    "summit_window",
)
case(
    "Track.from_scan",
    "summit_window-beyond-profile",
    lambda: fs(rough(), 1e-4, summit_window=1.0, model="eq8"),
    I,
    "summit window",
)
case(
    "Track.from_scan",
    "summit_window-one-sample",
    lambda: fs(rough(), 1e-4, summit_window=1e-5, model="eq8"),
    P,
    "summit_window",
)
case("Track.from_scan", "bins-zero", lambda: fs(rough(), 1e-4, bins=0), P, "bins")
case(
    "Track.from_scan",
    "lag_range-reversed",
    lambda: fs(rough(), 1e-4, lag_range=(1e-2, 1e-3)),
    P,
    "lag_range",
)

# SelfAffine ----------------------------------------------------------------------------------
fd = rt.SelfAffine.from_descriptors
for _id, _d in [("2", 2.0), ("3", 3.0), ("1.5", 1.5), ("nan", NAN), ("bool", True)]:
    case(
        "SelfAffine.from_descriptors",
        f"D-{_id}",
        functools.partial(fd, _d, 1e-3, 4e-3),
        P,
        r"\bD\b",
    )
case("SelfAffine.from_descriptors", "xi_perp-zero", lambda: fd(2.3, 0.0, 4e-3), P, "xi_perp")
case("SelfAffine.from_descriptors", "xi_perp-inf", lambda: fd(2.3, INF, 4e-3), P, "xi_perp")
case("SelfAffine.from_descriptors", "xi_par-negative", lambda: fd(2.3, 1e-3, -4e-3), P, "xi_par")
case("SelfAffine.from_descriptors", "xi_par-str", lambda: fd(2.3, 1e-3, "4e-3"), P, "xi_par")
if "model" in inspect.signature(fs).parameters:
    case("Track.from_scan", "model-unknown", lambda: fs(rough(), 1e-4, model="eq7"), P, "model")
if "model" in inspect.signature(fd).parameters:
    case(
        "SelfAffine.from_descriptors",
        "model-unknown",
        lambda: fd(2.3, 1e-3, 4e-3, model="eq7"),
        P,
        "model",
    )
case(
    "SelfAffine",
    "negative-standard-error",
    lambda: rt.SelfAffine(2.3, 1e-3, 4e-3, D_err=-1.0),
    P,
    "D_err",
)
_SA = rt.SelfAffine.from_descriptors(2.3, 1e-3, 4e-3)
for _meth, _arg in [("hdc", "lag"), ("psd", "f")]:
    _m = getattr(_SA, _meth)
    for _id, _v in [
        ("negative", -1e-3),
        ("negative-in-array", [1e-3, -1e-3]),
        ("minus-inf", -INF),
        ("negative-2d", np.array([[1.0, -2.0]])),
    ]:
        case(f"SelfAffine.{_meth}", _id, functools.partial(_m, _v), P, rf"\b{_arg}\b")
    for _id, _v, _what in [
        ("str", "abc", "a plain ValueError 'could not convert string to float'"),
        ("complex", 1e-3 + 1j, "TypeError 'float() argument must be ... not complex'"),
        ("none", None, "array(nan), silently"),
    ]:
        case(
            f"SelfAffine.{_meth}",
            _id,
            functools.partial(_m, _v),
            P,
            rf"\b{_arg}\b",
        )

# WLF, Arrhenius, ShiftTable ----------------------------------------------------------------
for _id, _args, _name in [
    ("c1-zero", (0.0, 51.6, 20.0), "c1"),
    ("c1-nan", (NAN, 51.6, 20.0), "c1"),
    ("c2-negative", (17.44, -51.6, 20.0), "c2"),
    ("c2-inf", (17.44, INF, 20.0), "c2"),
    ("t_ref-nan", (17.44, 51.6, NAN), "t_ref"),
    ("t_ref-below-absolute-zero", (17.44, 51.6, -300.0), "t_ref"),
    ("c1-str", ("17", 51.6, 20.0), "c1"),
]:
    case("WLF", _id, functools.partial(rt.WLF, *_args), P, _name)
_WLF = rt.WLF(17.44, 51.5, -50.0)
case("WLF", "log_at-at-singularity", lambda: _WLF.log_at(-101.5), D, "singularity")
case("WLF", "log_at-below-singularity", lambda: _WLF.log_at([0.0, -150.0]), D, "singularity")
case("WLF", "log_at-nan", lambda: _WLF.log_at(NAN), D, r"\bT\b")
case("WLF", "log_at-str", lambda: _WLF.log_at("hot"), D, r"\bT\b")
case("WLF", "with_reference-at-singularity", lambda: _WLF.with_reference(-101.5), D, "t_ref")
for _id, _args, _name in [
    ("activation_energy-zero", (0.0, 20.0), "activation_energy"),
    ("activation_energy-nan", (NAN, 20.0), "activation_energy"),
    ("t_ref-inf", (8e4, INF), "t_ref"),
    ("t_ref-absolute-zero", (8e4, -273.15), "t_ref"),
]:
    case("Arrhenius", _id, functools.partial(rt.Arrhenius, *_args), P, _name)
case("Arrhenius", "log_at-below-absolute-zero", lambda: rt.Arrhenius(8e4, 20).log_at(-300), D)
for _id, _t, _l, _kind, _name in [
    ("one-row", [20.0], [0.0], I, "temperature"),
    ("empty", [], [], D, "temperature"),
    ("duplicate", [0.0, 0.0, 10.0], [1.0, 0.5, 0.0], D, "temperature"),
    ("non-monotone", [0.0, 20.0, 10.0], [1.0, 0.5, 0.0], D, "temperature"),
    ("nan-temperature", [0.0, NAN], [1.0, 0.0], D, "temperature"),
    ("inf-log_at", [0.0, 10.0], [INF, 0.0], D, "log_at"),
    ("lengths", [0.0, 10.0, 20.0], [1.0, 0.0], D, "log_at"),
    ("2d", [[0.0, 10.0]], [[1.0, 0.0]], D, "temperature"),
]:
    case("ShiftTable", _id, functools.partial(rt.ShiftTable, _t, _l), _kind, _name)
_TABLE = rt.ShiftTable([0.0, 20.0, 40.0], [1.0, 0.0, -1.0])
case("ShiftTable", "log_at-outside", lambda: _TABLE.log_at([10.0, 50.0]), D, "outside")
case("ShiftTable", "with_reference-outside", lambda: _TABLE.with_reference(60.0), D, "t_ref")

# MasterCurve.from_table, MasterCurve.from_prony, MasterCurve evaluation ----------------------
_MW, _MG1, _MG2 = np.logspace(0, 3, 4), np.array([1e6, 2e6, 4e6, 8e6]), np.full(4, 1e5)
mt, mp = rt.MasterCurve.from_table, rt.MasterCurve.from_prony
for _id, _f, _g1, _g2, _kind, _name in [
    ("frequency-non-monotone", [1.0, 10.0, 5.0, 100.0], _MG1, _MG2, D, "frequency"),
    ("frequency-duplicate", [1.0, 10.0, 10.0, 100.0], _MG1, _MG2, D, "duplicate"),
    ("frequency-negative", -_MW, _MG1, _MG2, D, "frequency"),
    ("frequency-nan", [1.0, NAN, 5.0, 100.0], _MG1, _MG2, D, "frequency"),
    ("frequency-empty", EMPTY, EMPTY, EMPTY, D, "frequency"),
    ("frequency-one", [1.0], [1e6], [1e5], I, "frequency"),
    ("storage-negative", _MW, -_MG1, _MG2, D, "storage"),
    ("storage-zero", _MW, 0 * _MG1, _MG2, D, "storage"),
    ("loss-nan", _MW, _MG1, [1e5, NAN, 1e5, 1e5], D, "loss"),
    ("loss-inf", _MW, _MG1, [1e5, INF, 1e5, 1e5], D, "loss"),
    ("loss-length", _MW, _MG1, _MG2[:3], D, "loss"),
    ("storage-complex", _MW, _MG1 + 1j, _MG2, D, "storage"),
    ("frequency-2d", _MW[None], _MG1, _MG2, D, "frequency"),
]:
    case(
        "MasterCurve.from_table",
        _id,
        functools.partial(mt, _f, _g1, _g2, t_ref=20.0),
        _kind,
        _name,
    )
for _id, _kw, _kind, _name in [
    ("unit-unknown", {"unit": "kHz"}, P, "unit"),
    ("unit-none", {"unit": None}, P, "unit"),
    ("modulus-unknown", {"modulus": "bulk"}, P, "modulus"),
    ("extrapolate-str", {"extrapolate": "yes"}, P, "extrapolate"),
    ("t_ref-nan", {"t_ref": NAN}, P, "t_ref"),
    ("t_ref-str", {"t_ref": "20"}, P, "t_ref"),
    ("shift-str", {"shift": "WLF"}, P, "shift"),
    ("shift-other-t_ref", {"shift": rt.WLF(8.86, 101.6, 0.0)}, D, "shift"),
    ("shift-table-not-at-t_ref", {"shift": ([0.0, 40.0], [1.0, -0.5])}, D, "shift"),
    ("shift-table-not-covering-t_ref", {"shift": ([30.0, 40.0], [0.0, -0.5])}, D, "shift"),
]:
    case(
        "MasterCurve.from_table",
        _id,
        functools.partial(mt, _MW, _MG1, _MG2, **({"t_ref": 20.0} | _kw)),
        _kind,
        _name,
    )
case("MasterCurve.from_table", "t_ref-missing", lambda: mt(_MW, _MG1, _MG2), TypeError, "t_ref")
for _id, _g0, _g, _tau, _kind, _name in [
    ("g_inf-negative", -1.0, [1e6], [1.0], P, "g_inf"),
    ("g_inf-nan", NAN, [1e6], [1.0], P, "g_inf"),
    ("g_i-negative", 0.0, [-1e6], [1.0], D, "g_i"),
    ("g_i-nan", 0.0, [NAN], [1.0], D, "g_i"),
    ("g_i-all-zero", 0.0, [0.0], [1.0], D, "g_i"),
    ("tau_i-zero", 0.0, [1e6], [0.0], D, "tau_i"),
    ("tau_i-inf", 0.0, [1e6], [INF], D, "tau_i"),
    ("tau_i-length", 0.0, [1e6, 1e6], [1.0], D, "tau_i"),
    ("g_i-2d", 0.0, [[1e6]], [1.0], D, "g_i"),
]:
    case(
        "MasterCurve.from_prony", _id, functools.partial(mp, _g0, _g, _tau, t_ref=0.0), _kind, _name
    )
case("MasterCurve.from_prony", "shift-int", lambda: mp(1e6, [1e6], [1.0], t_ref=0, shift=3), P)
_MC = mp(1e6, [1e8, 1e7], [1e-6, 1e-3], t_ref=20.0, shift=rt.WLF(17.44, 51.5, 20.0))
_MT = mt(_MW, _MG1, _MG2, t_ref=20.0, unit="rad/s")
for _meth in ("storage", "loss", "modulus", "tan_delta", "loss_compliance", "evaluate"):
    for _id, _w, _t, _name in [
        ("omega-negative", -1.0, 20.0, "omega"),
        ("omega-zero", [1.0, 0.0], 20.0, "omega"),
        ("omega-nan", NAN, 20.0, "omega"),
        ("omega-str", "fast", 20.0, "omega"),
        ("T-inf", 1.0, INF, r"\bT\b"),
        ("T-at-singularity", 1.0, 20.0 - 51.5, "singularity"),
        ("shapes", np.ones(3), np.ones(2), "broadcast"),
    ]:
        case(
            "MasterCurve",
            f"{_meth}-{_id}",
            functools.partial(getattr(_MC, _meth), _w, _t),
            D,
            _name,
        )
    case(
        "MasterCurve",
        f"{_meth}-outside-table",
        functools.partial(getattr(_MT, _meth), 1e4, 20.0),
        D,
    )
    case(
        "MasterCurve", f"{_meth}-T-without-shift", functools.partial(getattr(_MT, _meth), 1, 30), D
    )
case("MasterCurve", "direct-construction", lambda: rt.MasterCurve(), TypeError, "from_table")
case("MasterCurve", "evaluate-quantities", lambda: _MC.evaluate(1.0, 20.0, quantities=["x"]), P)
_KR = rt.Kraus(0.02, storage_ratio=0.4, loss_peak_ratio=2.0)
case("MasterCurve.with_payne", "not-kraus", lambda: _MC.with_payne(0.5, 0.1), P, "payne")
case("MasterCurve.with_payne", "amplitude-neg", lambda: _MC.with_payne(_KR, -1.0), P, "amplitude")
case("MasterCurve.with_payne", "amplitude-inf", lambda: _MC.with_payne(_KR, INF), P, "amplitude")
for _id, _kw, _name in [
    ("gamma_c-zero", {"gamma_c": 0.0}, "gamma_c"),
    ("gamma_c-nan", {"gamma_c": NAN}, "gamma_c"),
    ("storage_ratio-zero", {"storage_ratio": 0.0}, "storage_ratio"),
    ("storage_ratio-above-1", {"storage_ratio": 1.01}, "storage_ratio"),
    ("loss_peak_ratio-below-1", {"loss_peak_ratio": 0.5}, "loss_peak_ratio"),
    ("m-negative", {"m": -0.5}, "m must"),
    ("reference-nan", {"reference_amplitude": NAN}, "reference_amplitude"),
]:
    _args: dict[str, Any] = {"gamma_c": 0.02, "storage_ratio": 0.4, "loss_peak_ratio": 2.0}
    _args.update(_kw)
    case("Kraus", _id, functools.partial(rt.Kraus, **_args), P, _name)
case("Kraus", "factor-negative-amplitude", lambda: _KR.loss_factor([0.1, -0.1]), D, "amplitude")
case("Kraus", "factor-nan", lambda: _KR.storage_factor(NAN), D, "amplitude")
_KG = np.logspace(-4, -1, 8)
case("KrausFit", "lengths", lambda: rt.Kraus.fit(_KG, np.ones(7), np.ones(8)), D, "lengths")
case("KrausFit", "zero-amplitude", lambda: rt.Kraus.fit(_KG * 0, np.ones(8), np.ones(8)), D)
case("KrausFit", "nan", lambda: rt.Kraus.fit(_KG, np.full(8, NAN), np.ones(8)), D, "storage")
case("KrausFit", "few", lambda: rt.Kraus.fit(_KG[:4], np.ones(4), np.ones(4)), I, "distinct")
case("KrausFit", "rising", lambda: rt.Kraus.fit(_KG, 1 + _KG, np.ones(8)), D, "Kraus shape")
_DMA = functools.partial(rt.load_dma, rt.example_path("pyvisco-master"))
_DF = rt.DmaFormatError
case("load_dma", "missing-file", lambda: rt.load_dma("/nonexistent/dma.csv"), _DF, "no such file")
case("load_dma", "modulus-unknown", lambda: _DMA(modulus="bulk"), P, "modulus")
case("load_dma", "columns-role", lambda: _DMA(columns={"speed": "f"}), P, "role")
case("load_dma", "units-role", lambda: _DMA(units={"speed": "Hz"}), P, "role")
case("load_dma", "units-unknown", lambda: _DMA(units={"storage": "psi"}), _DF, "unknown unit")
case("load_dma", "units-wrong-kind", lambda: _DMA(units={"frequency": "MPa"}), _DF, "frequency")
case("load_dma", "column-missing", lambda: _DMA(columns={"loss": "G''"}), _DF, "no column")
case(
    "load_shift_factors",
    "not-shifts",
    lambda: rt.load_shift_factors(rt.example_path("pyvisco-master")),
    _DF,
    "log_aT",
)
case("load_shift_factors", "missing", lambda: rt.load_shift_factors("/none.csv"), _DF, "no such")
case("DmaData", "no-t_ref", lambda: _DMA().master_curve(), P, "t_ref")
case("DmaData", "duplicates", lambda: _DMA().master_curve(t_ref=0, duplicates="x"), P, "dupl")
case("DmaData", "refuse-dupl", lambda: _DMA().master_curve(t_ref=0, duplicates="error"), D)
case(
    "representative_compound",
    "below-valid-range",
    lambda: rt.representative_compound().loss(1.0, -120.0),
    D,
    "valid range",
)
case(
    "representative_compound",
    "negative-strain",
    lambda: rt.representative_compound(strain_amplitude=-0.1),
    P,
    "amplitude",
)
case(
    "MasterCurve.with_temperature_range",
    "t_ref-outside",
    lambda: rt.representative_compound().with_temperature_range(30.0, 40.0),
    D,
    "temperature_range",
)
case(
    "MasterCurve.with_temperature_range",
    "nan",
    lambda: rt.representative_compound().with_temperature_range(NAN, 40.0),
    P,
    r"\blo\b",
)

# MasterCurve.fit_prony, MasterCurve.from_isotherms, WLF.fit, Arrhenius.fit -----------------
_PW = np.logspace(0, 3, 7)
_PG1, _PG2 = 1e6 * _PW**0.2, 1e5 * _PW**0.1
mf = rt.MasterCurve.fit_prony
for _id, _args, _kw, _kind, _name in [
    ("terms_per_decade-zero", (_PW, _PG1, _PG2), {"terms_per_decade": 0.0}, P, "terms_per_decade"),
    ("terms_per_decade-nan", (_PW, _PG1, _PG2), {"terms_per_decade": NAN}, P, "terms_per_decade"),
    ("terms_per_decade-11", (_PW, _PG1, _PG2), {"terms_per_decade": 11.0}, P, "terms_per_decade"),
    ("terms_per_decade-str", (_PW, _PG1, _PG2), {"terms_per_decade": "2"}, P, "terms_per_decade"),
    ("loss_weight-negative", (_PW, _PG1, _PG2), {"loss_weight": -1.0}, P, "loss_weight"),
    ("loss_weight-nan", (_PW, _PG1, _PG2), {"loss_weight": NAN}, P, "loss_weight"),
    ("frequency-non-monotone", (_PW[[0, 2, 1, 3, 4, 5, 6]], _PG1, _PG2), {}, D, "frequency"),
    ("frequency-duplicate", (_PW[[0, 1, 1, 3, 4, 5, 6]], _PG1, _PG2), {}, D, "duplicate"),
    ("frequency-nan", (np.r_[NAN, _PW[1:]], _PG1, _PG2), {}, D, "frequency"),
    ("storage-negative", (_PW, -_PG1, _PG2), {}, D, "storage"),
    ("loss-nan", (_PW, _PG1, np.r_[NAN, _PG2[1:]]), {}, D, "loss"),
    ("loss-missing", (_PW, _PG1), {}, P, "storage and loss"),
    ("two-points", (_PW[:2], _PG1[:2], _PG2[:2]), {}, I, "frequency"),
    ("unit-unknown", (_PW, _PG1, _PG2), {"unit": "kHz"}, P, "unit"),
    ("modulus-unknown", (_PW, _PG1, _PG2), {"modulus": "bulk"}, P, "modulus"),
    ("t_ref-missing", (_PW, _PG1, _PG2), {"t_ref": None}, P, "t_ref"),
    ("t_ref-nan", (_PW, _PG1, _PG2), {"t_ref": NAN}, P, "t_ref"),
    ("shift-other-t_ref", (_PW, _PG1, _PG2), {"shift": rt.WLF(8.86, 101.6, 50.0)}, D, "shift"),
    ("prony-curve", (mp(1e6, [1e7], [1.0], t_ref=0.0),), {}, P, "table"),
]:
    case(
        "MasterCurve.fit_prony",
        _id,
        functools.partial(mf, *_args, **({"t_ref": 0.0} | _kw)),
        _kind,
        _name,
    )

# two isotherms of four points: 0 °C and 10 °C, 1–1000 Hz
_IF = np.tile(np.logspace(0, 3, 4), 2)
_IT = np.repeat([0.0, 10.0], 4)
_IG1, _IG2 = 1e6 * _IF**0.3 * (1 + _IT / 100), 1e5 * _IF**0.2
mi = rt.MasterCurve.from_isotherms


def _iso(**kw: Any) -> Any:
    a = {"frequency": _IF, "storage": _IG1, "loss": _IG2, "temperature": _IT, "t_ref": 0.0} | kw
    return mi(a.pop("frequency"), a.pop("storage"), a.pop("loss"), a.pop("temperature"), **a)


for _id, _kw, _kind, _name in [
    ("frequency-non-monotone", {"frequency": _IF[[0, 2, 1, 3, 4, 5, 6, 7]]}, D, "non-monotone"),
    ("frequency-duplicate", {"frequency": _IF[[0, 1, 1, 3, 4, 5, 6, 7]]}, D, "duplicate"),
    ("frequency-zero", {"frequency": np.r_[0.0, _IF[1:]]}, D, "frequency"),
    ("storage-negative", {"storage": -_IG1}, D, "storage"),
    ("loss-nan", {"loss": np.r_[NAN, _IG2[1:]]}, D, "loss"),
    ("loss-inf", {"loss": np.r_[INF, _IG2[1:]]}, D, "loss"),
    ("temperature-nan", {"temperature": np.r_[NAN, _IT[1:]]}, D, "temperature"),
    ("temperature-length", {"temperature": _IT[:7]}, D, "temperature"),
    ("temperature-str", {"temperature": "hot"}, D, "temperature"),
    (
        "frequency-empty",
        {"frequency": EMPTY, "storage": EMPTY, "loss": EMPTY, "temperature": EMPTY},
        D,
        "frequency",
    ),
    ("one-isotherm", {"temperature": np.zeros(8)}, I, "temperature"),
    (
        "isotherm-of-two-points",
        {"temperature": np.r_[0.0, 0.0, 5.0, 5.0, 10.0, 10.0, 10.0, 10.0]},
        I,
        "frequency",
    ),
    ("isotherm-drifting", {"temperature": np.arange(8) * 0.9}, D, "temperature"),
    ("t_ref-outside", {"t_ref": 20.0}, D, "t_ref"),
    ("t_ref-nan", {"t_ref": NAN}, P, "t_ref"),
    ("unit-unknown", {"unit": "kHz"}, P, "unit"),
    ("modulus-unknown", {"modulus": "bulk"}, P, "modulus"),
    ("vertical-unknown", {"vertical": "rouse"}, P, "vertical"),
    ("vertical-true", {"vertical": True}, P, "vertical"),
    ("shift_on-unknown", {"shift_on": "tan_delta"}, P, "shift_on"),
    ("extrapolate-str", {"extrapolate": "yes"}, P, "extrapolate"),
    ("temperature_tolerance-zero", {"temperature_tolerance": 0.0}, P, "temperature_tolerance"),
    ("min_overlap-negative", {"min_overlap": -1.0}, P, "min_overlap"),
    ("min_overlap-too-long", {"min_overlap": 5.0}, I, "min_overlap"),
    ("merge_decades-negative", {"merge_decades": -0.1}, P, "merge_decades"),
    ("shift-other-t_ref", {"shift": rt.WLF(8.86, 101.6, 20.0)}, D, "shift"),
    ("shift-str", {"shift": "WLF"}, P, "shift"),
]:
    case("MasterCurve.from_isotherms", _id, functools.partial(_iso, **_kw), _kind, _name)

_FT = np.array([-20.0, 0.0, 20.0, 40.0, 60.0])
_FL = np.array([3.0, 1.2, 0.0, -1.0, -1.8])
for _law in (rt.WLF, rt.Arrhenius):
    _n = _law.__name__
    for _id, _t, _l, _kw, _kind, _name in [
        ("temperature-nan", np.r_[NAN, _FT[1:]], _FL, {}, D, "temperature"),
        ("log_at-inf", _FT, np.r_[INF, _FL[1:]], {}, D, "log_at"),
        ("lengths", _FT, _FL[:4], {}, D, "log_at"),
        ("empty", EMPTY, EMPTY, {}, D, "temperature"),
        ("one-temperature", _FT[2:3], _FL[2:3], {}, I, "temperature"),
        ("t_ref-nan", _FT, _FL, {"t_ref": NAN}, P, "t_ref"),
        ("t_ref-not-in-data", _FT, _FL + 0.5, {}, P, "t_ref"),
        ("rising", _FT, -_FL, {}, rt.ConvergenceError, "not"),
    ]:
        case(f"{_n}.fit", _id, functools.partial(_law.fit, _t, _l, **_kw), _kind, _name)
case(
    "WLF.fit",
    "linear-in-T",
    lambda: rt.WLF.fit(_FT, -0.05 * (_FT - 20.0)),
    rt.ConvergenceError,
    "C2",
)
case("WLF.fit", "two-temperatures", lambda: rt.WLF.fit(_FT[1:4], _FL[1:4]), I, "temperature")

# BrushTire, GeneralBrushTire, f1, f2_published, slip kinematics (tire) ----------------------
_BT = (4000.0, 0.15, 0.2, 3e7)
_BTK = {"mu0": 1.0, "mu_s": 1.2, "n": 0.2}
for _i, _arg in enumerate(("load", "contact_length", "width", "kx")):
    for _id, _v in [("zero", 0.0), ("negative", -1.0), ("nan", NAN), ("inf", INF), ("str", "1")]:
        _args = list(_BT)
        _args[_i] = _v
        case("BrushTire", f"{_arg}-{_id}", functools.partial(rt.BrushTire, *_args, **_BTK), P, _arg)
        case(
            "GeneralBrushTire",
            f"{_arg}-{_id}",
            functools.partial(rt.GeneralBrushTire, *_args, mu=lambda p: 1.0 + 0 * p, mu_s=1.0),
            P,
            _arg,
        )
for _arg, _v, _id in [
    ("mu0", 0.0, "zero"),
    ("mu0", NAN, "nan"),
    ("mu_s", -1.0, "negative"),
    ("mu_s", INF, "inf"),
    ("n", -0.1, "negative"),
    ("n", 1.0, "one"),
    ("n", 1.5, "above-one"),
    ("n", NAN, "nan"),
    ("n", "0.2", "str"),
]:
    case(
        "BrushTire",
        f"{_arg}-{_id}",
        functools.partial(rt.BrushTire, *_BT, **(_BTK | {_arg: _v})),
        P,
        rf"\b{_arg}\b",
    )
case("BrushTire", "mu0-missing", lambda: rt.BrushTire(*_BT, mu_s=1.0), TypeError, "mu0")
case(
    "BrushTire",
    "derived-underflow",
    lambda: rt.BrushTire(1e-300, 0.15, 0.2, 1e300, mu0=1.0, mu_s=1.0),
    P,
    "S\\*_aC",
)
_TIRE = rt.BrushTire(*_BT, **_BTK)
_GT = rt.GeneralBrushTire(*_BT, mu=lambda p: (p / 2e5) ** -0.2, mu_s=1.2)
for _id, _s, _kind in [
    ("negative", [0.1, -0.1], D),
    ("above-one", 1.0 + 1e-12, D),
    ("nan", [NAN], D),
    ("inf", [INF], D),
    ("empty", EMPTY, D),
    ("str", "0.1", D),
    ("complex", np.array([0.1 + 1j]), D),
    ("object", np.array([0.1, None], dtype=object), D),
]:
    case("BrushTire", f"curve-slip-{_id}", functools.partial(_TIRE.curve, _s), _kind, "slip")
    case("GeneralBrushTire", f"curve-slip-{_id}", functools.partial(_GT.curve, _s), _kind, "slip")
    case("adhesional_slip", f"slip-{_id}", functools.partial(rt.adhesional_slip, _s), _kind, "slip")
    case(
        "slip_shares",
        f"slip-{_id}",
        functools.partial(rt.slip_shares, _s, 20.0, 0.05),
        _kind,
        "slip",
    )
for _fn, _call in [
    ("f1", lambda a: rt.f1(a, 1.2)),
    ("f2_published", lambda a: rt.f2_published(a, 1.2, 0.3)),
]:
    for _id, _a in [("negative", [-0.1]), ("above-one", [1.5]), ("nan", [NAN]), ("empty", EMPTY)]:
        case(_fn, f"alpha_s-{_id}", functools.partial(_call, _a), D, "alpha_s")
    for _id, _g in [("zero", 0.0), ("negative", -1.0), ("nan", NAN), ("inf", INF)]:
        _gcall = (
            (lambda g: rt.f1([0.5], g))
            if _fn == "f1"
            else (lambda g: rt.f2_published([0.5], g, 0.3))
        )
        case(_fn, f"gamma-{_id}", functools.partial(_gcall, _g), P, "gamma")
for _id, _n in [("negative", -0.5), ("one", 1.0), ("nan", NAN)]:
    case(
        "f2_published", f"n-{_id}", functools.partial(rt.f2_published, [0.5], 1.0, _n), P, r"\bn\b"
    )
_PM = _TIRE.p_m
_PT = np.geomspace(1e-3, 1.0, 20) * _PM
for _id, _mu, _kw, _kind, _name in [
    ("mu-returns-nan", lambda p: np.full_like(p, NAN), {}, D, r"\bmu\b"),
    ("mu-returns-negative", lambda p: -p, {}, D, r"\bmu\b"),
    ("mu-returns-zero", lambda p: 0 * p, {}, D, r"\bmu\b"),
    ("mu-returns-wrong-shape", lambda p: np.ones(3), {}, D, r"\bmu\b"),
    ("mu-returns-str", lambda p: "x", {}, D, r"\bmu\b"),
    ("mu-not-a-law", 3.0, {}, P, r"\bmu\b"),
    ("mu-table-short", (_PT[:5], np.ones(5)), {}, D, "p_m"),
    ("mu-table-decreasing", (_PT[::-1], np.ones(20)), {}, D, "increasing"),
    ("mu-table-negative-pressure", (-_PT, np.ones(20)), {}, D, "pressure"),
    ("mu-table-lengths", (_PT, np.ones(19)), {}, D, r"\bmu\b"),
    ("mu-table-nan", (_PT, np.r_[np.ones(19), NAN]), {}, D, r"\bmu\b"),
    ("mu-table-one-point", (_PT[-1:], np.ones(1)), {}, D, "pressure"),
    ("mu-table-with-speed", (_PT, np.ones(20)), {"vehicle_speed": 20.0}, P, "vehicle_speed"),
    ("mu-table-with-grid", (_PT, np.ones(20)), {"pressure_grid": _PT}, P, "pressure_grid"),
    ("vehicle_speed-zero", lambda p, v: 1 + 0 * p, {"vehicle_speed": 0.0}, P, "vehicle_speed"),
    ("vehicle_speed-nan", lambda p, v: 1 + 0 * p, {"vehicle_speed": NAN}, P, "vehicle_speed"),
    ("pressure_grid-short", lambda p: 1 + 0 * p, {"pressure_grid": _PT[:5]}, D, "pressure_grid"),
    (
        "pressure_grid-nan",
        lambda p: 1 + 0 * p,
        {"pressure_grid": np.r_[NAN, _PT]},
        D,
        "pressure_grid",
    ),
    ("mu_s-zero", lambda p: 1 + 0 * p, {"mu_s": 0.0}, P, "mu_s"),
]:
    case(
        "GeneralBrushTire",
        _id,
        functools.partial(rt.GeneralBrushTire, *_BT, mu=_mu, **({"mu_s": 1.0} | _kw)),
        _kind,
        _name,
    )
_GV = rt.GeneralBrushTire(
    *_BT, mu=lambda p, v: np.where(v > 5.0, NAN, 1.0 + 0 * p), mu_s=1.0, vehicle_speed=20.0
)
case("GeneralBrushTire", "mu-of-v-returns-nan", lambda: _GV.curve([0.1, 0.5]), D, r"\bmu\b")
case("GeneralBrushTire", "peak-points-few", lambda: _GT.peak(points=3), P, "points")
case("GeneralBrushTire", "peak-xtol-zero", lambda: _GT.peak(xtol=0.0), P, "xtol")
case("GeneralBrushTire", "peak-xtol-large", lambda: _GT.peak(xtol=0.5), P, "xtol")
for _id, _vx, _vc, _name in [
    ("vehicle_speed-zero", 0.0, 0.0, "vehicle_speed"),
    ("vehicle_speed-nan", NAN, 1.0, "vehicle_speed"),
    ("tread_base_speed-negative", 20.0, -1.0, "tread_base_speed"),
    ("tread_base_speed-above", 20.0, 25.0, "tread_base_speed"),
    ("tread_base_speed-inf", 20.0, INF, "tread_base_speed"),
    ("shapes", np.ones(3), np.ones(2), "broadcast"),
    ("empty", EMPTY, 1.0, "vehicle_speed"),
]:
    case("slip_from_speeds", _id, functools.partial(rt.slip_from_speeds, _vx, _vc), D, _name)
for _id, _v, _r, _name in [
    ("vehicle_speed-negative", -1.0, 0.05, "vehicle_speed"),
    ("deformation_ratio-negative", 20.0, -0.05, "deformation_ratio"),
    ("deformation_ratio-nan", 20.0, NAN, "deformation_ratio"),
    ("shapes", np.ones(3), np.ones(2), "broadcast"),
]:
    case("slip_shares", _id, functools.partial(rt.slip_shares, 0.1, _v, _r), D, _name)


# set_num_threads, example_path ---------------------------------------------------------------
case("set_num_threads", "above-4096", lambda: rt.set_num_threads(4097), P, "num_threads")
case("set_num_threads", "million", lambda: rt.set_num_threads(10**6), P, "num_threads")
for _id, _v, _what in [
    ("negative", -1, 'OverflowError "can\'t convert negative int to unsigned"'),
    ("beyond-64-bit", 10**30, "OverflowError 'int too big to convert'"),
    ("float", 1.5, "TypeError \"'float' object cannot be interpreted as an integer\""),
    ("str", "2", "TypeError \"'str' object cannot be interpreted as an integer\""),
    ("none", None, "TypeError \"'NoneType' object cannot be interpreted as an integer\""),
    ("bool", True, "nothing: True is taken as 1 thread"),
]:
    case(
        "set_num_threads",
        _id,
        functools.partial(rt.set_num_threads, _v),
        P,
        r"threads\b",
    )
for _id, _v in [("unknown", "captif-9"), ("none", None), ("int", 3), ("path", "data/x.dat")]:
    case("example_path", _id, functools.partial(rt.example_path, _v), P, r"\bname\b")
case(
    "example_path",
    "list",
    lambda: rt.example_path(["captif-0"]),
    P,
    r"\bname\b",
)


# gw, HeightDistribution, FrictionModel, tread_deformation_friction ----------------------------
_G = rt.HeightDistribution.gaussian()
HD = rt.HeightDistribution
for _id, _n in [("nan", NAN), ("negative", -0.5), ("inf", INF), ("str", "1.5"), ("bool", True)]:
    case("gw", f"n-{_id}", functools.partial(rt.gw, _n, 0.5, _G), P, r"\bn\b")
for _id, _t in [("nan", NAN), ("inf", [0.0, INF]), ("str", "a"), ("complex", 1j)]:
    case("gw", f"t-{_id}", functools.partial(rt.gw, 1.5, _t, _G), D, r"\bt\b")
case("gw", "distribution-none", lambda: rt.gw(1.5, 0.5, None), P, "distribution")
case("gw", "distribution-track", lambda: rt.gw(1.5, 0.5, rt.Track(2.3, 1e-3, 4e-3)), P)
case("HeightDistribution", "direct", lambda: HD(), TypeError, "gaussian")
case("HeightDistribution.gaussian", "extra-arg", lambda: HD.gaussian(1), TypeError)
for _id, _s in [("empty", []), ("nan", [0.0, NAN, 1.0]), ("inf", [0.0, INF]), ("str", ["a"])]:
    case("HeightDistribution.empirical", _id, functools.partial(HD.empirical, _s), D, "samples")
case("HeightDistribution.empirical", "constant", lambda: HD.empirical([2.0, 2.0, 2.0]), I)
case("HeightDistribution.empirical", "one-sample", lambda: HD.empirical([2.0]), I, "samples")
case(
    "HeightDistribution.empirical",
    "normalize-str",
    lambda: HD.empirical([1.0, 2.0], normalize="yes"),
    P,
    "normalize",
)
_E, _C = [0.0, 1.0, 2.0], [1.0, 2.0]
case("HeightDistribution.histogram", "edges-short", lambda: HD.histogram([0.0, 1.0], _C), D)
case("HeightDistribution.histogram", "edges-equal", lambda: HD.histogram([0, 1, 1], _C), D, "edge")
case("HeightDistribution.histogram", "edges-nan", lambda: HD.histogram([0, NAN, 2], _C), D)
case("HeightDistribution.histogram", "counts-negative", lambda: HD.histogram(_E, [1, -1]), D)
case("HeightDistribution.histogram", "counts-zero", lambda: HD.histogram(_E, [0, 0]), D, "counts")
case("HeightDistribution.histogram", "counts-empty", lambda: HD.histogram([0.0], []), D)
case("HeightDistribution.from_track", "not-a-track", lambda: HD.from_track(3.0), P, "track")
for _id, _a in [("scale-zero", (0.0, 0.0)), ("scale-nan", (NAN, 0.0)), ("shift-inf", (1.0, INF))]:
    case("HeightDistribution.affine", _id, functools.partial(_G.affine, *_a), P)

_TAU = np.logspace(-9, -2, 8)
_SBR = rt.MasterCurve.from_prony(
    1e6, 4e6 * _TAU**-0.2 / np.sum(_TAU**-0.2), _TAU, t_ref=20.0, shift=rt.WLF(8.86, 101.6, 20.0)
)
_TR = rt.Track(2.35, 1.18e-3, 4.2e-3)
FM = rt.FrictionModel
_FM = FM(_TR, _SBR, tau_s=1e6)
case("FrictionModel", "track-none", lambda: FM(None, _SBR, tau_s=1e6), P, "track")
case("FrictionModel", "track-descriptors", lambda: FM(_TR.descriptors, _SBR, tau_s=1e6), P)
case("FrictionModel", "material-none", lambda: FM(_TR, None, tau_s=1e6), P, "material")
case("FrictionModel", "tau_s-missing", lambda: FM(_TR, _SBR), TypeError, "tau_s")
case("FrictionModel", "tau_s-negative", lambda: FM(_TR, _SBR, tau_s=-1.0), P, "tau_s")
case("FrictionModel", "tau_s-nan", lambda: FM(_TR, _SBR, tau_s=NAN), P, "tau_s")
case("FrictionModel", "tau_s-str", lambda: FM(_TR, _SBR, tau_s="1e6"), P, "tau_s")
case(
    "FrictionModel",
    "tau_s-table-decreasing",
    lambda: FM(_TR, _SBR, tau_s=([1.0, 0.1], [1e6, 2e6])),
    D,
    "tau_s",
)
case(
    "FrictionModel",
    "tau_s-table-lengths",
    lambda: FM(_TR, _SBR, tau_s=([0.1, 1.0], [1e6])),
    D,
    "tau_s",
)
case("FrictionModel", "tau_s-table-zero", lambda: FM(_TR, _SBR, tau_s=([0.1, 1.0], [0, 1])), D)
case("FrictionModel", "b-zero", lambda: FM(_TR, _SBR, tau_s=1e6, b=0.0), P, r"\bb\b")
case("FrictionModel", "b-nan", lambda: FM(_TR, _SBR, tau_s=1e6, b=NAN), P, r"\bb\b")
for _id, _h in [("unknown", "tau"), ("zero", 0.0), ("nan", NAN)]:
    case(
        "FrictionModel",
        f"hysteresis_prefactor-{_id}",
        functools.partial(FM, _TR, _SBR, tau_s=1e6, hysteresis_prefactor=_h),
        P,
        "hysteresis_prefactor",
    )
_ev = _FM.evaluate
for _id, _args, _name in [
    ("pressure-zero", (0.0, 1.0, 20.0), "pressure"),
    ("pressure-negative", ([3e5, -1.0], 1.0, 20.0), "pressure"),
    ("pressure-nan", (NAN, 1.0, 20.0), "pressure"),
    ("pressure-inf", (INF, 1.0, 20.0), "pressure"),
    ("velocity-zero", (3e5, 0.0, 20.0), "velocity"),
    ("velocity-negative", (3e5, [-1.0, 1.0], 20.0), "velocity"),
    ("velocity-nan", (3e5, NAN, 20.0), "velocity"),
    ("temperature-nan", (3e5, 1.0, NAN), "temperature"),
    ("temperature-below-wlf-singularity", (3e5, 1.0, -90.0), "temperature"),
    ("pressure-str", ("x", 1.0, 20.0), "pressure"),
    ("shapes", (np.ones(3) * 3e5, np.ones(2), 20.0), "broadcast"),
]:
    case("FrictionModel.evaluate", _id, functools.partial(_ev, *_args), D, _name)
FT = rt.FlashTemperature
for _id, _kw, _name in [
    ("rubber_conductivity-zero", {"rubber_conductivity": 0.0}, "rubber_conductivity"),
    ("rubber_conductivity-nan", {"rubber_conductivity": NAN}, "rubber_conductivity"),
    ("rubber_heat_capacity-negative", {"rubber_heat_capacity": -1.0}, "rubber_heat_capacity"),
    ("road_effusivity-inf", {"road_effusivity": INF}, "road_effusivity"),
    ("road_conductivity-zero", {"road_conductivity": 0.0}, "road_conductivity"),
    ("road-both", {"road_conductivity": 2.0, "road_effusivity": 1800.0}, "road_effusivity"),
    ("road_heat_capacity-nan", {"road_heat_capacity": NAN}, "road_heat_capacity"),
    ("contact_length-unknown", {"contact_length": "sigma"}, "contact_length"),
    ("contact_length-negative", {"contact_length": -1e-3}, "contact_length"),
    ("heat_area-unknown", {"heat_area": "apparent"}, "heat_area"),
    ("heat_area-real-with-xi_par", {"heat_area": "real"}, "heat_area"),
    ("tolerance-zero", {"tolerance": 0.0}, "tolerance"),
    ("rubber_conductivity-str", {"rubber_conductivity": "0.25"}, "rubber_conductivity"),
]:
    case("FlashTemperature", _id, functools.partial(FT, **_kw), P, _name)
_FLASH = FT()
case(
    "FlashTemperature.temperature_rise",
    "velocity-zero",
    lambda: _FLASH.temperature_rise(1e5, 0.0, 1e-2),
    D,
    "velocity",
)
case(
    "FlashTemperature.temperature_rise",
    "flux-negative",
    lambda: _FLASH.temperature_rise(-1.0, 1.0, 1e-2),
    D,
    "flux",
)
case(
    "FlashTemperature.temperature_rise",
    "shapes",
    lambda: _FLASH.temperature_rise([1.0, 2.0], [1.0] * 3, 1e-2),
    D,
    "broadcast",
)
case(
    "FlashTemperature.rubber_share",
    "contact_length-nan",
    lambda: _FLASH.rubber_share(1.0, NAN),
    D,
    "contact_length",
)
case(
    "FrictionModel", "thermal-str", lambda: FM(_TR, _SBR, tau_s=1e6, thermal="flash"), P, "thermal"
)
case(
    "FrictionModel.evaluate",
    "thermal-contact-temperature-beyond-range",
    lambda: FM(_TR, _SBR.with_temperature_range(-20.0, 40.0), tau_s=1e6, thermal=_FLASH).evaluate(
        3e5, [0.01, 20.0], 30.0
    ),
    rt.ConvergenceError,
    "point 1",
)
_MT_NOEXT = rt.MasterCurve.from_table(
    np.logspace(0, 3, 8), np.full(8, 3e6), np.full(8, 5e5), t_ref=20.0
)
case(
    "FrictionModel.evaluate",
    "table-material-window-outside",
    lambda: FM(_TR, _MT_NOEXT, tau_s=1e6).evaluate(3e5, 1.0, 20.0),
    D,
    "extrapolate",
)
case(
    "FrictionModel.evaluate",
    "temperature-without-shift",
    lambda: FM(_TR, _MT_NOEXT, tau_s=1e6).evaluate(3e5, 1e-3, 30.0),
    D,
    "T = 30|temperature",
)
case(
    "FrictionModel.evaluate",
    "velocity-outside-tau-table",
    lambda: FM(_TR, _SBR, tau_s=([0.1, 1.0], [1e6, 2e6])).evaluate(3e5, 5.0, 20.0),
    D,
    "velocity",
)
case(
    "FrictionModel.evaluate",
    "tau-callable-negative",
    lambda: FM(_TR, _SBR, tau_s=lambda v: -v).evaluate(3e5, 1.0, 20.0),
    D,
    "tau_s",
)
case(
    "FrictionModel.evaluate",
    "tau-callable-nan",
    lambda: FM(_TR, _SBR, tau_s=lambda v: v * NAN).evaluate(3e5, 1.0, 20.0),
    D,
    "tau_s",
)
case(
    "FrictionModel.evaluate",
    "tau-callable-raises",
    lambda: FM(_TR, _SBR, tau_s=lambda v: 1 / 0).evaluate(3e5, 1.0, 20.0),
    D,
    "tau_s",
)
case(
    "FrictionModel.load_exponent",
    "two-pressures",
    lambda: _FM.load_exponent([1e5, 2e5], 1.0, 20.0),
    D,
    "pressures",
)
case(
    "FrictionModel.load_exponent",
    "pressure-negative",
    lambda: _FM.load_exponent([1e5, 2e5, -3e5], 1.0, 20.0),
    D,
    "pressure",
)
case(
    "FrictionModel.load_exponent",
    "velocity-nan",
    lambda: _FM.load_exponent([1e5, 2e5, 3e5], NAN, 20.0),
    P,
    "velocity",
)
case(
    "FrictionModel.footprint_regions",
    "pressure-zero",
    lambda: _FM.footprint_regions(20.0, pressure=0.0),
    P,
    "pressure",
)
case(
    "FrictionModel.footprint_regions",
    "temperature-nan",
    lambda: _FM.footprint_regions(NAN),
    P,
    "temperature",
)
_td = rt.tread_deformation_friction
for _id, _args, _name in [
    ("mu_c-negative", (-1.0, 3e5, 0.01, 0.1, _SBR, 60.0, 20.0), "mu_c"),
    ("pressure-zero", (1.0, 0.0, 0.01, 0.1, _SBR, 60.0, 20.0), "pressure"),
    ("tread_height-nan", (1.0, 3e5, NAN, 0.1, _SBR, 60.0, 20.0), "tread_height"),
    ("footprint_length-inf", (1.0, 3e5, 0.01, INF, _SBR, 60.0, 20.0), "footprint_length"),
    ("omega-zero", (1.0, 3e5, 0.01, 0.1, _SBR, 0.0, 20.0), "omega"),
    ("T-nan", (1.0, 3e5, 0.01, 0.1, _SBR, 60.0, NAN), r"\bT\b"),
    ("shapes", (np.ones(2), np.ones(3) * 3e5, 0.01, 0.1, _SBR, 60.0, 20.0), "broadcast"),
]:
    case("tread_deformation_friction", _id, functools.partial(_td, *_args), D, _name)
case(
    "tread_deformation_friction",
    "material-none",
    lambda: _td(1.0, 3e5, 0.01, 0.1, None, 60.0, 20.0),
    P,
    "material",
)


_cal = rt.calibrate
_P3, _V3 = np.array([1e5, 2e5, 3e5]), np.array([0.01, 0.1, 1.0])
case("calibrate", "mu-nan", lambda: _cal(_TR, _SBR, _P3, _V3, 20.0, [0.5, NAN, 0.5]), D, "mu")
case("calibrate", "two-points", lambda: _cal(_TR, _SBR, _P3[:2], 1.0, 20.0, [0.5, 0.6]), I, "mu")
case(
    "calibrate",
    "shapes",
    lambda: _cal(_TR, _SBR, _P3, _V3, 20.0, np.ones(4)),
    D,
    "broadcast",
)
case(
    "calibrate",
    "sigma-zero",
    lambda: _cal(_TR, _SBR, _P3, _V3, 20.0, [0.5, 0.6, 0.7], sigma=0.0),
    D,
    "sigma",
)
case(
    "calibrate",
    "b-negative",
    lambda: _cal(_TR, _SBR, _P3, _V3, 20.0, [-0.5, -0.6, -0.7]),
    P,
    r"\bb\b",
)
case(
    "calibrate", "pressure-zero", lambda: _cal(_TR, _SBR, 0.0, _V3, 20.0, [0.5] * 3), D, "pressure"
)
case("calibrate", "track-none", lambda: _cal(None, _SBR, _P3, _V3, 20.0, [0.5] * 3), P, "track")


@pytest.fixture(autouse=True)
def _restore_threads():
    n = rt.get_num_threads()
    yield
    rt.set_num_threads(n)


@pytest.mark.parametrize(("call", "kind", "match"), CASES)
def test_public_function_refuses_bad_input_naming_the_argument(
    call: Callable[[], Any], kind: Any, match: str | None
) -> None:
    started = time.perf_counter()
    _refused(call, kind, match)
    # "before any work": every input here is small or refused on its size; 2 s is generous
    assert time.perf_counter() - started < 2.0


def test_every_public_function_and_constructor_is_in_the_table() -> None:
    results = {
        "Despiked",
        "HeightDifferenceCorrelation",
        "HeightStatistics",
        "PowerSpectrum",
        "Summits",
        "MasterCurveValues",
        "PronyFit",
        "IsothermFit",
        "ShiftFit",
        "BrushCurve",
        "BrushPeak",
        "SlipShares",
        "EXAMPLES",
        "READINGS",
        "FrictionResult",
        "LoadExponent",
        "FootprintRegions",
        "TreadDeformation",
        "Calibration",
        "get_num_threads",
        "representative_payne",  # no arguments
        "DescriptorWarning",
    }
    public = {
        name
        for name in rt.__all__
        if name not in results
        and not (
            isinstance(getattr(rt, name), type) and issubclass(getattr(rt, name), BaseException)
        )
    } | {"Track.from_scan", "SelfAffine.from_descriptors", "SelfAffine.hdc", "SelfAffine.psd"}
    public |= {"MasterCurve.from_table", "MasterCurve.from_prony"}
    public |= {
        f"HeightDistribution.{m}"
        for m in ("gaussian", "empirical", "histogram", "from_track", "affine")
    }
    public |= {f"FrictionModel.{m}" for m in ("evaluate", "load_exponent", "footprint_regions")}
    public |= {f"FlashTemperature.{m}" for m in ("temperature_rise", "rubber_share")}
    public |= {"MasterCurve.fit_prony", "MasterCurve.from_isotherms", "WLF.fit", "Arrhenius.fit"}
    short = {"hdc": "height_difference_correlation"}
    covered = {short.get(c, c) for c in COVERED}
    assert public <= covered, f"no bad-input cases for {sorted(public - covered)}"


# ------------------------------------------------------------------------------------------
# Files that are not scans
# ------------------------------------------------------------------------------------------


def _zip(entries: dict[str, str]) -> bytes:
    import io

    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        for name, text in entries.items():
            z.writestr(name, text)
    return buf.getvalue()


def _npy(a: np.ndarray) -> bytes:
    import io

    buf = io.BytesIO()
    np.save(buf, a, allow_pickle=True)
    return buf.getvalue()


def _npz(**arrays: Any) -> bytes:
    import io

    buf = io.BytesIO()
    np.savez(buf, **arrays)
    return buf.getvalue()


NOT_SCANS: list[Any] = [
    pytest.param("empty.dat", b"", {}, "empty file", id="empty"),
    pytest.param(
        "words.txt", b"hello world\nthis is not a scan\n", {}, "no rows of numbers", id="words"
    ),
    pytest.param("noise.bin", bytes(range(256)) * 8, {}, "binary", id="binary-noise"),
    pytest.param("image.npy", b"\x89PNG\r\n\x1a\nxxxx", {}, r"\.npy", id="png-named-npy"),
    pytest.param("broken.x3p", b"PK\x03\x04garbage", {}, "zip", id="broken-zip"),
    pytest.param("notes.x3p", _zip({"readme.txt": "hi"}), {}, "main.xml", id="zip-without-xml"),
    pytest.param("badxml.x3p", _zip({"main.xml": "not xml <"}), {}, "XML", id="x3p-bad-xml"),
    pytest.param(
        "norecord.x3p",
        _zip({"main.xml": "<?xml version='1.0'?><ISO5436_2></ISO5436_2>"}),
        {},
        "Record",
        id="x3p-no-records",
    ),
    pytest.param("row.csv", b"1,2\n3,x\n5,6\n", {}, "line 2", id="text-bad-row"),
    pytest.param(
        "steps.csv",
        b"0,1\n1,2\n5,3\n6,4\n",
        {"length_unit": "mm"},
        "not uniform",
        id="x-not-uniform",
    ),
    pytest.param("nan.txt", b"nan\nnan\nnan\n", {"dx": 1e-4}, "dropouts", id="text-all-nan"),
    pytest.param("one.txt", b"1.0\n2.0\n", {"length_unit": "mm"}, "dx=", id="text-without-dx"),
    pytest.param(
        "words.txt.gz", gzip.compress(b"no numbers here\n"), {}, "no rows", id="gzip-words"
    ),
    pytest.param("broken.csv.gz", b"\x1f\x8bnot gzip", {}, "gzip", id="gzip-broken"),
    pytest.param("z3.npy", _npy(THREE_D), {"dx": 1e-4}, "shape", id="npy-3d"),
    pytest.param("z0.npy", _npy(ZERO_D), {"dx": 1e-4}, "shape", id="npy-0d"),
    pytest.param("ze.npy", _npy(EMPTY), {"dx": 1e-4}, "empty", id="npy-empty"),
    pytest.param("zc.npy", _npy(np.zeros(4, complex)), {"dx": 1e-4}, "complex", id="npy-complex"),
    pytest.param("zs.npy", _npy(np.array(["a", "b"])), {"dx": 1e-4}, "<U1", id="npy-str"),
    pytest.param("zb.npy", _npy(np.ones(4, bool)), {"dx": 1e-4}, "bool", id="npy-bool"),
    pytest.param(
        "zo.npy", _npy(np.array([1, "a"], dtype=object)), {"dx": 1e-4}, "pickle", id="npy-object"
    ),
    pytest.param("nodx.npy", _npy(SINE), {}, "dx=", id="npy-without-dx"),
    pytest.param("noz.npz", _npz(y=np.zeros(4)), {}, "'z'", id="npz-without-z"),
    pytest.param("dxneg.npz", _npz(z=np.zeros(4), dx=-1.0), {}, "'dx'", id="npz-dx-negative"),
    pytest.param("dxnan.npz", _npz(z=np.zeros(4), dx=NAN), {}, "'dx'", id="npz-dx-nan"),
    pytest.param("dxstr.npz", _npz(z=np.zeros(4), dx="abc"), {}, "'dx'", id="npz-dx-str"),
    pytest.param("dx2.npz", _npz(z=np.zeros(4), dx=np.ones(2)), {}, "'dx'", id="npz-dx-array"),
    pytest.param("z3.npz", _npz(z=THREE_D, dx=1e-4), {}, "shape", id="npz-3d"),
    pytest.param("nan.npz", _npz(z=NANS, dx=1e-4), {}, "dropouts", id="npz-all-nan"),
    pytest.param(
        "unit.npz", _npz(z=np.zeros(4), dx=1e-4, unit="furlong"), {}, "unit", id="npz-unknown-unit"
    ),
]


@pytest.mark.parametrize(("name", "content", "options", "match"), NOT_SCANS)
def test_load_scan_refuses_a_file_that_is_not_a_scan(
    tmp_path: Path, name: str, content: bytes, options: dict[str, Any], match: str
) -> None:
    path = tmp_path / name
    path.write_bytes(content)
    e = _refused(lambda: rt.load_scan(path, **options), F, match)
    assert isinstance(e, F) and e.path == str(path) and str(e).startswith(str(path))
    # the same file through Track.from_scan (which takes dx= only) is refused the same way
    if set(options) <= {"dx"}:
        _refused(lambda: rt.Track.from_scan(path, **options), F, re.escape(str(path)))


# ------------------------------------------------------------------------------------------
# Inputs that are accepted but must not give a silently wrong number
# ------------------------------------------------------------------------------------------


def test_masked_array_dropouts_are_respected_or_refused() -> None:
    # numpy.ma is how many readers mark invalid points; np.asarray drops the mask.
    z = np.ma.masked_array([1.0, 2.0, 3.0, 50.0, 4.0, 5.0], mask=[0, 0, 0, 1, 0, 0]) * 1e-3
    as_nan = z.filled(np.nan)
    try:
        got = rt.height_difference_correlation(z, 1e-4)
    except rt.RubbertracError as e:
        assert re.search(r"\bz\b", str(e))
        return
    want = rt.height_difference_correlation(as_nan, 1e-4)
    # masked points are dropouts, as NaN is (np.asarray of a masked array would drop the mask)
    np.testing.assert_array_equal(got.count, want.count)
    np.testing.assert_allclose(got.cz, want.cz)


_OVERFLOW = np.array([1e200, -1e200] * 8)  # σ = 1e200 exactly; C_z = (2e200)² = inf at odd lags


@pytest.mark.parametrize(
    ("call", "check"),
    [
        pytest.param(
            lambda z: rt.height_difference_correlation(z, 1e-4).cz,
            lambda cz: cz[0] > 0,  # (2e200)² overflows to inf: 0 is wrong
            id="hdc",
        ),
        pytest.param(
            lambda z: rt.height_distribution(z).sigma,
            lambda sigma: sigma == pytest.approx(1e200),
            id="height_distribution",
        ),
        pytest.param(
            lambda z: rt.power_spectrum(z, 1e-4, detrend="none").psd,
            lambda s: np.all(s[:-1] == 0),  # all the power is at the Nyquist frequency
            id="power_spectrum",
        ),
        pytest.param(lambda z: rt.detrend(z), lambda r: np.all(np.isfinite(r)), id="detrend"),
    ],
)
def test_heights_whose_squares_overflow_are_refused_or_exact(
    call: Callable[[np.ndarray], Any], check: Callable[[Any], bool]
) -> None:
    try:
        got = call(_OVERFLOW)
    except rt.RubbertracError as e:
        assert re.search(r"\bz\b", str(e))
        assert "constant" not in str(e), f"refused for a wrong reason: {e}"
        return
    assert check(got), f"silently wrong: {got!r:.300}"


def test_despike_of_one_point_returns_it_or_refuses_naming_z() -> None:
    try:
        d = rt.despike(np.array([1e-3]))
    except rt.RubbertracError as e:
        # the caller passed no window: the message must blame the data, not the window
        assert re.search(r"\bz\b", str(e))
        return
    assert d.removed == 0 and d.z.tolist() == [1e-3]


# ------------------------------------------------------------------------------------------
# Sizes that would exhaust memory: refused before the allocation (in a subprocess)
# ------------------------------------------------------------------------------------------

_CHILD = """
import resource, sys, time
# cap the address space: an oversized allocation fails at once instead of paging
resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))
import numpy as np
import rubbertrac_rs as rt
from rubbertrac_rs import _core
t = time.perf_counter()
try:
    {call}
except rt.RubbertracError as e:
    print("REFUSED", type(e).__name__, f"{{time.perf_counter() - t:.3f}}", str(e)[:300])
except BaseException as e:
    print("OTHER", type(e).__module__, type(e).__name__, str(e)[:300])
else:
    print("RETURNED")
"""


@pytest.mark.parametrize(
    "call",
    [
        pytest.param(
            "rt.synthesize_profile(2.3, 1e-3, 4e-3, n=2**40, dx=1e-4, rows=2**30)",
            id="synthesize_profile-rows-x-n-overflow",
        ),
        pytest.param("rt.height_distribution(np.arange(5.0), bins=2**27)", id="histogram-bins"),
        pytest.param(
            "rt.synthesize_profile(2.3, 1e-3, 4e-3, n=10**15, dx=1e-4)",
            id="synthesize_profile-n-1e15",
        ),
        pytest.param(
            "rt.synthesize_profile(2.3, 1e-3, 4e-3, n=10**10, dx=1e-4)",
            id="synthesize_profile-n-1e10",
        ),
        pytest.param(
            "rt.synthesize_profile(2.3, 1e-3, 4e-3, n=2**20, dx=1e-4, rows=10**9)",
            id="synthesize_profile-rows-1e9",
        ),
        pytest.param(
            "_core.synthesize(2.3, 1e-3, 4e-3, 100, 1e-4, 10**15, 0, 'eq8')",
            id="core-synthesize-rows-1e15",
        ),
        pytest.param(
            "_core.synth_psd(2.3, 1e-3, 4e-3, 10**15, 1e-4, 'eq8')",
            id="core-synth_psd-n-1e15",
        ),
    ],
)
def test_huge_sizes_are_refused_before_allocating(call: str) -> None:
    code = textwrap.dedent(_CHILD).format(call=call)
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    report = proc.stdout.strip() or proc.stderr.strip()[:500]
    assert proc.returncode == 0, f"the process died (exit {proc.returncode}): {report}"
    assert report.startswith("REFUSED"), report
    assert float(report.split()[2]) < 1.0, f"refused only after working: {report}"


# ------------------------------------------------------------------------------------------
# Property checks over random input
# ------------------------------------------------------------------------------------------


@st.composite
def messy_heights(draw: st.DrawFn) -> np.ndarray:
    """1-D or 2-D heights (m) with NaN, ±inf, constants, tiny and large values, any length."""
    shape = draw(
        st.one_of(st.tuples(st.integers(0, 40)), st.tuples(st.integers(0, 3), st.integers(0, 30)))
    )
    values = st.one_of(
        st.floats(-1e-2, 1e-2, width=64),
        st.sampled_from([0.0, 1e-3, NAN, NAN, INF, -INF, 1e3, -1e3, 5e-324]),
    )
    return draw(arrays(np.float64, shape, elements=values))


PROFILE_FUNCTIONS: dict[str, Callable[[np.ndarray, float], Any]] = {
    "hdc": lambda z, dx: hdc(z, dx),
    "hdc-log": lambda z, dx: hdc(z, dx, lags="log", n_lags=16),
    "periodogram": lambda z, dx: psd(z, dx),
    "welch": lambda z, dx: psd(z, dx, method="welch", nperseg=min(8, z.shape[-1])),
    "fit": lambda z, dx: fit(hdc(z, dx)),
    "fit_psd": lambda z, dx: fitp(psd(z, dx, method="welch", nperseg=min(8, z.shape[-1]))),
    "height_distribution": lambda z, dx: hd(z, bins=7),
    "summits": lambda z, dx: sm(z, dx, 3 * dx),
    "detrend": lambda z, dx: dt(z),
    "detrend-poly": lambda z, dx: dt(z, kind="polynomial", degree=2),
    "despike": lambda z, dx: dsp(z, window=5),
    "track": lambda z, dx: rt.Track.from_scan(z, dx),
    "track-heights": lambda z, dx: rt.Track(2.3, 1e-3, 4e-3, heights=z),
}


def _floats(obj: Any) -> list[np.ndarray]:
    if isinstance(obj, np.ndarray):
        return [obj] if obj.dtype.kind == "f" else []
    if isinstance(obj, float):
        return [np.array(obj)]
    if isinstance(obj, tuple | list):
        return [a for o in obj for a in _floats(o)]
    if hasattr(obj, "__dict__"):
        return [a for o in vars(obj).values() for a in _floats(o)]
    return []


@given(z=messy_heights(), dx=st.floats(1e-9, 1e3), name=st.sampled_from(sorted(PROFILE_FUNCTIONS)))
def test_messy_heights_give_a_finite_result_or_a_rubbertrac_error(
    z: np.ndarray, dx: float, name: str
) -> None:
    try:
        result = PROFILE_FUNCTIONS[name](z, dx)
    except BaseException as e:  # noqa: BLE001 - a panic must fail by name, see _refused
        if not isinstance(e, rt.RubbertracError):
            pytest.fail(f"{name}: {type(e).__module__}.{type(e).__name__}: {e!s:.300}")
        return
    assert np.isfinite(z[~np.isnan(z)]).all(), f"{name} accepted ±inf"
    for a in _floats(result):
        assert not np.isinf(a).any(), f"{name} returned an infinite value"


DX_FUNCTIONS: dict[str, Callable[[float], Any]] = {
    "hdc": lambda dx: hdc(SINE, dx),
    "power_spectrum": lambda dx: psd(SINE, dx),
    "summits": lambda dx: sm(SINE, dx, 1e-3),
    "synthesize_profile": lambda dx: _syn(dx=dx),
    "Scan": lambda dx: rt.Scan(SINE, dx=dx),
    "Track.from_scan": lambda dx: rt.Track.from_scan(SINE, dx),
    "load_scan": lambda dx: _load(dx=dx),
}


@given(
    dx=st.one_of(st.floats(max_value=0.0), st.sampled_from([NAN, INF, -INF])),
    name=st.sampled_from(sorted(DX_FUNCTIONS)),
)
def test_any_non_positive_or_non_finite_dx_is_refused_naming_dx(dx: float, name: str) -> None:
    _refused(lambda: DX_FUNCTIONS[name](dx), P, r"\bdx\b")


D_FUNCTIONS: dict[str, Callable[[float], Any]] = {
    "Track": lambda d: rt.Track(d, 1e-3, 4e-3),
    "SelfAffine.from_descriptors": lambda d: fd(d, 1e-3, 4e-3),
    "synthesize_profile": lambda d: _syn(D=d),
}


@given(
    d=st.one_of(st.floats(max_value=2.0), st.floats(min_value=3.0), st.just(NAN)),
    name=st.sampled_from(sorted(D_FUNCTIONS)),
)
def test_any_d_outside_the_open_interval_2_3_is_refused_naming_d(d: float, name: str) -> None:
    _refused(lambda: D_FUNCTIONS[name](d), P, r"\bD\b")


# ------------------------------------------------------------------------------------------
# The compiled core, called directly
# ------------------------------------------------------------------------------------------

_RNG = np.random.default_rng(7)
Z2 = np.ascontiguousarray(_RNG.normal(size=(4, 64)) * 1e-3)  # distinct rows: order matters
_LAGS = np.array([1, 2, 5], np.int64)
_CZ_LAG = np.arange(1.0, 200.0) * 1e-4  # a noise-free broken line, fitted over _CZ_RANGE
_CZ = np.minimum(np.arange(1.0, 200.0), 50.0) ** 0.8 * 1e-8
_CZ_COUNT = np.arange(200, 1, -1).astype(np.int64)
_CZ_RANGE = (1e-4, 0.1)
_F = np.arange(1.0, 2001.0) * 2.0
_S = np.maximum(np.arange(1.0, 2001.0), 50.0) ** -2.0
_X = np.linspace(0.0, 3.0, 20)
_Y = np.minimum(_X, 2.0) * 1.5

#: name → (call taking the array under test, the valid array it replaces)
_NNLS_A = np.array([[1.0, 2.0, 0.5], [0.3, 1.0, 2.0], [2.0, 0.1, 1.0], [1.0, 1.0, 1.0]])
_NNLS_B = np.array([1.0, -2.0, 3.0, 0.5])
_TABLE_KERNEL = _core.MasterCurveKernel.table(_PW, _PG1, _PG2, False, 0.0)
_LNP = np.log(np.geomspace(1.0, 2e5, 20))
_GEO = _core.TireGeometry(4000.0, 0.15, 0.2, 3e7)
_SL = np.linspace(0.0, 1.0, 20)

CORE_ARRAY_CALLS: dict[str, tuple[Callable[[Any], Any], np.ndarray]] = {
    "hdc_all": (lambda a: _core.hdc_all(a, 3), Z2),
    "hdc_at": (lambda a: _core.hdc_at(a, _LAGS), Z2),
    "hdc_at.lags": (lambda a: _core.hdc_at(Z2, a), _LAGS),
    "psd_periodogram": (lambda a: _core.psd_periodogram(a, 1e-4, "boxcar", "mean", 8, 0.1), Z2),
    "psd_welch": (lambda a: _core.psd_welch(a, 1e-4, 16, 8, "hann", "mean", 8, 0.1), Z2),
    "height_moments": (lambda a: _core.height_moments(a), Z2),
    "height_histogram": (lambda a: _core.height_histogram(a, 10), Z2),
    "summits": (lambda a: _core.summits(a, 1e-4, 4e-4), Z2),
    "detrend": (lambda a: _core.detrend(a, "polynomial", 1), Z2),
    "despike": (lambda a: _core.despike(a, 5, 6.0, 0.5, 5), Z2),
    "fit_hdc.lag": (lambda a: _core.fit_hdc(a, _CZ, _CZ_COUNT, 1e-4, _CZ_RANGE), _CZ_LAG),
    "fit_hdc.cz": (lambda a: _core.fit_hdc(_CZ_LAG, a, _CZ_COUNT, 1e-4, _CZ_RANGE), _CZ),
    "fit_hdc.count": (lambda a: _core.fit_hdc(_CZ_LAG, _CZ, a, 1e-4, _CZ_RANGE), _CZ_COUNT),
    "fit_psd.f": (lambda a: _core.fit_psd(a, _S), _F),
    "fit_psd.psd": (lambda a: _core.fit_psd(_F, a), _S),
    "fit_broken_line.x": (lambda a: _core.fit_broken_line(a, _Y, np.ones(20), True), _X),
    "fit_broken_line.y": (lambda a: _core.fit_broken_line(_X, a, np.ones(20), True), _Y),
    "fit_broken_line.w": (lambda a: _core.fit_broken_line(_X, _Y, a, True), np.ones(20)),
    "descriptor_hdc": (lambda a: _core.descriptor_hdc(2.3, 1e-3, 4e-3, a, "eq9"), _CZ_LAG),
    "descriptor_psd": (lambda a: _core.descriptor_psd(2.3, 1e-3, 4e-3, a), _CZ_LAG),
    "gw": (lambda a: _core.gw(1.5, a, _G._kernel), np.linspace(-2, 2, 9)),
    "tread_deformation.mu_c": (
        lambda a: _core.tread_deformation(
            _TABLE_KERNEL, [a] + [np.array([1.0])] * 4 + [np.array([0.0])]
        ),
        np.array([0.5, 1.0]),
    ),
    "tread_deformation.omega": (
        lambda a: _core.tread_deformation(
            _TABLE_KERNEL, [np.array([1.0])] * 4 + [a, np.array([0.0])]
        ),
        np.array([10.0, 100.0]),
    ),
    "nnls.a": (lambda a: _core.nnls(a, _NNLS_B), _NNLS_A),
    "nnls.b": (lambda a: _core.nnls(_NNLS_A, a), _NNLS_B),
    "fit_kraus.amplitude": (lambda a: _core.fit_kraus(a, np.ones(8), np.ones(8)), _KG),
    "fit_kraus.storage": (lambda a: _core.fit_kraus(_KG, a, np.ones(8)), np.ones(8)),
    "fit_kraus.loss": (lambda a: _core.fit_kraus(_KG, np.ones(8), a), np.ones(8)),
    "fit_wlf.temperature": (lambda a: _core.fit_wlf(a, _FL, 20.0), _FT),
    "fit_wlf.log_at": (lambda a: _core.fit_wlf(_FT, a, 20.0), _FL),
    "fit_arrhenius.temperature": (lambda a: _core.fit_arrhenius(a, _FL, 20.0), _FT),
    "fit_arrhenius.log_at": (lambda a: _core.fit_arrhenius(_FT, a, 20.0), _FL),
    "shift_isotherms.omega": (lambda a: _core.shift_isotherms(a, _IG1, _IG2, _IT, 0.0), _IF),
    "shift_isotherms.storage": (lambda a: _core.shift_isotherms(_IF, a, _IG2, _IT, 0.0), _IG1),
    "shift_isotherms.loss": (lambda a: _core.shift_isotherms(_IF, _IG1, a, _IT, 0.0), _IG2),
    "shift_isotherms.temperature": (
        lambda a: _core.shift_isotherms(_IF, _IG1, _IG2, a, 0.0),
        _IT,
    ),
    "tire_f1": (lambda a: _core.tire_f1(a, 1.2), np.linspace(0.0, 1.0, 20)),
    "tire_f2_published": (
        lambda a: _core.tire_f2_published(a, 1.2, 0.3),
        np.linspace(0.0, 1.0, 20),
    ),
    "slip_from_speeds": (
        lambda a: _core.slip_from_speeds(a, np.array([1.0])),
        np.linspace(1.0, 20.0, 20),
    ),
    "slip_shares": (
        lambda a: _core.slip_shares(a, np.array([20.0]), np.array([0.05])),
        np.linspace(0.0, 1.0, 20),
    ),
    "brush_curve_general.slip": (
        lambda a: _core.brush_curve_general(_GEO, _LNP, -0.2 * _LNP, 1, a, 1.2, "scaled"),
        np.linspace(0.0, 1.0, 20),
    ),
    "brush_curve_general.ln_pressure": (
        lambda a: _core.brush_curve_general(_GEO, a, _LNP * 0, 1, _SL, 1.2, "scaled"),
        np.log(np.geomspace(1.0, 2e5, 20)),
    ),
}

#: How an array can be wrong for a compiled function.
BAD_LAYOUTS: dict[str, Callable[[np.ndarray], Any]] = {
    "float32": lambda a: a.astype(np.float32),
    "complex": lambda a: a.astype(complex),
    "int64": lambda a: a.astype(np.int64),
    "uint64": lambda a: a.astype(np.uint64),
    "bool": lambda a: a.astype(bool),
    "object": lambda a: a.astype(object),
    "big-endian": lambda a: a.astype(a.dtype.newbyteorder(">")),
    "0d": lambda a: a.ravel()[:1].reshape(()),
    "3d": lambda a: np.stack([a, a])[..., None],
    "empty": lambda a: a.ravel()[:0],
    "empty-rows": lambda a: a.ravel()[:0].reshape(0, 0),
    "strided": lambda a: np.repeat(a, 2, axis=-1)[..., ::2],
    "reversed": lambda a: a[..., ::-1],
    "fortran-order": lambda a: np.asfortranarray(a),
    "list": lambda a: a.tolist(),
    "none": lambda a: None,
}


def _same(a: Any, b: Any) -> bool:
    """Equal results; floats to 1e-10 (parallel sums over another element order round
    differently; a misread array differs at order 1)."""
    if isinstance(a, tuple | list):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    if type(a).__module__ == "rubbertrac_rs._core" and not isinstance(a, np.ndarray):
        # a result object of the binding: its public attributes
        names = [n for n in dir(a) if not n.startswith("_") and not callable(getattr(a, n))]
        return type(a) is type(b) and all(_same(getattr(a, n), getattr(b, n)) for n in names)
    if isinstance(a, float | np.ndarray) or isinstance(b, np.ndarray):
        x, y = np.asarray(a), np.asarray(b)
        if x.dtype.kind == "f" or y.dtype.kind == "f":
            return x.shape == y.shape and np.allclose(x, y, rtol=1e-10, atol=0, equal_nan=True)
        return np.array_equal(x, y)
    return bool(a == b)


def _core_cases() -> list[Any]:
    out = []
    for name, (_, valid) in CORE_ARRAY_CALLS.items():
        for layout in BAD_LAYOUTS:
            if valid.ndim == 1 and layout == "fortran-order":
                continue  # a 1-D array is both C- and Fortran-ordered
            out.append(pytest.param(name, layout, id=f"{name}-{layout}"))
    return out


@pytest.mark.parametrize(("name", "layout"), _core_cases())
def test_core_function_refuses_a_bad_array_or_reads_it_correctly(name: str, layout: str) -> None:
    func = name.split(".")[0]
    if not hasattr(_core, func):
        pytest.skip(f"_core.{func} is not in this build")
    call, valid = CORE_ARRAY_CALLS[name]
    bad = BAD_LAYOUTS[layout](valid)
    try:
        got = call(bad)
    except BaseException as e:  # noqa: BLE001 - a panic must fail by name, see _refused
        if not isinstance(e, Exception):
            pytest.fail(f"{type(e).__module__}.{type(e).__name__} (a Rust panic?): {e}")
        assert isinstance(e, CORE_REFUSALS), f"{type(e).__name__}: {e}"
        return
    # Accepted: then it must mean exactly what the same values in the expected layout mean.
    want = call(np.ascontiguousarray(np.asarray(bad), dtype=valid.dtype))
    assert _same(got, want), f"_core.{func} misread a {layout} array"


def _png_header_only(width: int, height: int) -> bytes:
    """A PNG signature and an IHDR (RGBA, 8 bits) claiming width × height, then IEND."""
    import struct
    import zlib

    def chunk(kind: bytes, body: bytes) -> bytes:
        return (
            struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
        )

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IEND", b"")


#: Negative or out-of-range sizes and non-finite scalars, straight to the binding.
CORE_SCALAR_CASES: dict[str, Callable[[], Any]] = {
    "hdc_all-max_lag-negative": lambda: _core.hdc_all(Z2, -1),
    "hdc_all-max_lag-zero": lambda: _core.hdc_all(Z2, 0),
    "hdc_all-max_lag-huge": lambda: _core.hdc_all(Z2, 2**63),
    "hdc_at-lag-negative": lambda: _core.hdc_at(Z2, np.array([-1], np.int64)),
    "BrushTireKernel-n-nan": lambda: _core.BrushTireKernel(4000.0, 0.15, 0.2, 3e7, 1.0, 1.0, NAN),
    "BrushTireKernel-kx-inf": lambda: _core.BrushTireKernel(4000.0, 0.15, 0.2, INF, 1.0, 1.0, 0.2),
    "BrushTireKernel-load-negative": lambda: _core.BrushTireKernel(
        -1.0, 0.15, 0.2, 3e7, 1.0, 1.0, 0.2
    ),
    "brush_curve_general-rows-wrong": lambda: _core.brush_curve_general(
        _GEO, _LNP, _LNP * 0, 3, _SL, 1.2, "scaled"
    ),
    "brush_curve_general-rows-huge": lambda: _core.brush_curve_general(
        _GEO, _LNP, _LNP * 0, 2**63, _SL, 1.2, "scaled"
    ),
    "brush_curve_general-lengths": lambda: _core.brush_curve_general(
        _GEO, _LNP, _LNP[:5] * 0, 1, _SL, 1.2, "scaled"
    ),
    "brush_curve_general-ln-mu-nan": lambda: _core.brush_curve_general(
        _GEO, _LNP, _LNP * NAN, 1, _SL, 1.2, "scaled"
    ),
    "brush_curve_general-static-law-unknown": lambda: _core.brush_curve_general(
        _GEO, _LNP, _LNP * 0, 1, _SL, 1.2, "kinetic"
    ),
    "brush_curve_general-mu_s-zero": lambda: _core.brush_curve_general(
        _GEO, _LNP, _LNP * 0, 1, _SL, 0.0, "scaled"
    ),
    "general_peak-points-few": lambda: _core.general_peak(lambda s: None, 4, 1e-10),
    "general_peak-xtol-big": lambda: _core.general_peak(lambda s: None, 100, 0.5),
    "hdc_at-lag-huge": lambda: _core.hdc_at(Z2, np.array([2**62], np.int64)),
    "hdc_at-lags-unsorted": lambda: _core.hdc_at(Z2, np.array([3, 1], np.int64)),
    "psd_periodogram-dx-nan": lambda: _core.psd_periodogram(Z2, NAN, "boxcar", "mean", 8, 0.1),
    "psd_periodogram-max_gap-negative": lambda: _core.psd_periodogram(
        Z2, 1e-4, "boxcar", "mean", -1, 0.1
    ),
    "psd_periodogram-fraction-nan": lambda: _core.psd_periodogram(
        Z2, 1e-4, "boxcar", "mean", 8, NAN
    ),
    "psd_periodogram-window-unknown": lambda: _core.psd_periodogram(Z2, 1e-4, "x", "mean", 8, 0.1),
    "psd_welch-nperseg-negative": lambda: _core.psd_welch(Z2, 1e-4, -4, 0, "hann", "mean", 8, 0.1),
    "psd_welch-nperseg-huge": lambda: _core.psd_welch(Z2, 1e-4, 2**62, 0, "hann", "mean", 8, 0.1),
    "psd_welch-noverlap-huge": lambda: _core.psd_welch(Z2, 1e-4, 16, 2**62, "hann", "mean", 8, 0.1),
    "psd_welch-detrend-unknown": lambda: _core.psd_welch(Z2, 1e-4, 16, 8, "hann", "x", 8, 0.1),
    "fit_hdc-dx-nan": lambda: _core.fit_hdc(_CZ_LAG, _CZ, _CZ_COUNT, NAN),
    "fit_hdc-range-reversed": lambda: _core.fit_hdc(_CZ_LAG, _CZ, _CZ_COUNT, 1e-4, (1.0, 0.1)),
    "fit_hdc-range-one-value": lambda: _core.fit_hdc(_CZ_LAG, _CZ, _CZ_COUNT, 1e-4, (1.0,)),
    "fit_psd-range-nan": lambda: _core.fit_psd(_F, _S, (NAN, 1.0)),
    "fit_broken_line-too-few": lambda: _core.fit_broken_line(_X[:3], _Y[:3], np.ones(3), True),
    "fit_broken_line-flat_above-str": lambda: _core.fit_broken_line(_X, _Y, np.ones(20), "y"),
    "height_histogram-bins-negative": lambda: _core.height_histogram(Z2, -1),
    "height_histogram-bins-zero": lambda: _core.height_histogram(Z2, 0),
    "height_histogram-bins-huge": lambda: _core.height_histogram(Z2, 2**62),
    "height_histogram-range-inf": lambda: _core.height_histogram(Z2, 10, (-INF, INF)),
    "summits-dx-zero": lambda: _core.summits(Z2, 0.0, 1e-3),
    "summits-window-nan": lambda: _core.summits(Z2, 1e-4, NAN),
    "summits-window-huge": lambda: _core.summits(Z2, 1e-300, 1e300),
    "detrend-degree-negative": lambda: _core.detrend(Z2, "polynomial", -1),
    "detrend-degree-huge": lambda: _core.detrend(Z2, "polynomial", 2**63),
    "detrend-kind-unknown": lambda: _core.detrend(Z2, "cubic", 1),
    "despike-window-negative": lambda: _core.despike(Z2, -3, 6.0, 0.5, 5),
    "despike-window-even": lambda: _core.despike(Z2, 4, 6.0, 0.5, 5),
    "despike-threshold-nan": lambda: _core.despike(Z2, 5, NAN, 0.5, 5),
    "despike-floor-above-1": lambda: _core.despike(Z2, 5, 6.0, 2.0, 5),
    "despike-max_passes-zero": lambda: _core.despike(Z2, 5, 6.0, 0.5, 0),
    "synthesize-n-negative": lambda: _core.synthesize(2.3, 1e-3, 4e-3, -1, 1e-4, 1, 0, "eq8"),
    "synthesize-rows-zero": lambda: _core.synthesize(2.3, 1e-3, 4e-3, 64, 1e-4, 0, 0, "eq8"),
    "synthesize-seed-negative": lambda: _core.synthesize(2.3, 1e-3, 4e-3, 64, 1e-4, 1, -1, "eq8"),
    "synthesize-rows-x-n-overflow": lambda: _core.synthesize(
        2.3, 1e-3, 4e-3, 2**40, 1e-4, 2**30, 0, "eq8"
    ),
    "synthesize-D-nan": lambda: _core.synthesize(NAN, 1e-3, 4e-3, 64, 1e-4, 1, 0, "eq8"),
    "synthesize-model-unknown": lambda: _core.synthesize(2.3, 1e-3, 4e-3, 64, 1e-4, 1, 0, "x"),
    "synth_psd-n-one": lambda: _core.synth_psd(2.3, 1e-3, 4e-3, 1, 1e-4, "eq8"),
    "synth_psd-dx-zero": lambda: _core.synth_psd(2.3, 1e-3, 4e-3, 64, 0.0, "eq8"),
    "synth_corner-D-3": lambda: _core.synth_corner(3.0, 1e-3, 4e-3, "eq8"),
    "synth_corner-xi_par-zero": lambda: _core.synth_corner(2.3, 1e-3, 0.0, "eq9"),
    "descriptor_hdc-D-nan": lambda: _core.descriptor_hdc(NAN, 1e-3, 4e-3, _CZ_LAG, "eq9"),
    "descriptor_hdc-model-unknown": lambda: _core.descriptor_hdc(2.3, 1e-3, 4e-3, _CZ_LAG, "x"),
    "descriptor_hdc-lag-negative": lambda: _core.descriptor_hdc(2.3, 1e-3, 4e-3, -_CZ_LAG, "eq8"),
    "descriptor_psd-D-three": lambda: _core.descriptor_psd(3.0, 1e-3, 4e-3, _CZ_LAG),
    "descriptor_psd-f-negative": lambda: _core.descriptor_psd(2.3, 1e-3, 4e-3, -_CZ_LAG),
    "descriptor_values-xi_par-zero": lambda: _core.descriptor_values(2.3, 1e-3, 0.0, "eq8"),
    "tail_integral-beta-nan": lambda: _core.tail_integral(NAN, 1.0),
    "tail_integral-beta-below-1": lambda: _core.tail_integral(0.5, 1.0),
    "tail_integral-a-negative": lambda: _core.tail_integral(2.0, -1.0),
    "tail_integral-method-unknown": lambda: _core.tail_integral(2.0, 1.0, "magic"),
    "fit_prony_table-terms_per_decade-nan": lambda: _core.fit_prony_table(_TABLE_KERNEL, NAN),
    "fit_prony_table-terms_per_decade-zero": lambda: _core.fit_prony_table(_TABLE_KERNEL, 0.0),
    "fit_prony_table-loss_weight-negative": lambda: _core.fit_prony_table(_TABLE_KERNEL, 2.0, -1.0),
    "fit_prony_table-curve-prony": lambda: _core.fit_prony_table(
        _core.MasterCurveKernel.prony(1e6, np.ones(1), np.ones(1), 0.0)
    ),
    "fit_wlf-t_ref-nan": lambda: _core.fit_wlf(_FT, _FL, NAN),
    "fit_arrhenius-t_ref-inf": lambda: _core.fit_arrhenius(_FT, _FL, INF),
    "shift_isotherms-vertical-unknown": lambda: _core.shift_isotherms(
        _IF, _IG1, _IG2, _IT, 0.0, "rouse"
    ),
    "shift_isotherms-shift_on-unknown": lambda: _core.shift_isotherms(
        _IF, _IG1, _IG2, _IT, 0.0, "none", "x"
    ),
    "shift_isotherms-temperature_tolerance-nan": lambda: _core.shift_isotherms(
        _IF, _IG1, _IG2, _IT, 0.0, "none", "storage", NAN
    ),
    "shift_isotherms-merge_decades-inf": lambda: _core.shift_isotherms(
        _IF, _IG1, _IG2, _IT, 0.0, "none", "storage", None, None, INF
    ),
    "shift_isotherms-t_ref-nan": lambda: _core.shift_isotherms(_IF, _IG1, _IG2, _IT, NAN),
    "set_num_threads-negative": lambda: _core.set_num_threads(-1),
    "set_num_threads-huge": lambda: _core.set_num_threads(2**64),
    "gw-n-nan": lambda: _core.gw(NAN, np.zeros(2), _G._kernel),
    "gw-n-negative": lambda: _core.gw(-1.0, np.zeros(2), _G._kernel),
    "gw-distribution-none": lambda: _core.gw(1.5, np.zeros(2), None),
    "readings-extra-argument": lambda: _core.readings(1),
    "named_readings-extra-argument": lambda: _core.named_readings(1),
    "decode_png-not-png": lambda: _core.decode_png(b"GIF89a"),
    "decode_png-huge": lambda: _core.decode_png(_png_header_only(2**31 - 1, 2**31 - 1)),
    "decode_png-no-data": lambda: _core.decode_png(_png_header_only(3, 2)),
    "read_text-binary": lambda: _core.read_text(b"\x00\x01", _text_options()),
    "read_text-columns-flag": lambda: _core.read_text(b"1\n2\n", _text_options(columns=True)),
    "read_text-options-none": lambda: _core.read_text(b"1\n2\n", None),
    "read_x3p-not-a-zip": lambda: _core.read_x3p(b"PK\x03\x04", "auto", []),
    "read_x3p-mask-unknown": lambda: _core.read_x3p(b"", "everything", []),
    "read_x3p-mask-numbers": lambda: _core.read_x3p(b"", [1, 2], []),
    "calibrate_fit-two-points": lambda: _core.calibrate_fit(np.ones(2), np.ones(2), np.ones(2)),
    "calibrate_fit-mu-nan": lambda: _core.calibrate_fit(np.ones(3), np.ones(3), np.full(3, NAN)),
    "load_exponent_fit-two-pressures": lambda: _core.load_exponent_fit(
        np.array([1e5, 2e5]), np.ones(2), 2e5
    ),
    "general_law_grid-short": lambda: _core.general_law_grid(1e5, np.array([1e5])),
    "general_law_table-nan": lambda: _core.general_law_table(
        1e5, np.array([1e4, 1e5]), np.array([1.0, NAN])
    ),
    "check_law_values-zero": lambda: _core.check_law_values(np.zeros((2, 2)), "table"),
    "handover_pressures-decades-seven": lambda: _core.handover_pressures(1e5, 7.0),
    "velocity_nodes-not-an-array": lambda: _core.velocity_nodes("fast"),
    "interpolate_in_velocity-one-node": lambda: _core.interpolate_in_velocity(
        np.ones(1), np.ones((1, 2)), np.ones(3)
    ),
    "continue_low_pressures-shapes": lambda: _core.continue_low_pressures(
        np.ones((2, 3)), np.ones((2, 2), bool), np.ones(3), np.ones(2), 20.0, 1e5
    ),
    "to_shear_angular-unit-khz": lambda: _core.to_shear_angular(
        np.ones(2), np.ones(2), np.ones(2), "kHz", "shear"
    ),
    "merge_duplicate_frequencies-lengths": lambda: _core.merge_duplicate_frequencies(
        np.ones(3), np.ones(2), np.ones(3)
    ),
    "summit_window-one-sample": lambda: _core.summit_window(1e-4, 1e-4, 100, True),
    "length_unit-not-a-string": lambda: _core.length_unit(1.0),
    "to_metres-not-an-array": lambda: _core.to_metres("mm", 1e-3),
    "dma_table-data-and-rows": lambda: _core.dma_table(_core.DmaSpec(), data=b"", rows=[]),
    "dma_table-delimiter-two-characters": lambda: _core.dma_table(
        _core.DmaSpec(), data=b"f,E',E''\n", delimiter=";;"
    ),
    "dma_table-role-unknown": lambda: _core.dma_table(_core.DmaSpec({"speed": 0}), rows=[]),
    "shiftlist-not-rows": lambda: _core.shiftlist(1.0),
    "shift_table-empty": lambda: _core.shift_table(b""),
    "minimize_scalar-nan-bracket": lambda: _core.minimize_scalar(abs, NAN, 1.0, 1e-8),
    "minimize_scalar-zero-xtol": lambda: _core.minimize_scalar(abs, -1.0, 1.0, 0.0),
}


def _text_options(**changes: Any) -> Any:
    """The checked options of load_scan with its defaults, for calling _core.read_text."""
    from rubbertrac_rs.io._scan import Options

    fields: dict[str, Any] = dict(
        dx=None, dy=None, length_unit=None, unit_factor=None, columns=None, delimiter=None,
        skip_rows=0, nan_tokens=frozenset(), dropout_values=(), flip_z=False, mask="auto",
    )  # fmt: skip
    return Options(**(fields | changes))


@pytest.mark.parametrize("name", sorted(CORE_SCALAR_CASES))
def test_core_function_refuses_a_bad_scalar(name: str) -> None:
    func = name.split("-")[0]
    if not hasattr(_core, func):
        pytest.skip(f"_core.{func} is not in this build")
    _refused(CORE_SCALAR_CASES[name], CORE_REFUSALS)


def test_core_valid_calls_of_the_table_succeed() -> None:
    # so that an accepted bad array is compared with a real result, not with another refusal
    for name, (call, valid) in CORE_ARRAY_CALLS.items():
        if hasattr(_core, name.split(".")[0]):
            call(valid)


def test_core_tail_integral_methods_stay_finite_or_refuse() -> None:
    if not hasattr(_core, "tail_integral"):
        pytest.skip("_core.tail_integral is not in this build")
    # I_β(a) = ∫₁^∞ u^(−β)(1 − cos au) du lies in [0, 2/(β − 1)]; → 1/(β − 1) as a → ∞
    for method in ("auto", "series", "contour"):
        for a in (0.0, 1e-6, 1.0, 1e3, 1e6):
            try:
                v = _core.tail_integral(2.0, a, method)
            except rt.RubbertracError:
                continue
            # I_β lies in [0, 2/(β − 1)] = [0, 2]; a value outside it must be refused instead
            assert 0.0 <= v <= 2.0, (a, method, v)


def test_every_core_function_is_called_with_bad_input() -> None:
    functions = {
        n
        for n in dir(_core)
        if not n.startswith("_")
        and callable(getattr(_core, n))
        and not isinstance(getattr(_core, n), type)
    }
    covered = {n.split(".")[0] for n in CORE_ARRAY_CALLS} | {
        n.split("-")[0] for n in CORE_SCALAR_CASES
    }
    # no arguments, nothing to refuse
    argless = {"get_num_threads", "named_readings", "flash_defaults", "limits", "reader_constants"}
    assert functions - argless <= covered, sorted(functions - covered)


def test_more_log_lags_than_exist_gives_every_lag_without_allocating_them() -> None:
    # n_lags beyond the number of distinct lags is clipped (documented), not attempted
    z = np.sin(np.arange(100.0))
    h = rt.height_difference_correlation(z, 1e-4, lags="log", n_lags=10**12)
    np.testing.assert_array_equal(np.rint(h.lag / 1e-4), np.arange(1, 100))
    t = rt.Track.from_scan(
        rt.synthesize_profile(2.3, 1e-3, 4e-3, 4096, 1e-4, seed=1), 1e-4, n_lags=10**12
    )
    assert 2 < t.D < 3
