"""Species data: NASA 7-coefficient polynomials, element composition, charge, molar mass.

The data file ``mhdscram/data/nasa_species.yaml`` carries, for every species
of the equilibrium and plasma models (H2, O2, N2, H2O, OH, H, O, NO, N, HO2,
the potassium and caesium species and the ions e-, OH-, O-, K+, Cs+, KOH+,
CsOH+) and H2O2 of the kinetics (:mod:`mhdscram.gas.kinetics`), the NASA polynomials of McBride, Gordon and Reno (NASA TM-4513, the
7-coefficient form of the NASA Glenn database) as Cantera's ``nasa_gas.yaml``
carries them. Per species, in each temperature range (NASA TM-4513 eqs. 1-3)::

    cp/R     = a1 + a2 T + a3 T^2 + a4 T^3 + a5 T^4
    h/(R T)  = a1 + a2 T/2 + a3 T^2/3 + a4 T^3/4 + a5 T^4/5 + a6/T
    s0/R     = a1 ln T + a2 T + a3 T^2/2 + a4 T^3/3 + a5 T^4/4 + a7

with h including the heat of formation and s0 the entropy at the standard
pressure P0 = 1 bar. Ranges are joined at the tabulated switch temperature
exactly (``if T > T_switch``; the fits are continuous there to about 1e-6).

Units are molar SI: J/mol, J/(mol K), kg/mol. Every function works on floats,
numpy arrays and CasADi expressions through :mod:`mhdscram.numerics`. This
module is separate from :mod:`mhdscram.gas.thermo`, the thesis' frozen
4-species model (its own constants and polynomials), which stays the default.
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from typing import Mapping

import yaml

from .. import numerics as nx

GAS_CONSTANT = 6.02214076e23 * 1.380649e-23
"""Molar gas constant N_A k_B [J/(mol K)] (exact since the 2019 SI redefinition)."""

STANDARD_PRESSURE = 1.0e5
"""Standard-state pressure P0 of the NASA data [Pa] (1 bar)."""

ELECTRON = "e-"
"""Name of the free electron."""


@dataclass(frozen=True, eq=False)
class Species:
    """One species of the NASA database.

    Attributes
    ----------
    name : str
    elements : dict
        Element -> atoms per molecule (electrons not counted: see ``charge``).
    charge : int
        Charge in elementary charges (e-: -1, K+: +1).
    molar_mass : float
        [kg/mol]: the atoms' weights less ``charge`` electron masses.
    temperature_ranges : tuple
        (T_min, T_switch, T_max) or (T_min, T_max) for one-range species [K].
    coefficients : tuple
        One row (a1..a7) per range, low range first.
    """

    name: str
    elements: Mapping[str, int]
    charge: int
    molar_mass: float
    temperature_ranges: tuple
    coefficients: tuple

    def atoms(self, element: str) -> int:
        """Atoms of ``element`` per molecule (0 if absent)."""
        return self.elements.get(element, 0)

    def _join(self, T, per_row):
        """``per_row(a)`` on the range holding T (exact switch)."""
        rows = self.coefficients
        if len(rows) == 1:
            return per_row(rows[0])
        return nx.where(T > self.temperature_ranges[1], per_row(rows[1]), per_row(rows[0]))

    def cp_over_R(self, T):
        """cp/R (NASA TM-4513 eq. 1)."""
        return self._join(T, lambda a: a[0] + T * (a[1] + T * (a[2] + T * (a[3] + T * a[4]))))

    def h_over_RT(self, T):
        """h/(R T), heat of formation included (eq. 2)."""
        return self._join(T, lambda a: a[0] + T * (a[1] / 2 + T * (a[2] / 3 + T * (
            a[3] / 4 + T * a[4] / 5))) + a[5] / T)

    def s_over_R(self, T):
        """s0/R at P0 = 1 bar (eq. 3)."""
        return self._join(T, lambda a: a[0] * nx.log(T) + T * (a[1] + T * (a[2] / 2 + T * (
            a[3] / 3 + T * a[4] / 4))) + a[6])

    def g_over_RT(self, T):
        """Standard Gibbs energy g0/(R T) = h/(R T) - s0/R."""
        return self._join(T, lambda a: a[0] * (1.0 - nx.log(T)) - T * (a[1] / 2 + T * (
            a[2] / 6 + T * (a[3] / 12 + T * a[4] / 20))) + a[5] / T - a[6])


def _load() -> tuple[dict, dict]:
    text = resources.files("mhdscram").joinpath("data/nasa_species.yaml").read_text()
    data = yaml.safe_load(text)
    weights = {e: w * 1e-3 for e, w in data["elements"].items()}  # kg/mol
    species = {}
    for name, entry in data["species"].items():
        elements = {e: int(k) for e, k in entry["composition"].items()}
        charge = int(entry["charge"])
        molar_mass = sum(k * weights[e] for e, k in elements.items()) - charge * weights["E"]
        species[name] = Species(name, elements, charge, molar_mass,
                                tuple(float(t) for t in entry["temperature_ranges"]),
                                tuple(tuple(float(a) for a in row)
                                      for row in entry["coefficients"]))
    return weights, species


ATOMIC_WEIGHTS, SPECIES = _load()
"""Element -> atomic weight [kg/mol] ('E': the electron); name -> :class:`Species`."""


def _species(name: str) -> Species:
    try:
        return SPECIES[name]
    except KeyError:
        raise ValueError(f"unknown species {name!r}; known: {', '.join(SPECIES)}") from None


def species_cp(name: str, T):
    """Molar heat capacity cp [J/(mol K)] of one species at T [K]."""
    return GAS_CONSTANT * _species(name).cp_over_R(T)


def species_enthalpy(name: str, T):
    """Molar enthalpy h [J/mol], heat of formation included (0 for elements at 298.15 K)."""
    return GAS_CONSTANT * T * _species(name).h_over_RT(T)


def species_entropy(name: str, T):
    """Standard molar entropy s0 [J/(mol K)] at P0 = 1 bar."""
    return GAS_CONSTANT * _species(name).s_over_R(T)


def species_gibbs(name: str, T):
    """Standard molar Gibbs energy g0 = h - T s0 [J/mol] at P0 = 1 bar."""
    return GAS_CONSTANT * T * _species(name).g_over_RT(T)


def _total(moles: Mapping):
    return sum(moles.values())


def molar_mass(moles: Mapping):
    """Mean molar mass [kg/mol] of a mixture given as species -> moles (any basis)."""
    return sum(n * _species(s).molar_mass for s, n in moles.items()) / _total(moles)


def mixture_cp(moles: Mapping, T):
    """Frozen heat capacity sum_j n_j cp_j: [J/(kg K)] for moles per kg [mol/kg],
    [J/(mol K)] for mole fractions."""
    return sum(n * species_cp(s, T) for s, n in moles.items())


def mixture_enthalpy(moles: Mapping, T):
    """Enthalpy sum_j n_j h_j: [J/kg] for moles per kg, [J/mol] for mole fractions."""
    return sum(n * species_enthalpy(s, T) for s, n in moles.items())


def mixture_entropy(moles: Mapping, T, P):
    """Ideal-gas mixture entropy sum_j n_j (s0_j - R ln(x_j P / P0)) at P [Pa].

    [J/(kg K)] for moles per kg, [J/(mol K)] for mole fractions; species with
    zero moles contribute nothing.
    """
    total = _total(moles)
    log_p = nx.log(P / STANDARD_PRESSURE)
    return sum(n * (species_entropy(s, T) - GAS_CONSTANT * (nx.log(n / total) + log_p))
               for s, n in moles.items() if not _is_zero(n))


def mixture_gibbs(moles: Mapping, T, P):
    """Gibbs energy H - T S of the mixture at (T, P): [J/kg] or [J/mol] as above."""
    return mixture_enthalpy(moles, T) - T * mixture_entropy(moles, T, P)


def _is_zero(value) -> bool:
    return isinstance(value, (int, float)) and value == 0.0
