"""Persistent cache of compiled CasADi functions: compile once per machine, not per process.

A built function whose marching steps are compiled to C (CasADi's JIT) is saved
with its machine code embedded (``jit_serialize="embed"``, ``Function.save``)
and loaded by later processes with no compiler run. Each entry is keyed by
what decides its code:

* the model: a hash of the package's source and data files (every module that
  builds the graph) and of the configuration's ``repr``, so any change to the
  model's code or constants gives a new key;
* the CasADi version, the C compiler found on PATH and its flags;
* the platform (operating system, machine, Python implementation).

Place: ``$MHDSCRAM_CACHE_DIR`` if set, else ``$XDG_CACHE_HOME/mhdscram``, else
``~/.cache/mhdscram``. ``MHDSCRAM_CACHE=0`` switches the cache off (every
process builds and compiles its own functions). Entries are written to a
temporary file in the same directory and renamed into place (``os.replace``),
so concurrent processes and Dask workers share the cache safely: a reader sees
a whole entry or none. A directory that cannot be written costs only speed,
with one warning. Compile files go to ``build/`` in the cache directory (a
directory of the user, never the root of the system's temporary directory);
CasADi removes them when the process ends (and this module the libraries it
extracted to load embedded code), a Ctrl-C during a compile removes the files
of that compile, and files left by a killed process go after an hour.
"""

from __future__ import annotations

import atexit
import hashlib
import os
import pickle
import platform
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import warnings
from pathlib import Path
from typing import Callable

import casadi as ca

ENV_DIR = "MHDSCRAM_CACHE_DIR"
"""Environment variable naming the cache directory."""
ENV_SWITCH = "MHDSCRAM_CACHE"
"""Environment variable that switches the cache off when set to 0, false, no or off."""
COMPILERS = ("gcc", "cc")
"""C compilers looked for on PATH, in order."""
COMPILER_FLAGS = ("-O1",)
"""Flags of the JIT compile of a function: -O1 compiles several times faster than
-O2/-O3 for about the same speed of these straight-line step functions."""
DERIVATIVE_FLAGS = ("-O1",)
"""Flags of the JIT compile of its derivatives (what an NLP adds): -O1, as for the
functions. -O0 compiles them three times faster (3.7 s against 10.9 s for the largest,
the open nozzle's 1.5 MB forward derivative) but runs them slower: the base-case
optimisation's 30 iterations took 2.27 s against 1.33 s at -O1 and a total-Isp gradient
18.5 against 10.9 ms (same machine, same load). The persistent cache pays the compile
once per machine, so the run time decides (docs/performance.md)."""
SUFFIX = ".casadi"
STALE_BUILD_SECONDS = 3600.0
"""Compile files older than this are leftovers of a killed process."""


class CacheWarning(UserWarning):
    """The persistent cache could not be used; results are unaffected, only speed."""


def directory() -> Path:
    """Where the cache lives (``MHDSCRAM_CACHE_DIR``, XDG cache home or ~/.cache)."""
    if os.environ.get(ENV_DIR):
        return Path(os.environ[ENV_DIR]).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base).expanduser() / "mhdscram"


def enabled() -> bool:
    """False when ``MHDSCRAM_CACHE`` is 0, false, no or off."""
    return os.environ.get(ENV_SWITCH, "1").strip().lower() not in ("0", "false", "no", "off")


def compiler() -> str | None:
    """Full path of the C compiler CasADi's JIT uses, or None if there is none on PATH."""
    return next((path for path in map(shutil.which, COMPILERS) if path), None)


def _build_files(since: float):
    """Compile files in the build directory modified at or after ``since``."""
    root = directory() / "build"
    found = []
    for pattern in ("jit_tmp*", "tmp_casadi_compiler_shell*"):
        for path in root.glob(pattern) if root.is_dir() else ():
            try:
                if path.stat().st_mtime >= since:
                    found.append(path)
            except OSError:
                pass
    return found


def _remove_stale_build_files():
    """At exit: compile files older than STALE_BUILD_SECONDS (left by killed processes)."""
    for path in _build_files(0.0):
        try:
            if time.time() - path.stat().st_mtime > STALE_BUILD_SECONDS:
                path.unlink()
        except OSError:
            pass


_BUILD: dict = {}


def build_directory() -> str:
    """The directory for CasADi's compile files: ``build/`` in the cache directory.

    CasADi removes each function's files when the function is freed; files
    older than :data:`STALE_BUILD_SECONDS` (a killed process) go at the next exit.
    """
    if "directory" not in _BUILD:
        root = directory() / "build"
        try:
            root.mkdir(parents=True, exist_ok=True, mode=0o700)
            _BUILD["directory"] = str(root)
        except OSError:
            _BUILD["directory"] = tempfile.mkdtemp(prefix="mhdscram-jit-")
    return _BUILD["directory"]


