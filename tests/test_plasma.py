"""Seeded-plasma conductivity (gas/plasma.py): constants, cross sections, the formula on
Cantera's equilibrium compositions, and the physics the literature shows."""

import math

import casadi as ca
import numpy as np
import pytest

from mhdscram.errors import InputError
from mhdscram.gas import plasma
from mhdscram.gas.equilibrium import complete_products, hydrogen_air_elements, species_for
from mhdscram.gas.plasma import (CROSS_SECTION_FITS, FIT_RANGE, cross_section,
                                 electron_transport, number_densities, plasma_properties)

ct = pytest.importorskip("cantera")

EPSILON0 = 8.8541878128e-12  # vacuum permittivity [F/m] (CODATA 2018)
EV = 11604.518  # kelvin per electronvolt (e / k)
NASA_STANDARD_PRESSURE = 1e5  # [Pa]: the NASA Glenn standard state, 1 bar


def test_coulomb_constants_from_first_principles():
    """Lambda = 12 pi n_e lambda_D^3 and the NRL rate 2.91e-6 n[cm^-3] lnL T[eV]^-1.5 in SI.

    The three-digit constants of Bedick eqs. 12-13 agree with their definitions to the
    rounding of their last digit (0.4 %).
    """
    e, k = plasma.ELEMENTARY_CHARGE, plasma.BOLTZMANN
    lambda_constant = 12.0 * math.pi * (EPSILON0 * k / e**2) ** 1.5
    assert plasma.COULOMB_LAMBDA == pytest.approx(lambda_constant, rel=4e-3)
    nrl_rate_si = 2.91e-6 * 1e-6 * EV**1.5  # n in 1/m^3, T in K
    assert plasma.COULOMB_RATE == pytest.approx(nrl_rate_si, rel=4e-3)


def test_fully_ionised_limit_is_spitzers_parallel_resistivity():
    """With no neutrals, sigma = 1.975 n e^2 / (m_e nu_ei) must be Spitzer's: the NRL
    formulary's eta_par = 1.03e-4 ln(Lambda) T[eV]^(-3/2) / 1.96 ohm m (1 % for the
    rounding of 1.03, 1.96 and 2.91 there and 3.64 here)."""
    T, n = 3000.0, 1e21
    transport = electron_transport(T, {"e-": n, "K+": n})
    eta = 1.03e-4 * plasma.coulomb_logarithm(T, n) * (T / EV) ** -1.5 / 1.96
    assert 1.0 / transport.conductivity == pytest.approx(eta, rel=1e-2)


def _fit(species, T):
    b, c, d = CROSS_SECTION_FITS[species]
    return b * T**2 + c * T + d


@pytest.mark.parametrize("species", sorted(CROSS_SECTION_FITS))
def test_cross_section_is_the_fit_inside_and_its_end_tangent_outside(species):
    T = np.array([1500.0, 1700.0, 2500.0, 3300.0, 3500.0])
    assert np.allclose(cross_section(species, T), _fit(species, T), rtol=1e-14, atol=0)
    b, c, _ = CROSS_SECTION_FITS[species]
    for end, outside in zip(FIT_RANGE, (900.0, 4300.0)):
        slope = 2.0 * b * end + c
        expected = _fit(species, end) + slope * (outside - end)
        assert cross_section(species, outside) == pytest.approx(expected, rel=1e-12, abs=0)
        # slope continuous at the end: a central difference across it is off by b h / 2
        # (the curvature jumps), 1e-7 relative with h = 1e-4 K; rounding adds 1e-8.
        h = 1e-4
        d = (cross_section(species, end + h) - cross_section(species, end - h)) / (2 * h)
        assert d == pytest.approx(slope, rel=1e-6, abs=1e-30)
    assert np.all(cross_section(species, np.linspace(200.0, 6000.0, 60)) > 0.0)


def test_cross_section_magnitudes_at_3000K():
    """Hand values of table 5 at 3000 K (m^2): pins a mistyped coefficient (abs=0: pytest's
    default absolute tolerance, 1e-12, would accept any cross section)."""
    expected = {"H2O": 3.100e-19, "KOH": 6.5e-18, "K": 3.142e-18, "N2": 8.642e-20,
                "H2": 1.268e-19, "Cs": 5e-18}
    for species, q in expected.items():
        assert cross_section(species, 3000.0) == pytest.approx(q, rel=2e-3, abs=0), species


@pytest.mark.parametrize("species, stand_in", [
    ("HO2", "H2O"), ("KO", "KOH"), ("KH", "KOH"), ("CsOH", "KOH"), ("CsO", "KOH"),
    ("K2", "K"), ("Cs2", "Cs")])
