"""The learned router beyond its training rooms (issue 15): features read around the cell, the guide, the
beam decoder, --fallback, the training rooms."""

from __future__ import annotations

from collections import deque

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from pipetool.grid import MAX_INSTALL, STEP, free_runs, support_runs
from pipetool.objective import PRESETS, int_route_cost, integer_weights, route_problems
from pipetool.problem import SceneProblems
from pipetool.rl.env import RoutingTask
from pipetool.rl.features import (GUIDE_BLOCK, GUIDE_BLOCK_OLD, _segment_free, cell_guide_field, free_run_at,
                                  guide_field,
                                  guide_shape, obs_size,
                                  support_run_at)
from pipetool.rl.modelfile import load_policy
from pipetool.rl.policy import NumpyPolicy, beam_route, greedy_route
from pipetool.rl.rooms import MAX_SIDE, training_room
from pipetool.rl.solver import SHIPPED_MODELS, LearnedSolver
from pipetool.scene import scene_from_dict

from conftest import tiny_scene

grids = st.tuples(st.integers(1, 7), st.integers(1, 7), st.integers(1, 7), st.integers(0, 2**31 - 1),
                  st.floats(0.0, 0.6))


def _grid(shape, seed, density):
    rng = np.random.default_rng(seed)
    return rng.random(shape) < density, rng


@settings(max_examples=60, deadline=None)
@given(g=grids)
def test_runs_walked_from_the_cell_equal_the_whole_grid_sweeps(g):
    *shape, seed, density = g
    blocked, rng = _grid(tuple(shape), seed, density)
    support = blocked & (rng.random(blocked.shape) < 0.5)
    faces = rng.random(6) < 0.5
    runs = free_runs(blocked)
    sruns = support_runs(blocked, support, tuple(bool(f) for f in faces))
    for c in zip(*np.nonzero(~blocked)):
        for m in range(6):
            assert free_run_at(blocked, *c, m, 32) == min(runs[m][c], 32)
            assert support_run_at(blocked, support, faces, *c, m, MAX_INSTALL) == sruns[m][c]


@settings(max_examples=40, deadline=None)
@given(g=grids, data=st.data())
def test_segment_test_is_any_obstacle_on_the_segment(g, data):
    *shape, seed, density = g
    blocked, _ = _grid(tuple(shape), seed, density)
    axis = data.draw(st.integers(0, 2))
    a0, a1 = data.draw(st.integers(0, shape[axis] - 1)), data.draw(st.integers(0, shape[axis] - 1))
    others = [a for a in range(3) if a != axis]
    u, v = data.draw(st.integers(0, shape[others[0]] - 1)), data.draw(st.integers(0, shape[others[1]] - 1))
    idx = [0, 0, 0]
    idx[others[0]], idx[others[1]] = u, v
    line = [blocked[tuple(idx[:axis] + [t] + idx[axis + 1:])] for t in range(min(a0, a1), max(a0, a1) + 1)]
    assert _segment_free(blocked, axis, a0, a1, u, v) == (not any(line))


