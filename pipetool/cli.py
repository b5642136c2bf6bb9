"""The `pipetool` command: parse, call the library, print. No algorithms live here."""

from __future__ import annotations

import contextlib
import functools
import os
import statistics
import sys
import threading
from pathlib import Path
from typing import Callable, List, Optional

import typer
from typer.core import TyperGroup

from . import __version__
from .errors import OutputError, PipetoolError, UsageError
from .fileio import excerpt, printable
from .generate import GenConfig
from .methods import DEFAULT_METHOD, METHODS, make_solver, method as method_entry
from .objective import DEFAULT_PRESET, PRESETS, parse_weights
from .scene import DEFAULT_CELL
from .rl.config import DEFAULT_BEAM, DEFAULT_TOPK, TrainConfig

def _err(line: str) -> None:
    """One line to standard error, its control characters escaped (names and paths come from files)."""
    sys.stderr.write(printable(line) + "\n")


class _OneLineErrors(TyperGroup):
    """The command group, whose usage errors (an unknown option, a bad or missing value) are one line on
    standard error, `Error: ... (see 'pipetool CMD --help')`, with exit 2, as every other error is one line;
    click's and typer's own are a usage block and a box."""

    def main(self, *args, standalone_mode: bool = True, **kwargs):
        if not standalone_mode:
            return super().main(*args, standalone_mode=False, **kwargs)
        try:  # typer's own copy of click (typer 0.2x), else click
            from typer._click import exceptions as cx
        except ImportError:  # pragma: no cover
            from click import exceptions as cx

        try:
            rv = super().main(*args, standalone_mode=False, **kwargs)
        except cx.ClickException as e:
            ctx = getattr(e, "ctx", None)
            hint = f" (see '{ctx.command_path} --help')" if ctx is not None and isinstance(e, cx.UsageError) else ""
            _err(f"Error: {' '.join(e.format_message().split())}{hint}")
            sys.exit(e.exit_code)
        except typer.Abort:
            _err("Error: interrupted")
            sys.exit(130)
        sys.exit(rv if isinstance(rv, int) else 0)


app = typer.Typer(add_completion=False, no_args_is_help=True, pretty_exceptions_enable=False, cls=_OneLineErrors,
                  help="Automatic 3D layout of building pipes: generate rooms, route pipes, score layouts.")

_state = {"debug": False}
EXIT_UNROUTED = 3


def _guard(fn: Callable) -> Callable:
    """Turn library errors into `Error: ...` lines and the right exit code; a traceback only with --debug."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except PipetoolError as e:
            if _state["debug"]:
                raise
            for line in str(e).splitlines():
                _err(f"Error: {line}")
            raise typer.Exit(e.exit_code) from None
        except SystemError as e:  # Ctrl-C inside a numba kernel surfaces as "returned a result with an exception set"
            if _state["debug"] or not isinstance(e.__context__, KeyboardInterrupt):
                raise
            _interrupted()
        except MemoryError:
            if _state["debug"]:
                raise
            _err("Error: out of memory (nothing was written); use a coarser cell or a smaller room")
            raise typer.Exit(1) from None
        except KeyboardInterrupt:
            if _state["debug"]:
                raise
            _interrupted()

    return wrapper


def _interrupted() -> None:
    """Ctrl-C: one line, exit 130. The --jobs workers were killed on the way here; what their pipes raise as
    the interpreter shuts down ("Exception ignored in ...") is not the user's business, so it is not shown.
    The command's own clean-up has run (the exception unwound it); the process then ends at once, skipping
    the interpreter's shutdown: with torch loaded that took over a second, and when `_in_thread` left a search
    running a clean shutdown would wait for it. In a caller's process (not `pipetool` itself) it raises Exit."""
    _err("interrupted (outputs already written are whole; the one in progress was not written)")
    sys.unraisablehook = lambda unraisable: None
    if _state.get("abandoned") or _state.get("main"):
        from .fileio import remove_live_temps

        remove_live_temps()
        for stream in (sys.stdout, sys.stderr):
            with contextlib.suppress(Exception):  # a closed pipe downstream must not turn this into a traceback
                stream.flush()
        os._exit(130)
    raise typer.Exit(130) from None


def _in_thread(fn: Callable, *args, **kwargs):
    """`fn(*args, **kwargs)` in a worker thread, so that Ctrl-C stops the command at once. Python handles a
    signal only in the main thread, between its bytecodes; a search kernel holds the thread that calls it until
    it returns (seconds on a storey), while it releases the GIL (nogil), so a main thread that only waits sees
    the signal within its poll. Ctrl-C then leaves the worker behind (`_interrupted` ends the process)."""
    box: dict = {}

    def work() -> None:
        try:
            box["value"] = fn(*args, **kwargs)
        except BaseException as e:  # handed to the main thread, which raises it as if fn had run there
            box["error"] = e

    worker = threading.Thread(target=work, name="pipetool-work", daemon=True)
    worker.start()
    try:
        while worker.is_alive():
            worker.join(0.05)
    except KeyboardInterrupt:
        _state["abandoned"] = True
        raise
    if "error" in box:
        raise box["error"]
    return box["value"]


def _version(value: bool) -> None:
    if value:
        typer.echo(f"pipetool {__version__}")
        raise typer.Exit()


@app.callback()
def main_options(
    debug: bool = typer.Option(False, "--debug", help="Show a traceback on errors."),
    version: bool = typer.Option(False, "--version", callback=_version, is_eager=True, help="Print the version."),
) -> None:
    _state["debug"] = debug


class _NoBar:
    """What _progress gives for a single item: the same calls, nothing drawn, and rich never imported."""

    def __enter__(self) -> "_NoBar":
        return self

    def __exit__(self, *exc) -> None:
        return None

    def add_task(self, *args, **kwargs) -> int:
        return 0

    def advance(self, *args, **kwargs) -> None:
        return None

    def update(self, *args, **kwargs) -> None:
        return None


def _progress(total: int, label: str):
    if total < 2:
        return _NoBar()
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    console = Console(stderr=True)
    return Progress(TextColumn(label), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn(),
                    console=console, transient=True, disable=not console.is_terminal)


#: A scene of more than this many pipes, routed alone in this process, shows a bar per phase and a line as
#: each pipe is placed.
PIPE_PROGRESS = 10


class _PipeProgress:
    """router.Progress for one scene: a bar over the pipes of each phase (on a terminal), and a line on standard
    error as each pipe is placed in routing order."""

    def __init__(self, scene) -> None:
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

        self.name = scene.name
        self.console = Console(stderr=True)
        self.bar = Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                            console=self.console, transient=True, disable=not self.console.is_terminal)
        self.phase, self.task = None, None

    def __call__(self, phase, done, total, pipe, cost, seconds) -> None:
        if phase != self.phase:
            if self.task is None:
                self.bar.start()
            else:
                self.bar.remove_task(self.task)
            self.phase, self.task = phase, self.bar.add_task(f"{self.name}: {phase}", total=total)
        self.bar.update(self.task, completed=done, total=total)
        if phase == "in order" and pipe is not None:
            line = printable(f"{self.name}: pipe {pipe}: placed in order {done}/{total}, cost "
                             f"{cost:g} ({seconds * 1000:.0f} ms)" if cost is not None else
                             f"{self.name}: pipe {pipe}: placed in order {done}/{total}")
            if self.console.is_terminal:
                self.bar.console.print(line, markup=False, highlight=False)
            else:
                _err(line)

    def close(self) -> None:
        if self.task is not None:
            self.bar.stop()


