"""A* on (cell, heading) whose work grows with the route, not with the grid: the search for large grids.

Two things make the room search (search.search) cost the whole grid on a storey: its heuristic (Manhattan
moves and elbows) misses every detour through a wall's opening, so it expands millions of states; and its
state arrays span the grid, so each state it touches first faults a fresh page in.

Here the heuristic comes from a backward A* from the end over (cell, axis) states: H3, the exact cost-to-go
of a relaxation in which a pipe may reverse along an axis for free, where it has closed a state, and a bound
from its frontier elsewhere (see corridor_search). It is resumed towards the states the forward search is
about to expand, in the manner of Reverse Resumable A* (Silver, "Cooperative pathfinding", AIIDE 2005), but
by a bounded number of steps each time: the forward search re-evaluates bounds and reopens states, so it is
exact with any of them. The backward search is guided by three projections of the grid from the start
(plan_fields), which see the detours through walls' openings.

Both searches keep their per-state values in bricks of 4 x 4 x 4 cells, allocated from one growing pool when
first touched: memory follows the corridor the searches explore, and it is dense.

Costs and conventions are search.search's: integer entering costs (-1 blocked) on a grid with a blocked
one-cell border, flat indices, headings 0..5 (+x -x +y -y +z -z), FREE for a free start or end heading.
"""

from __future__ import annotations

from ..jit import numba
import numpy as np

from ..scene import FREE
from .search import _heap_pop, _heap_push, add_label, label_path, label_pool

FROM_START = 6
BRICK = 4
"""Cells per brick side: a brick holds 64 cells, 384 states."""


_DI = np.array([1, -1, 0, 0, 0, 0], dtype=np.int64)
_DJ = np.array([0, 0, 1, -1, 0, 0], dtype=np.int64)
_DK = np.array([0, 0, 0, 0, 1, -1], dtype=np.int64)
"""Each heading's step in i, j and k (compiled in as constants)."""


@numba.njit(cache=True, inline="always")
def _ijk(c, syz, nz2):
    """(i, j, k) of flat index c on a grid whose (j, k) planes hold syz cells, nz2 per row."""
    i = c // syz
    j = (c - i * syz) // nz2
    return i, j, c - i * syz - j * nz2


@numba.njit(cache=True, inline="always")
def _plane_offsets(nx2, ny2, nz2):
    """Where plan_fields' xz, yz and plan-without-elbows fields start in its stacked array."""
    oxz = 2 * nx2 * ny2
    oyz = oxz + 2 * nx2 * nz2
    return oxz, oyz, oyz + 2 * ny2 * nz2


@numba.njit(cache=True, inline="always")
def _brick(i, j, k, by, bz):
    return ((i >> 2) * by + (j >> 2)) * bz + (k >> 2)


@numba.njit(cache=True, inline="always")
def _local(i, j, k):
    return ((i & 3) << 4) | ((j & 3) << 2) | (k & 3)


@numba.njit(cache=True, inline="always")
def _axis_elbows(dx, dy, dz, a, s0):
    """The fewest elbows of a route from the start (moving along axis s0, or -1 for a free start) to a cell
    displaced (dx, dy, dz) from it that arrives there moving along axis a, in empty space and with reversals
    along an axis free: one straight segment per axis used, the axes with a displacement and a, a last."""
    used = (1 if dx != 0 else 0) | (2 if dy != 0 else 0) | (4 if dz != 0 else 0) | (1 << a)
    n = (used & 1) + ((used >> 1) & 1) + ((used >> 2) & 1)
    if s0 < 0 or ((used >> s0) & 1 and (s0 != a or n == 1)):
        return n - 1
    return n


@numba.njit(cache=True, nogil=True)
def _grow(a, n):
    """a copied into a zeroed array of n items of its dtype."""
    b = np.zeros(n, dtype=a.dtype)
    b[:a.size] = a
    return b


@numba.njit(cache=True, nogil=True)
def line_mins(enter, shape, klo, khi):
    """The cheapest entering cost along each line of the bordered grid, counting only levels klo..khi, -1
    where the whole line is blocked: (nx2 * ny2) along z, (nx2 * nz2) along y, (ny2 * nz2) along x, each
    indexed by the two other coordinates in order. One pass over the grid."""
    nx2, ny2, nz2 = shape
    mxy = np.full(nx2 * ny2, -1, dtype=np.int64)
    mxz = np.full(nx2 * nz2, -1, dtype=np.int64)
    myz = np.full(ny2 * nz2, -1, dtype=np.int64)
    for i in range(nx2):
        for j in range(ny2):
            c = (i * ny2 + j) * nz2
            for k in range(klo, khi + 1):
                e = np.int64(enter[c + k])
                if e < 0:
                    continue
                a = i * ny2 + j
                if mxy[a] < 0 or e < mxy[a]:
                    mxy[a] = e
                a = i * nz2 + k
                if mxz[a] < 0 or e < mxz[a]:
                    mxz[a] = e
                a = j * nz2 + k
                if myz[a] < 0 or e < myz[a]:
                    myz[a] = e
    return mxy, mxz, myz