def test_species_without_data_take_the_documented_stand_in(species, stand_in):
    T = np.array([1800.0, 2600.0, 3400.0])
    assert np.array_equal(cross_section(species, T), cross_section(stand_in, T))


def test_unknown_neutral_species_is_an_error_not_a_zero():
    with pytest.raises(KeyError, match="CO2"):
        cross_section("CO2", 3000.0)


TO_CANTERA = {"e-": "Electron"}


@pytest.fixture(scope="module")
def cantera_gas():
    """Ideal gas of the equilibrium model's species, with the same NASA Glenn data.

    Cantera reads nasa_gas.yaml's entropies as given at 1 atm (its default reference
    pressure); the NASA Glenn polynomials are for a 1 bar standard state, so the reference
    pressure is set to 1e5 Pa here, written out (not the module's own constant: a model
    whose standard state slipped to 1 atm would otherwise be checked against itself).
    """
    names = {TO_CANTERA.get(s, s) for s in species_for("K") + species_for("Cs")}
    species = []
    for s in ct.Species.list_from_file("nasa_gas.yaml"):
        if s.name in names:
            t = s.thermo
            s.thermo = ct.NasaPoly2(t.min_temp, t.max_temp, NASA_STANDARD_PRESSURE, t.coeffs)
            species.append(s)
    return ct.Solution(thermo="ideal-gas", species=species)


def cantera_equilibrium(gas, T, P, seed="K", seed_mass_fraction=0.01, equivalence_ratio=1.0,
                        kind="TP"):
    """Cantera's TP equilibrium, or HP from complete products at (T, P): (T_eq, x)."""
    if kind == "TP":
        start = hydrogen_air_elements(equivalence_ratio, seed, seed_mass_fraction)  # as atoms
    else:
        start = complete_products(equivalence_ratio, seed, seed_mass_fraction)
    gas.TPX = T, P, {TO_CANTERA.get(s, s): n for s, n in start.items()}
    gas.equilibrate(kind)
    own = {TO_CANTERA.get(s, s): s for s in species_for(seed)}
    return gas.T, {own[k]: x for k, x in zip(gas.species_names, gas.X) if k in own}


def hand_conductivity(T, P, x):
    """Bedick eqs. 11-13 written out once more, term by term."""
    e, me, k = 1.602176634e-19, 9.1093837015e-31, 1.380649e-23
    n = P / (k * T)
    ions = ("K+", "KOH+", "Cs+", "CsOH+", "OH-", "O-")
    stand_in = {"HO2": "H2O", "KO": "KOH", "KH": "KOH", "K2": "K", "CsOH": "KOH",
                "CsO": "KOH", "Cs2": "Cs"}
    n_e = x["e-"] * n
    n_ion = sum(x.get(s, 0.0) for s in ions) * n
    v = math.sqrt(8 * k * T / (math.pi * me))
    nu_en = v * sum(xj * n * _fit(stand_in.get(s, s), T) for s, xj in x.items()
                    if s not in ions and s != "e-")
    sigma_en = e**2 * n_e / (me * nu_en)
    nu_ei = 3.64e-6 * n_ion * math.log(1.24e7 * math.sqrt(T**3 / n_e)) / T**1.5
    sigma_ei = 1.975 * n_e * e**2 / (me * nu_ei)
    sigma = 1.0 / (1.0 / sigma_en + 1.0 / sigma_ei)
    return sigma, sigma / (n_e * e)


@pytest.mark.parametrize("seed, T, P", [("K", 2300.0, 1e5), ("K", 3000.0, 5e5),
                                        ("Cs", 2700.0, 2e4), ("Cs", 3400.0, 1e5)])
def test_formula_on_cantera_composition_against_hand_computation(cantera_gas, seed, T, P):
    _, x = cantera_equilibrium(cantera_gas, T, P, seed)
    transport = electron_transport(T, number_densities(T, P, x))
    sigma, mobility = hand_conductivity(T, P, x)
    assert transport.conductivity == pytest.approx(sigma, rel=1e-12)
    assert transport.hall_parameter_per_tesla == pytest.approx(mobility, rel=1e-12)
    assert transport.electron_density == pytest.approx(x["e-"] * P / (plasma.BOLTZMANN * T),
                                                       rel=1e-14)


@pytest.mark.parametrize("seed, T, P, phi, kind", [
    ("K", 2300.0, 1e5, 1.0, "TP"), ("K", 3300.0, 1e6, 0.7, "TP"), ("Cs", 2700.0, 2e4, 1.3, "TP"),
    ("K", 3000.0, 3.4e5, 1.0, "HP"), ("Cs", 3300.0, 1.3e5, 1.0, "HP")])
