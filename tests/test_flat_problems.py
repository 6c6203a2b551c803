"""An optimiser calm on path objectives, flat and degenerate problems (issue 23 item 6).

Each problem must end "solved" (IPOPT's Solve_Succeeded, well inside max_iter), feasible
in the exact model, at an objective as good as the best design an exhaustive search of the
exact model finds. The kinds: an objective on a path output (a peak minimised, a lowest
value maximised: the issue's M10 case and held-out ones at other Mach numbers and on other
outputs), an objective independent of a variable or nearly so, a variable with equal
bounds, redundant constraints (one stated twice; three peaks of which two are the same
row), and an equality written as lower = upper.

The search (the exact model, ``mhdscram.evaluate`` with no choke rule): a grid over the
box (1 variable: 21 points, 2: 9 x 9, 3: 6 x 6 x 6), then a compass search from its best
point (steps of half a cell, halved until 1/1000 of the box). The tolerances are those of
tests/test_robust_optimise.py, from the same measurements: each bound within 1e-4 of its
value in the exact model; the objective short of the search's by at most the smooth and
exact models' difference at both designs plus 1e-5 relative (IPOPT's tolerance and the
search's last step). The thesis model only, and few variables, to keep it cheap.
"""

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import pytest

import mhdscram as ms
from exhaustive import feasible, grid_and_compass
from mhdscram.design.core import Constraint
from mhdscram.design.problem import Bound, DesignVariable, MultiPointProblem, Problem
from mhdscram.registry import BASE_CASE

BOX = {"magnetic_field": (0.0, 2.5), "load_factor": (1.0, 3.0),
       "generator_angle_deg": (0.0, 15.0)}
START = {"magnetic_field": 1.0, "load_factor": 1.6, "generator_angle_deg": 0.0}
GRID_POINTS = {1: 21, 2: 9, 3: 6}
FEASIBILITY = 1e-4
SLACK = 1e-5
ALL = ("magnetic_field", "load_factor", "generator_angle_deg")
POWER_FLOOR = {"electric_power": (1.0e6, None)}


@dataclass(frozen=True)
class Case:
    name: str
    mach: float
    variables: tuple
    objective: str
    sense: str = "maximize"
    constraints: dict = field(default_factory=dict)  # name -> (lower, upper)
    fixed: dict = field(default_factory=dict)
    box: dict = field(default_factory=dict)  # bounds other than BOX
    extra: tuple = ()  # Python constraints handed to optimise: (name, lower, upper)

    def bounds(self, name) -> tuple:
        return self.box.get(name, BOX[name])

    def problem(self) -> Problem:
        variables = [DesignVariable(v, min(max(START[v], self.bounds(v)[0]), self.bounds(v)[1]),
                                    *self.bounds(v)) for v in self.variables]
        return Problem(name=self.name, mach=self.mach, design_variables=variables,
                       objective=self.objective, sense=self.sense, fixed=self.fixed,
                       constraints=[Bound(k, *b) for k, b in self.constraints.items()])

    def python_constraints(self) -> list:
        return [Constraint(_output(name), lower=lower, upper=upper, name=f"{name}_again")
                for name, lower, upper in self.extra]

    def __hash__(self):
        return hash(self.name)


def _output(name):
    def value(outputs, design):
        return outputs[name]
    return value