@numba.njit(cache=True, nogil=True)
def plane_field(linemin, n1, n2, src, first, we, bits):
    """(n1 * n2 * 2) int64: on one projection of the grid (a plane of n1 x n2 lines, line (u1, u2) at
    u1 * n2 + u2, `linemin` its cheapest entering cost or -1), for each line and in-plane axis a (0: the
    first, 1: the second), the least cost of a path from line src whose last move is along a, entering each
    line at its cheapest cost and paying we for each change of axis; -1 where no path reaches the line.
    first: the in-plane axis the start heads along (0 or 1; -1 when it heads out of the plane or is free).

    A route's moves in the plane's two axes trace such a path on the projection, each entering a cell no
    cheaper than its line's cheapest and each change between those axes an elbow at least, while its moves
    across the plane only add cost: so this bounds the cost of every route to any cell of a line, and as the
    exact cost on a relaxed graph it is consistent. bits: the bucket queue's size (2^bits buckets, more than
    an entering cost plus an elbow)."""
    n = n1 * n2
    out = np.full(n * 2, -1, dtype=np.int64)
    closed = np.zeros(n * 2, dtype=np.bool_)
    nbuck = 1 << bits
    mask = nbuck - 1
    head = np.full(nbuck, -1, dtype=np.int64)
    cap = 1024
    pool_s = np.empty(cap, dtype=np.int64)
    pool_g = np.empty(cap, dtype=np.int64)
    pool_n = np.empty(cap, dtype=np.int64)
    pcount = 0
    for a in range(2):
        g0 = np.int64(we) if first >= 0 and first != a else np.int64(0)
        out[src * 2 + a] = g0
        pool_s[pcount] = src * 2 + a
        pool_g[pcount] = g0
        pool_n[pcount] = head[g0 & mask]
        head[g0 & mask] = pcount
        pcount += 1
    free_node = -1
    live = 2
    cur = np.int64(0)
    while live > 0:
        node = head[cur & mask]
        if node == -1:
            cur += 1
            continue
        head[cur & mask] = pool_n[node]
        us = pool_s[node]
        g = pool_g[node]
        pool_n[node] = free_node
        free_node = node
        live -= 1
        if closed[us] or g != out[us]:
            continue
        closed[us] = True
        u = us >> 1
        ua = us & 1
        u1 = u // n2
        u2 = u - u1 * n2
        for q in range(4):
            if q == 0:
                if u1 + 1 >= n1:
                    continue
                v = u + n2
            elif q == 1:
                if u1 == 0:
                    continue
                v = u - n2
            elif q == 2:
                if u2 + 1 >= n2:
                    continue
                v = u + 1
            else:
                if u2 == 0:
                    continue
                v = u - 1
            if linemin[v] < 0:
                continue
            va = q >> 1
            vs = v * 2 + va
            if closed[vs]:
                continue
            g2 = g + linemin[v] + (we if va != ua else 0)
            if out[vs] >= 0 and out[vs] <= g2:
                continue
            out[vs] = g2
            if free_node != -1:
                node = free_node
                free_node = pool_n[node]
            else:
                if pcount == cap:
                    cap *= 2
                    pool_s = _grow(pool_s, cap)
                    pool_g = _grow(pool_g, cap)
                    pool_n = _grow(pool_n, cap)
                node = pcount
                pcount += 1
            pool_s[node] = vs
            pool_g[node] = g2
            pool_n[node] = head[g2 & mask]
            head[g2 & mask] = node
            live += 1
    return out


def plan_fields(enter: np.ndarray, start: int, h0: int, we: int, bits: int, end: int = -1) -> np.ndarray:
    """The backward search's bounds from the start (`plane_field`), stacked as one int64 array: the plan (xy)
    with elbows, the elevations xz and yz with elbows, and the plan without elbows; offsets in that order
    are 0, 2 nx2 ny2, 2 nx2 ny2 + 2 nx2 nz2 and that plus 2 ny2 nz2. enter: the bordered (nx2, ny2, nz2)
    grid of entering costs; start: its flat index; h0: the start heading (search's numbering) or FREE.
    end (flat), for drainage: a route that never rises stays between the end's level and the start's, so
    only those levels count."""
    nx2, ny2, nz2 = enter.shape
    i, r = divmod(start, ny2 * nz2)
    j, k = divmod(r, nz2)
    klo, khi = (0, nz2 - 1) if end < 0 else (end % nz2, k)
    mxy, mxz, myz = line_mins(enter.ravel(), enter.shape, klo, khi)
    ax = -1 if h0 == FREE else h0 >> 1
    first = {2: 0 if ax == 0 else 1 if ax == 1 else -1,   # xy: x, y
             1: 0 if ax == 0 else 1 if ax == 2 else -1,   # xz: x, z
             0: 0 if ax == 1 else 1 if ax == 2 else -1}   # yz: y, z
    return np.concatenate([plane_field(mxy, nx2, ny2, i * ny2 + j, first[2], we, bits),
                           plane_field(mxz, nx2, nz2, i * nz2 + k, first[1], we, bits),
                           plane_field(myz, ny2, nz2, j * nz2 + k, first[0], we, bits),
                           plane_field(mxy, nx2, ny2, i * ny2 + j, first[2], 0, bits)])


def plan_from_end(enter: np.ndarray, start: int, end: int, hr: int, we: int, bits: int):
    """The plan (`plane_field` on the xy projection) from a drainage route's end, over the levels between the
    end's and the start's, for `slope_corridor`: (field, linemin). field[col * 2 + a] is the least cost of a
    path on the plan from the end back to column col whose last move (the route's first from col) is along
    horizontal axis a, charging each column entered on the way back its cheapest cell (linemin) and each
    change of axis an elbow, the route arriving at the end along hr's axis for free. A route from col pays
    that minus linemin[col], plus linemin at the end's column, at least."""
    nx2, ny2, nz2 = enter.shape
    i, r = divmod(end, ny2 * nz2)
    j, k = divmod(r, nz2)
    mxy, _, _ = line_mins(enter.ravel(), enter.shape, k, start % nz2)
    first = 0 if hr in (0, 1) else 1 if hr in (2, 3) else -1
    return plane_field(mxy, nx2, ny2, i * ny2 + j, first, we, bits), mxy


@numba.njit(cache=True, inline="always")
def _min_known(a, b):
    """The smaller of two field values, -1 standing for unknown (unreachable)."""
    if a < 0 or (b >= 0 and b < a):
        return b
    return a


@numba.njit(cache=True, inline="always")
def _plane_bound(field, at, col, a):
    """A plane field's bound for a route arriving at a cell of line col along in-plane axis a (0 or 1), or
    across the plane (a = 2: after its last in-plane move, along either axis); -1 where unreachable."""
    if a == 2:
        p0 = field[at + col * 2]
        p1 = field[at + col * 2 + 1]
        if p0 < 0 or (p1 >= 0 and p1 < p0):
            return p1
        return p0
    return field[at + col * 2 + a]


