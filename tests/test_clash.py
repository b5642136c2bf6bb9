"""pipetool clash: a layout's pieces against the model's elements, planted clashes found, BCF read by bcf-client."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

ifcopenshell = pytest.importorskip("ifcopenshell")

from pipetool.cli import app  # noqa: E402
from pipetool.layout import load_layout  # noqa: E402
from test_ifc import placed, run, small_model  # noqa: E402


def _cli(*args):
    return CliRunner().invoke(app, [str(a) for a in args], catch_exceptions=False)


@pytest.fixture(scope="module")
def routed(tmp_path_factory):
    """The small model, a scene of one pipe across it (imported), and its layout."""
    d = tmp_path_factory.mktemp("clash")
    model = small_model(d / "small.ifc")
    ports = d / "ports.yaml"
    ports.write_text(json.dumps({"coords": "model", "pipes": [
        {"id": "a", "start": [0.0, 3500.0, 1500.0], "end": [6000.0, 3500.0, 1500.0], "diameter": 0.1,
         "system": "water"}]}))
    scene = d / "s.yaml"
    assert _cli("import", model, "--storey", "Ground", "--region", "0,0,6,4", "--ports", ports,
                "--out", scene).exit_code == 0
    lay = d / "s.layout.yaml"
    assert _cli("route", scene, "--out", lay).exit_code == 0
    return {"dir": d, "model": model, "layout": lay}


def _plant(model: Path, out: Path, lo, hi, name: str = "cabinet") -> str:
    """A copy of the model with a furnishing element (a class import leaves out) filling the box lo-hi (metres);
    its GlobalId."""
    f = ifcopenshell.open(str(model))
    body = next(c for c in f.by_type("IfcGeometricRepresentationSubContext") if c.ContextIdentifier == "Body")
    el = run(f, "root.create_entity", ifc_class="IfcFurnishingElement", name=name)
    size = np.subtract(hi, lo)
    rep = run(f, "geometry.add_wall_representation", context=body, length=float(size[0]), height=float(size[2]),
              thickness=float(size[1]))
    run(f, "geometry.assign_representation", product=el, representation=rep)
    placed(f, el, tuple(float(v) for v in lo))  # metres: the API converts to the model's units
    storey = next(s for s in f.by_type("IfcBuildingStorey") if s.Name == "Ground")
    run(f, "spatial.assign_container", products=[el], relating_structure=storey)
    f.write(str(out))
    return el.GlobalId


def _names(layout: Path) -> list[str]:
    from pipetool.ifc.clash import layout_pieces
    from pipetool.layout import load_layout_with_scene

    lay, scene = load_layout_with_scene(layout)
    return [s.name for s in layout_pieces(scene, lay)]


def _run_of(layout: Path):
    """Pipe a's first level run along x: (x0, x1, y, z) in metres."""
    pts = np.array(load_layout(layout).routes[0].points)
    for a, b in zip(pts[:-1], pts[1:]):
        if abs(b[0] - a[0]) > 1.0 and abs(b[1] - a[1]) < 1e-9 and abs(b[2] - a[2]) < 1e-9:
            return min(a[0], b[0]), max(a[0], b[0]), a[1], a[2]
    raise AssertionError("no long run along x")


def test_a_clean_layout_has_no_clash_and_its_own_exported_pipes_are_skipped(routed):
    r = _cli("clash", routed["layout"], "--ifc", routed["model"], "--json")
    assert r.exit_code == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["clashes"] == [] and doc["pieces"] > 3 and doc["elements"] >= 5  # beam, wall, 2 columns, plate, slab
    # a rod ends flat on its support, a pipe flat at its port: neither reaches in, whatever the tolerance
    tight = json.loads(_cli("clash", routed["layout"], "--ifc", routed["model"], "--json", "--tolerance",
                            "0.0001").stdout)
    assert tight["clashes"] == [] and any("hanger" in n for n in _names(routed["layout"]))
    out = routed["dir"] / "with-pipes.ifc"
    assert _cli("export", routed["layout"], "--ifc", out, "--into", routed["model"]).exit_code == 0
    r = _cli("clash", routed["layout"], "--ifc", out)
    assert r.exit_code == 0 and "0 clash(es)" in r.stderr
    # the GlobalIds clash names are the ones export wrote, for every piece and hanger
    f = ifcopenshell.open(str(out))
    written = {e.Name: e.GlobalId for e in f.by_type("IfcPipeSegment") + f.by_type("IfcPipeFitting")
               + f.by_type("IfcDiscreteAccessory")}
    from pipetool.ifc.clash import layout_pieces
    from pipetool.layout import load_layout_with_scene

    lay, scene = load_layout_with_scene(routed["layout"])
    named = {s.name: s.guid for s in layout_pieces(scene, lay)}
    assert named == written and any("hanger" in n for n in named)
    # the same layout into the model that has it already would repeat those GlobalIds: refused, nothing written
    again = routed["dir"] / "twice.ifc"
    r = _cli("export", routed["layout"], "--ifc", again, "--into", out)
    assert r.exit_code == 1 and "is in the model already" in r.stderr and not again.exists()
    assert len(r.stderr.strip().splitlines()) == 1
    # and a model that has not the scene's storey is not the one it came from
    other = small_model(routed["dir"] / "other.ifc")
    r = _cli("clash", routed["layout"], "--ifc", other)
    assert r.exit_code == 1 and "has no storey" in r.stderr