CASES = [
    # the case: 200 iterations at the best point of a grid, exit 2
    Case("m10-peak-temperature", 10, ALL, "max_temperature", "minimize", POWER_FLOOR),
    # held out: other Mach numbers, outputs and senses (the generator's peak sits at its
    # entry, moved by the design only through the thermal balance: a flat objective)
    Case("m14-generator-peak-temperature", 14, ALL, "max_temperature_generator", "minimize",
         POWER_FLOOR),
    Case("m12-generator-lowest-mach", 12, ALL, "min_mach_generator", "maximize", POWER_FLOOR),
    # its optimum lies on the power floor, along which the compass search's axis steps
    # cannot move (each leaves the feasible set): the search stops at 44.4 kA/m^2, the
    # solve finds 11.7; test_the_current_density_optimum_is_the_floors_end checks it
    Case("m11-peak-current-density", 11, ("magnetic_field", "load_factor"),
         "max_electrode_current_density", "minimize", {"electric_power": (5.0e6, None)}),
    # no field: the load factor changes nothing (an objective independent of a variable)
    Case("m10-no-field-angle-load-isp", 10, ("load_factor", "generator_angle_deg"), "isp",
         fixed={"magnetic_field": 0.0}),
    # a weak field: Isp moves by ~1e-4 over the box, its optimum at B = 0 for every eta
    Case("m10-weak-field-load-isp", 10, ("magnetic_field", "load_factor"), "isp",
         box={"magnetic_field": (0.0, 0.1)}),
    # the load factor between equal bounds
    Case("m12-fixed-load-total", 12, ALL, "total_isp", constraints={
        "max_temperature": (None, 3400.0)}, box={"load_factor": (2.0, 2.0)}),
    # redundant: a power cap twice (a bound and a Python constraint), active
    Case("m10-power-cap-twice", 10, ("magnetic_field", "generator_angle_deg"), "total_isp",
         constraints={"electric_power": (None, 2.0e7)},
         extra=(("electric_power", None, 2.0e7),)),
    # redundant: three peak temperatures, the generator's the active one (two equal rows)
    Case("m12-three-peaks", 12, ("magnetic_field", "generator_angle_deg"), "total_isp",
         constraints={"max_temperature": (None, 3300.0),
                      "max_temperature_generator": (None, 3300.0),
                      "max_temperature_combustor": (None, 3300.0)}),
]
EQUALITY = Case("m10-power-equality", 10, ("magnetic_field", "generator_angle_deg"), "total_isp",
                constraints={"electric_power": (2.0e7, 2.0e7)})
"""An equality written as lower = upper; the search solves the same problem with the
upper bound alone, which its optimum meets with equality (checked)."""


def _evaluate(case, design: dict, formulation="exact"):
    return ms.evaluate(case.mach, **{**BASE_CASE, **case.fixed, **design}, choke_rule=False,
                       config=ms.EngineConfig(formulation=formulation))


def _sign(case) -> float:
    return 1.0 if case.sense == "maximize" else -1.0


def _exact(case, point, constraints):
    """The objective to maximise at ``point`` (case.variables' order), -inf where the
    exact model rejects the design or it breaks a constraint."""
    try:
        r = _evaluate(case, dict(zip(case.variables, point)))
    except ms.ModelLimitError:
        return -np.inf
    return _sign(case) * getattr(r, case.objective) if feasible(r, constraints) else -np.inf


def _gap(case, design: dict):
    """|smooth - exact| objective at a design."""
    return abs(getattr(_evaluate(case, design, "smooth"), case.objective)
               - getattr(_evaluate(case, design), case.objective))


@lru_cache(maxsize=None)
def search(case, constraints_key=None):
    """(best objective to maximise, design) of the exact model: grid, then compass search."""
    constraints = dict(constraints_key) if constraints_key is not None else case.constraints
    lows = np.array([case.bounds(v)[0] for v in case.variables])
    highs = np.array([case.bounds(v)[1] for v in case.variables])
    best, x = grid_and_compass(lambda p: _exact(case, p, constraints), lows, highs,
                               GRID_POINTS[int(np.sum(highs > lows))])
    assert np.isfinite(best), f"{case.name}: no feasible grid point"
    return best, dict(zip(case.variables, x))


@lru_cache(maxsize=None)
def solve(case):
    return ms.optimise(case.problem(), constraints=case.python_constraints())


def _check(case, r, best, at):
    assert r.success and r.status == "Solve_Succeeded", (r.status, r.iterations)
    assert r.iterations < case.problem().max_iter
    assert r.engine is not None, r.exact_error
    assert feasible(r.engine, case.constraints, FEASIBILITY)
    found = _sign(case) * getattr(r.engine, case.objective)
    allowed = _gap(case, r.design) + _gap(case, at) + SLACK * abs(best)
    print(f"{case.name}: {r.iterations} iterations, {sum(r.timings.values()):.1f} s, "
          f"objective {found:.10g} vs search {best:.10g} (allowed shortfall {allowed:.3g})")
    assert found >= best - allowed, (found, best, allowed, at, r.design)


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_solves_at_the_exhaustive_search_optimum(case):
    best, at = search(case)
    _check(case, solve(case), best, at)


