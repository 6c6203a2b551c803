"""Plain-text tables for the command line."""

from __future__ import annotations

import re
from typing import Iterable, Sequence

from .registry import INPUTS, OUTPUTS

STATION_COLUMNS = (
    ("mach", "M", "{:.4f}"),
    ("pressure", "P [Pa]", "{:.6g}"),
    ("temperature", "T [K]", "{:.2f}"),
    ("density", "rho [kg/m3]", "{:.5g}"),
    ("velocity", "u [m/s]", "{:.1f}"),
    ("total_pressure", "Pt [Pa]", "{:.6g}"),
    ("total_temperature", "Tt [K]", "{:.1f}"),
    ("area", "A [m2]", "{:.5g}"),
)


def table(rows: Iterable[tuple[str, dict]], columns: Sequence[tuple[str, str, str]],
          first_header: str = "station") -> str:
    """Aligned text table: one row per (label, values), one column per (key, header, format)."""
    body = [[label] + [_cell(values.get(key), fmt) for key, _, fmt in columns]
            for label, values in rows]
    header = [first_header] + [h for _, h, _ in columns]
    widths = [max(len(r[i]) for r in [header] + body) for i in range(len(header))]
    lines = ["  ".join(c.ljust(w) if i == 0 else c.rjust(w)
                       for i, (c, w) in enumerate(zip(r, widths))) for r in [header] + body]
    lines.insert(1, "-" * len(lines[0]))
    return "\n".join(lines)


NEGATIVE_ZERO = re.compile(r"-0(\.0*)?(e[+-]?0+)?")


def _cell(value, fmt: str) -> str:
    if value is None:
        return "-"
    return plain(fmt.format(value))


def plain(text: str) -> str:
    """A formatted number with ``-0`` (``-0.00``, ``-0e+00``) written without its sign."""
    return text[1:] if NEGATIVE_ZERO.fullmatch(text) else text


def number(value, fmt: str = "{:.6g}") -> str:
    """A number as the tables print it (``-`` for None, ``-0`` as ``0``)."""
    return _cell(value, fmt)


def unit_of(name: str) -> str:
    """`` [unit]`` of a design input or output (empty for dimensionless or unknown)."""
    entry = OUTPUTS.get(name) or INPUTS.get(name)
    return f" [{entry.unit}]" if entry is not None and entry.unit != "-" else ""


FIGURES_OF_MERIT = (
    ("isp", "Isp [s]", "eq. 5.2"), ("isp_balanced", "Isp, thermally balanced [s]", "eq. 5.3"),
    ("mhd_isp", "MHD_sp (thesis power) [s]", "eqs. 5.4-5.5"),
    ("total_isp", "total Isp (thesis) [s]", "eq. 5.7"),
    ("percent_mhd", "%MHD (thesis) [%]", "eq. 5.9"),
    ("mhd_isp_delivered", "MHD_sp (delivered power) [s]", "-mdot sum dq_EM"),
    ("total_isp_delivered", "total Isp (delivered) [s]", ""),
    ("percent_mhd_delivered", "%MHD (delivered) [%]", ""),
    ("thrust", "thrust [N]", "eq. 5.1"),
    ("lorentz_power", "Lorentz-force power [W]", "eq. 5.4 (counts Joule heat)"),
    ("electric_power", "electric power to the load [W]", "-mdot sum dq_EM"),
    ("fuel_flow", "fuel flow [kg/s]", "eq. 4.3.1"),
    ("fuel_flow_balanced", "fuel flow with coolant [kg/s]", "section 4.5"),
    ("fuel_injection_temperature", "fuel injection Tt [K]", "section 4.5"),
    ("min_mach_combustor", "min Mach, combustor", ""),
    ("min_mach_generator", "min Mach, generator", ""),
    ("max_temperature", "max static T [K]", "combustor and generator"),
    ("ideal_isp", "ideal Isp [s]", "appendix C"),
)


def physics_line(physics: dict) -> str:
    """``physics: enthalpy thesis, chemistry frozen, ...``: every physics option."""
    return "physics: " + ", ".join(f"{k} {number(v) if isinstance(v, float) else v}"
                                   for k, v in physics.items())


def engine_summary(result) -> str:
    """Design, physics options, station table, figures of merit and forces of an
    EngineResult (a design input the models ignore is not shown)."""
    data = result.to_dict()
    sigma = (f"sigma = {result.conductivity:g} S/m" if "conductivity" in data
             else "sigma from the seeded plasma")
    head = (f"Engine at M0 = {result.mach:g}: B = {result.magnetic_field:g} T, "
            f"eta = {result.load_factor:g}, {sigma}, "
            f"theta_M = {result.generator_angle_deg:g} deg, "
            f"theta_B = {result.combustor_angle_deg:g} deg, "
            f"L_B = {result.combustor_length:g} m, L_M = {result.generator_length:g} m, "
            f"seed {result.seed_mass_fraction:g} kg/kg"
            + ("" if result.mhd else " (MHD off)") + "\n" + physics_line(data["physics"]))
    stations = table(result.stations.items(), STATION_COLUMNS)
    merit = table(((label, {"v": getattr(result, key), "s": source})
                   for key, label, source in FIGURES_OF_MERIT),
                  (("v", "value", "{:.6g}"), ("s", "source", "{}")), "figure of merit")
    forces = table(((name, {"f": value}) for name, value in result.forces.items()),
                   (("f", "axial force [N]", "{:.1f}"),), "component")
    return "\n\n".join([head, stations, merit, forces])


