"""The ``mhdscram`` command line: ``main(argv) -> exit code``.

Each sub-command is a function ``(args) -> int``. Errors the user can act on
(:class:`~mhdscram.errors.MhdscramError`, a usage error) are printed as one line on
stderr with exit code 1, never as a traceback. Exit codes: 0 done; 1 bad input;
2 not converged or infeasible (the result is still written); 130 interrupted (Ctrl-C),
143 terminated (SIGTERM). Only this module prints, claims output folders
(:mod:`mhdscram.output`) and chooses exit codes.

Run as a program (``mhdscram``, ``python -m mhdscram``), the command runs in a child
process its parent supervises, so that an interrupt is taken within about a second
wherever the work is (a C compile, where ``system()`` ignores SIGINT, a cache load, an
IPOPT iteration, a figure): the command stops by itself where it can (KeyboardInterrupt),
else the parent stops it and every process below it, removes its temporary files, prints
one line and exits 130. No result is renamed into place after the signal; the folder keeps
the files it had before.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

from . import __version__, interrupts, output
from .analysis import MODEL_SLOTS, evaluate, ignored_inputs, physics_options
from .flow.atmosphere import flight_condition
from .components.inlet import inlet
from .config import EngineConfig
from .errors import InputError, MhdscramError
from .gas.equilibrium import SEEDS
from .report import STATION_COLUMNS, engine_summary, table, validation_report
from .flow.state import FlowState
from .gas.thermo import PerfectGas, ThermoOptions, air
from .registry import BASE_CASE, INPUTS, MACH_RANGE, range_issue

GAS_MODELS = ("thesis", "thermally-perfect", "calorically-perfect")
EXIT_CODES = ("exit codes: 0 done; 1 bad input (one line per problem); 2 not converged or "
              "infeasible (the result is still written); 130 interrupted (Ctrl-C: nothing "
              "half-written, the folder's earlier files kept); 141 output pipe closed")
SCHEDULER = re.compile(r"[a-z][a-z0-9+.-]*://[^\s/:]+(:[0-9]{1,5})?/?")
"""A Dask scheduler address, ``tcp://HOST:PORT``."""


def _dashed(text: str) -> str:
    """``thermally_perfect`` and ``thermally-perfect`` alike."""
    return text.replace("_", "-")


class _Parser(argparse.ArgumentParser):
    """argparse whose usage errors exit 1, like every other input error (2 means 'not
    converged or infeasible')."""

    def error(self, message):
        self.print_usage(sys.stderr)
        self.exit(1, f"{self.prog}: error: {message}\n")


def output_folder(path, default, command: str | None = None, name: str | None = None,
                  force: bool = False) -> Path:
    """The output folder, created and checked writable before any work (MhdscramError);
    given the ``command`` and the problem's ``name``, claimed for them
    (:func:`mhdscram.output.claim`: locked, and refused if it holds other results unless
    ``force``)."""
    out = Path(path) if path else Path(default)
    if out.exists() and not out.is_dir():
        raise MhdscramError(f"output folder {out} is an existing file")
    try:
        out.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=out):
            pass
        if command is not None:
            output.claim(out, command, name, force)
            interrupts.claimed(out)
    except OSError as error:
        raise MhdscramError(f"cannot write to the output folder {out}: "
                            f"{error.strerror or error}") from None
    return out


def result_data(result, config: EngineConfig) -> dict:
    """result.json's data: the solve (``DesignResult.to_dict``), ``physics`` (every physics
    option, :func:`~mhdscram.analysis.physics_options`) and the designs without the inputs
    the models ignore."""
    data = result.to_dict()
    data["physics"] = physics_options(config)
    ignored = ignored_inputs(config)
    for design in [data.get("design")] + [p["design"] for p in data["points"]]:
        for name in ignored if design is not None else ():
            design.pop(name, None)
    return data


