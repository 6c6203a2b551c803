"""Sweeps: many evaluations or optimisations over a grid (or a list) of inputs.

A :class:`Sweep` names a ``mode`` (``"evaluate"``: :func:`mhdscram.evaluate` at
every point; ``"optimise"``: :func:`mhdscram.optimise` of a design problem at
every point), a ``base`` (evaluate's keyword arguments, or a design problem),
the swept ``parameters`` (name -> values) and how they ``combine`` (``"grid"``:
every combination, the first parameter varying slowest; ``"paired"``: the
i-th values together). :func:`run_sweep` computes every point and writes a tidy
``points.csv`` (one row per point) and ``points.json`` to an output folder.

- A point the model cannot represent (:class:`~mhdscram.errors.ModelLimitError`,
  :class:`~mhdscram.errors.InputError`) or an optimisation that does not
  converge is a row with ``status = "failed"`` and its ``reason``; the sweep
  goes on.
- Every finished point is appended at once to ``points.jsonl`` in the output
  folder, keyed by its inputs (and the base): run the same sweep again after an
  interrupt and only the missing points are computed. The final files of an
  interrupted and resumed run are identical to those of an uninterrupted one.
- ``jobs > 1`` spreads the points over local processes; ``scheduler =
  "tcp://HOST:PORT"`` over a Dask cluster (``pip install mhdscram[distributed]``).
  Results do not depend on either: evaluations are independent, and an
  optimisation sweep's warm-start chains (each point started from the optimum
  of the previous point of its chain) are fixed by the sweep, not by the workers:
  in a grid, a chain is a line along the last parameter; in a paired sweep, a
  block of ``chunk_size`` consecutive points.

Sweep files are YAML (``schema_version: 1``), validated with every problem
reported as ``file:line: key.path: message`` (see docs/studies.md).
"""

from __future__ import annotations

import csv
import functools
import hashlib
import inspect
import io
import itertools
import json
import math
import os
import signal
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping

import numpy as np

from ..analysis import MODEL_SLOTS, SCALARS, evaluate, ignored_inputs, physics_options
from ..config import EngineConfig
from ..gas.equilibrium import SEEDS
from ..design.core import solve_sweep
from ..design.problem import (Problem, ProblemError, from_data, header_issues, line_for,
                              load_problem, name_issue, parse, read_text, set_data)
from ..errors import MhdscramError
from ..output import csv_number, json_text, write_text
from ..registry import BASE_CASE, DESIGN

SCHEMA_VERSION = 1
MODES = ("evaluate", "optimise")
COMBINE = ("grid", "paired")
ENTHALPIES = ("thesis", "thermally_perfect")
TOP_KEYS = {"schema_version", "name", "description", "mode", "base", "parameters", "combine",
            "chunk_size", "warm_start"}
REQUIRED = ("schema_version", "name", "mode", "base", "parameters")
RANGE_KEYS = {"start", "stop", "num"}

NUMERIC_INPUTS = ("mach",) + DESIGN
FLAG_INPUTS = ("mhd", "choke_rule")
MODEL_CHOICES = {"enthalpy": ENTHALPIES, **{slot: tuple(models)
                                           for slot, models in MODEL_SLOTS.items()},
                 "seed": SEEDS}
"""The physics options an evaluation sweep may set, with their choices (the registries')."""
EVALUATE_INPUTS = NUMERIC_INPUTS + FLAG_INPUTS + tuple(MODEL_CHOICES)
"""Names an evaluation sweep may set in ``base`` or sweep: evaluate's keywords and the
physics options (``enthalpy``, ``chemistry``, ``conductivity_model``, ``electrodes``,
``seed``)."""


@functools.lru_cache(maxsize=1)
def _evaluate_defaults() -> dict:
    """evaluate's defaults and the thesis' models (read once: a sweep asks for every point;
    the dict is only read)."""
    signature = inspect.signature(evaluate)
    return {**BASE_CASE, **{name: signature.parameters[name].default for name in FLAG_INPUTS},
            **{name: choices[0] for name, choices in MODEL_CHOICES.items()}}


MAX_POINTS = 100_000
"""Most points a sweep may have (docs/studies.md, "Sizes, folders and interrupts"); a grid's
size is counted from its parameters' lengths, before any point is formed."""
SCHEDULER_TIMEOUT = 10.0
"""Seconds to wait for a Dask scheduler to answer before the sweep says it is unreachable."""

