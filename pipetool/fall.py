"""Continuous falls: a drainage route's grid staircase (level runs and one-cell drops) as straight sloped pieces.

The grid route falls a cell at least every max_run cells of run; a fitter lays the pipe at a gradient instead.
`fall_profile` finds a centreline over the route's plan path whose height falls at least `min_slope` per metre
of run everywhere, and stays, column by column of the route, between the centres of cells the pipe may use
there: the cells the route holds, and up to two free cells below or above them (a centreline falling evenly
drifts up to a cell and a half below a staircase that falls a cell every max_run cells, half a cell from a port
at the face and a cell over a full run, and it arrives at an end port from as far above). A pipe whose centreline lies
between the centres of two cells it may use is covered by the bodies (and clearances) it would have at those
two centres, so the sloped pipe is clear of everything the grid route is clear of (the router's grids grow
obstacles and placed pipes by the body and the clearance). Between two columns the centreline crosses at a
height both columns allow, for the same reason.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

#: Heights (metres) closer than this are the same; gradients are checked to this over a piece's run.
_TOL = 1e-9

#: Metres: how far a written point may be from where the check puts it (points are written to the micrometre);
#: score's tolerance (scoring._POINT_TOL), which fall_problems checks a line to.
POINT_TOL = 2e-6


@dataclass(frozen=True)
class Column:
    """A stretch of the route at one plan cell: its (i, j), the lowest and highest cell it holds, and the band
    of centreline heights (metres) the pipe may take there."""

    ij: tuple[int, int]
    kmin: int
    kmax: int
    lo: float
    hi: float


#: How many usable cells below (above) the cells a column holds its band may reach.
BELOW, ABOVE = 2, 2


def columns(cells: np.ndarray, usable: np.ndarray, cell: float) -> list[Column]:
    """The route's columns in order, each with its band: from the centre of the lowest to the centre of the highest
    cell the pipe may use there, the cells held and up to BELOW usable cells under them and ABOVE over them."""
    out: list[Column] = []
    c = np.asarray(cells, dtype=np.int64)
    start = 0
    for n in range(1, len(c) + 1):
        if n == len(c) or tuple(c[n, :2]) != tuple(c[start, :2]):
            i, j = (int(v) for v in c[start, :2])
            ks = c[start:n, 2]
            kmin, kmax = int(ks.min()), int(ks.max())
            lo, hi = kmin, kmax
            while lo > max(kmin - BELOW, 0) and usable[i, j, lo - 1]:
                lo -= 1
            while hi < min(kmax + ABOVE, usable.shape[2] - 1) and usable[i, j, hi + 1]:
                hi += 1
            out.append(Column((i, j), kmin, kmax, (lo + 0.5) * cell, (hi + 0.5) * cell))
            start = n
    return out


def fall_profile(cells: np.ndarray, usable: np.ndarray, cell: float, min_slope: float, start_xyz, end_xyz,
                 ) -> tuple[Optional[list[tuple[float, float, float]]], str, np.ndarray]:
    """(bend points from start_xyz to end_xyz, "", the cells whose centres bracket the centreline) of a sloped
    centreline for the route `cells` (flowing from start to end), or (None, why, no cells) where no such
    centreline was found. Every piece that is not vertical falls at least min_slope per unit of run (a vertical
    piece is a stack); no piece is level. A pipe's body there lies within its bodies at the bracketing cells,
    which is what a pipe laid after it must keep clear of. The points are as the layout writes them (to the
    micrometre, _on_micrometres) and pass score's own check (fall_problems) against `usable`; where the
    rounding would take them out of it, there is no line (None, and why)."""
    none = np.zeros((0, 3), dtype=np.int64)
    cols = columns(cells, usable, cell)
    if len(cols) < 2:
        return None, "the route is one vertical stack", none
    start, end = np.asarray(start_xyz, dtype=np.float64), np.asarray(end_xyz, dtype=np.float64)
    plan = [start[:2]] + [np.array([(i + 0.5) * cell, (j + 0.5) * cell]) for i, j in (c.ij for c in cols)] + [end[:2]]
    s = np.concatenate([[0.0], np.cumsum([float(np.linalg.norm(b - a)) for a, b in zip(plan[:-1], plan[1:])])])
    # Constraints (arc position, lowest, highest height): the ports, and each crossing between two columns at a
    # height both allow. A port right above or below its column (on the floor or ceiling, or on its centre line)
    # is reached by a vertical piece: there the constraint is the column's band, below a start or above an end.
    cons: list[tuple[float, float, float]] = []
    first, last = cols[0], cols[-1]
    if s[1] - s[0] > _TOL:
        cons.append((s[0], start[2], start[2]))
    else:
        cons.append((s[1], first.lo, min(first.hi, start[2])))
    for k in range(len(cols) - 1):
        a, b = cols[k], cols[k + 1]
        lo, hi = max(a.lo, b.lo), min(a.hi, b.hi)
        if lo > hi + _TOL:
            return None, f"no height at which it may cross from cell column {list(a.ij)} to {list(b.ij)}", none
        cons.append(((s[k + 1] + s[k + 2]) / 2, lo, hi))
    if s[-1] - s[-2] > _TOL:
        cons.append((s[-1], end[2], end[2]))
    else:
        cons.append((s[-2], max(last.lo, end[2]), last.hi))
    anchors = _greedy(cons, min_slope)
    if anchors is None:
        return None, f"no centreline falls {min_slope:g} everywhere within the cells beside the route", none
    # The points: the plan's corners and the profile's breakpoints, in order along the run.
    knots = sorted({round(v, 12) for v in [*s[1:-1], *(a for a, _ in anchors)] if anchors[0][0] < v < anchors[-1][0]})
    at_s = [anchors[0][0], *knots, anchors[-1][0]]
    za = np.array([z for _, z in anchors])
    sa = np.array([a for a, _ in anchors])
    pts = []
    for v in at_s:
        xy = _plan_at(plan, s, v)
        pts.append((float(xy[0]), float(xy[1]), float(np.interp(v, sa, za))))
    if s[1] - s[0] <= _TOL:
        pts.insert(0, tuple(float(v) for v in start))
    if s[-1] - s[-2] <= _TOL:
        pts.append(tuple(float(v) for v in end))
    # Per column, the cells whose centres bracket the heights the line takes across it (it is monotone, so its
    # heights at the column's two crossings).
    edges = np.concatenate([[cons[0][0]], [c[0] for c in cons[1:-1]], [cons[-1][0]]])
    held = []
    for k, c in enumerate(cols):
        z0, z1 = np.interp(edges[k], sa, za), np.interp(edges[k + 1], sa, za)
        lo_k = int(np.floor(min(z0, z1) / cell - 0.5 + 1e-9))
        hi_k = int(np.ceil(max(z0, z1) / cell - 0.5 - 1e-9))
        held += [(c.ij[0], c.ij[1], k2) for k2 in range(max(lo_k, 0), min(hi_k, usable.shape[2] - 1) + 1)]
    out = _on_micrometres(_straighten(pts), min_slope)
    # Written to the micrometre, the line must still pass score's own check against these cells: the rounding's
    # leftovers can add up along pieces at exactly the gradient (where min_slope times a piece's run is not a
    # whole number of micrometres) and take it under a cell centre it had to reach. Then it stays stepped.
    plan_ij = route_columns(cells)  # as score groups them (the same columns)
    bad, s_pts, arc = _checked(np.array(out), plan_ij, usable, cell, min_slope, POINT_TOL, (start, end))
    if bad:
        return None, f"written to the micrometre its line would fail score's check: {bad[0]}", none
    # What a pipe laid after it keeps off: the cells bracketing the line as laid, and as written (the same cells
    # but where the rounding moved it past a centre by more than score's tolerance, still in usable cells).
    held = list(dict.fromkeys(held + [(i, j, k) for i, j, lo, hi in bracket_cells(
        out, s_pts, arc, plan_ij, cell, usable.shape[2], POINT_TOL) for k in range(lo, hi + 1)]))
    return out, "", np.array(held, dtype=np.int64).reshape(-1, 3)


def _greedy(cons: list[tuple[float, float, float]], m: float) -> Optional[list[tuple[float, float]]]:
    """Anchors (s, z) of a piecewise-linear height through every constraint's [lo, hi] at its s, falling at
    least m per unit of s; None where there is none.

    First the highest such height at each constraint: the previous one less m times the run, or the
    constraint's top where that is lower. Any height that meets the constraints lies at or under it, so where
    it passes under a constraint's bottom there is no solution. Then straight pieces, as long as each can be
    while it meets every constraint it spans and falls at least m, between points of that highest line."""
    m = m * (1 + 1e-9) + 1e-12  # a hair more, so that rounding never leaves a piece under the gradient
    s = np.array([c[0] for c in cons])
    lo = np.array([c[1] for c in cons])
    hi = np.array([c[2] for c in cons])
    z = np.empty(len(cons))
    z[0] = hi[0]
    if z[0] < lo[0] - _TOL:  # a port above (below) its column's band: no height there to start from
        return None
    for k in range(1, len(cons)):
        z[k] = min(z[k - 1] - m * (s[k] - s[k - 1]), hi[k])
        if z[k] < lo[k] - _TOL:
            return None
    anchors = [(float(s[0]), float(z[0]))]
    a = 0
    while a < len(cons) - 1:
        b = a + 1
        for j in range(len(cons) - 1, a + 1, -1):  # the farthest point a straight piece reaches
            ds = s[j] - s[a]
            if ds <= _TOL or (z[a] - z[j]) / ds < m - 1e-12:
                continue
            mid = slice(a + 1, j)
            line = z[a] + (z[j] - z[a]) * (s[mid] - s[a]) / ds
            if np.all(line >= lo[mid] - _TOL) and np.all(line <= hi[mid] + _TOL):
                b = j
                break
        anchors.append((float(s[b]), float(z[b])))
        a = b
    return anchors


def _plan_at(plan: list[np.ndarray], s: np.ndarray, v: float) -> np.ndarray:
    k = int(np.clip(np.searchsorted(s, v, side="right") - 1, 0, len(plan) - 2))
    ds = s[k + 1] - s[k]
    t = 0.0 if ds <= _TOL else (v - s[k]) / ds
    return plan[k] + (plan[k + 1] - plan[k]) * t


#: Radians: a point where the line turns by less is dropped (an export writes no bend there either).
STRAIGHT = 1e-6


def _straighten(pts: list[tuple[float, float, float]]) -> list[tuple[float, float, float]]:
    """Drop repeated points and points where the line turns by less than STRAIGHT (moving a dropped point by
    micrometres; the pieces either side of it fall at least the gradient, so their merger does too)."""
    p = [np.asarray(pts[0])]
    for q in pts[1:]:
        if np.linalg.norm(np.asarray(q) - p[-1]) > 1e-9:
            p.append(np.asarray(q))
    out = [p[0]]
    for k in range(1, len(p) - 1):
        u, w = p[k] - out[-1], p[k + 1] - p[k]
        if math.atan2(float(np.linalg.norm(np.cross(u, w))), float(u @ w)) >= STRAIGHT:
            out.append(p[k])
    out.append(p[-1])
    return [tuple(float(v) for v in q) for q in out]


#: Decimals of a metre the layout keeps of a point (layout.py).
DECIMALS = 6


def _on_micrometres(pts: list[tuple[float, float, float]], m: float) -> list[tuple[float, float, float]]:
    """The points as the layout keeps them, rounded to DECIMALS, each inner point's height lowered where the
    rounding would leave the piece into it falling less than m (by under a micrometre; from the start on, so
    every piece but the last keeps its gradient, to the floats' rounding, and the last one, ending on the port,
    nearly always does: the line's last piece falls more than m unless the end port is exactly as low as it can
    reach). A height the gradient puts on a whole micrometre stays there: lowering it too would lower every
    point after it along pieces at the gradient, a micrometre more at each, below the cells' centres the line
    was laid between (score allows the points a micrometre or two)."""
    q = 10.0 ** DECIMALS
    out = [tuple(round(v, DECIMALS) + 0.0 for v in pts[0])]
    for p in pts[1:-1]:
        x, y, z = (round(v, DECIMALS) + 0.0 for v in p)
        run = math.hypot(x - out[-1][0], y - out[-1][1])
        top = math.floor((out[-1][2] - m * run) * q + 1e-7) / q  # a whole micrometre within the floats' noise
        out.append((x, y, min(z, round(top, DECIMALS) + 0.0)))
    out.append(tuple(round(v, DECIMALS) + 0.0 for v in pts[-1]))
    return out


def gradients(points) -> list[Optional[float]]:
    """Each piece's fall per unit of run (None for a vertical piece); negative where it rises."""
    out: list[Optional[float]] = []
    for a, b in zip(points[:-1], points[1:]):
        run = math.hypot(b[0] - a[0], b[1] - a[1])
        out.append(None if run <= _TOL else (a[2] - b[2]) / run)
    return out


