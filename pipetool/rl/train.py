"""`pipetool train`: behaviour cloning on A* demonstrations, then action-masked PPO with the paper's reward."""

from __future__ import annotations

import os
import platform
import statistics
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Callable, Optional

import numpy as np

from ..cost import PRESETS, integer_weights, route_cost
from ..fileio import dump_yaml, write_atomic
from ..generate import generate_room
from ..metrics import elbows, install_sum, moves
from ..scene import FREE
from ..solvers.exact import find_route, reverse_cost_field
from .config import EVAL_SEED, TRAIN_INDEX, TrainConfig
from .env import PipeRoutingEnv, RoutingTask
from .features import obs_size
from .policy import NumpyPolicy, greedy_route, sidecar_path



@dataclass
class EvalSet:
    """Evaluation tasks with their A* optimum under the preset's weights."""

    tasks: list
    optimum: list[float]
    preset: str

    @classmethod
    def build(cls, n: int, preset: str, drop: tuple[str, ...], seed: int = EVAL_SEED, first: int = 1) -> "EvalSet":
        tasks, opt = [], []
        w = PRESETS[preset]
        for i in range(first, first + n):
            scene = generate_room(seed, i)
            task = RoutingTask.for_pipe(scene, 0, drop)
            res = find_route(task.base_occ == 0, task.d, task.start, task.end, w, "astar")
            tasks.append(task)
            opt.append(route_cost(w, moves(res.cells), elbows(res.cells, task.start.heading, task.end.heading),
                                  install_sum(res.cells, task.d)))
        return cls(tasks, opt, preset)

    def evaluate(self, policy: NumpyPolicy) -> dict:
        w = PRESETS[self.preset]
        ok, ratios, lengths, elb, inst, times, obs_times = 0, [], [], [], [], [], []
        for task, best in zip(self.tasks, self.optimum):
            r = greedy_route(policy, task)
            times.append(r.time_s)
            obs_times.append(r.observe_s)
            if r.cells is None:
                continue
            ok += 1
            m, e, s = moves(r.cells), elbows(r.cells, task.start.heading, task.end.heading), install_sum(r.cells, task.d)
            ratios.append(route_cost(w, m, e, s) / best)
            lengths.append(m)
            elb.append(e)
            inst.append(s / len(r.cells))
        mean = lambda v: float(statistics.fmean(v)) if v else None  # noqa: E731
        return {"success_rate": ok / len(self.tasks), "cost_ratio": mean(ratios), "length": mean(lengths),
                "elbows": mean(elb), "install": mean(inst), "route_ms_median": 1000 * statistics.median(times),
                "observe_ms_median": 1000 * statistics.median(obs_times)}


def _expert_move(R: np.ndarray, task: RoutingTask, mask: np.ndarray, we: int) -> int:
    """The exact router's move from the task's current state: the allowed move with the least cost-to-go
    (pipetool.solvers.exact.reverse_cost_field); -1 where none of them reaches the end."""
    c, h = task.cell, task.heading
    best, arg = None, -1
    for m in range(6):
        if not mask[m]:
            continue
        r = R[c[0], c[1], c[2], m ^ 1]
        if r < 0:
            continue
        v = r + (we if h != FREE and m != h else 0)
        if best is None or v < best:
            best, arg = v, m
    return arg


def _collect(args) -> tuple[np.ndarray, np.ndarray, np.ndarray, int, int]:
    """Visit states of fresh training rooms and label each with the expert's move.

    With no policy the expert drives (behaviour cloning on A*-optimal routes); with one, the policy drives
    with `eps` random moves (DAgger), so that the labels cover the states the policy actually reaches.
    Returns (obs, masks, expert moves, rooms, rooms where the driver reached the end).
    """
    seeds, cfg, policy, eps = args
    rng = np.random.default_rng(seeds[0])
    w = PRESETS[cfg.preset]
    _, we, _, _ = integer_weights(w)
    obs, masks, acts = [], [], []
    reached = 0
    for seed in seeds:
        task = RoutingTask.for_pipe(generate_room(int(seed), TRAIN_INDEX), 0, cfg.drop)
        R = reverse_cost_field(task.base_occ == 0, task.d, task.end, w)
        task.reset()
        s, e = task.start.ijk, task.end.ijk
        limit = 4 * sum(abs(a - b) for a, b in zip(s, e)) + 64
        for _ in range(limit):
            if task.done:
                reached += 1
                break
            o = task.observe().copy()
            m = task.action_mask().copy()
            if not m.any():
                break
            a = _expert_move(R, task, m, we)
            if a >= 0:
                obs.append(o)
                masks.append(m)
                acts.append(a)
            if policy is None:
                move = a
            elif rng.random() < eps:
                move = int(rng.choice(np.flatnonzero(m)))
            else:
                move = policy.act(o, m)
            if move < 0:
                break
            task.move(move)
    return (np.array(obs, dtype=np.float32).reshape(-1, obs_size(cfg.drop)), np.array(masks, dtype=bool).reshape(-1, 6),
            np.array(acts, dtype=np.int64), len(seeds), reached)


