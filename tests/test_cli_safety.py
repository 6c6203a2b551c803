"""The command line under interrupts, shared folders, runaway inputs and odd input (issue 23,
items 3's command-line part, 4, 5 and 8). Thesis model only; the subprocesses are started
with the package's own interpreter and interrupted at a moment they announce."""

import json
import math
import os
import pathlib
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

from mhdscram import output
from mhdscram.cli import _parser, first_sentence, main, write_result
from mhdscram.config import EngineConfig
from mhdscram.design import core
from mhdscram.errors import InputError, MhdscramError, OptionError

ROOT = pathlib.Path(__file__).resolve().parents[1]
GOOD = (ROOT / "designs" / "thesis_base_case.yaml").read_text()
SEEDED = (ROOT / "designs" / "seeded_power_m10.yaml").read_text()


def _env():
    return {**os.environ, "PYTHONPATH": str(ROOT)}


def _program(code: str, *args):
    """``python -c code args``: a program that patches mhdscram, then runs its command line
    as the installed ``mhdscram`` does (main() without argv: the signal watcher on)."""
    return subprocess.Popen([sys.executable, "-c", textwrap.dedent(code), *args],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=_env(), cwd=ROOT)


BLOCKED_SOLVE = """
    import subprocess, sys, time
    import mhdscram.design.optimisation as optimisation
    from mhdscram.cli import main

    def blocked(problem, *args, **kwargs):
        helper = subprocess.Popen([sys.executable, "-c", "import signal, time; "
                                   "signal.signal(signal.SIGINT, signal.SIG_IGN); "
                                   "print(flush=True); time.sleep(60)"],
                                  stdout=subprocess.PIPE)
        helper.stdout.readline()  # a helper (a cache build) that even ignores SIGINT
        print("SOLVING", helper.pid, flush=True)
        time.sleep(60)  # a C call the interrupt must not wait for

    optimisation.optimise = blocked
    sys.argv[0] = "mhdscram"
    sys.exit(main())
"""


def _fake_result(name="thesis-base-case-m12", objective=1.0, design=None):
    design = design or {"magnetic_field": -0.0, "load_factor": 1.6}
    point = core.PointResult(12.0, 1.0, design, objective, None, [])
    return core.DesignResult(name, False, "Maximum_Iterations_Exceeded", "total_isp",
                             "maximize", "mean", objective, None, [point], [], 3,
                             {"build": 0.0, "solve": 0.0})


# --- item 3: Ctrl-C ----------------------------------------------------------------------

def test_ctrl_c_in_a_solve_is_exit_130_one_line_and_keeps_the_earlier_files(tmp_path):
    out = tmp_path / "out"
    output.claim(out, "optimise", "thesis-base-case-m12")
    output.release()
    (out / "result.json").write_text('{"earlier": true}')
    process = _program(BLOCKED_SOLVE, "optimise", "-o", str(out))
    assert process.stdout.readline().startswith("optimising")
    said, helper = process.stdout.readline().split()
    assert said == "SOLVING"
    start = time.perf_counter()
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=30)
    assert process.returncode == 130 and time.perf_counter() - start < 5.0
    assert err.strip().splitlines() == [f"mhdscram optimise: interrupted; nothing was written, "
                                        f"{out} keeps its earlier files"]
    assert (out / "result.json").read_text() == '{"earlier": true}'
    assert {p.name for p in out.iterdir()} == {output.LOCK, output.MARKER, "result.json"}
    assert _gone(int(helper))  # killed after interrupts.STOP_WAIT, not orphaned


