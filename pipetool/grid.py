"""Voxelization of a scene, the installation-distance field and the port cells and headings."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Sequence

from .jit import numba
import numpy as np

from .scene import EPS as _EPS, FREE, HEADINGS, Pipe, Scene, face_heading, point_cell, port_faces


#: STEP[h] is the (di, dj, dk) of heading h.
STEP = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=np.int64)


#: d(c) is capped here: beyond 64 cells (6.4 m at 0.1 m) a pipe is "not near any support", whatever the room.
MAX_INSTALL = 64


def blocked_grid(scene: Scene, kinds: Optional[Sequence[str]] = None) -> np.ndarray:
    """(nx, ny, nz) bool: True where a cell centre lies inside (inclusive) any obstacle box (of one of `kinds`,
    when given)."""
    shape = scene.shape
    blocked = np.zeros(shape, dtype=np.bool_)
    c = scene.cell
    for o in scene.obstacles:
        if kinds is not None and o.kind not in kinds:
            continue
        lo = [max(int(math.ceil(o.min[a] / c - 0.5 - _EPS)), 0) for a in range(3)]
        hi = [min(int(math.floor(o.max[a] / c - 0.5 + _EPS)), shape[a] - 1) for a in range(3)]
        if all(lo[a] <= hi[a] for a in range(3)):
            blocked[lo[0]:hi[0] + 1, lo[1]:hi[1] + 1, lo[2]:hi[2] + 1] = True
    return blocked


@numba.njit(cache=True)
def _sweep(blocked, out, reverse):
    # Along the last axis of these (possibly strided) views: free cells between each cell and the next blocked
    # cell or face, looking backwards along the sweep; 0 on blocked cells.
    a, b, n = blocked.shape
    for i in range(a):
        for j in range(b):
            run = 0
            for t in range(n):
                k = n - 1 - t if reverse else t
                if blocked[i, j, k]:
                    run = 0
                    out[i, j, k] = 0
                else:
                    out[i, j, k] = run
                    run += 1


def free_run(blocked: np.ndarray, heading: int, out: np.ndarray | None = None) -> np.ndarray:
    """(nx, ny, nz) int32: free cells from each cell to the nearest blocked cell or room face along `heading`
    (index into HEADINGS); 0 when touching, and on blocked cells."""
    blocked = np.ascontiguousarray(blocked, dtype=np.bool_)
    out = np.empty(blocked.shape, dtype=np.int32) if out is None else out
    axis = heading // 2
    _sweep(np.moveaxis(blocked, axis, -1), np.moveaxis(out, axis, -1), heading % 2 == 0)
    return out


def free_runs(blocked: np.ndarray) -> np.ndarray:
    """(6, nx, ny, nz) int32: free_run for each of the six headings."""
    out = np.empty((6, *blocked.shape), dtype=np.int32)
    for h in range(6):
        free_run(blocked, h, out[h])
    return out


@numba.njit(cache=True)
def _support_sweep(blocked, support, out, reverse, face_ok, cap):
    # As _sweep, but a run counts only when the blocked cell (or the face) that ends it is a support; else
    # cap. Takes the minimum with what `out` holds already.
    a, b, n = blocked.shape
    for i in range(a):
        for j in range(b):
            run = 0
            ok = face_ok
            for t in range(n):
                k = n - 1 - t if reverse else t
                if blocked[i, j, k]:
                    run = 0
                    ok = support[i, j, k]
                    out[i, j, k] = 0
                else:
                    v = run if ok and run < cap else cap
                    if v < out[i, j, k]:
                        out[i, j, k] = v
                    run += 1


def support_faces(supports: Sequence[str]) -> tuple[bool, ...]:
    """For each heading (HEADINGS), whether the room face a walk along it reaches is a support: the four side
    faces with `wall`, the ceiling (+z) and the floor (-z) by name."""
    wall = "wall" in supports
    return (wall, wall, wall, wall, "ceiling" in supports, "floor" in supports)


def install_field(blocked: np.ndarray, support: Optional[np.ndarray] = None,
                  faces: Sequence[bool] = (True,) * 6) -> np.ndarray:
    """(nx, ny, nz) int32 d(c), the installation distance: along each of the six axis directions, the free
    cells between c and the first blocked cell or room face, counted only where that cell is a support
    (`support`, bool like blocked; default: every blocked cell) or that face is (`faces[h]` for the face a walk
    along heading h reaches); the least of these, capped at MAX_INSTALL, and MAX_INSTALL when no direction
    reaches a support. 0 next to a support, and on blocked cells, where it is never used."""
    blocked = np.ascontiguousarray(blocked, dtype=np.bool_)
    support = blocked if support is None else np.ascontiguousarray(support & blocked, dtype=np.bool_)
    d = np.full(blocked.shape, MAX_INSTALL, dtype=np.int32)
    for h in range(6):
        axis = h // 2
        _support_sweep(np.moveaxis(blocked, axis, -1), np.moveaxis(support, axis, -1), np.moveaxis(d, axis, -1),
                       h % 2 == 0, bool(faces[h]), MAX_INSTALL)
    return d


@numba.njit(cache=True)
def _install_at(blocked, support, faces, cap, i, j, k):
    # install_field at one cell, by walking the six directions (as the sweeps count).
    nx, ny, nz = blocked.shape
    if blocked[i, j, k]:
        return 0
    best = cap
    for h in range(6):
        a = h // 2
        step = 1 if h % 2 == 0 else -1
        x, y, z = i, j, k
        run = 0
        while run < best:
            if a == 0:
                x += step
            elif a == 1:
                y += step
            else:
                z += step
            if x < 0 or y < 0 or z < 0 or x >= nx or y >= ny or z >= nz:
                if faces[h]:
                    best = run
                break
            if blocked[x, y, z]:
                if support[x, y, z]:
                    best = run
                break
            run += 1
    return best


@numba.njit(cache=True)
def _install_patch(blocked, support, faces, cap, d, lo, hi):
    # Recompute d on every cell of every axis line through the box [lo, hi) (the cells whose walks may
    # cross it).
    nx, ny, nz = blocked.shape
    for j in range(lo[1], hi[1]):  # lines along x
        for k in range(lo[2], hi[2]):
            for i in range(nx):
                d[i, j, k] = _install_at(blocked, support, faces, cap, i, j, k)
    for i in range(lo[0], hi[0]):  # along y
        for k in range(lo[2], hi[2]):
            for j in range(ny):
                d[i, j, k] = _install_at(blocked, support, faces, cap, i, j, k)
    for i in range(lo[0], hi[0]):  # along z
        for j in range(lo[1], hi[1]):
            for k in range(nz):
                d[i, j, k] = _install_at(blocked, support, faces, cap, i, j, k)


def install_field_patched(d: np.ndarray, blocked: np.ndarray, support: np.ndarray, faces: Sequence[bool],
                          boxes) -> np.ndarray:
    """install_field of `blocked` and `support`, given `d`, that of a grid differing from them only inside
    `boxes` ((lo, hi) index triples, hi exclusive): a copy of d recomputed on the axis lines through the boxes,
    the only cells whose walks can cross a changed cell."""
    blocked = np.ascontiguousarray(blocked, dtype=np.bool_)
    support = np.ascontiguousarray(support & blocked, dtype=np.bool_)
    out = d.copy()
    f = np.array([bool(v) for v in faces], dtype=np.bool_)
    for lo, hi in boxes:
        _install_patch(blocked, support, f, MAX_INSTALL, out, np.array(lo, dtype=np.int64),
                       np.array(hi, dtype=np.int64))
    return out


def support_runs(blocked: np.ndarray, support: Optional[np.ndarray] = None,
                 faces: Sequence[bool] = (True,) * 6) -> np.ndarray:
    """(6, nx, ny, nz) int32: install_field's candidate along each heading, capped at MAX_INSTALL (also where
    the walk along it ends at no support); install_field is their minimum."""
    blocked = np.ascontiguousarray(blocked, dtype=np.bool_)
    support = blocked if support is None else np.ascontiguousarray(support & blocked, dtype=np.bool_)
    out = np.full((6, *blocked.shape), MAX_INSTALL, dtype=np.int32)
    for h in range(6):
        axis = h // 2
        _support_sweep(np.moveaxis(blocked, axis, -1), np.moveaxis(support, axis, -1),
                       np.moveaxis(out[h], axis, -1), h % 2 == 0, bool(faces[h]), MAX_INSTALL)
    return out


def scene_supports(scene: Scene) -> tuple[np.ndarray, tuple[bool, ...]]:
    """The scene's supports as install_field takes them: the cells of obstacles of a support kind, and the
    faces."""
    return blocked_grid(scene, scene.supports), support_faces(scene.supports)


@dataclass(frozen=True)
class Port:
    """A pipe end on the grid: its cell (ijk), heading (index into HEADINGS, or FREE) and the room face it is
    on as (axis, side), or None inside the room."""

    ijk: tuple[int, int, int]
    heading: int
    face: Optional[tuple[int, int]] = None
    xyz: Optional[tuple[float, float, float]] = None
    """The point the port was asked at (metres): a route's outputs run the pipe to it exactly."""


