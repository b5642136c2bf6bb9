"""Route every pipe of a scene, one after another, each routed pipe becoming an obstacle for the next."""

from __future__ import annotations

import numpy as np

from .cost import Weights
from .grid import blocked_grid, install_field, pipe_ports, route_polyline
from .layout import Layout, Route
from .metrics import route_metrics
from .scene import Scene
from .solvers.exact import METHODS, find_route


def route_scene(scene: Scene, method: str, weights: Weights, scene_path: str, policy=None) -> Layout:
    """A layout with one route per pipe, in file order. A pipe that cannot be routed is marked failed with
    the reason; the others are still routed. method "drl" needs `policy` (pipetool.rl.policy.NumpyPolicy)."""
    if method not in METHODS and method != "drl":
        raise ValueError(f"unknown method {method!r}")
    if method == "drl" and policy is None:
        raise ValueError("method drl needs a policy")
    blocked = blocked_grid(scene)
    ports = [pipe_ports(scene, p) for p in scene.pipes]
    d = install_field(blocked)
    routes = []
    placed = 0
    for n, pipe in enumerate(scene.pipes):
        start, end = ports[n]
        usable = usable_cells(blocked, ports, n)
        if method == "drl":
            from .solvers.drl import drl_route

            res = drl_route(policy, usable, blocked, start, end)
            why = f"the policy did not reach the end: {res.reason}"
        else:
            res = find_route(usable, d, start, end, weights, method)
            why = f"no route from start cell {list(start.ijk)} to end cell {list(end.ijk)} through free cells"
            why += f" with the {placed} pipe(s) routed before it as obstacles" if placed else ""
        if res.cells is None:
            routes.append(Route(pipe=pipe.id, status="failed", reason=why))
            continue
        metrics = route_metrics(res.cells, start, end, d, weights, scene.cell, res.time_s)
        points = tuple(route_polyline(res.cells, start, end, scene.cell, scene.room))
        routes.append(Route(pipe=pipe.id, status="routed", cells=res.cells, points=points, metrics=metrics))
        blocked[res.cells[:, 0], res.cells[:, 1], res.cells[:, 2]] = True
        placed += 1
        if n + 1 < len(scene.pipes):
            d = install_field(blocked)
    return Layout(scene=scene_path, scene_sha256=scene.sha256 or "", method=method, weights=weights,
                  routes=tuple(routes))


def occupancy_before(scene: Scene, layout: Layout, upto: int) -> np.ndarray:
    """Blocked cells seen by route `upto`: the scene's obstacles plus the routes before it in the layout."""
    blocked = blocked_grid(scene)
    for r in layout.routes[:upto]:
        if r.routed and len(r.cells):
            c = np.asarray(r.cells)
            inside = ((c >= 0) & (c < np.array(blocked.shape))).all(axis=1)
            c = c[inside]
            blocked[c[:, 0], c[:, 1], c[:, 2]] = True
    return blocked


def usable_cells(blocked: np.ndarray, ports, n: int) -> np.ndarray:
    """Cells pipe n may occupy: not blocked, and not a port cell of another pipe (those are reserved)."""
    usable = ~blocked
    for m, (a, b) in enumerate(ports):
        if m != n:
            usable[a.ijk] = usable[b.ijk] = False
    return usable
