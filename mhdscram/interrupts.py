"""Interrupts of the command line: how SIGINT (Ctrl-C) and SIGTERM end a command.

A signal ends a command with exit code 128 + its number and one line on stderr, wherever
the work is, with no process left behind and no result renamed into place after it
(:data:`mhdscram.output.INTERRUPTED`). Two ways:

- In process (``main(argv)``, a test, a library caller, or a system without ``fork``):
  :func:`on_signal` raises KeyboardInterrupt once; the command stops where Python code
  next runs.
- As the program (``mhdscram``): :func:`supervise` forks, the command runs in the child
  and the parent watches it. The child stops by itself where it can (KeyboardInterrupt:
  a sweep stops its pool, a cache build its helper); if it has not ended :data:`GRACE`
  seconds later it is in C code that does not look at signals (a compile, where
  ``system()`` ignores SIGINT, an IPOPT iteration, a cache load), and the parent freezes
  it, stops every process below it (:func:`stop`), kills it, removes its temporary files
  from the folder it claimed and says the one line itself. The parent forwards the signal
  it got and ends with the child's exit code; on Linux the child is sent SIGTERM if the
  parent ends first (even by ``kill -9``).

The one line's words are the caller's (a function of the claimed folder and the signal's
number); this module only decides when it is said, and that it is said once.
"""

from __future__ import annotations

import contextlib
import os
import select
import signal
import sys
import threading
import time
from pathlib import Path

from . import output
from .cache import process_alive

SIGNALS = {signal.SIGINT: "interrupted", signal.SIGTERM: "terminated"}
"""The signals a command is ended by, and the word its one line uses for each."""
GRACE = 1.0
"""Seconds the command gets, after a signal, to stop by itself (a KeyboardInterrupt: the
sweep stops its pool, a cache build its helper) before the supervisor ends it (it is then
in C code that does not look at signals: a compile, an IPOPT iteration, a load)."""
STOP_WAIT = 2.0
"""Seconds the child processes get to end on SIGINT (a cache build removes its compile
files) before they are killed."""
SAID = b"said\0\n"
"""What the command tells its supervisor once it has said its interrupt line."""


class _Signal:
    """The signal being handled: its number, whether its one line has been said, the
    output folder the command claimed (what that line speaks of) and, in the program, the
    real stderr kept for that line (:func:`_silence`) and the pipe to the supervisor
    (:func:`supervise`); in process, the SIGINT handler to give back."""

    number = signal.SIGINT
    received = threading.Event()
    said = threading.Lock()
    program = False
    stderr: int | None = None
    supervisor: int | None = None
    folder: Path | None = None
    previous = None


def claimed(out: Path) -> None:
    """Remember the claimed folder (and tell the supervisor, which cleans it if it must)."""
    _Signal.folder = out
    if _Signal.supervisor is not None:
        with contextlib.suppress(OSError):
            os.write(_Signal.supervisor, f"{out.resolve()}\n".encode())


def _silence() -> None:
    """In the program, after a signal: whatever else reaches stderr (CasADi's report of the
    compile the signal stopped, the warnings that follow) goes to /dev/null; the one line
    goes to the real stderr."""
    if not _Signal.program or _Signal.stderr is not None:
        return
    _Signal.stderr = os.dup(2)
    null = os.open(os.devnull, os.O_WRONLY)
    os.dup2(null, 2)
    os.close(null)


def say(line) -> None:
    """Print the interrupt's one line, ``line(folder, number)``, unless it was printed
    already (by this process)."""
    if not _Signal.said.acquire(blocking=False):
        return
    text = line(_Signal.folder, _Signal.number) + "\n"
    if _Signal.stderr is None:
        print(text, end="", file=sys.stderr, flush=True)
    else:
        os.write(_Signal.stderr, text.encode())
    if _Signal.supervisor is not None:  # the supervisor need not say it again
        with contextlib.suppress(OSError):
            os.write(_Signal.supervisor, SAID)


def on_signal(number, frame):
    """SIGINT or SIGTERM in the command: no file is renamed into place any more (a result
    IPOPT returns after the interrupt, as NonIpopt_Exception_Thrown or an infeasible
    point, is not written), and KeyboardInterrupt is raised (once)."""
    if _Signal.received.is_set():
        return
    _Signal.number = number
    _Signal.received.set()
    output.INTERRUPTED.set()
    _silence()
    raise KeyboardInterrupt


