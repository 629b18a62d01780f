"""Small scalar numerics shared by the Python layer (SciPy is not a runtime dependency)."""

from __future__ import annotations

import math
from collections.abc import Callable


def golden_min(
    f: Callable[[float], float], a: float, b: float, *, xtol: float = 0.0, max_iter: int = 200
) -> tuple[float, float]:
    """(x, f(x)) at the minimum of a unimodal ``f`` on [a, b] by golden-section search, until
    the bracket is narrower than ``xtol`` or after ``max_iter`` steps (each shrinks it by
    0.618); x is the better of the last two interior points."""
    r = (math.sqrt(5.0) - 1.0) / 2.0
    x1, x2 = b - r * (b - a), a + r * (b - a)
    f1, f2 = f(x1), f(x2)
    for _ in range(max_iter):
        if b - a <= xtol:
            break
        if f1 <= f2:
            b, x2, f2 = x2, x1, f1
            x1 = b - r * (b - a)
            f1 = f(x1)
        else:
            a, x1, f1 = x1, x2, f2
            x2 = a + r * (b - a)
            f2 = f(x2)
    return (x1, f1) if f1 <= f2 else (x2, f2)
