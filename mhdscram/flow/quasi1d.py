"""Quasi-one-dimensional duct flow: the differential equations and their march.

Mass, momentum, energy and state (eqs. 4.3.6-4.3.10, 4.4.1-4.4.5,
4.6.1-4.6.5) with sources per unit length::

    q' = dq/dx        heat added per unit mass (combustion, wall, dq_EM) [J/(kg m)]
    f' = F/dx         axial force per unit mass (dw_EM - df_c)            [m/s^2]
    A'/A, R'/R        area and gas-constant change                        [1/m]
    hc'               composition part of dh at fixed T                   [J/(kg m)]

solve exactly for the derivatives of the state (u, T, P). With
h = h(T, composition) and Cpe = dh/dT (Cp + T dCp/dT for the thesis' h = Cp T)
the system closes to

    du/u = [A'/A - R'/R - (q' - hc')/(Cpe T) + f'/(R T)] / (Me^2 - 1)
    Cpe dT = q' - hc' - u du
    dP = rho (f' - u du)

where Me is the Mach number built with gamma_e = Cpe / (Cpe - R). In the
small-step limit this is the thesis' iterated eq. 4.3.32 (its dCp fixed point
solves the same equations one step at a time), with no inner iteration.

The march is a fixed-step classical Runge-Kutta scheme: one step built once
as an SX ``casadi.Function`` and unrolled with ``mapaccum``, so a whole
component is a single differentiable call; no Python loop runs over the
steps. The state vector carries the flow (u, T, P), the area A, the position
x and the running integrals a component needs (wall heat, MHD energy and
work, top-surface force).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import casadi as ca
import numpy as np

from .. import cache
from .. import numerics as nx

STATE = ("velocity", "temperature", "pressure", "area", "x",
         "wall_heat", "em_heat", "em_work", "top_force")
"""Components of the marched state vector, in order."""
N_STATE = len(STATE)


@dataclass(frozen=True, eq=False)
class Sources:
    """Source terms per unit length at one point (see module docstring)."""

    heat: object = 0.0
    force: object = 0.0
    area_log: object = 0.0
    gas_constant_log: object = 0.0
    enthalpy_composition: object = 0.0


CHOKED_MARGIN = 0.3
"""Smooth march: a state with Me^2 - 1 below -CHOKED_MARGIN (Me < 0.84) has choked."""


@dataclass(frozen=True)
class SonicFloor:
    """How the smooth march treats the sonic singularity.

    ``width``: the floor d of Me^2 - 1; ``choked_margin``: NaN where Me^2 - 1 <
    -choked_margin, or None for the floored numbers everywhere (only to move a
    choked start of an optimisation out of the choked region, design/core.py).
    """

    width: float
    choked_margin: float | None = CHOKED_MARGIN


def sonic_denominator(mach_e_squared, floor: SonicFloor | None):
    """Me^2 - 1, floored smoothly when ``floor`` (a :class:`SonicFloor`) is given.

    Exact (``floor=None``): Me^2 - 1 itself. Smooth: ``0.5 (a + d + sqrt((a - d)^2
    + (0.4 d)^2))`` with a = Me^2 - 1 and d = ``floor.width``, so the optimiser never
    divides by zero near choking; and NaN where a < -``floor.choked_margin``. A supersonic
    quasi-1D march cannot pass M = 1 (du/dx changes sign there): beyond it the
    floored numbers mean nothing and can look better than any real design. Just
    past the sonic point they still continue the boundary's values and say
    "choked" through the Mach-number constraints, which IPOPT's filter and
    second-order correction use to pull a step back; deeper, NaN makes the
    engine's outputs non-finite, an evaluation error on which IPOPT's line
    search cuts the step back. A solve started from an unchoked design thus
    never settles in the choked region (docs/model-notes.md, "The sonic floor
    and choked trial points").
    """
    a = mach_e_squared - 1.0
    if floor is None:
        return a
    floored = nx.smooth_max(a, floor.width, 0.4 * floor.width)
    if floor.choked_margin is None:
        return floored
    return nx.where(a < -floor.choked_margin, math.nan, floored)


def flow_derivatives(gas, u, T, P, s: Sources, sonic_floor=None):
    """(du/dx, dT/dx, dP/dx) of quasi-1D flow with sources ``s``.

    A gas with ``slopes`` (a gas in shifting equilibrium, :mod:`mhdscram.gas.shifting`)
    goes through :func:`shifting_flow_derivatives`; a gas of fixed composition
    through the closed form of the module docstring.
    """
    if hasattr(gas, "slopes"):
        return shifting_flow_derivatives(gas, u, T, P, s, sonic_floor)
    R = gas.R
    cpe = gas.dh_dT(T)
    gamma_e = cpe / (cpe - R)
    me2 = u**2 / (gamma_e * R * T)
    net_heat = s.heat - s.enthalpy_composition
    du = u * (s.area_log - s.gas_constant_log - net_heat / (cpe * T) + s.force / (R * T)) / (
        sonic_denominator(me2, sonic_floor))
    dT = (net_heat - u * du) / cpe
    dP = P / (R * T) * (s.force - u * du)
    return du, dT, dP


def shifting_flow_derivatives(gas, u, T, P, s: Sources, sonic_floor=None):
    """(du/dx, dT/dx, dP/dx) for a gas whose h and R depend on T and P (equilibrium).

    With cp = dh/dT|P, h_P = dh/dP|T, alpha = d ln R/d ln T|P, c = d ln R/d ln P|T
    (fixed elements) and the sources' R'/R and hc' the composition parts, mass and
    state give (1 - c) dlnP - (1 + alpha) dlnT + dlnu = R'/R - A'/A, energy
    cp dT + h_P dP = q' - hc' - u du, momentum dP = rho (f' - u du). Eliminating dT
    and dP::

        du/u = [A'/A - R'/R + (1 - c) f'/(R T) - (1 + alpha) (q' - hc' - rho h_P f') / (cp T)]
               / (Me^2 - 1),
        a_e^2 = R T / [(1 - c) - (1 + alpha) (R / cp) (1 - rho h_P)],

    Me = u / a_e. With h_P = -alpha / rho (thermodynamics) a_e is the equilibrium
    sound speed of the gas (its ``speed_of_sound``): the march is singular where the
    flow reaches the equilibrium sound speed. alpha = c = h_P = 0 gives the frozen form.
    """
    R = gas.R
    cp = gas.dh_dT(T)
    alpha, c, h_p = gas.slopes
    rho = P / (R * T)
    bracket = (1.0 - c) - (1.0 + alpha) * (R / cp) * (1.0 - rho * h_p)
    me2 = u**2 * bracket / (R * T)
    net_heat = s.heat - s.enthalpy_composition
    du = u * (s.area_log - s.gas_constant_log + (1.0 - c) * s.force / (R * T)
              - (1.0 + alpha) * (net_heat - rho * h_p * s.force) / (cp * T)) / (
        sonic_denominator(me2, sonic_floor))
    dP = rho * (s.force - u * du)
    dT = (net_heat - u * du - h_p * dP) / cp
    return du, dT, dP


@dataclass(frozen=True, eq=False)
class Rates:
    """What a component's right-hand side returns at one point."""

    sources: Sources
    gas: object
    area_rate: object = 0.0
    wall_heat: object = 0.0
    em_heat: object = 0.0
    em_work: object = 0.0
    top_force: object = 0.0
    composition: tuple = ()
    """d/dx of the composition rows the march carries after the STATE rows (a gas of
    finite-rate chemistry, :mod:`mhdscram.gas.finite_rate`; none otherwise)."""


def state_rates(y, p, rhs: Callable, sonic_floor=None):
    """dy/dx of the full state vector for a component right-hand side ``rhs(y, p)``."""
    r: Rates = rhs(y, p)
    du, dT, dP = flow_derivatives(r.gas, y[0], y[1], y[2], r.sources, sonic_floor)
    return nx.stack([du, dT, dP, r.area_rate, 1.0, r.wall_heat, r.em_heat, r.em_work,
                     r.top_force, *r.composition])


def compiler_available() -> bool:
    """True when a C compiler is on PATH for CasADi's just-in-time compilation."""
    return cache.compiler() is not None


def _jit_options(compile_step: bool, step: ca.Function) -> dict:
    return cache.jit_options(step.n_instructions()) if compile_step else {}


ROSENBROCK_GAMMA = 1.0 + 1.0 / math.sqrt(2.0)
"""gamma of the ROS2 scheme (Verwer, Spee, Blom and Hundsdorfer, SIAM J. Sci. Comput. 20
(1999) 1456): L-stable for this value."""


def _rk4(f, y, h):
    """One classical Runge-Kutta step."""
    k1 = f(y)
    k2 = f(y + 0.5 * h * k1)
    k3 = f(y + 0.5 * h * k2)
    k4 = f(y + h * k3)
    return y + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)


