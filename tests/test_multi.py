"""Thick pipes, clearances, drainage and the routing order (issue 5, first part)."""

from __future__ import annotations

import numpy as np
import yaml

from pipetool.methods import make_solver
from pipetool.objective import PRESETS
from pipetool.layout import Layout, Route, load_layout
from pipetool.objective import move_headings
from pipetool.occupancy import body, footprint, grow
from pipetool.router import route_scene
from pipetool.scene import scene_from_dict

from conftest import assert_same_on_one_and_two_threads, tiny_scene


def gap_room(gap_m: float, diameter: float) -> dict:
    """2.0 x 1.0 x 1.0 m, a wall across x = 0.9-1.1 m with a full-height slot from y = 0.4 m, `gap_m` wide:
    its free cells are those whose centres fall strictly inside it (the walls' faces block inclusively)."""
    y0, y1 = 0.4, round(0.4 + gap_m, 6)
    return tiny_scene(room=[2.0, 1.0, 1.0], obstacles=[
        {"kind": "wall", "min": [0.9, 0.0, 0.0], "max": [1.1, y0, 1.0]},
        {"kind": "wall", "min": [0.9, y1, 0.0], "max": [1.1, 1.0, 1.0]}],
        pipes=[{"id": "p1", "start": [0.0, 0.45, 0.45], "end": [2.0, 0.55, 0.55], "diameter": diameter}])


def test_a_thick_pipe_does_not_pass_a_narrow_gap():
    w = PRESETS["length"]
    assert route_scene(scene_from_dict(gap_room(0.2, 0.3)), make_solver("astar"), w, "x").routes[0].status == "failed"
    # The centreline runs through cell centres: a 0.2 m pipe takes a cell either side of its own, so it needs
    # a gap of three cells; a 0.1 m pipe passes two.
    assert route_scene(scene_from_dict(gap_room(0.2, 0.2)), make_solver("astar"), w, "x").routes[0].status == "failed"
    for gap, dia in ((0.2, 0.1), (0.3, 0.2)):
        lay = route_scene(scene_from_dict(gap_room(gap, dia)), make_solver("astar"), w, "x")
        assert lay.routes[0].status == "routed", dia
    lay = route_scene(scene_from_dict(gap_room(0.3, 0.3)), make_solver("dijkstra"), w, "x")
    assert lay.routes[0].status == "routed"
    # and the body really fits: it never overlaps the walls
    scene = scene_from_dict(gap_room(0.3, 0.3))
    from pipetool.grid import blocked_grid

    b = body(lay.routes[0].cells, scene.shape, footprint(scene.pipes[0], scene.cell))
    assert not (b & blocked_grid(scene)).any()


def test_a_failure_says_what_blocks_the_pipe():
    """The pipe's size, the narrowest place and the obstacles either side; or the port that is walled in."""
    w = PRESETS["length"]
    lay = route_scene(scene_from_dict(gap_room(0.15, 0.3)), make_solver("astar"), w, "x")
    assert lay.routes[0].reason == (
        "no route from start cell [0, 4, 4] to end cell [19, 5, 5] through free cells: a 0.3 m pipe with 0 m "
        "clearance takes 3 cells across (0.30 m: its body, on the cells its section reaches, and its clearance), "
        "and the way narrows to 1 cell (0.10 m) at (1.05, 0.45, 0.55) m, cell [10, 4, 5] (between obstacles[0] "
        "(wall) and obstacles[1] (wall))")
    doc = gap_room(0.15, 0.1)
    doc["obstacles"].append({"kind": "column", "min": [1.1, 0.0, 0.0], "max": [1.3, 1.0, 1.0]})  # seals the slot
    reason = route_scene(scene_from_dict(doc), make_solver("astar"), w, "x").routes[0].reason
    assert reason.endswith(": its end is walled in (the 700 free cells around it lead to no way to its start; "
                           "between obstacles[2] (column) and obstacles[1] (wall))"), reason
    # A gap wider than the pipe that the grid shows too narrow (0.2 m: two cells for a 0.15 m pipe's three).
    reason = route_scene(scene_from_dict(gap_room(0.2, 0.15)), make_solver("astar"), w, "x").routes[0].reason
    assert reason.endswith("; at a cell of 0.05 m it takes 0.15 m, so the finer grid may let it pass"), reason
    # A 0.2 m pipe in a 0.2 m slot takes five 0.05 m cells (0.25 m) and seven 0.025 m ones: no finer grid helps.
    reason = route_scene(scene_from_dict(gap_room(0.2, 0.2)), make_solver("astar"), w, "x").routes[0].reason
    assert "narrows to 2 cells (0.20 m)" in reason and "finer" not in reason, reason


