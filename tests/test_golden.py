"""The golden table: tiny scenes with the optimum found by brute force (tests/bruteforce.py), checked against
both exact methods per preset; and the installation distance against its definition, supports included."""

from __future__ import annotations

import json
import random
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bruteforce import install_distance, optimal_routes
from golden.make_golden import random_scene, solve
from pipetool.grid import support_runs
from pipetool.methods import make_solver
from pipetool.objective import PRESETS, install_sum
from pipetool.problem import SceneProblems
from pipetool.router import route_scene
from pipetool.scene import OBSTACLE_KINDS, SUPPORT_KINDS, Obstacle, Pipe, Scene, scene_from_dict

GOLDEN = json.loads((Path(__file__).parent / "golden" / "golden.json").read_text())


def test_the_table_is_large_and_varied():
    assert len(GOLDEN) >= 20
    supports = {tuple(g["scene"]["supports"]) for g in GOLDEN}
    assert len(supports) >= 8  # many support sets, not only the default
    assert any(g["scene"]["pipes"][0].get("end_dir") for g in GOLDEN)
    # Some optimum pays for being away from every support (d capped at 64), some hug one (d = 0 throughout).
    installs = [t[2] for g in GOLDEN for t in g["expected"]["length+elbow+install"]["optima"]]
    assert max(installs) >= 64 and min(installs) == 0


@pytest.mark.parametrize("entry", GOLDEN, ids=[g["scene"]["name"] for g in GOLDEN])
def test_both_exact_methods_find_the_golden_optimum(entry):
    scene = scene_from_dict(entry["scene"])
    d = SceneProblems(scene).d[0]
    assert (d == install_distance(scene))[~np.asarray(SceneProblems(scene).alone[0])].all()
    for preset, want in entry["expected"].items():
        for method in ("astar", "dijkstra"):
            r = route_scene(scene, make_solver(method), PRESETS[preset], "x").routes[0]
            assert r.routed, (method, preset)
            got = (r.metrics.length_cells, r.metrics.elbows, install_sum(r.cells, d))
            assert r.metrics.cost == pytest.approx(want["cost"], abs=1e-9), (method, preset)
            assert list(got) in want["optima"], (method, preset, got)


@pytest.mark.parametrize("n", [0, 7, 15])
def test_the_golden_table_is_what_brute_force_says(n):
    """The stored table is not stale: brute force on its scenes gives it again."""
    assert solve(GOLDEN[n]["scene"]) == GOLDEN[n]["expected"]


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 10**6))
def test_random_tiny_scenes_match_brute_force(seed):
    """Random rooms, obstacles of random kinds and random supports: the exact optimum equals brute force's."""
    doc = random_scene(random.Random(seed), seed % 12)
    try:
        scene = scene_from_dict(doc)
    except Exception:
        return  # a port drawn inside an obstacle
    problems = SceneProblems(scene)
    d = problems.d[0]
    try:
        want = optimal_routes(problems.hard[0], install_distance(scene), *problems.ports[0],
                              PRESETS["length+elbow+install"])
    except RuntimeError:  # more routes than brute force can enumerate here: no verdict either way
        return
    r = make_solver("astar").solve(problems.problem(0), PRESETS["length+elbow+install"])
    if want is None:
        assert r.cells is None
        return
    got = route_scene(scene, make_solver("dijkstra"), PRESETS["length+elbow+install"], "x").routes[0]
    assert got.metrics.cost == pytest.approx(want[0], abs=1e-9)
    assert (got.metrics.length_cells, got.metrics.elbows, install_sum(got.cells, d)) in want[1]


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 10**6))
def test_install_field_is_the_definition(seed):
    """On random rooms up to 9 x 7 x 5 cells with overlapping boxes of random kinds and random supports, the
    field the router uses is the walk of the definition (tests/bruteforce.py) on every free cell."""
    rng = random.Random(seed)
    n = [rng.randint(1, 9), rng.randint(1, 7), rng.randint(1, 5)]
    obstacles = []
    for _ in range(rng.randint(0, 6)):
        lo = [rng.randint(0, n[a] - 1) for a in range(3)]
        hi = [rng.randint(lo[a] + 1, n[a]) for a in range(3)]
        obstacles.append(Obstacle(rng.choice(OBSTACLE_KINDS), tuple(v / 10 for v in lo), tuple(v / 10 for v in hi)))
    supports = tuple(k for k in SUPPORT_KINDS if rng.random() < 0.35) or ("floor",)
    scene = Scene("r", tuple(v / 10 for v in n), tuple(obstacles), (Pipe("p", (0.0, 0.05, 0.05), (0.05, 0.05, 0.05)),),
                  supports=supports)
    problems = SceneProblems(scene)
    free = ~problems.alone[0]
    assert (problems.d[0][free] == install_distance(scene)[free]).all()
    # The learned router's per-direction candidates have d as their minimum.
    p = problems.problem(0)
    assert (support_runs(p.structure, p.support, p.faces).min(axis=0)[free] == p.d[free]).all()


def _thick_corridor(supports, column=True):
    """2.0 x 0.9 x 0.9 m, a column across the corridor at x 1.0-1.2 m, a 0.3 m pipe (3 cells: one either
    side of its centre line)."""
    obs = (Obstacle("column", (1.0, 0.0, 0.0), (1.2, 0.9, 0.9)),) if column else ()
    return Scene("c", (2.0, 0.9, 0.9), obs, (Pipe("p", (0.0, 0.45, 0.45), (0.05, 0.45, 0.45), diameter=0.3),),
                 supports=tuple(supports))


@pytest.mark.parametrize("supports, centre, beside", [
    (["column"], 3, 0),    # 3 free centre-line cells to the column's grown face; 0 right beside it
    (["wall"], 3, 3),      # the side faces, grown by the body: 3 either way across the corridor
    (["floor"], 3, 3),     # the floor, grown
    (["ceiling"], 3, 3),
    (["beam"], 64, 64),    # no beam: nothing to fix to
])
def test_a_thick_pipe_walks_on_its_grown_grid(supports, centre, beside):
    """For a pipe 3 cells thick the walk runs on the grid grown for its body: its centre line may not come
    within one cell of the column, so the cell at x index 8 is beside it (d = 0 with columns as supports)."""
    problems = SceneProblems(_thick_corridor(supports))
    d = problems.d[0]
    assert problems.alone[0][9, 4, 4] and not problems.alone[0][8, 4, 4]
    assert d[5, 4, 4] == centre and d[8, 4, 4] == beside


def test_default_supports_keep_pipes_off_the_floor():
    """The issue's complaint: with the floor counted, the optimum hugs the floor. Under the paper's supports
    (columns, beams, walls) the routes of generated rooms run along them instead: few cells on the floor."""
    from pipetool.generate import generate_room

    w = PRESETS["length+elbow+install"]
    share = {}
    for supports in (("column", "beam", "wall"), ("column", "beam", "wall", "floor", "ceiling")):
        on_floor = total = 0
        for seed in range(8):
            scene = replace(generate_room(seed, 3), supports=supports)
            r = route_scene(scene, make_solver("astar"), w, "x").routes[0]
            on_floor += int((r.cells[:, 2] == 0).sum())
            total += len(r.cells)
        share[supports] = on_floor / total
    assert share[("column", "beam", "wall")] < 0.05 < 0.3 < share[("column", "beam", "wall", "floor", "ceiling")]
