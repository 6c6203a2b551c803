"""The design core: ONE nonlinear program over one or more operating points, ONE solve path.

A problem (:class:`~mhdscram.design.problem.Problem`, one flight Mach number, or
:class:`~mhdscram.design.problem.MultiPointProblem`, a schedule) becomes, for IPOPT:

- decision variables ``x``: each design variable divided by its scale (by default the
  span of its bounds: :attr:`~mhdscram.design.problem.DesignVariable.reference`),
  declared once: a *shared* variable takes one value at every point (hardware), a
  *point* variable one value per point (what can be set in flight);
- NLP parameters ``p``: the fixed design inputs, the point weights and the variables'
  scales, so changing a fixed value, a weight or a bound re-solves the same built NLP;
  variable and constraint bounds are IPOPT's ``lbx``/``ubx``/``lbg``/``ubg``, re-set at
  every solve, never built in;
- constraints ``g``: every point's named constraints, each divided by its reference
  size from the output registry (:mod:`mhdscram.registry`); a path constraint
  (``max_temperature`` ...) is two rows, its smallest and its largest value over the
  marched stations, each bounded like every station (the same feasible set as a row per
  station: 4 rows instead of 400 to 800, IPOPT's own work 3 ms an iteration instead of
  18, and fewer iterations, docs/performance.md; one row per station only to move a choked
  start, :func:`_rows`); a Python constraint is divided by the power
  of ten of its value at the start;
- the objective over the points, in epigraph form (minimise ``t`` subject to
  ``t >= -sign * f``): ``aggregate="mean"`` uses the weighted mean of the points'
  objectives (one point: the objective itself), ``"worst"`` the worst point's (one
  epigraph row per point). The engine then appears only in ``g``, so an IPOPT iteration
  costs one engine evaluation and one forward Jacobian per point. A minimised peak of a
  path output (a maximised lowest value) is bounded at every station instead, one
  epigraph variable per point for ``"mean"`` (:func:`_objective_rows`).

The engine is the smooth formulation (``EngineConfig(formulation="smooth")``): every
output is twice differentiable, and so is every row IPOPT sees but where a path
constraint's extreme moves from one station to the next (a kink of the size of the
difference between neighbouring stations); gradients and Jacobians are CasADi's AD
through the marches and the rootfinders; the Hessian is L-BFGS, SR1-updated for a
station-wise objective (:func:`ipopt`; an exact Hessian through the rootfinders costs more
than it saves: docs/model-notes.md). After IPOPT,
:func:`solve` clips the optimum into its bounds (IPOPT's bound slack leaves a variable up
to ~1e-8 outside), re-evaluates every point with the exact model in the caller's
configuration, and reports the active and violated constraints and bounds, and timings.

Built NLPs are cached by structure (a bounded cache, :func:`clear_cache`), so a new start,
new bounds, new fixed values or new weights start at once; :func:`solve_sweep` solves a
sequence of problems, each warm-started from its predecessor's optimum.
"""

from __future__ import annotations

import contextlib
import io
import math
import time
from collections import OrderedDict
from dataclasses import asdict, dataclass, field, replace
from typing import Callable, Iterable

import casadi as ca
import numpy as np

from .. import cache
from .. import numerics as nx
from ..analysis import EngineResult, evaluate
from ..config import EngineConfig
from ..engine import engine_function
from ..errors import InputError, MhdscramError
from ..registry import BASE_CASE, DESIGN, INPUTS, OUTPUTS, PATH_CONSTRAINTS, reference
from .problem import Bound, MultiPointProblem, Problem, ProblemError, per_point, resolve_callable

ACTIVE_TOLERANCE = 1e-4
"""A constraint or bound is active when within this fraction of its scale of the limit."""
EXACT_TOLERANCE = 1e-3
"""The exact model satisfies a bound when within this fraction of its scale (1 K for
temperatures, 1 kW for power): the smooth model's softened kinks move a limited optimum
by up to ~0.4 K."""
SMOOTH_GAP = 5e-4
"""...or within this fraction of the bound itself, when that is larger: the smooth and the
exact model differ by up to 4.5e-4 relative at a fixed design (docs/model-notes.md), so a
95 MW bound met by the smooth model can be 2.3 kW short in the exact one."""
AGGREGATES = ("mean", "worst")


@dataclass(frozen=True)
class Constraint:
    """A constraint given in Python: ``lower <= function(outputs, design) <= upper``,
    applied at every operating point."""

    function: Callable
    lower: float | None = None
    upper: float | None = None
    name: str = ""

    @property
    def label(self) -> str:
        return self.name or getattr(self.function, "__name__", "constraint")


def point_engine(mach: float, config: EngineConfig) -> ca.Function:
    """The engine function every design solve calls at one operating point."""
    return engine_function(float(mach), config)


# --- objectives and constraints as expressions ------------------------------------------

