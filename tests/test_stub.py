"""The hand-written stub _core.pyi matches the compiled module, name by name."""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

import rubbertrac_rs
from rubbertrac_rs import _core

STUB = Path(rubbertrac_rs.__file__).with_name("_core.pyi")


def _stub_names() -> dict[str, ast.AST]:
    tree = ast.parse(STUB.read_text())
    return {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef | ast.ClassDef)}


def test_stub_and_binary_define_the_same_names() -> None:
    stub = set(_stub_names())
    binary = {n for n in dir(_core) if not n.startswith("_")}
    assert stub == binary, f"only in stub: {stub - binary}; only in binary: {binary - stub}"


def test_stub_signatures_match_binary_parameters() -> None:
    for name, node in _stub_names().items():
        if not isinstance(node, ast.FunctionDef):
            continue
        sig = inspect.signature(getattr(_core, name))
        stub_params = [a.arg for a in node.args.args + node.args.kwonlyargs]
        assert stub_params == list(sig.parameters), name


def _stub_members(node: ast.ClassDef) -> set[str]:
    names: set[str] = set()
    for item in node.body:
        if isinstance(item, ast.FunctionDef):
            names.add(item.name)
        elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
            names.add(item.target.id)
    return {n for n in names if not n.startswith("_")}


def test_stub_classes_have_the_binary_classes_methods_and_attributes() -> None:
    for name, node in _stub_names().items():
        if not isinstance(node, ast.ClassDef):
            continue
        cls = getattr(_core, name)
        if isinstance(cls, type) and issubclass(cls, BaseException):
            continue  # exception classes carry BaseException's members
        binary = {n for n in vars(cls) if not n.startswith("_")}
        stub = _stub_members(node)
        assert stub == binary, (
            f"{name}: only in stub {stub - binary}; only in binary {binary - stub}"
        )


def test_stub_method_signatures_match_binary_parameters() -> None:
    for name, node in _stub_names().items():
        if not isinstance(node, ast.ClassDef):
            continue
        cls = getattr(_core, name)
        for item in node.body:
            if not isinstance(item, ast.FunctionDef) or item.name.startswith("__"):
                continue
            if any(isinstance(d, ast.Name) and d.id == "property" for d in item.decorator_list):
                continue
            try:
                sig = inspect.signature(getattr(cls, item.name))
            except (TypeError, ValueError):
                continue  # a builtin without a text signature
            stub_params = [a.arg for a in item.args.args + item.args.kwonlyargs]
            binary_params = [p for p in sig.parameters if p not in ("self", "cls", "$self")]
            stub_params = [p for p in stub_params if p not in ("self", "cls")]
            assert stub_params == binary_params, f"{name}.{item.name}"


def test_py_typed_marker_ships() -> None:
    assert Path(rubbertrac_rs.__file__).with_name("py.typed").exists()


def test_every_public_name_of_the_submodules_is_exported_at_top_level() -> None:
    import rubbertrac_rs.contact
    import rubbertrac_rs.friction
    import rubbertrac_rs.io
    import rubbertrac_rs.material
    import rubbertrac_rs.surface
    import rubbertrac_rs.tire

    for mod in (
        rubbertrac_rs.contact,
        rubbertrac_rs.friction,
        rubbertrac_rs.io,
        rubbertrac_rs.material,
        rubbertrac_rs.surface,
        rubbertrac_rs.tire,
    ):
        missing = set(mod.__all__) - set(rubbertrac_rs.__all__)
        assert not missing, f"{mod.__name__}: {missing}"
        for name in mod.__all__:
            assert getattr(rubbertrac_rs, name) is getattr(mod, name)


def test_the_python_layer_declares_no_default_of_its_own_but_reads_the_cores() -> None:
    # the despike and PSD defaults, the height limit and the thread cap live in the core
    import inspect

    import rubbertrac_rs as rt
    from rubbertrac_rs import _core, _threads, _validation

    lim = dict(_core.limits())
    d = inspect.signature(rt.despike).parameters
    assert d["window"].default == lim["despike_window"] == 401
    assert d["threshold"].default == lim["despike_threshold"]
    assert d["floor"].default == lim["despike_floor"]
    assert d["max_passes"].default == lim["despike_max_passes"]
    p = inspect.signature(rt.power_spectrum).parameters
    assert p["max_gap"].default == lim["psd_max_gap"]
    assert p["max_bridged_fraction"].default == lim["psd_max_bridged_fraction"]
    assert _validation.MAX_ABS_HEIGHT == lim["max_abs_height"]
    assert lim["zero_celsius_kelvin"] == 273.15 and lim["general_pm_cover_rtol"] > 0
    named = dict(_core.named_readings())
    fm = inspect.signature(rt.FrictionModel).parameters
    assert fm["spectrum_length"].default == named["spectrum_length"]
    assert fm["hysteresis_prefactor"].default == named["hysteresis_prefactor"]
    th = inspect.signature(rt.FlashTemperature).parameters
    assert th["contact_length"].default == named["thermal_contact_length"]
    assert th["heat_area"].default == named["thermal_heat_area"]
    assert _threads.MAX_THREADS == lim["max_threads"]
