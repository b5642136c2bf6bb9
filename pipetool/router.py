"""Route every pipe of a scene: in the coordination order, each routed pipe an obstacle for the next; then,
when that order leaves pipes out, negotiation (the exact methods) or repair by rip-up (the learned router),
and rip-up for cost.

A pipe is fixed to structure, not to other pipes, so its installation distances count the scene's supports
only. Each pipe's cost is then a function of its own route, and the layout's total cost does
not depend on the order the routes are listed in.
"""

from __future__ import annotations

import os
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait
from dataclasses import replace
from typing import Callable, Optional, Sequence

import numpy as np

from .errors import ResourceError
from .grid import cell_centre, route_polyline
from .layout import Branch, Layout, Route
from .network import branch_polylines, int_tree_cost, is_tree, reverse_note, tree_metrics
from .objective import Weights, int_route_cost, integer_weights, route_metrics
from .occupancy import Footprint, footprint, meets, routing_order, usable_cells, zone_count
from .problem import KEEP_BYTES, SceneProblems
from .scene import Scene
from .solvers import Solver

#: Rip-up for cost tries at most this many pipes, a deterministic budget (no wall clock).
MAX_RIPUPS = 10
#: ... and skips a pipe whose lone route meets more than this many others: such moves rarely pay.
MAX_BLOCKERS = 3


def _find(prep: SceneProblems, n: int, usable: np.ndarray, weights: Weights, solver: Solver, **kw):
    """Pipe n's route through `usable` (its own grid, restricted), with its drainage rules."""
    base = prep.problem(n)
    problem = base if usable is prep.hard[n] else replace(base, usable=usable)
    return solver.solve(problem, weights, **kw)


#: Peak memory of routing, per grid cell (measured with `ru_maxrss` on 3.6 M-cell rooms: 120 B for one pipe,
#: more for thick pipes' dilations), with some margin: per search running at once (one per thread, see
#: workers), more per search for drainage with a min_slope (its labels), and per distinct footprint (pipes of
#: one footprint share their grids, SceneProblems). A 10-pipe storey of 11.3 M cells, drainage falling, two
#: threads: 3,648 MiB measured (make bench-storey), 5,230 MiB estimated.
BYTES_PER_CELL = 130
BYTES_PER_CELL_SLOPE = 60
BYTES_PER_CELL_PER_FOOTPRINT = 13
BYTES_PER_CELL_THICK = 40
#: A large grid's kept backward searches (problem.KeptSearches), per cell and pipe of a scene of several: 3-5 B
#: measured on the scale scenes' 10 pipes (243 MiB on 8 M cells), at most problem.KEEP_BYTES in all.
BYTES_PER_CELL_KEPT = 8


def memory_needed(scene: Scene, tree: str = "auto") -> int:
    """Bytes route_scene needs at its peak for this scene, estimated before anything is allocated; tree: the
    networks' method (solvers.tree), whose `exact` refuses here, before anything is allocated, a network whose
    tables do not fit."""
    nx, ny, nz = scene.shape
    networks = [p for p in scene.pipes if p.network]
    if networks:  # the tree module (and its kernels' module) only for a scene that has networks
        from .solvers.tree import network_bytes_per_cell
    fps = {footprint(p, scene.cell) for p in scene.pipes}
    searches = max(1, min(workers(), len(scene.pipes)))
    slope = any(p.max_run is not None for p in scene.pipes)
    per_cell = ((BYTES_PER_CELL + (BYTES_PER_CELL_SLOPE if slope else 0)
                 + max((network_bytes_per_cell(len(p.terminals), nx * ny * nz, tree) for p in networks), default=0))
                * searches
                + BYTES_PER_CELL_PER_FOOTPRINT * max(0, len(fps) - 1)
                + (BYTES_PER_CELL_THICK if any(f.k > 1 or f.gap for f in fps) else 0))
    kept = min(KEEP_BYTES, nx * ny * nz * BYTES_PER_CELL_KEPT * len(scene.pipes)) if len(scene.pipes) > 1 else 0
    return nx * ny * nz * per_cell + kept


def available_memory() -> Optional[int]:
    """Bytes this process may still allocate: MemAvailable, or less under a cgroup limit; None if unknown."""
    avail = None
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    avail = int(line.split()[1]) * 1024
    except (OSError, ValueError):
        pass
    for left in _cgroup_room():
        avail = left if avail is None else min(avail, left)
    return avail


def _cgroup_room():
    """Bytes left under each memory limit of this process's cgroups (v2: its own and every ancestor's; v1: the
    memory controller's)."""
    try:
        with open("/proc/self/cgroup") as f:
            lines = f.read().splitlines()
    except OSError:
        return
    for line in lines:
        _, controllers, rel = line.split(":", 2)
        if controllers == "":  # v2
            parts = [p for p in rel.split("/") if p]
            dirs = ["/sys/fs/cgroup/" + "/".join(parts[:i]) for i in range(len(parts), -1, -1)]
            files = [(d.rstrip("/") + "/memory.max", d.rstrip("/") + "/memory.current") for d in dirs]
        elif "memory" in controllers.split(","):  # v1
            d = "/sys/fs/cgroup/memory" + rel
            files = [(d + "/memory.limit_in_bytes", d + "/memory.usage_in_bytes")]
        else:
            continue
        for limit_file, usage_file in files:
            try:
                with open(limit_file) as f:
                    limit = f.read().strip()
                if limit == "max" or int(limit) >= 2**62:
                    continue
                with open(usage_file) as f:
                    yield int(limit) - int(f.read().strip())
            except (OSError, ValueError):
                continue


