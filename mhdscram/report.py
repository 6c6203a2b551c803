"""Plain-text tables for the command line."""

from __future__ import annotations

from typing import Iterable, Sequence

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


def _cell(value, fmt: str) -> str:
    if value is None:
        return "-"
    return fmt.format(value)
