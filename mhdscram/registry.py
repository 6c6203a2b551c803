"""The design inputs and the engine's outputs, each defined once.

Every place that names a design input or an output takes it from here: the engine
function's inputs (:data:`DESIGN`) and the thesis' base case (:data:`BASE_CASE`),
the validation of problem files, the command line's flags and their help, the sweep
columns, the scales IPOPT sees and the tables of ``docs/yaml-schema.md`` (a test keeps
those in step with :func:`inputs_table` and :func:`outputs_table`).

An input has a unit, a physical range (what the model represents), the thesis' base
case value, the scale IPOPT sees it in and a one-line meaning. An output has a unit, a
reference size (IPOPT sees a constraint on it divided by this: the size such an output
has in the thesis' designs), a meaning and, for the path constraints, the marched rows
its bound applies to at every station.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass


@dataclass(frozen=True)
class Input:
    """A design input: ``lower <= value <= upper`` (``upper`` excluded when ``open_upper``)."""

    name: str
    unit: str
    lower: float
    upper: float
    base: float
    scale: float
    meaning: str
    open_upper: bool = False

    @property
    def flag(self) -> str:
        """The command-line flag (``--generator-angle-deg``)."""
        return "--" + self.name.replace("_", "-")

    def range_text(self) -> str:
        """``0 to 20 T``, ``0 to <45 deg``."""
        unit = f" {self.unit}" if self.unit != "-" else ""
        return f"{self.lower:g} to {'<' if self.open_upper else ''}{self.upper:g}{unit}"


INPUTS = {i.name: i for i in (
    Input("magnetic_field", "T", 0.0, 20.0, 0.5, 1.0, "applied magnetic field B"),
    Input("load_factor", "-", 1.0, 100.0, 1.6, 1.0, "load factor eta = uB/E of the generator"),
    Input("conductivity", "S/m", 0.0, 1.0e4, 100.0, 100.0, "electrical conductivity sigma of "
          "the seeded flow"),
    Input("generator_angle_deg", "deg", 0.0, 45.0, 0.0, 1.0, "generator wall expansion angle "
          "theta_M", open_upper=True),
    Input("combustor_angle_deg", "deg", 0.0, 45.0, 0.0, 1.0, "combustor wall expansion angle "
          "theta_B", open_upper=True),
    Input("combustor_length", "m", 0.1, 5.0, 0.5, 0.1, "combustor length L_B (the generator "
          "and the nozzle follow it)"),
    Input("generator_length", "m", 0.1, 5.0, 0.5, 0.1, "generator length L_M (the nozzle, "
          "of fixed length, follows it)"),
    Input("seed_mass_fraction", "-", 0.0, 0.1, 0.0, 0.01, "seed (EngineConfig.seed, K or Cs) "
          "per kg of flow, injected with the fuel: in every Isp's propellant flow and, with "
          "conductivity_model 'seeded', the generator's plasma"),
)}
"""The design inputs, in the engine function's order. The angle caps are the choke rule's
``EngineConfig.max_angle_deg``; a generator's load factor is at least 1. The lengths'
base values are ``Geometry()``'s (the thesis' 0.5 m each); ``evaluate`` without them takes
its configuration's geometry."""

DESIGN = tuple(INPUTS)
"""Inputs of the engine function, in order."""

BASE_CASE = {name: i.base for name, i in INPUTS.items()}
"""The thesis' MHD base case (section 5)."""


MACH_RANGE = (7.0, 20.0)
"""Flight Mach numbers the model accepts (the thesis studies 8-16; below M7 the combustor
chokes for every design the choke rule reaches: docs/model-notes.md, Flight Mach range)."""

DESIGN_RANGES = {name: (i.lower, i.upper, "" if i.unit == "-" else i.unit)
                 for name, i in INPUTS.items()}
"""Physical range of each design input: (lowest, highest, unit), from the input registry;
angles below the highest."""


def range_issue(name, value):
    """Why ``value`` is not a valid ``name`` (a design input or ``mach``), or None."""
    if not isinstance(value, numbers.Real) or isinstance(value, bool) or not math.isfinite(value):
        return f"must be a finite number, got {value!r}"
    if name == "mach":
        low, high, unit = MACH_RANGE[0], MACH_RANGE[1], ""
    else:
        low, high, unit = DESIGN_RANGES[name]
    above = value >= high if name.endswith("_deg") else value > high
    if value < low or above:
        closing = ")" if name.endswith("_deg") else "]"
        unit = f" {unit}" if unit else ""
        return f"{value:g}{unit} is outside the range [{low:g}, {high:g}{closing}{unit}"
    return None


@dataclass(frozen=True)
class Output:
    """An engine output (an EngineResult scalar): unit, reference size, meaning, path rows
    and, for an output computed only when the configuration gives it a constant with no
    default, that ``EngineConfig`` field (``needs``)."""

    name: str
    unit: str
    reference: float
    meaning: str
    rows: tuple = ()
    needs: str = ""

    @property
    def path(self) -> bool:
        """A path constraint: its bound applies at every marched station of ``rows``."""
        return bool(self.rows)


