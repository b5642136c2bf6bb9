"""route --keep: the routes of an earlier layout kept byte for byte, new pipes routed around them and their rods."""

from __future__ import annotations

import json

import numpy as np
import yaml

from conftest import tiny_scene
from pipetool.keep import rod_cells, route_texts
from pipetool.layout import load_layout


def _room(pipes, **over) -> dict:
    doc = {"format": "pipetool/scene-1", "name": "keep", "cell": 0.1, "room": [4.0, 4.0, 2.0],
           "supports": ["ceiling"], "obstacles": [], "pipes": pipes}
    doc.update(over)
    return doc


A = {"id": "a", "start": [0.0, 2.05, 1.45], "end": [4.0, 2.05, 1.45], "system": "water"}


def _scores(cli, path) -> list:
    r = cli("score", path, "--json")
    assert r.exit_code == 0, r.stdout + r.stderr
    return json.loads(r.stdout)["routes"]


def test_kept_routes_stay_byte_for_byte_and_a_new_pipe_keeps_off_them_and_their_rods(cli, write_yaml, tmp_path):
    first = tmp_path / "a.layout.yaml"
    # by length alone, a runs straight, 0.5 m under the ceiling its rods go up to
    assert cli("route", write_yaml(_room([A]), "a.yaml"), "--out", first, "--weights", "length").exit_code == 0
    hung = [h for h in load_layout(first).routes[0].hangers if h.hung]
    assert hung and all(h.support == "ceiling" and abs(h.rod - 0.5) < 1e-9 for h in hung)
    x = hung[len(hung) // 2].at[0]  # a new pipe straight along y at this x would run through that rod
    b = {"id": "b", "start": [x, 0.0, 1.75], "end": [x, 4.0, 1.75], "system": "gas"}
    scene = write_yaml(_room([A, b]), "b.yaml")
    out = tmp_path / "b.layout.yaml"
    r = cli("route", scene, "--keep", first, "--out", out, "--weights", "length")
    assert r.exit_code == 0, r.stderr
    assert "--keep: kept 1 route(s)" in r.stderr and "pipe a: 39 cells, 0 elbows" in r.stderr and "(kept)" in r.stderr
    assert route_texts(out.read_text())["a"] == route_texts(first.read_text())["a"]
    lay = load_layout(out)
    assert [r.pipe for r in lay.routes] == ["a", "b"]
    rods = {tuple(c) for h in hung for c in rod_cells(h, 0.1, (40, 40, 20))}
    nb = lay.routes[1]
    assert not rods & {tuple(c) for c in nb.cells.tolist()}
    assert nb.metrics.elbows > 0  # it had to leave the straight line, which crosses a kept rod
    assert [s["status"] for s in _scores(cli, out)] == ["routed", "routed"]


def test_a_kept_route_that_no_longer_fits_a_changed_pipe_and_a_named_one_are_routed_again(cli, write_yaml, tmp_path):
    c = {"id": "c", "start": [0.0, 1.05, 1.45], "end": [4.0, 1.05, 1.45], "system": "heating"}
    d = {"id": "d", "start": [0.0, 3.05, 1.45], "end": [4.0, 3.05, 1.45], "system": "gas"}
    first = tmp_path / "a.layout.yaml"
    assert cli("route", write_yaml(_room([A, c, d]), "a.yaml"), "--out", first).exit_code == 0
    mid = load_layout(first).routes[0].cells[20]
    over = {"kind": "duct", "min": [float(v) * 0.1 for v in mid], "max": [float(v) * 0.1 + 0.1 for v in mid]}
    changed = dict(c, end=[4.0, 1.25, 1.45])
    scene = write_yaml(_room([A, changed, d], obstacles=[over]), "b.yaml")
    out = tmp_path / "b.layout.yaml"
    r = cli("route", scene, "--keep", first, "--reroute", "d", "--out", out)
    assert r.exit_code == 0, r.stderr
    assert "kept 0 route(s)" in r.stderr and "routed again: 3" in r.stderr
    assert "pipe c: changed in the scene" in r.stderr and "pipe d: named by --reroute" in r.stderr
    lay = {x.pipe: x for x in load_layout(out).routes}
    assert "no longer fits the scene" in lay["a"].note and "is blocked" in lay["a"].note
    assert tuple(mid) not in {tuple(v) for v in lay["a"].cells.tolist()}
    assert all(s["status"] == "routed" for s in _scores(cli, out))
    # Without the change and --reroute, c and d are kept; a is not.
    again = tmp_path / "c.layout.yaml"
    r = cli("route", write_yaml(_room([A, c, d], obstacles=[over]), "c.yaml"), "--keep", first, "--out", again)
    assert r.exit_code == 0 and "kept 2 route(s)" in r.stderr
    texts, before = route_texts(again.read_text()), route_texts(first.read_text())
    assert texts["c"] == before["c"] and texts["d"] == before["d"] and texts["a"] != before["a"]


def test_a_kept_routes_hangers_are_placed_again_when_the_pipe_that_moved_them_is_gone(cli, write_yaml, tmp_path):
    # a's rods cannot go up past c, right over it: they go to the wall. c is moved: a keeps its route, and its
    # hangers go up to the ceiling again, which the note says.
    a = {"id": "a", "start": [0.0, 0.55, 1.45], "end": [4.0, 0.55, 1.45], "system": "water"}
    c = {"id": "c", "start": [0.0, 0.55, 1.75], "end": [4.0, 0.55, 1.75], "system": "gas"}
    room = dict(room=[4.0, 4.0, 1.9], supports=["ceiling", "wall"])
    first = tmp_path / "a.layout.yaml"
    assert cli("route", write_yaml(_room([a, c], **room), "a.yaml"), "--out", first).exit_code == 0
    before = {x.pipe: x for x in load_layout(first).routes}
    assert {h.support for h in before["a"].hangers} == {"wall"}
    moved = dict(c, start=[0.0, 3.05, 1.75], end=[4.0, 3.05, 1.75])
    out = tmp_path / "b.layout.yaml"
    r = cli("route", write_yaml(_room([a, moved], **room), "b.yaml"), "--keep", first, "--out", out)
    assert r.exit_code == 0, r.stderr
    got = {x.pipe: x for x in load_layout(out).routes}
    assert np.array_equal(got["a"].cells, before["a"].cells) and got["a"].points == before["a"].points
    assert "its route kept, its hangers placed again" in got["a"].note
    assert {h.support for h in got["a"].hangers} == {"ceiling"}
    assert all(s["status"] == "routed" for s in _scores(cli, out))


def test_keep_refuses_what_it_cannot_keep_in_one_line(cli, write_yaml, tmp_path):
    scene = write_yaml(tiny_scene())
    first = tmp_path / "t.layout.yaml"
    assert cli("route", scene, "--out", first).exit_code == 0
    r = cli("route", scene, "--reroute", "p1")
    assert r.exit_code == 2 and "--reroute: only with --keep" in r.stderr
    r = cli("route", scene, scene, "--keep", first, "--out", tmp_path / "many")
    assert r.exit_code == 2 and "--keep: one scene" in r.stderr
    r = cli("route", scene, "--keep", first, "--reroute", "nope")
    assert r.exit_code == 1 and "--reroute:" in r.stderr and "no pipe 'nope'" in r.stderr
    assert "Traceback" not in r.stderr
    r = cli("route", scene, "--keep", first, "--method", "dijkstra")
    assert r.exit_code == 1 and "method: routed with astar; keep its routes with --method astar" in r.stderr
    r = cli("route", scene, "--keep", first, "--weights", "length")
    assert r.exit_code == 1 and "keep its routes with --weights length+elbow+install" in r.stderr
    r = cli("route", scene, "--keep", tmp_path / "missing.yaml")
    assert r.exit_code == 1 and "missing.yaml" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    # A layout from before pipe_sha256: nothing is kept, and each pipe says why.
    old = yaml.safe_load(first.read_text())
    for route in old["routes"]:
        route.pop("pipe_sha256")
    legacy = tmp_path / "old.layout.yaml"
    legacy.write_text(yaml.safe_dump(old, sort_keys=False))
    r = cli("route", scene, "--keep", legacy)
    assert r.exit_code == 0 and "kept 0 route(s)" in r.stderr and "records no pipe_sha256" in r.stderr
    # and a tampered hash is a bad file, not a crash
    old["routes"][0]["pipe_sha256"] = "xyz"
    legacy.write_text(yaml.safe_dump(old, sort_keys=False))
    r = cli("route", scene, "--keep", legacy)
    assert r.exit_code == 1 and "pipe_sha256" in r.stderr and "Traceback" not in r.stderr


def test_new_pipes_whose_lone_routes_cross_a_kept_route_are_routed_round_it_together(cli, write_yaml, tmp_path):
    """Two new pipes (so their lone routes, negotiation and rip-up run) straight across a kept route at its
    height: their lone routes meet it and are searched again; both stay off its body and clearance."""
    from pipetool.occupancy import footprint, meets
    from pipetool.scene import load_scene

    a = dict(A, clearance=0.1)
    first = tmp_path / "a.layout.yaml"  # by length: each pipe's lone route is its straight line
    assert cli("route", write_yaml(_room([a]), "a.yaml"), "--out", first, "--weights", "length").exit_code == 0
    b = {"id": "b", "start": [1.05, 0.0, 1.45], "end": [1.05, 4.0, 1.45], "system": "gas"}
    c = {"id": "c", "start": [3.05, 0.0, 1.45], "end": [3.05, 4.0, 1.45], "system": "heating"}
    scene_path = write_yaml(_room([a, b, c]), "b.yaml")
    out = tmp_path / "b.layout.yaml"
    r = cli("route", scene_path, "--keep", first, "--out", out, "--weights", "length")
    assert r.exit_code == 0, r.stderr
    assert route_texts(out.read_text())["a"] == route_texts(first.read_text())["a"]
    assert all(s["status"] == "routed" for s in _scores(cli, out))
    scene = load_scene(scene_path)
    lay = {x.pipe: x for x in load_layout(out).routes}
    fps = {p.id: footprint(p, scene.cell) for p in scene.pipes}
    for new in ("b", "c"):
        assert lay[new].metrics.elbows >= 2 and lay[new].lone_cost < lay[new].metrics.cost
        assert not meets(lay[new].cells, fps[new], lay["a"].cells, fps["a"])


def test_a_kept_route_in_the_way_of_a_new_pipes_port_is_routed_again(cli, write_yaml, tmp_path):
    first = tmp_path / "a.layout.yaml"
    assert cli("route", write_yaml(_room([A]), "a.yaml"), "--out", first).exit_code == 0
    assert max(p[2] for p in load_layout(first).routes[0].points) == 1.95  # a runs under the ceiling
    # a new pipe whose start port, on the ceiling, is within its own 0.2 m clearance of a's route there
    blocked_port = {"id": "b", "start": [2.05, 2.25, 2.0], "end": [2.05, 4.0, 1.45], "system": "gas",
                    "clearance": 0.2}
    out = tmp_path / "b.layout.yaml"
    r = cli("route", write_yaml(_room([A, blocked_port]), "b.yaml"), "--keep", first, "--out", out)
    assert r.exit_code == 0, r.stderr
    assert "in the way of pipe b's port" in r.stderr and "kept 0 route(s)" in r.stderr
    lay = {x.pipe: x for x in load_layout(out).routes}
    assert "in the way of pipe b's port" in lay["a"].note
    assert all(s["status"] == "routed" for s in _scores(cli, out))


def test_a_new_pipe_keeps_off_a_kept_drains_sloped_line_not_only_its_cells(cli, write_yaml, tmp_path):
    """A kept drain's sloped centreline passes cells its grid route does not hold (a cell and a half off its
    staircase); a new pipe across it must keep off those too (it did not, and score then found their bodies
    1 cm into each other)."""
    drain = {"id": "d", "start": [0.0, 0.55, 0.95], "end": [8.0, 0.55, 0.75], "system": "drainage",
             "min_slope": 0.02}
    doc = {"format": "pipetool/scene-1", "name": "fall", "cell": 0.1, "room": [8.0, 1.0, 1.0], "obstacles": [],
           "pipes": [drain]}
    first = tmp_path / "a.layout.yaml"
    assert cli("route", write_yaml(doc, "a.yaml"), "--out", first, "--weights", "length").exit_code == 0
    assert "continuous fall" in load_layout(first).routes[0].note
    cross = {"id": "w", "start": [4.45, 0.0, 0.75], "end": [4.45, 1.0, 0.75]}
    out = tmp_path / "b.layout.yaml"
    r = cli("route", write_yaml({**doc, "pipes": [drain, cross]}, "b.yaml"), "--keep", first, "--out", out,
            "--weights", "length")
    assert r.exit_code == 0 and "kept 1 route(s)" in r.stderr, r.stderr
    assert all(s["status"] == "routed" for s in _scores(cli, out))
