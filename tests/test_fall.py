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
    prep = SceneProblems(scene, reserve=False)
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


def test_a_falling_pipe_keeps_the_cell_under_it_and_goes_round_what_leaves_it_none(cli, write_yaml, tmp_path):
    """The gap over the beam is two cells, level with the start: a pipe there could not fall. The route keeps
    the cell under each of its cells free for its fall, so it goes round the beam at once and falls, and the
    other pipe, routed after it, keeps off that cell too."""
    pipes = [{"id": "d", "start": [0.0, 0.55, 0.85], "end": [6.0, 0.55, 0.25], "system": "drainage",
              "min_slope": 0.01},
             {"id": "w", "start": [0.0, 1.55, 0.75], "end": [6.0, 1.55, 0.75], "system": "water"}]
    beam = {"kind": "beam", "min": [3.0, 0.0, 0.0], "max": [3.2, 1.2, 0.8]}
    p = write_yaml(room(pipes, [beam], size=(6.0, 2.4, 1.0)))
    out = tmp_path / "l.layout.yaml"
    r = cli("route", p, "--out", out)
    assert r.exit_code == 0, r.stderr
    lay = load_layout(out)
    d = next(x for x in lay.routes if x.pipe == "d")
    assert d.note.startswith("min_slope 0.01: a continuous fall, at least ") and "again" not in d.note, d.note
    assert min(x for x in gradients(d.points) if x is not None) >= 0.01 - 1e-12
    assert clear_of_everything(load_scene(p), lay, "d") == []
    w = next(x for x in lay.routes if x.pipe == "w")
    under = {(i, j, k - 1) for i, j, k in np.asarray(d.cells).tolist()}
    assert not under & {tuple(c) for c in np.asarray(w.cells).tolist()}


def test_a_start_under_its_cells_centre_drops_sooner_so_that_its_line_fits(cli, write_yaml, tmp_path):
    """The start lies 4 cm under its cell's centre, over a shelf that would keep the pipe at the start's level
    for 7 m; a line falling 1 % from there leaves the cells beside such a route after 6 m. The search limits the
    first level run for it (problem.fall_ends: 60 cells here), so the route leaves the shelf sideways sooner,
    and falls on its first route."""
    from pipetool.problem import fall_ends
    from pipetool.grid import Port

    pipes = [{"id": "d", "start": [0.0, 0.55, 0.81], "end": [10.0, 0.55, 0.25], "system": "drainage",
              "min_slope": 0.01}]
    shelf = {"kind": "beam", "min": [0.0, 0.0, 0.6], "max": [7.0, 1.2, 0.7]}
    p = write_yaml(room(pipes, [shelf], size=(10.0, 2.4, 1.0)))
    out = tmp_path / "l.layout.yaml"
    r = cli("route", p, "--out", out)
    assert r.exit_code == 0, r.stderr
    d = load_layout(out).routes[0]
    assert d.note.startswith("min_slope 0.01: a continuous fall"), d.note
    assert min(x for x in gradients(d.points) if x is not None) >= 0.01 - 1e-12
    assert clear_of_everything(load_scene(p), load_layout(out), "d") == []
    runs = level_runs(np.asarray(d.cells))
    assert runs[0] <= 60 < 70
    start = Port((0, 5, 8), 0, (0, 0), (0.0, 0.55, 0.81))
    end = Port((99, 5, 2), 0, (0, 1), (10.0, 0.55, 0.25))
    assert fall_ends(0.01, 100, start, end, 0.1, (10.0, 2.4, 1.0)) == (60, 0, 59)


from hypothesis import given, settings  # noqa: E402
from pipetool.objective import level_runs  # noqa: E402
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


def test_a_falling_pipe_may_use_a_cell_only_with_the_cell_under_it_and_others_keep_off_both():
    """SceneProblems with the reserve: a falling drainage pipe's blocked cells are the plain ones and every cell
    over one of them (the floor layer too), its ports as they were; the cells a falling pipe holds for the pipes
    after it are its route and the cells under it; other pipes are as without the reserve but keep off the cell
    under its start port (its end, on the floor, has none), which its fall keeps whatever order they are laid in."""
    from pipetool.generate import GenConfig, generate_room
    from pipetool.occupancy import with_placed
    from pipetool.scene import scene_to_dict, scene_from_dict

    doc = scene_to_dict(generate_room(3, 0, GenConfig(pipes=4, size=(3.0, 2.5, 2.0))))
    for pipe in doc["pipes"][1:]:
        pipe.update(system="water", min_slope=None)
    doc["pipes"][0].update(system="drainage", min_slope=0.02)
    doc["pipes"][0]["end"][2] = 0.05
    scene = scene_from_dict(doc)
    prep, bare = SceneProblems(scene), SceneProblems(scene, reserve=False)
    rng = np.random.default_rng(1)
    shape = prep.static.shape
    placed = [(np.stack([rng.integers(0, s, 15) for s in shape], axis=1), prep.fps[1])]
    for n in range(len(scene.pipes)):
        for extra in ([], placed):
            plain = bare.blocked(n, extra)
            if n == 0:
                want = plain.copy()
                want[:, :, 1:] |= plain[:, :, :-1]
                want[:, :, 0] = True
                for other in prep.ports[1:]:
                    for port in other:
                        if port.ijk[2] + 1 < shape[2]:
                            want[port.ijk[0], port.ijk[1], port.ijk[2] + 1] = True
                for port in prep.ports[0]:
                    want[port.ijk] = plain[port.ijk]
                assert prep.falls[0] and (prep.blocked(0, extra) == want).all() and want.sum() > plain.sum()
                assert (prep.blocked(0, extra, plain=True) == plain).all()
            else:
                kept = with_placed(plain, prep.fps[n], [(prep.under_ports[0], prep.fps[0])])
                assert not prep.falls[n] and (prep.blocked(n, extra) == kept).all() and kept.sum() > plain.sum()
    start = prep.ports[0][0].ijk
    assert prep.under_ports[0].tolist() == [[start[0], start[1], start[2] - 1]] and prep.ports[0][1].ijk[2] == 0
    cells = np.array([[1, 1, 0], [1, 1, 1], [2, 1, 1]])
    assert sorted(map(tuple, prep.held(0, cells).tolist())) == [(1, 1, 0), (1, 1, 1), (2, 1, 0), (2, 1, 1)]
    assert (prep.held(1, cells) == cells).all() and (bare.held(0, cells) == cells).all()


