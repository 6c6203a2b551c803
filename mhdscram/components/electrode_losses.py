"""Voltage lost at the electrodes of an MHD generator: sheaths and cold boundary layers.

Between the generator's hot core and its load the current crosses, at each of the two
Faraday walls, a thermal boundary layer (the gas cools from the core temperature T_e to
the wall's T_w, and a seeded plasma's conductivity falls steeply with it) and a sheath
(the anode and cathode falls, nearly fixed at tens to a few hundred volts in combustion
MHD). :mod:`~mhdscram.components.electrodes` puts both in series with the core and the
load (``circuit_state``); this module gives, at one station, their
:class:`~mhdscram.components.electrodes.ElectrodeDrops`:

``none``
    no drop (the thesis' ideal electrodes).
``sheath``
    a fixed anode-plus-cathode drop V_d [V].
``boundary_layer``
    V_d plus one layer's area resistance R'' = integral over 0 <= y <= delta of
    dy / sigma(T(y), P) on each wall, with

    * delta: given, or the turbulent flat-plate thickness delta = 0.37 x Re_x^(-1/5)
      (Prandtl's 1/7-power law; H. Schlichting, "Boundary-Layer Theory", ch. 21), x the
      run from the combustor entry (the layer grows over the whole hot section), Re_x =
      rho u x / mu with the Sutherland viscosity of air (F. M. White, "Viscous Fluid
      Flow", table 1-2) for the combustion products;
    * T(y) = T_w + (T_e - T_w) (y / delta)^(1/7): Crocco's linear temperature-velocity
      relation for Pr = 1 without its frictional-heating term (White, sec. 7-3) on the
      1/7-power velocity profile;
    * sigma(T, P) from the engine's conductivity model at the local pressure and the
      core's elements, by a fixed Gauss-Legendre quadrature in the layer's temperature
      fraction theta = (T - T_w)/(T_e - T_w): y = delta theta^7, so
      R'' = 7 delta integral_0^1 theta^6 / sigma(T_w + theta (T_e - T_w)) d theta.

Every function takes floats or CasADi expressions.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, ClassVar

import numpy as np

from .electrodes import ElectrodeDrops

SUTHERLAND = (1.716e-5, 273.15, 110.4)
"""Air's Sutherland law mu = mu0 (T/T0)^1.5 (T0 + S)/(T + S): mu0 [Pa s], T0 [K], S [K]
(White, "Viscous Fluid Flow", table 1-2)."""
TURBULENT_THICKNESS = 0.37
"""delta / x = 0.37 Re_x^(-1/5): the 1/7-power turbulent flat plate (Schlichting, ch. 21)."""
PROFILE_EXPONENT = 1.0 / 7.0
"""u / u_e = (y / delta)^(1/7), Prandtl's power law, and T follows u (Crocco)."""


def sutherland_viscosity(temperature):
    """mu(T) [Pa s] of air by Sutherland's law (:data:`SUTHERLAND`)."""
    mu0, t0, s = SUTHERLAND
    return mu0 * (temperature / t0) ** 1.5 * (t0 + s) / (temperature + s)


def turbulent_thickness(run_length, *, density, velocity, temperature):
    """delta = 0.37 x Re_x^(-1/5) [m] at the run ``run_length`` x [m] (> 0)."""
    reynolds = density * velocity * run_length / sutherland_viscosity(temperature)
    return TURBULENT_THICKNESS * run_length * reynolds ** -0.2


def layer_resistance(conductivity_at: Callable, *, thickness, wall_temperature,
                     core_temperature, nodes: int):
    """R'' = integral_0^delta dy / sigma(T(y)) [ohm m^2] of one layer (module docstring).

    ``conductivity_at(T)`` is sigma [S/m] at temperature T [K] (the local pressure and
    elements fixed); ``nodes`` Gauss-Legendre points in theta on [0, 1], exact for a
    constant sigma (R'' = delta / sigma) from 4 nodes.
    """
    points, weights = np.polynomial.legendre.leggauss(nodes)
    theta, weights = 0.5 * (points + 1.0), 0.5 * weights
    span = core_temperature - wall_temperature
    integral = sum(float(w * t**6) / conductivity_at(wall_temperature + float(t) * span)
                   for t, w in zip(theta, weights))
    return 7.0 * thickness * integral


@dataclass(frozen=True)
class NoLosses:
    """Ideal electrodes: no drop (the thesis)."""

    name: ClassVar[str] = "none"

    def drops(self, **station) -> None:
        """None: the wiring's ideal state applies."""
        return None


@dataclass(frozen=True)
class SheathDrop:
    """A fixed anode-plus-cathode sheath drop ``drop`` [V] per electrode pair."""

    drop: float
    softness: float | None = None
    name: ClassVar[str] = "sheath"

    def drops(self, **station) -> ElectrodeDrops:
        """The sheath alone (no layer)."""
        return ElectrodeDrops(sheath=self.drop, softness=self.softness)


@dataclass(frozen=True)
class BoundaryLayerDrop:
    """The sheath drop ``drop`` [V] plus the resistance of both electrode walls' thermal
    boundary layers, the walls at ``wall_temperature`` [K]; ``thickness`` [m] given, or
    None for the turbulent correlation; ``nodes`` quadrature points; ``softness`` [V] of
    the sheath's smooth clip (None: exact)."""

    drop: float
    wall_temperature: float
    thickness: float | None = None
    nodes: int = 12
    softness: float | None = None
    name: ClassVar[str] = "boundary_layer"

    def drops(self, *, conductivity_at: Callable, temperature, density, velocity,
              run_length, **_) -> ElectrodeDrops:
        """The drops at a station of core ``temperature`` [K], ``density`` [kg/m^3] and
        ``velocity`` [m/s], ``run_length`` [m] from the combustor entry; sigma(T) from
        ``conductivity_at``."""
        delta = (turbulent_thickness(run_length, density=density, velocity=velocity,
                                     temperature=temperature)
                 if self.thickness is None else self.thickness)
        resistance = layer_resistance(conductivity_at, thickness=delta,
                                      wall_temperature=self.wall_temperature,
                                      core_temperature=temperature, nodes=self.nodes)
        return ElectrodeDrops(sheath=self.drop, layer_resistance=resistance,
                              layer_thickness=delta, softness=self.softness)


LOSS_MODELS = ("none", "sheath", "boundary_layer")
"""The values of ``EngineConfig.electrode_losses``."""


def loss_model(name: str, *, sheath_drop, wall_temperature, thickness, nodes, softness=None):
    """The loss model ``name`` (a :data:`LOSS_MODELS` entry) with its constants."""
    if name == "none":
        return NoLosses()
    if name == "sheath":
        return SheathDrop(sheath_drop, softness)
    return BoundaryLayerDrop(sheath_drop, wall_temperature, thickness, nodes, softness)


__all__ = ["BoundaryLayerDrop", "LOSS_MODELS", "NoLosses", "SheathDrop", "layer_resistance",
           "loss_model", "sutherland_viscosity", "turbulent_thickness"]