DEFAULT_CHUNK = 8
"""Points per warm-start chain of a paired optimisation sweep (a grid's chain is a line)."""


# --- the sweep ------------------------------------------------------------------------

def _is_number(value) -> bool:
    return (isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)
            and math.isfinite(float(value)))


def _clean(value):
    """numpy scalars -> Python scalars; floats rounded to 12 significant digits (ranges)."""
    if isinstance(value, (np.bool_, bool)):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(f"{float(value):.12g}")
    return value


def expand_values(spec, path: str = "parameters") -> tuple[list, list]:
    """A parameter's values: a list, or ``{start, stop, num}`` (inclusive, evenly spaced).

    Returns (values, issues) with issues as (path, message).
    """
    if isinstance(spec, Mapping):
        issues = [(f"{path}.{k}", f"unknown key; allowed: {', '.join(sorted(RANGE_KEYS))}")
                  for k in spec if k not in RANGE_KEYS]
        issues += [(f"{path}.{k}", "is required") for k in sorted(RANGE_KEYS) if k not in spec]
        for key in ("start", "stop"):
            if key in spec and not _is_number(spec[key]):
                issues.append((f"{path}.{key}", f"must be a number, got {spec[key]!r}"))
        num = spec.get("num")
        if "num" in spec and not (isinstance(num, (int, np.integer)) and not isinstance(num, bool)
                                  and 1 <= num <= MAX_POINTS):
            issues.append((f"{path}.num", f"must be an integer from 1 to {MAX_POINTS} (the "
                                          f"sweep-size cap), got {num!r}"))
        if issues:
            return [], issues
        values = np.linspace(float(spec["start"]), float(spec["stop"]), int(num))
        return [_clean(v) for v in values], []
    if isinstance(spec, (str, bytes)) or not hasattr(spec, "__iter__"):
        return [], [(path, f"must be a list of values or {{start, stop, num}}, got {spec!r}")]
    values = [_clean(v) for v in spec]
    if not values:
        return [], [(path, "needs at least one value")]
    return values, []


