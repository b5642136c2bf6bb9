"""`route SCENE --keep LAYOUT`: the routes of an earlier layout that still hold, kept as they are.

A route is kept when its pipe is unchanged in the scene (the same `pipe_sha256`), the user did not name it with
`--reroute`, and it still fits the scene as `score` checks a route: its cells free of the obstacles and of the
kept routes listed before it, its ends on the pipe's ports and its metrics the same. Its hangers are checked
once every pipe is laid (hangers.layout_hangers). The other pipes are routed around the kept routes and their
hangers' rods, which are obstacles to them as placed pipes are.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Optional, Sequence

import numpy as np

from .errors import InputError
from .layout import Layout, Route
from .occupancy import Footprint
from .scene import Scene, pipe_sha256


@dataclass(frozen=True)
class Kept:
    """What --keep takes from a layout: the routes kept, by pipe id, in the layout's order; the note of each
    pipe routed again because its kept route no longer fits; and, for the command's summary, why each other
    pipe of the layout is routed again, and which it had that the scene has not."""

    routes: dict[str, Route]
    again: dict[str, str]
    why: dict[str, str]
    problems: Optional[object] = None
    """The SceneProblems (without the fall reserve, as score's) the routes were checked with: routing shares
    its grids (SceneProblems' `like`)."""
    dropped: tuple[str, ...] = ()
    """Pipes of the layout the scene no longer has."""


def select(scene: Scene, layout: Layout, layout_path: str, reroute: Sequence[str] = (),
           method: str = "", weights=None) -> Kept:
    """The routes of `layout` to keep on `scene` (see the module's docstring). A layout routed with another
    method or other weights than this routing's is refused: its costs and its routes' optimality are those of
    its own objective."""
    from .problem import SceneProblems
    from .scoring import score_routes

    if method and layout.method != method:
        raise InputError(layout_path, f"method: routed with {layout.method}; keep its routes with --method "
                                      f"{layout.method}")
    if weights is not None and layout.weights.as_dict() != weights.as_dict():
        given = ",".join(f"{k}={v:g}" for k, v in layout.weights.as_dict().items())
        raise InputError(layout_path, f"weights: routed with {given}; keep its routes with --weights "
                                      f"{layout.weights.preset or given}")
    hashes = {p.id: pipe_sha256(p) for p in scene.pipes}
    why: dict[str, str] = {}
    dropped: list[str] = []
    candidates = []
    for r in layout.routes:
        if r.pipe not in hashes:
            dropped.append(r.pipe)
        elif r.pipe in reroute:
            why[r.pipe] = "named by --reroute"
        elif not r.routed:
            why[r.pipe] = "failed in the layout"
        elif r.pipe_sha256 is None:
            why[r.pipe] = "the layout records no pipe_sha256 for it (written before --keep existed)"
        elif r.pipe_sha256 != hashes[r.pipe]:
            why[r.pipe] = "changed in the scene"
        else:
            candidates.append(r)
    again: dict[str, str] = {}
    routes: dict[str, Route] = {}
    problems = SceneProblems(scene, reserve=False)
    if candidates:  # each as score checks it, the candidates before it placed; hangers are checked at the end
        trial = replace(layout, routes=tuple(replace(r, hangers=(), pipe_sha256=None) for r in candidates))
        for r, sc in zip(candidates, score_routes(scene, trial, layout_path, problems)):
            if sc.status == "routed":
                routes[r.pipe] = r
            else:
                problem = sc.problems[0].split(".", 1)[-1] if sc.problems else sc.status
                again[r.pipe] = f"its route kept from {layout_path} no longer fits the scene ({problem}); routed again"
                why[r.pipe] = again[r.pipe]
    for k, m in _in_the_way(problems, routes):  # a pipe to be routed could not even leave its port
        again[k] = (f"its route kept from {layout_path} is in the way of pipe {m}'s port (with the clearances); "
                    f"routed again")
        why[k] = again[k]
        del routes[k]
    problems.forget_pipes()  # the kept pipes' own arrays: routing needs only the shared grids
    return Kept(routes, again, why, problems, tuple(dropped))


def _in_the_way(problems, routes: dict[str, Route]) -> list[tuple[str, str]]:
    """(kept pipe, pipe to route) for each kept route that comes within a pipe to be routed's body and
    clearance of one of its ports or stubs (for a falling drain, the cells under it count too): that pipe
    could not leave its port, so the kept route is routed again."""
    from .occupancy import meets

    scene = problems.scene
    index = {p.id: n for n, p in enumerate(scene.pipes)}
    out, gone = [], set()
    for m, pipe in enumerate(scene.pipes):
        if pipe.id in routes:
            continue
        ends = np.concatenate([np.asarray([q.ijk for q in (*problems.face_ports[m], *problems.ports[m])]),
                               problems.heads[m].reshape(-1, 3), problems.tails[m].reshape(-1, 3)])
        for k, r in routes.items():
            if k in gone:
                continue
            n = index[k]
            cells = np.asarray(r.cells, dtype=np.int64).reshape(-1, 3)
            own = scene.pipes[n]
            if own.max_run is not None and not own.network:
                cells = np.concatenate([cells, cells[cells[:, 2] > 0] - np.array([0, 0, 1]), _fall_cells(scene, n, r)])
            if meets(ends, problems.fps[m], cells, problems.fps[n]):
                out.append((k, pipe.id))
                gone.add(k)
    return out


#: Metres: a kept hanger's rod is kept off by every cell its rod's round section comes this close to.
_ROD_MARGIN = 0.001


def rod_cells(h, cell: float, shape) -> np.ndarray:
    """The cells a hanger's rod (from its point to its end, hangers.ROD_RADIUS round) reaches into."""
    from .hangers import ROD_RADIUS

    a, b = np.asarray(h.at, dtype=np.float64), np.asarray(h.end, dtype=np.float64)
    pad = ROD_RADIUS + _ROD_MARGIN
    lo = np.floor((np.minimum(a, b) - pad) / cell).astype(np.int64)
    hi = np.floor((np.maximum(a, b) + pad) / cell).astype(np.int64)
    lo, hi = np.maximum(lo, 0), np.minimum(hi, np.asarray(shape) - 1)
    if (hi < lo).any():
        return np.zeros((0, 3), dtype=np.int64)
    axes = [np.arange(lo[k], hi[k] + 1) for k in range(3)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)


def _fall_cells(scene, n: int, r: Route) -> np.ndarray:
    """The cells a kept drain's sloped centreline brackets, column by column from port to port (fall.py): its
    body lies within its bodies at those cells' centres, so what is routed after it keeps off them."""
    from .fall import POINT_TOL, bracket_cells, plan_positions, route_columns

    pipe = scene.pipes[n]
    if pipe.max_run is None or pipe.network or len(r.points) < 2:
        return np.zeros((0, 3), dtype=np.int64)
    cols = route_columns(r.cells)
    s_pts, arc, off = plan_positions(r.points, cols, scene.cell, POINT_TOL)
    if off is not None:  # a stepped drain: its cells are its body
        return np.zeros((0, 3), dtype=np.int64)
    return np.array([(i, j, k) for i, j, lo, hi in bracket_cells(r.points, s_pts, arc, cols, scene.cell,
                                                                  scene.shape[2], POINT_TOL) for k in range(lo, hi + 1)],
                    dtype=np.int64).reshape(-1, 3)


def fixed_cells(prep, kept: Sequence[tuple[int, Route]]) -> list[tuple[np.ndarray, Footprint]]:
    """What the kept routes (pipe index, route) keep every other pipe off: each route's cells (for a falling
    pipe the cells under them, SceneProblems.held, and those its sloped centreline brackets) with its footprint,
    and its hangers' rods."""
    scene = prep.scene
    out = []
    bare = Footprint(0, 0, 0)
    for n, r in kept:
        cells = np.concatenate([prep.held(n, np.asarray(r.cells)), _fall_cells(scene, n, r)])
        out.append((np.unique(cells, axis=0), prep.fps[n]))
        rods = [rod_cells(h, scene.cell, scene.shape) for h in r.hangers if h.hung]
        if rods:
            out.append((np.unique(np.concatenate(rods), axis=0), bare))
    return out


def route_texts(text: str) -> dict[str, str]:
    """A layout file's text of each route, by pipe id: what --keep promises to leave byte for byte."""
    body = text.split("\nroutes:\n", 1)[-1]
    out = {}
    for part in ("\n" + body).split("\n- pipe: ")[1:]:
        out[part.split("\n", 1)[0].strip().strip("'\"")] = "- pipe: " + part.rstrip("\n")
    return out