def _rosenbrock(f, y, h):
    """One step of ROS2, the second-order L-stable Rosenbrock scheme (linearly implicit:
    one linear solve with W = I - gamma h J per stage, J = df/dy exact by AD, no
    iteration), for stiff rows such as finite-rate chemistry::

        W k1 = f(y),   W k2 = f(y + h k1) - 2 k1,   y+ = y + h (3 k1 + k2) / 2

    It keeps every linear invariant of f (element totals) to round-off."""
    f0 = f(y)
    W = ca.SX.eye(y.numel()) - ROSENBROCK_GAMMA * h * ca.jacobian(f0, y)
    k1 = ca.solve(W, f0)
    k2 = ca.solve(W, f(y + h * k1) - 2.0 * k1)
    return y + h * (1.5 * k1 + 0.5 * k2)


SCHEMES = {"rk4": _rk4, "rosenbrock": _rosenbrock}
"""The march's one-step schemes: RK4 (every gas of fixed or equilibrium composition) and
ROS2 (finite-rate chemistry)."""


def _one_step(name, rhs, n_param, sonic_floor, compile_step=False, extra_rows=0,
              scheme="rk4"):
    y = ca.SX.sym("y", N_STATE + extra_rows)
    p = ca.SX.sym("p", n_param)
    h = ca.SX.sym("h")

    def f(yy):
        return state_rates(yy, p, rhs, sonic_floor)

    # one node per distinct subexpression: the gas' properties are written once per use
    # (cp in gamma, in dh/dT, in the wall heat, ...); the C compiler merges repeated
    # arithmetic itself but not repeated sin, atan, sqrt, which the plume match is full of
    y_next = ca.cse(SCHEMES[scheme](f, y, h))
    plain = ca.Function(f"{name}_{scheme}", [y, h, p], [y_next])
    try:
        return ca.Function(f"{name}_{scheme}", [y, h, p], [y_next],
                           _jit_options(compile_step, plain))
    except RuntimeError:  # the compiler failed (or a Ctrl-C stopped it): the virtual
        cache.note_failed_compile()  # machine gives the same numbers; nothing is stored
        return plain