def _port(scene: Scene, pt, given: Optional[str], is_start: bool, reverse: bool = False) -> Port:
    faces = port_faces(pt, scene.room, scene.cell)
    if faces:
        h = face_heading(faces[0], is_start != reverse)
    else:
        h = FREE if given is None else HEADINGS.index(given) ^ (1 if reverse else 0)
    return Port(point_cell(pt, scene.cell, scene.shape), h, faces[0] if faces else None,
                tuple(float(v) for v in pt))


def pipe_ports(scene: Scene, pipe: Pipe) -> tuple[Port, ...]:
    """The start and end ports. A face port heads along the inward normal at the start and must be entered
    along the outward normal at the end; an interior port uses start_dir / end_dir, or is free.

    A network's ports are its root and then its terminals, as its tree runs (pipetool.network): from the
    source to the ends, or for drainage from the outlet to the inlets, the flow's headings reversed."""
    if pipe.network:
        rev = pipe.system == "drainage"
        dirs = pipe.terminal_dirs or (None,) * len(pipe.terminals)
        root = _port(scene, pipe.end, pipe.end_dir, False, True) if rev else _port(scene, pipe.start,
                                                                                   pipe.start_dir, True)
        return (root, *(_port(scene, t, h, rev, rev) if rev else _port(scene, t, h, False)
                        for t, h in zip(pipe.terminals, dirs)))
    return _port(scene, pipe.start, pipe.start_dir, True), _port(scene, pipe.end, pipe.end_dir, False)


