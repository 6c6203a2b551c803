"""The flowpath assembled: inlet -> mixer -> combustor -> generator -> nozzle (section 4).

The flight condition and the inlet follow from the flight Mach number (they
depend on nothing downstream). The mixer, combustor and generator depend on the
fuel's injection temperature, which the thermal balance (section 4.5) sets from
their own wall heat: that fixed point is a CasADi rootfinder whose residual
marches all three, parametrised by the design and the inlet-exit state. The
nozzle and the figures of merit follow. :func:`flowpath` is written once;
called with floats it is the analysis path, called with MX symbols it builds
:func:`engine_function`, one differentiable ``casadi.Function`` of the flight
Mach number and the design: a new Mach number costs an evaluation, not a build.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import partial

import casadi as ca
import numpy as np

from . import cache
from . import numerics as nx
from .flow.atmosphere import FlightCondition, flight_condition
from .components.combustor import combustor
from .components.cooling import CoolingResult, cooling_cascade
from .components.duct import DuctResult, SeededGas
from .components.generator import generator, station_state
from .components.inlet import InletResult, inlet
from .components.magnet import generator_channel_volume, magnet_mass, magnet_stored_energy
from .components.mixer import MixerResult, mix
from .components.nozzle import NozzleResult, nozzle
from .components.models import SeededConductivity
from .config import EngineConfig
from .errors import InputError
from .gas.species import ATOMIC_WEIGHTS
from .performance import ideal_isp, ideal_isp_fit, specific_impulses
from .flow.state import STATION_FIELDS, FlowState
from .gas.thermo import air
from .registry import BASE_CASE, DESIGN, MACH_RANGE, range_issue

STATIONS = ("freestream", "inlet_shock1", "inlet_exit", "combustor_entry", "combustor_exit",
            "generator_exit", "nozzle_closed_exit", "nozzle_exit")
PROFILE_FIELDS = ("x", "mach", "pressure", "temperature", "velocity", "area")
FORCES = ("inlet", "mixer", "combustor", "generator", "nozzle_closed", "nozzle_open")
INJECTION_GUESS = 500.0
"""Start of the fuel injection total temperature for the balance [K]."""
BALANCE_ROUNDS = 2
"""Rounds of two fixed-point passes and Aitken's extrapolation that solve the thermal
balance in the engine function, the first with the coarse march of
:data:`BALANCE_COARSE_STEPS`. The cascade is a strong contraction (|dT_fB/dT_f| < 0.2
over M8-M16), so each round squares the error: from the 500 K start two rounds land
within 1e-6 K of the root at the base cases and at 84 % of a grid of unchoked designs,
within :data:`BALANCE_ACCURACY` at 99.3 % (docs/model-notes.md, "Thermal balance"),
tighter than the thesis' 1e-3 relative stop."""
BALANCE_COARSE_STEPS = 50
"""Largest number of RK4 steps of the combustor and the generator in the balance's first
round: the same compiled steps, a quarter of the work at the default 200. Its fixed point
lies within 0.06 K of the fine march's (M8-M16), an error the next round's extrapolation
squares like its own (docs/model-notes.md, "Thermal balance")."""
BALANCE_ACCURACY = 1e-5
"""Largest residual [K] :func:`~mhdscram.analysis.evaluate` accepts without a second
call of the engine with :data:`BALANCE_RETRY_ROUNDS` rounds. Near choking the cascade's
map is strongly curved and two rounds can leave 2e-4 K (M10, 3 T, theta_M 1.25 deg),
which moves the delivered power by 2.4e-5 relative there."""
BALANCE_RETRY_ROUNDS = 4
"""Rounds of :func:`~mhdscram.analysis.evaluate`'s second call of a design whose balance
:data:`BALANCE_ROUNDS` rounds left between :data:`BALANCE_ACCURACY` and
:data:`BALANCE_RETRY_RESIDUAL` with every output finite: where the cooling cascade's map
has a kink near the root (its slope jumps from -0.08 to -0.37 at M12, 2.5 T, eta 1.22,
theta_M 15 deg) two rounds leave 0.012 K, four 5.7e-13 K."""
BALANCE_RETRY_RESIDUAL = 1.0
"""Largest residual [K] of a balance that is only slow, not failed, and worth the second
call (a choked exact march leaves its passes jumping by far more)."""
BALANCE_TOLERANCE = 1e-3
"""Largest thermal-balance residual |T_fB(T_f) - T_f| [K] (output ``balance_residual``)
of a converged balance (:data:`BALANCE_ACCURACY` after :func:`mhdscram.evaluate`'s
second call where the flow is unchoked); more means the fixed point failed (in practice:
a choked exact march, whose numbers mean nothing).
:func:`mhdscram.evaluate` reports it as a model limit."""


