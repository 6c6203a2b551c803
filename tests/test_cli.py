"""The command line: tables, JSON, exit codes and error messages."""

import json
import subprocess
import sys

import pytest

from mhdscram.cli import main


def test_inlet_table(capsys):
    assert main(["inlet", "--mach", "8"]) == 0
    out = capsys.readouterr().out
    for label in ("freestream", "inlet_shock1", "inlet_exit", "beta [deg]", "cowl height"):
        assert label in out
    assert "17.464" in out and "19.884" in out  # table 4.3 shock angles


def test_inlet_json_is_plain_data(capsys):
    assert main(["inlet", "--mach", "12", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["stations"]["inlet_exit"]["temperature"] == pytest.approx(1063.80, rel=1e-3)
    assert set(data["stations"]) == {"freestream", "inlet_shock1", "inlet_exit"}


def test_model_limit_is_one_line_on_stderr_and_exit_1(capsys):
    assert main(["inlet", "--mach", "1.6"]) == 1
    err = capsys.readouterr().err
    assert err.startswith("mhdscram inlet: error: inlet") and "detaches" in err
    assert "Traceback" not in err


def test_bad_argument_exits_non_zero_with_usage(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["inlet", "--mach", "fast"])
    assert exit_info.value.code == 2
    assert "invalid float value: 'fast'" in capsys.readouterr().err


def test_python_dash_m_entry_point():
    done = subprocess.run([sys.executable, "-m", "mhdscram", "inlet", "--mach", "15"],
                          capture_output=True, text=True, check=True)
    assert "inlet_exit" in done.stdout
