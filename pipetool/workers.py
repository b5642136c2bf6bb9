"""Worker processes for `route --jobs` and training's data collection: they die with their parent (even after
kill -9), leave Ctrl-C to it, and are stopped at once when the parent gives up."""

from __future__ import annotations

import contextlib
import ctypes
import os
import signal
import sys
import threading
import time
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context
from typing import Iterator

_PR_SET_PDEATHSIG = 1


def _parent_death_signal() -> bool:
    """Ask Linux to SIGKILL this process when its parent dies; False where that is not available."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        return libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def _watchdog(parent: int, every_s: float = 0.5) -> None:
    while True:
        if os.getppid() != parent:
            os._exit(1)
        time.sleep(every_s)


def init_worker(parent: int) -> None:
    """Pool initializer: one thread for numba, Ctrl-C ignored (the parent stops the pool), and death with the
    parent: by prctl on Linux, else by a watchdog thread that polls the parent's pid."""
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if not _parent_death_signal():
        threading.Thread(target=_watchdog, args=(parent,), daemon=True).start()
    if os.getppid() != parent:  # the parent died before prctl took effect
        os._exit(1)


def kill_pool(pool: ProcessPoolExecutor) -> None:
    """Stop every worker now, without waiting for the tasks they run."""
    procs = list((getattr(pool, "_processes", None) or {}).values())
    for p in procs:
        with contextlib.suppress(Exception):
            p.kill()
    pool.shutdown(wait=False, cancel_futures=True)
    for p in procs:
        with contextlib.suppress(Exception):
            p.join(5)


@contextlib.contextmanager
def worker_pool(jobs: int) -> Iterator[ProcessPoolExecutor]:
    """A forked ProcessPoolExecutor of `jobs` workers (init_worker); on any exception in the body, Ctrl-C
    included, the workers are killed before it propagates."""
    pool = ProcessPoolExecutor(jobs, mp_context=get_context("fork"), initializer=init_worker,
                               initargs=(os.getpid(),))
    try:
        yield pool
    except BaseException:
        kill_pool(pool)
        raise
    pool.shutdown(wait=True)


def _proc_table() -> dict[int, list[tuple[int, str]]]:
    """Linux's process table from /proc: parent pid -> [(pid, start time in clock ticks)]."""
    kids: dict[int, list[tuple[int, str]]] = {}
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open(f"/proc/{d}/stat") as f:
                stat = f.read()
        except OSError:
            continue
        rest = stat[stat.rindex(")") + 2:].split()  # after "pid (comm) ": state, ppid, ..., starttime (22nd)
        kids.setdefault(int(rest[1]), []).append((int(d), rest[19]))
    return kids


def reap(parent: int, every_s: float = 0.5) -> None:
    """The reaper's loop (a process of its own, `start_reaper`): while `parent` lives, note every process
    descended from it that started after the reaper. When the pipe on standard input closes with nothing
    written (the parent died, even by kill -9, or gave up starting what it watched), SIGKILL each noted process
    that still runs (the same pid and start time), such as the agents of a local Ray instance, which its
    raylet starts and which outlive it. A byte on the pipe first (`stop_reaper`, after a clean shutdown) stands
    it down: nothing is killed."""
    import select

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    seen: dict[int, str] = {}
    me = os.getpid()
    since = int(next(started for pid, started in _proc_table().get(parent, []) if pid == me))

    def note() -> None:
        kids, stack = _proc_table(), [parent]
        while stack:
            for pid, started in kids.get(stack.pop(), []):
                # Only what was started after the reaper: the parent's older children are not its to kill.
                if pid != me and int(started) >= since and seen.setdefault(pid, started) == started:
                    stack.append(pid)

    while True:
        ready, _, _ = select.select([0], [], [], every_s)
        if ready:
            if os.read(0, 1):
                return  # stood down
            break
        note()
    note()
    alive = {pid: started for kids in _proc_table().values() for pid, started in kids}
    for pid, started in seen.items():
        if alive.get(pid) == started:
            with contextlib.suppress(OSError):
                os.kill(pid, signal.SIGKILL)


_REAPER_FDS: set[int] = set()
"""The write ends of this process's reapers' pipes: a forked child closes them (`_close_in_child`), else it
would hold a pipe open and its parent's death would go unseen."""


def _close_in_child() -> None:
    for fd in list(_REAPER_FDS):
        with contextlib.suppress(OSError):
            os.close(fd)
    _REAPER_FDS.clear()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_close_in_child)


def start_reaper():
    """Start a process that kills what this process starts from now on once this process is gone (`reap`),
    unless `stop_reaper` stands it down first; in a session of its own, so that Ctrl-C's signal to the
    terminal's group leaves it be. Returns its handle, or None where /proc is not there to read (not Linux)."""
    if not os.path.isdir("/proc/self"):
        return None
    import subprocess

    r, w = os.pipe()  # not inherited by what this process execs; closed in what it forks (_close_in_child)
    proc = subprocess.Popen([sys.executable, "-c", f"from pipetool.workers import reap; reap({os.getpid()})"],
                            stdin=r, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    os.close(r)
    _REAPER_FDS.add(w)
    return w, proc


def stop_reaper(handle, kill: bool) -> None:
    """End a reaper: with kill, as if this process had died (what it noted is killed: a start that failed
    half-way); without, stood down after a clean shutdown. Waits for it to exit."""
    if handle is None:
        return
    w, proc = handle
    with contextlib.suppress(OSError):
        if not kill:
            os.write(w, b"x")
        os.close(w)
    _REAPER_FDS.discard(w)
    with contextlib.suppress(Exception):
        proc.wait(timeout=5)
