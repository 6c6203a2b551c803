"""Time one optimisation of the thesis base case: problem build, solve, iterations, and
where an iteration's time goes.

The first call builds the NLP (CasADi derivative functions, JIT-compiled) and
solves; later calls of the same problem structure reuse the built NLP. Then the
warm base case (the problem's own start) and random starts; last, IPOPT's
breakdown of the warm base case (``solver.stats()``: calls and milliseconds per
call of the constraints ``g``, their Jacobian, and IPOPT's own work). Prints
medians; asserts nothing. Run: ``python benchmarks/bench_optimise.py [--repeat N]``.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np

from mhdscram import load_problem, optimise
from mhdscram.design import core

DESIGN = Path(__file__).resolve().parents[1] / "designs" / "thesis_base_case.yaml"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args(argv)
    problem = load_problem(DESIGN)
    start = time.perf_counter()
    first = optimise(problem)
    print(f"first optimisation: {time.perf_counter() - start:.2f} s in all "
          f"(build {first.timings['build']:.2f} s, solve {first.timings['solve']:.2f} s, "
          f"exact re-check {first.timings['recheck']:.2f} s, {first.iterations} iterations)")
    warm = []
    for _ in range(args.repeat):
        r = optimise(problem)
        warm.append(r.timings["solve"])
    print(f"warm base case: median solve {statistics.median(warm):.3f} s, "
          f"{r.iterations} IPOPT iterations")
    stats = core.built_nlp(problem)[0].solver.stats()
    calls = {name: (stats[f"n_call_{name}"], stats[f"t_wall_{name}"])
             for name in ("nlp_g", "nlp_jac_g") if stats.get(f"n_call_{name}")}
    own = r.timings["solve"] - sum(t for _, t in calls.values())
    print("  per call: " + ", ".join(f"{name} {1e3 * t / n:.1f} ms x {n}"
                                     for name, (n, t) in calls.items())
          + f"; IPOPT's own work and the rest {1e3 * own / max(r.iterations, 1):.1f} ms "
          "per iteration")
    rng = np.random.default_rng(0)
    solves, iterations = [], []
    for _ in range(args.repeat):
        start_point = {v.name: rng.uniform(v.lower, v.upper) for v in problem.design_variables}
        r = optimise(problem.with_initial(start_point))
        solves.append(r.timings["solve"])
        iterations.append(r.iterations)
    print(f"warm solves from {args.repeat} random starts: median {statistics.median(solves):.2f} s, "
          f"median {statistics.median(iterations):.0f} IPOPT iterations "
          f"({1e3 * statistics.median(solves) / statistics.median(iterations):.0f} ms/iteration)")


if __name__ == "__main__":
    main()
