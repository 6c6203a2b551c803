"""Analysis: ``evaluate`` one engine design and get an :class:`EngineResult` of plain numbers.

``evaluate`` calls the engine's ``casadi.Function`` (one for every flight
Mach number, built once per configuration or loaded from the persistent cache), applies the thesis' choke rules if asked
(``choke_rule=True``: the combustor opens in 0.2 deg steps until M >= 1.1
everywhere in it, the generator in 0.2 deg steps until M >= 1.02), and checks
the model's limits: a case that chokes beyond repair, or leaves the
polynomials' 200-6000 K range, raises :class:`~mhdscram.errors.ModelLimitError`
naming the component, the position and the reason. No NaN or negative
temperature is ever returned.
"""

from __future__ import annotations

import contextlib
import io
from dataclasses import asdict, dataclass, field, fields, replace

import numpy as np

from . import engine as eng
from . import numerics as nx
from .components.models import (CHEMISTRY_MODELS, CONDUCTIVITY_MODELS, ELECTRODES,
                                SeededConductivity)
from .config import EngineConfig
from .registry import DESIGN, range_issue
from .errors import InputError, ModelLimitError
from .gas.thermo import T_RANGE



@dataclass(frozen=True)
class EngineResult:
    """One evaluated design. SI units; specific impulses in s; angles in degrees.

    Thesis figures of merit (section 5): ``isp``, ``isp_balanced`` (eqs. 5.2-5.3),
    ``mhd_isp``, ``mhd_isp_balanced`` (5.5-5.6, with the eq. 5.4 power),
    ``total_isp``, ``total_isp_balanced`` (5.7-5.8), ``percent_mhd`` (5.9).
    With the power truly delivered to the load: ``mhd_isp_delivered``,
    ``total_isp_delivered``, ``percent_mhd_delivered`` (and ``*_balanced``).
    Powers [W]: ``lorentz_power`` (eq. 5.4 as the thesis defines it: the
    Lorentz-force work, Joule heat included) and ``electric_power``
    (-mdot sum dq_EM, delivered to the load). Flows [kg/s]: ``fuel_flow``
    (stoichiometric), ``fuel_flow_balanced`` (with the extra coolant),
    ``air_flow``, ``mass_flow``. ``min_mach_*`` and ``max_temperature*`` [K]
    are taken over every marched station (static temperature). Generator
    electrodynamics: ``joule_power`` [W] (Lorentz work minus delivered power),
    ``max_hall_parameter``, ``max_electrode_current_density`` [A/m^2],
    ``max_hall_field`` and ``max_faraday_field`` [V/m] over every generator station,
    ``max_interelectrode_voltage`` [V] (-E_x times ``EngineConfig.electrode_pitch``; None
    without a pitch);
    magnet: ``magnet_stored_energy`` [J] and ``magnet_mass`` [kg] (None unless
    ``EngineConfig.magnet_specific_stored_energy`` is set).
    ``generator_profiles``: numpy rows over the generator's stations
    (:data:`mhdscram.engine.GENERATOR_PROFILES`: x, channel height, sigma, beta, J, E, the
    delivered power density, the load voltage E_y h, the axial current J_x A and the
    electrode drop).
    """

    mach: float
    magnetic_field: float
    load_factor: float
    conductivity: float
    generator_angle_deg: float
    combustor_angle_deg: float
    combustor_length: float
    generator_length: float
    seed_mass_fraction: float
    mhd: bool
    isp: float
    isp_balanced: float
    mhd_isp: float
    mhd_isp_balanced: float
    total_isp: float
    total_isp_balanced: float
    percent_mhd: float
    mhd_isp_delivered: float
    mhd_isp_delivered_balanced: float
    total_isp_delivered: float
    total_isp_delivered_balanced: float
    percent_mhd_delivered: float
    thrust: float
    lorentz_power: float
    electric_power: float
    joule_power: float
    fuel_flow: float
    fuel_flow_balanced: float
    air_flow: float
    mass_flow: float
    fuel_injection_temperature: float
    combustor_wall_heat: float
    generator_wall_heat: float
    magnet_stored_energy: float
    magnet_mass: float | None
    min_mach_combustor: float
    min_mach_generator: float
    max_temperature: float
    max_temperature_combustor: float
    max_temperature_generator: float
    max_hall_parameter: float
    max_electrode_current_density: float
    max_hall_field: float
    max_faraday_field: float
    max_interelectrode_voltage: float | None
    ideal_isp: float
    ideal_isp_fit: float
    stations: dict = field(repr=False)
    forces: dict = field(repr=False)
    profiles: dict = field(repr=False)
    options: dict = field(repr=False)
    generator_profiles: dict = field(repr=False, default_factory=dict)

    def to_dict(self) -> dict:
        """Plain JSON-ready data (floats, lists, dicts): every field but the design inputs
        the configuration's models ignore (``conductivity`` under the seeded plasma), and
        ``physics``, every physics option by its registry name (:func:`physics_options`)."""
        data = asdict(self)
        for name in ("profiles", "generator_profiles"):
            data[name] = {k: [float(v) for v in arr] for k, arr in getattr(self, name).items()}
        options = data.pop("options")
        data["physics"] = options.pop("physics", {})
        for name in options.pop("ignored_inputs", ()):
            data.pop(name, None)
        data["options"] = options
        return data