def write_result(result, out: Path, config: EngineConfig | None = None) -> list:
    """``result.json``, ``points.csv`` (one row per operating point) and a profile figure
    per point (``profile.png``, or ``profile_M8.png`` ... for a schedule), each written
    whole (a temporary file renamed). If the folder cannot be written any more, the result
    goes to a temporary file, and failing that to stdout: a solve is never lost. Returns
    the files written."""
    from .plots import profile_figure, save

    config = EngineConfig() if config is None else config
    data = output.json_text(result_data(result, config))
    try:
        written = [output.write_text(out / "result.json", data)]
        written.append(output.write_text(out / "points.csv", _points_csv(result, config)))
        for p in result.points:
            if p.engine is not None:
                name = "profile.png" if len(result.points) == 1 else f"profile_M{p.mach:g}.png"
                save(profile_figure(p.engine, f"{result.problem}: M{p.mach:g} (exact model)"),
                     out / name)
                written.append(out / name)
        return written
    except OSError as error:
        print(f"mhdscram: cannot write to {out} ({error.strerror or error})", file=sys.stderr)
        try:
            handle, spare = tempfile.mkstemp(prefix=f"{result.problem}-", suffix=".json")
            with os.fdopen(handle, "w") as stream:
                stream.write(data)
            print(f"mhdscram: the result went to {spare} instead", file=sys.stderr)
            return [Path(spare)]
        except OSError:
            print(data)
            return []


def _points_csv(result, config: EngineConfig) -> str:
    """One row per operating point: the design (without the inputs the models ignore),
    the objective, the engine's Isp, thrust and power, and every physics option."""
    ignored = ignored_inputs(config)
    names = [n for n in result.designs[0] if n not in ignored]
    physics = physics_options(config)
    lines = [",".join(["mach", "weight", *names, "objective", "objective_exact", "isp",
                       "thrust", "electric_power", "exact_error", *physics])]
    for p in result.points:
        e = p.engine
        cells = [p.mach, p.weight, *[p.design[n] for n in names], p.objective,
                 p.objective_exact, e.isp if e else None, e.thrust if e else None,
                 e.electric_power if e else None]
        lines.append(",".join("" if c is None else output.csv_number(c) for c in cells)
                     + "," + json.dumps(p.exact_error or "") + "," + ",".join(
                         output.csv_number(v) if isinstance(v, float) else str(v)
                         for v in physics.values()))
    return "\n".join(lines) + "\n"


def solve_exit_code(result, command: str) -> int:
    """0, or 2 with one line saying why: not converged, infeasible in the exact model."""
    if not result.success:
        why = (f"infeasible (violated: {', '.join(result.violated)}) and IPOPT stopped without "
               f"a solution ({result.status})" if result.violated else
               f"IPOPT stopped without a solution ({result.status})")
        print(f"mhdscram {command}: {why}; the best point found is in result.json",
              file=sys.stderr)
        return 2
    if result.violated:
        print(f"mhdscram {command}: infeasible in the exact model: "
              f"{', '.join(result.violated)}", file=sys.stderr)
        return 2
    return 0


def _gas(name: str):
    if name == "calorically-perfect":
        return PerfectGas(air().R, 1.4)
    return air(ThermoOptions(enthalpy=name.replace("-", "_")))


def _station(state: FlowState, **extra) -> dict:
    return {**state.summary(), **extra}


def cmd_inlet(args) -> int:
    """Freestream and both post-shock stations of the two-shock inlet (section 4.2)."""

    reason = range_issue("mach", args.mach)
    if reason is not None:
        raise InputError("mach", reason)
    flight = flight_condition(args.mach, _gas(args.gas))
    result = inlet(flight)
    stations = {
        "freestream": _station(result.freestream),
        "inlet_shock1": _station(result.shock1, shock_angle_deg=math.degrees(result.beta1)),
        "inlet_exit": _station(result.exit, shock_angle_deg=math.degrees(result.beta2)),
    }
    summary = {
        "mach": args.mach, "gas": args.gas, "altitude": float(flight.altitude),
        "cowl_height": float(result.cowl_height), "capture_area": float(result.capture_area),
        "air_mass_flow": float(result.mass_flow), "inlet_force": float(result.force),
    }
    if args.json:
        print(output.json_text({"summary": summary, "stations": stations}))
        return 0
    print(f"Two-shock inlet at M0 = {args.mach:g}, {args.gas} gas, "
          f"altitude {summary['altitude']:.0f} m (q0 = 1 atm)")
    columns = STATION_COLUMNS + (("shock_angle_deg", "beta [deg]", "{:.3f}"),)
    print(table(stations.items(), columns))
    print(f"cowl height {summary['cowl_height']:.5f} m, capture area "
          f"{summary['capture_area']:.5f} m2, air mass flow {summary['air_mass_flow']:.3f} kg/s, "
          f"inlet force {summary['inlet_force']:.1f} N")
    return 0


