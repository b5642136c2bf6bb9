"""The one objective: weights and presets, the exact integer costs, the route metrics and the RL reward.

cost = w_length * moves + w_elbow * elbows + w_tee * tees + w_install * sum of d(c) over the route's cells

(tees only in branched networks, pipetool.network)

The exact search, the learned router's reward, the scorer, training and the benchmarks all call this module;
nobody else adds the terms up.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from decimal import Decimal
from fractions import Fraction
from typing import TYPE_CHECKING, Optional

import numpy as np

from .errors import UsageError
from .scene import FREE, HEADINGS

if TYPE_CHECKING:
    from .grid import Port


@dataclass(frozen=True)
class Weights:
    length: float
    """Per move of one cell."""
    elbow: float
    """Per change of heading, including those next to the ports."""
    install: float
    """Per cell of installation distance d(c), summed over the route's cells."""
    tee: float | None = None
    """Per tee of a branched network; None: equal to the elbow weight."""

    @property
    def tee_weight(self) -> float:
        return self.elbow if self.tee is None else self.tee

    def as_dict(self) -> dict[str, float]:
        out = {"length": self.length, "elbow": self.elbow, "install": self.install}
        if self.tee is not None:
            out["tee"] = self.tee
        return out

    @property
    def preset(self) -> str | None:
        """The preset name these weights equal, if any (a tee weight equal to the elbow's is the default)."""
        for name, w in PRESETS.items():
            if (w.length, w.elbow, w.install, w.tee_weight) == (self.length, self.elbow, self.install,
                                                                self.tee_weight):
                return name
        return None


#: The paper's three constraint settings (reward -0.5 per step, -5 per elbow, -0.15 x distance).
PRESETS: dict[str, Weights] = {
    "length": Weights(1.0, 0.0, 0.0),
    "length+elbow": Weights(0.5, 5.0, 0.0),
    "length+elbow+install": Weights(0.5, 5.0, 0.15),
}
DEFAULT_PRESET = "length+elbow+install"
MAX_DECIMALS = 6
MAX_WEIGHT = 1e6


def parse_weights(text: str) -> Weights:
    """A preset name, or `length=0.5,elbow=5,install=0.15[,tee=5]` (missing terms are 0; a missing tee weight
    equals the elbow weight)."""
    text = text.strip()
    if text in PRESETS:
        return PRESETS[text]
    values: dict = {"length": 0.0, "elbow": 0.0, "install": 0.0, "tee": None}
    expected = f"a preset ({', '.join(PRESETS)}) or length=A,elbow=B,install=C[,tee=D]"
    seen: set = set()
    for part in text.split(","):
        key, sep, val = part.partition("=")
        key = key.strip()
        if not sep:
            raise UsageError(f"--weights: {text!r} is not {expected}")
        if key not in values:
            raise UsageError(f"--weights: {key!r} in {text!r} is not a term (length, elbow, install, tee); "
                             f"expected {expected}")
        if key in seen:
            raise UsageError(f"--weights: {key} is given twice in {text!r}")
        seen.add(key)
        try:
            values[key] = float(val)
        except ValueError:
            raise UsageError(f"--weights: {key}={val.strip()!r} is not a number") from None
    w = Weights(**values)
    check_weights(w, "--weights")
    return w


def check_weights(w: Weights, where: str) -> None:
    for key, v in w.as_dict().items():
        if not math.isfinite(v) or v < 0 or v > MAX_WEIGHT:
            raise UsageError(f"{where}: {key}={v!r} must be a number from 0 to {MAX_WEIGHT:g}")
        if Decimal(repr(v)).as_tuple().exponent < -MAX_DECIMALS:  # type: ignore[operator]
            raise UsageError(f"{where}: {key}={v!r} has more than {MAX_DECIMALS} decimals")
    if w.length <= 0:
        # With free moves an optimal route may loop; a positive length weight keeps optimal routes simple.
        raise UsageError(f"{where}: length={w.length!r} must be positive")


