"""Output folders and the files in them: who owns a folder, one writer at a time, files
that are whole or absent, and standard JSON.

- A folder a command writes to is *claimed*: its marker file :data:`MARKER` names the
  command and the problem (or study) whose results it holds; a folder that holds another
  problem's or another command's results (by its marker, or, without one, another
  command's result file of :data:`RESULT_FILES`) is refused unless ``force``.
- While a command writes, it holds an exclusive ``fcntl`` lock on :data:`LOCK` in the
  folder: a second writer is refused at once (the lock goes with the process, however it
  ends).
- Every file is written to a temporary file beside it and renamed into place
  (:func:`write_text`, :func:`temporary`): an interrupt leaves the earlier file or the
  new one, never half of one. Once :data:`INTERRUPTED` is set no file is renamed into
  place any more.
- JSON is standard (RFC 8259): a NaN or an infinity is written as ``null``
  (:func:`json_text`); the results that can hold one also carry a status field.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import threading
from pathlib import Path

import numpy as np

from .cache import process_alive
from .errors import MhdscramError

MARKER = ".mhdscram.json"
"""The marker file of a claimed folder: ``{"command": ..., "name": ...}``."""
LOCK = ".mhdscram.lock"
"""The lock file a writing command holds (``fcntl.flock``, exclusive; Windows:
``msvcrt.locking``)."""
RESULT_FILES = {"result.json": "optimise", "points.jsonl": "sweep", "points.json": "sweep",
                "front.json": "front", "fig5_01.png": "figures", "tables.json": "figures"}
"""Files that say, in a folder without a marker (written by the library, or by an earlier
version), which command's results it holds."""

INTERRUPTED = threading.Event()
"""Set when the process is being interrupted: no file is renamed into place after it."""
_COMMIT = threading.Lock()
_PENDING: set = set()
_HELD: list = []


# --- standard JSON and CSV numbers ------------------------------------------------------

def standard(data):
    """``data`` with every non-finite float (NaN, +-inf) replaced by None, numpy scalars
    and arrays by Python numbers and lists, tuples by lists."""
    if isinstance(data, dict):
        return {str(k): standard(v) for k, v in data.items()}
    if isinstance(data, (list, tuple, np.ndarray)):
        return [standard(v) for v in data]
    if isinstance(data, (bool, np.bool_)):
        return bool(data)
    if isinstance(data, (int, np.integer)):
        return int(data)
    if isinstance(data, (float, np.floating)):
        return float(data) if math.isfinite(data) else None
    return data


def json_text(data, indent: int | None = 2) -> str:
    """Standard JSON of ``data`` (:func:`standard`: NaN and infinities are ``null``)."""
    return json.dumps(standard(data), indent=indent, allow_nan=False)


def csv_number(value) -> str:
    """A float as a CSV cell: ``repr`` (every digit), ``-0.0`` as ``0.0``, non-finite empty."""
    value = float(value)
    if not math.isfinite(value):
        return ""
    return repr(value + 0.0)  # -0.0 + 0.0 is +0.0


# --- whole files ------------------------------------------------------------------------

@contextlib.contextmanager
def temporary(path):
    """Yield a temporary path beside ``path``; on a normal exit rename it to ``path``
    (atomic on one file system), else remove it. Nothing is renamed once
    :data:`INTERRUPTED` is set."""
    path = Path(path)
    spare = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    _PENDING.add(spare)
    try:
        yield spare
        with _COMMIT:
            if INTERRUPTED.is_set():
                raise KeyboardInterrupt
            os.replace(spare, path)
    finally:
        _PENDING.discard(spare)
        with contextlib.suppress(OSError):
            spare.unlink()


