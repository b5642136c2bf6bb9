"""Exact minimum-cost search on the (cell, heading) state space: Dijkstra is A* with a zero heuristic.

Costs are exact integers (see objective.integer_weights). The queue is a bucket queue (Dial) over f-values when
the spread of f between pushes is small, which it is for every preset, else a binary heap. Within one
f-value the most recent state comes first, which breaks A*'s ties towards the goal. Among routes of equal
cost the search keeps the predecessor with fewer elbows: exactly for Dijkstra, which settles every state of
the optimal cost before it stops, and as a best effort for A*, which stops at the first goal.

A*'s heuristic is w_length x Manhattan plus w_elbow x the fewest elbows still needed in empty space; with
installation (or negotiation) costs the first part becomes the larger of that and `cell_cost_to_go`, the
exact least sum of entering costs over cells, headings ignored.
"""

from __future__ import annotations

import functools
import itertools

from ..jit import numba
import numpy as np

from ..scene import FREE

FROM_START = 6
"""par[] of a state entered straight from the start cell (no predecessor heading)."""
MAX_BUCKET_BITS = 22


@numba.njit(cache=True, nogil=True)
def _h(cell, hd, ny2, nz2, ei, ej, ek, hr, wl, we, table, use_h, hc):
    if not use_h:
        return 0
    i = cell // (ny2 * nz2)
    r = cell - i * ny2 * nz2
    j = r // nz2
    return _hijk(i, j, r - j * nz2, hd, ei, ej, ek, hr, wl, we, table, hc)


@numba.njit(cache=True, inline="always")
def _hijk(i, j, k, hd, ei, ej, ek, hr, wl, we, table, hc):
    """The moves still needed, w_length x Manhattan, or the cell field's bound on all entering costs still to
    pay (hc, -1 when none), whichever is larger; plus w_elbow x the fewest elbows still needed. Each part is a
    consistent lower bound on its own share of every route's cost (entering costs, elbows), so their sum is
    one on the whole."""
    dx = ei - i
    dy = ej - j
    dz = ek - k
    sx = (dx > 0) - (dx < 0)
    sy = (dy > 0) - (dy < 0)
    sz = (dz > 0) - (dz < 0)
    a = wl * (abs(dx) + abs(dy) + abs(dz))
    if hc > a:
        a = hc
    return a + we * table[(sx + 1) * 9 + (sy + 1) * 3 + (sz + 1), hd, hr]


@numba.njit(cache=True, nogil=True)
def _heap_push(hf, hg, hs, n, f, g, s):
    # Order by f, then by larger g (deeper first).
    i = n
    while i > 0:
        p = (i - 1) >> 1
        if hf[p] < f or (hf[p] == f and hg[p] >= g):
            break
        hf[i] = hf[p]
        hg[i] = hg[p]
        hs[i] = hs[p]
        i = p
    hf[i] = f
    hg[i] = g
    hs[i] = s


@numba.njit(cache=True, nogil=True)
def _heap_pop(hf, hg, hs, n):
    """Remove the top of a heap of n items; returns (f, s). The caller then has n - 1 items."""
    f0 = hf[0]
    s0 = hs[0]
    n -= 1
    lf = hf[n]
    lg = hg[n]
    ls = hs[n]
    i = 0
    while True:
        c = 2 * i + 1
        if c >= n:
            break
        if c + 1 < n and (hf[c + 1] < hf[c] or (hf[c + 1] == hf[c] and hg[c + 1] > hg[c])):
            c += 1
        if lf < hf[c] or (lf == hf[c] and lg >= hg[c]):
            break
        hf[i] = hf[c]
        hg[i] = hg[c]
        hs[i] = hs[c]
        i = c
    hf[i] = lf
    hg[i] = lg
    hs[i] = ls
    return f0, s0


