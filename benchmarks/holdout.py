"""Hold-out room families: rooms no training generator draws, for measuring how a learned router generalizes.
This module lives beside the benchmarks that use it, outside the installed package: it measures the product
and is not part of it.

Training samples `pipetool.rl.rooms.training_room` (and, with `--rooms paper`, `pipetool.generate`'s
offices): single storeys of 3-30 m a side, the paper's structure or columns on a grid or off it, with
partitions with doors, ducts, equipment, loose boxes, shafts and placed pipes. This module imports neither
and shares no code with them. Each family changes what those rooms share: their scale, their topology or
their density. How far each is from training, honestly: `maze` and `risers` are topologies training never
has (a lattice of walls and slabs; several storeys); `floor50` is training's column grid at 1.7 times its
largest side and 10 M cells, so it tests scale (and the guide's coarser blocks) more than structure;
`plantroom` and `apartments` are denser and more partitioned than training's clutter and partitions,
which partly cover them.

- `maze`: a 10 m cube (100 x 100 x 100 cells) split by a lattice of thin walls and slabs into chambers of
  1-2 m, opened to one another along a random spanning tree (a perfect 3D labyrinth) plus a few loops,
  with blocks left in the chambers. The pipe crosses from a face to the opposite one, so the route winds
  through holes in walls and slabs, in all three axes; training rooms are open single storeys.
- `floor50`: a 50 m x 50 m x 4 m open-plan floor (10 M cells, 100 times a training room): a regular column
  grid of 6-9 m bays, main beams on every column line, secondary beams between, a central core and a few
  equipment boxes and ducts. The ports are at least 20 m apart on the side faces, so routes run through
  many bays under beams; training rooms are at most 30 m a side.
- `plantroom`: an 8-15 m x 6-12 m x 3.5-5 m plant room filled to 27-37 % of its volume: equipment and tall
  tanks on the floor, ducts and cable trays at two or three heights in both directions, a few columns.
  The pipe runs from a wall to another wall or to a nozzle beside a piece of equipment (an interior port);
  training's loose boxes and equipment fill far less of a room.
- `apartments`: a 20-30 m x 8-12 m x 2.8-3.2 m corridor building: a corridor along the long side with rooms
  on one or both sides, 0.1-0.2 m partitions at full height, each room with a 0.8-1.0 m x 2.1 m door to the
  corridor and some with doors to their neighbours, a dropped bulkhead along the corridor. The pipe runs
  from the corridor's end face to the outer wall of a room at the far end, so it must pass doors and the
  bulkhead; training rooms have at most three partitions across the room, each with one door.
- `risers`: a 5-9 m x 5-9 m box of three storeys, each slab pierced by one or two shafts at other places,
  beams under each slab, columns and equipment on every level. The pipe climbs from a wall of the bottom
  storey to a wall of the top one, threading the shafts; training rooms are one storey high.

Every room has one pipe, `p1` (0.1 m, default system), its ports in free cells on two different faces (or a
face and an interior point), at least MIN_APART cells apart (Manhattan) and connected through free space.
A room is a pure function of (seed, index): `np.random.default_rng([seed, index, key])` with a constant key
per family, coordinates rounded as `generate._box` does, so files are byte-identical across platforms.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Callable, Optional, Sequence

import numpy as np

from pipetool.errors import UsageError
from pipetool.scene import DEFAULT_CELL, Obstacle, Pipe, Scene

CELL = DEFAULT_CELL
MAX_ATTEMPTS = 30
"""Layouts drawn per room before giving up."""
PORT_TRIES = 300
"""Port pairs drawn per layout."""
MIN_APART = 30
"""The least Manhattan distance between the two ports, in cells (3 m)."""
DOOR_H = 21

Ijk = tuple[int, int, int]
Face = Optional[tuple[int, int]]
PortSpec = tuple[Ijk, Face]
Draw = Callable[[], Optional[tuple[PortSpec, PortSpec]]]


@dataclass(frozen=True)
class Family:
    """A family of hold-out rooms."""

    name: str
    description: str
    make: Callable[[int, int], Scene]
    rooms: int = 100


class _Boxes:
    """Obstacle boxes in cells (hi exclusive), clipped to the room; `mask` holds the cells they cover."""

    def __init__(self, n: Ijk, mask: bool = False):
        self.n = n
        self.items: list[tuple[str, Ijk, Ijk, dict]] = []
        self.mask = np.zeros(n, dtype=np.bool_) if mask else None

    def add(self, kind: str, lo: Sequence[int], hi: Sequence[int], **extra) -> None:
        lo = tuple(max(int(v), 0) for v in lo)
        hi = tuple(min(int(v), self.n[a]) for a, v in enumerate(hi))
        if any(lo[a] >= hi[a] for a in range(3)):
            return
        self.items.append((kind, lo, hi, dict(extra)))  # type: ignore[arg-type]
        if self.mask is not None:
            self.mask[lo[0]:hi[0], lo[1]:hi[1], lo[2]:hi[2]] = True

    def plane(self, kind: str, axis: int, at: tuple[int, int], mask: np.ndarray, **extra) -> None:
        """A slab normal to `axis` over cells [at[0], at[1]) of it, solid where `mask` (the other two axes,
        in order) is True."""
        u, v = (a for a in range(3) if a != axis)
        for u0, u1, v0, v1 in _rects(mask):
            lo, hi = [0, 0, 0], [0, 0, 0]
            lo[axis], hi[axis] = at
            lo[u], hi[u], lo[v], hi[v] = u0, u1, v0, v1
            self.add(kind, lo, hi, **extra)

    def obstacles(self, flip: Sequence[bool] = (False, False, False)) -> tuple[Obstacle, ...]:
        out = []
        for kind, lo, hi, extra in self.items:
            lo2 = tuple(self.n[a] - hi[a] if flip[a] else lo[a] for a in range(3))
            hi2 = tuple(self.n[a] - lo[a] if flip[a] else hi[a] for a in range(3))
            out.append(_obstacle(kind, lo2, hi2, extra))
        return tuple(out)


def _obstacle(kind: str, lo: Sequence[int], hi: Sequence[int], extra: dict) -> Obstacle:
    return Obstacle(kind, tuple(round(v * CELL, 4) + 0.0 for v in lo),  # type: ignore[arg-type]
                    tuple(round(v * CELL, 4) + 0.0 for v in hi), dict(extra))


def _rects(mask: np.ndarray) -> list[tuple[int, int, int, int]]:
    """A cover of a 2D bool mask by disjoint rectangles (u0, u1, v0, v1): each run of True cells along v
    extends over the following rows for as long as they hold exactly that run."""
    m = np.asarray(mask, dtype=np.int8)
    nu, nv = m.shape
    edges = np.diff(np.pad(m, ((0, 1), (1, 1))), axis=1)
    out = []
    open_: dict[tuple[int, int], int] = {}
    for u in range(nu + 1):
        row = edges[u]
        runs = set(zip(np.flatnonzero(row == 1).tolist(), np.flatnonzero(row == -1).tolist()))
        for r in sorted(r for r in open_ if r not in runs):
            out.append((open_.pop(r), u, *r))
        for r in sorted(runs - open_.keys()):
            open_[r] = u
    return sorted(out)


def _compose(rng: np.random.Generator, total: int, lo: int, hi: int, tlo: int, thi: int
             ) -> tuple[list[tuple[int, int]], list[tuple[int, int]]]:
    """[0, total) split into spans of lo..hi cells with walls of tlo..thi cells between: (spans, walls), each
    as [start, end) intervals in order."""
    feasible = [m for m in range(1, total // lo + 1) if m * lo + (m - 1) * tlo <= total <= m * hi + (m - 1) * thi]
    if not feasible:
        raise UsageError(f"holdout: {total} cells cannot be split into spans of {lo}-{hi}")
    m = feasible[int(rng.integers(len(feasible)))]
    t = [int(v) for v in rng.integers(tlo, thi + 1, size=m - 1)]
    while total - sum(t) > m * hi:
        t[int(rng.choice([i for i, v in enumerate(t) if v < thi]))] += 1
    while total - sum(t) < m * lo:
        t[int(rng.choice([i for i, v in enumerate(t) if v > tlo]))] -= 1
    s = [lo] * m
    for _ in range(total - sum(t) - m * lo):
        s[int(rng.choice([i for i, v in enumerate(s) if v < hi]))] += 1
    spans, walls, pos = [], [], 0
    for i in range(m):
        spans.append((pos, pos + s[i]))
        pos += s[i]
        if i < m - 1:
            walls.append((pos, pos + t[i]))
            pos += t[i]
    return spans, walls


def _face_port(n: Ijk, face: tuple[int, int], u: int, v: int) -> PortSpec:
    """The port on `face` (axis, side) at the cell whose other two coordinates, in order, are u and v."""
    axis, side = face
    ijk = [0, 0, 0]
    ijk[axis] = 0 if side == 0 else n[axis] - 1
    ijk[[a for a in range(3) if a != axis][0]] = u
    ijk[[a for a in range(3) if a != axis][1]] = v
    return tuple(ijk), face  # type: ignore[return-value]


def _wall_draw(rng: np.random.Generator, n: Ijk, face: tuple[int, int], zlo: int, zhi: int) -> PortSpec:
    """A port on a side face (axis 0 or 1) at height zlo..zhi (cells), away from the face's edges."""
    other = 1 - face[0]
    return _face_port(n, face, int(rng.integers(1, n[other] - 1)), int(rng.integers(zlo, zhi + 1)))


