"""The speed targets of issue 12 in one run: medians, ratios, targets, the "before" column.

Fresh-process figures (``mhdscram optimise`` with an empty and a warm cache, a
worker's warm start, the figures command) run the installed command line in
subprocesses with ``MHDSCRAM_CACHE_DIR`` pointed at a temporary directory, so
the user's cache is neither used nor touched by them. In-process figures use
the user's cache. Prints a table; asserts nothing.

The real-physics rows (issue 23: ``designs/seeded_power_m10.yaml`` optimised in a fresh
process with an empty and a warm cache, ``mhdscram figures --real-physics`` warm, and the
size of the cache all of them leave) use a private cache directory of their own; the
empty-cache figures run take minutes (``--skip-real-physics`` leaves them out,
``--skip-figures`` the real-physics figures too).

Run: ``python benchmarks/bench_speed.py [--repeat N] [--skip-cold] [--skip-figures]
[--skip-real-physics] [--before DIR]``.

"before" is commit 69e8f81 on the project's 2-core machine (the issue's and
benchmarks/bench_evaluate.py's, bench_optimise.py's figures at that commit). On a
shared machine single figures vary by a factor of two with the load; ``--before DIR``
(a tree of an earlier commit, e.g. ``git archive 69e8f81 | tar -x -C DIR``) also times
that tree's warm evaluate and the reference march in alternating subprocesses, so the
two are compared under the same load.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import casadi as ca
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

import reference_march  # noqa: E402

import mhdscram as ms  # noqa: E402
from mhdscram import cache  # noqa: E402
from mhdscram.engine import BASE_CASE, DESIGN, engine_function  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
DESIGN_FILE = ROOT / "designs" / "thesis_base_case.yaml"
REAL_DESIGN_FILE = ROOT / "designs" / "seeded_power_m10.yaml"
BEFORE = {
    "optimise, fresh process, warm cache": "35 s (no cache)",
    "optimise, fresh process, empty cache": "35 s",
    "warm evaluate": "3.40 ms",
    "gradient of total Isp in 3 inputs": "8.3 ms",
    "warm base-case optimisation": "1.1-1.3 s",
    "evaluation sweep, 1000 points serial": "5.5 s",
    "worker warm start (import + first evaluate)": "3.0 s",
    "evaluate at a new Mach number": "120 ms",
    "figures command, warm": "-",
    "real physics: optimise, fresh process, empty cache": "299 s",
    "real physics: optimise, fresh process, warm cache": "6.8-10.5 s",
    "real physics: figures --real-physics, warm": "176 s",
    "real physics: cache size after these rows [MB]": "168 MB",
}
START = {
    "warm evaluate": "4.1-5.1 ms",
    "gradient of total Isp in 3 inputs": "11.5 ms",
    "evaluation sweep, 1000 points serial": "5.9 s",
}
"""The same figures at 080d95a (load ~0.7), before the balance by Aitken's extrapolation."""
TARGETS = {
    "optimise, fresh process, warm cache": 3.0,
    "optimise, fresh process, empty cache": 12.0,
    "warm evaluate": 1.5e-3,
    "gradient of total Isp in 3 inputs": 4e-3,
    "warm base-case optimisation": 0.3,
    "evaluation sweep, 1000 points serial": 3.0,
    "worker warm start (import + first evaluate)": 1.0,
    "evaluate at a new Mach number": 10e-3,
    "figures command, warm": 5.0,
    "real physics: optimise, fresh process, empty cache": 60.0,
    "real physics: optimise, fresh process, warm cache": 3.0,
    "real physics: figures --real-physics, warm": 120.0,
    "real physics: cache size after these rows [MB]": 300.0,
}
"""The real-physics "before" column: the issue's measurements (the cache size: the three
entries the seeded design's optimisation left at e0d02ca, 23.7 + 23.6 + 120.5 MB)."""


