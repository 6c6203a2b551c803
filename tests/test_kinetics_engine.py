"""chemistry="finite_rate" in the engine: the burn law mixes the fuel in, the kinetics of
Burke et al. (2012) reacts it, marched by CVODES through combustor, generator and nozzle
(docs/model-notes.md, "Finite-rate chemistry in the marches")."""

import casadi as ca
import numpy as np
import pytest

from mhdscram import engine
from mhdscram.components.combustor import burn_rate
from mhdscram.config import EngineConfig
from mhdscram.gas.finite_rate import FiniteRateGas, FrozenGas
from mhdscram.registry import BASE_CASE

CONFIG = EngineConfig(chemistry="finite_rate", enthalpy="thermally_perfect")


@pytest.fixture(scope="module")
def path():
    return engine.flowpath(12.0, dict(BASE_CASE), CONFIG)


def _components(path):
    return {"combustor": path.combustor, "generator": path.generator,
            "nozzle_closed": path.nozzle.closed, "nozzle_open": path.nozzle.open}


def test_elements_are_conserved_to_1e_10(path):
    """H, O and N per kg (the reacting rows and the unmixed fuel) at every station of every
    component equal the injection's to 1e-10 relative (measured 3e-15: a linear invariant,
    which CVODES' BDF steps keep to round-off)."""
    start = {e: float(np.asarray(v)[0])
             for e, v in path.combustor.profile_states().gas.elements().items()}
    for name, duct in _components(path).items():
        held = duct.profile_states().gas.elements()
        for e in "HON":
            np.testing.assert_allclose(held[e], start[e], rtol=1e-10, atol=0, err_msg=name)


def test_energy_balance_holds_to_the_integration_accuracy(path):
    """h + u^2/2 changes by the wall and electromagnetic heat only (formation enthalpies in
    h): constant to 1e-7 of h (measured 1.2e-8 with CVODES' 1e-8 relative tolerance)."""
    for name, duct in _components(path).items():
        state = duct.profile_states()
        h = state.gas.h(state.temperature)
        energy = h + 0.5 * state.velocity**2 - duct.row("wall_heat") - duct.row("em_heat")
        assert np.max(np.abs(energy - energy[0])) < 1e-7 * np.max(np.abs(h)), name


def test_the_mixture_ignites_in_the_generator_at_m12(path):
    """At the thesis' M12 base case the fuel mixes in the 0.5 m combustor (0.15 ms) but
    does not ignite there (959 -> 1135 K, the ignition delay at 1100 K and 0.6 bar is
    about a millisecond); it ignites in the generator (2815 K at its exit): the reading
    model-notes pins. The fuel still unmixed at the combustor exit is the burn law's."""
    assert isinstance(path.generator.outflow.gas, FiniteRateGas)
    assert 1100.0 < path.combustor.outflow.temperature < 1200.0
    assert 2750.0 < path.generator.outflow.temperature < 2900.0
    rate = burn_rate(CONFIG, path.inlet.exit.velocity)
    unmixed = 1e3 * path.mixer.fuel_moles * np.exp(-rate * BASE_CASE["combustor_length"])
    assert path.combustor.outflow.gas.inert == pytest.approx(unmixed, rel=1e-8)  # burn law


def test_outputs_do_not_depend_on_the_station_count(path):
    """CVODES chooses its own steps: a quarter of the output stations moves the generator's
    exit temperature and electromagnetic heat by less than 1e-6 (its tolerance's scale)."""
    config = CONFIG.with_steps(0.25)
    *_, gen, _ = engine.hot_section(path.inlet.exit, path.inlet.mass_flow, dict(BASE_CASE),
                                    path.fuel_temperature, config)
    assert gen.outflow.temperature == pytest.approx(path.generator.outflow.temperature,
                                                    rel=1e-6)
    assert gen.integral("em_heat") == pytest.approx(path.generator.integral("em_heat"),
                                                    rel=1e-6)


def test_engine_function_derivatives_equal_central_differences():
    """d(total Isp, electric power)/dB of the engine function (CVODES' forward sensitivities
    through the three marches and the thermal balance's implicit function) against central
    differences of the same function. The step is 1e-2 relative: the outputs carry the
    integration's noise (3e-4 s of Isp, a thrust less a drag), which spoils smaller steps
    (1e-4: 47.44 s/T, 1e-3: 47.42, 1e-2: 47.731, 3e-2: 47.729, AD 47.737); within 1e-3."""
    f = engine.engine_function(12.0, CONFIG)
    inputs = {k: ca.MX.sym(k) for k in f.name_in()}
    out = f(**inputs)
    y = ca.vertcat(out["total_isp"], out["electric_power"])
    jac = ca.Function("jacobian", list(inputs.values()),
                      [y, ca.jacobian(y, inputs["magnetic_field"])], list(inputs), ["y", "J"])
    base = {k: BASE_CASE[k] for k in f.name_in()}
    derivative = np.array(jac(**base)["J"]).ravel()
    h = 1e-2 * base["magnetic_field"]
    values = [np.array([float(f(**{**base, "magnetic_field": base["magnetic_field"] + s * h})[k])
                        for k in ("total_isp", "electric_power")]) for s in (1, -1)]
    np.testing.assert_allclose(derivative, (values[0] - values[1]) / (2 * h), rtol=1e-3)