class _PipeProgresses:
    """route_files' progress: a _PipeProgress for each scene of more than PIPE_PROGRESS pipes."""

    def __init__(self) -> None:
        self.open: list[_PipeProgress] = []

    def __call__(self, scene):
        if len(scene.pipes) <= PIPE_PROGRESS:
            return None
        self.open.append(_PipeProgress(scene))
        return self.open[-1]

    def close(self) -> None:
        for p in self.open:
            p.close()


BACKENDS = ("local", "ray")
_BACKEND_HELP = ("local (this machine's processes) or ray (tasks on a Ray cluster: pip install 'pipetool\\[ray]'; "
                 "see --address).")
_ADDRESS_HELP = ("With --backend ray: auto (the cluster `ray start` runs here, or RAY_ADDRESS) or HOST:PORT of a "
                 "cluster's head; default: a new Ray instance on this machine, for this run only.")


_SCENE_HELP = ("The scene file the layout was routed on, where the layout's `scene` does not find it (it is looked "
               "for beside the layout, then in the working directory).")


def _backend(backend: str, address: Optional[str]) -> str:
    if backend not in BACKENDS:
        raise UsageError(f"--backend: {backend!r} is not one of {', '.join(BACKENDS)}")
    if address is not None and backend != "ray":
        raise UsageError("--address: only with --backend ray")
    if address is not None and address != "auto":
        host, _, port = address.rpartition(":")
        if not host.strip("[]") or not port.isdigit() or not 0 < int(port) < 65536:
            raise UsageError(f"--address: {address!r} is not auto or HOST:PORT (a port from 1 to 65535)")
    return backend


@app.command()
@_guard
def gen(
    n: int = typer.Option(100, "--n", min=1, help="Number of rooms."),
    seed: int = typer.Option(0, "--seed", min=0, max=2**63 - 1,
                             help="Series seed: room i of seed S is always the same room."),
    out: Path = typer.Option(Path("scenes"), "--out", help="Folder for the scene files."),
    pipes: int = typer.Option(GenConfig.pipes, "--pipes", min=0, max=1000, help="Pipes per room."),
    networks: int = typer.Option(GenConfig.networks, "--networks", min=0, max=100,
                                 help="Branched networks per room besides the pipes: water to wall fixtures, "
                                      "sprinklers under the ceiling, drainage from floor inlets, in turn."),
    terminals: int = typer.Option(GenConfig.terminals, "--terminals", min=2, max=64,
                                  help="Terminals per network (ends; drainage: starts)."),
    ducts: int = typer.Option(GenConfig.ducts, "--ducts", min=0, max=1000, help="Ducts per room, under the beams."),
    equipment: int = typer.Option(GenConfig.equipment, "--equipment", min=0, max=1000,
                                  help="Floor-standing boxes per room."),
    partitions: int = typer.Option(GenConfig.partitions, "--partitions", min=0, max=1000,
                                   help="Partition walls with a door opening, per room."),
    drain_slope: float = typer.Option(GenConfig.drain_slope, "--drain-slope", min=0.0, max=1.0,
                                      help="With --pipes > 1: min_slope of the drainage pipes (0: none)."),
    prefix: str = typer.Option("room", "--prefix", help="File names are PREFIX_0000.yaml, ..."),
    backend: str = typer.Option("local", "--backend", help=_BACKEND_HELP),
    address: Optional[str] = typer.Option(None, "--address", help=_ADDRESS_HELP),
) -> None:
    """Generate random rooms after the paper's rules (5-10 m by 5-10 m, 2.8-4 m high, beams and columns)."""
    from .fileio import write_atomic
    from .generate import room_files

    if not _plain_name(prefix):
        raise UsageError(f"--prefix: {excerpt(prefix)} must be a plain file name part: no '/', '\\', '..', "
                         f"control characters or leading '.', so that every file lands in --out")
    if pipes + networks == 0:
        raise UsageError("--pipes: 0 with no --networks makes rooms with nothing to route")
    cfg = GenConfig(pipes=pipes, ducts=ducts, equipment=equipment, partitions=partitions,
                    drain_slope=drain_slope or None, networks=networks, terminals=terminals)
    if out.exists() and not out.is_dir():
        raise OutputError(f"{out}: exists and is not a folder")
    with _progress(n, "gen") as bar:
        task = bar.add_task("gen", total=n)
        if _backend(backend, address) == "ray":
            from .cluster import gen_rooms_ray

            gen_rooms_ray(n, seed, cfg, prefix, out, address, advance=lambda k: bar.advance(task, k))
        else:
            for name, text in room_files(seed, range(n), cfg, prefix):
                write_atomic(out / f"{name}.yaml", text)
                bar.advance(task)
    _err(f"wrote {n} scene(s) to {out}/")


def _plain_name(text: str) -> bool:
    """Whether `text` can only name a file inside the folder it is joined to."""
    return (bool(text) and len(text) <= 200 and not text.startswith(".") and printable(text) == text
            and not any(c in text for c in "/\\\0\t\n") and Path(text).name == text)


@app.command(short_help="Route every pipe of each scene: astar or dijkstra (proven minimum cost) or drl (the learned "
                        "router).")
