"""Dijkstra and A* over the (cell, heading) state space, returning the proven minimum-cost route."""

from __future__ import annotations

import functools
import threading
import time
from dataclasses import dataclass
from typing import Callable, ClassVar, Optional

from ..jit import numba
import numpy as np

from ..errors import UsageError
from ..grid import Port
from ..objective import Weights, integer_weights, level_runs, within_runs
from ..problem import PipeProblem, RouteResult
from ..scene import FREE
from .search import MAX_BUCKET_BITS, cell_cost_to_go, elbow_table, forward_cost_to_go, search, slope_search

_NO_LIMIT = np.int64(1) << np.int64(62)
_NO_EXTRA = np.zeros((1, 1, 1), dtype=np.int64)
_NO_HCELL = np.zeros(1, dtype=np.int64)


@numba.njit(cache=True, nogil=True)
def _enter_costs(free, d, extra, has_extra, wl, wi, out):
    """Fill out (the grid with a one-cell border) with the cost of entering each cell, -1 where blocked;
    returns (the largest d and the largest extra over free cells). Costs that overflow int32 are clipped:
    the caller refuses such weights anyway."""
    nx, ny, nz = free.shape
    out[:] = -1
    dmax = 0
    xmax = 0
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                if free[i, j, k]:
                    x = extra[i, j, k] if has_extra else 0
                    if d[i, j, k] > dmax:
                        dmax = d[i, j, k]
                    if x > xmax:
                        xmax = x
                    out[i + 1, j + 1, k + 1] = min(wl + wi * np.int64(d[i, j, k]) + x, 2147483647)
    return dmax, xmax


def _bucket_bits(wl: int, we: int, wi: int, dmax: int, table: np.ndarray, extra_max: int = 0,
                 cell_h: bool = False) -> int:
    # Largest possible rise of f over one push: an edge's cost plus the heuristic's rise over one move (with
    # cell_h the cell field's part rises by at most one entering cost).
    emax = int(table[table < 99].max())
    rise = (wl + wi * dmax + extra_max if cell_h else wl) + we * emax
    spread = (wl + we + wi * dmax + extra_max) + rise + 1
    bits = max(int(spread).bit_length(), 1)
    return bits if bits <= MAX_BUCKET_BITS else 0


@functools.lru_cache(maxsize=None)
def _warm_room(dtype: type, plain: bool, cell: bool) -> None:
    """Load the room search's kernel for dist arrays of `dtype`: without a cell field (plain) and with one
    (cell, with the cell field's search), as find_route is about to take them; a paper room's route takes
    one variant, and loading each costs 15-45 ms of start-up."""
    enter = np.full((5, 3, 3), -1, dtype=np.int32)
    n = enter.size * 6
    for hcell in ((_NO_HCELL,) if plain else ()) + ((np.zeros(enter.size, dtype=dtype),) if cell else ()):
        search(enter.ravel(), enter.shape, 1 * 9 + 4, 0, 3 * 9 + 4, 0, 1, 1, True, elbow_table(), 3,
               np.zeros(n, dtype=dtype), np.empty(n, dtype=np.int8), np.zeros(n, dtype=np.int32), True,
               _NO_LIMIT, -1, hcell, _NO_LIMIT)
    if cell:
        enter[1:4, 1, 1] = 1
        cell_cost_to_go(enter.ravel(), enter.shape, 3 * 9 + 4, 1 * 9 + 4, 2, np.zeros(enter.size, dtype=dtype), -1)


@functools.lru_cache(maxsize=None)
def _warm(dtype: type = np.int32) -> None:
    """Load every variant of the room search's kernels for one work-array dtype (from numba's cache, or
    compile them), for benchmarks and tests that time searches without start-up; each dtype, array type and
    the cell field's presence is a separate specialization (find_route loads what it takes: `_warm_room`)."""
    enter = np.full((5, 3, 3), -1, dtype=np.int32)
    for dd in (np.int32, np.int64):
        for frozen in (False, True):  # a PipeProblem's arrays are read-only: a separate numba type
            free, d = np.ones((3, 1, 1), dtype=bool), np.zeros((3, 1, 1), dtype=dd)
            free.flags.writeable = d.flags.writeable = not frozen
            _enter_costs(free, d, np.zeros((3, 1, 1), np.int64), True, 1, 1, enter)
            _enter_costs(free, d, _NO_EXTRA, False, 1, 1, enter)
    n = enter.size * 6
    for hcell in (_NO_HCELL, np.zeros(enter.size, dtype=dtype)):
        search(enter.ravel(), enter.shape, 1 * 9 + 4, 0, 3 * 9 + 4, 0, 1, 1, True, elbow_table(), 3,
               np.zeros(n, dtype=dtype), np.empty(n, dtype=np.int8), np.zeros(n, dtype=np.int32), True,
               _NO_LIMIT, -1, hcell, _NO_LIMIT)
    enter[1:4, 1, 1] = 1
    for banned in (-1, 4):
        cell_cost_to_go(enter.ravel(), enter.shape, 3 * 9 + 4, 1 * 9 + 4, 2, np.zeros(enter.size, dtype=dtype), banned)


