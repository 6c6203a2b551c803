"""Species data (gas/species.py): the NASA polynomials against Cantera, mixtures, one code path."""

import casadi as ca
import numpy as np
import pytest

from mhdscram.gas import species as sp
from mhdscram.gas.species import (SPECIES, mixture_cp, mixture_enthalpy,
                                  mixture_entropy, mixture_gibbs, molar_mass, species_cp,
                                  species_enthalpy, species_entropy, species_gibbs)

ct = pytest.importorskip("cantera")

CANTERA_NAME = {"e-": "Electron"}
NASA_STANDARD_PRESSURE = 1e5
"""[Pa]: the NASA Glenn standard state, 1 bar, written out for the Cantera references (the
module's own constant would check a standard state slipped to 1 atm against itself)."""
# both ranges, either side of the 1000 K switch, and the ends of the 300-5000 K fits
TEMPERATURES = (300.0, 650.0, 999.999, 1000.001, 1700.0, 2800.0, 4000.0, 5000.0)


def cantera_solution(names):
    """Cantera ideal gas of exactly these species, with this package's NASA data at P0 = 1 bar.

    Built from our own data file (not nasa_gas.yaml), so a comparison checks
    our formulas, not that two copies of the data agree; the reference
    pressure is set to 1 bar, the NASA standard state (Cantera's default for
    NASA7 is 1 atm).
    """
    species = []
    for name in names:
        s = SPECIES[name]
        rows = s.coefficients
        low, high = rows[0], rows[-1]
        t_mid = s.temperature_ranges[1] if len(rows) == 2 else s.temperature_ranges[-1]
        thermo = ct.NasaPoly2(s.temperature_ranges[0], s.temperature_ranges[-1],
                              NASA_STANDARD_PRESSURE, [t_mid, *high, *low])
        composition = dict(s.elements)
        if s.charge:
            composition["E"] = -s.charge
        species.append(ct.Species(name, composition, charge=s.charge))
        species[-1].thermo = thermo
    return ct.Solution(thermo="ideal-gas", species=species)


@pytest.fixture(scope="module")
def database():
    return {s.name: s for s in ct.Species.list_from_file("nasa_gas.yaml")}


def _in_range(name, T):
    low, high = SPECIES[name].temperature_ranges[0], SPECIES[name].temperature_ranges[-1]
    return low <= T <= high


@pytest.mark.parametrize("name", sorted(SPECIES))
def test_species_properties_equal_cantera_on_the_nasa_database(name, database):
    """cp, h, s0 of every species equal Cantera's on nasa_gas.yaml to 1e-9 relative
    (same coefficients; only round-off and Horner vs power order differ, ~1e-14),
    and the molar mass (atoms less the charge's electrons) to 1e-12."""
    reference = database[CANTERA_NAME.get(name, name)]
    thermo = reference.thermo
    for T in (T for T in TEMPERATURES if _in_range(name, T)):
        assert species_cp(name, T) == pytest.approx(thermo.cp(T) * 1e-3, rel=1e-9)
        assert species_enthalpy(name, T) == pytest.approx(thermo.h(T) * 1e-3, rel=1e-9)
        assert species_entropy(name, T) == pytest.approx(thermo.s(T) * 1e-3, rel=1e-9)
        assert species_gibbs(name, T) == pytest.approx(
            species_enthalpy(name, T) - T * species_entropy(name, T), rel=1e-12, abs=1e-9)
    assert SPECIES[name].molar_mass == pytest.approx(reference.molecular_weight * 1e-3, rel=1e-12)
    assert reference.composition == {**{e: float(k) for e, k in SPECIES[name].elements.items()},
                                     **({"E": float(-SPECIES[name].charge)}
                                        if SPECIES[name].charge else {})}


@pytest.mark.parametrize("name", [n for n in sorted(SPECIES) if len(SPECIES[n].coefficients) == 2])
def test_ranges_join_continuously_at_the_switch(name):
    """The fits are continuous at the switch: cp, h, s within 1e-6 relative (measured
    worst 2.3e-7, cp of KOH+: the coefficients' printed digits), so the exact switch is safe."""
    t = SPECIES[name].temperature_ranges[1]
    for f in (species_cp, species_enthalpy, species_entropy):
        below, above = f(name, t * (1 - 1e-12)), f(name, t * (1 + 1e-12))
        assert above == pytest.approx(below, rel=1e-6, abs=1e-3), f.__name__