@dataclass(frozen=True, eq=False)
class Flowpath:
    """Every component's result for one design (floats or CasADi expressions)."""

    flight: FlightCondition
    inlet: InletResult
    mixer: MixerResult
    combustor: DuctResult
    generator: DuctResult
    cooling: CoolingResult
    nozzle: NozzleResult | None
    design: dict
    fuel_temperature: object
    """The fuel injection total temperature T_f the hot section was marched with [K]."""


def _radians(design):
    return design["combustor_angle_deg"] * (math.pi / 180.0), \
        design["generator_angle_deg"] * (math.pi / 180.0)


def hot_section(entry: FlowState, air_flow, design: dict, fuel_total_temperature,
                config: EngineConfig, march_steps: int | None = None):
    """Mixer, combustor, generator and their cooling for one fuel injection temperature.

    ``entry`` is the inlet-exit state (with its area), ``air_flow`` the captured air [kg/s];
    ``march_steps``: at most this many RK4 steps in the combustor and in the generator
    (default: the config's).
    """
    theta_b, theta_m = _radians(design)
    mixed = mix(entry, air_area=entry.area, air_flow=air_flow,
                fuel_total_temperature=fuel_total_temperature, fuel=config.fuel,
                options=config.thermo)
    burner = combustor(_seeded(mixed.outflow, design, config), mass_flow=mixed.mass_flow,
                       burn_velocity=entry.velocity, fuel_moles=mixed.fuel_moles,
                       angle=theta_b, length=design["combustor_length"], config=config,
                       steps=_at_most(config.combustor_steps, march_steps))
    gen = generator(burner.outflow, mass_flow=mixed.mass_flow,
                    magnetic_field=design["magnetic_field"], load_factor=design["load_factor"],
                    conductivity=design["conductivity"], angle=theta_m,
                    length=design["generator_length"], config=config,
                    steps=_at_most(config.generator_steps, march_steps),
                    upstream_length=design["combustor_length"])
    cooling = cooling_cascade(
        -mixed.mass_flow * gen.integral("wall_heat"), -mixed.mass_flow * burner.integral("wall_heat"),
        mixed.fuel_flow, fuel=config.fuel,
        generator_wall_temperature=config.generator_wall_temperature,
        combustor_wall_temperature=config.combustor_wall_temperature,
        softness=config.cooling_softness if config.smooth else None)
    return mixed, burner, gen, cooling


def _at_most(steps: int, limit: int | None) -> int:
    return steps if limit is None else min(steps, limit)


def _seeded(state: FlowState, design: dict, config: EngineConfig) -> FlowState:
    """The mixed state carrying the seed's atoms, Y / M_seed [mol/kg], for a seeded plasma
    (a trace: the gas' own properties are kept; docs/model-notes.md, "Seeded conductivity")."""
    if not isinstance(config.conductivity_model, SeededConductivity):
        return state
    seed = config.conductivity_model.seed
    gas = SeededGas(state.gas, seed, design["seed_mass_fraction"] / ATOMIC_WEIGHTS[seed])
    return replace(state, gas=gas)


def seed_flow(mass_flow, seed_mass_fraction):
    """Seed flow [kg/s] for Y kg of seed per kg of flow: Y / (1 - Y) mdot (mdot: air + fuel)."""
    return seed_mass_fraction / (1.0 - seed_mass_fraction) * mass_flow


