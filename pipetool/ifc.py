"""IFC in and out: a storey of a model as a scene, and routed pipes back as IFC pipe segments and bends.

Import reads the model with ifcopenshell (IFC2X3 and IFC4), triangulates each element with its geometry
iterator in world coordinates and metres (mapped items, clippings and openings applied), voxelizes the
triangles by cell centre and merges each element's cells greedily into boxes: an ordinary scene, whose
boxes block exactly the voxelized cells. The scene keeps each box's IFC GlobalId and class, and how to go
back: model = (scene + origin) / unit_scale.

Export writes each route as pieces connected in order through placed ports: a pipe segment per straight
run (a circular profile extruded along it), trimmed to meet a swept elbow (the profile revolved about the
bend's centre, BEND_RADIUS diameters by default) at each bend, or a tight corner (a sphere) where the runs
are too short for one. Every piece carries pipetool's pipe id, system and nominal diameter, and the
standard common psets where the schema has them; pieces are grouped per system and contained in the
storey. IFC2X3 has no IfcPipeSegment, IfcPipeFitting or IfcDistributionSystem occurrences: there they are
IfcFlowSegment and IfcFlowFitting typed by IfcPipeSegmentType and IfcPipeFittingType, and IfcSystem.
"""

from __future__ import annotations

import math
import os
import stat
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional, Sequence

import numpy as np

from .errors import InputError
from .fileio import excerpt, parse_yaml, read_bytes, write_atomic
from .scene import DEFAULT_CELL, FREE, MAX_CELLS, Obstacle, Scene, scene_from_dict, scene_to_dict

#: The IFC classes imported as obstacles by default (subclasses included); a schema lacking one skips it.
DEFAULT_CLASSES = ("IfcColumn", "IfcBeam", "IfcWall", "IfcSlab", "IfcMember", "IfcStair", "IfcStairFlight",
                   "IfcRailing", "IfcDuctSegment", "IfcDuctFitting", "IfcPipeSegment", "IfcPipeFitting",
                   "IfcFlowSegment", "IfcFlowFitting")
_KIND = {"IfcColumn": "column", "IfcBeam": "beam", "IfcWall": "wall", "IfcWallStandardCase": "wall",
         "IfcSlab": "slab", "IfcDuctSegment": "duct", "IfcDuctFitting": "duct", "IfcPipeSegment": "pipe",
         "IfcPipeFitting": "pipe", "IfcFlowSegment": "pipe", "IfcFlowFitting": "pipe"}
IMPORT_SUPPORTS = ("column", "beam", "wall", "slab", "ceiling")
"""What an imported storey's pipes may be fixed to: in a real storey they hang from the slab above (the
routing space's ceiling is its underside), besides running along walls, columns and beams."""
_SYSTEM_TYPE = {"drainage": "DRAINAGE", "water": "DOMESTICCOLDWATER", "heating": "HEATING", "gas": "GAS",
                "sprinkler": "FIREPROTECTION", "cable": "ELECTRICAL", "other": "NOTDEFINED"}
_EPS = 1e-6
_STRAIGHT = 1e-6  # radians: consecutive runs closer to straight on (or back) than this are taken as exactly so
#: Imported ports this close to a face of the routing space (metres) are put on it.
SNAP_M = 0.001


def _ifcopenshell():
    try:
        import ifcopenshell  # noqa: F401
        import ifcopenshell.geom  # noqa: F401
        import ifcopenshell.util.placement  # noqa: F401
        import ifcopenshell.util.unit  # noqa: F401
    except ImportError:
        raise InputError("ifcopenshell", "not installed: run `make setup`, or `pip install ifcopenshell`") from None
    return ifcopenshell


#: Bounds on --height and --region (metres): beyond them the cell counts overflow long before memory runs out.
MAX_HEIGHT_M = 1000.0
MAX_COORD_M = 1e7
#: The largest IFC file import and export --into open: 2 GiB (the shared office model is 12 MB).
MAX_IFC_BYTES = 2 * 1024**3


def open_model(path):
    ifcopenshell = _ifcopenshell()
    path = str(path)
    if not os.path.exists(path):
        raise InputError(path, "no such file")
    st = os.stat(path)
    if stat.S_ISDIR(st.st_mode):
        raise InputError(path, "is a directory, expected an IFC file")
    if not stat.S_ISREG(st.st_mode):
        raise InputError(path, "is not a regular file (a device, pipe or socket), expected an IFC file")
    if st.st_size > MAX_IFC_BYTES:
        raise InputError(path, f"is {st.st_size / 1e9:,.1f} GB, more than the {MAX_IFC_BYTES / 1e9:.1f} GB "
                               f"pipetool opens")
    try:
        return ifcopenshell.open(path)
    except Exception as e:  # ifcopenshell raises plain errors for files it cannot parse
        raise InputError(path, f"not a readable IFC file ({str(e).strip() or type(e).__name__})") from None


@dataclass
class ImportSummary:
    elements: Counter = field(default_factory=Counter)
    """Elements voxelized, by IFC class (those with cells in the routing space)."""
    outside: int = 0
    """Elements of the imported classes outside the routing space."""
    thin: int = 0
    """Elements inside it that cover no cell centre: thinner than a cell there."""
    """Elements of the classes with no geometry inside the routing space."""
    shape: tuple[int, int, int] = (0, 0, 0)
    boxes: int = 0
    voxel_error: int = 0
    seconds: float = 0.0
    peak_mib: float = 0.0


def _storey_z(model, storey, scale: float) -> float:
    import ifcopenshell.util.placement

    if storey.ObjectPlacement is not None:
        return float(ifcopenshell.util.placement.get_local_placement(storey.ObjectPlacement)[2, 3]) * scale
    return float(storey.Elevation or 0.0) * scale


@dataclass(frozen=True)
class StoreyInfo:
    index: int
    """0-based, in elevation order (then file order)."""
    name: Optional[str]
    global_id: str
    elevation_m: float
    elements: dict
    """Elements the storey contains, by IFC class."""

    def line(self) -> str:
        counts = ", ".join(f"{n} {c}" for c, n in sorted(self.elements.items(), key=lambda kv: (-kv[1], kv[0])))
        name = repr(self.name) if self.name else "(no name)"
        return f"{self.index}: {name}, GlobalId {self.global_id}, elevation {self.elevation_m:.3f} m: {counts or 'no elements'}"


