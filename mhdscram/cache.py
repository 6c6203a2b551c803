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
process builds and compiles its own functions).

An entry is a header line (a format tag, the SHA-256 and length of its body, where
the body names compiled libraries) and the body: CasADi's serialisation of the
function, zlib-compressed (CasADi writes every byte as two letters, so the text
shrinks about six times). A reader checks the tag, the length and the checksum
before CasADi sees a byte: a truncated or damaged entry is rebuilt and replaced,
silently. Entries are written to a temporary file in the same directory and renamed
into place (``os.replace``), so concurrent processes and Dask workers share the
cache: a reader sees a whole entry or none. Loading embedded machine code makes
CasADi write the library out to the path it was compiled at and map it; two processes
loading one entry would write and map one file, and a rewrite under another's map
kills it (a bus error). So each process loads into a directory of its own
(``build/load-<pid>-*``, the library paths in the text rewritten to it), removed at
exit, or by a later process once the one that made it has gone.

The entries hold machine code that is loaded and run, so, as ssh does with its keys,
a cache directory that is not the user's own or that other users may write
(group- or world-writable) is refused with one warning: it is neither read nor
written, which costs what an unwritable directory costs (every process builds its
own functions). A directory that cannot be written costs only speed, with one
warning. The entries' total size is capped (:data:`DEFAULT_LIMIT_MB`, or
``$MHDSCRAM_CACHE_MAX_MB``): after a store, the least recently used (loaded or
written) go until the rest fits.

