"""The Isp / delivered-power front at M12: monotone, each point meeting its bound in the
exact model, the thesis base case on or below it, CSV and PNG written."""

import csv
import itertools

import numpy as np
import pytest

import mhdscram as ms
from mhdscram.cli import main
from mhdscram.studies.front import front_problem, trade_off_front

MACH = 12.0


@pytest.fixture(scope="module")
def front():
    return trade_off_front(MACH, n_points=6)


def test_every_point_solved_and_the_sweep_spans_the_box(front):
    assert front.success and len(front.points) == 7  # 6 + the base case's power
    eps = [p.epsilon for p in front.points]
    assert eps[0] == 0.0 and eps == sorted(eps)
    assert eps[-1] == pytest.approx(0.98 * front.max_power, rel=1e-3)
    assert front.max_power > 10 * front.base_case["electric_power"]


def test_isp_never_rises_as_power_rises(front):
    power = np.array([p.electric_power for p in front.points])
    isp = np.array([p.isp for p in front.points])
    assert np.all(np.diff(power) >= -1e-6 * front.max_power)
    assert np.all(np.diff(isp) <= 1e-3)  # s
    assert isp[0] - isp[-1] > 500.0


def test_each_point_meets_its_bound_in_the_exact_model(front):
    problem = front_problem(MACH)
    for p in front.points:
        r = ms.evaluate(MACH, **{k: p.design[k] for k in ms.engine.DESIGN}, choke_rule=False)
        assert r.electric_power == pytest.approx(p.electric_power, rel=1e-12)
        assert r.electric_power >= p.epsilon * (1 - 1e-4) - 1.0  # W; smooth/exact gap
        assert r.min_mach_combustor >= 1.1 - 1e-3 and r.min_mach_generator >= 1.02 - 1e-3
        assert r.max_temperature <= 3500.0 + 1.0
        for v in problem.design_variables:
            assert v.lower - 1e-9 <= p.design[v.name] <= v.upper + 1e-9


def test_thesis_base_case_cannot_beat_the_front(front):
    """The base case (B 0.5 T, eta 1.6, theta_M 0) is one feasible design of the front's
    problem at its own power, so the front's point there is at least as good; and so it is
    against every design of a 7 x 7 x 7 grid of the box (exact model) that delivers that
    power within the limits. Tolerance 5e-4: the front's optimum is the smooth model's,
    which moves Isp by up to 4.5e-4 at fixed designs (test_robust_optimise)."""
    base = ms.evaluate(MACH)
    at_base = next(p for p in front.points if p.epsilon == base.electric_power)
    assert at_base.isp >= base.isp
    assert front.isp_at(base.electric_power) >= base.isp - 1e-6
    for p in front.points:  # nothing on the front is dominated by the base case
        assert not (p.electric_power <= base.electric_power and p.isp < base.isp - 1e-6
                    and p.epsilon >= base.electric_power)
    problem = front_problem(MACH)
    names = [v.name for v in problem.design_variables]
    best = -np.inf
    for point in itertools.product(*[np.linspace(v.lower, v.upper, 7)
                                     for v in problem.design_variables]):
        try:
            r = ms.evaluate(MACH, **dict(zip(names, point)), choke_rule=False)
        except ms.ModelLimitError:
            continue
        if (r.electric_power >= base.electric_power and r.max_temperature <= 3500.0
                and r.min_mach_combustor >= 1.1 and r.min_mach_generator >= 1.02):
            best = max(best, r.isp)
    assert np.isfinite(best)
    assert at_base.isp >= best - 5e-4 * abs(best)


def test_csv_png_and_exit_code(front, tmp_path, capsys):
    front.write_csv(tmp_path / "f.csv")
    rows = list(csv.DictReader(open(tmp_path / "f.csv")))
    assert len(rows) == len(front.points)
    assert {"epsilon_W", "isp_s", "electric_power_W", "magnetic_field", "success",
            "feasible_exact", "violated"} <= set(rows[0])
    assert [r["feasible_exact"] for r in rows] == [str(p.feasible) for p in front.points]
    assert [r["violated"] for r in rows] == ["; ".join(p.violated) for p in front.points]
    fig = front.plot(tmp_path / "f.png")
    ax = fig.axes[0]
    assert "[MW]" in ax.get_xlabel() and "[s]" in ax.get_ylabel()
    assert (tmp_path / "f.png").stat().st_size > 10_000
    assert main(["front", "--mach", f"{MACH:g}", "-o", str(tmp_path / "cli"), "-n", "3"]) == 0  # cached NLPs: seconds
    assert (tmp_path / "cli" / "front.png").stat().st_size > 10_000
    assert len(list(csv.DictReader(open(tmp_path / "cli" / "front.csv")))) == 4
    assert "thesis base case" in capsys.readouterr().out
    assert main(["front", "--mach", "30", "-o", str(tmp_path / "bad")]) == 1