def _integers(w: Weights) -> tuple[int, int, int, int, Fraction]:
    fr = [Fraction(Decimal(repr(float(v)))) for v in (w.length, w.elbow, w.install, w.tee_weight)]
    den = math.lcm(*(f.denominator for f in fr))
    ints = [int(f * den) for f in fr]
    g = math.gcd(*ints) or 1
    ints = [v // g for v in ints]
    return ints[0], ints[1], ints[2], ints[3], Fraction(g, den)


def integer_weights(w: Weights) -> tuple[int, int, int, Fraction]:
    """(length, elbow, install) as integers with a common unit (shared with the tee weight, integer_tee),
    and that unit in cost.

    Decimal weights are exact rationals, so the search runs on exact integer costs: A* and Dijkstra agree to
    the last digit, and ties are real ties.
    """
    a, b, c, _, unit = _integers(w)
    return a, b, c, unit


def integer_tee(w: Weights) -> int:
    """The tee weight in the unit of integer_weights."""
    return _integers(w)[3]




def route_cost(w: Weights, moves: int, elbows: int, install_sum: int, tees: int = 0) -> float:
    """The objective in cost units, computed exactly and rounded once."""
    a, b, c, t, unit = _integers(w)
    return float((a * moves + b * elbows + c * install_sum + t * tees) * unit)


# --- route metrics --------------------------------------------------------------------------------------


def move_headings(cells: np.ndarray) -> np.ndarray:
    """(n-1,) heading index of each move of a 6-connected route; -1 where a step is not one axis move."""
    steps = np.diff(np.asarray(cells, dtype=np.int64), axis=0)
    out = np.full(len(steps), -1, dtype=np.int64)
    for h, (a, sign) in enumerate((a, s) for a in range(3) for s in (1, -1)):
        unit = np.zeros(3, dtype=np.int64)
        unit[a] = sign
        out[(steps == unit).all(axis=1)] = h
    return out


def level_runs(cells: np.ndarray) -> list[int]:
    """Lengths of the stretches of horizontal moves between vertical ones (or the ends) along a route."""
    vertical = np.flatnonzero(move_headings(cells) >= 4)
    bounds = np.concatenate([[-1], vertical, [max(len(cells) - 1, 0)]])
    return [int(v) for v in np.diff(bounds) - 1]


def within_runs(cells: np.ndarray, max_run: int, ends) -> bool:
    """Whether a drainage route keeps its run limits: at most max_run level moves between two moves down, and
    at its ends (ends = first, last, drop) at most `first` before its first move down, and into its end cell
    a move down after at most `drop` level moves or a level move ending at most `last` of them."""
    runs = level_runs(cells)
    first, last, drop = (int(v) for v in ends)
    if max(runs) > max_run or runs[0] > first:
        return False
    heads = move_headings(cells)
    if len(heads) and heads[-1] == 5:
        return runs[-2] <= drop
    return runs[-1] <= last


def moves(cells: np.ndarray) -> int:
    return max(len(cells) - 1, 0)


def elbows(cells: np.ndarray, start_heading: int, end_heading: int) -> int:
    """Changes of heading, from the start port's heading to the end port's required one."""
    seq = list(move_headings(cells))
    if start_heading != FREE:
        seq.insert(0, start_heading)
    if end_heading != FREE:
        seq.append(end_heading)
    return int(sum(a != b for a, b in zip(seq, seq[1:])))


def install_sum(cells: np.ndarray, d: np.ndarray) -> int:
    """Sum of d(c) over the route's cells, in cells."""
    c = np.asarray(cells)
    return int(d[c[:, 0], c[:, 1], c[:, 2]].sum())


@dataclass(frozen=True)
class Metrics:
    length_cells: int
    length_m: float
    elbows: int
    install_cells: float
    """Mean installation distance over the route's cells (the paper's 'installation distance')."""
    install_m: float
    cost: float
    time_s: float
    tees: Optional[int] = None
    """Branched networks only."""

    def as_dict(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__ if not (k == "tees" and self.tees is None)}


def int_route_cost(weights: Weights, cells: np.ndarray, start: "Port", end: "Port", d: np.ndarray) -> int:
    """A route's exact cost in the integer unit of integer_weights: what the exact search minimizes."""
    wl, we, wi, _ = integer_weights(weights)
    return wl * moves(cells) + we * elbows(cells, start.heading, end.heading) + wi * install_sum(cells, d)


def cost_of(weights: Weights, cells: np.ndarray, start: "Port", end: "Port", d: np.ndarray) -> float:
    """A route's cost in cost units (int_route_cost, exact, then rounded once)."""
    return float(int_route_cost(weights, cells, start, end, d) * integer_weights(weights)[3])


def route_metrics(cells: np.ndarray, start: Port, end: Port, d: np.ndarray, weights: Weights, cell: float,
                  time_s: float) -> Metrics:
    n = moves(cells)
    e = elbows(cells, start.heading, end.heading)
    s = install_sum(cells, d)
    mean_d = s / len(cells)
    return Metrics(length_cells=n, length_m=round(n * cell, 6), elbows=e, install_cells=round(mean_d, 6),
                   install_m=round(mean_d * cell, 6), cost=round(route_cost(weights, n, e, s), 6),
                   time_s=round(time_s, 6))


def route_problems(cells: np.ndarray, start: Port, end: Port, usable: np.ndarray) -> list[str]:
    """Why a route is not a valid pipe between its ports on this grid; empty when it is.

    usable: (nx, ny, nz) bool, the cells this route may occupy.
    """
    c = np.asarray(cells, dtype=np.int64)
    if c.ndim != 2 or c.shape[1] != 3 or len(c) < 2:
        return ["cells: expected at least two [i, j, k] cells"]
    shape = np.array(usable.shape)
    outside = ~((c >= 0) & (c < shape)).all(axis=1)
    if outside.any():
        n = int(np.argmax(outside))
        return [f"cells[{n}]: {c[n].tolist()} is outside the grid {list(usable.shape)}"]
    problems = []
    if tuple(c[0]) != start.ijk:
        problems.append(f"cells[0]: {c[0].tolist()} is not the start cell {list(start.ijk)}")
    if tuple(c[-1]) != end.ijk:
        problems.append(f"cells[{len(c) - 1}]: {c[-1].tolist()} is not the end cell {list(end.ijk)}")
    hs = move_headings(c)
    bad = np.flatnonzero(hs < 0)
    if len(bad):
        problems.append(f"cells[{bad[0] + 1}]: {c[bad[0] + 1].tolist()} is not a 6-neighbour of {c[bad[0]].tolist()}")
    blocked = ~usable[c[:, 0], c[:, 1], c[:, 2]]
    if blocked.any():
        n = int(np.argmax(blocked))
        problems.append(f"cells[{n}]: {c[n].tolist()} is blocked")
    _, first, counts = np.unique(c, axis=0, return_index=True, return_counts=True)
    if (counts > 1).any():
        n = int(first[np.argmax(counts > 1)])
        problems.append(f"cells: {c[n].tolist()} is visited more than once")
    if len(hs) and hs[0] >= 0 and start.heading != FREE and hs[0] == (start.heading ^ 1):
        problems.append(f"cells[1]: leaves the start against its heading {HEADINGS[start.heading]}")
    if len(hs) and hs[-1] >= 0 and end.heading != FREE and hs[-1] == (end.heading ^ 1):
        problems.append(f"cells[{len(c) - 1}]: enters the end against its heading {HEADINGS[end.heading]}")
    return problems


# --- the learned router's reward ------------------------------------------------------------------------

REWARD_SCALE = 1.0
"""Reward per unit of cost: a route's per-step rewards sum to -REWARD_SCALE x its cost, plus the shaping terms."""


@dataclass(frozen=True)
class Reward:
    """The paper's reward (section 3.2.2), derived from the weights rather than copied: each move is charged
    -scale x its share of the route cost (w_length, w_elbow per elbow it makes, w_install x d of the cell it
    enters, and on the first move also d of the start cell), so that over an episode that reaches the end

        sum of rewards = -scale x cost(route) + success + closer x (moves closer) + further x (moves further),

    the last two telescoping to the Manhattan distance from start to end when closer = -further."""

    weights: Weights
    scale: float = REWARD_SCALE
    success: float = 100.0
    """On reaching the end."""
    closer: float = 1.0
    """When a move brings the pipe closer to the end (Manhattan distance)."""
    further: float = -1.0
    """When a move takes it further."""
    fail: float = -100.0
    """Ours: when the pipe is trapped with no allowed move, or an unmasked action collides."""

    def move(self, turns: int, install: float, closer: bool) -> float:
        """The reward of one move that makes `turns` elbows, charges `install` cells of installation distance
        (d of the cell entered, plus the start cell's on the first move) and brings the pipe closer to the end
        or not."""
        w = self.weights
        cost = w.length + w.elbow * turns + w.install * install
        return -self.scale * cost + (self.closer if closer else self.further)

    def scaled(self, factor: float) -> "Reward":
        """The same reward times `factor` (PPO sees returns near 1); the optimal policy does not change."""
        return replace(self, scale=self.scale * factor, success=self.success * factor,
                       closer=self.closer * factor, further=self.further * factor, fail=self.fail * factor)
