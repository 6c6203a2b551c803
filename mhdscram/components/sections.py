"""One load per electrode section: the section voltages and Hall currents, solved with the march.

A continuous electrode is one conductor, so it has one potential; a Hall channel has one
load between its ends, so it carries one axial current. With ``electrode_sections`` N the
generator (length L, ``steps`` RK4 steps, step i in section k = floor((i + 1/2) N / steps))
has N unknowns z_k, one per section, constant along it:

continuous Faraday
    z_k = V_k [V], the pair's voltage: E_y(x) = V_k / h(x) and, the load factor keeping its
    meaning of open circuit over load section by section,

        V_k = mean over section k of u B h / eta        (trapezoid over its steps).

Hall
    z_k = I_k [A], the section's axial current: J_x h_core w = I_k at every station of it,
    with the Hall voltage V_H,k = integral over the section of -E_x dx equal to its open
    circuit (I_k = 0 on the same flow) over eta. At a fixed flow -E_x is linear in I_k
    (while the sheaths conduct), -E_x = g0 + s I_k, so

        I_k = -(1 - 1/eta) integral g0 dx / integral s dx.

The flow depends on z, which depends on the flow: z is the fixed point z = U(z) of "march
with z, solve the circuit on that flow". :data:`SECTION_PASSES` passes of U from a guess
(each error is about the interaction number S times the last), then a CasADi rootfinder on
z - U(z) = 0 that takes the passes' result as its root (no iteration) and supplies the
implicit-function derivative dz/dp = -(I - U_z)^-1 (-U_p), as the engine's thermal balance
does (docs/model-notes.md, "One voltage per electrode pair").
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from .. import numerics as nx
from ..flow import quasi1d as q1d

SECTION_PASSES = 5
"""Fixed-point passes before the implicit solve (the residual after them: docs/model-notes.md)."""


def step_sections(steps: int, sections: int) -> np.ndarray:
    """The sections x steps one-hot matrix: step i belongs to section floor((i + 1/2) N / steps)."""
    if steps < sections:
        raise ValueError(f"electrode_sections ({sections}) needs at least as many generator "
                         f"steps, got {steps}")
    index = np.minimum(((np.arange(steps) + 0.5) * sections / steps).astype(int), sections - 1)
    return (index[None, :] == np.arange(sections)[:, None]).astype(float)


class SectionSolver:
    """The section unknowns of one generator march (module docstring).

    ``march``: the generator's :class:`~mhdscram.flow.quasi1d.March` whose last parameter is
    the section value; ``wiring``; ``unpack``: the base parameters (all but the section
    value) by name; ``width`` [m]; ``hall_station``: for a Hall channel, the SX
    ``Function (y, p) -> (g0, s)`` of one station (None for continuous electrodes).
    """

    def __init__(self, name, march: q1d.March, *, wiring, sections, steps, n_base, unpack,
                 width, hall_station=None):
        self.march, self.wiring, self.steps, self.n_base = march, wiring, steps, n_base
        self.select = ca.DM(step_sections(steps, sections))
        self.unpack, self.width, self.hall_station = unpack, width, hall_station
        self.sections = sections
        self.root = nx.ImplicitSolver(name, self._residual, nx=sections,
                                      np_=q1d.N_STATE + 1 + n_base, symbol=ca.MX, max_iter=0)

    def columns(self, z, base):
        """The n_param x steps parameters: the base column and each step's section value."""
        if isinstance(z, ca.MX) or isinstance(base, ca.MX):
            return ca.vertcat(ca.repmat(base, 1, self.steps),
                              ca.mtimes(ca.vec(z).T, self.select))
        select = np.asarray(self.select)
        return np.vstack([np.repeat(np.asarray(base, dtype=float).reshape(-1, 1), self.steps, 1),
                          np.asarray(z, dtype=float).reshape(1, -1) @ select])

    def run(self, z, y0, h, base):
        """The marched states (N_STATE x (steps + 1)) with section values z."""
        return self.march.varying(self.steps)(y0, h, self.columns(z, base))

    def update(self, states, h, base):
        """U: the section values that solve the circuit on the flow ``states``."""
        q = self.unpack(base)
        eta = q["load_factor"]
        counts = ca.sum2(self.select)
        if self.wiring == "continuous_faraday":
            emf = states[0, :] * q["magnetic_field"] * states[3, :] / self.width  # u B h
            return ca.mtimes(self._steps_mean(emf), self.select.T).T / counts / eta
        stations = ca.repmat(ca.vertcat(base, 0.0), 1, self.steps + 1)
        g0, slope = self.hall_station.map(self.steps + 1)(states, stations)
        open_circuit = ca.mtimes(h * self._steps_mean(g0), self.select.T)
        conductance = ca.mtimes(h * self._steps_mean(slope), self.select.T)
        return (-(1.0 - 1.0 / eta) * open_circuit / conductance).T

    @staticmethod
    def _steps_mean(row):
        return 0.5 * (row[:, :-1] + row[:, 1:])

    def _residual(self, z, p):
        y0, h, base = p[:q1d.N_STATE], p[q1d.N_STATE], p[q1d.N_STATE + 1:]
        return z - self.update(self.run(z, y0, h, base), h, base)

    def solve(self, guess, y0, h, base):
        """(section values, states) of the march: :data:`SECTION_PASSES` passes of U from
        ``guess``, then the implicit solve (floats in, numpy out; MX in, MX out)."""
        symbolic = nx.is_symbolic(*y0, h, *base)
        kind = ca.MX if symbolic else ca.DM
        y0, base = kind(nx.stack(list(y0))), kind(nx.stack(list(base)))
        z = kind(nx.stack(list(guess)))
        for _ in range(SECTION_PASSES):
            z = self.update(self.run(z, y0, h, base), h, base)
        if not symbolic:  # the root is the passes' result: only its derivative needs the solve
            return np.array(z).ravel(), np.array(self.run(z, y0, h, base))
        z = self.root.function(z, ca.vertcat(y0, h, base))
        return z, self.run(z, y0, h, base)

    def station_values(self, z):
        """The section value of every station (steps + 1; the last step's at the exit)."""
        z = z if isinstance(z, ca.MX) else ca.DM(np.asarray(z, dtype=float))
        row = ca.mtimes(ca.vec(z).T, self.select)
        row = ca.horzcat(row, row[:, -1])
        return row if isinstance(row, ca.MX) else np.array(row).ravel()
