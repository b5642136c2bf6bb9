"""Branched networks (issue 14): the format, the exact and fast tree methods against brute force, the router,
score, render and export."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from bruteforce import best_tree
from conftest import tiny_scene
from pipetool.errors import InputError
from pipetool.grid import Port, install_field
from pipetool.layout import load_layout
from pipetool.network import DOWN, TreeCells, fittings, int_tree_cost, tree_problems
from pipetool.objective import PRESETS, Weights, integer_tee, integer_weights
from pipetool.problem import PipeProblem
from pipetool.scene import FREE, scene_from_dict
from pipetool.solvers.tree import solve_network
from test_ifc import small, small2x3  # noqa: F401  (the IFC test models, as fixtures)

ROOT = Path(__file__).resolve().parents[1]


def net_scene(**pipe) -> dict:
    """A 1.2 x 0.8 x 0.5 m room, one column, and a water network from wall x=0 to three ends."""
    doc = tiny_scene(room=[1.2, 0.8, 0.5])
    p = {"id": "n1", "start": [0.0, 0.15, 0.25], "ends": [[1.2, 0.15, 0.25], [0.85, 0.8, 0.25], [0.95, 0.45, 0.05]],
         "diameter": 0.1, "system": "water"}
    p.update(pipe)
    doc["pipes"] = [{k: v for k, v in p.items() if v is not None}]
    return doc


def problems(doc) -> list[str]:
    try:
        scene_from_dict(doc, "s.yaml")
    except InputError as e:
        return str(e).split("\n")
    return []


def test_a_network_scene_loads_and_round_trips():
    from pipetool.scene import dump_scene, parse_yaml

    s = scene_from_dict(net_scene(end_dirs=["+x", None, "-z"]), "s.yaml")
    p = s.pipes[0]
    assert p.network and len(p.terminals) == 3 and p.terminal_dirs == ("+x", None, "-z")
    again = scene_from_dict(parse_yaml(dump_scene(s).encode(), "x"), "x")
    assert again.pipes == s.pipes
    drain = scene_from_dict(net_scene(system="drainage", start=None, ends=None, end=[0.0, 0.15, 0.05],
                                      starts=[[1.2, 0.15, 0.35], [0.85, 0.8, 0.35]]), "s.yaml")
    assert drain.pipes[0].root == (0.0, 0.15, 0.05) and len(drain.pipes[0].terminals) == 2
    assert "starts:" in dump_scene(drain) and "ends:" not in dump_scene(drain)


@pytest.mark.parametrize("change, message", [
    ({"end": [1.2, 0.45, 0.25]}, "s.yaml: pipes[0].ends: give either end or ends, not both"),
    ({"ends": [[1.2, 0.15, 0.25]]},
     "s.yaml: pipes[0].ends: 1 terminal(s); a network has 2 to 64 (for one, use end)"),
    ({"ends": [[1.2, 0.15, 0.25], [1.2, 0.15, 0.2]]},
     "s.yaml: pipes[0].ends[1]: (1.2, 0.15, 0.2) is in cell [11, 1, 2], which pipes[0].ends[0] uses already"),
    ({"ends": [[1.2, 0.15, 0.25], [0.5, 0.15, 0.25]]},
     "s.yaml: pipes[0].ends[1]: (1.2, 0.15, 0.25) is inside obstacles[0] (column)".replace("(1.2, 0.15, 0.25)",
                                                                                            "(0.5, 0.15, 0.25)")),
    ({"end_dirs": ["+x"]}, "s.yaml: pipes[0].end_dirs: 1 heading(s) for 3 ends; give one per port (null for any)"),
    ({"ends": None, "end_dirs": ["+x"]}, "s.yaml: pipes[0].end: missing required key"),
    ({"system": "drainage"}, "s.yaml: pipes[0].ends: a drainage network collects several starts into one end; "
                             "give starts and end"),
    ({"start": None, "starts": [[0.0, 0.15, 0.25], [0.0, 0.45, 0.25]], "ends": [[1.2, 0.15, 0.25], [0.85, 0.8, 0.25]]},
     "s.yaml: pipes[0].ends: a network has one start and several ends, or (drainage) several starts and one end"),
    ({"start": None, "starts": [[0.0, 0.15, 0.25], [0.0, 0.45, 0.25]], "ends": None, "end": [1.2, 0.15, 0.25]},
     "s.yaml: pipes[0].starts: only a drainage network collects several starts into one end (system is water); a "
     "water network has one start and several ends"),
    ({"end_dir": "+x"}, "s.yaml: pipes[0].end_dir: a network with ends takes end_dirs, one per port"),
])
def test_bad_networks_get_one_line_naming_the_field(change, message):
    assert problems(net_scene(**change)) == [message]


def test_a_network_with_min_slope_is_refused():
    doc = net_scene(system="drainage", start=None, ends=None, end=[0.0, 0.15, 0.05], min_slope=0.01,
                    starts=[[1.2, 0.15, 0.35], [0.85, 0.8, 0.35]])
    assert problems(doc) == ["s.yaml: pipes[0].min_slope: not supported on a network yet (a drainage network never "
                             "rises; route each branch as a pipe for a minimum slope)"]


def test_sixty_five_terminals_are_too_many():
    ends = [[1.2, 0.05 + 0.1 * (i % 7), 0.05 + 0.1 * (i // 7)] for i in range(35)]
    ends += [[0.05 + 0.1 * i, 0.8, 0.05 + 0.1 * j] for i in range(10) for j in range(3)]
    assert len(ends) == 65
    assert problems(net_scene(ends=ends)) == ["s.yaml: pipes[0].ends: 65 terminal(s); a network has 2 to 64 (for "
                                              "one, use end)"]


# --- the tree's rules -----------------------------------------------------------------------------------


def _tree(*paths):
    return [(t, np.array(c)) for t, c in paths]


def test_fittings_count_tees_and_the_straight_run():
    root = Port((0, 1, 0), 0, (0, 0))
    terms = [Port((4, 1, 0), FREE, None), Port((2, 3, 0), FREE, None)]
    straight = _tree((0, [[0, 1, 0], [1, 1, 0], [2, 1, 0], [3, 1, 0], [4, 1, 0]]),
                     (1, [[2, 1, 0], [2, 2, 0], [2, 3, 0]]))
    assert fittings(straight, root, terms) == (0, 1)  # the run goes straight on, the branch leaves square
    # The run turns at the tee and the branch goes on straight: still a plain tee.
    turned = _tree((1, [[0, 1, 0], [1, 1, 0], [2, 1, 0], [2, 2, 0], [2, 3, 0]]),
                   (0, [[2, 1, 0], [3, 1, 0], [4, 1, 0]]))
    assert fittings(turned, root, terms[::-1]) == (0, 1)
    # Three ends all square to each other: a tee and an elbow.
    up = [Port((2, 1, 2), FREE, None), Port((2, 3, 0), FREE, None)]
    corner = _tree((0, [[0, 1, 0], [1, 1, 0], [2, 1, 0], [2, 1, 1], [2, 1, 2]]), (1, [[2, 1, 0], [2, 2, 0], [2, 3, 0]]))
    assert fittings(corner, root, up) == (1, 1)


def test_tree_problems_name_what_is_wrong():
    usable = np.ones((5, 4, 3), dtype=bool)
    usable[3, 3, 0] = False
    root = Port((0, 1, 0), 0, (0, 0))
    terms = [Port((4, 1, 0), FREE, None), Port((2, 3, 0), FREE, None)]
    good = _tree((0, [[0, 1, 0], [1, 1, 0], [2, 1, 0], [3, 1, 0], [4, 1, 0]]), (1, [[2, 1, 0], [2, 2, 0], [2, 3, 0]]))
    assert tree_problems(good, root, terms, usable) == []
    assert tree_problems(good[:1], root, terms, usable) == ["branches: terminal(s) 1 not reached"]
    shared = _tree((0, [[0, 1, 0], [1, 1, 0], [2, 1, 0], [3, 1, 0], [4, 1, 0]]),
                   (1, [[1, 1, 0], [2, 1, 0], [2, 2, 0], [2, 3, 0]]))
    assert tree_problems(shared, root, terms, usable) == [
        "branches[1].cells[1]: [2, 1, 0] is a cell of branches[0] too; branches share only the tee at a branch's "
        "first cell"]
    floating = _tree((0, [[0, 1, 0], [1, 1, 0], [2, 1, 0], [3, 1, 0], [4, 1, 0]]), (1, [[2, 2, 0], [2, 3, 0]]))
    assert tree_problems(floating, root, terms, usable) == [
        "branches[1].cells[0]: [2, 2, 0] is not on an earlier branch (a branch starts at a tee)"]
    at_port = _tree((0, [[0, 1, 0], [1, 1, 0], [2, 1, 0], [3, 1, 0], [4, 1, 0]]),
                    (1, [[4, 1, 0], [4, 2, 0], [3, 2, 0], [2, 2, 0], [2, 3, 0]]))
    assert tree_problems(at_port, root, terms, usable) == [
        "branches[1].cells[0]: [4, 1, 0] is terminal 0's cell; a tee cannot be at a port"]
    rising = _tree((0, [[0, 1, 0], [1, 1, 0], [2, 1, 0], [3, 1, 0], [4, 1, 0]]),
                   (1, [[2, 1, 0], [2, 2, 0], [2, 3, 0]]))
    high = [Port((4, 1, 0), FREE, None), Port((2, 3, 0), FREE, None)]
    down = _tree((0, [[0, 1, 1], [1, 1, 1], [1, 1, 0], [2, 1, 0], [3, 1, 0], [4, 1, 0]]),
                 (1, [[2, 1, 0], [2, 2, 0], [2, 3, 0]]))
    assert tree_problems(down, Port((0, 1, 1), 0, (0, 0)), high, usable, DOWN) == [
        "branches[0].cells[2]: drainage rises along the flow (the branch moves -z from the outlet towards its inlet)"]
    assert tree_problems(rising, root, terms, usable, DOWN) == []
    cross_terms = terms + [Port((2, 0, 0), FREE, None)]
    cross = good + _tree((2, [[2, 1, 0], [2, 0, 0]]))
    assert tree_problems(cross, root, cross_terms, usable) == [
        "branches: cell [2, 1, 0] joins 4 ends (a cross); at most three meet at a tee"]


# --- exact and fast against brute force -----------------------------------------------------------------


@st.composite
def tiny_networks(draw):
    shape = draw(st.sampled_from([(3, 2, 2), (4, 3, 1), (2, 2, 3), (5, 2, 1), (3, 4, 1), (6, 2, 1)]))
    usable = np.ones(shape, dtype=bool)
    cells = [tuple(int(v) for v in c) for c in np.ndindex(*shape)]
    for c in draw(st.lists(st.sampled_from(cells), max_size=2)):
        usable[c] = False
    root_cell = (0, draw(st.integers(0, shape[1] - 1)), draw(st.integers(0, shape[2] - 1)))
    usable[root_cell] = True
    free = [c for c in cells if usable[c] and c != root_cell]
    k = draw(st.integers(2, 3))
    terms = draw(st.lists(st.sampled_from(free), min_size=k, max_size=k, unique=True))
    heads = [draw(st.sampled_from([FREE, FREE, 0, 2, 5])) for _ in terms]
    preset = draw(st.sampled_from(list(PRESETS) + ["tee"]))
    drain = draw(st.booleans()) and preset != "tee"
    return usable, root_cell, terms, heads, preset, drain


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(tiny_networks())
def test_exact_is_the_brute_force_optimum_and_fast_is_a_valid_tree_above_it(case):
    usable, root_cell, terms, heads, preset, drain = case
    w = Weights(0.5, 5.0, 0.15, 2.0) if preset == "tee" else PRESETS[preset]
    d = install_field(~usable)
    root = Port(root_cell, 0, (0, 0))
    ports = tuple(Port(t, h, None) for t, h in zip(terms, heads))
    problem = PipeProblem.on_grid(usable, root, ports[0], d=d, terminals=ports, no_up=drain)
    ints = (*integer_weights(w)[:3], integer_tee(w))
    banned = DOWN if drain else -1
    exact = solve_network(problem, w, mode="exact")
    fast = solve_network(problem, w, mode="fast")
    best = best_tree(usable, d, root_cell, 0, terms, heads, ints, banned,
                     bound=fast.cost if fast.cost is not None else None)
    if fast.cells is None:  # then no tree exists at all: brute force finds none either
        assert exact.cells is None and best_tree(usable, d, root_cell, 0, terms, heads, ints, banned) is None
        return
    for res in (exact, fast):
        br = res.cells.branches
        assert tree_problems(br, root, ports, usable, banned) == []
        assert res.cost == int_tree_cost(w, br, root, ports, d)
    assert best is not None and exact.cost == best and fast.cost >= best
    assert exact.lower_bound == best
    if fast.lower_bound is not None:
        assert fast.lower_bound <= best


def test_tee_weight_changes_the_optimum():
    usable = np.ones((7, 7, 1), dtype=bool)
    root = Port((0, 3, 0), 0, (0, 0))
    ports = (Port((6, 0, 0), FREE, None), Port((6, 6, 0), FREE, None))
    problem = PipeProblem.on_grid(usable, root, ports[0], terminals=ports)
    cheap = solve_network(problem, Weights(1.0, 0.0, 0.0, 0.0), mode="exact")
    dear = solve_network(problem, Weights(1.0, 0.0, 0.0, 100.0), mode="exact")
    assert fittings(cheap.cells.branches, root, ports)[1] == 1  # one tee: the two ends share the run
    assert dear.cost == int_tree_cost(Weights(1.0, 0.0, 0.0, 100.0), dear.cells.branches, root, ports,
                                      problem.d)
    assert dear.cost > cheap.cost


def test_a_network_costs_less_than_separate_pipes():
    from dataclasses import replace

    from pipetool.solvers.exact import AStar

    usable = np.ones((30, 20, 6), dtype=bool)
    usable[10:12, :14, :] = False
    root = Port((0, 10, 3), 0, (0, 0))
    ports = tuple(Port(c, FREE, None) for c in ((25, 3, 3), (25, 10, 3), (25, 17, 3), (15, 17, 1)))
    problem = PipeProblem.on_grid(usable, root, ports[0], terminals=ports)
    w = PRESETS["length+elbow+install"]
    net = solve_network(problem, w)
    alone = [AStar().solve(replace(problem, terminals=(), end=t), w).cost for t in ports]
    assert net.cost < 0.9 * sum(alone)
    assert net.lower_bound == net.cost  # 4 terminals: exact, proven


# --- end to end ------------------------------------------------------------------------------------------


def test_gen_route_score_render_export_a_networked_room(cli, tmp_path):
    out = tmp_path / "sc"
    r = cli("gen", "--n", "1", "--pipes", "1", "--networks", "3", "--terminals", "3", "--out", str(out))
    assert r.exit_code == 0, r.output
    scene_path = out / "room_0000.yaml"
    scene = scene_from_dict(__import__("yaml").safe_load(scene_path.read_text()), str(scene_path))
    assert [p.system for p in scene.pipes if p.network] == ["water", "sprinkler", "drainage"]
    lay_path = tmp_path / "a.layout.yaml"
    r = cli("route", str(scene_path), "--out", str(lay_path), "--tree", "fast", "--weights", "length+elbow")
    assert r.exit_code == 0, r.output
    assert "tees" in r.stderr
    lay = load_layout(lay_path)
    nets = [x for x in lay.routes if x.network]
    assert len(nets) == 3 and all(x.routed and x.metrics.tees >= 1 for x in nets)
    assert all(x.lower_bound is not None and x.lower_bound <= x.metrics.cost for x in nets)
    r = cli("score", str(lay_path), "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert [x["status"] for x in doc["routes"]] == ["routed"] * 4
    assert {x["pipe"]: x["tees"] for x in doc["routes"]}["n1"] == nets[[x.pipe for x in nets].index("n1")].metrics.tees
    # A tampered tree is caught: two branches sharing a cell.
    text = lay_path.read_text()
    bad = tmp_path / "bad.layout.yaml"
    doc = __import__("yaml").safe_load(text)
    net = next(x for x in doc["routes"] if x["pipe"] == "n1")
    net["branches"][1]["cells"].insert(1, net["branches"][0]["cells"][2])
    bad.write_text(__import__("yaml").safe_dump(doc, sort_keys=False))
    r = cli("score", str(bad), "--scene", str(scene_path))
    assert r.exit_code != 0
    png, glb = tmp_path / "a.png", tmp_path / "a.glb"
    assert cli("render", str(lay_path), "--out", str(png)).exit_code == 0
    assert cli("render", str(lay_path), "--out", str(glb)).exit_code == 0
    import trimesh

    model = trimesh.load(glb)
    tees = [n for n in model.graph.nodes_geometry if n.startswith("tee_")]
    assert len(tees) == sum(x.metrics.tees for x in nets)
    ifc = tmp_path / "a.ifc"
    r = cli("export", str(lay_path), "--ifc", str(ifc))
    assert r.exit_code == 0, r.output
    from pipetool.ifc import read_back

    back = read_back(ifc)
    assert back["tees"] == sum(x.metrics.tees for x in nets) and back["joints"] == []
    import ifcopenshell
    import ifcopenshell.util.system
    import ifcopenshell.validate

    f = ifcopenshell.open(str(ifc))
    log = ifcopenshell.validate.json_logger()
    ifcopenshell.validate.validate(f, log, express_rules=True)
    assert log.statements == []
    junctions = [e for e in f.by_type("IfcPipeFitting") if e.PredefinedType == "JUNCTION"]
    assert len(junctions) == back["tees"]
    for j in junctions:  # three ports, each connected to a piece of its own network
        ports = ifcopenshell.util.system.get_ports(j)
        assert len(ports) == 3
        for p in ports:
            rels = list(p.ConnectedTo) + list(p.ConnectedFrom)
            assert len(rels) == 1
            other = rels[0].RelatedPort if rels[0].RelatingPort == p else rels[0].RelatingPort
            host = ifcopenshell.util.system.get_port_element(other)
            assert host.Name.split(" ")[0] == j.Name.split(" ")[0] and host.is_a() in ("IfcPipeSegment", "IfcPipeFitting")
    from test_ifc import IDS, ids_failures

    assert ids_failures(IDS / "pipes-ifc4.ids", ifc) == []
    from test_gltf import SCRIPT, VALIDATOR

    if (VALIDATOR / "package.json").exists():  # make test installs it; test_gltf says so where it is missing
        r = subprocess.run(["node", str(SCRIPT), str(glb)], capture_output=True, text=True, timeout=60,
                           env={"NODE_PATH": str(VALIDATOR.parent), "PATH": "/usr/bin:/bin"})
        report = json.loads(r.stdout)
        assert (report["errors"], report["warnings"], report["infos"], report["hints"]) == (0, 0, 0, 0), report


def test_drainage_network_never_rises_and_networks_avoid_pipes(cli, tmp_path, write_yaml):
    doc = tiny_scene(room=[1.4, 1.0, 0.6], obstacles=[])
    doc["pipes"] = [
        {"id": "d1", "starts": [[1.4, 0.25, 0.45], [0.75, 1.0, 0.55], [1.05, 0.55, 0.35]], "end": [0.0, 0.45, 0.05],
         "system": "drainage", "diameter": 0.1},
        {"id": "p1", "start": [0.0, 0.75, 0.35], "end": [1.4, 0.75, 0.35], "diameter": 0.1},
    ]
    p = write_yaml(doc)
    out = tmp_path / "l.yaml"
    r = cli("route", str(p), "--out", str(out))
    assert r.exit_code == 0, r.output
    lay = load_layout(out)
    d1 = next(x for x in lay.routes if x.pipe == "d1")
    assert lay.routes[0].pipe == "d1"  # drainage first
    for b in d1.branches:  # from the outlet up to each inlet: never down, so the flow never rises
        assert (np.diff(b.cells[:, 2]) >= 0).all()
    assert cli("score", str(out)).exit_code == 0  # no clash between the network and the pipe


def test_drl_refuses_networks_with_a_reason(tmp_path, write_yaml):
    from pipetool.methods import make_solver
    from pipetool.router import route_scene

    scene = scene_from_dict(net_scene(), "s.yaml")
    lay = route_scene(scene, make_solver("drl", weights=PRESETS["length+elbow"]), PRESETS["length+elbow"], "s.yaml")
    assert lay.routes[0].status == "failed" and "point-to-point pipes only" in lay.routes[0].reason


def test_layout_round_trip_keeps_branches(tmp_path):
    from pipetool.layout import layout_to_dict, save_layout
    from pipetool.methods import make_solver
    from pipetool.router import route_scene

    scene = scene_from_dict(net_scene(), "s.yaml")
    lay = route_scene(scene, make_solver("astar"), PRESETS["length"], "s.yaml")
    save_layout(lay, tmp_path / "l.yaml")
    back = load_layout(tmp_path / "l.yaml")
    assert layout_to_dict(back) == layout_to_dict(lay)
    r = back.routes[0]
    assert isinstance(r.cells, TreeCells) and len(r.cells) == r.metrics.length_cells + 1
    assert "cells" not in layout_to_dict(back)["routes"][0]


@pytest.mark.parametrize("schema", ["IFC4", "IFC2X3"])
def test_a_network_exported_into_a_model_keeps_validators_quiet(schema, small, small2x3, tmp_path, cli, write_yaml):
    """A network given in model coordinates at import, routed, and exported into the model: junctions of the
    schema's kind with three connected ports, 0 validator issues, the IDS passes, the read-back joints meet."""
    import ifcopenshell

    from pipetool.ifc import read_back
    from test_ifc import IDS, ids_failures, schema_problems

    model = small if schema == "IFC4" else small2x3
    ports = write_yaml({"coords": "model", "pipes": [
        {"id": "w", "start": [0.0, 3500.0, 2500.0], "ends": [[6000.0, 500.0, 2500.0], [2500.0, 4000.0, 1500.0],
                                                             [5500.0, 3950.0, 550.0]], "diameter": 0.1,
         "system": "water"}]}, "ports.yaml")
    scene_path, lay_path, out = tmp_path / "s.yaml", tmp_path / "s.layout.yaml", tmp_path / "into.ifc"
    r = cli("import", str(model), "--storey", "Ground", "--region", "0,0,6,4", "--ports", str(ports),
            "--out", str(scene_path))
    assert r.exit_code == 0, r.stderr
    assert cli("route", str(scene_path), "--out", str(lay_path)).exit_code == 0
    lay = load_layout(lay_path)
    tees = lay.routes[0].metrics.tees
    r = cli("export", str(lay_path), "--ifc", str(out), "--into", str(model))
    assert r.exit_code == 0, r.stderr
    back = read_back(out)
    assert back["tees"] == tees >= 1 and back["joints"] == [] and f"{tees} tees" in r.stderr
    assert schema_problems(out) == []
    assert ids_failures(IDS / f"pipes-{schema.lower()}.ids", out) == []
    f = ifcopenshell.open(str(out))
    if schema == "IFC4":
        junctions = [e for e in f.by_type("IfcPipeFitting") if e.PredefinedType == "JUNCTION"]
    else:
        junctions = [r.RelatedObjects for r in f.by_type("IfcRelDefinesByType")
                     if r.RelatingType.is_a("IfcPipeFittingType") and r.RelatingType.PredefinedType == "JUNCTION"]
        junctions = [e for group in junctions for e in group]
        assert all(e.is_a("IfcFlowFitting") for e in junctions)
    assert len(junctions) == tees


