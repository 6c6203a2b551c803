"""The two-shock inlet (section 4.2) against table 4.3 and closed-form theory."""

import math

import casadi as ca
import numpy as np
import pytest

from conftest import printed_tolerance
from mhdscram import gasdynamics as gd
from mhdscram.atmosphere import flight_condition
from mhdscram.components.inlet import inlet, oblique_shock
from mhdscram.errors import ModelLimitError
from mhdscram.geometry import Geometry
from mhdscram.state import FlowState
from mhdscram.thermo import PerfectGas, ThermoOptions, air

COLUMNS = ("beta1", "M1", "P1", "T1", "rho1", "beta2", "M2", "P2", "T2", "rho2")
# Table 4.3 as printed (angles in degrees).
COMPLETE = {
    8: "17.464 5.424 14957 440.00 0.1180 19.885 4.237 58625 660.26 0.3081",
    12: "15.658 6.983 12398 660.90 0.0651 17.594 5.344 64613 1063.80 0.2108",
    15: "14.996 7.896 11560 857.76 0.0468 16.826 5.903 70171 1453.50 0.1675",
}
PERFECT_MODELLED = {
    8: "17.599 5.341 15058 450.29 0.1160 20.607 4.007 59561 716.93 0.2883",
    12: "15.981 6.617 12634 717.60 0.0611 18.793 4.705 64876 1289.90 0.1745",
    15: "15.463 7.201 11901 988.71 0.0418 18.219 4.988 68392 1881.10 0.1262",
}
PERFECT_STANDARD = {
    8: "17.600 5.340 15062 450.31 0.1161 20.607 4.007 59573 716.93 0.2885",
    12: "15.981 6.617 12633 717.61 0.0609 18.793 4.705 64870 1289.87 0.1740",
    15: "15.463 7.201 11897 988.71 0.0416 18.219 4.988 68370 1881.10 0.1256",
}
PRINTED_RHO0 = {8: 0.0359, 12: 0.0148, 15: 0.0091}


def _columns(result):
    s1, s2 = result.shock1, result.exit
    return dict(beta1=result.beta1_deg, M1=s1.mach, P1=s1.pressure, T1=s1.temperature,
                rho1=s1.density, beta2=result.beta2_deg, M2=s2.mach, P2=s2.pressure,
                T2=s2.temperature, rho2=s2.density)


def _check_row(values, printed_row):
    for name, printed in zip(COLUMNS, printed_row.split()):
        if name.startswith("beta"):
            assert values[name] == pytest.approx(float(printed), abs=0.01), name
        else:
            tol = printed_tolerance(printed, 1e-3)
            assert values[name] == pytest.approx(float(printed), rel=tol), name


@pytest.mark.parametrize("mach", [8, 12, 15])
def test_table_4_3_variable_cp_rows(mach):
    _check_row(_columns(inlet(flight_condition(mach))), COMPLETE[mach])


@pytest.mark.parametrize("mach", [8, 12, 15])
def test_table_4_3_calorically_perfect_model_rows(mach):
    gas = PerfectGas(air().R, 1.4)
    _check_row(_columns(inlet(flight_condition(mach, gas))), PERFECT_MODELLED[mach])


def _closed_form_columns(mach, rho0):
    """Eqs. 4.7.1.1-4.7.1.7 for both shocks; gamma = 1.4."""
    fc = flight_condition(mach, PerfectGas(air().R, 1.4))
    theta = math.radians(12.0)
    out, M, P, T, rho = {}, mach, fc.pressure, fc.temperature, rho0
    for k in (1, 2):
        beta = gd.oblique_shock_angle(M, theta, 1.4)
        mn = M * math.sin(beta)
        M = gd.oblique_shock_mach(M, beta, theta, 1.4)
        P *= gd.normal_shock_pressure_ratio(mn, 1.4)
        T *= gd.normal_shock_temperature_ratio(mn, 1.4)
        rho *= gd.normal_shock_density_ratio(mn, 1.4)
        out.update({f"beta{k}": math.degrees(beta), f"M{k}": M, f"P{k}": P, f"T{k}": T,
                    f"rho{k}": rho})
    return out


@pytest.mark.parametrize("mach", [8, 12, 15])
def test_table_4_3_standard_rows_are_the_closed_form_relations(mach):
    """The thesis' 'standard' densities start from its rounded rho0 (0.0148 at M12)."""
    _check_row(_closed_form_columns(mach, PRINTED_RHO0[mach]), PERFECT_STANDARD[mach])