def list_storeys(model, scale: float) -> list[StoreyInfo]:
    """The model's storeys in elevation order, with what each contains."""
    storeys = sorted(enumerate(model.by_type("IfcBuildingStorey")), key=lambda t: (_storey_z(model, t[1], scale), t[0]))
    out = []
    for i, (_, s) in enumerate(storeys):
        counts: dict[str, int] = {}
        for rel in getattr(s, "ContainsElements", None) or ():
            for el in rel.RelatedElements:
                counts[el.is_a()] = counts.get(el.is_a(), 0) + 1
        # + 0.0: a storey a hair below 0 (SketchUp writes -1.8e-12 mm) is at 0.000 m, not -0.000 m.
        out.append(StoreyInfo(i, s.Name, s.GlobalId, round(_storey_z(model, s, scale), 6) + 0.0, counts))
    return out


def model_storeys(model_path) -> list[StoreyInfo]:
    """list_storeys of a model file."""
    import ifcopenshell.util.unit

    model = open_model(str(model_path))
    return list_storeys(model, float(ifcopenshell.util.unit.calculate_unit_scale(model)))


def find_storey(model, scale: float, key: str, path: str):
    """The storey `key` names: its Name, else its GlobalId, else its 0-based index in elevation order; an
    InputError listing the storeys otherwise."""
    storeys = sorted(enumerate(model.by_type("IfcBuildingStorey")), key=lambda t: (_storey_z(model, t[1], scale), t[0]))
    for match in ([s for _, s in storeys if s.Name == key], [s for _, s in storeys if s.GlobalId == key]):
        if match:
            return match[0]
    if key.strip().isdigit() and int(key) < len(storeys):
        return storeys[int(key)][1]
    rows = [f"  {info.line()}" for info in list_storeys(model, scale)] or ["  (the model has no storeys)"]
    raise InputError(path, [f"--storey: no storey with the name, GlobalId or index {key!r}; the model has:", *rows])


def check_classes(model, classes: Sequence[str], path: str) -> None:
    """Every name must be an IFC class of the model's schema (a misspelling would import nothing)."""
    import ifcopenshell.ifcopenshell_wrapper as w

    schema = w.schema_by_name(model.schema)
    bad = []
    for c in classes:
        try:
            schema.declaration_by_name(c)
        except RuntimeError:
            bad.append(c)
    if bad:
        raise InputError(path, f"--classes: {', '.join(repr(c) for c in bad)} is not an IFC class of the model's "
                               f"schema {model.schema} (for example IfcColumn, IfcBeam, IfcWall, IfcSlab)")


def _shapes(model, classes: Sequence[str], progress: Optional[Callable[[int, int], None]] = None):
    """(element, (m, 3, 3) triangles in metres, world coordinates) for every element of the classes."""
    import ifcopenshell.geom

    elements = []
    for c in classes:
        try:
            elements.extend(model.by_type(c))
        except RuntimeError:
            continue  # not in this schema
    elements = list({e.id(): e for e in elements}.values())
    if not elements:
        return
    settings = ifcopenshell.geom.settings()
    settings.set("use-world-coords", True)
    it = ifcopenshell.geom.iterator(settings, model, 1, include=elements)
    if not it.initialize():
        return
    done = 0
    while True:
        shape = it.get()
        verts = np.asarray(shape.geometry.verts, dtype=np.float64).reshape(-1, 3)
        faces = np.asarray(shape.geometry.faces, dtype=np.int64).reshape(-1, 3)
        done += 1
        if progress:
            progress(done, len(elements))
        yield model.by_id(shape.id), verts[faces]
        if not it.next():
            break


def parse_pipe_arg(text: str, n: int) -> dict:
    """`id=x,y,z:x,y,z` -> a pipe mapping."""
    where = f"--pipe[{n}]"
    if "=" not in text or ":" not in text:
        raise InputError(where, f"{excerpt(text)}: expected id=x,y,z:x,y,z")
    pid, rest = text.split("=", 1)
    try:
        a, b = ([float(v) for v in part.split(",")] for part in rest.split(":"))
    except ValueError:
        raise InputError(where, f"{excerpt(text)}: expected id=x,y,z:x,y,z with numbers") from None
    if len(a) != 3 or len(b) != 3 or not pid.strip():
        raise InputError(where, f"{excerpt(text)}: expected id=x,y,z:x,y,z")
    return {"id": pid.strip(), "start": a, "end": b}


def load_ports(path) -> tuple[list[dict], Optional[str]]:
    """A ports file: `pipes:` a list of pipe mappings (the scene's pipe keys), and optionally
    `coords: model|scene`."""
    path = str(path)
    doc = parse_yaml(read_bytes(path), path)
    if not isinstance(doc, dict) or not isinstance(doc.get("pipes"), list):
        raise InputError(path, "pipes: expected a list of pipes (id, start, end, and optional scene pipe keys)")
    coords = doc.get("coords")
    if coords not in (None, "model", "scene"):
        raise InputError(path, f"coords: {excerpt(coords)} is not model or scene")
    extra = set(doc) - {"pipes", "coords"}
    if extra:
        raise InputError(path, f"{sorted(extra)[0]}: unknown key (expected pipes, coords)")
    bad = [n for n, p in enumerate(doc["pipes"]) if not isinstance(p, dict)]
    if bad:
        raise InputError(path, f"pipes[{bad[0]}]: expected a mapping with id, start and end")
    return doc["pipes"], coords


