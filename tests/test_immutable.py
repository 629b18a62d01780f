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
        rt.Kraus(0.02, storage_ratio=0.4, loss_peak_ratio=2.0),
        rt.HeightDistribution.empirical(np.random.default_rng(0).normal(size=200)).affine(0.8, 0.2),
        rt.FrictionModel(
            rt.Track(2.4, 1e-3, 1e-2, model="eq9"), rt.representative_compound(), tau_s=1e6
        ),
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
    if hasattr(obj, "gw"):
        t = np.linspace(-1.0, 2.0, 7)
        np.testing.assert_array_equal(back.gw(1.5, t), obj.gw(1.5, t))
    if hasattr(obj, "evaluate") and hasattr(obj, "tire"):
        a, b = back.evaluate(3e5, 1.0, 20.0), obj.evaluate(3e5, 1.0, 20.0)
        assert a.mu == b.mu and a.solved == b.solved
    if isinstance(obj, rt.Kraus):
        assert back.loss_factor(0.05) == obj.loss_factor(0.05)
    if isinstance(obj, rt.Track):
        assert (back.D, back.xi_perp, back.xi_par, back.sigma) == (
            obj.D,
            obj.xi_perp,
            obj.xi_par,
            obj.sigma,
        )


class _Legacy:
    """Writes a pickle as an earlier version did: a given reduce tuple."""

    def __init__(self, *reduce: Any) -> None:
        self.reduce = reduce

    def __reduce__(self) -> tuple[Any, ...]:
        return self.reduce


def test_pickles_of_the_earlier_schemes_still_load() -> None:
    import copyreg

    from rubbertrac_rs.friction import _thermal
    from rubbertrac_rs.material import _master, _shift
    from rubbertrac_rs.tire import _brush

    sbr = rt.representative_compound()
    legacy = {
        "WLF": (_shift._restore_law, (rt.WLF, (8.86, 101.6, 20.0), None)),
        "FlashTemperature": (_thermal._rebuild, (rt.FlashTemperature()._arguments(),)),
        "BrushTire": (_brush._brush_tire, (4000.0, 0.15, 0.2, 3e7, 1.0, 1.2, 0.2)),
        "MasterCurve": (
            _master._rebuild,
            (sbr._recipe, sbr.t_ref, sbr.shift, sbr.kind, sbr.extrapolate, {"payne": None}),
        ),
        # attribute pickles (no kernel in the state): the kernel is rebuilt
        "Kraus": (
            copyreg._reconstructor,
            (rt.Kraus, object, None),
            {
                "gamma_c": 0.03,
                "storage_ratio": 0.4,
                "loss_peak_ratio": 1.8,
                "m": 0.5,
                "reference_amplitude": 0.001,
            },
        ),
    }
    for name, reduce in legacy.items():
        obj = pickle.loads(pickle.dumps(_Legacy(*reduce)))
        assert type(obj).__name__ == name
        with pytest.raises(AttributeError, match="immutable"):
            obj.anything = 1.0
    k = pickle.loads(pickle.dumps(_Legacy(*legacy["Kraus"])))
    ref = rt.Kraus(0.03, storage_ratio=0.4, loss_peak_ratio=1.8, reference_amplitude=0.001)
    assert k.storage_factor(0.1) == ref.storage_factor(0.1)


def test_assignment_raises_frozen_instance_error_like_the_dataclasses() -> None:
    from dataclasses import FrozenInstanceError

    for obj in _objects():
        with pytest.raises(FrozenInstanceError):
            obj.anything = 1.0


def test_general_tire_pickles_with_every_protocol() -> None:
    t = rt.GeneralBrushTire(4000.0, 0.15, 0.2, 3e7, mu=(P, (P / PM) ** -0.2), mu_s=1.2)
    s = np.linspace(0.05, 1.0, 5)
    for protocol in range(pickle.HIGHEST_PROTOCOL + 1):
        back = pickle.loads(pickle.dumps(t, protocol=protocol))
        np.testing.assert_array_equal(back.curve(s).mu, t.curve(s).mu)
