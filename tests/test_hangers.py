"""Hangers: the spacing table, where they go along a route, and the rod each hangs from."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pipetool.hangers import BEND_GAP, FT, MAX_ROD, hang, max_spacing, pieces, positions, route_hangers
from pipetool.scene import Obstacle, Scene


def test_the_spacing_table_is_the_standards_and_never_more():
    # Steel (heating, gas, sprinkler): ASME B31.1 Table 121.5 at the largest size not above the pipe's outside.
    assert max_spacing(0.1, "heating")[0] == pytest.approx(12 * FT)  # 3.94 in OD: between NPS 3 (3.5) and 4 (4.5)
    assert max_spacing(0.1143, "gas")[0] == pytest.approx(14 * FT)  # NPS 4 exactly
    assert max_spacing(0.3239, "sprinkler")[0] == pytest.approx(23 * FT)  # NPS 12
    assert max_spacing(0.02, "heating")[0] == pytest.approx(7 * FT)  # under NPS 1: its span, not more
    # Copper (water): IRC P2605.1, 6 ft up to 1 1/4 in tubing, 10 ft from 1 1/2 in.
    assert max_spacing(0.035, "water")[0] == pytest.approx(6 * FT)  # 1.38 in OD: 1 1/4 in tubing
    assert max_spacing(0.0413, "water")[0] == pytest.approx(10 * FT)  # 1 5/8 in OD: 1 1/2 in
    assert max_spacing(0.1, "water")[0] == pytest.approx(10 * FT)
    # PVC (drainage): 4 ft; an unknown material the least of them.
    assert max_spacing(0.1, "drainage")[0] == pytest.approx(4 * FT)
    assert max_spacing(0.1, "other")[0] == pytest.approx(min(12, 10, 4) * FT)
    assert "B31.1" in max_spacing(0.1, "gas")[1] and "P2605.1" in max_spacing(0.1, "water")[1]


def gaps_ok(points, hangers, spacing):
    """Arc positions of the hangers along the route, and whether every rule holds."""
    pts = np.asarray(points, dtype=float)
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg)])

    def arc(q):
        best = None
        for i, (a, b) in enumerate(zip(pts[:-1], pts[1:])):
            ab = b - a
            t = float(np.clip((q - a) @ ab / max(ab @ ab, 1e-18), 0, 1))
            d = np.linalg.norm(a + ab * t - q)
            if best is None or d < best[0]:
                best = (d, cum[i] + t * seg[i], i)
        return best

    found = sorted(arc(np.asarray(h)) for h in hangers)
    assert all(f[0] < 1e-9 for f in found)  # every hanger is on the route
    s = sorted(f[1] for f in found)
    vertical = [abs(b[2] - a[2]) / max(np.linalg.norm(b - a), 1e-18) > math.cos(math.radians(5))
                for a, b in zip(pts[:-1], pts[1:])]
    assert not any(vertical[f[2]] and 1e-9 < f[1] - cum[f[2]] < seg[f[2]] - 1e-9 for f in found)
    return s, cum, vertical


def test_a_straight_run_gets_hangers_no_further_apart_than_the_spacing_and_half_of_it_from_each_end():
    pts = [(0.0, 0.0, 2.0), (10.0, 0.0, 2.0)]
    got = positions(pts, 3.0)
    s, _, _ = gaps_ok(pts, got, 3.0)
    assert len(s) == 4 and s[0] <= 1.5 and s[-1] >= 8.5 and max(np.diff(s)) <= 3.0 + 1e-9


def test_every_change_of_direction_has_a_hanger_within_0_3_m_and_a_stack_none():
    pts = [(0.0, 0.0, 3.0), (4.0, 0.0, 3.0), (4.0, 5.0, 3.0), (4.0, 5.0, 1.0), (9.0, 5.0, 1.0)]
    got = positions(pts, 3.0)
    s, cum, vertical = gaps_ok(pts, got, 3.0)
    for corner in cum[1:-1]:
        assert min(abs(v - corner) for v in s) <= BEND_GAP
    # Along each chain of runs that are not vertical, no gap is over the spacing.
    chains = [(0.0, cum[3]), (cum[3], cum[4])]
    for a, b in chains:
        inside = [v for v in s if a - 1e-9 <= v <= b + 1e-9]
        assert max(np.diff(inside)) <= 3.0 + 1e-9
    assert vertical == [False, False, True, False]


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.sampled_from([0, 1, 2]), st.booleans(), st.floats(0.15, 9.0)), min_size=1,
                max_size=7), st.floats(1.0, 5.0))
def test_the_rules_hold_on_any_route(moves, spacing):
    pts = [np.zeros(3)]
    last = None
    for axis, forward, length in moves:
        axis = (axis + 1) % 3 if axis == last else axis  # a bend at every point, never a reversal
        step = np.zeros(3)
        step[axis] = length if forward else -length
        pts.append(pts[-1] + step)
        last = axis
    got = positions(pts, spacing)
    s, cum, vertical = gaps_ok(pts, got, spacing)
    # Each chain of non-vertical runs: gaps within the spacing, the route's own ends within half of it.
    k = 0
    while k < len(vertical):
        if vertical[k]:
            k += 1
            continue
        j = k
        while j + 1 < len(vertical) and not vertical[j + 1]:
            j += 1
        a, b = cum[k], cum[j + 1]
        inside = [v for v in s if a - 1e-9 <= v <= b + 1e-9]
        assert inside
        edges = ([a - spacing / 2] if k == 0 else []) + inside + ([b + spacing / 2] if j == len(vertical) - 1 else [])
        assert max(np.diff(edges), default=0.0) <= spacing + 1e-6
        for i in range(k + 1, j + 1):  # corners inside the chain
            assert min(abs(v - cum[i]) for v in inside) <= BEND_GAP + 1e-9
        k = j + 1


def room(obstacles=(), supports=("beam", "column", "wall", "ceiling")) -> Scene:
    return Scene("h", (6.0, 4.0, 3.0), tuple(obstacles), (), 0.1, supports)


def test_a_hanger_takes_the_shortest_rod_to_an_allowed_support():
    at, run = np.array([3.0, 2.0, 2.5]), np.array([1.0, 0.0, 0.0])
    h = hang(at, run, 0.05, room(), [], MAX_ROD)
    assert h.hung and h.axis == 4 and h.support == "ceiling" and h.rod == pytest.approx(3.0 - 2.55)
    assert h.end == pytest.approx((3.0, 2.0, 3.0))
    beam = Obstacle("beam", (2.5, 0.0, 2.8), (3.5, 4.0, 3.0))
    h = hang(at, run, 0.05, room([beam]), [], MAX_ROD)
    assert h.support == "beam" and h.rod == pytest.approx(0.25) and h.element == "obstacles[0]"


def test_a_rod_that_meets_something_else_first_or_another_pipe_goes_another_way_or_is_reported():
    at, run = np.array([3.0, 0.3, 2.5]), np.array([1.0, 0.0, 0.0])
    duct = Obstacle("duct", (2.0, 0.0, 2.7), (4.0, 1.0, 2.9))
    h = hang(at, run, 0.05, room([duct]), [], MAX_ROD)
    assert h.hung and h.support == "wall" and h.axis == 3 and h.rod == pytest.approx(0.25)  # to the y = 0 face
    other = (np.array([[[2.0, 0.1, 2.5], [4.0, 0.1, 2.5]]]), 0.05)  # a pipe between it and that wall
    h = hang(at, run, 0.05, room([duct]), [other], MAX_ROD)
    assert not h.hung and "another pipe in the way" in h.reason and "a duct first" in h.reason
    far = hang(np.array([3.0, 2.0, 0.5]), run, 0.05, room(supports=("ceiling",)), [], MAX_ROD)
    assert not far.hung and "2.45 m to a ceiling" in far.reason


def test_a_route_hangs_from_what_is_above_it():
    pts = [(0.0, 2.0, 2.5), (6.0, 2.0, 2.5)]
    got = route_hangers(pts, 0.1, "water", room(), [])
    assert len(got) == math.ceil((6.0 + 10 * FT) / (10 * FT)) - 1
    assert all(h.hung and h.support == "ceiling" and h.rod == pytest.approx(0.45) for h in got)
    assert pieces(pts).shape == (1, 2, 3)


def test_route_records_hangers_and_score_rejects_a_tampered_one(cli, write_yaml, tmp_path):
    import json

    import yaml

    from pipetool.layout import load_layout

    doc = {"format": "pipetool/scene-1", "name": "hang", "cell": 0.1, "room": [6.0, 3.0, 2.0],
           "supports": ["beam", "ceiling"], "hangers": {"spacing": {"water": 1.5}},
           "obstacles": [{"kind": "beam", "min": [2.0, 0.0, 1.7], "max": [2.3, 3.0, 2.0]}],
           "pipes": [{"id": "w", "start": [0.0, 1.05, 1.45], "end": [6.0, 1.05, 1.45], "system": "water"},
                     {"id": "g", "start": [0.0, 2.05, 1.45], "end": [6.0, 2.05, 1.45], "system": "gas",
                      "hanger_spacing": 2.0}]}
    p = write_yaml(doc)
    out = tmp_path / "l.layout.yaml"
    r = cli("route", p, "--out", out, "--weights", "length")
    assert r.exit_code == 0, r.stderr
    lay = load_layout(out)
    w = next(x for x in lay.routes if x.pipe == "w")
    g = next(x for x in lay.routes if x.pipe == "g")
    assert len(w.hangers) == math.ceil((6.0 + 1.5) / 1.5) - 1 and len(g.hangers) == math.ceil((6.0 + 2.0) / 2.0) - 1
    assert all(h.hung and h.support in ("beam", "ceiling") and h.rod <= MAX_ROD for h in w.hangers + g.hangers)
    assert any(h.support == "beam" for h in w.hangers)
    assert json.loads(cli("score", out, "--json").stdout)["routes"][0]["status"] == "routed"
    data = yaml.safe_load(out.read_text())
    data["routes"][0]["hangers"][1]["rod"] += 0.1
    out.write_text(yaml.safe_dump(data, sort_keys=False))
    r = cli("score", out, "--json")
    assert r.exit_code != 0 or "invalid" in r.stdout
    assert "hangers[1]" in r.stdout + r.stderr
    data["routes"][0]["hangers"].pop()
    out.write_text(yaml.safe_dump(data, sort_keys=False))
    assert "hanger(s), the route needs" in (lambda r: r.stdout + r.stderr)(cli("score", out, "--json"))


def test_a_hanger_under_a_crossing_pipe_moves_along_its_run_within_the_rules():
    scene = Scene("x", (6.0, 6.0, 3.0), (), (), 0.1, ("ceiling",))
    pts = [(0.0, 3.0, 2.0), (6.0, 3.0, 2.0)]
    before = positions(pts, 1.5)
    assert [round(float(q[0]), 6) for q in before] == [0.75, 2.25, 3.75, 5.25]
    crossing = (pieces([(2.25, 0.0, 2.4), (2.25, 6.0, 2.4)]), 0.05)  # right over the second hanger
    got = route_hangers(pts, 0.1, "water", scene, [crossing], spacing=1.5)
    assert all(h.hung and h.support == "ceiling" for h in got)
    xs = [h.at[0] for h in got]
    # Its neighbours are a full spacing away, so it cannot move: two take its place, either side of the pipe
    # over it, at the nearest places whose rods keep 5 mm + 5 cm off that pipe.
    assert xs == [0.75, 2.15, 2.35, 3.75, 5.25]
    gaps = np.diff([-0.75] + xs + [6.75])
    assert gaps.max() <= 1.5 + 1e-9
    # With room to move (at 1.6 m the hangers are 1.52 m apart), it moves instead: 5 cm, its rod then 6 cm off.
    moved = [h.at[0] for h in route_hangers(pts, 0.1, "water", scene, [crossing], spacing=1.6)]
    assert moved == [0.72, 2.19, 3.76, 5.28]
    assert np.diff([-0.8] + moved + [6.8]).max() <= 1.6 + 1e-9
    blocked = route_hangers(pts, 0.1, "water", scene, [(pieces([(0.0, 3.0, 2.4), (6.0, 3.0, 2.4)]), 0.05)], 1.5)
    assert not any(h.hung for h in blocked) and all("another pipe in the way" in h.reason for h in blocked)


def test_render_draws_each_pipes_hangers_and_marks_those_without_support(cli, write_yaml, tmp_path):
    from pipetool.layout import load_layout_with_scene
    from pipetool.render import build_model

    doc = {"format": "pipetool/scene-1", "name": "drawn", "cell": 0.1, "room": [6.0, 3.0, 3.0],
           "supports": ["ceiling"], "hangers": {"max_rod": 1.0},
           "pipes": [{"id": "hi", "start": [0.0, 1.05, 2.55], "end": [6.0, 1.05, 2.55], "system": "water"},
                     {"id": "lo", "start": [0.0, 2.05, 0.55], "end": [6.0, 2.05, 0.55], "system": "water"}]}
    out = tmp_path / "l.layout.yaml"
    assert cli("route", write_yaml(doc), "--out", out, "--weights", "length").exit_code == 0
    lay, scene = load_layout_with_scene(out)
    hi = next(r for r in lay.routes if r.pipe == "hi")
    lo = next(r for r in lay.routes if r.pipe == "lo")
    assert all(h.hung for h in hi.hangers) and not any(h.hung for h in lo.hangers)  # 2.4 m to the ceiling
    model, legend = build_model(scene, [lay])
    nodes = model.metadata["nodes"]
    assert nodes["hangers_astar_hi"]["group"] == "hanger" and "unhung_astar_lo" in nodes
    assert {x.label for x in legend} >= {"hanger", "no support"}
    glb = tmp_path / "x.glb"
    assert cli("render", out, "--out", glb).exit_code == 0
    import json
    import struct

    data = glb.read_bytes()
    size = struct.unpack_from("<I", data, 12)[0]
    gltf = json.loads(data[20:20 + size])
    assert {"hanger", "hanger without support"} <= {m["name"] for m in gltf["materials"]}


def test_a_bend_hanger_that_moves_keeps_the_spacing_and_no_rod_passes_its_own_pipe():
    """Found in review: a bend's hanger moved within 0.3 m of its corner without regard to its neighbours, and a
    rod could run through the pipe's own other run."""
    from pipetool.scene import Obstacle

    pts = [(0.0, 2.0, 2.0), (5.0, 2.0, 2.0), (5.0, 2.6, 2.0)]
    duct = Obstacle("duct", (4.6, 0.0, 2.3), (5.0, 2.02, 2.5))  # over the last 0.4 m before the corner
    scene = Scene("x", (6.0, 4.0, 3.0), (duct,), (), 0.1, ("ceiling",))
    got = route_hangers(pts, 0.1, "water", scene, [], spacing=1.0)
    arc = [h.at[0] if abs(h.at[1] - 2.0) < 1e-9 else 5.0 + h.at[1] - 2.0 for h in got]
    assert not got[5].hung and "no ceiling" in got[5].reason  # boxed in by the rules: kept, with the reason
    assert np.diff([-0.5] + arc + [6.1]).max() <= 1.0 + 1e-9  # every place within the spacing, hung or not
    # A pipe doubling back 0.4 m over itself: its lower run's rods may not go up through the upper run.
    up = Scene("u", (6.0, 4.0, 3.0), (), (), 0.1, ("ceiling",))
    loop = [(0.0, 2.0, 1.5), (4.0, 2.0, 1.5), (4.0, 2.0, 1.9), (0.0, 2.0, 1.9)]
    for h in route_hangers(loop, 0.1, "water", up, [], spacing=3.0):
        if h.at[2] == 1.5:
            assert not h.hung and "its own pipe in the way" in h.reason


def test_score_checks_a_networks_hangers_and_a_hanger_without_a_rod(cli, tmp_path):
    from pathlib import Path

    import yaml

    room = Path(__file__).parents[1] / "examples" / "hangers-room.yaml"
    out = tmp_path / "l.layout.yaml"
    assert cli("route", room, "--out", out).exit_code == 0
    doc = yaml.safe_load(out.read_text())
    net = next(k for k, r in enumerate(doc["routes"]) if "branches" in r)
    doc["routes"][net]["hangers"][0]["rod"] += 0.5
    bad = tmp_path / "net.layout.yaml"
    bad.write_text(yaml.safe_dump(doc, sort_keys=False))
    r = cli("score", bad)
    assert r.exit_code == 1 and f"routes[{net}].hangers[0]" in r.stderr
    doc = yaml.safe_load(out.read_text())
    del doc["routes"][0]["hangers"][0]["rod"]
    bad.write_text(yaml.safe_dump(doc, sort_keys=False))
    r = cli("score", bad)
    assert r.exit_code == 1 and "needs axis, rod, end and support" in r.stderr and "Traceback" not in r.stderr