def jit_options() -> dict:
    """CasADi options that compile a function to C and embed the machine code when saved.

    Empty (the virtual machine) when no C compiler is on PATH.
    """
    path = compiler()
    if path is None:
        return {}
    jit = {"compiler": path, "flags": list(COMPILER_FLAGS), "verbose": False,
           "directory": build_directory()}
    return {"jit": True, "compiler": "shell", "jit_cleanup": True, "jit_serialize": "embed",
            "jit_options": jit,
            "der_options": {"jit_options": {**jit, "flags": list(DERIVATIVE_FLAGS)}}}


NOT_MODEL = ("studies", "cli.py", "plots.py", "report.py", "__main__.py", "output.py",
             "interrupts.py")
"""Parts of the package that build no CasADi function (left out of the fingerprint)."""


def _source_files():
    package = Path(__file__).resolve().parent
    return sorted(p for p in package.rglob("*") if p.is_file() and p.suffix in (".py", ".yaml")
                  and "__pycache__" not in p.parts
                  and p.relative_to(package).parts[0] not in NOT_MODEL)


_FINGERPRINT: dict = {}


def fingerprint(root: Path, paths) -> str:
    """Hash of the files ``paths`` (their names below ``root`` and their bytes)."""
    digest = hashlib.sha256()
    for path in paths:
        digest.update(str(Path(path).relative_to(root)).encode() + b"\0")
        digest.update(Path(path).read_bytes())
    return digest.hexdigest()


def model_fingerprint() -> str:
    """Hash of the package's source and data files that build functions (once per process)."""
    if "value" not in _FINGERPRINT:
        _FINGERPRINT["value"] = fingerprint(Path(__file__).resolve().parent, _source_files())
    return _FINGERPRINT["value"]


def key(role: str, spec) -> str:
    """Cache key of the function ``role`` built for ``spec`` (a hex digest)."""
    parts = [role, repr(spec), model_fingerprint(), ca.__version__, str(compiler()),
             " ".join(COMPILER_FLAGS), " ".join(DERIVATIVE_FLAGS), sys.platform, platform.machine(),
             platform.python_implementation()]
    return hashlib.sha256("\0".join(parts).encode()).hexdigest()


def _stem(role: str, spec) -> str:
    """File-name start shared by every model version of ``role`` for ``spec``."""
    return f"{role}-{hashlib.sha256(repr(spec).encode()).hexdigest()[:12]}-"


def entry_path(role: str, spec) -> Path:
    """File of the cache entry of ``role`` for ``spec``."""
    return directory() / f"{_stem(role, spec)}{key(role, spec)[:32]}{SUFFIX}"


_WARNED: set = set()


def _warn_once(message: str):
    if message not in _WARNED:
        _WARNED.add(message)
        warnings.warn(f"mhdscram cache: {message}", CacheWarning, stacklevel=3)


def _store(function: ca.Function, path: Path, stem: str):
    """Save ``function`` to ``path`` atomically (temporary file, then rename) and drop
    the entries of earlier model versions (same ``stem``)."""
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.stem, suffix=".tmp")
        os.close(fd)
        function.save(tmp)
        os.replace(tmp, path)
        for older in path.parent.glob(f"{stem}*{SUFFIX}"):
            if older != path:
                older.unlink(missing_ok=True)
    except (OSError, RuntimeError) as error:
        _warn_once(f"cannot write {path.parent} ({type(error).__name__}); compiled functions "
                   "are rebuilt in every process (results are the same, only slower)")
    finally:
        if tmp is not None and os.path.exists(tmp):
            os.unlink(tmp)


_EXTRACTED: list = []


def _note_extracted(candidates):
    """Remember the libraries CasADi wrote out to load embedded code, to remove at exit.

    They must stay while the process runs (saving a function that holds a loaded one
    reads them again) and CasADi leaves them behind. Only files this process has mapped
    (``/proc/self/maps``) count: a new file in the build directory may also be another
    process's compile in progress. Where there is no ``/proc`` they go once stale.
    """
    try:
        maps = Path("/proc/self/maps").read_text()
    except OSError:
        return
    _EXTRACTED.extend(path for path in candidates if str(path) in maps)


@atexit.register
def _at_exit():
    for path in _EXTRACTED:
        path.unlink(missing_ok=True)
    _remove_stale_build_files()


_ADDRESS = re.compile(r" at 0x[0-9a-fA-F]+")
"""How a ``repr`` shows a memory address (``<function <lambda> at 0x7f...>``)."""
LOADS = {"hits": 0, "misses": 0, "failed_compiles": 0}
"""How many functions this process loaded from the cache, how many it built, and how
many compiles failed (a function built with one is not stored: it would keep the
virtual machine's speed under a key that promises compiled code)."""


def note_failed_compile():
    """Record that a compile failed and the virtual machine stands in (one warning)."""
    LOADS["failed_compiles"] += 1
    _warn_once("a C compile failed (or a Ctrl-C stopped it); CasADi's virtual machine "
               "stands in (same results, slower) and the function is not stored")


