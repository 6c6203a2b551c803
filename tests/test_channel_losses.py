"""Electrode losses (issue 17 item 1): sheaths and cold boundary layers in the Faraday circuit.

Every result of ``electrodes.circuit_state`` is checked against the series circuit solved
here as a linear system (core Ohm's law, the layer's scalar Ohm's law, Kirchhoff's voltage
law, the wiring's condition), the layer quadrature against a fine midpoint sum in y, and
the marched generator (alone, from a hand-made entry state like the seeded M10 design's)
against the first law and central differences. No engine is built.
"""

import math
from dataclasses import dataclass

import casadi as ca
import numpy as np
import pytest

from mhdscram import numerics as nx
from mhdscram.components import electrode_losses as losses
from mhdscram.components import electrodes as el
from mhdscram.components.duct import SeededGas
from mhdscram.components.generator import generator
from mhdscram.config import EngineConfig
from mhdscram.flow import walls
from mhdscram.flow.state import FlowState
from mhdscram.gas.species import ATOMIC_WEIGHTS
from mhdscram.gas.thermo import Mixture
from conftest import assert_jacobian_matches_central_differences

WIRINGS = tuple(el.WIRINGS)
STATION = dict(conductivity=8.0, hall_parameter=0.55, velocity=2427.0, magnetic_field=0.86,
               load_factor=1.353)
HEIGHT = 0.163
DROPS = {"sheath": el.ElectrodeDrops(sheath=40.0),
         "boundary_layer": el.ElectrodeDrops(sheath=40.0, layer_resistance=2.0e-3,
                                             layer_thickness=0.02)}
"""At STATION u B h (1 - 1/eta) = 88.8 V drives the current (the seeded M10 design's entry)."""


@dataclass(frozen=True)
class ArrheniusConductivity:
    """A test conductivity model: sigma = sigma_e exp(-b (1/T - 1/T_e)), beta = mu B; close to
    the seeded plasma's slope near 2000 K (b = 25 200 K), cheap to build."""

    reference: float = 8.0
    temperature: float = 2771.0
    activation: float = 25200.0
    mobility: float = 0.6

    def transport(self, gas, pressure, temperature, conductivity, magnetic_field):
        return (self.reference * nx.exp(-self.activation * (1.0 / temperature
                                                             - 1.0 / self.temperature)),
                self.mobility * magnetic_field)


def _series_circuit(wiring, drops, conductivity, hall_parameter, velocity, magnetic_field,
                    load_factor):
    """(J_x, J_y, E_x, E_core) of the series circuit, solved as a linear system in
    z = (J_x, J_y, E_x, E_core, E_layer)."""
    sigma, beta, ub = conductivity, hall_parameter, velocity * magnetic_field
    delta, r = drops.layer_thickness, drops.layer_resistance
    core = HEIGHT - 2 * delta
    voltage = 0.0 if wiring == "hall" else ub * HEIGHT / load_factor
    rows, rhs = [], []
    rows.append([1, beta, -sigma, 0, 0]); rhs.append(0.0)             # J_x + b J_y = s E_x
    rows.append([-beta, 1, 0, -sigma, 0]); rhs.append(-sigma * ub)    # J_y - b J_x = s (E - uB)
    if r > 0:  # J_y = sigma_l (E_l - u B), sigma_l = delta / R''
        rows.append([0, 1, 0, 0, -delta / r]); rhs.append(-delta / r * ub)
    else:
        rows.append([0, 0, 0, 0, 1]); rhs.append(0.0)
    rows.append([0, 0, 0, core, 2 * delta]); rhs.append(voltage + drops.sheath)  # Kirchhoff
    def solve(condition, value):
        return np.linalg.solve(np.array(rows + [condition], float), np.array(rhs + [value]))[:4]
    if wiring == "hall":  # the load field: the open circuit's (J_x = 0) over eta
        return solve([0, 0, 1, 0, 0], solve([1, 0, 0, 0, 0], 0.0)[2] / load_factor)
    return solve([1, 0, 0, 0, 0] if wiring == "segmented_faraday" else [0, 0, 1, 0, 0], 0.0)