ENTRY = ("pressure", "temperature", "velocity", "area")
"""Inlet-exit state that parametrises the thermal balance (with the air flow)."""


def _balance_residual(config: EngineConfig, x, p):
    design = dict(zip(DESIGN, [p[i] for i in range(len(DESIGN))]))
    n = len(DESIGN)
    entry = FlowState(p[n], p[n + 1], p[n + 2], air(config.thermo), p[n + 3])
    *_, cooling = hot_section(entry, p[n + 4], design, 1000.0 * x[0], config)
    return x[0] - cooling.injection_temperature / 1000.0


def _balance_root(config: EngineConfig) -> nx.ImplicitSolver:
    """The balance as an implicit function of the design and the inlet exit: it takes the
    converged fixed point as its root and supplies the implicit-function derivative."""
    return nx.ImplicitSolver("thermal_balance", partial(_balance_residual, config), nx=1,
                             np_=len(DESIGN) + len(ENTRY) + 1, symbol=ca.MX, max_iter=0)


def balance_temperature(injection, rounds: int):
    """T_f of the balance from ``injection(T_f, march_steps)`` (the cooling's injection
    temperature after a pass marched in at most ``march_steps`` steps; None: the config's):
    one round of the coarse march of :data:`BALANCE_COARSE_STEPS`, then ``rounds`` - 1 fine
    rounds from its result, or from :data:`INJECTION_GUESS` where that is no temperature
    (NaN: a smooth march past its choked margin)."""
    coarse = balance_fixed_point(partial(injection, march_steps=BALANCE_COARSE_STEPS), 1)
    usable = nx.logical_and(coarse > 0.0, coarse < 1e4)
    return balance_fixed_point(partial(injection, march_steps=None), rounds - 1,
                               nx.where(usable, coarse, INJECTION_GUESS))


def balance_fixed_point(cascade, rounds: int, start=INJECTION_GUESS):
    """T_f = T_fB(T_f) (section 4.5) by ``rounds`` of two passes of ``cascade`` (T_f -> the
    cooling's injection temperature) and Aitken's extrapolation (:func:`numerics.aitken`)."""
    x = start
    for _ in range(rounds):
        x1 = cascade(x)
        x = nx.aitken(x, x1, cascade(x1))
    return x


def inlet_for(mach, config: EngineConfig):
    """Freestream and inlet at flight Mach ``mach`` (floats or MX)."""
    flight = flight_condition(mach, air(config.thermo))
    return flight, inlet(flight, config.geometry)


def flowpath(mach, design: dict, config: EngineConfig = EngineConfig(),
             rounds: int = BALANCE_ROUNDS) -> Flowpath:
    """The whole engine for one design: floats in, floats out; MX in, MX out (the thermal
    balance by :func:`balance_temperature` in ``rounds`` rounds)."""
    flight, intake = inlet_for(mach, config)
    entry, air_flow = intake.exit, intake.mass_flow
    root = nx.cached_solver("thermal_balance", config, lambda: _balance_root(config))

    def injection(t, march_steps):
        return hot_section(entry, air_flow, design, t, config,
                           march_steps)[3].injection_temperature
    start = balance_temperature(injection, rounds)
    (t_inject,) = root([start / 1000.0], [design[k] for k in DESIGN]
                       + [getattr(entry, k) for k in ENTRY] + [air_flow])
    mixed, burner, gen, cooling = hot_section(entry, air_flow, design, 1000.0 * t_inject, config)
    theta_b, theta_m = _radians(design)
    exhaust = nozzle(gen.outflow, mass_flow=mixed.mass_flow,
                     slope=config.geometry.nozzle_slope(theta_b, theta_m,
                                                        design["combustor_length"],
                                                        design["generator_length"]),
                     freestream=flight, config=config)
    return Flowpath(flight, intake, mixed, burner, gen, cooling, exhaust, design,
                    1000.0 * t_inject)


