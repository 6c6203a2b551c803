"""What a cache entry's key holds, and that an entry appears at its path only whole.

mhdscram/cache.py's docstring: an entry is keyed by the model (source hash, the spec's
repr), the CasADi version, the C compiler and its flags, and the platform; it is written
to a temporary file in the same directory and renamed into place, so a reader sees a
whole entry or none. Each part of the key is changed alone here and must change the key.
"""

import os
import platform
import sys

import casadi as ca
import pytest

from mhdscram import cache


def _plain(scale: float) -> ca.Function:
    """A small function with no JIT (nothing to compile)."""
    x = ca.SX.sym("x")
    return ca.Function("plain", [x], [scale * x])


@pytest.fixture
def private_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("MHDSCRAM_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("MHDSCRAM_CACHE", raising=False)
    return tmp_path / "cache"


KEY_PARTS = [
    (ca, "__version__", "0.0.1"),
    (cache, "compiler", lambda: "/opt/other/bin/cc"),
    (cache, "COMPILER_FLAGS", ("-O3",)),
    (cache, "DERIVATIVE_FLAGS", ("-O0",)),
    (cache, "model_fingerprint", lambda: "another model source"),
    (sys, "platform", "plan9"),
    (platform, "machine", lambda: "riscv128"),
    (platform, "python_implementation", lambda: "OtherPython"),
]


@pytest.mark.parametrize("owner, name, value", KEY_PARTS,
                         ids=[f"{o.__name__}.{n}" for o, n, _ in KEY_PARTS])
def test_every_documented_part_is_in_the_key(owner, name, value, monkeypatch):
    before = cache.key("engine", ("spec", 1))
    monkeypatch.setattr(owner, name, value)
    assert cache.key("engine", ("spec", 1)) != before


def test_the_role_and_the_spec_are_in_the_key():
    key = cache.key("engine", ("spec", 1))
    assert key == cache.key("engine", ("spec", 1))
    assert key != cache.key("nlp", ("spec", 1)) and key != cache.key("engine", ("spec", 2))


def test_an_entry_of_another_casadi_version_is_not_loaded(private_cache, monkeypatch):
    cache.persistent_function("plain", "versions", lambda: _plain(2.0))
    monkeypatch.setattr(ca, "__version__", "0.0.1")
    built = []
    cache.persistent_function("plain", "versions", lambda: built.append(1) or _plain(2.0))
    assert built == [1]


class SpyFunction:
    """A function whose save() records where it writes and what the final path held then."""

    def __init__(self, function, final):
        self.function, self.final, self.saves = function, final, []

    def save(self, path):
        self.saves.append((os.path.abspath(path), self.final.exists()))
        self.function.save(path)


def test_an_entry_is_written_beside_its_place_and_renamed_into_it(private_cache):
    final = cache.entry_path("plain", "atomic")
    spy = SpyFunction(_plain(3.0), final)
    cache.persistent_function("plain", "atomic", lambda: spy)
    [(written, final_existed)] = spy.saves
    assert written != str(final) and not final_existed  # never written in place
    assert os.path.dirname(written) == str(final.parent)  # same file system: an atomic rename
    assert not os.path.exists(written) and final.is_file()
    loaded = cache.persistent_function("plain", "atomic", lambda: pytest.fail("not loaded"))
    assert float(loaded(2.0)) == 6.0


@pytest.mark.parametrize("value, on", [("0", False), ("false", False), ("no", False),
                                       ("off", False), (" OFF ", False), ("False", False),
                                       ("1", True), ("yes", True), ("on", True)])
def test_every_documented_spelling_switches_the_cache(value, on, monkeypatch):
    """MHDSCRAM_CACHE=0, false, no or off (any case) switches the cache off."""
    monkeypatch.setenv(cache.ENV_SWITCH, value)
    assert cache.enabled() is on