@numba.njit(cache=True, inline="always")
def _start_bound(plans, ny2, nz2, oxz, oyz, o0, i, j, k, a, dx, dy, dz, s0, wl, we):
    """The backward search's heuristic: a consistent lower bound on the cost of every route from the start
    to cell (i, j, k), displaced (dx, dy, dz) from it, arriving along axis a; -1 where no route from the start
    reaches the cell. The largest of four bounds, each consistent: each projection with elbows plus
    w_length x the moves across it, and the plan without elbows plus the elbows the displacement needs
    (_axis_elbows) and the vertical moves."""
    p = _plane_bound(plans, 0, i * ny2 + j, a if a < 2 else 2)
    if p < 0:
        return -1
    best = p + wl * abs(dz)
    p = _plane_bound(plans, oxz, i * nz2 + k, 0 if a == 0 else 1 if a == 2 else 2)
    if p < 0:
        return -1
    p += wl * abs(dy)
    if p > best:
        best = p
    p = _plane_bound(plans, oyz, j * nz2 + k, 0 if a == 1 else 1 if a == 2 else 2)
    if p < 0:
        return -1
    p += wl * abs(dx)
    if p > best:
        best = p
    p = _plane_bound(plans, o0, i * ny2 + j, 2) + we * _axis_elbows(dx, dy, dz, a, s0) + wl * abs(dz)
    if p > best:
        best = p
    return best


@numba.njit(cache=True, nogil=True)
def _bw_run(enter, shape, off, start, s0, wl, we, banned, plans, by, bz, bslot, bg, nbk, bhead, bp_s, bp_g, bp_n,
            bpc, bfree, blive, bcur, closed, want, max_closed, fstop):
    """The backward A* over (cell, axis) states, resumed until it closes state `want` (cell * 3 + axis; -1: any
    state of the start cell), runs dry or has closed max_closed states in all. Its state is passed in and
    returned: (bg, nbk, bp_s, bp_g, bp_n, bpc, bfree, blive, bcur, closed, found). It also stops once its f
    frontier passes fstop. bg holds H3 per brick slot
    with search.search's encoding (-(H3 + 1) closed, H3 + 1 queued, 0 never reached); bslot and bhead are
    updated in place. Every state whose f is below bcur is closed."""
    nx2, ny2, nz2 = shape
    syz = ny2 * nz2
    si, sj, sk = _ijk(start, syz, nz2)
    oxz, oyz, o0 = _plane_offsets(nx2, ny2, nz2)
    bmask = bhead.size - 1
    while blive > 0 and closed < max_closed:
        node = bhead[bcur & bmask]
        if node == -1:
            bcur += 1
            if bcur > fstop:
                break
            continue
        bhead[bcur & bmask] = bp_n[node]
        us = bp_s[node]
        gu = bp_g[node]
        bp_n[node] = bfree
        bfree = node
        blive -= 1
        u = us // 3
        ua = us - u * 3
        ui = u // syz
        uj = (u - ui * syz) // nz2
        uk = u - ui * syz - uj * nz2
        ub = bslot[_brick(ui, uj, uk, by, bz)] * 192 + _local(ui, uj, uk) * 3 + ua
        if bg[ub] != gu + 1:
            continue  # closed already, or a stale entry
        bg[ub] = -(gu + 1)
        closed += 1
        found = us == want or (want < 0 and u == start)
        # Predecessors: v = u - step(q) for the two headings q of axis ua, then any axis at v.
        gv0 = gu + np.int64(enter[u])  # the forward move into u pays entering u
        for q in range(2 * ua, 2 * ua + 2):
            if q == banned:
                continue
            v = u - off[q]
            if enter[v] < 0:
                continue
            vi = ui - _DI[q]
            vj = uj - _DJ[q]
            vk = uk - _DK[q]
            if _plane_bound(plans, 0, vi * ny2 + vj, 2) < 0:
                continue  # no route from the start passes there
            vb = _brick(vi, vj, vk, by, bz)
            vs = bslot[vb]
            if vs < 0:
                if nbk * 192 == bg.size:
                    bg = _grow(bg, 2 * bg.size)
                vs = nbk
                bslot[vb] = nbk
                nbk += 1
                bg[vs * 192:(vs + 1) * 192] = 0  # the pool may be a reused workspace
            vbase = vs * 192 + _local(vi, vj, vk) * 3
            # The projections' values at v, read once for its three axes (see _start_bound).
            cxy = (vi * ny2 + vj) * 2
            cxz = oxz + (vi * nz2 + vk) * 2
            cyz = oyz + (vj * nz2 + vk) * 2
            p0 = _min_known(plans[o0 + cxy], plans[o0 + cxy + 1])
            dxv = abs(vi - si)
            dyv = abs(vj - sj)
            dzv = abs(vk - sk)
            for va in range(3):
                gv = gv0 + (we if va != ua else 0)
                vx = vbase + va
                ov = bg[vx]
                if ov < 0 or (ov > 0 and ov - 1 <= gv):
                    continue
                if va == 0:
                    pxy = plans[cxy]
                    pxz = plans[cxz]
                    pyz = _min_known(plans[cyz], plans[cyz + 1])
                elif va == 1:
                    pxy = plans[cxy + 1]
                    pxz = _min_known(plans[cxz], plans[cxz + 1])
                    pyz = plans[cyz]
                else:
                    pxy = _min_known(plans[cxy], plans[cxy + 1])
                    pxz = plans[cxz + 1]
                    pyz = plans[cyz + 1]
                if pxy < 0 or pxz < 0 or pyz < 0:
                    continue  # no route from the start arrives there along that axis
                hb = max(pxy + wl * dzv, pxz + wl * dyv, pyz + wl * dxv,
                         p0 + we * _axis_elbows(vi - si, vj - sj, vk - sk, va, s0) + wl * dzv)
                bg[vx] = gv + 1
                fv = gv + hb
                if bfree != -1:
                    bn = bfree
                    bfree = bp_n[bn]
                else:
                    if bpc == bp_s.size:
                        bp_s = _grow(bp_s, 2 * bpc)
                        bp_g = _grow(bp_g, 2 * bpc)
                        bp_n = _grow(bp_n, 2 * bpc)
                    bn = bpc
                    bpc += 1
                bp_s[bn] = v * 3 + va
                bp_g[bn] = gv
                bp_n[bn] = bhead[fv & bmask]
                bhead[fv & bmask] = bn
                blive += 1
        if found:
            return bg, nbk, bp_s, bp_g, bp_n, bpc, bfree, blive, bcur, closed, True
    return bg, nbk, bp_s, bp_g, bp_n, bpc, bfree, blive, bcur, closed, False