@numba.njit(cache=True, nogil=True)
def cell_cost_to_go(enter, shape, end, start, bucket_bits, out, banned):
    """A* heuristic term for the installation weight: out[c] (flat, over the grid with its border) = the least
    sum of entering costs from cell c to the end, ignoring headings and elbows (a relaxation of the route
    problem, so admissible and consistent), by a Dijkstra backwards from the end, stopped once the start cell
    is settled at cost H. Cells not settled by then cost at least H, and get H: the field stays a consistent
    lower bound. enter as for `search`; a bucket queue of 2^bucket_bits buckets (bucket_bits > 0: every
    entering cost is under it). banned: a forward heading no move may take (4, +z, for drainage), or -1.
    Returns the cells settled."""
    nx2, ny2, nz2 = shape
    n = nx2 * ny2 * nz2
    off = np.array([ny2 * nz2, -ny2 * nz2, nz2, -nz2, 1, -1], dtype=np.int64)
    big = np.int64(1) << np.int64(62)
    for c in range(n):
        out[c] = -1  # not reached
    nbuck = 1 << bucket_bits
    mask = nbuck - 1
    head = np.full(nbuck, -1, dtype=np.int64)
    cap = 1024
    pool_s = np.empty(cap, dtype=np.int64)
    pool_n = np.empty(cap, dtype=np.int64)
    pool_g = np.empty(cap, dtype=np.int64)
    pcount = 0
    free_node = -1
    closed = np.zeros(n, dtype=np.bool_)
    out[end] = 0
    pool_s[0] = end
    pool_g[0] = 0
    pool_n[0] = -1
    head[0] = 0
    pcount = 1
    live = 1
    cur = np.int64(0)
    settled = 0
    stop = big
    while live > 0:
        node = head[cur & mask]
        if node == -1:
            cur += 1
            continue
        head[cur & mask] = pool_n[node]
        u = pool_s[node]
        g = pool_g[node]
        pool_n[node] = free_node
        free_node = node
        live -= 1
        if closed[u] or g != out[u]:
            continue
        closed[u] = True
        settled += 1
        if u == start:
            stop = g
            break
        g2 = g + np.int64(enter[u])  # a forward move from a neighbour into u pays entering u
        for m in range(6):
            if banned >= 0 and (m ^ 1) == banned:
                continue  # the forward move from v = u + off[m] into u heads m ^ 1
            v = u + off[m]
            if enter[v] < 0 or closed[v]:
                continue
            if out[v] >= 0 and out[v] <= g2:
                continue
            out[v] = g2
            if free_node != -1:
                node = free_node
                free_node = pool_n[node]
            else:
                if pcount == cap:
                    cap *= 2
                    pool_s = _grow(pool_s, cap)
                    pool_n = _grow(pool_n, cap)
                    pool_g = _grow(pool_g, cap)
                node = pcount
                pcount += 1
            pool_s[node] = v
            pool_g[node] = g2
            pool_n[node] = head[g2 & mask]
            head[g2 & mask] = node
            live += 1
    if stop == big:
        stop = cur  # the start is unreachable: every cell left costs at least what was reached
    for c in range(n):
        if not closed[c]:
            out[c] = stop
    return settled