def _block_bfs(usable, end, k):
    """Breadth-first block steps from the end's block over open blocks, written from the definition."""
    shape = guide_shape(usable.shape, k)
    open_ = np.zeros(shape, bool)
    for b in np.ndindex(*shape):
        open_[b] = usable[b[0] * k:(b[0] + 1) * k, b[1] * k:(b[1] + 1) * k, b[2] * k:(b[2] + 1) * k].all()
    D = np.zeros(shape, np.int64)
    e = tuple(c // k for c in end)
    D[e] = 1
    q = deque([e])
    while q:
        b = q.popleft()
        for m in range(6):
            n = tuple(np.array(b) + STEP[m])
            if all(0 <= n[a] < shape[a] for a in range(3)) and D[n] == 0:
                D[n] = D[b] + 1
                if open_[n]:
                    q.append(n)
    return D


@settings(max_examples=40, deadline=None)
@given(g=grids, data=st.data())
def test_guide_is_block_breadth_first_search(g, data):
    *shape, seed, density = g
    shape = tuple(2 * s + data.draw(st.integers(0, 1)) for s in shape)  # odd sizes: partial blocks at the edge
    blocked, _ = _grid(shape, seed, density / 4)
    usable = ~blocked
    s = tuple(data.draw(st.integers(0, n - 1)) for n in shape)
    e = tuple(data.draw(st.integers(0, n - 1)) for n in shape)
    k = data.draw(st.sampled_from([GUIDE_BLOCK, GUIDE_BLOCK_OLD]))  # cells (today's models) or 2-cell blocks
    gs = guide_shape(shape, k)
    D = np.zeros(gs, np.int32)
    state = np.zeros(gs, np.int8)
    slack = data.draw(st.sampled_from([1e9, 1.5, 1.0]))
    start = guide_field(usable, *s, *e, k, slack, D, state, np.empty(D.size, np.int64))
    if slack == 1e9:
        assert np.array_equal(D, _block_bfs(usable, e, k))
    if k == 1:  # the kernel for cells gives the same values and stops at the same place
        D1 = np.zeros(gs, np.int32)
        assert cell_guide_field(usable, *s, *e, slack, D1, np.empty(D1.size, np.int32)) == start
        assert np.array_equal(D1, D)


@pytest.mark.parametrize("k", [GUIDE_BLOCK, GUIDE_BLOCK_OLD])
def test_guide_work_grows_with_the_route_not_the_room(k):
    """The same ports, 3 m apart, in empty rooms of 30 x 30 and 60 x 60 m: the guide tests the same blocks."""
    touched = []
    for side in (300, 600):
        usable = np.ones((side, side, 40), bool)
        gs = guide_shape(usable.shape, k)
        D = np.zeros(gs, np.int32)
        state = np.zeros(gs, np.int8)
        start = guide_field(usable, 10, 10, 20, 40, 10, 20, k, 1.5, D, state, np.empty(D.size, np.int64))
        assert start == 30 // k + 1  # 30 cells, 30 // k block steps from the end's block
        touched.append(np.count_nonzero(state))
    assert touched[0] == touched[1] > 0


def _tasks(n, drop, seed=0):
    out = []
    for i in range(n):
        scene = training_room(seed * 1000 + i, 0.3)
        out.append(RoutingTask(SceneProblems(scene).problem(0), drop))
    return out


@pytest.fixture(scope="module")
def policy():
    return load_policy(SHIPPED_MODELS / "drl-length+elbow.zip")


def test_beam_of_one_is_the_greedy_rollout(policy):
    iw = integer_weights(PRESETS["length+elbow"])[:3]
    for task in _tasks(8, policy.drop):
        g = greedy_route(policy, task)
        b = beam_route(policy, task, iw, 1, 1)
        assert (g.cells is None) == (b.cells is None)
        if g.cells is not None:
            assert np.array_equal(g.cells, b.cells)


def test_beam_routes_are_valid_and_priced_as_the_objective(policy):
    w = PRESETS["length+elbow"]
    iw = integer_weights(w)[:3]
    routed = 0
    for task in _tasks(12, policy.drop, seed=1):
        p = task.problem
        r = beam_route(policy, task, iw, 8, 3)
        if r.cells is None:
            continue
        routed += 1
        assert route_problems(r.cells, p.start, p.end, p.usable) == []
        assert len({tuple(c) for c in r.cells}) == len(r.cells)
        if p.no_up:
            assert (np.diff(r.cells[:, 2]) <= 0).all()
        assert r.cost == int_route_cost(w, r.cells, p.start, p.end, p.d)  # the beam's own sum is the objective's
    assert routed >= 10


def test_the_beam_keeps_the_greedy_rollout_and_finds_cheaper_routes():
    """Slot 0 of the beam is the greedy rollout, so the beam reaches the end wherever greedy does and its
    route costs no more (up to the estimate's pruning, which these rooms do not meet); somewhere it is cheaper."""
    policy = load_policy(SHIPPED_MODELS / "drl-length+elbow+install.zip")
    w = PRESETS["length+elbow+install"]
    iw = integer_weights(w)[:3]
    better = 0
    for task in _tasks(20, policy.drop, seed=2):
        p = task.problem
        g, b = beam_route(policy, task, iw, 1, 1), beam_route(policy, task, iw, 16, 3)
        if g.cells is None:
            continue
        assert b.cells is not None
        cg = int_route_cost(w, g.cells, p.start, p.end, p.d)
        cb = int_route_cost(w, b.cells, p.start, p.end, p.d)
        assert cb <= cg
        better += cb < cg
    assert better >= 1


def test_the_step_budget_does_not_grow_with_the_room():
    """A policy that prefers +y, then -y: in a long empty room whose end lies along x it shuttles along y and
    never heads for the end, and its rollout stops at exactly 4 x Manhattan + 64 moves."""
    n = obs_size(("guide",))
    layer = (np.zeros((4, n), np.float32), np.zeros(4, np.float32))
    head = (np.zeros((6, 4), np.float32), np.array([0, 0, 5, 4, -5, -5], np.float32))
    stubborn = NumpyPolicy((layer,), head, "length", ("guide",))
    doc = tiny_scene(room=[4.0, 30.0, 0.3], obstacles=[],
                     pipes=[{"id": "p1", "start": [0.0, 15.05, 0.15], "end": [4.0, 15.05, 0.15]}])
    task = RoutingTask(SceneProblems(scene_from_dict(doc)).problem(0), ("guide",))
    r = beam_route(stubborn, task, (1, 0, 0), 1, 1)
    manhattan = sum(abs(a - b) for a, b in zip(task.start.ijk, task.end.ijk))
    assert r.cells is None and r.reason.startswith("step limit") and r.steps == 4 * manhattan + 64
    assert task.closed.sum() == 1  # only the start is left closed, for the next rollout on this task


def test_training_rooms_are_reproducible_and_span_sizes():
    a, b = training_room(3, 1.0), training_room(3, 1.0)
    assert a == b
    sides = [max(training_room(s, 1.0).shape[:2]) for s in range(30)]
    small = [max(training_room(s, 0.0).shape[:2]) for s in range(30)]
    assert max(small) <= 100 < max(sides) <= MAX_SIDE
    assert min(sides) >= 30
    kinds = {o.kind for s in range(30) for o in training_room(s, 1.0).obstacles}
    assert {"column", "beam", "pipe", "other", "wall"} <= kinds
    systems = {training_room(s, 1.0).pipes[0].system for s in range(30)}
    assert "drainage" in systems


def test_old_models_load_without_the_guide(tmp_path):
    """A model from before the guide group (its config drops angle, its input has no guide either, and it has
    no guide_block): read as one that drops the guide too, with the old block guide."""
    import io
    import zipfile

    from pipetool.rl.features import GUIDE_BLOCK_OLD
    from pipetool.rl.modelfile import MODEL_META, model_bytes

    rng = np.random.default_rng(0)
    n_in = obs_size(("angle", "guide"))
    layers = ((rng.standard_normal((8, n_in)).astype(np.float32), np.zeros(8, np.float32)),)
    head = (rng.standard_normal((6, 8)).astype(np.float32), np.zeros(6, np.float32))
    data = model_bytes(NumpyPolicy(layers, head, "length+elbow", ("angle", "guide")), {"config": {}})
    with zipfile.ZipFile(io.BytesIO(data)) as z:
        entries = {n: z.read(n) for n in z.namelist()}
    meta = yaml.safe_load(entries[MODEL_META])
    meta["config"]["drop"] = ["angle"]  # as models before the guide wrote it
    del meta["config"]["guide_block"]
    entries[MODEL_META] = yaml.safe_dump(meta).encode()
    old = tmp_path / "old.zip"
    with zipfile.ZipFile(old, "w") as z:
        for n, b in entries.items():
            z.writestr(n, b)
    pol = load_policy(old)
    assert "guide" in pol.drop and "angle" in pol.drop and pol.guide_block == GUIDE_BLOCK_OLD
    assert pol.layers[0][0].shape[1] == obs_size(pol.drop)


def _network_scene():
    doc = tiny_scene(room=[1.0, 0.6, 0.5], obstacles=[])
    doc["pipes"] = [{"id": "p1", "start": [0.0, 0.15, 0.25], "end": [1.0, 0.15, 0.25]},
                    {"id": "n1", "start": [0.0, 0.45, 0.25], "ends": [[1.0, 0.45, 0.25], [0.5, 0.6, 0.25]]}]
    return doc


def test_fallback_lays_what_drl_cannot_and_the_layout_says_who(cli, write_yaml, tmp_path):
    scene = write_yaml(_network_scene())
    out = tmp_path / "fb.layout.yaml"
    r = cli("route", scene, "--method", "drl", "--fallback", "astar", "--out", out)
    assert r.exit_code == 0, r.output
    routes = {x["pipe"]: x for x in yaml.safe_load(out.read_text())["routes"]}
    assert routes["p1"]["router"] == "drl" and routes["p1"]["status"] == "routed"
    assert routes["n1"]["router"] == "astar" and routes["n1"]["status"] == "routed"
    assert "laid by astar (--fallback)" in routes["n1"]["note"]
    s = cli("score", out)
    assert s.exit_code == 0, s.output
    # without the fallback the network fails (exit 3) and no route names a router
    out2 = tmp_path / "nofb.layout.yaml"
    r2 = cli("route", scene, "--method", "drl", "--out", out2)
    assert r2.exit_code == 3
    assert all("router" not in x for x in yaml.safe_load(out2.read_text())["routes"])


@pytest.mark.parametrize("args, message", [
    (["--method", "astar", "--fallback", "astar"], "--fallback: only with --method drl"),
    (["--method", "drl", "--fallback", "drl"], "--fallback: 'drl' is not an exact method"),
    (["--method", "drl", "--fallback", "nope"], "--fallback: 'nope' is not one of"),
    (["--method", "drl", "--beam", "0"], "--beam: 0 is not between 1 and 64"),
    (["--method", "drl", "--topk", "7"], "--topk: 7 is not between 1 and 6"),
    (["--method", "astar", "--beam", "4"], "--beam, --topk: only with --method drl"),
])
def test_decoder_options_are_checked(cli, write_yaml, args, message):
    r = cli("route", write_yaml(tiny_scene()), *args)
    assert r.exit_code == 2 and message in r.output, r.output


def test_a_layout_with_an_unknown_router_is_refused(cli, write_yaml, tmp_path):
    out = tmp_path / "a.layout.yaml"
    assert cli("route", write_yaml(tiny_scene()), "--method", "drl", "--fallback", "astar", "--out", out).exit_code == 0
    doc = yaml.safe_load(out.read_text())
    doc["routes"][0]["router"] = "magic"
    bad = tmp_path / "bad.layout.yaml"
    bad.write_text(yaml.safe_dump(doc))
    r = cli("score", bad)
    assert r.exit_code == 1 and "routes.0.router" in r.output.replace("[", ".").replace("]", ""), r.output


def test_the_kernels_mlp_gives_the_policys_logits_four_routes_at_a_time_and_the_rest():
    from pipetool.rl.policy import _mlp

    policy = load_policy(SHIPPED_MODELS / "drl-length+elbow.zip")
    Ws, bs, Wh, bh = policy.kernel_weights()
    rng = np.random.default_rng(0)
    for nb in (1, 4, 7, 16):  # four at a time, and the routes left over
        x = rng.uniform(-1, 1, (16, Ws[0].shape[1])).astype(np.float32)
        out = np.zeros((16, 6), np.float32)
        h1, h2 = np.zeros((16, 256), np.float32), np.zeros((16, 256), np.float32)
        _mlp(Ws, bs, Wh, bh, x, nb, out, h1, h2)
        want = np.array([policy.logits(v) for v in x[:nb]])
        assert np.allclose(out[:nb], want, rtol=1e-4, atol=1e-4)
        assert not out[nb:].any()
