"""The command line: tables, JSON, exit codes and error messages."""

import json
import subprocess
import sys

import numpy as np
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


def test_out_of_range_mach_is_one_line_on_stderr_and_exit_1(capsys):
    for mach in ("1.6", "40"):
        assert main(["inlet", "--mach", mach]) == 1
        err = capsys.readouterr().err
        assert err.startswith("mhdscram inlet: error: mach:") and "Traceback" not in err


def test_bad_argument_exits_non_zero_with_usage(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["inlet", "--mach", "fast"])
    assert exit_info.value.code == 1  # a usage error is bad input
    assert "invalid float value: 'fast'" in capsys.readouterr().err


def test_python_dash_m_entry_point():
    done = subprocess.run([sys.executable, "-m", "mhdscram", "inlet", "--mach", "15"],
                          capture_output=True, text=True, check=True)
    assert "inlet_exit" in done.stdout


def test_evaluate_tables(capsys):
    assert main(["evaluate", "--mach", "8"]) == 0
    out = capsys.readouterr().out
    for label in ("combustor_exit", "generator_exit", "nozzle_exit", "total Isp (thesis)",
                  "electric power to the load", "nozzle_open"):
        assert label in out


def test_evaluate_json_and_options(capsys):
    assert main(["evaluate", "--mach", "12", "--magnetic-field", "1.0", "--load-factor", "2",
                 "--generator-angle-deg", "2", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["magnetic_field"] == 1.0 and data["generator_angle_deg"] == 2.0
    assert data["lorentz_power"] / data["electric_power"] == pytest.approx(2.0)
    assert main(["evaluate", "--mach", "12", "--no-mhd", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["electric_power"] == 0.0


def test_evaluate_bad_input_exits_1_naming_the_field(capsys):
    assert main(["evaluate", "--mach", "8", "--load-factor", "0.5"]) == 1
    err = capsys.readouterr().err
    assert "load_factor" in err and "Traceback" not in err


def test_evaluate_model_limit_exits_1(capsys):
    assert main(["evaluate", "--mach", "8", "--magnetic-field", "2.5", "--conductivity", "500",
                 "--load-factor", "3"]) == 1
    assert "generator" in capsys.readouterr().err


def test_validate_one_table(capsys):
    assert main(["validate", "--table", "4.10"]) == 0
    out = capsys.readouterr().out
    assert "Table 4.10" in out and "1 passed, 0 failed" in out


def test_validate_unknown_table(capsys):
    assert main(["validate", "--table", "9.9"]) == 1
    assert "unknown table" in capsys.readouterr().err


def test_fractional_mach_evaluates(capsys):
    assert main(["evaluate", "--mach", "9.3", "--magnetic-field", "1.7", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["mach"] == 9.3


def test_sweep_command_writes_points(tmp_path, capsys):
    sweep = tmp_path / "tiny.yaml"
    sweep.write_text("schema_version: 1\nname: tiny\nmode: evaluate\nbase: {mach: 10}\n"
                     "parameters:\n  magnetic_field: [0.5, 1.0]\ncombine: grid\n")
    assert main(["sweep", str(sweep), "-o", str(tmp_path / "out")]) == 0
    rows = (tmp_path / "out" / "points.csv").read_text().strip().splitlines()
    assert len(rows) == 3 and "isp" in rows[0]


def test_study_commands_reject_bad_input(tmp_path, capsys):
    assert main(["front", "--mach", "30", "-o", str(tmp_path)]) == 1
    assert main(["multipoint", str(tmp_path / "missing.yaml")]) == 1
    assert main(["sweep", str(tmp_path / "missing.yaml")]) == 1
    assert "Traceback" not in capsys.readouterr().err


# --- input and output handling (issue 9, item 2) -----------------------------------------

import pathlib  # noqa: E402
import time  # noqa: E402
from types import SimpleNamespace  # noqa: E402

from mhdscram.cli import output_folder, solve_exit_code, write_result  # noqa: E402
from mhdscram.design import core  # noqa: E402
from mhdscram.design.problem import ProblemError, from_text  # noqa: E402
from mhdscram.report import number, table  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
GOOD = (ROOT / "designs" / "thesis_base_case.yaml").read_text()


def _lines(text):
    with pytest.raises(ProblemError) as info:
        from_text(text, "p.yaml")
    return info.value.lines()


def test_a_key_given_twice_is_an_error_naming_both_lines():
    lines = _lines(GOOD + "flight: {mach: 10}\n")
    first = next(i for i, line in enumerate(GOOD.splitlines(), 1) if line.startswith("flight"))
    last = len(GOOD.splitlines()) + 1
    assert lines == [f"p.yaml:{last}: flight: given twice (lines {first} and {last}); keep one"]
    twice = GOOD.replace("design_variables:\n", "design_variables:\n"
                         "  load_factor: {initial: 1.6, lower: 1.0, upper: 3.0}\n")
    assert any("design_variables.load_factor: given twice" in line for line in _lines(twice))


def test_nested_aliases_are_refused_at_once():
    laughs = "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
        f"{c}: &{c} [{', '.join(['*' + p] * 9)}]\n" for p, c in zip("abcdefgh", "bcdefghi"))
    start = time.perf_counter()
    lines = _lines(laughs)
    assert time.perf_counter() - start < 1.0
    assert lines == ["p.yaml:2: (file): not valid YAML: aliases (*name) are not accepted in "
                     "mhdscram files; write the value out"]


def test_an_unknown_design_variable_is_unknown_even_when_incomplete():
    lines = _lines(GOOD.replace("design_variables:\n",
                                "design_variables:\n  wing_span: {upper: 3}\n"))
    assert len(lines) == 1 and "design_variables.wing_span: unknown design input" in lines[0]


@pytest.mark.parametrize("where", ["file", "under_file", "unwritable"])
def test_a_bad_output_folder_is_one_line_and_exit_1_before_solving(tmp_path, capsys, where):
    blocker = tmp_path / "blocker"
    blocker.write_text("")
    target = {"file": blocker, "under_file": blocker / "out",
              "unwritable": pathlib.Path("/proc/mhdscram-out")}[where]
    for command in (["optimise"], ["figures"], ["front", "--mach", "12"]):
        start = time.perf_counter()
        assert main(command + ["-o", str(target)]) == 1
        captured = capsys.readouterr()
        assert captured.out == "" and time.perf_counter() - start < 5.0  # nothing solved
        assert len(captured.err.strip().splitlines()) == 1 and str(target) in captured.err


def _fake(success=True, violated=(), status="Solve_Succeeded"):
    return SimpleNamespace(success=success, violated=list(violated), status=status)


def test_exit_code_2_says_infeasible_when_a_constraint_is_violated(capsys):
    assert solve_exit_code(_fake(), "optimise") == 0
    assert solve_exit_code(_fake(violated=["max_temperature"]), "optimise") == 2
    assert "infeasible in the exact model: max_temperature" in capsys.readouterr().err
    assert solve_exit_code(_fake(False, ["M8: exact model rejects the design"],
                                 "Maximum_Iterations_Exceeded"), "multipoint") == 2
    err = capsys.readouterr().err
    assert "infeasible" in err and "Maximum_Iterations_Exceeded" in err
    assert solve_exit_code(_fake(False, (), "Maximum_Iterations_Exceeded"), "optimise") == 2
    assert "IPOPT stopped without a solution" in capsys.readouterr().err


def test_a_constraint_the_exact_model_violates_is_flagged():
    """satisfied_exact, violated and feasible_exact are computed, never assumed."""
    from mhdscram.design.problem import Bound

    hot = SimpleNamespace(max_temperature=3600.0)
    cool = SimpleNamespace(max_temperature=3500.5)  # within 1 K (EXACT_TOLERANCE x 1000 K)
    bound = Bound("max_temperature", upper=3500.0)
    args = ("path", None, 3500.0, np.array([3499.0, 3500.0]))
    assert core.constraint_report(bound, *args, hot, {}, 1000.0)["satisfied_exact"] is False
    assert core.constraint_report(bound, *args, cool, {}, 1000.0)["satisfied_exact"] is True
    # a large bound is met to SMOOTH_GAP of itself: 95 MW at 2.3 kW short (a front point)
    power = Bound("electric_power", lower=94.868e6)
    at = ("scalar", 94.868e6, None, np.array([94.868e6]))
    short = SimpleNamespace(electric_power=94.8657e6)
    assert core.constraint_report(power, *at, short, {}, 1e6)["satisfied_exact"] is True
    far = SimpleNamespace(electric_power=94.868e6 * (1 - 2 * core.SMOOTH_GAP))
    assert core.constraint_report(power, *at, far, {}, 1e6)["satisfied_exact"] is False
    report = core.constraint_report(bound, *args, hot, {}, 1000.0)
    point = core.PointResult(12.0, 1.0, {}, 1.0, 1.0, [report], engine=None, exact_error="x")
    result = core.DesignResult("p", True, "Solve_Succeeded", "isp", "maximize", "mean", 1.0,
                               1.0, [point], [], 3, {})
    assert result.violated == ["max_temperature", "exact model rejects the design"]
    assert result.feasible_exact is False
    assert result.to_dict()["violated"] == result.violated


def test_usage_errors_exit_1_and_help_states_ranges_units_and_exit_codes(capsys):
    with pytest.raises(SystemExit) as info:
        main(["optimise", "--bogus"])
    assert info.value.code == 1
    with pytest.raises(SystemExit) as info:
        main(["evaluate", "--help"])
    assert info.value.code == 0
    text = " ".join(capsys.readouterr().out.split())
    assert "0 to 20 T" in text and "0 to <45 deg" in text and "0.1 to 5 m" in text
    assert "exit codes: 0 done; 1 bad input" in text and "2 not converged or infeasible" in text


def test_underscore_and_dash_spellings_of_thermally_perfect(capsys):
    assert main(["inlet", "--mach", "10", "--gas", "thermally_perfect", "--json"]) == 0
    underscore = capsys.readouterr().out
    assert main(["inlet", "--mach", "10", "--gas", "thermally-perfect", "--json"]) == 0
    assert capsys.readouterr().out == underscore


def test_negative_zero_is_printed_as_zero():
    assert number(-0.0) == "0" and number(-1e-320, "{:.3f}") == "0.000" and number(-0.5) == "-0.5"
    assert "-0" not in table([("a", {"v": -0.0})], (("v", "v", "{:.2f}"),))


def test_a_failed_write_after_a_solve_keeps_the_result(tmp_path, capsys):
    point = core.PointResult(12.0, 1.0, {"magnetic_field": 1.0}, 1.0, None, [])
    result = core.DesignResult("lost", True, "Solve_Succeeded", "isp", "maximize", "mean", 1.0,
                               None, [point], [], 3, {"build": 0.0, "solve": 0.0})
    out = output_folder(tmp_path / "out", None)
    out.rmdir()  # the folder vanishes during the solve
    written = write_result(result, out)
    err = capsys.readouterr().err
    assert "cannot write to" in err and "the result went to" in err
    assert json.loads(written[0].read_text())["problem"] == "lost"
    written[0].unlink()


def test_a_python_objective_that_raises_is_one_line_at_check(tmp_path, monkeypatch, capsys):
    (tmp_path / "my_objectives.py").write_text(
        "def broken(outputs, design):\n    return outputs['no_such_output']\n"
        "def wordy(outputs, design):\n    return 'fast'\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    for name, why in (("broken", "raised KeyError"), ("wordy", "returned str")):
        problem = tmp_path / f"{name}.yaml"
        problem.write_text(GOOD.replace("maximize: total_isp", f"maximize: my_objectives:{name}"))
        assert main(["check", str(problem)]) == 1
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and err[0].startswith(f"{problem}:")
        assert f"objective.maximize: my_objectives:{name} {why}" in err[0]
