"""A second IFC4 model (issue 12, part 5): a small house built with ifcopenshell.api, with the traits real
exporters give that the first test model lacks: storeys without a Name, walls, columns and slabs drawn by
their types (IfcMappedItem through the type's RepresentationMap), a door and a window in IfcOpeningElements
that void their walls, lengths in millimetres, the house away from the model's origin and a ground storey at
-1.8e-12 mm (as SketchUp writes it). Import, route, export and render run on it through the CLI.

No small openly licensed IFC4 house or office with these traits was found to commit (buildingSMART's
Sample-Test-Files house, CC BY 4.0, has no openings, no mapped items and a named storey), so nothing is
downloaded: the model is built here."""

from __future__ import annotations

import hashlib
import math
from pathlib import Path

import numpy as np
import pytest

ifcopenshell = pytest.importorskip("ifcopenshell")
import ifcopenshell.api  # noqa: E402
import ifcopenshell.util.element  # noqa: E402
import ifcopenshell.util.placement  # noqa: E402
import ifcopenshell.util.system  # noqa: E402

from conftest import Run  # noqa: E402
from test_ifc import (IDS, ids_failures, placed as placed_at, run, schema_problems, triangulate,  # noqa: E402
                      webifc_unmeshed)

from pipetool.grid import blocked_grid  # noqa: E402
from pipetool.ifc import read_back  # noqa: E402
from pipetool.layout import load_layout  # noqa: E402
from pipetool.scene import load_scene  # noqa: E402

OFFSET = np.array([10.0, 20.0, 0.0])
"""The house's corner in model metres: the scene's origin."""


def placed(f, el, xyz, angle=0.0):
    placed_at(f, el, OFFSET + np.asarray(xyz, dtype=float), angle)


