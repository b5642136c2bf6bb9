"""The scene file (`pipetool/scene-1`): a room, its obstacles and the pipes to lay, validated on load."""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass, field
from typing import Any, Literal, Optional, Union

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from .errors import InputError
from .fileio import dump_yaml, excerpt, flow, parse_yaml, read_bytes, write_atomic

SCENE_FORMAT = "pipetool/scene-1"
OBSTACLE_KINDS = ("column", "beam", "wall", "slab", "duct", "pipe", "equipment", "opening", "other", "cable_tray")
SUPPORT_FACES = ("floor", "ceiling")
SUPPORT_KINDS = OBSTACLE_KINDS + SUPPORT_FACES
"""What a pipe may be fixed to: an obstacle kind, or a room face (`wall` also means the four side faces)."""
DEFAULT_SUPPORTS = ("column", "beam", "wall")
"""The paper's: "the closest distance from the agent's position to a column, beam, or wall"."""
SYSTEMS = ("drainage", "water", "heating", "gas", "sprinkler", "cable", "other")
MATERIALS = {"drainage": "PVC-U", "water": "Copper", "heating": "Steel", "gas": "Steel", "sprinkler": "Steel",
             "cable": "Steel", "other": "Unspecified"}
"""Each system's pipe material: what IFC export names and the hanger table (pipetool.hangers) reads."""

#: Heading names; index h is axis h // 2, positive when h is even. `FREE` means "any heading".
HEADINGS = ("+x", "-x", "+y", "-y", "+z", "-z")
FREE = 6
DEFAULT_CELL = 0.1
"""The paper's grid pitch, metres."""
MAX_CELLS = 400_000_000  # a 4 GiB bitmap; beyond that the search arrays cannot fit in memory
EPS = 1e-9
"""Tolerance for metres compared with cell boundaries and faces."""
_EPS = EPS
MAX_TERMINALS = 64
"""The most terminals a branched network may have."""
DEFAULT_MAX_ROD = 1.5
"""The longest hanger rod, metres, unless the scene's `hangers.max_rod` says otherwise."""
MIN_SLOPE = 1e-4
"""The smallest min_slope (0.01 %): a fall of one cell per 10,000 cells of run."""

XYZ = tuple[float, float, float]


@dataclass(frozen=True)
class Obstacle:
    """An axis-aligned box, `min`/`max` in metres. `extra` keeps keys such as `role: main`."""

    kind: str
    min: XYZ
    max: XYZ
    extra: dict[str, Any] = field(default_factory=dict, compare=False)


@dataclass(frozen=True)
class Pipe:
    """One pipe from `start` to `end` (metres), or a branched network: one start and several `ends`, or for
    drainage several `starts` (inlets) and one `end` (the outlet); those are its `terminals`, and `start` or
    `end` is then the first of them. Optional keys are used by multi-pipe routing."""

    id: str
    start: XYZ
    end: XYZ
    diameter: float = 0.1
    start_dir: Optional[str] = None
    end_dir: Optional[str] = None
    clearance: float = 0.0
    system: str = "other"
    priority: int = 0
    min_slope: Optional[float] = None
    terminals: tuple[XYZ, ...] = ()
    """A network's ends (drainage: its starts); empty for a point-to-point pipe."""
    terminal_dirs: tuple[Optional[str], ...] = ()
    """Their headings (end_dirs, or a drainage network's start_dirs), None for any; empty when none given."""
    hanger_spacing: Optional[float] = None
    """The most metres between its hangers, instead of the scene's for its system or the table's
    (pipetool.hangers)."""

    @property
    def network(self) -> bool:
        return bool(self.terminals)

    @property
    def root(self) -> XYZ:
        """A network's root: its start, or a drainage network's outlet (its end)."""
        return self.end if self.system == "drainage" and self.network else self.start

    @property
    def max_run(self) -> Optional[int]:
        """For drainage with a min_slope: the most cells it may run level between two moves down, a fall of
        one cell per 1 / min_slope cells of run (rounded down); None otherwise."""
        if self.system != "drainage" or self.min_slope is None:
            return None
        return int(math.floor(1 / self.min_slope + 1e-9))


