"""One pure function per metric, and the route validity check; the routers and the scorer both use these."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .cost import Weights, route_cost
from .grid import Port
from .scene import FREE, HEADINGS


def move_headings(cells: np.ndarray) -> np.ndarray:
    """(n-1,) heading index of each move of a 6-connected route; -1 where a step is not one axis move."""
    steps = np.diff(np.asarray(cells, dtype=np.int64), axis=0)
    out = np.full(len(steps), -1, dtype=np.int64)
    for h, (a, sign) in enumerate((a, s) for a in range(3) for s in (1, -1)):
        unit = np.zeros(3, dtype=np.int64)
        unit[a] = sign
        out[(steps == unit).all(axis=1)] = h
    return out


def level_runs(cells: np.ndarray) -> list[int]:
    """Lengths of the stretches of horizontal moves between vertical ones (or the ends) along a route."""
    vertical = np.flatnonzero(move_headings(cells) >= 4)
    bounds = np.concatenate([[-1], vertical, [max(len(cells) - 1, 0)]])
    return [int(v) for v in np.diff(bounds) - 1]


def moves(cells: np.ndarray) -> int:
    return max(len(cells) - 1, 0)


def elbows(cells: np.ndarray, start_heading: int, end_heading: int) -> int:
    """Changes of heading, from the start port's heading to the end port's required one."""
    seq = list(move_headings(cells))
    if start_heading != FREE:
        seq.insert(0, start_heading)
    if end_heading != FREE:
        seq.append(end_heading)
    return int(sum(a != b for a, b in zip(seq, seq[1:])))


def install_sum(cells: np.ndarray, d: np.ndarray) -> int:
    """Sum of d(c) over the route's cells, in cells."""
    c = np.asarray(cells)
    return int(d[c[:, 0], c[:, 1], c[:, 2]].sum())


@dataclass(frozen=True)
class Metrics:
    length_cells: int
    length_m: float
    elbows: int
    install_cells: float
    """Mean installation distance over the route's cells (the paper's 'installation distance')."""
    install_m: float
    cost: float
    time_s: float

    def as_dict(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


def route_metrics(cells: np.ndarray, start: Port, end: Port, d: np.ndarray, weights: Weights, cell: float,
                  time_s: float) -> Metrics:
    n = moves(cells)
    e = elbows(cells, start.heading, end.heading)
    s = install_sum(cells, d)
    mean_d = s / len(cells)
    return Metrics(length_cells=n, length_m=round(n * cell, 6), elbows=e, install_cells=round(mean_d, 6),
                   install_m=round(mean_d * cell, 6), cost=round(route_cost(weights, n, e, s), 6),
                   time_s=round(time_s, 6))


def route_problems(cells: np.ndarray, start: Port, end: Port, usable: np.ndarray) -> list[str]:
    """Why a route is not a valid pipe between its ports on this grid; empty when it is.

    usable: (nx, ny, nz) bool, the cells this route may occupy.
    """
    c = np.asarray(cells, dtype=np.int64)
    if c.ndim != 2 or c.shape[1] != 3 or len(c) < 2:
        return ["cells: expected at least two [i, j, k] cells"]
    shape = np.array(usable.shape)
    outside = ~((c >= 0) & (c < shape)).all(axis=1)
    if outside.any():
        n = int(np.argmax(outside))
        return [f"cells[{n}]: {c[n].tolist()} is outside the grid {list(usable.shape)}"]
    problems = []
    if tuple(c[0]) != start.ijk:
        problems.append(f"cells[0]: {c[0].tolist()} is not the start cell {list(start.ijk)}")
    if tuple(c[-1]) != end.ijk:
        problems.append(f"cells[{len(c) - 1}]: {c[-1].tolist()} is not the end cell {list(end.ijk)}")
    hs = move_headings(c)
    bad = np.flatnonzero(hs < 0)
    if len(bad):
        problems.append(f"cells[{bad[0] + 1}]: {c[bad[0] + 1].tolist()} is not a 6-neighbour of {c[bad[0]].tolist()}")
    blocked = ~usable[c[:, 0], c[:, 1], c[:, 2]]
    if blocked.any():
        n = int(np.argmax(blocked))
        problems.append(f"cells[{n}]: {c[n].tolist()} is blocked")
    _, first, counts = np.unique(c, axis=0, return_index=True, return_counts=True)
    if (counts > 1).any():
        n = int(first[np.argmax(counts > 1)])
        problems.append(f"cells: {c[n].tolist()} is visited more than once")
    if len(hs) and hs[0] >= 0 and start.heading != FREE and hs[0] == (start.heading ^ 1):
        problems.append(f"cells[1]: leaves the start against its heading {HEADINGS[start.heading]}")
    if len(hs) and hs[-1] >= 0 and end.heading != FREE and hs[-1] == (end.heading ^ 1):
        problems.append(f"cells[{len(c) - 1}]: enters the end against its heading {HEADINGS[end.heading]}")
    return problems