@numba.njit(cache=True, nogil=True)
def search(enter, shape, start, h0, end, hr, wl, we, use_h, table, bucket_bits, dist, par, el, tiebreak, limit,
           banned, hcell, max_expanded):
    """enter: flat (nx+2)(ny+2)(nz+2) int32, the cost of moving into a cell (w_length + w_install * d), -1 where
    blocked, with a blocked one-cell border. start/end: flat indices; h0: start heading or FREE; hr: required
    end heading or FREE. dist (6 * cells, any int dtype, zeros), par (int8) and el (int32, zeros) are work
    arrays. Returns (cost, path of flat indices from start to end, states expanded); cost -1 when the end is
    unreachable. bucket_bits 0 selects the binary heap. dist holds g + 1 for a queued state, -(g + 1) for a
    closed one and 0 for one never reached, so that it starts as zeros: untouched pages of a large np.zeros
    cost nothing.
    end = -1 searches the whole grid (a cost field); the search stops once f exceeds `limit`. banned is a
    heading no move may take, or -1: +z (4) for drainage, which never rises along its flow, and -z (5) for a
    drainage cost field searched backwards from its end. hcell (flat, per cell; size 1: none), a bound on the
    entering costs still to pay (`cell_cost_to_go`), tightens A*'s heuristic (see _hijk). After
    max_expanded expansions the search gives up: cost -2 (the work arrays are then left dirty)."""
    nx2, ny2, nz2 = shape
    nstate = nx2 * ny2 * nz2 * 6
    goal = nstate
    off = np.array([ny2 * nz2, -ny2 * nz2, nz2, -nz2, 1, -1], dtype=np.int64)
    di = np.array([1, -1, 0, 0, 0, 0], dtype=np.int64)
    dj = np.array([0, 0, 1, -1, 0, 0], dtype=np.int64)
    dk = np.array([0, 0, 0, 0, 1, -1], dtype=np.int64)
    ci = cj = ck = np.int64(0)
    ei = end // (ny2 * nz2)
    ej = (end - ei * ny2 * nz2) // nz2
    ek = end - ei * ny2 * nz2 - ej * nz2

    use_buckets = bucket_bits > 0
    nbuck = 1 << bucket_bits if use_buckets else 1
    mask = nbuck - 1
    head = np.full(nbuck, -1, dtype=np.int64)
    cap = 1024
    pool_s = np.empty(cap, dtype=np.int64)
    pool_n = np.empty(cap, dtype=np.int64)
    pcount = 0
    free_node = -1
    hf = np.empty(cap, dtype=np.int64)
    hg = np.empty(cap, dtype=np.int64)
    hs = np.empty(cap, dtype=np.int64)
    live = 0
    big = np.int64(1) << np.int64(62)
    cur_f = big
    goal_cost = big
    goal_h = -1
    goal_e = 0
    expanded = 0
    use_hc = use_h and hcell.size > 1

    # Seeds: the first move out of the start cell. The start cell is never re-entered.
    for m in range(6):
        if (h0 != FREE and m == (h0 ^ 1)) or m == banned:
            continue
        nb = start + off[m]
        c = enter[nb]
        if c < 0:
            continue
        turn = h0 != FREE and m != h0
        g = c + (we if turn else 0)
        s = nb * 6 + m
        dist[s] = g + 1
        par[s] = FROM_START
        el[s] = 1 if turn else 0
        f = g + _h(nb, m, ny2, nz2, ei, ej, ek, hr, wl, we, table, use_h, hcell[nb] if use_hc else -1)
        if f < cur_f:
            cur_f = f
        if use_buckets:
            node = pcount
            pcount += 1
            pool_s[node] = s
            pool_n[node] = head[f & mask]
            head[f & mask] = node
        else:
            _heap_push(hf, hg, hs, live, f, g, s)
        live += 1

    while live > 0:
        if use_buckets:
            node = head[cur_f & mask]
            if node == -1:
                cur_f += 1
                continue
            head[cur_f & mask] = pool_n[node]
            s = pool_s[node]
            pool_n[node] = free_node
            free_node = node
            live -= 1
        else:
            cur_f, s = _heap_pop(hf, hg, hs, live)
            live -= 1
        if cur_f > limit or (cur_f > goal_cost):
            break
        if s == goal:
            if use_h:
                break  # A*: the first goal off the queue has the least cost; ties are broken best effort
            continue  # Dijkstra: settle every state of the goal's cost, so the fewest elbows win the tie
        v = np.int64(dist[s])
        if v < 0:
            continue  # closed already; this was a stale queue entry
        gs = v - 1
        dist[s] = -v
        expanded += 1
        if expanded > max_expanded:
            return -2, np.empty(0, dtype=np.int64), expanded
        cell = s // 6
        hd = s - cell * 6
        if use_h:  # the cell's coordinates once; each neighbour's differ by one step
            ci = cell // (ny2 * nz2)
            cj = (cell - ci * ny2 * nz2) // nz2
            ck = cell - ci * ny2 * nz2 - cj * nz2
        if cell == end:
            if hr == FREE or hd == hr:
                t = 0
            elif hd == (hr ^ 1):
                continue  # entering the end against its heading would need a U-turn
            else:
                t = we
            e2 = el[s] + (1 if hr != FREE and hd != hr else 0)
            if gs + t < goal_cost or (tiebreak and gs + t == goal_cost and e2 < goal_e):
                better = gs + t < goal_cost
                goal_cost = gs + t
                goal_h = hd
                goal_e = e2
                if not better:
                    continue
                f = goal_cost
                s2 = goal
                g2 = goal_cost
            else:
                continue
            pushes = 1
        else:
            pushes = 6
        for m in range(pushes):
            if pushes == 6:
                if m == (hd ^ 1) or m == banned:
                    continue
                nb = cell + off[m]
                c = enter[nb]
                if c < 0 or nb == start:
                    continue
                s2 = nb * 6 + m
                old = np.int64(dist[s2])
                if old < 0:
                    continue
                g2 = gs + c
                if m != hd:
                    g2 += we
                if old > 0 and g2 > old - 1:
                    continue
                if g2 == old - 1:
                    # A tie: keep the predecessor with fewer elbows; s2 is queued already at this f.
                    if tiebreak and el[s] + (m != hd) < el[s2]:
                        par[s2] = hd
                        el[s2] = el[s] + (m != hd)
                    continue
                dist[s2] = g2 + 1
                par[s2] = hd
                if tiebreak:
                    el[s2] = el[s] + (m != hd)
                f = g2
                if use_h:
                    f += _hijk(ci + di[m], cj + dj[m], ck + dk[m], m, ei, ej, ek, hr, wl, we, table,
                               hcell[nb] if use_hc else -1)
            if use_buckets:
                if free_node != -1:
                    node = free_node
                    free_node = pool_n[node]
                else:
                    if pcount == cap:
                        cap *= 2
                        ps = np.empty(cap, dtype=np.int64)
                        pn = np.empty(cap, dtype=np.int64)
                        ps[:pcount] = pool_s[:pcount]
                        pn[:pcount] = pool_n[:pcount]
                        pool_s = ps
                        pool_n = pn
                    node = pcount
                    pcount += 1
                pool_s[node] = s2
                pool_n[node] = head[f & mask]
                head[f & mask] = node
            else:
                if live == cap:
                    cap *= 2
                    a = np.empty(cap, dtype=np.int64)
                    b = np.empty(cap, dtype=np.int64)
                    c3 = np.empty(cap, dtype=np.int64)
                    a[:live] = hf[:live]
                    b[:live] = hg[:live]
                    c3[:live] = hs[:live]
                    hf = a
                    hg = b
                    hs = c3
                _heap_push(hf, hg, hs, live, f, g2, s2)
            live += 1

    if goal_h < 0:
        return -1, np.empty(0, dtype=np.int64), expanded
    # Walk back: the predecessor of (cell, h) is cell - step(h), with the heading stored in par.
    n = 1
    cell = end
    hd = goal_h
    while True:
        p = par[cell * 6 + hd]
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
        p = par[cell * 6 + hd]
        if p == FROM_START:
            break
        cell -= off[hd]
        hd = p
    path[0] = start
    return goal_cost, path, expanded