@dataclass(frozen=True)
class Scene:
    """A room [0,X]x[0,Y]x[0,Z] (z up) on a grid of pitch `cell` metres."""

    name: str
    room: XYZ
    obstacles: tuple[Obstacle, ...] = ()
    pipes: tuple[Pipe, ...] = ()
    cell: float = DEFAULT_CELL
    supports: tuple[str, ...] = DEFAULT_SUPPORTS
    """What pipes may be fixed to (SUPPORT_KINDS); the installation distance counts cells to these only."""
    hanger_spacing: tuple[tuple[str, float], ...] = ()
    """(system, metres) pairs: the most between hangers of that system's pipes (pipetool.hangers's table
    otherwise)."""
    max_rod: float = DEFAULT_MAX_ROD
    """The longest hanger rod, metres."""
    stubs: bool = False
    """Whether a pipe leaves and enters each port on a room face straight for as long as an elbow needs there
    (problem.stub_length), so that its first bend is a fitting, not a tight corner at the wall."""
    sha256: Optional[str] = field(default=None, compare=False)
    ifc: Optional[dict] = field(default=None, compare=False)
    """For a scene imported from IFC: the model file, storey, schema and how scene coordinates map back:
    model = (scene + origin) / unit_scale, origin in metres, unit_scale in metres per model length unit."""

    @property
    def shape(self) -> tuple[int, int, int]:
        """(nx, ny, nz) cells."""
        return tuple(int(round(v / self.cell)) for v in self.room)  # type: ignore[return-value]


# --- the file schema -------------------------------------------------------------------------------

class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class _ObstacleIn(BaseModel):
    model_config = ConfigDict(extra="allow", allow_inf_nan=False)
    kind: Literal[OBSTACLE_KINDS]  # type: ignore[valid-type]
    min: tuple[float, float, float]
    max: tuple[float, float, float]


