"""What a marched component returns: exit state, force, integrals and its profile."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Callable

from ..flow.quasi1d import N_STATE, STATE
from ..flow.state import FlowState
from ..gas.finite_rate import FiniteRateGas, FrozenGas, MarchedGas
from ..gas.kinetics import load_mechanism
from ..gas.shifting import EquilibriumGas
from ..gas.thermo import Mixture


COMPOSITION_SIZE = 5
"""Run-time composition parameters of every march's gas: four for the gas itself (a
mixture's N2, O2, H2, H2O [kmol/kg]; an equilibrium gas' H, O, N and inert H2 [mol/kg]),
then the seed atoms [mol/kg] carried for the plasma (0 without a seed)."""


@dataclass(frozen=True, eq=False)
class SeededGas:
    """A gas carrying seed atoms as a trace: ``seed_moles`` [mol/kg] of ``seed`` atoms
    for the generator's plasma; every thermodynamic property is the gas' own
    (docs/model-notes.md, "Seeded conductivity")."""

    gas: object
    seed: str
    seed_moles: object

    def __getattr__(self, name):
        if name == "gas":  # not yet set (copy, unpickling)
            raise AttributeError(name)
        return getattr(self.gas, name)

    def at(self, temperature, pressure) -> "SeededGas":
        return SeededGas(_at_state(self.gas, temperature, pressure), self.seed, self.seed_moles)


def base_gas(gas):
    """The gas without its seed record."""
    return gas.gas if isinstance(gas, SeededGas) else gas


def gas_kind(gas):
    """Static identity of a gas model for building a march: a mixture's composition
    is a run-time parameter (its moles per kg), a perfect gas is fixed."""
    if isinstance(gas, SeededGas):
        return ("seeded", gas.seed, gas_kind(gas.gas))
    if isinstance(gas, Mixture):
        return ("mixture", gas.options)
    return gas.key()


def gas_moles(gas):
    """Run-time composition parameters of a gas (:data:`COMPOSITION_SIZE` entries)."""
    seed = (gas.seed_moles,) if isinstance(gas, SeededGas) else (0.0,)
    gas = base_gas(gas)
    if isinstance(gas, Mixture):
        return tuple(gas.specific_moles) + seed
    if isinstance(gas, EquilibriumGas):
        return tuple(gas.composition) + seed
    if isinstance(gas, MarchedGas):  # its composition is marched (``marched`` rows)
        return (0.0,) * 4 + seed
    return (0.0,) * 4 + seed


def gas_from_moles(kind, moles, temperature=None, pressure=None):
    """Inverse of (:func:`gas_kind`, :func:`gas_moles`); an equilibrium gas is the state
    (``temperature``, ``pressure``)'s."""
    if isinstance(kind, tuple) and kind[0] == "seeded":
        return SeededGas(gas_from_moles(kind[2], moles, temperature, pressure), kind[1],
                         moles[4])
    if isinstance(kind, tuple) and kind[0] == "mixture":
        return Mixture.from_specific_moles(list(moles[:4]), kind[1])
    if isinstance(kind, tuple) and kind[0] == "equilibrium":
        return EquilibriumGas(tuple(moles[:4]), temperature, pressure)
    if isinstance(kind, tuple) and kind[0] == "finite_rate":  # its rows: :func:`with_rows`
        return FiniteRateGas((), 0.0, kind[1], kind[2])
    if isinstance(kind, tuple) and kind[0] == "frozen_species":
        return FrozenGas(kind[1], ())
    return kind


def _base_kind(kind):
    return kind[2] if isinstance(kind, tuple) and kind[0] == "seeded" else kind


def march_layout(kind) -> dict:
    """:func:`~mhdscram.flow.quasi1d.build_march`'s ``extra_rows`` and ``scheme`` for a gas
    kind: a finite-rate gas marches its species and unmixed fuel with its stiff integrator
    (CVODES or ROS2), a frozen species mixture its fixed composition (RK4); others
    nothing more (RK4)."""
    base = _base_kind(kind)
    if isinstance(base, tuple) and base[0] == "finite_rate":
        return {"extra_rows": len(load_mechanism(base[1]).species) + 1, "scheme": base[2]}
    if isinstance(base, tuple) and base[0] == "frozen_species":
        return {"extra_rows": len(base[1]) + 1}
    return {}


def with_rows(gas, rows):
    """A finite-rate gas (seeded or not) given its reacting composition ``rows``; any other
    gas unchanged."""
    if isinstance(gas, SeededGas):
        return SeededGas(with_rows(gas.gas, rows), gas.seed, gas.seed_moles)
    return gas.with_moles(rows) if isinstance(gas, MarchedGas) else gas


def _rows(states, column=None):
    """The composition rows of marched ``states`` (all stations, or one ``column``)."""
    count = states.shape[0] - N_STATE
    pick = (lambda i: states[N_STATE + i, :]) if column is None else \
        (lambda i: states[N_STATE + i, column])
    return tuple(pick(i) for i in range(count))