def _callable_of(item):
    """(the function, its name for messages) of a callable objective or constraint, else None."""
    if isinstance(item, Constraint):
        return item.function, item.label
    if callable(item):
        return item, f"{getattr(item, '__module__', '?')}:{getattr(item, '__name__', '?')}"
    if isinstance(item, str) and ":" in item:
        return resolve_callable(item), item
    return None


def expression(item, outputs, design):
    """An objective or constraint on ``outputs``: an output name, ``module:function`` or a
    callable ``f(outputs, design)``. A callable that raises or returns something that is
    not a number or an expression is a ValueError naming it."""
    if isinstance(item, Bound):
        if item.name in PATH_CONSTRAINTS and item.name in outputs:
            return ca.vertcat(*[ca.vec(outputs[r]) for r in PATH_CONSTRAINTS[item.name]])
        item = item.name
    function = _callable_of(item)
    if function is None:
        if item not in outputs:  # computed only with a configuration constant that has no default
            needs = OUTPUTS[item].needs
            raise InputError(needs, f"{item} needs EngineConfig.{needs} (no default)")
        return outputs[item]
    fn, label = function
    try:
        value = fn(outputs, design)
    except Exception as error:  # noqa: BLE001 (a user's function: say which and why)
        raise ValueError(f"{label} raised {type(error).__name__}: {error}") from None
    if isinstance(value, (bool, np.bool_)) or not isinstance(
            value, (int, float, np.integer, np.floating, np.ndarray, ca.MX, ca.SX, ca.DM)):
        raise ValueError(f"{label} returned {type(value).__name__} ({value!r:.60}), not a "
                         "number or a CasADi expression")
    return value


def _checked(item, outputs, design, key):
    """:func:`expression`, its failure a ProblemError naming the problem's key."""
    try:
        return expression(item, outputs, design)
    except ValueError as error:
        raise ProblemError([(None, key, str(error))]) from None


def check_callables(problem, source: str = "<problem>") -> None:
    """Call the problem's Python objective and constraints once, on numbers: the exact
    model at the problem's start (the first point). Raises ProblemError naming the key and
    ``module:function`` of the first that raises or returns what is not a number (an
    objective: not one number)."""
    from ..engine import flowpath, outputs as engine_outputs

    points = as_points(problem)
    items = [(f"objective.{points.sense}", points.objective)]
    items += [(f"constraints.{b.name}", b) for b in points.constraints if _kind(b) == "callable"]
    items = [(key, item) for key, item in items if _callable_of(
        item.name if isinstance(item, Bound) else item) is not None]
    if not items:
        return
    design = {**points.fixed_design(), **{v.name: float(per_point(v.initial, 0))
                                          for v in points.shared_variables
                                          + points.point_variables}}
    config = points.config()
    try:
        numbers = engine_outputs(flowpath(points.machs[0], design, config), config)
    except MhdscramError:
        return  # the start itself cannot be evaluated: the solve will say so
    for key, item in items:
        try:
            (_goal if key.startswith("objective.") else _checked)(item, numbers, design, key)
        except ProblemError as error:
            raise ProblemError(error.issues, source) from None


def as_array(value) -> np.ndarray:
    """A DM, array or scalar as a flat float array."""
    return np.asarray(value.full() if isinstance(value, ca.DM) else value, dtype=float).ravel()


def magnitude(value) -> float:
    """Order of magnitude (a power of ten) of a callable's value, its reference size."""
    numbers = np.abs(as_array(value))
    largest = float(np.max(numbers)) if numbers.size else 0.0
    return 10.0 ** math.floor(math.log10(largest)) if math.isfinite(largest) and largest > 0 else 1.0


def _name(item) -> str:
    if isinstance(item, Constraint):
        return item.label
    return item.name


def _kind(item) -> str:
    if isinstance(item, Constraint) or ":" in item.name:
        return "callable"
    return "path" if item.name in PATH_CONSTRAINTS else "scalar"


# --- the NLP ------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class Nlp:
    """A built NLP: IPOPT, the evaluator of every point's objective and constraint rows
    (``probe(x, p) -> [goal per point] + [rows of point 0] + [rows of point 1] ...``),
    the epigraph's start (each epigraph variable's value at a design), the constraints'
    kinds, scales and row counts per point, the epigraph rows of each epigraph variable
    and the quasi-Newton update of IPOPT's Hessian (:func:`ipopt`)."""

    solver: ca.Function
    probe: ca.Function
    epigraph_start: ca.Function
    kinds: list
    scales: list
    sizes: list
    goal_scale: float
    fixed_names: tuple
    epigraph_sizes: list
    hessian_update: str


MAX_CACHED = 16
"""Built NLPs kept (least recently used dropped first). A kept NLP keeps CasADi's compiled
derivative functions alive, so a second solve of the same structure starts at once."""
_NLPS: OrderedDict = nx.register_cache(OrderedDict())


def clear_cache() -> None:
    """Drop every built NLP (``mhdscram.clear_caches()`` drops these and every other)."""
    _NLPS.clear()


