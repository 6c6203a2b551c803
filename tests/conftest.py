"""Shared test helpers."""

import signal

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


def default_sigint() -> None:
    """``preexec_fn`` of a subprocess that a test interrupts with SIGINT: SIGINT back at its
    default. A test run started in the background by a non-interactive shell (``pytest &``
    in a script) inherits SIGINT ignored, and Python then installs no KeyboardInterrupt
    handler: the interrupt would never arrive and the test would hang, not test."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def assert_jacobian_matches_central_differences(value, jacobian, x0, rel_step=1e-5, rtol=1e-5):
    """The CasADi Jacobian ``jacobian(x0)`` equals central differences of ``value`` in each
    input, with steps ``rel_step`` of each component of ``x0`` (none zero), to ``rtol``."""
    import numpy as np

    x0 = np.asarray(x0, float)
    analytic = np.array(jacobian(x0))
    for i in range(x0.size):
        step = np.eye(x0.size)[i] * rel_step * x0[i]
        numeric = (np.array(value(x0 + step)) - np.array(value(x0 - step))).ravel() / (
            2 * step[i])
        np.testing.assert_allclose(analytic[:, i], numeric, rtol=rtol)