SCALARS = tuple(f for f in EngineResult.__dataclass_fields__
                if f not in ("mach", "mhd", "stations", "forces", "profiles", "options",
                             "generator_profiles")
                and f not in DESIGN)
"""The scalar outputs (the output registry's names, in its order)."""



MODEL_SLOTS = {"chemistry": CHEMISTRY_MODELS, "conductivity_model": CONDUCTIVITY_MODELS,
               "electrodes": ELECTRODES}
"""EngineConfig's model slots and the registry of each (components/models.py)."""


def model_name(model, models: dict) -> str:
    """The registry name of a model object (its class name if it is not registered)."""
    return next((name for name, kind in models.items() if type(model) is kind),
                type(model).__name__)


def physics_options(config: EngineConfig) -> dict:
    """Every physics option of ``config``: the enthalpy, each model slot by its registry
    name followed by that model's own constants (the seeded plasma's ``seed``, the
    constant conductivity's ``hall_parameter_per_tesla``, ...) and the magnet's constants.
    The seed element appears only where a model uses it."""
    options = {"enthalpy": config.enthalpy}
    for slot, models in MODEL_SLOTS.items():
        model = getattr(config, slot)
        options[slot] = model_name(model, models)
        options.update({f.name: getattr(model, f.name) for f in fields(model)})
    options["magnet_volume_factor"] = config.magnet_volume_factor
    if config.magnet_specific_stored_energy is not None:
        options["magnet_specific_stored_energy"] = config.magnet_specific_stored_energy
    return options


def ignored_inputs(config: EngineConfig) -> tuple:
    """Design inputs the configuration's models do not use: ``conductivity`` where the
    seeded plasma computes sigma (docs/model-notes.md, "Seeded conductivity")."""
    return ("conductivity",) if isinstance(config.conductivity_model, SeededConductivity) else ()




def _check_inputs(mach, design: dict, config: EngineConfig):
    for name, value in [("mach", mach)] + list(design.items()):
        reason = range_issue(name, value)
        if reason is not None:
            raise InputError(name, reason)
    if isinstance(config.conductivity_model, SeededConductivity) and \
            not design["seed_mass_fraction"] > 0.0:
        raise InputError("seed_mass_fraction", "must be positive with conductivity_model "
                         "'seeded' (the plasma's electrons come from the seed)")
    for name in ("generator_angle_deg", "combustor_angle_deg"):
        if design[name] >= config.max_angle_deg:
            raise InputError(name, f"must be below config.max_angle_deg = {config.max_angle_deg:g}")


