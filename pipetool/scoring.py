"""Re-validate layouts against their scenes, recompute every metric, and aggregate in the shape of Table 2."""

from __future__ import annotations

import statistics
from dataclasses import dataclass, replace
from typing import Optional

import numpy as np

from .fileio import excerpt
from .hangers import hanger_problems
from .layout import Layout, layout_scene, load_layout
from .methods import METHOD_NAMES
from .objective import PRESETS, Metrics, level_runs, move_headings, route_metrics, route_problems
from .occupancy import footprint
from .problem import SceneProblems
from .scene import Scene

_METRIC_TOL = 1e-6


@dataclass(frozen=True)
class RouteScore:
    layout: str
    scene: str
    method: str
    constraint: str
    pipe: str
    status: str
    """routed, failed (the router gave up), or invalid (the file claims a route that is not valid)."""
    metrics: Optional[Metrics]
    problems: tuple[str, ...] = ()
    min_gradient: Optional[float] = None
    """A drainage pipe's smallest fall per unit of run over its pieces (its points; vertical ones left out): 0
    where a level piece remains; None for other systems."""
    system: Optional[str] = None
    """The pipe's system and diameter in metres (None for a route of no pipe of the scene)."""
    diameter: Optional[float] = None


def _pipe_kind(scene: Scene, n: Optional[int]) -> dict:
    """RouteScore's system and diameter for pipe n of the scene (none for a route of no pipe of it)."""
    return {} if n is None else {"system": scene.pipes[n].system, "diameter": scene.pipes[n].diameter}


def score_layout(layout_path: str, scene_path: Optional[str] = None) -> list[RouteScore]:
    layout = load_layout(layout_path)
    return score_routes(layout_scene(layout, layout_path, scene_path), layout, layout_path)


def score_routes(scene: Scene, layout: Layout, layout_path: str = "<layout>",
                 problems_of: Optional[SceneProblems] = None) -> list[RouteScore]:
    """Score a layout's routes on its scene; `problems_of`, the scene's SceneProblems where already built (a
    Ray worker gets it from the object store, its grids and fields shared read-only by every layout of that
    scene)."""
    ids = [p.id for p in scene.pipes]
    problems_of = problems_of or SceneProblems(scene, reserve=False)
    index = {p.id: n for n, p in enumerate(scene.pipes)}
    ports_by_id = {p.id: problems_of.face_ports[n] for n, p in enumerate(scene.pipes)}
    order = [r.pipe for r in layout.routes if r.pipe in ports_by_id]
    constraint = layout.weights.preset or ",".join(f"{k}={v:g}" for k, v in layout.weights.as_dict().items())
    out = []
    expected = _expected_hangers(scene, layout)
    for n, r in enumerate(layout.routes):
        base = dict(layout=layout_path, scene=scene.name, method=layout.method, constraint=constraint, pipe=r.pipe,
                    **_pipe_kind(scene, index.get(r.pipe)))
        if r.pipe not in ports_by_id:
            out.append(RouteScore(**base, status="invalid", metrics=None,
                                  problems=(f"routes[{n}].pipe: {excerpt(r.pipe)} is not a pipe of the scene",)))
            continue
        if not r.routed:
            out.append(RouteScore(**base, status="failed", metrics=None, problems=(r.reason or "failed",)))
            continue
        # The pipe's problem as the router saw it: the routes listed before it placed.
        problem = problems_of.problem(index[r.pipe], _placed_before(scene, layout, n, index), search=False)
        start, end = problem.start, problem.end
        pipe = next(p for p in scene.pipes if p.id == r.pipe)
        if pipe.network or r.network:
            got = _score_network(base, n, r, pipe, problem, layout, scene)
            hangers = hanger_problems(n, r, expected.get(r.pipe, ()))
            if hangers:
                got = replace(got, status="invalid", problems=tuple(got.problems) + tuple(hangers))
            out.append(got)
            continue
        problems = [f"routes[{n}].{p}" for p in route_problems(r.cells, start, end, problem.usable)]
        if pipe.system == "drainage" and not problems:
            rises = np.flatnonzero(move_headings(r.cells) == 4)
            if len(rises):
                problems.append(f"routes[{n}].cells[{rises[0] + 1}]: drainage rises (moves up along +z)")
            elif pipe.max_run is not None and max(level_runs(r.cells)) > pipe.max_run:
                problems.append(f"routes[{n}].cells: drainage runs {max(level_runs(r.cells))} cells level, more "
                                f"than the {pipe.max_run} its min_slope {pipe.min_slope:g} allows between falls")
        if not problems:
            falls = None
            if pipe.max_run is not None:  # its fall among every other pipe as laid
                others = [(c, f) for k, (c, f) in enumerate(_placed_before(scene, layout, len(layout.routes), index))
                          if k != _routed_index(layout, n, index)]
                falls = problems_of.problem(index[r.pipe], others, search=False).usable
            problems = [f"routes[{n}].{p}" for p in points_problems(r.points, r.cells, start, end, scene, falls,
                                                                    pipe.min_slope if falls is not None else None)]
        if problems:
            out.append(RouteScore(**base, status="invalid", metrics=None, problems=tuple(problems)))
            continue
        m = route_metrics(r.cells, start, end, problem.d, layout.weights, scene.cell, r.metrics.time_s if r.metrics else 0.0)
        if r.metrics is not None:
            for key, v in m.as_dict().items():
                if abs(getattr(r.metrics, key) - v) > _METRIC_TOL * max(1.0, abs(v)):
                    problems.append(f"routes[{n}].metrics.{key}: the file says {getattr(r.metrics, key)}, "
                                    f"recomputed {v}")
        problems += hanger_problems(n, r, expected.get(r.pipe, ()))
        out.append(RouteScore(**base, status="invalid" if problems else "routed", metrics=m,
                              problems=tuple(problems), min_gradient=_min_gradient(pipe, r.points)))
    _pair_problems(scene, layout, out)
    for i in ids:
        if i not in order:
            out.append(RouteScore(layout=layout_path, scene=scene.name, method=layout.method, constraint=constraint,
                                  pipe=i, status="invalid", metrics=None, **_pipe_kind(scene, index[i]),
                                  problems=(f"routes: no route for pipe {excerpt(i)}",)))
    return out


