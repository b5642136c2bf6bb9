"""`pipetool clash LAYOUT --ifc MODEL`: every piece `export` would write for a layout (segments, elbows, tight
corners, tees and hanger rods, as round solids about their centrelines) against every element of the model
(IfcElement with a body: the imported obstacles and everything import left out, such as furniture, ceilings and
proxies; not openings, spaces or pipetool's own pieces), with the elements' exact tessellated geometry.

A piece clashes with an element where it reaches into it by more than the tolerance: at some point of the
piece's centreline, its radius plus the point's signed distance to the element's surface (positive inside,
by the mesh's winding number) exceeds the tolerance. The centreline is sampled at most STEP apart and at most
half the piece's radius (a rod's ROD_STEP), so a piece right through an element reaches at least three quarters
of its radius in at a sample, and a depth is found to within half a step. Each (piece, element) pair is one clash, at
its deepest point, and a BCF topic (`write_bcf`) with a viewpoint at that point and the two GlobalIds: the
element's, and the one `export` gives the piece (pieces.element_guid).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Optional, Sequence

import numpy as np

from ..errors import InputError
from .pieces import BEND_RADIUS, element_guid, named_pieces

#: Metres: a piece may reach this far into an element before it counts as a clash (`--tolerance`).
DEFAULT_TOLERANCE = 0.005
#: Metres: the most between two sample points of a piece's centreline.
STEP = 0.02
#: Metres between a hanger rod's samples: a rod (hangers.ROD_RADIUS, 5 mm) right through a plate 2 mm thick then
#: reaches in at least 5 mm at a sample.
ROD_STEP = 0.002
#: IFC classes that are not physical elements a pipe can clash with.
SKIP = ("IfcOpeningElement", "IfcVirtualElement", "IfcFeatureElement", "IfcSpatialZone")


@dataclass(frozen=True)
class Clash:
    pipe: str
    piece: str
    """The piece's Name in the exported IFC ("dra1 segment 3", "wat2 hanger 4")."""
    piece_guid: str
    element_guid: str
    element_class: str
    element_name: str
    depth: float
    """Metres the piece reaches into the element, at its deepest."""
    at: tuple[float, float, float]
    """The deepest point of the piece's centreline, model coordinates in metres (as BCF's viewpoints)."""

    def as_dict(self) -> dict:
        return {"pipe": self.pipe, "piece": self.piece, "piece_guid": self.piece_guid,
                "element_guid": self.element_guid, "element_class": self.element_class,
                "element_name": self.element_name, "depth_m": round(self.depth, 6),
                "at_m": [round(v, 4) for v in self.at]}


@dataclass(frozen=True)
class _Sampled:
    pipe: str
    name: str
    guid: str
    points: np.ndarray
    """(k, 3) centreline samples, scene metres."""
    radius: float


def _line(a: np.ndarray, b: np.ndarray, step: float) -> np.ndarray:
    n = max(1, math.ceil(float(np.linalg.norm(b - a)) / step))
    return a + np.outer(np.linspace(0.0, 1.0, n + 1), b - a)


def _piece_points(p, radius: float, step: float, first: bool = False, last: bool = False) -> np.ndarray:
    """The samples of a piece's centreline; a segment that ends its polyline (`first`, `last`) ends flat, as the
    exported extrusion does, so its samples stop its radius short of that end (a pipe ending on a wall's face
    reaches 0 mm into it, not its radius)."""
    if p.kind == "segment":
        a = min(radius, p.length / 2) if first else 0.0
        b = p.length - (min(radius, p.length / 2) if last else 0.0)
        return _line(p.at + p.axis * a, p.at + p.axis * b, step)
    if p.kind == "bend" and p.radius:  # an elbow: its centreline arc about the centre `radius` toward `toward`
        centre = p.at + p.toward * p.radius
        n = max(1, math.ceil(p.radius * p.angle / step))
        t = np.linspace(0.0, p.angle, n + 1)[:, None]
        return centre - p.toward * p.radius * np.cos(t) + p.axis * p.radius * np.sin(t)
    return np.asarray(p.at, dtype=np.float64).reshape(1, 3)  # a tight corner or a tee: a ball there