def validation_report(tables) -> str:
    """Thesis value, ours, relative error and allowance for every cell of each table."""
    blocks = []
    for t in tables:
        lines = [f"Table {t.name}: {t.title}" + ("" if t.ok else "   << FAILED")]
        if t.note:
            lines.append(f"  note: {t.note}")
        for row in t.rows:
            cells = "  ".join(
                f"{c.column} {c.thesis} | {c.ours:.6g} "
                + (f"({c.error:.3g} abs, <= {c.allowed:g})" if c.absolute
                   else f"({100 * c.error:.3f}% <= {100 * c.allowed:.3f}%)")
                + ("" if c.ok else " FAIL")
                for c in row.cells)
            lines.append(f"  {row.label}: {cells}")
        blocks.append("\n".join(lines))
    return "\n\n".join(blocks)


def design_summary(result, physics: dict | None = None) -> str:
    """Design, objective, constraints, the exact-model re-check and the engine's own Isp and
    thrust at every point of a solve (one point or a schedule), and the ``physics``
    options given; a plain warning when the engine's net thrust is negative and when a
    constraint is violated."""
    several = len(result.points) > 1
    how = "weighted mean" if result.aggregate == "mean" else "worst point"
    over = (f" ({how} over M {', '.join(f'{m:g}' for m in result.machs)})" if several else "")
    head = (f"{result.problem}: {result.sense} {result.objective_name}{over} -> "
            f"{'solved' if result.success else 'NOT solved'} ({result.status}, "
            f"{result.iterations} iterations, build {result.timings['build']:.2f} s, "
            f"solve {result.timings['solve']:.2f} s)")
    variables = table(((v["label"] + unit_of(v["name"]), v) for v in result.variables),
                      (("value", "optimum", "{:.6g}"), ("lower", "lower", "{:g}"),
                       ("upper", "upper", "{:g}"), ("at_bound", "at bound", "{}")),
                      "design variable")
    constraints = table((((f"M{c['mach']:g} " if several else "") + c["name"]
                          + unit_of(c["name"]), c) for c in result.constraints),
                        (("value", "smooth model", "{:.6g}"), ("value_exact", "exact model", "{:.6g}"),
                         ("lower", "lower", "{:g}"), ("upper", "upper", "{:g}"),
                         ("active", "active", "{}"), ("satisfied_exact", "met (exact)", "{}")),
                        "constraint")
    unit = unit_of(result.objective_name)
    points = table(((f"M{p.mach:g}", {
        "w": p.weight, "f": p.objective, "fe": p.objective_exact,
        "isp": p.engine.isp if p.engine else None,
        "thrust": p.engine.thrust if p.engine else None,
        "power": p.engine.electric_power / 1e6 if p.engine else None}) for p in result.points),
        (("w", "weight", "{:g}"), ("f", f"{result.objective_name}{unit} smooth", "{:.6g}"),
         ("fe", "exact", "{:.6g}"), ("isp", "engine Isp [s]", "{:.6g}"),
         ("thrust", "thrust [N]", "{:.6g}"), ("power", "delivered [MW]", "{:.6g}")), "point")
    lines = [head] + ([physics_line(physics)] if physics else []) + [
             "", variables, "", constraints, "", points, "",
             f"objective{unit} (smooth model): {number(result.objective)}",
             f"objective{unit} (exact model): {number(result.objective_exact)}",
             "active: " + (", ".join(result.active) or "none (interior optimum)")]
    for p in result.points:
        where = f"M{p.mach:g}: " if several else ""
        if p.engine is None:
            lines.append(f"{where}the exact model rejects the design: {p.exact_error}")
        elif p.engine.thrust < 0:
            lines.append(f"warning: {where}the engine's net thrust is negative "
                         f"({number(p.engine.thrust, '{:.4g}')} N, engine Isp "
                         f"{number(p.engine.isp, '{:.4g}')} s): the MHD power is bought with "
                         "drag")
    if result.violated:
        lines.append("VIOLATED in the exact model: " + ", ".join(result.violated))
    if result.single_point:
        lines.append("single-point optima (every variable free, smooth model): " + ", ".join(
            f"M{m:g} {number(a['objective'])}" for m, a in zip(result.machs, result.single_point)))
    return "\n".join(lines)