def cache_size() -> int:
    """How many built NLPs are cached (at most :data:`MAX_CACHED`)."""
    return len(_NLPS)


def _structure_key(problem: MultiPointProblem, objective, items, config):
    """What an NLP's structure depends on (not the start, bounds, weights or fixed values)."""
    return (tuple(float(m) for m in problem.machs), config,
            tuple(v.name for v in problem.shared_variables),
            tuple(v.name for v in problem.point_variables),
            objective, problem.sense, problem.aggregate,
            tuple(b.name if isinstance(b, Bound) else b for b in items),
            problem.max_iter, problem.tolerance)


def _variables(problem: MultiPointProblem) -> list:
    """The design variable of each entry of ``x``: the shared ones, then each point's."""
    return list(problem.shared_variables) + list(problem.point_variables) * len(problem.machs)


def _point_design(x, p, problem, i, fixed_names):
    """Point ``i``'s design inputs from ``x`` and ``p`` (``p`` ends with x's scales)."""
    ns, npv = len(problem.shared_variables), len(problem.point_variables)
    first = len(fixed_names) + len(problem.machs)  # after the fixed inputs and the weights
    scales = [p[first + j] for j in range(ns + len(problem.machs) * npv)]
    design = {k: p[j] for j, k in enumerate(fixed_names)}
    design.update({v.name: x[j] * scales[j] for j, v in enumerate(problem.shared_variables)})
    design.update({v.name: x[ns + i * npv + j] * scales[ns + i * npv + j]
                   for j, v in enumerate(problem.point_variables)})
    return design


def _x0(problem: MultiPointProblem) -> list:
    """The start, clipped into the bounds, divided by the scales."""
    starts = [v.initial for v in problem.shared_variables]
    for i in range(len(problem.machs)):
        starts += [per_point(v.initial, i) for v in problem.point_variables]
    return [min(max(float(value), v.lower), v.upper) / v.reference
            for v, value in zip(_variables(problem), starts)]


def _p0(problem: MultiPointProblem, fixed_names) -> list:
    """The NLP's parameters: the fixed inputs, the weights (their sum 1), x's scales."""
    fixed = problem.fixed_design()
    total = float(sum(problem.weights))
    return ([fixed[k] for k in fixed_names] + [w / total for w in problem.weights]
            + [v.reference for v in _variables(problem)])


def _build(problem: MultiPointProblem, objective, items, config: EngineConfig) -> Nlp:
    fixed_names = tuple(k for k in DESIGN if k not in problem.variable_names)
    n = len(problem.machs)
    ns, npv = len(problem.shared_variables), len(problem.point_variables)
    x = ca.MX.sym("x", ns + n * npv)
    p = ca.MX.sym("p", len(fixed_names) + n + ns + n * npv)
    goals, goal_rows, rows = [], [], []
    for i, mach in enumerate(problem.machs):
        design = _point_design(x, p, problem, i, fixed_names)
        outputs = point_engine(mach, config).call({k: design[k] for k in DESIGN})
        goals.append(_goal(objective, outputs, design, f"objective.{problem.sense}"))
        goal_rows.append(_objective_rows(objective, problem.sense, outputs, goals[-1]))
        rows.append([_rows(b, _checked(b, outputs, design, f"constraints.{_name(b)}"), config)
                     for b in items])
    probe = ca.Function("design_probe", [x, p], goals + [r for point in rows for r in point])
    with quiet():
        first = probe(_x0(problem), _p0(problem, fixed_names))
    kinds = [_kind(b) for b in items]
    named = isinstance(objective, str) and ":" not in objective
    goal_scale = reference(objective) if named else magnitude(
        np.concatenate([as_array(v) for v in first[:n]]))
    scales = [reference(b.name) if kind != "callable" else magnitude(np.concatenate(
        [as_array(first[n + i * len(items) + k]) for i in range(n)]))
        for k, (b, kind) in enumerate(zip(items, kinds))]
    sign = -1.0 if problem.sense == "maximize" else 1.0
    weights = [p[len(fixed_names) + i] for i in range(n)]
    groups, coefficients = _epigraph_groups([sign * r / goal_scale for r in goal_rows],
                                            weights, problem.aggregate)
    t = ca.MX.sym("t", len(groups))
    g = ca.vertcat(*[t[j] - group for j, group in enumerate(groups)],
                   *[r / scales[k] for point in rows for k, r in enumerate(point)])
    f = sum(c * t[j] for j, c in enumerate(coefficients))
    update = "sr1" if _station_wise(objective, problem.sense) else "bfgs"
    solver = cache.persistent_function(  # compiled once per machine, not per process
        "nlp", (_structure_key(problem, objective, items, config), goal_scale, scales),
        lambda: ipopt("design", {"x": ca.vertcat(x, t), "p": p, "f": f, "g": g},
                      problem.max_iter, problem.tolerance, update))
    start = ca.Function("epigraph_start", [x, p], [ca.vertcat(*[ca.mmax(e) for e in groups])])
    return Nlp(solver, probe, start, kinds, scales,
               [[r.numel() for r in point] for point in rows], goal_scale, fixed_names,
               [e.numel() for e in groups], update)


