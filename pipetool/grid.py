"""Voxelization of a scene, the installation-distance field and the port cells and headings."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numba
import numpy as np

from .scene import FREE, HEADINGS, Pipe, Scene, face_heading, point_cell, port_faces

_EPS = 1e-9

#: STEP[h] is the (di, dj, dk) of heading h.
STEP = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=np.int64)


def blocked_grid(scene: Scene) -> np.ndarray:
    """(nx, ny, nz) bool: True where a cell centre lies inside (inclusive) any obstacle box."""
    shape = scene.shape
    blocked = np.zeros(shape, dtype=np.bool_)
    c = scene.cell
    for o in scene.obstacles:
        lo = [max(int(math.ceil(o.min[a] / c - 0.5 - _EPS)), 0) for a in range(3)]
        hi = [min(int(math.floor(o.max[a] / c - 0.5 + _EPS)), shape[a] - 1) for a in range(3)]
        if all(lo[a] <= hi[a] for a in range(3)):
            blocked[lo[0]:hi[0] + 1, lo[1]:hi[1] + 1, lo[2]:hi[2] + 1] = True
    return blocked


@numba.njit(cache=True)
def _install_field(blocked: np.ndarray) -> np.ndarray:
    nx, ny, nz = blocked.shape
    big = nx + ny + nz
    d = np.full((nx, ny, nz), big, dtype=np.int32)
    # Along each axis, one forward and one backward sweep counting free cells since the last blocked cell or face.
    for j in range(ny):
        for k in range(nz):
            run = 0
            for i in range(nx):
                if blocked[i, j, k]:
                    run = 0
                else:
                    if run < d[i, j, k]:
                        d[i, j, k] = run
                    run += 1
            run = 0
            for i in range(nx - 1, -1, -1):
                if blocked[i, j, k]:
                    run = 0
                else:
                    if run < d[i, j, k]:
                        d[i, j, k] = run
                    run += 1
    for i in range(nx):
        for k in range(nz):
            run = 0
            for j in range(ny):
                if blocked[i, j, k]:
                    run = 0
                else:
                    if run < d[i, j, k]:
                        d[i, j, k] = run
                    run += 1
            run = 0
            for j in range(ny - 1, -1, -1):
                if blocked[i, j, k]:
                    run = 0
                else:
                    if run < d[i, j, k]:
                        d[i, j, k] = run
                    run += 1
    for i in range(nx):
        for j in range(ny):
            run = 0
            for k in range(nz):
                if blocked[i, j, k]:
                    run = 0
                else:
                    if run < d[i, j, k]:
                        d[i, j, k] = run
                    run += 1
            run = 0
            for k in range(nz - 1, -1, -1):
                if blocked[i, j, k]:
                    run = 0
                else:
                    if run < d[i, j, k]:
                        d[i, j, k] = run
                    run += 1
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                if blocked[i, j, k]:
                    d[i, j, k] = 0
    return d


def install_field(blocked: np.ndarray) -> np.ndarray:
    """(nx, ny, nz) int32 d(c): free cells between c and the nearest blocked cell or room face along the six
    axis directions, 0 when touching. 0 on blocked cells, where it is never used."""
    return _install_field(np.ascontiguousarray(blocked, dtype=np.bool_))


@dataclass(frozen=True)
class Port:
    """A pipe end on the grid: its cell (ijk), heading (index into HEADINGS, or FREE) and the room face it is
    on as (axis, side), or None inside the room."""

    ijk: tuple[int, int, int]
    heading: int
    face: Optional[tuple[int, int]] = None


def pipe_ports(scene: Scene, pipe: Pipe) -> tuple[Port, Port]:
    """The start and end ports. A face port heads along the inward normal at the start and must be entered
    along the outward normal at the end; an interior port uses start_dir / end_dir, or is free."""
    out = []
    for pt, given, is_start in ((pipe.start, pipe.start_dir, True), (pipe.end, pipe.end_dir, False)):
        faces = port_faces(pt, scene.room)
        if faces:
            h = face_heading(faces[0], is_start)
        else:
            h = FREE if given is None else HEADINGS.index(given)
        out.append(Port(point_cell(pt, scene.cell, scene.shape), h, faces[0] if faces else None))
    return out[0], out[1]


def cell_centre(ijk, cell: float) -> tuple[float, float, float]:
    """xyz of the centre of cell ijk."""
    return tuple(round((ijk[a] + 0.5) * cell, 9) for a in range(3))  # type: ignore[return-value]


def route_polyline(cells: np.ndarray, start: Port, end: Port, cell: float, room) -> list[tuple[float, float, float]]:
    """Bend points (xyz) of a route: cell centres, with a face port's end moved onto its face."""
    pts = [cell_centre(c, cell) for c in np.asarray(cells).tolist()]
    for port, first in ((start, True), (end, False)):
        if port.face is not None:
            axis, side = port.face
            p = list(cell_centre(port.ijk, cell))
            p[axis] = 0.0 if side == 0 else float(room[axis])
            pts.insert(0, tuple(p)) if first else pts.append(tuple(p))
    keep = [pts[0]]
    for prev, cur, nxt in zip(pts, pts[1:], pts[2:]):
        a = np.subtract(cur, prev)
        b = np.subtract(nxt, cur)
        if np.linalg.norm(np.cross(a, b)) > 1e-9 or np.dot(a, b) < 0:
            keep.append(cur)
    keep.append(pts[-1])
    return keep