@pytest.mark.parametrize("loss", DROPS)
@pytest.mark.parametrize("wiring", WIRINGS)
def test_circuit_is_the_series_circuit_and_keeps_the_energy_identity(wiring, loss):
    """J and E solve the series circuit (rel 1e-12); -u J_y B = -J.E + core, layer and
    sheath heat to 1e-12 of the Lorentz work (rounding only: the identity is exact)."""
    drops = DROPS[loss]
    s = el.lossy_state(wiring, height=HEIGHT, drops=drops, **STATION)
    j_x, j_y, e_x, e_core = _series_circuit(wiring, drops, **STATION)
    scale = abs(j_y) + abs(j_x)
    assert s.j_x == pytest.approx(j_x, rel=1e-12, abs=1e-12 * scale)
    assert s.j_y == pytest.approx(j_y, rel=1e-12)
    assert s.e_x == pytest.approx(e_x, rel=1e-12, abs=1e-9)
    voltage = 0.0 if wiring == "hall" else (
        STATION["velocity"] * STATION["magnetic_field"] * HEIGHT / STATION["load_factor"])
    assert s.e_y * HEIGHT == pytest.approx(voltage, rel=1e-14, abs=1e-12)
    assert s.electrode_drop == pytest.approx(
        drops.sheath + 2 * drops.layer_resistance * abs(j_y), rel=1e-12)
    work = -s.lorentz_work
    assert work == pytest.approx(s.delivered_power + s.dissipation, rel=1e-12)
    assert s.sheath_heat > 0 and (s.layer_heat > 0) == (loss == "boundary_layer")


def test_sheath_only_closed_form():
    """Segmented, sheath only: J_y = -sigma (u B - (V + V_d) / h), as in the issue."""
    drops = DROPS["sheath"]
    s = el.lossy_state("segmented_faraday", height=HEIGHT, drops=drops, **STATION)
    u, b, sigma = STATION["velocity"], STATION["magnetic_field"], STATION["conductivity"]
    voltage = u * b * HEIGHT / STATION["load_factor"]
    assert s.j_y == pytest.approx(-sigma * (u * b - (voltage + drops.sheath) / HEIGHT),
                                  rel=1e-13)
    assert s.j_x == 0.0
    assert s.delivered_power == pytest.approx(-s.j_y * voltage / HEIGHT, rel=1e-13)


@pytest.mark.parametrize("softness", (None, 1.0))
@pytest.mark.parametrize("wiring", ("segmented_faraday", "continuous_faraday"))
def test_a_sheath_passes_no_current_against_its_drop(wiring, softness):
    """With V_d = 100 V above the 88.8 V a Faraday channel leaves there the sheaths block: J = 0, nothing is
    delivered or dissipated (exact clip); the smooth clip leaves (s^2 / 4) / 11.2 V of
    driving voltage, and the identity holds either way (1e-12)."""
    drops = el.ElectrodeDrops(sheath=100.0, softness=softness)
    s = el.lossy_state(wiring, height=HEIGHT, drops=drops, **STATION)
    if softness is None:
        assert s.j_y == 0.0 and abs(s.j_x) < 1e-12 and s.sheath_heat == 0.0
    else:
        ideal = el.lossy_state(wiring, height=HEIGHT, drops=el.ElectrodeDrops(), **STATION)
        assert 0.0 < -s.j_y < 1e-3 * -ideal.j_y
    assert -s.lorentz_work == pytest.approx(s.delivered_power + s.dissipation, rel=1e-12,
                                            abs=1e-9)


