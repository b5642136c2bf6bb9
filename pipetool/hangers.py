"""Hangers: where each routed pipe is fixed, and by what.

Along every run that is not vertical a pipe gets hangers:
- no further apart, measured along the pipe, than the maximum spacing for its material and size (SPACING, below;
  a scene may set `hanger_spacing` per pipe or per system), and from each of its ends to the nearest hanger at most
  half of it;
- one within BEND_GAP (0.3 m) of every change of direction, on the longer of the runs either side that is not
  vertical (a vertical stack is held where it meets the runs, by those hangers, and by the floors it passes).

Each hanger hangs from the nearest support of a kind the scene's `supports` allow: a straight rod along one axis
across the run, from the pipe's outside to the first thing that axis meets, which must be such a support (an
obstacle box or a room face: `ceiling`, `floor`, `wall` for the four side faces) and no further than `max_rod`
(MAX_ROD, 1.5 m, unless the scene sets it), and must pass no other pipe. A hanger with no such rod is kept with
the reason, not dropped. Everything here is computed from the route's points and the scene's boxes, not the grid.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from .scene import DEFAULT_MAX_ROD, HEADINGS, MATERIALS

#: Metres per foot.
FT = 0.3048
#: Inches in metres.
INCH = 0.0254
#: Outside diameters (inches) of steel pipe by nominal size (ASME B36.10M): NPS 1, 2, 3, 4, 6, 8, 12, 16, 20, 24.
STEEL_OD_IN = ((1, 1.315), (2, 2.375), (3, 3.5), (4, 4.5), (6, 6.625), (8, 8.625), (12, 12.75), (16, 16.0),
               (20, 20.0), (24, 24.0))
#: ASME B31.1 Table 121.5, suggested maximum span between supports of steel pipe in water service: NPS -> feet.
B31_1_WATER_FT = {1: 7, 2: 10, 3: 12, 4: 14, 6: 17, 8: 19, 12: 23, 16: 27, 20: 30, 24: 32}
#: IRC Table P2605.1, maximum horizontal spacing, feet: copper or copper-alloy tubing of 1 1/4 in and smaller 6, of
#: 1 1/2 in and larger 10; PVC pipe 4.
IRC_COPPER_SMALL_FT, IRC_COPPER_LARGE_FT, IRC_PVC_FT = 6, 10, 4
SOURCES = {"Steel": "ASME B31.1 Table 121.5 (water service)", "Copper": "IRC Table P2605.1 (copper tubing)",
           "PVC-U": "IRC Table P2605.1 (PVC pipe)"}
#: A hanger within this of every change of direction (metres, from the bend's corner along the run).
BEND_GAP = 0.3
#: Where it goes: this far from the corner (or half the run, if that is shorter).
BEND_AT = 0.25
#: The longest rod, metres, unless the scene says otherwise.
MAX_ROD = DEFAULT_MAX_ROD
#: A run is vertical when its direction is within this many radians of the z axis.
VERTICAL = math.radians(5)
#: The rod's own radius for its clearance to other pipes, metres (an M10 threaded rod).
ROD_RADIUS = 0.005


def max_spacing(diameter: float, system: str) -> tuple[float, str]:
    """(metres, source) for a pipe of this outside diameter (metres) and system: its material's table, at the
    largest listed size that is not larger than the pipe (so never more than the table allows). An unknown
    material takes the smallest of the tables."""
    material = MATERIALS.get(system, "Unspecified")
    od_in = diameter / INCH
    nps = max((n for n, od in STEEL_OD_IN if od <= od_in + 1e-9), default=1)
    steel = B31_1_WATER_FT[nps] * FT
    # Copper tube's outside diameter is its nominal size + 1/8 in.
    copper = (IRC_COPPER_LARGE_FT if od_in - 0.125 >= 1.5 - 1e-9 else IRC_COPPER_SMALL_FT) * FT
    pvc = IRC_PVC_FT * FT
    if material == "Steel":
        return steel, SOURCES["Steel"]
    if material == "Copper":
        return copper, SOURCES["Copper"]
    if material == "PVC-U":
        return pvc, SOURCES["PVC-U"]
    return min(steel, copper, pvc), "the smallest of " + ", ".join(SOURCES.values())


@dataclass(frozen=True)
class Hanger:
    """One hanger: `at` on the pipe's centreline; its rod leaves the pipe's outside along `axis` (a heading, 0-5:
    +x, -x, +y, -y, +z, -z) and runs `rod` metres to `end`, on `support` (an obstacle kind or a room face)
    `element` (the obstacle's IFC GlobalId where it has one, else its place in the scene's list, or the face);
    `reason` instead where no rod reaches a support."""

    at: tuple[float, float, float]
    axis: Optional[int] = None
    rod: Optional[float] = None
    end: Optional[tuple[float, float, float]] = None
    support: Optional[str] = None
    element: Optional[str] = None
    reason: Optional[str] = None

    @property
    def hung(self) -> bool:
        return self.reason is None


_AXES = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=np.float64)
_FACE_NAMES = ("wall", "wall", "wall", "wall", "ceiling", "floor")


@dataclass
class _Chain:
    """A stretch of runs that are not vertical, and its hangers by arc length along it: `where`, with the
    corner each bend hanger belongs to (None for one that only keeps the spacing)."""

    runs: list
    cum: np.ndarray
    where: list[float]
    corners: list[Optional[float]]
    route_start: bool
    route_end: bool

    @property
    def total(self) -> float:
        return float(self.cum[-1])

    def point(self, v: float) -> np.ndarray:
        return _at(self.runs, self.cum, v)

    def room(self, i: int, spacing: float) -> tuple[float, float]:
        """How far hanger i may move along the chain, the others where they are, and keep the rules: within
        BEND_GAP of its corner, or within `spacing` of its neighbours (a route's end counting as one half a
        spacing beyond it)."""
        prev = self.where[i - 1] if i else (-spacing / 2 if self.route_start else 0.0)
        nxt = self.where[i + 1] if i + 1 < len(self.where) else (self.total + spacing / 2 if self.route_end
                                                                 else self.total)
        lo, hi = max(nxt - spacing, 0.0), min(prev + spacing, self.total)
        if self.corners[i] is not None:  # and within BEND_GAP of its corner
            c = self.corners[i]
            lo, hi = max(lo, c - BEND_GAP), min(hi, c + BEND_GAP)
        return lo, hi


def _chains(points: Sequence, spacing: float, tee_start: bool) -> list[_Chain]:
    pts = np.asarray(points, dtype=np.float64)
    runs = [(a, b) for a, b in zip(pts[:-1], pts[1:]) if np.linalg.norm(b - a) > 1e-9]
    if not runs:
        return []
    lengths = [float(np.linalg.norm(b - a)) for a, b in runs]
    level = [abs((b - a)[2]) / n < math.cos(VERTICAL) for (a, b), n in zip(runs, lengths)]
    out = []
    # Chains of runs that are not vertical; a vertical run, or the route's end, ends a chain.
    k = 0
    while k < len(runs):
        if not level[k]:
            k += 1
            continue
        j = k
        while j + 1 < len(runs) and level[j + 1]:
            j += 1
        tee = tee_start and k == 0
        out.append(_chain(runs[k:j + 1], lengths[k:j + 1], spacing, k == 0 and not tee, j == len(runs) - 1,
                          bend_before=k > 0 or tee, bend_after=j < len(runs) - 1))
        k = j + 1
    return out


def positions(points: Sequence, spacing: float, tee_start: bool = False) -> list[np.ndarray]:
    """Hanger points along a route's bend points under the rules above (module docstring), before any moves
    to clear a rod (route_hangers); `tee_start`: the points start at a tee (a network's branch), which then
    counts as a change of direction."""
    return [c.point(v) for c in _chains(points, spacing, tee_start) for v in c.where]


def _chain(runs, lengths, spacing: float, route_start: bool, route_end: bool, bend_before: bool,
           bend_after: bool) -> _Chain:
    """The hangers of one chain of runs, by arc length along it: one by each bend (inside the chain, and at
    its ends where a vertical run meets it), then as many more, evenly between those, as keep every gap within
    `spacing` and each end of the route within half of it."""
    cum = np.concatenate([[0.0], np.cumsum(lengths)])
    total = float(cum[-1])

    def near(corner: float, run: int, forward: bool) -> tuple[float, float]:
        t = min(BEND_AT, lengths[run] / 2)
        return (corner + t if forward else corner - t), corner

    fixed = [near(cum[i], i, True) if lengths[i] >= lengths[i - 1] else near(cum[i], i - 1, False)
             for i in range(1, len(runs))]  # bends inside the chain: on the longer run either side
    if bend_before:
        fixed.append(near(0.0, 0, True))
    if bend_after:
        fixed.append(near(total, len(runs) - 1, False))
    fixed.sort()
    # A route's end counts as a hanger half a spacing beyond it: the first real one is within half a spacing.
    seq = ([-spacing / 2] if route_start else []) + [v for v, _ in fixed] + ([total + spacing / 2] if route_end
                                                                             else [])
    extra = []
    for a, b in zip(seq[:-1], seq[1:]):
        need = math.ceil((b - a) / spacing - 1e-9) - 1
        extra += [(a + (b - a) * (q + 1) / (need + 1), None) for q in range(max(need, 0))]
    both = []
    for v, c in sorted((min(max(v, 0.0), total), c) for v, c in fixed + extra):
        if both and v - both[-1][0] < 1e-6:  # one hanger serves two bends a short run apart
            continue
        both.append((v, c))
    return _Chain(runs, cum, [v for v, _ in both], [c for _, c in both], route_start, route_end)


#: Metres: a hanger whose rod is blocked moves along its run by multiples of this, nearest first, as far as
#: the rules allow, to find a clear rod (past a pipe crossing over it, say).
SHIFT = 0.05


def _at(runs, cum, v: float) -> np.ndarray:
    i = int(np.clip(np.searchsorted(cum, v, side="right") - 1, 0, len(runs) - 1))
    a, b = runs[i]
    t = (v - cum[i]) / max(cum[i + 1] - cum[i], 1e-12)
    return a + (b - a) * t


def run_axis(lines, at: np.ndarray) -> Optional[np.ndarray]:
    """The unit direction of the run through `at`, of the polylines `lines` (its nearest piece); None if none."""
    best, d = None, math.inf
    for points in lines:
        pts = np.asarray(points, dtype=np.float64)
        for a, b in zip(pts[:-1], pts[1:]):
            ab = b - a
            n = float(ab @ ab)
            if n <= 1e-18:
                continue
            t = float(np.clip((at - a) @ ab / n, 0.0, 1.0))
            e = float(np.linalg.norm(a + ab * t - at))
            if e < d:
                best, d = ab / math.sqrt(n), e
    return best


def _segment_distance(p, q, a, b) -> np.ndarray:
    """Distances between segment pq and each segment a[i]b[i] (arrays (n, 3))."""
    d1 = q - p
    d2 = b - a
    r = p - a
    aa = float(d1 @ d1)
    ee = np.einsum("ij,ij->i", d2, d2)
    ff = np.einsum("ij,ij->i", d2, r)
    cc = r @ d1
    bb = d2 @ d1
    denom = aa * ee - bb * bb
    s = np.where(denom > 1e-18, np.clip((bb * ff - cc * ee) / np.where(denom > 1e-18, denom, 1.0), 0, 1), 0.0)
    t = np.where(ee > 1e-18, (bb * s + ff) / np.where(ee > 1e-18, ee, 1.0), 0.0)
    t = np.clip(t, 0.0, 1.0)
    s = np.clip(np.where(aa > 1e-18, (bb * t - cc) / max(aa, 1e-18), 0.0), 0.0, 1.0)
    c1 = p + np.outer(s, d1)
    c2 = a + d2 * t[:, None]
    return np.linalg.norm(c1 - c2, axis=1)


def hang(at: np.ndarray, run: np.ndarray, radius: float, scene, others: Sequence[tuple[np.ndarray, float]],
         max_rod: float, own: Optional[np.ndarray] = None) -> Hanger:
    """The hanger at `at` (on a run along `run`, of a pipe of this radius): its shortest rod to a support, or why
    there is none. `others`: the other pipes' pieces, (segments (n, 2, 3), radius) each; `own`: the pipe's own
    pieces, which the rod may not pass through either (it leaves the pipe's outside across the run it holds)."""
    lo = np.array([o.min for o in scene.obstacles], dtype=np.float64).reshape(-1, 3)
    hi = np.array([o.max for o in scene.obstacles], dtype=np.float64).reshape(-1, 3)
    room = np.asarray(scene.room, dtype=np.float64)
    allowed = set(scene.supports)
    best: Optional[Hanger] = None
    why = []
    for h, u in enumerate(_AXES):
        if abs(float(u @ run)) > 0.5:  # along the run: not a rod that leaves the pipe
            continue
        axis = h // 2
        o = at + u * radius
        # The room face this way, then the first box the ray enters (a box it starts in is hit at 0).
        t_face = (room[axis] - o[axis]) if u[axis] > 0 else o[axis]
        hit, what, element = t_face, _FACE_NAMES[h], _FACE_NAMES[h]
        if len(lo):
            with np.errstate(divide="ignore", invalid="ignore"):
                inv = np.where(u != 0, 1.0 / np.where(u != 0, u, 1.0), np.inf)
                t1 = (lo - o) * inv
                t2 = (hi - o) * inv
            tmin = np.where(u != 0, np.minimum(t1, t2), -np.inf)
            tmax = np.where(u != 0, np.maximum(t1, t2), np.inf)
            # The other two axes: the ray's line must lie within the box's span there.
            inside = (o >= lo - 1e-9) & (o <= hi + 1e-9)
            tmin = np.where(u != 0, tmin, np.where(inside, -np.inf, np.inf))
            tmax = np.where(u != 0, tmax, np.where(inside, np.inf, -np.inf))
            enter = tmin.max(axis=1)
            leave = tmax.min(axis=1)
            ok = (enter <= leave) & (leave >= 0)
            if ok.any():
                enter = np.where(ok, np.maximum(enter, 0.0), np.inf)
                b = int(np.argmin(enter))
                if enter[b] < hit:
                    hit = float(enter[b])
                    obstacle = scene.obstacles[b]
                    what = obstacle.kind
                    element = str(obstacle.extra.get("global_id", f"obstacles[{b}]"))
        if what not in allowed and not (what == "wall" and "wall" in allowed):
            why.append(f"{HEADINGS[h]}: a {what} first, not a support")
            continue
        if hit > max_rod + 1e-9:
            why.append(f"{HEADINGS[h]}: {hit:.2f} m to a {what}")
            continue
        end = o + u * hit
        clash = next((k for k, (segs, r) in enumerate(others)
                      if len(segs) and _segment_distance(o, end, segs[:, 0], segs[:, 1]).min() < r + ROD_RADIUS), None)
        if clash is not None:
            why.append(f"{HEADINGS[h]}: another pipe in the way")
            continue
        if own is not None and len(own) and _segment_distance(o + u * ROD_RADIUS, end, own[:, 0],
                                                              own[:, 1]).min() < radius - 1e-6:
            why.append(f"{HEADINGS[h]}: its own pipe in the way")
            continue
        if best is None or hit < best.rod:
            best = Hanger(tuple(round(float(v), 6) + 0.0 for v in at), h, round(hit, 6),
                          tuple(round(float(v), 6) + 0.0 for v in end), what, element)
    if best is not None:
        return best
    return Hanger(tuple(round(float(v), 6) + 0.0 for v in at),
                  reason=f"no {'/'.join(sorted(allowed))} within {max_rod:g} m ({'; '.join(why)})")




def route_hangers(points, diameter: float, system: str, scene, others: Sequence[tuple[np.ndarray, float]] = (),
                  spacing: Optional[float] = None, max_rod: float = MAX_ROD, tee_start: bool = False,
                  own: Optional[np.ndarray] = None) -> list[Hanger]:
    """Every hanger of one route (its bend points), each with its rod or the reason it has none; `own`, the
    pipe's pieces (default: these points'; a network's, all its branches')."""
    gap = max_spacing(diameter, system)[0] if spacing is None else spacing
    own = pieces(points) if own is None else own
    out = []

    def at(v: float, chain: _Chain) -> Hanger:
        q = chain.point(v)
        return hang(q, run_axis([points], q), diameter / 2, scene, others, max_rod, own)

    for chain in _chains(points, gap, tee_start):
        i = 0
        while i < len(chain.where):
            v = chain.where[i]
            h = at(v, chain)
            if h.hung:
                out.append(h)
                i += 1
                continue
            # Blocked: move it along the run, nearest first, as far as the rules allow.
            lo, hi = chain.room(i, gap)
            steps = sorted({round(k * SHIFT, 9) for k in range(-int((v - lo) / SHIFT + 1e-9),
                                                               int((hi - v) / SHIFT + 1e-9) + 1)} - {0.0},
                           key=lambda d: (abs(d), d))
            moved = next(((v + d, m) for d in steps for m in [at(v + d, chain)] if m.hung), None)
            if moved is None and chain.corners[i] is None:
                # No room to move (its neighbours a full spacing away): two hangers, one either side of what
                # blocks it, no further apart than the spacing, do what it did.
                prev = chain.where[i - 1] if i else 0.0
                nxt = chain.where[i + 1] if i + 1 < len(chain.where) else chain.total
                left = next(((v - k * SHIFT, m) for k in range(1, int((v - prev) / SHIFT + 1e-9) + 1)
                             for m in [at(v - k * SHIFT, chain)] if m.hung), None)
                right = next(((v + k * SHIFT, m) for k in range(1, int((nxt - v) / SHIFT + 1e-9) + 1)
                              for m in [at(v + k * SHIFT, chain)] if m.hung), None)
                if left and right and right[0] - left[0] <= gap + 1e-9:
                    chain.where[i:i + 1] = [left[0], right[0]]
                    chain.corners[i:i + 1] = [None, None]
                    out += [left[1], right[1]]
                    i += 2
                    continue
            if moved is not None:
                chain.where[i], h = moved
            out.append(h)
            i += 1
    return out


def spacing_for(scene, pipe) -> float:
    """The most metres between a pipe's hangers: its own `hanger_spacing`, its system's in the scene's
    `hangers.spacing`, else the table's for its material and size."""
    if pipe.hanger_spacing is not None:
        return pipe.hanger_spacing
    by_system = dict(scene.hanger_spacing)
    return by_system[pipe.system] if pipe.system in by_system else max_spacing(pipe.diameter, pipe.system)[0]


def _paths(route) -> list[tuple[tuple, bool]]:
    """A route's polylines: its points, or a network's branches (all but the first from a tee)."""
    if route.branches:
        return [(b.points, k > 0) for k, b in enumerate(route.branches)]
    return [(route.points, False)]


def layout_hangers(scene, routes, keep=frozenset()) -> list:
    """The routes with their hangers: every routed pipe's, each rod kept off the other pipes as drawn. A route
    of a pipe in `keep` (route --keep) keeps its own hangers, as recorded, where they are still the ones the
    rules place; else it takes those, and its note says so."""
    from dataclasses import replace

    pipes = {p.id: p for p in scene.pipes}
    drawn = {r.pipe: (np.concatenate([pieces(pts) for pts, _ in _paths(r)] or [np.zeros((0, 2, 3))]),
                      pipes[r.pipe].diameter / 2) for r in routes if r.routed and r.pipe in pipes}
    out = []
    for r in routes:
        if not r.routed or r.pipe not in pipes:
            out.append(r)
            continue
        pipe = pipes[r.pipe]
        others = [v for k, v in drawn.items() if k != r.pipe]
        got: list[Hanger] = []
        for pts, tee in _paths(r):
            got += route_hangers(pts, pipe.diameter, pipe.system, scene, others, spacing_for(scene, pipe),
                                 scene.max_rod, tee, drawn[r.pipe][0])
        if r.pipe in keep:
            why = hanger_problems(0, r, got)
            if not why:
                out.append(r)
                continue
            note = f"its route kept, its hangers placed again ({why[0].split(': ', 1)[-1]})"
            r = replace(r, note="; ".join(t for t in (r.note, note) if t))
        out.append(replace(r, hangers=tuple(got)))
    return out


def pieces(points) -> np.ndarray:
    """A route's straight pieces as (n, 2, 3) segments."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    return np.stack([pts[:-1], pts[1:]], axis=1) if len(pts) > 1 else np.zeros((0, 2, 3))


#: Metres: a hanger's point, rod and end as recorded may differ from the recomputed ones by this much.
_HANGER_TOL = 2e-6


def hanger_problems(n: int, r, want) -> list[str]:
    """A recorded hanger that is not where the rules put it, or hangs from something else: moved, dropped,
    added, or with its rod changed."""
    if not r.hangers and not want:
        return []
    got = r.hangers
    if len(got) != len(want):
        return [f"routes[{n}].hangers: {len(got)} hanger(s), the route needs {len(want)}"]
    out = []
    for k, (g, w) in enumerate(zip(got, want)):
        where = f"routes[{n}].hangers[{k}]"
        if g.reason is None and (g.axis is None or g.rod is None or g.end is None or g.support is None):
            out.append(f"{where}: a hanger without a reason needs axis, rod, end and support")
            continue
        if np.abs(np.subtract(g.at, w.at)).max() > _HANGER_TOL:
            out.append(f"{where}.at: {list(g.at)} is not where the rules put it, {list(w.at)}")
        elif (g.reason is None) != (w.reason is None):
            out.append(f"{where}: {'has no rod' if g.reason else 'has a rod'}; recomputed: "
                       f"{w.reason or f'a rod to a {w.support}'}")
        elif g.reason is None and (g.axis != w.axis or g.support != w.support or g.element != w.element
                                   or abs(g.rod - w.rod) > _HANGER_TOL
                                   or np.abs(np.subtract(g.end, w.end)).max() > _HANGER_TOL):
            out.append(f"{where}: a rod of {g.rod:g} m to {g.support} {g.element}; recomputed {w.rod:g} m to "
                       f"{w.support} {w.element}")
    return out
