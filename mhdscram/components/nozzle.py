"""Nozzle (section 4.6): a closed duct, then an open section bounded below by the plume.

Closed section (4.6.1): an expanding duct whose upper wall rises at the
top-surface slope of eq. 3.3; adiabatic, with friction on the whole perimeter
2H + 2W; force from the momentum balance (eq. 4.6.1.2).

Open section (4.6.2): at every station the lower boundary is a pseudo-surface
whose deflection theta matches pressures (eq. 4.6.2.7): the engine flow turned
by theta in a Prandtl-Meyer expansion (eqs. 4.6.2.4-4.6.2.6, local gamma) must
reach the pressure behind the oblique shock that the same turn drives into the
freestream (eqs. 4.6.2.1-4.6.2.3, M0 and gamma0). theta = 0 where P <= P0. The
matching is solved inside every step by Newton's method on
ln P_exp - ln P_shock in the expanded Mach number, with analytic derivatives
(unrolled steps from the linearised solution; see docs/model-notes.md). Friction acts on the top surface only (c = W,
eq. 4.6.2.10); the force is the top-surface pressure integral (eqs. 4.6.2.11-12).
"""

from __future__ import annotations

from dataclasses import dataclass

from ..flow import gasdynamics as gd
from .. import numerics as nx
from ..flow import quasi1d as q1d
from ..config import EngineConfig
from ..flow.state import FlowState
from ..flow.walls import closed_duct_perimeter_over_area, friction_rate
from .duct import (COMPOSITION_SIZE, DuctResult, Parameters, duct_result, gas_from_state,
                   gas_kind, gas_moles, march_layout, reaction_sources)


@dataclass(frozen=True)
class NozzleEffects:
    """Which effects act (all, in the engine; one at a time in tables 4.11-4.13)."""

    friction: bool = True
    expansion: bool = True


def _log_shock_pressure(theta, mach0, gamma0):
    """ln(P_shock / P0) and its theta-derivative for a freestream turn (eqs. 4.6.2.1-3)."""
    beta = gd.oblique_shock_angle(mach0, theta, gamma0)
    s, c = nx.sin(beta), nx.cos(beta)
    ratio = 1.0 + 2.0 * gamma0 / (gamma0 + 1.0) * (mach0**2 * s**2 - 1.0)
    dlog_dbeta = 4.0 * gamma0 / (gamma0 + 1.0) * mach0**2 * s * c / ratio
    return nx.log(ratio), dlog_dbeta / gd.oblique_shock_deflection_slope(mach0, beta, gamma0)


def plume_mismatch(mach_exp, mach, pressure, gamma, mach0, pressure0, gamma0):
    """Pressure mismatch of a turn that expands the engine flow from ``mach`` to ``mach_exp``.

    Returns (ln P_exp - ln P_shock, its derivative in ln M_exp, the deflection theta):
    theta = nu(M_exp) - nu(M) (eq. 4.6.2.5), P_exp of eq. 4.6.2.6, P_shock of the
    freestream turned by theta (eqs. 4.6.2.1-4.6.2.3).
    """
    theta = gd.prandtl_meyer(mach_exp, gamma) - gd.prandtl_meyer(mach, gamma)
    t_exp = gd.stagnation_temperature_ratio(mach_exp, gamma)
    k = gamma / (gamma - 1.0)
    log_exp = k * (nx.log(gd.stagnation_temperature_ratio(mach, gamma)) - nx.log(t_exp))
    dlog_exp = -gamma * mach_exp**2 / t_exp            # d ln P_exp / d ln M_exp
    dtheta = nx.sqrt(mach_exp**2 - 1.0) / t_exp         # d theta / d ln M_exp
    log_shock, dlog_shock = _log_shock_pressure(theta, mach0, gamma0)
    return (nx.log(pressure / pressure0) + log_exp - log_shock,
            dlog_exp - dlog_shock * dtheta, theta)


def plume_deflection(mach, pressure, gamma, mach0, pressure0, gamma0, iterations=4):
    """Pseudo-surface deflection theta [rad] with P_exp = P_shock (eq. 4.6.2.7); 0 if P <= P0.

    The unknown is the expanded Mach number (so no inverse Prandtl-Meyer is
    needed inside the iteration); Newton in ln M_exp starts from the
    linearised turn theta_0 = ln(P/P0) / (k + k0), k = gamma M^2 / sqrt(M^2 - 1),
    mapped to M_exp by dM/dtheta of the expansion.
    """
    p_eff = nx.fmax(pressure, pressure0 * (1.0 + 1e-9))
    k = gamma * mach**2 / nx.sqrt(mach**2 - 1.0)
    k0 = gamma0 * mach0**2 / nx.sqrt(mach0**2 - 1.0)
    theta0 = nx.log(p_eff / pressure0) / (k + k0)
    log_m0 = nx.log(mach) + theta0 * gd.stagnation_temperature_ratio(mach, gamma) / nx.sqrt(
        mach**2 - 1.0)

    def mismatch(log_m):
        return plume_mismatch(nx.exp(log_m), mach, p_eff, gamma, mach0, pressure0, gamma0)

    log_m = nx.newton(lambda z: mismatch(z)[0], lambda z: mismatch(z)[1], log_m0, iterations)
    return nx.where(pressure > pressure0, mismatch(log_m)[2], 0.0)


