"""Time one optimisation of the thesis base case: problem build, solve, iterations.

The first call builds the NLP (CasADi derivative functions, JIT-compiled) and
solves; later calls of the same problem structure reuse the built NLP. Prints
medians; asserts nothing. Run: ``python benchmarks/bench_optimise.py [--repeat N]``.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np

from mhdscram import load_problem, optimise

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
