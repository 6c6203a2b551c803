"""Every printed number held against the JSON the same command writes.

The command line prints tables for people and writes JSON for programs; a column that
prints the wrong quantity (the pressure column showing temperatures, the "exact model"
column showing the smooth value) would leave the JSON right and the screen wrong. Each
table is parsed by its column headers (not by its layout), each cell read back as a
number and compared with its JSON value to the printed precision: half a unit in the
last printed digit (plus 1e-9 relative for the float), nothing looser.
"""

import json
import re

import pytest

from mhdscram.cli import main


def parse_table(text: str, first_header: str, headers: list) -> dict:
    """{row label: {header: cell text}} of the aligned table whose header line starts with
    ``first_header`` (columns found by where each header ends: the cells are right-aligned
    under them; a label may hold spaces, a cell never does; every row as wide as the
    header)."""
    lines = text.splitlines()
    top = next(i for i, line in enumerate(lines) if line.startswith(first_header + " "))
    header, ends, at = lines[top], [], len(first_header)
    for h in headers:
        at = header.index(h, at) + len(h)
        ends.append(at)
    assert set(lines[top + 1]) == {"-"}, lines[top + 1]
    rows = {}
    for line in lines[top + 2:]:
        if len(line) != len(header):  # every row is as wide as the header: the table ended
            break
        label, first = line[:ends[0]].rsplit(None, 1)
        cells = [first] + [line[a:b].strip() for a, b in zip(ends, ends[1:])]
        rows[label.strip()] = dict(zip(headers, cells))
    return rows


def close(cell: str, value) -> bool:
    """True when the printed ``cell`` is ``value`` to the precision it is printed with."""
    if value is None:
        return cell == "-"
    if isinstance(value, bool):
        return cell == str(value)
    mantissa, _, exponent = cell.lower().partition("e")
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    half_unit = 0.5 * 10.0 ** (int(exponent or 0) - decimals)
    return abs(float(cell) - value) <= half_unit * (1 + 1e-9) + 1e-9 * abs(value)


def run(capsys, *argv) -> str:
    assert main(list(argv)) == 0
    return capsys.readouterr().out


# --- mhdscram evaluate ----------------------------------------------------------------

STATION_HEADERS = {"M": "mach", "P [Pa]": "pressure", "T [K]": "temperature",
                   "rho [kg/m3]": "density", "u [m/s]": "velocity", "Pt [Pa]": "total_pressure",
                   "Tt [K]": "total_temperature", "A [m2]": "area"}
FIGURES = {  # printed label -> EngineResult name (written out here, not read from report.py)
    "Isp [s]": "isp", "Isp, thermally balanced [s]": "isp_balanced",
    "MHD_sp (thesis power) [s]": "mhd_isp", "total Isp (thesis) [s]": "total_isp",
    "%MHD (thesis) [%]": "percent_mhd", "MHD_sp (delivered power) [s]": "mhd_isp_delivered",
    "total Isp (delivered) [s]": "total_isp_delivered",
    "%MHD (delivered) [%]": "percent_mhd_delivered", "thrust [N]": "thrust",
    "Lorentz-force power [W]": "lorentz_power",
    "electric power to the load [W]": "electric_power", "fuel flow [kg/s]": "fuel_flow",
    "fuel flow with coolant [kg/s]": "fuel_flow_balanced",
    "fuel injection Tt [K]": "fuel_injection_temperature",
    "min Mach, combustor": "min_mach_combustor", "min Mach, generator": "min_mach_generator",
    "max static T [K]": "max_temperature", "ideal Isp [s]": "ideal_isp",
}
# M14: the thermal balance needs extra coolant there, so the balanced figures differ from the
# plain ones (at M10-M12 they are equal and a column showing the other would pass)
EVALUATE = ("evaluate", "--mach", "14", "--magnetic-field", "1.2", "--load-factor", "2",
            "--generator-angle", "3")


@pytest.fixture(scope="module")
def evaluated():
    """(printed text, --json data) of one evaluation."""
    import contextlib
    import io

    texts = []  # capsys is function-scoped: the module's one evaluation captures by hand
    for extra in ((), ("--json",)):
        buffer = io.StringIO()
        with contextlib.redirect_stdout(buffer):
            assert main([*EVALUATE, *extra]) == 0
        texts.append(buffer.getvalue())
    return texts[0], json.loads(texts[1])


def test_evaluate_station_table_is_the_json_stations(evaluated):
    text, data = evaluated
    rows = parse_table(text, "station", list(STATION_HEADERS))
    assert list(rows) == list(data["stations"])
    for station, cells in rows.items():
        for header, key in STATION_HEADERS.items():
            assert close(cells[header], data["stations"][station][key]), (station, header)


def test_evaluate_figures_of_merit_are_the_json_values(evaluated):
    text, data = evaluated
    rows = parse_table(text, "figure of merit", ["value", "source"])
    assert list(rows) == list(FIGURES)
    for label, key in FIGURES.items():
        assert close(rows[label]["value"], data[key]), label
    assert len({round(data[key], 3) for key in FIGURES.values()}) == len(FIGURES)  # distinct


