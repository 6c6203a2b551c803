"""Every electron-neutral cross section against Bedick's table, re-derived from the table.

Bedick, Kolczynski and Woodside (NETL, OSTI 1461280) table 5 gives
Q = A T^3 + B T^2 + C T + D [m^2] (A = 0 for these species) over 1500-3500 K. The values
below are that polynomial worked out by hand, in exact decimal arithmetic, from the
table's printed coefficients (copied from the report, not from ``CROSS_SECTION_FITS``) at
the two ends and the middle of the fit range; Cs is the constant 5e-18 m^2 of S. Frank's
MHD_gen (docs/gas-and-plasma.md). They are exact, so the only tolerance is the float
evaluation of the fit (a few 1e-16); 1e-12 leaves room for the order of operations and
still fails for a coefficient off in its fourth significant digit (the last one printed)
wherever that term is more than 1e-8 of Q.
"""

import pytest

from mhdscram.gas.plasma import CROSS_SECTION_FITS, FIT_RANGE, cross_section

TEMPERATURES = (1500.0, 2500.0, 3500.0)
"""[K]: the ends and the middle of Bedick's fit range."""

BEDICK_TABLE_5 = {  # species: Q at 1500, 2500, 3500 K [m^2]
    "H2O": (6.045875e-19, 3.746875e-19, 2.778875e-19),
    "OH": (4.866775e-19, 3.016375e-19, 2.237775e-19),
    "K": (5.396475e-18, 3.678875e-18, 2.819475e-18),
    "KOH": (1.271150e-17, 7.937500e-18, 5.711500e-18),
    "N2": (6.840525e-20, 8.112125e-20, 9.101525e-20),
    "H2": (1.1192495e-19, 1.22163750e-19, 1.31086950e-19),
    "O2": (3.539950e-20, 4.187250e-20, 4.834550e-20),
    "H": (5.046100e-19, 4.519500e-19, 3.992900e-19),
    "O": (3.135750e-20, 3.357250e-20, 3.528350e-20),
    "NO": (3.602750e-20, 5.192750e-20, 9.220750e-20),
    "N": (1.554500e-20, 1.888500e-20, 2.153700e-20),
    "Cs": (5.0e-18, 5.0e-18, 5.0e-18),
}


def test_the_table_covers_every_fit_and_its_range():
    assert set(BEDICK_TABLE_5) == set(CROSS_SECTION_FITS)
    assert FIT_RANGE == (1500.0, 3500.0)


@pytest.mark.parametrize("species", sorted(BEDICK_TABLE_5))
def test_every_fit_equals_bedicks_table_at_three_temperatures(species):
    for T, expected in zip(TEMPERATURES, BEDICK_TABLE_5[species]):
        # abs=0: pytest's default 1e-12 absolute tolerance would pass any Q of 1e-19 m^2
        assert float(cross_section(species, T)) == pytest.approx(expected, rel=1e-12, abs=0), T
