"""Electrode wiring, Hall parameter and magnet in the engine (issue 11 items 3-5).

Each wiring is checked at engine level against something independent of the march:
the thesis' generator (eqs. 4.4.7, 4.4.9), the closed-form power ratios of the
generalised Ohm's law (``components/electrodes``), the first law over the generator,
central finite differences and the magnet's closed form. One engine function per
configuration, module-scoped.

The power ratios are closed forms at the same local state (u, rho, T). In the march
the wirings brake the flow differently, so the states differ by the order of the
interaction parameter S = sigma B^2 L / (rho u) (the Lorentz force over the momentum
flux): each ratio is asserted within 2 S of its closed form, S computed from the
generator inlet of the case.
"""

import math

import casadi as ca
import numpy as np
import pytest

import mhdscram as ms
from mhdscram.components import electrodes as el
from mhdscram.components.models import (ConstantConductivity, ContinuousFaraday,
                                        HallGenerator, SegmentedFaraday)
from mhdscram.config import EngineConfig
from mhdscram.constants import VACUUM_PERMEABILITY
from mhdscram.components.generator import generator
from mhdscram.design.core import solve
from mhdscram.design.problem import Problem
from mhdscram.engine import engine_function, flowpath, hot_section, inlet_for, outputs
from mhdscram.registry import BASE_CASE

MOBILITY = 2.0  # mu_e [1/T]: beta = 1 at the base case's 0.5 T
WIRINGS = ("segmented_faraday", "continuous_faraday", "hall")
MACH = 8.0
STEPS = EngineConfig().generator_steps


def _config(wiring, **kw):
    return EngineConfig(electrodes=wiring, conductivity_model=ConstantConductivity(MOBILITY),
                        **kw)


CONFIGS = {w: _config(w) for w in WIRINGS}
CONFIGS["segmented_faraday"] = _config("segmented_faraday", magnet_volume_factor=1.5,
                                       magnet_specific_stored_energy=5.0e3)


@pytest.fixture(scope="module")
def thesis():
    return ms.evaluate(MACH)


def _evaluate(wiring, **design):
    return ms.evaluate(MACH, config=CONFIGS[wiring], **design)


def _interaction(result):
    """S = sigma B^2 L / (rho u) at the generator inlet."""
    inlet = result.stations["combustor_exit"]
    return (result.conductivity * result.magnetic_field**2 * result.generator_length
            / (inlet["density"] * inlet["velocity"]))


# --- the thesis is the default ----------------------------------------------------------

def test_strings_name_the_models_and_bad_values_name_the_field():
    assert EngineConfig(electrodes="segmented_faraday") == EngineConfig()
    assert EngineConfig(conductivity_model="constant") == EngineConfig()
    assert isinstance(EngineConfig(electrodes="continuous_faraday").electrodes, ContinuousFaraday)
    assert isinstance(EngineConfig(electrodes="hall").electrodes, HallGenerator)
    with pytest.raises(ValueError, match="electrodes must be one of 'segmented_faraday', "
                                         "'continuous_faraday', 'hall', not 'faraday'"):
        EngineConfig(electrodes="faraday")
    with pytest.raises(ValueError, match="conductivity_model must be one of 'constant'"):
        EngineConfig(conductivity_model="plasma")
    with pytest.raises(ValueError, match="hall_parameter_per_tesla"):
        ConstantConductivity(-1.0)
    with pytest.raises(ValueError, match="magnet_volume_factor"):
        EngineConfig(magnet_volume_factor=0.9)
    with pytest.raises(ValueError, match="magnet_specific_stored_energy"):
        EngineConfig(magnet_specific_stored_energy=0.0)


