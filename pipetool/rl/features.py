"""The observation of Table 1 and the action mask, as numba kernels that read the grid around the current
cell and along lines from it.

Nothing is precomputed per task, so a route costs time in proportion to its length, whatever the room's
volume. Every group is sized independently of the room: offsets and distances are scaled by fixed constants
and clipped, never by the room's size.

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
| guide | 8 | a coarse map (guide_field: block steps to the end over open blocks of 2 x 2 x 2 cells, 4 x 4 x 4 on grids over 4 M cells): for each of the six neighbouring blocks, its steps minus the current block's, clipped to [-1, 1] (1 where not reached); whether the current block is reached; log(1 + its cells to go) / 6 (clipped) |

The paper's Table 1 names the first six groups (its "relative coordinate" is `target`, "pipeline direction"
is `heading`); `install`, `lookahead`, `support` and `guide` are ours, and every group can be dropped (the paper's
ablation drops `angle`). `install` and `support` see the objective's d: to the scene's supports only.
"""

from __future__ import annotations

from ..jit import numba
import numpy as np

GROUPS = ("target", "heading", "box_edges", "angle", "cross", "distance", "install", "lookahead", "support",
          "guide")
GROUP_SIZES = {"target": 10, "heading": 14, "box_edges": 12, "angle": 20, "cross": 24, "distance": 6,
               "install": 6, "lookahead": 6, "support": 6, "guide": 8}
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


@numba.njit(cache=True, inline="always")
def _out(shape, i, j, k):
    return i < 0 or j < 0 or k < 0 or i >= shape[0] or j >= shape[1] or k >= shape[2]


@numba.njit(cache=True)
def _occupied(usable, closed, bit, i, j, k):
    """Where the pipe may not go: outside the room, not usable (obstacles, clearance, other pipes' ports) or
    its own (closed: a bit per route, this route's is `bit`)."""
    if _out(usable.shape, i, j, k):
        return True
    return not usable[i, j, k] or (closed[i, j, k] & bit) != 0


@numba.njit(cache=True)
def _solid(grid, i, j, k):
    if _out(grid.shape, i, j, k):
        return True
    return grid[i, j, k]


@numba.njit(cache=True)
def free_run_at(grid, i, j, k, m, cap):
    """Free cells of `grid` beyond (i, j, k) along heading m before the first solid cell or the room's face,
    at most cap: grid.free_run's value, walked from the cell instead of swept over the whole grid."""
    t = 0
    while t < cap and not _solid(grid, i + (t + 1) * STEPS[m, 0], j + (t + 1) * STEPS[m, 1], k + (t + 1) * STEPS[m, 2]):
        t += 1
    return t


@numba.njit(cache=True)
def support_run_at(structure, support, faces, i, j, k, m, cap):
    """grid.support_runs' value at one cell and heading: the free run along m when what ends it (a cell of
    `structure`, or the face) is a support, else cap; walked from the cell."""
    for t in range(1, cap + 1):
        a, b, c = i + t * STEPS[m, 0], j + t * STEPS[m, 1], k + t * STEPS[m, 2]
        if _out(structure.shape, a, b, c):
            return t - 1 if faces[m] else cap
        if structure[a, b, c]:
            return t - 1 if support[a, b, c] else cap
    return cap


@numba.njit(cache=True)
def _segment_free(grid, axis, a0, a1, u, v):
    """No solid cell of grid along `axis` from a0 to a1 (inclusive) at the other two coordinates (u, v)."""
    lo = min(a0, a1)
    hi = max(a0, a1)
    for t in range(lo, hi + 1):
        if axis == 0:
            s = grid[t, u, v]
        elif axis == 1:
            s = grid[u, t, v]
        else:
            s = grid[u, v, t]
        if s:
            return False
    return True