@_guard
def route(
    scenes: List[Path] = typer.Argument(..., help="Scene files (pipetool/scene-1 YAML)."),
    method: str = typer.Option(DEFAULT_METHOD, "--method", help="; ".join(f"{m.name}: {m.summary}"
                                                                           for m in METHODS.values()) + "."),
    weights: str = typer.Option(DEFAULT_PRESET, "--weights",
                                help=f"A preset ({', '.join(PRESETS)}) or length=A,elbow=B,install=C[,tee=D] "
                                     f"(tee: per tee of a network, default the elbow weight)."),
    model: Optional[Path] = typer.Option(None, "--model", help="With --method drl: the model (a pipetool/model-2 "
                                         ".zip, data only); default for --weights: ./models/drl-PRESET.zip if there, "
                                         "else the shipped pipetool/models/drl-PRESET.zip."),
    out: Optional[Path] = typer.Option(None, "--out", help="Layout file for one scene (default: standard "
                                       "output), or a folder where x.yaml gives x.layout.yaml."),
    jobs: int = typer.Option(1, "--jobs", min=1, help="Worker processes for many scenes (--backend local)."),
    backend: str = typer.Option("local", "--backend", help="Where the scenes are routed: " + _BACKEND_HELP),
    address: Optional[str] = typer.Option(None, "--address", help=_ADDRESS_HELP),
    resume: bool = typer.Option(False, "--resume", help="Skip each scene whose layout in --out was routed on "
                                "this very scene file (its hash) with the same --method, --weights and pipetool "
                                "version (not compared: --model, --beam, --topk, --fallback, --tree)."),
    beam: int = typer.Option(DEFAULT_BEAM, "--beam", help="With --method drl: routes kept side by side at each "
                             "step (1: the policy's greedy rollout)."),
    topk: int = typer.Option(DEFAULT_TOPK, "--topk", help="With --method drl: the policy's likeliest moves each "
                             "kept route tries (1 to 6)."),
    fallback: Optional[str] = typer.Option(None, "--fallback", help="With --method drl: astar or dijkstra lays a "
                                           "pipe the policy does not bring to its end (the layout says which "
                                           "router laid each pipe); default: that pipe fails."),
    tree: str = typer.Option("auto", "--tree", help="Branched networks (astar, dijkstra): exact (Dreyfus-Wagner "
                             "over terminal subsets, proven optimal), fast (shortest paths from the tree, then "
                             "improved; a lower bound beside the cost), or auto: exact up to 4 terminals."),
    keep: Optional[Path] = typer.Option(None, "--keep", help="A layout of this scene routed before: its routes "
                                        "whose pipes are unchanged are kept as they are, and the other pipes are "
                                        "routed around them (one scene; the same --method and --weights)."),
    reroute: List[str] = typer.Option([], "--reroute", help="With --keep: route this pipe (an id) again all the "
                                      "same; may be given more than once."),
) -> None:
    """Route every pipe of each scene: an exact method's proven minimum cost (astar, dijkstra) or the learned
    router's policy (drl). Exit 3 if some pipe failed (the layout is still written, with the reason)."""
    from .batch import layout_targets

    entry = method_entry(method)
    _check_route_options(entry, scenes, jobs, _backend(backend, address), resume, out, model, fallback, beam, topk,
                         tree, keep, reroute)
    w = parse_weights(weights)
    solver = _route_solver(entry, w, weights, model, beam, topk, fallback, tree)
    targets = layout_targets(scenes, out)
    names = [str(s) for s in scenes]
    done = _up_to_date(names, targets, solver, w) if resume else {}
    todo = [i for i in range(len(names)) if i not in done]
    fresh = iter(_route_todo([names[i] for i in todo], [targets[i] for i in todo], solver, w, method, backend,
                             address, jobs, keep, reroute))
    results = [done[i] if i in done else next(fresh) for i in range(len(names))]
    tally = _RouteTally()
    for i, r in enumerate(results):
        _report_scene(r, tally, single=len(scenes) == 1, resumed=i in done, exact=entry.exact, keep=keep)
    ok_scenes = [r for r in results if r.error is None]
    if ok_scenes and (len(scenes) > 1 or out is not None):
        where = targets[0] if len(scenes) == 1 else f"{out}/"
        _err(f"routed {tally.total - tally.failed}/{tally.total} pipe(s) in {len(ok_scenes)} scene(s)"
             f"{_route_times(tally.times, tally.net_times)}"
             + (f" ({len(done)} of them up to date, not routed again)" if done else "") + f" -> {where}")
    if tally.bad_input or tally.failed:
        raise typer.Exit(1 if tally.bad_input else EXIT_UNROUTED)


def _route_solver(entry, w, weights: str, model, beam: int, topk: int, fallback, tree: str):
    """The method's solver; a warning where the model was trained for other weights than the routes are scored
    with."""
    solver = make_solver(entry.name, **({"tree": tree} if entry.exact else
                                        {"model": model, "weights": w, "beam": beam, "topk": topk,
                                         "fallback": fallback, "tree": tree}))
    trained = getattr(getattr(solver, "policy", None), "preset", w.preset)
    if trained != w.preset:
        _err(f"warning: {solver.model} was trained for --weights {trained}; its routes are scored with "
             f"{weights}, which it did not learn")
    return solver


def _check_route_options(entry, scenes, jobs, backend, resume, out, model, fallback, beam, topk, tree, keep,
                         reroute) -> None:
    """The options route refuses together, before any scene is read."""
    if backend == "ray" and jobs != 1:
        raise UsageError("--jobs: only with --backend local (Ray uses the cluster's CPUs)")
    if resume and out is None:
        raise UsageError("--resume: needs --out (the layouts to check)")
    if model is not None and entry.exact:
        raise UsageError("--model: only with --method drl")
    if entry.exact and fallback is not None:
        raise UsageError("--fallback: only with --method drl")
    if entry.exact and (beam, topk) != (DEFAULT_BEAM, DEFAULT_TOPK):
        raise UsageError("--beam, --topk: only with --method drl")
    if tree not in ("auto", "exact", "fast"):
        raise UsageError(f"--tree: {tree!r} is not one of auto, exact, fast")
    if reroute and keep is None:
        raise UsageError("--reroute: only with --keep")
    if keep is not None and (len(scenes) != 1 or backend != "local" or resume):
        raise UsageError("--keep: one scene, --backend local, without --resume")


def _up_to_date(names: list, targets: list, solver, w) -> dict:
    """--resume: the scenes whose layout in --out is already this very routing, by index, with their results."""
    from .batch import up_to_date

    done = {}
    for i, (s, t) in enumerate(zip(names, targets)):
        r = up_to_date(s, t, solver.name, w)
        if r is not None:
            done[i] = r
    if done:
        _err(f"--resume: {len(done)} of {len(names)} layout(s) already up to date, not routed again")
    return done


def _route_todo(scenes: list, targets: list, solver, w, method: str, backend: str, address, jobs: int, keep,
                reroute) -> list:
    """Route the scenes not up to date, locally or on Ray, with a progress bar and a line as each is done."""
    if not scenes:
        return []
    with _progress(len(scenes), f"route {method}") as bar:
        task = bar.add_task("route", total=len(scenes))

        def advance(r) -> None:
            bar.advance(task)
            _scene_done(r, bar, len(scenes))

        if backend == "ray":
            from .cluster import route_files_ray

            return route_files_ray(scenes, solver, w, targets, address, on_result=advance)
        from .batch import route_files

        pipes = _PipeProgresses() if len(scenes) == 1 else None
        try:
            return _in_thread(route_files, scenes, solver, w, targets, jobs, advance=advance,
                              raise_errors=_state["debug"], progress=pipes,
                              keep=str(keep) if keep is not None else None, reroute=tuple(reroute))
        finally:
            if pipes is not None:
                pipes.close()


class _RouteTally:
    """What route's summary counts over the scenes: pipes, failures, search times (networks apart)."""

    def __init__(self) -> None:
        self.times, self.net_times, self.failed, self.total, self.bad_input = [], [], 0, 0, False


