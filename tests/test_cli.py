"""The command line ``python -m rubbertrac_rs analyse``: output, plot, exit codes."""

from __future__ import annotations

import contextlib
import io
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import rubbertrac_rs as rt
from rubbertrac_rs.__main__ import main

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _json_tail(out: str) -> dict:
    """The JSON object printed after the human-readable report by ``--json``."""
    start = out.index("\n{") + 1
    return json.loads(out[start:])


@pytest.fixture(scope="module")
def default_run() -> tuple[int, str, str]:
    """One run on the bundled default (the CAPTIF station 0 profile), shared by the checks
    (``capsys`` is per test, so the run captures its own output)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(["analyse", "--no-plot", "--json"])
    return code, out.getvalue(), err.getvalue()


def test_analyse_default_exits_zero_and_prints_the_descriptors(default_run) -> None:
    code, out, err = default_run
    assert code == 0, err
    assert "20211011_aylesbury_dec_station_0.dat" in out
    for label in ("C_z fit", "D      =", "ξ⊥     =", "ξ∥     =", "PSD fit", "heights", "summits"):
        assert label in out


def test_analyse_json_holds_physical_descriptors_of_the_default_scan(default_run) -> None:
    code, out, _ = default_run
    assert code == 0
    result = _json_tail(out)
    fit = result["hdc_fit"]
    # A road texture: rough but not noise (2 < D < 3), macrotexture amplitudes and lengths in
    # millimetres (see tests/test_captif_pipeline.py for the justification of the bounds).
    assert 2.05 < fit["D"] < 2.95
    assert 0.1e-3 < fit["xi_perp"] < 10e-3
    assert 0.3e-3 < fit["xi_par"] < 50e-3
    assert fit["D_err"] > 0 and fit["xi_perp_err"] > 0 and fit["xi_par_err"] > 0
    assert result["points"] == 51067
    assert 0 < result["despiked"] < 0.01 * result["points"]
    # the Eq. 9 cross-check must be determined on the bundled default (it is the demo)
    assert result["psd_fit_error"] is None
    assert 2.0 < result["psd_fit"]["D"] < 3.0
    assert result["heights"]["sigma"] > 0 and result["summits"]["count"] >= 2
    assert "plot" not in result


def test_analyse_without_json_prints_no_json(capsys: pytest.CaptureFixture[str]) -> None:
    path = rt.example_path("captif-1")
    assert main(["analyse", str(path), "--no-plot"]) == 0
    out = capsys.readouterr().out
    assert "20211011_aylesbury_dec_station_1.dat" in out and "{" not in out


def test_analyse_writes_a_valid_png_plot(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    pytest.importorskip("matplotlib")
    out_dir = tmp_path / "plots"
    code = main(["analyse", "--out", str(out_dir), "--json"])
    captured = capsys.readouterr()
    assert code == 0, captured.err
    png = out_dir / "20211011_aylesbury_dec_station_0.png"
    assert png.is_file()
    data = png.read_bytes()
    assert data[:8] == PNG_SIGNATURE
    assert data[12:16] == b"IHDR" and data[-8:-4] == b"IEND"
    # 11 × 4.2 in at 120 dpi, two panels of curves: tens of kB, not an empty canvas
    assert len(data) > 20_000
    width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert width > 1000 and height > 400
    assert _json_tail(captured.out)["plot"] == str(png)


@pytest.mark.parametrize(
    ("content", "name"),
    [
        pytest.param(b"", "empty.dat", id="empty-file"),
        pytest.param(b"hello world\nthis is not a scan\n", "words.txt", id="text-without-numbers"),
        pytest.param(bytes(range(256)) * 8, "noise.bin", id="binary-garbage"),
        pytest.param(b"PK\x03\x04garbage", "broken.x3p", id="broken-zip"),
    ],
)
def test_unreadable_file_exits_2_with_the_reason_on_stderr(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], content: bytes, name: str
) -> None:
    path = tmp_path / name
    path.write_bytes(content)
    assert main(["analyse", str(path), "--no-plot"]) == 2
    captured = capsys.readouterr()
    assert captured.err.startswith("error: ")
    assert str(path) in captured.err
    assert "Traceback" not in captured.err


@pytest.mark.parametrize(
    "target",
    [pytest.param("missing.dat", id="missing-file"), pytest.param(".", id="a-directory")],
)
def test_file_system_errors_exit_2_without_a_traceback(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], target: str
) -> None:
    assert main(["analyse", str(tmp_path / target), "--no-plot"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "Errno" in err


def test_file_without_read_permission_exits_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    # chmod 000 does not stop root (CI containers), so the read itself is made to fail
    path = tmp_path / "locked.dat"
    path.write_text("1.0\n2.0\n")

    def denied(self: Path) -> bytes:
        raise PermissionError(13, "Permission denied", str(self))

    monkeypatch.setattr(Path, "read_bytes", denied)
    assert main(["analyse", str(path), "--no-plot"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "Permission denied" in err and str(path) in err


def test_bad_option_value_exits_2_naming_it(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["analyse", "--no-plot", "--nperseg", "1"]) == 2
    assert "nperseg" in capsys.readouterr().err


def test_module_help_runs_in_a_subprocess() -> None:
    env = dict(os.environ, PYTHONIOENCODING="utf-8")
    proc = subprocess.run(
        [sys.executable, "-m", "rubbertrac_rs", "analyse", "--help"],
        capture_output=True,
        text=True,
        timeout=60,
        env=env,
    )
    assert proc.returncode == 0, proc.stderr
    for option in ("--no-plot", "--json", "--nperseg", "--max-gap", "--dx", "--out"):
        assert option in proc.stdout
    assert proc.stdout.startswith("usage: rubbertrac analyse")


def test_analyse_default_runs_friction_and_the_tire_on_the_built_in_compound(default_run) -> None:
    code, out, _ = default_run
    assert code == 0
    assert "representative E-SBR compound (built in, not a measurement)" in out
    f = _json_tail(out)["friction"]
    mu = np.array(f["mu"])
    # μ_k = μ_hys + μ_adh (Eq. 10) at every velocity, all of a rubber's magnitude
    np.testing.assert_allclose(mu, np.array(f["mu_hys"]) + np.array(f["mu_adh"]), rtol=1e-12)
    assert np.all((mu > 0.01) & (mu < 3.0))
    # with flash heating (the demo's default) the contact is hotter than the bulk, more so
    # the faster it slides
    tc = np.array(f["contact_temperature"])
    assert f["thermal"] and np.all(tc > f["temperature"]) and np.all(np.diff(tc) > 0)
    tires = f["tire"]
    assert [t["vehicle_speed"] for t in tires] == [10.0, 20.0, 30.0]
    for t in tires:
        # Fig. 2 of the paper: an interior peak at the slips where tires peak
        assert 0.03 <= t["peak_slip"] <= 0.25 and t["peak_mu"] > t["locked_mu"] > 0.0
    locked = [t["locked_mu"] for t in tires]
    assert locked[0] > locked[1] > locked[2]  # the locked-wheel μ falls with vehicle speed