@functools.lru_cache(maxsize=None)
def _warm_corridor(slope: bool = False) -> None:
    """Load the large-grid search's kernels (solvers.corridor, imported here: only large grids need it, and
    its import is 20-30 ms of a paper room's start-up), only needed on grids over CORRIDOR_CELLS; with
    slope, the run-limited one too."""
    from .corridor import corridor_search, no_keep, plan_fields, plan_from_end, slope_corridor, workspace

    enter = np.full((5, 3, 3), -1, dtype=np.int32)
    enter[1:4, 1, 1] = 1
    plans = plan_fields(enter, 1 * 9 + 4, 0, 1, 2)
    got = corridor_search(enter.ravel(), enter.ravel(), enter.shape, 1 * 9 + 4, 0, 3 * 9 + 4, 0, 1, 1, elbow_table(),
                          3, True, _NO_LIMIT, -1, _NO_LIMIT, plans, _NO_LIMIT, workspace(), _NO_LIMIT, no_keep())
    if slope:
        slope_corridor(enter.ravel(), enter.shape, 1 * 9 + 4, 0, 3 * 9 + 4, 0, 1, 1, elbow_table(), 5, _NO_LIMIT,
                       plans, got[5], got[6], got[7], got[8], *plan_from_end(enter, 1 * 9 + 4, 3 * 9 + 4, 0, 1, 2),
                       np.array([5, 5, 5], dtype=np.int64))


_WORK = threading.local()
"""Per thread, the corridor search's work arrays of its last search: a storey's searches reuse them."""


def _corridor_route(enter, s, e, start: Port, end: Port, wl: int, we: int, emax: int, bits: int, klimit, banned: int,
                    max_run: Optional[int], kept=None, lone_enter: Optional[Callable[[], np.ndarray]] = None,
                    first: bool = False, ends=None):
    """find_route on a grid over CORRIDOR_CELLS: solvers.corridor's search, and for drainage whose route runs
    level too long its run-limited search on what the first left. Returns (cost, path, expanded), or None when
    the corridor's backward search gave up (CORRIDOR_FIRST) and the room search is to be used.

    kept (problem.KeptSearch, or None): the pipe's kept backward search. `first`: this search is on the pipe's
    grid with nothing placed and no added costs, and keeps its backward search (or that it gave up) there.
    A later search of the pipe resumes a copy of it, on that grid (`lone_enter()`, its entering costs): every
    later grid of the pipe only removes cells from it or adds costs, so what the backward search knows of it
    bounds the cost to go there too, and the search stays exact. The copy, not the kept one, is extended, so
    each search sees what the pipe's first search left, whatever ran before it (threads included)."""
    from .corridor import (corridor_search, kept_bytes, kept_search, no_keep, plan_fields, plan_from_end,
                           slope_corridor, workspace)

    shape = enter.shape
    table = elbow_table()
    key = (wl, we, banned)  # what the kept search's bounds were made for
    got_kept = kept.get() if kept is not None and not first else None
    if got_kept is not None and got_kept[0] != key:
        got_kept = None  # kept for other weights: not a bound for these
    if got_kept is not None:
        got_kept = got_kept[1:]
    if got_kept is not None and got_kept[0] is None:
        return None  # the pipe's first search gave up: the room search routes it
    pbits = max(int(emax + we + 1).bit_length(), 1)
    if got_kept is not None:
        plans, keep = got_kept
        benter = lone_enter().ravel()
    else:
        plans = plan_fields(enter, s, start.heading, we, pbits, e if banned == 4 else -1)
        keep = no_keep()
        benter = enter.ravel()
    ws = getattr(_WORK, "ws", None) or workspace()
    got = corridor_search(enter.ravel(), benter, shape, s, start.heading, e, end.heading, wl, we, table, bits, True,
                          klimit, banned, _NO_LIMIT, plans, CORRIDOR_RESUME if got_kept is None else KEPT_RESUME, ws,
                          CORRIDOR_FIRST, keep)
    cost, path, expanded, _, _, bg, bslot, front, dry, _WORK.ws = got[:10]
    if first and kept is not None:
        if cost == -3:
            kept.put((key, None, None), 0)
        else:
            state = kept_search(got)
            kept.put((key, plans, state), kept_bytes(state) + plans.nbytes)
    if cost == -3:
        return None
    if max_run is not None and cost >= 0 and not within_runs(_cells(path, shape[1], shape[2]), max_run, ends):
        pend, lmin = plan_from_end(enter, s, e, end.heading, we, pbits)
        cost, path, more = slope_corridor(enter.ravel(), shape, s, start.heading, e, end.heading, wl, we, table,
                                          int(max_run), klimit, plans, bg, bslot, front, dry, pend, lmin,
                                          np.asarray(ends, dtype=np.int64))
        expanded += more
    return cost, path, expanded


