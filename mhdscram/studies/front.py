"""Trade-off fronts: the engine's own specific impulse against the electric power delivered.

At one flight Mach number, the front of Isp (eq. 5.2, thrust per fuel weight flow,
the MHD power not counted) against the power the generator delivers to its load
(``electric_power``, -mdot sum dq_EM) is traced by the epsilon-constraint method:

1. maximise ``electric_power`` over the design box (same constraints): P_max;
2. for eps from 0 up to ``fraction`` x P_max, maximise ``isp`` subject to
   ``electric_power >= eps``, each solve started from its neighbour's optimum
   (the design core's :func:`~mhdscram.design.core.solve_sweep`). Every point is the
   same NLP structure, so it is built once and only the constraint's bound changes;
3. re-check each optimum with the exact model (the reported figures), and place the
   thesis' base case (``evaluate(mach)``: B 0.5 T, eta 1.6, sigma 100 S/m, theta_M 0)
   against the front; by default the front also gets a point at the base case's power,
   which the base case cannot beat.
"""

from __future__ import annotations

import csv
import time
from dataclasses import asdict, dataclass, field, replace

import numpy as np

from ..analysis import evaluate
from ..design.core import solve, solve_sweep
from ..design.problem import Bound, DesignVariable, Problem
from ..output import temporary
from ..registry import BASE_CASE

ISP = "isp"
POWER = "electric_power"


def front_problem(mach: float, *, enthalpy: str = "thesis") -> Problem:
    """The default design box at ``mach``: the thesis base case problem's variables
    (generator angle 0-15 deg, B 0-2.5 T, eta 1-3; sigma 100 S/m), choking limits and
    3500 K, objective isp."""
    return Problem(
        name=f"front-m{mach:g}", mach=float(mach), enthalpy=enthalpy,
        design_variables=(DesignVariable("generator_angle_deg", 0.0, 0.0, 15.0),
                          DesignVariable("magnetic_field", 0.5, 0.0, 2.5),
                          DesignVariable("load_factor", 1.6, 1.0, 3.0)),
        objective=ISP, sense="maximize", fixed={"conductivity": 100.0},
        constraints=(Bound("max_temperature", upper=3500.0),))


@dataclass(frozen=True)
class FrontPoint:
    """One optimum of the sweep: the bound ``epsilon`` [W] on the power, the exact-model
    ``isp`` [s] and ``electric_power`` [W] at the optimum (None if the exact model
    rejects it), their smooth-model values, the ``design``, IPOPT's ``success`` and the
    constraints the exact model finds ``violated`` at the optimum (the design core's
    ``DesignResult.violated``: beyond ``design.core.exact_allowance``, or the design
    rejected)."""

    epsilon: float
    isp: float | None
    electric_power: float | None
    isp_smooth: float
    electric_power_smooth: float
    design: dict
    success: bool
    status: str
    iterations: int
    violated: tuple = ()

    @property
    def feasible(self) -> bool:
        """IPOPT converged and the exact model accepts the optimum and meets every bound."""
        return self.success and self.isp is not None and not self.violated


@dataclass(frozen=True)
class FrontResult:
    """The front (``points``, by rising epsilon), the largest power the box allows
    (``max_power``, exact model, and its ``max_power_design``), the thesis base case
    (``base_case``: isp, electric_power, design) and ``timings`` [s]."""

    mach: float
    problem: str
    points: list
    max_power: float
    max_power_design: dict
    base_case: dict | None
    timings: dict
    variables: tuple = field(default=())

    @property
    def success(self) -> bool:
        """Every point converged and the exact model evaluates it (see :attr:`failed`
        for the stricter verdict)."""
        return all(p.success and p.isp is not None for p in self.points)

    @property
    def failed(self) -> list:
        """The points that did not converge or that the exact model rejects or finds
        infeasible (kept in :attr:`points` and the CSV, marked on the plots)."""
        return [p for p in self.points if not p.feasible]

    def isp_at(self, power: float) -> float:
        """The front's Isp at a delivered power [W] (linear between points)."""
        pts = [(p.electric_power, p.isp) for p in self.points if p.isp is not None]
        pts.sort()
        return float(np.interp(power, [a for a, _ in pts], [b for _, b in pts]))

    def to_dict(self) -> dict:
        return asdict(self)

    def write_csv(self, path) -> None:
        """One row per front point: epsilon, exact and smooth figures, design, IPOPT's
        success and status, and the exact model's verdict (feasible, what is violated);
        written whole (a temporary file renamed into place)."""
        names = list(self.variables) or sorted(self.points[0].design) if self.points else []
        with temporary(path) as spare, open(spare, "w", newline="") as handle:
            writer = csv.writer(handle)
            writer.writerow(["epsilon_W", "isp_s", "electric_power_W", "isp_smooth_s",
                             "electric_power_smooth_W", *names, "success", "status",
                             "feasible_exact", "violated"])
            for p in self.points:
                writer.writerow([f"{p.epsilon:.6g}", _fmt(p.isp), _fmt(p.electric_power),
                                 f"{p.isp_smooth:.8g}", f"{p.electric_power_smooth:.8g}",
                                 *[f"{p.design[n]:.8g}" for n in names], p.success, p.status,
                                 p.feasible, "; ".join(p.violated)])

    def plot(self, path=None, ax=None):
        """Isp against delivered power, the base case marked; saved to ``path`` if given.
        Returns the Figure."""
        from ..plots import plt, save

        fig = None
        if ax is None:
            fig, ax = plt.subplots(figsize=(7.0, 4.8), constrained_layout=True)
        isp = draw_front(ax, self, "C0", "front (max Isp at each power)")
        if self.base_case is not None:
            b = self.base_case
            ax.plot(b["electric_power"] / 1e6, b["isp"], "*", color="C1", ms=13,
                    label="thesis base case (B 0.5 T, eta 1.6, theta_M "
                          f"{b['design']['generator_angle_deg']:g} deg)")
        if isp.size and isp.min() < 0:
            ax.axhline(0.0, color="0.4", lw=0.8, ls=":", label="zero net thrust")
        ax.set_xlabel("electric power delivered to the load [MW]")
        ax.set_ylabel("specific impulse Isp (eq. 5.2) [s]")
        ax.set_title(f"M0 = {self.mach:g}: Isp against delivered power "
                     f"(max {self.max_power / 1e6:.3g} MW)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower left")
        fig = fig or ax.figure
        if path is not None:
            save(fig, path)
        return fig