def import_storey(model_path, storey_name: str, *, cell: float = DEFAULT_CELL, region: Optional[Sequence[float]] = None,
                  height: Optional[float] = None, classes: Sequence[str] = DEFAULT_CLASSES,
                  pipes: Sequence[dict] = (), coords: str = "scene", name: Optional[str] = None,
                  progress: Optional[Callable[[int, int], None]] = None,
                  pipes_from: str = "the pipes") -> tuple[Scene, ImportSummary]:
    """The routing space of one storey as a scene: from the storey's floor to the underside of the slab
    above (or `height` metres), over `region` (x0, y0, x1, y1 in metres, model coordinates) or the extent of
    the storey's elements. Pipes' points are in scene metres, or with coords="model" in model units;
    `pipes_from` names where they came from in error messages."""
    from .grid import blocked_grid
    from .voxel import merge_boxes, voxelize

    t0 = time.perf_counter()
    path = str(model_path)
    model = open_model(path)
    import ifcopenshell.util.unit

    scale = float(ifcopenshell.util.unit.calculate_unit_scale(model))
    storeys = model.by_type("IfcBuildingStorey")
    if classes is not DEFAULT_CLASSES:
        check_classes(model, classes, path)
    storey = find_storey(model, scale, storey_name, path)
    storey_name = storey.Name or storey.GlobalId
    z0 = _storey_z(model, storey, scale)
    above = sorted(z for z in (_storey_z(model, s, scale) for s in storeys) if z > z0 + 0.5)
    summary = ImportSummary()
    shapes = list(_shapes(model, classes, progress))

    # The region: given, or the extent of what the storey contains.
    if height is not None and not (math.isfinite(height) and 0 < height <= MAX_HEIGHT_M):
        raise InputError("--height", f"{height:g}: expected a positive number of metres, at most {MAX_HEIGHT_M:g}")
    if region is not None:
        x0, y0, x1, y1 = (float(v) for v in region)
        if not all(math.isfinite(v) for v in (x0, y0, x1, y1)) or not (x1 > x0 and y1 > y0):
            raise InputError("--region", f"{region}: expected x0,y0,x1,y1 with x1 > x0 and y1 > y0")
        if not all(abs(v) <= MAX_COORD_M for v in (x0, y0, x1, y1)):
            raise InputError("--region", f"{region}: expected coordinates within {MAX_COORD_M:,.0f} m of the "
                                         f"model's origin")
    else:
        own = [tri for el, tri in shapes if (c := _container(el)) is not None and c.id() == storey.id()]
        if not own:
            raise InputError(path, f"--storey: {storey_name!r} contains no elements of the imported classes; "
                                   f"give --region")
        pts = np.concatenate([t.reshape(-1, 3) for t in own])
        x0, y0 = pts[:, :2].min(axis=0)
        x1, y1 = pts[:, :2].max(axis=0)
    # The top: the underside of the floor slabs of the storeys above, within the region, up to the next one.
    if height is None:
        limit = above[0] + _EPS if above else math.inf
        upper = {s.id() for s in storeys if _storey_z(model, s, scale) > z0 + 0.5}
        undersides = []
        for el, tri in shapes:
            c = _container(el)
            if not el.is_a("IfcSlab") or c is None or c.id() not in upper:
                continue
            p = tri.reshape(-1, 3)
            lo, hi = p.min(axis=0), p.max(axis=0)
            if z0 + 0.5 < lo[2] <= limit and lo[0] < x1 and hi[0] > x0 and lo[1] < y1 and hi[1] > y0:
                undersides.append(lo[2])
        if undersides:
            top = min(undersides)
        elif above:
            top = above[0]
        else:
            raise InputError(path, f"--storey: nothing above {storey_name!r} closes its space; give --height")
    else:
        top = z0 + float(height)
    dims = (x1 - x0, y1 - y0, top - z0)
    # Whole cells: the plan rounded out to cover the region, the height rounded down to stay under the slab.
    shape = (int(math.ceil(dims[0] / cell - 1e-6)), int(math.ceil(dims[1] / cell - 1e-6)),
             int(math.floor(dims[2] / cell + 1e-6)))
    if math.prod(shape) > MAX_CELLS:
        raise InputError(path, f"the routing space {dims[0]:.1f} x {dims[1]:.1f} x {dims[2]:.1f} m is "
                               f"{math.prod(shape):,} cells of {cell:g} m, more than {MAX_CELLS:,}; give a smaller "
                               f"--region or a larger --cell")
    if min(shape) < 2:
        raise InputError(path, f"the routing space {dims[0]:.2f} x {dims[1]:.2f} x {dims[2]:.2f} m is smaller than "
                               f"two cells of {cell:g} m on some axis")
    origin = np.array([x0, y0, z0])
    room = tuple(round(n * cell, 6) for n in shape)
    summary.shape = shape

    obstacles: list[Obstacle] = []
    union = np.zeros(shape, dtype=bool)
    hi_corner = origin + np.array(room)
    for el, tri in shapes:
        p = tri.reshape(-1, 3)
        lo, hi = p.min(axis=0), p.max(axis=0)
        # Touching a face of the space (to float noise: a storey at -1.8e-12 mm over its floor slab) is outside.
        if (lo >= hi_corner - _EPS).any() or (hi <= origin + _EPS).any():
            summary.outside += 1
            continue
        # Voxelize within the element's own bounds only.
        a = np.clip(np.floor((lo - origin) / cell).astype(int) - 1, 0, shape)
        b = np.clip(np.ceil((hi - origin) / cell).astype(int) + 1, 0, shape)
        sub = voxelize(tri, tuple(int(v) for v in b - a), origin + a * cell, cell)
        if not sub.any():
            summary.thin += 1
            continue
        union[a[0]:b[0], a[1]:b[1], a[2]:b[2]] |= sub
        cls = el.is_a()
        summary.elements[cls] += 1
        kind = next((_KIND[c] for c in _KIND if el.is_a(c)), "other")
        for i0, j0, k0, i1, j1, k1 in merge_boxes(sub):
            lo_c = (a + np.array([i0, j0, k0])) * cell
            hi_c = (a + np.array([i1, j1, k1]) + 1) * cell
            obstacles.append(Obstacle(kind, tuple(round(float(v), 6) for v in lo_c),
                                      tuple(round(float(v), 6) for v in hi_c),
                                      {"ifc_class": cls, "global_id": el.GlobalId}))
    summary.boxes = len(obstacles)

    def place(v):
        if not (isinstance(v, (list, tuple)) and len(v) == 3 and
                all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)):
            return v  # left for the scene's own validation to report
        xyz = [float(x) * scale - o for x, o in zip(v, origin)] if coords == "model" else [float(x) for x in v]
        # Model coordinates rarely land on the grid's faces exactly: a point within SNAP_M inside the room or
        # half a cell outside it is moved onto the face.
        return [round(_snap(x, r, cell), 6) for x, r in zip(xyz, room)]

    pipe_docs = []
    for n, p in enumerate(pipes):
        d = dict(p)
        for key in ("start", "end"):
            if key in d:
                d[key] = place(d[key])
        for key in ("starts", "ends"):  # a network's terminals
            if isinstance(d.get(key), list):
                d[key] = [place(v) for v in d[key]]
        pipe_docs.append(d)
    meta = {"file": os.path.basename(path), "storey": storey_name, "storey_id": storey.GlobalId,
            "schema": model.schema, "unit_scale": scale,
            "origin": [round(float(v), 6) + 0.0 for v in origin], "boxes": len(obstacles), "voxel_error": 0}
    scene = Scene(name=name or f"{Path(path).stem} {storey_name}", room=room, obstacles=tuple(obstacles), cell=cell,
                  supports=IMPORT_SUPPORTS, ifc=meta)
    # The merge must be exact: rasterize the boxes back the way every command will, and compare.
    summary.voxel_error = meta["voxel_error"] = int((blocked_grid(scene) != union).sum())
    # The pipes, validated against the finished room (ports in blocked cells, outside the room, ...).
    scene = scene_from_dict({**scene_to_dict(scene), "pipes": pipe_docs}, pipes_from)
    summary.seconds = time.perf_counter() - t0
    summary.peak_mib = _peak_mib()
    return scene, summary