@dataclass(frozen=True)
class Sweep:
    """A study of many points (see the module docstring and docs/studies.md).

    Parameters
    ----------
    name : the study's name (the default output folder's name)
    mode : ``"evaluate"`` or ``"optimise"``
    base : for ``"evaluate"``, keyword arguments of :func:`mhdscram.evaluate` (``mach``,
        ``magnetic_field``, ..., ``mhd``, ``choke_rule``) plus ``enthalpy``; for
        ``"optimise"``, a :class:`~mhdscram.Problem` or the path of a design-problem file
    parameters : name -> values (a list, or ``{"start", "stop", "num"}``); for
        ``"evaluate"`` the names are evaluate's keywords, for ``"optimise"`` dotted
        keys of the problem file (``flight.mach``, ``fixed.conductivity``,
        ``constraints.electric_power.lower``, ...)
    combine : ``"grid"`` (every combination; the first parameter varies slowest) or
        ``"paired"`` (the i-th values together; equal lengths)
    chunk_size : points per warm-start chain of a paired optimisation sweep
    warm_start : start each optimisation from the previous point's optimum in its chain
    """

    name: str
    mode: str
    base: object
    parameters: Mapping
    combine: str = "grid"
    description: str = ""
    chunk_size: int = DEFAULT_CHUNK
    warm_start: bool = True

    def __post_init__(self):
        values, issues = {}, []
        if isinstance(self.parameters, Mapping):
            for name, spec in self.parameters.items():
                vals, more = expand_values(spec, f"parameters.{name}")
                values[name] = tuple(vals)
                issues += more
        object.__setattr__(self, "parameters", values if isinstance(self.parameters, Mapping)
                           else self.parameters)
        if self.mode == "evaluate" and isinstance(self.base, Mapping):
            object.__setattr__(self, "base", {k: _clean(v) for k, v in self.base.items()})
        issues += _check_sweep(self)
        if issues:
            raise ProblemError([(None, path, message) for path, message in issues], "<sweep>")

    # --- points ---
    @property
    def size(self) -> int:
        """How many points (counted, not formed: a grid's the product of its lengths)."""
        lengths = [len(v) for v in self.parameters.values()]
        if not lengths:
            return 0
        return min(lengths) if self.combine == "paired" else math.prod(lengths)

    def iter_points(self):
        """The swept inputs of every point, in order (name -> value), one at a time."""
        names = list(self.parameters)
        if self.combine == "paired":
            combos = zip(*(self.parameters[n] for n in names))
        else:
            combos = itertools.product(*(self.parameters[n] for n in names))
        return (dict(zip(names, combo)) for combo in combos)

    def points(self) -> list[dict]:
        """The swept inputs of every point, in order (name -> value)."""
        return list(self.iter_points())

    def chains(self) -> list[list[int]]:
        """Warm-start chains of point indices (independent of how the points are run)."""
        n = self.size
        if self.combine == "grid":
            length = len(self.parameters[list(self.parameters)[-1]])
        else:
            length = max(1, int(self.chunk_size))
        return [list(range(i, min(i + length, n))) for i in range(0, n, length)]

    # --- evaluate ---
    def evaluate_inputs(self, point: dict) -> dict:
        """Every keyword of one evaluation: defaults, then ``base``, then the point."""
        return {**_evaluate_defaults(), **self.base, **point}

    # --- optimise ---
    def base_problem(self) -> Problem:
        if isinstance(self.base, Problem):
            return self.base
        return load_problem(self.base)

    def problem_data(self) -> dict:
        """The base problem as plain data (what every point's keys are set in)."""
        return self.base_problem().to_dict()

    def problem(self, point: dict, data: dict | None = None) -> Problem:
        """The design problem of one point: the base with the point's keys set."""
        return point_problem(self.problem_data() if data is None else data, point,
                             f"{self.name} (base problem)")

    def columns(self) -> tuple:
        """The CSV columns, the same for every row (failed rows leave outputs empty)."""
        if self.mode == "evaluate":
            return (("point",) + EVALUATE_INPUTS + tuple(SCALARS)
                    + ("generator_angle_deg_used", "combustor_angle_deg_used", "status", "reason"))
        return (("point",) + tuple(self.parameters) + ("mach",)
                + tuple(f"design.{k}" for k in DESIGN)
                + ("objective_name", "objective", "objective_exact", "success", "solver_status",
                   "iterations") + tuple(f"engine.{s}" for s in SCALARS) + ("status", "reason"))

    def fingerprint(self) -> str:
        """What every point's result depends on besides its own inputs."""
        if self.mode == "evaluate":
            base = {}
        else:
            base = {"problem": self.problem_data(), "warm_start": self.warm_start,
                    "base": str(self.base) if not isinstance(self.base, Problem) else None}
        return hashlib.sha1(json.dumps({"mode": self.mode, "base": base}, sort_keys=True,
                                       default=str).encode()).hexdigest()[:16]


def point_problem(data: dict, point: dict, source: str = "<sweep>") -> Problem:
    """The base problem's data with each dotted key of ``point`` set, validated."""
    for key, value in point.items():
        data = set_data(data, key, value)
    return from_data(data, source=source)


def _check_sweep(s: Sweep) -> list:
    """Semantic checks of a sweep: (path, message)."""
    issues = []
    reason = name_issue(s.name)
    if reason is not None:
        issues.append(("name", reason))
    if s.mode not in MODES:
        issues.append(("mode", f"must be one of {', '.join(MODES)}, got {s.mode!r}"))
    if s.combine not in COMBINE:
        issues.append(("combine", f"must be one of {', '.join(COMBINE)}, got {s.combine!r}"))
    if not (isinstance(s.chunk_size, int) and not isinstance(s.chunk_size, bool)
            and s.chunk_size >= 1):
        issues.append(("chunk_size", f"must be a positive integer, got {s.chunk_size!r}"))
    if not isinstance(s.warm_start, bool):
        issues.append(("warm_start", f"must be true or false, got {s.warm_start!r}"))
    if not isinstance(s.parameters, Mapping):
        return issues + [("parameters", "must be a mapping of names to values")]
    if not s.parameters:
        issues.append(("parameters", "at least one parameter is needed"))
    elif s.size > MAX_POINTS:
        issues.append(("parameters", f"make {s.size:,} points; a sweep may have at most "
                                     f"{MAX_POINTS:,} (split it into several sweeps)"))
        return issues
    if s.combine == "paired" and s.parameters:
        lengths = {n: len(v) for n, v in s.parameters.items()}
        first = next(iter(lengths))
        for name, n in lengths.items():
            if n != lengths[first] and n:
                issues.append((f"parameters.{name}",
                               f"has {n} values but {first} has {lengths[first]}; paired "
                               "parameters need equal lengths"))
    if s.mode == "evaluate":
        issues += _check_evaluate(s)
    elif s.mode == "optimise":
        issues += _check_optimise(s)
    return issues