def house_model(path: Path) -> Path:
    """IFC4 in millimetres, in house metres from OFFSET: two unnamed storeys, at 0 (exactly -1.8e-15 m) and
    3 m. An 8 x 6 m plan of 0.2 m walls, 3 m high: south (y 0-0.2) and north (y 5.8-6.0) of one 8 m wall
    type, west (x 0-0.2), east (x 7.8-8.0) and an inner wall (x 3.9-4.1) of one 5.6 m type. A door opening,
    y 2.5-3.5 and z 0-2.1, in the inner wall, filled by an IfcDoor; a window opening, x 1.5-2.7 and z 0.9-2.1,
    in the south wall, filled by an IfcWindow; a service penetration (an opening with no filling), y 4.4-4.8 and
    z 2.3-2.7, in the inner wall. Two 0.4 m columns of one type, at (2.0, 4.5) and (6.0, 1.5).
    Two slabs of one 0.2 m type: the ground floor (z -0.2-0) and the first floor (z 3.0-3.2), which closes
    the ground storey's space. Every wall, column and slab body is its type's mapped representation; every
    face lies on a 0.1 m cell boundary."""
    f = run(None, "project.create_file", version="IFC4")
    project = run(f, "root.create_entity", ifc_class="IfcProject", name="house")
    run(f, "unit.assign_unit", units=[run(f, "unit.add_si_unit", unit_type="LENGTHUNIT", prefix="MILLI")])
    model = run(f, "context.add_context", context_type="Model")
    body = run(f, "context.add_context", context_type="Model", context_identifier="Body", target_view="MODEL_VIEW",
               parent=model)
    site = run(f, "root.create_entity", ifc_class="IfcSite", name="site")
    building = run(f, "root.create_entity", ifc_class="IfcBuilding", name="house")
    run(f, "aggregate.assign_object", products=[site], relating_object=project)
    run(f, "aggregate.assign_object", products=[building], relating_object=site)
    storeys = []
    for z in (-1.8e-15, 3.0):
        s = run(f, "root.create_entity", ifc_class="IfcBuildingStorey")
        s.Name = None
        placed(f, s, (0, 0, z))
        run(f, "aggregate.assign_object", products=[s], relating_object=building)
        storeys.append(s)
    ground, first = storeys

    def typed(ifc_class, name, rep):
        t = run(f, "root.create_entity", ifc_class=ifc_class, name=name)
        run(f, "geometry.assign_representation", product=t, representation=rep)
        return t

    def occurrence(ifc_class, of_type, name, xyz, angle=0.0, storey=ground):
        el = run(f, "root.create_entity", ifc_class=ifc_class, name=name)
        run(f, "type.assign_type", related_objects=[el], relating_type=of_type)  # maps the type's body
        placed(f, el, xyz, angle)
        run(f, "spatial.assign_container", products=[el], relating_structure=storey)
        return el

    def wall_box(length, height, thickness):
        return run(f, "geometry.add_wall_representation", context=body, length=length, height=height,
                   thickness=thickness)

    w8 = typed("IfcWallType", "W8000", wall_box(8.0, 3.0, 0.2))
    w56 = typed("IfcWallType", "W5600", wall_box(5.6, 3.0, 0.2))
    south = occurrence("IfcWall", w8, "south", (0, 0, 0))
    occurrence("IfcWall", w8, "north", (0, 5.8, 0))
    occurrence("IfcWall", w56, "west", (0.2, 0.2, 0), math.pi / 2)  # along y; its thickness runs towards -x
    occurrence("IfcWall", w56, "east", (8.0, 0.2, 0), math.pi / 2)
    inner = occurrence("IfcWall", w56, "inner", (4.1, 0.2, 0), math.pi / 2)
    c400 = typed("IfcColumnType", "C400", run(f, "geometry.add_profile_representation", context=body, depth=3.0,
                                              profile=f.createIfcRectangleProfileDef("AREA", None, None, 400.0, 400.0)))
    occurrence("IfcColumn", c400, "column west", (2.0, 4.5, 0))
    occurrence("IfcColumn", c400, "column east", (6.0, 1.5, 0))
    s200 = typed("IfcSlabType", "S200", run(f, "geometry.add_slab_representation", context=body, depth=0.2,
                                            polyline=[(0.0, 0.0), (8.0, 0.0), (8.0, 6.0), (0.0, 6.0)]))
    occurrence("IfcSlab", s200, "ground floor", (0, 0, -0.2))
    occurrence("IfcSlab", s200, "first floor", (0, 0, 3.0), storey=first)

    def filled_opening(wall, ifc_class, name, length, height, at, angle, fill_at):
        opening = run(f, "root.create_entity", ifc_class="IfcOpeningElement", name=name)
        run(f, "geometry.assign_representation", product=opening, representation=wall_box(length, height, 0.4))
        placed(f, opening, at, angle)  # 0.4 m thick, 0.1 m proud of both faces of the wall
        run(f, "feature.add_feature", feature=opening, element=wall)
        fill = run(f, "root.create_entity", ifc_class=ifc_class, name=name)
        run(f, "geometry.assign_representation", product=fill, representation=wall_box(length, height, 0.05))
        placed(f, fill, fill_at, angle)
        run(f, "feature.add_filling", opening=opening, element=fill)
        run(f, "spatial.assign_container", products=[fill], relating_structure=ground)

    filled_opening(inner, "IfcDoor", "door", 1.0, 2.1, (4.2, 2.5, 0), math.pi / 2, (4.025, 2.5, 0))
    filled_opening(south, "IfcWindow", "window", 1.2, 1.2, (1.5, -0.1, 0.9), 0.0, (1.5, 0.075, 0.9))
    sleeve = run(f, "root.create_entity", ifc_class="IfcOpeningElement", name="sleeve")  # a service penetration
    run(f, "geometry.assign_representation", product=sleeve, representation=wall_box(0.4, 0.4, 0.4))
    placed(f, sleeve, (4.2, 4.4, 2.3), math.pi / 2)
    run(f, "feature.add_feature", feature=sleeve, element=inner)
    f.write(str(path))
    return path


def expected_blocked() -> np.ndarray:
    """The house's cells (80 x 60 x 30 of 0.1 m): the walls less the sleeve, the door's and the window's whole
    openings (0.4 m thick, 0.1 m proud of the walls), and the columns."""
    b = np.zeros((80, 60, 30), dtype=bool)
    b[:, 0:2] = b[:, 58:60] = True          # south, north
    b[0:2] = b[78:80] = b[39:41] = True     # west, east, inner
    b[38:42, 25:35, 0:21] = True            # the door's opening: x 3.8-4.2, y 2.5-3.5, z 0-2.1
    b[15:27, 0:3, 9:21] = True              # the window's: x 1.5-2.7, y to 0.3 (from -0.1), z 0.9-2.1
    b[39:41, 44:48, 23:27] = False          # the sleeve: y 4.4-4.8, z 2.3-2.7
    b[18:22, 43:47] = b[58:62, 13:17] = True  # the columns
    return b