def check_memory(scene: Scene, where: str, tree: str = "auto") -> None:
    """Refuse, with how much is needed and how much there is, a scene this machine cannot route in memory."""
    need, have = memory_needed(scene, tree), available_memory()
    if have is not None and need > have:
        nx, ny, nz = scene.shape
        raise ResourceError(f"{where}: routing {nx} x {ny} x {nz} = {nx * ny * nz:,} cells of {scene.cell:g} m "
                            f"needs about {need / 2**30:.1f} GiB of memory, and {have / 2**30:.1f} GiB is "
                            f"available; use a coarser cell or a smaller room (an import's --cell or --region)")


#: What route_scene tells a `progress` callback: (phase, pipes done in it, pipes in it, the pipe just done or
#: None, its cost in the metrics' unit or None, its search seconds). Phases: "lone routes", "in order",
#: "negotiation", "rip-up".
Progress = Callable[[str, int, int, Optional[str], Optional[float], float], None]


def route_scene(scene: Scene, solver: Solver, weights: Weights, scene_path: str,
                order: Optional[Sequence[int]] = None, negotiation: bool = True,
                progress: Optional[Progress] = None, keep=None) -> Layout:
    """A layout with one route per pipe, listed in routing order (occupancy.routing_order: drainage, then
    larger diameters, then higher priority, then file order). A pipe that cannot be routed is marked failed
    with the reason; the others are still routed. `solver` (pipetool.solvers.Solver; methods.make_solver) routes
    each pipe; one that is not exact (the learned router) routes in order only.

    With an exact solver and several pipes: each pipe is first routed alone, which bounds its cost from
    below; in order, a pipe whose lone route is still free keeps it. When the order leaves pipes out,
    negotiation reroutes them (`negotiate`). Then rip-up for cost: the pipe furthest above its bound takes its
    lone route and the pipes in its way are rerouted around it, kept when the total cost falls.
    `order` (pipe indices) with negotiation=False gives plain sequential routing, for comparisons.
    `progress` (Progress) is called as each pipe of each phase is done, on this thread.

    `keep` (pipetool.keep.Kept, of route --keep): routes laid already, which stay as they are, listed first;
    every other pipe keeps off them and their hangers' rods as off placed pipes, and a pipe routed again because
    its kept route no longer fitted says so in its note."""
    check_memory(scene, scene_path, _tree_mode(solver))
    prep = SceneProblems(scene, like=keep.problems if keep is not None else None)
    kept = keep.routes if keep is not None else {}
    index = {p.id: n for n, p in enumerate(scene.pipes)}
    if kept:
        from .keep import fixed_cells

        prep.fix(fixed_cells(prep, [(index[i], r) for i, r in kept.items()]))
    seq = routing_order(scene.pipes) if order is None else [int(n) for n in order]
    seq = [n for n in seq if scene.pipes[n].id not in kept]
    coordinate = negotiation and len(seq) > 1  # the learned router too: repair and rip-up need no bound
    spent = {n: 0.0 for n in seq}
    paths: dict[int, Optional[np.ndarray]] = {n: None for n in seq}
    reasons: dict[int, str] = {}
    solo: dict[int, object] = {}
    for n in seq:
        reason = _port_problem(prep, n, [])
        if reason:
            reasons[n] = reason
    tell = _teller(scene, weights, progress)
    if coordinate:
        solo = _solo_routes(prep, [n for n in seq if n not in reasons], weights, solver, tell)
        for n, res in solo.items():
            spent[n] += res.time_s
            if res.cells is None and prep.falls[n]:
                solo[n] = _without_reserve(prep, n, [], solver, weights, spent)
    placed: list[tuple[np.ndarray, Footprint]] = []
    by_order = []
    bounds: dict[int, int] = {n: r.lower_bound for n, r in solo.items() if getattr(r, "lower_bound", None) is not None}
    ahead = _Ahead(prep, solver, weights) if coordinate and solver.exact else None
    laid_by: dict[int, tuple[str, Optional[str]]] = {}
    try:
        _in_order(prep, seq, solver, weights, solo, reasons, by_order, placed, paths, spent, ahead, bounds, laid_by,
                  tell)
    finally:
        if ahead is not None:
            ahead.close()
    iterations = None
    if coordinate and by_order and not solver.exact:
        _repair(prep, seq, by_order, paths, reasons, solo, weights, solver, spent, laid_by, tell)
    elif coordinate and by_order:
        iterations, paths, failed = negotiate(prep, seq, [n for n in seq if n not in reasons or n in by_order],
                                              paths, weights, solver, spent, tell=tell)
        for n in by_order:
            reasons.pop(n, None)
        reasons.update(failed)
    if coordinate:
        _ripup(prep, seq, paths, solo, weights, solver, spent, tell, laid_by)
    falls = _continuous_falls(prep, seq, paths)
    routes = list(kept.values())
    unit = float(integer_weights(weights)[3])  # an integer cost unit, in the metrics' cost
    says_router = getattr(solver, "fallback", None) is not None  # then every route says who laid it
    for n in seq:
        pipe = scene.pipes[n]
        c = paths[n]
        if c is None:
            routes.append(Route(pipe=pipe.id, status="failed", reason=reasons.get(n, "not routed")))
            continue
        lone = solo.get(n) if solver.exact else None  # the learned router's lone route bounds nothing
        by, why = laid_by.get(n, (solver.name, None))
        if is_tree(c):
            routes.append(_network_route(prep, n, c, weights, spent[n], unit, lone, bounds.get(n),
                                         by if says_router else None, why))
            continue
        start, end = prep.face_ports[n]
        c = prep.full_route(n, c)  # with its stubs, where the scene has them
        metrics = route_metrics(c, start, end, prep.d[n], weights, scene.cell, spent[n])
        points, fall = falls.get(n) or (None, None)
        note = "; ".join(t for t in (why, fall, _off_centre(scene, start, end, sloped=points is not None)) if t) or None
        lone_cost = round(lone.cost * unit, 6) if lone is not None and lone.cost is not None else None
        if lone_cost is not None and c is not paths[n] and lone.cells is not None:  # the lone route with its stubs
            lone_cost = route_metrics(prep.full_route(n, lone.cells), start, end, prep.d[n], weights, scene.cell,
                                      0.0).cost
        routes.append(Route(pipe=pipe.id, status="routed", cells=c, metrics=metrics,
                            points=tuple(points or route_polyline(c, start, end, scene.cell, scene.room)),
                            note=note, router=by if says_router else None, lone_cost=lone_cost))
    from .hangers import layout_hangers
    from .scene import pipe_sha256

    again = keep.again if keep is not None else {}
    for k in range(len(kept), len(routes)):
        r = routes[k]
        note = "; ".join(t for t in (again.get(r.pipe), r.note) if t) or None
        routes[k] = replace(r, pipe_sha256=pipe_sha256(scene.pipes[index[r.pipe]]), note=note)
    return Layout(scene=scene_path, scene_sha256=scene.sha256 or "", method=solver.name, weights=weights,
                  routes=tuple(layout_hangers(scene, routes, keep=set(kept))), iterations=iterations,
                  supports=scene.supports)


