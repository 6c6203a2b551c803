"""Minimised objectives, each checked against an exhaustive search of the exact model.

No shipped design minimises anything, so a ``minimize:`` objective solved as ``maximize:``
would go unseen elsewhere. Each problem here (M12, thesis gas, generator angle 0, the
default choking limits) is solved from the problem's start and must (1) solve, (2) be
feasible in the exact model and (3) be at least as low as the lowest feasible design an
exhaustive search of the exact model finds: a grid over the box (1 variable: 26 points;
2: 11 x 11), then a compass search from its best point (steps of half a grid cell, halved
until they are 1/1000 of the box), as tests/test_robust_optimise.py does for maxima.

Tolerances (the robustness suite's, with its reasons): each bound within 1e-4 of its value
in the exact model; the objective may exceed the search's best by the smooth/exact gap at
both designs plus 1e-5 of the objective's reference size (IPOPT's tolerance 1e-6 on the
scaled objective and the search's last step; the reference, not the value, because the
lowest power is 0).
"""

from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest

import mhdscram as ms
from exhaustive import feasible, grid_and_compass
from mhdscram.design.problem import Bound, DesignVariable, Problem
from mhdscram.registry import reference

MACH = 12.0
BOX = {"magnetic_field": (0.0, 2.5), "load_factor": (1.0, 3.0)}
START = {"magnetic_field": 0.5, "load_factor": 1.6}
GRID_POINTS = {1: 26, 2: 11}
FEASIBILITY = 1e-4
SLACK = 1e-5


@dataclass(frozen=True)
class Case:
    name: str
    variables: tuple
    objective: str
    constraints: dict = field(default_factory=dict)  # name -> (lower, upper)

    def problem(self) -> Problem:
        return Problem(
            name=self.name, mach=MACH, enthalpy="thesis",
            design_variables=tuple(DesignVariable(v, START[v], *BOX[v]) for v in self.variables),
            objective=self.objective, sense="minimize", fixed={"conductivity": 100.0},
            constraints=tuple(Bound(k, lower=lo, upper=hi)
                              for k, (lo, hi) in self.constraints.items()))

    def __hash__(self):
        return hash(self.name)


CASES = [
    # the case: the lowest delivered power is none at all (B = 0 or eta = 1)
    Case("m12-least-power", ("magnetic_field", "load_factor"), "electric_power"),
    # the smallest magnet that delivers 20 MW: the power bound is active (B about 1.3 T)
    Case("m12-least-magnet-for-20MW", ("magnetic_field",), "magnet_stored_energy",
         {"electric_power": (2.0e7, None)}),
    # the coolest generator that delivers 12 MW: field against load factor
    Case("m12-coolest-for-12MW", ("magnetic_field", "load_factor"), "max_temperature",
         {"electric_power": (1.2e7, None)}),
]


def _evaluate(design: dict, formulation="exact"):
    return ms.evaluate(MACH, **design, choke_rule=False,
                       config=ms.EngineConfig(formulation=formulation))


def _exact(case, point):
    """The objective at ``point`` (case.variables' order), +inf where infeasible."""
    try:
        r = _evaluate(dict(zip(case.variables, point)))
    except ms.ModelLimitError:
        return np.inf
    return getattr(r, case.objective) if feasible(r, case.constraints) else np.inf


@lru_cache(maxsize=None)
def search(case):
    """(lowest objective, design) of the exact model: grid, then compass search."""
    highest, x = grid_and_compass(lambda p: -_exact(case, p),
                                  [BOX[v][0] for v in case.variables],
                                  [BOX[v][1] for v in case.variables],
                                  GRID_POINTS[len(case.variables)])
    assert np.isfinite(highest), f"{case.name}: no feasible grid point"
    return -highest, dict(zip(case.variables, x))


def _gap(case, design: dict) -> float:
    return abs(getattr(_evaluate(design, "smooth"), case.objective)
               - getattr(_evaluate(design), case.objective))


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_a_minimised_objective_is_at_least_as_low_as_the_exhaustive_search(case):
    r = ms.optimise(case.problem())
    assert r.success, r.status
    assert r.sense == "minimize" and r.engine is not None, r.exact_error
    assert feasible(r.engine, case.constraints, FEASIBILITY)
    best, at = search(case)
    found = getattr(r.engine, case.objective)
    allowed = _gap(case, r.design) + _gap(case, at) + SLACK * reference(case.objective)
    print(f"{case.name}: {r.iterations} iterations, objective {found:.8g} vs search "
          f"{best:.8g} (allowed excess {allowed:.3g}) at {r.design}")
    assert found <= best + allowed, (found, best, allowed, at, r.design)
    assert r.objective_exact == pytest.approx(found, rel=1e-12, abs=1e-12)


def test_a_minimize_key_in_a_problem_file_is_a_minimisation(tmp_path, capsys):
    from mhdscram.cli import main

    path = tmp_path / "least.yaml"
    text = (Path(__file__).resolve().parents[1] / "designs" / "thesis_base_case.yaml").read_text()
    path.write_text(text.replace("objective: {maximize: total_isp}",
                                 "objective: {minimize: electric_power}"))
    problem = ms.load_problem(path)
    assert (problem.sense, problem.objective) == ("minimize", "electric_power")
    assert problem.to_dict()["objective"] == {"minimize": "electric_power"}
    assert main(["check", str(path)]) == 0
    assert "minimize electric_power" in capsys.readouterr().out