def _snap(x: float, r: float, cell: float) -> float:
    if -cell / 2 < x < SNAP_M:
        return 0.0
    if r - SNAP_M < x < r + cell / 2:
        return r
    return x


def _container(el):
    rels = getattr(el, "ContainedInStructure", None) or ()
    for r in rels:
        return r.RelatingStructure
    for r in getattr(el, "Decomposes", None) or ():  # a stair flight is part of a stair
        return _container(r.RelatingObject)
    return None


def _peak_mib() -> float:
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024
    except OSError:
        pass
    return float("nan")


# --- export ----------------------------------------------------------------------------------------

@dataclass
class ExportSummary:
    segments: int = 0
    bends: int = 0  # swept elbows
    tight: int = 0  # tight corners: bends whose runs are too short for an elbow of MIN_BEND_RADIUS
    tees: int = 0  # networks' junction fittings
    length_m: float = 0.0  # the routes' length: the segments plus each elbow's legs
    systems: int = 0
    pipes: int = 0
    schema: str = ""
    angle_unit_added: bool = False  # the --into model had no plane-angle unit; the copy states radians

    def count(self, p: "Piece") -> None:
        if p.kind == "segment":
            self.segments += 1
            self.length_m += p.length
        else:
            self.bends += p.radius > 0
            self.tight += p.radius == 0
            self.length_m += p.legs


#: The default bend radius of an elbow's centreline, in pipe diameters (a long-radius elbow).
BEND_RADIUS = 1.5
#: The tightest swept elbow, in diameters (a short-radius elbow). Where the runs either side of a bend are
#: too short for it, the bend is written as a tight corner: a sphere at the corner, the runs meeting in it.
MIN_BEND_RADIUS = 1.0


@dataclass(frozen=True)
class Piece:
    """One piece of an exported pipe, in scene metres.

    A segment runs `length` from `at` along `axis`. A swept bend starts at `at`, heading along `axis`, and
    turns by `angle` (radians) about a centre `radius` away in direction `toward`. A tight corner (radius 0)
    is a sphere at the corner point `at`, where the runs either side meet."""

    kind: str  # "segment" or "bend"
    at: np.ndarray
    axis: np.ndarray
    length: float = 0.0
    toward: Optional[np.ndarray] = None
    radius: float = 0.0
    angle: float = 0.0

    @property
    def legs(self) -> float:
        """The route length a bend stands for: from the end of one run to the start of the next, measured along
        the runs to the corner (2 R tan(angle / 2)); 0 for a tight corner, whose runs reach the corner."""
        return 2.0 * self.radius * math.tan(self.angle / 2) if self.radius else 0.0


def pipe_pieces(points, diameter: float, bend_radius: float = BEND_RADIUS) -> list[Piece]:
    """A route's bend points as pieces in flow order: segments trimmed to meet swept elbows of `bend_radius`
    diameters. A bend gets less where a run is too short for the elbows at its ends (an inner run is shared
    half and half, an end run is the bend's alone); under MIN_BEND_RADIUS it becomes a tight corner. The
    segments' lengths and the bends' `legs` add up to the route's length."""
    pts = np.asarray(points, dtype=np.float64)
    runs = [(a, b) for a, b in zip(pts[:-1], pts[1:]) if np.linalg.norm(b - a) > _EPS]
    if not runs:
        return []
    dirs = [(b - a) / np.linalg.norm(b - a) for a, b in runs]
    lengths = [float(np.linalg.norm(b - a)) for a, b in runs]
    last = len(runs) - 1
    turns = []  # per bend between run i and i + 1: (angle, trim), trim = R tan(angle / 2)
    for i in range(last):
        u, v = dirs[i], dirs[i + 1]
        angle = math.atan2(float(np.linalg.norm(np.cross(u, v))), float(u @ v))  # exact near 0 and pi too
        if angle < _STRAIGHT:  # straight on: no bend
            turns.append((0.0, 0.0, 0.0))
            continue
        if math.pi - angle < _STRAIGHT:  # a reversal: no elbow fits
            turns.append((angle, 0.0, 0.0))
            continue
        room = min(lengths[i] * (1.0 if i == 0 else 0.5), lengths[i + 1] * (1.0 if i + 1 == last else 0.5))
        tan = math.tan(angle / 2)
        radius = min(bend_radius * diameter, room / tan)
        if radius < MIN_BEND_RADIUS * diameter - 1e-9:
            radius = 0.0
        turns.append((angle, radius, radius * tan))
    pieces: list[Piece] = []
    for i, ((a, b), u, length) in enumerate(zip(runs, dirs, lengths)):
        head = turns[i - 1][2] if i else 0.0
        tail = turns[i][2] if i < last else 0.0
        if length - head - tail > _EPS:
            pieces.append(Piece("segment", a + u * head, u, length=length - head - tail))
        if i < last:
            angle, radius, trim = turns[i]
            if not angle:
                continue
            v = dirs[i + 1]
            if radius:
                n = v - u * float(u @ v)
                pieces.append(Piece("bend", b - u * trim, u, toward=n / np.linalg.norm(n), radius=radius,
                                    angle=angle))
            else:
                pieces.append(Piece("bend", b, v, angle=angle))
    return pieces


def _point(at) -> list[float]:
    return [float(v) for v in at]