def test_sigterm_in_a_solve_is_exit_143_and_says_terminated(tmp_path):
    out = tmp_path / "out"
    process = _program(BLOCKED_SOLVE, "optimise", "-o", str(out))
    assert process.stdout.readline().startswith("optimising")
    assert process.stdout.readline().startswith("SOLVING")
    process.send_signal(signal.SIGTERM)
    _, err = process.communicate(timeout=30)
    assert process.returncode == 143
    assert err.strip().splitlines() == [f"mhdscram optimise: terminated; nothing was written, "
                                        f"{out} keeps its earlier files"]


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="PR_SET_PDEATHSIG")
def test_a_killed_program_leaves_no_command_running(tmp_path):
    """kill -9 of the program's process (the supervisor) ends its command too."""
    from mhdscram.interrupts import descendants

    process = _program(BLOCKED_SOLVE, "optimise", "-o", str(tmp_path / "out"))
    assert process.stdout.readline().startswith("optimising")
    assert process.stdout.readline().startswith("SOLVING")
    below = descendants(process.pid)
    process.kill()
    process.wait(timeout=10)
    deadline = time.monotonic() + 10
    while not all(_gone(pid) for pid in below):
        assert time.monotonic() < deadline, [p for p in below if not _gone(p)]
        time.sleep(0.05)


SIGNAL_BEFORE_HANDLER = """
    import os, signal, sys
    from mhdscram.cli import main

    fork = os.fork

    def early():  # the signal comes in the child before its handler is set
        pid = fork()
        if pid == 0:
            os.kill(os.getpid(), signal.SIGTERM)
        return pid

    os.fork = early
    sys.exit(main())
"""

KILLED_CHILD = """
    import os, signal, sys
    import mhdscram.design.optimisation as optimisation
    from mhdscram.cli import main

    optimisation.optimise = lambda *a, **k: os.kill(os.getpid(), signal.SIGKILL)
    sys.exit(main())
"""


def test_a_signal_before_the_handler_and_a_killed_command_have_a_shells_exit_code(tmp_path):
    process = _program(SIGNAL_BEFORE_HANDLER, "check", str(ROOT / "designs" /
                                                           "thesis_base_case.yaml"))
    out, err = process.communicate(timeout=60)
    assert process.returncode == 143 and out == ""
    assert err.strip().splitlines() == ["mhdscram check: terminated"]
    process = _program(KILLED_CHILD, "optimise", "-o", str(tmp_path / "out"))
    _, err = process.communicate(timeout=60)
    assert process.returncode == 128 + signal.SIGKILL, err  # 137, as a shell says it


@pytest.mark.skipif(not pathlib.Path("/proc/self/task").is_dir(), reason="Linux /proc")
def test_ctrl_c_in_a_c_compile_is_exit_130_one_line_and_no_compiler_left(tmp_path):
    """system() ignores SIGINT while the compiler runs: the supervisor ends it anyway."""
    from mhdscram import cache
    from mhdscram.interrupts import descendants as _descendants

    if cache.compiler() is None:
        pytest.skip("no C compiler on PATH")
    process = subprocess.Popen([sys.executable, "-m", "mhdscram", "evaluate", "--mach", "9"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               env={**_env(), "MHDSCRAM_CACHE_DIR": str(tmp_path)})
    deadline = time.monotonic() + 120
    compiling = []
    while not compiling:
        assert process.poll() is None and time.monotonic() < deadline
        below = _descendants(process.pid)
        compiling = [pid for pid in below if _command_of(pid) in COMPILERS]
        time.sleep(0.02)
    process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=30)
    assert process.returncode == 130 and out == ""
    assert err.strip().splitlines() == ["mhdscram evaluate: interrupted"]
    time.sleep(0.2)
    assert all(_gone(pid) for pid in below)


COMPILERS = ("cc1", "gcc", "cc", "clang", "as", "ld", "collect2")


def _command_of(pid):
    try:
        return pathlib.Path(f"/proc/{pid}/comm").read_text().strip()
    except OSError:
        return ""