_ISP, _POWER = 1000.0, 1.0e6
OUTPUTS = {o.name: o for o in (
    Output("isp", "s", _ISP, "specific impulse, thrust per fuel weight flow (eq. 5.2)"),
    Output("isp_balanced", "s", _ISP, "Isp with the coolant fuel flow (eq. 5.3)"),
    Output("mhd_isp", "s", 100.0, "MHD specific impulse from the eq. 5.4 power (eq. 5.5)"),
    Output("mhd_isp_balanced", "s", 100.0, "MHD specific impulse, coolant flow (eq. 5.6)"),
    Output("total_isp", "s", _ISP, "Isp plus MHD specific impulse (eq. 5.7)"),
    Output("total_isp_balanced", "s", _ISP, "total Isp with the coolant flow (eq. 5.8)"),
    Output("percent_mhd", "%", 10.0, "MHD share of the total Isp (eq. 5.9)"),
    Output("mhd_isp_delivered", "s", 100.0, "MHD specific impulse from the delivered power"),
    Output("mhd_isp_delivered_balanced", "s", 100.0, "the same, with the coolant flow"),
    Output("total_isp_delivered", "s", _ISP, "Isp plus the delivered-power MHD Isp"),
    Output("total_isp_delivered_balanced", "s", _ISP, "the same, with the coolant flow"),
    Output("percent_mhd_delivered", "%", 10.0, "delivered-power MHD share of the total Isp"),
    Output("thrust", "N", 1.0e4, "net axial thrust of the engine (eq. 5.1)"),
    Output("lorentz_power", "W", _POWER, "Lorentz-force work, Joule heat included (eq. 5.4)"),
    Output("electric_power", "W", _POWER, "electric power delivered to the load"),
    Output("joule_power", "W", _POWER, "Joule heat left in the gas: Lorentz-force work minus "
           "delivered power"),
    Output("fuel_flow", "kg/s", 1.0, "stoichiometric hydrogen flow (eq. 4.3.1)"),
    Output("fuel_flow_balanced", "kg/s", 1.0, "fuel flow with the extra coolant (sec. 4.5)"),
    Output("air_flow", "kg/s", 1.0, "captured air flow"),
    Output("mass_flow", "kg/s", 1.0, "air plus fuel flow through the hot section"),
    Output("fuel_injection_temperature", "K", 1000.0, "fuel injection total temperature "
           "(thermal balance, sec. 4.5)"),
    Output("combustor_wall_heat", "W", _POWER, "heat into the combustor walls"),
    Output("generator_wall_heat", "W", _POWER, "heat into the generator walls"),
    Output("magnet_stored_energy", "J", 1.0e5, "field energy B^2/(2 mu0) in the generator "
           "channel volume times EngineConfig.magnet_volume_factor"),
    Output("magnet_mass", "kg", 100.0, "stored energy over "
           "EngineConfig.magnet_specific_stored_energy (no default: None without it)",
           needs="magnet_specific_stored_energy"),
    Output("min_mach_combustor", "-", 1.0, "Mach number at every combustor station",
           ("combustor.mach",)),
    Output("min_mach_generator", "-", 1.0, "Mach number at every generator station",
           ("generator.mach",)),
    Output("max_temperature", "K", 1000.0, "static temperature at every combustor and "
           "generator station", ("combustor.temperature", "generator.temperature")),
    Output("max_temperature_combustor", "K", 1000.0, "static temperature at every combustor "
           "station", ("combustor.temperature",)),
    Output("max_temperature_generator", "K", 1000.0, "static temperature at every generator "
           "station", ("generator.temperature",)),
    Output("max_hall_parameter", "-", 1.0, "electron Hall parameter beta at every generator "
           "station", ("generator.hall_parameter",)),
    Output("max_electrode_current_density", "A/m^2", 1.0e4, "current density -J_y through "
           "the Faraday walls at every generator station",
           ("generator.electrode_current_density",)),
    Output("max_hall_field", "V/m", 1.0e3, "axial (Hall) electric field -E_x at every "
           "generator station", ("generator.hall_field",)),
    Output("max_faraday_field", "V/m", 1.0e3, "transverse (Faraday) electric field E_y at "
           "every generator station", ("generator.faraday_field",)),
    Output("max_interelectrode_voltage", "V", 10.0, "Hall voltage -E_x times "
           "EngineConfig.electrode_pitch across one gap between neighbouring electrode segments "
           "at every generator station (no default pitch: None without it)",
           ("generator.interelectrode_voltage",), needs="electrode_pitch"),
    Output("ideal_isp", "s", _ISP, "ideal specific impulse (appendix C)"),
    Output("ideal_isp_fit", "s", _ISP, "the thesis' fit of the ideal Isp (appendix C)"),
)}
"""The engine's scalar outputs (EngineResult's fields after the design inputs)."""

PATH_CONSTRAINTS = {name: o.rows for name, o in OUTPUTS.items() if o.path}
"""Constraints on an extremum, applied at every marched station of the named rows."""


def reference(name: str) -> float:
    """The size IPOPT sees an output or input in (KeyError for a name it does not know)."""
    return OUTPUTS[name].reference if name in OUTPUTS else INPUTS[name].scale


def inputs_table() -> str:
    """The Markdown table of the design inputs (as in docs/yaml-schema.md)."""
    lines = ["| name | unit | base case | physical range | IPOPT scale | meaning |",
             "|---|---|---|---|---|---|"]
    lines += [f"| `{i.name}` | {i.unit} | {i.base:g} | {i.range_text()} | {i.scale:g} | "
              f"{i.meaning} |" for i in INPUTS.values()]
    return "\n".join(lines)


def outputs_table() -> str:
    """The Markdown table of the outputs (as in docs/yaml-schema.md)."""
    lines = ["| name | unit | reference | meaning |", "|---|---|---|---|"]
    lines += [f"| `{o.name}` | {o.unit} | {o.reference:g} | {o.meaning}"
              + (" (path constraint)" if o.path else "") + " |" for o in OUTPUTS.values()]
    return "\n".join(lines)


__all__ = ["BASE_CASE", "DESIGN", "DESIGN_RANGES", "INPUTS", "Input", "MACH_RANGE", "OUTPUTS",
           "Output", "PATH_CONSTRAINTS", "inputs_table", "outputs_table", "range_issue",
           "reference"]
