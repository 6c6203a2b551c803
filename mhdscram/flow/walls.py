"""Wall friction and wall heat of a duct (eqs. 4.3.21-4.3.26, 4.4.6, 4.4.10, 4.6.1.1).

Heat loss uses the Reynolds analogy St = Cf / 2 and, as in the thesis code,
the recovery temperature T (1 + tau_R (gamma - 1)/2 M^2) in place of tau_R Tt
(docs/model-notes.md, Combustor); it is clipped to zero when the wall would heat the gas.
"""

from __future__ import annotations

from .. import numerics as nx


def recovery_temperature(gas, u, T, recovery_factor):
    """T_rec = T (1 + tau_R (gamma - 1)/2 M^2) [K], local gamma and M."""
    gamma = gas.gamma(T)
    mach2 = u**2 / (gamma * gas.R * T)
    return T * (1.0 + recovery_factor * 0.5 * (gamma - 1.0) * mach2)


def wall_heat_rate(gas, u, T, *, wall_temperature, friction_coefficient, perimeter_over_area,
                   recovery_factor, softness=None, stanton_number=None):
    """dq_wall/dx = St Cp (T_w - T_rec) c/A, never positive [J/(kg m)], eq. 4.3.24 with the
    Reynolds analogy St = Cf/2, or a given ``stanton_number``.

    ``softness`` [K] replaces the exact clip min(0, .) by a smooth one.
    """
    excess = recovery_temperature(gas, u, T, recovery_factor) - wall_temperature
    positive = nx.fmax(excess, 0.0) if softness is None else nx.smooth_max(excess, 0.0, softness)
    if stanton_number is None:
        return -0.5 * friction_coefficient * gas.cp(T) * positive * perimeter_over_area
    return -stanton_number * gas.cp(T) * positive * perimeter_over_area


def friction_rate(u, *, friction_coefficient, perimeter_over_area):
    """df_c/dx = u^2/2 Cf c/A [m/s^2], eq. 4.3.26."""
    return 0.5 * u**2 * friction_coefficient * perimeter_over_area


def closed_duct_perimeter_over_area(area, width):
    """c/A of a rectangular duct of width W and height A/W: c = 2 (W + H)."""
    return 2.0 * (width + area / width) / area


def closed_duct_walls(gas, u, T, area, *, width, friction_coefficient, wall_temperature,
                      recovery_factor, softness=None, heat=True, friction=True,
                      stanton_number=None):
    """(dq_wall/dx, df_c/dx) of a closed rectangular duct; either may be switched off
    (``stanton_number``: None for the Reynolds analogy St = Cf/2)."""
    c_over_a = closed_duct_perimeter_over_area(area, width)
    q_wall = wall_heat_rate(
        gas, u, T, wall_temperature=wall_temperature,
        friction_coefficient=friction_coefficient, perimeter_over_area=c_over_a,
        recovery_factor=recovery_factor, softness=softness,
        stanton_number=stanton_number) if heat else 0.0
    drag = friction_rate(u, friction_coefficient=friction_coefficient,
                         perimeter_over_area=c_over_a) if friction else 0.0
    return q_wall, drag