class March:
    """A compiled RK4 step and its marches: ``march(steps)`` is the ``casadi.Function``
    ``(y0, h, p) -> Y`` of ``steps`` steps of size h, Y the N_STATE x (steps + 1) states
    (its first column y0). Every count is a ``mapaccum`` of the same step, so a new count
    compiles nothing; each is built once and kept."""

    def __init__(self, name: str, step: ca.Function, n_param: int):
        self.name = name
        self.step = step
        self.n_param = n_param
        self.n_state = step.size1_in(0)
        self._marches: dict[int, ca.Function] = {}
        self._varying: dict[int, ca.Function] = {}

    def varying(self, steps: int) -> ca.Function:
        """``(y0, h, P) -> Y``: ``steps`` steps, step i with the parameters of column i of
        the n_param x steps matrix P (the same compiled step)."""
        if steps not in self._varying:
            accumulate = self.step.mapaccum(f"{self.name}_varying{steps}", steps, [0], [0],
                                            {"base": max(steps, 2)})
            y0 = ca.MX.sym("y0", self.n_state)
            h = ca.MX.sym("h")
            p = ca.MX.sym("p", self.n_param, steps)
            ys = accumulate(y0, ca.repmat(h, 1, steps), p)
            self._varying[steps] = ca.Function(f"{self.name}_varying{steps}", [y0, h, p],
                                               [ca.horzcat(y0, ys)])
        return self._varying[steps]

    def __call__(self, steps: int) -> ca.Function:
        if steps not in self._marches:
            self._marches[steps] = self._build(steps)
        return self._marches[steps]

    def _build(self, steps: int) -> ca.Function:
        # base = steps: one level of steps (CasADi asks for a base of at least 2). Its
        # default nests the steps in levels of ten, and a derivative of each level marches
        # its own steps again (the reverse of 200 steps marched them four times,
        # docs/performance.md)
        accumulate = self.step.mapaccum(f"{self.name}_steps{steps}", steps, [0], [0],
                                        {"base": max(steps, 2)})
        y0 = ca.MX.sym("y0", self.n_state)
        h = ca.MX.sym("h")
        p = ca.MX.sym("p", self.n_param)
        ys = accumulate(y0, ca.repmat(h, 1, steps), ca.repmat(p, 1, steps))
        return ca.Function(f"{self.name}_march{steps}", [y0, h, p], [ca.horzcat(y0, ys)])


