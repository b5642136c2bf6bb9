"""The training rooms: what `pipetool train` samples, pure and reproducible by (seed, stage).

A wider world than the paper's offices, so that the learned router meets what users route in:
- rooms from 3 m to 30 m a side (30 to 300 cells) and 2.6 to 4.5 m high, small first: `stage` (0 to 1)
  widens the largest size from 10 m to 30 m (a curriculum);
- structure: the paper's columns and beams, or columns on a regular grid with beams on its lines, or
  columns off any grid;
- partitions with doors, ducts under the beams, equipment on the floor, loose boxes (maze-like clutter),
  shafts from floor to ceiling, and pipes already placed (kind `pipe`, as routing in order leaves them);
- the pipe: the paper's 0.1 m one, or thick (0.15-0.3 m, some with 0.05 m clearance), or drainage
  (starting at the higher port, some with a 1 % minimum slope).

The hold-out families (benchmarks/holdout.py, outside the package) are other generators, which training never calls.
"""

from __future__ import annotations

import math
from typing import Optional

import numpy as np

from ..generate import DRAIN_SLOPE, GenConfig, _box, _clutter, _ports_fit, _structure, _wall_port
from ..scene import DEFAULT_CELL, Pipe, Scene, point_cell

CELL = DEFAULT_CELL
MIN_SIDE, MAX_SIDE = 30, 300
"""Room sides in cells."""


def _side(rng: np.random.Generator, hi: int) -> int:
    return int(round(math.exp(rng.uniform(math.log(MIN_SIDE), math.log(hi)))))


def _grid_structure(rng: np.random.Generator, n) -> list:
    nx, ny, nz = n
    obs = []
    cw = int(rng.integers(3, 7))
    bay = int(rng.integers(30, 91))
    ox, oy = int(rng.integers(0, bay)), int(rng.integers(0, bay))
    bd, bw = int(rng.integers(3, 9)), int(rng.integers(2, 5))
    xs = list(range(ox % bay, nx - cw, bay))
    ys = list(range(oy % bay, ny - cw, bay))
    for x in xs:
        for y in ys:
            obs.append(_box("column", (x, y, 0), (x + cw, y + cw, nz)))
    for x in xs:
        c = x + cw // 2 - bw // 2
        obs.append(_box("beam", (c, 0, nz - bd), (c + bw, ny, nz), role="main"))
    for y in ys:
        c = y + cw // 2 - bw // 2
        obs.append(_box("beam", (0, c, nz - bd), (nx, c + bw, nz), role="main"))
    return obs