def workspace() -> tuple:
    """Fresh work arrays for corridor_search (it grows them as it needs)."""
    return (np.zeros(256 * 192, dtype=np.int64), np.empty(1024, dtype=np.int64), np.empty(1024, dtype=np.int64),
            np.empty(1024, dtype=np.int64), np.zeros(256 * 384, dtype=np.int64), np.zeros(256 * 384, dtype=np.int8),
            np.zeros(256 * 384, dtype=np.int32))


@numba.njit(cache=True, inline="always")
def _kept(nbk, bpc, bfree, blive, bcur, closed):
    """The backward search's counters, as corridor_search's `keep` takes them back (see `kept_search`)."""
    out = np.empty(7, dtype=np.int64)
    out[0] = 1
    out[1] = nbk
    out[2] = bpc
    out[3] = bfree
    out[4] = blive
    out[5] = bcur
    out[6] = closed
    return out


def no_keep() -> tuple:
    """corridor_search's `keep` when there is no kept backward search: it starts one."""
    e = np.empty(0, dtype=np.int64)
    return (np.empty(0, dtype=np.int32), e, e, e, e, e, np.zeros(7, dtype=np.int64))


def kept_search(got: tuple) -> tuple:
    """What corridor_search returned, as its `keep` for the pipe's later searches: the backward search as it
    was left (H3 in bricks, their slots, the bucket queue and its pool, the counters), copied out of the work
    arrays that the thread's next search reuses."""
    bg, bslot, (_, bp_s, bp_g, bp_n, *_), bhead, scal = got[5], got[6], got[9], got[10], got[11]
    nbk, bpc = int(scal[1]), int(scal[2])
    return (bslot, bhead, bg[:nbk * 192].copy(), bp_s[:bpc].copy(), bp_g[:bpc].copy(), bp_n[:bpc].copy(), scal)


def kept_bytes(keep: tuple) -> int:
    return sum(a.nbytes for a in keep)


@numba.njit(cache=True, inline="always")
def _fwd_bound(bg, bslot, bk, i, j, k, m, hr, ei, ej, ek, si, sj, sk, s0, wl, we, table, plans, ny2, nz2, oxz, oyz,
               o0, front):
    """The forward search's heuristic for state (cell (i, j, k), heading m) with the backward search as it is
    now: H3(cell, axis m) where it is closed; else the larger of the Manhattan and elbow bound and front - hb
    (front: every backward state whose f is below it is closed, and an open one has H3 + hb >= front); -1
    where the backward search ran dry (front < 0) without closing it: it cannot reach the end."""
    bkb = bslot[bk]
    hv = bg[bkb * 192 + _local(i, j, k) * 3 + (m >> 1)] if bkb >= 0 else np.int64(0)
    if hv < 0:
        return -hv - 1
    if front < 0:
        return np.int64(-1)
    dx = ei - i
    dy = ej - j
    dz = ek - k
    code = (((dx > 0) - (dx < 0)) + 1) * 9 + (((dy > 0) - (dy < 0)) + 1) * 3 + ((dz > 0) - (dz < 0)) + 1
    h = wl * (abs(dx) + abs(dy) + abs(dz)) + we * table[code, m, hr]
    hb = _start_bound(plans, ny2, nz2, oxz, oyz, o0, i, j, k, m >> 1, i - si, j - sj, k - sk, s0, wl, we)
    if hb >= 0 and front - hb > h:
        h = front - hb
    return h


