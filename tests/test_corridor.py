"""The large-grid search (solvers.corridor): exact against brute force and Dijkstra, on grids small enough to
check, by lowering the size at which find_route takes it; and on a scale scene against the room search."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pipetool.grid import Port, install_field
from pipetool.objective import (PRESETS, Weights, elbows, install_sum, integer_weights, level_runs, moves,
                                route_problems)
from pipetool.solvers import exact
from pipetool.solvers.exact import find_route

from conftest import assert_same_on_one_and_two_threads
from test_search import brute_force, random_case

SCALE = Path(__file__).resolve().parents[2] / "shared" / "data" / "scale"


@pytest.fixture(params=[0, 10**9], ids=["frozen", "on-demand"])
def corridor_everywhere(monkeypatch, request):
    """find_route's A* takes the corridor search on every grid, its backward search stopping right after it
    reaches the start, or answering every question."""
    monkeypatch.setattr(exact, "CORRIDOR_CELLS", 0)
    monkeypatch.setattr(exact, "CORRIDOR_INSTALL", True)
    monkeypatch.setattr(exact, "CORRIDOR_RESUME", request.param)


def _check(cells, start, end, usable, d, w, cost, extra=None):
    assert route_problems(cells, start, end, usable) == []
    wl, we, wi, _ = integer_weights(w)
    got = wl * moves(cells) + we * elbows(cells, start.heading, end.heading) + wi * install_sum(cells, d)
    if extra is not None:
        got += int(extra[tuple(cells[1:].T)].sum())
    assert got == cost


@pytest.mark.parametrize("shape", [(4, 3, 1), (3, 3, 2), (4, 2, 2), (5, 3, 1)])
def test_matches_brute_force_on_tiny_grids(shape, corridor_everywhere):
    rng = np.random.default_rng(100 + sum(shape))
    weights = list(PRESETS.values()) + [Weights(0.3, 2.0, 0.7), Weights(1.0, 0.25, 1.5)]
    checked = 0
    for _ in range(40):
        blocked, start, end = random_case(rng, shape)
        d = install_field(blocked)
        for w in weights:
            want, _ = brute_force(~blocked, d, start, end, w)
            got = find_route(~blocked, d, start, end, w, True)
            assert got.cost == want, (shape, w, start, end)
            if want is not None:
                checked += 1
                _check(got.cells, start, end, ~blocked, d, w, want)
    assert checked > 100


@settings(max_examples=80, deadline=None)
@given(seed=st.integers(0, 10**6), preset=st.sampled_from(list(PRESETS) + ["odd", "cheap elbows", "cheaper"]),
       clutter=st.floats(0.0, 0.45), congested=st.booleans(), no_up=st.booleans(),
       resume=st.sampled_from([0, 5, 10**9]), max_run=st.sampled_from([None, None, 1, 2, 4]),
       first=st.sampled_from([1, 10**9, 10**9]))
def test_equals_dijkstra_on_random_grids(seed, preset, clutter, congested, no_up, resume, max_run, first):
    """Walls with openings, random clutter, negotiation's extra costs, drainage that never rises: the
    corridor search's cost is Dijkstra's, and its route is valid and costs what it says; whether its backward
    search answers every question (resume unbounded) or stops right after reaching the start (0). With
    max_run (drainage with a min_slope), the run-limited search's. With first = 1 the corridor gives up at
    once and the room search routes."""
    rng = np.random.default_rng(seed)
    shape = tuple(int(v) for v in rng.integers(3, 12, size=3))
    blocked = rng.random(shape) < clutter
    for _ in range(int(rng.integers(0, 3))):  # a wall across x with one opening
        x = int(rng.integers(1, shape[0] - 1)) if shape[0] > 2 else 0
        hole = tuple(int(rng.integers(0, n)) for n in shape[1:])
        blocked[x] = True
        blocked[x, hole[0], hole[1]] = False
    start = Port(tuple(int(rng.integers(0, n)) for n in shape), int(rng.integers(7)))
    end = Port(tuple(int(rng.integers(0, n)) for n in shape), int(rng.integers(7)))
    if start.ijk == end.ijk:
        return
    blocked[start.ijk] = blocked[end.ijk] = False
    # Cheap elbows against length: the backward queue's f rises by several entering costs over one push.
    w = PRESETS.get(preset) or {"odd": Weights(0.7, 3.3, 0.45), "cheap elbows": Weights(0.9, 0.1, 0.0),
                                "cheaper": Weights(1.0, 0.025, 0.0)}[preset]
    d = install_field(blocked)
    extra = rng.integers(0, 40, size=shape).astype(np.int64) if congested else None
    no_up = no_up or max_run is not None
    kw = dict(no_up=no_up, extra=extra, max_run=max_run)
    want = find_route(~blocked, d, start, end, w, False, **kw)
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(exact, "CORRIDOR_CELLS", 0)
        mp.setattr(exact, "CORRIDOR_INSTALL", True)
        mp.setattr(exact, "CORRIDOR_RESUME", resume)
        mp.setattr(exact, "CORRIDOR_FIRST", first)
        got = find_route(~blocked, d, start, end, w, True, **kw)
        assert got.cost == want.cost
        if got.cost is not None:
            _check(got.cells, start, end, ~blocked, d, w, got.cost, extra)
            if no_up:
                assert (np.diff(got.cells[:, 2]) <= 0).all()
            if max_run is not None:
                assert max(level_runs(got.cells)) <= max_run
            # A limit at the optimum finds it; one below proves there is none.
            limit = got.cost
            assert find_route(~blocked, d, start, end, w, True, limit=limit, **kw).cost == limit
            assert find_route(~blocked, d, start, end, w, True, limit=limit - 1, **kw).cells is None


def test_scale_room_against_the_room_search():
    """The 1 M-cell scale room: the same optimum as the room search, expanding little more than the route."""
    from pipetool.objective import parse_weights
    from pipetool.problem import SceneProblems
    from pipetool.scene import load_scene

    path = SCALE / "box1M_1.yaml"
    if not path.exists():
        pytest.skip(f"{path} not found (../shared/data beside the checkout)")
    problem = SceneProblems(load_scene(path)).problem(0)
    w = parse_weights("length=1,elbow=5,install=0")
    args = (problem.usable, problem.d, problem.start, problem.end, w, True)
    big = find_route(*args)
    assert problem.usable.size > exact.CORRIDOR_CELLS
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(exact, "CORRIDOR_CELLS", 10**12)
        room = find_route(*args)
    assert big.cost == room.cost == 287
    assert big.expanded < 2 * len(big.cells) < room.expanded / 100
    _check(big.cells, problem.start, problem.end, problem.usable, problem.d, w, big.cost)


def test_cheap_elbows_keep_the_backward_queue_exact(corridor_everywhere):
    """With elbows cheap against length the backward search's f rises by several entering costs over one
    push (its bound from the start goes round through a neighbouring line of a projection): a bucket queue
    sized for less aliased, and these cases, found by a random search, got routes 1-2 units too dear."""
    checked = 0
    for seed in (1, 2):
        rng = np.random.default_rng(seed)
        while checked < 25 * seed:
            shape = tuple(int(v) for v in rng.integers(4, 16, size=3))
            blocked = rng.random(shape) < rng.uniform(0, 0.35)
            start = Port(tuple(int(rng.integers(0, k)) for k in shape), int(rng.integers(7)))
            end = Port(tuple(int(rng.integers(0, k)) for k in shape), int(rng.integers(7)))
            if start.ijk == end.ijk:
                continue
            blocked[start.ijk] = blocked[end.ijk] = False
            w = [Weights(0.9, 0.1, 0.0), Weights(1.0, 0.025, 0.0), Weights(0.7, 0.3, 0.0)][int(rng.integers(3))]
            d = install_field(blocked)
            with pytest.MonkeyPatch.context() as mp:
                mp.setattr(exact, "CORRIDOR_CELLS", 10**12)
                want = find_route(~blocked, d, start, end, w, False).cost
            assert find_route(~blocked, d, start, end, w, True).cost == want, (seed, shape, start, end, w)
            checked += 1


def test_storey_drainage_rules_are_exact(monkeypatch):
    """The room search's rules for grids over CELL_H_FIRST cells, lowered to every grid: drainage there is
    guided by the never-rising route's cell field, which over a move down can rise by far more than one
    entering cost. A bucket queue sized for one aliased, and these cases (found by a random search against
    Dijkstra) got routes a third too dear; every one must now cost Dijkstra's."""
    monkeypatch.setattr(exact, "CELL_H_FIRST", 0)
    checked = 0
    for seed, cases in ((1, 600), (2, 1200)):
        rng = np.random.default_rng(seed)
        n = 0
        while n < cases:
            shape = tuple(int(v) for v in rng.integers(3, 12, size=3))
            blocked = rng.random(shape) < rng.uniform(0, 0.4)
            start = Port(tuple(int(rng.integers(0, k)) for k in shape), int(rng.integers(7)))
            end = Port(tuple(int(rng.integers(0, k)) for k in shape), int(rng.integers(7)))
            if start.ijk == end.ijk or start.ijk[2] < end.ijk[2]:
                continue
            blocked[start.ijk] = blocked[end.ijk] = False
            w = list(PRESETS.values())[int(rng.integers(3))]
            d = install_field(blocked)
            max_run = [None, 1, 2, 3][int(rng.integers(4))]
            want = find_route(~blocked, d, start, end, w, False, no_up=True, max_run=max_run).cost
            got = find_route(~blocked, d, start, end, w, True, no_up=True, max_run=max_run).cost
            assert got == want, (seed, n, shape, start, end, w, max_run)
            n += 1
            checked += want is not None
    assert checked > 500