def test_conductivity_from_cantera_and_own_equilibrium_agree(cantera_gas, seed, T, P, phi,
                                                             kind):
    """Both equilibria solve the same equations with the same data to ~1e-10; 1e-6 is the
    issue's bar for the whole chain (composition, densities, collision sums)."""
    T_eq, x = cantera_equilibrium(cantera_gas, T, P, seed, 0.01, phi, kind)
    reference = electron_transport(T_eq, number_densities(T_eq, P, x))
    own = plasma_properties(T, P, seed, 0.01, phi, kind.lower())
    assert own.equilibrium.temperature == pytest.approx(T_eq, rel=1e-9)
    assert own.conductivity == pytest.approx(reference.conductivity, rel=1e-6)
    assert own.hall_parameter_per_tesla == pytest.approx(reference.mobility, rel=1e-6)
    assert own.electron_density == pytest.approx(reference.electron_density, rel=1e-6)


@pytest.fixture(scope="module")
def one_percent_potassium():
    """sigma of 1 % K (by mass) stoichiometric products, TP equilibrium at 1 bar."""
    T = np.arange(2300.0, 3301.0, 100.0)
    return T, np.array([plasma_properties(t, 1e5).conductivity for t in T])


def test_potassium_seeded_conductivity_range_and_growth(one_percent_potassium):
    """1-200 S/m over 2300-3300 K, rising; an e-fold every 150-200 K where the seed is
    mostly bound as KOH (2300-2700 K), slower once it is freed and the Coulomb term grows."""
    T, sigma = one_percent_potassium
    assert np.all((sigma > 1.0) & (sigma < 200.0))
    assert np.all(np.diff(sigma) > 0.0)
    low = (T == 2300.0) | (T == 2700.0)
    efold_low = 400.0 / np.log(sigma[low][1] / sigma[low][0])
    assert 150.0 < efold_low < 200.0
    high = (T == 2700.0) | (T == 3300.0)
    assert 600.0 / np.log(sigma[high][1] / sigma[high][0]) > efold_low


def test_caesium_beats_potassium_at_the_same_mass_fraction(one_percent_potassium):
    T, sigma_k = one_percent_potassium
    sigma_cs = np.array([plasma_properties(t, 1e5, seed="Cs").conductivity for t in T])
    assert np.all(sigma_cs > sigma_k)


@pytest.fixture(scope="module")
def symbolic_plasma():
    """(T, P, Y) -> (sigma, beta/B, n_e) as one MX function per equilibrium kind."""
    T, P, Y = ca.MX.sym("T"), ca.MX.sym("P"), ca.MX.sym("Y")
    functions = {}
    for kind in ("tp", "hp"):
        p = plasma_properties(T, P, "K", Y, 1.0, kind)
        out = ca.vertcat(p.conductivity, p.hall_parameter_per_tesla, p.electron_density)
        x = ca.vertcat(T, P, Y)
        functions[kind] = ca.Function(kind, [x], [out, ca.jacobian(out, x)])
    return functions


def test_conductivity_has_a_broad_optimum_in_seed_fraction(symbolic_plasma):
    """Bedick's finding: more seed first adds electrons (n_e ~ sqrt(Y)), then its own
    collisions (KOH, K: 10-100 times water's cross section) win. At 2700 K, 1 bar the
    exact derivative changes sign between Y = 1 % and 20 %, and the top is flat."""
    def sigma_and_slope(y):
        value, jac = symbolic_plasma["tp"]([2700.0, 1e5, y])
        return float(value[0]), float(jac[0, 2])

    (s1, d1), (s20, d20) = sigma_and_slope(0.01), sigma_and_slope(0.20)
    assert d1 > 0.0 > d20
    ys = np.linspace(0.01, 0.20, 20)
    sigma = np.array([sigma_and_slope(y)[0] for y in ys])
    best = int(np.argmax(sigma))
    assert 0 < best < len(ys) - 1
    assert sigma[best] < 1.5 * s1 and np.all(sigma > 0.7 * sigma[best])


@pytest.mark.parametrize("kind", ["tp", "hp"])
@pytest.mark.parametrize("point", [(2500.0, 1e5, 0.01), (3100.0, 4e5, 0.02)])
def test_derivatives_match_central_differences(symbolic_plasma, kind, point):
    """Relative steps 1e-4: truncation (h^2 f''' / 6) stays below 1e-8 and rounding of
    the 1e-13-converged equilibria below 1e-9, well inside the 1e-5 asked."""
    f = symbolic_plasma[kind]
    x0 = np.array(point)
    jac = np.array(f(x0)[1])
    for j in range(3):
        h = 1e-4 * x0[j]
        up, down = x0.copy(), x0.copy()
        up[j] += h
        down[j] -= h
        fd = (np.array(f(up)[0]) - np.array(f(down)[0])).ravel() / (2 * h)
        assert np.allclose(jac[:, j], fd, rtol=1e-5, atol=0), (j, jac[:, j], fd)