@pytest.mark.parametrize("wiring", ("segmented_faraday", "continuous_faraday"))
def test_layers_are_series_resistances(wiring):
    """J_y = -(u B h - V - V_d) / (h_core (1 + beta^2 [continuous]) / sigma + 2 R'')."""
    drops = DROPS["boundary_layer"]
    s = el.lossy_state(wiring, height=HEIGHT, drops=drops, **STATION)
    u, b, sigma = STATION["velocity"], STATION["magnetic_field"], STATION["conductivity"]
    beta = STATION["hall_parameter"] if wiring == "continuous_faraday" else 0.0
    voltage = u * b * HEIGHT / STATION["load_factor"]
    core = HEIGHT - 2 * drops.layer_thickness
    expected = -(u * b * HEIGHT - voltage - drops.sheath) / (
        core * (1 + beta**2) / sigma + 2 * drops.layer_resistance)
    assert s.j_y == pytest.approx(expected, rel=1e-13)


@pytest.mark.parametrize("wiring", WIRINGS)
def test_no_drop_is_the_ideal_wiring(wiring):
    """With zero drops the circuit is the ideal wiring's state (1e-13)."""
    ideal = el.electrode_state(wiring, **STATION)
    s = el.lossy_state(wiring, height=HEIGHT, drops=el.ElectrodeDrops(), **STATION)
    for name in ("j_x", "j_y", "e_x", "e_y", "delivered_power", "joule_heat"):
        assert getattr(s, name) == pytest.approx(getattr(ideal, name), rel=1e-13, abs=1e-9)


@pytest.mark.parametrize("wall", (800.0, 1500.0, 2400.0))
def test_layer_quadrature_against_a_fine_sum_in_y(wall):
    """R'' by 12 Gauss-Legendre points in theta against a 400 000-point trapezoid sum of
    dy / sigma(T(y)) in y itself on a logarithmic grid (the 1/7-power profile): within
    2e-3 (the 12-point rule's error for a conductivity falling 1e7 times between 2000 and
    1000 K; 5e-5 at 32 points); a constant sigma gives delta / sigma to 1e-14."""
    sigma = ArrheniusConductivity()
    delta, core = 0.02, 2771.0

    def at(t):
        return sigma.transport(None, 0.0, t, 0.0, 0.0)[0]
    y = delta * np.logspace(-16, 0, 400_001)  # T rises as y^(1/7): the peak is at y ~ 1e-7
    f = 1.0 / at(wall + (core - wall) * (y / delta) ** (1 / 7))
    reference = np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(y)) + f[0] * y[0]
    for nodes, tolerance in ((12, 2e-3), (32, 5e-5)):
        r = losses.layer_resistance(at, thickness=delta, wall_temperature=wall,
                                    core_temperature=core, nodes=nodes)
        assert r == pytest.approx(reference, rel=tolerance)
    constant = losses.layer_resistance(lambda t: 3.0, thickness=delta, wall_temperature=wall,
                                       core_temperature=core, nodes=4)
    assert constant == pytest.approx(delta / 3.0, rel=1e-14)


def test_turbulent_thickness_and_sutherland_viscosity():
    """mu(273.15 K) = 1.716e-5 Pa s (Sutherland's reference); delta = 0.37 x Re_x^-0.2 by
    hand at the seeded M10 generator entry after a 0.5 m combustor: 1.6 cm-ish, inside the
    1.6-4 cm estimate of the issue's notes (wider run: thicker)."""
    assert losses.sutherland_viscosity(273.15) == pytest.approx(1.716e-5, rel=1e-14)
    rho, u, T, x = 1.9e5 / (320.0 * 2771.0), 2427.0, 2771.0, 0.5
    mu = 1.716e-5 * (T / 273.15) ** 1.5 * (273.15 + 110.4) / (T + 110.4)
    delta = losses.turbulent_thickness(x, density=rho, velocity=u, temperature=T)
    assert delta == pytest.approx(0.37 * x * (rho * u * x / mu) ** -0.2, rel=1e-14)
    assert 0.005 < delta < 0.04
    assert losses.turbulent_thickness(2.5, density=rho, velocity=u, temperature=T) > delta


