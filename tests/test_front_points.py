"""Where a trade-off front puts its points and how it reads between them
(mhdscram/studies/front.py): eps from 0 to ``fraction`` x P_max evenly, plus the thesis
base case's power when it lies inside that range; ``isp_at`` linear between the points.
The solves are replaced by hand-made results, so only the bookkeeping is under test
(tests/test_front.py traces a real front)."""

from types import SimpleNamespace

import numpy as np
import pytest

from mhdscram.studies import front as front_module
from mhdscram.studies.front import FrontPoint, FrontResult

P_MAX = 10.0e6
DESIGN = {"generator_angle_deg": 5.0, "magnetic_field": 1.0, "load_factor": 1.6}


def _result(**engine):
    return SimpleNamespace(objective=P_MAX, design=dict(DESIGN), success=True,
                           status="Solve_Succeeded", iterations=5, violated=[],
                           engine=SimpleNamespace(**engine),
                           constraints=[{"name": "electric_power", "value": 0.0}])


@pytest.fixture
def traced(monkeypatch):
    """trade_off_front with its solves and the base case replaced: (base power -> the
    epsilons it swept)."""
    def run(base_power, n_points=5, fraction=0.98):
        swept = []

        def fake_sweep(problems, retry_from=None):
            for problem in problems:
                [bound] = [c for c in problem.constraints if c.name == "electric_power"]
                swept.append(bound.lower)
                yield _result(isp=1000.0, electric_power=bound.lower)

        monkeypatch.setattr(front_module, "solve", lambda problem: _result(
            electric_power=P_MAX, isp=500.0))
        monkeypatch.setattr(front_module, "solve_sweep", fake_sweep)
        monkeypatch.setattr(front_module, "evaluate", lambda mach, config, **design:
                            SimpleNamespace(isp=900.0, electric_power=base_power,
                                            total_isp=1200.0))
        result = front_module.trade_off_front(12.0, n_points, fraction=fraction)
        assert [p.epsilon for p in result.points] == swept
        return swept
    return run


def test_the_epsilons_span_zero_to_the_fraction_of_the_largest_power(traced):
    swept = traced(base_power=0.0)
    assert swept == pytest.approx(list(np.linspace(0.0, 0.98 * P_MAX, 5)), rel=1e-15)


@pytest.mark.parametrize("base_power, added", [(3.3e6, True), (0.985 * P_MAX, False),
                                               (1.2 * P_MAX, False), (0.0, False),
                                               (-2.0e5, False)])
def test_the_base_cases_power_is_a_point_only_inside_the_swept_range(traced, base_power,
                                                                     added):
    swept = traced(base_power=base_power)
    assert len(swept) == 5 + added and swept == sorted(swept)
    assert (base_power in swept) is (added or base_power == 0.0)


def _point(power, isp):
    return FrontPoint(power, isp, power, isp, power, dict(DESIGN), True, "Solve_Succeeded", 5)


def test_isp_at_reads_linearly_between_the_points():
    front = FrontResult(12.0, "f", [_point(4e6, 900.0), _point(0.0, 1000.0),
                                    _point(8e6, 700.0)], P_MAX, DESIGN, None, {})
    assert front.isp_at(2e6) == pytest.approx(950.0, rel=1e-12)
    assert front.isp_at(6e6) == pytest.approx(800.0, rel=1e-12)
    assert front.isp_at(4e6) == pytest.approx(900.0, rel=1e-12)