@numba.njit(cache=True, nogil=True)
def corridor_search(enter, benter, shape, start, h0, end, hr, wl, we, table, bbits, tiebreak, limit, banned,
                    max_expanded, plans, max_closed, ws, first_closed, keep):
    """The minimum-cost route from start to end (flat indices into the bordered grid `enter` of `shape`).

    h0: the start heading or FREE; hr: the end's required heading or FREE. table: search.elbow_table().
    bbits: the backward bucket queue has 2^bbits buckets (more than the rise of its f over one push).
    tiebreak: among equal-cost arrivals at a state keep the one with fewer elbows. limit: give up once f
    exceeds it. banned: a heading no move may take (+z, 4, for drainage), or -1. max_expanded: give up after
    that many expansions (cost -2). plans: `plan_fields` from the start. max_closed: the backward search's
    steps each time the forward search is about to expand a state it has not closed (fewer only loosen the
    bound). ws: the work arrays (bg, bp_s, bp_g, bp_n, fg, fpar, fel) of an earlier search, or `workspace()`:
    their contents are not read, and pages already touched fault no more. first_closed: give up (cost -3)
    if the backward search has not reached the start after closing that many states.
    benter: the grid the backward search walks, `enter` itself or one that `enter` only restricts (cells
    removed, costs added: the pipe's grid with nothing placed), so that its H3 bounds the cost to go on
    `enter` too; plans are of benter. keep: a backward search on benter as an earlier search left it
    (`kept_search`), resumed from a copy in the work arrays, or `no_keep()` to start one.

    The backward A* over (cell, axis) states (H3, the cost-to-go with reversals along an axis free: a
    relaxation) runs from the end until it closes the start cell. The forward A* over (cell, heading) then
    takes h(c, m) = H3(c, axis m) where the backward search has closed that state, else the larger of the
    room search's Manhattan and elbow bound and front - hb(c, axis m), front being the backward search's f
    frontier (every state below it is closed) and hb its consistent bound from the start (an open state has
    H3 + hb >= front): all lower bounds on the cost to go. As a state comes off the queue the backward search
    is resumed by up to max_closed steps towards it and its bound re-evaluated; a state whose key rose goes
    back in, and states that get cheaper are reopened, so the first goal off the queue is optimal whatever
    the backward search closed.

    Returns (cost, path of flat indices from start to end, states expanded, states the backward search
    closed, bricks allocated, and the backward search as it was left: bg, bslot, its f frontier and whether
    it ran dry, for `slope_corridor`; the work arrays, for the next search; and its bucket queue's heads and
    counters, for `kept_search`); cost -1 when no route costs at most `limit`."""
    nx2, ny2, nz2 = shape
    syz = ny2 * nz2
    off = np.array([syz, -syz, nz2, -nz2, 1, -1], dtype=np.int64)
    bx = (nx2 + 3) >> 2
    by = (ny2 + 3) >> 2
    bz = (nz2 + 3) >> 2
    si, sj, sk = _ijk(start, syz, nz2)
    ei, ej, ek = _ijk(end, syz, nz2)
    s0 = -1 if h0 == FREE else h0 >> 1
    big = np.int64(1) << np.int64(62)
    oxz, oyz, o0 = _plane_offsets(nx2, ny2, nz2)
    ks = keep[6]
    if ks[0] == 1:
        # A kept backward search (of this pipe, on `benter`): resumed from where it was left, in this thread's
        # work arrays, so the kept one stays as it was.
        bslot = keep[0].copy()
        bhead = keep[1].copy()
        bmask = bhead.size - 1
        nbk = ks[1]
        bpc = ks[2]
        bfree = ks[3]
        blive = ks[4]
        bcur = ks[5]
        closed_b = ks[6]
        bg = ws[0] if ws[0].size >= keep[2].size else np.zeros(2 * keep[2].size, dtype=np.int64)
        bg[:keep[2].size] = keep[2]
        bp_s = ws[1] if ws[1].size >= keep[3].size else np.empty(2 * keep[3].size, dtype=np.int64)
        bp_g = ws[2] if ws[2].size >= keep[3].size else np.empty(2 * keep[3].size, dtype=np.int64)
        bp_n = ws[3] if ws[3].size >= keep[3].size else np.empty(2 * keep[3].size, dtype=np.int64)
        bp_s[:keep[3].size] = keep[3]
        bp_g[:keep[3].size] = keep[4]
        bp_n[:keep[3].size] = keep[5]
        found = False
        sb = bslot[_brick(si, sj, sk, by, bz)]
        if sb >= 0:
            for q in range(3):
                if bg[sb * 192 + _local(si, sj, sk) * 3 + q] < 0:
                    found = True
    else:
        # The backward search, started at the end along each axis: H3 = 0, or an elbow where the end wants
        # another.
        bslot = np.full(bx * by * bz, -1, dtype=np.int32)
        bg = ws[0]
        nbk = 1
        bslot[_brick(ei, ej, ek, by, bz)] = 0
        bg[:192] = 0
        bhead = np.full(1 << bbits, -1, dtype=np.int64)
        bmask = bhead.size - 1
        bp_s = ws[1]
        bp_g = ws[2]
        bp_n = ws[3]
        bcur = big
        bpc = 0
        for q in range(3):
            g0 = np.int64(0) if hr == FREE or (hr >> 1) == q else np.int64(we)
            hb = _start_bound(plans, ny2, nz2, oxz, oyz, o0, ei, ej, ek, q, ei - si, ej - sj, ek - sk, s0, wl, we)
            if hb < 0:
                continue  # no route from the start arrives there along that axis
            bg[_local(ei, ej, ek) * 3 + q] = g0 + 1
            f0 = g0 + hb
            bp_s[bpc] = end * 3 + q
            bp_g[bpc] = g0
            bp_n[bpc] = bhead[f0 & bmask]
            bhead[f0 & bmask] = bpc
            bpc += 1
            if f0 < bcur:
                bcur = f0
        bfree = -1
        blive = bpc
        closed_b = 0
        found = False
    if not found:
        # Phase 1: until the start cell is closed (or it cannot reach the end).
        bg, nbk, bp_s, bp_g, bp_n, bpc, bfree, blive, bcur, closed_b, found = _bw_run(
            benter, shape, off, start, s0, wl, we, banned, plans, by, bz, bslot, bg, nbk, bhead, bp_s, bp_g, bp_n, bpc,
            bfree, blive, bcur, closed_b, -1, first_closed, limit)
    if not found:
        # Dry: no route; past the limit: none within it (the start's f is its cost-to-go, below every route's
        # cost); else out of budget.
        code = -1 if blive == 0 or bcur > limit else -3
        return (code, np.empty(0, dtype=np.int64), 0, closed_b, nbk, bg, bslot, bcur, blive == 0,
                (bg, bp_s, bp_g, bp_n, ws[4], ws[5], ws[6]),
                bhead, _kept(nbk, bpc, bfree, blive, bcur, closed_b))
    # Forward states: g + 1 open, -(g + 1) closed, 0 never reached; par the predecessor heading; el elbows.
    fslot = np.full(bx * by * bz, -1, dtype=np.int32)
    fg = ws[4]
    fpar = ws[5]
    fel = ws[6]
    fcap = fg.size // 384
    nf = 0
    # A binary heap by (key, then larger g); an entry is stale unless its g is its state's open g.
    cap = 1024
    hf = np.empty(cap, dtype=np.int64)
    hg = np.empty(cap, dtype=np.int64)
    hs = np.empty(cap, dtype=np.int64)
    live = 0
    goal = 6 * nx2 * syz
    goal_cost = big
    goal_h = -1
    goal_e = 0
    expanded = 0

    # The start as a pseudo-state expanded first: its moves are the seeds.
    s = -1
    cell = start
    hd = h0
    gs = np.int64(0)
    els = 0
    ci = si
    cj = sj
    ck = sk
    while True:
        if cell == end and s >= 0:
            if hr == FREE or hd == hr:
                t = 0
            elif hd == (hr ^ 1):
                t = -1  # entering the end against its heading would need a U-turn
            else:
                t = we
            if t >= 0:
                e2 = els + (1 if hr != FREE and hd != hr else 0)
                if gs + t < goal_cost or (tiebreak and gs + t == goal_cost and e2 < goal_e):
                    better = gs + t < goal_cost
                    goal_cost = gs + t
                    goal_h = hd
                    goal_e = e2
                    if better:
                        if live == hf.size:
                            hf = _grow(hf, 2 * live)
                            hg = _grow(hg, 2 * live)
                            hs = _grow(hs, 2 * live)
                        _heap_push(hf, hg, hs, live, goal_cost, goal_cost, goal)
                        live += 1
        else:
            for m in range(6):
                if m == banned or (hd != FREE and m == (hd ^ 1)):
                    continue
                nb = cell + off[m]
                c = np.int64(enter[nb])
                if c < 0 or nb == start:
                    continue
                ni = ci + _DI[m]
                nj = cj + _DJ[m]
                nk = ck + _DK[m]
                bk = _brick(ni, nj, nk, by, bz)
                sl = fslot[bk]
                if sl < 0:
                    if nf == fcap:
                        fcap *= 2
                        fg = _grow(fg, fcap * 384)
                        fpar = _grow(fpar, fcap * 384)
                        fel = _grow(fel, fcap * 384)
                    sl = nf
                    fslot[bk] = nf
                    nf += 1
                    fg[sl * 384:(sl + 1) * 384] = 0  # the pool may be a reused workspace
                    fel[sl * 384:(sl + 1) * 384] = 0
                idx = sl * 384 + _local(ni, nj, nk) * 6 + m
                old = fg[idx]
                known = old - 1 if old > 0 else -old - 1  # the best g found so far (closed or open)
                turn = hd != FREE and m != hd
                g2 = gs + c + (we if turn else 0)
                e2 = els + (1 if turn else 0)
                if old != 0 and g2 > known:
                    continue
                if old != 0 and g2 == known:
                    if tiebreak and old > 0 and e2 < fel[idx]:
                        fpar[idx] = hd if s >= 0 else FROM_START
                        fel[idx] = e2
                    continue
                h = _fwd_bound(bg, bslot, bk, ni, nj, nk, m, hr, ei, ej, ek, si, sj, sk, s0, wl, we, table, plans,
                               ny2, nz2, oxz, oyz, o0, bcur if blive > 0 else -1)
                if h < 0:
                    continue  # the backward search closed every state that can reach the end, not this one
                f = g2 + h
                if f > limit:
                    continue
                fg[idx] = g2 + 1  # opened, or reopened with a cheaper g
                fpar[idx] = hd if s >= 0 else FROM_START
                fel[idx] = e2
                if live == hf.size:
                    hf = _grow(hf, 2 * live)
                    hg = _grow(hg, 2 * live)
                    hs = _grow(hs, 2 * live)
                _heap_push(hf, hg, hs, live, f, g2, nb * 6 + m)
                live += 1
        # The next state to expand: its key is re-evaluated with what the backward search knows now (after up
        # to `max_closed` more of its steps towards this state), and put back if that raised it.
        s = -1
        while live > 0:
            f, st = _heap_pop(hf, hg, hs, live)
            live -= 1
            if f > limit or f > goal_cost:
                break
            if st == goal:
                break  # the first goal off the queue has the least cost
            cell = st // 6
            m = st - cell * 6
            ci = cell // syz
            cj = (cell - ci * syz) // nz2
            ck = cell - ci * syz - cj * nz2
            bk = _brick(ci, cj, ck, by, bz)
            idx = fslot[bk] * 384 + _local(ci, cj, ck) * 6 + m
            v = fg[idx]
            if v <= 0:
                continue  # closed already: a stale entry, or one of a state reopened and expanded since
            gcur = v - 1
            bkb = bslot[bk]
            if blive > 0 and (bkb < 0 or bg[bkb * 192 + _local(ci, cj, ck) * 3 + (m >> 1)] >= 0):
                bg, nbk, bp_s, bp_g, bp_n, bpc, bfree, blive, bcur, closed_b, found = _bw_run(
                    benter, shape, off, start, s0, wl, we, banned, plans, by, bz, bslot, bg, nbk, bhead, bp_s, bp_g,
                    bp_n, bpc, bfree, blive, bcur, closed_b, cell * 3 + (m >> 1), closed_b + max_closed, big)
            h = _fwd_bound(bg, bslot, bk, ci, cj, ck, m, hr, ei, ej, ek, si, sj, sk, s0, wl, we, table, plans, ny2,
                           nz2, oxz, oyz, o0, bcur if blive > 0 else -1)
            if h < 0:
                fg[idx] = -v  # it cannot reach the end
                continue
            if gcur + h > f:  # the bound rose since this entry was made (or g fell): queue it again
                if live == hf.size:
                    hf = _grow(hf, 2 * live)
                    hg = _grow(hg, 2 * live)
                    hs = _grow(hs, 2 * live)
                _heap_push(hf, hg, hs, live, gcur + h, gcur, st)
                live += 1
                continue
            fg[idx] = -v
            s = st
            hd = m
            gs = gcur
            els = fel[idx]
            break
        if s < 0:
            break
        expanded += 1
        if expanded > max_expanded:
            return (-2, np.empty(0, dtype=np.int64), expanded, closed_b, nf + nbk, bg, bslot, bcur, blive == 0,
                    (bg, bp_s, bp_g, bp_n, fg, fpar, fel),
                    bhead, _kept(nbk, bpc, bfree, blive, bcur, closed_b))

    if goal_h < 0:
        return (-1, np.empty(0, dtype=np.int64), expanded, closed_b, nf + nbk, bg, bslot, bcur, blive == 0,
                (bg, bp_s, bp_g, bp_n, fg, fpar, fel),
                    bhead, _kept(nbk, bpc, bfree, blive, bcur, closed_b))
    # Walk back: the predecessor of (cell, h) is cell - step(h), with the heading stored in par.
    n = 1
    cell = end
    hd = goal_h
    while True:
        ci = cell // syz
        cj = (cell - ci * syz) // nz2
        ck = cell - ci * syz - cj * nz2
        p = fpar[fslot[_brick(ci, cj, ck, by, bz)] * 384 + _local(ci, cj, ck) * 6 + hd]
        n += 1
        if p == FROM_START:
            break
        cell -= off[hd]
        hd = p
    path = np.empty(n, dtype=np.int64)
    cell = end
    hd = goal_h
    i = n - 1
    while True:
        path[i] = cell
        i -= 1
        ci = cell // syz
        cj = (cell - ci * syz) // nz2
        ck = cell - ci * syz - cj * nz2
        p = fpar[fslot[_brick(ci, cj, ck, by, bz)] * 384 + _local(ci, cj, ck) * 6 + hd]
        if p == FROM_START:
            break
        cell -= off[hd]
        hd = p
    path[0] = start
    return (goal_cost, path, expanded, closed_b, nf + nbk, bg, bslot, bcur, blive == 0,
            (bg, bp_s, bp_g, bp_n, fg, fpar, fel),
                    bhead, _kept(nbk, bpc, bfree, blive, bcur, closed_b))


