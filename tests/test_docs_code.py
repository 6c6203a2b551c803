"""The engine-function API is safe (issue 23 item 7), and the Python blocks of README.md and
docs/api.md run as written and print what the model gives.

The README's example once left out ``combustor_length``, ``generator_length`` and
``seed_mass_fraction``; they took 0, and it printed a total Isp of -24.7 s and a slope of 0
instead of 1126.9 s and 140.24 s/T. The checks here compare the printed slope with a
central difference of ``evaluate`` (the exact model, no choke rule), the printed numbers
with ``evaluate``'s own, and the Mach-range and missing-input rules with their errors.
"""

import contextlib
import io
import math
import pickle
import pathlib
import re

import casadi as ca
import numpy as np
import pytest

import mhdscram as ms
from mhdscram import engine
from mhdscram.components.models import SeededConductivity
from mhdscram.engine import DESIGN, design_defaults, engine_function

ROOT = pathlib.Path(__file__).resolve().parents[1]
DOCUMENTS = ("README.md", "docs/api.md")
README_DESIGN = dict(magnetic_field=1.0, load_factor=2.0, generator_angle_deg=3.0)


def blocks(document: str) -> list:
    return re.findall(r"```python\n(.*?)```", (ROOT / document).read_text(), flags=re.S)


@pytest.fixture(scope="module")
def printed():
    """Every document's Python blocks run in a fresh namespace from a clone's root:
    document -> the lines they printed."""
    out = {}
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(ROOT)  # the examples use paths relative to a clone
        for document in DOCUMENTS:
            code = blocks(document)
            assert code, f"{document} has no python block"
            buffer = io.StringIO()
            with contextlib.redirect_stdout(buffer):
                for block in code:
                    exec(compile(block, document, "exec"), {"__name__": "docs"})
            out[document] = buffer.getvalue().splitlines()
    return out


def _numbers(line: str) -> list:
    return [float(v) for v in re.findall(r"-?\d+\.\d+(?:e[-+]?\d+)?", line)]


def _exact_slope(h=1e-4) -> float:
    """d(total Isp)/dB [s/T] at the README's design, M12, by central differences of the
    exact model. h = 1e-4 T: truncation ~h^2 f''' and rounding ~1e-12 s / h both below
    1e-6 s/T, far inside the 0.01 printed."""
    def isp(b):
        return ms.evaluate(12, **{**README_DESIGN, "magnetic_field": b},
                           choke_rule=False).total_isp
    return (isp(1.0 + h) - isp(1.0 - h)) / (2.0 * h)


def test_readme_prints_the_slope_of_the_model(printed):
    """The README's derivative line (its first line of one number): the exact slope
    140.24 s/T, to its printed digits."""
    line = next(line for line in printed["README.md"] if re.fullmatch(r"-?\d+\.\d+", line))
    assert _numbers(line)[0] == pytest.approx(_exact_slope(), abs=0.01)
    assert _numbers(line)[0] == pytest.approx(140.24, abs=0.01)


def test_readme_prints_evaluate_numbers(printed):
    """Its first line: isp, total_isp, total_isp_delivered, electric_power of evaluate."""
    r = ms.evaluate(12, **README_DESIGN)
    expected = [r.isp, r.total_isp, r.total_isp_delivered, r.electric_power]
    assert _numbers(printed["README.md"][0]) == pytest.approx(expected, rel=1e-12)


def test_api_md_prints_base_case_and_the_range_error(printed):
    """docs/api.md's block: the bound and general functions agree with evaluate, a
    missing input takes the base case, and Mach 30 is refused with the range."""
    lines = printed["docs/api.md"]
    total = ms.evaluate(12).total_isp
    assert _numbers(lines[0]) == pytest.approx([total, total], rel=1e-12)
    assert lines[1] == "mach: 30 is outside the range [7, 20]"
    assert _numbers(lines[2])[0] == pytest.approx(_exact_slope(), abs=0.01)


def test_a_left_out_input_takes_the_base_case_never_zero():
    bound = engine_function(12.0)
    partial = float(bound(magnetic_field=1.0, load_factor=2.0,
                          generator_angle_deg=3.0)["total_isp"])
    assert partial == pytest.approx(ms.evaluate(12, **README_DESIGN).total_isp, rel=1e-12)
    assert partial == pytest.approx(1126.87, abs=0.01)  # -24.7 s when the lengths took 0
    defaults = design_defaults(ms.EngineConfig())
    assert [bound.default_in(i) for i in range(len(DESIGN))] == [defaults[k] for k in DESIGN]
    assert defaults["combustor_length"] == 0.5 and defaults["seed_mass_fraction"] == 0.0