def _loose_columns(rng: np.random.Generator, n) -> list:
    nx, ny, nz = n
    obs = []
    for _ in range(int(rng.integers(1, 2 + nx * ny // 1500))):
        cw = int(rng.integers(3, 8))
        x, y = int(rng.integers(0, nx - cw)), int(rng.integers(0, ny - cw))
        obs.append(_box("column", (x, y, 0), (x + cw, y + cw, nz)))
    return obs


def _extras(rng: np.random.Generator, n) -> list:
    nx, ny, nz = n
    obs = []
    area = nx * ny
    for _ in range(int(rng.integers(0, 4 + area // 800)) if rng.random() < 0.5 else 0):  # loose boxes
        s = [int(v) for v in rng.integers(2, 16, size=3)]
        lo = [int(rng.integers(0, max(1, n[a] - s[a]))) for a in range(3)]
        obs.append(_box("other", lo, [min(n[a], lo[a] + s[a]) for a in range(3)]))
    for _ in range(int(rng.integers(0, 3)) if rng.random() < 0.3 else 0):  # shafts
        sx, sy = int(rng.integers(8, 21)), int(rng.integers(8, 21))
        x, y = int(rng.integers(0, max(1, nx - sx))), int(rng.integers(0, max(1, ny - sy)))
        obs.append(_box("wall", (x, y, 0), (min(nx, x + sx), min(ny, y + sy), nz), role="shaft"))
    for _ in range(int(rng.integers(0, 5)) if rng.random() < 0.4 else 0):  # pipes placed before this one
        t = int(rng.integers(1, 4))
        z = int(rng.integers(2, nz - 3))
        x0, x1 = sorted(int(v) for v in rng.integers(0, nx, size=2))
        y0, y1 = sorted(int(v) for v in rng.integers(0, ny, size=2))
        yl = int(rng.integers(0, ny - t))
        xl = int(rng.integers(0, nx - t))
        obs.append(_box("pipe", (x0, yl, z), (max(x1, x0 + 1), yl + t, z + t)))
        obs.append(_box("pipe", (xl, y0, z), (xl + t, max(y1, y0 + 1), z + t)))
    return obs


def _free_point(rng: np.random.Generator, n, blocked, labels, near) -> Optional[tuple[float, float, float]]:
    """A free cell's centre in the same free region as cell `near`, for a pipe's end in free space."""
    for _ in range(50):
        c = tuple(int(rng.integers(1, n[a] - 1)) for a in range(3))
        if not blocked[c] and labels[c] == labels[near]:
            return tuple(round((v + 0.5) * CELL, 4) + 0.0 for v in c)  # type: ignore[return-value]
    return None


def pick_pipe(rng: np.random.Generator, scene: Scene, blocked, labels, n, free_end: float = 0.0,
              across: float = 0.0) -> Optional[Pipe]:
    """The room's pipe: between two wall ports in one free region (up to 100 tries), the paper's 0.1 m pipe, a
    thick one or drainage; with `free_end` that share of the pipes that are not drainage end in free space (a
    free cell's centre in the same region) instead, and with `across` that share of them run between opposite
    walls. None when no try gave one."""
    for _ in range(100):
        w0, w1 = rng.choice(4, size=2, replace=False)
        if across and rng.random() < across:
            w1 = int(w0) ^ 1  # walls 0 and 1 face each other, as 2 and 3 do
        a, b = _wall_port(rng, n, int(w0)), _wall_port(rng, n, int(w1))
        ca, cb = point_cell(a, CELL, n), point_cell(b, CELL, n)
        if blocked[ca] or blocked[cb] or labels[ca] != labels[cb]:
            continue
        u = rng.random()
        if free_end and u < 0.8 and rng.random() < free_end:
            b = _free_point(rng, n, blocked, labels, ca) or b
        if u < 0.6:
            pipe = Pipe(id="p1", start=a, end=b, diameter=0.1)
        elif u < 0.8:
            pipe = Pipe(id="p1", start=a, end=b, diameter=float(rng.choice((0.15, 0.2, 0.3))),
                        system="heating" if rng.random() < 0.5 else "water",
                        clearance=0.05 if rng.random() < 0.5 else 0.0)
        else:
            if a[2] < b[2]:
                a, b = b, a
            run = (abs(a[0] - b[0]) + abs(a[1] - b[1])) / CELL
            falls = rng.random() < 0.5 and (a[2] - b[2]) / CELL >= 2 * run * DRAIN_SLOPE + 1
            pipe = Pipe(id="p1", start=a, end=b, diameter=0.1, system="drainage",
                        min_slope=DRAIN_SLOPE if falls else None)
        if pipe.diameter > 0.1 and not _ports_fit(scene, blocked, pipe):
            continue
        return pipe
    return None


def training_room(seed: int, stage: float = 1.0, name: str = "train") -> Scene:
    """Training room `seed` at curriculum `stage` (0: sides up to 10 m; 1: up to 30 m), with one pipe."""
    from scipy import ndimage

    from ..grid import blocked_grid

    rng = np.random.default_rng([seed, 7919])
    hi = int(round(100 + (MAX_SIDE - 100) * min(max(stage, 0.0), 1.0)))
    for _ in range(50):
        n = (_side(rng, hi), _side(rng, hi), int(rng.integers(26, 46)))
        room = tuple(round(v * CELL, 4) for v in n)
        kind = rng.random()
        structure = (_structure(rng, n) if kind < 0.5 else _grid_structure(rng, n) if kind < 0.8
                     else _loose_columns(rng, n))
        beams = [int(round((o.max[2] - o.min[2]) / CELL)) for o in structure if o.kind == "beam"]
        small = min(n[0], n[1]) < 60
        cfg = GenConfig(ducts=int(rng.integers(0, 4)) if rng.random() < 0.5 else 0,
                        equipment=int(rng.integers(0, 2 + n[0] * n[1] // 2000)) if rng.random() < 0.5 else 0,
                        partitions=0 if small or rng.random() < 0.5 else int(rng.integers(1, 4)))
        obstacles = structure + _clutter(rng, n, cfg, max(beams, default=0)) + _extras(rng, n)
        scene = Scene(name=name, room=room, obstacles=tuple(obstacles), cell=CELL)  # type: ignore[arg-type]
        blocked = blocked_grid(scene)
        labels, _ = ndimage.label(~blocked)
        pipe = pick_pipe(rng, scene, blocked, labels, n)
        if pipe is not None:
            return Scene(name=name, room=room, obstacles=tuple(obstacles), pipes=(pipe,), cell=CELL)  # type: ignore
    raise RuntimeError(f"training_room({seed}, {stage}): no room with a routable pipe in 50 draws")