def median_time(fn, repeat):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def wall(command, env, cwd):
    """Wall time [s] of a command run in a fresh process."""
    start = time.perf_counter()
    done = subprocess.run(command, env=env, cwd=cwd, capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    if done.returncode not in (0, 2):
        raise RuntimeError(f"{' '.join(command)} failed: {done.stderr[-500:]}")
    return elapsed


def fresh_process(args, rows):
    """Fresh-process figures with a private cache directory."""
    with tempfile.TemporaryDirectory() as folder:
        env = {**os.environ, cache.ENV_DIR: str(Path(folder) / "cache")}
        env.pop(cache.ENV_SWITCH, None)
        optimise = ["mhdscram", "optimise", str(DESIGN_FILE), "-o", str(Path(folder) / "out")]
        if not args.skip_cold:
            rows["optimise, fresh process, empty cache"] = wall(optimise, env, folder)
        else:
            wall(optimise, env, folder)  # fill the cache
        rows["optimise, fresh process, warm cache"] = statistics.median(
            wall(optimise, env, folder) for _ in range(3))
        worker = [sys.executable, "-c", "import mhdscram; mhdscram.evaluate(8.0)"]
        wall(worker, env, folder)
        rows["worker warm start (import + first evaluate)"] = statistics.median(
            wall(worker, env, folder) for _ in range(3))
        if not args.skip_figures:
            figures = ["mhdscram", "figures", "-o", str(Path(folder) / "figures")]
            wall(figures, env, folder)
            rows["figures command, warm"] = wall(figures, env, folder)


def real_physics(args, rows):
    """Issue 23's real-physics figures, fresh processes, a private cache directory."""
    with tempfile.TemporaryDirectory() as folder:
        env = {**os.environ, cache.ENV_DIR: str(Path(folder) / "cache")}
        env.pop(cache.ENV_SWITCH, None)
        optimise = ["mhdscram", "optimise", str(REAL_DESIGN_FILE), "-o", str(Path(folder) / "o")]
        rows["real physics: optimise, fresh process, empty cache"] = wall(optimise, env, folder)
        rows["real physics: optimise, fresh process, warm cache"] = statistics.median(
            wall(optimise, env, folder) for _ in range(3))
        if not args.skip_figures:
            figures = ["mhdscram", "figures", "--real-physics", "-o", str(Path(folder) / "f")]
            wall(figures, env, folder)
            rows["real physics: figures --real-physics, warm"] = wall(figures, env, folder)
        entries = (Path(folder) / "cache").glob(f"*{cache.SUFFIX}")
        rows["real physics: cache size after these rows [MB]"] = sum(
            p.stat().st_size for p in entries) / 1e6


SIDE_BY_SIDE = """
import sys, timeit
sys.path.insert(0, sys.argv[1])
import mhdscram, reference_march
mhdscram.evaluate(8.0)
t = min(timeit.repeat(lambda: mhdscram.evaluate(8.0), number=10, repeat=10)) / 10
r = min(timeit.repeat(lambda: reference_march.run(8.0), number=1, repeat=2))
print(t, r)
"""


def side_by_side(before: str, rounds: int = 2):
    """(tree, warm evaluate [s], reference march [s]) for ``before`` and this tree, alternating."""
    here = Path(__file__).resolve().parent
    out = []
    for _ in range(rounds):
        for tree in (before, str(ROOT)):
            env = {**os.environ, "PYTHONPATH": os.pathsep.join([tree, str(here)])}
            done = subprocess.run([sys.executable, "-c", SIDE_BY_SIDE, tree], env=env,
                                  capture_output=True, text=True, cwd=tree)
            t, r = map(float, done.stdout.split()[-2:])
            out.append((tree, t, r))
    return out


def in_process(args, rows):
    ms.evaluate(8.0)
    rows["warm evaluate"] = median_time(lambda: ms.evaluate(8.0), args.repeat)
    machs = iter(np.linspace(8.05, 15.95, 10 * args.repeat))
    rows["evaluate at a new Mach number"] = median_time(lambda: ms.evaluate(next(machs)),
                                                      args.repeat)
    fields = np.linspace(0.1, 1.0, 1000)
    start = time.perf_counter()
    for b in fields:
        ms.evaluate(12.0, magnetic_field=float(b))
    rows["evaluation sweep, 1000 points serial"] = time.perf_counter() - start

    general = engine_function(config=ms.EngineConfig())
    x = ca.MX.sym("x", 3)
    inputs = {**{k: BASE_CASE[k] for k in DESIGN}, "mach": 8.0, "magnetic_field": x[0],
              "load_factor": x[1], "generator_angle_deg": x[2]}
    isp = general.call(inputs)["total_isp"]
    gradient = cache.persistent_function(
        "bench_gradient", ms.EngineConfig(),
        lambda: ca.Function("gradient", [x], [ca.gradient(isp, x)]))
    point = [0.5, 1.6, 0.5]
    gradient(point)
    rows["gradient of total Isp in 3 inputs"] = median_time(lambda: gradient(point), args.repeat)

    problem = ms.load_problem(DESIGN_FILE)
    ms.optimise(problem)
    rows["warm base-case optimisation"] = median_time(lambda: ms.optimise(problem), 3)


def thermally_perfect(args):
    """The thermally perfect enthalpy at M8 (its combustor chokes at theta_B = 0: the
    choke rule makes five engine calls) and at M12 (unchoked: one call), beside the thesis'."""
    lines = []
    for mach in (8.0, 12.0):
        times = {}
        for enthalpy in ("thesis", "thermally_perfect"):
            config = ms.EngineConfig(enthalpy=enthalpy)
            ms.evaluate(mach, config=config)
            times[enthalpy] = median_time(lambda: ms.evaluate(mach, config=config), args.repeat)
        lines.append(f"  M{mach:g}: thermally perfect {times['thermally_perfect'] * 1e3:.2f} ms, "
                     f"thesis {times['thesis'] * 1e3:.2f} ms, ratio "
                     f"{times['thermally_perfect'] / times['thesis']:.1f}")
    return lines


def options(args):
    """Warm evaluate under every physics option (each builds its own function once)."""
    lines = []
    for enthalpy in ("thesis", "thermally_perfect"):
        for formulation in ("exact", "smooth"):
            config = ms.EngineConfig(enthalpy=enthalpy, formulation=formulation)
            ms.evaluate(8.0, config=config)
            t = median_time(lambda: ms.evaluate(8.0, config=config), args.repeat)
            lines.append(f"  enthalpy={enthalpy}, formulation={formulation}: {t * 1e3:.2f} ms")
    return lines


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=20)
    parser.add_argument("--skip-cold", action="store_true",
                        help="skip the empty-cache optimisation (it compiles everything)")
    parser.add_argument("--skip-figures", action="store_true")
    parser.add_argument("--skip-real-physics", action="store_true",
                        help="skip issue 23's real-physics rows (minutes with an empty cache)")
    parser.add_argument("--before", metavar="DIR", help="tree of an earlier commit to compare")
    args = parser.parse_args(argv)

    reference = median_time(lambda: reference_march.run(8.0), 3)
    rows: dict = {}
    fresh_process(args, rows)
    if not args.skip_real_physics:
        real_physics(args, rows)
    in_process(args, rows)
    print(f"{'figure':<46}{'before':>18}{'080d95a':>12}{'now':>12}{'target':>10}  met")
    for name, target in TARGETS.items():
        if name not in rows:
            continue
        value = rows[name]
        unit, scale = ("ms", 1e3) if target < 0.1 else ("s", 1.0)
        unit = "MB" if name.endswith("[MB]") else unit
        print(f"{name:<46}{BEFORE[name]:>18}{START.get(name, ''):>12}{value * scale:>9.2f} {unit:<2}"
              f"{target * scale:>7.3g} {unit:<2} {'yes' if value <= target else 'NO'}")
    warm = rows["warm evaluate"]
    print(f"pure-Python march, dx = 1e-4 m (benchmarks/reference_march.py): {reference * 1e3:.0f} ms;"
          f" warm evaluate is {reference / warm:.0f}x faster (target >= 200x)")
    print("warm evaluate, thermally perfect enthalpy (080d95a: 30 ms at M8, 7x the thesis'):")
    print("\n".join(thermally_perfect(args)))
    print("warm evaluate per physics option (M8 base case):")
    print("\n".join(options(args)))
    if args.before:
        print("warm evaluate beside an earlier tree, alternating subprocesses (same load):")
        for tree, t, r in side_by_side(args.before):
            print(f"  {tree}: {t * 1e3:.2f} ms, reference march {r * 1e3:.0f} ms, "
                  f"ratio {r / t:.0f}x")


if __name__ == "__main__":
    main()
