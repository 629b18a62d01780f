"""One immutability and pickling scheme for every model object that holds a compiled kernel."""

from __future__ import annotations

import pickle
from typing import Any

import numpy as np
import pytest
import rubbertrac_rs as rt
from rubbertrac_rs._immutable import Immutable

PM = 1.5 * 4000.0 / (0.2 * 0.15)
P = PM * np.geomspace(1e-3, 1.0, 50)


def _objects() -> list[Any]:
    return [
        rt.representative_compound(),
        rt.WLF(8.86, 101.6, 20.0),
        rt.Arrhenius(1e5, 0.0),
        rt.ShiftTable([0.0, 1.0], [1.0, 0.0]),
        rt.Track(2.4, 1e-3, 1e-2, model="eq9"),
        rt.BrushTire(4000.0, 0.15, 0.2, 3e7, mu0=1.0, mu_s=1.2, n=0.2),
        rt.GeneralBrushTire(4000.0, 0.15, 0.2, 3e7, mu=(P, (P / PM) ** -0.2), mu_s=1.2),
        rt.FlashTemperature(),
    ]


@pytest.mark.parametrize("obj", _objects(), ids=lambda o: type(o).__name__)
def test_model_objects_refuse_changes_the_same_way(obj: Any) -> None:
    assert isinstance(obj, Immutable)
    name = type(obj).__name__
    with pytest.raises(AttributeError, match=rf"^{name} is immutable: cannot set 'anything'"):
        obj.anything = 1.0
    with pytest.raises(AttributeError, match=rf"^{name} is immutable: cannot delete '_kernel'"):
        del obj._kernel


@pytest.mark.parametrize("obj", _objects(), ids=lambda o: type(o).__name__)
def test_model_objects_pickle_to_an_equal_working_object(obj: Any) -> None:
    back = pickle.loads(pickle.dumps(obj))
    assert type(back) is type(obj)
    with pytest.raises(AttributeError, match="immutable"):
        back.anything = 1.0
    if hasattr(obj, "log_at"):
        np.testing.assert_array_equal(back.log_at([0.0, 0.5]), obj.log_at([0.0, 0.5]))
    if hasattr(obj, "storage"):
        w = np.logspace(-2, 6, 9)
        np.testing.assert_array_equal(back.storage(w, 20.0), obj.storage(w, 20.0))
    if hasattr(obj, "curve"):
        s = np.linspace(0.05, 1.0, 5)
        np.testing.assert_array_equal(back.curve(s).mu, obj.curve(s).mu)
    if hasattr(obj, "temperature_rise"):
        assert back == obj and back.temperature_rise(1e5, 1.0, 1e-2) == obj.temperature_rise(
            1e5, 1.0, 1e-2
        )
    if isinstance(obj, rt.Track):
        assert (back.D, back.xi_perp, back.xi_par, back.sigma) == (
            obj.D,
            obj.xi_perp,
            obj.xi_par,
            obj.sigma,
        )
