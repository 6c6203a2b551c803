"""Design problems: the YAML schema (version 1), its validation, one loader for every kind.

A problem names the operating points (one flight Mach number, :class:`Problem`, or a
schedule, :class:`MultiPointProblem`), the physics options, the fixed design inputs,
the design variables (with bounds, initial values and scales; in a schedule, shared by
every point or one per point), the objective (``maximize:`` or ``minimize:`` a named
output, or a Python callable ``module:function``; over a schedule, the weighted mean or
the worst point) and the constraints (bounds on named outputs; choking and temperature
limits apply at every marched station). A single-point problem is a one-point problem
(:meth:`Problem.as_points`): the design core (:mod:`mhdscram.design.core`) solves both
the same way. See docs/yaml-schema.md and docs/multipoint-and-fronts.md.

Every problem found in a file is reported, each as ``file:line: key.path: message``.
"""

from __future__ import annotations

import importlib
import math
import re
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Callable

import yaml

from ..analysis import SCALARS, ignored_inputs
from ..components.models import SeededConductivity
from ..config import EngineConfig
from ..errors import MhdscramError
from ..registry import BASE_CASE, DESIGN, INPUTS, MACH_RANGE, PATH_CONSTRAINTS, range_issue
from ..registry import OUTPUTS as OUTPUT_REGISTRY

SCHEMA_VERSION = 1
NAME = re.compile(r"[A-Za-z0-9_.-]+")

DEFAULT_CONSTRAINTS = {"min_mach_combustor": EngineConfig.combustor_min_mach,
                       "min_mach_generator": EngineConfig.generator_min_mach}
"""Choking limits applied when a problem does not state its own (section 4.3-4.4)."""

PHYSICS = ("enthalpy", "chemistry", "conductivity_model", "seed", "electrodes",
           "hall_parameter_per_tesla", "magnet_volume_factor", "magnet_specific_stored_energy",
           "combustor_steps", "generator_steps", "nozzle_closed_steps", "nozzle_open_steps",
           "electrode_losses", "electrode_sheath_drop", "electrode_boundary_layer_thickness",
           "electrode_layer_nodes", "electrode_pitch", "electrode_sections",
           "generator_wall_temperature",
           "generator_friction_coefficient", "generator_stanton_number", "freeze_at")
"""Keys of a problem's ``physics`` section: the EngineConfig options a problem may set
(the models, their constants and the marches' RK4 step counts)."""

OUTPUTS = tuple(SCALARS)
"""Names an objective or a constraint may use (the scalar fields of EngineResult)."""


class ProblemError(MhdscramError):
    """A design problem is invalid; ``issues`` lists (line or None, key path, message)."""

    def __init__(self, issues, source: str = "<problem>"):
        self.issues = list(issues)
        self.source = source
        super().__init__("\n".join(self.lines()))

    def lines(self):
        return [f"{self.source}:{line if line is not None else '-'}: {path}: {message}"
                for line, path, message in self.issues]


@dataclass(frozen=True)
class DesignVariable:
    """A design input the optimiser chooses: bounds, initial value and scale (its units)."""

    name: str
    initial: float
    lower: float
    upper: float
    scale: float | None = None

    @property
    def reference(self) -> float:
        """The scale IPOPT sees the variable in: ``scale`` if given, else the span of the
        bounds (every variable then spans 1, so IPOPT's L-BFGS starts from a Hessian
        guess of the right shape: with path constraints as two rows, 10 instead of 30
        iterations for the thesis base case),
        else, for equal bounds, the input's typical size."""
        if self.scale is not None:
            return self.scale
        return self.upper - self.lower if self.upper > self.lower else INPUTS[self.name].scale


@dataclass(frozen=True)
class Bound:
    """``lower <= output <= upper`` (either may be None)."""

    name: str
    lower: float | None = None
    upper: float | None = None


class _Design:
    """What every kind of problem offers (from its ``constraints``, ``fixed``,
    ``variable_names``, ``enthalpy`` and ``physics``)."""

    def all_constraints(self) -> tuple:
        """The stated constraints plus the default choking limits not stated."""
        return with_default_constraints(self.constraints)

    def fixed_design(self) -> dict:
        """Every design input not optimised: stated fixed values, else the thesis' base case."""
        return fixed_design(self.fixed, self.variable_names)

    def config(self, **options) -> EngineConfig:
        """The engine configuration of the problem's physics (``options`` added)."""
        return EngineConfig(enthalpy=self.enthalpy, **self.physics, **options)