#: A face port further than this off its cell's centre line (metres) is told of (_off_centre); less is a model's
#: unit conversion (an imported storey's ports are micrometres off), which no fitter sees.
OFF_CENTRE_M = 0.001


def _off_centre(scene: Scene, start, end, sloped: bool = False) -> Optional[str]:
    """What to say of a face port off its cell's centre line (on the face, across the heading): the pipe then
    runs at a slant from the port to its cell's centre, a piece no straight fitting makes. A sloped drain
    (fall.py) takes a port's height into its fall, so only its offset across in plan counts."""
    said = []
    for name, port in (("start", start), ("end", end)):
        if port.face is None or port.xyz is None:
            continue
        centre = cell_centre(port.ijk, scene.cell)
        off = [f"{port.xyz[a] - centre[a]:+.3g} m in {'xyz'[a]}" for a in range(3)
               if a != port.face[0] and not (sloped and a == 2) and abs(port.xyz[a] - centre[a]) > OFF_CENTRE_M]
        if off:
            said.append(f"its {name} is off its cell's centre line ({', '.join(off)}), so the pipe joins its cell at "
                        f"a slant; a port on a cell's centre line leaves the face square")
    return "; ".join(said) or None


def _tree_mode(solver) -> str:
    """The networks' method of a solver (an exact one's, or the learned router's --fallback's)."""
    return getattr(solver, "tree", None) or getattr(getattr(solver, "fallback", None), "tree", None) or "auto"


def _teller(scene: Scene, weights: Weights, progress: Optional[Progress]):
    """tell(phase, done, total, n, result): progress's call for pipe n (or None) with its result's cost in the
    metrics' unit; a no-op without progress."""
    if progress is None:
        return lambda *a: None
    unit = float(integer_weights(weights)[3])

    def tell(phase: str, done: int, total: int, n: Optional[int] = None, res=None) -> None:
        cost = getattr(res, "cost", None)
        progress(phase, done, total, None if n is None else scene.pipes[n].id,
                 None if cost is None else round(cost * unit, 6), float(getattr(res, "time_s", 0.0) or 0.0))
    return tell


def _network_route(prep: SceneProblems, n: int, cells, weights: Weights, spent: float, unit: float, lone,
                   bound: Optional[int], router: Optional[str] = None, why: Optional[str] = None) -> Route:
    """A network's route: its branches with their bend points, metrics with tees, and its lower bound;
    router and why: who laid it, where the layout says so (drl --fallback)."""
    scene, ports = prep.scene, prep.ports[n]
    pipe = scene.pipes[n]
    root, terms = ports[0], ports[1:]
    metrics = tree_metrics(cells.branches, root, terms, prep.d[n], weights, scene.cell, spent)
    polys = branch_polylines(cells.branches, root, terms, scene.cell, scene.room)
    branches = tuple(Branch(to, c, tuple(pts)) for (to, c), pts in zip(cells.branches, polys))
    return Route(pipe=pipe.id, status="routed", cells=cells, metrics=metrics, branches=branches,
                 note="; ".join(t for t in (why, reverse_note(pipe.system)) if t) or None, router=router,
                 lone_cost=(round(lone.cost * unit, 6) if lone is not None and lone.cost is not None else None),
                 lower_bound=round(bound * unit, 6) if bound is not None else None)