def _station(state: FlowState) -> dict:
    return {name: getattr(state, name) for name in STATION_FIELDS}


def outputs(path: Flowpath, config: EngineConfig) -> dict:
    """Named outputs of a flowpath: figures of merit, stations, forces, profiles."""
    flight, intake, mixed = path.flight, path.inlet, path.mixer
    noz = path.nozzle
    forces = {"inlet": intake.force, "mixer": mixed.force, "combustor": path.combustor.force,
              "generator": path.generator.force, "nozzle_closed": noz.closed.force,
              "nozzle_open": noz.open.force if noz.open is not None else 0.0}
    thrust = sum(forces.values())  # eq. 5.1
    mdot = mixed.mass_flow
    lorentz = -mdot * path.generator.integral("em_work")  # eq. 5.4
    electric = -mdot * path.generator.integral("em_heat")
    out = {"thrust": thrust, "lorentz_power": lorentz, "electric_power": electric,
           "joule_power": lorentz - electric,
           "fuel_flow": mixed.fuel_flow, "fuel_flow_balanced": path.cooling.coolant_flow,
           "air_flow": mixed.air_flow, "mass_flow": mdot,
           "fuel_injection_temperature": path.cooling.injection_temperature,
           "combustor_wall_heat": -mdot * path.combustor.integral("wall_heat"),
           "generator_wall_heat": -mdot * path.generator.integral("wall_heat")}
    seed = seed_flow(mdot, path.design["seed_mass_fraction"])
    out.update(specific_impulses(
        thrust=thrust, fuel_flow=mixed.fuel_flow + seed,
        fuel_flow_balanced=path.cooling.coolant_flow + seed,
        lorentz_power=lorentz, electric_power=electric, flight_velocity=flight.velocity))
    out["ideal_isp"] = ideal_isp(
        flight.mach, flight.temperature, fuel_air_ratio=config.fuel.stoichiometric_ratio,
        heat_per_air_mass=config.fuel.heating_value * config.fuel.stoichiometric_ratio,
        R=air().R)
    out["ideal_isp_fit"] = ideal_isp_fit(flight.mach)
    comb, gen = path.combustor.profile_states(), path.generator.profile_states()
    out["min_mach_combustor"] = nx.vmin(comb.mach)
    out["min_mach_generator"] = nx.vmin(gen.mach)
    out["max_temperature_combustor"] = nx.vmax(comb.temperature)
    out["max_temperature_generator"] = nx.vmax(gen.temperature)
    out["max_temperature"] = nx.fmax(out["max_temperature_combustor"],
                                     out["max_temperature_generator"])
    for name, states in (("combustor", comb), ("generator", gen)):  # path constraints
        out[f"{name}.mach"] = states.mach
        out[f"{name}.temperature"] = states.temperature
    out.update(_electrodynamics(path, gen, config))
    out.update(_magnet(path, config))
    for name, value in forces.items():
        out[f"force_{name}"] = value
    stations = {"freestream": intake.freestream, "inlet_shock1": intake.shock1,
                "inlet_exit": intake.exit, "combustor_entry": mixed.outflow,
                "combustor_exit": path.combustor.outflow,
                "generator_exit": path.generator.outflow,
                "nozzle_closed_exit": noz.closed.outflow, "nozzle_exit": noz.outflow}
    for station, state in stations.items():
        for name, value in _station(state).items():
            out[f"{station}.{name}"] = value if value is not None else 0.0
    out.update(_profiles(path, config))
    out["balance_residual"] = path.cooling.injection_temperature - path.fuel_temperature
    return out


GENERATOR_PROFILES = ("x", "channel_height", "conductivity", "hall_parameter", "j_x", "j_y",
                      "e_x", "e_y", "power_density", "faraday_voltage", "hall_current",
                      "electrode_drop")
"""Rows of ``EngineResult.generator_profiles`` at every generator station: x from the
generator entry [m], channel height [m], sigma [S/m], beta, the core's J_x and the
electrode current density J_y [A/m^2], E_x and the load's E_y [V/m], the delivered power
density -J.E [W/m^3], the load voltage E_y h [V], the axial current J_x h_core w [A] and
the electrode drop (sheaths and layers) [V]."""