def _goal(objective, outputs, design, key):
    """The objective at one point as an MX scalar (a callable may return a constant); a
    callable that returns more than one number is a ProblemError naming ``key``."""
    goal = ca.MX(_checked(objective, outputs, design, key))
    if goal.numel() != 1:
        raise ProblemError([(None, key, f"{objective_name(objective)} returned "
                                        f"{goal.numel()} values, not one number")])
    return goal


def _station_wise(objective, sense: str) -> bool:
    """True for a path output's peak minimised (``max_*``) or its lowest value maximised
    (``min_*``): a min-max, bounded at every station (:func:`_objective_rows`)."""
    return (isinstance(objective, str) and objective in PATH_CONSTRAINTS
            and (sense == "minimize") == objective.startswith("max_"))


def _objective_rows(objective, sense: str, outputs: dict, goal):
    """The values the epigraph bounds the objective by: for the peak of a path output
    minimised (``max_temperature`` ...) or its lowest value maximised (``min_mach_*``),
    every marched station's value (its rows), else the objective itself.

    The peak over the stations, ``mmax``, has a kink wherever the hottest station changes
    from one to the next, and a minimised peak sits on such a kink: IPOPT's L-BFGS steps
    cross it back and forth and never meet the tolerance. Bounding each station instead,
    ``t >= T_i``, is the same optimum, every row smooth. The other sense (a peak
    maximised) is no such min-max: its optimum is a smooth maximum of one station, and
    the scalar serves.

    Over two ducts (``max_temperature``: the combustor's and the generator's rows) the
    generator's first station is the combustor's exit, the same state: that row is left
    out, since two identical rows both active stall IPOPT (docs/model-notes.md, "Path
    objectives, flat and degenerate problems", for the measurements)."""
    if not _station_wise(objective, sense):
        return goal
    first, *downstream = [ca.vec(outputs[r]) for r in PATH_CONSTRAINTS[objective]]
    return ca.vertcat(first, *[rows[1:] for rows in downstream])


def _epigraph_groups(values, weights, aggregate: str):
    """(groups, coefficients) of the epigraph: IPOPT minimises sum_j c_j t_j subject to
    ``t_j >= every row of group j``. ``values``: each point's objective rows (to
    minimise, scaled). "worst": one t over every point's rows; "mean" of scalar
    objectives: one t over their weighted mean; "mean" of path objectives: one t per
    point, weighted (the mean of the points' peaks)."""
    if aggregate == "worst":
        return [ca.vertcat(*values)], [1.0]
    if all(v.numel() == 1 for v in values):
        return [sum(w * v for w, v in zip(weights, values))], [1.0]
    return list(values), list(weights)


def _rows(item, value, config: EngineConfig):
    """A constraint's rows in the NLP: a path constraint's two extremes over the stations
    (``lower <= every station <= upper`` holds exactly when both meet both bounds), or,
    in the unguarded model that moves a choked start (``choked_margin=None``), every
    station: past the sonic point the floored stations' Mach numbers hardly move with
    the design, so the smallest alone gives IPOPT no way out, while the rows of every
    station upstream do. Any other constraint: its value, as a column."""
    value = ca.vec(value)
    if _kind(item) != "path" or config.choked_margin is None:
        return value
    return ca.vertcat(ca.mmin(value), ca.mmax(value))


def ipopt(name: str, nlp: dict, max_iter: int, tolerance: float,
          update: str = "bfgs") -> ca.Function:
    """IPOPT as every mhdscram NLP uses it: a limited-memory Hessian, silent, the problem's
    limits.

    ``update`` is the quasi-Newton update of that Hessian: ``"bfgs"`` (IPOPT's default,
    positive definite), or ``"sr1"`` for an objective bounded at every station
    (:func:`_objective_rows`). There the Lagrangian's Hessian is the multiplier-weighted
    sum of the stations' own, of either sign, and nearly zero along the directions in
    which the peak moves only through the thermal balance; BFGS skips every update with
    no positive curvature and crawls, SR1 needs none (docs/model-notes.md, "Path
    objectives, flat and degenerate problems", for the problems measured).

    Only the derivatives IPOPT uses are built: the constraint Jacobian (forward mode, a
    few variables) and the objective's gradient. CasADi would also build, by default, the
    gradient of the Lagrangian in the parameters (reverse mode through every march, to
    report the multipliers ``lam_p``, which nothing here reads): with an empty cache its
    compile cost 10 of the 26 s of a first ``mhdscram optimise`` (docs/performance.md).
    """
    return ca.nlpsol(name, "ipopt", nlp, {
        "ipopt.hessian_approximation": "limited-memory",
        "ipopt.limited_memory_update_type": update, "ipopt.print_level": 0,
        "ipopt.max_iter": max_iter, "ipopt.tol": tolerance, "ipopt.sb": "yes",
        "print_time": False, "calc_lam_p": False, "no_nlp_grad": True})


