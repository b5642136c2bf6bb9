"""Stubs (a scene's `stubs: true`, which `import` writes): a pipe leaves and enters each port on a room face
straight for as long as an elbow needs, so that its first and last bends are fittings, not tight corners."""

from __future__ import annotations

import numpy as np
import pytest

from pipetool.layout import load_layout
from pipetool.problem import stub_length
from pipetool.scene import load_scene, save_scene

SCENE = {"format": "pipetool/scene-1", "name": "stubs", "cell": 0.1, "room": [2.0, 2.0, 1.0],
         "obstacles": [{"kind": "column", "min": [1.0, 1.0, 0.0], "max": [1.2, 1.2, 1.0]}],
         "pipes": [{"id": "a", "start": [0.0, 0.05, 0.55], "end": [1.55, 0.0, 0.95]},
                   {"id": "b", "start": [0.0, 1.537, 0.512], "end": [2.0, 1.95, 0.55]}]}
STEP = {"a": ((1, 0, 0), (0, -1, 0)), "b": ((1, 0, 0), (1, 0, 0))}  # each pipe's start and end headings


def straight_cells(cells: np.ndarray, step, n: int) -> bool:
    return bool((np.diff(cells[:n + 1], axis=0) == step).all())


def test_stubs_run_straight_from_the_wall_and_leave_no_tight_corner_there(cli, write_yaml, tmp_path):
    pytest.importorskip("ifcopenshell")
    k = stub_length(0.1, 0.1)
    tight = {}
    for stubs in (True, False):
        p = write_yaml({**SCENE, "stubs": stubs}, f"s{stubs}.yaml")
        out = tmp_path / f"s{stubs}.layout.yaml"
        assert cli("route", p, "--out", out).exit_code == 0
        assert load_scene(p).stubs is stubs
        lay = load_layout(out)
        for r in lay.routes:
            first, last = STEP[r.pipe]
            c = np.asarray(r.cells)
            if stubs:  # k cells straight on from the port's cell, out of the start and into the end
                assert straight_cells(c, first, k) and straight_cells(c[::-1], tuple(-v for v in last), k), r.pipe
        r = cli("score", out, "--json")
        assert r.exit_code == 0 and '"status": "invalid"' not in r.stdout
        ifc = tmp_path / f"s{stubs}.ifc"
        r = cli("export", out, "--ifc", ifc)
        assert r.exit_code == 0, r.stderr
        tight[stubs] = int(r.stderr.split(" tight corner")[0].rsplit(" ", 1)[1]) if "tight corner" in r.stderr else 0
    assert tight == {True: 0, False: 2}  # without stubs both pipes turn in their first cell at the wall


def test_a_stub_an_obstacle_blocks_is_left_out(cli, write_yaml, tmp_path):
    doc = {**SCENE, "stubs": True, "obstacles": [{"kind": "column", "min": [0.1, 0.0, 0.4], "max": [0.3, 0.1, 0.7]}],
           "pipes": SCENE["pipes"][:1]}
    p = write_yaml(doc)
    out = tmp_path / "l.layout.yaml"
    assert cli("route", p, "--out", out).exit_code == 0
    c = np.asarray(load_layout(out).routes[0].cells)
    assert tuple(c[0]) == (0, 0, 5) and tuple(c[1] - c[0]) != (1, 0, 0)  # the column is in the stub's way
    assert straight_cells(c[::-1], (0, 1, 0), stub_length(0.1, 0.1))  # the end's stub is still there


def test_stubs_round_trip_through_the_scene_file(tmp_path, write_yaml):
    p = write_yaml({**SCENE, "stubs": True})
    s = load_scene(p)
    save_scene(s, tmp_path / "again.yaml")
    assert load_scene(tmp_path / "again.yaml").stubs is True
    assert "stubs: true" in (tmp_path / "again.yaml").read_text()