class _Writer:
    """Creates the entities of the pipes in one model, for its schema and units."""

    def __init__(self, model, storey, context, to_model: Callable[[np.ndarray], np.ndarray], unit: float,
                 angle_unit: float):
        import ifcopenshell.guid

        self.f, self.storey, self.context, self.to_model = model, storey, context, to_model
        self.unit = unit  # model length units per metre
        self.angle_unit = angle_unit  # radians per model plane-angle unit
        self.guid = ifcopenshell.guid.new
        self.old = model.schema == "IFC2X3"
        oh = model.by_type("IfcOwnerHistory")
        self.oh = oh[0] if oh else None
        self.types: dict[tuple[str, float], object] = {}
        self.typed: dict[tuple[str, float], list] = {}
        self.bend_psets: dict[tuple[float, float], tuple[object, list]] = {}
        self.products: list = []
        if self.oh is None and self.old:  # IFC2X3 requires an owner history on every rooted entity
            self.oh = _owner_history(model)

    def _root(self, cls: str, **kw):
        return self.f.create_entity(cls, GlobalId=self.guid(), OwnerHistory=self.oh, **kw)

    def _axes(self, at, axis, ref=None):
        f = self.f
        if ref is None:
            ref = np.array([1.0, 0, 0]) if abs(axis[0]) < 0.9 else np.array([0, 1.0, 0])
            ref = ref - axis * float(ref @ axis)
            ref /= np.linalg.norm(ref)
        return f.createIfcAxis2Placement3D(f.createIfcCartesianPoint(_point(at)), f.createIfcDirection(_point(axis)),
                                           f.createIfcDirection(_point(ref)))

    def _origin3d(self):
        return self.f.createIfcAxis2Placement3D(self.f.createIfcCartesianPoint([0.0, 0.0, 0.0]), None, None)

    def _circle(self, r: float):
        f = self.f
        return f.createIfcCircleProfileDef("AREA", None, f.createIfcAxis2Placement2D(
            f.createIfcCartesianPoint([0.0, 0.0]), None), r)

    def pset(self, name: str, props: dict[str, tuple[str, object]], objects=None):
        """A property set of single values {name: (IFC measure type, value)}, defining `objects` if given."""
        f = self.f
        values = [f.createIfcPropertySingleValue(k, None, f.create_entity(t, v), None) for k, (t, v) in props.items()]
        pset = self._root("IfcPropertySet", Name=name, HasProperties=values)
        if objects:
            self._root("IfcRelDefinesByProperties", RelatedObjects=list(objects), RelatingPropertyDefinition=pset)
        return pset

    def _type(self, kind: str, diameter: float):
        key = (kind, round(diameter, 9))
        if key not in self.types:
            size = f"{diameter * 1000:g} mm"
            nominal = {"NominalDiameter": ("IfcPositiveLengthMeasure", diameter * self.unit)}
            if kind == "segment":
                t = self._root("IfcPipeSegmentType", Name=f"pipetool segment {size}", PredefinedType="RIGIDSEGMENT")
                t.HasPropertySets = [self.pset("Pset_PipeSegmentTypeCommon", nominal)]
            elif kind == "tee":
                t = self._root("IfcPipeFittingType", Name=f"pipetool tee {size}", PredefinedType="JUNCTION")
                if self.old:
                    t.HasPropertySets = [self.pset("Pset_PipeFittingTypeCommon", nominal)]
            else:
                t = self._root("IfcPipeFittingType", Name=f"pipetool bend {size}", PredefinedType="BEND")
                if self.old:  # IFC4's Pset_PipeFittingTypeCommon has no NominalDiameter; its ports carry it
                    t.HasPropertySets = [self.pset("Pset_PipeFittingTypeCommon", nominal)]
            self.types[key] = t
        return key

    def piece(self, p: Piece, name: str, diameter: float, system: str):
        """The element for one piece, typed by its kind and diameter, with a port at each end (placed there)."""
        f, u = self.f, self.unit
        r = diameter / 2 * u
        end = np.zeros(3)  # the far port, in the piece's own coordinates
        if p.kind == "segment":
            solid = f.createIfcExtrudedAreaSolid(self._circle(r), self._origin3d(),
                                                 f.createIfcDirection([0.0, 0.0, 1.0]), p.length * u)
            rep_type, ref = "SweptSolid", None
            end = np.array([0.0, 0.0, p.length * u])
        elif p.radius:  # an elbow: the pipe's circle revolved about an axis through the bend's centre
            big = p.radius * u
            axis = f.createIfcAxis1Placement(f.createIfcCartesianPoint([big, 0.0, 0.0]),
                                             f.createIfcDirection([0.0, 1.0, 0.0]))
            solid = f.createIfcRevolvedAreaSolid(self._circle(r), self._origin3d(), axis, p.angle / self.angle_unit)
            rep_type, ref = "SweptSolid", p.toward
            end = np.array([big * (1 - math.cos(p.angle)), 0.0, big * math.sin(p.angle)])
        else:  # a tight corner
            solid = f.createIfcCsgSolid(f.createIfcSphere(self._origin3d(), r))
            # 'SolidModel', not 'CSG': IFC2X3's IfcShapeRepresentationTypes allows only IfcBooleanResult items
            # under 'CSG', and an IfcCsgSolid is a solid model in both schemas.
            rep_type, ref = "SolidModel", None
        shape = f.createIfcProductDefinitionShape(None, None, [
            f.createIfcShapeRepresentation(self.context, "Body", rep_type, [solid])])
        place = f.createIfcLocalPlacement(None, self._axes(self.to_model(p.at), p.axis, ref))
        seg = p.kind == "segment"
        if self.old:
            el = self._root("IfcFlowSegment" if seg else "IfcFlowFitting", Name=name, ObjectPlacement=place,
                            Representation=shape)
        else:
            el = self._root("IfcPipeSegment" if seg else "IfcPipeFitting", Name=name, ObjectPlacement=place,
                            Representation=shape, PredefinedType="RIGIDSEGMENT" if seg else "BEND")
        self.typed.setdefault(self._type(p.kind, diameter), []).append(el)
        ports = self._ports(el, place, name, system, (("SINK", np.zeros(3)), ("SOURCE", end)))
        if not self.old:
            if p.kind == "bend":
                bend = {"BendAngle": ("IfcPositivePlaneAngleMeasure", p.angle / self.angle_unit)}
                if p.radius:
                    bend["BendRadius"] = ("IfcPositiveLengthMeasure", p.radius * u)
                key = (round(p.angle, 9), round(p.radius, 9))
                if key not in self.bend_psets:
                    self.bend_psets[key] = (self.pset("Pset_PipeFittingTypeBend", bend), [])
                self.bend_psets[key][1].append(el)
        self.products.append(el)
        return el, ports

    def _ports(self, el, place, name: str, system: str, flows) -> list:
        """Ports of element el, each (flow, point in its own coordinates), placed there and nested in it."""
        f = self.f
        ports = []
        for flow, at in flows:
            port_place = f.createIfcLocalPlacement(place, f.createIfcAxis2Placement3D(
                f.createIfcCartesianPoint(_point(at)), None, None))
            kw = {} if self.old else {"PredefinedType": "PIPE", "SystemType": _SYSTEM_TYPE.get(system, "NOTDEFINED")}
            label = flow.lower() if len(flows) == 2 else f"{flow.lower()} {len(ports) + 1}"
            port = self._root("IfcDistributionPort", Name=f"{name} {label}", FlowDirection=flow,
                              ObjectPlacement=port_place, **kw)
            if self.old:
                self._root("IfcRelConnectsPortToElement", RelatingPort=port, RelatedElement=el)
            ports.append(port)
        if not self.old:
            self._root("IfcRelNests", RelatingObject=el, RelatedObjects=ports)
        return ports

    def tee(self, at, name: str, diameter: float, system: str, sinks: int):
        """A network's tee: a junction fitting (a sphere of the pipe's size at the tee's centre, where the
        runs meet), with three ports there: `sinks` of them flowing in, the others out."""
        f = self.f
        solid = f.createIfcCsgSolid(f.createIfcSphere(self._origin3d(), diameter / 2 * self.unit))
        shape = f.createIfcProductDefinitionShape(None, None, [
            f.createIfcShapeRepresentation(self.context, "Body", "SolidModel", [solid])])
        place = f.createIfcLocalPlacement(None, self._axes(self.to_model(at), np.array([0.0, 0.0, 1.0])))
        if self.old:
            el = self._root("IfcFlowFitting", Name=name, ObjectPlacement=place, Representation=shape)
        else:
            el = self._root("IfcPipeFitting", Name=name, ObjectPlacement=place, Representation=shape,
                            PredefinedType="JUNCTION")
        self.typed.setdefault(self._type("tee", diameter), []).append(el)
        flows = [("SINK", np.zeros(3))] * sinks + [("SOURCE", np.zeros(3))] * (3 - sinks)
        ports = self._ports(el, place, name, system, flows)
        self.products.append(el)
        return el, ports

    def link(self, source, sink) -> None:
        """Connect one element's outflowing port to the next one's inflowing port."""
        self._root("IfcRelConnectsPorts", RelatingPort=source, RelatedPort=sink)

    def connect(self, a_ports, b_ports) -> None:
        self._root("IfcRelConnectsPorts", RelatingPort=a_ports[1], RelatedPort=b_ports[0])

    def system(self, name: str, system: str, members) -> None:
        if self.old:
            group = self._root("IfcSystem", Name=name, ObjectType=system)
        else:
            group = self._root("IfcDistributionSystem", Name=name, ObjectType=system,
                               PredefinedType=_SYSTEM_TYPE.get(system, "NOTDEFINED"))
        self._root("IfcRelAssignsToGroup", RelatedObjects=list(members), RelatingGroup=group)
        building = next((r.RelatingObject for r in self.storey.Decomposes or ()
                         if r.RelatingObject.is_a("IfcBuilding")), None)
        if building is not None:  # the building the system serves, as BIM tools group systems by it
            self._root("IfcRelServicesBuildings", RelatingSystem=group, RelatedBuildings=[building])

    def finish(self) -> None:
        for key, els in self.typed.items():  # one typing relation per type, as both schemas require
            self._root("IfcRelDefinesByType", RelatedObjects=els, RelatingType=self.types[key])
        for pset, els in self.bend_psets.values():
            self._root("IfcRelDefinesByProperties", RelatedObjects=els, RelatingPropertyDefinition=pset)
        if self.products:
            self._root("IfcRelContainedInSpatialStructure", RelatedElements=self.products,
                       RelatingStructure=self.storey)


