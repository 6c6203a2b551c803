"""Sweeps: points, ranges, files, failed points, interrupt and resume, parallel runs, YAML errors."""

import csv
import json
from pathlib import Path

import pytest

import mhdscram as ms
from mhdscram.analysis import SCALARS
from mhdscram.design.problem import ProblemError
from mhdscram.cli import main
from mhdscram.studies.sweep import Sweep, load_sweep, run_sweep, sweep_from_text

from conftest import default_sigint

ROOT = Path(__file__).resolve().parents[1]
BASE_CASE = ROOT / "designs" / "thesis_base_case.yaml"


def small(**changes):
    spec = dict(name="small", mode="evaluate", base={"mach": 8, "choke_rule": True},
                parameters={"magnetic_field": [0.25, 0.5], "load_factor": [1.6, 2.0, 0.5]})
    spec.update(changes)
    return Sweep(**spec)


def read_csv(path):
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def test_grid_is_the_full_product_first_parameter_slowest():
    points = small().points()
    assert points == [{"magnetic_field": b, "load_factor": e}
                      for b in (0.25, 0.5) for e in (1.6, 2.0, 0.5)]


def test_paired_zips_and_needs_equal_lengths():
    s = small(parameters={"mach": [8, 12], "magnetic_field": [0.5, 1.0]}, combine="paired")
    assert s.points() == [{"mach": 8, "magnetic_field": 0.5}, {"mach": 12, "magnetic_field": 1.0}]
    with pytest.raises(ProblemError, match="paired parameters need equal lengths"):
        small(parameters={"mach": [8, 12], "magnetic_field": [0.5]}, combine="paired")


def test_ranges_are_inclusive_and_clean():
    s = small(parameters={"load_factor": {"start": 1.0, "stop": 3.0, "num": 11}})
    values = s.parameters["load_factor"]
    assert len(values) == 11 and values[0] == 1.0 and values[-1] == 3.0
    assert values[3] == 1.6  # not 1.6000000000000003: the value is the key of the point


def test_csv_and_json_content_and_failed_point(tmp_path):
    result = run_sweep(small(), tmp_path, progress=False)
    rows = read_csv(tmp_path / "points.csv")
    assert len(rows) == 6 and [int(r["point"]) for r in rows] == list(range(6))
    assert set(SCALARS) <= set(rows[0]) and {"status", "reason", "mach", "enthalpy"} <= set(rows[0])
    ok = [r for r in rows if r["status"] == "ok"]
    failed = [r for r in rows if r["status"] == "failed"]
    assert len(ok) == 4 and len(failed) == 2
    assert all(r["load_factor"] == "0.5" and "load_factor" in r["reason"] and r["isp"] == ""
               for r in failed)
    # the outputs are those of evaluate at the same inputs
    direct = ms.evaluate(8, magnetic_field=0.5, load_factor=2.0)
    row = next(r for r in rows if r["magnetic_field"] == "0.5" and r["load_factor"] == "2.0")
    assert float(row["total_isp"]) == direct.total_isp
    assert float(row["electric_power"]) == direct.electric_power
    data = json.loads((tmp_path / "points.json").read_text())
    assert data["mode"] == "evaluate" and data["columns"] == list(result.columns)
    assert len(data["points"]) == 6 and data["points"][1]["isp"] == float(rows[1]["isp"])
    assert data["points"][2]["status"] == "failed" and data["points"][2]["isp"] is None
    assert len(result.failed) == 2
    assert result.select(magnetic_field=0.5, load_factor=2.0)[0]["total_isp"] == direct.total_isp


def test_a_choke_beyond_repair_is_a_failed_point(tmp_path):
    s = Sweep("choke", "evaluate", {"mach": 8, "conductivity": 500.0, "load_factor": 3.0},
              {"magnetic_field": [0.5, 2.5]})
    rows = run_sweep(s, tmp_path, progress=False).rows
    assert rows[0]["status"] == "ok"
    assert rows[1]["status"] == "failed" and "generator" in rows[1]["reason"]