def test_grow_is_a_box_dilation():
    m = np.zeros((7, 7, 7), dtype=bool)
    m[3, 3, 3] = True
    g = grow(m, 1, 2)
    assert g.sum() == 4 ** 3 and g[2:6, 2:6, 2:6].all()


def test_pipes_keep_their_clearance():
    doc = tiny_scene(room=[2.0, 1.0, 1.0], obstacles=[], pipes=[
        {"id": "a", "start": [0.0, 0.45, 0.45], "end": [2.0, 0.45, 0.45], "diameter": 0.1, "clearance": 0.1},
        {"id": "b", "start": [0.0, 0.75, 0.45], "end": [2.0, 0.45, 0.75], "diameter": 0.2, "clearance": 0.0}])
    scene = scene_from_dict(doc)
    lay = route_scene(scene, make_solver("astar"), PRESETS["length+elbow+install"], "x")
    assert [r.status for r in lay.routes] == ["routed", "routed"]
    assert [r.pipe for r in lay.routes] == ["b", "a"]  # the larger diameter goes first
    fa, fb = (footprint(p, scene.cell) for p in scene.pipes)
    ra = next(r for r in lay.routes if r.pipe == "a")
    rb = next(r for r in lay.routes if r.pipe == "b")
    # Bodies stay at least max(clearance) = 1 cell apart: a's body grown by 1 never meets b's body.
    assert not (grow(body(ra.cells, scene.shape, fa), 1, 1) & body(rb.cells, scene.shape, fb)).any()


def test_drainage_never_rises_and_goes_first(cli, write_yaml, tmp_path):
    doc = tiny_scene(room=[2.0, 1.0, 1.0], obstacles=[
        {"kind": "beam", "min": [0.9, 0.0, 0.0], "max": [1.1, 1.0, 0.5]}], pipes=[
        {"id": "w", "start": [0.0, 0.25, 0.45], "end": [2.0, 0.25, 0.45], "system": "water"},
        {"id": "dr", "start": [0.0, 0.75, 0.85], "end": [2.0, 0.75, 0.65], "system": "drainage"}])
    out = tmp_path / "l.layout.yaml"
    assert cli("route", write_yaml(doc), "--out", out).exit_code == 0
    lay = load_layout(out)
    assert [r.pipe for r in lay.routes] == ["dr", "w"]
    assert not (move_headings(lay.routes[0].cells) == 4).any()
    assert cli("score", out).exit_code == 0
    # rising drainage is refused by the router and caught by the scorer
    doc["pipes"][1]["end"] = [2.0, 0.75, 0.95]
    r = cli("route", write_yaml(doc, "up.yaml"), "--out", tmp_path / "up.layout.yaml")
    assert r.exit_code == 3 and "drainage cannot rise" in r.stderr


def test_the_scorer_catches_rising_drainage():
    from pipetool.objective import Weights
    from pipetool.layout import Layout, Route
    from pipetool.scoring import score_routes

    scene = scene_from_dict(tiny_scene(room=[1.0, 0.5, 1.0], obstacles=[], pipes=[
        {"id": "dr", "start": [0.0, 0.25, 0.45], "end": [1.0, 0.25, 0.45], "system": "drainage"}]))
    cells = [[0, 2, 4], [1, 2, 4]] + [[i, 2, 5] for i in range(1, 9)] + [[8, 2, 4], [9, 2, 4]]
    lay = Layout("x", "", "astar", Weights(1, 0, 0), (Route("dr", "routed", np.array(cells)),))
    (score,) = score_routes(scene, lay)
    assert score.status == "invalid" and score.problems == ("routes[0].cells[2]: drainage rises (moves up along +z)",)