@numba.njit(cache=True, inline="always")
def _descents(hxy, r, m, max_run, hr):
    """The elbows the forced descents add to those of a route's plan: with hxy level cells still to go (at
    least) and r of the max_run allowed used since the last move down, the route needs S further descents,
    S >= (hxy - (max_run - r)) / max_run. Each has two elbows, of which the plan counts at most one (the
    change of horizontal axis across it, if any); a route heading down (m = 5) that must still run level or
    end level also turns out of its descent, which the plan does not count. Consistent on labels (cell,
    heading, run) beside the plan's bound from the end (see slope_corridor)."""
    need = hxy - (max_run - r)
    segs = (need + max_run - 1) // max_run if need > 0 else 0
    if m == 5 and (hxy > 0 or (hr != FREE and hr < 4)):
        segs += 1
    return segs


@numba.njit(cache=True, inline="always")
def _drop_elbows(hxy, r, m, max_run):
    """The fewest elbows still needed for the drops a run limit forces: with hxy level cells still to go (at
    least), r of the max_run allowed used since the last move down, and heading m, the route needs S further
    separate descents, S >= (hxy - (max_run - r)) / max_run; each costs an elbow into it and one out of it,
    but the last may end the route (heading down), and a route heading down (m = 5, in a descent) leaves it
    first. Consistent on labels (cell, heading, run): a move cuts this by no more than the elbow it pays."""
    need = hxy - (max_run - r)
    if need <= 0:
        return 0
    segs = (need + max_run - 1) // max_run
    return 2 * segs if m == 5 else 2 * segs - 1


