"""One code path for floats, numpy arrays and CasADi symbols.

Every physics function in mhdscram is written once, against the functions of
this module, and then works unchanged on Python floats, numpy arrays and
CasADi ``SX``/``MX`` expressions. This is the only module (with the solvers
built on it) that needs to know which kind of number it is holding.

The module offers

* elementary functions (``sqrt``, ``exp``, ``tan``, ...) dispatched on the
  argument type;
* ``where`` (a switch that stays symbolic) and exact ``fmax``/``fmin``;
* smooth replacements for kinks whose softness is stated in the units of the
  argument (``smooth_max``, ``smooth_min``, ``blend``), for optimisation;
* ``newton``, a fixed number of unrolled Newton steps for one scalar unknown
  (symbolic-friendly refinement of a good explicit guess), differentiated as the
  implicit function through ``detach`` (a value with no derivative);
* ``ImplicitSolver``, a CasADi ``rootfinder`` built once and called on
  floats, arrays or ``MX``, so derivatives flow through the implicit function.
"""

from __future__ import annotations

from collections import OrderedDict
from typing import Callable, Sequence

import casadi as ca
import numpy as np

_SYMBOLIC = (ca.SX, ca.MX)
_CASADI = (ca.SX, ca.MX, ca.DM)


def is_casadi(*values) -> bool:
    """True if any value is a CasADi matrix (SX, MX or DM)."""
    return any(isinstance(v, _CASADI) for v in values)


def is_symbolic(*values) -> bool:
    """True if any value is a CasADi symbolic expression (SX or MX)."""
    return any(isinstance(v, _SYMBOLIC) for v in values)


def _dispatch(numpy_fn, casadi_fn, name):
    def fn(*args):
        if is_casadi(*args):
            return casadi_fn(*args)
        return numpy_fn(*args)

    fn.__name__ = name
    fn.__doc__ = f"``{name}`` on floats, numpy arrays or CasADi expressions."
    return fn


sqrt = _dispatch(np.sqrt, ca.sqrt, "sqrt")
exp = _dispatch(np.exp, ca.exp, "exp")
log = _dispatch(np.log, ca.log, "log")
sin = _dispatch(np.sin, ca.sin, "sin")
cos = _dispatch(np.cos, ca.cos, "cos")
tan = _dispatch(np.tan, ca.tan, "tan")
arcsin = _dispatch(np.arcsin, ca.asin, "arcsin")
arccos = _dispatch(np.arccos, ca.acos, "arccos")
arctan = _dispatch(np.arctan, ca.atan, "arctan")
arctan2 = _dispatch(np.arctan2, ca.atan2, "arctan2")
tanh = _dispatch(np.tanh, ca.tanh, "tanh")
fabs = _dispatch(np.abs, ca.fabs, "fabs")
fmax = _dispatch(np.maximum, ca.fmax, "fmax")
fmin = _dispatch(np.minimum, ca.fmin, "fmin")


logical_and = _dispatch(np.logical_and, ca.logic_and, "logical_and")


def vmin(x):
    """Smallest element of a vector (exact; numpy or CasADi)."""
    return ca.mmin(x) if is_casadi(x) else np.min(x)


def vmax(x):
    """Largest element of a vector (exact; numpy or CasADi)."""
    return ca.mmax(x) if is_casadi(x) else np.max(x)


def concat(parts):
    """Join row vectors (numpy 1-D arrays or CasADi rows) end to end."""
    if is_casadi(*parts):
        return ca.horzcat(*[ca.DM(p).T if isinstance(p, np.ndarray) else p for p in parts])
    return np.concatenate([np.atleast_1d(np.asarray(p, dtype=float)).ravel() for p in parts])


def cot(x):
    """Cotangent."""
    return 1.0 / tan(x)


def where(condition, if_true, if_false):
    """Elementwise ``if_true if condition else if_false``.

    Exact (not smooth): on CasADi input it is ``if_else``, whose derivative
    jumps where the condition flips. Both branches are evaluated.
    """
    if is_casadi(condition, if_true, if_false):
        return ca.if_else(condition, if_true, if_false)
    out = np.where(condition, if_true, if_false)
    return out[()] if out.ndim == 0 else out


def smooth_max(a, b, softness):
    """Smooth maximum of ``a`` and ``b``.

    ``0.5 (a + b + sqrt((a - b)^2 + softness^2))``: infinitely differentiable,
    above ``max(a, b)`` by ``softness / 2`` where ``a = b`` and by less than
    ``softness^2 / (4 |a - b|)`` elsewhere. ``softness`` has the units of
    ``a`` and ``b``.
    """
    return 0.5 * (a + b + sqrt((a - b) ** 2 + softness**2))


def smooth_min(a, b, softness):
    """Smooth minimum of ``a`` and ``b``; mirror image of :func:`smooth_max`."""
    return 0.5 * (a + b - sqrt((a - b) ** 2 + softness**2))


