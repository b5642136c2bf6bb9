"""The learned router: the paper's environment (env), PPO training (train), the greedy rollout (policy) and the
data-only model and checkpoint files (modelfile).

`import pipetool.rl.env` registers the gymnasium id "pipetool/PipeRouting-v0".
"""
