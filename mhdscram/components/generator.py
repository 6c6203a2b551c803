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
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import numerics as nx
from ..flow import quasi1d as q1d
from ..config import EngineConfig
from ..flow.state import FlowState
from ..flow.walls import closed_duct_walls
from .duct import (COMPOSITION_SIZE, DuctResult, Parameters, duct_result, gas_from_state,
                   gas_kind, gas_moles, leaving, march_layout, reaction_sources)

PARAMETERS = Parameters((("moles", COMPOSITION_SIZE), ("conductivity", 1),
                         ("magnetic_field", 1), ("load_factor", 1), ("tan_angle", 1)))
"""The generator march's run-time parameters: composition, sigma [S/m], B [T], eta, tan(theta_M)."""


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

    def rhs(y, p):
        u, T, P, A = y[0], y[1], y[2], y[3]
        q = PARAMETERS.unpack(p)
        gas = gas_from_state(kind, q["moles"], y)
        sigma, beta = config.conductivity_model.transport(gas, P, T, q["conductivity"],
                                                          q["magnetic_field"])
        dq_em, dw_em = config.electrodes.rates(u, gas.density(P, T), sigma, beta,
                                               q["magnetic_field"], q["load_factor"])
        dq_em = dq_em if effects.em_energy else 0.0
        dw_em = dw_em if effects.em_momentum else 0.0
        q_wall, drag = closed_duct_walls(
            gas, u, T, A, width=width, friction_coefficient=config.generator_friction_coefficient,
            wall_temperature=config.generator_wall_temperature,
            recovery_factor=config.recovery_factor, softness=softness,
            heat=effects.wall_heat, friction=effects.friction)
        area_rate = width * q["tan_angle"] if effects.area_change else 0.0
        composition, r_log, h_comp = reaction_sources(gas, u, T, P)
        sources = q1d.Sources(heat=dq_em + q_wall, force=dw_em - drag, area_log=area_rate / A,
                              gas_constant_log=r_log, enthalpy_composition=h_comp)
        return q1d.Rates(sources, gas, area_rate=area_rate, wall_heat=q_wall, em_heat=dq_em,
                         em_work=dw_em, composition=composition)

    return q1d.build_march("generator", rhs, PARAMETERS.size, floor, config.jit,
                           **march_layout(kind))


def generator(inflow: FlowState, *, mass_flow, magnetic_field, load_factor, conductivity,
              angle=0.0, length=None, config: EngineConfig = EngineConfig(),
              effects: GeneratorEffects = GeneratorEffects(),
              steps: int | None = None) -> DuctResult:
    """March the MHD generator from ``inflow`` (its ``area`` set).

    Parameters
    ----------
    magnetic_field : B [T]; load_factor : eta = uB/E [-]; conductivity : sigma [S/m];
    angle : generator expansion angle theta_M [rad]; length : L_M [m] (default:
    ``config.geometry.generator_length``); steps : RK4 steps of the march (default:
    ``config.generator_steps``)
    """
    kind = gas_kind(inflow.gas)
    moles = gas_moles(inflow.gas)
    march = nx.cached_solver("generator", (config, effects, kind),
                             lambda: _build(config, effects, kind))
    p = PARAMETERS.pack(moles=moles, conductivity=conductivity, magnetic_field=magnetic_field,
                        load_factor=load_factor, tan_angle=nx.tan(angle))
    states = q1d.march(march, q1d.initial_state(inflow, inflow.area),
                       config.geometry.generator_length if length is None else length,
                       config.generator_steps if steps is None else steps, p)
    return leaving(config.chemistry, "generator",
                   duct_result(states, inflow, lambda x: inflow.gas, mass_flow))
