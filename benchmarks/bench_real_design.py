"""The shipped real-physics design (designs/seeded_power_m10.yaml) from random starts.

Solves the problem from its file's start (building the NLP, or loading it from the
persistent cache), then from ``--starts`` random starts drawn uniformly in the design box
(numpy seed 0). Prints each optimum, the spread of the objective and of every design
variable over the converged starts, and the median warm solve time against the issue's
10 s budget. Asserts nothing. Run: ``python benchmarks/bench_real_design.py [--starts 10]``.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np

from mhdscram import load_problem, optimise

DESIGN = Path(__file__).resolve().parents[1] / "designs" / "seeded_power_m10.yaml"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--starts", type=int, default=10)
    args = parser.parse_args(argv)
    problem = load_problem(DESIGN)
    names = problem.variable_names
    begin = time.perf_counter()
    first = optimise(problem)
    print(f"from the file's start: {time.perf_counter() - begin:.1f} s in all (build "
          f"{first.timings['build']:.1f} s, solve {first.timings['solve']:.1f} s, "
          f"{first.iterations} iterations), isp {first.objective:.4f} s, {first.status}")
    print("  active:", ", ".join(first.active))
    rng = np.random.default_rng(0)
    rows, solves = [], []
    for i in range(args.starts):
        start = {v.name: rng.uniform(v.lower, v.upper) for v in problem.design_variables}
        r = optimise(problem.with_initial(start))
        solves.append(r.timings["solve"])
        rows.append(r)
        print(f"start {i}: {r.status:<22} {r.iterations:3d} it {r.timings['solve']:6.1f} s  "
              f"isp {r.objective:.4f}  " + "  ".join(f"{n} {r.design[n]:.5g}" for n in names))
    good = [r for r in rows if r.success]
    print(f"{len(good)} of {args.starts} starts converged")
    if good:
        isp = [r.objective for r in good]
        print(f"isp spread over them: {max(isp) - min(isp):.3g} s (max {max(isp):.6f} s)")
        for n in names:
            values = [r.design[n] for r in good]
            print(f"  {n}: {min(values):.6g} to {max(values):.6g}")
    print(f"warm solve: median {statistics.median(solves):.1f} s "
          f"(issue 11 budget 10 s, {statistics.median(solves) / 10:.1f} x)")
    if good:
        iterations = [r.iterations for r in good]
        warm = statistics.median(r.timings["solve"] for r in good)
        print(f"over the converged starts: median {warm:.1f} s, "
              f"{statistics.median(iterations):g} iterations ({min(iterations)}-{max(iterations)})")


if __name__ == "__main__":
    main()