def model_mm(xyz) -> list[float]:
    """House metres -> model millimetres."""
    return [round(float(v + o) * 1000.0, 6) for v, o in zip(xyz, OFFSET)]


PIPES = [  # house metres, off the cell centres (the cells are 0.1 m from the house's corner)
    {"id": "across", "start": (1.032, 1.071, 2.513), "end": (6.968, 4.917, 2.586), "diameter": 0.1},  # west to east
    {"id": "drain", "start": (0.537, 4.962, 2.041), "end": (3.428, 0.573, 0.519), "diameter": 0.1,
     "system": "drainage", "min_slope": 0.01},
    {"id": "heat", "start": (4.561, 0.544, 2.733), "end": (7.437, 5.462, 0.381), "diameter": 0.2, "system": "heating"},
    {"id": "cab", "start": (4.333, 5.512, 2.852), "end": (7.612, 3.046, 2.848), "diameter": 0.05, "system": "cable"},
]


def pieces_of(f) -> list:
    """pipetool's pieces in an IFC4 file: pipe segments and fittings, and a cable's carrier segments and fittings."""
    return [e for c in ("IfcPipeSegment", "IfcPipeFitting", "IfcCableCarrierSegment", "IfcCableCarrierFitting")
            for e in f.by_type(c)]


@pytest.fixture(scope="module")
def house(tmp_path_factory):
    d = tmp_path_factory.mktemp("house")
    path = house_model(d / "house.ifc")
    f = ifcopenshell.open(str(path))
    ground, first = sorted(f.by_type("IfcBuildingStorey"), key=lambda s: s.ObjectPlacement.RelativePlacement
                           .Location.Coordinates[2])
    return {"path": path, "dir": d, "ground": ground.GlobalId, "first": first.GlobalId}


@pytest.fixture(scope="module")
def routed(house):
    """The ground storey imported by index with PIPES as a ports file in model millimetres, routed with astar."""
    import yaml

    cli, d = Run(), house["dir"]
    ports = d / "ports.yaml"
    ports.write_text(yaml.safe_dump({"coords": "model", "pipes": [
        {**p, "start": model_mm(p["start"]), "end": model_mm(p["end"])} for p in PIPES]}, sort_keys=False))
    scene_path, lay_path = d / "ground.yaml", d / "ground.layout.yaml"
    r = cli("import", house["path"], "--storey", "0", "--ports", ports, "--out", scene_path)
    assert r.exit_code == 0, r.stderr
    r = cli("route", scene_path, "--method", "astar", "--out", lay_path)
    assert r.exit_code == 0, r.stderr
    return scene_path, lay_path


def test_the_model_has_the_traits(house):
    f = ifcopenshell.open(str(house["path"]))
    assert f.schema == "IFC4"
    assert [s.Name for s in f.by_type("IfcBuildingStorey")] == [None, None]
    bodies = [el for c in ("IfcWall", "IfcColumn", "IfcSlab") for el in f.by_type(c)]
    assert len(bodies) == 9
    for el in bodies:  # every body is its type's shared representation
        (rep,) = el.Representation.Representations
        assert [i.is_a() for i in rep.Items] == ["IfcMappedItem"], el
    assert len(f.by_type("IfcRepresentationMap")) == 4  # two wall types, a column type, a slab type
    voids = {r.RelatingBuildingElement.Name for r in f.by_type("IfcRelVoidsElement")}
    fills = {r.RelatedBuildingElement.is_a() for r in f.by_type("IfcRelFillsElement")}
    assert voids == {"inner", "south"} and fills == {"IfcDoor", "IfcWindow"}