@dataclass(frozen=True)
class Problem(_Design):
    """A design problem (see module docstring); build it in code or with :func:`load_problem`."""

    name: str
    mach: float
    design_variables: tuple
    objective: str = "total_isp"
    sense: str = "maximize"
    fixed: dict = field(default_factory=dict)
    constraints: tuple = ()
    enthalpy: str = "thesis"
    physics: dict = field(default_factory=dict)
    description: str = ""
    max_iter: int = 200
    tolerance: float = 1e-6

    def __post_init__(self):
        object.__setattr__(self, "design_variables", tuple(
            v if isinstance(v, DesignVariable) else DesignVariable(**v)
            for v in self.design_variables))
        object.__setattr__(self, "constraints", tuple(
            c if isinstance(c, Bound) else Bound(**c) for c in self.constraints))
        issues = _check_problem(self)
        if issues:
            raise ProblemError([(None, path, message) for path, message in issues])

    @property
    def variable_names(self) -> tuple:
        return tuple(v.name for v in self.design_variables)

    def with_initial(self, values: dict) -> "Problem":
        """The same problem started from ``values`` (name -> initial value)."""
        return replace(self, design_variables=tuple(
            replace(v, initial=float(values.get(v.name, v.initial))) for v in self.design_variables))

    def as_points(self) -> "MultiPointProblem":
        """The same problem as a one-point schedule (every variable shared)."""
        return MultiPointProblem(
            name=self.name, machs=(self.mach,), weights=(1.0,),
            shared_variables=self.design_variables, point_variables=(),
            objective=self.objective, sense=self.sense, fixed=dict(self.fixed),
            constraints=self.constraints, enthalpy=self.enthalpy, physics=dict(self.physics),
            description=self.description, max_iter=self.max_iter, tolerance=self.tolerance)

    def to_dict(self) -> dict:
        """The problem in the YAML schema's shape."""
        data = {"schema_version": SCHEMA_VERSION, "name": self.name}
        if self.description:
            data["description"] = self.description
        data["flight"] = {"mach": self.mach}
        data["physics"] = {"enthalpy": self.enthalpy, **self.physics}
        if self.fixed:
            data["fixed"] = dict(self.fixed)
        data["design_variables"] = {
            v.name: {"initial": v.initial, "lower": v.lower, "upper": v.upper,
                     **({"scale": v.scale} if v.scale is not None else {})}
            for v in self.design_variables}
        data["objective"] = {self.sense: self.objective}
        data["constraints"] = {c.name: {k: getattr(c, k) for k in ("lower", "upper")
                                        if getattr(c, k) is not None} for c in self.constraints}
        data["solver"] = {"max_iter": self.max_iter, "tolerance": self.tolerance}
        return data


DEFAULT_SHARED = (DesignVariable("generator_angle_deg", 0.0, 0.0, 15.0),)
"""The generator angle, one value for the whole schedule (the thesis' box)."""
DEFAULT_POINT = (DesignVariable("magnetic_field", 0.5, 0.0, 2.5),
                 DesignVariable("load_factor", 1.6, 1.0, 3.0))
"""Field and load factor, one value per Mach number (the thesis' box and base case)."""


def per_point(value, i):
    """A bound or initial value at point ``i``: a number, None, or one value per point."""
    return value[i] if isinstance(value, (list, tuple)) else value


def _as_tuple(value):
    return tuple(value) if isinstance(value, (list, tuple)) else value


