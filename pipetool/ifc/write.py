"""Writing: the layout's routed pipes as IFC pipe segments and fittings, connected in order through placed
ports. Every piece carries pipetool's pipe id, system and nominal diameter, and the standard common psets
where the schema has them; pieces are grouped per system and contained in the storey. IFC2X3 has no
IfcPipeSegment, IfcPipeFitting or IfcDistributionSystem occurrences: there they are IfcFlowSegment and
IfcFlowFitting typed by IfcPipeSegmentType and IfcPipeFittingType, and IfcSystem."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Optional

import numpy as np

from ..errors import InputError
from ..fileio import write_atomic
from ..scene import MATERIALS, Scene
from .model import _ifcopenshell, open_model
from .pieces import BEND_RADIUS, MIN_BEND_RADIUS, Piece, element_guid, named_paths, named_tees

_SYSTEM_TYPE = {"drainage": "DRAINAGE", "water": "DOMESTICCOLDWATER", "heating": "HEATING", "gas": "GAS",
                "sprinkler": "FIREPROTECTION", "cable": "ELECTRICAL", "other": "USERDEFINED"}
#: The material each system's pipes are written in (IfcMaterial, one per system, in its surface style): what
#: such pipes are commonly made of. A scene does not choose it yet.


@dataclass
class ExportSummary:
    segments: int = 0
    bends: int = 0  # swept elbows
    tight: int = 0  # tight corners: bends whose runs are too short for an elbow of MIN_BEND_RADIUS
    tees: int = 0  # networks' junction fittings
    hangers: int = 0  # hung hangers (IfcDiscreteAccessory)
    length_m: float = 0.0  # the routes' length: the segments plus each elbow's legs
    systems: int = 0
    pipes: int = 0
    schema: str = ""
    angle_unit_added: bool = False  # the --into model had no plane-angle unit; the copy states radians
    back: Optional[dict] = None  # the written file read back (readback.read_back)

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
                 angle_unit: float, source: str = "<model>"):
        import ifcopenshell.guid

        self.f, self.storey, self.context, self.to_model = model, storey, context, to_model
        self.unit = unit  # model length units per metre
        self.angle_unit = angle_unit  # radians per model plane-angle unit
        self.guid = ifcopenshell.guid.new
        self.taken: Optional[set] = None  # the model's GlobalIds, read when first needed
        self.source = source
        self.old = model.schema == "IFC2X3"
        # pipetool's own elements are owned by pipetool (an IfcApplication, added now), whatever owns the rest
        # of a model given to --into.
        self.oh = _owner_history(model)
        self.types: dict[tuple, object] = {}
        self.typed: dict[tuple, list] = {}
        self.bend_psets: dict[tuple[float, float], tuple[object, list]] = {}
        self.products: list = []
        self.styles: dict[str, object] = {}  # system -> IfcSurfaceStyle
        self.materials: dict[str, tuple[object, list]] = {}  # system -> (IfcMaterial, its elements)
        # Placements relative to the storey's, where it has one (BIM tools move a storey's contents with it).
        self.base = storey.ObjectPlacement
        self.base_m = _placement_matrix(self.base) if self.base is not None else np.eye(4)

    def _root(self, cls: str, guid: Optional[str] = None, **kw):
        if guid is not None:  # a piece's or hanger's own (pieces.element_guid): never one the model has
            if self.taken is None:
                self.taken = {e.GlobalId for e in self.f.by_type("IfcRoot")}
            if guid in self.taken:
                raise InputError(self.source, f"GlobalId {guid} ({kw.get('Name')}) is in the model already: "
                                              f"these pipes were exported into it before; export into the model "
                                              f"without them")
            self.taken.add(guid)
        return self.f.create_entity(cls, GlobalId=guid or self.guid(), OwnerHistory=self.oh, **kw)

    def _axes(self, at, axis, ref=None):
        f = self.f
        ref = _ref_for(axis) if ref is None else ref
        return f.createIfcAxis2Placement3D(f.createIfcCartesianPoint(_point(at)), f.createIfcDirection(_point(axis)),
                                           f.createIfcDirection(_point(ref)))

    def placement(self, at_model, axis, ref=None):
        """An IfcLocalPlacement at a model point, its z along `axis` (world directions), relative to the
        storey's placement."""
        rot, origin = self.base_m[:3, :3], self.base_m[:3, 3]
        ref = _ref_for(axis) if ref is None else ref
        local = rot.T @ (np.asarray(at_model, dtype=np.float64) - origin)
        return self.f.createIfcLocalPlacement(self.base, self._axes(local, rot.T @ axis, rot.T @ ref))

    def ball(self, r: float):
        """(item, representation type): a closed ball of radius r about the piece's origin, where runs meet (a
        tight corner, a tee), as triangles: IFC4's IfcTriangulatedFaceSet, IFC2X3's IfcFacetedBrep. Viewers
        such as web-ifc mesh these, not an IfcCsgSolid's sphere."""
        f = self.f
        verts, faces = _ball_mesh(r)
        if not self.old:
            pts = f.create_entity("IfcCartesianPointList3D", CoordList=[_point(v) for v in verts])
            return f.create_entity("IfcTriangulatedFaceSet", Coordinates=pts, Closed=True,
                                   CoordIndex=[[int(i) + 1 for i in t] for t in faces]), "Tessellation"
        points = [f.createIfcCartesianPoint(_point(v)) for v in verts]
        shell = f.createIfcClosedShell([f.createIfcFace([f.createIfcFaceOuterBound(
            f.createIfcPolyLoop([points[i] for i in t]), True)]) for t in faces])
        return f.createIfcFacetedBrep(shell), "Brep"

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

    def _type(self, kind: str, diameter: float, cable: bool = False):
        key = (kind, round(diameter, 9), cable)
        if key not in self.types:
            size = f"{diameter * 1000:g} mm"
            nominal = {"NominalDiameter": ("IfcPositiveLengthMeasure", diameter * self.unit)}
            if cable:  # a cable's route: conduit, its bends and tees (no standard pset has its diameter)
                cls = "IfcCableCarrierSegmentType" if kind == "segment" else "IfcCableCarrierFittingType"
                t = self._root(cls, Name=f"pipetool {kind} {size} conduit", PredefinedType=_CONDUIT[kind])
            elif kind == "segment":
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

    def piece(self, p: Piece, name: str, diameter: float, system: str, guid: Optional[str] = None):
        """The element for one piece, typed by its kind and diameter, with a port at each end (placed there);
        `guid`, its GlobalId (pieces.element_guid)."""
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
            solid, rep_type = self.ball(r)
            ref = None
        shape = f.createIfcProductDefinitionShape(None, None, [
            f.createIfcShapeRepresentation(self.context, "Body", rep_type, [solid])])
        place = self.placement(self.to_model(p.at), p.axis, ref)
        el = self._element(p.kind, name, place, shape, system, guid)
        self.typed.setdefault(self._type(p.kind, diameter, system == "cable"), []).append(el)
        self._dress(el, solid, system)
        self._quantities(el, p, diameter, system)
        if system == "drainage" and p.kind == "segment":
            self._fall(el, p, diameter)
        ports = self._ports(el, place, name, system, (("SINK", np.zeros(3)), ("SOURCE", end)))
        if not self.old and system != "cable":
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
            kw = {} if self.old else {"PredefinedType": "CABLECARRIER" if system == "cable" else "PIPE",
                                      "SystemType": _SYSTEM_TYPE.get(system, "USERDEFINED")}
            label = flow.lower() if len(flows) == 2 else f"{flow.lower()} {len(ports) + 1}"
            port = self._root("IfcDistributionPort", Name=f"{name} {label}", FlowDirection=flow,
                              ObjectPlacement=port_place, **kw)
            if self.old:
                self._root("IfcRelConnectsPortToElement", RelatingPort=port, RelatedElement=el)
            ports.append(port)
        if not self.old:
            self._root("IfcRelNests", RelatingObject=el, RelatedObjects=ports)
        return ports

    def tee(self, at, name: str, diameter: float, system: str, sinks: int, guid: Optional[str] = None):
        """A network's tee: a junction fitting (a sphere of the pipe's size at the tee's centre, where the
        runs meet), with three ports there: `sinks` of them flowing in, the others out."""
        f = self.f
        solid, rep_type = self.ball(diameter / 2 * self.unit)
        shape = f.createIfcProductDefinitionShape(None, None, [
            f.createIfcShapeRepresentation(self.context, "Body", rep_type, [solid])])
        place = self.placement(self.to_model(at), np.array([0.0, 0.0, 1.0]))
        el = self._element("tee", name, place, shape, system, guid)
        self.typed.setdefault(self._type("tee", diameter, system == "cable"), []).append(el)
        self._dress(el, solid, system)
        flows = [("SINK", np.zeros(3))] * sinks + [("SOURCE", np.zeros(3))] * (3 - sinks)
        ports = self._ports(el, place, name, system, flows)
        self.products.append(el)
        return el, ports

    def link(self, source, sink) -> None:
        """Connect one element's outflowing port to the next one's inflowing port."""
        self._root("IfcRelConnectsPorts", RelatingPort=source, RelatedPort=sink)

    def connect(self, a_ports, b_ports) -> None:
        self._root("IfcRelConnectsPorts", RelatingPort=a_ports[1], RelatedPort=b_ports[0])

    def hanger(self, h, name: str, pipe, guid: Optional[str] = None) -> None:
        """One hung hanger: IfcDiscreteAccessory (USERDEFINED, ObjectType "PIPEHANGER" in IFC4, whose predefined
        types are anchor plates, brackets and shoes; ObjectType alone in IFC2X3, which has no predefined type for
        it), a rod from the pipe's outside to its support, with pipetool's hanger pset and its rod's length as
        a quantity."""
        from ..hangers import ROD_RADIUS, _AXES

        f, u = self.f, self.unit
        axis = _AXES[h.axis]
        start = np.asarray(h.at, dtype=np.float64) + axis * (pipe.diameter / 2)
        solid = f.createIfcExtrudedAreaSolid(self._circle(ROD_RADIUS * u), self._origin3d(),
                                             f.createIfcDirection([0.0, 0.0, 1.0]), max(h.rod, 1e-6) * u)
        self._styled(solid, "hanger")
        shape = f.createIfcProductDefinitionShape(None, None, [
            f.createIfcShapeRepresentation(self.context, "Body", "SweptSolid", [solid])])
        kw = {} if self.old else {"PredefinedType": "USERDEFINED"}
        el = self._root("IfcDiscreteAccessory", guid, Name=name, ObjectType="PIPEHANGER",
                        ObjectPlacement=self.placement(self.to_model(start), axis), Representation=shape, **kw)
        self.pset("Pipetool_Hanger", {"PipeId": ("IfcIdentifier", pipe.id),
                                      "Support": ("IfcLabel", h.support),
                                      "SupportElement": ("IfcIdentifier", h.element),
                                      "RodLength": ("IfcPositiveLengthMeasure", max(h.rod, 1e-6) * u)}, [el])
        q = self._root("IfcElementQuantity", Name="Qto_PipetoolHanger", Quantities=[
            f.create_entity("IfcQuantityLength", Name="RodLength", LengthValue=max(h.rod, 1e-6) * u)])
        self._root("IfcRelDefinesByProperties", RelatedObjects=[el], RelatingPropertyDefinition=q)
        self.products.append(el)

    def _element(self, kind: str, name: str, place, shape, system: str, guid: Optional[str] = None):
        """The occurrence of a piece: IFC4's pipe or cable carrier segment or fitting, IFC2X3's flow segment or
        fitting (typed by the pipe or cable carrier type)."""
        seg = kind == "segment"
        if self.old:
            return self._root("IfcFlowSegment" if seg else "IfcFlowFitting", guid, Name=name, ObjectPlacement=place,
                              Representation=shape)
        if system == "cable":
            return self._root("IfcCableCarrierSegment" if seg else "IfcCableCarrierFitting", guid, Name=name,
                              ObjectPlacement=place, Representation=shape, PredefinedType=_CONDUIT[kind])
        return self._root("IfcPipeSegment" if seg else "IfcPipeFitting", guid, Name=name, ObjectPlacement=place,
                          Representation=shape, PredefinedType=_PIPE[kind])

    def _style(self, system: str):
        """The system's surface style: the render's colour for it, opaque."""
        if system not in self.styles:
            from ..render import SYSTEM_COLOURS

            f = self.f
            r, g, b, _ = SYSTEM_COLOURS.get(system, SYSTEM_COLOURS["other"])
            colour = f.create_entity("IfcColourRgb", Name=None, Red=r / 255, Green=g / 255, Blue=b / 255)
            shading = f.create_entity("IfcSurfaceStyleRendering", SurfaceColour=colour, Transparency=0.0,
                                      ReflectanceMethod="NOTDEFINED")
            self.styles[system] = f.create_entity("IfcSurfaceStyle", Name=f"pipetool {system}", Side="BOTH",
                                                  Styles=[shading])
        return self.styles[system]

    def _styled(self, item, system: str):
        styles = [self._style(system)]
        if self.old:  # IFC2X3 wraps styles in a presentation style assignment
            styles = [self.f.create_entity("IfcPresentationStyleAssignment", Styles=styles)]
        return self.f.create_entity("IfcStyledItem", Item=item, Styles=styles, Name=None)

    def _dress(self, el, solid, system: str) -> None:
        """The piece's solid in its system's surface style, and the element in its system's material."""
        self._styled(solid, system)
        if system not in self.materials:
            f = self.f
            name = f"{MATERIALS.get(system, MATERIALS['other'])} {system} pipe" if system != "cable" else \
                f"{MATERIALS['cable']} cable conduit"
            kw = {} if self.old else {"Category": "Pipe" if system != "cable" else "Conduit"}
            material = f.create_entity("IfcMaterial", Name=name, **kw)
            look = f.create_entity("IfcStyledRepresentation", ContextOfItems=self.context,
                                   RepresentationIdentifier="Style", RepresentationType="Material",
                                   Items=[self._styled(None, system)])
            f.create_entity("IfcMaterialDefinitionRepresentation", Name=None, Description=None,
                            Representations=[look], RepresentedMaterial=material)
            self.materials[system] = (material, [])
        self.materials[system][1].append(el)

    def _quantities(self, el, p: Piece, diameter: float, system: str) -> None:
        """Base quantities a take-off reads, in the model's units: a segment's length, cross-section and outer
        surface; an elbow's the same along its centreline arc. Tight corners have no length to state."""
        f, u = self.f, self.unit
        d = diameter * u
        if p.kind == "segment":
            length = p.length * u
        elif p.radius:
            length = p.radius * u * p.angle
        else:
            return
        section = "CrossSectionArea" if system == "cable" else "GrossCrossSectionArea"
        qs = [f.create_entity("IfcQuantityLength", Name="Length", LengthValue=length),
              f.create_entity("IfcQuantityArea", Name=section, AreaValue=math.pi * d * d / 4),
              f.create_entity("IfcQuantityArea", Name="OuterSurfaceArea", AreaValue=math.pi * d * length)]
        which = {("segment", False): "Qto_PipeSegmentBaseQuantities", ("bend", False): "Qto_PipeFittingBaseQuantities",
                 ("segment", True): "Qto_CableCarrierSegmentBaseQuantities",
                 ("bend", True): "Qto_CableCarrierFittingBaseQuantities"}[(p.kind, system == "cable")]
        q = self._root("IfcElementQuantity", Name=which, Quantities=qs)
        self._root("IfcRelDefinesByProperties", RelatedObjects=[el], RelatingPropertyDefinition=q)

    def _fall(self, el, p: Piece, diameter: float) -> None:
        """A drainage segment's Pset_PipeSegmentOccurrence: its Gradient (fall per unit of run, in its flow
        direction; none for a vertical stack) and InvertElevation, the bottom of the pipe at its lower end above
        the storey's elevation, in the model's unit (pipetool knows no wall thickness: the outside's bottom)."""
        run = math.hypot(p.axis[0], p.axis[1])
        low = min(self.to_model(p.at)[2], self.to_model(p.at + p.axis * p.length)[2])
        props = {"InvertElevation": ("IfcLengthMeasure", float(low - self.base_m[2, 3] - diameter / 2 * self.unit))}
        if run > 1e-9 and -p.axis[2] / run > 0:
            props = {"Gradient": ("IfcPositiveRatioMeasure", float(-p.axis[2] / run)), **props}
        self.pset("Pset_PipeSegmentOccurrence", props, [el])

    def system(self, name: str, system: str, members) -> None:
        if self.old:
            group = self._root("IfcSystem", Name=name, ObjectType=system)
        else:  # a system IFC has no name for is USERDEFINED, its name in ObjectType
            group = self._root("IfcDistributionSystem", Name=name, ObjectType=system,
                               PredefinedType=_SYSTEM_TYPE.get(system, "USERDEFINED"))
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
        for material, els in self.materials.values():
            self._root("IfcRelAssociatesMaterial", RelatedObjects=els, RelatingMaterial=material)
        if self.products:
            self._root("IfcRelContainedInSpatialStructure", RelatedElements=self.products,
                       RelatingStructure=self.storey)