Compile files go to ``build/`` in the cache directory (a directory of the user,
never the root of the system's temporary directory); CasADi removes them when the
process ends, a Ctrl-C during a compile removes the files of that compile, and files
left by a killed process go after an hour.
"""

from __future__ import annotations

import atexit
import hashlib
import json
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
import zlib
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
ENV_LIMIT = "MHDSCRAM_CACHE_MAX_MB"
"""Environment variable that sets the cap on the entries' total size [MB, 10^6 bytes]."""
DEFAULT_LIMIT_MB = 300.0
"""Cap on the entries' total size [MB] when ``MHDSCRAM_CACHE_MAX_MB`` is not set."""
FORMAT = b"mhdscram-cache-entry 1"
"""First word of an entry's header line (a new layout gets a new tag)."""
HEADER_LIMIT = 1 << 20
"""Longest header line read [bytes] (a longer one is no entry of this format)."""
COMPRESSION_LEVEL = 1
"""zlib level of an entry's body: level 1 packs CasADi's two-letters-a-byte text about
six times (level 6 seven times, at three times the compile time)."""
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


def limit_bytes() -> float:
    """Cap on the entries' total size [bytes] (``MHDSCRAM_CACHE_MAX_MB``, else
    :data:`DEFAULT_LIMIT_MB`; a value that is no positive number gives the default)."""
    try:
        limit = float(os.environ.get(ENV_LIMIT, DEFAULT_LIMIT_MB))
    except ValueError:
        limit = DEFAULT_LIMIT_MB
    return 1e6 * (limit if limit > 0.0 else DEFAULT_LIMIT_MB)


def _owned_and_private(path: Path) -> bool:
    """True when ``path`` belongs to this user and neither its group nor others may write it."""
    status = path.stat()
    return status.st_uid == os.getuid() and not status.st_mode & 0o022


_TRUST: dict = {}


def trusted() -> bool:
    """True when the cache directory may be used: made if missing (mode 700), this user's
    own and writable by no one else (group or others). Anything else is refused with one
    warning and the cache is neither read nor written (the rule ssh applies to its keys:
    the entries hold machine code that is loaded and run). A directory that cannot be
    made is no danger: it is used for reading what is there, writes fail with a warning."""
    root = directory()
    if str(root) not in _TRUST:
        try:
            root.mkdir(parents=True, exist_ok=True, mode=0o700)
        except OSError:
            pass  # not there and cannot be made: nothing to read, and writes will warn
        try:
            _TRUST[str(root)] = _owned_and_private(root)
        except (FileNotFoundError, NotADirectoryError):
            _TRUST[str(root)] = True
        except OSError:
            _TRUST[str(root)] = False
        if not _TRUST[str(root)]:
            _warn_once(f"refusing {root}: it is not yours or other users may write it (it "
                       "would hold machine code that is loaded and run); compiled functions "
                       "are rebuilt in every process (results are the same, only slower). "
                       "Use a directory only you can write (chmod go-w), or set "
                       f"{ENV_DIR}")
    return _TRUST[str(root)]


def usable() -> bool:
    """True when the cache is on (:func:`enabled`) and its directory :func:`trusted`."""
    return enabled() and trusted()


_BUILD: dict = {}


def build_directory() -> str:
    """The directory for CasADi's compile files: ``build/`` in the cache directory (a
    private temporary directory when the cache directory is refused or cannot be made).

    CasADi removes each function's files when the function is freed; files
    older than :data:`STALE_BUILD_SECONDS` (a killed process) go at the next exit.
    """
    root = directory() / "build"
    if str(root) not in _BUILD:
        try:
            if not trusted():
                raise PermissionError(str(root))
            root.mkdir(parents=True, exist_ok=True, mode=0o700)
            _BUILD[str(root)] = str(root)
        except OSError:
            _BUILD[str(root)] = tempfile.mkdtemp(prefix="mhdscram-jit-")
    return _BUILD[str(root)]


LARGE_FUNCTION = 8000
"""Instructions above which a compiled function is differentiated one direction at a time
(CasADi's ``max_num_dir`` = 1): its derivative in k directions is then k calls of the
one-direction derivative, compiled once, instead of k times its code in a new compile.
The real-physics steps hold 12900-28200 instructions (the equilibrium's Newton steps at
every Runge-Kutta stage), the thesis' 1000-3800 (docs/performance.md, "Real physics")."""


def jit_options(instructions: int = 0) -> dict:
    """CasADi options that compile a function of ``instructions`` instructions to C and
    embed the machine code when saved; above :data:`LARGE_FUNCTION` its derivatives go
    one direction at a time.

    Empty (the virtual machine) when no C compiler is on PATH.
    """
    path = compiler()
    if path is None:
        return {}
    jit = {"compiler": path, "flags": list(COMPILER_FLAGS), "verbose": False,
           "directory": build_directory()}
    options = {"jit": True, "compiler": "shell", "jit_cleanup": True, "jit_serialize": "embed",
               "jit_options": jit,
               "der_options": {"jit_options": {**jit, "flags": list(DERIVATIVE_FLAGS)}}}
    if instructions > LARGE_FUNCTION:
        options["max_num_dir"] = 1
    return options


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


def _encoded(data: bytes) -> bytes:
    """``data`` as CasADi's serialisation writes it: each byte as two letters a-p, the low
    four bits first."""
    return bytes(c for byte in data for c in (97 + (byte & 15), 97 + (byte >> 4)))


def _decoded(text: bytes) -> bytes:
    """The bytes that :func:`_encoded` wrote as ``text``."""
    return bytes((text[i] - 97) | (text[i + 1] - 97) << 4 for i in range(0, len(text) - 1, 2))


LIBRARY_SUFFIXES = (b".so", b".dylib", b".dll")
LENGTH_FIELD = 8
"""Letters of a string's length in CasADi's serialisation (a 4-byte integer, little-endian)."""


def _library_fields(text: bytes, root: str) -> list:
    """[start, end) of every string field of ``text`` (a serialised function) that names a
    compiled library below ``root``: the length field and the path after it."""
    prefix, fields = _encoded(root.rstrip(os.sep).encode() + os.sep.encode()), []
    at = text.find(prefix)
    while at >= 0:
        if at % 2 == 0 and at >= LENGTH_FIELD:
            length = int.from_bytes(_decoded(text[at - LENGTH_FIELD:at]), "little")
            end = at + 2 * length
            if 0 < length < 4096 and end <= len(text) \
                    and _decoded(text[at:end]).endswith(LIBRARY_SUFFIXES):
                fields.append([at - LENGTH_FIELD, end])
        at = text.find(prefix, at + 1)
    return fields


def _store(function: ca.Function, path: Path, stem: str):
    """Save ``function`` to ``path`` atomically (temporary file, then rename), drop the
    entries of earlier model versions (same ``stem``) and the least recently used beyond
    the cap (:func:`limit_bytes`)."""
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True, mode=0o700)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.stem, suffix=".tmp")
        os.close(fd)
        function.save(tmp)
        text = Path(tmp).read_bytes()
        body = zlib.compress(text, COMPRESSION_LEVEL)
        header = {"sha256": hashlib.sha256(body).hexdigest(), "bytes": len(body),
                  "libraries": _library_fields(text, build_directory())}
        with open(tmp, "wb") as file:
            file.write(FORMAT + b" " + json.dumps(header).encode() + b"\n")
            file.write(body)
        os.replace(tmp, path)
        for older in path.parent.glob(f"{stem}*{SUFFIX}"):
            if older != path:
                older.unlink(missing_ok=True)
        _evict(keep=path)
    except (OSError, RuntimeError) as error:
        _warn_once(f"cannot write {path.parent} ({type(error).__name__}); compiled functions "
                   "are rebuilt in every process (results are the same, only slower)")
    finally:
        if tmp is not None and os.path.exists(tmp):
            os.unlink(tmp)


