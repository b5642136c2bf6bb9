"""Scenes and layouts as a 3D model (trimesh), rendered headless to PNG (pyrender on OSMesa) or saved as GLB."""

from __future__ import annotations

import os

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")  # before anything imports OpenGL

import ctypes.util  # noqa: E402
import io  # noqa: E402
import math  # noqa: E402
from dataclasses import dataclass  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Optional, Sequence  # noqa: E402

import numpy as np  # noqa: E402

from .errors import PipetoolError  # noqa: E402
from .fileio import write_atomic  # noqa: E402
from .layout import Layout  # noqa: E402
from .scene import Scene  # noqa: E402

VIEWS = ("iso", "top", "front", "side")

#: RGBA 0-255 per obstacle kind; beams by role.
KIND_COLOURS = {
    "column": (112, 122, 140, 255),
    "beam/main": (150, 104, 70, 255),
    "beam/secondary": (205, 160, 110, 255),
    "beam": (170, 125, 85, 255),
    "wall": (175, 175, 170, 255),
    "slab": (150, 150, 150, 255),
    "duct": (120, 180, 215, 255),
    "cable_tray": (205, 175, 95, 255),
    "pipe": (90, 90, 90, 255),
    "equipment": (110, 170, 110, 255),
    "opening": (150, 210, 225, 255),  # doors, windows and curtain walls: glass
    "other": (160, 150, 180, 255),
}
#: Pipe colours by system, for a picture of one layout (MEP drawing conventions: water blue, drainage brown,
#: gas yellow, fire protection red; heating orange, so that it is not taken for a sprinkler main).
SYSTEM_COLOURS = {
    "water": (30, 100, 230, 255),
    "drainage": (125, 78, 40, 255),
    "heating": (235, 115, 20, 255),
    "gas": (230, 190, 0, 255),
    "sprinkler": (210, 25, 35, 255),
    "cable": (140, 70, 190, 255),
    "other": (40, 150, 130, 255),
}
#: Pipe colours, one per overlaid layout (several layouts of one scene: a colour each, whatever the system).
PIPE_COLOURS = [(220, 40, 40, 255), (30, 100, 230, 255), (240, 160, 20, 255), (150, 50, 200, 255),
                (20, 170, 150, 255), (230, 90, 170, 255)]
OVERLAY_ALPHA = 120  # layouts after the first: a wider, translucent sleeve, so that coincident runs show both
TEE_COLOUR = (60, 60, 70, 255)
HANGER_COLOUR = (95, 95, 105, 255)
#: A hanger with no support, drawn where it should be.
UNHUNG_COLOUR = (230, 30, 30, 255)
#: The rods' radius as drawn, metres (thicker than an M10 rod, so that a storey's picture shows them).
ROD_DRAWN = 0.012
"""A network's tees, drawn as fittings (boxes) where a branch leaves."""
START_COLOUR = (30, 190, 60, 255)
END_COLOUR = (40, 40, 40, 255)
FLOOR_COLOUR = (215, 212, 205, 255)
WALL_COLOUR = (200, 210, 225, 40)


class RenderError(PipetoolError):
    pass


def _kind_key(o) -> str:
    """An obstacle's key in KIND_COLOURS and the legend: its kind, or kind/role where that has a colour."""
    with_role = f"{o.kind}/{o.extra.get('role')}"
    return with_role if with_role in KIND_COLOURS else o.kind


def _kind_colour(o) -> tuple[int, int, int, int]:
    return KIND_COLOURS.get(_kind_key(o), KIND_COLOURS["other"])


def _box(lo, hi, colour):
    import trimesh

    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    size = np.maximum(hi - lo, 1e-3)
    m = trimesh.creation.box(extents=size, transform=trimesh.transformations.translation_matrix((lo + hi) / 2))
    m.visual.face_colors = colour
    return m


#: Mesh detail: cylinder sides and elbow-sphere subdivisions, by default and with --simplify (fewer triangles
#: for a large storey's GLB or HTML view; `make bench-view` measures both).
DETAIL = {False: (16, 2), True: (8, 1)}


def _pipe_mesh(points: Sequence, radius: float, colour, simplify: bool = False):
    """Cylinders along a polyline with a sphere (the elbow fitting) at every bend."""
    import trimesh

    sections, subdivisions = DETAIL[simplify]
    parts = []
    pts = [np.asarray(p, float) for p in points]
    for a, b in zip(pts, pts[1:]):
        if np.linalg.norm(b - a) < 1e-9:
            continue
        parts.append(trimesh.creation.cylinder(radius=radius, segment=np.stack([a, b]), sections=sections))
    for p in pts[1:-1]:
        s = trimesh.creation.icosphere(subdivisions=subdivisions, radius=radius * 1.35)
        s.apply_translation(p)
        parts.append(s)
    m = trimesh.util.concatenate(parts)
    m.visual.face_colors = colour
    return m


