"""Finite-rate chemistry: the elementary reactions of a gas-phase mechanism and the
adiabatic constant-pressure reactor.

A mechanism is read from a file in Cantera's YAML format: its species (all must be in
the project's NASA data, :mod:`mhdscram.gas.species`) and its reactions. The default,
``data/h2_air_burke2012.yaml``, is the H2/O2 mechanism of Burke, Chaos, Ju, Dryer and
Klippenstein (Int. J. Chem. Kinet. 44 (2012) 444-474) with N2 inert: 9 species, 23
reversible reactions (the file's header says what was changed). The rate of each
reaction follows the CHEMKIN forms (Kee, Rupley, Meeks and Miller, CHEMKIN-III,
Sandia SAND96-8216, ch. 3; Cantera implements the same):

    k(T) = A T^b exp(-E_a / (R T))                         modified Arrhenius
    [M] = sum_k eps_k C_k                                   third body (eps_k = 1 unless listed)
    k = k_inf Pr / (1 + Pr) F,   Pr = k_0 [M] / k_inf       falloff (Lindemann: F = 1)
    log10 F = log10 F_c / (1 + ((log10 Pr + c) / (n - 0.14 (log10 Pr + c)))^2)    Troe
    F_c = (1 - a) exp(-T/T3) + a exp(-T/T1) + exp(-T2/T)
    c = -0.4 - 0.67 log10 F_c,   n = 0.75 - 1.27 log10 F_c

A three-body reaction's k multiplies [M]; a falloff reaction's k already holds it.
Reverse rates come from the equilibrium constant of the project's own NASA-7 data
(g0 at P0 = 1 bar), so the long-time state of the kinetics is the project's equilibrium
(:mod:`mhdscram.gas.equilibrium`):

    K_c = exp(-sum_k nu_k g0_k / (R T)) (P0 / (R T))^(sum_k nu_k),    k_r = k_f / K_c

with nu_k = nu''_k - nu'_k (products less reactants). The rate of progress is
q = k_f prod_k C_k^nu'_k - k_r prod_k C_k^nu''_k and the net molar production rate of
species k is omega_k = sum_r nu_kr q_r.

Units are Cantera's SI: kmol, m^3, s; concentrations C_k = x_k P / (R T) [kmol/m^3],
omega_k [kmol/(m^3 s)]. The file's units (cm, mol, cal/mol in the CHEMKIN tradition) are
converted on reading. Every rate function works on floats, numpy arrays, SX and MX
through :mod:`mhdscram.numerics`.

The constant-pressure reactor (adiabatic, a closed mass of ideal gas) integrates, with
n_k the moles per kg [mol/kg], rho = P / (R T sum_k n_k), cp = sum_k n_k cp_k and
h_k the molar enthalpies (heats of formation included):

    dn_k/dt = omega_k / rho,     dT/dt = -sum_k h_k (dn_k/dt) / cp

(Kee, Coltrin and Glarborg, Chemically Reacting Flow, 2003, sec. 16.2.2: the equations of
Cantera's ``IdealGasConstPressureReactor``) with CasADi's CVODES (variable-order BDF with
Newton iterations, the stiff integrator of SUNDIALS; its forward and adjoint
sensitivities give exact derivatives). The ignition delay is the time of the peak of
dT/dt.

The seed (K, Cs) takes no part: the mechanism holds H, O and N species only, and the
seeded plasma stays in local Saha equilibrium at the local temperature
(:mod:`mhdscram.gas.plasma`). No cited K + OH = KOH rate set is shipped.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Mapping

import casadi as ca
import numpy as np
import yaml

from .. import numerics as nx
from ..errors import InputError, ModelLimitError
from .equilibrium import AIR_OXYGEN
from .species import GAS_CONSTANT, SPECIES, STANDARD_PRESSURE, Species

MOLAR_GAS_CONSTANT = 1.0e3 * GAS_CONSTANT
"""R [J/(kmol K)]: the rates are per kmol, as Cantera's."""

