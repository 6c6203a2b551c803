"""Electrode wiring of the MHD generator: the generalised Ohm's law without ion slip.

Axes: the flow u along +x, the field B along +z (B >= 0), the Faraday
electrodes on the y walls; beta >= 0 is the electrons' Hall parameter. With
u x B = -u B y and J x B = B (J_y, -J_x, 0), Ohm's law (Rosa, "Magnetohydrodynamic
Energy Conversion", ch. 3)

    J + (beta / B) J x B = sigma (E + u x B)

reads, per component and solved for J,

    J_x + beta J_y = sigma E_x              J_x = sigma [E_x - beta (E_y - u B)] / (1 + beta^2)
    J_y - beta J_x = sigma (E_y - u B)      J_y = sigma [beta E_x + E_y - u B] / (1 + beta^2)

A wiring fixes one condition and the load fixes the loaded field through the
thesis' load factor eta = (open-circuit field) / (loaded field) > 1:

    segmented Faraday   J_x = 0     E_y = u B / eta,   so E_x = beta (E_y - u B)   (the Hall field)
    continuous Faraday  E_x = 0     E_y = u B / eta
    Hall                E_y = 0     E_x = -beta u B / eta    (open circuit, J_x = 0: E_x = -beta u B)

The closed forms that follow (delivered power -J.E per unit volume) are

    segmented   sigma u^2 B^2 (1/eta)(1 - 1/eta)                 J_y = -sigma u B (1 - 1/eta)
    continuous  sigma u^2 B^2 (1/eta)(1 - 1/eta) / (1 + beta^2)   J_x = -beta J_y
    Hall        sigma beta^2 u^2 B^2 (1/eta)(1 - 1/eta) / (1 + beta^2)

all >= 0 for eta >= 1 (generator) and < 0 for 0 < eta < 1: a Faraday channel
then accelerates the flow; a Hall channel draws power and still brakes it (J_y < 0).
Because J . (J x B) = 0, dotting Ohm's law with J gives the energy identity

    -u (J x B)_x = -J.E + |J|^2 / sigma

(the work the flow does against the Lorentz force is the delivered power plus
the Joule heat, which stays in the gas). The segmented wiring is exactly the
thesis' generator (eqs. 4.4.7 and 4.4.9 are its ``energy_source`` and
``velocity * momentum_source``). Every function takes floats or CasADi
expressions.
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import numerics as nx
from ..errors import InputError


@dataclass(frozen=True, eq=False)
class ElectrodeState:
    """Current density and electric field at one station, with what follows from them.

    Attributes
    ----------
    j_x, j_y : current density [A/m^2]; e_x, e_y : electric field [V/m];
    velocity : u [m/s]; magnetic_field : B [T]; conductivity : sigma [S/m]
    """

    j_x: object
    j_y: object
    e_x: object
    e_y: object
    velocity: object
    magnetic_field: object
    conductivity: object
    core_fraction: object = 1.0
    """h_core / h: the share of the channel height the core (and its Hall current) fills."""
    layer_heat: object = 0.0
    """Joule heat of the two electrode boundary layers per unit channel volume [W/m^3]."""
    sheath_heat: object = 0.0
    """Power dissipated in the anode and cathode sheaths per unit channel volume [W/m^3]."""
    electrode_drop: object = 0.0
    """Voltage lost between the core and the load [V]: the sheaths plus both layers."""

    @property
    def delivered_power(self):
        """-J.E [W/m^3]: electrical power to the load per unit volume (>= 0 in a generator).

        With electrode losses E_y is the load's field V / h and the Hall current flows in
        the core only (:func:`lossy_state`)."""
        return -(self.j_x * self.e_x * self.core_fraction + self.j_y * self.e_y)

    @property
    def lorentz_force(self):
        """(J x B)_x = J_y B [N/m^3]: axial Lorentz force density (< 0 in a generator)."""
        return self.j_y * self.magnetic_field

    @property
    def lorentz_work(self):
        """u (J x B)_x [W/m^3]: rate of work of the Lorentz force on the flow (< 0 in a generator)."""
        return self.velocity * self.lorentz_force

    @property
    def joule_heat(self):
        """|J|^2 / sigma [W/m^3] (times the core's share of the height): the core's Ohmic
        dissipation, left in the gas."""
        return (self.j_x**2 + self.j_y**2) / self.conductivity * self.core_fraction

    @property
    def dissipation(self):
        """Every Joule term [W/m^3]: core, layers and sheaths (all left in the gas)."""
        return self.joule_heat + self.layer_heat + self.sheath_heat

    @property
    def electrode_current_density(self):
        """-J_y [A/m^2]: current density through the Faraday (y) walls, > 0 in a generator."""
        return -self.j_y

    def momentum_source(self, density):
        """J_y B / (rho u) [1/s]: axial momentum added per unit mass flow and length."""
        return self.lorentz_force / (density * self.velocity)

    def energy_source(self, density):
        """J.E / (rho u) [J/(kg m)]: total enthalpy added per unit mass flow and length."""
        return -self.delivered_power / (density * self.velocity)


def _state(e_x, e_y, conductivity, hall_parameter, velocity, magnetic_field):
    """The state with the field (e_x, e_y): J from Ohm's law solved for J (module docstring)."""
    emf = e_y - velocity * magnetic_field
    scale = conductivity / (1.0 + hall_parameter**2)
    j_x = scale * (e_x - hall_parameter * emf)
    j_y = scale * (hall_parameter * e_x + emf)
    return ElectrodeState(j_x, j_y, e_x, e_y, velocity, magnetic_field, conductivity)


def segmented_faraday(*, conductivity, hall_parameter, velocity, magnetic_field, load_factor):
    """Finely segmented Faraday electrodes (J_x = 0; the thesis): E_y = u B / eta.

    The Hall field E_x = -beta u B (1 - 1/eta) builds up where no axial current
    may flow; J_y = -sigma u B (1 - 1/eta) does not depend on beta.
    """
    e_y = velocity * magnetic_field / load_factor
    e_x = hall_parameter * (e_y - velocity * magnetic_field)
    return _state(e_x, e_y, conductivity, hall_parameter, velocity, magnetic_field)


def continuous_faraday(*, conductivity, hall_parameter, velocity, magnetic_field, load_factor):
    """Continuous Faraday electrodes (E_x = 0, the Hall field shorted): E_y = u B / eta.

    The Hall current J_x = -beta J_y flows; the effective conductivity is
    sigma / (1 + beta^2).
    """
    e_y = velocity * magnetic_field / load_factor
    return _state(0.0, e_y, conductivity, hall_parameter, velocity, magnetic_field)


def hall(*, conductivity, hall_parameter, velocity, magnetic_field, load_factor):
    """Hall generator (E_y = 0, Faraday pairs shorted), loaded axially: E_x = -beta u B / eta."""
    e_x = -hall_parameter * velocity * magnetic_field / load_factor
    return _state(e_x, 0.0, conductivity, hall_parameter, velocity, magnetic_field)


@dataclass(frozen=True, eq=False)
class ElectrodeDrops:
    """The electrode walls' part of the Faraday circuit at one station
    (:mod:`~mhdscram.components.electrode_losses`).

    Attributes
    ----------
    sheath : anode plus cathode sheath drop V_d [V] (>= 0, against the current)
    layer_resistance : R'' = integral of dy / sigma through ONE electrode boundary layer
        [ohm m^2]
    layer_thickness : delta of one layer [m] (the core is h - 2 delta high)
    softness : None (exact) or the softness [V] of the smooth clip of the driving voltage at
        zero (:func:`circuit_state`)
    """

    sheath: object = 0.0
    layer_resistance: object = 0.0
    layer_thickness: object = 0.0
    softness: float | None = None


def circuit_state(*, conductivity, hall_parameter, velocity, magnetic_field, height,
                  drops: ElectrodeDrops, voltage, axial_current=None, axial_field=None):
    """The station's state with electrode drops, for the Faraday load voltage V = ``voltage``
    [V] and one axial condition: the core's ``axial_current`` J_x [A/m^2] or its
    ``axial_field`` E_x [V/m] (exactly one given).

    Along y the core (height h_c = h - 2 delta, the flow's u and B, Ohm's law above), two
    boundary layers (thickness delta, the same u and so the EMF u B delta; each of area
    resistance R'' for the transverse current, :func:`layer_conductivity`) and the sheaths
    (V_d against the current) are in series with the load (docs/model-notes.md, "Electrode
    losses"). J_y is the same through all of them, and

        E_core h_c = V + V_s - 2 R'' J_y - 2 u B delta,    V_s = V_d while current flows.

    With the core's Ohm's law J_y = a + b E_core (J_x given: a = beta J_x - sigma u B,
    b = sigma; E_x given: a = s (beta E_x - u B), b = s = sigma / (1 + beta^2)) this is
    linear in J_y:

        J_y = -(b / h_c) D / (1 + 2 b R'' / h_c),    D = -a h_c / b + 2 u B delta - V - V_d,

    D the voltage left to drive the current; for a segmented channel (J_x = 0)
    J_y = -(u B h - V - V_d) / (h_c / sigma + 2 R''): core and layers in series. A sheath
    passes no current against its drop (a generator's J_y <= 0): D is clipped at zero,
    exactly or, with ``drops.softness`` [V], smoothly; where it is clipped the sheaths hold
    V_s < V_d. The load's field is E_y = V / h. Per unit channel volume: the layers
    dissipate 2 R'' J_y^2 / h, the sheaths -J_y V_s / h, the core |J|^2 / sigma h_c / h,
    and -u J_y B = -J.E + all three (the energy identity).
    """
    core = height - 2.0 * drops.layer_thickness
    emf = velocity * magnetic_field
    if axial_field is None:
        a = hall_parameter * axial_current - conductivity * emf
        b = conductivity
    else:
        b = conductivity / (1.0 + hall_parameter**2)
        a = b * (hall_parameter * axial_field - emf)
    layers_emf = 2.0 * emf * drops.layer_thickness
    driving = -a * core / b + layers_emf - voltage - drops.sheath
    driving = (nx.fmax(driving, 0.0) if drops.softness is None
               else nx.smooth_max(driving, 0.0, drops.softness))
    j_y = -(b / core) * driving / (1.0 + 2.0 * b * drops.layer_resistance / core)
    e_core = (j_y - a) / b
    sheath = e_core * core + 2.0 * drops.layer_resistance * j_y + layers_emf - voltage
    if axial_field is None:
        j_x = axial_current
        e_x = axial_current * (1.0 + hall_parameter**2) / conductivity + hall_parameter * (
            e_core - emf)
    else:
        e_x = axial_field
        j_x = b * (axial_field - hall_parameter * (e_core - emf))
    return ElectrodeState(j_x, j_y, e_x, voltage / height, velocity, magnetic_field,
                          conductivity, core_fraction=core / height,
                          layer_heat=2.0 * drops.layer_resistance * j_y**2 / height,
                          sheath_heat=-j_y * sheath / height,
                          electrode_drop=sheath - 2.0 * drops.layer_resistance * j_y)


def layer_conductivity(wiring: str, conductivity, hall_parameter):
    """The transverse conductivity [S/m] of an electrode boundary layer of local sigma and
    beta: sigma / (1 + beta^2) on continuous electrodes (an equipotential wall: E_x = 0
    across the thin layer, its Hall current flows), sigma on segmented ones and in a Hall
    generator (the Hall current in the layer neglected: J_x = 0 in it)."""
    if wiring == "continuous_faraday":
        return conductivity / (1.0 + hall_parameter**2)
    return conductivity


def lossy_state(wiring: str, *, conductivity, hall_parameter, velocity, magnetic_field,
                load_factor, height, drops: ElectrodeDrops) -> ElectrodeState:
    """The local wiring of :func:`electrode_state` with electrode drops (:func:`circuit_state`):
    segmented J_x = 0 and continuous E_x = 0, both with V = u B h / eta; Hall with the
    Faraday pairs shorted (V = 0) and E_x its open-circuit value (J_x = 0, the drops acting
    on the Faraday current) over eta."""
    _check_wiring(wiring)
    common = dict(conductivity=conductivity, hall_parameter=hall_parameter, velocity=velocity,
                  magnetic_field=magnetic_field, height=height, drops=drops)
    if wiring == "hall":
        open_circuit = circuit_state(voltage=0.0, axial_current=0.0, **common)
        return circuit_state(voltage=0.0, axial_field=open_circuit.e_x / load_factor, **common)
    voltage = velocity * magnetic_field * height / load_factor
    if wiring == "segmented_faraday":
        return circuit_state(voltage=voltage, axial_current=0.0, **common)
    return circuit_state(voltage=voltage, axial_field=0.0, **common)


SECTIONED_WIRINGS = ("continuous_faraday", "hall")
"""The wirings whose loads span sections of the channel (``EngineConfig.electrode_sections``)."""


def sectioned_state(wiring: str, *, conductivity, hall_parameter, velocity, magnetic_field,
                    height, width, drops: ElectrodeDrops, section_value) -> ElectrodeState:
    """The state at a station of a section loaded as a whole (:func:`circuit_state`):
    continuous Faraday electrodes at the section's one voltage V = ``section_value`` [V]
    (E_x = 0), or a Hall channel (Faraday pairs shorted, V = 0) carrying the section's one
    axial current I = ``section_value`` [A], J_x = I / (h_core w) in the core of a channel
    ``width`` w [m] wide."""
    common = dict(conductivity=conductivity, hall_parameter=hall_parameter, velocity=velocity,
                  magnetic_field=magnetic_field, height=height, drops=drops)
    if wiring == "continuous_faraday":
        return circuit_state(voltage=section_value, axial_field=0.0, **common)
    if wiring == "hall":
        core_area = (height - 2.0 * drops.layer_thickness) * width
        return circuit_state(voltage=0.0, axial_current=section_value / core_area, **common)
    raise InputError("electrodes", f"sections are loaded on {' or '.join(SECTIONED_WIRINGS)} "
                     f"electrodes, not {wiring!r}")


WIRINGS = {"segmented_faraday": segmented_faraday,
           "continuous_faraday": continuous_faraday,
           "hall": hall}
"""The electrode wirings by name (the thesis' is ``segmented_faraday``)."""


def electrode_state(wiring: str, *, conductivity, hall_parameter, velocity, magnetic_field,
                    load_factor) -> ElectrodeState:
    """The :class:`ElectrodeState` of ``wiring`` (a key of :data:`WIRINGS`).

    Parameters
    ----------
    conductivity : sigma [S/m]; hall_parameter : beta [-]; velocity : u [m/s];
    magnetic_field : B [T]; load_factor : eta, open-circuit over loaded field [-]
    """
    _check_wiring(wiring)
    return WIRINGS[wiring](conductivity=conductivity, hall_parameter=hall_parameter,
                           velocity=velocity, magnetic_field=magnetic_field,
                           load_factor=load_factor)


def _check_wiring(wiring: str):
    if wiring not in WIRINGS:
        raise InputError("electrodes", f"must be one of {', '.join(WIRINGS)}, got {wiring!r}")