def test_quadrature_derivatives_match_central_differences():
    """d R'' / d (T_core, T_wall, delta) by AD through the fixed quadrature (SX) against
    central differences (rel 1e-6)."""
    sigma = ArrheniusConductivity()
    z = ca.SX.sym("z", 3)
    r = losses.layer_resistance(lambda t: sigma.transport(None, 0.0, t, 0.0, 0.0)[0],
                                thickness=z[2], wall_temperature=z[1], core_temperature=z[0],
                                nodes=12)
    f, jac = ca.Function("r", [z], [r]), ca.Function("j", [z], [ca.jacobian(r, z)])
    z0 = np.array([2771.0, 1200.0, 0.02])
    analytic = np.array(jac(z0)).ravel()
    for i in range(3):
        step = np.eye(3)[i] * 1e-5 * z0[i]
        numeric = float(f(z0 + step) - f(z0 - step)) / (2 * step[i])
        assert analytic[i] == pytest.approx(numeric, rel=1e-6)


def test_config_names_the_loss_fields():
    """A drop model needs its sheath drop; bad values name the field."""
    assert EngineConfig().electrode_losses == "none"
    assert isinstance(EngineConfig().electrode_loss_model, losses.NoLosses)
    with pytest.raises(ValueError, match="electrode_sheath_drop"):
        EngineConfig(electrode_losses="sheath")
    with pytest.raises(ValueError, match="electrode_losses"):
        EngineConfig(electrode_losses="arcs", electrode_sheath_drop=10.0)
    with pytest.raises(ValueError, match="electrode_sheath_drop"):
        EngineConfig(electrode_losses="sheath", electrode_sheath_drop=-1.0)
    model = EngineConfig(electrode_losses="boundary_layer", electrode_sheath_drop=50.0,
                         generator_wall_temperature=1800.0).electrode_loss_model
    assert model == losses.BoundaryLayerDrop(50.0, 1800.0, None, 12)


# --- the generator marched alone ------------------------------------------------------

def _entry():
    """A generator entry like the seeded M10 design's (docs/shared notes, section 1):
    complete H2-air products at 2771 K, 1.9 bar, 2427 m/s, 0.163 m x 1 m."""
    gas = Mixture.from_specific_moles([0.0268, 1e-6, 1e-6, 0.0140])
    return FlowState(1.9e5, 2771.0, 2427.0, gas, 0.163)


def _config(wiring, loss, **kw):
    drops = {} if loss == "none" else {"electrode_sheath_drop": 50.0}
    return EngineConfig(electrodes=wiring, conductivity_model=ArrheniusConductivity(),
                        electrode_losses=loss, jit=False, **drops, **kw)


def _march(config, **design):
    entry = _entry()
    design = dict(dict(magnetic_field=0.86, load_factor=1.353, angle=math.radians(10.0)),
                  **design)
    return generator(entry, mass_flow=entry.density * entry.velocity * entry.area,
                     conductivity=8.0, length=2.0, upstream_length=0.5, config=config,
                     **design)


@pytest.mark.parametrize("loss", losses.LOSS_MODELS)
@pytest.mark.parametrize("wiring", WIRINGS)
def test_generator_first_law_with_losses(wiring, loss):
    """mdot (h_t,in - h_t,out) = delivered power + wall heat (rel 1e-9): every Joule term
    (core, layers, sheaths) stays in the gas; losses deliver less."""
    g = _march(_config(wiring, loss))

    def total_enthalpy(s):
        return s.gas.h(s.temperature) + 0.5 * s.velocity**2
    drop = total_enthalpy(g.inflow) - total_enthalpy(g.outflow)
    electric = -g.integral("em_heat")
    assert drop == pytest.approx(electric - g.integral("wall_heat"), rel=1e-9)
    assert -g.integral("em_work") > electric > 0
    if loss != "none":
        ideal = -_march(_config(wiring, "none")).integral("em_heat")
        assert electric < ideal


