"""Robust optimisation (issue 9 item 1): small design problems, each checked against an
exhaustive search of the exact model.

Every problem starts from a feasible design and must (1) solve, (2) be feasible in the
exact model (``mhdscram.evaluate``, thesis switches, no choke bumps) and (3) be at least as
good as the best feasible design an exhaustive search of the exact model finds.

The search: a coarse grid over the design box (1 variable: 26 points; 2: 11 x 11; 3:
7 x 7 x 7), then a compass search from the best grid point on the exact model (steps of
half a grid cell, halved until they are 1/1000 of the box: 0.0025 T, 0.002 in eta,
0.015 deg). It finds the exact model's constrained optimum to about the last step, so a
solver that stops short by more than the tolerance below fails (a bound 2 % too tight
does: see the closing note of issue 9).

Tolerances, from measurements:

- feasibility in the exact model: each bound within 1e-4 of its value (0.35 K on 3500 K,
  1e-4 in Mach, 100 W per MW). The smooth model IPOPT sees moves a temperature-limited
  optimum by at most 0.35 K (``test_smooth_and_exact_models_agree_at_fixed_designs``).
- objective: the optimiser's design is optimal for the smooth model, the search's for the
  exact one. If J_s and J_e are the two objectives, J_e(x_opt) >= J_s(x_opt) - g_opt >=
  J_s(x_search) - g_opt >= J_e(x_search) - g_search - g_opt, with g = |J_s - J_e| at each
  design (up to 4.5e-4 relative where the smooth kinks matter, near 1e-6 elsewhere). The
  allowed shortfall is g_opt + g_search, plus 1e-5 relative for IPOPT's tolerance (1e-6)
  and the search's last step; nothing else.
"""

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import pytest
import yaml

import mhdscram as ms
from exhaustive import feasible, grid_and_compass

BOX = {"magnetic_field": (0.0, 2.5), "load_factor": (1.0, 3.0),
       "generator_angle_deg": (0.0, 15.0), "combustor_angle_deg": (0.0, 5.0),
       "seed_mass_fraction": (1e-4, 0.03)}
BASE = {"magnetic_field": 0.5, "load_factor": 1.6, "generator_angle_deg": 0.0,
        "conductivity": 100.0, "combustor_angle_deg": 0.0}
GRID_POINTS = {1: 26, 2: 11, 3: 7}
FEASIBILITY = 1e-4
SLACK = 1e-5


@dataclass(frozen=True)
class Case:
    name: str
    mach: float
    enthalpy: str
    variables: tuple
    objective: str
    constraints: dict = field(default_factory=dict)  # name -> (lower, upper)
    start: dict = field(default_factory=dict)
    fixed: dict = field(default_factory=dict)  # inputs held at other than BASE
    box: dict = field(default_factory=dict)  # bounds other than BOX
    physics: dict = field(default_factory=dict)  # EngineConfig options beyond the enthalpy

    def bounds(self, name) -> tuple:
        return self.box.get(name, BOX[name])

    @property
    def base(self) -> dict:
        return {**BASE, **self.fixed}

    def yaml_text(self) -> str:
        start = {**self.base, **self.start}
        data = {
            "schema_version": 1, "name": self.name, "flight": {"mach": self.mach},
            "physics": {"enthalpy": self.enthalpy, **self.physics},
            "fixed": {k: v for k, v in self.base.items() if k not in self.variables},
            "design_variables": {v: {"initial": start[v], "lower": self.bounds(v)[0],
                                     "upper": self.bounds(v)[1]} for v in self.variables},
            "objective": {"maximize": self.objective},
            "constraints": {k: {side: value for side, value in zip(("lower", "upper"), b)
                                if value is not None} for k, b in self.constraints.items()},
        }
        return yaml.safe_dump(data, sort_keys=False)

    def config(self, formulation) -> ms.EngineConfig:
        return ms.EngineConfig(enthalpy=self.enthalpy, formulation=formulation, **self.physics)

    def __hash__(self):
        return hash(self.name)