def _cost_to_go(enter, shape, e, end_heading, wl, we, table, bits, dtype, max_enter, bound=None) -> np.ndarray:
    """The run-limited search's heuristic (see forward_cost_to_go): a backward drainage search from the end,
    complete, or with `bound` (a forward cost the searches are not expected to exceed) stopped where it can
    no longer matter below that bound."""
    nstate = 6 * int(np.prod(shape))
    rdist = np.zeros(nstate, dtype=dtype)
    limit = _NO_LIMIT if bound is None else np.int64(bound + max_enter)
    search(enter.ravel(), shape, e, FREE if end_heading == FREE else end_heading ^ 1, -1, FREE, wl, we, False, table,
           bits, rdist, np.empty(nstate, dtype=np.int8), np.zeros(nstate, dtype=np.int32), False, limit, 5, _NO_HCELL,
           _NO_LIMIT)
    out = np.empty(nstate, dtype=dtype)
    # Unknown backward costs exceed the limit, so the forward ones from there exceed limit + 1 - max_enter + e(end).
    cap = -1 if bound is None else int(limit) + 1 - max_enter + int(enter.ravel()[e])
    forward_cost_to_go(rdist, enter.ravel(), e, we, np.int64(cap), out)
    return out


def slope_heuristic(free: np.ndarray, d: np.ndarray, end: Port, weights: Weights,
                    bound: Optional[int] = None) -> np.ndarray:
    """The heuristic of the run-limited drainage search for one pipe: the exact cost-to-go of a drainage
    route (never rising, no run limit) on `free`, per state, capped above `bound` (a route cost in the unit
    of integer_weights; None: uncapped and complete). It stays admissible and consistent on any grid that
    only removes cells from `free` or adds costs, so one serves every later search of the pipe."""
    wl, we, wi, _ = integer_weights(weights)
    table = elbow_table()
    shape = tuple(n + 2 for n in free.shape)
    enter = np.empty(shape, dtype=np.int32)
    dmax, _ = _enter_costs(free, d, _NO_EXTRA, False, wl, wi, enter)
    nstate = 6 * int(np.prod(shape))
    dtype = np.int32 if nstate * (wl + we + wi * dmax + 1) < np.iinfo(np.int32).max else np.int64
    _, ny2, nz2 = shape
    e = ((end.ijk[0] + 1) * ny2 + end.ijk[1] + 1) * nz2 + end.ijk[2] + 1
    return _cost_to_go(enter, shape, e, end.heading, wl, we, table, _bucket_bits(wl, we, wi, dmax, table), dtype,
                       wl + wi * dmax, bound)


@functools.lru_cache(maxsize=None)
def _warm_slope(dtype: type) -> None:
    """Load the run-limited search's kernels, only needed by drainage with a min_slope."""
    enter = np.full((5, 3, 3), -1, dtype=np.int32)
    enter[1:4, 1, 1] = 1
    n = enter.size * 6
    for hcell in (_NO_HCELL, np.zeros(enter.size, dtype=dtype)):
        for bits in (0, 3):
            slope_search(enter.ravel(), enter.shape, 1 * 9 + 4, 0, 3 * 9 + 4, 0, 1, np.zeros(n, dtype=dtype), 5,
                         _NO_LIMIT, 1, elbow_table(), hcell, bits, np.array([5, 5, 5], dtype=np.int64))
    forward_cost_to_go(np.zeros(n, dtype=dtype), enter.ravel(), 3 * 9 + 4, 1, np.int64(-1), np.zeros(n, dtype=dtype))