def _electrodynamics(path: Flowpath, gen: FlowState, config: EngineConfig) -> dict:
    """Rows at every generator station (``gen``, the profile states) from the march's own
    conductivity, electrode-loss and electrode models (:data:`GENERATOR_PROFILES` as
    ``generator_profile.<name>``), and the path rows with their extremes: the Hall
    parameter beta, the Faraday-wall current density -J_y [A/m^2], the axial (Hall) field
    -E_x and the transverse (Faraday) field E_y [V/m], each >= 0 in a generator, and with an
    electrode pitch the Hall voltage across one gap -E_x pitch [V]."""
    design = path.design
    x = path.generator.row("x")
    height = gen.area / config.geometry.width
    sigma, beta, s = station_state(
        config, gen.gas, velocity=gen.velocity, temperature=gen.temperature,
        pressure=gen.pressure, area=gen.area, run_length=design["combustor_length"] + x,
        conductivity=design["conductivity"], magnetic_field=design["magnetic_field"],
        load_factor=design["load_factor"],
        section_value=getattr(path.generator, "section_values", None))
    like = 0.0 * gen.temperature  # a model may give a station-independent value: broadcast it
    rows = {"hall_parameter": beta, "electrode_current_density": s.electrode_current_density,
            "hall_field": -s.e_x, "faraday_field": s.e_y}
    if config.electrode_pitch is not None:  # the Hall field across one inter-electrode gap
        rows["interelectrode_voltage"] = -s.e_x * config.electrode_pitch
    out = {f"generator.{name}": value + like for name, value in rows.items()}
    out.update({f"max_{name}": nx.vmax(out[f"generator.{name}"]) for name in rows})
    profile = {"x": x, "channel_height": height, "conductivity": sigma, "hall_parameter": beta,
               "j_x": s.j_x, "j_y": s.j_y, "e_x": s.e_x, "e_y": s.e_y,
               "power_density": s.delivered_power, "faraday_voltage": s.e_y * height,
               "hall_current": s.j_x * s.core_fraction * gen.area,
               "electrode_drop": s.electrode_drop}
    out.update({f"generator_profile.{name}": profile[name] + like
                for name in GENERATOR_PROFILES})
    return out


def _magnet(path: Flowpath, config: EngineConfig) -> dict:
    """Stored field energy [J] over the generator channel and, given a specific stored
    energy, the magnet's mass [kg] (:mod:`~mhdscram.components.magnet`)."""
    volume = generator_channel_volume(path.generator.inflow.area, _radians(path.design)[1],
                                      length=path.design["generator_length"],
                                      width=config.geometry.width)
    energy = magnet_stored_energy(path.design["magnetic_field"], volume,
                                  config.magnet_volume_factor)
    out = {"magnet_stored_energy": energy}
    if config.magnet_specific_stored_energy is not None:
        out["magnet_mass"] = magnet_mass(energy, config.magnet_specific_stored_energy)
    return out


def _profiles(path: Flowpath, config: EngineConfig) -> dict:
    """Rows along x from the nose over the whole flowpath (inlet as its three stations)."""
    geo = config.geometry
    intake = path.inlet
    x_lip = (geo.inlet_height + intake.cowl_height) * nx.cot(intake.beta1)
    marched = [path.combustor, path.generator, path.nozzle.closed]
    if path.nozzle.open is not None:
        marched.append(path.nozzle.open)
    l_b, l_m = path.design["combustor_length"], path.design["generator_length"]
    offsets = [geo.inlet_length, geo.inlet_length + l_b, geo.inlet_length + l_b + l_m,
               geo.inlet_length + l_b + l_m]
    rows = {name: [] for name in PROFILE_FIELDS}
    for x, state in ((0.0, intake.freestream), (x_lip, intake.shock1),
                     (geo.inlet_length, intake.exit)):
        for name in PROFILE_FIELDS[1:]:
            rows[name].append(getattr(state, name))
        rows["x"].append(x)
    for duct, offset in zip(marched, offsets):
        states = duct.profile_states()
        rows["x"].append(duct.row("x") + offset)
        for name in PROFILE_FIELDS[1:]:
            rows[name].append(getattr(states, name))
    return {f"profile.{name}": nx.concat(parts) for name, parts in rows.items()}