def route_columns(cells) -> list[tuple[int, int]]:
    """The plan cells (i, j) of a route's columns, in order (as `columns` groups them)."""
    c = np.asarray(cells, dtype=np.int64).reshape(-1, 3)
    out = [tuple(int(v) for v in c[0, :2])] if len(c) else []
    for ij in c[1:, :2]:
        if tuple(int(v) for v in ij) != out[-1]:
            out.append(tuple(int(v) for v in ij))
    return out


def plan_positions(points, cols, cell: float, tol: float) -> tuple[np.ndarray, np.ndarray, Optional[int]]:
    """(each point's arc position along the plan, the plan's vertices' arc positions, None) for a sloped
    centreline over the plan fall_profile lays it on: its first point's (x, y), the columns' centres, its last
    point's; or (.., .., k) where point k is off that plan, or goes back along it."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    plan = np.array([pts[0, :2], *((np.asarray(ij) + 0.5) * cell for ij in cols), pts[-1, :2]])
    seg = np.diff(plan, axis=0)
    lens = np.linalg.norm(seg, axis=1)
    arc = np.concatenate([[0.0], np.cumsum(lens)])
    s_pts = np.zeros(len(pts))
    last = 0.0
    for k, p in enumerate(pts):
        t = np.clip(np.einsum("ij,ij->i", p[:2] - plan[:-1], seg) / np.where(lens > 0, lens ** 2, 1.0), 0.0, 1.0)
        dist = np.linalg.norm(plan[:-1] + seg * t[:, None] - p[:2], axis=1)
        ok = np.flatnonzero((dist <= tol) & (arc[:-1] + t * lens >= last - tol))
        if not len(ok):
            return s_pts, arc, k
        last = s_pts[k] = float(arc[ok[0]] + t[ok[0]] * lens[ok[0]])
    return s_pts, arc, None


def bracket_cells(points, s_pts, arc, cols, cell: float, nz: int, tol: float, ends: bool = True) -> list:
    """Per column, (i, j, lowest k, highest k): the cells whose centres bracket the heights the centreline takes
    over the column (a height within `tol` metres of a centre is at it); its stretch of the plan runs between
    the crossings to the next columns, and at the route's ends from its port (`ends`) or from the column's
    centre (where the port's own point, off the grid, is not the route's to keep clear)."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    centres = arc[1:-1]
    edges = np.concatenate([[arc[0] if ends else centres[0]], (centres[:-1] + centres[1:]) / 2,
                            [arc[-1] if ends else centres[-1]]])
    out = []
    for k, (i, j) in enumerate(cols):
        a, b = edges[k], edges[k + 1]
        z = np.interp(np.concatenate([[a, b], s_pts[(s_pts > a) & (s_pts < b)]]), s_pts, pts[:, 2])
        lo = max(0, int(np.floor(z.min() / cell - 0.5 + tol / cell)))
        hi = min(nz - 1, int(np.ceil(z.max() / cell - 0.5 - tol / cell)))
        out.append((i, j, lo, hi))
    return out