GUIDE_BLOCK = 1
"""The guide's blocks: GUIDE_BLOCK^3 cells each, so 1 is a field of exact steps to the end over the pipe's usable
cells (a breadth-first search by length, not the objective), on grids of every size. A model records the block it
was trained with (its config's guide_block); models from before issue 29 have none and were trained with
GUIDE_BLOCK_OLD, blocks of 2 cells, open when all their cells are usable (every passage at least 3 cells wide is
open on their grid), and of GUIDE_BLOCK_LARGE on large grids."""
GUIDE_BLOCK_OLD = 2
GUIDE_BLOCK_LARGE, GUIDE_LARGE_CELLS = 4, 4_000_000
"""Models with blocks of 2 (before issue 29), on grids of more cells than this (a 50 m x 50 m floor has 10 M):
blocks of 4 cells a side, an eighth of the blocks to search, passages of 7 cells and more."""
GUIDE_SLACK = 1.5
"""The guide's search stops once its blocks are this many times further from the end than the start's block
(plus 16 blocks): it covers what a route may use, not the room."""


def guide_block(shape: tuple[int, int, int], small: int = GUIDE_BLOCK) -> int:
    """The guide's block side for a grid: `small` (the model's guide_block); for blocks of more than one cell,
    GUIDE_BLOCK_LARGE on large grids."""
    if small == 1:
        return 1
    return GUIDE_BLOCK_LARGE if shape[0] * shape[1] * shape[2] > GUIDE_LARGE_CELLS else small