def cmd_evaluate(args) -> int:
    """Evaluate the whole engine for one design, in any physics: the flags' design at
    --mach, or a design file's initial design (its optimum with --design RESULT_JSON) at
    its Mach number(s)."""
    results = [evaluate(mach, **design, mhd=not args.no_mhd, choke_rule=not args.no_choke_rule,
                        config=config) for mach, design, config in _evaluations(args)]
    interrupts.raise_if_interrupted()  # a compile the signal stopped: a stand-in answered
    if args.json:
        data = [r.to_dict() for r in results]
        print(output.json_text(data[0] if len(data) == 1 else data))
    else:
        print("\n\n".join(engine_summary(r) for r in results))
    return 0


class _Default(float):
    """A design flag's default (the thesis' base value), told apart from the same value
    given on the command line (a design file's value then stands)."""


PHYSICS_FLAGS = ("enthalpy", "chemistry", "conductivity_model", "electrodes", "seed")
"""The physics options ``evaluate`` takes as flags (their choices from the registries)."""


def _evaluations(args) -> list:
    """(mach, design, config) of each evaluation: the file's physics, start or a result's
    optimum (one per operating point), then every flag given."""
    flags = {k: getattr(args, k).replace("-", "_") for k in PHYSICS_FLAGS
             if getattr(args, k) is not None}
    given = {k: getattr(args, k) for k in INPUTS if not isinstance(getattr(args, k), _Default)}
    if args.file is None:
        if args.design is not None or args.set:
            raise InputError("--design" if args.design else "--set",
                             "needs the design FILE (mhdscram evaluate FILE ...)")
        if args.mach is None:
            raise InputError("--mach", "is required without a design FILE")
        return [(args.mach, {**BASE_CASE, **given}, EngineConfig(**flags))]
    from .design.problem import MultiPointProblem, load

    problem = load(args.file, args.set)
    points = ([problem.point_problem(i) for i in range(len(problem.machs))]
              if isinstance(problem, MultiPointProblem) else [problem])
    if args.mach is not None:
        if len(points) > 1:
            raise InputError("--mach", f"{args.file} is a schedule; its Mach numbers are "
                             "evaluated, each at its own design")
        points = [replace(points[0], mach=args.mach)]
    optima = _optima(args.design, problem.name) if args.design else None
    cases = []
    for point in points:
        design = {**point.fixed_design(), **{v.name: float(v.initial)
                                             for v in point.design_variables}}
        if optima is not None:
            design.update(_optimum_at(optima, point.mach, args.design))
        config = EngineConfig(**{"enthalpy": point.enthalpy, **point.physics, **flags})
        cases.append((point.mach, {**design, **given}, config))
    return cases


def _optima(path, name: str) -> list:
    """The points (mach, design) of a result.json written for the problem ``name``."""
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
        points = [(float(p["mach"]), p["design"]) for p in data["points"]]
        problem = data["problem"]
    except OSError as error:
        raise InputError("--design", f"cannot read {path}: {error.strerror}") from None
    except (ValueError, KeyError, TypeError):
        raise InputError("--design", f"{path} is not a result.json of mhdscram optimise") \
            from None
    if problem != name:
        raise InputError("--design", f"{path} is the result of problem {problem!r}, not of "
                         f"{name!r}")
    return points


