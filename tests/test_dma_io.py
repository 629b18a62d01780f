"""Readers of DMA data (rubbertrac_rs.load_dma, load_shift_factors) on the bundled pyvisco
files and on files written here, against independent reads (numpy.genfromtxt, xlrd)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
import rubbertrac_rs as rt

F = rt.DmaFormatError


def genfromtxt(name: str) -> np.ndarray:
    """The bundled CSV by numpy alone: names row and units row skipped."""
    return np.genfromtxt(rt.example_path(name), delimiter=",", skip_header=2)


def test_pyvisco_master_csv_is_read_in_si_units() -> None:
    d = rt.load_dma(rt.example_path("pyvisco-master"))
    ref = genfromtxt("pyvisco-master")
    assert d.modulus == "tensile" and d.temperature is None and d.isotherm is None
    np.testing.assert_array_equal(d.frequency, ref[:, 0])
    np.testing.assert_allclose(d.storage, ref[:, 1] * 1e6, rtol=1e-15)
    np.testing.assert_allclose(d.loss, ref[:, 2] * 1e6, rtol=1e-15)
    assert d.columns == {"frequency": "f", "storage": "E_stor", "loss": "E_loss"}


def test_pyvisco_raw_csv_has_temperatures_and_isotherm_numbers() -> None:
    d = rt.load_dma(rt.example_path("pyvisco-raw"))
    ref = genfromtxt("pyvisco-raw")
    assert d.temperature is not None and d.isotherm is not None
    np.testing.assert_array_equal(d.temperature, ref[:, 3])
    np.testing.assert_array_equal(d.isotherm, ref[:, 4].astype(int))
    assert np.unique(d.isotherm).size == 21


def test_eplexor_raw_xls_holds_the_same_sweep_as_the_csv() -> None:
    x = rt.load_dma(rt.example_path("eplexor-raw"))
    c = rt.load_dma(rt.example_path("pyvisco-raw"))
    assert x.modulus == "tensile" and len(x) == len(c)
    np.testing.assert_allclose(x.frequency, c.frequency, rtol=1e-12)
    np.testing.assert_allclose(x.storage, c.storage, rtol=1e-9)  # the CSV keeps 10 digits
    np.testing.assert_allclose(x.loss, c.loss, rtol=1e-9)
    assert x.temperature is not None and c.temperature is not None
    np.testing.assert_allclose(x.temperature, c.temperature, atol=1e-9)
    # "Strain dyn" in % becomes a fraction
    xlrd = pytest.importorskip("xlrd")
    sh = xlrd.open_workbook(str(rt.example_path("eplexor-raw"))).sheet_by_name("Exported Data")
    col = [sh.cell_value(0, j) for j in range(sh.ncols)].index("Strain dyn")
    assert x.strain_amplitude is not None
    np.testing.assert_allclose(
        x.strain_amplitude, [sh.cell_value(r, col) / 100 for r in range(2, sh.nrows)]
    )


def test_eplexor_master_reads_its_shiftlist_and_builds_a_curve() -> None:
    xlrd = pytest.importorskip("xlrd")
    d = rt.load_dma(rt.example_path("eplexor-master"))
    assert d.t_ref_nominal == 25.0 and d.wlf_constants == (13.5, 141.19)
    sh = xlrd.open_workbook(str(rt.example_path("eplexor-master"))).sheet_by_name("Shiftlist")
    rows = [(sh.cell_value(r, 0), sh.cell_value(r, 1)) for r in range(3, sh.nrows)]
    T = np.array([r[0] for r in rows])
    la = np.array([r[1] for r in rows])
    assert d.t_ref == T[la == 0.0][0]  # the reference isotherm's measured temperature
    assert d.shift_factors is not None
    np.testing.assert_allclose(d.shift_factors.log_at(T), la, atol=1e-12)
    c = d.master_curve()
    assert c.t_ref == d.t_ref and c.kind == "table"
    # at the nodes the table returns the file's values (tensile → shear by E = 3G)
    o = np.argsort(d.frequency, kind="stable")
    f, e1 = d.frequency[o], d.storage[o]
    keep = np.r_[True, np.diff(f) > 1e-9 * f[1:]] & np.r_[np.diff(f) > 1e-9 * f[:-1], True]
    np.testing.assert_allclose(c.storage(2 * np.pi * f[keep], d.t_ref), e1[keep] / 3, rtol=1e-12)
    s = rt.load_dma(rt.example_path("eplexor-master-shear"))
    assert s.modulus == "shear" and s.t_ref_nominal == -30.0


def test_master_curve_merges_the_repeated_frequency_by_geometric_mean() -> None:
    d = rt.load_dma(rt.example_path("pyvisco-master"))
    with pytest.raises(rt.InvalidDataError, match="duplicate"):
        d.master_curve(t_ref=-5.0, duplicates="error")
    c = d.master_curve(t_ref=-5.0)
    f = d.frequency
    i = int(np.flatnonzero(np.abs(np.diff(f)) <= 1e-9 * f[1:])[0])
    w = 2 * np.pi * f[i]
    assert c.storage(w, -5.0) == pytest.approx(np.sqrt(d.storage[i] * d.storage[i + 1]) / 3)
    assert c.loss(w, -5.0) == pytest.approx(np.sqrt(d.loss[i] * d.loss[i + 1]) / 3)
    others = np.r_[0:i, i + 2 : f.size]
    np.testing.assert_allclose(c.loss(2 * np.pi * f[others], -5.0), d.loss[others] / 3, rtol=1e-12)
    with pytest.raises(rt.InvalidParameterError, match="t_ref"):
        d.master_curve()
    with pytest.raises(rt.InvalidParameterError, match="duplicates"):
        d.master_curve(t_ref=-5.0, duplicates="drop")


def test_shift_factor_file_is_read_sorted_by_temperature() -> None:
    s = rt.load_shift_factors(rt.example_path("pyvisco-raw-shifts"))
    ref = genfromtxt("pyvisco-raw-shifts")
    np.testing.assert_allclose(s.log_at(ref[:, 0]), ref[:, 1], atol=1e-12)


def write(tmp_path: Path, name: str, text: str) -> Path:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def test_plain_csv_with_stated_columns_and_units(tmp_path: Path) -> None:
    p = write(tmp_path, "g.csv", "freq,Gp,Gpp,Temp\n10,1500,300,293.15\n100,2500,700,293.15\n")
    d = rt.load_dma(
        p,
        columns={"frequency": "freq", "storage": "Gp", "loss": "Gpp", "temperature": "Temp"},
        units={"frequency": "rad/s", "storage": "kPa", "loss": "kPa", "temperature": "K"},
        modulus="shear",
    )
    np.testing.assert_allclose(d.frequency, [10 / (2 * np.pi), 100 / (2 * np.pi)])
    np.testing.assert_allclose(d.storage, [1.5e6, 2.5e6])
    assert d.temperature is not None
    np.testing.assert_allclose(d.temperature, [20.0, 20.0])
    assert d.modulus == "shear"


def test_headerless_columns_by_index_and_decimal_comma(tmp_path: Path) -> None:
    p = write(tmp_path, "h.txt", "1,0;2,5;0,5\n10,0;3,5;1,25\n")
    d = rt.load_dma(
        p,
        columns={"frequency": 0, "storage": 1, "loss": 2},
        units={"frequency": "Hz", "storage": "MPa", "loss": "MPa"},
        modulus="tensile",
    )
    np.testing.assert_allclose(d.frequency, [1.0, 10.0])
    np.testing.assert_allclose(d.storage, [2.5e6, 3.5e6])
    np.testing.assert_allclose(d.loss, [0.5e6, 1.25e6])


def test_whitespace_delimited_with_units_row(tmp_path: Path) -> None:
    p = write(tmp_path, "w.dat", "f G' G''\nHz MPa MPa\n1 2 0.5\n2 3 0.7\n")
    d = rt.load_dma(p)
    assert d.modulus == "shear"
    np.testing.assert_allclose(d.loss, [0.5e6, 0.7e6])


@pytest.mark.parametrize(
    ("text", "kwargs", "match"),
    [
        ("a,b,c\nHz,MPa,MPa\n1,2,3\n", {}, "no frequency column"),
        ("f,E',E''\nHz,bar,MPa\n1,2,3\n", {}, "unknown unit 'bar'"),
        ("f,E',E''\nMPa,MPa,MPa\n1,2,3\n", {}, "not one of frequency"),
        ("f,E',E''\n1,2,3\n", {}, "has no unit"),
        ("f,E',E''\nHz,MPa,MPa\n1,2,x\n", {}, "'x' is not a number"),
        ("f,S',S''\nHz,MPa,MPa\n1,2,3\n", {"columns": {"storage": "S'", "loss": "S''"}}, "tensile"),
        ("f,E',E''\nHz,MPa,MPa\n1,2\n", {}, "fewer than"),
        ("f,E',E'',T,Set\nHz,MPa,MPa,C,-\n1,2,3,4,0.5\n", {}, "whole numbers"),
        ("f,E',E''\nHz,MPa,MPa\n", {}, "no data rows"),
        ("f,freq,E',E''\nHz,Hz,MPa,MPa\n1,1,2,3\n", {}, "could each be the frequency"),
        ("f,E',E''\nHz,MPa,MPa\n1,2,3\n", {"columns": {"storage": "Z"}}, "no column 'Z'"),
        ("f,E',E''\nHz,MPa,MPa\n1,2,3\n", {"columns": {"storage": 7}}, "outside"),
    ],
)
def test_unreadable_files_name_the_file_column_and_problem(
    tmp_path: Path, text: str, kwargs: dict[str, Any], match: str
) -> None:
    p = write(tmp_path, "bad.csv", text)
    with pytest.raises(F, match=match) as e:
        rt.load_dma(p, **kwargs)
    assert str(p) in str(e.value)
    assert isinstance(e.value, rt.InvalidDataError) and isinstance(e.value, ValueError)


def test_bad_arguments_and_missing_files(tmp_path: Path) -> None:
    with pytest.raises(F, match="no such file"):
        rt.load_dma(tmp_path / "none.csv")
    with pytest.raises(F, match="xlsx"):
        rt.load_dma(write(tmp_path, "a.xlsx", "x"))
    with pytest.raises(F, match="readable"):
        rt.load_dma(write(tmp_path, "a.xls", "not a workbook"))
    p = write(tmp_path, "ok.csv", "f,E',E''\nHz,MPa,MPa\n1,2,3\n")
    with pytest.raises(rt.InvalidParameterError, match="modulus"):
        rt.load_dma(p, modulus="bulk")
    with pytest.raises(rt.InvalidParameterError, match="role"):
        rt.load_dma(p, columns={"speed": "f"})
    with pytest.raises(F, match="no such file"):
        rt.load_shift_factors(tmp_path / "none.csv")
    with pytest.raises(F, match="log_aT"):
        rt.load_shift_factors(p)


@pytest.mark.parametrize(
    ("cells", "match"),
    [
        ("1,,3", r"column \"E'\" \(storage\), data row 2: value nan is empty"),
        ("1,nan,3", "data row 2: value nan is empty or not finite"),
        ("1,-2,3", r"\(storage\), data row 2: value -2.0 is not > 0"),
        ("1,2,inf", r"\(loss\), data row 2: value inf"),
        ("1,1e400,3", "data row 2"),
        ("0,2,3", r"\(frequency\), data row 2: value 0.0 is not > 0"),
    ],
)
def test_bad_cells_are_refused_on_reading_with_the_row(
    tmp_path: Path, cells: str, match: str
) -> None:
    p = write(tmp_path, "cells.csv", f"f,E',E''\nHz,MPa,MPa\n1,2,3\n{cells}\n")
    with pytest.raises(F, match=match) as e:
        rt.load_dma(p)
    assert str(p) in str(e.value)


def test_messages_name_the_file_once_and_a_non_ascii_delimiter_reads(tmp_path: Path) -> None:
    p = write(tmp_path, "a.xlsx", "x")
    with pytest.raises(F) as e:
        rt.load_dma(p)
    assert str(e.value) == f"{p}: .xlsx is not read; export as .csv or .xls"
    q = write(tmp_path, "mu.txt", "f\u00b5E'\u00b5E''\nHz\u00b5MPa\u00b5MPa\n1\u00b52\u00b53\n")
    d = rt.load_dma(q, delimiter="\u00b5", units={"frequency": None})
    np.testing.assert_array_equal(d.storage, [2e6])


def test_values_beyond_a_double_in_si_and_huge_isotherm_numbers_are_refused(
    tmp_path: Path,
) -> None:
    p = write(tmp_path, "big.csv", "f,E',E''\nHz,MPa,MPa\n1,2,1e308\n")
    with pytest.raises(F, match=r"\(loss\), data row 1: value 1e\+308 MPa is beyond"):
        rt.load_dma(p)
    p = write(tmp_path, "iso.csv", "f,E',E'',Set\nHz,MPa,MPa,-\n1,2,3,1e20\n")
    with pytest.raises(F, match="whole numbers"):
        rt.load_dma(p)
