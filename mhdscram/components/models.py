"""The engine's physics-model slots: small interfaces, the thesis' models as defaults.

:class:`~mhdscram.config.EngineConfig` names one model per slot and the components
call it, so a new model (a conductivity from the seeded plasma, other electrode
wiring, equilibrium chemistry) is a new class, not an edit of the marches:

``conductivity_model``
    ``transport(gas, pressure, temperature, conductivity, magnetic_field) ->
    (sigma [S/m], beta [-])`` at one generator station: the conductivity and the
    electrons' Hall parameter; ``conductivity`` is the design input. Default
    :class:`ConstantConductivity`: sigma is the design input everywhere and beta = 0
    (the thesis); :class:`SeededConductivity`: both from the local seeded plasma.
``electrodes``
    ``rates(velocity, density, conductivity, hall_parameter, magnetic_field, load_factor)
    -> (dq_EM/dx [J/(kg m)], dw_EM/dx [m/s^2])``, the generator's electromagnetic energy
    and momentum sources per unit length, and ``state(...same...)``, the
    :class:`~mhdscram.components.electrodes.ElectrodeState` they come from. Default
    :class:`SegmentedFaraday`: ideal segmented Faraday electrodes, the thesis'
    generator (eqs. 4.4.7, 4.4.9); :class:`ContinuousFaraday` and :class:`HallGenerator`
    are the other wirings of :mod:`~mhdscram.components.electrodes`.
``chemistry``
    ``reaction_moles(fuel_moles)`` (d nu / d eta_b of N2, O2, H2, H2O [kmol/kg]) and
    ``burning(x, rate)`` (eta_b and d eta_b/dx [1/m] at x [m]), ``equilibrium`` (bool).
    Default :class:`FrozenChemistry`: H2 + O2/2 -> H2O completes at the thesis' burn rate,
    then the composition is frozen; :class:`EquilibriumChemistry`: shifting equilibrium of
    the air and the fuel the burn law has let in (:mod:`mhdscram.gas.shifting`);
    :class:`FiniteRateChemistry` (``finite_rate``): the kinetics of a mechanism reacts
    the air and the fuel the burn law has let in, marched through combustor, generator
    and nozzle (:mod:`mhdscram.gas.finite_rate`); :class:`FrozenAfterChemistry`
    (``frozen_after``): equilibrium up to a station, frozen after it. ``leaving(component,
    state)`` is the state a component hands on (the frozen one at the freezing station).

Each model is a frozen dataclass: hashable, since the configuration keys the built
functions. Every method takes floats or CasADi expressions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import ClassVar

from .. import numerics as nx
from ..gas import plasma, shifting
from ..gas.equilibrium import SEEDS
from ..gas.finite_rate import FrozenGas
from ..gas.kinetics import DEFAULT_MECHANISM, load_mechanism
from . import electrodes
from .duct import SeededGas


@dataclass(frozen=True)
class ConstantConductivity:
    """sigma [S/m] is the design input ``conductivity`` at every station (the thesis), and
    beta = mu_e B with a constant electron mobility ``hall_parameter_per_tesla`` mu_e [1/T]
    (0, the thesis' neglected Hall effect, by default)."""

    hall_parameter_per_tesla: float = 0.0

    def __post_init__(self):
        mobility = self.hall_parameter_per_tesla
        if isinstance(mobility, bool) or not isinstance(mobility, (int, float)) \
                or not 0.0 <= mobility < math.inf:
            raise ValueError(f"hall_parameter_per_tesla must be a finite number >= 0 [1/T], "
                             f"got {mobility!r}")

    def transport(self, gas, pressure, temperature, conductivity, magnetic_field):
        """(sigma [S/m], beta [-]) at one generator station."""
        return conductivity, self.hall_parameter_per_tesla * magnetic_field


@dataclass(frozen=True)
class SeededConductivity:
    """sigma and beta = mu_e B of the seeded plasma at the local T, P and elements.

    The plasma is taken in local chemical equilibrium for its own properties at
    every generator station, whatever the flow's chemistry: a TP equilibrium
    (:mod:`mhdscram.gas.shifting`, seed species and ions included) of every element
    of the local gas (unburned fuel included) and the seed's atoms, then Bedick's
    electron transport (:func:`mhdscram.gas.plasma.electron_transport`). The design
    input ``conductivity`` is not used (docs/model-notes.md, "Seeded conductivity").
    """

    seed: str = "K"

    def __post_init__(self):
        if self.seed not in SEEDS:
            raise ValueError(f"seed must be one of {', '.join(map(repr, SEEDS))}, "
                             f"not {self.seed!r}")

    def plasma(self, gas, pressure, temperature) -> shifting.EquilibriumGas:
        """The local plasma: the gas' elements and its seed atoms in TP equilibrium."""
        if not isinstance(gas, SeededGas) or gas.seed != self.seed:
            raise TypeError(f"seeded conductivity needs a gas carrying {self.seed} seed atoms")
        base = gas.gas
        elements = (base.elements() if hasattr(base, "elements")  # equilibrium, finite rate
                    else shifting.mixture_elements(base.specific_moles))
        elements[self.seed] = gas.seed_moles
        return shifting.EquilibriumGas(
            tuple(elements[e] for e in shifting.elements_of(self.seed)) + (0.0,),
            temperature, pressure, self.seed)

    def transport(self, gas, pressure, temperature, conductivity, magnetic_field):
        """(sigma [S/m], beta [-]) at one generator station."""
        moles = self.plasma(gas, pressure, temperature).moles()
        total = sum(moles.values())
        electrons = plasma.electron_transport(temperature, plasma.number_densities(
            temperature, pressure, {s: n / total for s, n in moles.items()}))
        return electrons.conductivity, electrons.mobility * magnetic_field


@dataclass(frozen=True)
class _Electrodes:
    """An electrode wiring of :mod:`~mhdscram.components.electrodes` (``wiring``, its key)."""

    wiring: ClassVar[str]

    def state(self, velocity, density, conductivity, hall_parameter, magnetic_field,
              load_factor, height=None, drops=None) -> electrodes.ElectrodeState:
        """The current density and field at one station (``density`` is unused: same
        arguments as :meth:`rates`); with ``drops`` (an
        :class:`~mhdscram.components.electrodes.ElectrodeDrops`) the lossy circuit of a
        channel ``height`` [m] high."""
        if drops is None:
            return electrodes.electrode_state(
                self.wiring, conductivity=conductivity, hall_parameter=hall_parameter,
                velocity=velocity, magnetic_field=magnetic_field, load_factor=load_factor)
        return electrodes.lossy_state(
            self.wiring, conductivity=conductivity, hall_parameter=hall_parameter,
            velocity=velocity, magnetic_field=magnetic_field, load_factor=load_factor,
            height=height, drops=drops)

    def rates(self, velocity, density, conductivity, hall_parameter, magnetic_field,
              load_factor, height=None, drops=None):
        """(dq_EM/dx = J.E/(rho u) [J/(kg m)], dw_EM/dx = J_y B/rho [m/s^2])."""
        s = self.state(velocity, density, conductivity, hall_parameter, magnetic_field,
                       load_factor, height, drops)
        return s.energy_source(density), s.lorentz_force / density


@dataclass(frozen=True)
class SegmentedFaraday(_Electrodes):
    """Ideal finely segmented Faraday electrodes, E_y = u B / eta (the thesis; J_y and so
    eqs. 4.4.7, 4.4.9 do not depend on beta)."""

    wiring: ClassVar[str] = "segmented_faraday"


@dataclass(frozen=True)
class ContinuousFaraday(_Electrodes):
    """Continuous Faraday electrodes (Hall field shorted), E_y = u B / eta."""

    wiring: ClassVar[str] = "continuous_faraday"


@dataclass(frozen=True)
class HallGenerator(_Electrodes):
    """Hall generator (Faraday pairs shorted), loaded axially: E_x = -beta u B / eta."""

    wiring: ClassVar[str] = "hall"


ELECTRODES = {model.wiring: model for model in (SegmentedFaraday, ContinuousFaraday,
                                                HallGenerator)}
"""The electrode models by the ``EngineConfig.electrodes`` string."""
CONDUCTIVITY_MODELS = {"constant": ConstantConductivity, "seeded": SeededConductivity}
"""The conductivity models by the ``EngineConfig.conductivity_model`` string."""


@dataclass(frozen=True)
class _BurnLaw:
    """The thesis' burn law: eta_b = 1 - exp(-rate x) (eq. 4.3.14, rate = alpha / (u_B tau))."""

    equilibrium: ClassVar[bool] = False
    finite_rate: ClassVar[bool] = False

    def burning(self, x, rate):
        """(eta_b(x) [-], d eta_b/dx [1/m])."""
        unburned = nx.exp(-rate * x)
        return 1.0 - unburned, rate * unburned

    def leaving(self, component: str, state):
        """The state handed on from ``component`` ("combustor", "generator"): unchanged."""
        return state


@dataclass(frozen=True)
class FrozenChemistry(_BurnLaw):
    """H2 + O2/2 -> H2O (eq. 4.3.27) at the burn law's rate; nothing reacts after the
    combustor."""

    def reaction_moles(self, fuel_moles):
        """d nu / d eta_b [kmol/kg] for (N2, O2, H2, H2O)."""
        return (0.0, -0.5 * fuel_moles, -fuel_moles, fuel_moles)


@dataclass(frozen=True)
class EquilibriumChemistry(_BurnLaw):
    """Shifting equilibrium (:mod:`mhdscram.gas.shifting`): the air and the fraction eta_b
    of the fuel that the burn law has let in form a reacting mixture in local chemical
    equilibrium through combustor, generator and nozzle; the rest of the fuel is carried
    inertly beside it (docs/model-notes.md, "Equilibrium chemistry in the marches")."""

    equilibrium: ClassVar[bool] = True


@dataclass(frozen=True)
class FiniteRateChemistry(_BurnLaw):
    """Finite-rate chemistry (:mod:`mhdscram.gas.finite_rate`): the burn law is the rate at
    which the fuel mixes into the reacting mixture, whose species the kinetics of
    ``mechanism`` (:mod:`mhdscram.gas.kinetics`) reacts at the local state through
    combustor, generator and nozzle; the fuel not yet mixed is carried inertly beside it
    (docs/model-notes.md, "Finite-rate chemistry in the marches")."""

    finite_rate: ClassVar[bool] = True
    mechanism: str = DEFAULT_MECHANISM
    integrator: str = "cvodes"
    """``"cvodes"`` (CVODES between the march's stations, the default) or ``"rosenbrock"``
    (ROS2 steps; docs/model-notes.md compares them)."""

    def __post_init__(self):
        if self.integrator not in ("cvodes", "rosenbrock"):
            raise ValueError(f"integrator must be 'cvodes' or 'rosenbrock', not "
                             f"{self.integrator!r}")

    @property
    def mixing_row(self) -> int:
        """Position of H2, the fuel the burn law mixes in, in the mechanism's species."""
        return load_mechanism(self.mechanism).index("H2")


FREEZING_STATIONS = {"combustor_exit": "combustor", "generator_exit": "generator"}
"""``EngineConfig.freeze_at`` -> the component whose exit it is. The nozzle's throat is its
entry (it only diverges from the generator exit), so it is ``"generator_exit"``."""


@dataclass(frozen=True)
class FrozenAfterChemistry(EquilibriumChemistry):
    """Shifting equilibrium (:class:`EquilibriumChemistry`) up to the station ``freeze_at``
    (a key of :data:`FREEZING_STATIONS`), frozen after it: the equilibrium species at that
    station's (T, P) are carried unchanged (:class:`mhdscram.gas.finite_rate.FrozenGas`)."""

    freeze_at: str = "combustor_exit"

    def __post_init__(self):
        if self.freeze_at not in FREEZING_STATIONS:
            raise ValueError(f"freeze_at must be one of {', '.join(map(repr, FREEZING_STATIONS))},"
                             f" not {self.freeze_at!r}")

    def leaving(self, component: str, state):
        """The state with its composition frozen, at the exit of the freezing component."""
        if component != FREEZING_STATIONS[self.freeze_at]:
            return state
        return replace(state, gas=_frozen(state.gas))


def _frozen(gas):
    """The equilibrium gas' species at its own (T, P), frozen (its seed record kept)."""
    if isinstance(gas, SeededGas):
        return SeededGas(_frozen(gas.gas), gas.seed, gas.seed_moles)
    moles = gas.moles()
    return FrozenGas(tuple(moles), tuple(moles.values()))


CHEMISTRY_MODELS = {"frozen": FrozenChemistry, "equilibrium": EquilibriumChemistry,
                    "finite_rate": FiniteRateChemistry, "frozen_after": FrozenAfterChemistry}
"""The chemistry models by the ``EngineConfig.chemistry`` string."""


__all__ = ["CHEMISTRY_MODELS", "CONDUCTIVITY_MODELS", "ConstantConductivity", "ContinuousFaraday",
           "ELECTRODES", "EquilibriumChemistry", "FREEZING_STATIONS", "FiniteRateChemistry",
           "FrozenAfterChemistry", "FrozenChemistry", "HallGenerator",
           "SeededConductivity", "SegmentedFaraday"]
