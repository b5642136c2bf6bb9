"""The trained policy as plain numpy, and the masked rollouts `route --method drl` uses: greedy, and a beam."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

import numpy as np

from ..jit import numba
from ..scene import FREE
from .config import DEFAULT_BEAM, DEFAULT_TOPK
from .features import GUIDE_BLOCK, STEPS, observe_batch


@dataclass(frozen=True)
class NumpyPolicy:
    """Shared MLP (ReLU) then the action head: logits = W_pi relu(... relu(W_0 x + b_0)) + b_pi."""

    layers: tuple[tuple[np.ndarray, np.ndarray], ...]
    head: tuple[np.ndarray, np.ndarray]
    preset: str
    drop: tuple[str, ...]
    guide_block: int = GUIDE_BLOCK
    """The guide's block side it was trained with (features.GUIDE_BLOCK; models from before issue 29: 2)."""

    def logits(self, obs: np.ndarray) -> np.ndarray:
        x = obs
        for w, b in self.layers:
            x = np.maximum(w @ x + b, 0.0)
        w, b = self.head
        return w @ x + b

    def kernel_weights(self):
        """The weights as _mlp takes them: (tuple of layer weights, tuple of biases, head weight, head bias),
        float32 and C-contiguous."""
        c = lambda a: np.ascontiguousarray(a, dtype=np.float32)  # noqa: E731
        if not self.layers:  # numba needs a typed tuple: a single layer that passes its input through is not
            raise ValueError("a policy without hidden layers")  # what MaskablePPO trains; refused here
        return (tuple(c(w) for w, _ in self.layers), tuple(c(b) for _, b in self.layers), c(self.head[0]),
                c(self.head[1]))

    def act(self, obs: np.ndarray, mask: np.ndarray) -> int:
        return int(np.argmax(np.where(mask, self.logits(obs), -np.inf)))

    @classmethod
    def from_state_dict(cls, sd: dict, preset: str, drop: tuple[str, ...],
                        guide_block: int = GUIDE_BLOCK) -> "NumpyPolicy":
        """From a MaskablePPO policy's state dict (name -> array): the shared extractor's Linear layers, then
        the action head; the value head is left out."""
        sd = {k: np.asarray(v, dtype=np.float32) for k, v in sd.items()}
        layers, i = [], 0
        while f"features_extractor.net.{i}.weight" in sd:
            layers.append((sd[f"features_extractor.net.{i}.weight"], sd[f"features_extractor.net.{i}.bias"]))
            i += 2  # Linear, ReLU, Linear, ReLU, ...
        return cls(tuple(layers), (sd["action_net.weight"], sd["action_net.bias"]), preset, tuple(drop), guide_block)

    @classmethod
    def from_sb3(cls, model, preset: str, drop: tuple[str, ...], guide_block: int = GUIDE_BLOCK) -> "NumpyPolicy":
        """From a live MaskablePPO model (training); the arrays are copies."""
        sd = {k: v.detach().cpu().numpy().astype(np.float32) for k, v in model.policy.state_dict().items()}
        return cls.from_state_dict(sd, preset, drop, guide_block)


def sidecar_path(model_path: Path) -> Path:
    """NAME.yaml beside NAME.zip: a copy of the metadata inside the model, for people (and diffs); pipetool
    never reads it."""
    return model_path.with_suffix(".yaml")


@dataclass(frozen=True)
class Rollout:
    cells: Optional[np.ndarray]
    """(n, 3) int ijk, or None when the pipe did not reach the end."""
    reason: Optional[str]
    time_s: float
    observe_s: float
    """Of time_s, the part spent computing observations and masks."""
    steps: int
    cost: Optional[int] = None
    """beam_route: the route's cost as the beam added it up (objective.int_route_cost's unit)."""


