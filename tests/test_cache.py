"""The persistent cache of compiled functions, and one engine function for every Mach number.

Every test that looks at cache behaviour points ``MHDSCRAM_CACHE_DIR`` at its own
temporary directory; the rest of the suite uses the user's cache and gains from it.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
import warnings
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

import mhdscram as ms
from mhdscram import cache
from mhdscram import numerics as nx
from mhdscram.config import EngineConfig
from mhdscram.engine import BASE_CASE, DESIGN, engine_function

from conftest import default_sigint

needs_compiler = pytest.mark.skipif(cache.compiler() is None, reason="no C compiler on PATH")


def _run(script: str, env: dict) -> dict:
    """Run ``script`` in a fresh Python process; it prints one JSON line last."""
    done = subprocess.run([sys.executable, "-c", textwrap.dedent(script)], env=env,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    return json.loads(done.stdout.strip().splitlines()[-1])


EVALUATE = """
    import json
    import mhdscram as ms
    from mhdscram import cache
    r = ms.evaluate(9.0)
    print(json.dumps({"total_isp": r.total_isp, "thrust": r.thrust, **cache.LOADS}))
"""


@needs_compiler
def test_a_second_process_loads_the_cache_and_compiles_nothing(tmp_path):
    """The compiler on PATH logs every call: the second process makes none, same numbers."""
    log = tmp_path / "compiler.log"
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    wrapper = bin_dir / "gcc"
    wrapper.write_text(f'#!/bin/sh\necho "$@" >> {log}\nexec {cache.compiler()} "$@"\n')
    wrapper.chmod(0o755)
    env = {**os.environ, "MHDSCRAM_CACHE_DIR": str(tmp_path / "cache"),
           "PATH": f"{bin_dir}{os.pathsep}{os.environ['PATH']}"}
    env.pop("MHDSCRAM_CACHE", None)
    first = _run(EVALUATE, env)
    calls = log.read_text().count("\n")
    assert first["misses"] == 1 and calls > 0
    second = _run(EVALUATE, env)
    assert second["hits"] == 1 and second["misses"] == 0
    assert log.read_text().count("\n") == calls  # no compiler ran
    assert second["total_isp"] == first["total_isp"] and second["thrust"] == first["thrust"]
    build = tmp_path / "cache" / "build"
    assert not list(build.iterdir())  # no compile or extracted files left behind


INTERRUPTED = """
    import sys
    import mhdscram as ms
    print("building", flush=True)
    ms.evaluate(9.0)
"""


@needs_compiler
def test_a_failed_compile_is_not_stored(tmp_path):
    """A compiler that fails: the virtual machine gives the same numbers, nothing is stored
    (an entry would keep the slow function under a key that promises compiled code)."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    (bin_dir / "gcc").write_text("#!/bin/sh\nexit 1\n")
    (bin_dir / "gcc").chmod(0o755)
    env = {**os.environ, "MHDSCRAM_CACHE_DIR": str(tmp_path / "cache"),
           "PATH": f"{bin_dir}{os.pathsep}{os.environ['PATH']}"}
    env.pop("MHDSCRAM_CACHE", None)
    failed = _run(EVALUATE, env)
    assert failed["failed_compiles"] > 0
    assert not list((tmp_path / "cache").glob(f"*{cache.SUFFIX}"))
    assert not list((tmp_path / "cache" / "build").iterdir())
    assert failed["total_isp"] == pytest.approx(ms.evaluate(9.0).total_isp, rel=1e-12)


@needs_compiler
def test_ctrl_c_during_a_compile_leaves_nothing_behind(tmp_path):
    import signal
    import time

    env = {**os.environ, "MHDSCRAM_CACHE_DIR": str(tmp_path / "cache")}
    env.pop("MHDSCRAM_CACHE", None)
    run = subprocess.Popen([sys.executable, "-c", textwrap.dedent(INTERRUPTED)], env=env,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                           start_new_session=True, preexec_fn=default_sigint)
    assert run.stdout.readline().strip() == "building"
    build = tmp_path / "cache" / "build"
    deadline = time.time() + 120
    while not (build.is_dir() and any(build.glob("jit_tmp*"))) and time.time() < deadline:
        time.sleep(0.02)  # wait for the first compile to start
    os.killpg(run.pid, signal.SIGINT)  # as a terminal's Ctrl-C: the compiler gets it too
    run.communicate(timeout=300)
    # Either Python took the interrupt (and stops), or it landed in the compiler (the
    # step falls back to the virtual machine and the process goes on): in both cases no
    # compile file stays, no half-written entry, and no entry of a half-compiled build.
    assert not list(build.iterdir())
    assert not list((tmp_path / "cache").glob("*.tmp"))
    assert not list((tmp_path / "cache").glob(f"*{cache.SUFFIX}"))


