"""Finite-rate kinetics (gas/kinetics.py) against Cantera, the project's equilibrium and
central differences.

Cantera loads the very mechanism file the library reads (data/h2_air_burke2012.yaml),
whose species thermo is the project's NASA data at P0 = 1 bar (checked first), so the
rates must agree to round-off: 1e-8 relative is the issue's bound (measured 4e-14).
"""

import casadi as ca
import numpy as np
import pytest
import yaml

from mhdscram.errors import InputError, ModelLimitError
from mhdscram.gas import kinetics as kin
from mhdscram.gas.equilibrium import equilibrium_hp
from mhdscram.gas.species import SPECIES, STANDARD_PRESSURE, mixture_enthalpy

ct = pytest.importorskip("cantera")

MECHANISM = kin.load_mechanism()
RADICALS = ("OH", "H", "O", "HO2", "H2O2")


@pytest.fixture(scope="module")
def gas():
    return ct.Solution(str(kin.mechanism_path()))


def _states(count=40, seed=19):
    """(T, P, x): 1000-3500 K, 0.1-10 bar, phi 0.25-4, partly burned, with radicals
    from 1e-6 to 3e-2 (log-uniform) - every reaction runs both ways."""
    rng = np.random.default_rng(seed)
    for _ in range(count):
        T = rng.uniform(1000.0, 3500.0)
        P = 10.0 ** rng.uniform(4.0, 6.0)
        fresh = np.array(kin.hydrogen_air(10.0 ** rng.uniform(-0.6, 0.6)))
        burned = rng.uniform(0.0, 0.9)
        x = fresh.copy()
        h2, o2, h2o = (MECHANISM.index(s) for s in ("H2", "O2", "H2O"))
        reacted = burned * min(x[h2], 2.0 * x[o2])
        x[h2] -= reacted
        x[o2] -= 0.5 * reacted
        x[h2o] += reacted
        for s in RADICALS:
            x[MECHANISM.index(s)] = 10.0 ** rng.uniform(-6.0, -1.5)
        yield T, P, x / x.sum()


def test_the_mechanism_file_carries_the_projects_thermo():
    """The file's NASA7 data are nasa_species.yaml's, digit for digit, at 1 bar: the
    library takes its thermo from the project, Cantera from the file, and they agree."""
    data = yaml.safe_load(kin.mechanism_path().read_text())
    assert tuple(data["phases"][0]["species"]) == MECHANISM.species
    for entry in data["species"]:
        ours = SPECIES[entry["name"]]
        thermo = entry["thermo"]
        assert thermo["reference-pressure"] == STANDARD_PRESSURE
        assert tuple(thermo["temperature-ranges"]) == ours.temperature_ranges
        assert tuple(tuple(row) for row in thermo["data"]) == ours.coefficients
        assert entry["composition"] == dict(ours.elements)
    assert len(MECHANISM.reactions) == 23
    kinds = {r.kind for r in MECHANISM.reactions}
    assert kinds == {"elementary", "three-body", "falloff"}


def test_rates_equal_canteras_at_40_states(gas):
    """Forward and reverse rates of progress of every reaction within 1e-8 relative of
    Cantera's; net production rates within 1e-8 of the larger of the species' creation and
    destruction rates (a net rate is their difference: near equilibrium it may be far
    smaller than either, and its relative error is then theirs magnified)."""
    for T, P, x in _states():
        gas.TPX = T, P, x
        forward, reverse = kin.rates_of_progress(T, P, list(x))
        np.testing.assert_allclose(forward, gas.forward_rates_of_progress, rtol=1e-8, atol=0)
        np.testing.assert_allclose(reverse, gas.reverse_rates_of_progress, rtol=1e-8, atol=0)
        omega = kin.production_rates(T, P, list(x))
        scale = np.maximum(gas.creation_rates, gas.destruction_rates)
        assert np.all(np.abs(omega - gas.net_production_rates) <= 1e-8 * scale)
        assert omega[MECHANISM.index("N2")] == 0.0  # inert


