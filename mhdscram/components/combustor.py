"""Combustor (section 4.3): heat release by a burning-efficiency law, wall heat, friction,
area expansion and the change of composition as hydrogen burns.

* Burning efficiency eq. 4.3.14: eta_b(x) = 1 - exp(-alpha x / (u_B tau)), with
  alpha = 13.3, tau = 1 ms and u_B the inlet-exit velocity (before injection,
  docs/model-notes.md, Combustor); heat release dq = q_comb d eta_b (eqs. 4.3.11-4.3.12).
* Composition eqs. 4.3.27-4.3.31: per unit of eta_b, n_f kmol of H2 and n_f/2 of
  O2 become n_f of H2O (n_f: fuel moles per kg of mixture). In moles per kg the
  composition is linear in eta_b, so R and h change by exact derivatives.
* Wall heat eq. 4.3.24 (T_w = 1000 K, Cf = 0.007) and friction eq. 4.3.26.
* Area: a straight upper wall at the combustor angle theta_B.
* Force eq. 4.3.34 from the momentum balance between entry and exit.
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import numerics as nx
from ..flow import quasi1d as q1d
from ..config import EngineConfig
from ..flow.state import FlowState
from ..gas.finite_rate import injected
from ..gas.shifting import composition_slope, reacting_composition
from ..gas.thermo import Mixture
from ..flow.walls import closed_duct_walls
from .duct import (COMPOSITION_SIZE, DuctResult, Parameters, SeededGas, duct_result,
                   gas_from_moles, gas_kind, gas_moles, leaving, march_layout,
                   reaction_sources)

PARAMETERS = Parameters((("moles", COMPOSITION_SIZE), ("fuel_moles", 1), ("burn_rate", 1),
                         ("heat_of_combustion", 1), ("tan_angle", 1)))
"""The combustor march's run-time parameters: entry composition, n_f [kmol/kg],
alpha / (u_B tau) [1/m], q_comb [J/kg], tan(theta_B)."""


@dataclass(frozen=True)
class CombustorEffects:
    """Which effects act (all, in the engine; one at a time in tables 4.4-4.6)."""

    heat_release: bool = True
    wall_heat: bool = True
    friction: bool = True
    area_change: bool = True
    composition_change: bool = True


def burn_rate(config: EngineConfig, burn_velocity):
    """alpha / (u_B tau) [1/m]."""
    return config.burn_rate_coefficient / (burn_velocity * config.chemical_time)


def _composition(kind, nu0, dnu, eta):
    """The gas after a fraction eta of the fuel has burned (eq. 4.3.28)."""
    return gas_from_moles(kind, [n + eta * d for n, d in zip(nu0, dnu)] + list(nu0[4:]))


def _reacting_kind(kind):
    """The march's gas kind with equilibrium chemistry (the seed record kept)."""
    if kind[0] == "seeded":
        return ("seeded", kind[1], ("equilibrium", None))
    return ("equilibrium", None)


def _reacting(kind, nu0, eta, T=None, P=None):
    """The reacting mixture in equilibrium at (T, P) after the burn law has let in eta."""
    return gas_from_moles(_reacting_kind(kind),
                          list(reacting_composition(nu0[:4], eta)) + list(nu0[4:]), T, P)


def _finite_rate_kind(config, kind):
    """The march's gas kind with finite-rate chemistry (the seed record kept)."""
    base = injected((0.0,) * 4, config.chemistry.mechanism, config.chemistry.integrator).key()
    return ("seeded", kind[1], base) if kind[0] == "seeded" else base


def _finite_rate_gas(config, kind, nu0, rows=None):
    """The finite-rate gas of composition ``rows`` (the march's; default: at injection)."""
    gas = injected(nu0, config.chemistry.mechanism, config.chemistry.integrator)
    gas = gas if rows is None else gas.with_moles(rows)
    return SeededGas(gas, kind[1], nu0[4]) if kind[0] == "seeded" else gas


def _finite_rate_reaction(config, effects, kind, q, deta, y):
    """(gas, 0, R'/R, hc', row rates): the kinetics reacts the mixture, and the burn law
    moves n_f d eta_b of fuel from the unmixed row into its H2 (R and h do not change by
    that move). The heat release is the formation enthalpies', as in equilibrium
    (``effects.heat_release``)."""
    rows = [y[i] for i in range(q1d.N_STATE, y.numel())]
    gas = _finite_rate_gas(config, kind, q["moles"], rows)
    if not effects.heat_release:
        return gas, 0.0, 0.0, 0.0, (0.0,) * len(rows)
    rates, r_log, h_comp = reaction_sources(gas, y[0], y[1], y[2])
    mixing = 1e3 * q["moles"][2] * deta
    moved = {config.chemistry.mixing_row: mixing, len(rows) - 1: -mixing}
    return gas, 0.0, r_log, h_comp, tuple(r + moved.get(k, 0.0) for k, r in enumerate(rates))


