"""The numerics layer: dispatch, smooth kinks, Newton, implicit solves."""

import math

import casadi as ca
import numpy as np
import pytest

from mhdscram import numerics as nx


@pytest.mark.parametrize("fn", [nx.sqrt, nx.exp, nx.log, nx.sin, nx.cos, nx.tan,
                                nx.arctan, nx.tanh, nx.fabs, nx.cot])
def test_elementary_functions_agree_on_floats_arrays_and_symbols(fn):
    x = 0.7
    sym = ca.SX.sym("x")
    f = ca.Function("f", [sym], [fn(sym)])
    assert float(f(x)) == pytest.approx(fn(x), rel=1e-14)
    assert np.allclose(fn(np.array([x, 0.3])), [fn(x), fn(0.3)], rtol=1e-14)


def test_where_is_exact_and_stays_symbolic():
    assert nx.where(2.0 > 1.0, 3.0, 4.0) == 3.0
    assert isinstance(nx.where(2.0 > 1.0, 3.0, 4.0), float)
    assert np.array_equal(nx.where(np.array([0.0, 2.0]) > 1.0, 1.0, -1.0), [-1.0, 1.0])
    x = ca.MX.sym("x")
    f = ca.Function("f", [x], [nx.where(x > 1.0, x**2, -x)])
    assert float(f(3.0)) == 9.0 and float(f(0.5)) == -0.5


def test_smooth_max_bounds_stated_in_the_docstring():
    s = 0.1
    assert nx.smooth_max(1.0, 1.0, s) == pytest.approx(1.0 + s / 2)
    for a, b in [(2.0, 1.0), (1.0, 3.0), (-5.0, -4.0)]:
        excess = nx.smooth_max(a, b, s) - max(a, b)
        assert 0.0 < excess < s**2 / (4 * abs(a - b))
        assert nx.smooth_min(a, b, s) == pytest.approx(-nx.smooth_max(-a, -b, s))


def test_blend_reaches_both_sides_and_is_half_at_the_switch():
    assert nx.blend(1000.0, 1000.0, 50.0, 2.0, 1.0) == pytest.approx(1.5)
    assert nx.blend(1500.0, 1000.0, 50.0, 2.0, 1.0) == pytest.approx(2.0, abs=1e-8)
    assert nx.blend(500.0, 1000.0, 50.0, 2.0, 1.0) == pytest.approx(1.0, abs=1e-8)


def test_newton_unrolled_reaches_machine_precision():
    root = nx.newton(lambda x: x**2 - 2.0, lambda x: 2.0 * x, 1.5, 5)
    assert root == pytest.approx(np.sqrt(2.0), rel=1e-15)


@pytest.mark.parametrize("symbol", [ca.SX, ca.MX])
def test_detach_keeps_the_value_to_2e_52_and_has_no_derivative(symbol):
    x = symbol.sym("x")
    f = ca.Function("f", [x], [nx.detach(x), ca.jacobian(x * nx.detach(x), x)])
    for value in [1.2345678901234567, -3.3333333333333, 1e5 + 0.123456789, 7e9 / 3, -1e-9,
                  1e-20, 0.0]:
        detached, slope = (float(v) for v in f(value))
        assert 0.0 <= value - detached < 2.0**-52 + 1e-30  # every bit above 2^-52 kept
        assert slope == detached  # d(x detach(x))/dx = detach(x): no derivative of detach
    huge = ca.Function("g", [x], [nx.detach(x)])
    assert [float(huge(v)) for v in (2.0**60, -1e300, math.inf)] == [2.0**60, -1e300, math.inf]
    assert math.isnan(float(huge(math.nan)))
    assert nx.detach(0.7) == 0.7  # floats pass unchanged