def _report_scene(r, tally: _RouteTally, single: bool, resumed: bool, exact: bool, keep) -> None:
    """One scene's lines: its errors, or its layout (standard output without --out), what --keep kept, each
    failed pipe, and with one scene each pipe's metrics and the total."""
    if r.error is not None:
        for line in r.error.splitlines():
            _err(f"Error: {line}")
        tally.bad_input = True
        return
    if r.text is not None:
        sys.stdout.write(r.text)
    kept_ids = _report_kept(r, keep)
    if r.iterations is not None:
        _err(f"{r.name}: routing in order left pipes unrouted; negotiation ran {r.iterations} iteration(s)")
    for pipe, status, reason, m, note in r.routes:
        tally.total += 1
        if status != "routed":
            tally.failed += 1
            _err(f"{r.name}: pipe {pipe}: failed: {reason}")
            continue
        if pipe not in kept_ids and not resumed:
            (tally.net_times if m.get("tees") is not None else tally.times).append(m["time_s"])
        if single:
            _pipe_line(r.name, pipe, m, "kept" if pipe in kept_ids else f"{m['time_s'] * 1000:.1f} ms")
        if note:
            _err(f"{r.name}: pipe {pipe}: {note}")
    if single and len(r.routes) > 1:
        _scene_total(r, exact)


def _report_kept(r, keep) -> set:
    """With --keep: how many routes were kept, which pipes were routed again and why; the kept pipes' ids."""
    if r.kept is None:
        return set()
    kept_ids, why, dropped = set(r.kept[0]), r.kept[1], r.kept[2]
    _err(f"--keep: kept {len(kept_ids)} route(s) of {keep}" + (f"; routed again: {len(why)}" if why else "")
         + (f"; dropped, not in the scene: {', '.join(dropped)}" if dropped else ""))
    for pipe, because in why:
        _err(f"{r.name}: pipe {pipe}: {because}")
    return kept_ids


def _scene_total(r, exact: bool) -> None:
    """A many-pipe scene's total cost, and for the exact methods why it is not a joint optimum."""
    costs = [m["cost"] for pipe, status, reason, m, note in r.routes if status == "routed"]
    if not costs:
        return
    why = (": each pipe's route is the cheapest that keeps off the pipes laid before it, and negotiation "
           "and rip-up then lower the total, which is not proven optimal for all the pipes together: "
           "dijkstra and astar, which break ties differently, may end with different totals"
           if exact else "")
    _err(f"{r.name}: total cost {sum(costs):g} over {len(costs)} routed pipe(s){why}")


def _pipe_line(scene: str, pipe: str, m: dict, took: str) -> None:
    tees = f", {m['tees']} tees" if m.get("tees") is not None else ""
    _err(f"{scene}: pipe {pipe}: {m['length_cells']} cells, {m['elbows']} elbows{tees}, "
         f"install {m['install_cells']:.2f}, cost {m['cost']:g} ({took})")

def _scene_done(r, bar, scenes: int) -> None:
    """A line as each scene of several is done (under --jobs and Ray too, in the order they finish): what it
    routed and how long its searches took; its errors and failed pipes are listed again at the end."""
    if scenes < 2:
        return
    if r.error is not None:
        line = f"{r.scene}: not routed: {r.error.splitlines()[0]}"
    else:
        done = [m for _, status, _, m, _ in r.routes if status == "routed"]
        line = (f"{r.name}: {len(done)}/{len(r.routes)} pipe(s) routed in {sum(m['time_s'] for m in done):.2f} s"
                + (f" -> {r.out}" if r.out else ""))
    if getattr(bar, "console", None) is not None and bar.console.is_terminal:
        bar.console.print(printable(line), markup=False, highlight=False)
    else:
        _err(line)


def _route_times(times: list, net_times: list) -> str:
    """The summary's times: point-to-point pipes' median, and networks' apart (they take far longer)."""
    out = f", median {statistics.median(times) * 1000:.1f} ms per pipe" if times else ""
    if net_times:
        out += (f"{';' if out else ','} {len(net_times)} network(s): median {statistics.median(net_times):.2f} s, "
                f"longest {max(net_times):.2f} s")
    return out


@app.command()
@_guard
def score(
    layouts: List[Path] = typer.Argument(..., help="Layout files (pipetool/layout-1 YAML)."),
    as_json: bool = typer.Option(False, "--json", help="Print JSON instead of tables."),
    as_csv: bool = typer.Option(False, "--csv", help="Print CSV: the per-route rows, or with --no-routes the "
                                "aggregate rows."),
    scene: Optional[Path] = typer.Option(None, "--scene", help="Score against this scene file instead of the "
                                         "one the layout names (one layout only)."),
    per_route: bool = typer.Option(True, "--routes/--no-routes", help="Include the per-route rows (tables, CSV)."),
    backend: str = typer.Option("local", "--backend", help="Where the layouts are scored: " + _BACKEND_HELP),
    address: Optional[str] = typer.Option(None, "--address", help=_ADDRESS_HELP),
) -> None:
    """Re-validate layouts against their scenes, recompute the metrics, print per-route rows and Table 2."""
    from .scoring import aggregate, score_layout, scores_csv, scores_json, scores_tables

    if as_json and as_csv:
        raise UsageError("--json and --csv: choose one")
    if scene is not None and len(layouts) > 1:
        raise UsageError("--scene: only with a single layout")
    scores = []
    if _backend(backend, address) == "ray":
        from .cluster import score_files_ray

        with _progress(len(layouts), "score") as bar:
            task = bar.add_task("score", total=len(layouts))
            scores = score_files_ray([str(p) for p in layouts], str(scene) if scene else None, address,
                                     advance=lambda: bar.advance(task))
    else:
        for p in layouts:
            scores.extend(score_layout(str(p), str(scene) if scene else None))
    rows = aggregate(scores)
    if as_json:
        typer.echo(scores_json(scores, rows))
    elif as_csv:
        sys.stdout.write(printable(scores_csv(scores, rows, per_route), newlines=True))
    else:
        from rich.console import Console

        console = Console(width=max(Console().width, 120))
        for table in scores_tables(scores, rows, per_route):
            console.print(table)
    bad = [s for s in scores if s.status == "invalid"]
    for s in bad:
        for p in s.problems:
            _err(f"Error: {s.layout}: {p}")
    if bad:
        raise typer.Exit(1)