@pytest.mark.parametrize("wiring", ("segmented_faraday", "continuous_faraday"))
def test_hot_walls_deliver_more(wiring):
    """The same channel with 2400 K electrode walls delivers more than with 800 K walls."""
    cold = _march(_config(wiring, "boundary_layer"))
    hot = _march(_config(wiring, "boundary_layer", generator_wall_temperature=2400.0))
    assert -hot.integral("em_heat") > -cold.integral("em_heat") > 0


def test_lossy_generator_derivatives_match_central_differences():
    """AD of the marched integrals through the layer quadrature in B, eta, theta_M against
    central differences (rel 1e-5)."""
    config = _config("continuous_faraday", "boundary_layer")
    x = ca.MX.sym("x", 3)
    g = _march(config, magnetic_field=x[0], load_factor=x[1], angle=x[2])
    y = ca.vertcat(*[g.integral(name) for name in ("em_heat", "em_work", "wall_heat")])
    value, jac = ca.Function("v", [x], [y]), ca.Function("j", [x], [ca.jacobian(y, x)])
    assert_jacobian_matches_central_differences(value, jac, np.array([0.86, 1.353, math.radians(10.0)]))


def _seeded_march(wall):
    """The seeded M10 design's generator (continuous Faraday, B 0.86 T, eta 1.353, 0.1 % K,
    theta_M 10 deg, L_M 2 m) marched alone in 50 steps from its entry, frozen products
    carrying the seed; electrode walls at ``wall`` [K], no sheath drop: the layers alone."""
    gas = SeededGas(_entry().gas, "K", 0.001 / ATOMIC_WEIGHTS["K"])
    entry = FlowState(1.9e5, 2771.0, 2427.0, gas, 0.163)
    config = EngineConfig(electrodes="continuous_faraday", conductivity_model="seeded",
                          electrode_losses="boundary_layer", electrode_sheath_drop=0.0,
                          generator_wall_temperature=wall, generator_steps=50, jit=False)
    mass_flow = entry.density * entry.velocity * entry.area
    g = generator(entry, mass_flow=mass_flow, magnetic_field=0.86, load_factor=1.353,
                  conductivity=0.0, angle=math.radians(10.0), length=2.0,
                  upstream_length=0.5, config=config)
    return -mass_flow * g.integral("em_heat")


def test_seeded_hot_electrode_walls_deliver_many_times_more():
    """The trend of combustion MHD (hot electrodes behind ~2400 K walls gave about 7 times
    the power of 775 K electrodes behind 750 K walls): with the seeded plasma's equilibrium
    conductivity in the layers, 2400 K walls deliver 84 times the power of 800 K walls
    (measured 640 kW against 7.6 kW); asserted above 7, the published ratio, and the cold
    walls' power below 5 % of the hot (docs/model-notes.md, "Electrode losses": an
    equilibrium layer overstates the cold loss)."""
    cold, hot = _seeded_march(800.0), _seeded_march(2400.0)
    assert hot / cold > 7.0 and cold < 0.05 * hot and cold > 0.0


def test_generator_stanton_number_is_the_wall_heat_input():
    """St = Cf/2 given explicitly is the Reynolds analogy's march exactly; twice it doubles
    the wall-heat rate at a station (rel 1e-14); friction stays Cf's."""
    base = _march(_config("segmented_faraday", "none"))
    same = _march(_config("segmented_faraday", "none", generator_stanton_number=0.0005))
    assert same.integral("wall_heat") == base.integral("wall_heat")
    gas, kw = _entry().gas, dict(wall_temperature=800.0, friction_coefficient=0.001,
                                 perimeter_over_area=10.0, recovery_factor=0.9)
    analogy = walls.wall_heat_rate(gas, 2427.0, 2771.0, **kw)
    assert walls.wall_heat_rate(gas, 2427.0, 2771.0, stanton_number=0.001, **kw) == \
        pytest.approx(2.0 * analogy, rel=1e-14)
    with pytest.raises(ValueError, match="generator_stanton_number"):
        EngineConfig(generator_stanton_number=-0.1)