def _optimum_at(optima: list, mach: float, path) -> dict:
    """The optimum's design inputs at flight Mach ``mach``."""
    for at, design in optima:
        if math.isclose(at, mach, rel_tol=1e-12):
            design = {k: v for k, v in design.items() if k in INPUTS}
            blank = [k for k, v in design.items() if not isinstance(v, (int, float))]
            if blank:  # null: the solve ended at a point that is not a number
                raise InputError("--design", f"{path}'s optimum at M{mach:g} has no value "
                                 f"of {blank[0]}")
            return {k: float(v) for k, v in design.items()}
    raise InputError("--design", f"{path} has no optimum at M{mach:g}")


def cmd_validate(args) -> int:
    """Recompute the thesis' validation tables 4.3-4.13 and the section 5 results."""
    from .studies.validation import TABLES

    names = [args.table] if args.table else list(TABLES)
    unknown = [n for n in names if n not in TABLES]
    if unknown:
        raise MhdscramError(f"unknown table {unknown[0]!r}; choose from {', '.join(TABLES)}")
    tables = [TABLES[n]() for n in names]
    failed = [t.name for t in tables if not t.ok]
    if args.json:
        print(output.json_text([_table_data(t) for t in tables]))
        return 1 if failed else 0
    print(validation_report(tables))
    print(f"\n{len(tables) - len(failed)} passed, {len(failed)} failed"
          + (f": tables {', '.join(failed)}" if failed else ""))
    return 1 if failed else 0


def _table_data(t) -> dict:
    """A validation table as data: each cell's thesis value, ours, error and allowance."""
    return {"name": t.name, "title": t.title, "note": t.note, "ok": t.ok, "rows": [
        {"label": r.label, "ok": r.ok, "cells": [
            {"column": c.column, "thesis": c.thesis, "ours": c.ours, "error": c.error,
             "allowed": c.allowed, "absolute": c.absolute, "ok": c.ok} for c in r.cells]}
        for r in t.rows]}


BUILTIN_PROBLEM = "thesis_base_case.yaml"
"""``mhdscram optimise`` with no FILE: the package copy of designs/thesis_base_case.yaml."""


def _problem(args):
    from importlib import resources

    from .design.problem import from_text, load

    if args.file is None:
        text = resources.files("mhdscram").joinpath("data", BUILTIN_PROBLEM).read_text()
        return from_text(text, f"(built-in) {BUILTIN_PROBLEM}", args.set)
    return load(args.file, args.set)


def cmd_check(args) -> int:
    """Validate a design problem file (and call its Python objective and constraints once
    on the thesis' base case); report every problem as file:line: key.path: message."""
    from .design.core import as_points, check_callables

    from .design.problem import ProblemError, line_for, parse, read_text

    problem = _problem(args)
    try:
        check_callables(problem, str(args.file or BUILTIN_PROBLEM))
    except ProblemError as error:
        lines = parse(read_text(args.file), str(args.file))[1] if args.file else {}
        raise ProblemError([(line_for(path, lines), path, message)
                            for _, path, message in error.issues], error.source) from None
    points = as_points(problem)
    print(f"{args.file or BUILTIN_PROBLEM}: ok ({problem.name}: {problem.sense} "
          f"{points.objective} over {', '.join(points.variable_names)} at M "
          f"{', '.join(f'{m:g}' for m in points.machs)})")
    return 0


def cmd_optimise(args) -> int:
    """Optimise a design problem, one Mach number or a schedule (default: the thesis base
    case), and write result.json, points.csv and the profile figures."""
    from .design.multipoint import MultiPointProblem, optimise_multipoint
    from .design.optimisation import optimise
    from .report import design_summary

    problem = _problem(args)
    out = output_folder(args.output, Path("results") / problem.name, "optimise", problem.name,
                        args.force)
    several = isinstance(problem, MultiPointProblem)
    machs = problem.machs if several else (problem.mach,)
    print(f"optimising {problem.name} at M {', '.join(f'{m:g}' for m in machs)} (a problem's "
          "first solve on this machine compiles its functions, with a progress bar)...",
          flush=True)
    result = optimise_multipoint(problem) if several else optimise(problem)
    interrupts.raise_if_interrupted()
    config = problem.config()
    written = write_result(result, out, config)
    print(design_summary(result, physics_options(config)))
    if written:
        print("\nwrote " + ", ".join(str(w) for w in written))
    return solve_exit_code(result, args.command)