def test_compile_files_go_when_an_hour_old(private_cache):
    """Files a killed process left in build/ are removed at exit once an hour old
    (docs/performance.md), younger ones (another process's compile) are kept."""
    import time

    build = private_cache / "build"
    build.mkdir(parents=True)
    now = time.time()
    ages = {"jit_tmp_old.c": 3660.0, "jit_tmp_young.c": 3540.0,
            "tmp_casadi_compiler_shell_old": 7200.0}
    for name, age in ages.items():
        (build / name).write_text("int x;\n")
        os.utime(build / name, (now - age, now - age))
    cache._remove_stale_build_files()
    assert sorted(p.name for p in build.iterdir()) == ["jit_tmp_young.c"]


def _tiny(scale: float) -> ca.Function:
    x = ca.SX.sym("x")
    return ca.Function("tiny", [x], [scale * ca.sin(x) + x**2], cache.jit_options())


@pytest.fixture
def private_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("MHDSCRAM_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("MHDSCRAM_CACHE", raising=False)
    return tmp_path / "cache"


def test_a_changed_model_gets_a_new_entry(private_cache, monkeypatch):
    """A new spec (configuration) or new model source gives a new key; the old one is replaced."""
    built = []

    def build(scale):
        built.append(scale)
        return _tiny(scale)

    f = cache.persistent_function("tiny", ("scale", 2.0), lambda: build(2.0))
    g = cache.persistent_function("tiny", ("scale", 2.0), lambda: build(2.0))
    assert built == [2.0] and float(g(0.3)) == float(f(0.3))
    h = cache.persistent_function("tiny", ("scale", 3.0), lambda: build(3.0))
    assert built == [2.0, 3.0] and float(h(0.3)) == pytest.approx(3 * np.sin(0.3) + 0.09, 1e-15)
    assert len(cache.entries()) == 2
    monkeypatch.setitem(cache._FINGERPRINT, "value", "edited model source")
    cache.persistent_function("tiny", ("scale", 2.0), lambda: build(2.0))
    assert built == [2.0, 3.0, 2.0]
    assert len(cache.entries()) == 2  # the earlier model version of ("scale", 2.0) went


def test_the_fingerprint_follows_every_source_byte(tmp_path):
    source = tmp_path / "model.py"
    source.write_text("K = 0.007\n")
    before = cache.fingerprint(tmp_path, [source])
    source.write_text("K = 0.0070001\n")
    assert cache.fingerprint(tmp_path, [source]) != before
    assert Path(cache.__file__).resolve() in cache._source_files()


def test_the_engine_key_depends_on_the_configuration():
    base = EngineConfig()
    assert cache.key("engine", base) == cache.key("engine", EngineConfig())
    assert cache.key("engine", base) != cache.key(
        "engine", EngineConfig(combustor_friction_coefficient=0.008))


FILL = """
    import json, sys, time
    import casadi as ca
    from mhdscram import cache
    while time.time() < float(sys.argv[1]):  # start together
        time.sleep(0.005)
    x = ca.SX.sym("x")
    f = cache.persistent_function(
        "race", "same", lambda: ca.Function("race", [x], [ca.exp(x) * x], cache.jit_options()))
    print(json.dumps({"value": float(f(0.7)), **cache.LOADS}))
"""


def test_two_processes_filling_the_cache_at_once_both_succeed(private_cache):
    import time

    env = {**os.environ, "MHDSCRAM_CACHE_DIR": str(private_cache)}
    start = str(time.time() + 1.5)
    runs = [subprocess.Popen([sys.executable, "-c", textwrap.dedent(FILL), start], env=env,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            for _ in range(2)]
    results = []
    for run in runs:
        out, err = run.communicate(timeout=300)
        assert run.returncode == 0, err[-2000:]
        results.append(json.loads(out.strip().splitlines()[-1]))
    assert [r["value"] for r in results] == [np.exp(0.7) * 0.7] * 2
    assert len(cache.entries()) == 1 and not list(private_cache.glob("*.tmp"))
    third = cache.persistent_function("race", "same", lambda: pytest.fail("not loaded"))
    assert float(third(0.7)) == np.exp(0.7) * 0.7


ELSEWHERE = """
import casadi as ca
from mhdscram import cache

def build(scale):
    x = ca.SX.sym("x")
    return cache.persistent_function("elsewhere", scale, lambda: ca.Function(
        "tiny", [x], [scale * ca.sin(x) + x**2], cache.jit_options()))
"""


@needs_compiler
def test_a_function_built_in_a_second_process_is_loaded_here(private_cache, tmp_path,
                                                              monkeypatch):
    """What solve() does with the re-check's engine while it builds the NLP: a second
    process builds and stores it, this one then loads it and builds nothing."""
    (tmp_path / "elsewhere_target.py").write_text(textwrap.dedent(ELSEWHERE))
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(
        [str(tmp_path)] + [p for p in sys.path if p]))
    process = cache.build_elsewhere("elsewhere", 3.0, "elsewhere_target:build")
    assert process is not None
    cache.finish_elsewhere(process)
    assert process.returncode == 0
    loaded = cache.persistent_function("elsewhere", 3.0, lambda: pytest.fail("not loaded"))
    assert float(loaded(0.7)) == pytest.approx(3.0 * np.sin(0.7) + 0.49, rel=1e-15)
    assert cache.build_elsewhere("elsewhere", 3.0, "elsewhere_target:build") is None  # stored
    monkeypatch.setenv("MHDSCRAM_CACHE", "0")
    assert cache.build_elsewhere("elsewhere", 4.0, "elsewhere_target:build") is None  # off
    assert not list(private_cache.glob("*.tmp"))


def test_an_unwritable_cache_costs_only_speed(tmp_path, monkeypatch):
    blocker = tmp_path / "a-file"
    blocker.write_text("not a directory")
    monkeypatch.setenv("MHDSCRAM_CACHE_DIR", str(blocker / "cache"))
    monkeypatch.setattr(cache, "_WARNED", set())
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        f = cache.persistent_function("tiny", "unwritable", lambda: _tiny(2.0))
        g = cache.persistent_function("tiny", "unwritable", lambda: _tiny(2.0))
    assert float(f(0.3)) == float(g(0.3)) == pytest.approx(2 * np.sin(0.3) + 0.09, 1e-15)
    assert [w.category for w in caught] == [cache.CacheWarning]  # one line, once


def test_a_spec_with_a_memory_address_is_not_stored(private_cache):
    f = cache.persistent_function("tiny", ("objective", lambda x: x), lambda: _tiny(1.0))
    assert float(f(0.3)) == pytest.approx(np.sin(0.3) + 0.09, 1e-15) and not cache.entries()


def test_switched_off_it_neither_reads_nor_writes(private_cache, monkeypatch):
    monkeypatch.setenv("MHDSCRAM_CACHE", "0")
    cache.persistent_function("tiny", "off", lambda: _tiny(1.0))
    assert not cache.entries()


def test_clear_empties_the_cache(private_cache):
    cache.persistent_function("tiny", "clear", lambda: _tiny(1.0))
    assert cache.size() > 0
    assert cache.clear() == 1 and cache.size() == 0 and not cache.entries()


def test_the_cache_command_shows_place_and_size_and_clears(private_cache, capsys):
    from mhdscram.cli import main

    cache.persistent_function("tiny", "cli", lambda: _tiny(1.0))
    assert main(["cache"]) == 0
    shown = capsys.readouterr().out
    assert str(private_cache) in shown and "1 entr" in shown
    assert main(["cache", "--clear"]) == 0
    assert "removed 1" in capsys.readouterr().out and not cache.entries()


# --- one engine function for every flight Mach number ---------------------------------------

def test_the_general_function_takes_mach_and_matches_the_bound_one():
    general = engine_function()
    assert general.name_in() == ["mach", *DESIGN]
    design = [BASE_CASE[k] for k in DESIGN]
    for mach in (8.0, 11.5):
        bound = engine_function(mach)
        assert bound.name_in() == list(DESIGN)
        a = general(mach, *design)
        b = bound(*design)
        i = general.name_out().index("total_isp")
        assert float(a[i]) == pytest.approx(float(b[i]), rel=1e-12)
        assert float(a[i]) == pytest.approx(ms.evaluate(mach).total_isp, rel=1e-12)


def test_a_new_mach_number_builds_nothing():
    ms.evaluate(8.0)
    sizes = {kind: len(c) for kind, c in nx._SOLVERS.items()}
    for mach in (8.123, 9.7, 13.01):
        ms.evaluate(mach)
    assert {kind: len(c) for kind, c in nx._SOLVERS.items()} == sizes


def test_bound_functions_are_bounded_and_clearable():
    for i in range(nx.SOLVER_CACHE_SIZE + 10):
        engine_function(8.0 + 0.01 * i)
    assert len(nx._SOLVERS["engine_bound"]) == nx.SOLVER_CACHE_SIZE
    ms.clear_caches()
    assert all(len(c) == 0 for c in nx._SOLVERS.values())


def test_thrust_derivative_in_mach_matches_central_differences():
    """d(total Isp)/dM0 through the symbolic atmosphere inverse and the inlet rootfinders.

    Virtual machine (no compile) to keep the test lean; the JIT gives the same operations.
    Step 1e-4 in M0: truncation ~h^2 f''' and rounding ~1e-13/h both far below 1e-5 relative.
    """
    general = engine_function(config=EngineConfig(jit=False))
    m = ca.MX.sym("m")
    design = [BASE_CASE[k] for k in DESIGN]
    isp = general.call([m, *design])[general.name_out().index("total_isp")]
    slope = ca.Function("slope", [m], [ca.jacobian(isp, m)])
    value = ca.Function("value", [m], [isp])
    for mach in (8.5, 12.0):
        h = 1e-4
        central = (float(value(mach + h)) - float(value(mach - h))) / (2 * h)
        assert float(slope(mach)) == pytest.approx(central, rel=1e-5)


def _rss_mb() -> float:
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


@pytest.mark.skipif(not Path("/proc/self/statm").exists(), reason="needs /proc")
def test_a_thousand_mach_numbers_leave_memory_flat():
    """Rare Mach numbers where the exact model's thermal balance sits on the cooling
    cascade's kink raise ModelLimitError; they count as visited all the same."""
    machs = np.linspace(8.0, 12.0, 1000)

    def visit(mach):
        try:
            ms.evaluate(float(mach), choke_rule=False)
        except ms.ModelLimitError:
            pass

    for mach in machs[:20]:  # warm up (allocator pools, first calls)
        visit(mach)
    before = _rss_mb()
    for mach in machs[20:]:
        visit(mach)
    assert _rss_mb() - before < 50.0


# --- progress of long builds ------------------------------------------------------------

def test_a_build_time_is_measured_and_offered_as_the_next_estimate(private_cache):
    """The estimate is this machine's measurement: the same function's (an earlier model
    version), else the same role's with the same physics; none before any build."""
    import time

    config = EngineConfig()
    assert cache.expected_seconds("slow", config) is None

    def slow():
        time.sleep(0.3)
        return _tiny(1.0)

    cache.persistent_function("slow", config, slow)
    measured = cache.expected_seconds("slow", config)
    assert 0.3 <= measured < 60
    assert cache.expected_seconds("slow", (config, "another NLP")) == measured  # same physics
    assert cache.expected_seconds("slow", "no configuration") is None


def test_the_progress_bar_counts_against_the_estimate_and_ends_with_its_parent():
    """The bar's process (a CasADi build holds the interpreter lock, so a thread could not
    draw) shows seconds against the estimate and ends when its parent's pipe closes."""
    import time

    bar = subprocess.Popen([sys.executable, "-c", cache._PROGRESS, "building engine", "40"],
                           stdin=subprocess.PIPE, stderr=subprocess.PIPE)
    time.sleep(2.5)
    bar.stdin.close()  # what the parent's exit does
    drawn = bar.stderr.read()
    assert bar.wait(timeout=30) == 0
    assert b"building engine: 1 of about 40 s (measured here before)" in drawn


@needs_compiler
def test_a_large_function_is_differentiated_one_direction_at_a_time(tmp_path, monkeypatch):
    """Above cache.LARGE_FUNCTION instructions (lowered here so that a small function
    counts), a derivative in five directions is five calls of the compiled one-direction
    derivative: nothing of five directions is compiled, and the Jacobian is exact."""
    log = tmp_path / "compiled.log"
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    (bin_dir / "gcc").write_text(
        "#!/bin/sh\nfor a in \"$@\"; do case \"$a\" in *.c) "
        f"grep -o 'int [a-z0-9_]*big(' \"$a\" >> {log};; esac; done\n"
        f"exec {cache.compiler()} \"$@\"\n")
    (bin_dir / "gcc").chmod(0o755)
    monkeypatch.setenv("PATH", f"{bin_dir}{os.pathsep}{os.environ['PATH']}")
    monkeypatch.setenv("MHDSCRAM_CACHE_DIR", str(tmp_path / "cache"))
    x = ca.SX.sym("x", 5)
    plain = ca.Function("big", [x], [ca.sin(x) * ca.exp(x[0]) + x[1] * x[4] ** 2])
    assert "max_num_dir" not in cache.jit_options(plain.n_instructions())
    monkeypatch.setattr(cache, "LARGE_FUNCTION", 5)
    big = ca.Function("big", [x], [plain(x)], cache.jit_options(plain.n_instructions()))
    at = [0.3, -0.2, 0.5, 1.1, 0.7]
    z = ca.MX.sym("z", 5)  # as an engine calls a step: inside an MX graph, in a mapaccum
    marched = big.mapaccum("marched", 2, [0], [0], {"base": 2})(z)
    jacobian = np.array(ca.Function("jacobian", [z], [ca.jacobian(marched[:, 0], z)])(at))
    exact = np.array(ca.Function("j", [x], [ca.jacobian(plain(x), x)])(at))
    assert jacobian == pytest.approx(exact, rel=1e-14, abs=1e-15)  # same operations
    compiled = set(log.read_text().split())
    assert "fwd1_big(" in compiled and not any(c.startswith("fwd5") for c in compiled)