def greedy_route(policy: NumpyPolicy, task, max_steps: Optional[int] = None) -> Rollout:
    """Follow the policy's most likely allowed move until the end is reached, the pipe is trapped or the step
    limit is hit. Revisits are masked, so the rollout cannot loop."""
    t0 = time.perf_counter()
    task.reset()
    s, e = task.start.ijk, task.end.ijk
    limit = max_steps or 4 * sum(abs(a - b) for a, b in zip(s, e)) + 64
    t_obs = 0.0
    steps = 0
    while not task.done:
        if steps >= limit:
            return Rollout(None, f"step limit: {limit} moves without reaching the end", time.perf_counter() - t0,
                           t_obs, steps)
        ta = time.perf_counter()
        obs = task.observe()
        mask = task.action_mask()
        t_obs += time.perf_counter() - ta
        if not mask.any():
            return Rollout(None, f"trapped at cell {list(task.cell)} after {steps} moves", time.perf_counter() - t0,
                           t_obs, steps)
        task.move(policy.act(obs, mask))
        steps += 1
    return Rollout(np.array(task.cells, dtype=np.int64), None, time.perf_counter() - t0, t_obs, steps)


@numba.njit(cache=True)
def _expand(cells, heads, runs, g, logp, masks, nb, topk, d, ei, ej, ek, hr, table, wl, we, wi,
            o_beam, o_move, o_cell, o_g, o_f, o_logp):
    """The candidate moves of the first nb routes: for each, its allowed moves with the policy's topk highest
    log-probabilities (logp (B, 6), cumulative), each with its cost so far g (the integer unit of the exact
    search) and f = g + a lower bound of the cost still to pay: the length and the elbows still needed in
    empty space (A*'s heuristic, admissible), so that a route pruned for f >= the best route's cost could
    not have beaten it. A move onto the end has f = g and its end elbow paid. Returns the number of
    candidates written."""
    n = 0
    for b in range(nb):
        for _ in range(topk):
            best = -1
            for m in range(6):
                if masks[b, m] and (best < 0 or logp[b, m] > logp[b, best]):
                    best = m
            if best < 0:
                break
            m = best
            masks[b, m] = False
            i = cells[b, 0] + STEPS[m, 0]
            j = cells[b, 1] + STEPS[m, 1]
            k = cells[b, 2] + STEPS[m, 2]
            h = heads[b]
            cost = g[b] + wl + wi * d[i, j, k] + (we if h != FREE and m != h else 0)
            if i == ei and j == ej and k == ek:
                cost += we if hr != FREE and m != hr else 0
                f = cost
            else:
                code = (np.sign(ei - i) + 1) * 9 + (np.sign(ej - j) + 1) * 3 + (np.sign(ek - k) + 1)
                f = cost + wl * (abs(ei - i) + abs(ej - j) + abs(ek - k)) + we * table[code, m, hr]
            o_beam[n] = b
            o_move[n] = m
            o_cell[n, 0] = i
            o_cell[n, 1] = j
            o_cell[n, 2] = k
            o_g[n] = cost
            o_f[n] = f
            o_logp[n] = logp[b, m]
            n += 1
    return n


@numba.njit(cache=True)
def _mark(closed, ncell, parent, q, bit, on):
    """Set (on) or clear route bit `bit` on every cell of the route ending at node q."""
    while q >= 0:
        i, j, k = ncell[q, 0], ncell[q, 1], ncell[q, 2]
        if on:
            closed[i, j, k] |= bit
        else:
            closed[i, j, k] &= ~bit
        q = parent[q]


