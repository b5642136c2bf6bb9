"""Writing: the layout's routed pipes as IFC pipe segments and fittings, connected in order through placed
ports. Every piece carries pipetool's pipe id, system and nominal diameter, and the standard common psets
where the schema has them; pieces are grouped per system and contained in the storey. IFC2X3 has no
IfcPipeSegment, IfcPipeFitting or IfcDistributionSystem occurrences: there they are IfcFlowSegment and
IfcFlowFitting typed by IfcPipeSegmentType and IfcPipeFittingType, and IfcSystem."""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Optional

import numpy as np

from ..errors import InputError
from ..fileio import write_atomic
from ..scene import FREE, Scene
from .model import _ifcopenshell, open_model
from .pieces import BEND_RADIUS, MIN_BEND_RADIUS, Piece, pipe_pieces

_SYSTEM_TYPE = {"drainage": "DRAINAGE", "water": "DOMESTICCOLDWATER", "heating": "HEATING", "gas": "GAS",
                "sprinkler": "FIREPROTECTION", "cable": "ELECTRICAL", "other": "NOTDEFINED"}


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
    from .. import __version__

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
    ifcopenshell = _ifcopenshell()  # with ifcopenshell.util.unit
    if not (math.isfinite(bend_radius) and bend_radius >= MIN_BEND_RADIUS):
        raise InputError(str(out_path), f"bend radius: expected at least {MIN_BEND_RADIUS:g} pipe diameters "
                                        f"(a short-radius elbow), got {bend_radius:g}")
    model, storey, context, scale = _target(scene, out_path, into)
    out = ExportSummary(schema=model.schema)
    out.angle_unit_added = _state_angle_unit(model)
    angle_unit = float(ifcopenshell.util.unit.calculate_unit_scale(model, "PLANEANGLEUNIT")) or 1.0
    unit = 1.0 / scale
    origin = np.array((scene.ifc or {}).get("origin", (0.0, 0.0, 0.0)), dtype=np.float64)
    w = _Writer(model, storey, context, lambda p: (np.asarray(p) + origin) * unit, unit, angle_unit)
    pipes = {p.id: p for p in scene.pipes}
    by_system: dict[str, list] = {}
    for r in layout.routes:
        if r.routed and r.pipe in pipes:
            members = _pipe_elements(w, scene, r, pipes[r.pipe], bend_radius, out)
            if members:
                by_system.setdefault(pipes[r.pipe].system, []).extend(members)
                out.pipes += 1
    for system, members in sorted(by_system.items()):
        w.system(f"pipetool {system}", system, members)
    out.systems = len(by_system)
    w.finish()
    _write_model(model, out_path)
    return out


def _target(scene: Scene, out_path, into: Optional[str]):
    """(model, storey, body context, metres per model length unit) to write into: a new IFC4 model, or a copy of
    `into` with the storey the scene was imported from (by its GlobalId where the scene records it: names may
    repeat)."""
    import ifcopenshell.util.unit

    meta = scene.ifc or {}
    storey_name = meta.get("storey", "Storey")
    if into is None:
        model, storey, context = _new_model(storey_name)
        return model, storey, context, 1.0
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
    storeys = ([s for s in storeys if s.GlobalId == meta["storey_id"]] if meta.get("storey_id") else []) or \
        [s for s in storeys if storey_name in (s.Name, s.GlobalId)]
    if not storeys:
        raise InputError(into, f"--into: no storey named {storey_name!r}, which the scene was imported from")
    return model, storeys[0], _body_context(model), scale


def _state_angle_unit(model) -> bool:
    """Add radians as the plane-angle unit where the model states none; True if it was added. IFC's default is
    radians, which our angles are in; stated, so that no reader has to guess (without it, IfcOpenShell turns
    revolved solids the other way)."""
    import ifcopenshell.util.unit

    if ifcopenshell.util.unit.get_project_unit(model, "PLANEANGLEUNIT") is not None:
        return False
    radian = model.create_entity("IfcSIUnit", UnitType="PLANEANGLEUNIT", Name="RADIAN")
    project = (model.by_type("IfcProject") or [None])[0]
    if project is not None and project.UnitsInContext is not None:
        project.UnitsInContext.Units = tuple(project.UnitsInContext.Units) + (radian,)
    elif project is not None:  # no unit assignment at all: one with the angle unit alone
        project.UnitsInContext = model.create_entity("IfcUnitAssignment", Units=[radian])
    return True


def _pipe_elements(w: "_Writer", scene: Scene, r, pipe, bend_radius: float, out: ExportSummary) -> list:
    """One routed pipe's elements, connected port to port in flow order, with pipetool's pset on them and the
    pipe's size on their ports."""
    members: list = []
    ports_all: list = []
    if r.branches:
        _network_pieces(w, scene, r, pipe, bend_radius, members, ports_all, out)
    else:
        prev, counts = None, Counter()
        for p in pipe_pieces(r.points, pipe.diameter, bend_radius):
            counts[p.kind] += 1
            el, ports = w.piece(p, f"{pipe.id} {p.kind} {counts[p.kind]}", pipe.diameter, pipe.system)
            if prev is not None:
                w.connect(prev, ports)
            prev = ports
            members.append(el)
            ports_all.extend(ports)
            out.count(p)
    if not members:
        return members
    nominal = ("IfcPositiveLengthMeasure", pipe.diameter * w.unit)
    w.pset("Pipetool_Pipe", {"PipeId": ("IfcIdentifier", pipe.id), "System": ("IfcLabel", pipe.system),
                             "NominalDiameter": nominal}, members)
    if not w.old:  # IFC4 ports carry the pipe's size, as fittings' common psets have none
        w.pset("Pset_DistributionPortTypePipe", {"NominalDiameter": nominal}, ports_all)
    return members


def _network_pieces(w: _Writer, scene: Scene, r, pipe, bend_radius: float, members: list, ports_all: list,
                    out: ExportSummary) -> None:
    """A network's pieces: each key path of its tree (network.key_paths) as segments and elbows in flow order,
    a junction fitting at each tee, ports connected along the flow (a drainage network's towards its
    outlet, its tree's root)."""
    from ..grid import Port, pipe_ports, route_polyline
    from ..network import key_paths, tee_cells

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
