"""`--backend ray`: route, score and generate many files on a Ray cluster (the optional extra pipetool[ray]).

The driver (the process the user started) reads every input and writes every output; tasks get bytes and
return text, so the cluster's nodes need pipetool installed but no shared file system. Outputs are written
atomically as each task returns, so a run that dies leaves whole files, and `route --resume` skips what is done.

What many tasks share goes to the object store once: the solver (with a learned router's weights) for route,
and for score each scene's grids and installation fields (SceneProblems, built by one task per scene and read
by every layout of that scene). A task whose worker or node dies is run again (RETRIES times).
"""

from __future__ import annotations

import contextlib
import os
import sys
from pathlib import Path
from typing import Callable, Iterator, Optional, Sequence

from .errors import PipetoolError, UsageError
from .workers import start_reaper, stop_reaper

RETRIES = 3
"""Ray re-runs a task this many times when its worker process or its node dies."""
WINDOW = 4
"""Tasks in flight per CPU of the cluster: enough to keep every CPU busy, few enough that a batch of large
scenes is not all held in the object store at once."""
NO_RAY = "--backend ray: Ray is not installed; install it with: pip install 'pipetool[ray]'"


def _ray():
    try:
        import ray
    except ImportError:
        raise UsageError(NO_RAY) from None
    return ray


@contextlib.contextmanager
def session(address: Optional[str], logs: bool = False) -> Iterator:
    """Ray, connected: to `address` (auto: the cluster `ray start` runs on this machine or RAY_ADDRESS names;
    HOST:PORT: that cluster's head), or with None to a new Ray instance on this machine only, listening on the
    loopback address, shut down at the end. A process already connected (a test's cluster) stays connected.
    `logs`: the tasks' printed lines are shown here (training's progress)."""
    if address is None and "ray" not in sys.modules:
        # A local instance serves this process alone: keep its ports off the network (read when ray is imported).
        os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")
    ray = _ray()
    if ray.is_initialized():
        yield ray
        return
    # No runtime_env: tasks then run in the workers each node starts ahead (Ray sets OMP_NUM_THREADS to a
    # task's CPUs; pipetool's numba kernels are single-threaded).
    kw = dict(log_to_driver=logs, include_dashboard=False, logging_level="ERROR")
    reaper = None
    try:
        if address is None:
            # The instance's processes, its raylet's agents included, die with this one, even after kill -9.
            reaper = start_reaper()
            ray.init(address="local", _node_ip_address="127.0.0.1", **kw)
        else:
            _reachable(address)
            ray.init(address=address, **kw)
    except BaseException as e:
        stop_reaper(reaper, kill=True)  # what the failed start left running goes with it
        if not isinstance(e, (ConnectionError, ValueError, RuntimeError, OSError)):
            raise
        where = f"--address {address}" if address else "--backend ray"
        first = (str(e).strip().splitlines() or [type(e).__name__])[0]
        raise PipetoolError(f"{where}: could not connect to a Ray cluster ({first}); start one with `ray start "
                            f"--head`, or leave --address out to run on this machine") from None
    try:
        yield ray
    finally:
        ray.shutdown()
        stop_reaper(reaper, kill=False)


def _reachable(address: str, timeout_s: float = 5.0) -> None:
    """Raise ConnectionError unless the head's port answers: Ray itself retries a dead address for minutes."""
    import socket

    if address == "auto":
        from ray._private.services import canonicalize_bootstrap_address

        where = canonicalize_bootstrap_address(address)
        if where is None:
            raise ConnectionError("no running cluster found")
    else:
        where = address  # as given: Ray would name 127.0.0.1 by this machine's address instead
    host, _, port = where.rpartition(":")
    try:
        sock = socket.create_connection((host.strip("[]"), int(port)), timeout=timeout_s)
    except (OSError, ValueError) as e:
        raise ConnectionError(f"nothing answers at {where}: {getattr(e, 'strerror', None) or e}") from None
    # A Ray head's GCS is a gRPC server: to HTTP/2's client preface and an empty SETTINGS frame it answers
    # with a SETTINGS frame at once. Anything else (a web server, a silent port) is not a Ray head, where
    # ray.init would wait for minutes.
    try:
        with sock:
            sock.settimeout(timeout_s)
            sock.sendall(b"PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n" + b"\x00\x00\x00\x04\x00\x00\x00\x00\x00")
            frame = sock.recv(9)
    except OSError:
        frame = b""
    if len(frame) < 4 or frame[3] != 4:
        raise ConnectionError(f"what answers at {where} is not a Ray cluster's head (no gRPC answer within "
                              f"{timeout_s:g} s)")