class _PipeIn(_Strict):
    id: str
    start: Optional[tuple[float, float, float]] = None
    end: Optional[tuple[float, float, float]] = None
    starts: Optional[list[tuple[float, float, float]]] = None
    ends: Optional[list[tuple[float, float, float]]] = None
    start_dirs: Optional[list[Optional[Literal[HEADINGS]]]] = None  # type: ignore[valid-type]
    end_dirs: Optional[list[Optional[Literal[HEADINGS]]]] = None  # type: ignore[valid-type]
    diameter: float = 0.1
    start_dir: Optional[Literal[HEADINGS]] = None  # type: ignore[valid-type]
    end_dir: Optional[Literal[HEADINGS]] = None  # type: ignore[valid-type]
    clearance: float = 0.0
    system: Literal[SYSTEMS] = "other"  # type: ignore[valid-type]
    priority: int = 0
    min_slope: Optional[float] = None
    hanger_spacing: Optional[float] = None

    @field_validator("id", mode="before")
    @classmethod
    def _id_as_text(cls, v: Any) -> Any:
        return str(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else v


class _IfcIn(_Strict):
    file: str
    storey: str
    storey_id: Optional[str] = None  # its GlobalId (scenes imported before it was recorded have none)
    schema_: str = Field(alias="schema")
    unit_scale: float
    origin: tuple[float, float, float]
    boxes: Optional[int] = None
    voxel_error: Optional[int] = None


class _HangersIn(_Strict):
    spacing: dict[Literal[SYSTEMS], float] = {}  # type: ignore[valid-type]
    max_rod: float = DEFAULT_MAX_ROD


class _SceneIn(_Strict):
    format: str
    name: str
    ifc: Optional[_IfcIn] = None
    hangers: Optional[_HangersIn] = None
    cell: float = DEFAULT_CELL
    room: tuple[float, float, float]
    supports: Optional[list[str]] = None
    stubs: bool = False
    obstacles: list[_ObstacleIn] = []
    pipes: list[_PipeIn] = []

    @field_validator("name", mode="before")
    @classmethod
    def _name_as_text(cls, v: Any) -> Any:
        return str(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else v


def _loc(loc: tuple[Union[str, int], ...]) -> str:
    out = ""
    for part in loc:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "(top level)"


def pydantic_problems(err: ValidationError, model: type[BaseModel]) -> list[str]:
    """One `field: message` line per pydantic error, worded for people editing YAML by hand."""
    problems: list[str] = []
    for e in err.errors():
        loc = tuple(p for p in e["loc"] if not (isinstance(p, str) and p.startswith("literal[")))
        where = _loc(loc)
        if (e["type"] == "missing" and loc and isinstance(loc[-1], int)) or e["type"] == "too_long":
            # a short or long coordinate
            line = f"{_loc(loc[:-1] if e['type'] == 'missing' else loc)}: expected three numbers [x, y, z]"
        elif e["type"] == "finite_number":
            line = f"{where}: expected a finite number, got {excerpt(e['input'])}"
        elif e["type"] == "missing":
            line = f"{where}: missing required key"
        elif e["type"] == "extra_forbidden":
            line = f"{where}: unknown key{_did_you_mean(model, loc)}"
        elif e["type"] == "literal_error":
            line = f"{where}: {excerpt(e['input'])} is not one of {e['ctx']['expected']}"
        elif e["type"] == "model_type":
            line = f"{where}: expected a mapping of keys, got {excerpt(e['input'])}"
        else:
            line = f"{where}: {e['msg'][0].lower() + e['msg'][1:]}, got {excerpt(e['input'])}"
        if line not in problems:
            problems.append(line)
    return problems


def _keys_at(model: type[BaseModel], loc: tuple) -> list[str]:
    """The keys the model allows at `loc` (a mapping's place in the file, list indices included): its fields'
    names and aliases, following the fields' types into nested models; none where it cannot tell."""
    import typing

    for part in loc:
        if isinstance(part, int):
            continue
        field = model.model_fields.get(part)
        if field is None:
            return []
        todo, model = [field.annotation], None
        while todo:
            t = todo.pop()
            if isinstance(t, type) and issubclass(t, BaseModel):
                model = t
                break
            todo.extend(typing.get_args(t))
        if model is None:
            return []
    return [f.alias or name for name, f in model.model_fields.items()]


def _did_you_mean(model: type[BaseModel], loc: tuple) -> str:
    """`(did you mean 'diameter'?)` for a misspelt key, when one allowed there is close."""
    import difflib

    if not loc or not isinstance(loc[-1], str):
        return ""
    close = difflib.get_close_matches(loc[-1], _keys_at(model, loc[:-1]), n=1, cutoff=0.7)
    return f" (did you mean {close[0]!r}?)" if close else ""


# --- semantic checks -------------------------------------------------------------------------------

def _fmt(v: float) -> str:
    if not abs(v) < 1e12:  # huge, or not finite: no rounding tricks (they overflow)
        return f"{v:g}"
    return f"{v:g}" if abs(v - round(v, 6)) < _EPS else repr(v)


def _dm(v: float) -> str:
    """A length as people write it: one decimal when it is a whole number of decimetres."""
    return f"{float(v):.1f}" if abs(v) < 1e12 and abs(v * 10 - round(v * 10)) < 1e-9 else _fmt(float(v))


def fmt_xyz(p) -> str:
    return "(" + ", ".join(_dm(v) for v in p) + ")"


def _metres(v: float) -> str:
    return "more than 1e308 m" if not math.isfinite(v) else f"{_dm(v)} m"


def _room_text(room: XYZ) -> str:
    return " x ".join(_dm(v) for v in room) + " m"


#: A port this close inside a face of the room (metres) is on the face.
FACE_IN_M = 0.001


def port_faces(p: XYZ, room: XYZ, cell: float = 0.0) -> list[tuple[int, int]]:
    """Faces a point lies on, as (axis, side) with side 0 for the face at 0 and 1 for the far face. Given the
    cell, a point up to FACE_IN_M inside a face, or up to half a cell outside it, is on it: the pipe leaves
    through that face's cell and runs on to the point itself (a port in a wall, a fixture's tail)."""
    inside, outside = (FACE_IN_M, cell / 2 + _EPS) if cell else (_EPS, _EPS)
    faces = []
    for a in range(3):
        if -outside <= p[a] <= inside:
            faces.append((a, 0))
        elif room[a] - inside <= p[a] <= room[a] + outside:
            faces.append((a, 1))
    return faces


def outside_room(p: XYZ, room: XYZ, cell: float) -> bool:
    """Whether a port lies more than half a cell outside the room on some axis: no cell it could leave through
    is within half a cell of it."""
    return any(p[a] < -cell / 2 - _EPS or p[a] > room[a] + cell / 2 + _EPS for a in range(3))


def point_cell(p: XYZ, cell: float, shape: tuple[int, int, int]) -> tuple[int, int, int]:
    """The cell (ijk) containing point p (xyz); a point on a far face maps to the last cell."""
    return tuple(min(max(int(math.floor(p[a] / cell + _EPS)), 0), shape[a] - 1) for a in range(3))  # type: ignore


def cell_in_box(ijk, cell: float, lo: XYZ, hi: XYZ) -> bool:
    """True iff the centre of cell ijk lies inside the closed box [lo, hi]."""
    return all(lo[a] - _EPS <= (ijk[a] + 0.5) * cell <= hi[a] + _EPS for a in range(3))


_AXIS = "xyz"


def _check(s: _SceneIn) -> list[str]:
    """The problems the schema cannot see: format, supports and hangers, then the cell and the room (a bad one ends
    the checks, since the obstacles and pipes are measured against them), then the obstacles and the pipes."""
    problems: list[str] = []
    if s.format != SCENE_FORMAT:
        problems.append(f"format: {excerpt(s.format)} is not supported (expected {SCENE_FORMAT!r})")
    problems += _support_problems(s.supports)
    problems += _hanger_problems(s)
    if not (s.cell > 0 and math.isfinite(s.cell)):
        return problems + [f"cell: {excerpt(s.cell)} must be a positive number of metres"]
    room_problems = _room_problems(s.room, s.cell)
    if room_problems:
        return problems + room_problems
    room = s.room
    shape = tuple(int(round(v / s.cell)) for v in room)
    if shape[0] * shape[1] * shape[2] > MAX_CELLS:
        return problems + [f"room: {_room_text(room)} at cell {_fmt(s.cell)} is {shape[0] * shape[1] * shape[2]:,} "
                           f"cells, more than the {MAX_CELLS:,} this machine can route"]
    problems += _obstacle_problems(s.obstacles, room)
    problems += _pipe_problems(s, shape)
    return problems


def _hanger_problems(s: _SceneIn) -> list[str]:
    """Hanger spacings and the longest rod, the scene's and each pipe's: each must be a positive length."""
    problems: list[str] = []
    if s.hangers is not None:
        for system, v in s.hangers.spacing.items():
            if not v > 0:
                problems.append(f"hangers.spacing.{system}: {_fmt(v)} must be a positive number of metres")
        if not s.hangers.max_rod > 0:
            problems.append(f"hangers.max_rod: {_fmt(s.hangers.max_rod)} must be a positive number of metres")
    for n, p in enumerate(s.pipes):
        if p.hanger_spacing is not None and not p.hanger_spacing > 0:
            problems.append(f"pipes[{n}].hanger_spacing: {_fmt(p.hanger_spacing)} must be a positive number of metres")
    return problems


def _room_problems(room: XYZ, cell: float) -> list[str]:
    """Each room size that is not a positive, whole number of (valid) cells, at most MAX_CELLS of them."""
    problems: list[str] = []
    for a, v in enumerate(room):
        n = v / cell
        if not v > 0:
            problems.append(f"room[{a}]: {_fmt(v)} must be positive")
        elif not (math.isfinite(n) and n <= MAX_CELLS):
            problems.append(f"room[{a}]: {_fmt(v)} is more than {MAX_CELLS:,} cells of {_fmt(cell)} m")
        elif round(n) < 1:
            problems.append(f"room[{a}]: {_fmt(v)} is less than one cell of {_fmt(cell)} m")
        elif abs(n - round(n)) > 1e-6:
            problems.append(f"room[{a}]: {_fmt(v)} is not a multiple of cell {_fmt(cell)}")
    return problems


def _obstacle_problems(obstacles: list[_ObstacleIn], room: XYZ) -> list[str]:
    """Each obstacle box that is inside out or reaches outside the room."""
    problems: list[str] = []
    for n, o in enumerate(obstacles):
        if any(o.min[a] > o.max[a] for a in range(3)):
            problems.append(f"obstacles[{n}]: min {fmt_xyz(o.min)} exceeds max {fmt_xyz(o.max)} on some axis")
        elif any(o.min[a] < -_EPS or o.max[a] > room[a] + _EPS for a in range(3)):
            problems.append(f"obstacles[{n}]: box {fmt_xyz(o.min)}-{fmt_xyz(o.max)} extends outside the room "
                            f"({_room_text(room)})")
    return problems


def _pipe_problems(s: _SceneIn, shape) -> list[str]:
    """Each pipe's problems in turn: its keys, which ports it gives, whether it fits the room at them, and each
    port's own (the ports of a pipe whose keys name no clear set of them are not checked)."""
    problems: list[str] = []
    seen_ids: dict[str, int] = {}
    seen_cells: dict[tuple[int, int, int], str] = {}
    for n, p in enumerate(s.pipes):
        problems += _pipe_key_problems(p, n, seen_ids)
        shape_problems, ports = _port_list(p, n)
        problems += shape_problems
        if shape_problems:
            continue
        fit = _fit_problem(p, ports, s.cell, s.room, shape) if p.diameter > 0 and p.clearance >= 0 else None
        if fit:
            alone = _fit_problem(p.model_copy(update={"clearance": 0.0}), ports, s.cell, s.room, shape)
            problems.append(f"pipes[{n}].{'diameter' if alone else 'clearance'}: {fit}")
        for port in ports:
            problems += _port_problems(port, s, shape, seen_cells)
    return problems


def _pipe_key_problems(p: _PipeIn, n: int, seen_ids: dict[str, int]) -> list[str]:
    """A pipe's id (unique: `seen_ids` maps those of the pipes before it to their index), size, clearance and
    slope."""
    problems: list[str] = []
    if p.id in seen_ids:
        problems.append(f"pipes[{n}].id: {excerpt(p.id)} is used by pipes[{seen_ids[p.id]}] too")
    seen_ids.setdefault(p.id, n)
    if not p.diameter > 0:
        problems.append(f"pipes[{n}].diameter: {_fmt(p.diameter)} must be positive")
    if p.clearance < 0:
        problems.append(f"pipes[{n}].clearance: {_fmt(p.clearance)} must not be negative")
    if p.min_slope is not None and not MIN_SLOPE <= p.min_slope <= 1:
        problems.append(f"pipes[{n}].min_slope: {_fmt(p.min_slope)} must be from {MIN_SLOPE:g} to 1")
    elif p.min_slope is not None and p.system != "drainage":
        problems.append(f"pipes[{n}].min_slope: only a drainage pipe has a minimum slope (system is "
                        f"{p.system})")
    return problems


def _port_problems(port: tuple, s: _SceneIn, shape, seen_cells: dict[tuple[int, int, int], str]) -> list[str]:
    """One port's problems (a port from _port_list): outside the room or on an edge of it (nothing more is
    checked then), a heading against the face it is on, and then inside an obstacle or in a cell taken already."""
    where, pt, dkey, given, is_start = port
    room = s.room
    if outside_room(pt, room, s.cell):
        return [f"{where}: {fmt_xyz(pt)} is outside the room ({_room_text(room)}) by more than half "
                f"a cell ({_dm(s.cell / 2)} m)"]
    faces = port_faces(pt, room, s.cell)
    if len(faces) > 1:
        names = " and ".join(f"{_AXIS[a]}={_fmt(0.0 if side == 0 else room[a])}" for a, side in faces)
        return [f"{where}: {fmt_xyz(pt)} lies on an edge of the room (faces {names}); "
                f"put a port on exactly one face"]
    problems: list[str] = []
    if faces and given is not None:
        need = face_heading(faces[0], is_start)
        if given != HEADINGS[need]:
            problems.append(f"{dkey}: {excerpt(given)} contradicts the face the port is on "
                            f"(a {'start' if is_start else 'end'} there heads {HEADINGS[need]!r})")
    ijk = point_cell(pt, s.cell, shape)  # type: ignore[arg-type]
    cell_problem = _port_cell_problem(where, pt, ijk, s, seen_cells)
    return problems + ([cell_problem] if cell_problem else [])


def _port_cell_problem(where: str, pt: XYZ, ijk: tuple[int, int, int], s: _SceneIn,
                       seen_cells: dict[tuple[int, int, int], str]) -> Optional[str]:
    """Why a port's cell `ijk` cannot be its own, or None: it is inside an obstacle, or another port took it
    already (`seen_cells` maps each port cell taken so far to its port's field; a cell outside every obstacle
    is added)."""
    for m, o in enumerate(s.obstacles):
        if cell_in_box(ijk, s.cell, o.min, o.max):
            return f"{where}: {fmt_xyz(pt)} is inside obstacles[{m}] ({o.kind})"
    other = seen_cells.get(ijk)
    seen_cells.setdefault(ijk, where)
    if other is not None:
        return f"{where}: {fmt_xyz(pt)} is in cell {list(ijk)}, which {other} uses already"
    return None


def _port_list(p: _PipeIn, n: int) -> tuple[list[str], list[tuple]]:
    """A pipe's ports as (field, point, heading field, heading, is_start), or the problems with which keys
    it gives: start and end, or a network's start and ends (drainage: starts and end)."""
    at = f"pipes[{n}]"
    problems = _port_key_problems(p, at)
    if problems:
        return problems, []
    kind = _network_kind_problem(p, at)
    if kind:
        return [kind], []
    problems = _terminal_problems(p, at)
    if (p.starts is not None or p.ends is not None) and p.min_slope is not None and not problems:
        problems.append(f"{at}.min_slope: not supported on a network yet (a drainage network never rises; "
                        f"route each branch as a pipe for a minimum slope)")
    if problems:
        return problems, []
    return [], _ports(p, at)


def _port_key_problems(p: _PipeIn, at: str) -> list[str]:
    """Whether a pipe (field `at`) gives each of its two sides once: start or starts, and end or ends."""
    problems: list[str] = []
    for one, many in (("start", "starts"), ("end", "ends")):
        if getattr(p, one) is not None and getattr(p, many) is not None:
            problems.append(f"{at}.{many}: give either {one} or {many}, not both")
        elif getattr(p, one) is None and getattr(p, many) is None:
            problems.append(f"{at}.{one}: missing required key")
    return problems


def _network_kind_problem(p: _PipeIn, at: str) -> Optional[str]:
    """Why a pipe's starts or ends make no network, or None: a network branches at one end only, and only
    drainage collects several starts."""
    if p.starts is not None and p.ends is not None:
        return (f"{at}.ends: a network has one start and several ends, or (drainage) several starts and one "
                f"end")
    if p.starts is not None and p.system != "drainage":
        return (f"{at}.starts: only a drainage network collects several starts into one end (system is "
                f"{p.system}); a {p.system} network has one start and several ends")
    if p.ends is not None and p.system == "drainage":
        return f"{at}.ends: a drainage network collects several starts into one end; give starts and end"
    return None


def _terminal_problems(p: _PipeIn, at: str) -> list[str]:
    """A network's terminals and their headings: 2 to MAX_TERMINALS of them, a list of headings only with them
    and one per terminal, and no single heading beside them."""
    problems: list[str] = []
    for many, dirs, one_dir in (("starts", "start_dirs", "start_dir"), ("ends", "end_dirs", "end_dir")):
        pts, hs = getattr(p, many), getattr(p, dirs)
        if hs is not None and pts is None:
            problems.append(f"{at}.{dirs}: only with {many} (a single port takes {one_dir})")
        elif pts is not None:
            if getattr(p, one_dir) is not None:
                problems.append(f"{at}.{one_dir}: a network with {many} takes {dirs}, one per port")
            if not 2 <= len(pts) <= MAX_TERMINALS:
                problems.append(f"{at}.{many}: {len(pts)} terminal(s); a network has 2 to {MAX_TERMINALS} (for one, "
                                f"use {many[:-1]})")
            if hs is not None and len(hs) != len(pts):
                problems.append(f"{at}.{dirs}: {len(hs)} heading(s) for {len(pts)} {many}; give one per port "
                                f"(null for any)")
    return problems


def _ports(p: _PipeIn, at: str) -> list[tuple]:
    """The ports of a pipe whose keys passed _port_list's checks, as _port_list gives them: its start side's, then
    its end side's."""
    ports = []
    for key, many, dkey, dirs, is_start in (("start", "starts", "start_dir", "start_dirs", True),
                                            ("end", "ends", "end_dir", "end_dirs", False)):
        if getattr(p, key) is not None:
            ports.append((f"{at}.{key}", getattr(p, key), f"{at}.{dkey}", getattr(p, dkey), is_start))
        else:
            hs = getattr(p, dirs) or [None] * len(getattr(p, many))
            for i, pt in enumerate(getattr(p, many)):
                ports.append((f"{at}.{many}[{i}]", pt, f"{at}.{dirs}[{i}]", hs[i], is_start))
    return ports


def _support_problems(supports: Optional[list[str]]) -> list[str]:
    if supports is None:
        return []
    if not supports:
        return [f"supports: an empty list; name what pipes may be fixed to, from {', '.join(SUPPORT_KINDS)} "
                f"(default {', '.join(DEFAULT_SUPPORTS)})"]
    problems, seen = [], {}
    for i, k in enumerate(supports):
        if k not in SUPPORT_KINDS:
            problems.append(f"supports[{i}]: {excerpt(k)} is not one of {', '.join(SUPPORT_KINDS)}")
        elif k in seen:
            problems.append(f"supports[{i}]: {excerpt(k)} is listed already at supports[{seen[k]}]")
        seen.setdefault(k, i)
    return problems


def _fit_problem(p: _PipeIn, ports, cell: float, room: XYZ, shape) -> Optional[str]:
    """Why a pipe's body and clearance cannot fit the room at one of its ports, or None. Its cross-section is
    k = ceil(diameter / cell) cells plus g = ceil(clearance / cell) on each side, (k - 1) // 2 + g cells below
    the port's cell and k // 2 + g above it, and at a port on a face it must stay inside the room on the two
    axes along that face (on all three at an interior port), as the router requires. Computed in floats
    first, so that a diameter of 1e308 is an error, not an overflow."""
    across = p.diameter / cell + 2 * p.clearance / cell
    # The body as occupancy.footprint makes it: as many cells either side of the centreline's as its section needs.
    side = max(0, math.ceil(p.diameter / (2 * cell) - 0.5 - _EPS)) if across <= 2 * max(shape) + 2 else None
    k = 2 * side + 1 if side is not None else None
    g = math.ceil(p.clearance / cell - _EPS) if k is not None else None
    head = f"{_fmt(p.diameter)} m with {_fmt(p.clearance)} m clearance does not fit the room at its"
    for where, pt, *_ in ports:
        key = where.split(".")[-1]
        if outside_room(pt, room, cell):
            continue  # outside the room: its own error
        faces = port_faces(pt, room, cell)
        ijk = point_cell(pt, cell, shape)
        for a in (a for a in range(3) if not (faces and faces[0][0] == a)):
            if k is None or k + 2 * g > shape[a]:
                need = _metres((k + 2 * g) * cell if k is not None else p.diameter + 2 * p.clearance)
                return (f"{head} {key} port: it needs {need} across, the room is {_metres(room[a])} along "
                        f"{_AXIS[a]}")
            below = above = side + g
            if ijk[a] < below or ijk[a] + above > shape[a] - 1:
                return (f"{head} {key} port: along {_AXIS[a]} it reaches {_metres((below + 0.5) * cell)} below "
                        f"and {_metres((above + 0.5) * cell)} above the port's centre line, which is "
                        f"{_metres((ijk[a] + 0.5) * cell)} and {_metres((shape[a] - ijk[a] - 0.5) * cell)} from "
                        f"the walls")
    return None


def face_heading(face: tuple[int, int], is_start: bool) -> int:
    """A port on `face` (axis, side) starts along the inward normal and ends along the outward one."""
    axis, side = face
    inward = 2 * axis + (0 if side == 0 else 1)
    return inward if is_start else inward ^ 1


def _to_scene(s: _SceneIn, sha: Optional[str]) -> Scene:
    obstacles = tuple(
        Obstacle(o.kind, tuple(o.min), tuple(o.max), dict(o.model_extra or {}))  # type: ignore[arg-type]
        for o in s.obstacles)
    pipes = tuple(_to_pipe(p) for p in s.pipes)
    supports = DEFAULT_SUPPORTS if s.supports is None else tuple(s.supports)
    hangers = s.hangers or _HangersIn()
    return Scene(name=s.name, room=tuple(s.room), obstacles=obstacles, pipes=pipes, cell=s.cell,  # type: ignore
                 supports=supports, hanger_spacing=tuple(sorted(hangers.spacing.items())), max_rod=hangers.max_rod,
                 stubs=s.stubs, sha256=sha, ifc=s.ifc.model_dump(by_alias=True) if s.ifc else None)


def _to_pipe(p: _PipeIn) -> Pipe:
    many = p.ends if p.ends is not None else p.starts
    dirs = p.end_dirs if p.ends is not None else p.start_dirs
    terminals = tuple(tuple(v) for v in many) if many is not None else ()
    start = tuple(p.start) if p.start is not None else terminals[0]
    end = tuple(p.end) if p.end is not None else terminals[0]
    return Pipe(id=p.id, start=start, end=end, diameter=p.diameter, start_dir=p.start_dir,  # type: ignore[arg-type]
                end_dir=p.end_dir, clearance=p.clearance, system=p.system, priority=p.priority,
                min_slope=p.min_slope, terminals=terminals, terminal_dirs=tuple(dirs) if dirs else (),  # type: ignore
                hanger_spacing=p.hanger_spacing)


def pipe_sha256(pipe: Pipe) -> str:
    """The hash of a pipe's definition (its id, ends, size, system and every other key, as read), which a layout
    records with its route: `route --keep` keeps a route whose pipe still hashes the same."""
    import json
    from dataclasses import asdict

    return hashlib.sha256(json.dumps(asdict(pipe), sort_keys=True).encode()).hexdigest()


def _raw_port_keys(doc: dict) -> list[str]:
    """The missing port keys of each pipe mapping, for when the schema has failed elsewhere (start and end
    are optional to the schema, since a network gives starts or ends instead)."""
    out = []
    pipes = doc.get("pipes")
    for n, p in enumerate(pipes if isinstance(pipes, list) else ()):
        if isinstance(p, dict):
            out += [f"pipes[{n}].{one}: missing required key" for one in ("start", "end")
                    if p.get(one) is None and p.get(one + "s") is None]
    return out


def scene_from_dict(doc: Any, path: str = "<scene>", sha: Optional[str] = None) -> Scene:
    """Validate a parsed scene document; every problem is reported at once, with its field path."""
    if not isinstance(doc, dict):
        raise InputError(path, f"expected a mapping with format: {SCENE_FORMAT}, got {type(doc).__name__}")
    if "supports" in doc and doc["supports"] is None:
        raise InputError(path, f"supports: empty; leave the key out for the default ({', '.join(DEFAULT_SUPPORTS)}) "
                               f"or list what pipes may be fixed to")
    if "format" in doc and doc["format"] != SCENE_FORMAT:
        raise InputError(path, f"format: {excerpt(doc['format'])} is not supported (expected {SCENE_FORMAT!r})")
    try:
        model = _SceneIn.model_validate(doc)
    except ValidationError as e:
        raise InputError(path, pydantic_problems(e, _SceneIn) + _raw_port_keys(doc)) from None
    problems = _check(model)
    if problems:
        raise InputError(path, problems)
    return _to_scene(model, sha)


def load_scene(path) -> Scene:
    """Read and validate a scene file; `Scene.sha256` is the hash of its bytes."""
    return scene_from_bytes(read_bytes(path), str(path))


def scene_from_bytes(data: bytes, path: str) -> Scene:
    """A scene file's bytes, read elsewhere (by a Ray driver for its workers), validated as load_scene does."""
    return scene_from_dict(parse_yaml(data, path), path, hashlib.sha256(data).hexdigest())


def _num(v: float) -> float:
    return round(float(v), 6) + 0.0


def scene_to_dict(scene: Scene) -> dict:
    """A scene as its file's document, keys in the file's order: what load_scene reads back as the same scene."""
    doc = _scene_head(scene)
    for o in scene.obstacles:
        doc["obstacles"].append({"kind": o.kind, "min": flow(_num(v) for v in o.min),
                                 "max": flow(_num(v) for v in o.max), **o.extra})
    for p in scene.pipes:
        doc["pipes"].append(_pipe_to_dict(p))
    return doc


def _scene_head(scene: Scene) -> dict:
    """The document's top-level keys in the file's order (format, name, ifc, cell, room, supports, stubs,
    hangers, obstacles, pipes), the optional ones only when given, and the obstacle and pipe lists empty."""
    doc: dict[str, Any] = {"format": SCENE_FORMAT, "name": scene.name, "cell": _num(scene.cell),
                           "room": flow(_num(v) for v in scene.room), "supports": flow(scene.supports),
                           "obstacles": [], "pipes": []}
    if scene.stubs:
        doc = {**{k: doc[k] for k in ("format", "name", "cell", "room", "supports")}, "stubs": True,
               "obstacles": [], "pipes": []}
    if scene.ifc:
        ifc = {k: v for k, v in scene.ifc.items() if v is not None}
        ifc["origin"] = flow(_num(v) for v in ifc["origin"])
        doc = {"format": doc["format"], "name": doc["name"], "ifc": ifc, **{k: doc[k] for k in list(doc)[2:]}}
    hangers = _hangers_to_dict(scene)
    if hangers:
        at = list(doc).index("obstacles")
        items = list(doc.items())
        doc = dict(items[:at] + [("hangers", hangers)] + items[at:])
    return doc


def _hangers_to_dict(scene: Scene) -> dict[str, Any]:
    """The scene's `hangers` mapping: its spacings and its longest rod where not the default; empty when the
    scene has neither (the key is then left out)."""
    hangers: dict[str, Any] = {}
    if scene.hanger_spacing:
        hangers["spacing"] = {k: _num(v) for k, v in scene.hanger_spacing}
    if scene.max_rod != DEFAULT_MAX_ROD:
        hangers["max_rod"] = _num(scene.max_rod)
    return hangers


_PIPE_DEFAULTS = Pipe("", (0, 0, 0), (0, 0, 0))
"""A pipe with every optional key at its default: a pipe's mapping gives only the keys that differ."""


def _pipe_to_dict(p: Pipe) -> dict[str, Any]:
    """A pipe's mapping: id, ports, diameter, then its other keys where they differ from the defaults, and a
    network's headings."""
    many = ("starts" if p.system == "drainage" else "ends") if p.network else None
    d: dict[str, Any] = {"id": p.id, **_pipe_ports_to_dict(p, many)}
    d["diameter"] = _num(p.diameter)
    for key in ("start_dir", "end_dir", "clearance", "system", "priority", "min_slope", "hanger_spacing"):
        if getattr(p, key) != getattr(_PIPE_DEFAULTS, key):
            d[key] = getattr(p, key)
    if many and p.terminal_dirs:
        d[many[:-1] + "_dirs"] = flow(p.terminal_dirs)
    return d


def _pipe_ports_to_dict(p: Pipe, many: Optional[str]) -> dict[str, Any]:
    """A pipe's `start` and `end`, with a network's terminals under `many` (starts or ends) in place of one."""
    d: dict[str, Any] = {}
    for key in ("start", "end"):
        if many and many.startswith(key):
            d[many] = [flow(_num(v) for v in t) for t in p.terminals]
        else:
            d[key] = flow(_num(v) for v in getattr(p, key))
    return d


def dump_scene(scene: Scene) -> str:
    return dump_yaml(scene_to_dict(scene))


def save_scene(scene: Scene, path) -> None:
    write_atomic(path, dump_scene(scene))