@pytest.mark.parametrize("mach", [5.0, 8.0, 12.0, 15.0, 20.0])
def test_perfect_gas_model_equals_closed_form_theory(mach):
    """The rootfinder with constant Cp must be the textbook oblique shock exactly."""
    fc = flight_condition(mach, PerfectGas(air().R, 1.4))
    model = _columns(inlet(fc))
    theory = _closed_form_columns(mach, fc.density)
    for name in COLUMNS:
        assert model[name] == pytest.approx(theory[name], rel=1e-9), name


@pytest.mark.parametrize("options", [ThermoOptions(), ThermoOptions("thermally_perfect"),
                                     ThermoOptions(cp_switch="smooth")])
@pytest.mark.parametrize("mach", [7.0, 10.0, 16.0])
def test_shocks_conserve_mass_momentum_and_energy(options, mach):
    gas = air(options)
    up = FlowState(*(lambda f: (f.pressure, f.temperature, f.velocity))(
        flight_condition(mach, gas)), gas)
    theta = math.radians(12.0)
    down, beta = oblique_shock(up, theta)
    un1 = up.velocity * math.sin(beta)
    un2 = down.velocity * math.sin(beta - theta)
    ut1, ut2 = up.velocity * math.cos(beta), down.velocity * math.cos(beta - theta)
    assert up.density * un1 == pytest.approx(down.density * un2, rel=1e-12)
    assert up.pressure + up.density * un1**2 == pytest.approx(
        down.pressure + down.density * un2**2, rel=1e-12)
    assert gas.h(up.temperature) + un1**2 / 2 == pytest.approx(
        gas.h(down.temperature) + un2**2 / 2, rel=1e-12)
    assert ut1 == pytest.approx(ut2, rel=1e-12)
    assert beta < gd.oblique_shock_angle(up.mach, theta, up.gamma, weak=False)  # weak branch


@pytest.mark.parametrize("mach", [8.0, 12.0, 16.0])
def test_mass_flow_capture_and_inlet_force(mach):
    r = inlet(flight_condition(mach))
    geo = Geometry()
    # eq. 4.2.12 equals the mass flow through the inlet exit (shock-on-lip geometry)
    assert r.mass_flow == pytest.approx(r.exit.density * r.exit.velocity * r.cowl_height,
                                        rel=1e-12)
    assert r.capture_area == pytest.approx((geo.inlet_height + r.cowl_height) * geo.width)
    # momentum: the axial force of eq. 4.2.13 is the ramp pressure on its frontal area
    assert r.force == pytest.approx(-r.shock1.pressure * geo.inlet_height * geo.width, rel=1e-10)


def test_inlet_exit_heights_of_thesis_reading():
    """thesis-reading.md: inlet-exit heights 0.14673, 0.08251, 0.06237 m at M 8, 12, 15."""
    for mach, height in [(8, 0.14673), (12, 0.08251), (15, 0.06237)]:
        assert inlet(flight_condition(mach)).cowl_height == pytest.approx(height, rel=2e-4)


@pytest.mark.parametrize("mach, dT", [(8, 40.0), (16, 220.0)])
def test_thesis_enthalpy_underpredicts_inlet_exit_temperature(mach, dT):
    """thesis-reading.md: h = Cp T is ~40 K too cold at M8 and ~220 K at M16."""
    thesis = inlet(flight_condition(mach)).exit.temperature
    perfect = inlet(flight_condition(mach, air(ThermoOptions("thermally_perfect")))).exit.temperature
    assert perfect - thesis == pytest.approx(dT, rel=0.1)


def test_derivative_through_the_rootfinders_matches_finite_differences():
    M = ca.MX.sym("M0")
    r = inlet(flight_condition(M))
    outputs = ca.vertcat(r.exit.pressure, r.exit.temperature, r.exit.velocity, r.cowl_height,
                         r.mass_flow, r.force)
    f = ca.Function("inlet", [M], [outputs])
    jac = ca.Function("dinlet", [M], [ca.jacobian(outputs, M)])
    m0, h = 9.3, 1e-4
    analytic = np.array(jac(m0)).ravel()
    numeric = (np.array(f(m0 + h)) - np.array(f(m0 - h))).ravel() / (2 * h)
    assert np.allclose(analytic, numeric, rtol=1e-5, atol=0)
    assert float(f(m0)[0]) == pytest.approx(inlet(flight_condition(m0)).exit.pressure, rel=1e-12)


def test_array_input_solves_each_element():
    machs = np.array([8.0, 12.0, 15.0])
    r = inlet(flight_condition(machs))
    for i, m in enumerate(machs):
        assert r.exit.temperature[i] == pytest.approx(
            inlet(flight_condition(float(m))).exit.temperature, rel=1e-12)


def test_detached_shock_is_a_model_limit():
    with pytest.raises(ModelLimitError, match="detaches"):
        inlet(flight_condition(1.6))
