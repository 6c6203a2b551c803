"""MHD generator (section 4.4, appendix B): a channel of load factor eta > 1 in a field B.

The conductivity model (``config.conductivity_model``) gives sigma and the Hall
parameter beta at each station; the electrode wiring (``config.electrodes``,
:mod:`~mhdscram.components.electrodes`) gives the electromagnetic sources per unit
length,

    dq_EM/dx = J.E / (rho u)    [J/(kg m)]   (< 0 in a generator)
    dw_EM/dx = J_y B / rho      [m/s^2]      (Lorentz force, < 0)

which for the thesis' segmented Faraday channel are eqs. 4.4.7 and 4.4.9,
sigma u B^2 (1/eta^2 - 1/eta) / rho and sigma u B^2 (1/eta - 1) / rho. dq_EM is the
energy the field takes out of the gas: the electrical power that reaches the load
is -mdot integral dq_EM. dw_EM is the work of the Lorentz force per unit mass flow; it exceeds
|dq_EM| by the Joule heat, which stays in the gas (docs/model-notes.md,
Performance). Walls at 800 K with Cf = 0.001 (eqs. 4.4.6, 4.4.10), a straight upper
wall at the generator angle theta_M, the composition of the chemistry model (frozen in
the thesis; the kinetics' sources for a finite-rate gas).

Options (docs/model-notes.md, "The real MHD channel"): electrode voltage losses
(``config.electrode_losses``, :mod:`~mhdscram.components.electrode_losses`) put the sheaths
and the electrode walls' boundary layers in series with the core and the load; with
``config.electrode_sections`` each section of continuous electrodes holds one voltage, or
each Hall section carries one current, solved with the march
(:mod:`~mhdscram.components.sections`).
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import casadi as ca

from .. import numerics as nx
from ..flow import quasi1d as q1d
from ..config import EngineConfig
from ..flow.state import FlowState
from ..flow.walls import closed_duct_walls
from .electrodes import ElectrodeDrops, layer_conductivity, sectioned_state
from .sections import SectionSolver
from .duct import (COMPOSITION_SIZE, DuctResult, Parameters, duct_result, gas_from_state,
                   gas_kind, gas_moles, leaving, march_layout, reaction_sources)

PARAMETERS = Parameters((("moles", COMPOSITION_SIZE), ("conductivity", 1),
                         ("magnetic_field", 1), ("load_factor", 1), ("tan_angle", 1)))
"""The generator march's run-time parameters: composition, sigma [S/m], B [T], eta, tan(theta_M)."""
LOSS_PARAMETERS = Parameters(PARAMETERS.layout + (("upstream_length", 1),))
"""With electrode losses, also the hot section's length before the generator [m] (the
electrode boundary layers grow from the combustor entry)."""


SECTION_VALUE = (("section_value", 1),)
"""With ``electrode_sections``, last: the voltage [V] or current [A] of the step's section."""


def parameters(config: EngineConfig) -> Parameters:
    """The run-time parameters of the configuration's generator march."""
    if config.electrode_losses == "none" and config.electrode_sections is None:
        return PARAMETERS
    layout = LOSS_PARAMETERS.layout if config.electrode_losses != "none" else PARAMETERS.layout
    return Parameters(layout + (SECTION_VALUE if config.electrode_sections is not None else ()))


def station_state(config: EngineConfig, gas, *, velocity, temperature, pressure, area,
                  run_length, conductivity, magnetic_field, load_factor, section_value=None):
    """(sigma [S/m], beta [-], :class:`~mhdscram.components.electrodes.ElectrodeState`) at a
    generator station of channel ``area`` [m^2], ``run_length`` [m] from the combustor
    entry (floats, rows or CasADi): the configuration's conductivity, electrode-loss and
    wiring models; with ``electrode_sections``, the station's section at ``section_value``
    (its voltage [V] or Hall current [A])."""
    sigma, beta, density, drops = _station_parts(config, gas, velocity, temperature, pressure,
                                                 run_length, conductivity, magnetic_field)
    height = area / config.geometry.width
    if config.electrode_sections is None:
        state = config.electrodes.state(velocity, density, sigma, beta, magnetic_field,
                                        load_factor, height, drops)
    else:
        state = _sectioned(config, sigma, beta, velocity, magnetic_field, height, drops,
                           section_value)
    return sigma, beta, state