def test_thick_pipes_validate_in_the_scorer(cli, write_yaml, tmp_path):
    doc = gap_room(0.3, 0.3)
    out = tmp_path / "l.layout.yaml"
    assert cli("route", write_yaml(doc), "--out", out).exit_code == 0
    assert cli("score", out).exit_code == 0
    lay = yaml.safe_load(out.read_text())
    cells = lay["routes"][0]["cells"]
    # shift the whole route one cell towards a wall of the slot: the body would touch the wall
    lay["routes"][0]["cells"] = [[i, j + 1, k] for i, j, k in cells]
    out.write_text(yaml.safe_dump(lay))
    r = cli("score", out)
    assert r.exit_code == 1 and ("is blocked" in r.stderr or "is not the start cell" in r.stderr)


ORDER_ROOM = {
    # 9 x 5 x 2 cells. A divider at y = 2 with one door at x = 4, z = 0. Pipe b (priority 1, so first) runs
    # straight along y = 3 through the cell that pipe a needs just past the door; b could hop over in z = 1.
    "format": "pipetool/scene-1", "name": "order", "cell": 0.1, "room": [0.9, 0.5, 0.2],
    "obstacles": [{"kind": "wall", "min": [0.0, 0.2, 0.0], "max": [0.4, 0.3, 0.2]},
                  {"kind": "wall", "min": [0.5, 0.2, 0.0], "max": [0.9, 0.3, 0.2]},
                  {"kind": "wall", "min": [0.42, 0.22, 0.12], "max": [0.48, 0.28, 0.18]}],
    "pipes": [{"id": "a", "start": [0.45, 0.0, 0.05], "end": [0.45, 0.5, 0.05]},
              {"id": "b", "start": [0.0, 0.35, 0.05], "end": [0.9, 0.35, 0.05], "priority": 1}]}


def test_negotiation_resolves_a_failure_caused_by_order(cli, write_yaml, tmp_path):
    from pipetool.occupancy import forbidden_cells
    from pipetool.grid import blocked_grid, install_field, pipe_ports
    from pipetool.occupancy import usable_cells
    from pipetool.solvers.exact import find_route

    scene = scene_from_dict(ORDER_ROOM)
    w = PRESETS["length+elbow+install"]
    # In order alone, b's best route takes the cell past the door and a has no way left:
    ports = [pipe_ports(scene, p) for p in scene.pipes]
    static = blocked_grid(scene)
    b = find_route(usable_cells(static, ports, 1), install_field(static), *ports[1], w).cells
    fa = footprint(scene.pipes[0], scene.cell)
    blocked = forbidden_cells(static, fa, ports[0], [(b, footprint(scene.pipes[1], scene.cell))])
    assert find_route(usable_cells(blocked, ports, 0), install_field(blocked), *ports[0], w).cells is None
    # Negotiation moves b over the top and both are laid, clash-free.
    out = tmp_path / "l.layout.yaml"
    r = cli("route", write_yaml(ORDER_ROOM), "--out", out)
    assert r.exit_code == 0, r.output
    lay = load_layout(out)
    assert [x.status for x in lay.routes] == ["routed", "routed"] and lay.iterations >= 1
    assert "negotiation" in r.stderr
    assert cli("score", out).exit_code == 0


class _NotExact:
    """A router that is not exact, as the learned router is not (route_scene then repairs by rip-up instead of
    negotiating): A*'s routes, each failure with a reason, as the learned router gives one."""

    name, exact = "stand-in", False

    def solve(self, problem, weights, **kw):
        from dataclasses import replace

        from pipetool.solvers.exact import AStar

        res = AStar().solve(problem, weights)
        return res if res.cells is not None else replace(res, reason="did not reach the end")


