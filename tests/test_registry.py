"""The registries: every EngineResult scalar is a registered output, every design input
feeds the engine, the CLI and the docs from one definition."""

import pathlib

import pytest

from mhdscram import registry
from mhdscram.analysis import SCALARS
from mhdscram.registry import DESIGN_RANGES, range_issue
from mhdscram.cli import _parser
from mhdscram.engine import BASE_CASE, DESIGN

ROOT = pathlib.Path(__file__).resolve().parents[1]


def test_outputs_are_exactly_the_engine_result_scalars():
    assert tuple(registry.OUTPUTS) == tuple(SCALARS)


def test_inputs_are_the_engine_function_inputs_and_base_case():
    assert registry.DESIGN == DESIGN and registry.BASE_CASE == BASE_CASE
    for name, i in registry.INPUTS.items():
        assert range_issue(name, i.base) is None
        assert range_issue(name, i.lower) is None
        assert range_issue(name, i.upper) is not None if i.open_upper else \
            range_issue(name, i.upper) is None
        assert DESIGN_RANGES[name][:2] == (i.lower, i.upper)


def test_mhd_isp_is_scaled_as_the_size_it_has_not_by_a_word_in_its_name():
    """mhd_isp is 30-120 s in the thesis' designs: scale 100, not the 1000 of an Isp."""
    assert registry.reference("mhd_isp") == 100.0 and registry.reference("isp") == 1000.0


def test_path_constraints_name_marched_rows():
    assert registry.PATH_CONSTRAINTS["max_temperature"] == ("combustor.temperature",
                                                            "generator.temperature")
    assert set(registry.PATH_CONSTRAINTS) == {n for n in SCALARS if n.startswith(("min_mach",
                                                                                    "max_"))}


def test_docs_tables_are_the_registry():
    text = (ROOT / "docs" / "yaml-schema.md").read_text()
    assert registry.inputs_table() in text
    assert registry.outputs_table() in text


@pytest.mark.parametrize("name", list(registry.INPUTS))
def test_cli_flag_and_help_with_range_for_every_input(name):
    evaluate = _parser()._subparsers._group_actions[0].choices["evaluate"]
    action = next(a for a in evaluate._actions if a.dest == name)
    i = registry.INPUTS[name]
    assert action.option_strings == [i.flag] and action.default == i.base
    assert i.range_text() in action.help and i.unit in action.help