def raise_if_interrupted() -> None:
    """A solve or a build that returned after a signal is the interrupt, whatever it
    returned (CasADi turns a KeyboardInterrupt raised in an IPOPT callback into a status,
    and a compile a Ctrl-C stopped into a slower stand-in)."""
    if _Signal.received.is_set():
        raise KeyboardInterrupt


def exit_code() -> int:
    """The exit code of the interrupt being handled: 128 + the signal's number."""
    return 128 + _Signal.number


def _exit_code(status: int) -> int:
    """A child's exit code from its wait status; ended by signal N: 128 + N, as a shell
    says it."""
    code = os.waitstatus_to_exitcode(status)
    return code if code >= 0 else 128 - code


def descendants(pid: int) -> list:
    """Every process below ``pid`` (Linux /proc; elsewhere the multiprocessing children)."""
    found = []
    try:
        for task in Path(f"/proc/{pid}/task").iterdir():
            for child in (task / "children").read_text().split():
                found += [int(child)] + descendants(int(child))
    except OSError:
        import multiprocessing

        found = [c.pid for c in multiprocessing.active_children()] if pid == os.getpid() else []
    return found


def _tracker(pid: int) -> bool:
    """Whether ``pid`` is multiprocessing's resource tracker (it ends by itself, cleaning
    up, when its parent has ended)."""
    try:
        return b"resource_tracker" in Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return False


def stop(pids: list) -> None:
    """Interrupt the processes ``pids``, then kill those still running after STOP_WAIT."""
    for pid in pids:
        with contextlib.suppress(OSError):
            os.kill(pid, signal.SIGINT)
    deadline = time.monotonic() + STOP_WAIT
    while time.monotonic() < deadline:
        for pid in pids:
            with contextlib.suppress(OSError):  # not a direct child: its parent reaps it
                os.waitpid(pid, os.WNOHANG)
        if not any(process_alive(pid) for pid in pids):
            return
        time.sleep(0.02)
    for pid in pids:
        with contextlib.suppress(OSError):
            os.kill(pid, signal.SIGKILL)


def stop_below(pid: int) -> None:
    """Stop every process below ``pid`` (but the resource tracker)."""
    stop([p for p in descendants(pid) if not _tracker(p)])


def _end_with(parent: int) -> None:
    """In the supervised child (Linux): be sent SIGTERM when the supervisor ends, even by
    SIGKILL (``prctl(PR_SET_PDEATHSIG)``), so that a ``kill -9`` of the program's process
    does not leave its command running on, holding the folder's lock."""
    if not sys.platform.startswith("linux"):
        return
    with contextlib.suppress(OSError, AttributeError):
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)  # 1: PR_SET_PDEATHSIG
    if os.getppid() != parent:  # it ended before the request was made
        os.kill(os.getpid(), signal.SIGTERM)


MASKED = (*SIGNALS, signal.SIGCHLD)
"""The signals blocked across the fork (:func:`start`), until each side's handlers are set."""
POLL = 0.5
"""Seconds between the supervisor's looks at its child when no signal wakes it (a safety
net: a signal, the child's SIGCHLD among them, wakes it at once)."""


def supervise(line) -> None:
    """Run the command in a forked child and supervise it; returns only in the child.
    The parent ends (``os._exit``: its copy of the modules is not torn down a second
    time) with the child's exit code, 128 + N if a signal N ended it. A signal reaches
    the child (forwarded once, the same signal); if it has not ended :data:`GRACE`
    seconds later (it is in C code, where a Python signal handler does not run and
    ``system()`` ignores SIGINT), the parent ends it (:func:`_end`). The caller blocks
    :data:`MASKED` before (:func:`start`), and each side unblocks them once its handlers
    are set: a signal that comes meanwhile waits for them."""
    for stream in (sys.stdout, sys.stderr):  # nothing buffered is written twice
        stream.flush()
    read, write = os.pipe()
    parent = os.getpid()
    child = os.fork()
    if child == 0:
        os.close(read)
        _Signal.supervisor = write
        _end_with(parent)
        return
    os.close(write)
    received: list = []
    status = _watch(child, received)
    code = _exit_code(status) if status is not None else _end(child, read, received[0], line)
    for stream in (sys.stdout, sys.stderr):
        stream.flush()
    os._exit(code)


