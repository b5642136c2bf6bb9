"""Reading a storey: one storey of a model as a scene. Each element of the imported classes is triangulated by
ifcopenshell's geometry iterator in world coordinates and metres (mapped items, clippings and openings applied),
voxelized, and its cells merged greedily into boxes: an ordinary scene whose boxes block exactly the voxelized
cells. The scene keeps each box's IFC GlobalId and class, and how to go back: model = (scene + origin) /
unit_scale."""

from __future__ import annotations

import math
import os
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional, Sequence

import numpy as np

from ..errors import InputError
from ..fileio import excerpt, parse_yaml, read_bytes
from ..scene import DEFAULT_CELL, MAX_CELLS, Obstacle, Scene, scene_from_dict, scene_to_dict
from .model import _peak_mib, open_model

#: The IFC classes imported as obstacles by default (subclasses included); a schema lacking one skips it.
DEFAULT_CLASSES = ("IfcColumn", "IfcBeam", "IfcWall", "IfcSlab", "IfcMember", "IfcStair", "IfcStairFlight",
                   "IfcRailing", "IfcDoor", "IfcWindow", "IfcPlate", "IfcCurtainWall", "IfcDuctSegment",
                   "IfcDuctFitting", "IfcPipeSegment", "IfcPipeFitting", "IfcCableCarrierSegment",
                   "IfcCableCarrierFitting", "IfcFlowSegment", "IfcFlowFitting")
#: Elements that block the whole opening they fill (IfcRelFillsElement), through the wall, besides their own
#: body: no pipe runs through a doorway or a window's reveal.
OPENING_FILLERS = ("IfcDoor", "IfcWindow")
_KIND = {"IfcColumn": "column", "IfcBeam": "beam", "IfcWall": "wall", "IfcWallStandardCase": "wall",
         "IfcSlab": "slab", "IfcDoor": "opening", "IfcWindow": "opening", "IfcCurtainWall": "opening",
         "IfcDuctSegment": "duct", "IfcDuctFitting": "duct", "IfcPipeSegment": "pipe",
         "IfcPipeFitting": "pipe", "IfcCableCarrierSegment": "cable_tray", "IfcCableCarrierFitting": "cable_tray",
         "IfcFlowSegment": "pipe", "IfcFlowFitting": "pipe"}
#: A flow segment or fitting of no more specific class (IFC2X3's are all such) takes its kind from its type.
_TYPE_KIND = {"IfcDuctSegmentType": "duct", "IfcDuctFittingType": "duct", "IfcCableCarrierSegmentType": "cable_tray",
              "IfcCableCarrierFittingType": "cable_tray", "IfcPipeSegmentType": "pipe", "IfcPipeFittingType": "pipe"}


def _kind_of(el) -> str:
    """An element's obstacle kind: by its class, and for a generic flow segment or fitting by its type."""
    kind = next((_KIND[c] for c in _KIND if el.is_a(c)), "other")
    if el.is_a() in ("IfcFlowSegment", "IfcFlowFitting"):
        import ifcopenshell.util.element

        t = ifcopenshell.util.element.get_type(el)
        kind = next((k for c, k in _TYPE_KIND.items() if t is not None and t.is_a(c)), kind)
    return kind
IMPORT_SUPPORTS = ("column", "beam", "wall", "slab", "ceiling")
"""What an imported storey's pipes may be fixed to: in a real storey they hang from the slab above (the
routing space's ceiling is its underside), besides running along walls, columns and beams."""
_EPS = 1e-6
#: Bounds on --height and --region (metres): beyond them the cell counts overflow long before memory runs out.
MAX_HEIGHT_M = 1000.0
MAX_COORD_M = 1e7


