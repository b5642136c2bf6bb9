"""The exact routers: brute force on tiny grids, A* against Dijkstra, the heuristic's properties."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pipetool.objective import PRESETS, Weights, integer_weights
from pipetool.generate import GenConfig, generate_room
from pipetool.grid import STEP, Port, blocked_grid, install_field, pipe_ports
from pipetool.objective import elbows, install_sum, move_headings, moves, route_problems
from pipetool.scene import FREE
from pipetool.solvers.exact import elbow_table, find_route


def brute_force(usable, d, start: Port, end: Port, w: Weights):
    """(minimum integer cost, fewest elbows among the routes of that cost) over every simple path, by
    depth-first enumeration; (None, None) when the end cannot be reached."""
    wl, we, wi, _ = integer_weights(w)
    shape = usable.shape
    best = [None]
    seen = {start.ijk}

    def dfs(cell, heading, cost, turns):
        if cell == end.ijk:
            if end.heading == FREE or heading != (end.heading ^ 1):
                last = int(end.heading != FREE and heading != end.heading)
                key = (cost + we * last, turns + last)
                if best[0] is None or key < best[0]:
                    best[0] = key
            return
        for h in range(6):
            if heading != FREE and h == (heading ^ 1):
                continue
            nb = (cell[0] + int(STEP[h][0]), cell[1] + int(STEP[h][1]), cell[2] + int(STEP[h][2]))
            if not all(0 <= nb[a] < shape[a] for a in range(3)) or not usable[nb] or nb in seen:
                continue
            seen.add(nb)
            turn = int(heading != FREE and h != heading)
            dfs(nb, h, cost + wl + wi * int(d[nb]) + we * turn, turns + turn)
            seen.discard(nb)

    dfs(start.ijk, start.heading, wi * int(d[start.ijk]), 0)
    return best[0] if best[0] is not None else (None, None)


def random_port(rng, shape, is_start: bool) -> Port:
    """On a random face (heading its inward normal at a start, outward at an end), or inside with a random
    heading or a free one."""
    ijk = [int(rng.integers(0, n)) for n in shape]
    if rng.random() < 0.6:
        axis, side = int(rng.integers(3)), int(rng.integers(2))
        ijk[axis] = 0 if side == 0 else shape[axis] - 1
        inward = 2 * axis + side
        return Port(tuple(ijk), inward if is_start else inward ^ 1)
    return Port(tuple(ijk), int(rng.integers(7)))


def random_case(rng, shape):
    blocked = rng.random(shape) < 0.2
    while True:
        start, end = random_port(rng, shape, True), random_port(rng, shape, False)
        if start.ijk != end.ijk:
            break
    blocked[start.ijk] = blocked[end.ijk] = False
    return blocked, start, end


@pytest.mark.parametrize("shape", [(4, 3, 1), (3, 3, 2), (4, 2, 2), (5, 3, 1)])
def test_matches_brute_force_on_tiny_grids(shape):
    rng = np.random.default_rng(sum(shape))
    weights = list(PRESETS.values()) + [Weights(0.3, 2.0, 0.7), Weights(1.0, 0.25, 1.5)]
    checked = 0
    for _ in range(40):
        blocked, start, end = random_case(rng, shape)
        d = install_field(blocked)
        for w in weights:
            want, fewest = brute_force(~blocked, d, start, end, w)
            for method in ("astar", "dijkstra"):
                got = find_route(~blocked, d, start, end, w, method == "astar")
                assert got.cost == want, (shape, w, method, start, end)
                if want is not None:
                    checked += 1
                    c = got.cells
                    assert route_problems(c, start, end, ~blocked) == []
                    wl, we, wi, _ = integer_weights(w)
                    e = elbows(c, start.heading, end.heading)
                    assert wl * moves(c) + we * e + wi * install_sum(c, d) == want
                    if method == "dijkstra":  # among the cheapest routes, Dijkstra returns the fewest elbows
                        assert e == fewest, (shape, w, start, end)
    assert checked > 100


@settings(max_examples=12, deadline=None)
@given(seed=st.integers(0, 10**6), preset=st.sampled_from(list(PRESETS)), clutter=st.integers(0, 2))
def test_astar_equals_dijkstra_on_generated_rooms(seed, preset, clutter):
    scene = generate_room(seed, 0, GenConfig(ducts=clutter, equipment=clutter, partitions=clutter))
    blocked = blocked_grid(scene)
    d = install_field(blocked)
    start, end = pipe_ports(scene, scene.pipes[0])
    a = find_route(~blocked, d, start, end, PRESETS[preset], True)
    b = find_route(~blocked, d, start, end, PRESETS[preset], False)
    assert a.cost == b.cost and a.cost is not None
    assert a.expanded <= b.expanded
    for r in (a, b):
        assert route_problems(r.cells, start, end, ~blocked) == []


def test_unreachable_end():
    blocked = np.zeros((5, 3, 3), dtype=bool)
    blocked[2] = True
    d = install_field(blocked)
    for method in ("astar", "dijkstra"):
        r = find_route(~blocked, d, Port((0, 1, 1), 0), Port((4, 1, 1), 0), PRESETS["length"], method == "astar")
        assert r.cells is None and r.cost is None


def test_heap_and_bucket_queues_agree(monkeypatch):
    from pipetool.solvers import exact

    rooms = [generate_room(7, i, GenConfig(ducts=1)) for i in range(3)]
    runs = {}
    for mode in ("buckets", "heap"):
        if mode == "heap":  # no f-spread fits in zero bits: every search falls back to the binary heap
            monkeypatch.setattr(exact, "MAX_BUCKET_BITS", 0)
        for i, scene in enumerate(rooms):
            blocked = blocked_grid(scene)
            d = install_field(blocked)
            start, end = pipe_ports(scene, scene.pipes[0])
            wl, we, wi, _ = integer_weights(PRESETS["length+elbow+install"])
            bits = exact._bucket_bits(wl, we, wi, int(d.max()), elbow_table())
            assert (bits > 0) == (mode == "buckets")
            for method in ("astar", "dijkstra"):
                runs[mode, i, method] = find_route(~blocked, d, start, end, PRESETS["length+elbow+install"], method == "astar")
    for (mode, i, method), r in runs.items():
        assert r.cost == runs["buckets", i, method].cost == runs["heap", i, "dijkstra"].cost


def test_elbow_heuristic_is_consistent():
    """h(s) <= w_elbow * [turn] + h(s') for every move, and h is 0 at the end with the right heading."""
    t = elbow_table()
    for code, need in enumerate(itertools.product((-1, 0, 1), repeat=3)):
        for h in range(6):
            for r in range(7):
                assert t[code, h, r] < 99
                for m in range(6):
                    if m == (h ^ 1):
                        continue
                    # Moving one cell along m changes need on m's axis: from +1 it may stay or become 0, etc.
                    a, sign = m // 2, (1 if m % 2 == 0 else -1)
                    for after in {need[a] - sign, need[a]} if need[a] == sign else {need[a] if need[a] else -sign}:
                        if after not in (-1, 0, 1):
                            continue
                        n2 = list(need)
                        n2[a] = after
                        code2 = (n2[0] + 1) * 9 + (n2[1] + 1) * 3 + (n2[2] + 1)
                        assert t[code, h, r] <= int(m != h) + t[code2, m, r]
    assert t[13, 0, 0] == 0 and t[13, 0, 2] == 1 and t[13, 0, FREE] == 0


def test_reverse_cost_field_is_the_exact_cost_to_go():
    """From random states (cell, heading), the field's cost-to-go equals A* started there."""
    from pipetool.solvers.exact import reverse_cost_field

    for seed in range(3):
        scene = generate_room(seed, 5)
        blocked = blocked_grid(scene)
        d = install_field(blocked)
        _, end = pipe_ports(scene, scene.pipes[0])
        w = PRESETS["length+elbow+install"]
        wl, we, wi, _ = integer_weights(w)
        R = reverse_cost_field(~blocked, d, end, w)
        rng = np.random.default_rng(seed)
        free = np.argwhere(~blocked)
        for _ in range(15):
            c = tuple(int(v) for v in free[rng.integers(len(free))])
            h = int(rng.integers(6))
            if c == end.ijk:
                continue
            ctg = min(R[c + (m ^ 1,)] + we * (m != h) for m in range(6) if m != (h ^ 1) and R[c + (m ^ 1,)] >= 0)
            want = find_route(~blocked, d, Port(c, h), end, w, True).cost
            # The field charges the cells from c back to before the end; A* charges c itself to the end.
            assert ctg + wi * int(d[end.ijk]) == want


def _brute_slope(free, d, start, end, w, max_run):
    """Least cost over every simple path that never rises and runs at most max_run cells level between moves
    down."""
    from pipetool.objective import integer_weights

    wl, we, wi, _ = integer_weights(w)
    steps = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    best = [None]

    def rec(c, hd, run, g, seen):
        if c == end.ijk:
            if end.heading == FREE or hd != (end.heading ^ 1):
                t = 0 if end.heading == FREE or hd == end.heading else we
                best[0] = g + t if best[0] is None else min(best[0], g + t)
            return
        for m, s in enumerate(steps):
            if m == 4 or (hd != FREE and m == (hd ^ 1)):
                continue
            n = (c[0] + s[0], c[1] + s[1], c[2] + s[2])
            r2 = 0 if m == 5 else run + 1
            if r2 > max_run or n in seen or not all(0 <= n[a] < free.shape[a] for a in range(3)) or not free[n]:
                continue
            rec(n, m, r2, g + wl + wi * int(d[n]) + (we if hd != FREE and m != hd else 0), seen | {n})

    rec(start.ijk, start.heading, 0, wi * int(d[start.ijk]), {start.ijk})
    return best[0]


def drain_case(rng, shape):
    """A random grid with two free cells, the start not below the end, and its installation distances."""
    free = rng.random(shape) > 0.2
    a, b = rng.choice(free.size, 2, replace=False)
    s, e = (tuple(int(v) for v in np.unravel_index(x, shape)) for x in (a, b))
    s, e = (e, s) if s[2] < e[2] else (s, e)
    free[s] = free[e] = True
    return free, s, e, install_field(~free)


def test_min_slope_search_matches_brute_force():
    """The run-limited drainage search (labels with a level-run counter) against enumeration of every simple
    path, with both queues' methods, random grids, headings, weights and run limits."""
    from pipetool.objective import level_runs

    rng = np.random.default_rng(3)
    shape = (4, 3, 4)
    for t in range(90):
        free, s, e, d = drain_case(rng, shape)
        w = (PRESETS["length"], PRESETS["length+elbow+install"], Weights(1, 3, 2))[t % 3]
        max_run = int(rng.integers(1, 4))
        hs, he = int(rng.integers(0, 7)), int(rng.integers(0, 7))
        start, end = Port(s, FREE if hs == 4 else hs), Port(e, he)
        want = _brute_slope(free, d, start, end, w, max_run)
        for method in ("astar", "dijkstra"):
            r = find_route(free, d, start, end, w, method == "astar", no_up=True, max_run=max_run)
            assert r.cost == want, (t, method)
            if r.cells is not None:
                assert 4 not in move_headings(r.cells) and max(level_runs(r.cells)) <= max_run


def test_no_route_pays_for_loading_a_kernel():
    """A PipeProblem's arrays are read-only, a numba type of their own: start-up loads those specializations
    too, so a timed route never compiles or loads one (its time_s would include it)."""
    from pipetool.generate import generate_room
    from pipetool.problem import SceneProblems
    from pipetool.solvers import exact
    from pipetool.solvers.exact import AStar, Dijkstra

    problem = SceneProblems(generate_room(0, 4)).problem(0)
    exact._warm()
    exact._warm(np.int64)
    before = {k: len(k.signatures) for k in (exact._enter_costs, exact.search)}
    for solver in (AStar(), Dijkstra()):
        assert solver.solve(problem, PRESETS["length+elbow+install"]).cells is not None
    assert {k: len(k.signatures) for k in before} == before


@settings(max_examples=15, deadline=None)
@given(st.integers(0, 10**6))
def test_cell_cost_to_go_is_a_consistent_lower_bound(seed):
    """A*'s cell field: exact (against scipy's Dijkstra on the cell graph) where it settled, a lower bound
    everywhere, and consistent on every edge, so that A* with it stays exact."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import dijkstra

    from pipetool.generate import generate_room
    from pipetool.problem import SceneProblems
    from pipetool.solvers import exact
    from pipetool.solvers.search import cell_cost_to_go

    rng = np.random.default_rng(seed)
    p = SceneProblems(generate_room(int(rng.integers(1000)), 11, GenConfig(size=(4.0, 3.0, 2.8)))).problem(0)
    wl, we, wi, _ = integer_weights(PRESETS["length+elbow+install"])
    shape = tuple(n + 2 for n in p.usable.shape)
    enter = np.empty(shape, dtype=np.int32)
    dmax, _ = exact._enter_costs(p.usable, p.d, exact._NO_EXTRA, False, wl, wi, enter)
    _, ny2, nz2 = shape
    flat = lambda ijk: ((ijk[0] + 1) * ny2 + ijk[1] + 1) * nz2 + ijk[2] + 1  # noqa: E731
    s, e = flat(p.start.ijk), flat(p.end.ijk)
    h = np.empty(enter.size, dtype=np.int64)
    cell_cost_to_go(enter.ravel(), shape, e, s, max(int(wl + wi * dmax + 1).bit_length(), 1), h, -1)
    ent = enter.ravel().astype(np.int64)
    free = np.flatnonzero(ent >= 0)
    offs = np.array([ny2 * nz2, -ny2 * nz2, nz2, -nz2, 1, -1])
    rows, cols, w = [], [], []
    for o in offs:  # backwards: from u to its neighbour v, paying enter[u]
        v = free + o
        ok = ent[v] >= 0
        rows.append(free[ok]), cols.append(v[ok]), w.append(ent[free[ok]])
        assert (h[v[ok]] <= ent[free[ok]] + h[free[ok]]).all()  # consistent on every edge
    g = coo_matrix((np.concatenate(w), (np.concatenate(rows), np.concatenate(cols))), shape=(ent.size,) * 2).tocsr()
    exact_h = dijkstra(g, indices=e)
    reach = np.isfinite(exact_h[free])
    assert (h[free][reach] <= exact_h[free][reach] + 1e-9).all()  # a lower bound
    settled = h[free] < h[s]
    assert np.allclose(h[free][settled & reach], exact_h[free][settled & reach])  # exact where settled
    assert h[s] == exact_h[s]


@pytest.mark.parametrize("budget", [0, 40])
def test_storey_rules_keep_the_optimum(budget, monkeypatch):
    """On grids over CELL_H_FIRST cells (here lowered to 0) A* first searches without the cell field, within
    a budget of expansions (0: always over it; 40: either way), and drainage takes its own never-rising cell
    field, also in the run-limited search: the costs are still the brute-force optimum."""
    from pipetool.solvers import exact

    monkeypatch.setattr(exact, "CELL_H_FIRST", 0)
    monkeypatch.setattr(exact, "CELL_H_MIN_BUDGET", budget)
    monkeypatch.setattr(exact, "CELL_H_BUDGET_DIV", 10**9)
    rng = np.random.default_rng(7)
    shape = (4, 3, 4)
    for t in range(60):
        free, s, e, d = drain_case(rng, shape)
        w = (PRESETS["length+elbow+install"], Weights(1, 3, 2))[t % 2]
        hs, he = int(rng.integers(0, 7)), int(rng.integers(0, 7))
        start, end = Port(s, FREE if hs == 4 else hs), Port(e, he)
        max_run = int(rng.integers(1, 4)) if t % 3 else None
        if max_run:
            want = _brute_slope(free, d, start, end, w, max_run)
        else:  # Dijkstra takes no cell field
            want = find_route(free, d, start, end, w, False, no_up=True).cost
        r = find_route(free, d, start, end, w, True, no_up=True, max_run=max_run)
        assert r.cost == want, t
        plain = find_route(free, d, start, end, w, True)  # not drainage: the budgeted first search
        assert plain.cost == find_route(free, d, start, end, w, False).cost, t
