"""Where a pipe's centreline may run: obstacles and routed pipes dilated by its cross-section and clearance.

A pipe of diameter D occupies a square cross-section of k = ceil(D / cell) cells; its body is the union of
the k x k x k cubes around its centreline cells, cells lo below and hi above the centre on each axis
(lo = (k-1) // 2, hi = k // 2). The body of a straight run is then exactly its k x k square swept along
the run, and at a bend it includes the corner, so a centreline that avoids the dilated grid is
collision-free everywhere. Clearance g (ceil(clearance / cell) cells) widens the body by g on every side;
two pipes keep the larger of their two clearances between them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from .grid import Port
from .jit import numba
from .scene import EPS as _EPS, Pipe



@dataclass(frozen=True)
class Footprint:
    lo: int
    """Cells of the body below the centre cell, on each axis."""
    hi: int
    """Cells above."""
    gap: int
    """Clearance in cells."""

    @property
    def k(self) -> int:
        return self.lo + self.hi + 1


def footprint(pipe: Pipe, cell: float) -> Footprint:
    """The cells a pipe's body takes round its centreline cell: every cell its round section reaches into, the
    centreline running through the cell's centre (where every output draws it), so as many on each side: a
    0.1 m pipe on a 0.1 m grid its own cell, a 0.15-0.3 m one a cell either side. Then its clearance."""
    side = max(0, math.ceil(pipe.diameter / (2 * cell) - 0.5 - _EPS))
    return Footprint(side, side, max(0, math.ceil(pipe.clearance / cell - _EPS)))


def grow(mask: np.ndarray, neg: int, pos: int) -> np.ndarray:
    """mask dilated by the box [-neg, pos]^3: c is set iff c - u is set for some u in that box."""
    out = mask.copy()
    for axis in range(3):
        src = out.copy()
        n = src.shape[axis]
        for s in range(1, pos + 1):  # out[c] |= src[c - s]
            if s < n:
                dst = [slice(None)] * 3
                org = [slice(None)] * 3
                dst[axis], org[axis] = slice(s, None), slice(None, n - s)
                out[tuple(dst)] |= src[tuple(org)]
        for s in range(1, neg + 1):  # out[c] |= src[c + s]
            if s < n:
                dst = [slice(None)] * 3
                org = [slice(None)] * 3
                dst[axis], org[axis] = slice(None, n - s), slice(s, None)
                out[tuple(dst)] |= src[tuple(org)]
    return out


def body(cells: np.ndarray, shape, fp: Footprint) -> np.ndarray:
    """(nx, ny, nz) bool: the cells a pipe with footprint fp occupies along these centreline cells."""
    m = np.zeros(shape, dtype=bool)
    c = np.asarray(cells, dtype=np.int64).reshape(-1, 3)
    m[c[:, 0], c[:, 1], c[:, 2]] = True
    return grow(m, fp.lo, fp.hi) if fp.k > 1 else m


def forbidden_cells(static: np.ndarray, fp: Footprint, ports: tuple[Port, Port],
                    placed: Sequence[tuple[np.ndarray, Footprint]]) -> np.ndarray:
    """Centreline cells a pipe with footprint fp may not use: where its body (widened by its clearance) would
    meet an obstacle, leave the room, or come within the larger clearance of a placed pipe's body. The body
    may pass through the wall a face port is on, along the port's axis, as a pipe through a wall does."""
    return with_placed(forbidden_alone(static, fp, ports)[0], fp, placed)


def forbidden_alone(static: np.ndarray, fp: Footprint, ports: tuple[Port, Port],
                    support: Optional[np.ndarray] = None, faces: Sequence[bool] = (True,) * 6
                    ) -> tuple[np.ndarray, np.ndarray]:
    """(forbidden, support): forbidden_cells with no placed pipes, and where the pipe's body (widened by its
    clearance) would touch a support, the obstacle cells `support` (default: every obstacle) or a room face
    that is one (`faces`, per heading, as grid.support_faces): the grid the installation distance walks on."""
    support = static if support is None else support
    if fp.k == 1 and fp.gap == 0:
        return static.copy(), support & static
    out, sup, _ = carve(grown_parts(static, fp, support, faces), fp, ports)
    return out, sup


@dataclass(frozen=True)
class Grown:
    """What forbidden_alone computes for a footprint before its ports: the obstacles and the room's outside
    grown by the body and clearance (`forbidden`), its support cells (`support`), and the obstacles alone
    grown (`obstacles`, for the carve near a face port). Shared by every pipe of the footprint."""

    forbidden: np.ndarray
    support: np.ndarray
    obstacles: np.ndarray