@dataclass
class ImportSummary:
    elements: Counter = field(default_factory=Counter)
    """Elements voxelized, by IFC class (those with cells in the routing space)."""
    outside: int = 0
    """Elements of the imported classes outside the routing space."""
    outside_by_class: Counter = field(default_factory=Counter)
    thin: int = 0
    """Elements inside its bounds that reach into no cell by TOUCH_TOL_M (voxel.py)."""
    thin_by_class: Counter = field(default_factory=Counter)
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
    """(element, (m, 3, 3) triangles in metres, world coordinates, whether it is an opening) for every element of
    the classes: one closed mesh each, and for a door or window a second one, the opening it fills
    (OPENING_FILLERS), which blocks cells but does not widen the storey's extent."""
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
    filled = {}  # opening element id -> the door or window that fills it
    for el in elements:
        if any(el.is_a(c) for c in OPENING_FILLERS):
            for rel in getattr(el, "FillsVoids", None) or ():
                filled[rel.RelatingOpeningElement.id()] = el
    settings = ifcopenshell.geom.settings()
    settings.set("use-world-coords", True)
    it = ifcopenshell.geom.iterator(settings, model, 1, include=elements + [model.by_id(i) for i in filled])
    if not it.initialize():
        return
    done = 0
    while True:
        shape = it.get()
        verts = np.asarray(shape.geometry.verts, dtype=np.float64).reshape(-1, 3)
        faces = np.asarray(shape.geometry.faces, dtype=np.int64).reshape(-1, 3)
        done += 1
        if progress:
            progress(done, len(elements) + len(filled))
        yield filled.get(shape.id) or model.by_id(shape.id), verts[faces], shape.id in filled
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
    from ..grid import blocked_grid

    t0 = time.perf_counter()
    path = str(model_path)
    model = open_model(path)
    import ifcopenshell.util.unit

    scale = float(ifcopenshell.util.unit.calculate_unit_scale(model))
    if classes is not DEFAULT_CLASSES:
        check_classes(model, classes, path)
    storey = find_storey(model, scale, storey_name, path)
    storey_name = storey.Name or storey.GlobalId
    z0 = _storey_z(model, storey, scale)
    shapes = list(_shapes(model, classes, progress))
    if height is not None and not (math.isfinite(height) and 0 < height <= MAX_HEIGHT_M):
        raise InputError("--height", f"{height:g}: expected a positive number of metres, at most {MAX_HEIGHT_M:g}")
    plan = _plan(region, shapes, storey, path)
    top = z0 + float(height) if height is not None else _top(model, scale, storey, shapes, plan, path)
    shape, origin, room = _space(plan, z0, top, cell, path)
    summary = ImportSummary(shape=shape)
    obstacles, union = _obstacles(shapes, shape, origin, room, cell, summary)
    pipe_docs = _place_pipes(pipes, coords, scale, origin)
    meta = {"file": os.path.basename(path), "storey": storey_name, "storey_id": storey.GlobalId,
            "schema": model.schema, "unit_scale": scale,
            "origin": [round(float(v), 6) + 0.0 for v in origin], "boxes": len(obstacles), "voxel_error": 0}
    scene = Scene(name=name or f"{Path(path).stem} {storey_name}", room=room, obstacles=tuple(obstacles), cell=cell,
                  supports=IMPORT_SUPPORTS, stubs=True, ifc=meta)
    # The merge must be exact: rasterize the boxes back the way every command will, and compare.
    summary.voxel_error = meta["voxel_error"] = int((blocked_grid(scene) != union).sum())
    # The pipes, validated against the finished room (ports in blocked cells, outside the room, ...).
    try:
        scene = scene_from_dict({**scene_to_dict(scene), "pipes": pipe_docs}, pipes_from)
    except InputError as e:
        if coords != "model":
            raise
        # The points were given in model units: say that the ones named here are the scene's, in metres.
        at = [round(float(v), 3) + 0.0 for v in origin]
        raise InputError(pipes_from, [f"{line} (scene metres: the ports' model units x {scale:g} m, less the "
                                      f"scene's origin at {at} m in the model)" for line in e.problems]) from None
    summary.seconds = time.perf_counter() - t0
    summary.peak_mib = _peak_mib()
    return scene, summary


