"""The routing methods by name: the one registry the CLI, the layout validator and the reports read.

Each entry names the class that implements it (as "module:attribute", imported only when a solver is made,
so listing the methods imports no solver and no torch).
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass

from .errors import UsageError


@dataclass(frozen=True)
class Method:
    name: str
    """As written on the command line and in layouts."""
    label: str
    """As the paper's tables write it."""
    exact: bool
    """Returns the proven minimum-cost route."""
    summary: str
    factory: str
    """module:attribute of a callable that takes the method's options and returns a Solver."""


METHODS: dict[str, Method] = {m.name: m for m in (
    Method("dijkstra", "Dijkstra", True, "exact: Dijkstra on (cell, heading), the fewest elbows among optima",
           "pipetool.solvers.exact:Dijkstra"),
    Method("astar", "A*", True, "exact: A* on (cell, heading) with an admissible, consistent heuristic",
           "pipetool.solvers.exact:AStar"),
    Method("drl", "DRL", False, "learned: a trained policy's masked rollout, with a beam of its likeliest moves (--beam, --topk, --model)",
           "pipetool.rl.solver:LearnedSolver.load"),
)}
METHOD_NAMES = tuple(METHODS)
DEFAULT_METHOD = "astar"


def method(name: str, where: str = "--method") -> Method:
    """The registry entry, or a UsageError naming the choices."""
    if name not in METHODS:
        raise UsageError(f"{where}: {name!r} is not one of {', '.join(METHOD_NAMES)}")
    return METHODS[name]


def make_solver(name: str, **options):
    """A Solver for method `name`; options go to its factory (drl: model=PATH, weights=Weights)."""
    module, _, attr = method(name).factory.partition(":")
    obj = importlib.import_module(module)
    for part in attr.split("."):
        obj = getattr(obj, part)
    return obj(**options)
