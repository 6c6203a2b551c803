"""The exhaustive reference of the optimisation tests: a grid over the box, then a compass
search from its best point (the independent check every solve is held against)."""

import itertools

import numpy as np


def grid_and_compass(value, lows, highs, points):
    """(largest ``value(x)``, x) over the box [lows, highs]: the best of a grid of ``points``
    values per variable (one where the bounds are equal), then a compass search that halves
    its step, from half a grid cell down to 1e-3 of the box, whenever no move improves.
    ``value`` returns -inf (or NaN) where a design is infeasible."""
    lows, highs = np.asarray(lows, float), np.asarray(highs, float)
    grid = itertools.product(*[np.linspace(lo, hi, points if hi > lo else 1)
                               for lo, hi in zip(lows, highs)])
    best, x = max(((value(p), np.array(p)) for p in grid),
                  key=lambda fx: fx[0] if np.isfinite(fx[0]) else -np.inf)
    step = (highs - lows) / (points - 1) / 2
    while np.isfinite(best) and np.any(step > 1e-3 * (highs - lows)):
        moved = False
        for i, sign in itertools.product(range(len(x)), (1.0, -1.0)):
            if step[i] == 0.0:
                continue
            trial = x.copy()
            trial[i] = np.clip(trial[i] + sign * step[i], lows[i], highs[i])
            trial_value = value(tuple(trial))
            if trial_value > best:
                best, x, moved = trial_value, trial, True
        if not moved:
            step = step / 2
    return best, x


CHOKING = {"min_mach_combustor": (1.1, None), "min_mach_generator": (1.02, None)}
"""The thesis' choke limits (sections 4.3, 4.4), a design problem's default constraints."""


def feasible(result, constraints, slack=0.0):
    """Every bound of ``constraints`` (name -> (lower, upper), None for none) and the
    choking limits holds on an EngineResult, within ``slack`` of each bound's size."""
    for name, (lower, upper) in {**CHOKING, **constraints}.items():
        value = getattr(result, name)
        if lower is not None and value < lower - slack * abs(lower):
            return False
        if upper is not None and value > upper + slack * abs(upper):
            return False
    return True