INPUTS = ("mach",) + DESIGN
"""Inputs of the general engine function: flight Mach number M0, then the design."""


def _build_general(config: EngineConfig, rounds: int) -> ca.Function:
    symbols = {name: ca.MX.sym(name) for name in INPUTS}
    named = outputs(flowpath(symbols["mach"], {k: symbols[k] for k in DESIGN}, config, rounds),
                    config)
    # cse: one node per distinct subexpression (the graph written once per use holds 8600
    # instructions, merged 2400): CasADi's virtual machine runs each of them per call
    return ca.Function("engine", [symbols[k] for k in INPUTS],
                       [ca.MX(v) if not isinstance(v, ca.MX) else v for v in named.values()],
                       list(INPUTS), list(named), {"cse": True})


def _general(config: EngineConfig, rounds: int = BALANCE_ROUNDS) -> ca.Function:
    spec = config if rounds == BALANCE_ROUNDS else (config, rounds)
    return nx.cached_solver("engine", spec, lambda: cache.persistent_function(
        "engine", spec, lambda: _build_general(config, rounds)))


def design_defaults(config: EngineConfig) -> dict:
    """The value each design input takes in an engine-function call that leaves it out:
    the thesis' base case (:data:`~mhdscram.registry.BASE_CASE`), the lengths those of
    ``config.geometry``, as :func:`~mhdscram.analysis.evaluate` takes them. With
    ``conductivity_model`` ``'seeded'`` the seed fraction has none (NaN): the plasma's
    electrons come from the seed, and ``evaluate`` refuses a design without one."""
    seeded = isinstance(config.conductivity_model, SeededConductivity)
    return {**BASE_CASE, "combustor_length": config.geometry.combustor_length,
            "generator_length": config.geometry.generator_length,
            **({"seed_mass_fraction": math.nan} if seeded else {})}


REQUIRED = {
    "mach": "the general engine function needs the flight Mach number (or bind it: "
            "engine_function(mach, config))",
    "seed_mass_fraction": "needs a value with conductivity_model 'seeded' (no default: "
                          "the plasma's electrons come from the seed)"}
"""Why an input with no default (NaN, :func:`design_defaults`) must be given."""


class EngineFunction(ca.Function):
    """The engine as a ``casadi.Function`` (usable wherever one is) whose calls are checked.

    Every design input has a default (:func:`design_defaults`), never 0; the inputs with
    none (NaN: the general function's ``mach``, a seeded plasma's ``seed_mass_fraction``)
    must be given. Called with numbers, a flight Mach number outside
    :data:`~mhdscram.registry.MACH_RANGE`, or an input with no default left out, raises
    :class:`~mhdscram.errors.InputError` naming it. In a symbolic graph the general
    function's outputs are NaN wherever ``mach`` lies outside that range (the model's
    atmosphere, inlet and combustor are not valid there), never a number. ``.call`` is
    CasADi's, unchecked (a left-out input with no default gives NaN outputs).
    """

    def __call__(self, *args, **kwargs):
        given = dict(zip(self.name_in(), args)) if args else kwargs
        for i, name in enumerate(self.name_in()):
            if given.get(name) is None and math.isnan(self.default_in(i)):
                raise InputError(name, REQUIRED.get(name, "has no default"))
        if "mach" in given:
            _check_mach(given["mach"])
        return super().__call__(*args, **kwargs)


def _check_mach(mach) -> None:
    """InputError unless ``mach``, where it is a number, lies within MACH_RANGE."""
    if isinstance(mach, (ca.MX, ca.SX)):
        return
    for value in np.ravel(mach.full() if isinstance(mach, ca.DM) else mach):
        reason = range_issue("mach", value.item() if isinstance(value, np.generic) else value)
        if reason is not None:
            raise InputError("mach", reason)