def test_interrupt_and_resume_gives_the_identical_csv(tmp_path):
    s = small(parameters={"mach": [8, 10], "magnetic_field": [0.25, 0.5, 1.0]})
    whole = run_sweep(s, tmp_path / "whole", progress=False)

    def stop_after_three(index, row, seen=[]):
        seen.append(index)
        if len(seen) == 3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_sweep(s, tmp_path / "cut", progress=False, on_point=stop_after_three)
    assert not (tmp_path / "cut" / "points.csv").exists()
    assert len((tmp_path / "cut" / "points.jsonl").read_text().splitlines()) == 3
    resumed = run_sweep(s, tmp_path / "cut", progress=False)
    assert (resumed.computed, resumed.reused) == (3, 3)
    assert (tmp_path / "cut" / "points.csv").read_text() == whole.csv_path.read_text()
    assert (tmp_path / "cut" / "points.json").read_text() == whole.json_path.read_text()
    again = run_sweep(s, tmp_path / "cut", progress=False)
    assert again.computed == 0


def test_csv_cells_are_written_as_documented():
    """docs/studies.md: floats at full precision (shortest round trip), booleans as
    true/false, missing values empty."""
    from mhdscram.studies.sweep import _csv_text

    assert [_csv_text(v) for v in (True, False, None, 0.1 + 0.2, 3, "ok")] == \
        ["true", "false", "", "0.30000000000000004", "3", "ok"]


def test_a_journal_line_cut_short_is_ignored(tmp_path):
    s = small()
    run_sweep(s, tmp_path, progress=False)
    journal = tmp_path / "points.jsonl"
    lines = journal.read_text().splitlines()
    journal.write_text("\n".join(lines[:2]) + "\n" + lines[2][:40])
    assert run_sweep(s, tmp_path, progress=False).computed == 4


def test_jobs_2_gives_the_same_csv(tmp_path):
    s = small(parameters={"mach": [8, 12], "magnetic_field": [0.25, 0.5, 1.0],
                          "load_factor": [1.6, 0.5]})
    serial = run_sweep(s, tmp_path / "serial", progress=False)
    parallel = run_sweep(s, tmp_path / "parallel", jobs=2, progress=False)
    assert parallel.csv_path.read_text() == serial.csv_path.read_text()


# --- optimisation sweeps -----------------------------------------------------------

@pytest.fixture(scope="module")
def optimisation_sweep():
    return Sweep("opt", "optimise", BASE_CASE, {"fixed.conductivity": [80.0, 100.0, 120.0]})


def test_optimisation_sweep_warm_started_and_resumable(tmp_path, optimisation_sweep):
    s = optimisation_sweep
    whole = run_sweep(s, tmp_path / "whole", progress=False)
    rows = whole.rows
    assert all(r["status"] == "ok" and r["success"] for r in rows)
    assert all(r["engine.total_isp"] == pytest.approx(r["objective"], rel=1e-3) for r in rows)
    cold = ms.optimise(ms.load_problem(BASE_CASE))
    assert rows[1]["objective"] == pytest.approx(cold.objective, rel=1e-6)
    # warm starts: each later point starts from its neighbour's optimum and needs fewer steps
    assert rows[1]["iterations"] < cold.iterations and rows[2]["iterations"] < cold.iterations
    columns = read_csv(whole.csv_path)[0]
    assert {"design.magnetic_field", "objective", "objective_exact", "success",
            "solver_status", "fixed.conductivity"} <= set(columns)

    def stop_after_one(index, row):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_sweep(s, tmp_path / "cut", progress=False, on_point=stop_after_one)
    resumed = run_sweep(s, tmp_path / "cut", progress=False)
    assert resumed.computed == 2
    assert resumed.csv_path.read_text() == whole.csv_path.read_text()


def test_a_non_converged_optimisation_is_a_failed_point(tmp_path):
    # an unreachable temperature limit: same NLP structure (only a bound changes)
    s = Sweep("opt-fail", "optimise", BASE_CASE, {"constraints.max_temperature.upper": [1000.0]})
    row = run_sweep(s, tmp_path, progress=False).rows[0]
    assert row["status"] == "failed" and "IPOPT" in row["reason"]
    assert row["design.magnetic_field"] is not None  # the best point found is kept


# --- files and errors --------------------------------------------------------------

def test_load_sweep_reads_ranges_and_a_relative_base(tmp_path):
    (tmp_path / "problem.yaml").write_text(BASE_CASE.read_text())
    path = tmp_path / "study.yaml"
    path.write_text("schema_version: 1\nname: s\nmode: optimise\nbase: problem.yaml\n"
                    "parameters:\n  flight.mach: {start: 10, stop: 12, num: 3}\n"
                    "  constraints.electric_power.lower: [1.0e6]\n")
    s = load_sweep(path)
    assert s.mode == "optimise" and Path(s.base) == tmp_path / "problem.yaml"
    assert s.parameters == {"flight.mach": (10.0, 11.0, 12.0),
                            "constraints.electric_power.lower": (1.0e6,)}
    problem = s.problem(s.points()[1])
    assert problem.mach == 11.0 and any(c.name == "electric_power" for c in problem.constraints)


