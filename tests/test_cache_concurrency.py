"""The persistent cache shared by many processes, and the checks before anything is loaded.

Each test has its own cache directory and uses tiny functions (a compile of well under a
second), so the whole file stays cheap; the engine's entries follow the same code paths.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
import warnings

import casadi as ca
import numpy as np
import pytest

from mhdscram import cache

needs_compiler = pytest.mark.skipif(cache.compiler() is None, reason="no C compiler on PATH")


@pytest.fixture
def private_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("MHDSCRAM_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("MHDSCRAM_CACHE", raising=False)
    monkeypatch.delenv(cache.ENV_LIMIT, raising=False)
    monkeypatch.setattr(cache, "_WARNED", set())
    return tmp_path / "cache"


def _tiny(scale: float, compiled: bool = True) -> ca.Function:
    x = ca.SX.sym("x")
    return ca.Function("tiny", [x], [scale * ca.sin(x) + x**2],
                       cache.jit_options() if compiled else {})


def _value(scale: float, x: float) -> float:
    return scale * np.sin(x) + x**2


LOADER = """
    import json, os, sys, time
    from mhdscram import cache
    start, rounds = float(sys.argv[1]), int(sys.argv[2])
    while time.time() < start:
        time.sleep(0.005)
    values, mapped = [], set()
    for _ in range(rounds):  # load, map and call the same entry again and again
        f = cache.persistent_function("shared", 2.0, lambda: 1 / 0)
        values.append(float(f(0.7)))
        mapped |= {line.split()[-1] for line in open("/proc/self/maps")
                   if line.rstrip().endswith(".so") and "/build/" in line}
    print(json.dumps({"values": values, "mapped": sorted(mapped), "hits": cache.LOADS["hits"],
                      "own": str(cache.load_directory())}))
"""


@needs_compiler
@pytest.mark.skipif(not os.path.exists("/proc/self/maps"), reason="needs /proc")
def test_many_processes_load_one_entry_at_once_each_from_its_own_copy(private_cache):
    """Six processes load one compiled entry 15 times each, all at the same moment. Before,
    every load wrote the embedded library to the one path it was compiled at, so a load
    rewrote the file another process had mapped (a bus error, exit 135, in 3-4 runs of 24
    of three optimisations). Now each process maps only libraries in its own directory,
    every process ends with exit 0 and the same numbers, and nothing stays behind."""
    cache.persistent_function("shared", 2.0, lambda: _tiny(2.0))
    env = {**os.environ, "MHDSCRAM_CACHE_DIR": str(private_cache)}
    start = str(time.time() + 2.0)
    runs = [subprocess.Popen([sys.executable, "-c", textwrap.dedent(LOADER), start, "15"],
                             env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            for _ in range(6)]
    results = []
    for run in runs:
        out, err = run.communicate(timeout=300)
        assert run.returncode == 0, err[-2000:]
        results.append(json.loads(out.strip().splitlines()[-1]))
    for result in results:
        assert result["values"] == [_value(2.0, 0.7)] * 15 and result["hits"] == 15
        assert result["mapped"] and all(path.startswith(result["own"] + os.sep)
                                        for path in result["mapped"])
    owners = [set(r["mapped"]) for r in results]
    assert all(a.isdisjoint(b) for i, a in enumerate(owners) for b in owners[i + 1:])
    assert not list((private_cache / "build").glob("load-*"))  # removed at exit


def test_a_truncated_entry_is_rebuilt_without_a_word_from_casadi(private_cache, capfd):
    """An entry cut short (a full disk, a killed copy) fails the length check before
    CasADi reads it: rebuilt and replaced, and nothing is printed (CasADi printed a
    deserialisation warning on such a file before)."""
    cache.persistent_function("cut", 1.0, lambda: _tiny(1.0, compiled=False))
    (path,) = cache.entries()
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    capfd.readouterr()
    built = []
    f = cache.persistent_function("cut", 1.0, lambda: built.append(1) or _tiny(1.0, False))
    assert built == [1] and float(f(0.3)) == pytest.approx(_value(1.0, 0.3), rel=1e-15)
    assert capfd.readouterr() == ("", "")
    assert path.read_bytes() == data  # replaced by a whole entry
    assert float(cache.persistent_function("cut", 1.0, lambda: pytest.fail("rebuilt"))(0.3)) \
        == pytest.approx(_value(1.0, 0.3), rel=1e-15)


def test_an_entry_with_one_changed_byte_is_not_loaded(private_cache):
    """Same length, one byte of the body changed: the SHA-256 check refuses it."""
    cache.persistent_function("flip", 1.0, lambda: _tiny(1.0, compiled=False))
    (path,) = cache.entries()
    data = bytearray(path.read_bytes())
    data[-10] ^= 0x01
    path.write_bytes(bytes(data))
    built = []
    cache.persistent_function("flip", 1.0, lambda: built.append(1) or _tiny(1.0, False))
    assert built == [1]


def _refused_once(private_cache):
    """The cache directory is refused with one warning: built each time, nothing read or
    written."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        built = []
        for _ in range(2):
            f = cache.persistent_function("stored", 3.0,
                                          lambda: built.append(1) or _tiny(3.0, False))
    assert built == [1, 1] and float(f(0.2)) == pytest.approx(_value(3.0, 0.2), rel=1e-15)
    assert [w.category for w in caught] == [cache.CacheWarning]
    assert "refusing" in str(caught[0].message)
    return [p.name for p in cache.entries()]