def _station_parts(config, gas, velocity, temperature, pressure, run_length, conductivity,
                   magnetic_field):
    """(sigma, beta, density, electrode drops or None) at a station."""
    model = config.conductivity_model
    sigma, beta = model.transport(gas, pressure, temperature, conductivity, magnetic_field)
    density = gas.density(pressure, temperature)
    wiring = config.electrodes.wiring
    drops = config.electrode_loss_model.drops(
        conductivity_at=lambda t: layer_conductivity(
            wiring, *model.transport(gas, pressure, t, conductivity, magnetic_field)),
        temperature=temperature, density=density, velocity=velocity, run_length=run_length)
    return sigma, beta, density, drops


def _sectioned(config, sigma, beta, velocity, magnetic_field, height, drops, section_value):
    return sectioned_state(config.electrodes.wiring, conductivity=sigma, hall_parameter=beta,
                           velocity=velocity, magnetic_field=magnetic_field, height=height,
                           width=config.geometry.width,
                           drops=ElectrodeDrops() if drops is None else drops,
                           section_value=section_value)


@dataclass(frozen=True)
class GeneratorEffects:
    """Which effects act (all, in the engine; one at a time in tables 4.7-4.10)."""

    em_energy: bool = True
    em_momentum: bool = True
    wall_heat: bool = True
    friction: bool = True
    area_change: bool = True


def _build(config: EngineConfig, effects: GeneratorEffects, kind):
    width = config.geometry.width
    floor = config.sonic_guard
    softness = config.wall_heat_softness if config.smooth else None

    layout = parameters(config)

    def rhs(y, p):
        u, T, P, A = y[0], y[1], y[2], y[3]
        q = layout.unpack(p)
        gas = gas_from_state(kind, q["moles"], y)
        density = gas.density(P, T)
        _, _, s = station_state(config, gas, velocity=u, temperature=T, pressure=P, area=A,
                                run_length=q.get("upstream_length", 0.0) + y[4],
                                conductivity=q["conductivity"],
                                magnetic_field=q["magnetic_field"],
                                load_factor=q["load_factor"],
                                section_value=q.get("section_value"))
        dq_em = s.energy_source(density) if effects.em_energy else 0.0
        dw_em = s.lorentz_force / density if effects.em_momentum else 0.0
        q_wall, drag = closed_duct_walls(
            gas, u, T, A, width=width, friction_coefficient=config.generator_friction_coefficient,
            wall_temperature=config.generator_wall_temperature,
            recovery_factor=config.recovery_factor, softness=softness,
            heat=effects.wall_heat, friction=effects.friction,
            stanton_number=config.generator_stanton_number)
        area_rate = width * q["tan_angle"] if effects.area_change else 0.0
        composition, r_log, h_comp = reaction_sources(gas, u, T, P)
        sources = q1d.Sources(heat=dq_em + q_wall, force=dw_em - drag, area_log=area_rate / A,
                              gas_constant_log=r_log, enthalpy_composition=h_comp)
        return q1d.Rates(sources, gas, area_rate=area_rate, wall_heat=q_wall, em_heat=dq_em,
                         em_work=dw_em, composition=composition)

    return q1d.build_march("generator", rhs, layout.size, floor, config.jit,
                           **march_layout(kind))