@app.command()
@_guard
def train(
    weights: str = typer.Option(TrainConfig.preset, "--weights", help=f"Constraint preset: {', '.join(PRESETS)}."),
    timesteps: int = typer.Option(TrainConfig.timesteps, "--timesteps", min=0, help="PPO steps after the warm start."),
    seed: int = typer.Option(TrainConfig.seed, "--seed", min=0, max=2**31 - 1,
                             help="Seeds the training rooms, the network and PPO."),
    out: Optional[Path] = typer.Option(None, "--out", help="Model file (default models/drl-PRESET.zip), replaced "
                                       "only when the run finishes; a readable copy of its metadata .yaml, the "
                                       "evaluation log .log.csv and the checkpoint .ckpt.zip go beside it."),
    net: str = typer.Option(",".join(map(str, TrainConfig.net)), "--net",
                            help="Shared MLP widths, e.g. 256,256, or 'paper' for 4 x 512."),
    bc_rooms: int = typer.Option(TrainConfig.bc_rooms, "--bc-rooms", min=0,
                                 help="Warm start: rooms of A* routes to clone; 0 trains PPO from scratch."),
    dagger_rounds: int = typer.Option(TrainConfig.dagger_rounds, "--dagger-rounds", min=0,
                                      help="DAgger rounds after the cloning."),
    dagger_rooms: int = typer.Option(TrainConfig.dagger_rooms, "--dagger-rooms", min=1, help="Rooms per DAgger round."),
    elbow_reward: Optional[float] = typer.Option(None, "--elbow-reward", help="Override the elbow reward "
                                                 "(the paper's variant: -20)."),
    drop: List[str] = typer.Option([], "--drop", help="Leave out an observation group (repeatable), e.g. angle."),
    rooms: str = typer.Option(TrainConfig.rooms, "--rooms", help="What training samples: world (the wide rooms, "
                              "and lattices, storeys joined by shafts, sparse supports, ends in free space; the "
                              "shipped models'), wide (3-30 m rooms with clutter, thick pipes and drainage, small "
                              "first) or paper (the paper's offices)."),
    eval_every: int = typer.Option(TrainConfig.eval_every, "--eval-every", min=1,
                                   help="PPO steps between evaluations."),
    eval_rooms: int = typer.Option(TrainConfig.eval_rooms, "--eval-rooms", min=1,
                                   help="Fixed evaluation rooms, never trained on."),
    learning_rate: float = typer.Option(TrainConfig.learning_rate, "--learning-rate", min=0.0, help="PPO's."),
    gamma: float = typer.Option(TrainConfig.gamma, "--gamma", min=0.0, max=1.0, help="PPO's discount."),
    ent_coef: float = typer.Option(TrainConfig.ent_coef, "--ent-coef", min=0.0, help="PPO's entropy bonus."),
    clip_range: float = typer.Option(TrainConfig.clip_range, "--clip-range", min=0.0, help="PPO's clip range."),
    checkpoint_every: int = typer.Option(TrainConfig.checkpoint_every, "--checkpoint-every", min=1,
                                         help="PPO steps between checkpoints (.ckpt.zip, for --resume); one is also "
                                         "written after the warm start and at the end."),
    resume: Optional[Path] = typer.Option(None, "--resume", help="Continue PPO from a checkpoint (.ckpt.zip) "
                                          "for --timesteps more steps, keeping its evaluation history; --weights, "
                                          "--net, --drop and --elbow-reward must be the checkpoint's."),
    envs: int = typer.Option(TrainConfig.n_envs, "--envs", min=1, max=1024, help="Environments PPO steps together "
                             "(local: in this process; ray: in Ray actors, one per CPU of the cluster, each "
                             "stepping its share)."),
    backend: str = typer.Option("local", "--backend", help="Where training runs: local, or ray (PPO's "
                                "environments in Ray actors, the warm start's data collected by Ray tasks; "
                                "pip install 'pipetool\\[ray]'; see --address)."),
    address: Optional[str] = typer.Option(None, "--address", help=_ADDRESS_HELP),
) -> None:
    """Train the learned router: behaviour cloning and DAgger on the exact router, then masked PPO."""
    _backend(backend, address)
    if weights not in PRESETS:
        raise UsageError(f"--weights: {weights!r} is not a preset ({', '.join(PRESETS)})")
    if net == "paper":
        widths = (512, 512, 512, 512)
    else:
        try:
            widths = tuple(int(v) for v in net.split(","))
            assert widths and len(widths) <= 16 and all(0 < v <= 4096 for v in widths)
        except (ValueError, AssertionError):
            raise UsageError(f"--net: {excerpt(net)} is not a list of up to 16 widths from 1 to 4096 such as "
                             f"256,256, or 'paper'") from None
    if elbow_reward is not None and not -1000 <= elbow_reward <= 0:
        raise UsageError(f"--elbow-reward: {elbow_reward:g} must be from -1000 to 0 (a penalty)")
    from .rl.features import GROUPS  # numba only, no torch

    for g in drop:
        if g not in GROUPS:
            raise UsageError(f"--drop: {g!r} is not an observation group ({', '.join(GROUPS)})")
    if resume is not None and not resume.exists():
        raise UsageError(f"--resume: {resume} does not exist")
    if rooms not in ("wide", "world", "paper"):
        raise UsageError(f"--rooms: {rooms!r} is not wide, world or paper")
    from .rl.train import train as run_training

    cfg = TrainConfig(preset=weights, timesteps=timesteps, seed=seed, net=widths, bc_rooms=bc_rooms,
                      dagger_rounds=dagger_rounds, dagger_rooms=dagger_rooms, elbow_reward=elbow_reward,
                      drop=tuple(drop), eval_every=eval_every, eval_rooms=eval_rooms, learning_rate=learning_rate,
                      gamma=gamma, ent_coef=ent_coef, clip_range=clip_range, checkpoint_every=checkpoint_every,
                      rooms=rooms, n_envs=envs)
    out = out or Path("models") / f"drl-{weights}.zip"
    with _progress(max(timesteps, 2), "train PPO") as bar:
        task = bar.add_task("train", total=timesteps)

        def progress(done: int, total: int) -> None:
            bar.update(task, completed=done)

        meta = run_training(cfg, out, resume=resume, log=lambda line: bar.console.print(line, markup=False),
                            progress=progress, backend=backend, address=address)
    fe = meta["final_eval"]
    from .rl.train import _rate

    beam = (f", beam {_rate(fe['beam_success_rate'], fe['beam_cost_ratio'])}"
            if fe.get("beam_success_rate") is not None else "")
    _err(f"wrote {out} (selected at {meta['selected_at_timesteps']:,} PPO steps): greedy "
         f"{_rate(fe['success_rate'], fe['cost_ratio'])}{beam} of A* on {eval_rooms} evaluation rooms, "
         f"{meta['wall_time_s']:.0f} s")


def _check_layout(scene, lay, path, what: str) -> None:
    """Refuse a layout `score` would reject (tampered cells, points, branches or hangers), before anything is
    written: every problem, one line each."""
    from .errors import InputError
    from .scoring import score_routes

    problems = [p for sc in score_routes(scene, lay, str(path)) if sc.status == "invalid" for p in sc.problems]
    if problems:
        raise InputError(str(path), problems + [f"({what} takes only layouts that `pipetool score` accepts)"])


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
        if not (320 <= w <= 8192 and 240 <= h <= 8192):  # below that, the legend and tags would cover the model
            raise ValueError
    except ValueError:
        raise UsageError(f"--size: {text!r} is not WIDTHxHEIGHT in pixels, 320 to 8192 wide and 240 to 8192 high, "
                         f"e.g. 1280x960") from None
    return w, h


