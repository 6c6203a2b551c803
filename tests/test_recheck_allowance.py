"""The exact re-check's allowance, pinned on both sides of every documented figure.

docs/model-notes.md ("Exact re-check tolerance"): a bound counts as met by the exact model
within 1e-3 of the output's reference size (1 K, 1 kW, 1e-3 in Mach) or within 5e-4 of
the bound itself, whichever is larger. Each case below probes just inside and just outside
that allowance (a tenth of it either side), so an allowance looser or tighter by more than
10 % fails one of them.
"""

from types import SimpleNamespace

import numpy as np
import pytest

from mhdscram.design import core
from mhdscram.design.problem import Bound
from mhdscram.registry import reference

CASES = [
    # (output, lower, upper, allowance [its unit]): which term of the rule sets it
    ("max_temperature", None, 3500.0, 1.75),      # 5e-4 of 3500 K beats 1 K
    ("max_temperature", None, 1500.0, 1.0),       # 1e-3 of 1000 K beats 0.75 K
    ("electric_power", 1.0e6, None, 1.0e3),       # 1 kW beats 500 W
    ("electric_power", 94.868e6, None, 47.434e3),  # 5e-4 of 95 MW (the M12 front's bound)
    ("min_mach_generator", 1.02, None, 1.0e-3),   # 1e-3 in Mach beats 5.1e-4
]


def _met(name, lower, upper, exact):
    """satisfied_exact of a constraint whose exact value is ``exact``."""
    limit = upper if upper is not None else lower
    report = core.constraint_report(Bound(name, lower=lower, upper=upper), "scalar", lower,
                                    upper, np.array([limit]), SimpleNamespace(**{name: exact}),
                                    {}, reference(name))
    return report["satisfied_exact"]


@pytest.mark.parametrize("name, lower, upper, allowance", CASES)
def test_a_bound_is_met_just_inside_the_allowance_and_violated_just_outside(
        name, lower, upper, allowance):
    outward = 1.0 if upper is not None else -1.0  # the direction that violates the bound
    limit = upper if upper is not None else lower
    assert core.exact_allowance(limit, reference(name)) == pytest.approx(allowance, rel=1e-12)
    assert _met(name, lower, upper, limit) is True
    assert _met(name, lower, upper, limit + outward * 0.9 * allowance) is True
    assert _met(name, lower, upper, limit + outward * 1.1 * allowance) is False
    assert _met(name, lower, upper, limit - outward * 10.0 * allowance) is True  # inside


def test_the_issue_figures_are_violations():
    """3510 K is not within a 3500 K limit; 10 kW short is not within 1 MW."""
    assert _met("max_temperature", None, 3500.0, 3510.0) is False
    assert _met("electric_power", 1.0e6, None, 0.99e6) is False


def test_a_two_sided_bound_has_each_side_its_own_allowance():
    """3000-3500 K: 1.5 K below the lower bound, 1.75 K above the upper one."""
    for exact, met in ((2998.6, True), (2998.4, False), (3501.7, True), (3501.8, False)):
        assert _met("max_temperature", 3000.0, 3500.0, exact) is met, exact
