"""Kernels for branched networks on the (cell, heading) state space (pipetool.solvers.tree drives them).

Cells are flat indices into the grid with a one-cell border (as solvers.search), `enter[c]` the cost of
entering cell c (-1 where blocked), a state `c * 6 + h` a pipe in cell c that arrived moving along heading
h. Trees are oriented from their root (the source; a drainage network's outlet) to their terminals, which
are leaves; a tee is a cell other than a port where a branch leaves. `banned` is a heading no move may take
(-1 for none). Costs are exact integers: the tree's cost is the sum of its cells' entering costs plus
w_elbow per elbow and w_tee per tee, where a cell's fitting is read off the directions of its ends
(network.fitting).
"""

from __future__ import annotations

import numpy as np

from ..jit import numba

INF = np.int64(1) << np.int64(60)
#: choice[] codes: -1 a terminal's leaf (or unset), 0..5 a pass on along that heading, TEE + S1*36 + m1*6 + m2
#: a tee whose children leave along m1 (the terminals of subset S1) and m2 (the rest).
TEE = 1000


@numba.njit(cache=True, nogil=True, inline="always")
def _fit(h, m1, m2, we, wt):
    """A tee's cost: entered along h, children leaving along m1 and m2; an elbow too unless two ends are
    collinear (the run goes straight on, or the branches leave back to back)."""
    if m1 == h or m2 == h or m1 == (m2 ^ 1):
        return wt
    return wt + we


@numba.njit(cache=True, nogil=True)
def _push(hv, hs, n, v, s):
    i = n
    while i > 0:
        p = (i - 1) >> 1
        if hv[p] <= v:
            break
        hv[i] = hv[p]
        hs[i] = hs[p]
        i = p
    hv[i] = v
    hs[i] = s


@numba.njit(cache=True, nogil=True)
def _pop(hv, hs, n):
    """Remove the smallest of n items (the caller then has n - 1); returns (value, state)."""
    v0 = hv[0]
    s0 = hs[0]
    n -= 1
    lv = hv[n]
    ls = hs[n]
    i = 0
    while True:
        c = 2 * i + 1
        if c >= n:
            break
        if c + 1 < n and hv[c + 1] < hv[c]:
            c += 1
        if hv[c] >= lv:
            break
        hv[i] = hv[c]
        hs[i] = hs[c]
        i = c
    if n > 0:
        hv[i] = lv
        hs[i] = ls
    return v0, s0


@numba.njit(cache=True, nogil=True)
def _push_grow(hv, hs, n, v, st):
    """Push onto a heap that may be full: returns the (possibly new) arrays."""
    if n == hv.shape[0]:
        hv2 = np.empty(2 * n, dtype=np.int64)
        hs2 = np.empty(2 * n, dtype=np.int64)
        hv2[:n] = hv[:n]
        hs2[:n] = hs[:n]
        hv, hs = hv2, hs2
    _push(hv, hs, n, v, st)
    return hv, hs


@numba.njit(cache=True, nogil=True, inline="always")
def _pass_through(enter, offs, T, choice, port, banned, we, limit, s, val, moved):
    """propagate's step from settled state s (cost val): the passes through its predecessor cell p that get
    cheaper, within `limit`, are lowered in T and choice and listed in moved; returns how many (to queue)."""
    v = s // 6
    h = s - v * 6
    p = v - offs[h]
    if enter[p] < 0 or port[p]:
        return 0
    base = val + enter[v]
    k = 0
    for h2 in range(6):
        if h2 == (h ^ 1) or h2 == banned:
            continue
        nv = base + (we if h2 != h else 0)
        t = p * 6 + h2
        if nv < T[t] and nv <= limit:
            T[t] = nv
            choice[t] = h
            moved[k] = t
            k += 1
    return k


#: propagate uses a bucket queue (one bucket per cost up to its limit) when the limit is at most this, else a
#: binary heap.
BUCKET_LIMIT = 1 << 22