DEFAULT_MECHANISM = "h2_air_burke2012.yaml"
"""File name, in ``mhdscram/data``, of the default mechanism (Burke et al. 2012, N2 inert)."""

RELATIVE_TOLERANCE = 1e-10
"""CVODES relative tolerance of the reactor."""

ABSOLUTE_TOLERANCE = 1e-14
"""CVODES absolute tolerance of the reactor, on the moles per kg [mol/kg] (and on T [K])."""

WINDOW_POINTS = 101
"""Output times per window of the ignition search (uniform in each window)."""

LONGEST_DELAY = 1.0
"""Longest ignition delay searched for [s]."""

_LENGTH = {"m": 1.0, "cm": 1e-2, "mm": 1e-3}
_QUANTITY = {"kmol": 1.0, "mol": 1e-3, "molec": 1e-3 / 6.02214076e23}
_ENERGY = {"J/kmol": 1e-3, "J/mol": 1.0, "kJ/mol": 1e3, "cal/mol": 4.184, "kcal/mol": 4184.0}


@dataclass(frozen=True)
class Arrhenius:
    """k(T) = A T^b exp(-Ta / T): A in kmol, m^3, s units; Ta = E_a / R [K]."""

    A: float
    b: float
    Ta: float

    def __call__(self, T, log_T):
        """k at T [K] (``log_T`` = ln T, shared by all reactions)."""
        if self.b == 0.0 and self.Ta == 0.0:
            return self.A + 0.0 * T
        return self.A * nx.exp(self.b * log_T - self.Ta / T)


@dataclass(frozen=True)
class Troe:
    """The Troe broadening factor's parameters a, T3, T1 and (optional) T2 [K]."""

    a: float
    T3: float
    T1: float
    T2: float | None = None

    def log10_center(self, T):
        """log10 F_c."""
        center = ((1.0 - self.a) * nx.exp(-T / self.T3) + self.a * nx.exp(-T / self.T1)
                  + (nx.exp(-self.T2 / T) if self.T2 is not None else 0.0))
        return nx.log(center) / math.log(10.0)

    def factor(self, T, reduced_pressure):
        """F of the module docstring at T [K] and Pr."""
        log_center = self.log10_center(T)
        c = -0.4 - 0.67 * log_center
        n = 0.75 - 1.27 * log_center
        shifted = nx.log(reduced_pressure) / math.log(10.0) + c
        f1 = shifted / (n - 0.14 * shifted)
        return nx.exp(math.log(10.0) * log_center / (1.0 + f1 * f1))


@dataclass(frozen=True)
class Reaction:
    """One reversible (or irreversible) elementary reaction.

    Attributes
    ----------
    equation : str
    reactants, products : tuple
        (species index, stoichiometric coefficient) pairs.
    rate : Arrhenius
        k_f, or the high-pressure limit k_inf of a falloff reaction.
    kind : {"elementary", "three-body", "falloff"}
    efficiencies : tuple
        (species index, eps_k) for the species whose efficiency is not ``default_efficiency``.
    default_efficiency : float
    low : Arrhenius or None
        The low-pressure limit k_0 of a falloff reaction.
    troe : Troe or None
        None for Lindemann's F = 1.
    reversible : bool
    """

    equation: str
    reactants: tuple
    products: tuple
    rate: Arrhenius
    kind: str = "elementary"
    efficiencies: tuple = ()
    default_efficiency: float = 1.0
    low: Arrhenius | None = None
    troe: Troe | None = None
    reversible: bool = True

    def third_body(self, C):
        """[M] = sum_k eps_k C_k [kmol/m^3]."""
        listed = dict(self.efficiencies)
        return sum(listed.get(k, self.default_efficiency) * c for k, c in enumerate(C)
                   if listed.get(k, self.default_efficiency) != 0.0)

    def forward_rate_constant(self, T, log_T, C):
        """k_f, [M] included for three-body and falloff reactions (the rate of progress
        is k_f times the reactants' concentration product)."""
        k = self.rate(T, log_T)
        if self.kind == "elementary":
            return k
        third = self.third_body(C)
        if self.kind == "three-body":
            return k * third
        reduced = self.low(T, log_T) * third / k
        broadening = 1.0 if self.troe is None else self.troe.factor(T, reduced)
        return k * reduced / (1.0 + reduced) * broadening

    def change(self, n_species):
        """nu_k = nu''_k - nu'_k for every species of the mechanism."""
        nu = [0.0] * n_species
        for k, v in self.products:
            nu[k] += v
        for k, v in self.reactants:
            nu[k] -= v
        return nu


