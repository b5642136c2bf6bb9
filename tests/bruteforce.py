"""Brute force, written from the definitions and sharing no code with the routers: the installation distance
by walking from each cell, and the optimal routes by enumerating every simple route (with branch and bound)
on tiny grids. The golden table (golden/golden.json) and the property tests check the routers against it."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

AXES = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
FREE = 6


def covering(scene, ijk):
    """The obstacles whose box contains the centre of cell ijk."""
    c = scene.cell
    return [o for o in scene.obstacles
            if all(o.min[a] - 1e-9 <= (ijk[a] + 0.5) * c <= o.max[a] + 1e-9 for a in range(3))]


def install_distance(scene) -> np.ndarray:
    """d(c) for a pipe one cell thick, from the issue's words: walk from c along each axis direction to the
    first blocked cell or room face; if that cell's obstacle kind (any obstacle covering it) or that face is a
    support, the free cells passed are a candidate; d is the least candidate capped at 64, else 64."""
    shape = scene.shape
    sup = set(scene.supports)
    face_ok = {0: "wall" in sup, 1: "wall" in sup, 2: "wall" in sup, 3: "wall" in sup, 4: "ceiling" in sup,
               5: "floor" in sup}
    blocked = {ijk: covering(scene, ijk) for ijk in np.ndindex(*shape)}
    d = np.zeros(shape, dtype=np.int64)
    for ijk in np.ndindex(*shape):
        if blocked[ijk]:
            continue
        best = 64
        for h, step in enumerate(AXES):
            n, c = 0, list(ijk)
            while True:
                c = [c[a] + step[a] for a in range(3)]
                if not all(0 <= c[a] < shape[a] for a in range(3)):
                    ok = face_ok[h]
                    break
                if blocked[tuple(c)]:
                    ok = any(o.kind in sup for o in blocked[tuple(c)])
                    break
                n += 1
            if ok:
                best = min(best, n)
        d[ijk] = best
    return d


def int_weights(w):
    fr = [Fraction(repr(float(v))) for v in (w.length, w.elbow, w.install)]
    den = math.lcm(*(f.denominator for f in fr))
    return [int(f * den) for f in fr], Fraction(1, den)


def optimal_routes(usable: np.ndarray, d: np.ndarray, start, end, weights, max_nodes: int = 3_000_000):
    """(cost in weights' units, set of (moves, elbows, install sum) of every optimal route), by depth-first
    enumeration of every simple route from start to end: no cell twice, never back into the start, the
    route ends on reaching the end cell, no first move against the start's heading, none into the end against
    its heading; elbows count changes of heading, from the start's to the end's. Pruned by cost so far plus
    w_length x the Manhattan distance left, which never prunes an optimal route. None when unreachable."""
    (wl, we, wi), unit = int_weights(weights)
    shape = usable.shape
    s, e = tuple(start.ijk), tuple(end.ijk)
    best = [None, set()]
    nodes = [0]
    visited = {s}

    def dfs(cell, heading, cost, n_moves, n_elbows, inst):
        nodes[0] += 1
        if nodes[0] > max_nodes:
            raise RuntimeError("too many routes to enumerate")
        # Moves towards the end first, straight on first among those: a good route is found early, so the
        # bound prunes more (the order changes nothing else: every route is still enumerated or pruned).
        order = sorted(range(6), key=lambda h: (sum(abs(cell[a] + AXES[h][a] - e[a]) for a in range(3)), h != heading))
        for h in order:
            step = AXES[h]
            if heading != FREE and h == (heading ^ 1):
                continue
            nb = (cell[0] + step[0], cell[1] + step[1], cell[2] + step[2])
            if not all(0 <= nb[a] < shape[a] for a in range(3)) or not usable[nb] or nb in visited:
                continue
            turn = int(heading != FREE and h != heading)
            c2 = cost + wl + we * turn + wi * int(d[nb])
            if nb == e:
                if end.heading != FREE and h == (end.heading ^ 1):
                    continue
                t2 = int(end.heading != FREE and h != end.heading)
                c2 += we * t2
                triple = (n_moves + 1, n_elbows + turn + t2, inst + int(d[nb]))
                if best[0] is None or c2 < best[0]:
                    best[0], best[1] = c2, {triple}
                elif c2 == best[0]:
                    best[1].add(triple)
                continue
            left = sum(abs(nb[a] - e[a]) for a in range(3))
            if best[0] is not None and c2 + wl * left > best[0]:
                continue
            visited.add(nb)
            dfs(nb, h, c2, n_moves + 1, n_elbows + turn, inst + int(d[nb]))
            visited.discard(nb)

    dfs(s, start.heading, wi * int(d[s]), 0, 0, int(d[s]))
    if best[0] is None:
        return None
    return float(best[0] * unit), best[1]


def _tree_fittings(edges, ports_side):
    """(elbows, tees, ok) of a tree given as edges (cell, cell); ports_side: cell -> the heading of its wall
    side (root: against its heading; terminal: its heading). ok is False for a cross or an end entered
    against a port's heading. From the issue's words: two collinear ends go straight on; a tee is three ends."""
    ends = {}
    for a, b in edges:
        h = AXES.index(tuple(b[i] - a[i] for i in range(3)))
        ends.setdefault(a, []).append(h)
        ends.setdefault(b, []).append(h ^ 1)
    for c, h in ports_side.items():
        ends.setdefault(c, []).append(h)
    elbows = tees = 0
    for e in ends.values():
        if len(set(e)) < len(e) or len(e) > 3:
            return 0, 0, False
        opposite = any(e[i] == (e[j] ^ 1) for i in range(len(e)) for j in range(i + 1, len(e)))
        if len(e) == 2:
            elbows += not opposite
        elif len(e) == 3:
            tees += 1
            elbows += not opposite
    return elbows, tees, True


def best_tree(usable, d, root, root_h, terminals, term_h, ints, banned=-1, bound=None):
    """The least cost of a tree from root to every terminal on a tiny grid, by enumerating every subtree that
    contains the root (each once: take the first frontier edge or leave it out for good), with branch and
    bound on length. Terminals and the root are leaves; no tee at a port; `banned`: a heading no edge may take
    from the root outwards. ints: (w_length, w_elbow, w_install, w_tee) integers. None if no tree."""
    wl, we, wi, wt = ints
    shape = usable.shape
    ports = {tuple(root), *map(tuple, terminals)}
    side = {}
    if root_h != FREE:
        side[tuple(root)] = root_h ^ 1
    for t, h in zip(terminals, term_h):
        if h != FREE:
            side[tuple(t)] = h
    need = set(map(tuple, terminals))
    best = [math.inf if bound is None else bound + 1]

    def nbrs(c):
        for h, s in enumerate(AXES):
            n = tuple(c[i] + s[i] for i in range(3))
            if h != banned and all(0 <= n[i] < shape[i] for i in range(3)) and usable[n]:
                yield n

    def visit(cells, edges, frontier, dsum):
        if wl * len(edges) + wi * dsum > best[0] - (best[0] != math.inf):
            return
        if not frontier:
            if not need <= cells:
                return
            deg = {}
            for a, b in edges:
                deg[a] = deg.get(a, 0) + 1
                deg[b] = deg.get(b, 0) + 1
            if any(deg.get(p, 0) != 1 for p in ports) or any(v == 1 for c, v in deg.items() if c not in ports):
                return
            e, t, ok = _tree_fittings(edges, side)
            if ok:
                cost = wl * len(edges) + we * e + wt * t + wi * sum(int(d[c]) for c in cells)
                best[0] = min(best[0], cost)
            return
        (a, b), rest = frontier[0], frontier[1:]
        visit(cells, edges, rest, dsum)  # leave this edge out for good
        if b in cells or (a in ports and a != tuple(root)) or (a == tuple(root) and edges):
            return
        new = [(b, n) for n in nbrs(b) if n not in cells]
        visit(cells | {b}, edges + [(a, b)], [f for f in rest if f[1] != b] + new, dsum + int(d[b]))

    r = tuple(root)
    visit({r}, [], [(r, n) for n in nbrs(r)], int(d[r]))
    return None if best[0] == math.inf or (bound is not None and best[0] > bound) else best[0]