def built_nlp(problem, objective=None, constraints=(), config: EngineConfig | None = None):
    """(the built :class:`Nlp` of ``problem``, its normalised multi-point form, the
    objective, the constraints with their bounds, the config): from the cache, else built
    and cached. Only the structure comes from the cache: bounds, fixed values, weights and
    the start are always the problem's own."""
    problem = as_points(problem)
    config = config or problem.config(formulation="smooth")
    objective = problem.objective if objective is None else objective
    items = tuple(problem.all_constraints()) + tuple(
        c if isinstance(c, Constraint) else Constraint(*c) for c in constraints)
    key = _structure_key(problem, objective, items, config)
    if key in _NLPS:
        _NLPS.move_to_end(key)
    else:
        _NLPS[key] = _build(problem, objective, items, config)
        while len(_NLPS) > MAX_CACHED:
            _NLPS.popitem(last=False)
    return _NLPS[key], problem, objective, items, config


def as_points(problem) -> MultiPointProblem:
    """Every problem as a list of operating points (a single-point problem: one point)."""
    if isinstance(problem, MultiPointProblem):
        return problem
    if isinstance(problem, Problem):
        return problem.as_points()
    raise TypeError(f"expected a Problem or a MultiPointProblem, got {type(problem).__name__}")


# --- the result ---------------------------------------------------------------------------

@dataclass(frozen=True)
class PointResult:
    """One operating point of a solve: its ``mach`` and ``weight``, the full ``design``,
    the ``objective`` (smooth model) and ``objective_exact`` (the exact model, None if it
    rejects the design, with ``exact_error``, or cannot evaluate a Python objective),
    the exact ``engine`` and the ``constraints`` (name, kind, value, value_exact, lower,
    upper, active, satisfied_exact)."""

    mach: float
    weight: float
    design: dict
    objective: float
    objective_exact: float | None
    constraints: list
    engine: EngineResult | None = field(repr=False, default=None)
    exact_error: str | None = None

    def to_dict(self) -> dict:
        data = asdict(self)
        data["engine"] = self.engine.to_dict() if self.engine is not None else None
        return data


@dataclass(frozen=True)
class DesignResult:
    """What a solve found, whether or not IPOPT converged: every kind of problem.

    ``points`` (one :class:`PointResult` per operating point), ``objective`` and
    ``objective_exact`` (aggregated over the points as the problem says), ``variables``
    (value, bounds, initial, at_bound, label: shared ones, then each point's), ``status``
    and ``success`` (IPOPT's), ``iterations``, ``timings`` [s] (build, solve, recheck and,
    for a multi-point start from single-point solves, start; restore: moving a choked
    start out of the choked region), ``single_point`` (those solves: design, objective,
    objective_exact, success), ``restored_start`` (the given start had choked and the
    solve started from the unguarded model's end point, or from a point toward the thesis'
    base case, instead).

    ``active``, ``violated`` and ``feasible_exact`` summarise the constraints; for one
    point ``design``, ``engine``, ``constraints`` and ``exact_error`` are that point's.
    """

    problem: str
    success: bool
    status: str
    objective_name: str
    sense: str
    aggregate: str
    objective: float
    objective_exact: float | None
    points: list
    variables: list
    iterations: int
    timings: dict
    single_point: list = field(default_factory=list)
    restored_start: bool = False

    # --- views ---
    @property
    def machs(self) -> list:
        return [p.mach for p in self.points]

    @property
    def weights(self) -> list:
        return [p.weight for p in self.points]

    @property
    def designs(self) -> list:
        return [p.design for p in self.points]

    @property
    def engines(self) -> list:
        return [p.engine for p in self.points]

    @property
    def exact_errors(self) -> list:
        return [p.exact_error for p in self.points]

    @property
    def point_objectives(self) -> list:
        return [p.objective for p in self.points]

    @property
    def point_objectives_exact(self) -> list:
        return [p.objective_exact for p in self.points]

    @property
    def design(self) -> dict:
        """The full design (of the first point, for a multi-point problem)."""
        return self.points[0].design

    @property
    def engine(self) -> EngineResult | None:
        return self.points[0].engine

    @property
    def exact_error(self) -> str | None:
        return next((e for e in self.exact_errors if e), None)

    @property
    def constraints(self) -> list:
        """Every point's constraint reports (each with its point's ``mach``)."""
        return [{**c, "mach": p.mach} for p in self.points for c in p.constraints]

    @property
    def shared_design(self) -> dict:
        return {v["name"]: v["value"] for v in self.variables if v["shared"]}

    @property
    def point_designs(self) -> list:
        """The point variables' values at each point."""
        names = {v["name"] for v in self.variables if not v["shared"]}
        return [{k: d[k] for k in d if k in names} for d in self.designs]

    def _prefix(self, mach) -> str:
        return f"M{mach:g}: " if len(self.points) > 1 else ""

    @property
    def active(self) -> list:
        """Names of the active constraints and bounds (``M8: ...`` for several points)."""
        return ([self._prefix(c["mach"]) + c["name"] for c in self.constraints if c["active"]]
                + [f"{v['label']} ({v['at_bound']} bound)" for v in self.variables
                   if v["at_bound"]])

    @property
    def violated(self) -> list:
        """Constraints the exact model finds violated beyond EXACT_TOLERANCE, and points
        whose design the exact model rejects."""
        return ([self._prefix(c["mach"]) + c["name"] for c in self.constraints
                 if c["satisfied_exact"] is False]
                + [f"{self._prefix(p.mach)}exact model rejects the design"
                   for p in self.points if p.engine is None])

    @property
    def feasible_exact(self) -> bool:
        """Every point accepted by the exact model and every constraint met in it."""
        return not self.violated

    def to_dict(self) -> dict:
        data = {k: getattr(self, k) for k in (
            "problem", "success", "status", "objective_name", "sense", "aggregate", "objective",
            "objective_exact", "variables", "iterations", "timings", "single_point",
            "restored_start", "machs",
            "weights", "shared_design", "point_designs", "active", "violated",
            "feasible_exact")}
        data["points"] = [p.to_dict() for p in self.points]
        if len(self.points) == 1:
            data["design"] = self.design
            data["engine"] = data["points"][0]["engine"]
            data["constraints"] = self.points[0].constraints
        return data