@app.command(short_help="Draw a scene and its pipes: a PNG, a GLB model, or an interactive HTML view in one file.")
@_guard
def render(
    files: List[Path] = typer.Argument(..., help="Layouts of one scene (several are overlaid, one colour each), "
                                                 "or a scene."),
    out: Path = typer.Option(..., "--out", help="FILE.png (headless render), FILE.glb (3D model) or FILE.html "
                                                "(interactive 3D view in one file: opens offline in a browser)."),
    size: str = typer.Option("1280x960", "--size", help="PNG size, WIDTHxHEIGHT."),
    view: str = typer.Option("iso", "--view", help="iso, top, front or side (the HTML view's first one)."),
    title: Optional[str] = typer.Option(None, "--title", help="A line of text at the top of the PNG or HTML view."),
    pipe_labels: bool = typer.Option(False, "--labels", help="Tag each pipe of the (first) layout with its id, on "
                                                             "its longest run that has room (PNG; clearest with "
                                                             "--view top)."),
    simplify: bool = typer.Option(False, "--simplify", help="Coarser pipes (8 sides, plainer elbows), for a "
                                                            "smaller GLB or HTML view of a large storey."),
    max_mb: float = typer.Option(10.0, "--max-mb", min=0.1, help="The HTML view's size cap in MB: above it nothing "
                                                                 "is written (try --simplify)."),
    scene_file: Optional[Path] = typer.Option(None, "--scene", help=_SCENE_HELP),
) -> None:
    """Draw a scene and its pipes: obstacles by kind; one layout's pipes coloured by system, several layouts a
    colour each; a legend; the room framed to fill the picture. FILE.html is the same model as FILE.glb in a
    page that needs no server or network: orbit, pan and zoom, preset views, toggles per layout, system and
    obstacle kind, and each pipe's metrics on hover or click."""
    kind = out.suffix.lower()
    if kind not in (".png", ".glb", ".html"):
        raise UsageError(f"--out: {out} must end in .png, .glb or .html")
    if pipe_labels and kind != ".png":
        raise UsageError("--labels: only a PNG has labels; a GLB names each pipe's node, and the HTML view shows "
                         "a pipe's id on hover")
    if view not in ("iso", "top", "front", "side"):
        raise UsageError(f"--view: {view!r} is not one of iso, top, front, side")
    wh = _size(size)
    scene, layouts = _render_inputs(files, scene_file)
    scores = _scored(scene, layouts)
    labels = _layout_labels(layouts)
    from .render import build_model, render_png, save_glb

    model, legend = build_model(scene, [lay for _, lay in layouts], labels, simplify=simplify)
    if kind == ".glb":
        save_glb(model, out)
    elif kind == ".html":
        from .viewer import write_view

        n = write_view(out, model, scene, [lay for _, lay in layouts], labels, [str(f) for f, _ in layouts], scores,
                       title, view, simplify, max_mb)
        _err(f"wrote {out} ({n / 1e6:.1f} MB; opens in a browser from the file alone)")
        _failed_exit(layouts, "not drawn")
        return
    else:
        render_png(model, legend, scene.room, out, wh, view, title, pipe_labels)
    _err(f"wrote {out}")
    _failed_exit(layouts, "not drawn")


def _render_inputs(files: List[Path], scene_file: Optional[Path]):
    """render's files read: the one scene (given, or the one the first layout names) and the layouts."""
    from .fileio import parse_yaml, read_bytes
    from .layout import layout_scene, load_layout
    from .scene import load_scene

    scene, layouts = None, []
    for f in files:
        doc = parse_yaml(read_bytes(f), str(f))
        if isinstance(doc, dict) and doc.get("format") == "pipetool/layout-1":
            layouts.append((f, load_layout(f)))
        else:
            if scene is not None:
                raise UsageError(f"{f}: give at most one scene")
            scene = load_scene(f)
    if scene is not None and scene_file is not None:
        raise UsageError(f"--scene: {scene_file} and the scene among the files; give one")
    if scene is None:
        f, lay = layouts[0]
        scene = layout_scene(lay, str(f), str(scene_file) if scene_file else None)
    return scene, layouts


def _scored(scene, layouts: list) -> list:
    """Each layout's scores, refusing any `score` rejects."""
    from .errors import InputError
    from .layout import check_scene
    from .scoring import score_routes

    scores = []
    for f, lay in layouts:
        check_scene(lay, str(f), scene)
        # Draw only what `score` accepts: the same re-validation, so a picture never shows an invalid layout.
        scores.append(score_routes(scene, lay, str(f)))
        problems = [p for sc in scores[-1] if sc.status == "invalid" for p in sc.problems]
        if problems:
            raise InputError(str(f), problems + ["(render draws only layouts that `pipetool score` accepts)"])
    return scores


def _layout_labels(layouts: list) -> list:
    """A distinct legend label per layout: its method, then its weights, file name or place where those repeat."""
    same_weights = len({tuple(lay.weights.as_dict().values()) for _, lay in layouts}) <= 1
    labels = [lay.method if same_weights else f"{lay.method} ({lay.weights.preset or 'custom'})"
              for _, lay in layouts]
    if len(set(labels)) < len(labels):
        labels = [f"{lab} [{f.name}]" for lab, (f, _) in zip(labels, layouts)]
    if len(set(labels)) < len(labels):  # the same file name in two folders, or one file twice
        labels = [f"{lab} ({n + 1})" for n, lab in enumerate(labels)]
    return labels


def _none_routed(f, lay) -> str:
    first = lay.failed[0]
    return f"{f}: no pipe is routed ({len(lay.failed)} failed, such as {first.pipe}: {first.reason})"


def _failed_exit(layouts, what: str) -> None:
    """After an output is written: each failed pipe of each layout on a line with its reason, then exit 3 if any
    (the file stays written: it holds every pipe that was routed)."""
    failed = 0
    for f, lay in layouts:
        failed += len(lay.failed)
        if lay.failed and len(lay.failed) == len(lay.routes):
            _err(_none_routed(f, lay))
            continue
        for r in lay.failed:
            _err(f"{f}: pipe {r.pipe}: failed ({what}): {r.reason}")
    if failed:
        raise typer.Exit(EXIT_UNROUTED)


def _floats(text: str, n: int, option: str) -> tuple[float, ...]:
    try:
        vals = tuple(float(v) for v in text.split(","))
        if len(vals) != n:
            raise ValueError
    except ValueError:
        raise UsageError(f"{option}: {excerpt(text)} is not {n} comma-separated numbers") from None
    return vals