def _product(C, terms):
    total = 1.0
    for k, v in terms:
        for _ in range(int(v)):
            total = total * C[k]
    return total


@dataclass(frozen=True, eq=False)
class Mechanism:
    """A gas-phase mechanism: species (the project's NASA data) and reactions.

    ``source`` names the file it was read from (its identity for caching); ``description``
    is the file's own (citation and changes).
    """

    source: str
    species: tuple
    reactions: tuple
    description: str = ""

    @property
    def data(self) -> tuple[Species, ...]:
        """The species' NASA data, in the mechanism's order."""
        return tuple(SPECIES[s] for s in self.species)

    @property
    def temperature_range(self) -> tuple[float, float]:
        """Temperatures every species' data covers [K]."""
        return (max(d.temperature_ranges[0] for d in self.data),
                min(d.temperature_ranges[-1] for d in self.data))

    def index(self, name: str) -> int:
        """Position of a species in the mechanism's order."""
        return self.species.index(name)

    def equilibrium_constants(self, T):
        """K_c of every reaction in concentration units (kmol/m^3)^(sum nu) (module docstring)."""
        g = [d.g_over_RT(T) for d in self.data]
        log_ratio = nx.log(STANDARD_PRESSURE / (MOLAR_GAS_CONSTANT * T))
        constants = []
        for reaction in self.reactions:
            nu = reaction.change(len(self.species))
            exponent = -sum(v * g[k] for k, v in enumerate(nu) if v) + sum(nu) * log_ratio
            constants.append(nx.exp(exponent))
        return constants

    def rates_of_progress(self, T, C):
        """Forward and reverse rates of progress of every reaction [kmol/(m^3 s)] at T [K]
        and concentrations C [kmol/m^3] (mechanism order)."""
        log_T = nx.log(T)
        constants = self.equilibrium_constants(T)
        forward, reverse = [], []
        for reaction, K in zip(self.reactions, constants):
            k = reaction.forward_rate_constant(T, log_T, C)
            forward.append(k * _product(C, reaction.reactants))
            reverse.append(k / K * _product(C, reaction.products) if reaction.reversible
                           else 0.0 * T)
        return forward, reverse

    def net_production_rates(self, T, C):
        """omega_k [kmol/(m^3 s)] of every species at T [K], concentrations C [kmol/m^3]."""
        forward, reverse = self.rates_of_progress(T, C)
        omega = [0.0] * len(self.species)
        for reaction, qf, qr in zip(self.reactions, forward, reverse):
            q = qf - qr
            for k, v in enumerate(reaction.change(len(self.species))):
                if v:
                    omega[k] = omega[k] + v * q
        return omega


def _units(data: Mapping) -> tuple[float, float, float]:
    """(m per length unit, kmol per quantity unit, J/mol per activation-energy unit or
    None for K) of a mechanism file's ``units``."""
    units = data.get("units", {})
    try:
        length = _LENGTH[units.get("length", "m")]
        quantity = _QUANTITY[units.get("quantity", "kmol")]
        energy_unit = units.get("activation-energy", "J/kmol")
        energy = None if energy_unit == "K" else _ENERGY[energy_unit]
    except KeyError as missing:
        raise InputError("mechanism.units", f"unsupported unit {missing}") from None
    if units.get("time", "s") != "s":
        raise InputError("mechanism.units", "time must be in s")
    return length, quantity, energy