# --- solving ------------------------------------------------------------------------------

@contextlib.contextmanager
def quiet():
    """Keep CasADi's reports of failed trial evaluations off the user's terminal."""
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        yield


def solve(problem, objective=None, constraints=(), *, config: EngineConfig | None = None
          ) -> DesignResult:
    """Solve a design problem (one or more operating points) with IPOPT.

    Parameters
    ----------
    problem : :class:`~mhdscram.design.problem.Problem` or
        :class:`~mhdscram.design.problem.MultiPointProblem`
    objective : optional callable ``f(outputs, design) -> expression`` replacing the
        problem's objective (maximised or minimised as the problem says) at every point;
        ``outputs`` maps every EngineResult scalar name (and ``combustor.mach`` etc. rows)
        to CasADi expressions, ``design`` every design input name to its expression
    constraints : extra :class:`Constraint` objects (or ``(function, lower, upper)``)
    config : the engine configuration (default: the problem's physics, smooth
        formulation); the exact re-check uses it with ``formulation="exact"``
    """
    begin = time.perf_counter()
    problem = as_points(problem)
    config = config or problem.config(formulation="smooth")
    exact_config = replace(config, formulation="exact")
    recheck_engine = cache.build_elsewhere(  # its compile beside the NLP's, if not stored
        "engine", exact_config, "mhdscram.engine:packed_engine_function")
    try:
        nlp, problem, objective, items, config = built_nlp(problem, objective, constraints,
                                                           config)
        built = time.perf_counter()
        x0, p0 = _x0(problem), _p0(problem, nlp.fixed_names)
        restored = False
        if not _evaluates(nlp, x0, p0) and config.choked_margin is not None:
            x0, restored = _unchoked_start(problem, objective, constraints, config, x0, p0)
        restarted = time.perf_counter()
        x_opt, stats = _run(nlp, x0, p0, _bounds(nlp, problem, items))
    except BaseException:
        cache.finish_elsewhere(recheck_engine, stop=True)
        raise
    solved = time.perf_counter()
    cache.finish_elsewhere(recheck_engine)  # the re-check then loads its engine
    n = len(problem.machs)
    with quiet():
        final = nlp.probe(x_opt, p0)
    weights = [float(w) for w in problem.weights]
    points = []
    for i, mach in enumerate(problem.machs):
        design = {k: float(v) for k, v in _point_design(x_opt, p0, problem, i,
                                                          nlp.fixed_names).items()}
        design = {k: design[k] for k in DESIGN}
        engine, error = recheck(mach, design, exact_config)
        values = final[n + i * len(items): n + (i + 1) * len(items)]
        points.append(PointResult(
            mach=float(mach), weight=weights[i], design=design,
            objective=float(as_array(final[i])[0]),
            objective_exact=exact_value(objective, engine, design),
            constraints=[constraint_report(b, kind, per_point(b.lower, i),
                                           per_point(b.upper, i), as_array(v), engine, design, s)
                         for b, kind, v, s in zip(items, nlp.kinds, values, nlp.scales)],
            engine=engine, exact_error=error))
    ns, npv = len(problem.shared_variables), len(problem.point_variables)
    reports = [variable_report(v, float(x_opt[j] * v.reference), v.name, True)
               for j, v in enumerate(problem.shared_variables)]
    reports += [variable_report(v, float(x_opt[ns + i * npv + j] * v.reference),
                                f"M{mach:g} {v.name}" if n > 1 else v.name, False)
                for i, mach in enumerate(problem.machs)
                for j, v in enumerate(problem.point_variables)]
    return DesignResult(
        problem=problem.name, success=bool(stats["success"]), status=stats["return_status"],
        objective_name=objective_name(objective), sense=problem.sense,
        aggregate=problem.aggregate,
        objective=aggregate(problem, [p.objective for p in points]),
        objective_exact=aggregate(problem, [p.objective_exact for p in points]),
        points=points, variables=reports, iterations=int(stats["iter_count"]),
        timings={"build": built - begin, "restore": restarted - built,
                 "solve": solved - restarted, "recheck": time.perf_counter() - solved},
        restored_start=restored)


