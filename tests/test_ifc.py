"""IFC import and export (issue 6): small models built with ifcopenshell.api, and the real office model."""

from __future__ import annotations

import hashlib
import math
from pathlib import Path

import numpy as np
import pytest

ifcopenshell = pytest.importorskip("ifcopenshell")
import ifcopenshell.api  # noqa: E402
import ifcopenshell.util.placement  # noqa: E402
import ifcopenshell.util.system  # noqa: E402
from ifcopenshell import geom  # noqa: E402

from pipetool.grid import blocked_grid  # noqa: E402
from pipetool.ifc import BEND_RADIUS, MIN_BEND_RADIUS, import_storey, pipe_pieces, read_back  # noqa: E402
from pipetool.layout import load_layout  # noqa: E402
from pipetool.scene import load_scene  # noqa: E402

REAL = Path(__file__).resolve().parents[2] / "shared" / "data" / "ifc" / "hhs-office-construction.ifc"


def schema_problems(path) -> list[str]:
    """ifcopenshell.validate's findings for a file: schema types, cardinalities, inverses, and the schema's
    EXPRESS rules (WHERE rules and functions such as IfcShapeRepresentationTypes)."""
    import logging

    import ifcopenshell.validate

    class Keep(logging.Handler):
        def __init__(self):
            super().__init__()
            self.lines = []

        def emit(self, record):
            self.lines.append(record.getMessage()[:300])

    log = logging.getLogger(f"validate {path}")
    log.setLevel(logging.ERROR)
    log.propagate = False
    keep = Keep()
    log.addHandler(keep)
    ifcopenshell.validate.validate(ifcopenshell.open(str(path)), log, express_rules=True)
    return keep.lines


def run(f, usecase, **kw):
    return ifcopenshell.api.run(usecase, f, **kw)


def placed(f, el, xyz, angle=0.0):
    m = np.eye(4)
    c, s = math.cos(angle), math.sin(angle)
    m[:2, :2] = [[c, -s], [s, c]]
    m[:3, 3] = xyz
    run(f, "geometry.edit_object_placement", product=el, matrix=m)


def centre(f):
    """A profile's position at its origin (optional in IFC4, required in IFC2X3)."""
    return f.createIfcAxis2Placement2D(f.createIfcCartesianPoint([0.0, 0.0]), None)


def small_model(path: Path, schema: str = "IFC4") -> Path:
    """IFC4 (or IFC2X3) in millimetres: a storey at 0 and one at 3 m whose slab (3.0-3.2 m) closes the space;
    a beam along x, a wall at 45 degrees, two columns sharing their type's representation (mapped items) and
    a 2 cm plate that covers no cell centre (it still blocks the cells it passes through)."""
    import ifcopenshell.api.owner.settings as owner

    f = run(None, "project.create_file", version=schema)
    saved = owner.get_user, owner.get_application
    if schema == "IFC2X3":  # every rooted entity needs an owner history there
        org = f.createIfcOrganization(Name="test")
        user = f.createIfcPersonAndOrganization(f.createIfcPerson(FamilyName="test"), org)
        app = f.createIfcApplication(org, "1", "test", "test")
        owner.get_user, owner.get_application = (lambda _f: user), (lambda _f: app)
    try:
        _small_model(f)
    finally:
        owner.get_user, owner.get_application = saved
    f.write(str(path))
    return path


def _small_model(f) -> None:
    project = run(f, "root.create_entity", ifc_class="IfcProject", name="test")
    length = run(f, "unit.add_si_unit", unit_type="LENGTHUNIT", prefix="MILLI")
    run(f, "unit.assign_unit", units=[length])
    model = run(f, "context.add_context", context_type="Model")
    body = run(f, "context.add_context", context_type="Model", context_identifier="Body", target_view="MODEL_VIEW",
               parent=model)
    site = run(f, "root.create_entity", ifc_class="IfcSite", name="site")
    building = run(f, "root.create_entity", ifc_class="IfcBuilding", name="building")
    run(f, "aggregate.assign_object", products=[site], relating_object=project)
    run(f, "aggregate.assign_object", products=[building], relating_object=site)
    storeys = []
    for name, z in (("Ground", 0.0), ("First", 3.0)):
        s = run(f, "root.create_entity", ifc_class="IfcBuildingStorey", name=name)
        placed(f, s, (0, 0, z))
        run(f, "aggregate.assign_object", products=[s], relating_object=building)
        storeys.append(s)
    ground, first = storeys

    slab = run(f, "root.create_entity", ifc_class="IfcSlab", name="floor above")
    rep = run(f, "geometry.add_slab_representation", context=body, depth=0.2,
              polyline=[(0.0, 0.0), (6.0, 0.0), (6.0, 4.0), (0.0, 4.0)])
    run(f, "geometry.assign_representation", product=slab, representation=rep)
    placed(f, slab, (0, 0, 3.0))
    run(f, "spatial.assign_container", products=[slab], relating_structure=first)

    beam = run(f, "root.create_entity", ifc_class="IfcBeam", name="beam")
    profile = f.createIfcRectangleProfileDef("AREA", None, centre(f), 400.0, 200.0)  # 0.4 m deep (z), 0.2 m wide
    rep = run(f, "geometry.add_profile_representation", context=body, profile=profile, depth=6.0)
    run(f, "geometry.assign_representation", product=beam, representation=rep)
    m = np.eye(4)
    m[:3, :3] = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]  # extrusion (local z) along world x
    m[:3, 3] = (0.0, 2.02, 2.62)  # its centre line; off the cell boundaries
    run(f, "geometry.edit_object_placement", product=beam, matrix=m)

    wall = run(f, "root.create_entity", ifc_class="IfcWall", name="diagonal wall")
    rep = run(f, "geometry.add_wall_representation", context=body, length=2.5, height=3.0, thickness=0.2)
    run(f, "geometry.assign_representation", product=wall, representation=rep)
    placed(f, wall, (3.5, 0.5, 0.0), angle=math.pi / 4)

    ctype = run(f, "root.create_entity", ifc_class="IfcColumnType", name="C30")
    profile = f.createIfcRectangleProfileDef("AREA", None, centre(f), 300.0, 300.0)
    rep = run(f, "geometry.add_profile_representation", context=body, profile=profile, depth=3.0)
    run(f, "geometry.assign_representation", product=ctype, representation=rep)
    cols = []
    for n, xy in enumerate(((1.02, 1.02), (5.02, 3.02))):
        col = run(f, "root.create_entity", ifc_class="IfcColumn", name=f"column {n}")
        run(f, "type.assign_type", related_objects=[col], relating_type=ctype)
        placed(f, col, (*xy, 0.0))
        cols.append(col)
    plate = run(f, "root.create_entity", ifc_class="IfcMember", name="2 cm plate")  # between cell centres
    rep = run(f, "geometry.add_wall_representation", context=body, length=1.0, height=1.0, thickness=0.02)
    run(f, "geometry.assign_representation", product=plate, representation=rep)
    placed(f, plate, (2.0, 1.51, 0.0))
    run(f, "spatial.assign_container", products=[beam, wall, *cols, plate], relating_structure=ground)