def layout_pieces(scene, layout, bend_radius: float = BEND_RADIUS, step: float = STEP) -> list[_Sampled]:
    """Every routed pipe's pieces and hung hangers' rods, named and identified as `export` writes them."""
    from ..hangers import _AXES, ROD_RADIUS

    pipes = {p.id: p for p in scene.pipes}
    out = []
    for r in layout.routes:
        if not r.routed or r.pipe not in pipes:
            continue
        pipe = pipes[r.pipe]
        radius = pipe.diameter / 2
        h = min(step, max(radius / 2, 1e-3))
        for name, p, first, last in named_pieces(scene, r, pipe, bend_radius):
            out.append(_Sampled(r.pipe, name, element_guid(scene, r, name),
                                _piece_points(p, radius, h, first, last), radius))
        for k, hg in enumerate((hg for hg in r.hangers if hg.hung), 1):
            name = f"{r.pipe} hanger {k}"
            u = _AXES[hg.axis]
            start = np.asarray(hg.at, dtype=np.float64) + u * radius
            # its flat end on the support: the samples stop the rod's radius short of it
            end = start + u * max(0.0, float(hg.rod) - ROD_RADIUS)
            out.append(_Sampled(r.pipe, name, element_guid(scene, r, name), _line(start, end, min(step, ROD_STEP)),
                                ROD_RADIUS))
    return out


def _point_triangle_distance(p: np.ndarray, tri: np.ndarray) -> np.ndarray:
    """(P, T): each point's distance to each triangle."""
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    n = np.cross(b - a, c - a)
    area2 = np.linalg.norm(n, axis=1)
    ok = area2 > 1e-15
    nh = np.where(ok[:, None], n / np.where(ok, area2, 1.0)[:, None], 0.0)
    ap = p[:, None, :] - a[None]
    dist_plane = np.einsum("ptk,tk->pt", ap, nh)
    proj = p[:, None, :] - dist_plane[..., None] * nh[None]
    inside = ok[None]
    for u, v in ((a, b), (b, c), (c, a)):
        inside = inside & (np.einsum("ptk,tk->pt", np.cross(v - u, proj - u[None]), nh) >= -1e-12)
    best = np.where(inside, np.abs(dist_plane), np.inf)
    for u, v in ((a, b), (b, c), (c, a)):
        e = v - u
        ee = np.einsum("tk,tk->t", e, e)
        t = np.clip(np.einsum("ptk,tk->pt", p[:, None, :] - u[None], e) / np.where(ee > 0, ee, 1.0), 0.0, 1.0)
        q = u[None] + t[..., None] * e[None]
        best = np.minimum(best, np.linalg.norm(p[:, None, :] - q, axis=2))
    return best


def _winding(p: np.ndarray, tri: np.ndarray) -> np.ndarray:
    """(P,): the mesh's generalized winding number at each point (1 inside a closed mesh, 0 outside)."""
    a = tri[None, :, 0] - p[:, None]
    b = tri[None, :, 1] - p[:, None]
    c = tri[None, :, 2] - p[:, None]
    la, lb, lc = (np.linalg.norm(v, axis=2) for v in (a, b, c))
    num = np.einsum("ptk,ptk->pt", a, np.cross(b, c))
    den = (la * lb * lc + np.einsum("ptk,ptk->pt", a, b) * lc + np.einsum("ptk,ptk->pt", a, c) * lb
           + np.einsum("ptk,ptk->pt", b, c) * la)
    return np.abs((2 * np.arctan2(num, den)).sum(axis=1) / (4 * math.pi))


