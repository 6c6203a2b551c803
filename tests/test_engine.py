"""The whole engine: headline results, energy accounting, convergence, gradients, limits."""

import json
import math
import pathlib
import sys

import casadi as ca
import numpy as np
import pytest

import mhdscram as ms
from conftest import printed_tolerance
from mhdscram.studies import validation
from mhdscram.config import EngineConfig
from mhdscram.engine import BASE_CASE, DESIGN, engine_function, flowpath, outputs


@pytest.fixture(scope="module")
def base8():
    return ms.evaluate(8)


HEADLINE_LIMITS = {  # (row label start, column): this test's own allowance
    ("MHD Isp penalty", "M8"): 1e-2, ("MHD Isp penalty", "M16"): 1e-2,
    ("no-MHD Isp below", "smallest"): 1e-2, ("no-MHD Isp below", "largest"): 1e-2,
    ("thermal balancing", "|Isp - Isp_bal| below M13 [s]"): 1e-6,  # s, absolute
    ("thermal balancing", "penalty at M16 [% of eq. 6.1 ideal]"): 2e-2,
    ("combustor never opens", "largest theta_B [deg]"): 1e-9,  # deg, absolute
}
REFERENCE_LIMIT = 2e-3
"""The Isp rows against the independent re-implementation: 0.2%."""


def _headline_allowance(row, cell):
    if "independent re-implementation" in row.label:
        limit = REFERENCE_LIMIT
    else:
        limit = next(v for (label, column), v in HEADLINE_LIMITS.items()
                     if row.label.startswith(label) and cell.column == column)
    return limit if cell.absolute else printed_tolerance(cell.thesis, limit)


def test_section_5_headline_results():
    """Penalty 26.4 s at M8 and 108 s at M16 (1%), gap to ideal 2615-2746 s (1%),
    no balance effect below M13, ~4.3% of ideal at M16 (2%), combustor never opens; the
    Isp rows against the independent re-implementation (0.2%). Each cell within this
    test's own limit, and ``validate`` judging it by that limit (a loosened tolerance in
    the module fails here)."""
    table = validation.headline()
    failures = [f"{row.label}: {c.column} ref {c.thesis} ours {c.ours:.6g}"
                for row in table.rows for c in row.cells
                if not c.error <= _headline_allowance(row, c)]
    loose = [f"{row.label}: {c.column} allows {c.allowed:.3g}"
             for row in table.rows for c in row.cells
             if c.allowed != pytest.approx(_headline_allowance(row, c), rel=1e-12)]
    assert not failures, "\n".join(failures)
    assert not loose, "\n".join(loose)
    assert table.ok and len(table.rows) == 8


def test_lorentz_over_electric_power_is_the_load_factor():
    for eta in (1.2, 1.6, 2.5):
        r = ms.evaluate(10, load_factor=eta, magnetic_field=1.0)
        assert r.lorentz_power / r.electric_power == pytest.approx(eta, rel=1e-12)


@pytest.mark.parametrize("mach, field", [(8.0, 0.5), (13.0, 1.2)])
def test_generator_energy_balance(mach, field):
    """mdot (ht_in - ht_out) of the generator = delivered power + wall heat."""
    design = dict(BASE_CASE, magnetic_field=field)
    path = flowpath(mach, design)
    gen = path.generator

    def total_enthalpy(s):
        return s.gas.h(s.temperature) + 0.5 * s.velocity**2

    mdot = path.mixer.mass_flow
    drop = mdot * (total_enthalpy(gen.inflow) - total_enthalpy(gen.outflow))
    delivered = -mdot * gen.integral("em_heat")
    wall = -mdot * gen.integral("wall_heat")
    assert drop == pytest.approx(delivered + wall, rel=1e-9)
    assert delivered > 0 and wall > 0


def test_delivered_power_peaks_at_load_factor_two():
    """sigma u B^2 (1/eta - 1/eta^2) is largest at eta = 2 (docs/model-notes.md, Performance)."""
    powers = {eta: ms.evaluate(8, load_factor=eta).electric_power for eta in (1.6, 2.0, 2.5)}
    assert powers[2.0] > powers[1.6] and powers[2.0] > powers[2.5]


def test_thesis_power_accounting_overstates_total_isp(base8):
    assert base8.total_isp > base8.isp + base8.mhd_isp_delivered
    assert base8.total_isp_delivered < ms.evaluate(8, mhd=False).isp  # MHD costs thrust