def _call(function, mach, design: dict) -> tuple[dict | None, bool]:
    """Numeric call of a packed engine function: (outputs by name, whether they hold):
    they do where every output is finite and the thermal balance converged
    (|``balance_residual``| <= :data:`~mhdscram.engine.BALANCE_TOLERANCE`); (None,
    False) if a solver inside failed.

    CasADi reports a failed inner solve on its output streams; the failure is
    diagnosed and reported here instead, so those reports are captured. The call
    reads its inputs from and writes its outputs to numpy arrays in place
    (``Function.buffer``), with no conversion to and from CasADi matrices.
    """
    packed, names, offsets = function
    inputs = [np.array([mach], dtype=float)] + [np.array([design[k]], dtype=float)
                                                for k in eng.DESIGN]
    values = np.empty(offsets[-1])
    buffer, run = packed.buffer()
    for i, value in enumerate(inputs):
        buffer.set_arg(i, memoryview(value))
    buffer.set_res(0, memoryview(values))
    try:
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
            run()
    except RuntimeError:
        return None, False
    if buffer.ret() != 0:  # a failed evaluation that did not raise: its outputs are unset
        return None, False
    return ({name: (float(values[a]) if b - a == 1 else values[a:b])
             for name, a, b in zip(names, offsets[:-1], offsets[1:])},
            bool(np.all(np.isfinite(values))
                 and abs(values[offsets[names.index("balance_residual")]])
                 <= eng.BALANCE_TOLERANCE))


def _call_converged(config: EngineConfig, mach, design: dict) -> tuple[dict | None, bool]:
    """:func:`_call` of the config's engine function; where every output is finite and the
    flow supersonic, but the thermal balance's residual is above
    :data:`~mhdscram.engine.BALANCE_ACCURACY` and below
    :data:`~mhdscram.engine.BALANCE_RETRY_RESIDUAL` (a balance that is only slow: a kink
    in the cooling cascade's map near its root, or its curvature near choking), again
    with :data:`~mhdscram.engine.BALANCE_RETRY_ROUNDS` rounds (the same compiled marches).
    A call whose march passed Mach 1 is not repeated: the choke rule or the model-limit
    check deal with it."""
    out, holds = _call(eng.packed_engine_function(config), mach, design)
    if out is None or not eng.BALANCE_ACCURACY < abs(out["balance_residual"]) \
            <= eng.BALANCE_RETRY_RESIDUAL \
            or min(out["min_mach_combustor"], out["min_mach_generator"]) <= 1.0 \
            or not all(np.all(np.isfinite(v)) for v in out.values()):
        return out, holds
    return _call(eng.packed_engine_function(config, eng.BALANCE_RETRY_ROUNDS), mach, design)


def _first_bad(x, mach, temperature, limit):
    """Index of the first station with M < limit or a non-finite/non-positive state."""
    bad = ~np.isfinite(mach) | ~np.isfinite(temperature) | (temperature <= 0.0) | (mach < limit)
    return int(np.argmax(bad)) if bad.any() else None


def _float_inlet(mach: float, config: EngineConfig):
    """The inlet at flight Mach ``mach`` in floats, kept (the choke rule's diagnoses at one
    Mach number share it: the inlet does not depend on the angles it opens)."""
    return nx.cached_solver("float_inlet", (mach, config),
                            lambda: eng.inlet_for(mach, config)[1])


def _diagnose(mach, design, config, limits) -> tuple[str, float, str]:
    """Locate where a failed evaluation breaks: (component, x [m], reason).

    Follows the thermal balance by plain fixed-point iteration on the fuel
    temperature and returns the first station below the component's Mach
    limit (1 for a plain evaluation, the choke-rule limits otherwise).
    """
    intake = _float_inlet(mach, config)
    t_inject = eng.INJECTION_GUESS
    for _ in range(20):
        _, burner, gen, cooling = eng.hot_section(intake.exit, intake.mass_flow, design,
                                                  t_inject, config)
        for name, duct in (("combustor", burner), ("generator", gen)):
            states = duct.profile_states()
            x = duct.row("x")
            with np.errstate(all="ignore"):
                i = _first_bad(x, states.mach, states.temperature, limits[name])
            if i is not None:
                return name, float(x[i]), f"the flow chokes (M < {limits[name]:g})"
        t_inject = float(cooling.injection_temperature)
    return "thermal balance", 0.0, "the fuel-temperature fixed point did not converge"


