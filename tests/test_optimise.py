"""The optimiser: verified against a grid of exact evaluations, random starts, gradients,
custom objectives, the shipped designs and the command line's files and exit codes."""

import itertools
import json
import pathlib
from dataclasses import replace

import casadi as ca
import numpy as np
import pytest

import mhdscram as ms
from mhdscram.design import core
from mhdscram.design import optimisation as opt
from mhdscram.cli import main
from mhdscram.design.problem import load_problem

ROOT = pathlib.Path(__file__).resolve().parents[1]
BASE = ROOT / "designs" / "thesis_base_case.yaml"


@pytest.fixture(scope="module")
def problem():
    return load_problem(BASE)


@pytest.fixture(scope="module")
def solved(problem):
    return opt.optimise(problem)


def _feasible(result, problem):
    """Every constraint of the problem (and the default choking limits) on an EngineResult."""
    for c in problem.all_constraints():
        value = getattr(result, c.name)
        if (c.lower is not None and value < c.lower) or (c.upper is not None and value > c.upper):
            return False
    return True


def test_thesis_base_case_solves_and_satisfies_everything_exactly(solved, problem):
    assert solved.success and solved.status == "Solve_Succeeded"
    assert solved.engine is not None and _feasible(solved.engine, problem)
    assert solved.objective_exact == pytest.approx(solved.objective, rel=1e-3)
    assert "max_temperature" in solved.active  # the field is limited by 3500 K


def test_optimum_beats_every_feasible_grid_point(solved, problem):
    """Exact model, choke_rule=False, over the design box: the optimum is at least as good."""
    best = -np.inf
    grid = itertools.product(np.linspace(0, 15, 4), np.linspace(0, 2.5, 6), np.linspace(1, 3, 4))
    for angle, field, load in grid:
        try:
            r = ms.evaluate(12, magnetic_field=field, load_factor=load, generator_angle_deg=angle,
                            choke_rule=False)
        except ms.ModelLimitError:
            continue
        if _feasible(r, problem):
            best = max(best, r.total_isp)
    assert np.isfinite(best)
    assert solved.objective_exact >= best - 1e-6


def test_same_optimum_from_ten_random_starts(solved, problem):
    rng = np.random.default_rng(2026)
    found = []
    for _ in range(10):
        start = {v.name: rng.uniform(v.lower, v.upper) for v in problem.design_variables}
        r = opt.optimise(problem.with_initial(start))
        assert r.success, r.status
        found.append([r.design[v.name] for v in problem.design_variables] + [r.objective])
    spread = np.ptp(np.array(found), axis=0)
    assert np.all(spread[:-1] < 1e-4) and spread[-1] < 1e-3  # deg, T, -, s


def test_nlp_gradients_match_finite_differences(solved, problem):
    nlp = core.built_nlp(problem)[0]
    x = ca.MX.sym("x", len(problem.design_variables))
    points = problem.as_points()
    p0 = core._p0(points, nlp.fixed_names)  # fixed inputs, weight, the variables' scales
    outs = ca.vertcat(*[ca.vec(o) for o in nlp.probe(x, p0)])
    jac = ca.Function("jacobian_ad", [x], [ca.jacobian(outs, x)])
    value = ca.Function("value", [x], [outs])
    x0 = np.array([5.0, 1.0, 2.0]) / [v.reference for v in points.shared_variables
                                      + points.point_variables]  # angle, field, load factor
    analytic = np.array(jac(x0))
    for i in range(3):
        step = np.zeros(3)
        step[i] = 1e-5
        numeric = (np.array(value(x0 + step)) - np.array(value(x0 - step))).ravel() / 2e-5
        scale = np.maximum(np.abs(numeric), 1e-3 * np.max(np.abs(numeric)))
        assert np.max(np.abs(analytic[:, i] - numeric) / scale) < 1e-4


def test_custom_python_objective_moves_the_optimum(solved, problem):
    """Total Isp minus a magnet-mass penalty k B^2 must pick a smaller field."""
    def penalised(outputs, design):
        return outputs["total_isp"] - 150.0 * design["magnetic_field"] ** 2

    r = opt.optimise(problem, objective=penalised)
    assert r.success
    assert r.design["magnetic_field"] < solved.design["magnetic_field"] - 0.1
    assert r.objective == pytest.approx(
        r.engine.total_isp - 150.0 * r.design["magnetic_field"] ** 2, rel=1e-3)
    assert r.objective_exact == pytest.approx(
        r.engine.total_isp - 150.0 * r.design["magnetic_field"] ** 2, rel=1e-12)