T_LIMIT = {"max_temperature": (None, 3500.0)}
CASES = [
    # the issue's case: field alone at M8 from 0.5 T (it ran off to 2.18 T, M 0.09)
    Case("m8-field-total", 8, "thesis", ("magnetic_field",), "total_isp"),
    Case("m8-field-total-near-choke", 8, "thesis", ("magnetic_field",), "total_isp",
         start={"magnetic_field": 1.5}),
    # without the sonic floor's NaN these two ended at 0.25 T after 200 iterations and at a
    # choked 1.86 T ("infeasible", objective -675734)
    Case("m8-field-total-from-1T", 8, "thesis", ("magnetic_field",), "total_isp",
         start={"magnetic_field": 1.0}),
    Case("m8-field-total-eta2", 8, "thesis", ("magnetic_field",), "total_isp",
         fixed={"load_factor": 2.0}),
    # the multi-point design's M8 point (angle box 0-30 deg): its optimum sits on the
    # choking limit, where trial steps cross M = 1 (too small a CHOKED_MARGIN stalls it)
    Case("m8-all-total-wide-angle", 8, "thesis",
         ("magnetic_field", "load_factor", "generator_angle_deg"), "total_isp", T_LIMIT,
         box={"generator_angle_deg": (0.0, 30.0)}),
    Case("m8-field-load-power", 8, "thesis", ("magnetic_field", "load_factor"),
         "electric_power", T_LIMIT),
    Case("m8-angle-field-delivered", 8, "thesis", ("generator_angle_deg", "magnetic_field"),
         "total_isp_delivered", {"electric_power": (1.0e6, None)}, {"magnetic_field": 1.0}),
    Case("m10-field-load-total", 10, "thermally_perfect", ("magnetic_field", "load_factor"),
         "total_isp"),
    Case("m10-field-isp-power", 10, "thermally_perfect", ("magnetic_field",), "isp",
         {"electric_power": (2.0e6, None)}, {"magnetic_field": 1.5}),
    Case("m10-all-isp-power", 10, "thesis",
         ("magnetic_field", "load_factor", "generator_angle_deg"), "isp",
         {"electric_power": (1.0e6, None), **T_LIMIT}, {"magnetic_field": 1.0}),
    Case("m10-angle-isp", 10, "thesis", ("generator_angle_deg",), "isp"),
    Case("m12-field-angle-total", 12, "thesis", ("magnetic_field", "generator_angle_deg"),
         "total_isp", {"max_temperature": (None, 3400.0)}),
    Case("m12-load-total", 12, "thesis", ("load_factor",), "total_isp"),
    Case("m12-all-power", 12, "thesis",
         ("magnetic_field", "load_factor", "generator_angle_deg"), "electric_power", T_LIMIT),
    Case("m14-field-power", 14, "thermally_perfect", ("magnetic_field",), "electric_power",
         {"max_temperature": (None, 4000.0)}),
    Case("m14-all-total", 14, "thermally_perfect",
         ("magnetic_field", "load_factor", "generator_angle_deg"), "total_isp"),
    Case("m14-field-load-delivered", 14, "thermally_perfect", ("magnetic_field", "load_factor"),
         "total_isp_delivered", {"electric_power": (1.0e7, None),
                                 "max_temperature": (None, 3900.0)}, {"magnetic_field": 1.0}),
]


def _evaluate(case, design: dict, formulation="exact"):
    return ms.evaluate(case.mach, **{**case.base, **design}, choke_rule=False,
                       config=case.config(formulation))


def _exact(case, point):
    """The objective at ``point`` (a tuple in case.variables' order), -inf if infeasible."""
    try:
        r = _evaluate(case, dict(zip(case.variables, point)))
    except ms.ModelLimitError:
        return -np.inf
    return getattr(r, case.objective) if feasible(r, case.constraints) else -np.inf


def _gap(case, design: dict):
    """|smooth - exact| objective at a design."""
    return abs(getattr(_evaluate(case, design, "smooth"), case.objective)
               - getattr(_evaluate(case, design), case.objective))


@lru_cache(maxsize=None)
def search(case):
    """(best objective, design) of the exact model: grid, then compass search."""
    best, x = grid_and_compass(lambda p: _exact(case, p),
                               [case.bounds(v)[0] for v in case.variables],
                               [case.bounds(v)[1] for v in case.variables],
                               GRID_POINTS[len(case.variables)])
    assert np.isfinite(best), f"{case.name}: no feasible grid point"
    return best, dict(zip(case.variables, x))


@lru_cache(maxsize=None)
def solve(case, tmp_dir):
    path = tmp_dir / f"{case.name}.yaml"
    path.write_text(case.yaml_text())
    return ms.optimise(ms.load_problem(path))


@pytest.fixture(scope="module")
def tmp_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("robust")


def _start_value(case):
    start = {**case.base, **case.start}
    return _exact(case, tuple(start[v] for v in case.variables))


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_solves_feasibly_and_beats_the_exhaustive_search(case, tmp_dir):
    assert np.isfinite(_start_value(case)), "start"
    r = solve(case, tmp_dir)
    assert not r.restored_start
    _check_against_search(case, r)


# Starts that have choked: the guarded model gives NaN there, so the solve first runs the
# same problem without the NaN guard (whose floored numbers violate the Mach limits) and
# starts from its end point. Thesis gas at M8 chokes at 2.4 T with theta_M = 0; the thermally
# perfect gas chokes in the combustor at theta_B = 0 for every field.
CHOKED_STARTS = [
    Case("m8-field-angle-choked-start", 8, "thesis",
         ("magnetic_field", "generator_angle_deg"), "total_isp",
         start={"magnetic_field": 2.4}),
    Case("m8-angles-choked-combustor", 8, "thermally_perfect",
         ("combustor_angle_deg", "generator_angle_deg"), "isp"),
]


@pytest.mark.parametrize("case", CHOKED_STARTS, ids=[c.name for c in CHOKED_STARTS])
def test_a_choked_start_is_moved_out_of_the_choked_region(case, tmp_dir):
    assert _start_value(case) == -np.inf, "the start must choke for this test"
    r = solve(case, tmp_dir)
    assert r.restored_start
    _check_against_search(case, r)