@pytest.fixture(scope="module")
def small(tmp_path_factory) -> Path:
    return small_model(tmp_path_factory.mktemp("ifc") / "small.ifc")


def test_small_model_imports_exactly(small):
    import ifcopenshell as ios

    f = ios.open(str(small))
    assert f.schema == "IFC4" and any(i.is_a("IfcMappedItem") for i in f.by_type("IfcRepresentationItem"))
    scene, summary = import_storey(small, "Ground", cell=0.1)
    assert scene.ifc["schema"] == "IFC4" and scene.ifc["unit_scale"] == pytest.approx(0.001)
    assert scene.supports == ("column", "beam", "wall", "slab", "ceiling")  # pipes hang from the slab above
    assert scene.stubs is True  # pipes leave the walls straight, for a fitting at their first bend
    # The space runs from the storey's floor to the underside of the slab above, over the storey's extent.
    assert scene.room[2] == pytest.approx(3.0)
    assert dict(summary.elements) == {"IfcBeam": 1, "IfcWall": 1, "IfcColumn": 2, "IfcMember": 1}
    assert summary.voxel_error == 0 and summary.boxes == len(scene.obstacles)
    assert (summary.outside, summary.thin) == (1, 0)  # the slab above; nothing inside blocks no cell
    b = blocked_grid(scene)
    origin = np.array(scene.ifc["origin"])

    def cell(xyz):
        return tuple(int(v) for v in np.floor((np.array(xyz) - origin) / 0.1))

    # Both columns of the mapped type are there, 0.3 m square off the cell boundaries (0.87-1.17 m): every cell
    # they reach into, 4 x 4 cells, full height, and not one more.
    for x, y in ((1.02, 1.02), (5.02, 3.02)):
        i, j, _ = cell((x, y, 0))
        assert b[i - 2:i + 2, j - 2:j + 2, :].all()
        assert not b[i + 2, j, 5] and not b[i - 3, j, 5] and not b[i, j - 3, 5]
        assert j + 2 == b.shape[1] or not b[i, j + 2, 5]  # the second column ends the storey's extent
    # The beam along x: 0.2 m wide (y 1.92-2.12) and 0.4 m deep (z 2.42-2.82): 3 x 5 cells along the room.
    _, j, k = cell((0, 2.02, 2.62))
    assert b[:, j - 1:j + 2, k - 2:k + 3].all()
    near = b[:25]  # x < 2.5 m, clear of the diagonal wall
    assert not near[:, j, k + 3].any() and not near[:, j, k - 3].any() and not near[:, j + 2, k].any()
    assert not near[:, j - 2, k].any()
    # The 2 cm plate (x 2-3 m, y 1.51-1.53 m, z 0-1 m) covers no cell centre, and blocks the one row of cells it
    # passes through.
    i, j, k = cell((2.5, 1.52, 0.5))
    assert b[20:30, j, :10].all() and not b[20:30, j - 1, :10].any() and not b[20:30, j + 1, :10].any()
    # The diagonal wall blocks a thin band, not its bounding box.
    walls = [o for o in scene.obstacles if o.extra["ifc_class"] == "IfcWall"]
    wall = np.zeros_like(b)
    for o in walls:
        lo = np.rint(np.array(o.min) / 0.1).astype(int)
        hi = np.rint(np.array(o.max) / 0.1).astype(int)
        wall[lo[0]:hi[0], lo[1]:hi[1], lo[2]:hi[2]] = True
    plan = wall.any(axis=2)
    ii, jj = np.nonzero(plan)
    bbox = (ii.max() - ii.min() + 1) * (jj.max() - jj.min() + 1)
    assert plan.sum() < 0.3 * bbox and len(walls) > 5
    assert {o.extra["global_id"] for o in walls} == {f.by_type("IfcWall")[0].GlobalId}


@pytest.fixture(scope="module")
def small2x3(tmp_path_factory) -> Path:
    return small_model(tmp_path_factory.mktemp("ifc2x3") / "small2x3.ifc", "IFC2X3")


def world(placement) -> np.ndarray:
    import ifcopenshell.util.placement

    return np.asarray(ifcopenshell.util.placement.get_local_placement(placement), dtype=np.float64)


def pset(el, name: str) -> dict:
    import ifcopenshell.util.element

    return ifcopenshell.util.element.get_psets(el).get(name, {})