#: A* on a grid of more than CELL_H_FIRST cells with installation costs takes the cell-level cost-to-go only
#: after expanding CELL_H_MIN_BUDGET states, or the grid's cells / CELL_H_BUDGET_DIV if more: that backward
#: search costs about a pass over the cells. Smaller grids (a room) take it from the start.
CELL_H_FIRST = 2_000_000
CELL_H_MIN_BUDGET = 20_000
CELL_H_BUDGET_DIV = 8
#: A* on a grid of more than CORRIDOR_CELLS cells (with its border; a room of the paper has at most about
#: 430 k) is solvers.corridor's, whose work follows the route; on smaller grids the room search, whose ties
#: the paper's Table 2 records.
CORRIDOR_CELLS = 500_000
#: Its backward search, once it has reached the start, is resumed by at most this many steps each time the
#: forward one is about to expand a state it has not closed (a deterministic budget: the forward search then
#: takes a looser bound for that state, and stays exact).
CORRIDOR_RESUME = 64
#: The same for a search that resumes a pipe's kept backward search (see _corridor_route): that one already
#: reached the start on the pipe's grid with nothing placed, and resuming it helps only where the routes of
#: that grid go, so fewer steps per expansion. On the scale scenes' 10 pipes (chosen on the 1 M-cell room,
#: then checked on the 8 M-cell one): 16 steps took the route from 1.4 to 0.9 s and from 4.7-6.9 to 3.8-4.2 s
#: against 64; 0 (frozen) took 79 s.
KEPT_RESUME = 16
#: A backward search that has closed this many states without reaching the start gives up, and the room search
#: routes the pipe: on an open floor with installation costs its bounds miss most of the elbows a route along
#: the structure makes, and it would close most of the grid (11.7 M states on the 50 m floor).
CORRIDOR_FIRST = 3_000_000
#: The corridor search also with an installation term (tests, and a choice to make per scene some day): by
#: default such routes take the room search.
CORRIDOR_INSTALL = False