def test_an_interrupt_ipopt_swallowed_is_the_interrupt_not_a_result(tmp_path, monkeypatch,
                                                                     capsys):
    """CasADi turns the KeyboardInterrupt of an IPOPT callback into
    NonIpopt_Exception_Thrown; the command line still reports the interrupt."""
    import mhdscram.design.optimisation as optimisation

    def swallowed(problem, *args, **kwargs):
        try:
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(1.0)
        except KeyboardInterrupt:
            pass  # what IPOPT does with an exception thrown in a callback
        return _fake_result()

    monkeypatch.setattr(optimisation, "optimise", swallowed)
    assert main(["optimise", "-o", str(tmp_path)]) == 130
    assert capsys.readouterr().err.strip().splitlines() == [
        f"mhdscram optimise: interrupted; nothing was written, {tmp_path} keeps its earlier "
        "files"]
    assert not (tmp_path / "result.json").exists()


def _gone(pid):
    try:
        state = pathlib.Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()[0]
    except OSError:
        return True
    return state in ("Z", "X")


def test_ctrl_c_in_a_sweep_names_the_journal_that_holds_the_finished_points(tmp_path):
    sweep = tmp_path / "long.yaml"
    sweep.write_text("schema_version: 1\nname: long\nmode: evaluate\nbase: {mach: 10}\n"
                     "parameters:\n  magnetic_field: {start: 0.0, stop: 1.0, num: 2000}\n")
    out = tmp_path / "out"
    process = subprocess.Popen([sys.executable, "-m", "mhdscram", "sweep", str(sweep), "-o",
                                str(out)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True, env=_env())
    journal = out / "points.jsonl"
    deadline = time.monotonic() + 120
    while not (journal.exists() and journal.read_text().count("\n") >= 1):
        assert process.poll() is None and time.monotonic() < deadline
        time.sleep(0.05)
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=30)
    assert process.returncode == 130, err
    assert len(err.strip().splitlines()) == 1, err
    line = err.strip()
    assert line.startswith("mhdscram sweep: interrupted; ") and str(journal) in line
    assert not (out / "points.csv").exists() and not list(out.glob(".*.tmp"))


# --- item 5: output folders --------------------------------------------------------------

