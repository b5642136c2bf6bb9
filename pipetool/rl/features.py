"""The observation of Table 1 and the action mask, as numba kernels over fields precomputed once per task.

Every group is sized independently of the room: offsets and distances are scaled by fixed constants and
clipped, never by the room's size.

| group | size | what |
|---|---:|---|
| target | 10 | offset to the end cell dx, dy, dz / 64 (clipped to [-1, 1]); their signs; log(1 + abs) / 5 (clipped); fewest elbows still needed in empty space / 4 |
| heading | 14 | current heading one-hot (6 + free), required end heading one-hot (6 + free) |
| box_edges | 12 | the twelve edges of the box spanned by the current and the end cell: 1 where the edge is free of obstacles |
| angle | 20 | along the 20 diagonal directions, free cells before the first obstacle, wall or pipe cell / 8 (clipped) |
| cross | 24 | along the six axis directions, at 1, 2, 3 and 4 cells: 1 where blocked (obstacle, wall or the pipe itself) |
| distance | 6 | free cells to the nearest obstacle or wall in the six directions / 32 (clipped) |
| install | 6 | installation distance d of each of the six neighbours, log(1 + d) / log(65), 1 where it cannot be entered |
| lookahead | 6 | for each move, the fewest elbows still needed after it / 4 |
| support | 6 | along the six axis directions, free cells to the first obstacle or face if it is a support, log(1 + n) / log(65); 1 where that is no support (d is their minimum) |

The paper's Table 1 names the first six groups (its "relative coordinate" is `target`, "pipeline direction"
is `heading`); `install`, `lookahead` and `support` are ours, and every group can be dropped (the paper's
ablation drops `angle`). `install` and `support` see the objective's d: to the scene's supports only.
"""

from __future__ import annotations

from ..jit import numba
import numpy as np

GROUPS = ("target", "heading", "box_edges", "angle", "cross", "distance", "install", "lookahead", "support")
GROUP_SIZES = {"target": 10, "heading": 14, "box_edges": 12, "angle": 20, "cross": 24, "distance": 6,
               "install": 6, "lookahead": 6, "support": 6}
_LOG_CAP = np.log1p(64.0)  # grid.MAX_INSTALL
from ..grid import STEP as STEPS
from ..scene import FREE
DIAGONALS = np.array([v for v in np.ndindex(3, 3, 3) if sum(c != 1 for c in v) >= 2], dtype=np.int64) - 1


def obs_size(drop: tuple[str, ...] = ()) -> int:
    return sum(n for g, n in GROUP_SIZES.items() if g not in drop)


def group_mask(drop: tuple[str, ...] = ()) -> int:
    """Bit g set where group GROUPS[g] is observed."""
    for g in drop:
        if g not in GROUPS:
            raise ValueError(f"unknown observation group {g!r} (expected one of {', '.join(GROUPS)})")
    return sum(1 << i for i, g in enumerate(GROUPS) if g not in drop)


@numba.njit(cache=True)
def _sign(v):
    return (v > 0) - (v < 0)


@numba.njit(cache=True)
def _elbows_needed(table, ci, cj, ck, h, ei, ej, ek, hr):
    code = (_sign(ei - ci) + 1) * 9 + (_sign(ej - cj) + 1) * 3 + (_sign(ek - ck) + 1)
    return table[code, h, hr]


@numba.njit(cache=True)
def _blocked(occ, i, j, k):
    nx, ny, nz = occ.shape
    if i < 0 or j < 0 or k < 0 or i >= nx or j >= ny or k >= nz:
        return True
    return occ[i, j, k] != 0


@numba.njit(cache=True)
def action_mask(occ, ci, cj, ck, h, ei, ej, ek, hr, out, no_up):
    """out[m] = 1 where move m enters a free cell, is no U-turn, and does not enter the end against its
    heading. occ: (nx, ny, nz) uint8, nonzero where the pipe may not go (obstacles, reserved ports, itself).
    no_up forbids +z (drainage). Returns the number of allowed moves."""
    n = 0
    for m in range(6):
        ok = True
        if (h != FREE and m == (h ^ 1)) or (no_up and m == 4):
            ok = False
        else:
            i = ci + STEPS[m, 0]
            j = cj + STEPS[m, 1]
            k = ck + STEPS[m, 2]
            if _blocked(occ, i, j, k):
                ok = False
            elif i == ei and j == ej and k == ek and hr != FREE and m == (hr ^ 1):
                ok = False
        out[m] = ok
        n += ok
    return n


