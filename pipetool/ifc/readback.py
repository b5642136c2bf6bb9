"""Reading back: what an exported file holds, read with ifcopenshell from the solids and placements alone, and
the joints that do not meet. The round-trip check `export` runs on every file it writes."""

from __future__ import annotations

import math
from typing import Optional

import numpy as np

from .model import open_model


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
    if item.is_a("IfcCsgSolid") or item.is_a("IfcTriangulatedFaceSet") or item.is_a("IfcFacetedBrep"):
        return origin, origin  # a ball where runs meet: both ends at its centre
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

    seg_classes = ("IfcFlowSegment",) if old else ("IfcPipeSegment", "IfcCableCarrierSegment")
    fit_classes = ("IfcFlowFitting",) if old else ("IfcPipeFitting", "IfcCableCarrierFitting")
    segs = [e for c in seg_classes for e in model.by_type(c) if ours(e, "pipetool segment")]
    fittings = [e for c in fit_classes for e in model.by_type(c)]
    bends = [e for e in fittings if ours(e, "pipetool bend")]
    tees = [e for e in fittings if ours(e, "pipetool tee")]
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