def cmd_sweep(args) -> int:
    """Run a sweep file (evaluations or optimisations); CSV and JSON, resumable, parallel."""
    from concurrent.futures.process import BrokenProcessPool

    from .studies.sweep import JOURNAL, load_sweep, run_sweep

    sweep = load_sweep(args.file)
    if args.jobs < 1:
        raise MhdscramError(f"--jobs must be at least 1, got {args.jobs}")
    if args.scheduler is not None and not SCHEDULER.fullmatch(args.scheduler):
        raise InputError("--scheduler", f"{args.scheduler!r} is not a scheduler address "
                         "such as tcp://HOST:PORT")
    out = output_folder(args.output, Path("results") / sweep.name, "sweep", sweep.name,
                        args.force)
    try:
        result = run_sweep(sweep, out, jobs=args.jobs, scheduler=args.scheduler,
                           progress=sys.stderr.isatty())
    except BrokenProcessPool:
        print(f"mhdscram sweep: a worker process died; {_kept(out)}", file=sys.stderr)
        return 1
    except OSError as error:
        print(f"mhdscram sweep: cannot write to {out} ({error.strerror or error}); the points "
              f"finished before are in {out / JOURNAL} if it is still there", file=sys.stderr)
        return 1
    failed = result.failed
    print(f"{sweep.name}: {len(result.rows)} points ({result.computed} computed, "
          f"{len(result.rows) - result.computed} from an earlier run) in {result.elapsed:.1f} s; "
          f"{len(failed)} failed\nwrote {result.csv_path} and {result.json_path}")
    for row in failed[:10]:
        print(f"  point {row['point']}: {row['reason']}", file=sys.stderr)
    if len(failed) > 10:
        print(f"  ... and {len(failed) - 10} more (see the status and reason columns)",
              file=sys.stderr)
    return 2 if failed else 0


def cmd_figures(args) -> int:
    """Reproduce the thesis' figures 5.1-5.14 (and a delivered-power companion set) as PNG."""
    from .studies.figures import make_figures
    from .studies.real_physics import write_study

    if args.jobs < 1:
        raise InputError("--jobs", f"must be at least 1, got {args.jobs}")
    name = "real-physics" if args.real_physics else "thesis-figures"
    out = output_folder(args.output, Path("results") / name, "figures", name, args.force)
    start = time.perf_counter()
    try:
        files = (write_study(out) if args.real_physics
                 else make_figures(out, jobs=args.jobs, progress=sys.stderr.isatty()))
    except OSError as error:
        raise MhdscramError(f"cannot write to {out} ({error.strerror or error})") from None
    print(f"wrote {len(files)} {'files' if args.real_physics else 'figures'} to {out} in "
          f"{time.perf_counter() - start:.1f} s")
    return 0


def cmd_front(args) -> int:
    """Trade-off front of Isp against delivered electric power at one Mach number."""
    from .studies.front import front_problem, trade_off_front

    if args.points < 2:
        raise InputError("--points", f"must be at least 2, got {args.points}")
    problem = front_problem(args.mach)
    out = output_folder(args.output, Path("results") / f"front-m{args.mach:g}", "front",
                        problem.name, args.force)
    print(f"tracing the Isp / electric power front at M{args.mach:g} ({args.points} points; "
          "the first solve on this machine compiles the functions, with a progress bar)...",
          flush=True)
    result = trade_off_front(problem, args.points)
    interrupts.raise_if_interrupted()
    result.write_csv(out / "front.csv")
    result.plot(out / "front.png")
    output.write_text(out / "front.json", output.json_text(result.to_dict()))
    print(f"{'eps [MW]':>10} {'P [MW]':>10} {'Isp [s]':>10} " + " ".join(
        f"{n:>20}" for n in result.variables) + "  solved")
    for p in result.points:
        print(f"{p.epsilon / 1e6:>10.4f} "
              + (f"{p.electric_power / 1e6:>10.4f} {p.isp:>10.2f} " if p.isp is not None
                 else f"{'-':>10} {'-':>10} ")
              + " ".join(f"{p.design[n]:>20.5g}" for n in result.variables) + f"  {p.success}")
    if result.base_case is not None:
        b = result.base_case
        print(f"thesis base case: P = {b['electric_power'] / 1e6:.4f} MW, Isp = {b['isp']:.2f} s; "
              f"the front at that power: {result.isp_at(b['electric_power']):.2f} s")
    print(f"largest power the box allows: {result.max_power / 1e6:.4f} MW")
    print(f"wrote {out / 'front.csv'}, {out / 'front.png'} and {out / 'front.json'}")
    if not result.success:
        print("mhdscram front: some points were not solved (see front.csv)", file=sys.stderr)
        return 2
    return 0


