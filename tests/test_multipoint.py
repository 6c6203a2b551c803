"""Multi-point design: never better than any point's own optimum, optimal over the shared
angle, YAML errors with their lines, the command-line entry and its result.json."""

import json
import pathlib

import pytest

from mhdscram.cli import main
from mhdscram.design.multipoint import load_multipoint, multipoint_from_text, optimise_multipoint
from mhdscram.design.optimisation import optimise
from mhdscram.design.problem import ProblemError

ROOT = pathlib.Path(__file__).resolve().parents[1]
DESIGN = ROOT / "designs" / "multipoint_m8_m12.yaml"
TOL = 0.05  # s of total Isp: IPOPT's tolerance and the smooth/exact gap are far below


@pytest.fixture(scope="module")
def problem():
    return load_multipoint(DESIGN)


@pytest.fixture(scope="module")
def solved(problem):
    return optimise_multipoint(problem)


@pytest.fixture(scope="module")
def alone(problem):
    """Each Mach number's own optimum (angle, field, load factor free; same box and limits)."""
    return [optimise(problem.point_problem(i)) for i in range(len(problem.machs))]


def test_solves_and_every_point_is_feasible_in_the_exact_model(solved, problem):
    assert solved.success and solved.status == "Solve_Succeeded"
    assert all(e is not None for e in solved.engines)
    for engine in solved.engines:  # within the smooth model's distance from the exact one
        assert engine.min_mach_combustor >= 1.1 - 1e-3 and engine.min_mach_generator >= 1.02 - 1e-3
        assert engine.max_temperature <= 3500.0 + 1.0  # K
    angle = solved.shared_design["generator_angle_deg"]
    assert all(d["generator_angle_deg"] == angle for d in solved.designs)  # one geometry
    for smooth, exact in zip(solved.point_objectives, solved.point_objectives_exact):
        assert exact == pytest.approx(smooth, rel=1e-3)
    assert solved.objective == pytest.approx(sum(solved.point_objectives) / 3)


def test_cannot_beat_any_single_point_optimum_at_its_own_point(solved, alone):
    for i, single in enumerate(alone):
        assert single.success
        assert solved.point_objectives[i] <= single.objective + TOL
        assert solved.point_objectives_exact[i] <= single.objective_exact + TOL
    # the points disagree about the angle, so the shared one costs something somewhere
    angles = [r.design["generator_angle_deg"] for r in alone]
    assert max(angles) - min(angles) > 5.0
    assert sum(s.objective for s in alone) / 3 > solved.objective + 1.0


def test_shared_angle_beats_each_single_point_angle_flown_everywhere(solved, problem, alone):
    """Fly each point's own optimal angle over the whole schedule (fields re-optimised at
    every point): no such design beats the multi-point mean."""
    for single in alone:
        angle = single.design["generator_angle_deg"]
        fixed = problem.with_initial({"generator_angle_deg": angle})
        means = []
        for i in range(len(problem.machs)):
            p = fixed.point_problem(i)
            p = p.__class__(**{**p.__dict__, "fixed": {**p.fixed, "generator_angle_deg": angle},
                               "design_variables": tuple(v for v in p.design_variables
                                                         if v.name != "generator_angle_deg")})
            r = optimise(p)
            assert r.success
            means.append(r.objective)
        assert sum(means) / 3 <= solved.objective + TOL


def test_thesis_box_binds_every_point_so_sharing_costs_nothing(problem, alone):
    narrow = load_multipoint(DESIGN, ["shared_variables.generator_angle_deg.upper=15"])
    r = optimise_multipoint(narrow)
    assert r.success and r.shared_design["generator_angle_deg"] == pytest.approx(15.0, abs=1e-4)
    for i in range(3):
        single = optimise(narrow.point_problem(i))
        assert r.point_objectives[i] == pytest.approx(single.objective, abs=TOL)


BAD = """\
schema_version: 1
name: bad
flight:
  machs: [8, 30, 12]
  weights: [1, 1]
fixed: {conductivity: 100.0}
shared_variables:
  generator_angle_deg: {initial: 0.0, lower: 0.0, upper: 15.0}
point_variables:
  magnetic_field: {initial: [0.5, 0.5], lower: 0.0, upper: 2.5}
  load_factor: {initial: 1.6, lower: 3.0, upper: 1.0}
objective: {maximize: thrusst}
constraints:
  max_temperature: {upper: 3500.0, lowr: 1}
colour: red
"""


