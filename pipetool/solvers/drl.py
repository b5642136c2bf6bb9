"""The learned router: a trained policy's greedy masked rollout, one pipe at a time."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

import numpy as np

from ..errors import UsageError
from ..grid import Port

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
class DrlResult:
    cells: Optional[np.ndarray]
    reason: Optional[str]
    time_s: float
    """Fields, observations and policy, from the grid to the route."""
    observe_s: float
    steps: int


def drl_route(policy, usable: np.ndarray, blocked: np.ndarray, start: Port, end: Port,
              no_up: bool = False, max_run: Optional[int] = None) -> DrlResult:
    """Route one pipe with the policy (pipetool.rl.policy.NumpyPolicy); no_up for drainage, max_run for a
    minimum slope (see find_route)."""
    from ..rl.env import RoutingTask
    from ..rl.policy import greedy_route

    t0 = time.perf_counter()
    task = RoutingTask(usable, blocked, start, end, policy.drop, no_up=no_up, max_run=max_run)
    t1 = time.perf_counter()
    r = greedy_route(policy, task)
    return DrlResult(r.cells, r.reason, time.perf_counter() - t0, (t1 - t0) + r.observe_s, r.steps)
