"""The shared actor-critic trunk (torch). Kept apart so that loading a model imports only what it needs."""

from __future__ import annotations

import gymnasium as gym
import torch
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from torch import nn


class SharedMLP(BaseFeaturesExtractor):
    """Linear + ReLU layers shared by the actor and the critic, as in the paper (its was 4 x 512)."""

    def __init__(self, observation_space: gym.spaces.Box, net: tuple[int, ...] = (256, 256)):
        super().__init__(observation_space, features_dim=net[-1])
        layers: list[nn.Module] = []
        n = int(observation_space.shape[0])
        for width in net:
            layers += [nn.Linear(n, width), nn.ReLU()]
            n = width
        self.net = nn.Sequential(*layers)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.net(obs)