def test_finite_rate_needs_the_thermally_perfect_enthalpy():
    with pytest.raises(ValueError, match="chemistry='finite_rate' needs"):
        EngineConfig(chemistry="finite_rate")


FROZEN_AFTER = {at: EngineConfig(chemistry="frozen_after", freeze_at=at,
                                 enthalpy="thermally_perfect", jit=False)
                for at in ("combustor_exit", "generator_exit")}
EQUILIBRIUM = EngineConfig(chemistry="equilibrium", enthalpy="thermally_perfect", jit=False)


@pytest.fixture(scope="module")
def frozen_paths():
    return {at: engine.flowpath(12.0, dict(BASE_CASE), config)
            for at, config in FROZEN_AFTER.items()}


def test_frozen_after_carries_the_stations_equilibrium_unchanged(frozen_paths):
    """Frozen at the combustor exit, the generator and the nozzle carry exactly the
    equilibrium species of the combustor's exit state (the rows do not move: zero rates);
    elements are those of the injection."""
    path = frozen_paths["combustor_exit"]
    equilibrium = EQUILIBRIUM.chemistry  # the same combustor march
    frozen = path.combustor.outflow.gas
    assert isinstance(frozen, FrozenGas) and equilibrium.equilibrium
    for duct in (path.generator, path.nozzle.closed, path.nozzle.open):
        state = duct.profile_states()
        for n, rows in zip(frozen.marched, state.gas.marched):
            np.testing.assert_array_equal(rows, n)
    burned = path.combustor.profile_states().gas.elements()
    for e, value in path.nozzle.outflow.gas.elements().items():
        assert value == pytest.approx(float(np.atleast_1d(burned[e])[-1]), rel=1e-12)


@pytest.fixture(scope="module")
def equilibrium_path():
    return engine.flowpath(12.0, dict(BASE_CASE), EQUILIBRIUM)


def test_frozen_after_the_generator_is_equilibrium_up_to_it(frozen_paths, equilibrium_path):
    """Frozen at the generator exit (the nozzle's throat), combustor and generator are the
    equilibrium model's: the same delivered power to round-off; only the nozzle differs
    (its Isp below equilibrium's: no recombination heat)."""
    path = frozen_paths["generator_exit"]
    reference = equilibrium_path
    assert path.fuel_temperature == pytest.approx(reference.fuel_temperature, rel=1e-9)
    assert path.generator.integral("em_heat") == pytest.approx(
        reference.generator.integral("em_heat"), rel=1e-9)
    isp = engine.outputs(path, FROZEN_AFTER["generator_exit"])["total_isp"]
    assert isp < engine.outputs(reference, EQUILIBRIUM)["total_isp"]


def test_freeze_at_is_checked():
    with pytest.raises(ValueError, match="freeze_at must be one of"):
        EngineConfig(chemistry="frozen_after", freeze_at="nozzle_exit",
                     enthalpy="thermally_perfect")
    with pytest.raises(ValueError, match="freeze_at is the freezing station"):
        EngineConfig(chemistry="equilibrium", freeze_at="combustor_exit",
                     enthalpy="thermally_perfect")


def test_the_m12_bracket(path, frozen_paths, equilibrium_path):
    """M12 base case: finite-rate total Isp lies between frozen-after (at the generator
    entry) and equilibrium (880.0 < 898.8 < 1036.5 s); its delivered power does not
    (3.589 MW below 3.718 and 3.782): unignited, the combustor heats its walls less, the
    thermal balance injects the fuel colder and denser, and the mixed duct, the generator's
    channel, is 6 % smaller (0.1261 against 0.1344 m^2; the power goes with the channel
    area times u^2, model-notes)."""
    def figures(p, config):
        out = engine.outputs(p, config)
        return float(out["total_isp"]), float(out["electric_power"])

    frozen_isp, frozen_power = figures(frozen_paths["combustor_exit"],
                                       FROZEN_AFTER["combustor_exit"])
    finite_isp, finite_power = figures(path, CONFIG)
    equilibrium_isp, equilibrium_power = figures(equilibrium_path, EQUILIBRIUM)
    assert frozen_isp < finite_isp < equilibrium_isp
    assert finite_power < frozen_power < equilibrium_power


def test_finite_rate_with_the_seeded_plasma():
    """The seeded plasma takes its TP equilibrium from the finite-rate gas' elements (1 % K,
    M12): the balance converges and the generator delivers power (0.28 MW, against
    1.07 MW frozen after the combustor: the first 0.17 m of the channel carry unignited,
    cold gas whose seed hardly ionises)."""
    design = {**BASE_CASE, "seed_mass_fraction": 0.01}
    config = EngineConfig(chemistry="finite_rate", enthalpy="thermally_perfect",
                          conductivity_model="seeded", jit=False)
    out = engine.outputs(engine.flowpath(12.0, design, config), config)
    assert abs(float(out["balance_residual"])) < 1e-6
    assert 0.1e6 < float(out["electric_power"]) < 1.0e6