def _geometry(config: EngineConfig, design: dict):
    """The configuration's geometry with the design's combustor and generator lengths."""
    return replace(config.geometry, combustor_length=float(design["combustor_length"]),
                   generator_length=float(design["generator_length"]))


def _profile_checks(out: dict, config: EngineConfig, design: dict):
    x = out["profile.x"]
    geo = _geometry(config, design)
    ends = np.cumsum([geo.inlet_length, geo.combustor_length, geo.generator_length,
                      geo.nozzle_length])
    names = ("inlet", "combustor", "generator", "nozzle")

    def where(i):
        k = int(np.searchsorted(ends, x[i] - 1e-12))
        start = 0.0 if k == 0 else ends[k - 1]
        return names[min(k, 3)], f"x = {x[i] - start:.4f} m from its entry"

    T, M = out["profile.temperature"], out["profile.mach"]
    bad = ~np.isfinite(T) | ~np.isfinite(M) | (M <= 1.0)
    if bad.any():
        component, position = where(int(np.argmax(bad)))
        raise ModelLimitError(component, position, "the flow chokes (reaches Mach 1)")
    outside = (T < T_RANGE[0]) | (T > T_RANGE[1])
    if outside.any():
        i = int(np.argmax(outside))
        component, position = where(i)
        raise ModelLimitError(component, position,
                              f"static temperature {T[i]:.0f} K leaves the Cp polynomials' "
                              f"{T_RANGE[0]:.0f}-{T_RANGE[1]:.0f} K range")


def _section(out: dict, geo, component: str):
    """(x from the component's entry [m], Mach) of one marched component's stations."""
    start = geo.inlet_length + (geo.combustor_length if component == "generator" else 0.0)
    length = geo.combustor_length if component == "combustor" else geo.generator_length
    x = out["profile.x"] - start
    inside = (x >= -1e-12) & (x <= length + 1e-12)
    return x[inside], out["profile.mach"][inside]


def _choke_point(out, geo, component, limit):
    """Position [m] of the first station below ``limit`` in ``component``, or None."""
    x, mach = _section(out, geo, component)
    below = ~(mach >= limit)
    return float(x[np.argmax(below)]) if below.any() else None


def _profile_choke(out, geo, limits):
    """(component, x [m], reason) of the first profile station below its duct's Mach
    limit, combustor first; None if there is none."""
    for component in ("combustor", "generator"):
        x = _choke_point(out, geo, component, limits[component])
        if x is not None:
            return component, x, f"the flow chokes (M < {limits[component]:g})"
    return None


ANGLE = {"combustor": "combustor_angle_deg", "generator": "generator_angle_deg"}


STALL_BUMPS = 10
"""Bumps (2 deg at 0.2 deg each) without the choke point moving downstream after which
a duct counts as impossible to unchoke (the code's "Expansion is not helping")."""


def _solve_with_choke_rule(mach, design, config):
    """Apply the thesis' choke rules: open the combustor, then the generator, 0.2 deg at a time.

    Stops with ModelLimitError when the angle reaches ``config.max_angle_deg`` or when
    ten bumps in a row do not move the choke point downstream (by 1% of the duct).
    """
    limits = {"combustor": config.combustor_min_mach, "generator": config.generator_min_mach}
    geo = _geometry(config, design)
    lengths = {"combustor": geo.combustor_length, "generator": geo.generator_length}
    furthest, stalls = {}, {}
    while True:
        out, holds = _call_converged(config, mach, design)
        found = _profile_choke(out, geo, limits) if holds else _diagnose(mach, design, config,
                                                                         limits)
        if found is None:
            return out, design
        component, x, reason = found
        if component not in ANGLE:
            raise ModelLimitError(component, f"x = {x:.4f} m from its entry", reason)
        if x > furthest.get(component, -1.0) + 0.01 * lengths[component]:
            furthest[component], stalls[component] = x, 0
        else:
            stalls[component] = stalls.get(component, 0) + 1
        if stalls[component] >= STALL_BUMPS:
            raise ModelLimitError(
                component, f"x = {x:.4f} m from its entry",
                f"{reason}; opening it to {design[ANGLE[component]]:g} deg no longer moves the "
                "choke point downstream, so it cannot be unchoked")
        angle = design[ANGLE[component]] + config.choke_step_deg
        if angle >= config.max_angle_deg:
            raise ModelLimitError(component, f"x = {x:.4f} m from its entry",
                                  f"{reason}; not unchoked below {config.max_angle_deg:g} deg")
        design = {**design, ANGLE[component]: round(angle, 10)}