_COLLIDER = re.compile(r"\(\+\s*([^)\s]+)\s*\)")


def _parse_side(text: str, index: Mapping):
    """(terms, collider in '(+X)' or None, '+ M' present) of one side of an equation."""
    found = _COLLIDER.search(text)
    collider = found.group(1) if found else None
    if found:
        text = text[:found.start()] + text[found.end():]
    terms, third_body = [], False
    for term in (t.strip() for t in text.split(" + ")):
        parts = term.split()
        if parts == ["M"]:
            third_body = True
            continue
        coefficient, name = (float(parts[0]), parts[1]) if len(parts) == 2 else (1.0, term)
        if name not in index:
            raise InputError("mechanism.reactions", f"unknown species {name!r} in {text!r}")
        if coefficient != int(coefficient) or coefficient <= 0:
            raise InputError("mechanism.reactions", f"non-integer order {coefficient} of {name}")
        terms.append((index[name], coefficient))
    return tuple(terms), collider, third_body


def _rate(entry, order: float, units) -> Arrhenius:
    """An Arrhenius rate in kmol, m^3, s of a reaction of the given molecularity."""
    length, quantity, energy = units
    try:
        A, b, Ea = (float(entry[key]) for key in ("A", "b", "Ea"))
    except (KeyError, TypeError, ValueError):
        raise InputError("mechanism.reactions", f"rate {entry!r} needs numeric A, b, Ea") \
            from None
    scale = (length**3 / quantity) ** (order - 1.0)
    Ta = Ea if energy is None else Ea * energy / GAS_CONSTANT
    return Arrhenius(A * scale, b, Ta)


def _reaction(entry: Mapping, index: Mapping, units) -> Reaction:
    equation = entry["equation"]
    arrow = next((a for a in ("<=>", "=>", "=") if a in equation), None)
    if arrow is None:
        raise InputError("mechanism.reactions", f"no '<=>', '=>' or '=' in {equation!r}")
    left, right = equation.split(arrow)
    reactants, collider, third = _parse_side(left, index)
    products, _, _ = _parse_side(right, index)
    kind = entry.get("type", "three-body" if third else "elementary")
    order = sum(v for _, v in reactants)
    efficiencies = {index[s]: float(e) for s, e in entry.get("efficiencies", {}).items()
                    if s in index}
    default = float(entry.get("default-efficiency", 1.0))
    if collider not in (None, "M"):
        efficiencies, default = {index[collider]: 1.0}, 0.0
    common = dict(equation=equation, reactants=reactants, products=products,
                  efficiencies=tuple(sorted(efficiencies.items())), default_efficiency=default,
                  reversible=arrow != "=>")
    if kind == "elementary":
        return Reaction(rate=_rate(entry["rate-constant"], order, units), **common)
    if kind == "three-body":
        return Reaction(rate=_rate(entry["rate-constant"], order + 1, units), kind=kind, **common)
    if kind != "falloff" or collider is None:
        raise InputError("mechanism.reactions", f"unsupported reaction type {kind!r} "
                         f"({equation}); elementary, three-body and falloff are known")
    troe = entry.get("Troe")
    if "SRI" in entry:
        raise InputError("mechanism.reactions", f"SRI falloff is not supported ({equation})")
    return Reaction(rate=_rate(entry["high-P-rate-constant"], order, units), kind=kind,
                    low=_rate(entry["low-P-rate-constant"], order + 1, units),
                    troe=None if troe is None else Troe(
                        float(troe["A"]), float(troe["T3"]), float(troe["T1"]),
                        float(troe["T2"]) if "T2" in troe else None), **common)


def mechanism_path(name: str = DEFAULT_MECHANISM) -> Path:
    """Path of a mechanism file: a file name in ``mhdscram/data`` or any path."""
    shipped = resources.files("mhdscram").joinpath("data", name)
    return Path(str(shipped)) if shipped.is_file() else Path(name)