def test_an_equality_as_lower_equals_upper_solves_at_the_optimum():
    upper_only = tuple((k, (None, up)) for k, (_, up) in EQUALITY.constraints.items())
    best, at = search(EQUALITY, upper_only)
    power = _evaluate(EQUALITY, at).electric_power
    # the cap is active there (to the search's last step, 0.0025 T: 0.6 % of the power),
    # so the equality has the same optimum
    assert power == pytest.approx(2.0e7, rel=1e-2)
    r = solve(EQUALITY)
    _check(EQUALITY, r, best, at)
    assert r.engine.electric_power == pytest.approx(2.0e7, rel=FEASIBILITY)


def test_a_peak_objective_is_bounded_at_every_station_once():
    """The NLP of a minimised peak: one epigraph row per distinct station (combustor and
    generator, their shared junction once), IPOPT's SR1 update; a maximised peak keeps
    the one scalar row and BFGS."""
    from mhdscram.design import core
    case = CASES[0]
    nlp, *_ = core.built_nlp(case.problem())
    out = ms.engine_function(case.mach).call({})
    stations = out["combustor.temperature"].numel() + out["generator.temperature"].numel()
    assert nlp.epigraph_sizes == [stations - 1] and nlp.hessian_update == "sr1"
    maximised = core.built_nlp(Problem(**{**_fields(case.problem()), "sense": "maximize"}))[0]
    assert maximised.epigraph_sizes == [1] and maximised.hessian_update == "bfgs"


def _fields(problem):
    return {k: getattr(problem, k) for k in problem.__dataclass_fields__}


M14_PEAK = Case("m14-peak-temperature", 14, ALL, "max_temperature", "minimize", POWER_FLOOR)


@pytest.mark.parametrize("aggregate", ["mean", "worst"])
def test_a_multi_point_peak_objective_solves_at_each_points_optimum(aggregate):
    """M10 and M14, every variable per point (so the points are independent): the mean of
    the peaks is least where each point's is (one epigraph variable per point); the
    worst is M14's least peak (one epigraph variable over both points' stations)."""
    from mhdscram.design import core
    problem = MultiPointProblem(
        name=f"peaks-{aggregate}", machs=(10, 14), shared_variables=(),
        point_variables=CASES[0].problem().design_variables, objective="max_temperature",
        sense="minimize", constraints=[Bound("electric_power", 1.0e6)], aggregate=aggregate)
    r = ms.optimise(problem)
    assert r.success and r.status == "Solve_Succeeded", (r.status, r.iterations)
    assert r.iterations < problem.max_iter
    assert len(core.built_nlp(problem)[0].epigraph_sizes) == (2 if aggregate == "mean" else 1)
    searched = [search(CASES[0]), search(M14_PEAK)]
    for case, point, (best, at) in zip((CASES[0], M14_PEAK), r.points, searched):
        assert feasible(point.engine, case.constraints, FEASIBILITY)
        allowed = _gap(case, point.design) + _gap(case, at) + SLACK * abs(best)
        if aggregate == "mean" or case is M14_PEAK:
            assert -point.objective_exact >= best - allowed, (case.name, point.design)
    assert r.objective_exact == pytest.approx(
        np.mean([p.objective_exact for p in r.points]) if aggregate == "mean"
        else max(p.objective_exact for p in r.points), rel=1e-12)