def _cpus(ray) -> int:
    return max(1, int(ray.cluster_resources().get("CPU", 1)))


def _gave_up(e: Exception) -> PipetoolError:
    first = (str(e).strip().splitlines() or [type(e).__name__])[0]
    return PipetoolError(f"the Ray task failed {RETRIES + 1} times, its worker or node dying "
                         f"({type(e).__name__}: {first[:200]})")


def _run(ray, fn, args: Sequence[tuple], on_done: Callable[[int, object], None], name: str) -> None:
    """Run fn(*args[i]) as Ray tasks, at most WINDOW per CPU in flight, and call on_done(i, result) as each
    returns, in the order they finish. A task that still fails after RETRIES re-runs gives on_done(i, error)
    with a PipetoolError; an exception raised inside fn (a bug: fn returns users' errors) is raised."""
    task = ray.remote(num_cpus=1, max_retries=RETRIES)(fn)
    window = WINDOW * _cpus(ray)
    pending: dict = {}
    todo = iter(range(len(args)))
    try:
        while True:
            while len(pending) < window:
                i = next(todo, None)
                if i is None:
                    break
                pending[task.options(name=f"pipetool-{name}").remote(*args[i])] = i
            if not pending:
                return
            ready, _ = ray.wait(list(pending), num_returns=1)
            for ref in ready:
                i = pending.pop(ref)
                try:
                    result = ray.get(ref)
                except ray.exceptions.RayTaskError as e:
                    cause = getattr(e, "cause", None)
                    if isinstance(cause, PipetoolError):
                        result = cause
                    elif isinstance(cause, ray.exceptions.RayError):  # an input task it needed failed for good
                        result = _gave_up(cause)
                    else:  # a bug in pipetool: its traceback, as the local run shows it
                        raise e.as_instanceof_cause() from None
                except ray.exceptions.RayError as e:  # the worker or node died more than RETRIES times
                    result = _gave_up(e)
                on_done(i, result)
    except BaseException:
        for ref in pending:
            with contextlib.suppress(Exception):
                ray.cancel(ref, force=True)
        raise


# --- route ---------------------------------------------------------------------------------------------------

def _route_task(scene_path: str, data: bytes, solver, weights, out: Optional[str], ref: str):
    from dataclasses import replace

    import ray

    from .batch import route_file

    return replace(route_file(scene_path, solver, weights, out, data=data, write=False, ref=ref),
                   node=ray.get_runtime_context().get_node_id())


def route_files_ray(scenes: Sequence[str], solver, weights, targets: Sequence[Optional[str]], address: Optional[str],
                    on_result: Optional[Callable[[object], None]] = None) -> list:
    """batch.route_files on Ray: one task per scene; the driver writes each layout atomically as it returns.
    Results in the scenes' order; on_result(SceneResult) is called as each scene is done (after its layout is
    written)."""
    from dataclasses import replace

    from .batch import SceneResult, scene_ref
    from .fileio import read_bytes, write_atomic

    results: list = [None] * len(scenes)

    def finish(i: int, r) -> None:
        results[i] = r
        if on_result:
            on_result(r)

    todo, args = [], []
    for i, s in enumerate(scenes):
        try:
            args.append((s, read_bytes(s)))  # read here: the workers need no access to the driver's files
            todo.append(i)
        except PipetoolError as e:
            finish(i, SceneResult(s, error=str(e), code=e.exit_code))

    def on_done(j: int, r) -> None:
        i = todo[j]
        if isinstance(r, PipetoolError):
            r = SceneResult(scenes[i], error=f"{scenes[i]}: {r}", code=r.exit_code)
        elif r.error is None and targets[i] is not None:
            try:
                write_atomic(targets[i], r.text)
                r = replace(r, out=targets[i], text=None)
            except PipetoolError as e:  # as the local run: that scene's error, the others still written
                r = SceneResult(scenes[i], error=str(e), code=e.exit_code)
        finish(i, r)

    if todo:  # else every scene was unreadable: no cluster needed
        with session(address) as ray:
            ref = ray.put(solver)  # once: every task reads it from the object store
            _run(ray, _route_task, [(s, data, ref, weights, targets[i], scene_ref(s, targets[i]))
                                    for i, (s, data) in zip(todo, args)], on_done, "route")
    return results