def test_evaluate_forces_are_the_json_forces(evaluated):
    text, data = evaluated
    rows = parse_table(text, "component", ["axial force [N]"])
    assert list(rows) == list(data["forces"])
    for name, cells in rows.items():
        assert close(cells["axial force [N]"], data["forces"][name]), name


def test_evaluate_headline_is_the_design(evaluated):
    text, data = evaluated
    head = text.splitlines()[0]
    for label, key in (("B", "magnetic_field"), ("eta", "load_factor"),
                       ("sigma", "conductivity"), ("theta_M", "generator_angle_deg")):
        cell = re.search(rf"\b{label} = ([^\s,]+)", head).group(1)
        assert close(cell, data[key]), label


# --- mhdscram inlet -------------------------------------------------------------------

def test_inlet_table_and_summary_are_its_json(capsys):
    text = run(capsys, "inlet", "--mach", "11")
    data = json.loads(run(capsys, "inlet", "--mach", "11", "--json"))
    headers = {**STATION_HEADERS, "beta [deg]": "shock_angle_deg"}
    rows = parse_table(text, "station", list(headers))
    assert list(rows) == list(data["stations"])
    for station, cells in rows.items():
        for header, key in headers.items():
            assert close(cells[header], data["stations"][station].get(key)), (station, header)
    last = text.strip().splitlines()[-1]
    for label, key in (("cowl height", "cowl_height"), ("capture area", "capture_area"),
                       ("air mass flow", "air_mass_flow"), ("inlet force", "inlet_force")):
        cell = re.search(rf"{label} (\S+)", last).group(1)
        assert close(cell, data["summary"][key]), label


# --- mhdscram gas ---------------------------------------------------------------------

def test_gas_text_is_its_json(capsys):
    args = ("gas", "--temperature", "2800", "--pressure", "2e5", "--seed", "K")
    text = run(capsys, *args)
    data = json.loads(run(capsys, *args, "--json"))
    for pattern, key in ((r"temperature (\S+) K", "temperature"),
                         (r"conductivity (\S+) S/m", "conductivity"),
                         (r"Hall parameter (\S+) per tesla", "hall_parameter_per_tesla"),
                         (r"electron density (\S+) 1/m\^3", "electron_density")):
        assert close(re.search(pattern, text).group(1), data[key]), key
    printed = dict(re.findall(r"^  (\S+)\s+(\S+)$", text, flags=re.MULTILINE))
    assert set(printed) == set(data["mole_fractions"])
    for species, cell in printed.items():
        assert close(cell, data["mole_fractions"][species]), species


# --- mhdscram optimise ----------------------------------------------------------------

@pytest.fixture(scope="module")
def optimised(tmp_path_factory):
    """(printed text, result.json) of the built-in thesis base case (M12)."""
    import contextlib
    import io

    out = tmp_path_factory.mktemp("optimise")
    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        assert main(["optimise", "-o", str(out)]) == 0
    return buffer.getvalue(), json.loads((out / "result.json").read_text())


def test_design_summary_constraints_are_result_json(optimised):
    text, data = optimised
    headers = {"smooth model": "value", "exact model": "value_exact", "lower": "lower",
               "upper": "upper", "active": "active", "met (exact)": "satisfied_exact"}
    rows = parse_table(text, "constraint", list(headers))
    assert len(rows) == len(data["constraints"])
    for c in data["constraints"]:
        cells = next(v for k, v in rows.items() if k.split(" [")[0] == c["name"])
        for header, key in headers.items():
            assert close(cells[header], c[key]), (c["name"], header)
        assert c["value"] != c["value_exact"]  # the two columns are distinguishable


def test_design_summary_variables_are_result_json(optimised):
    text, data = optimised
    headers = {"optimum": "value", "lower": "lower", "upper": "upper"}
    rows = parse_table(text, "design variable", [*headers, "at bound"])
    assert len(rows) == len(data["variables"])
    for v in data["variables"]:
        cells = next(c for k, c in rows.items() if k.split(" [")[0] == v["label"])
        for header, key in headers.items():
            assert close(cells[header], v[key]), (v["name"], header)
        assert cells["at bound"] == (v["at_bound"] or "-")


def test_design_summary_points_and_objective_are_result_json(optimised):
    text, data = optimised
    smooth = next(h for h in re.findall(r"\S+ \[s\] smooth", text))
    headers = {"weight": "weight", smooth: "objective", "exact": "objective_exact"}
    engine = {"engine Isp [s]": ("isp", 1.0), "thrust [N]": ("thrust", 1.0),
              "delivered [MW]": ("electric_power", 1e-6)}
    rows = parse_table(text, "point", [*headers, *engine])
    [point] = data["points"]
    cells = rows[f"M{point['mach']:g}"]
    for header, key in headers.items():
        assert close(cells[header], point[key]), header
    for header, (key, factor) in engine.items():
        assert close(cells[header], point["engine"][key] * factor), header
    assert point["objective"] != point["objective_exact"]
    for model, key in (("smooth", "objective"), ("exact", "objective_exact")):
        cell = re.search(rf"objective \[s\] \({model} model\): (\S+)", text).group(1)
        assert close(cell, data[key]), model