def _check_value(name, value, path) -> list:
    if name in NUMERIC_INPUTS:
        return [] if _is_number(value) else [(path, f"must be a number, got {value!r}")]
    if name in FLAG_INPUTS:
        return [] if isinstance(value, bool) else [(path, f"must be true or false, got {value!r}")]
    if value not in MODEL_CHOICES[name]:
        return [(path, f"must be one of {', '.join(MODEL_CHOICES[name])}, got {value!r}")]
    return []


def _check_evaluate(s: Sweep) -> list:
    issues = []
    allowed = ", ".join(EVALUATE_INPUTS)
    if not isinstance(s.base, Mapping):
        return [("base", "must be a mapping of evaluate's inputs (mach, magnetic_field, ...)")]
    for name, value in s.base.items():
        if name not in EVALUATE_INPUTS:
            issues.append((f"base.{name}", f"unknown input; allowed: {allowed}"))
        else:
            issues += _check_value(name, value, f"base.{name}")
    for name, values in s.parameters.items():
        if name not in EVALUATE_INPUTS:
            issues.append((f"parameters.{name}", f"unknown input; allowed: {allowed}"))
            continue
        for i, value in enumerate(values):
            issues += _check_value(name, value, f"parameters.{name}[{i}]")
    if "mach" not in s.base and "mach" not in s.parameters:
        issues.append(("base.mach", "is required (in base or in parameters)"))
    return issues


def _check_optimise(s: Sweep) -> list:
    """Every point's problem must be valid: each value alone, then each combination."""
    if not isinstance(s.base, (Problem, str, os.PathLike)):
        return [("base", "must be the path of a design-problem file (or a Problem)")]
    try:
        data = s.problem_data()
    except ProblemError as error:
        return [("base", f"the design problem is invalid: {line}") for line in error.lines()]
    issues = []
    for name, values in s.parameters.items():
        if not isinstance(name, str) or not name or name.startswith(".") or name.endswith("."):
            issues.append((f"parameters.{name}", "must be a dotted key of the problem file"))
            continue
        for i, value in enumerate(values):
            if isinstance(value, (list, dict)):
                issues.append((f"parameters.{name}[{i}]", f"must be a single value, got {value!r}"))
                continue
            try:
                point_problem(data, {name: value}, "base")
            except ProblemError as error:
                for _, path, message in error.issues:
                    where = "" if path == name else f"{path}: "
                    issues.append((f"parameters.{name}[{i}]", f"{where}{message}"))
    if issues:
        return issues
    for index, point in enumerate(s.iter_points()):
        try:
            point_problem(data, point, "base")
        except ProblemError as error:
            for _, path, message in error.issues:
                issues.append(("parameters", f"point {index} ({_describe(point)}): {path}: "
                                             f"{message}"))
    return issues


def _describe(point: dict) -> str:
    return ", ".join(f"{k}={v}" for k, v in point.items())


# --- YAML -----------------------------------------------------------------------------

def _structure_issues(data) -> list:
    issues = header_issues(data, TOP_KEYS, REQUIRED, {})
    if issues is None:
        return [("(file)", "a sweep is a mapping of keys")]
    if "parameters" in data and not isinstance(data["parameters"], dict):
        issues.append(("parameters", "must be a mapping of names to lists or {start, stop, num}"))
    if data.get("mode") == "evaluate" and "base" in data and not isinstance(data["base"], dict):
        issues.append(("base", "must be a mapping of evaluate's inputs (mach, magnetic_field, ...)"))
    if data.get("mode") == "optimise" and "base" in data and not isinstance(data["base"], str):
        issues.append(("base", "must be the path of a design-problem file "
                               "(relative to this file)"))
    return issues