@pytest.mark.parametrize("mach", [8.0, 16.0])
def test_step_refinement(mach):
    """Figures of merit at the default steps are within 0.05% of twice the steps."""
    coarse = ms.evaluate(mach, config=EngineConfig())
    fine = ms.evaluate(mach, config=EngineConfig().with_steps(2.0))
    for name in ("isp", "mhd_isp", "total_isp", "thrust", "electric_power", "isp_balanced"):
        assert getattr(coarse, name) == pytest.approx(getattr(fine, name), rel=5e-4), name


@pytest.mark.parametrize("formulation", ["exact", "smooth"])
def test_total_isp_gradient_matches_finite_differences(formulation):
    f = engine_function(8.0, EngineConfig(formulation=formulation))
    x = ca.MX.sym("x", len(DESIGN))
    total = f(*[x[i] for i in range(len(DESIGN))])[f.index_out("total_isp")]
    jac = ca.Function("j", [x], [ca.jacobian(total, x)])
    value = ca.Function("v", [x], [total])
    x0 = np.array([dict(BASE_CASE, generator_angle_deg=2.0)[k] for k in DESIGN])
    analytic = np.array(jac(x0)).ravel()
    for i, h in [(0, 1e-4), (1, 1e-4), (3, 1e-4)]:  # field, load factor, generator angle
        step = np.zeros(len(DESIGN))
        step[i] = h
        numeric = (float(value(x0 + step)) - float(value(x0 - step))) / (2 * h)
        assert analytic[i] == pytest.approx(numeric, rel=1e-5), DESIGN[i]


@pytest.mark.parametrize("mach, kw", [(8.0, {}), (12.0, {"load_factor": 3.0}),
                                      (16.0, {"magnetic_field": 1.0})])
def test_thermal_balance_converges_far_below_the_thesis_stop(mach, kw):
    r = ms.evaluate(mach, **kw)
    out = engine_function(mach).call({k: getattr(r, k) for k in DESIGN})
    # two rounds of passes and Aitken's extrapolation: 1e-6 K, the thesis stops at 1e-3 T
    assert abs(float(out["balance_residual"])) < 1e-6


KINKED = {"magnetic_field": 2.5, "load_factor": 1.2242773504409152, "generator_angle_deg": 15.0}
"""An M12 design (a trade-off front's point) where the cooling cascade's map has a kink
near its root: two rounds of Aitken's extrapolation leave 0.012 K."""


def test_a_balance_two_rounds_leave_short_is_evaluated_again_with_more():
    from mhdscram import engine

    design = {**BASE_CASE, **KINKED}
    two = engine_function(12.0).call(design)
    assert abs(float(two["balance_residual"])) > engine.BALANCE_TOLERANCE  # the case's point
    r = ms.evaluate(12.0, choke_rule=False, **KINKED)  # two rounds, then the retry
    from mhdscram.analysis import _call

    four = engine.packed_engine_function(EngineConfig(), engine.BALANCE_RETRY_ROUNDS)
    more, holds = _call(four, 12.0, design)
    assert holds and abs(more["balance_residual"]) < 1e-9
    assert r.total_isp == more["total_isp"] and r.electric_power == more["electric_power"]
    # the 0.012 K left by two rounds moves the total Isp by 2.2e-6 relative (measured)
    assert float(two["total_isp"]) == pytest.approx(r.total_isp, rel=1e-5)


NEAR_CHOKE = {"magnetic_field": 3.0, "generator_angle_deg": 1.25}
"""An M10 design whose generator runs down to Mach 1.03: the cascade's map is strongly
curved and two rounds leave 1.8e-4 K (review of the coarse first round)."""


def test_a_near_choke_balance_is_evaluated_again_to_the_accuracy():
    from mhdscram import engine
    from mhdscram.analysis import _call

    design = {**BASE_CASE, **NEAR_CHOKE}
    two = engine_function(10.0).call(design)
    residual = abs(float(two["balance_residual"]))
    assert engine.BALANCE_ACCURACY < residual < engine.BALANCE_TOLERANCE  # the case's point
    assert 1.0 < float(two["min_mach_generator"]) < 1.05
    r = ms.evaluate(10.0, choke_rule=False, **NEAR_CHOKE)
    four, holds = _call(engine.packed_engine_function(EngineConfig(),
                                                      engine.BALANCE_RETRY_ROUNDS), 10.0, design)
    assert holds and abs(four["balance_residual"]) < 1e-9
    assert r.electric_power == four["electric_power"]  # evaluate took the second call
    # what the second call corrects: 2.4e-5 relative in the delivered power (measured)
    assert abs(float(two["electric_power"]) / r.electric_power - 1.0) > 1e-5