def test_a_planted_element_is_found_with_its_depth_and_the_bcf_opens_in_bcf_client(routed):
    x0, x1, y, z = _run_of(routed["layout"])
    r = 0.05
    lo = ((x0 + x1) / 2 - 0.2, y + r - 0.008, z - 0.3)  # its face 8 mm into the pipe's side
    hi = ((x0 + x1) / 2 + 0.2, y + r + 0.2, z + 0.3)
    planted = routed["dir"] / "planted.ifc"
    gid = _plant(routed["model"], planted, lo, hi)
    bcf_path = routed["dir"] / "clashes.bcf"
    res = _cli("clash", routed["layout"], "--ifc", planted, "--json", "--bcf", bcf_path)
    assert res.exit_code == 3, res.stderr
    clashes = json.loads(res.stdout)["clashes"]
    assert {c["element_guid"] for c in clashes} == {gid}
    assert all(c["pipe"] == "a" and c["element_class"] == "IfcFurnishingElement" for c in clashes)
    import ifcopenshell.geom

    settings = ifcopenshell.geom.settings()
    settings.set("use-world-coords", True)
    f = ifcopenshell.open(str(planted))  # held: an element outlives no file
    box = ifcopenshell.geom.create_shape(settings, f.by_guid(gid))
    near_y = float(np.asarray(box.geometry.verts).reshape(-1, 3)[:, 1].min())
    assert r - (near_y - y) > 0.005  # planted as meant: deeper than the default tolerance
    segments = [c for c in clashes if " segment " in c["piece"]]
    assert len(segments) == 1 and segments[0]["depth_m"] == pytest.approx(r - (near_y - y), abs=2e-4)
    # the hanger there holds the pipe to the wall right behind the cabinet: its clamp is in it too
    assert all(" segment " in c["piece"] or " hanger " in c["piece"] for c in clashes)
    assert all(lo[0] - r <= c["at_m"][0] <= hi[0] + r for c in clashes)
    # a tolerance above the segment's depth leaves the hanger's clash alone; the table names the element
    loose = _cli("clash", routed["layout"], "--ifc", planted, "--tolerance", "0.009", "--json")
    assert [c["piece"] for c in json.loads(loose.stdout)["clashes"]] == [
        c["piece"] for c in clashes if " hanger " in c["piece"] and c["depth_m"] > 0.009]
    table = _cli("clash", routed["layout"], "--ifc", planted)
    assert table.exit_code == 3 and gid in table.stdout and "cabinet" in table.stdout

    from bcf.v2.bcfxml import BcfXml

    with BcfXml.load(str(bcf_path)) as bcf:
        topics = bcf.topics
        assert len(topics) == len(clashes)
        for handler in topics.values():
            assert handler.topic.topic_type == "Clash" and "cabinet" in handler.topic.title
            views = handler.viewpoints
            assert len(views) == 1
            vis = next(iter(views.values())).visualization_info
            sel = {c.ifc_guid for c in vis.components.selection.component}
            assert gid in sel and len(sel) == 2
            assert sel - {gid} <= {c["piece_guid"] for c in clashes}
            cam = vis.perspective_camera
            assert cam is not None and cam.field_of_view == 60


def test_a_pipe_through_an_imported_obstacle_is_a_clash_with_it(routed, tmp_path):
    """Remove the column from the scene after routing: a layout routed through where it stands clashes with it."""
    import yaml

    scene_doc = yaml.safe_load(Path(routed["dir"] / "s.yaml").read_text())
    columns = [o for o in scene_doc["obstacles"] if o["kind"] == "column"]
    assert columns
    scene_doc["obstacles"] = [o for o in scene_doc["obstacles"] if o["kind"] != "column"]
    col = columns[0]
    x = round((col["min"][0] + col["max"][0]) / 2, 1) + 0.05  # a cell centre through it
    scene_doc["pipes"] = [{"id": "t", "start": [x, 0.0, 1.55], "end": [x, 4.0, 1.55], "system": "water"}]
    s2 = tmp_path / "through.yaml"
    s2.write_text(yaml.safe_dump(scene_doc, sort_keys=False))
    lay2 = tmp_path / "through.layout.yaml"
    assert _cli("route", s2, "--out", lay2, "--weights", "length").exit_code == 0
    res = _cli("clash", lay2, "--ifc", routed["model"], "--json")
    assert res.exit_code == 3
    hit = json.loads(res.stdout)["clashes"]
    assert {c["element_class"] for c in hit} == {"IfcColumn"} and all(c["depth_m"] > 0.05 for c in hit)


def test_clash_errors_are_one_line(routed, tmp_path, write_yaml):
    from conftest import tiny_scene

    s = write_yaml(tiny_scene())
    lay = tmp_path / "t.layout.yaml"
    assert _cli("route", s, "--out", lay).exit_code == 0
    r = _cli("clash", lay, "--ifc", routed["model"])
    assert r.exit_code == 1 and "not imported from an IFC model" in r.stderr
    r = _cli("clash", routed["layout"], "--ifc", tmp_path / "nope.ifc")
    assert r.exit_code == 1 and "nope.ifc" in r.stderr
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1