def _falls_where_assured(seed: int, slope: float, stubs: bool) -> int:
    """A generated room of three pipes (with or without stubs), the first made drainage from its higher port to
    its lower, routed with A*: each falling pipe either keeps the cell under its route and its ends' run limits,
    and then has a continuous fall clear of everything, or says why it does not (no such route, or a port with
    no cell free under it). Returns how many pipes it checked."""
    from pipetool.generate import GenConfig, generate_room
    from pipetool.methods import make_solver
    from pipetool.objective import PRESETS
    from pipetool.router import NO_RESERVE, route_scene
    from pipetool.scene import scene_from_dict, scene_to_dict

    doc = scene_to_dict(generate_room(seed, 0, GenConfig(pipes=3, size=(4.0, 3.0, 2.5))))
    pipe = doc["pipes"][0]
    if pipe["start"][2] < pipe["end"][2]:
        pipe["start"], pipe["end"] = pipe["end"], pipe["start"]
    pipe.update(system="drainage", min_slope=slope)
    doc["stubs"] = stubs  # the other pipes' stubs: the drain keeps its cell under it off them too
    scene = scene_from_dict(doc)
    lay = route_scene(scene, make_solver("astar"), PRESETS["length+elbow+install"], "x.yaml")
    prep = SceneProblems(scene)
    index = {p.id: n for n, p in enumerate(scene.pipes)}
    checked = 0
    for r in lay.routes:
        n = index[r.pipe]
        if not r.routed or not prep.falls[n] or NO_RESERVE in r.note:
            continue
        if any(prep.static[p.ijk[0], p.ijk[1], p.ijk[2] - 1] if p.ijk[2] else True for p in prep.ports[n]):
            continue
        assert "a continuous fall" in r.note, (seed, slope, stubs, r.note)
        assert min(x for x in gradients(r.points) if x is not None) >= scene.pipes[n].min_slope - 1e-12
        assert clear_of_everything(scene, lay, r.pipe) == []
        checked += 1
    return checked


@settings(max_examples=12, deadline=None)
@given(st.integers(0, 10_000), st.sampled_from([0.01, 0.02, 0.05]), st.booleans())
def test_every_exact_drainage_route_that_keeps_its_reserve_falls_continuously(seed, slope, stubs):
    _falls_where_assured(seed, slope, stubs)


def test_a_falling_pipe_keeps_the_cell_under_it_off_the_other_pipes_stubs():
    """Two rooms where the drain's lone route once ran over another pipe's stub (its cell under it taken)."""
    assert _falls_where_assured(6, 0.01, True) + _falls_where_assured(21, 0.05, True) >= 2


def test_a_falling_pipe_holds_the_cells_under_its_ports_its_fall_may_take_and_no_other_pipe_takes_them():
    """Seed 291: rip-up laid p3's lone route level under p1's end port (at its cell's centre), then p1 again with
    its end over it (its search lets a port lie over what it may not have: a port stays where it is). p1's line
    falls into that port from above and never takes the cell under it, which p1 held anyway: p3's own cell was
    then taken for p3's fall, which stayed stepped. Seed 268 at 5 %: p1's lone route ran under p2's start port,
    whose fall needs that cell. A falling pipe holds only the cells under its ports its fall may take (under its
    start, under an end below its cell's centre), and every other pipe keeps off those from the start."""
    from pipetool.scene import scene_from_dict

    assert _falls_where_assured(291, 0.01, False) == 3 and _falls_where_assured(268, 0.05, False) == 2
    pipes = [{"id": "d", "start": [0.0, 0.55, 0.85], "end": [6.0, 0.55, 0.35], "system": "drainage",
              "min_slope": 0.02},
             {"id": "e", "start": [0.0, 0.95, 0.85], "end": [6.0, 0.95, 0.32], "system": "drainage",
              "min_slope": 0.02}]
    prep = SceneProblems(scene_from_dict(room(pipes)))
    assert prep.under_ports[0].tolist() == [[0, 5, 7]]  # its end at its cell's centre: nothing under it
    assert prep.under_ports[1].tolist() == [[0, 9, 7], [59, 9, 2]]  # its end 3 cm under its cell's centre
    cells = np.array([[0, 5, 8], [1, 5, 8], [1, 5, 7], [59, 5, 4], [59, 5, 3]])  # its ports at its ends
    assert sorted(map(tuple, prep.held(0, cells).tolist())) == [(0, 5, 7), (0, 5, 8), (1, 5, 6), (1, 5, 7),
                                                               (1, 5, 8), (59, 5, 3), (59, 5, 4)]
    assert prep.blocked(1)[0, 5, 7] and not prep.blocked(1)[59, 5, 2]  # what d's fall keeps, and not
    assert prep.blocked(0)[59, 9, 2] and not SceneProblems(prep.scene, reserve=False).blocked(0)[59, 9, 2]
