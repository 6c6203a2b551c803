"""The ``mhdscram`` command line: ``main(argv) -> exit code``.

Each sub-command is a function ``(args) -> int`` registered in ``COMMANDS``.
Errors the user can act on (:class:`~mhdscram.errors.MhdscramError`) are
printed as one line on stderr with exit code 1, never as a traceback.
"""

from __future__ import annotations

import argparse
import json
import math
import sys

from . import __version__
from .atmosphere import flight_condition
from .components.inlet import inlet
from .errors import MhdscramError
from .report import STATION_COLUMNS, table
from .state import FlowState
from .thermo import PerfectGas, ThermoOptions, air

GAS_MODELS = ("thesis", "thermally-perfect", "calorically-perfect")


def _gas(name: str):
    if name == "calorically-perfect":
        return PerfectGas(air().R, 1.4)
    return air(ThermoOptions(enthalpy=name.replace("-", "_")))


def _station(state: FlowState, **extra) -> dict:
    return {**state.summary(), **extra}


def cmd_inlet(args) -> int:
    """Freestream and both post-shock stations of the two-shock inlet (section 4.2)."""
    flight = flight_condition(args.mach, _gas(args.gas))
    result = inlet(flight)
    stations = {
        "freestream": _station(result.freestream),
        "inlet_shock1": _station(result.shock1, shock_angle_deg=math.degrees(result.beta1)),
        "inlet_exit": _station(result.exit, shock_angle_deg=math.degrees(result.beta2)),
    }
    summary = {
        "mach": args.mach, "gas": args.gas, "altitude": float(flight.altitude),
        "cowl_height": float(result.cowl_height), "capture_area": float(result.capture_area),
        "air_mass_flow": float(result.mass_flow), "inlet_force": float(result.force),
    }
    if args.json:
        print(json.dumps({"summary": summary, "stations": stations}, indent=2))
        return 0
    print(f"Two-shock inlet at M0 = {args.mach:g}, {args.gas} gas, "
          f"altitude {summary['altitude']:.0f} m (q0 = 1 atm)")
    columns = STATION_COLUMNS + (("shock_angle_deg", "beta [deg]", "{:.3f}"),)
    print(table(stations.items(), columns))
    print(f"cowl height {summary['cowl_height']:.5f} m, capture area "
          f"{summary['capture_area']:.5f} m2, air mass flow {summary['air_mass_flow']:.3f} kg/s, "
          f"inlet force {summary['inlet_force']:.1f} N")
    return 0


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="mhdscram",
        description="Scramjet with a post-combustor MHD generator (Mundis 2007 model).")
    parser.add_argument("--version", action="version", version=f"mhdscram {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("inlet", help=cmd_inlet.__doc__, description=cmd_inlet.__doc__)
    p.add_argument("--mach", type=float, required=True, help="flight Mach number M0")
    p.add_argument("--gas", choices=GAS_MODELS, default="thesis",
                   help="thermodynamics: thesis h = Cp(T) T (default), thermally perfect "
                        "h = integral Cp dT, or calorically perfect gamma = 1.4")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(run=cmd_inlet)
    return parser


def main(argv=None) -> int:
    """Run the command line; returns the process exit code."""
    args = _parser().parse_args(argv)
    try:
        return args.run(args)
    except MhdscramError as error:
        print(f"mhdscram {args.command}: error: {error}", file=sys.stderr)
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
