"""Branched networks: the minimum-cost tree from a root to its terminals on the (cell, heading) state space.

Two methods, one cost (pipetool.network: entering costs, elbows and tees, each cell's fitting read off the
directions of its ends):

- `exact`: Dreyfus-Wagner dynamic programming over terminal subsets. T[S][c, h] is the cheapest subtree
  below cell c, entered moving along h, that reaches the terminals of S; a subset's values come from
  splitting it at a tee into two smaller ones (`treekernels.tees`), then from passing on through cells
  (`treekernels.propagate`, a Dijkstra). States costing more than the fast tree are pruned. The DP is a
  relaxation (two subtrees could share a cell), so its value is a lower bound; when its tree shares no
  cell, which is the rule, that tree is the proven optimum. Time and memory grow as 3^k and 2^k per state:
  `auto` takes it up to EXACT_TERMINALS terminals.
- `fast`: grow the tree from the root by exact shortest paths from the whole tree (every cell and free
  direction a start, charged the change of its fitting) to the nearest terminal left; then improve it,
  re-routing each terminal's leaf branch to the rest of the tree while that lowers the cost. Its lower
  bound is the dearest terminal's optimal route from the root alone (valid while w_tee >= w_elbow, as in
  every preset: dropping branches from a tree never raises its cost then).
"""

from __future__ import annotations

import time
from typing import Optional, Sequence

import numpy as np

from ..network import DOWN, TreeCells, branch_order
from ..objective import Weights, integer_tee, integer_weights
from ..errors import ResourceError
from ..problem import PipeProblem, RouteResult
from ..scene import FREE
from . import treekernels as K
from .search import cell_cost_to_go, elbow_table

EXACT_TERMINALS = 4
"""`auto` solves networks of up to this many terminals exactly."""
DP_MOVE_STATES = 150_000
DP_MOVE_STATES_SMALL = 1_500_000
MOVE_MARGIN = 6
"""Key-vertex elimination re-joins the subtrees by the DP (over two or three groups) within the box around
the cells it removed, MOVE_MARGIN cells wider; where that box has more than DP_MOVE_STATES states
(DP_MOVE_STATES_SMALL for networks of up to EXACT_TERMINALS terminals, which have few such moves), one
after the other by shortest paths."""
IMPROVE_ROUNDS = 3
"""At most this many rounds of re-routing every leaf branch (a round that changes nothing ends it)."""
TREE_MODES = ("auto", "exact", "fast")
_ZERO_TABLE = np.zeros((27, 7, 7), dtype=np.int64)
EXACT_MAX_BYTES = 1_500_000_000
"""`auto` takes the exact DP only where its tables (12 bytes per state and terminal subset) fit in this, and
`exact` refuses a network whose tables do not."""
FALLBACK_TERMINALS = 8
"""Where the fast method finds no tree, the DP takes over up to this many terminals (if it fits)."""
WORK_BYTES_PER_STATE = 17
"""The fast method's per-state arrays (dist, par) and its cells' (goal ids, tree marks)."""


def exact_bytes(terminals: int, cells: int) -> int:
    """What the exact DP's tables take for a network of this many terminals on a grid of this many cells."""
    return 12 * (1 << terminals) * 6 * cells


def use_exact(mode: str, terminals: int, cells: int) -> bool:
    fits = exact_bytes(terminals, cells) <= EXACT_MAX_BYTES
    if mode == "exact" and not fits:
        raise ResourceError(f"--tree exact: a network of {terminals} terminals on {cells:,} cells needs "
                            f"{exact_bytes(terminals, cells) / 2**30:.1f} GiB of tables (the most is "
                            f"{EXACT_MAX_BYTES / 2**30:.1f} GiB); use --tree fast or auto")
    return mode == "exact" or (mode == "auto" and terminals <= EXACT_TERMINALS and fits)


def network_bytes_per_cell(terminals: int, cells: int, mode: str = "auto") -> int:
    """Peak bytes per grid cell of routing one network (memory_needed's share for it)."""
    work = 6 * WORK_BYTES_PER_STATE + 4 * terminals  # and each terminal's cell field
    return work + (exact_bytes(terminals, 1) if use_exact(mode, terminals, cells) else 0)