def _work(nstate: int, dtype) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The search's work arrays: dist (zeros, calloc: only the pages the search touches are ever written),
    par and el."""
    return np.zeros(nstate, dtype=dtype), np.empty(nstate, dtype=np.int8), np.zeros(nstate, dtype=np.int32)


def _cells(path: np.ndarray, ny2: int, nz2: int) -> np.ndarray:
    """(n, 3) ijk of a path of flat indices into the grid with its one-cell border."""
    i, rem = np.divmod(path, ny2 * nz2)
    j, k = np.divmod(rem, nz2)
    return np.stack([i - 1, j - 1, k - 1], axis=1)


def find_route(free: np.ndarray, d: np.ndarray, start: Port, end: Port, weights: Weights,
               heuristic: bool = True, no_up: bool = False, extra: Optional[np.ndarray] = None,
               limit: Optional[int] = None, max_run: Optional[int] = None,
               slope_h: Optional[Callable[[int], np.ndarray]] = None, lone: Optional[np.ndarray] = None,
               kept=None, ends: Optional[tuple[int, int, int]] = None) -> RouteResult:
    """Minimum-cost route between two ports, on arrays (the solvers below wrap it for a PipeProblem):
    A* with `heuristic`, else Dijkstra.

    free: (nx, ny, nz) bool, cells the route may use (both ports included). d: (nx, ny, nz) int installation
    distances. The route never re-enters its start cell, makes no U-turn and ends when it reaches the end cell.
    extra: (nx, ny, nz) int, an added cost of entering each cell (negotiation's congestion). With `limit`,
    only a route costing at most that is wanted: the search gives up (cells None) once it proves there is none.
    max_run (drainage with a minimum slope; implies no_up): at most that many horizontal moves between two
    moves down, from the start and into the end; ends (first, last, drop; default max_run each) limits the level
    moves before the first move down, and into the end those of a last level run (or, before a move down into
    it, those before that move): what a continuous fall between the exact ports needs (problem.fall_ends).
    slope_h(bound), called only when the run limit binds, returns
    that search's heuristic (`slope_heuristic`), computed once on a grid this one only restricts.
    lone (the pipe's grid with nothing placed, which `free` only restricts) and kept (problem.KeptSearch): on
    a large grid the corridor search keeps the backward search of the pipe's search on `lone` and resumes a
    copy of it in the pipe's later searches (see _corridor_route).
    """
    wl, we, wi, _ = integer_weights(weights)
    if max_run is not None and ends is None:
        ends = (max_run, max_run, max_run)
    table = elbow_table()
    shape = tuple(n + 2 for n in free.shape)
    nstate = 6 * int(np.prod(shape))
    if extra is None:
        extra = _NO_EXTRA
    t0 = time.perf_counter()
    enter = np.empty(shape, dtype=np.int32)
    dmax, xmax = _enter_costs(free, d, np.asarray(extra, dtype=np.int64), extra is not _NO_EXTRA, wl, wi, enter)
    edge = wl + we + wi * dmax + xmax
    if wl + wi * dmax + xmax >= np.iinfo(np.int32).max or nstate * (edge + 1) >= 2**62:
        raise UsageError(f"weights {weights.as_dict()} span too wide a range for exact integer costs on this "
                         f"grid; use fewer decimals or a smaller ratio between the weights")
    # int32 work arrays when no cost can overflow them: half the memory traffic of int64.
    dtype = np.int32 if nstate * (edge + 1) < np.iinfo(np.int32).max else np.int64
    _, ny2, nz2 = shape
    s = ((start.ijk[0] + 1) * ny2 + start.ijk[1] + 1) * nz2 + start.ijk[2] + 1
    e = ((end.ijk[0] + 1) * ny2 + end.ijk[1] + 1) * nz2 + end.ijk[2] + 1
    klimit = _NO_LIMIT if limit is None else np.int64(limit - wi * int(d[start.ijk]))
    banned = 4 if no_up or max_run is not None else -1
    cells = int(np.prod(shape))
    emax = wl + wi * dmax + xmax
    # The corridor search's backward queue: over one push f rises by the entering cost and an elbow, and its
    # bound from the start by at most 3 entering costs, 2 elbows and a length unit (a projection reached
    # along another axis goes round through a neighbouring line), so by less than 6 (entering cost + elbow).
    cbits = max(int(6 * (emax + we) + 1).bit_length(), 1)
    # The corridor search where its bounds are strong: without an installation term. With installation costs
    # the route follows the structure and bends where the projections cannot see; there the room search's
    # cell-level field is the stronger guide (and its run-limited drainage search is faster, though on a
    # storey not always exact: see the README).
    corridor = wi == 0 or CORRIDOR_INSTALL
    if bool(heuristic) and cells > CORRIDOR_CELLS and cbits <= MAX_BUCKET_BITS and corridor:
        tw = time.perf_counter()
        _warm_corridor(max_run is not None)
        t0 += time.perf_counter() - tw
        # The pipe's search with nothing placed is the one on its lone grid itself (PipeProblem passes it as
        # both); a later grid that happens to equal it is a later search like any other.
        first = kept is not None and free is lone and extra is _NO_EXTRA and limit is None

        def lone_enter() -> np.ndarray:
            out = np.empty(shape, dtype=np.int32)
            _enter_costs(lone, d, _NO_EXTRA, False, wl, wi, out)
            return out

        got = _corridor_route(enter, s, e, start, end, wl, we, emax, cbits, klimit, banned, max_run,
                              kept if lone is not None else None, lone_enter, first, ends)
    else:
        got = None
    if got is not None:
        cost, path, expanded = got
    else:
        # With installation costs (or negotiation's) the elbow heuristic misses most of the cost still to come:
        # A* can also take the cell-level cost-to-go, a backward Dijkstra over cells (no headings) towards the
        # start. That search settles every cell cheaper than the start, which on a storey costs far more than the
        # A* it guides: on a grid of more than CELL_H_FIRST cells A* first goes without it, and takes it only past
        # a budget of expansions (a deterministic rule, so the same problem always gets the same route).
        # Drainage on such a grid takes a cell field of its own from the start, the drainage route's (never
        # rising): far tighter than the others', and the run-limited search below reuses it.
        cell_h = bool(heuristic) and (wi * dmax + xmax) > 0
        expanded = 0
        cost = -2
        cells = int(np.prod(shape))
        big = cells > CELL_H_FIRST
        hcell = _NO_HCELL
        # The drainage field is of a directed graph (no move up): over a move down it can rise by up to its largest
        # value (the start's, which every cell it did not settle gets), not by one entering cost, so the searches
        # it guides size their bucket queues for that. (Sized for an entering cost, the queue aliased, and a
        # storey's 1 % drainage route came out 8 % above its optimum.)
        directed = bool(heuristic) and big and banned == 4
        tw = time.perf_counter()
        # Loading the kernels is start-up, not routing: only the variants this search takes.
        _warm_room(dtype, not cell_h or (big and not directed), cell_h or directed)
        t0 += time.perf_counter() - tw
        dbits = 0
        if directed:
            hcell = np.empty(cells, dtype=dtype)
            cell_cost_to_go(enter.ravel(), shape, e, s, max(int(wl + wi * dmax + xmax + 1).bit_length(), 1), hcell, 4)
            cell_h = True
            emax_t = int(table[table < 99].max())
            spread = (wl + we + wi * dmax + xmax) + max(wl, int(hcell[s])) + we * emax_t + 1
            dbits = int(spread).bit_length()
            dbits = dbits if dbits <= MAX_BUCKET_BITS else 0
        elif cell_h and big:
            budget = max(CELL_H_MIN_BUDGET, cells // CELL_H_BUDGET_DIV)
            dist, par, el = _work(nstate, dtype)
            cost, path, expanded = search(enter.ravel(), shape, s, start.heading, e, end.heading, wl, we, True, table,
                                          _bucket_bits(wl, we, wi, dmax, table, xmax), dist, par, el, True, klimit,
                                          banned, _NO_HCELL, np.int64(budget))
        # A drainage pipe whose ends lie more than twice its run limit apart (level) needs descents the route
        # without the limit, which descends as few times as it can, does not make: no use searching for that
        # route first (on a storey it touched a page per state it reached, 1.3-2 s); the run-limited search
        # is exact on its own.
        limited_only = (directed and max_run is not None
                        and abs(start.ijk[0] - end.ijk[0]) + abs(start.ijk[1] - end.ijk[1]) > 2 * max_run)
        if cost == -2 and not limited_only:  # no budget, or over it
            if cell_h and hcell is _NO_HCELL:
                hcell = np.empty(int(np.prod(shape)), dtype=dtype)
                cell_cost_to_go(enter.ravel(), shape, e, s, max(int(wl + wi * dmax + xmax + 1).bit_length(), 1), hcell,
                                -1)
            dist, par, el = _work(nstate, dtype)
            cost, path, more = search(enter.ravel(), shape, s, start.heading, e, end.heading, wl, we, bool(heuristic),
                                      table, dbits if directed else _bucket_bits(wl, we, wi, dmax, table, xmax, cell_h),
                                      dist, par, el, True, klimit, banned, hcell, _NO_LIMIT)
            expanded += more
        dist = par = el = None  # before a run-limited search: it has arrays of its own
        if limited_only:
            runs = [max_run + 1]
        else:
            runs = level_runs(_cells(path, ny2, nz2)) if max_run is not None and cost >= 0 else [0]
            if max_run is not None and cost >= 0 and not within_runs(_cells(path, ny2, nz2), max_run, ends):
                runs = runs + [max_run + 1]  # its ends run too long level: the run-limited search too
        if max(runs) > (max_run or 0):
            tw = time.perf_counter()
            _warm_slope(dtype)  # compiling or loading these kernels is start-up too
            t0 += time.perf_counter() - tw
            # The route without the run limit runs too long level: search again with the limit, guided by the
            # exact cost-to-go without it (from slope_h, else on this grid).
            # A bound for the backward search: the unlimited route's cost plus two elbows for each drop the run
            # limit needs beyond the unlimited route's (each drop turns down and back), two drops to spare, and
            # some moves; or the caller's limit.
            extra_drops = sum(max(0, -(-r // max(max_run, 1)) - 1) for r in runs)
            bound = int(min(klimit, cost + 2 * we * (extra_drops + 2) + 20 * wl))
            bits = _bucket_bits(wl, we, wi, dmax, table, xmax)
            if big and heuristic:  # the drainage cell field from above
                hfield = _NO_HCELL
            else:
                hcell = _NO_HCELL
                hfield = slope_h(bound) if slope_h is not None else _cost_to_go(enter, shape, e, end.heading, wl, we,
                                                                                table, bits, dtype, wl + wi * dmax + xmax,
                                                                                bound)
            sbits = dbits  # on a storey the drainage field guides it (see `directed` above)
            cost, path, more = slope_search(enter.ravel(), shape, s, start.heading, e, end.heading, we, hfield,
                                            int(max_run), klimit, wl, table, hcell, sbits,
                                            np.asarray(ends, dtype=np.int64))
            expanded += more
    elapsed = time.perf_counter() - t0
    if cost < 0:
        return RouteResult(None, None, elapsed, int(expanded))
    cells = _cells(path, ny2, nz2)
    # The search charges each cell it enters; the objective also counts the start cell's d.
    return RouteResult(cells, int(cost) + wi * int(d[start.ijk]), elapsed, int(expanded))


@dataclass(frozen=True)
class AStar:
    """The exact router: A* on (cell, heading) with an admissible, consistent heuristic (Manhattan moves and
    the fewest elbows in empty space). Returns the proven minimum-cost route."""

    name: ClassVar[str] = "astar"
    exact: ClassVar[bool] = True
    heuristic: ClassVar[bool] = True
    tree: str = "auto"
    """Branched networks (solvers.tree): exact up to EXACT_TERMINALS terminals (auto), exact, or fast."""

    def solve(self, problem: PipeProblem, weights: Weights, *, extra: Optional[np.ndarray] = None,
              limit: Optional[int] = None) -> RouteResult:
        if problem.terminals:
            from .tree import solve_network

            return solve_network(problem, weights, extra=extra, limit=limit, mode=self.tree)
        slope_h = None
        if problem.max_run is not None:
            def slope_h(bound: int) -> np.ndarray:  # once per pipe and weights, on its grid with nothing placed
                key = ("slope_h", weights)
                if key not in problem.memo:
                    problem.memo[key] = slope_heuristic(problem.lone, problem.d, problem.end, weights, bound)
                return problem.memo[key]
        return find_route(problem.usable, problem.d, problem.start, problem.end, weights, self.heuristic,
                          no_up=problem.no_up, extra=extra, limit=limit, max_run=problem.max_run, slope_h=slope_h,
                          lone=problem.lone, kept=problem.kept, ends=problem.ends)


@dataclass(frozen=True)
class Dijkstra(AStar):
    """A* with a zero heuristic: settles every state cheaper than the optimum; among optimal routes it keeps
    the one with the fewest elbows."""

    name: ClassVar[str] = "dijkstra"
    heuristic: ClassVar[bool] = False


def reverse_cost_field(free: np.ndarray, d: np.ndarray, end: Port, weights: Weights,
                       limit: Optional[int] = None, no_up: bool = False) -> np.ndarray:
    """(nx, ny, nz, 6) int64: R[c, m] = the cost of the cheapest route from the end backwards that arrives in
    cell c moving along heading m, in the integer unit of objective.integer_weights; -1 where not reached.

    Forward, a pipe in cell c with heading h whose next move is m still pays R[c, m ^ 1] + w_elbow * [m != h]
    - w_install * d(c) + w_install * d(end): this is the exact router's cost-to-go, which labels states for
    imitation learning. `limit` stops the search once costs exceed it (states beyond stay -1). no_up: for
    drainage, which never moves along +z (so the backward search never along -z).
    """
    wl, we, wi, _ = integer_weights(weights)
    table = elbow_table()
    shape = tuple(n + 2 for n in free.shape)
    enter = np.full(shape, -1, dtype=np.int32)
    enter[1:-1, 1:-1, 1:-1] = np.where(free, wl + wi * d.astype(np.int64), -1)
    _, ny2, nz2 = shape
    s = ((end.ijk[0] + 1) * ny2 + end.ijk[1] + 1) * nz2 + end.ijk[2] + 1
    n = 6 * enter.size
    _warm(np.int64)
    dist = np.zeros(n, dtype=np.int64)
    h0 = FREE if end.heading == FREE else end.heading ^ 1
    dmax = int(d[free].max()) if free.any() else 0
    search(enter.ravel(), shape, s, h0, -1, FREE, wl, we, False, table, _bucket_bits(wl, we, wi, dmax, table),
           dist, np.empty(n, dtype=np.int8), np.zeros(n, dtype=np.int32), False,
           _NO_LIMIT if limit is None else np.int64(limit), 5 if no_up else -1, _NO_HCELL, _NO_LIMIT)
    closed = dist < 0
    out = np.where(closed, -1 - dist, -1).reshape(*shape, 6)[1:-1, 1:-1, 1:-1]
    return np.ascontiguousarray(out)