@dataclass(frozen=True)
class MultiPointProblem(_Design):
    """A multi-point design problem (see the module docstring).

    ``machs``: the schedule; ``weights``: one per Mach number, >= 0 (default equal),
    normalised to a mean; ``shared_variables`` and ``point_variables``:
    :class:`DesignVariable` (a point variable's ``initial`` may be
    one value per Mach number); ``objective``: an output name, ``module:function``
    or a callable ``f(outputs, design) -> expression`` evaluated at each point;
    ``constraints``: :class:`Bound` applied at every point (a
    ``lower``/``upper`` may be one value per Mach number); ``fixed``: design inputs
    held fixed (else the thesis' base case); ``aggregate``: ``"mean"`` (the weighted
    mean of the points' objectives) or ``"worst"`` (the worst point's; weights unused).
    """

    name: str
    machs: tuple
    weights: tuple = ()
    shared_variables: tuple = DEFAULT_SHARED
    point_variables: tuple = DEFAULT_POINT
    objective: str | Callable = "total_isp"
    sense: str = "maximize"
    fixed: dict = field(default_factory=dict)
    constraints: tuple = ()
    enthalpy: str = "thesis"
    physics: dict = field(default_factory=dict)
    description: str = ""
    max_iter: int = 300
    tolerance: float = 1e-6
    aggregate: str = "mean"

    def __post_init__(self):
        object.__setattr__(self, "machs", _as_tuple(self.machs))
        if self.weights in ((), None) and isinstance(self.machs, tuple):
            object.__setattr__(self, "weights", tuple(1.0 for _ in self.machs))
        object.__setattr__(self, "weights", _as_tuple(self.weights))
        for name in ("shared_variables", "point_variables"):
            object.__setattr__(self, name, tuple(
                replace(v, initial=_as_tuple(v.initial)) if isinstance(v, DesignVariable)
                else DesignVariable(**{**v, "initial": _as_tuple(v["initial"])})
                for v in getattr(self, name)))
        object.__setattr__(self, "constraints", tuple(
            (c if isinstance(c, Bound) else Bound(**c)) for c in self.constraints))
        object.__setattr__(self, "constraints", tuple(
            Bound(c.name, _as_tuple(c.lower), _as_tuple(c.upper)) for c in self.constraints))
        issues = _check(self)
        if issues:
            raise ProblemError([(None, path, message) for path, message in issues])

    # --- views -------------------------------------------------------------------
    @property
    def variable_names(self) -> tuple:
        return tuple(v.name for v in self.shared_variables + self.point_variables)

    @property
    def objective_name(self) -> str:
        return self.objective if isinstance(self.objective, str) else getattr(
            self.objective, "__name__", "custom")

    def point_problem(self, i: int, name: str | None = None) -> Problem:
        """The single-point problem at ``machs[i]``: the same variables (shared ones too),
        bounds, start, fixed inputs and constraints. A callable objective is not carried
        (pass it to ``optimise(..., objective=...)``); the problem then names total_isp."""
        objective = self.objective if isinstance(self.objective, str) else "total_isp"
        return Problem(
            name=name or f"{self.name}-M{self.machs[i]:g}", mach=self.machs[i],
            design_variables=tuple(replace(v, initial=per_point(v.initial, i))
                                   for v in self.shared_variables + self.point_variables),
            objective=objective, sense=self.sense, fixed=dict(self.fixed),
            constraints=tuple(Bound(c.name, per_point(c.lower, i), per_point(c.upper, i))
                              for c in self.constraints),
            enthalpy=self.enthalpy, physics=dict(self.physics), description=self.description,
            max_iter=self.max_iter, tolerance=self.tolerance)

    def with_initial(self, shared: dict | None = None, points=None) -> "MultiPointProblem":
        """The same problem started elsewhere: ``shared`` name -> value; ``points`` a list
        (one per Mach number) of name -> value."""
        shared = shared or {}
        vs = tuple(replace(v, initial=float(shared.get(v.name, v.initial)))
                   for v in self.shared_variables)
        vp = self.point_variables
        if points is not None:
            vp = tuple(replace(v, initial=tuple(
                float(points[i].get(v.name, per_point(v.initial, i)))
                for i in range(len(self.machs)))) for v in vp)
        return replace(self, shared_variables=vs, point_variables=vp)

    def to_dict(self) -> dict:
        """The problem in the YAML schema's shape."""
        def variable(v):
            initial = list(v.initial) if isinstance(v.initial, tuple) else v.initial
            return {"initial": initial, "lower": v.lower, "upper": v.upper,
                    **({"scale": v.scale} if v.scale is not None else {})}

        def bound(c):
            return {k: (list(getattr(c, k)) if isinstance(getattr(c, k), tuple) else getattr(c, k))
                    for k in ("lower", "upper") if getattr(c, k) is not None}

        data = {"schema_version": SCHEMA_VERSION, "name": self.name}
        if self.description:
            data["description"] = self.description
        data["flight"] = {"machs": list(self.machs), "weights": list(self.weights)}
        data["physics"] = {"enthalpy": self.enthalpy, **self.physics}
        if self.fixed:
            data["fixed"] = dict(self.fixed)
        data["shared_variables"] = {v.name: variable(v) for v in self.shared_variables}
        data["point_variables"] = {v.name: variable(v) for v in self.point_variables}
        data["objective"] = {self.sense: self.objective_name,
                             **({"aggregate": self.aggregate} if self.aggregate != "mean" else {})}
        data["constraints"] = {c.name: bound(c) for c in self.constraints}
        data["solver"] = {"max_iter": self.max_iter, "tolerance": self.tolerance}
        return data


def _check(p: MultiPointProblem) -> list:
    """(path, message) of everything wrong; the per-point checks are problem.py's."""
    reason = name_issue(p.name)  # the points' names (NAME-M8) would hide a '..'
    issues = [] if reason is None else [("name", reason)]
    machs = p.machs
    if not isinstance(machs, tuple) or not machs:
        return [("flight.machs", f"must be a non-empty list of Mach numbers, got {machs!r}")]
    n = len(machs)
    good = True
    for i, m in enumerate(machs):
        if not _number(m):
            issues.append((f"flight.machs[{i}]", f"must be a number, got {m!r}"))
            good = False
        elif not MACH_RANGE[0] <= m <= MACH_RANGE[1]:
            issues.append((f"flight.machs[{i}]", f"must be in [{MACH_RANGE[0]:g}, "
                                                 f"{MACH_RANGE[1]:g}] (the model's range), got {m:g}"))
            good = False
    if good and len(set(float(m) for m in machs)) != n:
        issues.append(("flight.machs", "lists a Mach number twice"))
    weights = p.weights
    if not isinstance(weights, tuple) or len(weights) != n:
        issues.append(("flight.weights", f"needs one weight per Mach number ({n}), got "
                                         f"{weights!r}"))
    else:
        bad = [i for i, w in enumerate(weights) if not (_number(w) and w >= 0)]
        issues += [(f"flight.weights[{i}]", f"must be a number >= 0, got {weights[i]!r}")
                   for i in bad]
        if not bad and sum(weights) <= 0:
            issues.append(("flight.weights", "at least one weight must be positive"))
    if not callable(p.objective) and not isinstance(p.objective, str):
        issues.append((f"objective.{p.sense}", f"must be an output name, module:function or a "
                                              f"callable, got {p.objective!r}"))
    if not p.shared_variables and not p.point_variables:
        issues.append(("shared_variables", "at least one shared or point variable is needed"))
    if p.aggregate not in ("mean", "worst"):
        issues.append(("objective.aggregate", f"must be 'mean' or 'worst', got {p.aggregate!r}"))
    shared_names = {v.name for v in p.shared_variables}
    for v in p.point_variables:
        if v.name in shared_names:
            issues.append((f"point_variables.{v.name}", "is also a shared variable; choose one"))
        if isinstance(v.initial, tuple) and len(v.initial) != n:
            good = False
            issues.append((f"point_variables.{v.name}.initial",
                           f"needs one value per Mach number ({n}) or a single number"))
    for v in p.shared_variables:
        if isinstance(v.initial, tuple):
            good = False
            issues.append((f"shared_variables.{v.name}.initial",
                           "must be a single number (one geometry for every point)"))
    for c in p.constraints:
        for key in ("lower", "upper"):
            value = getattr(c, key)
            if isinstance(value, tuple) and len(value) != n:
                good = False
                issues.append((f"constraints.{c.name}.{key}",
                               f"needs one value per Mach number ({n}) or a single number"))
    if not good:  # the per-point problems cannot be formed
        return issues
    seen = list(issues)
    for i in range(n):
        try:
            p.point_problem(i)
        except ProblemError as error:
            for _, path, message in error.issues:
                item = _point_issue(p, i, path, message)
                if item not in seen:
                    seen.append(item)
    return seen


