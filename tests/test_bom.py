"""The bill of materials: recomputed from the layout, equal to what the IFC export states."""

from __future__ import annotations

import csv
import io
import json
import math
from collections import Counter, defaultdict

import pytest


def scene_doc() -> dict:
    return {"format": "pipetool/scene-1", "name": "bom", "cell": 0.1, "room": [6.0, 4.0, 2.5],
            "supports": ["beam", "column", "wall", "ceiling"],
            "obstacles": [{"kind": "column", "min": [2.5, 1.0, 0.0], "max": [2.9, 1.4, 2.5]},
                          {"kind": "beam", "min": [0.0, 2.4, 2.2], "max": [6.0, 2.6, 2.5]}],
            "pipes": [{"id": "w1", "start": [0.0, 1.15, 1.95], "end": [6.0, 0.55, 1.95], "system": "water"},
                      {"id": "w2", "start": [0.0, 3.25, 1.95], "end": [6.0, 3.55, 1.55], "system": "water",
                       "diameter": 0.2},
                      {"id": "h1", "start": [0.0, 0.35, 1.55], "end": [6.0, 1.95, 1.55], "system": "heating"},
                      {"id": "s1", "start": [3.05, 0.0, 2.05], "ends": [[3.05, 4.0, 2.05], [6.0, 3.05, 2.05],
                                                                        [0.0, 2.05, 2.15]],
                       "system": "sprinkler"}]}


@pytest.fixture(scope="module")
def routed(tmp_path_factory):
    from pipetool.cli import app  # noqa: F401  (the CLI the users run)
    from typer.testing import CliRunner

    import yaml

    tmp = tmp_path_factory.mktemp("bom")
    scene = tmp / "scene.yaml"
    scene.write_text(yaml.safe_dump(scene_doc(), sort_keys=False))
    out = tmp / "l.layout.yaml"
    runner = CliRunner()
    r = runner.invoke(app, ["route", str(scene), "--out", str(out)])
    assert r.exit_code == 0, r.output
    return runner, app, out, tmp


def test_the_bom_equals_the_ifc_quantities(routed):
    ifcopenshell = pytest.importorskip("ifcopenshell")
    import ifcopenshell.util.element as ue

    runner, app, out, tmp = routed
    ifc = tmp / "x.ifc"
    r = runner.invoke(app, ["export", str(out), "--ifc", str(ifc)])
    assert r.exit_code == 0, r.output
    assert "bill of materials:" in r.output
    got = json.loads(runner.invoke(app, ["bom", str(out), "--json"]).output)
    lines = {(x["system"], x["dn_mm"]): x for x in got["layouts"][0]["lines"]}
    assert set(lines) == {("water", 100), ("water", 200), ("heating", 100), ("sprinkler", 100)}
    f = ifcopenshell.open(str(ifc))
    scale = 1.0 / 1000 if f.by_type("IfcSIUnit") and any(u.Prefix == "MILLI" for u in f.by_type("IfcSIUnit")
                                                         if u.UnitType == "LENGTHUNIT") else 1.0
    length, segments, elbows, tight, tees = defaultdict(float), Counter(), defaultdict(Counter), Counter(), Counter()
    for el in f.by_type("IfcFlowSegment") + f.by_type("IfcFlowFitting"):
        ps = ue.get_psets(el)
        key = (ps["Pipetool_Pipe"]["System"], int(round(ps["Pipetool_Pipe"]["NominalDiameter"] * scale * 1000)))
        if el.is_a("IfcFlowSegment"):
            segments[key] += 1
            length[key] += next(v for q, v in ps.items() if q.startswith("Qto_"))["Length"] * scale
        elif el.PredefinedType == "JUNCTION":
            tees[key] += 1
        elif "BendRadius" in ps.get("Pset_PipeFittingTypeBend", {}):
            elbows[key][int(round(math.degrees(ps["Pset_PipeFittingTypeBend"]["BendAngle"])))] += 1
        else:
            tight[key] += 1
    for key, x in lines.items():
        assert x["pipe_m"] == pytest.approx(length[key], abs=2e-3), key
        assert x["segments"] == segments[key] and x["tight_corners"] == tight[key] and x["tees"] == tees[key], key
        assert {int(a): n for a, n in x["elbows"].items()} == dict(elbows[key]), key
    assert lines[("sprinkler", 100)]["tees"] >= 1
    total = got["total"]
    assert total["pipes"] == 4 and total["pipe_m"] == pytest.approx(sum(length.values()), abs=5e-3)