def _check_against_search(case, r):
    assert r.success, r.status
    assert r.engine is not None, r.exact_error
    assert feasible(r.engine, case.constraints, FEASIBILITY)
    best, at = search(case)
    found = getattr(r.engine, case.objective)
    allowed = _gap(case, r.design) + _gap(case, at) + SLACK * abs(best)
    print(f"{case.name}: {r.iterations} iterations, {sum(r.timings.values()):.1f} s, "
          f"objective {found:.8g} vs search {best:.8g} (allowed shortfall {allowed:.3g})")
    assert found >= best - allowed, (found, best, allowed, at, r.design)


def test_the_issue_case_stops_at_the_real_optimum(tmp_dir):
    """Field alone at M8 (issue 9): 1.40 T, 1837.85 s, generator Mach 1.12, < 40 iterations."""
    r = solve(CASES[0], tmp_dir)
    assert r.design["magnetic_field"] == pytest.approx(1.40, abs=0.01)
    assert r.engine.total_isp == pytest.approx(1837.85, abs=0.05)
    assert r.engine.min_mach_generator == pytest.approx(1.12, abs=0.01)
    assert r.iterations < 40


@pytest.mark.parametrize("mach, enthalpy, design", [
    (8, "thesis", dict(magnetic_field=1.4)),
    (12, "thesis", dict(magnetic_field=1.85, generator_angle_deg=15.0)),
    (14, "thermally_perfect", dict(magnetic_field=2.3, load_factor=3.0,
                                   generator_angle_deg=6.9)),
])
def test_smooth_and_exact_models_agree_at_fixed_designs(mach, enthalpy, design):
    """The smooth formulation's softened kinks (50 K Cp blend, 10 K wall-heat clip, 5 K
    cooling saturation, 0.005 sonic floor) move the figures of merit by <= 5e-4 relative
    and the peak temperature by <= 0.4 K. Measured: 4.5e-4 (isp), 1.7e-4 (total Isp) and
    0.35 K at the M12 design, 8e-5 and 0.32 K at M14, < 2e-5 and 0.006 K at M8."""
    exact = ms.evaluate(mach, **{**BASE, **design}, choke_rule=False,
                        config=ms.EngineConfig(enthalpy=enthalpy))
    smooth = ms.evaluate(mach, **{**BASE, **design}, choke_rule=False,
                         config=ms.EngineConfig(enthalpy=enthalpy, formulation="smooth"))
    for name in ("isp", "total_isp", "total_isp_delivered", "electric_power", "thrust"):
        assert getattr(smooth, name) == pytest.approx(getattr(exact, name), rel=5e-4), name
    assert abs(smooth.max_temperature - exact.max_temperature) <= 0.4
    assert abs(smooth.total_isp / exact.total_isp - 1.0) > 1e-7  # two models, not one


# --- the real-physics options (issue 11 item 3) -------------------------------------------
# The same checks with the Hall current and the seeded plasma. Lean: one or two variables
# each, because every real-physics configuration compiles its own engine and NLP (measured
# cold, load 4-5: 38 s and 131 s for the two cases). Shifting equilibrium is checked the
# same way by tests/test_shipped_real_design.py (the shipped design's solve against a grid
# of exact evaluations); a case of its own here (M10, thermally perfect, B alone, max Isp
# with >= 2 MW, from 1.5 T) passed in 7 iterations but took 369 s cold, most of it the NLP
# build, too much of the suite's time.

REAL_CASES = [
    # continuous Faraday electrodes, constant sigma, beta = 1/T x B: the Hall current makes a
    # strong field cost power (sigma / (1 + beta^2)); the Hall-parameter bound is active
    Case("m10-continuous-field-load-power", 10, "thesis", ("magnetic_field", "load_factor"),
         "electric_power", {"max_hall_parameter": (None, 2.0)},
         physics={"electrodes": "continuous_faraday", "hall_parameter_per_tesla": 1.0}),
    # frozen gas, K-seeded plasma: more seed conducts more (the power floor wants it), and
    # costs Isp (its mass, and the energy the stronger generator takes): an interior seed.
    # Thermally perfect: sigma follows T steeply, and the thesis enthalpy's 50 K Cp blend
    # moves the smooth model's power by 2.2e-4 of the exact one's, past the 1e-4 above
    Case("m10-seeded-seed-total", 10, "thermally_perfect", ("seed_mass_fraction",), "total_isp",
         {"electric_power": (2.0e6, None)},
         fixed={"seed_mass_fraction": 0.01, "magnetic_field": 1.0},
         physics={"conductivity_model": "seeded"}),
]


@pytest.mark.parametrize("case", REAL_CASES, ids=[c.name for c in REAL_CASES])
def test_real_physics_solves_feasibly_and_beats_the_exhaustive_search(case, tmp_dir):
    assert np.isfinite(_start_value(case)), "start"
    r = solve(case, tmp_dir)
    _check_against_search(case, r)