@numba.njit(cache=True, nogil=True)
def slope_search(enter, shape, start, h0, end, hr, we, hfield, max_run, limit, wl, table, hcell, bucket_bits,
                 ends):
    """A* (or Dijkstra, use_h False) for a drainage pipe with a minimum slope: it never moves up, and it moves
    at most max_run cells horizontally between two moves down (from the start, and into the end), and within
    `ends` (int64 first, last, drop; exact.find_route): at most `first` before its first move down, and into the
    end a move down after at most `drop` level moves, or a level move ending a run of at most `last`.

    The heuristic hfield (per state, -1 where the end cannot be reached: pruned) is the exact cost-to-go
    without the run limit (`forward_cost_to_go`) on this grid or on one it only restricts, with costs no higher:
    consistent, and so tight that only labels near the optimum are expanded.

    Labels are (cell, heading, run), run being the horizontal cells since the last move down. A label is
    dominated by one settled earlier at the same (cell, heading) with a run no longer, which cost no more:
    every continuation of the first is open to the second. So each state keeps the shortest run settled so
    far, and the first goal off the queue is optimal, as in A*. Other arguments as for `search`; returns
    (cost, path, labels expanded), cost -1 when there is no route within `limit`.

    With hcell (per cell; size 1: none) the heuristic is instead search's (_hijk with that cell field, wl,
    we and the elbow table), computed per state as labels are made, and hfield is not read: a per-cell field
    of the drainage route (`cell_cost_to_go` with +z banned) costs a sixth of a per-state one, and the
    heuristic stays consistent and a function of the state alone, as the dominance rule needs.

    bucket_bits > 0 queues labels in 2^bucket_bits buckets by f (every push raises f by less than that),
    the most recent first within one f, instead of the binary heap (f, then the larger g)."""
    nx2, ny2, nz2 = shape
    use_hc = hcell.size > 1
    ei = end // (ny2 * nz2)
    ej = (end - ei * ny2 * nz2) // nz2
    ek = end - ei * ny2 * nz2 - ej * nz2
    nstate = nx2 * ny2 * nz2 * 6
    off = np.array([ny2 * nz2, -ny2 * nz2, nz2, -nz2, 1, -1], dtype=np.int64)
    # Per state, the shortest run settled there plus one (0: none yet). Zeros, so that only the pages of the
    # states the search reaches are ever written (np.full wrote all of a storey's 290 MB, about 0.5 s of page
    # faults on this VM).
    best = np.zeros(nstate, dtype=np.int32)
    cap = 1024
    lab_s, lab_r, lab_g, lab_p, hf, hg, hs = label_pool(cap)
    nlab = 0
    live = 0
    expanded = 0
    goal = -1
    goal_cost = -1
    use_buckets = bucket_bits > 0
    nbuck = 1 << bucket_bits if use_buckets else 1
    mask = nbuck - 1
    head = np.full(nbuck, -1, dtype=np.int64)
    lab_n = np.empty(cap, dtype=np.int64)  # with buckets: the next label in its bucket
    cur_f = np.int64(1) << np.int64(62)
    # Label -1 is the start cell: heading h0, run 0.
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
                # The end as a label of its own (state -1), queued at its final cost: the first off the queue wins.
                s2 = -1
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
                s2 = nb * 6 + m
                g2 = gs + c + (we if hd != FREE and m != hd else 0)
                b = best[s2]
                if b != 0 and b - 1 <= r2:
                    continue  # a label settled there already runs no longer, and cost no more
                if nb == end:
                    hh = 0 if hr == FREE or m == hr else we
                elif use_hc:
                    i = nb // (ny2 * nz2)
                    j = (nb - i * ny2 * nz2) // nz2
                    hh = _hijk(i, j, nb - i * ny2 * nz2 - j * nz2, m, ei, ej, ek, hr, wl, we, table, hcell[nb])
                else:
                    hh = hfield[s2]
                    if hh < 0:
                        continue  # the end cannot be reached from here
                f = g2 + hh
                if f > limit:
                    continue
            lab_s, lab_r, lab_g, lab_p = add_label(lab_s, lab_r, lab_g, lab_p, nlab, s2, r2, g2, cur)
            if use_buckets:
                if nlab == lab_n.size:
                    lab_n = _grow(lab_n, lab_s.size)
                lab_n[nlab] = head[f & mask]
                head[f & mask] = nlab
                if f < cur_f:
                    cur_f = f
            else:
                if live >= hf.size:
                    hf = _grow(hf, 2 * hf.size)
                    hg = _grow(hg, 2 * hg.size)
                    hs = _grow(hs, 2 * hs.size)
                _heap_push(hf, hg, hs, live, f, g2, nlab)
            live += 1
            nlab += 1
        # The next label that is not dominated.
        found = False
        while live > 0:
            if use_buckets:
                lab = head[cur_f & mask]
                if lab == -1:
                    cur_f += 1
                    continue
                head[cur_f & mask] = lab_n[lab]
            else:
                f, lab = _heap_pop(hf, hg, hs, live)
            live -= 1
            s = lab_s[lab]
            if s < 0:
                goal = lab
                goal_cost = lab_g[lab]
                break
            b = best[s]
            if b != 0 and b - 1 <= lab_r[lab]:
                continue
            best[s] = lab_r[lab] + 1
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


