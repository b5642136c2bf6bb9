"""Branched networks: one root (the source; a drainage network's outlet) and 2 to 64 terminals, routed as a tree.

A tree is a tuple of branches `(to, cells)`: the first starts at the root's cell, each later one on a cell of
an earlier branch (a tee) and ends at terminal `to`; a cell belongs to one branch only, except a tee cell,
which is also a later branch's first cell. Trees run from the root outwards: a drainage network's branches
run from its outlet up to its inlets, against the flow, and never move down (-z) that way.

Each cell's fitting is read off the directions of its ends: its neighbours in the tree, and at a port with a
heading the side its wall is on. Two ends: an elbow unless they are opposite. Three: a tee, and an elbow too
unless two of them are opposite (the run goes straight on, or the two branches leave back to back). Four or
more (a cross) is not a fitting pipetool lays. For a point-to-point route this counts the same elbows as
objective.elbows.
"""

from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

from .objective import Metrics, Weights, integer_tee, integer_weights, route_cost
from .scene import FREE, HEADINGS

#: heading index of each unit step
_STEP = {(1, 0, 0): 0, (-1, 0, 0): 1, (0, 1, 0): 2, (0, -1, 0): 3, (0, 0, 1): 4, (0, 0, -1): 5}
DOWN = 5
"""The heading a drainage network's tree may not take (from the outlet outwards, that is rising flow)."""


class TreeCells(np.ndarray):
    """A network's cells as one (n, 3) array, each cell once (what occupancy and the router take of any
    route), with the tree's `branches` attached."""

    branches: tuple = ()

    def __new__(cls, branches: Sequence[tuple[int, np.ndarray]]):
        parts = [np.asarray(c, dtype=np.int64).reshape(-1, 3)[(1 if i else 0):] for i, (_, c) in enumerate(branches)]
        obj = np.ascontiguousarray(np.concatenate(parts) if parts else np.empty((0, 3), np.int64)).view(cls)
        obj.branches = tuple((int(t), np.asarray(c, dtype=np.int64).reshape(-1, 3)) for t, c in branches)
        return obj

    def __array_finalize__(self, obj) -> None:
        self.branches = getattr(obj, "branches", ())


def is_tree(cells) -> bool:
    return isinstance(cells, TreeCells)


def _ends(branches, root, terminals) -> dict[tuple, list[int]]:
    """Each cell's ends: the headings from it to its tree neighbours, and a port's wall side."""
    ends: dict[tuple, list[int]] = {}
    for _, c in branches:
        c = np.asarray(c).tolist()
        for a, b in zip(c, c[1:]):
            h = _STEP.get((b[0] - a[0], b[1] - a[1], b[2] - a[2]), -1)
            ends.setdefault(tuple(a), []).append(h)
            ends.setdefault(tuple(b), []).append(h ^ 1 if h >= 0 else -1)
    if root.heading != FREE:
        ends.setdefault(tuple(root.ijk), []).append(root.heading ^ 1)
    for t in terminals:
        if t.heading != FREE:
            ends.setdefault(tuple(t.ijk), []).append(t.heading)
    return ends


def fittings(branches, root, terminals) -> tuple[int, int]:
    """(elbows, tees) of a valid tree (see the module's docstring)."""
    elbows = tees = 0
    for e in _ends(branches, root, terminals).values():
        if len(e) == 2:
            elbows += e[0] != (e[1] ^ 1)
        elif len(e) == 3:
            tees += 1
            elbows += not (e[0] == (e[1] ^ 1) or e[0] == (e[2] ^ 1) or e[1] == (e[2] ^ 1))
    return int(elbows), int(tees)


def tee_cells(branches) -> list[tuple[int, int, int]]:
    """The tee cells, in branch order: each later branch's first cell."""
    return [tuple(int(v) for v in c[0]) for _, c in branches[1:]]


def moves(branches) -> int:
    return int(sum(max(len(c) - 1, 0) for _, c in branches))


def install_sum(branches, d: np.ndarray) -> int:
    c = TreeCells(branches)
    return int(d[c[:, 0], c[:, 1], c[:, 2]].sum())


def int_tree_cost(weights: Weights, branches, root, terminals, d: np.ndarray) -> int:
    """A tree's exact cost in the integer unit of objective.integer_weights."""
    wl, we, wi, _ = integer_weights(weights)
    e, t = fittings(branches, root, terminals)
    return wl * moves(branches) + we * e + integer_tee(weights) * t + wi * install_sum(branches, d)


def tree_metrics(branches, root, terminals, d: np.ndarray, weights: Weights, cell: float,
                 time_s: float) -> Metrics:
    n = moves(branches)
    e, t = fittings(branches, root, terminals)
    s = install_sum(branches, d)
    ncell = n + 1
    mean_d = s / ncell
    return Metrics(length_cells=n, length_m=round(n * cell, 6), elbows=e, install_cells=round(mean_d, 6),
                   install_m=round(mean_d * cell, 6), cost=round(route_cost(weights, n, e, s, t), 6),
                   time_s=round(time_s, 6), tees=t)


