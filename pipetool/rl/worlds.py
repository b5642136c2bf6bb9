"""The `world` training rooms (`pipetool train --rooms world`): the `wide` rooms of rl.rooms and three kinds of
room they lack, for a learned router that must go the long way round, change storeys and stay on supports.

- **lattice**: storey-high walls on a grid of bays 1-3 m apart, each wall line pierced in one or two of its
  stretches between crossings by a doorway (from the floor) or a high opening (under the ceiling), closed
  elsewhere, so that the way between two ports winds through the bays, often away from the straight line
  and back;
- **storeys**: two or three storeys in one grid, each under a slab 0.2-0.3 m thick that 1-3 shafts and
  sometimes a stair opening pierce, with a few columns and beams; the slabs are supports too, so routes
  hang from them;
- **sparse**: what the installation term is about, few supports far apart: columns on bays of 6-15 m,
  beams at two or three soffit heights, a wall or two, nothing else;
- and a quarter of the pipes (not drainage) have one end in free space, as at a piece of equipment, instead
  of on a wall; most lattice pipes, and some of the others, run between opposite walls (ACROSS).

These generators are written for training alone. They share no code with the hold-out families
(benchmarks/holdout.py), which measure how a model generalizes and which nothing here reads or imitates: the
hold-out maze is a 100-cell cube of walls and slabs; the lattice here is a single storey of random bays with
one or two openings per wall line, and the storeys are slabs with random openings.
Pure and reproducible by (seed, stage), as rl.rooms.training_room.
"""

from __future__ import annotations

import numpy as np

from ..generate import _box
from ..scene import DEFAULT_SUPPORTS, Scene
from .rooms import CELL, MIN_SIDE, pick_pipe, training_room

#: Shares of the world's rooms, in draw order: the wide rooms, lattice, storeys, sparse.
SHARES = (0.4, 0.2, 0.2, 0.2)
#: Of the pipes that are not drainage, the share with one end in free space.
FREE_END = 0.25
#: Pipes drawn for one room before it is drawn again: the first with a route is kept (a lattice's doorways
#: and openings leave drainage and thick pipes without one more often than the wide rooms do).
PIPE_TRIES = 6
#: Per kind, the share of pipes between opposite walls (across a lattice's bays, or a sparse room's supports).
ACROSS = {"lattice": 0.7, "storeys": 0.3, "sparse": 0.5}
#: The largest side of a lattice or sparse room, and of a storeys room, in cells (their grids stay a few M cells).
MAX_LATTICE, MAX_STOREYS = 150, 100


def _sides(rng: np.random.Generator, hi: int, stage: float) -> tuple[int, int]:
    """Two sides in cells, up to `hi` at stage 1 (MIN_SIDE at 0)."""
    top = max(MIN_SIDE + 1, int(round(MIN_SIDE + (hi - MIN_SIDE) * min(max(stage, 0.0), 1.0))) + 1)
    return int(rng.integers(MIN_SIDE, top)), int(rng.integers(MIN_SIDE, top))


def _lines(rng: np.random.Generator, length: int, lo: int, hi: int) -> list[int]:
    """Wall positions along one axis: bays of lo-hi cells, none within lo of either end."""
    out, at = [], int(rng.integers(lo, hi + 1))
    while at < length - lo:
        out.append(at)
        at += int(rng.integers(lo, hi + 1))
    return out


