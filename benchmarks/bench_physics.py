"""Cost of the real-physics options against the thesis model, in one run.

For each option, at Mach 12 on the thesis' base case (1 % K seed where seeded):

* ``build``: the first evaluation in this process (engine function built or loaded
  from the persistent cache, marches JIT-compiled);
* ``evaluate``: the median of ``mhdscram.evaluate`` (thermal balance, every march,
  the choke-rule checks), and its ratio to the thesis model's;
* ``optimise``: one small optimisation (field and load factor free, maximise the
  delivered-power total Isp with the choking constraints), first solve (NLP build
  included) and the median warm solve, and the warm ratio.

Options: ``thesis`` (EngineConfig()), ``equilibrium`` (shifting equilibrium,
thermally perfect), ``seeded`` (frozen chemistry, sigma and beta of the local
K-seeded plasma), ``equilibrium+seeded``; the electrode wirings ``continuous``
(continuous Faraday) and ``hall`` with constant sigma and beta = mu_e B, and
``seeded+continuous``. Budget (issue 11): equilibrium + seeded
evaluation within 20 times the thesis evaluation (printed for the default 200-step march
and for the shipped design's 50 steps, each with its step-refinement error). Prints medians
and ratios; asserts
nothing. Run: ``python benchmarks/bench_physics.py [--repeat N] [--no-optimise]``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_speed import median_time  # noqa: E402

from mhdscram import evaluate, optimise  # noqa: E402
from mhdscram.components.models import ConstantConductivity  # noqa: E402
from mhdscram.config import EngineConfig  # noqa: E402
from mhdscram.design.problem import Bound, DesignVariable, Problem  # noqa: E402
from mhdscram.registry import BASE_CASE  # noqa: E402

MACH = 12.0
SEED = 0.01
MOBILITY = 2.0
"""Electron mobility mu_e [1/T] of the constant-sigma electrode options (beta = mu_e B)."""

OPTIONS = {
    "thesis": {},
    "equilibrium": {"enthalpy": "thermally_perfect", "chemistry": "equilibrium"},
    "seeded": {"conductivity_model": "seeded"},
    "equilibrium+seeded": {"enthalpy": "thermally_perfect", "chemistry": "equilibrium",
                           "conductivity_model": "seeded"},
    "continuous": {"electrodes": "continuous_faraday",
                   "conductivity_model": ConstantConductivity(MOBILITY)},
    "hall": {"electrodes": "hall", "conductivity_model": ConstantConductivity(MOBILITY)},
    "seeded+continuous": {"conductivity_model": "seeded", "electrodes": "continuous_faraday"},
    "equilibrium+seeded/50": {"enthalpy": "thermally_perfect", "chemistry": "equilibrium",
                              "conductivity_model": "seeded", "combustor_steps": 50,
                              "generator_steps": 50},
}
"""EngineConfig options of each model; the electrode wirings with constant sigma take
beta = 1 at the base case's 0.5 T. ``/50``: combustor and generator in 50 RK4 steps (the
march of designs/seeded_power_m10.yaml), whose figures of merit :func:`refinement` checks
against 400 steps."""
MERITS = ("isp", "total_isp", "electric_power")


def refinement(options: dict, fine: int = 400) -> float:
    """Largest relative change of the figures of merit from ``options``' march to one of
    ``fine`` steps in the combustor and the generator (the 0.01 % rule of issue 12)."""
    coarse = evaluate(MACH, **design(options), config=EngineConfig(**options))
    finer = evaluate(MACH, **design(options), config=EngineConfig(
        **{**options, "combustor_steps": fine, "generator_steps": fine}))
    return max(abs(getattr(coarse, k) / getattr(finer, k) - 1.0) for k in MERITS)


def design(options: dict) -> dict:
    """The base case, with 1 % seed for a seeded model."""
    seeded = options.get("conductivity_model") == "seeded"
    return {**BASE_CASE, "seed_mass_fraction": SEED if seeded else 0.0}


def problem(options: dict) -> Problem:
    """Field and load factor free at M12, the rest of the design fixed."""
    fixed = {k: v for k, v in design(options).items()
             if k not in ("magnetic_field", "load_factor")}
    return Problem(
        name="bench-physics", mach=MACH, objective="total_isp_delivered",
        design_variables=(DesignVariable("magnetic_field", 0.5, 0.0, 2.5),
                          DesignVariable("load_factor", 1.6, 1.05, 3.0)),
        fixed=fixed, constraints=(Bound("min_mach_combustor", lower=1.1),
                                  Bound("min_mach_generator", lower=1.02)),
        enthalpy=options.get("enthalpy", "thesis"))


def measure(options: dict, repeat: int, with_optimise: bool) -> dict:
    config = EngineConfig(**options)
    inputs = design(options)
    start = time.perf_counter()
    evaluate(MACH, **inputs, config=config)
    row = {"build": time.perf_counter() - start,
           "evaluate": median_time(lambda: evaluate(MACH, **inputs, config=config), repeat)}
    if with_optimise:
        smooth = EngineConfig(**options, formulation="smooth")
        start = time.perf_counter()
        first = optimise(problem(options), config=smooth)
        row["optimise_first"] = time.perf_counter() - start
        row["optimise"] = median_time(lambda: optimise(problem(options), config=smooth),
                                      max(1, repeat // 3))
        row["iterations"] = first.iterations
    return row


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=9)
    parser.add_argument("--no-optimise", action="store_true")
    args = parser.parse_args(argv)
    rows = {name: measure(options, args.repeat, not args.no_optimise)
            for name, options in OPTIONS.items()}
    base = rows["thesis"]
    print(f"{'option':<20} {'build s':>8} {'evaluate ms':>12} {'x thesis':>9}"
          + ("" if args.no_optimise else
             f" {'opt first s':>12} {'opt warm s':>11} {'x thesis':>9} {'iter':>5}"))
    for name, row in rows.items():
        line = (f"{name:<20} {row['build']:8.1f} {1e3 * row['evaluate']:12.1f} "
                f"{row['evaluate'] / base['evaluate']:9.1f}")
        if not args.no_optimise:
            line += (f" {row['optimise_first']:12.1f} {row['optimise']:11.2f} "
                     f"{row['optimise'] / base['optimise']:9.1f} {row['iterations']:5d}")
        print(line)
    for name in ("equilibrium+seeded", "equilibrium+seeded/50"):
        ratio = rows[name]["evaluate"] / base["evaluate"]
        print(f"budget: {name} evaluation {ratio:.1f} x the thesis' (target <= 20 x); "
              f"figures of merit within {refinement(OPTIONS[name]):.1e} of 400 steps")
    print(f"thesis model: within {refinement({}):.1e} of 400 steps")


if __name__ == "__main__":
    main()
