"""A gas whose composition reacts at finite rates, for the engine's marches.

The gas at one station is the *reacting mixture*, n_k [mol/kg] of each species of a
kinetics mechanism (:mod:`mhdscram.gas.kinetics`; default Burke et al. 2012, N2 inert),
beside n_i [mol/kg] of H2 fuel not yet mixed, which the burn law lets in (it dilutes
the mixture but does not react: the reading of docs/model-notes.md, "Finite-rate
chemistry in the marches"). Its thermodynamics is that of an ideal mixture of fixed
composition at the station (the project's NASA data, heats of formation included):

    h = sum_k n_k h_k(T) + n_i h_H2(T),   R = R_u (sum_k n_k + n_i),   cp = dh/dT at fixed n

so its sound speed is the frozen one. The composition changes along the duct by the
kinetics, at the local (T, P) and concentrations C_k = rho n_k [kmol/m^3 = 1e-3 rho n_k
with n in mol/kg]:

    dn_k/dx = omega_k / (rho u)     [mol/(kg m)]

(omega_k in kmol/(m^3 s) times 1e3 mol/kmol; u dt = dx). The march carries n_k as state
rows, and the unmixed fuel as one more; the flow equations see the composition change
through R'/R = sum dn_k / n and hc' = sum h_k dn_k (:class:`mhdscram.flow.quasi1d.Sources`).

:class:`FrozenGas` is the same ideal mixture with rows that do not move: the equilibrium
species frozen at a station (``chemistry="frozen_after"``).
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import numerics as nx
from .kinetics import DEFAULT_MECHANISM, load_mechanism
from .species import GAS_CONSTANT, SPECIES
from .thermo import Gas

STAGNATION_STEPS = 4
"""Newton steps of the frozen stagnation temperature."""

_H2 = SPECIES["H2"]


class MarchedGas(Gas):
    """An ideal mixture whose composition the march carries as state rows (:attr:`marched`:
    the species' n_k [mol/kg], then the unmixed fuel n_i [mol/kg of H2]); subclasses give
    ``species`` (names), ``moles``, ``inert``, ``with_moles`` and ``reaction_rates``."""

    species: tuple
    moles: tuple
    inert: object

    @property
    def _data(self) -> tuple:
        return tuple(SPECIES[s] for s in self.species)

    @property
    def marched(self) -> tuple:
        """The composition rows the march carries: the species' n_k, then the unmixed fuel
        n_i (so that moving fuel between them keeps H to round-off)."""
        return (*self.moles, self.inert)

    def _sum(self, per_species, T):
        """sum_k n_k f_k(T) + n_i f_H2(T) of a per-species function of the NASA data."""
        total = self.inert * per_species(_H2, T)
        for n, data in zip(self.moles, self._data):
            total = total + n * per_species(data, T)
        return total

    @property
    def total_moles(self):
        """n = sum_k n_k + n_i [mol/kg]."""
        return sum(self.moles) + self.inert

    @property
    def R(self):
        """R_u n [J/(kg K)]."""
        return GAS_CONSTANT * self.total_moles

    def cp(self, T):
        """Frozen cp [J/(kg K)]."""
        return GAS_CONSTANT * self._sum(lambda d, t: d.cp_over_R(t), T)

    def dh_dT(self, T):
        return self.cp(T)

    def h(self, T):
        """h [J/kg], heats of formation included."""
        return GAS_CONSTANT * T * self._sum(lambda d, t: d.h_over_RT(t), T)

    def _entropy(self, T):
        """sum n_j s0_j(T) [J/(kg K)] (the mixing and pressure terms cancel in ratios)."""
        return GAS_CONSTANT * self._sum(lambda d, t: d.s_over_R(t), T)

    def total_temperature(self, T, u):
        """Tt with h(Tt) = h(T) + u^2/2, composition frozen (Newton from T + u^2/(2 cp))."""
        target = self.h(T) + 0.5 * u**2
        return nx.newton(lambda t: self.h(t) - target, self.cp, T + 0.5 * u**2 / self.cp(T),
                         STAGNATION_STEPS)

    def total_pressure(self, P, T, u):
        """Isentropic stagnation pressure, composition frozen: P exp((s0(Tt) - s0(T)) / R)."""
        Tt = self.total_temperature(T, u)
        return P * nx.exp((self._entropy(Tt) - self._entropy(T)) / self.R)

    def species_moles(self) -> dict:
        """Species -> moles per kg [mol/kg], the unmixed fuel added to H2."""
        out = dict(zip(self.species, self.moles))
        out["H2"] = out.get("H2", 0.0) + self.inert
        return out

    def elements(self) -> dict:
        """Element -> moles per kg [mol/kg] of the whole gas (unmixed fuel included)."""
        out = {}
        for name, n in self.species_moles().items():
            for element, atoms in SPECIES[name].elements.items():
                out[element] = out.get(element, 0.0) + atoms * n
        return out

    def composition_rates(self, rates, T):
        """(R'/R [1/m], hc' [J/(kg m)]) of changes ``rates`` of the :attr:`marched` rows at T."""
        data = (*self._data, _H2)
        enthalpy = sum(r * d.h_over_RT(T) for r, d in zip(rates, data) if not _zero(r))
        return sum(rates) / self.total_moles, GAS_CONSTANT * T * enthalpy


@dataclass(frozen=True, eq=False)
class FiniteRateGas(MarchedGas):
    """The reacting mixture ``moles`` (mechanism order) [mol/kg] and the unmixed fuel
    ``inert`` [mol/kg of H2]; floats or CasADi expressions (rows for profiles)."""

    moles: tuple
    inert: object = 0.0
    mechanism: str = DEFAULT_MECHANISM
    integrator: str = "cvodes"
    """How a march integrates the composition rows: ``"cvodes"`` or ``"rosenbrock"``
    (:func:`mhdscram.flow.quasi1d.build_march`)."""

    @property
    def _mechanism(self):
        return load_mechanism(self.mechanism)

    @property
    def species(self) -> tuple:
        return self._mechanism.species

    def key(self):
        return ("finite_rate", self.mechanism, self.integrator)

    def with_moles(self, rows) -> "FiniteRateGas":
        """The gas of composition rows ``rows`` (as :attr:`marched`)."""
        rows = tuple(rows)
        return FiniteRateGas(rows[:-1], rows[-1], self.mechanism, self.integrator)

    def reaction_rates(self, T, P, u):
        """d/dx of the :attr:`marched` rows [mol/(kg m)] by the kinetics at (T [K], P [Pa],
        u [m/s]): dn_k/dx = omega_k / (rho u), and 0 for the unmixed fuel."""
        density = P / (self.R * T)
        concentrations = [1e-3 * density * n for n in self.moles]
        omega = self._mechanism.net_production_rates(T, concentrations)
        return tuple(1e3 * w / (density * u) for w in omega) + (0.0,)


@dataclass(frozen=True, eq=False)
class FrozenGas(MarchedGas):
    """A mixture of fixed composition ``moles`` [mol/kg] of the NASA species ``species``
    (and ``inert`` H2 [mol/kg]): the gas after the freezing station of
    ``chemistry="frozen_after"``, its composition carried as unchanging march rows."""

    species: tuple
    moles: tuple
    inert: object = 0.0

    def key(self):
        return ("frozen_species", self.species)

    def with_moles(self, rows) -> "FrozenGas":
        rows = tuple(rows)
        return FrozenGas(self.species, rows[:-1], rows[-1])

    def reaction_rates(self, T, P, u):
        """Nothing reacts: zero for every marched row."""
        return (0.0,) * (len(self.species) + 1)


def injected(moles, mechanism=DEFAULT_MECHANISM, integrator="cvodes") -> FiniteRateGas:
    """The gas at injection, from a mixture of specific moles (N2, O2, H2, H2O) [kmol/kg]:
    the reacting mixture is its air and water (mechanism order [mol/kg]), all of its H2
    the unmixed fuel."""
    names = load_mechanism(mechanism).species
    given = {"N2": moles[0], "O2": moles[1], "H2O": moles[3]}
    return FiniteRateGas(tuple(1e3 * given.get(s, 0.0) for s in names), 1e3 * moles[2],
                         mechanism, integrator)


def _zero(value) -> bool:
    return isinstance(value, (int, float)) and value == 0.0


__all__ = ["FiniteRateGas", "FrozenGas", "MarchedGas", "STAGNATION_STEPS", "injected"]