#: At most this many searches at once: each holds arrays of about 60 bytes per state (memory_needed).
MAX_THREADS = 4


def workers() -> int:
    """Threads for searches that do not depend on each other: the cores this process may use, at most
    MAX_THREADS."""
    try:
        cores = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        cores = os.cpu_count() or 1
    return max(1, min(cores, MAX_THREADS))


def _solo_routes(prep: SceneProblems, todo: Sequence[int], weights: Weights, solver: Solver,
                 tell=lambda *a: None) -> dict:
    """Each pipe's route alone (its lower bound; without the routes --keep keeps, SceneProblems.fix, so that it
    is the cheap search on the pipe's lone grid that its later searches resume), on `workers()` threads: the
    search kernels release the GIL,
    and each problem is built here, just before its search, so that only as many pipes' arrays are alive
    as there are searches running. The results do not depend on the threads."""
    out: dict[int, object] = {}
    threads = min(workers(), len(todo))
    if threads <= 1:
        for n in todo:
            out[n] = solver.solve(prep.problem(n, open=True), weights)
            tell("lone routes", len(out), len(todo), n, out[n])
        return out
    with ThreadPoolExecutor(threads) as pool:
        running: dict = {}
        for n in todo:
            if len(running) >= threads:
                done, _ = wait(running, return_when=FIRST_COMPLETED)
                for f in done:
                    m = running.pop(f)
                    out[m] = f.result()
                    tell("lone routes", len(out), len(todo), m, out[m])
            running[pool.submit(solver.solve, prep.problem(n, open=True), weights)] = n
        for f in list(running):
            m = running[f]
            out[m] = f.result()
            tell("lone routes", len(out), len(todo), m, out[m])
    return out


#: Why a falling pipe is routed without the cell kept under it (SceneProblems.drop_reserve).
NO_RESERVE = "no route keeps the cell under it free for a continuous fall"


def _without_reserve(prep: SceneProblems, n: int, placed, solver: Solver, weights: Weights, spent):
    """Falling pipe n's route where none keeps the cell under it free: searched again without (stepped)."""
    prep.drop_reserve(n, NO_RESERVE + (f" with the {len(placed)} pipe(s) routed before it" if placed else ""))
    res = solver.solve(prep.problem(n, placed), weights)
    spent[n] += res.time_s
    return res


def _in_order(prep: SceneProblems, seq, solver: Solver, weights: Weights, solo, reasons, by_order, placed, paths,
              spent, ahead, bounds: dict, laid_by: dict, tell=lambda *a: None) -> None:
    """The routes in order, in place: each pipe on the grid of those placed before it (its lone route where
    that is still free). laid_by[n]: (method, why) where another method than the solver's laid pipe n."""
    for i, n in enumerate(seq):
        if n in reasons:
            continue
        problem = prep.problem(n, placed)
        reason = _port_problem(prep, n, placed, problem.usable)
        if reason:
            reasons[n] = reason
            by_order += [n] if "before it" in reason else []
            continue
        lone = solo.get(n)
        if lone is not None and (lone.cells is None or problem.usable[tuple(lone.cells.T)].all()):
            res = lone  # unreachable even alone, or its lone route is still free: optimal either way
        elif problem.terminals:  # a network: searched on its own (the search ahead is for pipes)
            res = solver.solve(problem, weights)
            spent[n] += res.time_s
            if res.lower_bound is not None and n not in bounds:
                bounds[n] = res.lower_bound
        else:
            res, early = ahead.take(n, placed) if ahead is not None else (None, 0.0)
            spent[n] += early
            if res is None:
                if ahead is not None:  # while this search runs, the next pipe's, without this one
                    ahead.start(next((m for m in seq[i + 1:] if m not in reasons), None), placed, solo)
                res = solver.solve(problem, weights)
                spent[n] += res.time_s
        if res.cells is None and prep.falls[n] and not res.reason:
            res = _without_reserve(prep, n, placed, solver, weights, spent)
        if res.cells is None and res.reason:
            reasons[n] = res.reason  # the solver knows why (the learned router: trapped, or its step limit)
            if not solver.exact and placed and lone is not None and lone.cells is not None:
                by_order.append(n)  # it reached its end alone: the pipes before it are in its way
                reasons[n] += (f" among the {len(placed)} pipe(s) routed before it (alone it reaches its end; "
                               f"repair by rip-up found no way)")
            continue
        if res.cells is None:
            reason = _no_route(prep, n)
            kept = " and the routes kept (--keep)" if prep.fixed else ""
            if not placed and kept:  # only the kept routes are in its way, if any: they stay, negotiation cannot help
                if lone is None or lone.cells is not None:
                    reason += " with the routes kept (--keep) as obstacles"
            elif (lone.cells is not None) if lone is not None else bool(placed):
                reason += f" with the {len(placed)} pipe(s) routed before it{kept} as obstacles"
                by_order.append(n)
            reasons[n] = reason + _drainage_terms(prep.scene.pipes[n])
            continue
        paths[n] = res.cells
        placed.append((prep.held(n, res.cells), prep.fps[n]))
        if getattr(res, "router", None):
            laid_by[n] = (res.router, res.note)
        tell("in order", i + 1, len(seq), n, res)


