"""Route every pipe of a scene, one after another, each routed pipe becoming an obstacle for the next."""

from __future__ import annotations

import time
from typing import Optional, Sequence

import numpy as np

from .cost import Weights, integer_weights
from .grid import blocked_grid, install_field, pipe_ports, route_polyline
from .layout import Layout, Route
from .metrics import route_metrics
from .occupancy import Footprint, footprint, forbidden_cells, routing_order, zone_count
from .scene import Scene
from .solvers.exact import METHODS, find_route


def route_scene(scene: Scene, method: str, weights: Weights, scene_path: str, policy=None,
                order: Optional[Sequence[int]] = None, negotiation: bool = True) -> Layout:
    """A layout with one route per pipe, listed in the order they were routed (occupancy.routing_order:
    drainage, then larger diameters, then higher priority, then file order). Each routed pipe, with its
    clearance, is an obstacle for the next. A pipe that cannot be routed is marked failed with the reason;
    the others are still routed. method "drl" needs `policy` (pipetool.rl.policy.NumpyPolicy). `order`
    (pipe indices) and negotiation=False give plain sequential routing, for comparisons."""
    if method not in METHODS and method != "drl":
        raise ValueError(f"unknown method {method!r}")
    if method == "drl" and policy is None:
        raise ValueError("method drl needs a policy")
    static = blocked_grid(scene)
    ports = [pipe_ports(scene, p) for p in scene.pipes]
    fps = [footprint(p, scene.cell) for p in scene.pipes]
    routes = []
    placed: list[tuple[np.ndarray, Footprint]] = []
    for n in (routing_order(scene.pipes) if order is None else order):
        pipe = scene.pipes[n]
        start, end = ports[n]
        blocked = forbidden_cells(static, fps[n], ports[n], placed)
        usable = usable_cells(blocked, ports, n)
        drainage = pipe.system == "drainage"
        if drainage and end.ijk[2] > start.ijk[2]:
            routes.append(Route(pipe=pipe.id, status="failed",
                                reason=f"drainage cannot rise: its end cell {list(end.ijk)} is above its start "
                                       f"cell {list(start.ijk)}"))
            continue
        if not (usable[start.ijk] and usable[end.ijk]):
            at = "start" if not usable[start.ijk] else "end"
            alone = forbidden_cells(static, fps[n], ports[n], [])
            by = " next to the pipes routed before it" if not alone[(start if at == "start" else end).ijk] else ""
            routes.append(Route(pipe=pipe.id, status="failed",
                                reason=f"no room for a {pipe.diameter:g} m pipe with {pipe.clearance:g} m clearance "
                                       f"at its {at} port{by}"))
            continue
        d = install_field(blocked)
        if method == "drl":
            from .solvers.drl import drl_route

            res = drl_route(policy, usable, blocked, start, end, no_up=drainage)
            why = f"the policy did not reach the end: {res.reason}"
        else:
            res = find_route(usable, d, start, end, weights, method, no_up=drainage)
            why = f"no route from start cell {list(start.ijk)} to end cell {list(end.ijk)} through free cells"
            why += f" with the {len(placed)} pipe(s) routed before it as obstacles" if placed else ""
            why += " without rising (drainage)" if drainage else ""
        if res.cells is None:
            routes.append(Route(pipe=pipe.id, status="failed", reason=why))
            continue
        metrics = route_metrics(res.cells, start, end, d, weights, scene.cell, res.time_s)
        points = tuple(route_polyline(res.cells, start, end, scene.cell, scene.room))
        routes.append(Route(pipe=pipe.id, status="routed", cells=res.cells, points=points, metrics=metrics))
        placed.append((res.cells, fps[n]))
    layout = Layout(scene=scene_path, scene_sha256=scene.sha256 or "", method=method, weights=weights,
                    routes=tuple(routes))
    failed_by_order = [r for r in routes if not r.routed and r.reason and
                       ("before it" in r.reason or r.reason.startswith("no route"))]
    if negotiation and method in METHODS and failed_by_order and len(scene.pipes) > 1:
        layout = negotiate(scene, method, weights, scene_path, layout)
    return layout