def _plan(region: Optional[Sequence[float]], shapes: list, storey, path: str) -> tuple[float, float, float, float]:
    """The routing space's plan (x0, y0, x1, y1), model metres: `region` checked, or the extent of what the storey
    contains."""
    if region is not None:
        x0, y0, x1, y1 = (float(v) for v in region)
        if not all(math.isfinite(v) for v in (x0, y0, x1, y1)) or not (x1 > x0 and y1 > y0):
            raise InputError("--region", f"{region}: expected x0,y0,x1,y1 with x1 > x0 and y1 > y0")
        if not all(abs(v) <= MAX_COORD_M for v in (x0, y0, x1, y1)):
            raise InputError("--region", f"{region}: expected coordinates within {MAX_COORD_M:,.0f} m of the "
                                         f"model's origin")
        return x0, y0, x1, y1
    own = [tri for el, tri, hole in shapes if not hole and (c := _container(el)) is not None and c.id() == storey.id()]
    if not own:
        raise InputError(path, f"--storey: {storey.Name or storey.GlobalId!r} contains no elements of the imported "
                               f"classes; give --region")
    pts = np.concatenate([t.reshape(-1, 3) for t in own])
    (x0, y0), (x1, y1) = pts[:, :2].min(axis=0), pts[:, :2].max(axis=0)
    return float(x0), float(y0), float(x1), float(y1)


def _top(model, scale: float, storey, shapes: list, plan, path: str) -> float:
    """The routing space's top, model metres: the underside of the floor slabs of the storeys above within the
    plan, up to the next storey's elevation; that elevation where no slab is found."""
    storeys = model.by_type("IfcBuildingStorey")
    z0 = _storey_z(model, storey, scale)
    x0, y0, x1, y1 = plan
    above = sorted(z for z in (_storey_z(model, s, scale) for s in storeys) if z > z0 + 0.5)
    limit = above[0] + _EPS if above else math.inf
    upper = {s.id() for s in storeys if _storey_z(model, s, scale) > z0 + 0.5}
    undersides = []
    for el, tri, _ in shapes:
        c = _container(el)
        if not el.is_a("IfcSlab") or c is None or c.id() not in upper:
            continue
        p = tri.reshape(-1, 3)
        lo, hi = p.min(axis=0), p.max(axis=0)
        if z0 + 0.5 < lo[2] <= limit and lo[0] < x1 and hi[0] > x0 and lo[1] < y1 and hi[1] > y0:
            undersides.append(lo[2])
    if undersides:
        return float(min(undersides))
    if above:
        return above[0]
    raise InputError(path, f"--storey: nothing above {storey.Name or storey.GlobalId!r} closes its space; "
                           f"give --height")


def _space(plan, z0: float, top: float, cell: float, path: str):
    """(shape in cells, origin in model metres, room size in metres): whole cells, the plan rounded out to cover
    it, the height rounded down to stay under the slab."""
    x0, y0, x1, y1 = plan
    dims = (x1 - x0, y1 - y0, top - z0)
    shape = (int(math.ceil(dims[0] / cell - 1e-6)), int(math.ceil(dims[1] / cell - 1e-6)),
             int(math.floor(dims[2] / cell + 1e-6)))
    if math.prod(shape) > MAX_CELLS:
        raise InputError(path, f"the routing space {dims[0]:.1f} x {dims[1]:.1f} x {dims[2]:.1f} m is "
                               f"{math.prod(shape):,} cells of {cell:g} m, more than {MAX_CELLS:,}; give a smaller "
                               f"--region or a larger --cell")
    if min(shape) < 2:
        raise InputError(path, f"the routing space {dims[0]:.2f} x {dims[1]:.2f} x {dims[2]:.2f} m is smaller than "
                               f"two cells of {cell:g} m on some axis")
    return shape, np.array([x0, y0, z0]), tuple(round(n * cell, 6) for n in shape)