#: A hanger's clamp as drawn: this long along the pipe, metres.
CLAMP = 0.05


def _clamp(h, lines, radius: float):
    """A hanger's clamp as drawn: a short sleeve along the pipe's run at the hanger."""
    from .hangers import run_axis

    at = np.asarray(h.at, dtype=np.float64)
    best = run_axis(lines, at)
    if best is None:
        return None
    return np.stack([at - best * CLAMP / 2, at + best * CLAMP / 2])


def _rod(h, radius: float):
    """A hanger's rod as drawn: from the pipe's outside to its support."""
    from .hangers import _AXES

    u = _AXES[h.axis]
    start = np.asarray(h.at, dtype=np.float64) + u * radius
    end = np.asarray(h.end, dtype=np.float64)
    if np.linalg.norm(end - start) < 1e-3:  # a pipe against its support: a stub of rod
        end = start + u * 1e-3
    return np.stack([start, end])


def _marker(p, radius, colour, subdivisions: int = 2):
    import trimesh

    m = trimesh.creation.icosphere(subdivisions=subdivisions, radius=radius)
    m.apply_translation(np.asarray(p, float))
    m.visual.face_colors = colour
    return m


@dataclass(frozen=True)
class Legend:
    label: str
    colour: tuple


def build_model(scene: Scene, layouts: Sequence[Layout] = (), labels: Optional[Sequence[str]] = None,
                walls: bool = True, by_system: Optional[bool] = None, simplify: bool = False):
    """A trimesh.Scene in metres: one named node per obstacle (obstacle_N_kind) and per routed pipe
    (pipe_LABEL_ID), the floor, translucent walls, and start/end markers; `simplify`, coarser pipes (DETAIL).
    Returns (scene, legend). The scene's metadata["nodes"] says what each node is (NodeInfo, by node name)."""
    import trimesh

    ts = trimesh.Scene()
    nodes: dict[str, dict] = {}
    add = _node_adder(ts, nodes)
    _add_room(add, scene.room, walls)
    _add_obstacles(add, scene.obstacles)
    labels = list(labels) if labels else [lay.method for lay in layouts]
    pipes = {p.id: p for p in scene.pipes}
    if by_system is None:  # one layout: a colour per system; several: a colour per layout
        by_system = len(layouts) == 1
    ts.metadata["by_system"] = by_system
    ts.metadata["layout_rgba"] = [None if by_system else list(PIPE_COLOURS[k % len(PIPE_COLOURS)])
                                  for k in range(len(layouts))]  # each layout's colour, where it has one
    tags: list = []  # for --labels: per pipe of the first layout, its id and its runs' midpoints, longest first
    drawn: set[str] = set()
    for k, (lay, label) in enumerate(zip(layouts, labels)):
        drawn |= _add_layout(add, lay, k, label, pipes, scene.cell, by_system, simplify, tags if k == 0 else None)
    legend = _legend(pipes, layouts, labels, by_system, drawn)
    ts.metadata["pipe_tags"] = tags
    # For the camera: sample points along the pipes, and the obstacle boxes that may hide them.
    ts.metadata["pipe_points"] = _pipe_points(layouts)
    ts.metadata["boxes"] = np.array([[o.min, o.max] for o in scene.obstacles], dtype=float).reshape(-1, 2, 3)
    _add_ports(add, scene.pipes, simplify)
    ts.metadata["nodes"] = nodes
    return ts, legend


def _node_adder(ts, nodes: dict):
    """build_model's `add(name, mesh, group, **info)`: the mesh as a node of `ts` named `name` (with a suffix
    where that is taken), and what it is (its group, colour and `info`) in `nodes` by that name."""

    def add(name: str, mesh, group: str, **info) -> None:
        if name in nodes:  # such as a port named like another pipe's: each node keeps a name of its own
            name = next(f"{name}~{i}" for i in range(2, len(nodes) + 3) if f"{name}~{i}" not in nodes)
        ts.add_geometry(mesh, node_name=name, geom_name=name)
        nodes[name] = {"group": group, "rgba": [int(v) for v in mesh.visual.face_colors[0]], **info}

    return add


def _add_room(add, room, walls: bool) -> None:
    """The floor, a thin slab under z=0, and with `walls` the room's four walls, just outside it."""
    X, Y, Z = room
    t = 0.02
    add("floor", _box((0, 0, -t), (X, Y, 0), FLOOR_COLOUR), "floor")
    if walls:  # thin and translucent, so that they do not hide the inside
        for name, lo, hi in (("wall_x0", (-t, 0, 0), (0, Y, Z)), ("wall_x1", (X, 0, 0), (X + t, Y, Z)),
                             ("wall_y0", (0, -t, 0), (X, 0, Z)), ("wall_y1", (0, Y, 0), (X, Y + t, Z))):
            add(name, _box(lo, hi, WALL_COLOUR), "room")