def _evict(keep: Path):
    """Remove the least recently used entries (oldest modification time: a load touches
    its entry) until the total fits :func:`limit_bytes`; ``keep`` stays."""
    found = []
    for entry in entries():
        try:
            status = entry.stat()
        except OSError:  # removed by another process meanwhile
            continue
        found.append((status.st_mtime, status.st_size, entry))
    total, limit = sum(size for _, size, _ in found), limit_bytes()
    for _, size, entry in sorted(found):
        if total <= limit:
            break
        if entry != keep:
            entry.unlink(missing_ok=True)
            total -= size


def _checked_text(path: Path) -> bytes | None:
    """The serialised function of the entry ``path`` and where it names libraries, or None
    when there is no entry or it fails a check: this user's file, the format tag, the
    body's length and SHA-256 (a truncated or damaged entry never reaches CasADi)."""
    try:
        with open(path, "rb") as file:
            if os.fstat(file.fileno()).st_uid != os.getuid():
                return None
            tag, _, header = file.readline(HEADER_LIMIT).rstrip(b"\n").rpartition(b" {")
            body = file.read()
        header = json.loads(b"{" + header)
        if tag != FORMAT or len(body) != header["bytes"] \
                or hashlib.sha256(body).hexdigest() != header["sha256"]:
            return None
        return zlib.decompress(body), header["libraries"]
    except (OSError, ValueError, KeyError, TypeError, zlib.error):
        return None


_LOAD_DIRECTORY: dict = {}
_LOADED = iter(range(1 << 62))


def load_directory() -> Path:
    """This process's own directory for the libraries CasADi writes out to load embedded
    code (``build/load-<pid>-*``): no other process writes there, so none rewrites a
    library this one has mapped. Removed at exit."""
    pid = os.getpid()  # a forked child gets its own
    if pid not in _LOAD_DIRECTORY:
        _LOAD_DIRECTORY[pid] = Path(tempfile.mkdtemp(prefix=f"load-{pid}-",
                                                     dir=build_directory()))
    return _LOAD_DIRECTORY[pid]