@numba.njit(cache=True)
def _edge_free(prefix, axis, a0, a1, u, v):
    # prefix: (n+1, ...) cumulative count of blocked cells along `axis`, moved to the front.
    lo = min(a0, a1)
    hi = max(a0, a1)
    return prefix[hi + 1, u, v] - prefix[lo, u, v] == 0


@numba.njit(cache=True)
def observe(occ, runs, d, sruns, px, py, pz, ci, cj, ck, h, ei, ej, ek, hr, table, groups, out):
    """Write the observation of state (cell ci,cj,ck, heading h) towards the end (ei,ej,ek, heading hr) into
    out (float32). runs: (6, nx, ny, nz) free runs; d: installation distances; sruns: (6, nx, ny, nz) d's
    candidate per direction (grid.support_runs); px/py/pz: prefix counts of obstacles along x, y, z (moved to
    the front axis). groups: bitmask of the observed groups."""
    n = 0
    dx = ei - ci
    dy = ej - cj
    dz = ek - ck
    if groups & 1:  # target
        for v in (dx, dy, dz):
            out[n] = max(-1.0, min(1.0, v / 64.0))
            n += 1
        for v in (dx, dy, dz):
            out[n] = _sign(v)
            n += 1
        for v in (dx, dy, dz):
            out[n] = min(1.0, np.log1p(abs(v)) / 5.0)
            n += 1
        out[n] = _elbows_needed(table, ci, cj, ck, h, ei, ej, ek, hr) / 4.0
        n += 1
    if groups & 2:  # heading
        for q in range(7):
            out[n + q] = 1.0 if q == h else 0.0
            out[n + 7 + q] = 1.0 if q == hr else 0.0
        n += 14
    if groups & 4:  # box_edges: x-edges at (y, z) in {cur, end}^2, then y-edges, then z-edges
        for u in (cj, ej):
            for v in (ck, ek):
                out[n] = 1.0 if _edge_free(px, 0, ci, ei, u, v) else 0.0
                n += 1
        for u in (ci, ei):
            for v in (ck, ek):
                out[n] = 1.0 if _edge_free(py, 1, cj, ej, u, v) else 0.0
                n += 1
        for u in (ci, ei):
            for v in (cj, ej):
                out[n] = 1.0 if _edge_free(pz, 2, ck, ek, u, v) else 0.0
                n += 1
    if groups & 8:  # angle
        for r in range(DIAGONALS.shape[0]):
            t = 0
            while t < 8 and not _blocked(occ, ci + (t + 1) * DIAGONALS[r, 0], cj + (t + 1) * DIAGONALS[r, 1],
                                         ck + (t + 1) * DIAGONALS[r, 2]):
                t += 1
            out[n] = t / 8.0
            n += 1
    if groups & 16:  # cross
        for m in range(6):
            for t in range(1, 5):
                out[n] = 1.0 if _blocked(occ, ci + t * STEPS[m, 0], cj + t * STEPS[m, 1], ck + t * STEPS[m, 2]) else 0.0
                n += 1
    if groups & 32:  # distance
        for m in range(6):
            out[n] = min(runs[m, ci, cj, ck], 32) / 32.0
            n += 1
    if groups & 64:  # install
        for m in range(6):
            i = ci + STEPS[m, 0]
            j = cj + STEPS[m, 1]
            k = ck + STEPS[m, 2]
            out[n] = 1.0 if _blocked(occ, i, j, k) else np.log1p(min(d[i, j, k], 64)) / _LOG_CAP
            n += 1
    if groups & 128:  # lookahead
        for m in range(6):
            out[n] = _elbows_needed(table, ci + STEPS[m, 0], cj + STEPS[m, 1], ck + STEPS[m, 2], m,
                                    ei, ej, ek, hr) / 4.0
            n += 1
    if groups & 256:  # support
        for m in range(6):
            out[n] = np.log1p(min(sruns[m, ci, cj, ck], 64)) / _LOG_CAP
            n += 1
    return n


def prefix_counts(blocked: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cumulative obstacle counts along x, y and z, each with that axis first and a leading zero."""
    out = []
    for axis in range(3):
        b = np.moveaxis(blocked, axis, 0).astype(np.int32)
        p = np.zeros((b.shape[0] + 1, *b.shape[1:]), dtype=np.int32)
        np.cumsum(b, axis=0, out=p[1:])
        out.append(np.ascontiguousarray(p))
    return out[0], out[1], out[2]