def cell_centre(ijk, cell: float) -> tuple[float, float, float]:
    """xyz of the centre of cell ijk."""
    return tuple(round((ijk[a] + 0.5) * cell, 9) for a in range(3))  # type: ignore[return-value]


def port_point(port: Port, cell: float, room) -> Optional[tuple[float, float, float]]:
    """Where a route ends at this port: its own point (Port.xyz), else a face port's cell centre moved onto
    its face; None for a port at its cell's centre."""
    if port.xyz is not None:
        return tuple(round(float(v), 9) for v in port.xyz)
    if port.face is not None:
        axis, side = port.face
        q = list(cell_centre(port.ijk, cell))
        q[axis] = 0.0 if side == 0 else float(room[axis])
        return tuple(q)
    return None


def route_polyline(cells: np.ndarray, start: Port, end: Port, cell: float, room) -> list[tuple[float, float, float]]:
    """Bend points (xyz) of a route: cell centres, and at each end the port's own point (Port.xyz) where it
    has one, reached by a short straight piece from its cell's centre; else a face port's end moved onto its
    face. A port on the cell's centre line through its face ends the route's last run there."""
    pts = [cell_centre(c, cell) for c in np.asarray(cells).tolist()]
    for port, first in ((start, True), (end, False)):
        p = port_point(port, cell, room)
        if p is None:
            continue
        if p != (pts[0] if first else pts[-1]):
            pts.insert(0, p) if first else pts.append(p)
    p = np.asarray(pts, dtype=np.float64)
    step = np.diff(p, axis=0)
    # A point is a bend where the direction changes: the steps are axis-aligned, so compare their signs.
    turn = (np.sign(np.round(step[1:], 9)) != np.sign(np.round(step[:-1], 9))).any(axis=1)
    return [pts[0], *(pts[i + 1] for i in np.flatnonzero(turn)), pts[-1]]