def test_one_code_path_for_floats_arrays_sx_and_mx():
    """An array of states gives the columns of the scalar calls; SX and MX Functions give
    the float values to round-off (1e-12); a mapping of mole fractions is the sequence."""
    states = list(_states(4, seed=3))
    T = np.array([s[0] for s in states])
    P = np.array([s[1] for s in states])
    X = np.array([s[2] for s in states]).T
    batch = kin.production_rates(T, P, list(X))
    for j, (t, p, x) in enumerate(states):
        expected = kin.production_rates(t, p, list(x))
        np.testing.assert_allclose(batch[:, j], expected, rtol=1e-14, atol=0)
        by_name = kin.production_rates(t, p, dict(zip(MECHANISM.species, x)))
        np.testing.assert_array_equal(by_name, expected)
        for kind in (ca.SX, ca.MX):
            ts, ps, xs = kind.sym("T"), kind.sym("P"), kind.sym("x", len(x))
            f = ca.Function("omega", [ts, ps, xs], [kin.production_rates(ts, ps, xs)])
            np.testing.assert_allclose(np.array(f(t, p, x)).ravel(), expected,
                                       rtol=1e-12, atol=1e-12 * np.max(np.abs(expected)))


def test_rate_derivatives_equal_central_differences():
    """CasADi's d omega/d(T, P, x) against central differences (relative steps 1e-6 in T and
    P, 1e-6 of each mole fraction): within 1e-6 of the largest entry of each row."""
    T0, P0, x0 = next(_states(1, seed=7))
    ts, ps, xs = ca.SX.sym("T"), ca.SX.sym("P"), ca.SX.sym("x", len(x0))
    inputs = ca.vertcat(ts, ps, xs)
    omega = kin.production_rates(ts, ps, xs)
    jac = ca.Function("jacobian", [inputs], [ca.jacobian(omega, inputs)])
    z0 = np.concatenate([[T0, P0], x0])
    J = np.array(jac(z0))
    rates = ca.Function("omega", [inputs], [omega])
    for i in range(len(z0)):
        h = 1e-6 * z0[i]
        up, down = z0.copy(), z0.copy()
        up[i] += h
        down[i] -= h
        fd = (np.array(rates(up)) - np.array(rates(down))).ravel() / (2 * h)
        row_scale = np.max(np.abs(J), axis=1)
        np.testing.assert_array_less(np.abs(J[:, i] - fd), 1e-6 * row_scale + 1e-300)


def _dTdt(g):
    return -np.dot(g.partial_molar_enthalpies, g.net_production_rates) / (g.density * g.cp_mass)


def _cantera_window(g, state, start, end):
    g.TPY = state
    reactor = ct.IdealGasConstPressureReactor(g, clone=False)
    net = ct.ReactorNet([reactor])
    net.rtol, net.atol = 1e-12, 1e-22
    times = np.linspace(start, end, kin.WINDOW_POINTS)
    states, rates = [], []
    for t in times:
        if t > start:
            net.advance(t - start)
        states.append(g.TPY)
        rates.append(_dTdt(g))
    return list(times), states, rates


def _cantera_delay(g, T, P, phi):
    """Cantera's IdealGasConstPressureReactor, the peak of dT/dt found as the library does
    (decade windows, two refinements, the parabola's vertex) at tighter tolerances."""
    g.TPX = T, P, dict(zip(g.species_names, kin.hydrogen_air(phi)))
    times, states, rates = [0.0], [g.TPY], [_dTdt(g)]
    start, end = 0.0, 1e-9
    while True:
        t, y, r = _cantera_window(g, states[-1], start, end)
        times, states, rates = times + t[1:], states + y[1:], rates + r[1:]
        peak = int(np.argmax(rates))
        if rates[peak] > 0 and rates[-1] < 0.1 * rates[peak] and peak < len(rates) - 1:
            break
        start, end = end, 10.0 * end
    for _ in range(2):
        times, states, rates = _cantera_window(g, states[peak - 1], times[peak - 1],
                                               times[peak + 1])
        peak = int(np.argmax(rates))
    r0, r1, r2 = rates[peak - 1:peak + 2]
    return times[peak] + 0.5 * (times[1] - times[0]) * (r0 - r2) / (r0 - 2 * r1 + r2)


@pytest.mark.parametrize("T, P, phi", [(1000.0, 1e5, 1.0), (1200.0, 1e5, 1.0),
                                       (1100.0, 1e6, 1.0), (1500.0, 3e5, 0.5),
                                       (2000.0, 5e4, 2.0)])
def test_ignition_delay_within_1_percent_of_canteras_reactor(gas, T, P, phi):
    """Issue's bound 1 % (measured within 1e-6: the same equations and thermo, both
    integrations far tighter than the bound)."""
    delay = kin.ignition_delay(T, P, phi)
    assert delay == pytest.approx(_cantera_delay(gas, T, P, phi), rel=1e-2)


@pytest.mark.parametrize("T, P, phi", [(1200.0, 1e5, 1.0), (1500.0, 1e6, 0.5),
                                       (1800.0, 3e4, 2.0)])