def sweep_from_text(text: str, source: str = "<sweep>", directory: Path | None = None) -> Sweep:
    """Parse and validate a sweep; raises ProblemError (``file:line: key.path: message``)."""
    data, lines = parse(text, source)
    issues = _structure_issues(data)
    blocking = [i for i in issues if not i[1].startswith("unknown key")
                and i[0] != "schema_version"]
    if not blocking:
        base = data["base"]
        if data["mode"] == "optimise":
            path = Path(base)
            if not path.is_absolute() and directory is not None:
                path = directory / path
            base = str(path)
            if not path.is_file():
                issues.append(("base", f"no design-problem file {base}"))
                blocking = True
        if not blocking:
            try:
                sweep = Sweep(name=data["name"], mode=data["mode"], base=base,
                              parameters=data["parameters"], combine=data.get("combine", "grid"),
                              description=data.get("description", ""),
                              chunk_size=data.get("chunk_size", DEFAULT_CHUNK),
                              warm_start=data.get("warm_start", True))
            except ProblemError as error:
                issues += [(path, message) for _, path, message in error.issues]
        if not issues:
            return sweep
    located = [(line_for(path, lines), path, message) for path, message in issues]
    located.sort(key=lambda issue: (issue[0] is None, issue[0] or 0))
    raise ProblemError(located, source)


def load_sweep(path) -> Sweep:
    """Read a sweep from a YAML file (see docs/studies.md); raises ProblemError."""
    path = Path(path)
    return sweep_from_text(read_text(path), str(path), path.parent)


# --- computing points -----------------------------------------------------------------

def _number_or_none(value):
    if value is None:
        return None
    value = float(value)
    return value if math.isfinite(value) else None


def _reason(error: BaseException) -> str:
    text = str(error).strip().splitlines()
    text = text[0] if text else ""
    if isinstance(error, MhdscramError):
        return text
    return f"{type(error).__name__}: {text}"


def _evaluate_row(inputs: dict) -> dict:
    """One evaluation's row: its inputs (empty where the models ignore one: the seeded
    plasma's ``conductivity``, the seed element without it), its outputs."""
    kwargs = {k: v for k, v in inputs.items() if k not in MODEL_CHOICES}
    row = dict(inputs)
    try:
        config = EngineConfig(**{k: inputs[k] for k in MODEL_CHOICES})
        used = physics_options(config)
        row.update({name: None for name in ignored_inputs(config)})
        row.update({name: None for name in MODEL_CHOICES if name not in used})
        result = evaluate(config=config, **kwargs)
    except Exception as error:  # noqa: BLE001 -- a failed point is data, never a stop
        row.update({k: None for k in SCALARS})
        row.update(generator_angle_deg_used=None, combustor_angle_deg_used=None,
                   status="failed", reason=_reason(error))
        return row
    row.update({k: _number_or_none(getattr(result, k)) for k in SCALARS})
    row.update(generator_angle_deg_used=float(result.generator_angle_deg),
               combustor_angle_deg_used=float(result.combustor_angle_deg),
               status="ok", reason="")
    return row


EMPTY_OPTIMUM = {"mach": None, **{f"design.{k}": None for k in DESIGN}, "objective_name": None,
                 "objective": None, "objective_exact": None, "success": None,
                 "solver_status": None, "iterations": None,
                 **{f"engine.{s}": None for s in SCALARS}}


def _optimum_row(point: dict, result) -> dict:
    """A sweep row of one solve: the point, the design, the objective, the exact engine."""
    engine = result.engine
    row = {**point, "mach": float(result.machs[0]),
           **{f"design.{k}": float(result.design[k]) for k in DESIGN},
           "objective_name": result.objective_name,
           "objective": _number_or_none(result.objective),
           "objective_exact": _number_or_none(result.objective_exact),
           "success": bool(result.success), "solver_status": result.status,
           "iterations": int(result.iterations),
           **{f"engine.{s}": (_number_or_none(getattr(engine, s)) if engine is not None
                              else None) for s in SCALARS}}
    if not result.success:
        row.update(status="failed", reason=f"IPOPT did not converge ({result.status})")
    elif engine is None:
        row.update(status="failed", reason=f"the exact model rejects the optimum: "
                                           f"{result.exact_error}")
    elif result.violated:
        row.update(status="failed", reason="infeasible in the exact model: "
                                           + ", ".join(result.violated))
    else:
        row.update(status="ok", reason="")
    return row


