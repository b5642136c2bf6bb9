"""Voxelization, the installation-distance field, ports and the metrics on hand-made routes."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from pipetool.grid import STEP, Port, blocked_grid, free_runs, install_field, pipe_ports, route_polyline
from pipetool.objective import elbows, move_headings, route_problems
from pipetool.scene import FREE, Obstacle, Scene, scene_from_dict

from conftest import tiny_scene


def test_cell_blocked_iff_centre_inside_inclusive():
    # Box [0.15, 0.35] on x covers the centres 0.15, 0.25, 0.35 (cells 1, 2, 3) inclusive.
    s = Scene("t", (1.0, 0.3, 0.3), (Obstacle("column", (0.15, 0.0, 0.0), (0.35, 0.3, 0.3)),))
    b = blocked_grid(s)
    assert b[:, 0, 0].tolist() == [False, True, True, True, False, False, False, False, False, False]
    # A thin box between two centres blocks nothing.
    s = Scene("t", (1.0, 0.3, 0.3), (Obstacle("wall", (0.16, 0.0, 0.0), (0.24, 0.3, 0.3)),))
    assert not blocked_grid(s).any()


def brute_runs(blocked):
    """(6, ...) free cells from each cell to the nearest blocked cell or face along each heading."""
    out = np.zeros((6, *blocked.shape), dtype=int)
    for idx in np.ndindex(blocked.shape):
        if blocked[idx]:
            continue
        for h, step in enumerate(STEP):
            n, c = 0, np.array(idx) + step
            while all(0 <= c[a] < blocked.shape[a] for a in range(3)) and not blocked[tuple(c)]:
                n += 1
                c = c + step
            out[h][idx] = n
    return out


@settings(max_examples=40, deadline=None)
@given(arrays(np.bool_, st.tuples(st.integers(1, 6), st.integers(1, 6), st.integers(1, 6))))
def test_install_field_and_runs_match_brute_force(blocked):
    runs = brute_runs(blocked)
    assert (free_runs(blocked) == runs).all()
    assert (install_field(blocked) == runs.min(axis=0)).all()


def test_ports_map_to_cells_and_headings():
    s = scene_from_dict(tiny_scene())
    start, end = pipe_ports(s, s.pipes[0])
    assert start.ijk == (0, 1, 2) and start.heading == 0       # on x=0, heads +x
    assert end.ijk == (9, 1, 2) and end.heading == 0           # on x=X (maps to nx-1), entered along +x
    doc = tiny_scene()
    doc["pipes"][0]["start"] = [0.55, 0.45, 0.25]
    doc["pipes"][0]["start_dir"] = "-z"
    doc["pipes"][0]["end"] = [0.55, 0.45, 0.0]  # on the floor: must be entered going down
    s = scene_from_dict(doc)
    start, end = pipe_ports(s, s.pipes[0])
    assert (start.ijk, start.heading) == ((5, 4, 2), 5)
    assert (end.ijk, end.heading) == ((5, 4, 0), 5)


def test_elbows_count_port_turns():
    cells = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [1, 2, 0]])
    assert move_headings(cells).tolist() == [0, 2, 2]
    assert elbows(cells, 0, 2) == 1        # +x, turn to +y, arrive along +y
    assert elbows(cells, 2, 0) == 3        # leaves turning, turns, arrives turning
    assert elbows(cells, FREE, FREE) == 1


def test_route_problems_name_the_cell():
    usable = np.ones((3, 3, 1), dtype=bool)
    usable[1, 1, 0] = False
    s, e = Port((0, 0, 0), 0), Port((2, 0, 0), 0)
    assert route_problems(np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0]]), s, e, usable) == []
    assert route_problems(np.array([[0, 0, 0], [2, 0, 0]]), s, e, usable) == [
        "cells[1]: [2, 0, 0] is not a 6-neighbour of [0, 0, 0]"]
    assert route_problems(np.array([[0, 0, 0], [0, 1, 0], [1, 1, 0], [2, 1, 0], [2, 0, 0]]), s, e, usable) == [
        "cells[2]: [1, 1, 0] is blocked"]
    assert route_problems(np.array([[0, 0, 0], [1, 0, 0], [0, 0, 0], [1, 0, 0], [2, 0, 0]]), s, e, usable) == [
        "cells: [0, 0, 0] is visited more than once"]


def test_polyline_puts_face_ports_on_the_face():
    s = scene_from_dict(tiny_scene())
    start, end = pipe_ports(s, s.pipes[0])
    cells = np.array([[i, 1, 2] for i in range(10)])
    assert route_polyline(cells, start, end, s.cell, s.room) == [(0.0, 0.15, 0.25), (1.0, 0.15, 0.25)]


def test_scene_problems_share_grids_and_patch_d_exactly():
    """SceneProblems builds a footprint's grid once and patches it for each pipe's face ports: every pipe's
    forbidden cells, support cells and d equal those computed for the pipe alone from scratch
    (occupancy.forbidden_alone, grid.install_field), on rooms with thick pipes, clearances and ports on every
    face; thin pipes share the scene's arrays."""
    from pipetool.generate import GenConfig, generate_room
    from pipetool.grid import install_field, scene_supports
    from pipetool.occupancy import forbidden_alone
    from pipetool.problem import SceneProblems

    checked = carved = 0
    for seed in range(6):
        scene = generate_room(seed, 0, GenConfig(pipes=6, size=(3.0, 2.5, 2.0)))
        prep = SceneProblems(scene, reserve=False)
        support, faces = scene_supports(scene)
        for n in range(len(scene.pipes)):
            forbidden, sup = forbidden_alone(prep.static, prep.fps[n], prep.ports[n], support, faces)
            assert (prep.alone[n] == forbidden).all() and (prep.support[n] == sup).all()
            assert (prep.d[n] == install_field(forbidden, sup, faces)).all()
            checked += 1
            thin = prep.fps[n].k == 1 and prep.fps[n].gap == 0
            carved += not thin
            if thin:  # no copy: the scene's obstacles and one d for all such pipes
                assert prep.alone[n] is prep.static and prep.d[n] is prep._shared(prep.fps[n])[2]
    assert checked == 36 and carved >= 10


