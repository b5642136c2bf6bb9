"""The solver family: one interface for every way of routing one pipe.

A solver has a `name` (a key of pipetool.methods.METHODS), says whether it is `exact` (returns the proven
minimum and honours `extra` and `limit`, which the multi-pipe router's negotiation and rip-up need), and
routes one pipetool.problem.PipeProblem:

    solver.solve(problem, weights, extra=None, limit=None) -> pipetool.problem.RouteResult

`solvers.exact` holds A* and Dijkstra (one search, two heuristics) over the kernels of `solvers.search`;
the learned router is `pipetool.rl.solver.LearnedSolver`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Optional, Protocol

if TYPE_CHECKING:
    import numpy as np

    from ..objective import Weights
    from ..problem import PipeProblem, RouteResult


class Solver(Protocol):
    name: str
    exact: bool

    def solve(self, problem: "PipeProblem", weights: "Weights", *, extra: Optional["np.ndarray"] = None,
              limit: Optional[int] = None) -> "RouteResult":
        """Route one pipe. extra: (nx, ny, nz) int, an added integer cost of entering each cell; limit: only a
        route costing at most this is wanted (exact solvers give up once they prove there is none)."""
        ...