def _owner_history(model):
    import time as _time

    person = model.create_entity("IfcPerson", FamilyName="pipetool")
    org = model.create_entity("IfcOrganization", Name="pipetool")
    who = model.create_entity("IfcPersonAndOrganization", ThePerson=person, TheOrganization=org)
    from . import __version__

    app = model.create_entity("IfcApplication", ApplicationDeveloper=org, Version=__version__,
                              ApplicationFullName="pipetool", ApplicationIdentifier="pipetool")
    return model.create_entity("IfcOwnerHistory", OwningUser=who, OwningApplication=app, ChangeAction="ADDED",
                               CreationDate=int(_time.time()))


def _new_model(storey_name: str):
    import ifcopenshell.api

    f = ifcopenshell.api.run("project.create_file", version="IFC4")
    project = ifcopenshell.api.run("root.create_entity", f, ifc_class="IfcProject", name="pipetool")
    length = ifcopenshell.api.run("unit.add_si_unit", f, unit_type="LENGTHUNIT")
    angle = ifcopenshell.api.run("unit.add_si_unit", f, unit_type="PLANEANGLEUNIT")
    ifcopenshell.api.run("unit.assign_unit", f, units=[length, angle])
    model_ctx = ifcopenshell.api.run("context.add_context", f, context_type="Model")
    body = ifcopenshell.api.run("context.add_context", f, context_type="Model", context_identifier="Body",
                                target_view="MODEL_VIEW", parent=model_ctx)
    site = ifcopenshell.api.run("root.create_entity", f, ifc_class="IfcSite", name="Site")
    building = ifcopenshell.api.run("root.create_entity", f, ifc_class="IfcBuilding", name="Building")
    storey = ifcopenshell.api.run("root.create_entity", f, ifc_class="IfcBuildingStorey", name=storey_name)
    ifcopenshell.api.run("aggregate.assign_object", f, products=[site], relating_object=project)
    ifcopenshell.api.run("aggregate.assign_object", f, products=[building], relating_object=site)
    ifcopenshell.api.run("aggregate.assign_object", f, products=[storey], relating_object=building)
    return f, storey, body


def _body_context(model):
    ctxs = model.by_type("IfcGeometricRepresentationContext")
    for c in ctxs:  # a Body subcontext first, else the 3D model context
        if c.is_a("IfcGeometricRepresentationSubContext") and c.ContextIdentifier == "Body":
            return c
    for c in ctxs:
        if not c.is_a("IfcGeometricRepresentationSubContext") and c.ContextType == "Model":
            return c
    return ctxs[0] if ctxs else None