def test_placed_zones_stamped_incrementally_equal_the_dilation():
    """SceneProblems.blocked with a growing list of placed pipes (stamped as they come) and with fresh lists
    equals occupancy.with_placed's dilation of them all, for every footprint pair."""
    from pipetool.generate import GenConfig, generate_room
    from pipetool.occupancy import with_placed
    from pipetool.problem import SceneProblems

    rng = np.random.default_rng(5)
    scene = generate_room(3, 0, GenConfig(pipes=6, size=(3.0, 2.5, 2.0)))
    prep = SceneProblems(scene, reserve=False)
    shape = prep.static.shape
    placed = []
    for step in range(8):
        cells = np.stack([rng.integers(0, s, 12) for s in shape], axis=1)
        placed.append((cells, prep.fps[int(rng.integers(len(prep.fps)))]))
        for n in range(len(scene.pipes)):
            want = with_placed(prep.alone[n], prep.fps[n], placed)
            assert (prep.blocked(n, placed) == want).all(), (step, n)
            assert (prep.blocked(n, list(placed)) == want).all(), (step, n)


def test_zone_count_by_stamps_equals_the_dilated_groups():
    """negotiation's congestion count, stamped, equals the sum of _zone_groups' dilations."""
    from pipetool.occupancy import Footprint, _zone_groups, zone_count

    rng = np.random.default_rng(9)
    shape = (14, 11, 9)
    fps = [Footprint(0, 0, 0), Footprint(0, 1, 0), Footprint(1, 1, 1), Footprint(0, 0, 1)]
    for _ in range(10):
        placed = [(np.stack([rng.integers(0, s, 15) for s in shape], axis=1), fps[int(rng.integers(4))])
                  for _ in range(int(rng.integers(1, 6)))]
        fp = fps[int(rng.integers(4))]
        want = sum(z.astype(np.float64) for z in _zone_groups(placed, fp, shape))
        assert (zone_count(placed, fp, shape) == want).all()