@numba.njit(cache=True, nogil=True)
def slope_corridor(enter, shape, start, h0, end, hr, wl, we, table, max_run, limit, plans, bg, bslot, F, dry, pend,
                   lmin, ends):
    """search.slope_search on a large grid: drainage that never rises and runs at most max_run cells level
    between two moves down (and within `ends`, as there), over labels (cell, heading, run), guided by what `corridor_search` left of its
    backward drainage search (bg, bslot, F, dry).

    The heuristic is the larger of two consistent bounds: that of the drainage route without the run limit
    (which relaxes this one: the exact H3 where the backward search closed the state, else the larger of
    F - hb and the Manhattan and elbow bound), and w_length x Manhattan plus w_elbow x the larger of the
    elbows an empty room needs and those the forced descents need (_drop_elbows). A label that would need
    more descents than the levels it still has to fall is dropped. The second bound depends on the run, so a
    label is dominated by one settled earlier at its (cell, heading) that runs no longer and cost no more
    (each state keeps one such label). A third bound, consistent on labels: the plan from the end
    (`plan_from_end`: pend, lmin), the levels still to fall, and the elbows the descents add (_descents).
    Labels are queued in a binary heap by f, then the larger g. Returns (cost, path, labels expanded); cost
    -1 when there is no route within `limit`."""
    nx2, ny2, nz2 = shape
    syz = ny2 * nz2
    off = np.array([syz, -syz, nz2, -nz2, 1, -1], dtype=np.int64)
    by = (ny2 + 3) >> 2
    bz = (nz2 + 3) >> 2
    bx = (nx2 + 3) >> 2
    si, sj, sk = _ijk(start, syz, nz2)
    ei, ej, ek = _ijk(end, syz, nz2)
    s0 = -1 if h0 == FREE else h0 >> 1
    oxz, oyz, o0 = _plane_offsets(nx2, ny2, nz2)
    lend = lmin[ei * ny2 + ej]
    # Per state, one settled label's run and cost (run max_run + 1: none yet), in bricks.
    rslot = np.full(bx * by * bz, -1, dtype=np.int32)
    rbest = np.full(256 * 384, max_run + 1, dtype=np.int32)
    gbest = np.zeros(256 * 384, dtype=np.int64)
    nr = 0
    lab_s, lab_r, lab_g, lab_p, hf, hg, hs = label_pool(1024)
    nlab = 0
    live = 0
    expanded = 0
    goal = -1
    goal_cost = -1
    cell = start
    hd = h0
    run = max_run - ends[0]  # the start's first level run may be shorter (ends)
    gs = np.int64(0)
    cur = -1
    while True:
        at_end = cell == end and cur >= 0
        if at_end and hd == (hr ^ 1) and hr != FREE:
            pushes = 0  # entering the end against its heading would need a U-turn
        else:
            pushes = 1 if at_end else 6
        for m in range(pushes):
            if at_end:
                s2 = -1  # the end as a label of its own, queued at its final cost: the first off the queue wins
                r2 = 0
                g2 = gs + (0 if hr == FREE or hd == hr else we)
                f = g2
            else:
                if m == 4 or (hd != FREE and m == (hd ^ 1)):
                    continue
                nb = cell + off[m]
                c = enter[nb]
                if c < 0 or nb == start:
                    continue
                r2 = 0 if m == 5 else run + 1
                if r2 > max_run:
                    continue
                if nb == end and (run > ends[2] if m == 5 else r2 > ends[1]):
                    continue  # into the end: a drop after at most ends[2] level moves, else at most ends[1] level
                g2 = gs + c + (we if hd != FREE and m != hd else 0)
                ni = nb // syz
                nj = (nb - ni * syz) // nz2
                nk = nb - ni * syz - nj * nz2
                bk = _brick(ni, nj, nk, by, bz)
                sl = rslot[bk]
                if sl >= 0:
                    ix = sl * 384 + _local(ni, nj, nk) * 6 + m
                    if rbest[ix] <= r2 and gbest[ix] <= g2:
                        continue  # a label settled there already runs no longer, and cost no more
                s2 = nb * 6 + m
                if nb == end:
                    hh = np.int64(0 if hr == FREE or m == hr else we)
                else:
                    dx = ei - ni
                    dy = ej - nj
                    dz = ek - nk
                    drops = _drop_elbows(abs(dx) + abs(dy), r2, m, max_run)
                    if drops > 0 and (drops + 1) // 2 > -dz:
                        continue  # more descents needed than levels left to fall
                    code = (((dx > 0) - (dx < 0)) + 1) * 9 + (((dy > 0) - (dy < 0)) + 1) * 3 \
                        + ((dz > 0) - (dz < 0)) + 1
                    el = table[code, m, hr]
                    manh = wl * (abs(dx) + abs(dy) + abs(dz))
                    hh = manh + we * (el if el > drops else drops)
                    # The plan from the end (entering costs and changes of horizontal axis), the levels still to
                    # fall, and the elbows the descents add to the plan's.
                    col = ni * ny2 + nj
                    p0 = pend[col * 2]
                    p1 = pend[col * 2 + 1]
                    if m < 4:  # heading along a horizontal axis: turning to the other costs an elbow
                        if m >= 2:
                            p0, p1 = p1, p0
                        if p1 >= 0 and (p0 < 0 or p1 + we < p0):
                            p0 = p1 + we
                    elif p0 < 0 or (p1 >= 0 and p1 < p0):
                        p0 = p1
                    if p0 < 0:
                        continue  # the end cannot be reached on the plan from there
                    pe = p0 - lmin[col] + lend + wl * abs(dz) + we * _descents(abs(dx) + abs(dy), r2, m, max_run, hr)
                    if pe > hh:
                        hh = pe
                    bkb = bslot[bk]
                    hv = bg[bkb * 192 + _local(ni, nj, nk) * 3 + (m >> 1)] if bkb >= 0 else np.int64(0)
                    if hv < 0:
                        if -hv - 1 > hh:
                            hh = -hv - 1
                    elif dry:
                        continue  # the backward search closed every state that can reach the end
                    else:
                        hb = _start_bound(plans, ny2, nz2, oxz, oyz, o0, ni, nj, nk, m >> 1, ni - si, nj - sj,
                                          nk - sk, s0, wl, we)
                        if hb >= 0 and F - hb > hh:
                            hh = F - hb
                f = g2 + hh
                if f > limit:
                    continue
            lab_s, lab_r, lab_g, lab_p = add_label(lab_s, lab_r, lab_g, lab_p, nlab, s2, r2, g2, cur)
            if live == hf.size:
                hf = _grow(hf, 2 * live)
                hg = _grow(hg, 2 * live)
                hs = _grow(hs, 2 * live)
            _heap_push(hf, hg, hs, live, f, g2, nlab)
            live += 1
            nlab += 1
        # The next label that is not dominated.
        found = False
        while live > 0:
            f, lab = _heap_pop(hf, hg, hs, live)
            live -= 1
            s = lab_s[lab]
            if s < 0:
                goal = lab
                goal_cost = lab_g[lab]
                break
            c2 = s // 6
            m2 = s - c2 * 6
            ci = c2 // syz
            cj = (c2 - ci * syz) // nz2
            ck = c2 - ci * syz - cj * nz2
            bk = _brick(ci, cj, ck, by, bz)
            sl = rslot[bk]
            if sl < 0:
                if nr * 384 == rbest.size:
                    old = rbest
                    rbest = np.full(2 * old.size, max_run + 1, dtype=np.int32)
                    rbest[:old.size] = old
                    gbest = _grow(gbest, 2 * old.size)
                sl = nr
                rslot[bk] = nr
                nr += 1
            ix = sl * 384 + _local(ci, cj, ck) * 6 + m2
            r1 = lab_r[lab]
            g1 = lab_g[lab]
            if rbest[ix] <= r1 and gbest[ix] <= g1:
                continue
            if r1 < rbest[ix] or (r1 == rbest[ix] and g1 < gbest[ix]):
                rbest[ix] = r1
                gbest[ix] = g1
            found = True
            break
        if goal >= 0 or not found:
            break
        expanded += 1
        cur = lab
        cell = s // 6
        hd = s - cell * 6
        run = lab_r[lab]
        gs = lab_g[lab]
    if goal < 0:
        return -1, np.empty(0, dtype=np.int64), expanded
    return goal_cost, label_path(lab_p, lab_s, goal, start), expanded
