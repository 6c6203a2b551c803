"""The seeded engine's Hall parameter and current against an independent plasma at its stations.

With ``conductivity_model="seeded"`` the engine takes sigma and beta = mu_e B at every
generator station from a TP equilibrium of the station's elements (its gas and the seed's
atoms) at the station's T and P, then Bedick's electron transport (docs/model-notes.md,
"Seeded conductivity"). Here that is done again without the package's plasma code: the
station's elements counted by hand from its species, Cantera's TP equilibrium of them
(the NASA Glenn data of nasa_gas.yaml, 1 bar standard state), and sigma and
mu_e = sigma / (n_e e) by hand (tests/test_plasma.py's ``hand_conductivity``). The
engine's rows must match at the generator's first, middle and last station:

- beta (``generator.hall_parameter``) = mu_e B;
- the Faraday-wall current density of continuous Faraday electrodes,
  -J_y = sigma u B (1 - 1/eta) / (1 + beta^2) (E_y = u B / eta, the Hall field shorted).

Tolerance 1e-6 relative, the bar tests/test_plasma.py sets for the whole chain
(composition, densities, collision sums) between the two equilibria; measured here
0.8-1.0e-11 in beta and 1.4-1.6e-11 in the current (the station states are the float
march's at the engine's converged fuel temperature). A beta or sigma 1 % off fails by
ten thousand times the tolerance.
"""

import numpy as np
import pytest

import mhdscram as ms
from mhdscram.config import EngineConfig
from mhdscram.engine import engine_function, hot_section, inlet_for
from mhdscram.registry import BASE_CASE

from test_plasma import TO_CANTERA, cantera_gas, hand_conductivity  # noqa: F401 (fixture)

MACH = 8.0
CONFIG = EngineConfig(conductivity_model="seeded", electrodes="continuous_faraday")
DESIGN = dict(BASE_CASE, seed_mass_fraction=0.01, magnetic_field=1.5, load_factor=2.0)
ATOMS = {"N2": {"N": 2}, "O2": {"O": 2}, "H2": {"H": 2}, "H2O": {"H": 2, "O": 1}}
"""The atoms of the thesis gas' species."""
TOLERANCE = 1e-6


@pytest.fixture(scope="module")
def stations():
    """The engine's rows and its generator's marched states (floats)."""
    result = ms.evaluate(MACH, config=CONFIG, **DESIGN)
    rows = engine_function(MACH, CONFIG).call(DESIGN)
    _, intake = inlet_for(MACH, CONFIG)
    *_, gen, _ = hot_section(intake.exit, intake.mass_flow, DESIGN,
                             result.fuel_injection_temperature, CONFIG)
    return {name: np.asarray(rows[f"generator.{name}"]).ravel()
            for name in ("hall_parameter", "electrode_current_density")}, gen.profile_states()


def _elements(gas, i) -> dict:
    """Moles of each element per kg [mol/kg] at station i: the gas' species, and the seed."""
    moles = dict(zip(("N2", "O2", "H2", "H2O"), gas.specific_moles))  # kmol/kg
    elements = {"K": float(gas.seed_moles)}
    for species, n in moles.items():
        for atom, count in ATOMS[species].items():
            elements[atom] = elements.get(atom, 0.0) + 1000.0 * count * float(np.ravel(n)[
                min(i, np.size(n) - 1)])
    return elements


@pytest.mark.parametrize("where", ["first", "middle", "last"])
def test_beta_and_current_are_an_independent_plasmas_at_the_station(stations, cantera_gas,
                                                                    where):
    rows, states = stations
    n = rows["hall_parameter"].size
    i = {"first": 0, "middle": n // 2, "last": n - 1}[where]
    T, P = float(states.temperature[i]), float(states.pressure[i])
    u = float(states.velocity[i])
    cantera_gas.TPX = T, P, _elements(states.gas, i)
    cantera_gas.equilibrate("TP")
    own = {v: k for k, v in TO_CANTERA.items()}
    x = {own.get(name, name): value for name, value in zip(cantera_gas.species_names,
                                                          cantera_gas.X) if value > 0.0}
    sigma, mobility = hand_conductivity(T, P, x)
    B, eta = DESIGN["magnetic_field"], DESIGN["load_factor"]
    beta = mobility * B
    assert 0.05 < beta < 5.0 and 1.0 < sigma < 1e3  # a real plasma, not a corner case
    assert rows["hall_parameter"][i] == pytest.approx(beta, rel=TOLERANCE)
    current = sigma * u * B * (1.0 - 1.0 / eta) / (1.0 + beta**2)
    assert rows["electrode_current_density"][i] == pytest.approx(current, rel=TOLERANCE)