def _add_obstacles(add, obstacles) -> None:
    """A box per obstacle (obstacle_N_kind) in its kind's colour; its node keeps the obstacle's extra fields that
    glTF can hold (strings, integers, booleans, finite numbers)."""
    for n, o in enumerate(obstacles):
        add(f"obstacle_{n}_{o.kind}", _box(o.min, o.max, _kind_colour(o)), "obstacle", kind=_kind_key(o), index=n,
            extra={k: v for k, v in o.extra.items()
                   if isinstance(v, (str, int, bool)) or isinstance(v, float) and math.isfinite(v)})


#: The fittings' legend entries, in the legend's order, each shown where the model draws one.
FITTING_LEGEND = (("tee", TEE_COLOUR), ("hanger", HANGER_COLOUR), ("no support", UNHUNG_COLOUR))


def _legend(pipes: dict, layouts: Sequence[Layout], labels: list, by_system: bool, drawn: set[str]) -> list[Legend]:
    """The legend: the port markers where there are pipes; `by_system`, each system that the first layout routes,
    else each layout by its label in its colour; then the fittings `drawn`."""
    legend = [Legend("start", START_COLOUR), Legend("end", END_COLOUR)] if pipes else []
    if by_system:
        legend += _system_legend(pipes, layouts[0])
    else:
        legend += [Legend(label, PIPE_COLOURS[k % len(PIPE_COLOURS)])
                   for k, (_, label) in enumerate(zip(layouts, labels))]
    return legend + [Legend(name, colour) for name, colour in FITTING_LEGEND if name in drawn]


def _system_legend(pipes: dict, lay: Layout) -> list[Legend]:
    """Each system whose pipes `lay` routes, in its colour, in SYSTEM_COLOURS's order."""
    systems = {pipes[r.pipe].system for r in lay.routes if r.routed and r.pipe in pipes}
    return [Legend(s, SYSTEM_COLOURS[s]) for s in SYSTEM_COLOURS if s in systems]


def _add_layout(add, lay: Layout, k: int, label: str, pipes: dict, cell: float, by_system: bool, simplify: bool,
                tags: Optional[list]) -> set[str]:
    """The k-th layout's routed pipes (pipe_LABEL_ID), each with its hangers and tees: in the layout's colour, or
    `by_system` in each pipe's system's; a layout after the first wider and translucent, so that coincident runs
    show both. Appends each pipe's id and runs' midpoints to `tags` where given (the first layout's, for
    --labels). Returns the fittings drawn, by their FITTING_LEGEND labels."""
    import trimesh

    colour = PIPE_COLOURS[k % len(PIPE_COLOURS)]
    widen = 1.0 + 0.6 * k
    if k:
        colour = (*colour[:3], OVERLAY_ALPHA)
    drawn: set[str] = set()
    for r in lay.routes:
        lines = route_lines(r)
        if not r.routed or not lines:
            continue
        pipe = pipes.get(r.pipe)
        bare = 0.5 * (pipe.diameter if pipe else 0.1)
        radius = bare * widen
        system = pipe.system if pipe else "other"
        own = SYSTEM_COLOURS[system] if by_system else colour
        mesh = trimesh.util.concatenate([_pipe_mesh(pts, radius, own, simplify) for pts in lines])
        info = {"layout": k, "pipe": r.pipe, "system": system}
        add(f"pipe_{label}_{r.pipe}", mesh, "pipe", **info)
        drawn |= _add_hangers(add, r.hangers, f"{label}_{r.pipe}", lines, radius, bare, simplify, info)
        drawn |= _add_tees(add, tee_points(r, cell), f"{label}_{r.pipe}", radius, info)
        if tags is not None:
            tags.append((r.pipe, _run_midpoints(lines)))
    return drawn


def _add_hangers(add, hangers, name: str, lines, radius: float, bare: float, simplify: bool,
                 info: dict) -> set[str]:
    """A pipe's hangers (hangers_NAME, _hanger_mesh) and, apart, those with no support (unhung_NAME): a ball
    round the pipe where each should be. `radius` is the pipe's as drawn, `bare` its own. Returns the fittings
    drawn, by their FITTING_LEGEND labels."""
    import trimesh

    drawn = set()
    hung = [h for h in hangers if h.hung]
    if hung:
        add(f"hangers_{name}", _hanger_mesh(hung, lines, radius, bare, simplify), "hanger", **info)
        drawn.add("hanger")
    missing = [h for h in hangers if not h.hung]
    if missing:
        add(f"unhung_{name}", trimesh.util.concatenate(
            [_marker(h.at, 1.3 * radius, UNHUNG_COLOUR, 1) for h in missing]), "hanger", **info, missing=True)
        drawn.add("no support")
    return drawn