def test_list_and_unnamed_storeys_by_index_or_global_id(house, cli, tmp_path):
    r = cli("import", house["path"], "--list")
    assert r.exit_code == 0, r.stderr
    assert r.stdout.splitlines() == [
        f"0: (no name), GlobalId {house['ground']}, elevation 0.000 m: "  # -1.8e-12 mm, not -0.000
        f"5 IfcWall, 2 IfcColumn, 1 IfcDoor, 1 IfcSlab, 1 IfcWindow",
        f"1: (no name), GlobalId {house['first']}, elevation 3.000 m: 1 IfcSlab"]
    texts = []
    for key in ("0", house["ground"]):
        out = tmp_path / "s.yaml"
        r = cli("import", house["path"], "--storey", key, "--out", out)
        assert r.exit_code == 0, r.stderr
        assert ("5 IfcWall, 2 IfcColumn, 1 IfcDoor, 1 IfcWindow (2 outside the routing space: 2 IfcSlab; 0 inside "
                "it that reach into no cell)") in r.stderr
        assert "grid 80 x 60 x 30" in r.stderr and "voxel error 0" in r.stderr
        texts.append(out.read_text())
    assert texts[0] == texts[1]
    assert f"storey: {house['ground']}\n" in texts[0] and "origin: [10.0, 20.0, 0.0]\n" in texts[0]
    r = cli("import", house["path"], "--storey", "Ground", "--out", tmp_path / "x.yaml")
    assert r.exit_code == 1 and f"  0: (no name), GlobalId {house['ground']}" in r.stderr


def test_walls_with_openings_and_mapped_columns_are_where_the_model_has_them(house, routed):
    scene_path, _ = routed
    scene = load_scene(scene_path)
    assert scene.room == (8.0, 6.0, 3.0)  # the extent of the storey's elements, up to the first floor's slab
    assert scene.ifc["schema"] == "IFC4" and scene.ifc["unit_scale"] == pytest.approx(0.001)
    assert tuple(scene.ifc["origin"]) == (10.0, 20.0, 0.0) and scene.ifc["voxel_error"] == 0
    b = blocked_grid(scene)
    want = expected_blocked()
    assert b.shape == want.shape
    wrong = np.argwhere(b != want)
    assert len(wrong) == 0, f"{len(wrong)} cells differ, e.g. {wrong[:5].tolist()}"
    # So, in particular: the doorway is blocked through the wall and 0.1 m either side, the sleeve is open.
    assert b[38:42, 25:35, 0:21].all() and not b[37, 25:35].any() and not b[42, 25:35].any()
    assert not b[39:41, 44:48, 23:27].any() and b[39:41, 44:48, 22].all() and b[39:41, 44:48, 27].all()
    f = ifcopenshell.open(str(house["path"]))
    by_class = {}
    for o in scene.obstacles:
        by_class.setdefault(o.extra["ifc_class"], set()).add(o.extra["global_id"])
    assert by_class == {c: {el.GlobalId for el in f.by_type(c)} for c in ("IfcWall", "IfcColumn", "IfcDoor",
                                                                          "IfcWindow")}
    assert {o.kind for o in scene.obstacles if o.extra["ifc_class"] in ("IfcDoor", "IfcWindow")} == {"opening"}
    inner = next(w.GlobalId for w in f.by_type("IfcWall") if w.Name == "inner")
    assert sum(o.extra["global_id"] == inner for o in scene.obstacles) >= 3  # the door and the sleeve split it


def test_pipes_cross_the_inner_wall_at_the_sleeve_not_the_door(routed):
    scene_path, lay_path = routed
    scene = load_scene(scene_path)
    assert scene.pipes[0].start == (1.032, 1.071, 2.513)  # the ports came in model millimetres, kept exactly
    lay = load_layout(lay_path)
    assert [r.status for r in lay.routes] == ["routed"] * len(PIPES)
    b = blocked_grid(scene)
    for r in lay.routes:
        assert not b[tuple(np.asarray(r.cells).T)].any(), r.pipe  # no cell of a route in a wall or column
    across = np.asarray(next(r for r in lay.routes if r.pipe == "across").cells)
    through = across[np.isin(across[:, 0], (39, 40))]
    # The door is closed to pipes: the one way from the west room to the east room is the sleeve.
    assert len(through) > 0 and (through[:, 1] >= 44).all() and (through[:, 1] <= 47).all()
    assert (through[:, 2] >= 23).all() and (through[:, 2] <= 26).all()