def cmd_gas(args) -> int:
    """Equilibrium composition and seeded-plasma conductivity of hydrogen-air products."""
    from .gas.plasma import plasma_properties

    y = args.seed_mass_fraction
    if y is None:
        y = 0.01 if args.seed else 0.0
    p = plasma_properties(args.temperature, args.pressure, args.seed, y,
                          args.equivalence_ratio, args.equilibrium)
    free = p.electron_density > 0.0  # no seed, or frozen: no electrons, keys are 0
    result = {
        "temperature": float(p.equilibrium.temperature), "pressure": float(args.pressure),
        "mole_fractions": {s: float(x) for s, x in p.equilibrium.mole_fractions.items()},
        "conductivity": float(p.conductivity),
        "hall_parameter_per_tesla": float(p.hall_parameter_per_tesla) if free else 0.0,
        "electron_density": float(p.electron_density),
    }
    if args.json:
        print(output.json_text(result))
        return 0
    seed = f"{100 * y:g} % {args.seed} by mass" if args.seed else "no seed"
    print(f"Hydrogen-air products, equivalence ratio {args.equivalence_ratio:g}, {seed}, "
          + {"tp": "TP equilibrium", "hp": "HP equilibrium from complete products",
             "none": "frozen complete products"}[args.equilibrium])
    print(f"temperature {result['temperature']:.2f} K, pressure {args.pressure:g} Pa")
    print(f"conductivity {result['conductivity']:.4g} S/m, Hall parameter "
          f"{result['hall_parameter_per_tesla']:.4g} per tesla, electron density "
          f"{result['electron_density']:.4g} 1/m^3")
    rows = sorted(result["mole_fractions"].items(), key=lambda item: -item[1])
    print("mole fractions:\n" + "\n".join(f"  {s:<6} {x:.4e}" for s, x in rows))
    return 0


def cmd_cache(args) -> int:
    """Show where the cache of compiled functions is and its size, or clear it."""
    from . import cache

    if args.clear:
        print(f"removed {cache.clear()} entries from {cache.directory()}")
        return 0
    state = "on" if cache.enabled() else f"off ({cache.ENV_SWITCH}=0)"
    print(f"{cache.directory()}: {len(cache.entries())} entries, "
          f"{cache.size() / 2**20:.1f} MB (cache {state}; {cache.ENV_DIR} sets the place)")
    return 0


def first_sentence(doc: str) -> str:
    """The first sentence (or clause before a ``:`` or ``;``) of a docstring, outside
    parentheses and whatever its line breaks: a command's help line."""
    text = " ".join(doc.split())
    depth = 0
    for i, char in enumerate(text):
        depth += {"(": 1, ")": -1}.get(char, 0)
        if depth == 0 and char in ".;:" and text[i + 1:i + 2] in ("", " "):
            return text[:i]
    return text


def _command(sub, name, fn, **kwargs):
    p = sub.add_parser(name, help=first_sentence(fn.__doc__), description=fn.__doc__,
                       epilog=EXIT_CODES, **kwargs)
    p.set_defaults(parser=p)
    return p


