"""What a sweep's resume and warm starts may reuse: never a point computed with another base,
never a failed point's design as a start, never a point computed twice (docs/studies.md,
mhdscram/studies/sweep.py)."""

from types import SimpleNamespace

import mhdscram as ms
from mhdscram.design import core
from mhdscram.registry import DESIGN
from mhdscram.studies import sweep as sweep_module
from mhdscram.studies.sweep import Sweep, run_sweep

from test_sweep import BASE_CASE, read_csv


def test_an_evaluate_sweep_rerun_after_editing_its_base_recomputes_every_point(tmp_path):
    """The journal is keyed by every input of an evaluation, the base's included: with the
    base's conductivity edited from 100 to 300 S/m no stale point is reused, and the CSV
    says 300 S/m with three times the delivered power (segmented Faraday: J and J.E are
    linear in sigma at a given state; the stronger generator changes the state, so only
    'more than twice' is asked)."""
    parameters = {"magnetic_field": [0.25, 0.5]}
    first = run_sweep(Sweep("base", "evaluate", {"mach": 8, "conductivity": 100.0}, parameters),
                      tmp_path, progress=False)
    edited = run_sweep(Sweep("base", "evaluate", {"mach": 8, "conductivity": 300.0}, parameters),
                       tmp_path, progress=False)
    assert (edited.computed, edited.reused) == (2, 0)
    rows = read_csv(edited.csv_path)
    assert [float(r["conductivity"]) for r in rows] == [300.0, 300.0]
    for old, new in zip(first.rows, edited.rows):
        assert new["electric_power"] > 2.0 * old["electric_power"] > 0.0
    again = run_sweep(Sweep("base", "evaluate", {"mach": 8, "conductivity": 300.0}, parameters),
                      tmp_path, progress=False)
    assert (again.computed, again.reused) == (0, 2)


# --- warm starts never start from a failed point ---------------------------------------

def _row(status, field):
    return {"status": status, **{f"design.{k}": 0.0 for k in DESIGN},
            "design.magnetic_field": field}


def test_a_failed_row_never_becomes_the_next_start():
    task = {"warm_start": True}
    start = {"magnetic_field": 0.7}
    assert sweep_module._warm_start(task, _row("failed", 2.4), start) is start
    assert sweep_module._warm_start(task, _row("ok", 1.1), start)["magnetic_field"] == 1.1
    assert sweep_module._warm_start({"warm_start": False}, _row("ok", 1.1), start) is start


def test_a_resumed_chain_starts_after_its_last_solved_point(monkeypatch):
    """A chain whose journal holds an ok point and then a failed one: the point after them
    starts from the ok point's optimum."""
    starts = []

    def fake_solve_sweep(problems, *, start=None, warm_start=True):
        starts.extend(start for _ in problems)  # one per point solved (none between journal rows)
        return iter(())

    monkeypatch.setattr(sweep_module, "solve_sweep", fake_solve_sweep)
    task = {"mode": "optimise", "name": "chain", "base": ms.load_problem(BASE_CASE).to_dict(),
            "warm_start": True,
            "points": [(0, {"fixed.conductivity": 80.0}, _row("ok", 1.1)),
                       (1, {"fixed.conductivity": 100.0}, _row("failed", 2.4)),
                       (2, {"fixed.conductivity": 120.0}, None)]}
    assert list(sweep_module._iter_task(task)) == []
    assert len(starts) == 1 and starts[0]["magnetic_field"] == 1.1


def test_solve_sweep_warm_starts_only_from_a_successful_solve(monkeypatch):
    """solve_sweep (fronts, sweeps): the third problem starts from the first's optimum, not
    from the second's failed end point."""
    seen = []
    outcomes = iter([(True, 1.1), (False, 2.4), (True, 0.9)])

    def fake_solve(problem, objective=None, constraints=(), *, config=None):
        seen.append({v.name: v.initial for v in problem.design_variables})
        success, field = next(outcomes)
        return SimpleNamespace(success=success, design={"magnetic_field": field,
                                                        "load_factor": 1.6,
                                                        "generator_angle_deg": 0.0})

    monkeypatch.setattr(core, "solve", fake_solve)
    problem = ms.load_problem(BASE_CASE)
    results = list(core.solve_sweep([problem] * 3))
    assert [r.success for r in results] == [True, False, True]
    assert [s["magnetic_field"] for s in seen] == [0.5, 1.1, 1.1]


def test_a_warm_start_outside_the_next_problems_bounds_starts_on_its_bound(monkeypatch):
    """A chain over a bound (``design_variables.magnetic_field.upper``) hands on a start
    the next problem's box may not hold: that problem starts on its bound, not with a
    ProblemError (which failed every later point of the chain)."""
    seen = []

    def fake_solve(problem, objective=None, constraints=(), *, config=None):
        seen.append({v.name: v.initial for v in problem.design_variables})
        return SimpleNamespace(success=True, design={"magnetic_field": 2.0, "load_factor": 1.2,
                                                     "generator_angle_deg": 15.0})

    monkeypatch.setattr(core, "solve", fake_solve)
    problems = [ms.load_problem(BASE_CASE, [f"design_variables.magnetic_field.upper={b}",
                                            "design_variables.load_factor.lower=1.5"])
                for b in (2.5, 1.5)]
    list(core.solve_sweep(problems, start={"magnetic_field": 2.4, "load_factor": 1.6}))
    assert seen == [{"generator_angle_deg": 0.0, "magnetic_field": 2.4, "load_factor": 1.6},
                    {"generator_angle_deg": 15.0, "magnetic_field": 1.5, "load_factor": 1.5}]


def test_a_grids_warm_start_chains_run_along_its_last_parameter():
    """docs/studies.md: in a grid the chains are the lines along the last parameter; in a
    paired sweep, blocks of chunk_size."""
    grid = Sweep("c", "optimise", BASE_CASE, {"fixed.conductivity": [80.0, 100.0, 120.0],
                                              "constraints.max_temperature.upper": [3400.0,
                                                                                    3500.0]})
    assert grid.chains() == [[0, 1], [2, 3], [4, 5]]
    assert grid.points()[:2] == [{"fixed.conductivity": 80.0,
                                  "constraints.max_temperature.upper": 3400.0},
                                 {"fixed.conductivity": 80.0,
                                  "constraints.max_temperature.upper": 3500.0}]
    paired = Sweep("c", "optimise", BASE_CASE, {"fixed.conductivity": [80.0, 90.0, 100.0,
                                                                       110.0, 120.0]},
                   combine="paired", chunk_size=2)
    assert paired.chains() == [[0, 1], [2, 3], [4]]


def test_a_rerun_computes_only_the_missing_points(tmp_path, monkeypatch):
    """docs/studies.md: run the same sweep again and only the missing points are computed
    (not computed again and dropped)."""
    s = Sweep("missing", "evaluate", {"mach": 8}, {"magnetic_field": [0.25, 0.5, 1.0]})
    run_sweep(s, tmp_path, progress=False)
    journal = tmp_path / "points.jsonl"
    journal.write_text("".join(journal.read_text().splitlines(keepends=True)[:2]))
    computed = []
    real = sweep_module._evaluate_row
    monkeypatch.setattr(sweep_module, "_evaluate_row",
                        lambda inputs: computed.append(inputs["magnetic_field"]) or real(inputs))
    resumed = run_sweep(s, tmp_path, progress=False)
    assert computed == [1.0] and (resumed.computed, resumed.reused) == (1, 2)