def _point(port: PortSpec, n: Ijk) -> tuple[float, float, float]:
    ijk, face = port
    p = [(c + 0.5) * CELL for c in ijk]
    if face is not None:
        p[face[0]] = 0.0 if face[1] == 0 else n[face[0]] * CELL
    return tuple(round(v, 4) + 0.0 for v in p)  # type: ignore[return-value]


def _flip_port(port: PortSpec, n: Ijk, flip: Sequence[bool]) -> PortSpec:
    ijk, face = port
    out = tuple(n[a] - 1 - ijk[a] if flip[a] else ijk[a] for a in range(3))
    if face is not None and flip[face[0]]:
        face = (face[0], 1 - face[1])
    return out, face  # type: ignore[return-value]


def _clear(blocked: np.ndarray, port: PortSpec) -> bool:
    """The port's cell is free, and for a face port so is the next cell inwards (where its route begins)."""
    ijk, face = port
    if blocked[ijk]:
        return False
    if face is None:
        return True
    nxt = list(ijk)
    nxt[face[0]] += 1 if face[1] == 0 else -1
    return 0 <= nxt[face[0]] < blocked.shape[face[0]] and not blocked[tuple(nxt)]


def _with_pipe(name: str, boxes: _Boxes, draw: Draw, min_apart: int = MIN_APART,
               flip: Sequence[bool] = (False, False, False)) -> Optional[Scene]:
    """The layout as a scene with one pipe between a pair of ports from `draw` (in the unflipped frame):
    both clear, at least min_apart apart and connected through free cells; None if PORT_TRIES pairs fail."""
    from scipy import ndimage

    from pipetool.grid import blocked_grid  # numba; imported here so that importing this module stays fast

    n = boxes.n
    scene = Scene(name=name, room=tuple(round(v * CELL, 4) + 0.0 for v in n),  # type: ignore[arg-type]
                  obstacles=boxes.obstacles(flip), cell=CELL)
    blocked = blocked_grid(scene)
    labels = None
    for _ in range(PORT_TRIES):
        pair = draw()
        if pair is None:
            continue
        a, b = (_flip_port(p, n, flip) for p in pair)
        if a[0] == b[0] or sum(abs(u - v) for u, v in zip(a[0], b[0])) < min_apart:
            continue
        if a[1] is not None and a[1] == b[1]:
            continue
        if not (_clear(blocked, a) and _clear(blocked, b)):
            continue
        if labels is None:
            labels, _ = ndimage.label(~blocked)
        if labels[a[0]] != labels[b[0]]:
            continue
        return replace(scene, pipes=(Pipe(id="p1", start=_point(a, n), end=_point(b, n), diameter=0.1),))
    return None