def write_text(path, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` whole: a temporary file renamed into place."""
    with temporary(path) as spare:
        spare.write_text(text, encoding="utf-8")
    return Path(path)


def abandon() -> None:
    """Stop every rename and remove the temporary files being written (an interrupt)."""
    INTERRUPTED.set()
    with _COMMIT:
        for spare in list(_PENDING):
            with contextlib.suppress(OSError):
                spare.unlink()


# --- claimed folders --------------------------------------------------------------------

def _owner(folder: Path):
    """The (command, name) a folder's marker names, or None without a readable marker."""
    try:
        data = json.loads((folder / MARKER).read_text(encoding="utf-8"))
        return str(data["command"]), str(data["name"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def _take(handle) -> None:
    """Lock the open file ``handle`` exclusively, at once or OSError: ``fcntl.flock``, or
    where there is no fcntl (Windows) ``msvcrt.locking`` of its first byte."""
    try:
        import fcntl
    except ImportError:
        import msvcrt

        handle.seek(0)
        msvcrt.locking(handle.fileno(), msvcrt.LK_NBLCK, 1)
        return
    fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)


def _lock(folder: Path) -> None:
    """Take the folder's writer lock for the rest of this process (MhdscramError if another
    process holds it)."""
    handle = open(folder / LOCK, "a+")  # noqa: SIM115 (held until the process ends)
    try:
        _take(handle)
    except OSError:
        handle.close()
        raise MhdscramError(f"another mhdscram run is writing to {folder} (it holds "
                            f"{folder / LOCK}); wait for it or choose another folder") from None
    _HELD.append(handle)


def _forget_locks() -> None:
    """In a forked child (a figures pool's worker): close its copies of the lock files.
    The lock stays the parent's (``flock`` ends with the last descriptor), and a worker
    left running after its parent is killed does not keep the folder locked."""
    while _HELD:
        with contextlib.suppress(OSError):
            _HELD.pop().close()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_forget_locks)


def _remove_spares(folder: Path) -> None:
    """Remove the temporary files (:func:`temporary`) of writers that have ended (a
    ``kill -9``, a power cut) from the folder this process has just locked."""
    for spare in folder.glob(".*.tmp"):
        pid = spare.name.rsplit(".", 2)[-2]
        if pid.isdigit() and int(pid) != os.getpid() and not process_alive(int(pid)):
            with contextlib.suppress(OSError):
                spare.unlink()


def claim(folder, command: str, name: str, force: bool = False) -> Path:
    """Lock ``folder`` (made if need be) for this process and mark it as holding the
    results of ``command`` for ``name``; refuse (MhdscramError) a folder holding another
    command's or another problem's results unless ``force``. The temporary files of
    writers that ended without cleaning up are removed."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    _lock(folder)
    try:
        owner = _refused(folder, command, name, force)
    except MhdscramError:
        _HELD.pop().close()  # a refused folder is not kept locked
        raise
    _remove_spares(folder)
    if owner != (command, name):
        write_text(folder / MARKER, json_text({"command": command, "name": name}))
    return folder


def _refused(folder: Path, command: str, name: str, force: bool):
    """The folder's owner (command, name) or None; MhdscramError if it holds another
    command's or problem's results and not ``force``."""
    owner = _owner(folder)
    if force:
        return owner
    if owner is not None and owner != (command, name):
        raise MhdscramError(f"{folder} holds the results of `{owner[0]}` for {owner[1]!r}, "
                            f"not of `{command}` for {name!r}; choose another folder or "
                            "pass --force to write there anyway")
    found = [f for f, kind in RESULT_FILES.items() if kind != command and (folder / f).exists()]
    if owner is None and found:
        raise MhdscramError(f"{folder} holds the results of `{RESULT_FILES[found[0]]}` "
                            f"({found[0]}), not of `{command}`; choose another folder or "
                            "pass --force to write there anyway")
    return owner


def release() -> None:
    """Give up every folder lock this process holds."""
    while _HELD:
        _HELD.pop().close()


__all__ = ["INTERRUPTED", "LOCK", "MARKER", "RESULT_FILES", "abandon", "claim", "csv_number",
           "json_text", "release", "standard", "temporary", "write_text"]
