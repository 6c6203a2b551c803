"""The numbers docs/yaml-schema.md states are the code's (issue 23, item 8)."""

import pathlib
import re

from mhdscram.registry import MACH_RANGE
from mhdscram.design.problem import MAX_STEPS
from mhdscram.registry import INPUTS

DOC = (pathlib.Path(__file__).resolve().parents[1] / "docs" / "yaml-schema.md").read_text()
WORDS = ("zero one two three four five six seven eight nine ten eleven twelve").split()


def test_the_mach_range_is_the_models():
    ranges = re.findall(r"([0-9.]+) <= M0 <= ([0-9.]+)", DOC)
    assert ranges and {(float(a), float(b)) for a, b in ranges} == {MACH_RANGE}
    assert f"a Mach number outside {MACH_RANGE[0]:g}-{MACH_RANGE[1]:g}" in DOC


def test_the_count_of_inputs_is_the_registrys():
    counted = re.search(r"(\w+) inputs define a design", DOC).group(1).lower()
    assert WORDS.index(counted) == len(INPUTS)


def test_the_step_cap_is_the_codes():
    assert f"integers from 4 to {MAX_STEPS}" in DOC