def test_repair_by_ripup_resolves_a_failure_caused_by_order_for_a_router_that_is_not_exact():
    scene = scene_from_dict(ORDER_ROOM)
    w = PRESETS["length+elbow+install"]
    in_order = route_scene(scene, _NotExact(), w, "order.yaml", negotiation=False)
    assert [(x.pipe, x.status) for x in in_order.routes] == [("b", "routed"), ("a", "failed")]
    # a reaches its end alone; repair gives it that route and lays b again around it, over the top.
    lay = route_scene(scene, _NotExact(), w, "order.yaml")
    assert [x.status for x in lay.routes] == ["routed", "routed"], [x.reason for x in lay.routes]
    assert lay.iterations is None and all(x.lone_cost is None for x in lay.routes)
    cells = {x.pipe: x.cells for x in lay.routes}
    assert cells["b"][:, 2].max() == 1 and not in_order.routes[0].cells[:, 2].any()
    assert not {tuple(c) for c in cells["a"]} & {tuple(c) for c in cells["b"]}
    from pipetool.scoring import score_routes

    assert [s.status for s in score_routes(scene, lay)] == ["routed", "routed"]


def test_generated_multi_pipe_rooms_have_no_clashes():
    from pipetool.generate import GenConfig, generate_room
    from pipetool.scoring import score_routes

    for seed in range(4):
        scene = generate_room(seed, 3, GenConfig(pipes=4, ducts=1))
        lay = route_scene(scene, make_solver("astar"), PRESETS["length+elbow+install"], "x")
        scores = score_routes(scene, lay)
        assert all(s.status != "invalid" for s in scores), [s.problems for s in scores]


def test_score_names_clashing_and_too_close_pairs():
    from pipetool.objective import Weights
    from pipetool.layout import Layout, Route
    from pipetool.scoring import score_routes

    scene = scene_from_dict(tiny_scene(room=[1.0, 0.5, 0.3], obstacles=[], pipes=[
        {"id": "a", "start": [0.0, 0.15, 0.15], "end": [1.0, 0.15, 0.15], "clearance": 0.1},
        {"id": "b", "start": [0.0, 0.25, 0.15], "end": [1.0, 0.35, 0.15]}]))
    a = np.array([[i, 1, 1] for i in range(10)])
    # b runs right beside a (no free cell between them: inside a's 0.1 m clearance), then steps away
    beside = np.array([[i, 2, 1] for i in range(9)] + [[8, 3, 1], [9, 3, 1]])
    lay = Layout("x", "", "astar", Weights(1, 0, 0), (Route("a", "routed", a), Route("b", "routed", beside)))
    assert "routes[1]: within the 0.1 m clearance of pipe a (routes[0])" in score_routes(scene, lay)[1].problems
    # b dips into a's cells: a clash
    crossing = np.array([[0, 2, 1], [1, 2, 1], [2, 2, 1], [2, 1, 1], [3, 1, 1], [3, 2, 1]]
                        + [[i, 2, 1] for i in range(4, 9)] + [[8, 3, 1], [9, 3, 1]])
    lay = Layout("x", "", "astar", Weights(1, 0, 0), (Route("a", "routed", a), Route("b", "routed", crossing)))
    assert "routes[1]: clashes with pipe a (routes[0])" in score_routes(scene, lay)[1].problems


def test_meets_agrees_with_the_dilated_grid():
    from pipetool.occupancy import Footprint, meets, zone_count

    rng = np.random.default_rng(7)
    shape = (24, 24, 24)
    for _ in range(500):
        fa, fb = Footprint(*map(int, rng.integers(0, 3, 3))), Footprint(*map(int, rng.integers(0, 3, 3)))
        a = rng.integers(0, 24, (int(rng.integers(1, 6)), 3))
        b = rng.integers(0, 24, (int(rng.integers(1, 6)), 3))
        assert meets(a, fa, b, fb) == bool(zone_count([(b, fb)], fa, shape)[tuple(a.T)].any())