@numba.njit(cache=True, nogil=True)
def propagate(enter, offs, T, choice, port, banned, we, limit):
    """Dreyfus-Wagner's path step for one subset, backwards: from the states whose subtree cost T is known
    (the subset's tees, or its terminal), T[p, h'] = min over moves h from p of w_elbow [h != h'] +
    enter[p + h] + T[p + h, h], a pass through cell p (never a port). States costing more than `limit` are
    left at INF (they cannot be part of a tree costing at most that).

    Costs are integers no larger than `limit`, so a Dijkstra on a bucket per cost (Dial's) settles them in
    order without a heap's log factor; a binary heap where the limit is too large for buckets."""
    if 0 <= limit <= BUCKET_LIMIT:
        _propagate_buckets(enter, offs, T, choice, port, banned, we, limit)
    else:
        _propagate_heap(enter, offs, T, choice, port, banned, we, limit)


@numba.njit(cache=True, nogil=True)
def _propagate_buckets(enter, offs, T, choice, port, banned, we, limit):
    """propagate with a bucket per cost 0..limit: each push a node (state, next) of a pool, popped from the
    head of its bucket, so a push into the bucket being emptied (a zero-cost move) is taken in turn."""
    nstate = T.shape[0]
    head = np.full(limit + 1, -1, dtype=np.int64)
    cap = max(nstate // 4, 1024)
    pst = np.empty(cap, dtype=np.int64)
    pnx = np.empty(cap, dtype=np.int64)
    moved = np.empty(6, dtype=np.int64)
    n = 0
    for s in range(nstate):
        val = T[s]
        if val <= limit:  # one dearer expands nothing: every move from it costs more than the limit
            if n == cap:
                pst, pnx, cap = _grow_pool(pst, pnx, cap)
            pst[n] = s
            pnx[n] = head[val]
            head[val] = n
            n += 1
    for b in range(limit + 1):
        while head[b] != -1:
            node = head[b]
            head[b] = pnx[node]
            s = pst[node]
            if T[s] != b:
                continue  # stale: the state was reached cheaper since
            for q in range(_pass_through(enter, offs, T, choice, port, banned, we, limit, s, b, moved)):
                t = moved[q]
                if n == cap:
                    pst, pnx, cap = _grow_pool(pst, pnx, cap)
                pst[n] = t
                pnx[n] = head[T[t]]
                head[T[t]] = n
                n += 1


@numba.njit(cache=True, nogil=True)
def _grow_pool(pst, pnx, cap):
    pst2 = np.empty(2 * cap, dtype=np.int64)
    pnx2 = np.empty(2 * cap, dtype=np.int64)
    pst2[:cap] = pst
    pnx2[:cap] = pnx
    return pst2, pnx2, 2 * cap


@numba.njit(cache=True, nogil=True)
def _propagate_heap(enter, offs, T, choice, port, banned, we, limit):
    """propagate on a binary heap (any limit)."""
    nstate = T.shape[0]
    hv = np.empty(1024, dtype=np.int64)
    hs = np.empty(1024, dtype=np.int64)
    moved = np.empty(6, dtype=np.int64)
    n = 0
    for s in range(nstate):
        if T[s] < INF:
            hv, hs = _push_grow(hv, hs, n, T[s], s)
            n += 1
    while n > 0:
        val, s = _pop(hv, hs, n)
        n -= 1
        if val != T[s]:
            continue
        for q in range(_pass_through(enter, offs, T, choice, port, banned, we, limit, s, val, moved)):
            hv, hs = _push_grow(hv, hs, n, T[moved[q]], moved[q])
            n += 1


@numba.njit(cache=True, nogil=True)
def tees(enter, offs, T, choice, S, port, banned, we, wt, limit):
    """Dreyfus-Wagner's merge step: T[S] at every cell v (not a port) where the subset's terminals split
    into two children, each a subtree of a smaller subset already in T."""
    ncell = enter.shape[0]
    out = T[S]
    cho = choice[S]
    for v in range(ncell):
        if enter[v] < 0 or port[v]:
            continue
        S1 = (S - 1) & S
        while S1 > 0:
            S2 = S ^ S1
            for m1 in range(6):
                if m1 == banned:
                    continue
                u1 = v + offs[m1]
                if enter[u1] < 0:
                    continue
                a = T[S1, u1 * 6 + m1]
                if a >= INF:
                    continue
                a += enter[u1]
                for m2 in range(m1 + 1, 6):
                    if m2 == banned:
                        continue
                    u2 = v + offs[m2]
                    if enter[u2] < 0:
                        continue
                    b = T[S2, u2 * 6 + m2]
                    if b >= INF:
                        continue
                    c = a + b + enter[u2]
                    if c > limit:
                        continue
                    for h in range(6):
                        if h == banned or (h ^ 1) == m1 or (h ^ 1) == m2:
                            continue
                        val = c + _fit(h, m1, m2, we, wt)
                        t = v * 6 + h
                        if val < out[t] and val <= limit:
                            out[t] = val
                            cho[t] = TEE + S1 * 36 + m1 * 6 + m2
            S1 = (S1 - 1) & S


@numba.njit(cache=True, nogil=True)
def _hh(v, hd, hg, hgh, wl, we, table, ny2, nz2, fields, rows):
    """A*'s heuristic towards the nearest of the goal cells hg (required headings hgh, 6 for any): the least
    over them of w_length x Manhattan + w_elbow x the fewest elbows in empty space (solvers.exact's table),
    each consistent, so their minimum is; 0 without goals. With `rows`, fields[rows[n]] is goal n's cell
    field (search.cell_cost_to_go: the least sum of entering costs still to pay), taken where larger than
    the Manhattan term. With hgh[0] = -1, hg is a box all the goals lie
    in instead (a detached subtree's), and the heuristic w_length x the L1 distance to it."""
    if hg.shape[0] == 0:
        return 0
    i = v // (ny2 * nz2)
    r = v - i * ny2 * nz2
    j = r // nz2
    k = r - j * nz2
    if hgh[0] < 0:  # hg = (-1, lo_i, lo_j, lo_k, hi_i, hi_j, hi_k): w_length x the L1 distance to that box
        return wl * (max(hg[1] - i, 0, i - hg[4]) + max(hg[2] - j, 0, j - hg[5]) + max(hg[3] - k, 0, k - hg[6]))
    best = INF
    for n in range(hg.shape[0]):
        g = hg[n]
        gi = g // (ny2 * nz2)
        r = g - gi * ny2 * nz2
        gj = r // nz2
        gk = r - gj * nz2
        dx = gi - i
        dy = gj - j
        dz = gk - k
        code = (((dx > 0) - (dx < 0)) + 1) * 9 + (((dy > 0) - (dy < 0)) + 1) * 3 + (((dz > 0) - (dz < 0)) + 1)
        a = wl * (abs(dx) + abs(dy) + abs(dz))
        if rows.shape[0] > 0:
            f = np.int64(fields[rows[n], v])
            if f > a:
                a = f
        val = a + we * table[code, hd, hgh[n]]
        if val < best:
            best = val
    return best


@numba.njit(cache=True, nogil=True)
def _note(touched, nt, s):
    """Append s to a list of nt states (growing it when full); returns the list."""
    if nt == touched.shape[0]:
        t2 = np.empty(2 * nt, dtype=np.int64)
        t2[:nt] = touched[:nt]
        touched = t2
    touched[nt] = s
    return touched


@numba.njit(cache=True, nogil=True)
def grow(enter, offs, inits, initv, goalid, gjoin, port, intree, banned, we, wl, hg, hgh, table, ny2, nz2, fields,
         rows, dist, par):
    """Cheapest path from a tree to one of some goals: A* over states (with _hh towards the goal cells hg;
    Dijkstra when hg is empty), started from `inits` (states entered from the tree, costing initv: the
    change of the tree cell's fitting plus entering). goalid: per cell, the goal's row of gjoin or -1;
    gjoin[g, m]: what arriving at goal g moving along m adds in place of entering it (INF: not allowed). A
    path enters no port and no cell of `intree` but a goal. dist (INF) and par are per-state work arrays,
    dist left as it came. Returns (goal row, the state arriving there, total cost), row -1 when none."""
    nstate = dist.shape[0]
    hv = np.empty(1024, dtype=np.int64)
    hs = np.empty(1024, dtype=np.int64)
    touched = np.empty(1024, dtype=np.int64)
    nt = 0
    n = 0
    for i in range(inits.shape[0]):
        s = inits[i]
        u = s // 6
        if goalid[u] < 0 and intree[u]:
            continue
        if goalid[u] >= 0:
            j = gjoin[goalid[u], s - u * 6]
            if j >= INF:
                continue
            v = initv[i] - enter[u] + j
            key = nstate + s
        else:
            v = initv[i]
            key = s
        if v < dist[s]:
            if dist[s] >= INF:
                touched = _note(touched, nt, s)
                nt += 1
            dist[s] = v
            par[s] = -1
            hv, hs = _push_grow(hv, hs, n, v + (0 if key >= nstate else _hh(u, s - u * 6, hg, hgh, wl, we, table, ny2, nz2, fields, rows)), key)
            n += 1
    rg, rs, rc = -1, -1, INF
    while n > 0:
        f, key = _pop(hv, hs, n)
        n -= 1
        if key >= nstate:  # a goal reached
            s = key - nstate
            if f == dist[s]:
                rg, rs, rc = goalid[s // 6], s, f
                break
            continue
        s = key
        v = s // 6
        h = s - v * 6
        g0 = dist[s]
        if f != g0 + _hh(v, h, hg, hgh, wl, we, table, ny2, nz2, fields, rows):
            continue
        if port[v]:
            continue
        for m in range(6):
            if m == (h ^ 1) or m == banned:
                continue
            u = v + offs[m]
            if enter[u] < 0:
                continue
            t = u * 6 + m
            if goalid[u] >= 0:
                j = gjoin[goalid[u], m]
                if j >= INF:
                    continue
                nv = g0 + j + (we if m != h else 0)
                key = nstate + t
                hu = 0
            else:
                if intree[u] or port[u]:
                    continue
                nv = g0 + enter[u] + (we if m != h else 0)
                key = t
                hu = _hh(u, m, hg, hgh, wl, we, table, ny2, nz2, fields, rows)
            if nv < dist[t]:
                if dist[t] >= INF:
                    touched = _note(touched, nt, t)
                    nt += 1
                dist[t] = nv
                par[t] = s
                hv, hs = _push_grow(hv, hs, n, nv + hu, key)
                n += 1
    for i in range(nt):
        dist[touched[i]] = INF
    return rg, rs, rc


@numba.njit(cache=True, nogil=True)
def goal_field(enter, offs, goalid, goals, stop, banned, out):
    """A*'s cell field towards a set of goal cells (a detached subtree's): out[c] = the least sum of entering
    costs from cell c to any goal, headings ignored, arriving at a goal counted 0 (the caller raises what
    arriving adds to at least 0), by a Dijkstra backwards from the goals, stopped once a `stop` cell
    (the tree the search starts from) is settled at cost F; cells not settled get F, which keeps the field
    consistent (as search.cell_cost_to_go). banned: a forward heading no move may take."""
    n = enter.shape[0]
    for c in range(n):
        out[c] = -1
    closed = np.zeros(n, dtype=np.bool_)
    hv = np.empty(1024, dtype=np.int64)
    hs = np.empty(1024, dtype=np.int64)
    k = 0
    for i in range(goals.shape[0]):
        out[goals[i]] = 0
        hv, hs = _push_grow(hv, hs, k, 0, goals[i])
        k += 1
    F = np.int64(0)
    while k > 0:
        g, u = _pop(hv, hs, k)
        k -= 1
        if closed[u] or g != out[u]:
            continue
        closed[u] = True
        F = g
        if stop[u]:
            break
        g2 = g + (0 if goalid[u] >= 0 else enter[u])
        for m in range(6):
            if banned >= 0 and (m ^ 1) == banned:
                continue
            v = u + offs[m]
            if enter[v] < 0 or closed[v]:
                continue
            if out[v] < 0 or g2 < out[v]:
                out[v] = g2
                hv, hs = _push_grow(hv, hs, k, g2, v)
                k += 1
    for c in range(n):
        if not closed[c]:
            out[c] = F
