"""One voltage per electrode pair, one current per Hall load (issue 17 item 2).

The generator is marched alone from a hand-made entry like the seeded M10 design's, with a
test conductivity model (tests/test_channel_losses.py). Each check is independent of the
solver: the section voltages against the trapezoid mean of u B h computed here from the
marched states, the Hall currents against the open-circuit voltage computed here station by
station, the first law, a uniform channel's closed forms and central differences.
"""

import math

import casadi as ca
import numpy as np
import pytest

from mhdscram.components.generator import GeneratorEffects, generator, station_state
from mhdscram.components.sections import step_sections
from mhdscram.config import EngineConfig
from mhdscram.flow.state import FlowState

from test_channel_losses import ArrheniusConductivity, _entry
from conftest import assert_jacobian_matches_central_differences

B, ETA, THETA, LENGTH, UPSTREAM = 0.86, 1.353, math.radians(10.0), 2.0, 0.5
LOSSES = {"none": {}, "sheath": dict(electrode_sheath_drop=20.0),
          "boundary_layer": dict(electrode_sheath_drop=20.0)}


def _config(wiring, sections, loss="none", **kw):
    return EngineConfig(electrodes=wiring, conductivity_model=ArrheniusConductivity(),
                        electrode_sections=sections, electrode_losses=loss,
                        jit=False, **LOSSES[loss], **kw)


def _march(config, entry=None, **design):
    entry = _entry() if entry is None else entry
    design = dict(dict(magnetic_field=B, load_factor=ETA, angle=THETA), **design)
    return generator(entry, mass_flow=entry.density * entry.velocity * entry.area,
                     conductivity=8.0, length=LENGTH, upstream_length=UPSTREAM, config=config,
                     **design)


def _stations(g, config, section_value=None):
    """The electrode state at every marched station (the engine's profile rows)."""
    s = g.profile_states()
    return station_state(config, s.gas, velocity=s.velocity, temperature=s.temperature,
                         pressure=s.pressure, area=s.area, run_length=UPSTREAM + g.row("x"),
                         conductivity=8.0, magnetic_field=B, load_factor=ETA,
                         section_value=g.section_values if section_value is None
                         else section_value)[2]


def _section_integrals(g, row, sections):
    """Trapezoid integral of a station row over each section's steps, and the section
    lengths."""
    steps = g.states.shape[1] - 1
    x = np.asarray(g.row("x"))
    pieces = 0.5 * (row[1:] + row[:-1]) * np.diff(x)
    select = step_sections(steps, sections)
    return select @ pieces, select @ np.diff(x)


@pytest.mark.parametrize("loss", LOSSES)
@pytest.mark.parametrize("sections", (1, 3))
def test_continuous_sections_hold_one_voltage_each(sections, loss):
    """E_y h is one V_k at every station of section k, and V_k = mean(u B h) / eta over the
    section (rel 1e-9, the means computed here from the marched u and A)."""
    config = _config("continuous_faraday", sections, loss)
    g = _march(config)
    s = _stations(g, config)
    height = np.asarray(g.row("area")) / config.geometry.width
    voltage = s.e_y * height
    steps = g.states.shape[1] - 1
    owner = step_sections(steps, sections).argmax(axis=0)
    emf, widths = _section_integrals(g, np.asarray(g.row("velocity")) * B * height, sections)
    for k in range(sections):
        at = voltage[:-1][owner == k]
        np.testing.assert_allclose(at, at[0], rtol=1e-12)
        assert at[0] == pytest.approx(emf[k] / widths[k] / ETA, rel=1e-9)


@pytest.mark.parametrize("loss", LOSSES)
@pytest.mark.parametrize("sections", (1, 2))
def test_hall_sections_carry_one_current_each(sections, loss):
    """J_x h_core w is one current at every station of a Hall section, and its Hall voltage
    (trapezoid of -E_x) is the open circuit's (the same flow, no axial current) over eta
    (rel 1e-9)."""
    config = _config("hall", sections, loss)
    g = _march(config)
    s = _stations(g, config)
    current = s.j_x * s.core_fraction * np.asarray(g.row("area"))
    steps = g.states.shape[1] - 1
    owner = step_sections(steps, sections).argmax(axis=0)
    for k in range(sections):
        at = current[:-1][owner == k]
        np.testing.assert_allclose(at, at[0], rtol=1e-9)
    open_circuit = _stations(g, config, section_value=0.0)
    # the loaded field at a section's end station is the section's own current's
    ends = [_stations(g, config, section_value=float(g.section_values[np.argmax(owner == k)]))
            for k in range(sections)]
    for k in range(sections):
        loaded, _ = _section_integrals(g, -ends[k].e_x, sections)
        unloaded, _ = _section_integrals(g, -open_circuit.e_x, sections)
        assert loaded[k] == pytest.approx(unloaded[k] / ETA, rel=1e-9)