#: PredefinedType of each kind of piece: a pipe's, and a cable's conduit.
_PIPE = {"segment": "RIGIDSEGMENT", "bend": "BEND", "tee": "JUNCTION"}
_CONDUIT = {"segment": "CONDUITSEGMENT", "bend": "BEND", "tee": "TEE"}


def _ref_for(axis) -> np.ndarray:
    """A unit direction square to `axis`: the placement's x, where the piece's shape does not fix it."""
    ref = np.array([1.0, 0, 0]) if abs(axis[0]) < 0.9 else np.array([0, 1.0, 0])
    ref = ref - axis * float(ref @ axis)
    return ref / np.linalg.norm(ref)


def _ball_mesh(r: float, rings: int = 6, sides: int = 12) -> tuple[np.ndarray, np.ndarray]:
    """A closed triangulated sphere of radius r: its poles on z and `rings` - 1 circles of `sides` points
    between, faces wound outward."""
    verts = [(0.0, 0.0, r)]
    for i in range(1, rings):
        theta = math.pi * i / rings
        for j in range(sides):
            phi = 2 * math.pi * j / sides
            verts.append((r * math.sin(theta) * math.cos(phi), r * math.sin(theta) * math.sin(phi),
                          r * math.cos(theta)))
    verts.append((0.0, 0.0, -r))
    bottom = len(verts) - 1

    def ring(i: int, j: int) -> int:
        return 1 + (i - 1) * sides + j % sides

    faces = [(0, ring(1, j), ring(1, j + 1)) for j in range(sides)]
    for i in range(1, rings - 1):
        for j in range(sides):
            a, b, c, d = ring(i, j), ring(i, j + 1), ring(i + 1, j), ring(i + 1, j + 1)
            faces += [(a, c, d), (a, d, b)]
    faces += [(bottom, ring(rings - 1, j + 1), ring(rings - 1, j)) for j in range(sides)]
    return np.array(verts), np.array(faces)


