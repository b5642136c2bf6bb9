"""generate.storey_pipes: its pipes' ports are joined on the grid grown for each pipe's body, so every pipe has
a route alone (the bare grid's connectivity let through pipes whose gaps were too narrow for their body)."""

from __future__ import annotations

import numpy as np

from pipetool.generate import _ports_joined, storey_pipes
from pipetool.grid import blocked_grid
from pipetool.methods import make_solver
from pipetool.objective import PRESETS
from pipetool.problem import SceneProblems
from pipetool.scene import Obstacle, Pipe, Scene


def _split_room() -> Scene:
    """6 x 3 x 1.2 m, a wall across x = 3 m with a 0.1 m x 0.1 m hole: a thin pipe passes, a thick one not."""
    wall = [Obstacle("wall", (3.0, 0.0, 0.0), (3.2, 1.5, 1.2)), Obstacle("wall", (3.0, 1.6, 0.0), (3.2, 3.0, 1.2)),
            Obstacle("wall", (3.0, 1.5, 0.0), (3.2, 1.6, 0.6)), Obstacle("wall", (3.0, 1.5, 0.7), (3.2, 1.6, 1.2))]
    return Scene("split", (6.0, 3.0, 1.2), tuple(wall), (), 0.1)


def test_ports_joined_through_a_gap_only_for_a_body_that_fits():
    scene = _split_room()
    blocked = blocked_grid(scene)
    thin = Pipe("thin", (0.0, 1.55, 0.65), (6.0, 1.55, 0.65), diameter=0.05)
    thick = Pipe("thick", (0.0, 1.55, 0.65), (6.0, 1.55, 0.65), diameter=0.2)
    same_side = Pipe("near", (0.0, 0.55, 0.65), (2.0, 2.5, 0.65), diameter=0.2)
    cache: dict = {}
    assert _ports_joined(scene, blocked, thin, cache)
    assert not _ports_joined(scene, blocked, thick, cache)
    assert _ports_joined(scene, blocked, same_side, cache)
    # What it says matches the router: the thin pipe routes alone, the thick one does not.
    for pipe, routed in ((thin, True), (thick, False)):
        one = Scene(scene.name, scene.room, scene.obstacles, (pipe,), scene.cell)
        got = make_solver("astar").solve(SceneProblems(one).problem(0), PRESETS["length"])
        assert (got.cells is not None) == routed, pipe.id


def test_every_storey_pipe_routes_alone():
    scene = _split_room()
    many = storey_pipes(scene, 6, seed=7, drain_slope=None)
    prep = SceneProblems(many)
    solver = make_solver("astar")
    for n, pipe in enumerate(many.pipes):
        got = solver.solve(prep.problem(n), PRESETS["length+elbow"])
        assert got.cells is not None, pipe
    assert len({p.diameter for p in many.pipes}) > 1 or len(many.pipes) == 6
    assert np.all([_ports_joined(scene, blocked_grid(scene), p, {}) for p in many.pipes])