def _obstacles(shapes: list, shape, origin: np.ndarray, room, cell: float, summary: ImportSummary):
    """Each element inside the space voxelized within its own bounds and merged into boxes: (obstacles, the
    union of their cells). Counts what was voxelized, outside or too thin in `summary`."""
    from ..voxel import merge_boxes, voxelize

    obstacles: list[Obstacle] = []
    union = np.zeros(shape, dtype=bool)
    hi_corner = origin + np.array(room)
    meshes: dict[int, tuple] = {}  # per element, in file order: (element, its closed meshes)
    for el, tri, _ in shapes:
        meshes.setdefault(el.id(), (el, []))[1].append(tri)
    for el, tris in meshes.values():
        p = np.concatenate(tris).reshape(-1, 3)
        lo, hi = p.min(axis=0), p.max(axis=0)
        # Touching a face of the space (to float noise: a storey at -1.8e-12 mm over its floor slab) is outside.
        if (lo >= hi_corner - _EPS).any() or (hi <= origin + _EPS).any():
            summary.outside += 1
            summary.outside_by_class[el.is_a()] += 1
            continue
        a = np.clip(np.floor((lo - origin) / cell).astype(int) - 1, 0, shape)
        b = np.clip(np.ceil((hi - origin) / cell).astype(int) + 1, 0, shape)
        sub = np.zeros(tuple(int(v) for v in b - a), dtype=bool)
        for tri in tris:  # each mesh on its own: the crossings' parity holds within one closed mesh
            sub |= voxelize(tri, sub.shape, origin + a * cell, cell)
        if not sub.any():
            summary.thin += 1
            summary.thin_by_class[el.is_a()] += 1
            continue
        union[a[0]:b[0], a[1]:b[1], a[2]:b[2]] |= sub
        cls = el.is_a()
        summary.elements[cls] += 1
        kind = _kind_of(el)
        for i0, j0, k0, i1, j1, k1 in merge_boxes(sub):
            lo_c = (a + np.array([i0, j0, k0])) * cell
            hi_c = (a + np.array([i1, j1, k1]) + 1) * cell
            obstacles.append(Obstacle(kind, tuple(round(float(v), 6) for v in lo_c),
                                      tuple(round(float(v), 6) for v in hi_c),
                                      {"ifc_class": cls, "global_id": el.GlobalId}))
    summary.boxes = len(obstacles)
    return obstacles, union


def _place_pipes(pipes: Sequence[dict], coords: str, scale: float, origin: np.ndarray) -> list:
    """The pipes' points in scene metres (from model units with coords="model"), exactly where they were asked:
    a port up to 1 mm inside a face of the routing space or half a cell outside it is a port on that face
    (scene.port_faces), and every output runs the pipe to the point itself. Anything malformed is left for the
    scene's validation."""
    def place(v):
        if not (isinstance(v, (list, tuple)) and len(v) == 3 and
                all(isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in v)):
            return v  # as given, for the scene's validation to name (NaN, infinities, non-numbers)
        xyz = ([float(x) * scale - float(o) for x, o in zip(v, origin)] if coords == "model" else
               [float(x) for x in v])
        if not all(math.isfinite(x) for x in xyz):
            return [float(x) for x in v]
        return [round(x, 6) + 0.0 for x in xyz]

    docs = []
    for p in pipes:
        d = dict(p)
        for key in ("start", "end"):
            if key in d:
                d[key] = place(d[key])
        for key in ("starts", "ends"):  # a network's terminals
            if isinstance(d.get(key), list):
                d[key] = [place(v) for v in d[key]]
        docs.append(d)
    return docs


def _container(el):
    rels = getattr(el, "ContainedInStructure", None) or ()
    for r in rels:
        return r.RelatingStructure
    for r in getattr(el, "Decomposes", None) or ():  # a stair flight is part of a stair
        return _container(r.RelatingObject)
    return None