CLOSED = Parameters((("moles", COMPOSITION_SIZE), ("slope", 1)))
"""The closed nozzle march's parameters: composition, tan(theta_N)."""
OPEN = Parameters((("moles", COMPOSITION_SIZE), ("slope", 1), ("mach0", 1), ("pressure0", 1),
                   ("gamma0", 1)))
"""The open nozzle march's parameters: composition, tan(theta_N), the freestream's M, P, gamma."""


def _build_closed(config: EngineConfig, effects: NozzleEffects, kind):
    width = config.geometry.width
    floor = config.sonic_guard

    def rhs(y, p):
        u, A = y[0], y[3]
        q = CLOSED.unpack(p)
        gas = gas_from_state(kind, q["moles"], y)
        area_rate = width * q["slope"] if effects.expansion else 0.0
        drag = friction_rate(
            u, friction_coefficient=config.nozzle_friction_coefficient,
            perimeter_over_area=closed_duct_perimeter_over_area(A, width)) if effects.friction else 0.0
        composition, r_log, h_comp = reaction_sources(gas, u, y[1], y[2])
        return q1d.Rates(q1d.Sources(force=-drag, area_log=area_rate / A,
                                     gas_constant_log=r_log, enthalpy_composition=h_comp),
                         gas, area_rate=area_rate, composition=composition)

    return q1d.build_march("nozzle_closed", rhs, CLOSED.size, floor, config.jit,
                           **march_layout(kind))


def _build_open(config: EngineConfig, effects: NozzleEffects, kind):
    width = config.geometry.width
    floor = config.sonic_guard

    def rhs(y, p):
        u, T, P, A = y[0], y[1], y[2], y[3]
        q = OPEN.unpack(p)
        gas = gas_from_state(kind, q["moles"], y)
        slope = q["slope"]
        theta = plume_deflection(gas.mach(T, u), P, gas.gamma(T), q["mach0"], q["pressure0"],
                                 q["gamma0"])
        area_rate = width * (slope + nx.tan(theta)) if effects.expansion else 0.0
        drag = friction_rate(u, friction_coefficient=config.nozzle_friction_coefficient,
                             perimeter_over_area=width / A) if effects.friction else 0.0
        composition, r_log, h_comp = reaction_sources(gas, u, T, P)
        return q1d.Rates(q1d.Sources(force=-drag, area_log=area_rate / A,
                                     gas_constant_log=r_log, enthalpy_composition=h_comp),
                         gas, area_rate=area_rate, top_force=P * width * slope,
                         composition=composition)

    return q1d.build_march("nozzle_open", rhs, OPEN.size, floor, config.jit,
                           **march_layout(kind))


@dataclass(frozen=True, eq=False)
class NozzleResult:
    """Closed and open sections; ``force`` [N] is their sum (F_NC + F_NO)."""

    closed: DuctResult
    open: DuctResult | None

    @property
    def outflow(self) -> FlowState:
        return (self.open or self.closed).outflow

    @property
    def force(self):
        return self.closed.force + (self.open.force if self.open is not None else 0.0)


def nozzle(inflow: FlowState, *, mass_flow, slope, freestream=None,
           config: EngineConfig = EngineConfig(),
           effects: NozzleEffects = NozzleEffects()) -> NozzleResult:
    """March the closed then the open nozzle section from ``inflow`` (its ``area`` set).

    ``slope`` is tan(theta_N) of eq. 3.3; ``freestream`` a FlightCondition (needed when
    part of the nozzle is open).
    """
    geo = config.geometry
    kind, moles = gas_kind(inflow.gas), gas_moles(inflow.gas)
    closed_march = nx.cached_solver("nozzle_closed", (config, effects, kind),
                                    lambda: _build_closed(config, effects, kind))
    states = q1d.march(closed_march, q1d.initial_state(inflow, inflow.area),
                       geo.nozzle_closed_length, config.nozzle_closed_steps,
                       CLOSED.pack(moles=moles, slope=slope))
    closed = duct_result(states, inflow, lambda x: inflow.gas, mass_flow)
    open_length = geo.nozzle_length - geo.nozzle_closed_length
    if open_length <= 0.0:
        return NozzleResult(closed, None)
    open_march = nx.cached_solver("nozzle_open", (config, effects, kind),
                                  lambda: _build_open(config, effects, kind))
    p = OPEN.pack(moles=moles, slope=slope, mach0=freestream.mach,
                  pressure0=freestream.pressure, gamma0=freestream.gamma)
    start = closed.outflow
    states = q1d.march(open_march, q1d.initial_state(start, start.area, geo.nozzle_closed_length),
                       open_length, config.nozzle_open_steps, p)
    top_force = states[q1d.STATE.index("top_force"), -1]
    opened = duct_result(states, start, lambda x: inflow.gas, mass_flow,
                         force=lambda outflow: top_force)
    return NozzleResult(closed, opened)