def _bounds(nlp, problem, items, scales=None):
    """(lbx, ubx, lbg, ubg) of a built NLP for the problem's bounds, scaled as IPOPT sees
    them (the variables by ``scales``, default their references)."""
    n = len(problem.machs)
    lbg = [0.0] * sum(nlp.epigraph_sizes)
    ubg = [np.inf] * len(lbg)
    for i in range(n):
        for b, size, s in zip(items, nlp.sizes[i], nlp.scales):
            lower, upper = per_point(b.lower, i), per_point(b.upper, i)
            lbg += [(-np.inf if lower is None else lower / s)] * size
            ubg += [(np.inf if upper is None else upper / s)] * size
    variables = _variables(problem)
    scales = np.array([v.reference for v in variables]) if scales is None else scales
    return (np.array([v.lower for v in variables]) / scales,
            np.array([v.upper for v in variables]) / scales, lbg, ubg)


def _run(nlp, x0, p0, bounds):
    """IPOPT from x0: (the optimum clipped into its bounds, IPOPT's stats)."""
    lower, upper, lbg, ubg = bounds
    m = len(nlp.epigraph_sizes)
    with quiet():
        t0 = list(as_array(nlp.epigraph_start(x0, p0)))
        solution = nlp.solver(x0=list(x0) + t0, p=p0, lbx=list(lower) + [-np.inf] * m,
                              ubx=list(upper) + [np.inf] * m, lbg=lbg, ubg=ubg)
    x_opt = np.clip(np.array(solution["x"]).ravel()[:-m], lower, upper)  # IPOPT's 1e-8 slack
    return x_opt, nlp.solver.stats()


def _evaluates(nlp, x, p) -> bool:
    """True when the guarded smooth model gives finite numbers at x (it has not choked)."""
    with quiet():
        values = nlp.probe(x, p)
    return all(np.all(np.isfinite(as_array(v))) for v in values)


def _unchoked_start(problem, objective, constraints, config, x0, p0):
    """(a start the guarded model can evaluate, whether it moved) for a start that has
    choked. The same problem is solved first without the NaN guard (``choked_margin=None``):
    there the floored numbers past the sonic point violate the Mach-number constraints,
    so IPOPT moves out of the choked region; its end point starts the guarded solve if the
    guarded model evaluates there. Otherwise the start is moved toward the thesis' base
    case (:func:`_toward_base_case`); where that fails too, it stays as given and IPOPT
    reports the invalid number it meets there.

    This solve sees each variable in the input's typical size (``scale`` if given, else
    the registry's), not its span: from the choked M8 start of the robustness tests the
    span-scaled solve stalls in the choked region (200 iterations), the typical-size one
    leaves it. The scales are NLP parameters, so it is the same built NLP either way."""
    free, _, _, items, _ = built_nlp(problem, objective, constraints,
                                     replace(config, choked_margin=None))
    variables = _variables(problem)
    typical = np.array([v.scale or INPUTS[v.name].scale for v in variables])
    span = np.array([v.reference for v in variables])
    p_free = list(p0[:len(p0) - len(variables)]) + list(typical)
    x_free, _ = _run(free, np.asarray(x0) * span / typical, p_free,
                     _bounds(free, problem, items, typical))
    x_free = x_free * typical / span
    guarded, *_ = built_nlp(problem, objective, constraints, config)
    if _evaluates(guarded, x_free, p0):
        return list(x_free), True
    return _toward_base_case(guarded, problem, x0, p0)


RETREAT = (0.125, 0.25, 0.5, 0.75, 1.0)
"""Fractions of the way from a choked start to the thesis' base case that
:func:`_toward_base_case` tries, nearest the start first."""


def _toward_base_case(guarded, problem, x0, p0):
    """(the first point on the segment from ``x0`` to the thesis' base case, clipped to the
    bounds, where the guarded model evaluates; True) or (``x0``, False) when none does.

    The fallback when the unguarded solve cannot leave the choked region (its own march
    may also fail there: a strong field over a long, narrow generator). The base case
    (section 5: 0.5 T, eta 1.6, an open generator) runs unchoked over the thesis' Mach
    range, and the field, the load factor and the channel's length and angle are what
    choke a generator, so the segment leads out of the choked region."""
    x0 = np.asarray(x0, dtype=float)
    base = np.array([min(max(BASE_CASE[v.name], v.lower), v.upper) / v.reference
                     for v in _variables(problem)])
    for t in RETREAT:
        x = x0 + t * (base - x0)
        if _evaluates(guarded, x, p0):
            return list(x), True
    return list(x0), False