def _point_issue(p, i, path, message):
    """A single-point problem's issue, renamed to the multi-point schema's key path."""
    shared = {v.name for v in p.shared_variables}
    if path.startswith("design_variables."):
        name = path.split(".")[1]
        section = "shared_variables" if name in shared else "point_variables"
        path = section + path[len("design_variables"):]
        if path.endswith(".initial") and section == "point_variables":
            v = next(v for v in p.point_variables if v.name == name)
            if isinstance(v.initial, tuple):
                path = f"{path}[{i}]"
    elif path.startswith("constraints.") and path.count(".") == 2:
        name, key = path.split(".")[1:]
        c = next((c for c in p.constraints if c.name == name), None)
        if c is not None and isinstance(getattr(c, key, None), tuple):
            path = f"{path}[{i}]"
    elif path == "flight.mach":
        path = f"flight.machs[{i}]"
    return path, message


def with_default_constraints(constraints) -> tuple:
    """``constraints`` plus the default choking limits they do not state."""
    named = {c.name for c in constraints}
    return tuple(constraints) + tuple(Bound(n, lower=v) for n, v in DEFAULT_CONSTRAINTS.items()
                                      if n not in named)


def fixed_design(fixed: dict, variable_names) -> dict:
    """Every design input not optimised: its stated fixed value, else the thesis' base case."""
    return {k: float(fixed.get(k, BASE_CASE[k])) for k in DESIGN if k not in variable_names}


def resolve_callable(reference: str) -> Callable:
    """``"package.module:function"`` -> the function (raises ValueError with the reason)."""
    module_name, _, attribute = reference.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as error:
        raise ValueError(f"cannot import module {module_name!r} ({error})") from None
    function = getattr(module, attribute, None)
    if not callable(function):
        raise ValueError(f"module {module_name!r} has no function {attribute!r}")
    return function


def _is_reference(name) -> bool:
    return isinstance(name, str) and ":" in name


def _number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def name_issue(name):
    """Why ``name`` cannot name an output folder (results/NAME), or None: letters, digits,
    '.', '_' and '-', and not a path (``.``, ``..``)."""
    if not isinstance(name, str) or not NAME.fullmatch(name) or set(name) == {"."}:
        return ("must be letters, digits, '.', '_' or '-' and not a path such as '..' (it "
                f"names the output folder), got {name!r}")
    return None


