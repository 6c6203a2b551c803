"""Every atom is kept where the marches re-describe their gas by its elements.

The frozen gas' species become element amounts for the seeded plasma
(``shifting.mixture_elements``); the reacting gas is its element amounts plus the inert,
unburned H2 (``shifting.reacting_composition``, ``EquilibriumGas.elements``), and its
equilibrium species must hold those atoms again (``EquilibriumGas.moles``). Each is
checked here by counting atoms with the species' own formulas (gas/data), so a
miscounted atom (water's O twice, the inert H2's H once) fails. Counting is exact
arithmetic on a few terms (1e-14); the equilibrium holds its element balances to its
Newton residual, below 5e-10 in the logs (gas/shifting.py), so 1e-8 there.
"""

import pytest

from mhdscram.gas import shifting
from mhdscram.gas.species import SPECIES

FROZEN = ("N2", "O2", "H2", "H2O")
MOLES = (0.0270, 0.0042, 0.0031, 0.0097)
"""Specific moles [kmol/kg] of partly burned hydrogen-air (N2, O2, H2, H2O)."""
ELEMENTS = ("H", "O", "N", "K")


def atoms(species_moles: dict) -> dict:
    """Element -> mol/kg of species amounts {species: mol/kg}, from their formulas."""
    out = dict.fromkeys(ELEMENTS, 0.0)
    for species, n in species_moles.items():
        for element in ELEMENTS:
            out[element] += SPECIES[species].atoms(element) * n
    return out


EXPECTED = atoms({s: 1000.0 * n for s, n in zip(FROZEN, MOLES)})


def test_mixture_elements_counts_every_atom_of_the_frozen_gas():
    got = shifting.mixture_elements(MOLES)
    assert set(got) == {"H", "O", "N"}
    for element, value in got.items():
        assert value == pytest.approx(EXPECTED[element], rel=1e-14), element


@pytest.mark.parametrize("burned", [0.0, 0.3, 1.0])
def test_the_reacting_gas_and_its_inert_fuel_hold_every_atom(burned):
    composition = shifting.reacting_composition(MOLES, burned)
    assert shifting.elements_of(None) == ("H", "O", "N")
    gas = shifting.EquilibriumGas(composition, 2600.0, 2.0e5)
    for element, value in gas.elements().items():
        assert value == pytest.approx(EXPECTED[element], rel=1e-14), element
    for element, value in atoms(gas.moles()).items():
        assert value == pytest.approx(EXPECTED[element], rel=1e-8, abs=1e-12), element


def test_a_seeded_reacting_gas_holds_its_seed_atoms():
    b_h, b_o, b_n, inert = shifting.reacting_composition(MOLES, 0.5)
    seed = 0.01 / 0.0390983  # 1 % K by mass [mol/kg]
    order = dict(zip(("H", "O", "N"), (b_h, b_o, b_n)), K=seed)
    gas = shifting.EquilibriumGas(tuple(order[e] for e in shifting.elements_of("K")) + (inert,),
                                  2800.0, 3.0e5, "K")
    expected = {**EXPECTED, "K": seed}
    for element, value in atoms(gas.moles()).items():
        assert value == pytest.approx(expected[element], rel=1e-8, abs=1e-12), element