def draw_front(ax, front: FrontResult, colour: str, label: str) -> np.ndarray:
    """The front's exact-model points on ``ax`` as a line in ``colour``: feasible points as
    dots, failed ones (:attr:`FrontResult.failed`) as crosses; points the exact model
    rejects (no Isp) are counted in the label. Returns the Isp values drawn [s]."""
    pts = sorted((p for p in front.points if p.isp is not None),
                 key=lambda p: p.electric_power)
    power = np.array([p.electric_power for p in pts]) / 1e6
    isp = np.array([p.isp for p in pts])
    ok = np.array([p.feasible for p in pts], dtype=bool)
    missing = len(front.points) - len(pts)
    note = f" ({missing} point(s) rejected by the exact model)" if missing else ""
    ax.plot(power, isp, "-", color=colour, lw=1.6, label=label + note)
    ax.plot(power[ok], isp[ok], "o", color=colour, ms=4)
    if (~ok).any():
        ax.plot(power[~ok], isp[~ok], "x", color=colour, ms=7, mew=1.5,
                label="not converged or infeasible in the exact model")
    return isp


def _fmt(value):
    return "" if value is None else f"{value:.8g}"


def _with_power_bound(problem: Problem, eps: float) -> Problem:
    others = tuple(c for c in problem.constraints if c.name != POWER)
    return replace(problem, objective=ISP, sense="maximize",
                   constraints=others + (Bound(POWER, lower=float(eps)),))


def trade_off_front(problem_or_mach, n_points: int = 9, *, fraction: float = 0.98,
                    include_base_case: bool = True) -> FrontResult:
    """The Isp / delivered-power front at one Mach number.

    Parameters
    ----------
    problem_or_mach : a flight Mach number (the box of :func:`front_problem`) or a
        :class:`~mhdscram.design.problem.Problem` whose variables, fixed inputs and constraints
        are used (its objective and any bound on ``electric_power`` are replaced)
    n_points : number of epsilon values, evenly spaced from 0 to ``fraction`` x P_max
    fraction : how close to the largest power the sweep goes (at P_max itself the
        feasible set is a single point)
    include_base_case : evaluate the thesis base case and add a front point at its power
    """
    begin = time.perf_counter()
    problem = (problem_or_mach if isinstance(problem_or_mach, Problem)
               else front_problem(float(problem_or_mach)))
    base = replace(problem, constraints=tuple(c for c in problem.constraints if c.name != POWER))
    strongest = solve(replace(base, objective=POWER, sense="maximize"))
    p_max = strongest.objective
    exact_max = strongest.engine.electric_power if strongest.engine is not None else p_max
    t_max = time.perf_counter()
    base_case = None
    epsilons = list(np.linspace(0.0, fraction * p_max, max(int(n_points), 2)))
    if include_base_case:
        design = {**BASE_CASE, **problem.fixed}  # the problem's fixed inputs (seed, ...)
        r = evaluate(problem.mach, config=problem.config(), **design)
        base_case = {"isp": r.isp, "electric_power": r.electric_power,
                     "total_isp": r.total_isp, "design": design}
        if 0.0 < r.electric_power < fraction * p_max:
            epsilons.append(float(r.electric_power))
    epsilons.sort()
    points = []
    results = solve_sweep((_with_power_bound(problem, eps) for eps in epsilons),
                          retry_from=strongest.design)  # feasible for every eps
    for eps, result in zip(epsilons, results):
        engine = result.engine
        smooth_power = next(c["value"] for c in result.constraints if c["name"] == POWER)
        points.append(FrontPoint(float(eps), engine.isp if engine else None,
                                 engine.electric_power if engine else None, result.objective,
                                 smooth_power, dict(result.design), result.success,
                                 result.status, result.iterations, tuple(result.violated)))
    return FrontResult(mach=float(problem.mach), problem=problem.name, points=points,
                       max_power=float(exact_max), max_power_design=dict(strongest.design),
                       base_case=base_case,
                       timings={"max_power": t_max - begin, "sweep": time.perf_counter() - t_max},
                       variables=problem.variable_names)


__all__ = ["FrontPoint", "FrontResult", "draw_front", "front_problem", "trade_off_front"]