def test_a_choked_call_is_not_repeated(monkeypatch):
    """The retry is for a slow balance of a supersonic flow: at M8 the thermally perfect
    combustor chokes at theta_B = 0, and that call is made once (the choke rule then
    opens the combustor)."""
    from mhdscram import analysis

    calls = []
    real = analysis._call

    def counted(*args):
        calls.append(args[0])
        return real(*args)
    monkeypatch.setattr(analysis, "_call", counted)
    config = EngineConfig(enthalpy="thermally_perfect")
    out, holds = analysis._call_converged(config, 8.0, dict(BASE_CASE))
    assert not holds and len(calls) == 1
    assert min(out["min_mach_combustor"], out["min_mach_generator"]) <= 1.0


def test_the_coarse_round_keeps_a_coarser_march_and_falls_back_on_no_number():
    from mhdscram import engine

    passes = []

    def injection(t, march_steps):
        passes.append(march_steps)
        return math.nan if march_steps is not None else 300.0 + 0.1 * (t - 300.0)
    assert engine.balance_temperature(injection, 2) == pytest.approx(300.0, abs=1e-9)
    assert passes == [engine.BALANCE_COARSE_STEPS] * 2 + [None] * 2
    fine = engine.balance_fixed_point(lambda t: injection(t, None), 1)
    assert engine.balance_temperature(injection, 2) == fine  # from the 500 K guess
    # the coarse round marches at most 50 steps: a 30-step combustor keeps its own
    config = EngineConfig(combustor_steps=30, generator_steps=200)
    intake = engine.inlet_for(12.0, config)[1]
    _, burner, gen, _ = engine.hot_section(intake.exit, intake.mass_flow, dict(BASE_CASE),
                                           500.0, config, engine.BALANCE_COARSE_STEPS)
    assert burner.row("x").size == 31 and gen.row("x").size == 51