#: Metres: a route's points may differ from the ones recomputed by this much (they are written to the micrometre).
from .fall import POINT_TOL as _POINT_TOL  # noqa: E402  (one tolerance for the router and the scorer)


def _as_points(points) -> np.ndarray:
    return np.asarray(points, dtype=np.float64).reshape(-1, 3)


def points_problems(points, cells, start, end, scene: Scene, usable: Optional[np.ndarray] = None,
                    min_slope: Optional[float] = None) -> list[str]:
    """What is wrong with a route's bend points, which every output draws and exports, against its cells, which
    score checks. They are the grid polyline itself (grid.route_polyline: cell centres at the bends, each end on
    its port's own point), or for a drain with a min_slope (`min_slope`, and `usable`: the cells its centreline
    may take with every other pipe of the layout laid) a continuous fall as fall.fall_profile lays one: from
    port to port over the plan of the route's cell columns, every piece falling at least min_slope (a vertical
    one never rising), and between its columns' first and last centres every cell bracketing its height
    usable."""
    from .grid import route_polyline

    pts = _as_points(points)
    if len(pts) < 2:
        return [f"points: {len(pts)} point(s); a routed pipe's polyline needs its two ends at least"]
    want = _as_points(route_polyline(np.asarray(cells, dtype=np.int64).reshape(-1, 3), start, end, scene.cell,
                                     scene.room))
    if len(want) == len(pts) and np.abs(pts - want).max() <= _POINT_TOL:
        return []
    if min_slope is None or usable is None:
        if len(want) != len(pts):
            return [f"points: {len(pts)} point(s), the route's cells give {len(want)} (its bends and ends)"]
        k = int(np.argmax(np.abs(pts - want).max(axis=1)))
        return [f"points[{k}]: {[round(float(v), 6) for v in pts[k]]} is not where the route's cells put it, "
                f"{[round(float(v), 6) for v in want[k]]}"]
    return _fall_problems(pts, want, cells, scene, usable, min_slope)


def _fall_problems(pts: np.ndarray, grid: np.ndarray, cells, scene: Scene, usable: np.ndarray,
                   min_slope: float) -> list[str]:
    """points_problems for a sloped drain: `grid` is its grid polyline (its ends, the ports' points). The check
    is fall.fall_problems, the one fall_profile runs on every line before the router writes it."""
    from .fall import fall_problems

    return fall_problems(pts, cells, usable, scene.cell, min_slope, _POINT_TOL, ports=(grid[0], grid[-1]))


