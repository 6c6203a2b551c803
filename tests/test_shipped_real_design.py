"""The shipped real-physics design, designs/seeded_power_m10.yaml (issue 11 item 6), and the
problem file's physics section that sets EngineConfig's options.

The solve test builds the real-physics NLP (minutes on a cold cache) and solves once from
the file's start; benchmarks/bench_real_design.py solves it from ten random starts.
"""

import itertools
from dataclasses import replace
from pathlib import Path

import pytest
import yaml

from mhdscram import evaluate
from mhdscram.components.models import (ConstantConductivity, ContinuousFaraday,
                                         SeededConductivity)
from mhdscram.config import EngineConfig
from mhdscram.design.core import solve
from mhdscram.design.problem import ProblemError, load_problem, problem_from_text
from mhdscram.errors import ModelLimitError

DESIGN = Path(__file__).resolve().parents[1] / "designs" / "seeded_power_m10.yaml"

TEXT = """schema_version: 1
name: t
flight: {mach: 10}
physics: PHYSICS
design_variables:
  magnetic_field: {initial: 1.0, lower: 0.0, upper: 2.5}
objective: {maximize: isp}
"""


def test_the_file_sets_the_real_physics():
    problem = load_problem(DESIGN)
    config = problem.config()
    assert config.chemistry.equilibrium and config.enthalpy == "thermally_perfect"
    assert config.conductivity_model == SeededConductivity("K")
    assert isinstance(config.electrodes, ContinuousFaraday)
    again = problem_from_text(yaml.safe_dump(problem.to_dict()))
    assert again.config() == config


@pytest.mark.parametrize("physics, message", [
    ("{chemistry: equilibrium}", "p.yaml:4: physics: chemistry='equilibrium' needs "
                                 "enthalpy='thermally_perfect'"),
    ("{electrodes: faraday}", "p.yaml:4: physics.electrodes: electrodes must be one of"),
    ("{seed: Na}", "p.yaml:4: physics.seed: seed must be one of"),
    ("{magnet_volume_factor: 0.5}", "p.yaml:4: physics.magnet_volume_factor: "
                                    "magnet_volume_factor must be at least 1"),
    ("{colour: red}", "p.yaml:4: physics.colour: unknown key"),
    ("{hall_parameter_per_tesla: -1}", "p.yaml:4: physics.hall_parameter_per_tesla: "
                                       "hall_parameter_per_tesla must be a finite number >= 0"),
    ("{hall_parameter_per_tesla: fast}", "p.yaml:4: physics.hall_parameter_per_tesla: "
                                         "hall_parameter_per_tesla must be a finite number"),
    ("{conductivity_model: seeded, hall_parameter_per_tesla: 1}",
     "p.yaml:4: physics.hall_parameter_per_tesla: hall_parameter_per_tesla sets beta = mu_e B "
     "of conductivity_model 'constant' only"),
])
def test_bad_physics_is_one_line_naming_the_key(physics, message):
    with pytest.raises(ProblemError) as error:
        problem_from_text(TEXT.replace("PHYSICS", physics), "p.yaml")
    assert len(error.value.lines()) == 1 and error.value.lines()[0].startswith(message)


def test_the_hall_parameter_per_tesla_key_sets_the_constant_mobility():
    problem = problem_from_text(TEXT.replace(
        "PHYSICS", "{electrodes: continuous_faraday, hall_parameter_per_tesla: 2.0}"))
    assert problem.config().conductivity_model == ConstantConductivity(2.0)
    assert problem.config() == EngineConfig(electrodes="continuous_faraday",
                                            conductivity_model=ConstantConductivity(2.0),
                                            hall_parameter_per_tesla=2.0)
    again = problem_from_text(yaml.safe_dump(problem.to_dict()))
    assert again.config() == problem.config()


@pytest.fixture(scope="module")
def optimum():
    problem = load_problem(DESIGN)
    return problem, solve(problem)


def test_the_optimum_is_feasible_and_not_on_every_bound(optimum):
    problem, result = optimum
    assert result.success and result.feasible_exact
    e = result.engine
    # the exact re-check of the smooth model's optimum: its softened kinks move the
    # channel's inlet area a little (measured: stored energy 3.8e-6 over the cap)
    assert e.electric_power >= 1e6 * (1 - 1e-5)
    assert e.magnet_stored_energy <= 2e5 * (1 + 1e-5)
    on_bound = [v.name for v in problem.design_variables
                if min(result.design[v.name] - v.lower, v.upper - result.design[v.name])
                < 1e-3 * (v.upper - v.lower)]
    assert "magnetic_field" not in on_bound and "load_factor" not in on_bound


def test_the_coarse_march_moves_no_figure_of_merit(optimum):
    """The file marches combustor and generator in 50 RK4 steps: at its optimum every figure
    of merit is within 1e-4 (0.01 %) of the default 200-step march (measured: 3.7e-5 in the
    delivered power, 2e-6 or less in the others)."""
    problem, result = optimum
    assert problem.config().generator_steps == problem.config().combustor_steps == 50
    fine = evaluate(10.0, choke_rule=False, config=replace(
        problem.config(), combustor_steps=200, generator_steps=200), **result.design)
    for name in ("isp", "total_isp", "electric_power", "magnet_stored_energy",
                 "max_hall_parameter", "max_temperature", "min_mach_generator"):
        assert getattr(result.engine, name) == pytest.approx(getattr(fine, name), rel=1e-4), name


def _grid_isp(design):
    """Exact Isp of a grid point, or None if it violates a constraint or chokes."""
    problem = load_problem(DESIGN)
    try:
        e = evaluate(10.0, choke_rule=False, config=problem.config(), **design)
    except ModelLimitError:
        return None
    ok = (e.electric_power >= 1e6 and e.magnet_stored_energy <= 2e5
          and e.max_hall_parameter <= 3.0 and e.max_temperature <= 3500.0
          and e.min_mach_combustor >= 1.1 and e.min_mach_generator >= 1.02)
    return e.isp if ok else None


def test_the_optimum_beats_a_grid_of_exact_evaluations(optimum):
    """A coarse grid (both ends or the middle of each box side, where the optimum's free
    variables are not): 48 exact evaluations, about 25 s warm. The optimum must be at
    least as good as every feasible grid point, and some grid point must be feasible."""
    _, result = optimum
    grid = itertools.product((0.5, 1.0, 2.0), (1.3, 2.0), (0.0, 10.0), (0.001, 0.01),
                             (1.0, 2.0))
    names = ("magnetic_field", "load_factor", "generator_angle_deg", "seed_mass_fraction",
             "generator_length")
    values = [_grid_isp(dict(zip(names, point))) for point in grid]
    feasible = [v for v in values if v is not None]
    assert feasible
    assert result.engine.isp >= max(feasible)