def signed_distance(p: np.ndarray, tri: np.ndarray, chunk: int = 400_000) -> np.ndarray:
    """(P,): each point's distance to the triangles' surface, positive inside the mesh."""
    out = np.empty(len(p))
    rows = max(1, chunk // max(1, len(tri)))
    for i in range(0, len(p), rows):
        q = p[i:i + rows]
        d = _point_triangle_distance(q, tri).min(axis=1)
        out[i:i + rows] = np.where(_winding(q, tri) > 0.5, d, -d)
    return out


def _elements(model, own: set[str]):
    """The model's physical elements with a body, but pipetool's own pieces (by GlobalId)."""
    out = []
    for el in model.by_type("IfcElement"):
        if any(el.is_a(c) for c in SKIP) or el.GlobalId in own or not getattr(el, "Representation", None):
            continue
        out.append(el)
    return out


def find_clashes(scene, layout, model_path: str, tolerance: float = DEFAULT_TOLERANCE,
                 bend_radius: float = BEND_RADIUS, progress: Optional[Callable[[int, int], None]] = None,
                 ) -> tuple[list[Clash], int, int]:
    """(clashes, pieces tested, elements triangulated): every piece of the layout against every element of the
    model whose box comes near one, ordered by pipe, piece and element."""
    import ifcopenshell.geom

    from .model import open_model

    if scene.ifc is None:
        raise InputError(layout.scene, "ifc: missing: the layout's scene was not imported from an IFC model, so "
                                       "its coordinates cannot be placed in one (import it with `pipetool import`)")
    model = open_model(model_path)
    storey_id = scene.ifc.get("storey_id")
    if storey_id and not any(st.GlobalId == storey_id for st in model.by_type("IfcBuildingStorey")):
        raise InputError(model_path, f"has no storey {storey_id} ({scene.ifc.get('storey')}), which the layout's "
                                     f"scene was imported from: give --ifc the model it came from")
    origin = np.asarray(scene.ifc["origin"], dtype=np.float64)
    sampled = layout_pieces(scene, layout, bend_radius)
    own = {s.guid for s in sampled}
    elements = _elements(model, own)
    if not sampled or not elements:
        return [], len(sampled), len(elements)
    pts = np.concatenate([s.points for s in sampled])
    owner = np.concatenate([np.full(len(s.points), k) for k, s in enumerate(sampled)])
    radius = np.array([s.radius for s in sampled])[owner]
    reach = float(radius.max())
    lo_all, hi_all = pts.min(axis=0) - reach, pts.max(axis=0) + reach
    settings = ifcopenshell.geom.settings()
    settings.set("use-world-coords", True)
    it = ifcopenshell.geom.iterator(settings, model, 1, include=elements)
    found: dict[tuple[int, str], tuple[float, np.ndarray, object]] = {}
    done = 0
    if not it.initialize():
        raise InputError(model_path, f"ifcopenshell triangulated none of its {len(elements)} element(s) with a body")
    while True:
        shape = it.get()
        done += 1
        if progress:
            progress(done, len(elements))
        verts = np.asarray(shape.geometry.verts, dtype=np.float64).reshape(-1, 3) - origin
        faces = np.asarray(shape.geometry.faces, dtype=np.int64).reshape(-1, 3)
        if len(faces):
            lo, hi = verts.min(axis=0), verts.max(axis=0)
            if (lo <= hi_all).all() and (hi >= lo_all).all():
                near = np.flatnonzero(((pts >= lo - radius[:, None]) & (pts <= hi + radius[:, None])).all(axis=1))
                if len(near):
                    depth = radius[near] + signed_distance(pts[near], verts[faces])
                    hit = depth > tolerance
                    el = model.by_id(shape.id)
                    for j in np.flatnonzero(hit):
                        i = near[j]
                        key = (int(owner[i]), el.GlobalId)
                        if key not in found or depth[j] > found[key][0]:
                            found[key] = (float(depth[j]), pts[i], el)
        if not it.next():
            break
    clashes = []
    for (k, gid), (d, at, el) in sorted(found.items(), key=lambda kv: (kv[0][0], kv[0][1])):
        s = sampled[k]
        clashes.append(Clash(s.pipe, s.name, s.guid, gid, el.is_a(), str(el.Name or ""), d,
                             tuple(round(float(v), 6) for v in at + origin)))
    return clashes, len(sampled), done


def _xml(tag: str, text: Optional[str] = None, children: Sequence = (), **attrs) -> object:
    from xml.etree.ElementTree import Element

    e = Element(tag, {k: str(v) for k, v in attrs.items()})
    if text is not None:
        e.text = text
    e.extend(children)
    return e


def _vector(tag: str, v) -> object:
    return _xml(tag, children=[_xml(a, f"{float(x):.6f}") for a, x in zip("XYZ", v)])


def _uuid(*parts: str) -> str:
    import hashlib
    import uuid

    return str(uuid.UUID(bytes=hashlib.sha256("\0".join(parts).encode()).digest()[:16]))


def write_bcf(clashes: Sequence[Clash], path, model_name: str, when: str) -> None:
    """A BCF 2.1 file (bcfzip) of the clashes, written atomically: one topic per clash, titled by the pipe's
    piece and the element, with a perspective viewpoint looking at its deepest point from 3 m away and the two
    elements selected (the piece by the GlobalId export gives it, the element by its own); topics' GUIDs are
    derived from those two, so a rerun gives the same topics."""
    import io
    import zipfile
    from xml.etree.ElementTree import tostring

    from ..fileio import write_atomic

    def doc(root) -> bytes:
        return b'<?xml version="1.0" encoding="UTF-8"?>\n' + tostring(root, encoding="utf-8")

    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("bcf.version", doc(_xml("Version", VersionId="2.1", children=[_xml("DetailedVersion", "2.1")])))
        z.writestr("project.bcfp", doc(_xml("ProjectExtension", children=[
            _xml("Project", ProjectId=_uuid("pipetool", model_name), children=[_xml("Name", f"pipetool clashes: "
                                                                                           f"{model_name}")]),
            _xml("ExtensionSchema", "")])))
        for c in clashes:
            topic = _uuid(c.piece_guid, c.element_guid)
            view = _uuid(topic, "viewpoint")
            at = np.asarray(c.at)
            eye = at + np.array([-2.0, -2.0, 1.0])
            look = (at - eye) / np.linalg.norm(at - eye)
            up = np.array([0.0, 0.0, 1.0]) - look * look[2]
            up /= np.linalg.norm(up)
            title = f"{c.piece} in {c.element_class} {c.element_name}".strip()
            markup = _xml("Markup", children=[
                _xml("Header", children=[_xml("File", isExternal="true", children=[
                    _xml("Filename", model_name), _xml("Date", when)])]),
                _xml("Topic", Guid=topic, TopicType="Clash", TopicStatus="Open", children=[
                    _xml("Title", title[:255]), _xml("CreationDate", when), _xml("CreationAuthor", "pipetool"),
                    _xml("Description", f"pipetool clash: {c.piece} (pipe {c.pipe}, GlobalId {c.piece_guid}) "
                                        f"reaches {c.depth * 1000:.0f} mm into {c.element_class} "
                                        f"{c.element_name!r} (GlobalId {c.element_guid}) at "
                                        f"({at[0]:.3f}, {at[1]:.3f}, {at[2]:.3f}) m")]),
                _xml("Viewpoints", Guid=view, children=[_xml("Viewpoint", "viewpoint.bcfv")])])
            vis = _xml("VisualizationInfo", Guid=view, children=[
                _xml("Components", children=[
                    _xml("Selection", children=[_xml("Component", IfcGuid=c.element_guid),
                                                _xml("Component", IfcGuid=c.piece_guid)]),
                    _xml("Visibility", DefaultVisibility="true")]),
                _xml("PerspectiveCamera", children=[_vector("CameraViewPoint", eye), _vector("CameraDirection", look),
                                                    _vector("CameraUpVector", up), _xml("FieldOfView", "60")])])
            z.writestr(f"{topic}/markup.bcf", doc(markup))
            z.writestr(f"{topic}/viewpoint.bcfv", doc(vis))
    write_atomic(path, buf.getvalue())