@pytest.mark.parametrize("velocity, density", [(1576.5, 0.33987), (4317.3, 0.11438)])
def test_segmented_rates_are_eqs_4_4_7_and_4_4_9(velocity, density):
    """With beta = 0 (the default) the slot's rates are the thesis' expressions to rounding
    (rel 1e-15: a few ulp, the two forms multiply in a different order)."""
    for sigma, b, eta in [(100.0, 0.5, 1.6), (1000.0, 2.5, 3.0), (37.0, 0.1, 1.05)]:
        dq, dw = SegmentedFaraday().rates(velocity, density, sigma, 0.0, b, eta)
        base = sigma * velocity * b**2 / density
        assert abs(dq - base * (1 / eta**2 - 1 / eta)) <= 1e-15 * abs(dq)
        assert abs(dw - base * (1 / eta - 1)) <= 1e-15 * abs(dw)


def test_default_generator_is_unchanged(thesis):
    """The delivered power at M8 is the value measured before the slot existed (0028dd9),
    and segmented electrodes do not see beta (J_y does not depend on it). Re-measured when
    the thermal balance moved from Newton to Aitken's extrapolation: 1335189.6896628945
    before, whose Newton stop left T_f 2.9e-6 K from the root; the root itself (more
    rounds) gives 1335189.6916470. Re-measured when the balance's first round became
    coarse (engine.BALANCE_COARSE_STEPS): 1335189.6916495434 before, 1.9e-12 from the
    root; now 1.2e-11 from it (T_f 2.4e-8 K from the root, against 3.7e-9 K)."""
    assert thesis.electric_power == pytest.approx(1335189.691663192, rel=1e-14)
    assert thesis.max_hall_parameter == 0.0 and thesis.max_hall_field == 0.0
    segmented = _evaluate("segmented_faraday")
    for name in ("electric_power", "lorentz_power", "joule_power", "isp", "total_isp",
                 "max_electrode_current_density", "max_faraday_field"):
        assert getattr(segmented, name) == pytest.approx(getattr(thesis, name), rel=1e-12), name
    assert segmented.max_hall_parameter == pytest.approx(MOBILITY * 0.5, rel=1e-15)


# --- the wirings against their closed forms ---------------------------------------------

@pytest.mark.parametrize("wiring, closed_form", [("continuous_faraday", 1 / (1 + 1.0)),
                                                 ("hall", 1.0 / (1 + 1.0))])
def test_power_over_segmented_is_the_closed_form_at_small_interaction(wiring, closed_form):
    """beta = 1: continuous / segmented = 1/(1+beta^2), Hall / segmented = beta^2/(1+beta^2)
    at the same B and eta, to within 2 S (module docstring); at the base case's S = 0.023
    the continuous channel brakes the flow less, so its ratio lies above the closed form."""
    ratios = []
    for sigma in (1.0, 100.0):
        r = _evaluate(wiring, conductivity=sigma)
        s = _interaction(r)
        ratio = r.electric_power / _evaluate("segmented_faraday", conductivity=sigma).electric_power
        assert ratio == pytest.approx(closed_form, abs=2 * s * closed_form), (sigma, s)
        ratios.append(ratio)
    assert _interaction(_evaluate(wiring, conductivity=1.0)) < 3e-4
    if wiring == "continuous_faraday":
        assert closed_form < ratios[0] < ratios[1]


DESIGN0 = dict(BASE_CASE, generator_angle_deg=1.0)
THETA0 = math.radians(1.0)


@pytest.fixture(scope="module")
def hot():
    """The float path of the continuous wiring at DESIGN0: its flowpath and outputs."""
    config = CONFIGS["continuous_faraday"]
    path = flowpath(MACH, DESIGN0, config)
    return path, outputs(path, config)


def _march(hot, config, **design):
    """The generator alone (floats or MX design inputs) from the inflow of ``hot``."""
    path = hot[0]
    design = dict(dict(magnetic_field=0.5, load_factor=1.6, angle=THETA0), **design)
    return generator(path.combustor.outflow, mass_flow=path.mixer.mass_flow,
                     conductivity=100.0, config=config, **design)


def test_hall_generator_without_hall_effect_delivers_nothing(hot):
    g = _march(hot, EngineConfig(electrodes="hall"))
    assert g.integral("em_heat") == 0.0 and g.integral("em_work") < 0.0