@numba.njit(cache=True)
def _select(k, width, c_beam, c_move, c_cell, c_g, c_f, c_logp, ei, ej, ek, best, closed, alive, nodes, parent,
            ncell, n_nodes, cells, heads, runs, g, cum):
    """Keep the `width` likeliest of k candidates (the policy's cumulative log-probability), one per cell,
    dropping those that cannot beat `best` ([cost, node]); a candidate on the end that beats it becomes it.
    Slot 0's likeliest move is kept first, so that slot 0 follows the policy's greedy rollout for as long as
    that goes on. Routes live in slots (alive), the route in slot b ending at node nodes[b] with its cells
    marked by bit b of closed. A kept candidate takes its route's slot where no likelier sibling took it, so that bits move
    only for routes that branch or end. Updates the slots in place (cells, heads, runs, g, cum, nodes,
    alive). Returns (routes alive, nodes used)."""
    order = np.argsort(-c_logp[:k], kind="mergesort")
    kept = 0
    src = np.empty(width, np.int64)
    first = -1  # slot 0's likeliest move goes first: slot 0 is the greedy rollout, kept whatever the others
    for q in range(k):
        if c_beam[q] == 0:
            first = q
            break
    for t in range(-1, k):
        if t < 0:
            if first < 0:
                continue
            q = first
        else:
            q = order[t]
            if q == first:
                continue
        if best[0] >= 0 and c_f[q] >= best[0]:
            continue
        i, j, kk = c_cell[q, 0], c_cell[q, 1], c_cell[q, 2]
        if i == ei and j == ej and kk == ek:
            best[0] = c_g[q]
            best[1] = n_nodes
            parent[n_nodes] = nodes[c_beam[q]]
            ncell[n_nodes, 0], ncell[n_nodes, 1], ncell[n_nodes, 2] = i, j, kk
            n_nodes += 1
            continue
        if kept == width:
            continue
        dup = False
        for u in range(kept):
            w = src[u]
            if c_cell[w, 0] == i and c_cell[w, 1] == j and c_cell[w, 2] == kk:
                dup = True
                break
        if not dup:
            src[kept] = q
            kept += 1
    slot = np.full(kept, -1, np.int64)
    taken = np.zeros(width, np.bool_)
    for t in range(kept):
        b = c_beam[src[t]]
        if not taken[b]:
            taken[b] = True
            slot[t] = b
    old_nodes = nodes.copy()
    old_runs = runs.copy()
    for b in range(width):  # live routes that no continuation keeps in their slot: their bit off their cells
        if alive[b] and not taken[b]:
            _mark(closed, ncell, parent, old_nodes[b], np.uint64(1) << np.uint64(b), False)
    for t in range(kept):
        if slot[t] < 0:
            for f in range(width):
                if not taken[f]:
                    taken[f] = True
                    slot[t] = f
                    break
    for t in range(kept):
        q = src[t]
        b = c_beam[q]
        f = slot[t]
        bit = np.uint64(1) << np.uint64(f)
        if f != b:
            _mark(closed, ncell, parent, old_nodes[b], bit, True)  # the route it continues, under its new bit
        i, j, kk = c_cell[q, 0], c_cell[q, 1], c_cell[q, 2]
        closed[i, j, kk] |= bit
        parent[n_nodes] = old_nodes[b]
        ncell[n_nodes, 0], ncell[n_nodes, 1], ncell[n_nodes, 2] = i, j, kk
        nodes[f] = n_nodes
        n_nodes += 1
        cells[f, 0], cells[f, 1], cells[f, 2] = i, j, kk
        heads[f] = c_move[q]
        g[f] = c_g[q]
        cum[f] = c_logp[q]
        runs[f] = 0 if c_move[q] == 5 else old_runs[b] + 1
    for f in range(width):
        alive[f] = taken[f]
    return kept, n_nodes