def test_propagate_buckets_settle_what_the_heap_settles():
    # The DP's path step on a bucket per cost (limits up to treekernels.BUCKET_LIMIT) against the binary heap
    # it replaced there: the same costs at every state, zero-cost moves, blocked cells, ports and limits included.
    from pipetool.solvers import treekernels as K

    rng = np.random.default_rng(7)
    spread = 0
    for case in range(60):
        nx, ny, nz = rng.integers(4, 9, size=3)
        enter = rng.integers(0 if case % 3 == 0 else 1, 6, size=(nx, ny, nz)).astype(np.int64)
        enter[rng.random(enter.shape) < 0.25] = -1
        enter[[0, -1], :, :] = -1
        enter[:, [0, -1], :] = -1
        enter[:, :, [0, -1]] = -1
        enter[1, 1, 1] = enter[1, 1, 2] = 1
        flat = enter.ravel()
        offs = np.array([ny * nz, -ny * nz, nz, -nz, 1, -1], dtype=np.int64)
        port = rng.random(flat.shape) < 0.05
        T = np.full(flat.size * 6, K.INF, dtype=np.int64)
        seeds = rng.choice(np.flatnonzero(np.repeat(flat >= 0, 6)), size=3, replace=False)
        T[seeds] = rng.integers(0, 8, size=3)
        limit = int(rng.integers(5, 60))
        banned = int(rng.choice([-1, 4]))
        we = int(rng.integers(0, 4))
        got, want = T.copy(), T.copy()
        K._propagate_buckets(flat, offs, got, np.full(T.shape, -1, dtype=np.int32), port, banned, we, limit)
        K._propagate_heap(flat, offs, want, np.full(T.shape, -1, dtype=np.int32), port, banned, we, limit)
        assert np.array_equal(got, want), case
        spread += (want < K.INF).sum() > 10
    assert spread > 40  # the cases do reach well beyond their seeds


def test_tree_exact_refuses_a_network_too_big_for_its_tables_before_routing_anything(cli, write_yaml, monkeypatch):
    """--tree exact checks its tables' size with the scene's memory, before any grid is built or searched."""
    import pipetool.problem

    ends = [[4.0, 0.25 + 0.25 * i, 1.5] for i in range(10)]
    doc = tiny_scene(room=[4.0, 3.0, 3.0], obstacles=[])
    doc["pipes"] = [{"id": "n1", "start": [0.0, 1.5, 1.5], "ends": ends}]
    scene = write_yaml(doc)

    def never(*a, **k):
        raise AssertionError("built the scene's grids before refusing")

    monkeypatch.setattr(pipetool.problem.SceneProblems, "__init__", never)
    r = cli("route", scene, "--tree", "exact")
    assert r.exit_code == 1, r.output
    assert r.stderr.startswith("Error: --tree exact: a network of 10 terminals on 36,000 cells needs 2.5 GiB")
