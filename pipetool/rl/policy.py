"""The trained policy as plain numpy, and the greedy masked rollout that `route --method drl` uses."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

import numpy as np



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
    def from_state_dict(cls, sd: dict, preset: str, drop: tuple[str, ...]) -> "NumpyPolicy":
        """From a MaskablePPO policy's state dict (name -> array): the shared extractor's Linear layers, then
        the action head; the value head is left out."""
        sd = {k: np.asarray(v, dtype=np.float32) for k, v in sd.items()}
        layers, i = [], 0
        while f"features_extractor.net.{i}.weight" in sd:
            layers.append((sd[f"features_extractor.net.{i}.weight"], sd[f"features_extractor.net.{i}.bias"]))
            i += 2  # Linear, ReLU, Linear, ReLU, ...
        return cls(tuple(layers), (sd["action_net.weight"], sd["action_net.bias"]), preset, tuple(drop))

    @classmethod
    def from_sb3(cls, model, preset: str, drop: tuple[str, ...]) -> "NumpyPolicy":
        """From a live MaskablePPO model (training); the arrays are copies."""
        sd = {k: v.detach().cpu().numpy().astype(np.float32) for k, v in model.policy.state_dict().items()}
        return cls.from_state_dict(sd, preset, drop)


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