@lru_cache(maxsize=None)
def load_mechanism(name: str = DEFAULT_MECHANISM) -> Mechanism:
    """Read a mechanism in Cantera's YAML format (its first phase's species, its
    ``reactions``); the species' thermo is the project's NASA data, not the file's."""
    path = mechanism_path(name)
    try:
        data = yaml.safe_load(path.read_text())
    except OSError as error:
        raise InputError("mechanism", f"cannot read {name!r}: {error.strerror}") from None
    species = tuple(data["phases"][0]["species"])
    unknown = [s for s in species if s not in SPECIES]
    if unknown:
        raise InputError("mechanism", f"species {', '.join(unknown)} have no NASA data in "
                         "mhdscram/data/nasa_species.yaml")
    index = {s: k for k, s in enumerate(species)}
    units = _units(data)
    reactions = tuple(_reaction(entry, index, units) for entry in data["reactions"])
    return Mechanism(str(path), species, reactions, data.get("description", ""))


def _mechanism(mechanism) -> Mechanism:
    return mechanism if isinstance(mechanism, Mechanism) else load_mechanism(mechanism)


def _fractions(mechanism: Mechanism, mole_fractions):
    """Mole fractions in the mechanism's order from a sequence, a CasADi column or a mapping."""
    if isinstance(mole_fractions, Mapping):
        unknown = [s for s in mole_fractions if s not in mechanism.species]
        if unknown:
            raise InputError("mole_fractions", f"{', '.join(unknown)} not in the mechanism "
                             f"({', '.join(mechanism.species)})")
        return [mole_fractions.get(s, 0.0) for s in mechanism.species]
    if nx.is_casadi(mole_fractions):
        mole_fractions = ca.vertsplit(ca.vec(mole_fractions))
    values = list(mole_fractions)
    if len(values) != len(mechanism.species):
        raise InputError("mole_fractions", f"need {len(mechanism.species)} values "
                         f"({', '.join(mechanism.species)}), got {len(values)}")
    return values


def _check_state(mechanism: Mechanism, T, P):
    low, high = mechanism.temperature_range
    if nx.fails(nx.logical_and(T >= low, T <= high)):
        raise InputError("temperature", f"must be within {low:g}-{high:g} K, got {T}")
    if nx.fails(P > 0):
        raise InputError("pressure", f"must be positive [Pa], got {P}")


def _concentrations(T, P, x):
    total = P / (MOLAR_GAS_CONSTANT * T)
    return [xk * total for xk in x]


def production_rates(temperature, pressure, mole_fractions, mechanism=DEFAULT_MECHANISM):
    """Net molar production rate omega_k [kmol/(m^3 s)] of every species of the mechanism.

    ``temperature`` [K], ``pressure`` [Pa]; ``mole_fractions`` in the mechanism's species
    order (a sequence or CasADi column) or as species -> x (absent species 0). Floats give
    a numpy vector, arrays a (species, ...) array, SX/MX a column.
    """
    mech = _mechanism(mechanism)
    _check_state(mech, temperature, pressure)
    x = _fractions(mech, mole_fractions)
    return nx.stack(mech.net_production_rates(temperature,
                                              _concentrations(temperature, pressure, x)))


def rates_of_progress(temperature, pressure, mole_fractions, mechanism=DEFAULT_MECHANISM):
    """(forward, reverse) rates of progress of every reaction [kmol/(m^3 s)], stacked as
    :func:`production_rates`' output."""
    mech = _mechanism(mechanism)
    _check_state(mech, temperature, pressure)
    x = _fractions(mech, mole_fractions)
    forward, reverse = mech.rates_of_progress(temperature,
                                              _concentrations(temperature, pressure, x))
    return nx.stack(forward), nx.stack(reverse)