def _issues(text):
    with pytest.raises(ProblemError) as caught:
        multipoint_from_text(text, "bad.yaml")
    return caught.value.lines()


def test_yaml_structure_errors_name_file_line_and_key():
    lines = _issues(BAD)
    assert "bad.yaml:15: colour: unknown key; allowed: " in "\n".join(lines)
    assert any(line.startswith("bad.yaml:14: constraints.max_temperature.lowr:") for line in lines)


def test_yaml_value_errors_name_file_line_and_key():
    text = BAD.replace("colour: red\n", "").replace(", lowr: 1", "")
    lines = "\n".join(_issues(text))
    assert "bad.yaml:4: flight.machs[1]: must be in [7, 20]" in lines
    assert "bad.yaml:5: flight.weights: needs one weight per Mach number (3)" in lines
    assert "bad.yaml:10: point_variables.magnetic_field.initial: needs one value per Mach" in lines
    text = text.replace("[0.5, 0.5]", "[0.5, 0.5, 3.0]").replace("[8, 30, 12]", "[8, 10, 12]") \
        .replace("[1, 1]", "[1, 1, 1]")
    lines = "\n".join(_issues(text))
    assert "bad.yaml:10: point_variables.magnetic_field.initial[2]: 3 is outside its bounds" \
        in lines
    assert "bad.yaml:11: point_variables.load_factor: lower 3 exceeds upper 1" in lines
    assert "bad.yaml:12: objective.maximize: unknown output 'thrusst'" in lines


def test_shipped_design_round_trips(problem):
    import yaml

    again = multipoint_from_text(yaml.safe_dump(problem.to_dict(), sort_keys=False))
    assert again == problem


def test_main_writes_result_json_and_exit_codes(tmp_path, capsys):
    assert main(["multipoint", str(DESIGN), "-o", str(tmp_path)]) == 0
    data = json.loads((tmp_path / "result.json").read_text())
    assert data["success"] and data["problem"] == "multipoint-m8-m12"
    assert data["machs"] == [8.0, 10.0, 12.0] and len(data["points"]) == 3
    assert all(p["engine"] is not None for p in data["points"])  # the exact engine per Mach
    assert set(data["shared_design"]) == {"generator_angle_deg"}
    assert [set(d) for d in data["point_designs"]] == [{"magnetic_field", "load_factor"}] * 3
    assert data["objective_exact"] > 1700
    assert [len(p["constraints"]) for p in data["points"]] == [3, 3, 3]
    assert (tmp_path / "profile_M10.png").stat().st_size > 10_000
    assert "weighted mean" in capsys.readouterr().out
    bad = tmp_path / "bad.yaml"
    bad.write_text(BAD)
    assert main(["multipoint", str(bad), "-o", str(tmp_path / "bad")]) == 1
    assert "bad.yaml:15: colour" in capsys.readouterr().err


def test_the_m8_m10_two_point_case_solves_with_exit_0(tmp_path, capsys):
    """IPOPT's bound slack left magnetic_field at -8.5e-09 T here, which the exact re-check
    rejected when multi-point solves did not clip the optimum into its bounds."""
    code = main(["multipoint", str(DESIGN), "--set", "flight.machs=[8, 10]",
                 "--set", "flight.weights=[1, 1]", "-o", str(tmp_path)])
    assert code == 0, capsys.readouterr().err
    data = json.loads((tmp_path / "result.json").read_text())
    assert data["success"] and data["feasible_exact"] and data["violated"] == []
    for v in data["variables"]:
        assert v["lower"] <= v["value"] <= v["upper"], v


@pytest.mark.parametrize("machs", ["[8, 10, 8]", "[8, 10, 8.0]", "[10.0, 10, 12]"])
def test_a_schedule_listing_a_mach_number_twice_is_refused(machs):
    """A repeated Mach number would count that point twice in the weighted mean."""
    text = DESIGN.read_text().replace("machs: [8, 10, 12]", f"machs: {machs}")
    assert multipoint_from_text(DESIGN.read_text(), "ok.yaml").machs == (8, 10, 12)
    lines = "\n".join(_issues(text))
    assert "bad.yaml:11: flight.machs: lists a Mach number twice" in lines