def _optimise_segment(task: dict, segment: list, start: dict | None):
    """Solve consecutive unfinished points of a chain, each warm-started from the last."""
    problems = (point_problem(task["base"], point, f"{task['name']} (base problem)")
                for _, point in segment)
    results = solve_sweep(problems, start=start, warm_start=task["warm_start"])
    done = 0
    try:
        for (index, point), result in zip(segment, results):
            done += 1
            yield index, _optimum_row(point, result)
    except Exception as error:  # noqa: BLE001 -- a failed point is data, never a stop
        for index, point in segment[done:]:
            yield index, {**point, **EMPTY_OPTIMUM, "status": "failed",
                          "reason": _reason(error)}


def _iter_task(task: dict):
    """Compute a task's unfinished points in order; yields (index, row)."""
    if task["mode"] == "evaluate":
        for index, inputs, done in task["points"]:
            if done is None:
                yield index, _evaluate_row(inputs)
        return
    start, segment = None, []
    for index, point, done in task["points"] + [(None, None, {"status": "end"})]:
        if done is None:
            segment.append((index, point))
            continue
        for entry in _optimise_segment(task, segment, start):
            yield entry
            start = _warm_start(task, entry[1], start)
        segment = []
        start = _warm_start(task, done, start)


def _warm_start(task: dict, row: dict, start):
    """The next solve's start: this row's design if it solved (and warm starts are on)."""
    if task["warm_start"] and row["status"] == "ok":
        return {k: row[f"design.{k}"] for k in DESIGN}
    return start


def _run_task(task: dict) -> list:
    """A worker's whole task (ProcessPoolExecutor and Dask run this)."""
    return list(_iter_task(task))


# --- the journal ----------------------------------------------------------------------

JOURNAL = "points.jsonl"


def _key(sweep: Sweep, fingerprint: str, point: dict, before: list) -> str:
    """What a point's result depends on: every input of an evaluation; for an
    optimisation the base problem, the point and, warm-started, every point before it in
    its chain (its start is their optimum's)."""
    if sweep.mode == "evaluate":
        return json.dumps({"inputs": sweep.evaluate_inputs(point)}, sort_keys=True)
    data = {"fingerprint": fingerprint, "inputs": point}
    if sweep.warm_start:
        data["after"] = before
    return json.dumps(data, sort_keys=True)


def finished_points(output_dir) -> int:
    """How many points the journal in ``output_dir`` holds."""
    return len(_read_journal(Path(output_dir) / JOURNAL))


def _read_journal(path: Path) -> dict:
    finished = {}
    if not path.exists():
        return finished
    with path.open() as handle:
        for line in handle:
            try:
                entry = json.loads(line)
                finished[entry["key"]] = entry["row"]
            except (ValueError, KeyError, TypeError):
                continue  # a line cut short by an interrupt
    return finished


# --- running --------------------------------------------------------------------------

@dataclass(frozen=True)
class SweepResult:
    """The points of a finished sweep and where they were written.

    ``rows`` (one dict per point, in order; the CSV's columns), ``columns``,
    ``computed`` (points computed by this run) and ``reused`` (taken from the journal
    of an earlier run), ``elapsed`` [s].
    """

    sweep: Sweep
    output_dir: Path
    columns: tuple
    rows: tuple = field(repr=False)
    computed: int = 0
    reused: int = 0
    elapsed: float = 0.0

    @property
    def csv_path(self) -> Path:
        return self.output_dir / "points.csv"

    @property
    def json_path(self) -> Path:
        return self.output_dir / "points.json"

    @property
    def failed(self) -> list:
        return [r for r in self.rows if r["status"] != "ok"]

    def select(self, **criteria) -> list:
        """Rows whose columns equal the given values (floats compared to 1e-9 relative)."""
        def match(row):
            for key, value in criteria.items():
                got = row.get(key)
                if _is_number(value) and _is_number(got):
                    if not math.isclose(float(got), float(value), rel_tol=1e-9, abs_tol=1e-12):
                        return False
                elif got != value:
                    return False
            return True
        return [r for r in self.rows if match(r)]

    def column(self, name: str, rows=None) -> np.ndarray:
        """A column as floats (NaN where empty) over ``rows`` (default: every row)."""
        rows = self.rows if rows is None else rows
        return np.array([np.nan if r.get(name) is None else float(r[name]) for r in rows])