@pytest.mark.parametrize("symbol", [ca.SX, ca.MX])
def test_newton_derivative_is_the_implicit_functions_at_the_last_iterate(symbol):
    """x^3 = p from a guess: the unrolled iterations are detached, so AD gives
    dx/dp = -r_p / r_x = 1 / (3 x^2) at the root, from a slope it does not differentiate."""
    p = symbol.sym("p")
    x = nx.newton(lambda x: x**3 - p, lambda x: 3.0 * x**2, 1.0 + 0.1 * p, 6)
    f = ca.Function("f", [p], [x, ca.jacobian(x, p)])
    root, slope = (float(v) for v in f(8.0))
    assert root == pytest.approx(2.0, rel=1e-15)
    assert slope == pytest.approx(1.0 / 12.0, rel=1e-14)
    # three iterations are not converged: the derivative is the implicit one at the
    # third iterate x3, -r_p / r_x(x2) there, not the derivative of the unconverged map
    x3 = nx.newton(lambda x: x**3 - p, lambda x: 3.0 * x**2, 1.0 + 0.1 * p, 3)
    x2 = float(ca.Function("g", [p], [nx.newton(lambda x: x**3 - p, lambda x: 3.0 * x**2,
                                                1.0 + 0.1 * p, 2)])(8.0))
    assert float(ca.Function("h", [p], [ca.jacobian(x3, p)])(8.0)) == pytest.approx(
        1.0 / (3.0 * x2**2), rel=1e-14)


def _cube_root_solver():
    return nx.ImplicitSolver("cube_root", lambda x, p: x**3 - p, nx=1, np_=1)


def test_implicit_solver_on_floats_arrays_and_mx_with_derivatives():
    solve = _cube_root_solver()
    (x,) = solve([1.0], [8.0])
    assert x == pytest.approx(2.0, rel=1e-13)
    (xs,) = solve([np.ones(3)], [np.array([1.0, 8.0, 27.0])])
    assert np.allclose(xs, [1.0, 2.0, 3.0], rtol=1e-13)
    p = ca.MX.sym("p")
    (xm,) = solve([1.0], [p])
    dfun = ca.Function("d", [p], [ca.jacobian(xm, p)])
    # d(p^(1/3))/dp = 1 / (3 p^(2/3)) = 1/12 at p = 8
    assert float(dfun(8.0)) == pytest.approx(1.0 / 12.0, rel=1e-10)


def test_aitken_is_exact_for_a_linear_contraction_and_squares_the_error():
    def g(x):
        return 2.0 - 0.3 * x  # fixed point 2 / 1.3
    x0 = 10.0
    assert float(nx.aitken(x0, g(x0), g(g(x0)))) == pytest.approx(2.0 / 1.3, rel=1e-15)
    root = np.sqrt(2.0)

    def h(x):
        return x - 0.25 * (x**2 - 2.0)  # g' = -0.41 at the root, g'' = -0.5
    error = 0.1
    x0 = root + error
    extrapolated = float(nx.aitken(x0, h(x0), h(h(x0))))
    # Aitken: about g'' e^2 / (2 (1 - g')) = 1.8e-3 here; a plain pass only 0.41 e
    assert abs(extrapolated - root) < 0.2 * error**2
    assert float(nx.aitken(1.0, 1.0, 1.0)) == 1.0  # converged: no 0/0
    x = ca.SX.sym("x")
    assert float(ca.Function("a", [x], [nx.aitken(x, h(x), h(h(x)))])(x0)) == extrapolated


def test_implicit_solver_without_iterations_gives_the_implicit_derivative_at_the_start():
    solve = nx.ImplicitSolver("cube_root_at", lambda x, p: x**3 - p, nx=1, np_=1, max_iter=0)
    p = ca.MX.sym("p")
    start = ca.MX.sym("x0")
    (x,) = solve([start], [p])
    f = ca.Function("f", [start, p], [x, ca.jacobian(x, p), ca.jacobian(x, start)])
    value, dp, dstart = (float(v) for v in f(2.1, 8.0))
    assert value == 2.1  # the start is taken as the root
    assert dp == pytest.approx(1.0 / (3.0 * 2.1**2), rel=1e-14)  # -(dr/dx)^-1 dr/dp there
    assert dstart == 0.0


def test_implicit_solver_refuses_sx_with_a_clear_message():
    with pytest.raises(TypeError, match="MX"):
        _cube_root_solver()([1.0], [ca.SX.sym("p")])


def test_fails_only_decides_numbers():
    assert nx.fails(np.array([1.0, -1.0]) > 0.0)
    assert not nx.fails(np.array([1.0, 2.0]) > 0.0)
    assert not nx.fails(ca.MX.sym("x") > 0.0)