@pytest.mark.parametrize("wiring", WIRINGS)
def test_energy_balance_and_power_split(hot, wiring):
    """mdot (h_t,in - h_t,out) = delivered power + wall heat (first law, rel 1e-9: the march
    integrates both sides with the same RK4 steps, measured 2e-13); the Lorentz work over
    the delivered power is the closed form of the wiring at every station, so over the
    channel: eta for Faraday wirings, eta (eta + beta^2) / (beta^2 (eta - 1)) for Hall."""
    g = _march(hot, CONFIGS[wiring])

    def total_enthalpy(s):
        return s.gas.h(s.temperature) + 0.5 * s.velocity**2

    electric, lorentz = -g.integral("em_heat"), -g.integral("em_work")
    drop = total_enthalpy(g.inflow) - total_enthalpy(g.outflow)
    assert drop == pytest.approx(electric - g.integral("wall_heat"), rel=1e-9)
    assert electric > 0 and lorentz > electric  # Joule heat > 0
    eta, beta = BASE_CASE["load_factor"], MOBILITY * BASE_CASE["magnetic_field"]
    split = eta if wiring != "hall" else eta * (eta + beta**2) / (beta**2 * (eta - 1))
    assert lorentz / electric == pytest.approx(split, rel=1e-9)


@pytest.mark.parametrize("wiring", WIRINGS)
def test_generator_derivatives_match_central_differences(hot, wiring):
    """CasADi AD of the marched electromagnetic and wall integrals in B, eta and theta_M
    against central differences of the same march (rel 1e-5)."""
    x = ca.MX.sym("x", 3)
    g = _march(hot, CONFIGS[wiring], magnetic_field=x[0], load_factor=x[1], angle=x[2])
    y = ca.vertcat(*[g.integral(name) for name in ("em_heat", "em_work", "wall_heat")])
    value, jac = ca.Function("v", [x], [y]), ca.Function("j", [x], [ca.jacobian(y, x)])
    x0 = np.array([0.5, 1.6, math.radians(2.0)])
    analytic = np.array(jac(x0))
    for i in range(3):
        step = np.eye(3)[i] * 1e-5 * max(1.0, x0[i])
        numeric = (np.array(value(x0 + step)) - np.array(value(x0 - step))).ravel() / (
            2 * step[i])
        np.testing.assert_allclose(analytic[:, i], numeric, rtol=1e-5, err_msg=wiring)


# --- path rows, engine derivatives, one code path ---------------------------------------

ROWS = ("hall_parameter", "electrode_current_density", "hall_field", "faraday_field")
CHECKED = ("electric_power", "joule_power", "magnet_stored_energy", "max_hall_parameter",
           "max_electrode_current_density", "max_hall_field", "max_faraday_field")


@pytest.mark.parametrize("wiring", WIRINGS)
def test_path_rows_are_the_local_electrodynamics(wiring):
    """Each row has a value at every generator station and is the electrode state of the
    marched velocity there (``electrodes.electrode_state``: -J_y, -E_x, E_y)."""
    config = CONFIGS[wiring]
    out = {k: np.asarray(v).ravel() for k, v in engine_function(MACH, config).call(
        DESIGN0).items()}
    for name in ROWS:
        assert out[f"generator.{name}"].shape == (STEPS + 1,)
        assert out[f"max_{name}"][0] == np.max(out[f"generator.{name}"])
    np.testing.assert_allclose(out["generator.hall_parameter"], MOBILITY * 0.5, rtol=1e-15)
    first = 3 + config.combustor_steps + 1  # profile: inlet's 3 stations, the combustor, ...
    velocity = out["profile.velocity"][first:first + STEPS + 1]
    s = el.electrode_state(wiring, conductivity=100.0, hall_parameter=1.0, velocity=velocity,
                           magnetic_field=0.5, load_factor=1.6)
    for name, row in (("electrode_current_density", -s.j_y), ("hall_field", -s.e_x),
                      ("faraday_field", s.e_y)):
        np.testing.assert_allclose(out[f"generator.{name}"], row + 0 * velocity, rtol=1e-12,
                                   atol=1e-9, err_msg=name)
    assert np.all(out["generator.electrode_current_density"] > 0)