def _progress(total: int, initial: int, name: str, enabled: bool):
    if not enabled:
        return None
    try:
        from tqdm.auto import tqdm
    except ImportError:
        return None
    return tqdm(total=total, initial=initial, desc=name, unit="point", dynamic_ncols=True,
                file=sys.stderr)


def _tasks(sweep: Sweep, points: list, keys: list, finished: dict, jobs: int) -> list:
    """Work packages: (index, inputs, finished row or None) lists, each run in order."""
    if sweep.mode == "optimise":
        data = sweep.problem_data()
        tasks = []
        for chain in sweep.chains():
            entries = [(i, points[i], finished.get(keys[i])) for i in chain]
            if any(done is None for _, _, done in entries):
                tasks.append({"mode": "optimise", "name": sweep.name, "base": data,
                              "warm_start": sweep.warm_start, "points": entries})
        return tasks
    todo = [i for i in range(len(points)) if keys[i] not in finished]
    # Group by flight Mach number (one engine function each) so a worker builds few.
    todo.sort(key=lambda i: (float(sweep.evaluate_inputs(points[i])["mach"]), i))
    size = max(1, min(32, math.ceil(len(todo) / max(1, 4 * jobs)))) if jobs > 1 else max(1, len(todo))
    return [{"mode": "evaluate",
             "points": [(i, sweep.evaluate_inputs(points[i]), None) for i in todo[k:k + size]]}
            for k in range(0, len(todo), size)]


def _ignore_interrupts() -> None:
    """Workers leave Ctrl-C to the main process, which stops them (:func:`_stop`)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def process_pool(jobs: int):
    """A pool of ``jobs`` fresh worker processes (spawned: each builds its own CasADi
    functions, and nothing of this process's threads is inherited). The workers ignore
    SIGINT: an interrupt reaches the main process, which terminates them."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    return ProcessPoolExecutor(max_workers=jobs, mp_context=multiprocessing.get_context("spawn"),
                               initializer=_ignore_interrupts)


def _stop(pool) -> None:
    """Terminate a pool's workers at once (a running solve is not waited for; its point is
    not in the journal, so a resumed sweep computes it again)."""
    for process in list((getattr(pool, "_processes", None) or {}).values()):
        process.terminate()
    pool.shutdown(wait=True, cancel_futures=True)


def _dask_client(scheduler):
    try:
        import distributed
    except ImportError:
        raise MhdscramError("running a sweep on a Dask cluster needs Dask's distributed "
                            "scheduler: pip install mhdscram[distributed]") from None
    if hasattr(scheduler, "submit"):
        return distributed, scheduler, False
    try:
        return distributed, distributed.Client(scheduler, timeout=SCHEDULER_TIMEOUT), True
    except (OSError, ValueError, TypeError) as error:
        raise MhdscramError(f"cannot reach the Dask scheduler at {scheduler}: "
                            f"{str(error).strip() or type(error).__name__}") from None


