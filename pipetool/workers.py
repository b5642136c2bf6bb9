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