def _owner_history(model):
    import time as _time

    person = model.create_entity("IfcPerson", FamilyName="pipetool")
    org = model.create_entity("IfcOrganization", Name="pipetool")
    who = model.create_entity("IfcPersonAndOrganization", ThePerson=person, TheOrganization=org)
    from .. import __version__

    app = model.create_entity("IfcApplication", ApplicationDeveloper=org, Version=__version__,
                              ApplicationFullName="pipetool", ApplicationIdentifier="pipetool")
    now = int(_time.time())
    return model.create_entity("IfcOwnerHistory", OwningUser=who, OwningApplication=app, ChangeAction="ADDED",
                               LastModifiedDate=now, CreationDate=now)


def _placement_matrix(placement) -> np.ndarray:
    import ifcopenshell.util.placement

    return np.asarray(ifcopenshell.util.placement.get_local_placement(placement), dtype=np.float64)


def _stamp_header(model) -> None:
    """The file's header says pipetool wrote it, and when."""
    import time as _time

    from .. import __version__

    name = model.header.file_name
    name.time_stamp = _time.strftime("%Y-%m-%dT%H:%M:%S", _time.localtime())
    name.originating_system = f"pipetool {__version__}"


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
    storey.ObjectPlacement = f.createIfcLocalPlacement(None, f.createIfcAxis2Placement3D(
        f.createIfcCartesianPoint([0.0, 0.0, 0.0]), None, None))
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
    w = _Writer(model, storey, context, lambda p: (np.asarray(p) + origin) * unit, unit, angle_unit,
                str(into or out_path))
    pipes = {p.id: p for p in scene.pipes}
    by_system: dict[str, list] = {}
    for r in layout.routes:
        if r.routed and r.pipe in pipes:
            members = _pipe_elements(w, scene, r, pipes[r.pipe], bend_radius, out)
            for k, h in enumerate((h for h in r.hangers if h.hung), 1):
                w.hanger(h, f"{r.pipe} hanger {k}", pipes[r.pipe], element_guid(scene, r, f"{r.pipe} hanger {k}"))
                out.hangers += 1
            if members:
                by_system.setdefault(pipes[r.pipe].system, []).extend(members)
                out.pipes += 1
    for system, members in sorted(by_system.items()):
        w.system(f"pipetool {system}", system, members)
    out.systems = len(by_system)
    w.finish()
    _stamp_header(model)
    out.back = _write_checked(model, out_path)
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
        sid = meta.get("storey_id")
        which = (f"no storey with the GlobalId {sid!r} (or the name {storey_name!r})" if sid and sid != storey_name
                 else f"no storey with the GlobalId {sid!r}" if sid else f"no storey named {storey_name!r}")
        raise InputError(into, f"--into: {which}, which the scene was imported from: is this the model it came "
                               f"from?")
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
        prev = None
        for name, p in named_paths(scene, r, pipe, bend_radius)[0][2]:
            el, ports = w.piece(p, name, pipe.diameter, pipe.system, element_guid(scene, r, name))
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
    if not w.old and pipe.system != "cable":  # IFC4 ports carry the pipe's size, as fittings' psets have none
        w.pset("Pset_DistributionPortTypePipe", {"NominalDiameter": nominal}, ports_all)
    return members