def reactor_rates(mechanism: Mechanism, T, P, moles):
    """(dT/dt [K/s], dn_k/dt [mol/(kg s)]) of the adiabatic constant-pressure reactor at
    T [K], P [Pa] and moles per kg n_k [mol/kg] (module docstring)."""
    total = sum(moles)
    density = P / (GAS_CONSTANT * T * total)
    C = [density * n / 1.0e3 for n in moles]
    dn = [1.0e3 * w / density for w in mechanism.net_production_rates(T, C)]
    cp = sum(n * d.cp_over_R(T) for n, d in zip(moles, mechanism.data))
    heat = sum(r * d.h_over_RT(T) for r, d in zip(dn, mechanism.data))
    return -heat * T / cp, dn


def _reactor_rhs(mechanism: Mechanism) -> ca.Function:
    """``(y, P) -> dy/dt``, y = (T, n_1..n_K): :func:`reactor_rates` as one SX Function."""
    y, P = ca.SX.sym("y", 1 + len(mechanism.species)), ca.SX.sym("P")
    dT, dn = reactor_rates(mechanism, y[0], P, ca.vertsplit(y[1:]))
    return ca.Function("reactor_rhs", [y, P], [ca.vertcat(dT, *dn)])


@lru_cache(maxsize=None)
def _rhs(mechanism: Mechanism) -> ca.Function:
    return _reactor_rhs(mechanism)


def reactor_integrator(mechanism=DEFAULT_MECHANISM, points: int = 2) -> ca.Function:
    """The constant-pressure reactor as a CasADi CVODES integrator, built once.

    ``x0`` = (T [K], n_k [mol/kg]), ``p`` = (P [Pa], t_start [s], t_end [s]); ``xf`` holds
    the state at ``points`` times evenly spaced over [t_start, t_end] (the first is
    t_start). Time is mapped onto s in [0, 1], dy/ds = (t_end - t_start) dy/dt, so one
    integrator serves every window.
    """
    mech = _mechanism(mechanism)

    def build():
        rhs = _rhs(mech)
        y, p = ca.SX.sym("y", 1 + len(mech.species)), ca.SX.sym("p", 3)
        ode = (p[2] - p[1]) * rhs(y, p[0])
        options = {"reltol": RELATIVE_TOLERANCE, "abstol": ABSOLUTE_TOLERANCE,
                   "max_num_steps": 200000}
        return ca.integrator("constant_pressure_reactor", "cvodes",
                             {"x": y, "p": p, "ode": ode}, 0.0,
                             list(np.linspace(0.0, 1.0, points)), options)

    return nx.cached_solver("kinetics_reactor", (mech.source, points), build)


def _initial_moles(mechanism: Mechanism, x):
    mass = sum(xk * d.molar_mass for xk, d in zip(x, mechanism.data))
    return [xk / mass for xk in x]


def constant_pressure_reactor(temperature, pressure, mole_fractions, time,
                              mechanism=DEFAULT_MECHANISM):
    """State of the adiabatic constant-pressure reactor after ``time`` [s].

    Starts from ``temperature`` [K], ``pressure`` [Pa] and ``mole_fractions`` (as
    :func:`production_rates`). Returns (T [K], mole fractions in the mechanism's order):
    floats for numbers, MX expressions for MX input, whose derivatives come from CVODES'
    sensitivities (exact up to the integration tolerance).
    """
    mech = _mechanism(mechanism)
    _check_state(mech, temperature, pressure)
    if nx.fails(time > 0):
        raise InputError("time", f"must be positive [s], got {time}")
    x = _fractions(mech, mole_fractions)
    y0 = nx.stack([temperature] + _initial_moles(mech, x))
    out = reactor_integrator(mech, 2)(x0=y0, p=nx.stack([pressure, 0.0, time]))["xf"][:, -1]
    if nx.is_symbolic(out):
        moles = ca.vertsplit(out[1:])
        total = sum(moles)
        return out[0], [n / total for n in moles]
    values = np.array(out).ravel()
    return float(values[0]), list(values[1:] / values[1:].sum())