@pytest.mark.parametrize("loss", LOSSES)
@pytest.mark.parametrize("wiring", ("continuous_faraday", "hall"))
def test_first_law_with_sections(wiring, loss):
    """mdot (h_t,in - h_t,out) = delivered + wall heat (rel 1e-9) with one load per section,
    every Joule term in the gas; Lorentz work > delivered > 0."""
    g = _march(_config(wiring, 2, loss))

    def total_enthalpy(s):
        return s.gas.h(s.temperature) + 0.5 * s.velocity**2
    electric = -g.integral("em_heat")
    assert total_enthalpy(g.inflow) - total_enthalpy(g.outflow) == pytest.approx(
        electric - g.integral("wall_heat"), rel=1e-9)
    assert -g.integral("em_work") > electric > 0


def test_one_pair_costs_more_lorentz_work_per_delivered_watt():
    """One continuous pair over a channel whose u B h grows: Lorentz work over delivered
    power is above eta (the local reading's ratio), falling towards it with more pairs."""
    ratios = []
    for sections in (1, 4, None):
        g = _march(_config("continuous_faraday", sections))
        ratios.append(g.integral("em_work") / g.integral("em_heat"))
    assert ratios[0] > ratios[1] > ratios[2]
    assert ratios[2] == pytest.approx(ETA, rel=1e-9)


@pytest.mark.parametrize("loss", ("none", "boundary_layer"))
@pytest.mark.parametrize("wiring", ("continuous_faraday", "hall"))
def test_uniform_channel_is_the_local_closed_form(wiring, loss):
    """A uniform channel (no electromagnetic, wall or area effects: u, sigma, B, h fixed;
    a given 1 cm layer): one section's state is the local wiring's closed form at every
    station (rel 1e-12), e.g. J_y = -sigma/(1 + beta^2) (u B - (V + V_d)/h) with a sheath."""
    off = GeneratorEffects(False, False, False, False, False)
    kw = dict(electrode_boundary_layer_thickness=0.01) if loss == "boundary_layer" else {}
    config = _config(wiring, 1, loss, **kw)
    entry = _entry()
    g = generator(entry, mass_flow=entry.density * entry.velocity * entry.area,
                  magnetic_field=B, load_factor=ETA, conductivity=8.0, length=LENGTH,
                  upstream_length=UPSTREAM, config=config, effects=off)
    local = _stations(g, _config(wiring, None, loss, **kw), section_value=None)
    sectioned = _stations(g, config)
    for name in ("j_x", "j_y", "e_x", "e_y", "delivered_power"):
        np.testing.assert_allclose(getattr(sectioned, name), getattr(local, name) + 0 * g.row("x"),
                                   rtol=1e-12, atol=1e-9)


@pytest.mark.parametrize("wiring", ("continuous_faraday", "hall"))
def test_section_derivatives_match_central_differences(wiring):
    """AD through the section rootfinder (and the layer quadrature) of the marched integrals
    in B, eta, theta_M against central differences (rel 1e-5)."""
    config = _config(wiring, 2, "boundary_layer")
    x = ca.MX.sym("x", 3)
    g = _march(config, magnetic_field=x[0], load_factor=x[1], angle=x[2])
    y = ca.vertcat(*[g.integral(name) for name in ("em_heat", "em_work", "wall_heat")])
    value, jac = ca.Function("v", [x], [y]), ca.Function("j", [x], [ca.jacobian(y, x)])
    assert_jacobian_matches_central_differences(value, jac, np.array([B, ETA, THETA]))


def test_sections_need_a_loaded_wiring_and_enough_steps():
    with pytest.raises(ValueError, match="electrode_sections"):
        EngineConfig(electrode_sections=2)  # segmented
    with pytest.raises(ValueError, match="electrode_sections"):
        EngineConfig(electrodes="hall", electrode_sections=0)
    with pytest.raises(ValueError, match="electrode_sections"):
        step_sections(4, 5)