def test_ripup_lowers_the_total_and_stays_above_the_lone_bounds():
    """Rip-up for cost never ends above plain sequential routing in the same order, ends below it in rooms
    where a pipe's lone route was blocked by one laid before it, and never below the sum of the pipes'
    lone optima (each pipe's cost counts structure only, so that sum bounds every layout)."""
    from pipetool.objective import integer_weights
    from pipetool.generate import GenConfig, generate_room
    from pipetool.occupancy import routing_order
    from pipetool.problem import SceneProblems
    from pipetool.solvers.exact import AStar

    w = PRESETS["length+elbow+install"]
    lower = compared = 0
    for seed in range(14, 36):
        scene = generate_room(seed, 0, GenConfig(pipes=4, size=(5.0, 5.0, 3.0)))
        ours = route_scene(scene, make_solver("astar"), w, "x")
        plain = route_scene(scene, make_solver("astar"), w, "x", order=routing_order(scene.pipes), negotiation=False)
        if ours.iterations is not None or not all(r.routed for r in plain.routes):
            continue  # order alone left a pipe out: negotiation's case, not rip-up's
        assert all(r.routed for r in ours.routes)
        total = sum(r.metrics.cost for r in ours.routes)
        prep = SceneProblems(scene)
        bound = sum(AStar().solve(prep.problem(n), w).cost for n in range(len(scene.pipes))) * float(
            integer_weights(w)[3])
        assert bound - 1e-6 <= total <= sum(r.metrics.cost for r in plain.routes) + 1e-6
        lower += total < sum(r.metrics.cost for r in plain.routes) - 1e-6
        compared += 1
    assert compared >= 6 and lower >= 3


def slope_room(end_z: float, min_slope=0.02) -> dict:
    """A 6 m corridor, 0.5 m wide and 1 m high, with a drainage pipe from wall x=0 to wall x=6."""
    return tiny_scene(room=[6.0, 0.5, 1.0], obstacles=[], pipes=[
        {"id": "d1", "start": [0.0, 0.25, 0.85], "end": [6.0, 0.25, end_z], "system": "drainage",
         "min_slope": min_slope}])


def test_min_slope_falls_a_cell_every_run_limit():
    from pipetool.objective import level_runs
    from pipetool.scoring import score_routes

    w = PRESETS["length+elbow+install"]
    scene = scene_from_dict(slope_room(0.25))
    lay = route_scene(scene, make_solver("astar"), w, "x")
    r = lay.routes[0]
    assert r.routed and max(level_runs(r.cells)) <= 50 and 4 not in move_headings(r.cells)
    assert "min_slope 0.02: a continuous fall, at least" in r.note  # its points slope (tests/test_fall.py)
    assert score_routes(scene, lay)[0].status == "routed"
    # Without the slope rule the cheapest route runs level for more than 50 moves.
    flat = scene_from_dict(tiny_scene(room=[6.0, 0.5, 1.0], obstacles=[], pipes=[
        {"id": "d1", "start": [0.0, 0.25, 0.85], "end": [6.0, 0.25, 0.25], "system": "drainage"}]))
    free_route = route_scene(flat, make_solver("astar"), w, "x").routes[0]
    assert max(level_runs(free_route.cells)) > 50
    # The scorer refuses that level route for the pipe with a min_slope.
    bad = Layout("x", "", "astar", w, (Route("d1", "routed", free_route.cells, metrics=free_route.metrics),))
    problems = score_routes(scene, bad)[0].problems
    longest = max(level_runs(free_route.cells))
    assert any(f"drainage runs {longest} cells level, more than the 50 its min_slope 0.02 allows" in p
               for p in problems)


def test_min_slope_that_the_room_cannot_give_fails_with_the_reason():
    lay = route_scene(scene_from_dict(slope_room(0.85)), make_solver("astar"), PRESETS["length"], "x")
    assert lay.routes[0].status == "failed"
    assert "falling a cell at least every 50 cells of run (drainage, min_slope 0.02)" in lay.routes[0].reason


