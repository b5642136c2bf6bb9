"""One pipe's routing problem, built once from a scene and the routes already placed, and the one result type
every solver returns.

`SceneProblems` holds what a scene's pipes share (obstacles, ports, footprints, each pipe's grid grown for its
body and its installation distances); `SceneProblems.problem(n, placed)` gives pipe n's frozen `PipeProblem`
with the placed pipes as obstacles. The router, the scorer, the environment, training and the benchmarks all
take a PipeProblem.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from dataclasses import dataclass, field
from typing import Optional, Sequence

import numpy as np

import math

from .grid import (Port, blocked_grid, cell_centre, install_field, install_field_patched, pipe_ports, port_point,
                   scene_supports)
from .occupancy import Footprint, Grown, carve, footprint, grown_parts, meets, stamp_zone, usable_cells
from .scene import Scene

#: With a scene's `stubs`, a pipe runs straight out of (and into) a port on a room face for this many of its
#: diameters, rounded up to whole cells, from the port's cell centre: a short-radius elbow (1 diameter) then
#: fits at its first bend, with room for the short piece to an off-centre port's exact point.
STUB_DIAMETERS = 2.0
_NO_CELLS = np.zeros((0, 3), dtype=np.int64)


def stub_length(diameter: float, cell: float) -> int:
    """Cells of a port's stub beyond the port's own cell (STUB_DIAMETERS)."""
    return max(1, math.ceil(STUB_DIAMETERS * diameter / cell - 1e-9))


def _heading_vector(h: int) -> np.ndarray:
    v = np.zeros(3, dtype=np.int64)
    v[h // 2] = 1 if h % 2 == 0 else -1
    return v


def _frozen(a: np.ndarray) -> np.ndarray:
    a = np.ascontiguousarray(a)
    a.flags.writeable = False
    return a


@dataclass(frozen=True, eq=False)
class PipeProblem:
    """Route one pipe: from `start` to `end` through `usable` cells, charged `d` per cell.

    Arrays are (nx, ny, nz) and read-only. `usable`: the cells the pipe's centreline may occupy (its body and
    clearance kept off obstacles, the room's faces and the placed pipes; other pipes' ports reserved).
    `blocked`: the same obstacles without the reserved ports, for the learned router's distance features.
    `d`: the installation distance (grid.install_field) to the scene's supports, on the grid grown for the
    pipe's body; structure only, never the placed pipes, so a pipe's cost depends on its own route alone.
    """

    pipe: str
    usable: np.ndarray
    blocked: np.ndarray
    d: np.ndarray
    start: Port
    end: Port
    footprint: Footprint = Footprint(0, 0, 0)
    no_up: bool = False
    """Drainage: never moves up (+z) along its flow."""
    max_run: Optional[int] = None
    """Drainage with a min_slope: at most this many level moves between two moves down."""
    ends: Optional[tuple[int, int, int]] = None
    """With max_run, for a pipe that falls continuously (fall_ends): at most `first` level moves before its
    first move down, and into its end either a move down after at most `drop` level moves or a level run of at
    most `last`; None: max_run for each."""
    terminals: tuple[Port, ...] = ()
    """A branched network's terminals (pipetool.network), `start` its root and `end` its first terminal;
    empty for a point-to-point pipe."""
    lone: Optional[np.ndarray] = field(default=None, repr=False)
    """The pipe's usable cells with no pipes placed (default: usable): what a heuristic computed once per pipe
    is computed on, so that it stays admissible on every grid of the pipe."""
    memo: dict = field(default_factory=dict, repr=False)
    """Shared by the problems of one pipe: what solvers compute once per pipe (the drainage heuristic)."""
    structure: Optional[np.ndarray] = field(default=None, repr=False)
    """The grid d walks on: the obstacles and the room's faces grown for the body, no pipes (default:
    blocked)."""
    support: Optional[np.ndarray] = field(default=None, repr=False)
    """Of the structure's cells, those whose body contact is with a support (default: all of them)."""
    faces: tuple[bool, ...] = (True,) * 6
    """For each heading, whether the room face a walk along it reaches is a support (grid.support_faces)."""
    kept: Optional["KeptSearch"] = field(default=None, repr=False)
    """Where the pipe's large-grid search keeps its backward search between the pipe's searches (None: not
    kept)."""

    def __post_init__(self) -> None:
        for name in ("usable", "blocked", "d"):
            object.__setattr__(self, name, _frozen(getattr(self, name)))
        object.__setattr__(self, "lone", self.usable if self.lone is None else _frozen(self.lone))
        object.__setattr__(self, "structure", self.blocked if self.structure is None else _frozen(self.structure))
        object.__setattr__(self, "support", self.structure if self.support is None else _frozen(self.support))

    @classmethod
    def on_grid(cls, usable: np.ndarray, start: Port, end: Port, d: Optional[np.ndarray] = None,
                blocked: Optional[np.ndarray] = None, **kw) -> "PipeProblem":
        """A problem straight from arrays (tests, benchmarks): blocked defaults to ~usable, d to its distances
        with every obstacle and face a support."""
        blocked = ~usable if blocked is None else blocked
        return cls(kw.pop("pipe", "p"), usable, blocked, install_field(blocked) if d is None else d, start, end,
                   **kw)