def solve_sweep(problems: Iterable, *, start: dict | None = None, warm_start: bool = True,
                retry_from: dict | None = None, objective=None, constraints=(),
                config: EngineConfig | None = None):
    """Solve each problem in turn, each started from the previous solved optimum.

    ``start`` (design input -> value) starts the first; ``retry_from`` is a design to
    restart from when a solve fails. Problems of one structure share one built NLP (only
    bounds, fixed values and starts change), so after the first each solve starts at once.
    Yields each :class:`DesignResult` as it is found.
    """
    for problem in problems:
        result = solve(_started(problem, start), objective, constraints, config=config)
        if not result.success and retry_from is not None:
            retry = solve(_started(problem, retry_from), objective, constraints, config=config)
            result = retry if retry.success else result
        if warm_start and result.success:
            start = result.design
        yield result


def _started(problem, start):
    """``problem`` started from ``start`` (design input -> value), each value clipped into
    its variable's bounds: a warm start from a problem with other bounds (a sweep over a
    bound) may lie outside them."""
    if not start:
        return problem
    points = as_points(problem)
    bounds = {v.name: (v.lower, v.upper)
              for v in (*points.shared_variables, *points.point_variables)}
    return problem.with_initial({k: min(max(v, bounds[k][0]), bounds[k][1])
                                 for k, v in start.items() if k in bounds})


def objective_name(objective) -> str:
    return objective if isinstance(objective, str) else getattr(objective, "__name__", "custom")


def aggregate(problem: MultiPointProblem, values: list):
    """The points' objectives combined as the problem says (None if any is None)."""
    if any(v is None for v in values):
        return None
    if problem.aggregate == "worst":
        return float(min(values) if problem.sense == "maximize" else max(values))
    w = np.asarray(problem.weights, dtype=float)
    return float(np.dot(w / w.sum(), values))


def recheck(mach, design: dict, config: EngineConfig):
    """(EngineResult or None, error or None): the exact model (thesis switches, no choke
    bumps) at an optimum found with the smooth one."""
    try:
        return evaluate(mach, **{k: design[k] for k in DESIGN}, choke_rule=False,
                        config=config), None
    except MhdscramError as error:
        return None, str(error)


def exact_value(item, engine: EngineResult | None, design: dict):
    """An objective or constraint on the exact model's numbers: a named output, or a Python
    function evaluated on the EngineResult's scalars (None if it needs more, e.g. rows)."""
    if engine is None:
        return None
    item = item.name if isinstance(item, Bound) else item
    if isinstance(item, str) and ":" not in item:
        return float(getattr(engine, item))
    try:
        return float(as_array(expression(item, {k: getattr(engine, k) for k in OUTPUTS},
                                          design))[0])
    except (ValueError, KeyError, TypeError, IndexError):
        return None


def extremum(lower, upper, values):
    """The value a bound constrains: the smallest for a lower bound, the largest for an upper."""
    if lower is not None and upper is None:
        return float(np.min(values))
    if upper is not None and lower is None:
        return float(np.max(values))
    return float(values[0]) if values.size == 1 else float(np.min(values))


def exact_allowance(limit: float, scale: float) -> float:
    """How far the exact model may lie beyond a bound ``limit`` it still meets."""
    return max(EXACT_TOLERANCE * scale, SMOOTH_GAP * abs(limit))


def constraint_report(item, kind, lower, upper, values, exact, design, scale):
    """A constraint's value (smooth model), exact value, bounds, activity and whether the
    exact model meets it, as plain data."""
    value = extremum(lower, upper, values)
    exact_value_ = exact_value(item, exact, design)
    active = any(limit is not None and abs(value - limit) <= ACTIVE_TOLERANCE * scale
                 for limit in (lower, upper))
    satisfied = None if exact_value_ is None else bool(
        (lower is None or exact_value_ >= lower - exact_allowance(lower, scale))
        and (upper is None or exact_value_ <= upper + exact_allowance(upper, scale)))
    return {"name": _name(item), "kind": kind, "value": value, "value_exact": exact_value_,
            "lower": lower, "upper": upper, "active": bool(active),
            "satisfied_exact": satisfied}


def variable_report(v, value, label, shared):
    """A design variable's optimum, bounds and the bound it sits on (if any)."""
    span = max(v.upper - v.lower, 1e-12)
    at = ("lower" if abs(value - v.lower) <= ACTIVE_TOLERANCE * span else
          "upper" if abs(value - v.upper) <= ACTIVE_TOLERANCE * span else None)
    return {"name": v.name, "label": label, "shared": shared, "value": value,
            "lower": v.lower, "upper": v.upper, "initial": v.initial, "at_bound": at}


__all__ = ["Constraint", "DesignResult", "Nlp", "PointResult", "built_nlp", "cache_size",
           "check_callables", "clear_cache", "point_engine", "solve", "solve_sweep"]