def test_hangers_and_rods_come_from_the_layout_and_the_csv_has_the_totals(routed):
    from pipetool.layout import load_layout

    runner, app, out, tmp = routed
    lay = load_layout(out)
    csv_path = tmp / "bom.csv"
    twin = tmp / "twin.layout.yaml"
    twin.write_bytes(out.read_bytes())
    r = runner.invoke(app, ["bom", str(out), str(twin), "--csv", str(csv_path)])
    assert r.exit_code == 0, r.output
    rows = list(csv.DictReader(io.StringIO(csv_path.read_text())))
    by = {(x["layout"], x["system"], x["dn_mm"]): x for x in rows}
    hangers = sum(h.hung for x in lay.routes for h in x.hangers)  # with a rod, as export writes them
    unhung = sum(not h.hung for x in lay.routes for h in x.hangers)
    rods = sum(h.rod for x in lay.routes for h in x.hangers if h.hung)
    assert hangers > 10
    one = by[(str(out), "all", "")]
    assert int(one["hangers"]) == hangers and float(one["rod_m"]) == pytest.approx(rods, abs=2e-3)
    assert int(one["hangers_without_support"]) == unhung
    grand = by[("all", "all", "")]
    assert int(grand["hangers"]) == 2 * hangers and float(grand["pipe_m"]) == pytest.approx(2 * float(one["pipe_m"]),
                                                                                           abs=2e-3)
    water = [x for x in rows if x["system"] == "water" and x["layout"] == str(out)]
    assert sum(int(x["pipes"]) for x in water) == 2
    r = runner.invoke(app, ["bom", str(out), "--csv", str(csv_path), "--json"])
    assert r.exit_code == 2


def test_hangers_are_ifc_elements_viewers_list_and_the_ids_checks(routed):
    """IFC4 here; the IFC2X3 round trip in test_ifc exports into a model with its own IDS, hangers included."""
    pytest.importorskip("ifctester")
    import ifcopenshell
    import ifcopenshell.util.element as ue
    from pathlib import Path

    from pipetool.layout import load_layout
    from test_ifc import ids_failures, schema_problems, webifc_unmeshed

    runner, app, out, tmp = routed
    ifc = tmp / "h.ifc"
    r = runner.invoke(app, ["export", str(out), "--ifc", str(ifc)])
    assert r.exit_code == 0, r.output
    lay = load_layout(out)
    hung = [h for x in lay.routes for h in x.hangers if h.hung]
    f = ifcopenshell.open(str(ifc))
    acc = [e for e in f.by_type("IfcDiscreteAccessory") if e.ObjectType == "PIPEHANGER"]
    assert len(acc) == len(hung) > 10 and all(e.PredefinedType == "USERDEFINED" for e in acc)
    scale = 1000.0 if any(u.Prefix == "MILLI" for u in f.by_type("IfcSIUnit") if u.UnitType == "LENGTHUNIT") else 1.0
    rods = sum(ue.get_psets(e)["Pipetool_Hanger"]["RodLength"] for e in acc) / scale
    assert rods == pytest.approx(sum(h.rod for h in hung), abs=1e-2)
    got = json.loads(runner.invoke(app, ["bom", str(out), "--json"]).output)["total"]
    assert got["hangers"] == len(acc) and got["rod_m"] == pytest.approx(rods, abs=2e-3)
    assert {ue.get_psets(e)["Pipetool_Hanger"]["Support"] for e in acc} <= {"beam", "column", "wall", "ceiling"}
    assert schema_problems(ifc) == []
    assert ids_failures(Path(__file__).parent / "data" / "pipes-ifc4.ids", ifc) == []
    assert webifc_unmeshed(ifc) == []


def test_hangers_without_a_support_are_listed_apart_and_are_not_in_the_ifc(tmp_path):
    """Only a beam may hold the pipes and there is none: every hanger is without a rod; the BOM's hangers equal
    the IFC's (none), and the others are listed apart."""
    pytest.importorskip("ifcopenshell")
    import ifcopenshell
    import yaml
    from typer.testing import CliRunner

    from pipetool.cli import app

    doc = {**scene_doc(), "supports": ["beam"], "obstacles": []}
    doc["pipes"] = doc["pipes"][:1]
    scene = tmp_path / "s.yaml"
    scene.write_text(yaml.safe_dump(doc, sort_keys=False))
    out, ifc = tmp_path / "l.layout.yaml", tmp_path / "l.ifc"
    runner = CliRunner()
    assert runner.invoke(app, ["route", str(scene), "--out", str(out)]).exit_code == 0
    r = runner.invoke(app, ["export", str(out), "--ifc", str(ifc)])
    assert r.exit_code == 0 and "0 hangers on 0.00 m of rod (and" in r.output and "not in the IFC" in r.output
    got = json.loads(runner.invoke(app, ["bom", str(out), "--json"]).output)["total"]
    assert got["hangers"] == len(ifcopenshell.open(str(ifc)).by_type("IfcDiscreteAccessory")) == 0
    assert got["hangers_without_support"] >= 4
