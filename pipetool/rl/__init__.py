"""The learned router: the paper's environment (env), PPO training (train) and the greedy rollout (policy).

`import pipetool.rl.env` registers the gymnasium id "pipetool/PipeRouting-v0".
"""