class _Ahead:
    """Routing in order, one pipe ahead: while pipe n is searched, the next pipe m whose lone route the pipes
    placed so far block is searched too, on the grid without n (on a second thread where there is one). At
    m's turn that route is taken if it meets none of the pipes placed since: it is then optimal on the
    grid with them as well, which only removes cells it does not use (and "unreachable" stays so); else m
    is searched again. Whether it is taken does not depend on the threads, so neither do the routes."""

    def __init__(self, prep: SceneProblems, solver: Solver, weights: Weights):
        self.prep, self.solver, self.weights = prep, solver, weights
        self.pool = ThreadPoolExecutor(1) if workers() > 1 else None
        self.pending: dict[int, tuple[object, int]] = {}

    def start(self, m: Optional[int], placed, solo) -> None:
        if m is None or m in self.pending:
            return
        problem = self.prep.problem(m, placed)
        if problem.terminals or _port_problem(self.prep, m, placed, problem.usable):
            return
        lone = solo.get(m)
        if lone is not None and (lone.cells is None or problem.usable[tuple(lone.cells.T)].all()):
            return  # its lone route is free so far: nothing to search ahead
        if self.pool is not None:
            self.pending[m] = (self.pool.submit(self.solver.solve, problem, self.weights), len(placed))
        else:
            self.pending[m] = (self.solver.solve(problem, self.weights), len(placed))

    def take(self, m: int, placed) -> tuple[Optional[object], float]:
        """(m's route searched ahead if it still holds with everything placed since, else None; the time
        that search took, spent on m either way)."""
        if m not in self.pending:
            return None, 0.0
        res, k = self.pending.pop(m)
        res = res.result() if hasattr(res, "result") else res
        fp = self.prep.fps[m]
        if res.cells is not None and any(meets(self.prep.held(m, res.cells), fp, c, f) for c, f in placed[k:]):
            return None, res.time_s
        return res, res.time_s

    def close(self) -> None:
        if self.pool is not None:
            self.pool.shutdown(wait=True)


def _continuous_falls(prep: SceneProblems, seq, paths: dict) -> dict[int, tuple[Optional[list], str]]:
    """Each falling drainage pipe's sloped centreline (fall.fall_profile) and the note that says what it is,
    by pipe index; (None, why) where none fits, the route then staying stepped.

    In routing order, each is sloped among the other pipes as laid (with the cells kept under falling pipes)
    and the cells the centrelines sloped before it pass between, which it then joins. An exact route that kept
    the cell under it (SceneProblems.falls) and its ends' run limits (problem.fall_ends) always has one; a
    route without (SceneProblems.drop_reserve, or one the learned router laid) may not."""
    from .fall import fall_profile, gradients

    todo = [n for n in seq if paths[n] is not None and not is_tree(paths[n]) and prep.max_run[n] is not None]
    out: dict[int, tuple[Optional[list], str]] = {}
    fallen: list = []
    for n in todo:
        placed = [(prep.held(o, paths[o]), prep.fps[o]) for o in paths if o != n and paths[o] is not None]
        start, end = prep.ports[n]
        line = route_polyline(paths[n], start, end, prep.scene.cell, prep.scene.room)
        pts, why, held = fall_profile(paths[n], prep.problem(n, placed + fallen, plain=True).usable,
                                      prep.scene.cell, prep.scene.pipes[n].min_slope, line[0], line[-1])
        slope = f"min_slope {prep.scene.pipes[n].min_slope:g}"
        if pts is None:
            first = f"{prep.stepped[n]}; " if n in prep.stepped else ""
            out[n] = (None, f"{slope}: stepped, not sloped ({first}{why})")
            continue
        fallen.append((held, prep.fps[n]))
        gentlest = min(g for g in gradients(pts) if g is not None)
        out[n] = (pts, f"{slope}: a continuous fall, at least {gentlest * 100:.2f} % everywhere")
    return out


def _drainage_terms(pipe) -> str:
    if pipe.max_run is not None:
        return (f" without rising and falling a cell at least every {pipe.max_run} cells of run (drainage, "
                f"min_slope {pipe.min_slope:g})")
    return " without rising (drainage)" if pipe.system == "drainage" else ""


def _no_route(prep: SceneProblems, n: int) -> str:
    ports = prep.ports[n]
    if prep.scene.pipes[n].network:
        return (f"no tree from its {'outlet' if prep.no_up[n] else 'source'} cell {list(ports[0].ijk)} to its "
                f"{len(ports) - 1} terminals through free cells")
    ports = prep.face_ports[n]
    return (f"no route from start cell {list(ports[0].ijk)} to end cell {list(ports[1].ijk)} through free cells"
            + _what_blocks(prep, n))


