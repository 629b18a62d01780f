"""The core's scalar minimiser as the Python layer uses it (Brent's method, one home)."""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st
from rubbertrac_rs import _core


@given(c=st.floats(-5.0, 5.0), w=st.floats(0.5, 10.0))
def test_minimize_scalar_finds_the_vertex_of_a_parabola(c: float, w: float) -> None:
    x, fx = _core.minimize_scalar(lambda t: (t - c) ** 2 + 1.0, c - w, c + 0.7 * w, 1e-12)
    # f = 1 + (t − c)² is flat to rounding within √ε ≈ 1.5e-8 of the vertex: no minimiser
    # locates x better than that, whatever its xtol
    assert x == pytest.approx(c, abs=3e-8 * (1 + abs(c)))
    assert fx == pytest.approx(1.0, abs=1e-15)


def test_minimize_scalar_returns_an_end_point_when_the_minimum_lies_there() -> None:
    x, fx = _core.minimize_scalar(math.exp, 0.0, 2.0, 1e-10)
    assert (x, fx) == (0.0, 1.0)


def test_minimize_scalar_re_raises_what_the_function_raises() -> None:
    def f(t: float) -> float:
        if t > 0.5:
            raise KeyError("from the callable")
        return t

    with pytest.raises(KeyError, match="from the callable"):
        _core.minimize_scalar(f, 0.0, 1.0, 1e-8)
    with pytest.raises(TypeError):
        _core.minimize_scalar(lambda t: "not a number", 0.0, 1.0, 1e-8)  # type: ignore[arg-type, return-value]
