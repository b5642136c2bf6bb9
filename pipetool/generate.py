"""Random rooms after the paper's rules (pure: a seed in, a Scene out)."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Optional

import numpy as np

from .errors import UsageError
from .scene import DEFAULT_CELL, Obstacle, Pipe, Scene, point_cell

CELL = DEFAULT_CELL
MAX_ATTEMPTS = 50
#: With --pipes K > 1: systems drawn from this list (so about a quarter drainage) and diameters in metres.
MIXED_SYSTEMS = ("drainage", "water", "heating", "sprinkler", "drainage", "gas", "cable", "water")
MIXED_DIAMETERS = (0.1, 0.1, 0.15, 0.2, 0.3)
#: Generated drainage gets this min_slope (1 %) when its ports are far enough apart in height.
DRAIN_SLOPE = 0.01


@dataclass(frozen=True)
class GenConfig:
    pipes: int = 1
    """Pipes per room, with ports on two different walls. One is the paper's 0.1 m pipe; with more, systems
    and diameters are mixed (about a quarter drainage, starting at the higher port and with drain_slope as
    its min_slope where the ports' heights allow it; heating keeps 0.05 m clearance for its insulation)."""
    ducts: int = 0
    """Ducts hung under the beams, running along x or y."""
    equipment: int = 0
    """Boxes standing on the floor."""
    partitions: int = 0
    """Full-height partition walls across the room, each with a door opening."""
    size: Optional[tuple[float, float, float]] = None
    """A fixed room size in metres (multiples of 0.1 m) instead of the paper's random 5-10 x 5-10 x 2.8-4 m."""
    drain_slope: Optional[float] = DRAIN_SLOPE
    """With several pipes: the min_slope of drainage whose ports leave height for it; None for none. The
    rooms are otherwise the same."""
    networks: int = 0
    """Branched networks per room, besides the pipes: a water network from a wall to fixtures on the walls,
    a sprinkler line from a wall to heads under the ceiling, or drainage from inlets above the floor to an
    outlet low on a wall, in turn."""
    terminals: int = 4
    """Terminals per network (2 to 64)."""
    network_systems: tuple[str, ...] = ("water", "sprinkler", "drainage")
    """The networks' systems, in turn."""


def _box(kind: str, lo, hi, **extra) -> Obstacle:
    # lo, hi in cells; metres rounded so that the files are byte-identical across platforms.
    return Obstacle(kind, tuple(round(v * CELL, 4) + 0.0 for v in lo), tuple(round(v * CELL, 4) + 0.0 for v in hi),
                    dict(extra))


def _structure(rng: np.random.Generator, n: tuple[int, int, int]) -> list[Obstacle]:
    nx, ny, nz = n
    obs: list[Obstacle] = []
    cw = int(rng.integers(4, 8))                      # column side, 0.4-0.7 m
    md, mw = int(rng.integers(6, 9)), int(rng.integers(3, 5))   # main beam depth 0.6-0.8 m, width 0.3-0.4 m
    sd, sw = int(rng.integers(3, md - 1)), int(rng.integers(2, mw))  # secondary: shallower and narrower
    # Column lines: the walls, plus a middle line on a side longer than 7 m.
    lines = []
    for axis, size in ((0, nx), (1, ny)):
        mids = [int(rng.integers(size // 2 - 5, size // 2 + 6))] if size > 70 else []
        lines.append(mids)
    xs = [0, nx - cw] + [m - cw // 2 for m in lines[0]]
    ys = [0, ny - cw] + [m - cw // 2 for m in lines[1]]
    for x in xs:
        for y in ys:
            interior = 0 < x < nx - cw and 0 < y < ny - cw
            if interior and rng.random() < 0.5:
                continue
            obs.append(_box("column", (x, y, 0), (x + cw, y + cw, nz)))
    # Main beams along the walls and the middle column lines, under the ceiling.
    obs.append(_box("beam", (0, 0, nz - md), (nx, mw, nz), role="main"))
    obs.append(_box("beam", (0, ny - mw, nz - md), (nx, ny, nz), role="main"))
    obs.append(_box("beam", (0, 0, nz - md), (mw, ny, nz), role="main"))
    obs.append(_box("beam", (nx - mw, 0, nz - md), (nx, ny, nz), role="main"))
    for m in lines[0]:
        obs.append(_box("beam", (m - mw // 2, 0, nz - md), (m - mw // 2 + mw, ny, nz), role="main"))
    for m in lines[1]:
        obs.append(_box("beam", (0, m - mw // 2, nz - md), (nx, m - mw // 2 + mw, nz), role="main"))
    # Secondary beams, parallel to one axis, every 2-3.5 m.
    axis = int(rng.integers(0, 2))
    span = (nx, ny)[axis]
    other = (ny, nx)[axis]
    pos = int(rng.integers(20, 36))
    while pos < span - 10:
        lo, hi = [0, 0, nz - sd], [0, 0, nz]
        lo[axis], hi[axis] = pos, pos + sw
        lo[1 - axis], hi[1 - axis] = 0, other
        obs.append(_box("beam", lo, hi, role="secondary"))
        pos += int(rng.integers(20, 36))
    return obs


def _clutter(rng: np.random.Generator, n: tuple[int, int, int], cfg: GenConfig, under: int) -> list[Obstacle]:
    nx, ny, nz = n
    obs: list[Obstacle] = []
    for _ in range(cfg.ducts):
        axis = int(rng.integers(0, 2))
        w, h = int(rng.integers(4, 11)), int(rng.integers(3, 7))
        length = (nx, ny)[axis]
        a0 = int(rng.integers(0, length // 2))
        a1 = int(rng.integers(a0 + length // 2, length + 1))
        c0 = int(rng.integers(0, (ny, nx)[axis] - w))
        top = nz - under - int(rng.integers(0, 3))
        lo, hi = [0, 0, top - h], [0, 0, top]
        lo[axis], hi[axis] = a0, a1
        lo[1 - axis], hi[1 - axis] = c0, c0 + w
        obs.append(_box("duct", lo, hi))
    for _ in range(cfg.equipment):
        sx, sy, sz = (int(v) for v in rng.integers(5, 16, size=3))
        x, y = int(rng.integers(0, nx - sx)), int(rng.integers(0, ny - sy))
        obs.append(_box("equipment", (x, y, 0), (x + sx, y + sy, sz)))
    for _ in range(cfg.partitions):
        axis = int(rng.integers(0, 2))  # the partition is normal to this axis
        size = (nx, ny)[axis]
        other = (ny, nx)[axis]
        t = int(rng.integers(1, 3))
        p = int(rng.integers(size // 4, 3 * size // 4))
        door_w = int(rng.integers(8, 16))
        door_at = int(rng.integers(5, other - door_w - 5))
        door_h = min(21, nz - 1)
        for lo_o, hi_o, z0 in ((0, door_at, 0), (door_at + door_w, other, 0), (door_at, door_at + door_w, door_h)):
            if hi_o <= lo_o:
                continue
            lo, hi = [0, 0, z0], [0, 0, nz]
            lo[axis], hi[axis] = p, p + t
            lo[1 - axis], hi[1 - axis] = lo_o, hi_o
            obs.append(_box("wall", lo, hi, role="partition"))
    return obs


def _wall_port(rng: np.random.Generator, n: tuple[int, int, int], wall: int) -> tuple[float, float, float]:
    """A point on one of the four walls (0: x=0, 1: x=X, 2: y=0, 3: y=Y), at a cell centre of that face."""
    axis, side = wall // 2, wall % 2
    other = 1 - axis
    p = [0.0, 0.0, 0.0]
    p[axis] = 0.0 if side == 0 else n[axis] * CELL
    p[other] = (int(rng.integers(1, n[other] - 1)) + 0.5) * CELL
    p[2] = (int(rng.integers(2, n[2] - 2)) + 0.5) * CELL
    return tuple(round(v, 4) + 0.0 for v in p)  # type: ignore[return-value]


def _ports_fit(scene: Scene, blocked, pipe: Pipe) -> bool:
    """True when the pipe's body, with its clearance, fits the obstacles at both of its ports."""
    from .grid import pipe_ports
    from .occupancy import footprint, forbidden_cells

    one = Scene(scene.name, scene.room, scene.obstacles, (pipe,), scene.cell)
    ports = pipe_ports(one, pipe)
    forbidden = forbidden_cells(blocked, footprint(pipe, scene.cell), ports, [])
    return not (forbidden[ports[0].ijk] or forbidden[ports[1].ijk])


def _ports_joined(scene: Scene, blocked, pipe: Pipe, cache: dict) -> bool:
    """True when the pipe's ports lie in one free region of the grid grown for its body and clearance, so that
    it has a route alone (ignoring drainage's rules): not only on the bare grid, whose gaps may be too narrow
    for the body. A face port's cell lies in its wall's grown band, which the router carves open near the port
    (occupancy.carve): its regions are those its carved neighbourhood reaches. `cache` keeps each footprint's
    grown grid and labelled regions (one labelling of the storey per footprint)."""
    from scipy import ndimage

    from .grid import pipe_ports, scene_supports
    from .occupancy import carve, footprint, grown_parts

    fp = footprint(pipe, scene.cell)
    if fp not in cache:
        if fp.k == 1 and fp.gap == 0:
            grown = None
            forbidden = blocked
        else:
            support, faces = scene_supports(scene)
            grown = grown_parts(blocked, fp, support & blocked, faces)
            forbidden = grown.forbidden
        cache[fp] = (grown, ndimage.label(~forbidden)[0])
    grown, labels = cache[fp]
    one = Scene(scene.name, scene.room, scene.obstacles, (pipe,), scene.cell)
    regions = []
    for port in pipe_ports(one, pipe):
        if grown is None or port.face is None:
            regions.append({int(labels[port.ijk])} - {0})
            continue
        forbidden, _, boxes = carve(grown, fp, (port,))
        lo, hi = boxes[0]
        box = tuple(slice(max(0, a - 1), min(n, b + 1)) for a, b, n in zip(lo, hi, labels.shape))
        near, _ = ndimage.label(~forbidden[box])
        at = near[tuple(c - s.start for c, s in zip(port.ijk, box))]
        regions.append(set(np.unique(labels[box][near == at]).tolist()) - {0} if at else set())
    return bool(regions[0] & regions[1])


def room_files(seed: int, indices, cfg: GenConfig, prefix: str):
    """(name, scene file text) of each room index of the series `seed`, named PREFIX_0000 and so on: what
    `pipetool gen` writes, locally or from Ray tasks."""
    from .scene import dump_scene

    for i in indices:
        name = f"{prefix}_{i:04d}"
        yield name, dump_scene(generate_room(seed, i, cfg, name=name))


def generate_room(seed: int, index: int, cfg: GenConfig = GenConfig(), name: str | None = None) -> Scene:
    """Room `index` of the series `seed`: the same pair always gives the same room, whatever n is."""
    from scipy import ndimage

    from .grid import blocked_grid  # numba; imported here so that `pipetool --help` starts fast

    rng = np.random.default_rng([seed, index])
    name = name or f"room_{index:04d}"
    for _ in range(MAX_ATTEMPTS):
        if cfg.size is None:
            n = (int(rng.integers(50, 101)), int(rng.integers(50, 101)), int(rng.integers(28, 41)))
        else:
            n = tuple(int(round(v / CELL)) for v in cfg.size)  # type: ignore[assignment]
        room = tuple(round(v * CELL, 4) for v in n)
        structure = _structure(rng, n)
        deepest = max(int(round((o.max[2] - o.min[2]) / CELL)) for o in structure
                      if o.kind == "beam" and o.extra.get("role") == "main")
        obstacles = structure + _clutter(rng, n, cfg, deepest)
        scene = Scene(name=name, room=room, obstacles=tuple(obstacles), cell=CELL)  # type: ignore[arg-type]
        blocked = blocked_grid(scene)
        labels, _ = ndimage.label(~blocked)
        pipes: list[Pipe] = []
        used: set = set()
        for k in range(cfg.pipes):
            for _ in range(200):
                w0, w1 = rng.choice(4, size=2, replace=False)
                a, b = _wall_port(rng, n, int(w0)), _wall_port(rng, n, int(w1))
                ca, cb = point_cell(a, CELL, n), point_cell(b, CELL, n)
                if blocked[ca] or blocked[cb] or ca in used or cb in used or labels[ca] != labels[cb]:
                    continue
                if cfg.pipes == 1:  # the paper's rooms: one 0.1 m pipe
                    used.update((ca, cb))
                    pipes.append(Pipe(id=f"p{k + 1}", start=a, end=b, diameter=0.1))
                    break
                if any(max(abs(u - v) for u, v in zip(c, o)) < 4 for c in (ca, cb) for o in used):
                    continue  # room around each port for thick pipes
                system = str(rng.choice(MIXED_SYSTEMS))
                diameter = float(rng.choice(MIXED_DIAMETERS))
                if system == "drainage" and a[2] < b[2]:
                    a, b = b, a  # drainage flows down: start at the higher port
                # Drainage falls at least drain_slope where the ports leave height for it, with room to spare.
                run = (abs(a[0] - b[0]) + abs(a[1] - b[1])) / CELL
                ds = cfg.drain_slope
                falls = system == "drainage" and ds is not None and (a[2] - b[2]) / CELL >= 2 * run * ds + 1
                slope = ds if falls else None
                pipe = Pipe(id=f"p{k + 1}", start=a, end=b, diameter=diameter, system=system,
                            clearance=0.05 if system == "heating" else 0.0, min_slope=slope)
                if not _ports_fit(scene, blocked, pipe):
                    continue
                used.update((ca, cb))
                pipes.append(pipe)
                break
            else:
                break
        for k in range(cfg.networks):
            net = _network(rng, n, blocked, labels, used, k, cfg.terminals,
                           cfg.network_systems[k % len(cfg.network_systems)])
            if net is None:
                break
            pipes.append(net)
        if len(pipes) == cfg.pipes + cfg.networks:
            return Scene(name=name, room=room, obstacles=tuple(obstacles), pipes=tuple(pipes), cell=CELL)  # type: ignore
    what = f"{cfg.pipes} pipe(s)" + (f" and {cfg.networks} network(s) of {cfg.terminals} terminals"
                                     if cfg.networks else "")
    raise UsageError(f"gen: could not place {what} with distinct, connected ports in {MAX_ATTEMPTS} rooms; ask "
                     f"for fewer pipes or terminals, or less clutter")


def _free_point(rng, n, blocked, used, zlo: int, zhi: int, dz: int, tries: int = 400):
    """A free cell's centre (x, y, z in metres) with z between zlo and zhi (cells) and the cell dz above it
    free too (where its pipe comes from), away from used cells."""
    for _ in range(tries):
        c = (int(rng.integers(2, n[0] - 2)), int(rng.integers(2, n[1] - 2)), int(rng.integers(zlo, zhi + 1)))
        if blocked[c] or blocked[c[0], c[1], c[2] + dz] or any(max(abs(u - v) for u, v in zip(c, o)) < 3 for o in used):
            continue
        return c, tuple(round((v + 0.5) * CELL, 4) + 0.0 for v in c)
    return None


def _network(rng, n, blocked, labels, used: set, k: int, terminals: int, system: str) -> Optional[Pipe]:
    """One generated network (see GenConfig.networks), its ports connected on the bare grid; None if its
    ports could not be placed."""
    for _ in range(50):
        wall = int(rng.integers(4))
        root = _wall_port(rng, n, wall)
        if system == "drainage":  # the outlet low on a wall
            root = (root[0], root[1], round(2.5 * CELL, 4))
        rc = point_cell(root, CELL, n)
        if blocked[rc] or rc in used:
            continue
        pts, cells, dirs = [], [], []
        for _ in range(terminals):
            if system == "water":  # fixtures on the walls, at 0.4-1.2 m
                got = None
                for _ in range(200):
                    p = _wall_port(rng, n, int(rng.integers(4)))
                    p = (p[0], p[1], round((int(rng.integers(4, 12)) + 0.5) * CELL, 4))
                    c = point_cell(p, CELL, n)
                    if not blocked[c] and all(max(abs(u - v) for u, v in zip(c, o)) >= 3 for o in used | set(cells)):
                        got = (c, p)
                        break
                d = None
            elif system == "sprinkler":  # heads under the ceiling (or the beams), the pipe coming down to them
                got = _free_point(rng, n, blocked, used | set(cells), n[2] - 12, n[2] - 3, 1)
                d = "-z"
            else:  # inlets 0.5-1.0 m above the floor, draining down
                got = _free_point(rng, n, blocked, used | set(cells), 5, 10, -1)
                d = "-z"
            if got is None or labels[got[0]] != labels[rc]:
                break
            cells.append(got[0])
            pts.append(got[1])
            dirs.append(d)
        if len(pts) < terminals:
            continue
        used.update([rc, *cells])
        common = dict(id=f"n{k + 1}", diameter=0.1, system=system, terminals=tuple(pts),
                      terminal_dirs=tuple(dirs) if any(dirs) else ())
        if system == "drainage":
            return Pipe(start=pts[0], end=root, **common)
        return Pipe(start=root, end=pts[0], **common)
    return None


#: storey_pipes: diameters in metres, and the systems besides drainage (heating keeps 0.05 m clearance).
STOREY_DIAMETERS = (0.05, 0.1, 0.1, 0.15, 0.2)
STOREY_SYSTEMS = ("water", "water", "heating", "sprinkler", "gas", "cable")


def _storey_anchor(rng: np.random.Generator, scene: Scene, columns, z: int) -> tuple[tuple, Optional[str], Optional[str]]:
    """A port position at height cell z: on one of the four side faces (7 in 10), else beside a column (a
    riser's tee-off), heading away from it. Returns (point, start_dir, end_dir)."""
    nx, ny, _ = scene.shape
    c = scene.cell
    if not columns or rng.random() < 0.7:
        p = _wall_port(rng, scene.shape, int(rng.integers(4)))
        return (p[0], p[1], round((z + 0.5) * c, 4) + 0.0), None, None
    col = columns[int(rng.integers(len(columns)))]
    side = int(rng.integers(4))  # 0: -x face, 1: +x, 2: -y, 3: +y
    axis, up = side // 2, side % 2
    p = [0.0, 0.0, (z + 0.5) * c]
    other = 1 - axis
    p[axis] = col.max[axis] + 0.5 * c if up else col.min[axis] - 0.5 * c
    p[other] = (math.floor((col.min[other] + col.max[other]) / 2 / c) + 0.5) * c
    away = ("+" if up else "-") + "xyz"[axis]
    back = ("-" if up else "+") + "xyz"[axis]
    return tuple(round(v, 4) + 0.0 for v in p), away, back  # type: ignore[return-value]


def storey_pipes(scene: Scene, n: int, seed: int = 0, drainage: float = 0.2,
                 drain_slope: Optional[float] = DRAIN_SLOPE) -> Scene:
    """The scene with n pipes across it, as a storey carries them: ports on the four side faces and beside
    columns (risers), at least half the storey's width apart; a `drainage` share of drainage with
    `drain_slope` as min_slope (starting high, ending low enough for the fall), the rest water, heating (with
    0.05 m clearance), sprinkler, gas and cable; diameters 0.05-0.2 m. Ports keep clear of each other for
    the thickest body. Pure: the same scene, n and seed give the same pipes."""
    from scipy import ndimage

    from .grid import blocked_grid

    rng = np.random.default_rng([seed, n])
    blocked = blocked_grid(scene)
    labels, _ = ndimage.label(~blocked)
    nx, ny, nz = scene.shape
    columns = [o for o in scene.obstacles if o.kind == "column"
               and all(0 < o.min[a] and o.max[a] < scene.room[a] for a in (0, 1))]
    span = (nx + ny) / 2
    grown_labels: dict = {}  # per footprint, the free regions of the grid grown for its body and clearance
    pipes: list[Pipe] = []
    used: list[tuple[int, int, int]] = []
    tries = 0
    drains = [int(round((k + 1) * drainage)) - int(round(k * drainage)) for k in range(n)]  # the share, spread
    while len(pipes) < n:
        tries += 1
        if tries > 400 * n:
            raise UsageError(f"storey_pipes: could place only {len(pipes)} of {n} pipes with clear, connected "
                             f"ports in {scene.name!r}")
        k = len(pipes)
        system = "drainage" if drains[k] else str(rng.choice(STOREY_SYSTEMS))
        diameter = float(rng.choice(STOREY_DIAMETERS))
        top = nz - 3 - int(rng.integers(0, max(1, nz // 3)))  # services run in the top of the space
        if system == "drainage":
            za, zb = top, int(rng.integers(2, max(3, nz // 3)))
        else:
            za = zb = top
        (a, sd, _), (b, _, ed) = _storey_anchor(rng, scene, columns, za), _storey_anchor(rng, scene, columns, zb)
        ca, cb = point_cell(a, scene.cell, scene.shape), point_cell(b, scene.cell, scene.shape)
        run = abs(ca[0] - cb[0]) + abs(ca[1] - cb[1])
        if blocked[ca] or blocked[cb] or labels[ca] != labels[cb] or run < span / 2:
            continue
        if any(max(abs(u - v) for u, v in zip(c, o)) < 5 for c in (ca, cb) for o in used):
            continue  # room around each port for the thickest body and its clearance
        slope = None
        if system == "drainage" and drain_slope is not None:
            if (ca[2] - cb[2]) < run * drain_slope + 2:
                continue  # not enough height for the fall
            slope = drain_slope
        pipe = Pipe(id=f"{system[:3]}{len(pipes) + 1}", start=a, end=b, diameter=diameter, system=system,
                    clearance=0.05 if system == "heating" else 0.0, min_slope=slope, start_dir=sd, end_dir=ed)
        if not _ports_fit(scene, blocked, pipe) or not _ports_joined(scene, blocked, pipe, grown_labels):
            continue
        used += [ca, cb]
        pipes.append(pipe)
    return replace(scene, pipes=tuple(pipes), sha256=None)