def collect(n_rooms: int, cfg: TrainConfig, rng: np.random.Generator, policy: Optional[NumpyPolicy], eps: float,
            workers: int = 2):
    """_collect over n_rooms fresh rooms, split across worker processes (the expert's field is the cost)."""
    seeds = rng.integers(2**31 - 1, size=n_rooms)
    chunks = [(c, cfg, policy, eps) for c in np.array_split(seeds, max(1, min(workers, n_rooms))) if len(c)]
    if workers > 1 and len(chunks) > 1:
        import multiprocessing as mp

        with mp.get_context("fork").Pool(len(chunks)) as pool:
            parts = pool.map(_collect, chunks)
    else:
        parts = [_collect(c) for c in chunks]
    return (np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts]),
            np.concatenate([p[2] for p in parts]), sum(p[4] for p in parts) / max(1, sum(p[3] for p in parts)))


def behaviour_clone(model, data, cfg: TrainConfig, epochs: int, log: Callable[[str], None]) -> float:
    """Fit the actor to the expert's moves (masked cross-entropy). Returns the final training accuracy."""
    import torch

    obs, masks, acts = (torch.as_tensor(x) for x in data)
    policy = model.policy
    opt = torch.optim.Adam(policy.parameters(), lr=1e-3)
    n = len(acts)
    gen = torch.Generator().manual_seed(cfg.seed)
    acc = 0.0
    for epoch in range(epochs):
        perm = torch.randperm(n, generator=gen)
        total, correct = 0.0, 0
        for i in range(0, n, 1024):
            idx = perm[i:i + 1024]
            dist = policy.get_distribution(obs[idx], action_masks=masks[idx].numpy())
            loss = -dist.log_prob(acts[idx]).mean()
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += float(loss.detach()) * len(idx)
            correct += int((dist.distribution.probs.argmax(-1) == acts[idx]).sum())
        acc = correct / n
    log(f"  cloned {n:,} expert moves, {epochs} epochs: loss {total / n:.3f}, expert's move chosen {acc:.1%}")
    return acc


def warm_critic(model, cfg: TrainConfig, rng: np.random.Generator, log: Callable[[str], None]) -> None:
    """Fit only the value head to discounted returns of the current policy (sampled, as PPO will), so that
    PPO's first advantages come from a critic that knows the warm-started actor. The shared trunk stays as
    it is."""
    import torch

    if not cfg.critic_warmup_rooms:
        return
    env = PipeRoutingEnv(reward=cfg.scaled_reward(), drop=cfg.drop)
    env.reset(seed=int(rng.integers(2**31 - 1)))
    policy = model.policy
    fast = NumpyPolicy.from_sb3(model, cfg.preset, cfg.drop)
    obs_all, ret_all = [], []
    for _ in range(cfg.critic_warmup_rooms):
        o, _ = env.reset()
        ep_obs, ep_r = [], []
        while True:
            logits = np.where(env.action_masks(), fast.logits(o), -np.inf)
            p = np.exp(logits - logits.max())
            a = int(rng.choice(6, p=p / p.sum()))  # sampled, as PPO's rollouts will be
            ep_obs.append(o)
            o, r, term, trunc, _ = env.step(a)
            ep_r.append(r)
            if term or trunc:
                break
        g, rets = 0.0, []
        for r in reversed(ep_r):
            g = r + cfg.gamma * g
            rets.append(g)
        obs_all += ep_obs
        ret_all += rets[::-1]
    obs = torch.as_tensor(np.array(obs_all, dtype=np.float32))
    ret = torch.as_tensor(np.array(ret_all, dtype=np.float32))
    with torch.no_grad():
        feats = policy.extract_features(obs, policy.vf_features_extractor)
        latent = policy.mlp_extractor.forward_critic(feats)
    head = policy.value_net
    opt = torch.optim.Adam(head.parameters(), lr=1e-2)
    for _ in range(300):
        loss = torch.nn.functional.mse_loss(head(latent).squeeze(-1), ret)
        opt.zero_grad()
        loss.backward()
        opt.step()
    log(f"  critic warm-up: value head fitted to {len(ret):,} returns, mse {float(loss.detach()):.4f} "
        f"(return variance {float(ret.var()):.4f})")


