"""The learned router: the paper's environment, PPO training and the greedy policy rollout."""

import gymnasium as gym

ENV_ID = "pipetool/PipeRouting-v0"

if ENV_ID not in gym.registry:
    gym.register(id=ENV_ID, entry_point="pipetool.rl.env:PipeRoutingEnv")
