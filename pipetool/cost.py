"""The one objective, shared by the exact search, the RL reward and the scorer.

cost = w_length * moves + w_elbow * elbows + w_install * sum of d(c) over the route's cells
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from decimal import Decimal
from fractions import Fraction

from .errors import UsageError


@dataclass(frozen=True)
class Weights:
    length: float
    """Per move of one cell."""
    elbow: float
    """Per change of heading, including those next to the ports."""
    install: float
    """Per cell of installation distance d(c), summed over the route's cells."""

    def as_dict(self) -> dict[str, float]:
        return {"length": self.length, "elbow": self.elbow, "install": self.install}

    @property
    def preset(self) -> str | None:
        """The preset name these weights equal, if any."""
        for name, w in PRESETS.items():
            if w == self:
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
    """A preset name, or `length=0.5,elbow=5,install=0.15` (missing terms are 0)."""
    text = text.strip()
    if text in PRESETS:
        return PRESETS[text]
    values = {"length": 0.0, "elbow": 0.0, "install": 0.0}
    expected = f"a preset ({', '.join(PRESETS)}) or length=A,elbow=B,install=C"
    for part in text.split(","):
        key, sep, val = part.partition("=")
        key = key.strip()
        if not sep or key not in values:
            raise UsageError(f"--weights: {text!r} is not {expected}")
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


def integer_weights(w: Weights) -> tuple[int, int, int, Fraction]:
    """(length, elbow, install) as integers with a common unit, and that unit in cost.

    Decimal weights are exact rationals, so the search runs on exact integer costs: A* and Dijkstra agree to
    the last digit, and ties are real ties.
    """
    fr = [Fraction(Decimal(repr(float(v)))) for v in (w.length, w.elbow, w.install)]
    den = math.lcm(*(f.denominator for f in fr))
    ints = [int(f * den) for f in fr]
    g = math.gcd(*ints) or 1
    ints = [v // g for v in ints]
    return ints[0], ints[1], ints[2], Fraction(g, den)


def route_cost(w: Weights, moves: int, elbows: int, install_sum: int) -> float:
    """The objective in cost units, computed exactly and rounded once."""
    a, b, c, unit = integer_weights(w)
    return float((a * moves + b * elbows + c * install_sum) * unit)