def _check_problem(p: Problem) -> list:
    """Semantic checks shared by code-built and file-loaded problems: (path, message)."""
    issues = []
    reason = name_issue(p.name)
    if reason is not None:
        issues.append(("name", reason))
    reason = range_issue("mach", p.mach)
    if reason is not None:
        issues.append(("flight.mach", reason + (" (the model's range)" if "outside" in reason
                                                else "")))
    if p.enthalpy not in ("thesis", "thermally_perfect"):
        issues.append(("physics.enthalpy",
                       f"must be 'thesis' or 'thermally_perfect', got {p.enthalpy!r}"))
    else:
        issues += _physics_issues(p)
    if p.sense not in ("maximize", "minimize"):
        issues.append(("objective", f"must say 'maximize' or 'minimize', got {p.sense!r}"))
    issues += _name_issues(p.objective, f"objective.{p.sense}")
    if not p.design_variables:
        issues.append(("design_variables", "at least one design variable is needed"))
    seen = set()
    for v in p.design_variables:
        path = f"design_variables.{v.name}"
        if v.name not in DESIGN:
            issues.append((path, f"unknown design input; choose from {', '.join(DESIGN)}"))
            continue
        if v.name in seen:
            issues.append((path, "listed twice"))
        seen.add(v.name)
        issues += _check_variable(v, path)
        if v.name in p.fixed:
            issues.append((path, f"is also fixed (fixed.{v.name}); choose one"))
    for name, value in p.fixed.items():
        path = f"fixed.{name}"
        if name not in DESIGN:
            issues.append((path, f"unknown design input; choose from {', '.join(DESIGN)}"))
        elif not _number(value):
            issues.append((path, f"must be a number, got {value!r}"))
        else:
            issues += _check_range(name, value, path)
    for c in p.constraints:
        path = f"constraints.{c.name}"
        issues += _name_issues(c.name, path)
        if c.name in PATH_CONSTRAINTS:
            wrong = "lower" if c.name.startswith("max_") else "upper"
            if getattr(c, wrong) is not None:
                issues.append((f"{path}.{wrong}", f"{c.name} bounds every station's value "
                                                  f"from {'above' if wrong == 'lower' else 'below'}; "
                                                  f"a {wrong} bound does not apply"))
        if c.lower is None and c.upper is None:
            issues.append((path, "needs a lower or an upper bound"))
        for key in ("lower", "upper"):
            value = getattr(c, key)
            if value is not None and not _number(value):
                issues.append((f"{path}.{key}", f"must be a number, got {value!r}"))
        if _number(c.lower) and _number(c.upper) and c.lower > c.upper:
            issues.append((path, f"lower {c.lower:g} exceeds upper {c.upper:g}"))
    if not (isinstance(p.max_iter, int) and not isinstance(p.max_iter, bool) and p.max_iter > 0):
        issues.append(("solver.max_iter", f"must be a positive integer, got {p.max_iter!r}"))
    if not (_number(p.tolerance) and p.tolerance > 0):
        issues.append(("solver.tolerance", f"must be a positive number, got {p.tolerance!r}"))
    return issues


MAX_STEPS = 2000
"""Largest RK4 step count of a march a problem may ask for (``physics.*_steps``): ten times
the thesis' 200, five times the 400-step march the real-physics study checks its step
counts against (docs/real-physics.md); more buys no accuracy and only memory and time."""


def _config_issue(error, physics) -> tuple:
    field = getattr(error, "field", None) or str(error).split(" ")[0]
    return (f"physics.{field}" if field in physics else "physics", str(error))


def _physics_issues(p: Problem) -> list:
    """The physics options must make an EngineConfig: every bad one is reported at once (an
    option an error names is left out and the rest tried again, so an option that needs
    another is checked with it); step counts are capped at :data:`MAX_STEPS`."""
    unknown = [k for k in p.physics if k not in PHYSICS or k == "enthalpy"]
    if unknown:
        return [(f"physics.{k}", f"unknown key; allowed: {', '.join(sorted(PHYSICS))}")
                for k in unknown]
    issues = [(f"physics.{k}", f"must be at most {MAX_STEPS} (the step-count cap), got {v!r}")
              for k, v in p.physics.items()
              if k.endswith("_steps") and _number(v) and v > MAX_STEPS]
    capped = {path for path, _ in issues}
    options = {k: v for k, v in p.physics.items() if f"physics.{k}" not in capped}
    while True:  # each bad option once: its error names it, and it is left out to find the next
        try:
            config = EngineConfig(enthalpy=p.enthalpy, **options)
            break
        except (ValueError, TypeError) as error:
            issues.append(_config_issue(error, p.physics))
            field = getattr(error, "field", None)
            if field not in options:
                break
            del options[field]
    if issues:
        return issues
    return _model_issues(p, config)


def _model_issues(p: Problem, config: EngineConfig) -> list:
    """What the models need of the design: the seeded plasma a positive seed fraction (its
    electrons come from the seed) and no conductivity to choose; an output computed only
    with a configuration constant (``magnet_mass``) that constant."""
    issues = []
    variables = {v.name: v for v in p.design_variables}
    if isinstance(config.conductivity_model, SeededConductivity):
        seed = variables.get("seed_mass_fraction")
        if seed is not None:
            if _number(seed.lower) and not seed.lower > 0:
                issues.append(("design_variables.seed_mass_fraction.lower",
                               "must be positive with conductivity_model 'seeded' (the "
                               "plasma's electrons come from the seed)"))
        elif not fixed_design(p.fixed, variables)["seed_mass_fraction"] > 0:
            issues.append(("physics.conductivity_model",
                           "'seeded' needs seed_mass_fraction > 0: make it a design variable "
                           "with a positive lower bound or give fixed.seed_mass_fraction"))
        for name in ignored_inputs(config):
            if name in variables:
                issues.append((f"design_variables.{name}", "is not used by conductivity_model "
                               "'seeded' (sigma comes from the plasma); remove it"))
    named = [(f"objective.{p.sense}", p.objective)]
    named += [(f"constraints.{c.name}", c.name) for c in p.constraints]
    for path, name in named:
        needs = OUTPUT_REGISTRY[name].needs if name in OUTPUT_REGISTRY else ""
        if needs and getattr(config, needs) is None:
            issues.append((path, f"{name} needs physics.{needs} (no default)"))
    return issues


def _check_range(name, value, path) -> list:
    reason = range_issue(name, value)
    return [] if reason is None else [(path, reason.replace("outside the range",
                                                             "outside the physical range"))]