WEB_IFC = Path(__file__).resolve().parents[1] / "build" / "node" / "node_modules" / "web-ifc"


def webifc_unmeshed(path: Path) -> list[str]:
    """The pieces of an exported IFC that web-ifc (the geometry engine of web BIM viewers) gives no mesh for;
    skips where `make test` could not install it."""
    import json
    import shutil
    import subprocess

    if not (WEB_IFC / "package.json").exists() or shutil.which("node") is None:
        pytest.skip("web-ifc is not installed (make test installs it with npm into build/node)")
    script = Path(__file__).parent / "tools" / "webifc_mesh.js"
    r = subprocess.run(["node", str(script), str(path)], capture_output=True, text=True, timeout=120,
                       env={"WEBIFC_DIR": str(WEB_IFC), "PATH": "/usr/bin:/bin:/usr/local/bin"})
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout.strip().splitlines()[-1])
    assert doc["pieces"] > 0
    return doc["unmeshed"]


def ids_failures(ids_path: Path, model_path: Path) -> list[str]:
    """ifctester's verdict: the specifications of an IDS file that a model fails, with their failures."""
    import ifctester.ids

    ids = ifctester.ids.open(str(ids_path))
    ids.validate(ifcopenshell.open(str(model_path)))
    return [f"{s.name}: {[str(r) for r in s.requirements if getattr(r, 'failures', None)][:3]}"
            for s in ids.specifications if not s.status]


def triangulate(f, pieces, unit: float) -> tuple[list[np.ndarray], int]:
    """ifcopenshell's triangulation of the pieces in world metres, and how many elbows were checked: every
    vertex of an elbow lies on its torus (the pipe radius from its arc, within the sweep's angle). `unit`:
    model length units per metre."""
    import ifcopenshell.util.unit

    angle_unit = float(ifcopenshell.util.unit.calculate_unit_scale(f, "PLANEANGLEUNIT")) or 1.0
    settings = geom.settings()
    settings.set("use-world-coords", True)
    by_id = {e.id(): e for e in pieces}
    it = geom.iterator(settings, f, 1, include=pieces)
    assert it.initialize()
    verts, on_arcs = [], 0
    while True:
        shape = it.get()
        v = np.asarray(shape.geometry.verts).reshape(-1, 3)
        verts.append(v)
        el = by_id[shape.id]
        solid = el.Representation.Representations[0].Items[0]
        if solid.is_a("IfcRevolvedAreaSolid"):
            r = pset(el, "Pipetool_Pipe")["NominalDiameter"] / 2
            m = np.linalg.inv(world(el.ObjectPlacement))
            local = (m[:3, :3] @ (v * unit).T).T + m[:3, 3]  # model units, in the elbow's frame
            big = solid.Axis.Location.Coordinates[0]
            rho = np.hypot(local[:, 0] - big, local[:, 2])
            assert np.abs(np.hypot(rho - big, local[:, 1]) - r).max() < 0.02 * r, el.Name
            phi = np.arctan2(local[:, 2], big - local[:, 0])
            assert phi.min() > -1e-3 and phi.max() < solid.Angle * angle_unit + 1e-3, el.Name
            on_arcs += 1
        if not it.next():
            break
    assert len(verts) == len(pieces)
    return verts, on_arcs


IDS = Path(__file__).parent / "data"