def _what_blocks(prep: SceneProblems, n: int) -> str:
    """Why pipe n has no way through its own grid (no other pipe in it), for its failure's reason: where a thin
    pipe would pass, its body and clearance, the narrowest place it cannot pass and the obstacles either side;
    where none would, the port that is walled in. "" when its own cells do join its ports (the rules of its
    route stop it: drainage)."""
    from scipy import ndimage

    scene, pipe = prep.scene, prep.scene.pipes[n]
    s, e = (p.ijk for p in prep.face_ports[n])
    own, _ = ndimage.label(prep.hard[n])
    if own[s] and own[s] == own[e]:
        return ""
    free = ~np.asarray(prep.static)
    free[s] = free[e] = True
    thin, _ = ndimage.label(free)
    if thin[s] != thin[e]:
        which, at, other = min((("start", s, "end"), ("end", e, "start")),
                               key=lambda t: np.count_nonzero(thin == thin[t[1]]))
        cells = int(np.count_nonzero(thin == thin[at]))
        return (f": its {which} is walled in (the {cells} free cells around it lead to no way to its {other}; "
                f"{_near(scene, at)})")
    # The body's reach from the port that reaches less; where it stops nearest the other port, a thin pipe goes on.
    reach_s = np.count_nonzero(own == own[s]) if own[s] else 0
    reach_e = np.count_nonzero(own == own[e]) if own[e] else 0
    here, there = (s, e) if reach_s <= reach_e else (e, s)
    region = own == own[here] if own[here] else np.zeros_like(free)
    region[here] = True
    edge = ndimage.binary_dilation(region) & ~region & free  # where the body stops and a thin pipe goes on
    cand = np.argwhere(edge)
    at = tuple(int(v) for v in cand[np.argmin(np.abs(cand - np.array(there)).sum(axis=1))])
    # The narrowest free cell within the body's reach of there: the gap it does not pass.
    k = prep.fps[n].k + 2 * prep.fps[n].gap + 2
    box = [range(max(0, c - k), min(free.shape[a], c + k + 1)) for a, c in enumerate(at)]
    near = [(i, j, q) for i in box[0] for j in box[1] for q in box[2] if free[i, j, q] and thin[i, j, q] == thin[s]]
    runs = {c: min(_free_run(free, c, axis) for axis in range(3)) for c in near}
    at = min(runs, key=lambda c: (runs[c], sum(abs(a - b) for a, b in zip(c, there)), c))
    width = runs[at] * scene.cell
    xyz = ", ".join(f"{(c + 0.5) * scene.cell:.2f}" for c in at)
    fp = prep.fps[n]
    cells = fp.k + 2 * fp.gap
    finer = ""
    for div in (2, 4):  # a finer cell whose body (on the cells its section reaches) fits the free width seen here
        f2 = footprint(pipe, scene.cell / div)
        if (f2.k + 2 * f2.gap) * scene.cell / div <= width + 1e-9:
            finer = (f"; at a cell of {scene.cell / div:g} m it takes {(f2.k + 2 * f2.gap) * scene.cell / div:.2f} "
                     f"m, so the finer grid may let it pass")
            break
    return (f": a {pipe.diameter:g} m pipe with {pipe.clearance:g} m clearance takes {cells} cells across "
            f"({cells * scene.cell:.2f} m: its body, on the cells its section reaches, and its clearance), and the "
            f"way narrows to {runs[at]} cell{'s' if runs[at] > 1 else ''} ({width:.2f} m) at ({xyz}) m, cell "
            f"{list(at)} ({_near(scene, at)}){finer}")


def _free_run(free: np.ndarray, at: tuple, axis: int) -> int:
    """Free cells through `at` along `axis`, in one straight run."""
    line = np.moveaxis(free, axis, 0)[(slice(None),) + tuple(at[a] for a in range(3) if a != axis)]
    lo = hi = at[axis]
    while lo > 0 and line[lo - 1]:
        lo -= 1
    while hi + 1 < len(line) and line[hi + 1]:
        hi += 1
    return hi - lo + 1


def _near(scene, at: tuple) -> str:
    """The obstacles nearest a cell: `between obstacles[3] (wall) and obstacles[5] (column)`."""
    p = (np.asarray(at, dtype=np.float64) + 0.5) * scene.cell
    if not scene.obstacles:
        return "no obstacle near: the room's faces"
    d = [float(np.linalg.norm(np.maximum(np.maximum(np.asarray(o.min) - p, p - np.asarray(o.max)), 0.0)))
         for o in scene.obstacles]
    names = [f"obstacles[{i}] ({scene.obstacles[i].extra.get('name') or scene.obstacles[i].kind})"
             for i in sorted(range(len(d)), key=lambda i: (d[i], i))[:2]]
    return ("between " + " and ".join(names)) if len(names) == 2 else f"beside {names[0]}"


def _port_problem(prep: SceneProblems, n: int, placed, usable: Optional[np.ndarray] = None) -> Optional[str]:
    """Why pipe n cannot even start: drainage whose end is higher, or no room for its body at a port."""
    pipe, ports = prep.scene.pipes[n], prep.ports[n]
    usable = prep.hard[n] if usable is None else usable
    if pipe.network:
        root = ports[0]
        for i, t in enumerate(ports[1:]):
            if prep.no_up[n] and t.ijk[2] < root.ijk[2]:
                return (f"drainage cannot rise: its outlet cell {list(root.ijk)} is above its starts[{i}] cell "
                        f"{list(t.ijk)}")
        named = [("start" if not prep.no_up[n] else "end", root)] + [
            (f"{'starts' if prep.no_up[n] else 'ends'}[{i}]", t) for i, t in enumerate(ports[1:])]
    else:
        start, end = ports
        if prep.no_up[n] and end.ijk[2] > start.ijk[2]:
            return f"drainage cannot rise: its end cell {list(end.ijk)} is above its start cell {list(start.ijk)}"
        named = [("start", start), ("end", end)]
    for at, port in named:
        if not usable[port.ijk]:
            by = (" next to the pipes routed before it" if placed and prep.hard[n][port.ijk] else
                  " next to the routes kept (--keep)" if prep.fixed and prep.open[n][port.ijk] else "")
            return f"no room for a {pipe.diameter:g} m pipe with {pipe.clearance:g} m clearance at its {at} port{by}"
    return None