def test_a_march_of_any_step_count_uses_the_same_compiled_step():
    from mhdscram.flow import quasi1d as q1d

    def rhs(y, p):
        return q1d.Rates(q1d.Sources(force=-p[0] * y[0]), _Air())

    built = q1d.build_march("decay", rhs, 1)
    a, b = built(10), built(40)
    assert built(10) is a  # kept
    # the same step object (hash: the underlying function) inside both marches
    assert hash(a.find_function("decay_rk4")) == hash(b.find_function("decay_rk4")) \
        == hash(built.step)
    y0 = [1000.0, 300.0, 1e5, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    coarse, fine = (q1d.march(built, y0, 1.0, n, [0.1]) for n in (10, 40))
    assert coarse.shape == (q1d.N_STATE, 11) and fine.shape == (q1d.N_STATE, 41)
    assert coarse[0, -1] == pytest.approx(fine[0, -1], rel=1e-4)


class _Air:
    """A calorically perfect gas for the march test (Cp 1004.5, R 287)."""

    R = 287.0

    @staticmethod
    def dh_dT(T):
        return 1004.5 + 0.0 * T


def test_every_input_derivative_matches_central_differences():
    """Through the balance's implicit derivative at its converged fixed point: exact
    up to terms of the order of the residual (1e-6 K), so to 1e-6 relative here."""
    f = engine_function(config=EngineConfig())
    x = ca.MX.sym("x", 1 + len(DESIGN))
    outs = f(*[x[i] for i in range(1 + len(DESIGN))])
    names = ("total_isp", "fuel_injection_temperature", "electric_power")
    y = ca.vertcat(*[outs[f.index_out(n)] for n in names])
    jac = ca.Function("j", [x], [ca.jacobian(y, x)])
    value = ca.Function("v", [x], [y])
    x0 = np.array([11.0] + [dict(BASE_CASE, generator_angle_deg=1.0, magnetic_field=0.8,
                                 combustor_angle_deg=0.5)[k] for k in DESIGN])
    analytic = np.array(jac(x0))
    for i, name in enumerate(("mach",) + DESIGN):
        # the seed enters every Isp as 1 / (fuel + Y / (1 - Y) mdot): curved on the scale
        # of the fuel's mass fraction (0.03), so its difference step is smaller
        h = 1e-6 if name == "seed_mass_fraction" else 1e-4 * max(abs(x0[i]), 1.0)
        step = np.zeros_like(x0)
        step[i] = h
        numeric = (np.array(value(x0 + step)) - np.array(value(x0 - step))).ravel() / (2 * h)
        for k, out in enumerate(names):
            scale = max(abs(numeric[k]), 1e-3 * np.max(np.abs(analytic[k])))
            assert abs(analytic[k, i] - numeric[k]) <= 1e-6 * scale + 1e-9, (name, out)


def test_float_path_equals_the_casadi_function():
    design = dict(BASE_CASE, magnetic_field=1.1, generator_angle_deg=1.5)
    floats = outputs(flowpath(11.0, design), EngineConfig())
    symbolic = engine_function(11.0).call(design)
    for name in ("isp", "total_isp", "thrust", "electric_power", "min_mach_generator"):
        assert float(symbolic[name]) == pytest.approx(float(floats[name]), rel=1e-12)


@pytest.mark.parametrize("kw, angle", [({"magnetic_field": 2.0}, 2.6),
                                       ({"magnetic_field": 2.5}, 7.4),
                                       ({"conductivity": 1000.0}, 0.4)])
def test_generator_choke_rule_angles(kw, angle):
    r = ms.evaluate(8, **kw)
    assert r.generator_angle_deg == pytest.approx(angle, abs=1e-9)
    assert r.min_mach_generator >= 1.02


def test_choke_beyond_repair_is_a_model_limit():
    with pytest.raises(ms.ModelLimitError, match="generator.*cannot be unchoked"):
        ms.evaluate(8, magnetic_field=2.5, conductivity=500.0, load_factor=3.0)


def test_choking_without_the_rule_is_a_model_limit_not_a_number():
    with pytest.raises(ms.ModelLimitError) as info:
        ms.evaluate(8, magnetic_field=2.5, choke_rule=False)
    assert info.value.component == "generator" and "chokes" in info.value.reason


def test_no_mhd_is_the_limit_of_a_vanishing_field():
    """mhd=False (B = 0 whatever B is given) is the B -> 0 limit of the generator: its Isp
    differs from B = 1 mT's by the B^2-scaled MHD loss (~2e-7 relative, the base case's
    loss times (1 mT / 0.5 T)^2), it delivers and takes no power, and its generator is a
    plain duct whose total-enthalpy drop is the wall heat alone."""
    off = ms.evaluate(12, magnetic_field=2.5, mhd=False)
    weak = ms.evaluate(12, magnetic_field=1e-3)
    base = ms.evaluate(12)
    loss = (off.isp - base.isp) * (1e-3 / 0.5) ** 2
    assert off.isp - weak.isp == pytest.approx(loss, rel=0.05)
    assert off.magnetic_field == 0.0 and not off.mhd
    assert off.electric_power == 0.0 and off.lorentz_power == 0.0 and off.mhd_isp == 0.0
    assert off.total_isp == off.isp
    path = flowpath(12.0, dict(BASE_CASE, magnetic_field=0.0))
    gen, mdot = path.generator, path.mixer.mass_flow
    drop = mdot * (gen.inflow.gas.h(gen.inflow.temperature) + 0.5 * gen.inflow.velocity**2
                   - gen.outflow.gas.h(gen.outflow.temperature) - 0.5 * gen.outflow.velocity**2)
    assert drop == pytest.approx(-mdot * gen.integral("wall_heat"), rel=1e-9)


@pytest.mark.parametrize("kw, field", [({"load_factor": 0.9}, "load_factor"),
                                       ({"conductivity": -1.0}, "conductivity"),
                                       ({"magnetic_field": -0.1}, "magnetic_field"),
                                       ({"generator_angle_deg": 50.0}, "generator_angle_deg"),
                                       ({"magnetic_field": float("nan")}, "magnetic_field"),
                                       ({"magnetic_field": float("nan"), "mhd": False},
                                        "magnetic_field")])
def test_bad_inputs_name_the_field(kw, field):
    with pytest.raises(ms.InputError) as info:
        ms.evaluate(8, **kw)
    assert info.value.field == field


def test_mach_outside_the_model_range_and_wrong_types():
    with pytest.raises(ms.InputError, match="mach"):
        ms.evaluate(3.0)
    with pytest.raises(ms.InputError, match="mach: must be a finite number"):
        ms.evaluate("8")
    with pytest.raises(ms.InputError, match="magnetic_field"):
        ms.evaluate(8, magnetic_field=None)
    with pytest.raises(ms.InputError, match="magnetic_field"):
        ms.evaluate(8, magnetic_field=1e6)
    assert ms.evaluate(np.float64(8.0), load_factor=np.int64(2)).load_factor == 2


def test_flight_mach_range_is_where_the_engine_can_run():
    """MACH_RANGE is 7-20 (docs/model-notes.md, Flight Mach range): at M6.5 the combustor
    chokes 0.135 m in and opening it does not move the choke point, so the choke rule
    stalls (the range check keeps evaluate from getting there: the rule is called
    directly); at M7 the rule opens it to 4.4 deg; M20 still runs. (The marched profile of
    a choked flowpath is no evidence: its thermal balance has no root, and where its
    passes stop depends on the iteration.)"""
    from mhdscram.analysis import _solve_with_choke_rule

    assert ms.MACH_RANGE == (7.0, 20.0)
    with pytest.raises(ms.InputError, match="mach"):
        ms.evaluate(6.9)
    with pytest.raises(ms.ModelLimitError, match=r"combustor \(x = 0\.1350 m .*cannot be "
                                                 "unchoked"):
        _solve_with_choke_rule(6.5, dict(BASE_CASE), EngineConfig())
    assert ms.evaluate(7.0).combustor_angle_deg == pytest.approx(4.4, abs=1e-9)
    assert math.isfinite(ms.evaluate(20.0).isp)


def test_result_is_plain_finite_data(base8):
    data = json.loads(json.dumps(base8.to_dict()))
    assert set(data["stations"]) >= {"freestream", "inlet_shock1", "inlet_exit",
                                     "combustor_entry", "combustor_exit", "generator_exit",
                                     "nozzle_exit"}
    for station in data["stations"].values():
        assert set(station) >= {"mach", "pressure", "temperature", "velocity", "density",
                                "total_pressure", "total_temperature", "area"}
        assert all(math.isfinite(v) and v > 0 for v in station.values())
    profile = base8.profiles
    assert np.all(np.diff(profile["x"]) >= 0) and np.all(profile["temperature"] > 0)
    assert sum(base8.forces.values()) == pytest.approx(base8.thrust, rel=1e-12)
    assert base8.combustor_angle_deg == 0.0


def test_thermally_perfect_option_runs_and_is_hotter():
    thesis = ms.evaluate(8)
    perfect = ms.evaluate(8, config=EngineConfig(enthalpy="thermally_perfect"))
    assert perfect.stations["inlet_exit"]["temperature"] > thesis.stations["inlet_exit"][
        "temperature"] + 20.0
    assert math.isfinite(perfect.isp) and perfect.isp != thesis.isp


def _reference_march():
    path = pathlib.Path(__file__).resolve().parents[1] / "benchmarks"
    sys.path.insert(0, str(path))
    try:
        import reference_march
    finally:
        sys.path.remove(str(path))
    return reference_march


@pytest.mark.parametrize("mach, kw", [(10.0, dict(magnetic_field=1.2, load_factor=2.0)),
                                      (14.0, dict(conductivity=300.0, generator_angle_deg=3.0))])
def test_agrees_with_the_independent_pure_python_march(mach, kw):
    """benchmarks/reference_march.py: another reading of the thesis, its own scheme at dx 1e-4.

    Measured agreement: <= 3.3e-4 (isp and thrust at M14, 2.4e-4 at M10; MHD figures
    5e-5). The reference marches the thesis' first-order scheme at dx = 1e-4 m; 5e-4 allows
    that scheme's error and no more (a change of 0.05% in any figure of merit fails)."""
    ref = _reference_march().run(mach, **kw)
    ours = ms.evaluate(mach, **kw)
    for name in ("isp", "isp_balanced", "mhd_isp", "total_isp", "percent_mhd", "thrust",
                 "electric_power"):
        assert getattr(ours, name) == pytest.approx(ref[name], rel=5e-4), name