def tree_problems(branches, root, terminals, usable: np.ndarray, banned: int = -1,
                  where: str = "branches") -> list[str]:
    """Why `branches` is not a valid tree from root to every terminal on this grid; empty when it is.
    banned: a heading no move may take (DOWN for drainage)."""
    problems: list[str] = []
    shape = np.array(usable.shape)
    if not branches:
        return [f"{where}: empty; expected one branch per terminal"]
    owner: dict[tuple, int] = {}
    ports = {tuple(root.ijk): "the source"} | {tuple(t.ijk): f"terminal {i}" for i, t in enumerate(terminals)}
    reached: dict[int, int] = {}
    for b, (to, cells) in enumerate(branches):
        at = f"{where}[{b}]"
        c = np.asarray(cells, dtype=np.int64)
        if c.ndim != 2 or c.shape[1] != 3 or len(c) < 2:
            problems.append(f"{at}.cells: expected at least two [i, j, k] cells")
            continue
        if not 0 <= to < len(terminals):
            problems.append(f"{at}.to: {to} is not a terminal index (0 to {len(terminals) - 1})")
            continue
        if to in reached:
            problems.append(f"{at}.to: terminal {to} is reached by {where}[{reached[to]}] already")
            continue
        reached[to] = b
        outside = ~((c >= 0) & (c < shape)).all(axis=1)
        if outside.any():
            n = int(np.argmax(outside))
            problems.append(f"{at}.cells[{n}]: {c[n].tolist()} is outside the grid {list(usable.shape)}")
            continue
        first = tuple(int(v) for v in c[0])
        if b == 0 and first != tuple(root.ijk):
            problems.append(f"{at}.cells[0]: {list(first)} is not the source cell {list(root.ijk)}")
        elif b > 0:
            if first not in owner:
                problems.append(f"{at}.cells[0]: {list(first)} is not on an earlier branch (a branch starts at a tee)")
            elif first in ports:
                problems.append(f"{at}.cells[0]: {list(first)} is {ports[first]}'s cell; a tee cannot be at a port")
        if tuple(c[-1]) != tuple(terminals[to].ijk):
            problems.append(f"{at}.cells[{len(c) - 1}]: {c[-1].tolist()} is not terminal {to}'s cell "
                            f"{list(terminals[to].ijk)}")
        steps = np.diff(c, axis=0)
        bad = np.flatnonzero(np.abs(steps).sum(axis=1) != 1)
        if len(bad):
            problems.append(f"{at}.cells[{bad[0] + 1}]: {c[bad[0] + 1].tolist()} is not a 6-neighbour of "
                            f"{c[bad[0]].tolist()}")
        blocked = ~usable[c[:, 0], c[:, 1], c[:, 2]]
        if blocked.any():
            n = int(np.argmax(blocked))
            problems.append(f"{at}.cells[{n}]: {c[n].tolist()} is blocked")
        if banned >= 0 and not len(bad):
            hs = [_STEP[tuple(s)] for s in steps.tolist()]
            if banned in hs:
                n = hs.index(banned) + 1
                problems.append(f"{at}.cells[{n}]: drainage rises along the flow (the branch moves "
                                f"{HEADINGS[banned]} from the outlet towards its inlet)")
        for n, cell in enumerate(c.tolist()):
            cell = tuple(cell)
            if n == 0 and b > 0:
                continue
            if cell in owner:
                problems.append(f"{at}.cells[{n}]: {list(cell)} is a cell of {where}[{owner[cell]}] too; "
                                f"branches share only the tee at a branch's first cell")
                break
            if cell in ports and n not in (0, len(c) - 1):
                problems.append(f"{at}.cells[{n}]: {list(cell)} passes through {ports[cell]}'s cell")
                break
            owner[cell] = b
    missing = [i for i in range(len(terminals)) if i not in reached]
    if missing and not problems:
        problems.append(f"{where}: terminal(s) {', '.join(map(str, missing))} not reached")
    if problems:
        return problems
    for cell, e in _ends(branches, root, terminals).items():
        if len(e) > 3:
            problems.append(f"{where}: cell {list(cell)} joins {len(e)} ends (a cross); at most three meet at a tee")
        if len(set(e)) < len(e):
            problems.append(f"{where}: cell {list(cell)} is entered against a port's heading")
    return problems


def branch_order(parent: dict, root: tuple, terminals: Sequence[tuple]) -> tuple[tuple[int, np.ndarray], ...]:
    """Branches from a parent map (cell -> the cell before it, towards the root): terminal 0's path from the
    root first, then each terminal's path from where it leaves the earlier ones."""
    seen: set = set()
    out = []
    for to, t in enumerate(terminals):
        path = [t]
        while path[-1] != root and path[-1] not in seen:
            path.append(parent[path[-1]])
        seen.update(path)
        out.append((to, np.array(path[::-1], dtype=np.int64)))
    return tuple(out)


def branch_polylines(branches, root, terminals, cell: float, room) -> list[list[tuple[float, float, float]]]:
    """Bend points (xyz) of each branch, a face port's end moved onto its face."""
    from .grid import route_polyline
    from .grid import Port

    out = []
    for b, (to, c) in enumerate(branches):
        start = root if b == 0 else Port(tuple(int(v) for v in c[0]), FREE, None)
        out.append(route_polyline(c, start, terminals[to], cell, room))
    return out


def key_paths(branches, root, terminals) -> list[np.ndarray]:
    """The tree cut at its tees: cell paths between key cells (the root, tees, terminals), each from the
    root's side outwards. A tee cell ends the path into it and starts those out of it."""
    tees = set(tee_cells(branches))
    out = []
    for _, c in branches:
        c = np.asarray(c)
        start = 0
        for n in range(1, len(c)):
            if tuple(int(v) for v in c[n]) in tees or n == len(c) - 1:
                out.append(c[start:n + 1])
                start = n
    return out


def reverse_note(system: str) -> Optional[str]:
    return ("a drainage network's branches run from its outlet up to its inlets, against the flow"
            if system == "drainage" else None)