def _expected_hangers(scene: Scene, layout: Layout) -> dict:
    """Each route's hangers as pipetool.hangers places them on the layout's own points, where the layout records
    hangers or was written since every route has them (its routes record pipe_sha256): a layout written before
    hangers were is scored without."""
    if not any(r.hangers for r in layout.routes) and not any(r.pipe_sha256 for r in layout.routes):
        return {}
    from .hangers import layout_hangers

    known = {p.id for p in scene.pipes}
    room = np.asarray(scene.room, dtype=np.float64)

    def inside(r) -> bool:  # points far outside the room are rejected anyway, before anything is placed on them
        pts = [_as_points(b.points) for b in r.branches] if r.branches else [_as_points(r.points)]
        return all(not len(p) or ((p >= -scene.cell) & (p <= room + scene.cell)).all() for p in pts)

    return {r.pipe: r.hangers for r in layout_hangers(scene, [r for r in layout.routes
                                                              if r.pipe in known and inside(r)])}


def _min_gradient(pipe, points) -> Optional[float]:
    from .fall import gradients

    if pipe.system != "drainage" or len(points) < 2:
        return None
    falls = [g for g in gradients(points) if g is not None]
    return round(min(falls), 9) + 0.0 if falls else None


def _score_network(base: dict, n: int, r, pipe, problem, layout: Layout, scene: Scene) -> RouteScore:
    """A network's route: a valid tree (network.tree_problems) and its metrics recomputed."""
    from .network import DOWN, tree_metrics, tree_problems

    if not pipe.network:
        return RouteScore(**base, status="invalid", metrics=None,
                          problems=(f"routes[{n}].branches: pipe {pipe.id} is a point-to-point pipe; its route "
                                    f"gives cells, not branches",))
    if not r.network:
        return RouteScore(**base, status="invalid", metrics=None,
                          problems=(f"routes[{n}].branches: missing: pipe {pipe.id} is a network",))
    branches = [(b.to, b.cells) for b in r.branches]
    problems = [f"routes[{n}].{p}" for p in tree_problems(branches, problem.start, problem.terminals, problem.usable,
                                                          DOWN if problem.no_up else -1)]
    from .grid import Port
    from .scene import FREE

    for k, b in enumerate(r.branches):  # as network.branch_polylines lays them; a later branch from its tee cell
        if not problems:
            first = problem.start if k == 0 else Port(tuple(int(v) for v in np.asarray(b.cells)[0]), FREE, None)
            problems = [f"routes[{n}].branches[{k}].{p}" for p in points_problems(
                b.points, b.cells, first, problem.terminals[b.to], scene)]
    if problems:
        return RouteScore(**base, status="invalid", metrics=None, problems=tuple(problems))
    m = tree_metrics(branches, problem.start, problem.terminals, problem.d, layout.weights, scene.cell,
                     r.metrics.time_s if r.metrics else 0.0)
    for key, v in m.as_dict().items():
        have = getattr(r.metrics, key)
        if have is None or abs(have - v) > _METRIC_TOL * max(1.0, abs(v)):
            problems.append(f"routes[{n}].metrics.{key}: the file says {have}, recomputed {v}")
    return RouteScore(**base, status="invalid" if problems else "routed", metrics=m, problems=tuple(problems))


def _routed_index(layout: Layout, n: int, index: dict[str, int]) -> int:
    """Route n's place in _placed_before's list of every route."""
    return sum(1 for r in layout.routes[:n] if r.routed and len(r.cells) and r.pipe in index)


def _placed_before(scene: Scene, layout: Layout, upto: int, index: dict[str, int]) -> list:
    """(cells, footprint) of the routed pipes listed before route `upto`, their cells clipped to the grid."""
    placed = []
    for r in layout.routes[:upto]:
        if r.routed and len(r.cells) and r.pipe in index:
            c = np.asarray(r.cells)
            inside = ((c >= 0) & (c < np.array(scene.shape))).all(axis=1)
            placed.append((c[inside], footprint(scene.pipes[index[r.pipe]], scene.cell)))
    return placed