@pytest.mark.parametrize("schema", ["IFC4", "IFC2X3"])
def test_import_route_export_round_trip(schema, small, small2x3, tmp_path, cli, write_yaml):
    """Import, route and export, alone and into the model: 0 validator issues with EXPRESS rules, the IDS
    passes, the read-back length is the routes', the pieces chain port to port and the elbows sit on their
    arcs."""
    model = small if schema == "IFC4" else small2x3
    ports = write_yaml({"coords": "model", "pipes": [
        {"id": "a", "start": [0.0, 3500.0, 2500.0], "end": [6000.0, 500.0, 2500.0], "diameter": 0.1},
        {"id": "b", "start": [2500.0, 0.0, 1500.0], "end": [2000.0, 4000.0, 500.0], "diameter": 0.1,
         "system": "drainage"}]}, "ports.yaml")
    scene_path = tmp_path / "s.yaml"
    r = cli("import", str(model), "--storey", "Ground", "--region", "0,0,6,4", "--ports", str(ports),
            "--out", str(scene_path))
    assert r.exit_code == 0, r.stderr
    assert "1 IfcBeam" in r.stderr and "voxel error 0" in r.stderr and "peak memory" in r.stderr
    scene = load_scene(scene_path)
    assert scene.pipes[0].start == (0.0, 3.5, 2.5)  # model millimetres, the storey at the origin
    lay_path = tmp_path / "s.layout.yaml"
    assert cli("route", str(scene_path), "--method", "astar", "--out", str(lay_path)).exit_code == 0
    lay = load_layout(lay_path)
    want_runs = sum(len(r.points) - 1 for r in lay.routes)
    want_bends = sum(len(r.points) - 2 for r in lay.routes)
    want_len = sum(float(np.linalg.norm(np.diff(np.array(r.points), axis=0), axis=1).sum()) for r in lay.routes)
    before = hashlib.sha256(model.read_bytes()).hexdigest()
    for into in ((None, model) if schema == "IFC4" else (model,)):
        out = tmp_path / ("into.ifc" if into else "alone.ifc")
        args = ["export", str(lay_path), "--ifc", str(out)] + (["--into", str(into)] if into else [])
        r = cli(*args)
        assert r.exit_code == 0, r.stderr
        back = read_back(out)
        assert back["bends"] == want_bends and 0 < back["segments"] <= want_runs
        assert back["swept"] > 0  # elbows wherever the runs beside a bend are long enough
        assert back["length_m"] == pytest.approx(want_len, abs=1e-6)  # segments plus each elbow's legs
        assert back["systems"] == 2 and back["connections"] == back["segments"] + back["bends"] - len(lay.routes)
        assert back["schema"] == schema
        assert schema_problems(out) == []
        assert ids_failures(IDS / f"pipes-{schema.lower()}.ids", out) == []
        assert webifc_unmeshed(out) == []  # tight corners too: triangulated balls, not CSG spheres
        assert f"{back['swept']} elbows" in r.stderr and f"{want_len:.2f} m of pipe" in r.stderr
        assert ("states no plane-angle unit" in r.stderr) == (into is not None)  # the test models state none
    assert hashlib.sha256(model.read_bytes()).hexdigest() == before  # the input is never modified
    # --into keeps the model's elements and puts the pipes in its storey, in its millimetres.
    f = ifcopenshell.open(str(tmp_path / "into.ifc"))
    assert len(f.by_type("IfcColumn")) == 2
    segs = f.by_type("IfcPipeSegment" if schema == "IFC4" else "IfcFlowSegment")
    fittings = f.by_type("IfcPipeFitting" if schema == "IFC4" else "IfcFlowFitting")
    assert {s.ContainedInStructure[0].RelatingStructure.Name for s in segs} == {"Ground"}
    depths = [s.Representation.Representations[0].Items[0].Depth for s in segs]
    legs = [2 * i.Axis.Location.Coordinates[0] * math.tan(i.Angle / 2) for b in fittings
            for i in b.Representation.Representations[0].Items if i.is_a("IfcRevolvedAreaSolid")]
    assert sum(depths) + sum(legs) == pytest.approx(want_len * 1000, abs=1e-3)  # millimetres and radians
    # Property sets on every piece: pipetool's pipe id and system, the nominal diameter in the model's unit.
    for el in list(segs) + list(fittings):
        own = pset(el, "Pipetool_Pipe")
        assert own["PipeId"] == el.Name.split()[0] and own["NominalDiameter"] == pytest.approx(100.0)
        assert own["System"] == {"a": "other", "b": "drainage"}[own["PipeId"]]
    for s in segs:
        assert pset(s, "Pset_PipeSegmentTypeCommon")["NominalDiameter"] == pytest.approx(100.0)
    # The ports lie on cell boundaries, so each end is a short straight piece from its cell's centre, at a slant:
    # the bends are the routes' own, right angles between the cells and the slants' angles at the ends.
    def turns(pts):
        d = np.diff(np.asarray(pts), axis=0)
        d /= np.linalg.norm(d, axis=1)[:, None]
        return [math.acos(float(np.clip(a @ b, -1, 1))) for a, b in zip(d[:-1], d[1:])]

    if schema == "IFC4":
        got_angles = sorted(pset(b, "Pset_PipeFittingTypeBend")["BendAngle"] for b in fittings)
        assert got_angles == pytest.approx(sorted(a for r in lay.routes for a in turns(r.points)), abs=1e-9)
        assert sum(abs(a - math.pi / 2) > 1e-9 for a in got_angles) == 4  # one slant at each end of each pipe
    for b in fittings:
        solid = b.Representation.Representations[0].Items[0]
        if schema == "IFC4":
            bend = pset(b, "Pset_PipeFittingTypeBend")
            if solid.is_a("IfcRevolvedAreaSolid"):  # 1.5 x the diameter, or down to 1 x where the runs are short
                assert 100.0 - 1e-6 <= bend["BendRadius"] <= 150.0 + 1e-6
                assert bend["BendRadius"] == pytest.approx(solid.Axis.Location.Coordinates[0])
    assert back["joints"] == []  # connected ports coincide, and each piece's ports are at its solid's ends
    # Each pipe ends exactly where it was asked, in the model's millimetres: its first and last ports.
    for pid, want in (("a", ([0.0, 3500.0, 2500.0], [6000.0, 500.0, 2500.0])),
                      ("b", ([2500.0, 0.0, 1500.0], [2000.0, 4000.0, 500.0]))):
        own = [e for e in list(segs) + list(fittings) if e.Name.split()[0] == pid]
        loose = [ifcopenshell.util.placement.get_local_placement(p.ObjectPlacement)[:3, 3] for e in own
                 for p in ifcopenshell.util.system.get_ports(e) if not (p.ConnectedTo or p.ConnectedFrom)]
        assert len(loose) == 2
        for point in want:
            assert min(np.linalg.norm(q - point) for q in loose) < 1e-3, (pid, point)  # under a micrometre
    verts, on_arcs = triangulate(f, list(segs) + list(fittings), 1000.0)
    assert on_arcs == back["swept"]
    # The geometry sits where the routes are: in world metres the pieces' extent is the routes' extent, widened
    # by at most the pipe radius (not at all along a pipe's own axis where it ends on a face).
    got = np.concatenate(verts)
    pts = np.concatenate([np.asarray(r.points) for r in lay.routes]) + np.array(scene.ifc["origin"])
    lo, hi = got.min(axis=0) - pts.min(axis=0), got.max(axis=0) - pts.max(axis=0)
    assert (lo >= -0.05 - 1e-3).all() and (lo <= 1e-3).all(), lo
    assert (hi <= 0.05 + 1e-3).all() and (hi >= -1e-3).all(), hi