def _force(p) -> None:
    p.add_argument("--force", action="store_true",
                   help="write into the output folder even if it holds another problem's or "
                        "another command's results")


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="mhdscram", epilog=EXIT_CODES,
        description="Scramjet with a post-combustor MHD generator (Mundis 2007 model).")
    parser.add_argument("--version", action="version", version=f"mhdscram {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    mach_help = f"flight Mach number M0 ({MACH_RANGE[0]:g} to {MACH_RANGE[1]:g})"

    p = _command(sub, "inlet", cmd_inlet)
    p.add_argument("--mach", type=float, required=True, help=mach_help)
    p.add_argument("--gas", type=_dashed, choices=GAS_MODELS, default="thesis",
                   help="thermodynamics: thesis h = Cp(T) T (default), thermally perfect "
                        "h = integral Cp dT, or calorically perfect gamma = 1.4")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(run=cmd_inlet)

    p = _command(sub, "evaluate", cmd_evaluate)
    p.add_argument("file", nargs="?", default=None,
                   help="YAML design problem: evaluate its physics at its initial design "
                        "(its Mach number, or each of a schedule)")
    p.add_argument("--design", metavar="RESULT_JSON",
                   help="with FILE: evaluate at the optimum of this result.json instead")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="with FILE: override a value, e.g. --set fixed.conductivity=200")
    p.add_argument("--mach", type=float, help=mach_help + "; required without FILE")
    for name, i in INPUTS.items():
        p.add_argument(i.flag, dest=name, type=float, default=_Default(i.base),
                       help=f"{i.meaning} [{i.unit}], {i.range_text()} (default: the file's, "
                            f"else {i.base:g})")
    p.add_argument("--no-mhd", action="store_true", help="switch the generator's field off")
    p.add_argument("--no-choke-rule", action="store_true",
                   help="march the geometry as given (no 0.2 deg choke bumps)")
    p.add_argument("--enthalpy", type=_dashed, choices=("thesis", "thermally-perfect"),
                   help="h = Cp(T) T as in the thesis (the default) or h = integral Cp dT")
    for slot, models in MODEL_SLOTS.items():
        p.add_argument("--" + _dashed(slot), type=_dashed, choices=[_dashed(m) for m in models],
                       help=f"the {slot.removesuffix('_model').replace('_', ' ')} model "
                            f"(default: the file's, else {_dashed(next(iter(models)))}, the "
                            "thesis')")
    p.add_argument("--seed", choices=SEEDS, help="seed element of the seeded plasma (default: "
                                                 "the file's, else K)")
    p.add_argument("--json", action="store_true", help="print JSON instead of tables")
    p.set_defaults(run=cmd_evaluate)

    for name, fn, aliases in (("optimise", cmd_optimise, ["optimize"]),
                              ("multipoint", cmd_optimise, []), ("check", cmd_check, [])):
        p = _command(sub, name, fn, aliases=aliases)
        p.add_argument("file", nargs="?" if name == "optimise" else None, default=None,
                       help="YAML design problem, one Mach number or a schedule (flight.machs)"
                            + (" (default: the built-in thesis base case)"
                               if name == "optimise" else ""))
        p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                       help="override a value, e.g. --set flight.mach=10 (repeatable)")
        if name != "check":
            p.add_argument("-o", "--output", help="output folder (default results/NAME)")
            _force(p)
        p.set_defaults(run=fn)

    p = _command(sub, "sweep", cmd_sweep)
    p.add_argument("file", help="YAML sweep file (docs/studies.md)")
    p.add_argument("-o", "--output", help="output folder (default results/NAME)")
    p.add_argument("--jobs", type=int, default=1, help="local worker processes, >= 1 (default 1)")
    p.add_argument("--scheduler", help="Dask scheduler address tcp://HOST:PORT "
                                       "(pip install mhdscram[distributed])")
    _force(p)
    p.set_defaults(run=cmd_sweep)

    p = _command(sub, "figures", cmd_figures)
    p.add_argument("-o", "--output", help="output folder (default results/thesis-figures)")
    p.add_argument("--jobs", type=int, default=1,
                   help="worker processes running the sweeps and drawing, >= 1 (default 1; "
                        "more pays only on idle cores)")
    p.add_argument("--real-physics", action="store_true",
                   help="instead: the real-physics study of docs/real-physics.md (tables and "
                        "fronts at M8, M12, M16; default folder results/real-physics)")
    _force(p)
    p.set_defaults(run=cmd_figures)

    p = _command(sub, "front", cmd_front)
    p.add_argument("--mach", type=float, required=True, help=mach_help)
    p.add_argument("-n", "--points", type=int, default=9,
                   help="points on the front, >= 2 (default 9)")
    p.add_argument("-o", "--output", help="output folder (default results/front-mM)")
    _force(p)
    p.set_defaults(run=cmd_front)

    p = _command(sub, "gas", cmd_gas)
    p.add_argument("--temperature", type=float, required=True, metavar="T",
                   help="T [K], 1000-4000")
    p.add_argument("--pressure", type=float, required=True, metavar="P",
                   help="P [Pa], 5e3-2e6")
    p.add_argument("--seed", metavar="K|Cs", help="seed element (default: none)")
    p.add_argument("--seed-mass-fraction", type=float, metavar="Y",
                   help="kg of seed element per kg of mixture, 0-0.25 (default 0.01 with "
                        "a seed)")
    p.add_argument("--equivalence-ratio", type=float, default=1.0, metavar="PHI",
                   help="hydrogen-air equivalence ratio, 0.5-1.5 (default 1)")
    p.add_argument("--equilibrium", default="tp", metavar="tp|hp|none",
                   help="tp: equilibrium at (T, P) (default); hp: complete products at "
                        "(T, P) equilibrated at their enthalpy; none: frozen complete products")
    p.add_argument("--json", action="store_true", help="print JSON instead of text")
    p.set_defaults(run=cmd_gas)

    p = _command(sub, "cache", cmd_cache)
    p.add_argument("--clear", action="store_true", help="remove every cached function")
    p.set_defaults(run=cmd_cache)

    p = _command(sub, "validate", cmd_validate)
    p.add_argument("--table", help="one table: 4.3 ... 4.13, or 5 (headline results)")
    p.add_argument("--json", action="store_true", help="print JSON instead of text")
    p.set_defaults(run=cmd_validate)
    return parser


