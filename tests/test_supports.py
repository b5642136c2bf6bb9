"""A scene with supports routes, scores, renders and exports as before; layouts record the supports, and a
layout whose scene's supports changed is refused."""

from __future__ import annotations

import pytest
import yaml

from conftest import tiny_scene


def test_gen_writes_the_supports(cli, tmp_path):
    assert cli("gen", "--n", "1", "--out", tmp_path).exit_code == 0
    doc = yaml.safe_load((tmp_path / "room_0000.yaml").read_text())
    assert doc["supports"] == ["column", "beam", "wall"]


def test_route_score_render_export_with_supports(cli, write_yaml, tmp_path):
    p = write_yaml(tiny_scene(supports=["column", "floor"]))
    out = tmp_path / "l.layout.yaml"
    r = cli("route", p, "--out", out)
    assert r.exit_code == 0, r.output
    lay = yaml.safe_load(out.read_text())
    assert lay["supports"] == ["column", "floor"]
    assert cli("score", out).exit_code == 0
    r = cli("render", out, "--out", tmp_path / "l.glb")
    assert r.exit_code == 0, r.output
    pytest.importorskip("ifcopenshell")
    r = cli("export", out, "--ifc", tmp_path / "l.ifc")
    assert r.exit_code == 0, r.output


def test_changing_the_supports_invalidates_the_layout(cli, write_yaml, tmp_path):
    """The scene hash covers the supports: score refuses a layout whose scene's supports changed since."""
    p = write_yaml(tiny_scene())
    out = tmp_path / "l.layout.yaml"
    assert cli("route", p, "--out", out).exit_code == 0
    doc = yaml.safe_load(p.read_text())
    doc["supports"] = ["column", "beam", "wall", "floor"]
    p.write_text(yaml.safe_dump(doc, sort_keys=False))
    r = cli("score", out)
    assert r.exit_code == 1 and r.stderr.startswith(f"Error: {out}: scene_sha256: {p} is another scene than the one this layout was routed on, or has changed since")


def test_a_layout_claiming_other_supports_is_refused(cli, write_yaml, tmp_path):
    p = write_yaml(tiny_scene())
    out = tmp_path / "l.layout.yaml"
    assert cli("route", p, "--out", out).exit_code == 0
    text = out.read_text()
    assert "supports: [column, beam, wall]\n" in text
    out.write_text(text.replace("supports: [column, beam, wall]\n", "supports: [floor]\n"))
    r = cli("score", out)
    assert r.exit_code == 1 and r.stderr == (f"Error: {out}: supports: routed with floor, the scene now has column, "
                                             f"beam, wall; route it again\n")
    out.write_text(text.replace("supports: [column, beam, wall]\n", "supports: [roof]\n"))
    r = cli("score", out)
    assert r.exit_code == 1 and "supports[0]: 'roof' is not one of" in r.stderr


def test_supports_change_the_optimum(cli, write_yaml, tmp_path):
    """The same room with the floor as the only support: the route drops to the floor; with the ceiling, it
    rises to it (with an installation weight that makes the detour pay)."""
    doc = tiny_scene(room=[1.0, 0.6, 0.8], obstacles=[],
                     pipes=[{"id": "p1", "start": [0.0, 0.35, 0.45], "end": [1.0, 0.35, 0.45]}])
    heights = {}
    for face in ("floor", "ceiling"):
        p = write_yaml(tiny_scene(**{**doc, "supports": [face]}), f"{face}.yaml")
        out = tmp_path / f"{face}.layout.yaml"
        assert cli("route", p, "--out", out, "--weights", "length=0.5,elbow=1,install=1").exit_code == 0
        cells = yaml.safe_load(out.read_text())["routes"][0]["cells"]
        heights[face] = (min(c[2] for c in cells), max(c[2] for c in cells))
    assert heights["floor"][0] == 0 and heights["ceiling"][1] == 7