def fall_problems(points, cells, usable: np.ndarray, cell: float, min_slope: float, tol: float = POINT_TOL,
                  ports=None) -> list[str]:
    """What score finds wrong with a sloped drain's written points (scoring._fall_problems): with `ports` (its
    start and end points), the line's ends off them; a point off the plan of the route's cell columns (or going
    back along it); a piece that rises, or falls less than min_slope per unit of run; and between the first
    and last columns' centres a cell bracketing the line's height that is not `usable`. [] where it is clean;
    otherwise the first problem found, as score words it."""
    return _checked(np.asarray(points, dtype=np.float64).reshape(-1, 3), route_columns(cells), usable, cell,
                    min_slope, tol, ports)[0]


def _checked(pts: np.ndarray, cols, usable: np.ndarray, cell: float, min_slope: float, tol: float, ports,
             ) -> tuple[list[str], Optional[np.ndarray], Optional[np.ndarray]]:
    """(fall_problems, the points' arc positions along the plan, the plan's vertices'; None where not found)."""
    if ports is not None:
        for at, k, port in (("first", 0, ports[0]), ("last", len(pts) - 1, ports[1])):
            port = np.asarray(port, dtype=np.float64)
            if np.abs(pts[k] - port).max() > tol:
                return [f"points[{k}]: {list(pts[k])}, the route's {at} point, is not its port's point "
                        f"{list(port)}"], None, None
    s_pts, arc, off = plan_positions(pts, cols, cell, tol)
    if off is not None:
        return [f"points[{off}]: {[round(float(v), 6) for v in pts[off]]} is off the plan of the route's cell "
                f"columns (or goes back along it)"], None, None
    for k, (a, b) in enumerate(zip(pts[:-1], pts[1:])):
        run = float(np.hypot(*(b[:2] - a[:2])))
        if (run <= tol and b[2] > a[2] + tol) or (run > tol and a[2] - b[2] < min_slope * run - tol):
            what = "rises" if b[2] > a[2] else f"falls {(a[2] - b[2]) / run:.6g}, less than its min_slope {min_slope:g}"
            return [f"points[{k}]-points[{k + 1}]: {what}"], s_pts, arc
    # Per column, between its first and last centres: the cells bracketing the heights the line takes there.
    for i, j, lo, hi in bracket_cells(pts, s_pts, arc, cols, cell, usable.shape[2], tol, ends=False):
        bad = [k for k in range(lo, hi + 1) if not usable[i, j, k]]
        if bad:
            return [f"points: the fall passes cell {[i, j, bad[0]]}, where its body would meet an obstacle or "
                    f"another pipe"], s_pts, arc
    return [], s_pts, arc
