"""route on a scene of more than 10 pipes: a line as each pipe is placed in order, and the router's progress
calls for every phase."""

from __future__ import annotations

import subprocess
import sys

from pipetool.objective import PRESETS
from pipetool.router import route_scene
from pipetool.methods import make_solver
from pipetool.scene import scene_from_dict


def _doc(n: int) -> dict:
    return {"format": "pipetool/scene-1", "name": "many", "cell": 0.1, "room": [3.0, 2.0, 1.0],
            "obstacles": [{"kind": "column", "min": [1.4, 0.8, 0.0], "max": [1.6, 1.2, 1.0]}],
            "pipes": [{"id": f"p{i}", "start": [0.0, 0.15 + 0.12 * i, 0.55], "end": [3.0, 0.15 + 0.12 * i, 0.55],
                       "diameter": 0.05} for i in range(n)]}


def test_router_reports_each_phase():
    calls = []
    scene = scene_from_dict(_doc(12), "many.yaml")
    layout = route_scene(scene, make_solver("astar"), PRESETS["length+elbow+install"], "many.yaml",
                         progress=lambda *a: calls.append(a))
    phases = [c[0] for c in calls]
    assert phases.count("lone routes") == 12 and sorted(c[1] for c in calls if c[0] == "lone routes") == list(
        range(1, 13))
    placed = [c for c in calls if c[0] == "in order"]
    assert placed and all(c[3] in {p.id for p in scene.pipes} and c[4] > 0 for c in placed)
    assert layout.iterations is not None and any(p.startswith("negotiation") for p in phases)
    # Every lone route's cost is reported as the layout records it.
    lone = {c[3]: c[4] for c in calls if c[0] == "lone routes"}
    assert lone == {r.pipe: r.lone_cost for r in layout.routes}


def test_cli_prints_a_line_as_each_pipe_is_placed(write_yaml, tmp_path):
    for n, shown in ((12, True), (3, False)):
        scene = write_yaml(_doc(n), f"s{n}.yaml")
        r = subprocess.run([sys.executable, "-m", "pipetool", "route", str(scene), "--out",
                            str(tmp_path / f"s{n}.layout.yaml")], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        lines = r.stderr.splitlines()
        placed = [i for i, line in enumerate(lines) if "placed in order" in line]
        if shown:
            assert lines[placed[0]].startswith("many: pipe p") and "placed in order 1/12, cost " in lines[placed[0]]
            final = [i for i, line in enumerate(lines) if " cells, " in line]
            assert len(final) == 12 and max(placed) < min(final)
        else:
            assert not placed


def test_no_network_kernels_for_a_scene_without_networks(write_yaml, tmp_path):
    """Routing pipes only never imports the tree search (its module and its kernels' module)."""
    scene = write_yaml(_doc(3), "s3.yaml")
    code = ("import sys; from pipetool.cli import run; sys.argv = ['pipetool', 'route', sys.argv[1], '--out', "
            "sys.argv[2]]\ntry:\n    run()\nexcept SystemExit as e:\n    assert not e.code, e.code\n"
            "print(sorted(m for m in sys.modules if m.startswith('pipetool.solvers.')))")
    r = subprocess.run([sys.executable, "-c", code, str(scene), str(tmp_path / "s3.layout.yaml")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    loaded = r.stdout.strip().splitlines()[-1]
    assert "pipetool.solvers.exact" in loaded and "tree" not in loaded, loaded
