"""score checks what every output draws and exports: a route's points against its cells and ports (a moved bend
or a fall lowered into another pipe is rejected), and a layout whose hangers were all removed."""

from __future__ import annotations

import yaml

from conftest import tiny_scene


def _layout(cli, write_yaml, tmp_path, doc, *args):
    out = tmp_path / "l.layout.yaml"
    r = cli("route", write_yaml(doc), "--out", out, *args)
    assert r.exit_code == 0, r.stderr
    assert cli("score", out).exit_code == 0
    return out, yaml.safe_load(out.read_text())


def _score(cli, out, data):
    out.write_text(yaml.safe_dump(data, sort_keys=False))
    r = cli("score", out)
    return r.exit_code, r.stdout + r.stderr


def test_a_moved_bend_point_or_end_is_rejected(cli, write_yaml, tmp_path):
    out, data = _layout(cli, write_yaml, tmp_path, tiny_scene())
    pts = data["routes"][0]["points"]
    assert len(pts) > 2  # round the column
    bend = [list(p) for p in pts]
    bend[1][1] += 0.2  # two cells across: the pipe drawn and exported would not be where score checked it
    code, text = _score(cli, out, {**data, "routes": [{**data["routes"][0], "points": bend}]})
    assert code == 1 and "is not where the route's cells put it" in text and "routes[0].points[1]" in text
    end = [list(p) for p in pts]
    end[-1][2] += 0.03  # within its cell, but not the port
    code, text = _score(cli, out, {**data, "routes": [{**data["routes"][0], "points": end}]})
    assert code == 1 and "routes[0].points[" in text and "is not where the route's cells put it" in text
    code, text = _score(cli, out, {**data, "routes": [{**data["routes"][0], "points": pts[:1]}]})
    assert code == 1 and "needs its two ends" in text
    code, _ = _score(cli, out, data)
    assert code == 0


def test_a_fall_laid_through_an_obstacle_or_off_its_gradient_is_rejected(cli, write_yaml, tmp_path):
    # the drain passes over a box on the floor; a straight line from port to port would pass through it
    doc = {"format": "pipetool/scene-1", "name": "fall", "cell": 0.1, "room": [4.0, 1.0, 1.0],
           "obstacles": [{"kind": "equipment", "min": [1.5, 0.0, 0.0], "max": [2.5, 1.0, 0.45]}],
           "pipes": [{"id": "d", "start": [0.0, 0.55, 0.85], "end": [4.0, 0.55, 0.15], "system": "drainage",
                      "min_slope": 0.01}]}
    out, data = _layout(cli, write_yaml, tmp_path, doc, "--weights", "length")
    route = data["routes"][0]
    assert "continuous fall" in route["note"]
    pts = [list(p) for p in route["points"]]

    def tampered(q):
        return _score(cli, out, {**data, "routes": [{**route, "points": q}]})

    code, text = tampered([pts[0], pts[-1]])  # on the plan, falling, but through the box
    assert code == 1 and "routes[0].points: the fall passes cell" in text and "would meet an obstacle" in text
    for bad, says in ((lambda q: q.insert(2, [(q[1][0] + q[2][0]) / 2, q[1][1], q[1][2] + 0.05]), "rises"),
                      (lambda q: q.__setitem__(-2, [q[-2][0], q[-2][1], q[-1][2] + 1e-4]), "less than its min_slope"),
                      (lambda q: q.__setitem__(1, [q[1][0], q[1][1] + 0.049, q[1][2]]), "off the plan")):
        q = [list(p) for p in pts]
        bad(q)
        code, text = tampered(q)
        assert code == 1 and says in text, (says, text[-300:])
    code, _ = tampered(pts)
    assert code == 0


def test_a_layout_with_its_hangers_removed_is_rejected(cli, write_yaml, tmp_path):
    out, data = _layout(cli, write_yaml, tmp_path, tiny_scene(supports=["column", "wall", "ceiling"]))
    assert data["routes"][0]["hangers"]
    bare = {**data, "routes": [{k: v for k, v in r.items() if k != "hangers"} for r in data["routes"]]}
    code, text = _score(cli, out, bare)
    assert code == 1 and "hanger(s), the route needs" in text
    # a layout from before hangers (no pipe_sha256 either) is scored without them
    old = {**bare, "routes": [{k: v for k, v in r.items() if k != "pipe_sha256"} for r in bare["routes"]]}
    code, _ = _score(cli, out, old)
    assert code == 0


def test_a_port_off_its_cells_centre_line_is_told_of(cli, write_yaml, tmp_path):
    """A face port off its cell's centre line joins its cell at a slant (a piece no straight fitting makes): the
    route's note says so, naming the port and by how much; a port on the centre line gets no such note."""
    doc = tiny_scene()
    doc["pipes"][0]["start"] = [0.0, 0.1, 0.25]  # y on a cell boundary, z on the centre line
    out, data = _layout(cli, write_yaml, tmp_path, doc)
    note = data["routes"][0].get("note") or ""
    assert "its start is off its cell's centre line (-0.05 m in y)" in note and "its end" not in note, note
    _, data = _layout(cli, write_yaml, tmp_path, tiny_scene())
    assert "centre line" not in (data["routes"][0].get("note") or "")
    doc["pipes"][0]["start"] = [0.0, 0.15004, 0.25]  # micrometres off, as an imported model's ports are
    _, data = _layout(cli, write_yaml, tmp_path, doc)
    assert "centre line" not in (data["routes"][0].get("note") or "")
