"""The command line: each command end to end, exit codes, and exact one-line errors."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from pipetool.layout import load_layout

from conftest import tiny_scene


def test_gen_is_byte_identical_for_a_seed(cli, tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    assert cli("gen", "--n", 3, "--seed", 5, "--out", a, "--pipes", 2, "--ducts", 1).exit_code == 0
    assert cli("gen", "--n", 2, "--seed", 5, "--out", b, "--pipes", 2, "--ducts", 1).exit_code == 0
    assert sorted(p.name for p in a.iterdir()) == ["room_0000.yaml", "room_0001.yaml", "room_0002.yaml"]
    for p in b.iterdir():
        assert p.read_bytes() == (a / p.name).read_bytes()
    c = tmp_path / "c"
    cli("gen", "--n", 1, "--seed", 6, "--out", c)
    assert (c / "room_0000.yaml").read_bytes() != (a / "room_0000.yaml").read_bytes()


def test_route_then_score(cli, tmp_path):
    cli("gen", "--n", 3, "--seed", 1, "--out", tmp_path / "s")
    scenes = sorted((tmp_path / "s").glob("*.yaml"))
    r = cli("route", *scenes, "--method", "astar", "--out", tmp_path / "l", "--jobs", 2)
    assert r.exit_code == 0, r.output
    assert "routed 3/3 pipe(s) in 3 scene(s)" in r.stderr
    layouts = sorted((tmp_path / "l").glob("*.layout.yaml"))
    assert [p.name for p in layouts] == ["room_0000.layout.yaml", "room_0001.layout.yaml", "room_0002.layout.yaml"]
    lay = load_layout(layouts[0])
    assert lay.method == "astar" and lay.weights.preset == "length+elbow+install"
    assert lay.routes[0].status == "routed" and len(lay.routes[0].cells) == lay.routes[0].metrics.length_cells + 1
    r = cli("score", *layouts, "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert [x["status"] for x in doc["routes"]] == ["routed"] * 3
    assert doc["aggregate"][0]["success_rate"] == 1.0
    assert doc["routes"][0]["cost"] == lay.routes[0].metrics.cost
    r = cli("score", *layouts, "--csv")
    assert r.stdout.splitlines()[0] == "layout,scene,method,constraint,pipe,status,length_cells,length_m,elbows," \
                                       "install_cells,install_m,cost,time_s"
    assert len(r.stdout.splitlines()) == 4
    r = cli("score", *layouts)
    assert "Table 2" in r.stdout and "100% of 3" in r.stdout


def test_single_scene_to_stdout_and_file(cli, write_yaml, tmp_path):
    p = write_yaml(tiny_scene())
    r = cli("route", p, "--method", "dijkstra", "--weights", "length")
    assert r.exit_code == 0
    doc = yaml.safe_load(r.stdout)
    assert doc["format"] == "pipetool/layout-1" and doc["routes"][0]["metrics"]["length_cells"] == 13
    assert doc["weights"] == {"length": 1.0, "elbow": 0.0, "install": 0.0}
    r = cli("route", p, "--weights", "length=1,elbow=2", "--out", tmp_path / "x.yaml")
    assert r.exit_code == 0 and load_layout(tmp_path / "x.yaml").weights.elbow == 2.0


def test_unreachable_end_exits_3_and_still_writes_the_layout(cli, write_yaml, tmp_path):
    doc = tiny_scene(obstacles=[{"kind": "wall", "min": [0.4, 0.0, 0.0], "max": [0.5, 0.6, 0.5]}])
    p = write_yaml(doc)
    out = tmp_path / "out.layout.yaml"
    r = cli("route", p, "--out", out)
    assert r.exit_code == 3
    assert "tiny: pipe p1: failed: no route from start cell [0, 1, 2] to end cell [9, 1, 2] through free cells" in r.stderr
    lay = load_layout(out)
    assert lay.routes[0].status == "failed" and lay.routes[0].reason.startswith("no route")
    r = cli("score", out, "--json")
    assert r.exit_code == 0 and json.loads(r.stdout)["aggregate"][0]["success_rate"] == 0.0


def test_export_and_render_list_failed_pipes_and_exit_3(cli, write_yaml, tmp_path):
    """A layout with a failed pipe: export and render still write their file with the routed pipe, name the
    failed one with its reason and exit 3; a layout with no routed pipe gets one line (export writes nothing)."""
    import pytest

    pytest.importorskip("ifcopenshell")
    doc = tiny_scene()
    # The end of "cut" is boxed in: walls at x 0.8-0.9 and y 0.3-0.4, and a slab under it.
    doc["obstacles"] = [{"kind": "wall", "min": [0.8, 0.3, 0.0], "max": [0.9, 0.6, 0.5]},
                        {"kind": "wall", "min": [0.9, 0.3, 0.0], "max": [1.0, 0.4, 0.5]},
                        {"kind": "slab", "min": [0.9, 0.3, 0.0], "max": [1.0, 0.6, 0.4]}]
    doc["pipes"] = [{"id": "ok", "start": [0.0, 0.15, 0.15], "end": [1.0, 0.15, 0.15]},
                    {"id": "cut", "start": [0.0, 0.45, 0.45], "end": [1.0, 0.45, 0.45]}]
    p = write_yaml(doc)
    lay = tmp_path / "x.layout.yaml"
    assert cli("route", p, "--out", lay).exit_code == 3
    reason = load_layout(lay).routes[1].reason
    assert load_layout(lay).routes[1].status == "failed" and reason
    r = cli("export", lay, "--ifc", tmp_path / "x.ifc")
    assert r.exit_code == 3, r.output
    assert "1 of 2 pipe(s)" in r.stderr
    assert f"{lay}: pipe cut: failed (not in the file): {reason}" in r.stderr
    assert (tmp_path / "x.ifc").stat().st_size > 0
    r = cli("render", lay, "--out", tmp_path / "x.glb")
    assert r.exit_code == 3, r.output
    assert f"{lay}: pipe cut: failed (not drawn): {reason}" in r.stderr and (tmp_path / "x.glb").exists()
    # Nothing routed: one line, and no IFC file.
    doc["pipes"] = doc["pipes"][1:]
    p2 = write_yaml(doc, "none.yaml")
    lay2 = tmp_path / "none.layout.yaml"
    assert cli("route", p2, "--out", lay2).exit_code == 3
    r = cli("export", lay2, "--ifc", tmp_path / "none.ifc")
    assert r.exit_code == 3
    assert r.stderr.strip().splitlines() == [f"{lay2}: no pipe is routed (1 failed, such as cut: {reason}); "
                                             f"nothing written"]
    assert not (tmp_path / "none.ifc").exists()


def test_two_pipes_route_one_after_another(cli, write_yaml, tmp_path):
    doc = tiny_scene()
    doc["pipes"].append({"id": "p2", "start": [0.0, 0.45, 0.25], "end": [1.0, 0.45, 0.25]})
    out = tmp_path / "two.layout.yaml"
    assert cli("route", write_yaml(doc), "--out", out).exit_code == 0
    lay = load_layout(out)
    a, b = (set(map(tuple, r.cells.tolist())) for r in lay.routes)
    assert not a & b
    assert cli("score", out).exit_code == 0


def test_bad_scene_is_one_line_no_traceback(cli, write_yaml):
    doc = tiny_scene()
    doc["pipes"][0]["end"] = [12.0, 4.0, 3.0]
    p = write_yaml(doc)
    r = cli("route", p)
    assert r.exit_code == 1
    assert r.stderr == f"Error: {p}: pipes[0].end: (12.0, 4.0, 3.0) is outside the room (1.0 x 0.6 x 0.5 m) by more than half a cell (0.05 m)\n"
    r = cli("route", write_yaml("room: [1, 2\n", "bad.yaml"))
    assert r.exit_code == 1 and "line 2, column 1: malformed YAML" in r.stderr and "Traceback" not in r.output


def test_changed_scene_is_refused(cli, write_yaml, tmp_path):
    p = write_yaml(tiny_scene())
    out = tmp_path / "l.layout.yaml"
    cli("route", p, "--out", out)
    p.write_text(p.read_text().replace("name: tiny", "name: tiny2"))
    r = cli("score", out)
    assert r.exit_code == 1
    assert r.stderr.startswith(f"Error: {out}: scene_sha256: {p} is another scene than the one this layout was routed on, or has changed since (file ")
    assert r.stderr.endswith("); route it again\n")


def test_tampered_route_is_invalid(cli, write_yaml, tmp_path):
    p = write_yaml(tiny_scene())
    out = tmp_path / "l.layout.yaml"
    cli("route", p, "--out", out, "--weights", "length")
    doc = yaml.safe_load(out.read_text())
    cells = doc["routes"][0]["cells"]
    del cells[2]  # skip a cell: no longer 6-connected
    out.write_text(yaml.safe_dump(doc))
    r = cli("score", out)
    assert r.exit_code == 1
    assert r.stderr == f"Error: {out}: routes[0].cells[2]: {cells[2]} is not a 6-neighbour of {cells[1]}\n"


def test_output_not_writable_leaves_nothing(cli, write_yaml, tmp_path):
    p = write_yaml(tiny_scene())
    blocker = tmp_path / "afile"
    blocker.write_text("not a folder")
    r = cli("route", p, "--out", blocker / "x.layout.yaml")
    assert r.exit_code == 1
    assert r.stderr == f"Error: {blocker / 'x.layout.yaml'}: cannot write: {blocker} is not a folder\n"
    assert sorted(x.name for x in tmp_path.iterdir()) == ["afile", "scene.yaml"]
    assert blocker.read_text() == "not a folder"


def test_write_failure_removes_the_temp_file(write_yaml, tmp_path, monkeypatch):
    import os

    from pipetool.errors import OutputError
    from pipetool.fileio import write_atomic

    out = tmp_path / "x.yaml"
    out.write_text("old")

    def broken_replace(src, dst):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", broken_replace)
    try:
        write_atomic(out, "new")
    except OutputError as e:
        assert str(e) == f"{out}: cannot write: No space left on device"
    else:
        raise AssertionError("expected OutputError")
    assert out.read_text() == "old" and sorted(x.name for x in tmp_path.iterdir()) == ["x.yaml"]


def test_outputs_get_the_usual_file_mode(cli, write_yaml, tmp_path):
    import os

    p = write_yaml(tiny_scene())
    out = tmp_path / "l.layout.yaml"
    assert cli("route", p, "--out", out).exit_code == 0
    mask = os.umask(0)
    os.umask(mask)
    assert out.stat().st_mode & 0o777 == 0o666 & ~mask


def test_two_scenes_with_one_name_are_refused(cli, write_yaml, tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    a = write_yaml(tiny_scene(), "a/x.yaml")
    b = write_yaml(tiny_scene(), "b/x.yaml")
    r = cli("route", a, b, "--out", tmp_path / "out")
    assert r.exit_code == 2
    assert r.stderr == (f"Error: --out: several scenes would write {tmp_path / 'out' / 'x.layout.yaml'}; "
                        "give scenes distinct file names\n")


def test_existing_output_is_replaced_whole(cli, write_yaml, tmp_path):
    p = write_yaml(tiny_scene())
    out = tmp_path / "l.layout.yaml"
    out.write_text("old")
    assert cli("route", p, "--out", out).exit_code == 0
    assert load_layout(out).routes[0].status == "routed"
    assert [x.name for x in tmp_path.iterdir() if x.name.endswith(".tmp")] == []


def test_usage_errors_exit_2(cli, write_yaml, tmp_path):
    p = write_yaml(tiny_scene())
    r = cli("route", p, "--method", "bfs")
    assert r.exit_code == 2 and r.stderr == "Error: --method: 'bfs' is not one of dijkstra, astar, drl\n"
    r = cli("route", p, "--weights", "heavy")
    assert r.exit_code == 2
    assert r.stderr == ("Error: --weights: 'heavy' is not a preset (length, length+elbow, length+elbow+install) "
                        "or length=A,elbow=B,install=C[,tee=D]\n")
    r = cli("route", p, p)
    assert r.exit_code == 2 and r.stderr == "Error: --out: give a folder when routing more than one scene\n"
    q = write_yaml(tiny_scene(), "other.yaml")
    r = cli("route", p, q, "--out", tmp_path / "one.yaml")
    assert r.exit_code == 2 and not (tmp_path / "one.yaml").exists()
    assert r.stderr == (f"Error: --out: {tmp_path / 'one.yaml'} names a .yaml file, and 2 scenes write a layout "
                        f"each: give a folder\n")
    for bad, why in (("length=1,elbo=2", "'elbo' in 'length=1,elbo=2' is not a term (length, elbow, install, tee); "
                                         "expected a preset (length, length+elbow, length+elbow+install) or "
                                         "length=A,elbow=B,install=C[,tee=D]"),
                     ("length=1,tee=1,tee=2", "tee is given twice in 'length=1,tee=1,tee=2'")):
        r = cli("route", p, "--weights", bad)
        assert r.exit_code == 2 and r.stderr == f"Error: --weights: {why}\n"
    assert cli("route").exit_code == 2


def test_debug_shows_the_traceback(write_yaml):
    p = write_yaml(tiny_scene(room=[1.05, 0.6, 0.5]))
    r = subprocess.run([sys.executable, "-m", "pipetool", "--debug", "route", str(p)], capture_output=True, text=True)
    assert r.returncode == 1 and "Traceback" in r.stderr and "InputError" in r.stderr
    assert "During handling" not in r.stderr  # the error's own traceback, nothing of ours wrapped round it
    r = subprocess.run([sys.executable, "-m", "pipetool", "route", str(p)], capture_output=True, text=True)
    assert r.returncode == 1 and r.stderr == f"Error: {p}: room[0]: 1.05 is not a multiple of cell 0.1\n"


def test_help_does_not_import_heavy_modules():
    code = ("import sys; from pipetool.cli import app; "
            "print(','.join(m for m in ('torch', 'numba', 'scipy', 'pyrender') if m in sys.modules))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert r.stdout.strip() == ""
    r = subprocess.run([sys.executable, "-m", "pipetool", "--help"], capture_output=True, text=True)
    assert r.returncode == 0 and "route" in r.stdout


def test_route_astar_loads_only_what_it_needs(write_yaml, tmp_path):
    """Start-up (issue 10): `route --method astar` on one scene imports neither torch, pyrender, rich's
    progress bars nor scipy.linalg (numba's BLAS probe, skipped by pipetool.jit), and no drl module."""
    p = write_yaml(tiny_scene())
    code = ("import sys, runpy; sys.argv = ['pipetool', 'route', sys.argv[1], '--out', sys.argv[2]]\n"
            "try:\n    runpy.run_module('pipetool', run_name='__main__')\nexcept SystemExit as e:\n"
            "    assert not e.code, e.code\n"
            "bad = ('torch', 'pyrender', 'rich.progress', 'scipy.linalg', 'pipetool.rl.env', 'sb3_contrib')\n"
            "print(','.join(m for m in bad if m in sys.modules))")
    r = subprocess.run([sys.executable, "-c", code, str(p), str(tmp_path / "l.yaml")], capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == ""


def test_readme_commands_are_documented():
    readme = (Path(__file__).parents[1] / "README.md").read_text()
    for cmd in ("pipetool gen", "pipetool route", "pipetool score", "make test", "make reproduce", "make bench"):
        assert cmd in readme, cmd
    from pipetool.cli import app, report_app

    for c in app.registered_commands:  # every command, and every report, has its row in the README
        assert f"`pipetool {c.name or c.callback.__name__}" in readme, c.name
    for c in report_app.registered_commands:
        assert f"report {c.name}" in readme, c.name


def test_bad_layout_files_are_one_line_errors(cli, write_yaml, tmp_path):
    p = write_yaml(tiny_scene())
    out = tmp_path / "l.layout.yaml"
    cli("route", p, "--out", out)
    good = yaml.safe_load(out.read_text())

    def score_with(change) -> str:
        doc = yaml.safe_load(yaml.safe_dump(good))
        change(doc)
        bad = tmp_path / "bad.layout.yaml"
        bad.write_text(yaml.safe_dump(doc))
        r = cli("score", bad)
        assert r.exit_code == 1 and "Traceback" not in r.output
        return r.stderr.removeprefix(f"Error: {bad}: ").rstrip("\n")

    assert score_with(lambda d: d["weights"].update(length=float("nan"))) == \
        "weights.length: expected a finite number, got nan"
    assert score_with(lambda d: d["weights"].update(elbow=-1.0)) == \
        "weights: elbow=-1.0 must be a number from 0 to 1e+06"
    assert score_with(lambda d: d.update(method="bfs")) == "method: 'bfs' is not one of 'dijkstra', 'astar' or 'drl'"
    assert score_with(lambda d: d["routes"][0]["cells"].__setitem__(0, [10**30, 0, 0])).startswith(
        "routes[0].cells[0][0]: input should be less than 2147483648")
    assert score_with(lambda d: d["routes"][0].pop("metrics")) == "routes[0].metrics: missing for a routed pipe"
    assert score_with(lambda d: d["routes"].append(d["routes"][0])) == \
        "routes[1].pipe: 'p1' has a route already at routes[0]"
    empty = tmp_path / "empty.layout.yaml"
    empty.write_text("")
    r = cli("score", empty)
    assert r.exit_code == 1 and r.stderr == f"Error: {empty}: expected a mapping with format: pipetool/layout-1\n"


def test_report_is_a_pipetool_command(cli, write_yaml, tmp_path):
    """`pipetool report` replaced `python -m pipetool.report`: its errors are the usual one line."""
    r = cli("report", "figure3", "--layouts", tmp_path, "--out", tmp_path / "r")
    assert r.exit_code == 1 and r.stderr == (
        f"Error: {tmp_path}: no routed astar__length+elbow+install and drl__length+elbow+install layouts of the "
        f"same scenes (run `make reproduce`, or route them)\n")
    p = write_yaml(tiny_scene())
    out = tmp_path / "l.layout.yaml"
    assert cli("route", p, "--out", out).exit_code == 0
    r = cli("report", "table2", out, "--out", tmp_path / "t2")
    assert r.exit_code == 0 and "| A* | 1, 2, 3 | 100% |" in (tmp_path / "t2.md").read_text()
    assert (tmp_path / "t2.csv").read_text().startswith("algorithm,constraint,routes,success")
    # figure3 with only A* and DRL under one preset: the seven layouts it lacks, named at once.
    lays = tmp_path / "lays"
    for m in ("astar", "drl"):
        assert cli("route", p, "--method", m, "--out", lays / f"{m}__length+elbow+install").exit_code == 0
    r = cli("report", "figure3", "--layouts", lays, "--out", tmp_path / "r")
    assert r.exit_code == 1 and len(r.stderr.splitlines()) == 1
    assert "7 missing: " in r.stderr and r.stderr.count(".layout.yaml") == 7


@pytest.mark.parametrize("args, message", [
    (["route", "x.yaml", "--jobs", "0"], "Error: Invalid value for '--jobs': Input should be greater than or equal "
                                         "to 1 (see 'pipetool route --help')"),
    (["route", "--bogus"], "Error: No such option: --bogus (Possible options: --jobs, --out) (see 'pipetool route "
                           "--help')"),
    (["export"], "Error: Missing argument 'layout'. (see 'pipetool export --help')"),
    (["nosuch"], "Error: No such command 'nosuch'. (see 'pipetool --help')"),
])
def test_usage_errors_are_one_line_with_exit_2(cli, args, message):
    r = cli(*args)
    assert r.exit_code == 2
    assert r.stderr.splitlines() == [message] and r.stdout == ""


def test_route_help_says_what_route_does_and_how_to_install_ray(cli):
    text = " ".join(cli("route", "--help").output.replace("│", " ").split())
    assert "pip install 'pipetool[ray]'" in text
    assert "an exact method's proven minimum cost (astar, dijkstra) or the learned router's policy (drl)" in text
    assert "a beam of its likeliest moves" in text and "greedy masked rollout" not in text


def test_layouts_travel_score_render_and_export_from_any_folder(cli, write_yaml, tmp_path, monkeypatch):
    """The layout names its scene relative to itself: from another folder, score, render and export find it;
    where it is gone, the error names --scene, which each of them takes."""
    work = tmp_path / "work"
    (work / "scenes").mkdir(parents=True)
    (work / "scenes" / "x.yaml").write_text(yaml.safe_dump(tiny_scene()))
    monkeypatch.chdir(work)
    assert cli("route", "scenes/x.yaml", "--out", "layouts").exit_code == 0
    lay = work / "layouts" / "x.layout.yaml"
    assert yaml.safe_load(lay.read_text())["scene"] == "../scenes/x.yaml"
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    rel = "../work/layouts/x.layout.yaml"
    assert cli("score", rel).exit_code == 0
    assert cli("render", rel, "--out", "x.glb").exit_code == 0
    assert cli("export", rel, "--ifc", "x.ifc").exit_code == 0
    moved = tmp_path / "moved.yaml"
    (work / "scenes" / "x.yaml").rename(moved)
    r = cli("export", rel, "--ifc", "y.ifc")
    assert r.exit_code == 1 and r.stderr == (f"Error: {rel}: scene: '../scenes/x.yaml' not found (looked beside the "
                                             f"layout and in the working directory); give the scene file with "
                                             f"--scene\n")
    for args in (["score", rel], ["render", rel, "--out", "y.glb"], ["export", rel, "--ifc", "y.ifc"]):
        r = cli(*args, "--scene", moved)
        assert r.exit_code == 0, (args, r.output)


def test_out_that_is_not_a_folder_says_so(cli, write_yaml, tmp_path):
    from conftest import tiny_scene

    scene = write_yaml(tiny_scene())
    r = cli("route", scene, "--out", "/dev/null")
    assert r.exit_code == 2 and "--out: /dev/null is not a folder, and a layout file's name ends in .yaml" in r.output
    r = cli("route", scene, scene, "--out", "/dev/null")
    assert r.exit_code == 2 and "/dev/null is not a folder; give a folder when routing more than one scene" in r.output