def test_a_folder_of_another_problem_or_command_is_refused_unless_forced(tmp_path, capsys):
    out = tmp_path / "out"
    output.claim(out, "sweep", "other-study")
    output.release()
    start = time.perf_counter()
    assert main(["optimise", "-o", str(out)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "holds the results of `sweep` for 'other-study'" in err[0]
    assert "--force" in err[0] and time.perf_counter() - start < 5.0
    unmarked = tmp_path / "unmarked"
    unmarked.mkdir()
    (unmarked / "points.jsonl").write_text("")  # a sweep's journal, written by the library
    assert main(["front", "--mach", "12", "-o", str(unmarked)]) == 1
    assert "holds the results of `sweep` (points.jsonl), not of `front`" in \
        capsys.readouterr().err
    output.claim(out, "optimise", "thesis-base-case-m12", force=True)  # --force
    output.release()
    assert json.loads((out / output.MARKER).read_text()) == {
        "command": "optimise", "name": "thesis-base-case-m12"}


def test_a_second_writer_to_one_folder_is_refused(tmp_path):
    out = tmp_path / "out"
    output.claim(out, "optimise", "thesis-base-case-m12")  # this process writes there
    try:
        done = subprocess.run([sys.executable, "-m", "mhdscram", "optimise", "-o", str(out)],
                              capture_output=True, text=True, env=_env(), timeout=60)
    finally:
        output.release()
    assert done.returncode == 1 and done.stdout == ""
    assert done.stderr.strip().splitlines() == [
        f"mhdscram optimise: error: another mhdscram run is writing to {out} (it holds "
        f"{out / output.LOCK}); wait for it or choose another folder"]


@pytest.mark.skipif(not hasattr(os, "fork"), reason="fork")
def test_a_forked_worker_does_not_keep_the_lock_and_dead_writers_spares_go(tmp_path):
    out = tmp_path / "out"
    output.claim(out, "figures", "thesis-figures")
    read, write = os.pipe()
    worker = os.fork()  # a figures pool's worker, left running
    if worker == 0:
        os.write(write, b"started")
        time.sleep(5)
        os._exit(0)
    try:
        assert os.read(read, 7) == b"started"
        output.release()
        dead = out / ".result.json.999999999.tmp"  # a writer killed with -9
        mine = out / f".result.json.{os.getpid()}.tmp"
        dead.write_text("half")
        mine.write_text("being written")
        output.claim(out, "figures", "thesis-figures")  # not refused: the lock is free
        assert not dead.exists() and mine.exists()
    finally:
        output.release()
        os.kill(worker, signal.SIGKILL)
        os.waitpid(worker, 0)
        os.close(read)
        os.close(write)


def test_nothing_is_renamed_into_place_once_interrupted(tmp_path):
    path = tmp_path / "result.json"
    path.write_text("earlier")
    output.INTERRUPTED.set()
    try:
        with pytest.raises(KeyboardInterrupt):
            output.write_text(path, "half of a later result")
    finally:
        output.INTERRUPTED.clear()
    assert path.read_text() == "earlier" and list(tmp_path.iterdir()) == [path]


def test_without_fcntl_the_lock_is_msvcrts(tmp_path, monkeypatch):
    import types

    calls = []

    def locking(fd, mode, size):
        calls.append((mode, size))
        if len(calls) > 1:
            raise OSError("locked")  # what Windows says to a second writer

    monkeypatch.setitem(sys.modules, "fcntl", None)  # import fcntl: ImportError
    monkeypatch.setitem(sys.modules, "msvcrt", types.SimpleNamespace(LK_NBLCK=2,
                                                                     locking=locking))
    try:
        output.claim(tmp_path / "out", "optimise", "p")
        with pytest.raises(MhdscramError, match="another mhdscram run is writing"):
            output.claim(tmp_path / "out", "optimise", "p")
    finally:
        output.release()
    assert calls == [(2, 1), (2, 1)]


def test_result_json_is_standard_with_a_status_and_csv_has_no_negative_zero(tmp_path):
    written = write_result(_fake_result(objective=math.nan), tmp_path)
    text = (tmp_path / "result.json").read_text()

    def refuse(constant):
        raise ValueError(f"not JSON: {constant}")

    data = json.loads(text, parse_constant=refuse)
    assert data["objective"] is None and data["status"] == "Maximum_Iterations_Exceeded"
    assert data["physics"]["conductivity_model"] == "constant"
    assert "-0.0" not in (tmp_path / "points.csv").read_text()
    assert [p.name for p in written] == ["result.json", "points.csv"]
    assert output.json_text({"a": np.float64(np.inf), "b": [np.nan, -0.0]}) == \
        '{\n  "a": null,\n  "b": [\n    null,\n    -0.0\n  ]\n}'
    assert output.csv_number(-0.0) == "0.0" and output.csv_number(np.nan) == ""


def test_a_sweeps_journal_and_files_are_standard_json(tmp_path, capsys, monkeypatch):
    from mhdscram.studies import sweep as sweep_module

    evaluate_row = sweep_module._evaluate_row

    def with_nan(inputs):  # a point whose figures are not numbers
        return {**evaluate_row(inputs), "total_isp": math.nan, "thrust": -math.inf}

    monkeypatch.setattr(sweep_module, "_evaluate_row", with_nan)
    assert main(["sweep", str(_tiny_sweep(tmp_path)), "-o", str(tmp_path / "out")]) == 0

    def refuse(constant):
        raise ValueError(f"not JSON: {constant}")

    journal, = (tmp_path / "out" / "points.jsonl").read_text().splitlines()
    row = json.loads(journal, parse_constant=refuse)["row"]
    assert row["total_isp"] is None and row["thrust"] is None
    point, = json.loads((tmp_path / "out" / "points.json").read_text(),
                        parse_constant=refuse)["points"]
    assert point["total_isp"] is None


# --- item 4: runaway inputs and check = optimise's rules ---------------------------------

def _check(tmp_path, capsys, text, name="p.yaml"):
    path = tmp_path / name
    path.write_text(text)
    start = time.perf_counter()
    code = main(["check", str(path)])
    assert time.perf_counter() - start < 5.0  # before any build or solve
    return code, capsys.readouterr().err.strip().splitlines(), path


def _line(text, needle):
    return next(i for i, line in enumerate(text.splitlines(), 1) if needle in line)


@pytest.mark.parametrize("edit, key, message", [
    (("combustor_steps: 50", "combustor_steps: 50\n  nozzle_open_steps: 1000000"),
     "physics.nozzle_open_steps", "must be at most 2000 (the step-count cap), got 1000000"),
    (("  seed_mass_fraction: {initial: 0.01, lower: 0.001, upper: 0.05, scale: 0.01}\n", ""),
     "physics.conductivity_model", "'seeded' needs seed_mass_fraction > 0"),
    (("seed_mass_fraction: {initial: 0.01, lower: 0.001", "seed_mass_fraction: {initial: 0.01, "
      "lower: 0.0"), "design_variables.seed_mass_fraction.lower", "must be positive with "
                                                                  "conductivity_model 'seeded'"),
    (("objective: {maximize: isp}", "objective: {minimize: magnet_mass}"),
     "objective.minimize", "magnet_mass needs physics.magnet_specific_stored_energy"),
    (("name: seeded-power-m10", "name: .."), "name", "must be letters, digits, '.', '_' or "
     "'-' and not a path such as '..'"),
    (("  load_factor: {", "  conductivity: {initial: 100, lower: 10, upper: 500}\n"
                          "  load_factor: {"), "design_variables.conductivity",
     "is not used by conductivity_model 'seeded'"),
])
def test_check_refuses_what_optimise_would_with_file_and_line(tmp_path, capsys, edit, key,
                                                              message):
    text = SEEDED.replace(*edit)
    assert text != SEEDED
    code, err, path = _check(tmp_path, capsys, text)
    assert code == 1 and len(err) == 1
    where, _, said = err[0].partition(f": {key}: ")
    assert said.startswith(message) and where.startswith(f"{path}:")
    assert where.rpartition(":")[2].isdigit()  # a line, never '-'


def test_a_schedule_named_as_a_path_is_refused(tmp_path, capsys):
    text = (ROOT / "designs" / "multipoint_m8_m12.yaml").read_text()
    code, err, path = _check(tmp_path, capsys, text.replace("name: multipoint-m8-m12",
                                                            "name: .."))
    assert code == 1 and err == [
        f"{path}:{_line(text, 'name: ')}: name: must be letters, digits, '.', '_' or '-' and "
        "not a path such as '..' (it names the output folder), got '..'"]


def test_every_bad_physics_option_is_reported_at_once(tmp_path, capsys):
    text = SEEDED.replace("chemistry: equilibrium", "chemistry: wrong").replace(
        "seed: K", "seed: Na").replace("electrodes: continuous_faraday", "electrodes: bogus")
    code, err, path = _check(tmp_path, capsys, text)
    assert code == 1
    assert [line.split(": ")[1] for line in err] == [
        "physics.chemistry", "physics.seed", "physics.electrodes"]
    assert err[1] == f"{path}:{_line(text, 'seed: Na')}: physics.seed: seed must be one of " \
                     "'K', 'Cs', not 'Na'"


def test_an_option_that_needs_another_is_checked_with_it(tmp_path, capsys):
    """Options checked together: a sheath drop beside its loss model, sections beside the
    wiring they load, pass; the loss model without its drop is one line naming the drop."""
    together = SEEDED.replace("combustor_steps: 50", "combustor_steps: 50\n"
                              "  electrode_losses: sheath\n  electrode_sheath_drop: 100.0\n"
                              "  electrode_sections: 2")
    code, err, _ = _check(tmp_path, capsys, together)
    assert (code, err) == (0, [])
    alone = SEEDED.replace("combustor_steps: 50",
                           "combustor_steps: 50\n  electrode_losses: sheath")
    code, err, path = _check(tmp_path, capsys, alone, name="q.yaml")
    assert code == 1 and len(err) == 1
    assert err[0].startswith(f"{path}:")
    assert ": physics: electrode_losses='sheath' needs electrode_sheath_drop [V]" in err[0]


def test_huge_sweeps_are_refused_at_once_without_forming_their_points(tmp_path, capsys):
    head = "schema_version: 1\nname: huge\nmode: evaluate\nbase: {mach: 10}\nparameters:\n"
    values = "[" + ", ".join(str(1.0 + i / 1000) for i in range(1000)) + "]"
    for body, said in (
            ("  magnetic_field: {start: 0, stop: 1, num: 1000000000}\n",
             "parameters.magnetic_field.num: must be an integer from 1 to 100000"),
            (f"  load_factor: {values}\n  magnetic_field: {values}\n  conductivity: {values}\n",
             "parameters: make 1,000,000,000 points; a sweep may have at most 100,000")):
        sweep = tmp_path / "huge.yaml"
        sweep.write_text(head + body)
        start = time.perf_counter()
        assert main(["sweep", str(sweep), "-o", str(tmp_path / "out")]) == 1
        err = capsys.readouterr().err.strip().splitlines()
        assert time.perf_counter() - start < 5.0
        assert len(err) == 1 and said in err[0] and err[0].startswith(f"{sweep}:")


def test_sweep_names_that_are_paths_are_refused(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)  # were it let through, results/.. is tmp_path, not the repo
    sweep = tmp_path / "s.yaml"
    sweep.write_text("schema_version: 1\nname: ..\nmode: evaluate\nbase: {mach: 10}\n"
                     "parameters:\n  magnetic_field: [0.5]\n")
    assert main(["sweep", str(sweep)]) == 1
    assert "name: must be letters, digits" in capsys.readouterr().err


# --- item 8: the smaller defects ---------------------------------------------------------

def _tiny_sweep(tmp_path):
    sweep = tmp_path / "tiny.yaml"
    sweep.write_text("schema_version: 1\nname: tiny\nmode: evaluate\nbase: {mach: 10}\n"
                     "parameters:\n  magnetic_field: [0.5]\n")
    return sweep


def test_a_bad_or_unreachable_scheduler_is_one_line(tmp_path, capsys, monkeypatch):
    pytest.importorskip("distributed")
    from mhdscram.studies import sweep as sweep_module

    sweep = _tiny_sweep(tmp_path)
    assert main(["sweep", str(sweep), "-o", str(tmp_path / "a"), "--scheduler", "notaurl"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["mhdscram sweep: error: --scheduler: 'notaurl' is not a scheduler address "
                   "such as tcp://HOST:PORT"]
    monkeypatch.setattr(sweep_module, "SCHEDULER_TIMEOUT", 0.5)
    assert main(["sweep", str(sweep), "-o", str(tmp_path / "b"), "--scheduler",
                 "tcp://127.0.0.1:1"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "cannot reach the Dask scheduler at tcp://127.0.0.1:1" in err[0]


@pytest.mark.parametrize("argv, said", [
    (["figures", "--jobs", "0"], "--jobs: must be at least 1, got 0"),
    (["front", "--mach", "12", "-n", "1"], "--points: must be at least 2, got 1"),
])
def test_counts_below_their_help_are_refused(tmp_path, capsys, argv, said):
    assert main(argv + ["-o", str(tmp_path)]) == 1
    assert capsys.readouterr().err.strip().splitlines() == [f"mhdscram {argv[0]}: error: {said}"]


def test_help_lines_are_whole_sentences(capsys):
    sub = next(a for a in _parser()._actions if a.dest == "command")
    for choice in sub._choices_actions:
        doc = " ".join(sub.choices[choice.dest].description.split())
        assert doc.startswith(choice.help) and doc[len(choice.help)] in ".;:"
    assert first_sentence("Evaluate the whole\n    engine. More.") == "Evaluate the whole engine"
    assert first_sentence("Optimise (default: the base case), and write.") == \
        "Optimise (default: the base case), and write"


def test_validate_json_and_a_subcommands_usage(capsys):
    assert main(["validate", "--table", "4.3", "--json"]) == 0
    table, = json.loads(capsys.readouterr().out)
    assert table["name"] == "4.3" and table["ok"] and table["rows"][0]["cells"]
    with pytest.raises(SystemExit) as info:
        main(["validate", "--bogus"])
    assert info.value.code == 1
    err = capsys.readouterr().err
    assert err.startswith("usage: mhdscram validate") and "unrecognized arguments: --bogus" in err


def test_a_closed_output_pipe_is_no_traceback():
    process = subprocess.Popen([sys.executable, "-m", "mhdscram", "gas", "--temperature",
                                "2500", "--pressure", "1e5"], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, env=_env())
    process.stdout.close()  # the reader has gone before anything is written (| head -0)
    err = process.stderr.read().decode()
    assert process.wait(timeout=60) == 141 and err == ""


def test_bad_engine_options_are_the_projects_input_errors():
    for options, field in (({"seed": "Na"}, "seed"), ({"electrodes": "faraday"}, "electrodes"),
                           ({"combustor_steps": 2}, "combustor_steps"),
                           ({"hall_parameter_per_tesla": -1.0}, "hall_parameter_per_tesla")):
        with pytest.raises(OptionError) as info:
            EngineConfig(**options)
        assert isinstance(info.value, (InputError, MhdscramError, ValueError))
        assert info.value.field == field and str(info.value).startswith(field)


def test_design_result_is_importable_as_api_md_says():
    import mhdscram as ms

    assert ms.DesignResult is core.DesignResult and "DesignResult" in ms.__all__


def test_an_evaluation_sweep_takes_every_physics_option(tmp_path, capsys, monkeypatch):
    from mhdscram.analysis import evaluate
    from mhdscram.studies import sweep as sweep_module

    bad = tmp_path / "bad.yaml"
    bad.write_text("schema_version: 1\nname: bad\nmode: evaluate\nbase: {mach: 10}\n"
                   "parameters:\n  electrodes: [hall, bogus]\n")
    assert main(["sweep", str(bad), "-o", str(tmp_path / "out")]) == 1
    assert capsys.readouterr().err.strip().splitlines() == [
        f"{bad}:6: parameters.electrodes[1]: must be one of segmented_faraday, "
        "continuous_faraday, hall, got 'bogus'"]
    inputs = {**sweep_module._evaluate_defaults(), "mach": 12.0,
              "chemistry": "equilibrium"}  # with the thesis' enthalpy: no such engine
    row = sweep_module._evaluate_row(inputs)
    assert row["status"] == "failed" and row["reason"].startswith("chemistry='equilibrium'")
    thesis = evaluate(12.0)
    monkeypatch.setattr(sweep_module, "evaluate", lambda *a, **k: thesis)  # no seeded build
    seeded = sweep_module._evaluate_row({**inputs, "chemistry": "frozen",
                                         "conductivity_model": "seeded",
                                         "seed_mass_fraction": 0.01})
    assert seeded["status"] == "ok" and seeded["conductivity"] is None and seeded["seed"] == "K"
    constant = sweep_module._evaluate_row({**inputs, "chemistry": "frozen"})
    assert constant["conductivity"] == 100.0 and constant["seed"] is None