def persistent_function(role: str, spec, build: Callable[[], ca.Function]) -> ca.Function:
    """The function ``role`` for ``spec``: loaded from the cache, or built and stored.

    ``spec`` is anything whose ``repr`` says what ``build()`` builds beyond the
    package's code (an EngineConfig, an NLP's structure); ``build()`` must depend
    on nothing else. A ``repr`` that holds a memory address (a lambda, a plain object)
    would never be found again: such a function is built and not stored. A damaged
    entry is rebuilt and replaced.
    """
    if not enabled() or _ADDRESS.search(repr(spec)):
        return build()
    path = entry_path(role, spec)
    if path.is_file():
        before = set(_build_files(0.0))
        try:
            function = ca.Function.load(str(path))
        except RuntimeError:
            pass
        else:
            _note_extracted(set(_build_files(0.0)) - before)
            LOADS["hits"] += 1
            return function
    LOADS["misses"] += 1
    started, failed = time.time(), LOADS["failed_compiles"]
    try:
        function = build()
    except KeyboardInterrupt:  # Ctrl-C in a compile: leave no compile files behind
        for leftover in _build_files(started):
            leftover.unlink(missing_ok=True)
        raise
    if LOADS["failed_compiles"] == failed:
        _store(function, path, _stem(role, spec))
    return function


_CHILD = """
import importlib, pickle, sys
module, _, name = sys.argv[1].partition(":")
getattr(importlib.import_module(module), name)(pickle.load(sys.stdin.buffer))
"""


_ASKED: set = set()


def build_elsewhere(role: str, spec, target: str) -> subprocess.Popen | None:
    """Start a second process that builds and stores the function ``role`` for ``spec``,
    so that its compile runs beside this process's (each C compile uses one core).

    ``target`` (``"module:function"``) is called there with ``spec`` and must build the
    function through :func:`persistent_function` (``"mhdscram.engine:packed_engine_function"``
    for an engine). Nothing starts, and None is returned, when the cache is off, no
    compiler is on PATH, ``spec`` cannot be stored or sent, or the entry is there
    already or was asked for once in this process. Wait for the process with :func:`finish_elsewhere` before loading the
    entry; if it fails, the entry is missing and this process builds it as usual.
    """
    path = entry_path(role, spec)
    if (not enabled() or compiler() is None or _ADDRESS.search(repr(spec)) or path in _ASKED
            or path.is_file() or not _writable(directory())):
        return None
    _ASKED.add(path)  # once per process: a failed build is not tried again elsewhere
    try:
        data = pickle.dumps(spec)
        process = subprocess.Popen([sys.executable, "-c", _CHILD, target],
                                   stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                                   stderr=subprocess.DEVNULL)
    except (OSError, pickle.PicklingError, AttributeError, TypeError):
        return None
    try:
        process.stdin.write(data)
        process.stdin.close()
    except OSError:  # it died at once: reap it, and this process builds the entry itself
        finish_elsewhere(process, stop=True)
        return None
    return process


def _writable(root: Path) -> bool:
    """True when ``root`` exists (made if need be) and this process may write there."""
    try:
        root.mkdir(parents=True, exist_ok=True)
    except OSError:
        return False
    return os.access(root, os.W_OK)


STOP_WAIT = 2.0
"""Seconds a stopped :func:`build_elsewhere` process has to end after its SIGINT before it
is killed (a compiler run through ``system()`` can leave the signal unseen; its files
are removed by the next process after an hour, docs/performance.md)."""


def finish_elsewhere(process: subprocess.Popen | None, stop: bool = False) -> None:
    """Wait for a :func:`build_elsewhere` process, or with ``stop`` interrupt it (as a
    Ctrl-C would: it removes its compile files and stores nothing), killing it if it has
    not ended within :data:`STOP_WAIT`."""
    if process is None:
        return
    if stop and process.poll() is None:
        process.send_signal(signal.SIGINT)
        try:
            process.wait(timeout=STOP_WAIT)
        except subprocess.TimeoutExpired:
            process.kill()
    process.wait()


def entries() -> list[Path]:
    """Every stored entry."""
    root = directory()
    return sorted(root.glob(f"*{SUFFIX}")) if root.is_dir() else []


def size() -> int:
    """Total size of the stored entries [bytes]."""
    return sum(p.stat().st_size for p in entries())


def clear() -> int:
    """Remove every stored entry and leftover compile file; returns how many entries went."""
    removed = entries()
    for path in removed:
        path.unlink(missing_ok=True)
    root = directory()
    for leftover in root.glob("*.tmp") if root.is_dir() else ():
        leftover.unlink(missing_ok=True)
    for leftover in _build_files(0.0):  # of killed processes (live ones are in use)
        if time.time() - leftover.stat().st_mtime > STALE_BUILD_SECONDS:
            leftover.unlink(missing_ok=True)
    return len(removed)