def _history(out: Path) -> tuple[list[dict], dict]:
    """The evaluation rows of an earlier run writing `out`, and its selected (best) evaluation."""
    log_path, side = out.with_suffix(".log.csv"), sidecar_path(out)
    rows: list[dict] = []
    if log_path.exists():
        import csv

        with open(log_path) as f:
            for r in csv.DictReader(f):
                rows.append({k: (v if k == "phase" else None if v == "" else int(v) if k == "timesteps" else float(v))
                             for k, v in r.items()})
    best: dict = {}
    if side.exists() and out.exists():
        import yaml

        fe = (yaml.safe_load(side.read_text()) or {}).get("final_eval") or {}
        if "success_rate" in fe:
            best = {"key": (-fe["success_rate"], fe["cost_ratio"] if fe.get("cost_ratio") is not None
                            else float("inf")), "row": fe}
    return rows, best


def _machine() -> dict:
    import torch

    return {"platform": platform.platform(), "python": platform.python_version(), "cpus": os.cpu_count(),
            "torch": str(torch.__version__), "torch_threads": torch.get_num_threads()}


def train(cfg: TrainConfig, out: Path, resume: Optional[Path] = None,
          log: Callable[[str], None] = print, progress: Optional[Callable[[int, int], None]] = None) -> dict:
    """Train and write out (.zip), its sidecar (.yaml) and the evaluation log (.log.csv). Returns the sidecar."""
    import torch
    from sb3_contrib import MaskablePPO
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.vec_env import DummyVecEnv

    from .nets import SharedMLP

    torch.set_num_threads(cfg.threads)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    t_start = time.perf_counter()
    rng = np.random.default_rng(cfg.seed)
    reward = cfg.scaled_reward()

    def make(rank: int):
        def f():
            env = PipeRoutingEnv(reward=reward, drop=cfg.drop)
            env.reset(seed=cfg.seed * 1000 + rank)
            return env
        return f

    venv = DummyVecEnv([make(i) for i in range(cfg.n_envs)])
    evalset = EvalSet.build(cfg.eval_rooms, cfg.preset, cfg.drop)
    rows: list[dict] = []
    log_path = out.with_suffix(".log.csv")
    best: dict = {}
    if resume is not None:
        # Continue the run's history: earlier evaluations, the best so far, and the wall clock.
        rows, best = _history(out)
        if rows:
            t_start -= rows[-1]["wall_s"]

    def record(phase: str, steps: int, policy_np: NumpyPolicy, model=None) -> dict:
        res = evalset.evaluate(policy_np)
        row = {"phase": phase, "timesteps": steps, "wall_s": round(time.perf_counter() - t_start, 1), **res}
        rows.append(row)
        key = (-row["success_rate"], row["cost_ratio"] if row["cost_ratio"] is not None else float("inf"))
        if model is not None and ("key" not in best or key < best["key"]):
            # The output is the best evaluation so far (success first, then cost): PPO may also make it worse.
            best.update(key=key, row=row)
            tmp = out.with_name(out.stem + ".tmp.zip")
            model.save(str(tmp))
            os.replace(tmp, out)
        buf = [",".join(row.keys())] + [",".join("" if r[k] is None else str(round(r[k], 4) if isinstance(r[k], float)
                                                                            else r[k]) for k in row) for r in rows]
        write_atomic(log_path, "\n".join(buf) + "\n")
        log(f"eval at {steps:,} steps ({row['wall_s']:.0f} s): success {res['success_rate']:.0%}, cost x"
            f"{res['cost_ratio'] or float('nan'):.3f} of A*")
        return row

    if resume is not None:
        model = MaskablePPO.load(str(resume), env=venv, device="cpu")
        done_steps = int(model.num_timesteps)
        log(f"resumed {resume} at {done_steps:,} steps")
    else:
        model = MaskablePPO(
            "MlpPolicy", venv, learning_rate=cfg.learning_rate, n_steps=cfg.n_steps, batch_size=cfg.batch_size,
            n_epochs=cfg.n_epochs, gamma=cfg.gamma, gae_lambda=cfg.gae_lambda, clip_range=cfg.clip_range,
            ent_coef=cfg.ent_coef, seed=cfg.seed, device="cpu", verbose=0,
            policy_kwargs=dict(features_extractor_class=SharedMLP, features_extractor_kwargs=dict(net=tuple(cfg.net)),
                               net_arch=dict(pi=[], vf=[]), share_features_extractor=True))
        done_steps = 0
        if cfg.bc_rooms:
            t = time.perf_counter()
            obs, masks, acts, _ = collect(cfg.bc_rooms, cfg, rng, None, 0.0)
            log(f"warm start: {len(acts):,} A* moves from {cfg.bc_rooms} rooms in {time.perf_counter() - t:.0f} s")
            behaviour_clone(model, (obs, masks, acts), cfg, cfg.bc_epochs, log)
            record("bc", 0, NumpyPolicy.from_sb3(model, cfg.preset, cfg.drop), model)
            for k in range(cfg.dagger_rounds):
                t = time.perf_counter()
                pol = NumpyPolicy.from_sb3(model, cfg.preset, cfg.drop)
                o2, m2, a2, ok = collect(cfg.dagger_rooms, cfg, rng, pol, cfg.dagger_eps)
                obs, masks, acts = np.concatenate([obs, o2]), np.concatenate([masks, m2]), np.concatenate([acts, a2])
                log(f"dagger round {k + 1}/{cfg.dagger_rounds}: policy reached the end in {ok:.0%} of "
                    f"{cfg.dagger_rooms} rooms, +{len(a2):,} labelled states in {time.perf_counter() - t:.0f} s")
                behaviour_clone(model, (obs, masks, acts), cfg, cfg.bc_epochs, log)
                record(f"dagger{k + 1}", 0, NumpyPolicy.from_sb3(model, cfg.preset, cfg.drop), model)
            warm_critic(model, cfg, rng, log)
        else:
            record("init", 0, NumpyPolicy.from_sb3(model, cfg.preset, cfg.drop), model)

    ckpt = out.with_name(out.stem + ".ckpt.zip")

    class Hooks(BaseCallback):
        def __init__(self):
            super().__init__()
            self.next_eval = done_steps + cfg.eval_every
            self.next_ckpt = done_steps + cfg.checkpoint_every

        def _on_step(self) -> bool:
            n = self.model.num_timesteps
            if progress:
                progress(n - done_steps, cfg.timesteps)
            if n >= self.next_eval:
                record("ppo", n, NumpyPolicy.from_sb3(self.model, cfg.preset, cfg.drop), self.model)
                self.next_eval += cfg.eval_every
            if n >= self.next_ckpt:
                self.model.save(str(ckpt))
                self.next_ckpt += cfg.checkpoint_every
            return True

    t_ppo = time.perf_counter()
    if cfg.timesteps > 0:
        model.learn(total_timesteps=cfg.timesteps, callback=Hooks(), reset_num_timesteps=resume is None)
    ppo_s = time.perf_counter() - t_ppo
    last = record("final", int(model.num_timesteps), NumpyPolicy.from_sb3(model, cfg.preset, cfg.drop), model)
    model.save(str(ckpt))  # the last state, to resume from
    final = best["row"]
    reached = [r for r in rows if r["success_rate"] >= 0.95]
    meta = {
        "format": "pipetool/model-1",
        "config": {**asdict(cfg), "net": list(cfg.net), "drop": list(cfg.drop)},
        "reward": asdict(cfg.reward()),
        "reward_scale": cfg.reward_scale,
        "timesteps": int(model.num_timesteps),
        "selected_at_timesteps": final["timesteps"],
        "selected_at_wall_s": final["wall_s"],
        "wall_time_s": round(time.perf_counter() - t_start, 1),
        "ppo_steps_per_s": round(cfg.timesteps / ppo_s, 1) if cfg.timesteps else None,
        "time_to_95_success_s": reached[0]["wall_s"] if reached else None,
        "machine": _machine(),
        "final_eval": dict(final),
        "last_eval": dict(last),
        "checkpoint": ckpt.name,
        "log": log_path.name,
    }
    write_atomic(sidecar_path(out), dump_yaml(meta))
    return meta