def _hanger_mesh(hung, lines, radius: float, bare: float, simplify: bool):
    """One mesh of a pipe's hung hangers: each a rod (ROD_DRAWN) from the bare pipe's outside to its support, and
    a clamp a little wider than the pipe as drawn."""
    import trimesh

    sections = DETAIL[simplify][0]
    rods = [_rod(h, bare) for h in hung]
    # Each hanger: its rod, and a clamp round the pipe (a pipe against a wall hangs by its clamp).
    clamps = [_clamp(h, lines, radius) for h in hung]
    mesh = trimesh.util.concatenate([trimesh.creation.cylinder(radius=ROD_DRAWN, segment=ab, sections=sections)
                                     for ab in rods] +
                                    [trimesh.creation.cylinder(radius=1.3 * radius, segment=ab, sections=sections)
                                     for ab in clamps if ab is not None])
    mesh.visual.face_colors = HANGER_COLOUR
    return mesh


def _add_tees(add, points, name: str, radius: float, info: dict) -> set[str]:
    """A network route's tees (tee_NAME_i), a box round the pipe as drawn at each of `points` (tee_points).
    Returns the fittings drawn, by their FITTING_LEGEND labels."""
    for i, at in enumerate(points):
        add(f"tee_{name}_{i}", _box(at - 1.6 * radius, at + 1.6 * radius, TEE_COLOUR), "tee", **info)
    return {"tee"} if points else set()


def _run_midpoints(lines) -> list:
    """The midpoints (metres) of a route's runs, longest first: where --labels may tag it."""
    runs = sorted(((np.asarray(a, float), np.asarray(b, float)) for pts in lines for a, b in zip(pts, pts[1:])),
                  key=lambda ab: -float(np.linalg.norm(ab[1] - ab[0])))
    return [(a + b) / 2 for a, b in runs]


def _pipe_points(layouts: Sequence[Layout]):
    """Six points along each run of every layout's routes, ends included, as an (n, 3) array (None where there
    are none): what iso_direction checks the obstacles against."""
    samples = []
    for lay in layouts:
        for r in lay.routes:
            for pts in route_lines(r):
                for a, b in zip(pts, pts[1:]):
                    samples += [np.add(a, np.subtract(b, a) * f) for f in np.linspace(0, 1, 6)]
    return np.array(samples).reshape(-1, 3) if samples else None


def _add_ports(add, pipes, simplify: bool) -> None:
    """A ball at each pipe's start and end (start_ID, end_ID): a network's at each terminal, its ends or (drainage)
    its starts, numbered (_i) where there are several."""
    for p in pipes:
        many = p.network
        starts = p.terminals if many and p.system == "drainage" else (p.start,)
        ends = p.terminals if many and p.system != "drainage" else (p.end,)
        for tag, pts, colour in (("start", starts, START_COLOUR), ("end", ends, END_COLOUR)):
            for i, pt in enumerate(pts):
                name = f"{tag}_{p.id}" + (f"_{i}" if len(pts) > 1 else "")
                add(name, _marker(pt, 0.12, colour, DETAIL[simplify][1]), "port", pipe=p.id, end=tag,
                    system=p.system)


def route_lines(r) -> list:
    """A route's polylines (metres): its points, or each branch's of a network."""
    if r.branches:
        return [b.points for b in r.branches if len(b.points) >= 2]
    return [r.points] if len(r.points) >= 2 else []


def tee_points(r, cell: float) -> list:
    """Centres (metres) of a network route's tee cells."""
    return [(np.asarray(b.cells[0], dtype=float) + 0.5) * cell for b in r.branches[1:]]


ISO_DIRECTIONS = [(sx, sy * 1.3, 0.5) for sx, sy in ((1, -1), (-1, -1), (1, 1), (-1, 1))]
#: From the room towards the eye (Z-up), for the other preset views; iso picks one of ISO_DIRECTIONS.
VIEW_DIRECTIONS = {"top": (0.0, -1e-3, 1.0), "front": (0.0, -1.0, 0.15), "side": (1.0, 0.0, 0.15)}


def _visible(eye: np.ndarray, points: np.ndarray, boxes: np.ndarray) -> int:
    """How many points the eye sees past the obstacle boxes (slab test of each sight line against each box)."""
    if len(points) == 0 or len(boxes) == 0:
        return len(points)
    d = points - eye                                   # (p, 3)
    lo, hi = boxes[:, 0], boxes[:, 1]                  # (b, 3)
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (lo[None] - eye) / d[:, None]             # (p, b, 3)
        t2 = (hi[None] - eye) / d[:, None]
    tmin = np.nanmax(np.minimum(t1, t2), axis=2)
    tmax = np.nanmin(np.maximum(t1, t2), axis=2)
    hit = (tmax >= np.maximum(tmin, 0.0)) & (tmin < 0.999)
    return int((~hit.any(axis=1)).sum())