@dataclass(frozen=True)
class RouteResult:
    """What a solver returns for one PipeProblem."""

    cells: Optional[np.ndarray]
    """(n, 3) int ijk from start to end, or None when the pipe was not routed."""
    cost: Optional[int]
    """Exact cost in the integer unit of objective.integer_weights (None when not routed)."""
    time_s: float
    """From the problem to the route, start-up (kernel loading) left out."""
    expanded: int = 0
    """States expanded (exact search) or moves made (learned router)."""
    reason: Optional[str] = None
    """Why the pipe was not routed, when the solver knows better than "unreachable" (the learned router)."""
    observe_s: float = 0.0
    """Learned router: of time_s, the part spent on observations and masks."""
    lower_bound: Optional[int] = None
    """Networks: a proven lower bound on the optimal tree's cost, in the unit of cost (equal to it when the
    tree is proven optimal); None where none is known."""
    router: Optional[str] = None
    """The method that laid the route when it is not the solver's own: the learned router's --fallback."""
    note: Optional[str] = None
    """Why that was, for the layout."""


#: The kept backward searches of a scene's pipes take at most this many bytes in all (KeptSearches).
KEEP_BYTES = 512 * 2**20


class KeptSearches:
    """Per pipe, the state a solver keeps between the pipe's searches (solvers.corridor's backward search,
    about 10-50 MB on an 8 M-cell room), within KEEP_BYTES in all. Past that the pipes of highest index lose
    theirs, for good: so the pipes that keep one are the longest run of pipe indices that fits, however the
    threads' searches finished, and a route never depends on the threads. (A pipe above one that lost its
    state is refused too: without that, which pipes kept one depended on the order they arrived in.)"""

    def __init__(self, limit: int = KEEP_BYTES):
        self.limit = limit
        self._lock = threading.Lock()
        self._kept: dict[int, tuple[object, int]] = {}
        self._dropped: set[int] = set()
        self._bytes = 0

    def __getstate__(self) -> dict:
        """Sent elsewhere (a Ray task) it goes empty: what it keeps belongs to this process's searches."""
        return {"limit": self.limit}

    def __setstate__(self, state: dict) -> None:
        self.__init__(state["limit"])

    def forget(self, n: int) -> None:
        """Drop pipe n's state: its grid has changed."""
        with self._lock:
            got = self._kept.pop(n, None)
            if got is not None:
                self._bytes -= got[1]

    def get(self, n: int):
        got = self._kept.get(n)
        return None if got is None else got[0]

    def put(self, n: int, state, nbytes: int) -> None:
        with self._lock:
            if n in self._kept or (self._dropped and n >= min(self._dropped)):
                return  # past a pipe that lost its state none keeps one: the set kept is a run of indices
            self._kept[n] = (state, nbytes)
            self._bytes += nbytes
            while self._bytes > self.limit:
                m = max(self._kept)
                self._bytes -= self._kept.pop(m)[1]
                self._dropped.add(m)

    @property
    def bytes(self) -> int:
        return self._bytes


@dataclass(frozen=True)
class KeptSearch:
    """Pipe n's place in a KeptSearches."""

    store: KeptSearches
    n: int

    def get(self):
        return self.store.get(self.n)

    def put(self, state, nbytes: int) -> None:
        self.store.put(self.n, state, nbytes)


