"""Configuration of the learned router: the reward and the training run (plain dataclasses, no torch)."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Optional

from ..objective import PRESETS, REWARD_SCALE, Reward, Weights

TRAIN_INDEX = 0
"""Training rooms are generate_room(seed, TRAIN_INDEX) with random seeds; evaluation and benchmark rooms use
other indices, so no model ever trains on them."""
DEFAULT_BEAM = 16
"""Routes kept at each step by `route --method drl` (--beam); 1 follows the policy's most likely move alone."""
DEFAULT_TOPK = 3
"""Of each kept route's allowed moves, the policy's likeliest this many are tried (--topk)."""
EVAL_SEED = 4242
"""Evaluation rooms during training: generate_room(EVAL_SEED, i) for i >= 1 (paper rooms), or
training_room(EVAL_WIDE + i) (wide rooms, from seeds training never draws: it draws below 2**31 - 1)."""
EVAL_WIDE = 2**31
ROOM_KINDS = ("wide", "paper", "world")


def train_room(kind: str, seed: int, stage: float = 1.0):
    """A training room of `kind` (TrainConfig.rooms) from its seed, at curriculum stage (wide and world rooms)."""
    if kind == "paper":
        from ..generate import generate_room

        return generate_room(seed, TRAIN_INDEX)
    if kind == "world":
        from .worlds import world_room

        return world_room(seed, stage)
    from .rooms import training_room

    return training_room(seed, stage)


@dataclass(frozen=True)
class TrainConfig:
    preset: str = "length+elbow+install"
    """Constraint setting: which reward terms are on, and the cost the evaluation compares with A*'s."""
    timesteps: int = 150_000
    """PPO environment steps (after the warm start). make compare-training measures what they add."""
    seed: int = 0
    """Seeds the training rooms, the network and PPO."""
    net: tuple[int, ...] = (256, 256)
    """Shared actor-critic MLP widths. The paper's was (512, 512, 512, 512)."""
    n_envs: int = 8
    """Environments stepped together (in one process)."""
    n_steps: int = 256
    """Steps per environment per PPO rollout."""
    batch_size: int = 512
    n_epochs: int = 5
    learning_rate: float = 5e-5
    gamma: float = 0.999
    """Close to 1: the paper's reward sums to minus the route's cost (plus constants), and a shorter horizon
    would trade cost now for cost later. With 0.99 PPO made the warm-started policy worse; with 0.999 better."""
    gae_lambda: float = 0.95
    clip_range: float = 0.1
    ent_coef: float = 0.0
    bc_rooms: int = 600
    """Warm start: rooms whose A*-optimal routes are cloned before PPO; 0 trains PPO from scratch."""
    dagger_rounds: int = 6
    """Then rounds of DAgger: the policy drives, the exact router labels the states it visits."""
    dagger_rooms: int = 400
    """Rooms per DAgger round. With the installation term on, 6 x 400 instead of 3 x 300 took the shipped
    model from 1.115 to 1.080 x A* (mean; medians 1.038 and 1.020) on bench-drl's 200 rooms."""
    dagger_eps: float = 0.1
    """Share of random moves while the policy drives, so that it also sees how to recover."""
    bc_epochs: int = 6
    elbow_reward: Optional[float] = None
    """Override the elbow reward (the paper's -20 variant): the reward is derived from the weights, so this
    trains on the preset's weights with w_elbow = -elbow_reward / REWARD_SCALE; None keeps the preset's."""
    drop: tuple[str, ...] = ()
    """Observation groups left out (the paper's ablation drops 'angle')."""
    guide_block: int = 1
    """The guide's block side on grids that are not large (features.GUIDE_BLOCK: 1, exact steps to the end;
    models from before issue 29 were trained with 2)."""
    eval_every: int = 25_000
    """PPO steps between evaluations."""
    eval_rooms: int = 50
    """Fixed, seeded evaluation rooms the training never sees."""
    checkpoint_every: int = 100_000
    """PPO steps between checkpoints (NAME.ckpt.zip, data only, for `train --resume`; `--checkpoint-every`); one is
    also written after the warm start and at the end. Until the run ends the best weights so far live there: the
    output model is replaced only then. 0: only those two."""
    threads: int = 1
    """Torch threads."""
    reward_scale: float = 0.01
    """PPO sees the paper's rewards times this, so that returns are near 1 for the critic (the optimal policy
    does not change)."""
    rooms: str = "world"
    """What training samples: `world` (rl.worlds.world_room: the wide rooms and lattices, storeys joined by
    shafts, sparse supports and ends in free space; the shipped models' since issue 29), `wide`
    (rl.rooms.training_room: 3-30 m rooms, clutter, thick pipes, drainage, small rooms first) or `paper`
    (generate_room's paper-like offices, as models before issue 21 were trained)."""
    critic_warmup_rooms: int = 100
    """Before PPO, fit the value head (trunk frozen) to the warm-started policy's returns on these rooms."""

    def weights(self) -> Weights:
        """The weights the reward is derived from: the preset's, with the elbow override."""
        w = PRESETS[self.preset]
        return w if self.elbow_reward is None else replace(w, elbow=-self.elbow_reward / REWARD_SCALE)

    def reward(self) -> Reward:
        return Reward(self.weights())

    def scaled_reward(self) -> Reward:
        return self.reward().scaled(self.reward_scale)


