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
    assert code == 1 and "outside the route's cells" in text and "routes[0].points[" in text
    end = [list(p) for p in pts]
    end[-1][2] += 0.03  # within its cell, but not the port
    code, text = _score(cli, out, {**data, "routes": [{**data["routes"][0], "points": end}]})
    assert code == 1 and "is not its port's point" in text
    code, text = _score(cli, out, {**data, "routes": [{**data["routes"][0], "points": pts[:1]}]})
    assert code == 1 and "needs its two ends" in text
    code, _ = _score(cli, out, data)
    assert code == 0


def test_a_fall_lowered_into_the_pipe_below_is_rejected(cli, write_yaml, tmp_path):
    doc = {"format": "pipetool/scene-1", "name": "fall", "cell": 0.1, "room": [4.0, 1.0, 1.0], "obstacles": [],
           "pipes": [{"id": "d", "start": [0.0, 0.55, 0.85], "end": [4.0, 0.55, 0.35], "system": "drainage",
                      "min_slope": 0.01},
                     {"id": "w", "start": [0.0, 0.55, 0.15], "end": [4.0, 0.55, 0.15], "system": "water"}]}
    out, data = _layout(cli, write_yaml, tmp_path, doc, "--weights", "length")
    k = next(i for i, r in enumerate(data["routes"]) if r["pipe"] == "d")
    assert "continuous fall" in data["routes"][k]["note"]
    pts = [list(p) for p in data["routes"][k]["points"]]
    mid = len(pts) // 2
    pts[mid][2] = 0.15  # down onto the water pipe, still over the drain's own cells
    routes = list(data["routes"])
    routes[k] = {**routes[k], "points": pts}
    code, text = _score(cli, out, {**data, "routes": routes})
    assert code == 1 and f"routes[{k}].points[" in text and "would meet an obstacle or another pipe" in text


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