def _frozen_reaction(config, effects, kind, q, burned, deta, T, P):
    """(gas, heat release q_comb d eta_b, R'/R, hc') of the thesis' complete reaction."""
    dnu = config.chemistry.reaction_moles(q["fuel_moles"])
    gas = _composition(kind, q["moles"], dnu, burned)
    release = q["heat_of_combustion"] * deta if effects.heat_release else 0.0
    r_log, h_comp = 0.0, 0.0
    if effects.composition_change and isinstance(gas, Mixture):
        r_log = gas.dR_dmoles(dnu) * deta / gas.R
        h_comp = gas.dh_dmoles(T, dnu) * deta
    return gas, release, r_log, h_comp


def _equilibrium_reaction(config, effects, kind, q, burned, deta, T, P):
    """(gas, 0, R'/R, hc') in shifting equilibrium: the heat is released through the
    formation enthalpies of the fuel joining the reacting mixture (hc' < 0), so heat
    release and composition change are one effect (``effects.heat_release``)."""
    gas = _reacting(kind, q["moles"], burned, T, P)
    if not effects.heat_release:
        return gas, 0.0, 0.0, 0.0
    r_log, h_comp = gas.composition_rates([d * deta for d in composition_slope(q["moles"][:4])])
    return gas, 0.0, r_log, h_comp


def _build(config: EngineConfig, effects: CombustorEffects, kind):
    width = config.geometry.width
    floor = config.sonic_guard
    softness = config.wall_heat_softness if config.smooth else None
    reaction = _equilibrium_reaction if config.chemistry.equilibrium else _frozen_reaction
    finite_rate = config.chemistry.finite_rate

    def rhs(y, p):
        u, T, P, A, x = y[0], y[1], y[2], y[3], y[4]
        q = PARAMETERS.unpack(p)
        burned, deta = config.chemistry.burning(x, q["burn_rate"])
        composition = ()
        if finite_rate:
            gas, release, r_log, h_comp, composition = _finite_rate_reaction(
                config, effects, kind, q, deta, y)
        else:
            gas, release, r_log, h_comp = reaction(config, effects, kind, q, burned, deta, T, P)
        q_wall, drag = closed_duct_walls(
            gas, u, T, A, width=width, friction_coefficient=config.combustor_friction_coefficient,
            wall_temperature=config.combustor_wall_temperature,
            recovery_factor=config.recovery_factor, softness=softness,
            heat=effects.wall_heat, friction=effects.friction)
        area_rate = width * q["tan_angle"] if effects.area_change else 0.0
        sources = q1d.Sources(q_wall + release, -drag, area_rate / A, r_log, h_comp)
        return q1d.Rates(sources, gas, area_rate=area_rate, wall_heat=q_wall,
                         composition=composition)

    layout = march_layout(_finite_rate_kind(config, kind)) if finite_rate else {}
    return q1d.build_march("combustor", rhs, PARAMETERS.size, floor, config.jit, **layout)


def combustor(inflow: FlowState, *, mass_flow, burn_velocity, fuel_moles=0.0, angle=0.0,
              length=None, config: EngineConfig = EngineConfig(),
              effects: CombustorEffects = CombustorEffects(),
              heat_of_combustion=None, steps: int | None = None) -> DuctResult:
    """March the combustor from the mixed state ``inflow`` (its ``area`` set).

    Parameters
    ----------
    mass_flow : mdot_T through the combustor [kg/s]
    burn_velocity : u_B of eq. 4.3.14 [m/s]
    fuel_moles : n_f, moles of fuel per kg of mixture [kmol/kg]
    angle : combustor expansion angle theta_B [rad]
    length : L_B [m] (default: ``config.geometry.combustor_length``)
    heat_of_combustion : q_comb [J/kg] (default: the fuel's, eq. 4.3.12)
    steps : RK4 steps of the march (default: ``config.combustor_steps``)
    """
    kind = gas_kind(inflow.gas)
    nu0 = gas_moles(inflow.gas)
    q = config.fuel.heat_of_combustion if heat_of_combustion is None else heat_of_combustion
    rate = burn_rate(config, burn_velocity)
    march = nx.cached_solver("combustor", (config, effects, kind),
                             lambda: _build(config, effects, kind))
    p = PARAMETERS.pack(moles=nu0, fuel_moles=fuel_moles, burn_rate=rate,
                        heat_of_combustion=q, tan_angle=nx.tan(angle))
    start = q1d.initial_state(inflow, inflow.area)
    if config.chemistry.finite_rate:
        start += list(_finite_rate_gas(config, kind, nu0).marched)
    states = q1d.march(march, start,
                       config.geometry.combustor_length if length is None else length,
                       config.combustor_steps if steps is None else steps, p)

    def gas_along(x):
        burned = config.chemistry.burning(x, rate)[0]
        if config.chemistry.finite_rate:  # its composition: the marched rows
            return _finite_rate_gas(config, kind, nu0)
        if config.chemistry.equilibrium:
            return _reacting(kind, nu0, burned)
        return _composition(kind, nu0, config.chemistry.reaction_moles(fuel_moles), burned)

    return leaving(config.chemistry, "combustor", duct_result(states, inflow, gas_along,
                                                              mass_flow))