INTEGRATOR_TOLERANCES = {"reltol": 1e-8, "abstol": 1e-16}
"""CVODES' tolerances in an :class:`IntegratedMarch` (the state's own units: m/s, K, Pa,
mol/kg). The absolute one must sit below the radicals' seed amounts of an induction
(1e-12 mol/kg and less): at 1e-10 the ignition point wanders with the integrator's steps
and the thermal balance's map T_f -> T_fB is noisy by 1e-3 K (docs/model-notes.md)."""


class IntegratedMarch:
    """The march of :class:`March`'s interface, ``march(steps)`` the ``casadi.Function``
    ``(y0, h, p) -> Y``, integrated by CVODES (variable-order BDF, Newton iterations on
    the exact Jacobian; SUNDIALS) instead of fixed steps: Y holds the state at the
    ``steps`` + 1 stations x = 0, h, ..., steps h, the integration in between taking what
    steps its tolerances (:data:`INTEGRATOR_TOLERANCES`) need. Derivatives come from
    CVODES' forward and adjoint sensitivities. Position is mapped onto s in [0, 1]
    (dy/ds = L dy/dx, L = steps h a parameter), so one right-hand side serves every length."""

    def __init__(self, name: str, rates: ca.Function, n_param: int):
        self.name = name
        self.rates = rates
        self.n_param = n_param
        self.n_state = rates.size1_in(0)
        self._marches: dict[int, ca.Function] = {}

    def __call__(self, steps: int) -> ca.Function:
        if steps not in self._marches:
            self._marches[steps] = self._build(steps)
        return self._marches[steps]

    def _build(self, steps: int) -> ca.Function:
        y = ca.SX.sym("y", self.n_state)
        q = ca.SX.sym("q", self.n_param + 1)
        ode = q[-1] * self.rates(y, q[:-1])
        grid = [i / steps for i in range(1, steps + 1)]
        solver = ca.integrator(f"{self.name}_cvodes{steps}", "cvodes",
                               {"x": y, "p": q, "ode": ode}, 0.0, grid, INTEGRATOR_TOLERANCES)
        y0, h, p = ca.MX.sym("y0", self.n_state), ca.MX.sym("h"), ca.MX.sym("p", self.n_param)
        ys = solver(x0=y0, p=ca.vertcat(p, steps * h))["xf"]
        return ca.Function(f"{self.name}_march{steps}", [y0, h, p], [ca.horzcat(y0, ys)])


def build_march(name: str, rhs: Callable, n_param: int, sonic_floor=None,
                compile_step=False, extra_rows: int = 0, scheme: str = "rk4"):
    """The :class:`March` of the right-hand side ``rhs``. ``compile_step`` compiles the
    step (an SX function) to C through CasADi's JIT when a compiler is available: same
    operations, about ten times faster (benchmarks/). ``extra_rows``: composition rows
    after the STATE rows (their rates are ``Rates.composition``); ``scheme``: one of
    :data:`SCHEMES`, or ``"cvodes"`` for an :class:`IntegratedMarch`."""
    if scheme == "cvodes":
        y, p = ca.SX.sym("y", N_STATE + extra_rows), ca.SX.sym("p", n_param)
        rates = ca.Function(f"{name}_rates", [y, p], [state_rates(y, p, rhs, sonic_floor)])
        return IntegratedMarch(name, rates, n_param)
    return March(name, _one_step(name, rhs, n_param, sonic_floor, compile_step, extra_rows,
                                 scheme), n_param)


def march(built: March, y0, length, steps: int, p):
    """March ``steps`` steps of a built march on floats or MX; returns the N_STATE x
    (steps+1) states."""
    function = built(steps)
    h = length / steps
    args = [nx.stack(list(y0)), h, nx.stack(list(p))]
    if nx.is_symbolic(*args):
        return function(*args)
    return np.array(function(*[np.asarray(a, dtype=float) for a in args]))


def initial_state(state, area, x=0.0):
    """State vector at the entry of a component: flow, area, x and zero integrals, then
    the composition rows of a gas that carries them (``gas.marched``)."""
    return [state.velocity, state.temperature, state.pressure, area, x, 0.0, 0.0, 0.0, 0.0,
            *getattr(state.gas, "marched", ())]