@numba.njit(cache=True, fastmath=True)
def _mlp(Ws, bs, Wh, bh, x, nb, out, h1, h2):
    """out[:nb] = the policy's logits for x[:nb] (Linear + ReLU layers Ws, bs, then the head): plain loops,
    so that a step of a few routes never waits on BLAS threads, four routes at a time through each row of a
    layer's weights (each row read once for the four: half the time of one route at a time)."""
    n_in = x.shape[1]
    for b in range(nb):
        for i in range(n_in):
            h1[b, i] = x[b, i]
    width = n_in
    for L in range(len(Ws)):
        W = Ws[L]
        bias = bs[L]
        m = W.shape[0]
        b = 0
        while b + 4 <= nb:
            for o in range(m):
                a0 = a1 = a2 = a3 = bias[o]
                for i in range(width):
                    w = W[o, i]
                    a0 += w * h1[b, i]
                    a1 += w * h1[b + 1, i]
                    a2 += w * h1[b + 2, i]
                    a3 += w * h1[b + 3, i]
                h2[b, o] = a0 if a0 > 0.0 else 0.0
                h2[b + 1, o] = a1 if a1 > 0.0 else 0.0
                h2[b + 2, o] = a2 if a2 > 0.0 else 0.0
                h2[b + 3, o] = a3 if a3 > 0.0 else 0.0
            b += 4
        for b in range(b, nb):
            for o in range(m):
                acc = bias[o]
                for i in range(width):
                    acc += W[o, i] * h1[b, i]
                h2[b, o] = acc if acc > 0.0 else 0.0
        for b in range(nb):
            for o in range(m):
                h1[b, o] = h2[b, o]
        width = m
    for b in range(nb):
        for o in range(Wh.shape[0]):
            acc = bh[o]
            for i in range(width):
                acc += Wh[o, i] * h1[b, i]
            out[b, o] = acc


@numba.njit(cache=True)
def _beam_loop(Ws, bs, Wh, bh, usable, closed, blocked, structure, support, faces, d, guide, blk, table, groups,
               no_up, max_run, ei, ej, ek, hr, wl, we, wi, width, topk, limit, obs, masks, cells, heads, runs, g, cum,
               nodes, parent, ncell, best, c_beam, c_move, c_cell, c_g, c_f, c_logp, logits, h1, h2):
    """beam_route's steps: observe, the policy, expand, select, until no route is left or `limit` steps.
    Returns (steps, nodes used, 1 if the step limit stopped it)."""
    n_alive, n_nodes, steps = 1, 1, 0
    alive = np.zeros(width, np.bool_)
    alive[0] = True
    logp = np.empty((width, 6), np.float64)
    while n_alive > 0:
        if steps >= limit:
            return steps, n_nodes, 1
        nb = 1 if steps == 0 else width
        observe_batch(usable, closed, blocked, structure, support, faces, d, guide, blk, cells, heads, nb, ei, ej, ek,
                      hr, table, groups, no_up, runs, max_run, obs, masks)
        for b in range(nb):
            if not alive[b]:
                masks[b, :] = False
        _mlp(Ws, bs, Wh, bh, obs, nb, logits, h1, h2)
        for b in range(nb):
            top = -np.inf
            for m in range(6):
                if masks[b, m] and logits[b, m] > top:
                    top = logits[b, m]
            z = 0.0
            if top == -np.inf:
                for m in range(6):
                    logp[b, m] = -np.inf
                continue
            for m in range(6):
                if masks[b, m]:
                    z += np.exp(logits[b, m] - top)
            for m in range(6):
                logp[b, m] = (logits[b, m] - top - np.log(z) + cum[b]) if masks[b, m] else -np.inf
        k = _expand(cells, heads, runs, g, logp, masks, nb, topk, d, ei, ej, ek, hr, table, wl, we, wi,
                    c_beam, c_move, c_cell, c_g, c_f, c_logp)
        steps += 1
        n_alive, n_nodes = _select(k, width, c_beam, c_move, c_cell, c_g, c_f, c_logp, ei, ej, ek, best, closed,
                                   alive, nodes, parent, ncell, n_nodes, cells, heads, runs, g, cum)
    return steps, n_nodes, 0