@pytest.mark.parametrize("preset", ["length+elbow", "length+elbow+install"])
def test_kept_backward_searches_stay_exact_and_blind_to_threads(monkeypatch, preset):
    """A pipe's later searches resume a copy of its first search's backward search (on its grid with nothing
    placed): each returns the optimum of its own grid (against a fresh corridor search and the room search),
    and the layouts are the same on one thread and two."""
    from pipetool.generate import GenConfig, generate_room

    monkeypatch.setattr(exact, "CORRIDOR_CELLS", 0)
    monkeypatch.setattr(exact, "CORRIDOR_INSTALL", True)
    real = exact.find_route
    resumed = []

    def spy(free, d, start, end, weights, heuristic=True, **kw):
        got = real(free, d, start, end, weights, heuristic, **kw)
        kept = kw.get("kept")
        if kept is not None and kept.get() is not None and kw.get("max_run") is None and free is not kw.get("lone"):
            resumed.append(((free, d, start, end, weights, heuristic), kw, got))
        return got
    monkeypatch.setattr(exact, "find_route", spy)
    w = PRESETS[preset]
    for seed in (3, 4):
        scene = generate_room(seed, 0, GenConfig(pipes=10, size=(4.0, 3.0, 3.0)))
        assert_same_on_one_and_two_threads(monkeypatch, scene, w, seed)
    assert len(resumed) > 5 and sum(got.cells is not None for _, _, got in resumed) > 2
    # Checked after the routing, which patching the module while a search ahead runs would disturb.
    for args, kw, got in resumed:
        fresh = real(*args, **{**kw, "kept": None})
        with pytest.MonkeyPatch.context() as mp:
            mp.setattr(exact, "CORRIDOR_CELLS", 10**12)
            room = real(*args, **{**kw, "kept": None})
        assert got.cost == fresh.cost == room.cost
        if got.cells is not None:
            free, d, start, end, weights, _ = args
            _check(got.cells, start, end, free, d, weights, got.cost - integer_weights(weights)[2] * int(d[start.ijk]),
                   kw.get("extra"))


def test_the_pipes_that_keep_a_search_do_not_depend_on_the_order_they_come_in():
    """Under KeptSearches' cap the pipes that keep their search are the longest run of indices that fits,
    whatever order the threads deliver them in (a later pipe must not take the room a dropped one left)."""
    import itertools

    from pipetool.problem import KeptSearches

    sizes = {0: 5, 1: 3, 2: 1, 3: 0, 4: 2}
    for limit in range(0, 13):
        want = set()
        total = 0
        for n in sorted(sizes):
            if total + sizes[n] > limit:
                break
            total += sizes[n]
            want.add(n)
        for order in itertools.permutations(sizes):
            store = KeptSearches(limit)
            for n in order:
                store.put(n, ("state", n), sizes[n])
            assert {n for n in sizes if store.get(n) is not None} == want, (limit, order)