def test_engine_derivatives_and_float_path(hot):
    """The engine function (continuous wiring) against the float path of the same code
    (rel 1e-12), and its AD against central differences (rel 1e-5) in B, eta and theta_M;
    the maxima sit at the generator inlet (velocity highest), away from a switch."""
    config = CONFIGS["continuous_faraday"]
    f = engine_function(MACH, config)
    symbolic = f.call(DESIGN0)
    for name in CHECKED:
        assert float(symbolic[name]) == pytest.approx(float(hot[1][name]), rel=1e-12), name
    inputs = ("magnetic_field", "load_factor", "generator_angle_deg")
    x = ca.MX.sym("x", len(inputs))  # three columns: a third of the cost of all seven
    design = dict(dict(BASE_CASE, generator_angle_deg=2.0), **{k: x[i] for i, k in
                                                              enumerate(inputs)})
    results = f.call(design)
    rows = ca.vertcat(*[results[name] for name in CHECKED])
    value, jac = ca.Function("v", [x], [rows]), ca.Function("j", [x], [ca.jacobian(rows, x)])
    x0 = np.array([0.5, 1.6, 2.0])
    analytic = np.array(jac(x0))
    for i, label in enumerate(inputs):
        step = np.eye(len(inputs))[i] * 1e-4 * max(1.0, abs(x0[i]))
        numeric = (np.array(value(x0 + step)) - np.array(value(x0 - step))).ravel() / (
            2 * step[i])
        for k, name in enumerate(CHECKED):
            scale = max(abs(numeric[k]), 1e-6 * abs(float(value(x0)[k])))
            assert abs(analytic[k, i] - numeric[k]) <= 1e-5 * scale, (name, label)


# --- the magnet -------------------------------------------------------------------------

def test_magnet_closed_forms(thesis):
    """W = B^2/(2 mu0) f V, V = A_in L_M + W tan(theta_M) L_M^2 / 2 (rel 1e-12: the same
    arithmetic in another order); twice the field, four times the energy per channel volume
    (the inlet area A_in moves with B through the thermal balance); m = W / w."""
    config = CONFIGS["segmented_faraday"]
    tan = math.tan(math.radians(3.0))

    def check(field):
        r = ms.evaluate(MACH, magnetic_field=field, generator_angle_deg=3.0, choke_rule=False,
                        config=config)
        length = r.generator_length
        volume = (r.stations["combustor_exit"]["area"] * length
                  + 0.5 * config.geometry.width * tan * length**2)
        assert r.magnet_stored_energy == pytest.approx(
            field**2 / (2 * VACUUM_PERMEABILITY) * 1.5 * volume, rel=1e-12)
        return r, r.magnet_stored_energy / volume

    a, density_a = check(0.4)
    _, density_b = check(0.8)
    assert density_b == pytest.approx(4 * density_a, rel=1e-12)
    assert a.magnet_mass == pytest.approx(a.magnet_stored_energy / 5.0e3, rel=1e-15)
    assert thesis.magnet_mass is None  # no specific stored energy, no mass
    assert thesis.magnet_stored_energy == pytest.approx(
        0.5**2 / (2 * VACUUM_PERMEABILITY) * thesis.stations["combustor_exit"]["area"] * 0.5,
        rel=1e-12)


# --- as constraints of a design -----------------------------------------------------------

def _problem(**constraint):
    return Problem(name="capped", mach=MACH, objective="electric_power",
                   design_variables=[dict(name="magnetic_field", initial=0.3, lower=0.1,
                                          upper=1.5)],
                   constraints=[constraint])


@pytest.fixture(scope="module")
def design_config():
    return EngineConfig(formulation="smooth", electrodes="continuous_faraday",
                        conductivity_model=ConstantConductivity(MOBILITY))