BAD = """\
schema_version: 1
name: bad
mode: evaluate
base:
  mach: 8
  colour: red
  mhd: 3
parameters:
  magnetic_field: [0.5, "x"]
  load_factor: {start: 1, stop: 3}
  speed: [1, 2]
combine: grid
extra: 1
"""


def test_bad_sweep_files_report_file_line_key_message(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(BAD)
    with pytest.raises(ProblemError) as error:
        load_sweep(path)
    lines = error.value.lines()
    expected = [f"{path}:6: base.colour: unknown input",
                f"{path}:7: base.mhd: must be true or false",
                f"{path}:9: parameters.magnetic_field[1]: must be a number",
                f"{path}:10: parameters.load_factor.num: is required",
                f"{path}:11: parameters.speed: unknown input",
                f"{path}:13: extra: unknown key"]
    for start in expected:
        assert any(line.startswith(start) for line in lines), (start, lines)


def test_bad_paired_lengths_and_optimise_keys_are_located(tmp_path):
    text = ("schema_version: 1\nname: b\nmode: evaluate\nbase: {mach: 8}\nparameters:\n"
            "  magnetic_field: [0.5, 1.0, 1.5]\n  conductivity: [1, 2]\ncombine: paired\n")
    with pytest.raises(ProblemError) as error:
        sweep_from_text(text, "p.yaml")
    assert error.value.lines() == ["p.yaml:7: parameters.conductivity: has 2 values but "
                                   "magnetic_field has 3; paired parameters need equal lengths"]
    text = (f"schema_version: 1\nname: b\nmode: optimise\nbase: {BASE_CASE}\nparameters:\n"
            "  flight.mach: [8, 30]\n  flight.machh: [1]\n"
            "  design_variables.magnetic_field.upper: [2.5, 0.1]\n")
    with pytest.raises(ProblemError) as error:
        sweep_from_text(text, "o.yaml")
    lines = error.value.lines()
    assert lines[0].startswith("o.yaml:6: parameters.flight.mach[1]: ") and "30" in lines[0]
    assert lines[1] == "o.yaml:7: parameters.flight.machh[0]: unknown key; allowed: mach"
    assert lines[2].startswith("o.yaml:8: parameters.design_variables.magnetic_field.upper[1]: "
                               "design_variables.magnetic_field.initial:")


def test_missing_base_file_and_bad_yaml(tmp_path):
    with pytest.raises(ProblemError, match=r"x.yaml:4: base: no design-problem file"):
        sweep_from_text("schema_version: 1\nname: b\nmode: optimise\nbase: nothere.yaml\n"
                        "parameters: {flight.mach: [8]}\n", "x.yaml", tmp_path)
    with pytest.raises(ProblemError, match=r"y.yaml:2: \(file\): not valid YAML"):
        sweep_from_text("name: [1\n", "y.yaml")


def test_main_sweep_exit_codes(tmp_path, capsys):
    path = tmp_path / "s.yaml"
    path.write_text("schema_version: 1\nname: s\nmode: evaluate\nbase: {mach: 8}\n"
                    "parameters: {load_factor: [1.6, 0.5]}\n")
    assert main(["sweep", str(path), "-o", str(tmp_path / "out")]) == 2  # one point failed
    assert (tmp_path / "out" / "points.csv").exists()
    assert "point 1:" in capsys.readouterr().err
    path.write_text(BAD)
    assert main(["sweep", str(path), "-o", str(tmp_path / "out2")]) == 1
    assert f"{path}:13: extra: unknown key" in capsys.readouterr().err


def test_shipped_figure_sweeps_load():
    for path in sorted((ROOT / "designs" / "thesis_figures").glob("*.yaml")):
        s = load_sweep(path)
        assert s.mode == "evaluate" and s.size > 0


# --- interrupts, parallel runs and resume keys -------------------------------------------

def test_jobs_2_really_runs_in_worker_processes(tmp_path, monkeypatch):
    """--jobs must not silently run serially: every task goes to the pool."""
    from mhdscram.studies import sweep as module

    submitted = []

    class Counting:
        def __init__(self, pool):
            self.pool = pool
            self._processes = pool._processes

        def submit(self, fn, task):
            submitted.append(len(task["points"]))
            return self.pool.submit(fn, task)

        def shutdown(self, **kwargs):
            return self.pool.shutdown(**kwargs)

    real = module.process_pool
    monkeypatch.setattr(module, "process_pool", lambda jobs: Counting(real(jobs)))
    s = small(parameters={"mach": [8, 12], "magnetic_field": [0.25, 0.5]})
    run_sweep(s, tmp_path, jobs=2, progress=False)
    assert len(submitted) >= 2 and sum(submitted) == 4


HOLD_POINTS = """
import os
import time

from mhdscram.studies import sweep

_evaluate_row = sweep._evaluate_row


def _held(inputs):
    if inputs["magnetic_field"] > float(os.environ["MHDSCRAM_TEST_HOLD_ABOVE"]):
        time.sleep(3600.0)  # a point still running when Ctrl-C comes
    return _evaluate_row(inputs)


sweep._evaluate_row = _held
"""


def test_sigint_stops_a_parallel_sweep_at_once_and_it_resumes(tmp_path):
    """Ctrl-C while both workers are busy: exit 130 at once, no worker left, the finished
    points kept and reused. Deterministic: the workers (spawned, so patched through a
    sitecustomize on their PYTHONPATH) finish the first two points and then hold every
    later one, so the sweep cannot end before the interrupt and exactly two points are
    in the journal when it comes."""
    import os
    import signal
    import subprocess
    import sys
    import time

    path = tmp_path / "long.yaml"
    path.write_text("schema_version: 1\nname: long\nmode: evaluate\nbase: {mach: 10}\n"
                    "parameters:\n  magnetic_field: {start: 0.0, stop: 1.0, num: 6}\n")
    hook = tmp_path / "hook"
    hook.mkdir()
    (hook / "sitecustomize.py").write_text(HOLD_POINTS)
    env = {**os.environ, "MHDSCRAM_TEST_HOLD_ABOVE": "0.3",
           "PYTHONPATH": os.pathsep.join([str(hook)] + [p for p in sys.path if p])}
    out = tmp_path / "out"
    run = subprocess.Popen([sys.executable, "-m", "mhdscram", "sweep", str(path), "-o", str(out),
                            "--jobs", "2"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           text=True, start_new_session=True, env=env,
                           preexec_fn=default_sigint)
    journal = out / "points.jsonl"
    deadline = time.monotonic() + 300.0
    while time.monotonic() < deadline and run.poll() is None and not (
            journal.exists() and len(journal.read_text().splitlines()) >= 2):
        time.sleep(0.2)
    assert run.poll() is None, run.communicate()
    time.sleep(0.5)  # the workers are now inside the held points
    os.killpg(run.pid, signal.SIGINT)  # as Ctrl-C in a terminal: the whole group
    start = time.monotonic()
    _, err = run.communicate(timeout=30.0)
    assert time.monotonic() - start < 15.0, err
    assert run.returncode == 130 and "run the same command again to resume" in err, err
    assert "Traceback" not in err

    def group_alive():
        try:
            os.killpg(run.pid, 0)
        except ProcessLookupError:
            return False
        return True

    deadline = time.monotonic() + 10.0  # the workers, terminated, and multiprocessing's tracker
    while group_alive() and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not group_alive()  # no worker left behind
    assert len(journal.read_text().splitlines()) == 2, journal.read_text()
    resumed = run_sweep(load_sweep(path), out, progress=False)
    assert (resumed.reused, resumed.computed) == (2, 4)


def test_the_resume_key_holds_the_base_problem_and_every_chain_predecessor():
    from mhdscram.studies.sweep import _key

    s = Sweep("k", "optimise", BASE_CASE, {"fixed.conductivity": [80.0, 100.0, 120.0]})
    edited = Sweep("k", "optimise", ms.load_problem(BASE_CASE, ["flight.mach=10"]),
                   {"fixed.conductivity": [80.0, 100.0, 120.0]})
    point = {"fixed.conductivity": 120.0}
    first, second = [{"fixed.conductivity": 80.0}], [{"fixed.conductivity": 100.0}]
    key = _key(s, s.fingerprint(), point, first + second)
    assert key != _key(edited, edited.fingerprint(), point, first + second)  # base problem
    assert key != _key(s, s.fingerprint(), point, [{"fixed.conductivity": 90.0}] + second)
    assert key != _key(s, s.fingerprint(), point, second)  # a predecessor two back
    assert s.fingerprint() != Sweep("k", "optimise", ms.load_problem(BASE_CASE),
                                    s.parameters).fingerprint()  # the base file itself