def lattice(rng: np.random.Generator, n) -> list:
    nx, ny, nz = n
    t = int(rng.integers(1, 3))
    xs, ys = _lines(rng, nx, 10, 30), _lines(rng, ny, 10, 30)
    obs = []
    for axis, walls, cross, span in ((0, xs, ys, ny), (1, ys, xs, nx)):
        edges = [0, *cross, span]
        for w in walls:
            segments = len(edges) - 1
            doors = set(int(v) for v in rng.choice(segments, size=min(segments, int(rng.integers(1, 3))),
                                                   replace=False))
            for s, (a, b) in enumerate(zip(edges[:-1], edges[1:])):
                def wall(u0: int, u1: int, z0: int = 0, z1: int = nz):
                    if u1 <= u0 or z1 <= z0:
                        return
                    lo, hi = [0, 0, z0], [0, 0, z1]
                    lo[axis], hi[axis] = w, w + t
                    lo[1 - axis], hi[1 - axis] = u0, u1
                    obs.append(_box("wall", lo, hi))

                if s not in doors or b - a < 6:
                    wall(a, b)
                    continue
                width = int(rng.integers(3, min(9, b - a - 2)))
                at = int(rng.integers(a + 1, b - width))
                wall(a, at)
                wall(at + width, b)
                if rng.random() < 0.7:  # a doorway from the floor
                    wall(at, at + width, int(rng.integers(20, max(21, nz - 3))), nz)
                else:  # a high opening under the ceiling
                    wall(at, at + width, 0, nz - int(rng.integers(4, 9)))
    return obs


def storeys(rng: np.random.Generator, n, heights: list[int]) -> list:
    """Slabs at the tops of the storeys below the last (heights: each storey's cells), each with shafts."""
    nx, ny, _ = n
    obs, z = [], 0
    for h in heights[:-1]:
        z += h
        slab = int(rng.integers(2, 4))
        holes = []
        for _ in range(int(rng.integers(1, 4))):
            sx, sy = int(rng.integers(4, 13)), int(rng.integers(4, 13))
            holes.append((int(rng.integers(1, nx - sx - 1)), int(rng.integers(1, ny - sy - 1)), sx, sy))
        if rng.random() < 0.4:  # a stair opening, long and narrow
            sx, sy = (int(rng.integers(20, 40)), int(rng.integers(8, 13)))
            sx = min(sx, nx - 4)
            holes.append((int(rng.integers(1, nx - sx - 1)), int(rng.integers(1, ny - sy - 1)), sx, sy))
        solid = np.ones((nx, ny), dtype=bool)
        for x, y, sx, sy in holes:
            solid[x:x + sx, y:y + sy] = False
        for x0, x1, y0, y1 in _strips(solid):
            obs.append(_box("slab", (x0, y0, z - slab), (x1, y1, z)))
        for _ in range(int(rng.integers(0, 4))):  # a few columns and a beam in the storey below
            cw = int(rng.integers(3, 7))
            x, y = int(rng.integers(0, nx - cw)), int(rng.integers(0, ny - cw))
            if solid[x:x + cw, y:y + cw].all():
                obs.append(_box("column", (x, y, z - h), (x + cw, y + cw, z - slab)))
        if rng.random() < 0.5:
            bd, bw = int(rng.integers(3, 7)), int(rng.integers(2, 4))
            y = int(rng.integers(0, ny - bw))
            if solid[:, y:y + bw].all():
                obs.append(_box("beam", (0, y, z - slab - bd), (nx, y + bw, z - slab)))
    return obs


def _strips(solid: np.ndarray) -> list[tuple[int, int, int, int]]:
    """A 2-D mask as boxes (x0, x1, y0, y1): each column of the plan's runs, merged along x where equal."""
    nx, ny = solid.shape
    runs: dict[tuple[int, int], int] = {}
    out = []
    for x in range(nx + 1):
        here = set()
        if x < nx:
            y = 0
            while y < ny:
                if solid[x, y]:
                    y1 = y
                    while y1 < ny and solid[x, y1]:
                        y1 += 1
                    here.add((y, y1))
                    y = y1
                else:
                    y += 1
        for key in list(runs):
            if key not in here:
                out.append((runs.pop(key), x, key[0], key[1]))
        for key in here:
            runs.setdefault(key, x)
    return out