class _PerPipe:
    """One of SceneProblems' per-pipe arrays as a read-only sequence: pipe n's is made on demand."""

    def __init__(self, owner: "SceneProblems", which: int):
        self._owner, self._which = owner, which

    def __getitem__(self, n: int) -> np.ndarray:
        return self._owner._arrays(n)[self._which]

    def __len__(self) -> int:
        return len(self._owner.ports)


#: SceneProblems keeps the arrays of this many pipes whose ports change their grid (the others share theirs).
KEEP_PIPES = 4


def fall_ends(m: float, max_run: int, start: Port, end: Port, cell: float, room) -> tuple[int, int, int]:
    """(first, last, drop) for PipeProblem.ends: the run limits at a falling pipe's ends under which a line
    falling m per unit of run between its exact ports fits any staircase route that keeps the cell under each of
    its cells (fall.py), however little room there is over the route.

    In cells, with heights from the centre of the cell a port lies in: the line starts at the start port's point
    (sigma over its cell's centre, d from it in plan) and may be no higher than the route's cells. Where the
    route first crosses into its next column it lies eps = max(m (d + 1/2) - sigma, 0) under the start cell's
    centre at most, and after r level moves under it by eps + (r - 1) m, which the cell kept under the route
    allows up to 1: first <= 1 + (1 - eps) / m. A drop resets that lag to at most eps (runs of at most
    max_run <= 1 / m cells), so the line enters each stretch at most eps under its level. Into the end port
    (tau over its cell's centre, d_e from it in plan) a last level run of r moves leaves the line
    eps + r m + m (d_e - 1/2) under the end cell's centre where it must reach tau: last <= (-tau - eps) / m + 1/2
    - d_e; a drop into the end cell from the cell over it gives a cell more: drop <= last + 1 / m."""

    def offset(port: Port) -> tuple[float, float]:
        p = port_point(port, cell, room)
        c = cell_centre(port.ijk, cell)
        if p is None:
            return 0.0, 0.0
        return math.hypot(p[0] - c[0], p[1] - c[1]) / cell, (p[2] - c[2]) / cell

    d, sigma = offset(start)
    eps = max(m * (d + 0.5) - sigma, 0.0)
    first = math.floor(1 + (1 - eps) / m + 1e-9)
    d_e, tau = offset(end)
    last = math.floor((-tau - eps) / m + 0.5 - d_e + 1e-9)
    drop = math.floor((1 - tau - eps) / m + 0.5 - d_e + 1e-9)
    return tuple(int(min(max(v, 0), max_run)) for v in (first, last, drop))