def _relocated(text: bytes, fields: list, into: Path) -> bytes:
    """``text`` with each library path field (``fields``, from :func:`_library_fields`)
    naming a new file of ``into`` (the same suffix), its length field rewritten."""
    parts, last = [], 0
    for start, end in fields:
        original = _decoded(text[start + LENGTH_FIELD:end])
        name = os.fsencode(into / f"{next(_LOADED)}{Path(os.fsdecode(original)).suffix}")
        parts += [text[last:start], _encoded(len(name).to_bytes(LENGTH_FIELD // 2, "little")), _encoded(name)]
        last = end
    parts.append(text[last:])
    return b"".join(parts)


def _load(path: Path) -> ca.Function | None:
    """The function stored at ``path``, loaded with its libraries written out to
    :func:`load_directory`; None when the entry is missing or fails a check."""
    checked = _checked_text(path)
    if checked is None:
        return None
    text, fields = checked
    del checked  # one copy of the text at a time (an NLP's is tens of MB)
    try:
        text = _relocated(text, fields, load_directory())
        text = text.decode("ascii")
        return ca.StringDeserializer(text).unpack()
    except (OSError, RuntimeError, UnicodeDecodeError):
        return None


def process_alive(pid: int) -> bool:
    """Whether process ``pid`` is running (neither ended nor a zombie; another user's
    process counts as running)."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()[0]
        return state not in ("Z", "X")
    except (OSError, IndexError):
        if Path("/proc/self").is_dir():
            return False
    try:  # no /proc (macOS): a zombie counts as running
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:  # another user's process
        return True
    return True


@atexit.register
def _at_exit():
    """Remove this process's load directory, those of processes that have gone, and stale
    compile files."""
    mine = _LOAD_DIRECTORY.pop(os.getpid(), None)
    if mine is not None:
        shutil.rmtree(mine, ignore_errors=True)
    if not _TRUST.get(str(directory()), False):
        return  # a refused directory, or one never used: leave it as it is
    root = directory() / "build"
    for other in root.glob("load-*-*") if root.is_dir() else ():
        pid = other.name.split("-")[1]
        if pid.isdigit() and not process_alive(int(pid)):
            shutil.rmtree(other, ignore_errors=True)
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
    would never be found again: such a function is built and not stored. An entry that
    fails its checks (truncated, damaged, another user's) is rebuilt and replaced.
    """
    if not usable() or _ADDRESS.search(repr(spec)):
        return build()
    path = entry_path(role, spec)
    function = _load(path)
    if function is not None:
        LOADS["hits"] += 1
        try:
            os.utime(path)  # recently used: the last to be evicted
        except OSError:
            pass
        return function
    LOADS["misses"] += 1
    started, failed = time.time(), LOADS["failed_compiles"]
    progress = show_progress(f"building {role} (compiled once per machine)",
                             expected_seconds(role, spec))
    try:
        function = build()
    except KeyboardInterrupt:  # Ctrl-C in a compile: leave no compile files behind
        for leftover in _build_files(started):
            leftover.unlink(missing_ok=True)
        raise
    finally:
        finish_elsewhere(progress, stop=True)
    if LOADS["failed_compiles"] == failed:
        _record(role, spec, time.time() - started)
        _store(function, path, _stem(role, spec))
    return function


TIMINGS = "timings.json"
"""File of the cache directory with the measured build times [s] (:func:`expected_seconds`)."""


def _physics(spec) -> str:
    """The model slots of the first configuration found in ``spec`` (itself, or inside
    tuples), e.g. ``EquilibriumChemistry/SeededConductivity/ContinuousFaraday``: builds
    of one physics cost about the same. Empty when there is none."""
    if hasattr(spec, "chemistry") and hasattr(spec, "conductivity_model"):
        slots = (spec.chemistry, spec.conductivity_model, getattr(spec, "electrodes", None))
        return "/".join(type(slot).__name__ for slot in slots)
    for part in spec if isinstance(spec, tuple) else ():
        found = _physics(part)
        if found:
            return found
    return ""


def _timing_keys(role: str, spec) -> tuple:
    return _stem(role, spec), f"{role}:{_physics(spec)}"


def _timings() -> dict:
    try:
        return json.loads((directory() / TIMINGS).read_text())
    except (OSError, ValueError):
        return {}


def expected_seconds(role: str, spec) -> float | None:
    """How long a build of ``role`` for ``spec`` took on this machine: the same function's
    last build (an earlier model version), else the longest build of that role with the
    same physics (:func:`_physics`: a first build of a new problem may compile what the
    others found compiled); None when there is no such measurement."""
    measured = _timings()
    for key_ in _timing_keys(role, spec):
        if isinstance(measured.get(key_), (int, float)):
            return float(measured[key_])
    return None


def _record(role: str, spec, seconds: float):
    """Keep the build time of ``role`` for ``spec`` for :func:`expected_seconds`."""
    if not usable() or _ADDRESS.search(repr(spec)):
        return
    measured = _timings()
    same, physics = _timing_keys(role, spec)
    earlier = measured.get(physics)
    measured[same] = round(seconds, 2)  # the same function: its own last build
    measured[physics] = round(max(seconds, earlier if isinstance(earlier, (int, float))
                                  else 0.0), 2)  # its role and physics: the longest seen
    tmp = None
    try:
        fd, tmp = tempfile.mkstemp(dir=directory(), prefix="timings", suffix=".tmp")
        with os.fdopen(fd, "w") as file:
            json.dump(measured, file)
        os.replace(tmp, directory() / TIMINGS)
    except OSError:
        pass
    finally:
        if tmp is not None and os.path.exists(tmp):
            os.unlink(tmp)


PROGRESS_AFTER = 3.0
"""Builds expected to take less [s] show no progress bar."""

_PROGRESS = """
import os, select, signal, sys, time
from tqdm import tqdm
label, expected = sys.argv[1], float(sys.argv[2]) if sys.argv[2] != "-" else None
bar = tqdm(total=expected, desc=label, unit="s", file=sys.stderr, dynamic_ncols=True,
           bar_format=("{desc}: {n:.0f} of about {total:.0f} s (measured here before) |{bar}|"
                       if expected else "{desc}: {n:.0f} s (first build here: no estimate yet)"))

def end(*_):
    bar.close()
    os._exit(0)

signal.signal(signal.SIGINT, end)
signal.signal(signal.SIGTERM, end)
start = time.monotonic()
while True:  # the parent holds the other end of standard input: end-of-file, it has gone
    if select.select([sys.stdin], [], [], 0.5)[0] and not os.read(sys.stdin.fileno(), 1):
        end()
    bar.n = time.monotonic() - start
    bar.refresh()
"""


def show_progress(label: str, expected: float | None) -> subprocess.Popen | None:
    """Draw a progress bar of a build on the terminal's standard error (tqdm): seconds
    gone against ``expected``, this machine's measurement (or, with none, the seconds
    alone). It runs in a small process of its own, since a CasADi build holds the
    interpreter lock for its whole length, and ends when it reads the end of the pipe this
    process holds (this process gone); end it with :func:`finish_elsewhere` (``stop``).
    Nothing is shown when standard error is no terminal or the build is
    expected to take less than :data:`PROGRESS_AFTER`."""
    if (expected is not None and expected < PROGRESS_AFTER) or not sys.stderr.isatty():
        return None
    try:
        return subprocess.Popen([sys.executable, "-c", _PROGRESS, label,
                                 "-" if expected is None else f"{expected:.1f}"],
                                stdin=subprocess.PIPE)
    except OSError:
        return None


_CHILD = """
import importlib, pickle, sys
from mhdscram.cache import die_with_parent
die_with_parent(int(sys.argv[2]))
module, _, name = sys.argv[1].partition(":")
getattr(importlib.import_module(module), name)(pickle.load(sys.stdin.buffer))
"""

PR_SET_PDEATHSIG = 1
"""Linux ``prctl`` option: the signal the kernel sends a process when its parent dies."""
PARENT_POLL_SECONDS = 1.0
"""Where there is no ``prctl``: how often a helper looks whether its parent is alive."""


def die_with_parent(parent: int) -> None:
    """Have this process (a :func:`build_elsewhere` helper) killed when its parent
    ``parent`` ends, however it ends (SIGKILL, SIGTERM, a crash): on Linux the kernel
    sends SIGKILL (``prctl(PR_SET_PDEATHSIG)``), elsewhere a thread that sees the parent
    gone ends the process. A parent that is already gone ends it at once."""
    import ctypes
    import threading

    try:
        libc = ctypes.CDLL(None, use_errno=True)
        watched = libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0) == 0
    except (OSError, AttributeError):
        watched = False
    if os.getppid() != parent:
        os._exit(1)
    if not watched:
        def watch():
            while os.getppid() == parent:
                time.sleep(PARENT_POLL_SECONDS)
            os._exit(1)
        threading.Thread(target=watch, daemon=True).start()


_ASKED: set = set()


def build_elsewhere(role: str, spec, target: str) -> subprocess.Popen | None:
    """Start a second process that builds and stores the function ``role`` for ``spec``,
    so that its compile runs beside this process's (each C compile uses one core).

    ``target`` (``"module:function"``) is called there with ``spec`` and must build the
    function through :func:`persistent_function` (``"mhdscram.engine:packed_engine_function"``
    for an engine). Nothing starts, and None is returned, when the cache is off, no
    compiler is on PATH, ``spec`` cannot be stored or sent, or the entry is there
    already or was asked for once in this process. Wait for the process with
    :func:`finish_elsewhere` before loading the entry; if it fails, the entry is missing
    and this process builds it as usual. The process dies with this one
    (:func:`die_with_parent`): a killed parent leaves no helper building on.
    """
    path = entry_path(role, spec)
    if (not usable() or compiler() is None or _ADDRESS.search(repr(spec)) or path in _ASKED
            or path.is_file() or not _writable(directory())):
        return None
    _ASKED.add(path)  # once per process: a failed build is not tried again elsewhere
    try:
        data = pickle.dumps(spec)
        process = subprocess.Popen([sys.executable, "-c", _CHILD, target, str(os.getpid())],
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
        root.mkdir(parents=True, exist_ok=True, mode=0o700)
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