def camera_pose(room, view: str, yfov: float, aspect: float, direction=None, margin: float = 0.03) -> np.ndarray:
    """A 4x4 camera-to-world pose looking at the room from `view`, framed to fill the image: the room's eight
    corners all fall inside it, within `margin` of the edges, and the nearest edges are touched."""
    X, Y, Z = room
    corners = np.array([[x, y, z] for x in (0, X) for y in (0, Y) for z in (0, Z)], dtype=float)
    if direction is None:
        direction = ISO_DIRECTIONS[0] if view == "iso" else VIEW_DIRECTIONS[view]
    d = np.asarray(direction, dtype=float) / np.linalg.norm(direction)
    forward = -d
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    true_up = np.cross(right, forward)
    ty = math.tan(yfov / 2) * (1 - margin)
    tx = ty * aspect
    centre = corners.mean(axis=0)
    rel = corners - centre
    x, y, depth = rel @ right, rel @ true_up, rel @ forward

    def window(dist):  # the shifts across the view that keep every corner in frame: (lo, hi) per axis
        wx, wy = (dist + depth) * tx, (dist + depth) * ty
        return ((x - wx).max(), (x + wx).min()), ((y - wy).max(), (y + wy).min())

    def fits(dist):
        (a, b), (c, e) = window(dist)
        return a <= b and c <= e

    near = float(-depth.min()) + 1e-6  # every corner in front of the eye
    far = near + 1.0
    while not fits(far):
        far = near + (far - near) * 2
    for _ in range(60):  # the nearest eye that sees every corner: bisection (the window only grows with it)
        mid = (near + far) / 2
        near, far = (near, mid) if fits(mid) else (mid, far)
    dist = far

    def centred(coord, t, lo, hi):  # the shift within [lo, hi] that centres the corners' image on this axis
        for _ in range(60):  # their image's max + min only falls as the shift grows: bisection
            s = (lo + hi) / 2
            ndc = (coord - s) / ((dist + depth) * t)
            lo, hi = (s, hi) if ndc.max() + ndc.min() > 0 else (lo, s)
        return (lo + hi) / 2

    (a, b), (c, e) = window(dist)
    target = centre + right * centred(x, tx, a, b) + true_up * centred(y, ty, c, e)
    eye = target - forward * dist
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = right, true_up, -forward, eye
    return pose


def project(pose: np.ndarray, points, yfov: float, size) -> np.ndarray:
    """Pixel coordinates (column, row) of world points seen by a camera at `pose` (pyrender's perspective)."""
    w, h = size
    p = np.asarray(points, dtype=float).reshape(-1, 3)
    cam = (np.linalg.inv(pose) @ np.c_[p, np.ones(len(p))].T)[:3]
    depth = -cam[2]
    t = math.tan(yfov / 2)
    u, v = cam[0] / depth / (t * w / h), cam[1] / depth / t
    return np.c_[(u + 1) / 2 * w, (1 - v) / 2 * h]


def _need_osmesa() -> None:
    if ctypes.util.find_library("OSMesa") is None:
        raise RenderError("render: the OSMesa library (headless OpenGL) is not installed; install it with "
                          "`sudo apt-get install libosmesa6` (make installs it for you)")


YFOV = math.radians(25)  # narrow: a far eye, so little perspective distortion once the room fills the frame


def choose_pose(model, room, view: str, size) -> np.ndarray:
    """The camera: for iso, the corner of the four that sees the most of the pipes past the obstacles."""
    w, h = size
    if view != "iso":
        return camera_pose(room, view, YFOV, w / h)
    return camera_pose(room, view, YFOV, w / h, iso_direction(model, room, w / h))


def iso_direction(model, room, aspect: float = 4 / 3) -> tuple:
    """Of the four iso corners (ISO_DIRECTIONS), the one whose eye sees the most of the pipes past the
    obstacles (the first where there are no pipes)."""
    if model.metadata.get("pipe_points") is None:
        return ISO_DIRECTIONS[0]
    pts, boxes = model.metadata["pipe_points"], model.metadata["boxes"]
    poses = [camera_pose(room, "iso", YFOV, aspect, dvec) for dvec in ISO_DIRECTIONS]
    return ISO_DIRECTIONS[int(np.argmax([_visible(p[:3, 3], pts, boxes) for p in poses]))]


