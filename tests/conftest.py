"""Shared test helpers."""

import matplotlib

matplotlib.use("Agg")


def rel_err(value, reference):
    return abs(value - reference) / abs(reference)


def printed_tolerance(printed: str, rel: float) -> float:
    """Relative tolerance for comparing with a number printed in the thesis.

    The thesis' own value lies within half a unit of the last printed digit
    of what it printed; we ask to be within ``rel`` of that value, so the
    tolerance is ``rel`` plus the rounding (a density printed as 0.0091 is
    only known to 0.55%).
    """
    digits = printed.split(".")[1] if "." in printed else ""
    half_unit = 0.5 * 10.0 ** (-len(digits))
    return rel + half_unit / abs(float(printed))
