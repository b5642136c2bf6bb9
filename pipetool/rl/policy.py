"""The trained policy as plain numpy, and the greedy masked rollout that `route --method drl` uses."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

import numpy as np
import yaml

from ..errors import InputError


@dataclass(frozen=True)
class NumpyPolicy:
    """Shared MLP (ReLU) then the action head: logits = W_pi relu(... relu(W_0 x + b_0)) + b_pi."""

    layers: tuple[tuple[np.ndarray, np.ndarray], ...]
    head: tuple[np.ndarray, np.ndarray]
    preset: str
    drop: tuple[str, ...]

    def logits(self, obs: np.ndarray) -> np.ndarray:
        x = obs
        for w, b in self.layers:
            x = np.maximum(w @ x + b, 0.0)
        w, b = self.head
        return w @ x + b

    def act(self, obs: np.ndarray, mask: np.ndarray) -> int:
        return int(np.argmax(np.where(mask, self.logits(obs), -np.inf)))

    @classmethod
    def from_sb3(cls, model, preset: str, drop: tuple[str, ...]) -> "NumpyPolicy":
        sd = {k: v.detach().cpu().numpy().astype(np.float32) for k, v in model.policy.state_dict().items()}
        layers, i = [], 0
        while f"features_extractor.net.{i}.weight" in sd:
            layers.append((sd[f"features_extractor.net.{i}.weight"], sd[f"features_extractor.net.{i}.bias"]))
            i += 2  # Linear, ReLU, Linear, ReLU, ...
        return cls(tuple(layers), (sd["action_net.weight"], sd["action_net.bias"]), preset, tuple(drop))


def sidecar_path(model_path: Path) -> Path:
    return model_path.with_suffix(".yaml")


def load_policy(path) -> NumpyPolicy:
    """Load a model written by `pipetool train` (the .zip and its sidecar .yaml); a bad file is an InputError."""
    path = Path(path)
    if not path.exists():
        raise InputError(str(path), "no such model file (train one with `pipetool train`, or use the shipped "
                                    "models in models/)")
    meta_path = sidecar_path(path)
    try:
        meta = yaml.safe_load(meta_path.read_text()) if meta_path.exists() else {}
        config = (meta or {}).get("config", {})
    except (OSError, yaml.YAMLError) as e:
        raise InputError(str(meta_path), f"unreadable model sidecar: {e}") from None
    try:
        from sb3_contrib import MaskablePPO
    except ImportError:
        raise InputError(str(path), "loading a model needs the learned router's dependencies: "
                                    "pip install -e '.[rl]' (make does this)") from None
    try:
        model = MaskablePPO.load(str(path), device="cpu")
    except Exception as e:  # a zip that is not a MaskablePPO model fails in many ways, all of them bad input
        raise InputError(str(path), f"not a pipetool model (MaskablePPO zip): {type(e).__name__}: {e}") from None
    drop = tuple(config.get("drop", ()))
    policy = NumpyPolicy.from_sb3(model, config.get("preset", "length+elbow+install"), drop)
    n_in = policy.layers[0][0].shape[1] if policy.layers else policy.head[0].shape[1]
    from .features import obs_size

    if n_in != obs_size(drop):
        raise InputError(str(path), f"model expects {n_in} observation features, this pipetool computes "
                                    f"{obs_size(drop)} (drop={list(drop)}): retrain it")
    _warm_kernels(policy)
    return policy


def _warm_kernels(policy: NumpyPolicy) -> None:
    """Load the observation kernels (numba) once, so that no route's time includes it."""
    from ..grid import Port
    from .env import RoutingTask

    usable = np.ones((3, 1, 1), dtype=bool)
    greedy_route(policy, RoutingTask(usable, ~usable, Port((0, 0, 0), 0), Port((2, 0, 0), 0), policy.drop))


@dataclass(frozen=True)
class Rollout:
    cells: Optional[np.ndarray]
    """(n, 3) int ijk, or None when the pipe did not reach the end."""
    reason: Optional[str]
    time_s: float
    observe_s: float
    """Of time_s, the part spent computing observations and masks."""
    steps: int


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