def _name_issues(name, path) -> list:
    """An objective or constraint must be a known output or an importable module:function."""
    if _is_reference(name):
        try:
            resolve_callable(name)
        except ValueError as error:
            return [(path, str(error))]
        return []
    if name not in OUTPUTS:
        return [(path, f"unknown output {name!r}; choose one of {', '.join(OUTPUTS)} "
                       "or module:function")]
    return []


def _check_variable(v: DesignVariable, path) -> list:
    issues = []
    for key in ("initial", "lower", "upper"):
        if not _number(getattr(v, key)):
            issues.append((f"{path}.{key}", f"must be a number, got {getattr(v, key)!r}"))
    if v.scale is not None and not (_number(v.scale) and v.scale > 0):
        issues.append((f"{path}.scale", f"must be a positive number, got {v.scale!r}"))
    if issues:
        return issues
    if v.lower > v.upper:
        issues.append((path, f"lower {v.lower:g} exceeds upper {v.upper:g}"))
    elif not v.lower <= v.initial <= v.upper:
        issues.append((f"{path}.initial",
                       f"{v.initial:g} is outside its bounds [{v.lower:g}, {v.upper:g}]"))
    for key in ("lower", "upper"):
        issues += _check_range(v.name, getattr(v, key), f"{path}.{key}")
    return issues


# --- YAML ---------------------------------------------------------------------------

@dataclass(frozen=True)
class _Schema:
    """The keys of one kind of problem file."""

    top_keys: frozenset
    required: tuple
    section_keys: dict
    variable_sections: tuple
    flight_required: str


_COMMON = {"schema_version", "name", "description", "flight", "physics", "fixed", "objective",
           "constraints", "solver"}
_SECTIONS = {"physics": set(PHYSICS), "solver": {"max_iter", "tolerance"}}
SINGLE = _Schema(frozenset(_COMMON | {"design_variables"}),
                 ("schema_version", "name", "flight", "design_variables", "objective"),
                 {"flight": {"mach"}, **_SECTIONS, "objective": {"maximize", "minimize"}},
                 ("design_variables",), "mach")
MULTI = _Schema(frozenset(_COMMON | {"shared_variables", "point_variables"}),
                ("schema_version", "name", "flight", "objective"),
                {"flight": {"machs", "weights"}, **_SECTIONS,
                 "objective": {"maximize", "minimize", "aggregate"}},
                ("shared_variables", "point_variables"), "machs")
VARIABLE_KEYS = {"initial", "lower", "upper", "scale"}
BOUND_KEYS = {"lower", "upper"}
MAX_NODES = 100_000
"""A problem file of more YAML nodes than this is refused (no design needs a thousandth)."""


class _Loader(yaml.SafeLoader):
    """YAML 1.1 with YAML 1.2's floats (``1.0e5`` is a number, as users write it), without
    aliases (``*name`` can expand a few lines into gigabytes) and with a node budget."""

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            mark = self.peek_event().start_mark
            raise yaml.MarkedYAMLError(None, None, "aliases (*name) are not accepted in "
                                                   "mhdscram files; write the value out", mark)
        self._nodes = getattr(self, "_nodes", 0) + 1
        if self._nodes > MAX_NODES:
            raise yaml.MarkedYAMLError(None, None, f"more than {MAX_NODES} values; not a "
                                                   "design file", self.peek_event().start_mark)
        return super().compose_node(parent, index)


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)$"),
    list("-+0123456789."))