def step(x, at, width):
    """Smooth unit step ``0.5 (1 + tanh((x - at) / width))``.

    ``width`` has the units of ``x``; the step rises from 12% to 88% over
    ``at -/+ width``.
    """
    return 0.5 * (1.0 + tanh((x - at) / width))


def blend(x, at, width, above, below):
    """Smooth switch between ``below`` (x << at) and ``above`` (x >> at)."""
    w = step(x, at, width)
    return w * above + (1.0 - w) * below


def newton(residual: Callable, derivative: Callable, x0, iterations: int):
    """Refine ``x0`` with a fixed number of Newton steps on ``residual(x) = 0``.

    Unrolled, so the result is an ordinary expression on any input type; use
    it where an explicit guess is already close (quadratic convergence then
    reaches machine precision in a few steps).

    First derivatives are the implicit function's: the iterates before the last step and
    its slope are :func:`detach`-ed, so AD differentiates only the last step,
    x_n = x_{n-1} - r(x_{n-1}) / r'(x_{n-1}), which gives dx/dp = -r_p / r_x at x_{n-1}:
    the derivative of the root, exact up to terms of the order of the last residual.
    Differentiating every unrolled step would give the same to that order at several
    times the cost (each step's residual, slope and their derivatives again). Second
    derivatives are not the root's (the slope is held fixed): nothing here uses them
    (the optimiser's Hessian is a limited-memory one, docs/model-notes.md).
    """
    if iterations <= 0:
        return x0
    x = x0
    for _ in range(iterations - 1):
        x = x - residual(x) / derivative(x)
    x = detach(x)
    return x - residual(x) / detach(derivative(x))


_SPLIT = 2.0**26


def detach(x):
    """``x`` with a zero derivative, its value kept to 2^-52 in absolute terms.

    Floats pass unchanged. On CasADi input (SX or MX: CasADi's own ``stop_diff`` takes
    MX only) x is rebuilt from two ``floor``s, whose derivative is zero: hi = floor(x
    2^26) 2^-26, then the remainder x - hi (in [0, 2^-26)) to the 2^-52 grid,
    floor((x - hi) 2^52) 2^-52; from |x| = 2^52, where every double is a whole number,
    floor(x) itself (infinities too). For the O(1) iterates of :func:`newton` (Mach
    numbers, angles, logarithms) and temperatures in K that is the last bit or two."""
    if not is_casadi(x):
        return x
    hi = ca.floor(x * _SPLIT) / _SPLIT
    rebuilt = hi + ca.floor((x - hi) * _SPLIT**2) / _SPLIT**2
    return ca.if_else(ca.fabs(x) >= 2.0**52, ca.floor(x), rebuilt)


def aitken(x0, x1, x2, max_slope=0.9):
    """Aitken's delta-squared extrapolation of a contraction's iterates x0, x1 = g(x0),
    x2 = g(x1) to its fixed point: x2 - (x2 - x1)^2 / (x2 - 2 x1 + x0), written with the
    slope s = (x2 - x1) / (x1 - x0) (~ g') as x2 + s / (1 - s) (x2 - x1). s is clipped to
    +-``max_slope`` (and 0 where x1 = x0) so that rounding in converged iterates cannot
    throw the extrapolation far. Near the root the error e of x0 becomes about
    g'' e^2 / (2 (1 - g')): one extrapolation per two passes squares it."""
    d1, d2 = x1 - x0, x2 - x1
    moved = fabs(d1) > 0.0
    slope = where(moved, d2 / where(moved, d1, 1.0), 0.0)
    slope = fmin(fmax(slope, -max_slope), max_slope)
    return x2 + slope / (1.0 - slope) * d2


def fails(ok) -> bool:
    """True where a numeric check ``ok`` is false (anywhere, for arrays).

    Symbolic checks cannot be decided and never fail: model-limit errors are
    raised on numbers, and symbolic (optimisation) paths carry constraints.
    """
    if is_symbolic(ok):
        return False
    return not bool(np.all(np.asarray(ok, dtype=bool)))


def stack(values: Sequence):
    """Stack scalars (floats, arrays or CasADi) into one column / 2-D array."""
    if is_casadi(*values):
        return ca.vertcat(*values)
    return np.stack(np.broadcast_arrays(*[np.asarray(v, dtype=float) for v in values]))


def to_float(value):
    """Turn a 1x1 CasADi DM or numpy scalar into a Python float; leave others."""
    if isinstance(value, ca.DM):
        return float(value) if value.numel() == 1 else np.array(value).ravel()
    if isinstance(value, np.ndarray) and value.ndim == 0:
        return float(value)
    return value