@app.command("import")
@_guard
def import_(
    model: Path = typer.Argument(..., help="An IFC model (IFC2X3 or IFC4)."),
    storey: Optional[str] = typer.Option(None, "--storey", help="The building storey to import: its Name, its "
                                         "GlobalId, or its 0-based index in elevation order (see --list)."),
    out: Optional[Path] = typer.Option(None, "--out", help="The scene file to write (YAML)."),
    list_: bool = typer.Option(False, "--list", help="Print the model's storeys (index, name, GlobalId, elevation, "
                               "elements by class) and exit."),
    cell: float = typer.Option(DEFAULT_CELL, "--cell", help="Grid pitch in metres."),
    region: Optional[str] = typer.Option(None, "--region", help="x0,y0,x1,y1 in metres, model coordinates "
                                                               "(default: the storey's extent)."),
    height: Optional[float] = typer.Option(None, "--height", help="Height of the routing space in metres "
                                                                  "(default: up to the underside of the slab "
                                                                  "above)."),
    pipe: List[str] = typer.Option([], "--pipe", help="id=x,y,z:x,y,z, a pipe's start and end; repeatable."),
    ports: List[Path] = typer.Option([], "--ports", help="A YAML file: pipes: [{id, start, end, ...}], and "
                                                           "optionally coords: model|scene; repeatable (the "
                                                           "files' pipes in turn)."),
    coords: Optional[str] = typer.Option(None, "--coords", help="model (the model's units and coordinates) or "
                                                                "scene (metres from the routing space's "
                                                                "corner, the default)."),
    classes: Optional[str] = typer.Option(None, "--classes", help="Comma-separated IFC classes to import as "
                                                                  "obstacles (default: columns, beams, walls, "
                                                                  "slabs, members, stairs, railings, doors, "
                                                                  "windows, plates, curtain walls, ducts, "
                                                                  "pipes)."),
) -> None:
    """Import one storey of an IFC model as a scene: its elements voxelized and merged into boxes."""
    from .ifc import DEFAULT_CLASSES, import_storey, model_storeys

    if list_:
        for info in model_storeys(model):
            typer.echo(printable(info.line()))
        return
    if storey is None or out is None:
        raise UsageError(f"{'--storey' if storey is None else '--out'}: required (or --list to see the storeys)")
    from .scene import save_scene

    if coords not in (None, "model", "scene"):
        raise UsageError(f"--coords: {coords!r} is not model or scene")
    if not 0.005 <= cell <= 10:
        raise UsageError(f"--cell: {cell:g} must be from 0.005 to 10 metres")
    reg = _floats(region, 4, "--region") if region else None
    pipes, file_coords = _import_pipes(pipe, ports, coords)
    cls = tuple(c.strip() for c in classes.split(",") if c.strip()) if classes else DEFAULT_CLASSES
    with _progress(2, "import: elements") as bar:
        task = bar.add_task("import", total=None)

        def tick(done: int, total: int) -> None:
            bar.update(task, completed=done, total=total)

        files = " and ".join(str(f) for f in ports)
        source = f"{files} (after the {len(pipe)} --pipe)" if pipe and ports else files if ports else "--pipe"
        scene, summary = import_storey(model, storey, cell=cell, region=reg, height=height, classes=cls,
                                       pipes=pipes, coords=coords or file_coords or "scene", progress=tick,
                                       pipes_from=source)
    save_scene(scene, out)
    _import_summary(summary, cell)
    _err(f"wrote {out} ({len(scene.pipes)} pipe(s))")


def _import_pipes(pipe: List[str], ports: List[Path], coords: Optional[str]):
    """import's pipes: the --pipe ones, then each --ports file's; and the coords the files state, which must
    agree with one another and with --coords."""
    from .ifc import load_ports, parse_pipe_arg

    pipes = [parse_pipe_arg(t, n) for n, t in enumerate(pipe)]
    file_coords = None
    for f in ports:
        more, said = load_ports(f)
        pipes += more
        if said and file_coords and said != file_coords[0]:
            raise UsageError(f"--ports: coords: {said} in {f} contradicts coords: {file_coords[0]} in "
                             f"{file_coords[1]}")
        if said and coords and coords != said:
            raise UsageError(f"--coords {coords} contradicts coords: {said} in {f}")
        file_coords = file_coords or ((said, f) if said else None)
    return pipes, (file_coords[0] if file_coords else None)


def _import_summary(summary, cell: float) -> None:
    """What import read and made: elements by class (outside the space, too thin for a cell), the grid, boxes,
    time and memory."""
    def by_class(counts) -> str:
        return ", ".join(f"{n} {c}" for c, n in sorted(counts.items(), key=lambda kv: (-kv[1], kv[0])))

    nx, ny, nz = summary.shape
    outside = f": {by_class(summary.outside_by_class)}" if summary.outside else ""
    thin = f": {by_class(summary.thin_by_class)}" if summary.thin else ""
    _err(f"elements: {by_class(summary.elements) or 'none'} ({summary.outside} outside the routing space{outside}; "
         f"{summary.thin} inside it that reach into no cell{thin})")
    _err(f"grid {nx} x {ny} x {nz} = {nx * ny * nz / 1e6:.1f} M cells of {cell:g} m; {summary.boxes} boxes, voxel "
         f"error {summary.voxel_error}; {summary.seconds:.1f} s, peak memory {summary.peak_mib:.0f} MiB")


@app.command()
@_guard
def export(
    layout: Path = typer.Argument(..., help="A layout file (pipetool route's output)."),
    ifc: Path = typer.Option(..., "--ifc", help="The IFC file to write."),
    into: Optional[Path] = typer.Option(None, "--into", help="Add the pipes to a copy of this model (the one the "
                                                             "scene was imported from), in its coordinates and "
                                                             "units; it is never modified."),
    bend_radius: float = typer.Option(1.5, "--bend-radius", min=1.0,
                                      help="The elbows' centreline radius in pipe diameters (1 is a short-radius "
                                           "elbow); less where the runs beside a bend are shorter, and under 1 "
                                           "the bend is a tight corner (a sphere where the runs meet)."),
    scene_file: Optional[Path] = typer.Option(None, "--scene", help=_SCENE_HELP),
) -> None:
    """Write routed pipes to IFC: segments trimmed to meet swept elbows, grouped by system, with property sets."""
    from .ifc import export_ifc
    from .layout import load_layout_with_scene

    lay, scene = load_layout_with_scene(layout, str(scene_file) if scene_file else None)
    _check_layout(scene, lay, layout, "export")
    if lay.routes and not any(r.routed for r in lay.routes):
        _err(f"{_none_routed(layout, lay)}; nothing written")
        raise typer.Exit(EXIT_UNROUTED)
    s = export_ifc(scene, lay, ifc, str(into) if into else None, bend_radius)
    back = s.back
    tight = f" and {s.tight} tight corner(s) where the runs are too short for an elbow" if s.tight else ""
    tees = f", {back['tees']} tees" if back["tees"] else ""
    of = f" of {len(lay.routes)}" if lay.failed else ""
    _err(f"wrote {ifc} ({back['schema']}): {s.pipes}{of} pipe(s), {back['segments']} segments, {back['swept']} elbows"
         f"{tight}{tees}, {back['length_m']:.2f} m of pipe along the routes ({back['centreline_m']:.2f} m of "
         f"centreline round the elbows), {back['systems']} system(s)")
    if s.angle_unit_added:
        _err(f"note: {into} states no plane-angle unit; the copy states radians, IFC's default, which its angles "
             f"and the elbows' are in")
    from .bom import bom, summary_line

    _err(summary_line(bom([(str(layout), lay, scene)], bend_radius)["total"]))
    _failed_exit([(layout, lay)], "not in the file")