@pytest.mark.parametrize("kind", ["tp", "hp"])
def test_floats_and_symbols_take_one_code_path(symbolic_plasma, kind):
    p = plasma_properties(2900.0, 2e5, "K", 0.015, 1.0, kind)
    value = np.array(symbolic_plasma[kind]([2900.0, 2e5, 0.015])[0]).ravel()
    expected = [p.conductivity, p.hall_parameter_per_tesla, p.electron_density]
    assert np.allclose(value, expected, rtol=1e-12, atol=0)
    assert all(isinstance(v, float) for v in expected)


def test_no_seed_and_frozen_products_have_no_electrons():
    """Unseeded products carry no ions (below 1e-9 up to 4000 K); frozen products keep
    the seed as atoms. Both conduct nothing; the mobility is a test electron's."""
    for p in (plasma_properties(3000.0, 1e5, None, 0.0), plasma_properties(3000.0, 1e5,
                                                                          equilibrium="none")):
        assert p.conductivity == 0.0 and p.electron_density == 0.0
        assert 0.1 < p.mobility < 10.0


@pytest.mark.parametrize("kwargs, field", [
    ({"T": 900.0}, "temperature"), ({"P": 3e6}, "pressure"), ({"P": -1.0}, "pressure"),
    ({"equivalence_ratio": 2.0}, "equivalence_ratio"),
    ({"seed_mass_fraction": -0.01}, "seed_mass_fraction"),
    ({"seed": "Na"}, "seed"), ({"seed": None}, "seed_mass_fraction"),
    ({"equilibrium": "shifting"}, "equilibrium")])
def test_bad_inputs_raise_input_errors(kwargs, field):
    args = {"T": 2800.0, "P": 1e5, **kwargs}
    with pytest.raises(InputError) as error:
        plasma_properties(args.pop("T"), args.pop("P"), **args)
    assert error.value.field == field


def test_doubling_the_water_cross_section_lowers_sigma_by_a_third_at_most(cantera_gas):
    """docs/gas-and-plasma.md: H2O takes about half of nu_en in hydrogen-air products, so
    the older data's factor of two on Q(H2O) costs 13-36 % of sigma (2300-3300 K), never 2x."""
    for T, expected in ((2300.0, 0.638), (3300.0, 0.870)):
        _, x = cantera_equilibrium(cantera_gas, T, 1e5)
        n = number_densities(T, 1e5, x)
        ratio = electron_transport(T, n, {"H2O": 2.0}).conductivity / \
            electron_transport(T, n).conductivity
        assert ratio == pytest.approx(expected, abs=2e-3)


def test_arrays_give_arrays(cantera_gas):
    """The formula on numpy arrays of states equals it state by state."""
    T = np.array([2400.0, 2900.0, 3400.0])
    states = [cantera_equilibrium(cantera_gas, t, 2e5)[1] for t in T]
    x = {s: np.array([state[s] for state in states]) for s in states[0]}
    both = electron_transport(T, number_densities(T, 2e5, x))
    one_by_one = [electron_transport(t, number_densities(t, 2e5, state)).conductivity
                  for t, state in zip(T, states)]
    assert np.allclose(both.conductivity, one_by_one, rtol=1e-14, atol=0)


@pytest.mark.parametrize("symbol", [ca.SX, ca.MX])
def test_formula_on_symbols_equals_floats(cantera_gas, symbol):
    """The explicit part (cross sections, collision sums, Coulomb logarithm) on SX and MX."""
    T, P = 3600.0, 1e5  # above the fit range: the tangent branch is taken
    _, x = cantera_equilibrium(cantera_gas, T, P, "Cs")
    species = list(x)
    Ts, xs = symbol.sym("T"), symbol.sym("x", len(species))
    out = electron_transport(Ts, number_densities(Ts, P, dict(zip(species, ca.vertsplit(xs)))))
    f = ca.Function("f", [Ts, xs], [ca.vertcat(out.conductivity, out.mobility)])
    expected = electron_transport(T, number_densities(T, P, x))
    got = np.array(f(T, [x[s] for s in species])).ravel()
    assert np.allclose(got, [expected.conductivity, expected.mobility], rtol=1e-12, atol=0)
