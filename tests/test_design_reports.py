"""What a solve reports about each variable and constraint: the bound a variable sits on,
whether a constraint is active, and which value of a path constraint is reported.

design/core.py: a variable is at a bound within ACTIVE_TOLERANCE (1e-4) of its span, a
constraint is active within 1e-4 of its reference size; a path constraint reports its
smallest value for a lower bound and its largest for an upper one. Each probe sits a
tenth of the tolerance inside or a tenth outside it.
"""

from types import SimpleNamespace

import numpy as np
import pytest

from mhdscram.design import core
from mhdscram.design.problem import Bound, DesignVariable

FIELD = DesignVariable("magnetic_field", 0.5, 0.0, 2.5)
TOL = core.ACTIVE_TOLERANCE


@pytest.mark.parametrize("value, at", [
    (0.0, "lower"), (0.9 * TOL * 2.5, "lower"), (1.1 * TOL * 2.5, None), (1.2, None),
    (2.5 - 1.1 * TOL * 2.5, None), (2.5 - 0.9 * TOL * 2.5, "upper"), (2.5, "upper")])
def test_a_variable_reports_the_bound_it_sits_on(value, at):
    report = core.variable_report(FIELD, value, "magnetic_field", True)
    assert report["at_bound"] == at
    assert (report["value"], report["lower"], report["upper"]) == (value, 0.0, 2.5)


def _report(bound, values, exact=None, scale=1000.0):
    engine = SimpleNamespace(**{bound.name: exact}) if exact is not None else None
    return core.constraint_report(bound, "path", bound.lower, bound.upper, np.asarray(values),
                                  engine, {}, scale)


def test_a_path_constraint_reports_its_binding_extreme():
    rows = [2900.0, 3499.0, 3100.0]
    assert _report(Bound("max_temperature", upper=3500.0), rows)["value"] == 3499.0
    assert _report(Bound("max_temperature", lower=2000.0), rows)["value"] == 2900.0


@pytest.mark.parametrize("peak, active", [(3500.0, True), (3500.0 - 0.09, True),
                                          (3500.0 - 0.11, False), (3000.0, False)])
def test_a_constraint_is_active_within_its_tolerance(peak, active):
    """1e-4 of the reference 1000 K: 0.1 K."""
    report = _report(Bound("max_temperature", upper=3500.0), [2900.0, peak])
    assert report["active"] is active
    assert report["satisfied_exact"] is None  # no exact engine: nothing claimed