def _watch(child: int, received: list) -> int | None:
    """Wait for ``child`` (the signals that come appended to ``received``, the first
    forwarded): its wait status once it ends, or None if it has not ended :data:`GRACE`
    seconds after a signal."""
    wake, woken = os.pipe()
    for end in (wake, woken):
        os.set_blocking(end, False)
    signal.set_wakeup_fd(woken)
    signal.signal(signal.SIGCHLD, lambda number, frame: None)
    for number in SIGNALS:
        signal.signal(number, lambda number, frame: received.append(number))
    signal.pthread_sigmask(signal.SIG_UNBLOCK, MASKED)
    deadline = None
    while True:
        done, status = os.waitpid(child, os.WNOHANG)
        if done:
            return status
        now = time.monotonic()
        if received and deadline is None:
            deadline = now + GRACE
            with contextlib.suppress(OSError):
                os.kill(child, received[0])
        if deadline is not None and now >= deadline:
            return None
        select.select([wake], [], [], POLL if deadline is None else min(POLL, deadline - now))
        with contextlib.suppress(OSError):
            os.read(wake, 1 << 10)


def _end(child: int, told, number: int, line) -> int:
    """End ``child``, which a signal ``number`` did not end: freeze it (SIGSTOP: it prints
    nothing more), stop every process below it (:func:`stop`: a cache build's helper
    cleans up on SIGINT), kill it, remove its temporary files from the folders it
    claimed (as it said on the pipe ``told``), say the one line ``line(folder, number)``
    unless it said it; returns 128 + ``number``."""
    with contextlib.suppress(OSError):
        os.kill(child, signal.SIGSTOP)
    stop_below(child)
    with contextlib.suppress(OSError):
        os.kill(child, signal.SIGKILL)
        os.waitpid(child, 0)
    os.set_blocking(told, False)
    try:
        lines = os.read(told, 1 << 16).decode().splitlines()
    except OSError:
        lines = []
    folders = [text for text in lines if text != SAID.decode().strip()]
    for folder in folders:
        for spare in Path(folder).glob(f".*.{child}.tmp"):
            spare.unlink(missing_ok=True)
    if len(folders) == len(lines):
        out = Path(folders[-1]) if folders else None
        print(line(out, number), file=sys.stderr, flush=True)
    return 128 + number


def start(program: bool, line) -> None:
    """Take the signals for one command: as the program (``program``, with ``fork``) run
    it in a supervised child (:func:`supervise`: the parent process ends there, with the
    command's exit code), else raise KeyboardInterrupt on SIGINT while it runs. Returns
    where the command is to run; a signal that came before the handler was set raises
    KeyboardInterrupt here (call it inside the command's ``try``). Off the main thread
    signals are left alone."""
    _Signal.received.clear()
    output.INTERRUPTED.clear()
    _Signal.previous = None
    if threading.current_thread() is not threading.main_thread():
        return
    if program and hasattr(os, "fork"):
        signal.pthread_sigmask(signal.SIG_BLOCK, MASKED)
        supervise(line)  # the parent ends in it
        _Signal.program = True
        for number in SIGNALS:
            signal.signal(number, on_signal)
        signal.pthread_sigmask(signal.SIG_UNBLOCK, MASKED)  # one that came is raised here
    else:
        _Signal.previous = signal.signal(signal.SIGINT, on_signal)


def interrupted(line, program: bool) -> int:
    """End the command a signal interrupted: say the one line, in the program stop every
    process below this one, and return the exit code."""
    say(line)
    if program:  # the program: no child process outlives it
        stop_below(os.getpid())
    return exit_code()


def finish(program: bool) -> None:
    """The command has ended: forget its folder, give the previous SIGINT handler back
    and, in process, clear the interrupt state so that the next command starts afresh."""
    _Signal.folder = None
    if _Signal.previous is not None:
        signal.signal(signal.SIGINT, _Signal.previous)
        _Signal.previous = None
    if not program:
        _Signal.received.clear()
        output.INTERRUPTED.clear()
        with contextlib.suppress(RuntimeError):
            _Signal.said.release()