def test_the_lengths_default_to_the_configs_geometry():
    geometry = ms.Geometry(combustor_length=0.7, generator_length=0.9)
    defaults = design_defaults(ms.EngineConfig(geometry=geometry))
    assert (defaults["combustor_length"], defaults["generator_length"]) == (0.7, 0.9)
    assert defaults["magnetic_field"] == 0.5 and defaults["load_factor"] == 1.6


def test_the_general_function_with_mach_only_is_the_base_case():
    value = float(engine_function()(mach=10.0)["total_isp"])
    assert math.isfinite(value)
    assert value == pytest.approx(ms.evaluate(10).total_isp, rel=1e-12)


def test_the_general_function_needs_mach():
    with pytest.raises(ms.InputError, match="mach: the general engine function needs"):
        engine_function()(magnetic_field=1.0)


@pytest.mark.parametrize("mach", [30.0, 6.99, 20.01, np.array([10.0, 30.0]), ca.DM(25.0),
                                  float("nan")])
def test_a_mach_number_outside_the_range_is_an_input_error(mach):
    general = engine_function()
    with pytest.raises(ms.InputError, match="^mach: "):
        general(mach=mach)
    with pytest.raises(ms.InputError, match="^mach: "):
        general(mach, *[1.0] * len(DESIGN))


@pytest.mark.parametrize("mach", [30.0, 6.5, "12"])
def test_a_bound_function_outside_the_range_is_an_input_error(mach):
    with pytest.raises(ms.InputError, match="^mach: "):
        engine_function(mach)


def test_a_symbolic_mach_outside_the_range_gives_nan_never_a_number():
    """In a graph the check cannot raise: outputs are NaN past the range (-6180 s with a
    balance residual of 0 at M30 before), the model's numbers inside it."""
    m = ca.MX.sym("m")
    out = engine_function()(mach=m)
    f = ca.Function("f", [m], [out["total_isp"], out["balance_residual"]])
    for outside in (30.0, 6.0):
        assert all(math.isnan(float(v)) for v in f(outside))
    assert float(f(12.0)[0]) == pytest.approx(ms.evaluate(12).total_isp, rel=1e-12)


def _toy_general(config):
    """A cheap stand-in for the engine's general function: its inputs, two outputs."""
    inputs = [ca.MX.sym(k) for k in ("mach", *DESIGN)]
    return ca.Function("toy", inputs, [sum(inputs), inputs[-1]], ["mach", *DESIGN],
                       ["sum", "seed"])


@pytest.mark.parametrize("config", [
    ms.EngineConfig(geometry=ms.Geometry(combustor_length=0.7, generator_length=0.9)),
    ms.EngineConfig(conductivity_model=SeededConductivity())], ids=["geometry", "seeded"])
def test_both_functions_take_the_configs_defaults(config, monkeypatch):
    """The bound and general functions' defaults are design_defaults(config) (the engine
    replaced by a stand-in with its inputs: no build); a seeded plasma's seed fraction has
    none (evaluate refuses a seeded design without seed), so leaving it out is an
    InputError, never 0."""
    monkeypatch.setattr(engine, "_general", _toy_general)
    defaults = design_defaults(config)
    seeded = isinstance(config.conductivity_model, SeededConductivity)
    assert math.isnan(defaults["seed_mass_fraction"]) == seeded
    for f, names in ((engine._bound(12.0, config), DESIGN),
                     (engine._checked_general(config), ("mach", *DESIGN))):
        expected = {"mach": math.nan, **defaults}
        assert np.array_equal([f.default_in(i) for i in range(f.n_in())],
                              [expected[k] for k in names], equal_nan=True)
        given = {"mach": 12.0} if "mach" in names else {}
        if seeded:
            with pytest.raises(ms.InputError, match="^seed_mass_fraction: needs a value"):
                f(**given, magnetic_field=1.0)
            given["seed_mass_fraction"] = 0.01
        assert float(f(**given)["seed"]) == given.get("seed_mass_fraction", 0.0)


def test_a_pickled_engine_function_keeps_its_checks():
    """As Dask or multiprocessing send it: still an EngineFunction, the Mach range checked."""
    general = pickle.loads(pickle.dumps(engine_function()))
    assert isinstance(general, engine.EngineFunction)
    with pytest.raises(ms.InputError, match="^mach: 30 is outside"):
        general(mach=30.0)
    assert float(general(mach=12.0)["total_isp"]) == pytest.approx(ms.evaluate(12).total_isp,
                                                                   rel=1e-12)