class SceneProblems:
    """What routing a scene's pipes shares, built once: obstacles, ports, footprints, and for each pipe its
    grid grown for its body (`alone`, no other pipes), its usable cells alone (`hard`, other pipes' ports
    reserved) and its installation distances `d`.

    Pipes of one footprint share one grown grid and its d; a pipe with a port on a face of the room differs
    from it only near that port (occupancy.carve), and its d only on the axis lines through there
    (grid.install_field_patched). So a storey of many pipes holds a few grids, not one per pipe: a pipe's
    own arrays are made when asked for, and the last KEEP_PIPES kept."""

    def __init__(self, scene: Scene, reserve: bool = True, like: Optional["SceneProblems"] = None):
        """`like`: another SceneProblems of this scene, whose obstacle grid and footprints' grids and fields
        this one shares (read-only) instead of computing them again."""
        self.scene = scene
        if like is not None and like.scene is not scene:
            raise ValueError("like: a SceneProblems of another scene")
        if like is not None:
            self.static, self._support, faces = like.static, like._support, like.faces
        else:
            self.static = _frozen(blocked_grid(scene))
            support, faces = scene_supports(scene)
            self._support = _frozen(support & self.static)
        self.face_ports: list[tuple[Port, ...]] = [pipe_ports(scene, p) for p in scene.pipes]
        """Each pipe's (start, end) as the scene gives them, or a network's (root, *terminals)."""
        self.ports: list[tuple[Port, ...]] = list(self.face_ports)
        """The ports its searches run between: the scene's, or with stubs the ends of its stubs."""
        self.heads: list[np.ndarray] = [_NO_CELLS] * len(scene.pipes)
        """The cells of a pipe's start stub before its searches' start (from the face port's cell on)."""
        self.tails: list[np.ndarray] = [_NO_CELLS] * len(scene.pipes)
        """The cells of its end stub after its searches' end (up to the face port's cell)."""
        self.fps: list[Footprint] = [footprint(p, scene.cell) for p in scene.pipes]
        self.faces = faces
        self._grown: dict[Footprint, Grown] = like._grown if like is not None else {}
        self._d_of: dict[Footprint, np.ndarray] = like._d_of if like is not None else {}
        self._cache: OrderedDict[int, tuple] = OrderedDict()
        self.alone = _PerPipe(self, 0)
        self.support = _PerPipe(self, 1)
        self.d = _PerPipe(self, 2)
        self.hard = _PerPipe(self, 3)
        self.open = _PerPipe(self, 6)
        self.no_up = [p.system == "drainage" for p in scene.pipes]
        self.max_run = [p.max_run for p in scene.pipes]
        self.falls = [reserve and p.max_run is not None and not p.network for p in scene.pipes]
        """Per pipe, whether it keeps a cell under its route free for its continuous fall (`reserve`; drainage
        with a min_slope, not a network): its centreline uses only cells whose cell below it may use too (its
        ports excepted: every other pipe keeps off the cells under them its fall may take, under_ports), and the
        pipes placed after it keep clear of both (`held`). A line falling evenly between
        the centres of a route's cells and the cells under them then fits any of its exact routes (fall.py);
        scoring, which checks what is laid, builds its problems without (reserve False)."""
        self.stepped: dict[int, str] = {}
        """Falling pipes routed without that cell (drop_reserve), and why."""
        self._memo: OrderedDict[int, dict] = OrderedDict()
        self.kept = KeptSearches()  # for scenes of several pipes: one pipe is searched once
        self._zones: dict[Footprint, tuple] = {}
        self.fixed: list[tuple[np.ndarray, Footprint]] = []
        """(cells, footprint) that every pipe's problems keep off, as they do the placed pipes (`fix`)."""
        self.under_ports: list[np.ndarray] = [self._under_ports(n) if self.falls[n] else _NO_CELLS
                                              for n in range(len(scene.pipes))]
        """Per falling pipe, the cells under its ports that its fall keeps (`_under_ports`): every other pipe keeps
        off them from the start, as off its ports, whatever order the pipes are laid in; with `held` the cells
        under the rest of its route. Set by the scene: a pipe that drops its reserve (drop_reserve) keeps them, so
        that the other pipes' grids, and the lone routes that bound their costs, stay as they were."""
        if scene.stubs:
            self._plan_stubs()

    def _under_ports(self, n: int) -> np.ndarray:
        """The cells under falling pipe n's ports that its fall may take: under its start (a line falling from there
        may pass under its cell's centre before it leaves the cell: fall_ends' eps), and under its end where the
        end's point lies below its cell's centre (a line falling into an end at or over it stays over it); none
        that the room or an obstacle takes, or whose zone reaches another pipe's port. Its search lets a port lie
        over a cell it may not have (_tall: a port stays where it is), so the other pipes keep off these from the
        start, lone routes too: one laid there before it (in order, rip-up or negotiation) takes its fall's cell."""
        others = [(np.array([p.ijk for p in ports]), self.fps[m]) for m, ports in enumerate(self.face_ports) if m != n]
        cell, room = self.scene.cell, self.scene.room
        out = []
        for k, port in enumerate(self.face_ports[n]):
            i, j, h = port.ijk
            if h == 0 or self.static[i, j, h - 1] or any(meets([(i, j, h - 1)], self.fps[n], c, f) for c, f in others):
                continue  # not to be had, or another pipe's port is too near it (its ports stay where they are)
            at = port_point(port, cell, room)
            if k == 1 and (at is None or at[2] >= cell_centre(port.ijk, cell)[2] - 1e-9 * cell):
                continue  # the end at or over its cell's centre: the line into it stays over that centre
            out.append((i, j, h - 1))
        return np.array(out, dtype=np.int64).reshape(-1, 3)

    def _plan_stubs(self) -> None:
        """Each point-to-point pipe's stubs (stub_length cells straight on from a face port, along its heading),
        where the cells are free for its body and no other port or stub takes them; a drainage pipe with a
        min_slope keeps its ports (a stub would lengthen its first level run past what its search counts)."""
        taken = {tuple(p.ijk) for ports in self.face_ports for p in ports}
        shape = np.array(self.static.shape)
        for n, pipe in enumerate(self.scene.pipes):
            if pipe.network or pipe.max_run is not None:
                continue
            start, end = self.face_ports[n]
            forbidden = self._own(n, with_d=False)[0]
            kept = [(c, self.fps[m]) for m, c in enumerate(self.under_ports) if m != n and len(c)]
            if kept:  # what a falling pipe's fall keeps under its ports (its search keeps off it too)
                forbidden = forbidden.copy()
                stamp_zone(forbidden, self.fps[n], kept)
            k = stub_length(pipe.diameter, self.scene.cell)

            def stub(port: Port, sign: int):
                if port.face is None:
                    return None
                cells = [np.asarray(port.ijk) + sign * t * _heading_vector(port.heading) for t in range(k + 1)]
                for c in cells[1:]:
                    if (c < 0).any() or (c >= shape).any() or forbidden[tuple(c)] or tuple(c) in taken:
                        return None
                return cells

            head, tail = stub(start, 1), stub(end, -1)
            if head and tail and {tuple(c) for c in head} & {tuple(c) for c in tail}:
                head = tail = None  # ports too close for both
            s, e = start, end
            if head:
                s = Port(tuple(int(v) for v in head[-1]), start.heading)
                self.heads[n] = np.array(head[:-1], dtype=np.int64)
            if tail:
                e = Port(tuple(int(v) for v in tail[-1]), end.heading)
                self.tails[n] = np.array(tail[:-1][::-1], dtype=np.int64)
            for c in (head or []) + (tail or []):
                taken.add(tuple(int(v) for v in c))
            self.ports[n] = (s, e)

    def full_route(self, n: int, cells: np.ndarray) -> np.ndarray:
        """A search's route of pipe n with its stubs: from its face port to its face port."""
        if not (len(self.heads[n]) or len(self.tails[n])):
            return cells
        return np.concatenate([self.heads[n], np.asarray(cells, dtype=np.int64), self.tails[n]])

    def _stubs_of_others(self, n: int) -> list:
        """(cells, footprint) of what the other pipes keep from the start, which pipe n keeps off: their stubs (with
        their ports) and the cells under a falling pipe's ports (under_ports)."""
        others = [m for m in range(len(self.ports)) if m != n]
        return [(np.concatenate([self.heads[m], [self.ports[m][0].ijk], [self.ports[m][1].ijk], self.tails[m]]),
                 self.fps[m]) for m in others if len(self.heads[m]) or len(self.tails[m])
                ] + [(self.under_ports[m], self.fps[m]) for m in others if len(self.under_ports[m])]

    def build_shared(self) -> "SceneProblems":
        """Build every footprint's grid and installation field now (they are otherwise made when first asked
        for): before this object is sent to where many layouts read it."""
        for fp in set(self.fps):
            self._shared(fp)
        return self

    def _shared(self, fp: Footprint) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The footprint's grid before any port, its support cells and its d (computed once)."""
        if fp not in self._d_of:
            if fp.k == 1 and fp.gap == 0:
                self._grown[fp] = Grown(self.static, self._support, self.static)
            else:
                g = grown_parts(self.static, fp, self._support, self.faces)
                self._grown[fp] = Grown(*(_frozen(a) for a in (g.forbidden, g.support, g.obstacles)))
            g = self._grown[fp]
            self._d_of[fp] = _frozen(install_field(g.forbidden, g.support, self.faces))
        g = self._grown[fp]
        return g.forbidden, g.support, self._d_of[fp]

    def _own(self, n: int, with_d: bool = True) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(forbidden, support, d) of pipe n's own grid: its footprint's, carved at its face ports; with_d False
        leaves d the footprint's (its patch near the ports is the costly part, and stub planning needs none)."""
        fp = self.fps[n]
        forbidden, support, d = self._shared(fp)
        if not (fp.k == 1 and fp.gap == 0):  # a face port lets the body through its wall: this pipe's own grid
            forbidden, support, boxes = carve(self._grown[fp], fp, self.face_ports[n])
            if boxes and with_d:
                d = install_field_patched(d, forbidden, support, self.faces, boxes)
        return forbidden, support, d

    def _arrays(self, n: int) -> tuple[np.ndarray, ...]:
        """(alone, support, d, hard, stubs, plain, open) of pipe n; `stubs`: where the other pipes' stubs and what
        is fixed (`fix`) keep it off (and its own stub cells, which its searches start and end beyond), None
        without; `open`: hard without what is fixed (the same array when nothing is); `plain`: alone
        without the cell kept under a falling pipe's route (the same array for the other pipes)."""
        if n in self._cache:
            self._cache.move_to_end(n)
            return self._cache[n]
        plain, support, d = self._own(n)
        forbidden = self._tall(n, plain, plain) if self.falls[n] else plain
        hard = usable_cells(forbidden, self.ports, n)
        stubs = None
        others = self._stubs_of_others(n)
        if others or len(self.heads[n]) or len(self.tails[n]):
            stubs = np.zeros(forbidden.shape, dtype=bool)
            stamp_zone(stubs, self.fps[n], others)
            for c in (*self.heads[n], *self.tails[n]):
                stubs[tuple(c)] = True
            hard &= ~(self._tall(n, stubs, stubs) if self.falls[n] else stubs)
        open_hard = hard
        if self.fixed:  # what `fix` keeps it off joins the stubs' mask, which every grid of the pipe has
            stubs = np.zeros(forbidden.shape, dtype=bool) if stubs is None else stubs.copy()
            stamp_zone(stubs, self.fps[n], self.fixed)
            hard = hard & ~(self._tall(n, stubs, stubs) if self.falls[n] else stubs)
        out = tuple(_frozen(a) if a is not None else None
                    for a in (forbidden, support, d, hard, stubs, plain, open_hard))
        self._cache[n] = out
        while len(self._cache) > KEEP_PIPES:
            self._cache.popitem(last=False)
        return out

    def memo(self, n: int) -> dict:
        """What solvers keep for pipe n across its searches (the drainage heuristic), for the last two pipes
        asked: such fields are as large as a search's own arrays."""
        if n in self._memo:
            self._memo.move_to_end(n)
        else:
            self._memo[n] = {}
            while len(self._memo) > 2:
                self._memo.popitem(last=False)
        return self._memo[n]

    def _zone(self, fp: Footprint, placed: Sequence[tuple[np.ndarray, Footprint]]) -> np.ndarray:
        """Where a pipe of footprint fp would meet the placed pipes. Routing in order calls this with one list
        that only grows: the mask kept for it then only takes the pipes added since (stamp_zone); any other
        list is stamped afresh."""
        kept = self._zones.get(fp)
        if kept is None or kept[0] is not placed or kept[1] > len(placed):
            kept = (placed, 0, np.zeros(self.static.shape, dtype=bool))
        stamp_zone(kept[2], fp, placed[kept[1]:])
        self._zones[fp] = (placed, len(placed), kept[2])
        return kept[2]

    def blocked(self, n: int, placed: Sequence[tuple[np.ndarray, Footprint]] = (), plain: bool = False,
                ) -> np.ndarray:
        """Cells pipe n's centreline may not use with `placed` (cells, footprint) routed: grown for its body; with
        stubs, kept off the others' and out of its own; for a falling pipe (unless `plain`) also the cells whose
        cell below it may not use."""
        arrays = self._arrays(n)
        stubs = arrays[4]
        extra = self._zone(self.fps[n], placed) if placed else None
        if stubs is not None:
            extra = stubs if extra is None else extra | stubs
        alone = arrays[5] if plain else arrays[0]
        if extra is None:
            return alone
        if plain or not self.falls[n]:
            return alone | extra
        return alone | self._tall(n, extra, arrays[5] | extra)

    def _tall(self, n: int, mask: np.ndarray, at_ports: np.ndarray) -> np.ndarray:
        """mask with every cell whose cell below is set (or is under the floor) or is another pipe's port set too,
        pipe n's ports as in at_ports: where a falling pipe's centreline may not be, its cell below being taken."""
        out = mask.copy()
        out[:, :, 1:] |= mask[:, :, :-1]
        out[:, :, 0] = True
        top = out.shape[2] - 1
        for m in range(len(self.ports)):  # the other pipes' ports are theirs (usable_cells): so is the cell over them
            if m != n:
                for port in (*self.ports[m], *self.face_ports[m]):
                    if port.ijk[2] < top:
                        out[port.ijk[0], port.ijk[1], port.ijk[2] + 1] = True
        for port in (*self.ports[n], *self.face_ports[n]):
            out[port.ijk] = at_ports[port.ijk]
        return out

    def fix(self, fixed: Sequence[tuple[np.ndarray, Footprint]]) -> None:
        """Keep every pipe's problems off these (cells, footprint), as off placed pipes: the routes `route
        --keep` keeps and their hangers' rods. Call it before any problem is built. A pipe's lone grid (its
        heuristics' and its first search's, problem(open=True)) stays without them, as without placed pipes."""
        self.fixed = [(np.asarray(c, dtype=np.int64).reshape(-1, 3), fp) for c, fp in fixed]
        self.forget_pipes()

    def forget_pipes(self) -> None:
        """Drop the pipes' own arrays and memos (made again when asked for); the footprints' shared grids stay."""
        self._cache.clear()
        self._memo.clear()

    def drop_reserve(self, n: int, why: str) -> None:
        """Route falling pipe n from now on without the cell under its route (no route keeps it free): its fall
        is then not assured, and its route may stay stepped."""
        self.falls[n] = False
        self.stepped[n] = why
        self._cache.pop(n, None)
        self._memo.pop(n, None)
        self.kept.forget(n)

    def held(self, n: int, cells) -> np.ndarray:
        """What pipe n's route at `cells` keeps the pipes placed after it off (with its footprint): the cells, and
        for a falling pipe the cells under them, which its continuous fall may take; under its ports only those
        in under_ports. Its search does not keep the cell under a port (_tall), so another pipe may lie there:
        held must not claim that pipe's cell, or its own fall finds its route taken (fall_profile)."""
        c = np.asarray(cells, dtype=np.int64).reshape(-1, 3)
        if not self.falls[n] or not len(c):
            return c
        below = c[c[:, 2] > 0] - np.array([0, 0, 1])
        kept = {tuple(int(v) for v in u) for u in self.under_ports[n]}
        for port in {p.ijk for p in (*self.ports[n], *self.face_ports[n])}:
            under = (port[0], port[1], port[2] - 1)
            if under not in kept:
                below = below[(below != under).any(axis=1)]
        return np.unique(np.concatenate([c, below]), axis=0)

    def problem(self, n: int, placed: Sequence[tuple[np.ndarray, Footprint]] = (), search: bool = True,
                plain: bool = False, open: bool = False) -> PipeProblem:
        """Pipe n's problem with `placed` (cells, footprint) as obstacles: between the ends of its stubs for its
        searches, or (search=False, for checking a route with its stubs) between its face ports, its own stub
        cells usable; `plain`: without the cells a falling pipe keeps under its route (where its fall may go).
        What is fixed (`fix`) is an obstacle too, but with `open` (nothing placed): its lone problem without it,
        whose route bounds the cost of every route it has, and whose search its later searches resume."""
        alone, support, d, hard, stubs, bare, open_hard = self._arrays(n)
        plain = plain and self.falls[n]
        blocked = self.blocked(n, placed, plain)
        usable = usable_cells(blocked, self.ports, n) if placed or plain else open_hard if open else hard
        ports = self.ports[n]
        if not search and (len(self.heads[n]) or len(self.tails[n])):
            usable = usable.copy()
            for c in (*self.heads[n], *self.tails[n]):
                usable[tuple(c)] = True
            ports = self.face_ports[n]
        pipe = self.scene.pipes[n]
        ends = (fall_ends(pipe.min_slope, pipe.max_run, ports[0], ports[1], self.scene.cell, self.scene.room)
                if self.falls[n] and not plain else None)
        return PipeProblem(pipe.id, usable, blocked, d, ports[0], ports[1], self.fps[n],
                           self.no_up[n], self.max_run[n], ends, ports[1:] if pipe.network else (), open_hard,
                           self.memo(n), bare, support, self.faces,
                           KeptSearch(self.kept, n) if len(self.scene.pipes) > 1 else None)