def test_a_cache_directory_others_may_write_is_refused(private_cache, monkeypatch):
    """Group- or world-writable: the stored entry (planted before) is not loaded, nothing
    new is written, and a second process would not be asked to build either."""
    cache.persistent_function("stored", 3.0, lambda: _tiny(3.0, False))
    before = [p.name for p in cache.entries()]
    monkeypatch.setattr(cache, "_TRUST", {})
    private_cache.chmod(0o777)
    try:
        assert _refused_once(private_cache) == before
        assert cache.build_elsewhere("stored", 4.0, "math:sqrt") is None
    finally:
        private_cache.chmod(0o700)


@pytest.mark.skipif(not hasattr(os, "getuid") or os.getuid() != 0,
                    reason="giving a directory to another user needs root")
def test_a_cache_directory_of_another_user_is_refused(private_cache, monkeypatch):
    cache.persistent_function("stored", 3.0, lambda: _tiny(3.0, False))
    before = [p.name for p in cache.entries()]
    monkeypatch.setattr(cache, "_TRUST", {})
    os.chown(private_cache, 4242, -1)
    try:
        assert _refused_once(private_cache) == before
    finally:
        os.chown(private_cache, 0, -1)


def test_the_least_recently_used_entries_go_beyond_the_cap(private_cache, monkeypatch):
    """Three entries of about 4 kB under a 10 kB cap: storing the third removes the one
    used longest ago (a load counts as a use), not the one just loaded."""
    for scale in (1.0, 2.0):
        cache.persistent_function("lru", scale, lambda s=scale: _tiny(s, compiled=False))
    sizes = [p.stat().st_size for p in cache.entries()]
    monkeypatch.setenv(cache.ENV_LIMIT, str(2.5 * max(sizes) / 1e6))
    old = time.time() - 100
    for scale, age in ((1.0, 50), (2.0, 0)):
        os.utime(cache.entry_path("lru", scale), (old + age, old + age))
    cache.persistent_function("lru", 1.0, lambda: pytest.fail("not loaded"))  # now newest
    cache.persistent_function("lru", 3.0, lambda: _tiny(3.0, compiled=False))
    kept = {p.name for p in cache.entries()}
    assert kept == {cache.entry_path("lru", s).name for s in (1.0, 3.0)}
    assert cache.size() <= cache.limit_bytes()


SLEEPER = """
import time

def build(spec):
    time.sleep(spec)
"""

PARENT = """
import sys, time
from mhdscram import cache
helper = cache.build_elsewhere("sleeper", 120.0, "sleeper_target:build")
print(helper.pid, flush=True)
time.sleep(120)
"""


@needs_compiler
@pytest.mark.parametrize("how", [signal.SIGKILL, signal.SIGTERM])
def test_a_build_helper_dies_with_its_parent(private_cache, tmp_path, how):
    """The helper that builds the re-check's engine beside an optimisation goes when its
    parent goes, however the parent ends (the issue's helper outlived a SIGTERM-ed
    parent by 26 minutes at 1.8 GB)."""
    (tmp_path / "sleeper_target.py").write_text(textwrap.dedent(SLEEPER))
    env = {**os.environ, "MHDSCRAM_CACHE_DIR": str(private_cache),
           "PYTHONPATH": os.pathsep.join([str(tmp_path)] + [p for p in sys.path if p])}
    parent = subprocess.Popen([sys.executable, "-c", textwrap.dedent(PARENT)], env=env,
                              stdout=subprocess.PIPE, text=True)
    helper = int(parent.stdout.readline())
    assert _running(helper)
    parent.send_signal(how)
    parent.wait(timeout=30)
    deadline = time.time() + 10
    while _running(helper) and time.time() < deadline:
        time.sleep(0.05)
    assert not _running(helper)


def _running(pid: int) -> bool:
    """True while ``pid`` exists and is no zombie."""
    try:
        with open(f"/proc/{pid}/stat") as stat:
            return stat.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False
    except OSError:
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return False
        return True