def gas_from_state(kind, moles, y):
    """The gas at a march state ``y`` (SX column): :func:`gas_from_moles` at its (T, P),
    with its composition rows for a finite-rate gas."""
    gas = gas_from_moles(kind, moles, y[1], y[2])
    return with_rows(gas, [y[i] for i in range(N_STATE, y.numel())])


def reaction_sources(gas, velocity, temperature, pressure):
    """(composition rates dn_k/dx, R'/R, hc') of a marched-composition gas at a station
    (:mod:`mhdscram.gas.finite_rate`: the kinetics, or zeros once frozen); ((), 0, 0) for
    any other gas."""
    base = base_gas(gas)
    if not isinstance(base, MarchedGas):
        return (), 0.0, 0.0
    rates = base.reaction_rates(temperature, pressure, velocity)
    return (rates, *base.composition_rates(rates, temperature))


def _at_state(gas, temperature, pressure):
    """An equilibrium gas moved to (T, P) (rows allowed); other gases unchanged."""
    return gas.at(temperature, pressure) if hasattr(gas, "at") else gas


@dataclass(frozen=True)
class Parameters:
    """The named run-time parameters of a march, in the order they fill its vector ``p``:
    ``(name, entries)`` pairs (``("moles", 4)`` is the gas composition)."""

    layout: tuple

    @property
    def size(self) -> int:
        return sum(n for _, n in self.layout)

    def pack(self, **values) -> list:
        """The vector ``p`` from every parameter by name (sequences for several entries)."""
        missing = [name for name, _ in self.layout if name not in values]
        if missing or len(values) != len(self.layout):
            raise TypeError(f"parameters {', '.join(n for n, _ in self.layout)} needed, got "
                            f"{', '.join(values)}")
        return [v for name, n in self.layout
                for v in (list(values[name]) if n > 1 else [values[name]])]

    def unpack(self, p) -> dict:
        """Name -> entry (or list of entries) of a vector ``p`` (floats or CasADi)."""
        out, i = {}, 0
        for name, n in self.layout:
            out[name] = [p[i + k] for k in range(n)] if n > 1 else p[i]
            i += n
        return out


@dataclass(frozen=True, eq=False)
class DuctResult:
    """Outcome of a marched component.

    Attributes
    ----------
    inflow, outflow : FlowState (with ``area``)
    states : N_STATE x (steps + 1) matrix of marched states (rows: ``quasi1d.STATE``)
    gas_along : callable giving the gas at position(s) x (composition may vary)
    mass_flow : [kg/s]
    force : axial force on the component [N] (momentum balance, eq. 4.3.34 form, or the
        top-surface integral of the open nozzle)
    """

    inflow: FlowState
    outflow: FlowState
    states: object
    gas_along: Callable
    mass_flow: object
    force: object

    def row(self, name: str):
        return self.states[STATE.index(name), :]

    def integral(self, name: str):
        """Final value of a running integral (``wall_heat``, ``em_heat``, ...) [J/kg or N]."""
        return self.states[STATE.index(name), -1]

    def profile_states(self) -> FlowState:
        """A FlowState whose fields are rows: the state at every marched station."""
        gas = with_rows(_at_state(self.gas_along(self.row("x")), self.row("temperature"),
                                  self.row("pressure")), _rows(self.states))
        return FlowState(self.row("pressure"), self.row("temperature"), self.row("velocity"),
                         gas, self.row("area"))


def leaving(chemistry, component: str, result: DuctResult) -> DuctResult:
    """``result`` with the outflow the chemistry model hands on from ``component``
    (``chemistry.leaving``: the composition frozen there for ``frozen_after``)."""
    outflow = chemistry.leaving(component, result.outflow)
    return result if outflow is result.outflow else replace(result, outflow=outflow)


def momentum_force(mass_flow, inflow: FlowState, outflow: FlowState):
    """F = mdot (u_out - u_in) + P_out A_out - P_in A_in [N] (eqs. 4.3.34, 4.4.11, 4.6.1.2)."""
    return (mass_flow * (outflow.velocity - inflow.velocity) + outflow.pressure * outflow.area
            - inflow.pressure * inflow.area)


def duct_result(states, inflow: FlowState, gas_along: Callable, mass_flow,
                force: Callable[[FlowState], object] | None = None) -> DuctResult:
    """Assemble a :class:`DuctResult` from marched ``states``."""
    exit_column = states[:, -1]
    outflow = FlowState(exit_column[STATE.index("pressure")],
                        exit_column[STATE.index("temperature")],
                        exit_column[STATE.index("velocity")],
                        with_rows(_at_state(gas_along(exit_column[STATE.index("x")]),
                                            exit_column[STATE.index("temperature")],
                                            exit_column[STATE.index("pressure")]),
                                  _rows(states, -1)),
                        exit_column[STATE.index("area")])
    f = momentum_force(mass_flow, inflow, outflow) if force is None else force(outflow)
    return DuctResult(inflow, outflow, states, gas_along, mass_flow, f)