def test_a_multi_point_peak_objective_weighs_the_points():
    """The mean of the peaks is weighted: M10 and M14 sharing every variable, M14 of
    weight 0, the design is M10's own optimum (with each point's epigraph variable
    counted alike it would also lower M14's peak)."""
    case = CASES[0]
    problem = MultiPointProblem(
        name="peaks-weighted", machs=(10, 14), weights=(1.0, 0.0),
        shared_variables=case.problem().design_variables, point_variables=(),
        objective="max_temperature", sense="minimize",
        constraints=[Bound("electric_power", 1.0e6)])
    r, alone = ms.optimise(problem), solve(case)
    assert r.success and r.status == "Solve_Succeeded", (r.status, r.iterations)
    assert r.objective == pytest.approx(alone.objective, rel=1e-6)
    for name in case.variables:
        span = np.subtract(*case.bounds(name)[::-1])
        assert r.design[name] == pytest.approx(alone.design[name], abs=1e-4 * span), name


def _power(load_factor, field):
    return ms.evaluate(11, magnetic_field=field, load_factor=load_factor,
                       choke_rule=False).electric_power


def _bisect(short, low, high, steps=30):
    """The point of [low, high] where ``short(x)`` turns from True to False (to 2^-30)."""
    for _ in range(steps):
        middle = 0.5 * (low + high)
        low, high = (middle, high) if short(middle) else (low, middle)
    return high


def test_the_current_density_optimum_is_the_floors_end():
    """M11, peak current density under a 5 MW floor over B and eta: on the floor (where
    any optimum lies: power and current density both rise with B) the peak falls as eta
    falls toward 1 and B rises (checked at five load factors), so the least is where B
    reaches its 2.5 T cap, at the load factor where 2.5 T just delivers the floor. The
    solve must end there, within the tolerances above. The smooth model meets the floor
    where the exact one delivers 2.3e-5 more (their difference at a fixed design, up to
    4.5e-4: docs/model-notes.md), and the peak moves 56 times faster than eta there
    (1/(eta (eta - 1))), so the end is taken at the power the exact model delivers at
    the solve's optimum, itself within 5e-4 of the floor."""
    case = next(c for c in CASES if c.name == "m11-peak-current-density")
    floor = case.constraints["electric_power"][0]
    peaks = []
    for eta in (1.3, 1.1, 1.05, 1.03, 1.02):
        field = _bisect(lambda b: _power(eta, b) < floor, 0.0, 2.5)
        peaks.append(_evaluate(case, {"magnetic_field": field, "load_factor": eta})
                     .max_electrode_current_density)
    assert np.all(np.diff(peaks) < 0), peaks
    r = solve(case)
    delivered = r.engine.electric_power
    assert floor <= delivered <= floor * (1.0 + 5e-4)
    end = {"magnetic_field": 2.5,
           "load_factor": _bisect(lambda eta: _power(eta, 2.5) < delivered, 1.0, 1.02)}
    best = -_evaluate(case, end).max_electrode_current_density
    _check(case, r, best, end)
    assert r.design["magnetic_field"] == pytest.approx(2.5, abs=1e-4)
    assert r.design["load_factor"] == pytest.approx(end["load_factor"], abs=1e-4)


def constant(outputs, design):
    """An objective independent of every variable: 1."""
    return 1.0


def test_a_constant_objective_solves_at_a_feasible_design():
    """A Python objective that returns a number, not an expression (every design optimal):
    the solve ends solved, feasible in the exact model."""
    case = CASES[0]
    r = ms.optimise(case.problem(), objective=constant)
    assert r.success and r.status == "Solve_Succeeded", (r.status, r.iterations)
    assert r.iterations < case.problem().max_iter and r.objective == 1.0
    assert feasible(r.engine, case.constraints, FEASIBILITY)


def stations(outputs, design):
    return outputs["generator.temperature"]


def test_an_objective_of_several_numbers_is_a_problem_error():
    """In optimise and, before any build, in check (check_callables)."""
    from mhdscram.design.core import check_callables
    with pytest.raises(ms.ProblemError, match="objective.minimize.*stations returned"):
        ms.optimise(CASES[0].problem(), objective=stations)
    problem = Problem(**{**_fields(CASES[0].problem()), "objective": f"{__name__}:stations"})
    with pytest.raises(ms.ProblemError, match=r"objective.minimize.*stations returned \d+ "):
        check_callables(problem)