# --- score ---------------------------------------------------------------------------------------------------

def _prepare_task(data: bytes, scene_path: str):
    """A scene's SceneProblems with every footprint's grid and installation field built: what each layout of
    the scene scores against. Returns the PipetoolError of a bad scene instead."""
    from .problem import SceneProblems
    from .scene import scene_from_bytes

    try:
        return SceneProblems(scene_from_bytes(data, scene_path), reserve=False).build_shared()
    except PipetoolError as e:
        return e


def _score_task(layout, layout_path: str, scene_path: str, problems):
    from .layout import check_scene
    from .scoring import score_routes

    if isinstance(problems, PipetoolError):
        return problems
    try:
        check_scene(layout, layout_path, problems.scene, scene_path)
        return score_routes(problems.scene, layout, layout_path, problems)
    except PipetoolError as e:
        return e


def score_files_ray(layouts: Sequence[str], scene_path: Optional[str], address: Optional[str],
                    advance: Optional[Callable[[], None]] = None) -> list:
    """scoring.score_layout over many layouts on Ray: one task per scene builds its grids and fields into the
    object store, one task per layout scores against them. RouteScores in the layouts' order; the first bad
    layout's error is raised after all have run, as the local run raises it."""
    from .fileio import read_bytes
    from .layout import existing_scene_path, load_layout

    parsed, errors = [], {}
    for i, p in enumerate(layouts):
        try:
            lay = load_layout(p)
            parsed.append((i, lay, str(existing_scene_path(lay, p, scene_path))))
        except PipetoolError as e:
            errors[i] = e
    results: list = [None] * len(layouts)

    def on_done(j: int, r) -> None:
        i = parsed[j][0]
        if isinstance(r, PipetoolError):
            errors[i] = r
        else:
            results[i] = r
        if advance:
            advance()

    if parsed:
        with session(address) as ray:
            prepared: dict = {}
            prepare = ray.remote(num_cpus=1, max_retries=RETRIES)(_prepare_task)
            for _, _, spath in parsed:
                if spath not in prepared:
                    try:
                        prepared[spath] = prepare.remote(read_bytes(spath), spath)
                    except PipetoolError as e:
                        prepared[spath] = ray.put(e)
            _run(ray, _score_task, [(lay, layouts[i], spath, prepared[spath]) for i, lay, spath in parsed],
                 on_done, "score")
    if errors:
        raise errors[min(errors)]
    return [s for r in results for s in r]


# --- gen -----------------------------------------------------------------------------------------------------

def _gen_task(seed: int, indices: Sequence[int], cfg, prefix: str) -> list[tuple[str, str]]:
    from .generate import room_files

    return list(room_files(seed, indices, cfg, prefix))


def gen_rooms_ray(n: int, seed: int, cfg, prefix: str, folder, address: Optional[str],
                  advance: Optional[Callable[[int], None]] = None) -> None:
    """generate_room(seed, i) for i < n on Ray, in chunks (a room takes milliseconds: a task each would be
    mostly overhead); the driver writes each scene file atomically. The files are those the local run writes."""
    from .fileio import write_atomic

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    with session(address) as ray:
        size = max(1, min(50, -(-n // (WINDOW * _cpus(ray)))))
        chunks = [list(range(a, min(n, a + size))) for a in range(0, n, size)]

        def on_done(j: int, r) -> None:
            if isinstance(r, PipetoolError):
                raise PipetoolError(f"gen: rooms {chunks[j][0]}-{chunks[j][-1]}: {r}")
            for name, text in r:
                write_atomic(folder / f"{name}.yaml", text)
            if advance:
                advance(len(r))

        _run(ray, _gen_task, [(seed, c, cfg, prefix) for c in chunks], on_done, "gen")