def guide_shape(shape: tuple[int, int, int], k: int = GUIDE_BLOCK) -> tuple[int, int, int]:
    return (-(-shape[0] // k), -(-shape[1] // k), -(-shape[2] // k))


@numba.njit(cache=True)
def _block_open(usable, a, b, c, k):
    nx, ny, nz = usable.shape
    for i in range(a * k, min((a + 1) * k, nx)):
        for j in range(b * k, min((b + 1) * k, ny)):
            for q in range(c * k, min((c + 1) * k, nz)):
                if not usable[i, j, q]:
                    return False
    return True


@numba.njit(cache=True)
def guide_field(usable, si, sj, sk, ei, ej, ek, k, slack, D, state, queue):
    """The guide: breadth-first block steps from the end's block over open blocks (D[block] = steps + 1; 0
    where not reached). A closed block next to a reached open one gets a value too, one more, but is not
    searched from, so that cells beside obstacles have a direction as well. Blocks are tested for being open
    as the search meets them (state: 0 untested, 1 open, 2 closed), and the search stops at `slack` times the
    start block's value plus 16, and in any case at the rollout's step budget: its work grows with the
    route, not with the room. Returns the start block's value (0: not reached)."""
    cx, cy, cz = D.shape
    b0 = (ei // k * cy + ej // k) * cz + ek // k
    sb = (si // k * cy + sj // k) * cz + sk // k
    flat = D.ravel()
    st = state.ravel()
    flat[b0] = 1
    queue[0] = b0
    head, tail = 0, 1
    # No rollout runs further than its step budget (4 x Manhattan + 64 cells): the search never needs to
    # either, even where it does not reach the start's block.
    manhattan = abs(si - ei) + abs(sj - ej) + abs(sk - ek)
    stop = np.int64((4 * manhattan + 64) // k + 2)
    if sb == b0:
        stop = min(stop, np.int64(slack) + 16)
    while head < tail:
        q = queue[head]
        head += 1
        dq = flat[q]
        if dq > stop:
            break
        a = q // (cy * cz)
        b = (q // cz) % cy
        c = q % cz
        for m in range(6):
            na, nb, nc = a + STEPS[m, 0], b + STEPS[m, 1], c + STEPS[m, 2]
            if na < 0 or nb < 0 or nc < 0 or na >= cx or nb >= cy or nc >= cz:
                continue
            r = (na * cy + nb) * cz + nc
            if flat[r] != 0:
                continue
            if st[r] == 0:
                st[r] = 1 if _block_open(usable, na, nb, nc, k) else 2
            flat[r] = dq + 1
            if r == sb:
                stop = min(stop, np.int64(slack * (dq + 1)) + 16)
            if st[r] == 1:
                queue[tail] = r
                tail += 1
    return flat[sb]


@numba.njit(cache=True)
def cell_guide_field(usable, si, sj, sk, ei, ej, ek, slack, D, queue):
    """guide_field for blocks of one cell (the same values, the same stops), written for them: flat indices and
    no block tests, three to four times faster, for the guide at cell resolution on grids of any size."""
    nx, ny, nz = usable.shape
    flat = D.ravel()
    U = usable.ravel()
    sx = ny * nz
    e = (ei * ny + ej) * nz + ek
    s = (si * ny + sj) * nz + sk
    flat[e] = 1
    queue[0] = e
    head, tail = 0, 1
    manhattan = abs(si - ei) + abs(sj - ej) + abs(sk - ek)
    stop = np.int64(4 * manhattan + 64 + 2)
    if s == e:
        stop = min(stop, np.int64(slack) + 16)
    while head < tail:
        q = queue[head]
        head += 1
        dq = flat[q]
        if dq > stop:
            break
        a = q // sx
        rem = q - a * sx
        b = rem // nz
        c = rem - b * nz
        for m in range(6):  # +x, -x, +y, -y, +z, -z (STEPS' order)
            axis = m >> 1
            v = a if axis == 0 else (b if axis == 1 else c)
            stride = sx if axis == 0 else (nz if axis == 1 else 1)
            if m & 1:
                if v == 0:
                    continue
                r = q - stride
            else:
                if v + 1 >= (nx if axis == 0 else (ny if axis == 1 else nz)):
                    continue
                r = q + stride
            if flat[r] != 0:
                continue
            flat[r] = dq + 1
            if r == s:
                stop = min(stop, np.int64(slack * (dq + 1)) + 16)
            if U[r]:
                queue[tail] = r
                tail += 1
    return flat[s]


@numba.njit(cache=True)
def _guide_at(D, i, j, k, blk):
    a, b, c = i // blk, j // blk, k // blk
    if a < 0 or b < 0 or c < 0 or a >= D.shape[0] or b >= D.shape[1] or c >= D.shape[2]:
        return 0
    return D[a, b, c]


@numba.njit(cache=True)
def action_mask(usable, closed, bit, ci, cj, ck, h, ei, ej, ek, hr, out, no_up, run, max_run):
    """out[m] = 1 where move m enters a free cell, is no U-turn, and does not enter the end against its
    heading. no_up forbids +z (drainage); with max_run >= 0, a pipe that has run level for max_run moves must
    move down (a minimum slope). Returns the number of allowed moves."""
    n = 0
    for m in range(6):
        ok = True
        if (h != FREE and m == (h ^ 1)) or (no_up and m == 4) or (max_run >= 0 and run >= max_run and m < 4):
            ok = False
        else:
            i = ci + STEPS[m, 0]
            j = cj + STEPS[m, 1]
            k = ck + STEPS[m, 2]
            if _occupied(usable, closed, bit, i, j, k):
                ok = False
            elif i == ei and j == ej and k == ek and hr != FREE and m == (hr ^ 1):
                ok = False
        out[m] = ok
        n += ok
    return n


@numba.njit(cache=True)
def observe(usable, closed, bit, blocked, structure, support, faces, d, guide, blk, ci, cj, ck, h, ei, ej, ek, hr, table,
            groups, out):
    """Write the observation of state (cell ci,cj,ck, heading h) towards the end (ei,ej,ek, heading hr) into
    out (float32). Every value is read near the cell or along lines from it, so its cost does not grow with
    the room. usable/closed: where the pipe may go and its own cells (_occupied); blocked: the obstacles
    (distance and box_edges); structure/support/faces: what the installation distance walks on (support);
    d: the installation distances; guide: guide_field's block steps, blocks of blk cells a side. groups: bitmask of the observed groups."""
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
                out[n] = 1.0 if _segment_free(blocked, 0, ci, ei, u, v) else 0.0
                n += 1
        for u in (ci, ei):
            for v in (ck, ek):
                out[n] = 1.0 if _segment_free(blocked, 1, cj, ej, u, v) else 0.0
                n += 1
        for u in (ci, ei):
            for v in (cj, ej):
                out[n] = 1.0 if _segment_free(blocked, 2, ck, ek, u, v) else 0.0
                n += 1
    if groups & 8:  # angle
        for r in range(DIAGONALS.shape[0]):
            t = 0
            while t < 8 and not _occupied(usable, closed, bit, ci + (t + 1) * DIAGONALS[r, 0], cj + (t + 1) * DIAGONALS[r, 1],
                                          ck + (t + 1) * DIAGONALS[r, 2]):
                t += 1
            out[n] = t / 8.0
            n += 1
    if groups & 16:  # cross
        for m in range(6):
            for t in range(1, 5):
                out[n] = 1.0 if _occupied(usable, closed, bit, ci + t * STEPS[m, 0], cj + t * STEPS[m, 1],
                                          ck + t * STEPS[m, 2]) else 0.0
                n += 1
    if groups & 32:  # distance
        for m in range(6):
            out[n] = free_run_at(blocked, ci, cj, ck, m, 32) / 32.0
            n += 1
    if groups & 64:  # install
        for m in range(6):
            i = ci + STEPS[m, 0]
            j = cj + STEPS[m, 1]
            k = ck + STEPS[m, 2]
            out[n] = 1.0 if _occupied(usable, closed, bit, i, j, k) else np.log1p(min(d[i, j, k], 64)) / _LOG_CAP
            n += 1
    if groups & 128:  # lookahead
        for m in range(6):
            out[n] = _elbows_needed(table, ci + STEPS[m, 0], cj + STEPS[m, 1], ck + STEPS[m, 2], m,
                                    ei, ej, ek, hr) / 4.0
            n += 1
    if groups & 256:  # support
        for m in range(6):
            out[n] = np.log1p(min(support_run_at(structure, support, faces, ci, cj, ck, m, 64), 64)) / _LOG_CAP
            n += 1
    if groups & 512:  # guide
        k = blk
        g0 = _guide_at(guide, ci, cj, ck, k)
        for m in range(6):
            if g0 == 0:
                out[n] = 0.0
            else:
                g1 = _guide_at(guide, ci + k * STEPS[m, 0], cj + k * STEPS[m, 1], ck + k * STEPS[m, 2], k)
                out[n] = 1.0 if g1 == 0 else max(-1.0, min(1.0, float(g1 - g0)))
            n += 1
        out[n] = 1.0 if g0 > 0 else 0.0
        out[n + 1] = min(1.0, np.log1p(k * (g0 - 1)) / 6.0) if g0 > 0 else 1.0
        n += 2
    return n


@numba.njit(cache=True)
def observe_batch(usable, closed, blocked, structure, support, faces, d, guide, blk, cells, heads, nb, ei, ej, ek,
                  hr, table, groups, no_up, runs, max_run, obs, masks):
    """observe and action_mask for the first nb states (cells (B, 3), heads (B,), runs (B,)) into obs (B, n)
    and masks (B, 6), state b's own cells marked by bit b of closed: one call a step for a whole beam."""
    for b in range(nb):
        ci, cj, ck = cells[b, 0], cells[b, 1], cells[b, 2]
        bit = np.uint64(1) << np.uint64(b)
        observe(usable, closed, bit, blocked, structure, support, faces, d, guide, blk, ci, cj, ck, heads[b], ei, ej,
                ek, hr, table, groups, obs[b])
        action_mask(usable, closed, bit, ci, cj, ck, heads[b], ei, ej, ek, hr, masks[b], no_up, runs[b], max_run)