def _pair_problems(scene: Scene, layout: Layout, scores: list[RouteScore]) -> None:
    """Name each pair of routed pipes that clash (their bodies meet) or come within the larger of their
    clearances, on the later route of the pair."""
    from dataclasses import replace

    from .occupancy import body, grow

    pipes = {p.id: p for p in scene.pipes}
    laid = [(n, r) for n, r in enumerate(layout.routes) if r.routed and r.pipe in pipes and len(r.cells)
            and ((np.asarray(r.cells) >= 0) & (np.asarray(r.cells) < np.array(scene.shape))).all()]
    fps = {n: footprint(pipes[r.pipe], scene.cell) for n, r in laid}
    bodies = {n: (body(r.cells, scene.shape, fps[n]), fps[n]) for n, r in laid}
    for a, (i, ri) in enumerate(laid):
        for j, rj in laid[a + 1:]:
            (bi, fi), (bj, fj) = bodies[i], bodies[j]
            g = max(fi.gap, fj.gap)
            if (bi & bj).any():
                line = f"routes[{j}]: clashes with pipe {ri.pipe} (routes[{i}])"
            elif g and (grow(bi, g, g) & bj).any():
                line = f"routes[{j}]: within the {g * scene.cell:g} m clearance of pipe {ri.pipe} (routes[{i}])"
            else:
                continue
            k = next(k for k, sc in enumerate(scores) if sc.pipe == rj.pipe)
            scores[k] = replace(scores[k], status="invalid", problems=(*scores[k].problems, line))