def evaluate(mach, *, magnetic_field=0.5, load_factor=1.6, conductivity=100.0,
             generator_angle_deg=0.0, combustor_angle_deg=0.0, combustor_length=None,
             generator_length=None, seed_mass_fraction=0.0, mhd=True, choke_rule=True,
             config: EngineConfig | None = None) -> EngineResult:
    """Evaluate the engine at flight Mach ``mach`` for one generator design.

    Parameters
    ----------
    mach : flight Mach number M0 (constant-q trajectory, q0 = 1 atm)
    magnetic_field : B [T]; load_factor : eta = uB/E [-]; conductivity : sigma [S/m]
    generator_angle_deg, combustor_angle_deg : expansion angles [deg]
    combustor_length, generator_length : L_B, L_M [m] (default: ``config.geometry``'s; the
        nozzle starts where the generator ends)
    seed_mass_fraction : kg of seed per kg of flow (propellant flow of every Isp; the plasma
        of ``conductivity_model="seeded"``, which needs it positive)
    mhd : False switches the generator's field off (B = 0)
    choke_rule : apply the thesis' 0.2 deg choke rules; False marches the geometry as
        given (a case that then reaches Mach 1 raises ModelLimitError)
    config : EngineConfig (default: the thesis' constants and options)
    """
    config = EngineConfig() if config is None else config
    design = {"magnetic_field": magnetic_field, "load_factor": load_factor,
              "conductivity": conductivity, "generator_angle_deg": generator_angle_deg,
              "combustor_angle_deg": combustor_angle_deg,
              "combustor_length": config.geometry.combustor_length if combustor_length is None
              else combustor_length,
              "generator_length": config.geometry.generator_length if generator_length is None
              else generator_length, "seed_mass_fraction": seed_mass_fraction}
    _check_inputs(mach, design, config)  # before the field is switched off: B = nan is wrong
    if not mhd:
        design["magnetic_field"] = 0.0
    if choke_rule:
        out, design = _solve_with_choke_rule(float(mach), design, config)
    else:
        out, holds = _call_converged(config, float(mach), design)
        if not holds:
            component, x, reason = _diagnose(float(mach), design, config,
                                             {"combustor": 1.0, "generator": 1.0})
            raise ModelLimitError(component, f"x = {x:.4f} m from its entry", reason)
    _profile_checks(out, config, design)
    return _result(float(mach), design, mhd, out, config)


def _result(mach, design, mhd, out, config: EngineConfig) -> EngineResult:
    stations = {s: {f: out[f"{s}.{f}"] for f in eng.STATION_FIELDS} for s in eng.STATIONS}
    forces = {name: out[f"force_{name}"] for name in eng.FORCES}
    profiles = {name: np.asarray(out[f"profile.{name}"]) for name in eng.PROFILE_FIELDS}
    generator_profiles = {name: np.asarray(out[f"generator_profile.{name}"]).ravel()
                          for name in eng.GENERATOR_PROFILES}
    geo = _geometry(config, design)
    options = {"physics": physics_options(config), "ignored_inputs": ignored_inputs(config),
               "enthalpy": config.enthalpy, "formulation": config.formulation,
               "lengths": [geo.combustor_length, geo.combustor_length + geo.generator_length,
                           geo.combustor_length + geo.generator_length + geo.nozzle_length],
               "steps": {"combustor": config.combustor_steps,
                         "generator": config.generator_steps,
                         "nozzle_closed": config.nozzle_closed_steps,
                         "nozzle_open": config.nozzle_open_steps}}
    return EngineResult(mach=mach, mhd=mhd, **design, **{k: out.get(k) for k in SCALARS},
                        stations=stations, forces=forces, profiles=profiles, options=options,
                        generator_profiles=generator_profiles)
