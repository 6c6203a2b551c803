"""EngineResult.generator_profiles (issue 17 item 5): the generator's rows an MHD engineer
reads, from the march's own models, at the thesis' M8 base case with a Hall parameter."""

import numpy as np
import pytest

import mhdscram as ms
from mhdscram.components.models import ConstantConductivity
from mhdscram.config import EngineConfig
from mhdscram.engine import GENERATOR_PROFILES


@pytest.fixture(scope="module")
def result():
    config = EngineConfig(electrodes="continuous_faraday",
                          conductivity_model=ConstantConductivity(2.0))
    return ms.evaluate(8.0, config=config)


def test_rows_are_the_stations_and_their_electrodynamics(result):
    """One value per generator station for every key; E_y h is the load voltage u B h /
    eta; J_x A = -beta J_y A; the delivered power density integrated over the channel
    (trapezoid over the 201 stations, width 1 m) is electric_power within 1e-4."""
    p = result.generator_profiles
    assert set(p) == set(GENERATOR_PROFILES)
    n = result.options["steps"]["generator"] + 1
    assert all(np.shape(v) == (n,) for v in p.values())
    assert p["x"][0] == 0.0 and p["x"][-1] == pytest.approx(result.generator_length)
    b, eta = result.magnetic_field, result.load_factor
    speed = p["e_y"] * eta / b
    np.testing.assert_allclose(p["faraday_voltage"], speed * b * p["channel_height"] / eta,
                               rtol=1e-12)
    np.testing.assert_allclose(p["hall_current"],
                               -p["hall_parameter"] * p["j_y"] * p["channel_height"],
                               rtol=1e-12)
    assert np.all(p["electrode_drop"] == 0.0) and np.all(p["conductivity"] == 100.0)
    density = p["power_density"] * p["channel_height"]
    power = np.sum(0.5 * (density[1:] + density[:-1]) * np.diff(p["x"]))
    assert power == pytest.approx(result.electric_power, rel=1e-4)


def test_to_dict_carries_them(result):
    data = result.to_dict()["generator_profiles"]
    assert set(data) == set(GENERATOR_PROFILES)
    assert data["j_y"] == [float(v) for v in result.generator_profiles["j_y"]]


def test_interelectrode_voltage_is_the_hall_field_times_the_pitch(result):
    """Segmented electrodes 2 cm apart with beta = 1: max_interelectrode_voltage is
    max(-E_x) x 0.02 m (rel 1e-12); without a pitch it is None (no default)."""
    config = EngineConfig(conductivity_model=ConstantConductivity(2.0), electrode_pitch=0.02)
    segmented = ms.evaluate(8.0, config=config)
    assert segmented.max_hall_field > 0.0
    assert segmented.max_interelectrode_voltage == pytest.approx(
        0.02 * segmented.max_hall_field, rel=1e-12)
    assert result.max_interelectrode_voltage is None
    with pytest.raises(ValueError, match="electrode_pitch"):
        EngineConfig(electrode_pitch=0.0)


def test_engine_carries_the_section_voltages_and_drops():
    """In the whole engine (thermal balance around the section rootfinder), two continuous
    pairs with a 20 V sheath: E_y h takes two values along the generator (rel 1e-12 within
    each), the drop is 20 V wherever current flows, and the power is below the ideal
    local channel's."""
    config = EngineConfig(electrodes="continuous_faraday",
                          conductivity_model=ConstantConductivity(2.0), electrode_sections=2,
                          electrode_losses="sheath", electrode_sheath_drop=20.0)
    lossy = ms.evaluate(8.0, config=config, generator_angle_deg=2.0)
    ideal = ms.evaluate(8.0, config=EngineConfig(electrodes="continuous_faraday",
                                                 conductivity_model=ConstantConductivity(2.0)),
                        generator_angle_deg=2.0)
    p = lossy.generator_profiles
    first, second = p["faraday_voltage"][:100], p["faraday_voltage"][100:]
    np.testing.assert_allclose(first, first[0], rtol=1e-12)
    np.testing.assert_allclose(second, second[0], rtol=1e-12)
    assert second[0] > first[0] > 0
    np.testing.assert_allclose(p["electrode_drop"], 20.0, rtol=1e-12)
    assert 0 < lossy.electric_power < ideal.electric_power


def test_electrodes_is_an_evaluation_sweep_axis(tmp_path):
    """A sweep over the wiring: one row per wiring, each evaluated with it (continuous with
    beta = 0 is the segmented channel); a bad wiring is a validation issue naming it."""
    from mhdscram.design.problem import ProblemError
    from mhdscram.studies.sweep import Sweep, run_sweep
    rows = run_sweep(Sweep("wirings", "evaluate", {"mach": 8},
                           {"electrodes": ["segmented_faraday", "hall"]}),
                     tmp_path, progress=False).rows
    assert [r["electrodes"] for r in rows] == ["segmented_faraday", "hall"]
    assert rows[0]["electric_power"] > 0 and rows[1]["electric_power"] == 0.0  # beta = 0
    with pytest.raises(ProblemError, match="parameters.electrodes"):
        Sweep("bad", "evaluate", {"mach": 8}, {"electrodes": ["diagonal"]})