@dataclass(frozen=True)
class Aggregate:
    method: str
    constraint: str
    routes: int
    success_rate: float
    length: Optional[float]
    elbows: Optional[float]
    install: Optional[float]
    cost: Optional[float]
    time_s: Optional[float]
    time_median_s: Optional[float]

    def as_dict(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


def aggregate(scores: list[RouteScore]) -> list[Aggregate]:
    """One row per (method, constraint): success rate over all routes, means over the routed ones."""
    groups: dict[tuple[str, str], list[RouteScore]] = {}
    for s in scores:
        groups.setdefault((s.method, s.constraint), []).append(s)
    methods = METHOD_NAMES
    presets = list(PRESETS)

    def order(key: tuple[str, str]):
        m, c = key
        return (methods.index(m) if m in methods else len(methods), m,
                presets.index(c) if c in presets else len(presets), c)

    rows = []
    for (method, constraint), group in sorted(groups.items(), key=lambda kv: order(kv[0])):
        ok = [s.metrics for s in group if s.status == "routed" and s.metrics is not None]

        def mean(key: str) -> Optional[float]:
            return statistics.fmean(getattr(m, key) for m in ok) if ok else None

        rows.append(Aggregate(method=method, constraint=constraint, routes=len(group),
                              success_rate=len(ok) / len(group), length=mean("length_cells"),
                              elbows=mean("elbows"), install=mean("install_cells"), cost=mean("cost"),
                              time_s=mean("time_s"),
                              time_median_s=statistics.median(m.time_s for m in ok) if ok else None))
    return rows


# --- score's outputs ------------------------------------------------------------------------------------

_METRIC_KEYS = ("length_cells", "length_m", "elbows", "install_cells", "install_m", "cost", "time_s")


def _keys(scores: list[RouteScore]) -> tuple[str, ...]:
    """The metric columns: with tees after elbows where some route is a network's."""
    if any(s.metrics is not None and s.metrics.tees is not None for s in scores):
        return _METRIC_KEYS[:3] + ("tees",) + _METRIC_KEYS[3:]
    return _METRIC_KEYS


def _falls(scores: list[RouteScore]) -> bool:
    """Whether some route is a drainage pipe's, whose smallest gradient is then a column."""
    return any(s.min_gradient is not None for s in scores)


def scores_json(scores: list[RouteScore], rows: list[Aggregate]) -> str:
    """`score --json`: every route with its problems and metrics, and the aggregate rows."""
    import json

    doc = {"routes": [{"layout": s.layout, "scene": s.scene, "method": s.method, "constraint": s.constraint,
                       "pipe": s.pipe, "system": s.system, "diameter_m": s.diameter, "status": s.status,
                       "problems": list(s.problems),
                       **{k: None for k in _keys(scores)}, **(s.metrics.as_dict() if s.metrics else {}),
                       **({"min_gradient": s.min_gradient} if _falls(scores) else {})}
                      for s in scores],
           "aggregate": [r.as_dict() for r in rows]}
    return json.dumps(doc, indent=2)


def scores_csv(scores: list[RouteScore], rows: list[Aggregate], per_route: bool = True) -> str:
    """`score --csv`: the per-route rows, or (per_route False) the aggregate rows."""
    import csv
    import io

    buf = io.StringIO()
    wr = csv.writer(buf, lineterminator="\n")
    if per_route:
        keys = _keys(scores)
        falls = _falls(scores)
        wr.writerow(["layout", "scene", "method", "constraint", "pipe", "status", *keys,
                     *(("min_gradient",) if falls else ())])
        for s in scores:
            m = s.metrics.as_dict() if s.metrics else {}
            fall = ("" if s.min_gradient is None else s.min_gradient,) if falls else ()
            wr.writerow([s.layout, s.scene, s.method, s.constraint, s.pipe, s.status, *(m.get(k, "") for k in keys),
                         *fall])
    else:
        fields = list(rows[0].as_dict()) if rows else ["method", "constraint"]
        wr.writerow(fields)
        for r in rows:
            wr.writerow(["" if v is None else (round(v, 6) if isinstance(v, float) else v) for v in r.as_dict().values()])
    return buf.getvalue()


def _fmt(v, digits: int = 2) -> str:
    return "-" if v is None else f"{v:.{digits}f}"


#: The tables' caption: the units of their columns.
_UNITS = ("length and install (the mean installation distance) in cells; cost in the weights' units: w_length a "
          "move, w_elbow an elbow, w_install a cell of installation distance")


def scores_tables(scores: list[RouteScore], rows: list[Aggregate], per_route: bool = True) -> list:
    """`score`'s rich tables: the routes (with per_route), then Table 2's means. Cells are plain text, never
    rich markup, with control characters escaped (names come from files)."""
    from rich.table import Table
    from rich.text import Text

    from .fileio import printable

    def row(*cells) -> list:
        return [Text(printable(str(c))) for c in cells]

    tables = []
    if per_route:
        runs = sorted({(s.method, s.constraint) for s in scores})
        one = len(runs) == 1  # one method and constraint: named in the title, not on every row
        t = Table(title=f"Routes: {runs[0][0]}, {runs[0][1]}" if one else "Routes", caption=_UNITS)
        tees = any(s.metrics is not None and s.metrics.tees is not None for s in scores)
        falls = _falls(scores)
        cols = ("scene", "pipe", "system", "dia (m)", *(() if one else ("method", "constraint")), "status", "length",
                "elbows", *(("tees",) if tees else ()), "install", "cost", "time (ms)",
                *(("least fall %",) if falls else ()))
        left = ("scene", "pipe", "system", "method", "constraint", "status")
        for c in cols:
            t.add_column(c, justify="left" if c in left else "right")
        for s in scores:
            m = s.metrics
            tee = (((str(m.tees) if m and m.tees is not None else "-"),) if tees else ())
            fall = (_fmt(s.min_gradient * 100 if s.min_gradient is not None else None),) if falls else ()
            t.add_row(*row(s.scene, s.pipe, s.system or "-", f"{s.diameter:g}" if s.diameter is not None else "-",
                           *(() if one else (s.method, s.constraint)), s.status, str(m.length_cells) if m else "-",
                           str(m.elbows) if m else "-", *tee, _fmt(m.install_cells if m else None),
                           _fmt(m.cost if m else None), _fmt(m.time_s * 1000 if m else None, 1), *fall))
        tables.append(t)
    t = Table(title="Table 2: means over routed pipes", caption=_UNITS)
    for c in ("Algorithm", "Constraint", "Length", "Elbow", "Installation distance", "Cost", "Time (s)", "Success"):
        t.add_column(c, justify="left" if c in ("Algorithm", "Constraint") else "right")
    for r in rows:
        t.add_row(*row(r.method, r.constraint, _fmt(r.length), _fmt(r.elbows), _fmt(r.install), _fmt(r.cost),
                       _fmt(r.time_s, 4), f"{r.success_rate:.0%} of {r.routes}"))
    tables.append(t)
    return tables