@numba.njit(cache=True, nogil=True)
def label_pool(cap):
    """A run-limited search's labels (state, run, cost, parent label) and its heap (f, g, label), empty, with
    room for cap of each."""
    return (np.empty(cap, dtype=np.int64), np.empty(cap, dtype=np.int32), np.empty(cap, dtype=np.int64),
            np.empty(cap, dtype=np.int64), np.empty(cap, dtype=np.int64), np.empty(cap, dtype=np.int64),
            np.empty(cap, dtype=np.int64))


@numba.njit(cache=True, nogil=True, inline="always")
def add_label(lab_s, lab_r, lab_g, lab_p, n, s, r, g, parent):
    """Label n (state s, run r, cost g, from label parent), the arrays doubled when full; returns them."""
    if n == lab_s.size:
        lab_s = _grow(lab_s, 2 * n)
        lab_r = _grow32(lab_r, 2 * n)
        lab_g = _grow(lab_g, 2 * n)
        lab_p = _grow(lab_p, 2 * n)
    lab_s[n] = s
    lab_r[n] = r
    lab_g[n] = g
    lab_p[n] = parent
    return lab_s, lab_r, lab_g, lab_p


@numba.njit(cache=True, nogil=True)
def label_path(lab_p, lab_s, goal, start):
    """The cells of a label search's route (flat indices, start first): the states of the labels from goal's
    parent back, lab_p each label's parent (-1 for the start) and lab_s its state (cell * 6 + heading)."""
    n = 1
    lab = lab_p[goal]
    while lab >= 0:
        n += 1
        lab = lab_p[lab]
    path = np.empty(n, dtype=np.int64)
    path[0] = start
    lab = lab_p[goal]
    i = n - 1
    while lab >= 0:
        path[i] = lab_s[lab] // 6
        i -= 1
        lab = lab_p[lab]
    return path