@pytest.mark.parametrize("bound, field", [
    (dict(name="max_hall_parameter", upper=0.8), 0.8 / MOBILITY),
    (dict(name="magnet_stored_energy", upper=4.0e3), None)])
def test_bound_is_active_in_a_one_point_design(design_config, bound, field):
    """More field gives more power, so the cap on beta = mu_e B (B <= 0.4 T) or on the
    stored energy (B <= 0.5 T sqrt(4 kJ / 9.34 kJ), the channel depending weakly on B) is
    what stops it; the exact re-check meets it at every station."""
    r = solve(_problem(**bound), config=design_config)
    assert r.success and bound["name"] in r.active and r.feasible_exact
    assert getattr(r.engine, bound["name"]) == pytest.approx(bound["upper"], rel=1e-5)
    if field is not None:
        assert r.design["magnetic_field"] == pytest.approx(field, rel=1e-5)


def test_magnet_mass_without_a_specific_stored_energy_is_an_error(design_config):
    with pytest.raises(ms.MhdscramError, match="magnet_mass needs .*magnet_specific_stored_energy"):
        solve(_problem(name="magnet_mass", upper=100.0), config=design_config)


# --- with the seeded plasma's sigma and beta ----------------------------------------------

SEEDED = {w: EngineConfig(conductivity_model="seeded", electrodes=w)
          for w in ("segmented_faraday", "continuous_faraday")}
SEED = dict(BASE_CASE, seed_mass_fraction=0.01)


@pytest.fixture(scope="module")
def seeded():
    return {w: ms.evaluate(MACH, config=config, **SEED) for w, config in SEEDED.items()}


def test_seeded_hall_parameter_row_is_the_local_mobility_times_the_field(seeded):
    """The path row is mu_e(T, P, gas) B of the conductivity model at each marched station:
    the hot section marched once more with floats at the converged fuel temperature, the
    model called station by station (rel 1e-6: the fuel temperature converges to 1e-6 K)."""
    config = SEEDED["continuous_faraday"]
    out = engine_function(MACH, config).call(SEED)
    row = np.asarray(out["generator.hall_parameter"]).ravel()
    _, intake = inlet_for(MACH, config)
    *_, gen, _ = hot_section(intake.exit, intake.mass_flow, SEED,
                             seeded["continuous_faraday"].fuel_injection_temperature, config)
    states = gen.profile_states()
    for i in (0, STEPS // 2, STEPS):
        sigma, beta = config.conductivity_model.transport(
            states.gas, states.pressure[i], states.temperature[i], 0.0, 0.5)
        assert row[i] == pytest.approx(beta, rel=1e-6), i
    assert seeded["continuous_faraday"].max_hall_parameter == pytest.approx(np.max(row),
                                                                            rel=1e-12)


def test_seeded_continuous_delivers_less_than_segmented(seeded):
    """Locally continuous / segmented = 1/(1+beta^2) (the same sigma and state); over the
    channel the ratio lies between its extremes along beta's row, widened by 2 S (module
    docstring), S from the effective sigma: segmented power is linear in sigma at a given
    state, so sigma_eff = 100 S/m x P_seeded / P_thesis (to O(S))."""
    seg, cont = seeded["segmented_faraday"], seeded["continuous_faraday"]
    out = engine_function(MACH, SEEDED["continuous_faraday"]).call(SEED)
    beta = np.asarray(out["generator.hall_parameter"]).ravel()
    thesis = ms.evaluate(MACH)
    inlet = seg.stations["combustor_exit"]
    sigma = 100.0 * seg.electric_power / thesis.electric_power
    s = sigma * 0.5**2 * seg.generator_length / (inlet["density"] * inlet["velocity"])
    ratio = cont.electric_power / seg.electric_power
    assert ratio < 1.0
    assert 1 / (1 + beta.max()**2) - 2 * s < ratio < 1 / (1 + beta.min()**2) + 2 * s
