"""One pipe's routing problem, built once from a scene and the routes already placed, and the one result type
every solver returns.

`SceneProblems` holds what a scene's pipes share (obstacles, ports, footprints, each pipe's grid grown for its
body and its installation distances); `SceneProblems.problem(n, placed)` gives pipe n's frozen `PipeProblem`
with the placed pipes as obstacles. The router, the scorer, the environment, training and the benchmarks all
take a PipeProblem.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional, Sequence

import numpy as np

from .grid import Port, blocked_grid, install_field, pipe_ports, scene_supports
from .occupancy import Footprint, footprint, forbidden_alone, usable_cells, with_placed
from .scene import Scene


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


class SceneProblems:
    """What routing a scene's pipes shares, built once: obstacles, ports, footprints, and for each pipe its
    grid grown for its body (`alone`, no other pipes), its usable cells alone (`hard`, other pipes' ports
    reserved) and its installation distances `d`."""

    def __init__(self, scene: Scene):
        self.scene = scene
        self.static = blocked_grid(scene)
        support, faces = scene_supports(scene)
        self.ports: list[tuple[Port, Port]] = [pipe_ports(scene, p) for p in scene.pipes]
        self.fps: list[Footprint] = [footprint(p, scene.cell) for p in scene.pipes]
        self.faces = faces
        self.alone: list[np.ndarray] = []
        self.support: list[np.ndarray] = []
        self.d: list[np.ndarray] = []
        for n in range(len(scene.pipes)):
            forbidden, sup = forbidden_alone(self.static, self.fps[n], self.ports[n], support, faces)
            self.alone.append(forbidden)
            self.support.append(sup)
            self.d.append(install_field(forbidden, sup, faces))
        self.hard = [usable_cells(a, self.ports, n) for n, a in enumerate(self.alone)]
        self.no_up = [p.system == "drainage" for p in scene.pipes]
        self.max_run = [p.max_run for p in scene.pipes]
        self._memo: list[dict] = [{} for _ in scene.pipes]

    def blocked(self, n: int, placed: Sequence[tuple[np.ndarray, Footprint]] = ()) -> np.ndarray:
        """Cells pipe n's centreline may not use with `placed` (cells, footprint) routed: grown for its body."""
        return with_placed(self.alone[n], self.fps[n], placed) if placed else self.alone[n]

    def problem(self, n: int, placed: Sequence[tuple[np.ndarray, Footprint]] = ()) -> PipeProblem:
        """Pipe n's problem with `placed` (cells, footprint) as obstacles."""
        blocked = self.blocked(n, placed)
        usable = usable_cells(blocked, self.ports, n) if placed else self.hard[n]
        start, end = self.ports[n]
        return PipeProblem(self.scene.pipes[n].id, usable, blocked, self.d[n], start, end, self.fps[n],
                           self.no_up[n], self.max_run[n], self.hard[n], self._memo[n], self.alone[n],
                           self.support[n], self.faces)