@numba.njit(cache=True, nogil=True)
def _grow(a, n):
    b = np.empty(n, dtype=np.int64)
    b[:a.size] = a
    return b


@numba.njit(cache=True, nogil=True)
def _grow32(a, n):
    b = np.empty(n, dtype=np.int32)
    b[:a.size] = a
    return b


@numba.njit(cache=True, nogil=True)
def forward_cost_to_go(rdist, enter, end, we, cap, out):
    """out[c * 6 + h]: the least cost from cell c with heading h to the end, from rdist, a backward search's
    work array from the end (closed states hold -(R + 1), R the cost of arriving in c along a heading; see
    `search`). Leaving c along m is arriving along m ^ 1 backwards, and the backward costs charge c itself but
    not the end. Drainage: no move along +z.

    A backward search stopped at a limit leaves costs above it unknown: then every value is capped at `cap`,
    a lower bound on what the unknown ones can be, which keeps the field consistent (min of two consistent
    heuristics). cap < 0 means the search was complete: a state it never reached cannot reach the end (-1)."""
    n = out.size // 6
    eend = np.int64(enter[end])
    for c in range(n):
        e = np.int64(enter[c])
        for h in range(6):
            best = np.int64(-1)
            if e >= 0:
                for m in range(6):
                    if m == 4 or m == (h ^ 1):
                        continue
                    v = np.int64(rdist[c * 6 + (m ^ 1)])
                    if v < 0:
                        r = -v - 1 + (we if m != h else 0)
                        if best < 0 or r < best:
                            best = r
            if best >= 0:
                best = best - e + eend
                if cap >= 0 and best > cap:
                    best = cap
            elif cap >= 0 and e >= 0:
                best = cap
            out[c * 6 + h] = best


@functools.lru_cache(maxsize=1)
def elbow_table() -> np.ndarray:
    """(27, 7, 7) int64: the fewest elbows from a cell with heading h to the end with required heading r, in
    empty unbounded space. Index 0 is (sx+1)*9 + (sy+1)*3 + (sz+1), the signs of end - cell.

    Only the signs matter: a route is a sequence of straight segments of any positive length, so it can reach
    the end iff, on each axis, it uses the direction towards the end (or, when already level, both directions
    or neither). Obstacles and walls only add elbows, so the table is admissible, and as the exact cost-to-go
    of a relaxed problem it is consistent.
    """
    big = 99
    # Fewest segments for each (directions used, first, last), by breadth-first extension of segment lists.
    best: dict[tuple[int, int, int], int] = {(1 << m, m, m): 1 for m in range(6)}
    frontier = list(best)
    for n in range(2, 9):
        nxt = []
        for mask, first, last in frontier:
            for m in range(6):
                key = (mask | 1 << m, first, m)
                if m != last and m != (last ^ 1) and key not in best:
                    best[key] = n
                    nxt.append(key)
        frontier = nxt
    keys = np.array(list(best), dtype=np.int64)
    mask, first, last = keys[:, 0], keys[:, 1], keys[:, 2]
    nseg = np.array(list(best.values()), dtype=np.int64)
    table = np.full((27, 7, 7), big, dtype=np.int64)
    for code, need in enumerate(itertools.product((-1, 0, 1), repeat=3)):
        ok = np.ones(len(keys), dtype=bool)
        for a in range(3):
            pos, neg = (mask >> (2 * a)) & 1 == 1, (mask >> (2 * a + 1)) & 1 == 1
            ok &= pos if need[a] > 0 else neg if need[a] < 0 else pos == neg
        for h in range(7):
            for r in range(7):
                sel = ok.copy()
                e = nseg - 1
                if h != FREE:
                    sel &= first != (h ^ 1)
                    e = e + (first != h)
                if r != FREE:
                    sel &= last != (r ^ 1)
                    e = e + (last != r)
                if sel.any():
                    table[code, h, r] = e[sel].min()
                if need == (0, 0, 0) and not (h != FREE and r != FREE and h == (r ^ 1)):
                    table[code, h, r] = int(h != FREE and r != FREE and h != r)
    return table