def hydrogen_air(equivalence_ratio, mechanism=DEFAULT_MECHANISM) -> list:
    """Mole fractions, in the mechanism's order, of hydrogen and the thesis' air
    (21 % O2, 79 % N2) at the equivalence ratio: 2 phi H2 per O2."""
    mech = _mechanism(mechanism)
    if nx.fails(equivalence_ratio > 0):
        raise InputError("equivalence_ratio", f"must be positive, got {equivalence_ratio}")
    moles = {"H2": 2.0 * AIR_OXYGEN * equivalence_ratio, "O2": AIR_OXYGEN,
             "N2": 1.0 - AIR_OXYGEN}
    missing = [s for s in moles if s not in mech.species]
    if missing:
        raise InputError("mechanism", f"needs {', '.join(missing)} for hydrogen-air")
    total = sum(moles.values())
    return [moles.get(s, 0.0) / total for s in mech.species]


def _window(mech, y0, P, start, end):
    """Times, states (columns) and dT/dt over one window of the ignition search."""
    states = np.array(reactor_integrator(mech, WINDOW_POINTS)(
        x0=y0, p=[P, start, end])["xf"])
    rates = np.array(_rhs(mech).map(WINDOW_POINTS)(states, P))[0]
    return np.linspace(start, end, WINDOW_POINTS), states, rates


def ignition_delay(temperature, pressure, equivalence_ratio, mechanism=DEFAULT_MECHANISM):
    """Ignition delay [s] of hydrogen-air in the adiabatic constant-pressure reactor.

    From ``temperature`` [K] and ``pressure`` [Pa], the mixture of :func:`hydrogen_air`
    at ``equivalence_ratio``; the delay is the time of the peak of dT/dt. The search
    integrates (CVODES) windows [0, 1 ns], [1 ns, 10 ns], ... of :data:`WINDOW_POINTS`
    outputs each until dT/dt has fallen below a tenth of its peak, then twice integrates
    the two output intervals around the peak again at the same resolution, and takes the
    vertex of the parabola through the three highest dT/dt. Numbers only.
    """
    if nx.is_symbolic(temperature, pressure, equivalence_ratio):
        raise TypeError("ignition_delay takes numbers (its derivative is not provided)")
    mech = _mechanism(mechanism)
    _check_state(mech, temperature, pressure)
    x = hydrogen_air(equivalence_ratio, mech)
    y0 = np.array([temperature] + _initial_moles(mech, x))
    times, states, rates = [0.0], [y0], [float(_rhs(mech)(y0, pressure)[0])]
    start, end = 0.0, 1e-9
    while True:
        t, y, r = _window(mech, states[-1], pressure, start, end)
        times += list(t[1:])
        states += list(y.T[1:])
        rates += list(r[1:])
        peak = int(np.argmax(rates))
        if rates[peak] > 0 and rates[-1] < 0.1 * rates[peak] and peak < len(rates) - 1:
            break
        if end >= LONGEST_DELAY:
            raise ModelLimitError("ignition_delay", f"T = {temperature} K, P = {pressure} Pa",
                                  f"no ignition within {LONGEST_DELAY} s")
        start, end = end, 10.0 * end
    if peak == 0:
        raise ModelLimitError("ignition_delay", f"T = {temperature} K, P = {pressure} Pa",
                              "dT/dt is largest at the start: no ignition")
    for _ in range(2):
        t, y, r = _window(mech, states[peak - 1], pressure, times[peak - 1], times[peak + 1])
        times, states, rates = list(t), list(y.T), list(r)
        peak = int(np.argmax(rates))
        peak = min(max(peak, 1), WINDOW_POINTS - 2)
    (r0, r1, r2), step = rates[peak - 1:peak + 2], times[1] - times[0]
    return times[peak] + 0.5 * step * (r0 - r2) / (r0 - 2.0 * r1 + r2)