def test_min_slope_only_on_drainage(cli, write_yaml):
    doc = slope_room(0.25)
    doc["pipes"][0]["system"] = "water"
    r = cli("route", str(write_yaml(doc)))
    assert r.exit_code == 1
    assert "pipes[0].min_slope: only a drainage pipe has a minimum slope (system is water)" in r.stderr


def test_the_drl_mask_forces_a_fall_after_the_run_limit():
    from pipetool.rl.env import RoutingTask

    scene = scene_from_dict(slope_room(0.25, min_slope=0.25))  # at most 4 cells level
    task = RoutingTask.for_pipe(scene, 0)
    assert task.max_run == 4
    for _ in range(4):
        assert task.action_mask()[0]
        task.move(0)
    mask = task.action_mask()
    assert not mask[:4].any() and mask[5] and not mask[4]
    task.move(5)
    assert task.action_mask()[0]


def test_drl_routes_thick_pipes_one_after_another_without_clashes():
    """--method drl in multi-pipe scenes: each pipe sees the grid dilated for its body and clearance, with
    the pipes before it as obstacles. The shipped model was trained on 0.1 m pipes; here, over generated
    rooms with 0.1-0.3 m pipes, every route it lays must be valid and clash-free, and most pipes get one."""
    from pathlib import Path

    from pipetool.generate import GenConfig, generate_room
    from pipetool.rl.modelfile import load_policy
    from pipetool.rl.solver import LearnedSolver
    from pipetool.scoring import score_routes

    model = Path(__file__).resolve().parents[1] / "pipetool" / "models" / "drl-length+elbow+install.zip"
    policy = load_policy(model)
    routed = total = thick = 0
    for seed in range(4):
        scene = generate_room(seed, 7, GenConfig(pipes=4))
        lay = route_scene(scene, LearnedSolver(policy), PRESETS["length+elbow+install"], "x")
        scores = score_routes(scene, lay)
        assert all(s.status != "invalid" for s in scores), [s.problems for s in scores]
        dia = {p.id: p.diameter for p in scene.pipes}
        routed += sum(r.routed for r in lay.routes)
        thick += sum(r.routed and dia[r.pipe] > 0.1 for r in lay.routes)
        total += len(lay.routes)
    assert thick >= 1 and routed >= 0.6 * total, (routed, total, thick)


