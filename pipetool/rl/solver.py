"""The learned router as a Solver: a trained policy's greedy masked rollout, one pipe at a time, and where
its models live."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar, Optional

import numpy as np

from ..errors import UsageError
from ..objective import Weights, int_route_cost
from ..problem import PipeProblem, RouteResult
from .modelfile import load_policy
from .policy import NumpyPolicy, greedy_route

SHIPPED_MODELS = Path(__file__).resolve().parents[1] / "models"
"""pipetool/models/: the shipped models (drl-PRESET.zip, pipetool/model-2) and their evaluation logs, package data,
so they are there in an installed wheel too; pipetool/models/ablations/ holds Figure 2's two ablations."""
LOCAL_MODELS = Path("models")
"""Where `pipetool train` writes by default (models/drl-PRESET.zip, in the working directory)."""


def model_file(name: str) -> Path:
    """models/NAME in the working directory if it is there (what `pipetool train` wrote), else the shipped one."""
    local = LOCAL_MODELS / name
    return local if local.is_file() else SHIPPED_MODELS / name


def default_model(preset: Optional[str]) -> Path:
    """The model for a constraint preset: ./models/drl-PRESET.zip in the working directory first, then the
    shipped pipetool/models/drl-PRESET.zip."""
    if preset is None:
        raise UsageError("--model: custom --weights have no shipped model; give --model PATH or a preset")
    return model_file(f"drl-{preset}.zip")


@dataclass(frozen=True)
class LearnedSolver:
    """Routes with a policy (rl.policy.NumpyPolicy): its most likely allowed move until the end, a trap or the
    step limit. Not exact: the multi-pipe router routes with it in order only."""

    policy: NumpyPolicy
    model: Optional[Path] = None
    name: ClassVar[str] = "drl"
    exact: ClassVar[bool] = False

    @classmethod
    def load(cls, model: Optional[Path] = None, weights: Optional[Weights] = None) -> "LearnedSolver":
        """From a model file (data only), by default the one for the weights' preset."""
        path = Path(model) if model is not None else default_model(weights.preset if weights else None)
        return cls(load_policy(path), path)

    def solve(self, problem: PipeProblem, weights: Weights, *, extra: Optional[np.ndarray] = None,
              limit: Optional[int] = None) -> RouteResult:
        from .env import RoutingTask

        if problem.terminals:
            return RouteResult(None, None, 0.0, 0, "the learned router lays point-to-point pipes only; route "
                                                   "branched networks with --method astar or dijkstra")
        t0 = time.perf_counter()  # the task's fields are part of routing: they grow with the room
        task = RoutingTask(problem, self.policy.drop)
        t1 = time.perf_counter()
        r = greedy_route(self.policy, task)
        spent, observe = time.perf_counter() - t0, (t1 - t0) + r.observe_s
        if r.cells is None:
            return RouteResult(None, None, spent, r.steps, f"the policy did not reach the end: {r.reason}", observe)
        return RouteResult(r.cells, int_route_cost(weights, r.cells, problem.start, problem.end, problem.d),
                           spent, r.steps, None, observe)