def test_export_into_the_house_and_alone(house, routed, cli, tmp_path):
    _, lay_path = routed
    lay = load_layout(lay_path)
    runs = sum(len(r.points) - 1 for r in lay.routes)
    bends = sum(len(r.points) - 2 for r in lay.routes)
    length = sum(float(np.linalg.norm(np.diff(np.asarray(r.points), axis=0), axis=1).sum()) for r in lay.routes)
    before = hashlib.sha256(house["path"].read_bytes()).hexdigest()
    for into in (house["path"], None):
        out = tmp_path / ("into.ifc" if into else "alone.ifc")
        r = cli("export", lay_path, "--ifc", out, *(["--into", into] if into else []))
        assert r.exit_code == 0, r.stderr
        back = read_back(out)
        assert back["schema"] == "IFC4" and back["bends"] == bends and 0 < back["segments"] <= runs
        assert back["length_m"] == pytest.approx(length, abs=1e-6)
        assert back["systems"] == len(PIPES) and back["connections"] == back["segments"] + back["bends"] - len(lay.routes)
        assert schema_problems(out) == []  # with --into, the house's own entities too
        assert ids_failures(IDS / "pipes-ifc4.ids", out) == []
        assert back["joints"] == []
        f = ifcopenshell.open(str(out))
        _, on_arcs = triangulate(f, pieces_of(f), 1000.0 if into else 1.0)
        assert on_arcs == back["swept"] > 0
        # Each pipe's two loose ports are where it was asked, off the grid, to a micrometre.
        scale = 1000.0 if into else 1.0
        for p in PIPES:
            own = [e for e in pieces_of(f) if e.Name.split()[0] == p["id"]]
            loose = [ifcopenshell.util.placement.get_local_placement(q.ObjectPlacement)[:3, 3] / scale for e in own
                     for q in ifcopenshell.util.system.get_ports(e) if not (q.ConnectedTo or q.ConnectedFrom)]
            for end in (p["start"], p["end"]):
                at = np.asarray(end) + OFFSET  # both files are in model coordinates
                assert min(np.linalg.norm(q - at) for q in loose) < 1e-6, (p["id"], end)
    assert hashlib.sha256(house["path"].read_bytes()).hexdigest() == before
    # --into keeps the house and puts the pipes in the unnamed ground storey, found by its GlobalId.
    f = ifcopenshell.open(str(tmp_path / "into.ifc"))
    assert [len(f.by_type(c)) for c in ("IfcWall", "IfcColumn", "IfcSlab", "IfcOpeningElement", "IfcDoor",
                                        "IfcWindow")] == [5, 2, 2, 3, 1, 1]
    pieces = pieces_of(f)
    assert {p.ContainedInStructure[0].RelatingStructure.GlobalId for p in pieces} == {house["ground"]}