def _font_px(size) -> int:
    return max(12, size[1] // 48)


def view_size(size, legend: Sequence[Legend], title: bool) -> tuple[int, int]:
    """The part of a picture of `size` that shows the model: what the title band above and the legend column
    on the left leave, so that neither covers the model."""
    from PIL import ImageFont

    w, h = size
    px = _font_px(size)
    font = ImageFont.load_default(size=px)
    left = int(max(font.getlength(i.label) for i in legend) + px * 4) if legend else 0
    top = int(px * 2) if title else 0
    return max(16, w - left), max(16, h - top)


def render_image(model, legend: Sequence[Legend], room, size=(1280, 960), view: str = "iso",
                 title: Optional[str] = None, pose: Optional[np.ndarray] = None, labels: bool = False,
                 room_for: Optional[Sequence[Legend]] = None):
    """Render with pyrender on OSMesa into the part of the picture that view_size leaves (for the legend
    `room_for`, default `legend`: panels that share a camera share it), framed to fill it; draw the title
    above, the legend on the left and, with `labels`, each pipe's id on its longest run whose tag overlaps no
    tag placed before (else its longest run). Returns a PIL image."""
    _need_osmesa()
    import pyrender
    from PIL import Image, ImageDraw, ImageFont

    inner = view_size(size, legend if room_for is None else room_for, bool(title))
    w, h = inner
    sc = pyrender.Scene(bg_color=(1.0, 1.0, 1.0, 1.0), ambient_light=(0.35, 0.35, 0.35))
    for name, geom in model.geometry.items():
        node = model.graph.geometry_nodes.get(name, [name])[0]
        tf = model.graph.get(node)[0]
        rgba = np.asarray(geom.visual.face_colors[0], dtype=float) / 255.0
        if rgba[3] < 1.0:
            # Translucent: colour from the material alone (vertex colours would multiply the alpha again).
            plain = geom.copy()
            plain.visual = type(geom.visual)()
            mat = pyrender.MetallicRoughnessMaterial(baseColorFactor=rgba, alphaMode="BLEND", doubleSided=True,
                                                     metallicFactor=0.0, roughnessFactor=0.9)
            mesh = pyrender.Mesh.from_trimesh(plain, material=mat, smooth=False)
        else:
            mesh = pyrender.Mesh.from_trimesh(geom, smooth=False)
        sc.add(mesh, pose=tf, name=name)
    pose = choose_pose(model, room, view, inner) if pose is None else pose
    sc.add(pyrender.PerspectiveCamera(yfov=YFOV, aspectRatio=w / h), pose=pose)
    sc.add(pyrender.DirectionalLight(color=np.ones(3), intensity=3.0), pose=pose)
    key = camera_pose(room, "side", YFOV, w / h)
    sc.add(pyrender.DirectionalLight(color=np.ones(3), intensity=1.5), pose=key)
    try:
        r = pyrender.OffscreenRenderer(w, h)
        colour, _ = r.render(sc, flags=pyrender.RenderFlags.SHADOWS_DIRECTIONAL)
        r.delete()
    except Exception as e:  # OpenGL failures come as many types; all mean the same thing here
        raise RenderError(f"render: OpenGL (OSMesa) failed: {type(e).__name__}: {e}") from None
    px = _font_px(size)
    font = ImageFont.load_default(size=px)
    view_img = Image.fromarray(colour).convert("RGBA")
    if labels:
        _draw_labels(view_img, model.metadata.get("pipe_tags") or [], pose, inner, font)
    img = Image.new("RGB", tuple(size), "white")
    img.paste(view_img.convert("RGB"), (size[0] - w, size[1] - h))
    draw = ImageDraw.Draw(img)
    if title:
        draw.text((px, px // 2), title, fill=(20, 20, 20), font=font)
    y = size[1] - h + px // 2
    for item in legend:
        draw.rectangle((px, y + px // 5, px * 2.6, y + px), fill=tuple(item.colour[:3]))
        draw.text((px * 3, y), item.label, fill=(20, 20, 20), font=font)
        y += int(px * 1.5)
    return img


def _draw_labels(img, tags, pose, size, font) -> None:
    """Each pipe's id on a white tag centred on the middle of its longest run whose tag overlaps no tag placed
    before (else of its longest run), kept whole inside the picture."""
    from PIL import Image, ImageDraw

    layer = Image.new("RGBA", img.size, (0, 0, 0, 0))
    draw = ImageDraw.Draw(layer)
    placed: list[tuple[float, float, float, float]] = []
    pad = 3
    for pipe_id, mids in tags:
        at = project(pose, mids, YFOV, size)
        tw, th = font.getlength(pipe_id) + 2 * pad, font.size + 2 * pad
        x = np.clip(at[:, 0] - tw / 2, 0, max(0, size[0] - tw))  # whole tags, inside the picture
        y = np.clip(at[:, 1] - th / 2, 0, max(0, size[1] - th))
        boxes = [(a, b, a + tw, b + th) for a, b in zip(x.tolist(), y.tolist())]
        free = [b for b in boxes if not any(b[0] < q[2] and q[0] < b[2] and b[1] < q[3] and q[1] < b[3]
                                            for q in placed)]
        box = (free or boxes)[0]
        placed.append(box)
        draw.rectangle(box, fill=(255, 255, 255, 215), outline=(60, 60, 60, 255))
        draw.text((box[0] + pad, box[1] + pad), pipe_id, fill=(10, 10, 10, 255), font=font)
    img.alpha_composite(layer)


def save_png(img, out: Path) -> None:
    buf = io.BytesIO()
    img.save(buf, format="PNG")
    write_atomic(out, buf.getvalue())


def render_png(model, legend: Sequence[Legend], room, out: Path, size=(1280, 960), view: str = "iso",
               title: Optional[str] = None, labels: bool = False) -> None:
    """Render (render_image) and write the PNG atomically."""
    save_png(render_image(model, legend, room, size, view, title, labels=labels), out)


#: glTF is Y-up; our scenes are Z-up (metres either way). A root node turns one into the other: -90 degrees
#: about x, so that (x, y, z) is shown at (x, z, -y).
Z_UP_TO_Y_UP = [-0.7071067811865476, 0.0, 0.0, 0.7071067811865476]
_ARRAY_BUFFER, _ELEMENT_ARRAY_BUFFER = 34962, 34963


_UINT16, _UINT32 = 5123, 5125


def _narrow_indices(doc: dict, data: bytes) -> bytes:
    """Write 32-bit index accessors that need no more as 16-bit (every mesh of under 65,535 vertices, which is
    nearly all of them): the index data is most of a model's bytes. Returns the new BIN data, the
    bufferViews laid out afresh (4-byte aligned) in their order."""
    views = doc.get("bufferViews", [])
    payload: dict[int, bytes] = {}
    for a in _wide_indices(doc):
        v = a["bufferView"]
        if v in payload:
            continue
        idx = np.frombuffer(data, dtype="<u4", count=a["count"],
                            offset=views[v].get("byteOffset", 0) + a.get("byteOffset", 0))
        if idx.size and int(idx.max()) < 65535:  # 65,535 itself is reserved (glTF 2.0: not the type's maximum)
            payload[v] = idx.astype("<u2").tobytes()
            a["componentType"] = _UINT16
            a.pop("byteOffset", None)
    return _pack_views(doc, data, payload)


def _wide_indices(doc: dict):
    """Each primitive's 32-bit index accessor that is alone in its bufferView, and that view unstrided: those that
    _narrow_indices may rewrite. Yielded one by one, after the one before is narrowed, so that an accessor that
    two primitives share comes once."""
    views = doc.get("bufferViews", [])
    shared: dict[int, int] = {}
    for a in doc.get("accessors", []):
        if "bufferView" in a:
            shared[a["bufferView"]] = shared.get(a["bufferView"], 0) + 1
    for mesh in doc.get("meshes", []):
        for prim in mesh.get("primitives", []):
            if "indices" not in prim:
                continue
            a = doc["accessors"][prim["indices"]]
            if (a["componentType"] == _UINT32 and "bufferView" in a and shared[a["bufferView"]] == 1
                    and "byteStride" not in views[a["bufferView"]]):
                yield a


def _pack_views(doc: dict, data: bytes, payload: dict[int, bytes]) -> bytes:
    """The BIN data anew: each bufferView's bytes from `data`, or its new `payload`, in the views' order, each
    4-byte aligned; the views' offsets and lengths, and the buffer's length, set to match."""
    out = bytearray()
    for i, v in enumerate(doc.get("bufferViews", [])):
        start = v.get("byteOffset", 0)
        chunk = payload.get(i, data[start:start + v["byteLength"]])
        out += b"\0" * (-len(out) % 4)
        v["byteOffset"], v["byteLength"] = len(out), len(chunk)
        out += chunk
    out += b"\0" * (-len(out) % 4)
    if doc.get("buffers"):
        doc["buffers"][0]["byteLength"] = len(out)
    return bytes(out)


def srgb_to_linear(v: float) -> float:
    """An sRGB channel (0-1) as the linear value glTF's baseColorFactor holds."""
    return v / 12.92 if v <= 0.04045 else ((v + 0.055) / 1.055) ** 2.4


def _material_name(info: dict) -> str:
    """What a node's material is called in the GLB: per system (or layout) for pipes, per kind for obstacles."""
    group = info.get("group", "other")
    if group == "pipe":
        return f"pipe {info['system']}" if info.get("layout_rgba") is None else f"pipe layout {info['layout'] + 1}"
    if group == "obstacle":
        return f"obstacle {info.get('kind', 'other')}"
    if group == "port":
        return f"port {info.get('end', '')}".strip()
    if group == "hanger":
        return "hanger without support" if info.get("missing") else "hanger"
    return {"room": "room wall"}.get(group, group)


def _node_info(info: Optional[dict], geom, layout_rgba: list) -> dict:
    """A copy of a node's NodeInfo (where build_model gave it none, group "other" in its mesh's colour), a pipe's
    with its layout's colour (None where pipes are coloured by system): what its material is named by."""
    info = dict(info or {"group": "other", "rgba": [int(v) for v in geom.visual.face_colors[0]]})
    if info.get("group") == "pipe":
        info["layout_rgba"] = layout_rgba[info.get("layout", 0)] if layout_rgba else None
    return info


def with_materials(model):
    """A copy of the model whose meshes carry glTF materials instead of colours: one per system (or overlaid
    layout) and obstacle kind, a linear base colour (the PNG's sRGB colour converted), metallic 0 and rough,
    blended where translucent (the room's walls, overlaid layouts). Any glTF viewer then shows what the PNG
    shows; COLOR_0, sRGB bytes that glTF defines as linear, is not written. Returns (scene, {material name:
    linear RGBA}), the exact factors (trimesh rounds them to 8 bits)."""
    import trimesh
    from trimesh.visual.material import PBRMaterial

    nodes = model.metadata.get("nodes", {})
    layout_rgba = model.metadata.get("layout_rgba") or []
    out = trimesh.Scene()
    out.metadata.update(model.metadata)
    mats: dict[tuple, PBRMaterial] = {}
    factors: dict[str, list[float]] = {}
    for name in model.graph.nodes_geometry:
        transform, geom_name = model.graph[name]
        geom = model.geometry[geom_name]
        info = _node_info(nodes.get(name), geom, layout_rgba)
        rgba = tuple(int(v) for v in info["rgba"])
        key = (_material_name(info), rgba)
        if key not in mats:
            label = key[0] if key[0] not in factors else f"{key[0]} {len(factors) + 1}"
            factor = [srgb_to_linear(c / 255) for c in rgba[:3]] + [rgba[3] / 255]
            blend = rgba[3] < 255
            mats[key] = PBRMaterial(name=label, baseColorFactor=factor, metallicFactor=0.0, roughnessFactor=0.8,
                                    alphaMode="BLEND" if blend else "OPAQUE", doubleSided=False)  # closed meshes
            factors[label] = factor
        mesh = geom.copy()
        mesh.visual = trimesh.visual.TextureVisuals(material=mats[key])
        out.add_geometry(mesh, node_name=name, geom_name=geom_name, transform=transform)
    return out, factors


def glb_bytes(model) -> bytes:
    """The model as GLB (trimesh's export of with_materials), made Y-up with a root node, with every vertex and
    index bufferView's `target` set, which glTF viewers and the Khronos validator expect, and with 16-bit
    indices wherever they suffice."""
    import json
    import struct

    model, factors = with_materials(model)
    data = model.export(file_type="glb")
    magic, version, _ = struct.unpack_from("<III", data, 0)
    n, kind = struct.unpack_from("<II", data, 12)
    doc = json.loads(data[20:20 + n])
    bin_len, bin_kind = struct.unpack_from("<II", data, 20 + n)
    if len(doc.get("buffers", [])) != 1:  # trimesh writes one buffer, the BIN chunk
        raise RenderError(f"render: the GLB exporter wrote {len(doc.get('buffers', []))} buffers, not one")
    payload = _narrow_indices(doc, data[28 + n:28 + n + bin_len])
    rest = struct.pack("<II", len(payload), bin_kind) + payload
    _set_targets(doc)
    for m in doc.get("materials", []):  # the exact linear factors, not trimesh's 8-bit ones
        if m.get("name") in factors:
            m.setdefault("pbrMetallicRoughness", {})["baseColorFactor"] = [round(v, 6) for v in factors[m["name"]]]
    scene = doc["scenes"][doc.get("scene", 0)]
    doc.setdefault("nodes", []).append({"name": "pipetool (Z-up to Y-up)", "rotation": Z_UP_TO_Y_UP,
                                        "children": scene.get("nodes", [])})
    scene["nodes"] = [len(doc["nodes"]) - 1]
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), kind) + text + rest
    return struct.pack("<III", magic, version, 12 + len(body)) + body


def _set_targets(doc: dict) -> None:
    """Set each bufferView's `target`: ARRAY_BUFFER where its accessors are vertex attributes,
    ELEMENT_ARRAY_BUFFER where they are indices."""
    uses: dict[int, set[int]] = {}
    for mesh in doc.get("meshes", []):
        for prim in mesh.get("primitives", []):
            for acc in prim.get("attributes", {}).values():
                uses.setdefault(acc, set()).add(_ARRAY_BUFFER)
            if "indices" in prim:
                uses.setdefault(prim["indices"], set()).add(_ELEMENT_ARRAY_BUFFER)
    targets: dict[int, set[int]] = {}
    for acc, kinds in uses.items():
        view = doc["accessors"][acc].get("bufferView")
        if view is not None:
            targets.setdefault(view, set()).update(kinds)
    for view, kinds in targets.items():
        if len(kinds) == 1:  # a view holding both kinds (trimesh never writes one) keeps no target
            doc["bufferViews"][view]["target"] = kinds.pop()


def save_glb(model, out: Path) -> None:
    write_atomic(out, glb_bytes(model))
