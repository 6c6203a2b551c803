"""``mhdscram evaluate`` in any physics: a design file's start or a result's optimum, the
physics flags from the model registries, and results that record every physics option and
omit the inputs the models ignore (issue 23, item 1). Thesis-model engines only (M12); the
seeded configurations are built, never compiled."""

import json
import pathlib
from dataclasses import replace

import pytest

from mhdscram.analysis import MODEL_SLOTS, evaluate, ignored_inputs, physics_options
from mhdscram.cli import _evaluations, _parser, main, write_result
from mhdscram.components.models import (CONDUCTIVITY_MODELS, ContinuousFaraday,
                                        EquilibriumChemistry, HallGenerator, SeededConductivity)
from mhdscram.config import EngineConfig
from mhdscram.design import core
from mhdscram.design.problem import load
from mhdscram.report import engine_summary

ROOT = pathlib.Path(__file__).resolve().parents[1]
BASE = ROOT / "designs" / "thesis_base_case.yaml"
SEEDED = EngineConfig(enthalpy="thermally_perfect", chemistry="equilibrium",
                      conductivity_model="seeded", electrodes="continuous_faraday")


def _json(capsys, argv):
    assert main(["evaluate", *argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def _start(path):
    problem = load(path)
    return problem.mach, {**problem.fixed_design(),
                          **{v.name: v.initial for v in problem.design_variables}}


def _result(design, name="thesis-base-case-m12"):
    point = core.PointResult(12.0, 1.0, design, 1.0, 1.0, [])
    return core.DesignResult(name, True, "Solve_Succeeded", "total_isp", "maximize", "mean",
                             1.0, 1.0, [point], [], 3, {"build": 0.0, "solve": 0.0})


def test_a_design_file_is_evaluated_at_its_start(capsys):
    mach, design = _start(BASE)
    data = _json(capsys, [str(BASE)])
    direct = evaluate(mach, **design).to_dict()
    assert data["mach"] == mach and data["total_isp"] == direct["total_isp"]
    assert data["physics"] == physics_options(EngineConfig())
    changed = _json(capsys, [str(BASE), "--set", "fixed.conductivity=200"])
    assert changed["conductivity"] == 200.0 and changed["total_isp"] != data["total_isp"]


def test_a_results_optimum_is_evaluated_and_must_be_that_problems(tmp_path, capsys):
    mach, start = _start(BASE)
    optimum = {**start, "magnetic_field": 1.0, "load_factor": 2.0, "generator_angle_deg": 1.0}
    write_result(_result(optimum), tmp_path)
    data = _json(capsys, [str(BASE), "--design", str(tmp_path / "result.json")])
    assert data["total_isp"] == evaluate(mach, **optimum).total_isp
    assert (data["magnetic_field"], data["load_factor"]) == (1.0, 2.0)
    other = tmp_path / "other"
    other.mkdir()
    write_result(_result(optimum, "someone-else"), other)
    for argv, said in (([str(BASE), "--design", str(other / "result.json")],
                        "is the result of problem 'someone-else', not of"),
                       (["--design", str(tmp_path / "result.json")], "needs the design FILE"),
                       (["--magnetic-field", "1"], "--mach: is required without a design FILE"),
                       ([str(BASE), "--design", str(BASE)], "is not a result.json")):
        assert main(["evaluate", *argv]) == 1
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and said in err[0] and err[0].startswith("mhdscram evaluate: error")


def _config(*flags, file=None):
    args = _parser().parse_args(["evaluate", *([file] if file else []), *flags])
    return _evaluations(args)


def test_physics_flags_take_their_choices_from_the_registries_and_override_the_file():
    parser = _parser()
    evaluate_parser = next(a for a in parser._actions if a.dest == "command").choices["evaluate"]
    choices = {a.dest: a.choices for a in evaluate_parser._actions}
    for slot, models in MODEL_SLOTS.items():
        assert choices[slot] == [m.replace("_", "-") for m in models]
    (mach, design, config), = _config("--mach", "10", "--enthalpy", "thermally-perfect",
                                      "--chemistry", "equilibrium", "--conductivity-model",
                                      "seeded", "--electrodes", "hall", "--seed", "Cs",
                                      "--seed-mass-fraction", "0.02")
    assert mach == 10 and design["seed_mass_fraction"] == 0.02
    assert isinstance(config.chemistry, EquilibriumChemistry)
    assert config.conductivity_model == SeededConductivity("Cs")
    assert isinstance(config.electrodes, HallGenerator)
    seeded = ROOT / "designs" / "seeded_power_m10.yaml"
    (_, design, config), = _config("--electrodes", "segmented-faraday", file=str(seeded))
    assert design["seed_mass_fraction"] == 0.01 and design["generator_length"] == 0.5
    assert isinstance(config.conductivity_model, SeededConductivity)  # the file's
    assert config.electrodes == EngineConfig().electrodes  # the flag's
    schedule = _config(file=str(ROOT / "designs" / "multipoint_m8_m12.yaml"))
    assert [mach for mach, _, _ in schedule] == [8, 10, 12]


def test_physics_options_name_every_model_and_the_seed_only_where_it_is_used():
    assert physics_options(SEEDED) == {
        "enthalpy": "thermally_perfect", "chemistry": "equilibrium",
        "conductivity_model": "seeded", "seed": "K", "electrodes": "continuous_faraday",
        "magnet_volume_factor": 1.0}
    assert physics_options(EngineConfig(magnet_specific_stored_energy=5e3)) == {
        "enthalpy": "thesis", "chemistry": "frozen", "conductivity_model": "constant",
        "hall_parameter_per_tesla": 0.0, "electrodes": "segmented_faraday",
        "magnet_volume_factor": 1.0, "magnet_specific_stored_energy": 5e3}
    assert set(CONDUCTIVITY_MODELS) == {"constant", "seeded"}
    assert ignored_inputs(SEEDED) == ("conductivity",) and ignored_inputs(EngineConfig()) == ()
    assert isinstance(SEEDED.electrodes, ContinuousFaraday)


def test_an_input_the_model_ignores_is_left_out_of_every_result(tmp_path):
    thesis = evaluate(12.0)
    data = thesis.to_dict()
    assert data["conductivity"] == 100.0 and "sigma = 100 S/m" in engine_summary(thesis)
    seeded_view = replace(thesis, options={**thesis.options, "physics": physics_options(SEEDED),
                                           "ignored_inputs": ignored_inputs(SEEDED)})
    data = seeded_view.to_dict()
    assert "conductivity" not in data and data["physics"]["conductivity_model"] == "seeded"
    summary = engine_summary(seeded_view)
    assert "sigma from the seeded plasma" in summary and "sigma =" not in summary
    assert "conductivity_model seeded, seed K, electrodes continuous_faraday" in summary
    design = {**_start(BASE)[1], "seed_mass_fraction": 0.01}
    write_result(_result(design, "seeded"), tmp_path, SEEDED)
    saved = json.loads((tmp_path / "result.json").read_text())
    assert "conductivity" not in saved["design"] and "conductivity" not in \
        saved["points"][0]["design"]
    assert saved["physics"] == physics_options(SEEDED)
    header, row = (tmp_path / "points.csv").read_text().splitlines()
    assert "conductivity," not in header + "," and header.endswith(
        ",enthalpy,chemistry,conductivity_model,seed,electrodes,magnet_volume_factor")
    assert row.endswith(",thermally_perfect,equilibrium,seeded,K,continuous_faraday,1.0")


@pytest.mark.parametrize("flags", [["--chemistry", "equilibrium"], ["--seed", "Na"]])
def test_bad_physics_flags_are_one_line(capsys, flags):
    if "Na" in flags:
        with pytest.raises(SystemExit) as info:
            main(["evaluate", "--mach", "12", *flags])
        assert info.value.code == 1
        assert "invalid choice: 'Na'" in capsys.readouterr().err
        return
    assert main(["evaluate", "--mach", "12", *flags]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["mhdscram evaluate: error: chemistry='equilibrium' needs "
                   "enthalpy='thermally_perfect': its energy equation carries the heats of "
                   "formation (h = integral of Cp dT plus h_f), which the thesis' h = Cp T "
                   "cannot represent"]


def test_an_optimum_that_is_not_a_number_is_one_line(tmp_path, capsys):
    _, start = _start(BASE)
    write_result(_result({**start, "magnetic_field": float("nan")}), tmp_path)  # null
    assert main(["evaluate", str(BASE), "--design", str(tmp_path / "result.json")]) == 1
    assert capsys.readouterr().err.strip().splitlines() == [
        f"mhdscram evaluate: error: --design: {tmp_path / 'result.json'}'s optimum at M12 "
        "has no value of magnetic_field"]
