"""Route every pipe of a scene, one after another, each routed pipe becoming an obstacle for the next."""

from __future__ import annotations

import numpy as np

from .cost import Weights
from .grid import blocked_grid, install_field, pipe_ports, route_polyline
from .layout import Layout, Route
from .metrics import route_metrics
from .occupancy import Footprint, footprint, forbidden_cells, routing_order
from .scene import Scene
from .solvers.exact import METHODS, find_route


def route_scene(scene: Scene, method: str, weights: Weights, scene_path: str, policy=None) -> Layout:
    """A layout with one route per pipe, listed in the order they were routed (occupancy.routing_order:
    drainage, then larger diameters, then higher priority, then file order). Each routed pipe, with its
    clearance, is an obstacle for the next. A pipe that cannot be routed is marked failed with the reason;
    the others are still routed. method "drl" needs `policy` (pipetool.rl.policy.NumpyPolicy)."""
    if method not in METHODS and method != "drl":
        raise ValueError(f"unknown method {method!r}")
    if method == "drl" and policy is None:
        raise ValueError("method drl needs a policy")
    static = blocked_grid(scene)
    ports = [pipe_ports(scene, p) for p in scene.pipes]
    fps = [footprint(p, scene.cell) for p in scene.pipes]
    routes = []
    placed: list[tuple[np.ndarray, Footprint]] = []
    for n in routing_order(scene.pipes):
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
            routes.append(Route(pipe=pipe.id, status="failed",
                                reason=f"no room for a {pipe.diameter:g} m pipe with {pipe.clearance:g} m clearance "
                                       f"at its {at} port"))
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
    return Layout(scene=scene_path, scene_sha256=scene.sha256 or "", method=method, weights=weights,
                  routes=tuple(routes))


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
