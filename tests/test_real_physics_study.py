"""The real-physics study (mhdscram.studies.real_physics, docs/real-physics.md): its tables'
code runs on one Mach number and each comparison moves the way the physics says.

Cost: seven engine configurations compiled once each (about 35 s each on a cold cache),
then nine evaluations at M12. The fronts are not solved here (minutes of NLP solves per
model and Mach number): their reporting, tables and files are tested on made-up fronts.
"""

import csv
import json

import pytest

from mhdscram.studies import real_physics as rp

MACH = 12.0


@pytest.fixture(scope="module")
def tables(tmp_path_factory):
    out = tmp_path_factory.mktemp("real_physics")
    files = rp.write_study(out, machs=(MACH,), front_machs=())
    assert [f.name for f in files] == ["tables.md", "tables.json", "tables.png"]
    assert all(f.stat().st_size > 0 for f in files)
    data = json.loads((out / "tables.json").read_text())
    return data, (out / "tables.md").read_text()


def test_markdown_has_the_three_tables_at_the_mach_number(tables):
    _, text = tables
    assert text.count("| M0 |") == 3
    assert text.count("\n| 12 |") == 3


def test_equilibrium_lowers_the_no_mhd_isp_and_the_combustor_temperature(tables):
    """Dissociation holds back part of the heat release that complete combustion (the frozen
    model) releases at once, and recombination in the nozzle gives back only part of it."""
    row, = tables[0]["no_mhd"]
    assert row["isp_equilibrium"] < row["isp_frozen"]
    assert row["t_combustor_equilibrium"] < row["t_combustor_frozen"]


def test_continuous_electrodes_deliver_less_than_segmented(tables):
    """Shorting the Hall field divides the Faraday current by 1 + beta^2 (beta > 0 here)."""
    row, = tables[0]["wiring"]
    assert row["beta"] > 0.1
    assert row["power_continuous_faraday"] < row["power_segmented_faraday"]
    assert 0.0 < row["power_hall"]


def test_seeded_power_is_finite_and_positive(tables):
    """The seeded plasma conducts (1 % K): the base case delivers power with it."""
    row, = tables[0]["conductivity"]
    assert row["power_seeded"] > 0 and row["power_real"] > 0
    assert row["beta_seeded"] > 0


# --- the fronts' plumbing, on made-up fronts (a real front is minutes of NLP solves) ---

from mhdscram.studies.front import FrontPoint, FrontResult  # noqa: E402

DESIGN = {"generator_angle_deg": 15.0, "magnetic_field": 2.5, "load_factor": 1.2}


def _point(eps, isp, power, success=True, violated=()):
    return FrontPoint(eps, isp, power, isp or 0.0, power or eps, dict(DESIGN), success,
                      "Solve_Succeeded" if success else "Maximum_Iterations_Exceeded", 20,
                      violated)


def _front(mach, scale, failures=True):
    points = [_point(0.0, 1000.0 * scale, 0.0), _point(1e6, 950.0 * scale, 1e6)]
    if failures:
        points += [_point(2e6, 900.0 * scale, 2e6, success=False),
                   _point(3e6, 850.0 * scale, 3e6, violated=("max_temperature",)),
                   _point(4e6, None, None)]
    base = {"isp": 900.0 * scale, "electric_power": 1e6, "total_isp": 0.0, "design": DESIGN}
    return FrontResult(mach, "made-up", points, 4.1e6, dict(DESIGN), base, {},
                       tuple(DESIGN))


def _pair(mach):
    return {"thesis": _front(mach, 1.0, failures=False), "real": _front(mach, 0.8)}


def test_failed_front_points_are_kept_reported_and_marked(tmp_path):
    """A point that did not converge, one the exact model finds infeasible and one it
    rejects stay in the CSV with their verdict, count as failed and are drawn as crosses
    (the rejected one, having no Isp, is named in the legend)."""
    front = _pair(8.0)["real"]
    assert not front.success and len(front.failed) == 3
    assert _pair(8.0)["thesis"].success and not _pair(8.0)["thesis"].failed
    front.write_csv(tmp_path / "f.csv")
    rows = list(csv.DictReader(open(tmp_path / "f.csv")))
    assert [r["feasible_exact"] for r in rows] == ["True", "True", "False", "False", "False"]
    assert rows[3]["violated"] == "max_temperature" and rows[4]["isp_s"] == ""
    fig = rp.front_figure(_pair(8.0))
    crosses = [line for line in fig.axes[0].get_lines() if line.get_marker() == "x"]
    assert len(crosses) == 1 and list(crosses[0].get_xdata()) == [2.0, 3.0]  # MW
    labels = fig.axes[0].get_legend_handles_labels()[1]
    assert any("1 point(s) rejected by the exact model" in label for label in labels)


def test_front_table_places_the_base_case_against_the_front():
    rows = rp.front_table({8.0: _pair(8.0)})
    real = next(r for r in rows if r["model"] == "real")
    assert real["isp_no_power"] == 800.0 and real["front_isp_at_base"] == 760.0
    assert real["base_isp"] == 720.0 and real["failed"] == 3 and real["points"] == 5
    text = rp.front_markdown(rows)
    assert "| 8 | real | 4.1 | 800.0 | 1, 720.0 | 760.0 | 40.0 | 3 of 5 |" in text


def test_write_study_writes_every_front_file(tmp_path, monkeypatch):
    """Per Mach number: the plot of both models and each model's CSV and JSON; then the
    side-by-side figure and the summary table (the fronts mocked out, no tables)."""
    monkeypatch.setattr(rp, "fronts", lambda mach, n_points: _pair(mach))
    files = rp.write_study(tmp_path, machs=(), front_machs=(8.0, 16.0))
    names = {f.name for f in files}
    for m in ("8", "16"):
        assert {f"front_m{m}.png", f"front_m{m}_thesis.csv", f"front_m{m}_real.json"} <= names
    assert {"fronts.png", "fronts.md", "fronts.json"} <= names
    assert all(f.stat().st_size > 0 for f in files)
    assert len(json.loads((tmp_path / "fronts.json").read_text())) == 4
    saved = json.loads((tmp_path / "front_m16_real.json").read_text())
    assert saved["points"][3]["violated"] == ["max_temperature"]