class _Grid:
    """A problem's grid with its one-cell border, flat: entering costs, ports, moves."""

    def __init__(self, problem: PipeProblem, weights: Weights, extra: Optional[np.ndarray]):
        self.wl, self.we, self.wi, _ = integer_weights(weights)
        self.wt = integer_tee(weights)
        nx, ny, nz = problem.usable.shape
        self.shape = (nx + 2, ny + 2, nz + 2)
        self.ny2, self.nz2 = ny + 2, nz + 2
        cost = self.wl + self.wi * problem.d.astype(np.int64)
        if extra is not None:
            cost = cost + np.asarray(extra, dtype=np.int64)
        enter = np.full(self.shape, -1, dtype=np.int64)
        enter[1:-1, 1:-1, 1:-1] = np.where(problem.usable, cost, -1)
        self.enter = enter.ravel()
        s = self.ny2 * self.nz2
        self.offs = np.array([s, -s, self.nz2, -self.nz2, 1, -1], dtype=np.int64)
        self.step = {int(o): h for h, o in enumerate(self.offs)}
        self.root = self.flat(problem.start.ijk)
        self.root_h = problem.start.heading
        self.terms = np.array([self.flat(t.ijk) for t in problem.terminals], dtype=np.int64)
        self.term_h = np.array([t.heading for t in problem.terminals], dtype=np.int64)
        self.port = np.zeros(self.enter.shape, dtype=np.bool_)
        self.port[self.root] = True
        self.port[self.terms] = True
        self.port_cells = {self.root, *self.terms.tolist()}
        self.term_index = {t: i for i, t in enumerate(self.terms.tolist())}
        self.banned = DOWN if problem.no_up else -1
        self.nstate = 6 * self.enter.size
        self.move_states = DP_MOVE_STATES_SMALL if len(self.terms) <= EXACT_TERMINALS else DP_MOVE_STATES

    def box_around(self, cells: Sequence[int], margin: int) -> "_Box":
        """The box of the padded grid around some flat cells, `margin` cells wider on every side."""
        f = np.asarray(list(cells), dtype=np.int64)
        ijk = np.stack([f // (self.ny2 * self.nz2), (f // self.nz2) % self.ny2, f % self.nz2], axis=1)
        lo = np.maximum(ijk.min(axis=0) - margin, 0)
        hi = np.minimum(ijk.max(axis=0) + margin + 1, np.array(self.shape))
        return _Box(self, lo, hi)

    def flat(self, ijk) -> int:
        return ((ijk[0] + 1) * self.ny2 + ijk[1] + 1) * self.nz2 + ijk[2] + 1

    def ijk(self, f: int) -> tuple[int, int, int]:
        i, r = divmod(int(f), self.ny2 * self.nz2)
        j, k = divmod(r, self.nz2)
        return i - 1, j - 1, k - 1


def _fit(g: _Grid, e: list[int]) -> int:
    """A cell's fitting cost from its ends (network's rule)."""
    if len(e) == 2:
        return g.we * (e[0] != (e[1] ^ 1))
    if len(e) == 3:
        return g.wt + g.we * (not (e[0] == (e[1] ^ 1) or e[0] == (e[2] ^ 1) or e[1] == (e[2] ^ 1)))
    return 0


class _Work:
    """Per-state work arrays, allocated once per network and left clean by every search; and each terminal's
    cell field (A*'s heuristic, made when first needed, with installation or congestion costs only: without,
    the Manhattan term is as good)."""

    def __init__(self, g: _Grid):
        self.g = g
        self.dist = np.full(g.nstate, K.INF, dtype=np.int64)
        self.par = np.empty(g.nstate, dtype=np.int64)
        self.goalid = np.full(g.enter.shape, -1, dtype=np.int64)
        self.intree = np.zeros(g.enter.shape, dtype=np.bool_)
        self.use_fields = bool((g.enter > g.wl).any())
        dt = np.int32 if int(g.enter.max()) * g.enter.size < np.iinfo(np.int32).max else np.int64
        self.fields = np.zeros((len(g.terms) if self.use_fields else 1, g.enter.size if self.use_fields else 1),
                               dtype=dt)
        self.made = np.zeros(len(g.terms), dtype=bool)
        self.bits = max(int(int(g.enter.max()) + 1).bit_length(), 1)
        self.sub: Optional[np.ndarray] = None

    def sub_field(self, goals: list[int], tree: list[int]) -> np.ndarray:
        """(1, cells): the cell field towards a subtree's cells (treekernels.goal_field)."""
        g = self.g
        if self.sub is None:
            self.sub = np.empty((1, g.enter.size), dtype=np.int64)
            self.stop = np.zeros(g.enter.shape, dtype=np.bool_)
        self.stop[tree] = True
        try:
            K.goal_field(g.enter, g.offs, self.goalid, np.asarray(goals, dtype=np.int64), self.stop, g.banned,
                         self.sub[0])
        finally:
            self.stop[tree] = False
        return self.sub

    def rows(self, aim: list[int]) -> np.ndarray:
        """The field rows of these terminals, made now where not yet."""
        if not self.use_fields or not aim:
            return np.zeros(0, dtype=np.int64)
        g = self.g
        for t in aim:
            if not self.made[t]:
                cell_cost_to_go(g.enter, g.shape, int(g.terms[t]), -1, self.bits, self.fields[t], g.banned)
                self.made[t] = True
        return np.array(aim, dtype=np.int64)


class _Tree:
    """A tree as a parent map over flat cells (the root's parent is -1)."""

    def __init__(self, g: _Grid, parent: Optional[dict] = None):
        self.g = g
        self.parent: dict[int, int] = {g.root: -1} if parent is None else dict(parent)

    def copy(self) -> "_Tree":
        return _Tree(self.g, self.parent)

    def ends(self, cells: Optional[dict] = None) -> dict[int, list[int]]:
        """Each cell's ends (headings to its neighbours, and a port's wall side)."""
        g = self.g
        parent = self.parent if cells is None else cells
        ends: dict[int, list[int]] = {c: [] for c in parent}
        for c, p in parent.items():
            if p >= 0 and p in ends:
                h = g.step[c - p]
                ends[p].append(h)
                ends[c].append(h ^ 1)
        if g.root_h != FREE and g.root in ends:
            ends[g.root].append(g.root_h ^ 1)
        for t, r in zip(g.terms.tolist(), g.term_h.tolist()):
            if t in ends and r != FREE:
                ends[t].append(r)
        return ends

    def cost(self) -> int:
        g = self.g
        total = int(g.enter[list(self.parent)].sum()) - g.wl  # every cell entered but the root
        return total + sum(_fit(g, e) for e in self.ends().values())

    def starts(self, last: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """Every state a new branch may enter from the tree, and what entering it costs: the change of the
        tree cell's fitting plus entering. Unless this is the `last` branch, none from the root straight into
        a terminal (the root takes one branch, and a terminal none: the tree could grow no further)."""
        g = self.g
        states, costs = [], []
        terms = set(g.terms.tolist())
        for v, e in self.ends().items():
            if v in terms or len(e) >= 3 or (v == g.root and len(e) >= (2 if g.root_h != FREE else 1)):
                continue
            old = _fit(g, e)
            for m in range(6):
                if m in e or m == g.banned:
                    continue
                u = v + int(g.offs[m])
                if g.enter[u] < 0 or u in self.parent or (v == g.root and not last and u in g.term_index):
                    continue
                if v == g.root:
                    delta = g.we * (m != g.root_h) if g.root_h != FREE else 0
                else:
                    delta = _fit(g, e + [m]) - old
                states.append(u * 6 + m)
                costs.append(delta + int(g.enter[u]))
        return np.array(states, dtype=np.int64), np.array(costs, dtype=np.int64)

    def search(self, w: _Work, goals: dict[int, np.ndarray], blocked: list[int], aim: Sequence[int] = (),
               last: bool = True):
        """Cheapest path from this tree to a goal cell (goals: cell -> what arriving along each heading adds
        in place of entering it; aim: terminal indices, when the goals are those terminals, for A*'s
        heuristic). Returns (the goal cell, the path's flat cells from the tree's cell), or None."""
        g = self.g
        states, costs = self.starts(last)
        if not len(states):
            return None
        cells = list(goals)
        gjoin = np.array([goals[c] for c in cells], dtype=np.int64).reshape(-1, 6)
        w.goalid[cells] = np.arange(len(cells))
        w.intree[blocked] = True
        try:
            aim = list(aim)
            if aim:
                hg, hgh, fields, rows = g.terms[aim], g.term_h[aim], w.fields, w.rows(aim)
            else:  # towards a subtree: its cell field (one goal row, a zero Manhattan part)
                # Arriving at a goal may pay less than nothing (a tee weight under the elbow weight): every
                # path arrives once, so all arrivals raised alike keep the search's order and its stopping
                # rule right, and the field (arrival 0) a lower bound.
                low = int(min(gjoin[gjoin < K.INF].min(initial=0), 0))
                gjoin = np.where(gjoin < K.INF, gjoin - low, gjoin)
                fields = w.sub_field(cells, list(self.parent))
                hg, hgh, rows = np.array([cells[0]], dtype=np.int64), np.array([FREE], dtype=np.int64), np.zeros(1, dtype=np.int64)
            found, s, _ = K.grow(g.enter, g.offs, states, costs, w.goalid, gjoin, g.port, w.intree, g.banned,
                                 g.we, 0 if not aim else g.wl, hg, hgh, elbow_table() if aim else _ZERO_TABLE,
                                 g.ny2, g.nz2, fields, rows, w.dist, w.par)
        finally:
            w.goalid[cells] = -1
            w.intree[blocked] = False
        if found < 0:
            return None
        path = []
        while s >= 0:
            path.append(s // 6)
            first = s
            s = int(w.par[s])
        path.append(path[-1] - int(g.offs[first % 6]))
        return cells[found], path[::-1]

    def terminal_goal(self, t: int) -> np.ndarray:
        g = self.g
        cell, r = int(g.terms[t]), int(g.term_h[t])
        out = np.full(6, K.INF, dtype=np.int64)
        for m in range(6):
            if m != g.banned and not (r != FREE and m == (r ^ 1)):
                out[m] = int(g.enter[cell]) + (g.we * (m != r) if r != FREE else 0)
        return out

    def grow(self, w: _Work, goals: list[int]) -> Optional[int]:
        """Connect the cheapest of `goals` (terminal indices) by an exact shortest path from the tree; returns
        its index, or None when none can be reached."""
        g = self.g
        spec = {int(g.terms[t]): self.terminal_goal(t) for t in goals}
        left = len(g.terms) - sum(1 for t in g.terms.tolist() if t in self.parent)
        got = self.search(w, spec, list(self.parent), goals, last=left <= 1)
        if got is None:
            return None
        cell, path = got
        for a, b in zip(path, path[1:]):
            self.parent[b] = a
        return next(t for t in goals if int(g.terms[t]) == cell)

    def children(self) -> dict[int, list[int]]:
        out: dict[int, list[int]] = {}
        for c, p in self.parent.items():
            if p >= 0:
                out.setdefault(p, []).append(c)
        return out

    def key_cells(self) -> list[int]:
        """The lower ends of the key paths: every terminal and tee (the root is the top of the tree)."""
        kids = self.children()
        return [c for c in self.parent if c != self.g.root and (len(kids.get(c, ())) != 1)]

    def _subtree(self, x: int, kids: dict) -> dict[int, int]:
        """Cell x's subtree as a parent map, x its top (-1)."""
        sub, todo = {x: -1}, [x]
        while todo:
            c = todo.pop()
            for k in kids.get(c, ()):
                sub[k] = c
                todo.append(k)
        return sub

    def _path_up(self, x: int, kids: dict) -> list[int]:
        """The cells strictly between x and the key cell (tee or root) above it."""
        interior, c = [], self.parent[x]
        while c != self.g.root and len(kids.get(c, ())) == 1:
            interior.append(c)
            c = self.parent[c]
        return interior

    def _down(self, c: int, kids: dict) -> tuple[int, list[int]]:
        """From a child c of a tee down to the next key cell: (that cell, the cells before it)."""
        path = []
        while c not in self.g.port_cells and len(kids.get(c, ())) == 1:
            path.append(c)
            c = kids[c][0]
        return c, path

    def attach(self, w: _Work, sub: dict[int, int]) -> bool:
        """Join a detached subtree (a parent map, its top -1) by the cheapest path from this tree to any cell
        of it that can take a branch, and hang it from there; False if none."""
        g = self.g
        if g.banned >= 0 and len(sub) > 1:
            return False  # re-hanging a subtree reverses some of its moves: not for drainage
        goals = self._joins(sub)
        if not goals:
            return False
        got = self.search(w, goals, list(self.parent) + list(sub),
                          [g.term_index[next(iter(sub))]] if len(sub) == 1 else ())
        if got is None:
            return False
        join, path = got
        for a, b in zip(path, path[1:]):
            self.parent[b] = a
        self._hang(sub, join)
        return True

    def exchange(self, w: _Work, x: int) -> Optional["_Tree"]:
        """The tree with the key path above cell x (up to the tee or root it leaves from) replaced by the
        cheapest path from the rest of the tree to x's subtree, joined anywhere on it; None if none."""
        kids = self.children()
        sub = self._subtree(x, kids)
        gone = set(self._path_up(x, kids)) | set(sub)
        rest = _Tree(self.g, {c: p for c, p in self.parent.items() if c not in gone})
        return rest if rest.attach(w, sub) else None

    def key_parent(self, x: int, kids: dict) -> int:
        """The key cell (tee or root) above cell x."""
        c = self.parent[x]
        while c != self.g.root and len(kids.get(c, ())) == 1:
            c = self.parent[c]
        return c

    def dissolve(self, tees: set, kids: dict) -> tuple["_Tree", list[dict[int, int]]]:
        """The tree without a connected set of tees and every key path at them: (the rest, with the root; the
        subtrees left hanging below, as parent maps)."""
        top = next(x for x in tees if self.key_parent(x, kids) not in tees)
        gone = set(self._path_up(top, kids))
        subs = []
        for x in tees:
            gone.add(x)
            for c in kids[x]:
                key, path = self._down(c, kids)
                gone |= set(path)
                if key not in tees:
                    sub = self._subtree(key, kids)
                    gone |= set(sub)
                    subs.append(sub)
        return _Tree(self.g, {c: p for c, p in self.parent.items() if c not in gone}), subs

    def eliminate(self, w: _Work, x: int, pair: bool = False) -> Optional["_Tree"]:
        """Key-vertex elimination: tee x (with pair, also the tee above it) and its key paths removed, the
        subtrees left joined again to the rest: exactly (the DP over them) within boxes of up to g.move_states
        states, else one after the other in the order that costs less; None if that fails."""
        kids = self.children()
        if len(kids.get(x, ())) != 2:
            return None
        tees = {x}
        if pair:
            y = self.key_parent(x, kids)
            if y == self.g.root:
                return None
            tees.add(y)
        rest, subs = self.dissolve(tees, kids)
        gone = [c for c in self.parent if c not in rest.parent and all(c not in sub for sub in subs)]
        box = self.g.box_around(gone + list(tees), MOVE_MARGIN)
        if box.nstate <= self.g.move_states:
            return rest.attach_exact(subs, self.cost(), box)
        if pair:
            return None
        best = None
        for a, b in ((0, 1), (1, 0)):
            trial = rest.copy()
            if trial.attach(w, dict(subs[a])) and trial.attach(w, dict(subs[b])):
                if best is None or trial.cost() < best.cost():
                    best = trial
        return best

    def eliminate_pair(self, w: _Work, x: int) -> Optional["_Tree"]:
        return self.eliminate(w, x, pair=True)

    def _joins(self, sub: dict[int, int]) -> dict[int, np.ndarray]:
        """For each cell of a detached subtree that can take a branch: what arriving along each heading adds
        in place of entering it (a new end there; a lone terminal: its port)."""
        g = self.g
        ends = self.ends(sub)
        goals: dict[int, np.ndarray] = {}
        for b, e in ends.items():
            if b in g.term_index:
                if len(sub) == 1:
                    goals[b] = self.terminal_goal(g.term_index[b])
                continue
            if len(e) != 2:
                continue
            out = np.full(6, K.INF, dtype=np.int64)
            old = _fit(g, e)
            for m in range(6):
                if (m ^ 1) not in e and m != g.banned:
                    out[m] = g.wl + _fit(g, e + [m ^ 1]) - old
            goals[b] = out
        return goals

    def attach_exact(self, subs: list[dict[int, int]], current: int, box: _Box) -> Optional["_Tree"]:
        """Join detached subtrees to this tree by the cheapest tree of new cells within `box` (the DP, _dp,
        with this tree as its root), hung from where it reaches them; None unless that costs less than
        `current`."""
        g = self.g
        if g.banned >= 0 and any(len(sub) > 1 for sub in subs):
            return None
        port = set(g.port_cells) | set(self.parent)
        fixed = self.cost()
        bases = []
        for sub in subs:
            port |= set(sub)
            fixed += int(g.enter[list(sub)].sum()) + sum(_fit(g, e) for e in self.ends(sub).values())
            # What the DP pays on arriving counts the join's edge (a lone terminal: its entering) again.
            fixed -= int(g.enter[next(iter(sub))]) if len(sub) == 1 else g.wl
            bases.append({b * 6 + h: int(v) - int(g.enter[b]) for b, join in self._joins(sub).items()
                          for h, v in enumerate(join) if v < K.INF})
        starts = self.starts()
        low = min(int(starts[1].min(initial=0)), 0)  # a start may pay less than nothing (tee under elbow)
        best, parent, reached = _dp(box, bases, port, starts, current - fixed - 1 - low)
        if best < 0 or parent is None or -1 in reached:
            return None
        out = _Tree(g, self.parent)
        for v, p in parent.items():
            if v not in out.parent:
                out.parent[v] = p
        for sub, join in zip(subs, reached):
            out._hang(sub, join)
        return out if out.valid() and out.cost() < current else None

    def _hang(self, sub: dict[int, int], join: int) -> None:
        """Add a detached subtree's cells, re-parented from its cell `join` (already in this tree)."""
        nbrs: dict[int, list[int]] = {b: [] for b in sub}
        for b, p in sub.items():
            if p >= 0:
                nbrs[b].append(p)
                nbrs[p].append(b)
        todo = [join]
        while todo:
            c = todo.pop()
            for nb in nbrs[c]:
                if nb not in self.parent:
                    self.parent[nb] = c
                    todo.append(nb)

    def branches(self) -> tuple:
        g = self.g
        parent = {g.ijk(c): (g.ijk(p) if p >= 0 else None) for c, p in self.parent.items()}
        return branch_order(parent, g.ijk(g.root), [g.ijk(t) for t in g.terms.tolist()])

    def valid(self) -> bool:
        return all(t in self.parent for t in self.g.terms.tolist())


def _fast(g: _Grid, w: _Work, rounds: int = IMPROVE_ROUNDS, starts: int = 1) -> Optional[_Tree]:
    """Grow by shortest paths to the nearest terminal left, then exchange key paths while the cost falls;
    with `starts` > 1, also with the first `starts` - 1 terminals forced first in turn, the best kept. Growing
    can run into a dead end (a terminal next to the root taken first leaves the root no room for another
    branch): then the next terminal is forced first, until one works or none does."""
    best_tree, best_cost = None, None
    firsts = [None] + list(range(len(g.terms)))
    for i, first in enumerate(firsts):
        if i >= max(starts, 1) and best_tree is not None:
            break
        tree = _improve(g, w, first, rounds)
        if tree is None:
            continue
        c = tree.cost()
        if best_cost is None or c < best_cost:
            best_tree, best_cost = tree, c
    return best_tree


def _improve(g: _Grid, w: _Work, first: Optional[int], rounds: int) -> Optional[_Tree]:
    tree = _Tree(g)
    left = list(range(len(g.terms)))
    if first is not None:
        if tree.grow(w, [first]) is None:
            return None
        left.remove(first)
    while left:
        got = tree.grow(w, left)
        if got is None:
            return None
        left.remove(got)
    best = tree.cost()
    for _ in range(rounds):
        changed = False
        for move in ("exchange", "eliminate", "eliminate_pair"):
            for x in tree.key_cells():
                if x not in tree.parent or x not in tree.key_cells():
                    continue  # an earlier move this round changed it
                trial = getattr(tree, move)(w, x)
                if trial is None or not trial.valid():
                    continue
                c = trial.cost()
                if c < best:
                    tree, best, changed = trial, c, True
        if not changed:
            break
    return tree


def _path_bound(g: _Grid, w: "_Work") -> int:
    """The dearest terminal's optimal route from the root, alone (through no port but its own)."""
    bound = 0
    for t in range(len(g.terms)):
        tree = _Tree(g)
        if tree.grow(w, [t]) is None:
            return -1
        bound = max(bound, tree.cost())
    return bound


class _Box:
    """A box of a grid as a grid of its own (one-cell border, blocked), for the DP's local moves: flat
    indices map both ways."""

    def __init__(self, g: _Grid, lo: Sequence[int], hi: Sequence[int]):
        self.g = g
        self.lo = np.array(lo, dtype=np.int64)  # in the padded grid's coordinates, hi exclusive
        size = np.array(hi, dtype=np.int64) - self.lo
        self.shape = tuple(int(v) + 2 for v in size)
        sub = np.full(self.shape, -1, dtype=np.int64)
        sub[1:-1, 1:-1, 1:-1] = g.enter.reshape(g.shape)[lo[0]:hi[0], lo[1]:hi[1], lo[2]:hi[2]]
        self.enter = sub.ravel()
        ny, nz = self.shape[1], self.shape[2]
        self.offs = np.array([ny * nz, -ny * nz, nz, -nz, 1, -1], dtype=np.int64)
        self.nstate = 6 * self.enter.size

    def local(self, f: int) -> int:
        """A padded-grid flat index here, or -1 outside the box."""
        g = self.g
        i, r = divmod(int(f), g.ny2 * g.nz2)
        j, k = divmod(r, g.nz2)
        a = np.array([i, j, k]) - self.lo + 1
        if (a < 1).any() or (a > np.array(self.shape) - 2).any():
            return -1
        return int((a[0] * self.shape[1] + a[1]) * self.shape[2] + a[2])

    def back(self, f: int) -> int:
        ny, nz = self.shape[1], self.shape[2]
        i, r = divmod(int(f), ny * nz)
        j, k = divmod(r, nz)
        a = np.array([i, j, k]) - 1 + self.lo
        return int((a[0] * self.g.ny2 + a[1]) * self.g.nz2 + a[2])


def _whole(g: _Grid) -> _Box:
    return _Box(g, (0, 0, 0), g.shape)


def _dp(space: _Box, bases: list[dict[int, int]], port_cells, roots: tuple[np.ndarray, np.ndarray],
        limit: int) -> tuple[int, Optional[dict], list[int]]:
    """Dreyfus-Wagner over len(bases) groups, in `space` (a box of the grid; indices in and out are the
    grid's). bases[q]: state -> what arriving there costs beyond entering the cell (a terminal: its port's
    elbow; a cell of a detached subtree: a new end there, in place of entering it). roots: the states a tree
    may start from and what starting there costs. port_cells: cells no path passes through. Returns (the
    least cost, -1 if none at most `limit`; the parent map of the new cells, None where the DP's best
    structure shares a cell; each group's cell reached)."""
    g = space.g
    k = len(bases)
    full = (1 << k) - 1
    T = np.full((full + 1, space.nstate), K.INF, dtype=np.int64)
    choice = np.full((full + 1, space.nstate), -1, dtype=np.int32)
    port = np.zeros(space.enter.shape, dtype=np.bool_)
    for c in port_cells:
        lc = space.local(c)
        if lc >= 0:
            port[lc] = True

    def loc(st: int) -> int:
        lc = space.local(st // 6)
        return -1 if lc < 0 else lc * 6 + st % 6

    for q, base in enumerate(bases):
        for st, v in base.items():
            ls = loc(st)
            if ls >= 0:
                T[1 << q, ls] = v
        K.propagate(space.enter, space.offs, T[1 << q], choice[1 << q], port, g.banned, g.we, limit)
    for S in sorted(range(1, full + 1), key=lambda s: bin(s).count("1")):
        if S & (S - 1):
            K.tees(space.enter, space.offs, T, choice, S, port, g.banned, g.we, g.wt, limit)
            K.propagate(space.enter, space.offs, T[S], choice[S], port, g.banned, g.we, limit)
    best, first = K.INF, -1
    for st, c in zip(*roots):
        ls = loc(int(st))
        if ls >= 0 and T[full, ls] < K.INF and c + T[full, ls] < best:
            best, first = int(c + T[full, ls]), ls
    if first < 0:
        return -1, None, []
    parent: dict[int, int] = {}
    reached = [-1] * k
    stack = [(full, first, first // 6 - int(space.offs[first % 6]))]
    while stack:
        S, st, p = stack.pop()
        v = st // 6
        if space.back(v) in parent:
            return best, None, reached
        parent[space.back(v)] = space.back(p)
        c = int(choice[S, st])
        if c < 0:
            reached[S.bit_length() - 1] = space.back(v)
            continue
        if c < K.TEE:
            stack.append((S, (v + int(space.offs[c])) * 6 + c, v))
            continue
        c -= K.TEE
        S1, m1, m2 = c // 36, (c % 36) // 6, c % 6
        stack.append((S1, (v + int(space.offs[m1])) * 6 + m1, v))
        stack.append((S ^ S1, (v + int(space.offs[m2])) * 6 + m2, v))
    return best, parent, reached


def _exact(g: _Grid, limit: int) -> tuple[Optional[_Tree], int]:
    """(the DP's tree, or None where its best structure shares a cell; the DP's value, a lower bound; -1 when
    no tree costs at most `limit`)."""
    tree = _Tree(g)
    bases = []
    for t in range(len(g.terms)):
        cell = int(g.terms[t])
        join = tree.terminal_goal(t)
        bases.append({cell * 6 + h: int(join[h]) - int(g.enter[cell]) for h in range(6) if join[h] < K.INF})
    states, costs = tree.starts()
    root_cost = int(g.enter[g.root]) - g.wl
    best, parent, _ = _dp(_whole(g), bases, g.port_cells, (states, costs), limit - root_cost)
    if best < 0:
        return None, -1
    if parent is None:
        return None, best + root_cost
    tree.parent.update(parent)
    return (tree if tree.valid() else None), best + root_cost


def solve_network(problem: PipeProblem, weights: Weights, extra: Optional[np.ndarray] = None,
                  limit: Optional[int] = None, mode: str = "auto", starts: int = 1) -> RouteResult:
    """Route a network (problem.terminals). The result's cells are a network.TreeCells; lower_bound is the
    DP's value (exact) or the path bound (fast), in the unit of integer_weights."""
    t0 = time.perf_counter()
    g = _Grid(problem, weights, extra)
    work = _Work(g)
    cells = int(np.prod(problem.usable.shape))
    exact = use_exact(mode, len(g.terms), cells)
    # The exact DP needs a tree's cost only to prune by, and its own tree is the rule: so the grown tree
    # first, unimproved, and the improvement rounds only where the DP's tree shares a cell.
    tree = _fast(g, work, rounds=0 if exact else IMPROVE_ROUNDS, starts=starts)
    if tree is None and not exact:
        # Growing ran into dead ends from every first terminal (cramped grids): the DP, where affordable,
        # settles whether there is a tree at all.
        exact = len(g.terms) <= FALLBACK_TERMINALS and exact_bytes(len(g.terms), cells) <= EXACT_MAX_BYTES
    if tree is None and not exact:
        return RouteResult(None, None, time.perf_counter() - t0, 0)
    cost = tree.cost() if tree is not None else None
    if exact:
        dp, value = _exact(g, cost if cost is not None else int(K.INF) - 1)
        bound = value if value >= 0 else None
        if dp is None and tree is not None:
            tree = _fast(g, work, starts=starts)
            cost = tree.cost()
        if dp is not None and (cost is None or dp.cost() <= cost):
            tree, cost = dp, dp.cost()
        if tree is None:
            return RouteResult(None, None, time.perf_counter() - t0, 0)
    else:
        bound = _path_bound(g, work) if g.wt >= g.we else None
    elapsed = time.perf_counter() - t0
    if limit is not None and cost > limit:
        return RouteResult(None, None, elapsed, 0)
    return RouteResult(TreeCells(tree.branches()), cost, elapsed, 0, lower_bound=bound)