def export_ifc(scene: Scene, layout, out_path, into: Optional[str] = None,
               bend_radius: float = BEND_RADIUS) -> ExportSummary:
    """Write the layout's routed pipes to out_path: a new IFC4 model in metres and radians, or with `into` a copy
    of that model (never modified) with the pipes added in its storey, coordinates and units. Elbows have a
    centreline radius of `bend_radius` diameters where the runs allow (pipe_pieces)."""
    ifcopenshell = _ifcopenshell()
    import ifcopenshell.util.unit

    if not (math.isfinite(bend_radius) and bend_radius >= MIN_BEND_RADIUS):
        raise InputError(str(out_path), f"bend radius: expected at least {MIN_BEND_RADIUS:g} pipe diameters "
                                        f"(a short-radius elbow), got {bend_radius:g}")
    meta = scene.ifc or {}
    origin = np.array(meta.get("origin", (0.0, 0.0, 0.0)), dtype=np.float64)
    storey_name = meta.get("storey", "Storey")
    if into is not None:
        if Path(into).resolve() == Path(out_path).resolve():
            raise InputError(str(out_path), "--ifc: is the --into model itself; the input is never modified")
        model = open_model(into)
        if not meta:
            raise InputError(into, f"--into: the scene {scene.name!r} was not imported from IFC, so its place in "
                                   f"the model is unknown (import it with pipetool import)")
        scale = float(ifcopenshell.util.unit.calculate_unit_scale(model))
        if abs(scale - float(meta["unit_scale"])) > 1e-12:
            raise InputError(into, f"--into: its length unit ({scale:g} m) is not the one the scene was imported "
                                   f"from ({meta['unit_scale']:g} m)")
        storeys = model.by_type("IfcBuildingStorey")
        # The storey the scene was imported from: by its GlobalId where the scene records it (names may repeat).
        storeys = ([s for s in storeys if s.GlobalId == meta["storey_id"]] if meta.get("storey_id") else []) or \
            [s for s in storeys if storey_name in (s.Name, s.GlobalId)]
        if not storeys:
            raise InputError(into, f"--into: no storey named {storey_name!r}, which the scene was imported from")
        storey, context = storeys[0], _body_context(model)
    else:
        model, storey, context = _new_model(storey_name)
        scale = 1.0
    out = ExportSummary(schema=model.schema)
    if ifcopenshell.util.unit.get_project_unit(model, "PLANEANGLEUNIT") is None:
        # IFC's default is radians, which our angles are in; stated, so that no reader has to guess (without
        # it, IfcOpenShell turns revolved solids the other way).
        radian = model.create_entity("IfcSIUnit", UnitType="PLANEANGLEUNIT", Name="RADIAN")
        project = (model.by_type("IfcProject") or [None])[0]
        if project is not None and project.UnitsInContext is not None:
            project.UnitsInContext.Units = tuple(project.UnitsInContext.Units) + (radian,)
        elif project is not None:  # no unit assignment at all: one with the angle unit alone
            project.UnitsInContext = model.create_entity("IfcUnitAssignment", Units=[radian])
        out.angle_unit_added = True
    angle_unit = float(ifcopenshell.util.unit.calculate_unit_scale(model, "PLANEANGLEUNIT")) or 1.0
    unit = 1.0 / scale
    w = _Writer(model, storey, context, lambda p: (np.asarray(p) + origin) * unit, unit, angle_unit)
    pipes = {p.id: p for p in scene.pipes}
    by_system: dict[str, list] = {}
    for r in layout.routes:
        if not r.routed or r.pipe not in pipes:
            continue
        pipe = pipes[r.pipe]
        prev, members, ports_all, counts = None, [], [], Counter()
        if r.branches:
            _network_pieces(w, scene, r, pipe, bend_radius, members, ports_all, out)
        for p in (pipe_pieces(r.points, pipe.diameter, bend_radius) if not r.branches else ()):
            counts[p.kind] += 1
            el, ports = w.piece(p, f"{pipe.id} {p.kind} {counts[p.kind]}", pipe.diameter, pipe.system)
            if prev is not None:
                w.connect(prev, ports)
            prev = ports
            members.append(el)
            ports_all.extend(ports)
            out.count(p)
        if not members:
            continue
        nominal = ("IfcPositiveLengthMeasure", pipe.diameter * unit)
        w.pset("Pipetool_Pipe", {"PipeId": ("IfcIdentifier", pipe.id), "System": ("IfcLabel", pipe.system),
                                 "NominalDiameter": nominal}, members)
        if not w.old:  # IFC4 ports carry the pipe's size, as fittings' common psets have none
            w.pset("Pset_DistributionPortTypePipe", {"NominalDiameter": nominal}, ports_all)
        by_system.setdefault(pipe.system, []).extend(members)
        out.pipes += 1
    for system, members in sorted(by_system.items()):
        if members:
            w.system(f"pipetool {system}", system, members)
    out.systems = sum(1 for m in by_system.values() if m)
    w.finish()
    _write_model(model, out_path)
    return out


def _network_pieces(w: _Writer, scene: Scene, r, pipe, bend_radius: float, members: list, ports_all: list,
                    out: ExportSummary) -> None:
    """A network's pieces: each key path of its tree (network.key_paths) as segments and elbows in flow order,
    a junction fitting at each tee, ports connected along the flow (a drainage network's towards its
    outlet, its tree's root)."""
    from .grid import Port, pipe_ports, route_polyline
    from .network import key_paths, tee_cells

    ports = pipe_ports(scene, pipe)
    root, terms = ports[0], ports[1:]
    branches = [(b.to, b.cells) for b in r.branches]
    tees = {c: n for n, c in enumerate(dict.fromkeys(tee_cells(branches)))}
    by_cell = {tuple(t.ijk): t for t in terms}
    drain = pipe.system == "drainage"
    # Per tee: the pieces' ports that meet it, (port, flows into the tee?).
    meet: dict[tuple, list] = {c: [] for c in tees}
    counts: Counter = Counter()
    for path in key_paths(branches, root, terms):
        a, b = tuple(int(v) for v in path[0]), tuple(int(v) for v in path[-1])
        start = root if a == tuple(root.ijk) else Port(a, FREE, None)
        end = by_cell.get(b, Port(b, FREE, None))
        pts = route_polyline(path, start, end, scene.cell, scene.room)
        if drain:
            pts = pts[::-1]
        prev, first = None, None
        for p in pipe_pieces(pts, pipe.diameter, bend_radius):
            counts[p.kind] += 1
            el, pp = w.piece(p, f"{pipe.id} {p.kind} {counts[p.kind]}", pipe.diameter, pipe.system)
            if prev is not None:
                w.connect(prev, pp)
            first = first or pp
            prev = pp
            members.append(el)
            ports_all.extend(pp)
            out.count(p)
        if prev is None:
            continue
        up, down = (b, a) if drain else (a, b)  # the key cells at the path's flow start and end
        if up in meet:
            meet[up].append((first[0], False))
        if down in meet:
            meet[down].append((prev[1], True))
    for cell, n in tees.items():
        ins = [p for p, into in meet[cell] if into]
        outs = [p for p, into in meet[cell] if not into]
        at = (np.asarray(cell, dtype=np.float64) + 0.5) * scene.cell
        el, tp = w.tee(at, f"{pipe.id} tee {n + 1}", pipe.diameter, pipe.system, len(ins))
        for port, mine in zip(ins, tp[:len(ins)]):
            w.link(port, mine)
        for port, mine in zip(outs, tp[len(ins):]):
            w.link(mine, port)
        members.append(el)
        ports_all.extend(tp)
        out.tees += 1