def test_the_export_carries_what_viewers_and_take_offs_read(house, routed, cli, tmp_path):
    """Into the house: a material and a surface style per system in the render's colours, base quantities that
    add up to the routes, placements relative to the storey, pipetool as the owning application and the
    header's originating system, the "other" system user-defined, the cable as conduit."""
    import time

    from pipetool.render import SYSTEM_COLOURS

    _, lay_path = routed
    out = tmp_path / "into.ifc"
    t0 = time.time()
    assert cli("export", lay_path, "--ifc", out, "--into", house["path"]).exit_code == 0
    f = ifcopenshell.open(str(out))
    back = read_back(out)
    pieces = pieces_of(f)
    storey = next(s for s in f.by_type("IfcBuildingStorey") if s.GlobalId == house["ground"])
    system_of = {p["id"]: p.get("system", "other") for p in PIPES}
    for el in pieces:
        system = system_of[el.Name.split()[0]]
        assert (system == "cable") == el.is_a().startswith("IfcCableCarrier"), el.Name
        (mat,) = [r.RelatingMaterial for r in el.HasAssociations if r.is_a("IfcRelAssociatesMaterial")]
        assert system in mat.Name and mat.HasRepresentation
        (solid,) = el.Representation.Representations[0].Items
        (styled,) = solid.StyledByItem
        colour = styled.Styles[0].Styles[0].SurfaceColour
        want = np.asarray(SYSTEM_COLOURS[system][:3]) / 255
        assert np.allclose([colour.Red, colour.Green, colour.Blue], want), el.Name
        assert el.ObjectPlacement.PlacementRelTo == storey.ObjectPlacement
        app = el.OwnerHistory.OwningApplication
        assert app.ApplicationIdentifier == "pipetool" and el.OwnerHistory.ChangeAction == "ADDED"
        assert t0 - 5 <= el.OwnerHistory.CreationDate <= time.time() + 5
    assert f.header.file_name.originating_system.startswith("pipetool ")
    # The house's own elements keep their owner history.
    assert all(w.OwnerHistory is None or w.OwnerHistory.OwningApplication.ApplicationIdentifier != "pipetool"
               for w in f.by_type("IfcWall"))
    # Quantities: the segments' and elbows' lengths add up to the centreline, in millimetres.
    total = 0.0
    for el in pieces:
        for rel in el.IsDefinedBy:
            q = rel.RelatingPropertyDefinition
            if q.is_a("IfcElementQuantity"):
                assert q.Name.startswith("Qto_") and q.Name.endswith("BaseQuantities")
                total += next(x.LengthValue for x in q.Quantities if x.Name == "Length")
    assert total / 1000 == pytest.approx(back["centreline_m"], abs=1e-6)
    # The drain falls continuously: every segment states a gradient of at least its 1 %, or is a vertical stack.
    drains = [e for e in f.by_type("IfcPipeSegment") if e.Name.startswith("drain ")]
    assert drains
    for e in drains:
        occ = ifcopenshell.util.element.get_psets(e)["Pset_PipeSegmentOccurrence"]
        axis = np.asarray(e.ObjectPlacement.RelativePlacement.Axis.DirectionRatios)
        assert occ.get("Gradient", math.inf) >= 0.01 - 1e-9 and (("Gradient" in occ) or abs(axis[2]) > 1 - 1e-9)
    systems = {g.ObjectType: g.PredefinedType for g in f.by_type("IfcDistributionSystem")}
    assert systems == {"other": "USERDEFINED", "drainage": "DRAINAGE", "heating": "HEATING", "cable": "ELECTRICAL"}
    assert schema_problems(out) == [] and ids_failures(IDS / "pipes-ifc4.ids", out) == []
    assert webifc_unmeshed(out) == []


def test_the_glb_runs_each_pipe_to_its_ports_exactly(routed, cli, tmp_path):
    """The GLB (and so the HTML view and the PNG, drawn from the same model) ends each pipe on the point it
    was asked at: the end cap's rim lies a radius from it, square to the last piece."""
    trimesh = pytest.importorskip("trimesh")
    _, lay_path = routed
    out = tmp_path / "house.glb"
    assert cli("render", lay_path, "--out", out).exit_code == 0
    glb = trimesh.load(out, force="scene")
    lay = load_layout(lay_path)
    for p in PIPES:
        (name,) = [n for n in glb.graph.nodes_geometry if n.endswith(f"_{p['id']}") and n.startswith("pipe_")]
        transform, geom = glb.graph[name]
        v = trimesh.transform_points(glb.geometry[geom].vertices, transform)
        verts = np.column_stack([v[:, 0], -v[:, 2], v[:, 1]])  # glTF's Y-up back to the scene's Z-up
        pts = np.asarray(next(r for r in lay.routes if r.pipe == p["id"]).points)
        assert np.allclose(pts[0], p["start"], atol=1e-6) and np.allclose(pts[-1], p["end"], atol=1e-6)
        radius = p["diameter"] / 2
        for end, inner in ((pts[0], pts[1]), (pts[-1], pts[-2])):
            axis = (end - inner) / np.linalg.norm(end - inner)
            rim = verts[np.abs(np.linalg.norm(verts - end, axis=1) - radius) < 1e-5]
            assert len(rim) >= 8 and np.abs((rim - end) @ axis).max() < 1e-5, p["id"]


def test_render_the_house(routed, cli, tmp_path):
    pytest.importorskip("pyrender")
    from PIL import Image

    from pipetool.render import SYSTEM_COLOURS

    _, lay_path = routed
    out = tmp_path / "house.png"
    r = cli("render", lay_path, "--out", out, "--size", "320x240", "--view", "top")
    assert r.exit_code == 0, r.output
    img = np.asarray(Image.open(out).convert("RGB")).astype(int)
    assert img.shape == (240, 320, 3) and img.std() > 10  # not blank
    for system in ("other", "drainage", "heating"):  # each pipe shows from above, in its system's colour
        near = (np.abs(img - np.array(SYSTEM_COLOURS[system][:3])).sum(axis=2) < 60).sum()
        assert near > 30, system