def _int_cost(prep: SceneProblems, n: int, cells: np.ndarray, weights: Weights) -> int:
    ports = prep.ports[n]
    if is_tree(cells):
        return int_tree_cost(weights, cells.branches, ports[0], ports[1:], prep.d[n])
    return int_route_cost(weights, cells, ports[0], ports[1], prep.d[n])


def _ripup(prep: SceneProblems, seq, paths, solo, weights: Weights, solver: Solver, spent,
           tell=lambda *a: None, laid_by: Optional[dict] = None) -> None:
    """Rip-up for cost, in place. A pipe above its lone-route bound takes its lone route, and the pipes it would
    meet are rerouted in routing order around everything else; the change is kept when the total cost falls.
    Pipes are tried by excess over their bound, largest first, in rounds until a round changes nothing, at
    most MAX_RIPUPS tries in all, skipping those whose lone route meets more than MAX_BLOCKERS pipes.
    laid_by (route_scene's): who laid each route changed, where that is not the solver (its --fallback)."""
    laid_by = {} if laid_by is None else laid_by
    cost = {n: _int_cost(prep, n, paths[n], weights) for n in seq if paths[n] is not None}
    tries, tried = 0, set()
    while tries < MAX_RIPUPS:
        excess = {n: cost[n] - solo[n].cost for n in cost if n in solo and solo[n].cells is not None}
        todo = sorted((n for n in excess if excess[n] > 0 and (n, excess[n]) not in tried),
                      key=lambda n: (-excess[n], seq.index(n)))
        changed = False
        for q in todo:
            if tries >= MAX_RIPUPS:
                break
            tried.add((q, cost[q] - solo[q].cost))
            target = solo[q].cells
            if not prep.hard[q][tuple(np.asarray(target).T)].all():
                continue  # its lone route meets a kept route (route --keep), which stays
            blockers = [m for m in seq if m != q and paths[m] is not None and
                        meets(prep.held(q, target), prep.fps[q], prep.held(m, paths[m]), prep.fps[m])]
            if len(blockers) > MAX_BLOCKERS:
                continue
            tries += 1
            tell("rip-up", tries, MAX_RIPUPS, q, None)
            trial, tcost = dict(paths), dict(cost)
            trial[q], tcost[q] = target, solo[q].cost
            found = {q: solo[q]}
            for m in blockers:
                # Only a route that keeps the total below the current one is worth finding; the blockers not
                # rerouted yet cost at least their lone routes.
                later = blockers[blockers.index(m) + 1:]
                room = (sum(cost.values()) - 1 - sum(v for o, v in tcost.items() if o != m and o not in later)
                        - sum(solo[o].cost if o in solo and solo[o].cells is not None else 0 for o in later))
                if m in solo and solo[m].cells is not None and room < solo[m].cost:
                    break
                res = _among(prep, seq, trial, m, weights, solver, spent, limit=room)
                if res is None or res.cells is None:
                    break
                trial[m], tcost[m], found[m] = res.cells, res.cost, res
            else:
                if sum(tcost.values()) < sum(cost.values()):
                    paths.update(trial)
                    _laid(laid_by, found)
                    cost = tcost
                    changed = True
                    break  # the excesses have changed: sort again
        if not changed:
            return


#: Repair (the learned router) tries at most this many rip-ups, a deterministic budget.
MAX_REPAIRS = 20


def _repair(prep: SceneProblems, seq, pending, paths, reasons, solo, weights: Weights, solver: Solver, spent,
            laid_by: dict, tell=lambda *a: None) -> None:
    """Repair by rip-up, in place, for a solver that is not exact (the learned router: it sees no soft costs,
    so negotiation cannot guide it). Each pending pipe (one that reached its end alone but not among the pipes
    before it), in routing order: routed among the pipes as they are now, if it can be; else it takes its lone
    route, the pipes that route meets are lifted and routed again in order around everything else, and the
    change is kept when every one of them finds a route, so the pipes laid only grow. At most MAX_REPAIRS
    rip-ups, skipping a pipe whose lone route meets more than MAX_BLOCKERS pipes. Every route stays the
    solver's own."""
    tries = 0
    for q in [n for n in seq if n in pending]:
        res = _among(prep, seq, paths, q, weights, solver, spent)
        if res is not None and res.cells is not None:
            paths[q] = res.cells
            reasons.pop(q, None)
            _laid(laid_by, {q: res})
            tell("repair", tries, MAX_REPAIRS, q, res)
            continue
        target = solo[q].cells
        if tries >= MAX_REPAIRS or not prep.hard[q][tuple(np.asarray(target).T)].all():
            continue  # out of budget, or its lone route meets a kept route (route --keep), which stays
        blockers = [m for m in seq if m != q and paths[m] is not None and
                    meets(prep.held(q, target), prep.fps[q], prep.held(m, paths[m]), prep.fps[m])]
        if not blockers or len(blockers) > MAX_BLOCKERS:
            continue
        tries += 1
        trial = dict(paths)
        trial[q] = target
        for m in blockers:
            trial[m] = None
        found: dict[int, object] = {}
        for m in blockers:
            res = _among(prep, seq, trial, m, weights, solver, spent)
            if res is None or res.cells is None:
                break
            trial[m], found[m] = res.cells, res
        else:
            paths.update(trial)
            reasons.pop(q, None)
            _laid(laid_by, {q: solo[q], **found})
        tell("repair", tries, MAX_REPAIRS, q, None)