def test_long_time_state_is_the_projects_equilibrium(T, P, phi):
    """After 1 s (thousands of recombination times) the reactor's T and mole fractions
    equal equilibrium_hp of the same species, elements and enthalpy to 1e-6 relative
    (measured 3e-10: detailed balance with the same g0; what is left is CVODES' tolerance)."""
    x = kin.hydrogen_air(phi)
    moles = dict(zip(MECHANISM.species, kin._initial_moles(MECHANISM, x)))
    elements = {e: sum(SPECIES[s].atoms(e) * n for s, n in moles.items()) for e in "HON"}
    equilibrium = equilibrium_hp(mixture_enthalpy(moles, T), P, elements,
                                 species=MECHANISM.species)
    temperature, fractions = kin.constant_pressure_reactor(T, P, x, 1.0)
    assert temperature == pytest.approx(equilibrium.temperature, rel=1e-6)
    expected = [equilibrium.mole_fractions[s] for s in MECHANISM.species]
    np.testing.assert_allclose(fractions, expected, rtol=1e-6, atol=0)


def test_reactor_conserves_elements_and_enthalpy():
    """Mid-ignition (1200 K, 1 bar, phi 1, 50 us) the elements per kg and the enthalpy
    stay those of the start to 1e-9 relative (CVODES' 1e-10 tolerance)."""
    x = kin.hydrogen_air(1.0)
    start = dict(zip(MECHANISM.species, kin._initial_moles(MECHANISM, x)))
    T, fractions = kin.constant_pressure_reactor(1200.0, 1e5, x, 5e-5)
    mass = sum(f * SPECIES[s].molar_mass for s, f in zip(MECHANISM.species, fractions))
    end = {s: f / mass for s, f in zip(MECHANISM.species, fractions)}
    assert T > 1300.0  # igniting
    for e in "HON":
        held = [sum(SPECIES[s].atoms(e) * n for s, n in m.items()) for m in (start, end)]
        assert held[1] == pytest.approx(held[0], rel=1e-9)
    assert mixture_enthalpy(end, T) == pytest.approx(mixture_enthalpy(start, 1200.0),
                                                     abs=1e-9 * 2e6)


def test_reactor_derivatives_through_cvodes_equal_central_differences():
    """d(T, x_H2O)/d(T0, P) after 45 us at 1200 K, 1 bar (during ignition, where the state
    is most sensitive) from CVODES' sensitivities against central differences (steps
    1e-3 K and 1 Pa): within 1e-4 relative, the differences' accuracy with a 1e-10
    integration tolerance (measured 2e-6)."""
    x = kin.hydrogen_air(1.0)
    t0, p0 = ca.MX.sym("T0"), ca.MX.sym("P")
    T, fractions = kin.constant_pressure_reactor(t0, p0, x, 4.5e-5)
    outputs = ca.vertcat(T, fractions[MECHANISM.index("H2O")])
    jac = ca.Function("jacobian", [t0, p0], [ca.jacobian(outputs, ca.vertcat(t0, p0))])
    J = np.array(jac(1200.0, 1e5))

    def value(a, b):
        T, xs = kin.constant_pressure_reactor(a, b, x, 4.5e-5)
        return np.array([T, xs[MECHANISM.index("H2O")]])

    fd = np.column_stack([(value(1200.0 + 1e-3, 1e5) - value(1200.0 - 1e-3, 1e5)) / 2e-3,
                          (value(1200.0, 1e5 + 1.0) - value(1200.0, 1e5 - 1.0)) / 2.0])
    np.testing.assert_allclose(J, fd, rtol=1e-4)


def test_bad_input_raises_the_projects_errors(tmp_path):
    x = kin.hydrogen_air(1.0)
    with pytest.raises(InputError, match="temperature"):
        kin.production_rates(7000.0, 1e5, x)
    with pytest.raises(InputError, match="pressure"):
        kin.production_rates(1500.0, -1.0, x)
    with pytest.raises(InputError, match="mole_fractions"):
        kin.production_rates(1500.0, 1e5, x[:-1])
    with pytest.raises(InputError, match="mole_fractions"):
        kin.production_rates(1500.0, 1e5, {"AR": 1.0})
    with pytest.raises(InputError, match="equivalence_ratio"):
        kin.ignition_delay(1200.0, 1e5, 0.0)
    with pytest.raises(TypeError):
        kin.ignition_delay(ca.MX.sym("T"), 1e5, 1.0)
    with pytest.raises(ModelLimitError, match="no ignition"):
        kin.ignition_delay(600.0, 1e4, 1.0)
    with pytest.raises(InputError, match="mechanism"):
        kin.load_mechanism(str(tmp_path / "missing.yaml"))