def test_constants_are_cantera_s():
    assert sp.GAS_CONSTANT == pytest.approx(ct.gas_constant * 1e-3, rel=1e-14)


def test_electron_molar_mass_is_the_electron_mass():
    assert SPECIES["e-"].molar_mass == pytest.approx(9.1093837015e-31 * 6.02214076e23, rel=1e-9)
    assert SPECIES["K+"].molar_mass == pytest.approx(
        SPECIES["K"].molar_mass - SPECIES["e-"].molar_mass, rel=1e-15)


def test_mixture_properties_per_kg_equal_cantera():
    """Moles per kg give J/(kg K) and J/kg: cp, h, s and g of a hot seeded mixture
    equal Cantera's mass-specific values at (T, P) to 1e-9."""
    moles = {"N2": 27.0, "H2O": 13.0, "OH": 0.6, "H2": 1.1, "O2": 0.3, "K": 0.2, "KOH": 0.05,
             "K+": 1e-3, "e-": 1e-3}
    gas = cantera_solution(list(moles))
    T, P = 2700.0, 3.0e5
    gas.TPX = T, P, [moles[n] for n in gas.species_names]
    mass = sum(n * SPECIES[s].molar_mass for s, n in moles.items())
    per_kg = {s: n / mass for s, n in moles.items()}
    assert sum(n * SPECIES[s].molar_mass for s, n in per_kg.items()) == pytest.approx(1.0)
    assert mixture_cp(per_kg, T) == pytest.approx(gas.cp_mass, rel=1e-9)
    assert mixture_enthalpy(per_kg, T) == pytest.approx(gas.enthalpy_mass, rel=1e-9)
    assert mixture_entropy(per_kg, T, P) == pytest.approx(gas.entropy_mass, rel=1e-9)
    assert mixture_gibbs(per_kg, T, P) == pytest.approx(gas.gibbs_mass, rel=1e-9)
    assert molar_mass(moles) == pytest.approx(gas.mean_molecular_weight * 1e-3, rel=1e-12)
    # mole fractions give the molar values
    fractions = {s: n / sum(moles.values()) for s, n in moles.items()}
    assert mixture_cp(fractions, T) == pytest.approx(gas.cp_mole * 1e-3, rel=1e-9)


def test_one_code_path_floats_arrays_and_symbols():
    """The same function on floats, numpy arrays and SX/MX gives the same numbers (1e-12),
    on both sides of the switch."""
    temperatures = np.array([700.0, 2500.0])
    for symbol in (ca.SX, ca.MX):
        T = symbol.sym("T")
        for f in (species_cp, species_enthalpy, species_entropy, species_gibbs):
            fn = ca.Function("f", [T], [f("KOH", T)])
            for t in temperatures:
                assert float(fn(t)) == pytest.approx(f("KOH", t), rel=1e-12)
            assert np.allclose(f("KOH", temperatures), [f("KOH", t) for t in temperatures],
                               rtol=1e-15, atol=0)
        moles = {"H2O": 10.0 + 0 * T, "OH": 0.1 + 0 * T}
        fn = ca.Function("s", [T], [mixture_entropy(moles, T, 2e5)])
        assert float(fn(2500.0)) == pytest.approx(
            mixture_entropy({"H2O": 10.0, "OH": 0.1}, 2500.0, 2e5), rel=1e-12)


def test_heat_capacity_is_the_derivative_of_enthalpy_by_ad():
    T = ca.SX.sym("T")
    dh = ca.Function("dh", [T], [ca.jacobian(species_enthalpy("H2O", T), T)])
    for t in (500.0, 3000.0):
        assert float(dh(t)) == pytest.approx(species_cp("H2O", t), rel=1e-12)


def test_unknown_species_is_a_clear_error():
    with pytest.raises(ValueError, match="unknown species 'Xe'"):
        species_cp("Xe", 1000.0)
