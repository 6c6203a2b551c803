"""``mhdscram front`` exits 2 when a point of the front is not solved (docs/multipoint-and-
fronts.md: "for front, 2 when a point is not solved"), 0 when every point is; the
written front.json says the same. The front itself is replaced by a small hand-made
result, so only the command's verdict is under test (tests/test_front.py traces a real
one)."""

import json

import pytest

from mhdscram.cli import main
from mhdscram.studies import front as front_module
from mhdscram.studies.front import FrontPoint, FrontResult

VARIABLES = ("generator_angle_deg", "magnetic_field", "load_factor")


def _point(epsilon, success=True, rejected=False):
    design = {"generator_angle_deg": 5.0, "magnetic_field": 1.0, "load_factor": 1.6}
    return FrontPoint(epsilon, None if rejected else 1500.0 - epsilon / 1e6,
                      None if rejected else epsilon + 1e5, 1500.0, epsilon + 1e5, design,
                      success, "Solve_Succeeded" if success else "Maximum_Iterations_Exceeded",
                      12)


def _front(points):
    return FrontResult(mach=12.0, problem="front-m12", points=points, max_power=9e6,
                       max_power_design=dict(points[0].design), base_case=None,
                       timings={"max_power": 0.0, "sweep": 0.0}, variables=VARIABLES)


@pytest.mark.parametrize("points, code", [
    ([_point(0.0), _point(4e6), _point(8e6)], 0),
    ([_point(0.0), _point(4e6, success=False), _point(8e6)], 2),
    ([_point(0.0), _point(4e6), _point(8e6, rejected=True)], 2),
])
def test_front_exits_2_when_a_point_is_not_solved(points, code, tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(front_module, "trade_off_front", lambda problem, n: _front(points))
    assert main(["front", "--mach", "12", "-n", "3", "-o", str(tmp_path)]) == code
    err = capsys.readouterr().err
    assert ("not solved" in err) == (code == 2)
    written = json.loads((tmp_path / "front.json").read_text())
    assert [p["success"] for p in written["points"]] == [p.success for p in points]


def test_front_table_is_front_json(tmp_path, monkeypatch, capsys):
    """The printed rows (eps and P in MW, Isp, each variable, solved) are front.json's
    points (exact-model figures, not the smooth ones), to the printed precision."""
    from test_printed_tables import close

    points = [_point(0.0), _point(4e6, success=False), _point(8e6, rejected=True)]
    monkeypatch.setattr(front_module, "trade_off_front", lambda problem, n: _front(points))
    main(["front", "--mach", "12", "-n", "3", "-o", str(tmp_path)])
    lines = capsys.readouterr().out.splitlines()
    top = next(i for i, line in enumerate(lines) if line.split()[:2] == ["eps", "[MW]"])
    written = json.loads((tmp_path / "front.json").read_text())["points"]
    for line, p in zip(lines[top + 1:top + 1 + len(points)], written):
        eps, power, isp, *design, solved = line.split()
        assert close(eps, p["epsilon"] / 1e6)
        assert close(power, None if p["electric_power"] is None else p["electric_power"] / 1e6)
        assert close(isp, p["isp"])
        assert all(close(cell, p["design"][name]) for cell, name in zip(design, VARIABLES))
        assert solved == str(p["success"])