def run_sweep(sweep: Sweep, output_dir, *, jobs: int = 1, scheduler=None, progress: bool = True,
              on_point: Callable[[int, dict], None] | None = None,
              executor=None) -> SweepResult:
    """Compute every point of ``sweep`` and write ``points.csv`` and ``points.json``.

    Parameters
    ----------
    sweep : the study (:func:`load_sweep` or built in code)
    output_dir : folder for ``points.csv``, ``points.json`` and the journal ``points.jsonl``
        (finished points; an interrupted sweep run again resumes from it)
    jobs : local worker processes (1: in this process)
    scheduler : a Dask scheduler address ``"tcp://HOST:PORT"`` (or a ``distributed.Client``);
        overrides ``jobs``
    progress : show a tqdm progress bar (points done, rate, time left) when tqdm is installed
    on_point : called as ``on_point(index, row)`` after each point is recorded (a hook
        for custom progress; an exception it raises, such as KeyboardInterrupt, stops the
        sweep with every recorded point kept)
    executor : a ``concurrent.futures`` executor to run the points on instead of a new
        pool of ``jobs`` processes (it is not shut down: several sweeps can share one
        pool, whose workers keep their built CasADi functions)

    Returns a :class:`SweepResult`. A KeyboardInterrupt stops the sweep and is re-raised;
    the points finished so far stay in the journal.
    """
    if not isinstance(sweep, Sweep):
        raise TypeError(f"run_sweep needs a Sweep, got {type(sweep).__name__}")
    if not (isinstance(jobs, int) and jobs >= 1):
        raise MhdscramError(f"jobs must be a positive integer, got {jobs!r}")
    started = time.perf_counter()
    out = Path(output_dir)
    out.mkdir(parents=True, exist_ok=True)
    points = sweep.points()
    before = {}
    for chain in sweep.chains():
        for position, i in enumerate(chain):
            before[i] = [points[j] for j in chain[:position]]
    fingerprint = sweep.fingerprint()
    keys = [_key(sweep, fingerprint, p, before[i]) for i, p in enumerate(points)]
    journal = out / JOURNAL
    finished = _read_journal(journal)
    reused = sum(1 for k in keys if k in finished)
    bar = _progress(len(points), reused, sweep.name, progress)
    computed = 0

    def record(handle, index, row):
        nonlocal computed
        key = keys[index]
        if key not in finished:
            handle.write(json_text({"key": key, "row": row}, indent=None) + "\n")
            handle.flush()
            finished[key] = row
            computed += 1
        if bar is not None:
            bar.update(1)
        if on_point is not None:
            on_point(index, row)

    if executor is not None:
        workers = max(2, int(getattr(executor, "_max_workers", 2)))
    elif scheduler is not None:
        workers = 8  # a cluster's size is unknown here: enough tasks to spread
    else:
        workers = jobs
    tasks = _tasks(sweep, points, keys, finished, workers)
    try:
        with journal.open("a") as handle:
            if scheduler is not None:
                distributed, client, own = _dask_client(scheduler)
                futures = [client.submit(_run_task, t, pure=False) for t in tasks]
                try:
                    for future in distributed.as_completed(futures):
                        for index, row in future.result():
                            record(handle, index, row)
                finally:
                    client.cancel(futures)
                    if own:
                        client.close()
            elif executor is not None or (jobs > 1 and len(tasks) > 1):
                from concurrent.futures import as_completed

                pool = executor if executor is not None else process_pool(jobs)
                futures = [pool.submit(_run_task, t) for t in tasks]
                try:
                    for future in as_completed(futures):
                        for index, row in future.result():
                            record(handle, index, row)
                except BaseException:
                    if executor is None:
                        _stop(pool)
                    raise
                finally:
                    for future in futures:
                        future.cancel()
                    if executor is None:
                        pool.shutdown(wait=True, cancel_futures=True)
            else:
                for task in tasks:
                    for index, row in _iter_task(task):
                        record(handle, index, row)
    finally:
        if bar is not None:
            bar.close()
    ordered = []
    for i, key in enumerate(keys):
        row = dict(finished[key])
        row["point"] = i
        ordered.append(row)
    columns = sweep.columns()
    _write(out, sweep, columns, ordered)
    return SweepResult(sweep=sweep, output_dir=out, columns=columns, rows=tuple(ordered),
                       computed=computed, reused=reused, elapsed=time.perf_counter() - started)


def _csv_text(value) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return csv_number(value)
    return str(value)


def _write(out: Path, sweep: Sweep, columns: tuple, rows: list) -> None:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(columns)
    for row in rows:
        writer.writerow([_csv_text(row.get(c)) for c in columns])
    write_text(out / "points.csv", buffer.getvalue())
    base = (sweep.base if sweep.mode == "evaluate"
            else sweep.base_problem().to_dict())
    data = {"schema_version": SCHEMA_VERSION, "name": sweep.name, "mode": sweep.mode,
            "description": sweep.description, "combine": sweep.combine, "base": base,
            "parameters": {k: list(v) for k, v in sweep.parameters.items()},
            "columns": list(columns),
            "points": [{c: row.get(c) for c in columns} for row in rows]}
    write_text(out / "points.json", json_text(data, indent=1) + "\n")


__all__ = ["Sweep", "SweepResult", "expand_values", "finished_points", "load_sweep",
           "point_problem", "process_pool", "run_sweep", "sweep_from_text"]