def _network_pieces(w: _Writer, scene: Scene, r, pipe, bend_radius: float, members: list, ports_all: list,
                    out: ExportSummary) -> None:
    """A network's pieces: each key path of its tree (network.key_paths) as segments and elbows in flow order,
    a junction fitting at each tee, ports connected along the flow (a drainage network's towards its
    outlet, its tree's root)."""
    tees = named_tees(scene, r, pipe)
    drain = pipe.system == "drainage"
    # Per tee: the pieces' ports that meet it, (port, flows into the tee?).
    meet: dict[tuple, list] = {c: [] for _, c, _ in tees}
    for a, b, named in named_paths(scene, r, pipe, bend_radius):
        prev, first = None, None
        for name, p in named:
            el, pp = w.piece(p, name, pipe.diameter, pipe.system, element_guid(scene, r, name))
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
    for name, cell, at in tees:
        ins = [p for p, into in meet[cell] if into]
        outs = [p for p, into in meet[cell] if not into]
        el, tp = w.tee(at, name, pipe.diameter, pipe.system, len(ins), element_guid(scene, r, name))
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


def _write_checked(model, path) -> dict:
    """_write_model, read back (readback.read_back) before it takes `path`'s place: a model whose joints do not
    meet (a bug of ours, not of the input) is an OutputError and never left where the user asked for it.
    Returns what was read back."""
    import os

    from ..errors import OutputError
    from ..fileio import temp_beside
    from .readback import read_back

    fd, tmp = temp_beside(path, ".ifc")
    os.close(fd)
    try:
        try:
            _write_model(model, tmp)
        except OutputError as e:  # named as the user asked for it (a full disk, a read-only folder)
            raise OutputError(str(e).replace(str(tmp), str(path), 1)) from None
        back = read_back(tmp)
        if back["joints"]:
            raise OutputError(f"{path}: read back, {len(back['joints'])} joint(s) do not meet, such as "
                              f"{back['joints'][0]}; nothing written; please report this")
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return back