def beam_route(policy: NumpyPolicy, task, weights: tuple[int, int, int], width: int = DEFAULT_BEAM,
               topk: int = DEFAULT_TOPK, max_steps: Optional[int] = None) -> Rollout:
    """The policy's routes, `width` of them side by side: at each step every kept route tries the policy's
    `topk` most likely allowed moves, and the `width` likeliest of all these (the policy's cumulative
    log-probability), one per cell, go on, less those whose cost so far plus an estimate of the rest
    (_expand, a lower bound) cannot beat the cheapest route that reached the end. Each route's own cells are closed to it
    alone (a bit of task.closed per route, _select): it never crosses itself, and the other routes do not
    exist for it. Stops when no route is left, and returns the cheapest that reached the end.

    weights: (length, elbow, install) in the integer unit of objective.integer_weights. width = topk = 1 is
    greedy_route. Each step costs the same whatever the room's size, and there are at most `max_steps`
    (4 x the Manhattan distance + 64). All of it runs in one kernel (_beam_loop)."""
    t0 = time.perf_counter()
    task.reset()
    wl, we, wi = (int(v) for v in weights)
    s, e, hr = task.start.ijk, task.end.ijk, task.end.heading
    limit = max_steps or 4 * sum(abs(a - b) for a, b in zip(s, e)) + 64
    if s == e:
        return Rollout(np.array([s], dtype=np.int64), None, time.perf_counter() - t0, 0.0, 0)
    d = task.d
    cap = width * topk
    n_obs = task.obs.shape[0]
    obs = np.zeros((width, n_obs), dtype=np.float32)
    masks = np.zeros((width, 6), dtype=np.bool_)
    cells = np.zeros((width, 3), dtype=np.int64)
    cells[0] = s
    heads = np.full(width, task.start.heading, dtype=np.int64)
    runs = np.zeros(width, dtype=np.int64)
    g = np.zeros(width, dtype=np.int64)
    g[0] = wi * int(d[s])
    cum = np.zeros(width, dtype=np.float64)
    nodes = np.zeros(width, dtype=np.int64)
    size = 2 * limit * width + 2  # each step keeps at most width routes and records at most width ends
    parent = np.full(size, -1, dtype=np.int64)
    ncell = np.zeros((size, 3), dtype=np.int64)
    ncell[0] = s
    c_beam, c_move = np.zeros(cap, np.int64), np.zeros(cap, np.int64)
    c_cell, c_g = np.zeros((cap, 3), np.int64), np.zeros(cap, np.int64)
    c_f, c_logp = np.zeros(cap, np.int64), np.zeros(cap, np.float64)
    best = np.array([-1, -1], dtype=np.int64)
    max_run = -1 if task.max_run is None else int(task.max_run)
    Ws, bs, Wh, bh = policy.kernel_weights()
    hidden = max([n_obs] + [w.shape[0] for w in Ws])
    h1, h2 = np.zeros((width, hidden), np.float32), np.zeros((width, hidden), np.float32)
    logits = np.zeros((width, 6), np.float32)
    try:
        steps, n_nodes, capped = _beam_loop(
            Ws, bs, Wh, bh, task.usable, task.closed, task.blocked, task.structure, task.support, task.faces, d,
            task.guide, task.guide_block, task.table, task.groups, task.no_up, max_run, e[0], e[1], e[2], hr, wl, we,
            wi, width, topk, limit, obs, masks, cells, heads, runs, g, cum, nodes, parent, ncell, best, c_beam,
            c_move, c_cell, c_g, c_f, c_logp, logits, h1, h2)
    except BaseException:
        task.closed.fill(0)  # which cells the kernel closed is not known: open them all
        task.reset()
        raise
    used = ncell[:n_nodes]
    task.closed[used[:, 0], used[:, 1], used[:, 2]] = 0
    task.reset()
    if best[1] < 0:
        reason = (f"step limit: {limit} moves without reaching the end" if capped else
                  f"trapped: every route ran into a dead end after {steps} moves")
        return Rollout(None, reason, time.perf_counter() - t0, 0.0, steps)
    path, q = [], int(best[1])
    while q >= 0:
        path.append(ncell[q])
        q = int(parent[q])
    return Rollout(np.array(path[::-1], dtype=np.int64), None, time.perf_counter() - t0, 0.0, steps, int(best[0]))