def sparse(rng: np.random.Generator, n) -> list:
    nx, ny, nz = n
    obs = []
    cw = int(rng.integers(4, 8))
    bay = int(rng.integers(60, 151))
    xs = list(range(int(rng.integers(0, bay)) % max(1, nx - cw), nx - cw, bay)) or [int(rng.integers(0, nx - cw))]
    ys = list(range(int(rng.integers(0, bay)) % max(1, ny - cw), ny - cw, bay)) or [int(rng.integers(0, ny - cw))]
    for x in xs:
        for y in ys:
            obs.append(_box("column", (x, y, 0), (x + cw, y + cw, nz)))
    depths = sorted({int(rng.integers(3, 12)) for _ in range(int(rng.integers(2, 4)))})
    for k, x in enumerate(xs):  # main beams on the column lines, secondary beams between them, at other soffits
        bw = int(rng.integers(2, 5))
        c = x + cw // 2 - bw // 2
        obs.append(_box("beam", (c, 0, nz - depths[-1]), (c + bw, ny, nz), role="main"))
    for _ in range(int(rng.integers(1, 5))):
        d = depths[int(rng.integers(0, len(depths)))]
        bw = int(rng.integers(2, 4))
        y = int(rng.integers(0, ny - bw))
        obs.append(_box("beam", (0, y, nz - d), (nx, y + bw, nz), role="secondary"))
    for _ in range(int(rng.integers(0, 3))):  # a wall or two, far apart
        t = int(rng.integers(1, 3))
        if rng.random() < 0.5:
            x = int(rng.integers(0, nx - t))
            y0, y1 = sorted(int(v) for v in rng.integers(0, ny, size=2))
            if y1 - y0 > 10:
                obs.append(_box("wall", (x, y0, 0), (x + t, y1, nz)))
        else:
            y = int(rng.integers(0, ny - t))
            x0, x1 = sorted(int(v) for v in rng.integers(0, nx, size=2))
            if x1 - x0 > 10:
                obs.append(_box("wall", (x0, y, 0), (x1, y + t, nz)))
    return obs


def _routable(scene: Scene) -> bool:
    """Whether the scene's pipe has a route at all (drainage never rising, a thick pipe's body fitting the
    doorways): A* by length, a small search on these grids."""
    from ..objective import PRESETS
    from ..problem import SceneProblems
    from ..solvers.exact import AStar

    return AStar().solve(SceneProblems(scene).problem(0), PRESETS["length"]).cells is not None


def world_room(seed: int, stage: float = 1.0, name: str = "world") -> Scene:
    """World training room `seed` at curriculum `stage` (0 to 1: the largest side grows), with one pipe, named
    `name`-kind (wide, lattice, storeys or sparse)."""
    from scipy import ndimage

    from ..grid import blocked_grid

    rng = np.random.default_rng([seed, 104729])
    u = rng.random()
    if u < SHARES[0]:
        return training_room(seed, stage, f"{name}-wide")
    kind = "lattice" if u < sum(SHARES[:2]) else "storeys" if u < sum(SHARES[:3]) else "sparse"
    name = f"{name}-{kind}"
    for _ in range(50):
        supports = DEFAULT_SUPPORTS
        if kind == "storeys":
            heights = [int(rng.integers(26, 41)) for _ in range(int(rng.integers(2, 4)))]
            nx, ny = _sides(rng, MAX_STOREYS, stage)
            n = (nx, ny, sum(heights))
            obstacles = storeys(rng, n, heights)
            supports = (*DEFAULT_SUPPORTS, "slab")
        else:
            nx, ny = _sides(rng, MAX_LATTICE, stage)
            n = (nx, ny, int(rng.integers(26, 46)))
            obstacles = lattice(rng, n) if kind == "lattice" else sparse(rng, n)
        room = tuple(round(v * CELL, 4) for v in n)
        scene = Scene(name=name, room=room, obstacles=tuple(obstacles), cell=CELL,  # type: ignore[arg-type]
                      supports=supports)
        blocked = blocked_grid(scene)
        labels, _ = ndimage.label(~blocked)
        for _ in range(PIPE_TRIES):
            pipe = pick_pipe(rng, scene, blocked, labels, n, free_end=FREE_END, across=ACROSS[kind])
            if pipe is None:
                break
            out = Scene(name=name, room=room, obstacles=tuple(obstacles), pipes=(pipe,), cell=CELL,  # type: ignore
                        supports=supports)
            if _routable(out):
                return out
    raise RuntimeError(f"world_room({seed}, {stage}): no {kind} room with a routable pipe in 50 draws")
