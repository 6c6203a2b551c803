"""Cost of finite-rate chemistry against shifting equilibrium, and CVODES against ROS2 steps.

At the thesis' base case (M12 by default), for each chemistry:

* ``build``: the first ``mhdscram.evaluate`` in this process (engine function built or
  loaded from the persistent cache);
* ``evaluate``: the median of ``mhdscram.evaluate`` and its ratio to the equilibrium
  model's (budget, issue 19: finite rate within 10 times equilibrium);
* ``gradient``: the median of one call of the engine function's Jacobian of total Isp
  and electric power in (B, eta, sigma) and its ratio to equilibrium's;
* total Isp and delivered power, so that a step count's error can be read off.

Chemistries: ``equilibrium``, ``finite_rate`` (CVODES between the 200 stations, the
default), ``rosenbrock/200`` and ``rosenbrock/800`` (ROS2 steps, not JIT-compiled).
Prints; asserts nothing.
Run: ``python benchmarks/bench_kinetics.py [--repeat N] [--mach M ...]``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import casadi as ca  # noqa: E402

from bench_speed import median_time  # noqa: E402

from mhdscram import engine, evaluate  # noqa: E402
from mhdscram.components.models import FiniteRateChemistry  # noqa: E402
from mhdscram.config import EngineConfig  # noqa: E402
from mhdscram.registry import BASE_CASE  # noqa: E402

PERFECT = {"enthalpy": "thermally_perfect"}
OPTIONS = {
    "equilibrium": {**PERFECT, "chemistry": "equilibrium"},
    "finite_rate": {**PERFECT, "chemistry": "finite_rate"},
    "rosenbrock/200": {**PERFECT, "chemistry": FiniteRateChemistry(integrator="rosenbrock"),
                       "jit": False},
    "rosenbrock/800": {**PERFECT, "chemistry": FiniteRateChemistry(integrator="rosenbrock"),
                       "jit": False, "combustor_steps": 800, "generator_steps": 800,
                       "nozzle_closed_steps": 80, "nozzle_open_steps": 160},
}
"""EngineConfig options of each chemistry. ROS2 runs without JIT, as CVODES' right-hand side
does (its compiled step, a Jacobian and two symbolic linear solves of 19 unknowns, took
gcc more than 10 minutes on the shared machine)."""
WITH_RESPECT_TO = ("magnetic_field", "load_factor", "conductivity")


def _gradient(config, mach):
    f = engine.engine_function(mach, config)
    inputs = {k: ca.MX.sym(k) for k in f.name_in()}
    out = f(**inputs)
    y = ca.vertcat(out["total_isp"], out["electric_power"])
    jac = ca.Function("gradient", list(inputs.values()),
                      [ca.jacobian(y, ca.vertcat(*(inputs[k] for k in WITH_RESPECT_TO)))],
                      list(inputs), ["J"])
    base = {k: BASE_CASE[k] for k in f.name_in()}
    return lambda: jac(**base)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--mach", type=float, nargs="+", default=[12.0])
    args = parser.parse_args(argv)
    print(f"{'mach':>5} {'chemistry':<16} {'build':>8} {'evaluate':>10} {'ratio':>6} "
          f"{'gradient':>10} {'ratio':>6} {'total Isp':>10} {'power [MW]':>10}")
    for mach in args.mach:
        reference = {}
        for name, options in OPTIONS.items():
            config = EngineConfig(**options)
            start = time.perf_counter()
            try:
                result = evaluate(mach, config=config)
            except Exception as error:  # noqa: BLE001 - a benchmark reports, it does not stop
                print(f"{mach:5.1f} {name:<16} failed: {error}")
                continue
            build = time.perf_counter() - start
            run = median_time(lambda: evaluate(mach, config=config), args.repeat)
            gradient = _gradient(config, mach)
            gradient()
            grad = median_time(gradient, args.repeat)
            reference.setdefault("evaluate", run)
            reference.setdefault("gradient", grad)
            print(f"{mach:5.1f} {name:<16} {build:7.2f}s {run * 1e3:8.1f}ms "
                  f"{run / reference['evaluate']:6.2f} {grad * 1e3:8.1f}ms "
                  f"{grad / reference['gradient']:6.2f} {result.total_isp:10.2f} "
                  f"{result.electric_power / 1e6:10.5f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
