"""Re-validate layouts against their scenes, recompute every metric, and aggregate in the shape of Table 2."""

from __future__ import annotations

import statistics
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

import numpy as np

from .cost import PRESETS
from .errors import InputError
from .fileio import excerpt
from .grid import pipe_ports
from .layout import Layout, load_layout
from .metrics import Metrics, level_runs, move_headings, route_metrics, route_problems
from .router import forbidden_before, structure_distances, usable_cells
from .scene import Scene, load_scene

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


def _exists(p: Path) -> bool:
    try:
        return p.exists()
    except OSError:  # a name too long for the file system, say: no such file
        return False


def resolve_scene_path(layout: Layout, layout_path: str) -> Path:
    """The layout's `scene` as given, relative to the working directory, else to the layout's folder."""
    p = Path(layout.scene)
    if p.is_absolute() or _exists(p):
        return p
    beside = Path(layout_path).parent / p
    return beside if _exists(beside) else p


def layout_scene(layout: Layout, layout_path: str, scene_path: Optional[str] = None) -> Scene:
    """The scene a layout was routed on (`scene_path`, else the one it names), checked against the layout's
    scene_sha256: the one place score, render and export load it."""
    spath = Path(scene_path) if scene_path else resolve_scene_path(layout, layout_path)
    if not _exists(spath):
        raise InputError(layout_path, f"scene: {excerpt(layout.scene)} not found (looked in the working directory "
                                      f"and beside the layout)")
    scene = load_scene(spath)
    if scene.sha256 != layout.scene_sha256:
        raise InputError(layout_path, f"scene_sha256: {spath} has changed since it was routed "
                                      f"(file {scene.sha256[:12]}, layout {layout.scene_sha256[:12]}); route it again")
    return scene


def score_layout(layout_path: str, scene_path: Optional[str] = None) -> list[RouteScore]:
    layout = load_layout(layout_path)
    return score_routes(layout_scene(layout, layout_path, scene_path), layout, layout_path)


def score_routes(scene: Scene, layout: Layout, layout_path: str = "<layout>") -> list[RouteScore]:
    ids = [p.id for p in scene.pipes]
    ports_by_id = {p.id: pipe_ports(scene, p) for p in scene.pipes}
    # Ports in layout order, so that usable_cells reserves every other pipe's ports as the router did.
    order = [r.pipe for r in layout.routes if r.pipe in ports_by_id]
    ports = [ports_by_id[i] for i in order] + [ports_by_id[i] for i in ids if i not in order]
    constraint = layout.weights.preset or ",".join(f"{k}={v:g}" for k, v in layout.weights.as_dict().items())
    out = []
    for n, r in enumerate(layout.routes):
        base = dict(layout=layout_path, scene=scene.name, method=layout.method, constraint=constraint, pipe=r.pipe)
        if r.pipe not in ports_by_id:
            out.append(RouteScore(**base, status="invalid", metrics=None,
                                  problems=(f"routes[{n}].pipe: {excerpt(r.pipe)} is not a pipe of the scene",)))
            continue
        if not r.routed:
            out.append(RouteScore(**base, status="failed", metrics=None, problems=(r.reason or "failed",)))
            continue
        blocked = forbidden_before(scene, layout, n)
        start, end = ports_by_id[r.pipe]
        problems = [f"routes[{n}].{p}" for p in route_problems(r.cells, start, end,
                                                                   usable_cells(blocked, ports, order.index(r.pipe)))]
        pipe = next(p for p in scene.pipes if p.id == r.pipe)
        if pipe.system == "drainage" and not problems:
            rises = np.flatnonzero(move_headings(r.cells) == 4)
            if len(rises):
                problems.append(f"routes[{n}].cells[{rises[0] + 1}]: drainage rises (moves up along +z)")
            elif pipe.max_run is not None and max(level_runs(r.cells)) > pipe.max_run:
                problems.append(f"routes[{n}].cells: drainage runs {max(level_runs(r.cells))} cells level, more "
                                f"than the {pipe.max_run} its min_slope {pipe.min_slope:g} allows between falls")
        if problems:
            out.append(RouteScore(**base, status="invalid", metrics=None, problems=tuple(problems)))
            continue
        d = structure_distances(scene, ids.index(r.pipe))
        m = route_metrics(r.cells, start, end, d, layout.weights, scene.cell, r.metrics.time_s if r.metrics else 0.0)
        if r.metrics is not None:
            for key, v in m.as_dict().items():
                if abs(getattr(r.metrics, key) - v) > _METRIC_TOL * max(1.0, abs(v)):
                    problems.append(f"routes[{n}].metrics.{key}: the file says {getattr(r.metrics, key)}, "
                                    f"recomputed {v}")
        out.append(RouteScore(**base, status="invalid" if problems else "routed", metrics=m,
                              problems=tuple(problems)))
    _pair_problems(scene, layout, out)
    for i in ids:
        if i not in order:
            out.append(RouteScore(layout=layout_path, scene=scene.name, method=layout.method, constraint=constraint,
                                  pipe=i, status="invalid", metrics=None, problems=(f"routes: no route for pipe {excerpt(i)}",)))
    return out


def _pair_problems(scene: Scene, layout: Layout, scores: list[RouteScore]) -> None:
    """Name each pair of routed pipes that clash (their bodies meet) or come within the larger of their
    clearances, on the later route of the pair."""
    from dataclasses import replace

    from .occupancy import body, footprint, grow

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
    methods = ("dijkstra", "astar", "drl")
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
