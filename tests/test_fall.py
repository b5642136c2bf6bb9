"""Continuous falls (pipetool.fall): a drainage pipe with a min_slope is laid at a gradient, not stepped."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipetool.fall import gradients
from pipetool.layout import load_layout
from pipetool.problem import SceneProblems
from pipetool.scene import load_scene


def room(pipes, obstacles=(), size=(6.0, 1.2, 1.0)) -> dict:
    return {"format": "pipetool/scene-1", "name": "falls", "cell": 0.1, "room": list(size),
            "obstacles": list(obstacles), "pipes": pipes}


def clear_of_everything(scene, lay, pid: str, samples: int = 4000) -> list[str]:
    """Where the sloped centreline of `pid` leaves the cells its body may take: every point of it must lie, in
    its cell column, between the centres of two cells the pipe may use with the other pipes laid (then its body
    and clearance are covered by theirs there). Returns the places it does not."""
    prep = SceneProblems(scene)
    index = {p.id: n for n, p in enumerate(scene.pipes)}
    n = index[pid]
    placed = [(np.asarray(r.cells), prep.fps[index[r.pipe]]) for r in lay.routes if r.pipe != pid and r.routed]
    usable = prep.problem(n, placed).usable
    pts = np.asarray(next(r for r in lay.routes if r.pipe == pid).points)
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    s = np.linspace(0.0, seg.sum(), samples)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    bad = []
    c = scene.cell
    shape = np.array(usable.shape)
    for v in s:
        k = min(int(np.searchsorted(cum, v, side="right")) - 1, len(seg) - 1)
        p = pts[k] + (pts[k + 1] - pts[k]) * ((v - cum[k]) / seg[k] if seg[k] else 0.0)
        i, j = (int(np.clip(np.floor(p[a] / c), 0, shape[a] - 1)) for a in (0, 1))
        t = p[2] / c - 0.5
        # (to a micrometre: a point where the line turned by under a microradian was dropped)
        ks = {int(np.clip(np.floor(t + 1e-5), 0, shape[2] - 1)), int(np.clip(np.ceil(t - 1e-5), 0, shape[2] - 1))}
        inside = all(0 <= p[a] <= scene.room[a] for a in range(3))
        if inside and not all(usable[i, j, kk] for kk in ks):
            bad.append(f"{p.round(3).tolist()}")
    return bad


def test_a_drainage_pipe_falls_continuously_and_stays_clear(cli, write_yaml, tmp_path):
    pipes = [{"id": "d", "start": [0.0, 0.55, 0.85], "end": [6.0, 0.55, 0.35], "system": "drainage",
              "min_slope": 0.02},
             {"id": "w", "start": [0.0, 0.25, 0.55], "end": [6.0, 0.95, 0.55], "system": "water"}]
    beam = {"kind": "beam", "min": [2.5, 0.0, 0.7], "max": [2.8, 1.2, 1.0]}  # the drain has to pass under it
    p = write_yaml(room(pipes, [beam]))
    out = tmp_path / "l.layout.yaml"
    r = cli("route", p, "--out", out)
    assert r.exit_code == 0, r.stderr
    lay, scene = load_layout(out), load_scene(p)
    d = next(x for x in lay.routes if x.pipe == "d")
    assert "a continuous fall, at least" in (d.note or "")
    g = gradients(d.points)
    falls = [x for x in g if x is not None]
    assert falls and min(falls) >= 0.02 - 1e-12  # every piece falls at least 2 %, none is level
    assert np.allclose(d.points[0], pipes[0]["start"]) and np.allclose(d.points[-1], pipes[0]["end"])
    # The grid route's cells stay what the router laid; only the centreline is sloped.
    assert len(d.points) < len(d.cells)
    assert clear_of_everything(scene, lay, "d") == []
    # score reports the smallest gradient.
    import json

    r = cli("score", out, "--json")
    assert r.exit_code == 0, r.stderr
    rows = {x["pipe"]: x for x in json.loads(r.stdout)["routes"]}
    assert rows["d"]["min_gradient"] == pytest.approx(min(falls), abs=1e-9) and rows["w"]["min_gradient"] is None
    assert "least fall %" in cli("score", out).stdout


def test_the_check_finds_a_centreline_that_leaves_its_cells(cli, write_yaml, tmp_path):
    """The clearance check above is not vacuous: lowering the sloped pipe by two cells puts it in the beam."""
    import yaml

    pipes = [{"id": "d", "start": [0.0, 0.55, 0.85], "end": [6.0, 0.55, 0.35], "system": "drainage",
              "min_slope": 0.02}]
    beam = {"kind": "beam", "min": [2.5, 0.0, 0.0], "max": [2.8, 1.2, 0.5]}
    p = write_yaml(room(pipes, [beam]))
    out = tmp_path / "l.layout.yaml"
    assert cli("route", p, "--out", out).exit_code == 0
    doc = yaml.safe_load(out.read_text())
    assert clear_of_everything(load_scene(p), load_layout(out), "d") == []
    doc["routes"][0]["points"] = [[x, y, z - 0.4] for x, y, z in doc["routes"][0]["points"]]
    out.write_text(yaml.safe_dump(doc, sort_keys=False))
    assert clear_of_everything(load_scene(p), load_layout(out), "d") != []


def test_a_route_no_fall_fits_is_routed_again_or_stays_stepped_with_a_note(cli, write_yaml, tmp_path):
    """Over a beam with a gap of two cells under the ceiling, level with the start: a continuous fall from the
    start cannot pass it, and no steeper staircase can either; the route stays stepped and says why."""
    pipes = [{"id": "d", "start": [0.0, 0.55, 0.85], "end": [6.0, 0.55, 0.25], "system": "drainage",
              "min_slope": 0.01}]
    beam = {"kind": "beam", "min": [3.0, 0.0, 0.0], "max": [3.2, 1.2, 0.8]}
    p = write_yaml(room(pipes, [beam]))
    out = tmp_path / "l.layout.yaml"
    r = cli("route", p, "--out", out)
    assert r.exit_code == 0, r.stderr
    d = load_layout(out).routes[0]
    assert "stepped, not sloped" in d.note
    assert min(x for x in gradients(d.points) if x is not None) == 0.0  # its level runs remain, and say so


def test_ifc_export_states_each_drainage_segments_gradient(cli, write_yaml, tmp_path):
    ifcopenshell = pytest.importorskip("ifcopenshell")
    import ifcopenshell.util.element

    pipes = [{"id": "d", "start": [0.0, 0.55, 0.85], "end": [6.0, 0.55, 0.35], "system": "drainage",
              "min_slope": 0.02}]
    p = write_yaml(room(pipes))
    out = tmp_path / "l.layout.yaml"
    assert cli("route", p, "--out", out).exit_code == 0
    ifc = tmp_path / "x.ifc"
    assert cli("export", out, "--ifc", ifc).exit_code == 0
    f = ifcopenshell.open(str(ifc))
    segs = f.by_type("IfcPipeSegment")
    assert segs
    for s in segs:
        occ = ifcopenshell.util.element.get_psets(s)["Pset_PipeSegmentOccurrence"]
        depth = s.Representation.Representations[0].Items[0].Depth
        assert occ["InvertElevation"] >= -1e-9 and (occ.get("Gradient", math.inf) >= 0.02 - 1e-9), s.Name
        assert depth > 0
    assert all("Gradient" in ifcopenshell.util.element.get_psets(s)["Pset_PipeSegmentOccurrence"] for s in segs)


def test_a_route_no_fall_fits_is_routed_again_with_more_drops(cli, write_yaml, tmp_path):
    """The gap over the beam lies level with the start, so no continuous fall passes it; but the beam leaves
    the far half of the room open: the pipe is routed again with more drops, round the beam, and falls."""
    pipes = [{"id": "d", "start": [0.0, 0.55, 0.85], "end": [6.0, 0.55, 0.25], "system": "drainage",
              "min_slope": 0.01}]
    beam = {"kind": "beam", "min": [3.0, 0.0, 0.0], "max": [3.2, 1.2, 0.8]}
    p = write_yaml(room(pipes, [beam], size=(6.0, 2.4, 1.0)))
    out = tmp_path / "l.layout.yaml"
    r = cli("route", p, "--out", out)
    assert r.exit_code == 0, r.stderr
    d = load_layout(out).routes[0]
    assert "routed again with a drop at least every" in d.note, d.note
    assert min(x for x in gradients(d.points) if x is not None) >= 0.01 - 1e-12
    assert clear_of_everything(load_scene(p), load_layout(out), "d") == []


from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402


@settings(max_examples=60, deadline=None)
@given(st.integers(10, 60), st.lists(st.integers(0, 60), min_size=2, max_size=6), st.integers(0, 3))
def test_in_open_space_every_staircase_the_run_limit_allows_gets_a_fall(max_run, runs, drop):
    """A staircase with a drop (of 1 + `drop` cells) at least every max_run / 2 cells of run, from a wall port at
    a cell's centre height to the far wall, in free space. Where it falls a cell more end to end than the
    gradient 1 / max_run needs, fall_profile finds a line; every line it finds falls at least that everywhere,
    keeps within two cells of the staircase and ends on both ports. (A staircase falling one cell over max_run
    moves and the two half cells at its face ports falls less than 1 / max_run on average: no line there.)"""
    from pipetool.fall import fall_profile

    half = max_run // 2
    runs = [max(1, min(runs[0], half))] + [min(r, half) for r in runs[1:]]
    cell = 0.1
    levels = sum(1 + drop for _ in runs[1:]) + 1
    nz = levels + 6
    cells, i, k = [], 0, nz - 3
    for n, run in enumerate(runs):
        for _ in range(run + 1 if n == 0 else run):
            cells.append((i, 0, k))
            i += 1
        if n < len(runs) - 1:
            for _ in range(1 + drop):
                k -= 1
                cells.append((i - 1, 0, k))
    cells = np.array(cells)
    nx = int(cells[:, 0].max()) + 1
    usable = np.ones((nx, 1, nz), dtype=bool)
    start = (0.0, 0.05, (cells[0, 2] + 0.5) * cell)
    end = (nx * cell, 0.05, (cells[-1, 2] + 0.5) * cell)
    m = 1.0 / max_run
    pts, why, held = fall_profile(cells, usable, cell, m, start, end)
    if cells[0, 2] - cells[-1, 2] >= m * nx + 1:  # it falls a cell more than the gradient needs end to end
        assert pts is not None, why
    if pts is None:
        return
    assert np.allclose(pts[0], start) and np.allclose(pts[-1], end)
    falls = [g for g in gradients(pts) if g is not None]
    assert falls and min(falls) >= m - 1e-12
    # Within two cells of the staircase's column heights, everywhere along it.
    for x, _, z in pts:
        col = cells[cells[:, 0] == min(int(x / cell), nx - 1)]
        assert col[:, 2].min() - 2 - 1e-9 <= z / cell - 0.5 <= col[:, 2].max() + 2 + 1e-9