def generator(inflow: FlowState, *, mass_flow, magnetic_field, load_factor, conductivity,
              angle=0.0, length=None, config: EngineConfig = EngineConfig(),
              effects: GeneratorEffects = GeneratorEffects(),
              steps: int | None = None, upstream_length=0.0) -> DuctResult:
    """March the MHD generator from ``inflow`` (its ``area`` set).

    Parameters
    ----------
    magnetic_field : B [T]; load_factor : eta = uB/E [-]; conductivity : sigma [S/m];
    angle : generator expansion angle theta_M [rad]; length : L_M [m] (default:
    ``config.geometry.generator_length``); steps : RK4 steps of the march (default:
    ``config.generator_steps``); upstream_length : hot section before the generator [m]
    (where the electrode boundary layers start growing; > 0 for the turbulent correlation)
    """
    kind = gas_kind(inflow.gas)
    moles = gas_moles(inflow.gas)
    march = nx.cached_solver("generator", (config, effects, kind),
                             lambda: _build(config, effects, kind))
    extra = {} if config.electrode_losses == "none" else {"upstream_length": upstream_length}
    values = dict(moles=moles, conductivity=conductivity, magnetic_field=magnetic_field,
                  load_factor=load_factor, tan_angle=nx.tan(angle), **extra)
    length = config.geometry.generator_length if length is None else length
    steps = config.generator_steps if steps is None else steps
    y0 = q1d.initial_state(inflow, inflow.area)
    if config.electrode_sections is None:
        states = q1d.march(march, y0, length, steps, parameters(config).pack(**values))
        return leaving(config.chemistry, "generator",
                       duct_result(states, inflow, lambda x: inflow.gas, mass_flow))
    solver = nx.cached_solver("generator_sections", (config, effects, kind, steps),
                              lambda: _section_solver(config, kind, march, steps))
    base = _base_layout(config).pack(**values)
    z, states = solver.solve(_section_guess(config, inflow, values, length), y0,
                             length / steps, base)
    result = duct_result(states, inflow, lambda x: inflow.gas, mass_flow)
    return GeneratorResult(**{f.name: getattr(result, f.name) for f in fields(DuctResult)},
                           section_values=solver.station_values(z))


@dataclass(frozen=True, eq=False)
class GeneratorResult(DuctResult):
    """A generator loaded by sections: ``section_values``, the section voltage [V]
    (continuous) or Hall current [A] at every station (:mod:`~mhdscram.components.sections`)."""

    section_values: object = None


def _base_layout(config: EngineConfig) -> Parameters:
    """The march's parameters without the section value (its last)."""
    return Parameters(parameters(config).layout[:-1])


def _section_guess(config, inflow, values, length):
    """Section voltages u_in B h(x_mid) / eta of a straight channel, or zero Hall currents."""
    n = config.electrode_sections
    if config.electrodes.wiring == "hall":
        return [0.0] * n
    width = config.geometry.width
    return [inflow.velocity * values["magnetic_field"]
            * (inflow.area + width * values["tan_angle"] * length * (k + 0.5) / n) / width
            / values["load_factor"] for k in range(n)]


def _section_solver(config, kind, march, steps) -> SectionSolver:
    layout = _base_layout(config)
    hall_station = None
    if config.electrodes.wiring == "hall":
        hall_station = _hall_station(config, kind, parameters(config))
    return SectionSolver("generator_sections", march, wiring=config.electrodes.wiring,
                         sections=config.electrode_sections, steps=steps, n_base=layout.size,
                         unpack=layout.unpack, width=config.geometry.width,
                         hall_station=hall_station)


def _hall_station(config, kind, layout) -> ca.Function:
    """SX ``(y, p) -> (g0, s)``: -E_x at a station of a Hall section carrying no current,
    and its change per ampere of the section's current (the circuit is linear in it)."""
    y, p = ca.SX.sym("y", q1d.N_STATE), ca.SX.sym("p", layout.size)
    q = layout.unpack(p)
    u, T, P, A = y[0], y[1], y[2], y[3]
    gas = gas_from_state(kind, q["moles"], y)
    sigma, beta, _, drops = _station_parts(config, gas, u, T, P,
                                           q.get("upstream_length", 0.0) + y[4],
                                           q["conductivity"], q["magnetic_field"])
    open_circuit, unit = (-_sectioned(config, sigma, beta, u, q["magnetic_field"],
                                      A / config.geometry.width, drops, current).e_x
                          for current in (0.0, 1.0))
    return ca.Function("hall_station", [y, p], [open_circuit, unit - open_circuit])