def grown_parts(static: np.ndarray, fp: Footprint, support: np.ndarray, faces: Sequence[bool]) -> Grown:
    pad = fp.lo + fp.hi + fp.gap + 1
    # Obstacles, and the room's outside as a solid shell, grown by the body and its clearance.
    shape = tuple(n + 2 * pad for n in static.shape)
    inner = tuple(slice(pad, pad + n) for n in static.shape)
    solid = np.ones(shape, dtype=bool)
    solid[inner] = static
    neg, pos = fp.hi + fp.gap, fp.lo + fp.gap
    grown = np.ascontiguousarray(grow(solid, neg, pos)[inner])
    del solid
    solid_sup = np.zeros(shape, dtype=bool)
    solid_sup[inner] = support & static
    for h in range(6):  # the shell beyond each face that is a support: heading h reaches face (h // 2, h even)
        if faces[h]:
            idx = [slice(None)] * 3
            idx[h // 2] = slice(pad + static.shape[h // 2], None) if h % 2 == 0 else slice(0, pad)
            solid_sup[tuple(idx)] = True
    grown_sup = np.ascontiguousarray(grow(solid_sup, neg, pos)[inner])
    del solid_sup
    obstacles = np.ascontiguousarray(grow(np.pad(static, pad), neg, pos)[inner])
    return Grown(grown, grown_sup & grown, obstacles)


def carve(parts: Grown, fp: Footprint, ports: tuple[Port, Port]) -> tuple[np.ndarray, np.ndarray, list]:
    """(forbidden, support, boxes) of one pipe: its footprint's grown grid, where the body may pass through
    the wall a face port is on, near the port, along its axis, as a pipe through a wall does; `boxes` are
    the (lo, hi) index ranges changed. Without face ports, the shared arrays themselves."""
    shape = parts.forbidden.shape
    boxes, out = [], parts.forbidden
    for port in ports:  # let the body pass through the port's own wall near the port
        if port.face is None:
            continue
        if out is parts.forbidden:
            out = parts.forbidden.copy()
        axis, side = port.face
        reach = fp.lo + fp.hi + fp.gap
        lo = [max(0, port.ijk[a] - reach) for a in range(3)]
        hi = [min(shape[a], port.ijk[a] + reach + 1) for a in range(3)]
        if side == 0:
            lo[axis], hi[axis] = 0, min(shape[axis], reach + 1)
        else:  # as the slice (n - reach - 1):, which counts from the end when n is that small
            s = shape[axis] - reach - 1
            lo[axis], hi[axis] = (s if s >= 0 else max(0, shape[axis] + s)), shape[axis]
        near = tuple(slice(a, b) for a, b in zip(lo, hi))
        # Near the port, only what the wall itself does not cause: obstacles and the other faces.
        out[near] = parts.obstacles[near] | _other_faces(shape, fp, axis)[near]
        boxes.append((tuple(lo), tuple(hi)))
    if out is parts.forbidden:
        return out, parts.support, boxes
    sup = parts.support.copy()
    for lo, hi in boxes:
        near = tuple(slice(a, b) for a, b in zip(lo, hi))
        sup[near] &= out[near]
    return out, sup, boxes


def with_placed(alone: np.ndarray, fp: Footprint, placed: Sequence[tuple[np.ndarray, Footprint]]) -> np.ndarray:
    """forbidden_cells from its result with no placed pipes (`alone`, not modified): adds the placed pipes."""
    out = alone.copy()
    for zone in _zone_groups(placed, fp, alone.shape):
        out |= zone
    return out


def _zone_groups(placed: Sequence[tuple[np.ndarray, Footprint]], fp: Footprint, shape):
    """Per group of placed pipes with the same extents, the centreline cells of a pipe with footprint fp
    that would meet them or their clearance: the body (cells + [-lo', hi']) grown by [-(hi+g), lo+g] is one
    dilation of the centreline by [-(lo'+hi+g), hi'+lo+g], so pipes of one size share a single dilation."""
    groups: dict[tuple[int, int], list[np.ndarray]] = {}
    for cells, other in placed:
        g = max(fp.gap, other.gap)
        groups.setdefault((other.lo + fp.hi + g, other.hi + fp.lo + g), []).append(np.asarray(cells).reshape(-1, 3))
    for (neg, pos), parts in groups.items():
        m = np.zeros(shape, dtype=bool)
        c = np.concatenate(parts)
        m[c[:, 0], c[:, 1], c[:, 2]] = True
        yield grow(m, neg, pos)


def zone_key(fp: Footprint, other: Footprint) -> tuple[int, int]:
    """(neg, pos): a pipe of footprint fp may not put its centreline within [-neg, pos] of a centreline cell of
    a placed pipe of footprint `other` (their bodies and the larger clearance), as _zone_groups dilates."""
    g = max(fp.gap, other.gap)
    return other.lo + fp.hi + g, other.hi + fp.lo + g


@numba.njit(cache=True, nogil=True)
def _stamp(mask, cells, neg, pos):
    nx, ny, nz = mask.shape
    for t in range(cells.shape[0]):
        i, j, k = cells[t, 0], cells[t, 1], cells[t, 2]
        for a in range(max(0, i - neg), min(nx, i + pos + 1)):
            for b in range(max(0, j - neg), min(ny, j + pos + 1)):
                for c in range(max(0, k - neg), min(nz, k + pos + 1)):
                    mask[a, b, c] = True


def stamp_zone(mask: np.ndarray, fp: Footprint, placed: Sequence[tuple[np.ndarray, Footprint]]) -> None:
    """Add to `mask`, in place, the centreline cells where a pipe of footprint fp would meet the placed
    pipes: each placed cell's box [-neg, pos] (zone_key), written directly, so that the cost grows with the
    placed cells rather than with the grid (the incremental form of _zone_groups)."""
    for cells, other in placed:
        neg, pos = zone_key(fp, other)
        _stamp(mask, np.ascontiguousarray(np.asarray(cells, dtype=np.int64).reshape(-1, 3)), neg, pos)


def meets(cells_a: np.ndarray, fa: Footprint, cells_b: np.ndarray, fb: Footprint) -> bool:
    """Whether two routed pipes clash or come within the larger of their clearances: some centreline cell a of
    the first lies in the zone of the second (a - b in [-(lo_b + hi_a + g), hi_b + lo_a + g] on every axis,
    as _zone_groups dilates), found with a Chebyshev-metric k-d tree instead of a dilated grid."""
    from scipy.spatial import cKDTree

    g = max(fa.gap, fb.gap)
    neg, pos = fb.lo + fa.hi + g, fb.hi + fa.lo + g
    # Doubled coordinates keep the box's centre on the integer lattice.
    a = 2 * np.asarray(cells_a, dtype=np.int64).reshape(-1, 3) - (pos - neg)
    b = 2 * np.asarray(cells_b, dtype=np.int64).reshape(-1, 3)
    lo, hi = a.min(axis=0), a.max(axis=0)
    if ((b.min(axis=0) > hi + (neg + pos)) | (b.max(axis=0) < lo - (neg + pos))).any():
        return False  # the bounding boxes are too far apart
    dist, _ = cKDTree(b).query(a, k=1, p=np.inf, distance_upper_bound=neg + pos + 0.5)
    return bool(np.isfinite(dist).any())


def zone_count(placed: Sequence[tuple[np.ndarray, Footprint]], fp: Footprint, shape) -> np.ndarray:
    """How many groups of placed pipes (by size) a centreline cell of a pipe with footprint fp would clash
    with; negotiation's congestion."""
    groups: dict[tuple[int, int], list[tuple[np.ndarray, Footprint]]] = {}
    for cells, other in placed:
        groups.setdefault(zone_key(fp, other), []).append((cells, other))
    out = np.zeros(shape, dtype=np.float64)
    for members in groups.values():  # each group's zone stamped (as _zone_groups dilates it), then counted
        zone = np.zeros(shape, dtype=bool)
        stamp_zone(zone, fp, members)
        out += zone
    return out


def _other_faces(shape, fp: Footprint, axis: int) -> np.ndarray:
    """Cells whose widened body would cross a room face other than the two normal to `axis`."""
    m = np.zeros(shape, dtype=bool)
    below, above = fp.lo + fp.gap, fp.hi + fp.gap
    for a in range(3):
        if a == axis:
            continue
        idx = [slice(None)] * 3
        idx[a] = slice(0, below)
        m[tuple(idx)] = True
        idx[a] = slice(shape[a] - above, None) if above else slice(shape[a], None)
        m[tuple(idx)] = True
    return m


def routing_order(pipes: Sequence[Pipe]) -> list[int]:
    """The coordination rule, least flexible first: drainage, then larger diameters, then higher priority,
    then file order."""
    return sorted(range(len(pipes)), key=lambda i: (pipes[i].system != "drainage", -pipes[i].diameter,
                                                    -pipes[i].priority, i))


def usable_cells(blocked: np.ndarray, ports, n: int) -> np.ndarray:
    """Cells pipe n may occupy: not blocked, and not a port cell of another pipe (those are reserved)."""
    usable = ~blocked
    for m, own in enumerate(ports):
        if m != n:
            for a in own:
                usable[a.ijk] = False
    return usable