def _bound(mach: float, config: EngineConfig) -> EngineFunction:
    general = _general(config)
    symbols = [ca.MX.sym(name) for name in DESIGN]
    label = f"{mach:g}".replace(".", "p").replace("-", "m").replace("+", "")
    defaults = design_defaults(config)
    return EngineFunction(ca.Function(
        f"engine_M{label}", symbols, general(mach, *symbols), list(DESIGN),
        general.name_out(), {"default_in": [defaults[k] for k in DESIGN]}))


def _checked_general(config: EngineConfig) -> EngineFunction:
    """The general function with its defaults, NaN outside the Mach range (symbolic use)."""
    general = _general(config)
    inputs = general.mx_in()
    inside = nx.logical_and(inputs[0] >= MACH_RANGE[0], inputs[0] <= MACH_RANGE[1])
    defaults = design_defaults(config)
    return EngineFunction(ca.Function(
        "engine", inputs, [nx.where(inside, out, math.nan) for out in general.call(inputs)],
        general.name_in(), general.name_out(),
        {"default_in": [math.nan] + [defaults[k] for k in DESIGN]}))


def engine_function(mach=None, config: EngineConfig = EngineConfig()) -> EngineFunction:
    """The whole engine as one ``casadi.Function`` (an :class:`EngineFunction`).

    ``engine_function(config=config)`` (``mach`` left out) is the general
    function: inputs ``mach`` (flight Mach number M0) then the design, by
    name: ``magnetic_field`` [T], ``load_factor`` [-], ``conductivity``
    [S/m], ``generator_angle_deg``, ``combustor_angle_deg``, ``combustor_length``,
    ``generator_length`` [m], ``seed_mass_fraction`` [-]
    (:data:`mhdscram.registry.DESIGN`). It is built once per configuration and kept
    in the persistent cache (:mod:`mhdscram.cache`), so a new Mach number costs an
    evaluation. ``engine_function(mach, config)`` is the same function with ``mach``
    bound (design inputs only), a cheap wrapper; the last
    :data:`~mhdscram.numerics.SOLVER_CACHE_SIZE` are kept. A ``mach`` outside
    :data:`~mhdscram.registry.MACH_RANGE` raises :class:`~mhdscram.errors.InputError`.

    A design input left out of a call takes its :func:`design_defaults` value (the
    thesis' base case); the general function needs ``mach`` (:class:`EngineFunction`).

    Outputs: every scalar of :func:`outputs` by name (stations as
    ``station.field``, forces as ``force_component``) and the profiles as rows
    ``profile.x``, ``profile.mach``, ...
    """
    if mach is None:
        return nx.cached_solver("engine_checked", config, lambda: _checked_general(config))
    _check_mach(mach)
    return nx.cached_solver("engine_bound", (float(mach), config),
                            lambda: _bound(float(mach), config))


def packed_engine_function(config: EngineConfig = EngineConfig(),
                           rounds: int = BALANCE_ROUNDS):
    """(function, output names, offsets): the general engine (its balance in ``rounds``
    rounds) with every output stacked in one column, so a numeric call converts one array
    instead of a hundred."""
    def build():
        function = _general(config, rounds)
        inputs = function.mx_in()
        stacked = ca.vertcat(*[ca.vec(o) for o in function.call(inputs)])
        sizes = [function.size1_out(i) * function.size2_out(i) for i in range(function.n_out())]
        return (ca.Function("engine_packed", inputs, [stacked]),
                function.name_out(), np.cumsum([0] + sizes))
    return nx.cached_solver("engine_packed", (config, rounds), build)


__all__ = ["BASE_CASE", "DESIGN", "FORCES", "INPUTS", "EngineFunction", "Flowpath",
           "PROFILE_FIELDS", "STATIONS", "design_defaults", "engine_function", "flowpath",
           "hot_section", "inlet_for", "outputs", "packed_engine_function"]
