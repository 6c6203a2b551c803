"""mhdscram: optimal design of a scramjet with a post-combustor MHD generator.

The quasi-one-dimensional engine model of Mundis (2007), written once for
floats and CasADi symbols, validated against the thesis' tables.
"""

__version__ = "0.1.0"

from .analysis import EngineResult, evaluate
from .registry import MACH_RANGE
from .flow.atmosphere import FlightCondition, flight_condition
from .components.inlet import InletResult, inlet, oblique_shock
from .config import EngineConfig
from .engine import engine_function
from .errors import InputError, MhdscramError, ModelLimitError
from .flow.geometry import Geometry
from .design.core import DesignResult
from .design.optimisation import Constraint, OptimisationResult, optimise
from .design.problem import Bound, DesignVariable, Problem, ProblemError, load_problem
from .flow.state import FlowState
from .studies.front import FrontResult, trade_off_front
from .design.multipoint import MultiPointProblem, MultiPointResult, load_multipoint, optimise_multipoint
from .studies.sweep import Sweep, SweepResult, load_sweep, run_sweep
from .gas.thermo import Mixture, PerfectGas, ThermoOptions, air
from .numerics import clear_caches

__all__ = [
    "Bound", "Constraint", "DesignResult", "DesignVariable", "OptimisationResult", "Problem",
    "ProblemError",
    "load_problem", "optimise", "Sweep", "SweepResult", "load_sweep", "run_sweep",
    "FrontResult", "MultiPointProblem", "MultiPointResult", "load_multipoint",
    "optimise_multipoint", "trade_off_front",
    "EngineConfig", "EngineResult", "FlightCondition", "FlowState", "Geometry", "InletResult",
    "InputError", "MACH_RANGE", "MhdscramError", "Mixture", "ModelLimitError", "PerfectGas",
    "ThermoOptions", "air", "clear_caches", "engine_function", "evaluate", "flight_condition", "inlet",
    "oblique_shock",
]