def _among(prep: SceneProblems, seq, paths, m: int, weights: Weights, solver: Solver, spent, **kw):
    """Pipe m's route among the other pipes of `paths` as they are (rip-up and repair), its time added to
    spent; None when another pipe's clearance covers one of its ports (the search never tests its own)."""
    placed = [(prep.held(o, paths[o]), prep.fps[o]) for o in seq if o != m and paths[o] is not None]
    usable = usable_cells(prep.blocked(m, placed), prep.ports, m)
    if not all(usable[port.ijk] for port in prep.ports[m]):
        return None
    res = _find(prep, m, usable, weights, solver, **kw)
    spent[m] += res.time_s
    return res


def _laid(laid_by: dict, results: dict) -> None:
    """Record who laid each new route (results: pipe -> RouteResult): the solver, or the one its result names."""
    for m, res in results.items():
        laid_by.pop(m, None)
        if getattr(res, "router", None):
            laid_by[m] = (res.router, res.note)


def negotiate(prep: SceneProblems, seq, pending, paths, weights: Weights, solver: Solver, spent,
              max_iterations: int = 40, tell=lambda *a: None) -> tuple[int, dict, dict[int, str]]:
    """Negotiated rip-up and reroute, after PathFinder. Starting from the routes laid in order, the pending
    pipes that are unrouted or in conflict are routed again with the others as soft obstacles, whose cost
    grows with each iteration (present congestion) and with the history of each contested cell, until no two
    pipes conflict. Returns (iterations, clash-free paths, reasons for the pipes left out): pipes still in
    conflict are failed, naming the pipes they clash with."""
    scene, shape = prep.scene, prep.static.shape
    wl, _, _, _ = integer_weights(weights)
    order = [n for n in seq if n in pending]
    paths = {n: (paths[n] if n in order else None) for n in seq}
    history = np.zeros(shape, dtype=np.float64)
    present = 0.5
    iterations, conflicts = 0, {}
    for iterations in range(1, max_iterations + 1):
        redo = [n for n in order if paths[n] is None or n in conflicts]
        for k, n in enumerate(redo):
            occ = zone_count([(prep.held(m, paths[m]), prep.fps[m]) for m in order if m != n and paths[m] is not None],
                             prep.fps[n], shape)
            if prep.falls[n]:  # the cell under each of its cells is its too
                occ = occ.copy()
                occ[:, :, 1:] += occ[:, :, :-1].copy()
            # (capped: the costs stay exact integers however long the negotiation runs)
            extra = np.minimum(np.rint(wl * (20 * present * occ + 5 * history)), MAX_CONGESTION).astype(np.int64)
            res = _find(prep, n, prep.hard[n], weights, solver, extra=extra)
            spent[n] += res.time_s
            paths[n] = res.cells
            tell(f"negotiation {iterations}", k + 1, len(redo), n, res)
        conflicts = _conflicts(prep, order, paths)
        if not conflicts:
            break
        for n, others in conflicts.items():
            c = paths[n]
            c = prep.held(n, c)
            over = zone_count([(prep.held(m, paths[m]), prep.fps[m]) for m in others], prep.fps[n], shape) > 0
            hit = over[c[:, 0], c[:, 1], c[:, 2]]
            history[c[hit, 0], c[hit, 1], c[hit, 2]] += 1.0
        present *= 1.6
    # Keep a clash-free set in routing order; what still conflicts is failed, naming its rivals.
    kept: dict[int, Optional[np.ndarray]] = {n: None for n in seq}
    failed: dict[int, str] = {}
    placed = []
    for n in order:
        c = paths[n]
        usable = usable_cells(prep.blocked(n, placed), prep.ports, n)  # `placed` grows: stamped incrementally
        if c is None or not usable[tuple(c.T)].all():
            rivals = sorted(scene.pipes[m].id for m in conflicts.get(n, ())) or ["the pipes routed before it"]
            failed[n] = (f"could not be placed without clashing with {', '.join(rivals)} after {iterations} "
                         f"negotiation iteration(s)" if c is not None else _no_route(prep, n))
            continue
        kept[n] = c
        placed.append((prep.held(n, c), prep.fps[n]))
    return iterations, kept, failed


#: The most a cell's congestion may add to the cost of entering it, in integer cost units.
MAX_CONGESTION = 1 << 24


def _conflicts(prep: SceneProblems, order, paths) -> dict[int, set[int]]:
    """For each pipe, the pipes it clashes with or comes within clearance of (a falling pipe with the cells
    under its route)."""
    out: dict[int, set[int]] = {}
    fps = prep.fps
    for i, n in enumerate(order):
        for m in order[i + 1:]:
            if (paths[n] is not None and paths[m] is not None
                    and meets(prep.held(m, paths[m]), fps[m], prep.held(n, paths[n]), fps[n])):
                out.setdefault(n, set()).add(m)
                out.setdefault(m, set()).add(n)
    return out