class ImplicitSolver:
    """``x = solve(x0, p)`` such that ``residual(x, p) = 0``: a CasADi rootfinder.

    Built once from a residual written in SX, it is called with floats, numpy
    arrays (one solve per element, through ``Function.map``) or ``MX``
    expressions (the solve stays symbolic and CasADi differentiates through
    it by the implicit function theorem).

    Parameters
    ----------
    name : str
        Name of the CasADi function (shows in error messages).
    residual : callable
        ``residual(x, p) -> g`` on SX column vectors, ``len(g) == nx``.
    nx, np_ : int
        Number of unknowns and of parameters.
    tolerance : float
        Absolute tolerance on the (scaled) residual.
    symbol : ca.SX or ca.MX
        Kind of symbols the residual is written in: SX (expanded, fast) for
        closed-form residuals, MX for residuals that call other Functions
        (marches, nested solvers).
    max_iter : int
        Newton iterations allowed. ``max_iter=0`` takes the start as the root (no
        iteration, no check): for a start already converged by another method, the
        solver then only supplies the implicit-function derivative there,
        dx/dp = -(dr/dx)^-1 dr/dp, exact up to terms of the order of the residual.
    """

    def __init__(self, name: str, residual: Callable, nx: int, np_: int,
                 tolerance: float = 1e-13, max_iter: int = 50, symbol=ca.SX):
        x = symbol.sym("x", nx)
        p = symbol.sym("p", np_)
        g = ca.Function(f"{name}_residual", [x, p], [residual(x, p)])
        self.name = name
        self.nx = nx
        options = {"abstol": tolerance, "max_iter": max_iter, "error_on_fail": max_iter > 0}
        self.function = ca.rootfinder(name, "newton", g, options)

    def __call__(self, x0, p):
        """Solve from the guess ``x0`` (length nx) at parameters ``p`` (length np_)."""
        x0s, ps = stack(x0), stack(p)
        if is_symbolic(x0s, ps):
            if isinstance(x0s, ca.SX) or isinstance(ps, ca.SX):
                raise TypeError(
                    f"{self.name}: an implicit solve cannot take SX input; "
                    "call it with MX symbols (or floats)")
            out = self.function(x0s, ps)
            return [out[i] for i in range(self.nx)]
        x0a, pa = np.asarray(x0s, dtype=float), np.asarray(ps, dtype=float)
        if x0a.ndim == 1 and pa.ndim == 1:
            out = np.array(self.function(x0a, pa)).ravel()
            return [float(v) for v in out]
        shape = np.broadcast_shapes(x0a.shape[1:], pa.shape[1:])
        n = int(np.prod(shape))
        x0b = np.broadcast_to(x0a.reshape(self.nx, *x0a.shape[1:]),
                              (self.nx, *shape)).reshape(self.nx, n)
        pb = np.broadcast_to(pa.reshape(pa.shape[0], *pa.shape[1:]),
                             (pa.shape[0], *shape)).reshape(pa.shape[0], n)
        out = np.array(self.function.map(n)(x0b, pb))
        return [out[i].reshape(shape) for i in range(self.nx)]


class BoundedCache:
    """A dictionary that keeps at most ``size`` entries, dropping the least recently used.

    Every built CasADi object in mhdscram lives in one of these, so memory stays
    bounded however many configurations or flight conditions a study visits.
    """

    def __init__(self, size: int):
        self.size = size
        self._items: OrderedDict = OrderedDict()

    def get(self, key, build: Callable):
        """The entry for ``key``, built by ``build()`` (and kept) if missing."""
        if key in self._items:
            self._items.move_to_end(key)
            return self._items[key]
        value = build()
        self._items[key] = value
        while len(self._items) > self.size:
            self._items.popitem(last=False)
        return value

    def clear(self):
        self._items.clear()

    def __len__(self):
        return len(self._items)


SOLVER_CACHE_SIZE = 64
"""Built solvers and marches kept per kind (configurations, gases, effect sets)."""
_SOLVERS: dict[str, BoundedCache] = {}


def cached_solver(kind: str, key, build: Callable[[], ImplicitSolver]) -> ImplicitSolver:
    """The solver of ``kind`` for ``key`` (e.g. a gas), built by ``build()`` once.

    At most :data:`SOLVER_CACHE_SIZE` per kind are kept (least recently used go).
    """
    return _SOLVERS.setdefault(kind, BoundedCache(SOLVER_CACHE_SIZE)).get(key, build)


_OTHER_CACHES: list = []


def register_cache(cache):
    """Have :func:`clear_caches` also empty ``cache`` (anything with ``clear()``, e.g. NLPs)."""
    _OTHER_CACHES.append(cache)
    return cache


def clear_caches():
    """Drop every built solver, march, engine function and registered cache held in memory
    (the persistent cache on disk stays: see :mod:`mhdscram.cache`)."""
    for cache in [*_SOLVERS.values(), *_OTHER_CACHES]:
        cache.clear()