def _attempts(family: str, seed: int, index: int, key: int, layout: Callable[[np.random.Generator, str],
                                                                             Optional[Scene]]) -> Scene:
    rng = np.random.default_rng([seed, index, key])
    name = f"{family}_{index:04d}"
    for _ in range(MAX_ATTEMPTS):
        scene = layout(rng, name)
        if scene is not None:
            return scene
    raise UsageError(f"holdout: {family} room {index} of seed {seed}: no layout with clear, connected ports in "
                     f"{MAX_ATTEMPTS} attempts")


# --- maze -------------------------------------------------------------------------------------------------

def _maze_layout(rng: np.random.Generator, name: str) -> Optional[Scene]:
    n: Ijk = (100, 100, 100)
    split = [_compose(rng, n[a], 10, 20, 1, 2) for a in range(3)]
    spans = [s for s, _ in split]
    walls = [w for _, w in split]
    dims = tuple(len(s) for s in spans)
    chambers = list(np.ndindex(*dims))
    where = {c: i for i, c in enumerate(chambers)}
    edges = [(c, axis) for c in chambers for axis in range(3) if c[axis] < dims[axis] - 1]
    parent = list(range(len(chambers)))

    def root(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    loops = float(rng.uniform(0.03, 0.1))
    holes: dict[tuple[int, int], list[tuple[int, int, int, int]]] = {}
    for e in rng.permutation(len(edges)):
        c, axis = edges[int(e)]
        d = tuple(c[a] + (1 if a == axis else 0) for a in range(3))
        ra, rb = root(where[c]), root(where[d])
        if ra != rb:
            parent[ra] = rb
        elif rng.random() >= loops:
            continue
        u, v = (a for a in range(3) if a != axis)
        cut = []
        for a in (u, v):
            s0, s1 = spans[a][c[a]]
            size = int(rng.integers(3, min(8, s1 - s0 - 2) + 1))
            at = int(rng.integers(s0 + 1, s1 - size))
            cut += [at, at + size]
        holes.setdefault((axis, c[axis]), []).append(tuple(cut))  # type: ignore[arg-type]
    boxes = _Boxes(n)
    for axis in range(3):
        u, v = (a for a in range(3) if a != axis)
        for w, at in enumerate(walls[axis]):
            mask = np.ones((n[u], n[v]), dtype=np.bool_)
            for u0, u1, v0, v1 in holes.get((axis, w), ()):
                mask[u0:u1, v0:v1] = False
            boxes.plane("slab" if axis == 2 else "wall", axis, at, mask)
    for _ in range(int(rng.integers(len(chambers) // 4, len(chambers) // 2 + 1))):
        c = chambers[int(rng.integers(len(chambers)))]
        lo, hi = [], []
        for a in range(3):
            s0, s1 = spans[a][c[a]]
            size = int(rng.integers(3, min(8, s1 - s0 - 2) + 1))
            at = int(rng.integers(s0, s1 - size + 1))
            lo.append(at)
            hi.append(at + size)
        boxes.add("other", lo, hi)
    axis = int(rng.integers(3))

    def draw() -> tuple[PortSpec, PortSpec]:
        u, v = (int(x) for x in rng.integers(1, 99, size=2))
        p, q = (int(x) for x in rng.integers(1, 99, size=2))
        return _face_port(n, (axis, 0), u, v), _face_port(n, (axis, 1), p, q)

    return _with_pipe(name, boxes, draw, min_apart=n[axis] - 1)


def maze_room(seed: int, index: int) -> Scene:
    """A 100-cell cube labyrinth; the pipe crosses it between opposite faces."""
    return _attempts("maze", seed, index, 0x6D617A65, _maze_layout)


# --- floor50 ----------------------------------------------------------------------------------------------

def _floor50_layout(rng: np.random.Generator, name: str) -> Optional[Scene]:
    n: Ijk = (500, 500, 40)
    nz = n[2]
    boxes = _Boxes(n)
    lines = []
    for a in range(2):
        bay = int(rng.integers(60, 91))
        count = n[a] // bay
        off = (n[a] - count * bay) // 2
        lines.append([off + i * bay for i in range(count + 1)])
    side = int(rng.integers(4, 7))
    for x in lines[0]:
        for y in lines[1]:
            boxes.add("column", (x - side // 2, y - side // 2, 0), (x - side // 2 + side, y - side // 2 + side, nz))
    md, mw = int(rng.integers(6, 9)), int(rng.integers(3, 6))
    sd, sw = int(rng.integers(4, md)), int(rng.integers(2, mw))
    for a in range(2):
        for p in lines[a]:
            lo, hi = [0, 0, nz - md], [n[0], n[1], nz]
            lo[a], hi[a] = p - mw // 2, p - mw // 2 + mw
            boxes.add("beam", lo, hi, role="main")
    a = int(rng.integers(2))
    per_bay = int(rng.integers(1, 4))
    for p, q in zip(lines[a], lines[a][1:]):
        for k in range(1, per_bay + 1):
            at = p + (q - p) * k // (per_bay + 1) - sw // 2
            lo, hi = [0, 0, nz - sd], [n[0], n[1], nz]
            lo[a], hi[a] = at, at + sw
            boxes.add("beam", lo, hi, role="secondary")
    cx, cy = int(rng.integers(80, 141)), int(rng.integers(60, 101))
    x0 = 250 - cx // 2 + int(rng.integers(-40, 41))
    y0 = 250 - cy // 2 + int(rng.integers(-40, 41))
    if rng.random() < 0.5:
        gap = int(rng.integers(15, 26))
        a = int(rng.integers(2))
        size = (cx, cy)[a]
        cut = int(rng.integers(size // 4, size - size // 4 - gap + 1))
        for s0, s1 in ((0, cut), (cut + gap, size)):
            lo, hi = [x0, y0, 0], [x0 + cx, y0 + cy, nz]
            lo[a], hi[a] = (x0, y0)[a] + s0, (x0, y0)[a] + s1
            boxes.add("wall", lo, hi, role="core")
    else:
        boxes.add("wall", (x0, y0, 0), (x0 + cx, y0 + cy, nz), role="core")
    for _ in range(int(rng.integers(4, 11))):
        sx, sy, sz = int(rng.integers(10, 31)), int(rng.integers(10, 31)), int(rng.integers(10, 26))
        x, y = int(rng.integers(0, n[0] - sx + 1)), int(rng.integers(0, n[1] - sy + 1))
        boxes.add("equipment", (x, y, 0), (x + sx, y + sy, sz))
    for _ in range(int(rng.integers(0, 3))):
        a = int(rng.integers(2))
        w, h = int(rng.integers(6, 15)), int(rng.integers(4, 8))
        a0 = int(rng.integers(0, n[a] // 3))
        a1 = int(rng.integers(2 * n[a] // 3, n[a] + 1))
        c0 = int(rng.integers(0, n[1 - a] - w + 1))
        top = nz - md - int(rng.integers(0, 3))
        lo, hi = [0, 0, top - h], [0, 0, top]
        lo[a], hi[a], lo[1 - a], hi[1 - a] = a0, a1, c0, c0 + w
        boxes.add("duct", lo, hi)

    def draw() -> tuple[PortSpec, PortSpec]:
        w0, w1 = (int(w) for w in rng.choice(4, size=2, replace=False))
        return (_wall_draw(rng, n, (w0 // 2, w0 % 2), 2, nz - 3),
                _wall_draw(rng, n, (w1 // 2, w1 % 2), 2, nz - 3))

    return _with_pipe(name, boxes, draw, min_apart=200)


def floor50_room(seed: int, index: int) -> Scene:
    """A 50 m x 50 m x 4 m open-plan floor; ports at least 20 m apart on two side faces."""
    return _attempts("floor50", seed, index, 0x666C3530, _floor50_layout)


# --- plantroom --------------------------------------------------------------------------------------------

def _plantroom_layout(rng: np.random.Generator, name: str) -> Optional[Scene]:
    n: Ijk = (int(rng.integers(80, 151)), int(rng.integers(60, 121)), int(rng.integers(35, 51)))
    nx, ny, nz = n
    boxes = _Boxes(n, mask=True)
    target = float(rng.uniform(0.27, 0.37))
    for _ in range(int(rng.integers(2, 5))):
        s = int(rng.integers(3, 6))
        x, y = int(rng.integers(0, nx - s + 1)), int(rng.integers(0, ny - s + 1))
        boxes.add("column", (x, y, 0), (x + s, y + s, nz))
    levels = int(rng.integers(2, 4))
    band = nz - int(0.55 * nz)
    first = int(rng.integers(2))
    for lv in range(levels):
        top = nz - lv * band // levels - int(rng.integers(0, 2))
        for _ in range(int(rng.integers(2, 5))):
            a = (first + lv) % 2 if rng.random() < 0.75 else 1 - (first + lv) % 2
            if rng.random() < 0.6:
                w, h, role = int(rng.integers(4, 13)), int(rng.integers(3, 8)), "duct"
            else:
                w, h, role = int(rng.integers(3, 7)), int(rng.integers(1, 3)), "tray"
            a0 = int(rng.integers(0, n[a] // 4 + 1))
            a1 = int(rng.integers(3 * n[a] // 4, n[a] + 1))
            c0 = int(rng.integers(0, n[1 - a] - w + 1))
            lo, hi = [0, 0, top - h], [0, 0, top]
            lo[a], hi[a], lo[1 - a], hi[1 - a] = a0, a1, c0, c0 + w
            boxes.add("duct", lo, hi, role=role)
    units: list[tuple[Ijk, Ijk]] = []
    for _ in range(400):
        if boxes.mask.mean() >= target:  # type: ignore[union-attr]
            break
        if rng.random() < 0.2:
            s = int(rng.integers(8, 21))
            sx, sy, sz = s, s + int(rng.integers(-2, 3)), int(rng.integers(int(0.6 * nz), nz - 3))
            extra = {"role": "tank"}
        else:
            sx, sy, sz = int(rng.integers(6, 31)), int(rng.integers(6, 26)), int(rng.integers(6, 23))
            extra = {}
        if sx > nx - 2 or sy > ny - 2:
            continue
        x, y = int(rng.integers(0, nx - sx + 1)), int(rng.integers(0, ny - sy + 1))
        boxes.add("equipment", (x, y, 0), (x + sx, y + sy, sz), **extra)
        units.append(((x, y, 0), (x + sx, y + sy, sz)))
    else:
        return None

    def draw() -> Optional[tuple[PortSpec, PortSpec]]:
        w0 = int(rng.integers(4))
        a = _wall_draw(rng, n, (w0 // 2, w0 % 2), 2, nz - 3)
        if rng.random() < 0.5 or not units:
            w1 = int(rng.choice([w for w in range(4) if w != w0]))
            return a, _wall_draw(rng, n, (w1 // 2, w1 % 2), 2, nz - 3)
        lo, hi = units[int(rng.integers(len(units)))]
        s = int(rng.integers(4))
        ax = s // 2
        ijk = [int(rng.integers(lo[k], hi[k])) for k in range(3)]
        ijk[ax] = lo[ax] - 1 if s % 2 == 0 else hi[ax]
        if not 0 <= ijk[ax] < n[ax]:
            return None
        return a, (tuple(ijk), None)  # type: ignore[return-value]

    return _with_pipe(name, boxes, draw)


def plantroom_room(seed: int, index: int) -> Scene:
    """A crowded plant room; the pipe from a wall to another wall or to an equipment nozzle."""
    return _attempts("plantroom", seed, index, 0x706C6E74, _plantroom_layout)


# --- apartments -------------------------------------------------------------------------------------------

def _partition(boxes: _Boxes, axis: int, at: tuple[int, int], span: tuple[int, int], door: Optional[int],
               dw: int, nz: int) -> None:
    """A full-height partition normal to `axis` over [at) of it and [span) along the other side axis, with a
    door of width dw from `door` (None: no door), DOOR_H cells high."""
    mask = np.ones((span[1] - span[0], nz), dtype=np.bool_)
    if door is not None:
        mask[door - span[0]:door - span[0] + dw, :DOOR_H] = False
    other = 1 - axis
    for u0, u1, v0, v1 in _rects(mask):
        lo, hi = [0, 0, v0], [0, 0, v1]
        lo[axis], hi[axis] = at
        lo[other], hi[other] = span[0] + u0, span[0] + u1
        boxes.add("wall", lo, hi, role="partition")


def _apartments_layout(rng: np.random.Generator, name: str) -> Optional[Scene]:
    n: Ijk = (int(rng.integers(200, 301)), int(rng.integers(80, 121)), int(rng.integers(28, 33)))
    nx, ny, nz = n
    boxes = _Boxes(n)
    t = int(rng.integers(1, 3))
    cw = int(rng.integers(14, 21))
    if ny >= 90 and rng.random() < 0.6:
        c0 = int(rng.integers(30 + t, ny - cw - t - 30 + 1))
        strips = [((0, c0 - t), (c0 - t, c0), 0), ((c0 + cw + t, ny), (c0 + cw, c0 + cw + t), 1)]
    else:
        c0 = 0
        strips = [((cw + t, ny), (cw, cw + t), 1)]
    ends = []
    for (s0, s1), wall, facade in strips:
        rooms, parts = _compose(rng, nx, 30, 50, t, t)
        doors: list[tuple[int, int]] = []
        for r0, r1 in rooms:
            dw = int(rng.integers(8, 11))
            doors.append((int(rng.integers(r0 + 2, r1 - dw - 1)), dw))
        mask = np.ones((nx, nz), dtype=np.bool_)
        for d0, dw in doors:
            mask[d0:d0 + dw, :DOOR_H] = False
        for u0, u1, v0, v1 in _rects(mask):
            boxes.add("wall", (u0, wall[0], v0), (u1, wall[1], v1), role="partition")
        for p in parts:
            dw = int(rng.integers(8, 11))
            door = int(rng.integers(s0 + 2, s1 - dw - 1)) if rng.random() < 0.5 else None
            _partition(boxes, 0, p, (s0, s1), door, dw, nz)
        for r0, r1 in rooms:
            for _ in range(int(rng.integers(0, 3))):
                sx, sy, sz = int(rng.integers(5, 21)), int(rng.integers(5, 11)), int(rng.integers(8, 21))
                if sx > r1 - r0 - 4 or sy > s1 - s0 - 16:
                    continue
                x = int(rng.integers(r0, r1 - sx + 1))
                y = s0 if facade == 0 else s1 - sy
                boxes.add("equipment", (x, y, 0), (x + sx, y + sy, sz), role="furniture")
        ends.append(((s0, s1), rooms[-1], facade))
    bd = int(rng.integers(3, 7))
    bw = int(rng.integers(6, cw + 1))
    b0 = c0 + int(rng.integers(0, cw - bw + 1))
    boxes.add("beam", (0, b0, nz - bd), (nx, b0 + bw, nz), role="bulkhead")
    flip = (bool(rng.random() < 0.5), bool(rng.random() < 0.5), False)

    def draw() -> tuple[PortSpec, PortSpec]:
        a = _face_port(n, (0, 0), int(rng.integers(c0 + 1, c0 + cw - 1)), int(rng.integers(2, nz - 2)))
        (s0, s1), (r0, r1), facade = ends[int(rng.integers(len(ends)))]
        z = int(rng.integers(2, nz - 2))
        if rng.random() < 0.7:
            b = _face_port(n, (1, facade), int(rng.integers(r0 + 1, r1 - 1)), z)
        else:
            b = _face_port(n, (0, 1), int(rng.integers(max(s0, 1), min(s1, ny - 1))), z)
        return a, b

    return _with_pipe(name, boxes, draw, flip=flip)


def apartments_room(seed: int, index: int) -> Scene:
    """A corridor building; the pipe from the corridor's end face to the outer wall of a far-end room."""
    return _attempts("apartments", seed, index, 0x61707473, _apartments_layout)


# --- risers -----------------------------------------------------------------------------------------------

def _risers_layout(rng: np.random.Generator, name: str) -> Optional[Scene]:
    nx, ny = int(rng.integers(50, 91)), int(rng.integers(50, 91))
    heights = [int(h) for h in rng.integers(30, 41, size=3)]
    st = int(rng.integers(2, 4))
    floors = [0, heights[0] + st, heights[0] + heights[1] + 2 * st]
    n: Ijk = (nx, ny, floors[2] + heights[2])
    boxes = _Boxes(n)
    for _ in range(int(rng.integers(0, 5))):
        s = int(rng.integers(3, 6))
        x, y = int(rng.integers(s, nx - 2 * s + 1)), int(rng.integers(s, ny - 2 * s + 1))
        boxes.add("column", (x, y, 0), (x + s, y + s, n[2]))
    for lv in (1, 2):
        mask = np.ones((nx, ny), dtype=np.bool_)
        for _ in range(int(rng.integers(1, 3))):
            sx, sy = int(rng.integers(6, 15)), int(rng.integers(6, 15))
            x, y = int(rng.integers(3, nx - sx - 2)), int(rng.integers(3, ny - sy - 2))
            mask[x:x + sx, y:y + sy] = False
        boxes.plane("slab", 2, (floors[lv] - st, floors[lv]), mask)
    for lv in range(3):
        top = floors[lv] + heights[lv]
        for a in range(2):
            for _ in range(int(rng.integers(1, 3))):
                d, w = int(rng.integers(4, 7)), int(rng.integers(3, 5))
                at = int(rng.integers(0, n[1 - a] - w + 1))
                lo, hi = [0, 0, top - d], [nx, ny, top]
                lo[1 - a], hi[1 - a] = at, at + w
                boxes.add("beam", lo, hi)
        for _ in range(int(rng.integers(2, 6))):
            sx, sy, sz = int(rng.integers(8, 26)), int(rng.integers(8, 26)), int(rng.integers(6, 19))
            x, y = int(rng.integers(0, nx - sx + 1)), int(rng.integers(0, ny - sy + 1))
            boxes.add("equipment", (x, y, floors[lv]), (x + sx, y + sy, floors[lv] + sz))

    def draw() -> tuple[PortSpec, PortSpec]:
        w0, w1 = (int(w) for w in rng.choice(4, size=2, replace=False))
        return (_wall_draw(rng, n, (w0 // 2, w0 % 2), 2, heights[0] - 8),
                _wall_draw(rng, n, (w1 // 2, w1 % 2), floors[2] + 2, n[2] - 8))

    return _with_pipe(name, boxes, draw)


def risers_room(seed: int, index: int) -> Scene:
    """A three-storey riser box; the pipe from the bottom storey to the top one through the shafts."""
    return _attempts("risers", seed, index, 0x72737273, _risers_layout)


FAMILIES: dict[str, Family] = {f.name: f for f in (
    Family("maze", "10 m cube labyrinth (100^3 cells): thin walls and slabs around 1-2 m chambers joined by "
           "holes along a random spanning tree; pipe between opposite faces", maze_room),
    Family("floor50", "50 x 50 x 4 m open-plan floor: 6-9 m column grid, main and secondary beams, central "
           "core, equipment; ports >= 20 m apart on side faces", floor50_room),
    Family("plantroom", "8-15 x 6-12 x 3.5-5 m plant room, 27-37 % blocked: equipment, tanks, ducts and trays "
           "at 2-3 heights, columns; wall to wall or to an equipment nozzle", plantroom_room),
    Family("apartments", "20-30 x 8-12 x 2.8-3.2 m corridor building: rooms behind partitions with doors, "
           "corridor bulkhead; corridor end face to a far-end room's outer wall", apartments_room),
    Family("risers", "5-9 x 5-9 m three-storey riser box: slabs pierced by shafts at different places, beams, "
           "equipment; bottom storey wall to top storey wall", risers_room),
)}


def holdout_room(family: str, seed: int, index: int) -> Scene:
    """Room `index` of hold-out `family` in series `seed`."""
    f = FAMILIES.get(family)
    if f is None:
        raise UsageError(f"unknown family {family!r}; choose from {', '.join(FAMILIES)}")
    return f.make(seed, index)