def _write_model(model, path) -> None:
    """The model as IFC text, written atomically (write_atomic): on a read-only folder or a full disk, one
    OutputError line and no temp file left behind; an existing file stays whole."""
    write_atomic(path, model.to_string())


def _rotate(v: np.ndarray, w: np.ndarray, angle: float) -> np.ndarray:
    """v turned by `angle` about the unit axis w, right-handed (Rodrigues), as IfcRevolvedAreaSolid revolves."""
    return v * math.cos(angle) + np.cross(w, v) * math.sin(angle) + w * float(w @ v) * (1 - math.cos(angle))


def _solid_ends(item, angle_unit: float) -> Optional[tuple[np.ndarray, np.ndarray]]:
    """Where a piece's solid starts and ends (its centreline), in the element's coordinates: from the solid's
    definition alone, not from anything export computed."""
    import ifcopenshell.util.placement

    pos = (np.asarray(ifcopenshell.util.placement.get_axis2placement(item.Position), dtype=np.float64)
           if getattr(item, "Position", None) is not None else np.eye(4))
    origin = pos[:3, 3]
    if item.is_a("IfcExtrudedAreaSolid"):
        along = np.asarray(item.ExtrudedDirection.DirectionRatios, dtype=np.float64)
        return origin, origin + pos[:3, :3] @ (along / np.linalg.norm(along)) * float(item.Depth)
    if item.is_a("IfcRevolvedAreaSolid"):
        centre = np.array(list(item.Axis.Location.Coordinates) + [0.0] * (3 - len(item.Axis.Location.Coordinates)))
        w = np.asarray(item.Axis.Axis.DirectionRatios if item.Axis.Axis else (0.0, 0.0, 1.0), dtype=np.float64)
        end = centre + _rotate(-centre, w / np.linalg.norm(w), float(item.Angle) * angle_unit)
        return origin, origin + pos[:3, :3] @ end
    if item.is_a("IfcCsgSolid"):
        return origin, origin
    return None


def read_back(path) -> dict:
    """What an exported file holds, read with ifcopenshell: pipe segments, bends (swept elbows and tight
    corners), tees (networks' junctions), the pipes' length in metres (the segments' extrusions plus each elbow's legs, 2 R tan(angle / 2)
    from its revolved solid), their centreline length (elbows' arcs R x angle), systems, port connections, and
    the joints that do not meet: a piece's ports not at its solid's ends (computed from the solid and its
    placement), or connected ports apart (in world coordinates). The round-trip check."""
    model = open_model(path)
    import ifcopenshell.util.placement
    import ifcopenshell.util.system
    import ifcopenshell.util.unit

    scale = float(ifcopenshell.util.unit.calculate_unit_scale(model))
    angle_unit = float(ifcopenshell.util.unit.calculate_unit_scale(model, "PLANEANGLEUNIT")) or 1.0
    old = model.schema == "IFC2X3"
    tol = 1e-6 / scale  # a micrometre, in model units

    def ours(el, name):  # typed by pipetool's own types: a model given to --into may hold pipes already
        return any((r.RelatingType.Name or "").startswith(name) for r in (el.IsDefinedBy if old else el.IsTypedBy)
                   or () if r.is_a("IfcRelDefinesByType"))

    def items(el):
        return [i for rep in (el.Representation.Representations if el.Representation else ()) for i in rep.Items]

    def at(placement) -> np.ndarray:
        return np.asarray(ifcopenshell.util.placement.get_local_placement(placement), dtype=np.float64)

    segs = [e for e in model.by_type("IfcFlowSegment" if old else "IfcPipeSegment") if ours(e, "pipetool segment")]
    bends = [e for e in model.by_type("IfcFlowFitting" if old else "IfcPipeFitting") if ours(e, "pipetool bend")]
    tees = [e for e in model.by_type("IfcFlowFitting" if old else "IfcPipeFitting") if ours(e, "pipetool tee")]
    systems = [g for g in model.by_type("IfcSystem") if (g.Name or "").startswith("pipetool ")]
    length = centreline = 0.0
    swept = 0
    joints: list[str] = []
    for el in segs + bends:
        solid = items(el)
        for i in solid:
            if i.is_a("IfcExtrudedAreaSolid"):
                length += float(i.Depth) * scale
                centreline += float(i.Depth) * scale
            elif i.is_a("IfcRevolvedAreaSolid"):
                radius = math.hypot(*[float(v) for v in i.Axis.Location.Coordinates[:2]]) * scale
                angle = float(i.Angle) * angle_unit
                length += 2 * radius * math.tan(angle / 2)
                centreline += radius * angle
                swept += 1
        ends = _solid_ends(solid[0], angle_unit) if len(solid) == 1 else None
        if ends is None:
            joints.append(f"{el.Name}: not one solid of a known kind")
            continue
        m = at(el.ObjectPlacement)
        for flow, local in zip(("SINK", "SOURCE"), ends):
            ports = ifcopenshell.util.system.get_ports(el, flow)
            where = m[:3, :3] @ local + m[:3, 3]
            if len(ports) != 1 or np.abs(at(ports[0].ObjectPlacement)[:3, 3] - where).max() > tol:
                joints.append(f"{el.Name}: its {flow.lower()} port is not at its solid's end")
    for el in tees:  # a junction: a sphere with its three ports at its centre, one flowing in at least
        m = at(el.ObjectPlacement)
        ports = ifcopenshell.util.system.get_ports(el)
        if len(ports) != 3 or any(np.abs(at(p.ObjectPlacement)[:3, 3] - m[:3, 3]).max() > tol for p in ports):
            joints.append(f"{el.Name}: not three ports at its centre")
    names = {e.Name for e in segs + bends + tees}
    connections = 0
    for r in model.by_type("IfcRelConnectsPorts"):
        if (r.RelatingPort.Name or "").rsplit(" ", 1)[0] in names:
            connections += 1
            a, b = (at(p.ObjectPlacement)[:3, 3] for p in (r.RelatingPort, r.RelatedPort))
            if np.abs(a - b).max() > tol:
                joints.append(f"{r.RelatingPort.Name} and {r.RelatedPort.Name}: connected but apart")
    return {"schema": model.schema, "segments": len(segs), "bends": len(bends), "tees": len(tees), "swept": swept,
            "length_m": length, "centreline_m": centreline, "systems": len(systems), "connections": connections,
            "joints": joints}