@app.command("bom", short_help="What to order: pipe, elbows, tees, hangers and rods per system and nominal diameter.")
@_guard
def bill_of_materials(
    layouts: List[Path] = typer.Argument(..., help="Layout files (pipetool route's output)."),
    csv_out: Optional[Path] = typer.Option(None, "--csv", help="Write the rows as CSV to this file (replaced "
                                                               "whole), instead of the tables."),
    as_json: bool = typer.Option(False, "--json", help="Print JSON instead of the tables."),
    bend_radius: float = typer.Option(1.5, "--bend-radius", min=1.0, help="As for export: the elbows' radius "
                                                                           "in pipe diameters."),
) -> None:
    """What to order: per layout, system and nominal diameter, the pipe's length in metres, segments, elbows by
    angle, tight corners, tees, hangers and their rods' total length; per-layout and grand totals."""
    from .bom import bom, bom_csv, bom_json, bom_tables
    from .fileio import write_atomic
    from .layout import load_layout_with_scene

    if as_json and csv_out is not None:
        raise UsageError("--json and --csv: choose one")
    items = []
    for p in layouts:
        lay, scene = load_layout_with_scene(p)
        _check_layout(scene, lay, p, "bom")
        items.append((str(p), lay, scene))
    doc = bom(items, bend_radius)
    if as_json:
        typer.echo(bom_json(doc))
    elif csv_out is not None:
        write_atomic(csv_out, bom_csv(doc))
        _err(f"wrote {csv_out}: {sum(len(x['lines']) for x in doc['layouts'])} row(s) and the totals")
    else:
        from rich.console import Console

        console = Console(width=max(Console().width, 120))
        for table in bom_tables(doc):
            console.print(table)


@app.command(short_help="Test every piece export writes against every element of the IFC model; exit 3 if any "
                        "clash.")
@_guard
def clash(
    layout: Path = typer.Argument(..., help="A layout file of a scene imported from an IFC model."),
    ifc: Path = typer.Option(..., "--ifc", help="The model to test against: the one the scene was imported from "
                                                "(or a copy with the pipes exported into it; they are skipped)."),
    bcf: Optional[Path] = typer.Option(None, "--bcf", help="Also write the clashes as BCF 2.1 topics (a .bcf "
                                                           "file), each with a viewpoint and the two GlobalIds."),
    tolerance: float = typer.Option(0.005, "--tolerance", min=0.0, help="Metres a piece may reach into an element "
                                                                        "before it is a clash."),
    as_json: bool = typer.Option(False, "--json", help="Print JSON instead of the table."),
    bend_radius: float = typer.Option(1.5, "--bend-radius", min=1.0, help="As for export: the elbows' radius in "
                                                                          "pipe diameters."),
    scene_file: Optional[Path] = typer.Option(None, "--scene", help=_SCENE_HELP),
) -> None:
    """Every piece export writes (segments, elbows, tees, hanger rods) against every element of the model, those
    import left out included. Exit 3 if any clash."""
    import datetime
    import json

    from .ifc.clash import find_clashes, write_bcf
    from .layout import load_layout_with_scene

    lay, scene = load_layout_with_scene(layout, str(scene_file) if scene_file else None)
    _check_layout(scene, lay, layout, "clash")
    with _progress(2, "clash: elements") as bar:
        task = bar.add_task("clash", total=None)
        clashes, pieces, elements = find_clashes(scene, lay, str(ifc), tolerance, bend_radius,
                                                 progress=lambda d, t: bar.update(task, completed=d, total=t))
    if bcf is not None:
        when = datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0).isoformat()
        write_bcf(clashes, bcf, ifc.name, when)
    if as_json:
        typer.echo(json.dumps({"layout": str(layout), "model": str(ifc), "tolerance_m": tolerance,
                               "pieces": pieces, "elements": elements,
                               "clashes": [c.as_dict() for c in clashes]}, indent=2))
    elif clashes:
        from rich.console import Console
        from rich.table import Table

        t = Table(title=f"Clashes: {layout} against {ifc.name}")
        for col in ("pipe", "piece", "element", "element GlobalId", "depth (mm)", "at (m, model)"):
            t.add_column(col, justify="right" if col.startswith("depth") else "left")
        for c in clashes:
            t.add_row(c.pipe, c.piece, f"{c.element_class} {c.element_name}".strip(), c.element_guid,
                      f"{c.depth * 1000:.0f}", ", ".join(f"{v:.2f}" for v in c.at))
        Console(width=max(Console().width, 140)).print(t)
    pairs = len({(c.pipe, c.element_guid) for c in clashes})
    wrote = f"; wrote {bcf} ({len(clashes)} topic(s))" if bcf is not None else ""
    _err(f"{pieces} piece(s) against {elements} element(s) of {ifc.name}, tolerance {tolerance * 1000:g} mm: "
         f"{len(clashes)} clash(es)" + (f" ({pairs} pipe-element pair(s))" if clashes else "") + wrote)
    if clashes:
        raise typer.Exit(EXIT_UNROUTED)


report_app = typer.Typer(no_args_is_help=True, help="Regenerate the paper's Table 2 and Figures 2 and 3 from our "
                                                      "files (make reproduce runs these).")
app.add_typer(report_app, name="report")


@report_app.command("table2")
@_guard
def report_table2(
    layouts: List[Path] = typer.Argument(..., help="Layout files (every method and constraint)."),
    out: Path = typer.Option(..., "--out", help="Writes OUT.md and OUT.csv."),
) -> None:
    """Table 2: our means per method and constraint beside the paper's."""
    from .report import table2

    sys.stdout.write(table2([str(p) for p in layouts], out))


@report_app.command("figure2")
@_guard
def report_figure2(
    out: Path = typer.Option(..., "--out", help="The PNG to write."),
    models: Optional[Path] = typer.Option(None, "--models", help="Read the training logs from this folder "
                                          "(default: ./models/ where there, else the shipped ones)."),
) -> None:
    """Figure 2: success and cost against training time, for the observation and the reward ablations."""
    from .report import figure2

    figure2(out, models)
    _err(f"wrote {out}")


@report_app.command("figure3")
@_guard
def report_figure3(
    layouts: Path = typer.Option(..., "--layouts", help="The folder of METHOD__PRESET/ layout folders."),
    out: Path = typer.Option(..., "--out", help="The folder for figure3.png and the per-method pictures."),
) -> None:
    """Figure 3: DRL against A* in a typical room, and one picture per method and constraint."""
    from .report import figure3

    name = figure3(layouts, out)
    _err(f"wrote {out}/figure3.png, one PNG per method and constraint of {name}, and {out}/figure3.html (every "
         f"method's route in the interactive view)")


def run() -> None:
    """Console-script entry point."""
    _state["main"] = True
    app(prog_name="pipetool")
