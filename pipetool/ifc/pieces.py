"""Placing pieces: a route's bend points as the pieces a fitter installs, in scene metres: straight segments
trimmed to meet swept elbows, or tight corners where the runs are too short for one."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

_EPS = 1e-6
_STRAIGHT = 1e-6  # radians: consecutive runs closer to straight on (or back) than this are taken as exactly so


BEND_RADIUS = 1.5
#: The tightest swept elbow, in diameters (a short-radius elbow). Where the runs either side of a bend are
#: too short for it, the bend is written as a tight corner: a sphere at the corner, the runs meeting in it.
MIN_BEND_RADIUS = 1.0


@dataclass(frozen=True)
class Piece:
    """One piece of an exported pipe, in scene metres.

    A segment runs `length` from `at` along `axis`. A swept bend starts at `at`, heading along `axis`, and
    turns by `angle` (radians) about a centre `radius` away in direction `toward`. A tight corner (radius 0)
    is a sphere at the corner point `at`, where the runs either side meet."""

    kind: str  # "segment" or "bend"
    at: np.ndarray
    axis: np.ndarray
    length: float = 0.0
    toward: Optional[np.ndarray] = None
    radius: float = 0.0
    angle: float = 0.0

    @property
    def legs(self) -> float:
        """The route length a bend stands for: from the end of one run to the start of the next, measured along
        the runs to the corner (2 R tan(angle / 2)); 0 for a tight corner, whose runs reach the corner."""
        return 2.0 * self.radius * math.tan(self.angle / 2) if self.radius else 0.0


#: Metres: a bend point this close to the straight line between its neighbours is no bend (the exact end's
#: micrometres off its cell's centre line, or a fall whose gradient changes by a hair): the run goes straight
#: through, moving by less than this.
FAIR = 5e-4


def _fair(pts: np.ndarray) -> np.ndarray:
    """The points without those within FAIR of the line between their neighbours (the ends always kept)."""
    keep = list(range(len(pts)))
    changed = True
    while changed and len(keep) > 2:
        changed = False
        for k in range(1, len(keep) - 1):
            a, p, b = pts[keep[k - 1]], pts[keep[k]], pts[keep[k + 1]]
            ab = b - a
            n = float(ab @ ab)
            t = float(np.clip((p - a) @ ab / n, 0.0, 1.0)) if n > 0 else 0.0
            if 0.0 < t < 1.0 and np.linalg.norm(a + ab * t - p) < FAIR:
                del keep[k]
                changed = True
                break
    return pts[keep]


def pipe_pieces(points, diameter: float, bend_radius: float = BEND_RADIUS) -> list[Piece]:
    """A route's bend points as pieces in flow order: segments trimmed to meet swept elbows of `bend_radius`
    diameters. A bend gets less where a run is too short for the elbows at its ends (an inner run is shared
    half and half, an end run is the bend's alone); under MIN_BEND_RADIUS it becomes a tight corner. The
    segments' lengths and the bends' `legs` add up to the route's length."""
    pts = _fair(np.asarray(points, dtype=np.float64))
    runs = [(a, b) for a, b in zip(pts[:-1], pts[1:]) if np.linalg.norm(b - a) > _EPS]
    if not runs:
        return []
    dirs = [(b - a) / np.linalg.norm(b - a) for a, b in runs]
    lengths = [float(np.linalg.norm(b - a)) for a, b in runs]
    last = len(runs) - 1
    turns = []  # per bend between run i and i + 1: (angle, trim), trim = R tan(angle / 2)
    for i in range(last):
        u, v = dirs[i], dirs[i + 1]
        angle = math.atan2(float(np.linalg.norm(np.cross(u, v))), float(u @ v))  # exact near 0 and pi too
        if angle < _STRAIGHT:  # straight on: no bend
            turns.append((0.0, 0.0, 0.0))
            continue
        if math.pi - angle < _STRAIGHT:  # a reversal: no elbow fits
            turns.append((angle, 0.0, 0.0))
            continue
        room = min(lengths[i] * (1.0 if i == 0 else 0.5), lengths[i + 1] * (1.0 if i + 1 == last else 0.5))
        tan = math.tan(angle / 2)
        radius = min(bend_radius * diameter, room / tan)
        if radius < MIN_BEND_RADIUS * diameter - 1e-9:
            radius = 0.0
        turns.append((angle, radius, radius * tan))
    pieces: list[Piece] = []
    for i, ((a, b), u, length) in enumerate(zip(runs, dirs, lengths)):
        head = turns[i - 1][2] if i else 0.0
        tail = turns[i][2] if i < last else 0.0
        if length - head - tail > _EPS:
            pieces.append(Piece("segment", a + u * head, u, length=length - head - tail))
        if i < last:
            angle, radius, trim = turns[i]
            if not angle:
                continue
            v = dirs[i + 1]
            if radius:
                n = v - u * float(u @ v)
                pieces.append(Piece("bend", b - u * trim, u, toward=n / np.linalg.norm(n), radius=radius,
                                    angle=angle))
            else:
                pieces.append(Piece("bend", b, v, angle=angle))
    return pieces


def route_paths(scene, route, pipe) -> list[tuple[tuple, tuple, list]]:
    """The polylines a route is exported as, in flow order: (first cell, last cell, points) for each; a network's
    key paths (network.key_paths, a drainage network's reversed to flow to its outlet), else its points."""
    if not route.branches:
        return [((), (), list(route.points))]
    from ..grid import Port, pipe_ports, route_polyline
    from ..network import key_paths
    from ..scene import FREE

    ports = pipe_ports(scene, pipe)
    root, terms = ports[0], ports[1:]
    by_cell = {tuple(t.ijk): t for t in terms}
    out = []
    for path in key_paths([(b.to, b.cells) for b in route.branches], root, terms):
        a, b = tuple(int(v) for v in path[0]), tuple(int(v) for v in path[-1])
        start = root if a == tuple(root.ijk) else Port(a, FREE, None)
        pts = route_polyline(path, start, by_cell.get(b, Port(b, FREE, None)), scene.cell, scene.room)
        out.append((a, b, pts[::-1] if pipe.system == "drainage" else pts))
    return out


def tee_count(route) -> int:
    """A network's tees (junction fittings), as exported; 0 for a point-to-point route."""
    if not route.branches:
        return 0
    from ..network import tee_cells

    return len(dict.fromkeys(tee_cells([(b.to, b.cells) for b in route.branches])))


def element_guid(scene, route, name: str) -> str:
    """The GlobalId `export` gives the element of this name (a piece, tee or hanger) of a route: derived from the
    storey and place the scene was imported from (scene.ifc's storey_id and origin), the route's pipe, its
    geometry and the name, so that the same route exports with the same GlobalIds (a kept route keeps them;
    `clash` names them before export). `export` refuses a model that has one of them already."""
    import hashlib
    import uuid

    import ifcopenshell.guid

    meta = scene.ifc or {}
    h = hashlib.sha256(repr((meta.get("storey_id") or meta.get("storey"),
                             [round(float(v), 6) for v in meta.get("origin", ())])).encode())
    h.update(b"\0" + route.pipe.encode())
    geometry = [route.points] if not route.branches else [b.points for b in route.branches]
    h.update(repr([[tuple(round(float(v), 6) for v in p) for p in pts] for pts in geometry]).encode())
    h.update(b"\0" + name.encode())
    return ifcopenshell.guid.compress(uuid.UUID(bytes=h.digest()[:16]).hex)


def named_paths(scene, route, pipe, bend_radius: float = BEND_RADIUS) -> list[tuple[tuple, tuple, list]]:
    """A routed pipe's polylines as `export` writes and names their pieces: (first cell, last cell, [(name,
    Piece), ...]) per route_paths polyline, the pieces counted by kind along the whole pipe ("w1 segment 3")."""
    from collections import Counter

    out, counts = [], Counter()
    for a, b, pts in route_paths(scene, route, pipe):
        named = []
        for p in pipe_pieces(pts, pipe.diameter, bend_radius):
            counts[p.kind] += 1
            named.append((f"{pipe.id} {p.kind} {counts[p.kind]}", p))
        out.append((a, b, named))
    return out


def named_tees(scene, route, pipe) -> list[tuple[str, tuple, np.ndarray]]:
    """A network's tees as `export` writes them: (name, tee cell, its centre in metres); none for a pipe."""
    if not route.branches:
        return []
    from ..network import tee_cells

    cells = dict.fromkeys(tee_cells([(b.to, b.cells) for b in route.branches]))
    return [(f"{pipe.id} tee {n + 1}", c, (np.asarray(c, dtype=np.float64) + 0.5) * scene.cell)
            for n, c in enumerate(cells)]


def named_pieces(scene, route, pipe, bend_radius: float = BEND_RADIUS) -> list[tuple[str, Piece, bool, bool]]:
    """A routed pipe's pieces as `export` writes and names them, in its order: each polyline's (named_paths),
    then a network's tees (kind "tee", `at` the tee cell's centre). With each, whether it is the first and
    whether the last of its polyline (where the pipe ends open, at a port, or at a tee)."""
    out = []
    for _, _, named in named_paths(scene, route, pipe, bend_radius):
        out += [(name, p, k == 0, k == len(named) - 1) for k, (name, p) in enumerate(named)]
    out += [(name, Piece("tee", at, np.array([0.0, 0.0, 1.0])), False, False)
            for name, _, at in named_tees(scene, route, pipe)]
    return out