def test_import_errors(small, cli, tmp_path, write_yaml):
    for args, want in ((["--region", "0,0,inf,4"], "--region"), (["--height", "nan"], "--height: nan"),
                       (["--region", "0,0,1e6,1e6"], "more than 400,000,000"),
                       (["--height", "1e308"], "--height: 1e+308: expected a positive number of metres, at most 1000"),
                       (["--region", "0,0,1e308,1e308"], "expected coordinates within 10,000,000 m of the model's "
                                                          "origin")):
        r = cli("import", str(small), "--storey", "Ground", *args, "--out", str(tmp_path / "x.yaml"))
        assert r.exit_code == 1 and want in r.stderr and "Traceback" not in r.stderr, r.stderr
    r = cli("import", str(small), "--storey", "Roof", "--out", str(tmp_path / "x.yaml"))
    lines = r.stderr.splitlines()
    assert r.exit_code == 1 and lines[0] == (f"Error: {small}: --storey: no storey with the name, GlobalId or index "
                                             f"'Roof'; the model has:")
    assert lines[1].startswith(f"Error: {small}:   0: 'Ground', GlobalId ") and "elevation 0.000 m: " in lines[1]
    assert lines[2].startswith(f"Error: {small}:   1: 'First', GlobalId ") and "elevation 3.000 m" in lines[2]
    r = cli("import", str(small), "--storey", "Ground", "--classes", "IfcColumn,IfcBeem", "--out", str(tmp_path / "x.yaml"))
    assert r.exit_code == 1 and r.stderr == (f"Error: {small}: --classes: 'IfcBeem' is not an IFC class of the model's "
                                             f"schema IFC4 (for example IfcColumn, IfcBeam, IfcWall, IfcSlab)\n")
    r = cli("import", str(small), "--out", str(tmp_path / "x.yaml"))
    assert r.exit_code == 2 and r.stderr == "Error: --storey: required (or --list to see the storeys)\n"
    bad = write_yaml("not ifc", "bad.ifc")
    r = cli("import", str(bad), "--storey", "Ground", "--out", str(tmp_path / "x.yaml"))
    assert r.exit_code == 1 and "not a readable IFC file" in r.stderr
    r = cli("import", str(small), "--storey", "Ground", "--pipe", "a=1,2:3,4,5", "--out", str(tmp_path / "x.yaml"))
    assert r.exit_code == 1 and "--pipe[0]: 'a=1,2:3,4,5': expected id=x,y,z:x,y,z" in r.stderr
    assert not (tmp_path / "x.yaml").exists()
    ports = write_yaml({"coords": "model", "pipes": [{"id": "a", "start": [0.0, 3500.0, 2500.0],
                                                      "end": [9000.0, 500.0, 2500.0]}]}, "mm.yaml")
    r = cli("import", small, "--storey", "Ground", "--region", "0,0,6,4", "--ports", ports, "--out",
            tmp_path / "x.yaml")
    assert r.exit_code == 1 and "is outside the room" in r.stderr, r.stderr
    assert "(scene metres: the ports' model units x 0.001 m, less the scene's origin at [0.0, 0.0, 0.0] m in the " \
           "model)" in r.stderr, r.stderr
    cut = tmp_path / "cut.ifc"  # a copy cut at half its bytes still opens, less its last entities: refused
    data = small.read_bytes()
    cut.write_bytes(data[:len(data) // 2])
    for args in (["import", cut, "--storey", "Ground", "--out", tmp_path / "x.yaml"], ["import", cut, "--list"]):
        r = cli(*args)
        assert r.exit_code == 1 and r.stderr == (f"Error: {cut}: ends before END-ISO-10303-21; (the file was cut "
                                                 f"short): expected a whole IFC file\n"), r.stderr


def test_storeys_by_name_global_id_or_index_and_list(small, cli, tmp_path):
    """--list prints the storeys in elevation order; --storey takes a Name, a GlobalId or that index, and a
    storey without a name can be imported by the other two."""
    import ifcopenshell as ios

    r = cli("import", str(small), "--list")
    lines = r.stdout.splitlines()
    assert r.exit_code == 0 and len(lines) == 2
    assert lines[0].startswith("0: 'Ground', GlobalId ") and lines[0].endswith(
        "elevation 0.000 m: 2 IfcColumn, 1 IfcBeam, 1 IfcMember, 1 IfcWall")
    assert lines[1].startswith("1: 'First', GlobalId ") and "elevation 3.000 m" in lines[1]
    f = ios.open(str(small))
    ground = next(s for s in f.by_type("IfcBuildingStorey") if s.Name == "Ground")
    gid = ground.GlobalId
    ground.Name = None  # an unnamed storey, as some exporters write
    unnamed = tmp_path / "unnamed.ifc"
    f.write(str(unnamed))
    r = cli("import", str(unnamed), "--list")
    assert r.stdout.splitlines()[0].startswith(f"0: (no name), GlobalId {gid}, ")
    scenes = []
    for key in (gid, "0"):
        out = tmp_path / f"{key}.yaml"
        r = cli("import", str(unnamed), "--storey", key, "--out", str(out))
        assert r.exit_code == 0, r.stderr
        scenes.append(out.read_text())
    assert scenes[0] == scenes[1] and f"storey: {gid}\n" in scenes[0]  # the same storey either way, by its GlobalId


def test_export_into_needs_an_imported_scene(cli, tmp_path, write_yaml, small):
    from conftest import tiny_scene

    scene = write_yaml(tiny_scene())
    lay = tmp_path / "l.yaml"
    assert cli("route", str(scene), "--out", str(lay)).exit_code == 0
    r = cli("export", str(lay), "--ifc", str(tmp_path / "o.ifc"), "--into", str(small))
    assert r.exit_code == 1 and "was not imported from IFC" in r.stderr
    r = cli("export", str(lay), "--ifc", str(tmp_path / "o.ifc"))  # a new IFC4 model in metres
    assert r.exit_code == 0 and read_back(tmp_path / "o.ifc")["segments"] >= 1


@pytest.mark.skipif(not REAL.exists(), reason="the shared office model is not here")
def test_real_office_storey(tmp_path, cli):
    """A 12 m x 10 m part of Level 2 of the real Revit model (IFC2X3, millimetres): import, three pipes with
    astar, export into a copy of the model, read back."""
    scene_path = tmp_path / "l2.yaml"
    r = cli("import", str(REAL), "--storey", "Level 2", "--region", "-13,0,-1,10", "--out", str(scene_path),
            "--pipe", "a=0,1.05,2.85:12,8.95,2.85", "--pipe", "b=0,5.05,2.55:12,2.05,2.55",
            "--pipe", "c=3.05,0,2.95:9.05,10,2.95")
    assert r.exit_code == 0, r.stderr
    scene = load_scene(scene_path)
    assert scene.ifc["schema"] == "IFC2X3" and scene.ifc["unit_scale"] == pytest.approx(0.001)
    assert scene.ifc["voxel_error"] == 0 and scene.room[2] == pytest.approx(3.2)
    assert any(o.extra["ifc_class"] == "IfcColumn" for o in scene.obstacles)
    lay_path = tmp_path / "l2.layout.yaml"
    r = cli("route", str(scene_path), "--method", "astar", "--out", str(lay_path))
    assert r.exit_code == 0, r.stderr
    assert cli("score", str(lay_path)).exit_code == 0
    out = tmp_path / "office-with-pipes.ifc"
    r = cli("export", str(lay_path), "--ifc", str(out), "--into", str(REAL))
    assert r.exit_code == 0, r.stderr
    back = read_back(out)
    lay = load_layout(lay_path)
    assert back["schema"] == "IFC2X3" and 0 < back["segments"] <= sum(len(r.points) - 1 for r in lay.routes)
    assert back["bends"] == sum(len(r.points) - 2 for r in lay.routes) and back["swept"] > 0
    want_len = sum(float(np.linalg.norm(np.diff(np.array(r.points), axis=0), axis=1).sum()) for r in lay.routes)
    assert back["length_m"] == pytest.approx(want_len, abs=1e-6)
    assert back["connections"] == back["segments"] + back["bends"] - len(lay.routes)
    assert "no plane-angle unit" not in r.stderr  # the model's is DEGREE, and the elbows' angles are in it
    f = ifcopenshell.open(str(out))
    angles = {round(i.Angle, 9) for b in f.by_type("IfcFlowFitting") if b.Representation
              for i in b.Representation.Representations[0].Items if i.is_a("IfcRevolvedAreaSolid")}
    assert angles == {90.0}
    assert back["joints"] == []
    pieces = [e for e in f.by_type("IfcFlowSegment") + f.by_type("IfcFlowFitting") if pset(e, "Pipetool_Pipe")]
    _, on_arcs = triangulate(f, pieces, 1000.0)  # the elbows on their arcs, in millimetres and degrees
    assert on_arcs == back["swept"] > 0
    assert schema_problems(out) == []  # the model itself has none either
    assert ids_failures(IDS / "pipes-ifc2x3.ids", out) == []


def piece_end(p) -> np.ndarray:
    if p.kind == "segment":
        return p.at + p.axis * p.length
    if not p.radius:
        return p.at
    return p.at + p.radius * ((1 - math.cos(p.angle)) * p.toward + math.sin(p.angle) * p.axis)


def test_pipe_pieces_trim_segments_to_meet_elbows():
    """On random grid routes: the pieces chain end to start, the segments and the elbows' legs add up to the
    route's length, each elbow turns from one run's direction to the next's, and its radius is the bend radius
    wherever the runs allow it, never more and never under MIN_BEND_RADIUS diameters (else a tight corner)."""
    rng = np.random.default_rng(12)
    tight = swept = 0
    for _ in range(300):
        d = float(rng.choice([0.1, 0.2, 0.3]))
        bend = float(rng.choice([BEND_RADIUS, 1.0, 3.0]))
        pts = [np.zeros(3)]
        axis = -1
        for _ in range(int(rng.integers(1, 7))):
            axis = int(rng.choice([a for a in range(3) if a != axis]))
            step = np.zeros(3)
            step[axis] = 0.1 * int(rng.integers(1, 12)) * rng.choice([-1, 1])
            pts.append(pts[-1] + step)
        pts = np.array(pts)
        pieces = pipe_pieces(pts, d, bend)
        route = float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum())
        assert sum(p.length + p.legs for p in pieces) == pytest.approx(route, abs=1e-9)
        assert np.allclose(pieces[0].at, pts[0]) and np.allclose(piece_end(pieces[-1]), pts[-1])
        for a, b in zip(pieces, pieces[1:]):
            assert np.allclose(piece_end(a), b.at)
        bends = [p for p in pieces if p.kind == "bend"]
        assert len(bends) == len(pts) - 2
        runs = np.diff(pts, axis=0)
        for k, p in enumerate(bends):
            u, v = (runs[k] / np.linalg.norm(runs[k]), runs[k + 1] / np.linalg.norm(runs[k + 1]))
            assert p.angle == pytest.approx(math.pi / 2)
            if p.radius:
                swept += 1
                assert MIN_BEND_RADIUS * d - 1e-9 <= p.radius <= bend * d + 1e-9
                assert np.allclose(p.axis, u) and np.allclose(p.toward, v)
                room = [np.linalg.norm(runs[k]) * (1 if k == 0 else 0.5),
                        np.linalg.norm(runs[k + 1]) * (1 if k + 1 == len(runs) - 1 else 0.5)]
                assert p.radius == pytest.approx(min(bend * d, *room))
            else:
                tight += 1
                assert np.allclose(p.at, pts[k + 1]) and np.allclose(p.axis, v)
    assert swept > 100 and tight > 20  # both kinds were exercised


def test_export_bend_radius_option(small, cli, tmp_path, write_yaml):
    """--bend-radius sets the elbows' radius in diameters; under 1 is a usage error (exit 2). Its default is
    the library's."""
    import typer.main

    from pipetool.cli import app

    params = {p.name: p for p in typer.main.get_command(app).commands["export"].params}
    assert params["bend_radius"].default == BEND_RADIUS
    ports = write_yaml({"coords": "model", "pipes": [
        {"id": "a", "start": [0.0, 3500.0, 2500.0], "end": [6000.0, 500.0, 2500.0], "diameter": 0.1}]}, "p.yaml")
    scene = tmp_path / "s.yaml"
    assert cli("import", str(small), "--storey", "Ground", "--region", "0,0,6,4", "--ports", str(ports),
               "--out", str(scene)).exit_code == 0
    lay = tmp_path / "l.yaml"
    assert cli("route", str(scene), "--out", str(lay)).exit_code == 0
    radii = {}
    for k in (1.0, 2.5):
        out = tmp_path / f"r{k}.ifc"
        r = cli("export", str(lay), "--ifc", str(out), "--bend-radius", str(k))
        assert r.exit_code == 0, r.stderr
        f = ifcopenshell.open(str(out))
        radii[k] = sorted(i.Axis.Location.Coordinates[0] for b in f.by_type("IfcPipeFitting")
                          for i in b.Representation.Representations[0].Items if i.is_a("IfcRevolvedAreaSolid"))
    assert radii[1.0] and max(radii[1.0]) == pytest.approx(0.1)
    assert max(radii[2.5]) <= 0.25 + 1e-9 and max(radii[2.5]) > 0.1
    r = cli("export", str(lay), "--ifc", str(tmp_path / "x.ifc"), "--bend-radius", "0.5")
    assert r.exit_code == 2 and "--bend-radius" in r.stderr and not (tmp_path / "x.ifc").exists()


def test_read_back_finds_joints_that_do_not_meet(small, cli, tmp_path, write_yaml):
    """The read-back is a check of the geometry: a segment moved off its neighbours, or an elbow revolved the
    other way, is reported, though the lengths it sums stay the same."""
    ports = write_yaml({"coords": "model", "pipes": [
        {"id": "a", "start": [0.0, 3500.0, 2500.0], "end": [6000.0, 500.0, 2500.0], "diameter": 0.1}]}, "p.yaml")
    scene, lay, out = tmp_path / "s.yaml", tmp_path / "l.yaml", tmp_path / "o.ifc"
    assert cli("import", str(small), "--storey", "Ground", "--region", "0,0,6,4", "--ports", str(ports),
               "--out", str(scene)).exit_code == 0
    assert cli("route", str(scene), "--out", str(lay)).exit_code == 0
    assert cli("export", str(lay), "--ifc", str(out)).exit_code == 0
    good = read_back(out)
    assert good["joints"] == [] and good["swept"] > 0
    assert good["centreline_m"] < good["length_m"]  # an elbow's arc is shorter than its two legs
    for mutate in ("move", "flip"):
        f = ifcopenshell.open(str(out))
        if mutate == "move":
            seg = f.by_type("IfcPipeSegment")[1]
            p = seg.ObjectPlacement.RelativePlacement.Location
            p.Coordinates = (p.Coordinates[0] + 5.0, *p.Coordinates[1:])
        else:
            elbow = next(b for b in f.by_type("IfcPipeFitting")
                         if b.Representation.Representations[0].Items[0].is_a("IfcRevolvedAreaSolid"))
            elbow.Representation.Representations[0].Items[0].Axis.Axis.DirectionRatios = (0.0, -1.0, 0.0)
        bad = tmp_path / f"{mutate}.ifc"
        f.write(str(bad))
        back = read_back(bad)
        assert back["length_m"] == pytest.approx(good["length_m"]) and back["joints"], mutate


def test_export_into_finds_the_storey_by_its_global_id(small, cli, tmp_path, write_yaml):
    """Two storeys of one name: the export goes into the one the scene records by GlobalId (storey_id), not
    the first of that name in the file."""
    f = ifcopenshell.open(str(small))
    ground, first = sorted(f.by_type("IfcBuildingStorey"), key=lambda s: s.Name != "Ground")
    first.Name = "Ground"  # both named Ground; the file lists the one at 0 m first
    twins = tmp_path / "twins.ifc"
    f.write(str(twins))
    ports = write_yaml({"coords": "model", "pipes": [
        {"id": "a", "start": [0.0, 3500.0, 2500.0], "end": [6000.0, 500.0, 2500.0], "diameter": 0.1}]}, "p.yaml")
    scene, lay = tmp_path / "s.yaml", tmp_path / "l.yaml"
    assert cli("import", str(twins), "--storey", "0", "--region", "0,0,6,4", "--ports", str(ports),
               "--out", str(scene)).exit_code == 0
    assert load_scene(scene).ifc["storey_id"] == ground.GlobalId
    assert cli("route", str(scene), "--out", str(lay)).exit_code == 0
    # A scene that records the other storey of that name (as an import of it would) goes there.
    other = tmp_path / "other.yaml"
    other.write_text(scene.read_text().replace(f"storey_id: {ground.GlobalId}", f"storey_id: {first.GlobalId}"))
    other_lay = tmp_path / "other.layout.yaml"
    assert cli("route", str(other), "--out", str(other_lay)).exit_code == 0
    for layout, want in ((lay, ground.GlobalId), (other_lay, first.GlobalId)):
        out = tmp_path / f"{want}.ifc"
        assert cli("export", str(layout), "--ifc", str(out), "--into", str(twins)).exit_code == 0
        g = ifcopenshell.open(str(out))
        assert {p.ContainedInStructure[0].RelatingStructure.GlobalId for p in g.by_type("IfcPipeSegment")} == {want}


@pytest.mark.parametrize("schema", ["IFC4", "IFC2X3"])
def test_a_models_pipes_and_cable_trays_import_as_obstacles_of_their_kinds(schema, small, small2x3, tmp_path, cli,
                                                                           write_yaml):
    """Pipes and a cable exported into the model, imported again: each piece is an obstacle of its kind (IFC4 by
    class, IFC2X3's generic flow segments and fittings by their types), and a new pipe is routed round them."""
    model = small if schema == "IFC4" else small2x3
    ports = write_yaml({"coords": "model", "pipes": [
        {"id": "w", "start": [0.0, 3500.0, 2500.0], "end": [6000.0, 500.0, 2500.0], "system": "water"},
        {"id": "c", "start": [0.0, 2500.0, 1500.0], "end": [6000.0, 2500.0, 1500.0], "system": "cable"}]},
        "ports.yaml")
    scene_path, lay_path, out = tmp_path / "s.yaml", tmp_path / "s.layout.yaml", tmp_path / "with.ifc"
    assert cli("import", str(model), "--storey", "Ground", "--region", "0,0,6,4", "--ports", str(ports),
               "--out", str(scene_path)).exit_code == 0
    assert cli("route", str(scene_path), "--out", str(lay_path)).exit_code == 0
    assert cli("export", str(lay_path), "--ifc", str(out), "--into", str(model)).exit_code == 0
    again = tmp_path / "again.yaml"
    new = write_yaml({"coords": "model", "pipes": [
        {"id": "n", "start": [0.0, 3000.0, 2000.0], "end": [6000.0, 1500.0, 2000.0], "system": "heating"}]},
        "new.yaml")
    r = cli("import", str(out), "--storey", "Ground", "--region", "0,0,6,4", "--ports", str(new),
            "--out", str(again))
    assert r.exit_code == 0, r.stderr
    kinds = {}
    for o in load_scene(again).obstacles:
        kinds.setdefault(o.kind, set()).add(o.extra["ifc_class"])
    flows = ({"IfcPipeSegment", "IfcPipeFitting"}, {"IfcCableCarrierSegment", "IfcCableCarrierFitting"}) \
        if schema == "IFC4" else ({"IfcFlowSegment", "IfcFlowFitting"},) * 2
    assert kinds["pipe"] & flows[0] and kinds["cable_tray"] & flows[1]
    assert "IfcDiscreteAccessory" not in {c for v in kinds.values() for c in v}  # hangers are not obstacles
    lay2 = tmp_path / "again.layout.yaml"
    assert cli("route", str(again), "--out", str(lay2)).exit_code == 0
    assert cli("score", str(lay2)).exit_code == 0  # clear of the pipes and the tray


def test_export_into_another_model_names_the_storey_by_its_globalid(small, cli, tmp_path):
    scene, lay = tmp_path / "g.yaml", tmp_path / "g.layout.yaml"
    assert cli("import", small, "--storey", "Ground", "--region", "0,0,6,4", "--pipe", "a=0,3.5,2.5:6,0.5,2.5",
               "--out", scene).exit_code == 0
    assert cli("route", scene, "--out", lay).exit_code in (0, 3)
    sid = load_scene(scene).ifc["storey_id"]
    other = tmp_path / "other.ifc"  # the same model, its storeys renamed and given other GlobalIds
    other.write_text(small.read_text().replace(sid, "0" * 22).replace("'Ground'", "'Level 0'"))
    r = cli("export", lay, "--ifc", tmp_path / "x.ifc", "--into", other)
    assert r.exit_code == 1 and f"--into: no storey with the GlobalId {sid!r}" in r.stderr, r.stderr
    assert "is this the model it came from?" in r.stderr and not (tmp_path / "x.ifc").exists()


def test_the_summary_counts_each_thin_or_outside_element_under_its_own_class():
    """Issue 30: the import summary's per-class counts of elements that reach into no cell (here flat meshes,
    no volume) and of those outside the space name each element's own class, not another's."""
    from collections import Counter

    from pipetool.ifc.storey import ImportSummary, _obstacles

    class El:
        def __init__(self, n, cls):
            self.n, self.cls, self.GlobalId = n, cls, f"g{n}"

        def id(self):
            return self.n

        def is_a(self, c=None):
            return self.cls if c is None else c == self.cls

    def box(lo, hi):
        import trimesh

        return trimesh.creation.box(bounds=[lo, hi]).triangles

    flat = np.array([[[0.22, 0.22, 0.5], [0.7, 0.22, 0.5], [0.22, 0.7, 0.5]]])  # one triangle: no volume
    shapes = [(El(1, "IfcPlate"), flat, False), (El(2, "IfcMember"), flat + 0.3, False),
              (El(3, "IfcMember"), flat + 0.1, False), (El(4, "IfcSlab"), box([0.1, 0.1, 0.1], [0.9, 0.9, 0.3]), False),
              (El(5, "IfcColumn"), box([2.0, 2.0, 0.0], [2.2, 2.2, 1.0]), False)]
    summary = ImportSummary()
    obstacles, _ = _obstacles(shapes, (10, 10, 10), np.zeros(3), (1.0, 1.0, 1.0), 0.1, summary)
    assert summary.thin == 3 and summary.thin_by_class == Counter({"IfcMember": 2, "IfcPlate": 1})
    assert summary.outside_by_class == Counter({"IfcColumn": 1}) and summary.elements == Counter({"IfcSlab": 1})
    assert obstacles and all(o.extra["ifc_class"] == "IfcSlab" for o in obstacles)