def test_power_for_systems_meets_its_power(tmp_path):
    r = opt.optimise(load_problem(ROOT / "designs" / "power_for_systems.yaml"))
    assert r.success and r.engine.electric_power >= 1e6 * (1 - 1e-4)
    assert "electric_power" in r.active


def test_cli_writes_result_and_plot(tmp_path, capsys):
    assert main(["optimise", "-o", str(tmp_path)]) == 0
    data = json.loads((tmp_path / "result.json").read_text())
    assert data["success"] and data["problem"] == "thesis-base-case-m12"
    assert (tmp_path / "profile.png").stat().st_size > 10_000
    out = capsys.readouterr().out
    assert "exact model" in out and "active:" in out
    # units, the engine's own Isp and thrust, and a plain warning: at the thesis objective's
    # optimum the engine's net thrust is negative (engine Isp about -589 s)
    assert "objective [s] (exact model)" in out and "engine Isp [s]" in out
    assert "warning: the engine's net thrust is negative" in out
    assert data["engine"]["isp"] < 0 and data["violated"] == [] and data["feasible_exact"]


def test_infeasible_problem_exits_2_and_still_writes(tmp_path, capsys):
    code = main(["optimise", str(ROOT / "designs" / "power_for_systems.yaml"), "-o",
                 str(tmp_path), "--set", "constraints.electric_power.lower=1e9"])
    assert code == 2
    data = json.loads((tmp_path / "result.json").read_text())
    assert not data["success"] and data["status"]
    assert "IPOPT stopped" in capsys.readouterr().err


def test_python_constraint_referenced_from_yaml():
    """A module:function constraint: solved, reported, and its bound met (J/kg of air)."""
    problem = load_problem(BASE, overrides=[
        "constraints.max_temperature.upper=3400"])
    reference = "mhdscram.design.objectives:delivered_power_per_air_flow"
    from mhdscram.design.problem import Bound

    problem = ms.Problem(**{**problem.__dict__,
                            "constraints": problem.constraints + (Bound(reference, lower=3.0e4),)})
    r = opt.optimise(problem)
    assert r.success
    report = {c["name"]: c for c in r.constraints}[reference]
    assert report["kind"] == "callable" and report["value"] >= 3.0e4 * (1 - 1e-6)
    assert r.engine.electric_power / r.engine.air_flow >= 3.0e4 * (1 - 1e-4)


def test_cli_exits_2_when_the_exact_model_violates_a_constraint(tmp_path, capsys, monkeypatch):
    """A converged optimum the exact model finds beyond a bound is infeasible: exit 2."""
    from mhdscram.design import core

    monkeypatch.setattr(core, "EXACT_TOLERANCE", -0.01)  # demand 10 K inside 3500 K
    monkeypatch.setattr(core, "SMOOTH_GAP", -0.01)
    assert main(["optimise", "-o", str(tmp_path)]) == 2
    captured = capsys.readouterr()
    assert "infeasible in the exact model: max_temperature" in captured.err
    assert "VIOLATED in the exact model: max_temperature" in captured.out
    data = json.loads((tmp_path / "result.json").read_text())
    assert data["success"] and data["violated"] == ["max_temperature"]
    assert not data["feasible_exact"]


def test_cli_exits_2_when_the_exact_model_rejects_the_optimum(tmp_path, capsys, monkeypatch):
    from mhdscram.design import core

    monkeypatch.setattr(core, "recheck", lambda mach, design, config: (None, "it chokes"))
    assert main(["optimise", "-o", str(tmp_path)]) == 2
    assert "exact model rejects the design" in capsys.readouterr().err


def test_a_choked_start_retreats_toward_the_base_case(problem):
    """The last resort for a choked start: the first point on the way to the thesis' base
    case (0.5 T, eta 1.6, theta_M 0) where the guarded model runs. Thesis gas at M8 chokes
    at 2.4 T with theta_M = 0 (tests/test_robust_optimise.py)."""
    m8 = replace(problem, mach=8.0).as_points()
    nlp = core.built_nlp(m8)[0]
    p0 = core._p0(m8, nlp.fixed_names)
    span = np.array([v.reference for v in core._variables(m8)])  # theta_M, B, eta
    choked, base = np.array([0.0, 2.4, 1.6]) / span, np.array([0.0, 0.5, 1.6]) / span
    assert not core._evaluates(nlp, choked, p0)
    x, moved = core._toward_base_case(nlp, m8, choked, p0)
    t = (np.asarray(x) - choked)[1] / (base - choked)[1]
    assert moved and core._evaluates(nlp, x, p0)
    assert np.allclose(x, choked + t * (base - choked)) and t in core.RETREAT
    earlier = [s for s in core.RETREAT if s < t]
    assert not any(core._evaluates(nlp, choked + s * (base - choked), p0) for s in earlier)
