"""The learned router as a Solver: a trained policy's masked rollout (a beam of its likeliest moves), one pipe at
a time, and where its models live."""

from __future__ import annotations

import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import ClassVar, Optional

import numpy as np

from ..errors import UsageError
from ..objective import Weights, int_route_cost, integer_weights
from ..problem import PipeProblem, RouteResult
from .modelfile import load_policy
from .policy import DEFAULT_BEAM, DEFAULT_TOPK, NumpyPolicy, beam_route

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


WIDEN = 2
"""Where every route of the beam dead-ends, the rollout is tried again with a beam 4 times as wide, at most
this many times (and never wider than MAX_BEAM). A beam of 1, the greedy rollout, is never widened."""
MAX_BEAM = 64
"""task.closed holds a bit per route in 64."""


@dataclass(frozen=True)
class LearnedSolver:
    """Routes with a policy (rl.policy.NumpyPolicy): its masked rollout (rl.policy.beam_route: `beam` routes
    side by side, each trying the policy's `topk` likeliest moves; 1 and 1 is its greedy rollout) until the
    end, dead ends or the step limit; where every route dead-ends, again with a wider beam (WIDEN). Not
    exact: the multi-pipe router routes with it in order only.

    A rollout that does not reach the end fails the pipe with the reason, unless `fallback` (an exact Solver)
    is given: that one then lays it, and the result says so (RouteResult.router)."""

    policy: NumpyPolicy
    model: Optional[Path] = None
    beam: int = DEFAULT_BEAM
    topk: int = DEFAULT_TOPK
    fallback: Optional[object] = None
    widen: int = WIDEN
    name: ClassVar[str] = "drl"
    exact: ClassVar[bool] = False

    @classmethod
    def load(cls, model: Optional[Path] = None, weights: Optional[Weights] = None, beam: int = DEFAULT_BEAM,
             topk: int = DEFAULT_TOPK, fallback: Optional[str] = None, tree: str = "auto") -> "LearnedSolver":
        """From a model file (data only), by default the one for the weights' preset; fallback: None, or an
        exact method's name (astar, dijkstra), which lays networks with `tree` (see solvers.tree)."""
        if not 1 <= beam <= MAX_BEAM:
            raise UsageError(f"--beam: {beam} is not between 1 and {MAX_BEAM}")
        if not 1 <= topk <= 6:
            raise UsageError(f"--topk: {topk} is not between 1 and 6")
        fb = None
        if fallback is not None:
            from ..methods import make_solver, method

            if not method(fallback, "--fallback").exact:
                raise UsageError(f"--fallback: {fallback!r} is not an exact method (astar or dijkstra)")
            fb = make_solver(fallback, tree=tree)
        path = Path(model) if model is not None else default_model(weights.preset if weights else None)
        return cls(load_policy(path), path, beam, topk, fb)

    def solve(self, problem: PipeProblem, weights: Weights, *, extra: Optional[np.ndarray] = None,
              limit: Optional[int] = None) -> RouteResult:
        from .env import RoutingTask

        if problem.terminals:
            res = RouteResult(None, None, 0.0, 0, "the learned router lays point-to-point pipes only; route "
                                                  "branched networks with --method astar or dijkstra")
            return self._fall_back(problem, weights, res)
        t0 = time.perf_counter()  # setting the task up is part of routing
        task = RoutingTask(problem, self.policy.drop, self.policy.guide_block)
        t1 = time.perf_counter()
        r, steps = self.decode(task, weights)
        spent = time.perf_counter() - t0
        observe = t1 - t0  # the task's set-up: the guide
        if r.cells is None:
            res = RouteResult(None, None, spent, steps, f"the policy did not reach the end: {r.reason}", observe)
            return self._fall_back(problem, weights, res)
        return RouteResult(r.cells, int_route_cost(weights, r.cells, problem.start, problem.end, problem.d),
                           spent, steps, None, observe)

    def decode(self, task, weights: Weights):
        """The beam on a task set up already (env.RoutingTask, with the policy's drop and guide_block), widened
        where every route dead-ends: (the last rl.policy.Rollout, moves made in all). What solve runs, and
        training's evaluation on its own tasks."""
        wl, we, wi, _ = integer_weights(weights)
        width, steps = self.beam, 0
        for attempt in range(self.widen + 1):  # every route dead-ended: again with a wider beam
            r = beam_route(self.policy, task, (wl, we, wi), width, self.topk)
            steps += r.steps
            if r.cells is not None or width == 1 or width >= MAX_BEAM or r.reason.startswith("step limit"):
                break
            width = min(MAX_BEAM, width * 4)
        return r, steps

    def _fall_back(self, problem: PipeProblem, weights: Weights, res: RouteResult) -> RouteResult:
        if self.fallback is None:
            return res
        fb = self.fallback.solve(problem, weights)
        if fb.cells is None:
            return replace(res, time_s=res.time_s + fb.time_s,
                           reason=f"{res.reason}; {self.fallback.name} (--fallback) found no route either")
        return replace(fb, time_s=res.time_s + fb.time_s, router=self.fallback.name,
                       note=f"laid by {self.fallback.name} (--fallback): drl: {res.reason}")