def _kept(out: Path) -> str:
    """What a sweep's folder keeps: its journal's finished points."""
    from .studies.sweep import JOURNAL, finished_points

    done = finished_points(out)
    if not done:
        return "no point was finished"
    return (f"{done} finished point(s) are kept in {out / JOURNAL}; run the same command "
            "again to resume")


def _interrupt_line(command: str, out: Path | None, number: int) -> str:
    """The one line a signal ends ``command`` with (its output folder ``out``)."""
    word = interrupts.SIGNALS[number]
    if out is None:
        return f"mhdscram {command}: {word}"
    if command == "sweep":
        return f"mhdscram {command}: {word}; {_kept(out)}"
    if command == "figures":
        return (f"mhdscram {command}: {word}; {out} keeps every file finished before (run "
                "again to resume the sweeps)")
    return f"mhdscram {command}: {word}; nothing was written, {out} keeps its earlier files"


def main(argv=None) -> int:
    """Run the command line; returns the process exit code. Called without ``argv`` (as
    the program) it runs the command in a supervised child and the calling process ends
    with its exit code (:func:`mhdscram.interrupts.supervise`); with ``argv``, SIGINT
    raises KeyboardInterrupt while it runs (:func:`mhdscram.interrupts.on_signal`)."""
    from .design.problem import ProblemError

    parser = _parser()
    args, extra = parser.parse_known_args(argv)
    if extra:
        getattr(args, "parser", parser).error(f"unrecognized arguments: {' '.join(extra)}")
    program = argv is None

    def line(out, number):
        return _interrupt_line(args.command, out, number)

    try:
        interrupts.start(program, line)  # as the program: from here on in a child
        code = args.run(args)
        interrupts.raise_if_interrupted()
        sys.stdout.flush()
        return code
    except ProblemError as error:  # one line per problem, each starting file:line:
        print("\n".join(error.lines()), file=sys.stderr)
        return 1
    except MhdscramError as error:
        print(f"mhdscram {args.command}: error: {error}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        return interrupts.interrupted(line, program)
    except BrokenPipeError:  # the reader (| head) has gone: no traceback, no more output
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    finally:
        output.release()
        interrupts.finish(program)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