def _lines(node, path, lines, duplicates):
    """Record the line of every key path of a YAML node tree, and every key given twice."""
    lines.setdefault(path, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        for key_node, value_node in node.value:
            sub = f"{path}.{key_node.value}" if path else str(key_node.value)
            if sub in lines and isinstance(key_node, yaml.ScalarNode):
                duplicates.append((lines[sub], key_node.start_mark.line + 1, sub))
                continue  # its keys would only repeat the report
            lines[sub] = key_node.start_mark.line + 1
            _lines(value_node, sub, lines, duplicates)
    elif isinstance(node, yaml.SequenceNode):
        for i, n in enumerate(node.value):
            _lines(n, f"{path}[{i}]", lines, duplicates)


def parse(text: str, source: str = "<problem>") -> tuple[dict, dict]:
    """YAML text -> (data, line of each key path); any YAML error, alias or key given twice
    becomes ProblemError."""
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
        data = loader.construct_document(node) if node is not None else None
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        line = mark.line + 1 if mark is not None else None
        raise ProblemError([(line, "(file)", f"not valid YAML: {getattr(error, 'problem', error)}")],
                           source) from None
    except TypeError as error:  # e.g. a list used as a mapping key
        raise ProblemError([(None, "(file)", f"not a valid problem: {error}")], source) from None
    finally:
        loader.dispose()
    if node is None:
        raise ProblemError([(1, "(file)", "the file is empty")], source)
    lines: dict = {}
    duplicates: list = []
    _lines(node, "", lines, duplicates)
    if duplicates:
        raise ProblemError([(second, path, f"given twice (lines {first} and {second}); "
                                           "keep one") for first, second, path in duplicates],
                           source)
    return data, lines


def set_value(data: dict, assignment: str) -> dict:
    """Apply ``key.path=value`` (the value read as YAML) to a copy of ``data``."""
    key, sep, raw = assignment.partition("=")
    if not sep or not key:
        raise ProblemError([(None, assignment, "expected key.path=value")], "--set")
    try:
        value = yaml.load(raw, Loader=_Loader)  # noqa: S506 (a SafeLoader subclass)
    except yaml.YAMLError:
        raise ProblemError([(None, key, f"value {raw!r} is not valid YAML")], "--set") from None
    return set_data(data, key, value)


def set_data(data: dict, key: str, value) -> dict:
    """A copy of ``data`` with the dotted ``key`` set to ``value``."""
    if not isinstance(data, dict):
        raise ProblemError([(None, key, "the file is not a mapping of keys")], "--set")
    out = _deep_copy(data)
    node = out
    parts = key.split(".")
    for part in parts[:-1]:
        node = node.setdefault(part, {})
        if not isinstance(node, dict):
            raise ProblemError([(None, key, f"{part} is not a mapping")], "--set")
    node[parts[-1]] = value
    return out


def _deep_copy(data):
    if isinstance(data, dict):
        return {k: _deep_copy(v) for k, v in data.items()}
    if isinstance(data, list):
        return [_deep_copy(v) for v in data]
    return data


def header_issues(data, top_keys, required, section_keys) -> list | None:
    """Checks every mhdscram YAML file shares: a mapping, known top-level keys, required
    keys, the schema version, string name/description, known keys in each section.
    Returns the (path, message) issues, or None when ``data`` is not even a mapping."""
    if not isinstance(data, dict):
        return None
    issues = [(k, f"unknown key; allowed: {', '.join(sorted(top_keys))}")
              for k in data if k not in top_keys]
    issues += [(k, "is required") for k in required if k not in data]
    if "schema_version" in data and data["schema_version"] != SCHEMA_VERSION:
        issues.append(("schema_version", f"must be {SCHEMA_VERSION}, got "
                                         f"{data['schema_version']!r}"))
    for key in ("name", "description"):
        if key in data and not isinstance(data[key], str):
            issues.append((key, f"must be a string, got {data[key]!r}"))
    for section, allowed in section_keys.items():
        if section not in data:
            continue
        if not isinstance(data[section], dict):
            issues.append((section, "must be a mapping"))
            continue
        issues += [(f"{section}.{k}", f"unknown key; allowed: {', '.join(sorted(allowed))}")
                   for k in data[section] if k not in allowed]
    return issues


def schema_of(data) -> _Schema:
    """A file listing ``flight.machs`` is a multi-point problem, any other a single-point one."""
    flight = data.get("flight") if isinstance(data, dict) else None
    return MULTI if isinstance(flight, dict) and "machs" in flight else SINGLE


def _structure_issues(data, schema: _Schema) -> list:
    """Unknown keys, missing keys and wrong types of the raw data: (path, message)."""
    issues = header_issues(data, schema.top_keys, schema.required, schema.section_keys)
    if issues is None:
        return [("(file)", "a design problem is a mapping of keys")]
    flight = data.get("flight")
    if isinstance(flight, dict):
        if schema.flight_required not in flight:
            issues.append((f"flight.{schema.flight_required}", "is required"))
        if schema is MULTI:
            issues += [(f"flight.{key}", f"must be a list, got {flight[key]!r}")
                       for key in ("machs", "weights")
                       if key in flight and not isinstance(flight[key], list)]
    objective = data.get("objective")
    if isinstance(objective, dict) and len([k for k in objective
                                            if k in ("maximize", "minimize")]) != 1:
        issues.append(("objective", "needs exactly one of maximize: or minimize:"))
    for section in schema.variable_sections + ("constraints",):
        allowed = BOUND_KEYS if section == "constraints" else VARIABLE_KEYS
        entries = data.get(section, {})
        if entries is None:
            entries = {}
        if not isinstance(entries, dict):
            issues.append((section, "must be a mapping of names"))
            continue
        for name, spec in entries.items():
            if section != "constraints" and name not in DESIGN:
                issues.append((f"{section}.{name}",
                               f"unknown design input; choose from {', '.join(DESIGN)}"))
                continue
            if not isinstance(spec, dict):
                issues.append((f"{section}.{name}",
                               f"must be a mapping with {' / '.join(sorted(allowed))}"))
                continue
            issues += [(f"{section}.{name}.{k}",
                        f"unknown key; allowed: {', '.join(sorted(allowed))}")
                       for k in spec if k not in allowed]
            if section != "constraints":
                issues += [(f"{section}.{name}.{k}", "is required")
                           for k in ("initial", "lower", "upper") if k not in spec]
            if section == "shared_variables" and isinstance(spec.get("initial"), list):
                issues.append((f"{section}.{name}.initial",
                               "must be a single number (one geometry for every point)"))
    if "fixed" in data and not isinstance(data["fixed"], dict):
        issues.append(("fixed", "must be a mapping of design inputs to values"))
    return issues


def _variables(entries, default=()):
    if entries is None:
        return default
    return tuple(DesignVariable(n, _as_tuple(s["initial"]), s["lower"], s["upper"], s.get("scale"))
                 for n, s in entries.items())


def _from_data(data: dict):
    """A validated Problem or MultiPointProblem from the raw data (raises ProblemError)."""
    objective = data["objective"] or {}
    sense = "maximize" if "maximize" in objective else "minimize"
    physics = data.get("physics") or {}
    solver = data.get("solver") or {}
    common = dict(name=data["name"], description=data.get("description", ""),
                  objective=objective[sense], sense=sense, fixed=dict(data.get("fixed") or {}),
                  constraints=tuple(Bound(n, _as_tuple(s.get("lower")), _as_tuple(s.get("upper")))
                                    for n, s in (data.get("constraints") or {}).items()),
                  enthalpy=physics.get("enthalpy", "thesis"),
                  physics={k: v for k, v in physics.items() if k != "enthalpy"},
                  tolerance=solver.get("tolerance", 1e-6))
    if schema_of(data) is SINGLE:
        return Problem(mach=data["flight"]["mach"], max_iter=solver.get("max_iter", 200),
                       design_variables=_variables(data["design_variables"] or {}), **common)
    flight = data["flight"]
    return MultiPointProblem(
        machs=tuple(flight["machs"]), weights=tuple(flight.get("weights") or ()),
        shared_variables=_variables(data.get("shared_variables"), DEFAULT_SHARED),
        point_variables=_variables(data.get("point_variables"), DEFAULT_POINT),
        aggregate=objective.get("aggregate", "mean"), max_iter=solver.get("max_iter", 300),
        **common)


def line_for(path, lines):
    """The line of a key path, or of its nearest parent that has one."""
    while path:
        if path in lines:
            return lines[path]
        path = path.rpartition(".")[0] if "." in path else path.rpartition("[")[0]
    return None


def from_data(data, lines=None, source: str = "<problem>", overrides=()):
    """Override (``key.path=value``) and validate parsed data; a Problem or a
    MultiPointProblem (the file's ``flight`` says which); raises ProblemError.

    Every problem found is reported, sorted by line; those on values set with
    ``--set`` carry no line.
    """
    lines = lines or {}
    overridden = set()
    for assignment in overrides:
        data = set_value(data, assignment)
        overridden.add(assignment.partition("=")[0])
    issues = _structure_issues(data, schema_of(data))
    problem = None
    try:
        problem = _from_data(data)
    except ProblemError as error:
        issues += [(path, message) for _, path, message in error.issues]
    except (KeyError, TypeError, AttributeError, ValueError):
        pass  # the structure issues above already say what is missing or mistyped
    if problem is not None and not issues:
        return problem
    unique = list(dict.fromkeys(issues))
    located = [(None if any(path.startswith(o) for o in overridden) else line_for(path, lines),
                path, message) for path, message in unique]
    raise ProblemError(sorted(located, key=lambda i: (i[0] is None, i[0] or 0)), source)


def from_text(text: str, source: str = "<problem>", overrides=()):
    """Parse, override and validate a problem of either kind; raises ProblemError."""
    data, lines = parse(text, source)
    return from_data(data, lines, source, overrides)


def _expect(problem, kind, source):
    if not isinstance(problem, kind):
        other = "a single-point" if kind is MultiPointProblem else "a multi-point"
        raise ProblemError([(None, "flight", f"is {other} problem here; "
                             f"{'list flight.machs' if kind is MultiPointProblem else 'give flight.mach'}")],
                           source)
    return problem


def problem_from_text(text: str, source: str = "<problem>", overrides=()) -> Problem:
    """A single-point problem from YAML text (:func:`from_text`)."""
    return _expect(from_text(text, source, overrides), Problem, source)


def multipoint_from_text(text: str, source: str = "<multipoint>", overrides=()
                         ) -> MultiPointProblem:
    """A multi-point problem from YAML text (:func:`from_text`)."""
    return _expect(from_text(text, source, overrides), MultiPointProblem, source)


def read_text(path) -> str:
    """A file's UTF-8 text; an unreadable or non-UTF-8 file is a ProblemError."""
    path = Path(path)
    try:
        return path.read_text(encoding="utf-8")
    except OSError as error:
        raise ProblemError([(None, "(file)", f"cannot read: {error.strerror}")], str(path)) from None
    except UnicodeDecodeError:
        raise ProblemError([(None, "(file)", "is not UTF-8 text")], str(path)) from None


def load(path, overrides=()):
    """Read a design problem of either kind from a YAML file (docs/yaml-schema.md)."""
    return from_text(read_text(path), str(path), overrides)


def load_problem(path, overrides=()) -> Problem:
    """Read a single-point design problem from a YAML file (docs/yaml-schema.md)."""
    return _expect(load(path, overrides), Problem, str(path))


def load_multipoint(path, overrides=()) -> MultiPointProblem:
    """Read a multi-point design problem from YAML (docs/multipoint-and-fronts.md)."""
    return _expect(load(path, overrides), MultiPointProblem, str(path))