def test_gen_drain_slope_changes_only_the_slopes(cli, tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    assert cli("gen", "--n", "3", "--pipes", "8", "--out", str(a)).exit_code == 0
    assert cli("gen", "--n", "3", "--pipes", "8", "--drain-slope", "0", "--out", str(b)).exit_code == 0
    with_slope = [yaml.safe_load(p.read_text()) for p in sorted(a.glob("*.yaml"))]
    without = [yaml.safe_load(p.read_text()) for p in sorted(b.glob("*.yaml"))]
    slopes = [p.get("min_slope") for d in with_slope for p in d["pipes"]]
    assert 0.01 in slopes and all(s in (None, 0.01) for s in slopes)
    assert all(p.get("system") == "drainage" for d in with_slope for p in d["pipes"] if "min_slope" in p)
    for d in with_slope:
        for p in d["pipes"]:
            p.pop("min_slope", None)
    assert with_slope == without


def test_threads_change_no_route(monkeypatch):
    """The lone routes on two threads and the search one pipe ahead give the same layouts as one thread,
    and the routes searched ahead are taken where they still hold."""
    import pipetool.router as router
    from pipetool.generate import GenConfig, generate_room

    taken = []
    real_take = router._Ahead.take

    def spy(self, m, placed):
        res, t = real_take(self, m, placed)
        taken.append(res is not None)
        return res, t

    monkeypatch.setattr(router._Ahead, "take", spy)
    w = PRESETS["length+elbow+install"]
    for seed in range(14, 17):
        scene = generate_room(seed, 0, GenConfig(pipes=10, size=(8.0, 8.0, 3.0)))
        assert_same_on_one_and_two_threads(monkeypatch, scene, w, seed)
    assert any(taken) and not all(taken)  # both outcomes of searching ahead happened


def test_layouts_report_each_pipes_lone_cost(tmp_path):
    """With several pipes an exact method writes each route's lone cost, a lower bound of its cost, and the
    layout file keeps it."""
    from pipetool.generate import GenConfig, generate_room
    from pipetool.layout import save_layout

    w = PRESETS["length+elbow+install"]
    above = 0
    for seed in range(14, 18):
        scene = generate_room(seed, 0, GenConfig(pipes=6, size=(6.0, 6.0, 3.0)))
        lay = route_scene(scene, make_solver("astar"), w, "x")
        for r in lay.routes:
            if r.routed:
                assert r.lone_cost is not None and r.lone_cost <= r.metrics.cost + 1e-6
                above += r.lone_cost < r.metrics.cost - 1e-6
        save_layout(lay, tmp_path / "l.yaml")
        assert [r.lone_cost for r in load_layout(tmp_path / "l.yaml").routes] == [r.lone_cost for r in lay.routes]
    assert above > 0  # some pipes paid for the others
    one = generate_room(1, 0)
    assert route_scene(one, make_solver("astar"), w, "x").routes[0].lone_cost is None  # one pipe: its cost is it


def test_a_thick_pipe_as_drawn_keeps_off_every_obstacle():
    """The pipe every output draws, a cylinder of its diameter round the route's points (cell centres and the
    exact ports), stays clear of every obstacle box of the scene, for diameters that take an even and an odd
    number of cells' width: its body on the grid covers all of its section, not a cell-aligned square beside it."""
    from pipetool.generate import GenConfig, generate_room
    from pipetool.scene import scene_from_dict, scene_to_dict

    checked = 0
    for seed in range(4):
        doc = scene_to_dict(generate_room(seed, 0, GenConfig(pipes=2, size=(4.0, 3.0, 2.5))))
        for pipe, dia in zip(doc["pipes"], (0.15, 0.2)):
            pipe.update(diameter=dia, system="water", min_slope=None, clearance=0.0)
        scene = scene_from_dict(doc)
        lay = route_scene(scene, make_solver("astar"), PRESETS["length+elbow+install"], "x")
        lo = np.array([o.min for o in scene.obstacles])
        hi = np.array([o.max for o in scene.obstacles])
        for r in lay.routes:
            if not r.routed:
                continue
            radius = next(p.diameter for p in scene.pipes if p.id == r.pipe) / 2
            pts = np.asarray(r.points)
            for a, b in zip(pts[:-1], pts[1:]):
                n = max(2, int(np.linalg.norm(b - a) / 0.01))
                for q in a + (b - a) * np.linspace(0.0, 1.0, n)[:, None]:
                    gap = np.linalg.norm(np.maximum(np.maximum(lo - q, q - hi), 0.0), axis=1)
                    # 1 mm: the voxels treat a face within a millimetre of a cell as reaching into it
                    assert gap.min() >= radius - 1e-3 - 1e-9, (seed, r.pipe, q.tolist(), float(gap.min()))
            checked += 1
    assert checked >= 6


def test_route_says_what_a_many_pipe_total_is(cli, write_yaml, tmp_path):
    """Several pipes: the total, and that it is not a joint optimum (why two exact methods may differ)."""
    doc = scene_from_dict(ORDER_ROOM)
    r = cli("route", write_yaml(ORDER_ROOM), "--out", tmp_path / "o.layout.yaml")
    assert r.exit_code == 0
    total = sum(x.metrics.cost for x in load_layout(tmp_path / "o.layout.yaml").routes)
    assert f"order: total cost {total:g} over 2 routed pipe(s): each pipe's route is the cheapest that keeps off " \
           f"the pipes laid before it" in r.stderr and "may end with different totals" in r.stderr
    assert doc.name == "order"