def negotiate(scene: Scene, method: str, weights: Weights, scene_path: str, first: Layout,
              max_iterations: int = 40) -> Layout:
    """Negotiated rip-up and reroute, after PathFinder: starting from the routes laid in order, the pipes
    that are unrouted or in conflict are routed again with the others as soft obstacles, whose cost grows
    with each iteration (present congestion) and with the history of each contested cell, until no two
    pipes conflict. Pipes still in conflict at the end are marked failed, naming the pipes they clash
    with."""
    t0 = time.perf_counter()
    static = blocked_grid(scene)
    shape = static.shape
    ports = [pipe_ports(scene, p) for p in scene.pipes]
    fps = [footprint(p, scene.cell) for p in scene.pipes]
    order = routing_order(scene.pipes)
    wl, _, _, _ = integer_weights(weights)
    hard = {n: usable_cells(forbidden_cells(static, fps[n], ports[n], []), ports, n) for n in order}
    # Pipes that cannot be laid even alone keep their first reason and stay out of the negotiation.
    alone_failed = {r.pipe: r for r in first.routes if not r.routed and r.reason and "before it" not in r.reason
                    and not r.reason.startswith("no route")}
    order = [n for n in order if scene.pipes[n].id not in alone_failed]
    dfield = {n: install_field(~hard[n]) for n in order}
    no_up = {n: scene.pipes[n].system == "drainage" for n in order}
    # Start from the routes laid in order; each iteration reroutes the unrouted pipes and those in conflict.
    laid = {r.pipe: r.cells for r in first.routes if r.routed}
    paths: dict[int, Optional[np.ndarray]] = {n: laid.get(scene.pipes[n].id) for n in order}
    history = np.zeros(shape, dtype=np.float64)
    present = 0.5
    iterations, conflicts = 0, {}
    for iterations in range(1, max_iterations + 1):
        for n in [n for n in order if paths[n] is None or n in conflicts]:
            occ = zone_count([(paths[m], fps[m]) for m in order if m != n and paths[m] is not None], fps[n], shape)
            extra = np.rint(wl * (20 * present * occ + 5 * history)).astype(np.int64)
            res = find_route(hard[n], dfield[n], *ports[n], weights, method, no_up=no_up[n], extra=extra)
            paths[n] = res.cells
        conflicts = _conflicts(order, paths, fps, shape)
        if not conflicts:
            break
        for n, others in conflicts.items():
            c = paths[n]
            over = zone_count([(paths[m], fps[m]) for m in others], fps[n], shape) > 0
            hit = over[c[:, 0], c[:, 1], c[:, 2]]
            history[c[hit, 0], c[hit, 1], c[hit, 2]] += 1.0
        present *= 1.6
    # Keep a clash-free set in routing order; what still conflicts is failed, naming its rivals.
    routes, placed = list(alone_failed.values()), []
    for n in order:
        pipe, (start, end) = scene.pipes[n], ports[n]
        c = paths[n]
        blocked = forbidden_cells(static, fps[n], ports[n], placed)
        if c is None or not usable_cells(blocked, ports, n)[c[:, 0], c[:, 1], c[:, 2]].all():
            rivals = sorted(scene.pipes[m].id for m in conflicts.get(n, ())) or ["the pipes routed before it"]
            reason = (f"could not be placed without clashing with {', '.join(rivals)} after {iterations} "
                      f"negotiation iteration(s)" if c is not None else
                      f"no route from start cell {list(start.ijk)} to end cell {list(end.ijk)} through free cells")
            routes.append(Route(pipe=pipe.id, status="failed", reason=reason))
            continue
        d = install_field(blocked)
        metrics = route_metrics(c, start, end, d, weights, scene.cell, time.perf_counter() - t0)
        routes.append(Route(pipe=pipe.id, status="routed", cells=c, metrics=metrics,
                            points=tuple(route_polyline(c, start, end, scene.cell, scene.room))))
        placed.append((c, fps[n]))
    return Layout(scene=scene_path, scene_sha256=first.scene_sha256, method=method, weights=weights,
                  routes=tuple(routes), iterations=iterations)


def _conflicts(order, paths, fps, shape) -> dict[int, set[int]]:
    """For each pipe, the pipes it clashes with or comes within clearance of."""
    out: dict[int, set[int]] = {}
    for i, n in enumerate(order):
        for m in order[i + 1:]:
            if paths[n] is None or paths[m] is None:
                continue
            c = paths[m]
            if zone_count([(paths[n], fps[n])], fps[m], shape)[c[:, 0], c[:, 1], c[:, 2]].any():
                out.setdefault(n, set()).add(m)
                out.setdefault(m, set()).add(n)
    return out


def forbidden_before(scene: Scene, layout: Layout, upto: int) -> np.ndarray:
    """The cells route `upto` of the layout could not use: the obstacles and the routes before it, dilated
    for its pipe exactly as route_scene did."""
    index = {p.id: i for i, p in enumerate(scene.pipes)}
    n = index[layout.routes[upto].pipe]
    placed = []
    for r in layout.routes[:upto]:
        if r.routed and len(r.cells) and r.pipe in index:
            c = np.asarray(r.cells)
            inside = ((c >= 0) & (c < np.array(scene.shape))).all(axis=1)
            placed.append((c[inside], footprint(scene.pipes[index[r.pipe]], scene.cell)))
    return forbidden_cells(blocked_grid(scene), footprint(scene.pipes[n], scene.cell),
                           pipe_ports(scene, scene.pipes[n]), placed)


def usable_cells(blocked: np.ndarray, ports, n: int) -> np.ndarray:
    """Cells pipe n may occupy: not blocked, and not a port cell of another pipe (those are reserved)."""
    usable = ~blocked
    for m, (a, b) in enumerate(ports):
        if m != n:
            usable[a.ijk] = usable[b.ijk] = False
    return usable
